//! Pixel storage modes (spec 3.6.1, table 3.1 and 4.4) and the memory layout they give an
//! image in client memory (spec 3.6.4 "Unpacking", equations 3.10-3.12; section 4.3.2
//! "Placement in Client Memory" uses the same layout with the PACK modes).

use super::format::{PixelDesc, PixelType};
use crate::enums::*;
use crate::error::{GlError, GlResult};

pub use crate::types::PixelStoreModes;
use crate::types::Pixels;

/// The unpack modes of a command's pixel data: those it carries, or the initial ones for a
/// null pointer (nothing is read then; the modes only size the zero image).
pub(crate) fn unpack_modes(data: &Option<Pixels>) -> PixelStoreModes {
    data.as_ref()
        .map_or_else(PixelStoreModes::default, |p| p.unpack)
}

/// Which of the two sets of modes a glPixelStore pname names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StoreSet {
    Pack,
    Unpack,
}

impl PixelStoreModes {
    /// The set a glPixelStore `pname` belongs to, or None for an unknown pname.
    pub fn set_of(pname: u32) -> Option<StoreSet> {
        match pname {
            GL_PACK_SWAP_BYTES | GL_PACK_LSB_FIRST | GL_PACK_ROW_LENGTH | GL_PACK_IMAGE_HEIGHT
            | GL_PACK_SKIP_ROWS | GL_PACK_SKIP_PIXELS | GL_PACK_SKIP_IMAGES | GL_PACK_ALIGNMENT => {
                Some(StoreSet::Pack)
            }
            GL_UNPACK_SWAP_BYTES
            | GL_UNPACK_LSB_FIRST
            | GL_UNPACK_ROW_LENGTH
            | GL_UNPACK_IMAGE_HEIGHT
            | GL_UNPACK_SKIP_ROWS
            | GL_UNPACK_SKIP_PIXELS
            | GL_UNPACK_SKIP_IMAGES
            | GL_UNPACK_ALIGNMENT => Some(StoreSet::Unpack),
            _ => None,
        }
    }

