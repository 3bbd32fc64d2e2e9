//! Evaluator maps (spec 5.1): glMap1/glMap2 copy `order` control points of k values each out
//! of client memory, `stride` values apart, into a packed array for the server. k depends on
//! the target (table 5.1). A stride smaller than k is GL_INVALID_VALUE, checked here since the
//! server only sees packed points; other errors are the server's. Map2's packed points are
//! row-major as glGetMap(GL_COEFF) returns them: point (i, j) (u index i, v index j) starts at
//! `(j * uorder + i) * k`.
#![allow(non_snake_case, clippy::too_many_arguments)]

use gl::enums::*;
use gl::{Command, GlError};

use crate::current::{with_current, CapiContext};

/// Values per control point of a map target (0: not a target).
pub fn map_components(target: u32) -> usize {
    match target {
        GL_MAP1_INDEX | GL_MAP2_INDEX | GL_MAP1_TEXTURE_COORD_1 | GL_MAP2_TEXTURE_COORD_1 => 1,
        GL_MAP1_TEXTURE_COORD_2 | GL_MAP2_TEXTURE_COORD_2 => 2,
        GL_MAP1_VERTEX_3
        | GL_MAP2_VERTEX_3
        | GL_MAP1_NORMAL
        | GL_MAP2_NORMAL
        | GL_MAP1_TEXTURE_COORD_3
        | GL_MAP2_TEXTURE_COORD_3 => 3,
        GL_MAP1_VERTEX_4
        | GL_MAP2_VERTEX_4
        | GL_MAP1_COLOR_4
        | GL_MAP2_COLOR_4
        | GL_MAP1_TEXTURE_COORD_4
        | GL_MAP2_TEXTURE_COORD_4 => 4,
        _ => 0,
    }
}

/// Orders above this are rejected by every implementation (GL_MAX_EVAL_ORDER is at least 8;
/// Mesa's is 30): such maps are passed on without copying for the server to reject.
const ORDER_LIMIT: i32 = 1024;

/// Copies a grid of control points: `vorder` rows of `uorder` points (`ustride`/`vstride`
/// values apart), each of `k` values. Map1 passes no v dimension (one row); for Map2 a
/// `vstride` below k is an error even when `vorder` is 1 (spec 5.1, as Mesa).
///
/// # Safety
/// `points` addresses every value the strides and orders reach.
unsafe fn gather<T: Copy + Into<f64>>(
    cx: &mut CapiContext,
    points: *const T,
    k: usize,
    (ustride, uorder): (i32, i32),
    v: Option<(i32, i32)>,
) -> Option<Vec<f64>> {
    let (vstride, vorder) = v.unwrap_or((0, 1));
    if k == 0 || !(1..=ORDER_LIMIT).contains(&uorder) || !(1..=ORDER_LIMIT).contains(&vorder) {
        return Some(Vec::new());
    }
    let below_k = |stride: i32| i64::from(stride) < k as i64;
    if below_k(ustride) || (v.is_some() && below_k(vstride)) {
        cx.error(GlError::InvalidValue);
        return None;
    }
    if points.is_null() {
        cx.null_pointer();
        return None;
    }
    let mut out = Vec::with_capacity(k * (uorder * vorder) as usize);
    for j in 0..vorder as usize {
        for i in 0..uorder as usize {
            let base = j * vstride as usize + i * ustride as usize;
            for c in 0..k {
                // SAFETY: the application's array covers every point (caller's contract).
                out.push(unsafe { points.add(base + c).read_unaligned() }.into());
            }
        }
    }
    Some(out)
}

/// glMap1: the control points copied and widened to f64.
///
/// # Safety
/// `points` holds `order` points `stride` values apart.
unsafe fn map1<T: Copy + Into<f64>>(
    target: u32,
    (u1, u2): (f64, f64),
    (stride, order): (i32, i32),
    points: *const T,
) {
    with_current((), |cx| {
        let k = map_components(target);
        // SAFETY: caller's contract.
        let Some(points) = (unsafe { gather(cx, points, k, (stride, order), None) }) else {
            return;
        };
        cx.execute(Command::Map1 {
            target,
            u1,
            u2,
            order,
            points: points.into(),
        });
    })
}

/// glMap2: the control points copied and widened to f64.
///
/// # Safety
/// `points` holds `uorder` x `vorder` points at the given strides.
unsafe fn map2<T: Copy + Into<f64>>(
    target: u32,
    (u1, u2, ustride, uorder): (f64, f64, i32, i32),
    (v1, v2, vstride, vorder): (f64, f64, i32, i32),
    points: *const T,
) {
    with_current((), |cx| {
        let k = map_components(target);
        let (u, v) = ((ustride, uorder), Some((vstride, vorder)));
        // SAFETY: caller's contract.
        let Some(points) = (unsafe { gather(cx, points, k, u, v) }) else {
            return;
        };
        cx.execute(Command::Map2 {
            target,
            u1,
            u2,
            uorder,
            v1,
            v2,
            vorder,
            points: points.into(),
        });
    })
}

/// # Safety
/// `points` holds `order` points `stride` values apart.
#[no_mangle]
pub unsafe extern "C" fn glMap1d(
    target: u32,
    u1: f64,
    u2: f64,
    stride: i32,
    order: i32,
    points: *const f64,
) {
    // SAFETY: caller's contract.
    unsafe { map1(target, (u1, u2), (stride, order), points) }
}

/// # Safety
/// `points` holds `order` points `stride` values apart.
#[no_mangle]
pub unsafe extern "C" fn glMap1f(
    target: u32,
    u1: f32,
    u2: f32,
    stride: i32,
    order: i32,
    points: *const f32,
) {
    let u = (f64::from(u1), f64::from(u2));
    // SAFETY: caller's contract.
    unsafe { map1(target, u, (stride, order), points) }
}

/// # Safety
/// `points` holds `uorder` x `vorder` points at the given strides.
#[no_mangle]
pub unsafe extern "C" fn glMap2d(
    target: u32,
    u1: f64,
    u2: f64,
    ustride: i32,
    uorder: i32,
    v1: f64,
    v2: f64,
    vstride: i32,
    vorder: i32,
    points: *const f64,
) {
    let (u, v) = ((u1, u2, ustride, uorder), (v1, v2, vstride, vorder));
    // SAFETY: caller's contract.
    unsafe { map2(target, u, v, points) }
}

/// # Safety
/// `points` holds `uorder` x `vorder` points at the given strides.
#[no_mangle]
pub unsafe extern "C" fn glMap2f(
    target: u32,
    u1: f32,
    u2: f32,
    ustride: i32,
    uorder: i32,
    v1: f32,
    v2: f32,
    vstride: i32,
    vorder: i32,
    points: *const f32,
) {
    let (u1, u2, v1, v2) = (f64::from(u1), f64::from(u2), f64::from(v1), f64::from(v2));
    let (u, v) = ((u1, u2, ustride, uorder), (v1, v2, vstride, vorder));
    // SAFETY: caller's contract.
    unsafe { map2(target, u, v, points) }
}
