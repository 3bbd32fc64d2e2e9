//! One client's contexts: each a `gl::Context` bound to its own framebuffer, with the last
//! frame sent for it. Ids are the client's; share groups join only contexts of this client, so
//! clients never see each other's lists, textures or buffer objects. A message that breaks a
//! rule (unknown id, bad size) is a protocol error; a failing GL command is not (its error
//! waits in the context for glGetError). `replay.rs` runs trace files through the same logic.

use std::collections::HashMap;
use std::panic::{catch_unwind, AssertUnwindSafe};

use gl::{Command, Context, Framebuffer, GlError, Reply, SharedFramebuffer};

use super::frames::{FrameState, Outgoing};
use crate::message::{
    check_size, error_code, ClientMessage, ContextConfig, FrameBuffer, ServerMessage,
};

/// A protocol error: code and message for `ServerMessage::Error`.
pub(crate) type Refusal = (u32, String);

pub(super) struct RemoteContext {
    pub(super) gl: Context,
    /// What the context draws into: its own framebuffer, or its draw surface's.
    pub(super) fb: SharedFramebuffer,
    pub(super) config: ContextConfig,
    pub(super) frames: FrameState,
    /// The surfaces bound with `BindSurfaces` (draw, read), until `MakeCurrent`.
    pub(super) surfaces: Option<(u32, u32)>,
}

/// What one client may hold (`softgl serve --max-contexts`, `--max-client-mem`).
#[derive(Clone, Copy, Debug)]
pub struct ClientLimits {
    /// Contexts, and surfaces, each.
    pub max_contexts: usize,
    /// Bytes of the client's framebuffers (contexts' and surfaces').
    pub max_framebuffer_bytes: u64,
}

impl Default for ClientLimits {
    fn default() -> Self {
        ClientLimits {
            max_contexts: 1024,
            max_framebuffer_bytes: 1 << 30,
        }
    }
}

/// The bytes a framebuffer of `c` holds: colour (one or two buffers of 4 bytes a pixel),
/// depth (4), stencil (1), accumulation (8).
pub(super) fn framebuffer_bytes(c: &gl::FramebufferConfig) -> u64 {
    let per_pixel = 4 * (1 + u64::from(c.double_buffered))
        + if c.depth_bits > 0 { 4 } else { 0 }
        + if c.stencil_bits > 0 { 1 } else { 0 }
        + if c.accum_bits > 0 { 8 } else { 0 };
    u64::from(c.width) * u64::from(c.height) * per_pixel
}

#[derive(Default)]
pub(crate) struct Contexts {
    pub(super) map: HashMap<u32, RemoteContext>,
    pub(super) surfaces: HashMap<u32, super::surfaces::Surface>,
    /// Frames may carry raw tiles (the client asked for `features::RAW_TILES`).
    pub(super) raw_tiles: bool,
    /// The context the last message ran commands on.
    last_ctx: Option<u32>,
    pub(super) limits: ClientLimits,
}

pub(super) fn bad(msg: String) -> Refusal {
    (error_code::BAD_ARGUMENT, msg)
}

/// Runs one command as the C libraries do: a panic inside the GL is contained, recorded as
/// GL_OUT_OF_MEMORY, and the context stays usable.
fn execute(ctx: &mut Context, cmd: Command) -> Reply {
    match catch_unwind(AssertUnwindSafe(|| ctx.execute(cmd))) {
        Ok(r) => r,
        Err(_) => {
            ctx.discard_partial_primitive();
            ctx.set_error(GlError::OutOfMemory);
            Reply::None
        }
    }
}

/// Runs a batch as `execute` runs each command (a panic is contained per command and the
/// rest of the batch still runs), with one unwind guard per batch instead of per command, and
/// the attribute commands of immediate mode through the context's direct calls (the C
/// libraries' own fast path: `gl::Context::vertex` is `execute(Command::Vertex { v })`).
fn execute_all(ctx: &mut Context, commands: Vec<Command>) {
    let mut it = commands.into_iter();
    loop {
        let run = catch_unwind(AssertUnwindSafe(|| {
            for cmd in it.by_ref() {
                match cmd {
                    Command::Vertex { v } => ctx.vertex(v),
                    Command::Color { c } => ctx.color(c),
                    Command::Normal { n } => ctx.normal(n),
                    Command::TexCoord { unit, t } => ctx.tex_coord(unit, t),
                    cmd => {
                        ctx.execute(cmd);
                    }
                }
            }
        }));
        match run {
            Ok(()) => return,
            Err(_) => {
                ctx.discard_partial_primitive();
                ctx.set_error(GlError::OutOfMemory);
            }
        }
    }
}

impl Contexts {
    /// A client's contexts; `raw_tiles`: its frames may carry raw tiles.
    pub(crate) fn new(raw_tiles: bool, limits: ClientLimits) -> Self {
        Contexts {
            raw_tiles,
            limits,
            ..Contexts::default()
        }
    }

    /// Refuses a framebuffer change that would take the client's framebuffers from `old`
    /// bytes (the one replaced, 0 for a new one) to `new` past its limit.
    pub(super) fn check_framebuffer(
        &self,
        old: u64,
        new: &gl::FramebufferConfig,
    ) -> Result<(), Refusal> {
        let held: u64 = self
            .map
            .values()
            .map(|c| framebuffer_bytes(c.fb.lock().unwrap_or_else(|e| e.into_inner()).config()))
            .chain(self.surfaces.values().map(|s| {
                framebuffer_bytes(s.fb.lock().unwrap_or_else(|e| e.into_inner()).config())
            }))
            .sum();
        let after = held.saturating_sub(old) + framebuffer_bytes(new);
        if after > self.limits.max_framebuffer_bytes {
            return Err((
                error_code::LIMIT,
                format!(
                    "framebuffers of {after} bytes would exceed this client's {} \
                     (softgl serve --max-client-mem)",
                    self.limits.max_framebuffer_bytes
                ),
            ));
        }
        Ok(())
    }

