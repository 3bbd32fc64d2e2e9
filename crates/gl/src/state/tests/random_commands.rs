//! Property tests: random sequences of state commands never panic, and a command that raises
//! an error leaves the state unchanged (spec 2.5).

use super::*;
use crate::types::{PixelStoreModes, Pixels};
use proptest::prelude::*;

/// Enums near the ones state commands accept, plus arbitrary values.
fn any_enum() -> impl Strategy<Value = u32> {
    prop_oneof![
        0u32..0x20,
        0x0B00u32..0x0D00,
        0x1D00u32..0x1E10,
        0x2100u32..0x2A30,
        0x3000u32..0x3010,
        0x4000u32..0x4010,
        0x8000u32..0x8600,
        any::<u32>(),
    ]
}

fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        -4.0f32..300.0,
        Just(f32::NAN),
        Just(f32::INFINITY),
        Just(0.0),
        any::<f32>()
    ]
}

fn any_params() -> impl Strategy<Value = Params> {
    prop_oneof![
        prop::array::uniform4(any_f32()).prop_map(Params::F),
        prop::array::uniform4(any::<i32>()).prop_map(Params::I),
        prop::array::uniform4(any_enum()).prop_map(|v| Params::I(v.map(|x| x as i32))),
    ]
}

/// Valid unpack modes (what glPixelStore can set) that client pixel data is copied under.
fn any_unpack() -> impl Strategy<Value = PixelStoreModes> {
    (
        any::<bool>(),
        any::<bool>(),
        0i32..40,
        0i32..5,
        0i32..5,
        prop::sample::select(vec![1, 2, 4, 8]),
    )
        .prop_map(
            |(swap_bytes, lsb_first, row_length, skip_rows, skip_pixels, alignment)| {
                PixelStoreModes {
                    swap_bytes,
                    lsb_first,
                    row_length,
                    skip_rows,
                    skip_pixels,
                    alignment,
                    ..Default::default()
                }
            },
        )
}

