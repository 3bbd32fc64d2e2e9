//! The conversion of a colour buffer into an X image: the hot path of every frame.
//!
//! GL's rows count from the bottom and live in 64x64 tiles of RGBA8 words (R in the low
//! byte), X's rows count from the top and use the visual's channel masks (`layout`). Each
//! tile is one straight pass of u32 shuffles per row, compiled for every SIMD level
//! (`simd::Kernel`), with a special case for the usual `0xff0000/0xff00/0xff` masks; tiles
//! are converted in parallel (rayon), or one by one as they are drawn
//! ([`FrameConversion`], for `gl::Context::finish_visiting`). A tile that shows a deferred
//! clear's value it already showed last frame is skipped ([`convert_cached`]).

use std::sync::Mutex;

use gl::framebuffer::{ColorBuffer, Framebuffer, Run, Tile, TILE_SIZE};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

use super::layout::{rgba_to_bgra, PixelLayout};

/// What every tile of one conversion shares.
#[derive(Clone, Copy)]
struct ConvertParams<'a> {
    layout: &'a PixelLayout,
    /// ORed into every framebuffer word (opaque alpha without destination alpha).
    fill: u32,
    /// The colour buffer converted (`ColorBuffer::index`).
    buffer: usize,
}

/// Where one tile's pixels go in the image: its X rows' segments, the tile's top row first
/// (fewer than the tile's height when the image ends first), found by `TileRows::row`.
#[derive(Clone, Copy)]
struct TileRows {
    /// The image's first byte and length (borrowed uniquely by the `FrameConversion`).
    dst: *mut u8,
    len: usize,
    stride: usize,
    /// Bytes of a row that hold framebuffer pixels (min(width * bpp, stride)).
    row_bytes: usize,
    /// The tile's top X row, its rows in the image, and its first byte in each row.
    top: usize,
    rows: usize,
    first_byte: usize,
    /// Bytes of a whole tile row (TILE_SIZE * bpp).
    seg_bytes: usize,
}

impl TileRows {
    /// The segment of the tile's X row `k` (0: its top row), None past the image's end.
    #[inline(always)]
    fn row(&mut self, k: usize) -> Option<&mut [u8]> {
        if k >= self.rows {
            return None;
        }
        let start = (self.top + k).checked_mul(self.stride)?;
        let n = self.row_bytes.min(self.len.checked_sub(start)?);
        if self.first_byte >= n {
            return None;
        }
        let seg = (n - self.first_byte).min(self.seg_bytes);
        // SAFETY: [start + first_byte, start + first_byte + seg) lies inside the image's
        // `len` bytes (n <= len - start). `FrameConversion::new` borrowed the image uniquely
        // for the conversion's lifetime, and distinct tiles' segments are disjoint: each tile
        // has its own X rows (its band of TILE_SIZE GL rows, `FrameConversion::convert`) or
        // its own bytes of them (TILE_SIZE pixels from its column, within `row_bytes`), and a
        // tile is converted only under its own mutex, by one thread at a time; the returned
        // slice borrows `self` mutably, so one tile's segments are never aliased either.
        Some(unsafe { std::slice::from_raw_parts_mut(self.dst.add(start + self.first_byte), seg) })
    }
}

/// One tile converted at the best SIMD level (`simd::Kernel`: the loops are compiled for each
/// level and auto-vectorized).
struct TileJob<'a> {
    tile: &'a Tile,
    shown: &'a mut Option<u32>,
    out: TileRows,
    p: ConvertParams<'a>,
}

