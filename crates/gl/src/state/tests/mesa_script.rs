//! A script of state commands run on softgl and on Mesa (`mesa_state.c`, whose output is
//! `mesa_state.txt`): the error after every step, then every glGet value and the enumerated
//! queries must agree, except where Mesa departs from the GL 1.5 spec (`SPEC_OVER_MESA`).

use super::*;
use crate::state::get_enum::enum_query_ints;
use Command as C;

/// Lines where softgl follows the 1.5 spec and Mesa 22 does not:
/// - step 40, glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE): spec 4.1.8 (table 4.2) does not
///   allow GL_SRC_ALPHA_SATURATE as a destination factor (Mesa accepts it, as GL 3.3+ does),
///   and so the blend factors differ afterwards;
/// - GL_LIGHT1: spec 6.1.14 and table 6.12 put the GL_LIGHTi enables in the enable (and
///   lighting) groups, so glPopAttrib re-enables the light; Mesa leaves it disabled.
const SPEC_OVER_MESA: &[&str] = &[
    "step 40",
    "GL_BLEND_SRC",
    "GL_BLEND_DST",
    "GL_BLEND_SRC_RGB",
    "GL_BLEND_DST_RGB",
    "GL_BLEND_SRC_ALPHA",
    "GL_BLEND_DST_ALPHA",
    "GL_LIGHT1",
];

fn i4(v: [i32; 4]) -> Params {
    Params::I(v)
}
fn f1(x: f32) -> Params {
    Params::F([x, 0.0, 0.0, 0.0])
}
fn e1(x: u32) -> Params {
    Params::I([x as i32, 0, 0, 0])
}

