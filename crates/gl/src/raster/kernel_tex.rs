//! The fast kernel for textured triangles: the states `kernel` draws (no fog, colour sum,
//! alpha/stencil test, blending, logic op or stipple; all channels into one buffer; any
//! depth test) plus one texture unit that `texture::fast::FastTex` describes (a 2D RGBA8
//! texture, REPEAT or CLAMP_TO_EDGE, any filter with or without mipmaps, REPLACE, MODULATE
//! or DECAL; spec 3.8.7-3.8.9, 3.8.13). Everything else stays on the generic path.
//!
//! Why: the generic path shades a fragment at a time (~430 instructions per textured
//! fragment), branching on every texture mode per fragment. This kernel draws each tile's
//! run of triangles with one state by exact row spans (`TileTri::span`) in blocks of LANES
//! pixels of a row, depth-tests a block before texturing it (a block hidden by the depth
//! test samples nothing), and samples on lane arrays compiled per SIMD level.
//!
//! The pixels are the generic path's, at every SIMD level: each lane evaluates the same
//! f32 expressions in the same order as `tile_tri::generic` (depth as
//! `tile_tri::depth_value` converts it, s, t, q and colour through 1/w, the finite differences one
//! pixel right and up for λ, the division by q of `Sampler::sample`), and `FastTex` samples
//! and applies the texture function by the generic sampler's own formulas.

#![allow(clippy::needless_range_loop)] // lane loops index several arrays alike

use super::kernel::{self, FastKey, LANES};
use super::setup::TriSetup;
use super::tile_tri::{self, BlockFn, TilePlane, TileTri};
use super::{BinEntry, RenderState};
use crate::fragment::to_u8;
use crate::framebuffer::{Tile, TILE_SIZE};
use crate::texture::fast::{FastTex, Lanes4};
use lanes::{any, inv_w, lanes, Shade};

#[path = "kernel_lanes.rs"]
pub(super) mod lanes;

/// The key of the textured kernel for this state, None when it needs another path.
pub fn tex_key(st: &RenderState, t: &Tile) -> Option<FastKey> {
    let fast = st.texture.as_ref()?.fast()?;
    if st.tex_units != 1 << fast.unit {
        return None;
    }
    kernel::key_any_texture(st, t)
}

/// Draws the triangles of `items` (bin entries of `tris`, binned with the state `key` was
/// made for by `tex_key`) into `t`; returns the fragments that passed the depth test.
pub fn draw_run(
    st: &RenderState,
    key: FastKey,
    tris: &[Option<TriSetup>],
    items: &[BinEntry],
    t: &mut Tile,
) -> u64 {
    let Some(fast) = st.texture.as_ref().and_then(|s| s.fast()) else {
        return 0;
    };
    st.level.dispatch(Run {
        st,
        fast,
        key,
        tris,
        items,
        tile: t,
    })
}

struct Run<'a> {
    st: &'a RenderState,
    fast: &'a FastTex,
    key: FastKey,
    tris: &'a [Option<TriSetup>],
    items: &'a [BinEntry],
    tile: &'a mut Tile,
}

/// One triangle's planes relative to the tile's first pixel.
struct Planes {
    z: TilePlane,
    /// 1/w when perspective-correct.
    w: Option<TilePlane>,
    shade: Shade,
    /// s, t and q of the texture unit (times 1/w when perspective-correct).
    tex: [TilePlane; 3],
}

/// What the blocks of a run share: the buffers taken out of the tile and the state.
struct Ctx<'a> {
    fast: &'a FastTex,
    /// The SIMD level the run is compiled for (its texel gathers).
    level: simd::Level,
    color: Vec<u32>,
    depth: Vec<u32>,
    x0: i32,
    y0: i32,
    /// Depth test bits: 1 passes incoming < stored, 2 equal, 4 greater (GL_NEVER + bits
    /// is the function); None: no depth test.
    depth_bits: Option<u32>,
    dw: bool,
    zmax: u32,
    /// Fragments the generic path drew for triangles without texture coordinates.
    passed: u64,
    /// Fragments that passed, per lane (summed once per run, as `kernel` counts them).
    passed_lanes: [u32; LANES],
}

