//! Texture internal formats (spec 3.8.1, tables 3.15-3.18): the base format an internal format
//! maps to and the component resolutions softgl stores (8 bits per colour component; depth as
//! float, reported with the requested depth bits). No specific compressed formats exist, so the
//! generic compressed formats store their base format uncompressed, and "internalformat is
//! instead replaced by the corresponding base internal format" (spec 3.8.1): that is what
//! GL_TEXTURE_INTERNAL_FORMAT reports for them.

use crate::enums::*;

/// GL_TEXTURE_STENCIL_SIZE of EXT_packed_depth_stencil (not in softgl's generated enums):
/// glGetTexLevelParameter answers it with 0, as Mesa does without the extension.
pub const GL_TEXTURE_STENCIL_SIZE: u32 = 0x88F1;

/// The internal format a texture image records for `internalformat` (spec 3.8.1): a generic
/// compressed format becomes its base internal format, since no specific compressed format is
/// available; every other format is kept as given.
pub fn recorded_internal_format(internalformat: i32) -> i32 {
    let base = match internalformat as u32 {
        GL_COMPRESSED_ALPHA => GL_ALPHA,
        GL_COMPRESSED_LUMINANCE => GL_LUMINANCE,
        GL_COMPRESSED_LUMINANCE_ALPHA => GL_LUMINANCE_ALPHA,
        GL_COMPRESSED_INTENSITY => GL_INTENSITY,
        GL_COMPRESSED_RGB => GL_RGB,
        GL_COMPRESSED_RGBA => GL_RGBA,
        _ => return internalformat,
    };
    base as i32
}

/// A base internal format (table 3.15).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    Depth,
}

impl BaseFormat {
    /// The internal format `internalformat` of glTexImage names (None: INVALID_VALUE).
    pub fn of(internalformat: i32) -> Option<BaseFormat> {
        let f = u32::try_from(internalformat).ok()?;
        Some(match f {
            1
            | GL_LUMINANCE
            | GL_LUMINANCE4
            | GL_LUMINANCE8
            | GL_LUMINANCE12
            | GL_LUMINANCE16
            | GL_COMPRESSED_LUMINANCE => BaseFormat::Luminance,
            2
            | GL_LUMINANCE_ALPHA
            | GL_LUMINANCE4_ALPHA4
            | GL_LUMINANCE6_ALPHA2
            | GL_LUMINANCE8_ALPHA8
            | GL_LUMINANCE12_ALPHA4
            | GL_LUMINANCE12_ALPHA12
            | GL_LUMINANCE16_ALPHA16
            | GL_COMPRESSED_LUMINANCE_ALPHA => BaseFormat::LuminanceAlpha,
            3 | GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12
            | GL_RGB16 | GL_COMPRESSED_RGB => BaseFormat::Rgb,
            4 | GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12
            | GL_RGBA16 | GL_COMPRESSED_RGBA => BaseFormat::Rgba,
            GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 | GL_COMPRESSED_ALPHA => {
                BaseFormat::Alpha
            }
            GL_INTENSITY
            | GL_INTENSITY4
            | GL_INTENSITY8
            | GL_INTENSITY12
            | GL_INTENSITY16
            | GL_COMPRESSED_INTENSITY => BaseFormat::Intensity,
            GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT16 | GL_DEPTH_COMPONENT24
            | GL_DEPTH_COMPONENT32 => BaseFormat::Depth,
            // Depth-stencil images: depth texels plus stencil indices (`depth_stencil`).
            GL_DEPTH_STENCIL | crate::pixel::depth_stencil::GL_DEPTH24_STENCIL8 => {
                BaseFormat::Depth
            }
            _ => return None,
        })
    }

    /// Bits of (R, G, B, A, L, I, D) softgl stores for an internal format of this base
    /// (GL_TEXTURE_*_SIZE). `internalformat` picks the depth resolution.
    pub fn sizes(self, internalformat: i32) -> [i32; 7] {
        match self {
            BaseFormat::Alpha => [0, 0, 0, 8, 0, 0, 0],
            BaseFormat::Luminance => [0, 0, 0, 0, 8, 0, 0],
            BaseFormat::LuminanceAlpha => [0, 0, 0, 8, 8, 0, 0],
            BaseFormat::Intensity => [0, 0, 0, 0, 0, 8, 0],
            BaseFormat::Rgb => [8, 8, 8, 0, 0, 0, 0],
            BaseFormat::Rgba => [8, 8, 8, 8, 0, 0, 0],
            BaseFormat::Depth => {
                let d = match internalformat as u32 {
                    GL_DEPTH_COMPONENT16 => 16,
                    GL_DEPTH_COMPONENT32 => 32,
                    _ => 24,
                };
                [0, 0, 0, 0, 0, 0, d]
            }
        }
    }

    /// Stores RGBA components (clamped to [0,1]) as this format's internal components in
    /// RGBA8 slots, following tables 3.15 and 6.1: L and I in the red slot, absent colour
    /// components 0, absent alpha 255.
    pub fn select(self, c: [f32; 4]) -> [u8; 4] {
        let q = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
        match self {
            BaseFormat::Alpha => [0, 0, 0, q(c[3])],
            BaseFormat::Luminance | BaseFormat::Intensity => [q(c[0]), 0, 0, 255],
            BaseFormat::LuminanceAlpha => [q(c[0]), 0, 0, q(c[3])],
            BaseFormat::Rgb => [q(c[0]), q(c[1]), q(c[2]), 255],
            BaseFormat::Rgba | BaseFormat::Depth => [q(c[0]), q(c[1]), q(c[2]), q(c[3])],
        }
    }
}

