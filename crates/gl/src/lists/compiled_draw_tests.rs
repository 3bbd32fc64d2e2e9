//! Compiled forms of commands that read client state (spec 5.4): vertex-array draws hold
//! their arrays (buffer data read at compile time), pixel commands their unpack modes, and
//! proxy glTexImage is executed immediately.

use crate::command::Command as C;
use crate::enums::*;
use crate::primitive::tests::{ctx, probe};
use crate::types::{ArrayKind, Indices, Reply};

fn floats(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_ne_bytes()).collect()
}

/// Window x of the points the probe saw, to 1/1000 pixel (viewport 100 wide: x_ndc 0 is 50).
fn xs(c: &crate::Context) -> Vec<f32> {
    probe(c)
        .points
        .iter()
        .map(|p| (p.win[0] * 1000.0).round() / 1000.0)
        .collect()
}

fn buffer_with(c: &mut crate::Context, target: u32, data: Vec<u8>) {
    let Reply::Uints(names) = c.execute(C::GenBuffers { n: 1 }) else {
        panic!("GenBuffers")
    };
    c.execute(C::BindBuffer {
        target,
        buffer: names[0],
    });
    c.execute(C::BufferData {
        target,
        size: data.len() as i64,
        data: Some(data),
        usage: GL_STATIC_DRAW,
    });
}

#[test]
fn buffer_arrays_are_read_at_compile_time() {
    let mut c = ctx();
    buffer_with(
        &mut c,
        GL_ARRAY_BUFFER,
        floats(&[0.0, 0.0, 0.2, 0.0, 0.4, 0.0]),
    );
    c.execute(C::VertexPointer {
        size: 2,
        ty: GL_FLOAT,
        stride: 0,
        offset: 0,
    });
    c.execute(C::EnableClientState {
        array: GL_VERTEX_ARRAY,
    });
    c.execute(C::NewList {
        list: 1,
        mode: GL_COMPILE,
    });
    c.execute(C::DrawArrays {
        mode: GL_POINTS,
        first: 1,
        count: 2,
        arrays: Default::default(),
    });
    c.execute(C::EndList);
    // Later changes to the buffer, the pointer and the enables leave the list alone.
    c.execute(C::BufferSubData {
        target: GL_ARRAY_BUFFER,
        offset: 0,
        data: floats(&[0.9; 6]),
    });
    c.execute(C::VertexPointer {
        size: 3,
        ty: GL_FLOAT,
        stride: 0,
        offset: 4,
    });
    c.execute(C::DisableClientState {
        array: GL_VERTEX_ARRAY,
    });
    c.execute(C::CallList { list: 1 });
    assert_eq!(xs(&c), vec![60.0, 70.0]);
}

#[test]
fn element_buffer_indices_are_read_at_compile_time() {
    let mut c = ctx();
    let verts = floats(&[0.0, 0.0, 0.2, 0.0, 0.4, 0.0, 0.6, 0.0]);
    c.execute(C::VertexPointer {
        size: 2,
        ty: GL_FLOAT,
        stride: 0,
        offset: 0,
    });
    c.execute(C::EnableClientState {
        array: GL_VERTEX_ARRAY,
    });
    buffer_with(&mut c, GL_ELEMENT_ARRAY_BUFFER, vec![3u8, 1]);
    let arrays = c.client_array_data(1, 3, vec![(ArrayKind::Vertex, verts[8..].to_vec())]);
    c.execute(C::NewList {
        list: 1,
        mode: GL_COMPILE,
    });
    c.execute(C::DrawElements {
        mode: GL_POINTS,
        count: 2,
        indices: Indices::Buffer {
            ty: GL_UNSIGNED_BYTE,
            offset: 0,
        },
        arrays,
    });
    c.execute(C::EndList);
    c.execute(C::BufferSubData {
        target: GL_ELEMENT_ARRAY_BUFFER,
        offset: 0,
        data: vec![0, 0],
    });
    c.execute(C::CallList { list: 1 });
    assert_eq!(xs(&c), vec![80.0, 60.0]);
    assert_eq!(c.execute(C::GetError), Reply::Uint(0));
}

#[test]
fn client_arrays_keep_their_compile_time_layout() {
    let mut c = ctx();
    c.execute(C::VertexPointer {
        size: 2,
        ty: GL_FLOAT,
        stride: 12,
        offset: 0,
    });
    c.execute(C::EnableClientState {
        array: GL_VERTEX_ARRAY,
    });
    // Elements 0 and 1 at stride 12: x = 0.2 and 0.4.
    let bytes = floats(&[0.2, 0.0, 9.0, 0.4, 0.0]);
    let arrays = c.client_array_data(0, 2, vec![(ArrayKind::Vertex, bytes)]);
    c.execute(C::NewList {
        list: 1,
        mode: GL_COMPILE_AND_EXECUTE,
    });
    c.execute(C::DrawArrays {
        mode: GL_POINTS,
        first: 0,
        count: 2,
        arrays,
    });
    c.execute(C::EndList);
    c.execute(C::VertexPointer {
        size: 4,
        ty: GL_SHORT,
        stride: 0,
        offset: 0,
    });
    c.execute(C::CallList { list: 1 });
    assert_eq!(xs(&c), vec![60.0, 70.0, 60.0, 70.0]);
}

#[test]
fn pixel_data_keeps_its_unpack_modes() {
    let mut c = ctx();
    c.execute(C::PixelStore {
        pname: GL_UNPACK_LSB_FIRST,
        param: 1.0,
    });
    // Row 0's first byte 0x01: with LSB_FIRST its pixel 0 is set.
    let mut pattern = vec![0u8; 128];
    pattern[0] = 0x01;
    let stipple = c.client_pixels(pattern);
    c.execute(C::NewList {
        list: 1,
        mode: GL_COMPILE,
    });
    c.execute(C::PolygonStipple { pattern: stipple });
    c.execute(C::EndList);
    c.execute(C::PixelStore {
        pname: GL_UNPACK_LSB_FIRST,
        param: 0.0,
    });
    c.execute(C::CallList { list: 1 });
    let Reply::Bytes(out) = c.execute(C::GetPolygonStipple { dest: vec![0; 128] }) else {
        panic!("GetPolygonStipple")
    };
    // Packed MSB first (PACK_LSB_FIRST is false): pixel 0 is bit 7.
    assert_eq!(out[0], 0x80);
}

#[test]
fn proxy_tex_image_is_executed_immediately() {
    let mut c = ctx();
    c.execute(C::NewList {
        list: 1,
        mode: GL_COMPILE,
    });
    c.execute(C::TexImage {
        target: GL_PROXY_TEXTURE_2D,
        level: 0,
        internalformat: GL_RGBA as i32,
        w: 8,
        h: 4,
        d: 1,
        border: 0,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        data: None,
    });
    c.execute(C::EndList);
    let width = c.execute(C::GetTexLevelParameter {
        target: GL_PROXY_TEXTURE_2D,
        level: 0,
        pname: GL_TEXTURE_WIDTH,
    });
    assert_eq!(width, Reply::Int(8));
    assert_eq!(c.lists.get(1).map(|l| l.len()), Some(0));
}
