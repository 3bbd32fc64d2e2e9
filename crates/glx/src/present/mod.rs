//! Presentation: copying a framebuffer's colour buffer into an X window or pixmap.
//!
//! softgl is a client-side GLX (GLX 1.4 section 2.1 allows the rendering to happen anywhere as
//! long as its results end up in the drawable): it renders into its own `gl::Framebuffer` and,
//! at glXSwapBuffers (GLX 1.4 section 3.3.10), glFlush/glFinish on a front buffer or pixmap,
//! and glXWaitGL (section 3.3.9), converts the colour buffer into an `XImage` laid out for the
//! drawable's visual and sends it:
//! - with MIT-SHM `XShmPutImage` when the server has the extension and attaching a segment
//!   works (the server reads the pixels straight from shared memory: a local display);
//! - with `XPutImage` otherwise (the pixels travel in the request: any display).
//!
//! The conversion ([`convert`]) is the hot path of every frame: GL's rows count from the bottom
//! and live in 64x64 tiles of RGBA8 words (R in the low byte), X's rows count from the top and
//! use the visual's channel masks. It runs row by row in parallel (rayon), one straight pass of
//! u32 shuffles per tile row, with a special case for the usual `0xff0000/0xff00/0xff` masks.
//!
//! Each drawable keeps its `XImage` (and shared-memory segment) and GC between frames
//! ([`Presenter`]), recreating the image when the framebuffer's size changes, and remembers
//! which tiles of the image hold a deferred clear's value ([`convert_cached`]): a background
//! that stays cleared from frame to frame is converted once.
//!
//! Synchronisation: the server must have read the segment before the next frame overwrites
//! it, and an error such as a window destroyed behind GLX's back (BadDrawable) must become an
//! `Err` instead of the application's error handler ending the program. A front-buffer present
//! waits for its put (`XSync` inside an error trap, `crate::xlib::trap`). glXSwapBuffers does
//! not: its one round trip is the window-size query that comes first
//! ([`Presenter::window_size`]), which also completes the previous swap's put (the server
//! handles requests in order) and traps its error; the put itself is only flushed, so the
//! server copies the frame while the application draws the next one. Any other present first
//! waits for an unfinished put (unless a later reply shows it is done). `SOFTGL_XSHM=0` turns
//! MIT-SHM off.
//!
//! Modules: `layout` (X pixel layouts), `convert` (the conversion, tile by tile), `target`
//! (an image and its memory), and one per mechanism: `shm` (MIT-SHM) and `put_image`
//! (XPutImage), and `side` (a put from another thread than the application's, on an X
//! connection of softgl's own). Which X drawable a GLX drawable presents to (a window, a pixmap, nothing for a
//! pbuffer) is the drawable's business (`crate::drawable`).

mod convert;
mod layout;
mod put_image;
mod shm;
pub mod side;
mod target;
#[cfg(test)]
mod tests;

use std::os::raw::c_ulong;
use std::ptr;

use gl::framebuffer::{ColorBuffer, Framebuffer};
use x11_dl::xlib::{Display, Visual, Xlib};

pub use convert::{convert, convert_cached, set_serial, FrameConversion};
pub use layout::PixelLayout;
pub use target::Target;

use crate::xlib::{self, BAD_ALLOC, BAD_DRAWABLE, BAD_MATCH};

/// Per drawable: the GC and image used to put frames, kept between frames.
pub struct Presenter {
    gc: usize,
    /// The image of the last put.
    target: Option<Target>,
    /// A second image, whose put is complete: a swap converts into it while the server may
    /// still be reading `target` (see `take_spare`).
    spare: Option<Target>,
    /// The serial of the last put that was not waited for (0: none): the server may still be
    /// reading the image's shared memory, and its error may still be unread.
    unsynced: c_ulong,
    /// False once MIT-SHM failed for this drawable, or when it is turned off.
    use_shm: bool,
}

// SAFETY: the XImage, the segment mapping and the GC are owned by this Presenter alone and
// are only used through `&mut Presenter` (GlxDrawable keeps it in a Mutex), so moving it to
// another thread cannot create shared access.
unsafe impl Send for Presenter {}

impl Default for Presenter {
    fn default() -> Self {
        let env_off = std::env::var("SOFTGL_XSHM").is_ok_and(|v| v == "0");
        Presenter {
            gc: 0,
            target: None,
            spare: None,
            unsynced: 0,
            use_shm: !env_off,
        }
    }
}

/// The X request that puts the image: which one a Presenter used last.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PutPath {
    Shm,
    PutImage,
}

impl Presenter {
    /// Turns MIT-SHM off (tests of the XPutImage path; displays where it misbehaves).
    pub fn disable_shm(&mut self) {
        self.use_shm = false;
    }

    /// Which path the current image uses (None before the first frame).
    pub fn path(&self) -> Option<PutPath> {
        self.target.as_ref().map(Target::path)
    }

