//! The current context of each thread and the registry of live contexts.
//!
//! Every GL entry point runs through [`with_current`]: with no current context it does nothing
//! and returns a zero value (as Mesa's no-op dispatch does). Otherwise it runs the body on the
//! context (owned by this thread while current: no lock) inside `std::panic::catch_unwind`, so that a panic never unwinds into C (which
//! is undefined behaviour). A panic can only come from a bug or from an allocation the server
//! could not make; GL's only error for "the command could not be completed and its effect is
//! undefined" is GL_OUT_OF_MEMORY (spec 2.5), so that is what the context records. The
//! command's partially built data (copied client memory, the half-built command) is dropped by
//! the unwinding, the server discards a half-built primitive
//! (`gl::Context::discard_partial_primitive`), and the context stays current and usable.

use std::cell::{Cell, RefCell, UnsafeCell};
use std::collections::HashMap;
use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicPtr, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

use gl::{Command, GlError, Reply};
use wire::Attrib;

use crate::osmesa_buffer::OsmesaBinding;
use crate::surface::Surface;

/// A client-side copy of a mapped buffer object (glMapBuffer).
pub struct Mapping {
    pub target: u32,
    pub access: u32,
    pub data: Vec<u8>,
}

/// One context as the C ABI sees it: the GL server plus what only the client side knows.
pub struct CapiContext {
    pub gl: gl::Context,
    /// glSelectBuffer's buffer (address, size in words).
    pub select: Option<(usize, usize)>,
    /// glFeedbackBuffer's buffer (address, size in floats).
    pub feedback: Option<(usize, usize)>,
    /// NUL-terminated copies of the glGetString results, by name.
    pub strings: HashMap<u32, CString>,
    /// The mapped buffer objects, by buffer name.
    pub mapped: HashMap<u32, Mapping>,
    /// The vertex arrays' client addresses (client state: commands carry none).
    pub pointers: crate::client_pointers::ClientPointers,
    /// The OSMesa drawable, when made current with OSMesaMakeCurrent.
    pub osmesa: Option<OsmesaBinding>,
    /// What the context presents to (a GLX binding, see `surface`), when made current with
    /// glXMakeCurrent; None otherwise, so GL commands pay a None check only.
    pub surface: Option<Box<dyn Surface>>,
    /// Whether commands ran since the rendering was last copied to the OSMesa buffer (or
    /// presented to the GLX drawable).
    pub rendered: bool,
    /// Whether OSMesaGetDepthBuffer was called (from then on flushes refresh the depth copy).
    pub depth_requested: bool,
    /// OSMesa creation parameters (format, depth, stencil, accum bits).
    pub osmesa_format: u32,
    pub depth_bits: u8,
    pub stencil_bits: u8,
    pub accum_bits: u8,
    /// Reused buffers for client images and arrays, and for indices (`scratch`).
    pub scratch_bytes: crate::scratch::Scratch<u8>,
    pub scratch_indices: crate::scratch::Scratch<u32>,
    /// The server-side context, in remote mode (`SOFTGL_SERVER`, `remote`).
    pub remote: Option<crate::remote::Remote>,
    /// What the trace says of this context, when tracing (`SOFTGL_TRACE`, `trace`).
    pub trace: Option<crate::trace::Traced>,
    /// Test hook: every command executed, in order.
    #[cfg(test)]
    pub log: Vec<Command>,
    /// Test hook: every error the C ABI itself recorded, in order.
    #[cfg(test)]
    pub errors: Vec<GlError>,
    /// Test hook: the next `execute` panics.
    #[cfg(test)]
    pub panic_next: bool,
}

/// What the direct attribute methods hand to remote mode, tracing and the test hooks.
enum Hooked {
    /// Encoded by hand in remote mode (`wire::attribs`).
    Attrib(Attrib),
    Command(Command),
}

impl CapiContext {
    pub fn new(format: u32, depth_bits: u8, stencil_bits: u8, accum_bits: u8) -> Self {
        CapiContext {
            gl: gl::Context::new(),
            select: None,
            feedback: None,
            strings: HashMap::new(),
            mapped: HashMap::new(),
            pointers: Default::default(),
            osmesa: None,
            surface: None,
            rendered: false,
            depth_requested: false,
            osmesa_format: format,
            depth_bits,
            stencil_bits,
            accum_bits,
            scratch_bytes: Default::default(),
            scratch_indices: Default::default(),
            remote: None,
            trace: crate::trace::new_context(),
            #[cfg(test)]
            log: Vec::new(),
            #[cfg(test)]
            errors: Vec::new(),
            #[cfg(test)]
            panic_next: false,
        }
    }

