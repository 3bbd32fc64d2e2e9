//! The GL context: the state machine's single entry point, `Context::execute`.
//!
//! A context owns all GL state (spec chapter 6), the query objects, the vertex stage
//! (glBegin/glEnd batching) and the renderer (binned tile rasterizer). Display lists, texture
//! objects and buffer objects belong to its share group ([`ShareGroup`], `crate::share`),
//! which it may have in common with other contexts.
//! It draws into the framebuffer bound with [`Context::make_current`], which belongs to the window
//! system binding (GLX drawable, OSMesa buffer, or an offscreen `Framebuffer`);
//! [`Context::make_current_rw`] binds a separate framebuffer for reading (glXMakeContextCurrent).

use crate::command::Command;
use crate::error::GlError;
use crate::framebuffer::SharedFramebuffer;
use crate::lists::Lists;
use crate::objects::Objects;
use crate::raster::Renderer;
use crate::share::ShareGroup;
use crate::state::attrib::{AttribFrame, ClientAttribFrame};
use crate::state::State;
use crate::texture::Textures;
use crate::types::Reply;
use crate::vertex::VertexStage;

pub struct Context {
    pub(crate) state: State,
    /// The server attribute stack (table 6.32), GL_ATTRIB_STACK_DEPTH entries. Beside `state`
    /// rather than in it: a frame holds a copy of the state and the parameters of texture
    /// objects (`state::attrib`).
    pub(crate) attrib_stack: Vec<AttribFrame>,
    /// The client attribute stack, GL_CLIENT_ATTRIB_STACK_DEPTH entries.
    pub(crate) client_attrib_stack: Vec<ClientAttribFrame>,
    pub(crate) vertex: VertexStage,
    pub(crate) lists: Lists,
    pub(crate) renderer: Renderer,
    pub(crate) textures: Textures,
    pub(crate) objects: Objects,
    /// The draw framebuffer: where rendering, glClear and glAccum go.
    pub(crate) fb: Option<SharedFramebuffer>,
    /// The read framebuffer (GLX 1.4 section 3.3.7, glXMakeContextCurrent): what glReadPixels,
    /// glCopyPixels, glCopyTexImage and glCopyTexSubImage read. Usually the same as `fb`.
    pub(crate) read_fb: Option<SharedFramebuffer>,
    /// The error flag (spec 2.5): the first error recorded since the last glGetError.
    pub(crate) error: Option<GlError>,
    /// Set whenever a command may have changed state that rendering reads; the renderer
    /// rebuilds its state snapshot lazily when it is set.
    pub(crate) render_state_dirty: bool,
    /// Whether a framebuffer has ever been bound (spec 2.11.1: the viewport and scissor are set
    /// to the window size the first time a context is made current).
    /// State only: primitives of GL_RENDER mode are not drawn (`set_replica`).
    pub(crate) replica: bool,
    pub(crate) ever_bound: bool,
}

impl Default for Context {
    fn default() -> Self {
        Self::new()
    }
}

impl Context {
    /// A context with a share group of its own.
    pub fn new() -> Self {
        Self::with_share_group(ShareGroup::new())
    }

    /// A context sharing the display lists, texture objects (except those named 0) and buffer
    /// objects of `group` (GLX 1.4 glXCreateContext with a share list: pass
    /// `share_list.share_group()`).
    pub fn with_share_group(group: ShareGroup) -> Self {
        Context {
            state: State::default(),
            attrib_stack: Vec::new(),
            client_attrib_stack: Vec::new(),
            vertex: VertexStage::default(),
            lists: Lists::sharing(group.lists),
            renderer: Renderer::default(),
            textures: Textures::sharing(group.textures),
            objects: Objects::sharing(group.buffers),
            fb: None,
            read_fb: None,
            error: None,
            render_state_dirty: true,
            ever_bound: false,
            replica: false,
        }
    }

    /// Executes one command: compiles it into the display list being defined (spec 5.4), or
    /// checks the Begin/End rule (spec 2.6.3) and runs it.
    pub fn execute(&mut self, cmd: Command) -> Reply {
        // Fast path for the per-vertex commands (allowed everywhere, no state snapshot to
        // invalidate): the same effect as `execute_now`, without its checks.
        if !self.lists.is_compiling() {
            match cmd {
                Command::Vertex { v } => return self.cmd_vertex_fast(v),
                Command::Color { c } => return self.cmd_color_fast(c),
                _ => {}
            }
        }
        if self.lists.is_compiling() && cmd.is_compiled() {
            return self.compile(cmd);
        }
        self.execute_now(cmd)
    }

