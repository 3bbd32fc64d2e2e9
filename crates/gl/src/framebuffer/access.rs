//! Reading and writing rectangles of the framebuffer's buffers, in GL order (rows from the
//! bottom), for glReadPixels/glDrawPixels/glCopyPixels (owner: pixel) and the window-system
//! bindings. Pixels of the rectangle outside the framebuffer are skipped (spec 4.3.2: their
//! values are undefined; we leave the caller's memory untouched).

use super::{ColorBuffer, Framebuffer, Run, Tile, TILE_SIZE};

/// Depth pixels `i..i + n` of a tile (None without a depth buffer).
fn depth_run(t: &Tile, i: usize, n: usize) -> Option<Run<'_, u32>> {
    (t.depth.len() >= i + n).then(|| t.depth_run(i, n))
}

/// Stencil pixels `i..i + n` of a tile (None without a stencil buffer).
fn stencil_run(t: &Tile, i: usize, n: usize) -> Option<Run<'_, u8>> {
    (t.stencil.len() >= i + n).then(|| t.stencil_run(i, n))
}

/// Packs RGBA8 bytes into the framebuffer's colour word.
#[inline]
pub fn pack_rgba8(c: [u8; 4]) -> u32 {
    u32::from_le_bytes(c)
}

/// Unpacks the framebuffer's colour word into RGBA8 bytes.
#[inline]
pub fn unpack_rgba8(p: u32) -> [u8; 4] {
    p.to_le_bytes()
}

impl Framebuffer {
    /// Calls `f(tile, first index in the tile, column in the rectangle, row in the
    /// rectangle, run length)` for each horizontal run of the rectangle inside one tile.
    fn runs(
        &self,
        x: i32,
        y: i32,
        w: u32,
        h: u32,
        mut f: impl FnMut(&Tile, usize, usize, usize, usize),
    ) {
        let (x0, y0, x1, y1) = self.clip_rect(x, y, w, h);
        let ts = TILE_SIZE as i32;
        for py in y0..y1 {
            let mut px = x0;
            while px < x1 {
                let tile =
                    &self.tiles[((py / ts) as u32 * self.tiles_x + (px / ts) as u32) as usize];
                let end = x1.min(tile.x0 + ts);
                f(
                    tile,
                    tile.index(px, py),
                    (px - x) as usize,
                    (py - y) as usize,
                    (end - px) as usize,
                );
                px = end;
            }
        }
    }

    /// Like `runs`, with mutable tiles.
    fn runs_mut(
        &mut self,
        x: i32,
        y: i32,
        w: u32,
        h: u32,
        mut f: impl FnMut(&mut Tile, usize, usize, usize, usize),
    ) {
        let (x0, y0, x1, y1) = self.clip_rect(x, y, w, h);
        let ts = TILE_SIZE as i32;
        let tiles_x = self.tiles_x;
        for py in y0..y1 {
            let mut px = x0;
            while px < x1 {
                let tile =
                    &mut self.tiles[((py / ts) as u32 * tiles_x + (px / ts) as u32) as usize];
                let end = x1.min(tile.x0 + ts);
                let i = tile.index(px, py);
                tile.materialize();
                f(
                    tile,
                    i,
                    (px - x) as usize,
                    (py - y) as usize,
                    (end - px) as usize,
                );
                px = end;
            }
        }
    }

    /// Runs `f(tile, [x0, y0, x1, y1])` for every tile meeting `rect` (window x0, y0, x1, y1,
    /// exclusive), with the part inside the tile in tile coordinates, after writing the
    /// tile's deferred clears; the tiles in parallel when `parallel`. Returns the sum of what
    /// `f` returned (glDrawPixels and glBitmap: the fragments that passed).
    pub fn tiles_in(
        &mut self,
        rect: [i32; 4],
        parallel: bool,
        f: impl Fn(&mut Tile, [usize; 4]) -> u64 + Sync + Send,
    ) -> u64 {
        use rayon::prelude::*;
        let (x0, y0, x1, y1) = self.clip_rect(
            rect[0],
            rect[1],
            (rect[2] as i64 - rect[0] as i64).max(0) as u32,
            (rect[3] as i64 - rect[1] as i64).max(0) as u32,
        );
        if x0 >= x1 || y0 >= y1 {
            return 0;
        }
        let ts = TILE_SIZE as i32;
        let (tx0, tx1) = ((x0 / ts) as u32, ((x1 - 1) / ts) as u32);
        let (ty0, ty1) = ((y0 / ts) as u32, ((y1 - 1) / ts) as u32);
        let tiles_x = self.tiles_x;
        let run = |(i, t): (usize, &mut Tile)| {
            let (tx, ty) = (i as u32 % tiles_x, i as u32 / tiles_x);
            if tx < tx0 || tx > tx1 || ty < ty0 || ty > ty1 {
                return 0;
            }
            t.materialize();
            let part = [
                (x0.max(t.x0) - t.x0) as usize,
                (y0.max(t.y0) - t.y0) as usize,
                (x1.min(t.x0 + t.w as i32) - t.x0) as usize,
                (y1.min(t.y0 + t.h as i32) - t.y0) as usize,
            ];
            f(t, part)
        };
        let first = (ty0 * tiles_x) as usize;
        let end = ((ty1 + 1) * tiles_x) as usize;
        let tiles = &mut self.tiles[first..end];
        if parallel {
            tiles
                .par_iter_mut()
                .enumerate()
                .map(|(i, t)| run((first + i, t)))
                .sum()
        } else {
            tiles
                .iter_mut()
                .enumerate()
                .map(|(i, t)| run((first + i, t)))
                .sum()
        }
    }

