//! Presentation: copying a framebuffer's colour buffer into an X window or pixmap.
//!
//! softgl is a client-side GLX (GLX 1.4 section 2.1 allows the rendering to happen anywhere as
//! long as its results end up in the drawable): it renders into its own `gl::Framebuffer` and,
//! at glXSwapBuffers (GLX 1.4 section 3.3.10), glFlush/glFinish on a front buffer or pixmap,
//! and glXWaitGL (section 3.3.9), converts the colour buffer into an `XImage` laid out for the
//! drawable's visual and sends it:
//! - with MIT-SHM `XShmPutImage` when the server has the extension and attaching a segment
//!   works (the server reads the pixels straight from shared memory: a local display);
//! - with `XPutImage` otherwise (the pixels travel in the request: any display).
//!
//! The conversion ([`convert`]) is the hot path of every frame: GL's rows count from the bottom
//! and live in 64x64 tiles of RGBA8 words (R in the low byte), X's rows count from the top and
//! use the visual's channel masks. It runs row by row in parallel (rayon), one straight pass of
//! u32 shuffles per tile row, with a special case for the usual `0xff0000/0xff00/0xff` masks.
//!
//! Each drawable keeps its `XImage` (and shared-memory segment) and GC between frames
//! ([`Presenter`]), recreating the image when the framebuffer's size changes, and remembers
//! which tiles of the image hold a deferred clear's value ([`convert_cached`]): a background
//! that stays cleared from frame to frame is converted once.
//!
//! Synchronisation: the server must have read the segment before the next frame overwrites
//! it, and an error such as a window destroyed behind GLX's back (BadDrawable) must become an
//! `Err` instead of the application's error handler ending the program. A front-buffer present
//! waits for its put (`XSync` inside an error trap, `super::xlib::trap`). glXSwapBuffers does
//! not: its one round trip is the window-size query that comes first
//! ([`Presenter::window_size`]), which also completes the previous swap's put (the server
//! handles requests in order) and traps its error; the put itself is only flushed, so the
//! server copies the frame while the application draws the next one. Any other present first
//! waits for an unfinished put (unless a later reply shows it is done). `SOFTGL_XSHM=0` turns
//! MIT-SHM off.

use std::os::raw::{c_char, c_int, c_uint, c_ulong};
use std::ptr;
use std::sync::Mutex;

use gl::framebuffer::{ColorBuffer, Framebuffer, Run, Tile, TILE_SIZE};
use rayon::prelude::*;
use x11_dl::xlib::{Display, LSBFirst, Visual, XImage, Xlib, ZPixmap};
use x11_dl::xshm::XShmSegmentInfo;

use super::xlib::{self, BAD_ALLOC, BAD_DRAWABLE, BAD_MATCH};

/// One channel of an X pixel: its mask's lowest bit and width.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Channel {
    shift: u32,
    bits: u32,
}

impl Channel {
    fn from_mask(mask: u64) -> Option<Channel> {
        if mask == 0 {
            return None;
        }
        let shift = mask.trailing_zeros();
        let bits = (mask >> shift).trailing_ones();
        // Only contiguous masks of at most 16 bits (every TrueColor visual X servers offer).
        ((mask >> shift) == (1u64 << bits) - 1 && bits <= 16 && shift + bits <= 32)
            .then_some(Channel { shift, bits })
    }

    /// The channel's bits of pixel value `v8` (0..=255), by bit replication.
    #[inline(always)]
    fn place(self, v8: u32) -> u32 {
        let v = if self.bits <= 8 {
            v8 >> (8 - self.bits)
        } else {
            let wide = (v8 << 8) | v8;
            wide >> (16 - self.bits)
        };
        v << self.shift
    }
}

/// How an X image stores a pixel: derived from the image's masks, depth and bits per pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelLayout {
    /// 2 or 4.
    pub bytes_per_pixel: usize,
    /// Byte order of the image's pixels (the server's, for a ZPixmap image).
    pub msb_first: bool,
    /// Red, green, blue, alpha (alpha only when the depth leaves bits for it, e.g. depth 32).
    channels: [Option<Channel>; 4],
}

impl PixelLayout {
    /// The layout of a ZPixmap image with these masks, depth and bits per pixel; None for
    /// layouts softgl does not convert to (not TrueColor-like, or not 16/32 bits a pixel).
    pub fn new(
        masks: [u64; 3],
        depth: u32,
        bits_per_pixel: u32,
        msb_first: bool,
    ) -> Option<PixelLayout> {
        let bytes_per_pixel = match bits_per_pixel {
            16 => 2,
            32 => 4,
            _ => return None,
        };
        let r = Channel::from_mask(masks[0])?;
        let g = Channel::from_mask(masks[1])?;
        let b = Channel::from_mask(masks[2])?;
        let depth_mask = if depth >= 32 {
            u32::MAX as u64
        } else {
            (1u64 << depth) - 1
        };
        let alpha = Channel::from_mask(depth_mask & !(masks[0] | masks[1] | masks[2]));
        if depth > bits_per_pixel {
            return None;
        }
        Some(PixelLayout {
            bytes_per_pixel,
            msb_first,
            channels: [Some(r), Some(g), Some(b), alpha],
        })
    }

