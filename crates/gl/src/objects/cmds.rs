//! The `objects` commands: buffer objects (spec 2.9) and occlusion queries (spec 4.1.7), with
//! the errors of their man pages.

use super::buffers::{valid_access, valid_usage, Buffer, Buffers};
use super::queries::Query;
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::limits::QUERY_COUNTER_BITS;
use crate::locks::{read, write};
use crate::types::*;

impl Context {
    /// The name bound to a buffer target (INVALID_ENUM for other targets).
    fn buffer_binding(&self, target: u32) -> GlResult<u32> {
        match target {
            GL_ARRAY_BUFFER => Ok(self.state.arrays.array_buffer),
            GL_ELEMENT_ARRAY_BUFFER => Ok(self.state.arrays.element_array_buffer),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// Runs `f` on the buffer object bound to `target`, write-locked: INVALID_ENUM for a bad
    /// target, INVALID_OPERATION when 0 is bound (or the bound buffer was deleted by another
    /// context of the share group, spec 2.9).
    fn bound_buffer<R>(
        &self,
        target: u32,
        f: impl FnOnce(&mut Buffer) -> GlResult<R>,
    ) -> GlResult<R> {
        let name = self.buffer_binding(target)?;
        let mut buffers = write(&self.objects.buffers);
        f(buffers
            .objects
            .get_mut(&name)
            .ok_or(GlError::InvalidOperation)?)
    }

    fn report<T>(&mut self, r: GlResult<T>) -> Option<T> {
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                self.set_error(e);
                None
            }
        }
    }

    pub(crate) fn cmd_bind_buffer(&mut self, target: u32, buffer: u32) {
        let slot = match target {
            GL_ARRAY_BUFFER => &mut self.state.arrays.array_buffer,
            GL_ELEMENT_ARRAY_BUFFER => &mut self.state.arrays.element_array_buffer,
            _ => return self.set_error(GlError::InvalidEnum),
        };
        *slot = buffer;
        if buffer != 0 {
            let mut buffers = write(&self.objects.buffers);
            buffers.names.mark(buffer);
            buffers.objects.entry(buffer).or_default();
        }
    }

    pub(crate) fn cmd_gen_buffers(&mut self, n: i32) -> Reply {
        let r = write(&self.objects.buffers).names.generate(n);
        self.report(r).map_or(Reply::None, Reply::Uints)
    }

    pub(crate) fn cmd_delete_buffers(&mut self, buffers: Vec<u32>) {
        for name in buffers {
            if name == 0 {
                continue;
            }
            {
                let mut buffers = write(&self.objects.buffers);
                buffers.objects.remove(&name);
                buffers.names.release(name);
            }
            // Spec 2.9: bindings to a deleted buffer in this context revert to zero.
            let arrays = &mut self.state.arrays;
            for b in [&mut arrays.array_buffer, &mut arrays.element_array_buffer] {
                if *b == name {
                    *b = 0;
                }
            }
            for kind in crate::state::ArrayState::kinds() {
                let p = arrays.get_mut(kind);
                if p.buffer == name {
                    p.buffer = 0;
                }
            }
        }
    }

    pub(crate) fn cmd_is_buffer(&mut self, buffer: u32) -> Reply {
        Reply::Bool(
            crate::locks::read(&self.objects.buffers)
                .objects
                .contains_key(&buffer),
        )
    }

    pub(crate) fn cmd_buffer_data(
        &mut self,
        target: u32,
        size: i64,
        data: Option<Vec<u8>>,
        usage: u32,
    ) {
        let r = (|| {
            if !valid_usage(usage) {
                self.buffer_binding(target)?;
                return Err(GlError::InvalidEnum);
            }
            if size < 0 {
                self.buffer_binding(target)?;
                return Err(GlError::InvalidValue);
            }
            self.bound_buffer(target, |buf| {
                Buffers::set_data(buf, size as usize, data.as_deref(), usage)
            })
        })();
        self.report(r);
    }