    /// The part of a rectangle inside the framebuffer as x0, y0, x1, y1 (exclusive).
    pub fn clip_rect(&self, x: i32, y: i32, w: u32, h: u32) -> (i32, i32, i32, i32) {
        let x1 = (x as i64 + w as i64).clamp(0, self.width() as i64) as i32;
        let y1 = (y as i64 + h as i64).clamp(0, self.height() as i64) as i32;
        let x0 = x.clamp(0, x1);
        let y0 = y.clamp(0, y1);
        (x0, y0, x1, y1)
    }

    /// The alpha bits a colour read ORs in: without destination alpha, alpha reads as 1.
    #[inline]
    pub fn alpha_fill(&self) -> u32 {
        if self.config.alpha_bits == 0 {
            0xff00_0000
        } else {
            0
        }
    }

    /// Copies a rectangle of `buffer` as RGBA8, rows bottom-to-top (GL order), into `out` with
    /// `stride` bytes between rows. Pixels outside the framebuffer (or of a missing buffer,
    /// or beyond `out`) are left untouched.
    #[allow(clippy::too_many_arguments)]
    pub fn read_rgba8(
        &self,
        buffer: ColorBuffer,
        x: i32,
        y: i32,
        w: u32,
        h: u32,
        out: &mut [u8],
        stride: usize,
    ) {
        if !self.has_buffer(buffer) {
            return;
        }
        let fill = self.alpha_fill();
        self.runs(x, y, w, h, |t, i, cx, cy, n| {
            let start = cy * stride + cx * 4;
            if let Some(dst) = out.get_mut(start..start + n * 4) {
                // Whole 4-byte chunks zipped with the run: a loop the compiler vectorizes
                // (an iterator of chunks advanced per pixel stayed scalar, ~7% of a texmip
                // frame when OSMesa copies the frame out).
                let px = dst.as_chunks_mut::<4>().0;
                match t.color_run(buffer.index(), i, n) {
                    Run::Data(d) => {
                        for (o, &s) in px.iter_mut().zip(d) {
                            *o = unpack_rgba8(s | fill);
                        }
                    }
                    Run::Fill(v, _) => px.fill(unpack_rgba8(v | fill)),
                }
            }
        });
    }

    /// Writes a rectangle of RGBA8 (rows bottom-to-top) into `buffer` (used by window systems
    /// that render into a caller's memory, e.g. OSMesa's buffer at make-current).
    #[allow(clippy::too_many_arguments)]
    pub fn write_rgba8(
        &mut self,
        buffer: ColorBuffer,
        x: i32,
        y: i32,
        w: u32,
        h: u32,
        data: &[u8],
        stride: usize,
    ) {
        if !self.has_buffer(buffer) {
            return;
        }
        self.runs_mut(x, y, w, h, |t, i, cx, cy, n| {
            let start = cy * stride + cx * 4;
            if let Some(src) = data.get(start..start + n * 4) {
                let dst = &mut t.color[buffer.index()][i..i + n];
                for (d, s) in dst.iter_mut().zip(src.chunks_exact(4)) {
                    *d = pack_rgba8([s[0], s[1], s[2], s[3]]);
                }
            }
        });
    }

