//! Renderer tests: coverage rules, interpolation, per-fragment operations, and identical
//! images across thread counts and SIMD levels.

use super::*;
use crate::enums::*;
use crate::framebuffer::{ColorBuffer, Framebuffer, FramebufferConfig, SharedFramebuffer};
use proptest::prelude::*;

pub(super) fn fb(w: u32, h: u32) -> SharedFramebuffer {
    Framebuffer::shared(FramebufferConfig {
        width: w,
        height: h,
        ..Default::default()
    })
}

fn vtx(x: f32, y: f32, z: f32, c: [f32; 4]) -> RasterVertex {
    RasterVertex {
        win: [x, y, z, 1.0],
        color: c,
        ..Default::default()
    }
}

pub(super) fn read(f: &SharedFramebuffer) -> Vec<u32> {
    let g = f.lock().unwrap();
    let (w, h) = (g.width(), g.height());
    let mut out = vec![0u8; (w * h * 4) as usize];
    g.read_rgba8(ColorBuffer::Front, 0, 0, w, h, &mut out, w as usize * 4);
    out.chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

fn stencil(f: &SharedFramebuffer) -> Vec<u8> {
    let g = f.lock().unwrap();
    let (w, h) = (g.width(), g.height());
    let mut out = vec![0u8; (w * h) as usize];
    g.read_stencil(0, 0, w, h, &mut out);
    out
}

/// A state that counts hits per pixel in the stencil buffer (generic path).
fn counting(f: &SharedFramebuffer) -> Arc<RenderState> {
    let mut st = RenderState::for_framebuffer(f);
    st.stencil = Some(StencilState {
        zpass: GL_INCR,
        ..Default::default()
    });
    Arc::new(st)
}

/// A small deterministic random source in [0,1).
fn lcg(mut s: u32) -> impl FnMut() -> f32 {
    move || {
        s = s.wrapping_mul(1664525).wrapping_add(1013904223);
        (s >> 8) as f32 / (1 << 24) as f32
    }
}

const RED: [f32; 4] = [1.0, 0.0, 0.0, 1.0];

#[test]
fn hand_computed_coverage() {
    let f = fb(8, 8);
    let st = counting(&f);
    let mut r = Renderer::default();
    // Edges through pixel centres: left and bottom edges are in, the hypotenuse is out.
    r.triangle(
        &st,
        &vtx(0.5, 0.5, 0.0, RED),
        &vtx(4.5, 0.5, 0.0, RED),
        &vtx(0.5, 4.5, 0.0, RED),
    );
    r.flush();
    let s = stencil(&f);
    for py in 0..8 {
        for px in 0..8 {
            let want = (px + py < 4) as u8;
            assert_eq!(s[py * 8 + px], want, "pixel {px},{py}");
        }
    }
    // The same triangle clockwise gives the same coverage.
    let f2 = fb(8, 8);
    let st2 = counting(&f2);
    r.triangle(
        &st2,
        &vtx(0.5, 0.5, 0.0, RED),
        &vtx(0.5, 4.5, 0.0, RED),
        &vtx(4.5, 0.5, 0.0, RED),
    );
    r.flush();
    assert_eq!(stencil(&f2), s);
}

#[test]
fn shared_edges_hit_once_and_fans_cover_everything_once() {
    let f = fb(64, 64);
    let st = counting(&f);
    let mut r = Renderer::default();
    // A fan of 24 triangles around a point, outer vertices on a circle; includes edges
    // through pixel centres, horizontal and vertical ones.
    let (cx, cy) = (32.5, 31.5);
    let n = 24;
    let pts: Vec<(f32, f32)> = (0..n)
        .map(|i| {
            let a = i as f32 * std::f32::consts::TAU / n as f32;
            (cx + 25.0 * a.cos(), cy + 25.0 * a.sin())
        })
        .collect();
    for i in 0..n {
        let (a, b) = (pts[i], pts[(i + 1) % n]);
        r.triangle(
            &st,
            &vtx(cx, cy, 0.0, RED),
            &vtx(a.0, a.1, 0.0, RED),
            &vtx(b.0, b.1, 0.0, RED),
        );
    }
    // Two triangles of a square sharing a diagonal, elsewhere.
    r.flush();
    let s = stencil(&f);
    assert!(s.iter().all(|&c| c <= 1), "a pixel was hit twice");
    // Every pixel well inside the polygon is hit.
    for py in 0..64 {
        for px in 0..64 {
            let d = ((px as f32 + 0.5 - cx).powi(2) + (py as f32 + 0.5 - cy).powi(2)).sqrt();
            if d < 23.0 {
                assert_eq!(s[py * 64 + px], 1, "hole at {px},{py}");
            }
            if d > 25.5 {
                assert_eq!(s[py * 64 + px], 0, "outside hit at {px},{py}");
            }
        }
    }
    let f2 = fb(16, 16);
    let st2 = counting(&f2);
    let q = [(1.0, 1.0), (13.0, 1.0), (13.0, 9.0), (1.0, 9.0)];
    let v = |i: usize| vtx(q[i].0, q[i].1, 0.0, RED);
    r.triangle(&st2, &v(0), &v(1), &v(2));
    r.triangle(&st2, &v(0), &v(2), &v(3));
    r.flush();
    let s = stencil(&f2);
    for py in 0..16 {
        for px in 0..16 {
            let inside = (1..13).contains(&px) && (1..9).contains(&py);
            assert_eq!(s[py * 16 + px], inside as u8, "{px},{py}");
        }
    }
}

#[test]
fn fast_path_matches_generic_path() {
    // The same triangles drawn by the fast kernels (plain state) and by the generic path
    // (forced by an always-passing alpha test) give the same image.
    let mut tris = Vec::new();
    let mut rnd = lcg(12345);
    for _ in 0..60 {
        let v: Vec<RasterVertex> = (0..3)
            .map(|_| RasterVertex {
                win: [
                    rnd() * 150.0 - 10.0,
                    rnd() * 100.0 - 10.0,
                    rnd(),
                    0.5 + rnd(),
                ],
                color: [rnd(), rnd(), rnd(), rnd()],
                ..Default::default()
            })
            .collect();
        tris.push(v);
    }
    // Small triangles (the narrow-block path), some across tile borders, with and without
    // perspective division, and some at most 16 pixels wide but tall.
    for k in 0..600 {
        let (cx, cy) = (rnd() * 130.0, rnd() * 90.0);
        let tall = if k % 5 == 0 { 60.0 } else { 9.0 };
        let v: Vec<RasterVertex> = (0..3)
            .map(|_| RasterVertex {
                win: [
                    cx + rnd() * 9.0,
                    cy + rnd() * tall,
                    rnd(),
                    if k % 2 == 0 { 1.0 } else { 0.5 + rnd() },
                ],
                color: [rnd(), rnd(), rnd(), 1.0],
                ..Default::default()
            })
            .collect();
        tris.push(v);
    }
    let draw = |generic: bool| {
        let f = fb(130, 90);
        f.lock()
            .unwrap()
            .write_depth_f32(0, 0, 130, 90, &[1.0; 130 * 90]);
        let mut st = RenderState::for_framebuffer(&f);
        st.depth_func = Some(GL_LEQUAL);
        if generic {
            st.alpha_test = Some((GL_ALWAYS, 0.0));
        }
        let st = Arc::new(st);
        let mut r = Renderer::default();
        for t in &tris {
            r.triangle(&st, &t[0], &t[1], &t[2]);
        }
        r.flush();
        read(&f)
    };
    let fast = draw(false);
    assert!(fast.iter().filter(|&&p| p != 0).count() > 1000);
    assert_eq!(fast, draw(true));
}

#[test]
fn gouraud_and_perspective_interpolation() {
    let f = fb(64, 64);
    let st = Arc::new(RenderState::for_framebuffer(&f));
    let mut r = Renderer::default();
    // Red grows along x from 0 at x=0 to 1 at x=64.
    let c = |v: f32| [v, 0.0, 1.0 - v, 1.0];
    r.triangle(
        &st,
        &vtx(0.0, 0.0, 0.0, c(0.0)),
        &vtx(64.0, 0.0, 0.0, c(1.0)),
        &vtx(0.0, 64.0, 0.0, c(0.0)),
    );
    r.flush();
    let img = read(&f);
    for px in [0usize, 10, 31, 50] {
        let p = img[px].to_le_bytes();
        let want = (px as f32 + 0.5) / 64.0;
        assert!(
            (p[0] as f32 / 255.0 - want).abs() <= 0.5 / 255.0 + 1e-4,
            "{px}: {p:?}"
        );
        assert!((p[2] as f32 / 255.0 - (1.0 - want)).abs() <= 0.5 / 255.0 + 1e-4);
    }
    // Perspective: w (=1/w_clip) is 1 on the left and 1/3 on the right; the colour at the
    // pixel centre x follows (t*c1*w1) / ((1-t)*w0 + t*w1).
    let f = fb(64, 8);
    let st = Arc::new(RenderState::for_framebuffer(&f));
    let mut a = vtx(0.0, 0.0, 0.0, c(0.0));
    let mut b = vtx(64.0, 0.0, 0.0, c(1.0));
    let mut d = vtx(64.0, 64.0, 0.0, c(1.0));
    let mut e = vtx(0.0, 64.0, 0.0, c(0.0));
    a.win[3] = 1.0;
    e.win[3] = 1.0;
    b.win[3] = 1.0 / 3.0;
    d.win[3] = 1.0 / 3.0;
    r.triangle(&st, &a, &b, &d);
    r.triangle(&st, &a, &d, &e);
    r.flush();
    let img = read(&f);
    for px in [1usize, 20, 40, 62] {
        let t = (px as f32 + 0.5) / 64.0;
        let w1 = 1.0 / 3.0;
        let want = t * w1 / ((1.0 - t) + t * w1);
        let got = img[3 * 64 + px].to_le_bytes()[0] as f32 / 255.0;
        assert!((got - want).abs() <= 0.6 / 255.0, "{px}: {got} vs {want}");
    }
}

/// Draws a full-framebuffer quad at depth `z` with `st` tweaks over a 4x4 framebuffer whose
/// depth is 0.5 and colour black; returns the pixel (0,0), its depth and stencil.
fn quad_over(z: f32, color: [f32; 4], tweak: impl Fn(&mut RenderState)) -> (u32, f32, u8) {
    let f = fb(4, 4);
    {
        let mut g = f.lock().unwrap();
        g.write_depth_f32(0, 0, 4, 4, &[0.5; 16]);
        g.write_rgba8(ColorBuffer::Front, 0, 0, 4, 4, &[0x40u8; 64], 16);
        g.write_stencil(0, 0, 4, 4, &[5; 16], 0xff);
    }
    let mut st = RenderState::for_framebuffer(&f);
    tweak(&mut st);
    let st = Arc::new(st);
    let mut r = Renderer::default();
    let v = |x, y| vtx(x, y, z, color);
    r.triangle(&st, &v(0.0, 0.0), &v(4.0, 0.0), &v(4.0, 4.0));
    r.triangle(&st, &v(0.0, 0.0), &v(4.0, 4.0), &v(0.0, 4.0));
    r.flush();
    let g = f.lock().unwrap();
    let mut d = [0f32];
    g.read_depth_f32(0, 0, 1, 1, &mut d);
    let mut s = [0u8];
    g.read_stencil(0, 0, 1, 1, &mut s);
    drop(g);
    (read(&f)[0], d[0], s[0])
}

const GREY: u32 = 0x4040_4040;

#[test]
fn every_depth_function_and_the_depth_mask() {
    let cases = crate::compare::TRUTH_TABLE;
    for (func, want) in cases {
        for (k, z) in [0.25f32, 0.5, 0.75].into_iter().enumerate() {
            for generic in [false, true] {
                let (c, d, _) = quad_over(z, RED, |st| {
                    st.depth_bits = 24;
                    st.depth_func = Some(func);
                    if generic {
                        st.alpha_test = Some((GL_ALWAYS, 0.0));
                    }
                });
                assert_eq!(
                    c == 0xff00_00ff,
                    want[k],
                    "func {func:#x} z {z} generic {generic}"
                );
                let want_d = if want[k] { z } else { 0.5 };
                assert!((d - want_d).abs() < 1e-6, "depth {d} for {func:#x} z {z}");
            }
        }
    }
    // Depth mask off: colour passes, depth stays.
    let (c, d, _) = quad_over(0.25, RED, |st| {
        st.depth_func = Some(GL_LESS);
        st.depth_mask = false;
    });
    assert_eq!(c, 0xff00_00ff);
    assert!((d - 0.5).abs() < 1e-6);
    // Depth test disabled: no depth writes.
    let (c, d, _) = quad_over(0.25, RED, |_| {});
    assert_eq!(c, 0xff00_00ff);
    assert!((d - 0.5).abs() < 1e-6);
}

#[test]
fn alpha_test_blend_logic_op_and_masks() {
    let half = [1.0, 0.0, 0.0, 0.5];
    let (c, _, _) = quad_over(0.0, half, |st| st.alpha_test = Some((GL_GREATER, 0.5)));
    assert_eq!(c, GREY);
    let (c, _, _) = quad_over(0.0, half, |st| st.alpha_test = Some((GL_GEQUAL, 0.5)));
    assert_ne!(c, GREY);
    // Blend SRC_ALPHA, ONE_MINUS_SRC_ALPHA over 0x40 = 0.25098.
    let (c, _, _) = quad_over(0.0, half, |st| {
        st.blend = Some(BlendState {
            src_rgb: GL_SRC_ALPHA,
            dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
            src_alpha: GL_SRC_ALPHA,
            dst_alpha: GL_ONE_MINUS_SRC_ALPHA,
            ..Default::default()
        })
    });
    let d = 64.0 / 255.0;
    let want =
        [0.5 + 0.5 * d, 0.5 * d, 0.5 * d, 0.25 + 0.5 * d].map(|v: f32| (v * 255.0 + 0.5) as u8);
    assert_eq!(c.to_le_bytes(), want);
    let (c, _, _) = quad_over(0.0, RED, |st| st.logic_op = Some(GL_XOR));
    assert_eq!(c, 0xff00_00ff ^ GREY);
    let (c, _, _) = quad_over(0.0, RED, |st| st.color_mask = [true, false, true, false]);
    assert_eq!(c, 0x4000_40ff);
    // No colour buffer drawn.
    let (c, _, _) = quad_over(0.0, RED, |st| {
        st.draw_front = false;
        st.draw_back = false;
    });
    assert_eq!(c, GREY);
}

#[test]
fn stencil_test_and_ops() {
    let st_of = |func, reference, fail, zfail, zpass| StencilState {
        func,
        reference,
        value_mask: 0xff,
        fail,
        zfail,
        zpass,
        write_mask: 0xff,
    };
    // Stored stencil is 5.
    let (c, _, s) = quad_over(0.25, RED, |st| {
        st.stencil = Some(st_of(GL_EQUAL, 5, GL_ZERO, GL_ZERO, GL_INCR))
    });
    assert_eq!((c, s), (0xff00_00ff, 6));
    let (c, _, s) = quad_over(0.25, RED, |st| {
        st.stencil = Some(st_of(GL_LESS, 5, GL_INVERT, GL_ZERO, GL_INCR))
    });
    assert_eq!((c, s), (GREY, !5));
    // Depth fails: zfail op.
    let (c, _, s) = quad_over(0.75, RED, |st| {
        st.depth_func = Some(GL_LESS);
        st.stencil = Some(st_of(GL_ALWAYS, 9, GL_ZERO, GL_REPLACE, GL_INCR));
    });
    assert_eq!((c, s), (GREY, 9));
    // Masked reference comparison: (3 & 1) == (5 & 1).
    let (c, _, s) = quad_over(0.0, RED, |st| {
        let mut v = st_of(GL_EQUAL, 3, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
        v.value_mask = 1;
        v.write_mask = 0x0f;
        st.stencil = Some(v);
    });
    assert_eq!((c, s), (0xff00_00ff, 4));
}

#[test]
fn scissor_and_occlusion_counting() {
    let f = fb(100, 100);
    let mut st = RenderState::for_framebuffer(&f);
    st.scissor = Some([10, 20, 30, 5]);
    let st = Arc::new(st);
    let mut r = Renderer::default();
    r.triangle(
        &st,
        &vtx(-10.0, -10.0, 0.0, RED),
        &vtx(300.0, -10.0, 0.0, RED),
        &vtx(-10.0, 300.0, 0.0, RED),
    );
    r.flush();
    let img = read(&f);
    for y in 0..100 {
        for x in 0..100 {
            let inside = (10..40).contains(&x) && (20..25).contains(&y);
            assert_eq!(img[y * 100 + x] != 0, inside, "{x},{y}");
        }
    }
    assert_eq!(r.samples_passed(), 150);
}

#[test]
fn polygon_stipple_points_and_lines() {
    let f = fb(40, 40);
    let mut st = RenderState::for_framebuffer(&f);
    let mut rows = [0u32; 32];
    rows[1] = 0x8000_0001; // columns 0 and 31 of rows 1 and 33
    st.polygon_stipple = Some(rows);
    let st = Arc::new(st);
    let mut r = Renderer::default();
    r.triangle(
        &st,
        &vtx(0.0, 0.0, 0.0, RED),
        &vtx(80.0, 0.0, 0.0, RED),
        &vtx(0.0, 80.0, 0.0, RED),
    );
    r.flush();
    let img = read(&f);
    let lit: Vec<(usize, usize)> = (0..1600)
        .filter(|i| img[*i] != 0)
        .map(|i| (i % 40, i / 40))
        .collect();
    assert_eq!(
        lit,
        vec![(0, 1), (31, 1), (32, 1), (0, 33), (31, 33), (32, 33)]
    );

    // Points: size 1 at (2.7, 3.2) is pixel (2,3); size 2 at (10.4, 10.6) covers 9..11 x 10..12.
    let f = fb(16, 16);
    let st = Arc::new(RenderState::for_framebuffer(&f));
    let mut p = vtx(2.7, 3.2, 0.0, RED);
    p.point_size = 1.0;
    r.point(&st, &p);
    let mut p = vtx(10.4, 10.6, 0.0, RED);
    p.point_size = 2.0;
    r.point(&st, &p);
    r.flush();
    let img = read(&f);
    let lit: Vec<(usize, usize)> = (0..256)
        .filter(|i| img[*i] != 0)
        .map(|i| (i % 16, i / 16))
        .collect();
    assert_eq!(lit, vec![(2, 3), (9, 10), (10, 10), (9, 11), (10, 11)]);

    // An x-major line from (0.5,0.5) to (8.5,2.5): columns 0..8, the last pixel excluded.
    let f = fb(16, 16);
    let st = Arc::new(RenderState::for_framebuffer(&f));
    let n = r.line(&st, &vtx(0.5, 0.5, 0.0, RED), &vtx(8.5, 2.5, 0.0, RED), 0);
    assert_eq!(n, 8);
    r.flush();
    let img = read(&f);
    let lit: Vec<(usize, usize)> = (0..256)
        .filter(|i| img[*i] != 0)
        .map(|i| (i % 16, i / 16))
        .collect();
    assert_eq!(
        lit,
        vec![
            (0, 0),
            (1, 0),
            (2, 1),
            (3, 1),
            (4, 1),
            (5, 1),
            (6, 2),
            (7, 2)
        ]
    );

    // Stipple 0b0101 repeated: every other pixel, the counter carries on.
    let f = fb(16, 16);
    let mut st = RenderState::for_framebuffer(&f);
    st.line_stipple = Some((1, 0x5555));
    let st = Arc::new(st);
    let n = r.line(&st, &vtx(0.0, 4.5, 0.0, RED), &vtx(5.0, 4.5, 0.0, RED), 0);
    assert_eq!(n, 5);
    r.line(&st, &vtx(5.0, 4.5, 0.0, RED), &vtx(10.0, 4.5, 0.0, RED), n);
    r.flush();
    let img = read(&f);
    let lit: Vec<usize> = (0..16).filter(|x| img[4 * 16 + x] != 0).collect();
    assert_eq!(lit, vec![0, 2, 4, 6, 8]);
}

/// `base`, `base` with a depth test, and `base` with another depth test and blending.
pub(super) fn three_states(base: RenderState) -> [Arc<RenderState>; 3] {
    let mut a = base.clone();
    a.depth_func = Some(GL_LESS);
    let mut b = base.clone();
    b.depth_func = Some(GL_LEQUAL);
    b.blend = Some(BlendState {
        src_rgb: GL_SRC_ALPHA,
        dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
        ..Default::default()
    });
    [Arc::new(base), Arc::new(a), Arc::new(b)]
}

/// A scene of random triangles with several states, drawn into a 200x150 framebuffer.
fn render_scene(tris: &[[RasterVertex; 3]], level: simd::Level, threads: usize) -> Vec<u32> {
    let f = fb(200, 150);
    f.lock()
        .unwrap()
        .write_depth_f32(0, 0, 200, 150, &[1.0; 200 * 150]);
    let mut base = RenderState::for_framebuffer(&f);
    base.level = level;
    let states = three_states(base);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let mut r = Renderer::default();
    for (i, t) in tris.iter().enumerate() {
        r.triangle(&states[i % 3], &t[0], &t[1], &t[2]);
    }
    pool.install(|| r.flush());
    read(&f)
}

pub(super) fn random_tris(seed: u32, n: usize) -> Vec<[RasterVertex; 3]> {
    let mut rnd = lcg(seed);
    (0..n)
        .map(|_| {
            [0, 1, 2].map(|_| RasterVertex {
                win: [
                    rnd() * 260.0 - 30.0,
                    rnd() * 200.0 - 25.0,
                    rnd(),
                    0.2 + rnd(),
                ],
                color: [rnd(), rnd(), rnd(), rnd()],
                ..Default::default()
            })
        })
        .collect()
}

#[test]
fn same_image_for_every_thread_count_and_simd_level() {
    let tris = random_tris(7, 300);
    let want = render_scene(&tris, simd::Level::Scalar, 1);
    assert!(want.iter().filter(|&&p| p != 0).count() > 10000);
    for level in simd::Level::available() {
        for threads in [1, 2, 5] {
            assert!(
                render_scene(&tris, level, threads) == want,
                "{level:?} x{threads}"
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn random_triangles_never_panic_and_agree(
        coords in proptest::collection::vec(-1e6f32..1e6, 9..=9),
        small in proptest::collection::vec(-20f32..220.0, 18..=18),
        z in proptest::collection::vec(-0.5f32..1.5, 3..=3),
        w in proptest::collection::vec(1e-3f32..10.0, 3..=3),
    ) {
        let mk = |x: f32, y: f32, i: usize| RasterVertex {
            win: [x, y, z[i % 3], w[i % 3]],
            color: [0.3, 0.6, 0.9, 1.0],
            ..Default::default()
        };
        let mut tris = vec![[mk(coords[0], coords[1], 0), mk(coords[2], coords[3], 1), mk(coords[4], coords[5], 2)]];
        for k in 0..3 {
            let s = &small[k * 6..k * 6 + 6];
            tris.push([mk(s[0], s[1], 0), mk(s[2], s[3], 1), mk(s[4], s[5], 2)]);
        }
        tris.push([mk(coords[6], coords[7], 0), mk(small[0], small[1], 1), mk(coords[8], f32::NAN, 2)]);
        let want = render_scene(&tris, simd::Level::Scalar, 1);
        let best = *simd::Level::available().last().unwrap();
        prop_assert!(render_scene(&tris, best, 3) == want);
    }
}