    /// Whether this is the common layout 0x00RRGGBB (or 0xAARRGGBB), 32 bits, LSB first.
    fn is_bgra8(&self) -> bool {
        let c = |shift| Some(Channel { shift, bits: 8 });
        self.bytes_per_pixel == 4
            && !self.msb_first
            && self.channels[..3] == [c(16), c(8), c(0)]
            && matches!(
                self.channels[3],
                None | Some(Channel { shift: 24, bits: 8 })
            )
    }

    /// The X pixel value of one framebuffer word (RGBA8, R in the low byte).
    #[inline(always)]
    fn pixel(&self, p: u32) -> u32 {
        let mut out = 0;
        for (i, c) in self.channels.iter().enumerate() {
            if let Some(c) = c {
                out |= c.place((p >> (8 * i)) & 0xff);
            }
        }
        out
    }
}

/// `0xAABBGGRR` (the framebuffer's word) to `0xAARRGGBB`.
#[inline(always)]
fn rgba_to_bgra(p: u32) -> u32 {
    (p & 0xff00_ff00) | ((p & 0xff) << 16) | ((p >> 16) & 0xff)
}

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
        fb.tiles()
            .par_iter()
            .enumerate()
            .for_each(|(i, t)| frame.convert(i, t));
    }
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

/// Where an image's pixels live.
enum Memory {
    /// A System V shared-memory segment attached by the server (`info` is where the XImage's
    /// `obdata` points, so it is boxed).
    Shm(Box<XShmSegmentInfo>),
    /// softgl's own memory, sent with XPutImage (the XImage's `data` points into it).
    Heap(Vec<u8>),
}

/// An XImage the size of the framebuffer, and its memory.
pub struct Target {
    image: *mut XImage,
    width: u32,
    height: u32,
    layout: PixelLayout,
    memory: Memory,
    /// What each tile's part of the image holds (see [`convert_cached`]).
    shown: Vec<Option<u32>>,
}

impl Target {
    /// The image's pixel memory, its layout and what its tiles show (split borrows).
    fn parts(&mut self) -> (&mut [u8], &PixelLayout, &mut Vec<Option<u32>>) {
        // SAFETY: `image` is a live XImage owned by this Target.
        let len = unsafe { (*self.image).bytes_per_line as usize * (*self.image).height as usize };
        let pixels = match &mut self.memory {
            Memory::Heap(v) => &mut v[..len],
            // SAFETY: the segment is attached to this process at `shmaddr` with at least `len`
            // bytes (it was created for this image), and only this Target accesses it (the
            // server reads it only during a put, which is completed before the Target is
            // handed out again: `Presenter::take_target`).
            Memory::Shm(info) => unsafe {
                std::slice::from_raw_parts_mut(info.shmaddr as *mut u8, len)
            },
        };
        (pixels, &self.layout, &mut self.shown)
    }

    /// Converts `buffer` of `fb` into the image (see [`convert_cached`]).
    pub fn convert(&mut self, fb: &Framebuffer, buffer: ColorBuffer) {
        let stride = self.stride();
        let (pixels, layout, shown) = self.parts();
        convert_cached(fb, buffer, layout, pixels, stride, shown);
    }

    /// A conversion of `buffer` of `fb` into the image, tile by tile (see
    /// [`FrameConversion`]); None when `fb` has no such buffer or is not the image's size.
    pub fn conversion(
        &mut self,
        fb: &Framebuffer,
        buffer: ColorBuffer,
    ) -> Option<FrameConversion<'_>> {
        if (fb.width(), fb.height()) != (self.width, self.height) {
            return None;
        }
        let stride = self.stride();
        let (pixels, layout, shown) = self.parts();
        FrameConversion::new(fb, buffer, layout, pixels, stride, shown)
    }

    fn stride(&self) -> usize {
        // SAFETY: `image` is a live XImage owned by this Target.
        unsafe { (*self.image).bytes_per_line as usize }
    }

    /// Frees what is local to this process: the XImage structure and the segment mapping.
    /// Server-side resources (the SHM attachment) are released by `Presenter::release`, or by
    /// the server when the connection closes.
    fn free_local(&mut self) {
        if self.image.is_null() {
            return;
        }
        // SAFETY: `image` is a live XImage owned by this Target (not yet freed: it is null
        // after); its `data` is cleared first so that XDestroyImage frees only the structure
        // (the pixel memory is ours). The segment was attached by shmat and is detached once.
        unsafe {
            (*self.image).data = ptr::null_mut();
            if let Some(x) = xlib::xlib() {
                (x.XDestroyImage)(self.image);
            }
            if let Memory::Shm(info) = &mut self.memory {
                libc::shmdt(info.shmaddr as *const libc::c_void);
                info.shmaddr = ptr::null_mut();
            }
        }
        self.image = ptr::null_mut();
    }
}

