//! Lines (spec 3.4). Aliased lines follow the diamond-exit rule approximated as Mesa does, by
//! stepping along the major axis: an x-major segment produces one fragment in each column
//! whose centre lies in [x0, x1) (half-open, so connected segments share no pixel), in the
//! row containing the segment at that centre; y-major alike. Wide lines (3.4.2) repeat each
//! fragment across the minor axis, round(width) pixels. Line stipple (3.4.2) keeps the
//! fragment when bit (s / factor) mod 16 of the pattern is set, s counting fragments.
//!
//! Antialiased lines (GL_LINE_SMOOTH, 3.4.3) are the rectangle of the line's width centred on
//! the segment, from endpoint to endpoint: every pixel it touches gets a fragment whose
//! coverage is the part of the pixel square inside it, estimated per axis of the rectangle
//! (across: clamp(w/2 + 1/2 - |distance|, 0, 1); along: the overlap of the pixel's extent
//! with the segment), exact for axis-aligned lines. The stipple counter s of an antialiased
//! fragment is its distance along the major axis from the first endpoint.
//!
//! Attributes are perspective-correct along the segment, depth linear.
//!
//! Why records drawn by the tiles: the calling thread only snaps the endpoints, records the
//! segment (`LineRec`, `record`) and bins it into the tiles it can reach (`tiles`: per tile
//! column along the major axis, the tile rows its pixels can reach there); each tile draws the
//! segment's pixels inside it (`draw`) in the scene's parallel phase. A pixel's position,
//! depth, attributes and coverage are computed from the record by the same f32 operations in
//! whichever tile draws it, and a segment produces each pixel at most once, so tiling changes
//! no bit. An aliased segment's per-column values (parameter, minor coordinate, depth,
//! perspective-correct colour) are computed for a tile's columns at once in lanes
//! (`Columns`, compiled per SIMD level); an antialiased one visits in each row only the span
//! its rectangle can touch (`row_span`). The fragments go to the tile's `frags::Out`: direct
//! writes for the states `kernel::fast_key` allows, else the generic fragment path.

use super::frags::Out;
use super::{RasterVertex, RenderState};
use crate::fragment::{self, pack, to_u8, Attrs};
use crate::framebuffer::access::depth_to_fixed;
use crate::framebuffer::TILE_SIZE;
use crate::limits::LINE_WIDTH_RANGE;

/// Sub-pixel precision of window x, y for lines (bits).
const SUBPIXEL_BITS: i32 = 8;

/// Most fragments a segment produces along its length.
const MAX_LENGTH: i64 = 1 << 16;

/// Minor coordinates are clamped to +-this before conversion: far outside any framebuffer,
/// and the widest line added to it stays in i32.
const MINOR_LIMIT: f32 = (1 << 26) as f32;

/// `c` rounded to the nearest multiple of 2^-SUBPIXEL_BITS (left alone when that cannot be
/// represented exactly: beyond 2^(23-SUBPIXEL_BITS) the float grid is already coarser).
fn snap(c: f32) -> f32 {
    let k = (1 << SUBPIXEL_BITS) as f32;
    if c.abs() < (1 << (23 - SUBPIXEL_BITS)) as f32 {
        (c * k).round() / k
    } else {
        c
    }
}

fn lerp4(a: &[f32; 4], b: &[f32; 4], t0: f32, t1: f32) -> [f32; 4] {
    [0, 1, 2, 3].map(|i| a[i] * t0 + b[i] * t1)
}

/// A segment as binned: snapped endpoints and what its fragments interpolate when the state
/// reads only the primary colour (else also its whole vertices, `full`).
#[derive(Clone, Copy, Debug)]
pub(super) struct LineRec {
    /// Window x, y of the endpoints, snapped to the sub-pixel grid.
    p0: [f32; 2],
    p1: [f32; 2],
    /// Window z and 1/w_clip of the endpoints.
    z: [f32; 2],
    w: [f32; 2],
    color: [[f32; 4]; 2],
    /// The stipple counter at the first fragment.
    s: u32,
    /// Index of the two whole vertices in the scene's vertex store (`prims::Prims`), or
    /// `prims::NONE`.
    pub(super) full: u32,
}

