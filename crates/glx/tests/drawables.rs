//! GLX drawables and presentation against a private Xvfb: known pixels written into a
//! drawable's framebuffer must come back from the X window / pixmap with XGetImage, through
//! both MIT-SHM and XPutImage; window resizes, pbuffer attributes, invalid ids (errors, never
//! a crash), destroyed windows and closed displays.

mod xvfb;

use gl::framebuffer::ColorBuffer;
use glx::drawable::{self, DrawableError, SurfaceFormat, *};
use glx::present::PutPath;
use x11_dl::xlib::{Display, XID};
use xvfb::XServer;

fn format(s: &XServer, double: bool) -> SurfaceFormat {
    // SAFETY: the display is open.
    let (visual, depth) = unsafe {
        let screen = (s.x.XDefaultScreen)(s.dpy);
        (
            (s.x.XDefaultVisual)(s.dpy, screen),
            (s.x.XDefaultDepth)(s.dpy, screen),
        )
    };
    SurfaceFormat {
        depth_bits: 24,
        stencil_bits: 8,
        accum_bits: 0,
        alpha_bits: 8,
        double_buffered: double,
        visual: visual as usize,
        x_depth: depth,
        buffer_size: 32,
        fbconfig_id: 42,
    }
}

fn window(s: &XServer, w: u32, h: u32) -> XID {
    // SAFETY: the display is open; the window is mapped and the map is processed (no window
    // manager on Xvfb) before returning, so XGetImage can read it.
    unsafe {
        let root = (s.x.XDefaultRootWindow)(s.dpy);
        let win = (s.x.XCreateSimpleWindow)(s.dpy, root, 0, 0, w, h, 0, 0, 0);
        (s.x.XMapWindow)(s.dpy, win);
        (s.x.XSync)(s.dpy, 0);
        win
    }
}

/// GL pixel (x, y) of the test pattern.
fn pattern(x: u32, y: u32, salt: u8) -> [u8; 4] {
    [(x * 3) as u8, (y * 5) as u8, (x ^ y) as u8 ^ salt, 255]
}

fn fill(d: &GlxDrawable, buffer: ColorBuffer, salt: u8) {
    let mut fb = d.fb.lock().unwrap();
    let (w, h) = (fb.width(), fb.height());
    let mut data = Vec::new();
    for y in 0..h {
        for x in 0..w {
            data.extend_from_slice(&pattern(x, y, salt));
        }
    }
    fb.write_rgba8(buffer, 0, 0, w, h, &data, w as usize * 4);
}

/// Reads the X drawable back and checks it holds the pattern, GL's bottom row at X's bottom.
fn assert_shows(s: &XServer, id: XID, w: u32, h: u32, salt: u8) {
    // SAFETY: open display, `id` a window or pixmap of at least w x h; the image is freed.
    unsafe {
        let img = (s.x.XGetImage)(s.dpy, id, 0, 0, w, h, !0, x11_dl::xlib::ZPixmap);
        assert!(!img.is_null(), "XGetImage failed");
        for xy in 0..h {
            for x in 0..w {
                let p = (s.x.XGetPixel)(img, x as i32, xy as i32) as u32;
                let [r, g, b, _] = pattern(x, h - 1 - xy, salt);
                let want = (r as u32) << 16 | (g as u32) << 8 | b as u32;
                assert_eq!(p & 0xff_ffff, want, "pixel ({x},{xy}) from the top");
            }
        }
        (s.x.XDestroyImage)(img);
    }
}

#[test]
fn window_presents_through_shm_and_put_image() {
    let Some(s) = XServer::start() else { return };
    let (w, h) = (150, 70);
    for shm in [true, false] {
        let win = window(&s, w, h);
        // SAFETY: open display.
        let id = unsafe { drawable::create_window(s.dpy, win, format(&s, false)) }.unwrap();
        assert_ne!(id, win, "a GLXWindow gets its own XID");
        let d = drawable::lookup(s.dpy, id).unwrap();
        if !shm {
            d.disable_shm();
        }
        fill(&d, ColorBuffer::Front, shm as u8);
        d.present_front().unwrap();
        let want = if shm { PutPath::Shm } else { PutPath::PutImage };
        assert_eq!(d.put_path(), Some(want));
        assert_shows(&s, win, w, h, shm as u8);
        // A second frame through the same image.
        fill(&d, ColorBuffer::Front, 7);
        d.present_front().unwrap();
        assert_shows(&s, win, w, h, 7);
        // SAFETY: open display.
        assert!(unsafe { drawable::destroy(s.dpy, id) });
        assert!(drawable::lookup(s.dpy, id).is_none());
        // SAFETY: open display.
        assert!(!unsafe { drawable::destroy(s.dpy, id) });
    }
}

