//! Per-texture-unit state (spec 3.8.15-3.8.16, 2.11.4; tables 6.15, 6.18): target enables,
//! texture object bindings, the texture environment (incl. GL_COMBINE of 1.3), the LOD bias of
//! 1.4 and texture coordinate generation. With GL_ACTIVE_TEXTURE this is GL_TEXTURE_BIT.
//! The per-object parameters and images belong to `crate::texture::Textures`; the texture
//! matrix stacks are in `transform::Matrices` (they are not pushed by GL_TEXTURE_BIT).

use super::initial::with_initial_values;
use crate::enums::*;
use crate::limits::MAX_TEXTURE_UNITS;

/// Texture environment of one unit (table 6.18, spec 3.8.13).
#[derive(Clone, Debug, PartialEq)]
pub struct TexEnv {
    /// GL_TEXTURE_ENV_MODE: GL_MODULATE.
    pub mode: u32,
    /// GL_TEXTURE_ENV_COLOR: 0,0,0,0 (clamped to [0,1]).
    pub color: [f32; 4],
    /// GL_COMBINE_RGB: GL_MODULATE.
    pub combine_rgb: u32,
    /// GL_COMBINE_ALPHA: GL_MODULATE.
    pub combine_alpha: u32,
    /// GL_SOURCE0/1/2_RGB: GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT.
    pub src_rgb: [u32; 3],
    /// GL_SOURCE0/1/2_ALPHA: GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT.
    pub src_alpha: [u32; 3],
    /// GL_OPERAND0/1/2_RGB: GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA.
    pub operand_rgb: [u32; 3],
    /// GL_OPERAND0/1/2_ALPHA: GL_SRC_ALPHA each.
    pub operand_alpha: [u32; 3],
    /// GL_RGB_SCALE: 1 (1, 2 or 4).
    pub rgb_scale: f32,
    /// GL_ALPHA_SCALE: 1 (1, 2 or 4).
    pub alpha_scale: f32,
    /// GL_TEXTURE_LOD_BIAS of the GL_TEXTURE_FILTER_CONTROL environment: 0.
    pub lod_bias: f32,
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: GL_MODULATE,
            color: [0.0; 4],
            combine_rgb: GL_MODULATE,
            combine_alpha: GL_MODULATE,
            src_rgb: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            src_alpha: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            operand_rgb: [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            operand_alpha: [GL_SRC_ALPHA; 3],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
            lod_bias: 0.0,
        }
    }
}

/// Texture coordinate generation for one coordinate (s, t, r or q) of one unit (table 6.18).
#[derive(Clone, Debug, PartialEq)]
pub struct TexGen {
    /// GL_TEXTURE_GEN_x enable: false.
    pub enabled: bool,
    /// GL_TEXTURE_GEN_MODE: GL_EYE_LINEAR.
    pub mode: u32,
    /// GL_OBJECT_PLANE: (1,0,0,0) for s, (0,1,0,0) for t, 0 for r and q.
    pub object_plane: [f32; 4],
    /// GL_EYE_PLANE (stored transformed by the inverse modelview at glTexGen): as object plane.
    pub eye_plane: [f32; 4],
}

impl TexGen {
    fn initial(coord: usize) -> Self {
        let mut plane = [0.0; 4];
        if coord < 2 {
            plane[coord] = 1.0;
        }
        TexGen {
            enabled: false,
            mode: GL_EYE_LINEAR,
            object_plane: plane,
            eye_plane: plane,
        }
    }
}

with_initial_values! {
    /// One texture unit (table 6.15, 6.18).
    #[derive(Clone, Debug, PartialEq)]
    pub struct TextureUnit {
        /// GL_TEXTURE_1D enable: false.
        pub enabled_1d: bool = false,
        /// GL_TEXTURE_2D enable: false.
        pub enabled_2d: bool = false,
        /// GL_TEXTURE_3D enable: false.
        pub enabled_3d: bool = false,
        /// GL_TEXTURE_CUBE_MAP enable: false.
        pub enabled_cube: bool = false,
        /// GL_TEXTURE_BINDING_1D: 0.
        pub binding_1d: u32 = 0,
        /// GL_TEXTURE_BINDING_2D: 0.
        pub binding_2d: u32 = 0,
        /// GL_TEXTURE_BINDING_3D: 0.
        pub binding_3d: u32 = 0,
        /// GL_TEXTURE_BINDING_CUBE_MAP: 0.
        pub binding_cube: u32 = 0,
        pub env: TexEnv = TexEnv::default(),
        /// Generation for s, t, r, q.
        pub gen: [TexGen; 4] = std::array::from_fn(TexGen::initial),
    }
}

impl TextureUnit {
    /// The binding for a texture target (GL_TEXTURE_1D/2D/3D/CUBE_MAP), if valid.
    pub fn binding(&self, target: u32) -> Option<u32> {
        match target {
            GL_TEXTURE_1D => Some(self.binding_1d),
            GL_TEXTURE_2D => Some(self.binding_2d),
            GL_TEXTURE_3D => Some(self.binding_3d),
            GL_TEXTURE_CUBE_MAP => Some(self.binding_cube),
            _ => None,
        }
    }
    /// Mutable binding for a texture target (what glBindTexture sets), if valid.
    pub fn binding_mut(&mut self, target: u32) -> Option<&mut u32> {
        match target {
            GL_TEXTURE_1D => Some(&mut self.binding_1d),
            GL_TEXTURE_2D => Some(&mut self.binding_2d),
            GL_TEXTURE_3D => Some(&mut self.binding_3d),
            GL_TEXTURE_CUBE_MAP => Some(&mut self.binding_cube),
            _ => None,
        }
    }
    /// The target whose texture is used (spec 3.8.15: cube map over 3D over 2D over 1D), or
    /// None when texturing is disabled on this unit.
    pub fn active_target(&self) -> Option<u32> {
        if self.enabled_cube {
            Some(GL_TEXTURE_CUBE_MAP)
        } else if self.enabled_3d {
            Some(GL_TEXTURE_3D)
        } else if self.enabled_2d {
            Some(GL_TEXTURE_2D)
        } else if self.enabled_1d {
            Some(GL_TEXTURE_1D)
        } else {
            None
        }
    }
}

/// GL_TEXTURE_BIT's unit state: GL_ACTIVE_TEXTURE and every unit.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureState {
    /// GL_ACTIVE_TEXTURE as a 0-based unit index (GL_TEXTURE0 + active is the enum): 0.
    pub active: usize,
    pub units: [TextureUnit; MAX_TEXTURE_UNITS],
}

impl Default for TextureState {
    fn default() -> Self {
        TextureState {
            active: 0,
            units: std::array::from_fn(|_| TextureUnit::default()),
        }
    }
}

impl TextureState {
    /// The active texture unit (the one glTexEnv, glBindTexture, ... address).
    pub fn unit(&self) -> &TextureUnit {
        &self.units[self.active]
    }
    pub fn unit_mut(&mut self) -> &mut TextureUnit {
        &mut self.units[self.active]
    }
}
