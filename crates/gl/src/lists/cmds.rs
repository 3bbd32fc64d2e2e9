//! The display-list commands (spec 5.4): entry points called by `Context::dispatch`.

use std::sync::Arc;

use super::Item;

/// Most display-list names that may be in use at once (glGenLists beyond: GL_OUT_OF_MEMORY).
const MAX_GEN_LISTS: usize = 1 << 22;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::locks::lock;
use crate::types::*;

impl Context {
    pub(crate) fn cmd_new_list(&mut self, list: u32, mode: u32) {
        if list == 0 {
            return self.set_error(GlError::InvalidValue);
        }
        if mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE {
            return self.set_error(GlError::InvalidEnum);
        }
        if self.lists.compiling.is_some() {
            return self.set_error(GlError::InvalidOperation);
        }
        self.lists.compiling = Some((list, mode, Vec::new()));
    }
    pub(crate) fn cmd_end_list(&mut self) {
        match self.lists.compiling.take() {
            Some((name, _, items)) => {
                let items: Arc<[Item]> = super::prebatch::prebatch(items).into();
                lock(&self.lists.store).lists.insert(name, items);
            }
            None => self.set_error(GlError::InvalidOperation),
        }
    }
    pub(crate) fn cmd_call_list(&mut self, list: u32) {
        self.call_list(list);
    }
    pub(crate) fn cmd_call_lists(&mut self, lists: Shared<u32>) {
        let base = self.lists.base;
        for &l in lists.iter() {
            self.call_list(base.wrapping_add(l));
        }
    }
    /// The error the C ABI found in a glCallLists call's arguments (`Command::CallListsError`).
    pub(crate) fn cmd_call_lists_error(&mut self, error: GlError) {
        self.set_error(error);
    }
    pub(crate) fn cmd_list_base(&mut self, base: u32) {
        self.lists.base = base;
    }
    pub(crate) fn cmd_gen_lists(&mut self, range: i32) -> Reply {
        if range < 0 {
            self.set_error(GlError::InvalidValue);
            return Reply::Uint(0);
        }
        if range == 0 {
            return Reply::Uint(0);
        }
        // One lock for the search and the reservation, so that contexts of the group
        // generating at once get disjoint names.
        let mut store = lock(&self.lists.store);
        // Each reserved name is an (empty) list: absurd ranges are out of memory.
        if range as usize > MAX_GEN_LISTS - store.lists.len().min(MAX_GEN_LISTS) {
            drop(store);
            self.set_error(GlError::OutOfMemory);
            return Reply::Uint(0);
        }
        let range = range as u32;
        // The first gap of `range` unused names, starting at 1.
        let mut start: u32 = 1;
        for &used in store.lists.keys() {
            if used >= start {
                if used - start >= range {
                    break;
                }
                start = match used.checked_add(1) {
                    Some(s) => s,
                    None => return Reply::Uint(0),
                };
            }
        }
        if start.checked_add(range - 1).is_none() {
            return Reply::Uint(0);
        }
        let empty: Arc<[Item]> = Arc::from(Vec::new());
        for name in start..=start + (range - 1) {
            store.lists.insert(name, empty.clone());
        }
        Reply::Uint(start)
    }
    pub(crate) fn cmd_delete_lists(&mut self, list: u32, range: i32) {
        if range < 0 {
            return self.set_error(GlError::InvalidValue);
        }
        if range == 0 {
            return;
        }
        let last = list.saturating_add(range as u32 - 1);
        // Under one lock: glDeleteLists is atomic for the group (GLX 1.4 section 2.4).
        let mut store = lock(&self.lists.store);
        let names: Vec<u32> = store.lists.range(list..=last).map(|(k, _)| *k).collect();
        for n in names {
            store.lists.remove(&n);
        }
    }
    pub(crate) fn cmd_is_list(&mut self, list: u32) -> Reply {
        Reply::Bool(lock(&self.lists.store).lists.contains_key(&list))
    }
}
