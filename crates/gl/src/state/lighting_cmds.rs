//! glLight, glLightModel, glMaterial, glColorMaterial (spec 2.14.1-2.14.3, table 2.10).
//! Light positions and spot directions are transformed into eye coordinates by the modelview
//! matrix current when glLight is called; integer colours are normalised (table 2.9).

use super::convert::{color_of, enum_of, scalar_of};
use super::lighting::Material;
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::limits::MAX_LIGHTS;
use crate::primitive::transform::mat_mul;
use crate::types::Params;

fn check_range(v: f32, lo: f32, hi: f32) -> GlResult<f32> {
    if v >= lo && v <= hi {
        Ok(v)
    } else {
        Err(GlError::InvalidValue)
    }
}

fn nonneg(v: f32) -> GlResult<f32> {
    check_range(v, 0.0, f32::INFINITY)
}

/// Faces of glMaterial / glColorMaterial as material indices (0 front, 1 back).
pub(crate) fn face_indices(face: u32) -> GlResult<&'static [usize]> {
    match face {
        GL_FRONT => Ok(&[0]),
        GL_BACK => Ok(&[1]),
        GL_FRONT_AND_BACK => Ok(&[0, 1]),
        _ => Err(GlError::InvalidEnum),
    }
}

/// Sets material parameter `pname` of `m` (spec 2.14.2). Also used by the vertex stage for
/// GL_COLOR_MATERIAL tracking.
pub fn set_material(m: &mut Material, pname: u32, params: &Params) -> GlResult {
    let c = color_of(params);
    match pname {
        GL_AMBIENT => m.ambient = c,
        GL_DIFFUSE => m.diffuse = c,
        GL_SPECULAR => m.specular = c,
        GL_EMISSION => m.emission = c,
        GL_AMBIENT_AND_DIFFUSE => {
            m.ambient = c;
            m.diffuse = c;
        }
        GL_SHININESS => m.shininess = check_range(scalar_of(params), 0.0, 128.0)?,
        GL_COLOR_INDEXES => {
            let v = params.as_f32();
            m.color_indexes = [v[0], v[1], v[2]];
        }
        _ => return Err(GlError::InvalidEnum),
    }
    Ok(())
}

/// Validates a material pname/value without applying it.
fn check_material(pname: u32, params: &Params) -> GlResult {
    set_material(&mut Material::default(), pname, params)
}

impl Context {
    pub(crate) fn cmd_light(&mut self, light: u32, pname: u32, params: Params) {
        self.run(|c| {
            let i = light.wrapping_sub(GL_LIGHT0) as usize;
            if i >= MAX_LIGHTS {
                return Err(GlError::InvalidEnum);
            }
            let mv = *c.state.modelview();
            let l = &mut c.state.lighting.lights[i];
            let v = params.as_f32();
            match pname {
                GL_AMBIENT => l.ambient = color_of(&params),
                GL_DIFFUSE => l.diffuse = color_of(&params),
                GL_SPECULAR => l.specular = color_of(&params),
                GL_POSITION => l.position = mv.transform(v),
                GL_SPOT_DIRECTION => {
                    let d = mv.transform([v[0], v[1], v[2], 0.0]);
                    l.spot_direction = [d[0], d[1], d[2]];
                }
                GL_SPOT_EXPONENT => l.spot_exponent = check_range(v[0], 0.0, 128.0)?,
                GL_SPOT_CUTOFF => {
                    if v[0] != 180.0 {
                        check_range(v[0], 0.0, 90.0)?;
                    }
                    l.spot_cutoff = v[0];
                }
                GL_CONSTANT_ATTENUATION => l.constant_attenuation = nonneg(v[0])?,
                GL_LINEAR_ATTENUATION => l.linear_attenuation = nonneg(v[0])?,
                GL_QUADRATIC_ATTENUATION => l.quadratic_attenuation = nonneg(v[0])?,
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        })
    }

    pub(crate) fn cmd_light_model(&mut self, pname: u32, params: Params) {
        self.run(|c| {
            let lm = &mut c.state.lighting;
            match pname {
                GL_LIGHT_MODEL_AMBIENT => lm.model_ambient = color_of(&params),
                GL_LIGHT_MODEL_LOCAL_VIEWER => lm.local_viewer = scalar_of(&params) != 0.0,
                GL_LIGHT_MODEL_TWO_SIDE => lm.two_side = scalar_of(&params) != 0.0,
                GL_LIGHT_MODEL_COLOR_CONTROL => {
                    let m = enum_of(&params);
                    if !matches!(m, GL_SINGLE_COLOR | GL_SEPARATE_SPECULAR_COLOR) {
                        return Err(GlError::InvalidEnum);
                    }
                    lm.color_control = m;
                }
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        })
    }

    /// Allowed between glBegin and glEnd (spec 2.6.3), where it applies to the vertices
    /// specified after it: the vertices before it are lit with the material they had.
    pub(crate) fn cmd_material(&mut self, face: u32, pname: u32, params: Params) {
        self.run(|c| {
            let faces = face_indices(face)?;
            check_material(pname, &params)?;
            c.light_pending();
            c.vertex.setup_dirty = true;
            for &f in faces {
                set_material(&mut c.state.lighting.materials[f], pname, &params)?;
            }
            // Parameters that GL_COLOR_MATERIAL tracks keep following the current colour
            // (spec 2.14.3; Mesa ignores glMaterial for them).
            c.state.track_color_material();
            Ok(())
        })
    }

    /// Between Begin and End, before the material changes: lights the batch's vertices that
    /// are not lit yet with the material current when they were specified, keeping the
    /// colours in `Batch::lit` for the pipeline (spec 2.14.2).
    fn light_pending(&mut self) {
        if !self.vertex.in_begin_end() || !self.state.lighting.enabled {
            return;
        }
        self.refresh_setup();
        let v = &mut self.vertex;
        let Some(l) = v.setup.lighting.as_deref() else {
            return;
        };
        let b = &mut v.batch;
        for i in b.lit.len()..b.len() {
            let eye = mat_mul(&v.setup.modelview, &b.obj[i]);
            let n = l.eye_normal(&b.normal.get(i));
            let c = b.color.get(i);
            let (p, q) = l.shade(&eye, &n, &c, 0);
            let back = if l.two_side {
                let (p, q) = l.shade(&eye, &n, &c, 1);
                [p, q]
            } else {
                [p, q]
            };
            b.lit.push([[p, q], back]);
        }
    }

    pub(crate) fn cmd_color_material(&mut self, face: u32, mode: u32) {
        self.run(|c| {
            face_indices(face)?;
            if !matches!(
                mode,
                GL_EMISSION | GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_AMBIENT_AND_DIFFUSE
            ) {
                return Err(GlError::InvalidEnum);
            }
            c.state.lighting.color_material_face = face;
            c.state.lighting.color_material_mode = mode;
            c.state.track_color_material();
            Ok(())
        })
    }
}
