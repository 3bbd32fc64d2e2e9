//! Triangle setup (spec 3.5.1): vertices snapped to 8 subpixel bits (GL_SUBPIXEL_BITS), three
//! integer edge functions sampled at pixel centres with the fill rule that makes triangles
//! sharing an edge cover each pixel on it exactly once (pixels exactly on an edge belong to
//! the triangle to the edge's right or above it, the rule Mesa applies in window
//! coordinates), and plane equations for depth (linear in window space) and for the other
//! attributes (perspective-correct through 1/w unless every vertex has the same w).

use super::{RasterVertex, RenderState, MAX_TEXTURE_UNITS};

/// Subpixel bits of the snapped vertex positions.
pub const SUBPIXEL_BITS: u32 = 8;
const ONE: i64 = 1 << SUBPIXEL_BITS;
/// Window coordinates are clamped to +-2^20 pixels so edge products fit in i64.
const COORD_LIMIT: f32 = (1 << 20) as f32;

/// An edge function E(px, py) = a*px + b*py + c for pixel (px, py); the pixel is inside the
/// edge when E >= 0 (the fill rule's bias is folded into c).
#[derive(Clone, Copy, Debug, PartialEq)]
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

    /// The pixels of row `py` inside the edge, as a half-open range clipped to [x0, x1).
    #[inline(always)]
    pub fn span(&self, py: i64, x0: i64, x1: i64) -> (i64, i64) {
        let r = self.b * py + self.c;
        if self.a > 0 {
            // a*px + r >= 0  <=>  px >= ceil(-r / a)
            (x0.max(div_ceil(-r, self.a)), x1)
        } else if self.a < 0 {
            // px <= floor(r / -a)
            (x0, x1.min(div_floor(r, -self.a) + 1))
        } else if r >= 0 {
            (x0, x1)
        } else {
            (x0, x0)
        }
    }
}

