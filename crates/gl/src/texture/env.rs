//! Texture environments (spec 3.8.13): the texture functions REPLACE, MODULATE, DECAL,
//! BLEND, ADD (tables 3.22, 3.23, by base internal format) and COMBINE (tables 3.24-3.26,
//! with the TEXTUREn sources of ARB_texture_env_crossbar, core in 1.4).
//!
//! Inputs: the fragment's primary colour Cf (PRIMARY_COLOR), the previous unit's result Cp
//! (PREVIOUS; the colour the classic functions modify, Cf in tables 3.22/3.23 for units
//! after the first), the source colours Cs of every unit (table 3.21) and the environment
//! colour Cc. The result is clamped to [0, 1].

use super::format::BaseFormat;
use crate::enums::*;
use crate::state::texture_unit::TexEnv;

/// Unit `unit`'s texture function applied to previous colour `cp`, with fragment colour `cf`
/// and the source colours `cs` of all units (only the sampled ones are meaningful). `base`
/// is the base format unit `unit`'s texture is read as.
pub fn apply(
    env: &TexEnv,
    base: BaseFormat,
    unit: usize,
    cf: [f32; 4],
    cp: [f32; 4],
    cs: &[[f32; 4]],
) -> [f32; 4] {
    let s = cs[unit];
    let out = match env.mode {
        GL_REPLACE => replace(base, cp, s),
        GL_MODULATE => modulate(base, cp, s),
        GL_DECAL => decal(base, cp, s),
        GL_BLEND => blend(base, cp, s, env.color),
        GL_ADD => add(base, cp, s),
        GL_COMBINE => return combine(env, unit, cf, cp, cs),
        _ => cp,
    };
    out.map(|v| v.clamp(0.0, 1.0))
}

/// Whether `base` has colour (L, I, RGB) and alpha (A, I, RGBA) components that the
/// classic functions take from the texture.
pub(super) fn has_color(base: BaseFormat) -> bool {
    base != BaseFormat::Alpha
}
pub(super) fn has_alpha(base: BaseFormat) -> bool {
    !matches!(base, BaseFormat::Luminance | BaseFormat::Rgb)
}

fn rgb(c: [f32; 3], a: f32) -> [f32; 4] {
    [c[0], c[1], c[2], a]
}

fn each3(f: impl Fn(usize) -> f32) -> [f32; 3] {
    [f(0), f(1), f(2)]
}

fn replace(base: BaseFormat, p: [f32; 4], s: [f32; 4]) -> [f32; 4] {
    let c = if has_color(base) { s } else { p };
    let a = if has_alpha(base) { s[3] } else { p[3] };
    rgb([c[0], c[1], c[2]], a)
}

fn modulate(base: BaseFormat, p: [f32; 4], s: [f32; 4]) -> [f32; 4] {
    let c = if has_color(base) {
        each3(|i| p[i] * s[i])
    } else {
        each3(|i| p[i])
    };
    let a = if has_alpha(base) { p[3] * s[3] } else { p[3] };
    rgb(c, a)
}

fn decal(base: BaseFormat, p: [f32; 4], s: [f32; 4]) -> [f32; 4] {
    match base {
        BaseFormat::Rgb => [s[0], s[1], s[2], p[3]],
        BaseFormat::Rgba => rgb(each3(|i| p[i] * (1.0 - s[3]) + s[i] * s[3]), p[3]),
        // Undefined for the other formats: the fragment passes unchanged.
        _ => p,
    }
}

fn blend(base: BaseFormat, p: [f32; 4], s: [f32; 4], cc: [f32; 4]) -> [f32; 4] {
    let c = if has_color(base) {
        each3(|i| p[i] * (1.0 - s[i]) + cc[i] * s[i])
    } else {
        each3(|i| p[i])
    };
    let a = match base {
        BaseFormat::Intensity => p[3] * (1.0 - s[3]) + cc[3] * s[3],
        b if has_alpha(b) => p[3] * s[3],
        _ => p[3],
    };
    rgb(c, a)
}

