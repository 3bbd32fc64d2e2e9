//! Lane-wise loads at computed indices (texture fetches) without a bounds-check branch per
//! lane: each index is clamped to the slice first, so the loads are always in bounds and the
//! loop is branch-free, which lets the compiler vectorize it (gather instructions where the
//! level has them) and the lane arithmetic around it.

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gathers_and_clamps() {
        let v = [10u32, 11, 12, 13];
        assert_eq!(gather(&v, &[3, 0, 2, 9]), [13, 10, 12, 13]);
        assert_eq!(gather::<u32, 2>(&[], &[0, 5]), [0, 0]);
    }
}
