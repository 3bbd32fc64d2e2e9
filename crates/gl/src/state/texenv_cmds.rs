//! glActiveTexture, glClientActiveTexture (spec 2.7, 3.8.1), glTexEnv (spec 3.8.13, incl.
//! GL_COMBINE and the GL_TEXTURE_FILTER_CONTROL LOD bias) and glTexGen (spec 2.11.4). All
//! address the active texture unit; eye planes are transformed by the inverse modelview.

use super::convert::{clamp4, color_of, enum_of, scalar_of};
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::limits::MAX_TEXTURE_UNITS;
use crate::types::Params;

/// The unit index of a GL_TEXTUREi enum, or INVALID_ENUM.
pub(crate) fn unit_of(texture: u32) -> GlResult<usize> {
    let i = texture.wrapping_sub(GL_TEXTURE0) as usize;
    if i < MAX_TEXTURE_UNITS {
        Ok(i)
    } else {
        Err(GlError::InvalidEnum)
    }
}

/// Index 0..3 of the GL_SOURCEi_RGB / GL_OPERANDi_ALPHA ... family member `pname`
/// relative to `base`.
fn slot(pname: u32, base: u32) -> Option<usize> {
    let i = pname.wrapping_sub(base) as usize;
    (i < 3).then_some(i)
}

fn is_combine_source(s: u32) -> bool {
    matches!(s, GL_TEXTURE | GL_CONSTANT | GL_PRIMARY_COLOR | GL_PREVIOUS) || unit_of(s).is_ok()
    // GL_ARB_texture_env_crossbar, core in 1.4
}

fn scale_of(p: &Params) -> GlResult<f32> {
    let v = scalar_of(p);
    if v == 1.0 || v == 2.0 || v == 4.0 {
        Ok(v)
    } else {
        Err(GlError::InvalidValue)
    }
}

/// Index 0..3 of GL_S/T/R/Q.
pub(crate) fn coord_of(coord: u32) -> GlResult<usize> {
    match coord {
        GL_S => Ok(0),
        GL_T => Ok(1),
        GL_R => Ok(2),
        GL_Q => Ok(3),
        _ => Err(GlError::InvalidEnum),
    }
}

/// GL_COMBINE_RGB functions (spec 3.8.13, table 3.24); GL_COMBINE_ALPHA takes all but DOT3.
const COMBINE_FUNCS: [u32; 8] = [
    GL_REPLACE,
    GL_MODULATE,
    GL_ADD,
    GL_ADD_SIGNED,
    GL_INTERPOLATE,
    GL_SUBTRACT,
    GL_DOT3_RGB,
    GL_DOT3_RGBA,
];
const DOT3: [u32; 2] = [GL_DOT3_RGB, GL_DOT3_RGBA];

impl Context {
    pub(crate) fn cmd_active_texture(&mut self, texture: u32) {
        self.run(|c| {
            c.state.texture.active = unit_of(texture)?;
            Ok(())
        })
    }
    pub(crate) fn cmd_client_active_texture(&mut self, texture: u32) {
        self.run(|c| {
            c.state.arrays.client_active = unit_of(texture)?;
            Ok(())
        })
    }

    pub(crate) fn cmd_tex_env(&mut self, target: u32, pname: u32, params: Params) {
        self.run(|c| {
            let env = &mut c.state.texture.unit_mut().env;
            match target {
                GL_TEXTURE_FILTER_CONTROL => {
                    if pname != GL_TEXTURE_LOD_BIAS {
                        return Err(GlError::InvalidEnum);
                    }
                    env.lod_bias = scalar_of(&params);
                    return Ok(());
                }
                GL_TEXTURE_ENV => {}
                _ => return Err(GlError::InvalidEnum),
            }
            let e = enum_of(&params);
            match pname {
                GL_TEXTURE_ENV_MODE => {
                    if !matches!(
                        e,
                        GL_MODULATE | GL_DECAL | GL_BLEND | GL_REPLACE | GL_ADD | GL_COMBINE
                    ) {
                        return Err(GlError::InvalidEnum);
                    }
                    env.mode = e;
                }
                GL_TEXTURE_ENV_COLOR => env.color = clamp4(color_of(&params), 0.0, 1.0),
                GL_COMBINE_RGB | GL_COMBINE_ALPHA => {
                    let rgb = pname == GL_COMBINE_RGB;
                    if !COMBINE_FUNCS.contains(&e) || (!rgb && DOT3.contains(&e)) {
                        return Err(GlError::InvalidEnum);
                    }
                    if rgb {
                        env.combine_rgb = e;
                    } else {
                        env.combine_alpha = e;
                    }
                }
                GL_RGB_SCALE => env.rgb_scale = scale_of(&params)?,
                GL_ALPHA_SCALE => env.alpha_scale = scale_of(&params)?,
                p => {
                    if let Some(i) = slot(p, GL_SOURCE0_RGB) {
                        if !is_combine_source(e) {
                            return Err(GlError::InvalidEnum);
                        }
                        env.src_rgb[i] = e;
                    } else if let Some(i) = slot(p, GL_SOURCE0_ALPHA) {
                        if !is_combine_source(e) {
                            return Err(GlError::InvalidEnum);
                        }
                        env.src_alpha[i] = e;
                    } else if let Some(i) = slot(p, GL_OPERAND0_RGB) {
                        if !matches!(
                            e,
                            GL_SRC_COLOR
                                | GL_ONE_MINUS_SRC_COLOR
                                | GL_SRC_ALPHA
                                | GL_ONE_MINUS_SRC_ALPHA
                        ) {
                            return Err(GlError::InvalidEnum);
                        }
                        env.operand_rgb[i] = e;
                    } else if let Some(i) = slot(p, GL_OPERAND0_ALPHA) {
                        if !matches!(e, GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA) {
                            return Err(GlError::InvalidEnum);
                        }
                        env.operand_alpha[i] = e;
                    } else {
                        return Err(GlError::InvalidEnum);
                    }
                }
            }
            Ok(())
        })
    }

    pub(crate) fn cmd_tex_gen(&mut self, coord: u32, pname: u32, params: Params) {
        self.run(|c| {
            let ci = coord_of(coord)?;
            let inv = c.state.modelview().inverse_or_identity();
            let g = &mut c.state.texture.unit_mut().gen[ci];
            let v = params.as_f32();
            match pname {
                GL_TEXTURE_GEN_MODE => {
                    let m = enum_of(&params);
                    let ok = match m {
                        GL_OBJECT_LINEAR | GL_EYE_LINEAR => true,
                        // 2.11.4: SPHERE_MAP is only for s and t, NORMAL_MAP and
                        // REFLECTION_MAP not for q.
                        GL_NORMAL_MAP | GL_REFLECTION_MAP => ci < 3,
                        GL_SPHERE_MAP => ci < 2,
                        _ => false,
                    };
                    if !ok {
                        return Err(GlError::InvalidEnum);
                    }
                    g.mode = m;
                }
                GL_OBJECT_PLANE => g.object_plane = v,
                GL_EYE_PLANE => {
                    g.eye_plane = inv.transform_row(v.map(|x| x as f64)).map(|x| x as f32)
                }
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        })
    }
}
