//! Vertex array state (spec 2.8, 2.9; tables 6.6-6.8): one `ArrayPointer` per array, the
//! client active texture unit and the GL_ARRAY_BUFFER / GL_ELEMENT_ARRAY_BUFFER bindings —
//! the GL_CLIENT_VERTEX_ARRAY_BIT client attribute group.

use crate::enums::*;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::types::ArrayKind;

/// Layout of one vertex array as the gl*Pointer command gave it (table 6.6).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayPointer {
    /// GL_*_ARRAY enable: false.
    pub enabled: bool,
    /// GL_*_ARRAY_SIZE: components per element (4 vertex/colour/texcoord, 3 normal/secondary,
    /// 1 index/fog/edge flag).
    pub size: i32,
    /// GL_*_ARRAY_TYPE: GL_FLOAT (GL_UNSIGNED_BYTE for the edge flag array, which has no type
    /// query; GL_FLOAT for the index array).
    pub ty: u32,
    /// GL_*_ARRAY_STRIDE as given (0 means tightly packed; see `effective_stride`).
    pub stride: i32,
    /// GL_*_ARRAY_POINTER as the server knows it: the byte offset into `buffer` when that is not
    /// 0; for client memory the offset of this array in the block its pointer command named (0,
    /// or the offset glInterleavedArrays gives it), the block's address being the C ABI's own
    /// (client state, `capi::client_pointers`): commands carry no host address.
    pub offset: u64,
    /// GL_*_ARRAY_BUFFER_BINDING: the GL_ARRAY_BUFFER bound when gl*Pointer was called: 0.
    pub buffer: u32,
}

impl ArrayPointer {
    const fn new(size: i32, ty: u32) -> Self {
        ArrayPointer {
            enabled: false,
            size,
            ty,
            stride: 0,
            offset: 0,
            buffer: 0,
        }
    }

    /// Bytes of one element: size * sizeof(type).
    pub fn element_size(&self) -> usize {
        self.size.max(0) as usize * type_size(self.ty)
    }

    /// Bytes between consecutive elements: the stride, or the element size when it is 0.
    pub fn effective_stride(&self) -> usize {
        if self.stride == 0 {
            self.element_size()
        } else {
            self.stride.max(0) as usize
        }
    }
}

/// Size in bytes of one component of a GL data type (0 for non-types).
pub fn type_size(ty: u32) -> usize {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT => 2,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT => 4,
        GL_DOUBLE => 8,
        _ => 0,
    }
}

/// GL_CLIENT_VERTEX_ARRAY_BIT.
#[derive(Clone, Debug, PartialEq)]
pub struct ArrayState {
    pub vertex: ArrayPointer,
    pub normal: ArrayPointer,
    pub color: ArrayPointer,
    pub secondary_color: ArrayPointer,
    pub index: ArrayPointer,
    pub fog_coord: ArrayPointer,
    pub edge_flag: ArrayPointer,
    pub tex_coord: [ArrayPointer; MAX_TEXTURE_UNITS],
    /// GL_CLIENT_ACTIVE_TEXTURE as a 0-based unit index: 0.
    pub client_active: usize,
    /// GL_ARRAY_BUFFER_BINDING: 0 (set by glBindBuffer, owner: objects).
    pub array_buffer: u32,
    /// GL_ELEMENT_ARRAY_BUFFER_BINDING: 0 (set by glBindBuffer, owner: objects).
    pub element_array_buffer: u32,
}

impl Default for ArrayState {
    fn default() -> Self {
        ArrayState {
            vertex: ArrayPointer::new(4, GL_FLOAT),
            normal: ArrayPointer::new(3, GL_FLOAT),
            color: ArrayPointer::new(4, GL_FLOAT),
            secondary_color: ArrayPointer::new(3, GL_FLOAT),
            index: ArrayPointer::new(1, GL_FLOAT),
            fog_coord: ArrayPointer::new(1, GL_FLOAT),
            edge_flag: ArrayPointer::new(1, GL_UNSIGNED_BYTE),
            tex_coord: [ArrayPointer::new(4, GL_FLOAT); MAX_TEXTURE_UNITS],
            client_active: 0,
            array_buffer: 0,
            element_array_buffer: 0,
        }
    }
}

impl ArrayState {
    /// The array of a kind.
    pub fn get(&self, kind: ArrayKind) -> &ArrayPointer {
        match kind {
            ArrayKind::Vertex => &self.vertex,
            ArrayKind::Normal => &self.normal,
            ArrayKind::Color => &self.color,
            ArrayKind::SecondaryColor => &self.secondary_color,
            ArrayKind::Index => &self.index,
            ArrayKind::FogCoord => &self.fog_coord,
            ArrayKind::EdgeFlag => &self.edge_flag,
            ArrayKind::TexCoord(u) => &self.tex_coord[(u as usize).min(MAX_TEXTURE_UNITS - 1)],
        }
    }
    pub fn get_mut(&mut self, kind: ArrayKind) -> &mut ArrayPointer {
        match kind {
            ArrayKind::Vertex => &mut self.vertex,
            ArrayKind::Normal => &mut self.normal,
            ArrayKind::Color => &mut self.color,
            ArrayKind::SecondaryColor => &mut self.secondary_color,
            ArrayKind::Index => &mut self.index,
            ArrayKind::FogCoord => &mut self.fog_coord,
            ArrayKind::EdgeFlag => &mut self.edge_flag,
            ArrayKind::TexCoord(u) => &mut self.tex_coord[(u as usize).min(MAX_TEXTURE_UNITS - 1)],
        }
    }
    /// Every array kind, texture units in order.
    pub fn kinds() -> impl Iterator<Item = ArrayKind> {
        [
            ArrayKind::Vertex,
            ArrayKind::Normal,
            ArrayKind::Color,
            ArrayKind::SecondaryColor,
            ArrayKind::Index,
            ArrayKind::FogCoord,
            ArrayKind::EdgeFlag,
        ]
        .into_iter()
        .chain((0..MAX_TEXTURE_UNITS as u8).map(ArrayKind::TexCoord))
    }
}
