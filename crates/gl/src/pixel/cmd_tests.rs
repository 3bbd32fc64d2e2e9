//! DrawPixels, ReadPixels, CopyPixels and Bitmap: errors, raster position and feedback
//! (spec 3.6.4, 3.7, 4.3, 5.3).

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::{Framebuffer, FramebufferConfig};
use crate::types::Reply;

fn ctx_with(cfg: FramebufferConfig) -> Context {
    let mut ctx = Context::new();
    ctx.make_current(Some(Framebuffer::shared(cfg)));
    ctx
}

fn small() -> FramebufferConfig {
    FramebufferConfig {
        width: 8,
        height: 8,
        ..Default::default()
    }
}

fn err(ctx: &mut Context) -> Option<GlError> {
    ctx.error.take()
}

fn read(ctx: &mut Context, w: i32, h: i32, format: u32, ty: u32, n: usize) -> Vec<u8> {
    let r = ctx.execute(C::ReadPixels {
        x: 0,
        y: 0,
        w,
        h,
        format,
        ty,
        dest: vec![0xEE; n],
    });
    let Reply::Bytes(b) = r else { panic!("{r:?}") };
    b
}

#[test]
fn read_pixels_errors_keep_dest() {
    let mut ctx = ctx_with(FramebufferConfig {
        depth_bits: 0,
        stencil_bits: 0,
        ..small()
    });
    assert_eq!(
        read(&mut ctx, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, 4),
        vec![0xEE; 4]
    );
    assert_eq!(err(&mut ctx), Some(GlError::InvalidValue));
    read(&mut ctx, 1, 1, 0x1234, GL_UNSIGNED_BYTE, 4);
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    read(&mut ctx, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, 4);
    assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation));
    read(&mut ctx, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, 4);
    assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation), "RGBA mode");
    read(&mut ctx, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, 4);
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "no depth buffer"
    );
    read(&mut ctx, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 4);
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "no stencil buffer"
    );
    read(&mut ctx, 1, 1, GL_RGB, GL_BITMAP, 4);
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    assert_eq!(
        read(&mut ctx, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0),
        Vec::<u8>::new()
    );
    assert_eq!(err(&mut ctx), None);
}

#[test]
fn draw_and_copy_pixels_errors() {
    let mut ctx = ctx_with(FramebufferConfig {
        depth_bits: 0,
        stencil_bits: 0,
        ..small()
    });
    let draw = |ctx: &mut Context, w, h, format, ty| {
        ctx.execute(C::DrawPixels {
            w,
            h,
            format,
            ty,
            data: Some(ctx.client_pixels(vec![0; 64])),
        });
        ctx.error.take()
    };
    assert_eq!(
        draw(&mut ctx, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE),
        Some(GlError::InvalidValue)
    );
    assert_eq!(
        draw(&mut ctx, 1, 1, GL_RGBA, GL_BITMAP),
        Some(GlError::InvalidEnum)
    );
    assert_eq!(
        draw(&mut ctx, 1, 1, GL_RGBA, 0x1234),
        Some(GlError::InvalidEnum)
    );
    assert_eq!(
        draw(&mut ctx, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE_3_3_2),
        Some(GlError::InvalidOperation)
    );
    assert_eq!(
        draw(&mut ctx, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT),
        Some(GlError::InvalidOperation)
    );
    assert_eq!(
        draw(&mut ctx, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE),
        Some(GlError::InvalidOperation)
    );
    assert_eq!(draw(&mut ctx, 2, 2, GL_COLOR_INDEX, GL_BITMAP), None);
    assert_eq!(draw(&mut ctx, 1, 1, GL_LUMINANCE, GL_FLOAT), None);
    let copy = |ctx: &mut Context, w, ty| {
        ctx.execute(C::CopyPixels {
            x: 0,
            y: 0,
            w,
            h: 1,
            ty,
        });
        ctx.error.take()
    };
    assert_eq!(copy(&mut ctx, 1, GL_RGBA), Some(GlError::InvalidEnum));
    assert_eq!(copy(&mut ctx, -1, GL_COLOR), Some(GlError::InvalidValue));
    assert_eq!(copy(&mut ctx, 1, GL_DEPTH), Some(GlError::InvalidOperation));
    assert_eq!(
        copy(&mut ctx, 1, GL_STENCIL),
        Some(GlError::InvalidOperation)
    );
    assert_eq!(copy(&mut ctx, 1, GL_COLOR), None);
}

#[test]
fn bitmap_moves_raster_position() {
    let mut ctx = ctx_with(small());
    ctx.state.current.raster_pos = [1.0, 2.0, 0.5, 1.0];
    ctx.execute(C::Bitmap {
        w: 0,
        h: 0,
        xorig: 0.0,
        yorig: 0.0,
        xmove: 3.5,
        ymove: -1.0,
        data: None,
    });
    assert_eq!(ctx.state.current.raster_pos, [4.5, 1.0, 0.5, 1.0]);
    ctx.execute(C::Bitmap {
        w: 8,
        h: 1,
        xorig: 0.0,
        yorig: 0.0,
        xmove: 1.0,
        ymove: 1.0,
        data: Some(ctx.client_pixels(vec![0xff])),
    });
    assert_eq!(ctx.state.current.raster_pos, [5.5, 2.0, 0.5, 1.0]);
    ctx.execute(C::Bitmap {
        w: -1,
        h: 0,
        xorig: 0.0,
        yorig: 0.0,
        xmove: 1.0,
        ymove: 1.0,
        data: None,
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidValue));
    assert_eq!(
        ctx.state.current.raster_pos,
        [5.5, 2.0, 0.5, 1.0],
        "errors have no effect"
    );
    // Far-away raster positions draw nothing and do not overflow.
    ctx.state.current.raster_pos = [-1e30, 1e30, 0.0, 1.0];
    ctx.execute(C::Bitmap {
        w: 8,
        h: 1,
        xorig: 0.0,
        yorig: 0.0,
        xmove: 0.0,
        ymove: 0.0,
        data: Some(ctx.client_pixels(vec![0xff])),
    });
    assert_eq!(err(&mut ctx), None);
    ctx.state.current.raster_pos = [5.5, 2.0, 0.5, 1.0];
    // An invalid raster position ignores the bitmap, including the move.
    ctx.state.current.raster_valid = false;
    ctx.execute(C::Bitmap {
        w: 0,
        h: 0,
        xorig: 0.0,
        yorig: 0.0,
        xmove: 1.0,
        ymove: 1.0,
        data: None,
    });
    assert_eq!(ctx.state.current.raster_pos, [5.5, 2.0, 0.5, 1.0]);
}

