//! glXUseXFont against a private Xvfb: text drawn with the display lists built from the
//! "fixed" font must match, pixel for pixel, the same text drawn by the X server with
//! XDrawString; advances follow the font's widths; the pixel store state is kept; bad fonts
//! and list construction mode are errors.

/// The private Xvfb of the GLX crate's tests.
#[path = "../../glx/tests/xvfb/mod.rs"]
mod xvfb;

use gl::enums::*;
use gl::framebuffer::ColorBuffer;
use gl::{Command, Framebuffer, FramebufferConfig};
use glx::xfont::{use_x_font, FontError};
use softgl::current::CapiContext;
use x11_dl::xlib::XFontStruct;
use xvfb::XServer;

const W: u32 = 96;
const H: u32 = 40;

fn context() -> CapiContext {
    let mut ctx = CapiContext::new(0, 24, 8, 0);
    let fb = Framebuffer::shared(FramebufferConfig {
        width: W,
        height: H,
        ..Default::default()
    });
    ctx.gl.make_current(Some(fb));
    ctx
}

fn raster_x(ctx: &mut CapiContext) -> i32 {
    ctx.get_int(GL_CURRENT_RASTER_POSITION)
}

/// The text as X draws it: white on black, baseline at (x, base) from the top-left. 1 where
/// the pixel is set, rows from the top.
fn x_text(s: &XServer, fs: *mut XFontStruct, text: &[u8], x: i32, base: i32) -> Vec<u8> {
    // SAFETY: open display, live font structure; the pixmap, GC and image are freed.
    unsafe {
        let root = (s.x.XDefaultRootWindow)(s.dpy);
        let depth = (s.x.XDefaultDepth)(s.dpy, (s.x.XDefaultScreen)(s.dpy));
        let pm = (s.x.XCreatePixmap)(s.dpy, root, W, H, depth as u32);
        let gc = (s.x.XCreateGC)(s.dpy, pm, 0, std::ptr::null_mut());
        (s.x.XSetForeground)(s.dpy, gc, 0);
        (s.x.XFillRectangle)(s.dpy, pm, gc, 0, 0, W, H);
        (s.x.XSetForeground)(s.dpy, gc, 0xff_ffff);
        (s.x.XSetFont)(s.dpy, gc, (*fs).fid);
        (s.x.XDrawString)(
            s.dpy,
            pm,
            gc,
            x,
            base,
            text.as_ptr() as _,
            text.len() as i32,
        );
        let img = (s.x.XGetImage)(s.dpy, pm, 0, 0, W, H, !0, x11_dl::xlib::ZPixmap);
        let mut out = Vec::new();
        for y in 0..H as i32 {
            for x in 0..W as i32 {
                out.push(((s.x.XGetPixel)(img, x, y) & 0xff_ffff != 0) as u8);
            }
        }
        (s.x.XDestroyImage)(img);
        (s.x.XFreeGC)(s.dpy, gc);
        (s.x.XFreePixmap)(s.dpy, pm);
        out
    }
}

/// The context's framebuffer as 1 (white) / 0, rows from the top.
fn gl_text(ctx: &mut CapiContext) -> Vec<u8> {
    ctx.execute(Command::Finish);
    let fb = ctx.gl.framebuffer().unwrap().lock().unwrap();
    let mut rgba = vec![0u8; (W * H * 4) as usize];
    fb.read_rgba8(ColorBuffer::Front, 0, 0, W, H, &mut rgba, W as usize * 4);
    let mut out = Vec::new();
    for xr in 0..H as usize {
        let y = H as usize - 1 - xr;
        for x in 0..W as usize {
            let p = &rgba[(y * W as usize + x) * 4..][..3];
            assert!(p == [0, 0, 0] || p == [255, 255, 255], "pixel {p:?}");
            out.push((p[0] != 0) as u8);
        }
    }
    out
}

