//! The pixel paths shared by DrawPixels, ReadPixels, CopyPixels and the texture image commands:
//! unpacking with the UNPACK modes followed by the pixel transfer operations (spec 3.6.4-3.6.5),
//! and obtaining groups from the framebuffer (spec 4.3.2 "Obtaining Pixels from the
//! Framebuffer", "Conversion of RGBA values", "Conversion of Depth values").

use super::format::{GroupKind, PixelDesc};
use super::store::{Layout, PixelStoreModes};
use super::transfer::{index_to_rgba, transfer_color, transfer_depth, transfer_stencil};
use super::transfer::{PixelMaps, PixelTransferModes};
use super::unpack::{unpack, Groups};
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::framebuffer::ColorBuffer;

/// Applies the pixel transfer operations (spec 3.6.5) to groups of `kind`. Colour indices
/// become RGBA (every user of this path needs RGBA groups: rasterization in RGBA mode and
/// texture images); stencil indices stay indices (integral).
pub fn transfer(t: &PixelTransferModes, maps: &PixelMaps, kind: GroupKind, g: Groups) -> Groups {
    match (kind, g) {
        (GroupKind::Color, Groups::Color(v)) => {
            if t.color_is_identity() {
                Groups::Color(v)
            } else {
                Groups::Color(v.into_iter().map(|c| transfer_color(t, maps, c)).collect())
            }
        }
        (GroupKind::Depth, Groups::Depth(v)) => {
            Groups::Depth(v.into_iter().map(|z| transfer_depth(t, z)).collect())
        }
        (GroupKind::Index, Groups::Index(v)) => {
            Groups::Color(v.into_iter().map(|i| index_to_rgba(t, maps, i)).collect())
        }
        (GroupKind::Stencil, Groups::Index(v)) => Groups::Index(
            v.into_iter()
                .map(|s| transfer_stencil(t, maps, s) as f64)
                .collect(),
        ),
        (_, g) => g,
    }
}

impl Context {
    /// Unpacks a w*h*d image from client memory with the UNPACK modes and applies pixel
    /// transfer. `three_d` selects the 3D layout (SKIP_IMAGES, IMAGE_HEIGHT). A missing `data`
    /// (null pointer) reads as zeros. None when the layout overflows or the groups cannot be
    /// allocated (the caller reports GL_OUT_OF_MEMORY).
    pub(crate) fn unpack_transfer(
        &self,
        modes: &PixelStoreModes,
        desc: PixelDesc,
        size: [i32; 3],
        three_d: bool,
        data: Option<&[u8]>,
    ) -> Option<Groups> {
        let lay = Layout::new(modes, desc, size[0], size[1], size[2], three_d)?;
        let g = unpack(&lay, data.unwrap_or(&[]))?;
        Some(transfer(
            &self.state.pixel_transfer,
            &self.state.pixel_maps,
            desc.format.kind(),
            g,
        ))
    }

    /// The colour buffer glReadBuffer selects.
    pub(crate) fn read_color_buffer(&self) -> ColorBuffer {
        match self.state.pixel_mode.read_buffer {
            GL_BACK | GL_BACK_LEFT | GL_BACK_RIGHT => ColorBuffer::Back,
            _ => ColorBuffer::Front,
        }
    }

    /// Reads a w*h rectangle of the framebuffer as groups of `kind` (before pixel transfer),
    /// rows bottom to top. Colour: RGBA in [0,1]; depth: [0,1]; stencil: indices. Pixels
    /// outside the window read as zero. INVALID_OPERATION when the framebuffer has no such
    /// buffer (or no framebuffer is bound).
    pub(crate) fn read_groups(
        &mut self,
        kind: GroupKind,
        x: i32,
        y: i32,
        w: usize,
        h: usize,
    ) -> GlResult<Groups> {
        self.flush_rendering();
        let buffer = self.read_color_buffer();
        let fb = self.read_fb.as_ref().ok_or(GlError::InvalidOperation)?;
        let fb = fb.lock().unwrap_or_else(|e| e.into_inner());
        let n = w.checked_mul(h).ok_or(GlError::OutOfMemory)?;
        let (wu, hu) = (w as u32, h as u32);
        match kind {
            GroupKind::Color | GroupKind::Index => {
                let mut bytes = Vec::new();
                bytes
                    .try_reserve_exact(n.checked_mul(4).ok_or(GlError::OutOfMemory)?)
                    .map_err(|_| GlError::OutOfMemory)?;
                bytes.resize(n * 4, 0);
                fb.read_rgba8(buffer, x, y, wu, hu, &mut bytes, w * 4);
                let no_alpha = fb.config().alpha_bits == 0;
                Ok(Groups::Color(
                    bytes
                        .chunks_exact(4)
                        .map(|p| {
                            let a = if no_alpha { 1.0 } else { p[3] as f32 / 255.0 };
                            [
                                p[0] as f32 / 255.0,
                                p[1] as f32 / 255.0,
                                p[2] as f32 / 255.0,
                                a,
                            ]
                        })
                        .collect(),
                ))
            }
            GroupKind::Depth => {
                if fb.config().depth_bits == 0 {
                    return Err(GlError::InvalidOperation);
                }
                let mut d = Vec::new();
                d.try_reserve_exact(n).map_err(|_| GlError::OutOfMemory)?;
                d.resize(n, 0u32);
                fb.read_depth_u32(x, y, wu, hu, &mut d);
                Ok(Groups::Depth(
                    d.into_iter()
                        .map(|v| (v as f64 / u32::MAX as f64) as f32)
                        .collect(),
                ))
            }
            GroupKind::Stencil => {
                if fb.config().stencil_bits == 0 {
                    return Err(GlError::InvalidOperation);
                }
                let mut s = Vec::new();
                s.try_reserve_exact(n).map_err(|_| GlError::OutOfMemory)?;
                s.resize(n, 0u8);
                fb.read_stencil(x, y, wu, hu, &mut s);
                Ok(Groups::Index(s.into_iter().map(|v| v as f64).collect()))
            }
        }
    }

