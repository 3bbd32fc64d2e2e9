//! The enumerated queries of spec 6.1.3-6.1.6: glGetLight, glGetMaterial, glGetClipPlane,
//! glGetTexEnv, glGetTexGen, glGetPixelMap, glGetPolygonStipple and glGetPointerv.
//!
//! Contract with the C ABI: GetLight/GetMaterial/GetTexEnv/GetTexGen reply `Reply::Floats`;
//! the `iv` entry points convert them with [`enum_query_ints`] (colours use the INT rule of
//! table 4.6, everything else rounds, spec 6.1.2). GetPixelMap replies the stored
//! `Reply::Floats`. GetPointerv answers the vertex array pointers; the selection and feedback
//! buffer pointers never reach the server, so the C ABI answers those itself.

use super::texenv_cmds::coord_of;
use super::value::V;
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::limits::MAX_LIGHTS;
use crate::types::{ArrayKind, Reply};

/// Whether the enumerated-query `pname` returns colour components.
fn is_color_pname(pname: u32) -> bool {
    matches!(
        pname,
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_TEXTURE_ENV_COLOR
    )
}

/// The integer form of a GetLight/GetMaterial/GetTexEnv/GetTexGen reply (glGet*iv).
pub fn enum_query_ints(pname: u32, values: &[f32]) -> Vec<i32> {
    let color = is_color_pname(pname);
    values
        .iter()
        .map(|&x| {
            let x = x as f64;
            if color {
                V::N(x).to_int()
            } else {
                V::F(x).to_int()
            }
        })
        .collect()
}

impl Context {
    fn reply_floats(&mut self, r: GlResult<Vec<f32>>) -> Reply {
        match r {
            Ok(v) => Reply::Floats(v),
            Err(e) => {
                self.set_error(e);
                Reply::Floats(Vec::new())
            }
        }
    }

    pub(crate) fn cmd_get_light(&mut self, light: u32, pname: u32) -> Reply {
        let r = (|| {
            let i = light.wrapping_sub(GL_LIGHT0) as usize;
            let l = self.state.lighting.lights.get(i).filter(|_| i < MAX_LIGHTS);
            let l = l.ok_or(GlError::InvalidEnum)?;
            Ok(match pname {
                GL_AMBIENT => l.ambient.to_vec(),
                GL_DIFFUSE => l.diffuse.to_vec(),
                GL_SPECULAR => l.specular.to_vec(),
                GL_POSITION => l.position.to_vec(),
                GL_SPOT_DIRECTION => l.spot_direction.to_vec(),
                GL_SPOT_EXPONENT => vec![l.spot_exponent],
                GL_SPOT_CUTOFF => vec![l.spot_cutoff],
                GL_CONSTANT_ATTENUATION => vec![l.constant_attenuation],
                GL_LINEAR_ATTENUATION => vec![l.linear_attenuation],
                GL_QUADRATIC_ATTENUATION => vec![l.quadratic_attenuation],
                _ => return Err(GlError::InvalidEnum),
            })
        })();
        self.reply_floats(r)
    }

    /// Spec 6.1.3: face is GL_FRONT or GL_BACK.
    pub(crate) fn cmd_get_material(&mut self, face: u32, pname: u32) -> Reply {
        let r = (|| {
            let m = match face {
                GL_FRONT => &self.state.lighting.materials[0],
                GL_BACK => &self.state.lighting.materials[1],
                _ => return Err(GlError::InvalidEnum),
            };
            Ok(match pname {
                GL_AMBIENT => m.ambient.to_vec(),
                GL_DIFFUSE => m.diffuse.to_vec(),
                GL_SPECULAR => m.specular.to_vec(),
                GL_EMISSION => m.emission.to_vec(),
                GL_SHININESS => vec![m.shininess],
                GL_COLOR_INDEXES => m.color_indexes.to_vec(),
                _ => return Err(GlError::InvalidEnum),
            })
        })();
        self.reply_floats(r)
    }

    /// Returns the plane in eye coordinates (spec 6.1.3).
    pub(crate) fn cmd_get_clip_plane(&mut self, plane: u32) -> Reply {
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        match self.state.transform.clip_planes.get(i) {
            Some(p) => Reply::Doubles(p.to_vec()),
            None => {
                self.set_error(GlError::InvalidEnum);
                Reply::Doubles(Vec::new())
            }
        }
    }

