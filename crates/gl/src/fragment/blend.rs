//! Blending (spec 4.1.7): source and destination factors for RGB and alpha separately
//! (GL 1.4 BlendFuncSeparate, all factors incl. CONSTANT_* and SRC_ALPHA_SATURATE) and the
//! equations FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN, MAX (MIN and MAX ignore
//! the factors). Colours are in [0,1]; the result is clamped to [0,1].

use super::{pack, unpack};
use crate::enums::*;
use crate::raster::BlendState;

#[cfg(test)]
#[path = "lanes_tests.rs"]
mod lanes_tests;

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
/// `pack(blend(b, clamp01(src), unpack(dst)))`. `src` is channel-major (R, G, B, A lanes).
#[inline(always)]
pub fn blend_lanes<const N: usize>(
    b: &BlendState,
    src: &[[f32; N]; 4],
    dst: &[u32; N],
) -> [u32; N] {
    std::array::from_fn(|l| {
        let s = [0, 1, 2, 3].map(|ch| src[ch][l].clamp(0.0, 1.0));
        pack(blend(b, s, unpack(dst[l])))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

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
