//! The OSMesa API (ABI of Mesa's `GL/osmesa.h`): off-screen contexts rendering into a buffer
//! the application owns. Errors behave as Mesa 22's (checked against it): NULL or GL_FALSE
//! returns; a bad OSMesaPixelStore / OSMesaGetIntegerv argument is ignored without a GL error;
//! failing OSMesaGetDepthBuffer / OSMesaGetColorBuffer leave the out-parameters untouched.
//! Unlike Mesa, softgl has no colour-index contexts, renders 8 bits a channel into
//! GL_UNSIGNED_SHORT / GL_FLOAT buffers, and creates no context for versions above 1.5 or the
//! core profile (Mesa, a 4.5 implementation, refuses what it cannot provide too). Context
//! handles are registry ids (see `current`), so a bad handle from C is rejected, never
//! dereferenced.
//!
//! A share context shares its display lists, texture objects and buffer objects with the new
//! context (its `gl::ShareGroup`), as Mesa's OSMesa does.
//!
//! Not done yet: OSMesaColorClamp has no effect (softgl's colour buffers are 8-bit fixed
//! point, which always clamps).
#![allow(non_snake_case)]

use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;

use gl::enums::*;
use gl::{Framebuffer, FramebufferConfig};

use crate::current::{self, register, with_context, with_current, CapiContext};
use crate::osmesa_buffer::{bytes_per_pixel, pixel_bytes, OsmesaBinding};
use crate::procaddr::{lookup_proc, ProcFn};

pub const OSMESA_ROW_LENGTH: i32 = 0x10;
pub const OSMESA_Y_UP: i32 = 0x11;
pub const OSMESA_WIDTH: i32 = 0x20;
pub const OSMESA_HEIGHT: i32 = 0x21;
pub const OSMESA_FORMAT: i32 = 0x22;
pub const OSMESA_TYPE: i32 = 0x23;
pub const OSMESA_MAX_WIDTH: i32 = 0x24;
pub const OSMESA_MAX_HEIGHT: i32 = 0x25;
pub const OSMESA_DEPTH_BITS: i32 = 0x30;
pub const OSMESA_STENCIL_BITS: i32 = 0x31;
pub const OSMESA_ACCUM_BITS: i32 = 0x32;
pub const OSMESA_PROFILE: i32 = 0x33;
pub const OSMESA_CORE_PROFILE: i32 = 0x34;
pub const OSMESA_COMPAT_PROFILE: i32 = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: i32 = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: i32 = 0x37;

/// Largest drawable (llvmpipe's maximum 2D texture size, what Mesa reports).
pub const MAX_SIZE: i32 = 16384;

/// Runs `f` with panics contained (OSMesa calls must not unwind into C either).
fn contain<R>(default: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(default)
}

fn handle(id: usize) -> *mut c_void {
    id as *mut c_void
}

/// Rounds requested depth bits as Mesa does: 16 or 24 (32-bit requests get 24).
fn depth_bits(bits: i32) -> u8 {
    match bits {
        i32::MIN..=0 => 0,
        1..=16 => 16,
        _ => 24,
    }
}

fn create(format: u32, depth: i32, stencil: i32, accum: i32, share: *mut c_void) -> *mut c_void {
    if bytes_per_pixel(format).is_none() {
        return null_mut();
    }
    let group = if share.is_null() {
        None
    } else {
        match current::share_group(share as usize) {
            Some(g) => Some(g),
            None => return null_mut(),
        }
    };
    let mut ctx = CapiContext::new(
        format,
        depth_bits(depth),
        if stencil > 0 { 8 } else { 0 },
        if accum > 0 { 16 } else { 0 },
    );
    if let Some(g) = group {
        ctx.gl = gl::Context::with_share_group(g);
    }
    match crate::remote::new_context(&ctx.gl.share_group()) {
        Ok(r) => ctx.remote = r,
        Err(crate::remote::Unreachable) => return null_mut(),
    }
    handle(register(ctx))
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: u32, sharelist: *mut c_void) -> *mut c_void {
    contain(null_mut(), || create(format, 24, 8, 0, sharelist))
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(
    format: u32,
    depth_bits: i32,
    stencil_bits: i32,
    accum_bits: i32,
    sharelist: *mut c_void,
) -> *mut c_void {
    contain(null_mut(), || {
        create(format, depth_bits, stencil_bits, accum_bits, sharelist)
    })
}

/// Attribute list: (name, value) pairs ended by 0. Only the compatibility profile of versions
/// up to 1.5 can be created; Mesa returns NULL for versions it cannot provide, so does softgl
/// for 2.0 and later (and for the core profile, which needs 3.1).
///
/// # Safety
/// `attribs` is null or a 0-terminated list of pairs.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attribs: *const i32,
    sharelist: *mut c_void,
) -> *mut c_void {
    contain(null_mut(), || {
        let (mut format, mut depth, mut stencil, mut accum) = (GL_RGBA, 24, 8, 0);
        let (mut major, mut minor) = (1, 0);
        let mut i = 0;
        while !attribs.is_null() {
            // SAFETY: the list is 0-terminated pairs (caller's contract).
            let name = unsafe { attribs.add(i).read() };
            if name == 0 {
                break;
            }
            // SAFETY: as above, a value follows every name.
            let value = unsafe { attribs.add(i + 1).read() };
            match name {
                OSMESA_FORMAT => format = value as u32,
                OSMESA_DEPTH_BITS => depth = value,
                OSMESA_STENCIL_BITS => stencil = value,
                OSMESA_ACCUM_BITS => accum = value,
                OSMESA_PROFILE if value == OSMESA_COMPAT_PROFILE => {}
                OSMESA_PROFILE => return null_mut(),
                OSMESA_CONTEXT_MAJOR_VERSION => major = value,
                OSMESA_CONTEXT_MINOR_VERSION => minor = value,
                _ => return null_mut(),
            }
            i += 2;
        }
        if major < 1 || minor < 0 || (major, minor) > (1, 5) {
            return null_mut();
        }
        create(format, depth, stencil, accum, sharelist)
    })
}

