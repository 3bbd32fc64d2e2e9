//! The textured fast kernel's view of a texturing stage (`raster::kernel_tex`): one unit with
//! a complete 2D texture of RGBA8 texels without borders, wrap modes REPEAT or CLAMP_TO_EDGE
//! (spec 3.8.7), any minification / magnification filter with or without mipmaps (3.8.8,
//! 3.8.9) and the texture function REPLACE, MODULATE or DECAL (3.8.13, tables 3.22, 3.23).
//!
//! Why a separate view: the generic path samples one fragment at a time through
//! `Sampler::sample` and `env::apply`, branching on every mode per fragment. Here the same
//! arithmetic runs on lane arrays with the modes decided once per block, so the compiler
//! vectorizes it at the kernel's SIMD level. Every value is computed by the generic path's
//! own helpers (`sample::nearest_index`, `linear_indices`, `split`, `lerp4`'s formula,
//! `source_color`'s slots, `env`'s formulas) in the same order, so the pixels are the same:
//! per-lane selects pick between results, they never change one. λ is computed per pixel,
//! as the generic path does, with the same `sample::log2`.

#![allow(clippy::needless_range_loop)] // lane loops index several arrays alike

use super::format::BaseFormat;
use super::image::Texels;
use super::sample::{self, Filter, Level, Mip, Sampler};
use crate::enums::*;
use crate::state::texture_unit::TexEnv;

/// A texturing stage of one unit the textured kernel draws (see the module docs).
#[derive(Clone, Debug)]
pub struct FastTex {
    /// The texture unit whose coordinates are sampled.
    pub unit: usize,
    /// GL_REPLACE, GL_MODULATE or GL_DECAL.
    mode: u32,
    base: BaseFormat,
    /// Wrap modes of s and t: GL_REPEAT or GL_CLAMP_TO_EDGE.
    wrap: [u32; 2],
    mag: Filter,
    min: Filter,
    mip: Mip,
    c: f32,
    bias: f32,
    lod_min: f32,
    lod_max: f32,
    /// Whether λ (and so the derivatives of s and t) is needed.
    pub needs_lod: bool,
    /// Levels base..=q, each with RGBA8 texels holding at least its width x height texels.
    levels: Vec<Level>,
    /// The texel slots the base format's source colour reads (table 3.21): the others are
    /// neither converted nor filtered.
    slots: [bool; 4],
}

/// One channel per array, one lane per element.
pub type Lanes4<const N: usize> = [[f32; N]; 4];

/// 1/255, as `sample::unorm4` scales texels.
const K: f32 = 1.0 / 255.0;

impl FastTex {
    /// The view of unit `unit` sampled by `s` with environment `env`, None when the kernel
    /// does not draw it.
    pub(super) fn new(unit: usize, s: &Sampler, env: &TexEnv) -> Option<FastTex> {
        let plain_wrap = |w: u32| w == GL_REPEAT || w == GL_CLAMP_TO_EDGE;
        let levels = match s.levels.as_slice() {
            [face] if !face.is_empty() => face.clone(),
            _ => return None,
        };
        let texels_ok = |l: &Level| {
            let n = l.size[0] as usize * l.size[1] as usize;
            l.border == [0; 3]
                && l.img.width == l.size[0] as usize
                && matches!(&l.img.texels, Texels::Rgba8(v) if v.len() >= 4 * n.max(1))
        };
        let ok = s.dims == 2
            && !s.cube
            && !s.depth
            && s.base != BaseFormat::Depth
            && plain_wrap(s.wrap[0])
            && plain_wrap(s.wrap[1])
            && matches!(env.mode, GL_REPLACE | GL_MODULATE | GL_DECAL)
            && levels.iter().all(texels_ok);
        ok.then(|| FastTex {
            unit,
            mode: env.mode,
            base: s.base,
            wrap: [s.wrap[0], s.wrap[1]],
            mag: s.mag,
            min: s.min,
            mip: s.mip,
            c: s.c,
            bias: s.bias,
            lod_min: s.lod_min,
            lod_max: s.lod_max,
            needs_lod: s.needs_lod,
            levels,
            slots: match s.base {
                BaseFormat::Alpha => [false, false, false, true],
                BaseFormat::Luminance | BaseFormat::Intensity => [true, false, false, false],
                BaseFormat::LuminanceAlpha => [true, false, false, true],
                BaseFormat::Rgb => [true, true, true, false],
                BaseFormat::Rgba | BaseFormat::Depth => [true; 4],
            },
        })
    }

