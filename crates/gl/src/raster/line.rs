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

use super::frags::FragSink;
use super::{RasterVertex, RenderState};
use crate::fragment::Attrs;
use crate::framebuffer::access::depth_to_fixed;
use crate::state::raster::LINE_WIDTH_RANGE;

/// Sub-pixel precision of window x, y for lines (bits).
const SUBPIXEL_BITS: i32 = 8;

/// Most fragments a segment produces along its length.
const MAX_LENGTH: i64 = 1 << 16;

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

/// What a segment's fragments interpolate.
struct Segment<'a> {
    v0: &'a RasterVertex,
    v1: &'a RasterVertex,
    z0: f32,
    z1: f32,
    zmax: u32,
}

impl Segment<'_> {
    /// Depth and attributes at parameter t in [0, 1] along the segment.
    fn at(&self, t: f32) -> (u32, Attrs) {
        let (v0, v1) = (self.v0, self.v1);
        let z = depth_to_fixed(self.z0 + t * (self.z1 - self.z0), self.zmax);
        // Perspective-correct weights.
        let (a0, a1) = ((1.0 - t) * v0.win[3], t * v1.win[3]);
        let sum = a0 + a1;
        let (t0, t1) = if sum != 0.0 && sum.is_finite() {
            (a0 / sum, a1 / sum)
        } else {
            (1.0 - t, t)
        };
        let mut a = Attrs {
            color: lerp4(&v0.color, &v1.color, t0, t1),
            secondary: lerp4(&v0.secondary, &v1.secondary, t0, t1),
            fog: v0.fog * t0 + v1.fog * t1,
            ..Default::default()
        };
        for u in 0..a.tex.len() {
            a.tex[u] = lerp4(&v0.tex[u], &v1.tex[u], t0, t1);
        }
        (z, a)
    }
}

/// Whether the stipple keeps fragment number `s`.
fn stipple_keeps(st: &RenderState, s: u32) -> bool {
    match st.line_stipple {
        Some((factor, pattern)) => pattern >> ((s / factor.max(1)) % 16) & 1 == 1,
        None => true,
    }
}

/// Rasterizes a segment; returns the stipple counter after its last fragment.
pub fn line(
    st: &RenderState,
    v0: &RasterVertex,
    v1: &RasterVertex,
    s: u32,
    sink: &mut FragSink,
) -> u32 {
    let (mut p0, mut p1) = (v0.win, v1.win);
    if !p0.iter().chain(p1.iter()).all(|c| c.is_finite()) {
        return s;
    }
    // Snap x, y to the sub-pixel grid (as Mesa's rasterizers do), so that an endpoint placed
    // on a pixel centre by the application stays there despite the float error of the
    // transforms, and the half-open rule includes the first pixel and not the last.
    for p in [&mut p0, &mut p1] {
        p[0] = snap(p[0]);
        p[1] = snap(p[1]);
    }
    let seg = Segment {
        v0,
        v1,
        z0: p0[2],
        z1: p1[2],
        zmax: crate::framebuffer::FramebufferConfig {
            depth_bits: st.depth_bits,
            ..Default::default()
        }
        .depth_max(),
    };
    let width = if st.line_width.is_nan() {
        1.0
    } else {
        st.line_width
            .clamp(LINE_WIDTH_RANGE[0], LINE_WIDTH_RANGE[1])
    };
    if st.line_smooth {
        smooth(st, &seg, [p0[0], p0[1]], [p1[0], p1[1]], width, s, sink)
    } else {
        aliased(st, &seg, [p0[0], p0[1]], [p1[0], p1[1]], width, s, sink)
    }
}

fn aliased(
    st: &RenderState,
    seg: &Segment,
    p0: [f32; 2],
    p1: [f32; 2],
    width: f32,
    mut s: u32,
    sink: &mut FragSink,
) -> u32 {
    let (dx, dy) = (p1[0] - p0[0], p1[1] - p0[1]);
    let x_major = dx.abs() >= dy.abs();
    let (major0, major1, len) = if x_major {
        (p0[0], p1[0], dx)
    } else {
        (p0[1], p1[1], dy)
    };
    if len == 0.0 {
        return s;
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
    let count = (last - first) * step + 1;
    if count <= 0 {
        return s;
    }
    let width = width.round() as i64;
    for k in 0..count.min(MAX_LENGTH) {
        let m = first + k * step;
        let t = ((m as f32 + 0.5) - major0) / len;
        let keep = stipple_keeps(st, s);
        s = s.wrapping_add(1);
        if !keep {
            continue;
        }
        let minor = if x_major {
            p0[1] + t * dy
        } else {
            p0[0] + t * dx
        };
        let (z, a) = seg.at(t);
        // Spec 3.4.2: the lowest fragment is that of the segment moved by -(w - 1) / 2.
        let mi = (minor - (width - 1) as f32 * 0.5).floor() as i64;
        for o in 0..width {
            let (px, py) = if x_major { (m, mi + o) } else { (mi + o, m) };
            if px.abs() < 1 << 24 && py.abs() < 1 << 24 {
                sink.push(px as i32, py as i32, z, &a);
            }
        }
    }
    s
}

/// Coverage of a pixel by the rectangle: `along` and `across` are the pixel centre's
/// coordinates along the segment (from p0) and across it, `len` the segment's length, `hw`
/// half the width.
fn coverage(along: f32, across: f32, len: f32, hw: f32) -> f32 {
    let c_across = (hw + 0.5 - across.abs()).clamp(0.0, 1.0);
    let c_along = ((along + 0.5).min(len) - (along - 0.5).max(0.0)).clamp(0.0, 1.0);
    c_across * c_along
}

fn smooth(
    st: &RenderState,
    seg: &Segment,
    p0: [f32; 2],
    p1: [f32; 2],
    width: f32,
    s: u32,
    sink: &mut FragSink,
) -> u32 {
    let (dx, dy) = (p1[0] - p0[0], p1[1] - p0[1]);
    let len = (dx * dx + dy * dy).sqrt();
    if len == 0.0 || len > MAX_LENGTH as f32 {
        return s;
    }
    let (ux, uy) = (dx / len, dy / len);
    // Major-axis pixels per unit of length, for the stipple counter.
    let major = ux.abs().max(uy.abs());
    let hw = width * 0.5;
    let reach = hw + 1.0;
    let lo = |a: f32, b: f32| (a.min(b) - reach).floor().max(-(1 << 24) as f32) as i32;
    let hi = |a: f32, b: f32| (a.max(b) + reach).ceil().min((1 << 24) as f32) as i32;
    let (x0, x1) = (lo(p0[0], p1[0]), hi(p0[0], p1[0]));
    let (y0, y1) = (lo(p0[1], p1[1]), hi(p0[1], p1[1]));
    for py in y0..y1 {
        let ry = py as f32 + 0.5 - p0[1];
        for px in x0..x1 {
            let rx = px as f32 + 0.5 - p0[0];
            let along = rx * ux + ry * uy;
            let across = ry * ux - rx * uy;
            let cov = coverage(along, across, len, hw);
            if cov <= 0.0 {
                continue;
            }
            let n = s.wrapping_add((along.max(0.0) * major) as u32);
            if !stipple_keeps(st, n) {
                continue;
            }
            let (z, a) = seg.at((along / len).clamp(0.0, 1.0));
            sink.push_covered(px, py, z, &a, cov);
        }
    }
    s.wrapping_add((len * major).round() as u32)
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
}