    /// Reads colours as floats in [0,1], four per pixel, `w` pixels per row of `out`.
    pub fn read_rgba_f32(
        &self,
        buffer: ColorBuffer,
        x: i32,
        y: i32,
        w: u32,
        h: u32,
        out: &mut [f32],
    ) {
        if !self.has_buffer(buffer) {
            return;
        }
        let fill = self.alpha_fill();
        self.runs(x, y, w, h, |t, i, cx, cy, n| {
            let start = (cy * w as usize + cx) * 4;
            if let Some(dst) = out.get_mut(start..start + n * 4) {
                let mut px = dst.chunks_exact_mut(4);
                t.color_run(buffer.index(), i, n).for_each(|s| {
                    if let Some(d) = px.next() {
                        for (dc, sc) in d.iter_mut().zip(unpack_rgba8(s | fill)) {
                            *dc = sc as f32 / 255.0;
                        }
                    }
                });
            }
        });
    }

    /// Reads one value per pixel of a single-channel buffer through `conv`, `w` per row
    /// (`plane(tile, i, n)`: the buffer's run; nothing for an empty buffer).
    fn read_plane<S: Copy, D>(
        &self,
        (x, y, w, h): (i32, i32, u32, u32),
        out: &mut [D],
        plane: impl for<'t> Fn(&'t Tile, usize, usize) -> Option<Run<'t, S>>,
        conv: impl Fn(S) -> D,
    ) {
        self.runs(x, y, w, h, |t, i, cx, cy, n| {
            let start = cy * w as usize + cx;
            if let (Some(dst), Some(src)) = (out.get_mut(start..start + n), plane(t, i, n)) {
                let mut it = dst.iter_mut();
                src.for_each(|s| {
                    if let Some(d) = it.next() {
                        *d = conv(s);
                    }
                });
            }
        });
    }

    /// Writes one value per pixel of a single-channel buffer: `conv(old, new)`.
    fn write_plane<S: Copy, D>(
        &mut self,
        (x, y, w, h): (i32, i32, u32, u32),
        data: &[D],
        plane: impl Fn(&mut Tile) -> &mut [S],
        conv: impl Fn(S, &D) -> S,
    ) {
        self.runs_mut(x, y, w, h, |t, i, cx, cy, n| {
            let start = cy * w as usize + cx;
            if let (Some(src), Some(dst)) = (data.get(start..start + n), plane(t).get_mut(i..i + n))
            {
                for (d, s) in dst.iter_mut().zip(src) {
                    *d = conv(*d, s);
                }
            }
        });
    }

    /// Reads depth values as 32-bit unsigned integers scaled to the full range (rows
    /// bottom-to-top, `w` per row). Without a depth buffer nothing is written.
    pub fn read_depth_u32(&self, x: i32, y: i32, w: u32, h: u32, out: &mut [u32]) {
        let bits = self.config.depth_bits as u32;
        self.read_plane((x, y, w, h), out, depth_run, |d| widen_depth(d, bits));
    }

    /// Reads depth values as floats in [0,1] (spec 4.3.2: d / (2^n - 1)).
    pub fn read_depth_f32(&self, x: i32, y: i32, w: u32, h: u32, out: &mut [f32]) {
        let max = self.config.depth_max() as f64;
        self.read_plane((x, y, w, h), out, depth_run, |d| (d as f64 / max) as f32);
    }

    /// Writes depth values given as floats in [0,1] (clamped), `w` per row.
    pub fn write_depth_f32(&mut self, x: i32, y: i32, w: u32, h: u32, data: &[f32]) {
        let max = self.config.depth_max();
        self.write_plane(
            (x, y, w, h),
            data,
            |t| &mut t.depth,
            |_, z| depth_to_fixed(*z, max),
        );
    }

    /// Reads stencil values, `w` per row. Without a stencil buffer nothing is written.
    pub fn read_stencil(&self, x: i32, y: i32, w: u32, h: u32, out: &mut [u8]) {
        self.read_plane((x, y, w, h), out, stencil_run, |s| s);
    }

    /// Writes stencil values under `mask` (the stencil writemask), `w` per row.
    pub fn write_stencil(&mut self, x: i32, y: i32, w: u32, h: u32, data: &[u8], mask: u8) {
        self.write_plane(
            (x, y, w, h),
            data,
            |t| &mut t.stencil,
            |d, s| (d & !mask) | (s & mask),
        );
    }

    /// Reads the accumulation buffer as floats in [-1,1], four per pixel, `w` per row.
    pub fn read_accum_f32(&self, x: i32, y: i32, w: u32, h: u32, out: &mut [f32]) {
        if self.config.accum_bits == 0 {
            return;
        }
        self.runs(x, y, w, h, |t, i, cx, cy, n| {
            let start = (cy * w as usize + cx) * 4;
            if let Some(dst) = out.get_mut(start..start + n * 4) {
                for (d, s) in dst.chunks_exact_mut(4).zip(&t.accum[i..i + n]) {
                    for (dc, sc) in d.iter_mut().zip(s) {
                        *dc = *sc as f32 / 32767.0;
                    }
                }
            }
        });
    }
}