    /// λ of spec 3.8.8 for derivatives (ds/dx, dt/dx) and (ds/dy, dt/dy): `Sampler::lambda`
    /// for two dimensions.
    #[inline(always)]
    pub fn lambda(&self, dx: [f32; 2], dy: [f32; 2]) -> f32 {
        let sz = self.levels[0].sizef;
        let len2 = |v: [f32; 2]| {
            let mut s = 0.0;
            for (c, n) in v.iter().zip(sz) {
                let u = c * n;
                s += u * u;
            }
            s
        };
        let rho2 = len2(dx).max(len2(dy));
        let l = 0.5 * sample::log2(rho2) + self.bias;
        if l.is_nan() {
            return self.lod_min.max(0.0).min(self.lod_max);
        }
        l.max(self.lod_min).min(self.lod_max)
    }

    /// The source colours (Cs, As of table 3.21) of N lanes at (s, t) with λ `lod` (read
    /// only when `needs_lod`): `Sampler::sample`'s choice of filters and levels per lane.
    #[inline(always)]
    pub fn sample<const N: usize>(&self, s: &[f32; N], t: &[f32; N], lod: &[f32; N]) -> Lanes4<N> {
        self.sample_at(simd::Level::current(), s, t, lod)
    }

    /// `sample` with the texel gathers of SIMD level `lv` (the same texels at every
    /// level: the level only picks the instructions).
    #[inline(always)]
    pub fn sample_at<const N: usize>(
        &self,
        lv: simd::Level,
        s: &[f32; N],
        t: &[f32; N],
        lod: &[f32; N],
    ) -> Lanes4<N> {
        let l0 = &self.levels[0];
        if !self.needs_lod {
            // λ = 0 <= c: the magnification filter at the base level.
            return self.source(self.filter(lv, l0, self.mag, s, t));
        }
        // Lane masks are u32 (all ones: on), which vectorize as plain bit operations.
        let mut mag = [0u32; N];
        for j in 0..N {
            mag[j] = mask(lod[j] <= self.c);
        }
        let mut out = [[0f32; N]; 4];
        if any(&mag) {
            let r = self.filter(lv, l0, self.mag, s, t);
            select(&mut out, &r, &mag);
        }
        let mut minify = [0u32; N];
        for j in 0..N {
            minify[j] = !mag[j];
        }
        if !any(&minify) {
            return self.source(out);
        }
        let q = self.levels.len() - 1;
        match self.mip {
            Mip::None => {
                let r = self.filter(lv, l0, self.min, s, t);
                select(&mut out, &r, &minify);
            }
            Mip::Nearest => {
                // The level of eq. 3.23 per lane, as `Sampler::sample` picks it.
                let mut d = [0usize; N];
                for j in 0..N {
                    let l = lod[j];
                    d[j] = if l <= 0.5 {
                        0
                    } else {
                        ((0i32.saturating_sub(sample::ifloor(-l - 0.5)) - 1).max(0) as usize).min(q)
                    };
                }
                let (lo, hi) = lane_range(&d, &minify);
                for level in lo..=hi {
                    let r = self.filter(lv, &self.levels[level], self.min, s, t);
                    let mut on = [0u32; N];
                    for j in 0..N {
                        on[j] = minify[j] & mask(d[j] == level);
                    }
                    select(&mut out, &r, &on);
                }
            }
            Mip::Linear => {
                // Lanes at or past the last level read it alone; the others blend levels d1
                // and d1 + 1 by the fraction of λ (eq. 3.24, 3.25).
                let mut last = [0u32; N];
                let mut d1 = [0usize; N];
                let mut f = [0f32; N];
                let mut need = [0usize; N];
                for j in 0..N {
                    let is_last = lod[j] >= q as f32;
                    last[j] = mask(is_last);
                    let (i, fr) = sample::split(lod[j]);
                    d1[j] = if is_last { q } else { i.max(0) as usize };
                    f[j] = fr;
                    need[j] = if is_last { q } else { d1[j] + 1 };
                }
                let (lo, _) = lane_range(&d1, &minify);
                let (_, hi) = lane_range(&need, &minify);
                let mut t1 = [[0f32; N]; 4];
                let mut t2 = [[0f32; N]; 4];
                for level in lo..=hi.min(q) {
                    let r = self.filter(lv, &self.levels[level], self.min, s, t);
                    let (mut first, mut second) = ([0u32; N], [0u32; N]);
                    for j in 0..N {
                        first[j] = mask(d1[j] == level);
                        second[j] = !last[j] & mask(need[j] == level);
                    }
                    select(&mut t1, &r, &first);
                    select(&mut t2, &r, &second);
                }
                let mut v = [[0f32; N]; 4];
                for ch in 0..4 {
                    for j in 0..N {
                        let (a, b) = (t1[ch][j], t2[ch][j]);
                        v[ch][j] = if last[j] != 0 { a } else { a + (b - a) * f[j] };
                    }
                }
                select(&mut out, &v, &minify);
            }
        }
        self.source(out)
    }