/// Perspective-correct weights of the endpoints at parameter t.
#[inline(always)]
fn weights(t: f32, w0: f32, w1: f32) -> (f32, f32) {
    let (a0, a1) = ((1.0 - t) * w0, t * w1);
    let sum = a0 + a1;
    if sum != 0.0 && sum.is_finite() {
        (a0 / sum, a1 / sum)
    } else {
        (1.0 - t, t)
    }
}

/// The attributes at parameter t of the segment between `v` (every attribute the generic
/// fragment path reads).
fn attrs(v: &[RasterVertex; 2], t: f32) -> Attrs {
    let (t0, t1) = weights(t, v[0].win[3], v[1].win[3]);
    let mut a = Attrs {
        color: lerp4(&v[0].color, &v[1].color, t0, t1),
        secondary: lerp4(&v[0].secondary, &v[1].secondary, t0, t1),
        fog: v[0].fog * t0 + v[1].fog * t1,
        ..Default::default()
    };
    for u in 0..a.tex.len() {
        a.tex[u] = lerp4(&v[0].tex[u], &v[1].tex[u], t0, t1);
    }
    a
}

/// Whether the stipple keeps fragment number `s`.
fn stipple_keeps(st: &RenderState, s: u32) -> bool {
    match st.line_stipple {
        Some((factor, pattern)) => pattern >> ((s / factor.max(1)) % 16) & 1 == 1,
        None => true,
    }
}

/// The state's line width within the supported range (NaN: 1).
fn width(st: &RenderState) -> f32 {
    if st.line_width.is_nan() {
        1.0
    } else {
        st.line_width
            .clamp(LINE_WIDTH_RANGE[0], LINE_WIDTH_RANGE[1])
    }
}

fn zmax(st: &RenderState) -> u32 {
    crate::framebuffer::FramebufferConfig {
        depth_bits: st.depth_bits,
        ..Default::default()
    }
    .depth_max()
}

/// Records a segment whose first fragment has stipple counter `s`; returns the record (None
/// when it produces no fragment) and the counter after its last fragment.
pub(super) fn record(
    st: &RenderState,
    v0: &RasterVertex,
    v1: &RasterVertex,
    s: u32,
) -> (Option<LineRec>, u32) {
    let (p0, p1) = (v0.win, v1.win);
    if !p0.iter().chain(p1.iter()).all(|c| c.is_finite()) {
        return (None, s);
    }
    // Snap x, y to the sub-pixel grid (as Mesa's rasterizers do), so that an endpoint placed
    // on a pixel centre by the application stays there despite the float error of the
    // transforms, and the half-open rule includes the first pixel and not the last.
    let rec = LineRec {
        p0: [snap(p0[0]), snap(p0[1])],
        p1: [snap(p1[0]), snap(p1[1])],
        z: [p0[2], p1[2]],
        w: [p0[3], p1[3]],
        color: [v0.color, v1.color],
        s,
        full: super::prims::NONE,
    };
    if st.line_smooth {
        match Smooth::of(&rec, width(st)) {
            Some(g) => (Some(rec), s.wrapping_add((g.len * g.major).round() as u32)),
            None => (None, s),
        }
    } else {
        match Steps::of(&rec, width(st)) {
            Some(g) => (Some(rec), s.wrapping_add(g.count as u32)),
            None => (None, s),
        }
    }
}

