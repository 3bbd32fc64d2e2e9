//! What the C ABI asks of the server before it builds a command: how many bytes of client
//! memory a command will read, and where the enabled client-side arrays are. Pure queries.

use crate::context::Context;
use crate::types::ArrayKind;

/// Layout of one enabled vertex array that lives in client memory (no buffer object bound).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientArrayInfo {
    pub kind: ArrayKind,
    /// The address the application gave to gl*Pointer.
    pub ptr: usize,
    /// Bytes between consecutive elements (the effective stride).
    pub stride: usize,
    /// Bytes of one element (size * sizeof(type)).
    pub element_size: usize,
}

impl Context {
    /// The enabled client-side arrays that draw calls must copy from client memory.
    /// (owner: state)
    /// Arrays sourced from a buffer object (buffer binding non-zero) are read by the server.
    pub fn client_arrays(&self) -> Vec<ClientArrayInfo> {
        let arrays = &self.state.arrays;
        crate::state::ArrayState::kinds()
            .filter_map(|kind| {
                let a = arrays.get(kind);
                (a.enabled && a.buffer == 0).then(|| ClientArrayInfo {
                    kind,
                    ptr: a.ptr,
                    stride: a.effective_stride(),
                    element_size: a.element_size(),
                })
            })
            .collect()
    }

    /// Bytes of client memory that an image of w*h*d pixels of `format`/`ty` occupies under the
    /// current unpack state (spec 3.6.4), or None when format/type are invalid or a size is
    /// negative (the command then reports the error). Bitmaps use format GL_COLOR_INDEX, type
    /// GL_BITMAP. This is the 1D/2D layout: `d` images of `h` rows follow each other and
    /// UNPACK_SKIP_IMAGES / UNPACK_IMAGE_HEIGHT do not apply; glTexImage3D and
    /// glTexSubImage3D must use [`Context::unpack_image_size_3d`]. (owner: pixel)
    pub fn unpack_image_size(&self, w: i32, h: i32, d: i32, format: u32, ty: u32) -> Option<usize> {
        crate::pixel::store::image_size(&self.state.unpack, w, h, d, format, ty, false)
    }

    /// As [`Context::unpack_image_size`] for 3D images (glTexImage3D, glTexSubImage3D):
    /// UNPACK_SKIP_IMAGES and UNPACK_IMAGE_HEIGHT apply (spec 3.8.1). (owner: pixel)
    pub fn unpack_image_size_3d(
        &self,
        w: i32,
        h: i32,
        d: i32,
        format: u32,
        ty: u32,
    ) -> Option<usize> {
        crate::pixel::store::image_size(&self.state.unpack, w, h, d, format, ty, true)
    }

    /// Bytes of client memory that glReadPixels/glGetTexImage/glGetPolygonStipple write for
    /// w*h*d pixels under the current pack state, or None when format/type are invalid. The C
    /// ABI copies that much of the destination into the command's `dest` (so bytes the pack
    /// state skips keep their values), the server writes the pixels into it and returns it as
    /// `Reply::Bytes`, and the C ABI copies it back. 1D/2D layout as `unpack_image_size`;
    /// glGetTexImage of a GL_TEXTURE_3D must use [`Context::pack_image_size_3d`] (the C ABI
    /// asks glGetTexLevelParameter for w/h/d). (owner: pixel)
    pub fn pack_image_size(&self, w: i32, h: i32, d: i32, format: u32, ty: u32) -> Option<usize> {
        crate::pixel::store::image_size(&self.state.pack, w, h, d, format, ty, false)
    }

    /// As [`Context::pack_image_size`] for 3D images (PACK_SKIP_IMAGES, PACK_IMAGE_HEIGHT).
    /// (owner: pixel)
    pub fn pack_image_size_3d(
        &self,
        w: i32,
        h: i32,
        d: i32,
        format: u32,
        ty: u32,
    ) -> Option<usize> {
        crate::pixel::store::image_size(&self.state.pack, w, h, d, format, ty, true)
    }
}
