//! The `pixel` commands: Bitmap (spec 3.7), DrawPixels (3.6.4, 4.3.1), CopyPixels (4.3.3)
//! and ReadPixels (4.3.2), with the errors of their man pages.

use super::format::{GroupKind, PixelDesc, PixelFormat, PixelType};
use super::pack::pack;
use super::pipeline::transfer;
use super::rect::raster_fragment;
use super::store::Layout;
use super::unpack::Groups;
use crate::context::Context;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::raster::Fragment;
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
        let base = raster_fragment(self);
        let mut frags = Vec::new();
        match &groups {
            Groups::Color(colors) => self.for_each_zoomed(w, h, |x, y, g| {
                let c = colors[g].map(|v| v.clamp(0.0, 1.0));
                frags.push(Fragment {
                    x,
                    y,
                    color: c,
                    ..base
                });
            }),
            Groups::Depth(depths) => self.for_each_zoomed(w, h, |x, y, g| {
                frags.push(Fragment {
                    x,
                    y,
                    z: depths[g].clamp(0.0, 1.0),
                    ..base
                });
            }),
            Groups::Index(stencil) => {
                let mut writes = Vec::new();
                self.for_each_zoomed(w, h, |x, y, g| writes.push((x, y, stencil[g] as i64)));
                self.write_stencil_pixels(&writes);
                return;
            }
        }
        if !frags.is_empty() {
            let st = self.render_state();
            self.renderer.fragments(&st, frags);
        }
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
        data: Option<Vec<u8>>,
    ) {
        if w < 0 || h < 0 {
            return self.set_error(GlError::InvalidValue);
        }
        if !self.state.current.raster_valid {
            return;
        }
        if self.vertex.render_mode() != GL_RENDER {
            self.raster_feedback(GL_BITMAP_TOKEN);
        } else if let (Some(bits), Some(fb)) = (data.as_deref(), self.fb.as_ref()) {
            let (ww, wh) = {
                let g = fb.lock().unwrap_or_else(|e| e.into_inner());
                (g.width() as i32, g.height() as i32)
            };
            let desc = PixelDesc::new(GL_COLOR_INDEX, GL_BITMAP).expect("valid pair");
            if let Some(lay) = Layout::new(&self.state.unpack, desc, w, h, 1, false) {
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
                let base = raster_fragment(self);
                let mut frags = Vec::new();
                // Only the part of the bitmap inside the window makes fragments.
                let span = |o: i64, n: usize, lim: i32| {
                    (
                        (-o).clamp(0, n as i64) as usize,
                        (lim as i64 - o).clamp(0, n as i64) as usize,
                    )
                };
                let (i0, i1) = span(x0, lay.w, ww);
                let (j0, j1) = span(y0, lay.h, wh);
                for j in j0..j1 {
                    let y = y0 + j as i64;
                    for i in i0..i1 {
                        let x = x0 + i as i64;
                        let (byte, mask) = lay.bit(i, j, 0);
                        if bits.get(byte).is_some_and(|b| b & mask != 0) {
                            frags.push(Fragment {
                                x: x as i32,
                                y: y as i32,
                                ..base
                            });
                        }
                    }
                }
                if !frags.is_empty() {
                    let st = self.render_state();
                    self.renderer.fragments(&st, frags);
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
        data: Option<Vec<u8>>,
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
            let groups = self
                .unpack_transfer(desc, [w, h, 1], false, data.as_deref())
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
