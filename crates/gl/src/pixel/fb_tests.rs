//! Pixel paths against a real framebuffer: ReadPixels of cleared buffers, DrawPixels,
//! CopyPixels and Bitmap output, depth and stencil, CopyTexImage (spec 3.6.4, 3.7, 4.3).

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::framebuffer::{Framebuffer, FramebufferConfig};
use crate::types::Reply;

pub(super) fn ctx() -> Context {
    let mut ctx = Context::new();
    let cfg = FramebufferConfig {
        width: 16,
        height: 8,
        ..Default::default()
    };
    ctx.make_current(Some(Framebuffer::shared(cfg)));
    ctx.execute(C::PixelStore {
        pname: GL_PACK_ALIGNMENT,
        param: 1.0,
    });
    ctx.execute(C::PixelStore {
        pname: GL_UNPACK_ALIGNMENT,
        param: 1.0,
    });
    ctx
}

#[allow(clippy::too_many_arguments)]
fn read(
    ctx: &mut Context,
    x: i32,
    y: i32,
    w: i32,
    h: i32,
    format: u32,
    ty: u32,
    n: usize,
) -> Vec<u8> {
    let r = ctx.execute(C::ReadPixels {
        x,
        y,
        w,
        h,
        format,
        ty,
        dest: vec![0; n],
    });
    let Reply::Bytes(b) = r else { panic!("{r:?}") };
    assert_eq!(ctx.error.take(), None);
    b
}

pub(super) fn clear_color(ctx: &mut Context, c: [f32; 4]) {
    ctx.execute(C::ClearColor { c });
    ctx.execute(C::Clear {
        mask: GL_COLOR_BUFFER_BIT,
    });
}

fn pos(ctx: &mut Context, x: f32, y: f32) {
    ctx.execute(C::WindowPos { v: [x, y, 0.0] });
}

#[test]
fn read_pixels_of_a_clear_in_many_formats() {
    let mut c = ctx();
    clear_color(&mut c, [1.0, 0.2, 0.0, 0.6]);
    assert_eq!(
        read(&mut c, 0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, 8),
        vec![255, 51, 0, 153, 255, 51, 0, 153]
    );
    assert_eq!(
        read(&mut c, 3, 3, 1, 1, GL_BGR, GL_UNSIGNED_BYTE, 3),
        vec![0, 51, 255]
    );
    assert_eq!(
        read(&mut c, 3, 3, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, 1),
        vec![255]
    );
    assert_eq!(
        read(&mut c, 3, 3, 1, 1, GL_ALPHA, GL_FLOAT, 4),
        0.6f32.to_ne_bytes().to_vec()
    );
    assert_eq!(
        read(&mut c, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2),
        (0xF800u16 | (13 << 5)).to_ne_bytes().to_vec()
    );
    // Scale and bias apply on the way out (4.3.2).
    c.execute(C::PixelTransfer {
        pname: GL_RED_SCALE,
        param: 0.5,
    });
    c.execute(C::PixelTransfer {
        pname: GL_BLUE_BIAS,
        param: 0.25,
    });
    assert_eq!(
        read(&mut c, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, 4),
        vec![128, 51, 64, 153]
    );
}

#[test]
fn depth_and_stencil_read_back() {
    let mut c = ctx();
    c.execute(C::ClearDepth { d: 0.5 });
    c.execute(C::ClearStencil { s: 0x5a });
    c.execute(C::Clear {
        mask: GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
    });
    let z = read(&mut c, 1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, 4);
    let z = f32::from_ne_bytes([z[0], z[1], z[2], z[3]]);
    assert!((z - 0.5).abs() < 1e-6, "{z}");
    // UNSIGNED_INT depth is the stored 24-bit value widened to 32 bits, exactly.
    let u = read(&mut c, 1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 4);
    let d24 = (0.5f64 * 16777215.0).round() as u32;
    assert_eq!(u, ((d24 << 8) | (d24 >> 16)).to_ne_bytes().to_vec());
    assert_eq!(
        read(&mut c, 1, 1, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 2),
        vec![0x5a, 0x5a]
    );
    // Index shift on the way out: 0x5a >> 4 keeps the integer part 5.
    c.execute(C::PixelTransfer {
        pname: GL_INDEX_SHIFT,
        param: -4.0,
    });
    assert_eq!(
        read(&mut c, 1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 1),
        vec![5]
    );
}