impl Drop for Target {
    fn drop(&mut self) {
        self.free_local();
    }
}

/// Per drawable: the GC and image used to put frames, kept between frames.
pub struct Presenter {
    gc: usize,
    /// The image of the last put.
    target: Option<Target>,
    /// A second image, whose put is complete: a swap converts into it while the server may
    /// still be reading `target` (see `take_spare`).
    spare: Option<Target>,
    /// The serial of the last put that was not waited for (0: none): the server may still be
    /// reading the image's shared memory, and its error may still be unread.
    unsynced: c_ulong,
    /// False once MIT-SHM failed for this drawable, or when it is turned off.
    use_shm: bool,
}

// SAFETY: the XImage, the segment mapping and the GC are owned by this Presenter alone and
// are only used through `&mut Presenter` (GlxDrawable keeps it in a Mutex), so moving it to
// another thread cannot create shared access.
unsafe impl Send for Presenter {}

impl Default for Presenter {
    fn default() -> Self {
        let env_off = std::env::var("SOFTGL_XSHM").is_ok_and(|v| v == "0");
        Presenter {
            gc: 0,
            target: None,
            spare: None,
            unsynced: 0,
            use_shm: !env_off,
        }
    }
}

/// The X request that puts the image: which one a Presenter used last.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PutPath {
    Shm,
    PutImage,
}

impl Presenter {
    /// Turns MIT-SHM off (tests of the XPutImage path; displays where it misbehaves).
    pub fn disable_shm(&mut self) {
        self.use_shm = false;
    }

    /// Which path the current image uses (None before the first frame).
    pub fn path(&self) -> Option<PutPath> {
        self.target.as_ref().map(|t| match t.memory {
            Memory::Shm(_) => PutPath::Shm,
            Memory::Heap(_) => PutPath::PutImage,
        })
    }

    /// Frees what is local to this process, sending nothing to X (for a display being
    /// closed: the server frees the GC and the segment attachment with the connection).
    pub fn forget(&mut self) {
        self.target = None;
        self.spare = None;
        self.gc = 0;
        self.unsynced = 0;
    }

    /// Frees everything, server-side resources included.
    ///
    /// # Safety
    /// `dpy` is the open display the presenter has been putting to.
    pub unsafe fn release(&mut self, dpy: *mut Display) {
        let Some(x) = xlib::xlib() else { return };
        for mut t in [self.target.take(), self.spare.take()]
            .into_iter()
            .flatten()
        {
            // SAFETY: the target was made on `dpy` (open, per the caller).
            unsafe { Self::release_target(dpy, &mut t) };
        }
        if self.gc != 0 {
            // SAFETY: the GC was created on `dpy`.
            unsafe { (x.XFreeGC)(dpy, self.gc as _) };
            self.gc = 0;
        }
    }

    /// The size of X window `window` (XGetGeometry), in one round trip that also completes
    /// the last put: after it the server has read the image, and an error of that put is
    /// returned here (with the window gone: BadDrawable).
    ///
    /// # Safety
    /// `dpy` is an open display and `window` an XID of it (checked by the server, trapped).
    pub unsafe fn window_size(&mut self, dpy: *mut Display, window: u64) -> Result<(u32, u32), u8> {
        let also = std::mem::take(&mut self.unsynced);
        // SAFETY: `dpy` is open (caller).
        match unsafe { xlib::geometry(dpy, window, also) } {
            (_, Some(code)) => Err(code),
            (None, None) => Err(BAD_DRAWABLE),
            (Some((w, h, _)), None) => Ok((w, h)),
        }
    }

    /// Converts `buffer` of `fb` into an image for the drawable's visual (of the
    /// framebuffer's size) and puts it at the top-left of `drawable`. Err: the X error code
    /// (BadDrawable for a destroyed window, BadMatch for a visual softgl cannot convert to,
    /// BadAlloc when memory for the image ran out).
    ///
    /// `wait`: the put is waited for (XSync) and its error returned. Else it is only flushed:
    /// the server copies the image while the application goes on, and the next present (or
    /// [`Self::window_size`], which glXSwapBuffers calls first) makes sure the copy is done
    /// before the image is written again, and reports the put's error.
    ///
    /// # Safety
    /// `dpy` is an open display, `visual` a visual of it (of depth `depth`), and `drawable` an
    /// XID of it (its validity is checked by the server and trapped).
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn present(
        &mut self,
        dpy: *mut Display,
        drawable: u64,
        visual: *mut Visual,
        depth: i32,
        fb: &Framebuffer,
        buffer: ColorBuffer,
        wait: bool,
    ) -> Result<(), u8> {
        // SAFETY: as this function's contract.
        let mut t = unsafe { self.take_target(dpy, visual, depth, (fb.width(), fb.height())) }?;
        t.convert(fb, buffer);
        // SAFETY: as this function's contract.
        unsafe { self.put_target(dpy, drawable, t, wait) }
    }

