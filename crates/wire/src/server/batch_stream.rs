//! A `Batch` executed as it is decoded: each command runs straight from the message's bytes,
//! without a `Vec<Command>` in between (decoding the whole vector first, then moving each
//! command out of it, cost a remote immediate-mode stream a third of the server's time), and
//! the attribute commands of immediate mode skip serde altogether (`attribs`). The bytes are
//! validated as the generic decoder validates them: the command count is capped, each command
//! must decode, and no byte may follow the last; a batch that breaks a rule is a protocol
//! error (the commands before the bad one have run, on a connection that is then closed).

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::OnceLock;

use gl::{Command, Context, GlError};

use super::contexts::{Contexts, Refusal};
use crate::attribs::{self, Attrib};
use crate::message::{error_code, ClientMessage, MAX_BATCH_COMMANDS};

fn malformed(why: String) -> Refusal {
    (error_code::MALFORMED, why)
}

/// Whether `payload` is a `Batch` message (its first byte is that variant's index).
pub(crate) fn is_batch(payload: &[u8]) -> bool {
    static TAG: OnceLock<u8> = OnceLock::new();
    let tag = TAG.get_or_init(|| {
        let empty = ClientMessage::Batch {
            ctx: 0,
            commands: Vec::new(),
        };
        postcard::to_allocvec(&empty).map_or(0xFF, |b| b[0])
    });
    payload.first() == Some(tag)
}

/// A varint (u32 or u64: postcard's integers and lengths) and the rest of the bytes.
fn varint(b: &[u8]) -> Result<(u64, &[u8]), Refusal> {
    let mut v: u64 = 0;
    for (i, &byte) in b.iter().enumerate().take(10) {
        v |= u64::from(byte & 0x7F) << (7 * i);
        if byte & 0x80 == 0 {
            return Ok((v, &b[i + 1..]));
        }
    }
    Err(malformed("bad varint in a batch".into()))
}

impl Contexts {
    /// Runs the `Batch` message `payload` (see the module docs).
    pub(crate) fn run_batch(&mut self, payload: &[u8]) -> Result<(), Refusal> {
        let (ctx, rest) = varint(&payload[1..])?;
        let ctx = u32::try_from(ctx).map_err(|_| malformed("batch context id".into()))?;
        let (n, rest) = varint(rest)?;
        if n > MAX_BATCH_COMMANDS as u64 {
            return Err(malformed(format!(
                "batch of {n} commands exceeds {MAX_BATCH_COMMANDS}"
            )));
        }
        self.switch_to(ctx);
        let c = self.get(ctx)?;
        let rest = execute_bytes(&mut c.gl, rest, n as usize).map_err(malformed)?;
        if !rest.is_empty() {
            return Err(malformed(format!(
                "{} bytes after the last command of a batch",
                rest.len()
            )));
        }
        Ok(())
    }
}

/// Decodes and runs `n` commands from `bytes`, returning the bytes after them. A panic in the
/// GL is contained as in `contexts::execute_all` (GL_OUT_OF_MEMORY, the rest still runs).
fn execute_bytes<'a>(ctx: &mut Context, mut bytes: &'a [u8], n: usize) -> Result<&'a [u8], String> {
    let mut left = n;
    loop {
        let run = catch_unwind(AssertUnwindSafe(|| -> Result<(), String> {
            while left > 0 {
                left -= 1;
                if let Some((a, used)) = attribs::decode(bytes) {
                    bytes = &bytes[used..];
                    match a {
                        Attrib::Vertex(v) => ctx.vertex(v),
                        Attrib::Color(c) => ctx.color(c),
                        Attrib::Normal(n) => ctx.normal(n),
                        Attrib::TexCoord(unit, t) => ctx.tex_coord(unit, t),
                    }
                } else {
                    let (cmd, rest) = postcard::take_from_bytes::<Command>(bytes)
                        .map_err(|e| format!("command {} of a batch: {e}", n - left))?;
                    bytes = rest;
                    ctx.execute(cmd);
                }
            }
            Ok(())
        }));
        match run {
            Ok(r) => return r.map(|()| bytes),
            Err(_) => {
                ctx.discard_partial_primitive();
                ctx.set_error(GlError::OutOfMemory);
            }
        }
    }
}
