//! The raster commands through `Context::execute`: glClear, glAccum, glFlush/glFinish, and
//! a primitive drawn by the whole pipeline into a bound framebuffer.

use crate::command::Command as C;
use crate::enums::*;
use crate::framebuffer::{ColorBuffer, Framebuffer, FramebufferConfig, SharedFramebuffer};
use crate::types::Reply;
use crate::Context;

fn setup(w: u32, h: u32, accum_bits: u8) -> (Context, SharedFramebuffer) {
    let fb = Framebuffer::shared(FramebufferConfig {
        width: w,
        height: h,
        accum_bits,
        ..Default::default()
    });
    let mut c = Context::new();
    c.make_current(Some(fb.clone()));
    (c, fb)
}

fn pixel(fb: &SharedFramebuffer, x: i32, y: i32) -> [u8; 4] {
    let mut p = [0u8; 4];
    fb.lock()
        .unwrap()
        .read_rgba8(ColorBuffer::Front, x, y, 1, 1, &mut p, 4);
    p
}

fn error(c: &mut Context) -> u32 {
    match c.execute(C::GetError) {
        Reply::Uint(e) => e,
        Reply::Int(e) => e as u32,
        r => panic!("GetError gave {r:?}"),
    }
}

/// Window coordinates = object coordinates on a 64x64 framebuffer.
fn pixel_ortho(c: &mut Context) {
    c.execute(C::Ortho {
        l: 0.0,
        r: 64.0,
        b: 0.0,
        t: 64.0,
        n: -1.0,
        f: 1.0,
    });
}

#[test]
fn clear_honours_scissor_masks_and_validates() {
    let (mut c, fb) = setup(80, 70, 16);
    c.execute(C::ClearColor {
        c: [1.0, 0.5, 0.25, 1.0],
    });
    c.execute(C::Clear {
        mask: GL_COLOR_BUFFER_BIT,
    });
    assert_eq!(pixel(&fb, 79, 69), [255, 128, 64, 255]);
    c.execute(C::ClearColor {
        c: [0.0, 0.0, 1.0, 0.0],
    });
    c.execute(C::ColorMask {
        r: false,
        g: true,
        b: true,
        a: true,
    });
    c.execute(C::Enable {
        cap: GL_SCISSOR_TEST,
    });
    c.execute(C::Scissor {
        x: 10,
        y: 10,
        w: 5,
        h: 5,
    });
    c.execute(C::Clear {
        mask: GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
    });
    assert_eq!(pixel(&fb, 12, 12), [255, 0, 255, 0]);
    assert_eq!(pixel(&fb, 15, 12), [255, 128, 64, 255]);
    assert_eq!(error(&mut c), GL_NO_ERROR);
    c.execute(C::Clear { mask: 0x8000_0000 });
    assert_eq!(error(&mut c), GL_INVALID_VALUE);
}

#[test]
fn accum_load_mult_return_and_errors() {
    let (mut c, fb) = setup(8, 8, 16);
    c.execute(C::ClearColor {
        c: [0.4, 0.2, 0.8, 1.0],
    });
    c.execute(C::Clear {
        mask: GL_COLOR_BUFFER_BIT,
    });
    c.execute(C::Accum {
        op: GL_LOAD,
        value: 0.5,
    });
    c.execute(C::Accum {
        op: GL_MULT,
        value: 0.5,
    });
    c.execute(C::Accum {
        op: GL_ADD,
        value: 0.05,
    });
    c.execute(C::ClearColor { c: [0.0; 4] });
    c.execute(C::Clear {
        mask: GL_COLOR_BUFFER_BIT,
    });
    c.execute(C::Accum {
        op: GL_RETURN,
        value: 4.0,
    });
    // (0.4 * 0.25 + 0.05) * 4 = 0.6, (0.2 * 0.25 + 0.05) * 4 = 0.4, 0.8 -> 1.0 clamped.
    let p = pixel(&fb, 3, 3);
    for (got, want) in p.iter().zip([0.6f32, 0.4, 1.0, 1.0]) {
        assert!((*got as f32 / 255.0 - want).abs() < 2.0 / 255.0, "{p:?}");
    }
    assert_eq!(error(&mut c), GL_NO_ERROR);
    c.execute(C::Accum {
        op: GL_ZERO,
        value: 1.0,
    });
    assert_eq!(error(&mut c), GL_INVALID_ENUM);
    let (mut c, _fb) = setup(8, 8, 0);
    c.execute(C::Accum {
        op: GL_ACCUM,
        value: 1.0,
    });
    assert_eq!(error(&mut c), GL_INVALID_OPERATION);
}

