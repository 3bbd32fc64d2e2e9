//! Replay of traces built in memory: the frames equal, bit for bit, the same commands run
//! directly on `gl::Offscreen`; statistics count what the module documentation says; a trace
//! without Goodbye is fine, a truncated or invalid one yields its good frames, then an error.

use gl::enums::*;
use gl::offscreen::Offscreen;
use gl::Command;
use wire::replay::{context_ids, Replay};
use wire::{ClientMessage, ContextConfig, FrameBuffer, TraceWriter};

fn clear(r: f32, g: f32, b: f32) -> Vec<Command> {
    vec![
        Command::ClearColor { c: [r, g, b, 1.0] },
        Command::Clear {
            mask: GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
        },
    ]
}

/// A smooth-shaded triangle with corners (x0, y0) (x1, y0) (x0, y1) in NDC.
fn triangle(x0: f32, y0: f32, x1: f32, y1: f32) -> Vec<Command> {
    vec![
        Command::ShadeModel { mode: GL_SMOOTH },
        Command::Begin { mode: GL_TRIANGLES },
        Command::Color {
            c: [1.0, 0.0, 0.0, 1.0],
        },
        Command::Vertex {
            v: [x0, y0, 0.0, 1.0],
        },
        Command::Color {
            c: [0.0, 1.0, 0.0, 1.0],
        },
        Command::Vertex {
            v: [x1, y0, 0.5, 1.0],
        },
        Command::Color {
            c: [0.0, 0.0, 1.0, 0.5],
        },
        Command::Vertex {
            v: [x0, y1, -0.5, 1.0],
        },
        Command::End,
    ]
}

fn batches() -> Vec<Vec<Command>> {
    let mut first = clear(0.2, 0.3, 0.4);
    first.push(Command::Enable { cap: GL_DEPTH_TEST });
    first.extend(triangle(-0.9, -0.8, 0.7, 0.9));
    let mut second = triangle(0.9, 0.9, -0.2, -0.6);
    second.push(Command::Rect {
        r: [-0.1, -0.1, 0.1, 0.05],
    });
    vec![first, second]
}

fn create(id: u32, w: u32, h: u32, config: ContextConfig) -> ClientMessage {
    ClientMessage::CreateContext {
        id,
        width: w,
        height: h,
        config,
        share: None,
    }
}

fn read(ctx: u32, seq: u32, buffer: FrameBuffer) -> ClientMessage {
    ClientMessage::ReadFrame { ctx, seq, buffer }
}

fn write_trace(msgs: &[ClientMessage]) -> Vec<u8> {
    let mut w = TraceWriter::new(Vec::new()).unwrap();
    for m in msgs {
        match m {
            ClientMessage::Batch { ctx, commands } => w.write_batch(*ctx, commands.clone()),
            m => w.write(m),
        }
        .unwrap();
    }
    w.flush().unwrap();
    w.into_inner()
}

fn frame_size(msg: &ClientMessage) -> u64 {
    wire::framing::encode(msg).unwrap().len() as u64
}

