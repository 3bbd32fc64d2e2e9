//! Fast kernels for the common states: no texture, fog, colour sum, alpha/stencil test,
//! blending, logic op or stipple, all colour channels written into one buffer, depth test
//! off or any of the 8 functions with or without depth writes, flat or smooth (and
//! perspective-correct) colour. A small key of that state (`FastKey`, computed once per run
//! of triangles) picks a monomorphized kernel; everything else takes the generic path, which
//! gives the same pixels.
//!
//! Why runs: a tile's consecutive triangles with the same state are drawn by one kernel call
//! (`draw_run`), so the SIMD dispatch, the state checks and taking the tile's buffers happen
//! once per run instead of once per triangle, which dominates for small triangles.
//!
//! Kernels work on blocks of LANES pixels with plain lane arrays, compiled per SIMD level
//! through `simd::Level::dispatch`: narrow triangles (at most LANES pixels wide in the tile) in
//! blocks of 8x2 pixels placed at their bounding box, with per-lane integer edge tests
//! (i32, the edge values are small there) and whole blocks outside an edge skipped; wider ones
//! by row spans (exact integer spans, `TileTri::span`) in blocks of 16x1. Every lane does the
//! same f32 operations in the same order as the generic path for depth and perspective-correct
//! colour, and affine colour is exact fixed point (`setup::FixedPlane`: the block's value plus
//! a per-lane offset made once per triangle), so the block shape, the path and the SIMD level
//! never change a bit. Masks are all-ones words built by integer arithmetic (no boolean
//! vectors, which compilers pack and unpack around every use).

#![allow(clippy::needless_range_loop)] // lane loops index several arrays alike

use super::setup::{FixedPlane, TriSetup};
use super::tile_tri::{BlockFn, TilePlane, TileTri};
use super::{BinEntry, RenderState};
use crate::enums::*;
use crate::fragment::to_u8;
use crate::framebuffer::{Tile, TILE_SIZE};

/// Pixels processed together (one AVX-512 register of f32).
pub const LANES: usize = 16;

/// Whether any lane of `m` is set, as a fold: here, in the small-triangle blocks, the array
/// comparison `kernel_lanes::any` uses compiles to a call of `bcmp` per block (the bench
/// `immediate` was 18-32% slower with it; `kernel_ops`, whose masks are stored and reloaded,
/// is faster with the comparison).
#[inline(always)]
fn any_lane(m: &[u32; LANES]) -> bool {
    m.iter().fold(0, |a, &v| a | v) != 0
}

/// Width of the blocks narrow triangles are drawn in (LANES / NARROW_W rows).
const NARROW_W: usize = 8;

/// Depth comparison as a const-generic parameter: 0 = depth test off.
const D_OFF: u32 = 0;

/// The depth test, folded at compile time for a const function.
#[inline(always)]
fn depth_pass<const DF: u32>(z: u32, d: u32) -> bool {
    crate::compare::compare(DF, z, d)
}

/// All ones when a < b, for a, b below 2^31 (the sign of the difference): lane masks by
/// integer arithmetic instead of comparisons, which compilers turn into boolean vectors
/// and pack and unpack around every use.
#[inline(always)]
fn lt_mask(a: i32, b: i32) -> u32 {
    (a.wrapping_sub(b) >> 31) as u32
}

/// All ones when lo <= v < hi, for values far from the i32 limits.
#[inline(always)]
fn in_mask(v: i32, lo: i32, hi: i32) -> u32 {
    !((v.wrapping_sub(lo) | (hi - 1).wrapping_sub(v)) >> 31) as u32
}

/// The depth test as a lane mask (all ones: pass). z <= zmax < 2^24 and the buffer holds
/// values up to its depth_max (every writer clamps), so the ordered functions can use the
/// sign of the difference; the others compare.
#[inline(always)]
fn depth_mask<const DF: u32>(z: u32, d: u32) -> u32 {
    let (z, d) = (z as i32, d as i32);
    match DF {
        GL_LESS => lt_mask(z, d),
        GL_LEQUAL => !lt_mask(d, z),
        GL_GREATER => lt_mask(d, z),
        GL_GEQUAL => !lt_mask(z, d),
        _ => (depth_pass::<DF>(z as u32, d as u32) as u32).wrapping_neg(),
    }
}

