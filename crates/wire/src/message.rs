//! The messages after the handshake. Their encoding is postcard's serde encoding of these
//! enums (`docs/WIRE.md` gives it byte for byte): the variant index is the order of the
//! variants here, so **variants are only ever appended** (the WIRE.md tables are checked
//! against this order by `tests/wire_doc.rs`).
//!
//! GL errors are not protocol errors: a failing command records its error in the context
//! (glGetError, asked with a `Request`); [`ServerMessage::Error`] is for a client that breaks
//! the protocol, and ends its connection.

use gl::{Command, FramebufferConfig, Reply};
use serde::{Deserialize, Serialize};

/// Most commands one `Batch` may hold. A command's in-memory size is larger than its shortest
/// encoding (a one-byte `End`), so this bounds what decoding a batch allocates
/// (`MAX_BATCH_COMMANDS * size_of::<Command>()`); a client splits longer runs.
pub const MAX_BATCH_COMMANDS: usize = 1 << 18;

/// The buffers of a context's framebuffer (besides its 8-bit red, green and blue), as
/// `gl::FramebufferConfig` takes them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ContextConfig {
    /// 0 or 8.
    pub alpha_bits: u8,
    /// 0, 16, 24 or 32.
    pub depth_bits: u8,
    /// 0 or 8.
    pub stencil_bits: u8,
    /// Bits per channel of the accumulation buffer: 0 or 16.
    pub accum_bits: u8,
    pub double_buffered: bool,
}

impl Default for ContextConfig {
    /// What `gl::Offscreen::new` has: RGBA8, depth 24, stencil 8, accum 16, single-buffered.
    fn default() -> Self {
        let c = FramebufferConfig::default();
        ContextConfig {
            alpha_bits: c.alpha_bits,
            depth_bits: c.depth_bits,
            stencil_bits: c.stencil_bits,
            accum_bits: c.accum_bits,
            double_buffered: c.double_buffered,
        }
    }
}

impl ContextConfig {
    /// The buffers of a framebuffer configuration (its size aside).
    pub fn of(c: &FramebufferConfig) -> ContextConfig {
        ContextConfig {
            alpha_bits: c.alpha_bits,
            depth_bits: c.depth_bits,
            stencil_bits: c.stencil_bits,
            accum_bits: c.accum_bits,
            double_buffered: c.double_buffered,
        }
    }

    /// The framebuffer configuration of a `width` x `height` drawable, or why these bits are
    /// not one softgl can make.
    pub fn framebuffer(&self, width: u32, height: u32) -> Result<FramebufferConfig, String> {
        let ok = matches!(self.alpha_bits, 0 | 8)
            && matches!(self.depth_bits, 0 | 16 | 24 | 32)
            && matches!(self.stencil_bits, 0 | 8)
            && matches!(self.accum_bits, 0 | 16);
        if !ok {
            return Err(format!("unsupported framebuffer configuration {self:?}"));
        }
        check_size(width, height)?;
        Ok(FramebufferConfig {
            width,
            height,
            depth_bits: self.depth_bits,
            stencil_bits: self.stencil_bits,
            accum_bits: self.accum_bits,
            alpha_bits: self.alpha_bits,
            double_buffered: self.double_buffered,
        })
    }
}

/// Largest drawable side (what the C libraries allow).
pub const MAX_SIZE: u32 = 16384;

/// Sizes are 1..=MAX_SIZE on each side.
pub fn check_size(width: u32, height: u32) -> Result<(), String> {
    if (1..=MAX_SIZE).contains(&width) && (1..=MAX_SIZE).contains(&height) {
        Ok(())
    } else {
        Err(format!(
            "drawable size {width}x{height} is outside 1..={MAX_SIZE}"
        ))
    }
}

/// Which colour buffer a `ReadFrame` reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum FrameBuffer {
    Front,
    Back,
}