fn steps() -> Vec<Vec<Command>> {
    let max = i32::MAX;
    let icol = [max, max / 2, 0, -max];
    let iamb = [max / 4, 0, max, max];
    let env = |pname, params| C::TexEnv {
        target: GL_TEXTURE_ENV,
        pname,
        params,
    };
    let one = |c: Command| vec![c];
    vec![
        vec![
            C::Translate {
                x: 1.0,
                y: 2.0,
                z: 3.0,
            },
            C::Rotate {
                angle: 30.0,
                x: 0.0,
                y: 1.0,
                z: 0.0,
            },
        ],
        one(C::Light {
            light: GL_LIGHT1,
            pname: GL_POSITION,
            params: pf([1.0, 2.0, 3.0, 1.0]),
        }),
        one(C::Light {
            light: GL_LIGHT1,
            pname: GL_SPOT_DIRECTION,
            params: pf([0.0, 0.0, -1.0, 0.0]),
        }),
        one(C::Light {
            light: GL_LIGHT1,
            pname: GL_DIFFUSE,
            params: i4(icol),
        }),
        one(C::Light {
            light: GL_LIGHT1,
            pname: GL_SPOT_CUTOFF,
            params: f1(45.0),
        }),
        one(C::Light {
            light: GL_LIGHT1,
            pname: GL_SPOT_EXPONENT,
            params: f1(129.0),
        }),
        one(C::ClipPlane {
            plane: GL_CLIP_PLANE2,
            eq: [1.0, 2.0, 3.0, 4.0],
        }),
        one(C::TexGen {
            coord: GL_S,
            pname: GL_EYE_PLANE,
            params: pf([1.0, 2.0, 3.0, 4.0]),
        }),
        one(C::TexGen {
            coord: GL_T,
            pname: GL_TEXTURE_GEN_MODE,
            params: e1(GL_SPHERE_MAP),
        }),
        one(C::TexGen {
            coord: GL_R,
            pname: GL_TEXTURE_GEN_MODE,
            params: e1(GL_SPHERE_MAP),
        }),
        one(C::Material {
            face: GL_FRONT,
            pname: GL_AMBIENT,
            params: i4(iamb),
        }),
        one(C::Material {
            face: GL_BACK,
            pname: GL_SHININESS,
            params: f1(200.0),
        }),
        one(C::Material {
            face: GL_BACK,
            pname: GL_SHININESS,
            params: f1(20.0),
        }),
        one(C::Fog {
            pname: GL_FOG_MODE,
            params: e1(GL_LINEAR),
        }),
        one(C::Fog {
            pname: GL_FOG_COLOR,
            params: i4(icol),
        }),
        one(C::Fog {
            pname: GL_FOG_DENSITY,
            params: f1(-1.0),
        }),
        one(C::LightModel {
            pname: GL_LIGHT_MODEL_COLOR_CONTROL,
            params: e1(GL_SEPARATE_SPECULAR_COLOR),
        }),
        one(C::LightModel {
            pname: GL_LIGHT_MODEL_TWO_SIDE,
            params: e1(5),
        }),
        one(env(GL_TEXTURE_ENV_MODE, e1(GL_COMBINE))),
        one(env(GL_COMBINE_RGB, e1(GL_DOT3_RGBA))),
        one(env(GL_COMBINE_ALPHA, e1(GL_DOT3_RGB))),
        one(env(GL_RGB_SCALE, f1(3.0))),
        one(env(GL_ALPHA_SCALE, f1(4.0))),
        one(env(GL_SOURCE1_ALPHA, e1(GL_PRIMARY_COLOR))),
        one(env(GL_OPERAND2_RGB, e1(GL_ONE_MINUS_SRC_COLOR))),
        one(env(GL_TEXTURE_ENV_COLOR, i4(iamb))),
        one(C::TexEnv {
            target: GL_TEXTURE_FILTER_CONTROL,
            pname: GL_TEXTURE_LOD_BIAS,
            params: f1(2.5),
        }),
        one(C::LineStipple {
            factor: 0,
            pattern: 0xAAAA,
        }),
        one(C::LineWidth { width: 0.0 }),
        one(C::PointSize { size: -1.0 }),
        one(C::DepthRange {
            near: -1.0,
            far: 0.5,
        }),
        one(C::ClearDepth { d: 3.0 }),
        one(C::AlphaFunc {
            func: GL_GREATER,
            reference: -1.0,
        }),
        one(C::PixelStore {
            pname: GL_UNPACK_ALIGNMENT,
            param: 3.0,
        }),
        one(C::PixelStore {
            pname: GL_PACK_ROW_LENGTH,
            param: 2.6,
        }),
        one(C::PixelMap {
            map: GL_PIXEL_MAP_I_TO_R,
            values: vec![0.0, 0.5, 1.0].into(),
        }),
        one(C::PixelMap {
            map: GL_PIXEL_MAP_R_TO_R,
            values: vec![0.0, 0.5, 1.0].into(),
        }),
        one(C::PixelTransfer {
            pname: GL_INDEX_SHIFT,
            param: 2.4,
        }),
        one(C::PixelZoom { x: 2.0, y: -3.0 }),
        one(C::BlendFunc {
            src: GL_SRC_ALPHA_SATURATE,
            dst: GL_ONE,
        }),
        one(C::BlendFunc {
            src: GL_ONE,
            dst: GL_SRC_ALPHA_SATURATE,
        }),
        one(C::BlendEquation { mode: GL_MIN }),
        one(C::BlendColor {
            c: [2.0, 0.5, -1.0, 0.25],
        }),
        one(C::StencilFunc {
            func: GL_LEQUAL,
            reference: -5,
            mask: 0x0F,
        }),
        one(C::StencilOp {
            sfail: GL_INCR_WRAP,
            dpfail: GL_DECR,
            dppass: GL_INVERT,
        }),
        one(C::PolygonMode {
            face: GL_FRONT_AND_BACK,
            mode: GL_POINT,
        }),
        one(C::PolygonMode {
            face: GL_BACK,
            mode: GL_LINE,
        }),
        one(C::CullFace {
            mode: GL_FRONT_AND_BACK,
        }),
        one(C::FrontFace { mode: GL_CW }),
        one(C::PolygonOffset {
            factor: 1.5,
            units: -2.0,
        }),
        one(C::Viewport {
            x: 1,
            y: 2,
            w: 100_000,
            h: -1,
        }),
        one(C::Viewport {
            x: 1,
            y: 2,
            w: 100_000,
            h: 7,
        }),
        one(C::Scissor {
            x: -1,
            y: -2,
            w: 3,
            h: 4,
        }),
        one(C::Color {
            c: [0.1, 0.2, 0.3, 0.4],
        }),
        one(C::ColorMaterial {
            face: GL_BACK,
            mode: GL_SPECULAR,
        }),
        one(C::Enable {
            cap: GL_COLOR_MATERIAL,
        }),
        one(C::PointParameter {
            pname: GL_POINT_SIZE_MIN,
            params: f1(-1.0),
        }),
        one(C::PointParameter {
            pname: GL_POINT_DISTANCE_ATTENUATION,
            params: pf([1.0, 2.0, 3.0, 0.0]),
        }),
        one(C::PointParameter {
            pname: GL_POINT_FADE_THRESHOLD_SIZE,
            params: f1(3.0),
        }),
        one(C::Frustum {
            l: -1.0,
            r: 1.0,
            b: -1.0,
            t: 1.0,
            n: 0.0,
            f: 1.0,
        }),
        one(C::Ortho {
            l: 0.0,
            r: 1.0,
            b: 0.0,
            t: 1.0,
            n: 2.0,
            f: 2.0,
        }),
        vec![
            C::MatrixMode {
                mode: GL_PROJECTION,
            },
            C::Frustum {
                l: -1.0,
                r: 1.0,
                b: -2.0,
                t: 2.0,
                n: 1.0,
                f: 10.0,
            },
        ],
        one(C::PopMatrix),
        vec![
            C::MatrixMode { mode: GL_TEXTURE },
            C::Scale {
                x: 2.0,
                y: 3.0,
                z: 4.0,
            },
        ],
        one(C::MatrixMode { mode: GL_MODELVIEW }),
        one(C::Map1 {
            target: GL_MAP1_VERTEX_3,
            u1: 0.0,
            u2: 1.0,
            order: 2,
            points: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0].into(),
        }),
        // Stride 2 < 3 values per point: the C ABI sends no points.
        one(C::Map1 {
            target: GL_MAP1_VERTEX_3,
            u1: 0.0,
            u2: 1.0,
            order: 2,
            points: vec![].into(),
        }),
        one(C::MapGrid1 {
            n: 0,
            u1: 0.0,
            u2: 1.0,
        }),
        one(C::MapGrid2 {
            un: 3,
            u1: 0.0,
            u2: 1.0,
            vn: 4,
            v1: -1.0,
            v2: 1.0,
        }),
        one(C::SampleCoverage {
            value: 2.0,
            invert: true,
        }),
        one(C::Hint {
            target: GL_FOG_HINT,
            mode: GL_NICEST,
        }),
        one(C::Hint {
            target: GL_GENERATE_MIPMAP_HINT,
            mode: GL_FASTEST,
        }),
        one(C::ClientActiveTexture {
            texture: GL_TEXTURE1,
        }),
        one(C::TexCoordPointer {
            size: 2,
            ty: GL_SHORT,
            stride: 4,
            offset: 0,
        }),
        one(C::TexCoordPointer {
            size: 2,
            ty: GL_UNSIGNED_BYTE,
            stride: 4,
            offset: 0,
        }),
        one(C::InterleavedArrays {
            format: GL_T2F_N3F_V3F,
            stride: 0,
            offset: 0,
        }),
        one(C::ClientActiveTexture {
            texture: GL_TEXTURE0,
        }),
        one(C::ColorPointer {
            size: 2,
            ty: GL_FLOAT,
            stride: 0,
            offset: 0,
        }),
        one(C::EnableClientState {
            array: GL_FOG_COORD_ARRAY,
        }),
        one(C::FogCoordPointer {
            ty: GL_DOUBLE,
            stride: 16,
            offset: 0,
        }),
        one(C::DrawBuffer {
            buf: GL_FRONT_AND_BACK,
        }),
        one(C::ReadBuffer { buf: GL_FRONT_LEFT }),
        one(C::LogicOp { op: GL_NAND }),
        one(C::ColorMask {
            r: true,
            g: false,
            b: true,
            a: false,
        }),
        one(C::ClearColor {
            c: [0.25, 2.0, -1.0, 0.5],
        }),
        one(C::ClearAccum {
            c: [-2.0, 0.5, 2.0, 0.0],
        }),
        one(C::ClearStencil { s: 7 }),
        one(C::ClearIndex { i: 3.6 }),
        vec![
            C::Enable { cap: GL_LIGHT1 },
            C::Enable { cap: GL_NORMALIZE },
            C::Enable {
                cap: GL_CLIP_PLANE5,
            },
        ],
        vec![
            C::Enable {
                cap: GL_TEXTURE_GEN_Q,
            },
            C::Enable {
                cap: GL_MAP2_TEXTURE_COORD_2,
            },
        ],
        one(C::PushAttrib {
            mask: GL_ENABLE_BIT | GL_FOG_BIT,
        }),
        vec![
            C::Disable { cap: GL_LIGHT1 },
            C::Fog {
                pname: GL_FOG_START,
                params: f1(5.0),
            },
            C::ShadeModel { mode: GL_FLAT },
        ],
        vec![
            C::PushAttrib {
                mask: GL_POLYGON_BIT,
            },
            C::PolygonMode {
                face: GL_FRONT,
                mode: GL_FILL,
            },
        ],
        one(C::PopAttrib),
        one(C::PopAttrib),
        one(C::PopAttrib),
        vec![
            C::PushClientAttrib {
                mask: GL_CLIENT_PIXEL_STORE_BIT,
            },
            C::PixelStore {
                pname: GL_PACK_ALIGNMENT,
                param: 1.0,
            },
        ],
        one(C::PopClientAttrib),
    ]
}

