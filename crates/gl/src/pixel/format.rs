//! Pixel formats and types of client memory (spec 3.6.4, tables 3.5, 3.6, 3.8-3.12):
//! validation of format/type pairs, element sizes and the bitfields of packed types.

use crate::enums::*;
use crate::error::{GlError, GlResult};

/// The `format` of a pixel rectangle in client memory (table 3.6, plus EXT_abgr).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelFormat {
    ColorIndex,
    StencilIndex,
    DepthComponent,
    Red,
    Green,
    Blue,
    Alpha,
    Rgb,
    Rgba,
    Bgr,
    Bgra,
    Luminance,
    LuminanceAlpha,
    Abgr,
}

/// The four kinds of pixel groups (spec 3.6.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GroupKind {
    Color,
    Depth,
    Index,
    Stencil,
}

/// Which RGBA channel (0..4) each element of a group holds; L is 4 (luminance).
pub const LUM: u8 = 4;

impl PixelFormat {
    pub fn from_gl(format: u32) -> Option<PixelFormat> {
        Some(match format {
            GL_COLOR_INDEX => PixelFormat::ColorIndex,
            GL_STENCIL_INDEX => PixelFormat::StencilIndex,
            GL_DEPTH_COMPONENT => PixelFormat::DepthComponent,
            GL_RED => PixelFormat::Red,
            GL_GREEN => PixelFormat::Green,
            GL_BLUE => PixelFormat::Blue,
            GL_ALPHA => PixelFormat::Alpha,
            GL_RGB => PixelFormat::Rgb,
            GL_RGBA => PixelFormat::Rgba,
            GL_BGR => PixelFormat::Bgr,
            GL_BGRA => PixelFormat::Bgra,
            GL_LUMINANCE => PixelFormat::Luminance,
            GL_LUMINANCE_ALPHA => PixelFormat::LuminanceAlpha,
            GL_ABGR_EXT => PixelFormat::Abgr,
            _ => return None,
        })
    }

    /// The channels of the group's elements in memory order (0=R,1=G,2=B,3=A, `LUM`=L).
    /// Index, stencil and depth formats have one element (channel 0).
    pub fn channels(self) -> &'static [u8] {
        match self {
            PixelFormat::ColorIndex | PixelFormat::StencilIndex | PixelFormat::DepthComponent => {
                &[0]
            }
            PixelFormat::Red => &[0],
            PixelFormat::Green => &[1],
            PixelFormat::Blue => &[2],
            PixelFormat::Alpha => &[3],
            PixelFormat::Rgb => &[0, 1, 2],
            PixelFormat::Rgba => &[0, 1, 2, 3],
            PixelFormat::Bgr => &[2, 1, 0],
            PixelFormat::Bgra => &[2, 1, 0, 3],
            PixelFormat::Luminance => &[LUM],
            PixelFormat::LuminanceAlpha => &[LUM, 3],
            PixelFormat::Abgr => &[3, 2, 1, 0],
        }
    }

    /// Elements per group (n in equation 3.11).
    pub fn components(self) -> usize {
        self.channels().len()
    }

    pub fn kind(self) -> GroupKind {
        match self {
            PixelFormat::ColorIndex => GroupKind::Index,
            PixelFormat::StencilIndex => GroupKind::Stencil,
            PixelFormat::DepthComponent => GroupKind::Depth,
            _ => GroupKind::Color,
        }
    }
}

/// A packed pixel type (table 3.8): bitfield widths from the most significant bit down, and
/// whether components are assigned from the least significant field up (`_REV` types).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Packed {
    /// Bytes of one packed pixel: 1, 2 or 4.
    pub size: usize,
    pub widths: &'static [u8],
    pub rev: bool,
}

impl Packed {
    /// (shift from bit 0, width) of the bitfield that holds the `c`th component of a group.
    pub fn field(&self, c: usize) -> (u32, u32) {
        let n = self.widths.len();
        let idx = if self.rev { n - 1 - c } else { c };
        let below: u32 = self.widths[idx + 1..].iter().map(|&w| w as u32).sum();
        (below, self.widths[idx] as u32)
    }
}

