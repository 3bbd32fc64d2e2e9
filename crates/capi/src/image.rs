//! Client memory of pixel images (spec 3.6.4 unpacking, 4.3.2 packing): how many bytes an
//! image command reads from or writes to the application, as the server computes them from
//! the pixel-store state (`unpack_image_size` / `pack_image_size`).

use std::ffi::c_void;

use gl::{GlError, Pixels, Reply};

use crate::convert::copy_bytes;
use crate::current::CapiContext;

/// The command failed and its error is already recorded.
#[derive(Debug)]
pub struct Recorded;

/// Which pixel-store layout an image uses: 3D images (glTexImage3D, ...) honour
/// SKIP_IMAGES / IMAGE_HEIGHT.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    Flat,
    Volume,
}

/// The bytes an unpacked image reads, with the unpack modes that lay them out (the command
/// carries both): None (no data) for a null pointer, a negative size or an invalid
/// format/type (the server then reports the error); Err after recording an error.
///
/// # Safety
/// `p` is null or points to the image as the unpack state lays it out.
pub unsafe fn image_in(
    cx: &mut CapiContext,
    layout: Layout,
    (w, h, d): (i32, i32, i32),
    format: u32,
    ty: u32,
    p: *const c_void,
) -> Result<Option<Pixels>, Recorded> {
    if p.is_null() || w < 0 || h < 0 || d < 0 {
        return Ok(None);
    }
    let size = match layout {
        Layout::Flat => cx.gl.unpack_image_size(w, h, d, format, ty),
        Layout::Volume => cx.gl.unpack_image_size_3d(w, h, d, format, ty),
    };
    let Some(n) = size else {
        return Ok(None);
    };
    // SAFETY: the image covers n bytes (caller's contract).
    let src = unsafe { std::slice::from_raw_parts(p as *const u8, n) };
    match cx.scratch_bytes.copy(src) {
        Ok(bytes) => Ok(Some(cx.gl.client_pixels(bytes))),
        Err(e) => {
            cx.error(e);
            Err(Recorded)
        }
    }
}

/// The bytes of a bitmap (glBitmap, glPolygonStipple): format GL_COLOR_INDEX, type GL_BITMAP.
///
/// # Safety
/// As [`image_in`].
pub unsafe fn bitmap_in(
    cx: &mut CapiContext,
    dims: (i32, i32, i32),
    p: *const u8,
) -> Result<Option<Pixels>, Recorded> {
    use gl::enums::{GL_BITMAP, GL_COLOR_INDEX};
    // SAFETY: caller's contract.
    unsafe {
        image_in(
            cx,
            Layout::Flat,
            dims,
            GL_COLOR_INDEX,
            GL_BITMAP,
            p as *const c_void,
        )
    }
}

/// The destination bytes a packed image writes, copied in so that bytes the pack state skips
/// keep their values. Empty when the size is invalid (the server reports the error); Err after
/// recording an error (null destination, no memory).
///
/// # Safety
/// `p` is null or points to the destination as the pack state lays it out.
pub unsafe fn image_out(
    cx: &mut CapiContext,
    layout: Layout,
    (w, h, d): (i32, i32, i32),
    format: u32,
    ty: u32,
    p: *mut c_void,
) -> Result<Vec<u8>, Recorded> {
    if w < 0 || h < 0 || d < 0 {
        return Ok(Vec::new());
    }
    let size = match layout {
        Layout::Flat => cx.gl.pack_image_size(w, h, d, format, ty),
        Layout::Volume => cx.gl.pack_image_size_3d(w, h, d, format, ty),
    };
    let Some(n) = size else {
        return Ok(Vec::new());
    };
    if n > 0 && p.is_null() {
        cx.null_pointer();
        return Err(Recorded);
    }
    // SAFETY: the destination covers n bytes (caller's contract).
    unsafe { copy_bytes(p as *const u8, n) }.map_err(|e| {
        cx.error(e);
        Recorded
    })
}

/// Copies the server's packed bytes back to the destination (at most `room` bytes).
///
/// # Safety
/// `p` has room for `room` bytes.
pub unsafe fn reply_out(r: &Reply, p: *mut c_void, room: usize) {
    if let Reply::Bytes(b) = r {
        let n = b.len().min(room);
        if n > 0 && !p.is_null() {
            // SAFETY: room bytes at p (caller's contract), n <= room.
            unsafe { std::ptr::copy_nonoverlapping(b.as_ptr(), p as *mut u8, n) };
        }
    }
}

/// A compressed image of `size` bytes (glCompressedTex*). A negative size gives no data:
/// the caller executes the command with it (so the server's earlier checks, e.g. of the
/// format, report first, as in Mesa) and then records GL_INVALID_VALUE via [`negative_size`].
///
/// # Safety
/// `p` points to `size` bytes.
pub unsafe fn compressed_in(cx: &mut CapiContext, size: i32, p: *const c_void) -> Option<Vec<u8>> {
    if size < 0 {
        return Some(Vec::new());
    }
    if size > 0 && p.is_null() {
        cx.null_pointer();
        return None;
    }
    // SAFETY: size bytes at p (caller's contract).
    unsafe { copy_bytes(p as *const u8, size as usize) }
        .map_err(|e| cx.error(e))
        .ok()
}

/// After executing a command whose client size was negative with no data: GL_INVALID_VALUE,
/// unless the server already recorded an earlier error.
pub fn negative_size(cx: &mut CapiContext, size: i64) {
    if size < 0 {
        cx.error(GlError::InvalidValue);
    }
}