#[test]
fn replayed_frames_equal_direct_rendering() {
    let [first, second] = <[Vec<Command>; 2]>::try_from(batches()).unwrap();
    let msgs = vec![
        create(1, 100, 70, ContextConfig::default()),
        ClientMessage::Batch {
            ctx: 1,
            commands: first.clone(),
        },
        read(1, 1, FrameBuffer::Front),
        ClientMessage::Batch {
            ctx: 1,
            commands: second.clone(),
        },
        ClientMessage::Request {
            ctx: 1,
            seq: 2,
            command: Command::GetError,
        },
        read(1, 3, FrameBuffer::Front),
        ClientMessage::DestroyContext { id: 1 },
        ClientMessage::Goodbye,
    ];
    let bytes = write_trace(&msgs);
    let frames: Vec<_> = Replay::new(&bytes[..])
        .unwrap()
        .collect::<wire::Result<_>>()
        .unwrap();
    assert_eq!(frames.len(), 2);

    let mut direct = Offscreen::new(100, 70);
    direct.exec_all(first.clone());
    let want0 = direct.read_rgba8();
    direct.exec_all(second.clone());
    direct.exec(Command::GetError);
    let want1 = direct.read_rgba8();
    assert_ne!(want0, want1, "the second batch changes the frame");

    for (f, want) in frames.iter().zip([&want0, &want1]) {
        assert_eq!(f.ctx, 1);
        assert_eq!((f.image.width, f.image.height), (100, 70));
        assert!(f.image.top_down() == *want, "frame {} differs", f.number);
    }
    assert_eq!(
        frames
            .iter()
            .map(|f| (f.number, f.index))
            .collect::<Vec<_>>(),
        [(0, 0), (1, 1)]
    );

    // Stats: frame 0 has the CreateContext, the first batch and its ReadFrame.
    let s0 = frames[0].stats;
    assert_eq!(
        (s0.commands, s0.draw_calls, s0.clears),
        (first.len() as u64, 1, 1)
    );
    assert_eq!(
        s0.bytes,
        msgs[..3].iter().map(frame_size).sum::<u64>(),
        "bytes of the messages up to the first ReadFrame"
    );
    let s1 = frames[1].stats;
    assert_eq!(
        (s1.commands, s1.draw_calls, s1.clears),
        (second.len() as u64 + 1, 2, 0),
        "Begin and Rect draw; the Request counts as a command"
    );
    assert_eq!(s1.bytes, msgs[3..6].iter().map(frame_size).sum::<u64>());
}

#[test]
fn totals_cover_the_whole_trace() {
    let commands = batches().concat();
    let msgs = vec![
        create(4, 10, 10, ContextConfig::default()),
        ClientMessage::Batch {
            ctx: 4,
            commands: commands.clone(),
        },
        read(4, 1, FrameBuffer::Front),
        ClientMessage::Batch {
            ctx: 4,
            commands: commands.clone(),
        },
        ClientMessage::Goodbye,
    ];
    let bytes = write_trace(&msgs);
    let mut replay = Replay::new(&bytes[..]).unwrap();
    while replay.next_frame().unwrap().is_some() {}
    let t = replay.totals();
    assert_eq!(replay.frames(), 1);
    assert_eq!(t.bytes, bytes.len() as u64, "header and every message");
    assert_eq!(t.commands, 2 * commands.len() as u64);
    assert_eq!((t.draw_calls, t.clears), (6, 2));
}

#[test]
fn double_buffered_contexts_resizes_and_two_contexts() {
    let db = ContextConfig {
        double_buffered: true,
        ..ContextConfig::default()
    };
    let [first, second] = <[Vec<Command>; 2]>::try_from(batches()).unwrap();
    let mut set_viewport = vec![Command::Viewport {
        x: 0,
        y: 0,
        w: 90,
        h: 40,
    }];
    set_viewport.extend(second.clone());
    let msgs = vec![
        create(1, 64, 64, db),
        create(2, 33, 20, ContextConfig::default()),
        ClientMessage::MakeCurrent {
            id: 1,
            width: 64,
            height: 64,
        },
        ClientMessage::Batch {
            ctx: 1,
            commands: first.clone(),
        },
        ClientMessage::Batch {
            ctx: 2,
            commands: second.clone(),
        },
        read(1, 1, FrameBuffer::Back),
        read(2, 2, FrameBuffer::Front),
        ClientMessage::MakeCurrent {
            id: 1,
            width: 90,
            height: 40,
        },
        ClientMessage::Batch {
            ctx: 1,
            commands: set_viewport.iter().cloned().chain(first.clone()).collect(),
        },
        read(1, 3, FrameBuffer::Back),
        // No Goodbye: the program "crashed".
    ];
    let bytes = write_trace(&msgs);
    assert_eq!(context_ids(&bytes[..]).unwrap(), [1, 2]);
    let frames: Vec<_> = Replay::new(&bytes[..])
        .unwrap()
        .collect::<wire::Result<_>>()
        .unwrap();
    assert_eq!(
        frames
            .iter()
            .map(|f| (f.ctx, f.number, f.buffer))
            .collect::<Vec<_>>(),
        [
            (1, 0, FrameBuffer::Back),
            (2, 0, FrameBuffer::Front),
            (1, 1, FrameBuffer::Back)
        ]
    );

    let fb = |w, h, c: ContextConfig| c.framebuffer(w, h).unwrap();
    let mut a = Offscreen::with_config(fb(64, 64, db));
    a.exec_all(first.clone());
    assert!(frames[0].image.top_down() == a.read_rgba8());
    let mut b = Offscreen::new(33, 20);
    b.exec_all(second.clone());
    assert!(frames[1].image.top_down() == b.read_rgba8());
    // After the resize: a fresh 90x40 framebuffer with the old context state.
    let mut c = Offscreen::with_config(fb(64, 64, db));
    c.exec_all(first.clone());
    let resized = gl::Framebuffer::shared(fb(90, 40, db));
    c.context().make_current(Some(resized.clone()));
    c.exec_all(set_viewport.iter().cloned().chain(first.clone()));
    c.context().finish();
    let mut want = vec![0u8; 90 * 40 * 4];
    resized.lock().unwrap().read_rgba8(
        gl::framebuffer::ColorBuffer::Back,
        0,
        0,
        90,
        40,
        &mut want,
        90 * 4,
    );
    assert_eq!((frames[2].image.width, frames[2].image.height), (90, 40));
    assert!(frames[2].image.pixels == want, "frame after the resize");
}

