//! Fixed-function lighting (spec 2.14.1-2.14.3): per-vertex colours from the lights, the
//! material (with GL_COLOR_MATERIAL taking the vertex colour), the light model, local or
//! infinite viewer, spot lights and attenuation, separate specular colour and two-sided
//! lighting (the back colours use the back material and the reversed normal).

use super::lighting_batch::{FastLight, FastLights};
use crate::enums::*;
use crate::state::LightingState;

/// One enabled light, in eye coordinates.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LightSrc {
    ambient: [f32; 3],
    diffuse: [f32; 3],
    specular: [f32; 3],
    position: [f32; 4],
    /// Normalized spot direction.
    spot_dir: [f32; 3],
    spot_exponent: f32,
    /// cos(spot cutoff); None for 180 (no spot).
    spot_cos: Option<f32>,
    /// Constant, linear, quadratic attenuation.
    atten: [f32; 3],
}

/// A face's material.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Mat {
    ambient: [f32; 4],
    diffuse: [f32; 4],
    specular: [f32; 4],
    emission: [f32; 4],
    shininess: f32,
}

/// Object → eye normals (spec 2.11.3): the inverse transpose of the modelview's upper 3x3,
/// then GL_NORMALIZE or GL_RESCALE_NORMAL.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct NormalXform {
    /// Rows of the inverse transpose.
    pub matrix: [[f32; 3]; 3],
    pub normalize: bool,
    /// GL_RESCALE_NORMAL factor (1 when disabled or when GL_NORMALIZE is on).
    pub rescale: f32,
}

impl NormalXform {
    pub fn new(matrix: [[f32; 3]; 3], normalize: bool, rescale: bool) -> Self {
        let nm = &matrix;
        let rescale = if rescale && !normalize {
            let s = (nm[0][2] * nm[0][2] + nm[1][2] * nm[1][2] + nm[2][2] * nm[2][2]).sqrt();
            if s > 0.0 {
                1.0 / s
            } else {
                1.0
            }
        } else {
            1.0
        };
        NormalXform {
            matrix,
            normalize,
            rescale,
        }
    }

    /// The eye-space normal of an object-space normal.
    pub fn apply(&self, n: &[f32; 3]) -> [f32; 3] {
        let m = &self.matrix;
        let e = [dot3(&m[0], n), dot3(&m[1], n), dot3(&m[2], n)];
        if self.normalize {
            normalized(e)
        } else {
            e.map(|x| x * self.rescale)
        }
    }
}

/// The lighting state the pipeline evaluates per vertex.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Lighting {
    lights: Vec<LightSrc>,
    mats: [Mat; 2],
    model_ambient: [f32; 4],
    local_viewer: bool,
    pub two_side: bool,
    pub(crate) separate_specular: bool,
    /// GL_COLOR_MATERIAL: (face, parameter) the vertex colour replaces.
    pub(crate) color_material: Option<(u32, u32)>,
    pub normals: NormalXform,
    /// Every light infinite without a spot and an infinite viewer: the lights for
    /// [`FastLights`], and those constants with the state's materials.
    fast_src: Option<Vec<FastLight>>,
    pub(crate) fast: Option<FastLights>,
    /// The SIMD level the batch lighting kernel runs at (`simd::Level::current()`; tests
    /// set others to compare).
    pub(crate) level: simd::Level,
}

