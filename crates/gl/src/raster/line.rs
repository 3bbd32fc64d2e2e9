//! Non-antialiased lines (spec 3.4): the diamond-exit rule approximated as Mesa does, by
//! stepping along the major axis: an x-major segment produces one fragment in each column
//! whose centre lies in [x0, x1) (half-open, so connected segments share no pixel), in the
//! row containing the segment at that centre; y-major alike. Wide lines (3.4.2) repeat each
//! fragment across the minor axis, round(width) pixels. Line stipple (3.4.2) keeps the
//! fragment when bit (s / factor) mod 16 of the pattern is set, s counting fragments.
//! Attributes are perspective-correct along the segment, depth linear.

use super::frags::FragSink;
use super::{RasterVertex, RenderState};
use crate::fragment::Attrs;
use crate::framebuffer::access::depth_to_fixed;

fn lerp4(a: &[f32; 4], b: &[f32; 4], t0: f32, t1: f32) -> [f32; 4] {
    [0, 1, 2, 3].map(|i| a[i] * t0 + b[i] * t1)
}

/// Rasterizes a segment; returns the stipple counter after its last fragment.
pub fn line(
    st: &RenderState,
    v0: &RasterVertex,
    v1: &RasterVertex,
    mut s: u32,
    sink: &mut FragSink,
) -> u32 {
    let (p0, p1) = (v0.win, v1.win);
    if !p0.iter().chain(p1.iter()).all(|c| c.is_finite()) {
        return s;
    }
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
    let width = (st.line_width.round() as i32).clamp(1, 64);
    let zmax = crate::framebuffer::FramebufferConfig {
        depth_bits: st.depth_bits,
        ..Default::default()
    }
    .depth_max();
    let (w0, w1) = (v0.win[3], v1.win[3]);
    let count = count.min(1 << 16);
    for k in 0..count {
        let m = first + k * step;
        let t = ((m as f32 + 0.5) - major0) / len;
        let keep = match st.line_stipple {
            Some((factor, pattern)) => pattern >> ((s / factor.max(1)) % 16) & 1 == 1,
            None => true,
        };
        s = s.wrapping_add(1);
        if !keep {
            continue;
        }
        let minor = if x_major {
            p0[1] + t * dy
        } else {
            p0[0] + t * dx
        };
        let z = depth_to_fixed(p0[2] + t * (p1[2] - p0[2]), zmax);
        // Perspective-correct weights.
        let (a0, a1) = ((1.0 - t) * w0, t * w1);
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
        let mi = minor.floor() as i64 - ((width - 1) / 2) as i64;
        for o in 0..width as i64 {
            let (px, py) = if x_major { (m, mi + o) } else { (mi + o, m) };
            if px.abs() < 1 << 24 && py.abs() < 1 << 24 {
                sink.push(px as i32, py as i32, z, &a);
            }
        }
    }
    s
}
