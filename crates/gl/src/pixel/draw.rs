//! Pixel rectangles and bitmaps drawn into the framebuffer's tiles (spec 3.6.4 "Conversion
//! to Fragments", 3.7, then the per-fragment operations of 4.1).
//!
//! Why straight into the tiles: a pixel rectangle makes one fragment per covered pixel, all
//! with the raster position's depth, texture coordinates and fog coordinate, and with
//! colours (or depths) that are already known. Binning them as individual fragments cost
//! several hundred instructions per pixel. Instead the rendering binned so far is drawn first
//! (`flush_rendering`, so the fragments meet the framebuffer in submission order), and then
//! every tile the rectangle covers is written (the tiles in parallel for large rectangles):
//! - when the fragment operations leave a fragment's colour as it is (`plain`: no texture,
//!   fog, alpha, stencil or depth test, blending or logic op), a fragment's colour word is
//!   stored under the colour mask, a row copy for 8-bit data at zoom 1;
//! - otherwise each fragment goes through `fragment::shade` and `fragment::process`, exactly
//!   what the binned fragments went through.
//!
//! The pixels are the same as the general path's (tests: `draw_tests`).

use super::rect::{raster_fragment, zoom_span};
use crate::context::Context;
use crate::fragment::{self, Attrs};
use crate::framebuffer::access::depth_to_fixed;
use crate::framebuffer::{FramebufferConfig, Tile, TILE_SIZE};
use crate::raster::Fragment;
use crate::render_state::RenderState;

/// The colours (or depths, or bits) of a rectangle's groups, in row order, `stride` per row,
/// the first one being group (`gx0`, `gy0`) of the image.
pub(crate) struct Source {
    pub data: SourceData,
    pub gx0: usize,
    pub gy0: usize,
    pub stride: usize,
}

pub(crate) enum SourceData {
    /// RGBA8 words whose components stand for c / 255 exactly (`words`).
    Words(Vec<u32>),
    /// RGBA colours after pixel transfer (clamped when they become fragments).
    Colors(Vec<[f32; 4]>),
    /// Depths after pixel transfer; the colour is the raster position's.
    Depths(Vec<f32>),
    /// Bitmap bits: a fragment with the raster position's data where one is set.
    Bits(Vec<bool>),
}

/// The window pixels a rectangle of groups covers, clipped to the write rectangle (window
/// and scissor box), and the group of each.
pub(crate) struct Coverage {
    /// x0, y0, x1, y1 (exclusive).
    pub rect: [i32; 4],
    /// The group column of each window column rect[0]..rect[2], and the group row of each
    /// window row rect[1]..rect[3].
    pub cols: Vec<u32>,
    pub rows: Vec<u32>,
}

/// Along one axis: the first window coordinate covered by `n` groups from `origin` at
/// `zoom`, within [lo, hi), and the group of each covered coordinate (spec 3.6.4: the
/// fragments whose centres lie in [origin + zoom*g, origin + zoom*(g+1))). The spans of
/// consecutive groups meet, so the covered coordinates are one range.
fn axis(origin: f32, zoom: f32, n: usize, lo: i32, hi: i32) -> (i32, Vec<u32>) {
    let mut spans = Vec::new();
    let (mut first, mut end) = (i32::MAX, i32::MIN);
    // An empty scissor box can make the range empty (or backwards).
    let n = if lo < hi { n } else { 0 };
    for g in 0..n {
        let (a, b) = zoom_span(origin, zoom, g, hi);
        let (a, b) = (a.max(lo), b.max(lo));
        if a < b {
            first = first.min(a);
            end = end.max(b);
            spans.push((a, b, g as u32));
        }
    }
    if spans.is_empty() {
        return (lo, Vec::new());
    }
    let mut map = vec![u32::MAX; (end - first) as usize];
    for (a, b, g) in spans {
        map[(a - first) as usize..(b - first) as usize].fill(g);
    }
    (first, map)
}

impl Coverage {
    /// A w*h rectangle of groups at `origin` under zoom `zoom`, clipped to `clip`.
    pub fn zoomed(origin: [f32; 2], zoom: [f32; 2], w: usize, h: usize, clip: [i32; 4]) -> Self {
        let (x0, cols) = axis(origin[0], zoom[0], w, clip[0], clip[2]);
        let (y0, rows) = axis(origin[1], zoom[1], h, clip[1], clip[3]);
        Coverage {
            rect: [x0, y0, x0 + cols.len() as i32, y0 + rows.len() as i32],
            cols,
            rows,
        }
    }

