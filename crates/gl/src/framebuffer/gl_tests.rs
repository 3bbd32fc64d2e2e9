//! Deferred clears and swaps seen through GL commands: a frame's glClear is deferred per
//! whole tile, and whatever reads or writes the framebuffer afterwards (drawing into part of a
//! tile, glReadPixels of colour and depth, glCopyPixels, glAccum, glDrawPixels, scissored
//! clears) sees exactly the cleared values; after a swap the back buffer reads as it was
//! (Mesa's copy), also when drawn into without a clear.

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::framebuffer::{Framebuffer, FramebufferConfig};
use crate::types::Reply;

const W: i32 = 160;
const H: i32 = 100;

fn ctx() -> Context {
    let mut c = Context::new();
    c.make_current(Some(Framebuffer::shared(FramebufferConfig {
        width: W as u32,
        height: H as u32,
        double_buffered: true,
        ..Default::default()
    })));
    for pname in [GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT] {
        c.execute(C::PixelStore { pname, param: 1.0 });
    }
    c
}

/// The whole colour buffer `buf` as RGBA8, rows from the bottom.
fn colors(c: &mut Context, buf: u32) -> Vec<[u8; 4]> {
    c.execute(C::ReadBuffer { buf });
    let r = c.execute(C::ReadPixels {
        x: 0,
        y: 0,
        w: W,
        h: H,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        dest: vec![0; (W * H * 4) as usize],
    });
    let Reply::Bytes(b) = r else { panic!("{r:?}") };
    assert_eq!(c.error.take(), None);
    b.chunks(4).map(|p| [p[0], p[1], p[2], p[3]]).collect()
}

fn at(img: &[[u8; 4]], x: i32, y: i32) -> [u8; 4] {
    img[(y * W + x) as usize]
}

fn depth_at(c: &mut Context, x: i32, y: i32) -> f32 {
    let r = c.execute(C::ReadPixels {
        x,
        y,
        w: 1,
        h: 1,
        format: GL_DEPTH_COMPONENT,
        ty: GL_FLOAT,
        dest: vec![0; 4],
    });
    let Reply::Bytes(b) = r else { panic!("{r:?}") };
    f32::from_le_bytes([b[0], b[1], b[2], b[3]])
}

fn clear(c: &mut Context, color: [f32; 4], mask: u32) {
    c.execute(C::ClearColor { c: color });
    c.execute(C::Clear { mask });
}

/// A triangle of `color` at z = 0 with corners at these window coordinates.
fn triangle(c: &mut Context, color: [f32; 4], v: [[f32; 2]; 3]) {
    c.execute(C::Color { c: color });
    c.execute(C::Begin { mode: GL_TRIANGLES });
    for [x, y] in v {
        let ndc = [2.0 * x / W as f32 - 1.0, 2.0 * y / H as f32 - 1.0, 0.0, 1.0];
        c.execute(C::Vertex { v: ndc });
    }
    c.execute(C::End);
}

const BG: [u8; 4] = [51, 102, 153, 255];
const BGF: [f32; 4] = [0.2, 0.4, 0.6, 1.0];
const RED: [f32; 4] = [1.0, 0.0, 0.0, 1.0];

