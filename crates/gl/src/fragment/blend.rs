//! Blending (spec 4.1.7): source and destination factors for RGB and alpha separately
//! (GL 1.4 BlendFuncSeparate, all factors incl. CONSTANT_* and SRC_ALPHA_SATURATE) and the
//! equations FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN, MAX (MIN and MAX ignore
//! the factors). Colours are in [0,1]; the result is clamped to [0,1].
//!
//! `blend` is the definition, one fragment at a time. `blend_lanes` is the same arithmetic
//! on `N` fragments at once for the block kernels (and, with N = 1, for the per-fragment path
//! through `blend_packed`): the factor and equation `match`es are taken once per call (and the
//! common FUNC_ADD factor pairs are compiled on their own), then every lane runs the same
//! operations in the same order as `blend`, in loops without calls or branches per lane, so
//! they vectorize at every SIMD level and give the same bits (checked by `lanes_tests`).
//!
//! `blend_unorm8_lanes` is the integer form of the two most common states, FUNC_ADD of
//! (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) and (ONE, ONE_MINUS_SRC_ALPHA), for sources that are
//! unorm8 values (an affine colour the block kernel has not changed): per channel
//! round((s * fs + d * fd) / 255) with fs, fd in 0..=255, clamped to 255. It gives the float
//! path's bits for every input (checked over every source, alpha and destination byte):
//! the exact quotient is never within 1/510 of a rounding tie (255 is odd, so no quotient
//! of an integer by 255 ends in exactly .5), far more than the f32 path's error.

use super::{to_u8, unorm8_f32};
use crate::enums::*;
use crate::render_state::BlendState;

#[cfg(test)]
#[path = "lanes_tests.rs"]
mod lanes_tests;

/// Every blend factor (spec 4.1.8, table 4.2), GL_SRC_ALPHA_SATURATE (a source factor only)
/// last: what the tests of the lane-wise forms and of the kernels draw states from.
#[cfg(test)]
pub(crate) const FACTORS: [u32; 15] = [
    GL_ZERO,
    GL_ONE,
    GL_SRC_COLOR,
    GL_ONE_MINUS_SRC_COLOR,
    GL_DST_COLOR,
    GL_ONE_MINUS_DST_COLOR,
    GL_SRC_ALPHA,
    GL_ONE_MINUS_SRC_ALPHA,
    GL_DST_ALPHA,
    GL_ONE_MINUS_DST_ALPHA,
    GL_CONSTANT_COLOR,
    GL_ONE_MINUS_CONSTANT_COLOR,
    GL_CONSTANT_ALPHA,
    GL_ONE_MINUS_CONSTANT_ALPHA,
    GL_SRC_ALPHA_SATURATE,
];

/// One blend factor for channel `ch` (0..3) given source `s`, destination `d` and constant `c`.
#[inline]
fn factor(f: u32, ch: usize, s: &[f32; 4], d: &[f32; 4], c: &[f32; 4]) -> f32 {
    match f {
        GL_ZERO => 0.0,
        GL_ONE => 1.0,
        GL_SRC_COLOR => s[ch],
        GL_ONE_MINUS_SRC_COLOR => 1.0 - s[ch],
        GL_DST_COLOR => d[ch],
        GL_ONE_MINUS_DST_COLOR => 1.0 - d[ch],
        GL_SRC_ALPHA => s[3],
        GL_ONE_MINUS_SRC_ALPHA => 1.0 - s[3],
        GL_DST_ALPHA => d[3],
        GL_ONE_MINUS_DST_ALPHA => 1.0 - d[3],
        GL_CONSTANT_COLOR => c[ch],
        GL_ONE_MINUS_CONSTANT_COLOR => 1.0 - c[ch],
        GL_CONSTANT_ALPHA => c[3],
        GL_ONE_MINUS_CONSTANT_ALPHA => 1.0 - c[3],
        GL_SRC_ALPHA_SATURATE => {
            if ch == 3 {
                1.0
            } else {
                s[3].min(1.0 - d[3])
            }
        }
        _ => 0.0,
    }
}