/// Converts window z (clamped to [0,1]) to a depth-buffer value with maximum `max`
/// (spec 2.11.1: z * (2^n - 1), rounded).
#[inline]
pub fn depth_to_fixed(z: f32, max: u32) -> u32 {
    let z = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
    (z as f64 * max as f64 + 0.5) as u32
}

/// Scales a `bits`-bit depth value to 32 bits by bit replication (so the maximum maps to
/// the maximum).
#[inline]
pub fn widen_depth(d: u32, bits: u32) -> u32 {
    if bits >= 32 {
        return d;
    }
    let mut v = (d as u64) << (32 - bits);
    let mut shift = bits;
    while shift < 32 {
        v |= v >> shift;
        shift *= 2;
    }
    v as u32
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::FramebufferConfig;

    fn fb(w: u32, h: u32) -> Framebuffer {
        Framebuffer::new(FramebufferConfig {
            width: w,
            height: h,
            double_buffered: true,
            ..Default::default()
        })
    }

    #[test]
    fn rgba8_round_trips_across_tiles() {
        let mut f = fb(150, 70);
        let (w, h) = (150u32, 70u32);
        let data: Vec<u8> = (0..w * h * 4).map(|i| (i * 7 % 251) as u8).collect();
        f.write_rgba8(ColorBuffer::Back, 0, 0, w, h, &data, w as usize * 4);
        let mut out = vec![0u8; data.len()];
        f.read_rgba8(ColorBuffer::Back, 0, 0, w, h, &mut out, w as usize * 4);
        assert_eq!(out, data);
        // The front buffer is untouched until a swap.
        f.read_rgba8(ColorBuffer::Front, 0, 0, w, h, &mut out, w as usize * 4);
        assert!(out.iter().all(|&b| b == 0));
        f.swap_buffers();
        f.read_rgba8(ColorBuffer::Front, 0, 0, w, h, &mut out, w as usize * 4);
        assert_eq!(out, data);
    }

    #[test]
    fn reads_outside_leave_memory_untouched() {
        let f = fb(10, 10);
        let mut out = vec![9u8; 4 * 4 * 4];
        f.read_rgba8(ColorBuffer::Front, 8, 8, 4, 4, &mut out, 16);
        // Row 0: pixels 8,9 read (zero), 10,11 untouched.
        assert_eq!(&out[0..8], &[0; 8]);
        assert_eq!(&out[8..16], &[9; 8]);
        // Rows 2,3 are above the framebuffer.
        assert!(out[32..].iter().all(|&b| b == 9));
    }

    #[test]
    fn depth_conversions() {
        assert_eq!(depth_to_fixed(1.0, 0xff_ffff), 0xff_ffff);
        assert_eq!(depth_to_fixed(0.5, 0xffff), 32768);
        assert_eq!(depth_to_fixed(-3.0, 0xffff), 0);
        assert_eq!(depth_to_fixed(2.0, u32::MAX), u32::MAX);
        assert_eq!(widen_depth(0xff_ffff, 24), u32::MAX);
        assert_eq!(widen_depth(0, 24), 0);
        assert_eq!(widen_depth(0x8000, 16), 0x8000_8000);
        let mut f = fb(3, 1);
        f.write_depth_f32(0, 0, 3, 1, &[0.0, 0.25, 1.0]);
        let mut d = [0f32; 3];
        f.read_depth_f32(0, 0, 3, 1, &mut d);
        assert_eq!(d[0], 0.0);
        assert!((d[1] - 0.25).abs() < 1e-6);
        assert_eq!(d[2], 1.0);
    }

    #[test]
    fn stencil_write_honours_mask() {
        let mut f = fb(2, 1);
        f.write_stencil(0, 0, 2, 1, &[0xff, 0x0f], 0x3c);
        let mut s = [0u8; 2];
        f.read_stencil(0, 0, 2, 1, &mut s);
        assert_eq!(s, [0x3c, 0x0c]);
    }

    #[test]
    fn missing_alpha_reads_as_one() {
        let mut f = Framebuffer::new(FramebufferConfig {
            width: 1,
            height: 1,
            alpha_bits: 0,
            ..Default::default()
        });
        f.write_rgba8(ColorBuffer::Front, 0, 0, 1, 1, &[1, 2, 3, 4], 4);
        let mut out = [0u8; 4];
        f.read_rgba8(ColorBuffer::Front, 0, 0, 1, 1, &mut out, 4);
        assert_eq!(out, [1, 2, 3, 255]);
    }
}
