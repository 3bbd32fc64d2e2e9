//! glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib (spec 6.1.14, the
//! "Attribute" column of tables 6.5-6.32).
//!
//! A server push saves a copy of the whole state (without the attribute stacks) and the
//! mask; a pop copies back the group structs the mask names, so a group is always restored
//! as a unit. GL_ENABLE_BIT restores every capability flag (they live in several groups).
//!
//! Two groups are kept by other modules and saved through their accessors: GL_LIST_BIT (the
//! list base, `crate::lists::Lists`) and the texture-object parameters that GL_TEXTURE_BIT
//! saves for the textures bound on every unit (`crate::texture::Textures`).

use super::enable::{cap_mut, cap_ref, global_caps};
use super::State;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::limits::{MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH};
use crate::pixel::PixelStoreModes;

/// One glPushAttrib: the mask and the state at the time of the push.
#[derive(Clone, Debug)]
pub struct AttribFrame {
    pub mask: u32,
    pub saved: Box<State>,
    /// GL_LIST_BASE at the push.
    pub list_base: u32,
    /// With GL_TEXTURE_BIT: the parameters of the bound texture objects.
    pub tex_params: Option<crate::texture::SavedTexParams>,
}

/// One glPushClientAttrib.
#[derive(Clone, Debug)]
pub struct ClientAttribFrame {
    pub mask: u32,
    pub pack: PixelStoreModes,
    pub unpack: PixelStoreModes,
    pub arrays: super::ArrayState,
}

/// Copies the groups of `mask` from `saved` into `s` (spec 6.1.14).
fn restore(s: &mut State, saved: State, mask: u32) {
    let has = |bit: u32| mask & bit != 0;
    if has(GL_ENABLE_BIT) {
        for cap in global_caps() {
            if let (Some(dst), Some(&v)) = (cap_mut(s, cap), cap_ref(&saved, cap)) {
                *dst = v;
            }
        }
        for (u, o) in s.texture.units.iter_mut().zip(saved.texture.units.iter()) {
            u.enabled_1d = o.enabled_1d;
            u.enabled_2d = o.enabled_2d;
            u.enabled_3d = o.enabled_3d;
            u.enabled_cube = o.enabled_cube;
            for (g, og) in u.gen.iter_mut().zip(o.gen.iter()) {
                g.enabled = og.enabled;
            }
        }
    }
    // Each group the mask names, as a unit: its fields moved out of `saved`.
    macro_rules! groups {
        ($($bit:ident => $($field:ident),+;)*) => {
            let State { $($($field,)+)* .. } = saved;
            $(if has($bit) {
                $(s.$field = $field;)+
            })*
        };
    }
    groups! {
        GL_CURRENT_BIT => current;
        GL_POINT_BIT => point;
        GL_LINE_BIT => line;
        GL_POLYGON_BIT => polygon;
        GL_POLYGON_STIPPLE_BIT => polygon_stipple;
        GL_MULTISAMPLE_BIT => multisample;
        GL_LIGHTING_BIT => lighting;
        GL_FOG_BIT => fog;
        GL_HINT_BIT => hint;
        GL_PIXEL_MODE_BIT => pixel_mode, pixel_transfer, pixel_maps;
        GL_EVAL_BIT => eval;
        GL_COLOR_BUFFER_BIT => color_ops, color_buffer;
        GL_DEPTH_BUFFER_BIT => depth;
        GL_STENCIL_BUFFER_BIT => stencil;
        GL_ACCUM_BUFFER_BIT => accum;
        GL_SCISSOR_BIT => scissor;
        GL_VIEWPORT_BIT => viewport;
        GL_TRANSFORM_BIT => transform;
        GL_TEXTURE_BIT => texture;
    }
}

impl Context {
    pub(crate) fn cmd_push_attrib(&mut self, mask: u32) {
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return self.set_error(GlError::StackOverflow);
        }
        let saved = Box::new(self.state.clone());
        let frame = self.attrib_frame(mask, saved);
        self.attrib_stack.push(frame);
    }

    /// What glPushAttrib(mask) saves, given `saved`, a copy of the state (also the source of glXCopyContext, `Context::copy_state_from`).
    pub(crate) fn attrib_frame(&self, mask: u32, saved: Box<State>) -> AttribFrame {
        let tex_params = (mask & GL_TEXTURE_BIT != 0)
            .then(|| self.textures.save_bound_params(&self.state.texture));
        AttribFrame {
            mask,
            saved,
            list_base: self.lists.list_base(),
            tex_params,
        }
    }

    pub(crate) fn cmd_pop_attrib(&mut self) {
        let Some(f) = self.attrib_stack.pop() else {
            return self.set_error(GlError::StackUnderflow);
        };
        self.apply_attrib_frame(f);
    }

    /// What glPopAttrib does with the frame it pops (and glXCopyContext with the source's).
    pub(crate) fn apply_attrib_frame(&mut self, f: AttribFrame) {
        restore(&mut self.state, *f.saved, f.mask);
        if let Some(p) = &f.tex_params {
            self.textures.restore_bound_params(p);
        }
        if f.mask & GL_LIST_BIT != 0 {
            self.cmd_list_base(f.list_base);
        }
    }

    pub(crate) fn cmd_push_client_attrib(&mut self, mask: u32) {
        let s = &self.state;
        if self.client_attrib_stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            return self.set_error(GlError::StackOverflow);
        }
        let frame = ClientAttribFrame {
            mask,
            pack: s.pack,
            unpack: s.unpack,
            arrays: s.arrays.clone(),
        };
        self.client_attrib_stack.push(frame);
    }

    pub(crate) fn cmd_pop_client_attrib(&mut self) {
        let Some(f) = self.client_attrib_stack.pop() else {
            return self.set_error(GlError::StackUnderflow);
        };
        let s = &mut self.state;
        if f.mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
            s.pack = f.pack;
            s.unpack = f.unpack;
        }
        if f.mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
            s.arrays = f.arrays;
        }
    }
}
