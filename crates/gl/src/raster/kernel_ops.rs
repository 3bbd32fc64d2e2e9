//! The block kernel for every triangle state the other fast kernels (`kernel`, `kernel_tex`)
//! leave out: fog (spec 3.10), colour sum (3.9), polygon stipple (3.5.5), the alpha, stencil
//! and depth tests (4.1.4-4.1.6), blending (4.1.7), logic op (4.1.10), partial colour masks,
//! front and back buffers together (4.2.1-4.2.2), depth buffers of any size, and any texturing:
//! one unit `texture::fast::FastTex` describes is sampled lane-wise, any other stage (several
//! units, cube maps, 1D/3D, other texture functions) through `TextureStage::apply` per lane.
//!
//! Why: the generic path (`tile_tri::generic` + `fragment::shade` + `fragment::process`)
//! costs ~150-430 instructions per fragment, with Option checks and mode matches per
//! fragment; states real programs use all the time (blending, fog, alpha test, stencil)
//! ran 5 to 15 times slower than llvmpipe through it. This kernel draws each tile's run of
//! triangles with one state by exact row spans (`tile_tri::Spans`) in blocks of LANES pixels
//! of a row, with every mode chosen once per block and lane loops compiled per SIMD level
//! (`simd::Level::dispatch`).
//!
//! The pixels are the generic path's, at every SIMD level: each lane evaluates the same f32
//! expressions in the same order as `tile_tri::generic` (depth through
//! `tile_tri::depth_value`, attributes through 1/w, texture derivatives by the same finite
//! differences), then `fragment::shade`'s texturing, colour sum and fog (`fog::apply_lanes`,
//! bit-identical to `fog::apply`), then `fragment::process`'s operations in its order:
//! alpha test, stencil test, depth test, stencil and depth updates
//! (`stencil::stencil_depth_lanes`), blending or logic op (`blend::blend_lanes`,
//! `logic::logic_lanes`) and the colour mask into each buffer drawn. The only reordering is
//! invisible: without an alpha test the stencil and depth tests (which do not read the
//! colour) run before shading, so blocks that fail them are never shaded. An affine primary
//! colour (`Shade::Fixed`) with no texture, colour sum or fog skips the f32 round trip: its
//! interpolated unorm8 values are what `to_u8` would give back (`to_u8_inverts_unorm8_f32`),
//! so the alpha test and the colour words read them directly, and f32 lanes are made from
//! them only for blending, except for the two most common blend states, which
//! `blend::blend_unorm8_lanes` computes from the unorm8 values in integers (same bits).

#![allow(clippy::needless_range_loop)] // lane loops index several arrays alike

use super::kernel::LANES;
use super::kernel_tex::lanes::{self, any, inv_w, lanes, mul, Lanes, Mask, Shade};
use super::setup::{FixedPlane, TriSetup};
use super::tile_tri::{BlockFn, TilePlane, TileTri};
use super::{BinEntry, RenderState, StencilState};
use crate::enums::*;
use crate::fragment::{self, blend, fog, logic, stencil, to_u8, unorm8_f32};
use crate::framebuffer::{Tile, TILE_SIZE};
use crate::limits::MAX_TEXTURE_UNITS;
use crate::texture::fast::{FastTex, Lanes4};

/// What the kernel needs to know of a state and a tile's buffers, made once per run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OpsKey {
    /// The depth buffer's largest value.
    zmax: u32,
    /// The depth function and whether depth is written, when the depth test is on.
    depth: Option<(u32, bool)>,
    /// The stencil test, when on (and the framebuffer has stencil bits).
    stencil: Option<StencilState>,
    /// The colour mask as bits of the RGBA8 word.
    wmask: u32,
    /// Alpha forced to one in the destination when the framebuffer has no alpha bits.
    fill: u32,
    /// The front and back colour buffers written.
    bufs: [bool; 2],
}