#[test]
fn reads_and_writes_after_a_deferred_clear_see_the_cleared_values() {
    let mut c = ctx();
    c.execute(C::Enable { cap: GL_DEPTH_TEST });
    clear(&mut c, BGF, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // A small triangle inside tile 0 only: the rest of tile 0 and the other tiles keep the
    // clear.
    triangle(&mut c, RED, [[4.0, 4.0], [30.0, 4.0], [4.0, 30.0]]);
    let img = colors(&mut c, GL_BACK);
    assert_eq!(at(&img, 6, 6), [255, 0, 0, 255]);
    for (x, y) in [(40, 40), (63, 63), (0, 0), (100, 10), (159, 99), (10, 90)] {
        assert_eq!(at(&img, x, y), BG, "({x},{y})");
    }
    assert!((depth_at(&mut c, 6, 6) - 0.5).abs() < 1e-6);
    assert_eq!(depth_at(&mut c, 40, 40), 1.0);
    assert_eq!(depth_at(&mut c, 150, 90), 1.0);
    // glCopyPixels of a block with the triangle's corner and cleared pixels into another tile.
    c.execute(C::WindowPos {
        v: [100.0, 70.0, 0.0],
    });
    c.execute(C::CopyPixels {
        x: 0,
        y: 0,
        w: 10,
        h: 10,
        ty: GL_COLOR,
    });
    let img2 = colors(&mut c, GL_BACK);
    for (x, y) in [(0, 0), (4, 4), (6, 6), (9, 9)] {
        assert_eq!(at(&img2, 100 + x, 70 + y), at(&img, x, y), "({x},{y})");
    }
    assert_eq!(at(&img2, 99, 70), BG);
    // glDrawPixels of 2x2 into a cleared tile: only those pixels change.
    c.execute(C::WindowPos {
        v: [70.0, 20.0, 0.0],
    });
    c.execute(C::DrawPixels {
        w: 2,
        h: 2,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        data: Some(c.client_pixels([9u8, 8, 7, 255].repeat(4))),
    });
    let img3 = colors(&mut c, GL_BACK);
    assert_eq!(at(&img3, 71, 21), [9, 8, 7, 255]);
    assert_eq!(at(&img3, 72, 21), BG);
    assert_eq!(at(&img3, 69, 20), BG);
    // glAccum reads a deferred clear and writes a colour buffer with one.
    c.execute(C::Accum {
        op: GL_LOAD,
        value: 1.0,
    });
    clear(&mut c, [0.0, 0.0, 0.0, 0.0], GL_COLOR_BUFFER_BIT);
    c.execute(C::Accum {
        op: GL_RETURN,
        value: 1.0,
    });
    let img4 = colors(&mut c, GL_BACK);
    assert_eq!(at(&img4, 6, 6), [255, 0, 0, 255]);
    assert_eq!(at(&img4, 150, 10), BG);
    assert_eq!(at(&img4, 71, 21), [9, 8, 7, 255]);
    // A scissored clear writes only the scissor box, in whole tiles (0) and partial ones (1).
    c.execute(C::Enable {
        cap: GL_SCISSOR_TEST,
    });
    c.execute(C::Scissor {
        x: 0,
        y: 0,
        w: 100,
        h: 64,
    });
    clear(&mut c, [0.0, 1.0, 0.0, 1.0], GL_COLOR_BUFFER_BIT);
    let img5 = colors(&mut c, GL_BACK);
    assert_eq!(at(&img5, 6, 6), [0, 255, 0, 255]);
    assert_eq!(at(&img5, 99, 63), [0, 255, 0, 255]);
    assert_eq!(at(&img5, 100, 10), BG);
    assert_eq!(at(&img5, 10, 64), BG);
    assert_eq!(at(&img5, 71, 21), [0, 255, 0, 255]);
    // The front buffer was never touched.
    assert!(colors(&mut c, GL_FRONT).iter().all(|p| *p == [0, 0, 0, 0]));
}

#[test]
fn after_a_swap_the_back_buffer_keeps_the_frame() {
    let mut c = ctx();
    clear(&mut c, BGF, GL_COLOR_BUFFER_BIT);
    triangle(&mut c, RED, [[4.0, 4.0], [150.0, 4.0], [4.0, 90.0]]);
    let frame = colors(&mut c, GL_BACK);
    c.execute(C::Finish);
    c.framebuffer().unwrap().lock().unwrap().swap_buffers();
    assert!(colors(&mut c, GL_FRONT) == frame);
    assert!(colors(&mut c, GL_BACK) == frame);
    // Drawing into the back buffer without a clear draws over the kept frame; the front
    // buffer keeps it.
    let blue = [0.0, 0.0, 1.0, 1.0];
    triangle(&mut c, blue, [[100.0, 60.0], [150.0, 60.0], [150.0, 95.0]]);
    let back = colors(&mut c, GL_BACK);
    assert!(colors(&mut c, GL_FRONT) == frame);
    assert_eq!(at(&back, 145, 65), [0, 0, 255, 255]);
    assert_eq!(at(&back, 10, 10), [255, 0, 0, 255]);
    assert_eq!(at(&back, 155, 5), BG);
    let changed = back.iter().zip(&frame).filter(|(a, b)| a != b).count();
    assert!(changed > 0 && back[..(60 * W) as usize] == frame[..(60 * W) as usize]);
    // A second swap shows it; drawing into the front buffer leaves the back buffer alone.
    c.execute(C::Finish);
    c.framebuffer().unwrap().lock().unwrap().swap_buffers();
    c.execute(C::DrawBuffer { buf: GL_FRONT });
    triangle(&mut c, [1.0; 4], [[0.0, 0.0], [160.0, 0.0], [0.0, 100.0]]);
    assert!(colors(&mut c, GL_BACK) == back);
    assert_eq!(at(&colors(&mut c, GL_FRONT), 10, 10), [255; 4]);
}
