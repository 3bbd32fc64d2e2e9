//! The current context of each thread and the registry of live contexts.
//!
//! Every GL entry point runs through [`with_current`]: with no current context it does nothing
//! and returns a zero value (as Mesa's no-op dispatch does). Otherwise it locks the context and
//! runs the body inside `std::panic::catch_unwind`, so that a panic never unwinds into C (which
//! is undefined behaviour). A panic can only come from a bug or from an allocation the server
//! could not make; GL's only error for "the command could not be completed and its effect is
//! undefined" is GL_OUT_OF_MEMORY (spec 2.5), so that is what the context records. The
//! command's partially built data (copied client memory, the half-built command) is dropped by
//! the unwinding, and the context stays current and usable.

use std::cell::RefCell;
use std::collections::HashMap;
use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

use gl::{Command, GlError, Reply};

use crate::osmesa_buffer::OsmesaBinding;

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
    /// The OSMesa drawable, when made current with OSMesaMakeCurrent.
    pub osmesa: Option<OsmesaBinding>,
    /// OSMesa creation parameters (format, depth, stencil, accum bits).
    pub osmesa_format: u32,
    pub depth_bits: u8,
    pub stencil_bits: u8,
    pub accum_bits: u8,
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

impl CapiContext {
    pub fn new(format: u32, depth_bits: u8, stencil_bits: u8, accum_bits: u8) -> Self {
        CapiContext {
            gl: gl::Context::new(),
            select: None,
            feedback: None,
            strings: HashMap::new(),
            mapped: HashMap::new(),
            osmesa: None,
            osmesa_format: format,
            depth_bits,
            stencil_bits,
            accum_bits,
            #[cfg(test)]
            log: Vec::new(),
            #[cfg(test)]
            errors: Vec::new(),
            #[cfg(test)]
            panic_next: false,
        }
    }

    /// Executes one command on the server. After glFlush/glFinish on an OSMesa context the
    /// rendering is copied into the application's buffer.
    pub fn execute(&mut self, cmd: Command) -> Reply {
        #[cfg(test)]
        {
            self.log.push(cmd.clone());
            if std::mem::take(&mut self.panic_next) {
                panic!("test hook: forced panic");
            }
        }
        let flush = matches!(cmd, Command::Flush | Command::Finish);
        let reply = self.gl.execute(cmd);
        if flush {
            self.copy_out();
        }
        reply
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

    /// An integer query through the server (0 when it fails).
    pub fn get_int(&mut self, pname: u32) -> i32 {
        match self.gl.execute(Command::GetIntegerv { pname }) {
            Reply::Ints(v) => v.first().copied().unwrap_or(0),
            r => r.as_int(),
        }
    }
}

/// A live context: shared between the registry and the threads it is current on.
pub type ContextRef = Arc<Mutex<CapiContext>>;

/// Contexts by handle. Handles are small integers handed to C as opaque pointers: a handle
/// from C is only ever looked up here, never dereferenced.
pub fn registry() -> MutexGuard<'static, HashMap<usize, ContextRef>> {
    static MAP: OnceLock<Mutex<HashMap<usize, ContextRef>>> = OnceLock::new();
    MAP.get_or_init(|| Mutex::new(HashMap::new()))
        .lock()
        .unwrap_or_else(|e| e.into_inner())
}

/// Registers a context and returns its handle (never 0).
pub fn register(ctx: CapiContext) -> usize {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static NEXT: AtomicUsize = AtomicUsize::new(1);
    let id = NEXT.fetch_add(1, Ordering::Relaxed);
    registry().insert(id, Arc::new(Mutex::new(ctx)));
    id
}

pub fn lookup(id: usize) -> Option<ContextRef> {
    registry().get(&id).cloned()
}

thread_local! {
    static CURRENT: RefCell<Option<(usize, ContextRef)>> = const { RefCell::new(None) };
}

/// The handle and context current on this thread.
pub fn current() -> Option<(usize, ContextRef)> {
    CURRENT
        .try_with(|c| c.try_borrow().ok().and_then(|c| c.clone()))
        .ok()
        .flatten()
}

pub fn set_current(cur: Option<(usize, ContextRef)>) {
    let _ = CURRENT.try_with(|c| {
        if let Ok(mut c) = c.try_borrow_mut() {
            *c = cur;
        }
    });
}

pub fn lock(ctx: &ContextRef) -> MutexGuard<'_, CapiContext> {
    ctx.lock().unwrap_or_else(|e| e.into_inner())
}

/// Runs `f` on `ctx` with panics contained (see the module docs).
pub fn guarded<R>(ctx: &mut CapiContext, default: R, f: impl FnOnce(&mut CapiContext) -> R) -> R {
    match catch_unwind(AssertUnwindSafe(|| f(ctx))) {
        Ok(r) => r,
        Err(_) => {
            ctx.error(GlError::OutOfMemory);
            default
        }
    }
}

/// Runs `f` on the current context; `default` when there is none or `f` panicked.
pub fn with_current<R>(default: R, f: impl FnOnce(&mut CapiContext) -> R) -> R {
    let found = CURRENT.try_with(|cur| {
        let Ok(cur) = cur.try_borrow() else {
            return None;
        };
        cur.as_ref().map(|(_, ctx)| ctx.clone())
    });
    let Ok(Some(ctx)) = found else {
        return default;
    };
    let mut guard = lock(&ctx);
    guarded(&mut guard, default, f)
}
