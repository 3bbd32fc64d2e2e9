//! Clipping of lines and polygons against the view volume and the user clip planes in clip
//! coordinates (spec 2.12), with colours, texture coordinates, fog and point size
//! interpolated at the new vertices (spec 2.14.8). Polygons are clipped plane by plane
//! (Sutherland-Hodgman); edges created by clipping are flagged as boundary.

use super::setup::Setup;
use super::transform::plane_dist;
use super::ClipVertex;
use crate::raster::RasterVertex;

#[inline]
fn lerp4(a: &[f32; 4], b: &[f32; 4], t: f32) -> [f32; 4] {
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
        a[3] + (b[3] - a[3]) * t,
    ]
}

/// The point P = a + t (b - a) with every clipped attribute interpolated.
pub(crate) fn interpolate(a: &ClipVertex, b: &ClipVertex, t: f32) -> ClipVertex {
    let mut tex = a.rv.tex;
    for (u, tc) in tex.iter_mut().enumerate() {
        *tc = lerp4(&a.rv.tex[u], &b.rv.tex[u], t);
    }
    ClipVertex {
        clip: lerp4(&a.clip, &b.clip, t),
        eye: lerp4(&a.eye, &b.eye, t),
        rv: RasterVertex {
            win: [0.0; 4],
            color: lerp4(&a.rv.color, &b.rv.color, t),
            secondary: lerp4(&a.rv.secondary, &b.rv.secondary, t),
            tex,
            fog: a.rv.fog + (b.rv.fog - a.rv.fog) * t,
            point_size: a.rv.point_size + (b.rv.point_size - a.rv.point_size) * t,
        },
        edge: a.edge,
        back: [
            lerp4(&a.back[0], &b.back[0], t),
            lerp4(&a.back[1], &b.back[1], t),
        ],
    }
}

/// Iterates the plane indices whose bit is set in `mask`.
fn planes(mask: u32) -> impl Iterator<Item = usize> {
    (0..32).filter(move |k| mask & (1 << k) != 0)
}

/// Clips the segment a-b against the planes in `mask`; None when nothing remains.
pub(crate) fn clip_line(
    s: &Setup,
    a: &ClipVertex,
    b: &ClipVertex,
    mask: u32,
) -> Option<(ClipVertex, ClipVertex)> {
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for k in planes(mask) {
        let da = plane_dist(s, k, &a.clip, &a.eye);
        let db = plane_dist(s, k, &b.clip, &b.eye);
        if da < 0.0 && db < 0.0 {
            return None;
        }
        if da < 0.0 {
            t0 = t0.max(da / (da - db));
        } else if db < 0.0 {
            t1 = t1.min(da / (da - db));
        }
        if t0 > t1 {
            return None;
        }
    }
    let na = if t0 > 0.0 { interpolate(a, b, t0) } else { *a };
    let nb = if t1 < 1.0 { interpolate(a, b, t1) } else { *b };
    Some((na, nb))
}

/// Clips the polygon in `poly` against the planes in `mask`, using `tmp` as scratch; the
/// result is left in `poly` (empty when the polygon is entirely clipped away).
pub(crate) fn clip_polygon(
    s: &Setup,
    poly: &mut Vec<ClipVertex>,
    tmp: &mut Vec<ClipVertex>,
    mask: u32,
) {
    for k in planes(mask) {
        if poly.len() < 3 {
            poly.clear();
            return;
        }
        tmp.clear();
        let n = poly.len();
        for i in 0..n {
            let cur = &poly[i];
            let next = &poly[(i + 1) % n];
            let dc = plane_dist(s, k, &cur.clip, &cur.eye);
            let dn = plane_dist(s, k, &next.clip, &next.eye);
            if dc >= 0.0 {
                tmp.push(*cur);
                if dn < 0.0 {
                    // Leaving: the new vertex starts an edge along the clip boundary.
                    let mut v = interpolate(cur, next, dc / (dc - dn));
                    v.edge = true;
                    tmp.push(v);
                }
            } else if dn >= 0.0 {
                // Entering: interpolate from the inside vertex; the rest of the original
                // edge keeps its flag.
                let mut v = interpolate(next, cur, dn / (dn - dc));
                v.edge = cur.edge;
                tmp.push(v);
            }
        }
        std::mem::swap(poly, tmp);
    }
    if poly.len() < 3 {
        poly.clear();
    }
}
