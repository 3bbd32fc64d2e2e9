//! OSMesa semantics (Mesa's osmesa.h): creation rules, make-current errors, queries, pixel
//! store, buffer access.

use std::ffi::c_void;
use std::ptr::{null, null_mut};

use gl::enums::*;
use gl::Command;

use super::{take_errors, take_log, TestCtx};
use crate::osmesa_buffer::*;
use crate::*;

fn attribs(list: &[i32]) -> *mut c_void {
    // SAFETY: 0-terminated pair list.
    unsafe { OSMesaCreateContextAttribs(list.as_ptr(), null_mut()) }
}

#[test]
fn creation_accepts_compat_up_to_1_5_only() {
    assert!(OSMesaCreateContext(GL_COLOR_INDEX, null_mut()).is_null());
    assert!(OSMesaCreateContextExt(0x1234, 16, 0, 0, null_mut()).is_null());
    let bogus_share = 0xdead_beef_usize as *mut c_void;
    assert!(OSMesaCreateContext(OSMESA_RGBA, bogus_share).is_null());
    let ok = attribs(&[
        OSMESA_FORMAT,
        OSMESA_BGRA as i32,
        OSMESA_DEPTH_BITS,
        16,
        OSMESA_PROFILE,
        OSMESA_COMPAT_PROFILE,
        OSMESA_CONTEXT_MAJOR_VERSION,
        1,
        OSMESA_CONTEXT_MINOR_VERSION,
        5,
        0,
    ]);
    assert!(!ok.is_null());
    let shared = OSMesaCreateContext(OSMESA_RGB, ok);
    assert!(!shared.is_null());
    assert!(attribs(&[OSMESA_CONTEXT_MAJOR_VERSION, 2, 0]).is_null());
    assert!(attribs(&[OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0]).is_null());
    assert!(attribs(&[0x99, 1, 0]).is_null());
    // SAFETY: null list means defaults.
    let d = unsafe { OSMesaCreateContextAttribs(null(), null_mut()) };
    assert!(!d.is_null());
    for c in [ok, shared, d] {
        OSMesaDestroyContext(c);
    }
    // Destroyed handles are unknown afterwards.
    let mut buf = [0u8; 16];
    // SAFETY: buf is 2x2 RGBA.
    let r = unsafe { OSMesaMakeCurrent(ok, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 2, 2) };
    assert_eq!(r, 0);
}

#[test]
fn make_current_rejects_bad_arguments_like_mesa() {
    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut());
    let c565 = OSMesaCreateContext(OSMESA_RGB_565, null_mut());
    let mut buf = vec![0u8; 64];
    let p = buf.as_mut_ptr() as *mut c_void;
    // SAFETY: buf holds 4x4 RGBA (and 4x4 565) pixels; released before buf drops.
    unsafe {
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_INT, 4, 4), 0);
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 0, 4), 0);
        assert_eq!(
            OSMesaMakeCurrent(ctx, null_mut(), GL_UNSIGNED_BYTE, 4, 4),
            0
        );
        assert_eq!(OSMesaMakeCurrent(c565, p, GL_UNSIGNED_BYTE, 4, 4), 0);
        assert!(OSMesaGetCurrentContext().is_null());
        assert_eq!(OSMesaMakeCurrent(c565, p, GL_UNSIGNED_SHORT_5_6_5, 4, 4), 1);
        assert_eq!(OSMesaGetCurrentContext(), c565);
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 4, 4), 1);
        assert_eq!(OSMesaGetCurrentContext(), ctx);
        assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), 1);
    }
    assert!(OSMesaGetCurrentContext().is_null());
    OSMesaDestroyContext(ctx);
    OSMesaDestroyContext(c565);
}

fn get(pname: i32) -> i32 {
    let mut v = -7;
    // SAFETY: one GLint.
    unsafe { OSMesaGetIntegerv(pname, &mut v) };
    v
}

