//! Fast span kernels for the common states: no texture, fog, colour sum, alpha/stencil test,
//! blending, logic op or stipple, all colour channels written into one buffer, depth test
//! off or any of the 8 functions with or without depth writes, flat or smooth (and
//! perspective-correct) colour. A small key of that state picks a monomorphized kernel;
//! everything else takes the generic path, which gives the same pixels.
//!
//! Kernels work on LANES pixels of a span at a time with plain lane arrays, compiled per SIMD
//! level through `simd::Level::dispatch`; every lane does the same f32 operations in the same
//! order as the generic path, so all levels give identical bits.

#![allow(clippy::needless_range_loop)] // lane loops index several arrays alike

use super::setup::TriSetup;
use super::tile_tri::{tile_index, TilePlane, TileTri};
use super::RenderState;
use crate::enums::*;
use crate::fragment::to_u8;
use crate::framebuffer::{Tile, TILE_SIZE};

/// Pixels processed together (one AVX-512 register of f32).
pub const LANES: usize = 16;

/// Depth comparison as a const-generic parameter: 0 = depth test off.
const D_OFF: u32 = 0;

/// The depth test, folded at compile time for a const function.
#[inline(always)]
fn depth_pass<const DF: u32>(z: u32, d: u32) -> bool {
    crate::fragment::compare::compare(DF, z, d)
}

/// Whether the fast kernels apply to this state; the buffer index drawn into when they do.
fn fast_buffer(st: &RenderState, t: &Tile) -> Option<usize> {
    let simple = st.texture.is_none()
        && !st.color_sum
        && st.fog.is_none()
        && st.alpha_test.is_none()
        && (st.stencil.is_none() || st.stencil_bits == 0)
        && st.blend.is_none()
        && st.logic_op.is_none()
        && st.polygon_stipple.is_none()
        && st.color_mask == [true; 4]
        && st.depth_bits <= 24;
    if !simple {
        return None;
    }
    match (st.draw_front, st.draw_back && !t.color[1].is_empty()) {
        (true, false) => Some(0),
        (false, true) => Some(1),
        _ => None,
    }
}

/// Runs a fast kernel if one applies; returns the fragments that passed the depth test.
pub fn try_fast(st: &RenderState, tri: &TriSetup, tt: &TileTri, t: &mut Tile) -> Option<u64> {
    let buf = fast_buffer(st, t)?;
    let df = match st.depth_func {
        Some(f) if st.depth_bits > 0 => f,
        _ => D_OFF,
    };
    let dw = df != D_OFF && st.depth_mask;
    let (tx0, ty0) = (t.x0, t.y0);
    let zmax = crate::framebuffer::FramebufferConfig {
        depth_bits: st.depth_bits,
        ..Default::default()
    }
    .depth_max();
    let k = Span {
        tt,
        z: TilePlane::new(&tri.z, tx0, ty0),
        color: tri.color.each_ref().map(|p| TilePlane::new(p, tx0, ty0)),
        w: tri.w.as_ref().map(|p| TilePlane::new(p, tx0, ty0)),
        flat: tri
            .flat
            .map(|c| to_u8(c[0]) | to_u8(c[1]) << 8 | to_u8(c[2]) << 16 | to_u8(c[3]) << 24),
        zmax,
        x0: tx0,
        y0: ty0,
        buf,
        tile: t,
    };
    macro_rules! go {
        ($df:expr) => {
            match (dw, k.flat.is_some(), k.w.is_some()) {
                (false, true, _) => st.level.dispatch(Kernel::<$df, false, 0> { s: k }),
                (true, true, _) => st.level.dispatch(Kernel::<$df, true, 0> { s: k }),
                (false, false, false) => st.level.dispatch(Kernel::<$df, false, 1> { s: k }),
                (true, false, false) => st.level.dispatch(Kernel::<$df, true, 1> { s: k }),
                (false, false, true) => st.level.dispatch(Kernel::<$df, false, 2> { s: k }),
                (true, false, true) => st.level.dispatch(Kernel::<$df, true, 2> { s: k }),
            }
        };
    }
    Some(match df {
        GL_LESS => go!(GL_LESS),
        GL_LEQUAL => go!(GL_LEQUAL),
        GL_GREATER => go!(GL_GREATER),
        GL_GEQUAL => go!(GL_GEQUAL),
        GL_EQUAL => go!(GL_EQUAL),
        GL_NOTEQUAL => go!(GL_NOTEQUAL),
        GL_NEVER => go!(GL_NEVER),
        GL_ALWAYS => go!(GL_ALWAYS),
        _ => go!(D_OFF),
    })
}