/// Calls `visit(tx, ty)` for every tile (of the grid of TILE_SIZE squares) holding a pixel of
/// `rect` (x0, y0, x1, y1, exclusive) that the segment can produce: a superset of those it
/// produces.
pub(super) fn tiles(st: &RenderState, r: &LineRec, rect: [i32; 4], visit: impl FnMut(i32, i32)) {
    let width = width(st);
    if st.line_smooth {
        let Some(g) = Smooth::of(r, width) else {
            return;
        };
        let reach = g.reach as f64;
        // The centre line's minor coordinate at major coordinate m, within reach of the
        // segment: a covered pixel's centre is less than (w/2 + 1/2) sqrt 2 from it across
        // the minor axis, and at most w/2 + 1 beyond the endpoints along the major one.
        let (p0, p1) = (r.p0.map(f64::from), r.p1.map(f64::from));
        let x_major = (p1[0] - p0[0]).abs() >= (p1[1] - p0[1]).abs();
        let (a, b) = if x_major { (0, 1) } else { (1, 0) };
        let (lo, hi) = (p0[a].min(p1[a]) - reach, p0[a].max(p1[a]) + reach);
        let slope = (p1[b] - p0[b]) / (p1[a] - p0[a]);
        let centre = |m: f64| p0[b] + (m.clamp(lo, hi) - p0[a]) * slope;
        let margin = reach * 1.5 + 2.0;
        let range = |ma: i32, mb: i32| {
            let (ya, yb) = (centre(ma as f64), centre(mb as f64 + 1.0));
            let (y0, y1) = (ya.min(yb) - margin, ya.max(yb) + margin);
            (
                y0.max(-MINOR_LIMIT as f64) as i32,
                y1.min(MINOR_LIMIT as f64) as i32,
            )
        };
        let (mlo, mhi) = (lo.floor().max(-1e9) as i32, hi.ceil().min(1e9) as i32);
        columns(x_major, mlo, mhi, rect, range, visit);
    } else {
        let Some(g) = Steps::of(r, width) else {
            return;
        };
        let (clo, chi) = if g.x_major {
            (rect[0], rect[2])
        } else {
            (rect[1], rect[3])
        };
        let Some((mlo, mhi)) = g.columns_in(clo, chi) else {
            return;
        };
        // The lowest fragment of a column is monotonic in the column (the same f32
        // operations as `Columns`), so the ends of a range of columns bound it.
        let range = |ma: i32, mb: i32| {
            let (la, lb) = (g.low(ma), g.low(mb));
            match (la, lb) {
                (Some(la), Some(lb)) => (la.min(lb) - 1, la.max(lb) + g.width as i32 + 1),
                _ => (i32::MIN / 2, i32::MAX / 2),
            }
        };
        columns(g.x_major, mlo, mhi, rect, range, visit);
    }
}

/// Visits the tiles of `rect` in the tile columns (rows for y-major) covering major pixels
/// mlo..=mhi, and in each the tile rows (columns) covering the minor pixels `range(ma, mb)`
/// (inclusive) gives for its major pixels ma..=mb.
fn columns(
    x_major: bool,
    mlo: i32,
    mhi: i32,
    rect: [i32; 4],
    range: impl Fn(i32, i32) -> (i32, i32),
    mut visit: impl FnMut(i32, i32),
) {
    let ts = TILE_SIZE as i32;
    let (clo, chi, nlo, nhi) = if x_major {
        (rect[0], rect[2], rect[1], rect[3])
    } else {
        (rect[1], rect[3], rect[0], rect[2])
    };
    let (mlo, mhi) = (mlo.max(clo), mhi.min(chi - 1));
    if mlo > mhi || nlo >= nhi {
        return;
    }
    for c in mlo / ts..=mhi / ts {
        let (ma, mb) = (mlo.max(c * ts), mhi.min(c * ts + ts - 1));
        let (lo, hi) = range(ma, mb);
        let (lo, hi) = (lo.max(nlo), hi.min(nhi - 1));
        if lo > hi {
            continue;
        }
        for n in lo / ts..=hi / ts {
            if x_major {
                visit(c, n);
            } else {
                visit(n, c);
            }
        }
    }
}

/// Draws the segment's fragments inside `clip` (part of one tile and of the state's write
/// rectangle) into `out`; `full` are its whole vertices when the output reads them.
pub(super) fn draw<O: Out>(
    st: &RenderState,
    r: &LineRec,
    full: Option<&[RasterVertex; 2]>,
    clip: [i32; 4],
    out: &mut O,
) {
    if st.line_smooth {
        smooth(st, r, full, clip, out);
    } else {
        aliased(st, r, full, clip, out);
    }
}