fn any_command() -> impl Strategy<Value = Command> {
    use Command as C;
    prop_oneof![
        any_enum().prop_map(|cap| C::Enable { cap }),
        any_enum().prop_map(|cap| C::Disable { cap }),
        any_enum().prop_map(|array| C::EnableClientState { array }),
        any_enum().prop_map(|mode| C::MatrixMode { mode }),
        Just(C::PushMatrix),
        Just(C::PopMatrix),
        (any_f32(), any_f32()).prop_map(|(angle, x)| C::Rotate {
            angle,
            x,
            y: 1.0,
            z: 0.0
        }),
        any_enum().prop_map(|texture| C::ActiveTexture { texture }),
        any_enum().prop_map(|texture| C::ClientActiveTexture { texture }),
        (any::<i32>(), any::<i32>()).prop_map(|(w, h)| C::Viewport { x: 0, y: 0, w, h }),
        (any_enum(), any_enum()).prop_map(|(face, mode)| C::PolygonMode { face, mode }),
        any_f32().prop_map(|width| C::LineWidth { width }),
        (any_enum(), any_params()).prop_map(|(pname, params)| C::PointParameter { pname, params }),
        (any_enum(), any_enum(), any_params()).prop_map(|(light, pname, params)| C::Light {
            light,
            pname,
            params
        }),
        (any_enum(), any_enum(), any_params()).prop_map(|(face, pname, params)| C::Material {
            face,
            pname,
            params
        }),
        (any_enum(), any_params()).prop_map(|(pname, params)| C::LightModel { pname, params }),
        (any_enum(), any_params()).prop_map(|(pname, params)| C::Fog { pname, params }),
        (any_enum(), any_enum()).prop_map(|(target, mode)| C::Hint { target, mode }),
        (any_enum(), any_enum(), any_params()).prop_map(|(target, pname, params)| C::TexEnv {
            target,
            pname,
            params
        }),
        (any_enum(), any_enum(), any_params()).prop_map(|(coord, pname, params)| C::TexGen {
            coord,
            pname,
            params
        }),
        (any_enum(), any_f32()).prop_map(|(func, reference)| C::AlphaFunc { func, reference }),
        (any_enum(), any_enum(), any_enum()).prop_map(|(sfail, dpfail, dppass)| C::StencilOp {
            sfail,
            dpfail,
            dppass
        }),
        (any_enum(), any_enum()).prop_map(|(src, dst)| C::BlendFunc { src, dst }),
        any_enum().prop_map(|buf| C::DrawBuffer { buf }),
        any_enum().prop_map(|buf| C::ReadBuffer { buf }),
        any_enum().prop_map(|mask| C::PushAttrib { mask }),
        Just(C::PopAttrib),
        any_enum().prop_map(|mask| C::PushClientAttrib { mask }),
        Just(C::PopClientAttrib),
        (any_enum(), any_f32()).prop_map(|(pname, param)| C::PixelStore { pname, param }),
        (any_enum(), any_f32()).prop_map(|(pname, param)| C::PixelTransfer { pname, param }),
        (any_enum(), prop::collection::vec(any_f32(), 0..20)).prop_map(|(map, values)| {
            C::PixelMap {
                map,
                values: values.into(),
            }
        }),
        (any::<i32>(), any_enum(), any::<i32>(), any::<u64>()).prop_map(
            |(size, ty, stride, offset)| C::VertexPointer {
                size,
                ty,
                stride,
                offset
            }
        ),
        (any_enum(), any::<i32>(), any::<u64>()).prop_map(|(format, stride, offset)| {
            C::InterleavedArrays {
                format,
                stride,
                offset,
            }
        }),
        (
            any_enum(),
            any::<i32>(),
            prop::collection::vec(-2.0f64..2.0, 0..12)
        )
            .prop_map(|(target, order, points)| C::Map1 {
                target,
                u1: 0.0,
                u2: 1.0,
                order,
                points: points.into()
            }),
        (prop::collection::vec(any::<u8>(), 0..200), any_unpack()).prop_map(|(bytes, unpack)| {
            C::PolygonStipple {
                pattern: Pixels {
                    unpack,
                    bytes: bytes.into(),
                },
            }
        }),
        (any_enum(), prop::array::uniform4(-3.0f64..3.0))
            .prop_map(|(plane, eq)| C::ClipPlane { plane, eq }),
        prop::array::uniform6(-3.0f64..3.0).prop_map(|[l, r, b, t, n, f]| C::Frustum {
            l,
            r,
            b,
            t,
            n,
            f
        }),
        prop::array::uniform6(-3.0f64..3.0).prop_map(|[l, r, b, t, n, f]| C::Ortho {
            l,
            r,
            b,
            t,
            n,
            f
        }),
        prop::array::uniform16(any_f32()).prop_map(|m| C::LoadMatrix { m }),
        (any_f32(), any_f32()).prop_map(|(a, b)| C::DepthRange {
            near: a as f64,
            far: b as f64
        }),
        (any_enum(), any::<i32>(), any::<u32>()).prop_map(|(func, reference, mask)| {
            C::StencilFunc {
                func,
                reference,
                mask,
            }
        }),
        any_enum().prop_map(|mode| C::BlendEquation { mode }),
        any_enum().prop_map(|op| C::LogicOp { op }),
        (any::<i32>(), any::<i32>()).prop_map(|(w, h)| C::Scissor { x: -1, y: 2, w, h }),
        (any::<i32>(), any_enum(), any::<i32>()).prop_map(|(size, ty, stride)| C::ColorPointer {
            size,
            ty,
            stride,
            offset: 64
        }),
        (any::<i32>(), any_enum(), any::<i32>()).prop_map(|(size, ty, stride)| {
            C::TexCoordPointer {
                size,
                ty,
                stride,
                offset: 8,
            }
        }),
        (any_enum(), any::<i32>()).prop_map(|(ty, stride)| C::NormalPointer {
            ty,
            stride,
            offset: 4
        }),
        (
            any_enum(),
            -2i32..40,
            -2i32..40,
            prop::collection::vec(-2.0f64..2.0, 0..40)
        )
            .prop_map(|(target, uorder, vorder, points)| C::Map2 {
                target,
                u1: 0.0,
                u2: 1.0,
                uorder,
                v1: 0.0,
                v2: 1.0,
                vorder,
                points: points.into(),
            }),
        (any::<i32>(), any::<i32>()).prop_map(|(un, vn)| C::MapGrid2 {
            un,
            u1: 0.0,
            u2: 1.0,
            vn,
            v1: 0.0,
            v2: 1.0
        }),
        (any_enum(), any_enum()).prop_map(|(light, pname)| C::GetLight { light, pname }),
        (any_enum(), any_enum()).prop_map(|(face, pname)| C::GetMaterial { face, pname }),
        (any_enum(), any_enum()).prop_map(|(coord, pname)| C::GetTexGen { coord, pname }),
        any_enum().prop_map(|map| C::GetPixelMap { map }),
        any_enum().prop_map(|pname| C::GetPointerv { pname }),
        any_enum().prop_map(|plane| C::GetClipPlane { plane }),
        prop::collection::vec(any::<u8>(), 0..200).prop_map(|dest| C::GetPolygonStipple { dest }),
        any_enum().prop_map(|pname| C::GetFloatv { pname }),
        any_enum().prop_map(|pname| C::GetIntegerv { pname }),
        (any_enum(), any_enum()).prop_map(|(target, query)| C::GetMap { target, query }),
        (any_enum(), any_enum()).prop_map(|(target, pname)| C::GetTexEnv { target, pname }),
    ]
}

/// A comparable snapshot of everything the state module owns (attribute stacks by depth).
fn snapshot(c: &Context) -> String {
    let depths = (c.attrib_stack.len(), c.client_attrib_stack.len());
    format!("{:?}{depths:?}", c.state)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn random_state_commands(cmds in prop::collection::vec(any_command(), 1..40)) {
        let mut c = ctx();
        for cmd in cmds {
            let before = snapshot(&c);
            let reply = c.execute(cmd.clone());
            let err = error(&mut c);
            if err != GL_NO_ERROR {
                prop_assert_eq!(snapshot(&c), before, "{:?} raised {:#x}", cmd, err);
            }
            if cmd.returns_value() {
                prop_assert_ne!(reply, Reply::None);
            }
        }
    }
}