#[test]
fn fixed_font_lists_draw_what_x_draws() {
    let Some(s) = XServer::start() else { return };
    // SAFETY: open display; the font is freed at the end.
    let fs = unsafe { (s.x.XLoadQueryFont)(s.dpy, c"fixed".as_ptr()) };
    assert!(!fs.is_null(), "the X server has no font \"fixed\"");
    // SAFETY: live font structure.
    let fid = unsafe { (*fs).fid };
    let mut ctx = context();
    // Unusual unpack state: the lists must be compiled with the defaults all the same, and the
    // application's state must be back afterwards.
    ctx.execute(Command::PixelStore {
        pname: GL_UNPACK_LSB_FIRST,
        param: 1.0,
    });
    ctx.execute(Command::PixelStore {
        pname: GL_UNPACK_ALIGNMENT,
        param: 8.0,
    });
    let base = 1000;
    // SAFETY: open display.
    unsafe { use_x_font(&mut |c| ctx.execute(c), s.dpy, fid, 32, 96, base as i32) }.unwrap();
    assert_eq!(ctx.get_int(GL_UNPACK_ALIGNMENT), 8);
    assert_eq!(ctx.get_int(GL_UNPACK_LSB_FIRST), 1);
    assert_eq!(ctx.gl.execute(Command::GetError).as_int(), 0);

    let text = b"Ag|_@qW";
    let (x0, baseline) = (3, 25);
    ctx.execute(Command::Color {
        c: [1.0, 1.0, 1.0, 1.0],
    });
    ctx.execute(Command::WindowPos {
        v: [x0 as f32, (H as i32 - baseline) as f32, 0.0],
    });
    let mut expect_x = x0;
    for &c in text {
        ctx.execute(Command::CallList {
            list: base + c as u32 - 32,
        });
        // SAFETY: live font structure, one byte.
        expect_x += unsafe { (s.x.XTextWidth)(fs, [c as i8].as_ptr(), 1) };
        assert_eq!(
            raster_x(&mut ctx),
            expect_x,
            "advance after {:?}",
            c as char
        );
    }
    let want = x_text(&s, fs, text, x0, baseline);
    let got = gl_text(&mut ctx);
    assert!(
        want.iter().filter(|&&p| p == 1).count() > 40,
        "X drew the text"
    );
    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
        assert_eq!(
            g,
            w,
            "pixel ({}, {}) from the top",
            i % W as usize,
            i / W as usize
        );
    }
    // SAFETY: frees the font loaded above.
    unsafe { (s.x.XFreeFont)(s.dpy, fs) };
}

#[test]
fn missing_glyphs_and_errors() {
    let Some(s) = XServer::start() else { return };
    // SAFETY: open display.
    let fs = unsafe { (s.x.XLoadQueryFont)(s.dpy, c"fixed".as_ptr()) };
    assert!(!fs.is_null());
    // SAFETY: live font structure.
    let info = unsafe { &*fs };
    let mut ctx = context();
    // Glyph 300 does not exist in a one-byte font: its list draws nothing and advances by
    // the default character's width.
    assert_eq!(info.max_byte1, 0);
    let dc = info.default_char;
    let default_width = if dc >= info.min_char_or_byte2 && dc <= info.max_char_or_byte2 {
        // SAFETY: per_char has one entry per character of the range (or is null).
        unsafe {
            if info.per_char.is_null() {
                info.min_bounds.width as i32
            } else {
                (*info.per_char.add((dc - info.min_char_or_byte2) as usize)).width as i32
            }
        }
    } else {
        0
    };
    // SAFETY: open display.
    unsafe { use_x_font(&mut |c| ctx.execute(c), s.dpy, info.fid, 300, 2, 50) }.unwrap();
    ctx.execute(Command::WindowPos {
        v: [10.0, 10.0, 0.0],
    });
    ctx.execute(Command::CallList { list: 51 });
    assert_eq!(raster_x(&mut ctx), 10 + default_width);
    assert!(gl_text(&mut ctx).iter().all(|&p| p == 0));
    assert_eq!(ctx.get_int(GL_LIST_INDEX), 0);

    // SAFETY (below): open display.
    unsafe {
        assert_eq!(
            use_x_font(&mut |c| ctx.execute(c), s.dpy, 0x7fff_0001, 32, 10, 1),
            Err(FontError::BadFont)
        );
        assert_eq!(FontError::BadFont.x_code(), Some(7));
        ctx.execute(Command::NewList {
            list: 7,
            mode: GL_COMPILE,
        });
        assert_eq!(
            use_x_font(&mut |c| ctx.execute(c), s.dpy, info.fid, 32, 10, 1),
            Err(FontError::BadContextState)
        );
        ctx.execute(Command::EndList);
        // No list was made by the failed calls.
        assert_eq!(ctx.gl.execute(Command::IsList { list: 1 }).as_int(), 0);
        (s.x.XSync)(s.dpy, 0);
        (s.x.XFreeFont)(s.dpy, fs);
    }
}
