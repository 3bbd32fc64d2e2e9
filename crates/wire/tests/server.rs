//! The render server in process, on a Unix socket in a temporary directory and on loopback
//! TCP: a client draws and reads its frame back; clients are isolated from each other; a
//! client that sends garbage or breaks the protocol is dropped alone; idle clients time out;
//! stopping removes the socket file. Every wait is bounded (client timeouts, a join timeout).

use std::io::{Read, Write};
use std::os::unix::net::UnixStream;
use std::sync::mpsc;
use std::thread::JoinHandle;
use std::time::Duration;

use gl::enums::*;
use gl::{Command, Reply};
use wire::server::{Server, ServerConfig, StopHandle};
use wire::{error_code, Connection, ContextConfig, FrameBuffer, ServerMessage, WireError};

const LIMIT: Duration = Duration::from_secs(20);

struct Running {
    addrs: Vec<String>,
    stop: StopHandle,
    thread: JoinHandle<()>,
    _dir: tempfile::TempDir,
}

/// The token of the test servers.
const TOKEN: &[u8] = b"wire-test-token";

/// A server on a Unix socket and plain loopback TCP (`insecure`), both asking for `TOKEN`.
fn start(mut config: ServerConfig) -> Running {
    config.token = Some(TOKEN.to_vec());
    config.insecure = true;
    let dir = tempfile::tempdir().unwrap();
    let sock = format!("unix:{}", dir.path().join("s").display());
    let server = Server::bind(&[sock.as_str(), "tcp:127.0.0.1:0"], config).unwrap();
    let addrs = server.addresses();
    assert_eq!(addrs[0], sock);
    assert!(addrs[1].starts_with("tcp:127.0.0.1:") && !addrs[1].ends_with(":0"));
    let stop = server.stop_handle();
    let thread = std::thread::spawn(move || server.run());
    Running {
        addrs,
        stop,
        thread,
        _dir: dir,
    }
}

impl Running {
    /// Stops the server and waits (bounded) for it to finish.
    fn stop(self) {
        self.stop.stop();
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            let _ = self.thread.join();
            let _ = tx.send(());
        });
        rx.recv_timeout(LIMIT).expect("server stops in time");
    }
}

/// The hello of the test clients: raw tiles, the token.
fn hello() -> wire::handshake::ClientHello {
    wire::handshake::ClientHello::new(wire::features::RAW_TILES).with_token(TOKEN)
}

fn connect(addr: &str) -> Connection {
    let mut c = Connection::connect_with(addr, &hello()).unwrap();
    c.set_timeout(Some(LIMIT)).unwrap();
    c
}

/// Clear to red, a green triangle over the lower-left half (identity matrices: NDC).
fn draw_commands() -> Vec<Command> {
    vec![
        Command::ClearColor {
            c: [1.0, 0.0, 0.0, 1.0],
        },
        Command::Clear {
            mask: GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
        },
        Command::Color {
            c: [0.0, 1.0, 0.0, 1.0],
        },
        Command::Begin { mode: GL_TRIANGLES },
        Command::Vertex {
            v: [-1.0, -1.0, 0.0, 1.0],
        },
        Command::Vertex {
            v: [1.0, -1.0, 0.0, 1.0],
        },
        Command::Vertex {
            v: [-1.0, 1.0, 0.0, 1.0],
        },
        Command::End,
    ]
}