    /// Writes stencil indices produced by DrawPixels/CopyPixels (spec 4.3.1): each pair passes
    /// the pixel ownership (window bounds) and scissor tests only, and is written masked by
    /// the stencil writemask. Index values are masked to the stencil bits (final conversion).
    pub(crate) fn write_stencil_pixels(&mut self, writes: &[(i32, i32, i64)]) {
        self.flush_rendering();
        let sc = &self.state.scissor;
        let (enabled, rect) = (sc.enabled, sc.rect);
        let mask = (self.state.stencil.writemask & 0xff) as u8;
        let Some(fb) = self.fb.as_ref() else { return };
        let mut fb = fb.lock().unwrap_or_else(|e| e.into_inner());
        for &(x, y, v) in writes {
            if enabled
                && !(x >= rect[0] && x < rect[0] + rect[2] && y >= rect[1] && y < rect[1] + rect[3])
            {
                continue;
            }
            fb.write_stencil(x, y, 1, 1, &[(v & 0xff) as u8], mask);
        }
    }

    /// ReadPixels fast path: GL_RGBA / GL_UNSIGNED_BYTE with no pixel transfer is a row copy
    /// of the RGBA8 colour buffer (the general path gives the same bytes). Returns false when
    /// the path does not apply.
    pub(crate) fn read_rgba8_direct(
        &mut self,
        lay: &Layout,
        x: i32,
        y: i32,
        dest: &mut [u8],
    ) -> bool {
        use super::format::{PixelFormat, PixelType};
        if lay.desc.format != PixelFormat::Rgba
            || lay.desc.ty != PixelType::U8
            || !self.state.pixel_transfer.color_is_identity()
            || lay.size() > dest.len()
        {
            return false;
        }
        self.flush_rendering();
        let buffer = self.read_color_buffer();
        let Some(fb) = self.read_fb.as_ref() else {
            return false;
        };
        let fb = fb.lock().unwrap_or_else(|e| e.into_inner());
        if fb.config().alpha_bits == 0 {
            return false;
        }
        let row = lay.w * 4;
        for j in 0..lay.h {
            let off = lay.group_offset(0, j, 0);
            fb.read_rgba8(
                buffer,
                x,
                y + j as i32,
                lay.w as u32,
                1,
                &mut dest[off..off + row],
                row,
            );
        }
        true
    }

    /// ReadPixels fast path for GL_DEPTH_COMPONENT / GL_UNSIGNED_INT without depth scale or
    /// bias: the depth buffer's values widened to 32 bits are the result (table 4.6 with the
    /// stored fixed-point value), without a round trip through f32 that would lose low bits.
    pub(crate) fn read_depth_u32_direct(
        &mut self,
        lay: &Layout,
        x: i32,
        y: i32,
        dest: &mut [u8],
    ) -> bool {
        use super::format::{PixelFormat, PixelType};
        let t = &self.state.pixel_transfer;
        if lay.desc.format != PixelFormat::DepthComponent
            || lay.desc.ty != PixelType::U32
            || t.depth_scale != 1.0
            || t.depth_bias != 0.0
        {
            return false;
        }
        self.flush_rendering();
        let Some(fb) = self.read_fb.as_ref() else {
            return false;
        };
        let fb = fb.lock().unwrap_or_else(|e| e.into_inner());
        let mut row = vec![0u32; lay.w];
        for j in 0..lay.h {
            fb.read_depth_u32(x, y + j as i32, lay.w as u32, 1, &mut row);
            for (i, &d) in row.iter().enumerate() {
                let mut b = d.to_ne_bytes();
                if lay.swap_bytes {
                    b.reverse();
                }
                let off = lay.group_offset(i, j, 0);
                if let Some(dst) = dest.get_mut(off..off + 4) {
                    dst.copy_from_slice(&b);
                }
            }
        }
        true
    }
}
