//! Texture coordinate generation (spec 2.10.4) through feedback (GL_4D_COLOR_TEXTURE, spec
//! 5.3) at random states, against a straightforward f64 evaluation of the spec: each of s, t,
//! r, q in its own mode (OBJECT_LINEAR, EYE_LINEAR with the plane taken through the inverse of
//! the modelview matrix current at glTexGen, SPHERE_MAP, NORMAL_MAP, REFLECTION_MAP, or off),
//! the normal transformed by the inverse transpose of the drawing modelview (normalized when
//! GL_NORMALIZE is on), then the texture matrix.

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::types::{Params, Reply};
use proptest::prelude::*;

type M4 = [f64; 16];

/// Column-major m times v.
fn mul(m: &M4, v: &[f64; 4]) -> [f64; 4] {
    std::array::from_fn(|r| (0..4).map(|c| m[c * 4 + r] * v[c]).sum())
}

/// Row vector p times column-major m.
fn row_mul(p: &[f64; 4], m: &M4) -> [f64; 4] {
    std::array::from_fn(|c| (0..4).map(|r| p[r] * m[c * 4 + r]).sum())
}

/// The inverse of column-major `m` by Gauss-Jordan elimination with partial pivoting.
fn inverse(m: &M4) -> M4 {
    // a[r][c] = m[c*4+r], augmented with the identity.
    let mut a = [[0.0f64; 8]; 4];
    for (r, row) in a.iter_mut().enumerate() {
        for c in 0..4 {
            row[c] = m[c * 4 + r];
        }
        row[4 + r] = 1.0;
    }
    for col in 0..4 {
        let p = (col..4)
            .max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))
            .unwrap();
        a.swap(col, p);
        let d = a[col][col];
        a[col].iter_mut().for_each(|x| *x /= d);
        for r in 0..4 {
            if r != col {
                let f = a[r][col];
                let pivot = a[col];
                a[r].iter_mut().zip(pivot).for_each(|(x, y)| *x -= f * y);
            }
        }
    }
    std::array::from_fn(|i| a[i % 4][4 + i / 4])
}

fn dot3(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let l = dot3(&v, &v).sqrt();
    v.map(|x| x / l)
}

const MODES: [u32; 6] = [
    0, // off
    GL_OBJECT_LINEAR,
    GL_EYE_LINEAR,
    GL_SPHERE_MAP,
    GL_NORMAL_MAP,
    GL_REFLECTION_MAP,
];

/// A random state: the modes of s, t, r, q (indices into MODES, made legal per coordinate),
/// object and eye planes, the modelview at glTexGen and at drawing, the texture matrix, the
/// normal, the vertex, the current texture coordinates and GL_NORMALIZE.
#[derive(Clone, Debug)]
struct Case {
    modes: [u32; 4],
    object: [[f64; 4]; 4],
    eye: [[f64; 4]; 4],
    m_plane: M4,
    m_draw: M4,
    tex_matrix: M4,
    normal: [f64; 3],
    vertex: [f64; 4],
    current: [f64; 4],
    normalize: bool,
}

/// 2 * identity plus entries in [-0.6, 0.6]: well conditioned and invertible.
fn matrix() -> impl Strategy<Value = M4> {
    prop::array::uniform16(-0.6f64..0.6).prop_map(|mut m| {
        for i in 0..4 {
            m[i * 5] += 2.0;
        }
        // An affine modelview (last row 0 0 0 1), as almost every program has.
        m[3] = 0.0;
        m[7] = 0.0;
        m[11] = 0.0;
        m[15] = 1.0;
        m
    })
}

fn vec4(lo: f64, hi: f64) -> impl Strategy<Value = [f64; 4]> {
    prop::array::uniform4(lo..hi)
}

fn case() -> impl Strategy<Value = Case> {
    (
        prop::array::uniform4(0usize..6),
        prop::array::uniform4(vec4(-2.0, 2.0)),
        prop::array::uniform4(vec4(-2.0, 2.0)),
        matrix(),
        matrix(),
        prop::array::uniform16(-1.5f64..1.5),
        prop::array::uniform3(-1.0f64..1.0),
        (vec4(-1.0, 1.0), -6.0f64..-2.0),
        vec4(-1.0, 1.0),
        any::<bool>(),
    )
        .prop_filter("a normal of some length", |c| dot3(&c.6, &c.6) > 0.05)
        .prop_map(
            |(m, object, eye, m_plane, m_draw, tex_matrix, normal, (v, z), current, normalize)| {
                // SPHERE_MAP only for s and t, NORMAL_MAP and REFLECTION_MAP not for q.
                let modes = std::array::from_fn(|k| {
                    let mode = MODES[m[k]];
                    match (k, mode) {
                        (2.., GL_SPHERE_MAP) | (3, GL_NORMAL_MAP | GL_REFLECTION_MAP) => {
                            GL_EYE_LINEAR
                        }
                        _ => mode,
                    }
                });
                Case {
                    modes,
                    object,
                    eye,
                    m_plane,
                    m_draw,
                    tex_matrix,
                    normal,
                    vertex: [v[0], v[1], z, 1.0],
                    current,
                    normalize,
                }
            },
        )
}

fn f32s<const N: usize>(v: &[f64; N]) -> [f32; N] {
    v.map(|x| x as f32)
}