fn draw_and_read(addr: &str) {
    let mut c = connect(addr);
    c.create_context(1, 100, 70, ContextConfig::default(), None)
        .unwrap();
    c.batch(1, draw_commands()).unwrap();
    assert_eq!(c.request(1, Command::GetError).unwrap(), Reply::Uint(0));
    assert_eq!(
        c.request(1, Command::GetIntegerv { pname: GL_VIEWPORT })
            .unwrap(),
        Reply::Ints(vec![0, 0, 100, 70])
    );
    // A GL error stays GL state: it is reported by glGetError, the connection goes on.
    c.batch(1, vec![Command::Enable { cap: 0xFFFF }]).unwrap();
    assert_eq!(
        c.request(1, Command::GetError).unwrap(),
        Reply::Uint(GL_INVALID_ENUM)
    );

    let f = c.read_frame(1, FrameBuffer::Front).unwrap();
    assert_eq!(f.tiles, 2 * 2, "first frame: every tile");
    let img = f.image;
    assert_eq!((img.width, img.height), (100, 70));
    assert_eq!(img.pixel(3, 3), [0, 255, 0, 255], "inside the triangle");
    assert_eq!(img.pixel(96, 66), [255, 0, 0, 255], "outside it");
    let mut expected = Vec::new();
    for y in 0..70 {
        for x in 0..100 {
            // Pixel centres strictly below the diagonal x + y = 100 (in pixels, scaled).
            let (fx, fy) = ((x as f32 + 0.5) / 100.0, (y as f32 + 0.5) / 70.0);
            if (fx + fy - 1.0).abs() > 0.02 {
                expected.push(((x, y), fx + fy < 1.0));
            }
        }
    }
    for ((x, y), green) in expected {
        let want = if green {
            [0, 255, 0, 255]
        } else {
            [255, 0, 0, 255]
        };
        assert_eq!(img.pixel(x, y), want, "pixel ({x}, {y})");
    }

    // Nothing changed: no tile. One pixel changed: one tile.
    assert_eq!(c.read_frame(1, FrameBuffer::Front).unwrap().tiles, 0);
    c.batch(
        1,
        vec![
            Command::Begin { mode: GL_POINTS },
            Command::Vertex {
                v: [0.99, 0.99, 0.0, 1.0],
            },
            Command::End,
        ],
    )
    .unwrap();
    let f = c.read_frame(1, FrameBuffer::Front).unwrap();
    assert_eq!(f.tiles, 1);
    assert_eq!(f.image.pixel(99, 69), [0, 255, 0, 255]);

    // A resize: a new drawable, every tile again.
    c.make_current(1, 30, 20).unwrap();
    c.batch(1, draw_commands()[..2].to_vec()).unwrap();
    let f = c.read_frame(1, FrameBuffer::Front).unwrap();
    assert_eq!((f.image.width, f.image.height, f.tiles), (30, 20, 1));
    assert_eq!(f.image.pixel(29, 19), [255, 0, 0, 255]);
    c.goodbye().unwrap();
}

#[test]
fn draws_and_reads_frames_over_unix_and_tcp() {
    let s = start(ServerConfig::default());
    for addr in s.addrs.clone() {
        draw_and_read(&addr);
    }
    let path = s.addrs[0].strip_prefix("unix:").unwrap().to_string();
    assert!(std::path::Path::new(&path).exists());
    s.stop();
    assert!(!std::path::Path::new(&path).exists(), "socket file removed");
}

fn is_list(c: &mut Connection, ctx: u32, list: u32) -> bool {
    c.request(ctx, Command::IsList { list }).unwrap() == Reply::Bool(true)
}

fn is_texture(c: &mut Connection, ctx: u32, texture: u32) -> bool {
    c.request(ctx, Command::IsTexture { texture }).unwrap() == Reply::Bool(true)
}

#[test]
fn clients_are_isolated_and_share_only_within_themselves() {
    let s = start(ServerConfig::default());
    let mut a = connect(&s.addrs[0]);
    let mut b = connect(&s.addrs[1]);
    // Both use context id 1: ids are per client.
    for c in [&mut a, &mut b] {
        c.create_context(1, 8, 8, ContextConfig::default(), None)
            .unwrap();
    }
    a.batch(
        1,
        vec![
            Command::NewList {
                list: 5,
                mode: GL_COMPILE,
            },
            Command::Clear {
                mask: GL_COLOR_BUFFER_BIT,
            },
            Command::EndList,
            Command::BindTexture {
                target: GL_TEXTURE_2D,
                texture: 9,
            },
        ],
    )
    .unwrap();
    assert!(is_list(&mut a, 1, 5) && is_texture(&mut a, 1, 9));
    assert!(!is_list(&mut b, 1, 5) && !is_texture(&mut b, 1, 9));
    // A second context of client A sharing with the first sees them; one not sharing doesn't.
    a.create_context(2, 8, 8, ContextConfig::default(), Some(1))
        .unwrap();
    a.create_context(3, 8, 8, ContextConfig::default(), None)
        .unwrap();
    assert!(is_list(&mut a, 2, 5) && is_texture(&mut a, 2, 9));
    assert!(!is_list(&mut a, 3, 5) && !is_texture(&mut a, 3, 9));
    // Client B cannot share with A's contexts: its id 2 does not exist for it.
    b.create_context(4, 8, 8, ContextConfig::default(), Some(2))
        .unwrap();
    assert!(matches!(
        b.request(4, Command::GetError),
        Err(WireError::Remote(error_code::UNKNOWN_CONTEXT, _))
    ));
    assert!(is_list(&mut a, 1, 5), "A is unaffected");
    a.destroy_context(1).unwrap();
    assert!(
        is_list(&mut a, 2, 5),
        "lists live while a sharing context does"
    );
    a.goodbye().unwrap();
    s.stop();
}

