//! State queries (spec 6.1): glGetError, glGetString, glGet*v, glGetPointerv. The server
//! returns the values in a `Reply`; these entry points write them into the caller's array,
//! converted to the array's type. Integer queries of RGBA colours through the per-object
//! queries (glGetLightiv, ...) use the linear mapping of spec 6.1.2; other values round.
#![allow(non_snake_case)]

use std::ffi::{c_void, CString};

use gl::enums::*;
use gl::{Command, Reply};

use crate::convert::{float_to_int_color, write_slice};
use crate::current::{with_current, CapiContext};
use crate::pnames;

/// An element type of a glGet*v destination.
pub trait GetOut: Copy {
    fn from_bool(b: bool) -> Self;
    fn from_i64(i: i64) -> Self;
    fn from_f64(f: f64) -> Self;
}

impl GetOut for u8 {
    fn from_bool(b: bool) -> Self {
        b as u8
    }
    fn from_i64(i: i64) -> Self {
        (i != 0) as u8
    }
    fn from_f64(f: f64) -> Self {
        (f != 0.0) as u8
    }
}

macro_rules! int_out {
    ($t:ty) => {
        impl GetOut for $t {
            fn from_bool(b: bool) -> Self {
                b as $t
            }
            fn from_i64(i: i64) -> Self {
                i.clamp(<$t>::MIN as i64, <$t>::MAX as i64) as $t
            }
            fn from_f64(f: f64) -> Self {
                f.round().clamp(<$t>::MIN as f64, <$t>::MAX as f64) as $t
            }
        }
    };
}
int_out!(i32);
int_out!(u32);
int_out!(u16);

macro_rules! float_out {
    ($t:ty) => {
        impl GetOut for $t {
            fn from_bool(b: bool) -> Self {
                b as u8 as $t
            }
            fn from_i64(i: i64) -> Self {
                i as $t
            }
            fn from_f64(f: f64) -> Self {
                f as $t
            }
        }
    };
}
float_out!(f32);
float_out!(f64);

/// The values of a reply, converted to `T` (empty when the command failed).
pub fn reply_values<T: GetOut>(r: &Reply) -> Vec<T> {
    match r {
        Reply::Bool(b) => vec![T::from_bool(*b)],
        Reply::Int(i) => vec![T::from_i64(*i as i64)],
        Reply::Uint(u) => vec![T::from_i64(*u as i64)],
        Reply::Bools(v) => v.iter().map(|b| T::from_bool(*b)).collect(),
        Reply::Ints(v) => v.iter().map(|i| T::from_i64(*i as i64)).collect(),
        Reply::Uints(v) => v.iter().map(|u| T::from_i64(*u as i64)).collect(),
        Reply::Floats(v) => v.iter().map(|f| T::from_f64(*f as f64)).collect(),
        Reply::Doubles(v) => v.iter().map(|f| T::from_f64(*f)).collect(),
        _ => Vec::new(),
    }
}

/// Writes `vals` to `p`; GL_INVALID_VALUE when `p` is null.
///
/// # Safety
/// `p` is null or has room for `vals.len()` values.
pub unsafe fn write_out<T: Copy>(cx: &mut CapiContext, vals: &[T], p: *mut T) {
    if vals.is_empty() {
        return;
    }
    if p.is_null() {
        return cx.null_pointer();
    }
    // SAFETY: room for vals.len() values (caller's contract).
    unsafe { write_slice(p, vals) };
}

/// Writes the reply's values to `p`.
///
/// # Safety
/// `p` is null or has room for every value the query returns.
pub unsafe fn write_reply<T: GetOut>(cx: &mut CapiContext, r: &Reply, p: *mut T) {
    let vals = reply_values::<T>(r);
    // SAFETY: caller's contract.
    unsafe { write_out(cx, &vals, p) };
}

/// How an integer query of per-object state converts non-colour floats: Mesa truncates for
/// glGetLightiv and rounds elsewhere.
#[derive(Clone, Copy, PartialEq, Eq)]
enum IntConv {
    Round,
    Truncate,
}

/// An integer query of per-object state: colours map linearly (spec 6.1.2).
///
/// # Safety
/// `p` is null or has room for every value the query returns.
unsafe fn write_reply_iv(cx: &mut CapiContext, r: &Reply, pname: u32, conv: IntConv, p: *mut i32) {
    let floats: Option<Vec<f64>> = match r {
        Reply::Floats(v) => Some(v.iter().map(|f| *f as f64).collect()),
        Reply::Doubles(v) => Some(v.clone()),
        _ => None,
    };
    let vals: Vec<i32> = match floats {
        Some(v) if pnames::is_color(pname) => v.into_iter().map(float_to_int_color).collect(),
        Some(v) if conv == IntConv::Truncate => v
            .into_iter()
            .map(|f| f.clamp(i32::MIN as f64, i32::MAX as f64) as i32)
            .collect(),
        _ => reply_values(r),
    };
    // SAFETY: caller's contract.
    unsafe { write_out(cx, &vals, p) };
}