#[test]
fn queries_and_pixel_store() {
    let c = TestCtx::new(3, 2);
    assert_eq!(get(OSMESA_WIDTH), 3);
    assert_eq!(get(OSMESA_HEIGHT), 2);
    assert_eq!(get(OSMESA_FORMAT), OSMESA_RGBA as i32);
    assert_eq!(get(OSMESA_TYPE), GL_UNSIGNED_BYTE as i32);
    assert_eq!(get(OSMESA_ROW_LENGTH), 0);
    assert_eq!(get(OSMESA_Y_UP), 1);
    assert_eq!(get(OSMESA_MAX_WIDTH), 16384);
    assert_eq!(get(OSMESA_MAX_HEIGHT), 16384);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 4);
    assert_eq!(get(OSMESA_Y_UP), 0);
    assert_eq!(get(OSMESA_ROW_LENGTH), 4);
    assert!(take_errors().is_empty());
    // Back to the buffer's real layout (3 pixels a row) before anything is copied out.
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
    // Bad arguments are ignored without a GL error, as Mesa does.
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
    OSMesaPixelStore(0x77, 1);
    assert_eq!(get(0x77), -7);
    assert_eq!(get(OSMESA_ROW_LENGTH), 0);
    assert!(take_errors().is_empty());
    assert_eq!(glGetError(), GL_NO_ERROR);
    let (mut w, mut h, mut f, mut b) = (0, 0, 0, null_mut());
    // SAFETY: all out-pointers valid.
    let ok = unsafe { OSMesaGetColorBuffer(c.id, &mut w, &mut h, &mut f, &mut b) };
    assert_eq!((ok, w, h, f), (1, 3, 2, OSMESA_RGBA as i32));
    assert_eq!(b as *const u8, c.buf.as_ptr());
    let (mut bpv, mut db) = (0, null_mut());
    // SAFETY: all out-pointers valid; nothing rendered yet, the depth copy still has w*h values.
    let ok = unsafe { OSMesaGetDepthBuffer(c.id, &mut w, &mut h, &mut bpv, &mut db) };
    assert_eq!((ok, w, h, bpv), (1, 3, 2, 4));
    // SAFETY: 6 values of 4 bytes.
    let d = unsafe { std::slice::from_raw_parts(db as *const u32, 6) };
    assert!(d.iter().all(|v| *v == d[0]));
}

#[test]
fn no_depth_buffer_and_unknown_handles_give_false() {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, null_mut());
    let mut buf = vec![0u8; 16];
    // SAFETY: 2x2 RGBA buffer, released below.
    unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 2, 2) };
    let (mut w, mut h, mut bpv, mut db) = (9, 9, 9, std::ptr::dangling_mut::<c_void>());
    // SAFETY: valid out-pointers.
    let ok = unsafe { OSMesaGetDepthBuffer(ctx, &mut w, &mut h, &mut bpv, &mut db) };
    assert_eq!(
        (ok, w, h, bpv, db),
        (0, 9, 9, 9, std::ptr::dangling_mut::<c_void>())
    );
    let bogus = 0x5555_usize as *mut c_void;
    let (mut f, mut cb) = (9, std::ptr::dangling_mut::<c_void>());
    // SAFETY: valid out-pointers.
    let ok = unsafe { OSMesaGetColorBuffer(bogus, &mut w, &mut h, &mut f, &mut cb) };
    assert_eq!((ok, f, cb), (0, 9, std::ptr::dangling_mut::<c_void>()));
    // SAFETY: release.
    unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
    OSMesaDestroyContext(ctx);
}

#[test]
fn pixel_commands_copy_exactly_the_image_bytes() {
    let _c = TestCtx::new(2, 2);
    let src: Vec<u8> = (0..24).collect();
    // SAFETY: 3x2 RGBA bytes (rows are aligned under any UNPACK_ALIGNMENT).
    unsafe { glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, src.as_ptr().cast()) };
    // SAFETY: a null image means "no data".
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
            null(),
        )
    };
    let mut dst = [7u8; 8];
    // SAFETY: 2x1 RGBA destination.
    unsafe {
        glReadPixels(
            0,
            0,
            2,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            dst.as_mut_ptr().cast(),
        )
    };
    let log = take_log();
    assert_eq!(
        log[0],
        Command::DrawPixels {
            w: 3,
            h: 2,
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
            data: Some(gl::Pixels {
                unpack: Default::default(),
                bytes: src.into()
            })
        }
    );
    assert!(matches!(
        &log[1],
        Command::TexImage {
            data: None,
            w: 2,
            h: 2,
            d: 1,
            ..
        }
    ));
    assert!(
        matches!(&log[2], Command::ReadPixels { dest, w: 2, h: 1, .. } if dest == &vec![7u8; 8]),
        "{:?}",
        log
    );
}