    /// The bits of a texel word that the texture function passes to the fragment unchanged,
    /// None unless it does: REPLACE of NEAREST texels without λ takes the whole word of an
    /// RGBA texel and the colour bytes of an RGB one (the fragment keeps its alpha), since
    /// `fragment::to_u8(u as f32 / 255)` is u again for every byte u (tested).
    pub fn copied_bits(&self) -> Option<u32> {
        if self.needs_lod || self.mag != Filter::Nearest || self.mode != GL_REPLACE {
            return None;
        }
        match self.base {
            BaseFormat::Rgba => Some(!0),
            BaseFormat::Rgb => Some(0x00ff_ffff),
            _ => None,
        }
    }

    /// The texel words NEAREST reads at (s, t) on the base level, for `copied_bits`.
    #[inline(always)]
    pub fn nearest_words<const N: usize>(
        &self,
        lv: simd::Level,
        s: &[f32; N],
        t: &[f32; N],
    ) -> [u32; N] {
        let l = &self.levels[0];
        let Texels::Rgba8(v) = &l.img.texels else {
            return [0; N];
        };
        let (w, h) = (l.size[0], l.size[1]);
        let i = nearest_axis(s, w, l.sizef[0], self.wrap[0]);
        let j = nearest_axis(t, h, l.sizef[1], self.wrap[1]);
        fetch(lv, v.as_chunks::<4>().0, w, &i, &j)
    }

    /// Level `l` read at (s, t) with filter `f` per lane (`Sampler::filter` for two
    /// dimensions without borders), in texel slots (those `source` does not read: 0).
    #[inline(always)]
    fn filter<const N: usize>(
        &self,
        lv: simd::Level,
        l: &Level,
        f: Filter,
        s: &[f32; N],
        t: &[f32; N],
    ) -> Lanes4<N> {
        let Texels::Rgba8(v) = &l.img.texels else {
            return [[0.0; N]; 4];
        };
        let v = v.as_chunks::<4>().0;
        let (w, h) = (l.size[0], l.size[1]);
        match f {
            Filter::Nearest => {
                let i = nearest_axis(s, w, l.sizef[0], self.wrap[0]);
                let j = nearest_axis(t, h, l.sizef[1], self.wrap[1]);
                unorm(&fetch(lv, v, w, &i, &j), &self.slots)
            }
            Filter::Linear => {
                let (i0, i1, a) = linear_axis(s, w, l.sizef[0], self.wrap[0]);
                let (j0, j1, b) = linear_axis(t, h, l.sizef[1], self.wrap[1]);
                // Mostly i1 = i0 + 1 in every lane (no lane at a wrapped or clamped edge):
                // then each row's two texels are neighbours in memory, read as pairs (at
                // the levels whose gathers read pairs faster; elsewhere the check only costs).
                let mut split = !simd::gathers_pairs(lv) as i32;
                if split == 0 {
                    for k in 0..N {
                        split |= i1[k] ^ i0[k].wrapping_add(1);
                    }
                }
                let ((t00, t10), (t01, t11)) = if split == 0 {
                    (
                        fetch_pairs(lv, v, w, &i0, &j0),
                        fetch_pairs(lv, v, w, &i0, &j1),
                    )
                } else {
                    (
                        (fetch(lv, v, w, &i0, &j0), fetch(lv, v, w, &i1, &j0)),
                        (fetch(lv, v, w, &i0, &j1), fetch(lv, v, w, &i1, &j1)),
                    )
                };
                let mut out = [[0f32; N]; 4];
                for ch in 0..4 {
                    if !self.slots[ch] {
                        continue;
                    }
                    let sh = 8 * ch as u32;
                    let u = |t: u32| ((t >> sh) & 0xff) as f32 * K;
                    for k in 0..N {
                        // lerp4(lerp4(t00, t10, a), lerp4(t01, t11, a), b) of unorm4 texels.
                        let (a00, a10) = (u(t00[k]), u(t10[k]));
                        let (a01, a11) = (u(t01[k]), u(t11[k]));
                        let lo = a00 + (a10 - a00) * a[k];
                        let hi = a01 + (a11 - a01) * a[k];
                        out[ch][k] = lo + (hi - lo) * b[k];
                    }
                }
                out
            }
        }
    }

