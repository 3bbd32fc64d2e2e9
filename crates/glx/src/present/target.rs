//! A presenter's image: an `XImage` the size of the framebuffer, the memory its pixels live
//! in (a MIT-SHM segment, `shm`, or softgl's own, sent with XPutImage, `put_image`), and what
//! each tile's part of it shows. The mechanisms differ in how the image is made, put and
//! released; converting into it is the same for both.

use std::ptr;

use gl::framebuffer::{ColorBuffer, Framebuffer};
use x11_dl::xlib::{Display, XImage, Xlib};
use x11_dl::xshm::XShmSegmentInfo;

use super::convert::{convert_cached, FrameConversion};
use super::layout::PixelLayout;
use super::{put_image, shm, PutPath};
use crate::xlib;

/// Where an image's pixels live.
pub(super) enum Memory {
    /// A System V shared-memory segment attached by the server (`info` is where the XImage's
    /// `obdata` points, so it is boxed).
    Shm(Box<XShmSegmentInfo>),
    /// softgl's own memory, sent with XPutImage (the XImage's `data` points into it).
    Heap(Vec<u8>),
}

/// An XImage the size of the framebuffer, and its memory.
pub struct Target {
    pub(super) image: *mut XImage,
    pub(super) width: u32,
    pub(super) height: u32,
    pub(super) layout: PixelLayout,
    pub(super) memory: Memory,
    /// What each tile's part of the image holds (see [`convert_cached`]).
    pub(super) shown: Vec<Option<u32>>,
}

impl Target {
    /// The image's pixel memory, its layout and what its tiles show (split borrows).
    fn parts(&mut self) -> (&mut [u8], &PixelLayout, &mut Vec<Option<u32>>) {
        // SAFETY: `image` is a live XImage owned by this Target.
        let len = unsafe { (*self.image).bytes_per_line as usize * (*self.image).height as usize };
        let pixels = match &mut self.memory {
            Memory::Heap(v) => &mut v[..len],
            // SAFETY: the segment is attached to this process at `shmaddr` with at least `len`
            // bytes (it was created for this image), and only this Target accesses it (the
            // server reads it only during a put, which is completed before the Target is
            // handed out again: `Presenter::take_target`).
            Memory::Shm(info) => unsafe {
                std::slice::from_raw_parts_mut(info.shmaddr as *mut u8, len)
            },
        };
        (pixels, &self.layout, &mut self.shown)
    }

    /// Converts `buffer` of `fb` into the image (see [`convert_cached`]).
    pub fn convert(&mut self, fb: &Framebuffer, buffer: ColorBuffer) {
        let stride = self.stride();
        let (pixels, layout, shown) = self.parts();
        convert_cached(fb, buffer, layout, pixels, stride, shown);
    }

    /// A conversion of `buffer` of `fb` into the image, tile by tile (see
    /// [`FrameConversion`]); None when `fb` has no such buffer or is not the image's size.
    pub fn conversion(
        &mut self,
        fb: &Framebuffer,
        buffer: ColorBuffer,
    ) -> Option<FrameConversion<'_>> {
        if (fb.width(), fb.height()) != (self.width, self.height) {
            return None;
        }
        let stride = self.stride();
        let (pixels, layout, shown) = self.parts();
        FrameConversion::new(fb, buffer, layout, pixels, stride, shown)
    }

    /// The X request this image is put with.
    pub(super) fn path(&self) -> PutPath {
        match self.memory {
            Memory::Shm(_) => PutPath::Shm,
            Memory::Heap(_) => PutPath::PutImage,
        }
    }

    /// Puts the whole image at the top-left of `drawable` with GC `gc`, by its mechanism.
    ///
    /// # Safety
    /// `dpy` is the open display the image was made on, `drawable` an XID of it (checked by
    /// the server) and `gc` a GC of it.
    pub(super) unsafe fn put(&self, x: &Xlib, dpy: *mut Display, drawable: u64, gc: usize) {
        match (&self.memory, xlib::xext()) {
            // SAFETY: as this function's contract; the image lives in its attached segment.
            (Memory::Shm(_), Some(xe)) => unsafe { shm::put(xe, dpy, drawable, gc, self) },
            // SAFETY: as this function's contract; the image's data is its heap memory (or,
            // without libXext, a segment mapped here, which XPutImage reads as well).
            _ => unsafe { put_image::put(x, dpy, drawable, gc, self) },
        }
    }

    /// Frees the image's server-side attachment (MIT-SHM) and its local memory.
    ///
    /// # Safety
    /// `dpy` is the open display the image was made on.
    pub(super) unsafe fn release(&mut self, dpy: *mut Display) {
        if let Memory::Shm(info) = &mut self.memory {
            // SAFETY: the segment was attached on `dpy` (open, per the caller).
            unsafe { shm::detach(dpy, info) };
        }
        self.free_local();
    }

    fn stride(&self) -> usize {
        // SAFETY: `image` is a live XImage owned by this Target.
        unsafe { (*self.image).bytes_per_line as usize }
    }

    /// Frees what is local to this process: the XImage structure and the segment mapping.
    /// Server-side resources (the SHM attachment) are released by `Presenter::release`, or by
    /// the server when the connection closes.
    fn free_local(&mut self) {
        if self.image.is_null() {
            return;
        }
        // SAFETY: `image` is a live XImage owned by this Target (not yet freed: it is null
        // after); its `data` is cleared first so that XDestroyImage frees only the structure
        // (the pixel memory is ours). The segment was attached by shmat and is detached once.
        unsafe {
            (*self.image).data = ptr::null_mut();
            if let Some(x) = xlib::xlib() {
                (x.XDestroyImage)(self.image);
            }
            if let Memory::Shm(info) = &mut self.memory {
                shm::unmap(info);
            }
        }
        self.image = ptr::null_mut();
    }
}

impl Drop for Target {
    fn drop(&mut self) {
        self.free_local();
    }
}