/// The `type` of a pixel rectangle in client memory (table 3.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelType {
    Bitmap,
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
    Packed(Packed),
}

impl PixelType {
    pub fn from_gl(ty: u32) -> Option<PixelType> {
        let p = |size, widths, rev| PixelType::Packed(Packed { size, widths, rev });
        Some(match ty {
            GL_BITMAP => PixelType::Bitmap,
            GL_UNSIGNED_BYTE => PixelType::U8,
            GL_BYTE => PixelType::I8,
            GL_UNSIGNED_SHORT => PixelType::U16,
            GL_SHORT => PixelType::I16,
            GL_UNSIGNED_INT => PixelType::U32,
            GL_INT => PixelType::I32,
            GL_FLOAT => PixelType::F32,
            GL_UNSIGNED_BYTE_3_3_2 => p(1, &[3, 3, 2], false),
            GL_UNSIGNED_BYTE_2_3_3_REV => p(1, &[2, 3, 3], true),
            GL_UNSIGNED_SHORT_5_6_5 => p(2, &[5, 6, 5], false),
            GL_UNSIGNED_SHORT_5_6_5_REV => p(2, &[5, 6, 5], true),
            GL_UNSIGNED_SHORT_4_4_4_4 => p(2, &[4, 4, 4, 4], false),
            GL_UNSIGNED_SHORT_4_4_4_4_REV => p(2, &[4, 4, 4, 4], true),
            GL_UNSIGNED_SHORT_5_5_5_1 => p(2, &[5, 5, 5, 1], false),
            GL_UNSIGNED_SHORT_1_5_5_5_REV => p(2, &[1, 5, 5, 5], true),
            GL_UNSIGNED_INT_8_8_8_8 => p(4, &[8, 8, 8, 8], false),
            GL_UNSIGNED_INT_8_8_8_8_REV => p(4, &[8, 8, 8, 8], true),
            GL_UNSIGNED_INT_10_10_10_2 => p(4, &[10, 10, 10, 2], false),
            GL_UNSIGNED_INT_2_10_10_10_REV => p(4, &[2, 10, 10, 10], true),
            _ => return None,
        })
    }

    /// Bytes of one element (s in equation 3.11); a packed pixel is one element. Bitmaps: 1.
    pub fn element_size(self) -> usize {
        match self {
            PixelType::Bitmap | PixelType::U8 | PixelType::I8 => 1,
            PixelType::U16 | PixelType::I16 => 2,
            PixelType::U32 | PixelType::I32 | PixelType::F32 => 4,
            PixelType::Packed(p) => p.size,
        }
    }
}

/// A validated format/type pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelDesc {
    pub format: PixelFormat,
    pub ty: PixelType,
}

impl PixelDesc {
    /// Validates `format`/`ty` as every pixel command does (spec 3.6.4): unknown enums and
    /// BITMAP with a non-index format give INVALID_ENUM; a packed type whose component count
    /// does not match the format gives INVALID_OPERATION (table 3.8).
    ///
    /// The spec does not order the two errors. A packed type with a format that is not a
    /// format of table 3.8 (e.g. GL_RG, a GL 3.0 format) gives INVALID_OPERATION, as Mesa
    /// does and piglit's draw-pixels expects: the type is checked first.
    pub fn new(format: u32, ty: u32) -> GlResult<PixelDesc> {
        let t = PixelType::from_gl(ty).ok_or(GlError::InvalidEnum)?;
        let Some(f) = PixelFormat::from_gl(format) else {
            return Err(match t {
                PixelType::Packed(_) => GlError::InvalidOperation,
                _ => GlError::InvalidEnum,
            });
        };
        match t {
            PixelType::Bitmap
                if !matches!(f, PixelFormat::ColorIndex | PixelFormat::StencilIndex) =>
            {
                return Err(GlError::InvalidEnum)
            }
            PixelType::Packed(p) => {
                let ok = if p.widths.len() == 3 {
                    f == PixelFormat::Rgb
                } else {
                    // Table 3.8: RGBA and BGRA; ABGR_EXT also with the 4_4_4_4 and 8_8_8_8
                    // families, as Mesa accepts.
                    matches!(f, PixelFormat::Rgba | PixelFormat::Bgra)
                        || (f == PixelFormat::Abgr
                            && matches!(p.widths, [4, 4, 4, 4] | [8, 8, 8, 8]))
                };
                if !ok {
                    return Err(GlError::InvalidOperation);
                }
            }
            _ => {}
        }
        Ok(PixelDesc { format: f, ty: t })
    }

