//! Drawables (GLX 1.4 sections 3.3.4-3.3.6, 3.4.2): GLXWindows, GLXPixmaps and
//! GLXPbuffers, glXQueryDrawable, glXSelectEvent; glXSwapBuffers (3.3.10), glXWaitGL /
//! glXWaitX (3.3.9) and glXUseXFont (3.3.11). The drawables are `glx::drawable`'s.

use std::ffi::{c_int, c_uint, c_ulong};

use ::glx::config::*;
use ::glx::context;
use ::glx::drawable::{self, DrawableError};
use ::glx::error::{request, GlxError};
use ::glx::visuals::{desc, visual_config};
use ::glx::xfont::{self, FontError};
use ::glx::xlib::xlib;
use x11_dl::xlib::{Display, XVisualInfo, XID};

use super::configs::config_of;
use super::contexts::binding_field;
use super::{contain, out, read_pairs, report, GLXDrawable, GLXFBConfig};
use crate::current::with_current;

/// The drawable format of a config handle, reporting GLXBadFBConfig for a bad one.
fn format_of(dpy: *mut Display, config: GLXFBConfig, minor: u8) -> Option<drawable::SurfaceFormat> {
    // SAFETY: the application's display, not null here, so open (GLX's contract).
    match unsafe { config_of(dpy, config) } {
        Some((c, visual)) => Some(context::surface_format(&c, visual)),
        None => {
            report(dpy, GlxError::GlxBadFbConfig, config as XID, minor);
            None
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateWindow(
    dpy: *mut Display,
    config: GLXFBConfig,
    win: c_ulong,
    _attribs: *const c_int,
) -> GLXDrawable {
    contain(0, || {
        if dpy.is_null() {
            return 0;
        }
        let minor = request::CREATE_WINDOW;
        let Some(format) = format_of(dpy, config, minor) else {
            return 0;
        };
        // SAFETY: the application's open display.
        match unsafe { drawable::create_window(dpy, win, format) } {
            Ok(id) => id,
            Err(e) => {
                drawable_error(dpy, e, win, minor);
                0
            }
        }
    })
}

/// glXDestroyWindow, glXDestroyPixmap, glXDestroyGLXPixmap, glXDestroyPbuffer.
fn destroy_drawable(dpy: *mut Display, d: GLXDrawable, error: GlxError, minor: u8) {
    contain((), || {
        // SAFETY: the application's open display.
        if !dpy.is_null() && !unsafe { drawable::destroy(dpy, d) } {
            report(dpy, error, d, minor);
        }
    })
}

/// glXDestroyWindow (section 3.3.4). A GLXWindow whose X window was destroyed first is gone
/// as well (a server-side GLX frees it with the window): it is forgotten, and the call is
/// GLXBadWindow, as for any id that is not a GLXWindow (piglit glx-window-life).
///
/// # Safety
/// `dpy` is null or an open display.
#[no_mangle]
pub unsafe extern "C" fn glXDestroyWindow(dpy: *mut Display, win: GLXDrawable) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        // SAFETY: the application's open display.
        let (gone, destroyed) = unsafe {
            (
                drawable::x_window_gone(dpy, win),
                drawable::destroy(dpy, win),
            )
        };
        if gone || !destroyed {
            report(dpy, GlxError::GlxBadWindow, win, request::DESTROY_WINDOW);
        }
    })
}

/// glXSwapBuffers (section 3.3.10): on the current context's draw drawable an implicit
/// glFlush first; any other drawable of the display is swapped as it is.
#[no_mangle]
pub extern "C" fn glXSwapBuffers(dpy: *mut Display, d: GLXDrawable) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        let current = binding_field(|b| b.draw_id as usize) as GLXDrawable;
        if current == d && d != 0 {
            with_current((), |c| c.swap());
        } else if let Some(s) = drawable::lookup(dpy, d) {
            // In remote mode a drawable with a server surface is swapped there.
            let remote = with_current(None, |c| {
                Some(crate::remote::glx::swap_other(c.remote.as_mut(), &s))
            })
            .unwrap_or_else(|| crate::remote::glx::swap_other(None, &s));
            if !remote {
                let _ = s.swap_buffers();
            }
        } else {
            report(dpy, GlxError::GlxBadDrawable, d, request::SWAP_BUFFERS);
        }
    })
}