/// Blends source `s` (clamped to [0,1]) over destination `d`.
pub fn blend(b: &BlendState, s: [f32; 4], d: [f32; 4]) -> [f32; 4] {
    let mut out = [0.0; 4];
    for ch in 0..4 {
        let (sf, df) = if ch < 3 {
            (b.src_rgb, b.dst_rgb)
        } else {
            (b.src_alpha, b.dst_alpha)
        };
        let v = match b.equation {
            GL_MIN => s[ch].min(d[ch]),
            GL_MAX => s[ch].max(d[ch]),
            eq => {
                let a = s[ch] * factor(sf, ch, &s, &d, &b.color);
                let z = d[ch] * factor(df, ch, &s, &d, &b.color);
                match eq {
                    GL_FUNC_SUBTRACT => a - z,
                    GL_FUNC_REVERSE_SUBTRACT => z - a,
                    _ => a + z,
                }
            }
        };
        out[ch] = v.clamp(0.0, 1.0);
    }
    out
}

/// Blends `N` consecutive fragments: per lane the same bits as
/// `pack(blend(b, clamp01(src), unpack(dst)))`. `src` is channel-major (R, G, B, A lanes),
/// `dst` the RGBA8 words of the colour buffer.
#[inline(always)]
pub fn blend_lanes<const N: usize>(
    b: &BlendState,
    src: &[[f32; N]; 4],
    dst: &[u32; N],
) -> [u32; N] {
    let s = [
        clamp01(&src[0]),
        clamp01(&src[1]),
        clamp01(&src[2]),
        clamp01(&src[3]),
    ];
    let d = [
        unpack_lanes(dst, 0),
        unpack_lanes(dst, 8),
        unpack_lanes(dst, 16),
        unpack_lanes(dst, 24),
    ];
    let uniform = b.src_alpha == b.src_rgb && b.dst_alpha == b.dst_rgb;
    let v = match (uniform && b.equation == GL_FUNC_ADD, b.src_rgb, b.dst_rgb) {
        (true, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) => {
            add_lanes::<N, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA>(&s, &d)
        }
        (true, GL_ONE, GL_ONE) => add_lanes::<N, GL_ONE, GL_ONE>(&s, &d),
        (true, GL_ONE, GL_ONE_MINUS_SRC_ALPHA) => {
            add_lanes::<N, GL_ONE, GL_ONE_MINUS_SRC_ALPHA>(&s, &d)
        }
        (true, GL_DST_COLOR, GL_ZERO) => add_lanes::<N, GL_DST_COLOR, GL_ZERO>(&s, &d),
        (true, GL_ZERO, GL_SRC_COLOR) => add_lanes::<N, GL_ZERO, GL_SRC_COLOR>(&s, &d),
        _ => [
            channel_lanes(b, 0, &s, &d),
            channel_lanes(b, 1, &s, &d),
            channel_lanes(b, 2, &s, &d),
            channel_lanes(b, 3, &s, &d),
        ],
    };
    // `to_u8` clamps to [0,1] as `blend` does before `pack` (for NaN too: both give 0).
    let mut out = [0; N];
    for l in 0..N {
        out[l] = to_u8(v[0][l]) | to_u8(v[1][l]) << 8 | to_u8(v[2][l]) << 16 | to_u8(v[3][l]) << 24;
    }
    out
}

/// The source factor of the states `blend_unorm8_lanes` computes: Some(true) for FUNC_ADD
/// of (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), Some(false) for (ONE, ONE_MINUS_SRC_ALPHA), for RGB
/// and alpha alike; None for every other state.
pub fn unorm8_form(b: &BlendState) -> Option<bool> {
    let uniform = b.src_alpha == b.src_rgb && b.dst_alpha == b.dst_rgb;
    if !uniform || b.equation != GL_FUNC_ADD || b.dst_rgb != GL_ONE_MINUS_SRC_ALPHA {
        return None;
    }
    match b.src_rgb {
        GL_SRC_ALPHA => Some(true),
        GL_ONE => Some(false),
        _ => None,
    }
}