    pub(crate) fn cmd_buffer_sub_data(&mut self, target: u32, offset: i64, data: Vec<u8>) {
        let r = self.bound_buffer(target, |buf| {
            let range = Buffers::range(buf, offset, data.len() as i64)?;
            if buf.mapped {
                return Err(GlError::InvalidOperation);
            }
            buf.data[range].copy_from_slice(&data);
            Ok(())
        });
        self.report(r);
    }

    pub(crate) fn cmd_get_buffer_sub_data(&mut self, target: u32, offset: i64, size: i64) -> Reply {
        let r = self.bound_buffer(target, |buf| {
            let range = Buffers::range(buf, offset, size)?;
            if buf.mapped {
                return Err(GlError::InvalidOperation);
            }
            Ok(buf.data[range].to_vec())
        });
        self.report(r).map_or(Reply::None, Reply::Bytes)
    }

    pub(crate) fn cmd_map_buffer(&mut self, target: u32, access: u32) -> Reply {
        let r = (|| {
            if !valid_access(access) {
                self.buffer_binding(target)?;
                return Err(GlError::InvalidEnum);
            }
            self.bound_buffer(target, |buf| {
                if buf.mapped {
                    return Err(GlError::InvalidOperation);
                }
                let mut copy = Vec::new();
                copy.try_reserve_exact(buf.data.len())
                    .map_err(|_| GlError::OutOfMemory)?;
                copy.extend_from_slice(&buf.data);
                buf.mapped = true;
                buf.access = access;
                Ok(copy)
            })
        })();
        self.report(r).map_or(Reply::None, Reply::Bytes)
    }

    pub(crate) fn cmd_write_mapped_buffer(&mut self, target: u32, data: Vec<u8>) {
        let r = self.bound_buffer(target, |buf| {
            if !buf.mapped {
                return Err(GlError::InvalidOperation);
            }
            if buf.access != GL_READ_ONLY {
                let n = data.len().min(buf.data.len());
                buf.data[..n].copy_from_slice(&data[..n]);
            }
            Ok(())
        });
        self.report(r);
    }

    pub(crate) fn cmd_unmap_buffer(&mut self, target: u32) -> Reply {
        let r = self.bound_buffer(target, |buf| {
            if !buf.mapped {
                return Err(GlError::InvalidOperation);
            }
            buf.mapped = false;
            buf.access = GL_READ_WRITE;
            Ok(())
        });
        Reply::Bool(self.report(r).is_some())
    }

    pub(crate) fn cmd_get_buffer_parameter(&mut self, target: u32, pname: u32) -> Reply {
        let r = (|| {
            if !matches!(
                pname,
                GL_BUFFER_SIZE | GL_BUFFER_USAGE | GL_BUFFER_ACCESS | GL_BUFFER_MAPPED
            ) {
                self.buffer_binding(target)?;
                return Err(GlError::InvalidEnum);
            }
            self.bound_buffer(target, |buf| {
                Ok(match pname {
                    GL_BUFFER_SIZE => buf.data.len().min(i32::MAX as usize) as i32,
                    GL_BUFFER_USAGE => buf.usage as i32,
                    GL_BUFFER_ACCESS => buf.access as i32,
                    _ => buf.mapped as i32,
                })
            })
        })();
        self.report(r).map_or(Reply::None, Reply::Int)
    }

    /// GL_BUFFER_MAP_POINTER: the server validates and replies `Pointer(0)`; the C ABI
    /// substitutes the address of its mapped copy when the buffer is mapped.
    pub(crate) fn cmd_get_buffer_pointer(&mut self, target: u32, pname: u32) -> Reply {
        let r = (|| {
            if pname != GL_BUFFER_MAP_POINTER {
                self.buffer_binding(target)?;
                return Err(GlError::InvalidEnum);
            }
            self.bound_buffer(target, |_| Ok(()))
        })();
        self.report(r).map_or(Reply::None, |_| Reply::Pointer(0))
    }

