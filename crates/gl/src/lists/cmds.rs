//! The `lists` commands: entry points called by `Context::dispatch`.

use crate::context::Context;
#[allow(unused_imports)]
use crate::types::*;

impl Context {
    pub(crate) fn cmd_new_list(&mut self, list: u32, mode: u32) {
        let _ = (list, mode);
        // TODO(owner: lists)
    }
    pub(crate) fn cmd_end_list(&mut self) {
        // TODO(owner: lists)
    }
    pub(crate) fn cmd_call_list(&mut self, list: u32) {
        let _ = (list,);
        // TODO(owner: lists)
    }
    pub(crate) fn cmd_call_lists(&mut self, lists: Vec<u32>) {
        let _ = (lists,);
        // TODO(owner: lists)
    }
    pub(crate) fn cmd_list_base(&mut self, base: u32) {
        let _ = (base,);
        // TODO(owner: lists)
    }
    pub(crate) fn cmd_gen_lists(&mut self, range: i32) -> Reply {
        let _ = (range,);
        // TODO(owner: lists)
        Reply::None
    }
    pub(crate) fn cmd_delete_lists(&mut self, list: u32, range: i32) {
        let _ = (list, range);
        // TODO(owner: lists)
    }
    pub(crate) fn cmd_is_list(&mut self, list: u32) -> Reply {
        let _ = (list,);
        // TODO(owner: lists)
        Reply::None
    }
}
