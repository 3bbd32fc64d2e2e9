//! Remote mode (issue #15): with `SOFTGL_SERVER=unix:PATH` or `SOFTGL_SERVER=tcp:HOST:PORT`, an
//! OSMesa or GLX context renders on a `softgl serve` render server (`crates/wire`,
//! `docs/WIRE.md`).
//!
//! How: the context keeps a replica of its GL state. Every command runs on the context's own
//! `gl::Context` as in process, but as a replica (`gl::Context::set_replica`: primitives are
//! dropped before transformation) bound to a 1x1 framebuffer (so that pixel commands cost
//! nothing); and every command is batched to the server, whose context renders into the real
//! framebuffer. The replica is the same state machine fed the same commands, so glGet*,
//! glIsEnabled, glGetError, glGenLists, glGenTextures, feedback and selection are answered here,
//! exactly, with no round trip. Round trips happen only where the answer is rendered pixels
//! (`answered_by_server`: glReadPixels, glGetTexImage, glGetCompressedTexImage,
//! glGetQueryObject) and at frames, which come back as the tiles that changed (LZ4):
//! - OSMesa (this module): the flush that copies the rendering into the application's buffer
//!   asks for the context's frame, written into the context's full-size framebuffer that
//!   `copy_out` reads;
//! - GLX (`glx`): drawables are server surfaces; glXSwapBuffers is one `SwapSurface` round
//!   trip whose frame is written into the drawable's framebuffer and shown through the usual
//!   X presentation, and so is a glFlush that shows the front buffer (`ReadSurface`).
//!
//! One connection per process, shared by its contexts (commands of contexts sharing objects
//! stay in order: a context's batch is sent at glFlush / glFinish and when it stops being
//! current); it is opened at the first remote context. A server that cannot be reached
//! makes OSMesaCreateContext / glXCreateContext fail, after one message on stderr; a server
//! that goes away later ends the program with one message (exit status 1), as there is no
//! rendering to go on with. Every read has a timeout, so a stuck server cannot hang the
//! program.
//!
//! Frames come as raw tiles from a server on this machine (cheaper to copy than to
//! decompress), LZ4 ones otherwise or with `SOFTGL_TILES=lz4`. `SOFTGL_REMOTE_STATS` prints
//! the frames, round trips and bytes at exit.
//!
//! Shared objects (spec appendix D): a context whose share group has other remote contexts
//! sends its batch right after each command that changes a texture, display list or buffer
//! object (`edits_shared_objects`), so that a context of another thread sees the change as it
//! would in process, without a glFlush of the changing context (piglit's
//! glx-multithread-texture fills textures in one thread and, with no flush, draws with them
//! in others). A context alone in its group batches those commands as any other.
//!
//! Not yet: OSMesaGetDepthBuffer gives no depth values, the application buffer's contents at
//! make-current are not sent to the server, and glXCopyContext copies the replica's state
//! only.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};
use std::time::Duration;

use gl::framebuffer::ColorBuffer;
use gl::{Command, Framebuffer, FramebufferConfig, Reply, SharedFramebuffer};
use wire::{Connection, ContextConfig, FrameBuffer};

pub mod glx;

/// Bytes of commands gathered before they are sent as one batch.
const BATCH_BYTES: usize = 64 << 10;
/// How long an answer from the server may take.
const ANSWER_TIMEOUT: Duration = Duration::from_secs(60);

/// A remote context's link to its server-side context.
#[derive(Debug)]
pub struct Remote {
    id: u32,
    /// The size the server's framebuffer has (None before CreateContext).
    bound: Option<(u32, u32)>,
    /// The 1x1 framebuffer the replica draws into.
    replica: Option<SharedFramebuffer>,
    /// The commands not sent yet, encoded. Per context, so that queueing a command takes no
    /// lock; a context's batch is sent before anything else of it goes to the server and at
    /// glFlush / glFinish, which is where the spec orders the commands of contexts sharing
    /// objects (appendix D.3).
    batch: wire::BatchEncoder,
    /// The server surface the context draws into (GLX).
    draw_surface: Option<u32>,
    /// The drawable's own framebuffer (full size, where frames land), which a trace records
    /// as the context's drawable rather than the replica's 1x1 one.
    drawable: Option<SharedFramebuffer>,
    /// The contents epoch of the framebuffer the last OSMesa frame was written into (see
    /// `write_front`).
    front_epoch: u64,
    /// How many remote contexts (this one included) use the context's share group.
    members: Arc<AtomicUsize>,
}

impl Remote {
    /// The drawable's framebuffer (None before the first binding).
    pub fn drawable(&self) -> Option<&SharedFramebuffer> {
        self.drawable.as_ref()
    }

