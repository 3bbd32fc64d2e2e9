//! Argument conversions shared by the entry points: the normalisation of integer colour and
//! normal components (spec 2.14, table 2.9), and copying fixed-size arrays out of client
//! memory with null checks.

use crate::pnames::{self, PnameTable};

/// Table 2.9: integer components map linearly to [0,1] (unsigned) or [-1,1] (signed).
pub trait Norm {
    fn norm(self) -> f32;
}

impl Norm for u8 {
    fn norm(self) -> f32 {
        self as f32 / 255.0
    }
}
impl Norm for i8 {
    fn norm(self) -> f32 {
        (2.0 * self as f32 + 1.0) / 255.0
    }
}
impl Norm for u16 {
    fn norm(self) -> f32 {
        self as f32 / 65535.0
    }
}
impl Norm for i16 {
    fn norm(self) -> f32 {
        (2.0 * self as f32 + 1.0) / 65535.0
    }
}
impl Norm for u32 {
    fn norm(self) -> f32 {
        (self as f64 / 4294967295.0) as f32
    }
}
impl Norm for i32 {
    fn norm(self) -> f32 {
        ((2.0 * self as f64 + 1.0) / 4294967295.0) as f32
    }
}
impl Norm for f32 {
    fn norm(self) -> f32 {
        self
    }
}
impl Norm for f64 {
    fn norm(self) -> f32 {
        self as f32
    }
}

/// An integer query of a colour component (spec 6.1.2's linear mapping), as Mesa computes it:
/// truncate(f * (2^31 - 1)), so 1 -> 2^31-1, 0 -> 0, -1 -> -(2^31-1). (The spec's
/// ((2^32-1) f - 1) / 2 differs by at most one.)
pub fn float_to_int_color(f: f64) -> i32 {
    (f * 2147483647.0).clamp(i32::MIN as f64, i32::MAX as f64) as i32
}

/// Copies `N` values from client memory; None when `p` is null.
///
/// # Safety
/// `p` is null or points to `N` readable values of `T` (any alignment).
pub unsafe fn read_array<T: Copy + Default, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    let mut out = [T::default(); N];
    for (i, o) in out.iter_mut().enumerate() {
        // SAFETY: the caller guarantees N readable values at p.
        *o = unsafe { p.add(i).read_unaligned() };
    }
    Some(out)
}

/// Copies `n` values from client memory; None when `p` is null and `n` > 0.
///
/// # Safety
/// `p` is null or points to `n` readable values of `T`.
pub unsafe fn read_slice<T: Copy>(p: *const T, n: usize) -> Option<Vec<T>> {
    if n == 0 {
        return Some(Vec::new());
    }
    if p.is_null() {
        return None;
    }
    let mut v = Vec::new();
    v.try_reserve_exact(n).ok()?;
    for i in 0..n {
        // SAFETY: the caller guarantees n readable values at p.
        v.push(unsafe { p.add(i).read_unaligned() });
    }
    Some(v)
}

/// The values of a `gl*v` parameter call: as many as `pname` takes (0 for unknown names, which
/// the server rejects). None when `p` is null but values are needed.
///
/// # Safety
/// `p` is null or points to `count(table, pname)` readable values.
pub unsafe fn read_params<T: Copy + Default>(
    table: PnameTable,
    pname: u32,
    p: *const T,
) -> Option<[T; 4]> {
    let n = pnames::count(table, pname);
    let mut out = [T::default(); 4];
    if n == 0 {
        return Some(out);
    }
    if p.is_null() {
        return None;
    }
    for (i, o) in out.iter_mut().take(n).enumerate() {
        // SAFETY: the caller guarantees count(pname) readable values at p.
        *o = unsafe { p.add(i).read_unaligned() };
    }
    Some(out)
}

/// The values of a scalar parameter call (glLightf, ...); None when `pname` takes more than
/// one value (GL_INVALID_ENUM).
pub fn scalar_param<T: Copy + Default>(table: PnameTable, pname: u32, v: T) -> Option<[T; 4]> {
    if pnames::count(table, pname) > 1 {
        return None;
    }
    let mut out = [T::default(); 4];
    out[0] = v;
    Some(out)
}

/// Writes `vals` to client memory.
///
/// # Safety
/// `p` points to room for `vals.len()` values of `T` (checked non-null by the caller).
pub unsafe fn write_slice<T: Copy>(p: *mut T, vals: &[T]) {
    for (i, v) in vals.iter().enumerate() {
        // SAFETY: the caller guarantees room for vals.len() values at p.
        unsafe { p.add(i).write_unaligned(*v) };
    }
}

/// Copies `n` bytes of client memory; GL_OUT_OF_MEMORY when they cannot be allocated.
///
/// # Safety
/// `p` points to `n` readable bytes (checked non-null by the caller when n > 0).
pub unsafe fn copy_bytes(p: *const u8, n: usize) -> Result<Vec<u8>, gl::GlError> {
    let mut v = Vec::new();
    if n == 0 {
        return Ok(v);
    }
    v.try_reserve_exact(n)
        .map_err(|_| gl::GlError::OutOfMemory)?;
    // SAFETY: n readable bytes at p (caller's contract).
    v.extend_from_slice(unsafe { std::slice::from_raw_parts(p, n) });
    Ok(v)
}