/// `blend_lanes(b, src as unorm8_f32 lanes, dst)` for the state `b` with
/// `unorm8_form(b) == Some(src_alpha)`, with `src` as RGBA8 words, in integer arithmetic.
#[inline(always)]
pub fn blend_unorm8_lanes<const N: usize>(
    src_alpha: bool,
    src: &[u32; N],
    dst: &[u32; N],
) -> [u32; N] {
    if src_alpha {
        unorm8_over::<N, true>(src, dst)
    } else {
        unorm8_over::<N, false>(src, dst)
    }
}

/// Per channel round((s * fs + d * (255 - a)) / 255), clamped to 255, where fs is the
/// source alpha a (`SA`) or 255: `(x + 1 + (x >> 8)) >> 8` is x / 255 for x up to 65152
/// (tested), and adding 127 first rounds, as no quotient is a tie.
#[inline(always)]
fn unorm8_over<const N: usize, const SA: bool>(src: &[u32; N], dst: &[u32; N]) -> [u32; N] {
    let mut out = [0; N];
    for l in 0..N {
        let a = src[l] >> 24;
        let fs = if SA { a } else { 255 };
        let fd = 255 - a;
        let mut o = 0;
        for sh in [0, 8, 16, 24] {
            let x = ((src[l] >> sh) & 0xff) * fs + ((dst[l] >> sh) & 0xff) * fd + 127;
            o |= div255(x.min(65152)) << sh;
        }
        out[l] = o;
    }
    out
}

/// x / 255 for x in 0..=65152.
#[inline(always)]
fn div255(x: u32) -> u32 {
    (x + 1 + (x >> 8)) >> 8
}

/// One fragment: `pack(blend(b, clamp01(src), unpack(dst)))`, through `blend_lanes`'s
/// cheaper form.
#[inline]
pub fn blend_packed(b: &BlendState, src: [f32; 4], dst: u32) -> u32 {
    blend_lanes(b, &[[src[0]], [src[1]], [src[2]], [src[3]]], &[dst])[0]
}

/// `f` applied lane by lane. (Named functions and closures called once: a closure called
/// several times may stay out of line and lose the caller's SIMD level.)
#[inline(always)]
fn map<const N: usize>(a: &[f32; N], f: impl Fn(f32) -> f32) -> [f32; N] {
    let mut out = [0.0; N];
    for l in 0..N {
        out[l] = f(a[l]);
    }
    out
}

/// `f` applied lane by lane to two arrays.
#[inline(always)]
fn zip<const N: usize>(a: &[f32; N], b: &[f32; N], f: impl Fn(f32, f32) -> f32) -> [f32; N] {
    let mut out = [0.0; N];
    for l in 0..N {
        out[l] = f(a[l], b[l]);
    }
    out
}

#[inline(always)]
fn clamp01<const N: usize>(c: &[f32; N]) -> [f32; N] {
    map(c, |v| v.clamp(0.0, 1.0))
}

#[inline(always)]
fn one_minus<const N: usize>(x: &[f32; N]) -> [f32; N] {
    map(x, |v| 1.0 - v)
}

/// The channel at bit `shift` of RGBA8 words as `unpack` gives it: the byte divided by 255
/// (`unorm8_f32`'s exact form of the quotient).
#[inline(always)]
fn unpack_lanes<const N: usize>(p: &[u32; N], shift: u32) -> [f32; N] {
    let mut out = [0.0; N];
    for l in 0..N {
        out[l] = unorm8_f32((p[l] >> shift) & 0xff);
    }
    out
}

/// `factor` for channel `ch` of every lane, with the `match` taken once.
#[inline(always)]
fn factor_lanes<const N: usize>(
    f: u32,
    ch: usize,
    s: &[[f32; N]; 4],
    d: &[[f32; N]; 4],
    c: &[f32; 4],
) -> [f32; N] {
    match f {
        GL_ZERO => [0.0; N],
        GL_ONE => [1.0; N],
        GL_SRC_COLOR => s[ch],
        GL_ONE_MINUS_SRC_COLOR => one_minus(&s[ch]),
        GL_DST_COLOR => d[ch],
        GL_ONE_MINUS_DST_COLOR => one_minus(&d[ch]),
        GL_SRC_ALPHA => s[3],
        GL_ONE_MINUS_SRC_ALPHA => one_minus(&s[3]),
        GL_DST_ALPHA => d[3],
        GL_ONE_MINUS_DST_ALPHA => one_minus(&d[3]),
        GL_CONSTANT_COLOR => [c[ch]; N],
        GL_ONE_MINUS_CONSTANT_COLOR => [1.0 - c[ch]; N],
        GL_CONSTANT_ALPHA => [c[3]; N],
        GL_ONE_MINUS_CONSTANT_ALPHA => [1.0 - c[3]; N],
        GL_SRC_ALPHA_SATURATE if ch == 3 => [1.0; N],
        GL_SRC_ALPHA_SATURATE => zip(&s[3], &d[3], |a, b| a.min(1.0 - b)),
        _ => [0.0; N],
    }
}