struct Span<'a> {
    tt: &'a TileTri,
    z: TilePlane,
    color: [TilePlane; 4],
    w: Option<TilePlane>,
    flat: Option<u32>,
    zmax: u32,
    x0: i32,
    y0: i32,
    buf: usize,
    tile: &'a mut Tile,
}

/// DF: depth function (0: off); DW: depth writes; SHADE: 0 flat, 1 smooth, 2 smooth with
/// perspective division.
struct Kernel<'a, const DF: u32, const DW: bool, const SHADE: u8> {
    s: Span<'a>,
}

/// The per-pixel constants of a kernel, copied out of the tile's data so the compiler keeps
/// them in registers.
#[derive(Clone, Copy)]
struct Steps {
    zdx: f32,
    cdx: [f32; 4],
    wdx: f32,
    zmax: u32,
    flat: u32,
}

/// Lane offsets 0, 1, 2, ... as floats.
const OFFS: [f32; LANES] = {
    let mut o = [0.0; LANES];
    let mut i = 0;
    while i < LANES {
        o[i] = i as f32;
        i += 1;
    }
    o
};

/// Depth-buffer values and colours of LANES consecutive pixels starting at tile column
/// `rx0` in a row whose plane values start at `zr`, `cr`, `wr` (the generic path's
/// arithmetic, for depth buffers of at most 24 bits), written one operation at a time over
/// all lanes (structure of arrays) so that each loop becomes vector instructions.
#[inline(always)]
fn block<const SHADE: u8>(
    k: Steps,
    rx0: f32,
    zr: f32,
    cr: [f32; 4],
    wr: f32,
) -> ([u32; LANES], [u32; LANES]) {
    let mut rx = [0f32; LANES];
    for j in 0..LANES {
        rx[j] = rx0 + OFFS[j];
    }
    let mut zi = [0u32; LANES];
    for j in 0..LANES {
        let z = (zr + k.zdx * rx[j]).max(0.0) + 0.5;
        zi[j] = (simd::f32_to_i32(z) as u32).min(k.zmax);
    }
    let mut c = [k.flat; LANES];
    if SHADE != 0 {
        let mut inv = [1f32; LANES];
        if SHADE == 2 {
            for j in 0..LANES {
                inv[j] = 1.0 / (wr + k.wdx * rx[j]);
            }
        }
        let chan = |ch: usize| {
            let mut out = [0u32; LANES];
            for j in 0..LANES {
                let mut v = cr[ch] + k.cdx[ch] * rx[j];
                if SHADE == 2 {
                    v *= inv[j];
                }
                out[j] = to_u8(v);
            }
            out
        };
        let (r, g, b, a) = (chan(0), chan(1), chan(2), chan(3));
        for j in 0..LANES {
            c[j] = r[j] | g[j] << 8 | b[j] << 16 | a[j] << 24;
        }
    }
    (zi, c)
}

/// The depth test and the writes of one block's active lanes at index `i0` of the tile's
/// colour and depth buffers; returns the lanes that passed.
#[inline(always)]
fn write_block<const DF: u32, const DW: bool>(
    color: &mut [u32],
    depth: &mut [u32],
    i0: usize,
    zs: &[u32; LANES],
    cs: &[u32; LANES],
    active: &[bool; LANES],
) -> u64 {
    // Lane masks as all-ones words: selects become bit operations, never branches.
    let col: &mut [u32; LANES] = (&mut color[i0..i0 + LANES]).try_into().unwrap();
    let mut m = [0u32; LANES];
    if DF == D_OFF {
        for j in 0..LANES {
            m[j] = (active[j] as u32).wrapping_neg();
        }
    } else {
        let dep: &mut [u32; LANES] = (&mut depth[i0..i0 + LANES]).try_into().unwrap();
        for j in 0..LANES {
            m[j] = ((active[j] & depth_pass::<DF>(zs[j], dep[j])) as u32).wrapping_neg();
        }
        if DW {
            for j in 0..LANES {
                dep[j] = (zs[j] & m[j]) | (dep[j] & !m[j]);
            }
        }
    }
    let mut count = 0u32;
    for j in 0..LANES {
        col[j] = (cs[j] & m[j]) | (col[j] & !m[j]);
        count += m[j] & 1;
    }
    count as u64
}

