//! glXUseXFont (GLX 1.4 section 3.3.11; the glXUseXFont man page): bitmap display lists from
//! an X font.
//!
//! For glyph `first + i`, display list `list_base + i` holds one glBitmap whose width,
//! height, xorig and yorig are `rbearing - lbearing`, `ascent + descent`, `-lbearing` and
//! `descent` (the GLX specification's values; the man page's `descent - 1` puts the glyph one
//! row too high, and is not what Mesa does either), xmove is the glyph's width and ymove 0.
//! The glyph's pixels are what the X server draws: each glyph is drawn with `XDrawString`
//! (`XDrawString16` beyond byte 255) into a 1-bit pixmap and read back with `XGetImage`, so
//! the bitmap matches X text exactly. A glyph the font does not define gets a list with a
//! 0x0 glBitmap that advances by the font's default character's width (nothing when the
//! font has no default character), so strings keep their spacing.
//!
//! The glyph bitmaps carry their own unpack modes (alignment 1, MSB first; commands are
//! self-contained), so the application's pixel store state is neither read nor changed. glXUseXFont does an implicit glFlush.
//! Errors (section 3.3.11): BadFont for an id that is not a font; GLXBadContextState while a
//! display list is being compiled (nothing is changed then).

use std::os::raw::{c_char, c_int, c_uint};
use std::ptr;

use gl::enums::*;
use gl::pixel::PixelStoreModes;
use gl::{Command, Pixels, Reply};
use x11_dl::xlib::{Display, XChar2b, XCharStruct, XFontStruct, XGCValues, Xlib, XID};

use crate::binding::int_reply;
use crate::xlib::{self, BAD_FONT};

/// Why glXUseXFont failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FontError {
    /// `font` is not a font (X error BadFont).
    BadFont,
    /// A display list is being compiled (GLXBadContextState).
    BadContextState,
}

impl FontError {
    /// The X error code for BadFont; None for the GLX error (whose code is the GLX
    /// extension's error base + GLXBadContextState, known to the entry point).
    pub fn x_code(self) -> Option<u8> {
        match self {
            FontError::BadFont => Some(BAD_FONT),
            FontError::BadContextState => None,
        }
    }
}

/// A glyph's metrics, when the font defines the glyph.
fn glyph_metrics(fs: &XFontStruct, c: u32) -> Option<XCharStruct> {
    let (byte1, byte2) = (c >> 8, c & 0xff);
    let (min2, max2) = (fs.min_char_or_byte2, fs.max_char_or_byte2);
    if byte1 < fs.min_byte1 || byte1 > fs.max_byte1 || byte2 < min2 || byte2 > max2 {
        return None;
    }
    if fs.per_char.is_null() {
        return Some(fs.min_bounds);
    }
    let index =
        (byte1 - fs.min_byte1) as usize * (max2 - min2 + 1) as usize + (byte2 - min2) as usize;
    let count = (fs.max_byte1 - fs.min_byte1 + 1) as usize * (max2 - min2 + 1) as usize;
    if index >= count {
        return None;
    }
    // SAFETY: `per_char` holds one XCharStruct per character of the font's range (XQueryFont),
    // `count` of them, and `index < count`.
    let m = unsafe { *fs.per_char.add(index) };
    // X: a character whose metrics are all zero does not exist.
    let exists =
        m.lbearing != 0 || m.rbearing != 0 || m.width != 0 || m.ascent != 0 || m.descent != 0;
    exists.then_some(m)
}

/// The glBitmap of one glyph: bytes of rows from the bottom, `(w + 7) / 8` bytes a row.
fn bitmap_rows(w: usize, h: usize, bit: impl Fn(usize, usize) -> bool) -> Vec<u8> {
    let row_bytes = w.div_ceil(8);
    let mut out = vec![0u8; row_bytes * h];
    for xr in 0..h {
        let gl_row = h - 1 - xr;
        for x in 0..w {
            if bit(x, xr) {
                out[gl_row * row_bytes + x / 8] |= 0x80 >> (x % 8);
            }
        }
    }
    out
}

