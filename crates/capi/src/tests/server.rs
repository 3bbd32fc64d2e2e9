//! Entry points that return data or read client memory, against the real server: replies
//! written into the caller's arrays, strings, buffer mapping, selection buffers, and the
//! client-array ranges copied by draw calls.

use std::ffi::CStr;

use gl::enums::*;
use gl::{ArrayBlock, ArrayKind, ClientArrays, Command, Indices};

use super::{take_log, TestCtx};
use crate::*;

#[test]
fn queries_write_the_callers_arrays() {
    let _c = TestCtx::new(6, 5);
    let mut vp = [0i32; 4];
    let mut d = [0f64; 4];
    let mut b = [9u8; 1];
    // SAFETY: each array has room for its query's values.
    unsafe {
        glGetIntegerv(GL_VIEWPORT, vp.as_mut_ptr());
        glGetDoublev(GL_VIEWPORT, d.as_mut_ptr());
        glGetBooleanv(GL_DEPTH_TEST, b.as_mut_ptr());
    }
    assert_eq!(vp, [0, 0, 6, 5]);
    assert_eq!(d, [0.0, 0.0, 6.0, 5.0]);
    assert_eq!(b, [0]);
    let mut diffuse = [0i32; 4];
    let mut pos = [0i32; 4];
    let mut fdiffuse = [0f32; 4];
    // SAFETY: 4 values each.
    unsafe {
        glGetLightiv(GL_LIGHT0, GL_DIFFUSE, diffuse.as_mut_ptr());
        glGetLightiv(GL_LIGHT0, GL_POSITION, pos.as_mut_ptr());
        glGetLightfv(GL_LIGHT0, GL_DIFFUSE, fdiffuse.as_mut_ptr());
    }
    assert_eq!(fdiffuse, [1.0; 4]);
    assert_eq!(diffuse, [i32::MAX; 4]);
    assert_eq!(pos, [0, 0, 1, 0]);
    // A failing query writes nothing.
    let mut untouched = [-5i32; 4];
    // SAFETY: room for 4.
    unsafe { glGetIntegerv(0x1234, untouched.as_mut_ptr()) };
    assert_eq!(untouched, [-5; 4]);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

#[test]
fn strings_are_cached_per_context() {
    let _c = TestCtx::new(2, 2);
    let a = glGetString(GL_VENDOR);
    let b = glGetString(GL_VENDOR);
    assert!(!a.is_null());
    assert_eq!(a, b);
    // SAFETY: a NUL-terminated string owned by the context.
    let s = unsafe { CStr::from_ptr(a.cast()) };
    assert_eq!(s.to_str().unwrap(), "softgl");
    // SAFETY: as above.
    let ext = unsafe { CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
    assert!(ext.to_str().unwrap().contains("GL_ARB_multitexture"));
    assert!(glGetString(0x1234).is_null());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

#[test]
fn map_buffer_round_trip() {
    let _c = TestCtx::new(2, 2);
    let mut name = 0u32;
    let init = [1u8, 2, 3, 4];
    // SAFETY: valid pointers for the sizes given.
    unsafe {
        glGenBuffersARB(1, &mut name);
        glBindBuffer(GL_ARRAY_BUFFER, name);
        glBufferData(GL_ARRAY_BUFFER, 4, init.as_ptr().cast(), GL_STATIC_DRAW);
    }
    let p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE) as *mut u8;
    assert!(!p.is_null());
    let mut q = std::ptr::null_mut();
    // SAFETY: the mapping holds 4 bytes; q is one pointer.
    unsafe {
        assert_eq!(std::slice::from_raw_parts(p, 4), &init);
        *p.add(2) = 42;
        glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mut q);
    }
    assert_eq!(q as *mut u8, p);
    assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE).is_null());
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), 1);
    let mut out = [0u8; 4];
    // SAFETY: room for 4 bytes; q is one pointer.
    unsafe {
        glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, out.as_mut_ptr().cast());
        glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mut q);
    }
    assert_eq!(out, [1, 2, 42, 4]);
    assert!(q.is_null());
    assert_eq!(glUnmapBuffer(GL_ARRAY_BUFFER), 0);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // A read-only map is not written back.
    let p = glMapBufferARB(GL_ARRAY_BUFFER, GL_READ_ONLY) as *mut u8;
    // SAFETY: the mapping holds 4 bytes.
    unsafe { *p = 99 };
    assert_eq!(glUnmapBufferARB(GL_ARRAY_BUFFER), 1);
    // SAFETY: room for 1 byte.
    unsafe { glGetBufferSubData(GL_ARRAY_BUFFER, 0, 1, out.as_mut_ptr().cast()) };
    assert_eq!(out[0], 1);
}

