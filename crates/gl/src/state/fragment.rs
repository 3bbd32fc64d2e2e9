//! Per-fragment operation state (spec 4.1; table 6.19): scissor (GL_SCISSOR_BIT), stencil
//! (GL_STENCIL_BUFFER_BIT, with its clear value and writemask from table 6.20), depth
//! (GL_DEPTH_BUFFER_BIT, with its clear value and writemask), and the colour operations —
//! alpha test, blending, dithering, logic op — which belong to GL_COLOR_BUFFER_BIT together
//! with `framebuffer_ctl::ColorBufferCtl`.

use crate::enums::*;

/// GL_SCISSOR_BIT.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ScissorState {
    /// GL_SCISSOR_TEST: false.
    pub enabled: bool,
    /// GL_SCISSOR_BOX x, y, width, height: 0,0 and the window size at first make-current.
    pub rect: [i32; 4],
}

/// All ones in the stencil bits (drawables have 8 stencil bits or none).
pub const STENCIL_ONES: u32 = 0xFF;

/// GL_STENCIL_BUFFER_BIT.
#[derive(Clone, Debug, PartialEq)]
pub struct StencilState {
    /// GL_STENCIL_TEST: false.
    pub enabled: bool,
    /// GL_STENCIL_FUNC: GL_ALWAYS.
    pub func: u32,
    /// GL_STENCIL_VALUE_MASK: all ones — of the 8 stencil bits a drawable has at most, so
    /// queries read 0xFF as Mesa's do.
    pub value_mask: u32,
    /// GL_STENCIL_REF: 0 (stored unclamped; clamped to [0, 2^s - 1] when used and queried).
    pub reference: i32,
    /// GL_STENCIL_FAIL: GL_KEEP.
    pub fail: u32,
    /// GL_STENCIL_PASS_DEPTH_FAIL: GL_KEEP.
    pub depth_fail: u32,
    /// GL_STENCIL_PASS_DEPTH_PASS: GL_KEEP.
    pub depth_pass: u32,
    /// GL_STENCIL_WRITEMASK: all ones of the 8 stencil bits (0xFF, as Mesa).
    pub writemask: u32,
    /// GL_STENCIL_CLEAR_VALUE: 0 (masked to the stencil bits when used).
    pub clear: i32,
}

impl Default for StencilState {
    fn default() -> Self {
        StencilState {
            enabled: false,
            func: GL_ALWAYS,
            value_mask: STENCIL_ONES,
            reference: 0,
            fail: GL_KEEP,
            depth_fail: GL_KEEP,
            depth_pass: GL_KEEP,
            writemask: STENCIL_ONES,
            clear: 0,
        }
    }
}

/// GL_DEPTH_BUFFER_BIT.
#[derive(Clone, Debug, PartialEq)]
pub struct DepthState {
    /// GL_DEPTH_TEST: false.
    pub enabled: bool,
    /// GL_DEPTH_FUNC: GL_LESS.
    pub func: u32,
    /// GL_DEPTH_WRITEMASK: true.
    pub writemask: bool,
    /// GL_DEPTH_CLEAR_VALUE: 1 (clamped to [0,1]).
    pub clear: f64,
}

impl Default for DepthState {
    fn default() -> Self {
        DepthState {
            enabled: false,
            func: GL_LESS,
            writemask: true,
            clear: 1.0,
        }
    }
}

/// Alpha test, blending, dithering and logic op: the per-fragment half of GL_COLOR_BUFFER_BIT.
#[derive(Clone, Debug, PartialEq)]
pub struct ColorOpsState {
    /// GL_ALPHA_TEST: false.
    pub alpha_test: bool,
    /// GL_ALPHA_TEST_FUNC: GL_ALWAYS.
    pub alpha_func: u32,
    /// GL_ALPHA_TEST_REF: 0 (clamped to [0,1]).
    pub alpha_ref: f32,
    /// GL_BLEND: false.
    pub blend: bool,
    /// GL_BLEND_SRC_RGB: GL_ONE.
    pub blend_src_rgb: u32,
    /// GL_BLEND_SRC_ALPHA: GL_ONE.
    pub blend_src_alpha: u32,
    /// GL_BLEND_DST_RGB: GL_ZERO.
    pub blend_dst_rgb: u32,
    /// GL_BLEND_DST_ALPHA: GL_ZERO.
    pub blend_dst_alpha: u32,
    /// GL_BLEND_EQUATION: GL_FUNC_ADD.
    pub blend_equation: u32,
    /// GL_BLEND_COLOR: 0,0,0,0 (clamped to [0,1]).
    pub blend_color: [f32; 4],
    /// GL_DITHER: true.
    pub dither: bool,
    /// GL_INDEX_LOGIC_OP: false.
    pub index_logic_op: bool,
    /// GL_COLOR_LOGIC_OP: false.
    pub color_logic_op: bool,
    /// GL_LOGIC_OP_MODE: GL_COPY.
    pub logic_op: u32,
}

impl Default for ColorOpsState {
    fn default() -> Self {
        ColorOpsState {
            alpha_test: false,
            alpha_func: GL_ALWAYS,
            alpha_ref: 0.0,
            blend: false,
            blend_src_rgb: GL_ONE,
            blend_src_alpha: GL_ONE,
            blend_dst_rgb: GL_ZERO,
            blend_dst_alpha: GL_ZERO,
            blend_equation: GL_FUNC_ADD,
            blend_color: [0.0; 4],
            dither: true,
            index_logic_op: false,
            color_logic_op: false,
            logic_op: GL_COPY,
        }
    }
}
