//! Lane arrays shared by the block kernels `kernel_tex` and `kernel_ops`: plane values over a
//! block of LANES pixels of a row, 1/w, depth in buffer units, the primary colour and the
//! texture coordinates and λ `texture::fast::FastTex` samples with (spec 3.5.1 eq. 3.4 for
//! the perspective-correct attributes, 3.8.8 for λ, 4.1.6 for the stored depth).
//!
//! Why one place: both kernels must evaluate every attribute with exactly the f32
//! expressions of `tile_tri::generic` in the same order (so that their pixels are the
//! generic path's at every SIMD level); written once, they cannot drift apart. Everything
//! here is `#[inline(always)]` and free of calls and branches per lane, so it is compiled
//! into each kernel's SIMD-level trampoline and vectorizes there.

#![allow(clippy::needless_range_loop)] // lane loops index several arrays alike

use crate::fragment::unorm8_f32;
use crate::framebuffer::TILE_SIZE;
use crate::raster::kernel::LANES;
use crate::raster::setup::{FixedPlane, TriSetup};
use crate::raster::tile_tri::{self, TilePlane};
use crate::texture::fast::FastTex;

/// One f32 per lane.
pub type Lanes = [f32; LANES];
/// One lane mask per lane: all ones (on) or zero.
pub type Mask = [u32; LANES];

/// The tile columns cx, cx + 1, .. of a block as f32 (exact: tile columns are small), loaded
/// from a table of every tile column. Building them in registers (lane by lane, or as one
/// broadcast and add of a constant) compiled to a mix of scalar and partial-width stores,
/// and the full-width load that follows stalled on store forwarding (a fifth of the stencil
/// workload's time, a tenth of blend's). Blocks start at most TILE_SIZE - LANES columns in.
#[inline(always)]
pub fn columns(cx: i32) -> Lanes {
    static TABLE: [f32; TILE_SIZE] = {
        let mut o = [0f32; TILE_SIZE];
        let mut j = 0;
        while j < TILE_SIZE {
            o[j] = j as f32;
            j += 1;
        }
        o
    };
    match TABLE
        .get(cx as usize..)
        .and_then(|t| t.first_chunk::<LANES>())
    {
        Some(c) => *c,
        None => {
            let mut o = [0f32; LANES];
            for j in 0..LANES {
                o[j] = (cx + j as i32) as f32;
            }
            o
        }
    }
}

/// The value of plane `p` at tile columns `rx` of tile row `ry`, as `tile_tri::generic`
/// evaluates it: (base + dy * ry) + dx * rx.
#[inline(always)]
pub fn lanes(p: &TilePlane, ry: f32, rx: &Lanes) -> Lanes {
    let r = p.row(ry);
    let mut o = [0f32; LANES];
    for j in 0..LANES {
        o[j] = r + p.dx * rx[j];
    }
    o
}

/// Elementwise a * b.
#[inline(always)]
pub fn mul(a: &Lanes, b: &Lanes) -> Lanes {
    let mut o = [0f32; LANES];
    for j in 0..LANES {
        o[j] = a[j] * b[j];
    }
    o
}

/// Elementwise a / b.
#[inline(always)]
pub fn div(a: &Lanes, b: &Lanes) -> Lanes {
    let mut o = [0f32; LANES];
    for j in 0..LANES {
        o[j] = a[j] / b[j];
    }
    o
}

/// 1 / plane w at (rx, ry), or ones without perspective division.
#[inline(always)]
pub fn inv_w(w: &Option<TilePlane>, ry: f32, rx: &Lanes) -> Lanes {
    match w {
        Some(w) => div(&[1.0; LANES], &lanes(w, ry, rx)),
        None => [1.0; LANES],
    }
}

/// Whether any lane is set.
#[inline(always)]
pub fn any(m: &Mask) -> bool {
    // An array comparison (one wide compare), not a fold: the fold compiled to reloads of
    // the mask in pieces of several widths, which stalled on store forwarding right after
    // the mask was stored whole (a sixth of the stencil workload's time).
    *m != [0; LANES]
}

/// `tile_tri::depth_value` of every lane for a depth buffer whose largest value is `zmax`.
/// Up to 24 bits it is one vectorizable expression: from 2^23 up every f32 is whole and
/// adding 0.5 would round twice, and truncating min(max(v, 0), zmax) equals
/// min(trunc(max(v, 0)), zmax) for an integer zmax (negative values and NaN give 0 in both).
/// Deeper buffers take `depth_value` lane by lane.
#[inline(always)]
pub fn depth(zf: &Lanes, zmax: u32) -> [u32; LANES] {
    let mut o = [0u32; LANES];
    if zmax <= 1 << 24 {
        let zm = zmax as f32;
        for j in 0..LANES {
            let half = if zf[j] < 8_388_608.0 { 0.5 } else { 0.0 };
            o[j] = simd::f32_to_u32_clamped(zf[j] + half, zm);
        }
    } else {
        for j in 0..LANES {
            o[j] = tile_tri::depth_value(zf[j], zmax);
        }
    }
    o
}

/// How a triangle's primary colour is interpolated (as `tile_tri::generic` reads it).
#[derive(Clone, Copy)]
pub enum Shade {
    Flat([f32; 4]),
    /// Affine: fixed point, unorm8 / 255.
    Fixed([FixedPlane; 4]),
    /// Perspective-correct: the planes of colour / w.
    Persp([TilePlane; 4]),
}