    /// Executes one command on the server. After glFlush/glFinish on an OSMesa context the
    /// rendering is copied into the application's buffer, on a GLX context the front buffer
    /// is presented when it is drawn to; glViewport on a GLX context first checks the
    /// window's size (`surface`).
    pub fn execute(&mut self, cmd: Command) -> Reply {
        #[cfg(test)]
        {
            self.log.push(cmd.clone());
            if std::mem::take(&mut self.panic_next) {
                panic!("test hook: forced panic");
            }
        }
        let flush = matches!(cmd, Command::Flush | Command::Finish);
        if !flush && !cmd.returns_value() {
            self.rendered = true;
        }
        if matches!(cmd, Command::Viewport { .. }) {
            if let Some(s) = &mut self.surface {
                s.follow_size(&mut self.gl, self.remote.as_mut());
            }
        }
        if let Some(t) = &mut self.trace {
            crate::trace::command(
                t,
                &self.gl,
                self.remote.as_ref().and_then(|r| r.drawable()),
                &cmd,
            );
        }
        let client_attrib = match cmd {
            Command::PushClientAttrib { mask } => Some(Some(mask)),
            Command::PopClientAttrib => Some(None),
            _ => None,
        };
        let remote_reply = match &mut self.remote {
            Some(r) if crate::remote::answered_by_server(&cmd) => {
                Some(crate::remote::request(r, cmd.clone()))
            }
            Some(r) => {
                crate::remote::command(r, &cmd);
                None
            }
            None => None,
        };
        let depth = self.gl.client_attrib_depth();
        let reply = self.gl.execute(cmd);
        let reply = remote_reply.unwrap_or(reply);
        if let Some(mask) = client_attrib {
            let after = self.gl.client_attrib_depth();
            self.pointers.track_client_attrib(mask, depth, after);
        }
        if flush {
            self.copy_out();
            self.present();
        }
        reply
    }

    /// The test hooks of `execute` for the direct attribute methods below.
    #[inline(always)]
    fn attrib_hook(&mut self, cmd: impl FnOnce() -> Hooked) {
        if self.trace.is_some() || self.remote.is_some() || cfg!(test) {
            self.attrib_hook_slow(cmd());
        }
        self.rendered = true;
    }

    /// `attrib_hook` for the attributes remote mode encodes by hand: their remote path takes
    /// no `Command` (a large value to build and pass, a tenth of a remote client's time); the
    /// in-process path is the same one test.
    #[inline(always)]
    fn attrib_hook_fast(&mut self, a: impl FnOnce() -> Attrib) {
        if self.trace.is_some() || self.remote.is_some() || cfg!(test) {
            self.attrib_out_of_process(a());
        }
        self.rendered = true;
    }

    /// `attrib_hook_fast` in remote mode, tracing, or under test.
    #[cold]
    #[inline(never)]
    fn attrib_out_of_process(&mut self, a: Attrib) -> bool {
        if self.trace.is_none() && !cfg!(test) {
            if let Some(r) = &mut self.remote {
                crate::remote::attrib(r, a);
                return true;
            }
        }
        self.attrib_hook_slow(Hooked::Attrib(a));
        self.remote.is_some()
    }

    /// Remote mode, tracing and the test hooks, out of the immediate-mode hot path (kept small enough that
    /// `vertex`, `color`, ... inline into the entry points).
    #[cold]
    #[inline(never)]
    fn attrib_hook_slow(&mut self, h: Hooked) {
        if let Some(r) = &mut self.remote {
            match h {
                Hooked::Attrib(a) => crate::remote::attrib(r, a),
                Hooked::Command(ref c) => crate::remote::command(r, c),
            }
        }
        if self.trace.is_none() && !cfg!(test) {
            return;
        }
        let c = match h {
            Hooked::Attrib(a) => a.command(),
            Hooked::Command(c) => c,
        };
        if let Some(t) = &mut self.trace {
            crate::trace::command(
                t,
                &self.gl,
                self.remote.as_ref().and_then(|r| r.drawable()),
                &c,
            );
        }
        #[cfg(test)]
        {
            self.log.push(c);
            if std::mem::take(&mut self.panic_next) {
                panic!("test hook: forced panic");
            }
        }
    }

