//! softgl's C ABI: the drop-in `libGL.so.1` / `libOpenGL.so.0` / `libOSMesa.so.8`.
//!
//! Each GL entry point converts its C arguments to one canonical `gl::Command` (copying any
//! client memory the command reads) and executes it on the calling thread's current context
//! (`current`). Most entry points are generated from gl.xml by `tools/gen_capi.py`
//! (`generated/`); those that need client memory or return data are written by hand in the
//! modules below, named after what they do. `unsafe` lives here (and in softgl-simd) only:
//! every block says why it is sound, given the GL spec's contract on the caller's pointers.
#![allow(clippy::missing_safety_doc)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

pub mod convert;
pub mod current;
pub mod generated;
pub mod pnames;

pub mod arrays;
pub mod buffers;
pub mod client_pointers;
pub mod draw;
pub mod eval;
pub mod gets;
pub mod glx;
pub mod image;
pub mod lists;
pub mod objects;
pub mod osmesa;
pub mod osmesa_buffer;
pub mod pixels;
pub mod polygon_offset_ext;
pub mod procaddr;
pub mod remote;
pub mod scratch;
pub mod select;
pub mod surface;
pub mod textures;
pub mod trace;

pub use arrays::*;
pub use buffers::*;
pub use draw::*;
pub use eval::*;
pub use generated::aliases::*;
pub use generated::entry_points::*;
pub use gets::*;
pub use lists::*;
pub use objects::*;
pub use osmesa::*;
pub use pixels::*;
pub use polygon_offset_ext::*;
pub use procaddr::*;
pub use select::*;
pub use textures::*;

#[cfg(test)]
mod tests;
