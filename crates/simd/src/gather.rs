//! Lane-wise loads at computed indices (texture fetches) without a bounds-check branch per
//! lane: each index is clamped to the slice first, so the loads are always in bounds and the
//! loop is branch-free, which lets the compiler vectorize it (gather instructions where the
//! level has them) and the lane arithmetic around it. `gather_words` uses the AVX2 and
//! AVX-512 gather instructions explicitly (compilers often load lane by lane at AVX2); every
//! level loads the same elements, so results never depend on the level.

use crate::Level;

/// `v[idx[k]]` for every lane k, with indices past the end reading the last element (an
/// empty slice gives zeros). Callers pass indices inside the slice; the clamp only makes
/// the unchecked loads sound.
#[inline(always)]
pub fn gather<T: Copy + Default, const N: usize>(v: &[T], idx: &[u32; N]) -> [T; N] {
    let mut out = [T::default(); N];
    let Some(last) = v.len().checked_sub(1) else {
        return out;
    };
    for k in 0..N {
        let i = (idx[k] as usize).min(last);
        // SAFETY: i <= last = v.len() - 1, so i is in bounds.
        out[k] = unsafe { *v.get_unchecked(i) };
    }
    out
}

/// `gather` of 4-byte elements (RGBA8 texels) read as little-endian words, with the gather
/// instructions of `level` where this CPU has them (N a multiple of 8 for AVX2, of 16 for
/// AVX-512; other N and lower levels load lane by lane).
#[inline(always)]
pub fn gather_words<const N: usize>(level: Level, v: &[[u8; 4]], idx: &[u32; N]) -> [u32; N] {
    #[cfg(target_arch = "x86_64")]
    if !v.is_empty() && v.len() <= i32::MAX as usize {
        if level >= Level::Avx512
            && N.is_multiple_of(16)
            && std::arch::is_x86_feature_detected!("avx512f")
        {
            // SAFETY: avx512f was detected on this CPU; v is non-empty and its last index fits i32.
            return unsafe { gather_words_avx512(v, idx) };
        }
        if level >= Level::Avx2
            && N.is_multiple_of(8)
            && std::arch::is_x86_feature_detected!("avx2")
        {
            // SAFETY: avx2 was detected on this CPU; v is non-empty and its last index fits i32.
            return unsafe { gather_words_avx2(v, idx) };
        }
    }
    gather(v, idx).map(u32::from_le_bytes)
}

/// A `gather_words` by LANES-lane gathers of one instruction set: its target feature, the
/// broadcast, load, unsigned minimum and store, and its gather of the 4-byte
/// elements at the indices `$i` from `$base` (scale 4). Callers ensure the feature is
/// present, `v` is non-empty and `v.len() - 1` fits an i32; N is a multiple of LANES.
macro_rules! gather_words_by {
    ($(#[$doc:meta])* $name:ident, $feature:literal, $lanes:literal,
     $set1:ident, $load:ident, $min:ident, $store:ident, |$i:ident, $base:ident| $gather:expr) => {
        $(#[$doc])*
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = $feature)]
        unsafe fn $name<const N: usize>(v: &[[u8; 4]], idx: &[u32; N]) -> [u32; N] {
            use std::arch::x86_64::*;
            let mut out = [0u32; N];
            let last = $set1((v.len() - 1) as i32);
            let $base = v.as_ptr() as *const i32;
            for c in 0..N / $lanes {
                // SAFETY: lanes LANES * c to LANES * (c + 1) lie inside idx and out (N is a
                // multiple of LANES).
                // Each index is clamped (unsigned) to v.len() - 1 <= i32::MAX, so it is a
                // non-negative i32 and the gather reads the 4 bytes of element i of v: in
                // bounds. Reads need no alignment.
                unsafe {
                    let i = $load(idx.as_ptr().add($lanes * c) as *const _);
                    let $i = $min(i, last);
                    let w = $gather;
                    $store(out.as_mut_ptr().add($lanes * c) as *mut _, w);
                }
            }
            out
        }
    };
}

gather_words_by!(
    /// `gather_words` by 8-lane AVX2 gathers.
    gather_words_avx2, "avx2", 8, _mm256_set1_epi32, _mm256_loadu_si256,
    _mm256_min_epu32, _mm256_storeu_si256, |i, base| _mm256_i32gather_epi32::<4>(base, i)
);

gather_words_by!(
    /// `gather_words` by 16-lane AVX-512 gathers.
    gather_words_avx512, "avx512f", 16, _mm512_set1_epi32, _mm512_loadu_si512,
    _mm512_min_epu32, _mm512_storeu_si512, |i, base| _mm512_i32gather_epi32::<4>(i, base)
);

/// Whether `gather_word_pairs` at `level` reads pairs with one gather element each (else it
/// is two `gather_words`, and callers need not bother finding out whether pairs apply).
#[inline(always)]
pub fn gathers_pairs(level: Level) -> bool {
    cfg!(target_arch = "x86_64") && level >= Level::Avx512
}

