//! Rasterizing one set-up triangle inside one tile (spec 3.5.1): the edges that cross the
//! tile give each row's span of covered pixels exactly (integer arithmetic, no per-pixel edge
//! tests); edges that contain the whole tile are skipped (whole-tile trivial accept), and a
//! tile outside any edge is rejected at once. This module's `draw` is the generic path
//! (every attribute per fragment, then `fragment`), used when the state allows no fast kernel
//! (`kernel`, which uses `TileTri` too).
//!
//! Attribute values are evaluated relative to the tile's first pixel: base (f64 at setup
//! precision) + dy * row + dx * column in f32, the same arithmetic in the kernels and the
//! generic path and at every SIMD level.

use super::setup::{Edge, FixedPlane, Plane, TriSetup};
use super::RenderState;
use crate::fragment::{self, Attrs};
use crate::framebuffer::Tile;

/// A plane reduced to f32 relative to a tile's first pixel centre.
#[derive(Clone, Copy, Debug, Default)]
pub struct TilePlane {
    pub base: f32,
    pub dx: f32,
    pub dy: f32,
}

impl TilePlane {
    pub fn new(p: &Plane, tx0: i32, ty0: i32) -> TilePlane {
        TilePlane {
            base: p.at(tx0, ty0) as f32,
            dx: p.dx as f32,
            dy: p.dy as f32,
        }
    }
    /// Value at the start of tile row `ry`.
    #[inline(always)]
    pub fn row(&self, ry: f32) -> f32 {
        self.base + self.dy * ry
    }
}

/// The part of a triangle inside a tile: clipped rectangle and the edges still to test.
pub struct TileTri {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
    pub edges: [Edge; 3],
    pub n_edges: usize,
    /// At most `kernel::LANES` pixels wide with edge values that fit i32 anywhere within
    /// LANES pixels of the rectangle (corner values below 2^29, steps below 2^23): the fast
    /// kernels then test edges per lane instead of computing spans.
    pub narrow: bool,
}

impl TileTri {
    /// None when the triangle covers nothing in the tile.
    pub fn new(tri: &TriSetup, t: &Tile) -> Option<TileTri> {
        let x0 = tri.bbox[0].max(t.x0);
        let y0 = tri.bbox[1].max(t.y0);
        let x1 = tri.bbox[2].min(t.x0 + t.w as i32);
        let y1 = tri.bbox[3].min(t.y0 + t.h as i32);
        if x0 >= x1 || y0 >= y1 {
            return None;
        }
        let mut edges = [Edge { a: 0, b: 0, c: 0 }; 3];
        let mut n_edges = 0;
        let mut narrow = x1 - x0 <= super::kernel::LANES as i32;
        let corners = [(x0, y0), (x1 - 1, y0), (x0, y1 - 1), (x1 - 1, y1 - 1)];
        for e in &tri.edges {
            let mut inside = 0;
            for (x, y) in corners {
                let v = e.at(x as i64, y as i64);
                inside += (v >= 0) as u32;
                narrow &= v.abs() < 1 << 29;
            }
            narrow &= e.a.abs() < 1 << 23 && e.b.abs() < 1 << 23;
            match inside {
                0 => return None,
                4 => {}
                _ => {
                    edges[n_edges] = *e;
                    n_edges += 1;
                }
            }
        }
        Some(TileTri {
            x0,
            y0,
            x1,
            y1,
            edges,
            n_edges,
            narrow,
        })
    }

    /// The covered pixels of row `py` as [s0, s1).
    #[inline(always)]
    pub fn span(&self, py: i32) -> (i32, i32) {
        let (mut s0, mut s1) = (self.x0 as i64, self.x1 as i64);
        for e in &self.edges[..self.n_edges] {
            let (a, b) = e.span(py as i64, s0, s1);
            s0 = a;
            s1 = b;
        }
        (s0 as i32, s1.max(s0) as i32)
    }
}

/// Draws `tri` into tile `t` by the generic path; returns the number of fragments that
/// passed the depth test.
pub fn draw(st: &RenderState, tri: &TriSetup, t: &mut Tile) -> u64 {
    let Some(tt) = TileTri::new(tri, t) else {
        return 0;
    };
    generic(st, tri, &tt, t)
}

