//! Depth-stencil texture images (EXT_packed_depth_stencil), which Mesa accepts in every GL
//! version without advertising the extension, and which piglit's texture tests use with a GL
//! 1.4+ context (teximage-errors, sized-texture-format-channels): the internal formats
//! DEPTH_STENCIL and DEPTH24_STENCIL8 (base format DEPTH_COMPONENT, with 8 stencil bits kept
//! per texel) and client data of format DEPTH_STENCIL and type UNSIGNED_INT_24_8 (depth in the
//! high 24 bits of a 32-bit element, stencil in the low 8).
//!
//! The client layout of DEPTH_STENCIL / UNSIGNED_INT_24_8 is that of DEPTH_COMPONENT /
//! UNSIGNED_INT (one 4-byte element per group, so alignment and SWAP_BYTES apply alike), which
//! is what [`layout_desc`] gives the pixel store code.
//! Texturing reads the depth only (the extension's section 3.8.4 addition). These formats are
//! pixel data the pixel store code lays out, so they live with it, below `texture`.

use super::format::PixelDesc;
use super::store::Layout;
use crate::enums::*;
use crate::error::{GlError, GlResult};

// GL_DEPTH_STENCIL (format and base internal format) is in `crate::enums`.
/// GL_UNSIGNED_INT_24_8 (type).
pub const GL_UNSIGNED_INT_24_8: u32 = 0x84FA;
/// GL_DEPTH24_STENCIL8 (sized internal format).
pub const GL_DEPTH24_STENCIL8: u32 = 0x88F0;

/// Whether images of `internalformat` keep stencil indices (GL_TEXTURE_STENCIL_SIZE 8).
pub fn has_stencil(internalformat: i32) -> bool {
    matches!(
        internalformat as u32,
        GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8
    )
}

/// The pixel description whose memory layout DEPTH_STENCIL / UNSIGNED_INT_24_8 data has, if
/// `format`/`ty` name it; Err(INVALID_ENUM) for format DEPTH_STENCIL with another type (as
/// Mesa), None for every other format.
pub fn layout_desc(format: u32, ty: u32) -> Option<GlResult<PixelDesc>> {
    if format != GL_DEPTH_STENCIL {
        return None;
    }
    if ty != GL_UNSIGNED_INT_24_8 {
        return Some(Err(GlError::InvalidEnum));
    }
    Some(PixelDesc::new(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT))
}

/// The largest 24-bit depth value.
const DEPTH_MAX: f64 = 16_777_215.0;

/// Reads the w*h*d packed elements `lay` lays out in `data`: depths in [0, 1] and stencil
/// indices. None when `data` is shorter than the layout.
pub fn unpack(lay: &Layout, data: &[u8]) -> Option<(Vec<f32>, Vec<f64>)> {
    if lay.size() > data.len() {
        return None;
    }
    let n = lay.w * lay.h * lay.d;
    let (mut depth, mut stencil) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for z in 0..lay.d {
        for y in 0..lay.h {
            for x in 0..lay.w {
                let off = lay.group_offset(x, y, z);
                let bytes: [u8; 4] = data.get(off..off + 4)?.try_into().ok()?;
                let mut v = u32::from_ne_bytes(bytes);
                if lay.swap_bytes {
                    v = v.swap_bytes();
                }
                depth.push(((v >> 8) as f64 / DEPTH_MAX) as f32);
                stencil.push((v & 0xFF) as f64);
            }
        }
    }
    Some((depth, stencil))
}

/// Writes depths (clamped to [0, 1]) and stencil indices (their low 8 bits) as packed
/// elements at the places `lay` lays out in `dest` (places outside `dest` are skipped).
pub fn pack(lay: &Layout, dest: &mut [u8], depth: &[f32], stencil: &[u8]) {
    let mut g = 0;
    for z in 0..lay.d {
        for y in 0..lay.h {
            for x in 0..lay.w {
                let d = depth.get(g).copied().unwrap_or(0.0).clamp(0.0, 1.0);
                let s = stencil.get(g).copied().unwrap_or(0);
                g += 1;
                let mut v = ((d as f64 * DEPTH_MAX).round() as u32) << 8 | s as u32;
                if lay.swap_bytes {
                    v = v.swap_bytes();
                }
                let off = lay.group_offset(x, y, z);
                if let Some(t) = dest.get_mut(off..off + 4) {
                    t.copy_from_slice(&v.to_ne_bytes());
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pixel::PixelStoreModes;

    fn layout(modes: &PixelStoreModes, w: i32, h: i32) -> Layout {
        let desc = layout_desc(GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8)
            .unwrap()
            .unwrap();
        Layout::new(modes, desc, w, h, 1, false).unwrap()
    }

    #[test]
    fn packed_elements_split_into_depth_and_stencil_and_back() {
        let modes = PixelStoreModes::default();
        let lay = layout(&modes, 3, 1);
        let raw = [0x400000BBu32, 0xFFFFFF00, 0x00000007];
        let data: Vec<u8> = raw.iter().flat_map(|v| v.to_ne_bytes()).collect();
        let (d, s) = unpack(&lay, &data).unwrap();
        assert_eq!(d, vec![(0x400000 as f64 / DEPTH_MAX) as f32, 1.0, 0.0]);
        assert_eq!(s, vec![187.0, 0.0, 7.0]);
        let mut out = vec![0u8; 12];
        pack(&lay, &mut out, &d, &[187, 0, 7]);
        assert_eq!(out, data);
        // Short data is refused.
        assert_eq!(unpack(&lay, &data[..8]), None);
    }

    #[test]
    fn swap_bytes_applies_to_the_whole_element() {
        let modes = PixelStoreModes {
            swap_bytes: true,
            ..Default::default()
        };
        let lay = layout(&modes, 1, 1);
        let (d, s) = unpack(&lay, &0x400000BBu32.swap_bytes().to_ne_bytes()).unwrap();
        assert_eq!(s, vec![187.0]);
        assert!((d[0] - 0.25).abs() < 1e-6);
    }

    #[test]
    fn only_unsigned_int_24_8_goes_with_depth_stencil() {
        assert_eq!(
            layout_desc(GL_DEPTH_STENCIL, GL_UNSIGNED_BYTE),
            Some(Err(GlError::InvalidEnum))
        );
        assert!(layout_desc(GL_DEPTH_COMPONENT, GL_FLOAT).is_none());
        assert!(has_stencil(GL_DEPTH24_STENCIL8 as i32));
        assert!(has_stencil(GL_DEPTH_STENCIL as i32));
        assert!(!has_stencil(GL_DEPTH_COMPONENT24 as i32));
    }
}
