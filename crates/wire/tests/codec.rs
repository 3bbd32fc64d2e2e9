//! The codec: messages of every kind survive encoding and decoding; every malformed input
//! (bad magic, unknown version, oversized or truncated frames, trailing bytes, damaged
//! payloads, overlong batches) is an `Err`, never a panic.

use std::io::Cursor;
use std::sync::Arc;

use gl::{Command, Reply};
use proptest::prelude::*;
use wire::framing::{decode, encode, read_client_message, read_payload, read_server_message};
use wire::handshake::{
    self, read_client_hello, read_server_hello, write_client_hello, write_server_hello,
    ClientHello, ServerHello,
};
use wire::{
    ClientMessage, ContextConfig, FrameBuffer, ServerMessage, Tile, TileEncoding, WireError,
};

fn command() -> impl Strategy<Value = Command> {
    prop_oneof![
        any::<u32>().prop_map(|mode| Command::Begin { mode }),
        Just(Command::End),
        any::<[f32; 4]>().prop_map(|v| Command::Vertex { v }),
        any::<[f32; 4]>().prop_map(|c| Command::Color { c }),
        any::<u32>().prop_map(|mask| Command::Clear { mask }),
        any::<f64>().prop_map(|d| Command::ClearDepth { d }),
        any::<i32>().prop_map(|s| Command::ClearStencil { s }),
        any::<u32>().prop_map(|pname| Command::GetIntegerv { pname }),
        prop::collection::vec(any::<u32>(), 0..20).prop_map(|l| Command::CallLists {
            lists: Arc::from(l)
        }),
        prop::collection::vec(any::<u32>(), 0..20)
            .prop_map(|textures| Command::DeleteTextures { textures }),
        (any::<i32>(), any::<i32>(), any::<i32>(), any::<i32>())
            .prop_map(|(x, y, w, h)| Command::Viewport { x, y, w, h }),
    ]
}

fn reply() -> impl Strategy<Value = Reply> {
    prop_oneof![
        Just(Reply::None),
        any::<bool>().prop_map(Reply::Bool),
        any::<i32>().prop_map(Reply::Int),
        any::<u32>().prop_map(Reply::Uint),
        prop::collection::vec(any::<bool>(), 0..8).prop_map(Reply::Bools),
        prop::collection::vec(any::<i32>(), 0..8).prop_map(Reply::Ints),
        prop::collection::vec(any::<u32>(), 0..8).prop_map(Reply::Uints),
        prop::collection::vec(any::<f32>(), 0..8).prop_map(Reply::Floats),
        prop::collection::vec(any::<f64>(), 0..8).prop_map(Reply::Doubles),
        prop::collection::vec(any::<u8>(), 0..40).prop_map(Reply::Bytes),
        ".{0,12}".prop_map(Reply::Str),
        any::<u64>().prop_map(Reply::Pointer),
        (any::<i32>(), prop::collection::vec(any::<f32>(), 0..8))
            .prop_map(|(count, data)| Reply::Feedback { count, data }),
        (any::<i32>(), prop::collection::vec(any::<u32>(), 0..8))
            .prop_map(|(count, data)| Reply::Select { count, data }),
    ]
}

fn config() -> impl Strategy<Value = ContextConfig> {
    (
        any::<u8>(),
        any::<u8>(),
        any::<u8>(),
        any::<u8>(),
        any::<bool>(),
    )
        .prop_map(
            |(alpha_bits, depth_bits, stencil_bits, accum_bits, double_buffered)| ContextConfig {
                alpha_bits,
                depth_bits,
                stencil_bits,
                accum_bits,
                double_buffered,
            },
        )
}

