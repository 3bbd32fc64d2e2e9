//! The render-state snapshot: everything rasterization (spec 3.3-3.5) and the per-fragment
//! operations (spec 4.1) read from GL state, copied once when state changed
//! (`Context::render_state_dirty`) and shared by every primitive binned with it, so the
//! tile workers never touch the live `State`. `raster::snapshot` makes it from the `State`.
//!
//! Why a module of its own, below `raster` and `fragment`: both stages read it, as do the
//! pixel operations and the texture stage that fills in `texture`; it names only the
//! framebuffer it draws into and the textured kernel's view of a texture
//! (`texture::fast::FastTex`), so none of them has to import another for it
//! (`tests/module_layers.rs`).

use crate::enums::*;
use crate::framebuffer::{FramebufferConfig, SharedFramebuffer};
use std::fmt;
use std::sync::Arc;

/// Per-fragment texture application (spec 3.8.13, owner: pixel/texture). The renderer
/// interpolates texture coordinates (perspective-correct) for the units in
/// `RenderState::tex_units` and calls `apply` for each fragment before colour sum and fog
/// (spec 3.9, 3.10), in the generic fragment path.
pub trait TextureStage: Send + Sync {
    /// Returns the textured colour. `tex[u]` are unit u's (s, t, r, q), `ddx[u]`/`ddy[u]`
    /// their derivatives along window x and y (for the level-of-detail of spec 3.8.8).
    fn apply(
        &self,
        color: [f32; 4],
        tex: &[[f32; 4]; crate::limits::MAX_TEXTURE_UNITS],
        ddx: &[[f32; 4]; crate::limits::MAX_TEXTURE_UNITS],
        ddy: &[[f32; 4]; crate::limits::MAX_TEXTURE_UNITS],
    ) -> [f32; 4];

    /// The stage as the textured fast kernel (`kernel_tex`) draws it, when it can.
    fn fast(&self) -> Option<&crate::texture::fast::FastTex> {
        None
    }
}

/// Stencil test and operations (spec 4.1.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    pub func: u32,
    pub reference: i32,
    pub value_mask: u32,
    pub fail: u32,
    pub zfail: u32,
    pub zpass: u32,
    pub write_mask: u32,
}

impl Default for StencilState {
    fn default() -> Self {
        StencilState {
            func: GL_ALWAYS,
            reference: 0,
            value_mask: !0,
            fail: GL_KEEP,
            zfail: GL_KEEP,
            zpass: GL_KEEP,
            write_mask: !0,
        }
    }
}

/// Blending (spec 4.1.7, with GL 1.4 BlendFuncSeparate and the imaging subset's
/// BlendEquation/BlendColor).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendState {
    pub src_rgb: u32,
    pub dst_rgb: u32,
    pub src_alpha: u32,
    pub dst_alpha: u32,
    pub equation: u32,
    pub color: [f32; 4],
}

impl Default for BlendState {
    fn default() -> Self {
        BlendState {
            src_rgb: GL_ONE,
            dst_rgb: GL_ZERO,
            src_alpha: GL_ONE,
            dst_alpha: GL_ZERO,
            equation: GL_FUNC_ADD,
            color: [0.0; 4],
        }
    }
}

/// Fog (spec 3.10). `mode` is GL_LINEAR, GL_EXP or GL_EXP2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogState {
    pub mode: u32,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub color: [f32; 4],
}