    /// The image to present a framebuffer of `size` with, taken out of the presenter (to be
    /// converted into with the presenter unlocked, and given back by `put_target`): the
    /// last put is completed first (the server has read the image), and the image is made
    /// anew when its size is not `size`. Err: the last put's X error, BadMatch for a visual
    /// softgl cannot convert to, BadAlloc when memory for the image ran out.
    ///
    /// # Safety
    /// `dpy` is an open display and `visual` a visual of it, of depth `depth`.
    pub unsafe fn take_target(
        &mut self,
        dpy: *mut Display,
        visual: *mut Visual,
        depth: i32,
        (w, h): (u32, u32),
    ) -> Result<Target, u8> {
        let Some(x) = xlib::xlib() else {
            return Err(BAD_MATCH);
        };
        // SAFETY: as this function's contract.
        unsafe { self.complete(x, dpy) }?;
        let old = self.target.take();
        // SAFETY: as this function's contract.
        unsafe { self.reuse_or_create(x, dpy, old, visual, depth, (w, h)) }
    }

    /// `old` when it has size `(w, h)`, else (freeing `old`) a new image.
    ///
    /// # Safety
    /// As `take_target`; `old` was made on `dpy`.
    unsafe fn reuse_or_create(
        &mut self,
        x: &Xlib,
        dpy: *mut Display,
        old: Option<Target>,
        visual: *mut Visual,
        depth: i32,
        (w, h): (u32, u32),
    ) -> Result<Target, u8> {
        match old {
            Some(t) if (t.width, t.height) == (w, h) => Ok(t),
            old => {
                // SAFETY: as this function's contract.
                unsafe {
                    if let Some(mut old) = old {
                        Self::release_target(dpy, &mut old);
                    }
                    self.create_target(x, dpy, visual, depth, w, h)
                }
            }
        }
    }

    /// As `take_target`, for a swap that converts the next frame while the server may still
    /// be reading the last one (MIT-SHM reads the image's memory during the put): the image
    /// taken is the spare one, whose put is complete, so the last put need not be waited
    /// for; `put_target` then keeps the last put's image as the spare once its put is
    /// complete. The two images take turns, each remembering what it shows.
    ///
    /// # Safety
    /// As `take_target`.
    pub unsafe fn take_spare(
        &mut self,
        dpy: *mut Display,
        visual: *mut Visual,
        depth: i32,
        (w, h): (u32, u32),
    ) -> Result<Target, u8> {
        let Some(x) = xlib::xlib() else {
            return Err(BAD_MATCH);
        };
        let old = self.spare.take();
        // SAFETY: as this function's contract.
        unsafe { self.reuse_or_create(x, dpy, old, visual, depth, (w, h)) }
    }

    /// Gives back an image `take_spare` took, as the spare again (its put, if any, is
    /// complete), for a swap that puts nothing.
    ///
    /// # Safety
    /// `dpy` is the open display it was made on.
    pub unsafe fn restore_spare(&mut self, dpy: *mut Display, t: Target) {
        if let Some(mut other) = self.spare.replace(t) {
            // SAFETY: caller.
            unsafe { Self::release_target(dpy, &mut other) };
        }
    }

    /// Frees a target's server-side attachment and local memory.
    ///
    /// # Safety
    /// `dpy` is the open display the target was made on.
    unsafe fn release_target(dpy: *mut Display, t: &mut Target) {
        if let (Memory::Shm(info), Some(xe)) = (&mut t.memory, xlib::xext()) {
            // SAFETY: the segment was attached on `dpy` (open, per the caller).
            unsafe { (xe.XShmDetach)(dpy, &mut **info) };
        }
        t.free_local();
    }

