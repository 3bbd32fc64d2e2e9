//! Points (spec 3.3). Aliased: a square of side round(size) (at least 1) centred as the spec
//! says: for odd sides on the pixel containing the point, for even sides on the nearest pixel
//! corner. Antialiased (GL_POINT_SMOOTH, 3.3.1): every pixel square the circle of diameter
//! `size` around the point touches gets a fragment whose coverage is the part of the square
//! inside the circle: 1 inside, 0 outside, and for the squares the circle crosses the
//! fraction of an 8x8 grid of sample points inside it. Every fragment takes the vertex's
//! attributes.
//!
//! Why records drawn by the tiles: the calling thread records a point (`PointRec`: position,
//! fixed-point depth, size, colour) and bins it into the tiles of its pixel square (`bounds`);
//! each tile draws the pixels inside it (`draw`), shading the point once (all its fragments
//! have the same attributes) and handing the fragments to the tile's `frags::Out`.

use super::frags::Out;
use super::{RasterVertex, RenderState};
use crate::fragment::{self, pack, Attrs};
use crate::framebuffer::access::depth_to_fixed;
use crate::limits::POINT_SIZE_RANGE;

/// The first pixel of the square for a point at `c` with side `w`.
fn extent(c: f32, w: i32) -> i64 {
    if w % 2 == 1 {
        c.floor() as i32 as i64 - ((w - 1) / 2) as i64
    } else {
        (c + 0.5).floor() as i32 as i64 - (w / 2) as i64
    }
}

/// The point's width after the implementation's size range (spec 3.3: sizes are clamped to
/// it; NaN is taken as 1).
fn clamped_size(size: f32) -> f32 {
    if size.is_nan() {
        return 1.0;
    }
    size.clamp(POINT_SIZE_RANGE[0], POINT_SIZE_RANGE[1])
}

/// A point as binned.
#[derive(Clone, Copy, Debug)]
pub(super) struct PointRec {
    x: f32,
    y: f32,
    /// Depth-buffer value.
    z: u32,
    /// Size within the range.
    size: f32,
    color: [f32; 4],
    /// Index of the whole vertex in the scene's vertex store (`prims::Prims`), or
    /// `prims::NONE`.
    pub(super) full: u32,
}

/// Records a point (None when its position is not finite).
pub(super) fn record(st: &RenderState, v: &RasterVertex) -> Option<PointRec> {
    let [x, y, z, _] = v.win;
    if !(x.is_finite() && y.is_finite() && z.is_finite()) {
        return None;
    }
    let zmax = crate::framebuffer::FramebufferConfig {
        depth_bits: st.depth_bits,
        ..Default::default()
    }
    .depth_max();
    Some(PointRec {
        x,
        y,
        z: depth_to_fixed(z, zmax),
        size: clamped_size(v.point_size),
        color: v.color,
        full: super::prims::NONE,
    })
}

/// The pixels x0, y0, x1, y1 (exclusive) the point can produce fragments in, within `clip`
/// (empty: x0 >= x1 or y0 >= y1).
pub(super) fn bounds(st: &RenderState, p: &PointRec, clip: [i32; 4]) -> [i32; 4] {
    let (x0, y0, x1, y1) = if st.point_smooth {
        let reach = p.size * 0.5 + 0.5;
        let (x0, x1) = ((p.x - reach).floor() as i32, (p.x + reach).ceil() as i32);
        let (y0, y1) = ((p.y - reach).floor() as i32, (p.y + reach).ceil() as i32);
        (x0 as i64, y0 as i64, x1 as i64, y1 as i64)
    } else {
        let w = p.size.round() as i32;
        let (x0, y0) = (extent(p.x, w), extent(p.y, w));
        (x0, y0, x0 + w as i64, y0 + w as i64)
    };
    let c = |v: i64, lo: i32, hi: i32| v.clamp(lo as i64, hi as i64) as i32;
    [
        c(x0, clip[0], clip[2]),
        c(y0, clip[1], clip[3]),
        c(x1, clip[0], clip[2]),
        c(y1, clip[1], clip[3]),
    ]
}