/// The kernel's key for this state in tile `t`, None when a buffer the state reads or
/// writes is not a whole tile (the generic path draws it then).
pub fn ops_key(st: &RenderState, t: &Tile) -> Option<OpsKey> {
    #[cfg(test)]
    if st.generic_only {
        return None;
    }
    let whole = |n: usize| n == TILE_SIZE * TILE_SIZE;
    let depth = st
        .depth_func
        .filter(|_| st.depth_bits > 0)
        .map(|f| (f, st.depth_mask));
    let stencil = st.stencil.filter(|_| st.stencil_bits > 0);
    if (depth.is_some() && !whole(t.depth.len())) || (stencil.is_some() && !whole(t.stencil.len()))
    {
        return None;
    }
    let bufs = [
        st.draw_front && !t.color[0].is_empty(),
        st.draw_back && !t.color[1].is_empty(),
    ];
    if (0..2).any(|b| bufs[b] && !whole(t.color[b].len())) {
        return None;
    }
    let wmask = fragment::color_write_mask(st);
    Some(OpsKey {
        zmax: crate::framebuffer::FramebufferConfig {
            depth_bits: st.depth_bits,
            ..Default::default()
        }
        .depth_max(),
        depth,
        stencil,
        wmask,
        fill: if st.alpha_bits == 0 { 0xff00_0000 } else { 0 },
        bufs: if wmask == 0 { [false; 2] } else { bufs },
    })
}

/// Draws the triangles of `items` (bin entries of `tris`, binned with the state `key` was
/// made for by `ops_key`) into `t`; returns the fragments that passed every test (what
/// occlusion queries count).
pub fn draw_run(
    st: &RenderState,
    key: OpsKey,
    tris: &[Option<TriSetup>],
    items: &[BinEntry],
    t: &mut Tile,
) -> u64 {
    let tex = match &st.texture {
        None => Tex::None,
        Some(stage) => match stage.fast() {
            Some(f) if st.tex_units == 1 << f.unit => Tex::Fast(f),
            _ => Tex::Generic,
        },
    };
    st.level.dispatch(Run {
        st,
        tex,
        key,
        tris,
        items,
        tile: t,
    })
}

/// How fragments are textured.
#[derive(Clone, Copy)]
enum Tex<'a> {
    None,
    /// Lane-wise by `FastTex` (one unit).
    Fast(&'a FastTex),
    /// Per lane by the stage itself (`fragment::shade`'s call).
    Generic,
}

struct Run<'a> {
    st: &'a RenderState,
    tex: Tex<'a>,
    key: OpsKey,
    tris: &'a [Option<TriSetup>],
    items: &'a [BinEntry],
    tile: &'a mut Tile,
}

/// One triangle's planes relative to the tile's first pixel.
struct Planes {
    z: TilePlane,
    /// 1/w when perspective-correct.
    w: Option<TilePlane>,
    shade: Shade,
    /// Secondary colour, fog coordinate and texture coordinates (times 1/w), made only for
    /// what the state uses; None when the triangle has no extra planes (they read as 0).
    extra: Option<Extra>,
}

#[derive(Default)]
struct Extra {
    secondary: [TilePlane; 4],
    fog: TilePlane,
    tex: [[TilePlane; 4]; MAX_TEXTURE_UNITS],
}

/// What the blocks of a run share: the buffers taken out of the tile and the state.
struct Ctx<'a> {
    st: &'a RenderState,
    tex: Tex<'a>,
    key: OpsKey,
    color: [Vec<u32>; 2],
    depth: Vec<u32>,
    stencil: Vec<u8>,
    x0: i32,
    y0: i32,
    /// Fragments that passed, per lane (summed once per run, as `kernel` counts them: a
    /// horizontal sum per block compiled to a scalar extract and add per lane).
    passed: [u32; LANES],
}

