//! Rasterizing one set-up triangle inside one tile (spec 3.5.1): the edges that cross the
//! tile give each row's span of covered pixels exactly (integer arithmetic, no per-pixel edge
//! tests); edges that contain the whole tile are skipped (whole-tile trivial accept), and a
//! tile outside any edge is rejected at once. Spans are stepped from row to row (`Spans`: each
//! edge's boundary column as an exact quotient and remainder, advanced by the edge's per-row
//! step, like Bresenham's algorithm), so a row costs a few integer additions per edge instead
//! of a division. This module's `draw` is the generic path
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

/// What a block kernel draws one block of a span with (`TileTri::for_each_block`): `self` is
/// what the kernel writes (its buffers), `S` what it only reads (the triangle's planes). A
/// trait whose implementations mark `block` `#[inline(always)]`, not a closure: a closure
/// cannot be marked so, and one left out of line is compiled without the target features of
/// the SIMD level the kernel runs at (2-2.6 times the instructions, callgrind, blend and
/// stencil). The two are separate arguments of `for_each_block` rather than fields of one
/// value, so that the compiler knows for the whole loop that writes to the buffers leave the
/// planes alone and keeps their values in registers (as fields behind one reference, the
/// flat and smooth fills took 25-30% more instructions).
pub trait BlockFn<S> {
    fn block(&mut self, shared: &S, start: i32, py: i32, lo: i32, hi: i32);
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
        TileTri::new_in(tri, (t.x0, t.y0, t.w, t.h))
    }

    /// `new` for the tile whose lower-left pixel, width and height are `tile`.
    pub fn new_in(tri: &TriSetup, tile: (i32, i32, u32, u32)) -> Option<TileTri> {
        let (tx, ty, tw, th) = tile;
        let x0 = tri.bbox[0].max(tx);
        let y0 = tri.bbox[1].max(ty);
        let x1 = tri.bbox[2].min(tx + tw as i32);
        let y1 = tri.bbox[3].min(ty + th as i32);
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

    /// The covered pixels of row `py` as [s0, s1), computed directly (the reference
    /// `spans` is tested against).
    #[cfg(test)]
    pub fn span(&self, py: i32) -> (i32, i32) {
        let (mut s0, mut s1) = (self.x0 as i64, self.x1 as i64);
        for e in &self.edges[..self.n_edges] {
            let (a, b) = e.span(py as i64, s0, s1);
            s0 = a;
            s1 = b;
        }
        (s0 as i32, s1.max(s0) as i32)
    }

    /// The span loop every block kernel shares: the covered pixels of each row, in blocks of
    /// `W` pixels, as `f.block(shared, start, py, lo, hi)`: the block of row `py` starting at window
    /// column `start` with its pixels [lo, hi) covered. A block starts at the span's next
    /// pixel unless that would run past the tile's row (`tile_x0` + TILE_SIZE); it then starts
    /// W pixels before the row's end and the lanes before `lo` are masked off, so that
    /// kernels load and store whole blocks inside the tile.
    #[inline(always)]
    pub fn for_each_block<const W: usize, S, F: BlockFn<S>>(
        &self,
        tile_x0: i32,
        f: &mut F,
        shared: &S,
    ) {
        let xmax = tile_x0 + (crate::framebuffer::TILE_SIZE - W) as i32;
        let mut spans = self.spans();
        for py in self.y0..self.y1 {
            let (s0, s1) = spans.next_row();
            let mut px = s0;
            while px < s1 {
                let n = (s1 - px).min(W as i32);
                let start = px.min(xmax);
                f.block(shared, start, py, px - start, px - start + n);
                px += n;
            }
        }
    }

    /// The spans of rows y0, y0 + 1, .. (the same values as `span`, stepped).
    #[inline(always)]
    pub fn spans(&self) -> Spans {
        let mut steps = [EdgeStep::default(); 3];
        for (st, e) in steps.iter_mut().zip(&self.edges[..self.n_edges]) {
            *st = EdgeStep::new(e, self.y0 as i64);
        }
        Spans {
            steps,
            n: self.n_edges,
            x0: self.x0 as i64,
            x1: self.x1 as i64,
        }
    }
}

/// floor(n / d) and the remainder in [0, d), for d > 0 (|n| < 2^62): an f64 quotient made
/// exact by the integer test around it (i64 division is several times slower).
#[inline(always)]
fn div_floor(n: i64, d: i64) -> (i64, i64) {
    let mut q = (n as f64 / d as f64).floor() as i64;
    let mut r = n.wrapping_sub(q.wrapping_mul(d));
    while r < 0 {
        q -= 1;
        r += d;
    }
    while r >= d {
        q += 1;
        r -= d;
    }
    (q, r)
}

/// One edge's boundary in the current row, stepped from row to row. For a > 0 the row's
/// first inside column is q = ceil(-r / a) with v = a * q + r in [0, a); for a < 0 the last
/// inside column is q = floor(r / -a) with v = r - (-a) * q in [0, -a); r = b * py + c. A row
/// step adds b = da * qb + rb (rb in [0, da), da = |a|) to r, which moves q by qb plus a carry.
#[derive(Clone, Copy, Debug, Default)]
struct EdgeStep {
    /// 1: a > 0 (left boundary), -1: a < 0 (right boundary), 0: horizontal edge (then `v`
    /// is the row's edge value r and `rb` is b).
    kind: i8,
    q: i64,
    v: i64,
    da: i64,
    qb: i64,
    rb: i64,
}