/// X resources for drawing glyphs: a 1-bit pixmap large enough for every glyph and its GC.
struct Scratch<'a> {
    x: &'a Xlib,
    dpy: *mut Display,
    pixmap: XID,
    gc: x11_dl::xlib::GC,
}

impl Scratch<'_> {
    /// Draws glyph `c` (metrics `m`) and reads its bits back.
    ///
    /// # Safety
    /// The display is open and the scratch resources live.
    unsafe fn glyph(&self, c: u32, m: &XCharStruct, w: usize, h: usize) -> Option<Vec<u8>> {
        let x = self.x;
        // SAFETY: caller: open display, live pixmap and GC of it.
        unsafe {
            (x.XSetForeground)(self.dpy, self.gc, 0);
            (x.XFillRectangle)(
                self.dpy,
                self.pixmap,
                self.gc,
                0,
                0,
                w as c_uint,
                h as c_uint,
            );
            (x.XSetForeground)(self.dpy, self.gc, 1);
            let (ox, oy) = (-(m.lbearing as c_int), m.ascent as c_int);
            if c < 256 {
                let s = [c as u8 as c_char];
                (x.XDrawString)(self.dpy, self.pixmap, self.gc, ox, oy, s.as_ptr(), 1);
            } else {
                let mut s = XChar2b {
                    byte1: (c >> 8) as u8,
                    byte2: (c & 0xff) as u8,
                };
                (x.XDrawString16)(self.dpy, self.pixmap, self.gc, ox, oy, &mut s, 1);
            }
            let image = (x.XGetImage)(
                self.dpy,
                self.pixmap,
                0,
                0,
                w as c_uint,
                h as c_uint,
                1,
                x11_dl::xlib::XYPixmap,
            );
            if image.is_null() {
                return None;
            }
            let rows = bitmap_rows(w, h, |px, py| {
                (x.XGetPixel)(image, px as c_int, py as c_int) & 1 != 0
            });
            (x.XDestroyImage)(image);
            Some(rows)
        }
    }
}

/// glXUseXFont on the calling thread's current context, whose drawable is on `dpy`: `exec`
/// executes one command on that context (as the application's own calls would: a glFlush
/// through it presents the front buffer).
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn use_x_font(
    exec: &mut dyn FnMut(Command) -> Reply,
    dpy: *mut Display,
    font: XID,
    first: i32,
    count: i32,
    list_base: i32,
) -> Result<(), FontError> {
    let list_index = int_reply(exec(Command::GetIntegerv {
        pname: GL_LIST_INDEX,
    }));
    if list_index.unwrap_or(0) != 0 {
        return Err(FontError::BadContextState);
    }
    exec(Command::Flush);
    let Some(x) = xlib::xlib() else {
        return Err(FontError::BadFont);
    };
    if dpy.is_null() {
        return Err(FontError::BadFont);
    }
    // SAFETY: `dpy` is open (caller); a bad font id is a trapped BadFont and a null result.
    let (fs, err) = unsafe { xlib::trap(dpy, |x| (x.XQueryFont)(dpy, font)) };
    if fs.is_null() || err.is_some() {
        return Err(FontError::BadFont);
    }
    // SAFETY: XQueryFont returned a live font structure, freed below with XFreeFontInfo.
    let info = unsafe { &*fs };
    let r = if count > 0 {
        // SAFETY: `dpy` is open.
        unsafe { build_lists(exec, x, dpy, font, info, first, count, list_base) }
    } else {
        Ok(())
    };
    // SAFETY: frees the structure XQueryFont allocated (not the font itself, which the
    // application owns).
    unsafe { (x.XFreeFontInfo)(ptr::null_mut(), fs, 1) };
    r
}

