//! `Context::dispatch`: the one match that routes each command to the `cmd_*` method of the
//! module that owns it (each module's `cmds.rs`), generated from the command table
//! (`command/table.rs`): a row's handler receives the row's fields in order.

use crate::command::{for_each_command, Command, IntoReply};
use crate::context::Context;
use crate::types::Reply;

/// Builds `Context::dispatch` from the rows of the table.
macro_rules! define_dispatch {
    ($(
        $(#[$doc:meta])*
        $name:ident $({ $( $(#[$fdoc:meta])* $field:ident : $ty:ty ),* $(,)? })?
            => $handler:ident, $list:expr, inside: $inside:expr, reply: $reply:expr;
    )*) => {
        impl Context {
            pub(crate) fn dispatch(&mut self, cmd: Command) -> Reply {
                match cmd {
                    $( Command::$name { $($($field),*)? } => {
                        IntoReply::into_reply(self.$handler($($($field),*)?))
                    } )*
                }
            }
        }
    };
}

for_each_command!(define_dispatch);