#[test]
fn triangles_through_the_pipeline_with_depth() {
    let (mut c, fb) = setup(64, 64, 0);
    c.execute(C::MatrixMode {
        mode: GL_PROJECTION,
    });
    c.execute(C::LoadIdentity);
    pixel_ortho(&mut c);
    c.execute(C::MatrixMode { mode: GL_MODELVIEW });
    c.execute(C::LoadIdentity);
    c.execute(C::Enable { cap: GL_DEPTH_TEST });
    c.execute(C::Clear {
        mask: GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
    });
    let tri = |c: &mut Context, z: f32, col: [f32; 4]| {
        c.execute(C::Color { c: col });
        c.execute(C::Begin { mode: GL_TRIANGLES });
        for (x, y) in [(0.0, 0.0), (64.0, 0.0), (0.0, 64.0)] {
            c.execute(C::Vertex { v: [x, y, z, 1.0] });
        }
        c.execute(C::End);
    };
    // Near (z = 0.5 in eye space is nearer with glOrtho's -z mapping) red, then far green.
    tri(&mut c, 0.5, [1.0, 0.0, 0.0, 1.0]);
    tri(&mut c, -0.5, [0.0, 1.0, 0.0, 1.0]);
    c.execute(C::Finish);
    assert_eq!(pixel(&fb, 5, 5), [255, 0, 0, 255]);
    assert_eq!(pixel(&fb, 60, 60), [0, 0, 0, 0]);
    assert_eq!(error(&mut c), GL_NO_ERROR);
}

/// A state change while scenes are in flight does not wait for the framebuffer the render
/// thread draws into: the new snapshot takes the configuration the scenes in flight were
/// binned with. (With the framebuffer locked here, locking it again would never return.)
#[test]
fn state_changes_do_not_wait_for_the_scene_being_drawn() {
    let (mut c, fb) = setup(64, 64, 0);
    c.renderer = crate::raster::Renderer::with_scene_size(1);
    pixel_ortho(&mut c);
    let tri = |c: &mut Context, y: f32, col: [f32; 4]| {
        c.execute(C::Color { c: col });
        c.execute(C::Begin { mode: GL_TRIANGLES });
        for (x, y) in [(0.0, y), (64.0, y), (0.0, y + 32.0)] {
            c.execute(C::Vertex {
                v: [x, y, 0.0, 1.0],
            });
        }
        c.execute(C::End);
    };
    tri(&mut c, 0.0, [1.0, 0.0, 0.0, 1.0]);
    let guard = fb.lock().unwrap();
    c.execute(C::Disable { cap: GL_DITHER });
    c.execute(C::ShadeModel { mode: GL_FLAT });
    tri(&mut c, 32.0, [0.0, 1.0, 0.0, 1.0]);
    drop(guard);
    c.execute(C::Finish);
    assert_eq!(pixel(&fb, 2, 2), [255, 0, 0, 255]);
    assert_eq!(pixel(&fb, 2, 34), [0, 255, 0, 255]);
    assert_eq!(error(&mut c), GL_NO_ERROR);
}

#[test]
fn draw_buffer_left_is_front_and_back() {
    // Table 4.4: GL_LEFT names both left buffers of a double-buffered drawable.
    let fb = Framebuffer::shared(FramebufferConfig {
        width: 8,
        height: 8,
        double_buffered: true,
        ..Default::default()
    });
    let mut c = Context::new();
    c.make_current(Some(fb.clone()));
    c.execute(C::DrawBuffer { buf: GL_LEFT });
    c.execute(C::ClearColor {
        c: [1.0, 0.0, 1.0, 1.0],
    });
    c.execute(C::Clear {
        mask: GL_COLOR_BUFFER_BIT,
    });
    assert_eq!(error(&mut c), GL_NO_ERROR);
    for buf in [ColorBuffer::Front, ColorBuffer::Back] {
        let mut p = [0u8; 4];
        fb.lock().unwrap().read_rgba8(buf, 3, 3, 1, 1, &mut p, 4);
        assert_eq!(p, [255, 0, 255, 255], "{buf:?}");
    }
}