    /// Filtered slots to the source colour (`sample::source_color`).
    #[inline(always)]
    fn source<const N: usize>(&self, s: Lanes4<N>) -> Lanes4<N> {
        let [r, g, b, a] = s;
        match self.base {
            BaseFormat::Alpha => [[0.0; N], [0.0; N], [0.0; N], a],
            BaseFormat::Luminance => [r, r, r, [1.0; N]],
            BaseFormat::LuminanceAlpha => [r, r, r, a],
            BaseFormat::Intensity => [r; 4],
            BaseFormat::Rgb => [r, g, b, [1.0; N]],
            BaseFormat::Rgba | BaseFormat::Depth => s,
        }
    }

    /// The texture function on fragment colours `cf` with source colours `cs`, clamped to
    /// [0, 1] (`env::apply` for REPLACE, MODULATE and DECAL on the first unit).
    #[inline(always)]
    pub fn apply<const N: usize>(&self, cf: &Lanes4<N>, cs: &Lanes4<N>) -> Lanes4<N> {
        let mut out = self.apply_unclamped(cf, cs);
        for ch in 0..4 {
            for j in 0..N {
                out[ch][j] = out[ch][j].clamp(0.0, 1.0);
            }
        }
        out
    }

    /// `apply` without the final clamp, for callers that convert straight to unorm8 with
    /// `fragment::to_u8` (which clamps, NaN to 0, as `apply`'s clamp then `to_u8` does).
    #[inline(always)]
    pub fn apply_unclamped<const N: usize>(&self, cf: &Lanes4<N>, cs: &Lanes4<N>) -> Lanes4<N> {
        let (tc, ta) = (
            super::env::has_color(self.base),
            super::env::has_alpha(self.base),
        );
        let mut out = *cf;
        match self.mode {
            GL_REPLACE => {
                for ch in 0..4 {
                    if (ch < 3 && tc) || (ch == 3 && ta) {
                        out[ch] = cs[ch];
                    }
                }
            }
            GL_MODULATE => {
                for ch in 0..4 {
                    if (ch < 3 && tc) || (ch == 3 && ta) {
                        for j in 0..N {
                            out[ch][j] = cf[ch][j] * cs[ch][j];
                        }
                    }
                }
            }
            _ => match self.base {
                // DECAL (undefined for the other formats: the fragment passes unchanged).
                BaseFormat::Rgb => out[..3].copy_from_slice(&cs[..3]),
                BaseFormat::Rgba => {
                    for ch in 0..3 {
                        for j in 0..N {
                            let sa = cs[3][j];
                            out[ch][j] = cf[ch][j] * (1.0 - sa) + cs[ch][j] * sa;
                        }
                    }
                }
                _ => {}
            },
        }
        out
    }
}

