//! Texture objects and images as state (spec 3.8.1-3.8.12, 6.1.4). Owner: pixel.
//!
//! `Textures` holds the texture objects: the named ones belong to the context's share group
//! (`crate::share`), the default objects (name 0) of each target and the proxy state to the
//! context. Bindings per unit are `State::texture` fields (owner: state).
//!
//! Sampling (spec 3.8.6-3.8.15) happens on the tile workers, after the draw that binned a
//! primitive returned: `stage::TexStage` snapshots the images (shared `Arc`s, copied on write
//! by later image commands) and parameters of every enabled, complete unit, so changing or
//! deleting a texture after a draw cannot change what that draw samples.

mod cmds;
pub mod complete;
pub mod env;
pub mod fast;
pub mod format;
pub mod image;
mod mipmap;
pub mod params;
pub mod sample;
#[cfg(test)]
mod sample_tests;
pub mod stage;
#[cfg(test)]
pub(crate) mod tests;

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, RwLock};

pub use format::{BaseFormat, Dims, ImageTarget, Kind};
pub use image::{TexImage, Texels};
pub use params::TexParams;

use crate::locks::{lock, read, write};
use crate::objects::Names;

/// Counts changes to any texture object of any context (images, parameters). A context's
/// render-state snapshot records the count it was built at and is rebuilt when it moved: a
/// context sharing textures sees another context's changes without a state change of its
/// own (GLX 1.4 section 2.5). A process-wide counter, so changes in unrelated share groups
/// only cost a rebuild of the snapshot.
static GENERATION: AtomicU64 = AtomicU64::new(0);

/// Records that some texture object changed.
pub(crate) fn bump_generation() {
    GENERATION.fetch_add(1, Ordering::Release);
}

/// The current change count (see `GENERATION`).
pub(crate) fn generation() -> u64 {
    GENERATION.load(Ordering::Acquire)
}

/// One texture object: its target (fixed at first bind), parameters and images, per face
/// (6 for cube maps) and level. Images are shared with the render-state snapshots that sample
/// them and copied on write (`image_mut`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TextureObject {
    /// The kind it was first bound as (None until then).
    pub kind: Option<Kind>,
    pub params: TexParams,
    pub faces: Vec<Vec<Option<Arc<TexImage>>>>,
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
        self.faces.get(face)?.get(level)?.as_deref()
    }

    /// The shared image of `face`/`level` (what a sampler snapshot holds).
    pub fn image_arc(&self, face: usize, level: usize) -> Option<&Arc<TexImage>> {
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
        levels[level] = img.map(Arc::new);
        bump_generation();
    }

    /// The image of `face`/`level` for changing its texels: copied first if a snapshot still
    /// samples it.
    pub(crate) fn image_mut(&mut self, face: usize, level: usize) -> Option<&mut TexImage> {
        bump_generation();
        self.faces
            .get_mut(face)?
            .get_mut(level)?
            .as_mut()
            .map(Arc::make_mut)
    }
}

/// A texture object as contexts hold it: shared by every context of a share group that binds
/// it, locked for each access (see `crate::share` for the lock order).
pub type TexRef = Arc<RwLock<TextureObject>>;

/// The parameters of the textures bound on every unit, as glPushAttrib(GL_TEXTURE_BIT) saves
/// them (spec 6.1.14: "texture object parameters of bound textures"): unit, kind, name,
/// parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct SavedTexParams(Vec<(usize, Kind, u32, TexParams)>);

/// The named texture objects of a share group and the names in use (GLX 1.4 section 2.5).
#[derive(Debug, Default)]
pub struct TextureStore {
    pub(crate) names: Names,
    pub(crate) objects: HashMap<u32, TexRef>,
}

