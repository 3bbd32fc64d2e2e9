//! Everything that can go wrong on the wire, as one error type: I/O (including a peer that
//! closed mid-message), a handshake or frame that breaks the format, a message postcard cannot
//! decode, and an `Error` message the peer sent. Malformed input is always an `Err`, never a
//! panic.

use std::fmt;
use std::io;

/// A wire-protocol failure.
#[derive(Debug)]
pub enum WireError {
    /// The stream failed or ended (an early end is `UnexpectedEof`).
    Io(io::Error),
    /// The peer's hello does not start with [`crate::MAGIC`].
    BadMagic([u8; 8]),
    /// The peer speaks another protocol version.
    UnsupportedVersion(u16),
    /// The server refused the handshake (status, reason).
    Refused(u8, String),
    /// A length prefix above [`crate::MAX_MESSAGE`] (nothing was allocated for it).
    TooLarge(u64),
    /// The payload is no valid postcard encoding of the expected message.
    Decode(postcard::Error),
    /// The payload holds a valid message followed by this many extra bytes.
    TrailingBytes(usize),
    /// A message is well formed but breaks a rule of the protocol (unknown context, bad size,
    /// a reply with the wrong sequence number, a tile outside the frame, ...).
    Protocol(String),
    /// The peer sent an `Error` message (code, message).
    Remote(u32, String),
}

impl fmt::Display for WireError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WireError::Io(e) => write!(f, "i/o: {e}"),
            WireError::BadMagic(m) => write!(f, "bad magic {m:02x?} (not a softgl wire peer)"),
            WireError::UnsupportedVersion(v) => write!(f, "unsupported protocol version {v}"),
            WireError::Refused(s, r) => write!(f, "handshake refused (status {s}): {r}"),
            WireError::TooLarge(n) => {
                write!(
                    f,
                    "message of {n} bytes exceeds the limit (at most {} bytes; a server's \
                     --max-message may be lower)",
                    crate::MAX_MESSAGE
                )
            }
            WireError::Decode(e) => write!(f, "malformed message: {e}"),
            WireError::TrailingBytes(n) => write!(f, "{n} bytes after the message"),
            WireError::Protocol(m) => write!(f, "protocol error: {m}"),
            WireError::Remote(c, m) => write!(f, "server error {c}: {m}"),
        }
    }
}

impl std::error::Error for WireError {}

impl From<io::Error> for WireError {
    fn from(e: io::Error) -> Self {
        WireError::Io(e)
    }
}

impl From<postcard::Error> for WireError {
    fn from(e: postcard::Error) -> Self {
        WireError::Decode(e)
    }
}

pub type Result<T> = std::result::Result<T, WireError>;