/// After a protocol error the client receives an Error and the end of the stream.
fn expect_error_then_close(c: &mut Connection, code: u32) {
    match c.next_message() {
        Ok(Some(ServerMessage::Error { code: got, message })) => {
            assert_eq!(got, code, "{message}")
        }
        other => panic!("expected an Error, got {other:?}"),
    }
    assert!(matches!(c.next_message(), Ok(None) | Err(_)));
}

#[test]
fn a_bad_client_is_dropped_alone() {
    let s = start(ServerConfig::default());
    let mut good = connect(&s.addrs[0]);
    good.create_context(1, 8, 8, ContextConfig::default(), None)
        .unwrap();

    let mut garbage = connect(&s.addrs[0]);
    garbage
        .send_raw(&[6, 0, 0, 0, 0xde, 0xad, 0xbe, 0xef, 0xff, 0xff])
        .unwrap();
    expect_error_then_close(&mut garbage, error_code::MALFORMED);

    let mut oversized = connect(&s.addrs[1]);
    oversized.send_raw(&u32::MAX.to_le_bytes()).unwrap();
    expect_error_then_close(&mut oversized, error_code::MALFORMED);

    let mut unknown = connect(&s.addrs[1]);
    assert!(matches!(
        unknown.request(3, Command::GetError),
        Err(WireError::Remote(error_code::UNKNOWN_CONTEXT, _))
    ));

    let mut bad_size = connect(&s.addrs[0]);
    bad_size
        .create_context(1, 0, 8, ContextConfig::default(), None)
        .unwrap();
    expect_error_then_close(&mut bad_size, error_code::BAD_ARGUMENT);

    let mut no_back = connect(&s.addrs[0]);
    no_back
        .create_context(1, 8, 8, ContextConfig::default(), None)
        .unwrap();
    assert!(matches!(
        no_back.read_frame(1, FrameBuffer::Back),
        Err(WireError::Remote(error_code::BAD_ARGUMENT, _))
    ));

    // Not a softgl client at all: the server answers with a refusing hello and closes.
    let path = s.addrs[0].strip_prefix("unix:").unwrap();
    let mut raw = UnixStream::connect(path).unwrap();
    raw.set_read_timeout(Some(LIMIT)).unwrap();
    raw.write_all(b"GET / HTTP/1.1\r\nHost: x\r\n\r\n").unwrap();
    let mut answer = Vec::new();
    raw.read_to_end(&mut answer).unwrap();
    let hello = wire::handshake::read_server_hello(&mut answer.as_slice()).unwrap();
    assert_eq!(hello.status, wire::handshake::status::BAD_HELLO);

    // A client of another version is refused in the handshake.
    let mut v9 = wire::handshake::ClientHello::new(0);
    v9.version = 9;
    assert!(matches!(
        Connection::connect_with(&s.addrs[1], &v9),
        Err(WireError::Refused(
            wire::handshake::status::VERSION_UNSUPPORTED,
            _
        ))
    ));

    // The good client is still served.
    good.batch(1, draw_commands()).unwrap();
    let f = good.read_frame(1, FrameBuffer::Front).unwrap();
    assert_eq!(f.image.pixel(0, 0), [0, 255, 0, 255]);
    good.goodbye().unwrap();
    s.stop();
}

#[test]
fn idle_clients_time_out() {
    let s = start(ServerConfig {
        idle_timeout: Some(Duration::from_millis(200)),
        ..ServerConfig::default()
    });
    let mut c = connect(&s.addrs[0]);
    std::thread::sleep(Duration::from_millis(400));
    expect_error_then_close(&mut c, error_code::TIMEOUT);
    s.stop();
}

#[test]
fn stopping_disconnects_clients() {
    let s = start(ServerConfig::default());
    let mut c = connect(&s.addrs[1]);
    c.create_context(1, 8, 8, ContextConfig::default(), None)
        .unwrap();
    assert_eq!(c.request(1, Command::GetError).unwrap(), Reply::Uint(0));
    s.stop();
    assert!(c.request(1, Command::GetError).is_err());
}

