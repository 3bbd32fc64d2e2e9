//! The fragment stage: texturing hook, colour sum and fog (spec 3.8.13, 3.9, 3.10), then the
//! per-fragment operations in the spec's order (4.1): pixel ownership and scissor (done by
//! the rasterizer, which only visits pixels of `RenderState::write_rect`), alpha test,
//! stencil test, depth test, blending, dithering (a no-op at 8 bits per channel, spec 4.1.9,
//! like Mesa), logic op and the colour/depth/stencil masks. Owner: raster.
//!
//! This is the generic path, correct for every state (lines, points and pixel operations use
//! it; triangles only in tiles whose buffers are not whole); the rasterizer's block kernels
//! (`raster::kernel`, `kernel_tex`, and `kernel_ops` for every fragment-operation state)
//! run the same operations lane-wise and must give the same pixels.

pub mod blend;
pub mod fog;
pub mod logic;
pub mod stencil;

use crate::compare::compare;
use crate::framebuffer::Tile;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::render_state::RenderState;

/// The interpolated attributes of one fragment, before texturing.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Attrs {
    pub color: [f32; 4],
    pub secondary: [f32; 4],
    pub fog: f32,
    pub tex: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub tex_ddx: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub tex_ddy: [[f32; 4]; MAX_TEXTURE_UNITS],
}

/// Converts a colour component to 8 bits (spec 2.14.9: round(c * 255), clamped).
#[inline(always)]
pub fn to_u8(c: f32) -> u32 {
    // Round to nearest (even) by adding 2^23: the integer lands in the low mantissa bits.
    // A bit cast, so it vectorizes at every SIMD level (NaN gives 0 through the clamp's max).
    #[allow(clippy::manual_clamp)] // clamp would keep NaN
    let v = c.max(0.0).min(1.0) * 255.0;
    (v + 8_388_608.0).to_bits() & 0x1ff
}

/// `v as f32 / 255.0` for v in 0..=255 (a unorm8 value as a colour component), bit for
/// bit, without the division: kernels convert four channels of every fragment this way, and
/// a vector division costs ~10 times a multiply. The product by 1/255 is the correctly
/// rounded quotient, or one ulp above it exactly when v's mantissa is at least 1.5 (its bit
/// 22 set) and v is not 255 (where both are 1.0); that ulp is taken off (checked for every v
/// by `unorm8_f32_is_the_quotient`). Integer operations only, so it vectorizes at every SIMD
/// level. Bits of v above 8 must be clear.
#[inline(always)]
pub fn unorm8_f32(v: u32) -> f32 {
    let x = v as i32 as f32;
    let p = x * (1.0 / 255.0);
    let over = (x.to_bits() >> 22) & 1 & (v != 255) as u32;
    f32::from_bits(p.to_bits() - over)
}

/// Packs a colour into the framebuffer's RGBA8 word.
#[inline(always)]
pub fn pack(c: [f32; 4]) -> u32 {
    to_u8(c[0]) | to_u8(c[1]) << 8 | to_u8(c[2]) << 16 | to_u8(c[3]) << 24
}

/// Unpacks an RGBA8 word into floats in [0,1].
#[inline]
pub fn unpack(p: u32) -> [f32; 4] {
    p.to_le_bytes().map(|b| b as f32 / 255.0)
}

/// Texture application, colour sum and fog: the fragment's colour before the per-fragment
/// operations.
pub fn shade(st: &RenderState, a: &Attrs) -> [f32; 4] {
    let mut c = a.color;
    if let Some(t) = &st.texture {
        c = t.apply(c, &a.tex, &a.tex_ddx, &a.tex_ddy);
    }
    if st.color_sum {
        for (ci, si) in c.iter_mut().zip(&a.secondary).take(3) {
            *ci = (*ci + si).clamp(0.0, 1.0);
        }
    }
    if let Some(f) = &st.fog {
        fog::apply(f, &mut c, a.fog);
    }
    c
}

