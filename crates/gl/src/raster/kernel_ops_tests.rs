//! The fragment-operation kernel against the generic path: random states over every
//! operation it draws (alpha test, stencil, depth functions and writes, blending with every
//! factor and equation, logic op, colour masks, stipple, colour sum, fog, front and back
//! buffers, framebuffers with and without depth, stencil and alpha bits, textures the fast
//! sampler takes and ones it does not) x random triangles, drawn by both into random
//! buffers: colour, depth and stencil must be byte-identical, at every SIMD level, and the
//! fragments counted the same.

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::fragment::blend::FACTORS;
use crate::framebuffer::{ColorBuffer, Framebuffer, FramebufferConfig, SharedFramebuffer};
use crate::raster::{
    BlendState, FogState, RasterVertex, RenderState, Renderer, StencilState, TextureStage,
};
use crate::types::Params;
use proptest::prelude::*;
use std::sync::{Arc, OnceLock};

const W: u32 = 150;
const H: u32 = 90;

/// A small deterministic random source in [0, 1).
fn lcg(mut s: u32) -> impl FnMut() -> f32 {
    move || {
        s = s.wrapping_mul(1664525).wrapping_add(1013904223);
        (s >> 8) as f32 / (1 << 24) as f32
    }
}

/// Loads a 16x8 texture with every mipmap level into the current unit of `ctx` and sets
/// its filters, wrap mode and texture function.
fn load_texture(ctx: &mut Context, ifmt: u32, min: u32, mag: u32, wrap: u32, env: u32, seed: u32) {
    let mut rnd = lcg(seed);
    let (mut w, mut h, mut level) = (16, 8, 0);
    loop {
        let data: Vec<u8> = (0..w * h * 4).map(|_| (rnd() * 256.0) as u8).collect();
        ctx.execute(C::TexImage {
            target: GL_TEXTURE_2D,
            level,
            internalformat: ifmt as i32,
            w,
            h,
            d: 1,
            border: 0,
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
            data: Some(ctx.client_pixels(data)),
        });
        if w == 1 && h == 1 {
            break;
        }
        (w, h, level) = ((w / 2).max(1), (h / 2).max(1), level + 1);
    }
    let param = |ctx: &mut Context, pname, v: u32| {
        ctx.execute(C::TexParameter {
            target: GL_TEXTURE_2D,
            pname,
            params: Params::I([v as i32, 0, 0, 0]),
        })
    };
    param(ctx, GL_TEXTURE_MIN_FILTER, min);
    param(ctx, GL_TEXTURE_MAG_FILTER, mag);
    param(ctx, GL_TEXTURE_WRAP_S, wrap);
    param(ctx, GL_TEXTURE_WRAP_T, wrap);
    ctx.execute(C::TexEnv {
        target: GL_TEXTURE_ENV,
        pname: GL_TEXTURE_ENV_MODE,
        params: Params::I([env as i32, 0, 0, 0]),
    });
    ctx.execute(C::Enable { cap: GL_TEXTURE_2D });
}

/// Texturing stages: two the fast sampler takes, one texture function it does not (ADD),
/// and two units at once.
fn stages() -> &'static [(Arc<dyn TextureStage>, u32); 4] {
    static STAGES: OnceLock<[(Arc<dyn TextureStage>, u32); 4]> = OnceLock::new();
    STAGES.get_or_init(|| {
        let make = |units: &[(u32, u32, u32, u32, u32)], fast: bool| {
            let mut ctx = Context::new();
            for (u, &(ifmt, min, mag, wrap, env)) in units.iter().enumerate() {
                ctx.execute(C::ActiveTexture {
                    texture: GL_TEXTURE0 + u as u32,
                });
                load_texture(&mut ctx, ifmt, min, mag, wrap, env, 7 + u as u32);
            }
            assert_eq!(ctx.error.take(), None);
            let (st, mask) = ctx.texture_stage();
            let st = st.expect("a complete texture");
            assert_eq!(st.fast().is_some(), fast, "{units:?}");
            (st, mask)
        };
        let lin = GL_LINEAR_MIPMAP_LINEAR;
        [
            make(&[(GL_RGBA, lin, GL_LINEAR, GL_REPEAT, GL_MODULATE)], true),
            make(
                &[(
                    GL_LUMINANCE_ALPHA,
                    GL_NEAREST,
                    GL_NEAREST,
                    GL_CLAMP_TO_EDGE,
                    GL_REPLACE,
                )],
                true,
            ),
            make(&[(GL_RGB, GL_LINEAR, GL_LINEAR, GL_REPEAT, GL_ADD)], false),
            make(
                &[
                    (
                        GL_RGBA,
                        GL_NEAREST_MIPMAP_LINEAR,
                        GL_LINEAR,
                        GL_REPEAT,
                        GL_MODULATE,
                    ),
                    (GL_RGBA, GL_LINEAR, GL_NEAREST, GL_CLAMP_TO_EDGE, GL_DECAL),
                ],
                false,
            ),
        ]
    })
}