/// Start-up refusals (docs/SECURITY.md): TCP without a token; TCP without TLS unless
/// --insecure; --insecure off loopback. (Nothing here listens beyond loopback: a refused
/// bind binds nothing.)
#[test]
fn tcp_needs_a_token_and_tls_or_insecure_loopback() {
    let refusal = |addr: &str, config: ServerConfig| {
        Server::bind(&[addr], config)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_else(|| panic!("{addr} was accepted"))
    };
    let token = Some(b"t".to_vec());
    let e = refusal("tcp:127.0.0.1:0", ServerConfig::default());
    assert!(e.contains("token"), "{e}");
    let e = refusal(
        "tcp:127.0.0.1:0",
        ServerConfig {
            token: token.clone(),
            ..ServerConfig::default()
        },
    );
    assert!(e.contains("TLS") && e.contains("--insecure"), "{e}");
    let insecure = ServerConfig {
        token: token.clone(),
        insecure: true,
        ..ServerConfig::default()
    };
    let e = refusal("tcp:0.0.0.0:0", insecure.clone());
    assert!(e.contains("loopback"), "{e}");
    assert!(Server::bind(&["tcp:127.0.0.1:0"], insecure).is_ok());
    // A Unix socket needs neither, and is owner-only.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s");
    let addr = format!("unix:{}", path.display());
    let _s = Server::bind(&[addr.as_str()], ServerConfig::default()).unwrap();
    use std::os::unix::fs::PermissionsExt;
    let mode = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o600, "{mode:o}");
}

#[test]
fn a_live_socket_is_not_replaced_and_a_stale_one_is() {
    let dir = tempfile::tempdir().unwrap();
    let addr = format!("unix:{}", dir.path().join("s").display());
    let first = Server::bind(&[addr.as_str()], ServerConfig::default()).unwrap();
    assert!(Server::bind(&[addr.as_str()], ServerConfig::default()).is_err());
    // A socket file nobody listens on (left by a killed server) is replaced.
    let path = dir.path().join("stale");
    drop(std::os::unix::net::UnixListener::bind(&path).unwrap());
    assert!(path.exists());
    let stale = format!("unix:{}", path.display());
    assert!(Server::bind(&[stale.as_str()], ServerConfig::default()).is_ok());
    drop(first);
}

#[test]
fn connection_is_send() {
    fn send<T: Send>() {}
    send::<Connection>();
}

fn clear_to(c: [f32; 4]) -> Vec<Command> {
    vec![
        Command::ClearColor { c },
        Command::Clear {
            mask: GL_COLOR_BUFFER_BIT,
        },
    ]
}

