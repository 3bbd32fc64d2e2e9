//! The proc-address table: every GL 1.0-1.5 command of gl.xml, the extension aliases, and the
//! window-system functions are found; unknown names are not.

use std::ffi::CStr;

use gl::Command;

use super::{take_log, TestCtx};
use crate::generated::proc_table::PROCS;
use crate::*;

const CORE: &str = include_str!("../generated/core_names.txt");

#[test]
fn every_core_command_is_in_the_table() {
    let names: Vec<&str> = CORE.lines().collect();
    assert_eq!(names.len(), 452);
    for n in names {
        assert!(lookup_proc(n.as_bytes()).is_some(), "{n} missing");
    }
}

#[test]
fn table_is_sorted_and_has_the_aliases() {
    assert!(PROCS.windows(2).all(|w| w[0].0 < w[1].0));
    for n in [
        "glActiveTextureARB",
        "glMultiTexCoord2fARB",
        "glBindBufferARB",
        "glGenQueriesARB",
        "glPointParameterfEXT",
        "glSecondaryColor3fEXT",
        "glFogCoordfEXT",
        "glWindowPos2iARB",
        "glBlendFuncSeparateEXT",
        "glBlendEquationEXT",
        "glBlendColorEXT",
        "glDrawRangeElementsEXT",
        "glMultiDrawArraysEXT",
        "glTexImage3DEXT",
        "glGenTexturesEXT",
        "glBindTextureEXT",
        "glCompressedTexImage2DARB",
        "glLoadTransposeMatrixfARB",
        "glSampleCoverageARB",
        "glVertexPointerEXT",
        "glGetPointervEXT",
        "OSMesaCreateContextExt",
        "glXGetProcAddressARB",
    ] {
        assert!(lookup_proc(n.as_bytes()).is_some(), "{n} missing");
    }
    for n in ["glColorTable", "glUseProgram", "glFoo", "", "glvertex3f"] {
        assert!(lookup_proc(n.as_bytes()).is_none(), "{n} found");
    }
}

#[test]
fn addresses_are_the_functions_and_callable() {
    let p = lookup_proc(b"glClearColor").unwrap();
    assert_eq!(p as *const (), glClearColor as *const ());
    let name = c"glClearColor";
    // SAFETY: NUL-terminated names.
    let (x, o) = unsafe {
        (
            glXGetProcAddress(name.as_ptr() as *const u8),
            OSMesaGetProcAddress(CStr::as_ptr(name)),
        )
    };
    assert_eq!(x.map(|f| f as *const ()), Some(p as *const ()));
    assert_eq!(o.map(|f| f as *const ()), Some(p as *const ()));
    // SAFETY: null is rejected.
    assert!(unsafe { glXGetProcAddressARB(std::ptr::null()) }.is_none());
    let _c = TestCtx::new(2, 2);
    // SAFETY: glClearColor's real type.
    let f: extern "C" fn(f32, f32, f32, f32) = unsafe { std::mem::transmute(p) };
    f(0.5, 0.25, 0.0, 1.0);
    assert_eq!(
        take_log(),
        vec![Command::ClearColor {
            c: [0.5, 0.25, 0.0, 1.0]
        }]
    );
}