#[test]
fn color_sum_without_lighting_adds_the_secondary_colour() {
    // Spec 3.9: with lighting disabled, GL_COLOR_SUM adds the secondary colour (piglit
    // draw-batch); disabled, it is ignored.
    for (sum, want) in [(true, [255, 51, 51, 255]), (false, [255, 0, 0, 255])] {
        let (mut c, fb) = setup(8, 8, 0);
        if sum {
            c.execute(C::Enable { cap: GL_COLOR_SUM });
        }
        c.execute(C::Color {
            c: [1.0, 0.0, 0.0, 1.0],
        });
        c.execute(C::SecondaryColor { c: [0.2, 0.2, 0.2] });
        c.execute(C::Begin { mode: GL_QUADS });
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            c.execute(C::Vertex {
                v: [x, y, 0.0, 1.0],
            });
        }
        c.execute(C::End);
        c.execute(C::Finish);
        assert_eq!(pixel(&fb, 4, 4), want, "COLOR_SUM {sum}");
    }
}

#[test]
fn one_unit_of_polygon_offset_is_resolvable_at_every_depth() {
    // Spec 3.5.5: r is the smallest offset guaranteed to give a resolvable difference. A quad
    // drawn again with units = 1 must lose GL_LESS and win GL_GREATER against itself, near
    // and far (piglit gl-1.4-polygon-offset, polygon-mode-offset).
    let fb = Framebuffer::shared(FramebufferConfig {
        width: 8,
        height: 8,
        depth_bits: 24,
        ..Default::default()
    });
    for z in [-0.9f32, 0.0, 0.3, 0.9, 0.999] {
        for (func, want) in [(GL_LESS, [255, 0, 0, 255]), (GL_GREATER, [0, 255, 0, 255])] {
            let mut c = Context::new();
            c.make_current(Some(fb.clone()));
            c.execute(C::Enable { cap: GL_DEPTH_TEST });
            c.execute(C::Clear {
                mask: GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
            });
            let quad = |c: &mut Context, col: [f32; 4]| {
                c.execute(C::Color { c: col });
                c.execute(C::Begin { mode: GL_QUADS });
                for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                    c.execute(C::Vertex { v: [x, y, z, 1.0] });
                }
                c.execute(C::End);
            };
            quad(&mut c, [1.0, 0.0, 0.0, 1.0]);
            c.execute(C::DepthFunc { func });
            c.execute(C::Enable {
                cap: GL_POLYGON_OFFSET_FILL,
            });
            c.execute(C::PolygonOffset {
                factor: 0.0,
                units: 1.0,
            });
            quad(&mut c, [0.0, 1.0, 0.0, 1.0]);
            c.execute(C::Finish);
            assert_eq!(pixel(&fb, 4, 4), want, "z {z} func {func:#x}");
        }
    }
}

#[test]
fn a_quad_at_the_clear_depth_passes_gl_equal() {
    // The depth a triangle writes at window z and the value glClearDepth(z) stores agree,
    // also above 0.5 where 24-bit depth values exceed f32's integer precision (piglit
    // depthstencil-default_fb-clear).
    let fb = Framebuffer::shared(FramebufferConfig {
        width: 8,
        height: 8,
        depth_bits: 24,
        ..Default::default()
    });
    for z in [0.75f32, 0.5, 0.625, 0.875, 0.9375, 0.25] {
        let mut c = Context::new();
        c.make_current(Some(fb.clone()));
        c.execute(C::ClearDepth { d: z as f64 });
        c.execute(C::Clear {
            mask: GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
        });
        c.execute(C::Enable { cap: GL_DEPTH_TEST });
        c.execute(C::DepthFunc { func: GL_EQUAL });
        c.execute(C::Color {
            c: [0.0, 1.0, 0.0, 1.0],
        });
        c.execute(C::Begin { mode: GL_QUADS });
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            c.execute(C::Vertex {
                v: [x, y, 2.0 * z - 1.0, 1.0],
            });
        }
        c.execute(C::End);
        c.execute(C::Finish);
        assert_eq!(pixel(&fb, 4, 4), [0, 255, 0, 255], "depth {z}");
    }
}
