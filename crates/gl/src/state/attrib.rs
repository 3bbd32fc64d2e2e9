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
use super::{State, MAX_ATTRIB_STACK_DEPTH, MAX_CLIENT_ATTRIB_STACK_DEPTH};
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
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
    let State {
        current,
        transform,
        viewport,
        lighting,
        point,
        line,
        polygon,
        polygon_stipple,
        multisample,
        scissor,
        stencil,
        depth,
        color_ops,
        color_buffer,
        accum,
        fog,
        hint,
        pixel_mode,
        pixel_transfer,
        pixel_maps,
        texture,
        eval,
        ..
    } = saved;
    if has(GL_CURRENT_BIT) {
        s.current = current;
    }
    if has(GL_POINT_BIT) {
        s.point = point;
    }
    if has(GL_LINE_BIT) {
        s.line = line;
    }
    if has(GL_POLYGON_BIT) {
        s.polygon = polygon;
    }
    if has(GL_POLYGON_STIPPLE_BIT) {
        s.polygon_stipple = polygon_stipple;
    }
    if has(GL_MULTISAMPLE_BIT) {
        s.multisample = multisample;
    }
    if has(GL_LIGHTING_BIT) {
        s.lighting = lighting;
    }
    if has(GL_FOG_BIT) {
        s.fog = fog;
    }
    if has(GL_HINT_BIT) {
        s.hint = hint;
    }
    if has(GL_PIXEL_MODE_BIT) {
        s.pixel_mode = pixel_mode;
        s.pixel_transfer = pixel_transfer;
        s.pixel_maps = pixel_maps;
    }
    if has(GL_EVAL_BIT) {
        s.eval = eval;
    }
    if has(GL_COLOR_BUFFER_BIT) {
        s.color_ops = color_ops;
        s.color_buffer = color_buffer;
    }
    if has(GL_DEPTH_BUFFER_BIT) {
        s.depth = depth;
    }
    if has(GL_STENCIL_BUFFER_BIT) {
        s.stencil = stencil;
    }
    if has(GL_ACCUM_BUFFER_BIT) {
        s.accum = accum;
    }
    if has(GL_SCISSOR_BIT) {
        s.scissor = scissor;
    }
    if has(GL_VIEWPORT_BIT) {
        s.viewport = viewport;
    }
    if has(GL_TRANSFORM_BIT) {
        s.transform = transform;
    }
    if has(GL_TEXTURE_BIT) {
        s.texture = texture;
    }
}

impl Context {
    pub(crate) fn cmd_push_attrib(&mut self, mask: u32) {
        let s = &mut self.state;
        if s.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return self.set_error(GlError::StackOverflow);
        }
        let stack = std::mem::take(&mut s.attrib_stack);
        let client = std::mem::take(&mut s.client_attrib_stack);
        let saved = Box::new(s.clone());
        s.attrib_stack = stack;
        s.client_attrib_stack = client;
        let frame = self.attrib_frame(mask, saved);
        self.state.attrib_stack.push(frame);
    }

    /// What glPushAttrib(mask) saves, given `saved`, a copy of the state without the
    /// attribute stacks (also the source of glXCopyContext, `Context::copy_state_from`).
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
        let Some(f) = self.state.attrib_stack.pop() else {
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
        let s = &mut self.state;
        if s.client_attrib_stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            return self.set_error(GlError::StackOverflow);
        }
        let frame = ClientAttribFrame {
            mask,
            pack: s.pack,
            unpack: s.unpack,
            arrays: s.arrays.clone(),
        };
        s.client_attrib_stack.push(frame);
    }

    pub(crate) fn cmd_pop_client_attrib(&mut self) {
        let Some(f) = self.state.client_attrib_stack.pop() else {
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