#[no_mangle]
pub extern "C" fn OSMesaDestroyContext(ctx: *mut c_void) {
    contain((), || {
        current::unregister(ctx as usize);
    })
}

/// Binds `ctx` to this thread, rendering into `buffer` (width x height pixels of the context's
/// format with `ty` components, see `osmesa_buffer::pixel_bytes`).
/// OSMesaMakeCurrent(NULL, NULL, ..) releases the current context.
///
/// # Safety
/// `buffer` stays valid for width * height pixels (or ROW_LENGTH * height) while bound.
#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: *mut c_void,
    buffer: *mut c_void,
    ty: u32,
    width: i32,
    height: i32,
) -> u8 {
    contain(GL_FALSE as u8, || {
        if ctx.is_null() && buffer.is_null() {
            with_current((), |c| c.copy_out());
            current::set_current(None);
            return GL_TRUE as u8;
        }
        let id = ctx as usize;
        let Some(format) = with_context(id, None, |c| Some(c.osmesa_format)) else {
            return GL_FALSE as u8;
        };
        if buffer.is_null()
            || pixel_bytes(format, ty).is_none()
            || !(1..=MAX_SIZE).contains(&width)
            || !(1..=MAX_SIZE).contains(&height)
        {
            return GL_FALSE as u8;
        }
        with_current((), |c| c.copy_out());
        if !current::set_current(Some(id)) {
            return GL_FALSE as u8;
        }
        with_current(GL_FALSE as u8, |c| {
            bind(c, buffer as usize, ty, width, height);
            GL_TRUE as u8
        })
    })
}

/// Points the context at the application's buffer, (re)creating its framebuffer on a size
/// change.
fn bind(c: &mut CapiContext, buffer: usize, ty: u32, width: i32, height: i32) {
    let reuse = c
        .osmesa
        .as_ref()
        .filter(|b| b.width == width && b.height == height)
        .map(|b| b.fb.clone());
    let fb = reuse.unwrap_or_else(|| {
        Framebuffer::shared(FramebufferConfig {
            width: width as u32,
            height: height as u32,
            depth_bits: c.depth_bits,
            stencil_bits: c.stencil_bits,
            accum_bits: c.accum_bits,
            alpha_bits: 8,
            double_buffered: false,
        })
    });
    let (row_length, y_up) = c
        .osmesa
        .as_ref()
        .map_or((0, true), |b| (b.row_length, b.y_up));
    c.osmesa = Some(OsmesaBinding {
        buffer,
        ty,
        width,
        height,
        row_length,
        y_up,
        fb: fb.clone(),
        depth: Vec::new(),
    });
    match &mut c.remote {
        Some(r) => {
            let config = wire::ContextConfig {
                alpha_bits: 8,
                depth_bits: c.depth_bits,
                stencil_bits: c.stencil_bits,
                accum_bits: c.accum_bits,
                double_buffered: false,
            };
            r.set_drawable(fb);
            crate::remote::bind(r, &mut c.gl, width as u32, height as u32, config);
        }
        None => c.gl.make_current(Some(fb)),
    }
}

#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> *mut c_void {
    contain(null_mut(), || {
        current::current_id().map_or(null_mut(), handle)
    })
}

#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: i32, value: i32) {
    with_current((), |c| match pname {
        OSMESA_ROW_LENGTH if value < 0 => {}
        OSMESA_ROW_LENGTH | OSMESA_Y_UP => {
            // A current context always has a binding (only OSMesaMakeCurrent makes one current).
            if let Some(b) = c.osmesa.as_mut() {
                if pname == OSMESA_ROW_LENGTH {
                    b.row_length = value;
                } else {
                    b.y_up = value != 0;
                }
            }
        }
        _ => {}
    })
}

