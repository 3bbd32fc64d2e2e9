//! Value conversions used by the setters (spec 2.1.2, table 2.9): integer colour components
//! map linearly so that the largest integer becomes 1.0 and the smallest -1.0; other integer
//! parameters are converted directly.

use crate::types::Params;

/// Table 2.9: a GL int colour component c becomes (2c + 1) / (2^32 - 1).
pub fn int_to_color(c: i32) -> f32 {
    ((2.0 * c as f64 + 1.0) / 4_294_967_295.0) as f32
}

/// The four values of `p` as a colour: integers are normalised (table 2.9), floats kept.
pub fn color_of(p: &Params) -> [f32; 4] {
    match *p {
        Params::I(v) => v.map(int_to_color),
        _ => p.as_f32(),
    }
}

/// The first value of `p` as f32 (no normalisation).
pub fn scalar_of(p: &Params) -> f32 {
    p.as_f32()[0]
}

/// The first value of `p` as an enum (floats are truncated, as glFogf(GL_FOG_MODE,
/// (float)GL_LINEAR) passes enums). Non-finite and negative values give an invalid enum.
pub fn enum_of(p: &Params) -> u32 {
    let v = p.as_f64()[0];
    if v.is_finite() && v >= 0.0 && v <= u32::MAX as f64 {
        v as u32
    } else {
        u32::MAX
    }
}

/// Clamps every component to [lo, hi] (NaN becomes lo).
pub fn clamp4(c: [f32; 4], lo: f32, hi: f32) -> [f32; 4] {
    c.map(|x| clamp1(x, lo, hi))
}

/// Clamps to [lo, hi]; NaN becomes lo.
pub fn clamp1(x: f32, lo: f32, hi: f32) -> f32 {
    if x.is_nan() {
        lo
    } else {
        x.clamp(lo, hi)
    }
}

/// f64 `clamp1`.
pub fn clamp1d(x: f64, lo: f64, hi: f64) -> f64 {
    if x.is_nan() {
        lo
    } else {
        x.clamp(lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn int_colours_map_to_unit_range() {
        assert_eq!(int_to_color(i32::MAX), 1.0);
        assert_eq!(int_to_color(i32::MIN), -1.0);
        assert!(int_to_color(0).abs() < 1e-9);
        assert_eq!(
            color_of(&Params::F([0.5, 2.0, -1.0, 0.0])),
            [0.5, 2.0, -1.0, 0.0]
        );
        assert_eq!(enum_of(&Params::F([9729.0, 0.0, 0.0, 0.0])), 9729);
        assert_eq!(enum_of(&Params::F([-1.0, 0.0, 0.0, 0.0])), u32::MAX);
        assert_eq!(clamp1(f32::NAN, 0.0, 1.0), 0.0);
    }
}
