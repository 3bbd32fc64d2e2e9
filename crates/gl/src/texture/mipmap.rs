//! Automatic mipmap generation (GL_GENERATE_MIPMAP, spec 3.8.8 "Automatic Mipmap Generation"):
//! when the base level changes, the levels below it are recomputed by a 2x2(x2) box filter of
//! the level above, down to 1x1. Border texels take the border texels of the level above.

use super::format::{BaseFormat, Dims};
use super::image::TexImage;
use super::TextureObject;

impl TextureObject {
    /// Regenerates the levels after `base` of `face` from the image at `base`.
    pub(crate) fn generate_mipmaps(&mut self, face: usize, base: usize, dims: Dims) {
        let n = match dims {
            Dims::One => 1,
            Dims::Two => 2,
            Dims::Three => 3,
        };
        let mut level = base;
        while let Some(src) = self.image(face, level) {
            let b = src.border;
            let src_size = [src.width, src.height, src.depth];
            let inner: [usize; 3] = std::array::from_fn(|d| {
                if d < n {
                    src_size[d].saturating_sub(2 * b)
                } else {
                    1
                }
            });
            if inner.iter().all(|&s| s <= 1) {
                return;
            }
            let size: [usize; 3] = std::array::from_fn(|d| {
                if d < n {
                    (inner[d] / 2).max(1) + 2 * b
                } else {
                    1
                }
            });
            let Ok(mut dst) = TexImage::new(size, b, src.internal_format, src.base, false) else {
                return;
            };
            for k in 0..size[2] {
                for j in 0..size[1] {
                    for i in 0..size[0] {
                        let c = box_filter(src, [i, j, k], size, inner, n);
                        dst.store(i, j, k, c);
                    }
                }
            }
            level += 1;
            self.set_image(face, level, Some(dst));
        }
    }
}

/// The average of the texels of the level above that texel `at` of a level of `size` covers.
fn box_filter(
    src: &TexImage,
    at: [usize; 3],
    size: [usize; 3],
    inner: [usize; 3],
    n: usize,
) -> [f32; 4] {
    let b = src.border;
    let src_size = [src.width, src.height, src.depth];
    let taps: [Vec<usize>; 3] = std::array::from_fn(|d| {
        let s = at[d];
        if d >= n {
            vec![0]
        } else if s < b {
            vec![s]
        } else if s >= size[d] - b {
            vec![src_size[d] - 1]
        } else if inner[d] <= 1 {
            vec![s]
        } else {
            let x = 2 * (s - b) + b;
            vec![x, x + 1]
        }
    });
    let mut sum = [0.0f32; 4];
    let mut count = 0.0;
    for &k in &taps[2] {
        for &j in &taps[1] {
            for &i in &taps[0] {
                let c = slots_to_rgba(src.base, src.fetch(i, j, k));
                for (s, v) in sum.iter_mut().zip(c) {
                    *s += v;
                }
                count += 1.0;
            }
        }
    }
    sum.map(|s| s / count)
}

/// Table 6.1 slots (what `fetch` gives) back to RGBA such that `BaseFormat::select` stores the
/// same slots again; depth stays in the first component.
fn slots_to_rgba(base: BaseFormat, c: [f32; 4]) -> [f32; 4] {
    match base {
        BaseFormat::Luminance | BaseFormat::Intensity | BaseFormat::LuminanceAlpha => {
            [c[0], c[0], c[0], c[3]]
        }
        _ => c,
    }
}
