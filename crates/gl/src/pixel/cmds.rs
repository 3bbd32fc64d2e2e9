//! The `pixel` commands: Bitmap (spec 3.7), DrawPixels (3.6.4, 4.3.1), CopyPixels (4.3.3)
//! and ReadPixels (4.3.2), with the errors of their man pages.

use super::draw::{Coverage, Source, SourceData};
use super::format::{GroupKind, PixelDesc, PixelFormat, PixelType};
use super::pack::pack;
use super::pipeline::transfer;
use super::store::{unpack_modes, Layout};
use super::unpack::Groups;
use super::words::WordLayout;
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::types::*;

/// INVALID_OPERATION when `fb` lacks the buffer of `kind` groups (no framebuffer: no error).
fn check_buffer_in(
    fb: Option<&crate::framebuffer::SharedFramebuffer>,
    kind: GroupKind,
) -> GlResult {
    let Some(fb) = fb else {
        return Ok(());
    };
    let cfg = *fb.lock().unwrap_or_else(|e| e.into_inner()).config();
    match kind {
        GroupKind::Depth if cfg.depth_bits == 0 => Err(GlError::InvalidOperation),
        GroupKind::Stencil if cfg.stencil_bits == 0 => Err(GlError::InvalidOperation),
        _ => Ok(()),
    }
}

impl Context {
    fn pixel_result<T>(&mut self, r: GlResult<T>) -> Option<T> {
        r.map_err(|e| self.set_error(e)).ok()
    }

    /// INVALID_OPERATION when the draw framebuffer lacks the buffer groups of `kind` go to.
    fn check_buffer_for(&self, kind: GroupKind) -> GlResult {
        check_buffer_in(self.fb.as_ref(), kind)
    }

    /// INVALID_OPERATION when the read framebuffer lacks the buffer groups of `kind` come from.
    fn check_read_buffer_for(&self, kind: GroupKind) -> GlResult {
        check_buffer_in(self.read_fb.as_ref(), kind)
    }

    /// Rasterizes transferred groups of a w*h rectangle at the current raster position
    /// (spec 3.6.4 "Conversion to Fragments"; stencil groups per 4.3.1).
    fn draw_groups(&mut self, w: usize, h: usize, groups: Groups) {
        if !self.state.current.raster_valid || self.fb.is_none() {
            return;
        }
        let data = match groups {
            Groups::Color(colors) => SourceData::Colors(colors),
            Groups::Depth(depths) => SourceData::Depths(depths),
            Groups::Index(stencil) => {
                let mut writes = Vec::new();
                self.for_each_zoomed(w, h, |x, y, g| writes.push((x, y, stencil[g] as i64)));
                self.write_stencil_pixels(&writes);
                return;
            }
        };
        let cov = self.zoomed_coverage(w, h);
        let src = Source {
            data,
            gx0: 0,
            gy0: 0,
            stride: w,
        };
        self.draw_rect(&cov, &src);
    }

    /// The window pixels a w*h rectangle of groups covers at the current raster position
    /// under PixelZoom, within the write rectangle.
    fn zoomed_coverage(&mut self, w: usize, h: usize) -> Coverage {
        let pos = self.state.current.raster_pos;
        let zoom = [self.state.pixel_mode.zoom_x, self.state.pixel_mode.zoom_y];
        let clip = self.render_state().write_rect();
        Coverage::zoomed([pos[0], pos[1]], zoom, w, h, clip)
    }

