//! Fog (spec 3.10): the fog factor f of equations 3.26-3.28 for a fragment's fog coordinate c,
//! clamped to [0, 1], and the blend C = f Cr + (1 - f) Cf of the R, G and B components (alpha is
//! untouched). Colour-index fog does not apply: softgl only has RGBA visuals.
//!
//! Where c comes from (the choice spec 3.10 leaves to the implementation, made like Mesa's, the
//! reference implementation, so that images match it):
//! - GL_FOG_COORDINATE_SOURCE = GL_FRAGMENT_DEPTH: c is |z_e|, the approximation of the eye
//!   distance the spec allows, computed per vertex (`primitive::transform`) and interpolated
//!   perspective-correctly per fragment (`raster::setup` and the line and point rasterizers),
//!   with f evaluated per fragment. |z_e| is affine in eye space, so for any primitive that does
//!   not cross the plane z_e = 0 (every perspective primitive after near-plane clipping) the
//!   interpolated value is the exact |z_e| of the fragment. The same is done for every
//!   GL_FOG_HINT: Mesa ignores the hint as well, and per-fragment is what GL_NICEST asks for.
//! - GL_FOG_COORDINATE: c is the interpolated fog coordinate (glFogCoord or the fog coordinate
//!   array). Like Mesa, softgl takes the absolute value of each vertex's fog coordinate before
//!   interpolation, so a negative coordinate fogs like its magnitude (the spec's formulas
//!   would give f = 1 for EXP, or more than 1, clamped, for LINEAR).
//! - Fragments of glBitmap and glDrawPixels take the current raster position's
//!   GL_CURRENT_RASTER_DISTANCE (spec 2.13, 3.6.4, 3.7): the true eye distance sqrt(x_e² + y_e² +
//!   z_e²) of the raster position, or its fog coordinate; again as |c|. (Mesa's llvmpipe uses
//!   c = 0 there instead, so these are checked against the spec's formula, not its images.)
//!
//! `factor` is the one definition of f; `apply_lanes` is the same arithmetic over lane arrays
//! for the fast kernels, giving bit-identical results.

use crate::enums::*;
use crate::render_state::FogState;

/// e^(-x) for x >= 0 in plain f32 lane arithmetic (no libm call, no branch, so that lane
/// loops vectorize at every SIMD level): 2^y with y = -x log2(e) split by round-to-nearest into
/// an integer k, set as the exponent bits, and f in [-0.5, 0.5], whose 2^f is a degree-6 Taylor
/// polynomial (error below 2e-7, far under an 8-bit level; relative error below 4e-6, from
/// rounding y). Results below 2^-126 are 0; a
/// NaN gives 0.
#[inline(always)]
pub fn exp_neg(x: f32) -> f32 {
    const ROUND: f32 = 12_582_912.0; // 1.5 * 2^23: adding it rounds to an integer
    #[allow(clippy::manual_clamp)] // clamp would keep NaN
    let y = (-x * std::f32::consts::LOG2_E).max(-127.0).min(0.0);
    let t = y + ROUND;
    let k = t.to_bits() as i32 - ROUND.to_bits() as i32; // in [-127, 0]
    let g = (y - (t - ROUND)) * std::f32::consts::LN_2;
    let p = 1.0
        + g * (1.0
            + g * (1.0 / 2.0
                + g * (1.0 / 6.0 + g * (1.0 / 24.0 + g * (1.0 / 120.0 + g * (1.0 / 720.0))))));
    f32::from_bits(((k + 127) as u32) << 23) * p
}

/// Equation 3.28, (e - c) / (e - s); e = s (undefined in the spec) gives 1, no fog.
#[inline(always)]
fn linear(fog: &FogState, c: f32) -> f32 {
    let span = fog.end - fog.start;
    if span == 0.0 {
        1.0
    } else {
        (fog.end - c) / span
    }
}

/// Equation 3.26, exp(-d c).
#[inline(always)]
fn exp(fog: &FogState, c: f32) -> f32 {
    exp_neg(fog.density * c)
}

/// Equation 3.27, exp(-(d c)^2).
#[inline(always)]
fn exp2(fog: &FogState, c: f32) -> f32 {
    let dc = fog.density * c;
    exp_neg(dc * dc)
}

/// Clamps f to [0, 1]; max/min rather than clamp: a NaN gives 0 (the fog colour), never a NaN
/// colour.
#[inline(always)]
fn clamp01(f: f32) -> f32 {
    #[allow(clippy::manual_clamp)]
    f.max(0.0).min(1.0)
}

/// The fog factor f (spec 3.10, equations 3.26-3.28) of fog coordinate `c` (taken as |c|),
/// clamped to [0, 1].
#[inline(always)]
pub fn factor(fog: &FogState, c: f32) -> f32 {
    let c = c.abs();
    clamp01(match fog.mode {
        GL_LINEAR => linear(fog, c),
        GL_EXP2 => exp2(fog, c),
        _ => exp(fog, c),
    })
}

/// Blends colour `c` with the fog colour by factor `f` (R, G and B only).
#[inline(always)]
pub fn blend(fog: &FogState, c: &mut [f32; 4], f: f32) {
    for (ci, fc) in c.iter_mut().zip(&fog.color).take(3) {
        *ci = f * *ci + (1.0 - f) * fc;
    }
}

/// Fogs colour `c` of a fragment with fog coordinate `coord`.
#[inline(always)]
pub fn apply(fog: &FogState, c: &mut [f32; 4], coord: f32) {
    blend(fog, c, factor(fog, coord));
}