#[test]
fn a_truncated_trace_yields_its_frames_then_an_error() {
    let commands = batches().concat();
    let msgs = vec![
        create(1, 20, 20, ContextConfig::default()),
        ClientMessage::Batch {
            ctx: 1,
            commands: commands.clone(),
        },
        read(1, 1, FrameBuffer::Front),
        ClientMessage::Batch {
            ctx: 1,
            commands: commands.clone(),
        },
        read(1, 2, FrameBuffer::Front),
    ];
    let bytes = write_trace(&msgs);
    let end_of_first_frame = 12 + msgs[..3].iter().map(frame_size).sum::<u64>() as usize;
    for cut in [end_of_first_frame + 1, bytes.len() - 1] {
        let mut replay = Replay::new(&bytes[..cut]).unwrap();
        assert!(replay.next_frame().unwrap().is_some());
        let e = replay.next_frame().expect_err("truncated");
        assert!(e.to_string().contains("trace ends inside"), "{e}");
        assert_eq!(replay.frames(), 1);
        assert!(replay.next_frame().unwrap().is_none(), "ended");
    }
    // Cut exactly after the first ReadFrame: a clean end.
    let replay = Replay::new(&bytes[..end_of_first_frame]).unwrap();
    assert_eq!(replay.count(), 1);
}

#[test]
fn messages_the_server_refuses_are_errors() {
    for bad in [
        ClientMessage::Batch {
            ctx: 9,
            commands: clear(1.0, 1.0, 1.0),
        },
        read(1, 1, FrameBuffer::Back),
        create(1, 5, 5, ContextConfig::default()),
        ClientMessage::MakeCurrent {
            id: 1,
            width: 0,
            height: 5,
        },
    ] {
        let bytes = write_trace(&[
            create(1, 5, 5, ContextConfig::default()),
            read(1, 1, FrameBuffer::Front),
            bad.clone(),
            read(1, 2, FrameBuffer::Front),
        ]);
        let got: Vec<_> = Replay::new(&bytes[..]).unwrap().collect();
        assert_eq!(got.len(), 2, "{bad:?}");
        assert!(got[0].is_ok());
        let e = got[1].as_ref().expect_err("refused");
        assert!(e.to_string().contains("refused"), "{e}");
    }
}

#[test]
fn messages_after_goodbye_are_not_read() {
    let mut bytes = write_trace(&[
        create(1, 5, 5, ContextConfig::default()),
        read(1, 1, FrameBuffer::Front),
        ClientMessage::Goodbye,
    ]);
    bytes.extend_from_slice(b"garbage");
    assert_eq!(
        Replay::new(&bytes[..])
            .unwrap()
            .collect::<wire::Result<Vec<_>>>()
            .unwrap()
            .len(),
        1
    );
}
