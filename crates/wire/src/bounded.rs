//! Decoding limits beyond the message length: a batch's command count is capped (see
//! [`crate::MAX_BATCH_COMMANDS`]) while it is decoded, before the vector grows past it.

use std::fmt;

use gl::Command;
use serde::de::{Deserializer, Error, SeqAccess, Visitor};

use crate::message::MAX_BATCH_COMMANDS;

/// Deserializes a `Vec<Command>` of at most `MAX_BATCH_COMMANDS` elements.
pub fn commands<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Command>, D::Error> {
    struct Commands;
    impl<'de> Visitor<'de> for Commands {
        type Value = Vec<Command>;

        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            write!(f, "at most {MAX_BATCH_COMMANDS} commands")
        }

        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<Command>, A::Error> {
            let n = seq.size_hint().unwrap_or(0);
            if n > MAX_BATCH_COMMANDS {
                return Err(A::Error::custom(format_args!(
                    "batch of {n} commands exceeds {MAX_BATCH_COMMANDS}"
                )));
            }
            // Grows with the commands really decoded, not with the claimed count.
            let mut v = Vec::with_capacity(n.min(1024));
            while let Some(c) = seq.next_element()? {
                v.push(c);
            }
            Ok(v)
        }
    }
    d.deserialize_seq(Commands)
}