    /// Frees what is local to this process, sending nothing to X (for a display being
    /// closed: the server frees the GC and the segment attachment with the connection).
    pub fn forget(&mut self) {
        self.target = None;
        self.spare = None;
        self.gc = 0;
        self.unsynced = 0;
    }

    /// Frees everything, server-side resources included.
    ///
    /// # Safety
    /// `dpy` is the open display the presenter has been putting to.
    pub unsafe fn release(&mut self, dpy: *mut Display) {
        let Some(x) = xlib::xlib() else { return };
        for mut t in [self.target.take(), self.spare.take()]
            .into_iter()
            .flatten()
        {
            // SAFETY: the target was made on `dpy` (open, per the caller).
            unsafe { t.release(dpy) };
        }
        if self.gc != 0 {
            // SAFETY: the GC was created on `dpy`.
            unsafe { (x.XFreeGC)(dpy, self.gc as _) };
            self.gc = 0;
        }
    }

    /// The size of X window `window` (XGetGeometry), in one round trip that also completes
    /// the last put: after it the server has read the image, and an error of that put is
    /// returned here (with the window gone: BadDrawable).
    ///
    /// # Safety
    /// `dpy` is an open display and `window` an XID of it (checked by the server, trapped).
    pub unsafe fn window_size(&mut self, dpy: *mut Display, window: u64) -> Result<(u32, u32), u8> {
        let also = std::mem::take(&mut self.unsynced);
        // SAFETY: `dpy` is open (caller).
        match unsafe { xlib::geometry(dpy, window, also) } {
            (_, Some(code)) => Err(code),
            (None, None) => Err(BAD_DRAWABLE),
            (Some((w, h, _)), None) => Ok((w, h)),
        }
    }

    /// Converts `buffer` of `fb` into an image for the drawable's visual (of the
    /// framebuffer's size) and puts it at the top-left of `drawable`. Err: the X error code
    /// (BadDrawable for a destroyed window, BadMatch for a visual softgl cannot convert to,
    /// BadAlloc when memory for the image ran out).
    ///
    /// `wait`: the put is waited for (XSync) and its error returned. Else it is only flushed:
    /// the server copies the image while the application goes on, and the next present (or
    /// [`Self::window_size`], which glXSwapBuffers calls first) makes sure the copy is done
    /// before the image is written again, and reports the put's error.
    ///
    /// # Safety
    /// `dpy` is an open display, `visual` a visual of it (of depth `depth`), and `drawable` an
    /// XID of it (its validity is checked by the server and trapped).
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn present(
        &mut self,
        dpy: *mut Display,
        drawable: u64,
        visual: *mut Visual,
        depth: i32,
        fb: &Framebuffer,
        buffer: ColorBuffer,
        wait: bool,
    ) -> Result<(), u8> {
        // SAFETY: as this function's contract.
        let mut t = unsafe { self.take_target(dpy, visual, depth, (fb.width(), fb.height())) }?;
        t.convert(fb, buffer);
        // SAFETY: as this function's contract.
        unsafe { self.put_target(dpy, drawable, t, wait) }
    }

    /// The image to present a framebuffer of `size` with, taken out of the presenter (to be
    /// converted into with the presenter unlocked, and given back by `put_target`): the
    /// last put is completed first (the server has read the image), and the image is made
    /// anew when its size is not `size`. Err: the last put's X error, BadMatch for a visual
    /// softgl cannot convert to, BadAlloc when memory for the image ran out.
    ///
    /// # Safety
    /// `dpy` is an open display and `visual` a visual of it, of depth `depth`.
    pub unsafe fn take_target(
        &mut self,
        dpy: *mut Display,
        visual: *mut Visual,
        depth: i32,
        (w, h): (u32, u32),
    ) -> Result<Target, u8> {
        let Some(x) = xlib::xlib() else {
            return Err(BAD_MATCH);
        };
        // SAFETY: as this function's contract.
        unsafe { self.complete(x, dpy) }?;
        let old = self.target.take();
        // SAFETY: as this function's contract.
        unsafe { self.reuse_or_create(x, dpy, old, visual, depth, (w, h)) }
    }

    /// `old` when it has size `(w, h)`, else (freeing `old`) a new image.
    ///
    /// # Safety
    /// As `take_target`; `old` was made on `dpy`.
    unsafe fn reuse_or_create(
        &mut self,
        x: &Xlib,
        dpy: *mut Display,
        old: Option<Target>,
        visual: *mut Visual,
        depth: i32,
        (w, h): (u32, u32),
    ) -> Result<Target, u8> {
        match old {
            Some(t) if (t.width, t.height) == (w, h) => Ok(t),
            old => {
                // SAFETY: as this function's contract.
                unsafe {
                    if let Some(mut old) = old {
                        old.release(dpy);
                    }
                    self.create_target(x, dpy, visual, depth, w, h)
                }
            }
        }
    }