const FUNCS: [u32; 8] = [
    GL_NEVER,
    GL_LESS,
    GL_EQUAL,
    GL_LEQUAL,
    GL_GREATER,
    GL_NOTEQUAL,
    GL_GEQUAL,
    GL_ALWAYS,
];
const STENCIL_OPS: [u32; 8] = [
    GL_KEEP,
    GL_ZERO,
    GL_REPLACE,
    GL_INCR,
    GL_DECR,
    GL_INVERT,
    GL_INCR_WRAP,
    GL_DECR_WRAP,
];
const EQUATIONS: [u32; 5] = [
    GL_FUNC_ADD,
    GL_FUNC_SUBTRACT,
    GL_FUNC_REVERSE_SUBTRACT,
    GL_MIN,
    GL_MAX,
];
const LOGIC_OPS: [u32; 16] = [
    GL_CLEAR,
    GL_AND,
    GL_AND_REVERSE,
    GL_COPY,
    GL_AND_INVERTED,
    GL_NOOP,
    GL_XOR,
    GL_OR,
    GL_NOR,
    GL_EQUIV,
    GL_INVERT,
    GL_OR_REVERSE,
    GL_COPY_INVERTED,
    GL_OR_INVERTED,
    GL_NAND,
    GL_SET,
];

/// One random configuration: the framebuffer's buffers and the state (indices into the
/// tables above; None: the operation is off).
#[derive(Clone, Debug)]
struct Case {
    depth_bits: u8,
    stencil_bits: u8,
    alpha_bits: u8,
    double: bool,
    buffers: (bool, bool),
    alpha_test: Option<(usize, f32)>,
    stencil: Option<(usize, i32, u32, [usize; 3], u32)>,
    depth: Option<(usize, bool)>,
    blend: Option<([usize; 4], usize, [f32; 4])>,
    logic: Option<usize>,
    color_mask: [bool; 4],
    stipple: Option<u32>,
    color_sum: bool,
    fog: Option<(u32, f32, f32, f32)>,
    texture: Option<usize>,
    seed: u32,
}

fn case() -> impl Strategy<Value = Case> {
    let fb = (
        prop_oneof![Just(0u8), Just(16), Just(24), Just(32)],
        prop_oneof![Just(0u8), Just(8)],
        prop_oneof![Just(0u8), Just(8)],
        any::<bool>(),
        prop_oneof![
            3 => Just((true, false)),
            1 => Just((false, true)),
            1 => Just((true, true)),
            1 => Just((false, false)),
        ],
    );
    let tests = (
        prop::option::of((0..8usize, 0.0f32..1.0)),
        prop::option::of((
            0..8usize,
            -2..300i32,
            any::<u32>(),
            [0..8usize, 0..8, 0..8],
            any::<u32>(),
        )),
        prop::option::weighted(0.8, (0..8usize, any::<bool>())),
    );
    let color = (
        prop::option::of((
            [0..15usize, 0..15, 0..15, 0..15],
            0..5usize,
            prop::array::uniform4(0.0f32..1.0),
        )),
        prop::option::weighted(0.2, 0..16usize),
        prop_oneof![3 => Just([true; 4]), 1 => any::<[bool; 4]>()],
        prop::option::weighted(0.2, any::<u32>()),
    );
    let shade = (
        any::<bool>(),
        prop::option::of((
            prop_oneof![Just(GL_LINEAR), Just(GL_EXP), Just(GL_EXP2)],
            0.0f32..3.0,
            -0.5f32..0.5,
            0.0f32..1.5,
        )),
        prop::option::weighted(0.4, 0..4usize),
        any::<u32>(),
    );
    (fb, tests, color, shade).prop_map(|(fb, tests, color, shade)| Case {
        depth_bits: fb.0,
        stencil_bits: fb.1,
        alpha_bits: fb.2,
        double: fb.3,
        buffers: fb.4,
        alpha_test: tests.0,
        stencil: tests.1,
        depth: tests.2,
        blend: color.0,
        logic: color.1,
        color_mask: color.2,
        stipple: color.3,
        color_sum: shade.0,
        fog: shade.1,
        texture: shade.2,
        seed: shade.3,
    })
}

