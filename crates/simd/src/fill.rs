//! Filling a buffer of words with one value: the deferred glClear of a tile
//! (`gl::framebuffer::Tile`, 16 KiB per buffer) written when the tile is first drawn into.
//!
//! Why: that fill writes memory the frame before last left (a frame's tiles do not fit in a
//! core's cache), so it is bound by the cache misses of its stores. On x86-64 the string
//! store `rep stosd` writes whole cache lines without first reading them (the "fast strings"
//! of ERMS/FSRM processors), which measured 12-18% faster than a loop of vector stores for
//! 16 KiB tiles missing the L2 cache. The values written are the same either way.

/// Below this many words a plain loop is used (the string store's start-up costs more).
const STRING_MIN: usize = 256;

/// Sets every word of `dst` to `v`.
#[inline]
pub fn fill_u32(dst: &mut [u32], v: u32) {
    #[cfg(target_arch = "x86_64")]
    if dst.len() >= STRING_MIN {
        let mut ptr = dst.as_mut_ptr();
        let mut n = dst.len();
        // SAFETY: `rep stosd` writes `n` = dst.len() words at `ptr` = dst's start, upwards
        // (the direction flag is clear at every Rust function boundary, as the ABI
        // requires); `dst` is a unique borrow of exactly those words. It clobbers only rdi
        // and rcx (declared as in-out operands) and memory (not `nomem`).
        unsafe {
            std::arch::asm!(
                "rep stosd",
                inout("rdi") ptr,
                inout("rcx") n,
                in("eax") v,
                options(nostack, preserves_flags),
            );
        }
        let _ = (ptr, n);
        return;
    }
    dst.fill(v);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fills_every_word_and_nothing_else() {
        for len in [0, 1, 7, STRING_MIN - 1, STRING_MIN, 4096, 4099] {
            let mut buf = vec![5u32; len + 2];
            fill_u32(&mut buf[1..len + 1], 0x00ff_ffff);
            assert_eq!(buf[0], 5, "{len}");
            assert_eq!(buf[len + 1], 5, "{len}");
            assert!(buf[1..len + 1].iter().all(|&w| w == 0x00ff_ffff), "{len}");
        }
    }
}
