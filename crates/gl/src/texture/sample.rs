//! The texture sampler of one unit: cube map face selection (spec 3.8.6), wrap modes (3.8.7),
//! level of detail, minification and mipmapping (3.8.8), magnification and the switch-over
//! point c (3.8.9), border texels and border colour, depth comparison (3.8.14) and the
//! conversion of filtered components to the texture source colour (table 3.21).
//!
//! A `Sampler` is built once per render-state snapshot from a complete texture object
//! (`complete::levels`) and owns shared references to the images it reads, with every
//! per-level size precomputed; sampling allocates nothing and takes no lock.
//!
//! Texels are filtered in the slots `TexImage` stores them in (table 6.1: luminance and
//! intensity in red); the filtered slots become the source colour Cs, As of table 3.21
//! afterwards, which is the same as converting each texel first since the map is linear.

use super::format::BaseFormat;
use super::image::{TexImage, Texels};
use super::params::TexParams;
use crate::compare::compare;
use crate::enums::*;
use crate::limits::MAX_TEXTURE_LOD_BIAS;
use std::sync::Arc;

/// One mipmap level as the sampler reads it.
#[derive(Clone, Debug)]
pub struct Level {
    pub(super) img: Arc<TexImage>,
    /// Size without borders of each dimension (1 for dimensions the texture does not have);
    /// not necessarily a power of two (`repeat`).
    pub(super) size: [i32; 3],
    pub(super) sizef: [f32; 3],
    /// Border width of each dimension (0 for absent dimensions).
    pub(super) border: [i32; 3],
    /// Size with borders.
    full: [i32; 3],
    /// Texel strides along y and z.
    stride: [usize; 2],
}

impl Level {
    /// The level reading `img`, for a texture of `dims` dimensions.
    pub fn new(img: Arc<TexImage>, dims: usize) -> Level {
        let full = [img.width, img.height, img.depth].map(|v| v as i32);
        let border: [i32; 3] =
            std::array::from_fn(|d| if d < dims { img.border as i32 } else { 0 });
        let size: [i32; 3] = std::array::from_fn(|d| (full[d] - 2 * border[d]).max(1));
        Level {
            size,
            sizef: size.map(|v| v as f32),
            border,
            full,
            stride: [img.width, img.width * img.height],
            img,
        }
    }

    /// Size without borders along dimension `d`.
    pub fn size(&self, d: usize) -> i32 {
        self.size[d]
    }
}

/// Which filter a level is read with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Filter {
    Nearest,
    Linear,
}

/// How the minification filter uses the mipmap (spec 3.8.8).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Mip {
    /// NEAREST or LINEAR: the base level only.
    None,
    /// *_MIPMAP_NEAREST: the nearest level (eq. 3.23).
    Nearest,
    /// *_MIPMAP_LINEAR: a blend of two levels (eq. 3.24, 3.25).
    Linear,
}

/// Everything one unit's texture lookup needs, read-only and shared by the tile workers.
#[derive(Clone, Debug)]
pub struct Sampler {
    /// 1, 2 or 3 (cube maps: 2, on the face `faces` selects).
    pub(super) dims: usize,
    pub(super) cube: bool,
    /// `levels[face][l]` is level base + l.
    pub(super) levels: Vec<Vec<Level>>,
    pub(super) wrap: [u32; 3],
    pub(super) mag: Filter,
    pub(super) min: Filter,
    pub(super) mip: Mip,
    /// Minification / magnification switch-over point c (spec 3.8.9).
    pub(super) c: f32,
    pub(super) lod_min: f32,
    pub(super) lod_max: f32,
    /// Object plus unit bias, clamped to [-MAX_TEXTURE_LOD_BIAS, MAX_TEXTURE_LOD_BIAS].
    pub(super) bias: f32,
    /// False when the same filter applies at every level of detail: λ is then not needed.
    pub(super) needs_lod: bool,
    /// The base format the filtered slots are read as (a depth texture's
    /// DEPTH_TEXTURE_MODE).
    pub base: BaseFormat,
    /// The border colour in texel slots (depth textures: the depth in slot 0).
    border: [f32; 4],
    pub(super) depth: bool,
    /// TEXTURE_COMPARE_FUNC when TEXTURE_COMPARE_MODE is COMPARE_R_TO_TEXTURE.
    compare: Option<u32>,
}