/// All ones when `b`, else zero: a lane mask.
#[inline(always)]
fn mask(b: bool) -> u32 {
    (b as u32).wrapping_neg()
}

/// Whether some lane of `m` is on.
#[inline(always)]
fn any<const N: usize>(m: &[u32; N]) -> bool {
    // One array compare: a fold compiled to piecewise reloads of the stored mask, which
    // stall on store forwarding (`raster::kernel_lanes::any`).
    *m != [0; N]
}

/// Copies the lanes of `r` on in `on` into `out` (by bits: a blend, so the loop vectorizes).
/// Blocks mostly lie within one level and one filter: when every lane or none is on, the
/// whole copy (or nothing) is the same result without the per-lane blend.
#[inline(always)]
fn select<const N: usize>(out: &mut Lanes4<N>, r: &Lanes4<N>, on: &[u32; N]) {
    if *on == [!0; N] {
        *out = *r;
        return;
    }
    if !any(on) {
        return;
    }
    for ch in 0..4 {
        for j in 0..N {
            let (a, b) = (out[ch][j].to_bits(), r[ch][j].to_bits());
            out[ch][j] = f32::from_bits((b & on[j]) | (a & !on[j]));
        }
    }
}

/// The smallest and largest value of `d` over the lanes on in `on` (some lane is on).
#[inline(always)]
fn lane_range<const N: usize>(d: &[usize; N], on: &[u32; N]) -> (usize, usize) {
    let (mut lo, mut hi) = (usize::MAX, 0);
    for j in 0..N {
        let (l, h) = if on[j] != 0 {
            (d[j], d[j])
        } else {
            (usize::MAX, 0)
        };
        lo = lo.min(l);
        hi = hi.max(h);
    }
    (lo.min(hi), hi)
}

/// NEAREST texel indices along one axis (`sample::nearest_index`), with the wrap mode and,
/// for REPEAT, whether the size is a power of two decided once per call: the power-of-two
/// loop is `ifloor` and a mask, which vectorizes (a per-lane branch to `rem_euclid` would
/// keep the whole loop scalar).
#[inline(always)]
fn nearest_axis<const N: usize>(c: &[f32; N], n: i32, nf: f32, wrap: u32) -> [i32; N] {
    let mut o = [0i32; N];
    if wrap == GL_REPEAT && sample::is_pow2(n) {
        let m = n - 1;
        for j in 0..N {
            o[j] = sample::ifloor(c[j] * nf) & m;
        }
    } else if wrap == GL_REPEAT {
        for j in 0..N {
            o[j] = sample::nearest_index(c[j], n, nf, GL_REPEAT);
        }
    } else {
        for j in 0..N {
            o[j] = sample::nearest_index(c[j], n, nf, GL_CLAMP_TO_EDGE);
        }
    }
    o
}

/// LINEAR texel indices and weights along one axis (`sample::linear_indices`), decided per
/// call like `nearest_axis`.
#[inline(always)]
fn linear_axis<const N: usize>(
    c: &[f32; N],
    n: i32,
    nf: f32,
    wrap: u32,
) -> ([i32; N], [i32; N], [f32; N]) {
    let (mut i0, mut i1, mut a) = ([0i32; N], [0i32; N], [0f32; N]);
    if wrap == GL_REPEAT && sample::is_pow2(n) {
        let m = n - 1;
        for j in 0..N {
            let (i, f) = sample::split(c[j] * nf - 0.5);
            (i0[j], i1[j], a[j]) = (i & m, i.wrapping_add(1) & m, f);
        }
    } else if wrap == GL_REPEAT {
        for j in 0..N {
            (i0[j], i1[j], a[j]) = sample::linear_indices(c[j], n, nf, GL_REPEAT);
        }
    } else {
        for j in 0..N {
            (i0[j], i1[j], a[j]) = sample::linear_indices(c[j], n, nf, GL_CLAMP_TO_EDGE);
        }
    }
    (i0, i1, a)
}