    /// glPixelStore on this set (spec 3.6.1): `pname` must belong to it (see `set_of`).
    /// Booleans are false iff the value is 0; integers are rounded (spec 3.6.1). Negative
    /// lengths/skips and alignments other than 1, 2, 4, 8 give INVALID_VALUE; unknown pnames
    /// INVALID_ENUM. On error nothing changes.
    pub fn set(&mut self, pname: u32, param: f32) -> GlResult {
        let i = param.round();
        let int = |v: f32| -> GlResult<i32> {
            if v < 0.0 || v.is_nan() {
                Err(GlError::InvalidValue)
            } else {
                Ok(v.min(i32::MAX as f32) as i32)
            }
        };
        match pname {
            GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES => self.swap_bytes = param != 0.0,
            GL_PACK_LSB_FIRST | GL_UNPACK_LSB_FIRST => self.lsb_first = param != 0.0,
            GL_PACK_ROW_LENGTH | GL_UNPACK_ROW_LENGTH => self.row_length = int(i)?,
            GL_PACK_IMAGE_HEIGHT | GL_UNPACK_IMAGE_HEIGHT => self.image_height = int(i)?,
            GL_PACK_SKIP_ROWS | GL_UNPACK_SKIP_ROWS => self.skip_rows = int(i)?,
            GL_PACK_SKIP_PIXELS | GL_UNPACK_SKIP_PIXELS => self.skip_pixels = int(i)?,
            GL_PACK_SKIP_IMAGES | GL_UNPACK_SKIP_IMAGES => self.skip_images = int(i)?,
            GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => {
                if !matches!(i as i32, 1 | 2 | 4 | 8) || i != i.trunc() {
                    return Err(GlError::InvalidValue);
                }
                self.alignment = i as i32;
            }
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// The value of a glPixelStore `pname` of this set, for glGet (None: not a store pname).
    pub fn get(&self, pname: u32) -> Option<i32> {
        Some(match pname {
            GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES => self.swap_bytes as i32,
            GL_PACK_LSB_FIRST | GL_UNPACK_LSB_FIRST => self.lsb_first as i32,
            GL_PACK_ROW_LENGTH | GL_UNPACK_ROW_LENGTH => self.row_length,
            GL_PACK_IMAGE_HEIGHT | GL_UNPACK_IMAGE_HEIGHT => self.image_height,
            GL_PACK_SKIP_ROWS | GL_UNPACK_SKIP_ROWS => self.skip_rows,
            GL_PACK_SKIP_PIXELS | GL_UNPACK_SKIP_PIXELS => self.skip_pixels,
            GL_PACK_SKIP_IMAGES | GL_UNPACK_SKIP_IMAGES => self.skip_images,
            GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => self.alignment,
            _ => return None,
        })
    }
}

/// Where each group of a w*h*d image lives in client memory under some storage modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    pub desc: PixelDesc,
    pub w: usize,
    pub h: usize,
    pub d: usize,
    /// Byte offset of the first group of the first row of the first image.
    pub start: usize,
    /// Bytes between rows (k elements times their size, eq. 3.11; eq. 3.12 for bitmaps).
    pub row_stride: usize,
    /// Bytes between images of a 3D image.
    pub image_stride: usize,
    /// Bytes of one group (0 for bitmaps).
    pub group_bytes: usize,
    /// Bitmaps: bits skipped at the start of each row (SKIP_PIXELS).
    pub bit_skip: usize,
    pub swap_bytes: bool,
    pub lsb_first: bool,
}

impl Layout {
    /// The layout of a w*h*d image (`three_d`: SKIP_IMAGES and IMAGE_HEIGHT apply, spec
    /// 3.8.1). None when a size is negative or the layout overflows the address space.
    pub fn new(
        modes: &PixelStoreModes,
        desc: PixelDesc,
        w: i32,
        h: i32,
        d: i32,
        three_d: bool,
    ) -> Option<Layout> {
        if w < 0 || h < 0 || d < 0 {
            return None;
        }
        let (w, h, d) = (w as usize, h as usize, d as usize);
        let a = modes.alignment.max(1) as usize;
        let l = if modes.row_length > 0 {
            modes.row_length as usize
        } else {
            w
        };
        let rows = if three_d && modes.image_height > 0 {
            modes.image_height as usize
        } else {
            h
        };
        let skip_images = if three_d {
            modes.skip_images as usize
        } else {
            0
        };
        let group_bytes = desc.group_bytes();
        let round = |x: usize| x.checked_add(a - 1).map(|v| v / a * a);
        let (row_stride, bit_skip, pix_bytes) = if desc.ty == PixelType::Bitmap {
            (round(l.div_ceil(8))?, modes.skip_pixels as usize, 0)
        } else {
            let row = group_bytes.checked_mul(l)?;
            // Eq. 3.11: rows are padded to the alignment (s >= a needs no padding).
            let row = if desc.ty.element_size() >= a {
                row
            } else {
                round(row)?
            };
            (
                row,
                0,
                (modes.skip_pixels as usize).checked_mul(group_bytes)?,
            )
        };
        let image_stride = row_stride.checked_mul(rows)?;
        let start = skip_images
            .checked_mul(image_stride)?
            .checked_add((modes.skip_rows as usize).checked_mul(row_stride)?)?
            .checked_add(pix_bytes)?;
        let lay = Layout {
            desc,
            w,
            h,
            d,
            start,
            row_stride,
            image_stride,
            group_bytes,
            bit_skip,
            swap_bytes: modes.swap_bytes,
            lsb_first: modes.lsb_first,
        };
        lay.checked_size()?;
        Some(lay)
    }

    fn checked_size(&self) -> Option<usize> {
        if self.w == 0 || self.h == 0 || self.d == 0 {
            return Some(0);
        }
        let last_row = if self.desc.ty == PixelType::Bitmap {
            self.bit_skip.checked_add(self.w)?.div_ceil(8)
        } else {
            self.group_bytes.checked_mul(self.w)?
        };
        self.start
            .checked_add((self.d - 1).checked_mul(self.image_stride)?)?
            .checked_add((self.h - 1).checked_mul(self.row_stride)?)?
            .checked_add(last_row)
    }

    /// Bytes of client memory the image spans from the pointer the application gave
    /// (the end of its last group). 0 for an empty image.
    pub fn size(&self) -> usize {
        self.checked_size().unwrap_or(usize::MAX)
    }

    /// Byte offset of group (x, y, z) (not for bitmaps).
    pub fn group_offset(&self, x: usize, y: usize, z: usize) -> usize {
        self.start + z * self.image_stride + y * self.row_stride + x * self.group_bytes
    }

