//! FBConfigs and visuals (GLX 1.4 sections 3.3.3, 3.4): glXGetFBConfigs,
//! glXChooseFBConfig, glXGetFBConfigAttrib, glXGetVisualFromFBConfig, glXChooseVisual,
//! glXGetConfig. The configs are made and matched by `glx::config`, from the visuals
//! `glx::visuals` reads; here the handles and lists cross the C ABI.

use std::ffi::c_int;
use std::ptr::null_mut;

use ::glx::config::*;
use ::glx::visuals::{desc, screen_descs, screen_ok, visual_config, visual_info_of};
use x11_dl::xlib::{Display, XVisualInfo};

use super::{contain, out, read_list, read_pairs, GLXFBConfig, SUCCESS};

/// GLXBadFBConfig (glxproto.h), what Mesa's glXGetFBConfigAttrib returns for a bad config.
const GLX_BAD_FBCONFIG: c_int = 9;

/// The FBConfig a handle names on `dpy` (the handle is the config's id, never dereferenced).
///
/// # Safety
/// `dpy` is an open display.
pub(super) unsafe fn config_of(
    dpy: *mut Display,
    handle: GLXFBConfig,
) -> Option<(FbConfig, usize)> {
    let id = c_int::try_from(handle as usize).ok()?;
    // SAFETY: `dpy` is open (caller).
    unsafe { ::glx::visuals::config_by_id(dpy, id) }
}

/// An XFree-able array of config handles.
fn config_array(configs: &[FbConfig], n: *mut c_int) -> *mut GLXFBConfig {
    if configs.is_empty() {
        // SAFETY: `n` is null or writable (caller's contract).
        unsafe { out(n, 0) };
        return null_mut();
    }
    // SAFETY: plain allocation; XFree frees with free().
    let p = unsafe { libc::malloc(configs.len() * std::mem::size_of::<GLXFBConfig>()) }
        as *mut GLXFBConfig;
    if p.is_null() {
        return null_mut();
    }
    for (i, c) in configs.iter().enumerate() {
        // SAFETY: `p` holds configs.len() pointers.
        unsafe { p.add(i).write(c.id() as usize as GLXFBConfig) };
    }
    // SAFETY: as above.
    unsafe { out(n, configs.len() as c_int) };
    p
}

#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigs(
    dpy: *mut Display,
    screen: c_int,
    n: *mut c_int,
) -> *mut GLXFBConfig {
    contain(null_mut(), || {
        // SAFETY: the application's display, not null here, so open (GLX's contract).
        if dpy.is_null() || !unsafe { screen_ok(dpy, screen) } {
            // SAFETY: null or writable (caller).
            unsafe { out(n, 0) };
            return null_mut();
        }
        // SAFETY: as above.
        let visuals = unsafe { screen_descs(dpy, screen) };
        config_array(&all_configs(&visuals), n)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXChooseFBConfig(
    dpy: *mut Display,
    screen: c_int,
    attribs: *const c_int,
    n: *mut c_int,
) -> *mut GLXFBConfig {
    contain(null_mut(), || {
        // SAFETY: None-terminated pairs (caller).
        let pairs = unsafe { read_pairs(attribs) };
        let request = Request::from_pairs(&pairs);
        // SAFETY: the application's display, not null here, so open (GLX's contract).
        if dpy.is_null() || !unsafe { screen_ok(dpy, screen) } || request.is_none() {
            // SAFETY: null or writable (caller).
            unsafe { out(n, 0) };
            return null_mut();
        }
        // SAFETY: as above.
        let visuals = unsafe { screen_descs(dpy, screen) };
        let chosen = request.expect("checked").choose(&all_configs(&visuals));
        config_array(&chosen, n)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigAttrib(
    dpy: *mut Display,
    config: GLXFBConfig,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    contain(GLX_BAD_FBCONFIG, || {
        if dpy.is_null() {
            return GLX_NO_EXTENSION;
        }
        // SAFETY: the application's display, not null here, so open (GLX's contract).
        let Some((c, _)) = (unsafe { config_of(dpy, config) }) else {
            return GLX_BAD_FBCONFIG;
        };
        match c.attrib(attribute).filter(|_| attribute != GLX_SCREEN) {
            Some(v) => {
                // SAFETY: null or writable (caller).
                unsafe { out(value, v) };
                SUCCESS
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetVisualFromFBConfig(
    dpy: *mut Display,
    config: GLXFBConfig,
) -> *mut XVisualInfo {
    contain(null_mut(), || {
        if dpy.is_null() {
            return null_mut();
        }
        // SAFETY: the application's display, not null here, so open (GLX's contract).
        match unsafe { config_of(dpy, config) } {
            // SAFETY: as above.
            Some((c, _)) => unsafe { visual_info_of(dpy, &c) },
            None => null_mut(),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXChooseVisual(
    dpy: *mut Display,
    screen: c_int,
    attribs: *mut c_int,
) -> *mut XVisualInfo {
    contain(null_mut(), || {
        // SAFETY: the application's display, not null here, so open (GLX's contract).
        if dpy.is_null() || !unsafe { screen_ok(dpy, screen) } {
            return null_mut();
        }
        // SAFETY: None-terminated (caller).
        let list = unsafe { read_list(attribs) };
        let Some(request) = Request::from_visual_list(&list) else {
            return null_mut();
        };
        // SAFETY: as above.
        let visuals = unsafe { screen_descs(dpy, screen) };
        match request.choose(&all_configs(&visuals)).first() {
            // SAFETY: as above.
            Some(c) => unsafe { visual_info_of(dpy, c) },
            None => null_mut(),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetConfig(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    contain(GLX_BAD_VISUAL, || {
        if dpy.is_null() {
            return GLX_NO_EXTENSION;
        }
        if vis.is_null() {
            return GLX_BAD_VISUAL;
        }
        // SAFETY: a valid XVisualInfo (caller's contract).
        let v = desc(unsafe { &*vis });
        let Some(c) = visual_config(&v) else {
            if attribute == GLX_USE_GL {
                // SAFETY: null or writable (caller).
                unsafe { out(value, 0) };
                return SUCCESS;
            }
            return GLX_BAD_VISUAL;
        };
        match c.visual_attrib(attribute) {
            Some(x) => {
                // SAFETY: null or writable (caller).
                unsafe { out(value, x) };
                SUCCESS
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    })
}
