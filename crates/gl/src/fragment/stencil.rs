//! Stencil operations (spec 4.1.5): KEEP, ZERO, REPLACE, INCR (saturating), DECR
//! (saturating), INVERT, INCR_WRAP and DECR_WRAP (GL 1.4), written under the stencil
//! writemask. Values are `bits` wide (8 here).

use super::compare::compare;
use crate::enums::*;
use crate::raster::StencilState;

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

/// The stencil test, depth test and their updates (spec 4.1.5-4.1.6) for `N` consecutive
/// pixels of a tile row, in `fragment::process`'s order: a stencil failure applies `fail`, a
/// depth failure `zfail`, passing both `zpass` and writes the depth when the depth write mask
/// is on. `live` is all ones for lanes holding a fragment (the others are left untouched);
/// `depth` is the depth function and write mask when the depth test is on (None: it passes);
/// `z` and `depth_buf` are in depth-buffer units. Returns all ones for the lanes passing both.
#[inline(always)]
pub fn stencil_depth_lanes<const N: usize>(
    s: &StencilState,
    depth: Option<(u32, bool)>,
    live: &[u32; N],
    z: &[u32; N],
    stencil: &mut [u8; N],
    depth_buf: &mut [u32; N],
) -> [u32; N] {
    let m = s.value_mask & 0xff;
    let r = s.reference.clamp(0, 255) as u32 & m;
    let mut pass = [0; N];
    for l in 0..N {
        if live[l] == 0 {
            continue;
        }
        let op = if !compare(s.func, r, stencil[l] as u32 & m) {
            s.fail
        } else if matches!(depth, Some((f, _)) if !compare(f, z[l], depth_buf[l])) {
            s.zfail
        } else {
            if let Some((_, true)) = depth {
                depth_buf[l] = z[l];
            }
            pass[l] = !0;
            s.zpass
        };
        stencil[l] = apply(op, stencil[l], s.reference, s.write_mask);
    }
    pass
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
