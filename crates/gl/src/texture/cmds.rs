//! The `texture` commands: entry points called by `Context::dispatch`.

use crate::context::Context;
#[allow(unused_imports)]
use crate::types::*;

impl Context {
    pub(crate) fn cmd_tex_parameter(&mut self, target: u32, pname: u32, params: Params) {
        let _ = (target, pname, params);
        // TODO(owner: texture)
    }
    pub(crate) fn cmd_tex_image(
        &mut self,
        target: u32,
        level: i32,
        internalformat: i32,
        w: i32,
        h: i32,
        d: i32,
        border: i32,
        format: u32,
        ty: u32,
        data: Option<Vec<u8>>,
    ) {
        let _ = (
            target,
            level,
            internalformat,
            w,
            h,
            d,
            border,
            format,
            ty,
            data,
        );
        // TODO(owner: texture)
    }
    pub(crate) fn cmd_tex_sub_image(
        &mut self,
        target: u32,
        level: i32,
        x: i32,
        y: i32,
        z: i32,
        w: i32,
        h: i32,
        d: i32,
        format: u32,
        ty: u32,
        data: Option<Vec<u8>>,
    ) {
        let _ = (target, level, x, y, z, w, h, d, format, ty, data);
        // TODO(owner: texture)
    }
    pub(crate) fn cmd_copy_tex_image(
        &mut self,
        target: u32,
        level: i32,
        internalformat: u32,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        border: i32,
    ) {
        let _ = (target, level, internalformat, x, y, w, h, border);
        // TODO(owner: texture)
    }
    pub(crate) fn cmd_copy_tex_sub_image(
        &mut self,
        target: u32,
        level: i32,
        xoff: i32,
        yoff: i32,
        zoff: i32,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
    ) {
        let _ = (target, level, xoff, yoff, zoff, x, y, w, h);
        // TODO(owner: texture)
    }
    pub(crate) fn cmd_compressed_tex_image(
        &mut self,
        target: u32,
        level: i32,
        internalformat: u32,
        w: i32,
        h: i32,
        d: i32,
        border: i32,
        data: Vec<u8>,
    ) {
        let _ = (target, level, internalformat, w, h, d, border, data);
        // TODO(owner: texture)
    }
    pub(crate) fn cmd_compressed_tex_sub_image(
        &mut self,
        target: u32,
        level: i32,
        x: i32,
        y: i32,
        z: i32,
        w: i32,
        h: i32,
        d: i32,
        format: u32,
        data: Vec<u8>,
    ) {
        let _ = (target, level, x, y, z, w, h, d, format, data);
        // TODO(owner: texture)
    }
    pub(crate) fn cmd_bind_texture(&mut self, target: u32, texture: u32) {
        let _ = (target, texture);
        // TODO(owner: texture)
    }
    pub(crate) fn cmd_gen_textures(&mut self, n: i32) -> Reply {
        let _ = (n,);
        // TODO(owner: texture)
        Reply::None
    }
    pub(crate) fn cmd_delete_textures(&mut self, textures: Vec<u32>) {
        let _ = (textures,);
        // TODO(owner: texture)
    }
    pub(crate) fn cmd_is_texture(&mut self, texture: u32) -> Reply {
        let _ = (texture,);
        // TODO(owner: texture)
        Reply::None
    }
    pub(crate) fn cmd_are_textures_resident(&mut self, textures: Vec<u32>) -> Reply {
        let _ = (textures,);
        // TODO(owner: texture)
        Reply::None
    }
    pub(crate) fn cmd_prioritize_textures(&mut self, textures: Vec<u32>, priorities: Vec<f32>) {
        let _ = (textures, priorities);
        // TODO(owner: texture)
    }
    pub(crate) fn cmd_get_tex_parameter(&mut self, target: u32, pname: u32) -> Reply {
        let _ = (target, pname);
        // TODO(owner: texture)
        Reply::None
    }
    pub(crate) fn cmd_get_tex_level_parameter(
        &mut self,
        target: u32,
        level: i32,
        pname: u32,
    ) -> Reply {
        let _ = (target, level, pname);
        // TODO(owner: texture)
        Reply::None
    }
    pub(crate) fn cmd_get_tex_image(
        &mut self,
        target: u32,
        level: i32,
        format: u32,
        ty: u32,
        dest: Vec<u8>,
    ) -> Reply {
        let _ = (target, level, format, ty, dest);
        // TODO(owner: texture)
        Reply::None
    }
    pub(crate) fn cmd_get_compressed_tex_image(&mut self, target: u32, level: i32) -> Reply {
        let _ = (target, level);
        // TODO(owner: texture)
        Reply::None
    }
}
