//! Buffer objects (spec 2.9, 6.1.13): storage, usage, mapping. The binding points
//! GL_ARRAY_BUFFER_BINDING / GL_ELEMENT_ARRAY_BUFFER_BINDING and the per-array bindings are
//! `State::arrays` fields (owner: state); this module keeps the objects.
//!
//! Mapping: the server cannot hand out pointers into its memory, so the C ABI keeps the mapped
//! copy. MapBuffer replies the contents; before UnmapBuffer the C ABI sends
//! `Command::WriteMappedBuffer` with the copy when the access allowed writing.

use std::collections::HashMap;

use crate::enums::*;
use crate::error::{GlError, GlResult};

#[derive(Clone, Debug, PartialEq)]
pub struct Buffer {
    pub data: Vec<u8>,
    /// GL_BUFFER_USAGE: GL_STATIC_DRAW.
    pub usage: u32,
    /// GL_BUFFER_ACCESS: GL_READ_WRITE.
    pub access: u32,
    /// GL_BUFFER_MAPPED: false.
    pub mapped: bool,
}

impl Default for Buffer {
    fn default() -> Self {
        Buffer {
            data: Vec::new(),
            usage: GL_STATIC_DRAW,
            access: GL_READ_WRITE,
            mapped: false,
        }
    }
}

pub fn valid_usage(usage: u32) -> bool {
    matches!(
        usage,
        GL_STREAM_DRAW
            | GL_STREAM_READ
            | GL_STREAM_COPY
            | GL_STATIC_DRAW
            | GL_STATIC_READ
            | GL_STATIC_COPY
            | GL_DYNAMIC_DRAW
            | GL_DYNAMIC_READ
            | GL_DYNAMIC_COPY
    )
}

pub fn valid_access(access: u32) -> bool {
    matches!(access, GL_READ_ONLY | GL_WRITE_ONLY | GL_READ_WRITE)
}

/// All buffer objects of a share group, and the names in use.
#[derive(Clone, Debug, Default)]
pub struct Buffers {
    pub names: super::Names,
    pub objects: HashMap<u32, Buffer>,
}

impl Buffers {
    /// glBufferData's storage: `size` bytes from `data` (zero-filled past its end),
    /// GL_OUT_OF_MEMORY when they cannot be allocated. The buffer is unmapped.
    pub fn set_data(buf: &mut Buffer, size: usize, data: Option<&[u8]>, usage: u32) -> GlResult {
        let mut v = Vec::new();
        v.try_reserve_exact(size)
            .map_err(|_| GlError::OutOfMemory)?;
        if let Some(d) = data {
            v.extend_from_slice(&d[..d.len().min(size)]);
        }
        v.resize(size, 0);
        buf.data = v;
        buf.usage = usage;
        buf.mapped = false;
        buf.access = GL_READ_WRITE;
        Ok(())
    }

    /// Validates an (offset, size) range of `buf` (spec 2.9: negative or past the end is
    /// INVALID_VALUE) and returns it as a slice range.
    pub fn range(buf: &Buffer, offset: i64, size: i64) -> GlResult<std::ops::Range<usize>> {
        if offset < 0 || size < 0 {
            return Err(GlError::InvalidValue);
        }
        let (o, s) = (offset as usize, size as usize);
        let end = o.checked_add(s).ok_or(GlError::InvalidValue)?;
        if end > buf.data.len() {
            return Err(GlError::InvalidValue);
        }
        Ok(o..end)
    }
}
