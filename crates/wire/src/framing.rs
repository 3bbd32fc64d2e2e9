//! Framing: after the handshake every message is a `u32` little-endian payload length, then
//! the payload, the postcard encoding of one [`ClientMessage`] or [`ServerMessage`].
//!
//! Reading validates before it allocates: a length above [`MAX_MESSAGE`] is an error without
//! reading further, and the payload buffer grows only as its bytes arrive, to at most twice
//! what came (a peer that announces 64 MiB and sends ten bytes costs 64 KiB, not 64 MiB),
//! never beyond the announced length. postcard then decodes from that slice, so a length prefix inside the
//! payload that claims more than the payload holds fails at the payload's end; the message
//! must use the payload exactly (trailing bytes are an error).

use std::io::{self, Read, Write};

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::error::{Result, WireError};
use crate::message::{ClientMessage, ServerMessage};

/// Largest payload, in bytes.
pub const MAX_MESSAGE: u32 = 64 << 20;

/// A reused payload buffer (`read_payload_into`) longer than this is dropped after its
/// message instead of kept for the next (the one large texture upload does not hold its size
/// for the connection's lifetime).
pub const KEEP_BUFFER: usize = 16 << 20;

/// Bytes a payload's buffer starts with while the payload arrives (it doubles from there).
const READ_CHUNK: usize = 64 << 10;

/// Encodes `msg` as one frame (length and payload); a payload above [`MAX_MESSAGE`] is an
/// error (the caller splits batches; a frame too big to send is a server error).
pub fn encode<T: Serialize>(msg: &T) -> Result<Vec<u8>> {
    let mut out = vec![0u8; 4];
    postcard::serialize_with_flavor(msg, crate::batch::Append(&mut out))?;
    let len = out.len() - 4;
    if len > MAX_MESSAGE as usize {
        return Err(WireError::TooLarge(len as u64));
    }
    out[..4].copy_from_slice(&(len as u32).to_le_bytes());
    Ok(out)
}

/// Writes one frame and flushes.
pub fn write_message<T: Serialize>(w: &mut impl Write, msg: &T) -> Result<()> {
    w.write_all(&encode(msg)?)?;
    w.flush()?;
    Ok(())
}

/// Reads one frame's payload: `Ok(None)` at a clean end of stream (no byte of a new frame),
/// an error for an oversized length or a stream that ends inside the frame.
pub fn read_payload(r: &mut impl Read) -> Result<Option<Vec<u8>>> {
    let mut payload = Vec::new();
    Ok(read_payload_into(r, &mut payload)?.map(|len| {
        payload.truncate(len);
        payload
    }))
}

/// [`read_payload`] into `buf`, reused from message to message: the payload is
/// `buf[..len]` for the `Some(len)` returned (`buf` may be longer, holding bytes of an
/// earlier message past `len`). A buffer already as long as the payload is read into as it
/// is, in as few reads as the stream gives (no allocation, no zeroing); a shorter one grows
/// as the bytes arrive, as [`read_payload`]'s does.
pub fn read_payload_into(r: &mut impl Read, buf: &mut Vec<u8>) -> Result<Option<usize>> {
    read_payload_limited(r, buf, MAX_MESSAGE)
}

/// [`read_payload_into`] with a lower limit than [`MAX_MESSAGE`] (a server's
/// `--max-message`): a longer payload is `TooLarge` without reading on.
pub fn read_payload_limited(
    r: &mut impl Read,
    buf: &mut Vec<u8>,
    limit: u32,
) -> Result<Option<usize>> {
    let mut len = [0u8; 4];
    let mut got = 0;
    while got < 4 {
        match r.read(&mut len[got..]) {
            Ok(0) if got == 0 => return Ok(None),
            Ok(0) => return Err(io::Error::from(io::ErrorKind::UnexpectedEof).into()),
            Ok(n) => got += n,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e.into()),
        }
    }
    let len = u32::from_le_bytes(len);
    if len > limit.min(MAX_MESSAGE) {
        return Err(WireError::TooLarge(len as u64));
    }
    let len = len as usize;
    let mut got = 0;
    while got < len {
        if buf.len() <= got {
            // The buffer doubles as bytes arrive (never past `len`): at most twice what came.
            let more = got.max(READ_CHUNK).min(len - got);
            buf.resize(got + more, 0);
        }
        let end = buf.len().min(len);
        match r.read(&mut buf[got..end]) {
            Ok(0) => return Err(io::Error::from(io::ErrorKind::UnexpectedEof).into()),
            Ok(n) => got += n,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e.into()),
        }
    }
    Ok(Some(len))
}

/// Decodes one message from exactly `payload`.
pub fn decode<T: DeserializeOwned>(payload: &[u8]) -> Result<T> {
    let (msg, rest) = postcard::take_from_bytes(payload)?;
    if !rest.is_empty() {
        return Err(WireError::TrailingBytes(rest.len()));
    }
    Ok(msg)
}

/// Reads one message; `Ok(None)` at a clean end of stream between messages.
pub fn read_message<T: DeserializeOwned>(r: &mut impl Read) -> Result<Option<T>> {
    match read_payload(r)? {
        None => Ok(None),
        Some(p) => decode(&p).map(Some),
    }
}

/// [`read_message`] for the server's side.
pub fn read_client_message(r: &mut impl Read) -> Result<Option<ClientMessage>> {
    read_message(r)
}

/// [`read_message`] for the client's side.
pub fn read_server_message(r: &mut impl Read) -> Result<Option<ServerMessage>> {
    read_message(r)
}