#[test]
fn draw_pixels_lands_at_the_raster_position_with_zoom() {
    let mut c = ctx();
    clear_color(&mut c, [0.0; 4]);
    pos(&mut c, 2.0, 1.0);
    let img = vec![
        255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255,
    ];
    c.execute(C::DrawPixels {
        w: 2,
        h: 2,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        data: Some(c.client_pixels(img)),
    });
    assert_eq!(c.error.take(), None);
    let row1 = read(&mut c, 1, 1, 4, 1, GL_RGB, GL_UNSIGNED_BYTE, 12);
    assert_eq!(row1, vec![0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 0]);
    let row2 = read(&mut c, 2, 2, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, 6);
    assert_eq!(row2, vec![0, 0, 255, 255, 255, 255]);
    // Zoom 2x: one luminance pixel covers a 2x2 block.
    c.execute(C::PixelZoom { x: 2.0, y: 2.0 });
    pos(&mut c, 8.0, 4.0);
    c.execute(C::DrawPixels {
        w: 1,
        h: 1,
        format: GL_LUMINANCE,
        ty: GL_UNSIGNED_BYTE,
        data: Some(c.client_pixels(vec![128])),
    });
    let block = read(&mut c, 7, 4, 4, 1, GL_RED, GL_UNSIGNED_BYTE, 4);
    assert_eq!(block, vec![0, 128, 128, 0]);
    assert_eq!(
        read(&mut c, 8, 5, 1, 1, GL_RED, GL_UNSIGNED_BYTE, 1),
        vec![128]
    );
    assert_eq!(
        read(&mut c, 8, 6, 1, 1, GL_RED, GL_UNSIGNED_BYTE, 1),
        vec![0]
    );
}

#[test]
fn copy_pixels_and_bitmap() {
    let mut c = ctx();
    clear_color(&mut c, [0.0; 4]);
    pos(&mut c, 0.0, 0.0);
    c.execute(C::DrawPixels {
        w: 2,
        h: 1,
        format: GL_RGB,
        ty: GL_UNSIGNED_BYTE,
        data: Some(c.client_pixels(vec![10, 20, 30, 40, 50, 60])),
    });
    pos(&mut c, 5.0, 3.0);
    c.execute(C::CopyPixels {
        x: 0,
        y: 0,
        w: 2,
        h: 1,
        ty: GL_COLOR,
    });
    assert_eq!(c.error.take(), None);
    assert_eq!(
        read(&mut c, 5, 3, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, 6),
        vec![10, 20, 30, 40, 50, 60]
    );
    // Bitmap with the raster colour: bits 1010_0000 at x = floor(10 - 1) = 9.
    c.execute(C::Color {
        c: [0.0, 1.0, 0.0, 1.0],
    });
    pos(&mut c, 10.0, 6.0);
    c.execute(C::Bitmap {
        w: 3,
        h: 1,
        xorig: 1.0,
        yorig: 0.0,
        xmove: 4.0,
        ymove: 0.0,
        data: Some(c.client_pixels(vec![0b1010_0000])),
    });
    assert_eq!(
        read(&mut c, 9, 6, 3, 1, GL_GREEN, GL_UNSIGNED_BYTE, 3),
        vec![255, 0, 255]
    );
    let Reply::Floats(p) = c.execute(C::GetFloatv {
        pname: GL_CURRENT_RASTER_POSITION,
    }) else {
        panic!()
    };
    assert_eq!(p[0], 14.0);
}

#[test]
fn stencil_and_depth_draw_pixels() {
    let mut c = ctx();
    c.execute(C::ClearStencil { s: 0 });
    c.execute(C::Clear {
        mask: GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
    });
    pos(&mut c, 1.0, 1.0);
    c.execute(C::StencilMask { mask: 0x0f });
    c.execute(C::DrawPixels {
        w: 2,
        h: 1,
        format: GL_STENCIL_INDEX,
        ty: GL_UNSIGNED_BYTE,
        data: Some(c.client_pixels(vec![0x37, 0xff])),
    });
    assert_eq!(c.error.take(), None);
    assert_eq!(
        read(&mut c, 1, 1, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 2),
        vec![0x07, 0x0f]
    );
    // Depth fragments reach the depth buffer only through the depth test (spec 4.1.6).
    c.execute(C::Enable { cap: GL_DEPTH_TEST });
    c.execute(C::DepthFunc { func: GL_ALWAYS });
    c.execute(C::DrawPixels {
        w: 1,
        h: 1,
        format: GL_DEPTH_COMPONENT,
        ty: GL_FLOAT,
        data: Some(c.client_pixels(0.25f32.to_ne_bytes().to_vec())),
    });
    let z = read(&mut c, 1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, 4);
    let z = f32::from_ne_bytes([z[0], z[1], z[2], z[3]]);
    assert!((z - 0.25).abs() < 1e-6, "{z}");
}