/// An aliased segment's fragments along its major axis: column (row for y-major) m = first +
/// k * step for k in 0..count, at parameter t = ((m + 0.5) - major0) / len, with its lowest
/// fragment at floor(minor0 + t * dminor - half).
#[derive(Clone, Copy)]
struct Steps {
    x_major: bool,
    major0: f32,
    len: f32,
    minor0: f32,
    dminor: f32,
    first: i64,
    step: i64,
    /// At most MAX_LENGTH, at least 1.
    count: i64,
    /// Fragments across: round(width).
    width: i64,
    /// Spec 3.4.2: the lowest fragment is that of the segment moved by -(w - 1) / 2.
    half: f32,
}

impl Steps {
    fn of(r: &LineRec, width: f32) -> Option<Steps> {
        let (p0, p1) = (r.p0, r.p1);
        let (dx, dy) = (p1[0] - p0[0], p1[1] - p0[1]);
        let x_major = dx.abs() >= dy.abs();
        let (major0, major1, len, minor0, dminor) = if x_major {
            (p0[0], p1[0], dx, p0[1], dy)
        } else {
            (p0[1], p1[1], dy, p0[0], dx)
        };
        if len == 0.0 {
            return None;
        }
        // Columns (rows) whose centre c+0.5 lies in [major0, major1) in the direction of travel.
        let (first, last, step): (i64, i64, i64) = if len > 0.0 {
            (
                (major0 - 0.5).ceil() as i64,
                (major1 - 0.5).ceil() as i64 - 1,
                1,
            )
        } else {
            (
                (major0 - 0.5).floor() as i64,
                (major1 - 0.5).floor() as i64 + 1,
                -1,
            )
        };
        let count = last.wrapping_sub(first).wrapping_mul(step).wrapping_add(1);
        if count <= 0 {
            return None;
        }
        let width = width.round() as i64;
        Some(Steps {
            x_major,
            major0,
            len,
            minor0,
            dminor,
            first,
            step,
            count: count.min(MAX_LENGTH),
            width,
            half: (width - 1) as f32 * 0.5,
        })
    }

    /// The segment's columns lo..=hi within columns clo..chi (exclusive), None if none.
    fn columns_in(&self, clo: i32, chi: i32) -> Option<(i32, i32)> {
        let last = self.first.saturating_add((self.count - 1) * self.step);
        let lo = self.first.min(last).max(clo as i64);
        let hi = self.first.max(last).min(chi as i64 - 1);
        (lo <= hi).then_some((lo as i32, hi as i32))
    }

    /// The parameter at the centre of column m.
    #[inline(always)]
    fn t(&self, m: f32) -> f32 {
        ((m + 0.5) - self.major0) / self.len
    }

    /// The lowest fragment's minor coordinate of column m as `Columns` computes it (None
    /// for NaN, which lands on 0 as the conversion to an integer does).
    fn low(&self, m: i32) -> Option<i32> {
        let f = (self.minor0 + self.t(m as f32) * self.dminor - self.half).floor();
        (!f.is_nan()).then(|| f.clamp(-MINOR_LIMIT, MINOR_LIMIT) as i32)
    }
}

/// One tile's columns of an aliased segment (column j is major coordinate m0 + j), computed
/// in lanes: t, the lowest fragment, depth and the perspective-correct colour, also packed.
struct Columns {
    t: [f32; TILE_SIZE],
    low: [i32; TILE_SIZE],
    z: [u32; TILE_SIZE],
    color: [[f32; TILE_SIZE]; 4],
    packed: [u32; TILE_SIZE],
}

/// Computes `Columns` compiled per SIMD level (the same f32 operations at every level).
struct ColumnsKernel<'a> {
    g: &'a Steps,
    r: &'a LineRec,
    m0: i32,
    zmax: Option<u32>,
    out: &'a mut Columns,
}

