//! The lane-wise forms used by the block kernels (`blend_lanes`, `blend_packed`,
//! `logic_lanes`, `stencil_depth_lanes`) give, bit for bit, what the scalar definitions and
//! the per-fragment path give, for random states and inputs: every factor, equation, constant
//! colour, logic op, comparison function, stencil op, mask and reference, colours outside
//! [0,1] and NaN.

use super::super::{blend, blend::*, logic::*, pack, process, stencil::*, unpack};
use crate::framebuffer::{Framebuffer, FramebufferConfig};
use crate::render_state::{BlendState, RenderState, StencilState};
use proptest::prelude::*;

const LANES: usize = 16;

/// Every blend factor, and one glBlendFunc never sets (the scalar path treats it as GL_ZERO).
const FACTORS: [u32; 16] = {
    let mut f = [0x1234; 16];
    let mut i = 0;
    while i < blend::FACTORS.len() {
        f[i] = blend::FACTORS[i];
        i += 1;
    }
    f
};

const EQUATIONS: [u32; 5] = [
    GL_FUNC_ADD,
    GL_FUNC_SUBTRACT,
    GL_FUNC_REVERSE_SUBTRACT,
    GL_MIN,
    GL_MAX,
];

const FUNCS: [u32; 9] = [
    GL_NEVER,
    GL_LESS,
    GL_EQUAL,
    GL_LEQUAL,
    GL_GREATER,
    GL_NOTEQUAL,
    GL_GEQUAL,
    GL_ALWAYS,
    // Never set by the state setters; the scalar path treats it as GL_ALWAYS.
    0x1234,
];

fn one_of(v: &'static [u32]) -> impl Strategy<Value = u32> {
    proptest::sample::select(v)
}

/// Colour components as fragments carry them: mostly in [0,1], some outside, exact
/// multiples of 1/255, and the odd special value.
fn component() -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => 0f32..=1.0,
        2 => (0u32..=255).prop_map(|b| b as f32 / 255.0),
        2 => -0.5f32..1.5,
        1 => proptest::sample::select(&[
            0.0f32, -0.0, 1.0, f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.5, 1e-30
        ][..]),
    ]
}

/// A constant colour as glBlendColor leaves it (clamped to [0,1]).
fn constant() -> impl Strategy<Value = f32> {
    prop_oneof![
        3 => 0f32..=1.0,
        1 => proptest::sample::select(&[0.0f32, 1.0, 0.5][..]),
    ]
}

fn blend_state() -> impl Strategy<Value = BlendState> {
    (
        [
            one_of(&FACTORS),
            one_of(&FACTORS),
            one_of(&FACTORS),
            one_of(&FACTORS),
        ],
        one_of(&EQUATIONS),
        [constant(), constant(), constant(), constant()],
    )
        .prop_map(
            |([src_rgb, dst_rgb, src_alpha, dst_alpha], equation, color)| BlendState {
                src_rgb,
                dst_rgb,
                src_alpha,
                dst_alpha,
                equation,
                color,
            },
        )
}

fn keep_or_any() -> impl Strategy<Value = u32> {
    prop_oneof![Just(GL_KEEP), one_of(&EVERY_OP)]
}

fn stencil_state() -> impl Strategy<Value = StencilState> {
    (
        one_of(&FUNCS),
        prop_oneof![-3i32..260, Just(i32::MIN), Just(i32::MAX)],
        prop_oneof![Just(!0u32), any::<u32>(), 0u32..4],
        // Often KEEP for the failures: stencil_depth_lanes has a path for (KEEP, KEEP, op).
        (keep_or_any(), keep_or_any(), one_of(&EVERY_OP)),
        prop_oneof![Just(!0u32), any::<u32>(), Just(0)],
    )
        .prop_map(
            |(func, reference, value_mask, (fail, zfail, zpass), write_mask)| StencilState {
                func,
                reference,
                value_mask,
                fail,
                zfail,
                zpass,
                write_mask,
            },
        )
}