/// Creates the scratch pixmap and GC, compiles the lists, frees the scratch resources.
///
/// # Safety
/// `dpy` is open and `info` the metrics of `font` on it.
#[allow(clippy::too_many_arguments)]
unsafe fn build_lists(
    exec: &mut dyn FnMut(Command) -> Reply,
    x: &Xlib,
    dpy: *mut Display,
    font: XID,
    info: &XFontStruct,
    first: i32,
    count: i32,
    list_base: i32,
) -> Result<(), FontError> {
    let max_w = (info.max_bounds.rbearing as i32 - info.min_bounds.lbearing as i32).max(1);
    let max_h = (info.max_bounds.ascent as i32 + info.max_bounds.descent as i32).max(1);
    // SAFETY: `dpy` is open; the pixmap and GC are freed below. `font` was just validated.
    let scratch = unsafe {
        let root = (x.XDefaultRootWindow)(dpy);
        let pixmap = (x.XCreatePixmap)(dpy, root, max_w as c_uint, max_h as c_uint, 1);
        let mut values: XGCValues = std::mem::zeroed();
        values.font = font;
        values.foreground = 0;
        values.background = 0;
        let mask = x11_dl::xlib::GCFont | x11_dl::xlib::GCForeground | x11_dl::xlib::GCBackground;
        let gc = (x.XCreateGC)(dpy, pixmap, mask as _, &mut values);
        Scratch { x, dpy, pixmap, gc }
    };
    let default = glyph_metrics(info, info.default_char);
    // Glyph rows are byte-aligned, MSB first: the bitmaps carry these unpack modes (the
    // application's pixel-store state is neither used nor changed).
    let unpack = PixelStoreModes {
        alignment: 1,
        ..PixelStoreModes::default()
    };
    for i in 0..count {
        let c = first.wrapping_add(i);
        let list = list_base.wrapping_add(i) as u32;
        let glyph = u32::try_from(c)
            .ok()
            .and_then(|c| Some((c, glyph_metrics(info, c)?)));
        let bitmap = match glyph {
            Some((c, m)) => {
                let w = (m.rbearing as i32 - m.lbearing as i32).max(0) as usize;
                let h = (m.ascent as i32 + m.descent as i32).max(0) as usize;
                let data = if w > 0 && h > 0 && w <= max_w as usize && h <= max_h as usize {
                    // SAFETY: open display, live scratch resources.
                    unsafe { scratch.glyph(c, &m, w, h) }
                } else {
                    None
                };
                match data {
                    Some(data) => Command::Bitmap {
                        w: w as i32,
                        h: h as i32,
                        xorig: -(m.lbearing as f32),
                        yorig: m.descent as f32,
                        xmove: m.width as f32,
                        ymove: 0.0,
                        data: Some(Pixels {
                            unpack,
                            bytes: data.into(),
                        }),
                    },
                    None => empty_bitmap(m.width as f32),
                }
            }
            None => empty_bitmap(default.map_or(0.0, |d| d.width as f32)),
        };
        exec(Command::NewList {
            list,
            mode: GL_COMPILE,
        });
        exec(bitmap);
        exec(Command::EndList);
    }
    // SAFETY: frees the scratch resources created above on the open display.
    unsafe {
        (x.XFreeGC)(dpy, scratch.gc);
        (x.XFreePixmap)(dpy, scratch.pixmap);
    }
    Ok(())
}

/// A glBitmap that draws nothing and advances the raster position by `xmove`.
fn empty_bitmap(xmove: f32) -> Command {
    Command::Bitmap {
        w: 0,
        h: 0,
        xorig: 0.0,
        yorig: 0.0,
        xmove,
        ymove: 0.0,
        data: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bitmap_rows_flip_and_pack_msb_first() {
        // 10x2: X row 0 has pixels 0 and 9, X row 1 has pixel 1.
        let rows = bitmap_rows(10, 2, |x, y| {
            (y == 0 && (x == 0 || x == 9)) || (y == 1 && x == 1)
        });
        assert_eq!(rows, vec![0x40, 0x00, 0x80, 0x40]);
    }
}
