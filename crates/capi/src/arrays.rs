//! Vertex array pointers (spec 2.8): with an ARRAY_BUFFER bound the pointer is an offset into
//! it, which the command carries and the server reads; otherwise it is client memory, whose
//! address stays on the client side (`client_pointers`) and whose elements each draw copies
//! (see `draw`). Also the GL_EXT_vertex_array forms, whose extra `count` only has to be
//! non-negative.
#![allow(non_snake_case)]

use std::ffi::c_void;

use gl::{Command, GlError};

use crate::current::with_current;

/// The gl*Pointer entry points: each sends its command with the offset `set_pointer` gives
/// (`client_pointers`), the arguments other than the pointer as they are.
macro_rules! pointer_entry_points {
    ($($name:ident => $variant:ident { $($arg:ident: $ty:ty),* };)*) => {$(
        #[no_mangle]
        pub extern "C" fn $name($($arg: $ty,)* pointer: *const c_void) {
            with_current((), |cx| {
                cx.set_pointer(pointer as usize, |offset| Command::$variant {
                    $($arg,)*
                    offset,
                })
            })
        }
    )*};
}

pointer_entry_points! {
    glVertexPointer => VertexPointer { size: i32, ty: u32, stride: i32 };
    glNormalPointer => NormalPointer { ty: u32, stride: i32 };
    glColorPointer => ColorPointer { size: i32, ty: u32, stride: i32 };
    glSecondaryColorPointer => SecondaryColorPointer { size: i32, ty: u32, stride: i32 };
    glIndexPointer => IndexPointer { ty: u32, stride: i32 };
    glTexCoordPointer => TexCoordPointer { size: i32, ty: u32, stride: i32 };
    glFogCoordPointer => FogCoordPointer { ty: u32, stride: i32 };
    glEdgeFlagPointer => EdgeFlagPointer { stride: i32 };
    glInterleavedArrays => InterleavedArrays { format: u32, stride: i32 };
}

/// GL_EXT_vertex_array: `count` (elements the application promises) must not be negative.
fn ext_count_ok(count: i32) -> bool {
    if count < 0 {
        with_current((), |cx| cx.error(GlError::InvalidValue));
        return false;
    }
    true
}

/// The GL_EXT_vertex_array forms: the core call once `count` is checked.
macro_rules! ext_pointer_entry_points {
    ($($name:ident => $core:ident($($arg:ident: $ty:ty),*);)*) => {$(
        #[no_mangle]
        pub extern "C" fn $name($($arg: $ty,)* count: i32, pointer: *const c_void) {
            if ext_count_ok(count) {
                $core($($arg,)* pointer);
            }
        }
    )*};
}

ext_pointer_entry_points! {
    glVertexPointerEXT => glVertexPointer(size: i32, ty: u32, stride: i32);
    glNormalPointerEXT => glNormalPointer(ty: u32, stride: i32);
    glColorPointerEXT => glColorPointer(size: i32, ty: u32, stride: i32);
    glIndexPointerEXT => glIndexPointer(ty: u32, stride: i32);
    glTexCoordPointerEXT => glTexCoordPointer(size: i32, ty: u32, stride: i32);
}

/// GL_EXT_vertex_array's edge flags are GLboolean, as the core's.
#[no_mangle]
pub extern "C" fn glEdgeFlagPointerEXT(stride: i32, count: i32, pointer: *const u8) {
    if ext_count_ok(count) {
        glEdgeFlagPointer(stride, pointer as *const c_void);
    }
}