/// # Safety
/// `value` is null or points to one writable GLint.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: i32, value: *mut i32) {
    with_current((), |c| {
        let b = c.osmesa.as_ref();
        let v = match pname {
            OSMESA_WIDTH => b.map_or(0, |b| b.width),
            OSMESA_HEIGHT => b.map_or(0, |b| b.height),
            OSMESA_FORMAT => c.osmesa_format as i32,
            OSMESA_TYPE => b.map_or(0, |b| b.ty as i32),
            OSMESA_ROW_LENGTH => b.map_or(0, |b| b.row_length),
            OSMESA_Y_UP => b.map_or(1, |b| b.y_up as i32),
            OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_SIZE,
            _ => return,
        };
        if value.is_null() {
            return c.null_pointer();
        }
        // SAFETY: non-null, one writable GLint (caller's contract).
        unsafe { value.write_unaligned(v) };
    })
}

/// Writes each (pointer, value) pair whose pointer is non-null.
///
/// # Safety
/// Every non-null pointer is writable.
unsafe fn out4(w: *mut i32, h: *mut i32, third: *mut i32, buf: *mut *mut c_void, v: [usize; 4]) {
    // SAFETY: non-null pointers are writable (caller's contract).
    unsafe {
        if !w.is_null() {
            w.write_unaligned(v[0] as i32);
        }
        if !h.is_null() {
            h.write_unaligned(v[1] as i32);
        }
        if !third.is_null() {
            third.write_unaligned(v[2] as i32);
        }
        if !buf.is_null() {
            buf.write_unaligned(v[3] as *mut c_void);
        }
    }
}

/// The context's depth buffer as Mesa lays it out: 16-bit values (2 bytes each) for a 16-bit
/// depth buffer, else 24-bit values in the low bits of 4-byte words with the stencil value in
/// the high byte (Z24S8); bottom row first,
/// refreshed here and at glFlush/glFinish.
///
/// # Safety
/// Every non-null pointer is writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: *mut c_void,
    width: *mut i32,
    height: *mut i32,
    bytes_per_value: *mut i32,
    buffer: *mut *mut c_void,
) -> u8 {
    let v = contain([0; 4], || {
        with_context(c as usize, [0; 4], |c| {
            if c.depth_bits == 0 || c.osmesa.as_ref().is_none_or(|b| b.buffer == 0) {
                return [0; 4];
            }
            let bpv = if c.depth_bits == 16 { 2 } else { 4 };
            let b = c.osmesa.as_ref().expect("checked above");
            let stale = b.depth.len() != b.width as usize * b.height as usize * bpv;
            if !c.depth_requested || stale {
                // First request (or a new size): copy now, the caller reads w*h values.
                c.depth_requested = true;
                c.rendered = true;
            }
            c.copy_out();
            let b = c.osmesa.as_ref().expect("checked above");
            [
                b.width as usize,
                b.height as usize,
                bpv,
                b.depth.as_ptr() as usize,
            ]
        })
    });
    if v[3] == 0 {
        return GL_FALSE as u8;
    }
    // SAFETY: caller's contract.
    unsafe { out4(width, height, bytes_per_value, buffer, v) };
    GL_TRUE as u8
}

/// The application's colour buffer, brought up to date first.
///
/// # Safety
/// Every non-null pointer is writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: *mut c_void,
    width: *mut i32,
    height: *mut i32,
    format: *mut i32,
    buffer: *mut *mut c_void,
) -> u8 {
    let v = contain([0; 4], || {
        with_context(c as usize, [0; 4], |c| {
            let Some(buffer) = c.osmesa.as_ref().map(|b| b.buffer).filter(|b| *b != 0) else {
                return [0; 4];
            };
            c.copy_out();
            let b = c.osmesa.as_ref().expect("checked above");
            [
                b.width as usize,
                b.height as usize,
                c.osmesa_format as usize,
                buffer,
            ]
        })
    });
    if v[3] == 0 {
        return GL_FALSE as u8;
    }
    // SAFETY: caller's contract.
    unsafe { out4(width, height, format, buffer, v) };
    GL_TRUE as u8
}

/// # Safety
/// `name` is null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> Option<ProcFn> {
    if name.is_null() {
        return None;
    }
    // SAFETY: NUL-terminated (caller's contract).
    let name = unsafe { CStr::from_ptr(name) };
    contain(None, || lookup_proc(name.to_bytes()))
}

/// Whether fragment colours are clamped: always, in softgl's 8-bit colour buffers.
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(enable: u8) {
    let _ = enable;
}
