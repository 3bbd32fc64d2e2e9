//! The lighting equation (spec 2.14.1, eq. 2.1-2.5) at random states against a
//! straightforward f64 evaluation written here from the spec: 1-8 lights (directional,
//! positional, spots with any cutoff incl. 180 and vertices near the cutoff edge, attenuation),
//! local or infinite viewer, one- or two-sided, single or separate specular colour, each
//! colour-material face and mode, GL_NORMALIZE / GL_RESCALE_NORMAL under uniform and
//! non-uniform scales, shininess 0-128. Front and back, primary and secondary colours of
//! every vertex must match to 1/255. The state is set through the commands (so glLight's
//! eye-space transformation at the time of the call is covered) and the colours are read from
//! what reaches the renderer.

use super::target::Probe;
use super::tests::{ctx, probe};
use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::types::Params;
use proptest::prelude::*;

type V3 = [f64; 3];

fn dot(a: &V3, b: &V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn unit(v: V3) -> V3 {
    let l = dot(&v, &v).sqrt();
    v.map(|x| x / l)
}

fn sub(a: &V3, b: &V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[derive(Clone, Debug)]
struct LightCase {
    ambient: [f32; 4],
    diffuse: [f32; 4],
    specular: [f32; 4],
    /// Object-space position given to glLight (under the case's modelview).
    position: [f32; 4],
    /// None: cutoff 180; else (cutoff, exponent, aim): the spot direction points from the
    /// light at the middle vertex rotated by `cutoff * aim` degrees (so aim near 1 puts the
    /// vertex near the cutoff edge).
    spot: Option<(f32, f32, f32)>,
    atten: [f32; 3],
}

#[derive(Clone, Debug)]
struct MatCase {
    ambient: [f32; 4],
    diffuse: [f32; 4],
    specular: [f32; 4],
    emission: [f32; 4],
    shininess: f32,
}

#[derive(Clone, Debug)]
struct Case {
    lights: Vec<LightCase>,
    mats: [MatCase; 2],
    model_ambient: [f32; 4],
    local_viewer: bool,
    two_side: bool,
    separate: bool,
    /// (face, mode) of GL_COLOR_MATERIAL.
    color_material: Option<(u32, u32)>,
    /// Rotation axis and angle (degrees), scale (x, y, z).
    rot: ([f32; 3], f32),
    scale: [f32; 3],
    /// 0 neither, 1 GL_NORMALIZE, 2 GL_RESCALE_NORMAL, 3 both.
    normal_mode: u8,
    /// Three vertices: eye position, object normal, colour.
    verts: [([f32; 3], [f32; 3], [f32; 4]); 3],
}

fn color() -> impl Strategy<Value = [f32; 4]> {
    prop::array::uniform4(0.0f32..1.0)
}

fn light() -> impl Strategy<Value = LightCase> {
    (
        (color(), color(), color()),
        (prop::array::uniform3(-3.0f32..3.0), prop::bool::ANY),
        prop::option::weighted(
            0.6,
            (
                0.0f32..=90.0,
                0.0f32..=128.0,
                prop_oneof![0.0f32..1.3, 0.97f32..1.03],
            ),
        ),
        (0.0f32..2.0, 0.0f32..1.0, 0.0f32..0.5),
    )
        .prop_map(
            |((ambient, diffuse, specular), (p, local), spot, (k0, k1, k2))| {
                let position = if local {
                    [p[0], p[1], p[2], 1.0]
                } else {
                    [p[0], p[1], p[2] + 0.01, 0.0]
                };
                LightCase {
                    ambient,
                    diffuse,
                    specular,
                    position,
                    spot: spot.filter(|_| local),
                    atten: [k0 + 0.05, k1, k2],
                }
            },
        )
}

fn material() -> impl Strategy<Value = MatCase> {
    (
        color(),
        color(),
        color(),
        color(),
        prop_oneof![Just(0.0f32), 0.0f32..=128.0],
    )
        .prop_map(|(a, d, s, e, shininess)| MatCase {
            ambient: a,
            diffuse: d,
            specular: s,
            emission: e.map(|x| x * 0.3),
            shininess,
        })
}

fn case() -> impl Strategy<Value = Case> {
    let faces = prop_oneof![Just(GL_FRONT), Just(GL_BACK), Just(GL_FRONT_AND_BACK)];
    let modes = prop_oneof![
        Just(GL_EMISSION),
        Just(GL_AMBIENT),
        Just(GL_DIFFUSE),
        Just(GL_SPECULAR),
        Just(GL_AMBIENT_AND_DIFFUSE)
    ];
    let scale = prop_oneof![
        (0.3f32..3.0).prop_map(|s| [s; 3]),
        prop::array::uniform3(0.3f32..3.0)
    ];
    let vert = || {
        (
            prop::array::uniform3(-0.9f32..0.9),
            prop::array::uniform3(-1.0f32..1.0),
            color(),
        )
    };
    (
        prop::collection::vec(light(), 1..=8),
        (material(), material(), color()),
        (prop::bool::ANY, prop::bool::ANY, prop::bool::ANY),
        prop::option::of((faces, modes)),
        (
            (prop::array::uniform3(-1.0f32..1.0), -180.0f32..180.0),
            scale,
        ),
        0u8..4,
        ([vert(), vert(), vert()], prop::bool::ANY),
    )
        .prop_map(
            |(lights, (m0, m1, amb), (lv, ts, sep), cm, (rot, scale), nm, (verts, fast))| {
                let mut c = Case {
                    lights,
                    mats: [m0, m1],
                    model_ambient: amb.map(|x| x * 0.5),
                    local_viewer: lv,
                    two_side: ts,
                    separate: sep,
                    color_material: cm,
                    rot,
                    scale,
                    normal_mode: nm,
                    verts,
                };
                if fast {
                    // Half the cases: only infinite lights and an infinite viewer (the
                    // batch path of `primitive::lighting_batch`).
                    c.local_viewer = false;
                    for l in &mut c.lights {
                        l.position[3] = 0.0;
                        l.spot = None;
                    }
                }
                c
            },
        )
}

impl Case {
    /// The modelview R * S (column-major, f64) and its inverse S^-1 * R^T.
    fn modelview(&self) -> ([f64; 16], [f64; 16]) {
        let ([x, y, z], deg) = self.rot;
        let a = unit([x as f64 + 1e-3, y as f64, z as f64]);
        let t = (deg as f64).to_radians();
        let (s, c) = t.sin_cos();
        let r = |i: usize, j: usize| {
            let k = [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]];
            let id = if i == j { 1.0 } else { 0.0 };
            id * c + (1.0 - c) * a[i] * a[j] + s * k[i][j]
        };
        let sc = self.scale.map(|v| v as f64);
        let mut m = [0.0; 16];
        let mut inv = [0.0; 16];
        for i in 0..3 {
            for j in 0..3 {
                m[j * 4 + i] = r(i, j) * sc[j];
                inv[j * 4 + i] = r(j, i) / sc[i];
            }
        }
        m[15] = 1.0;
        inv[15] = 1.0;
        (m, inv)
    }

    /// The centre of the triangle in eye coordinates (spots aim at it).
    fn target(&self) -> V3 {
        std::array::from_fn(|k| self.verts.iter().map(|v| v.0[k] as f64 / 3.0).sum())
    }

    /// Eye-space light position, spot direction, cos(cutoff) of light `l`.
    fn light_eye(&self, l: &LightCase) -> ([f64; 4], V3, Option<f64>) {
        let (m, _) = self.modelview();
        let p = l.position.map(|x| x as f64);
        let pe: [f64; 4] = std::array::from_fn(|r| (0..4).map(|i| m[i * 4 + r] * p[i]).sum());
        match l.spot {
            None => (pe, [0.0, 0.0, -1.0], None),
            Some((cut, _, aim)) => {
                let d = self.spot_object_dir(l, cut, aim);
                let de: V3 = std::array::from_fn(|r| (0..3).map(|i| m[i * 4 + r] * d[i]).sum());
                (pe, unit(de), Some((cut as f64).to_radians().cos()))
            }
        }
    }

    /// The object-space spot direction given to glLight: towards the target, turned by
    /// `cut * aim` degrees in eye space, then mapped back to object space.
    fn spot_object_dir(&self, l: &LightCase, cut: f32, aim: f32) -> V3 {
        let (m, inv) = self.modelview();
        let p = l.position.map(|x| x as f64);
        let pe: V3 = std::array::from_fn(|r| (0..4).map(|i| m[i * 4 + r] * p[i]).sum());
        let to = unit(sub(&self.target(), &pe));
        // A unit vector perpendicular to `to`.
        let helper = if to[0].abs() < 0.9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let k = dot(&helper, &to);
        let perp = unit(sub(&helper, &to.map(|x| x * k)));
        let t = ((cut * aim) as f64).to_radians();
        let de: V3 = std::array::from_fn(|i| to[i] * t.cos() + perp[i] * t.sin());
        // Directions map by the upper 3x3: invert it for the object direction.
        std::array::from_fn(|r| (0..3).map(|i| inv[i * 4 + r] * de[i]).sum())
    }

    fn object_pos(&self, eye: &[f32; 3]) -> [f32; 4] {
        let (_, inv) = self.modelview();
        let e = [eye[0] as f64, eye[1] as f64, eye[2] as f64, 1.0];
        std::array::from_fn(|r| (0..4).map(|i| inv[i * 4 + r] * e[i]).sum::<f64>() as f32)
    }

    fn material(&self, face: usize, color: &[f32; 4]) -> [[f64; 4]; 4] {
        let m = &self.mats[face];
        let mut out = [m.ambient, m.diffuse, m.specular, m.emission].map(|c| c.map(|x| x as f64));
        if let Some((f, mode)) = self.color_material {
            let applies = f == GL_FRONT_AND_BACK || (f == GL_FRONT) == (face == 0);
            if applies {
                let c = color.map(|x| x as f64);
                match mode {
                    GL_AMBIENT => out[0] = c,
                    GL_DIFFUSE => out[1] = c,
                    GL_SPECULAR => out[2] = c,
                    GL_EMISSION => out[3] = c,
                    _ => {
                        out[0] = c;
                        out[1] = c;
                    }
                }
            }
        }
        out
    }

    /// Spec eq. 2.1-2.5 for vertex `v` and `face` (0 front, 1 back): (primary, secondary), or
    /// None when a discontinuity of the equation (n . VP = 0, the spot cutoff) is too close
    /// for f32 to decide like f64.
    fn expected(&self, v: usize, face: usize) -> Option<([f64; 4], [f64; 3])> {
        let (eye, nobj, color) = &self.verts[v];
        let (_, inv) = self.modelview();
        // Normal: n_e = n_o * M^-1 (row vector times the inverse, spec 2.11.3).
        let n0 = nobj.map(|x| x as f64);
        let mut n: V3 = std::array::from_fn(|c| (0..3).map(|i| n0[i] * inv[c * 4 + i]).sum());
        match self.normal_mode {
            1 | 3 => n = unit(n),
            2 => {
                let f = 1.0 / (inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10]).sqrt();
                n = n.map(|x| x * f);
            }
            _ => {}
        }
        if face == 1 {
            n = n.map(|x| -x);
        }
        let [acm, dcm, scm, ecm] = self.material(face, color);
        let srm = self.mats[face].shininess as f64;
        let vpos = eye.map(|x| x as f64);
        let mut pri: [f64; 3] =
            std::array::from_fn(|k| ecm[k] + acm[k] * self.model_ambient[k] as f64);
        let mut sec = [0.0; 3];
        for l in &self.lights {
            let (p, sd, cos_cut) = self.light_eye(l);
            let (vp, att) = if p[3] != 0.0 {
                let d = sub(&[p[0] / p[3], p[1] / p[3], p[2] / p[3]], &vpos);
                let dist = dot(&d, &d).sqrt();
                let [k0, k1, k2] = l.atten.map(|x| x as f64);
                (unit(d), 1.0 / (k0 + k1 * dist + k2 * dist * dist))
            } else {
                (unit([p[0], p[1], p[2]]), 1.0)
            };
            let spot = match (cos_cut, l.spot) {
                (Some(cc), Some((_, exp, _))) => {
                    let pv = vp.map(|x| -x);
                    let s = dot(&pv, &sd);
                    if (s - cc).abs() < 1e-5 {
                        return None;
                    }
                    if s >= cc {
                        s.max(0.0).powf(exp as f64)
                    } else {
                        0.0
                    }
                }
                _ => 1.0,
            };
            let ndl = dot(&n, &vp);
            if ndl.abs() < 1e-5 {
                return None;
            }
            let e = if self.local_viewer {
                unit(vpos.map(|x| -x))
            } else {
                [0.0, 0.0, 1.0]
            };
            let h = unit([vp[0] + e[0], vp[1] + e[1], vp[2] + e[2]]);
            let f = if ndl > 0.0 { 1.0 } else { 0.0 };
            let nh = dot(&n, &h).max(0.0);
            let spec = f * if srm == 0.0 { 1.0 } else { nh.powf(srm) };
            let [la, ld, ls] = [l.ambient, l.diffuse, l.specular].map(|c| c.map(|x| x as f64));
            for k in 0..3 {
                pri[k] += att * spot * (acm[k] * la[k] + ndl.max(0.0) * dcm[k] * ld[k]);
                sec[k] += att * spot * spec * scm[k] * ls[k];
            }
        }
        let cl = |x: f64| x.clamp(0.0, 1.0);
        let alpha = cl(dcm[3]);
        if self.separate {
            Some(([cl(pri[0]), cl(pri[1]), cl(pri[2]), alpha], sec.map(cl)))
        } else {
            Some((
                [
                    cl(pri[0] + sec[0]),
                    cl(pri[1] + sec[1]),
                    cl(pri[2] + sec[2]),
                    alpha,
                ],
                [0.0; 3],
            ))
        }
    }

    /// Sets the case's state through the commands.
    fn apply(&self, c: &mut Context) {
        let f4 = |v: [f32; 4]| Params::F(v);
        let f1 = |x: f32| Params::F([x, 0.0, 0.0, 0.0]);
        let (m, _) = self.modelview();
        c.execute(C::MatrixMode { mode: GL_MODELVIEW });
        c.execute(C::LoadMatrix {
            m: m.map(|x| x as f32),
        });
        c.execute(C::Enable { cap: GL_LIGHTING });
        for (i, l) in self.lights.iter().enumerate() {
            let light = GL_LIGHT0 + i as u32;
            c.execute(C::Enable { cap: light });
            for (pname, v) in [
                (GL_AMBIENT, l.ambient),
                (GL_DIFFUSE, l.diffuse),
                (GL_SPECULAR, l.specular),
                (GL_POSITION, l.position),
            ] {
                c.execute(C::Light {
                    light,
                    pname,
                    params: f4(v),
                });
            }
            if let Some((cut, exp, aim)) = l.spot {
                let d = self.spot_object_dir(l, cut, aim).map(|x| x as f32);
                for (pname, params) in [
                    (GL_SPOT_DIRECTION, f4([d[0], d[1], d[2], 0.0])),
                    (GL_SPOT_CUTOFF, f1(cut)),
                    (GL_SPOT_EXPONENT, f1(exp)),
                ] {
                    c.execute(C::Light {
                        light,
                        pname,
                        params,
                    });
                }
            }
            for (pname, k) in [
                GL_CONSTANT_ATTENUATION,
                GL_LINEAR_ATTENUATION,
                GL_QUADRATIC_ATTENUATION,
            ]
            .into_iter()
            .zip(l.atten)
            {
                c.execute(C::Light {
                    light,
                    pname,
                    params: f1(k),
                });
            }
        }
        for (face, m) in [GL_FRONT, GL_BACK].into_iter().zip(&self.mats) {
            for (pname, v) in [
                (GL_AMBIENT, m.ambient),
                (GL_DIFFUSE, m.diffuse),
                (GL_SPECULAR, m.specular),
                (GL_EMISSION, m.emission),
            ] {
                c.execute(C::Material {
                    face,
                    pname,
                    params: f4(v),
                });
            }
            c.execute(C::Material {
                face,
                pname: GL_SHININESS,
                params: f1(m.shininess),
            });
        }
        let b = |x: bool| f1(x as i32 as f32);
        for (pname, params) in [
            (GL_LIGHT_MODEL_AMBIENT, f4(self.model_ambient)),
            (GL_LIGHT_MODEL_LOCAL_VIEWER, b(self.local_viewer)),
            (GL_LIGHT_MODEL_TWO_SIDE, b(self.two_side)),
        ] {
            c.execute(C::LightModel { pname, params });
        }
        let control = if self.separate {
            GL_SEPARATE_SPECULAR_COLOR
        } else {
            GL_SINGLE_COLOR
        };
        c.execute(C::LightModel {
            pname: GL_LIGHT_MODEL_COLOR_CONTROL,
            params: Params::I([control as i32, 0, 0, 0]),
        });
        if let Some((face, mode)) = self.color_material {
            c.execute(C::ColorMaterial { face, mode });
            c.execute(C::Enable {
                cap: GL_COLOR_MATERIAL,
            });
        }
        if self.normal_mode & 1 != 0 {
            c.execute(C::Enable { cap: GL_NORMALIZE });
        }
        if self.normal_mode & 2 != 0 {
            c.execute(C::Enable {
                cap: GL_RESCALE_NORMAL,
            });
        }
    }
}

