//! The textured kernel against the generic path: random textured triangles (affine and
//! perspective, flat and smooth colour, q != 1, magnified and minified) drawn by both give
//! the same pixels, for every filter, mipmap mode, wrap mode, texture function, base format
//! and depth function the kernel takes, at every SIMD level.

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::raster::tests::{fb, read};
use crate::raster::{RasterVertex, Renderer};
use crate::render_state::{RenderState, TextureStage};
use crate::types::Params;
use std::sync::Arc;

/// A small deterministic random source in [0, 1).
fn lcg(mut s: u32) -> impl FnMut() -> f32 {
    move || {
        s = s.wrapping_mul(1664525).wrapping_add(1013904223);
        (s >> 8) as f32 / (1 << 24) as f32
    }
}

/// One configuration of the texturing state.
#[derive(Clone, Copy, Debug)]
struct Config {
    ifmt: u32,
    min: u32,
    mag: u32,
    wrap: [u32; 2],
    env: u32,
    depth: Option<u32>,
    depth_mask: bool,
    /// Width and height of the base level (powers of two or not: REPEAT wraps by a mask or
    /// by the remainder).
    size: [i32; 2],
}

/// The texturing stage of `cfg` with a texture of `cfg.size` random texels (with every mipmap
/// level when the minification filter needs them), built through the context.
fn stage(cfg: &Config, seed: u32) -> (Arc<dyn TextureStage>, u32) {
    let mut ctx = Context::new();
    let mut rnd = lcg(seed);
    let mipmap = crate::texture::sample::is_mipmap_filter(cfg.min);
    let ([mut w, mut h], mut level) = (cfg.size, 0);
    loop {
        let data: Vec<u8> = (0..w * h * 4).map(|_| (rnd() * 256.0) as u8).collect();
        ctx.execute(C::TexImage {
            target: GL_TEXTURE_2D,
            level,
            internalformat: cfg.ifmt as i32,
            w,
            h,
            d: 1,
            border: 0,
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
            data: Some(ctx.client_pixels(data)),
        });
        if !mipmap || (w == 1 && h == 1) {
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
    param(&mut ctx, GL_TEXTURE_MIN_FILTER, cfg.min);
    param(&mut ctx, GL_TEXTURE_MAG_FILTER, cfg.mag);
    param(&mut ctx, GL_TEXTURE_WRAP_S, cfg.wrap[0]);
    param(&mut ctx, GL_TEXTURE_WRAP_T, cfg.wrap[1]);
    ctx.execute(C::TexEnv {
        target: GL_TEXTURE_ENV,
        pname: GL_TEXTURE_ENV_MODE,
        params: Params::I([cfg.env as i32, 0, 0, 0]),
    });
    ctx.execute(C::Enable { cap: GL_TEXTURE_2D });
    assert_eq!(ctx.error.take(), None);
    let (st, mask) = ctx.texture_stage();
    let st = st.expect("a complete texture");
    assert!(st.fast().is_some(), "the textured kernel takes {cfg:?}");
    (st, mask)
}

/// Random triangles over a 96x64 window: big and small, affine and perspective, flat and
/// smooth, texture coordinates spanning a few repeats or a fraction of a texel, q mostly 1.
fn triangles(seed: u32) -> Vec<[RasterVertex; 3]> {
    let mut rnd = lcg(seed);
    (0..160)
        .map(|k| {
            let size = if k % 3 == 0 { 70.0 } else { 12.0 };
            let (cx, cy) = (rnd() * 110.0 - 10.0, rnd() * 80.0 - 10.0);
            let tex_scale = [0.05, 1.0, 6.0][k % 3];
            let persp = k % 2 == 1;
            let flat = k % 5 == 0;
            let q_one = k % 4 != 3;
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
                tex: [[
                    (rnd() - 0.3) * tex_scale,
                    (rnd() - 0.3) * tex_scale,
                    0.0,
                    if q_one { 1.0 } else { 0.5 + rnd() },
                ]; 4],
                ..Default::default()
            })
        })
        .collect()
}

/// The image of `tris` drawn with `cfg`'s texture at SIMD level `level`, by the generic path
/// when `generic` (forced by an always-passing alpha test).
fn draw(
    cfg: &Config,
    stage: &(Arc<dyn TextureStage>, u32),
    tris: &[[RasterVertex; 3]],
    level: simd::Level,
    generic: bool,
) -> Vec<u32> {
    let f = fb(96, 64);
    f.lock()
        .unwrap()
        .write_depth_f32(0, 0, 96, 64, &[0.7; 96 * 64]);
    let mut st = RenderState::for_framebuffer(&f);
    st.texture = Some(stage.0.clone());
    st.tex_units = stage.1;
    st.depth_func = cfg.depth;
    st.depth_mask = cfg.depth_mask;
    st.level = level;
    if generic {
        st.alpha_test = Some((GL_ALWAYS, 0.0));
    }
    let st = Arc::new(st);
    let mut r = Renderer::default();
    for t in tris {
        r.triangle(&st, &t[0], &t[1], &t[2]);
    }
    r.flush();
    read(&f)
}