impl simd::Kernel for Run<'_> {
    type Output = u64;

    #[inline(always)]
    fn run(self) -> u64 {
        let st = self.st;
        let t = self.tile;
        let mut c = Ctx {
            st,
            tex: self.tex,
            key: self.key,
            color: [
                std::mem::take(&mut t.color[0]),
                std::mem::take(&mut t.color[1]),
            ],
            depth: std::mem::take(&mut t.depth),
            stencil: std::mem::take(&mut t.stencil),
            x0: t.x0,
            y0: t.y0,
            passed: [0; LANES],
        };
        let tile_rect = (t.x0, t.y0, t.w, t.h);
        for e in self.items {
            let Some(tri) = &self.tris[e.item as usize] else {
                continue;
            };
            let Some(tt) = TileTri::new_in(tri, tile_rect) else {
                continue;
            };
            let p = planes(st, tri, c.x0, c.y0);
            let x0 = c.x0;
            tt.for_each_block::<LANES, _, _>(x0, &mut c, &p);
        }
        t.color = c.color;
        t.depth = c.depth;
        t.stencil = c.stencil;
        c.passed.iter().map(|&n| n as u64).sum()
    }
}

/// The planes of `tri` the state reads, relative to the tile whose first pixel is (x0, y0).
fn planes(st: &RenderState, tri: &TriSetup, x0: i32, y0: i32) -> Planes {
    let tp = |p| TilePlane::new(p, x0, y0);
    let w = tri.w.as_ref().map(tp);
    let extra = tri.extra.as_deref().map(|e| {
        let mut x = Extra::default();
        if st.color_sum {
            x.secondary = e.secondary.each_ref().map(tp);
        }
        if st.fog.is_some() {
            x.fog = tp(&e.fog);
        }
        if st.texture.is_some() {
            for u in 0..MAX_TEXTURE_UNITS {
                if st.tex_units & (1 << u) != 0 {
                    x.tex[u] = e.tex[u].each_ref().map(tp);
                }
            }
        }
        x
    });
    Planes {
        z: tp(&tri.z),
        w,
        shade: Shade::new(tri, x0, y0),
        extra,
    }
}

/// `incoming func stored` per lane as all-ones words (`compare::compare`, with the function
/// chosen once).
#[inline(always)]
fn cmp_lanes<T: PartialOrd + Copy, const N: usize>(func: u32, a: &[T; N], b: &[T; N]) -> [u32; N] {
    macro_rules! by {
        ($op:tt) => {{
            let mut o = [0u32; N];
            for j in 0..N {
                o[j] = ((a[j] $op b[j]) as u32).wrapping_neg();
            }
            o
        }};
    }
    match func {
        GL_NEVER => [0; N],
        GL_LESS => by!(<),
        GL_EQUAL => by!(==),
        GL_LEQUAL => by!(<=),
        GL_GREATER => by!(>),
        GL_NOTEQUAL => by!(!=),
        GL_GEQUAL => by!(>=),
        _ => [!0; N],
    }
}

impl BlockFn<Planes> for Ctx<'_> {
    #[inline(always)]
    fn block(&mut self, p: &Planes, start: i32, py: i32, lo: i32, hi: i32) {
        block(self, p, start, py, lo, hi)
    }
}

