//! The command stream: one variant per GL command, arguments by value, client memory already
//! copied into owned bytes together with its layout. The same values are executed in process
//! (`Context::execute`), stored in display lists and encoded for the wire (serde): a command
//! holds no host address and needs nothing of the client to be decoded.
//!
//! Everything about a command comes from one row of the table in `table.rs`; this module turns
//! the rows into the enum and its classification methods, `dispatch.rs` into
//! `Context::dispatch`. Variants of one GL command (glColor3ub, glColor4fv, ...) are folded into
//! one canonical form by the C ABI; enums stay raw so that the server raises the spec's errors.

mod table;
#[cfg(test)]
mod tests;

pub(crate) use table::for_each_command;

use serde::{Deserialize, Serialize};

use crate::enums::*;
use crate::error::GlError;
use crate::types::{Bytes, ClientArrays, Indices, Params, Pixels, Shared};

/// What glNewList's compilation does with a command (spec 5.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ListMode {
    /// Stored in the list being defined (and executed too in GL_COMPILE_AND_EXECUTE).
    Compiled,
    /// Executed immediately, not stored: list management, client state, Get/Is commands,
    /// Flush/Finish, ReadPixels, buffer and texture name commands, proxy glTexImage.
    Immediate,
}

use ListMode::{Compiled, Immediate};

/// Spec 5.4: glTexImage of a proxy target is executed immediately even while compiling.
fn proxy_target(target: u32) -> bool {
    matches!(
        target,
        GL_PROXY_TEXTURE_1D | GL_PROXY_TEXTURE_2D | GL_PROXY_TEXTURE_3D | GL_PROXY_TEXTURE_CUBE_MAP
    )
}

/// Builds `Command` and its classification methods from the rows of the table.
macro_rules! define_commands {
    ($(
        $(#[$doc:meta])*
        $name:ident $({ $( $(#[$fdoc:meta])* $field:ident : $ty:ty ),* $(,)? })?
            => $handler:ident, $list:expr, inside: $inside:expr, reply: $reply:expr;
    )*) => {
        /// One GL command (see the module doc and `command/table.rs`).
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        pub enum Command {
            $( $(#[$doc])* $name $({ $( $(#[$fdoc])* $field: $ty ),* })?, )*
        }

        /// The GL names of the commands, in table order (without the `gl` prefix).
        pub const COMMAND_NAMES: &[&str] = &[$(stringify!($name)),*];

        impl Command {
            /// The GL name of the command, without the `gl` prefix.
            pub fn name(&self) -> &'static str {
                match self {
                    $( Command::$name { .. } => stringify!($name), )*
                }
            }

            /// Spec 5.4: whether a list being compiled stores the command or executes it now.
            #[allow(unused_variables)]
            pub fn list_mode(&self) -> ListMode {
                match self {
                    $( Command::$name { $($($field),*)? } => $list, )*
                }
            }

            /// Spec 2.6.3: the commands allowed between Begin and End.
            #[allow(unused_variables)]
            pub fn allowed_in_begin_end(&self) -> bool {
                match self {
                    $( Command::$name { $($($field),*)? } => $inside, )*
                }
            }

            /// True for the commands that return a value to the caller (Get*, Is*, Gen*, ...).
            pub fn returns_value(&self) -> bool {
                match self {
                    $( Command::$name { .. } => $reply, )*
                }
            }
        }
    };
}

for_each_command!(define_commands);

impl Command {
    /// Spec 5.4: false for the commands executed immediately even while a list is compiled.
    pub fn is_compiled(&self) -> bool {
        self.list_mode() == Compiled
    }
}

/// What a handler returns, as the `Reply` of its command (`()` answers nothing).
pub(crate) trait IntoReply {
    fn into_reply(self) -> crate::types::Reply;
}

impl IntoReply for () {
    #[inline(always)]
    fn into_reply(self) -> crate::types::Reply {
        crate::types::Reply::None
    }
}

impl IntoReply for crate::types::Reply {
    #[inline(always)]
    fn into_reply(self) -> crate::types::Reply {
        self
    }
}
