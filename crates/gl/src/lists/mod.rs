//! Display lists (spec 5.4): named, stored sequences of commands. Owner: vertex.
//!
//! Commands are stored as the `Command` values the C ABI built (client memory already
//! copied). Pixel-data commands also store the unpack state current at compile time, which
//! is made current while they execute, so later glPixelStore calls do not change how their
//! copied bytes are decoded (spec 5.4: client state applies when the command is compiled).
//! Lists are shared `Arc` slices, so a list may delete or redefine itself while it runs.
//!
//! The name → list map belongs to the context's share group (`crate::share`, GLX 1.4 section
//! 2.4): it is locked only to look a list up, insert or remove one, never while a list runs.

mod cmds;
mod dedup;
mod prebatch;
#[cfg(test)]
mod tests;

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

use crate::command::Command;
use crate::context::Context;
use crate::enums::*;
use crate::pixel::PixelStoreModes;
use crate::share::lock;
use crate::state::ArrayState;
use crate::types::Reply;
use prebatch::PrimRun;

/// GL_MAX_LIST_NESTING (table 6.28): deeper glCallList calls are ignored.
pub const MAX_LIST_NESTING: u32 = 64;

/// One stored command.
#[derive(Clone, Debug)]
pub(crate) enum Item {
    Cmd(Command),
    /// A command reading pixel data, with the unpack modes of its compile time.
    Pixel(Box<PixelStoreModes>, Command),
    /// A vertex-array draw command, with the array layout of its compile time (its copied
    /// client memory is laid out that way).
    Arrays(Box<ArrayState>, Command),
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

/// True for the commands whose copied bytes are laid out by the unpack modes (spec 3.6.1).
fn reads_pixels(cmd: &Command) -> bool {
    matches!(
        cmd,
        Command::DrawPixels { .. }
            | Command::Bitmap { .. }
            | Command::TexImage { .. }
            | Command::TexSubImage { .. }
            | Command::PolygonStipple { .. }
    )
}

/// True for the commands that decode copied client arrays with the array state (spec 2.8).
fn reads_arrays(cmd: &Command) -> bool {
    matches!(
        cmd,
        Command::DrawArrays { .. } | Command::DrawElements { .. } | Command::ArrayElement { .. }
    )
}

impl Context {
    /// Stores `cmd` into the list being compiled (and executes it in COMPILE_AND_EXECUTE mode).
    pub(crate) fn compile(&mut self, cmd: Command) -> Reply {
        let execute = self.lists.list_mode() == GL_COMPILE_AND_EXECUTE;
        let item = if reads_pixels(&cmd) {
            Item::Pixel(Box::new(self.state.unpack), cmd)
        } else if reads_arrays(&cmd) {
            Item::Arrays(Box::new(self.state.arrays.clone()), cmd)
        } else {
            Item::Cmd(cmd)
        };
        let run = execute.then(|| item.clone());
        if let Some((_, _, items)) = self.lists.compiling.as_mut() {
            if items.try_reserve(1).is_err() {
                self.set_error(crate::error::GlError::OutOfMemory);
                return Reply::None;
            }
            items.push(item);
        }
        match run {
            Some(item) => self.execute_item(&item),
            None => Reply::None,
        }
    }

    /// Runs one stored command.
    fn execute_item(&mut self, item: &Item) -> Reply {
        match item {
            Item::Cmd(cmd) => self.execute_now(cmd.clone()),
            Item::Pixel(unpack, cmd) => {
                let saved = std::mem::replace(&mut self.state.unpack, **unpack);
                let r = self.execute_now(cmd.clone());
                self.state.unpack = saved;
                r
            }
            Item::Arrays(arrays, cmd) => {
                let saved = std::mem::replace(&mut self.state.arrays, (**arrays).clone());
                let r = self.execute_now(cmd.clone());
                self.state.arrays = saved;
                r
            }
            Item::Prim(run) => {
                self.replay_prim(run);
                Reply::None
            }
        }
    }

    /// glCallList: executes list `list` (nothing if it is undefined or nested too deep).
    pub(crate) fn call_list(&mut self, list: u32) {
        if self.lists.nesting >= MAX_LIST_NESTING {
            return;
        }
        let Some(items) = self.lists.get(list) else {
            return;
        };
        self.lists.nesting += 1;
        for item in items.iter() {
            self.execute_item(item);
        }
        self.lists.nesting -= 1;
    }
}