/// Small values (so that equal and neighbouring values are common) or any value.
fn small_or_any<T: Arbitrary + From<u8>>() -> impl Strategy<Value = T> {
    prop_oneof![
        (0u8..4).prop_map(T::from),
        (252u8..=255).prop_map(T::from),
        any::<T>()
    ]
}

fn lanes<T: std::fmt::Debug, S: Strategy<Value = T>>(s: S) -> impl Strategy<Value = [T; LANES]> {
    proptest::collection::vec(s, LANES).prop_map(|v| v.try_into().unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn blend_lanes_is_the_scalar_blend(
        b in blend_state(),
        src in [lanes(component()), lanes(component()), lanes(component()), lanes(component())],
        dst in lanes(prop_oneof![any::<u32>(), Just(0), Just(!0)]),
    ) {
        let got = blend_lanes(&b, &src, &dst);
        for l in 0..LANES {
            let s = [0, 1, 2, 3].map(|ch| src[ch][l].clamp(0.0, 1.0));
            let want = pack(blend(&b, s, unpack(dst[l])));
            prop_assert_eq!(got[l], want, "lane {} src {:?} dst {:#x}", l, s, dst[l]);
            let one = blend_packed(&b, [0, 1, 2, 3].map(|ch| src[ch][l]), dst[l]);
            prop_assert_eq!(one, want, "blend_packed, lane {}", l);
        }
        // Another lane count gives the same lanes.
        let four: [[f32; 4]; 4] = src.map(|c| [c[0], c[1], c[2], c[3]]);
        let got4 = blend_lanes(&b, &four, &[dst[0], dst[1], dst[2], dst[3]]);
        prop_assert_eq!(&got4[..], &got[..4]);
    }

    #[test]
    fn logic_lanes_is_the_scalar_logic_op(
        op in GL_CLEAR..=GL_SET + 1,
        src in lanes(any::<u32>()),
        dst in lanes(any::<u32>()),
    ) {
        let got = logic_lanes(op, &src, &dst);
        for l in 0..LANES {
            prop_assert_eq!(got[l], logic_op(op, src[l], dst[l]), "op {:#x} lane {}", op, l);
        }
    }

    #[test]
    fn stencil_depth_lanes_is_the_scalar_path(
        s in stencil_state(),
        depth in proptest::option::of((one_of(&FUNCS), any::<bool>())),
        live in lanes(prop_oneof![3 => Just(!0u32), 1 => Just(0)]),
        z in lanes(small_or_any::<u32>().prop_map(|z| z & 0xff_ffff)),
        stencil in lanes(small_or_any::<u8>()),
        depth_buf in lanes(small_or_any::<u32>().prop_map(|z| z & 0xff_ffff)),
    ) {
        let (mut got_s, mut got_d) = (stencil, depth_buf);
        let pass = stencil_depth_lanes(&s, depth, &live, &z, &mut got_s, &mut got_d);

        // fragment::process on a tile row holding the same values, one fragment per live lane.
        let mut fb = Framebuffer::new(FramebufferConfig {
            width: LANES as u32,
            height: 1,
            depth_bits: 24,
            stencil_bits: 8,
            ..Default::default()
        });
        let t = &mut fb.tiles_mut()[0];
        for l in 0..LANES {
            let i = t.index(l as i32, 0);
            t.stencil[i] = stencil[l];
            t.depth[i] = depth_buf[l];
        }
        let st = RenderState {
            depth_bits: 24,
            stencil_bits: 8,
            stencil: Some(s),
            depth_func: depth.map(|(f, _)| f),
            depth_mask: depth.is_some_and(|(_, m)| m),
            color_mask: [false; 4],
            ..Default::default()
        };
        for l in 0..LANES {
            let i = t.index(l as i32, 0);
            let passed = live[l] != 0 && process(&st, t, l as i32, 0, z[l], [0.0; 4]);
            prop_assert_eq!(pass[l], if passed { !0 } else { 0 }, "pass, lane {}", l);
            prop_assert_eq!(got_s[l], t.stencil[i], "stencil, lane {}", l);
            prop_assert_eq!(got_d[l], t.depth[i], "depth, lane {}", l);
        }
    }
}
