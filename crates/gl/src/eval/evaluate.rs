//! glEvalCoord1/glEvalCoord2 (spec 5.1): evaluating the enabled maps of one dimension at a
//! domain point and sending the result on as one vertex.
//!
//! Which maps count: nothing at all happens unless a vertex map of the dimension is enabled
//! (MAP*_VERTEX_4 wins over MAP*_VERTEX_3); of the texture-coordinate maps only the enabled one
//! with the most coordinates is used, and it feeds texture unit 0 only. For a two-dimensional
//! vertex map with GL_AUTO_NORMAL enabled the normal is the normalized cross product of the
//! partial derivatives (for MAP2_VERTEX_4 those of (x/w, y/w, z/w)); otherwise an enabled normal
//! map gives it. The evaluated colour, normal and texture coordinates are carried by the
//! generated vertex only: "use of evaluators has no effect on the current color, normal, or
//! texture coordinates", so the vertex is emitted with its own attributes and the current
//! values are never written (with GL_COLOR_MATERIAL, lighting takes the vertex's colour, which
//! is what the spec asks for). The colour-index map (MAP*_INDEX) only matters in colour-index
//! mode, which softgl does not have: it is stored and never evaluated.

use super::bezier::{curve, surface, Point};
use crate::context::Context;
use crate::state::eval::{EvalMaps, EvalState, MAP_COMPONENTS};

// Indices into MAP1_TARGETS / MAP2_TARGETS (enum order).
const COLOR_4: usize = 0;
const NORMAL: usize = 2;
const TEXTURE_COORD_1: usize = 3;
const TEXTURE_COORD_4: usize = 6;
const VERTEX_3: usize = 7;
const VERTEX_4: usize = 8;

/// What the enabled maps give for one domain point (`None`: that map is not enabled, the
/// current value is used).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Evaluated {
    /// Object coordinates x, y, z, w (w = 1 for MAP*_VERTEX_3).
    pub vertex: [f64; 4],
    pub color: Option<[f64; 4]>,
    pub normal: Option<[f64; 3]>,
    /// Texture unit 0's s, t, r, q; missing coordinates are 0, 0, 1 (as glTexCoord1/2/3).
    pub tex: Option<[f64; 4]>,
}

/// The vertex map of a dimension: MAP*_VERTEX_4 if enabled, else MAP*_VERTEX_3.
fn vertex_map(enabled: &[bool; 9]) -> Option<usize> {
    [VERTEX_4, VERTEX_3].into_iter().find(|&i| enabled[i])
}

/// The enabled texture-coordinate map with the most coordinates.
fn tex_map(enabled: &[bool; 9]) -> Option<usize> {
    (TEXTURE_COORD_1..=TEXTURE_COORD_4)
        .rev()
        .find(|&i| enabled[i])
}

/// A point of map `i` as glVertex/glTexCoord would complete it: the first `k` values, then
/// 0, 0, 1 for the missing ones (vertex w and texture q are 1, texture t and r 0).
fn complete(i: usize, p: &Point) -> [f64; 4] {
    let k = MAP_COMPONENTS[i];
    std::array::from_fn(|c| {
        if c < k {
            p[c]
        } else if c == 3 {
            1.0
        } else {
            0.0
        }
    })
}

/// The normalized domain coordinate `(x - x1) / (x2 - x1)` (x1 != x2 is checked by glMap).
fn unit(x: f64, x1: f64, x2: f64) -> f64 {
    (x - x1) / (x2 - x1)
}

/// Evaluates the enabled one-dimensional maps at `u`; `None` when no vertex map is enabled.
pub(crate) fn evaluate1(st: &EvalState, maps: &EvalMaps, u: f64) -> Option<Evaluated> {
    let en = &st.map1_enabled;
    let at = |i: usize| -> Point {
        let m = &maps.map1[i];
        let k = MAP_COMPONENTS[i];
        let t = unit(u, m.domain[0], m.domain[1]);
        curve(m.order as usize, |j| control(&m.points, k, j), t).0
    };
    let vi = vertex_map(en)?;
    Some(Evaluated {
        vertex: complete(vi, &at(vi)),
        color: en[COLOR_4].then(|| at(COLOR_4)),
        normal: en[NORMAL].then(|| {
            let n = at(NORMAL);
            [n[0], n[1], n[2]]
        }),
        tex: tex_map(en).map(|i| complete(i, &at(i))),
    })
}

