//! Logical operations on colour (spec 4.1.10, table 4.2), applied to whole packed RGBA8
//! words: the 16 functions of source s and destination d. `logic_op` is the table;
//! `logic_lanes` computes the same function for `N` words at once from the op's truth table,
//! without a branch, so the block kernels' loops vectorize.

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
    // GL_CLEAR..GL_SET are numbered by their truth table: bit 0 of `op - GL_CLEAR` is the
    // result for s = 1, d = 1; bit 1 for s = 1, d = 0; bit 2 for 0, 1; bit 3 for 0, 0. Any
    // other value is GL_COPY, as in `logic_op`.
    let k = op.wrapping_sub(GL_CLEAR);
    let k = if k < 16 { k } else { GL_COPY - GL_CLEAR };
    let bit = |i: u32| 0u32.wrapping_sub((k >> i) & 1);
    let (m11, m10, m01, m00) = (bit(0), bit(1), bit(2), bit(3));
    let mut out = [0; N];
    for l in 0..N {
        let (s, d) = (src[l], dst[l]);
        out[l] = (s & d & m11) | (s & !d & m10) | (!s & d & m01) | (!s & !d & m00);
    }
    out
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