fn client_message() -> impl Strategy<Value = ClientMessage> {
    prop_oneof![
        (
            any::<u32>(),
            any::<u32>(),
            any::<u32>(),
            config(),
            any::<Option<u32>>()
        )
            .prop_map(
                |(id, width, height, config, share)| ClientMessage::CreateContext {
                    id,
                    width,
                    height,
                    config,
                    share
                }
            ),
        any::<u32>().prop_map(|id| ClientMessage::DestroyContext { id }),
        (any::<u32>(), any::<u32>(), any::<u32>())
            .prop_map(|(id, width, height)| ClientMessage::MakeCurrent { id, width, height }),
        (any::<u32>(), prop::collection::vec(command(), 0..12))
            .prop_map(|(ctx, commands)| ClientMessage::Batch { ctx, commands }),
        (any::<u32>(), any::<u32>(), command())
            .prop_map(|(ctx, seq, command)| ClientMessage::Request { ctx, seq, command }),
        (any::<u32>(), any::<u32>(), any::<bool>()).prop_map(|(ctx, seq, b)| {
            ClientMessage::ReadFrame {
                ctx,
                seq,
                buffer: if b {
                    FrameBuffer::Back
                } else {
                    FrameBuffer::Front
                },
            }
        }),
        Just(ClientMessage::Goodbye),
    ]
}

fn server_message() -> impl Strategy<Value = ServerMessage> {
    let tile = (
        any::<u32>(),
        any::<u32>(),
        any::<u32>(),
        any::<u32>(),
        any::<bool>(),
        prop::collection::vec(any::<u8>(), 0..30),
    )
        .prop_map(|(x, y, w, h, raw, data)| Tile {
            x,
            y,
            w,
            h,
            encoding: if raw {
                TileEncoding::Raw
            } else {
                TileEncoding::Lz4
            },
            data,
        });
    prop_oneof![
        (any::<u32>(), reply()).prop_map(|(seq, reply)| ServerMessage::Reply { seq, reply }),
        (
            any::<u32>(),
            any::<u32>(),
            any::<u32>(),
            prop::collection::vec(tile, 0..4)
        )
            .prop_map(|(seq, width, height, tiles)| ServerMessage::Frame {
                seq,
                width,
                height,
                tiles
            }),
        (any::<u32>(), ".{0,20}")
            .prop_map(|(code, message)| ServerMessage::Error { code, message }),
    ]
}

/// Reading `bytes` as one frame fails (never panics, never returns a message).
fn assert_client_err(bytes: &[u8]) {
    let r = read_client_message(&mut Cursor::new(bytes));
    assert!(r.is_err(), "{} bytes gave {r:?}", bytes.len());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn client_messages_round_trip(msg in client_message()) {
        let bytes = encode(&msg).unwrap();
        prop_assert_eq!(u32::from_le_bytes(bytes[..4].try_into().unwrap()) as usize, bytes.len() - 4);
        let back = read_client_message(&mut Cursor::new(&bytes)).unwrap().unwrap();
        prop_assert_eq!(&back, &msg);
        prop_assert_eq!(encode(&back).unwrap(), bytes);
    }

    #[test]
    fn server_messages_round_trip(msg in server_message()) {
        let bytes = encode(&msg).unwrap();
        let back = read_server_message(&mut Cursor::new(&bytes)).unwrap().unwrap();
        prop_assert_eq!(back, msg);
    }

    /// A stream cut at any byte inside a frame is an error (at 0 it is a clean end).
    #[test]
    fn truncated_frames_are_errors(msg in client_message()) {
        let bytes = encode(&msg).unwrap();
        prop_assert!(read_client_message(&mut Cursor::new(&bytes[..0])).unwrap().is_none());
        for n in 1..bytes.len() {
            assert_client_err(&bytes[..n]);
        }
    }

    /// The payload cut short under a length that matches the cut (so framing is fine and only
    /// postcard sees the damage) is an error too.
    #[test]
    fn truncated_payloads_are_errors(msg in client_message()) {
        let payload = encode(&msg).unwrap()[4..].to_vec();
        for n in 0..payload.len() {
            prop_assert!(decode::<ClientMessage>(&payload[..n]).is_err());
        }
    }

    #[test]
    fn trailing_bytes_are_errors(msg in server_message(), extra in prop::collection::vec(any::<u8>(), 1..5)) {
        let mut payload = encode(&msg).unwrap()[4..].to_vec();
        payload.extend_from_slice(&extra);
        let r = decode::<ServerMessage>(&payload);
        prop_assert!(matches!(r, Err(WireError::TrailingBytes(n)) if n == extra.len()), "{:?}", r);
    }

    /// Any single damaged byte gives an error or some message, never a panic.
    #[test]
    fn damaged_payloads_do_not_panic(msg in client_message(), at in any::<prop::sample::Index>(), byte in any::<u8>()) {
        let mut payload = encode(&msg).unwrap()[4..].to_vec();
        if !payload.is_empty() {
            let i = at.index(payload.len());
            payload[i] = byte;
        }
        let _ = decode::<ClientMessage>(&payload);
    }

    #[test]
    fn random_bytes_do_not_panic(bytes in prop::collection::vec(any::<u8>(), 0..64)) {
        let _ = read_client_message(&mut Cursor::new(&bytes));
        let _ = read_server_message(&mut Cursor::new(&bytes));
        let _ = read_client_hello(&mut Cursor::new(&bytes));
        let _ = read_server_hello(&mut Cursor::new(&bytes));
    }
}

