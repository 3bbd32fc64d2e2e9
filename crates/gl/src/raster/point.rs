//! Points (spec 3.3). Aliased: a square of side round(size) (at least 1) centred as the spec
//! says: for odd sides on the pixel containing the point, for even sides on the nearest pixel
//! corner. Antialiased (GL_POINT_SMOOTH, 3.3.1): every pixel square the circle of diameter
//! `size` around the point touches gets a fragment whose coverage is the part of the square
//! inside the circle: 1 inside, 0 outside, and for the squares the circle crosses the
//! fraction of an 8x8 grid of sample points inside it. Every fragment takes the vertex's
//! attributes.

use super::frags::FragSink;
use super::{RasterVertex, RenderState};
use crate::fragment::Attrs;
use crate::framebuffer::access::depth_to_fixed;
use crate::state::raster::POINT_SIZE_RANGE;

/// The first pixel and side of the square for a point at `c` with side `w`.
fn extent(c: f32, w: i32) -> i32 {
    if w % 2 == 1 {
        c.floor() as i32 - (w - 1) / 2
    } else {
        (c + 0.5).floor() as i32 - w / 2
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

pub fn point(st: &RenderState, v: &RasterVertex, sink: &mut FragSink) {
    let [x, y, z, _] = v.win;
    if !(x.is_finite() && y.is_finite() && z.is_finite()) {
        return;
    }
    let size = clamped_size(v.point_size);
    let zmax = crate::framebuffer::FramebufferConfig {
        depth_bits: st.depth_bits,
        ..Default::default()
    }
    .depth_max();
    let zi = depth_to_fixed(z, zmax);
    let a = Attrs {
        color: v.color,
        secondary: v.secondary,
        fog: v.fog,
        tex: v.tex,
        ..Default::default()
    };
    if st.point_smooth {
        return smooth(x, y, size, zi, &a, sink);
    }
    let w = size.round() as i32;
    let (x0, y0) = (extent(x, w), extent(y, w));
    for py in y0..y0 + w {
        for px in x0..x0 + w {
            sink.push(px, py, zi, &a);
        }
    }
}

/// The fragments of an antialiased point of diameter `size` centred at (x, y).
fn smooth(x: f32, y: f32, size: f32, z: u32, a: &Attrs, sink: &mut FragSink) {
    let r = size * 0.5;
    let reach = r + 0.5;
    let (x0, x1) = ((x - reach).floor() as i32, (x + reach).ceil() as i32);
    let (y0, y1) = ((y - reach).floor() as i32, (y + reach).ceil() as i32);
    for py in y0..y1 {
        let dy = py as f32 + 0.5 - y;
        for px in x0..x1 {
            let dx = px as f32 + 0.5 - x;
            let cov = coverage(r, dx, dy);
            if cov > 0.0 {
                sink.push_covered(px, py, z, a, cov);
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
