//! Reused buffers for the client memory that commands carry (pixel images, vertex arrays,
//! indices: spec 2.8, 3.6). Commands own their data (`gl::Bytes`, `gl::Shared<u32>`, so they
//! can be stored in display lists, traced and sent to a server), so the C ABI copies client
//! memory into a new shared buffer per call. A program that draws the same arrays or uploads
//! an image of the same size every frame would then allocate and free megabytes per call, and
//! the page faults of fresh memory cost more than the copy (bench `drawpixels` ran at a fifth
//! of its rate, `lit_drawelements` and `drawarrays` 20-30% slower). So each context keeps the
//! last few buffers: one of the right length that nothing else holds any more (the command that
//! carried it has run, and no display list or trace kept it: `Arc::get_mut`) is filled again.
//! A buffer still held is never written.

use std::sync::Arc;

use gl::GlError;

/// Buffers kept per pool.
const KEEP: usize = 8;
/// Largest buffer kept, in bytes.
const KEEP_MAX_BYTES: usize = 64 << 20;

/// A context's reusable buffers of `T`.
#[derive(Debug)]
pub struct Scratch<T> {
    bufs: Vec<Arc<[T]>>,
}

impl<T> Default for Scratch<T> {
    fn default() -> Self {
        Scratch { bufs: Vec::new() }
    }
}

impl<T: Copy + Default> Scratch<T> {
    /// A buffer of `len` elements written by `fill` (which sets every element): a kept one
    /// when one is free, else a new one (GL_OUT_OF_MEMORY when it cannot be allocated).
    pub fn fill(&mut self, len: usize, fill: impl FnOnce(&mut [T])) -> Result<Arc<[T]>, GlError> {
        if let Some(i) = self
            .bufs
            .iter_mut()
            .position(|b| b.len() == len && Arc::get_mut(b).is_some())
        {
            let mut b = self.bufs.remove(i);
            if let Some(s) = Arc::get_mut(&mut b) {
                fill(s);
            }
            self.bufs.push(b.clone());
            return Ok(b);
        }
        let mut v = Vec::new();
        v.try_reserve_exact(len).map_err(|_| GlError::OutOfMemory)?;
        v.resize(len, T::default());
        fill(&mut v);
        let b: Arc<[T]> = v.into();
        if len > 0 && len * std::mem::size_of::<T>() <= KEEP_MAX_BYTES {
            if self.bufs.len() == KEEP {
                self.bufs.remove(0);
            }
            self.bufs.push(b.clone());
        }
        Ok(b)
    }

    /// A buffer holding a copy of `src`.
    pub fn copy(&mut self, src: &[T]) -> Result<Arc<[T]>, GlError> {
        self.fill(src.len(), |d| d.copy_from_slice(src))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_free_buffer_is_reused_and_a_held_one_never_written() {
        let mut s = Scratch::<u8>::default();
        let a = s.copy(&[1, 2, 3]).unwrap();
        let p = Arc::as_ptr(&a);
        drop(a);
        let b = s.copy(&[4, 5, 6]).unwrap();
        assert_eq!(
            Arc::as_ptr(&b),
            p,
            "the free buffer of the same length is reused"
        );
        assert_eq!(&b[..], &[4, 5, 6]);
        // `b` is still held (as by a display list): the next copy gets another buffer.
        let c = s.copy(&[7, 8, 9]).unwrap();
        assert_ne!(Arc::as_ptr(&c), p);
        assert_eq!(&b[..], &[4, 5, 6]);
        assert_eq!(&c[..], &[7, 8, 9]);
        // Another length: a new buffer.
        let d = s.copy(&[1]).unwrap();
        assert_eq!(&d[..], &[1]);
    }

    #[test]
    fn at_most_keep_buffers_are_kept() {
        let mut s = Scratch::<u32>::default();
        for n in 1..=3 * KEEP {
            let v: Vec<u32> = (0..n as u32).collect();
            assert_eq!(&s.copy(&v).unwrap()[..], &v[..]);
        }
        assert_eq!(s.bufs.len(), KEEP);
        assert!(s.copy(&[]).unwrap().is_empty());
        assert_eq!(s.bufs.len(), KEEP, "empty buffers are not kept");
    }
}