    /// glVertex without building a command (the immediate-mode hot path): as
    /// `execute(Command::Vertex { v })`.
    #[inline(always)]
    pub fn vertex(&mut self, v: [f32; 4]) {
        if (self.trace.is_some() || self.remote.is_some() || cfg!(test))
            && self.vertex_out_of_process(v)
        {
            return;
        }
        self.rendered = true;
        self.gl.vertex(v);
    }

    /// `vertex` in remote mode, tracing or under test; true when the replica may skip it.
    #[cold]
    #[inline(never)]
    fn vertex_out_of_process(&mut self, v: [f32; 4]) -> bool {
        self.rendered = true;
        self.attrib_out_of_process(Attrib::Vertex(v)) && self.gl.drops_vertices()
    }

    /// As `execute(Command::Color { c })`, see [`CapiContext::vertex`].
    #[inline(always)]
    pub fn color(&mut self, c: [f32; 4]) {
        self.attrib_hook_fast(|| Attrib::Color(c));
        self.gl.color(c);
    }

    /// As `execute(Command::Normal { n })`, see [`CapiContext::vertex`].
    #[inline(always)]
    pub fn normal(&mut self, n: [f32; 3]) {
        self.attrib_hook_fast(|| Attrib::Normal(n));
        self.gl.normal(n);
    }

    /// As `execute(Command::TexCoord { unit, t })`, see [`CapiContext::vertex`].
    #[inline(always)]
    pub fn tex_coord(&mut self, unit: u32, t: [f32; 4]) {
        self.attrib_hook_fast(|| Attrib::TexCoord(unit, t));
        self.gl.tex_coord(unit, t);
    }

    /// As `execute(Command::MultiTexCoord { target, t })`, see [`CapiContext::vertex`].
    #[inline(always)]
    pub fn multi_tex_coord(&mut self, target: u32, t: [f32; 4]) {
        self.attrib_hook(|| Hooked::Command(Command::MultiTexCoord { target, t }));
        self.gl.multi_tex_coord(target, t);
    }

    /// A pointer the spec requires was null: GL_INVALID_VALUE, nothing dereferenced.
    pub fn null_pointer(&mut self) {
        self.error(GlError::InvalidValue);
    }

    pub fn error(&mut self, e: GlError) {
        #[cfg(test)]
        self.errors.push(e);
        self.gl.set_error(e);
    }

    /// An integer query through the server (None when it fails, e.g. between Begin and End;
    /// the server has then recorded the error).
    pub fn query_int(&mut self, pname: u32) -> Option<i32> {
        match self.gl.execute(Command::GetIntegerv { pname }) {
            Reply::Ints(v) => v.first().copied(),
            Reply::None => None,
            r => Some(r.as_int()),
        }
    }

    /// As [`CapiContext::query_int`], 0 when it fails.
    pub fn get_int(&mut self, pname: u32) -> i32 {
        self.query_int(pname).unwrap_or(0)
    }
}

impl Drop for CapiContext {
    fn drop(&mut self) {
        if let Some(r) = &mut self.remote {
            crate::remote::destroy(r);
        }
        if let Some(t) = &self.trace {
            crate::trace::destroy(t);
        }
    }
}

/// A live context. It is used only by the thread it is current on (`owner`), or briefly by a
/// thread that claims it while it is current nowhere (OSMesaGetColorBuffer, ...): so the hot
/// path, a GL call on the current context, needs no lock or atomic operation.
pub struct ContextCell {
    /// Id of the thread using the context (0: none).
    owner: AtomicUsize,
    ctx: UnsafeCell<CapiContext>,
    /// The context's share group, readable without claiming the context (a share list may be
    /// current on another thread while a context sharing with it is created).
    share: gl::ShareGroup,
}

// SAFETY: `ctx` is only accessed by the thread recorded in `owner` (claimed with a
// compare-exchange from 0), so no two threads ever access it at once.
unsafe impl Sync for ContextCell {}
// SAFETY: as above; the CapiContext itself moves between threads only through that protocol.
unsafe impl Send for ContextCell {}

pub type ContextRef = Arc<ContextCell>;

/// This thread's id for `ContextCell::owner` (never 0).
fn thread_id() -> usize {
    static NEXT: AtomicUsize = AtomicUsize::new(1);
    thread_local! {
        static ID: usize = NEXT.fetch_add(1, Ordering::Relaxed);
    }
    ID.try_with(|id| *id).unwrap_or(usize::MAX)
}

