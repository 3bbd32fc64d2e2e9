//! A safe offscreen rendering API: a [`Context`] bound to its own [`Framebuffer`], driven with
//! [`Command`]s, read back as RGBA8. This is what Rust programs (the `softgl demo` command, the
//! image tests in `crates/imagetest`) use instead of a window system binding.
//!
//! It plays the role OSMesa plays for C programs: the drawable is created with the asked-for
//! size and buffers (spec 2.1 leaves framebuffer creation to the window system), and the context
//! is made current to it at once, so the viewport and scissor box start at the full size
//! (spec 2.11.1, 4.1.2).
//!
//! ```
//! use gl::enums::*;
//! use gl::offscreen::Offscreen;
//! use gl::Command;
//!
//! let mut off = Offscreen::new(64, 32);
//! off.exec(Command::ClearColor { c: [1.0, 0.0, 0.0, 1.0] });
//! off.exec(Command::Clear { mask: GL_COLOR_BUFFER_BIT });
//! let pixels = off.read_rgba8(); // 64 * 32 * 4 bytes, top row first
//! assert_eq!(pixels.len(), 64 * 32 * 4);
//! ```

use crate::command::Command;
use crate::context::Context;
use crate::framebuffer::{ColorBuffer, Framebuffer, FramebufferConfig, SharedFramebuffer};
use crate::types::Reply;

/// A GL context with a private framebuffer.
pub struct Offscreen {
    ctx: Context,
    fb: SharedFramebuffer,
}

impl Offscreen {
    /// A `width` x `height` single-buffered framebuffer with RGBA8 colour, 24-bit depth, 8-bit
    /// stencil and a 16-bit accumulation buffer (what OSMesaCreateContextExt(OSMESA_RGBA, 24, 8,
    /// 16) gives). Sizes of zero are raised to one pixel.
    pub fn new(width: u32, height: u32) -> Self {
        Self::with_config(FramebufferConfig {
            width,
            height,
            ..FramebufferConfig::default()
        })
    }

    /// An offscreen context whose framebuffer has the buffers `config` asks for.
    pub fn with_config(mut config: FramebufferConfig) -> Self {
        config.width = config.width.max(1);
        config.height = config.height.max(1);
        let fb = Framebuffer::shared(config);
        let mut ctx = Context::new();
        ctx.make_current(Some(fb.clone()));
        Offscreen { ctx, fb }
    }

    /// Executes one command (as the C ABI would), returning its reply.
    pub fn exec(&mut self, cmd: Command) -> Reply {
        self.ctx.execute(cmd)
    }

    /// Executes commands in order, discarding their replies.
    pub fn exec_all(&mut self, cmds: impl IntoIterator<Item = Command>) {
        for cmd in cmds {
            self.ctx.execute(cmd);
        }
    }

    /// glGetError: the pending error code (GL_NO_ERROR, 0, when there is none), which is cleared.
    pub fn error(&mut self) -> u32 {
        self.ctx.execute(Command::GetError).as_int() as u32
    }

    /// The context, for callers that need more than `exec`.
    pub fn context(&mut self) -> &mut Context {
        &mut self.ctx
    }

    /// The framebuffer the context draws into.
    pub fn framebuffer(&self) -> &SharedFramebuffer {
        &self.fb
    }

    pub fn width(&self) -> u32 {
        self.config().width
    }

    pub fn height(&self) -> u32 {
        self.config().height
    }

    fn config(&self) -> FramebufferConfig {
        *self.fb.lock().unwrap_or_else(|e| e.into_inner()).config()
    }

    /// Finishes rendering (glFinish) and returns the displayed colour buffer (the back buffer of a
    /// double-buffered framebuffer) as RGBA8, `width * height * 4` bytes, rows top to bottom as
    /// image files store them.
    pub fn read_rgba8(&mut self) -> Vec<u8> {
        self.ctx.finish();
        let fb = self.fb.lock().unwrap_or_else(|e| e.into_inner());
        let (w, h) = (fb.width(), fb.height());
        let buffer = if fb.config().double_buffered {
            ColorBuffer::Back
        } else {
            ColorBuffer::Front
        };
        let stride = w as usize * 4;
        let mut gl_order = vec![0u8; stride * h as usize];
        fb.read_rgba8(buffer, 0, 0, w, h, &mut gl_order, stride);
        drop(fb);
        gl_order
            .chunks_exact(stride)
            .rev()
            .flatten()
            .copied()
            .collect()
    }
}