#[test]
fn copy_tex_image_reads_the_framebuffer() {
    let mut c = ctx();
    clear_color(&mut c, [0.0, 0.0, 1.0, 1.0]);
    c.execute(C::CopyTexImage {
        target: GL_TEXTURE_2D,
        level: 0,
        internalformat: GL_RGB,
        x: 0,
        y: 0,
        w: 4,
        h: 2,
        border: 0,
    });
    assert_eq!(c.error.take(), None);
    let r = c.execute(C::GetTexImage {
        target: GL_TEXTURE_2D,
        level: 0,
        format: GL_RGB,
        ty: GL_UNSIGNED_BYTE,
        dest: vec![0; 24],
    });
    let Reply::Bytes(b) = r else { panic!() };
    assert_eq!(&b[..6], &[0, 0, 255, 0, 0, 255]);
    clear_color(&mut c, [1.0, 0.0, 0.0, 1.0]);
    c.execute(C::CopyTexSubImage {
        target: GL_TEXTURE_2D,
        level: 0,
        xoff: 1,
        yoff: 1,
        zoff: 0,
        x: 0,
        y: 0,
        w: 1,
        h: 1,
    });
    let r = c.execute(C::GetTexImage {
        target: GL_TEXTURE_2D,
        level: 0,
        format: GL_RGB,
        ty: GL_UNSIGNED_BYTE,
        dest: vec![0; 24],
    });
    let Reply::Bytes(b) = r else { panic!() };
    assert_eq!(&b[12..18], &[0, 0, 255, 255, 0, 0]);
    c.execute(C::CopyTexImage {
        target: GL_TEXTURE_2D,
        level: 0,
        internalformat: 3,
        x: 0,
        y: 0,
        w: 4,
        h: 2,
        border: 0,
    });
    // The 1.0 component counts are refused with INVALID_ENUM, as Mesa (texture::cmds).
    assert_eq!(c.error.take(), Some(crate::error::GlError::InvalidEnum));
}

#[test]
fn occlusion_query_counts_drawn_fragments() {
    let mut c = ctx();
    c.execute(C::Clear {
        mask: GL_DEPTH_BUFFER_BIT,
    });
    c.execute(C::Enable { cap: GL_DEPTH_TEST });
    pos(&mut c, 1.0, 1.0);
    let draw = |c: &mut Context, w: i32, h: i32| {
        let data = Some(c.client_pixels(vec![200; (w * h * 4) as usize]));
        c.execute(C::DrawPixels {
            w,
            h,
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
            data,
        });
    };
    draw(&mut c, 5, 1);
    c.execute(C::BeginQuery {
        target: GL_SAMPLES_PASSED,
        id: 1,
    });
    draw(&mut c, 3, 2);
    c.execute(C::EndQuery {
        target: GL_SAMPLES_PASSED,
    });
    // Row 1 already holds z 0 from the first draw (not counted), so only row 2 passes LESS.
    let r = c.execute(C::GetQueryObject {
        id: 1,
        pname: GL_QUERY_RESULT,
    });
    assert_eq!(r, Reply::Uint(3));
    // With depth 0 everywhere no fragment passes LESS.
    c.execute(C::BeginQuery {
        target: GL_SAMPLES_PASSED,
        id: 1,
    });
    c.execute(C::ClearDepth { d: 0.0 });
    c.execute(C::Clear {
        mask: GL_DEPTH_BUFFER_BIT,
    });
    draw(&mut c, 3, 2);
    c.execute(C::EndQuery {
        target: GL_SAMPLES_PASSED,
    });
    let r = c.execute(C::GetQueryObject {
        id: 1,
        pname: GL_QUERY_RESULT,
    });
    assert_eq!(r, Reply::Uint(0));
    assert_eq!(c.error.take(), None);
}

#[test]
fn copy_tex_image_of_depth_and_index_textures() {
    let mut c = ctx();
    c.execute(C::ClearDepth { d: 0.25 });
    c.execute(C::Clear {
        mask: GL_DEPTH_BUFFER_BIT,
    });
    c.execute(C::CopyTexImage {
        target: GL_TEXTURE_2D,
        level: 0,
        internalformat: GL_DEPTH_COMPONENT,
        x: 0,
        y: 0,
        w: 2,
        h: 2,
        border: 0,
    });
    assert_eq!(c.error.take(), None);
    let obj = c.bound_texture(0, crate::texture::Kind::T2D);
    let obj = obj.read().unwrap();
    let z = obj.image(0, 0).unwrap().texel_depth(1, 1, 0);
    assert!((z - 0.25).abs() < 1e-6, "{z}");
    // Colour indices become RGBA through the I_TO_x maps when loaded as a texture.
    c.execute(C::PixelMap {
        map: GL_PIXEL_MAP_I_TO_R,
        values: vec![0.0, 1.0].into(),
    });
    c.execute(C::PixelMap {
        map: GL_PIXEL_MAP_I_TO_A,
        values: vec![0.5, 0.5].into(),
    });
    c.execute(C::TexImage {
        target: GL_TEXTURE_1D,
        level: 0,
        internalformat: GL_RGBA as i32,
        w: 2,
        h: 1,
        d: 1,
        border: 0,
        format: GL_COLOR_INDEX,
        ty: GL_UNSIGNED_BYTE,
        data: Some(c.client_pixels(vec![0, 1])),
    });
    assert_eq!(c.error.take(), None);
    let r = c.execute(C::GetTexImage {
        target: GL_TEXTURE_1D,
        level: 0,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        dest: vec![0; 8],
    });
    assert_eq!(r, Reply::Bytes(vec![0, 0, 0, 128, 255, 0, 0, 128]));
}

