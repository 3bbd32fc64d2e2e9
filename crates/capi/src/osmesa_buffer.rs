//! The application's OSMesa colour buffer. softgl renders into its own `gl::Framebuffer` (whose
//! initial contents are zero: as with Mesa, the buffer's contents at OSMesaMakeCurrent are not
//! read) and copies it into the application's memory, converted to the context's format and
//! honouring OSMESA_ROW_LENGTH / OSMESA_Y_UP, after glFlush and glFinish, at OSMesaMakeCurrent
//! and at OSMesaGetColorBuffer. A copy of the depth buffer is kept for OSMesaGetDepthBuffer.

use gl::framebuffer::ColorBuffer;
use gl::SharedFramebuffer;

use crate::current::CapiContext;

pub const OSMESA_RGBA: u32 = 0x1908;
pub const OSMESA_BGRA: u32 = 0x1;
pub const OSMESA_ARGB: u32 = 0x2;
pub const OSMESA_RGB: u32 = 0x1907;
pub const OSMESA_BGR: u32 = 0x4;
pub const OSMESA_RGB_565: u32 = 0x5;

/// Bytes per pixel of an OSMesa format, None for formats softgl does not render to.
pub fn bytes_per_pixel(format: u32) -> Option<usize> {
    match format {
        OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB => Some(4),
        OSMESA_RGB | OSMESA_BGR => Some(3),
        OSMESA_RGB_565 => Some(2),
        _ => None,
    }
}

/// Bytes per pixel of a buffer of `format` and component type `ty` (OSMesaMakeCurrent's
/// `type`), None for combinations Mesa does not render to either: GL_UNSIGNED_BYTE for every
/// format but OSMESA_RGB_565 (GL_UNSIGNED_SHORT_5_6_5); GL_UNSIGNED_SHORT and GL_FLOAT for
/// OSMESA_RGBA and OSMESA_RGB (softgl renders 8 bits a channel, converted exactly).
pub fn pixel_bytes(format: u32, ty: u32) -> Option<usize> {
    use gl::enums::{GL_FLOAT, GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_SHORT_5_6_5};
    let channels = match format {
        OSMESA_RGBA => 4,
        OSMESA_RGB => 3,
        _ => 0,
    };
    match (format, ty) {
        (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5) => Some(2),
        (OSMESA_RGB_565, _) => None,
        (_, GL_UNSIGNED_BYTE) => bytes_per_pixel(format),
        (_, GL_UNSIGNED_SHORT) if channels > 0 => Some(channels * 2),
        (_, GL_FLOAT) if channels > 0 => Some(channels * 4),
        _ => None,
    }
}

/// Converts one RGBA8 pixel to `format` with `ty` components.
fn pack_typed(format: u32, ty: u32, p: &[u8], out: &mut [u8]) {
    use gl::enums::{GL_FLOAT, GL_UNSIGNED_SHORT};
    match ty {
        GL_UNSIGNED_SHORT => {
            for (c, o) in p.iter().zip(out.chunks_exact_mut(2)) {
                o.copy_from_slice(&(*c as u16 * 257).to_ne_bytes());
            }
        }
        GL_FLOAT => {
            for (c, o) in p.iter().zip(out.chunks_exact_mut(4)) {
                o.copy_from_slice(&(*c as f32 / 255.0).to_ne_bytes());
            }
        }
        _ => pack(format, p, out),
    }
}

/// What OSMesaMakeCurrent bound: the caller's buffer and how to lay pixels out in it.
pub struct OsmesaBinding {
    pub buffer: usize,
    pub ty: u32,
    pub width: i32,
    pub height: i32,
    /// OSMESA_ROW_LENGTH in pixels (0: the width), copied from the context.
    pub row_length: i32,
    /// OSMESA_Y_UP (row 0 of the buffer is the bottom row), copied from the context.
    pub y_up: bool,
    pub fb: SharedFramebuffer,
    /// Depth values as OSMesaGetDepthBuffer returns them (u16 for 16-bit depth, else u32
    /// holding 24 bits), bottom row first, refreshed by `copy_out`.
    pub depth: Vec<u8>,
}

impl OsmesaBinding {
    /// Pixels from one row of the buffer to the next: OSMESA_ROW_LENGTH, or the width when
    /// that is 0 (or smaller than the width, which would overlap rows).
    fn row_pixels(&self) -> usize {
        self.row_length.max(self.width) as usize
    }

    /// The buffer's row holding GL row `y` (rows count from the bottom in GL).
    fn buffer_row(&self, y: usize) -> usize {
        if self.y_up {
            y
        } else {
            self.height as usize - 1 - y
        }
    }
}

/// Converts one RGBA8 pixel to the bytes of `format`.
fn pack(format: u32, p: &[u8], out: &mut [u8]) {
    match format {
        OSMESA_RGBA => out.copy_from_slice(&p[..4]),
        OSMESA_BGRA => out.copy_from_slice(&[p[2], p[1], p[0], p[3]]),
        OSMESA_ARGB => out.copy_from_slice(&[p[3], p[0], p[1], p[2]]),
        OSMESA_RGB => out.copy_from_slice(&p[..3]),
        OSMESA_BGR => out.copy_from_slice(&[p[2], p[1], p[0]]),
        _ => {
            let v = ((p[0] as u16 >> 3) << 11) | ((p[1] as u16 >> 2) << 5) | (p[2] as u16 >> 3);
            out.copy_from_slice(&v.to_ne_bytes());
        }
    }
}