/// What selects a fast kernel for a state: the colour buffer drawn into, the depth function
/// (D_OFF: no test), depth writes and the depth buffer's largest value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FastKey {
    pub(super) buf: usize,
    pub(super) df: u32,
    pub(super) dw: bool,
    pub(super) zmax: u32,
}

/// The fast kernels' key for this state, None when it needs the generic path.
pub fn fast_key(st: &RenderState, t: &Tile) -> Option<FastKey> {
    if st.texture.is_some() {
        return None;
    }
    key_any_texture(st, t)
}

/// The key for this state's buffers and depth test when everything but texturing allows a
/// fast kernel (the textured kernel, `kernel_tex`, checks the texturing).
pub(super) fn key_any_texture(st: &RenderState, t: &Tile) -> Option<FastKey> {
    let simple = !st.color_sum
        && st.fog.is_none()
        && st.alpha_test.is_none()
        && (st.stencil.is_none() || st.stencil_bits == 0)
        && st.blend.is_none()
        && st.logic_op.is_none()
        && st.polygon_stipple.is_none()
        && st.color_mask == [true; 4]
        && st.depth_bits <= 24;
    if !simple {
        return None;
    }
    let buf = match (st.draw_front, st.draw_back && !t.color[1].is_empty()) {
        (true, false) => 0,
        (false, true) => 1,
        _ => return None,
    };
    let df = match st.depth_func {
        Some(f) if st.depth_bits > 0 => f,
        _ => D_OFF,
    };
    let whole = |v: &Vec<u32>| v.len() == TILE_SIZE * TILE_SIZE;
    if !whole(&t.color[buf]) || (df != D_OFF && !whole(&t.depth)) {
        return None;
    }
    Some(FastKey {
        buf,
        df,
        dw: df != D_OFF && st.depth_mask,
        zmax: crate::framebuffer::FramebufferConfig {
            depth_bits: st.depth_bits,
            ..Default::default()
        }
        .depth_max(),
    })
}

/// Draws the triangles of `items` (bin entries of triangles in `tris`, all binned with the
/// state `key` was made for) into `t`; returns the fragments that passed the depth test.
pub fn draw_run(
    st: &RenderState,
    key: FastKey,
    tris: &[Option<TriSetup>],
    items: &[BinEntry],
    t: &mut Tile,
) -> u64 {
    macro_rules! go {
        ($df:expr) => {
            if key.dw {
                st.level.dispatch(Run::<$df, true> {
                    key,
                    tris,
                    items,
                    tile: t,
                })
            } else {
                st.level.dispatch(Run::<$df, false> {
                    key,
                    tris,
                    items,
                    tile: t,
                })
            }
        };
    }
    match key.df {
        GL_LESS => go!(GL_LESS),
        GL_LEQUAL => go!(GL_LEQUAL),
        GL_GREATER => go!(GL_GREATER),
        GL_GEQUAL => go!(GL_GEQUAL),
        GL_EQUAL => go!(GL_EQUAL),
        GL_NOTEQUAL => go!(GL_NOTEQUAL),
        GL_NEVER => go!(GL_NEVER),
        GL_ALWAYS => go!(GL_ALWAYS),
        _ => go!(D_OFF),
    }
}

/// DF: depth function (0: off); DW: depth writes.
struct Run<'a, const DF: u32, const DW: bool> {
    key: FastKey,
    tris: &'a [Option<TriSetup>],
    items: &'a [BinEntry],
    tile: &'a mut Tile,
}

/// A tile buffer as a `TileBuf`, None when it is not a whole tile.
fn as_buf(v: &mut [u32]) -> Option<&mut TileBuf> {
    v.try_into().ok()
}

/// One triangle's planes relative to the tile's first pixel, and the constants of a kernel.
#[derive(Clone, Copy)]
struct Planes {
    z: TilePlane,
    /// Perspective-correct colour (SHADE 2).
    color: [TilePlane; 4],
    w: TilePlane,
    /// Affine colour (SHADE 1).
    fixed: [FixedPlane; 4],
    flat: u32,
    zmax: u32,
}

/// A tile's buffer of one kind, as a fixed-size array so that row accesses inside it need
/// no bounds checks (`row_index`).
type TileBuf = [u32; TILE_SIZE * TILE_SIZE];

