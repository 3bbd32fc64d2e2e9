//! GLX 1.4 on Xlib (the GLX 1.4 specification, `../shared/reference/glx1.4.txt`): binds softgl
//! contexts to X11 windows, pixmaps and pbuffers.
//!
//! softgl renders into its own `gl::Framebuffer` and presents it with MIT-SHM `XShmPutImage`
//! (or `XPutImage` when the server has no MIT-SHM), so it needs nothing of the X server's GLX
//! extension: like Mesa's Xlib driver, it is a client-side GLX. libX11 and libXext are loaded at
//! run time (`x11-dl`), so building softgl needs no X development files, and a program that
//! never calls glX* never loads them.
//!
//! This crate is the window-system side; the C ABI (softgl-capi) keeps the exported glX*
//! entry points, which convert their C arguments (null checks, pointer reads, handles) and
//! call in here, and its context registry, which a GLX context is one entry of. A current
//! context reaches its drawables through the C ABI's window-system trait, implemented there by
//! forwarding to [`binding::Binding`]: GL commands never call into this crate, only glViewport,
//! glFlush / glFinish, make-current and glXSwapBuffers do.
//!
//! Modules:
//! - `xlib`: the run-time loaded libX11/libXext and X error trapping;
//! - `config`: FBConfigs and visuals, glXChooseFBConfig / glXChooseVisual matching and sorting
//!   (GLX 1.4 section 3.3.3), glXGetConfig / glXGetFBConfigAttrib; `visuals`: the X visuals
//!   behind them; `context_attribs`: glXCreateContextAttribsARB's attribute list;
//! - `drawable`: GLX drawables (windows, pixmaps, pbuffers) and their framebuffers, resizing;
//! - `present`: copying a framebuffer's colour buffer into an X drawable, by MIT-SHM or
//!   XPutImage;
//! - `context`: what GLX knows of its contexts (config, display, deferred destruction), and
//!   the drawables make-current binds; `binding`: a current context's drawables, and how it
//!   presents to them;
//! - `xfont`: glXUseXFont (bitmap display lists from X fonts);
//! - `error`: the X errors of the GLX spec, reported to the application's error handler.
//!
//! `unsafe` is needed for Xlib (every call takes a `Display*` the application owns) and for
//! the images' memory; every unsafe function says what its caller guarantees and every
//! unsafe block why it holds.
#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]

pub mod binding;
pub mod config;
pub mod context;
pub mod context_attribs;
pub mod drawable;
pub mod error;
pub mod present;
pub mod visuals;
pub mod xfont;
pub mod xlib;