/// The framebuffer of `c` filled with random colours, depths and stencil values.
fn framebuffer(c: &Case) -> SharedFramebuffer {
    let f = Framebuffer::shared(FramebufferConfig {
        width: W,
        height: H,
        depth_bits: c.depth_bits,
        stencil_bits: c.stencil_bits,
        alpha_bits: c.alpha_bits,
        double_buffered: c.double,
        ..Default::default()
    });
    let mut rnd = lcg(c.seed ^ 0xf00d);
    let n = (W * H) as usize;
    {
        let mut g = f.lock().unwrap();
        for b in [ColorBuffer::Front, ColorBuffer::Back] {
            let data: Vec<u8> = (0..n * 4).map(|_| (rnd() * 256.0) as u8).collect();
            g.write_rgba8(b, 0, 0, W, H, &data, W as usize * 4);
        }
        let z: Vec<f32> = (0..n).map(|_| rnd()).collect();
        g.write_depth_f32(0, 0, W, H, &z);
        // Few distinct values, so that EQUAL stencil tests pass sometimes.
        let s: Vec<u8> = (0..n).map(|_| (rnd() * 4.0) as u8).collect();
        g.write_stencil(0, 0, W, H, &s, 0xff);
    }
    f
}

/// The state of `c` drawing into `f`.
fn state(c: &Case, f: &SharedFramebuffer) -> RenderState {
    let mut st = RenderState::for_framebuffer(f);
    (st.draw_front, st.draw_back) = c.buffers;
    if !c.double {
        st.draw_back = false;
    }
    st.alpha_test = c.alpha_test.map(|(f, r)| (FUNCS[f], r));
    st.stencil = c
        .stencil
        .map(|(f, reference, value_mask, ops, write_mask)| StencilState {
            func: FUNCS[f],
            reference,
            value_mask,
            fail: STENCIL_OPS[ops[0]],
            zfail: STENCIL_OPS[ops[1]],
            zpass: STENCIL_OPS[ops[2]],
            write_mask,
        });
    st.depth_func = c.depth.map(|(f, _)| FUNCS[f]);
    st.depth_mask = c.depth.is_none_or(|(_, m)| m);
    st.blend = c.blend.map(|(f, eq, color)| BlendState {
        src_rgb: FACTORS[f[0]],
        dst_rgb: FACTORS[f[1]],
        src_alpha: FACTORS[f[2]],
        dst_alpha: FACTORS[f[3]],
        equation: EQUATIONS[eq],
        color,
    });
    st.logic_op = c.logic.map(|op| LOGIC_OPS[op]);
    st.color_mask = c.color_mask;
    st.polygon_stipple = c.stipple.map(|s| {
        let mut rnd = lcg(s);
        std::array::from_fn(|_| ((rnd() * 65536.0) as u32) << 16 | (rnd() * 65536.0) as u32)
    });
    st.color_sum = c.color_sum;
    st.fog = c.fog.map(|(mode, density, start, end)| FogState {
        mode,
        density,
        start,
        end,
        color: [0.25, 0.5, 0.75, 0.125],
    });
    if let Some(t) = c.texture {
        let (stage, mask) = &stages()[t];
        st.texture = Some(stage.clone());
        st.tex_units = *mask;
    }
    st
}

/// Random triangles over the window: big and small, affine and perspective, flat and
/// smooth, with secondary colours, fog coordinates and texture coordinates.
fn triangles(seed: u32) -> Vec<[RasterVertex; 3]> {
    let mut rnd = lcg(seed);
    (0..48)
        .map(|k| {
            let size = if k % 3 == 0 { 160.0 } else { 20.0 };
            let (cx, cy) = (rnd() * 170.0 - 20.0, rnd() * 110.0 - 20.0);
            let persp = k % 2 == 1;
            let flat = k % 5 == 0;
            let col = [rnd(), rnd(), rnd(), rnd()];
            [0, 1, 2].map(|_| RasterVertex {
                win: [
                    cx + rnd() * size,
                    cy + rnd() * size,
                    rnd(),
                    if persp { 0.2 + rnd() } else { 1.0 },
                ],
                color: if flat {
                    col
                } else {
                    [rnd(), rnd(), rnd(), rnd()]
                },
                secondary: [rnd(), rnd(), rnd(), rnd()],
                fog: rnd() * 2.0,
                tex: [[
                    (rnd() - 0.3) * 3.0,
                    (rnd() - 0.3) * 3.0,
                    0.0,
                    if k % 4 == 3 { 0.5 + rnd() } else { 1.0 },
                ]; 4],
                ..Default::default()
            })
        })
        .collect()
}