#[test]
fn selection_hits_land_in_the_select_buffer() {
    let _c = TestCtx::new(4, 4);
    let mut buf = [0u32; 8];
    // SAFETY: buf outlives the selection (RenderMode below leaves GL_SELECT).
    unsafe { glSelectBuffer(8, buf.as_mut_ptr()) };
    let mut p = std::ptr::null_mut();
    // SAFETY: one pointer.
    unsafe { glGetPointerv(GL_SELECTION_BUFFER_POINTER, &mut p) };
    assert_eq!(p as *mut u32, buf.as_mut_ptr());
    assert_eq!(glRenderMode(GL_SELECT), 0);
    glInitNames();
    glPushName(7);
    glBegin(GL_POINTS);
    glVertex2f(0.0, 0.0);
    glEnd();
    assert_eq!(glRenderMode(GL_RENDER), 1);
    assert_eq!(buf[0], 1);
    assert_eq!(buf[3], 7);
}

/// The copied vertex elements `first..first+count` of a 2-float vertex array with `stride`.
fn vertex_arrays(first: i32, count: i32, stride: u32, bytes: Vec<u8>) -> ClientArrays {
    ClientArrays {
        first,
        count,
        blocks: vec![ArrayBlock {
            kind: ArrayKind::Vertex,
            size: 2,
            ty: GL_FLOAT,
            stride,
            bytes: bytes.into(),
        }]
        .into(),
        complete: false,
    }
}