/// glXWaitGL: GL rendering completes (and front-buffer rendering is shown) before later X
/// rendering.
#[no_mangle]
pub extern "C" fn glXWaitGL() {
    contain((), || {
        with_current((), |c| {
            c.gl.finish();
            c.present();
            if c.remote.is_some() {
                // The last swap's frame is shown before later X rendering (remote mode's
                // pipelined swaps).
                crate::remote::complete_swaps();
            }
        })
    })
}

/// glXWaitX: X rendering requested so far completes before later GL rendering.
#[no_mangle]
pub extern "C" fn glXWaitX() {
    contain((), || {
        let dpy = binding_field(|b| b.dpy) as *mut Display;
        if let (Some(x), false) = (xlib(), dpy.is_null()) {
            // SAFETY: the display the current context was made current on.
            unsafe { (x.XSync)(dpy, 0) };
        }
    })
}

/// The X error of a failed drawable creation.
fn drawable_error(dpy: *mut Display, e: DrawableError, resource: XID, minor: u8) {
    let e = match e {
        DrawableError::NoDisplay => return,
        DrawableError::BadWindow => GlxError::BadWindow,
        DrawableError::BadPixmap => GlxError::BadPixmap,
        DrawableError::BadMatch => GlxError::BadMatch,
        DrawableError::BadAlloc => GlxError::BadAlloc,
    };
    report(dpy, e, resource, minor);
}

fn create_pixmap(
    dpy: *mut Display,
    format: drawable::SurfaceFormat,
    pixmap: XID,
    minor: u8,
) -> GLXDrawable {
    // SAFETY: the application's open display.
    match unsafe { drawable::create_pixmap(dpy, pixmap, format) } {
        Ok(id) => id,
        Err(e) => {
            drawable_error(dpy, e, pixmap, minor);
            0
        }
    }
}

/// glXCreatePixmap (section 3.3.5). No attributes are defined, so `attribs` is not read.
#[no_mangle]
pub unsafe extern "C" fn glXCreatePixmap(
    dpy: *mut Display,
    config: GLXFBConfig,
    pixmap: c_ulong,
    _attribs: *const c_int,
) -> GLXDrawable {
    contain(0, || {
        if dpy.is_null() {
            return 0;
        }
        let minor = request::CREATE_PIXMAP;
        match format_of(dpy, config, minor) {
            Some(format) => create_pixmap(dpy, format, pixmap, minor),
            None => 0,
        }
    })
}

/// glXCreateGLXPixmap (section 3.4.2): glXCreatePixmap with the visual's config.
#[no_mangle]
pub unsafe extern "C" fn glXCreateGLXPixmap(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    pixmap: c_ulong,
) -> GLXDrawable {
    contain(0, || {
        if dpy.is_null() {
            return 0;
        }
        let minor = request::CREATE_GLX_PIXMAP;
        // SAFETY: null or a valid XVisualInfo (caller's contract).
        let Some(info) = (unsafe { vis.as_ref() }) else {
            report(dpy, GlxError::BadValue, 0, minor);
            return 0;
        };
        let Some(c) = visual_config(&desc(info)) else {
            report(dpy, GlxError::BadValue, info.visualid, minor);
            return 0;
        };
        let format = context::surface_format(&c, info.visual as usize);
        create_pixmap(dpy, format, pixmap, minor)
    })
}

#[no_mangle]
pub extern "C" fn glXDestroyPixmap(dpy: *mut Display, pixmap: GLXDrawable) {
    destroy_drawable(dpy, pixmap, GlxError::GlxBadPixmap, request::DESTROY_PIXMAP);
}

#[no_mangle]
pub extern "C" fn glXDestroyGLXPixmap(dpy: *mut Display, pixmap: GLXDrawable) {
    destroy_drawable(
        dpy,
        pixmap,
        GlxError::GlxBadPixmap,
        request::DESTROY_GLX_PIXMAP,
    );
}

