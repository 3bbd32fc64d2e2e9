//! One client's connection, on its own thread: admission (TLS, the peer's uid), handshake
//! (version, token), then messages in order until Goodbye, end of stream, an idle timeout or
//! a protocol error (answered with `ServerMessage::Error`, then the connection is closed;
//! other clients are not affected). Nothing of a client is decoded past its hello before it
//! is admitted and authenticated (`docs/SECURITY.md`).

use std::io::{self, BufReader, Read, Write};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::addr::Stream;
use crate::error::WireError;
use crate::framing::{decode, read_payload_limited, write_message};
use crate::handshake::{answer, read_client_hello, status, write_server_hello, ServerHello};
use crate::message::{error_code, ClientMessage, ServerMessage};
use crate::server::batch_stream::is_batch;
use crate::server::contexts::Contexts;
use crate::server::frames::Outgoing;
use crate::server::listen::Accepted;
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
pub(crate) fn serve(id: u64, a: Accepted, config: &ServerConfig) {
    let end = match run(a, config) {
        Ok(how) => how,
        Err(e) => e,
    };
    log(&format!("client {id} disconnected: {end}"));
}

fn send_error(w: &mut impl Write, code: u32, message: &str) {
    let _ = write_message(
        w,
        &ServerMessage::Error {
            code,
            message: message.to_string(),
        },
    );
}

/// How long admission and the handshake may take (a client that connects and says nothing
/// holds a thread this long at most).
const HANDSHAKE_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(10);

/// Answers the hello of a client that is refused before its handshake is judged (`status`,
/// `reason`), having read the hello when it is one (so the client reads the answer rather
/// than a reset connection).
fn refuse(stream: &mut BufReader<Stream>, status: u8, reason: &str) {
    let _ = read_client_hello(stream);
    let _ = write_server_hello(
        stream.get_mut(),
        &ServerHello {
            version: crate::VERSION,
            features: 0,
            status,
            reason: reason.into(),
        },
    );
}

/// Admission: a Unix peer's uid must be the server's or allowed (`--allow-uid`); a TLS
/// listener's client runs the TLS handshake, a clear hello gets `TLS_REQUIRED`; a plain TCP
/// listener refuses a TLS hello. The stream to speak on, or why the client was refused.
fn admit(a: Accepted, config: &ServerConfig) -> Result<Stream, String> {
    if let Stream::Unix(_) = a.stream {
        let own = rustix::process::getuid().as_raw();
        let allowed = a
            .uid
            .is_some_and(|u| u == own || config.allow_uids.contains(&u));
        if !allowed {
            let why = match a.uid {
                Some(u) => format!("uid {u} may not use this server (softgl serve --allow-uid)"),
                None => "the peer's uid cannot be read".to_string(),
            };
            refuse(&mut BufReader::new(a.stream), status::UNAVAILABLE, &why);
            return Err(format!("refused: {why}"));
        }
        return Ok(a.stream);
    }
    let Stream::Tcp(tcp) = a.stream else {
        return Ok(a.stream);
    };
    let mut first = [0u8; 1];
    let tls_hello = match tcp.peek(&mut first) {
        Ok(1) => first[0] == crate::tls::TLS_HANDSHAKE,
        Ok(_) => return Err("closed the connection before its hello".into()),
        Err(e) => return Err(format!("i/o error before the hello: {e}")),
    };
    match (&a.tls, tls_hello) {
        (Some(tls), true) => crate::tls::accept(tcp, tls)
            .map(|s| Stream::TlsServer(Box::new(s)))
            .map_err(|e| format!("refused: {e}")),
        (Some(_), false) => {
            let why = "this server speaks TLS on TCP: set SOFTGL_TLS_CA=FILE (its certificate \
                       or CA) or SOFTGL_TLS=1 (the system's roots)";
            refuse(
                &mut BufReader::new(Stream::Tcp(tcp)),
                status::TLS_REQUIRED,
                why,
            );
            Err("refused: a client spoke in the clear to a TLS listener".into())
        }
        (None, true) => Err("refused: a TLS hello on a plain (--insecure) listener".into()),
        (None, false) => Ok(Stream::Tcp(tcp)),
    }
}