    /// Sets the drawable's framebuffer (at make-current).
    pub fn set_drawable(&mut self, fb: SharedFramebuffer) {
        self.drawable = Some(fb);
    }
}

struct Link {
    conn: Connection,
    addr: String,
    next_id: u32,
    /// Every live remote context's share group, with its id.
    groups: Vec<(gl::ShareGroup, u32)>,
    /// Every share group of a remote context, with its count of remote contexts (created,
    /// not yet destroyed: bound to the server or not).
    members: Vec<(gl::ShareGroup, Arc<AtomicUsize>)>,
    /// The GLX drawables that have a server surface.
    surfaces: Vec<glx::SurfaceEntry>,
    next_surface: u32,
    /// Frames brought back (swaps, presents, OSMesa flushes), for SOFTGL_REMOTE_STATS.
    frames: u64,
    /// Remote contexts created and not destroyed.
    live: usize,
    /// The swap whose frame is still to be read (`glx`, pipelined swaps).
    pending: Option<glx::Pending>,
}

/// SOFTGL_REMOTE_STATS: at exit, one line on stderr with the frames and the connection's
/// round trips and bytes, in all and per frame (`bench/remote.sh` reads it).
extern "C" fn print_stats() {
    let _ = std::panic::catch_unwind(|| {
        let Some(m) = LINK.get().and_then(Option::as_ref) else {
            return;
        };
        let Ok(l) = m.try_lock() else { return };
        let s = l.conn.stats();
        let per = |n: u64| n as f64 / l.frames.max(1) as f64;
        eprintln!(
            "softgl remote: {} frames, {} round trips ({:.2}/frame), {} bytes sent \
             ({:.0}/frame), {} bytes received ({:.0}/frame)",
            l.frames,
            s.round_trips,
            per(s.round_trips),
            s.bytes_sent,
            per(s.bytes_sent),
            s.bytes_received,
            per(s.bytes_received)
        );
    });
}

static LINK: OnceLock<Option<Mutex<Link>>> = OnceLock::new();

/// The server address asked for, if any.
fn address() -> Option<String> {
    std::env::var("SOFTGL_SERVER")
        .ok()
        .filter(|a| !a.is_empty())
}

fn open() -> Option<Mutex<Link>> {
    let addr = address()?;
    // SOFTGL_TILES=lz4: compressed frames even from a server on this machine (which sends
    // raw tiles otherwise, cheaper to copy than to decompress).
    let lz4 = std::env::var("SOFTGL_TILES").is_ok_and(|t| t == "lz4");
    let conn = if lz4 {
        wire::handshake::hello_from_env(0).and_then(|h| Connection::connect_with(&addr, &h))
    } else {
        Connection::connect(&addr)
    };
    let conn = conn.and_then(|mut c| {
        c.set_timeout(Some(ANSWER_TIMEOUT))?;
        Ok(c)
    });
    match conn {
        Ok(conn) => {
            // The cores are the render server's: frames are converted for X on this thread.
            ::glx::present::set_serial(true);
            if std::env::var_os("SOFTGL_REMOTE_STATS").is_some() {
                // SAFETY: `print_stats` is an extern "C" fn without arguments that catches
                // panics.
                unsafe { libc::atexit(print_stats) };
            }
            Some(Mutex::new(Link {
                conn,
                addr,
                next_id: 1,
                groups: Vec::new(),
                members: Vec::new(),
                surfaces: Vec::new(),
                next_surface: 1,
                frames: 0,
                live: 0,
                pending: None,
            }))
        }
        Err(e) => {
            eprintln!("softgl: SOFTGL_SERVER={addr}: cannot reach the render server: {e}");
            None
        }
    }
}

fn link() -> MutexGuard<'static, Link> {
    match LINK.get().and_then(Option::as_ref) {
        Some(m) => m.lock().unwrap_or_else(|e| e.into_inner()),
        // A `Remote` exists only after the link was opened.
        None => unreachable!("remote context without a link"),
    }
}

/// SOFTGL_SERVER names a server that cannot be reached (the message was printed once).
#[derive(Debug)]
pub struct Unreachable;

/// A new context's remote link (`group`: its share group): Ok(None) without SOFTGL_SERVER.
pub fn new_context(group: &gl::ShareGroup) -> Result<Option<Remote>, Unreachable> {
    if address().is_none() {
        return Ok(None);
    }
    if LINK.get_or_init(open).is_none() {
        return Err(Unreachable);
    }
    let mut l = link();
    let id = l.next_id;
    l.next_id += 1;
    let members = match l.members.iter().find(|(g, _)| g.same_as(group)) {
        Some((_, n)) => n.clone(),
        None => {
            let n = Arc::new(AtomicUsize::new(0));
            l.members.push((group.clone(), n.clone()));
            n
        }
    };
    members.fetch_add(1, Ordering::Relaxed);
    l.live += 1;
    Ok(Some(Remote {
        id,
        bound: None,
        replica: None,
        batch: wire::BatchEncoder::default(),
        draw_surface: None,
        drawable: None,
        front_epoch: 0,
        members,
    }))
}

