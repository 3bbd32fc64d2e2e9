//! Conversion of pixel groups to fragments (spec 3.6.4 "Conversion to Fragments", 3.7): the
//! rectangle each group covers at the current raster position under PixelZoom, clipped to the
//! window, and the fragment data taken from the raster position.

use crate::context::Context;
use crate::raster::Fragment;

/// The fragment columns (or rows) covered by group `n` of a zoomed rectangle starting at
/// `origin`: those whose centres lie in [origin + zoom*n, origin + zoom*(n+1)) (either order
/// when the zoom is negative), as a half-open range clipped to [0, limit).
pub fn zoom_span(origin: f32, zoom: f32, n: usize, limit: i32) -> (i32, i32) {
    let a = origin as f64 + zoom as f64 * n as f64;
    let b = origin as f64 + zoom as f64 * (n as f64 + 1.0);
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    let first = (lo - 0.5).ceil().clamp(0.0, limit as f64) as i32;
    let end = (hi - 0.5).ceil().clamp(0.0, limit as f64) as i32;
    (first, end.max(first))
}

/// The fragment data of the current raster position: z, colour, texture coordinates of unit 0
/// divided by q (spec 3.6.4) and the raster distance as fog coordinate.
pub fn raster_fragment(ctx: &Context) -> Fragment {
    let c = &ctx.state.current;
    let t = c.raster_tex_coords[0];
    let q = if t[3] != 0.0 { t[3] } else { 1.0 };
    Fragment {
        x: 0,
        y: 0,
        z: c.raster_pos[2],
        color: c.raster_color,
        tex: [t[0] / q, t[1] / q, t[2] / q, 1.0],
        fog: c.raster_distance,
    }
}

impl Context {
    /// The size of the bound framebuffer (0x0 without one).
    pub(crate) fn window_size(&self) -> (i32, i32) {
        self.fb.as_ref().map_or((0, 0), |f| {
            let g = f.lock().unwrap_or_else(|e| e.into_inner());
            (g.width() as i32, g.height() as i32)
        })
    }

    /// Calls `emit(x, y, group index)` for every window pixel a w*h rectangle of groups covers
    /// at the current raster position under PixelZoom, in row order, clipped to the window.
    pub(crate) fn for_each_zoomed(
        &self,
        w: usize,
        h: usize,
        mut emit: impl FnMut(i32, i32, usize),
    ) {
        let (ww, wh) = self.window_size();
        let pos = self.state.current.raster_pos;
        let (zx, zy) = (self.state.pixel_mode.zoom_x, self.state.pixel_mode.zoom_y);
        let cols: Vec<(i32, i32)> = (0..w).map(|n| zoom_span(pos[0], zx, n, ww)).collect();
        for m in 0..h {
            let (y0, y1) = zoom_span(pos[1], zy, m, wh);
            if y0 == y1 {
                continue;
            }
            for y in y0..y1 {
                for (n, &(x0, x1)) in cols.iter().enumerate() {
                    for x in x0..x1 {
                        emit(x, y, m * w + n);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::zoom_span;

    #[test]
    fn zoom_spans_follow_fragment_centres() {
        assert_eq!(zoom_span(10.0, 1.0, 0, 100), (10, 11));
        assert_eq!(zoom_span(10.0, 1.0, 3, 100), (13, 14));
        assert_eq!(zoom_span(10.0, 2.0, 1, 100), (12, 14));
        assert_eq!(
            zoom_span(10.25, 0.5, 0, 100),
            (10, 11),
            "centre 10.5 in [10.25, 10.75)"
        );
        assert_eq!(
            zoom_span(10.25, 0.5, 1, 100),
            (11, 11),
            "no centre in [10.75, 11.25)"
        );
        // Negative zoom: group 0 covers [8, 10).
        assert_eq!(zoom_span(10.0, -2.0, 0, 100), (8, 10));
        // Clipped to the window.
        assert_eq!(zoom_span(-5.0, 3.0, 0, 100), (0, 0));
        assert_eq!(zoom_span(99.0, 3.0, 0, 100), (99, 100));
    }
}