/// Primary and secondary colour of a vertex as it reached the renderer.
type Colors = ([f32; 4], [f32; 4]);

/// Draws the case's triangle in the order `order` and returns, per case vertex, the colours
/// that reached the renderer and whether the triangle was back-facing.
fn draw(c: &mut Context, case: &Case, order: [usize; 3]) -> Option<(Vec<Colors>, bool)> {
    c.vertex.probe = Some(Probe::default());
    c.execute(C::Begin { mode: GL_TRIANGLES });
    for &i in &order {
        let (eye, n, col) = &case.verts[i];
        c.execute(C::Color { c: *col });
        c.execute(C::Normal { n: *n });
        c.execute(C::Vertex {
            v: case.object_pos(eye),
        });
    }
    c.execute(C::End);
    let t = probe(c).triangles.first()?;
    let w = |k: usize| t[k].win;
    let area =
        (w(1)[0] - w(0)[0]) * (w(2)[1] - w(0)[1]) - (w(2)[0] - w(0)[0]) * (w(1)[1] - w(0)[1]);
    if area.abs() < 1.0 {
        return None; // degenerate: facing is not decided like the sign here
    }
    let mut out: Vec<Colors> = vec![([0.0; 4], [0.0; 4]); 3];
    for (k, &i) in order.iter().enumerate() {
        out[i] = (t[k].color, t[k].secondary);
    }
    Some((out, area < 0.0))
}