pub(crate) fn dot3(a: &[f32; 3], b: &[f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn normalized(v: [f32; 3]) -> [f32; 3] {
    let l = dot3(&v, &v).sqrt();
    if l > 0.0 {
        v.map(|x| x / l)
    } else {
        v
    }
}

fn rgb(c: &[f32; 4]) -> [f32; 3] {
    [c[0], c[1], c[2]]
}

impl Lighting {
    /// The lighting snapshot of `l` with the modelview's normal matrix.
    pub fn new(l: &LightingState, normals: NormalXform) -> Self {
        let lights: Vec<LightSrc> = l
            .lights
            .iter()
            .filter(|x| x.enabled)
            .map(|x| LightSrc {
                ambient: rgb(&x.ambient),
                diffuse: rgb(&x.diffuse),
                specular: rgb(&x.specular),
                position: x.position,
                spot_dir: normalized(x.spot_direction),
                spot_exponent: x.spot_exponent,
                spot_cos: (x.spot_cutoff != 180.0).then(|| x.spot_cutoff.to_radians().cos()),
                atten: [
                    x.constant_attenuation,
                    x.linear_attenuation,
                    x.quadratic_attenuation,
                ],
            })
            .collect();
        let mat = |f: usize| {
            let m = &l.materials[f];
            Mat {
                ambient: m.ambient,
                diffuse: m.diffuse,
                specular: m.specular,
                emission: m.emission,
                shininess: m.shininess,
            }
        };
        let fast_src = (!l.local_viewer
            && lights
                .iter()
                .all(|x: &LightSrc| x.position[3] == 0.0 && x.spot_cos.is_none()))
        .then(|| {
            lights
                .iter()
                .map(|x| {
                    let p = x.position;
                    ([p[0], p[1], p[2]], x.ambient, x.diffuse, x.specular)
                })
                .collect()
        });
        let mut lit = Lighting {
            lights,
            mats: [mat(0), mat(1)],
            model_ambient: l.model_ambient,
            local_viewer: l.local_viewer,
            two_side: l.two_side,
            separate_specular: l.color_control == GL_SEPARATE_SPECULAR_COLOR,
            color_material: l
                .color_material
                .then_some((l.color_material_face, l.color_material_mode)),
            normals,
            fast_src,
            fast: None,
            level: simd::Level::current(),
        };
        if lit.color_material.is_none() && lit.fast_src.is_some() {
            lit.fast = Some(lit.fast_lights(&[0.0; 4]));
        }
        lit
    }

    /// Whether a vertex's colour depends on its eye position: with a positional light or a
    /// local viewer (`shade` reads the position only then).
    pub(crate) fn needs_eye(&self) -> bool {
        self.fast_src.is_none()
    }

    /// The fast-case constants with the materials for vertex colour `color` (which only
    /// matters with GL_COLOR_MATERIAL); only when `fast_src` is set.
    pub(crate) fn fast_lights(&self, color: &[f32; 4]) -> FastLights {
        let m = |f: usize| {
            let m = self.material(f, color);
            (m.ambient, m.diffuse, m.specular, m.emission, m.shininess)
        };
        FastLights::new(
            self.fast_src.as_deref().unwrap_or_default(),
            [m(0), m(1)],
            &self.model_ambient,
        )
    }

    /// The eye-space normal of an object-space normal.
    pub fn eye_normal(&self, n: &[f32; 3]) -> [f32; 3] {
        self.normals.apply(n)
    }

    /// The material of `face` (0 front, 1 back) with the colour-material substitution.
    fn material(&self, face: usize, color: &[f32; 4]) -> Mat {
        let mut m = self.mats[face].clone();
        if let Some((f, mode)) = self.color_material {
            let applies = match f {
                GL_FRONT => face == 0,
                GL_BACK => face == 1,
                _ => true,
            };
            if applies {
                match mode {
                    GL_EMISSION => m.emission = *color,
                    GL_AMBIENT => m.ambient = *color,
                    GL_DIFFUSE => m.diffuse = *color,
                    GL_SPECULAR => m.specular = *color,
                    _ => {
                        m.ambient = *color;
                        m.diffuse = *color;
                    }
                }
            }
        }
        m
    }

    /// (primary, secondary) colour of a vertex at eye position `eye` with eye normal `n` for
    /// `face`; `color` is the vertex's current colour (for GL_COLOR_MATERIAL). Spec eq. 2.5.
    #[allow(clippy::needless_range_loop)] // r, g, b of several arrays at once
    pub fn shade(
        &self,
        eye: &[f32; 4],
        n: &[f32; 3],
        color: &[f32; 4],
        face: usize,
    ) -> ([f32; 4], [f32; 4]) {
        let m = self.material(face, color);
        let n = if face == 1 { n.map(|x| -x) } else { *n };
        let v = if eye[3] != 0.0 {
            [eye[0] / eye[3], eye[1] / eye[3], eye[2] / eye[3]]
        } else {
            [eye[0], eye[1], eye[2]]
        };
        let mut c = [0.0f32; 3];
        let mut s = [0.0f32; 3];
        for k in 0..3 {
            c[k] = m.emission[k] + m.ambient[k] * self.model_ambient[k];
        }
        for l in &self.lights {
            let p = &l.position;
            let (vp, att) = if p[3] != 0.0 {
                let d = [p[0] / p[3] - v[0], p[1] / p[3] - v[1], p[2] / p[3] - v[2]];
                let dist = dot3(&d, &d).sqrt();
                let den = l.atten[0] + l.atten[1] * dist + l.atten[2] * dist * dist;
                (normalized(d), if den > 0.0 { 1.0 / den } else { 1.0 })
            } else {
                (normalized([p[0], p[1], p[2]]), 1.0)
            };
            let spot = match l.spot_cos {
                None => 1.0,
                Some(cos_cut) => {
                    let sd = -dot3(&vp, &l.spot_dir);
                    if sd < cos_cut {
                        0.0
                    } else if l.spot_exponent == 0.0 {
                        1.0
                    } else {
                        sd.max(0.0).powf(l.spot_exponent)
                    }
                }
            };
            let k = att * spot;
            if k == 0.0 {
                continue;
            }
            let ndl = dot3(&n, &vp);
            let diff = ndl.max(0.0);
            for j in 0..3 {
                c[j] += k * (m.ambient[j] * l.ambient[j] + diff * m.diffuse[j] * l.diffuse[j]);
            }
            if ndl > 0.0 {
                let eye_dir = if self.local_viewer {
                    normalized(v.map(|x| -x))
                } else {
                    [0.0, 0.0, 1.0]
                };
                let h = normalized([vp[0] + eye_dir[0], vp[1] + eye_dir[1], vp[2] + eye_dir[2]]);
                let nh = dot3(&n, &h).max(0.0);
                let f = if m.shininess == 0.0 {
                    1.0
                } else {
                    nh.powf(m.shininess)
                };
                for j in 0..3 {
                    s[j] += k * f * m.specular[j] * l.specular[j];
                }
            }
        }
        let alpha = m.diffuse[3].clamp(0.0, 1.0);
        let cl = |x: f32| x.clamp(0.0, 1.0);
        if self.separate_specular {
            (
                [cl(c[0]), cl(c[1]), cl(c[2]), alpha],
                [cl(s[0]), cl(s[1]), cl(s[2]), 1.0],
            )
        } else {
            (
                [cl(c[0] + s[0]), cl(c[1] + s[1]), cl(c[2] + s[2]), alpha],
                [0.0, 0.0, 0.0, 1.0],
            )
        }
    }
}
