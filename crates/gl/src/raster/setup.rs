//! Triangle setup (spec 3.5.1): vertices snapped to 8 subpixel bits (GL_SUBPIXEL_BITS), three
//! integer edge functions sampled at pixel centres with the fill rule that makes triangles
//! sharing an edge cover each pixel on it exactly once (pixels exactly on an edge belong to
//! the triangle to the edge's right or above it, the rule Mesa applies in window
//! coordinates), and plane equations for depth (linear in window space) and for the other
//! attributes (perspective-correct through 1/w, spec 3.5.1 eq. 3.9, unless every vertex has
//! the same w).
//!
//! When the primary colour is affine in window space it is interpolated in fixed point
//! (`FixedPlane`): exact integer arithmetic, so the kernels can add per-lane offsets computed
//! once per triangle and still give every pixel the same value in any block shape, tile, path
//! or SIMD level. That is the case when every vertex has the same w (all 2D and orthographic
//! drawing), and setup also chooses it when the perspective correction cannot show: with
//! q_i = 1/w_i and barycentric weights l_i, the perspective-correct value sum(l_i q_i c_i) /
//! sum(l_i q_i) differs from the affine sum(l_i c_i) by sum((m_i - l_i) (c_i - c')) with
//! m_i = l_i q_i / sum(l_j q_j), any constant c', and |m_i - l_i| <= l_i (max q / min q - 1),
//! so by at most (max q / min q - 1) * (max - min of the channel over the vertices) inside the
//! triangle. When that is at most `AFFINE_TOLERANCE` (1/1024, a quarter of a unorm8 step) for
//! every channel and the state reads nothing else that needs 1/w (colour sum, fog, texture
//! coordinates), the triangle gets no 1/w plane and takes the fixed-point colour: the small
//! triangles of a lit mesh then skip five plane evaluations and a division per pixel, and the
//! result differs from the perspective-correct one only where that lies within the tolerance
//! of a rounding boundary (one unorm8 step at most; the test `affine_colour_is_within_the_
//! tolerance` checks it against the exact value). The choice is made here, once, so every
//! path (fast kernels, `kernel_ops`, `kernel_tex`, the generic path) agrees. Only the planes
//! the state needs are kept (no depth plane without a depth test, no 1/w plane for a flat
//! colour without other attributes).

use super::{RasterVertex, RenderState};
use crate::limits::MAX_TEXTURE_UNITS;

/// Subpixel bits of the snapped vertex positions.
pub const SUBPIXEL_BITS: u32 = crate::limits::SUBPIXEL_BITS as u32;
const ONE: i64 = 1 << SUBPIXEL_BITS;
/// Window coordinates are clamped to +-2^20 pixels so edge products fit in i64.
const COORD_LIMIT: f32 = (1 << 20) as f32;

/// An edge function E(px, py) = a*px + b*py + c for pixel (px, py); the pixel is inside the
/// edge when E >= 0 (the fill rule's bias is folded into c).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Edge {
    pub a: i64,
    pub b: i64,
    pub c: i64,
}

impl Edge {
    #[inline(always)]
    pub fn at(&self, px: i64, py: i64) -> i64 {
        self.a * px + self.b * py + self.c
    }

    /// The pixels of row `py` inside the edge, as a half-open range clipped to [x0, x1)
    /// (the reference for `tile_tri::Spans`, which steps them from row to row).
    #[cfg(test)]
    pub fn span(&self, py: i64, x0: i64, x1: i64) -> (i64, i64) {
        let r = self.b * py + self.c;
        if self.a > 0 {
            // a*px + r >= 0  <=>  px >= ceil(-r / a)
            (x0.max(self.first_inside(r, x0, x1)), x1)
        } else if self.a < 0 {
            // px <= floor(r / -a)
            (x0, x1.min(self.first_outside(r, x0, x1)))
        } else if r >= 0 {
            (x0, x1)
        } else {
            (x0, x0)
        }
    }
}

#[cfg(test)]
impl Edge {
    /// For a > 0: the smallest px in [x0, x1] with a*px + r >= 0 (x1 if none). The
    /// quotient comes from an f64 division (much faster than i64's) and is made exact by
    /// the integer test around it.
    #[inline(always)]
    fn first_inside(&self, r: i64, x0: i64, x1: i64) -> i64 {
        let q = ((-r) as f64 / self.a as f64).ceil();
        let mut px = q.clamp(x0 as f64, x1 as f64) as i64;
        while px > x0 && self.a * (px - 1) + r >= 0 {
            px -= 1;
        }
        while px < x1 && self.a * px + r < 0 {
            px += 1;
        }
        px
    }

    /// For a < 0: the smallest px in [x0, x1] with a*px + r < 0 (x1 if none).
    #[inline(always)]
    fn first_outside(&self, r: i64, x0: i64, x1: i64) -> i64 {
        let q = (r as f64 / (-self.a) as f64).floor() + 1.0;
        let mut px = q.clamp(x0 as f64, x1 as f64) as i64;
        while px > x0 && self.a * (px - 1) + r < 0 {
            px -= 1;
        }
        while px < x1 && self.a * px + r >= 0 {
            px += 1;
        }
        px
    }
}

