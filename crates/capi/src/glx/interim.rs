//! Interim window drawables, until the `drawable` / `present` modules land (same API): a GLX
//! drawable for an X window (explicit with glXCreateWindow or implicit at make-current),
//! owning a `gl::SharedFramebuffer` sized like the window, presented with XPutImage. Windows
//! only, no X error trapping. Owner: glx helper; deleted when `drawable` lands.

use std::collections::HashMap;
use std::os::raw::{c_char, c_int, c_uint, c_ulong};
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

use gl::framebuffer::ColorBuffer;
use gl::{Framebuffer, FramebufferConfig, SharedFramebuffer};
use x11_dl::xlib::{Display, Visual, XImage, GC, XID};

use super::entry::xlib;

/// What a drawable's framebuffer is made of and how it is shown.
#[derive(Clone, Copy, Debug)]
pub struct SurfaceFormat {
    pub depth_bits: u8,
    pub stencil_bits: u8,
    pub accum_bits: u8,
    pub alpha_bits: u8,
    pub double_buffered: bool,
    pub visual: usize,
    pub x_depth: c_int,
    pub fbconfig_id: c_int,
}

/// Why creating a drawable failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawableError {
    NoDisplay,
    BadWindow,
}

pub struct GlxDrawable {
    dpy: usize,
    window: u64,
    gc: usize,
    pub format: SurfaceFormat,
    pub fb: SharedFramebuffer,
}

// SAFETY: the raw X handles are only used with the display they belong to; Xlib serialises
// access when the application called XInitThreads, which GLX requires of threaded programs.
unsafe impl Send for GlxDrawable {}
// SAFETY: as above.
unsafe impl Sync for GlxDrawable {}

/// Drawables by (display, XID).
type Table = HashMap<(usize, u64), Arc<GlxDrawable>>;

fn table() -> MutexGuard<'static, Table> {
    static MAP: OnceLock<Mutex<Table>> = OnceLock::new();
    MAP.get_or_init(|| Mutex::new(HashMap::new()))
        .lock()
        .unwrap_or_else(|e| e.into_inner())
}

/// The window's size, None when it is not a drawable.
fn geometry(dpy: usize, window: u64) -> Option<(u32, u32)> {
    let x = xlib()?;
    let (mut root, mut px, mut py, mut w, mut h, mut b, mut d) = (0, 0, 0, 0, 0, 0, 0);
    // SAFETY: `dpy` is the application's open display; every out-pointer is a local.
    let ok = unsafe {
        (x.XGetGeometry)(
            dpy as *mut Display,
            window as c_ulong,
            &mut root,
            &mut px,
            &mut py,
            &mut w,
            &mut h,
            &mut b,
            &mut d,
        )
    };
    (ok != 0).then_some((w, h))
}

pub fn lookup(dpy: *mut Display, xid: XID) -> Option<Arc<GlxDrawable>> {
    table().get(&(dpy as usize, xid)).cloned()
}

fn new_window(
    dpy: usize,
    xid: XID,
    format: SurfaceFormat,
) -> Result<Arc<GlxDrawable>, DrawableError> {
    let x = xlib().ok_or(DrawableError::NoDisplay)?;
    let (w, h) = geometry(dpy, xid).ok_or(DrawableError::BadWindow)?;
    // SAFETY: an open display and an existing window (XGetGeometry succeeded).
    let gc = unsafe { (x.XCreateGC)(dpy as *mut Display, xid, 0, std::ptr::null_mut()) };
    let fb = Framebuffer::shared(FramebufferConfig {
        width: w,
        height: h,
        depth_bits: format.depth_bits,
        stencil_bits: format.stencil_bits,
        accum_bits: format.accum_bits,
        alpha_bits: format.alpha_bits,
        double_buffered: format.double_buffered,
    });
    let d = Arc::new(GlxDrawable {
        dpy,
        window: xid,
        gc: gc as usize,
        format,
        fb,
    });
    table().insert((dpy, xid), d.clone());
    Ok(d)
}

/// glXCreateWindow (the GLXWindow's id is the window's).
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn create_window(
    dpy: *mut Display,
    window: XID,
    fmt: SurfaceFormat,
) -> Result<XID, DrawableError> {
    new_window(dpy as usize, window, fmt).map(|_| window)
}

