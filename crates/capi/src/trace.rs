//! Capture (`SOFTGL_TRACE=FILE`): every context's command stream, written to FILE in the wire
//! protocol's encoding (`docs/WIRE.md`, "Trace files"), which `softgl replay FILE` renders
//! again. A trace is what a remote client sends a server: the same `ClientMessage`s, so the
//! replayer is the server's own context logic and a replayed frame is the live one.
//!
//! What is written, and when:
//! - `CreateContext` before a context's first command, with the size and buffers of the
//!   framebuffer it is bound to (`gl::Context::framebuffer`), and the first traced context of
//!   its share group as `share`; `MakeCurrent` before a command when the context is bound to
//!   another framebuffer or its size changed. Noticed at the next command, so no window-system
//!   code has to call in here.
//! - `Batch`: every command, in order, across contexts (a command of another context first
//!   writes the gathered batch), including those that return a value; the C ABI's own errors
//!   (a null pointer) are not commands and are not in the trace.
//! - `ReadFrame` at every frame boundary: glXSwapBuffers of a double-buffered drawable (its back
//!   buffer, before the swap), and the flush that copies or presents a single-buffered one
//!   (OSMesa, GLX front buffer); the file is flushed there, so a program that crashes loses at
//!   most its last frame's commands.
//! - `DestroyContext` when a context is destroyed, `Goodbye` at process exit (`atexit`).
//!
//! Why one global writer behind a mutex: commands of contexts that share lists or textures
//! must stay in their real order. The mutex is taken only when tracing; a program without
//! SOFTGL_TRACE pays a None check per command (`CapiContext::trace`).
//!
//! Known limits: a separate read drawable (glXMakeContextCurrent) is not recorded, and the
//! contents of a drawable a context is rebound from are not carried over.

use std::fs::File;
use std::io::BufWriter;
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

use gl::{Command, SharedFramebuffer};
use wire::trace::TraceWriter;
use wire::{ClientMessage, ContextConfig, FrameBuffer};

/// Commands gathered before they are written as one `Batch`.
const BATCH: usize = 4096;

/// A traced context's record of what the trace already says of it.
#[derive(Debug)]
pub struct Traced {
    id: u32,
    /// The framebuffer (address of its shared cell) and size last written; None before
    /// `CreateContext`.
    bound: Option<(usize, u32, u32)>,
}

struct Tracer {
    out: TraceWriter<BufWriter<File>>,
    next_id: u32,
    next_frame: u32,
    batch_ctx: u32,
    batch: Vec<Command>,
    /// Every live traced context's share group, with its id.
    groups: Vec<(gl::ShareGroup, u32)>,
    /// After a write failed: nothing more is written (the message was printed once).
    failed: bool,
}

static TRACER: OnceLock<Option<Mutex<Tracer>>> = OnceLock::new();

fn tracer() -> Option<MutexGuard<'static, Tracer>> {
    let m = TRACER.get_or_init(open).as_ref()?;
    Some(m.lock().unwrap_or_else(|e| e.into_inner()))
}

fn open() -> Option<Mutex<Tracer>> {
    let path = std::env::var_os("SOFTGL_TRACE").filter(|p| !p.is_empty())?;
    let out = File::create(&path)
        .map_err(wire::WireError::from)
        .and_then(|f| TraceWriter::new(BufWriter::new(f)));
    match out {
        Ok(out) => {
            // SAFETY: `at_exit` is an extern "C" fn without arguments that catches panics.
            unsafe { libc::atexit(at_exit) };
            Some(Mutex::new(Tracer {
                out,
                next_id: 1,
                next_frame: 0,
                batch_ctx: 0,
                batch: Vec::new(),
                groups: Vec::new(),
                failed: false,
            }))
        }
        Err(e) => {
            eprintln!(
                "softgl: SOFTGL_TRACE={}: {e}; not tracing",
                path.to_string_lossy()
            );
            None
        }
    }
}

