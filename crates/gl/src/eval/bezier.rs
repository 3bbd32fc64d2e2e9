//! Bézier evaluation for the evaluators (spec 5.1, eq. 5.1): the polynomial
//! `p(t) = Σ B_i^n(t) R_i` of the Bernstein basis, computed by de Casteljau's algorithm in
//! f64 (stable for every t, also outside [0, 1]), together with the first derivative that
//! GL_AUTO_NORMAL needs. A control point has up to four values (table 5.1); the unused ones are
//! zero.

use crate::limits::MAX_EVAL_ORDER;

/// One control point or evaluated value: up to four coordinates.
pub(crate) type Point = [f64; 4];

const ZERO: Point = [0.0; 4];

fn lerp(a: &Point, b: &Point, t: f64) -> Point {
    let s = 1.0 - t;
    std::array::from_fn(|c| s * a[c] + t * b[c])
}

/// `p(t)` and `dp/dt` of the curve whose control points are `point(0..order)`.
///
/// `order` is between 1 and `MAX_EVAL_ORDER` (the map commands reject other orders). The
/// last de Casteljau step combines two points `b0`, `b1` of the degree n-1 curves, and
/// `dp/dt = n (b1 - b0)`.
pub(crate) fn curve(order: usize, point: impl Fn(usize) -> Point, t: f64) -> (Point, Point) {
    let order = order.clamp(1, MAX_EVAL_ORDER as usize);
    let mut b = [ZERO; MAX_EVAL_ORDER as usize];
    for (i, p) in b.iter_mut().enumerate().take(order) {
        *p = point(i);
    }
    if order == 1 {
        return (b[0], ZERO);
    }
    for r in 1..order - 1 {
        for i in 0..order - r {
            b[i] = lerp(&b[i], &b[i + 1], t);
        }
    }
    let n = (order - 1) as f64;
    let d = std::array::from_fn(|c| n * (b[1][c] - b[0][c]));
    (lerp(&b[0], &b[1], t), d)
}

/// `p(u, v)`, `∂p/∂u` and `∂p/∂v` of the surface whose control point R_ij (i along u, j along
/// v) is `point(i, j)`. First each row i is reduced along v to the point `C_i(v)` and its
/// derivative `C_i'(v)`; then `p = Σ B_i(u) C_i(v)`, `∂p/∂u` is that curve's derivative and
/// `∂p/∂v = Σ B_i(u) C_i'(v)`.
pub(crate) fn surface(
    (uorder, vorder): (usize, usize),
    point: impl Fn(usize, usize) -> Point,
    u: f64,
    v: f64,
) -> (Point, Point, Point) {
    let uorder = uorder.clamp(1, MAX_EVAL_ORDER as usize);
    let mut rows = [ZERO; MAX_EVAL_ORDER as usize];
    let mut row_derivs = [ZERO; MAX_EVAL_ORDER as usize];
    for i in 0..uorder {
        (rows[i], row_derivs[i]) = curve(vorder, |j| point(i, j), v);
    }
    let (p, dpdu) = curve(uorder, |i| rows[i], u);
    let (dpdv, _) = curve(uorder, |i| row_derivs[i], u);
    (p, dpdu, dpdv)
}
