//! Texture object parameters (spec 3.8.4, table 3.19; state table 6.16): set with
//! glTexParameter, read with glGetTexParameter, saved by glPushAttrib(GL_TEXTURE_BIT).

use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::types::Params;

#[derive(Clone, Debug, PartialEq)]
pub struct TexParams {
    pub min_filter: u32,
    pub mag_filter: u32,
    /// GL_TEXTURE_WRAP_S, _T, _R.
    pub wrap: [u32; 3],
    pub border_color: [f32; 4],
    pub min_lod: f32,
    pub max_lod: f32,
    /// GL_TEXTURE_LOD_BIAS of the object (table 3.19, 3.8.8), added to the unit's bias.
    pub lod_bias: f32,
    pub base_level: i32,
    pub max_level: i32,
    pub priority: f32,
    pub generate_mipmap: bool,
    pub depth_texture_mode: u32,
    pub compare_mode: u32,
    pub compare_func: u32,
}

impl Default for TexParams {
    fn default() -> Self {
        TexParams {
            min_filter: GL_NEAREST_MIPMAP_LINEAR,
            mag_filter: GL_LINEAR,
            wrap: [GL_REPEAT; 3],
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            lod_bias: 0.0,
            base_level: 0,
            max_level: 1000,
            priority: 1.0,
            generate_mipmap: false,
            depth_texture_mode: GL_LUMINANCE,
            compare_mode: GL_NONE,
            compare_func: GL_LEQUAL,
        }
    }
}

/// Integer colour components map linearly to [-1,1] (table 2.9 as used by 6.1.2).
fn color_values(p: &Params) -> [f32; 4] {
    match *p {
        Params::I(v) => v.map(|x| (2.0 * x as f64 + 1.0) as f32 / 4294967295.0),
        _ => p.as_f32(),
    }
}

impl TexParams {
    /// glTexParameter (spec 3.8.4). Values outside table 3.19 give INVALID_ENUM (enums) or
    /// INVALID_VALUE (negative levels); unknown pnames INVALID_ENUM.
    pub fn set(&mut self, pname: u32, params: &Params) -> GlResult {
        let v = params.as_f64()[0];
        let e = v as u32;
        let check = |ok: bool| if ok { Ok(e) } else { Err(GlError::InvalidEnum) };
        let wrap_ok = matches!(
            e,
            GL_CLAMP | GL_CLAMP_TO_EDGE | GL_REPEAT | GL_CLAMP_TO_BORDER | GL_MIRRORED_REPEAT
        ) && v == e as f64;
        match pname {
            GL_TEXTURE_MIN_FILTER => {
                self.min_filter = check(
                    matches!(
                        e,
                        GL_NEAREST
                            | GL_LINEAR
                            | GL_NEAREST_MIPMAP_NEAREST
                            | GL_LINEAR_MIPMAP_NEAREST
                            | GL_NEAREST_MIPMAP_LINEAR
                            | GL_LINEAR_MIPMAP_LINEAR
                    ) && v == e as f64,
                )?
            }
            GL_TEXTURE_MAG_FILTER => {
                self.mag_filter = check(matches!(e, GL_NEAREST | GL_LINEAR) && v == e as f64)?
            }
            GL_TEXTURE_WRAP_S => self.wrap[0] = check(wrap_ok)?,
            GL_TEXTURE_WRAP_T => self.wrap[1] = check(wrap_ok)?,
            GL_TEXTURE_WRAP_R => self.wrap[2] = check(wrap_ok)?,
            GL_TEXTURE_BORDER_COLOR => {
                self.border_color = color_values(params).map(|c| c.clamp(0.0, 1.0))
            }
            GL_TEXTURE_PRIORITY => self.priority = (v as f32).clamp(0.0, 1.0),
            GL_TEXTURE_MIN_LOD => self.min_lod = v as f32,
            GL_TEXTURE_MAX_LOD => self.max_lod = v as f32,
            GL_TEXTURE_LOD_BIAS => self.lod_bias = v as f32,
            GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => {
                let l = v.round();
                if l < 0.0 {
                    return Err(GlError::InvalidValue);
                }
                let l = l.min(i32::MAX as f64) as i32;
                if pname == GL_TEXTURE_BASE_LEVEL {
                    self.base_level = l;
                } else {
                    self.max_level = l;
                }
            }
            GL_GENERATE_MIPMAP => self.generate_mipmap = v != 0.0,
            GL_DEPTH_TEXTURE_MODE => {
                self.depth_texture_mode =
                    check(matches!(e, GL_LUMINANCE | GL_INTENSITY | GL_ALPHA) && v == e as f64)?
            }
            GL_TEXTURE_COMPARE_MODE => {
                self.compare_mode =
                    check(matches!(e, GL_NONE | GL_COMPARE_R_TO_TEXTURE) && v == e as f64)?
            }
            GL_TEXTURE_COMPARE_FUNC => {
                self.compare_func = check((GL_NEVER..=GL_ALWAYS).contains(&e) && v == e as f64)?
            }
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// glGetTexParameter: the values of `pname` (None: unknown pname). Enums and integers are
    /// exact in f32. GL_TEXTURE_RESIDENT is always TRUE.
    pub fn get(&self, pname: u32) -> Option<Vec<f32>> {
        let one = |v: f32| Some(vec![v]);
        match pname {
            GL_TEXTURE_MIN_FILTER => one(self.min_filter as f32),
            GL_TEXTURE_MAG_FILTER => one(self.mag_filter as f32),
            GL_TEXTURE_WRAP_S => one(self.wrap[0] as f32),
            GL_TEXTURE_WRAP_T => one(self.wrap[1] as f32),
            GL_TEXTURE_WRAP_R => one(self.wrap[2] as f32),
            GL_TEXTURE_BORDER_COLOR => Some(self.border_color.to_vec()),
            GL_TEXTURE_PRIORITY => one(self.priority),
            GL_TEXTURE_RESIDENT => one(1.0),
            GL_TEXTURE_MIN_LOD => one(self.min_lod),
            GL_TEXTURE_MAX_LOD => one(self.max_lod),
            GL_TEXTURE_LOD_BIAS => one(self.lod_bias),
            GL_TEXTURE_BASE_LEVEL => one(self.base_level as f32),
            GL_TEXTURE_MAX_LEVEL => one(self.max_level as f32),
            GL_GENERATE_MIPMAP => one(self.generate_mipmap as i32 as f32),
            GL_DEPTH_TEXTURE_MODE => one(self.depth_texture_mode as f32),
            GL_TEXTURE_COMPARE_MODE => one(self.compare_mode as f32),
            GL_TEXTURE_COMPARE_FUNC => one(self.compare_func as f32),
            _ => None,
        }
    }
}
