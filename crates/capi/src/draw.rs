//! Vertex array draws (spec 2.8): glArrayElement, glDrawArrays, glDrawElements,
//! glDrawRangeElements, glMultiDrawArrays, glMultiDrawElements. Each enabled client-side array
//! (as `Context::client_arrays` lists them) is copied for the range of elements the draw uses:
//! [first, first+count) for DrawArrays, [min, max] of the indices for the element draws.
//! Arrays in buffer objects, and indices in an ELEMENT_ARRAY_BUFFER, are read by the server.
#![allow(non_snake_case)]

use std::ffi::c_void;

use gl::enums::*;
use gl::{ClientArrays, Command, GlError, Indices, Reply};

use crate::client_pointers::client_address;
use crate::convert::read_slice;
use crate::current::{with_current, CapiContext};
use crate::scratch::Scratch;

/// Copies elements [first, first+count) of every enabled client array.
///
/// # Safety
/// The application's arrays hold those elements.
unsafe fn copy_arrays(
    cx: &mut CapiContext,
    first: i32,
    count: i32,
) -> Result<ClientArrays, GlError> {
    let mut out = ClientArrays {
        first,
        count,
        ..ClientArrays::default()
    };
    if first < 0 || count <= 0 {
        return Ok(out);
    }
    let mut blocks = Vec::new();
    for a in cx.gl.client_arrays() {
        if cx.pointers.base(a.kind) == 0 {
            continue;
        }
        let addr = client_address(cx, a.kind, a.offset);
        let len = (count as usize - 1)
            .checked_mul(a.stride)
            .and_then(|x| x.checked_add(a.element_size))
            .ok_or(GlError::OutOfMemory)?;
        let start = (first as usize)
            .checked_mul(a.stride)
            .and_then(|x| x.checked_add(addr))
            .ok_or(GlError::OutOfMemory)?;
        // SAFETY: the array holds these elements (caller's contract).
        let src = unsafe { std::slice::from_raw_parts(start as *const u8, len) };
        blocks.push(a.block(cx.scratch_bytes.copy(src)?));
    }
    out.blocks = blocks.into();
    Ok(out)
}

/// Bytes per index of an index type (None: GL_INVALID_ENUM).
fn index_size(ty: u32) -> Option<usize> {
    match ty {
        GL_UNSIGNED_BYTE => Some(1),
        GL_UNSIGNED_SHORT => Some(2),
        GL_UNSIGNED_INT => Some(4),
        _ => None,
    }
}

/// Widens packed indices to u32, in one loop per index size.
fn decode_indices(
    pool: &mut Scratch<u32>,
    bytes: &[u8],
    size: usize,
) -> Result<gl::Shared<u32>, GlError> {
    pool.fill(bytes.len() / size, |out| match size {
        1 => out.iter_mut().zip(bytes).for_each(|(o, &b)| *o = b as u32),
        2 => out
            .iter_mut()
            .zip(bytes.chunks_exact(2))
            .for_each(|(o, c)| *o = u16::from_ne_bytes([c[0], c[1]]) as u32),
        _ => out
            .iter_mut()
            .zip(bytes.chunks_exact(4))
            .for_each(|(o, c)| *o = u32::from_ne_bytes([c[0], c[1], c[2], c[3]])),
    })
}

/// The client arrays for the elements the indices refer to.
///
/// # Safety
/// The application's arrays hold those elements.
unsafe fn arrays_for(cx: &mut CapiContext, idx: &[u32]) -> Result<ClientArrays, GlError> {
    if idx.is_empty() {
        return Ok(ClientArrays::default());
    }
    let (lo, hi) = idx
        .iter()
        .fold((u32::MAX, 0), |(lo, hi), &i| (lo.min(i), hi.max(i)));
    if hi > i32::MAX as u32 {
        return Err(GlError::OutOfMemory);
    }
    // SAFETY: caller's contract.
    unsafe { copy_arrays(cx, lo as i32, (hi - lo + 1) as i32) }
}

/// # Safety
/// `indices` is an offset into the bound ELEMENT_ARRAY_BUFFER or points to `count` indices.
unsafe fn draw_elements(
    cx: &mut CapiContext,
    mode: u32,
    count: i32,
    ty: u32,
    indices: *const c_void,
) {
    let Some(size) = index_size(ty) else {
        return cx.error(GlError::InvalidEnum);
    };
    let n = count.max(0) as usize;
    let result = if cx.get_int(GL_ELEMENT_ARRAY_BUFFER_BINDING) != 0 {
        let offset = indices as u64;
        let mut arrays = Ok(ClientArrays::default());
        if n > 0 && !cx.gl.client_arrays().is_empty() {
            let r = cx.gl.execute(Command::GetBufferSubData {
                target: GL_ELEMENT_ARRAY_BUFFER,
                offset: offset as i64,
                size: (n * size) as i64,
            });
            if let Reply::Bytes(b) = r {
                arrays = decode_indices(&mut cx.scratch_indices, &b, size).and_then(|idx| {
                    // SAFETY: caller's contract.
                    unsafe { arrays_for(cx, &idx) }
                });
            }
        }
        arrays.map(|a| (Indices::Buffer { ty, offset }, a))
    } else {
        if n > 0 && indices.is_null() {
            return cx.null_pointer();
        }
        let bytes: &[u8] = if n == 0 {
            &[]
        } else {
            // SAFETY: `count` indices of `size` bytes are readable at the non-null `indices`
            // (caller's contract); they are only read, during this call.
            unsafe { std::slice::from_raw_parts(indices as *const u8, n * size) }
        };
        decode_indices(&mut cx.scratch_indices, bytes, size).and_then(|idx| {
            // SAFETY: caller's contract.
            unsafe { arrays_for(cx, &idx) }.map(|a| (Indices::Client(idx), a))
        })
    };
    match result {
        Ok((indices, arrays)) => {
            cx.execute(Command::DrawElements {
                mode,
                count,
                indices,
                arrays,
            });
        }
        Err(e) => cx.error(e),
    }
}