fn check(
    got: &([f32; 4], [f32; 4]),
    want: &([f64; 4], [f64; 3]),
    what: &str,
) -> Result<(), TestCaseError> {
    let tol = 1.0 / 255.0;
    for k in 0..4 {
        prop_assert!(
            (got.0[k] as f64 - want.0[k]).abs() <= tol,
            "{what}: primary {:?} vs {:?}",
            got.0,
            want.0
        );
    }
    for k in 0..3 {
        prop_assert!(
            (got.1[k] as f64 - want.1[k]).abs() <= tol,
            "{what}: secondary {:?} vs {:?}",
            got.1,
            want.1
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    #[test]
    fn lit_colors_match_the_spec_equation(case in case()) {
        let mut c = ctx();
        case.apply(&mut c);
        let mut want = Vec::new();
        for v in 0..3 {
            let (Some(f), Some(b)) = (case.expected(v, 0), case.expected(v, 1)) else {
                return Err(TestCaseError::reject("near a discontinuity"));
            };
            want.push((f, b));
        }
        for order in [[0, 1, 2], [0, 2, 1]] {
            let Some((got, back)) = draw(&mut c, &case, order) else {
                return Err(TestCaseError::reject("degenerate triangle"));
            };
            for v in 0..3 {
                let (w, what) = if back && case.two_side {
                    (&want[v].1, "back")
                } else {
                    (&want[v].0, "front")
                };
                check(&got[v], w, &format!("{what} of vertex {v}"))?;
            }
        }
    }
}

/// glMaterial between glBegin and glEnd changes the material of the vertices after it only
/// (spec 2.14.2), also across the batch flushes of a long strip (whose carried vertices keep
/// their colours) and when the commands come from a display list.
#[test]
fn material_changes_inside_begin_end_light_later_vertices_only() {
    let n = 1001;
    let emission = |i: usize| [(i % 7) as f32 / 7.0, (i / 7 % 5) as f32 / 5.0, 0.5, 1.0];
    let cmds = || {
        let mut v = vec![C::Begin {
            mode: GL_TRIANGLE_STRIP,
        }];
        for i in 0..n {
            if i % 7 == 0 {
                v.push(C::Material {
                    face: GL_FRONT_AND_BACK,
                    pname: GL_EMISSION,
                    params: Params::F(emission(i)),
                });
            }
            let x = -0.95 + 1.9 * i as f32 / n as f32;
            let y = if i % 2 == 0 { -0.5 } else { 0.5 };
            v.push(C::Vertex {
                v: [x, y, 0.0, 1.0],
            });
        }
        v.push(C::End);
        v
    };
    for list in [false, true] {
        let mut c = ctx();
        c.state.viewport.viewport = [0, 0, 4000, 100];
        c.execute(C::Enable { cap: GL_LIGHTING });
        for pname in [GL_AMBIENT, GL_DIFFUSE] {
            c.execute(C::Material {
                face: GL_FRONT_AND_BACK,
                pname,
                params: Params::F([0.0, 0.0, 0.0, 1.0]),
            });
        }
        if list {
            c.execute(C::NewList {
                list: 1,
                mode: GL_COMPILE,
            });
        }
        for cmd in cmds() {
            c.execute(cmd);
        }
        if list {
            c.execute(C::EndList);
            c.execute(C::CallList { list: 1 });
        }
        let tris = &probe(&c).triangles;
        assert_eq!(tris.len(), n - 2, "list {list}");
        for t in tris {
            for v in t {
                // Window x = (x + 1) * 2000.
                let i = ((v.win[0] / 2000.0 - 1.0 + 0.95) / 1.9 * n as f32).round() as usize;
                let m = emission(i / 7 * 7);
                for k in 0..3 {
                    assert!(
                        (v.color[k] - m[k]).abs() < 1e-6,
                        "vertex {i}: {:?} vs {m:?}",
                        v.color
                    );
                }
            }
        }
    }
}
