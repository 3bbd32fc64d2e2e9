//! Unpacking pixel rectangles from client memory (spec 3.6.4): elements are read per the
//! layout (swap bytes, bitmaps' bit order), converted to floating point (table 2.9; packed
//! types c/(2^N-1)), luminance expanded to RGB and groups expanded to RGBA. Indices stay
//! numbers. Pixel transfer (3.6.5) is applied afterwards by the caller.

use super::format::{GroupKind, PixelType, LUM};
use super::store::Layout;

/// Unpacked groups, in row order (x fastest, then y, then z).
#[derive(Clone, Debug, PartialEq)]
pub enum Groups {
    /// RGBA components, before pixel transfer.
    Color(Vec<[f32; 4]>),
    /// Depth components in [0,1] (floats may lie outside), before pixel transfer.
    Depth(Vec<f32>),
    /// Colour or stencil indices (integer or, from FLOAT data, fractional).
    Index(Vec<f64>),
}

impl Groups {
    pub fn len(&self) -> usize {
        match self {
            Groups::Color(v) => v.len(),
            Groups::Depth(v) => v.len(),
            Groups::Index(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Reads an element of `size` bytes at `off` in the client's (native) byte order, reversed
/// when SWAP_BYTES is set (table 3.7). Bytes beyond `data` read as zero.
pub(crate) fn read_raw(data: &[u8], off: usize, size: usize, swap: bool) -> u32 {
    let mut b = [0u8; 4];
    for (i, byte) in b.iter_mut().enumerate().take(size) {
        *byte = data.get(off + i).copied().unwrap_or(0);
    }
    if swap {
        b[..size].reverse();
    }
    match size {
        1 => b[0] as u32,
        2 => u16::from_ne_bytes([b[0], b[1]]) as u32,
        _ => u32::from_ne_bytes(b),
    }
}

/// Table 2.9: an element of a non-packed type as a float component.
fn to_component(ty: PixelType, raw: u32) -> f32 {
    match ty {
        PixelType::U8 => raw as f32 / 255.0,
        PixelType::I8 => (2.0 * (raw as u8 as i8) as f32 + 1.0) / 255.0,
        PixelType::U16 => raw as f32 / 65535.0,
        PixelType::I16 => (2.0 * (raw as u16 as i16) as f32 + 1.0) / 65535.0,
        PixelType::U32 => (raw as f64 / 4294967295.0) as f32,
        PixelType::I32 => ((2.0 * (raw as i32) as f64 + 1.0) / 4294967295.0) as f32,
        PixelType::F32 => f32::from_bits(raw),
        PixelType::Bitmap => raw as f32,
        PixelType::Packed(_) => 0.0,
    }
}

/// An element as an index: integers as they are, floats as floats.
fn to_index(ty: PixelType, raw: u32) -> f64 {
    match ty {
        PixelType::I8 => (raw as u8 as i8) as f64,
        PixelType::I16 => (raw as u16 as i16) as f64,
        PixelType::I32 => (raw as i32) as f64,
        PixelType::F32 => f32::from_bits(raw) as f64,
        _ => raw as f64,
    }
}

/// The float components of the group at `off`, in memory order (at most 4).
fn read_components(lay: &Layout, data: &[u8], off: usize, out: &mut [f32; 4]) -> usize {
    let n = lay.desc.format.components();
    match lay.desc.ty {
        PixelType::Packed(p) => {
            let raw = read_raw(data, off, p.size, lay.swap_bytes);
            for (c, o) in out.iter_mut().enumerate().take(n) {
                let (shift, width) = p.field(c);
                let max = (1u32 << width) - 1;
                *o = ((raw >> shift) & max) as f32 / max as f32;
            }
        }
        ty => {
            let s = ty.element_size();
            for (c, o) in out.iter_mut().enumerate().take(n) {
                *o = to_component(ty, read_raw(data, off + c * s, s, lay.swap_bytes));
            }
        }
    }
    n
}

/// Builds an RGBA group from components in memory order (Conversion to RGB and Final
/// Expansion to RGBA, spec 3.6.4).
pub(crate) fn expand_rgba(channels: &[u8], comps: &[f32; 4]) -> [f32; 4] {
    let mut rgba = [0.0, 0.0, 0.0, 1.0];
    for (&ch, &v) in channels.iter().zip(comps.iter()) {
        if ch == LUM {
            rgba[0] = v;
            rgba[1] = v;
            rgba[2] = v;
        } else {
            rgba[ch as usize] = v;
        }
    }
    rgba
}

/// Unpacks every group of the image described by `lay` from `data` (spec 3.6.4). None when
/// the groups cannot be allocated (the caller reports GL_OUT_OF_MEMORY).
pub fn unpack(lay: &Layout, data: &[u8]) -> Option<Groups> {
    let count = lay.w.checked_mul(lay.h)?.checked_mul(lay.d)?;
    let kind = lay.desc.format.kind();
    let bitmap = lay.desc.ty == PixelType::Bitmap;
    let elem = lay.desc.ty.element_size();
    let mut colors = Vec::new();
    let mut scalars = Vec::new();
    if kind == GroupKind::Color {
        colors.try_reserve_exact(count).ok()?;
    } else {
        scalars.try_reserve_exact(count).ok()?;
    }
    let channels = lay.desc.format.channels();
    for z in 0..lay.d {
        for y in 0..lay.h {
            for x in 0..lay.w {
                if bitmap {
                    let (byte, mask) = lay.bit(x, y, z);
                    let v = data.get(byte).is_some_and(|b| b & mask != 0);
                    scalars.push(v as u8 as f64);
                    continue;
                }
                let off = lay.group_offset(x, y, z);
                match kind {
                    GroupKind::Color => {
                        let mut comps = [0.0; 4];
                        read_components(lay, data, off, &mut comps);
                        colors.push(expand_rgba(channels, &comps));
                    }
                    GroupKind::Depth => {
                        let raw = read_raw(data, off, elem, lay.swap_bytes);
                        scalars.push(to_component(lay.desc.ty, raw) as f64);
                    }
                    GroupKind::Index | GroupKind::Stencil => {
                        let raw = read_raw(data, off, elem, lay.swap_bytes);
                        scalars.push(to_index(lay.desc.ty, raw));
                    }
                }
            }
        }
    }
    Some(match kind {
        GroupKind::Color => Groups::Color(colors),
        GroupKind::Depth => Groups::Depth(scalars.into_iter().map(|v| v as f32).collect()),
        _ => Groups::Index(scalars),
    })
}