    /// A w*h rectangle of groups with its lower-left group at window (x, y), one pixel per
    /// group (bitmaps), clipped to `clip`.
    pub fn unzoomed(x: i64, y: i64, w: usize, h: usize, clip: [i32; 4]) -> Self {
        let span = |o: i64, n: usize, lo: i32, hi: i32| {
            let a = o.max(lo as i64);
            let b = (o + n as i64).min(hi as i64).max(a);
            (
                a as i32,
                ((a - o) as u32..(b - o) as u32).collect::<Vec<u32>>(),
            )
        };
        let (x0, cols) = span(x, w, clip[0], clip[2]);
        let (y0, rows) = span(y, h, clip[1], clip[3]);
        Coverage {
            rect: [x0, y0, x0 + cols.len() as i32, y0 + rows.len() as i32],
            cols,
            rows,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.cols.is_empty() || self.rows.is_empty()
    }

    /// The groups covered, as x0, y0, x1, y1 (exclusive) of the image.
    pub fn groups(&self) -> [usize; 4] {
        let range = |m: &[u32]| {
            let lo = m
                .iter()
                .copied()
                .filter(|&g| g != u32::MAX)
                .min()
                .unwrap_or(0);
            let hi = m
                .iter()
                .copied()
                .filter(|&g| g != u32::MAX)
                .max()
                .map_or(0, |g| g + 1);
            (lo as usize, hi as usize)
        };
        let (gx0, gx1) = range(&self.cols);
        let (gy0, gy1) = range(&self.rows);
        [gx0, gy0, gx1, gy1]
    }

    /// Whether window column x0 + i shows group column cols[0] + i (zoom 1).
    fn unit_columns(&self) -> bool {
        let c0 = self.cols.first().copied().unwrap_or(0);
        self.cols
            .iter()
            .enumerate()
            .all(|(i, &g)| g == c0.wrapping_add(i as u32))
    }
}

/// Whether the fragment stage leaves a pixel fragment's colour as it is and only writes it
/// under the colour mask (colour sum adds a secondary colour of 0 to a colour in [0,1]).
fn plain(st: &RenderState) -> bool {
    st.texture.is_none()
        && st.fog.is_none()
        && st.alpha_test.is_none()
        && (st.stencil.is_none() || st.stencil_bits == 0)
        && (st.depth_func.is_none() || st.depth_bits == 0)
        && st.blend.is_none()
        && st.logic_op.is_none()
}

/// What every fragment of one rectangle shares, and how to make the one of a pixel.
struct Rect<'a> {
    st: &'a RenderState,
    cov: &'a Coverage,
    src: &'a Source,
    /// The raster position's fragment, its depth-buffer value and its colour word.
    base: Fragment,
    zbase: u32,
    zmax: u32,
    word: u32,
}