#[cfg(test)]
#[inline(always)]
fn div_floor(n: i64, d: i64) -> i64 {
    let q = n / d;
    if (n % d != 0) && ((n < 0) != (d < 0)) {
        q - 1
    } else {
        q
    }
}

#[cfg(test)]
#[inline(always)]
fn div_ceil(n: i64, d: i64) -> i64 {
    -div_floor(-n, d)
}

/// An attribute's plane: value = c + dx * (px + 0.5) + dy * (py + 0.5) in window space.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Plane {
    pub c: f64,
    pub dx: f64,
    pub dy: f64,
}

impl Plane {
    /// The value at the centre of pixel (px, py), in f64.
    #[inline(always)]
    pub fn at(&self, px: i32, py: i32) -> f64 {
        self.c + self.dx * (px as f64 + 0.5) + self.dy * (py as f64 + 0.5)
    }
}

/// Fractional bits of `FixedPlane` values.
pub const COLOR_FRAC: u32 = 16;
/// The largest `FixedPlane` value before the shift (255.99.. in 8.16).
pub const COLOR_FIXED_MAX: i32 = (256 << COLOR_FRAC) - 1;

/// An affine colour channel in 8.16 fixed point scaled to 0..255, plus one half for rounding:
/// the unorm8 value at pixel (px, py) is `clamp(at(px, py), 0, COLOR_FIXED_MAX) >> 16`.
/// Values are computed with wrapping i32 arithmetic from the window origin: modulo 2^32 that
/// equals the exact integer plane, and inside the triangle the exact value lies well within
/// i32, so the wrapped result is exact there however it is grouped (tile, block or lane
/// offsets).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FixedPlane {
    pub c: i32,
    pub dx: i32,
    pub dy: i32,
}

impl FixedPlane {
    /// The fixed-point plane of a colour plane (values in [0, 1]), anchored at pixel (ax, ay)
    /// near the triangle so the rounding of dx and dy is multiplied by small distances only.
    #[cfg(test)]
    fn color(p: &Plane, ax: i32, ay: i32) -> FixedPlane {
        FixedPlane::colors([*p], ax, ay)[0]
    }

    /// `color` of N planes side by side (lane-wise, so that they vectorize; each lane gives
    /// what `color` gives for its plane).
    #[inline(always)]
    fn colors<const N: usize>(p: [Plane; N], ax: i32, ay: i32) -> [FixedPlane; N] {
        let s = 255.0 * (1u32 << COLOR_FRAC) as f64;
        // Round to an integer modulo 2^32: adding 1.5 * 2^52 puts round(x) in the low
        // mantissa bits for |x| < 2^51 (the clamp keeps NaN and huge values out), and the
        // constant's low 32 bits are zero. Cheaper than the saturating `as` conversion.
        let fix = |v: f64| {
            #[allow(clippy::manual_clamp)] // clamp would keep NaN
            let x = (v * s).max(-1e15).min(1e15);
            (x + 6_755_399_441_055_744.0).to_bits() as i32
        };
        let mut out = [FixedPlane::default(); N];
        for (o, p) in out.iter_mut().zip(&p) {
            let (dx, dy) = (fix(p.dx), fix(p.dy));
            let at_anchor = fix(p.at(ax, ay)).wrapping_add(1 << (COLOR_FRAC - 1));
            *o = FixedPlane {
                c: at_anchor
                    .wrapping_sub(dx.wrapping_mul(ax))
                    .wrapping_sub(dy.wrapping_mul(ay)),
                dx,
                dy,
            };
        }
        out
    }

    /// The value at pixel (px, py) before clamping and shifting.
    #[inline(always)]
    pub fn at(&self, px: i32, py: i32) -> i32 {
        self.c
            .wrapping_add(self.dx.wrapping_mul(px))
            .wrapping_add(self.dy.wrapping_mul(py))
    }

    /// A value of `at` as unorm8.
    #[inline(always)]
    pub fn unorm8(v: i32) -> u32 {
        #[allow(clippy::manual_clamp)] // max/min vectorize to one instruction each
        let c = v.max(0).min(COLOR_FIXED_MAX);
        (c >> COLOR_FRAC) as u32
    }
}

/// The planes beyond depth and primary colour, for the generic path.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ExtraPlanes {
    pub secondary: [Plane; 4],
    pub fog: Plane,
    pub tex: [[Plane; 4]; MAX_TEXTURE_UNITS],
}