/// Draws the pixels [lo, hi) of the block of LANES pixels of row `py` starting at window
/// column `start`.
#[inline(always)]
fn block(c: &mut Ctx, p: &Planes, start: i32, py: i32, lo: i32, hi: i32) {
    let ry = (py - c.y0) as f32;
    let cx = start - c.x0;
    let rx = lanes::columns(cx);
    let mut m = [0u32; LANES];
    for j in 0..LANES {
        m[j] = (((lo <= j as i32) & ((j as i32) < hi)) as u32).wrapping_neg();
    }
    if let Some(rows) = &c.st.polygon_stipple {
        let bits = rows[(py & 31) as usize];
        for j in 0..LANES {
            let px = start + j as i32;
            m[j] &= ((bits >> (31 - (px & 31))) & 1).wrapping_neg();
        }
        if !any(&m) {
            return;
        }
    }
    let i0 = (py - c.y0) as usize * TILE_SIZE + cx as usize;
    let mut zs = [0u32; LANES];
    if c.key.depth.is_some() {
        zs = lanes::depth(&lanes(&p.z, ry, &rx), c.key.zmax);
    }
    let writes = c.key.bufs[0] | c.key.bufs[1];
    // An affine primary colour that nothing changes reaches the tests and the buffers as the
    // unorm8 values it is interpolated as: `to_u8(unorm8_f32(v))` is v, so the f32 round
    // trip is left out (and the f32 lanes are made only for blending).
    let plain = matches!(c.tex, Tex::None) && !c.st.color_sum && c.st.fog.is_none();
    let fixed = match &p.shade {
        Shade::Fixed(fx) if plain => Some(fx),
        _ => None,
    };
    #[inline(always)]
    fn colour(
        c: &Ctx,
        p: &Planes,
        fixed: Option<&[FixedPlane; 4]>,
        (start, py, ry, rx): (i32, i32, f32, &Lanes),
        m: &Mask,
    ) -> Frags {
        match fixed {
            Some(fx) => {
                let u = [
                    lanes::fixed_u8(&fx[0], start, py),
                    lanes::fixed_u8(&fx[1], start, py),
                    lanes::fixed_u8(&fx[2], start, py),
                    lanes::fixed_u8(&fx[3], start, py),
                ];
                let mut f = [[0.0; LANES]; 4];
                let float_blend =
                    c.st.blend
                        .as_ref()
                        .is_some_and(|b| blend::unorm8_form(b).is_none());
                if float_blend && c.st.logic_op.is_none() {
                    f = [
                        unorm8_lanes(&u[0]),
                        unorm8_lanes(&u[1]),
                        unorm8_lanes(&u[2]),
                        unorm8_lanes(&u[3]),
                    ];
                }
                Frags {
                    packed: pack_lanes(&u),
                    alpha: u[3],
                    f,
                    unorm8: true,
                }
            }
            None => {
                let f = shade(c, p, start, py, ry, rx, m);
                let u = [
                    to_u8_lanes(&f[0]),
                    to_u8_lanes(&f[1]),
                    to_u8_lanes(&f[2]),
                    to_u8_lanes(&f[3]),
                ];
                Frags {
                    packed: pack_lanes(&u),
                    alpha: u[3],
                    f,
                    unorm8: false,
                }
            }
        }
    }
    let at = (start, py, ry, &rx);
    let col = match c.st.alpha_test {
        None => {
            // The tests do not read the colour: run them first and shade what passes.
            m = stencil_depth(c, &m, &zs, i0);
            if !any(&m) {
                return;
            }
            if !writes {
                count(c, &m);
                return;
            }
            colour(c, p, fixed, at, &m)
        }
        Some((func, r)) => {
            let col = colour(c, p, fixed, at, &m);
            // As 8-bit fixed-point values (spec 4.1.4, `fragment::process`).
            let pass = cmp_lanes(func, &col.alpha, &[to_u8(r); LANES]);
            for j in 0..LANES {
                m[j] &= pass[j];
            }
            if !any(&m) {
                return;
            }
            m = stencil_depth(c, &m, &zs, i0);
            if !any(&m) {
                return;
            }
            col
        }
    };
    if writes {
        write_color(c, &col, &m, i0);
    }
    count(c, &m);
}

/// A block's fragment colours, in the forms the operations read.
struct Frags {
    /// As RGBA8 words (`fragment::pack`).
    packed: [u32; LANES],
    /// Alpha as unorm8 (what the alpha test compares).
    alpha: [u32; LANES],
    /// As f32 lanes (what blending reads); only made when blending, and not when the
    /// colours are `unorm8` and the blend state has `blend::unorm8_form`.
    f: Lanes4<LANES>,
    /// Whether the colours are unorm8 values (f32 lanes `unorm8_f32` of `packed`).
    unorm8: bool,
}

/// `to_u8` of every lane.
#[inline(always)]
fn to_u8_lanes(f: &Lanes) -> [u32; LANES] {
    let mut o = [0u32; LANES];
    for j in 0..LANES {
        o[j] = to_u8(f[j]);
    }
    o
}