#[test]
fn draws_copy_the_referenced_client_array_range() {
    let _c = TestCtx::new(4, 4);
    // Interleaved xyz floats: stride 12 bytes, element 8 bytes (size 2).
    let data: Vec<f32> = (0..15).map(|i| i as f32).collect();
    glVertexPointer(2, GL_FLOAT, 12, data.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    let bytes = |from: usize, to: usize| -> Vec<u8> {
        data[from..to]
            .iter()
            .flat_map(|f| f.to_ne_bytes())
            .collect()
    };
    take_log();
    glDrawArrays(GL_POINTS, 1, 2);
    let idx = [3u16, 1, 2];
    // SAFETY: 3 indices.
    unsafe { glDrawElements(GL_POINTS, 3, GL_UNSIGNED_SHORT, idx.as_ptr().cast()) };
    glArrayElement(4);
    let log = take_log();
    assert_eq!(
        log[0],
        Command::DrawArrays {
            mode: GL_POINTS,
            first: 1,
            count: 2,
            arrays: vertex_arrays(1, 2, 12, bytes(3, 8))
        }
    );
    assert_eq!(
        log[1],
        Command::DrawElements {
            mode: GL_POINTS,
            count: 3,
            indices: Indices::Client(vec![3, 1, 2].into()),
            arrays: vertex_arrays(1, 3, 12, bytes(3, 11))
        }
    );
    assert_eq!(
        log[2],
        Command::ArrayElement {
            i: 4,
            arrays: vertex_arrays(4, 1, 12, bytes(12, 14))
        }
    );
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn pixel_reads_copy_back_and_keep_skipped_bytes() {
    let _c = TestCtx::new(4, 4);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    let mut dst = [7u8; 8];
    // SAFETY: 2 RGBA pixels: the skipped one and the one written.
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            dst.as_mut_ptr().cast(),
        )
    };
    assert_eq!(dst, [7, 7, 7, 7, 255, 0, 0, 255]);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    // Textures: 2D and 3D images come back as given.
    let img: Vec<u8> = (0..16).collect();
    let vol: Vec<u8> = (0..32).collect();
    let mut out2 = [0u8; 16];
    let mut out3 = [0u8; 32];
    // SAFETY: images and destinations sized for 2x2 and 2x2x2 RGBA.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_ptr().cast(),
        );
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out2.as_mut_ptr().cast(),
        );
        glTexImage3DEXT(
            GL_TEXTURE_3D,
            0,
            GL_RGBA,
            2,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            vol.as_ptr().cast(),
        );
        glGetTexImage(
            GL_TEXTURE_3D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out3.as_mut_ptr().cast(),
        );
    }
    assert_eq!(&out2[..], &img[..]);
    assert_eq!(&out3[..], &vol[..]);
    // The polygon stipple round-trips through unpack and pack.
    let pattern: Vec<u8> = (0..128).map(|i| (i * 7) as u8).collect();
    let mut back = [0u8; 128];
    // SAFETY: 32x32 bitmaps (128 bytes).
    unsafe {
        glPolygonStipple(pattern.as_ptr());
        glGetPolygonStipple(back.as_mut_ptr());
    }
    assert_eq!(&back[..], &pattern[..]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn element_buffer_indices_and_multi_draws() {
    let _c = TestCtx::new(4, 4);
    let data: Vec<f32> = (0..8).map(|i| i as f32).collect();
    glVertexPointer(2, GL_FLOAT, 0, data.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    let idx = [3u8, 1];
    let mut name = 0;
    // SAFETY: valid pointers for the sizes given.
    unsafe {
        glGenBuffers(1, &mut name);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, name);
        glBufferData(
            GL_ELEMENT_ARRAY_BUFFER,
            2,
            idx.as_ptr().cast(),
            GL_STATIC_DRAW,
        );
    }
    take_log();
    // SAFETY: the indices are read from the bound element buffer (offset 0).
    unsafe { glDrawElements(GL_LINES, 2, GL_UNSIGNED_BYTE, std::ptr::null()) };
    let bytes = |from: usize, to: usize| -> Vec<u8> {
        data[from..to]
            .iter()
            .flat_map(|f| f.to_ne_bytes())
            .collect()
    };
    assert_eq!(
        take_log(),
        vec![Command::DrawElements {
            mode: GL_LINES,
            count: 2,
            indices: Indices::Buffer {
                ty: GL_UNSIGNED_BYTE,
                offset: 0
            },
            arrays: vertex_arrays(1, 3, 8, bytes(2, 8))
        }]
    );
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    take_log();
    let firsts = [0, 2];
    let counts = [1, 2];
    let i0 = [0u32];
    let i1 = [2u32, 3];
    let lists = [i0.as_ptr().cast(), i1.as_ptr().cast()];
    let ecounts = [1, 2];
    // SAFETY: 2 draws each; index lists as counted.
    unsafe {
        glMultiDrawArraysEXT(GL_POINTS, firsts.as_ptr(), counts.as_ptr(), 2);
        glMultiDrawElements(
            GL_POINTS,
            ecounts.as_ptr(),
            GL_UNSIGNED_INT,
            lists.as_ptr(),
            2,
        );
    }
    let log = take_log();
    assert_eq!(log.len(), 4);
    assert!(
        matches!(&log[1], Command::DrawArrays { first: 2, count: 2, arrays, .. }
        if arrays.block(ArrayKind::Vertex).map(|b| &*b.bytes) == Some(&bytes(4, 8)[..]))
    );
    assert!(
        matches!(&log[3], Command::DrawElements { indices: Indices::Client(i), arrays, .. }
        if **i == [2, 3] && arrays.first == 2 && arrays.count == 2)
    );
    assert_eq!(glGetError(), GL_NO_ERROR);
    // A negative count in any range: INVALID_VALUE, and no range is drawn (piglit
    // gl-1.4-multidrawarrays-errors).
    let bad = [2, -1];
    // SAFETY: 2 ranges each; the negative count is rejected before any index list is read.
    unsafe {
        glMultiDrawArrays(GL_POINTS, firsts.as_ptr(), bad.as_ptr(), 2);
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        glMultiDrawElements(GL_POINTS, bad.as_ptr(), GL_UNSIGNED_INT, lists.as_ptr(), 2);
        assert_eq!(glGetError(), GL_INVALID_VALUE);
    }
    assert!(!take_log()
        .iter()
        .any(|c| matches!(c, Command::DrawArrays { .. } | Command::DrawElements { .. })));
}

#[test]
fn a_rejected_select_buffer_does_not_replace_the_accepted_one() {
    let _c = TestCtx::new(4, 4);
    let mut good = [0u32; 8];
    let mut bad = [0u32; 8];
    // SAFETY: both buffers outlive the selection.
    unsafe { glSelectBuffer(8, good.as_mut_ptr()) };
    glBegin(GL_POINTS);
    // SAFETY: as above; rejected (inside Begin/End).
    unsafe { glSelectBuffer(8, bad.as_mut_ptr()) };
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glRenderMode(GL_SELECT);
    // SAFETY: as above; rejected (in GL_SELECT mode).
    unsafe { glSelectBuffer(8, bad.as_mut_ptr()) };
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glInitNames();
    glPushName(3);
    glRectf(-0.5, -0.5, 0.5, 0.5);
    assert_eq!(glRenderMode(GL_RENDER), 1);
    assert_eq!((good[0], good[3]), (1, 3));
    assert_eq!(bad, [0; 8]);
}
