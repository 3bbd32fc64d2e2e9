//! SIMD level selection (run time) and dispatch. The only crate besides the C ABI that may use
//! `unsafe`. Owner: raster.
//!
//! Why: the rasterizer's kernels are written once as plain Rust over fixed-width lane arrays
//! and compiled several times, once per instruction-set level, by calling them through a
//! `#[target_feature]` trampoline (the kernel's `run` is `#[inline(always)]`, so it is
//! compiled with the trampoline's features and auto-vectorized for them). The level is
//! detected once at run time; `SOFTGL_SIMD=scalar|sse2|avx2|avx512` may force a lower one.
//!
//! Results never depend on the level: Rust does not contract `a * b + c` into an FMA, and the
//! kernels do the same lane-wise operations in the same order at every width, so every level
//! produces bit-identical pixels (the renderer's tests check this).

#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

mod fill;
mod gather;

pub use fill::fill_u32;
pub use gather::{gather, gather_word_pairs, gather_words, gathers_pairs};
use std::sync::OnceLock;

/// The instruction-set level kernels are compiled for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Level {
    Scalar,
    Sse2,
    Avx2,
    Avx512,
}

/// A kernel compiled once per level. Implementations must mark `run` `#[inline(always)]` (and
/// everything it calls in its hot loop), so that it is compiled into each level's trampoline.
pub trait Kernel {
    type Output;
    fn run(self) -> Self::Output;
}

impl Level {
    /// All levels, lowest first.
    pub const ALL: [Level; 4] = [Level::Scalar, Level::Sse2, Level::Avx2, Level::Avx512];

    /// The level used by default: the best this CPU supports, lowered by `SOFTGL_SIMD`.
    pub fn current() -> Level {
        static CURRENT: OnceLock<Level> = OnceLock::new();
        *CURRENT.get_or_init(|| {
            let best = Level::detect();
            match std::env::var("SOFTGL_SIMD")
                .ok()
                .and_then(|s| Level::from_name(&s))
            {
                Some(forced) => forced.min(best),
                None => best,
            }
        })
    }

    /// The best level this CPU supports.
    pub fn detect() -> Level {
        #[cfg(target_arch = "x86_64")]
        {
            if is_x86_feature_detected!("avx512f")
                && is_x86_feature_detected!("avx512bw")
                && is_x86_feature_detected!("avx512vl")
                && is_x86_feature_detected!("avx2")
                && is_x86_feature_detected!("fma")
            {
                return Level::Avx512;
            }
            if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
                return Level::Avx2;
            }
            Level::Sse2
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            Level::Scalar
        }
    }

    /// The levels this CPU can run (for tests comparing levels).
    pub fn available() -> Vec<Level> {
        let best = Level::detect();
        Level::ALL.into_iter().filter(|l| *l <= best).collect()
    }

    /// Parses a `SOFTGL_SIMD` value.
    pub fn from_name(s: &str) -> Option<Level> {
        match s.trim().to_ascii_lowercase().as_str() {
            "scalar" => Some(Level::Scalar),
            "sse2" => Some(Level::Sse2),
            "avx2" => Some(Level::Avx2),
            "avx512" => Some(Level::Avx512),
            _ => None,
        }
    }

    /// The name shown in GL_RENDERER.
    pub fn name(self) -> &'static str {
        match self {
            Level::Scalar => "scalar",
            Level::Sse2 => "sse2",
            Level::Avx2 => "avx2",
            Level::Avx512 => "avx512",
        }
    }

    /// Runs `k` compiled for this level. A level the CPU lacks runs at the best one it has
    /// below it, so this is safe for any value.
    #[inline]
    pub fn dispatch<K: Kernel>(self, k: K) -> K::Output {
        let level = self.min(Level::detect());
        match level {
            Level::Scalar => k.run(),
            #[cfg(target_arch = "x86_64")]
            Level::Sse2 => {
                // SAFETY: SSE2 is part of the x86_64 baseline.
                unsafe { run_sse2(k) }
            }
            #[cfg(target_arch = "x86_64")]
            Level::Avx2 => {
                // SAFETY: `level <= detect()`, and detect() returns Avx2 or higher only when
                // avx2 and fma were detected on this CPU.
                unsafe { run_avx2(k) }
            }
            #[cfg(target_arch = "x86_64")]
            Level::Avx512 => {
                // SAFETY: `level <= detect()`, and detect() returns Avx512 only when avx512f,
                // avx512bw, avx512vl, avx2 and fma were detected on this CPU.
                unsafe { run_avx512(k) }
            }
            #[cfg(not(target_arch = "x86_64"))]
            _ => k.run(),
        }
    }
}