#[test]
fn read_buffer_selects_back_and_outside_pixels_do_not_crash() {
    let mut c = Context::new();
    let cfg = FramebufferConfig {
        width: 4,
        height: 4,
        double_buffered: true,
        ..Default::default()
    };
    c.make_current(Some(Framebuffer::shared(cfg)));
    c.execute(C::PixelStore {
        pname: GL_PACK_ALIGNMENT,
        param: 1.0,
    });
    // Draw and read buffers start as GL_BACK on a double-buffered framebuffer.
    clear_color(&mut c, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(
        read(&mut c, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, 3),
        vec![0, 255, 0]
    );
    c.execute(C::ReadBuffer { buf: GL_FRONT });
    assert_eq!(
        read(&mut c, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, 3),
        vec![0, 0, 0]
    );
    // A rectangle mostly outside the window: defined pixels are right, nothing panics.
    c.execute(C::ReadBuffer { buf: GL_BACK });
    let b = read(&mut c, -2, -2, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 256);
    let at = |x: usize, y: usize| &b[(y * 8 + x) * 4..(y * 8 + x) * 4 + 4];
    assert_eq!(at(2, 2), &[0, 255, 0, 255]);
    assert_eq!(at(5, 5), &[0, 255, 0, 255]);
    let g = read(&mut c, 3, 3, 4, 4, GL_GREEN, GL_FLOAT, 64);
    assert_eq!(&g[..4], &1.0f32.to_ne_bytes());
    c.execute(C::CopyPixels {
        x: -100,
        y: -100,
        w: 300,
        h: 300,
        ty: GL_COLOR,
    });
    assert_eq!(c.error.take(), None);
}

#[test]
fn copy_pixels_depth_stencil_copies_both_from_an_overlapping_source() {
    let mut c = ctx();
    c.execute(C::ClearDepth { d: 0.0 });
    c.execute(C::ClearStencil { s: 0 });
    c.execute(C::Clear {
        mask: GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
    });
    c.execute(C::Enable { cap: GL_DEPTH_TEST });
    c.execute(C::DepthFunc { func: GL_ALWAYS });
    pos(&mut c, 0.0, 0.0);
    let depths: Vec<u8> = [0.25f32, 0.5, 0.75]
        .iter()
        .flat_map(|z| z.to_ne_bytes())
        .collect();
    c.execute(C::DrawPixels {
        w: 3,
        h: 1,
        format: GL_DEPTH_COMPONENT,
        ty: GL_FLOAT,
        data: Some(c.client_pixels(depths)),
    });
    c.execute(C::DrawPixels {
        w: 3,
        h: 1,
        format: GL_STENCIL_INDEX,
        ty: GL_UNSIGNED_BYTE,
        data: Some(c.client_pixels(vec![0x11, 0x22, 0x33])),
    });
    // The destination starts one pixel right of the source: both buffers come from the
    // source as it was before the copy.
    pos(&mut c, 1.0, 0.0);
    c.execute(C::CopyPixels {
        x: 0,
        y: 0,
        w: 3,
        h: 1,
        ty: GL_DEPTH_STENCIL,
    });
    assert_eq!(c.error.take(), None);
    assert_eq!(
        read(&mut c, 0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, 4),
        vec![0x11, 0x11, 0x22, 0x33]
    );
    let z = read(&mut c, 0, 0, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, 16);
    let z: Vec<f32> = z
        .chunks_exact(4)
        .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    for (got, want) in z.iter().zip([0.25f32, 0.25, 0.5, 0.75]) {
        assert!((got - want).abs() < 1e-6, "{z:?}");
    }
    // Without a stencil buffer DEPTH_STENCIL is INVALID_OPERATION and copies nothing.
    let mut n = Context::new();
    n.make_current(Some(Framebuffer::shared(FramebufferConfig {
        width: 4,
        height: 4,
        stencil_bits: 0,
        ..Default::default()
    })));
    n.execute(C::CopyPixels {
        x: 0,
        y: 0,
        w: 1,
        h: 1,
        ty: GL_DEPTH_STENCIL,
    });
    assert_eq!(
        n.error.take(),
        Some(crate::error::GlError::InvalidOperation)
    );
}