impl simd::Kernel for TileJob<'_> {
    type Output = ();

    #[inline(always)]
    fn run(self) {
        let ConvertParams {
            layout,
            fill,
            buffer,
        } = self.p;
        let t = self.tile;
        // A tile that already shows its deferred clear's value is skipped.
        let view = t.color_view(buffer);
        let now = match view {
            Run::Fill(v, _) => Some(v | fill),
            Run::Data(_) => None,
        };
        let skip = now.is_some() && now == *self.shown;
        *self.shown = now;
        if skip {
            return;
        }
        let bpp = layout.bytes_per_pixel;
        let bgra = layout.is_bgra8();
        let mut out = self.out;
        let rows = out.rows;
        for xr in 0..rows {
            let Some(seg) = out.row(xr) else {
                break;
            };
            // X rows go down, GL rows up: the tile's first X row is its top row.
            let in_tile = (rows - 1 - xr) * TILE_SIZE;
            let src = match view {
                Run::Data(d) => &d[in_tile..in_tile + t.w as usize],
                Run::Fill(v, _) => {
                    // A deferred clear: the value converted once, its bytes repeated.
                    fill_pixels(seg, layout, v | fill);
                    continue;
                }
            };
            if bgra {
                let (px, _) = seg.as_chunks_mut::<4>();
                for (d, s) in px.iter_mut().zip(src) {
                    *d = rgba_to_bgra(s | fill).to_le_bytes();
                }
            } else if bpp == 4 {
                let (px, _) = seg.as_chunks_mut::<4>();
                for (d, s) in px.iter_mut().zip(src) {
                    let v = layout.pixel(s | fill);
                    *d = if layout.msb_first {
                        v.to_be_bytes()
                    } else {
                        v.to_le_bytes()
                    };
                }
            } else {
                let (px, _) = seg.as_chunks_mut::<2>();
                for (d, s) in px.iter_mut().zip(src) {
                    let v = layout.pixel(s | fill) as u16;
                    *d = if layout.msb_first {
                        v.to_be_bytes()
                    } else {
                        v.to_le_bytes()
                    };
                }
            }
        }
    }
}

/// Fills `seg` with the X pixel of framebuffer word `p`.
#[inline(always)]
fn fill_pixels(seg: &mut [u8], layout: &PixelLayout, p: u32) {
    let v = if layout.is_bgra8() {
        rgba_to_bgra(p)
    } else {
        layout.pixel(p)
    };
    if layout.bytes_per_pixel == 4 {
        let b = if layout.msb_first {
            v.to_be_bytes()
        } else {
            v.to_le_bytes()
        };
        seg.as_chunks_mut::<4>().0.fill(b);
    } else {
        let b = if layout.msb_first {
            (v as u16).to_be_bytes()
        } else {
            (v as u16).to_le_bytes()
        };
        seg.as_chunks_mut::<2>().0.fill(b);
    }
}

/// Converts `buffer` of `fb` into `dst`, X's layout: rows from the top, `stride` bytes apart,
/// pixels in `layout`. `dst` holds `stride * height` bytes (rows beyond it are skipped); the
/// bytes of a row past the framebuffer's width are left alone.
pub fn convert(
    fb: &Framebuffer,
    buffer: ColorBuffer,
    layout: &PixelLayout,
    dst: &mut [u8],
    stride: usize,
) {
    let mut shown = Vec::new();
    convert_cached(fb, buffer, layout, dst, stride, &mut shown);
}

/// [`convert`] into an image that keeps what it showed: `shown` has one entry per tile of
/// `fb` (resized to that, with None, when it has not) saying which framebuffer word the tile's
/// part of `dst` is filled with (None: anything else). A tile with a deferred clear of that
/// value is not written again; `shown` is updated. Whoever writes `dst` otherwise resets it.
/// The tiles are converted in parallel (rayon).
pub fn convert_cached(
    fb: &Framebuffer,
    buffer: ColorBuffer,
    layout: &PixelLayout,
    dst: &mut [u8],
    stride: usize,
    shown: &mut Vec<Option<u32>>,
) {
    if let Some(frame) = FrameConversion::new(fb, buffer, layout, dst, stride, shown) {
        if SERIAL.load(Ordering::Relaxed) {
            fb.tiles()
                .iter()
                .enumerate()
                .for_each(|(i, t)| frame.convert(i, t));
        } else {
            fb.tiles()
                .par_iter()
                .enumerate()
                .for_each(|(i, t)| frame.convert(i, t));
        }
    }
}

/// Whether [`convert_cached`] converts on the calling thread only.
static SERIAL: AtomicBool = AtomicBool::new(false);

/// Makes conversions run on the calling thread only (`true`), for a process whose rendering
/// happens elsewhere (the C libraries' remote mode): waking the thread pool for a frame's
/// conversion, and its threads' spinning before they sleep again, then takes more of the
/// machine's cores than the conversion saves, from the render server that needs them.
pub fn set_serial(serial: bool) {
    SERIAL.store(serial, Ordering::Relaxed);
}

