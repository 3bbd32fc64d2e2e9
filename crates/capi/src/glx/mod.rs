//! GLX 1.4 on Xlib (the GLX 1.4 specification, `../shared/reference/glx1.4.txt`): binds softgl
//! contexts to X11 windows, pixmaps and pbuffers.
//!
//! softgl renders into its own `gl::Framebuffer` and presents it with MIT-SHM `XShmPutImage`
//! (or `XPutImage` when the server has no MIT-SHM), so it needs nothing of the X server's GLX
//! extension: like Mesa's Xlib driver, it is a client-side GLX. libX11 and libXext are loaded at
//! run time (`x11-dl`), so building softgl needs no X development files, and a program that
//! never calls glX* never loads them.
//!
//! Modules:
//! - `xlib`: the run-time loaded libX11/libXext and X error trapping;
//! - `config`: FBConfigs and visuals, glXChooseFBConfig / glXChooseVisual matching and sorting
//!   (GLX 1.4 section 3.3.3), glXGetConfig / glXGetFBConfigAttrib;
//! - `drawable`: GLX drawables (windows, pixmaps, pbuffers) and their framebuffers, resizing;
//! - `present`: copying a framebuffer's colour buffer into an X drawable;
//! - `context`: GLX contexts, make-current with separate draw and read drawables;
//! - `xfont`: glXUseXFont (bitmap display lists from X fonts);
//! - `entry`: the exported `glX*` entry points;
//! - `error`: the X errors of the GLX spec, reported to the application's error handler.

pub mod config;
pub mod context;
pub mod drawable;
pub mod entry;
pub mod error;
pub mod present;
pub mod xfont;
pub mod xlib;
