//! What the C ABI asks of the server before it builds a command: how many bytes of client
//! memory a command will read, and where the enabled client-side arrays are. Pure queries.

use crate::context::Context;
use crate::types::{ArrayBlock, ArrayKind, Bytes, ClientArrays, Pixels};

/// Layout of one enabled vertex array that lives in client memory (no buffer object bound).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientArrayInfo {
    pub kind: ArrayKind,
    /// Offset of the array in the client block its pointer command named (0, or the offset
    /// glInterleavedArrays gave it): the C ABI adds the block's address, which it keeps.
    pub offset: u64,
    /// GL_*_ARRAY_SIZE and GL_*_ARRAY_TYPE (the copied block's layout).
    pub size: i32,
    pub ty: u32,
    /// Bytes between consecutive elements (the effective stride).
    pub stride: usize,
    /// Bytes of one element (size * sizeof(type)).
    pub element_size: usize,
}

impl ClientArrayInfo {
    /// The copied elements of this array as a draw command carries them.
    pub fn block(&self, bytes: Bytes) -> ArrayBlock {
        ArrayBlock {
            kind: self.kind,
            size: self.size,
            ty: self.ty,
            stride: u32::try_from(self.stride).unwrap_or(u32::MAX),
            bytes,
        }
    }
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
                    offset: a.offset,
                    size: a.size,
                    ty: a.ty,
                    stride: a.effective_stride(),
                    element_size: a.element_size(),
                })
            })
            .collect()
    }

    /// GL_ARRAY_BUFFER_BINDING, read without a query (no error inside Begin/End): whether a
    /// gl*Pointer call now names a buffer offset or client memory. (owner: state)
    pub fn array_buffer_binding(&self) -> u32 {
        self.state.arrays.array_buffer
    }

    /// Whether array `kind` is sourced from a buffer object (its GL_*_ARRAY_BUFFER_BINDING is
    /// not 0): then its pointer is a buffer offset, else client memory. (owner: state)
    pub fn array_in_buffer(&self, kind: ArrayKind) -> bool {
        self.state.arrays.get(kind).buffer != 0
    }

    /// GL_CLIENT_ATTRIB_STACK_DEPTH, read without a query: the C ABI keeps its own client
    /// state (the arrays' client addresses) on a stack in step with this one. (owner: state)
    pub fn client_attrib_depth(&self) -> usize {
        self.client_attrib_stack.len()
    }

    /// Copied client pixel data as a command carries it: `bytes` with the current unpack modes
    /// (spec 3.6.1), the layout the C ABI read them by. (owner: pixel)
    pub fn client_pixels(&self, bytes: impl Into<Bytes>) -> Pixels {
        Pixels {
            unpack: self.state.unpack,
            bytes: bytes.into(),
        }
    }

    /// Copied client array elements `first..first+count` as a draw command carries them: each
    /// block with the layout its array's pointer command gave (`client_arrays`). Blocks of
    /// arrays that are not enabled client arrays are dropped, as the C ABI never copies them.
    /// (owner: state)
    pub fn client_array_data(
        &self,
        first: i32,
        count: i32,
        blocks: impl IntoIterator<Item = (ArrayKind, Vec<u8>)>,
    ) -> ClientArrays {
        let info = self.client_arrays();
        let blocks: Vec<ArrayBlock> = blocks
            .into_iter()
            .filter_map(|(kind, bytes)| {
                let a = info.iter().find(|a| a.kind == kind)?;
                Some(a.block(bytes.into()))
            })
            .collect();
        ClientArrays {
            first,
            count,
            blocks: blocks.into(),
            complete: false,
        }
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