/// What a client sends after the handshake.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum ClientMessage {
    /// A context with its own `width` x `height` framebuffer, bound to it at once (viewport and
    /// scissor start at the full size). `share`: an existing context of this connection
    /// whose display lists, textures and buffer objects the new one shares.
    CreateContext {
        id: u32,
        width: u32,
        height: u32,
        config: ContextConfig,
        share: Option<u32>,
    },
    DestroyContext {
        id: u32,
    },
    /// Rebinds the context to a drawable of this size (a new framebuffer, contents undefined,
    /// when the size changes; otherwise nothing happens).
    MakeCurrent {
        id: u32,
        width: u32,
        height: u32,
    },
    /// Commands executed in order; no answer.
    Batch {
        ctx: u32,
        #[serde(deserialize_with = "crate::bounded::commands")]
        commands: Vec<Command>,
    },
    /// One command whose reply the client waits for: answered by `ServerMessage::Reply` with
    /// the same `seq`, after every earlier message is executed.
    Request {
        ctx: u32,
        seq: u32,
        command: Command,
    },
    /// Finishes rendering and answers with `ServerMessage::Frame`: the tiles that changed since
    /// the last frame sent for this context (all of them the first time or after a resize).
    ReadFrame {
        ctx: u32,
        seq: u32,
        buffer: FrameBuffer,
    },
    /// The client is done; the server closes the connection.
    Goodbye,
    /// A drawable of the connection's own (a GLX window, pixmap or pbuffer): a `width` x
    /// `height` framebuffer with `config`'s buffers, that contexts draw into after
    /// `BindSurfaces`. Several contexts may draw into one surface and one context into
    /// several, one after the other, as with GLX drawables.
    CreateSurface {
        id: u32,
        width: u32,
        height: u32,
        config: ContextConfig,
    },
    /// The surface gets this size (contents undefined when it changes); the contexts bound to
    /// it stay bound.
    ResizeSurface {
        id: u32,
        width: u32,
        height: u32,
    },
    /// Forgets the surface's id; contexts bound to it keep drawing into it until rebound.
    DestroySurface {
        id: u32,
    },
    /// Context `ctx` draws into surface `draw` and reads from surface `read`
    /// (glXMakeContextCurrent). The first binding of a context sets its viewport and scissor
    /// box to the draw surface's size, if `CreateContext` did not already.
    BindSurfaces {
        ctx: u32,
        draw: u32,
        read: u32,
    },
    /// Finishes every context drawing into the surface, and answers with
    /// `ServerMessage::Frame` of its colour buffer `buffer`: the tiles that changed since the
    /// last frame sent for this surface.
    ReadSurface {
        id: u32,
        seq: u32,
        buffer: FrameBuffer,
    },
    /// glXSwapBuffers: finishes every context drawing into the surface, makes its back buffer
    /// the front buffer (the back buffer keeps its contents), and answers as `ReadSurface` of
    /// the new front buffer. A single-buffered surface is not swapped.
    SwapSurface {
        id: u32,
        seq: u32,
    },
}

/// Side of the square tiles frames are cut into (the last column and row may be narrower).
pub const FRAME_TILE: u32 = 64;

/// A rectangle of a frame: `x`, `y` from the lower-left corner (GL window coordinates), `data`
/// its `w * h * 4` RGBA8 bytes, rows bottom to top, encoded as `encoding` says.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Tile {
    pub x: u32,
    pub y: u32,
    pub w: u32,
    pub h: u32,
    pub encoding: TileEncoding,
    #[serde(with = "serde_bytes_compat")]
    pub data: Vec<u8>,
}

/// How a tile's bytes are encoded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum TileEncoding {
    /// An LZ4 *block* (no frame header, no size prefix).
    Lz4,
    /// The bytes themselves: only to a client that asked for `features::RAW_TILES`.
    Raw,
}

/// `Vec<u8>` encodes as a length and the bytes in postcard either way; this module only keeps
/// serde from visiting the bytes one by one.
mod serde_bytes_compat {
    use serde::{Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &[u8], s: S) -> Result<S::Ok, S::Error> {
        s.serialize_bytes(v)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<u8>, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Vec<u8>;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("bytes")
            }
            fn visit_bytes<E>(self, v: &[u8]) -> Result<Vec<u8>, E> {
                Ok(v.to_vec())
            }
            fn visit_borrowed_bytes<E>(self, v: &'de [u8]) -> Result<Vec<u8>, E> {
                Ok(v.to_vec())
            }
            fn visit_byte_buf<E>(self, v: Vec<u8>) -> Result<Vec<u8>, E> {
                Ok(v)
            }
        }
        d.deserialize_byte_buf(V)
    }
}

/// What the server sends after the handshake.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum ServerMessage {
    Reply {
        seq: u32,
        reply: Reply,
    },
    Frame {
        seq: u32,
        width: u32,
        height: u32,
        tiles: Vec<Tile>,
    },
    /// A protocol error (one of [`error_code`]); the server closes the connection after it.
    Error {
        code: u32,
        message: String,
    },
}

/// Codes of `ServerMessage::Error`.
pub mod error_code {
    /// The bytes are no message: bad length, bad postcard, trailing bytes.
    pub const MALFORMED: u32 = 1;
    /// A context id that this connection has not created.
    pub const UNKNOWN_CONTEXT: u32 = 2;
    /// `CreateContext` with an id already in use on this connection.
    pub const CONTEXT_EXISTS: u32 = 3;
    /// A size or configuration the server cannot make, or a buffer the context lacks.
    pub const BAD_ARGUMENT: u32 = 4;
    /// The connection was idle longer than the server allows.
    pub const TIMEOUT: u32 = 5;
    /// The server failed on its side (the answer would exceed the message limit, ...).
    pub const SERVER: u32 = 6;
    /// A surface id this connection has not created.
    pub const UNKNOWN_SURFACE: u32 = 7;
    /// `CreateSurface` with an id already in use on this connection.
    pub const SURFACE_EXISTS: u32 = 8;
    /// Past one of the server's limits for a client (contexts, surfaces, framebuffer bytes).
    pub const LIMIT: u32 = 9;
}