/// Evaluates the enabled two-dimensional maps at `(u, v)`; `None` when no vertex map is
/// enabled.
pub(crate) fn evaluate2(st: &EvalState, maps: &EvalMaps, u: f64, v: f64) -> Option<Evaluated> {
    let en = &st.map2_enabled;
    let at = |i: usize| -> (Point, Point, Point) {
        let m = &maps.map2[i];
        let k = MAP_COMPONENTS[i];
        let (uo, vo) = (m.order[0] as usize, m.order[1] as usize);
        let s = unit(u, m.domain[0], m.domain[1]);
        let t = unit(v, m.domain[2], m.domain[3]);
        surface((uo, vo), |a, b| control(&m.points, k, a * vo + b), s, t)
    };
    let vi = vertex_map(en)?;
    let (p, dpdu, dpdv) = at(vi);
    let normal = if st.auto_normal {
        Some(auto_normal(vi == VERTEX_4, &p, &dpdu, &dpdv))
    } else {
        en[NORMAL].then(|| {
            let n = at(NORMAL).0;
            [n[0], n[1], n[2]]
        })
    };
    Some(Evaluated {
        vertex: complete(vi, &p),
        color: en[COLOR_4].then(|| at(COLOR_4).0),
        normal,
        tex: tex_map(en).map(|i| complete(i, &at(i).0)),
    })
}

/// Control point `j` of a packed array of `k`-value points (missing values 0: a map's array
/// always has `order` points, checked by glMap).
fn control(points: &[f64], k: usize, j: usize) -> Point {
    let src = points.get(j * k..j * k + k).unwrap_or(&[]);
    std::array::from_fn(|c| src.get(c).copied().unwrap_or(0.0))
}

/// Spec 5.1: `m = ∂q/∂u × ∂q/∂v`, `n = m / |m|`, with q = p for MAP2_VERTEX_3 and
/// q = (x/w, y/w, z/w) for MAP2_VERTEX_4, where `∂(x/w)/∂u = (x_u w - x w_u) / w²`. A zero `m`
/// stays zero (the spec allows normals of length zero); so does the w = 0 case, where q is
/// not defined.
fn auto_normal(rational: bool, p: &Point, du: &Point, dv: &Point) -> [f64; 3] {
    let (qu, qv) = if rational {
        let w = p[3];
        if w == 0.0 {
            return [0.0; 3];
        }
        let d =
            |g: &Point| -> [f64; 3] { std::array::from_fn(|c| (g[c] * w - p[c] * g[3]) / (w * w)) };
        (d(du), d(dv))
    } else {
        ([du[0], du[1], du[2]], [dv[0], dv[1], dv[2]])
    };
    let m = [
        qu[1] * qv[2] - qu[2] * qv[1],
        qu[2] * qv[0] - qu[0] * qv[2],
        qu[0] * qv[1] - qu[1] * qv[0],
    ];
    let len = (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt();
    if len > 0.0 && len.is_finite() {
        m.map(|x| x / len)
    } else {
        [0.0; 3]
    }
}

fn f32s<const N: usize>(v: [f64; N]) -> [f32; N] {
    v.map(|x| x as f32)
}

impl Context {
    /// Sends one evaluated vertex (between Begin and End): the current values, with the
    /// evaluated ones in their place for this vertex only.
    fn emit_evaluated(&mut self, e: Option<Evaluated>) {
        let Some(e) = e else { return };
        let mut a = self.current_attribs();
        if let Some(c) = e.color {
            a.color = f32s(c);
        }
        if let Some(n) = e.normal {
            a.normal = f32s(n);
        }
        if let Some(t) = e.tex {
            a.tex[0] = f32s(t);
        }
        self.emit_vertex_with(f32s(e.vertex), &a);
    }

    /// glEvalCoord1 (no errors of its own). Outside Begin/End the vertex has no effect, as
    /// glVertex there.
    pub(crate) fn cmd_eval_coord1(&mut self, u: f64) {
        if !self.vertex.in_begin_end() {
            return;
        }
        let e = evaluate1(&self.state.eval, &self.state.eval_maps, u);
        self.emit_evaluated(e);
    }

    /// glEvalCoord2 (no errors of its own).
    pub(crate) fn cmd_eval_coord2(&mut self, u: f64, v: f64) {
        if !self.vertex.in_begin_end() {
            return;
        }
        let e = evaluate2(&self.state.eval, &self.state.eval_maps, u, v);
        self.emit_evaluated(e);
    }
}