#[test]
fn swap_presents_the_back_buffer_and_resize_follows_the_window() {
    let Some(s) = XServer::start() else { return };
    let win = window(&s, 64, 64);
    // SAFETY: open display.
    let d = unsafe { drawable::implicit_window(s.dpy, win, format(&s, true)) }.unwrap();
    // SAFETY: open display.
    let again = unsafe { drawable::implicit_window(s.dpy, win, format(&s, true)) }.unwrap();
    assert!(
        std::sync::Arc::ptr_eq(&d, &again),
        "implicit drawables are reused"
    );
    fill(&d, ColorBuffer::Front, 1);
    fill(&d, ColorBuffer::Back, 2);
    d.swap_buffers().unwrap();
    assert_shows(&s, win, 64, 64, 2);
    // Front now holds the back buffer's contents.
    let mut px = [0u8; 4];
    d.fb.lock()
        .unwrap()
        .read_rgba8(ColorBuffer::Front, 5, 9, 1, 1, &mut px, 4);
    assert_eq!(px, pattern(5, 9, 2));

    assert!(!d.sync_size());
    // SAFETY: open display.
    unsafe {
        (s.x.XResizeWindow)(s.dpy, win, 200, 90);
        (s.x.XSync)(s.dpy, 0);
    }
    assert!(d.sync_size());
    assert_eq!(
        (d.query(GLX_WIDTH), d.query(GLX_HEIGHT)),
        (Some(200), Some(90))
    );
    assert!(!d.sync_size());
    fill(&d, ColorBuffer::Back, 3);
    d.swap_buffers().unwrap();
    assert_shows(&s, win, 200, 90, 3);
}

#[test]
fn single_buffered_swap_changes_nothing() {
    let Some(s) = XServer::start() else { return };
    let win = window(&s, 40, 30);
    // SAFETY: open display.
    let id = unsafe { drawable::create_window(s.dpy, win, format(&s, false)) }.unwrap();
    let d = drawable::lookup(s.dpy, id).unwrap();
    fill(&d, ColorBuffer::Front, 4);
    d.present_front().unwrap();
    fill(&d, ColorBuffer::Front, 5);
    d.swap_buffers().unwrap();
    assert_shows(&s, win, 40, 30, 4);
}

#[test]
fn pixmap_rendering_lands_in_the_x_pixmap() {
    let Some(s) = XServer::start() else { return };
    let fmt = format(&s, true);
    // SAFETY: open display; the pixmap has the visual's depth.
    let pixmap = unsafe {
        let root = (s.x.XDefaultRootWindow)(s.dpy);
        (s.x.XCreatePixmap)(s.dpy, root, 33, 65, fmt.x_depth as u32)
    };
    // SAFETY: open display.
    let id = unsafe { drawable::create_pixmap(s.dpy, pixmap, fmt) }.unwrap();
    let d = drawable::lookup(s.dpy, id).unwrap();
    assert!(!d.format.double_buffered, "pixmaps are single-buffered");
    assert_eq!(
        (d.query(GLX_WIDTH), d.query(GLX_HEIGHT)),
        (Some(33), Some(65))
    );
    fill(&d, ColorBuffer::Front, 9);
    d.present_front().unwrap();
    assert_shows(&s, pixmap, 33, 65, 9);
    // A second GLXPixmap of the same X pixmap is allowed (piglit glx-pixmap-multi) and has a
    // framebuffer of its own that presents into the same pixmap.
    // SAFETY: open display.
    let second = unsafe { drawable::create_pixmap(s.dpy, pixmap, fmt) }.unwrap();
    assert_ne!(second, id);
    let d2 = drawable::lookup(s.dpy, second).unwrap();
    assert!(!std::sync::Arc::ptr_eq(&d, &d2));
    fill(&d2, ColorBuffer::Front, 3);
    d2.present_front().unwrap();
    assert_shows(&s, pixmap, 33, 65, 3);
}