impl ContextCell {
    /// Claims the context for this thread; false when another thread uses it.
    fn claim(&self) -> bool {
        let me = thread_id();
        match self
            .owner
            .compare_exchange(0, me, Ordering::Acquire, Ordering::Relaxed)
        {
            Ok(_) => true,
            Err(owner) => owner == me,
        }
    }

    fn release(&self) {
        self.owner.store(0, Ordering::Release);
    }
}

/// Contexts by handle. Handles are small integers handed to C as opaque pointers: a handle
/// from C is only ever looked up here, never dereferenced.
fn registry() -> MutexGuard<'static, HashMap<usize, ContextRef>> {
    static MAP: OnceLock<Mutex<HashMap<usize, ContextRef>>> = OnceLock::new();
    MAP.get_or_init(|| Mutex::new(HashMap::new()))
        .lock()
        .unwrap_or_else(|e| e.into_inner())
}

/// Registers a context and returns its handle (never 0).
pub fn register(ctx: CapiContext) -> usize {
    static NEXT: AtomicUsize = AtomicUsize::new(1);
    let id = NEXT.fetch_add(1, Ordering::Relaxed);
    let cell = ContextCell {
        owner: AtomicUsize::new(0),
        share: ctx.gl.share_group(),
        ctx: UnsafeCell::new(ctx),
    };
    registry().insert(id, Arc::new(cell));
    id
}

/// Forgets a handle. A thread the context is current on keeps it alive until it releases it.
pub fn unregister(id: usize) {
    if current_id() == Some(id) {
        set_current(None);
    }
    registry().remove(&id);
}

pub fn exists(id: usize) -> bool {
    registry().contains_key(&id)
}

/// The share group of context `id` (None: no such context), for creating a context that
/// shares its objects (OSMesa's and GLX's share list).
pub fn share_group(id: usize) -> Option<gl::ShareGroup> {
    registry().get(&id).map(|c| c.share.clone())
}

/// What this thread has current, for the hot path of every GL call: the context pointer and
/// a busy flag that keeps GL calls from nesting (which would alias the `&mut CapiContext`).
///
/// Why a separate thread-local: it has a constant initializer and no destructor, so reading
/// it is one TLS address computation with no lazy-registration check (about a dozen
/// instructions less per call than `CURRENT`, which needs a destructor). It never
/// outlives the context it points to: `set_current` and `Current`'s destructor (the thread
/// ending) clear it before they release the context.
struct Hot {
    ctx: Cell<*mut CapiContext>,
    busy: Cell<bool>,
}

/// This thread's current context (the handle and the reference that keeps it alive).
struct Current {
    cell: RefCell<Option<(usize, ContextRef)>>,
}

/// A thread that ends with a context current releases it, so other threads can use it.
impl Drop for Current {
    fn drop(&mut self) {
        // `HOT` has no destructor, so it is still there while other destructors run.
        let _ = HOT.try_with(|h| h.ctx.set(std::ptr::null_mut()));
        if let Some((_, cell)) = self.cell.get_mut().take() {
            cell.release();
        }
    }
}

thread_local! {
    static HOT: Hot = const {
        Hot {
            ctx: Cell::new(std::ptr::null_mut()),
            busy: Cell::new(false),
        }
    };
    static CURRENT: Current = const {
        Current {
            cell: RefCell::new(None),
        }
    };
}

/// Whether this thread's current-context slot is gone: the thread is ending (for the main
/// thread: `exit` runs thread-local destructors before atexit handlers, where freeglut still
/// makes its context current). Nothing can be made current then.
pub fn thread_ending() -> bool {
    CURRENT.try_with(|_| ()).is_err()
}

/// The handle of the context current on this thread.
pub fn current_id() -> Option<usize> {
    CURRENT
        .try_with(|c| {
            c.cell
                .try_borrow()
                .ok()
                .and_then(|c| c.as_ref().map(|(id, _)| *id))
        })
        .ok()
        .flatten()
}