/// Snapshot of everything rasterization and the fragment stage read from GL state. Built from
/// `State` when `Context::render_state_dirty` is set; shared by all binned primitives.
/// `Default` is GL's initial state (every test disabled) drawing into nothing.
#[derive(Clone)]
pub struct RenderState {
    /// The framebuffer drawn into (None: primitives are discarded).
    pub fb: Option<SharedFramebuffer>,
    /// Its size and buffers when the snapshot was taken.
    pub fb_width: u32,
    pub fb_height: u32,
    pub depth_bits: u8,
    pub stencil_bits: u8,
    pub alpha_bits: u8,
    /// Colour buffers written (glDrawBuffer; both false for GL_NONE).
    pub draw_front: bool,
    pub draw_back: bool,
    /// The scissor box x, y, w, h when GL_SCISSOR_TEST is enabled (spec 4.1.2).
    pub scissor: Option<[i32; 4]>,
    /// Alpha test function and reference (clamped to [0,1]) when enabled (spec 4.1.4).
    pub alpha_test: Option<(u32, f32)>,
    /// Stencil state when GL_STENCIL_TEST is enabled.
    pub stencil: Option<StencilState>,
    /// Depth function when GL_DEPTH_TEST is enabled (spec 4.1.6).
    pub depth_func: Option<u32>,
    pub depth_mask: bool,
    /// Blending when GL_BLEND is enabled.
    pub blend: Option<BlendState>,
    /// Logic op when GL_COLOR_LOGIC_OP is enabled (spec 4.1.10); takes precedence over blend.
    pub logic_op: Option<u32>,
    pub color_mask: [bool; 4],
    /// GL_DITHER (a no-op at 8 bits per channel, spec 4.1.9, as in Mesa).
    pub dither: bool,
    /// The polygon stipple pattern when GL_POLYGON_STIPPLE is enabled (spec 3.5.5), as in
    /// `state::PolygonStipple`: a fragment at window (x, y) is produced iff bit
    /// `31 - x % 32` of `rows[y % 32]` is set.
    pub polygon_stipple: Option<[u32; 32]>,
    /// Line stipple (factor 1..=256, pattern) when GL_LINE_STIPPLE is enabled (spec 3.4.2).
    pub line_stipple: Option<(u32, u16)>,
    /// Line width (already clamped to the supported range).
    pub line_width: f32,
    /// GL_POINT_SMOOTH and GL_LINE_SMOOTH (spec 3.3.1, 3.4.3): coverage-weighted alpha.
    pub point_smooth: bool,
    pub line_smooth: bool,
    /// Secondary colour is added (spec 3.9: GL_COLOR_SUM or lighting with separate specular).
    pub color_sum: bool,
    /// Fog when GL_FOG is enabled.
    pub fog: Option<FogState>,
    /// Texture units whose coordinates are interpolated and applied (bit u: unit u).
    pub tex_units: u32,
    pub texture: Option<Arc<dyn TextureStage>>,
    /// The SIMD level kernels run at.
    pub level: simd::Level,
    /// Tests only: no block kernel draws triangles of this state, the generic per-fragment
    /// path does (the reference the kernels are compared with).
    #[cfg(test)]
    pub generic_only: bool,
}

impl fmt::Debug for RenderState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("RenderState")
            .field("fb_width", &self.fb_width)
            .field("fb_height", &self.fb_height)
            .field("depth_func", &self.depth_func)
            .field("blend", &self.blend)
            .field("level", &self.level)
            .finish_non_exhaustive()
    }
}

impl Default for RenderState {
    fn default() -> Self {
        RenderState {
            fb: None,
            fb_width: 0,
            fb_height: 0,
            depth_bits: 0,
            stencil_bits: 0,
            alpha_bits: 0,
            draw_front: true,
            draw_back: false,
            scissor: None,
            alpha_test: None,
            stencil: None,
            depth_func: None,
            depth_mask: true,
            blend: None,
            logic_op: None,
            color_mask: [true; 4],
            dither: true,
            polygon_stipple: None,
            line_stipple: None,
            line_width: 1.0,
            point_smooth: false,
            line_smooth: false,
            color_sum: false,
            fog: None,
            tex_units: 0,
            texture: None,
            level: simd::Level::current(),
            #[cfg(test)]
            generic_only: false,
        }
    }
}

impl RenderState {
    /// A state drawing into `fb` with GL's initial values otherwise (tests, benchmarks and
    /// window-system code).
    pub fn for_framebuffer(fb: &SharedFramebuffer) -> RenderState {
        let mut st = RenderState::default();
        st.set_framebuffer(Some(fb.clone()));
        st
    }

    /// Points the snapshot at `fb`, copying its size and buffer depths.
    pub fn set_framebuffer(&mut self, fb: Option<SharedFramebuffer>) {
        let fb = fb.map(|f| {
            let c = *f.lock().unwrap_or_else(|e| e.into_inner()).config();
            (f, c)
        });
        self.set_framebuffer_with(fb);
    }

    /// `set_framebuffer` with the framebuffer's configuration already read.
    pub(crate) fn set_framebuffer_with(
        &mut self,
        fb: Option<(SharedFramebuffer, FramebufferConfig)>,
    ) {
        if let Some((_, c)) = &fb {
            self.fb_width = c.width;
            self.fb_height = c.height;
            self.depth_bits = c.depth_bits;
            self.stencil_bits = c.stencil_bits;
            self.alpha_bits = c.alpha_bits;
            if !c.double_buffered {
                self.draw_back = false;
            }
        } else {
            self.fb_width = 0;
            self.fb_height = 0;
        }
        self.fb = fb.map(|(f, _)| f);
    }

    /// The rectangle x0, y0, x1, y1 (exclusive) that fragments may be written in: the
    /// framebuffer (pixel ownership, spec 4.1.1) intersected with the scissor box.
    pub fn write_rect(&self) -> [i32; 4] {
        let mut r = [0, 0, self.fb_width as i32, self.fb_height as i32];
        if let Some([x, y, w, h]) = self.scissor {
            r[0] = r[0].max(x);
            r[1] = r[1].max(y);
            r[2] = r[2].min(x.saturating_add(w.max(0)));
            r[3] = r[3].min(y.saturating_add(h.max(0)));
        }
        r
    }

    /// Whether any colour buffer is written.
    pub fn draws_color(&self) -> bool {
        (self.draw_front || self.draw_back) && self.color_mask.iter().any(|&m| m)
    }
}
