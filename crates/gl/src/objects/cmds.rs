//! The `objects` commands: entry points called by `Context::dispatch`.

use crate::context::Context;
#[allow(unused_imports)]
use crate::types::*;

impl Context {
    pub(crate) fn cmd_bind_buffer(&mut self, target: u32, buffer: u32) {
        let _ = (target, buffer);
        // TODO(owner: objects)
    }
    pub(crate) fn cmd_gen_buffers(&mut self, n: i32) -> Reply {
        let _ = (n,);
        // TODO(owner: objects)
        Reply::None
    }
    pub(crate) fn cmd_delete_buffers(&mut self, buffers: Vec<u32>) {
        let _ = (buffers,);
        // TODO(owner: objects)
    }
    pub(crate) fn cmd_is_buffer(&mut self, buffer: u32) -> Reply {
        let _ = (buffer,);
        // TODO(owner: objects)
        Reply::None
    }
    pub(crate) fn cmd_buffer_data(
        &mut self,
        target: u32,
        size: isize,
        data: Option<Vec<u8>>,
        usage: u32,
    ) {
        let _ = (target, size, data, usage);
        // TODO(owner: objects)
    }
    pub(crate) fn cmd_buffer_sub_data(&mut self, target: u32, offset: isize, data: Vec<u8>) {
        let _ = (target, offset, data);
        // TODO(owner: objects)
    }
    pub(crate) fn cmd_get_buffer_sub_data(
        &mut self,
        target: u32,
        offset: isize,
        size: isize,
    ) -> Reply {
        let _ = (target, offset, size);
        // TODO(owner: objects)
        Reply::None
    }
    pub(crate) fn cmd_map_buffer(&mut self, target: u32, access: u32) -> Reply {
        let _ = (target, access);
        // TODO(owner: objects)
        Reply::None
    }
    pub(crate) fn cmd_unmap_buffer(&mut self, target: u32) -> Reply {
        let _ = (target,);
        // TODO(owner: objects)
        Reply::None
    }
    pub(crate) fn cmd_get_buffer_parameter(&mut self, target: u32, pname: u32) -> Reply {
        let _ = (target, pname);
        // TODO(owner: objects)
        Reply::None
    }
    pub(crate) fn cmd_get_buffer_pointer(&mut self, target: u32, pname: u32) -> Reply {
        let _ = (target, pname);
        // TODO(owner: objects)
        Reply::None
    }
    pub(crate) fn cmd_gen_queries(&mut self, n: i32) -> Reply {
        let _ = (n,);
        // TODO(owner: objects)
        Reply::None
    }
    pub(crate) fn cmd_delete_queries(&mut self, ids: Vec<u32>) {
        let _ = (ids,);
        // TODO(owner: objects)
    }
    pub(crate) fn cmd_is_query(&mut self, id: u32) -> Reply {
        let _ = (id,);
        // TODO(owner: objects)
        Reply::None
    }
    pub(crate) fn cmd_begin_query(&mut self, target: u32, id: u32) {
        let _ = (target, id);
        // TODO(owner: objects)
    }
    pub(crate) fn cmd_end_query(&mut self, target: u32) {
        let _ = (target,);
        // TODO(owner: objects)
    }
    pub(crate) fn cmd_get_query(&mut self, target: u32, pname: u32) -> Reply {
        let _ = (target, pname);
        // TODO(owner: objects)
        Reply::None
    }
    pub(crate) fn cmd_get_query_object(&mut self, id: u32, pname: u32) -> Reply {
        let _ = (id, pname);
        // TODO(owner: objects)
        Reply::None
    }
}