/// GLX drawables as surfaces: two contexts draw into one double-buffered surface, a swap
/// brings its back buffer to the front (and keeps the back buffer), a context moves to a
/// second surface and back without mixing their contents, resizes keep contexts bound,
/// and unknown or duplicate surface ids are protocol errors.
#[test]
fn surfaces_are_shared_drawables_with_swaps() {
    let s = start(ServerConfig::default());
    let mut c = connect(&s.addrs[0]);
    let double = ContextConfig {
        double_buffered: true,
        ..ContextConfig::default()
    };
    c.create_surface(10, 40, 30, double).unwrap();
    c.create_surface(11, 40, 30, double).unwrap();
    c.create_context(1, 40, 30, double, None).unwrap();
    c.create_context(2, 40, 30, double, Some(1)).unwrap();
    c.bind_surfaces(1, 10, 10).unwrap();
    c.bind_surfaces(2, 10, 10).unwrap();
    c.batch(1, clear_to([0.0, 0.0, 1.0, 1.0])).unwrap();
    // Context 2 draws the lower-left triangle over context 1's clear, into the same surface.
    c.batch(2, draw_commands()[2..].to_vec()).unwrap();
    assert_eq!(
        c.request(2, Command::GetIntegerv { pname: GL_VIEWPORT })
            .unwrap(),
        Reply::Ints(vec![0, 0, 40, 30])
    );
    let front = c.read_surface(10, FrameBuffer::Front).unwrap();
    assert_eq!(front.tiles, 1);
    assert_ne!(front.image.pixel(1, 1), [0, 255, 0, 255], "not swapped yet");
    let f = c.swap_surface(10).unwrap();
    assert_eq!((f.image.width, f.image.height), (40, 30));
    assert_eq!(f.image.pixel(1, 1), [0, 255, 0, 255]);
    assert_eq!(f.image.pixel(38, 28), [0, 0, 255, 255]);
    // The back buffer kept its contents.
    let back = c.read_surface(10, FrameBuffer::Back).unwrap();
    assert_eq!(back.tiles, 0, "back equals the front just sent");

    // Context 1 on surface 11, then back on 10: each surface keeps its own pixels.
    c.bind_surfaces(1, 11, 11).unwrap();
    c.batch(1, clear_to([1.0, 1.0, 0.0, 1.0])).unwrap();
    let f = c.swap_surface(11).unwrap();
    assert_eq!(f.image.pixel(1, 1), [255, 255, 0, 255]);
    c.bind_surfaces(1, 10, 10).unwrap();
    let f = c.read_surface(10, FrameBuffer::Front).unwrap();
    assert_eq!(f.image.pixel(38, 28), [0, 0, 255, 255]);

    // A resize: contexts stay bound and draw at the new size, viewport unchanged.
    c.resize_surface(10, 70, 50).unwrap();
    c.batch(2, clear_to([1.0, 0.0, 0.0, 1.0])).unwrap();
    let f = c.swap_surface(10).unwrap();
    assert_eq!((f.image.width, f.image.height, f.tiles), (70, 50, 2));
    assert_eq!(f.image.pixel(69, 49), [255, 0, 0, 255]);
    assert_eq!(
        c.request(2, Command::GetIntegerv { pname: GL_VIEWPORT })
            .unwrap(),
        Reply::Ints(vec![0, 0, 40, 30])
    );

    // A single-buffered surface has no back buffer to read; a swap is only a read.
    c.create_surface(12, 8, 8, ContextConfig::default())
        .unwrap();
    c.create_context(3, 8, 8, ContextConfig::default(), None)
        .unwrap();
    c.bind_surfaces(3, 12, 12).unwrap();
    c.batch(3, clear_to([0.0, 1.0, 0.0, 1.0])).unwrap();
    assert_eq!(
        c.swap_surface(12).unwrap().image.pixel(7, 7),
        [0, 255, 0, 255]
    );
    c.destroy_surface(11).unwrap();
    c.create_surface(10, 8, 8, double).unwrap();
    expect_error_then_close(&mut c, error_code::SURFACE_EXISTS);

    let mut c = connect(&s.addrs[1]);
    c.create_context(1, 8, 8, double, None).unwrap();
    c.bind_surfaces(1, 99, 99).unwrap();
    expect_error_then_close(&mut c, error_code::UNKNOWN_SURFACE);
    s.stop();
}

/// Batches run as they are decoded (`server/batch_stream.rs`) and are validated as the generic
/// decoder validates them: a truncated command, bytes after the last command, a count above the
/// limit and an unknown command index are protocol errors; an unknown context is one too. A
/// batch of hand-encoded attributes and generic commands renders as the same commands would.
#[test]
fn streamed_batches_are_validated() {
    let s = start(ServerConfig::default());
    let frame = |payload: &[u8]| {
        let mut out = (payload.len() as u32).to_le_bytes().to_vec();
        out.extend_from_slice(payload);
        out
    };
    // A well-formed batch built by hand: head (Batch, ctx 1, 1 command) + Vertex.
    let head = postcard::to_allocvec(&wire::ClientMessage::Batch {
        ctx: 1,
        commands: vec![],
    })
    .unwrap();
    let vertex = postcard::to_allocvec(&Command::Vertex {
        v: [0.5, 0.5, 0.0, 1.0],
    })
    .unwrap();
    let batch = |count: u8, body: &[u8]| {
        let mut p = head[..head.len() - 1].to_vec();
        p.push(count);
        p.extend_from_slice(body);
        frame(&p)
    };
    let bad = [
        batch(1, &vertex[..vertex.len() - 2]),
        batch(1, &[vertex.clone(), vec![0]].concat()),
        batch(2, &vertex),
        batch(1, &[0xFF, 0x7F]),
    ];
    for (i, bytes) in bad.iter().enumerate() {
        let mut c = connect(&s.addrs[i % 2]);
        c.create_context(1, 8, 8, ContextConfig::default(), None)
            .unwrap();
        c.send_raw(bytes).unwrap();
        expect_error_then_close(&mut c, error_code::MALFORMED);
    }
    let mut c = connect(&s.addrs[0]);
    c.send_raw(&batch(1, &vertex)).unwrap();
    expect_error_then_close(&mut c, error_code::UNKNOWN_CONTEXT);

    // Attributes (streamed by hand) and generic commands mixed: the triangle is drawn.
    let mut c = connect(&s.addrs[1]);
    c.create_context(1, 100, 70, ContextConfig::default(), None)
        .unwrap();
    let mut e = wire::BatchEncoder::default();
    for cmd in draw_commands() {
        match cmd {
            Command::Vertex { v } => e.push_attrib(wire::Attrib::Vertex(v)),
            Command::Color { c } => e.push_attrib(wire::Attrib::Color(c)),
            cmd => e.push(&cmd).unwrap(),
        }
    }
    c.send_frame(&e.frame(1).unwrap()).unwrap();
    let f = c.read_frame(1, FrameBuffer::Front).unwrap();
    assert_eq!(f.image.pixel(3, 3), [0, 255, 0, 255]);
    assert_eq!(f.image.pixel(96, 66), [255, 0, 0, 255]);
    s.stop();
}

