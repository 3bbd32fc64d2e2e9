//! Panics never cross into C, and calls without a current context do nothing.

use gl::enums::*;
use gl::{Command, GlError};

use super::{take_errors, take_log, TestCtx};
use crate::current::with_current;
use crate::*;

#[test]
fn a_panic_records_out_of_memory_and_the_context_stays_usable() {
    let _c = TestCtx::new(2, 2);
    with_current((), |c| c.panic_next = true);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    assert_eq!(take_errors(), vec![GlError::OutOfMemory]);
    with_current((), |c| c.panic_next = true);
    assert_eq!(glIsEnabled(GL_DEPTH_TEST), 0);
    assert_eq!(take_errors(), vec![GlError::OutOfMemory]);
    glClearColor(0.0, 1.0, 0.0, 1.0);
    assert!(OSMesaGetCurrentContext() == _c.id);
    assert_eq!(
        take_log(),
        vec![
            Command::ClearColor {
                c: [1.0, 0.0, 0.0, 1.0]
            },
            Command::IsEnabled { cap: GL_DEPTH_TEST },
            Command::ClearColor {
                c: [0.0, 1.0, 0.0, 1.0]
            },
        ]
    );
    assert!(take_errors().is_empty());
}

#[test]
fn a_panic_inside_begin_end_discards_the_half_built_primitive() {
    let _c = TestCtx::new(2, 2);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0, 0.0);
    with_current((), |c| c.panic_next = true);
    glVertex2f(1.0, 0.0);
    assert_eq!(glGetError(), GL_OUT_OF_MEMORY);
    // Outside Begin/End again: End is an error, state commands work.
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn without_a_current_context_calls_do_nothing() {
    assert!(OSMesaGetCurrentContext().is_null());
    glClearColor(1.0, 0.0, 0.0, 1.0);
    assert_eq!(glGetError(), 0);
    assert!(glGetString(GL_VENDOR).is_null());
    assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY).is_null());
    // SAFETY: with no context nothing is dereferenced.
    unsafe {
        glColor3fv(std::ptr::null());
        glGetIntegerv(GL_VIEWPORT, std::ptr::null_mut());
    }
    assert_eq!(glRenderMode(GL_RENDER), 0);
}

#[test]
fn null_destinations_and_negative_counts_are_errors() {
    let _c = TestCtx::new(2, 2);
    let ids = [1u32, 2];
    // SAFETY: every pointer is null or valid for its count.
    unsafe {
        glGenTextures(2, std::ptr::null_mut());
        glDeleteTextures(-1, ids.as_ptr());
        glDeleteBuffers(2, std::ptr::null());
        glMultiDrawArrays(GL_POINTS, std::ptr::null(), std::ptr::null(), -1);
        glDrawElements(GL_POINTS, 1, GL_FLOAT, ids.as_ptr().cast());
        glDrawRangeElements(GL_POINTS, 5, 1, 1, GL_UNSIGNED_INT, ids.as_ptr().cast());
    }
    assert!(take_log().is_empty());
    // Negative sizes: the server sees the command without data (so its earlier checks report
    // first, as in Mesa: here no buffer is bound, GL_RGB is not compressed), then
    // GL_INVALID_VALUE is recorded unless an error already is.
    // SAFETY: nothing is read for negative sizes.
    unsafe {
        glBufferSubData(GL_ARRAY_BUFFER, 0, -4, ids.as_ptr().cast());
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, -1, ids.as_ptr().cast());
    }
    let log = take_log();
    assert!(matches!(&log[0], Command::BufferSubData { data, .. } if data.is_empty()));
    assert!(matches!(&log[1], Command::CompressedTexImage { data, .. } if data.is_empty()));
    use GlError::*;
    assert_eq!(
        take_errors(),
        vec![
            InvalidValue,
            InvalidValue,
            InvalidValue,
            InvalidValue,
            InvalidEnum,
            InvalidValue,
            InvalidValue,
            InvalidValue
        ]
    );
    // SAFETY: valid pointers.
    unsafe { glDeleteTextures(2, ids.as_ptr()) };
    assert_eq!(
        take_log(),
        vec![Command::DeleteTextures {
            textures: vec![1, 2]
        }]
    );
}

/// Every pointer-free entry point with hostile values (NaN, infinities, extreme integers,
/// bogus enums), five rounds: a panic in the server would show as GL_OUT_OF_MEMORY.
#[test]
fn hostile_arguments_never_make_the_server_panic() {
    let _c = TestCtx::new(8, 8);
    let no_panic = |what: &str| {
        let errs = take_errors();
        assert!(!errs.contains(&GlError::OutOfMemory), "{what} panicked");
    };
    for k in 0..5 {
        crate::generated::fuzz_calls::call_all(k, |name| no_panic(&format!("{name} {k}")));
    }
    // The same commands compiled into a display list (and executed), then replayed, and
    // inside Begin/End.
    glEndList();
    glEnd();
    glNewList(4242, GL_COMPILE_AND_EXECUTE);
    for k in 0..5 {
        crate::generated::fuzz_calls::call_all(k, |name| no_panic(&format!("{name} {k} in list")));
    }
    glEndList();
    glEnd();
    glCallList(4242);
    no_panic("glCallList of the hostile list");
    glBegin(GL_TRIANGLES);
    crate::generated::fuzz_calls::call_all(2, |name| no_panic(&format!("{name} in Begin/End")));
    glEnd();
    glFinish();
    no_panic("glFinish");
}