    /// As `take_target`, for a swap that converts the next frame while the server may still
    /// be reading the last one (MIT-SHM reads the image's memory during the put): the image
    /// taken is the spare one, whose put is complete, so the last put need not be waited
    /// for; `put_target` then keeps the last put's image as the spare once its put is
    /// complete. The two images take turns, each remembering what it shows.
    ///
    /// # Safety
    /// As `take_target`.
    pub unsafe fn take_spare(
        &mut self,
        dpy: *mut Display,
        visual: *mut Visual,
        depth: i32,
        (w, h): (u32, u32),
    ) -> Result<Target, u8> {
        let Some(x) = xlib::xlib() else {
            return Err(BAD_MATCH);
        };
        let old = self.spare.take();
        // SAFETY: as this function's contract.
        unsafe { self.reuse_or_create(x, dpy, old, visual, depth, (w, h)) }
    }

    /// Gives back an image `take_spare` took, as the spare again (its put, if any, is
    /// complete), for a swap that puts nothing.
    ///
    /// # Safety
    /// `dpy` is the open display it was made on.
    pub unsafe fn restore_spare(&mut self, dpy: *mut Display, t: Target) {
        if let Some(mut other) = self.spare.replace(t) {
            // SAFETY: caller.
            unsafe { other.release(dpy) };
        }
    }

    /// Gives back the image `take_target` or `take_spare` took, holding a converted frame, and puts it at
    /// the top-left of `drawable` (see `present` for `wait` and the errors).
    ///
    /// # Safety
    /// As `present`; `t` came from `take_target` on this presenter and `dpy`.
    pub unsafe fn put_target(
        &mut self,
        dpy: *mut Display,
        drawable: u64,
        t: Target,
        wait: bool,
    ) -> Result<(), u8> {
        if let Some(mut last) = self.target.replace(t) {
            // The last put's image (when another present did not take it meanwhile): the
            // spare one once its put is complete, else freed.
            if self.unsynced == 0 && self.spare.is_none() {
                self.spare = Some(last);
            } else {
                // SAFETY: made on `dpy` (caller).
                unsafe { last.release(dpy) };
            }
        }
        let Some(x) = xlib::xlib() else {
            return Err(BAD_MATCH);
        };
        let Some(t) = self.target.as_ref() else {
            return Err(BAD_ALLOC);
        };
        let put = |x: &Xlib, gc: usize| {
            // SAFETY: `dpy` is open and `drawable` one of its XIDs (caller); `t` was made on
            // `dpy` and holds the converted frame; `gc` is a GC of `dpy`.
            unsafe { t.put(x, dpy, drawable, gc) }
        };
        if !wait && self.gc != 0 {
            // SAFETY: `dpy` is open (caller); XFlush only sends the buffered requests.
            unsafe {
                self.unsynced = xlib::next_request(dpy);
                put(x, self.gc);
                (x.XFlush)(dpy);
            }
            return Ok(());
        }
        let gc = &mut self.gc;
        // SAFETY: `dpy` is open and `drawable` one of its XIDs (errors are trapped).
        let ((), err) = unsafe {
            xlib::trap(dpy, |x| {
                if *gc == 0 {
                    *gc = (x.XCreateGC)(dpy, drawable, 0, ptr::null_mut()) as usize;
                }
                if *gc != 0 {
                    put(x, *gc);
                }
            })
        };
        // A failed XCreateGC leaves `gc` 0 (tried again next frame); a failed put keeps a
        // good GC for the next one.
        err.map_or(Ok(()), Err)
    }

    /// Waits for the last put that was not waited for, unless the server is known to have
    /// handled it already (a reply to a later request has arrived); Err: its X error.
    ///
    /// # Safety
    /// `dpy` is the open display of that put.
    unsafe fn complete(&mut self, x: &Xlib, dpy: *mut Display) -> Result<(), u8> {
        let serial = std::mem::take(&mut self.unsynced);
        // SAFETY: `dpy` is open (caller).
        if serial == 0 || unsafe { (x.XLastKnownRequestProcessed)(dpy) } >= serial {
            return Ok(());
        }
        // SAFETY: `dpy` is open (caller); the trap's XSync waits for the put.
        let ((), err) = unsafe { xlib::trap_with(dpy, true, serial, |_| ()) };
        err.map_or(Ok(()), Err)
    }

    /// A new image of `w` x `h` for `visual`: in shared memory when possible, else in ours.
    ///
    /// # Safety
    /// `dpy` is an open display and `visual` one of its visuals, of depth `depth`.
    unsafe fn create_target(
        &mut self,
        x: &Xlib,
        dpy: *mut Display,
        visual: *mut Visual,
        depth: i32,
        w: u32,
        h: u32,
    ) -> Result<Target, u8> {
        if visual.is_null() || depth <= 0 {
            return Err(BAD_MATCH);
        }
        if self.use_shm {
            // SAFETY: as this function's contract.
            match unsafe { shm::create(dpy, visual, depth, w, h) } {
                Some(t) => return Ok(t),
                None => self.use_shm = false,
            }
        }
        // SAFETY: as this function's contract.
        unsafe { put_image::create(x, dpy, visual, depth, w, h) }
    }
}