/// The buffers a kernel writes, borrowed from the tile while it runs.
struct Bufs<'a> {
    color: &'a mut TileBuf,
    /// Present when the kernel tests depth (`fast_key` checked its size).
    depth: Option<&'a mut TileBuf>,
    /// The tile's lower-left pixel.
    x0: i32,
    y0: i32,
    /// Fragments that passed, per lane (summed once per run: a per-block horizontal sum
    /// costs more than the block's shading; a lane counts at most one per block, and a run
    /// has far fewer than 2^32 blocks).
    passed: [u32; LANES],
}

impl<const DF: u32, const DW: bool> simd::Kernel for Run<'_, DF, DW> {
    type Output = u64;

    #[inline(always)]
    fn run(self) -> u64 {
        let t = self.tile;
        let (tx1, ty1) = (t.x0 + t.w as i32, t.y0 + t.h as i32);
        let (x0, y0, w, h) = (t.x0, t.y0, t.w, t.h);
        let Tile { color, depth, .. } = t;
        let Some(color) = as_buf(&mut color[self.key.buf]) else {
            unreachable!("fast_key checks the colour buffer's size");
        };
        let depth = if DF != D_OFF {
            let Some(d) = as_buf(depth) else {
                unreachable!("fast_key checks the depth buffer's size");
            };
            Some(d)
        } else {
            None
        };
        let mut b = Bufs {
            color,
            depth,
            x0,
            y0,
            passed: [0; LANES],
        };
        let tile_rect = (x0, y0, w, h);
        for e in self.items {
            let Some(tri) = &self.tris[e.item as usize] else {
                continue;
            };
            // Small triangles need no per-tile edge classification: their box in the tile.
            let (rect, tt) = if tri.small {
                let r = [
                    tri.bbox[0].max(b.x0),
                    tri.bbox[1].max(b.y0),
                    tri.bbox[2].min(tx1),
                    tri.bbox[3].min(ty1),
                ];
                if r[0] >= r[2] || r[1] >= r[3] {
                    continue;
                }
                (r, None)
            } else {
                let Some(tt) = TileTri::new_in(tri, tile_rect) else {
                    continue;
                };
                ([tt.x0, tt.y0, tt.x1, tt.y1], (!tt.narrow).then_some(tt))
            };
            let tp = |p| TilePlane::new(p, b.x0, b.y0);
            let persp = tri.w.is_some() && tri.flat.is_none();
            let p = Planes {
                z: if DF != D_OFF {
                    tp(&tri.z)
                } else {
                    TilePlane::default()
                },
                color: if persp {
                    let c = &tri.color;
                    [tp(&c[0]), tp(&c[1]), tp(&c[2]), tp(&c[3])]
                } else {
                    Default::default()
                },
                w: tri.w.as_ref().filter(|_| persp).map(tp).unwrap_or_default(),
                fixed: tri.fixed,
                flat: tri.flat.map(crate::fragment::pack).unwrap_or(0),
                zmax: self.key.zmax,
            };
            let tt = tt.as_ref();
            match (tri.flat.is_some(), tri.w.is_some()) {
                (true, _) => triangle::<DF, DW, 0>(&p, tri, rect, tt, &mut b),
                (false, false) => triangle::<DF, DW, 1>(&p, tri, rect, tt, &mut b),
                (false, true) => triangle::<DF, DW, 2>(&p, tri, rect, tt, &mut b),
            };
        }
        b.passed.iter().map(|&n| n as u64).sum()
    }
}

/// Lane j's column and row inside a block BW pixels wide.
#[inline(always)]
fn lane_xy<const BW: usize>(j: usize) -> (i32, i32) {
    ((j % BW) as i32, (j / BW) as i32)
}

/// Lane j's column (`X`) and row (`Y`) inside a block BW pixels wide, as constant arrays
/// (`lane_xy`), so that per-lane offsets are one vector multiply-add.
struct LaneXY<const BW: usize>;

impl<const BW: usize> LaneXY<BW> {
    /// `X` and `Y` as values the compiler does not see through: with the constants visible,
    /// it folds every lane's multiplication into its own scalar instruction (a product by 0,
    /// 1, 2, ... each) instead of one vector multiply for all lanes. Same values, so the
    /// same offsets; only the instructions differ.
    #[inline(always)]
    fn opaque() -> ([i32; LANES], [i32; LANES]) {
        std::hint::black_box((Self::X, Self::Y))
    }