/// The RGBA8 texels at (i, j) of a level `w` texels wide (indices are inside the level).
#[inline(always)]
fn fetch<const N: usize>(
    level: simd::Level,
    v: &[[u8; 4]],
    w: i32,
    i: &[i32; N],
    j: &[i32; N],
) -> [u32; N] {
    simd::gather_words(level, v, &texel_index(w, i, j))
}

/// The indices of the texels (i, j) of a level `w` texels wide.
#[inline(always)]
fn texel_index<const N: usize>(w: i32, i: &[i32; N], j: &[i32; N]) -> [u32; N] {
    let mut idx = [0u32; N];
    for k in 0..N {
        idx[k] = (i[k] + j[k] * w) as u32;
    }
    idx
}

/// `(fetch(i, j), fetch(i + 1, j))`, for indices i + 1 inside the level's rows.
#[inline(always)]
fn fetch_pairs<const N: usize>(
    level: simd::Level,
    v: &[[u8; 4]],
    w: i32,
    i: &[i32; N],
    j: &[i32; N],
) -> ([u32; N], [u32; N]) {
    simd::gather_word_pairs(level, v, &texel_index(w, i, j))
}

/// Texels as floats in [0, 1] per channel (`sample::unorm4`), of the slots `slots` reads
/// (the others 0).
#[inline(always)]
fn unorm<const N: usize>(t: &[u32; N], slots: &[bool; 4]) -> Lanes4<N> {
    let mut out = [[0f32; N]; 4];
    for ch in 0..4 {
        if !slots[ch] {
            continue;
        }
        for k in 0..N {
            out[ch][k] = ((t[k] >> (8 * ch)) & 0xff) as f32 * K;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::sample::{ifloor, log2};

    #[test]
    fn unorm8_texels_convert_back_to_themselves() {
        // What `FastTex::copied_bits` relies on.
        for u in 0..=255u32 {
            assert_eq!(crate::fragment::to_u8(u as f32 * super::K), u);
        }
    }

    #[test]
    fn log2_is_close_to_the_exact_value() {
        assert_eq!(log2(0.0), f32::NEG_INFINITY);
        assert_eq!(log2(-0.0), f32::NEG_INFINITY);
        assert_eq!(log2(f32::INFINITY), f32::INFINITY);
        assert!(log2(f32::NAN).is_nan() && log2(-1.0).is_nan());
        for e in -149i32..128 {
            let bits = if e < -126 {
                1 << (e + 149)
            } else {
                ((e + 127) as u32) << 23
            };
            let x = f32::from_bits(bits);
            assert_eq!(log2(x), e as f32, "2^{e}");
        }
        // Every 257th bit pattern of the positive finite numbers.
        for bits in (1..0x7f80_0000u32).step_by(257) {
            let x = f32::from_bits(bits);
            let want = (x as f64).log2();
            let err = (log2(x) as f64 - want).abs() / want.abs().max(1.0);
            assert!(
                err < 2e-7,
                "log2({x:e}) = {} (want {want}, error {err:e})",
                log2(x)
            );
        }
    }

    /// What `ifloor` must equal, for every input: the floor of x clamped to
    /// [-(2^31 - 128), 2^31 - 128], minus one below that range; NaN: the lower end.
    fn reference(x: f32) -> i32 {
        const END: f32 = 2_147_483_520.0;
        if x.is_nan() {
            return -(END as i32);
        }
        (x.clamp(-END, END) as f64).floor() as i32 - (x < -END) as i32
    }

    #[test]
    fn ifloor_is_the_clamped_floor() {
        let special = [
            0.0,
            -0.0,
            0.5,
            -0.5,
            -1.0,
            1e-40,
            -1e-40,
            2_147_483_520.0,
            2_147_483_648.0,
            -2_147_483_520.0,
            -2_147_483_648.0,
            -2_147_483_904.0,
            1e20,
            -1e20,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
            f32::MAX,
            f32::MIN,
        ];
        for x in special {
            assert_eq!(ifloor(x), reference(x), "{x}");
        }
        // Every 4099th bit pattern: all exponents, signs and NaN payloads.
        for bits in (0..=u32::MAX).step_by(4099) {
            let x = f32::from_bits(bits);
            assert_eq!(ifloor(x), reference(x), "{bits:#x}");
        }
    }
}