    /// Gives back the image `take_target` or `take_spare` took, holding a converted frame, and puts it at
    /// the top-left of `drawable` (see `present` for `wait` and the errors).
    ///
    /// # Safety
    /// As `present`; `t` came from `take_target` on this presenter and `dpy`.
    pub unsafe fn put_target(
        &mut self,
        dpy: *mut Display,
        drawable: u64,
        t: Target,
        wait: bool,
    ) -> Result<(), u8> {
        if let Some(mut last) = self.target.replace(t) {
            // The last put's image (when another present did not take it meanwhile): the
            // spare one once its put is complete, else freed.
            if self.unsynced == 0 && self.spare.is_none() {
                self.spare = Some(last);
            } else {
                // SAFETY: made on `dpy` (caller).
                unsafe { Self::release_target(dpy, &mut last) };
            }
        }
        let Some(x) = xlib::xlib() else {
            return Err(BAD_MATCH);
        };
        let Some(t) = self.target.as_mut() else {
            return Err(BAD_ALLOC);
        };
        let (w, h) = (t.width, t.height);
        let image = t.image;
        let shm = matches!(t.memory, Memory::Shm(_));
        let put = |x: &Xlib, gc: usize| {
            // SAFETY: `dpy` is open and `drawable` one of its XIDs; `image` is a live XImage
            // of `visual`/`depth` whose memory holds the converted frame.
            unsafe {
                match (shm, xlib::xext()) {
                    (true, Some(xe)) => {
                        (xe.XShmPutImage)(dpy, drawable, gc as _, image, 0, 0, 0, 0, w, h, 0);
                    }
                    _ => {
                        (x.XPutImage)(dpy, drawable, gc as _, image, 0, 0, 0, 0, w, h);
                    }
                }
            }
        };
        if !wait && self.gc != 0 {
            // SAFETY: `dpy` is open (caller); XFlush only sends the buffered requests.
            unsafe {
                self.unsynced = xlib::next_request(dpy);
                put(x, self.gc);
                (x.XFlush)(dpy);
            }
            return Ok(());
        }
        let gc = &mut self.gc;
        // SAFETY: `dpy` is open and `drawable` one of its XIDs (errors are trapped).
        let ((), err) = unsafe {
            xlib::trap(dpy, |x| {
                if *gc == 0 {
                    *gc = (x.XCreateGC)(dpy, drawable, 0, ptr::null_mut()) as usize;
                }
                if *gc != 0 {
                    put(x, *gc);
                }
            })
        };
        // A failed XCreateGC leaves `gc` 0 (tried again next frame); a failed put keeps a
        // good GC for the next one.
        err.map_or(Ok(()), Err)
    }

    /// Waits for the last put that was not waited for, unless the server is known to have
    /// handled it already (a reply to a later request has arrived); Err: its X error.
    ///
    /// # Safety
    /// `dpy` is the open display of that put.
    unsafe fn complete(&mut self, x: &Xlib, dpy: *mut Display) -> Result<(), u8> {
        let serial = std::mem::take(&mut self.unsynced);
        // SAFETY: `dpy` is open (caller).
        if serial == 0 || unsafe { (x.XLastKnownRequestProcessed)(dpy) } >= serial {
            return Ok(());
        }
        // SAFETY: `dpy` is open (caller); the trap's XSync waits for the put.
        let ((), err) = unsafe { xlib::trap_with(dpy, true, serial, |_| ()) };
        err.map_or(Ok(()), Err)
    }

    /// A new image of `w` x `h` for `visual`: in shared memory when possible, else in ours.
    ///
    /// # Safety
    /// `dpy` is an open display and `visual` one of its visuals, of depth `depth`.
    unsafe fn create_target(
        &mut self,
        x: &Xlib,
        dpy: *mut Display,
        visual: *mut Visual,
        depth: i32,
        w: u32,
        h: u32,
    ) -> Result<Target, u8> {
        if visual.is_null() || depth <= 0 {
            return Err(BAD_MATCH);
        }
        if self.use_shm {
            // SAFETY: as this function's contract.
            match unsafe { Self::create_shm_target(dpy, visual, depth, w, h) } {
                Some(t) => return Ok(t),
                None => self.use_shm = false,
            }
        }
        // SAFETY: `dpy`/`visual`/`depth` are valid (caller); a null data pointer asks Xlib
        // only to compute the layout (bytes_per_line, bits_per_pixel) for us.
        let image = unsafe {
            (x.XCreateImage)(
                dpy,
                visual,
                depth as c_uint,
                ZPixmap,
                0,
                ptr::null_mut(),
                w,
                h,
                32,
                0,
            )
        };
        if image.is_null() {
            return Err(BAD_ALLOC);
        }
        // SAFETY: XCreateImage returned a live image.
        let (len, layout) = unsafe { (image_len(image), image_layout(image)) };
        let mut data = Vec::new();
        let ok = layout.is_some() && data.try_reserve_exact(len).is_ok();
        if !ok {
            // SAFETY: the image is live and has no data.
            unsafe { (x.XDestroyImage)(image) };
            return Err(if layout.is_none() {
                BAD_MATCH
            } else {
                BAD_ALLOC
            });
        }
        data.resize(len, 0);
        // SAFETY: the image is live; `data` outlives it (both are owned by the Target, and
        // `free_local` clears the pointer before destroying the image).
        unsafe { (*image).data = data.as_mut_ptr() as *mut c_char };
        Ok(Target {
            image,
            width: w,
            height: h,
            layout: layout.expect("checked above"),
            memory: Memory::Heap(data),
            shown: Vec::new(),
        })
    }