/// The generic path: every attribute interpolated per fragment, then `fragment::shade` and
/// `fragment::process`.
fn generic(st: &RenderState, tri: &TriSetup, tt: &TileTri, t: &mut Tile) -> u64 {
    let (tx0, ty0) = (t.x0, t.y0);
    let tp = |p: &Plane| TilePlane::new(p, tx0, ty0);
    let z = tp(&tri.z);
    let color = tri.color.each_ref().map(tp);
    let w = tri.w.as_ref().map(tp);
    let extra = tri.extra.as_ref().map(|e| {
        (
            e.secondary.each_ref().map(tp),
            tp(&e.fog),
            e.tex.each_ref().map(|u| u.each_ref().map(tp)),
        )
    });
    let zmax = crate::framebuffer::FramebufferConfig {
        depth_bits: st.depth_bits,
        ..Default::default()
    }
    .depth_max();
    let mut passed = 0;
    for py in tt.y0..tt.y1 {
        if let Some(rows) = &st.polygon_stipple {
            if rows[(py & 31) as usize] == 0 {
                continue;
            }
        }
        let (s0, s1) = tt.span(py);
        let ry = (py - ty0) as f32;
        for px in s0..s1 {
            if let Some(rows) = &st.polygon_stipple {
                if (rows[(py & 31) as usize] >> (31 - (px & 31))) & 1 == 0 {
                    continue;
                }
            }
            let rx = (px - tx0) as f32;
            let val = |p: &TilePlane| p.row(ry) + p.dx * rx;
            let zf = val(&z);
            let zi = depth_value(zf, zmax);
            let inv_w = w.as_ref().map(|w| 1.0 / val(w)).unwrap_or(1.0);
            let pv = |p: &TilePlane| val(p) * inv_w;
            let mut a = Attrs {
                color: match (tri.flat, &w) {
                    (Some(c), _) => c,
                    (None, None) => tri
                        .fixed
                        .map(|f| FixedPlane::unorm8(f.at(px, py)) as f32 / 255.0),
                    (None, Some(_)) => color.each_ref().map(pv),
                },
                ..Default::default()
            };
            if let Some((sec, fog, tex)) = &extra {
                a.secondary = sec.each_ref().map(pv);
                a.fog = pv(fog);
                for (u, tu) in tex.iter().enumerate() {
                    if st.tex_units & (1 << u) == 0 {
                        continue;
                    }
                    // Derivatives by finite differences one pixel right and up.
                    let at = |dxp: f32, dyp: f32| {
                        let iw = w
                            .as_ref()
                            .map(|w| 1.0 / (w.row(ry + dyp) + w.dx * (rx + dxp)))
                            .unwrap_or(1.0);
                        tu.each_ref()
                            .map(|p| (p.row(ry + dyp) + p.dx * (rx + dxp)) * iw)
                    };
                    let c = at(0.0, 0.0);
                    let cx = at(1.0, 0.0);
                    let cy = at(0.0, 1.0);
                    a.tex[u] = c;
                    a.tex_ddx[u] = [0, 1, 2, 3].map(|i| cx[i] - c[i]);
                    a.tex_ddy[u] = [0, 1, 2, 3].map(|i| cy[i] - c[i]);
                }
            }
            let c = fragment::shade(st, &a);
            if fragment::process(st, t, px, py, zi, c) {
                passed += 1;
            }
        }
    }
    passed
}

/// Converts an interpolated depth (already in depth-buffer units) to the stored integer.
#[inline(always)]
pub fn depth_value(z: f32, zmax: u32) -> u32 {
    if zmax <= 1 << 24 {
        // From 2^23 up every f32 is whole: adding 0.5 would round a second time.
        let z = z.max(0.0);
        let half = if z < 8_388_608.0 { 0.5 } else { 0.0 };
        (simd::f32_to_i32(z + half) as u32).min(zmax)
    } else {
        (z as f64).clamp(0.0, zmax as f64).round() as u32
    }
}