/// A set-up triangle, ready to be rasterized in any tile.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriSetup {
    pub edges: [Edge; 3],
    /// Bounding box of covered pixels x0, y0, x1, y1 (exclusive), clipped to the write rect.
    pub bbox: [i32; 4],
    /// Whether the write rectangle cut `bbox`. When not, the edge tests alone reject every
    /// pixel outside it: a pixel beside the box has its centre strictly outside the
    /// vertices' extent, so strictly outside some edge.
    pub clipped: bool,
    /// At most `kernel::LANES` pixels wide and 64 tall before clipping, so edge values fit
    /// i32 anywhere within 8 pixels of the box (below 2^28, steps below 2^23): the fast
    /// kernels then test edges per lane in any tile (see `TileTri::narrow`).
    pub small: bool,
    /// Depth in depth-buffer units (z * (2^n - 1)).
    pub z: Plane,
    /// Primary colour multiplied by 1/w, when `w` is present (else unused).
    pub color: [Plane; 4],
    /// Primary colour in fixed point, when `w` is absent and the colour is not flat.
    pub fixed: [FixedPlane; 4],
    /// 1/w for perspective-correct interpolation; None when all vertices share w.
    pub w: Option<Plane>,
    /// Set when all three vertices have the same primary colour: the packed RGBA8 value.
    pub flat: Option<[f32; 4]>,
    pub extra: Option<Box<ExtraPlanes>>,
}

/// The six window coordinates x0, y0, x1, y1, x2, y2 snapped to subpixels (rounded half away
/// from zero after clamping to +-COORD_LIMIT); None when one is not finite. Lane-wise over
/// eight lanes, so that it vectorizes.
#[inline(always)]
fn snap(win: &[[f32; 4]; 3]) -> Option<([i64; 3], [i64; 3])> {
    let v = [
        win[0][0], win[0][1], win[1][0], win[1][1], win[2][0], win[2][1], 0.0, 0.0,
    ];
    // `abs() < INFINITY` is false for NaN too.
    if !v.iter().all(|c| c.abs() < f32::INFINITY) {
        return None;
    }
    let mut r = [0i32; 8];
    for (r, &c) in r.iter_mut().zip(&v) {
        // Within +-2^28 after the clamp, so i32 holds it.
        *r = round_half_away(c.clamp(-COORD_LIMIT, COORD_LIMIT) * ONE as f32);
    }
    let r = |i: usize| r[i] as i64;
    Some(([r(0), r(2), r(4)], [r(1), r(3), r(5)]))
}

/// `x.round() as i32` for finite |x| <= 2^28 without the library call: x minus its
/// truncation is exact (both are within a factor of two, or x is already an integer).
#[inline(always)]
fn round_half_away(x: f32) -> i32 {
    let t = simd::f32_to_i32(x);
    let f = x - t as f32;
    t + (f >= 0.5) as i32 - (f <= -0.5) as i32
}

/// How far affine interpolation of the primary colour may be from the perspective-correct
/// value (in colour units, 1 = full intensity) for setup to choose it (module docs).
pub const AFFINE_TOLERANCE: f64 = 1.0 / 1024.0;

/// Whether the perspective correction of the colour `col` over a triangle whose vertices
/// have the positive 1/w values `q` is below `AFFINE_TOLERANCE` at every point inside it
/// (module docs: the bound is (max q / min q - 1) * (max - min of the channel over the
/// vertices)). False for non-positive or mixed-sign q and for non-finite colours.
#[inline(always)]
fn affine_is_exact(q: [f64; 3], col: [&[f32; 4]; 3]) -> bool {
    let min = |a: f32, b: f32| if a < b { a } else { b };
    let max = |a: f32, b: f32| if a > b { a } else { b };
    let q = [q[0] as f32, q[1] as f32, q[2] as f32];
    let (qmin, qmax) = (min(min(q[0], q[1]), q[2]), max(max(q[0], q[1]), q[2]));
    // (qmax / qmin - 1) * range <= tolerance, without the division, lane-wise over the
    // channels in f32 (whose rounding moves the bound by a relative 2^-21 at most); NaN
    // compares false.
    let (dq, limit) = (qmax - qmin, qmin * AFFINE_TOLERANCE as f32);
    let mut ok = [true; 4];
    for c in 0..4 {
        let v = [col[0][c], col[1][c], col[2][c]];
        let range = max(max(v[0], v[1]), v[2]) - min(min(v[0], v[1]), v[2]);
        // The plain min and max drop NaN; the sum keeps it (infinities give NaN or
        // infinity too).
        ok[c] = (v[0] + v[1] + v[2]).is_finite() & (dq * range <= limit);
    }
    (qmin > 0.0) & ok[0] & ok[1] & ok[2] & ok[3]
}

/// Builds planes through three values at the (float) vertex positions.
struct PlaneBuilder {
    x0: f64,
    y0: f64,
    e1x: f64,
    e1y: f64,
    e2x: f64,
    e2y: f64,
    inv_area: f64,
}

impl PlaneBuilder {
    #[inline(always)]
    fn plane(&self, v: [f64; 3]) -> Plane {
        self.planes([[v[0]], [v[1]], [v[2]]])[0]
    }

