//! Implementation-dependent values (spec 6.2, tables 6.28-6.30, and the limits of GL 1.3-1.5
//! state in tables 6.15-6.18): the maxima glGet reports and every module enforces — texture
//! units and sizes, stack depths, lights, clip planes, evaluator order, pixel-map size,
//! viewport, point size and line width ranges, list nesting, the name stack, counter bits.
//!
//! Why a module of its own: these numbers are read by the state machine, the vertex stage,
//! the renderer and the texture code alike; kept here, at the bottom of the module graph
//! (`tests/module_layers.rs`), no stage imports another just for a constant.

/// Texture units the context exposes (GL_MAX_TEXTURE_UNITS).
pub const MAX_TEXTURE_UNITS: usize = 4;

/// GL_MAX_LIGHTS (table 6.28, at least 8).
pub const MAX_LIGHTS: usize = 8;

/// GL_MAX_CLIP_PLANES (at least 6).
pub const MAX_CLIP_PLANES: usize = 6;

/// GL_MAX_MODELVIEW_STACK_DEPTH (table 6.29, at least 32).
pub const MAX_MODELVIEW_STACK_DEPTH: usize = 32;

/// GL_MAX_PROJECTION_STACK_DEPTH (at least 2; Mesa uses 32).
pub const MAX_PROJECTION_STACK_DEPTH: usize = 32;

/// GL_MAX_TEXTURE_STACK_DEPTH (at least 2; Mesa uses 10).
pub const MAX_TEXTURE_STACK_DEPTH: usize = 10;

/// GL_MAX_ATTRIB_STACK_DEPTH (table 6.28, at least 16).
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (table 6.28, at least 16).
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// GL_MAX_EVAL_ORDER (table 6.28, at least 8).
pub const MAX_EVAL_ORDER: i32 = 30;

/// GL_MAX_PIXEL_MAP_TABLE.
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

/// GL_MAX_VIEWPORT_DIMS (table 6.28): viewport width and height are clamped to this.
pub const MAX_VIEWPORT_DIMS: [i32; 2] = [16384, 16384];

/// GL_ALIASED_POINT_SIZE_RANGE and GL_SMOOTH_POINT_SIZE_RANGE (table 6.28).
pub const POINT_SIZE_RANGE: [f32; 2] = [1.0, 255.0];

/// GL_SMOOTH_POINT_SIZE_GRANULARITY (as Mesa).
pub const POINT_SIZE_GRANULARITY: f32 = 0.1;

/// GL_ALIASED_LINE_WIDTH_RANGE and GL_SMOOTH_LINE_WIDTH_RANGE (table 6.29).
pub const LINE_WIDTH_RANGE: [f32; 2] = [1.0, 255.0];

/// GL_SMOOTH_LINE_WIDTH_GRANULARITY (as Mesa).
pub const LINE_WIDTH_GRANULARITY: f32 = 0.1;

/// GL_MAX_TEXTURE_LOD_BIAS (1.4).
pub const MAX_TEXTURE_LOD_BIAS: f32 = 16.0;

/// GL_QUERY_COUNTER_BITS: the counter is 64-bit internally, results are reported as 32-bit
/// (saturated), so the GL sees 32 bits.
pub const QUERY_COUNTER_BITS: i32 = 32;

/// GL_MAX_TEXTURE_SIZE.
pub const MAX_TEXTURE_SIZE: i32 = 2048;
/// GL_MAX_3D_TEXTURE_SIZE.
pub const MAX_3D_TEXTURE_SIZE: i32 = 256;
/// GL_MAX_CUBE_MAP_TEXTURE_SIZE.
pub const MAX_CUBE_MAP_TEXTURE_SIZE: i32 = 2048;
/// GL_MAX_LIST_NESTING.
pub const MAX_LIST_NESTING: i32 = 64;
/// GL_MAX_NAME_STACK_DEPTH.
pub const MAX_NAME_STACK_DEPTH: i32 = 64;
/// GL_SUBPIXEL_BITS.
pub const SUBPIXEL_BITS: i32 = 8;
/// GL_MAX_ELEMENTS_VERTICES (recommended, as Mesa).
pub const MAX_ELEMENTS_VERTICES: i32 = 3000;
/// GL_MAX_ELEMENTS_INDICES (recommended, as Mesa).
pub const MAX_ELEMENTS_INDICES: i32 = 3000;