/// glXCreatePbuffer (section 3.3.5): GLX_PBUFFER_WIDTH / HEIGHT (default 0),
/// GLX_PRESERVED_CONTENTS (default True), GLX_LARGEST_PBUFFER (default False); any other
/// attribute is BadValue.
#[no_mangle]
pub unsafe extern "C" fn glXCreatePbuffer(
    dpy: *mut Display,
    config: GLXFBConfig,
    attribs: *const c_int,
) -> GLXDrawable {
    contain(0, || {
        if dpy.is_null() {
            return 0;
        }
        let minor = request::CREATE_PBUFFER;
        let Some(format) = format_of(dpy, config, minor) else {
            return 0;
        };
        let (mut w, mut h, mut preserved, mut largest) = (0, 0, true, false);
        // SAFETY: None-terminated pairs (caller).
        for (a, v) in unsafe { read_pairs(attribs) } {
            match a {
                GLX_PBUFFER_WIDTH => w = v.max(0) as u32,
                GLX_PBUFFER_HEIGHT => h = v.max(0) as u32,
                GLX_PRESERVED_CONTENTS => preserved = v != 0,
                GLX_LARGEST_PBUFFER => largest = v != 0,
                _ => {
                    report(dpy, GlxError::BadValue, a as XID, minor);
                    return 0;
                }
            }
        }
        // SAFETY: the application's open display.
        match unsafe { drawable::create_pbuffer(dpy, format, w, h, preserved, largest) } {
            Ok(id) => id,
            Err(e) => {
                drawable_error(dpy, e, 0, minor);
                0
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glXDestroyPbuffer(dpy: *mut Display, pbuf: GLXDrawable) {
    destroy_drawable(dpy, pbuf, GlxError::GlxBadPbuffer, request::DESTROY_PBUFFER);
}

/// glXQueryDrawable (section 3.3.6): an attribute of table 3.5 of any GLX drawable (or of a
/// window made current with glXMakeCurrent). `value` is left alone for other attributes.
#[no_mangle]
pub unsafe extern "C" fn glXQueryDrawable(
    dpy: *mut Display,
    d: GLXDrawable,
    attribute: c_int,
    value: *mut c_uint,
) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        let Some(s) = drawable::lookup(dpy, d) else {
            report(
                dpy,
                GlxError::GlxBadDrawable,
                d,
                request::GET_DRAWABLE_ATTRIBUTES,
            );
            return;
        };
        if let Some(v) = s.query(attribute as u32) {
            // SAFETY: null or writable (caller).
            unsafe { out(value, v) };
        }
    })
}

/// glXSelectEvent (section 3.3.8): only GLX_PBUFFER_CLOBBER_MASK exists; softgl's pbuffers
/// are never clobbered, so no event is ever sent, but the mask is kept for
/// glXGetSelectedEvent.
#[no_mangle]
pub extern "C" fn glXSelectEvent(dpy: *mut Display, d: GLXDrawable, mask: c_ulong) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        match drawable::lookup(dpy, d) {
            Some(s) => s.select_event(mask as u32),
            None => report(
                dpy,
                GlxError::GlxBadDrawable,
                d,
                request::CHANGE_DRAWABLE_ATTRIBUTES,
            ),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetSelectedEvent(
    dpy: *mut Display,
    d: GLXDrawable,
    mask: *mut c_ulong,
) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        match drawable::lookup(dpy, d) {
            // SAFETY: null or writable (caller).
            Some(s) => unsafe { out(mask, s.selected_event() as c_ulong) },
            None => report(
                dpy,
                GlxError::GlxBadDrawable,
                d,
                request::GET_DRAWABLE_ATTRIBUTES,
            ),
        }
    })
}

/// glXUseXFont (section 3.3.11) on the current context, with the font of its display.
#[no_mangle]
pub extern "C" fn glXUseXFont(font: c_ulong, first: c_int, count: c_int, list_base: c_int) {
    contain((), || {
        let dpy = binding_field(|b| b.dpy) as *mut Display;
        if dpy.is_null() {
            return; // no current GLX context: nothing to make lists in
        }
        // SAFETY: the display the current context was made current on.
        let r = with_current(Ok(()), |c| unsafe {
            xfont::use_x_font(
                &mut |cmd| c.execute(cmd),
                dpy,
                font,
                first,
                count,
                list_base,
            )
        });
        match r {
            Ok(()) => {}
            Err(FontError::BadFont) => report(dpy, GlxError::BadFont, font, request::USE_X_FONT),
            Err(FontError::BadContextState) => {
                report(dpy, GlxError::GlxBadContextState, 0, request::USE_X_FONT)
            }
        }
    })
}