impl simd::Kernel for ColumnsKernel<'_> {
    type Output = ();

    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // lane loops index several arrays alike
    fn run(self) {
        let ColumnsKernel {
            g,
            r,
            m0,
            zmax,
            out,
        } = self;
        for j in 0..TILE_SIZE {
            let t = g.t((m0 + j as i32) as f32);
            out.t[j] = t;
            let f = (g.minor0 + t * g.dminor - g.half).floor();
            // NaN converts to 0, as `as` does.
            let f = if f.is_nan() { 0.0 } else { f };
            #[allow(clippy::manual_clamp)]
            let f = f.max(-MINOR_LIMIT).min(MINOR_LIMIT);
            out.low[j] = simd::f32_to_i32(f);
            let (a0, a1) = ((1.0 - t) * r.w[0], t * r.w[1]);
            let sum = a0 + a1;
            let ok = sum != 0.0 && sum.abs() < f32::INFINITY;
            let t0 = if ok { a0 / sum } else { 1.0 - t };
            let t1 = if ok { a1 / sum } else { t };
            let mut p = 0;
            for ch in 0..4 {
                let c = r.color[0][ch] * t0 + r.color[1][ch] * t1;
                out.color[ch][j] = c;
                p |= to_u8(c) << (8 * ch);
            }
            out.packed[j] = p;
        }
        if let Some(zmax) = zmax {
            let dz = r.z[1] - r.z[0];
            for j in 0..TILE_SIZE {
                out.z[j] = depth_to_fixed(r.z[0] + out.t[j] * dz, zmax);
            }
        }
    }
}

fn aliased<O: Out>(
    st: &RenderState,
    r: &LineRec,
    full: Option<&[RasterVertex; 2]>,
    clip: [i32; 4],
    out: &mut O,
) {
    let Some(g) = Steps::of(r, width(st)) else {
        return;
    };
    let (clo, chi, nlo, nhi) = if g.x_major {
        (clip[0], clip[2], clip[1], clip[3])
    } else {
        (clip[1], clip[3], clip[0], clip[2])
    };
    let Some((lo, hi)) = g.columns_in(clo, chi) else {
        return;
    };
    if nlo >= nhi {
        return;
    }
    // The clip is inside one tile: at most TILE_SIZE columns.
    let n = (hi - lo + 1) as usize;
    debug_assert!(n <= TILE_SIZE);
    let mut c = Columns {
        t: [0.0; TILE_SIZE],
        low: [0; TILE_SIZE],
        z: [0; TILE_SIZE],
        color: [[0.0; TILE_SIZE]; 4],
        packed: [0; TILE_SIZE],
    };
    st.level.dispatch(ColumnsKernel {
        g: &g,
        r,
        m0: lo,
        zmax: out.needs_z().then(|| zmax(st)),
        out: &mut c,
    });
    // Fragment number k of the segment is column lo + j.
    let k0 = (lo as i64 - g.first) * g.step;
    let width = g.width as i32;
    for j in 0..n.min(TILE_SIZE) {
        let k = k0 + j as i64 * g.step;
        if !stipple_keeps(st, r.s.wrapping_add(k as u32)) {
            continue;
        }
        let m = lo + j as i32;
        let (a, b) = (c.low[j].max(nlo), (c.low[j] + width).min(nhi));
        if a >= b {
            continue;
        }
        let (color, packed) = match full {
            Some(v) if out.full() => {
                let c = fragment::shade(st, &attrs(v, c.t[j]));
                (c, pack(c))
            }
            _ => ([0, 1, 2, 3].map(|ch| c.color[ch][j]), c.packed[j]),
        };
        for o in a..b {
            let (x, y) = if g.x_major { (m, o) } else { (o, m) };
            out.put(x, y, c.z[j], color, packed);
        }
    }
}

/// An antialiased segment: its length, direction and reach.
#[derive(Clone, Copy)]
struct Smooth {
    len: f32,
    ux: f32,
    uy: f32,
    /// Major-axis pixels per unit of length, for the stipple counter.
    major: f32,
    hw: f32,
    reach: f32,
}

impl Smooth {
    fn of(r: &LineRec, width: f32) -> Option<Smooth> {
        let (dx, dy) = (r.p1[0] - r.p0[0], r.p1[1] - r.p0[1]);
        let len = (dx * dx + dy * dy).sqrt();
        if len == 0.0 || len > MAX_LENGTH as f32 {
            return None;
        }
        let (ux, uy) = (dx / len, dy / len);
        let hw = width * 0.5;
        Some(Smooth {
            len,
            ux,
            uy,
            major: ux.abs().max(uy.abs()),
            hw,
            reach: hw + 1.0,
        })
    }
}

