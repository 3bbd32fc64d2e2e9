//! The texturing stage of a render-state snapshot (spec 3.8.15): for every texture unit in
//! order whose enabled target (cube map over 3D over 2D over 1D) has a complete texture
//! (3.8.10), a `Sampler` and a copy of the unit's environment. Units without one are
//! disabled ("as if texture mapping were disabled for that texture unit"): their
//! coordinates are not interpolated and they pass the colour on.
//!
//! Built by the context when the snapshot is rebuilt (`Context::texture_stage`), it holds
//! the images through `Arc`s: later image commands copy on write and leave it unchanged,
//! so a deferred draw samples what was bound when it was issued.

use super::complete;
use super::env;
use super::fast::FastTex;
use super::format::Kind;
use super::sample::Sampler;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::locks::read;
use crate::render_state::TextureStage;
use crate::state::texture_unit::TexEnv;
use std::sync::Arc;

/// One sampling unit.
#[derive(Clone, Debug)]
struct Unit {
    index: usize,
    sampler: Sampler,
    env: TexEnv,
}

/// The units that texture, in order.
#[derive(Clone, Debug)]
pub struct TexStage {
    units: Vec<Unit>,
    /// The textured fast kernel's view of a single unit (`fast`).
    fast: Option<FastTex>,
}

impl TextureStage for TexStage {
    fn apply(
        &self,
        color: [f32; 4],
        tex: &[[f32; 4]; MAX_TEXTURE_UNITS],
        ddx: &[[f32; 4]; MAX_TEXTURE_UNITS],
        ddy: &[[f32; 4]; MAX_TEXTURE_UNITS],
    ) -> [f32; 4] {
        let mut cs = [[0.0f32; 4]; MAX_TEXTURE_UNITS];
        for u in &self.units {
            cs[u.index] = u.sampler.sample(tex[u.index], ddx[u.index], ddy[u.index]);
        }
        let mut c = color;
        for u in &self.units {
            c = env::apply(&u.env, u.sampler.base, u.index, color, c, &cs);
        }
        c
    }

    fn fast(&self) -> Option<&FastTex> {
        self.fast.as_ref()
    }
}

fn kind_of_target(t: u32) -> Option<Kind> {
    Kind::of_bind_target(t)
}

impl crate::context::Context {
    /// The texturing stage for the current state and the set of units it samples (bit u:
    /// unit u), or (None, 0) when no unit textures.
    pub(crate) fn texture_stage(&self) -> (Option<Arc<dyn TextureStage>>, u32) {
        let mut units = Vec::new();
        let mut mask = 0;
        for (i, u) in self.state.texture.units.iter().enumerate() {
            let Some(kind) = u.active_target().and_then(kind_of_target) else {
                continue;
            };
            let obj = self.bound_texture(i, kind);
            let obj = read(&obj);
            let Some(levels) = complete::levels(&obj, kind) else {
                continue;
            };
            let dims = match kind {
                Kind::T1D => 1,
                Kind::T2D | Kind::Cube => 2,
                Kind::T3D => 3,
            };
            let cube = kind == Kind::Cube;
            if let Some(sampler) = Sampler::new(levels, dims, cube, &obj.params, u.env.lod_bias) {
                units.push(Unit {
                    index: i,
                    sampler,
                    env: u.env.clone(),
                });
                mask |= 1 << i;
            }
        }
        if units.is_empty() {
            return (None, 0);
        }
        let fast = match units.as_slice() {
            [u] => FastTex::new(u.index, &u.sampler, &u.env),
            _ => None,
        };
        (Some(Arc::new(TexStage { units, fast })), mask)
    }
}
