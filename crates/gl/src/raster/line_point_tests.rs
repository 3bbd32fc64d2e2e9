//! Line and point tests across states: random segments and points in every line/point mode
//! (width 1 and wide, stippled, antialiased; sizes 1 to large, smooth) under states taking
//! the direct-write path and the generic fragment path (depth test, blending, fog, colour
//! sum, texturing, stencil counting, scissor), checked
//! - against the images of the fragment-list implementation these replaced (commit e14a843:
//!   fragments made on the calling thread and run through `fragment::process`), recorded as
//!   hashes of the colour, depth and stencil buffers ([`WANT`]; `scripts/gen-hashes.sh`
//!   regenerates them from that implementation, checked out in a temporary worktree);
//! - for every SIMD level and thread count, and for scenes handed off every few primitives.

use super::tests::fb;
use super::*;
use crate::enums::*;
use crate::framebuffer::{ColorBuffer, Framebuffer};

const W: u32 = 200;
const H: u32 = 150;

/// A small deterministic random source in [0,1).
fn lcg(mut s: u32) -> impl FnMut() -> f32 {
    move || {
        s = s.wrapping_mul(1664525).wrapping_add(1013904223);
        (s >> 8) as f32 / (1 << 24) as f32
    }
}

/// A texture stage for the tests: the colour times unit 0's s and t (a pure function of the
/// interpolated coordinates, enough to see that they are interpolated as before).
struct TestTexture;

impl TextureStage for TestTexture {
    fn apply(
        &self,
        c: [f32; 4],
        tex: &[[f32; 4]; MAX_TEXTURE_UNITS],
        _ddx: &[[f32; 4]; MAX_TEXTURE_UNITS],
        _ddy: &[[f32; 4]; MAX_TEXTURE_UNITS],
    ) -> [f32; 4] {
        [c[0] * tex[0][0], c[1] * tex[0][1], c[2], c[3] * 0.5 + 0.25]
    }
}

/// The states of case `case`: what each mode is drawn with.
fn states(f: &SharedFramebuffer, case: usize, level: simd::Level) -> Vec<Arc<RenderState>> {
    let mut base = RenderState::for_framebuffer(f);
    base.level = level;
    let mut out = Vec::new();
    for k in 0..4 {
        let mut st = base.clone();
        match case {
            // Direct writes: no test, or a depth test with and without writes.
            0 => {}
            1 => st.depth_func = Some(GL_LESS),
            2 => {
                st.depth_func = Some([GL_LEQUAL, GL_GREATER, GL_ALWAYS, GL_NOTEQUAL][k]);
                st.depth_mask = k % 2 == 0;
            }
            // The generic path: blending, fog, colour sum, texturing, stencil counting.
            3 => {
                st.depth_func = Some(GL_LESS);
                st.blend = Some(BlendState {
                    src_rgb: GL_SRC_ALPHA,
                    dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
                    ..Default::default()
                });
            }
            4 => {
                st.fog = Some(FogState {
                    mode: GL_LINEAR,
                    density: 1.0,
                    start: 0.0,
                    end: 3.0,
                    color: [0.2, 0.3, 0.9, 1.0],
                });
                st.color_sum = k % 2 == 1;
            }
            5 => {
                st.texture = Some(Arc::new(TestTexture));
                st.tex_units = 1;
                st.depth_func = Some(GL_LEQUAL);
            }
            6 => {
                st.stencil = Some(StencilState {
                    zpass: GL_INCR,
                    ..Default::default()
                });
            }
            _ => {
                st.scissor = Some([13, 9, 150, 111]);
                st.depth_func = Some(GL_LESS);
                if k == 3 {
                    st.color_mask = [true, false, true, true];
                }
            }
        }
        // Line and point modes, in turn.
        st.line_width = [1.0, 2.5, 1.0, 4.0][k];
        st.line_stipple = [None, None, Some((1, 0x5555)), Some((3, 0xf0f3))][k];
        st.line_smooth = k == 1 || (k == 3 && case.is_multiple_of(2));
        st.point_smooth = k % 2 == 1;
        out.push(Arc::new(st));
    }
    out
}

/// A random vertex: position around the framebuffer (also outside it), depth, 1/w,
/// colours, texture coordinates, fog coordinate and point size.
fn vertex(rnd: &mut impl FnMut() -> f32) -> RasterVertex {
    let mut v = RasterVertex {
        win: [
            rnd() * (W as f32 + 60.0) - 30.0,
            rnd() * (H as f32 + 50.0) - 25.0,
            rnd() * 1.2 - 0.1,
            0.3 + rnd() * 1.5,
        ],
        color: [rnd(), rnd(), rnd(), rnd()],
        secondary: [rnd() * 0.5, rnd() * 0.5, rnd() * 0.5, 0.0],
        fog: rnd() * 4.0,
        point_size: [1.0, 2.0, 3.0, 7.5, 0.4][(rnd() * 5.0) as usize % 5],
        ..Default::default()
    };
    v.tex[0] = [rnd(), rnd(), 0.0, 1.0];
    v
}

