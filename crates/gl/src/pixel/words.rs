//! Unpacking 8-bit colour data straight to the framebuffer's RGBA8 words (spec 3.6.4).
//!
//! Why: with no pixel transfer (spec 3.6.5: scale 1, bias 0, no colour maps), a group of
//! UNSIGNED_BYTE elements (or an UNSIGNED_INT_8_8_8_8[_REV] pixel) unpacks to components
//! c / 255 exactly, and the framebuffer stores round(c / 255 * 255) = c. So the general path
//! (`unpack` to floats, then `fragment::pack`) gives the same bits as copying the bytes into
//! their channels, and a float converted back from such a word (`fragment::unpack`) is the
//! float the general path had. This is how image viewers, video players and emulators hand
//! their frames to glDrawPixels (RGBA, BGRA, RGB or BGRA / UNSIGNED_INT_8_8_8_8_REV).

use super::format::{PixelFormat, PixelType, LUM};
use super::store::Layout;
use super::transfer::PixelTransferModes;

/// How the elements of one group become an RGBA8 word.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// UNSIGNED_BYTE elements in the channels of `PixelFormat::channels`.
    Bytes,
    /// One 32-bit pixel of 8-bit fields (`rev`: component 0 in the low byte).
    Packed8888 { rev: bool },
}

/// A layout whose groups unpack to RGBA8 words exactly (see the module docs).
#[derive(Clone, Copy, Debug)]
pub struct WordLayout {
    lay: Layout,
    kind: Kind,
    channels: &'static [u8],
}

impl WordLayout {
    /// The word layout of `lay` when its format and type and the transfer modes allow one.
    /// `data_len` is how many bytes the client gave: shorter data (read as zeros by the
    /// general path) takes the general path.
    pub fn new(lay: &Layout, t: &PixelTransferModes, data_len: usize) -> Option<WordLayout> {
        let f = lay.desc.format;
        if !t.color_is_identity() || lay.size() > data_len || lay.d != 1 {
            return None;
        }
        let colour = !matches!(
            f,
            PixelFormat::ColorIndex | PixelFormat::StencilIndex | PixelFormat::DepthComponent
        );
        let kind = match lay.desc.ty {
            PixelType::U8 if colour => Kind::Bytes,
            PixelType::Packed(p) if p.size == 4 && p.widths == [8, 8, 8, 8] => {
                Kind::Packed8888 { rev: p.rev }
            }
            _ => return None,
        };
        Some(WordLayout {
            lay: *lay,
            kind,
            channels: f.channels(),
        })
    }

    /// Unpacks groups `x0..x0 + out.len()` of row `y` into `out`. The caller keeps them
    /// inside the image (`WordLayout::new` checked that the image lies inside `data`).
    pub fn row(&self, data: &[u8], x0: usize, y: usize, out: &mut [u32]) {
        let n = out.len();
        let off = self.lay.group_offset(x0, y, 0);
        let src = &data[off..off + n * self.lay.group_bytes];
        match (self.kind, self.channels) {
            (Kind::Bytes, [0, 1, 2, 3]) => {
                for (o, s) in out.iter_mut().zip(src.chunks_exact(4)) {
                    *o = u32::from_le_bytes([s[0], s[1], s[2], s[3]]);
                }
            }
            (Kind::Bytes, [2, 1, 0, 3]) => {
                for (o, s) in out.iter_mut().zip(src.chunks_exact(4)) {
                    *o = u32::from_le_bytes([s[2], s[1], s[0], s[3]]);
                }
            }
            (Kind::Bytes, [0, 1, 2]) => {
                for (o, s) in out.iter_mut().zip(src.chunks_exact(3)) {
                    *o = u32::from_le_bytes([s[0], s[1], s[2], 255]);
                }
            }
            (Kind::Bytes, ch) => {
                let k = ch.len();
                for (o, s) in out.iter_mut().zip(src.chunks_exact(k)) {
                    *o = word(ch, |c| s[c]);
                }
            }
            (Kind::Packed8888 { rev }, ch) => {
                for (o, s) in out.iter_mut().zip(src.chunks_exact(4)) {
                    let mut raw = u32::from_ne_bytes([s[0], s[1], s[2], s[3]]);
                    if self.lay.swap_bytes {
                        raw = raw.swap_bytes();
                    }
                    // Table 3.10: component 0 in the high byte, or (_REV) in the low byte.
                    let b = if rev {
                        raw.to_le_bytes()
                    } else {
                        raw.to_be_bytes()
                    };
                    *o = word(ch, |c| b[c]);
                }
            }
        }
    }
}

/// The RGBA8 word of a group whose element `c` (memory order) is `elem(c)` and holds channel
/// `channels[c]` (spec 3.6.4 "Conversion to RGB", "Final Expansion to RGBA": missing colour
/// channels are 0, a missing alpha is 1).
#[inline(always)]
fn word(channels: &[u8], elem: impl Fn(usize) -> u8) -> u32 {
    let mut rgba = [0, 0, 0, 255];
    for (c, &ch) in channels.iter().enumerate() {
        let v = elem(c);
        if ch == LUM {
            rgba[0] = v;
            rgba[1] = v;
            rgba[2] = v;
        } else {
            rgba[ch as usize] = v;
        }
    }
    u32::from_le_bytes(rgba)
}