/// Sends the context's queued commands (before another context's commands may go: at
/// release).
pub fn flush(r: &mut Remote) {
    if !r.batch.is_empty() {
        link().flush(r);
    }
}

impl Link {
    /// The server went away or broke the protocol: there is nothing to render with.
    fn lost(&self, e: wire::WireError) -> ! {
        eprintln!(
            "softgl: the render server at {} went away: {e}; exiting",
            self.addr
        );
        std::process::exit(1)
    }

    /// Keeps `r`'s queued commands to go in one write with the request sent next.
    fn queue(&mut self, r: &mut Remote) {
        if r.batch.is_empty() {
            return;
        }
        match r.batch.frame(r.id) {
            Ok(f) => self.conn.queue_frame(&f),
            Err(e) => self.lost(e),
        }
    }

    /// Sends `r`'s queued commands.
    fn flush(&mut self, r: &mut Remote) {
        if r.batch.is_empty() {
            return;
        }
        let sent = r.batch.frame(r.id).and_then(|f| self.conn.send_frame(&f));
        if let Err(e) = sent {
            self.lost(e)
        }
    }
}

/// Binds the context's replica for a `width` x `height` drawable with `config`'s buffers (a
/// new replica when the buffers differ from the last one's). True the first time: the server's
/// context is still to be created.
fn bind_replica(
    r: &mut Remote,
    gl: &mut gl::Context,
    width: u32,
    height: u32,
    config: ContextConfig,
) -> bool {
    let same = r.replica.as_ref().is_some_and(|fb| {
        ContextConfig::of(fb.lock().unwrap_or_else(|e| e.into_inner()).config()) == config
    });
    if !same {
        r.replica = Some(Framebuffer::shared(FramebufferConfig {
            width: 1,
            height: 1,
            depth_bits: config.depth_bits,
            stencil_bits: config.stencil_bits,
            accum_bits: config.accum_bits,
            alpha_bits: config.alpha_bits,
            double_buffered: config.double_buffered,
        }));
    }
    let first = r.bound.is_none();
    gl.make_current(r.replica.clone());
    gl.set_replica(true);
    if first {
        // The window size the server's context starts with (spec 2.11.1, 4.1.2), which the
        // 1x1 replica cannot give; run here only, the server sets it itself.
        let (w, h) = (width as i32, height as i32);
        gl.execute(Command::Viewport { x: 0, y: 0, w, h });
        gl.execute(Command::Scissor { x: 0, y: 0, w, h });
    }
    first
}

impl Link {
    /// Creates the server's context for `r` (sharing with a context of its share group).
    fn create_context(
        &mut self,
        r: &Remote,
        gl: &gl::Context,
        width: u32,
        height: u32,
        config: ContextConfig,
    ) -> wire::Result<()> {
        let group = gl.share_group();
        let share = self
            .groups
            .iter()
            .find(|(g, _)| g.same_as(&group))
            .map(|&(_, id)| id);
        self.groups.push((group, r.id));
        self.conn.create_context(r.id, width, height, config, share)
    }
}

/// Binds the context's replica for a `width` x `height` drawable with `config`'s buffers, and
/// creates or resizes the server's context to match (OSMesa).
pub fn bind(r: &mut Remote, gl: &mut gl::Context, width: u32, height: u32, config: ContextConfig) {
    bind_replica(r, gl, width, height, config);
    let mut l = link();
    l.flush(r);
    let sent = match r.bound {
        None => l.create_context(r, gl, width, height, config),
        Some(size) if size != (width, height) => l.conn.make_current(r.id, width, height),
        Some(_) => Ok(()),
    };
    if let Err(e) = sent {
        l.lost(e)
    }
    r.bound = Some((width, height));
}

/// Whether the server must answer `cmd`: its result is rendered pixels, which the replica
/// does not have.
pub fn answered_by_server(cmd: &Command) -> bool {
    matches!(
        cmd,
        Command::ReadPixels { .. }
            | Command::GetTexImage { .. }
            | Command::GetCompressedTexImage { .. }
            | Command::GetQueryObject { .. }
    )
}