/// Per-client limits (docs/SECURITY.md): one context past `max_contexts`, or framebuffers past
/// `max_framebuffer_bytes` (new, resized, or a surface), get `LIMIT` and a disconnect; the
/// others of the server go on.
#[test]
fn client_limits_are_kept() {
    let s = start(ServerConfig {
        limits: wire::server::ClientLimits {
            max_contexts: 2,
            // Two 64x64 double-buffered RGBA + 24-bit depth framebuffers: 12 bytes a pixel.
            max_framebuffer_bytes: 2 * 64 * 64 * 12,
        },
        ..ServerConfig::default()
    });
    let config = ContextConfig::default();
    let mut good = connect(&s.addrs[0]);
    good.create_context(1, 8, 8, config, None).unwrap();

    // A third context.
    let mut c = connect(&s.addrs[0]);
    c.create_context(1, 8, 8, config, None).unwrap();
    c.create_context(2, 8, 8, config, None).unwrap();
    c.create_context(3, 8, 8, config, None).unwrap();
    expect_error_then_close(&mut c, error_code::LIMIT);
    // Framebuffers: one that fits, one that does not.
    let mut c = connect(&s.addrs[1]);
    c.create_context(1, 64, 64, config, None).unwrap();
    c.create_context(2, 64, 65, config, None).unwrap();
    expect_error_then_close(&mut c, error_code::LIMIT);
    // A resize past it.
    let mut c = connect(&s.addrs[0]);
    c.create_context(1, 64, 64, config, None).unwrap();
    c.make_current(1, 128, 64).unwrap();
    c.make_current(1, 128, 65).unwrap();
    expect_error_then_close(&mut c, error_code::LIMIT);
    // A surface past it.
    let mut c = connect(&s.addrs[0]);
    c.create_surface(1, 64, 64, config).unwrap();
    c.create_surface(2, 64, 64, config).unwrap();
    c.create_surface(3, 1, 1, config).unwrap();
    expect_error_then_close(&mut c, error_code::LIMIT);

    assert_eq!(good.request(1, Command::GetError).unwrap(), Reply::Uint(0));
    good.goodbye().unwrap();
    s.stop();
}

/// `max_message`: a longer message is a protocol error (MALFORMED) without reading it.
#[test]
fn messages_past_the_servers_limit_are_refused() {
    let s = start(ServerConfig {
        max_message: 4096,
        ..ServerConfig::default()
    });
    let mut c = connect(&s.addrs[0]);
    c.create_context(1, 8, 8, ContextConfig::default(), None)
        .unwrap();
    c.send_raw(&5000u32.to_le_bytes()).unwrap();
    expect_error_then_close(&mut c, error_code::MALFORMED);
    s.stop();
}

/// `max_clients`: one client more gets status UNAVAILABLE, and is served once one leaves.
#[test]
fn clients_past_the_maximum_are_refused() {
    let s = start(ServerConfig {
        max_clients: 2,
        ..ServerConfig::default()
    });
    let a = connect(&s.addrs[0]);
    let b = connect(&s.addrs[1]);
    match Connection::connect_with(&s.addrs[0], &hello()) {
        Err(WireError::Refused(wire::handshake::status::UNAVAILABLE, r)) => {
            assert!(r.contains("--max-clients"), "{r}")
        }
        other => panic!("a third client: {:?}", other.err()),
    }
    a.goodbye().unwrap();
    // The server notices the goodbye when it next accepts.
    let start = std::time::Instant::now();
    loop {
        match Connection::connect_with(&s.addrs[0], &hello()) {
            Ok(c) => {
                c.goodbye().unwrap();
                break;
            }
            Err(_) if start.elapsed() < LIMIT => std::thread::sleep(Duration::from_millis(20)),
            Err(e) => panic!("no room after a client left: {e}"),
        }
    }
    b.goodbye().unwrap();
    s.stop();
}
