//! Pixel rectangles: pixel store, transfer and maps, DrawPixels, ReadPixels, CopyPixels,
//! Bitmap (spec 3.6-3.7, 4.3). Owner: pixel.
//!
//! The storage and transfer state itself lives in `State` (`pack`, `unpack`, `pixel_transfer`,
//! `pixel_maps`, owner: state); the types and their setters are defined here so that every
//! command that moves pixels (including texture images) shares one implementation.

#[cfg(test)]
mod cmd_tests;
mod cmds;
#[cfg(test)]
mod codec_tests;
pub mod depth_stencil;
mod draw;
#[cfg(test)]
mod draw_tests;
#[cfg(test)]
mod fb_tests;
#[cfg(test)]
mod fog_tests;
pub mod format;
pub mod pack;
pub mod pipeline;
pub mod rect;
pub mod store;
pub mod transfer;
pub mod unpack;
pub mod words;

pub use format::{PixelDesc, PixelFormat, PixelType};
pub use store::{Layout, PixelStoreModes};
pub use transfer::{PixelMaps, PixelTransferModes};
pub use unpack::Groups;