#[inline(always)]
fn div_floor(n: i64, d: i64) -> i64 {
    let q = n / d;
    if (n % d != 0) && ((n < 0) != (d < 0)) {
        q - 1
    } else {
        q
    }
}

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
    #[inline]
    pub fn at(&self, px: i32, py: i32) -> f64 {
        self.c + self.dx * (px as f64 + 0.5) + self.dy * (py as f64 + 0.5)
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
#[derive(Clone, Debug, PartialEq)]
pub struct TriSetup {
    pub edges: [Edge; 3],
    /// Bounding box of covered pixels x0, y0, x1, y1 (exclusive), clipped to the write rect.
    pub bbox: [i32; 4],
    /// Depth in depth-buffer units (z * (2^n - 1)).
    pub z: Plane,
    /// Primary colour, multiplied by 1/w when `w` is present.
    pub color: [Plane; 4],
    /// 1/w for perspective-correct interpolation; None when all vertices share w.
    pub w: Option<Plane>,
    /// Set when all three vertices have the same primary colour: the packed RGBA8 value.
    pub flat: Option<[f32; 4]>,
    pub extra: Option<Box<ExtraPlanes>>,
}

fn snap(v: f32) -> Option<i64> {
    if !v.is_finite() {
        return None;
    }
    Some((v.clamp(-COORD_LIMIT, COORD_LIMIT) * ONE as f32).round() as i64)
}

/// Builds the plane through three values at the (float) vertex positions.
fn plane(p: &[[f64; 2]; 3], inv_area: f64, v: [f64; 3]) -> Plane {
    let (x0, y0) = (p[0][0], p[0][1]);
    let (e1x, e1y) = (p[1][0] - x0, p[1][1] - y0);
    let (e2x, e2y) = (p[2][0] - x0, p[2][1] - y0);
    let (d1, d2) = (v[1] - v[0], v[2] - v[0]);
    let dx = (d1 * e2y - d2 * e1y) * inv_area;
    let dy = (d2 * e1x - d1 * e2x) * inv_area;
    Plane {
        c: v[0] - dx * x0 - dy * y0,
        dx,
        dy,
    }
}

/// Sets up a triangle; None when it covers no pixel (zero area, non-finite, or outside the
/// write rectangle).
pub fn setup(
    st: &RenderState,
    v0: &RasterVertex,
    v1: &RasterVertex,
    v2: &RasterVertex,
) -> Option<TriSetup> {
    let mut v = [v0, v1, v2];
    let mut x = [0i64; 3];
    let mut y = [0i64; 3];
    for i in 0..3 {
        x[i] = snap(v[i].win[0])?;
        y[i] = snap(v[i].win[1])?;
    }
    let area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if area == 0 {
        return None;
    }
    if area < 0 {
        v.swap(1, 2);
        x.swap(1, 2);
        y.swap(1, 2);
    }
    let rect = st.write_rect();
    let minx = (*x.iter().min()? >> SUBPIXEL_BITS) as i32;
    let miny = (*y.iter().min()? >> SUBPIXEL_BITS) as i32;
    let maxx = ((*x.iter().max()? + ONE - 1) >> SUBPIXEL_BITS) as i32 + 1;
    let maxy = ((*y.iter().max()? + ONE - 1) >> SUBPIXEL_BITS) as i32 + 1;
    let bbox = [
        minx.max(rect[0]),
        miny.max(rect[1]),
        maxx.min(rect[2]),
        maxy.min(rect[3]),
    ];
    if bbox[0] >= bbox[2] || bbox[1] >= bbox[3] {
        return None;
    }
    let mut edges = [Edge { a: 0, b: 0, c: 0 }; 3];
    for (i, edge) in edges.iter_mut().enumerate() {
        let (a, b) = (i, (i + 1) % 3);
        let (dx, dy) = (x[b] - x[a], y[b] - y[a]);
        // E(P) = dx * (Py - ya) - dy * (Px - xa), P = (px * ONE + ONE/2, py * ONE + ONE/2).
        let half = ONE / 2;
        let c = dx * (half - y[a]) - dy * (half - x[a]);
        // Left edges (going down) and bottom edges (horizontal, going right) are inclusive.
        let inclusive = dy < 0 || (dy == 0 && dx > 0);
        *edge = Edge {
            a: -dy * ONE,
            b: dx * ONE,
            c: if inclusive { c } else { c - 1 },
        };
    }

    let p = [0, 1, 2].map(|i| [v[i].win[0] as f64, v[i].win[1] as f64]);
    let fa = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]);
    if fa == 0.0 || !fa.is_finite() {
        return None;
    }
    let inv = 1.0 / fa;
    let depth_max = crate::framebuffer::FramebufferConfig {
        depth_bits: st.depth_bits,
        ..Default::default()
    }
    .depth_max() as f64;
    let z = plane(
        &p,
        inv,
        [0, 1, 2].map(|i| (v[i].win[2].clamp(0.0, 1.0)) as f64 * depth_max),
    );

    let ws = [0, 1, 2].map(|i| v[i].win[3] as f64);
    let perspective = !(ws[0] == ws[1] && ws[1] == ws[2]) && ws.iter().all(|w| w.is_finite());
    let wq = |i: usize| if perspective { ws[i] } else { 1.0 };
    let mk = |f: &dyn Fn(&RasterVertex) -> f32| {
        plane(&p, inv, [0, 1, 2].map(|i| f(v[i]) as f64 * wq(i)))
    };

    let color = [0, 1, 2, 3].map(|c| mk(&|r: &RasterVertex| r.color[c]));
    let flat = (v[0].color == v[1].color && v[1].color == v[2].color).then_some(v[0].color);
    let extra = (st.color_sum || st.fog.is_some() || st.tex_units != 0).then(|| {
        Box::new(ExtraPlanes {
            secondary: [0, 1, 2, 3].map(|c| mk(&|r: &RasterVertex| r.secondary[c])),
            fog: mk(&|r: &RasterVertex| r.fog),
            tex: [0, 1, 2, 3].map(|u| [0, 1, 2, 3].map(|c| mk(&|r: &RasterVertex| r.tex[u][c]))),
        })
    });
    Some(TriSetup {
        edges,
        bbox,
        z,
        color,
        w: perspective.then(|| plane(&p, inv, ws)),
        flat,
        extra,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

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
