//! Fast span kernels for the common states: no texture, fog, colour sum, alpha/stencil test,
//! blending, logic op or stipple, all colour channels written into one buffer, depth test
//! off or any of the 8 functions with or without depth writes, flat or smooth (and
//! perspective-correct) colour. A small key of that state picks a monomorphized kernel;
//! everything else takes the generic path, which gives the same pixels.
//!
//! Kernels work on LANES pixels of a span at a time with plain lane arrays, compiled per SIMD
//! level through `simd::Level::dispatch`; every lane does the same f32 operations in the same
//! order as the generic path, so all levels give identical bits.

use super::setup::TriSetup;
use super::tile_tri::{depth_value, tile_index, TilePlane, TileTri};
use super::RenderState;
use crate::enums::*;
use crate::fragment::to_u8;
use crate::framebuffer::Tile;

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

impl<const DF: u32, const DW: bool, const SHADE: u8> Kernel<'_, DF, DW, SHADE> {
    /// Depth-buffer value and colour of the pixel at tile column `rx` in a row whose plane
    /// values start at `zr`, `cr`, `wr`: the one formula every lane and the tail use.
    #[inline(always)]
    fn pixel(&self, rx: f32, zr: f32, cr: &[f32; 4], wr: f32) -> (u32, u32) {
        let s = &self.s;
        let z = depth_value(zr + s.z.dx * rx, s.zmax);
        let c = match SHADE {
            0 => s.flat.unwrap_or(0),
            1 => {
                let ch = |i: usize| to_u8(cr[i] + s.color[i].dx * rx);
                ch(0) | ch(1) << 8 | ch(2) << 16 | ch(3) << 24
            }
            _ => {
                let w = s.w.unwrap_or_default();
                let inv = 1.0 / (wr + w.dx * rx);
                let ch = |i: usize| to_u8((cr[i] + s.color[i].dx * rx) * inv);
                ch(0) | ch(1) << 8 | ch(2) << 16 | ch(3) << 24
            }
        };
        (z, c)
    }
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
        for py in tt.y0..tt.y1 {
            let (s0, s1) = tt.span(py);
            if s0 >= s1 {
                continue;
            }
            let ry = (py - y0) as f32;
            let zr = self.s.z.row(ry);
            let cr = self.s.color.map(|p| p.row(ry));
            let wr = self.s.w.map(|p| p.row(ry)).unwrap_or(1.0);
            let row = tile_index(self.s.tile, x0, py);
            let mut px = s0;
            while px + LANES as i32 <= s1 {
                let i0 = row + (px - x0) as usize;
                let rx0 = (px - x0) as f32;
                let mut zs = [0u32; LANES];
                let mut cs = [0u32; LANES];
                for j in 0..LANES {
                    let (z, c) = self.pixel(rx0 + j as f32, zr, &cr, wr);
                    zs[j] = z;
                    cs[j] = c;
                }
                let col: &mut [u32; LANES] = (&mut color_buf[i0..i0 + LANES]).try_into().unwrap();
                if DF == D_OFF {
                    *col = cs;
                    passed += LANES as u64;
                } else {
                    let dep: &mut [u32; LANES] =
                        (&mut depth_buf[i0..i0 + LANES]).try_into().unwrap();
                    let mut n = 0u32;
                    for j in 0..LANES {
                        let pass = depth_pass::<DF>(zs[j], dep[j]);
                        n += pass as u32;
                        col[j] = if pass { cs[j] } else { col[j] };
                        if DW {
                            dep[j] = if pass { zs[j] } else { dep[j] };
                        }
                    }
                    passed += n as u64;
                }
                px += LANES as i32;
            }
            while px < s1 {
                let i = row + (px - x0) as usize;
                let (z, c) = self.pixel((px - x0) as f32, zr, &cr, wr);
                let pass = DF == D_OFF || depth_pass::<DF>(z, depth_buf[i]);
                if pass {
                    color_buf[i] = c;
                    if DW {
                        depth_buf[i] = z;
                    }
                    passed += 1;
                }
                px += 1;
            }
        }
        self.s.tile.color[buf] = color_buf;
        self.s.tile.depth = depth_buf;
        passed
    }
}
