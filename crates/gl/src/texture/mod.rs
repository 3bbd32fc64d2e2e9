//! Texture objects and images as state (spec 3.8.1-3.8.12, 6.1.4). Owner: pixel.
//!
//! `Textures` owns every texture object, the default objects (name 0) of each target and the
//! proxy state. Bindings per unit are `State::texture` fields (owner: state). Sampling comes
//! later; it reads images through `Context::bound_texture` and `TexImage`'s texel accessors.

mod cmds;
pub mod format;
pub mod image;
mod mipmap;
pub mod params;
#[cfg(test)]
mod tests;

use std::collections::HashMap;

pub use format::{BaseFormat, Dims, ImageTarget, Kind};
pub use image::{TexImage, Texels};
pub use params::TexParams;

use crate::objects::Names;

/// One texture object: its target (fixed at first bind), parameters and images, per face
/// (6 for cube maps) and level.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TextureObject {
    /// The kind it was first bound as (None until then).
    pub kind: Option<Kind>,
    pub params: TexParams,
    pub faces: Vec<Vec<Option<TexImage>>>,
}

impl TextureObject {
    fn of_kind(kind: Kind) -> TextureObject {
        TextureObject {
            kind: Some(kind),
            ..Default::default()
        }
    }

    /// The image of `face`/`level`, if one was specified.
    pub fn image(&self, face: usize, level: usize) -> Option<&TexImage> {
        self.faces.get(face)?.get(level)?.as_ref()
    }

    pub(crate) fn set_image(&mut self, face: usize, level: usize, img: Option<TexImage>) {
        if self.faces.len() <= face {
            self.faces.resize_with(face + 1, Vec::new);
        }
        let levels = &mut self.faces[face];
        if levels.len() <= level {
            levels.resize_with(level + 1, || None);
        }
        levels[level] = img;
    }

    pub(crate) fn image_mut(&mut self, face: usize, level: usize) -> Option<&mut TexImage> {
        self.faces.get_mut(face)?.get_mut(level)?.as_mut()
    }
}

/// The parameters of the textures bound on every unit, as glPushAttrib(GL_TEXTURE_BIT) saves
/// them (spec 6.1.14: "texture object parameters of bound textures").
#[derive(Clone, Debug, PartialEq)]
pub struct SavedTexParams(Vec<(Kind, u32, TexParams)>);

#[derive(Debug)]
pub struct Textures {
    pub(crate) names: Names,
    pub(crate) objects: HashMap<u32, TextureObject>,
    /// The default textures (name 0) of 1D, 2D, 3D, cube map.
    pub(crate) defaults: [TextureObject; 4],
    /// Proxy state of each kind (images without texels).
    pub(crate) proxies: [TextureObject; 4],
}

impl Default for Textures {
    fn default() -> Self {
        let of = [Kind::T1D, Kind::T2D, Kind::T3D, Kind::Cube].map(TextureObject::of_kind);
        Textures {
            names: Names::default(),
            objects: HashMap::new(),
            defaults: of.clone(),
            proxies: of,
        }
    }
}

impl Textures {
    /// The object named `name` of `kind` (0: the default), if it exists.
    pub(crate) fn object(&self, kind: Kind, name: u32) -> Option<&TextureObject> {
        if name == 0 {
            Some(&self.defaults[kind as usize])
        } else {
            self.objects.get(&name)
        }
    }

    pub(crate) fn object_mut(&mut self, kind: Kind, name: u32) -> Option<&mut TextureObject> {
        if name == 0 {
            Some(&mut self.defaults[kind as usize])
        } else {
            self.objects.get_mut(&name)
        }
    }

    /// Saves the parameters of the objects bound on every unit for glPushAttrib
    /// (GL_TEXTURE_BIT). Called by the state owner with `State::texture`.
    pub fn save_bound_params(&self, units: &crate::state::TextureState) -> SavedTexParams {
        let mut v = Vec::new();
        for u in &units.units {
            for kind in [Kind::T1D, Kind::T2D, Kind::T3D, Kind::Cube] {
                let name = u.binding(kind.target()).unwrap_or(0);
                if let Some(o) = self.object(kind, name) {
                    v.push((kind, name, o.params.clone()));
                }
            }
        }
        SavedTexParams(v)
    }

    /// Restores what `save_bound_params` saved into the objects that still exist
    /// (glPopAttrib).
    pub fn restore_bound_params(&mut self, saved: &SavedTexParams) {
        for (kind, name, params) in &saved.0 {
            if let Some(o) = self.object_mut(*kind, *name) {
                o.params = params.clone();
            }
        }
    }
}

impl crate::context::Context {
    /// The texture object bound to `kind` on texture unit `unit` (the default object when 0
    /// is bound) — what a sampler reads.
    #[allow(dead_code)] // read by the sampler (later milestone) and tests
    pub(crate) fn bound_texture(&self, unit: usize, kind: Kind) -> &TextureObject {
        let name = self
            .state
            .texture
            .units
            .get(unit)
            .and_then(|u| u.binding(kind.target()))
            .unwrap_or(0);
        self.textures
            .object(kind, name)
            .unwrap_or(&self.textures.defaults[kind as usize])
    }
}