    /// DrawPixels of 8-bit colour data without pixel transfer: the covered groups are
    /// unpacked straight to RGBA8 words (`words`), the same values the general path makes.
    /// False, having done nothing, when the path does not apply.
    fn draw_words(&mut self, lay: &Layout, data: Option<&[u8]>) -> bool {
        let Some(data) = data else { return false };
        let Some(wl) = WordLayout::new(lay, &self.state.pixel_transfer, data.len()) else {
            return false;
        };
        if !self.state.current.raster_valid || self.fb.is_none() {
            return true;
        }
        let cov = self.zoomed_coverage(lay.w, lay.h);
        if cov.is_empty() {
            return true;
        }
        let [gx0, gy0, gx1, gy1] = cov.groups();
        let stride = gx1 - gx0;
        let mut words = vec![0u32; stride * (gy1 - gy0)];
        for (j, row) in words.chunks_exact_mut(stride.max(1)).enumerate() {
            wl.row(data, gx0, gy0 + j, row);
        }
        let src = Source {
            data: SourceData::Words(words),
            gx0,
            gy0,
            stride,
        };
        self.draw_rect(&cov, &src);
        true
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn cmd_bitmap(
        &mut self,
        w: i32,
        h: i32,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        data: Option<Pixels>,
    ) {
        if w < 0 || h < 0 {
            return self.set_error(GlError::InvalidValue);
        }
        if !self.state.current.raster_valid {
            return;
        }
        if self.vertex.render_mode() != GL_RENDER {
            self.raster_feedback(GL_BITMAP_TOKEN);
        } else if let (
            Some(Pixels {
                unpack,
                bytes: bits,
            }),
            true,
        ) = (&data, self.fb.is_some())
        {
            let desc = PixelDesc::new(GL_COLOR_INDEX, GL_BITMAP).expect("valid pair");
            if let Some(lay) = Layout::new(unpack, desc, w, h, 1, false) {
                let pos = self.state.current.raster_pos;
                // Clamped so that the window arithmetic below cannot overflow.
                const FAR: f32 = (1u64 << 40) as f32;
                // Spec 3.7: the corner is floor(raster position - origin). A position meant to
                // be a whole pixel often arrives a rounding error below it from the
                // transforms (242 as 241.99998), so, as Mesa does, a small epsilon is added
                // before the floor.
                const EPSILON: f32 = 1e-4;
                let x0 = (pos[0] - xorig + EPSILON).floor().clamp(-FAR, FAR) as i64;
                let y0 = (pos[1] - yorig + EPSILON).floor().clamp(-FAR, FAR) as i64;
                let clip = self.render_state().write_rect();
                let cov = Coverage::unzoomed(x0, y0, lay.w, lay.h, clip);
                if !cov.is_empty() {
                    let [gx0, gy0, gx1, gy1] = cov.groups();
                    let mut set = Vec::with_capacity((gx1 - gx0) * (gy1 - gy0));
                    for j in gy0..gy1 {
                        for i in gx0..gx1 {
                            let (byte, mask) = lay.bit(i, j, 0);
                            set.push(bits.get(byte).is_some_and(|b| b & mask != 0));
                        }
                    }
                    let src = Source {
                        data: SourceData::Bits(set),
                        gx0,
                        gy0,
                        stride: gx1 - gx0,
                    };
                    self.draw_rect(&cov, &src);
                }
            }
        }
        // Spec 3.7: the raster position advances even when nothing was drawn.
        self.state.current.raster_pos[0] += xmove;
        self.state.current.raster_pos[1] += ymove;
    }

    pub(crate) fn cmd_draw_pixels(
        &mut self,
        w: i32,
        h: i32,
        format: u32,
        ty: u32,
        data: Option<Pixels>,
    ) {
        let r = (|| {
            let desc = PixelDesc::new(format, ty)?;
            if w < 0 || h < 0 {
                return Err(GlError::InvalidValue);
            }
            let kind = desc.format.kind();
            self.check_buffer_for(kind)?;
            if self.vertex.render_mode() != GL_RENDER {
                self.raster_feedback(GL_DRAW_PIXEL_TOKEN);
                return Ok(());
            }
            if !self.state.current.raster_valid {
                return Ok(());
            }
            let modes = unpack_modes(&data);
            let bytes = data.as_ref().map(|p| &*p.bytes);
            let lay = Layout::new(&modes, desc, w, h, 1, false).ok_or(GlError::OutOfMemory)?;
            if self.draw_words(&lay, bytes) {
                return Ok(());
            }
            let groups = self
                .unpack_transfer(&modes, desc, [w, h, 1], false, bytes)
                .ok_or(GlError::OutOfMemory)?;
            self.draw_groups(w as usize, h as usize, groups);
            Ok(())
        })();
        self.pixel_result(r);
    }

    /// CopyPixels (spec 4.3.3). Besides GL 1.5's COLOR, DEPTH and STENCIL, the type may be
    /// GL_DEPTH_STENCIL (EXT_packed_depth_stencil, GL 3.0), as Mesa accepts without
    /// advertising the extension (piglit's fbo-depthstencil copypixels default_fb uses it): both
    /// rectangles are read before either is written, then the depth groups are drawn as
    /// fragments and the stencil groups written as for STENCIL (4.3.1), i.e. the same as a
    /// DEPTH copy followed by a STENCIL copy of the same source.
    pub(crate) fn cmd_copy_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, ty: u32) {
        let r = (|| {
            let kinds: &[GroupKind] = match ty {
                GL_COLOR => &[GroupKind::Color],
                GL_DEPTH => &[GroupKind::Depth],
                GL_STENCIL => &[GroupKind::Stencil],
                GL_DEPTH_STENCIL => &[GroupKind::Depth, GroupKind::Stencil],
                _ => return Err(GlError::InvalidEnum),
            };
            if w < 0 || h < 0 {
                return Err(GlError::InvalidValue);
            }
            for &kind in kinds {
                self.check_read_buffer_for(kind)?;
                self.check_buffer_for(kind)?;
            }
            if self.vertex.render_mode() != GL_RENDER {
                self.raster_feedback(GL_COPY_PIXEL_TOKEN);
                return Ok(());
            }
            if !self.state.current.raster_valid || self.fb.is_none() || self.read_fb.is_none() {
                return Ok(());
            }
            let mut read = Vec::with_capacity(kinds.len());
            for &kind in kinds {
                let g = self.read_groups(kind, x, y, w as usize, h as usize)?;
                read.push(transfer(
                    &self.state.pixel_transfer,
                    &self.state.pixel_maps,
                    kind,
                    g,
                ));
            }
            for g in read {
                self.draw_groups(w as usize, h as usize, g);
            }
            Ok(())
        })();
        self.pixel_result(r);
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn cmd_read_pixels(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: u32,
        ty: u32,
        mut dest: Vec<u8>,
    ) -> Reply {
        let r = (|| {
            let desc = PixelDesc::new(format, ty)?;
            if w < 0 || h < 0 {
                return Err(GlError::InvalidValue);
            }
            // RGBA mode only: no colour indices to read (spec 4.3.2).
            if desc.format == PixelFormat::ColorIndex {
                return Err(GlError::InvalidOperation);
            }
            let kind = desc.format.kind();
            self.check_read_buffer_for(kind)?;
            if desc.ty == PixelType::Bitmap && kind != GroupKind::Stencil {
                return Err(GlError::InvalidEnum);
            }
            let lay =
                Layout::new(&self.state.pack, desc, w, h, 1, false).ok_or(GlError::InvalidValue)?;
            if self.read_fb.is_none() || w == 0 || h == 0 {
                return Ok(());
            }
            if self.read_rgba8_direct(&lay, x, y, &mut dest)
                || self.read_depth_u32_direct(&lay, x, y, &mut dest)
            {
                return Ok(());
            }
            let g = self.read_groups(kind, x, y, w as usize, h as usize)?;
            let g = transfer(&self.state.pixel_transfer, &self.state.pixel_maps, kind, g);
            pack(&lay, &mut dest, &g);
            Ok(())
        })();
        self.pixel_result(r);
        Reply::Bytes(dest)
    }
}