fn add(base: BaseFormat, p: [f32; 4], s: [f32; 4]) -> [f32; 4] {
    let c = if has_color(base) {
        each3(|i| p[i] + s[i])
    } else {
        each3(|i| p[i])
    };
    let a = match base {
        BaseFormat::Intensity => p[3] + s[3],
        b if has_alpha(b) => p[3] * s[3],
        _ => p[3],
    };
    rgb(c, a)
}

/// The colour a COMBINE source names (tables 3.25, 3.26).
fn source(
    src: u32,
    env: &TexEnv,
    unit: usize,
    cf: [f32; 4],
    cp: [f32; 4],
    cs: &[[f32; 4]],
) -> [f32; 4] {
    match src {
        GL_TEXTURE => cs[unit],
        GL_CONSTANT => env.color,
        GL_PRIMARY_COLOR => cf,
        GL_PREVIOUS => cp,
        // TEXTUREn: unit n's source colour (undefined if unit n is not sampling: zero).
        s => cs
            .get(s.wrapping_sub(GL_TEXTURE0) as usize)
            .copied()
            .unwrap_or([0.0; 4]),
    }
}

/// An RGB argument: `c` under OPERANDn_RGB.
fn operand_rgb(op: u32, c: [f32; 4]) -> [f32; 3] {
    match op {
        GL_ONE_MINUS_SRC_COLOR => each3(|i| 1.0 - c[i]),
        GL_SRC_ALPHA => [c[3]; 3],
        GL_ONE_MINUS_SRC_ALPHA => [1.0 - c[3]; 3],
        _ => each3(|i| c[i]),
    }
}

/// An alpha argument: `c` under OPERANDn_ALPHA.
fn operand_alpha(op: u32, c: [f32; 4]) -> f32 {
    if op == GL_ONE_MINUS_SRC_ALPHA {
        1.0 - c[3]
    } else {
        c[3]
    }
}

/// A COMBINE function (table 3.24) of one component.
fn combine_fn(func: u32, a0: f32, a1: f32, a2: f32) -> f32 {
    match func {
        GL_REPLACE => a0,
        GL_ADD => a0 + a1,
        GL_ADD_SIGNED => a0 + a1 - 0.5,
        GL_INTERPOLATE => a0 * a2 + a1 * (1.0 - a2),
        GL_SUBTRACT => a0 - a1,
        _ => a0 * a1,
    }
}

fn combine(env: &TexEnv, unit: usize, cf: [f32; 4], cp: [f32; 4], cs: &[[f32; 4]]) -> [f32; 4] {
    let src = |s: u32| source(s, env, unit, cf, cp, cs);
    let argc: [[f32; 3]; 3] =
        std::array::from_fn(|n| operand_rgb(env.operand_rgb[n], src(env.src_rgb[n])));
    let arga: [f32; 3] =
        std::array::from_fn(|n| operand_alpha(env.operand_alpha[n], src(env.src_alpha[n])));
    let dot = || {
        let d: f32 = (0..3)
            .map(|i| (argc[0][i] - 0.5) * (argc[1][i] - 0.5))
            .sum();
        4.0 * d
    };
    let clamp = |v: f32| v.clamp(0.0, 1.0);
    let c = match env.combine_rgb {
        GL_DOT3_RGB | GL_DOT3_RGBA => [dot(); 3],
        f => each3(|i| combine_fn(f, argc[0][i], argc[1][i], argc[2][i])),
    };
    let a = if env.combine_rgb == GL_DOT3_RGBA {
        dot()
    } else {
        combine_fn(env.combine_alpha, arga[0], arga[1], arga[2])
    };
    let a = if env.combine_rgb == GL_DOT3_RGBA {
        clamp(a * env.rgb_scale)
    } else {
        clamp(a * env.alpha_scale)
    };
    rgb(c.map(|v| clamp(v * env.rgb_scale)), a)
}