#[test]
fn pixmap_of_the_configs_buffer_size_gets_alpha() {
    let Some(s) = XServer::start() else { return };
    // A config with destination alpha on the depth-24 visual: GLX_BUFFER_SIZE 32, and the
    // application makes its pixmap that deep (piglit glx-visuals-depth -pixmap).
    let fmt = format(&s, false);
    assert_eq!((fmt.x_depth, fmt.buffer_size), (24, 32));
    // SAFETY: open display.
    let pixmap = unsafe {
        let root = (s.x.XDefaultRootWindow)(s.dpy);
        (s.x.XCreatePixmap)(s.dpy, root, 20, 10, 32)
    };
    // SAFETY: open display.
    let id = unsafe { drawable::create_pixmap(s.dpy, pixmap, fmt) }.unwrap();
    let d = drawable::lookup(s.dpy, id).unwrap();
    assert_eq!(d.format.x_depth, 32);
    fill(&d, ColorBuffer::Front, 6);
    d.present_front().unwrap();
    assert_shows(&s, pixmap, 20, 10, 6);
    // SAFETY: the pixel's top byte is the alpha plane of the depth-32 pixmap; freed below.
    unsafe {
        let img = (s.x.XGetImage)(s.dpy, pixmap, 0, 0, 1, 1, !0, x11_dl::xlib::ZPixmap);
        assert!(!img.is_null());
        assert_eq!((s.x.XGetPixel)(img, 0, 0) as u32 >> 24, 255, "opaque alpha");
        (s.x.XDestroyImage)(img);
    }
    // A depth that is neither the visual's nor the buffer size is BadMatch.
    // SAFETY: open display.
    unsafe {
        let root = (s.x.XDefaultRootWindow)(s.dpy);
        let p16 = (s.x.XCreatePixmap)(s.dpy, root, 4, 4, 16);
        assert_eq!(
            drawable::create_pixmap(s.dpy, p16, fmt),
            Err(DrawableError::BadMatch)
        );
    }
}

#[test]
fn invalid_ids_and_mismatches_are_errors() {
    let Some(s) = XServer::start() else { return };
    let fmt = format(&s, false);
    let win = window(&s, 10, 10);
    // SAFETY: open display; depth-1 pixmap for the depth mismatch.
    let (pixmap, bitmap) = unsafe {
        let root = (s.x.XDefaultRootWindow)(s.dpy);
        (
            (s.x.XCreatePixmap)(s.dpy, root, 8, 8, fmt.x_depth as u32),
            (s.x.XCreatePixmap)(s.dpy, root, 8, 8, 1),
        )
    };
    // SAFETY (all below): open display, or null (which is checked).
    unsafe {
        let bogus = 0x7fff_0123;
        assert_eq!(
            drawable::create_window(s.dpy, bogus, fmt),
            Err(DrawableError::BadWindow)
        );
        assert_eq!(
            drawable::create_window(s.dpy, 0, fmt),
            Err(DrawableError::BadWindow)
        );
        assert_eq!(
            drawable::create_window(s.dpy, pixmap, fmt),
            Err(DrawableError::BadWindow)
        );
        assert_eq!(
            drawable::create_pixmap(s.dpy, win, fmt),
            Err(DrawableError::BadPixmap)
        );
        assert_eq!(
            drawable::create_pixmap(s.dpy, bogus, fmt),
            Err(DrawableError::BadPixmap)
        );
        assert_eq!(
            drawable::create_pixmap(s.dpy, bitmap, fmt),
            Err(DrawableError::BadMatch)
        );
        let no_visual = SurfaceFormat { visual: 0, ..fmt };
        assert_eq!(
            drawable::create_window(s.dpy, win, no_visual),
            Err(DrawableError::BadMatch)
        );
        assert_eq!(
            drawable::implicit_window(s.dpy, bogus, fmt).unwrap_err(),
            DrawableError::BadWindow
        );
        let null: *mut Display = std::ptr::null_mut();
        assert_eq!(
            drawable::create_window(null, win, fmt),
            Err(DrawableError::NoDisplay)
        );
        assert!(drawable::lookup(s.dpy, bogus).is_none());
        let id = drawable::create_window(s.dpy, win, fmt).unwrap();
        assert_eq!(
            drawable::create_window(s.dpy, win, fmt),
            Err(DrawableError::BadAlloc)
        );
        // GLX 1.2 make-current on the same window uses the GLXWindow's framebuffer.
        let implicit = drawable::implicit_window(s.dpy, win, fmt).unwrap();
        assert!(std::sync::Arc::ptr_eq(
            &implicit,
            &drawable::lookup(s.dpy, id).unwrap()
        ));
        // The X display still works: no error reached the default handler (which exits).
        (s.x.XSync)(s.dpy, 0);
    }
}

