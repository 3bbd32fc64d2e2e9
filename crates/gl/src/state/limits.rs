//! Implementation-dependent values (spec tables 6.28-6.30) that are not tied to one state
//! group. Other modules (texture, lists, selection) enforce these same limits.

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