/// The base format whose slots a depth texture's comparison result r fills (spec 3.8.14).
fn depth_base(mode: u32) -> BaseFormat {
    match mode {
        GL_INTENSITY => BaseFormat::Intensity,
        GL_ALPHA => BaseFormat::Alpha,
        _ => BaseFormat::Luminance,
    }
}

/// Filtered slots to the texture source colour (Cs, As) of table 3.21.
#[inline]
pub fn source_color(base: BaseFormat, s: [f32; 4]) -> [f32; 4] {
    match base {
        BaseFormat::Alpha => [0.0, 0.0, 0.0, s[3]],
        BaseFormat::Luminance => [s[0], s[0], s[0], 1.0],
        BaseFormat::LuminanceAlpha => [s[0], s[0], s[0], s[3]],
        BaseFormat::Intensity => [s[0]; 4],
        BaseFormat::Rgb => [s[0], s[1], s[2], 1.0],
        BaseFormat::Rgba | BaseFormat::Depth => s,
    }
}

/// Border colour slots "interpreted ... to match the texture's internal format" (3.8.8,
/// table 3.15): L and I take red.
fn border_slots(base: BaseFormat, c: [f32; 4]) -> [f32; 4] {
    match base {
        BaseFormat::Alpha => [0.0, 0.0, 0.0, c[3]],
        BaseFormat::Luminance | BaseFormat::Intensity => [c[0], 0.0, 0.0, 1.0],
        BaseFormat::LuminanceAlpha => [c[0], 0.0, 0.0, c[3]],
        BaseFormat::Rgb => [c[0], c[1], c[2], 1.0],
        BaseFormat::Rgba | BaseFormat::Depth => c,
    }
}

fn filter_of(f: u32) -> Filter {
    match f {
        GL_NEAREST | GL_NEAREST_MIPMAP_NEAREST | GL_NEAREST_MIPMAP_LINEAR => Filter::Nearest,
        _ => Filter::Linear,
    }
}

/// Whether a minification filter needs a mipmap (spec 3.8.8).
pub fn is_mipmap_filter(f: u32) -> bool {
    !matches!(f, GL_NEAREST | GL_LINEAR)
}

/// floor(x) as an integer without a library call (x86-64's baseline has no rounding
/// instruction): exact for |x| <= 2^31 - 128; beyond, x is first clamped to that range (and
/// the result is one less below it), NaN gives -(2^31 - 128). The clamped truncation and one
/// compare vectorize to a few instructions per vector, where `as` and saturating arithmetic
/// do not. Coordinates that large address no particular texel anyway; every path uses this.
#[inline(always)]
pub(super) fn ifloor(x: f32) -> i32 {
    let c = simd::f32_to_i32(x);
    // c is at most 2^31 - 128 in magnitude, so subtracting one cannot overflow.
    c - (x < c as f32) as i32
}

/// log2(x) for λ (spec 3.8.8 allows approximating ρ; this is within 2e-7 of the exact value
/// relative to max(1, |log2 x|), and exact at powers of two), written as bit operations and
/// one rational series so that lane loops of it vectorize (libm's `log2f` is a call per
/// lane). Both samplers use it, so every path computes the same λ. 0 gives -inf, +inf gives
/// +inf, NaN and negative numbers give NaN.
#[inline(always)]
pub(super) fn log2(x: f32) -> f32 {
    // Subnormals: scaled by 2^23 into the normal range first.
    let tiny = x < f32::MIN_POSITIVE;
    let y = if tiny { x * 8_388_608.0 } else { x };
    let bits = y.to_bits();
    let mut e = ((bits >> 23) & 0xff) as i32 - 127 - if tiny { 23 } else { 0 };
    // The mantissa m in [1, 2), then in [sqrt(1/2), sqrt(2)) so that |z| <= 0.172.
    let mut m = f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000);
    let big = m > std::f32::consts::SQRT_2;
    m = if big { m * 0.5 } else { m };
    e += big as i32;
    // ln m = 2 atanh z = 2 (z + z^3/3 + z^5/5 + ...), z = (m - 1) / (m + 1).
    let z = (m - 1.0) / (m + 1.0);
    let z2 = z * z;
    let p = z * (2.0 + z2 * (2.0 / 3.0 + z2 * (0.4 + z2 * (2.0 / 7.0 + z2 * (2.0 / 9.0)))));
    let r = e as f32 + p * std::f32::consts::LOG2_E;
    if x == 0.0 {
        f32::NEG_INFINITY
    } else if x == f32::INFINITY {
        f32::INFINITY
    } else if x.is_nan() || x < 0.0 {
        f32::NAN
    } else {
        r
    }
}