#[test]
fn destroyed_window_gives_bad_drawable_not_a_crash() {
    let Some(s) = XServer::start() else { return };
    let win = window(&s, 20, 20);
    // SAFETY: open display.
    let id = unsafe { drawable::create_window(s.dpy, win, format(&s, true)) }.unwrap();
    let d = drawable::lookup(s.dpy, id).unwrap();
    d.present_front().unwrap();
    // SAFETY: open display.
    unsafe {
        (s.x.XDestroyWindow)(s.dpy, win);
        (s.x.XSync)(s.dpy, 0);
    }
    assert_eq!(d.present_front(), Err(glx::xlib::BAD_DRAWABLE));
    assert!(!d.sync_size());
    d.swap_buffers().unwrap_err();
}

#[test]
fn pbuffer_attributes() {
    let Some(s) = XServer::start() else { return };
    let fmt = SurfaceFormat {
        visual: 0,
        ..format(&s, true)
    };
    // SAFETY (all below): open display.
    unsafe {
        let id = drawable::create_pbuffer(s.dpy, fmt, 300, 200, true, false).unwrap();
        let d = drawable::lookup(s.dpy, id).unwrap();
        assert_eq!(d.query(GLX_WIDTH), Some(300));
        assert_eq!(d.query(GLX_HEIGHT), Some(200));
        assert_eq!(d.query(GLX_PRESERVED_CONTENTS), Some(1));
        assert_eq!(d.query(GLX_LARGEST_PBUFFER), Some(0));
        assert_eq!(d.query(GLX_FBCONFIG_ID), Some(42));
        assert_eq!(d.query(GLX_EVENT_MASK), Some(0));
        d.select_event(GLX_PBUFFER_CLOBBER_MASK);
        assert_eq!(d.query(GLX_EVENT_MASK), Some(GLX_PBUFFER_CLOBBER_MASK));
        assert_eq!(d.query(0x1234), None);
        assert!(!d.sync_size());
        d.present_front().unwrap();
        d.swap_buffers().unwrap();

        let big = drawable::create_pbuffer(s.dpy, fmt, 5000, 10, false, true).unwrap();
        let b = drawable::lookup(s.dpy, big).unwrap();
        assert_eq!(b.query(GLX_WIDTH), Some(MAX_PBUFFER_SIZE));
        assert_eq!(b.query(GLX_LARGEST_PBUFFER), Some(1));
        assert_eq!(b.query(GLX_PRESERVED_CONTENTS), Some(0));
        assert_eq!(
            drawable::create_pbuffer(s.dpy, fmt, 5000, 10, false, false),
            Err(DrawableError::BadAlloc)
        );
        assert!(drawable::destroy(s.dpy, id));
        assert!(drawable::lookup(s.dpy, id).is_none());
        assert!(drawable::lookup(s.dpy, big).is_some());
    }
}

#[test]
fn closing_the_display_forgets_its_drawables() {
    let Some(mut s) = XServer::start() else {
        return;
    };
    let win = window(&s, 16, 16);
    let dpy = s.dpy;
    // SAFETY: open display.
    let id = unsafe { drawable::create_window(dpy, win, format(&s, false)) }.unwrap();
    let d = drawable::lookup(dpy, id).unwrap();
    d.present_front().unwrap();
    s.close();
    assert!(drawable::lookup(dpy, id).is_none());
    assert!(!d.is_live());
    // Nothing is sent to the closed display.
    assert!(d.present_front().is_err());
    assert!(!d.sync_size());
}