/// `unorm8_f32` of every lane.
#[inline(always)]
fn unorm8_lanes(u: &[u32; LANES]) -> Lanes {
    let mut o = [0f32; LANES];
    for j in 0..LANES {
        o[j] = unorm8_f32(u[j]);
    }
    o
}

/// Four unorm8 channels as RGBA8 words.
#[inline(always)]
fn pack_lanes(u: &[[u32; LANES]; 4]) -> [u32; LANES] {
    let mut o = [0u32; LANES];
    for j in 0..LANES {
        o[j] = u[0][j] | u[1][j] << 8 | u[2][j] << 16 | u[3][j] << 24;
    }
    o
}

/// Counts the lanes set in `m` into `c.passed`.
#[inline(always)]
fn count(c: &mut Ctx, m: &Mask) {
    for j in 0..LANES {
        c.passed[j] = c.passed[j].wrapping_sub(m[j]);
    }
}

/// The stencil and depth tests and updates of the lanes `m` at tile index `i0`; returns the
/// lanes that pass both.
#[inline(always)]
fn stencil_depth(c: &mut Ctx, m: &Mask, zs: &[u32; LANES], i0: usize) -> Mask {
    match (&c.key.stencil, c.key.depth) {
        (None, None) => *m,
        (None, Some((func, write))) => {
            let Some(d) = c.depth[i0..].first_chunk_mut::<LANES>() else {
                unreachable!("ops_key checks the depth buffer's size");
            };
            let pass = cmp_lanes(func, zs, d);
            let mut out = *m;
            for j in 0..LANES {
                out[j] &= pass[j];
            }
            if write {
                // Made whole, then stored: merged in place, the loop compiled to scalar
                // loads and stores (a sixth of the blend workload's time).
                let mut nd = *d;
                for j in 0..LANES {
                    nd[j] = (zs[j] & out[j]) | (nd[j] & !out[j]);
                }
                *d = nd;
            }
            out
        }
        (Some(s), depth) => {
            let Some(sb) = c.stencil[i0..].first_chunk_mut::<LANES>() else {
                unreachable!("ops_key checks the stencil buffer's size");
            };
            let mut none = [0u32; LANES];
            let d = match depth {
                Some(_) => match c.depth[i0..].first_chunk_mut::<LANES>() {
                    Some(d) => d,
                    None => unreachable!("ops_key checks the depth buffer's size"),
                },
                None => &mut none,
            };
            stencil::stencil_depth_lanes(s, depth, m, zs, sb, d)
        }
    }
}

/// The fragments' colours after texturing, colour sum and fog (`fragment::shade`); lanes
/// outside `m` may hold anything.
#[inline(always)]
fn shade(c: &Ctx, p: &Planes, start: i32, py: i32, ry: f32, rx: &Lanes, m: &Mask) -> Lanes4<LANES> {
    let inv = inv_w(&p.w, ry, rx);
    let sh = &p.shade;
    let mut cf: Lanes4<LANES> = [
        sh.channel(0, start, py, ry, rx, &inv),
        sh.channel(1, start, py, ry, rx, &inv),
        sh.channel(2, start, py, ry, rx, &inv),
        sh.channel(3, start, py, ry, rx, &inv),
    ];
    match c.tex {
        Tex::None => {}
        Tex::Fast(fast) => match &p.extra {
            Some(x) => {
                let [sp, tp, _, qp] = &x.tex[fast.unit];
                let tc = lanes::tex_coords(fast, [sp, tp, qp], &p.w, ry, rx, &inv);
                let cs = fast.sample_at(c.st.level, &tc.s, &tc.t, &tc.lod);
                cf = fast.apply(&cf, &cs);
            }
            None => generic_tex(c, p, ry, rx, m, &mut cf),
        },
        Tex::Generic => generic_tex(c, p, ry, rx, m, &mut cf),
    }
    if c.st.color_sum {
        for ch in 0..3 {
            let s = attr(p, |x| &x.secondary[ch], ry, rx, &inv);
            for j in 0..LANES {
                cf[ch][j] = (cf[ch][j] + s[j]).clamp(0.0, 1.0);
            }
        }
    }
    if let Some(f) = &c.st.fog {
        let coord = attr(p, |x| &x.fog, ry, rx, &inv);
        if let Some(rgb) = cf.first_chunk_mut::<3>() {
            fog::apply_lanes(f, rgb, &coord);
        }
    }
    cf
}

