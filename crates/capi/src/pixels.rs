//! Pixel rectangles (spec 3.6, 4.3): glDrawPixels, glBitmap, glPolygonStipple, glReadPixels,
//! glGetPolygonStipple, and the pixel maps. Image bytes are copied as `image` describes.
#![allow(non_snake_case)]

use std::ffi::c_void;

use gl::enums::*;
use gl::{Command, GlError, Reply};

use crate::convert::read_slice;
use crate::current::with_current;
use crate::gets::write_out;
use crate::image::{bitmap_in, image_in, image_out, reply_out, Layout};

/// # Safety
/// `pixels` is null or holds the image as the unpack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glDrawPixels(
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    with_current((), |cx| {
        // SAFETY: caller's contract.
        let Ok(data) =
            (unsafe { image_in(cx, Layout::Flat, (width, height, 1), format, ty, pixels) })
        else {
            return;
        };
        cx.execute(Command::DrawPixels {
            w: width,
            h: height,
            format,
            ty,
            data,
        });
    })
}

/// # Safety
/// `bitmap` is null or holds the bitmap as the unpack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glBitmap(
    width: i32,
    height: i32,
    xorig: f32,
    yorig: f32,
    xmove: f32,
    ymove: f32,
    bitmap: *const u8,
) {
    with_current((), |cx| {
        let dims = (width, height, 1);
        // SAFETY: caller's contract.
        let Ok(data) = (unsafe { bitmap_in(cx, dims, bitmap) }) else {
            return;
        };
        cx.execute(Command::Bitmap {
            w: width,
            h: height,
            xorig,
            yorig,
            xmove,
            ymove,
            data,
        });
    })
}

/// # Safety
/// `mask` holds a 32x32 bitmap as the unpack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const u8) {
    with_current((), |cx| {
        if mask.is_null() {
            return cx.null_pointer();
        }
        let dims = (32, 32, 1);
        // SAFETY: caller's contract.
        let Ok(data) = (unsafe { bitmap_in(cx, dims, mask) }) else {
            return;
        };
        cx.execute(Command::PolygonStipple {
            pattern: data.unwrap_or_else(|| cx.gl.client_pixels(Vec::new())),
        });
    })
}

/// # Safety
/// `pixels` has room for the image as the pack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glReadPixels(
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    pixels: *mut c_void,
) {
    with_current((), |cx| {
        // SAFETY: caller's contract.
        let Ok(dest) =
            (unsafe { image_out(cx, Layout::Flat, (width, height, 1), format, ty, pixels) })
        else {
            return;
        };
        let room = dest.len();
        let r = cx.execute(Command::ReadPixels {
            x,
            y,
            w: width,
            h: height,
            format,
            ty,
            dest,
        });
        // SAFETY: room bytes at pixels (caller's contract).
        unsafe { reply_out(&r, pixels, room) };
    })
}

/// # Safety
/// `mask` has room for a 32x32 bitmap as the pack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut u8) {
    with_current((), |cx| {
        let p = mask as *mut c_void;
        // SAFETY: caller's contract.
        let Ok(dest) =
            (unsafe { image_out(cx, Layout::Flat, (32, 32, 1), GL_COLOR_INDEX, GL_BITMAP, p) })
        else {
            return;
        };
        let room = dest.len();
        let r = cx.execute(Command::GetPolygonStipple { dest });
        // SAFETY: room bytes at mask (caller's contract).
        unsafe { reply_out(&r, p, room) };
    })
}

/// Whether a pixel map holds indices (kept as integers) rather than colour components
/// (integers map linearly to [0,1]).
fn is_index_map(map: u32) -> bool {
    matches!(map, GL_PIXEL_MAP_I_TO_I | GL_PIXEL_MAP_S_TO_S)
}

/// Sizes beyond any GL_MAX_PIXEL_MAP_TABLE are rejected before copying.
const MAP_LIMIT: i32 = 1 << 16;

/// # Safety
/// `values` holds `mapsize` values.
unsafe fn pixel_map<T: Copy>(map: u32, mapsize: i32, values: *const T, conv: impl Fn(T) -> f32) {
    with_current((), |cx| {
        if !(0..=MAP_LIMIT).contains(&mapsize) {
            return cx.error(GlError::InvalidValue);
        }
        // SAFETY: caller's contract.
        let Some(v) = (unsafe { read_slice(values, mapsize as usize) }) else {
            return cx.null_pointer();
        };
        let values = v.into_iter().map(conv).collect();
        cx.execute(Command::PixelMap { map, values });
    })
}

/// # Safety
/// `values` holds `mapsize` values.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapfv(map: u32, mapsize: i32, values: *const f32) {
    // SAFETY: caller's contract.
    unsafe { pixel_map(map, mapsize, values, |x| x) }
}

/// # Safety
/// `values` holds `mapsize` values.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapuiv(map: u32, mapsize: i32, values: *const u32) {
    let index = is_index_map(map);
    // SAFETY: caller's contract.
    unsafe {
        pixel_map(map, mapsize, values, |x| {
            if index {
                x as f32
            } else {
                (x as f64 / u32::MAX as f64) as f32
            }
        })
    }
}

/// # Safety
/// `values` holds `mapsize` values.
#[no_mangle]
pub unsafe extern "C" fn glPixelMapusv(map: u32, mapsize: i32, values: *const u16) {
    let index = is_index_map(map);
    // SAFETY: caller's contract.
    unsafe {
        pixel_map(map, mapsize, values, |x| {
            if index {
                x as f32
            } else {
                x as f32 / u16::MAX as f32
            }
        })
    }
}

/// # Safety
/// `values` has room for the map's size.
unsafe fn get_pixel_map<T: Copy>(map: u32, values: *mut T, conv: impl Fn(f32) -> T) {
    with_current((), |cx| {
        if let Reply::Floats(v) = cx.execute(Command::GetPixelMap { map }) {
            let out: Vec<T> = v.into_iter().map(conv).collect();
            // SAFETY: room for the map (caller's contract).
            unsafe { write_out(cx, &out, values) };
        }
    })
}

/// # Safety
/// `values` has room for the map's size.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapfv(map: u32, values: *mut f32) {
    // SAFETY: caller's contract.
    unsafe { get_pixel_map(map, values, |x| x) }
}

/// # Safety
/// `values` has room for the map's size.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapuiv(map: u32, values: *mut u32) {
    let index = is_index_map(map);
    // SAFETY: caller's contract.
    unsafe {
        get_pixel_map(map, values, |x| {
            if index {
                x.round().max(0.0) as u32
            } else {
                // Mesa truncates here (and rounds for the ushort query).
                (x.clamp(0.0, 1.0) as f64 * u32::MAX as f64) as u32
            }
        })
    }
}

/// # Safety
/// `values` has room for the map's size.
#[no_mangle]
pub unsafe extern "C" fn glGetPixelMapusv(map: u32, values: *mut u16) {
    let index = is_index_map(map);
    // SAFETY: caller's contract.
    unsafe {
        get_pixel_map(map, values, |x| {
            if index {
                x.round().clamp(0.0, 65535.0) as u16
            } else {
                (x.clamp(0.0, 1.0) * 65535.0).round() as u16
            }
        })
    }
}