/// Coverage of a pixel by the rectangle: `along` and `across` are the pixel centre's
/// coordinates along the segment (from p0) and across it, `len` the segment's length, `hw`
/// half the width.
fn coverage(along: f32, across: f32, len: f32, hw: f32) -> f32 {
    let c_across = (hw + 0.5 - across.abs()).clamp(0.0, 1.0);
    let c_along = ((along + 0.5).min(len) - (along - 0.5).max(0.0)).clamp(0.0, 1.0);
    c_across * c_along
}

/// The pixels x0..x1 of the row whose centre is `ry` above p0 that can have coverage: those
/// whose centre is within (-1/2, len + 1/2) along the segment and less than w/2 + 1/2 across
/// it, widened by the f32 evaluation error of `smooth` plus one pixel (a superset).
fn row_span(g: &Smooth, p0x: f32, ry: f32, ext: f64, x0: i32, x1: i32) -> (i32, i32) {
    let (ux, uy, ry) = (g.ux as f64, g.uy as f64, ry as f64);
    // Error bound of along / across as f32 computes them, for |rx|, |ry| up to `ext`.
    let e = 1e-6 * (ext + ry.abs()) + 1e-6;
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    // along = rx * ux + ry * uy in (-1/2 - e, len + 1/2 + e).
    if ux.abs() > 1e-9 {
        let a = (-0.5 - e - ry * uy) / ux;
        let b = (g.len as f64 + 0.5 + e - ry * uy) / ux;
        lo = lo.max(a.min(b));
        hi = hi.min(a.max(b));
    }
    // across = ry * ux - rx * uy in (-(w/2 + 1/2 + e), w/2 + 1/2 + e).
    if uy.abs() > 1e-9 {
        let h = (g.hw + 0.5) as f64 + e;
        let a = (ry * ux - h) / uy;
        let b = (ry * ux + h) / uy;
        lo = lo.max(a.min(b));
        hi = hi.min(a.max(b));
    }
    // rx = px + 1/2 - p0x.
    let p0x = p0x as f64;
    let a = (lo + p0x - 0.5).floor() - 1.0;
    let b = (hi + p0x - 0.5).ceil() + 2.0;
    (
        (a.max(x0 as f64) as i32).min(x1),
        (b.min(x1 as f64) as i32).max(x0),
    )
}

