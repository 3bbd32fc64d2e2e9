//! The fast kernels against the generic path, and across SIMD levels and thread counts, for
//! every block shape a triangle part can take: 4x4 and 8x2 narrow blocks (small triangles,
//! narrow parts of larger ones) and stepped row spans in blocks of 16x1, with flat, affine and
//! perspective-correct colour (and colour setup made affine), clipped by the framebuffer's sides and crossing tile borders.

use super::super::tests::{fb, read};
use super::super::{RasterVertex, RenderState, Renderer};
use crate::enums::*;
use std::sync::Arc;

/// A small deterministic random source in [0, 1).
fn rng(mut s: u32) -> impl FnMut() -> f32 {
    move || {
        s = s.wrapping_mul(1664525).wrapping_add(1013904223);
        (s >> 8) as f32 / (1 << 24) as f32
    }
}

/// Triangles of every size class the kernels treat differently, anywhere over a 130x90
/// framebuffer (and past its sides).
fn shapes(seed: u32, n: usize) -> Vec<[RasterVertex; 3]> {
    let mut rnd = rng(seed);
    (0..n)
        .map(|k| {
            // Width and height of the box the vertices are spread over.
            let (w, h) = match k % 6 {
                0 => (4.0, 12.0),  // at most 4 wide: 4x4 blocks
                1 => (8.0, 8.0),   // small: 8x2 blocks
                2 => (16.0, 60.0), // narrow but tall
                3 => (45.0, 3.0),  // short and wide: spans
                4 => (150.0, 100.0),
                _ => (30.0, 0.7), // slivers
            };
            let (cx, cy) = (rnd() * 150.0 - 10.0, rnd() * 110.0 - 10.0);
            let flat = [rnd(), rnd(), rnd(), 1.0];
            [0, 1, 2].map(|_| RasterVertex {
                win: [
                    cx + rnd() * w,
                    cy + rnd() * h,
                    rnd(),
                    // Equal w (affine), varying w (perspective-correct) and nearly equal
                    // w (made affine by setup when the correction cannot show).
                    match k % 4 {
                        0 | 2 => 1.0,
                        1 => 0.3 + rnd(),
                        _ => 0.7 + rnd() * 0.0005,
                    },
                ],
                color: if k % 5 == 0 {
                    flat
                } else {
                    [rnd(), rnd(), rnd(), rnd()]
                },
                ..Default::default()
            })
        })
        .collect()
}

/// Draws `tris` with depth function `df` (None: no test) at `level` on `threads` workers;
/// `generic` forces the generic path (an always-passing alpha test).
fn draw(
    tris: &[[RasterVertex; 3]],
    df: Option<u32>,
    level: simd::Level,
    threads: usize,
    generic: bool,
) -> Vec<u32> {
    let f = fb(130, 90);
    f.lock()
        .unwrap()
        .write_depth_f32(0, 0, 130, 90, &[0.7; 130 * 90]);
    let mut st = RenderState::for_framebuffer(&f);
    st.level = level;
    st.depth_func = df;
    if generic {
        st.alpha_test = Some((GL_ALWAYS, 0.0));
    }
    let st = Arc::new(st);
    let mut r = Renderer::default();
    for t in tris {
        r.triangle(&st, &t[0], &t[1], &t[2]);
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| r.flush());
    read(&f)
}

#[test]
fn every_block_shape_matches_the_generic_path() {
    let tris = shapes(99, 1200);
    for df in [None, Some(GL_LESS), Some(GL_GEQUAL)] {
        let want = draw(&tris, df, simd::Level::Scalar, 1, true);
        assert!(want.iter().filter(|&&p| p != 0).count() > 3000, "{df:?}");
        for level in simd::Level::available() {
            assert!(draw(&tris, df, level, 1, false) == want, "{df:?} {level:?}");
        }
    }
}

#[test]
fn every_block_shape_is_the_same_at_every_level_and_thread_count() {
    let tris = shapes(5, 1500);
    let want = draw(&tris, Some(GL_LEQUAL), simd::Level::Scalar, 1, false);
    for level in simd::Level::available() {
        for threads in [1, 3] {
            let got = draw(&tris, Some(GL_LEQUAL), level, threads, false);
            assert!(got == want, "{level:?} x{threads}");
        }
    }
}