/// Runs the per-fragment operations for a fragment at window (x, y) inside `tile` with
/// depth-buffer value `z` and colour `color`. Returns whether it passed the depth test
/// (what occlusion queries count).
pub fn process(st: &RenderState, t: &mut Tile, x: i32, y: i32, z: u32, color: [f32; 4]) -> bool {
    let i = t.index(x, y);
    if let Some((func, r)) = st.alpha_test {
        // Spec 4.1.4: the reference and the fragment's alpha are both compared as 8-bit
        // fixed-point values (as llvmpipe does: a ramp's alpha of 128/255 fails GREATER 0.5).
        if !compare(func, to_u8(color[3]), to_u8(r)) {
            return false;
        }
    }
    let stencil = if st.stencil_bits > 0 {
        st.stencil
    } else {
        None
    };
    if let Some(s) = &stencil {
        let m = s.value_mask & 0xff;
        let r = s.reference.clamp(0, 255) as u32;
        if !compare(s.func, r & m, t.stencil[i] as u32 & m) {
            t.stencil[i] = stencil::apply(s.fail, t.stencil[i], s.reference, s.write_mask);
            return false;
        }
    }
    let depth_func = if st.depth_bits > 0 {
        st.depth_func
    } else {
        None
    };
    if let Some(f) = depth_func {
        if !compare(f, z, t.depth[i]) {
            if let Some(s) = &stencil {
                t.stencil[i] = stencil::apply(s.zfail, t.stencil[i], s.reference, s.write_mask);
            }
            return false;
        }
        if st.depth_mask {
            t.depth[i] = z;
        }
    }
    if let Some(s) = &stencil {
        t.stencil[i] = stencil::apply(s.zpass, t.stencil[i], s.reference, s.write_mask);
    }
    write_color(st, t, i, color);
    true
}

/// The write mask of the colour mask as bits of the RGBA8 word.
#[inline]
pub fn color_write_mask(st: &RenderState) -> u32 {
    let mut m = 0;
    for (ch, &on) in st.color_mask.iter().enumerate() {
        if on {
            m |= 0xff << (8 * ch);
        }
    }
    m
}

/// Blending or logic op, then the colour mask, into every colour buffer drawn.
fn write_color(st: &RenderState, t: &mut Tile, i: usize, color: [f32; 4]) {
    let wmask = color_write_mask(st);
    if wmask == 0 {
        return;
    }
    let fill = if st.alpha_bits == 0 { 0xff00_0000 } else { 0 };
    let src = color.map(|c| c.clamp(0.0, 1.0));
    for (b, on) in [st.draw_front, st.draw_back].into_iter().enumerate() {
        if !on || t.color[b].is_empty() {
            continue;
        }
        let dst = t.color[b][i] | fill;
        let new = if let Some(op) = st.logic_op {
            logic::logic_op(op, pack(src), dst)
        } else if let Some(bl) = &st.blend {
            blend::blend_packed(bl, src, dst)
        } else {
            pack(src)
        };
        t.color[b][i] = (dst & !wmask) | (new & wmask);
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn unorm8_f32_is_the_quotient() {
        for v in 0..=255u32 {
            let want = v as f32 / 255.0;
            assert_eq!(super::unorm8_f32(v).to_bits(), want.to_bits(), "{v}");
        }
    }

    /// The block kernel (`kernel_ops`) leaves this round trip out for affine colours.
    #[test]
    fn to_u8_inverts_unorm8_f32() {
        for v in 0..=255u32 {
            assert_eq!(super::to_u8(super::unorm8_f32(v)), v);
        }
    }

    #[test]
    fn unorm8_f32_at_every_simd_level() {
        struct Conv;
        impl simd::Kernel for Conv {
            type Output = Vec<u32>;
            #[inline(always)]
            fn run(self) -> Vec<u32> {
                let mut v = [0u32; 256];
                for (i, x) in v.iter_mut().enumerate() {
                    *x = super::unorm8_f32(i as u32).to_bits();
                }
                v.to_vec()
            }
        }
        let want: Vec<u32> = (0..=255u32).map(|v| (v as f32 / 255.0).to_bits()).collect();
        for l in simd::Level::available() {
            assert_eq!(l.dispatch(Conv), want, "{l:?}");
        }
    }
}