    pub(crate) fn cmd_get_tex_env(&mut self, target: u32, pname: u32) -> Reply {
        let r = (|| {
            let env = &self.state.texture.unit().env;
            let e = |x: u32| vec![x as f32];
            Ok(match (target, pname) {
                (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => vec![env.lod_bias],
                (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => e(env.mode),
                (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => env.color.to_vec(),
                (GL_TEXTURE_ENV, GL_COMBINE_RGB) => e(env.combine_rgb),
                (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => e(env.combine_alpha),
                (GL_TEXTURE_ENV, GL_RGB_SCALE) => vec![env.rgb_scale],
                (GL_TEXTURE_ENV, GL_ALPHA_SCALE) => vec![env.alpha_scale],
                (GL_TEXTURE_ENV, p) => {
                    let k = p.wrapping_sub(GL_SOURCE0_RGB) as usize;
                    let table = match k / 8 {
                        0 => &env.src_rgb,
                        1 => &env.src_alpha,
                        2 => &env.operand_rgb,
                        3 => &env.operand_alpha,
                        _ => return Err(GlError::InvalidEnum),
                    };
                    // GL_SOURCE0_RGB 0x8580, GL_SOURCE0_ALPHA 0x8588, GL_OPERAND0_RGB 0x8590,
                    // GL_OPERAND0_ALPHA 0x8598; members 0..2 of each.
                    e(*table.get(k % 8).ok_or(GlError::InvalidEnum)?)
                }
                _ => return Err(GlError::InvalidEnum),
            })
        })();
        self.reply_floats(r)
    }

    pub(crate) fn cmd_get_tex_gen(&mut self, coord: u32, pname: u32) -> Reply {
        let r = (|| {
            let g = &self.state.texture.unit().gen[coord_of(coord)?];
            Ok(match pname {
                GL_TEXTURE_GEN_MODE => vec![g.mode as f32],
                GL_OBJECT_PLANE => g.object_plane.to_vec(),
                GL_EYE_PLANE => g.eye_plane.to_vec(),
                _ => return Err(GlError::InvalidEnum),
            })
        })();
        self.reply_floats(r)
    }

    pub(crate) fn cmd_get_pixel_map(&mut self, map: u32) -> Reply {
        let r = self.state.pixel_maps.get(map).map(<[f32]>::to_vec);
        self.reply_floats(r.ok_or(GlError::InvalidEnum))
    }

    /// Spec 6.1.6: packs the pattern into `dest` under the pack modes (as a 32x32 bitmap).
    pub(crate) fn cmd_get_polygon_stipple(&mut self, mut dest: Vec<u8>) -> Reply {
        let rows = self.state.polygon_stipple.rows;
        if super::stipple::pack(&self.state.pack, &rows, &mut dest).is_none() {
            self.set_error(GlError::InvalidOperation);
        }
        Reply::Bytes(dest)
    }

    pub(crate) fn cmd_get_pointerv(&mut self, pname: u32) -> Reply {
        let k = match pname {
            GL_VERTEX_ARRAY_POINTER => ArrayKind::Vertex,
            GL_NORMAL_ARRAY_POINTER => ArrayKind::Normal,
            GL_COLOR_ARRAY_POINTER => ArrayKind::Color,
            GL_SECONDARY_COLOR_ARRAY_POINTER => ArrayKind::SecondaryColor,
            GL_INDEX_ARRAY_POINTER => ArrayKind::Index,
            GL_FOG_COORD_ARRAY_POINTER => ArrayKind::FogCoord,
            GL_EDGE_FLAG_ARRAY_POINTER => ArrayKind::EdgeFlag,
            GL_TEXTURE_COORD_ARRAY_POINTER => {
                ArrayKind::TexCoord(self.state.arrays.client_active as u8)
            }
            _ => {
                self.set_error(GlError::InvalidEnum);
                return Reply::Pointer(0);
            }
        };
        Reply::Pointer(self.state.arrays.get(k).offset)
    }
}
