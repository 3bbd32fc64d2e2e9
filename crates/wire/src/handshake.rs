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

/// `auth_method` 0: no authentication (accepted only by a server without a token).
pub const AUTH_NONE: u8 = 0;

/// `auth_method` 1: `auth` is the server's token (`softgl serve --token-file`), compared in
/// constant time before anything else of the client is read.
pub const AUTH_TOKEN: u8 = 1;

/// Server hello status codes.
pub mod status {
    pub const OK: u8 = 0;
    pub const VERSION_UNSUPPORTED: u8 = 1;
    pub const AUTH_REFUSED: u8 = 2;
    pub const BAD_HELLO: u8 = 3;
    /// The listener is TLS and the client spoke in the clear (or the reverse).
    pub const TLS_REQUIRED: u8 = 4;
    /// Refused for a reason of the server's (its client limit, a peer uid not allowed).
    pub const UNAVAILABLE: u8 = 5;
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

    /// The same hello, authenticated by `token` (`AUTH_TOKEN`).
    pub fn with_token(mut self, token: &[u8]) -> Self {
        self.auth_method = AUTH_TOKEN;
        self.auth = token.to_vec();
        self
    }
}

/// A hello asking for `features`, with the token of the environment (`token_from_env`) when
/// it has one.
pub fn hello_from_env(features: u64) -> Result<ClientHello> {
    let hello = ClientHello::new(features);
    Ok(match token_from_env()? {
        Some(t) => hello.with_token(&t),
        None => hello,
    })
}

/// A token as a file holds it: its bytes without trailing whitespace (the newline an editor
/// or `echo` adds). Err for an empty token or a file that cannot be read.
pub fn read_token_file(path: &std::path::Path) -> Result<Vec<u8>> {
    let mut t = std::fs::read(path).map_err(|e| {
        WireError::Protocol(format!(
            "cannot read the token file {}: {e}",
            path.display()
        ))
    })?;
    while t.last().is_some_and(|b| b.is_ascii_whitespace()) {
        t.pop();
    }
    if t.is_empty() {
        return Err(WireError::Protocol(format!(
            "the token file {} is empty",
            path.display()
        )));
    }
    if t.len() > u16::MAX as usize {
        return Err(WireError::Protocol(format!(
            "the token in {} is longer than {} bytes",
            path.display(),
            u16::MAX
        )));
    }
    Ok(t)
}

/// The token a client sends, from its environment: `SOFTGL_TOKEN` (the token itself), else
/// `SOFTGL_TOKEN_FILE` (a file holding it, see [`read_token_file`]); Ok(None) with neither.
pub fn token_from_env() -> Result<Option<Vec<u8>>> {
    if let Some(t) = std::env::var_os("SOFTGL_TOKEN").filter(|t| !t.is_empty()) {
        return Ok(Some(
            std::os::unix::ffi::OsStrExt::as_bytes(t.as_os_str()).to_vec(),
        ));
    }
    match std::env::var_os("SOFTGL_TOKEN_FILE").filter(|t| !t.is_empty()) {
        Some(p) => read_token_file(std::path::Path::new(&p)).map(Some),
        None => Ok(None),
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
/// status is OK). With a `token`, the hello must carry it (`AUTH_TOKEN`, compared in
/// constant time); without one, only `AUTH_NONE` is accepted.
pub fn answer(hello: &ClientHello, token: Option<&[u8]>) -> ServerHello {
    let (status, reason) = if hello.version != VERSION {
        (
            status::VERSION_UNSUPPORTED,
            format!(
                "protocol version {} is not supported (this server speaks {VERSION})",
                hello.version
            ),
        )
    } else if let Some(token) = token {
        let given = hello.auth_method == AUTH_TOKEN;
        // Constant time in the token's bytes: a wrong guess says nothing of how much was
        // right.
        let right = given && bool::from(subtle::ConstantTimeEq::ct_eq(&hello.auth[..], token));
        if right {
            (status::OK, String::new())
        } else if given {
            (status::AUTH_REFUSED, "wrong token".to_string())
        } else {
            (
                status::AUTH_REFUSED,
                "this server needs a token (set SOFTGL_TOKEN or SOFTGL_TOKEN_FILE)".to_string(),
            )
        }
    } else if hello.auth_method != AUTH_NONE {
        (
            status::AUTH_REFUSED,
            format!(
                "authentication method {} is not accepted: this server has no token",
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