    /// An image in a shared-memory segment attached by the server; None when the server has
    /// no MIT-SHM or cannot attach it (a remote display), or the segment cannot be made.
    ///
    /// # Safety
    /// As `create_target`.
    unsafe fn create_shm_target(
        dpy: *mut Display,
        visual: *mut Visual,
        depth: i32,
        w: u32,
        h: u32,
    ) -> Option<Target> {
        let x = xlib::xlib()?;
        let xe = xlib::xext()?;
        // SAFETY: `dpy` is open (caller).
        if unsafe { (xe.XShmQueryExtension)(dpy) } == 0 {
            return None;
        }
        let mut info = Box::new(XShmSegmentInfo {
            shmseg: 0,
            shmid: -1,
            shmaddr: ptr::null_mut(),
            readOnly: 0,
        });
        // SAFETY: valid display and visual (caller); `info` is boxed, so the pointer Xlib keeps
        // in the image's obdata stays valid for the image's life (the Target owns both).
        let image = unsafe {
            (xe.XShmCreateImage)(
                dpy,
                visual,
                depth as c_uint,
                ZPixmap,
                ptr::null_mut(),
                &mut *info,
                w,
                h,
            )
        };
        if image.is_null() {
            return None;
        }
        // SAFETY: the image is live.
        let (len, layout) = unsafe { (image_len(image), image_layout(image)) };
        let destroy = |image: *mut XImage| {
            // SAFETY: the image is live and its data is not ours to free by Xlib.
            unsafe {
                (*image).data = ptr::null_mut();
                (x.XDestroyImage)(image);
            }
        };
        let Some(layout) = layout else {
            destroy(image);
            return None;
        };
        // SAFETY: plain System V calls; the segment is private to this process until the server
        // attaches it, and is marked for removal right after, so it cannot leak.
        unsafe {
            let id = libc::shmget(libc::IPC_PRIVATE, len.max(1), libc::IPC_CREAT | 0o600);
            if id < 0 {
                destroy(image);
                return None;
            }
            let addr = libc::shmat(id, ptr::null(), 0);
            if addr as isize == -1 {
                libc::shmctl(id, libc::IPC_RMID, ptr::null_mut());
                destroy(image);
                return None;
            }
            info.shmid = id;
            info.shmaddr = addr as *mut c_char;
            (*image).data = addr as *mut c_char;
            let info_ptr: *mut XShmSegmentInfo = &mut *info;
            let (ok, err) = xlib::trap(dpy, |_| (xe.XShmAttach)(dpy, info_ptr));
            libc::shmctl(id, libc::IPC_RMID, ptr::null_mut());
            if ok == 0 || err.is_some() {
                libc::shmdt(addr);
                destroy(image);
                return None;
            }
        }
        Some(Target {
            image,
            width: w,
            height: h,
            layout,
            memory: Memory::Shm(info),
            shown: Vec::new(),
        })
    }
}

/// Bytes of an image's pixel memory.
///
/// # Safety
/// `image` is a live XImage.
unsafe fn image_len(image: *mut XImage) -> usize {
    // SAFETY: caller.
    let i = unsafe { &*image };
    (i.bytes_per_line.max(0) as usize) * (i.height.max(0) as usize)
}