/// Reads element `i` of the arrays given to gl*Pointer (their contract: they stay valid).
#[no_mangle]
pub extern "C" fn glArrayElement(i: i32) {
    with_current((), |cx| {
        // SAFETY: gl*Pointer's contract: the arrays hold the elements drawn.
        match unsafe { copy_arrays(cx, i, 1) } {
            Ok(arrays) => {
                cx.execute(Command::ArrayElement { i, arrays });
            }
            Err(e) => cx.error(e),
        }
    })
}

/// Reads elements [first, first+count) of the arrays given to gl*Pointer.
#[no_mangle]
pub extern "C" fn glDrawArrays(mode: u32, first: i32, count: i32) {
    with_current((), |cx| {
        // SAFETY: gl*Pointer's contract: the arrays hold the elements drawn.
        match unsafe { copy_arrays(cx, first, count) } {
            Ok(arrays) => {
                cx.execute(Command::DrawArrays {
                    mode,
                    first,
                    count,
                    arrays,
                });
            }
            Err(e) => cx.error(e),
        }
    })
}

/// # Safety
/// `indices` points to `count` indices (or is an offset into the ELEMENT_ARRAY_BUFFER), and
/// the enabled client arrays hold the elements they refer to.
#[no_mangle]
pub unsafe extern "C" fn glDrawElements(mode: u32, count: i32, ty: u32, indices: *const c_void) {
    // SAFETY: caller's contract.
    with_current((), |cx| unsafe {
        draw_elements(cx, mode, count, ty, indices)
    })
}

/// The range is checked (end < start is GL_INVALID_VALUE) but the copy uses the indices'
/// actual range, so indices outside [start, end] never read outside the arrays.
///
/// # Safety
/// As glDrawElements.
#[no_mangle]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: u32,
    start: u32,
    end: u32,
    count: i32,
    ty: u32,
    indices: *const c_void,
) {
    with_current((), |cx| {
        if end < start {
            return cx.error(GlError::InvalidValue);
        }
        // SAFETY: caller's contract.
        unsafe { draw_elements(cx, mode, count, ty, indices) }
    })
}

/// The `primcount` (count, value of `other`) pairs of a glMultiDraw* call, or None after
/// recording its error. A negative primcount, or a negative count anywhere, is
/// GL_INVALID_VALUE and nothing is drawn (the command is ignored as a whole, spec 2.5), not
/// just the ranges after it.
///
/// # Safety
/// `count` and `other` hold `primcount` values each.
unsafe fn multi_draw_ranges<T: Copy>(
    cx: &mut CapiContext,
    primcount: i32,
    count: *const i32,
    other: *const T,
) -> Option<Vec<(i32, T)>> {
    if primcount < 0 {
        cx.error(GlError::InvalidValue);
        return None;
    }
    let n = primcount as usize;
    // SAFETY: primcount values each (caller's contract).
    let (Some(counts), Some(others)) = (unsafe { (read_slice(count, n), read_slice(other, n)) })
    else {
        cx.null_pointer();
        return None;
    };
    if counts.iter().any(|&c| c < 0) {
        cx.error(GlError::InvalidValue);
        return None;
    }
    Some(counts.into_iter().zip(others).collect())
}

/// # Safety
/// `first` and `count` hold `primcount` values; the arrays hold every range.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArrays(
    mode: u32,
    first: *const i32,
    count: *const i32,
    primcount: i32,
) {
    with_current((), |cx| {
        // SAFETY: caller's contract.
        let Some(ranges) = (unsafe { multi_draw_ranges(cx, primcount, count, first) }) else {
            return;
        };
        for (c, f) in ranges {
            // SAFETY: caller's contract.
            match unsafe { copy_arrays(cx, f, c) } {
                Ok(arrays) => {
                    cx.execute(Command::DrawArrays {
                        mode,
                        first: f,
                        count: c,
                        arrays,
                    });
                }
                Err(e) => return cx.error(e),
            }
        }
    })
}

/// # Safety
/// `count` and `indices` hold `primcount` values; each index list as glDrawElements.
#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: u32,
    count: *const i32,
    ty: u32,
    indices: *const *const c_void,
    primcount: i32,
) {
    with_current((), |cx| {
        // SAFETY: caller's contract.
        let Some(ranges) = (unsafe { multi_draw_ranges(cx, primcount, count, indices) }) else {
            return;
        };
        for (c, i) in ranges {
            // SAFETY: caller's contract.
            unsafe { draw_elements(cx, mode, c, ty, i) };
        }
    })
}
