//! The de Casteljau evaluation against the Bernstein sum of eq. 5.1 written out, for random
//! orders, control points and parameters (also outside [0, 1]).

use super::super::bezier::{curve, surface, Point};
use proptest::prelude::*;

fn binomial(n: usize, i: usize) -> f64 {
    (0..i).fold(1.0, |acc, j| acc * (n - j) as f64 / (j + 1) as f64)
}

/// B_i^n(t), with 0^0 = 1.
fn bernstein(n: usize, i: usize, t: f64) -> f64 {
    binomial(n, i) * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32)
}

/// Σ B_i^n(t) R_i and its derivative n Σ B_i^{n-1}(t) (R_{i+1} - R_i).
fn reference_curve(r: &[Point], t: f64) -> (Point, Point) {
    let n = r.len() - 1;
    let mut p = [0.0; 4];
    let mut d = [0.0; 4];
    for (i, ri) in r.iter().enumerate() {
        let b = bernstein(n, i, t);
        for c in 0..4 {
            p[c] += b * ri[c];
            if i < n {
                d[c] += n as f64 * bernstein(n - 1, i, t) * (r[i + 1][c] - ri[c]);
            }
        }
    }
    (p, d)
}

fn close(a: &Point, b: &Point, scale: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-12 * scale)
}

/// Σ_i |B_i^n(t)| = (|t| + |1 - t|)^n: with |R_i| <= 10, the size of the terms of the sum,
/// which bounds both evaluations' rounding error (times a small multiple of n).
fn magnitude(n: usize, t: f64) -> f64 {
    10.0 * (t.abs() + (1.0 - t).abs()).powi(n as i32) * (n + 1) as f64
}

fn points(n: usize) -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec(prop::array::uniform4(-10.0f64..10.0), n)
}

proptest! {
    #[test]
    fn curve_is_the_bernstein_sum(
        (r, t) in (1usize..=30).prop_flat_map(|n| (points(n), -0.5f64..1.5)),
    ) {
        let (p, d) = curve(r.len(), |i| r[i], t);
        let (want_p, want_d) = reference_curve(&r, t);
        let n = r.len() - 1;
        prop_assert!(close(&p, &want_p, magnitude(n, t)), "{p:?} vs {want_p:?}");
        // The derivative's terms: n B_i^{n-1}(t) (R_{i+1} - R_i), |R_{i+1} - R_i| <= 20.
        let scale = 2.0 * (n * n) as f64 * magnitude(n.saturating_sub(1), t);
        prop_assert!(close(&d, &want_d, scale), "{d:?} vs {want_d:?}");
    }

    #[test]
    fn surface_is_the_double_bernstein_sum(
        (uo, vo, r, u, v) in (1usize..=10, 1usize..=10).prop_flat_map(|(uo, vo)| {
            (Just(uo), Just(vo), points(uo * vo), -0.5f64..1.5, -0.5f64..1.5)
        }),
    ) {
        let at = |i: usize, j: usize| r[i * vo + j];
        let (p, du, dv) = surface((uo, vo), at, u, v);
        // Reference: p = Σ_i Σ_j B_i(u) B_j(v) R_ij; ∂p/∂u from the u-curve of the v-sums,
        // ∂p/∂v from the v-curve of the u-sums.
        let mut want = [0.0; 4];
        for i in 0..uo {
            for j in 0..vo {
                let b = bernstein(uo - 1, i, u) * bernstein(vo - 1, j, v);
                for (w, r) in want.iter_mut().zip(at(i, j)) {
                    *w += b * r;
                }
            }
        }
        let cols: Vec<Point> = (0..uo)
            .map(|i| reference_curve(&(0..vo).map(|j| at(i, j)).collect::<Vec<_>>(), v).0)
            .collect();
        let rows: Vec<Point> = (0..vo)
            .map(|j| reference_curve(&(0..uo).map(|i| at(i, j)).collect::<Vec<_>>(), u).0)
            .collect();
        let want_du = reference_curve(&cols, u).1;
        let want_dv = reference_curve(&rows, v).1;
        let scale = magnitude(uo - 1, u) * magnitude(vo - 1, v) * (2 * uo * vo) as f64;
        prop_assert!(close(&p, &want, scale), "{p:?} vs {want:?}");
        prop_assert!(close(&du, &want_du, scale), "{du:?} vs {want_du:?}");
        prop_assert!(close(&dv, &want_dv, scale), "{dv:?} vs {want_dv:?}");
    }
}

#[test]
fn known_values() {
    // Quadratic (0,0), (1,2), (2,0) at t = 0.5: (1, 1), derivative 2 * ((1.5, -1) - (0.5, 1)).
    let r = [
        [0.0, 0.0, 0.0, 0.0],
        [1.0, 2.0, 0.0, 0.0],
        [2.0, 0.0, 0.0, 0.0],
    ];
    let (p, d) = curve(3, |i| r[i], 0.5);
    assert_eq!(p, [1.0, 1.0, 0.0, 0.0]);
    assert_eq!(d, [2.0, 0.0, 0.0, 0.0]);
    // Order 1 is constant with derivative zero; the end points are interpolated exactly.
    assert_eq!(curve(1, |_| r[1], 0.3), (r[1], [0.0; 4]));
    assert_eq!(curve(3, |i| r[i], 0.0).0, r[0]);
    assert_eq!(curve(3, |i| r[i], 1.0).0, r[2]);
}