/// Defines `fn $name(args.., params: *mut $t)` executing `$cmd` and writing its reply.
macro_rules! get_fn {
    ($name:ident, $t:ty, ($($arg:ident: $at:ty),*), $cmd:expr) => {
        /// # Safety
        /// `params` has room for every value the query returns.
        #[no_mangle]
        pub unsafe extern "C" fn $name($($arg: $at,)* params: *mut $t) {
            with_current((), |cx| {
                let r = cx.execute($cmd);
                // SAFETY: the caller gives room for the query's values.
                unsafe { write_reply(cx, &r, params) };
            })
        }
    };
    (iv $name:ident, $pn:ident, $conv:ident, ($($arg:ident: $at:ty),*), $cmd:expr) => {
        /// # Safety
        /// `params` has room for every value the query returns.
        #[no_mangle]
        pub unsafe extern "C" fn $name($($arg: $at,)* params: *mut i32) {
            with_current((), |cx| {
                let r = cx.execute($cmd);
                // SAFETY: the caller gives room for the query's values.
                unsafe { write_reply_iv(cx, &r, $pn, IntConv::$conv, params) };
            })
        }
    };
}

get_fn!(glGetBooleanv, u8, (pname: u32), Command::GetBooleanv { pname });
get_fn!(glGetIntegerv, i32, (pname: u32), Command::GetIntegerv { pname });
get_fn!(glGetFloatv, f32, (pname: u32), Command::GetFloatv { pname });
get_fn!(glGetDoublev, f64, (pname: u32), Command::GetDoublev { pname });
get_fn!(glGetClipPlane, f64, (plane: u32), Command::GetClipPlane { plane });
get_fn!(glGetLightfv, f32, (light: u32, pname: u32), Command::GetLight { light, pname });
get_fn!(iv glGetLightiv, pname, Truncate, (light: u32, pname: u32), Command::GetLight { light, pname });
get_fn!(glGetMaterialfv, f32, (face: u32, pname: u32), Command::GetMaterial { face, pname });
get_fn!(iv glGetMaterialiv, pname, Round, (face: u32, pname: u32), Command::GetMaterial { face, pname });
get_fn!(glGetTexEnvfv, f32, (target: u32, pname: u32), Command::GetTexEnv { target, pname });
get_fn!(iv glGetTexEnviv, pname, Round, (target: u32, pname: u32), Command::GetTexEnv { target, pname });
get_fn!(glGetTexGendv, f64, (coord: u32, pname: u32), Command::GetTexGen { coord, pname });
get_fn!(glGetTexGenfv, f32, (coord: u32, pname: u32), Command::GetTexGen { coord, pname });
get_fn!(glGetTexGeniv, i32, (coord: u32, pname: u32), Command::GetTexGen { coord, pname });
get_fn!(
    glGetTexParameterfv,
    f32,
    (target: u32, pname: u32),
    Command::GetTexParameter { target, pname }
);
get_fn!(iv glGetTexParameteriv, pname, Round,
    (target: u32, pname: u32),
    Command::GetTexParameter { target, pname }
);
get_fn!(
    glGetTexLevelParameterfv,
    f32,
    (target: u32, level: i32, pname: u32),
    Command::GetTexLevelParameter { target, level, pname }
);
get_fn!(
    glGetTexLevelParameteriv,
    i32,
    (target: u32, level: i32, pname: u32),
    Command::GetTexLevelParameter { target, level, pname }
);
get_fn!(glGetQueryiv, i32, (target: u32, pname: u32), Command::GetQuery { target, pname });
get_fn!(glGetQueryObjectiv, i32, (id: u32, pname: u32), Command::GetQueryObject { id, pname });
get_fn!(glGetQueryObjectuiv, u32, (id: u32, pname: u32), Command::GetQueryObject { id, pname });
get_fn!(
    glGetBufferParameteriv,
    i32,
    (target: u32, pname: u32),
    Command::GetBufferParameter { target, pname }
);
get_fn!(glGetMapdv, f64, (target: u32, query: u32), Command::GetMap { target, query });
get_fn!(glGetMapfv, f32, (target: u32, query: u32), Command::GetMap { target, query });
get_fn!(glGetMapiv, i32, (target: u32, query: u32), Command::GetMap { target, query });

#[no_mangle]
pub extern "C" fn glGetError() -> u32 {
    with_current(0, |cx| match cx.execute(Command::GetError) {
        Reply::Uint(u) => u,
        r => r.as_int() as u32,
    })
}

/// A NUL-terminated copy of the string is kept per context and name, so the pointer stays
/// valid as long as the context lives (spec 6.1.11). NULL on error.
#[no_mangle]
pub extern "C" fn glGetString(name: u32) -> *const u8 {
    with_current(std::ptr::null(), |cx| {
        let Reply::Str(s) = cx.execute(Command::GetString { name }) else {
            return std::ptr::null();
        };
        let Ok(cs) = CString::new(s) else {
            return std::ptr::null();
        };
        let e = cx.strings.entry(name).or_insert_with(|| cs.clone());
        if *e != cs {
            *e = cs;
        }
        e.as_ptr() as *const u8
    })
}

/// The selection and feedback buffer pointers are known only to the C ABI; the others come
/// from the server (the addresses given to gl*Pointer).
///
/// # Safety
/// `params` is null or points to one writable pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: u32, params: *mut *mut c_void) {
    with_current((), |cx| {
        let p = match pname {
            GL_SELECTION_BUFFER_POINTER => cx.select.map_or(0, |s| s.0),
            GL_FEEDBACK_BUFFER_POINTER => cx.feedback.map_or(0, |s| s.0),
            _ => match cx.get_pointer(pname) {
                Reply::Pointer(p) => p as usize,
                _ => return,
            },
        };
        // SAFETY: one writable pointer (caller's contract).
        unsafe { write_out(cx, &[p as *mut c_void], params) };
    })
}