    /// Refuses an object beyond `max_contexts` (`what`: "contexts" or "surfaces").
    pub(super) fn check_count(&self, held: usize, what: &str) -> Result<(), Refusal> {
        if held >= self.limits.max_contexts {
            return Err((
                error_code::LIMIT,
                format!(
                    "more than {} {what} (softgl serve --max-contexts)",
                    self.limits.max_contexts
                ),
            ));
        }
        Ok(())
    }

    pub(super) fn get(&mut self, id: u32) -> Result<&mut RemoteContext, Refusal> {
        self.map
            .get_mut(&id)
            .ok_or_else(|| (error_code::UNKNOWN_CONTEXT, format!("no context {id}")))
    }

    /// Before commands of `ctx` run: when the last commands were another context's, that one
    /// finishes its rendering, as a context that stops being current in the C libraries does
    /// (`CapiContext::release_surface`): what it drew is in the framebuffer it shares with
    /// the contexts that come next (piglit's glx-multi-context-single-window).
    pub(super) fn switch_to(&mut self, ctx: u32) {
        if let Some(last) = self.last_ctx.replace(ctx).filter(|&l| l != ctx) {
            if let Some(c) = self.map.get_mut(&last) {
                c.gl.finish();
            }
        }
    }

    /// Handles one message (not Goodbye): the answer to send, if any.
    pub(crate) fn handle(&mut self, msg: ClientMessage) -> Result<Option<Outgoing>, Refusal> {
        match &msg {
            ClientMessage::Batch { ctx, .. }
            | ClientMessage::Request { ctx, .. }
            | ClientMessage::ReadFrame { ctx, .. }
            | ClientMessage::BindSurfaces { ctx, .. } => self.switch_to(*ctx),
            _ => {}
        }
        match msg {
            ClientMessage::CreateContext {
                id,
                width,
                height,
                config,
                share,
            } => {
                if self.map.contains_key(&id) {
                    return Err((error_code::CONTEXT_EXISTS, format!("context {id} exists")));
                }
                self.check_count(self.map.len(), "contexts")?;
                let fb_config = config.framebuffer(width, height).map_err(bad)?;
                self.check_framebuffer(0, &fb_config)?;
                let mut gl = match share {
                    None => Context::new(),
                    Some(s) => Context::with_share_group(self.get(s)?.gl.share_group()),
                };
                let fb = Framebuffer::shared(fb_config);
                gl.make_current(Some(fb.clone()));
                self.map.insert(
                    id,
                    RemoteContext {
                        gl,
                        fb,
                        config,
                        frames: FrameState::default(),
                        surfaces: None,
                    },
                );
                Ok(None)
            }
            ClientMessage::DestroyContext { id } => {
                let mut c = self
                    .map
                    .remove(&id)
                    .ok_or_else(|| (error_code::UNKNOWN_CONTEXT, format!("no context {id}")))?;
                c.gl.finish();
                Ok(None)
            }
            ClientMessage::MakeCurrent { id, width, height } => {
                check_size(width, height).map_err(bad)?;
                let (same, old) = {
                    let c = self.get(id)?;
                    let fb = c.fb.lock().unwrap_or_else(|e| e.into_inner());
                    let same = (fb.width(), fb.height()) == (width, height);
                    (same && c.surfaces.is_none(), framebuffer_bytes(fb.config()))
                };
                if !same {
                    let config = self.get(id)?.config;
                    let cfg = config.framebuffer(width, height).map_err(bad)?;
                    self.check_framebuffer(old, &cfg)?;
                    let c = self.get(id)?;
                    c.surfaces = None;
                    c.fb = Framebuffer::shared(cfg);
                    c.gl.make_current(Some(c.fb.clone()));
                    c.frames.reset();
                }
                Ok(None)
            }
            ClientMessage::Batch { ctx, commands } => {
                let c = self.get(ctx)?;
                execute_all(&mut c.gl, commands);
                Ok(None)
            }
            ClientMessage::Request { ctx, seq, command } => {
                let c = self.get(ctx)?;
                let reply = execute(&mut c.gl, command);
                Ok(Some(Outgoing::Message(ServerMessage::Reply { seq, reply })))
            }
            ClientMessage::ReadFrame { ctx, seq, buffer } => {
                let raw = self.raw_tiles;
                let c = self.get(ctx)?;
                if buffer == FrameBuffer::Back && !c.config.double_buffered {
                    return Err(bad(format!("context {ctx} has no back buffer")));
                }
                c.gl.finish();
                c.frames.next(&c.fb, buffer, seq, raw).map(Some)
            }
            ClientMessage::Goodbye => Ok(None),
            ClientMessage::CreateSurface {
                id,
                width,
                height,
                config,
            } => self.create_surface(id, width, height, config),
            ClientMessage::ResizeSurface { id, width, height } => {
                self.resize_surface(id, width, height)
            }
            ClientMessage::DestroySurface { id } => self.destroy_surface(id),
            ClientMessage::BindSurfaces { ctx, draw, read } => self.bind_surfaces(ctx, draw, read),
            ClientMessage::ReadSurface { id, seq, buffer } => self.read_surface(id, seq, buffer),
            ClientMessage::SwapSurface { id, seq } => self.swap_surface(id, seq),
        }
    }
}