/// Converts to i32 rounding toward zero, saturating at the i32 range (NaN gives the lower
/// bound). Unlike `as i32` it has no NaN/overflow
/// fix-up code, so loops of it vectorize to one conversion instruction per vector.
#[inline(always)]
pub fn f32_to_i32(x: f32) -> i32 {
    // f32::max/min return the non-NaN operand, so `c` is finite and within i32's range
    // (2147483520 is the largest f32 below 2^31).
    #[allow(clippy::manual_clamp)] // clamp would keep NaN
    let c = x.max(-2_147_483_520.0).min(2_147_483_520.0);
    // SAFETY: `c` is finite and in [-2^31, 2^31), which is what to_int_unchecked requires.
    unsafe { c.to_int_unchecked::<i32>() }
}

/// Converts to u32 rounding toward zero after clamping to [0, max] (NaN gives 0; `max` is
/// itself capped at the largest f32 below 2^31). Two compares and one conversion
/// instruction per vector.
#[inline(always)]
pub fn f32_to_u32_clamped(x: f32, max: f32) -> u32 {
    #[allow(clippy::manual_clamp)] // clamp would keep NaN
    let c = x.max(0.0).min(max.min(2_147_483_520.0));
    // SAFETY: f32::max returns the non-NaN operand, so `c` is finite and in [0, 2^31), which
    // is what to_int_unchecked requires (NaN `max` makes the inner min return 2147483520).
    unsafe { c.to_int_unchecked::<i32>() as u32 }
}

/// Runs `k` compiled for the current level.
#[inline]
pub fn dispatch<K: Kernel>(k: K) -> K::Output {
    Level::current().dispatch(k)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
unsafe fn run_sse2<K: Kernel>(k: K) -> K::Output {
    k.run()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn run_avx2<K: Kernel>(k: K) -> K::Output {
    k.run()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512bw,avx512vl,avx2,fma")]
unsafe fn run_avx512<K: Kernel>(k: K) -> K::Output {
    k.run()
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Sum<'a>(&'a [f32]);
    impl Kernel for Sum<'_> {
        type Output = f32;
        #[inline(always)]
        fn run(self) -> f32 {
            let mut acc = [0f32; 16];
            for c in self.0.chunks_exact(16) {
                for i in 0..16 {
                    acc[i] += c[i] * 0.5;
                }
            }
            acc.iter().sum()
        }
    }

    #[test]
    fn float_conversion_saturates() {
        assert_eq!(f32_to_i32(1.9), 1);
        assert_eq!(f32_to_i32(-1.9), -1);
        assert_eq!(f32_to_i32(1e20), 2_147_483_520);
        assert_eq!(f32_to_i32(-1e20), -2_147_483_520);
        assert_eq!(f32_to_i32(f32::NAN), -2_147_483_520);
    }

    #[test]
    fn clamped_unsigned_conversion() {
        assert_eq!(f32_to_u32_clamped(1.9, 10.0), 1);
        assert_eq!(f32_to_u32_clamped(-0.5, 10.0), 0);
        assert_eq!(f32_to_u32_clamped(f32::NAN, 10.0), 0);
        assert_eq!(f32_to_u32_clamped(11.5, 10.0), 10);
        assert_eq!(f32_to_u32_clamped(1e20, f32::NAN), 2_147_483_520);
        assert_eq!(f32_to_u32_clamped(1e20, f32::INFINITY), 2_147_483_520);
    }

    #[test]
    fn names_round_trip() {
        for l in Level::ALL {
            assert_eq!(Level::from_name(l.name()), Some(l));
        }
        assert_eq!(Level::from_name("bogus"), None);
    }

    #[test]
    fn every_level_gives_the_same_bits() {
        let data: Vec<f32> = (0..1024).map(|i| (i as f32).sin() * 1e3).collect();
        let want = Level::Scalar.dispatch(Sum(&data));
        for l in Level::available() {
            assert_eq!(l.dispatch(Sum(&data)).to_bits(), want.to_bits(), "{l:?}");
        }
        assert!(Level::available().contains(&Level::current()));
    }
}
