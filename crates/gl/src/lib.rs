//! softgl's GL server: a complete OpenGL 1.5 state machine and renderer in safe Rust.
//!
//! Every GL call is a [`Command`] executed by [`Context::execute`]; see `docs/ARCHITECTURE.md`.
#![forbid(unsafe_code)]

pub mod client;
pub mod command;
pub mod compare;
pub mod context;
mod dispatch;
pub mod enums;
pub mod error;
pub mod limits;
mod locks;
pub mod offscreen;
pub mod render_state;
pub mod types;

pub mod eval;
pub mod fragment;
pub mod framebuffer;
pub mod lists;
pub mod objects;
pub mod pixel;
pub mod primitive;
pub mod raster;
pub mod share;
pub mod state;
pub mod texture;
pub mod vertex;

#[cfg(test)]
mod context_tests;
#[cfg(test)]
mod replica_tests;

pub use command::Command;
pub use context::Context;
pub use error::GlError;
pub use framebuffer::{Framebuffer, FramebufferConfig, SharedFramebuffer};
pub use share::ShareGroup;
pub use types::{
    ArrayBlock, ArrayKind, Bytes, ClientArrays, Indices, Params, Pixels, Reply, Shared,
};