/// x - floor(x) and floor(x), for the linear weights.
#[inline(always)]
pub(super) fn split(u: f32) -> (i32, f32) {
    let i = ifloor(u);
    (i, u - i as f32)
}

/// The texel index of coordinate `s` along a dimension of `n` texels for NEAREST (eq.
/// 3.19-3.21 after the wrap mode, spec 3.8.7). May be -1 or n (border) for CLAMP_TO_BORDER.
#[inline]
pub(super) fn nearest_index(s: f32, n: i32, nf: f32, wrap: u32) -> i32 {
    match wrap {
        GL_REPEAT => repeat(ifloor(s * nf), n),
        GL_CLAMP_TO_BORDER => {
            let lim = 0.5 / nf;
            ifloor(s.clamp(-lim, 1.0 + lim) * nf).clamp(-1, n)
        }
        GL_MIRRORED_REPEAT => ifloor(mirror(s) * nf).clamp(0, n - 1),
        // CLAMP (s in [0, 1], i = n - 1 at s = 1) and CLAMP_TO_EDGE give the same texel.
        _ => ifloor(s * nf).clamp(0, n - 1),
    }
}

/// Texel index `i` wrapped into [0, n) for REPEAT: the Euclidean remainder, a mask for the
/// usual power-of-two sizes (sizes need not be powers of two, `cmds::check_size`).
#[inline(always)]
fn repeat(i: i32, n: i32) -> i32 {
    if is_pow2(n) {
        i & (n - 1)
    } else {
        i.rem_euclid(n)
    }
}

/// Whether a level size (>= 1) is a power of two, so REPEAT wraps by the mask n - 1.
#[inline(always)]
pub(super) fn is_pow2(n: i32) -> bool {
    n & (n - 1) == 0
}

/// mirror(f) of MIRRORED_REPEAT (spec 3.8.7).
#[inline]
fn mirror(s: f32) -> f32 {
    let (fl, f) = split(s);
    if fl & 1 != 0 {
        1.0 - f
    } else {
        f
    }
}

/// The two texel indices and the weight of the second for LINEAR along a dimension of `n`
/// texels (spec 3.8.8, i0, i1, α). Indices outside [0, n) address the border.
#[inline]
pub(super) fn linear_indices(s: f32, n: i32, nf: f32, wrap: u32) -> (i32, i32, f32) {
    match wrap {
        GL_REPEAT => {
            let (i0, a) = split(s * nf - 0.5);
            (repeat(i0, n), repeat(i0.wrapping_add(1), n), a)
        }
        GL_CLAMP => {
            let (i0, a) = split(s.clamp(0.0, 1.0) * nf - 0.5);
            (i0, i0 + 1, a)
        }
        GL_CLAMP_TO_BORDER => {
            let lim = 0.5 / nf;
            let (i0, a) = split(s.clamp(-lim, 1.0 + lim) * nf - 0.5);
            let i0 = i0.clamp(-1, n);
            (i0, i0 + 1, a)
        }
        _ => {
            // CLAMP_TO_EDGE, and MIRRORED_REPEAT after mirroring: never a border texel.
            let s = if wrap == GL_MIRRORED_REPEAT {
                mirror(s)
            } else {
                s
            };
            let (i0, a) = split(s.clamp(0.0, 1.0) * nf - 0.5);
            (i0.clamp(0, n - 1), (i0 + 1).clamp(0, n - 1), a)
        }
    }
}

