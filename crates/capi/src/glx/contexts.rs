//! Contexts (GLX 1.4 sections 3.3.7, 3.3.8, 3.4; GLX_ARB_create_context): creation,
//! destruction, make-current, the current context and drawables, glXCopyContext,
//! glXQueryContext. What happens to the context registry is `registry`'s; what GLX knows
//! of a context is `glx::context`'s.

use std::ffi::{c_int, c_ulong};
use std::ptr::null_mut;

use ::glx::binding::Binding;
use ::glx::config::*;
use ::glx::context::{self, CopyError, MakeCurrentError};
use ::glx::context_attribs::{check_attribs, AttribsError};
use ::glx::error::{request, GlxError};
use ::glx::visuals::{desc, visual_config};
use x11_dl::xlib::{Display, XVisualInfo, XID};

use super::configs::config_of;
use super::{
    contain, ctx_id, out, read_pairs, registry, report, Bool, GLXContext, GLXDrawable, GLXFBConfig,
    FALSE, SUCCESS, TRUE,
};
use crate::current::with_current;

/// Creates a context for `c` (None: a bad config, reported as `bad_config`) for request
/// `minor`.
fn create_context(
    dpy: *mut Display,
    c: Option<(FbConfig, usize)>,
    bad_config: GlxError,
    render_type: c_int,
    share: GLXContext,
    minor: u8,
) -> GLXContext {
    if dpy.is_null() {
        return null_mut();
    }
    let Some((config, visual)) = c else {
        report(dpy, bad_config, 0, minor);
        return null_mut();
    };
    if render_type != GLX_RGBA_TYPE {
        // Colour-index contexts do not exist in softgl (no config has GLX_COLOR_INDEX_BIT).
        let e = if render_type == GLX_COLOR_INDEX_TYPE {
            GlxError::BadMatch
        } else {
            GlxError::BadValue
        };
        report(dpy, e, render_type as XID, minor);
        return null_mut();
    }
    match registry::create(dpy as usize, config, visual, render_type, ctx_id(share)) {
        Ok(id) => id as GLXContext,
        Err(registry::CreateError::BadShare) => {
            report(dpy, GlxError::GlxBadContext, share as XID, minor);
            null_mut()
        }
        Err(registry::CreateError::Unreachable) => null_mut(),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateContext(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    share: GLXContext,
    _direct: Bool,
) -> GLXContext {
    contain(null_mut(), || {
        if dpy.is_null() || vis.is_null() {
            return null_mut();
        }
        // SAFETY: a valid XVisualInfo (caller's contract).
        let info = unsafe { *vis };
        let c = visual_config(&desc(&info)).map(|c| (c, info.visual as usize));
        create_context(
            dpy,
            c,
            GlxError::BadValue,
            GLX_RGBA_TYPE,
            share,
            request::CREATE_CONTEXT,
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateNewContext(
    dpy: *mut Display,
    config: GLXFBConfig,
    render_type: c_int,
    share: GLXContext,
    _direct: Bool,
) -> GLXContext {
    contain(null_mut(), || {
        if dpy.is_null() {
            return null_mut();
        }
        create_context(
            dpy,
            // SAFETY: the application's display, not null here, so open (GLX's contract).
            unsafe { config_of(dpy, config) },
            GlxError::GlxBadFbConfig,
            render_type,
            share,
            request::CREATE_NEW_CONTEXT,
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateContextAttribsARB(
    dpy: *mut Display,
    config: GLXFBConfig,
    share: GLXContext,
    _direct: Bool,
    attribs: *const c_int,
) -> GLXContext {
    contain(null_mut(), || {
        if dpy.is_null() {
            return null_mut();
        }
        // SAFETY: None-terminated pairs (caller).
        let pairs = unsafe { read_pairs(attribs) };
        let minor = request::CREATE_CONTEXT_ATTRIBS_ARB;
        match check_attribs(&pairs) {
            Ok(rt) => create_context(
                dpy,
                // SAFETY: the application's display, not null here, so open (GLX's contract).
                unsafe { config_of(dpy, config) },
                GlxError::GlxBadFbConfig,
                rt,
                share,
                minor,
            ),
            Err(e) => {
                let e = match e {
                    AttribsError::BadValue => GlxError::BadValue,
                    AttribsError::BadMatch => GlxError::BadMatch,
                    AttribsError::BadProfile => GlxError::GlxBadProfileArb,
                };
                report(dpy, e, 0, minor);
                null_mut()
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glXDestroyContext(dpy: *mut Display, ctx: GLXContext) {
    contain((), || {
        if !dpy.is_null() && !registry::destroy(ctx_id(ctx)) {
            report(
                dpy,
                GlxError::GlxBadContext,
                ctx as XID,
                request::DESTROY_CONTEXT,
            );
        }
    })
}

fn make_current(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
    minor: u8,
) -> Bool {
    contain(FALSE, || {
        if dpy.is_null() {
            return FALSE;
        }
        // SAFETY: the application's display, not null here, so open (GLX's contract).
        match unsafe { registry::make_current(dpy, draw, read, ctx_id(ctx)) } {
            Ok(()) => TRUE,
            Err(e) => {
                let (e, resource) = match e {
                    MakeCurrentError::BadContext => (GlxError::GlxBadContext, ctx as XID),
                    MakeCurrentError::BadDrawable(d) => (GlxError::GlxBadDrawable, d),
                    MakeCurrentError::BadMatch => (GlxError::BadMatch, draw),
                    MakeCurrentError::BadAccess => (GlxError::BadAccess, ctx as XID),
                    MakeCurrentError::ThreadEnding => return FALSE,
                };
                report(dpy, e, resource, minor);
                FALSE
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glXMakeCurrent(
    dpy: *mut Display,
    drawable: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    make_current(dpy, drawable, drawable, ctx, request::MAKE_CURRENT)
}

#[no_mangle]
pub extern "C" fn glXMakeContextCurrent(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    make_current(dpy, draw, read, ctx, request::MAKE_CONTEXT_CURRENT)
}

/// GLX_SGI_make_current_read.
#[no_mangle]
pub extern "C" fn glXMakeCurrentReadSGI(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    make_current(dpy, draw, read, ctx, request::MAKE_CONTEXT_CURRENT)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentContext() -> GLXContext {
    contain(null_mut(), || {
        registry::current_glx().map_or(null_mut(), |id| id as GLXContext)
    })
}

/// A field of the current context's binding (0 without a current GLX context).
pub(super) fn binding_field(f: fn(&Binding) -> usize) -> usize {
    if registry::current_glx().is_none() {
        return 0;
    }
    contain(0, || {
        with_current(0, |c| c.surface_as::<Binding>().map_or(0, f))
    })
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDrawable() -> GLXDrawable {
    binding_field(|b| b.draw_id as usize) as GLXDrawable
}

#[no_mangle]
pub extern "C" fn glXGetCurrentReadDrawable() -> GLXDrawable {
    binding_field(|b| b.read_id as usize) as GLXDrawable
}

/// GLX_SGI_make_current_read.
#[no_mangle]
pub extern "C" fn glXGetCurrentReadDrawableSGI() -> GLXDrawable {
    glXGetCurrentReadDrawable()
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDisplay() -> *mut Display {
    binding_field(|b| b.dpy) as *mut Display
}

#[no_mangle]
pub extern "C" fn glXIsDirect(dpy: *mut Display, ctx: GLXContext) -> Bool {
    contain(FALSE, || {
        if dpy.is_null() {
            return FALSE;
        }
        if context::info(ctx_id(ctx)).is_none() {
            report(dpy, GlxError::GlxBadContext, ctx as XID, request::IS_DIRECT);
            return FALSE;
        }
        TRUE
    })
}

/// glXCopyContext (section 3.3.7), see `registry::copy`.
#[no_mangle]
pub extern "C" fn glXCopyContext(
    dpy: *mut Display,
    src: GLXContext,
    dst: GLXContext,
    mask: c_ulong,
) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        let minor = request::COPY_CONTEXT;
        match registry::copy(ctx_id(src), ctx_id(dst), mask as u32) {
            Ok(()) => {}
            Err(CopyError::BadContext(id)) => {
                report(dpy, GlxError::GlxBadContext, id as XID, minor)
            }
            Err(CopyError::BadAccess) => report(dpy, GlxError::BadAccess, dst as XID, minor),
            Err(CopyError::BadMatch) => report(dpy, GlxError::BadMatch, dst as XID, minor),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryContext(
    dpy: *mut Display,
    ctx: GLXContext,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    contain(GLX_BAD_CONTEXT, || {
        if dpy.is_null() {
            return GLX_NO_EXTENSION;
        }
        let Some(i) = context::info(ctx_id(ctx)) else {
            return GLX_BAD_CONTEXT;
        };
        let v = match attribute {
            GLX_FBCONFIG_ID => i.config.id(),
            GLX_RENDER_TYPE => i.render_type,
            GLX_SCREEN => i.config.visual.screen,
            _ => return GLX_BAD_ATTRIBUTE,
        };
        // SAFETY: null or writable (caller).
        unsafe { out(value, v) };
        SUCCESS
    })
}