    /// Elements per group as stored: 1 for packed types.
    pub fn elements_per_group(&self) -> usize {
        match self.ty {
            PixelType::Packed(_) => 1,
            _ => self.format.components(),
        }
    }

    /// Bytes of one group (0 for bitmaps, whose groups are bits).
    pub fn group_bytes(&self) -> usize {
        match self.ty {
            PixelType::Bitmap => 0,
            _ => self.elements_per_group() * self.ty.element_size(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packed_fields_follow_tables_3_9_to_3_11() {
        let PixelType::Packed(p) = PixelType::from_gl(GL_UNSIGNED_SHORT_5_6_5).unwrap() else {
            panic!()
        };
        assert_eq!(p.field(0), (11, 5));
        assert_eq!(p.field(1), (5, 6));
        assert_eq!(p.field(2), (0, 5));
        let PixelType::Packed(p) = PixelType::from_gl(GL_UNSIGNED_SHORT_1_5_5_5_REV).unwrap()
        else {
            panic!()
        };
        assert_eq!(p.field(0), (0, 5));
        assert_eq!(p.field(3), (15, 1));
        let PixelType::Packed(p) = PixelType::from_gl(GL_UNSIGNED_INT_2_10_10_10_REV).unwrap()
        else {
            panic!()
        };
        assert_eq!(p.field(0), (0, 10));
        assert_eq!(p.field(2), (20, 10));
        assert_eq!(p.field(3), (30, 2));
        let PixelType::Packed(p) = PixelType::from_gl(GL_UNSIGNED_BYTE_2_3_3_REV).unwrap() else {
            panic!()
        };
        assert_eq!(p.field(0), (0, 3));
        assert_eq!(p.field(2), (6, 2));
    }

    #[test]
    fn format_type_errors() {
        assert_eq!(PixelDesc::new(0x1234, GL_FLOAT), Err(GlError::InvalidEnum));
        // GL_RG (0x8227) is no GL 1.5 format: with a packed type the mismatch wins.
        assert_eq!(
            PixelDesc::new(0x8227, GL_UNSIGNED_SHORT_5_6_5),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            PixelDesc::new(0x8227, GL_UNSIGNED_INT_8_8_8_8),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            PixelDesc::new(0x8227, GL_UNSIGNED_BYTE),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(PixelDesc::new(0x8227, 0x1234), Err(GlError::InvalidEnum));
        assert_eq!(PixelDesc::new(GL_RGB, 0x1234), Err(GlError::InvalidEnum));
        assert_eq!(PixelDesc::new(GL_RGB, GL_BITMAP), Err(GlError::InvalidEnum));
        assert!(PixelDesc::new(GL_STENCIL_INDEX, GL_BITMAP).is_ok());
        assert_eq!(
            PixelDesc::new(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            PixelDesc::new(GL_RGB, GL_UNSIGNED_INT_8_8_8_8),
            Err(GlError::InvalidOperation)
        );
        assert!(PixelDesc::new(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV).is_ok());
        assert!(PixelDesc::new(GL_ABGR_EXT, GL_UNSIGNED_SHORT_4_4_4_4).is_ok());
        assert_eq!(
            PixelDesc::new(GL_ABGR_EXT, GL_UNSIGNED_SHORT_5_5_5_1),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            PixelDesc::new(GL_LUMINANCE, GL_UNSIGNED_BYTE_3_3_2),
            Err(GlError::InvalidOperation)
        );
    }
}