    /// Executes a command without looking at display-list compilation (used by glCallList too).
    pub(crate) fn execute_now(&mut self, cmd: Command) -> Reply {
        if self.vertex.in_begin_end() && !cmd.allowed_in_begin_end() {
            self.set_error(GlError::InvalidOperation);
            return Reply::None;
        }
        if self.vertex.quads_open && !crate::vertex::keeps_quads_open(&cmd) {
            self.close_quads();
        }
        if !cmd.allowed_in_begin_end() && !crate::vertex::keeps_setup(&cmd) {
            // Drawing commands change no state: the snapshots stay valid across them.
            self.render_state_dirty = true;
            self.vertex.setup_dirty = true;
        }
        self.dispatch(cmd)
    }

    /// Records `err` unless an earlier error is still pending (spec 2.5).
    pub fn set_error(&mut self, err: GlError) {
        if self.error.is_none() {
            self.error = Some(err);
        }
    }

    /// The share group of this context: pass it to [`Context::with_share_group`] to make a
    /// context that shares this one's objects.
    pub fn share_group(&self) -> ShareGroup {
        ShareGroup {
            lists: self.lists.store.clone(),
            textures: self.textures.store.clone(),
            buffers: self.objects.buffers.clone(),
        }
    }

    /// Binds the framebuffer that rendering goes to and that reads come from (None: no
    /// drawable). The first time a framebuffer is bound, viewport and scissor box are set to
    /// its size (spec 2.11.1, 4.1.2).
    pub fn make_current(&mut self, fb: Option<SharedFramebuffer>) {
        self.make_current_rw(fb.clone(), fb);
    }

    /// Binds `draw` for rendering (and glClear, glAccum) and `read` for glReadPixels,
    /// glCopyPixels, glCopyTexImage and glCopyTexSubImage (GLX 1.4 section 3.3.7,
    /// glXMakeContextCurrent); they may differ in size. The first time a draw framebuffer is
    /// bound, viewport and scissor box are set to its size (spec 2.11.1, 4.1.2).
    pub fn make_current_rw(
        &mut self,
        fb: Option<SharedFramebuffer>,
        read: Option<SharedFramebuffer>,
    ) {
        self.finish();
        self.read_fb = read;
        if let Some(f) = &fb {
            if !self.ever_bound {
                let (w, h, double) = {
                    let g = f.lock().unwrap_or_else(|e| e.into_inner());
                    (g.width(), g.height(), g.config().double_buffered)
                };
                self.state.set_window_size(w as i32, h as i32);
                self.state.set_default_buffers(double);
                self.ever_bound = true;
            }
        }
        self.fb = fb;
        self.render_state_dirty = true;
        self.vertex.setup_dirty = true;
    }

    /// Makes the context a state replica (or a full context again): every command still runs
    /// and changes state as before (so queries, errors, names, feedback and selection give the
    /// answers a full context gives), but the primitives of GL_RENDER mode are dropped before
    /// transformation and rasterization. The C libraries' remote mode keeps such a replica
    /// beside the server's context, which draws.
    pub fn set_replica(&mut self, on: bool) {
        self.replica = on;
    }

    /// Whether glVertex may be skipped: a replica in GL_RENDER mode, not compiling a list,
    /// drops its primitives, so it need not gather their vertices (a vertex changes no state
    /// a query could see). The C libraries' remote mode asks before each glVertex.
    #[inline]
    pub fn drops_vertices(&self) -> bool {
        self.replica
            && self.vertex.render_mode == crate::enums::GL_RENDER
            && !self.lists.is_compiling()
    }

    /// The bound (draw) framebuffer, if any.
    pub fn framebuffer(&self) -> Option<&SharedFramebuffer> {
        self.fb.as_ref()
    }

    /// The bound read framebuffer, if any.
    pub fn read_framebuffer(&self) -> Option<&SharedFramebuffer> {
        self.read_fb.as_ref()
    }

    /// Whether reads and draws go to different framebuffers (glAccum is then
    /// INVALID_OPERATION, GLX 1.4 section 3.3.7).
    pub(crate) fn read_differs(&self) -> bool {
        match (&self.fb, &self.read_fb) {
            (Some(d), Some(r)) => !std::sync::Arc::ptr_eq(d, r),
            (None, None) => false,
            _ => true,
        }
    }

    /// Recovery after a panic that the C ABI caught inside `execute` (it records
    /// GL_OUT_OF_MEMORY): the half-built primitive (glBegin batch, carried vertices) is
    /// discarded and the context is outside Begin/End again, so it stays usable. Other state
    /// stays as the panicking command left it. Added by capi.
    pub fn discard_partial_primitive(&mut self) {
        self.vertex.begin_mode = None;
        self.vertex.quads_open = false;
        self.vertex.batch = Default::default();
        self.vertex.carry = Default::default();
        self.vertex.setup_dirty = true;
        self.render_state_dirty = true;
    }

    /// Completes all rendering into the bound framebuffer (what glFinish does).
    pub fn finish(&mut self) {
        self.cmd_finish();
    }
}
