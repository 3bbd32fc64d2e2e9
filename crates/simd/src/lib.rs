//! SIMD level selection (run time) and dispatch. The only crate besides the C ABI that may use
//! `unsafe`. Owner: raster.

/// The instruction-set level kernels are compiled for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Level {
    Scalar,
    Sse2,
    Avx2,
    Avx512,
}