impl simd::Kernel for Run<'_> {
    type Output = u64;

    #[inline(always)]
    fn run(self) -> u64 {
        let buf = self.key.buf;
        let mut c = Ctx {
            fast: self.fast,
            level: self.st.level,
            color: std::mem::take(&mut self.tile.color[buf]),
            depth: std::mem::take(&mut self.tile.depth),
            x0: self.tile.x0,
            y0: self.tile.y0,
            depth_bits: (self.key.df != 0)
                .then(|| self.key.df.wrapping_sub(crate::enums::GL_NEVER)),
            dw: self.key.dw,
            zmax: self.key.zmax,
            passed: 0,
            passed_lanes: [0; LANES],
        };
        let unit = self.fast.unit;
        for e in self.items {
            let Some(tri) = &self.tris[e.item as usize] else {
                continue;
            };
            let Some(tt) = TileTri::new(tri, self.tile) else {
                continue;
            };
            let Some(extra) = tri.extra.as_deref() else {
                // Setup interpolates texture coordinates for every textured state; should a
                // triangle lack them, the generic path draws it.
                self.tile.color[buf] = std::mem::take(&mut c.color);
                self.tile.depth = std::mem::take(&mut c.depth);
                c.passed += tile_tri::draw(self.st, tri, self.tile);
                c.color = std::mem::take(&mut self.tile.color[buf]);
                c.depth = std::mem::take(&mut self.tile.depth);
                continue;
            };
            let tp = |p| TilePlane::new(p, c.x0, c.y0);
            let w = tri.w.as_ref().map(tp);
            let p = Planes {
                z: tp(&tri.z),
                w,
                shade: Shade::new(tri, c.x0, c.y0),
                tex: [0, 1, 3].map(|i| tp(&extra.tex[unit][i])),
            };
            let x0 = c.x0;
            tt.for_each_block::<LANES, _, _>(x0, &mut c, &p);
        }
        self.tile.color[buf] = c.color;
        self.tile.depth = c.depth;
        c.passed + c.passed_lanes.iter().map(|&n| n as u64).sum::<u64>()
    }
}

impl BlockFn<Planes> for Ctx<'_> {
    #[inline(always)]
    fn block(&mut self, p: &Planes, start: i32, py: i32, lo: i32, hi: i32) {
        block(self, p, start, py, lo, hi)
    }
}

/// Draws the pixels [lo, hi) of the block of LANES pixels of row `py` starting at window
/// column `start`.
#[inline(always)]
fn block(c: &mut Ctx, p: &Planes, start: i32, py: i32, lo: i32, hi: i32) {
    let ry = (py - c.y0) as f32;
    let cx = start - c.x0;
    // Lane masks are u32 (all ones: drawn), not bools, which compilers pack into mask
    // registers and unpack through memory around every use.
    let rx = lanes::columns(cx);
    let mut m = [0u32; LANES];
    for j in 0..LANES {
        let k = j as i32;
        m[j] = !(((k - lo) | (hi - 1 - k)) >> 31) as u32;
    }
    let i0 = (py - c.y0) as usize * TILE_SIZE + cx as usize;
    let mut zs = [0u32; LANES];
    if let Some(bits) = c.depth_bits {
        // Depth buffers of at most 24 bits (the key's condition).
        zs = lanes::depth(&lanes(&p.z, ry, &rx), c.zmax);
        let dep = &c.depth[i0..i0 + LANES];
        // All ones for the orderings the function passes.
        let want = |b: u32| (bits & b != 0) as u32 * !0;
        let (lt, eq, gt) = (want(1), want(2), want(4));
        for j in 0..LANES {
            let (z, d) = (zs[j] as i32, dep[j] as i32);
            // Both below 2^24: the sign of the difference orders them.
            let (l, g) = (
                (z.wrapping_sub(d) >> 31) as u32,
                (d.wrapping_sub(z) >> 31) as u32,
            );
            m[j] &= (lt & l) | (eq & !(l | g)) | (gt & g);
        }
    }
    if !any(&m) {
        return;
    }
    let fast = c.fast;
    let inv = inv_w(&p.w, ry, &rx);
    let [sp, tp, qp] = &p.tex;
    let tc = lanes::tex_coords(fast, [sp, tp, qp], &p.w, ry, &rx, &inv);
    let sh = &p.shade;
    let mut words = [0u32; LANES];
    if let Some(keep) = fast.copied_bits() {
        // The texels themselves (REPLACE of NEAREST texels): no conversion to floats and
        // back; an RGB texture keeps the fragment's alpha.
        let t = fast.nearest_words(c.level, &tc.s, &tc.t);
        let a = if keep == !0 {
            [0f32; LANES]
        } else {
            sh.channel(3, start, py, ry, &rx, &inv)
        };
        for j in 0..LANES {
            words[j] = (t[j] & keep) | (to_u8(a[j]) << 24 & !keep);
        }
    } else {
        let cs = fast.sample_at(c.level, &tc.s, &tc.t, &tc.lod);
        let cf: Lanes4<LANES> = [
            sh.channel(0, start, py, ry, &rx, &inv),
            sh.channel(1, start, py, ry, &rx, &inv),
            sh.channel(2, start, py, ry, &rx, &inv),
            sh.channel(3, start, py, ry, &rx, &inv),
        ];
        let out = fast.apply_unclamped(&cf, &cs);
        for j in 0..LANES {
            words[j] = to_u8(out[0][j])
                | to_u8(out[1][j]) << 8
                | to_u8(out[2][j]) << 16
                | to_u8(out[3][j]) << 24;
        }
    }
    let dst = &mut c.color[i0..i0 + LANES];
    for j in 0..LANES {
        dst[j] = (words[j] & m[j]) | (dst[j] & !m[j]);
        c.passed_lanes[j] = c.passed_lanes[j].wrapping_sub(m[j]);
    }
    if c.depth_bits.is_some() && c.dw {
        let dep = &mut c.depth[i0..i0 + LANES];
        for j in 0..LANES {
            dep[j] = (zs[j] & m[j]) | (dep[j] & !m[j]);
        }
    }
}

#[cfg(test)]
#[path = "kernel_tex_tests.rs"]
mod tests;
