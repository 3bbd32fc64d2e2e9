//! Fog on the fragments of glBitmap and glDrawPixels (spec 3.6.4, 3.7, 3.10): they take the
//! current raster position's GL_CURRENT_RASTER_DISTANCE (spec 2.13) as fog coordinate: the
//! eye distance of the raster position, or the current fog coordinate when the fog source is
//! GL_FOG_COORDINATE, or (glWindowPos with GL_FRAGMENT_DEPTH) zero. Each fogged pixel is
//! checked against an f64 evaluation of the spec's equations. (Mesa's llvmpipe uses c = 0 for
//! these fragments, so there is no Mesa reference image to compare with.)

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::types::{Params, Reply};

/// A 16x8 framebuffer cleared to transparent black.
fn ctx() -> Context {
    let mut c = super::fb_tests::ctx();
    super::fb_tests::clear_color(&mut c, [0.0; 4]);
    c
}

fn fog(c: &mut Context, pname: u32, v: f32) {
    c.execute(C::Fog {
        pname,
        params: Params::F([v, 0.0, 0.0, 0.0]),
    });
}

/// Enables fog with colour (0, 0, 1) in `mode`.
fn enable_fog(c: &mut Context, mode: u32) {
    c.execute(C::Fog {
        pname: GL_FOG_COLOR,
        params: Params::F([0.0, 0.0, 1.0, 1.0]),
    });
    fog(c, GL_FOG_MODE, mode as f32);
    c.execute(C::Enable { cap: GL_FOG });
}

fn pixel(c: &mut Context, x: i32, y: i32) -> [u8; 4] {
    let r = c.execute(C::ReadPixels {
        x,
        y,
        w: 1,
        h: 1,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        dest: vec![0; 4],
    });
    let Reply::Bytes(b) = r else { panic!("{r:?}") };
    [b[0], b[1], b[2], b[3]]
}

fn raster_distance(c: &mut Context) -> f32 {
    let Reply::Floats(d) = c.execute(C::GetFloatv {
        pname: GL_CURRENT_RASTER_DISTANCE,
    }) else {
        panic!()
    };
    d[0]
}

/// The pixel a fragment of colour `rgb` fogged by factor `f` towards (0, 0, 1) becomes.
fn expected(rgb: [f64; 3], f: f64) -> [u8; 3] {
    let fc = [0.0, 0.0, 1.0];
    std::array::from_fn(|i| ((f * rgb[i] + (1.0 - f) * fc[i]) * 255.0).round() as u8)
}

fn assert_near(got: [u8; 4], want: [u8; 3], what: &str) {
    for i in 0..3 {
        assert!(
            (got[i] as i32 - want[i] as i32).abs() <= 1,
            "{what}: got {got:?}, want {want:?}"
        );
    }
}

fn bitmap(c: &mut Context) {
    c.execute(C::Bitmap {
        w: 8,
        h: 1,
        xorig: 0.0,
        yorig: 0.0,
        xmove: 0.0,
        ymove: 0.0,
        data: Some(c.client_pixels(vec![0xff])),
    });
}

fn draw_green(c: &mut Context) {
    c.execute(C::DrawPixels {
        w: 2,
        h: 1,
        format: GL_RGB,
        ty: GL_UNSIGNED_BYTE,
        data: Some(c.client_pixels(vec![0, 255, 0, 0, 255, 0])),
    });
}

#[test]
fn bitmap_and_draw_pixels_are_fogged_by_the_raster_eye_distance() {
    let mut c = ctx();
    enable_fog(&mut c, GL_LINEAR);
    fog(&mut c, GL_FOG_START, 0.0);
    fog(&mut c, GL_FOG_END, 1.5);
    c.execute(C::Color {
        c: [1.0, 0.0, 0.0, 1.0],
    });
    // Identity matrices: window (10, 6); the eye distance is sqrt(0.25² + 0.5² + 0.5²) = 0.75
    // (the true distance, not |z_e| = 0.5).
    c.execute(C::RasterPos {
        v: [0.25, 0.5, -0.5, 1.0],
    });
    let d = raster_distance(&mut c);
    assert!((d - 0.75).abs() < 1e-6, "{d}");
    bitmap(&mut c);
    let f = (1.5 - 0.75) / 1.5;
    assert_near(pixel(&mut c, 12, 6), expected([1.0, 0.0, 0.0], f), "bitmap");
    c.execute(C::RasterPos {
        v: [-0.5, -0.5, 0.0, 1.0],
    }); // window (4, 2), distance sqrt(0.5) = 0.7071
    draw_green(&mut c);
    let f = (1.5 - 0.5f64.sqrt()) / 1.5;
    assert_near(
        pixel(&mut c, 5, 2),
        expected([0.0, 1.0, 0.0], f),
        "DrawPixels",
    );
    assert_eq!(c.error.take(), None);
}

#[test]
fn raster_fog_coordinate_source_and_exp_modes() {
    let mut c = ctx();
    enable_fog(&mut c, GL_EXP);
    fog(&mut c, GL_FOG_DENSITY, 0.4);
    fog(&mut c, GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as f32);
    c.execute(C::FogCoord { f: -2.0 }); // fogs like 2.0
    c.execute(C::Color {
        c: [1.0, 1.0, 0.0, 1.0],
    });
    c.execute(C::RasterPos {
        v: [0.0, 0.0, 0.0, 1.0],
    });
    assert_eq!(raster_distance(&mut c), -2.0);
    bitmap(&mut c);
    let f = (-0.4f64 * 2.0).exp();
    assert_near(
        pixel(&mut c, 9, 4),
        expected([1.0, 1.0, 0.0], f),
        "EXP bitmap",
    );

    enable_fog(&mut c, GL_EXP2);
    c.execute(C::FogCoord { f: 3.0 });
    c.execute(C::WindowPos { v: [1.0, 1.0, 0.0] });
    assert_eq!(raster_distance(&mut c), 3.0);
    draw_green(&mut c);
    let f = (-(0.4f64 * 3.0).powi(2)).exp();
    assert_near(
        pixel(&mut c, 1, 1),
        expected([0.0, 1.0, 0.0], f),
        "EXP2 DrawPixels",
    );
    assert_eq!(c.error.take(), None);
}

#[test]
fn window_pos_with_fragment_depth_has_distance_zero() {
    let mut c = ctx();
    enable_fog(&mut c, GL_LINEAR);
    fog(&mut c, GL_FOG_START, -1.0);
    fog(&mut c, GL_FOG_END, 1.0);
    c.execute(C::WindowPos { v: [3.0, 3.0, 0.5] });
    assert_eq!(raster_distance(&mut c), 0.0);
    draw_green(&mut c);
    assert_near(
        pixel(&mut c, 3, 3),
        expected([0.0, 1.0, 0.0], 0.5),
        "WindowPos",
    );
    // Fog disabled: unchanged.
    c.execute(C::Disable { cap: GL_FOG });
    c.execute(C::WindowPos { v: [6.0, 3.0, 0.5] });
    draw_green(&mut c);
    assert_eq!(pixel(&mut c, 6, 3), [0, 255, 0, 255]);
    assert_eq!(c.error.take(), None);
}
