//! Non-antialiased points (spec 3.3): a square of side round(size) (at least 1) centred as
//! the spec says: for odd sides on the pixel containing the point, for even sides on the
//! nearest pixel corner. Every fragment takes the vertex's attributes.

use super::frags::FragSink;
use super::{RasterVertex, RenderState};
use crate::fragment::Attrs;
use crate::framebuffer::access::depth_to_fixed;

/// The first pixel and side of the square for a point at `c` with side `w`.
fn extent(c: f32, w: i32) -> i32 {
    if w % 2 == 1 {
        c.floor() as i32 - (w - 1) / 2
    } else {
        (c + 0.5).floor() as i32 - w / 2
    }
}

pub fn point(st: &RenderState, v: &RasterVertex, sink: &mut FragSink) {
    let [x, y, z, _] = v.win;
    if !(x.is_finite() && y.is_finite() && z.is_finite()) {
        return;
    }
    let size = if v.point_size.is_finite() {
        v.point_size
    } else {
        1.0
    };
    let w = (size.round() as i32).clamp(1, 2048);
    let (x0, y0) = (extent(x, w), extent(y, w));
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
    for py in y0..y0 + w {
        for px in x0..x0 + w {
            sink.push(px, py, zi, &a);
        }
    }
}