/// Channel `ch` of every lane blended as `blend` does it, before the final clamp.
#[inline(always)]
fn channel_lanes<const N: usize>(
    b: &BlendState,
    ch: usize,
    s: &[[f32; N]; 4],
    d: &[[f32; N]; 4],
) -> [f32; N] {
    let (sf, df) = if ch < 3 {
        (b.src_rgb, b.dst_rgb)
    } else {
        (b.src_alpha, b.dst_alpha)
    };
    match b.equation {
        GL_MIN => zip(&s[ch], &d[ch], f32::min),
        GL_MAX => zip(&s[ch], &d[ch], f32::max),
        eq => {
            let a = zip(&s[ch], &factor_lanes(sf, ch, s, d, &b.color), |v, f| v * f);
            let z = zip(&d[ch], &factor_lanes(df, ch, s, d, &b.color), |v, f| v * f);
            match eq {
                GL_FUNC_SUBTRACT => zip(&a, &z, |a, z| a - z),
                GL_FUNC_REVERSE_SUBTRACT => zip(&a, &z, |a, z| z - a),
                _ => zip(&a, &z, |a, z| a + z),
            }
        }
    }
}

/// FUNC_ADD with the factors `SF` and `DF` (neither a constant) for RGB and alpha: the
/// common cases, compiled with the factors known.
#[inline(always)]
fn add_lanes<const N: usize, const SF: u32, const DF: u32>(
    s: &[[f32; N]; 4],
    d: &[[f32; N]; 4],
) -> [[f32; N]; 4] {
    [
        add_channel::<N, SF, DF>(0, s, d),
        add_channel::<N, SF, DF>(1, s, d),
        add_channel::<N, SF, DF>(2, s, d),
        add_channel::<N, SF, DF>(3, s, d),
    ]
}