/// Converts the bytes of one pixel of `format` to RGBA8.
#[cfg(test)]
fn unpack(format: u32, p: &[u8]) -> [u8; 4] {
    match format {
        OSMESA_RGBA => [p[0], p[1], p[2], p[3]],
        OSMESA_BGRA => [p[2], p[1], p[0], p[3]],
        OSMESA_ARGB => [p[1], p[2], p[3], p[0]],
        OSMESA_RGB => [p[0], p[1], p[2], 255],
        OSMESA_BGR => [p[2], p[1], p[0], 255],
        _ => {
            let v = u16::from_ne_bytes([p[0], p[1]]);
            let r = ((v >> 11) & 31) as u32;
            let g = ((v >> 5) & 63) as u32;
            let b = (v & 31) as u32;
            [
                (r * 255 / 31) as u8,
                (g * 255 / 63) as u8,
                (b * 255 / 31) as u8,
                255,
            ]
        }
    }
}

impl CapiContext {
    /// The application's buffer as a byte slice.
    ///
    /// # Safety
    /// OSMesaMakeCurrent's contract: `buffer` holds `row_length * height` pixels, and nothing
    /// else accesses it while the slice lives.
    unsafe fn app_buffer<'a>(b: &OsmesaBinding, bpp: usize) -> &'a mut [u8] {
        let len = b.row_pixels() * b.height as usize * bpp;
        // SAFETY: guaranteed by the caller (see above); the buffer is not otherwise borrowed.
        unsafe { std::slice::from_raw_parts_mut(b.buffer as *mut u8, len) }
    }

    /// Finishes rendering and, when commands ran since the last copy, copies the framebuffer
    /// out into the application's buffer (as Mesa, a glFlush with nothing rendered leaves the
    /// buffer alone), and the depth buffer into its copy once OSMesaGetDepthBuffer asked for it.
    pub fn copy_out(&mut self) {
        let format = self.osmesa_format;
        if self.osmesa.is_none() || !std::mem::take(&mut self.rendered) {
            return;
        }
        if let Some(t) = &mut self.trace {
            crate::trace::frame(
                t,
                &self.gl,
                self.remote.as_ref().and_then(|r| r.drawable()),
                wire::FrameBuffer::Front,
            );
        }
        self.gl.finish();
        if let (Some(r), Some(b)) = (&mut self.remote, &self.osmesa) {
            crate::remote::frame(r, &b.fb);
        }
        let depth_bits = if self.depth_requested {
            self.depth_bits
        } else {
            0
        };
        let Some(b) = &mut self.osmesa else { return };
        let Some(bpp) = pixel_bytes(format, b.ty) else {
            return;
        };
        let (w, h) = (b.width as usize, b.height as usize);
        let fb = b.fb.lock().unwrap_or_else(|e| e.into_inner());
        if depth_bits > 0 {
            let mut full = vec![0u32; w * h];
            fb.read_depth_u32(0, 0, w as u32, h as u32, &mut full);
            b.depth = if depth_bits == 16 {
                full.iter()
                    .flat_map(|v| ((v >> 16) as u16).to_ne_bytes())
                    .collect()
            } else {
                // Z24S8 as Mesa: stencil in the high byte (0 without a stencil buffer).
                let mut stencil = vec![0u8; w * h];
                fb.read_stencil(0, 0, w as u32, h as u32, &mut stencil);
                full.iter()
                    .zip(&stencil)
                    .flat_map(|(z, s)| ((z >> 8) | (*s as u32) << 24).to_ne_bytes())
                    .collect()
            };
        }
        // SAFETY: OSMesaMakeCurrent's contract (see app_buffer).
        let app = unsafe { Self::app_buffer(b, bpp) };
        let row_bytes = b.row_pixels() * bpp;
        if format == OSMESA_RGBA && b.ty == gl::enums::GL_UNSIGNED_BYTE && b.y_up {
            // The framebuffer's own layout: read straight into the buffer.
            fb.read_rgba8(ColorBuffer::Front, 0, 0, w as u32, h as u32, app, row_bytes);
            return;
        }
        let mut rgba = vec![0u8; w * 4];
        for y in 0..h {
            fb.read_rgba8(
                ColorBuffer::Front,
                0,
                y as i32,
                w as u32,
                1,
                &mut rgba,
                w * 4,
            );
            let start = b.buffer_row(y) * row_bytes;
            let dst = &mut app[start..start + w * bpp];
            for (s, d) in rgba.chunks_exact(4).zip(dst.chunks_exact_mut(bpp)) {
                pack_typed(format, b.ty, s, d);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_round_trip() {
        let px = [10u8, 200, 30, 128];
        for f in [OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB] {
            let mut out = [0u8; 4];
            pack(f, &px, &mut out);
            assert_eq!(unpack(f, &out), px, "format {f:#x}");
        }
        let mut out = [0u8; 4];
        pack(OSMESA_ARGB, &px, &mut out);
        assert_eq!(out, [128, 10, 200, 30]);
        let mut rgb = [0u8; 3];
        pack(OSMESA_BGR, &px, &mut rgb);
        assert_eq!(rgb, [30, 200, 10]);
        assert_eq!(unpack(OSMESA_BGR, &rgb), [10, 200, 30, 255]);
        let mut p565 = [0u8; 2];
        pack(OSMESA_RGB_565, &[255, 0, 255, 255], &mut p565);
        assert_eq!(u16::from_ne_bytes(p565), 0xf81f);
        assert_eq!(unpack(OSMESA_RGB_565, &p565), [255, 0, 255, 255]);
    }
}
