//! Selection and feedback (spec 5.2, 5.3). The server fills its own copy of the buffer; the
//! C ABI remembers the application's buffers given to glSelectBuffer / glFeedbackBuffer and
//! writes the data there when glRenderMode leaves GL_SELECT / GL_FEEDBACK.
#![allow(non_snake_case)]

use gl::enums::*;
use gl::{Command, Reply};

use crate::convert::write_slice;
use crate::current::with_current;

/// glSelectBuffer/glFeedbackBuffer fail while in the mode they set up (GL_INVALID_OPERATION)
/// or for a negative size; the buffer is remembered only when the server will accept it.
fn accepts(render_mode: Option<i32>, mode: u32, size: i32) -> bool {
    size >= 0 && render_mode.is_some_and(|m| m as u32 != mode)
}

/// # Safety
/// `buffer` has room for `size` words and stays valid until glRenderMode leaves GL_SELECT.
#[no_mangle]
pub unsafe extern "C" fn glSelectBuffer(size: i32, buffer: *mut u32) {
    with_current((), |cx| {
        if size > 0 && buffer.is_null() {
            return cx.null_pointer();
        }
        if accepts(cx.query_int(GL_RENDER_MODE), GL_SELECT, size) {
            cx.select = Some((buffer as usize, size as usize));
        }
        cx.execute(Command::SelectBuffer { size });
    })
}

/// # Safety
/// `buffer` has room for `size` floats and stays valid until glRenderMode leaves GL_FEEDBACK.
#[no_mangle]
pub unsafe extern "C" fn glFeedbackBuffer(size: i32, ty: u32, buffer: *mut f32) {
    with_current((), |cx| {
        if size > 0 && buffer.is_null() {
            return cx.null_pointer();
        }
        if accepts(cx.query_int(GL_RENDER_MODE), GL_FEEDBACK, size) {
            cx.feedback = Some((buffer as usize, size as usize));
        }
        cx.execute(Command::FeedbackBuffer { size, kind: ty });
    })
}

#[no_mangle]
pub extern "C" fn glRenderMode(mode: u32) -> i32 {
    with_current(0, |cx| match cx.execute(Command::RenderMode { mode }) {
        Reply::Select { count, data } => {
            if let Some((p, size)) = cx.select {
                let n = data.len().min(size);
                // SAFETY: glSelectBuffer's contract: room for `size` words at p.
                unsafe { write_slice(p as *mut u32, &data[..n]) };
            }
            count
        }
        Reply::Feedback { count, data } => {
            if let Some((p, size)) = cx.feedback {
                let n = data.len().min(size);
                // SAFETY: glFeedbackBuffer's contract: room for `size` floats at p.
                unsafe { write_slice(p as *mut f32, &data[..n]) };
            }
            count
        }
        r => r.as_int(),
    })
}
