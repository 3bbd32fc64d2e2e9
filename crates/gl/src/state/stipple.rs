//! Polygon stipple transfer (spec 3.5.2, 6.1.6): glPolygonStipple unpacks a 32x32 bitmap from
//! client memory under the unpack modes, glGetPolygonStipple packs it under the pack modes,
//! both with the bitmap layout of `crate::pixel::Layout`.

use crate::enums::*;
use crate::pixel::{Layout, PixelDesc, PixelStoreModes};

fn layout(modes: &PixelStoreModes) -> Option<Layout> {
    let desc = PixelDesc::new(GL_COLOR_INDEX, GL_BITMAP).ok()?;
    Layout::new(modes, desc, 32, 32, 1, false)
}

/// The pattern rows (bit 31 = leftmost pixel) from client memory `data`, or None when `data`
/// is shorter than the layout needs.
pub fn unpack(modes: &PixelStoreModes, data: &[u8]) -> Option<[u32; 32]> {
    let lay = layout(modes)?;
    if data.len() < lay.size() {
        return None;
    }
    let mut rows = [0u32; 32];
    for (y, row) in rows.iter_mut().enumerate() {
        for x in 0..32 {
            let (byte, mask) = lay.bit(x, y, 0);
            if data[byte] & mask != 0 {
                *row |= 1 << (31 - x);
            }
        }
    }
    Some(rows)
}

/// Writes the pattern into `dest` (client memory as copied by the C ABI), leaving the bits the
/// pack modes skip untouched. None when `dest` is too short.
pub fn pack(modes: &PixelStoreModes, rows: &[u32; 32], dest: &mut [u8]) -> Option<()> {
    let lay = layout(modes)?;
    if dest.len() < lay.size() {
        return None;
    }
    for (y, row) in rows.iter().enumerate() {
        for x in 0..32 {
            let (byte, mask) = lay.bit(x, y, 0);
            if row >> (31 - x) & 1 != 0 {
                dest[byte] |= mask;
            } else {
                dest[byte] &= !mask;
            }
        }
    }
    Some(())
}