    const X: [i32; LANES] = {
        let mut a = [0; LANES];
        let mut j = 0;
        while j < LANES {
            a[j] = (j % BW) as i32;
            j += 1;
        }
        a
    };
    const Y: [i32; LANES] = {
        let mut a = [0; LANES];
        let mut j = 0;
        while j < LANES {
            a[j] = (j / BW) as i32;
            j += 1;
        }
        a
    };
}

/// Each fixed-point colour channel's offset in lane j of a block BW pixels wide from the
/// block's first pixel (the same integers however the lanes are grouped: exact arithmetic).
/// Plain loops rather than `map`, whose closure is not always inlined.
#[inline(always)]
fn color_offsets<const BW: usize>(f: &[FixedPlane; 4]) -> [[i32; LANES]; 4] {
    let (lx, ly) = LaneXY::<BW>::opaque();
    let mut out = [[0i32; LANES]; 4];
    for (o, p) in out.iter_mut().zip(f) {
        for j in 0..LANES {
            o[j] =
                p.dx.wrapping_mul(lx[j])
                    .wrapping_add(p.dy.wrapping_mul(ly[j]));
        }
    }
    out
}

/// Draws one triangle's part in the tile: the rectangle `rect` (x0, y0, x1, y1 exclusive)
/// by per-lane edge tests when `spans` is None (narrow parts: in blocks of 4x4 pixels when
/// the rectangle is at most 4 wide, else 8x2), else by row spans. SHADE: 0 flat, 1 smooth,
/// 2 smooth with perspective division.
#[inline(always)]
fn triangle<const DF: u32, const DW: bool, const SHADE: u8>(
    p: &Planes,
    tri: &TriSetup,
    rect: [i32; 4],
    spans: Option<&TileTri>,
    b: &mut Bufs,
) {
    match spans {
        None if rect[2] - rect[0] <= 4 => narrow::<4, 4, DF, DW, SHADE>(p, tri, rect, b),
        None => narrow::<NARROW_W, { LANES / NARROW_W }, DF, DW, SHADE>(p, tri, rect, b),
        Some(tt) => wide::<DF, DW, SHADE>(p, tt, b),
    }
}

/// A narrow part in blocks of BW x R pixels placed at the rectangle's corner, with per-lane
/// integer edge tests.
#[inline(always)]
fn narrow<const BW: usize, const R: usize, const DF: u32, const DW: bool, const SHADE: u8>(
    p: &Planes,
    tri: &TriSetup,
    rect: [i32; 4],
    b: &mut Bufs,
) {
    const { assert!(BW * R == LANES) };
    let [x0, y0, x1, y1] = rect;
    let co = if SHADE == 1 {
        color_offsets::<BW>(&p.fixed)
    } else {
        [[0; LANES]; 4]
    };
    // Per-lane offsets of each edge's value from the block's first pixel.
    // (A plain loop: `map`'s closure is not always inlined.)
    let (lx, ly) = LaneXY::<BW>::opaque();
    let mut offs = [[0i32; LANES]; 3];
    for (o, e) in offs.iter_mut().zip(&tri.edges) {
        let (a, eb) = (e.a as i32, e.b as i32);
        for j in 0..LANES {
            o[j] = a * lx[j] + eb * ly[j];
        }
    }
    // The edges' a, b, c in i32 (wrapping: c may not fit, but every value at a pixel within
    // 8 of the box does, `TileTri::narrow`, and wrapping i32 arithmetic gives the low 32
    // bits of the exact i64 value, so the same value).
    let e = &tri.edges;
    let ew = [
        (e[0].a as i32, e[0].b as i32, e[0].c as i32),
        (e[1].a as i32, e[1].b as i32, e[1].c as i32),
        (e[2].a as i32, e[2].b as i32, e[2].c as i32),
    ];
    // Blocks start at the box's corner, moved back inside the tile where they would
    // cross its right or top side (lanes outside the box are masked off).
    let (xmax, ymax) = (
        b.x0 + (TILE_SIZE - BW) as i32,
        b.y0 + (TILE_SIZE - R) as i32,
    );
    let mut by = y0;
    while by < y1 {
        let sy = by.min(ymax);
        let (ylo, yhi) = (by - sy, y1 - sy);
        let mut bx = x0;
        while bx < x1 {
            let sx = bx.min(xmax);
            let (xlo, xhi) = (bx - sx, x1 - sx);
            let mut m = [!0u32; LANES];
            // Lanes outside the box need masking only where the write rectangle cut
            // it (`TriSetup::clipped`) or the block was moved back over pixels drawn
            // by its neighbour; elsewhere the edge tests reject them.
            if tri.clipped || xlo > 0 || ylo > 0 {
                for j in 0..LANES {
                    let (lx, ly) = lane_xy::<BW>(j);
                    m[j] = in_mask(lx, xlo, xhi) & in_mask(ly, ylo, yhi);
                }
            }
            for (&(a, eb, c), o) in ew.iter().zip(&offs) {
                // Fits i32: `TileTri::narrow`.
                let e0 = a
                    .wrapping_mul(sx)
                    .wrapping_add(eb.wrapping_mul(sy))
                    .wrapping_add(c);
                for j in 0..LANES {
                    m[j] &= !(e0.wrapping_add(o[j]) >> 31) as u32;
                }
            }
            if any_lane(&m) {
                block::<BW, R, DF, DW, SHADE>(p, &co, sx, sy, &m, b);
            }
            bx += BW as i32;
        }
        by += R as i32;
    }
}