#[inline(always)]
pub(super) fn lerp4(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
        a[3] + (b[3] - a[3]) * t,
    ]
}

/// An RGBA8 texel as floats in [0, 1].
#[inline(always)]
pub(super) fn unorm4(t: [u8; 4]) -> [f32; 4] {
    const K: f32 = 1.0 / 255.0;
    [
        t[0] as f32 * K,
        t[1] as f32 * K,
        t[2] as f32 * K,
        t[3] as f32 * K,
    ]
}

/// The RGBA8 texel at index `at` of `v` (0 outside: never for in-range indices).
#[inline(always)]
fn rgba8_at(v: &[u8], at: usize) -> [f32; 4] {
    match v.get(at * 4..at * 4 + 4) {
        Some(&[r, g, b, a]) => unorm4([r, g, b, a]),
        _ => [0.0; 4],
    }
}

/// The cube map face (0..6: +X, -X, +Y, -Y, +Z, -Z) and its (sc, tc, |ma|) for direction `r`
/// (table 3.20; ties go to X over Y over Z).
#[inline]
fn cube_face(r: [f32; 3]) -> usize {
    let a = r.map(f32::abs);
    if a[0] >= a[1] && a[0] >= a[2] {
        if r[0] >= 0.0 {
            0
        } else {
            1
        }
    } else if a[1] >= a[2] {
        if r[1] >= 0.0 {
            2
        } else {
            3
        }
    } else if r[2] >= 0.0 {
        4
    } else {
        5
    }
}

/// The (s, t) of direction `r` on `face` (spec 3.8.6).
#[inline]
fn cube_st(face: usize, r: [f32; 3]) -> [f32; 2] {
    let (sc, tc, ma) = match face {
        0 => (-r[2], -r[1], r[0]),
        1 => (r[2], -r[1], r[0]),
        2 => (r[0], r[2], r[1]),
        3 => (r[0], -r[2], r[1]),
        4 => (r[0], -r[1], r[2]),
        _ => (-r[0], -r[1], r[2]),
    };
    let m = ma.abs();
    [0.5 * (sc / m + 1.0), 0.5 * (tc / m + 1.0)]
}

impl Sampler {
    /// The sampler of a complete texture: `levels[face]` are its levels base..=q
    /// (`complete::levels`), `dims` 1-3, `unit_bias` the unit's TEXTURE_LOD_BIAS.
    pub fn new(
        levels: Vec<Vec<Arc<TexImage>>>,
        dims: usize,
        cube: bool,
        p: &TexParams,
        unit_bias: f32,
    ) -> Option<Sampler> {
        let img_base = levels.first()?.first()?.base;
        let levels: Vec<Vec<Level>> = levels
            .into_iter()
            .map(|f| f.into_iter().map(|i| Level::new(i, dims)).collect())
            .collect();
        let mag = filter_of(p.mag_filter);
        let min = filter_of(p.min_filter);
        let mip = match p.min_filter {
            GL_NEAREST_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_NEAREST => Mip::Nearest,
            GL_NEAREST_MIPMAP_LINEAR | GL_LINEAR_MIPMAP_LINEAR => Mip::Linear,
            _ => Mip::None,
        };
        let c = if p.mag_filter == GL_LINEAR
            && matches!(
                p.min_filter,
                GL_NEAREST_MIPMAP_NEAREST | GL_NEAREST_MIPMAP_LINEAR
            ) {
            0.5
        } else {
            0.0
        };
        let depth = img_base == BaseFormat::Depth;
        let base = if depth {
            depth_base(p.depth_texture_mode)
        } else {
            img_base
        };
        let limit = MAX_TEXTURE_LOD_BIAS;
        Some(Sampler {
            dims,
            cube,
            needs_lod: mip != Mip::None || min != mag,
            levels,
            wrap: p.wrap,
            mag,
            min,
            mip,
            c,
            lod_min: p.min_lod,
            lod_max: p.max_lod,
            bias: (p.lod_bias + unit_bias).clamp(-limit, limit),
            base,
            border: if depth {
                p.border_color
            } else {
                border_slots(img_base, p.border_color)
            },
            depth,
            compare: (depth && p.compare_mode == GL_COMPARE_R_TO_TEXTURE).then_some(p.compare_func),
        })
    }

