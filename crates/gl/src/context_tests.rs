//! Separate draw and read framebuffers (`Context::make_current_rw`, GLX 1.4 section 3.3.7):
//! rendering and glClear go to the draw framebuffer; glReadPixels (colour and depth),
//! glCopyPixels' source and glCopyTexImage read the read framebuffer, which may have another
//! size; glAccum is INVALID_OPERATION while they differ.

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::{Framebuffer, FramebufferConfig, SharedFramebuffer};
use crate::types::Reply;

fn framebuffer(w: u32, h: u32) -> SharedFramebuffer {
    Framebuffer::shared(FramebufferConfig {
        width: w,
        height: h,
        accum_bits: 16,
        ..Default::default()
    })
}

fn read(c: &mut Context, x: i32, y: i32, format: u32, ty: u32, n: usize) -> Vec<u8> {
    let r = c.execute(C::ReadPixels {
        x,
        y,
        w: 1,
        h: 1,
        format,
        ty,
        dest: vec![0; n],
    });
    let Reply::Bytes(b) = r else { panic!("{r:?}") };
    b
}

fn rgba(c: &mut Context, x: i32, y: i32) -> Vec<u8> {
    read(c, x, y, GL_RGBA, GL_UNSIGNED_BYTE, 4)
}

/// Clears `fb` to `color` and its depth buffer to `depth` with a context of its own.
fn fill(fb: &SharedFramebuffer, color: [f32; 4], depth: f64) {
    let mut c = Context::new();
    c.make_current(Some(fb.clone()));
    c.execute(C::ClearColor { c: color });
    c.execute(C::ClearDepth { d: depth });
    c.execute(C::Clear {
        mask: GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
    });
    c.finish();
}

#[test]
fn reads_come_from_the_read_framebuffer_and_draws_go_to_the_draw_one() {
    let (draw, rd) = (framebuffer(16, 16), framebuffer(8, 8));
    fill(&rd, [1.0, 0.0, 0.0, 1.0], 0.25);
    let mut c = Context::new();
    c.make_current_rw(Some(draw.clone()), Some(rd.clone()));
    c.execute(C::ClearColor {
        c: [0.0, 1.0, 0.0, 1.0],
    });
    c.execute(C::Clear {
        mask: GL_COLOR_BUFFER_BIT,
    });
    // The viewport is the draw framebuffer's size.
    assert_eq!(
        c.execute(C::GetIntegerv { pname: GL_VIEWPORT }),
        Reply::Ints(vec![0, 0, 16, 16])
    );
    assert_eq!(rgba(&mut c, 3, 3), vec![255, 0, 0, 255]);
    // The general path (pixel transfer on) reads the read framebuffer too.
    c.execute(C::PixelTransfer {
        pname: GL_RED_SCALE,
        param: 0.5,
    });
    assert_eq!(rgba(&mut c, 3, 3), vec![128, 0, 0, 255]);
    c.execute(C::PixelTransfer {
        pname: GL_RED_SCALE,
        param: 1.0,
    });
    let depth = read(&mut c, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, 4);
    let z = f32::from_ne_bytes([depth[0], depth[1], depth[2], depth[3]]);
    assert!((z - 0.25).abs() < 1e-6, "{z}");
    // CopyPixels: from the read framebuffer into the draw framebuffer.
    c.execute(C::WindowPos { v: [8.0, 8.0, 0.0] });
    c.execute(C::CopyPixels {
        x: 0,
        y: 0,
        w: 4,
        h: 4,
        ty: GL_COLOR,
    });
    // CopyTexImage: from the read framebuffer.
    c.execute(C::BindTexture {
        target: GL_TEXTURE_2D,
        texture: 1,
    });
    c.execute(C::CopyTexImage {
        target: GL_TEXTURE_2D,
        level: 0,
        internalformat: GL_RGBA,
        x: 0,
        y: 0,
        w: 2,
        h: 2,
        border: 0,
    });
    let tex = c.execute(C::GetTexImage {
        target: GL_TEXTURE_2D,
        level: 0,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        dest: vec![0; 16],
    });
    assert_eq!(tex, Reply::Bytes([255, 0, 0, 255].repeat(4)));
    // glAccum needs draw == read.
    c.execute(C::Accum {
        op: GL_LOAD,
        value: 1.0,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    // The draw framebuffer got the clear and the copy; the read framebuffer is unchanged.
    c.make_current(Some(draw.clone()));
    assert_eq!(rgba(&mut c, 2, 2), vec![0, 255, 0, 255]);
    assert_eq!(rgba(&mut c, 9, 9), vec![255, 0, 0, 255]);
    assert_eq!(rgba(&mut c, 12, 12), vec![0, 255, 0, 255]);
    c.execute(C::Accum {
        op: GL_LOAD,
        value: 1.0,
    });
    assert_eq!(
        c.error.take(),
        None,
        "accumulation works again with one framebuffer"
    );
    c.make_current(Some(rd));
    assert_eq!(rgba(&mut c, 2, 2), vec![255, 0, 0, 255]);
    assert_eq!(c.error.take(), None);
}