#[test]
fn a_context_is_current_on_one_thread_at_a_time() {
    let c = TestCtx::new(2, 2);
    let id = c.id as usize;
    let other = std::thread::spawn(move || {
        let mut buf = [0u8; 16];
        let p = buf.as_mut_ptr() as *mut c_void;
        let (mut w, mut h, mut f, mut b) = (0, 0, 0, null_mut());
        // SAFETY: buf is 2x2 RGBA; out-pointers valid.
        unsafe {
            (
                OSMesaMakeCurrent(id as *mut c_void, p, GL_UNSIGNED_BYTE, 2, 2),
                OSMesaGetColorBuffer(id as *mut c_void, &mut w, &mut h, &mut f, &mut b),
                OSMesaGetCurrentContext().is_null(),
            )
        }
    });
    assert_eq!(other.join().unwrap(), (0, 0, true));
    assert_eq!(OSMesaGetCurrentContext(), c.id);
    // Released here, it can be made current there.
    // SAFETY: release.
    unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
    let other = std::thread::spawn(move || {
        let mut buf = [0u8; 16];
        // SAFETY: buf is 2x2 RGBA and outlives the binding (released before returning).
        unsafe {
            let ok = OSMesaMakeCurrent(id as *mut c_void, buf.as_mut_ptr().cast(), 0x1401, 2, 2);
            glClearColor(0.5, 0.5, 0.5, 0.5);
            OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0);
            ok
        }
    });
    assert_eq!(other.join().unwrap(), 1);
    let mut buf = [0u8; 16];
    // SAFETY: buf outlives the binding (released at the end of the test).
    unsafe {
        assert_eq!(
            OSMesaMakeCurrent(c.id, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 2, 2),
            1
        );
    }
    let mut cc = [0f32; 4];
    // SAFETY: room for 4.
    unsafe { glGetFloatv(GL_COLOR_CLEAR_VALUE, cc.as_mut_ptr()) };
    assert_eq!(cc, [0.5; 4]);
    // SAFETY: release before buf drops.
    unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
}

/// Clears the current drawable to `color`, and its lower-left pixel to white; finishes.
fn clear_with_white_origin(color: [f32; 4]) {
    glClearColor(color[0], color[1], color[2], color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
}

/// Clears a `w`x`h` drawable of `format` to `color`, and the lower-left pixel to white.
fn render(format: u32, ty: u32, bpp: usize, (w, h): (i32, i32), color: [f32; 4]) -> Vec<u8> {
    let ctx = OSMesaCreateContextExt(format, 24, 8, 0, null_mut());
    assert!(!ctx.is_null());
    let mut buf = vec![77u8; w as usize * h as usize * bpp];
    // SAFETY: buf holds w*h pixels of the format; released before it drops.
    unsafe {
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), ty, w, h), 1);
    }
    clear_with_white_origin(color);
    // SAFETY: release.
    unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
    OSMesaDestroyContext(ctx);
    buf
}

#[test]
fn finish_copies_the_rendering_in_every_format() {
    let c = [1.0, 0.5, 0.0, 0.25];
    let rgba = render(OSMESA_RGBA, GL_UNSIGNED_BYTE, 4, (2, 1), c);
    assert_eq!(rgba, [255, 255, 255, 255, 255, 128, 0, 64]);
    let bgra = render(OSMESA_BGRA, GL_UNSIGNED_BYTE, 4, (2, 1), c);
    assert_eq!(&bgra[4..], [0, 128, 255, 64]);
    // ARGB as Mesa gives it: 64 255 128 0.
    let argb = render(OSMESA_ARGB, GL_UNSIGNED_BYTE, 4, (2, 1), c);
    assert_eq!(&argb[4..], [64, 255, 128, 0]);
    let rgb = render(OSMESA_RGB, GL_UNSIGNED_BYTE, 3, (2, 1), c);
    assert_eq!(rgb, [255, 255, 255, 255, 128, 0]);
    let bgr = render(OSMESA_BGR, GL_UNSIGNED_BYTE, 3, (2, 1), c);
    assert_eq!(&bgr[3..], [0, 128, 255]);
    let m = render(
        OSMESA_RGB_565,
        GL_UNSIGNED_SHORT_5_6_5,
        2,
        (2, 1),
        [1.0, 0.0, 1.0, 1.0],
    );
    assert_eq!(u16::from_ne_bytes([m[2], m[3]]), 0xf81f);
}

#[test]
fn y_up_and_row_length_lay_out_rows_as_mesa() {
    // 4x2 drawable in a buffer of 6-pixel rows, top row first: GL's (0,0) is at pixel 6.
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, null_mut());
    let mut buf = vec![77u8; 6 * 2 * 4];
    // SAFETY: the buffer holds 2 rows of 6 pixels; released before it drops.
    unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 2) };
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 6);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    clear_with_white_origin([0.0; 4]);
    let reds: Vec<u8> = buf.chunks(4).map(|p| p[0]).collect();
    assert_eq!(reds, [0, 0, 0, 0, 77, 77, 255, 0, 0, 0, 77, 77]);
    // Nothing rendered since: a flush leaves the application's writes alone (as Mesa).
    buf[0] = 33;
    glFlush();
    assert_eq!(buf[0], 33);
    // SAFETY: release.
    unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
    OSMesaDestroyContext(ctx);
}