#[test]
fn oversized_length_is_an_error_without_reading_on() {
    let mut bytes = (wire::MAX_MESSAGE + 1).to_le_bytes().to_vec();
    bytes.extend_from_slice(&[0; 16]);
    let mut cur = Cursor::new(&bytes);
    let r = read_payload(&mut cur);
    assert!(matches!(r, Err(WireError::TooLarge(n)) if n == wire::MAX_MESSAGE as u64 + 1));
    assert_eq!(cur.position(), 4, "nothing after the length was read");
    let r = read_payload(&mut Cursor::new(u32::MAX.to_le_bytes()));
    assert!(matches!(r, Err(WireError::TooLarge(_))));
}

/// A frame announcing the maximum with few bytes behind it fails at the stream's end, having
/// grown its buffer only by what arrived.
#[test]
fn announced_length_is_not_trusted() {
    let mut bytes = wire::MAX_MESSAGE.to_le_bytes().to_vec();
    bytes.extend_from_slice(&[6, 0]);
    let r = read_payload(&mut Cursor::new(&bytes));
    assert!(
        matches!(r, Err(WireError::Io(ref e)) if e.kind() == std::io::ErrorKind::UnexpectedEof)
    );
}

#[test]
fn empty_and_unknown_payloads_are_errors() {
    assert_client_err(&0u32.to_le_bytes());
    // Variant index 7 does not exist.
    assert_client_err(&[1, 0, 0, 0, 7]);
    // A batch whose command count claims more than the payload holds.
    assert_client_err(&[4, 0, 0, 0, 3, 0, 0xff, 0x7f]);
    // A bool that is neither 0 nor 1 (CreateContext's double_buffered; with 1 it decodes).
    let create = |double: u8| [10, 0, 0, 0, 0, 1, 1, 1, 8, 24, 8, 16, double, 0];
    assert!(read_client_message(&mut Cursor::new(&create(1))).is_ok());
    assert_client_err(&create(2));
}

#[test]
fn overlong_batches_are_errors() {
    let n = wire::MAX_BATCH_COMMANDS + 1;
    let msg = ClientMessage::Batch {
        ctx: 0,
        commands: vec![Command::End; n],
    };
    let bytes = encode(&msg).unwrap();
    let r = read_client_message(&mut Cursor::new(&bytes));
    assert!(matches!(r, Err(WireError::Decode(_))), "{r:?}");
    let ok = ClientMessage::Batch {
        ctx: 0,
        commands: vec![Command::End; n - 1],
    };
    let bytes = encode(&ok).unwrap();
    assert_eq!(
        read_client_message(&mut Cursor::new(&bytes)).unwrap(),
        Some(ok)
    );
}

fn client_hello_bytes(h: &ClientHello) -> Vec<u8> {
    let mut out = Vec::new();
    write_client_hello(&mut out, h).unwrap();
    out
}

#[test]
fn client_hello_layout() {
    let h = ClientHello {
        version: 1,
        features: 0x0102_0304_0506_0708,
        auth_method: 5,
        auth: vec![0xaa, 0xbb],
    };
    let b = client_hello_bytes(&h);
    assert_eq!(
        b,
        [
            b"SOFTGLW\0".as_slice(),
            &[1, 0],
            &[8, 7, 6, 5, 4, 3, 2, 1],
            &[5],
            &[2, 0],
            &[0xaa, 0xbb]
        ]
        .concat()
    );
    assert_eq!(read_client_hello(&mut Cursor::new(&b)).unwrap(), h);
    for n in 0..b.len() {
        assert!(read_client_hello(&mut Cursor::new(&b[..n])).is_err(), "{n}");
    }
}