    /// The texture source colour (Cs, As of table 3.21) for coordinates `tc` = (s, t, r, q)
    /// with derivatives `dx`, `dy` along window x and y.
    pub fn sample(&self, tc: [f32; 4], dx: [f32; 4], dy: [f32; 4]) -> [f32; 4] {
        let (face, st, dst) = if self.cube {
            let r = [tc[0], tc[1], tc[2]];
            let face = cube_face(r);
            let c = cube_st(face, r);
            let at = |d: [f32; 4]| {
                let o = cube_st(face, [tc[0] + d[0], tc[1] + d[1], tc[2] + d[2]]);
                [o[0] - c[0], o[1] - c[1], 0.0]
            };
            let d = if self.needs_lod {
                [at(dx), at(dy)]
            } else {
                [[0.0; 3]; 2]
            };
            (face, [c[0], c[1], 0.0], d)
        } else {
            let q = tc[3];
            let st = [tc[0] / q, tc[1] / q, tc[2] / q];
            let d = if self.needs_lod {
                let at = |d: [f32; 4]| {
                    let q1 = q + d[3];
                    [
                        (tc[0] + d[0]) / q1 - st[0],
                        (tc[1] + d[1]) / q1 - st[1],
                        (tc[2] + d[2]) / q1 - st[2],
                    ]
                };
                [at(dx), at(dy)]
            } else {
                [[0.0; 3]; 2]
            };
            (0, st, d)
        };
        let levels = &self.levels[face.min(self.levels.len() - 1)];
        // The depth comparison's reference R: the r coordinate clamped to [0, 1].
        let r_ref = if self.cube {
            0.0
        } else {
            st[2].clamp(0.0, 1.0)
        };
        let lambda = if self.needs_lod {
            self.lambda(&levels[0], dst)
        } else {
            0.0
        };
        let slots = if lambda <= self.c {
            self.filter(&levels[0], st, self.mag, r_ref)
        } else {
            let q = levels.len() - 1;
            match self.mip {
                Mip::None => self.filter(&levels[0], st, self.min, r_ref),
                Mip::Nearest => {
                    let d = if lambda <= 0.5 {
                        0
                    } else {
                        // ceil(λ + 1/2) - 1 = -floor(-λ - 1/2) - 1.
                        ((0i32.saturating_sub(ifloor(-lambda - 0.5)) - 1).max(0) as usize).min(q)
                    };
                    self.filter(&levels[d], st, self.min, r_ref)
                }
                Mip::Linear => {
                    if lambda >= q as f32 {
                        self.filter(&levels[q], st, self.min, r_ref)
                    } else {
                        let (d1, f) = split(lambda);
                        let d1 = d1 as usize;
                        let t1 = self.filter(&levels[d1], st, self.min, r_ref);
                        let t2 = self.filter(&levels[d1 + 1], st, self.min, r_ref);
                        lerp4(t1, t2, f)
                    }
                }
            }
        };
        source_color(self.base, slots)
    }

    /// λ of spec 3.8.8, eq. 3.16-3.17, relative to the base level (`base`): log2 of the
    /// larger length of the texel-space derivative vectors, biased, clamped to
    /// [MIN_LOD, MAX_LOD].
    fn lambda(&self, base: &Level, d: [[f32; 3]; 2]) -> f32 {
        let len2 = |v: [f32; 3]| {
            let mut s = 0.0;
            for (i, c) in v.iter().enumerate().take(self.dims) {
                let u = c * base.sizef[i];
                s += u * u;
            }
            s
        };
        let rho2 = len2(d[0]).max(len2(d[1]));
        // log2(sqrt(x)) = log2(x) / 2; ρ = 0 gives -inf: magnification.
        let l = 0.5 * log2(rho2) + self.bias;
        if l.is_nan() {
            return self.lod_min.max(0.0).min(self.lod_max);
        }
        l.max(self.lod_min).min(self.lod_max)
    }