/// Fogs `N` fragments at once: `rgb` holds the red, green and blue lanes, `coord` the fog
/// coordinates. The mode is chosen once, then every lane runs the same operations in the same
/// order as [`apply`] (bit-identical results), in loops without calls or branches per lane.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // lane loops index several arrays alike
pub fn apply_lanes<const N: usize>(fog: &FogState, rgb: &mut [[f32; N]; 3], coord: &[f32; N]) {
    // The state is read into locals first and every loop indexes plain arrays: written with
    // iterator chains over `fog`'s fields, the colour blend compiled to scalar code that
    // reloaded the fog colour after every store (a third of the fog workload's time).
    let (start, end, density) = (fog.start, fog.end, fog.density);
    let color = fog.color;
    let mut f = [0f32; N];
    for j in 0..N {
        f[j] = coord[j].abs();
    }
    match fog.mode {
        GL_LINEAR => {
            let span = end - start;
            if span == 0.0 {
                f = [1.0; N];
            } else {
                for j in 0..N {
                    f[j] = clamp01((end - f[j]) / span);
                }
            }
        }
        GL_EXP2 => {
            for j in 0..N {
                let dc = density * f[j];
                f[j] = clamp01(exp_neg(dc * dc));
            }
        }
        _ => {
            for j in 0..N {
                f[j] = clamp01(exp_neg(density * f[j]));
            }
        }
    }
    for ch in 0..3 {
        let fc = color[ch];
        let x = &mut rgb[ch];
        for j in 0..N {
            x[j] = f[j] * x[j] + (1.0 - f[j]) * fc;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(mode: u32) -> FogState {
        FogState {
            mode,
            density: 0.5,
            start: 1.0,
            end: 5.0,
            color: [0.0, 0.25, 1.0, 0.5],
        }
    }

    /// Equations 3.26-3.28 in f64, clamped.
    fn spec_factor(fog: &FogState, c: f64) -> f64 {
        let (d, s, e) = (fog.density as f64, fog.start as f64, fog.end as f64);
        let f = match fog.mode {
            GL_LINEAR => (e - c) / (e - s),
            GL_EXP2 => (-(d * c).powi(2)).exp(),
            _ => (-d * c).exp(),
        };
        f.clamp(0.0, 1.0)
    }

    #[test]
    fn factors_follow_the_spec_equations() {
        for mode in [GL_LINEAR, GL_EXP, GL_EXP2] {
            let fog = state(mode);
            for i in 0..=80 {
                let c = i as f64 * 0.1;
                let got = factor(&fog, c as f32) as f64;
                assert!(
                    (got - spec_factor(&fog, c)).abs() < 1e-6,
                    "mode {mode:#x} c {c}: {got}"
                );
            }
        }
    }

    #[test]
    fn exp_neg_is_accurate_over_the_range() {
        for i in 0..=20_000 {
            let x = (i as f32 * 0.005) as f64; // 0 .. 100
            let got = exp_neg(x as f32) as f64;
            let want = (-x).exp();
            assert!(
                (got - want).abs() <= (4e-6 * want).min(2e-7) + 1e-37,
                "exp(-{x}): {got} vs {want}"
            );
        }
        assert_eq!(exp_neg(0.0), 1.0);
        assert_eq!(exp_neg(200.0), 0.0);
        assert_eq!(exp_neg(f32::INFINITY), 0.0);
        assert_eq!(exp_neg(f32::NAN), 0.0);
    }

    #[test]
    fn linear_clamps_and_degenerate_range_means_no_fog() {
        let fog = state(GL_LINEAR);
        assert_eq!(factor(&fog, 0.0), 1.0);
        assert_eq!(factor(&fog, 9.0), 0.0);
        assert_eq!(factor(&fog, 3.0), 0.5);
        let same = FogState {
            start: 2.0,
            end: 2.0,
            ..fog
        };
        assert_eq!(factor(&same, 7.0), 1.0);
    }

    #[test]
    fn negative_coordinates_fog_like_their_magnitude() {
        for mode in [GL_LINEAR, GL_EXP, GL_EXP2] {
            let fog = state(mode);
            assert_eq!(factor(&fog, -2.5), factor(&fog, 2.5));
        }
    }

    #[test]
    fn nan_coordinate_gives_the_fog_colour() {
        for mode in [GL_LINEAR, GL_EXP, GL_EXP2] {
            let fog = state(mode);
            assert_eq!(factor(&fog, f32::NAN), 0.0);
            let mut c = [1.0; 4];
            apply(&fog, &mut c, f32::NAN);
            assert_eq!(c, [0.0, 0.25, 1.0, 1.0]);
        }
    }

    #[test]
    fn blend_keeps_alpha_and_mixes_rgb() {
        let fog = state(GL_LINEAR);
        let mut c = [1.0, 1.0, 0.0, 0.75];
        apply(&fog, &mut c, 3.0); // f = 0.5
        assert_eq!(c, [0.5, 0.625, 0.5, 0.75]);
    }

    #[test]
    fn lanes_equal_the_scalar_path_bit_for_bit() {
        for mode in [GL_LINEAR, GL_EXP, GL_EXP2] {
            let fog = state(mode);
            let coord: [f32; 8] = std::array::from_fn(|l| l as f32 * 0.77 - 1.3);
            let mut rgb: [[f32; 8]; 3] =
                std::array::from_fn(|ch| std::array::from_fn(|l| (l + ch) as f32 / 11.0));
            let before = rgb;
            apply_lanes(&fog, &mut rgb, &coord);
            for l in 0..8 {
                let mut c = [before[0][l], before[1][l], before[2][l], 1.0];
                apply(&fog, &mut c, coord[l]);
                for ch in 0..3 {
                    assert_eq!(c[ch].to_bits(), rgb[ch][l].to_bits());
                }
            }
        }
    }
}