    /// N planes side by side: `v[k][i]` is plane i's value at vertex k (lane-wise, so that
    /// they vectorize; each lane gives what `plane` gives).
    #[inline(always)]
    fn planes<const N: usize>(&self, v: [[f64; N]; 3]) -> [Plane; N] {
        let mut out = [Plane::default(); N];
        for (i, o) in out.iter_mut().enumerate() {
            let (d1, d2) = (v[1][i] - v[0][i], v[2][i] - v[0][i]);
            let dx = (d1 * self.e2y - d2 * self.e1y) * self.inv_area;
            let dy = (d2 * self.e1x - d1 * self.e2x) * self.inv_area;
            *o = Plane {
                c: v[0][i] - dx * self.x0 - dy * self.y0,
                dx,
                dy,
            };
        }
        out
    }
}

/// Slack of `bin_box` for snapping (a vertex moves by at most 1/512 pixel) and for the f32
/// rounding of its sums (below 2^-10 within 2^14 pixels of the origin; farther out the box
/// is clamped to the rectangle anyway).
const BIN_SLACK: f32 = 1.0 / 128.0;

/// A box x0, y0, x1, y1 (exclusive) within `rect` holding every pixel the triangle can
/// cover (its setup's `bbox` lies inside), for binning; None when it is empty or a coordinate
/// is not finite. A pixel px can only be covered when its centre px + 1/2 lies within the
/// snapped vertices' extent, so within `BIN_SLACK` of the unsnapped one: ceil(min x - 1/2 -
/// slack) <= px < floor(max x + 1/2 + slack). Thin and tiny triangles between pixel centres
/// are dropped here, before they are binned and set up, and a triangle touching a tile only
/// between the centres is not binned there.
/// Inlined into `Renderer::triangle`, its only caller on the hot path.
#[inline]
pub fn bin_box(rect: [i32; 4], v: [&RasterVertex; 3]) -> Option<[i32; 4]> {
    // Plain arrays rather than `map`, whose closure is not always inlined.
    let x = [v[0].win[0], v[1].win[0], v[2].win[0]];
    let y = [v[0].win[1], v[1].win[1], v[2].win[1]];
    // `abs() < INFINITY` is false for NaN too. The operands are finite from here on, so
    // plain comparisons are min and max (cheaper than `f32::min`'s NaN rules).
    let finite = |c: [f32; 3]| {
        c[0].abs() < f32::INFINITY && c[1].abs() < f32::INFINITY && c[2].abs() < f32::INFINITY
    };
    if !(finite(x) && finite(y)) {
        return None;
    }
    let min = |a: f32, b: f32| if a < b { a } else { b };
    let max = |a: f32, b: f32| if a > b { a } else { b };
    // Clamped into the rectangle (which is non-negative) first: truncation is floor, and
    // the value is in i32's range (no saturation fix-up needed). The ceiling without a
    // library call: the truncation, plus one when it is below.
    let lo = |c: [f32; 3], r0: i32, r1: i32| {
        let m = min(
            max(min(min(c[0], c[1]), c[2]) - (0.5 + BIN_SLACK), r0 as f32),
            r1 as f32,
        );
        let t = simd::f32_to_i32(m);
        t + ((t as f32) < m) as i32
    };
    let hi = |c: [f32; 3], r0: i32, r1: i32| {
        simd::f32_to_i32(min(
            max(max(max(c[0], c[1]), c[2]) + (0.5 + BIN_SLACK), r0 as f32),
            r1 as f32,
        ))
    };
    let b = [
        lo(x, rect[0], rect[2]),
        lo(y, rect[1], rect[3]),
        hi(x, rect[0], rect[2]),
        hi(y, rect[1], rect[3]),
    ];
    (b[0] < b[2] && b[1] < b[3]).then_some(b)
}

/// What setup needs of a state, made once per state (`SetupState::new`) instead of once per
/// triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SetupState {
    /// `RenderState::write_rect`.
    pub rect: [i32; 4],
    /// The depth buffer's largest value when the state tests depth (a depth plane is built),
    /// else None.
    pub depth_max: Option<f64>,
    /// Whether the state reads attributes beyond position and primary colour (colour sum,
    /// fog or texturing): `ExtraPlanes` are built from the whole vertices.
    pub extra: bool,
    /// `RenderState::tex_units`.
    pub tex_units: u32,
}

impl SetupState {
    pub fn new(st: &RenderState) -> Self {
        let depth_max = crate::framebuffer::FramebufferConfig {
            depth_bits: st.depth_bits,
            ..Default::default()
        }
        .depth_max() as f64;
        SetupState {
            rect: st.write_rect(),
            depth_max: (st.depth_func.is_some() && st.depth_bits > 0).then_some(depth_max),
            extra: st.color_sum || st.fog.is_some() || st.tex_units != 0,
            tex_units: st.tex_units,
        }
    }
}

/// The vertex attributes setup reads: window positions and primary colours, and the whole
/// vertices when the state needs more (`SetupState::extra`; without them the extra planes
/// are zero).
#[derive(Clone, Copy, Debug)]
pub struct SetupInput<'a> {
    pub win: &'a [[f32; 4]; 3],
    pub color: &'a [[f32; 4]; 3],
    pub full: Option<&'a [RasterVertex; 3]>,
}