#[inline(always)]
fn add_channel<const N: usize, const SF: u32, const DF: u32>(
    ch: usize,
    s: &[[f32; N]; 4],
    d: &[[f32; N]; 4],
) -> [f32; N] {
    let c = &[0.0; 4];
    let a = zip(&s[ch], &factor_lanes(SF, ch, s, d, c), |v, f| v * f);
    let z = zip(&d[ch], &factor_lanes(DF, ch, s, d, c), |v, f| v * f);
    zip(&a, &z, |a, z| a + z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn div255_is_the_quotient() {
        for x in 0..=65152 {
            assert_eq!(div255(x), x / 255, "{x}");
        }
    }

    /// Every (source, source alpha, destination) byte triple: the red channel sees them
    /// all and alpha every (a, a, d); the channels share one formula.
    #[test]
    fn unorm8_blend_is_the_float_blend_for_every_byte() {
        for src_alpha in [true, false] {
            let f = if src_alpha { GL_SRC_ALPHA } else { GL_ONE };
            let b = st(f, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD);
            assert_eq!(unorm8_form(&b), Some(src_alpha));
            for a in 0..256u32 {
                for s in 0..256u32 {
                    let w = s | (255 - s) << 8 | (s ^ 0x5a) << 16 | a << 24;
                    let src = [w; 16];
                    let fl = [0, 8, 16, 24].map(|sh| [unorm8_f32((w >> sh) & 0xff); 16]);
                    for d0 in (0..256u32).step_by(16) {
                        let dst: [u32; 16] = std::array::from_fn(|k| {
                            let d = d0 + k as u32;
                            d | (255 - d) << 8 | ((d * 7) & 0xff) << 16 | d << 24
                        });
                        assert_eq!(
                            blend_unorm8_lanes(src_alpha, &src, &dst),
                            blend_lanes(&b, &fl, &dst),
                            "{src_alpha} s={s} a={a} d0={d0}"
                        );
                    }
                }
            }
        }
        let mut other = st(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD);
        other.src_alpha = GL_ONE;
        assert_eq!(unorm8_form(&other), None);
        assert_eq!(unorm8_form(&st(GL_ONE, GL_ONE, GL_FUNC_ADD)), None);
        assert_eq!(
            unorm8_form(&st(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_MAX)),
            None
        );
    }

    fn st(src: u32, dst: u32, eq: u32) -> BlendState {
        BlendState {
            src_rgb: src,
            dst_rgb: dst,
            src_alpha: src,
            dst_alpha: dst,
            equation: eq,
            color: [0.25, 0.5, 0.75, 0.125],
        }
    }

    const S: [f32; 4] = [0.5, 0.25, 1.0, 0.75];
    const D: [f32; 4] = [0.25, 0.5, 0.0, 0.5];

    fn close(a: [f32; 4], b: [f32; 4]) {
        for i in 0..4 {
            assert!((a[i] - b[i]).abs() < 1e-6, "{a:?} != {b:?}");
        }
    }

    #[test]
    fn every_source_factor_with_add() {
        let c = [0.25, 0.5, 0.75, 0.125];
        let cases: [(u32, [f32; 4]); 15] = [
            (GL_ZERO, [0.0; 4]),
            (GL_ONE, [1.0; 4]),
            (GL_SRC_COLOR, S),
            (GL_ONE_MINUS_SRC_COLOR, S.map(|v| 1.0 - v)),
            (GL_DST_COLOR, D),
            (GL_ONE_MINUS_DST_COLOR, D.map(|v| 1.0 - v)),
            (GL_SRC_ALPHA, [0.75; 4]),
            (GL_ONE_MINUS_SRC_ALPHA, [0.25; 4]),
            (GL_DST_ALPHA, [0.5; 4]),
            (GL_ONE_MINUS_DST_ALPHA, [0.5; 4]),
            (GL_CONSTANT_COLOR, c),
            (GL_ONE_MINUS_CONSTANT_COLOR, c.map(|v| 1.0 - v)),
            (GL_CONSTANT_ALPHA, [0.125; 4]),
            (GL_ONE_MINUS_CONSTANT_ALPHA, [0.875; 4]),
            (GL_SRC_ALPHA_SATURATE, [0.5, 0.5, 0.5, 1.0]),
        ];
        for (f, fac) in cases {
            // dst factor ZERO: result = S * factor.
            let want = [0, 1, 2, 3].map(|i| (S[i] * fac[i]).clamp(0.0, 1.0));
            close(blend(&st(f, GL_ZERO, GL_FUNC_ADD), S, D), want);
            // As a destination factor with src ZERO: result = D * factor.
            let want = [0, 1, 2, 3].map(|i| (D[i] * fac[i]).clamp(0.0, 1.0));
            close(blend(&st(GL_ZERO, f, GL_FUNC_ADD), S, D), want);
        }
    }

    #[test]
    fn equations() {
        let one = |eq| blend(&st(GL_ONE, GL_ONE, eq), S, D);
        close(one(GL_FUNC_ADD), [0.75, 0.75, 1.0, 1.0]);
        close(one(GL_FUNC_SUBTRACT), [0.25, 0.0, 1.0, 0.25]);
        close(one(GL_FUNC_REVERSE_SUBTRACT), [0.0, 0.25, 0.0, 0.0]);
        close(one(GL_MIN), [0.25, 0.25, 0.0, 0.5]);
        close(one(GL_MAX), [0.5, 0.5, 1.0, 0.75]);
        // Separate alpha factors.
        let b = BlendState {
            src_rgb: GL_SRC_ALPHA,
            dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
            src_alpha: GL_ONE,
            dst_alpha: GL_ZERO,
            ..st(GL_ONE, GL_ZERO, GL_FUNC_ADD)
        };
        close(blend(&b, S, D), [0.4375, 0.3125, 0.75, 0.75]);
    }
}
