//! The entry points with a NULL display and bad handles (failing returns, no crash), and the
//! name table of glXGetProcAddress.

use std::ptr::null_mut;

use ::glx::config::*;

use super::procs::GLX_PROCS;
use super::*;
use super::{GLXContext, GLXFBConfig};

#[test]
fn null_display_and_bad_handles_fail_without_crashing() {
    let d = null_mut();
    let mut n = 7;
    let mut v = 7;
    // SAFETY: every pointer is null or a local.
    unsafe {
        assert_eq!(glXQueryExtension(d, null_mut(), null_mut()), FALSE);
        assert_eq!(glXQueryVersion(d, &mut v, &mut v), FALSE);
        assert!(glXGetFBConfigs(d, 0, &mut n).is_null());
        assert_eq!(n, 0);
        assert!(glXChooseFBConfig(d, 0, std::ptr::null(), &mut n).is_null());
        assert!(glXChooseVisual(d, 0, null_mut()).is_null());
        assert_eq!(
            glXGetConfig(d, null_mut(), GLX_RGBA, &mut v),
            GLX_NO_EXTENSION
        );
        assert_eq!(
            glXGetFBConfigAttrib(d, 1 as GLXFBConfig, 1, &mut v),
            GLX_NO_EXTENSION
        );
        assert!(glXCreateContext(d, null_mut(), null_mut(), TRUE).is_null());
        assert!(glXCreateNewContext(d, 1 as GLXFBConfig, GLX_RGBA_TYPE, null_mut(), 1).is_null());
        assert!(
            glXCreateContextAttribsARB(d, null_mut(), null_mut(), 1, std::ptr::null()).is_null()
        );
        assert_eq!(glXMakeCurrent(d, 5, 9 as GLXContext), FALSE);
        assert_eq!(glXIsDirect(d, 9 as GLXContext), FALSE);
        assert_eq!(
            glXQueryContext(d, 9 as GLXContext, GLX_SCREEN, &mut v),
            GLX_NO_EXTENSION
        );
        assert!(glXQueryExtensionsString(d, 0).is_null());
        assert!(glXGetClientString(d, GLX_VENDOR).is_null());
        glXDestroyContext(d, 12345 as GLXContext);
        glXSwapBuffers(d, 5);
        assert!(glXGetCurrentContext().is_null());
        assert_eq!(glXGetCurrentDrawable(), 0);
        assert!(glXGetCurrentDisplay().is_null());
    }
    assert_eq!(v, 7);
}

#[test]
fn every_glx_function_is_found_by_name() {
    for (name, p) in GLX_PROCS {
        let c = std::ffi::CString::new(*name).unwrap();
        // SAFETY: a NUL-terminated name.
        let f = unsafe { crate::procaddr::glXGetProcAddressARB(c.as_ptr() as *const u8) };
        assert_eq!(f.map(|f| f as *const ()), Some(p.0), "{name}");
    }
    assert!(GLX_PROCS.len() >= 40);
}
