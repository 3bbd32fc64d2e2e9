//! softgl's image tests: the C scenes of `tests/scenes` rendered through softgl's libOSMesa are
//! compared with the references Mesa (llvmpipe) rendered from the same sources
//! (`tests/refs/*.png`, made by `scripts/gen-refs.sh`).
//!
//! - [`image`]: RGBA8 images, PAM (what scenes write) and PNG (what references are) files.
//! - [`compare`]: per-channel tolerance plus a cap on differing pixels, and the diff picture.
//! - [`scenes`]: the table of scenes with their tolerances and expected failures.
//! - [`harness`]: building a scene with `cc` against Mesa or softgl and running it.
//! - [`levels`]: a scene at every SIMD level the CPU has, which must give identical images.
//! - [`xvfb`]: a private X server per test, stopped by its PID.
//! - [`x11`]: the X11 programs of `tests/x11` (freeglut, GLX) on softgl or Mesa, their table,
//!   and glxgears.

pub mod compare;
pub mod harness;
pub mod image;
pub mod levels;
pub mod scenes;
pub mod x11;
pub mod xvfb;

pub use compare::{Comparison, Tolerance};
pub use image::Image;
pub use scenes::{Expect, SceneSpec};
