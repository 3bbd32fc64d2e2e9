//! `softgl replay` as a process: a trace written with `wire::TraceWriter` is replayed with
//! `--png` and `--stats`; the PNGs (decoded with the png crate) equal the same commands run on
//! `gl::Offscreen`, rows top to bottom; the stats lines carry the counts; a trace with two
//! contexts names its files by context; a truncated or foreign file fails with a message
//! saying how many frames were replayed.

use std::path::Path;
use std::process::{Command as Process, Output};

use gl::enums::*;
use gl::offscreen::Offscreen;
use gl::Command;
use wire::{ClientMessage, ContextConfig, FrameBuffer, TraceWriter};

const W: u32 = 70;
const H: u32 = 50;

fn softgl(args: &[&str]) -> Output {
    Process::new(env!("CARGO_BIN_EXE_softgl"))
        .args(args)
        .output()
        .unwrap()
}

/// Frame 0: blue with a red triangle over the lower-left half; frame 1 adds a green
/// rectangle over the top quarter.
fn batches() -> [Vec<Command>; 2] {
    [
        vec![
            Command::ClearColor {
                c: [0.0, 0.0, 1.0, 1.0],
            },
            Command::Clear {
                mask: GL_COLOR_BUFFER_BIT,
            },
            Command::Color {
                c: [1.0, 0.0, 0.0, 1.0],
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
        ],
        vec![
            Command::Color {
                c: [0.0, 1.0, 0.0, 1.0],
            },
            Command::Rect {
                r: [-1.0, 0.5, 1.0, 1.0],
            },
            Command::GetError,
        ],
    ]
}

fn messages(ctx: u32, seq: u32) -> Vec<ClientMessage> {
    let [a, b] = batches();
    vec![
        ClientMessage::CreateContext {
            id: ctx,
            width: W,
            height: H,
            config: ContextConfig::default(),
            share: None,
        },
        ClientMessage::Batch { ctx, commands: a },
        ClientMessage::ReadFrame {
            ctx,
            seq,
            buffer: FrameBuffer::Front,
        },
        ClientMessage::Batch { ctx, commands: b },
        ClientMessage::ReadFrame {
            ctx,
            seq: seq + 1,
            buffer: FrameBuffer::Front,
        },
    ]
}

fn write_trace(path: &Path, msgs: &[ClientMessage]) -> Vec<u8> {
    let mut w = TraceWriter::new(Vec::new()).unwrap();
    for m in msgs {
        w.write(m).unwrap();
    }
    let bytes = w.into_inner();
    std::fs::write(path, &bytes).unwrap();
    bytes
}

fn size(m: &ClientMessage) -> usize {
    wire::framing::encode(m).unwrap().len()
}

/// (width, height, RGBA8 rows top to bottom).
fn decode_png(path: &Path) -> (u32, u32, Vec<u8>) {
    let mut dec = png::Decoder::new(std::fs::File::open(path).unwrap())
        .read_info()
        .unwrap();
    let mut buf = vec![0; dec.output_buffer_size()];
    let info = dec.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgba);
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

#[test]
fn replay_writes_pngs_and_stats() {
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("t.softgl-trace");
    let msgs = messages(1, 1);
    let bytes = write_trace(&trace, &msgs);
    let out = dir.path().join("png");
    let o = softgl(&[
        "replay",
        trace.to_str().unwrap(),
        "--png",
        out.to_str().unwrap(),
        "--stats",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));

    let [a, b] = batches();
    let mut direct = Offscreen::new(W, H);
    direct.exec_all(a.clone());
    let want0 = direct.read_rgba8();
    direct.exec_all(b.clone());
    let want1 = direct.read_rgba8();
    let mut names: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(names, ["frame-00000.png", "frame-00001.png"]);
    for (name, want) in names.iter().zip([&want0, &want1]) {
        let (w, h, px) = decode_png(&out.join(name));
        assert_eq!((w, h), (W, H));
        assert!(px == *want, "{name} differs from direct rendering");
    }
    // Rows top to bottom: frame 1's first row is the green rectangle, its last row red
    // (the triangle's bottom edge), frame 0's first row blue at the right.
    let (_, _, px1) = decode_png(&out.join("frame-00001.png"));
    let (_, _, px0) = decode_png(&out.join("frame-00000.png"));
    let at = |px: &[u8], x: u32, y: u32| {
        let i = ((y * W + x) * 4) as usize;
        [px[i], px[i + 1], px[i + 2], px[i + 3]]
    };
    assert_eq!(at(&px1, 35, 0), [0, 255, 0, 255]);
    assert_eq!(at(&px1, 35, H - 1), [255, 0, 0, 255]);
    assert_eq!(at(&px0, W - 1, 0), [0, 0, 255, 255]);

    let s0 = size(&msgs[0]) + size(&msgs[1]) + size(&msgs[2]);
    let s1 = size(&msgs[3]) + size(&msgs[4]);
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines,
        [
            format!("frame 0 ctx 1 commands 8 bytes {s0} draws 1 clears 1"),
            format!("frame 1 ctx 1 commands 3 bytes {s1} draws 1 clears 0"),
            format!(
                "total frames 2 commands 11 bytes {} draws 2 clears 1",
                bytes.len()
            ),
        ]
    );
}

#[test]
fn two_contexts_are_named_apart() {
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("t");
    let mut msgs = messages(5, 1);
    msgs.extend(messages(8, 10));
    write_trace(&trace, &msgs);
    let out = dir.path().join("png");
    let o = softgl(&[
        "replay",
        trace.to_str().unwrap(),
        "--png",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).is_empty(), "no --stats: no output");
    let mut names: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "frame-ctx5-00000.png",
            "frame-ctx5-00001.png",
            "frame-ctx8-00000.png",
            "frame-ctx8-00001.png"
        ]
    );
    assert_eq!(
        decode_png(&out.join("frame-ctx5-00001.png")),
        decode_png(&out.join("frame-ctx8-00001.png"))
    );
}

#[test]
fn a_truncated_trace_fails_saying_how_far_it_got() {
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("t");
    let bytes = write_trace(&trace, &messages(1, 1));
    std::fs::write(&trace, &bytes[..bytes.len() - 3]).unwrap();
    let out = dir.path().join("png");
    let o = softgl(&[
        "replay",
        trace.to_str().unwrap(),
        "--stats",
        "--png",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(err.contains("trace ends inside a frame"), "{err}");
    assert!(err.contains("1 frames replayed before the error"), "{err}");
    assert_eq!(stdout(&o).lines().count(), 1, "the good frame's stats line");
    assert!(out.join("frame-00000.png").exists());
    assert!(!out.join("frame-00001.png").exists());
}

#[test]
fn foreign_files_and_bad_arguments_fail_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("not-a-trace");
    std::fs::write(&file, b"\x89PNG\r\n\x1a\n\0\0\0\0").unwrap();
    let o = softgl(&["replay", file.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("not a softgl trace"), "{}", stderr(&o));

    let o = softgl(&["replay", dir.path().join("missing").to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("cannot open"), "{}", stderr(&o));

    for args in [
        &["replay"][..],
        &["replay", "x", "--bogus"],
        &["replay", "x", "--png"],
    ] {
        let o = softgl(args);
        assert!(!o.status.success(), "{args:?}");
        assert!(stderr(&o).contains("usage: softgl replay"), "{args:?}");
    }
}
