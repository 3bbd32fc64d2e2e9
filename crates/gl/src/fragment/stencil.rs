//! Stencil operations (spec 4.1.5): KEEP, ZERO, REPLACE, INCR (saturating), DECR
//! (saturating), INVERT, INCR_WRAP and DECR_WRAP (GL 1.4), written under the stencil
//! writemask. Values are `bits` wide (8 here).
//!
//! `apply` is one operation on one value. `stencil_depth_lanes` runs the stencil test, the
//! depth test (4.1.6) and their updates for a row of `N` pixels in the block kernels, with
//! every operation and function turned into per-call constants (`StencilOp`, `CompareMask`)
//! so that the lane loop has no branch and vectorizes.

use crate::compare::CompareMask;
use crate::enums::*;
use crate::render_state::StencilState;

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

/// A stencil operation as arithmetic on an 8-bit value: `(old & keep) ^ flip`, plus `add`,
/// clamped to `lo..=hi` (the saturating INCR and DECR), wrapped to 8 bits. Equal to `apply`
/// without the writemask.
#[derive(Clone, Copy, Debug)]
struct StencilOp {
    keep: i32,
    flip: i32,
    add: i32,
    lo: i32,
    hi: i32,
}

impl StencilOp {
    #[inline(always)]
    fn new(op: u32, reference: i32) -> Self {
        const WRAP: (i32, i32) = (i32::MIN, i32::MAX);
        const SAT: (i32, i32) = (0, 255);
        let (keep, flip, add, (lo, hi)) = match op {
            GL_ZERO => (0, 0, 0, WRAP),
            GL_REPLACE => (0, reference.clamp(0, 255), 0, WRAP),
            GL_INCR => (0xff, 0, 1, SAT),
            GL_DECR => (0xff, 0, -1, SAT),
            GL_INVERT => (0xff, 0xff, 0, WRAP),
            GL_INCR_WRAP => (0xff, 0, 1, WRAP),
            GL_DECR_WRAP => (0xff, 0, -1, WRAP),
            _ => (0xff, 0, 0, WRAP),
        };
        StencilOp {
            keep,
            flip,
            add,
            lo,
            hi,
        }
    }

    #[inline(always)]
    fn apply(self, old: i32) -> i32 {
        (((old & self.keep) ^ self.flip) + self.add)
            .max(self.lo)
            .min(self.hi)
            & 0xff
    }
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
    // glStencilOp(GL_KEEP, GL_KEEP, op), the common form, is compiled without the failure ops.
    if s.fail == GL_KEEP && s.zfail == GL_KEEP {
        StencilDepth::new::<true>(s, depth).run::<N, true>(live, z, stencil, depth_buf)
    } else {
        StencilDepth::new::<false>(s, depth).run::<N, false>(live, z, stencil, depth_buf)
    }
}

/// The stencil and depth state of `stencil_depth_lanes` as per-call constants.
struct StencilDepth {
    value_mask: i32,
    reference: i32,
    write_mask: i32,
    func: CompareMask,
    depth_func: CompareMask,
    depth_write: u32,
    fail: StencilOp,
    zfail: StencilOp,
    zpass: StencilOp,
}

impl StencilDepth {
    #[inline(always)]
    fn new<const KEEP_FAILS: bool>(s: &StencilState, depth: Option<(u32, bool)>) -> Self {
        let value_mask = (s.value_mask & 0xff) as i32;
        let (depth_func, depth_write) = match depth {
            Some((f, w)) => (CompareMask::new(f), 0u32.wrapping_sub(w as u32)),
            None => (CompareMask::new(GL_ALWAYS), 0),
        };
        StencilDepth {
            value_mask,
            reference: s.reference.clamp(0, 255) & value_mask,
            write_mask: (s.write_mask & 0xff) as i32,
            func: CompareMask::new(s.func),
            depth_func,
            depth_write,
            fail: StencilOp::new(if KEEP_FAILS { GL_KEEP } else { s.fail }, s.reference),
            zfail: StencilOp::new(if KEEP_FAILS { GL_KEEP } else { s.zfail }, s.reference),
            zpass: StencilOp::new(s.zpass, s.reference),
        }
    }

    /// The lane loop; `KEEP_FAILS`: `fail` and `zfail` are GL_KEEP.
    #[inline(always)]
    fn run<const N: usize, const KEEP_FAILS: bool>(
        &self,
        live: &[u32; N],
        z: &[u32; N],
        stencil: &mut [u8; N],
        depth: &mut [u32; N],
    ) -> [u32; N] {
        let (vm, wm) = (self.value_mask, self.write_mask);
        let mut pass = [0; N];
        for l in 0..N {
            let old = stencil[l] as i32;
            let sp = self.func.test(self.reference, old & vm) & live[l];
            let dp = self.depth_func.test(z[l], depth[l]);
            let (sf, zf, zp) = (!sp & live[l], sp & !dp, sp & dp);
            let new = if KEEP_FAILS {
                (self.zpass.apply(old) & zp as i32) | (old & !zp as i32)
            } else {
                (self.fail.apply(old) & sf as i32)
                    | (self.zfail.apply(old) & zf as i32)
                    | (self.zpass.apply(old) & zp as i32)
                    | (old & !live[l] as i32)
            };
            stencil[l] = ((old & !wm) | (new & wm)) as u8;
            let dw = zp & self.depth_write;
            depth[l] = (z[l] & dw) | (depth[l] & !dw);
            pass[l] = zp;
        }
        pass
    }
}

/// Every operation, and a value no setter lets through (which behaves as GL_KEEP).
#[cfg(test)]
pub const EVERY_OP: [u32; 9] = [
    GL_KEEP,
    GL_ZERO,
    GL_REPLACE,
    GL_INCR,
    GL_DECR,
    GL_INVERT,
    GL_INCR_WRAP,
    GL_DECR_WRAP,
    0x1234,
];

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

    #[test]
    fn arithmetic_form_is_apply() {
        for op in EVERY_OP {
            for reference in [-5, 0, 1, 77, 255, 256, i32::MIN, i32::MAX] {
                let f = StencilOp::new(op, reference);
                for old in 0..=255u8 {
                    let want = apply(op, old, reference, 0xff);
                    assert_eq!(
                        f.apply(old as i32),
                        want as i32,
                        "{op:#x} {reference} {old}"
                    );
                }
            }
        }
    }
}