#[test]
fn pixel_commands_in_feedback_mode_write_tokens() {
    let mut ctx = ctx_with(small());
    ctx.execute(C::FeedbackBuffer {
        size: 64,
        kind: GL_2D,
    });
    ctx.execute(C::RenderMode { mode: GL_FEEDBACK });
    ctx.state.current.raster_pos = [3.0, 4.0, 0.0, 1.0];
    ctx.execute(C::Bitmap {
        w: 0,
        h: 0,
        xorig: 0.0,
        yorig: 0.0,
        xmove: 1.0,
        ymove: 0.0,
        data: None,
    });
    ctx.execute(C::DrawPixels {
        w: 1,
        h: 1,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        data: Some(ctx.client_pixels(vec![0; 4])),
    });
    ctx.execute(C::CopyPixels {
        x: 0,
        y: 0,
        w: 1,
        h: 1,
        ty: GL_COLOR,
    });
    let Reply::Feedback { count, data } = ctx.execute(C::RenderMode { mode: GL_RENDER }) else {
        panic!()
    };
    assert_eq!(count, 9);
    assert_eq!(
        data,
        vec![
            GL_BITMAP_TOKEN as f32,
            3.0,
            4.0,
            GL_DRAW_PIXEL_TOKEN as f32,
            4.0,
            4.0,
            GL_COPY_PIXEL_TOKEN as f32,
            4.0,
            4.0,
        ]
    );
}

#[test]
fn client_sizes_follow_the_store_state() {
    let mut ctx = Context::new();
    assert_eq!(
        ctx.unpack_image_size(3, 2, 1, GL_RGB, GL_UNSIGNED_BYTE),
        Some(12 + 9)
    );
    assert_eq!(ctx.unpack_image_size(3, 2, 1, GL_RGB, GL_BITMAP), None);
    assert_eq!(
        ctx.unpack_image_size(-1, 2, 1, GL_RGB, GL_UNSIGNED_BYTE),
        None
    );
    assert_eq!(
        ctx.unpack_image_size(32, 32, 1, GL_COLOR_INDEX, GL_BITMAP),
        Some(128)
    );
    ctx.state.pack.alignment = 1;
    ctx.state.pack.skip_images = 2;
    assert_eq!(
        ctx.pack_image_size(3, 2, 2, GL_RGB, GL_UNSIGNED_BYTE),
        Some(36)
    );
    assert_eq!(
        ctx.pack_image_size_3d(3, 2, 2, GL_RGB, GL_UNSIGNED_BYTE),
        Some(36 + 36)
    );
    ctx.state.unpack.image_height = 4;
    assert_eq!(
        ctx.unpack_image_size_3d(1, 1, 2, GL_RED, GL_FLOAT),
        Some(16 + 4)
    );
}

#[test]
fn absurd_sizes_give_out_of_memory_not_a_crash() {
    let mut ctx = ctx_with(small());
    ctx.execute(C::DrawPixels {
        w: 1 << 22,
        h: 1 << 22,
        format: GL_RGBA,
        ty: GL_FLOAT,
        data: None,
    });
    assert_eq!(err(&mut ctx), Some(GlError::OutOfMemory));
    assert_eq!(
        ctx.unpack_image_size(i32::MAX, i32::MAX, i32::MAX, GL_RGBA, GL_FLOAT),
        None
    );
}

#[test]
fn bitmap_at_a_position_just_below_a_whole_pixel_starts_on_it() {
    // The raster position 2 - 2e-5 (what glRasterPos2f(2, ...) can become after the
    // transforms) puts the bitmap's corner at pixel 2, not 1 (piglit gl-1.0-scissor-bitmap);
    // a position well inside pixel 1 still floors to 1.
    for (x, want) in [(2.0 - 2e-5, 2usize), (1.9, 1)] {
        let mut ctx = ctx_with(small());
        ctx.state.current.raster_pos = [x, 0.0, 0.5, 1.0];
        ctx.execute(C::Color {
            c: [1.0, 1.0, 1.0, 1.0],
        });
        ctx.execute(C::Bitmap {
            w: 1,
            h: 1,
            xorig: 0.0,
            yorig: 0.0,
            xmove: 0.0,
            ymove: 0.0,
            data: Some(ctx.client_pixels(vec![0x80])),
        });
        let px = read(&mut ctx, 8, 1, GL_RED, GL_UNSIGNED_BYTE, 8);
        let lit: Vec<usize> = (0..8).filter(|&i| px[i] != 0).collect();
        assert_eq!(lit, vec![want], "raster x {x}");
    }
}