/// The attribute `pl` of the extra planes times 1/w, 0 without them.
#[inline(always)]
fn attr(p: &Planes, pl: impl Fn(&Extra) -> &TilePlane, ry: f32, rx: &Lanes, inv: &Lanes) -> Lanes {
    match &p.extra {
        Some(x) => mul(&lanes(pl(x), ry, rx), inv),
        None => [0.0; LANES],
    }
}

/// Textures the lanes `m` of `cf` one at a time through the stage (`fragment::shade`'s
/// call), with `tile_tri::generic`'s coordinates and finite differences for every unit on.
fn generic_tex(c: &Ctx, p: &Planes, ry: f32, rx: &Lanes, m: &Mask, cf: &mut Lanes4<LANES>) {
    let Some(stage) = &c.st.texture else {
        return;
    };
    let mut tex = [[0f32; 4]; MAX_TEXTURE_UNITS];
    let mut ddx = tex;
    let mut ddy = tex;
    for j in 0..LANES {
        if m[j] == 0 {
            continue;
        }
        if let Some(x) = &p.extra {
            let rx = rx[j];
            for (u, tu) in x.tex.iter().enumerate() {
                if c.st.tex_units & (1 << u) == 0 {
                    continue;
                }
                let at = |dxp: f32, dyp: f32| {
                    let iw =
                        p.w.as_ref()
                            .map(|w| 1.0 / (w.row(ry + dyp) + w.dx * (rx + dxp)))
                            .unwrap_or(1.0);
                    tu.each_ref()
                        .map(|p| (p.row(ry + dyp) + p.dx * (rx + dxp)) * iw)
                };
                let c0 = at(0.0, 0.0);
                let c1 = at(1.0, 0.0);
                let c2 = at(0.0, 1.0);
                tex[u] = c0;
                ddx[u] = [0, 1, 2, 3].map(|i| c1[i] - c0[i]);
                ddy[u] = [0, 1, 2, 3].map(|i| c2[i] - c0[i]);
            }
        }
        let v = stage.apply([cf[0][j], cf[1][j], cf[2][j], cf[3][j]], &tex, &ddx, &ddy);
        for ch in 0..4 {
            cf[ch][j] = v[ch];
        }
    }
}

/// Blending or logic op, then the colour mask, into every colour buffer drawn, for the
/// lanes `m` (`fragment::process`'s colour writes).
#[inline(always)]
fn write_color(c: &mut Ctx, col: &Frags, m: &Mask, i0: usize) {
    let (wmask, fill) = (c.key.wmask, c.key.fill);
    let src = col.packed;
    for b in 0..2 {
        if !c.key.bufs[b] {
            continue;
        }
        let Some(buf) = c.color[b][i0..].first_chunk_mut::<LANES>() else {
            unreachable!("ops_key checks the colour buffer's size");
        };
        let mut dst = [0u32; LANES];
        for j in 0..LANES {
            dst[j] = buf[j] | fill;
        }
        let new = if let Some(op) = c.st.logic_op {
            logic::logic_lanes(op, &src, &dst)
        } else if let Some(bl) = &c.st.blend {
            match blend::unorm8_form(bl).filter(|_| col.unorm8) {
                // The same bits in integer arithmetic (`blend_unorm8_lanes`).
                Some(src_alpha) => blend::blend_unorm8_lanes(src_alpha, &src, &dst),
                None => blend::blend_lanes(bl, &col.f, &dst),
            }
        } else {
            src
        };
        for j in 0..LANES {
            let v = (dst[j] & !wmask) | (new[j] & wmask);
            buf[j] = (v & m[j]) | (buf[j] & !m[j]);
        }
    }
}

#[cfg(test)]
#[path = "kernel_ops_tests.rs"]
mod tests;