impl<const DF: u32, const DW: bool, const SHADE: u8> simd::Kernel for Kernel<'_, DF, DW, SHADE> {
    type Output = u64;

    #[inline(always)]
    fn run(self) -> u64 {
        let mut passed = 0u64;
        let tt = self.s.tt;
        let (x0, y0, buf) = (self.s.x0, self.s.y0, self.s.buf);
        let mut color_buf = std::mem::take(&mut self.s.tile.color[buf]);
        let mut depth_buf = std::mem::take(&mut self.s.tile.depth);
        let k = Steps {
            zdx: self.s.z.dx,
            cdx: self.s.color.map(|p| p.dx),
            wdx: self.s.w.map(|p| p.dx).unwrap_or(0.0),
            zmax: self.s.zmax,
            flat: self.s.flat.unwrap_or(0),
        };
        // Narrow triangles: one block per row at a fixed start, edges tested per lane.
        let nstart = tt.x0.min(x0 + TILE_SIZE as i32 - LANES as i32);
        for py in tt.y0..tt.y1 {
            let ry = (py - y0) as f32;
            let row = tile_index(self.s.tile, x0, py);
            if tt.narrow {
                let (lo, hi) = (tt.x0 - nstart, tt.x1 - nstart);
                let mut active = [false; LANES];
                for j in 0..LANES {
                    active[j] = (j as i32) >= lo && (j as i32) < hi;
                }
                for e in &tt.edges[..tt.n_edges] {
                    let er = e.at(nstart as i64, py as i64) as i32;
                    let ea = e.a as i32;
                    for j in 0..LANES {
                        active[j] &= er + ea * j as i32 >= 0;
                    }
                }
                if !active.iter().any(|&a| a) {
                    continue;
                }
                let zr = self.s.z.row(ry);
                let cr = self.s.color.map(|p| p.row(ry));
                let wr = self.s.w.map(|p| p.row(ry)).unwrap_or(1.0);
                let i0 = row + (nstart - x0) as usize;
                let (zs, cs) = block::<SHADE>(k, (nstart - x0) as f32, zr, cr, wr);
                passed +=
                    write_block::<DF, DW>(&mut color_buf, &mut depth_buf, i0, &zs, &cs, &active);
                continue;
            }
            let (s0, s1) = tt.span(py);
            if s0 >= s1 {
                continue;
            }
            let zr = self.s.z.row(ry);
            let cr = self.s.color.map(|p| p.row(ry));
            let wr = self.s.w.map(|p| p.row(ry)).unwrap_or(1.0);
            let mut px = s0;
            while px < s1 {
                let n = (s1 - px).min(LANES as i32);
                // The block starts at px unless that would run past the tile's row; lanes
                // outside [lo, hi) are masked off.
                let start = px.min(x0 + TILE_SIZE as i32 - LANES as i32);
                let (lo, hi) = (px - start, px - start + n);
                let i0 = row + (start - x0) as usize;
                let (zs, cs) = block::<SHADE>(k, (start - x0) as f32, zr, cr, wr);
                let mut active = [false; LANES];
                for j in 0..LANES {
                    active[j] = (j as i32) >= lo && (j as i32) < hi;
                }
                passed +=
                    write_block::<DF, DW>(&mut color_buf, &mut depth_buf, i0, &zs, &cs, &active);
                px += n;
            }
        }
        self.s.tile.color[buf] = color_buf;
        self.s.tile.depth = depth_buf;
        passed
    }
}