/// Shorthands for the commands demos and tests use most, named after their GL functions
/// (`begin` is glBegin, `vertex3` is glVertex3f, ...). They only build the [`Command`].
impl Offscreen {
    pub fn begin(&mut self, mode: u32) {
        self.exec(Command::Begin { mode });
    }
    pub fn end(&mut self) {
        self.exec(Command::End);
    }
    pub fn vertex2(&mut self, x: f32, y: f32) {
        self.vertex3(x, y, 0.0);
    }
    pub fn vertex3(&mut self, x: f32, y: f32, z: f32) {
        self.exec(Command::Vertex { v: [x, y, z, 1.0] });
    }
    pub fn color3(&mut self, r: f32, g: f32, b: f32) {
        self.exec(Command::Color { c: [r, g, b, 1.0] });
    }
    pub fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        self.exec(Command::ClearColor { c: [r, g, b, a] });
    }
    pub fn clear(&mut self, mask: u32) {
        self.exec(Command::Clear { mask });
    }
    pub fn enable(&mut self, cap: u32) {
        self.exec(Command::Enable { cap });
    }
    pub fn disable(&mut self, cap: u32) {
        self.exec(Command::Disable { cap });
    }
    pub fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        self.exec(Command::Viewport { x, y, w, h });
    }
    /// glMatrixMode(GL_PROJECTION), glLoadIdentity, glOrtho(l, r, b, t, n, f), then
    /// glMatrixMode(GL_MODELVIEW) and glLoadIdentity.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        self.projection(Command::Ortho { l, r, b, t, n, f });
    }
    /// Like [`Offscreen::ortho`] with glFrustum.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        self.projection(Command::Frustum { l, r, b, t, n, f });
    }
    fn projection(&mut self, cmd: Command) {
        self.exec(Command::MatrixMode {
            mode: crate::enums::GL_PROJECTION,
        });
        self.exec(Command::LoadIdentity);
        self.exec(cmd);
        self.exec(Command::MatrixMode {
            mode: crate::enums::GL_MODELVIEW,
        });
        self.exec(Command::LoadIdentity);
    }
    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        self.exec(Command::Translate { x, y, z });
    }
    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.exec(Command::Rotate { angle, x, y, z });
    }
    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        self.exec(Command::Scale { x, y, z });
    }
    pub fn push_matrix(&mut self) {
        self.exec(Command::PushMatrix);
    }
    pub fn pop_matrix(&mut self) {
        self.exec(Command::PopMatrix);
    }
    pub fn shade_model(&mut self, mode: u32) {
        self.exec(Command::ShadeModel { mode });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_follow_the_request() {
        let mut off = Offscreen::new(7, 5);
        assert_eq!((off.width(), off.height()), (7, 5));
        assert_eq!(off.read_rgba8().len(), 7 * 5 * 4);
    }

    #[test]
    fn zero_size_becomes_one_pixel() {
        let mut off = Offscreen::new(0, 0);
        assert_eq!((off.width(), off.height()), (1, 1));
        assert_eq!(off.read_rgba8().len(), 4);
    }

    #[test]
    fn errors_are_reported_once() {
        let mut off = Offscreen::new(2, 2);
        assert_eq!(off.error(), 0);
        off.enable(0xFFFF);
        assert_eq!(off.error(), crate::enums::GL_INVALID_ENUM);
        assert_eq!(off.error(), 0);
    }

    #[test]
    fn viewport_starts_at_the_full_size() {
        let mut off = Offscreen::new(7, 5);
        let vp = off.exec(Command::GetIntegerv {
            pname: crate::enums::GL_VIEWPORT,
        });
        assert_eq!(vp, Reply::Ints(vec![0, 0, 7, 5]));
    }

    #[test]
    fn config_is_kept() {
        let off = Offscreen::with_config(FramebufferConfig {
            width: 3,
            height: 2,
            depth_bits: 16,
            stencil_bits: 0,
            accum_bits: 0,
            alpha_bits: 0,
            double_buffered: true,
        });
        let fb = off.framebuffer().lock().unwrap();
        assert_eq!(fb.config().depth_bits, 16);
        assert!(fb.config().double_buffered);
    }
}
