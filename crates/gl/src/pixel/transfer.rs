//! Pixel transfer modes and pixel maps (spec 3.6.3, tables 3.2 and 3.3) and the pixel transfer
//! operations they control (spec 3.6.5): scale and bias, index shift and offset, and the
//! RGBA-to-RGBA, index-to-RGBA, index-to-index and stencil lookups. The imaging subset is not
//! supported, so its operations (colour tables, convolution, colour matrix) never apply.

use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::limits::MAX_PIXEL_MAP_TABLE;

/// The glPixelTransfer state (table 3.2). `State::pixel_transfer`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelTransferModes {
    pub map_color: bool,
    pub map_stencil: bool,
    pub index_shift: i32,
    pub index_offset: i32,
    /// RED/GREEN/BLUE/ALPHA_SCALE.
    pub scale: [f32; 4],
    pub bias: [f32; 4],
    pub depth_scale: f32,
    pub depth_bias: f32,
}

impl Default for PixelTransferModes {
    fn default() -> Self {
        PixelTransferModes {
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
        }
    }
}

impl PixelTransferModes {
    /// glPixelTransfer (spec 3.6.3). Unknown pnames (the imaging subset's included, as
    /// ARB_imaging is not exposed) give INVALID_ENUM.
    pub fn set(&mut self, pname: u32, v: f32) -> GlResult {
        let int = v.round().clamp(i32::MIN as f32, i32::MAX as f32) as i32;
        match pname {
            GL_MAP_COLOR => self.map_color = v != 0.0,
            GL_MAP_STENCIL => self.map_stencil = v != 0.0,
            GL_INDEX_SHIFT => self.index_shift = int,
            GL_INDEX_OFFSET => self.index_offset = int,
            GL_RED_SCALE => self.scale[0] = v,
            GL_GREEN_SCALE => self.scale[1] = v,
            GL_BLUE_SCALE => self.scale[2] = v,
            GL_ALPHA_SCALE => self.scale[3] = v,
            GL_RED_BIAS => self.bias[0] = v,
            GL_GREEN_BIAS => self.bias[1] = v,
            GL_BLUE_BIAS => self.bias[2] = v,
            GL_ALPHA_BIAS => self.bias[3] = v,
            GL_DEPTH_SCALE => self.depth_scale = v,
            GL_DEPTH_BIAS => self.depth_bias = v,
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// The value of a glPixelTransfer pname for glGet (None: not a transfer pname).
    pub fn get(&self, pname: u32) -> Option<f32> {
        Some(match pname {
            GL_MAP_COLOR => self.map_color as i32 as f32,
            GL_MAP_STENCIL => self.map_stencil as i32 as f32,
            GL_INDEX_SHIFT => self.index_shift as f32,
            GL_INDEX_OFFSET => self.index_offset as f32,
            GL_RED_SCALE => self.scale[0],
            GL_GREEN_SCALE => self.scale[1],
            GL_BLUE_SCALE => self.scale[2],
            GL_ALPHA_SCALE => self.scale[3],
            GL_RED_BIAS => self.bias[0],
            GL_GREEN_BIAS => self.bias[1],
            GL_BLUE_BIAS => self.bias[2],
            GL_ALPHA_BIAS => self.bias[3],
            GL_DEPTH_SCALE => self.depth_scale,
            GL_DEPTH_BIAS => self.depth_bias,
            _ => return None,
        })
    }

    /// Whether colour groups pass through unchanged (lets callers take fast paths).
    pub fn color_is_identity(&self) -> bool {
        !self.map_color && self.scale == [1.0; 4] && self.bias == [0.0; 4]
    }
}

/// The ten pixel maps (table 3.3), in the order of GL_PIXEL_MAP_I_TO_I.. GL_PIXEL_MAP_A_TO_A
/// (0x0C70..0x0C79). `State::pixel_maps`.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelMaps {
    pub maps: [Vec<f32>; 10],
}

impl Default for PixelMaps {
    fn default() -> Self {
        PixelMaps {
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

const I_TO_I: usize = 0;
const S_TO_S: usize = 1;
const I_TO_R: usize = 2;
const R_TO_R: usize = 6;

impl PixelMaps {
    /// Index (0..10) of a GL_PIXEL_MAP_* enum, or None.
    pub fn index_of(map: u32) -> Option<usize> {
        (GL_PIXEL_MAP_I_TO_I..=GL_PIXEL_MAP_A_TO_A)
            .contains(&map)
            .then(|| (map - GL_PIXEL_MAP_I_TO_I) as usize)
    }

    /// glPixelMap (spec 3.6.3): unknown map INVALID_ENUM; size < 1 or > MAX_PIXEL_MAP_TABLE,
    /// or not a power of two for the maps addressed by an index, INVALID_VALUE. Stencil
    /// entries are rounded to integers; colour component entries (the I_TO_x and x_TO_x maps)
    /// are clamped to [0, 1] when specified (glPixelMap man page; as Mesa).
    pub fn set(&mut self, map: u32, values: &[f32]) -> GlResult {
        let i = Self::index_of(map).ok_or(GlError::InvalidEnum)?;
        let n = values.len();
        if !(1..=MAX_PIXEL_MAP_TABLE).contains(&n) || (i < R_TO_R && !n.is_power_of_two()) {
            return Err(GlError::InvalidValue);
        }
        self.maps[i] = if i == S_TO_S {
            values.iter().map(|v| v.round()).collect()
        } else if i >= I_TO_R {
            values.iter().map(|v| v.clamp(0.0, 1.0)).collect()
        } else {
            values.to_vec()
        };
        Ok(())
    }

    /// glGetPixelMap: the map's entries (None: unknown map).
    pub fn get(&self, map: u32) -> Option<&[f32]> {
        Self::index_of(map).map(|i| self.maps[i].as_slice())
    }

    /// GL_PIXEL_MAP_*_SIZE for glGet (the `_SIZE` enums are 0x0CB0..0x0CB9).
    pub fn size_of(&self, size_pname: u32) -> Option<usize> {
        (GL_PIXEL_MAP_I_TO_I_SIZE..=GL_PIXEL_MAP_A_TO_A_SIZE)
            .contains(&size_pname)
            .then(|| self.maps[(size_pname - GL_PIXEL_MAP_I_TO_I_SIZE) as usize].len())
    }

    fn by_index(&self, m: usize, index: i64) -> f32 {
        let t = &self.maps[m];
        t[(index & (t.len() as i64 - 1)) as usize]
    }
}

/// Applies the RGBA path of spec 3.6.5 to one group: scale and bias, then the RGBA-to-RGBA
/// lookup when MAP_COLOR is set. The result is not clamped (final conversion does that).
pub fn transfer_color(t: &PixelTransferModes, maps: &PixelMaps, c: [f32; 4]) -> [f32; 4] {
    let mut out = [0.0; 4];
    for i in 0..4 {
        let mut v = c[i] * t.scale[i] + t.bias[i];
        if t.map_color {
            let m = &maps.maps[R_TO_R + i];
            let a = (v.clamp(0.0, 1.0) * (m.len() - 1) as f32).round() as usize;
            v = m[a.min(m.len() - 1)];
        }
        out[i] = v;
    }
    out
}

/// Depth components: scale and bias (spec 3.6.5); clamped later by the final conversion.
pub fn transfer_depth(t: &PixelTransferModes, z: f32) -> f32 {
    z * t.depth_scale + t.depth_bias
}

/// Index arithmetic (spec 3.6.5): shift by |INDEX_SHIFT| (left if positive), add INDEX_OFFSET.
/// Indices are kept as f64 fixed-point values; the shift is exact for the integer part.
pub fn shift_offset(t: &PixelTransferModes, i: f64) -> f64 {
    let s = t.index_shift.clamp(-64, 64);
    i * 2f64.powi(s) + t.index_offset as f64
}

/// A colour index group after arithmetic, converted to RGBA through the I_TO_x maps (spec
/// 3.6.5 "Color Index Lookup", needed whenever RGBA groups are required).
pub fn index_to_rgba(t: &PixelTransferModes, maps: &PixelMaps, i: f64) -> [f32; 4] {
    let i = shift_offset(t, i).round() as i64;
    std::array::from_fn(|c| maps.by_index(I_TO_R + c, i))
}

/// A colour index group kept as an index (ReadPixels of COLOR_INDEX is not possible in RGBA
/// mode, so this serves index textures' I_TO_I path only when MAP_COLOR is set).
pub fn index_to_index(t: &PixelTransferModes, maps: &PixelMaps, i: f64) -> f64 {
    let i = shift_offset(t, i);
    if t.map_color {
        maps.by_index(I_TO_I, i.round() as i64) as f64
    } else {
        i
    }
}

/// A stencil index group: arithmetic, then the S_TO_S lookup when MAP_STENCIL is set. The
/// integer part of the shifted index is used (spec 3.6.5 "the integer index"; shifts are
/// zero-filled).
pub fn transfer_stencil(t: &PixelTransferModes, maps: &PixelMaps, s: f64) -> i64 {
    let s = shift_offset(t, s).floor() as i64;
    if t.map_stencil {
        maps.by_index(S_TO_S, s) as i64
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_bias_and_color_maps() {
        let mut t = PixelTransferModes::default();
        let mut m = PixelMaps::default();
        t.set(GL_RED_SCALE, 2.0).unwrap();
        t.set(GL_BLUE_BIAS, 0.25).unwrap();
        assert_eq!(
            transfer_color(&t, &m, [0.25, 0.5, 0.5, 1.0]),
            [0.5, 0.5, 0.75, 1.0]
        );
        m.set(GL_PIXEL_MAP_G_TO_G, &[0.0, 0.1, 0.2, 0.9]).unwrap();
        t.set(GL_MAP_COLOR, 1.0).unwrap();
        // G: 0.5 * 3 = 1.5 rounds to 2 -> 0.2; the R/B/A maps have one entry (0.0).
        assert_eq!(
            transfer_color(&t, &m, [0.25, 0.5, 0.5, 1.0]),
            [0.0, 0.2, 0.0, 0.0]
        );
    }

    #[test]
    fn index_and_stencil_paths() {
        let mut t = PixelTransferModes::default();
        let mut m = PixelMaps::default();
        m.set(GL_PIXEL_MAP_I_TO_R, &[0.0, 0.5, 1.0, 0.25]).unwrap();
        t.set(GL_INDEX_SHIFT, 1.0).unwrap();
        t.set(GL_INDEX_OFFSET, 1.0).unwrap();
        // 3 << 1 + 1 = 7, & 3 = 3.
        assert_eq!(index_to_rgba(&t, &m, 3.0)[0], 0.25);
        t.set(GL_INDEX_SHIFT, -1.0).unwrap();
        t.set(GL_INDEX_OFFSET, 0.0).unwrap();
        assert_eq!(transfer_stencil(&t, &m, 6.0), 3);
        m.set(GL_PIXEL_MAP_S_TO_S, &[7.0, 6.0]).unwrap();
        t.set(GL_MAP_STENCIL, 1.0).unwrap();
        assert_eq!(transfer_stencil(&t, &m, 6.0), 6);
    }

    #[test]
    fn map_errors() {
        let mut m = PixelMaps::default();
        assert_eq!(
            m.set(GL_PIXEL_MAP_I_TO_I, &[0.0; 3]),
            Err(GlError::InvalidValue)
        );
        assert_eq!(m.set(GL_PIXEL_MAP_R_TO_R, &[]), Err(GlError::InvalidValue));
        assert_eq!(
            m.set(GL_PIXEL_MAP_R_TO_R, &[0.0; 257]),
            Err(GlError::InvalidValue)
        );
        assert_eq!(m.set(0x1234, &[0.0]), Err(GlError::InvalidEnum));
        m.set(GL_PIXEL_MAP_R_TO_R, &[0.0; 3]).unwrap();
        assert_eq!(m.size_of(GL_PIXEL_MAP_R_TO_R_SIZE), Some(3));
        let mut t = PixelTransferModes::default();
        assert_eq!(
            t.set(GL_POST_COLOR_MATRIX_RED_SCALE, 1.0),
            Err(GlError::InvalidEnum)
        );
    }
}
