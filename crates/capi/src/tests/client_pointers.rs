//! The vertex arrays' client addresses, kept by the C ABI (`client_pointers`): glGetPointerv
//! answers them, failing pointer calls leave them alone, glInterleavedArrays offsets them,
//! glPush/PopClientAttrib save and restore them with the server's stack, and buffer offsets
//! pass through to the server.

use std::ffi::c_void;

use gl::enums::*;
use gl::Command;

use super::{take_log, TestCtx};
use crate::*;

fn pointer(pname: u32) -> usize {
    let mut p: *mut c_void = std::ptr::null_mut();
    // SAFETY: one writable pointer.
    unsafe { glGetPointerv(pname, &mut p) };
    p as usize
}

#[test]
fn get_pointer_answers_the_client_address() {
    let _c = TestCtx::new(4, 4);
    let data = [0f32; 64];
    let a = data.as_ptr() as usize;
    glVertexPointer(3, GL_FLOAT, 0, data.as_ptr().cast());
    assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), a);
    // A failing call (size 5) keeps the old address; the server raised INVALID_VALUE.
    glVertexPointer(5, GL_FLOAT, 0, data[4..].as_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), a);
    // Inside Begin/End the call fails too.
    glBegin(GL_POINTS);
    glColorPointer(4, GL_FLOAT, 0, data.as_ptr().cast());
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(pointer(GL_COLOR_ARRAY_POINTER), 0);
    // Texture coordinates of the client active unit.
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(2, GL_FLOAT, 0, data[8..].as_ptr().cast());
    assert_eq!(pointer(GL_TEXTURE_COORD_ARRAY_POINTER), a + 32);
    glClientActiveTexture(GL_TEXTURE0);
    assert_eq!(pointer(GL_TEXTURE_COORD_ARRAY_POINTER), 0);
    // The commands carried no address.
    let log = take_log();
    assert!(log.iter().all(|c| !matches!(
        c,
        Command::VertexPointer { offset, .. } | Command::TexCoordPointer { offset, .. } if *offset != 0
    )));
}

#[test]
fn interleaved_arrays_offset_the_client_address() {
    let _c = TestCtx::new(4, 4);
    let data = [0f32; 64];
    let a = data.as_ptr() as usize;
    // GL_C4F_N3F_V3F: colour at 0, normal at 16, vertex at 28 (table 2.5).
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, data.as_ptr().cast());
    assert_eq!(pointer(GL_COLOR_ARRAY_POINTER), a);
    assert_eq!(pointer(GL_NORMAL_ARRAY_POINTER), a + 16);
    assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), a + 28);
    assert_eq!(pointer(GL_TEXTURE_COORD_ARRAY_POINTER), 0);
    // A draw reads the vertices at the offset address: vertex 1 is at data[10..13].
    let mut data2 = data;
    data2[10 + 7] = 0.5;
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, data2.as_ptr().cast());
    take_log();
    glDrawArrays(GL_POINTS, 1, 1);
    let log = take_log();
    let Command::DrawArrays { arrays, .. } = &log[0] else {
        panic!("{log:?}")
    };
    let v = arrays.block(gl::ArrayKind::Vertex).expect("vertex block");
    assert_eq!(&v.bytes[..4], &0.5f32.to_ne_bytes());
}

#[test]
fn client_attrib_stack_restores_addresses() {
    let _c = TestCtx::new(4, 4);
    let data = [0f32; 16];
    let (a, b) = (data.as_ptr() as usize, data[4..].as_ptr() as usize);
    glVertexPointer(2, GL_FLOAT, 0, data.as_ptr().cast());
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(2, GL_FLOAT, 0, data[4..].as_ptr().cast());
    assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), b);
    glPopClientAttrib();
    assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), a);
    // A frame without the vertex-array bit does not restore them.
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glVertexPointer(2, GL_FLOAT, 0, data[4..].as_ptr().cast());
    glPopClientAttrib();
    assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), b);
    // An underflowing pop changes nothing.
    glPopClientAttrib();
    assert_eq!(glGetError(), GL_STACK_UNDERFLOW);
    assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), b);
}

#[test]
fn buffer_offsets_go_to_the_server() {
    let _c = TestCtx::new(4, 4);
    let mut name = 0;
    // SAFETY: valid pointers for the sizes given.
    unsafe {
        glGenBuffers(1, &mut name);
        glBindBuffer(GL_ARRAY_BUFFER, name);
        glBufferData(GL_ARRAY_BUFFER, 64, std::ptr::null(), GL_STATIC_DRAW);
    }
    take_log();
    glVertexPointer(2, GL_FLOAT, 0, 24 as *const c_void);
    assert_eq!(
        take_log(),
        vec![Command::VertexPointer {
            size: 2,
            ty: GL_FLOAT,
            stride: 0,
            offset: 24
        }]
    );
    assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), 24);
}