/// A context's texture objects: the shared named ones, and its own default (name 0) and
/// proxy objects (glXCreateContext shares "all ... texture objects except texture objects
/// named 0").
///
/// Deletion (spec 3.8.12, GLX 1.4 section 2.5): glDeleteTextures frees the name at once and
/// reverts the deleting context's bindings to 0; "a texture object will not be deleted until
/// it is no longer bound to any rendering context", so every context keeps the objects it has
/// bound in `held`, and another context that had the deleted texture bound goes on using (and
/// querying) that object through its binding until it binds something else.
#[derive(Debug)]
pub struct Textures {
    pub(crate) store: Arc<Mutex<TextureStore>>,
    /// The default textures (name 0) of 1D, 2D, 3D, cube map.
    pub(crate) defaults: [TexRef; 4],
    /// Proxy state of each kind (images without texels).
    pub(crate) proxies: [TexRef; 4],
    /// The named object bound on each (unit, kind), at `unit * 4 + kind`, with its name: what
    /// that binding uses as long as the binding still names it.
    held: Vec<Option<(u32, TexRef)>>,
    /// `generation()` when the current render-state snapshot's texture stage was built.
    pub(crate) stage_generation: u64,
}

impl Default for Textures {
    fn default() -> Self {
        Textures::sharing(Arc::default())
    }
}

fn objects_of_each_kind() -> [TexRef; 4] {
    [Kind::T1D, Kind::T2D, Kind::T3D, Kind::Cube]
        .map(|k| Arc::new(RwLock::new(TextureObject::of_kind(k))))
}

impl Textures {
    /// The texture state of a context in the group that owns `store`.
    pub(crate) fn sharing(store: Arc<Mutex<TextureStore>>) -> Textures {
        Textures {
            store,
            defaults: objects_of_each_kind(),
            proxies: objects_of_each_kind(),
            held: Vec::new(),
            stage_generation: 0,
        }
    }

    /// The named object `name` of the share group (the lock is released on return).
    pub(crate) fn named(&self, name: u32) -> Option<TexRef> {
        lock(&self.store).objects.get(&name).cloned()
    }

    /// The object that binding `name` on (unit, kind) means (0: the default), if it exists.
    pub(crate) fn resolve(&self, unit: usize, kind: Kind, name: u32) -> Option<TexRef> {
        if name == 0 {
            return Some(self.defaults[kind as usize].clone());
        }
        match self.held.get(unit * 4 + kind as usize) {
            Some(Some((n, obj))) if *n == name => Some(obj.clone()),
            _ => self.named(name),
        }
    }

    /// Records what glBindTexture bound on (unit, kind).
    pub(crate) fn hold(&mut self, unit: usize, kind: Kind, bound: Option<(u32, TexRef)>) {
        let slot = unit * 4 + kind as usize;
        if self.held.len() <= slot {
            self.held.resize(slot + 1, None);
        }
        self.held[slot] = bound;
    }

    /// Whether this context holds an object named `name` on some binding.
    pub(crate) fn holds(&self, name: u32) -> bool {
        self.held.iter().flatten().any(|(n, _)| *n == name)
    }

    /// Drops the bindings' hold on objects named `name` (after glDeleteTextures).
    pub(crate) fn release_held(&mut self, name: u32) {
        for slot in self.held.iter_mut() {
            if slot.as_ref().is_some_and(|(n, _)| *n == name) {
                *slot = None;
            }
        }
    }

    /// Saves the parameters of the objects bound on every unit for glPushAttrib
    /// (GL_TEXTURE_BIT). Called by the state owner with `State::texture`.
    pub fn save_bound_params(&self, units: &crate::state::TextureState) -> SavedTexParams {
        let mut v = Vec::new();
        for (i, u) in units.units.iter().enumerate() {
            for kind in [Kind::T1D, Kind::T2D, Kind::T3D, Kind::Cube] {
                let name = u.binding(kind.target()).unwrap_or(0);
                if let Some(o) = self.resolve(i, kind, name) {
                    v.push((i, kind, name, read(&o).params.clone()));
                }
            }
        }
        SavedTexParams(v)
    }

    /// Restores what `save_bound_params` saved into the objects that still exist
    /// (glPopAttrib; glXCopyContext, where the names are looked up in this context's group).
    pub fn restore_bound_params(&mut self, saved: &SavedTexParams) {
        for (unit, kind, name, params) in &saved.0 {
            if let Some(o) = self.resolve(*unit, *kind, *name) {
                write(&o).params = params.clone();
                bump_generation();
            }
        }
    }
}
