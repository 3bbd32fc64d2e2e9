//! 64 clients at once (issue #16, load): each connects over the Unix socket or loopback TCP,
//! with the token, renders a scene of its own (its clear colour and a triangle where its
//! number puts it) for a few frames, and checks every pixel it is sent back; all 64 are
//! served at the same time, on the same server. Throughput and memory at 1, 8 and 64 clients
//! are measured by `bench/load.sh`, not here.

use std::sync::{Arc, Barrier};
use std::time::Duration;

use gl::enums::*;
use gl::Command;
use wire::handshake::ClientHello;
use wire::server::{Server, ServerConfig};
use wire::{Connection, ContextConfig, FrameBuffer};

const CLIENTS: usize = 64;
const SIZE: u32 = 32;
const TOKEN: &[u8] = b"load-test-token";

/// Client `i`'s scene: a clear colour and a triangle's colour (all different), and the
/// triangle's left edge in pixels.
fn scene(i: usize) -> ([u8; 3], [u8; 3], u32) {
    let clear = [(i * 4) as u8, 255 - (i * 4) as u8, 40];
    let tri = [200, (i * 3) as u8, 255 - (i * 2) as u8];
    (clear, tri, (i % 16) as u32)
}

fn commands(i: usize) -> Vec<Command> {
    let (clear, tri, left) = scene(i);
    let f = |b: u8| f32::from(b) / 255.0;
    let x = |px: u32| px as f32 / SIZE as f32 * 2.0 - 1.0;
    let (x0, x1) = (x(left), x(left + 16));
    let mut c = vec![
        Command::ClearColor {
            c: [f(clear[0]), f(clear[1]), f(clear[2]), 1.0],
        },
        Command::Clear {
            mask: GL_COLOR_BUFFER_BIT,
        },
        Command::Color {
            c: [f(tri[0]), f(tri[1]), f(tri[2]), 1.0],
        },
        Command::Begin { mode: GL_TRIANGLES },
    ];
    // A right triangle over the lower half: x0..x1 at the bottom, up to the top at x0.
    for (x, y) in [(x0, -1.0), (x1, -1.0), (x0, 1.0)] {
        c.push(Command::Vertex {
            v: [x, y, 0.0, 1.0],
        });
    }
    c.push(Command::End);
    c
}

#[test]
fn sixty_four_clients_render_their_own_scenes_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let unix = format!("unix:{}", dir.path().join("s").display());
    let server = Server::bind(
        &[unix.as_str(), "tcp:127.0.0.1:0"],
        ServerConfig {
            token: Some(TOKEN.to_vec()),
            insecure: true,
            ..ServerConfig::default()
        },
    )
    .unwrap();
    let addrs = server.addresses();
    let stop = server.stop_handle();
    let thread = std::thread::spawn(move || server.run());
    // Everyone connected before anyone draws: 64 sessions at once.
    let all = Arc::new(Barrier::new(CLIENTS));
    let clients: Vec<_> = (0..CLIENTS)
        .map(|i| {
            let addr = addrs[i % 2].clone();
            let all = all.clone();
            std::thread::spawn(move || {
                let hello = ClientHello::new(0).with_token(TOKEN);
                let mut c = Connection::connect_with(&addr, &hello).unwrap();
                c.set_timeout(Some(Duration::from_secs(60))).unwrap();
                c.create_context(1, SIZE, SIZE, ContextConfig::default(), None)
                    .unwrap();
                all.wait();
                let (clear, tri, left) = scene(i);
                for frame in 0..4 {
                    c.batch(1, commands(i)).unwrap();
                    let f = c.read_frame(1, FrameBuffer::Front).unwrap();
                    let rgb = |x: u32, y: u32| {
                        let p = f.image.pixel(x, y);
                        [p[0], p[1], p[2]]
                    };
                    // Right of the triangle: the clear colour; inside it (rows from the
                    // bottom): the triangle's.
                    assert_eq!(rgb(SIZE - 1, SIZE / 2), clear, "client {i} frame {frame}");
                    assert_eq!(rgb(left + 2, 2), tri, "client {i} frame {frame}");
                    let tri_pixels = (0..SIZE * SIZE)
                        .filter(|&n| rgb(n % SIZE, n / SIZE) == tri)
                        .count();
                    // Half of a 16x32 rectangle, give or take its diagonal.
                    assert!(
                        (230..=290).contains(&tri_pixels),
                        "client {i}: {tri_pixels} triangle pixels"
                    );
                }
                c.goodbye().unwrap();
            })
        })
        .collect();
    for c in clients {
        c.join().expect("a client failed");
    }
    stop.stop();
    thread.join().unwrap();
}