fn check(cfg: Config, seed: u32) {
    let stage = stage(&cfg, seed);
    let tris = triangles(seed ^ 0x5eed);
    let want = draw(&cfg, &stage, &tris, simd::Level::Scalar, true);
    assert!(
        want.iter().filter(|&&p| p != 0).count() > 500,
        "{cfg:?} draws too little"
    );
    for level in simd::Level::available() {
        let got = draw(&cfg, &stage, &tris, level, false);
        let diff = got.iter().zip(&want).filter(|(a, b)| a != b).count();
        assert!(diff == 0, "{cfg:?} at {level:?}: {diff} pixels differ");
    }
}

const FORMATS: [u32; 6] = [
    GL_RGB,
    GL_RGBA,
    GL_LUMINANCE,
    GL_LUMINANCE_ALPHA,
    GL_ALPHA,
    GL_INTENSITY,
];
const DEPTH: [Option<u32>; 5] = [
    None,
    Some(GL_LESS),
    Some(GL_LEQUAL),
    Some(GL_GREATER),
    Some(GL_NOTEQUAL),
];

#[test]
fn textured_kernel_matches_generic_path_without_mipmaps() {
    let mut k = 0;
    for filter in [GL_NEAREST, GL_LINEAR] {
        for wrap in [
            [GL_REPEAT, GL_REPEAT],
            [GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE],
            [GL_REPEAT, GL_CLAMP_TO_EDGE],
        ] {
            for env in [GL_REPLACE, GL_MODULATE, GL_DECAL] {
                let cfg = Config {
                    ifmt: FORMATS[k % FORMATS.len()],
                    min: filter,
                    mag: filter,
                    wrap,
                    env,
                    depth: DEPTH[k % DEPTH.len()],
                    depth_mask: k % 4 != 1,
                    size: [16, 8],
                };
                check(cfg, 100 + k as u32);
                k += 1;
            }
        }
    }
}

#[test]
fn textured_kernel_matches_generic_path_with_lod() {
    let mut k = 0;
    for (min, mag) in [
        (GL_LINEAR, GL_NEAREST),
        (GL_NEAREST, GL_LINEAR),
        (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR),
        (GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST),
        (GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST),
        (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR),
        (GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR),
    ] {
        for wrap in [GL_REPEAT, GL_CLAMP_TO_EDGE] {
            let cfg = Config {
                ifmt: FORMATS[(k * 5) % FORMATS.len()],
                min,
                mag,
                wrap: [wrap, wrap],
                env: [GL_MODULATE, GL_REPLACE, GL_DECAL][k % 3],
                depth: DEPTH[k % DEPTH.len()],
                depth_mask: true,
                size: [16, 8],
            };
            check(cfg, 300 + k as u32);
            k += 1;
        }
    }
}

#[test]
fn textured_kernel_copies_replaced_nearest_texels_like_the_generic_path() {
    // FastTex::copied_bits: REPLACE of NEAREST RGBA / RGB texels skips the float conversion.
    let mut k = 0;
    for ifmt in [GL_RGBA, GL_RGB] {
        for wrap in [[GL_REPEAT, GL_REPEAT], [GL_CLAMP_TO_EDGE, GL_REPEAT]] {
            let cfg = Config {
                ifmt,
                min: GL_NEAREST,
                mag: GL_NEAREST,
                wrap,
                env: GL_REPLACE,
                depth: DEPTH[k % DEPTH.len()],
                depth_mask: k % 2 == 0,
                size: [16, 8],
            };
            check(cfg, 500 + k as u32);
            k += 1;
        }
    }
}

#[test]
fn textured_kernel_matches_generic_path_on_sizes_other_than_powers_of_two() {
    let mut k = 0;
    for (min, mag) in [
        (GL_NEAREST, GL_NEAREST),
        (GL_LINEAR, GL_LINEAR),
        (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR),
        (GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST),
    ] {
        for env in [GL_REPLACE, GL_MODULATE] {
            let cfg = Config {
                ifmt: [GL_RGBA, GL_RGB, GL_LUMINANCE][k % 3],
                min,
                mag,
                wrap: [GL_REPEAT, [GL_REPEAT, GL_CLAMP_TO_EDGE][k % 2]],
                env,
                depth: DEPTH[k % DEPTH.len()],
                depth_mask: true,
                size: [12, 6],
            };
            check(cfg, 700 + k as u32);
            k += 1;
        }
    }
}