/// Whether `cmd` may change a texture, display list or buffer object, which the contexts
/// sharing it see at once (see the module doc).
fn edits_shared_objects(cmd: &Command) -> bool {
    matches!(
        cmd,
        Command::EndList
            | Command::DeleteLists { .. }
            | Command::TexParameter { .. }
            | Command::TexImage { .. }
            | Command::TexSubImage { .. }
            | Command::CopyTexImage { .. }
            | Command::CopyTexSubImage { .. }
            | Command::CompressedTexImage { .. }
            | Command::CompressedTexSubImage { .. }
            | Command::DeleteTextures { .. }
            | Command::PrioritizeTextures { .. }
            | Command::BufferData { .. }
            | Command::BufferSubData { .. }
            | Command::WriteMappedBuffer { .. }
            | Command::DeleteBuffers { .. }
    )
}

/// Queues `cmd` for the server.
pub fn command(r: &mut Remote, cmd: &Command) {
    if r.bound.is_none() {
        return;
    }
    if let Err(e) = r.batch.push(cmd) {
        link().lost(e)
    }
    if r.batch.full(BATCH_BYTES)
        || matches!(cmd, Command::Flush | Command::Finish)
        || (edits_shared_objects(cmd) && r.members.load(Ordering::Relaxed) > 1)
    {
        let mut l = link();
        l.flush(r);
        if matches!(cmd, Command::Finish) {
            // glFinish: the last swap's frame is on the screen when it returns.
            l.complete_swap();
        }
    }
}

/// Reads and shows the frame of a swap still pending (`glx`, pipelined swaps): at glXWaitGL
/// and when a context stops being current, on the application's thread.
pub fn complete_swaps() {
    if let Some(m) = LINK.get().and_then(Option::as_ref) {
        m.lock().unwrap_or_else(|e| e.into_inner()).complete_swap();
    }
}

/// Queues an immediate-mode attribute command for the server (as `command`, encoded by hand).
#[inline]
pub fn attrib(r: &mut Remote, a: wire::Attrib) {
    if r.bound.is_none() {
        return;
    }
    r.batch.push_attrib(a);
    if r.batch.full(BATCH_BYTES) {
        link().flush(r);
    }
}

/// Runs `cmd` on the server after everything queued, and returns its answer.
pub fn request(r: &mut Remote, cmd: Command) -> Reply {
    let mut l = link();
    l.queue(r);
    l.complete_swap();
    match l.conn.request(r.id, cmd) {
        Ok(reply) => reply,
        Err(e) => l.lost(e),
    }
}

/// A frame: the server's front buffer, brought into `fb` (the drawable's full-size framebuffer).
pub fn frame(r: &mut Remote, fb: &SharedFramebuffer) {
    if r.bound.is_none() {
        return;
    }
    let mut l = link();
    l.queue(r);
    l.complete_swap();
    l.frames += 1;
    match l.conn.read_frame(r.id, FrameBuffer::Front) {
        Ok(frame) => write_front(fb, &frame, &mut r.front_epoch),
        Err(e) => l.lost(e),
    }
}

/// Writes a frame from the server into `fb`'s front buffer (when the sizes agree: a resize
/// since is shown at the next frame). Only the tiles that came are written when `*epoch` is
/// `fb`'s contents epoch: `fb` holds the last frame written, and nothing else draws into a
/// remote context's framebuffer (a resize renews the epoch and the server then sends every
/// tile); the whole frame otherwise. `*epoch` becomes the epoch written at.
fn write_front(fb: &SharedFramebuffer, frame: &wire::FrameRead, epoch: &mut u64) {
    let mut f = fb.lock().unwrap_or_else(|e| e.into_inner());
    let image = frame.image;
    if (f.width(), f.height()) != (image.width, image.height) {
        *epoch = 0;
        return;
    }
    let stride = image.width as usize * 4;
    if *epoch == f.contents_epoch() {
        for &(x, y, w, h) in frame.changed {
            let start = y as usize * stride + x as usize * 4;
            let (x, y) = (x as i32, y as i32);
            f.write_rgba8(
                ColorBuffer::Front,
                x,
                y,
                w,
                h,
                &image.pixels[start..],
                stride,
            );
        }
    } else {
        let (w, h) = (image.width, image.height);
        f.write_rgba8(ColorBuffer::Front, 0, 0, w, h, &image.pixels, stride);
    }
    *epoch = f.contents_epoch();
}

/// The context is being destroyed.
pub fn destroy(r: &mut Remote) {
    let mut l = link();
    l.live -= 1;
    if r.members.fetch_sub(1, Ordering::Relaxed) == 1 {
        l.members.retain(|(_, n)| !Arc::ptr_eq(n, &r.members));
    }
    if r.bound.is_none() {
        return;
    }
    l.groups.retain(|&(_, id)| id != r.id);
    l.flush(r);
    if let Err(e) = l.conn.destroy_context(r.id) {
        l.lost(e)
    }
}
