//! Compiling and executing display lists (spec 5.4): `Context::compile` stores a command into
//! the list being defined (a vertex-array draw in its self-contained form, `compiled_draw`),
//! `Context::call_list` runs a list's items up to the nesting limit.

use super::{Item, MAX_LIST_NESTING};
use crate::command::Command;
use crate::context::Context;
use crate::enums::*;
use crate::types::Reply;

impl Context {
    /// Stores `cmd` into the list being compiled (and executes it in COMPILE_AND_EXECUTE mode).
    pub(crate) fn compile(&mut self, cmd: Command) -> Reply {
        let execute = self.lists.list_mode() == GL_COMPILE_AND_EXECUTE;
        let item = Item::Cmd(self.compiled_draw(cmd));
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
            // A shallow clone: heap payloads are shared (`crate::types::Bytes`, `Shared`).
            Item::Cmd(cmd) => self.execute_now(cmd.clone()),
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
