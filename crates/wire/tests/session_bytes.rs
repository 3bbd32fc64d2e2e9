//! A whole server session fed arbitrary bytes (issue #16, bad input): a valid session (hello,
//! contexts, a surface, draws, frames, requests, goodbye) damaged at random (bytes flipped,
//! cut short, spliced, garbage frames between) and pure garbage after a good hello. Whatever
//! comes, the session ends (no panic, no hang), answers with a server hello first, and a
//! valid session still renders its frame. This is the short arbitrary-bytes test that
//! `scripts/test.sh` runs; `fuzz/` has the long one (cargo fuzz).

use gl::enums::*;
use gl::Command;
use proptest::prelude::*;
use wire::framing::encode;
use wire::handshake::{write_client_hello, ClientHello};
use wire::server::{session_over_bytes, ClientLimits, ServerConfig};
use wire::{ClientMessage, ContextConfig, FrameBuffer};

fn config() -> ServerConfig {
    ServerConfig {
        limits: ClientLimits {
            max_contexts: 4,
            max_framebuffer_bytes: 4 << 20,
        },
        ..ServerConfig::default()
    }
}

/// A blue clear and a white triangle.
fn triangle() -> Vec<Command> {
    let mut c = vec![
        Command::ClearColor {
            c: [0.0, 0.0, 1.0, 1.0],
        },
        Command::Clear {
            mask: GL_COLOR_BUFFER_BIT,
        },
        Command::Begin { mode: GL_TRIANGLES },
    ];
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)] {
        c.push(Command::Vertex {
            v: [x, y, 0.0, 1.0],
        });
    }
    c.push(Command::End);
    c
}

/// A session a good client could send.
fn valid_session() -> Vec<u8> {
    let mut out = Vec::new();
    write_client_hello(&mut out, &ClientHello::new(0)).unwrap();
    let config = ContextConfig::default();
    let msgs = vec![
        ClientMessage::CreateContext {
            id: 1,
            width: 32,
            height: 16,
            config,
            share: None,
        },
        ClientMessage::Batch {
            ctx: 1,
            commands: triangle(),
        },
        ClientMessage::ReadFrame {
            ctx: 1,
            seq: 1,
            buffer: FrameBuffer::Front,
        },
        ClientMessage::CreateSurface {
            id: 3,
            width: 16,
            height: 16,
            config,
        },
        ClientMessage::BindSurfaces {
            ctx: 1,
            draw: 3,
            read: 3,
        },
        ClientMessage::Request {
            ctx: 1,
            seq: 2,
            command: Command::GetError,
        },
        ClientMessage::SwapSurface { id: 3, seq: 3 },
        ClientMessage::Goodbye,
    ];
    for m in &msgs {
        out.extend(encode(m).unwrap());
    }
    out
}

/// The session ended, and what the server wrote starts with its hello (it writes nothing
/// to a client that did not send a whole hello).
fn survives(input: &[u8]) -> (Result<String, String>, Vec<u8>) {
    let (end, out) = session_over_bytes(input, &config());
    if !out.is_empty() {
        assert!(out.len() >= 21, "a short server hello: {end:?}");
        assert_eq!(&out[..8], &wire::MAGIC);
    }
    (end, out)
}

/// The framed messages after the server's hello: their count.
fn messages(out: &[u8]) -> usize {
    let reason = u16::from_le_bytes([out[19], out[20]]) as usize;
    let mut at = 21 + reason;
    let mut n = 0;
    while at + 4 <= out.len() {
        at += 4 + u32::from_le_bytes(out[at..at + 4].try_into().unwrap()) as usize;
        n += 1;
    }
    assert_eq!(at, out.len(), "whole frames");
    n
}

#[test]
fn a_valid_session_renders() {
    // scripts/fuzz.sh seeds the session target with it.
    if let Some(p) = std::env::var_os("SOFTGL_WRITE_SEED") {
        std::fs::write(p, valid_session()).unwrap();
    }
    let (end, out) = survives(&valid_session());
    assert_eq!(end, Ok("goodbye".to_string()));
    assert_eq!(out[18], wire::handshake::status::OK);
    // A frame, a reply and a frame.
    assert_eq!(messages(&out), 3);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1024, .. ProptestConfig::default() })]

    #[test]
    fn damaged_sessions_end_cleanly(
        flips in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 0..8),
        cut in any::<prop::sample::Index>(),
        garbage in proptest::collection::vec(any::<u8>(), 0..64),
        at in any::<prop::sample::Index>(),
    ) {
        let mut s = valid_session();
        for (i, b) in &flips {
            let i = i.index(s.len());
            s[i] ^= b;
        }
        let splice = at.index(s.len());
        s.splice(splice..splice, garbage);
        s.truncate(cut.index(s.len() + 1));
        let _ = survives(&s);
    }

    #[test]
    fn garbage_after_a_good_hello_ends_cleanly(
        frames in proptest::collection::vec(proptest::collection::vec(any::<u8>(), 0..48), 0..6),
    ) {
        let mut s = Vec::new();
        write_client_hello(&mut s, &ClientHello::new(0)).unwrap();
        for f in &frames {
            s.extend((f.len() as u32).to_le_bytes());
            s.extend(f);
        }
        let (end, out) = survives(&s);
        prop_assert_eq!(out[18], wire::handshake::status::OK);
        prop_assert!(end.is_ok() || end.as_ref().is_err_and(|e| e.contains("protocol error")),
            "{:?}", end);
    }
}
