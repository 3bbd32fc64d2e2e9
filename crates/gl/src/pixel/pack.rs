//! Packing pixel groups into client memory (spec 4.3.2 "Conversion to L", "Final Conversion",
//! "Placement in Client Memory"): RGBA groups (after pixel transfer) become luminance where
//! asked, are clamped to [0,1] and converted per table 4.6; indices are masked per table 4.5;
//! elements are placed with the PACK layout, bytes swapped when SWAP_BYTES is set.

use super::format::{GroupKind, PixelType, LUM};
use super::store::Layout;
use super::unpack::Groups;

/// Writes an element of `size` bytes at `off` in native order (reversed for SWAP_BYTES).
/// Bytes beyond `dest` are dropped.
fn write_raw(dest: &mut [u8], off: usize, size: usize, swap: bool, v: u32) {
    let mut b = [0u8; 4];
    match size {
        1 => b[0] = v as u8,
        2 => b[..2].copy_from_slice(&(v as u16).to_ne_bytes()),
        _ => b = v.to_ne_bytes(),
    }
    if swap {
        b[..size].reverse();
    }
    for (i, &byte) in b.iter().enumerate().take(size) {
        if let Some(d) = dest.get_mut(off + i) {
            *d = byte;
        }
    }
}

/// The f64 value an f32 component stands for: components that came from 8-bit buffers are
/// k/255 rounded to f32; recovering k/255 exactly keeps 32-bit integer results exact (the f32
/// cannot tell the two apart, its error near k/255 exceeds the snap distance).
fn widen(f: f32) -> f64 {
    let k = (f as f64 * 255.0).round();
    let exact = k / 255.0;
    if (exact - f as f64).abs() <= f64::from(f32::EPSILON) * 0.5 * exact.abs() {
        exact
    } else {
        f as f64
    }
}

/// Table 4.6: a component in [0,1] as an element of a non-packed type (raw bits).
fn from_component(ty: PixelType, f: f32) -> u32 {
    let f = widen(f);
    let signed = |max: f64| ((max * f - 1.0) / 2.0 + 0.5).floor() as i64;
    match ty {
        PixelType::U8 => (f * 255.0).round() as u32,
        PixelType::I8 => signed(255.0) as i8 as u8 as u32,
        PixelType::U16 => (f * 65535.0).round() as u32,
        PixelType::I16 => signed(65535.0) as i16 as u16 as u32,
        PixelType::U32 => (f * 4294967295.0).round() as u32,
        PixelType::I32 => signed(4294967295.0) as i32 as u32,
        PixelType::F32 => (f as f32).to_bits(),
        PixelType::Bitmap | PixelType::Packed(_) => 0,
    }
}

/// Table 4.5: an index masked for a non-float type, or as a float.
fn from_index(ty: PixelType, i: f64) -> u32 {
    let n = i as i64;
    match ty {
        PixelType::U8 => (n & 0xff) as u32,
        PixelType::I8 => (n & 0x7f) as u32,
        PixelType::U16 => (n & 0xffff) as u32,
        PixelType::I16 => (n & 0x7fff) as u32,
        PixelType::U32 => n as u32,
        PixelType::I32 => (n & 0x7fff_ffff) as u32,
        PixelType::F32 => (i as f32).to_bits(),
        PixelType::Bitmap => (n & 1) as u32,
        PixelType::Packed(_) => 0,
    }
}

/// The components of an RGBA group in the format's memory order, clamped (L = R+G+B).
fn components(channels: &[u8], c: &[f32; 4]) -> [f32; 4] {
    let mut out = [0.0; 4];
    for (o, &ch) in out.iter_mut().zip(channels) {
        let v = if ch == LUM {
            c[0] + c[1] + c[2]
        } else {
            c[ch as usize]
        };
        *o = v.clamp(0.0, 1.0);
    }
    out
}

/// Places every group into `dest` following `lay` (spec 4.3.2). `groups` must hold
/// w*h*d groups of the kind the layout's format asks for; bytes the layout skips are kept.
pub fn pack(lay: &Layout, dest: &mut [u8], groups: &Groups) {
    let ty = lay.desc.ty;
    let elem = ty.element_size();
    let channels = lay.desc.format.channels();
    let mut i = 0;
    for z in 0..lay.d {
        for y in 0..lay.h {
            for x in 0..lay.w {
                let g = i;
                i += 1;
                if ty == PixelType::Bitmap {
                    let v = match groups {
                        Groups::Index(v) => v.get(g).copied().unwrap_or(0.0),
                        _ => 0.0,
                    };
                    let (byte, mask) = lay.bit(x, y, z);
                    if let Some(b) = dest.get_mut(byte) {
                        if from_index(ty, v) != 0 {
                            *b |= mask;
                        } else {
                            *b &= !mask;
                        }
                    }
                    continue;
                }
                let off = lay.group_offset(x, y, z);
                match (lay.desc.format.kind(), groups) {
                    (GroupKind::Color, Groups::Color(v)) => {
                        let c = components(channels, v.get(g).unwrap_or(&[0.0; 4]));
                        write_color(lay, dest, off, &c);
                    }
                    (GroupKind::Depth, Groups::Depth(v)) => {
                        let z = v.get(g).copied().unwrap_or(0.0).clamp(0.0, 1.0);
                        write_raw(dest, off, elem, lay.swap_bytes, from_component(ty, z));
                    }
                    (GroupKind::Index | GroupKind::Stencil, Groups::Index(v)) => {
                        let s = v.get(g).copied().unwrap_or(0.0);
                        write_raw(dest, off, elem, lay.swap_bytes, from_index(ty, s));
                    }
                    _ => {}
                }
            }
        }
    }
}

fn write_color(lay: &Layout, dest: &mut [u8], off: usize, c: &[f32; 4]) {
    let n = lay.desc.format.components();
    match lay.desc.ty {
        PixelType::Packed(p) => {
            let mut raw = 0u32;
            for (k, &v) in c.iter().enumerate().take(n) {
                let (shift, width) = p.field(k);
                let max = (1u32 << width) - 1;
                raw |= ((v * max as f32).round() as u32 & max) << shift;
            }
            write_raw(dest, off, p.size, lay.swap_bytes, raw);
        }
        ty => {
            let s = ty.element_size();
            for (k, &v) in c.iter().enumerate().take(n) {
                write_raw(dest, off + k * s, s, lay.swap_bytes, from_component(ty, v));
            }
        }
    }
}