#[test]
fn depth_buffer_layouts_match_mesa() {
    // Mesa 22: Z24 with the stencil value in the high byte; Z16 in 2 bytes.
    let cases = [
        (24, 8, 4, 0x5a80_0000u32),
        (24, 0, 4, 0x0080_0000),
        (16, 0, 2, 0x8000),
    ];
    for (bits, stencil, bpv, want) in cases {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, bits, stencil, 0, null_mut());
        let mut buf = vec![0u8; 4 * 4 * 4];
        // SAFETY: 4x4 RGBA buffer, released below.
        unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
        glClearDepth(0.5);
        glClearStencil(0x5a);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glFinish();
        let (mut w, mut h, mut b, mut p) = (0, 0, 0, null_mut());
        // SAFETY: valid out-pointers; the depth copy holds w*h values of b bytes.
        let v = unsafe {
            assert_eq!(OSMesaGetDepthBuffer(ctx, &mut w, &mut h, &mut b, &mut p), 1);
            if b == 2 {
                (p as *const u16).read() as u32
            } else {
                (p as *const u32).read()
            }
        };
        assert_eq!((w, h, b, v), (4, 4, bpv, want), "{bits} bits");
        // SAFETY: release.
        unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
        OSMesaDestroyContext(ctx);
    }
}

#[test]
fn a_thread_that_exits_with_a_context_current_releases_it() {
    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut()) as usize;
    std::thread::spawn(move || {
        // Leaked, so the buffer outlives the binding the thread never releases.
        let p = Box::leak(Box::new([0u8; 16])).as_mut_ptr();
        // SAFETY: p holds 2x2 RGBA pixels forever.
        let made =
            unsafe { OSMesaMakeCurrent(ctx as *mut c_void, p.cast(), GL_UNSIGNED_BYTE, 2, 2) };
        assert_eq!(made, 1);
    })
    .join()
    .unwrap();
    let mut buf = [0u8; 16];
    // SAFETY: 2x2 RGBA buffer, released below.
    unsafe {
        assert_eq!(
            OSMesaMakeCurrent(
                ctx as *mut c_void,
                buf.as_mut_ptr().cast(),
                GL_UNSIGNED_BYTE,
                2,
                2
            ),
            1
        );
        OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0);
    }
    OSMesaDestroyContext(ctx as *mut c_void);
}

#[test]
fn rgba_rows_with_a_row_length_go_straight_into_the_buffer() {
    // 2x2 drawable, 3-pixel rows, bottom row first: GL's (0,0) is pixel 0, (0,1) is pixel 3.
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, null_mut());
    let mut buf = vec![77u8; 3 * 2 * 4];
    // SAFETY: 2 rows of 3 pixels; released before the buffer drops.
    unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 2, 2) };
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 3);
    clear_with_white_origin([0.0; 4]);
    let reds: Vec<u8> = buf.chunks(4).map(|p| p[0]).collect();
    assert_eq!(reds, [255, 0, 77, 0, 0, 77]);
    // SAFETY: release.
    unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
    OSMesaDestroyContext(ctx);
}

/// Threads that come and go, each drawing with a context of its own, several at once: every
/// GL call reaches the calling thread's context, whichever thread is the solo thread (the one
/// whose calls skip the thread-local lookup, `current::hot`) and after it has ended.
#[test]
fn every_thread_reaches_its_own_context() {
    for round in 0..3 {
        let threads: Vec<_> = (0..4)
            .map(|t| {
                std::thread::spawn(move || {
                    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut());
                    let mut buf = [0u8; 16];
                    let mine = (round * 4 + t) as f32 / 16.0;
                    let mut got = [0f32; 4];
                    // SAFETY: buf is 2x2 RGBA and outlives the binding (released below);
                    // room for 4 values.
                    unsafe {
                        assert_eq!(
                            OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 2, 2),
                            1
                        );
                        for _ in 0..2000 {
                            glClearColor(mine, 0.0, 0.0, 1.0);
                            std::thread::yield_now();
                            glGetFloatv(GL_COLOR_CLEAR_VALUE, got.as_mut_ptr());
                            assert_eq!(got, [mine, 0.0, 0.0, 1.0]);
                        }
                        glClear(GL_COLOR_BUFFER_BIT);
                        glFinish();
                        OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0);
                    }
                    OSMesaDestroyContext(ctx);
                    assert_eq!(buf[0], (mine * 255.0).round() as u8);
                })
            })
            .collect();
        for t in threads {
            t.join().unwrap();
        }
    }
}
