//! Stencil operations (spec 4.1.5): KEEP, ZERO, REPLACE, INCR (saturating), DECR
//! (saturating), INVERT, INCR_WRAP and DECR_WRAP (GL 1.4), written under the stencil
//! writemask. Values are `bits` wide (8 here).

use crate::enums::*;

/// The new stencil value after `op` on `old`, with the writemask applied.
#[inline]
pub fn apply(op: u32, old: u8, reference: i32, write_mask: u32) -> u8 {
    let new = match op {
        GL_ZERO => 0,
        GL_REPLACE => reference.clamp(0, 255) as u8,
        GL_INCR => old.saturating_add(1),
        GL_DECR => old.saturating_sub(1),
        GL_INVERT => !old,
        GL_INCR_WRAP => old.wrapping_add(1),
        GL_DECR_WRAP => old.wrapping_sub(1),
        _ => old,
    };
    let m = write_mask as u8;
    (old & !m) | (new & m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_op() {
        assert_eq!(apply(GL_KEEP, 7, 3, !0), 7);
        assert_eq!(apply(GL_ZERO, 7, 3, !0), 0);
        assert_eq!(apply(GL_REPLACE, 7, 3, !0), 3);
        assert_eq!(apply(GL_REPLACE, 7, 300, !0), 255);
        assert_eq!(apply(GL_INCR, 255, 0, !0), 255);
        assert_eq!(apply(GL_INCR, 7, 0, !0), 8);
        assert_eq!(apply(GL_DECR, 0, 0, !0), 0);
        assert_eq!(apply(GL_DECR, 7, 0, !0), 6);
        assert_eq!(apply(GL_INVERT, 0x0f, 0, !0), 0xf0);
        assert_eq!(apply(GL_INCR_WRAP, 255, 0, !0), 0);
        assert_eq!(apply(GL_DECR_WRAP, 0, 0, !0), 255);
        assert_eq!(apply(GL_INVERT, 0x0f, 0, 0x3c), 0x33);
    }
}