    /// The renderer's samples-passed count after everything submitted so far has been drawn.
    fn samples_now(&mut self) -> u64 {
        self.flush_rendering();
        self.renderer.samples_passed()
    }

    pub(crate) fn cmd_gen_queries(&mut self, n: i32) -> Reply {
        if self.objects.queries.active.is_some() {
            self.set_error(GlError::InvalidOperation);
            return Reply::None;
        }
        let r = self.objects.query_names.generate(n);
        self.report(r).map_or(Reply::None, Reply::Uints)
    }

    pub(crate) fn cmd_delete_queries(&mut self, ids: Vec<u32>) {
        if self.objects.queries.active.is_some() {
            return self.set_error(GlError::InvalidOperation);
        }
        for id in ids {
            self.objects.queries.objects.remove(&id);
            self.objects.query_names.release(id);
        }
    }

    pub(crate) fn cmd_is_query(&mut self, id: u32) -> Reply {
        Reply::Bool(self.objects.queries.objects.contains_key(&id))
    }

    pub(crate) fn cmd_begin_query(&mut self, target: u32, id: u32) {
        if target != GL_SAMPLES_PASSED {
            return self.set_error(GlError::InvalidEnum);
        }
        if id == 0 || self.objects.queries.active.is_some() {
            return self.set_error(GlError::InvalidOperation);
        }
        let start = self.samples_now();
        self.objects.query_names.mark(id);
        self.objects.queries.objects.entry(id).or_default();
        self.objects.queries.active = Some((id, start));
    }

    pub(crate) fn cmd_end_query(&mut self, target: u32) {
        if target != GL_SAMPLES_PASSED {
            return self.set_error(GlError::InvalidEnum);
        }
        let Some((id, start)) = self.objects.queries.active else {
            return self.set_error(GlError::InvalidOperation);
        };
        let result = self.samples_now().saturating_sub(start);
        self.objects.queries.active = None;
        self.objects.queries.objects.insert(id, Query { result });
    }

    pub(crate) fn cmd_get_query(&mut self, target: u32, pname: u32) -> Reply {
        if target != GL_SAMPLES_PASSED {
            self.set_error(GlError::InvalidEnum);
            return Reply::None;
        }
        match pname {
            GL_CURRENT_QUERY => Reply::Int(self.objects.queries.active.map_or(0, |a| a.0) as i32),
            GL_QUERY_COUNTER_BITS => Reply::Int(QUERY_COUNTER_BITS),
            _ => {
                self.set_error(GlError::InvalidEnum);
                Reply::None
            }
        }
    }

    /// GetQueryObject[u]iv: the result saturates at 2^32-1 (replied as `Uint`; the C ABI casts
    /// for the signed variant).
    pub(crate) fn cmd_get_query_object(&mut self, id: u32, pname: u32) -> Reply {
        if !matches!(pname, GL_QUERY_RESULT | GL_QUERY_RESULT_AVAILABLE) {
            self.set_error(GlError::InvalidEnum);
            return Reply::None;
        }
        let Some(q) = self.objects.queries.objects.get(&id).copied() else {
            self.set_error(GlError::InvalidOperation);
            return Reply::None;
        };
        if self.objects.queries.active.is_some_and(|a| a.0 == id) {
            self.set_error(GlError::InvalidOperation);
            return Reply::None;
        }
        match pname {
            GL_QUERY_RESULT => Reply::Uint(q.result.min(u32::MAX as u64) as u32),
            _ => Reply::Bool(true),
        }
    }
}

impl crate::context::Context {
    /// Runs `f` on the contents of buffer object `name` (None: no such buffer), read-locked,
    /// for vertex arrays and DrawElements sourced from buffer objects (owner: vertex reads it).
    pub(crate) fn with_buffer_data<R>(&self, name: u32, f: impl FnOnce(Option<&[u8]>) -> R) -> R {
        let buffers = read(&self.objects.buffers);
        f(buffers.objects.get(&name).map(|b| b.data.as_slice()))
    }
}
