//! Logical operations on colour (spec 4.1.10, table 4.2), applied to whole packed RGBA8
//! words: the 16 functions of source s and destination d.

use crate::enums::*;

#[inline]
pub fn logic_op(op: u32, s: u32, d: u32) -> u32 {
    match op {
        GL_CLEAR => 0,
        GL_AND => s & d,
        GL_AND_REVERSE => s & !d,
        GL_COPY => s,
        GL_AND_INVERTED => !s & d,
        GL_NOOP => d,
        GL_XOR => s ^ d,
        GL_OR => s | d,
        GL_NOR => !(s | d),
        GL_EQUIV => !(s ^ d),
        GL_INVERT => !d,
        GL_OR_REVERSE => s | !d,
        GL_COPY_INVERTED => !s,
        GL_OR_INVERTED => !s | d,
        GL_NAND => !(s & d),
        GL_SET => !0,
        _ => s,
    }
}

/// `logic_op(op, src, dst)` for `N` lanes.
#[inline(always)]
pub fn logic_lanes<const N: usize>(op: u32, src: &[u32; N], dst: &[u32; N]) -> [u32; N] {
    std::array::from_fn(|l| logic_op(op, src[l], dst[l]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_4_2() {
        let (s, d) = (0b1100u32, 0b1010u32);
        let m = 0b1111;
        let cases = [
            (GL_CLEAR, 0b0000),
            (GL_AND, 0b1000),
            (GL_AND_REVERSE, 0b0100),
            (GL_COPY, 0b1100),
            (GL_AND_INVERTED, 0b0010),
            (GL_NOOP, 0b1010),
            (GL_XOR, 0b0110),
            (GL_OR, 0b1110),
            (GL_NOR, 0b0001),
            (GL_EQUIV, 0b1001),
            (GL_INVERT, 0b0101),
            (GL_OR_REVERSE, 0b1101),
            (GL_COPY_INVERTED, 0b0011),
            (GL_OR_INVERTED, 0b1011),
            (GL_NAND, 0b0111),
            (GL_SET, 0b1111),
        ];
        for (op, want) in cases {
            assert_eq!(logic_op(op, s, d) & m, want, "{op:#x}");
        }
    }
}