/// A client past the server's `max_clients`: admitted as any (TLS, uid), its hello answered
/// with status UNAVAILABLE, then closed; logs one line.
pub(crate) fn refuse_full(id: u64, a: Accepted, config: &ServerConfig) {
    let _ = a.stream.set_read_timeout(Some(HANDSHAKE_TIMEOUT));
    let _ = a.stream.set_write_timeout(Some(HANDSHAKE_TIMEOUT));
    let why = format!(
        "the server is full: {} clients are served (softgl serve --max-clients)",
        config.max_clients
    );
    if let Ok(stream) = admit(a, config) {
        refuse(&mut BufReader::new(stream), status::UNAVAILABLE, &why);
    }
    log(&format!("client {id} disconnected: refused: {why}"));
}

/// Ok(how the client left) or Err(why it was dropped), as log text.
fn run(a: Accepted, config: &ServerConfig) -> Result<String, String> {
    a.stream
        .set_read_timeout(Some(HANDSHAKE_TIMEOUT))
        .and_then(|_| a.stream.set_write_timeout(Some(HANDSHAKE_TIMEOUT)))
        .map_err(|e| format!("socket setup: {e}"))?;
    let stream = admit(a, config)?;
    let mut reader = BufReader::new(stream);
    converse(&mut reader, config, |s: &Stream| {
        s.set_read_timeout(config.idle_timeout)?;
        s.set_write_timeout(config.idle_timeout)
    })
}

/// The conversation with an admitted client on any byte stream: its hello judged, then its
/// messages until it leaves or is dropped (`accepted` runs on the stream once its hello was
/// accepted: the socket's idle timeouts). Ok(how the client left) or Err(why it was dropped).
pub(crate) fn converse<S: Read + Write>(
    reader: &mut BufReader<S>,
    config: &ServerConfig,
    accepted: impl FnOnce(&S) -> io::Result<()>,
) -> Result<String, String> {
    let hello = match read_client_hello(reader) {
        Ok(h) => h,
        Err(e @ WireError::BadMagic(_)) => {
            let _ = write_server_hello(
                reader.get_mut(),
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
    let ans = answer(&hello, config.token.as_deref());
    write_server_hello(reader.get_mut(), &ans).map_err(|e| format!("handshake: {e}"))?;
    if ans.status != status::OK {
        return Err(format!("handshake refused: {}", ans.reason));
    }
    accepted(reader.get_ref()).map_err(|e| format!("socket setup: {e}"))?;

    let raw_tiles = ans.features & crate::handshake::features::RAW_TILES != 0;
    let mut contexts = Contexts::new(raw_tiles, config.limits);
    // Reused from message to message (`read_payload_into`).
    let mut buf = Vec::new();
    loop {
        let read =
            read_payload_limited(reader, &mut buf, config.max_message).and_then(|n| match n {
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
                send_error(reader.get_mut(), error_code::TIMEOUT, "idle timeout");
                return Err("idle timeout".into());
            }
            Err(WireError::Io(e)) => return Err(format!("i/o error: {e}")),
            Err(e) => {
                let text = e.to_string();
                send_error(reader.get_mut(), error_code::MALFORMED, &text);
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
            Ok(Some(reply)) => match send(reader.get_mut(), reply) {
                Ok(()) => {}
                Err(WireError::TooLarge(n)) => {
                    let text = format!("answer of {n} bytes exceeds the message limit");
                    send_error(reader.get_mut(), error_code::SERVER, &text);
                    return Err(text);
                }
                Err(e) => return Err(format!("i/o error: {e}")),
            },
            Err((code, text)) => {
                send_error(reader.get_mut(), code, &text);
                return Err(format!("protocol error: {text}"));
            }
        }
    }
}

/// Writes one answer.
fn send(w: &mut impl Write, answer: Outgoing) -> Result<(), WireError> {
    match answer {
        Outgoing::Message(m) => write_message(w, &m),
        Outgoing::Encoded(bytes) => Ok(w.write_all(&bytes)?),
    }
}