/// A frame of case `case` (seed `seed`): lines, line strips continuing the stipple counter,
/// short and axis-aligned segments, points, each mode in turn; returns the colour, depth and
/// stencil buffers and the samples passed.
fn frame(
    case: usize,
    seed: u32,
    level: simd::Level,
    threads: usize,
    scene: Option<usize>,
) -> (Vec<u32>, Vec<u32>, Vec<u8>, u64) {
    let f = Framebuffer::shared(crate::framebuffer::FramebufferConfig {
        width: W,
        height: H,
        ..Default::default()
    });
    f.lock()
        .unwrap()
        .write_depth_f32(0, 0, W, H, &vec![0.6; (W * H) as usize]);
    let sts = states(&f, case, level);
    let mut rnd = lcg(seed);
    let mut r = match scene {
        Some(n) => Renderer::with_scene_size(n),
        None => Renderer::default(),
    };
    let mut counter = 0;
    for i in 0..160 {
        let st = &sts[i % sts.len()];
        let a = vertex(&mut rnd);
        let mut b = vertex(&mut rnd);
        match i % 8 {
            // Short segments and axis-aligned ones through pixel centres.
            5 => {
                b.win[0] = a.win[0] + rnd() * 6.0 - 3.0;
                b.win[1] = a.win[1] + rnd() * 6.0 - 3.0;
            }
            6 => {
                b.win[1] = a.win[1].floor() + 0.5;
                b.win[0] = a.win[0].floor() + 0.5 + 40.0;
            }
            7 => b.win[0] = a.win[0],
            _ => {}
        }
        counter = if i % 3 == 0 { 0 } else { counter };
        counter = r.line(st, &a, &b, counter);
        r.point(st, &a);
        if i % 4 == 0 {
            let mut big = b;
            big.point_size = 1.0 + rnd() * 30.0;
            r.point(st, &big);
        }
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| r.flush());
    let g = f.lock().unwrap();
    let mut rgba = vec![0u8; (W * H * 4) as usize];
    g.read_rgba8(ColorBuffer::Front, 0, 0, W, H, &mut rgba, W as usize * 4);
    let color = rgba
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    let mut depth = vec![0u32; (W * H) as usize];
    g.read_depth_u32(0, 0, W, H, &mut depth);
    let mut stencil = vec![0u8; (W * H) as usize];
    g.read_stencil(0, 0, W, H, &mut stencil);
    drop(g);
    let _ = counter;
    (color, depth, stencil, r.samples_passed())
}

/// FNV-1a of a frame's buffers and samples passed.
fn hash(f: &(Vec<u32>, Vec<u32>, Vec<u8>, u64)) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |b: u8| {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    };
    f.0.iter().flat_map(|w| w.to_le_bytes()).for_each(&mut eat);
    f.1.iter().flat_map(|w| w.to_le_bytes()).for_each(&mut eat);
    f.2.iter().copied().for_each(&mut eat);
    f.3.to_le_bytes().into_iter().for_each(&mut eat);
    h
}

/// Cases 0..8 with seeds 1 and 2: the hashes of the fragment-list implementation's frames.
/// Made by `scripts/gen-hashes.sh`, which runs [`frame`] and [`hash`] as they were at commit
/// 2c7b326 (the fragment-list renderer of e14a843 plus this test) and checks or rewrites this
/// table; `--at REV` takes them from another implementation, for when the frames are meant to
/// change.
const WANT: [[u64; 2]; 8] = [
    [0x451007400feb71aa, 0x3a545e771d629b8c],
    [0xac8c27a51d7c2fa4, 0x0f9c4cd476e63997],
    [0x64698d7e28338185, 0xab341ff726ab9eb0],
    [0x9da890607c15106a, 0xbfe70ae22241c6fc],
    [0x2c834c7f5640a883, 0x2ef8d495be993f16],
    [0xd5e69b6fc7d22fa0, 0x7b1fe394b6244ab7],
    [0xc31ea7569c55439a, 0x0d30159d6091e476],
    [0xa720624511994fb0, 0x03bb67718d8536fc],
];

#[test]
fn frames_match_the_fragment_list_implementation() {
    let _ = fb;
    let mut got = Vec::new();
    for case in 0..8 {
        for (s, seed) in [1, 2].into_iter().enumerate() {
            let fr = frame(case, seed, simd::Level::Scalar, 1, None);
            assert!(
                fr.0.iter().filter(|&&p| p != 0).count() > 2000,
                "case {case} draws"
            );
            got.push((case, s, hash(&fr)));
        }
    }
    for (case, s, h) in got {
        assert_eq!(h, WANT[case][s], "case {case} seed {s}");
    }
}

#[test]
fn frames_are_the_same_at_every_level_thread_count_and_scene_size() {
    for case in [0, 2, 3, 5, 7] {
        let want = frame(case, 3, simd::Level::Scalar, 1, None);
        for level in simd::Level::available() {
            for (threads, scene) in [(1, None), (3, None), (2, Some(1))] {
                assert!(
                    frame(case, 3, level, threads, scene) == want,
                    "case {case}: {level:?} x{threads}, scenes of {scene:?}"
                );
            }
        }
    }
}