extern "C" fn at_exit() {
    let _ = std::panic::catch_unwind(|| {
        if let Some(mut t) = tracer() {
            t.flush_batch();
            let r = t.out.write(&ClientMessage::Goodbye);
            t.check(r);
            let r = t.out.flush();
            t.check(r);
        }
    });
}

/// A new context's trace record, when tracing.
pub fn new_context() -> Option<Traced> {
    let mut t = tracer()?;
    let id = t.next_id;
    t.next_id += 1;
    Some(Traced { id, bound: None })
}

impl Tracer {
    fn check(&mut self, r: wire::Result<()>) {
        if let Err(e) = r {
            if !self.failed {
                eprintln!("softgl: writing the trace failed: {e}; tracing stops");
            }
            self.failed = true;
        }
    }

    fn flush_batch(&mut self) {
        if self.batch.is_empty() {
            return;
        }
        let cmds = std::mem::take(&mut self.batch);
        if !self.failed {
            let r = self.out.write_batch(self.batch_ctx, cmds);
            self.check(r);
        }
    }

    fn write(&mut self, msg: ClientMessage) {
        self.flush_batch();
        if !self.failed {
            let r = self.out.write(&msg);
            self.check(r);
        }
    }

    /// Writes `CreateContext` or `MakeCurrent` when `gl`'s binding (or, in remote mode,
    /// `drawable`, the drawable's real framebuffer) is not what the trace says.
    fn sync(&mut self, tr: &mut Traced, gl: &gl::Context, drawable: Option<&SharedFramebuffer>) {
        let Some(fb) = drawable.or(gl.framebuffer()) else {
            return;
        };
        let key = Arc::as_ptr(fb) as usize;
        let (w, h, config) = {
            let f = fb.lock().unwrap_or_else(|e| e.into_inner());
            (f.width(), f.height(), ContextConfig::of(f.config()))
        };
        match tr.bound {
            Some(b) if b == (key, w, h) => {}
            Some(_) => self.write(ClientMessage::MakeCurrent {
                id: tr.id,
                width: w,
                height: h,
            }),
            None => {
                let group = gl.share_group();
                let share = self
                    .groups
                    .iter()
                    .find(|(g, _)| g.same_as(&group))
                    .map(|&(_, id)| id);
                self.groups.push((group, tr.id));
                self.write(ClientMessage::CreateContext {
                    id: tr.id,
                    width: w,
                    height: h,
                    config,
                    share,
                });
            }
        }
        tr.bound = Some((key, w, h));
    }
}

/// Before `cmd` runs on `gl` (`drawable`: see `Tracer::sync`).
pub fn command(
    tr: &mut Traced,
    gl: &gl::Context,
    drawable: Option<&SharedFramebuffer>,
    cmd: &Command,
) {
    let Some(mut t) = tracer() else { return };
    t.sync(tr, gl, drawable);
    if tr.bound.is_none() {
        return;
    }
    if t.batch_ctx != tr.id {
        t.flush_batch();
        t.batch_ctx = tr.id;
    }
    t.batch.push(cmd.clone());
    if t.batch.len() >= BATCH {
        t.flush_batch();
    }
}

/// A frame boundary: `buffer` of the context's drawable holds a finished frame.
pub fn frame(
    tr: &mut Traced,
    gl: &gl::Context,
    drawable: Option<&SharedFramebuffer>,
    buffer: FrameBuffer,
) {
    let Some(mut t) = tracer() else { return };
    t.sync(tr, gl, drawable);
    if tr.bound.is_none() {
        return;
    }
    let seq = t.next_frame;
    t.next_frame += 1;
    t.write(ClientMessage::ReadFrame {
        ctx: tr.id,
        seq,
        buffer,
    });
    let r = t.out.flush();
    t.check(r);
}

/// The context is being destroyed.
pub fn destroy(tr: &Traced) {
    if tr.bound.is_none() {
        return;
    }
    let Some(mut t) = tracer() else { return };
    t.groups.retain(|&(_, id)| id != tr.id);
    t.write(ClientMessage::DestroyContext { id: tr.id });
    let r = t.out.flush();
    t.check(r);
}
