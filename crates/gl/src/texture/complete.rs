//! Texture completeness (spec 3.8.10): which image arrays a texture object's filter reads,
//! or None when the texture is incomplete and "it is as if texture mapping were disabled
//! for that texture unit".
//!
//! Without a mipmap filter only the base level is read: it must exist with positive size
//! (and, for a cube map, be cube complete). A mipmap filter needs levels base..=q (q of
//! spec 3.8.8) with the same internal format and border and halving sizes, and
//! BASE_LEVEL <= MAX_LEVEL.

use super::format::{Dims, Kind};
use super::image::{TexImage, Texels};
use super::sample::is_mipmap_filter;
use super::TextureObject;
use std::sync::Arc;

fn dims_of(kind: Kind) -> usize {
    match kind.dims() {
        Dims::One => 1,
        Dims::Two => 2,
        Dims::Three => 3,
    }
}

/// The size without borders of `img` along each of the first `dims` dimensions.
fn inner(img: &TexImage, dims: usize) -> [usize; 3] {
    let full = [img.width, img.height, img.depth];
    std::array::from_fn(|d| {
        if d < dims {
            full[d].saturating_sub(2 * img.border)
        } else {
            1
        }
    })
}

/// Whether `img` can be read: it has texels and every dimension is positive.
fn usable(img: &TexImage, dims: usize) -> bool {
    !matches!(img.texels, Texels::None) && inner(img, dims).iter().all(|&s| s > 0)
}

/// The images sampling `obj` as a texture of `kind` reads: per face (6 for cube maps), the
/// levels from the base level on; None when the texture is incomplete for its filter.
pub fn levels(obj: &TextureObject, kind: Kind) -> Option<Vec<Vec<Arc<TexImage>>>> {
    let p = &obj.params;
    let dims = dims_of(kind);
    let nfaces = if kind == Kind::Cube { 6 } else { 1 };
    let base = usize::try_from(p.base_level).ok()?;
    let bases: Vec<&Arc<TexImage>> = (0..nfaces)
        .map(|f| obj.image_arc(f, base))
        .collect::<Option<_>>()?;
    let first = bases[0];
    if !usable(first, dims) {
        return None;
    }
    let size0 = inner(first, dims);
    if kind == Kind::Cube {
        let same = bases.iter().all(|b| {
            inner(b, dims) == size0
                && b.internal_format == first.internal_format
                && b.border == first.border
        });
        if !same || size0[0] != size0[1] {
            return None;
        }
    }
    if !is_mipmap_filter(p.min_filter) {
        return Some(bases.into_iter().map(|b| vec![b.clone()]).collect());
    }
    if p.base_level > p.max_level {
        return None;
    }
    // p - base = floor(log2) of the largest dimension (sizes need not be powers of two:
    // each level is floor(size / 2), at least 1); q = min(p, MAX_LEVEL).
    let largest = size0.iter().copied().max().unwrap_or(1).max(1);
    let p_rel = largest.ilog2() as usize;
    let q_rel = p_rel.min((p.max_level - p.base_level) as usize);
    let mut faces = Vec::with_capacity(nfaces);
    for (f, b) in bases.iter().enumerate() {
        let mut lv = Vec::with_capacity(q_rel + 1);
        lv.push((*b).clone());
        for l in 1..=q_rel {
            let img = obj.image_arc(f, base + l)?;
            let want = size0.map(|s| (s >> l).max(1));
            if img.internal_format != first.internal_format
                || img.border != first.border
                || inner(img, dims) != want
                || !usable(img, dims)
            {
                return None;
            }
            lv.push(img.clone());
        }
        faces.push(lv);
    }
    Some(faces)
}
