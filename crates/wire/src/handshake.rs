//! The handshake: the first bytes each side sends, before any framed message. It is a fixed
//! little-endian layout written by hand (not postcard) so that a client in any language can
//! produce and check it with a few lines, and so that a peer speaking something else is
//! rejected on its first eight bytes (`docs/WIRE.md`, "Handshake").
//!
//! ```text
//! client hello: magic[8] version:u16 features:u64 auth_method:u8 auth_len:u16 auth[auth_len]
//! server hello: magic[8] version:u16 features:u64 status:u8 reason_len:u16 reason[reason_len]
//! ```

use std::io::{Read, Write};

use crate::error::{Result, WireError};

/// First eight bytes of both hellos.
pub const MAGIC: [u8; 8] = *b"SOFTGLW\0";

/// The protocol version this crate speaks.
pub const VERSION: u16 = 1;

/// Feature bits a client may ask for.
pub mod features {
    /// Frames may carry uncompressed tiles (`TileEncoding::Raw`): for a client on the same
    /// machine (a Unix socket, loopback TCP), where copying bytes is cheaper than LZ4.
    pub const RAW_TILES: u64 = 1;
}

/// Feature bits this implementation understands (the others are reserved; a server accepts
/// the intersection of what the client asks and what it knows).
pub const SUPPORTED_FEATURES: u64 = features::RAW_TILES;

/// `auth_method` 0: no authentication (the only method until TLS and authentication arrive).
pub const AUTH_NONE: u8 = 0;

/// Server hello status codes.
pub mod status {
    pub const OK: u8 = 0;
    pub const VERSION_UNSUPPORTED: u8 = 1;
    pub const AUTH_REFUSED: u8 = 2;
    pub const BAD_HELLO: u8 = 3;
}

/// What the client sends first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClientHello {
    pub version: u16,
    pub features: u64,
    pub auth_method: u8,
    /// At most `u16::MAX` bytes.
    pub auth: Vec<u8>,
}

impl ClientHello {
    /// A hello for this crate's version, asking for `features`, without authentication.
    pub fn new(features: u64) -> Self {
        ClientHello {
            version: VERSION,
            features,
            auth_method: AUTH_NONE,
            auth: Vec::new(),
        }
    }
}

/// The server's answer to a [`ClientHello`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ServerHello {
    pub version: u16,
    /// The features both sides will use.
    pub features: u64,
    /// One of [`status`]; anything but OK is followed by the server closing the connection.
    pub status: u8,
    /// Why, when `status` is not OK (UTF-8, at most `u16::MAX` bytes).
    pub reason: String,
}

fn bytes_with_len(out: &mut Vec<u8>, b: &[u8]) -> Result<()> {
    let n = u16::try_from(b.len())
        .map_err(|_| WireError::Protocol(format!("{} bytes do not fit a u16 length", b.len())))?;
    out.extend_from_slice(&n.to_le_bytes());
    out.extend_from_slice(b);
    Ok(())
}

fn read_array<const N: usize>(r: &mut impl Read) -> Result<[u8; N]> {
    let mut b = [0u8; N];
    r.read_exact(&mut b)?;
    Ok(b)
}

/// Reads magic, version and features, checking the magic (the version is the caller's to judge).
fn read_head(r: &mut impl Read) -> Result<(u16, u64)> {
    let magic: [u8; 8] = read_array(r)?;
    if magic != MAGIC {
        return Err(WireError::BadMagic(magic));
    }
    let version = u16::from_le_bytes(read_array(r)?);
    let features = u64::from_le_bytes(read_array(r)?);
    Ok((version, features))
}

/// Reads a u16 length and that many bytes (at most 64 KiB, so allocating it is bounded).
fn read_with_len(r: &mut impl Read) -> Result<Vec<u8>> {
    let n = u16::from_le_bytes(read_array(r)?) as usize;
    let mut b = vec![0u8; n];
    r.read_exact(&mut b)?;
    Ok(b)
}

fn head(version: u16, features: u64) -> Vec<u8> {
    let mut out = Vec::with_capacity(32);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&version.to_le_bytes());
    out.extend_from_slice(&features.to_le_bytes());
    out
}

pub fn write_client_hello(w: &mut impl Write, h: &ClientHello) -> Result<()> {
    let mut out = head(h.version, h.features);
    out.push(h.auth_method);
    bytes_with_len(&mut out, &h.auth)?;
    w.write_all(&out)?;
    w.flush()?;
    Ok(())
}

/// Reads a client hello. Any version is returned (the server answers an unknown one with
/// [`status::VERSION_UNSUPPORTED`]); a wrong magic or a short stream is an error.
pub fn read_client_hello(r: &mut impl Read) -> Result<ClientHello> {
    let (version, features) = read_head(r)?;
    let [auth_method] = read_array(r)?;
    let auth = read_with_len(r)?;
    Ok(ClientHello {
        version,
        features,
        auth_method,
        auth,
    })
}

pub fn write_server_hello(w: &mut impl Write, h: &ServerHello) -> Result<()> {
    let mut out = head(h.version, h.features);
    out.push(h.status);
    bytes_with_len(&mut out, h.reason.as_bytes())?;
    w.write_all(&out)?;
    w.flush()?;
    Ok(())
}

/// Reads a server hello; a reason that is not UTF-8 is an error.
pub fn read_server_hello(r: &mut impl Read) -> Result<ServerHello> {
    let (version, features) = read_head(r)?;
    let [status] = read_array(r)?;
    let reason = String::from_utf8(read_with_len(r)?)
        .map_err(|_| WireError::Protocol("server hello reason is not UTF-8".into()))?;
    Ok(ServerHello {
        version,
        features,
        status,
        reason,
    })
}

/// The server's side: the answer to `hello` (the caller writes it, then goes on only if its
/// status is OK).
pub fn answer(hello: &ClientHello) -> ServerHello {
    let (status, reason) = if hello.version != VERSION {
        (
            status::VERSION_UNSUPPORTED,
            format!(
                "protocol version {} is not supported (this server speaks {VERSION})",
                hello.version
            ),
        )
    } else if hello.auth_method != AUTH_NONE {
        (
            status::AUTH_REFUSED,
            format!(
                "authentication method {} is not supported (only 0, none)",
                hello.auth_method
            ),
        )
    } else {
        (status::OK, String::new())
    };
    ServerHello {
        version: VERSION,
        features: hello.features & SUPPORTED_FEATURES,
        status,
        reason,
    }
}

/// The client's side: sends `hello`, reads the answer, and fails unless it is OK and of this
/// version. Returns the accepted features.
pub fn client_handshake(stream: &mut (impl Read + Write), hello: &ClientHello) -> Result<u64> {
    write_client_hello(stream, hello)?;
    let answer = read_server_hello(stream)?;
    if answer.status != status::OK {
        return Err(WireError::Refused(answer.status, answer.reason));
    }
    if answer.version != VERSION {
        return Err(WireError::UnsupportedVersion(answer.version));
    }
    Ok(answer.features)
}