/// Sets up a triangle; None when it covers no pixel (zero area, non-finite, or outside the
/// write rectangle).
pub fn setup(
    st: &RenderState,
    v0: &RasterVertex,
    v1: &RasterVertex,
    v2: &RasterVertex,
) -> Option<TriSetup> {
    let full = [*v0, *v1, *v2];
    let input = SetupInput {
        win: &full.map(|v| v.win),
        color: &full.map(|v| v.color),
        full: Some(&full),
    };
    let mut out = TriSetup::default();
    setup_into(&SetupState::new(st), input, &mut out).then_some(out)
}

/// Sets a triangle up into `out` (in place: the record is large, and returning it by value
/// costs a copy); false, with `out` left in an unspecified state, when it covers no pixel
/// (zero area, non-finite, or outside the write rectangle). `out.extra`'s allocation is
/// reused.
/// `#[inline(always)]`: compiled into each SIMD level's chunk setup (`scene`), where the
/// lane-wise plane builders vectorize; every level gives the same bits (no contraction into
/// FMA, the same operations in the same order).
#[allow(clippy::needless_range_loop)] // channels index several arrays alike
#[inline(always)]
pub fn setup_into(ss: &SetupState, input: SetupInput, out: &mut TriSetup) -> bool {
    let Some((mut x, mut y)) = snap(input.win) else {
        return false;
    };
    let area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if area == 0 {
        return false;
    }
    // The vertex order that makes the triangle counter-clockwise.
    let o = if area < 0 {
        x.swap(1, 2);
        y.swap(1, 2);
        [0, 2, 1]
    } else {
        [0, 1, 2]
    };
    let rect = ss.rect;
    // The pixels whose centres (px + 1/2) lie within the vertices' extent.
    let half = ONE / 2;
    let first = |m: i64| ((m - half + ONE - 1) >> SUBPIXEL_BITS) as i32;
    let end = |m: i64| ((m - half) >> SUBPIXEL_BITS) as i32 + 1;
    let minx = first(x[0].min(x[1]).min(x[2]));
    let miny = first(y[0].min(y[1]).min(y[2]));
    let maxx = end(x[0].max(x[1]).max(x[2]));
    let maxy = end(y[0].max(y[1]).max(y[2]));
    let bbox = [
        minx.max(rect[0]),
        miny.max(rect[1]),
        maxx.min(rect[2]),
        maxy.min(rect[3]),
    ];
    if bbox[0] >= bbox[2] || bbox[1] >= bbox[3] {
        return false;
    }
    // Plain arrays rather than `map`, which is not always inlined.
    let win = [&input.win[o[0]], &input.win[o[1]], &input.win[o[2]]];
    let p = [
        [win[0][0] as f64, win[0][1] as f64],
        [win[1][0] as f64, win[1][1] as f64],
        [win[2][0] as f64, win[2][1] as f64],
    ];
    let (e1x, e1y) = (p[1][0] - p[0][0], p[1][1] - p[0][1]);
    let (e2x, e2y) = (p[2][0] - p[0][0], p[2][1] - p[0][1]);
    let fa = e1x * e2y - e2x * e1y;
    if fa == 0.0 || !fa.is_finite() {
        return false;
    }
    out.bbox = bbox;
    out.clipped = bbox != [minx, miny, maxx, maxy];
    for (i, edge) in out.edges.iter_mut().enumerate() {
        let (a, b) = (i, (i + 1) % 3);
        let (dx, dy) = (x[b] - x[a], y[b] - y[a]);
        // E(P) = dx * (Py - ya) - dy * (Px - xa), P = (px * ONE + ONE/2, py * ONE + ONE/2).
        let c = dx * (half - y[a]) - dy * (half - x[a]);
        // Left edges (going down) and bottom edges (horizontal, going right) are inclusive.
        let inclusive = dy < 0 || (dy == 0 && dx > 0);
        *edge = Edge {
            a: -dy * ONE,
            b: dx * ONE,
            c: if inclusive { c } else { c - 1 },
        };
    }

    // Edge values fit i32 within 8 pixels of the box when the vertices span at most
    // LANES + 1 by SMALL_H + 1 pixels (the extent before clipping counts: clipping does not
    // shorten the edges): |E| <= |dx| * |Py - ya| + |dy| * |Px - xa| in subpixel units, at
    // most (18 * 74 + 66 * 26) * 2^16 < 2^28, and |a|, |b| < 2^23.
    const SMALL_H: i32 = 64;
    out.small = maxx - minx <= super::kernel::LANES as i32 && maxy - miny <= SMALL_H;

    let pb = PlaneBuilder {
        x0: p[0][0],
        y0: p[0][1],
        e1x,
        e1y,
        e2x,
        e2y,
        inv_area: 1.0 / fa,
    };
    let ws = [win[0][3] as f64, win[1][3] as f64, win[2][3] as f64];
    let col = [&input.color[o[0]], &input.color[o[1]], &input.color[o[2]]];
    // Lane-wise (no short-circuit), so that it vectorizes; the same `==` as the arrays'.
    let mut same = true;
    for c in 0..4 {
        same &= (col[0][c] == col[1][c]) & (col[1][c] == col[2][c]);
    }
    out.flat = same.then_some(*col[0]);
    let extra = input.full.filter(|_| ss.extra);
    // 1/w is needed when it varies, and then only for what reads it: the extra attributes,
    // or a smooth colour whose perspective correction can show (`affine_is_exact`).
    let varies = !(ws[0] == ws[1] && ws[1] == ws[2]) && ws.iter().all(|w| w.is_finite());
    let perspective =
        varies && (extra.is_some() || (out.flat.is_none() && !affine_is_exact(ws, col)));
    let wq = if perspective { ws } else { [1.0; 3] };
    out.z = match ss.depth_max {
        Some(depth_max) => {
            let z = |i: usize| win[i][2].clamp(0.0, 1.0) as f64 * depth_max;
            pb.plane([z(0), z(1), z(2)])
        }
        None => Plane::default(),
    };
    out.color = [Plane::default(); 4];
    out.fixed = [FixedPlane::default(); 4];
    if out.flat.is_none() {
        let ch = |k: usize| {
            let (c, w) = (col[k], wq[k]);
            [
                c[0] as f64 * w,
                c[1] as f64 * w,
                c[2] as f64 * w,
                c[3] as f64 * w,
            ]
        };
        let pl = pb.planes([ch(0), ch(1), ch(2)]);
        if perspective {
            out.color = pl;
        } else {
            out.fixed = FixedPlane::colors(pl, bbox[0], bbox[1]);
        }
    }
    out.w = perspective.then(|| pb.plane(ws));
    let plane = |v: [f32; 3]| {
        pb.plane([
            v[0] as f64 * wq[0],
            v[1] as f64 * wq[1],
            v[2] as f64 * wq[2],
        ])
    };
    match extra {
        Some(full) => {
            let v = [&full[o[0]], &full[o[1]], &full[o[2]]];
            let e = out.extra.get_or_insert_with(Default::default);
            for c in 0..4 {
                e.secondary[c] = plane([v[0].secondary[c], v[1].secondary[c], v[2].secondary[c]]);
            }
            e.fog = plane([v[0].fog, v[1].fog, v[2].fog]);
            for u in 0..MAX_TEXTURE_UNITS {
                for c in 0..4 {
                    e.tex[u][c] = if ss.tex_units & (1 << u) != 0 {
                        plane([v[0].tex[u][c], v[1].tex[u][c], v[2].tex[u][c]])
                    } else {
                        Plane::default()
                    };
                }
            }
        }
        None => out.extra = None,
    }
    true
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // vertices and channels index several arrays alike
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// Vertices within snapping distance of pixel centres and edges, where the box's
        /// slack decides: every pixel setup can cover is in the box.
        #[test]
        fn bin_box_holds_the_setup_box_near_centres(
            k in proptest::collection::vec(0i32..40, 6..=6),
            d in proptest::collection::vec(-3i32..=3, 6..=6),
        ) {
            let st = RenderState {
                fb_width: 16,
                fb_height: 16,
                ..Default::default()
            };
            let c: Vec<f32> = k.iter().zip(&d).map(|(&k, &d)| k as f32 * 0.5 - 2.0 + d as f32 / 1024.0).collect();
            let v = [0, 1, 2].map(|i| RasterVertex {
                win: [c[2 * i], c[2 * i + 1], 0.5, 1.0],
                ..Default::default()
            });
            let b = bin_box(st.write_rect(), [&v[0], &v[1], &v[2]]);
            if let Some(t) = setup(&st, &v[0], &v[1], &v[2]) {
                prop_assert!(b.is_some(), "{c:?}: setup {:?}", t.bbox);
                let b = b.unwrap();
                prop_assert!(b[0] <= t.bbox[0] && b[1] <= t.bbox[1], "{b:?} {:?}", t.bbox);
                prop_assert!(b[2] >= t.bbox[2] && b[3] >= t.bbox[3], "{b:?} {:?}", t.bbox);
            }
        }

        #[test]
        fn bin_box_holds_the_setup_box(
            c in proptest::collection::vec(-40f32..300.0, 6..=6),
            scissor in proptest::option::of((0i32..100, 0i32..100, 0i32..200, 0i32..200)),
        ) {
            let mut st = RenderState {
                fb_width: 200,
                fb_height: 150,
                ..Default::default()
            };
            st.scissor = scissor.map(|(x, y, w, h)| [x, y, w, h]);
            let v = [0, 1, 2].map(|i| RasterVertex {
                win: [c[2 * i], c[2 * i + 1], 0.5, 1.0],
                ..Default::default()
            });
            if let Some(t) = setup(&st, &v[0], &v[1], &v[2]) {
                let b = bin_box(st.write_rect(), [&v[0], &v[1], &v[2]]);
                prop_assert!(b.is_some());
                let b = b.unwrap();
                prop_assert!(b[0] <= t.bbox[0] && b[1] <= t.bbox[1], "{b:?} {:?}", t.bbox);
                prop_assert!(b[2] >= t.bbox[2] && b[3] >= t.bbox[3], "{b:?} {:?}", t.bbox);
            }
        }
    }

    /// Whether the centre of pixel (px, py) is inside the triangle of snapped (subpixel)
    /// vertices `x`, `y` by the top-left rule, computed directly from the definition (spec
    /// 3.5.1) in i128.
    fn covered(x: [i64; 3], y: [i64; 3], px: i64, py: i64) -> bool {
        let (cx, cy) = ((px * ONE + ONE / 2) as i128, (py * ONE + ONE / 2) as i128);
        let (x, y) = (x.map(|v| v as i128), y.map(|v| v as i128));
        let area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
        if area == 0 {
            return false;
        }
        (0..3).all(|i| {
            let j = (i + 1) % 3;
            // Counter-clockwise orientation: the inside is where the edge function is positive.
            let (dx, dy) = if area > 0 {
                (x[j] - x[i], y[j] - y[i])
            } else {
                (x[i] - x[j], y[i] - y[j])
            };
            let (ax, ay) = if area > 0 { (x[i], y[i]) } else { (x[j], y[j]) };
            let e = dx * (cy - ay) - dy * (cx - ax);
            e > 0 || (e == 0 && (dy < 0 || (dy == 0 && dx > 0)))
        })
    }

    proptest! {
        /// The pixels inside a set-up triangle's box and edges are exactly those whose centres
        /// the triangle covers by the definition, and setup gives no triangle only when it
        /// covers none.
        #[test]
        fn setup_covers_the_pixel_centres_of_the_definition(
            x in 10f32..12.0,
            y in 10f32..12.0,
            d in proptest::collection::vec(-2.5f32..2.5, 6..=6),
        ) {
            let st = RenderState { fb_width: 40, fb_height: 30, ..Default::default() };
            let v = [0, 1, 2].map(|i| RasterVertex {
                win: [x + d[2 * i], y + d[2 * i + 1], 0.5, 1.0],
                ..Default::default()
            });
            let (sx, sy) = snap(&v.map(|v| v.win)).unwrap();
            let t = setup(&st, &v[0], &v[1], &v[2]);
            for py in 0..30 {
                for px in 0..40 {
                    let want = covered(sx, sy, px, py);
                    // The reference agrees with the edge functions of the triangles set up.
                    let got = t.as_ref().is_some_and(|t| {
                        let b = t.bbox;
                        (b[0] as i64..b[2] as i64).contains(&px)
                            && (b[1] as i64..b[3] as i64).contains(&py)
                            && t.edges.iter().all(|e| e.at(px, py) >= 0)
                    });
                    prop_assert_eq!(got, want, "pixel {},{} of {:?}", px, py, v);
                }
            }
        }
    }

    proptest! {
        #[test]
        fn fixed_color_plane_matches_the_float_plane(
            c in -2.0f64..2.0,
            dx in -0.3f64..0.3,
            dy in -0.3f64..0.3,
            ax in -100i32..2000,
            ay in -100i32..2000,
            off in proptest::collection::vec((-70i32..70, -70i32..70), 8),
        ) {
            // A plane through [0, 1]-ish values near the anchor, sampled around it.
            let p = Plane { c: c - dx * (ax as f64 + 0.5) - dy * (ay as f64 + 0.5), dx, dy };
            let f = FixedPlane::color(&p, ax, ay);
            for (ox, oy) in off {
                let (px, py) = (ax + ox, ay + oy);
                let want = (p.at(px, py).clamp(0.0, 1.0) * 255.0).round() as i64;
                let got = FixedPlane::unorm8(f.at(px, py)) as i64;
                prop_assert!((got - want).abs() <= 1, "{got} {want} at {px},{py}");
            }
        }
    }

    /// A small triangle at (x, y) with vertex offsets `d`, 1/w values `q` and colours `c`.
    fn small_tri(
        x: f32,
        y: f32,
        d: [[f32; 2]; 3],
        q: [f32; 3],
        c: [[f32; 4]; 3],
    ) -> [RasterVertex; 3] {
        [0, 1, 2].map(|i| RasterVertex {
            win: [x + d[i][0], y + d[i][1], 0.5, q[i]],
            color: c[i],
            ..Default::default()
        })
    }

    proptest! {
        #[test]
        fn affine_colour_is_within_the_tolerance(
            x in 10f32..100.0,
            y in 10f32..100.0,
            d in proptest::collection::vec(0f32..7.0, 6..=6),
            q0 in 0.05f32..4.0,
            dq in proptest::collection::vec(0f32..0.004, 3..=3),
            base in proptest::collection::vec(0f32..1.0, 4..=4),
            dc in proptest::collection::vec(-0.3f32..0.3, 12..=12),
        ) {
            let st = RenderState { fb_width: 200, fb_height: 150, ..Default::default() };
            let q = [0, 1, 2].map(|i| q0 * (1.0 + dq[i]));
            let c = [0, 1, 2].map(|i| [0, 1, 2, 3].map(|k| (base[k] + dc[4 * i + k]).clamp(0.0, 1.0)));
            let v = small_tri(x, y, [[d[0], d[1]], [d[2], d[3]], [d[4], d[5]]], q, c);
            let Some(t) = setup(&st, &v[0], &v[1], &v[2]) else { return Ok(()) };
            // Only the triangles setup made affine are compared (the exact test below
            // checks the choice itself).
            if t.w.is_some() || t.flat.is_some() {
                return Ok(());
            }
            let p = v.map(|v| [v.win[0] as f64, v.win[1] as f64]);
            let area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
            for py in t.bbox[1]..t.bbox[3] {
                for px in t.bbox[0]..t.bbox[2] {
                    if !t.edges.iter().all(|e| e.at(px as i64, py as i64) >= 0) {
                        continue;
                    }
                    let (cx, cy) = (px as f64 + 0.5, py as f64 + 0.5);
                    let l1 = ((cx - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (cy - p[0][1])) / area;
                    let l2 = ((p[1][0] - p[0][0]) * (cy - p[0][1]) - (cx - p[0][0]) * (p[1][1] - p[0][1])) / area;
                    let l = [1.0 - l1 - l2, l1, l2];
                    let qs: f64 = (0..3).map(|i| l[i] * q[i] as f64).sum();
                    for k in 0..4 {
                        let exact = (0..3).map(|i| l[i] * q[i] as f64 * c[i][k] as f64).sum::<f64>() / qs * 255.0;
                        let f = t.fixed[k].at(px, py);
                        let fixed = f as f64 / (1 << COLOR_FRAC) as f64 - 0.5;
                        // The bound, plus the fixed-point planes' rounding (2^-16 per pixel of
                        // distance from the anchor) and the snapping of the vertices.
                        let slack = 255.0 * AFFINE_TOLERANCE + 0.02;
                        prop_assert!((fixed - exact).abs() <= slack, "{fixed} {exact} at {px},{py} ch {k}");
                        let want = exact.clamp(0.0, 255.0).round() as i64;
                        let got = FixedPlane::unorm8(f) as i64;
                        prop_assert!((got - want).abs() <= 1, "{got} {want}");
                    }
                }
            }
        }
    }

    #[test]
    fn affine_colour_is_chosen_only_within_the_tolerance() {
        let mut st = RenderState {
            fb_width: 200,
            fb_height: 150,
            ..Default::default()
        };
        let d = [[0.0, 0.0], [6.0, 1.0], [2.0, 5.0]];
        let c = [
            [0.2, 0.3, 0.4, 1.0],
            [0.7, 0.3, 0.4, 1.0],
            [0.2, 0.5, 0.4, 1.0],
        ];
        let flat = [[0.2, 0.3, 0.4, 1.0]; 3];
        let w = |st: &RenderState, q: [f32; 3], c| {
            let v = small_tri(20.0, 30.0, d, q, c);
            setup(st, &v[0], &v[1], &v[2]).unwrap().w.is_some()
        };
        // Range 0.5: (1.0005 - 1) * 0.5 is within 1/1024, (1.01 - 1) * 0.5 is not.
        assert!(!w(&st, [1.0, 1.0005, 1.0], c));
        assert!(!w(&st, [2.0, 2.0, 2.001], c));
        assert!(w(&st, [1.0, 1.01, 1.0], c));
        assert!(w(&st, [1.0, 1.0005, -1.0], c));
        // A flat colour needs no 1/w, unless another attribute reads it.
        assert!(!w(&st, [1.0, 1.5, 1.0], flat));
        st.fog = Some(super::super::FogState {
            mode: crate::enums::GL_LINEAR,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: [0.0; 4],
        });
        assert!(w(&st, [1.0, 1.5, 1.0], flat));
        assert!(w(&st, [1.0, 1.0005, 1.0], c));
    }

    #[test]
    fn floor_and_ceil_division() {
        assert_eq!(div_floor(7, 2), 3);
        assert_eq!(div_floor(-7, 2), -4);
        assert_eq!(div_floor(-6, 2), -3);
        assert_eq!(div_ceil(7, 2), 4);
        assert_eq!(div_ceil(-7, 2), -3);
        assert_eq!(div_ceil(6, 2), 3);
    }

    #[test]
    fn span_matches_per_pixel_test() {
        let edges = [
            Edge { a: 5, b: 3, c: -40 },
            Edge { a: -7, b: 2, c: 33 },
            Edge { a: 0, b: 1, c: -3 },
        ];
        for e in edges {
            for py in -5..10 {
                let (s0, s1) = e.span(py, -10, 20);
                for px in -10..20 {
                    assert_eq!(e.at(px, py) >= 0, px >= s0 && px < s1, "{e:?} {px} {py}");
                }
            }
        }
    }
}