    /// The texel slots at (i, j, k) of `l` (border texels included: indices from -border),
    /// or the border colour beyond the border. Depth texels are compared with `r_ref` when
    /// comparison is on; their result r fills slots 0 and 3.
    #[inline]
    fn texel(&self, l: &Level, i: i32, j: i32, k: i32, r_ref: f32) -> [f32; 4] {
        let (x, y, z) = (i + l.border[0], j + l.border[1], k + l.border[2]);
        let inside = x >= 0 && y >= 0 && z >= 0 && x < l.full[0] && y < l.full[1] && z < l.full[2];
        let at = if inside {
            x as usize + y as usize * l.stride[0] + z as usize * l.stride[1]
        } else {
            0
        };
        if !self.depth {
            if inside {
                if let Texels::Rgba8(v) = &l.img.texels {
                    return rgba8_at(v, at);
                }
            }
            return self.border;
        }
        let d = match &l.img.texels {
            Texels::Depth(v) if inside => v.get(at).copied().unwrap_or(self.border[0]),
            _ => self.border[0],
        };
        let r = match self.compare {
            Some(func) => compare(func, r_ref, d) as u32 as f32,
            None => d,
        };
        [r, 0.0, 0.0, r]
    }

    /// The common case of 2D LINEAR: four colour texels of the image proper (no border
    /// texel, no border colour), read straight from the texel array. None when an index is
    /// outside the image or the texture is a depth texture.
    #[inline(always)]
    fn bilinear_inside(
        &self,
        l: &Level,
        i: [i32; 2],
        j: [i32; 2],
        a: f32,
        b: f32,
    ) -> Option<[f32; 4]> {
        let (w, h) = (l.size[0], l.size[1]);
        let inside = |v: i32, n: i32| (0..n).contains(&v);
        if self.depth || !(inside(i[0], w) && inside(i[1], w) && inside(j[0], h) && inside(j[1], h))
        {
            return None;
        }
        let Texels::Rgba8(v) = &l.img.texels else {
            return None;
        };
        let bd = l.border[0] as usize;
        let x = [i[0] as usize + bd, i[1] as usize + bd];
        let y = [j[0] as usize + bd, j[1] as usize + bd].map(|y| y * l.stride[0]);
        let t00 = rgba8_at(v, y[0] + x[0]);
        let t10 = rgba8_at(v, y[0] + x[1]);
        let t01 = rgba8_at(v, y[1] + x[0]);
        let t11 = rgba8_at(v, y[1] + x[1]);
        Some(lerp4(lerp4(t00, t10, a), lerp4(t01, t11, a), b))
    }

    /// One level read at normalized coordinates `st` with `f` (spec 3.8.8 NEAREST, LINEAR).
    fn filter(&self, l: &Level, st: [f32; 3], f: Filter, r_ref: f32) -> [f32; 4] {
        let w = &self.wrap;
        match f {
            Filter::Nearest => {
                let ix = |d: usize| {
                    if d < self.dims {
                        nearest_index(st[d], l.size[d], l.sizef[d], w[d])
                    } else {
                        0
                    }
                };
                self.texel(l, ix(0), ix(1), ix(2), r_ref)
            }
            Filter::Linear => {
                let (i0, i1, a) = linear_indices(st[0], l.size[0], l.sizef[0], w[0]);
                let row = |j: i32, k: i32| {
                    lerp4(
                        self.texel(l, i0, j, k, r_ref),
                        self.texel(l, i1, j, k, r_ref),
                        a,
                    )
                };
                if self.dims == 1 {
                    return row(0, 0);
                }
                let (j0, j1, b) = linear_indices(st[1], l.size[1], l.sizef[1], w[1]);
                if self.dims == 2 {
                    if let Some(t) = self.bilinear_inside(l, [i0, i1], [j0, j1], a, b) {
                        return t;
                    }
                }
                let plane = |k: i32| lerp4(row(j0, k), row(j1, k), b);
                if self.dims == 2 {
                    return plane(0);
                }
                let (k0, k1, g) = linear_indices(st[2], l.size[2], l.sizef[2], w[2]);
                lerp4(plane(k0), plane(k1), g)
            }
        }
    }
}