#[test]
fn server_hello_layout() {
    let h = ServerHello {
        version: 1,
        features: 0,
        status: 1,
        reason: "no".into(),
    };
    let mut b = Vec::new();
    write_server_hello(&mut b, &h).unwrap();
    assert_eq!(
        b,
        [
            b"SOFTGLW\0".as_slice(),
            &[1, 0],
            &[0; 8],
            &[1],
            &[2, 0],
            b"no"
        ]
        .concat()
    );
    assert_eq!(read_server_hello(&mut Cursor::new(&b)).unwrap(), h);
    for n in 0..b.len() {
        assert!(read_server_hello(&mut Cursor::new(&b[..n])).is_err(), "{n}");
    }
    let mut bad = b.clone();
    *bad.last_mut().unwrap() = 0xff;
    assert!(
        read_server_hello(&mut Cursor::new(&bad)).is_err(),
        "reason not UTF-8"
    );
}

#[test]
fn wrong_magic_is_an_error() {
    let mut b = client_hello_bytes(&ClientHello::new(0));
    b[0] = b'X';
    assert!(matches!(
        read_client_hello(&mut Cursor::new(&b)),
        Err(WireError::BadMagic(_))
    ));
}

#[test]
fn server_answers_versions_and_auth() {
    let ok = handshake::answer(&ClientHello::new(u64::MAX), None);
    assert_eq!(ok.status, handshake::status::OK);
    assert_eq!(ok.features, handshake::SUPPORTED_FEATURES);
    let mut v2 = ClientHello::new(0);
    v2.version = 2;
    assert_eq!(
        handshake::answer(&v2, None).status,
        handshake::status::VERSION_UNSUPPORTED
    );
    // A token offered to a server without one, and an unknown method.
    for method in [handshake::AUTH_TOKEN, 7] {
        let mut auth = ClientHello::new(0);
        auth.auth_method = method;
        assert_eq!(
            handshake::answer(&auth, None).status,
            handshake::status::AUTH_REFUSED
        );
    }
}

/// With a token: only the same bytes pass; none, a prefix, a longer one or another method
/// are refused, each with a reason.
#[test]
fn server_checks_the_token() {
    let token = b"s3cret-token".as_slice();
    let with = |t: &[u8]| handshake::answer(&ClientHello::new(0).with_token(t), Some(token));
    assert_eq!(with(token).status, handshake::status::OK);
    for wrong in [&b"s3cret-tokeN"[..], b"s3cret", b"s3cret-token!", b""] {
        let a = with(wrong);
        assert_eq!(a.status, handshake::status::AUTH_REFUSED, "{wrong:?}");
        assert_eq!(a.reason, "wrong token");
    }
    let none = handshake::answer(&ClientHello::new(0), Some(token));
    assert_eq!(none.status, handshake::status::AUTH_REFUSED);
    assert!(none.reason.contains("SOFTGL_TOKEN"), "{}", none.reason);
}

/// Token files: trailing whitespace is not part of the token; an empty one is an error.
#[test]
fn token_files_are_trimmed_and_checked() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("token");
    std::fs::write(&p, "abc def\n\n").unwrap();
    assert_eq!(handshake::read_token_file(&p).unwrap(), b"abc def");
    std::fs::write(&p, " \n").unwrap();
    assert!(handshake::read_token_file(&p).is_err());
    assert!(handshake::read_token_file(&dir.path().join("absent")).is_err());
}