/// The pixel layout of an image.
///
/// # Safety
/// `image` is a live XImage.
#[allow(clippy::unnecessary_cast)] // c_ulong is u32 on 32-bit targets
unsafe fn image_layout(image: *mut XImage) -> Option<PixelLayout> {
    // SAFETY: caller.
    let i = unsafe { &*image };
    PixelLayout::new(
        [i.red_mask as u64, i.green_mask as u64, i.blue_mask as u64],
        i.depth as u32,
        i.bits_per_pixel as u32,
        i.byte_order != LSBFirst as c_int,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use gl::framebuffer::access::pack_rgba8;
    use gl::FramebufferConfig;

    fn fb_with_pattern(w: u32, h: u32) -> Framebuffer {
        let mut fb = Framebuffer::new(FramebufferConfig {
            width: w,
            height: h,
            ..Default::default()
        });
        let mut data = Vec::new();
        for y in 0..h {
            for x in 0..w {
                data.extend_from_slice(&[x as u8, y as u8, (x ^ y) as u8, 200]);
            }
        }
        fb.write_rgba8(ColorBuffer::Front, 0, 0, w, h, &data, w as usize * 4);
        fb
    }

    #[test]
    fn bgra_layout_flips_rows_and_swaps_channels() {
        let (w, h) = (130u32, 70u32);
        let fb = fb_with_pattern(w, h);
        let layout = PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, false).unwrap();
        assert!(layout.is_bgra8());
        let stride = w as usize * 4 + 8;
        let mut out = vec![0xaau8; stride * h as usize];
        convert(&fb, ColorBuffer::Front, &layout, &mut out, stride);
        for xr in 0..h as usize {
            let y = h as usize - 1 - xr;
            for x in 0..w as usize {
                let p = &out[xr * stride + x * 4..][..4];
                assert_eq!(p, [(x ^ y) as u8, y as u8, x as u8, 200], "({x},{xr})");
            }
            assert_eq!(&out[xr * stride + w as usize * 4..][..8], [0xaa; 8]);
        }
    }

    #[test]
    fn deferred_clears_convert_like_written_pixels() {
        use gl::framebuffer::clear::ClearValues;
        let (w, h) = (200u32, 130u32);
        let make = || {
            let mut fb = Framebuffer::new(FramebufferConfig {
                width: w,
                height: h,
                double_buffered: true,
                ..Default::default()
            });
            let mut data = Vec::new();
            for y in 0..h {
                for x in 0..w {
                    data.extend_from_slice(&[(x * 7) as u8, (y * 3) as u8, (x + y) as u8, 9]);
                }
            }
            fb.write_rgba8(ColorBuffer::Back, 0, 0, w, h, &data, w as usize * 4);
            // Whole tiles of the back buffer deferred, a partial one written, then a swap.
            let c = ClearValues {
                color: Some((pack_rgba8([10, 20, 30, 40]), !0, [false, true])),
                ..Default::default()
            };
            fb.clear([0, 0, 150, 100], &c);
            fb.swap_buffers();
            fb
        };
        let lazy = make();
        assert!(lazy.tiles()[0].pending().color[0].is_some(), "deferred");
        let mut eager = make();
        eager.materialize();
        assert!(eager.tiles()[0].pending().is_empty());
        for layout in [
            PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, false).unwrap(),
            PixelLayout::new([0xf800, 0x7e0, 0x1f], 16, 16, false).unwrap(),
            PixelLayout::new([0xff0000, 0xff00, 0xff], 32, 32, true).unwrap(),
        ] {
            let stride = w as usize * layout.bytes_per_pixel + 4;
            let mut want = vec![1u8; stride * h as usize];
            convert(&eager, ColorBuffer::Front, &layout, &mut want, stride);
            let mut got = vec![1u8; stride * h as usize];
            convert(&lazy, ColorBuffer::Front, &layout, &mut got, stride);
            assert!(got == want, "{layout:?}");
        }
        // X row 0 is GL row 129 (not cleared): the pattern; GL row 0 (X row 129) is cleared.
        let layout = PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, false).unwrap();
        let mut out = vec![0u8; w as usize * 4 * h as usize];
        convert(&lazy, ColorBuffer::Front, &layout, &mut out, w as usize * 4);
        let last = (h as usize - 1) * w as usize * 4;
        assert_eq!(&out[last..last + 4], [30, 20, 10, 40]);
        assert_eq!(&out[4..8], [(1 + 129) as u8, (129 * 3) as u8, 7, 9]);
    }

    #[test]
    fn cached_conversion_equals_a_fresh_one_frame_after_frame() {
        use gl::framebuffer::clear::ClearValues;
        let (w, h) = (200u32, 130u32);
        let mut fb = Framebuffer::new(FramebufferConfig {
            width: w,
            height: h,
            double_buffered: true,
            alpha_bits: 0,
            ..Default::default()
        });
        let layout = PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, false).unwrap();
        let stride = w as usize * 4;
        let mut image = vec![0u8; stride * h as usize];
        let mut shown = Vec::new();
        let clear = |fb: &mut Framebuffer, c: [u8; 4], rect: [i32; 4]| {
            let v = ClearValues {
                color: Some((pack_rgba8(c), !0, [false, true])),
                ..Default::default()
            };
            fb.clear(rect, &v);
        };
        let all = [0, 0, w as i32, h as i32];
        // Frames: the same clear (skipped tiles), drawn tiles, a new clear colour, a partial
        // clear, a swap without a clear (the back buffer stays a copy).
        let frames: [&dyn Fn(&mut Framebuffer); 7] = [
            &|fb| clear(fb, [1, 2, 3, 4], all),
            &|fb| clear(fb, [1, 2, 3, 4], all),
            &|fb| {
                clear(fb, [1, 2, 3, 4], all);
                fb.write_rgba8(ColorBuffer::Back, 60, 10, 2, 1, &[9; 8], 8);
            },
            &|fb| clear(fb, [1, 2, 3, 4], all),
            &|fb| clear(fb, [5, 6, 7, 8], all),
            &|fb| clear(fb, [0, 0, 0, 0], [0, 0, 100, 100]),
            &|_| {},
        ];
        for (i, frame) in frames.iter().enumerate() {
            frame(&mut fb);
            fb.swap_buffers();
            convert_cached(
                &fb,
                ColorBuffer::Front,
                &layout,
                &mut image,
                stride,
                &mut shown,
            );
            let mut fresh = vec![0xeeu8; image.len()];
            convert(&fb, ColorBuffer::Front, &layout, &mut fresh, stride);
            assert!(image == fresh, "frame {i}");
            // Every tile is whole-cleared except in frame 2 (tile 0 drawn into).
            let fill = pack_rgba8([1, 2, 3, 0xff]);
            if i < 4 {
                assert_eq!(shown[0], (i != 2).then_some(fill), "frame {i}");
                assert_eq!(shown[1], Some(fill), "frame {i}");
            }
        }
    }

    /// A conversion tile by tile, in any order (as `finish_visiting` hands tiles over), gives
    /// the image `convert` gives; a tile that is not the one of its index (after a resize) is
    /// ignored, and `fits` tells the framebuffer changed.
    #[test]
    fn tile_by_tile_conversion_in_any_order_equals_convert() {
        let (w, h) = (200u32, 130u32);
        let fb = fb_with_pattern(w, h);
        for layout in [
            PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, false).unwrap(),
            PixelLayout::new([0xf800, 0x7e0, 0x1f], 16, 16, false).unwrap(),
        ] {
            let stride = w as usize * layout.bytes_per_pixel + 12;
            let mut want = vec![3u8; stride * h as usize];
            convert(&fb, ColorBuffer::Front, &layout, &mut want, stride);
            // The image one row short: the bottom X row is left alone.
            let mut got = vec![3u8; stride * (h as usize - 1)];
            let mut shown = Vec::new();
            let c = FrameConversion::new(
                &fb,
                ColorBuffer::Front,
                &layout,
                &mut got,
                stride,
                &mut shown,
            )
            .unwrap();
            let tiles = fb.tiles();
            for i in (0..tiles.len()).rev() {
                c.convert(i, &tiles[i]);
                // Another tile under this index is not this conversion's.
                c.convert(i, &tiles[(i + 1) % tiles.len()]);
            }
            assert!(c.fits(&fb));
            assert!(!c.fits(&fb_with_pattern(w, h + 1)));
            drop(c);
            assert!(got[..] == want[..got.len()], "{layout:?}");
        }
    }

    #[test]
    fn generic_layouts_565_msb_and_argb() {
        let fb = fb_with_pattern(3, 2);
        let l565 = PixelLayout::new([0xf800, 0x7e0, 0x1f], 16, 16, false).unwrap();
        let mut one = Framebuffer::new(FramebufferConfig {
            width: 2,
            height: 1,
            ..Default::default()
        });
        one.write_rgba8(
            ColorBuffer::Front,
            0,
            0,
            2,
            1,
            &[255, 0x84, 0x40, 255, 0, 255, 7, 0],
            8,
        );
        let mut out = vec![0u8; 4];
        convert(&one, ColorBuffer::Front, &l565, &mut out, 4);
        assert_eq!(u16::from_le_bytes([out[0], out[1]]), 31 << 11 | 33 << 5 | 8);
        assert_eq!(u16::from_le_bytes([out[2], out[3]]), 63 << 5);
        let msb = PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 32, true).unwrap();
        assert!(!msb.is_bgra8());
        let mut out = vec![0u8; 24];
        convert(&fb, ColorBuffer::Front, &msb, &mut out, 12);
        assert_eq!(&out[12 + 4..12 + 8], [0, 1, 0, 1]); // GL (1,0): r=1 g=0 b=1
        let argb = PixelLayout::new([0xff0000, 0xff00, 0xff], 32, 32, false).unwrap();
        assert_eq!(argb.pixel(pack_rgba8([1, 2, 3, 4])), 0x0401_0203);
        let rgb10 = PixelLayout::new([0x3ff00000, 0xffc00, 0x3ff], 30, 32, false).unwrap();
        assert_eq!(
            rgb10.pixel(pack_rgba8([255, 0, 128, 0])),
            0x3ff0_0000 | 0x202
        );
        assert!(PixelLayout::new([0xff0000, 0xff00, 0xff], 24, 24, false).is_none());
        assert!(PixelLayout::new([0xf0f000, 0xff00, 0xff], 24, 32, false).is_none());
    }

    #[test]
    fn missing_alpha_reads_as_opaque() {
        let mut fb = Framebuffer::new(FramebufferConfig {
            width: 1,
            height: 1,
            alpha_bits: 0,
            ..Default::default()
        });
        fb.write_rgba8(ColorBuffer::Front, 0, 0, 1, 1, &[1, 2, 3, 0], 4);
        let argb = PixelLayout::new([0xff0000, 0xff00, 0xff], 32, 32, false).unwrap();
        let mut out = [0u8; 4];
        convert(&fb, ColorBuffer::Front, &argb, &mut out, 4);
        assert_eq!(u32::from_le_bytes(out), 0xff01_0203);
    }
}
