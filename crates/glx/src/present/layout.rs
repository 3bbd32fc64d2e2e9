//! X pixel layouts: how an image of a TrueColor (or DirectColor) visual stores a pixel, read
//! from the `XImage` Xlib made for the visual (its channel masks, depth, bits per pixel and
//! byte order, X protocol section 8 "Image Formats"), and the mapping of one framebuffer word
//! (RGBA8, R in the low byte) to an X pixel value by bit replication.

use std::os::raw::c_int;

use x11_dl::xlib::{LSBFirst, XImage};

/// One channel of an X pixel: its mask's lowest bit and width.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Channel {
    shift: u32,
    bits: u32,
}

impl Channel {
    fn from_mask(mask: u64) -> Option<Channel> {
        if mask == 0 {
            return None;
        }
        let shift = mask.trailing_zeros();
        let bits = (mask >> shift).trailing_ones();
        // Only contiguous masks of at most 16 bits (every TrueColor visual X servers offer).
        ((mask >> shift) == (1u64 << bits) - 1 && bits <= 16 && shift + bits <= 32)
            .then_some(Channel { shift, bits })
    }

    /// The channel's bits of pixel value `v8` (0..=255), by bit replication.
    #[inline(always)]
    fn place(self, v8: u32) -> u32 {
        let v = if self.bits <= 8 {
            v8 >> (8 - self.bits)
        } else {
            let wide = (v8 << 8) | v8;
            wide >> (16 - self.bits)
        };
        v << self.shift
    }
}

/// How an X image stores a pixel: derived from the image's masks, depth and bits per pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelLayout {
    /// 2 or 4.
    pub bytes_per_pixel: usize,
    /// Byte order of the image's pixels (the server's, for a ZPixmap image).
    pub msb_first: bool,
    /// Red, green, blue, alpha (alpha only when the depth leaves bits for it, e.g. depth 32).
    channels: [Option<Channel>; 4],
}

impl PixelLayout {
    /// The layout of a ZPixmap image with these masks, depth and bits per pixel; None for
    /// layouts softgl does not convert to (not TrueColor-like, or not 16/32 bits a pixel).
    pub fn new(
        masks: [u64; 3],
        depth: u32,
        bits_per_pixel: u32,
        msb_first: bool,
    ) -> Option<PixelLayout> {
        let bytes_per_pixel = match bits_per_pixel {
            16 => 2,
            32 => 4,
            _ => return None,
        };
        let r = Channel::from_mask(masks[0])?;
        let g = Channel::from_mask(masks[1])?;
        let b = Channel::from_mask(masks[2])?;
        let depth_mask = if depth >= 32 {
            u32::MAX as u64
        } else {
            (1u64 << depth) - 1
        };
        let alpha = Channel::from_mask(depth_mask & !(masks[0] | masks[1] | masks[2]));
        if depth > bits_per_pixel {
            return None;
        }
        Some(PixelLayout {
            bytes_per_pixel,
            msb_first,
            channels: [Some(r), Some(g), Some(b), alpha],
        })
    }

    /// Whether this is the common layout 0x00RRGGBB (or 0xAARRGGBB), 32 bits, LSB first.
    pub(super) fn is_bgra8(&self) -> bool {
        let c = |shift| Some(Channel { shift, bits: 8 });
        self.bytes_per_pixel == 4
            && !self.msb_first
            && self.channels[..3] == [c(16), c(8), c(0)]
            && matches!(
                self.channels[3],
                None | Some(Channel { shift: 24, bits: 8 })
            )
    }

    /// The X pixel value of one framebuffer word (RGBA8, R in the low byte).
    #[inline(always)]
    pub(super) fn pixel(&self, p: u32) -> u32 {
        let mut out = 0;
        for (i, c) in self.channels.iter().enumerate() {
            if let Some(c) = c {
                out |= c.place((p >> (8 * i)) & 0xff);
            }
        }
        out
    }
}

/// `0xAABBGGRR` (the framebuffer's word) to `0xAARRGGBB`.
#[inline(always)]
pub(super) fn rgba_to_bgra(p: u32) -> u32 {
    (p & 0xff00_ff00) | ((p & 0xff) << 16) | ((p >> 16) & 0xff)
}

/// Bytes of an image's pixel memory.
///
/// # Safety
/// `image` is a live XImage.
pub(super) unsafe fn image_len(image: *mut XImage) -> usize {
    // SAFETY: caller.
    let i = unsafe { &*image };
    (i.bytes_per_line.max(0) as usize) * (i.height.max(0) as usize)
}

/// The pixel layout of an image.
///
/// # Safety
/// `image` is a live XImage.
#[allow(clippy::unnecessary_cast)] // c_ulong is u32 on 32-bit targets
pub(super) unsafe fn image_layout(image: *mut XImage) -> Option<PixelLayout> {
    // SAFETY: caller.
    let i = unsafe { &*image };
    PixelLayout::new(
        [i.red_mask as u64, i.green_mask as u64, i.blue_mask as u64],
        i.depth as u32,
        i.bits_per_pixel as u32,
        i.byte_order != LSBFirst as c_int,
    )
}