/// The client side refuses a server that answers with another version or a refusal.
#[test]
fn client_handshake_checks_the_answer() {
    struct Duplex(Cursor<Vec<u8>>, Vec<u8>);
    impl std::io::Read for Duplex {
        fn read(&mut self, b: &mut [u8]) -> std::io::Result<usize> {
            self.0.read(b)
        }
    }
    impl std::io::Write for Duplex {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            self.1.write(b)
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    let answer = |version, status| {
        let mut b = Vec::new();
        write_server_hello(
            &mut b,
            &ServerHello {
                version,
                features: 0,
                status,
                reason: String::new(),
            },
        )
        .unwrap();
        Duplex(Cursor::new(b), Vec::new())
    };
    let hello = ClientHello::new(0);
    assert!(handshake::client_handshake(&mut answer(1, 0), &hello).is_ok());
    assert!(matches!(
        handshake::client_handshake(&mut answer(2, 0), &hello),
        Err(WireError::UnsupportedVersion(2))
    ));
    assert!(matches!(
        handshake::client_handshake(&mut answer(1, 2), &hello),
        Err(WireError::Refused(2, _))
    ));
}

/// A reader that hands out at most `chunk` bytes per read, and counts its reads.
struct Trickle<'a> {
    bytes: &'a [u8],
    chunk: usize,
    reads: usize,
}

impl std::io::Read for Trickle<'_> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        self.reads += 1;
        let n = buf.len().min(self.chunk).min(self.bytes.len());
        buf[..n].copy_from_slice(&self.bytes[..n]);
        self.bytes = &self.bytes[n..];
        Ok(n)
    }
}

fn framed(payload: &[u8]) -> Vec<u8> {
    let mut f = (payload.len() as u32).to_le_bytes().to_vec();
    f.extend_from_slice(payload);
    f
}

/// A reused buffer: longer payloads grow it, shorter ones leave its stale tail alone, every
/// payload reads back exactly; a buffer already long enough is read into in one read per
/// chunk the stream gives (no small reads of a growing buffer).
#[test]
fn payload_buffer_is_reused() {
    let big: Vec<u8> = (0..300_000u32).map(|i| (i * 7 % 251) as u8).collect();
    let small = [1u8, 2, 3];
    let mut stream = framed(&big);
    stream.extend(framed(&small));
    stream.extend(framed(&big[..200_000]));
    stream.extend(framed(&[]));
    let mut r = Trickle {
        bytes: &stream,
        chunk: 1 << 20,
        reads: 0,
    };
    let mut buf = Vec::new();
    let n = wire::framing::read_payload_into(&mut r, &mut buf).unwrap();
    assert_eq!(&buf[..n.unwrap()], &big[..]);
    let n = wire::framing::read_payload_into(&mut r, &mut buf).unwrap();
    assert_eq!(&buf[..n.unwrap()], &small[..]);
    assert!(buf.len() >= big.len(), "the buffer kept its size");
    r.reads = 0;
    let n = wire::framing::read_payload_into(&mut r, &mut buf).unwrap();
    assert_eq!(&buf[..n.unwrap()], &big[..200_000]);
    assert_eq!(r.reads, 2, "the length, then the whole payload in one read");
    assert_eq!(
        wire::framing::read_payload_into(&mut r, &mut buf).unwrap(),
        Some(0)
    );
    assert_eq!(
        wire::framing::read_payload_into(&mut r, &mut buf).unwrap(),
        None
    );
}

/// Payloads arriving a few bytes at a time, and a stream ending inside one, through the
/// reused buffer as through `read_payload`.
#[test]
fn payload_buffer_reads_trickles_and_refuses_truncation() {
    let payload: Vec<u8> = (0..70_000u32).map(|i| i as u8).collect();
    let stream = framed(&payload);
    let mut r = Trickle {
        bytes: &stream,
        chunk: 333,
        reads: 0,
    };
    let mut buf = vec![9u8; 10];
    let n = wire::framing::read_payload_into(&mut r, &mut buf).unwrap();
    assert_eq!(&buf[..n.unwrap()], &payload[..]);
    let cut = &stream[..stream.len() - 1];
    let mut r = Trickle {
        bytes: cut,
        chunk: 4096,
        reads: 0,
    };
    let e = wire::framing::read_payload_into(&mut r, &mut buf);
    assert!(
        matches!(e, Err(WireError::Io(ref e)) if e.kind() == std::io::ErrorKind::UnexpectedEof)
    );
    assert!(matches!(
        read_payload(&mut Cursor::new(cut)),
        Err(WireError::Io(_))
    ));
}