fn smooth<O: Out>(
    st: &RenderState,
    r: &LineRec,
    full: Option<&[RasterVertex; 2]>,
    clip: [i32; 4],
    out: &mut O,
) {
    let Some(g) = Smooth::of(r, width(st)) else {
        return;
    };
    let (p0, p1) = (r.p0, r.p1);
    let reach = g.reach;
    let lo = |a: f32, b: f32| (a.min(b) - reach).floor().max(-(1 << 24) as f32) as i32;
    let hi = |a: f32, b: f32| (a.max(b) + reach).ceil().min((1 << 24) as f32) as i32;
    let (x0, x1) = (lo(p0[0], p1[0]).max(clip[0]), hi(p0[0], p1[0]).min(clip[2]));
    let (y0, y1) = (lo(p0[1], p1[1]).max(clip[1]), hi(p0[1], p1[1]).min(clip[3]));
    if x0 >= x1 {
        return;
    }
    let ext = (x0 as f64 + 0.5 - p0[0] as f64)
        .abs()
        .max((x1 as f64 + 0.5 - p0[0] as f64).abs());
    let zmax = zmax(st);
    for py in y0..y1 {
        let ry = py as f32 + 0.5 - p0[1];
        let (xa, xb) = row_span(&g, p0[0], ry, ext, x0, x1);
        for px in xa..xb {
            let rx = px as f32 + 0.5 - p0[0];
            let along = rx * g.ux + ry * g.uy;
            let across = ry * g.ux - rx * g.uy;
            let cov = coverage(along, across, g.len, g.hw);
            if cov <= 0.0 {
                continue;
            }
            let n = r.s.wrapping_add((along.max(0.0) * g.major) as u32);
            if !stipple_keeps(st, n) {
                continue;
            }
            let t = (along / g.len).clamp(0.0, 1.0);
            let z = depth_to_fixed(r.z[0] + t * (r.z[1] - r.z[0]), zmax);
            let mut c = match full {
                Some(v) if out.full() => fragment::shade(st, &attrs(v, t)),
                _ => {
                    let (t0, t1) = weights(t, r.w[0], r.w[1]);
                    lerp4(&r.color[0], &r.color[1], t0, t1)
                }
            };
            c[3] *= cov;
            out.put(px, py, z, c, pack(c));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snapping_keeps_pixel_centres() {
        assert_eq!(snap(10.500001), 10.5);
        assert_eq!(snap(-3.251), -3.25);
        assert_eq!(snap(1e7), 1e7);
    }

    #[test]
    fn smooth_coverage_sums_to_the_rectangle_area() {
        // Spec 3.4.3: coverage is the area of the rectangle inside each pixel, so over all
        // pixels it sums to length x width, for any direction.
        for (len, width) in [(20.0f32, 1.0f32), (13.7, 3.0), (30.0, 6.5)] {
            for k in 0..8 {
                let a = k as f32 * 0.39 + 0.1;
                let (ux, uy) = (a.cos(), a.sin());
                let (ox, oy) = (40.3f32, 40.6f32);
                let mut sum = 0.0;
                for py in 0..100 {
                    for px in 0..100 {
                        let (rx, ry) = (px as f32 + 0.5 - ox, py as f32 + 0.5 - oy);
                        sum += coverage(rx * ux + ry * uy, ry * ux - rx * uy, len, width / 2.0);
                    }
                }
                let area = len * width;
                assert!(
                    (sum - area).abs() < 0.06 * area,
                    "len {len} width {width} angle {a}: {sum} vs {area}"
                );
            }
        }
    }

    #[test]
    fn smooth_axis_aligned_line_covers_its_rows_exactly() {
        // A horizontal width-2 line along y = 10 from x = 2 to 6 covers rows 9 and 10 fully.
        for (px, py, want) in [
            (3, 9, 1.0),
            (3, 10, 1.0),
            (3, 8, 0.0),
            (3, 11, 0.0),
            (6, 9, 0.0),
        ] {
            let (rx, ry) = (px as f32 + 0.5 - 2.0, py as f32 + 0.5 - 10.0);
            assert_eq!(coverage(rx, ry, 4.0, 1.0), want, "pixel {px},{py}");
        }
    }

    /// Every pixel with coverage lies in its row's span, for segments in every direction,
    /// width and position (also far from the origin).
    #[test]
    fn row_spans_hold_every_covered_pixel() {
        let mut seed = 5u32;
        let mut rnd = move || {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            (seed >> 8) as f32 / (1 << 24) as f32
        };
        for case in 0..300 {
            let scale = [1.0, 40.0, 3000.0][case % 3];
            let p0 = [snap(rnd() * 80.0 - 10.0), snap(rnd() * 80.0 - 10.0)];
            let p1 = [
                snap(p0[0] + (rnd() - 0.5) * scale),
                snap(p0[1] + (rnd() - 0.5) * scale),
            ];
            let width = [1.0, 1.5, 3.0, 10.0][case % 4];
            let r = LineRec {
                p0,
                p1,
                z: [0.0; 2],
                w: [1.0; 2],
                color: [[1.0; 4]; 2],
                s: 0,
                full: 0,
            };
            let Some(g) = Smooth::of(&r, width) else {
                continue;
            };
            let (x0, x1) = (-20, 100);
            let ext = 200.0;
            for py in -20..100 {
                let ry = py as f32 + 0.5 - p0[1];
                let (a, b) = row_span(&g, p0[0], ry, ext, x0, x1);
                for px in x0..x1 {
                    let rx = px as f32 + 0.5 - p0[0];
                    let cov = coverage(rx * g.ux + ry * g.uy, ry * g.ux - rx * g.uy, g.len, g.hw);
                    if cov > 0.0 {
                        assert!(a <= px && px < b, "case {case}: {px},{py} outside {a}..{b}");
                    }
                }
            }
        }
    }
}
