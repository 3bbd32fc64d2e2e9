//! A `Batch` message built one command at a time: each command is encoded into the message's
//! bytes as it comes, so a client streaming immediate-mode commands neither clones them nor
//! holds a `Vec<Command>` (in the C libraries' remote mode, cloning, queueing and dropping
//! commands cost more than encoding them). The frame it gives is byte for byte what
//! `framing::encode(&ClientMessage::Batch { ctx, commands })` gives for the same commands
//! (`docs/WIRE.md`: variant index, ctx, command count, then the commands), tested below.

use gl::Command;

use crate::attribs::Attrib;
use crate::error::{Result, WireError};
use crate::message::{ClientMessage, MAX_BATCH_COMMANDS};
use crate::MAX_MESSAGE;

/// Commands and their encoding for one context's next `Batch`.
#[derive(Debug, Default)]
pub struct BatchEncoder {
    count: usize,
    body: Vec<u8>,
}

/// postcard's varint of `v` (LEB128: 7 bits per byte, low first).
pub(crate) fn varint(mut v: u64, out: &mut Vec<u8>) {
    while v >= 0x80 {
        out.push((v as u8) | 0x80);
        v >>= 7;
    }
    out.push(v as u8);
}

/// A postcard output that appends to a Vec (postcard's `to_extend` pushes through `Extend`
/// byte by byte, a third of a remote immediate-mode client's time).
pub(crate) struct Append<'a>(pub(crate) &'a mut Vec<u8>);

impl postcard::ser_flavors::Flavor for Append<'_> {
    type Output = ();

    #[inline]
    fn try_push(&mut self, b: u8) -> postcard::Result<()> {
        self.0.push(b);
        Ok(())
    }

    #[inline]
    fn try_extend(&mut self, data: &[u8]) -> postcard::Result<()> {
        self.0.extend_from_slice(data);
        Ok(())
    }

    fn finalize(self) -> postcard::Result<()> {
        Ok(())
    }
}

impl BatchEncoder {
    /// Commands held.
    pub fn len(&self) -> usize {
        self.count
    }

    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Bytes of the commands' encoding held.
    pub fn bytes(&self) -> usize {
        self.body.len()
    }

    /// Appends `cmd`. The caller sends the batch before it reaches MAX_BATCH_COMMANDS
    /// commands or MAX_MESSAGE bytes (`full`).
    pub fn push(&mut self, cmd: &Command) -> Result<()> {
        postcard::serialize_with_flavor(cmd, Append(&mut self.body))?;
        self.count += 1;
        Ok(())
    }

    /// Appends an attribute command (the same bytes as `push(&a.command())`, faster).
    #[inline]
    pub fn push_attrib(&mut self, a: Attrib) {
        crate::attribs::encode(&mut self.body, a);
        self.count += 1;
    }

    /// Whether the batch should be sent before another command is added: at
    /// `MAX_BATCH_COMMANDS` commands, or at `limit` bytes.
    pub fn full(&self, limit: usize) -> bool {
        self.count >= MAX_BATCH_COMMANDS || self.body.len() >= limit
    }

    /// The whole frame (length prefix and payload) of `Batch { ctx, commands }` for the
    /// commands pushed, which it then forgets (keeping its memory for the next batch); an
    /// error when the payload would exceed MAX_MESSAGE.
    pub fn frame(&mut self, ctx: u32) -> Result<Vec<u8>> {
        // The message's head: the variant index and ctx, as postcard writes them (an empty
        // batch ends with its count, 0, which is left off).
        let mut head = postcard::to_allocvec(&ClientMessage::Batch {
            ctx,
            commands: Vec::new(),
        })?;
        head.pop();
        varint(self.count as u64, &mut head);
        let len = head.len() + self.body.len();
        if len > MAX_MESSAGE as usize {
            return Err(WireError::TooLarge(len as u64));
        }
        let mut out = Vec::with_capacity(4 + len);
        out.extend_from_slice(&(len as u32).to_le_bytes());
        out.extend_from_slice(&head);
        out.extend_from_slice(&self.body);
        self.body.clear();
        self.count = 0;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framing::encode;

    fn commands(n: usize) -> Vec<Command> {
        (0..n)
            .map(|i| match i % 3 {
                0 => Command::Vertex {
                    v: [i as f32, -1.5, 2.0, 1.0],
                },
                1 => Command::Color {
                    c: [0.25, 0.5, 0.75, 1.0],
                },
                _ => Command::Enable {
                    cap: 0x0B71 + i as u32,
                },
            })
            .collect()
    }

    #[test]
    fn frames_equal_the_encoded_message() {
        let mut e = BatchEncoder::default();
        for (ctx, n) in [(1u32, 0usize), (7, 1), (300, 5), (1 << 20, 200)] {
            let cmds = commands(n);
            for c in &cmds {
                e.push(c).unwrap();
            }
            assert_eq!(e.len(), n);
            let want = encode(&ClientMessage::Batch {
                ctx,
                commands: cmds,
            })
            .unwrap();
            assert_eq!(e.frame(ctx).unwrap(), want, "ctx {ctx}, {n} commands");
            assert!(e.is_empty() && e.bytes() == 0);
        }
    }

    #[test]
    fn varints_are_postcards() {
        for v in [0u64, 1, 127, 128, 300, 16383, 16384, u32::MAX as u64] {
            let mut out = Vec::new();
            varint(v, &mut out);
            assert_eq!(out, postcard::to_allocvec(&(v as u32)).unwrap(), "{v}");
        }
    }
}