/// A wide part by exact row spans (stepped from row to row), in blocks of LANES x 1.
#[inline(always)]
fn wide<const DF: u32, const DW: bool, const SHADE: u8>(p: &Planes, tt: &TileTri, b: &mut Bufs) {
    let co = if SHADE == 1 {
        color_offsets::<LANES>(&p.fixed)
    } else {
        [[0; LANES]; 4]
    };
    let x0 = b.x0;
    tt.for_each_block::<LANES, _, _>(x0, b, &Wide::<DF, DW, SHADE> { p: *p, co });
}

/// What `wide`'s blocks read: the planes and the affine colour's lane offsets.
struct Wide<const DF: u32, const DW: bool, const SHADE: u8> {
    p: Planes,
    co: [[i32; LANES]; 4],
}

impl<const DF: u32, const DW: bool, const SHADE: u8> BlockFn<Wide<DF, DW, SHADE>> for Bufs<'_> {
    /// A block of LANES x 1 with the lanes outside [lo, hi) masked off.
    #[inline(always)]
    fn block(&mut self, w: &Wide<DF, DW, SHADE>, start: i32, py: i32, lo: i32, hi: i32) {
        let mut m = [0u32; LANES];
        for j in 0..LANES {
            m[j] = in_mask(j as i32, lo, hi);
        }
        block::<LANES, 1, DF, DW, SHADE>(&w.p, &w.co, start, py, &m, self);
    }
}

/// Index in a `TileBuf` of the first of BW pixels in row `row` from column `col` of the
/// tile; for a block of R rows at most TILE_SIZE - R and columns at most TILE_SIZE - BW (the
/// clamps change no valid position, and let the compiler see that every access of the
/// block is inside the buffer).
#[inline(always)]
fn row_index<const BW: usize, const R: usize>(row: usize, r: usize, col: usize) -> usize {
    (row.min(TILE_SIZE - R) + r) * TILE_SIZE + col.min(TILE_SIZE - BW)
}

/// The block's BW x R pixels of `buf` whose first pixel is at tile row `row`, column `col`.
#[inline(always)]
fn load<const BW: usize, const R: usize>(buf: &TileBuf, row: usize, col: usize) -> [u32; LANES] {
    let mut out = [0u32; LANES];
    for r in 0..R {
        let i = row_index::<BW, R>(row, r, col);
        out[r * BW..(r + 1) * BW].copy_from_slice(&buf[i..i + BW]);
    }
    out
}

/// Writes the block's pixels back (see `load`).
#[inline(always)]
fn store<const BW: usize, const R: usize>(
    buf: &mut TileBuf,
    row: usize,
    col: usize,
    v: &[u32; LANES],
) {
    for r in 0..R {
        let i = row_index::<BW, R>(row, r, col);
        buf[i..i + BW].copy_from_slice(&v[r * BW..(r + 1) * BW]);
    }
}

/// A plane's value in every lane of a block: (base + dy * row) + dx * column, relative to
/// the tile; the row part is computed once per row of the block.
#[inline(always)]
fn eval<const BW: usize, const R: usize>(
    t: &TilePlane,
    rx: &[f32; BW],
    ry: &[f32; R],
) -> [f32; LANES] {
    let mut out = [0f32; LANES];
    for r in 0..R {
        let row = t.base + t.dy * ry[r];
        for c in 0..BW {
            out[r * BW + c] = row + t.dx * rx[c];
        }
    }
    out
}