/// Draws the point's fragments inside `clip` (part of one tile and of the state's write
/// rectangle) into `out`; `full` is its whole vertex when the output reads it.
pub(super) fn draw<O: Out>(
    st: &RenderState,
    p: &PointRec,
    full: Option<&RasterVertex>,
    clip: [i32; 4],
    out: &mut O,
) {
    let [x0, y0, x1, y1] = bounds(st, p, clip);
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    let color = match full {
        Some(v) if out.full() => fragment::shade(
            st,
            &Attrs {
                color: v.color,
                secondary: v.secondary,
                fog: v.fog,
                tex: v.tex,
                ..Default::default()
            },
        ),
        _ => p.color,
    };
    if !st.point_smooth {
        let packed = pack(color);
        for py in y0..y1 {
            for px in x0..x1 {
                out.put(px, py, p.z, color, packed);
            }
        }
        return;
    }
    let r = p.size * 0.5;
    for py in y0..y1 {
        let dy = py as f32 + 0.5 - p.y;
        for px in x0..x1 {
            let dx = px as f32 + 0.5 - p.x;
            let cov = coverage(r, dx, dy);
            if cov > 0.0 {
                let mut c = color;
                c[3] *= cov;
                out.put(px, py, p.z, c, pack(c));
            }
        }
    }
}

/// Samples per pixel side for pixels the disc's edge crosses.
const SAMPLES: i32 = 8;

/// Coverage of the pixel whose centre is (dx, dy) from the centre of a disc of radius `r`:
/// 1 or 0 when the whole square is inside or outside, else the fraction of a regular
/// SAMPLES x SAMPLES grid of points of the square inside the disc.
fn coverage(r: f32, dx: f32, dy: f32) -> f32 {
    const HALF_DIAGONAL: f32 = std::f32::consts::FRAC_1_SQRT_2;
    let d = (dx * dx + dy * dy).sqrt();
    if d + HALF_DIAGONAL <= r {
        return 1.0;
    }
    if d - HALF_DIAGONAL >= r {
        return 0.0;
    }
    let step = 1.0 / SAMPLES as f32;
    let mut inside = 0;
    for j in 0..SAMPLES {
        let sy = dy - 0.5 + (j as f32 + 0.5) * step;
        for i in 0..SAMPLES {
            let sx = dx - 0.5 + (i as f32 + 0.5) * step;
            if sx * sx + sy * sy <= r * r {
                inside += 1;
            }
        }
    }
    inside as f32 / (SAMPLES * SAMPLES) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smooth_coverage_sums_to_the_disc_area() {
        // Spec 3.3.1: the coverage of the pixels is the area of the disc inside them, so the
        // sum is the disc's area wherever the centre lies (up to the sampling error).
        for size in [1.0f32, 2.0, 3.5, 8.0, 20.0] {
            for (cx, cy) in [(10.5, 10.5), (10.0, 10.0), (10.3, 10.8)] {
                let r = size / 2.0;
                let mut sum = 0.0;
                for py in 0..40 {
                    for px in 0..40 {
                        let (dx, dy) = (px as f32 + 0.5 - cx, py as f32 + 0.5 - cy);
                        sum += coverage(r, dx, dy);
                    }
                }
                let area = std::f32::consts::PI * r * r;
                assert!(
                    (sum - area).abs() < 0.02 * area + 0.05,
                    "size {size} at ({cx}, {cy}): {sum} vs {area}"
                );
            }
        }
    }

    #[test]
    fn sizes_are_clamped_to_the_range() {
        assert_eq!(clamped_size(0.2), POINT_SIZE_RANGE[0]);
        assert_eq!(clamped_size(1e9), POINT_SIZE_RANGE[1]);
        assert_eq!(clamped_size(f32::NAN), 1.0);
        assert_eq!(clamped_size(7.5), 7.5);
    }
}