/// `(gather_words(level, v, idx), gather_words(level, v, idx + 1))`: each lane's element
/// and the one after it (a bilinear filter's two texels of a row). At AVX-512, when every
/// idx + 1 is inside `v`, each pair is read by one 8-byte gather element, half the elements
/// of two word gathers; otherwise (and at other levels) it is the two word gathers.
#[inline(always)]
pub fn gather_word_pairs<const N: usize>(
    level: Level,
    v: &[[u8; 4]],
    idx: &[u32; N],
) -> ([u32; N], [u32; N]) {
    #[cfg(target_arch = "x86_64")]
    if v.len() >= 2
        && v.len() <= i32::MAX as usize
        && level >= Level::Avx512
        && N.is_multiple_of(16)
        && std::arch::is_x86_feature_detected!("avx512f")
    {
        // SAFETY: avx512f was detected on this CPU; v holds at least 2 elements and its last
        // index fits i32.
        if let Some(pairs) = unsafe { gather_word_pairs_avx512(v, idx) } {
            return pairs;
        }
    }
    let mut next = [0u32; N];
    for k in 0..N {
        next[k] = idx[k].wrapping_add(1);
    }
    (gather_words(level, v, idx), gather_words(level, v, &next))
}

/// `gather_word_pairs` by AVX-512 64-bit gathers, None unless every idx + 1 is below
/// v.len(). Callers ensure avx512f is present, v.len() is at least 2 and fits an i32; N is
/// a multiple of 16.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn gather_word_pairs_avx512<const N: usize>(
    v: &[[u8; 4]],
    idx: &[u32; N],
) -> Option<([u32; N], [u32; N])> {
    use std::arch::x86_64::*;
    // Every index must be at most v.len() - 2, so that the 8 bytes read are inside v.
    let limit = _mm512_set1_epi32((v.len() - 2) as i32);
    let mut over = 0u16;
    for c in 0..N / 16 {
        // SAFETY: lanes 16c..16c + 16 lie inside idx (16c + 16 <= N).
        unsafe {
            let i = _mm512_loadu_si512(idx.as_ptr().add(16 * c) as *const _);
            over |= _mm512_cmpgt_epu32_mask(i, limit);
        }
    }
    if over != 0 {
        return None;
    }
    let (mut lo, mut hi) = ([0u32; N], [0u32; N]);
    let base = v.as_ptr() as *const i64;
    for c in 0..N / 8 {
        // SAFETY: lanes 8c..8c + 8 lie inside idx, lo and hi (8c + 8 <= N). Each index i is
        // at most v.len() - 2 <= i32::MAX (checked above), so the gather element at byte
        // 4 * i reads elements i and i + 1 of v: in bounds. Reads need no alignment.
        unsafe {
            let i = _mm256_loadu_si256(idx.as_ptr().add(8 * c) as *const __m256i);
            let q = _mm512_i32gather_epi64::<4>(i, base);
            let (a, b) = (
                _mm512_cvtepi64_epi32(q),
                _mm512_cvtepi64_epi32(_mm512_srli_epi64::<32>(q)),
            );
            _mm256_storeu_si256(lo.as_mut_ptr().add(8 * c) as *mut __m256i, a);
            _mm256_storeu_si256(hi.as_mut_ptr().add(8 * c) as *mut __m256i, b);
        }
    }
    Some((lo, hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn word_gathers_agree_at_every_level() {
        let v: Vec<[u8; 4]> = (0..100u32)
            .map(|i| (i * 0x0101_0107).to_le_bytes())
            .collect();
        let idx: [u32; 16] =
            std::array::from_fn(|k| (k as u32 * 13) % 130 + (k == 3) as u32 * u32::MAX / 2);
        let want: [u32; 16] =
            std::array::from_fn(|k| u32::from_le_bytes(v[(idx[k] as usize).min(99)]));
        for level in Level::ALL {
            assert_eq!(gather_words(level, &v, &idx), want, "{level:?}");
            let eight: [u32; 8] = std::array::from_fn(|k| idx[k]);
            assert_eq!(gather_words(level, &v, &eight)[..], want[..8], "{level:?}");
            assert_eq!(gather_words::<16>(level, &[], &idx), [0; 16], "{level:?}");
        }
    }

    #[test]
    fn pair_gathers_are_two_word_gathers_at_every_level() {
        let v: Vec<[u8; 4]> = (0..100u32)
            .map(|i| (i * 0x0103_0507).to_le_bytes())
            .collect();
        // Inside (the paired form at AVX-512), then with the last index and past the end.
        let inside: [u32; 16] = std::array::from_fn(|k| (k as u32 * 13) % 99);
        let mut edge = inside;
        edge[5] = 99;
        let mut past = inside;
        past[9] = u32::MAX;
        for idx in [inside, edge, past] {
            let next: [u32; 16] = std::array::from_fn(|k| idx[k].wrapping_add(1));
            for level in Level::ALL {
                let want = (
                    gather_words(Level::Scalar, &v, &idx),
                    gather_words(Level::Scalar, &v, &next),
                );
                assert_eq!(gather_word_pairs(level, &v, &idx), want, "{level:?}");
                let one = u32::from_le_bytes(v[0]);
                assert_eq!(
                    gather_word_pairs(level, &v[..1], &idx),
                    ([one; 16], [one; 16]),
                    "{level:?}"
                );
                let eight: [u32; 8] = std::array::from_fn(|k| idx[k]);
                assert_eq!(
                    gather_word_pairs(level, &v, &eight).1[..],
                    want.1[..8],
                    "{level:?}"
                );
            }
        }
    }

    #[test]
    fn gathers_and_clamps() {
        let v = [10u32, 11, 12, 13];
        assert_eq!(gather(&v, &[3, 0, 2, 9]), [13, 10, 12, 13]);
        assert_eq!(gather::<u32, 2>(&[], &[0, 5]), [0, 0]);
    }
}