fn fmt(name: &str, v: &[f64]) -> String {
    let mut s = name.to_string();
    for x in v {
        s.push_str(&format!(" {x}"));
    }
    s
}

fn floats_of(r: Reply) -> Vec<f64> {
    match r {
        Reply::Floats(v) => v.into_iter().map(f64::from).collect(),
        Reply::Doubles(v) => v,
        r => panic!("{r:?}"),
    }
}

/// Runs the script on softgl and prints what `mesa_state.c` prints after "== script".
fn softgl_output() -> Vec<String> {
    let mut c = single_buffered_ctx();
    let mut out = Vec::new();
    for (i, step) in steps().into_iter().enumerate() {
        for cmd in step {
            run(&mut c, cmd);
        }
        out.push(format!("step {i} error 0x{:x}", error(&mut c)));
    }
    for line in super::mesa_initial::mesa_section("initial") {
        out.push(super::mesa_initial::query_line(&mut c, line));
    }
    let lp = [
        GL_AMBIENT,
        GL_DIFFUSE,
        GL_SPECULAR,
        GL_POSITION,
        GL_SPOT_DIRECTION,
        GL_SPOT_EXPONENT,
        GL_SPOT_CUTOFF,
        GL_CONSTANT_ATTENUATION,
        GL_LINEAR_ATTENUATION,
        GL_QUADRATIC_ATTENUATION,
    ];
    for l in 0..2 {
        for (i, &pname) in lp.iter().enumerate() {
            let r = run(
                &mut c,
                C::GetLight {
                    light: GL_LIGHT0 + l,
                    pname,
                },
            );
            out.push(fmt(&format!("light{l}.{i}"), &floats_of(r)));
        }
    }
    let mp = [
        GL_AMBIENT,
        GL_DIFFUSE,
        GL_SPECULAR,
        GL_EMISSION,
        GL_SHININESS,
    ];
    for (f, face) in [GL_FRONT, GL_BACK].into_iter().enumerate() {
        for (i, &pname) in mp.iter().enumerate() {
            let r = run(&mut c, C::GetMaterial { face, pname });
            out.push(fmt(&format!("material{f}.{i}"), &floats_of(r)));
        }
    }
    let r = run(
        &mut c,
        C::GetClipPlane {
            plane: GL_CLIP_PLANE2,
        },
    );
    out.push(fmt("clip2", &floats_of(r)));
    for k in 0..4 {
        let r = run(
            &mut c,
            C::GetTexGen {
                coord: GL_S + k,
                pname: GL_EYE_PLANE,
            },
        );
        out.push(fmt(&format!("eyeplane{k}"), &floats_of(r)));
        let r = run(
            &mut c,
            C::GetTexGen {
                coord: GL_S + k,
                pname: GL_TEXTURE_GEN_MODE,
            },
        );
        out.push(fmt(&format!("genmode{k}"), &floats_of(r)));
    }
    let ep = [
        GL_TEXTURE_ENV_MODE,
        GL_COMBINE_RGB,
        GL_COMBINE_ALPHA,
        GL_RGB_SCALE,
        GL_ALPHA_SCALE,
        GL_SOURCE0_RGB,
        GL_SOURCE1_RGB,
        GL_SOURCE2_RGB,
        GL_SOURCE0_ALPHA,
        GL_SOURCE1_ALPHA,
        GL_SOURCE2_ALPHA,
        GL_OPERAND0_RGB,
        GL_OPERAND1_RGB,
        GL_OPERAND2_RGB,
        GL_OPERAND0_ALPHA,
        GL_OPERAND1_ALPHA,
        GL_OPERAND2_ALPHA,
        GL_TEXTURE_ENV_COLOR,
    ];
    for (i, &pname) in ep.iter().enumerate() {
        let r = run(
            &mut c,
            C::GetTexEnv {
                target: GL_TEXTURE_ENV,
                pname,
            },
        );
        out.push(fmt(&format!("env{i}"), &floats_of(r)));
    }
    let r = run(
        &mut c,
        C::GetTexEnv {
            target: GL_TEXTURE_FILTER_CONTROL,
            pname: GL_TEXTURE_LOD_BIAS,
        },
    );
    out.push(fmt("lodbias", &floats_of(r)));
    let r = run(
        &mut c,
        C::GetMap {
            target: GL_MAP1_VERTEX_3,
            query: GL_COEFF,
        },
    );
    out.push(fmt("map1coeff", &floats_of(r)));
    for (name, pname) in [
        ("light1.diffuse.iv", GL_DIFFUSE),
        ("light1.position.iv", GL_POSITION),
    ] {
        let r = run(
            &mut c,
            C::GetLight {
                light: GL_LIGHT1,
                pname,
            },
        );
        let f: Vec<f32> = floats_of(r).into_iter().map(|x| x as f32).collect();
        let ints: Vec<f64> = enum_query_ints(pname, &f)
            .into_iter()
            .map(f64::from)
            .collect();
        out.push(fmt(name, &ints));
    }
    out.push(format!("final error 0x{:x}", error(&mut c)));
    out
}

#[test]
fn script_matches_mesa() {
    let ours = softgl_output();
    let mesa = super::mesa_initial::mesa_section("script");
    assert_eq!(ours.len(), mesa.len());
    let mut bad = Vec::new();
    for (o, m) in ours.iter().zip(&mesa) {
        let name = m.split(' ').take(2).collect::<Vec<_>>().join(" ");
        let first = super::mesa_initial::line_pname(m);
        let skip = SPEC_OVER_MESA.contains(&name.as_str())
            || SPEC_OVER_MESA.contains(&first)
            || super::mesa_initial::DIFFERENT.contains(&first)
            || super::mesa_initial::int_matrix_line(m);
        if skip {
            continue;
        }
        if !same_values(o, m) {
            bad.push(format!("softgl: {o}\n  Mesa: {m}"));
        }
    }
    assert!(
        bad.is_empty(),
        "{} differences:\n{}",
        bad.len(),
        bad.join("\n")
    );
}