/// The texture coordinates of unit 0 that the spec gives for `k`, and the sphere map's
/// denominator m (where it is near 0 the sphere map is ill-conditioned).
fn expected(k: &Case) -> ([f64; 4], f64) {
    let eye = mul(&k.m_draw, &k.vertex);
    let inv = inverse(&k.m_draw);
    // n' = n^T M^-1 (upper 3x3), spec 2.11.3.
    let mut n = [0, 1, 2].map(|c| (0..3).map(|r| k.normal[r] * inv[c * 4 + r]).sum::<f64>());
    if k.normalize {
        n = unit(n);
    }
    let u = unit([eye[0], eye[1], eye[2]]);
    let nu = dot3(&n, &u);
    let r: [f64; 3] = std::array::from_fn(|i| u[i] - 2.0 * n[i] * nu);
    let m = 2.0 * (r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0).powi(2)).sqrt();
    let inv_plane = inverse(&k.m_plane);
    let mut t = k.current;
    for c in 0..4 {
        t[c] = match k.modes[c] {
            GL_OBJECT_LINEAR => (0..4).map(|i| k.object[c][i] * k.vertex[i]).sum(),
            GL_EYE_LINEAR => {
                let p = row_mul(&k.eye[c], &inv_plane);
                (0..4).map(|i| p[i] * eye[i]).sum()
            }
            GL_SPHERE_MAP => r[c] / m + 0.5,
            GL_NORMAL_MAP => n[c],
            GL_REFLECTION_MAP => r[c],
            _ => t[c],
        };
    }
    (mul(&k.tex_matrix, &t), m)
}

fn load(c: &mut Context, mode: u32, m: &M4) {
    c.execute(C::MatrixMode { mode });
    c.execute(C::LoadMatrix { m: f32s(m) });
}

/// Sets up `k`, draws one point in feedback mode and returns its texture coordinates.
fn run(k: &Case) -> [f32; 4] {
    let mut c = super::tests::ctx();
    // A projection large enough that the point is never clipped.
    let mut proj = [0.0; 16];
    proj[0] = 0.01;
    proj[5] = 0.01;
    proj[10] = 0.01;
    proj[15] = 1.0;
    load(&mut c, GL_PROJECTION, &proj);
    load(&mut c, GL_TEXTURE, &k.tex_matrix);
    load(&mut c, GL_MODELVIEW, &k.m_plane);
    for (i, &mode) in k.modes.iter().enumerate() {
        let coord = GL_S + i as u32;
        if mode == 0 {
            continue;
        }
        let tg = |pname, params| C::TexGen {
            coord,
            pname,
            params,
        };
        c.execute(tg(GL_TEXTURE_GEN_MODE, Params::I([mode as i32, 0, 0, 0])));
        c.execute(tg(GL_OBJECT_PLANE, Params::D(k.object[i])));
        c.execute(tg(GL_EYE_PLANE, Params::D(k.eye[i])));
        c.execute(C::Enable {
            cap: GL_TEXTURE_GEN_S + i as u32,
        });
    }
    if k.normalize {
        c.execute(C::Enable { cap: GL_NORMALIZE });
    }
    // The drawing modelview differs from the one the eye planes were given under.
    load(&mut c, GL_MODELVIEW, &k.m_draw);
    c.execute(C::FeedbackBuffer {
        size: 64,
        kind: GL_4D_COLOR_TEXTURE,
    });
    c.execute(C::RenderMode { mode: GL_FEEDBACK });
    c.execute(C::Normal { n: f32s(&k.normal) });
    c.execute(C::TexCoord {
        unit: 0,
        t: f32s(&k.current),
    });
    c.execute(C::Begin { mode: GL_POINTS });
    c.execute(C::Vertex { v: f32s(&k.vertex) });
    c.execute(C::End);
    let Reply::Feedback { count, data } = c.execute(C::RenderMode { mode: GL_RENDER }) else {
        panic!("feedback reply expected");
    };
    assert_eq!(c.error.take(), None);
    // GL_POINT_TOKEN, x y z w, r g b a, s t r q.
    assert_eq!(count, 13, "{data:?}");
    assert_eq!(data[0], GL_POINT_TOKEN as f32);
    [data[9], data[10], data[11], data[12]]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn generated_coordinates_match_the_spec_in_f64(k in case()) {
        let (want, m) = expected(&k);
        prop_assume!(m > 0.2 || !k.modes.contains(&GL_SPHERE_MAP));
        let got = run(&k);
        for i in 0..4 {
            let tol = 1e-3 * (1.0 + want[i].abs());
            prop_assert!(
                (got[i] as f64 - want[i]).abs() <= tol,
                "coordinate {i}: got {got:?}, want {want:?}"
            );
        }
    }
}

#[test]
fn the_inverse_helper_inverts() {
    let m: M4 = [
        2.0, 0.1, 0.0, 0.0, 0.3, 1.5, 0.2, 0.0, -0.4, 0.0, 2.5, 0.0, 1.0, -2.0, 3.0, 1.0,
    ];
    let i = inverse(&m);
    let v = [0.3, -0.7, 1.1, 1.0];
    let back = mul(&i, &mul(&m, &v));
    for (a, b) in back.iter().zip(&v) {
        assert!((a - b).abs() < 1e-12);
    }
}