/// Everything a draw leaves: front and back colour, depth, stencil, and the fragments
/// counted.
type Result = (Vec<u8>, Vec<u8>, Vec<u32>, Vec<u8>, u64);

fn draw(c: &Case, tris: &[[RasterVertex; 3]], level: simd::Level, generic: bool) -> Result {
    let f = framebuffer(c);
    let mut st = state(c, &f);
    st.level = level;
    if generic {
        st.generic_only = true;
        // The plain kernels do not draw states with an alpha test (this one is a no-op).
        st.alpha_test = st.alpha_test.or(Some((GL_ALWAYS, 0.0)));
    }
    let st = Arc::new(st);
    let mut r = Renderer::default();
    for t in tris {
        r.triangle(&st, &t[0], &t[1], &t[2]);
    }
    r.flush();
    let passed = r.samples_passed();
    let g = f.lock().unwrap();
    let n = (W * H) as usize;
    let mut front = vec![0u8; n * 4];
    let mut back = vec![0u8; n * 4];
    g.read_rgba8(ColorBuffer::Front, 0, 0, W, H, &mut front, W as usize * 4);
    g.read_rgba8(ColorBuffer::Back, 0, 0, W, H, &mut back, W as usize * 4);
    let mut depth = vec![0u32; n];
    g.read_depth_u32(0, 0, W, H, &mut depth);
    let mut sten = vec![0u8; n];
    g.read_stencil(0, 0, W, H, &mut sten);
    (front, back, depth, sten, passed)
}

fn check(c: &Case) -> std::result::Result<(), TestCaseError> {
    let tris = triangles(c.seed);
    let want = draw(c, &tris, simd::Level::Scalar, true);
    for level in simd::Level::available() {
        let got = draw(c, &tris, level, false);
        let diff = |a: &[u8], b: &[u8]| a.iter().zip(b).filter(|(x, y)| x != y).count();
        prop_assert_eq!(diff(&got.0, &want.0), 0, "front colour at {:?}", level);
        prop_assert_eq!(diff(&got.1, &want.1), 0, "back colour at {:?}", level);
        prop_assert!(got.2 == want.2, "depth at {:?}", level);
        prop_assert_eq!(diff(&got.3, &want.3), 0, "stencil at {:?}", level);
        prop_assert_eq!(got.4, want.4, "fragments counted at {:?}", level);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn ops_kernel_matches_generic_path(c in case()) {
        check(&c)?;
    }
}

/// The benchmark states (blend, fog, alpha test, stencil) over several triangles each: the
/// kernel changes pixels (so the comparison is not vacuous) and matches the generic path.
#[test]
fn benchmark_states_match_generic_path() {
    let base = Case {
        depth_bits: 24,
        stencil_bits: 8,
        alpha_bits: 8,
        double: false,
        buffers: (true, false),
        alpha_test: None,
        stencil: None,
        depth: Some((1, true)),
        blend: None,
        logic: None,
        color_mask: [true; 4],
        stipple: None,
        color_sum: false,
        fog: None,
        texture: None,
        seed: 99,
    };
    let cases = [
        Case {
            blend: Some(([6, 7, 6, 7], 0, [0.0; 4])),
            ..base.clone()
        },
        Case {
            fog: Some((GL_LINEAR, 1.0, 0.0, 2.0)),
            ..base.clone()
        },
        Case {
            alpha_test: Some((4, 0.5)),
            ..base.clone()
        },
        Case {
            stencil: Some((2, 0, 0xff, [0, 0, 3], !0)),
            ..base.clone()
        },
    ];
    let tris = triangles(5);
    for c in &cases {
        let before = {
            let f = framebuffer(c);
            let g = f.lock().unwrap();
            let mut v = vec![0u8; (W * H * 4) as usize];
            g.read_rgba8(ColorBuffer::Front, 0, 0, W, H, &mut v, W as usize * 4);
            v
        };
        let want = draw(c, &tris, simd::Level::Scalar, true);
        let changed = want.0.iter().zip(&before).filter(|(a, b)| a != b).count();
        assert!(changed > 400, "{c:?} changes only {changed} bytes");
        assert!(want.4 > 100, "{c:?} passes only {} fragments", want.4);
        if let Err(e) = check(c) {
            panic!("{c:?}: {e}");
        }
    }
}