impl Rect<'_> {
    /// Index into the source of the group at window column offset `i`, row offset `j`
    /// (None where no group lands, which the meeting spans rule out).
    #[inline]
    fn group(&self, i: usize, j: usize) -> Option<usize> {
        let (gx, gy) = (self.cov.cols[i], self.cov.rows[j]);
        if gx == u32::MAX || gy == u32::MAX {
            return None;
        }
        Some((gy as usize - self.src.gy0) * self.src.stride + gx as usize - self.src.gx0)
    }

    /// The colour word stored for group `g` when the fragment operations are plain (None:
    /// no fragment).
    #[inline]
    fn plain_word(&self, g: usize) -> Option<u32> {
        match &self.src.data {
            SourceData::Words(w) => Some(w[g]),
            SourceData::Colors(c) => Some(fragment::pack(c[g].map(|v| v.clamp(0.0, 1.0)))),
            SourceData::Depths(_) => Some(self.word),
            SourceData::Bits(b) => b[g].then_some(self.word),
        }
    }

    /// The fragment colour and depth-buffer value of group `g` (None: no fragment).
    #[inline]
    fn fragment(&self, g: usize) -> Option<([f32; 4], u32)> {
        let c = self.base.color;
        match &self.src.data {
            SourceData::Words(w) => Some((fragment::unpack(w[g]), self.zbase)),
            SourceData::Colors(v) => Some((v[g].map(|x| x.clamp(0.0, 1.0)), self.zbase)),
            SourceData::Depths(d) => Some((c, depth_to_fixed(d[g].clamp(0.0, 1.0), self.zmax))),
            SourceData::Bits(b) => b[g].then_some((c, self.zbase)),
        }
    }

    /// Draws the part `p` (tile coordinates x0, y0, x1, y1) of the rectangle into tile `t`;
    /// returns the fragments that passed (what occlusion queries count).
    fn draw_tile(&self, t: &mut Tile, p: [usize; 4], plain: bool) -> u64 {
        if plain {
            self.draw_plain(t, p)
        } else {
            self.draw_fragments(t, p)
        }
    }

    /// The plain case: colour words under the colour mask into the buffers drawn.
    fn draw_plain(&self, t: &mut Tile, p: [usize; 4]) -> u64 {
        let st = self.st;
        let wmask = fragment::color_write_mask(st);
        let fill = if st.alpha_bits == 0 { 0xff00_0000 } else { 0 };
        // Tile coordinates to offsets into the coverage (the parts lie inside it).
        let (ox, oy) = (t.x0 - self.cov.rect[0], t.y0 - self.cov.rect[1]);
        let n = p[2] - p[0];
        let mut row = [0u32; TILE_SIZE];
        let mut live = [true; TILE_SIZE];
        let mut passed = 0;
        let words = match &self.src.data {
            SourceData::Words(w) if self.cov.unit_columns() => Some(w),
            _ => None,
        };
        for y in p[1]..p[3] {
            let (i0, j) = ((ox + p[0] as i32) as usize, (oy + y as i32) as usize);
            // The row's words (and which pixels get a fragment).
            let mut count = 0;
            match (words, self.group(i0, j)) {
                (Some(w), Some(g)) => {
                    row[..n].copy_from_slice(&w[g..g + n]);
                    live[..n].fill(true);
                    count = n;
                }
                _ => {
                    for x in 0..n {
                        let w = self.group(i0 + x, j).and_then(|g| self.plain_word(g));
                        live[x] = w.is_some();
                        row[x] = w.unwrap_or(0);
                        count += w.is_some() as usize;
                    }
                }
            }
            passed += count as u64;
            if wmask == 0 || count == 0 {
                continue;
            }
            let i = y * TILE_SIZE + p[0];
            for (b, on) in [st.draw_front, st.draw_back].into_iter().enumerate() {
                if !on || t.color[b].len() < TILE_SIZE * TILE_SIZE {
                    continue;
                }
                let dst = &mut t.color[b][i..i + n];
                if count == n && wmask == !0 {
                    dst.copy_from_slice(&row[..n]);
                } else {
                    for ((d, &w), &l) in dst.iter_mut().zip(&row[..n]).zip(&live[..n]) {
                        if l {
                            *d = ((*d | fill) & !wmask) | (w & wmask);
                        }
                    }
                }
            }
        }
        passed
    }

    /// Every other state: each fragment through the fragment stage, as binned fragments go.
    fn draw_fragments(&self, t: &mut Tile, p: [usize; 4]) -> u64 {
        let st = self.st;
        // Texturing, colour sum or fog read the fragment's other attributes (raster::frags).
        let attrs = st.texture.is_some() || st.color_sum || st.fog.is_some();
        // Tile coordinates to offsets into the coverage (the parts lie inside it).
        let (ox, oy) = (t.x0 - self.cov.rect[0], t.y0 - self.cov.rect[1]);
        let mut passed = 0;
        for y in p[1]..p[3] {
            let j = (oy + y as i32) as usize;
            for x in p[0]..p[2] {
                let i = (ox + x as i32) as usize;
                let Some((c, z)) = self.group(i, j).and_then(|g| self.fragment(g)) else {
                    continue;
                };
                let c = if attrs {
                    let mut a = Attrs {
                        color: c,
                        fog: self.base.fog,
                        ..Default::default()
                    };
                    a.tex[0] = self.base.tex;
                    fragment::shade(st, &a)
                } else {
                    c
                };
                let (wx, wy) = (t.x0 + x as i32, t.y0 + y as i32);
                passed += fragment::process(st, t, wx, wy, z, c) as u64;
            }
        }
        passed
    }
}

/// Rectangles of at least this many pixels are drawn by the tiles in parallel.
const PARALLEL_PIXELS: usize = 2 * TILE_SIZE * TILE_SIZE;

impl Context {
    /// Draws the fragments of `src` over `cov` (spec 3.6.4, 3.7): everything binned before is
    /// drawn first, then the rectangle's fragments go into the tiles.
    pub(crate) fn draw_rect(&mut self, cov: &Coverage, src: &Source) {
        if cov.is_empty() || self.fb.is_none() {
            return;
        }
        let st = self.render_state();
        self.flush_rendering();
        let base = raster_fragment(self);
        let zmax = FramebufferConfig {
            depth_bits: st.depth_bits,
            ..Default::default()
        }
        .depth_max();
        let rect = Rect {
            st: &st,
            cov,
            src,
            base,
            zbase: depth_to_fixed(base.z, zmax),
            zmax,
            word: fragment::pack(base.color.map(|v| v.clamp(0.0, 1.0))),
        };
        let plain = plain(&st);
        let pixels = cov.cols.len() * cov.rows.len();
        let Some(fb) = self.fb.as_ref() else { return };
        let mut fb = fb.lock().unwrap_or_else(|e| e.into_inner());
        let passed = fb.tiles_in(cov.rect, pixels >= PARALLEL_PIXELS, |t, p| {
            rect.draw_tile(t, p, plain)
        });
        drop(fb);
        self.renderer.samples_passed += passed;
    }
}