/// glXMakeCurrent on a plain X window: its drawable, made on first use.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn implicit_window(
    dpy: *mut Display,
    window: XID,
    fmt: SurfaceFormat,
) -> Result<Arc<GlxDrawable>, DrawableError> {
    match lookup(dpy, window) {
        Some(d) => Ok(d),
        None => new_window(dpy as usize, window, fmt),
    }
}

/// # Safety
/// `dpy` is an open display.
pub unsafe fn destroy(dpy: *mut Display, xid: XID) -> bool {
    table().remove(&(dpy as usize, xid)).is_some()
}

impl GlxDrawable {
    /// Resizes the framebuffer to the window's size; true when it changed.
    pub fn sync_size(&self) -> bool {
        let Some((w, h)) = geometry(self.dpy, self.window) else {
            return false;
        };
        let mut fb = self.fb.lock().unwrap_or_else(|e| e.into_inner());
        if (fb.width(), fb.height()) == (w.max(1), h.max(1)) {
            return false;
        }
        fb.resize(w, h);
        true
    }

    /// Copies the front buffer to the window.
    pub fn present_front(&self) -> Result<(), u8> {
        let Some(x) = xlib() else { return Ok(()) };
        let fb = self.fb.lock().unwrap_or_else(|e| e.into_inner());
        let (w, h) = (fb.width() as usize, fb.height() as usize);
        let mut rgba = vec![0u8; w * h * 4];
        fb.read_rgba8(
            ColorBuffer::Front,
            0,
            0,
            w as u32,
            h as u32,
            &mut rgba,
            w * 4,
        );
        drop(fb);
        // SAFETY: the format's visual is a Visual* of this display (from XGetVisualInfo).
        let v = unsafe { &*(self.format.visual as *const Visual) };
        let masks = [v.red_mask, v.green_mask, v.blue_mask];
        let shift = |m: u64| (m.trailing_zeros(), 8u32.saturating_sub(m.count_ones()));
        let [r, g, b] = masks.map(shift);
        let mut px = vec![0u32; w * h];
        for (y, row) in px.chunks_exact_mut(w).enumerate() {
            let src = &rgba[(h - 1 - y) * w * 4..][..w * 4];
            for (p, s) in row.iter_mut().zip(src.chunks_exact(4)) {
                *p = ((s[0] as u32) >> r.1) << r.0
                    | ((s[1] as u32) >> g.1) << g.0
                    | ((s[2] as u32) >> b.1) << b.0;
            }
        }
        let mut img = XImage {
            width: w as c_int,
            height: h as c_int,
            xoffset: 0,
            format: x11_dl::xlib::ZPixmap,
            data: px.as_mut_ptr() as *mut c_char,
            byte_order: if cfg!(target_endian = "little") { 0 } else { 1 },
            bitmap_unit: 32,
            bitmap_bit_order: 0,
            bitmap_pad: 32,
            depth: self.format.x_depth,
            bytes_per_line: (w * 4) as c_int,
            bits_per_pixel: 32,
            red_mask: masks[0] as c_ulong,
            green_mask: masks[1] as c_ulong,
            blue_mask: masks[2] as c_ulong,
            obdata: std::ptr::null_mut(),
            // SAFETY: a table of nullable function pointers, filled by XInitImage.
            funcs: unsafe { std::mem::zeroed() },
        };
        // SAFETY: `img` describes `px` (w*h 32-bit pixels, alive until after XPutImage);
        // XInitImage fills its function table; the display, window and GC are live.
        unsafe {
            if (x.XInitImage)(&mut img) == 0 {
                return Err(8);
            }
            (x.XPutImage)(
                self.dpy as *mut Display,
                self.window,
                self.gc as GC,
                &mut img,
                0,
                0,
                0,
                0,
                w as c_uint,
                h as c_uint,
            );
            (x.XFlush)(self.dpy as *mut Display);
        }
        Ok(())
    }

    /// glXSwapBuffers: back to front, then present.
    pub fn swap_buffers(&self) -> Result<(), u8> {
        if !self.format.double_buffered {
            return Ok(());
        }
        self.fb
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .swap_buffers();
        self.present_front()
    }
}
