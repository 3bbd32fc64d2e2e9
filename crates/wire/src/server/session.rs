//! One client's connection, on its own thread: handshake, then messages in order until
//! Goodbye, end of stream, an idle timeout or a protocol error (answered with
//! `ServerMessage::Error`, then the connection is closed; other clients are not affected).

use std::io::{self, BufReader, Write};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::addr::Stream;
use crate::error::WireError;
use crate::framing::{decode, read_payload_into, write_message};
use crate::handshake::{answer, read_client_hello, status, write_server_hello, ServerHello};
use crate::message::{error_code, ClientMessage, ServerMessage};
use crate::server::batch_stream::is_batch;
use crate::server::contexts::Contexts;
use crate::server::frames::Outgoing;
use crate::server::{log, ServerConfig};

/// A message as read: a batch still as bytes (the first `len` of the payload buffer),
/// anything else decoded.
enum Incoming {
    Batch(usize),
    Message(ClientMessage),
}

fn timed_out(e: &WireError) -> bool {
    matches!(e, WireError::Io(e) if matches!(e.kind(), io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut))
}

/// Serves one client until it leaves; logs one line when it does.
pub(crate) fn serve(id: u64, stream: Stream, config: &ServerConfig) {
    let end = match run(stream, config) {
        Ok(how) => how,
        Err(e) => e,
    };
    log(&format!("client {id} disconnected: {end}"));
}

fn send_error(w: &mut Stream, code: u32, message: &str) {
    let _ = write_message(
        w,
        &ServerMessage::Error {
            code,
            message: message.to_string(),
        },
    );
}

/// Ok(how the client left) or Err(why it was dropped), as log text.
fn run(stream: Stream, config: &ServerConfig) -> Result<String, String> {
    stream
        .set_read_timeout(config.idle_timeout)
        .and_then(|_| stream.set_write_timeout(config.idle_timeout))
        .map_err(|e| format!("socket setup: {e}"))?;
    let mut writer = stream;
    let mut reader = BufReader::new(writer.try_clone().map_err(|e| e.to_string())?);

    let hello = match read_client_hello(&mut reader) {
        Ok(h) => h,
        Err(e @ WireError::BadMagic(_)) => {
            let _ = write_server_hello(
                &mut writer,
                &ServerHello {
                    version: crate::VERSION,
                    features: 0,
                    status: status::BAD_HELLO,
                    reason: "not a softgl wire hello".into(),
                },
            );
            return Err(format!("handshake: {e}"));
        }
        Err(e) => return Err(format!("handshake: {e}")),
    };
    let ans = answer(&hello);
    write_server_hello(&mut writer, &ans).map_err(|e| format!("handshake: {e}"))?;
    if ans.status != status::OK {
        return Err(format!("handshake refused: {}", ans.reason));
    }

    let mut contexts = Contexts::new(ans.features & crate::handshake::features::RAW_TILES != 0);
    // Reused from message to message (`read_payload_into`).
    let mut buf = Vec::new();
    loop {
        let read = read_payload_into(&mut reader, &mut buf).and_then(|n| match n {
            // A batch runs as it is decoded (`batch_stream`); other messages are decoded whole.
            Some(n) if is_batch(&buf[..n]) => Ok(Some(Incoming::Batch(n))),
            Some(n) => decode::<ClientMessage>(&buf[..n]).map(|m| Some(Incoming::Message(m))),
            None => Ok(None),
        });
        let incoming = match read {
            Ok(Some(Incoming::Message(ClientMessage::Goodbye))) => return Ok("goodbye".into()),
            Ok(Some(m)) => m,
            Ok(None) => return Ok("closed the connection".into()),
            Err(e) if timed_out(&e) => {
                send_error(&mut writer, error_code::TIMEOUT, "idle timeout");
                return Err("idle timeout".into());
            }
            Err(WireError::Io(e)) => return Err(format!("i/o error: {e}")),
            Err(e) => {
                let text = e.to_string();
                send_error(&mut writer, error_code::MALFORMED, &text);
                return Err(format!("protocol error: {text}"));
            }
        };
        let answer = catch_unwind(AssertUnwindSafe(|| match incoming {
            Incoming::Batch(n) => contexts.run_batch(&buf[..n]).map(|()| None),
            Incoming::Message(m) => contexts.handle(m),
        }))
        .unwrap_or_else(|_| Err((error_code::SERVER, "internal server error".into())));
        if buf.len() > crate::framing::KEEP_BUFFER {
            buf = Vec::new();
        }
        match answer {
            Ok(None) => {}
            Ok(Some(reply)) => match send(&mut writer, reply) {
                Ok(()) => {}
                Err(WireError::TooLarge(n)) => {
                    let text = format!("answer of {n} bytes exceeds the message limit");
                    send_error(&mut writer, error_code::SERVER, &text);
                    return Err(text);
                }
                Err(e) => return Err(format!("i/o error: {e}")),
            },
            Err((code, text)) => {
                send_error(&mut writer, code, &text);
                return Err(format!("protocol error: {text}"));
            }
        }
    }
}

/// Writes one answer.
fn send(w: &mut Stream, answer: Outgoing) -> Result<(), WireError> {
    match answer {
        Outgoing::Message(m) => write_message(w, &m),
        Outgoing::Encoded(bytes) => Ok(w.write_all(&bytes)?),
    }
}