/// The dimensionality of a texture target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dims {
    One,
    Two,
    Three,
}

/// Which of the four texture kinds (binding points) a target belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    T1D = 0,
    T2D = 1,
    T3D = 2,
    Cube = 3,
}

impl Kind {
    /// The glBindTexture/glTexParameter target of this kind.
    pub fn target(self) -> u32 {
        match self {
            Kind::T1D => GL_TEXTURE_1D,
            Kind::T2D => GL_TEXTURE_2D,
            Kind::T3D => GL_TEXTURE_3D,
            Kind::Cube => GL_TEXTURE_CUBE_MAP,
        }
    }

    /// The kind of a glBindTexture/glTexParameter target.
    pub fn of_bind_target(target: u32) -> Option<Kind> {
        Some(match target {
            GL_TEXTURE_1D => Kind::T1D,
            GL_TEXTURE_2D => Kind::T2D,
            GL_TEXTURE_3D => Kind::T3D,
            GL_TEXTURE_CUBE_MAP => Kind::Cube,
            _ => return None,
        })
    }

    pub fn dims(self) -> Dims {
        match self {
            Kind::T1D => Dims::One,
            Kind::T2D | Kind::Cube => Dims::Two,
            Kind::T3D => Dims::Three,
        }
    }

    /// GL_MAX_TEXTURE_SIZE / GL_MAX_3D_TEXTURE_SIZE / GL_MAX_CUBE_MAP_TEXTURE_SIZE.
    pub fn max_size(self) -> i32 {
        use crate::limits::*;
        match self {
            Kind::T1D | Kind::T2D => MAX_TEXTURE_SIZE,
            Kind::T3D => MAX_3D_TEXTURE_SIZE,
            Kind::Cube => MAX_CUBE_MAP_TEXTURE_SIZE,
        }
    }

    /// The largest level number: log2 of the maximum size.
    pub fn max_level(self) -> i32 {
        31 - (self.max_size() as u32).leading_zeros() as i32
    }
}

/// What an image target of glTexImage/glTexSubImage/glGetTexImage/glGetTexLevelParameter
/// names: a kind, a face (0 except cube map faces) and whether it is a proxy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageTarget {
    pub kind: Kind,
    pub face: usize,
    pub proxy: bool,
}

impl ImageTarget {
    pub fn of(target: u32) -> Option<ImageTarget> {
        let t = |kind, face, proxy| Some(ImageTarget { kind, face, proxy });
        match target {
            GL_TEXTURE_1D => t(Kind::T1D, 0, false),
            GL_TEXTURE_2D => t(Kind::T2D, 0, false),
            GL_TEXTURE_3D => t(Kind::T3D, 0, false),
            GL_PROXY_TEXTURE_1D => t(Kind::T1D, 0, true),
            GL_PROXY_TEXTURE_2D => t(Kind::T2D, 0, true),
            GL_PROXY_TEXTURE_3D => t(Kind::T3D, 0, true),
            GL_PROXY_TEXTURE_CUBE_MAP => t(Kind::Cube, 0, true),
            GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => t(
                Kind::Cube,
                (target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize,
                false,
            ),
            _ => None,
        }
    }
}

/// The dimensionality (1, 2 or 3) of the images a texture image target names, or None for
/// targets no image command takes. For the C ABI: glTexImage1D/2D/3D, glTexSubImage*,
/// glCopyTexImage* and glCopyTexSubImage* with a target of another dimensionality must raise
/// INVALID_ENUM (the `Command` does not carry the entry point's dimensionality, so the C ABI
/// sends target 0 in that case).
pub fn image_target_dims(target: u32) -> Option<u32> {
    ImageTarget::of(target).map(|it| match it.kind.dims() {
        Dims::One => 1,
        Dims::Two => 2,
        Dims::Three => 3,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn target_dimensionality() {
        assert_eq!(image_target_dims(GL_PROXY_TEXTURE_1D), Some(1));
        assert_eq!(image_target_dims(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y), Some(2));
        assert_eq!(image_target_dims(GL_PROXY_TEXTURE_CUBE_MAP), Some(2));
        assert_eq!(image_target_dims(GL_TEXTURE_3D), Some(3));
        assert_eq!(image_target_dims(GL_TEXTURE_CUBE_MAP), None);
        assert_eq!(Kind::T2D.max_level(), 11);
        assert_eq!(Kind::T3D.max_level(), 8);
    }

    #[test]
    fn generic_compressed_formats_record_their_base_format() {
        let pairs = [
            (GL_COMPRESSED_ALPHA, GL_ALPHA),
            (GL_COMPRESSED_LUMINANCE, GL_LUMINANCE),
            (GL_COMPRESSED_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA),
            (GL_COMPRESSED_INTENSITY, GL_INTENSITY),
            (GL_COMPRESSED_RGB, GL_RGB),
            (GL_COMPRESSED_RGBA, GL_RGBA),
            (GL_RGB5, GL_RGB5),
            (3, 3),
        ];
        for (given, recorded) in pairs {
            assert_eq!(recorded_internal_format(given as i32), recorded as i32);
        }
    }
}