    /// Bitmaps: byte offset and bit mask of element (x, y, z) (spec 3.6.4, LSB_FIRST).
    pub fn bit(&self, x: usize, y: usize, z: usize) -> (usize, u8) {
        let b = self.bit_skip + x;
        let byte = self.start + z * self.image_stride + y * self.row_stride + b / 8;
        let mask = if self.lsb_first {
            1u8 << (b % 8)
        } else {
            0x80u8 >> (b % 8)
        };
        (byte, mask)
    }
}

/// Bytes of client memory a w*h*d image of `format`/`ty` spans under `modes` (see
/// `Context::unpack_image_size`). None: invalid format/type, negative size or overflow.
pub fn image_size(
    modes: &PixelStoreModes,
    w: i32,
    h: i32,
    d: i32,
    format: u32,
    ty: u32,
    three_d: bool,
) -> Option<usize> {
    // Texture images also take DEPTH_STENCIL / UNSIGNED_INT_24_8 data (`depth_stencil`).
    let desc = match super::depth_stencil::layout_desc(format, ty) {
        Some(desc) => desc.ok()?,
        None => PixelDesc::new(format, ty).ok()?,
    };
    Layout::new(modes, desc, w, h, d, three_d).map(|l| l.size())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lay(m: &PixelStoreModes, f: u32, t: u32, w: i32, h: i32, d: i32, td: bool) -> Layout {
        Layout::new(m, PixelDesc::new(f, t).unwrap(), w, h, d, td).unwrap()
    }

    #[test]
    fn alignment_pads_rows() {
        let m = PixelStoreModes::default();
        let l = lay(&m, GL_RGB, GL_UNSIGNED_BYTE, 3, 2, 1, false);
        assert_eq!(l.row_stride, 12);
        assert_eq!(l.size(), 12 + 9);
        // Shorts with alignment 8: 3*2*3 = 18 bytes padded to 24.
        let m8 = PixelStoreModes { alignment: 8, ..m };
        let l = lay(&m8, GL_RGB, GL_SHORT, 3, 2, 1, false);
        assert_eq!(l.row_stride, 24);
        // Floats with alignment 2: s >= a, no padding.
        let m2 = PixelStoreModes { alignment: 2, ..m };
        assert_eq!(lay(&m2, GL_RGB, GL_FLOAT, 3, 2, 1, false).row_stride, 36);
    }

    #[test]
    fn skips_and_row_length() {
        let m = PixelStoreModes {
            row_length: 10,
            skip_rows: 2,
            skip_pixels: 3,
            alignment: 1,
            ..Default::default()
        };
        let l = lay(&m, GL_RGBA, GL_UNSIGNED_BYTE, 4, 3, 1, false);
        assert_eq!(l.row_stride, 40);
        assert_eq!(l.start, 2 * 40 + 3 * 4);
        assert_eq!(l.group_offset(1, 1, 0), 80 + 12 + 40 + 4);
        assert_eq!(l.size(), 80 + 12 + 2 * 40 + 16);
    }

    #[test]
    fn three_d_uses_image_height_and_skip_images() {
        let m = PixelStoreModes {
            image_height: 5,
            skip_images: 1,
            alignment: 1,
            ..Default::default()
        };
        let l = lay(&m, GL_LUMINANCE, GL_UNSIGNED_BYTE, 2, 3, 2, true);
        assert_eq!(l.image_stride, 10);
        assert_eq!(l.start, 10);
        assert_eq!(l.size(), 10 + 10 + 2 * 2 + 2);
        // Without three_d both are ignored.
        let l = lay(&m, GL_LUMINANCE, GL_UNSIGNED_BYTE, 2, 3, 1, false);
        assert_eq!(l.start, 0);
        assert_eq!(l.size(), 6);
    }

    #[test]
    fn bitmap_rows_and_bits() {
        let m = PixelStoreModes {
            skip_pixels: 5,
            skip_rows: 1,
            alignment: 2,
            ..Default::default()
        };
        let l = lay(&m, GL_COLOR_INDEX, GL_BITMAP, 10, 2, 1, false);
        assert_eq!(l.row_stride, 2);
        assert_eq!(l.bit(0, 0, 0), (2, 0x80 >> 5));
        assert_eq!(l.bit(3, 1, 0), (5, 0x80));
        assert_eq!(l.size(), 2 + 2 + 2);
        let lsb = PixelStoreModes {
            lsb_first: true,
            ..m
        };
        assert_eq!(
            lay(&lsb, GL_COLOR_INDEX, GL_BITMAP, 10, 2, 1, false)
                .bit(0, 0, 0)
                .1,
            1 << 5
        );
    }

    #[test]
    fn store_errors() {
        let mut m = PixelStoreModes::default();
        assert_eq!(m.set(GL_UNPACK_ALIGNMENT, 3.0), Err(GlError::InvalidValue));
        assert_eq!(
            m.set(GL_UNPACK_ROW_LENGTH, -1.0),
            Err(GlError::InvalidValue)
        );
        assert_eq!(m.set(0x1234, 1.0), Err(GlError::InvalidEnum));
        assert_eq!(m, PixelStoreModes::default());
        m.set(GL_PACK_ALIGNMENT, 8.0).unwrap();
        m.set(GL_PACK_SWAP_BYTES, 1.0).unwrap();
        assert_eq!(m.get(GL_PACK_ALIGNMENT), Some(8));
        assert!(m.swap_bytes);
        assert!(Layout::new(
            &m,
            PixelDesc::new(GL_RGBA, GL_FLOAT).unwrap(),
            i32::MAX,
            i32::MAX,
            i32::MAX,
            true
        )
        .is_none());
    }
}