/// Makes `id` current on this thread (None: none), releasing the previous one. False (and
/// nothing changes) when `id` is unknown or current on another thread.
pub fn set_current(id: Option<usize>) -> bool {
    let new = match id {
        Some(id) => match registry().get(&id).cloned() {
            Some(cell) => Some((id, cell)),
            None => return false,
        },
        None => None,
    };
    CURRENT
        .try_with(|c| {
            let Ok(mut slot) = c.cell.try_borrow_mut() else {
                return false;
            };
            if HOT.try_with(|h| h.busy.get()).unwrap_or(true) {
                return false;
            }
            let same = matches!((&*slot, &new), (Some((a, _)), Some((b, _))) if a == b);
            if let Some((_, cell)) = &new {
                if !same && !cell.claim() {
                    return false;
                }
            }
            // The hot pointer changes before the old context is released.
            let ptr = new
                .as_ref()
                .map_or(std::ptr::null_mut(), |(_, cell)| cell.ctx.get());
            let _ = HOT.try_with(|h| h.ctx.set(ptr));
            if !ptr.is_null() {
                claim_solo();
            }
            if let Some((_, old)) = slot.take() {
                if !same {
                    old.release();
                }
            }
            *slot = new;
            true
        })
        .unwrap_or(false)
}

/// Runs `f` on `ctx` with panics contained (see the module docs).
#[inline(always)]
pub fn guarded<R>(ctx: &mut CapiContext, default: R, f: impl FnOnce(&mut CapiContext) -> R) -> R {
    match catch_unwind(AssertUnwindSafe(|| f(ctx))) {
        Ok(r) => r,
        Err(_) => {
            contained(ctx);
            default
        }
    }
}

/// After a contained panic: GL_OUT_OF_MEMORY, and the half-built primitive is dropped.
#[cold]
#[inline(never)]
fn contained(ctx: &mut CapiContext) {
    ctx.error(GlError::OutOfMemory);
    ctx.gl.discard_partial_primitive();
}

/// This thread's `HOT`: through [`SOLO_HOT`] on the solo thread, else a trivial `with`
/// (inlined down to the TLS address computation).
#[inline(always)]
fn hot() -> *const Hot {
    let tp = thread_pointer();
    if tp != 0 && SOLO_TP.load(Ordering::Relaxed) == tp {
        SOLO_HOT.load(Ordering::Relaxed)
    } else {
        HOT.with(|h| h as *const Hot)
    }
}

/// The solo thread: the first thread that made a context current, recorded by its thread
/// pointer, and its `HOT`.
///
/// Why: softgl is a shared library, so its thread-locals use the general-dynamic TLS model,
/// a call to `__tls_get_addr` and a check in every GL call (about 25 instructions; 50 per
/// vertex of glNormal3fv + glVertex3fv, an eighth of all the calling thread does in
/// immediate mode). Reading the thread pointer register and comparing it with one global is
/// three instructions. Other threads take the thread-local path.
///
/// Soundness: `SOLO_TP` goes from 0 to `CLAIMING` by a compare-exchange (one thread wins),
/// then the winner writes `SOLO_HOT` and last `SOLO_TP` = its thread pointer. Only the solo
/// thread itself sets it back to 0, from a thread-local destructor when it ends, before its
/// thread pointer can be reused by a new thread; in a child process, whose only thread is
/// the one that forked, a fork handler clears it unless that thread is the solo thread (the
/// others' thread pointers may be reused there). So a thread that reads its own thread
/// pointer from `SOLO_TP` is the solo thread, and it wrote `SOLO_HOT` itself, before
/// `SOLO_TP`, with no write by anyone since: the pointer it reads is its own `HOT`.
static SOLO_TP: AtomicUsize = AtomicUsize::new(0);
static SOLO_HOT: AtomicPtr<Hot> = AtomicPtr::new(std::ptr::null_mut());
/// `SOLO_TP` while a thread is claiming (never a thread pointer: those are aligned).
const CLAIMING: usize = 1;

/// Clears the solo thread's record when that thread (thread pointer `.0`) ends, if it is
/// still its record (see [`SOLO_TP`]).
struct SoloGuard(usize);

impl Drop for SoloGuard {
    fn drop(&mut self) {
        let _ = SOLO_TP.compare_exchange(self.0, 0, Ordering::Release, Ordering::Relaxed);
    }
}

thread_local! {
    static SOLO_GUARD: RefCell<Option<SoloGuard>> = const { RefCell::new(None) };
}

/// In the child of a fork: the solo record names a thread that does not exist there, unless
/// it is the forking thread (see [`SOLO_TP`]).
extern "C" fn solo_after_fork() {
    if SOLO_TP.load(Ordering::Relaxed) != thread_pointer() {
        SOLO_TP.store(0, Ordering::Relaxed);
    }
}

