//! Load on a render server (`bench/load.sh`): N clients at once, each drawing FRAMES frames
//! of SIZE x SIZE (a clear and 256 triangles of its own colour, moving) and reading each
//! frame back. Prints the clients, the frames, the seconds and the frames per second of all
//! clients together. usage: load ADDR N FRAMES SIZE (SOFTGL_TOKEN: the server's token)
use std::time::Instant;

use gl::enums::*;
use gl::Command;
use wire::{Connection, ContextConfig, FrameBuffer};

fn frame(i: usize, n: usize) -> Vec<Command> {
    let mut c = vec![
        Command::ClearColor {
            c: [0.1, 0.1, (i % 8) as f32 / 8.0, 1.0],
        },
        Command::Clear {
            mask: GL_COLOR_BUFFER_BIT,
        },
        Command::Color {
            c: [1.0, (i % 5) as f32 / 5.0, 0.3, 1.0],
        },
        Command::Begin { mode: GL_TRIANGLES },
    ];
    for t in 0..256 {
        let a = (t as f32 * 0.7 + n as f32 * 0.05 + i as f32).sin() * 0.8;
        let b = (t as f32 * 1.3 + n as f32 * 0.03).cos() * 0.8;
        for (dx, dy) in [(0.0, 0.0), (0.2, 0.0), (0.0, 0.2)] {
            c.push(Command::Vertex {
                v: [a + dx, b + dy, 0.0, 1.0],
            });
        }
    }
    c.push(Command::End);
    c
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, addr, n, frames, size] = &args[..] else {
        eprintln!("usage: load ADDR N FRAMES SIZE");
        std::process::exit(2);
    };
    let (n, frames, size): (usize, usize, u32) = (
        n.parse().unwrap(),
        frames.parse().unwrap(),
        size.parse().unwrap(),
    );
    let start = Instant::now();
    let threads: Vec<_> = (0..n)
        .map(|i| {
            let addr = addr.clone();
            std::thread::spawn(move || {
                let mut c = Connection::connect(&addr).expect("connect");
                c.create_context(1, size, size, ContextConfig::default(), None)
                    .unwrap();
                for f in 0..frames {
                    c.batch(1, frame(i, f)).unwrap();
                    c.read_frame(1, FrameBuffer::Front).unwrap();
                }
                c.goodbye().unwrap();
            })
        })
        .collect();
    for t in threads {
        t.join().expect("a client failed");
    }
    let secs = start.elapsed().as_secs_f64();
    let total = n * frames;
    println!(
        "clients={n} frames={total} seconds={secs:.2} fps={:.1}",
        total as f64 / secs
    );
}