impl EdgeStep {
    #[inline(always)]
    fn new(e: &Edge, py: i64) -> EdgeStep {
        let r = e.b * py + e.c;
        if e.a > 0 {
            // ceil(-r / a) = -floor(r / a), and then v = a * q + r is the remainder.
            let (fq, v) = div_floor(r, e.a);
            let q = -fq;
            // r grows by b per row: q = ceil(-r / a) moves by -floor(b / a) - carry.
            let (qb, rb) = div_floor(e.b, e.a);
            EdgeStep {
                kind: 1,
                q,
                v,
                da: e.a,
                qb,
                rb,
            }
        } else if e.a < 0 {
            let da = -e.a;
            let (q, v) = div_floor(r, da);
            let (qb, rb) = div_floor(e.b, da);
            EdgeStep {
                kind: -1,
                q,
                v,
                da,
                qb,
                rb,
            }
        } else {
            EdgeStep {
                kind: 0,
                v: r,
                rb: e.b,
                ..Default::default()
            }
        }
    }

    /// Advances to the next row.
    #[inline(always)]
    fn step(&mut self) {
        match self.kind {
            1 => {
                // v + b = a * (qb + carry) + (v + rb - carry * a), v + rb in [0, 2a).
                let t = self.v + self.rb;
                let carry = (t >= self.da) as i64;
                self.v = t - carry * self.da;
                self.q -= self.qb + carry;
            }
            -1 => {
                let t = self.v + self.rb;
                let carry = (t >= self.da) as i64;
                self.v = t - carry * self.da;
                self.q += self.qb + carry;
            }
            _ => self.v += self.rb,
        }
    }
}

/// Row spans of a `TileTri`, from its first row up (see `TileTri::spans`).
pub struct Spans {
    steps: [EdgeStep; 3],
    n: usize,
    x0: i64,
    x1: i64,
}

impl Spans {
    /// The current row's covered pixels as [s0, s1), then moves to the next row.
    #[inline(always)]
    pub fn next_row(&mut self) -> (i32, i32) {
        let (mut s0, mut s1) = (self.x0, self.x1);
        for st in &mut self.steps[..self.n] {
            // The same chain of clamps as `Edge::span` (s0 <= s1 throughout).
            match st.kind {
                1 => s0 = st.q.max(s0).min(s1),
                -1 => s1 = (st.q + 1).max(s0).min(s1),
                _ => {
                    if st.v < 0 {
                        s1 = s0;
                    }
                }
            }
            st.step();
        }
        (s0 as i32, s1 as i32)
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
    let mut spans = tt.spans();
    for py in tt.y0..tt.y1 {
        let (s0, s1) = spans.next_row();
        if let Some(rows) = &st.polygon_stipple {
            if rows[(py & 31) as usize] == 0 {
                continue;
            }
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn stepped_spans_equal_per_row_spans_and_pixel_tests(
            n in 1usize..=3,
            a in proptest::collection::vec(prop_oneof![-(1i64 << 36)..(1i64 << 36), -3000i64..3000, Just(0i64)], 3),
            b in proptest::collection::vec(prop_oneof![-(1i64 << 36)..(1i64 << 36), -3000i64..3000, Just(0i64)], 3),
            c in proptest::collection::vec(-(1i64 << 50)..(1i64 << 50), 3),
            x0 in -100i32..100,
            y0 in -100i32..100,
            w in 1i32..64,
            h in 1i32..64,
        ) {
            let mut edges = [Edge { a: 0, b: 0, c: 0 }; 3];
            for i in 0..n {
                // Constants near the rectangle so that boundaries cross it.
                let cc = c[i] % (a[i].abs() * 80 + b[i].abs() * 80 + 5000) - a[i] * x0 as i64 - b[i] * y0 as i64;
                edges[i] = Edge { a: a[i], b: b[i], c: cc };
            }
            let tt = TileTri { x0, y0, x1: x0 + w, y1: y0 + h, edges, n_edges: n, narrow: false };
            let mut spans = tt.spans();
            for py in y0..y0 + h {
                let got = spans.next_row();
                prop_assert_eq!(got, tt.span(py), "row {}", py);
                for px in x0..x0 + w {
                    let inside = edges[..n].iter().all(|e| e.at(px as i64, py as i64) >= 0);
                    prop_assert_eq!(inside, px >= got.0 && px < got.1, "{} {}", px, py);
                }
            }
        }
    }

    #[test]
    fn floor_division_is_exact() {
        for (n, d) in [
            (7, 2),
            (-7, 2),
            (-6, 2),
            (0, 5),
            (1 << 60, 3),
            (-(1 << 60) - 1, 7),
            (5, 1 << 40),
        ] {
            let (q, r) = div_floor(n, d);
            assert_eq!((q, r), (n.div_euclid(d), n.rem_euclid(d)), "{n} / {d}");
        }
    }
}