/// Makes this thread the solo thread if there is none (at make-current).
fn claim_solo() {
    let tp = thread_pointer();
    if tp == 0
        || SOLO_TP
            .compare_exchange(0, CLAIMING, Ordering::Acquire, Ordering::Relaxed)
            .is_err()
    {
        return;
    }
    static AT_FORK: OnceLock<bool> = OnceLock::new();
    let forkable = *AT_FORK.get_or_init(|| {
        // SAFETY: registers a handler that only touches atomics; no other arguments.
        unsafe { libc::pthread_atfork(None, None, Some(solo_after_fork)) == 0 }
    });
    // The guard first: a thread whose thread-locals are already being destroyed (the guard
    // cannot be registered) does not become the solo thread.
    let guarded = SOLO_GUARD
        .try_with(|g| match g.try_borrow_mut() {
            Ok(mut g) => {
                *g = Some(SoloGuard(tp));
                true
            }
            Err(_) => false,
        })
        .unwrap_or(false);
    match HOT.try_with(|h| h as *const Hot as *mut Hot) {
        Ok(h) if guarded && forkable => {
            SOLO_HOT.store(h, Ordering::Relaxed);
            SOLO_TP.store(tp, Ordering::Release);
        }
        _ => {
            // No solo thread after all (a guard set here only ever clears this thread's
            // own thread pointer).
            SOLO_TP.store(0, Ordering::Release);
        }
    }
}

/// The thread pointer: on x86-64 Linux %fs:0, the thread control block's address of itself
/// (x86-64 ELF TLS ABI, glibc and musl alike); on AArch64 TPIDR_EL0. Unique among live
/// threads, never 0. 0 elsewhere, which keeps the solo path off.
#[inline(always)]
fn thread_pointer() -> usize {
    #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
    {
        let tp: usize;
        // SAFETY: on x86-64 Linux %fs always addresses the thread control block, whose first
        // word is its own address (the TLS ABI requires it); the load reads that word only.
        unsafe {
            std::arch::asm!("mov {}, qword ptr fs:[0]", out(reg) tp,
                options(nostack, preserves_flags, readonly, pure));
        }
        tp
    }
    #[cfg(all(target_arch = "aarch64", target_os = "linux"))]
    {
        let tp: usize;
        // SAFETY: reading TPIDR_EL0 (the thread pointer register) has no side effects.
        unsafe {
            std::arch::asm!("mrs {}, tpidr_el0", out(reg) tp,
                options(nostack, preserves_flags, nomem, pure));
        }
        tp
    }
    #[cfg(not(any(
        all(target_arch = "x86_64", target_os = "linux"),
        all(target_arch = "aarch64", target_os = "linux")
    )))]
    {
        0
    }
}

/// Runs `f` on the current context; `default` when there is none or `f` panicked.
#[inline(always)]
pub fn with_current<R>(default: R, f: impl FnOnce(&mut CapiContext) -> R) -> R {
    // SAFETY: `HOT` has no destructor, so this thread's instance stays valid for the whole
    // life of the thread, which is running this call; only this thread accesses it.
    let h = unsafe { &*hot() };
    let p = h.ctx.get();
    if p.is_null() || h.busy.get() {
        return default;
    }
    h.busy.set(true);
    // SAFETY: `p` points into the ContextCell that `CURRENT` keeps alive (it is cleared
    // before that reference is dropped); this thread owns the context (claimed in
    // set_current), and `busy` ensures this is the only reference.
    let ctx = unsafe { &mut *p };
    let r = guarded(ctx, default, f);
    h.busy.set(false);
    r
}

/// Runs `f` on context `id`: the current one, or one current on no thread (claimed for the
/// call). `default` when it is unknown, in use by another thread, or `f` panicked.
pub fn with_context<R>(id: usize, default: R, f: impl FnOnce(&mut CapiContext) -> R) -> R {
    if current_id() == Some(id) {
        return with_current(default, f);
    }
    let Some(cell) = registry().get(&id).cloned() else {
        return default;
    };
    if cell
        .owner
        .compare_exchange(0, thread_id(), Ordering::Acquire, Ordering::Relaxed)
        .is_err()
    {
        return default;
    }
    // SAFETY: this thread just claimed the context, and it is not current here, so no other
    // reference to it exists.
    let ctx = unsafe { &mut *cell.ctx.get() };
    let r = guarded(ctx, default, f);
    cell.release();
    r
}
