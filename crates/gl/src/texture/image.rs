//! One texture image (one level of one face): its size as specified (border included, as
//! GL_TEXTURE_WIDTH reports it), internal format and texels (spec 3.8.1). Colour texels are
//! RGBA8 with the internal components in the slots of table 6.1; depth texels are f32, and
//! depth-stencil images (`pixel::depth_stencil`) keep a stencil index per texel beside them.

use super::format::BaseFormat;
use crate::error::{GlError, GlResult};

#[derive(Clone, Debug, PartialEq)]
pub enum Texels {
    /// 4 bytes per texel.
    Rgba8(Vec<u8>),
    Depth(Vec<f32>),
    /// Proxy images have state but no texels.
    None,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    /// Width, height, depth including borders (1 for absent dimensions).
    pub width: usize,
    pub height: usize,
    pub depth: usize,
    pub border: usize,
    /// GL_TEXTURE_INTERNAL_FORMAT as given.
    pub internal_format: i32,
    pub base: BaseFormat,
    pub texels: Texels,
    /// The stencil index of each texel (same order as the texels) of a depth-stencil image;
    /// empty for every other image and for proxies.
    pub stencil: Vec<u8>,
}

impl TexImage {
    /// An image whose texels are all zero (the contents of a null-data glTexImage are
    /// undefined; zero is a fine choice). GL_OUT_OF_MEMORY when they cannot be allocated.
    pub fn new(
        size: [usize; 3],
        border: usize,
        internal_format: i32,
        base: BaseFormat,
        proxy: bool,
    ) -> GlResult<TexImage> {
        let n = size[0]
            .checked_mul(size[1])
            .and_then(|v| v.checked_mul(size[2]))
            .ok_or(GlError::OutOfMemory)?;
        let texels = if proxy {
            Texels::None
        } else if base == BaseFormat::Depth {
            let mut v = Vec::new();
            v.try_reserve_exact(n).map_err(|_| GlError::OutOfMemory)?;
            v.resize(n, 0.0);
            Texels::Depth(v)
        } else {
            let bytes = n.checked_mul(4).ok_or(GlError::OutOfMemory)?;
            let mut v = Vec::new();
            v.try_reserve_exact(bytes)
                .map_err(|_| GlError::OutOfMemory)?;
            v.resize(bytes, 0);
            Texels::Rgba8(v)
        };
        let mut stencil = Vec::new();
        if !proxy && crate::pixel::depth_stencil::has_stencil(internal_format) {
            stencil
                .try_reserve_exact(n)
                .map_err(|_| GlError::OutOfMemory)?;
            stencil.resize(n, 0);
        }
        Ok(TexImage {
            width: size[0],
            height: size[1],
            depth: size[2],
            border,
            internal_format,
            base,
            texels,
            stencil,
        })
    }

    /// Index of texel (i, j, k) counted from the lower-left-back corner including the border.
    pub fn index(&self, i: usize, j: usize, k: usize) -> usize {
        (k * self.height + j) * self.width + i
    }

    /// The RGBA8 texel (i, j, k) in table 6.1 slots (0 for depth/proxy images or outside).
    pub(crate) fn texel_rgba8(&self, i: usize, j: usize, k: usize) -> [u8; 4] {
        let at = self.index(i, j, k) * 4;
        match &self.texels {
            Texels::Rgba8(v) if at + 4 <= v.len() => [v[at], v[at + 1], v[at + 2], v[at + 3]],
            _ => [0; 4],
        }
    }

    /// The depth texel (i, j, k) (0 for colour/proxy images or outside).
    pub(crate) fn texel_depth(&self, i: usize, j: usize, k: usize) -> f32 {
        match &self.texels {
            Texels::Depth(v) => v.get(self.index(i, j, k)).copied().unwrap_or(0.0),
            _ => 0.0,
        }
    }

    /// Writes texel (i, j, k) from RGBA components (clamped) or a depth value.
    pub(crate) fn store(&mut self, i: usize, j: usize, k: usize, c: [f32; 4]) {
        let at = self.index(i, j, k);
        let base = self.base;
        match &mut self.texels {
            Texels::Rgba8(v) => {
                if let Some(t) = v.get_mut(at * 4..at * 4 + 4) {
                    t.copy_from_slice(&base.select(c));
                }
            }
            Texels::Depth(v) => {
                if let Some(t) = v.get_mut(at) {
                    *t = c[0].clamp(0.0, 1.0);
                }
            }
            Texels::None => {}
        }
    }

    /// Writes the stencil index of texel (i, j, k) (no-op for images without stencil).
    pub(crate) fn store_stencil(&mut self, i: usize, j: usize, k: usize, s: u8) {
        let at = self.index(i, j, k);
        if let Some(t) = self.stencil.get_mut(at) {
            *t = s;
        }
    }

    /// Texel (i, j, k) as the RGBA group glGetTexImage returns (table 6.1), or the depth in
    /// the first component.
    pub(crate) fn fetch(&self, i: usize, j: usize, k: usize) -> [f32; 4] {
        if self.base == BaseFormat::Depth {
            return [self.texel_depth(i, j, k), 0.0, 0.0, 1.0];
        }
        self.texel_rgba8(i, j, k).map(|b| b as f32 / 255.0)
    }
}
