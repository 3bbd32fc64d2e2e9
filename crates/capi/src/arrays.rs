//! Vertex array pointers (spec 2.8): the address is stored as given (`usize`); it is either
//! client memory, copied at each draw call (see `draw`), or an offset into the bound
//! ARRAY_BUFFER, which the server reads itself. Also the GL_EXT_vertex_array forms, whose
//! extra `count` only has to be non-negative.
#![allow(non_snake_case)]

use std::ffi::c_void;

use gl::{Command, GlError};

use crate::current::with_current;

#[no_mangle]
pub extern "C" fn glVertexPointer(size: i32, ty: u32, stride: i32, pointer: *const c_void) {
    let ptr = pointer as usize;
    with_current((), |cx| {
        cx.execute(Command::VertexPointer {
            size,
            ty,
            stride,
            ptr,
        });
    })
}

#[no_mangle]
pub extern "C" fn glNormalPointer(ty: u32, stride: i32, pointer: *const c_void) {
    let ptr = pointer as usize;
    with_current((), |cx| {
        cx.execute(Command::NormalPointer { ty, stride, ptr });
    })
}

#[no_mangle]
pub extern "C" fn glColorPointer(size: i32, ty: u32, stride: i32, pointer: *const c_void) {
    let ptr = pointer as usize;
    with_current((), |cx| {
        cx.execute(Command::ColorPointer {
            size,
            ty,
            stride,
            ptr,
        });
    })
}

#[no_mangle]
pub extern "C" fn glSecondaryColorPointer(size: i32, ty: u32, stride: i32, pointer: *const c_void) {
    let ptr = pointer as usize;
    with_current((), |cx| {
        cx.execute(Command::SecondaryColorPointer {
            size,
            ty,
            stride,
            ptr,
        });
    })
}

#[no_mangle]
pub extern "C" fn glIndexPointer(ty: u32, stride: i32, pointer: *const c_void) {
    let ptr = pointer as usize;
    with_current((), |cx| {
        cx.execute(Command::IndexPointer { ty, stride, ptr });
    })
}

#[no_mangle]
pub extern "C" fn glTexCoordPointer(size: i32, ty: u32, stride: i32, pointer: *const c_void) {
    let ptr = pointer as usize;
    with_current((), |cx| {
        cx.execute(Command::TexCoordPointer {
            size,
            ty,
            stride,
            ptr,
        });
    })
}

#[no_mangle]
pub extern "C" fn glFogCoordPointer(ty: u32, stride: i32, pointer: *const c_void) {
    let ptr = pointer as usize;
    with_current((), |cx| {
        cx.execute(Command::FogCoordPointer { ty, stride, ptr });
    })
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: i32, pointer: *const c_void) {
    let ptr = pointer as usize;
    with_current((), |cx| {
        cx.execute(Command::EdgeFlagPointer { stride, ptr });
    })
}

#[no_mangle]
pub extern "C" fn glInterleavedArrays(format: u32, stride: i32, pointer: *const c_void) {
    let ptr = pointer as usize;
    with_current((), |cx| {
        cx.execute(Command::InterleavedArrays {
            format,
            stride,
            ptr,
        });
    })
}

/// GL_EXT_vertex_array: `count` (elements the application promises) must not be negative.
fn ext_count_ok(count: i32) -> bool {
    if count < 0 {
        with_current((), |cx| cx.error(GlError::InvalidValue));
        return false;
    }
    true
}

#[no_mangle]
pub extern "C" fn glVertexPointerEXT(
    size: i32,
    ty: u32,
    stride: i32,
    count: i32,
    pointer: *const c_void,
) {
    if ext_count_ok(count) {
        glVertexPointer(size, ty, stride, pointer);
    }
}

#[no_mangle]
pub extern "C" fn glNormalPointerEXT(ty: u32, stride: i32, count: i32, pointer: *const c_void) {
    if ext_count_ok(count) {
        glNormalPointer(ty, stride, pointer);
    }
}

#[no_mangle]
pub extern "C" fn glColorPointerEXT(
    size: i32,
    ty: u32,
    stride: i32,
    count: i32,
    pointer: *const c_void,
) {
    if ext_count_ok(count) {
        glColorPointer(size, ty, stride, pointer);
    }
}

#[no_mangle]
pub extern "C" fn glIndexPointerEXT(ty: u32, stride: i32, count: i32, pointer: *const c_void) {
    if ext_count_ok(count) {
        glIndexPointer(ty, stride, pointer);
    }
}

#[no_mangle]
pub extern "C" fn glTexCoordPointerEXT(
    size: i32,
    ty: u32,
    stride: i32,
    count: i32,
    pointer: *const c_void,
) {
    if ext_count_ok(count) {
        glTexCoordPointer(size, ty, stride, pointer);
    }
}

/// GL_EXT_vertex_array's edge flags are GLboolean, as the core's.
#[no_mangle]
pub extern "C" fn glEdgeFlagPointerEXT(stride: i32, count: i32, pointer: *const u8) {
    if ext_count_ok(count) {
        glEdgeFlagPointer(stride, pointer as *const c_void);
    }
}
