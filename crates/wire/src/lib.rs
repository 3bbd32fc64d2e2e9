//! softgl's wire protocol: the GL command stream between a client (an application, through
//! the C libraries' remote mode) and `softgl serve`, across a Unix socket or TCP. Byte for
//! byte in `docs/WIRE.md`.
//!
//! - [`handshake`]: a fixed little-endian hello each way (magic, version, features, an
//!   authentication slot), hand-written so that any language can speak it.
//! - [`framing`]: every later message is a `u32` LE length and a postcard payload.
//! - [`message`]: the `ClientMessage` / `ServerMessage` enums; commands are `gl::Command`s
//!   and replies `gl::Reply`s, encoded by their serde derives.
//! - [`tiles`]: frames as the LZ4-compressed 64x64 tiles that changed.
//! - [`connection`]: the client's blocking connection; [`server`]: the render server.
//! - [`trace`]: trace files (a recorded client stream); [`replay`]: re-rendering one.
//!
//! The codec is postcard (1.x), as for the command stream in `crates/gl`: serde-native (the
//! encoding is derived from the very types the server executes, so the two cannot disagree),
//! compact (varint integers, zigzag for signed ones, no field names or tags beyond a varint
//! variant index), with a short written specification another language can implement, usable
//! without std (`no_std`-grade: no hidden allocation or I/O), and bounded when decoding: it
//! reads from a byte slice, so a length prefix that claims more than the payload holds fails
//! at the payload's end (serde caps preallocation of a sequence at 1 MiB).
#![forbid(unsafe_code)]

pub mod addr;
pub mod attribs;
pub mod batch;
mod bounded;
pub mod connection;
pub mod error;
pub mod frame_codec;
pub mod framing;
pub mod handshake;
pub mod message;
pub mod replay;
pub mod server;
pub mod tiles;
pub mod tls;
pub mod trace;

pub use addr::Address;
pub use attribs::Attrib;
pub use batch::BatchEncoder;
pub use connection::{Connection, FrameRead, LinkStats};
pub use error::{Result, WireError};
pub use framing::MAX_MESSAGE;
pub use handshake::{features, ClientHello, MAGIC, VERSION};
pub use message::{
    error_code, ClientMessage, ContextConfig, FrameBuffer, ServerMessage, Tile, TileEncoding,
    MAX_BATCH_COMMANDS,
};
pub use replay::{Frame, Replay, Stats};
pub use tiles::Image;
pub use trace::{TraceReader, TraceWriter, TRACE_MAGIC};
