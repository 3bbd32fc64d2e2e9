//! Display lists (spec 5.4): stored sequences of commands. Owner: lists.

mod cmds;

use crate::command::Command;
use crate::context::Context;
use crate::types::Reply;

#[derive(Debug, Default)]
pub struct Lists {}

impl Lists {
    pub(crate) fn is_compiling(&self) -> bool {
        false
    }
}

impl Context {
    /// Stores `cmd` into the list being compiled (and executes it in COMPILE_AND_EXECUTE mode).
    pub(crate) fn compile(&mut self, cmd: Command) -> Reply {
        self.execute_now(cmd)
    }
}