/// Depth-tests, shades and writes the block of BW x R pixels whose first pixel is window
/// (sx, sy), for the lanes set in `m` (all-ones words, so selects are bit operations),
/// counting the lanes that pass in `b.passed`; a block no lane of which passes the depth test
/// is not shaded. Values are the generic path's: depth and
/// perspective-correct colour (base + dy * row) + dx * column relative to the tile (for depth
/// buffers of at most 24 bits), affine colour the fixed-point plane at the block's first pixel
/// plus the lane's offset `co`.
#[inline(always)]
fn block<const BW: usize, const R: usize, const DF: u32, const DW: bool, const SHADE: u8>(
    p: &Planes,
    co: &[[i32; LANES]; 4],
    sx: i32,
    sy: i32,
    m: &[u32; LANES],
    b: &mut Bufs,
) {
    let (cx, cy) = (sx - b.x0, sy - b.y0);
    let rx: [f32; BW] = std::array::from_fn(|c| (cx + c as i32) as f32);
    let ry: [f32; R] = std::array::from_fn(|r| (cy + r as i32) as f32);
    let (row, col) = (cy as usize, cx as usize);
    let mut m = *m;
    // Depth first: a block whose depth test fails everywhere (the hidden side of a mesh)
    // needs no colour.
    let mut zs = [0u32; LANES];
    let mut dep = [0u32; LANES];
    if DF != D_OFF {
        let zmax = p.zmax as f32;
        let v = eval(&p.z, &rx, &ry);
        for j in 0..LANES {
            // = depth_value: rounded to nearest as `depth_to_fixed` does (glClear, pixel
            // paths); from 2^23 up every f32 is a whole number already and adding 0.5 would
            // round again. Truncating min(v, zmax) equals min(trunc(v), zmax) for integer zmax.
            let half = if v[j] < 8_388_608.0 { 0.5 } else { 0.0 };
            zs[j] = simd::f32_to_u32_clamped(v[j] + half, zmax);
        }
        if let Some(depth) = b.depth.as_deref() {
            dep = load::<BW, R>(depth, row, col);
            for j in 0..LANES {
                m[j] &= depth_mask::<DF>(zs[j], dep[j]);
            }
        }
        if !any_lane(&m) {
            return;
        }
    }
    let mut cs = [p.flat; LANES];
    if SHADE == 1 {
        let f = &p.fixed;
        let base = [
            f[0].at(sx, sy),
            f[1].at(sx, sy),
            f[2].at(sx, sy),
            f[3].at(sx, sy),
        ];
        let u = |ch: usize, j: usize| FixedPlane::unorm8(base[ch].wrapping_add(co[ch][j]));
        for j in 0..LANES {
            cs[j] = u(0, j) | u(1, j) << 8 | u(2, j) << 16 | u(3, j) << 24;
        }
    }
    if SHADE == 2 {
        let wv = eval(&p.w, &rx, &ry);
        let mut inv = [1f32; LANES];
        for j in 0..LANES {
            inv[j] = 1.0 / wv[j];
        }
        let chan = |ch: usize| {
            let v = eval(&p.color[ch], &rx, &ry);
            let mut out = [0u32; LANES];
            for j in 0..LANES {
                out[j] = to_u8(v[j] * inv[j]);
            }
            out
        };
        let (r, g, bl, a) = (chan(0), chan(1), chan(2), chan(3));
        for j in 0..LANES {
            cs[j] = r[j] | g[j] << 8 | bl[j] << 16 | a[j] << 24;
        }
    }
    if DF != D_OFF && DW {
        if let Some(depth) = b.depth.as_deref_mut() {
            for j in 0..LANES {
                dep[j] = (zs[j] & m[j]) | (dep[j] & !m[j]);
            }
            store::<BW, R>(depth, row, col, &dep);
        }
    }
    let mut col_v = load::<BW, R>(b.color, row, col);
    for j in 0..LANES {
        col_v[j] = (cs[j] & m[j]) | (col_v[j] & !m[j]);
        b.passed[j] = b.passed[j].wrapping_sub(m[j]);
    }
    store::<BW, R>(b.color, row, col, &col_v);
}

#[cfg(test)]
#[path = "kernel_tests.rs"]
mod tests;