/// A conversion of one colour buffer into an image, tile by tile, in any order and on any
/// threads: for `gl::Context::finish_visiting`, which hands each tile over as soon as it is
/// drawn (while its pixels are in the cache), and for [`convert_cached`].
pub struct FrameConversion<'a> {
    /// What each tile's part of the image shows; a tile is converted holding its mutex
    /// (one cache line each: neighbouring tiles are converted by different threads).
    tiles: Vec<Padded<Mutex<&'a mut Option<u32>>>>,
    /// The image, borrowed uniquely for 'a (see `TileRows::row`).
    dst: *mut u8,
    len: usize,
    stride: usize,
    _dst: std::marker::PhantomData<&'a mut [u8]>,
    /// The framebuffer's grid and size the image was cut for.
    grid: (u32, u32),
    size: (u32, u32),
    p: ConvertParams<'a>,
}

/// A value alone in its cache line.
#[repr(align(64))]
struct Padded<T>(T);

// SAFETY: the raw image pointer stands for the `&'a mut [u8]` the conversion was made from
// (which is Send and Sync); threads write through it only the disjoint segments of the tiles
// they hold the mutex of (`TileRows::row`).
unsafe impl Send for FrameConversion<'_> {}
// SAFETY: as for Send.
unsafe impl Sync for FrameConversion<'_> {}

impl<'a> FrameConversion<'a> {
    /// A conversion of `buffer` of `fb` (of its present size) into `dst`, as `convert_cached`
    /// describes; None when `fb` has no such buffer or `stride` is 0.
    ///
    /// Nothing is computed per row here (this runs on the calling thread before the tiles
    /// are drawn): each tile finds its rows' segments when it is converted.
    pub fn new(
        fb: &Framebuffer,
        buffer: ColorBuffer,
        layout: &'a PixelLayout,
        dst: &'a mut [u8],
        stride: usize,
        shown: &'a mut Vec<Option<u32>>,
    ) -> Option<Self> {
        if !fb.has_buffer(buffer) || stride == 0 {
            return None;
        }
        shown.resize(fb.tiles().len(), None);
        let height = fb.height() as usize;
        Some(FrameConversion {
            tiles: shown.iter_mut().map(|s| Padded(Mutex::new(s))).collect(),
            len: (stride * height).min(dst.len()),
            dst: dst.as_mut_ptr(),
            stride,
            _dst: std::marker::PhantomData,
            grid: fb.tile_grid(),
            size: (fb.width(), fb.height()),
            p: ConvertParams {
                layout,
                fill: fb.alpha_fill(),
                buffer: buffer.index(),
            },
        })
    }

    /// Converts tile `i` of the framebuffer; ignores a tile that is not the framebuffer's
    /// `i`th of the grid the conversion was made for (after a resize behind its back).
    pub fn convert(&self, i: usize, tile: &Tile) {
        let Some(shown) = self.tiles.get(i) else {
            return;
        };
        let (tiles_x, ts) = (self.grid.0.max(1) as usize, TILE_SIZE as i32);
        let (tx, ty) = (i % tiles_x, i / tiles_x);
        if (tile.x0, tile.y0) != (tx as i32 * ts, ty as i32 * ts) {
            return;
        }
        let (width, height) = (self.size.0 as usize, self.size.1 as usize);
        // The tile's GL rows [ty * TILE_SIZE, + rows), within its band of the image: X row
        // `xr` is GL row `height - 1 - xr`.
        let Some(band) = height.checked_sub(ty * TILE_SIZE) else {
            return;
        };
        let rows = (tile.h as usize).min(TILE_SIZE).min(band);
        let bpp = self.p.layout.bytes_per_pixel;
        let out = TileRows {
            dst: self.dst,
            len: self.len,
            stride: self.stride,
            row_bytes: (width * bpp).min(self.stride),
            top: band - rows,
            rows,
            first_byte: tx * TILE_SIZE * bpp,
            seg_bytes: TILE_SIZE * bpp,
        };
        let mut shown = shown.0.lock().unwrap_or_else(|e| e.into_inner());
        simd::dispatch(TileJob {
            tile,
            shown: &mut shown,
            out,
            p: self.p,
        });
    }

    /// Whether this conversion was made for a framebuffer of `fb`'s size and grid.
    pub fn fits(&self, fb: &Framebuffer) -> bool {
        (fb.width(), fb.height()) == self.size && fb.tile_grid() == self.grid
    }
}
