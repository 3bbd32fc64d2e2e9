//! Display lists (spec 5.4): named, stored sequences of commands. Owner: vertex.
//!
//! Lists store plain commands, as the C ABI built them: client memory already copied together
//! with its layout (pixel data carries its unpack modes, array blocks their formats), and
//! heap payloads are `Arc` slices, so glCallList runs a list without copying any of it. Two
//! compiled forms are derived from the commands alone: vertex-array draws hold every enabled
//! array, buffer data read at compile time (`compiled_draw`, spec 5.4), and Begin/End runs of
//! vertex commands are pre-batched at glEndList (`prebatch`). Lists are shared `Arc` slices,
//! so a list may delete or redefine itself while it runs.
//!
//! The name → list map belongs to the context's share group (`crate::share`, GLX 1.4 section
//! 2.4): it is locked only to look a list up, insert or remove one, never while a list runs.

mod cmds;
mod compile;
mod compiled_draw;
#[cfg(test)]
mod compiled_draw_tests;
mod dedup;
mod prebatch;
#[cfg(test)]
mod tests;

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

use crate::command::Command;
use crate::locks::lock;
use prebatch::PrimRun;

/// GL_MAX_LIST_NESTING (table 6.28): deeper glCallList calls are ignored.
pub const MAX_LIST_NESTING: u32 = crate::limits::MAX_LIST_NESTING as u32;

/// One stored command.
#[derive(Clone, Debug)]
pub(crate) enum Item {
    Cmd(Command),
    /// A Begin/End pair of plain vertex commands, pre-batched at EndList.
    Prim(Box<PrimRun>),
}

/// The display lists of a share group: every name in use (glGenLists reserves names as empty
/// lists).
#[derive(Debug, Default)]
pub struct ListStore {
    pub(crate) lists: BTreeMap<u32, Arc<[Item]>>,
}

/// A context's display-list state: the shared lists and what is per context (GLX 1.4 section
/// 2.4: the list base is not shared).
#[derive(Debug, Default)]
pub struct Lists {
    pub(crate) store: Arc<Mutex<ListStore>>,
    /// The list being defined: (name, GL_COMPILE or GL_COMPILE_AND_EXECUTE, commands).
    compiling: Option<(u32, u32, Vec<Item>)>,
    /// GL_LIST_BASE.
    base: u32,
    /// Current glCallList depth.
    nesting: u32,
}

impl Lists {
    /// The list state of a context in the group that owns `store`.
    pub(crate) fn sharing(store: Arc<Mutex<ListStore>>) -> Lists {
        Lists {
            store,
            ..Lists::default()
        }
    }

    /// List `name`, if it exists (a clone of its `Arc`: the lock is released on return).
    pub(crate) fn get(&self, name: u32) -> Option<Arc<[Item]>> {
        lock(&self.store).lists.get(&name).cloned()
    }

    pub(crate) fn is_compiling(&self) -> bool {
        self.compiling.is_some()
    }

    /// GL_LIST_INDEX: the list being defined, 0 when none.
    pub fn list_index(&self) -> u32 {
        self.compiling.as_ref().map_or(0, |c| c.0)
    }

    /// GL_LIST_MODE: the mode of the list being defined, 0 when none.
    pub fn list_mode(&self) -> u32 {
        self.compiling.as_ref().map_or(0, |c| c.1)
    }

    /// GL_LIST_BASE.
    pub fn list_base(&self) -> u32 {
        self.base
    }
}