impl Shade {
    /// The shading of `tri` in the tile whose first pixel is (x0, y0).
    #[inline(always)]
    pub fn new(tri: &TriSetup, x0: i32, y0: i32) -> Shade {
        match (tri.flat, &tri.w) {
            (Some(f), _) => Shade::Flat(f),
            (None, None) => Shade::Fixed(tri.fixed),
            (None, Some(_)) => {
                Shade::Persp(tri.color.each_ref().map(|p| TilePlane::new(p, x0, y0)))
            }
        }
    }

    /// Channel `ch` of the block of row `py` (tile row `ry`) starting at window column
    /// `start` (tile columns `rx`), with 1/w `inv`.
    #[inline(always)]
    pub fn channel(
        &self,
        ch: usize,
        start: i32,
        py: i32,
        ry: f32,
        rx: &Lanes,
        inv: &Lanes,
    ) -> Lanes {
        match self {
            Shade::Flat(f) => [f[ch]; LANES],
            Shade::Fixed(fx) => fixed(&fx[ch], start, py),
            Shade::Persp(pl) => mul(&lanes(&pl[ch], ry, rx), inv),
        }
    }
}

/// `unorm8(f.at(start + j, py)) / 255` of every lane j (`fixed_u8` as colour components).
#[inline(always)]
fn fixed(f: &FixedPlane, start: i32, py: i32) -> Lanes {
    let u = fixed_u8(f, start, py);
    let mut o = [0f32; LANES];
    for j in 0..LANES {
        o[j] = unorm8_f32(u[j]);
    }
    o
}

/// `unorm8(f.at(start + j, py))` of every lane j. The row's value is made once and each lane
/// adds its offset: wrapping i32 arithmetic is exact modulo 2^32 however it is grouped, so
/// this is `at` itself, without a multiply and broadcasts per lane.
#[inline(always)]
pub fn fixed_u8(f: &FixedPlane, start: i32, py: i32) -> [u32; LANES] {
    let base =
        f.c.wrapping_add(f.dy.wrapping_mul(py))
            .wrapping_add(f.dx.wrapping_mul(start));
    let mut o = [0u32; LANES];
    for j in 0..LANES {
        let v = base.wrapping_add(f.dx.wrapping_mul(j as i32));
        o[j] = FixedPlane::unorm8(v);
    }
    o
}

/// Where `FastTex` samples a block: s/q, t/q and λ.
pub struct TexCoords {
    pub s: Lanes,
    pub t: Lanes,
    /// λ (zeros unless `FastTex::needs_lod`).
    pub lod: Lanes,
}

/// The coordinates `FastTex` samples for the planes s, t and q of one unit (times 1/w when
/// perspective-correct; `inv` is 1/w at the block): s, t and q times 1/w, s/q and t/q, and
/// λ from the coordinates one pixel right and one up (`tile_tri::generic`'s finite
/// differences and `Sampler::sample`'s derivatives). Without perspective division and with a
/// q plane of exactly 1 (glTexCoord2*), q is 1 at every pixel and s/q is s: the divisions
/// are left out.
#[inline(always)]
pub fn tex_coords(
    fast: &FastTex,
    [sp, tp, qp]: [&TilePlane; 3],
    w: &Option<TilePlane>,
    ry: f32,
    rx: &Lanes,
    inv: &Lanes,
) -> TexCoords {
    let s = mul(&lanes(sp, ry, rx), inv);
    let t = mul(&lanes(tp, ry, rx), inv);
    let q_one = w.is_none() && qp.base == 1.0 && qp.dx == 0.0 && qp.dy == 0.0;
    let q = if q_one {
        [1.0; LANES]
    } else {
        mul(&lanes(qp, ry, rx), inv)
    };
    let (ss, ts) = if q_one {
        (s, t)
    } else {
        (div(&s, &q), div(&t, &q))
    };
    let mut lod = [0f32; LANES];
    if fast.needs_lod {
        let mut rx1 = *rx;
        for v in rx1.iter_mut() {
            *v += 1.0;
        }
        let ry1 = ry + 1.0;
        let ix = inv_w(w, ry, &rx1);
        let iy = inv_w(w, ry1, rx);
        let (sx, tx, qx) = (
            mul(&lanes(sp, ry, &rx1), &ix),
            mul(&lanes(tp, ry, &rx1), &ix),
            mul(&lanes(qp, ry, &rx1), &ix),
        );
        let (sy, ty, qy) = (
            mul(&lanes(sp, ry1, rx), &iy),
            mul(&lanes(tp, ry1, rx), &iy),
            mul(&lanes(qp, ry1, rx), &iy),
        );
        for j in 0..LANES {
            let d = |cs: f32, ct: f32, cq: f32| {
                let (ds, dt, dq) = (cs - s[j], ct - t[j], cq - q[j]);
                let q1 = q[j] + dq;
                [(s[j] + ds) / q1 - ss[j], (t[j] + dt) / q1 - ts[j]]
            };
            lod[j] = fast.lambda(d(sx[j], tx[j], qx[j]), d(sy[j], ty[j], qy[j]));
        }
    }
    TexCoords { s: ss, t: ts, lod }
}
