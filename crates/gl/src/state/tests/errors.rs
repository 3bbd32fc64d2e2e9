//! The error rows of the man pages for the state commands.

use super::*;
use Command as C;

const E: u32 = GL_INVALID_ENUM;
const V: u32 = GL_INVALID_VALUE;
const O: u32 = GL_INVALID_OPERATION;

/// glMap1 of GL_MAP1_VERTEX_3 over [u1, u2] with `n` control values.
fn map1_vertex3(u1: f64, u2: f64, order: i32, n: usize) -> C {
    C::Map1 {
        target: GL_MAP1_VERTEX_3,
        u1,
        u2,
        order,
        points: vec![0.0; n].into(),
    }
}

#[test]
fn invalid_enums() {
    let mut c = ctx();
    let p = pf([0.0; 4]);
    for cmd in [
        C::Enable {
            cap: GL_TEXTURE_ENV,
        },
        C::Disable { cap: 0x1234 },
        C::EnableClientState { array: GL_LIGHTING },
        C::IsEnabled {
            cap: GL_COLOR_TABLE,
        },
        C::MatrixMode { mode: GL_COLOR },
        C::ActiveTexture {
            texture: GL_TEXTURE0 + 4,
        },
        C::ClientActiveTexture {
            texture: GL_TEXTURE1 - 2,
        },
        C::ClipPlane {
            plane: GL_CLIP_PLANE0 + 6,
            eq: [0.0; 4],
        },
        C::ShadeModel { mode: GL_LINE },
        C::FrontFace { mode: GL_FRONT },
        C::CullFace { mode: GL_CCW },
        C::PolygonMode {
            face: GL_FRONT,
            mode: GL_POINTS,
        },
        C::PolygonMode {
            face: GL_LEFT,
            mode: GL_FILL,
        },
        C::PointParameter {
            pname: GL_POINT_SIZE,
            params: p,
        },
        C::Light {
            light: GL_LIGHT0 + 8,
            pname: GL_AMBIENT,
            params: p,
        },
        C::Light {
            light: GL_LIGHT0,
            pname: GL_SHININESS,
            params: p,
        },
        C::LightModel {
            pname: GL_AMBIENT,
            params: p,
        },
        C::LightModel {
            pname: GL_LIGHT_MODEL_COLOR_CONTROL,
            params: Params::I([0; 4]),
        },
        C::Material {
            face: GL_LEFT,
            pname: GL_AMBIENT,
            params: p,
        },
        C::Material {
            face: GL_FRONT,
            pname: GL_POSITION,
            params: p,
        },
        C::ColorMaterial {
            face: GL_FRONT,
            mode: GL_SHININESS,
        },
        C::Fog {
            pname: GL_FOG_MODE,
            params: Params::I([GL_LINEAR as i32 + 7, 0, 0, 0]),
        },
        C::Fog {
            pname: GL_FOG,
            params: p,
        },
        C::Hint {
            target: GL_FOG_HINT,
            mode: GL_LINEAR,
        },
        C::Hint {
            target: GL_FOG,
            mode: GL_NICEST,
        },
        C::TexEnv {
            target: GL_TEXTURE_2D,
            pname: GL_TEXTURE_ENV_MODE,
            params: p,
        },
        C::TexEnv {
            target: GL_TEXTURE_ENV,
            pname: GL_TEXTURE_ENV_MODE,
            params: Params::I([GL_ONE as i32, 0, 0, 0]),
        },
        C::TexEnv {
            target: GL_TEXTURE_ENV,
            pname: GL_OPERAND0_ALPHA,
            params: Params::I([GL_SRC_COLOR as i32, 0, 0, 0]),
        },
        C::TexGen {
            coord: GL_R,
            pname: GL_TEXTURE_GEN_MODE,
            params: Params::I([GL_SPHERE_MAP as i32, 0, 0, 0]),
        },
        C::TexGen {
            coord: GL_S + 4,
            pname: GL_TEXTURE_GEN_MODE,
            params: p,
        },
        C::AlphaFunc {
            func: GL_NEVER - 1,
            reference: 0.0,
        },
        C::StencilFunc {
            func: GL_KEEP,
            reference: 0,
            mask: 0,
        },
        C::StencilOp {
            sfail: GL_KEEP,
            dpfail: GL_ALWAYS,
            dppass: GL_KEEP,
        },
        C::DepthFunc {
            func: GL_ALWAYS + 1,
        },
        C::BlendFunc {
            src: GL_ONE,
            dst: GL_SRC_ALPHA_SATURATE,
        },
        C::BlendFuncSeparate {
            src_rgb: GL_ONE,
            dst_rgb: GL_ONE,
            src_alpha: GL_LESS,
            dst_alpha: GL_ONE,
        },
        C::BlendEquation { mode: GL_ONE },
        C::LogicOp { op: GL_SET + 1 },
        C::DrawBuffer { buf: GL_LINE },
        C::ReadBuffer { buf: GL_NONE },
        C::ReadBuffer {
            buf: GL_FRONT_AND_BACK,
        },
        C::PixelStore {
            pname: GL_RED_SCALE,
            param: 1.0,
        },
        C::PixelTransfer {
            pname: GL_PACK_ALIGNMENT,
            param: 1.0,
        },
        C::PixelMap {
            map: GL_PIXEL_MAP_A_TO_A + 1,
            values: vec![0.0].into(),
        },
        C::VertexPointer {
            size: 3,
            ty: GL_UNSIGNED_BYTE,
            stride: 0,
            offset: 0,
        },
        C::ColorPointer {
            size: 4,
            ty: GL_BITMAP,
            stride: 0,
            offset: 0,
        },
        C::NormalPointer {
            ty: GL_UNSIGNED_BYTE,
            stride: 0,
            offset: 0,
        },
        C::InterleavedArrays {
            format: GL_RGBA,
            stride: 0,
            offset: 0,
        },
        C::GetString {
            name: GL_TEXTURE_2D,
        },
        C::GetIntegerv {
            pname: GL_TEXTURE_ENV_MODE,
        },
        C::GetLight {
            light: GL_LIGHT0,
            pname: GL_SHININESS,
        },
        C::GetMaterial {
            face: GL_FRONT_AND_BACK,
            pname: GL_AMBIENT,
        },
        C::GetTexEnv {
            target: GL_TEXTURE_ENV,
            pname: GL_TEXTURE_LOD_BIAS,
        },
        C::GetTexGen {
            coord: GL_S,
            pname: GL_TEXTURE_ENV_MODE,
        },
        C::GetPixelMap {
            map: GL_PIXEL_MAP_I_TO_I - 1,
        },
        C::GetPointerv {
            pname: GL_VERTEX_ARRAY,
        },
        C::Map1 {
            target: GL_MAP2_VERTEX_3,
            u1: 0.0,
            u2: 1.0,
            order: 1,
            points: vec![0.0; 3].into(),
        },
        C::GetMap {
            target: GL_MAP1_VERTEX_3,
            query: GL_COEFF + 7,
        },
        C::EvalMesh1 {
            mode: GL_FILL,
            i1: 0,
            i2: 1,
        },
        C::EvalMesh2 {
            mode: GL_POINTS,
            i1: 0,
            i2: 1,
            j1: 0,
            j2: 1,
        },
    ] {
        expect_error(&mut c, cmd, E);
    }
}

#[test]
fn invalid_values() {
    let mut c = ctx();
    let one = |x: f32| pf([x, 0.0, 0.0, 0.0]);
    for cmd in [
        C::Frustum {
            l: -1.0,
            r: 1.0,
            b: -1.0,
            t: 1.0,
            n: 0.0,
            f: 1.0,
        },
        C::Frustum {
            l: -1.0,
            r: 1.0,
            b: -1.0,
            t: 1.0,
            n: 1.0,
            f: -1.0,
        },
        C::Frustum {
            l: 1.0,
            r: 1.0,
            b: -1.0,
            t: 1.0,
            n: 1.0,
            f: 2.0,
        },
        C::Frustum {
            l: -1.0,
            r: 1.0,
            b: -1.0,
            t: 1.0,
            n: 1.0,
            f: 1.0,
        },
        C::Ortho {
            l: 0.0,
            r: 1.0,
            b: 2.0,
            t: 2.0,
            n: 0.0,
            f: 1.0,
        },
        C::Ortho {
            l: 0.0,
            r: 1.0,
            b: 0.0,
            t: 1.0,
            n: 3.0,
            f: 3.0,
        },
        C::Viewport {
            x: 0,
            y: 0,
            w: -1,
            h: 1,
        },
        C::Scissor {
            x: 0,
            y: 0,
            w: 1,
            h: -1,
        },
        C::LineWidth { width: 0.0 },
        C::LineWidth { width: -1.0 },
        C::PointSize { size: 0.0 },
        C::PointParameter {
            pname: GL_POINT_SIZE_MIN,
            params: one(-1.0),
        },
        C::PointParameter {
            pname: GL_POINT_FADE_THRESHOLD_SIZE,
            params: one(-0.5),
        },
        C::Light {
            light: GL_LIGHT1,
            pname: GL_SPOT_EXPONENT,
            params: one(129.0),
        },
        C::Light {
            light: GL_LIGHT1,
            pname: GL_SPOT_CUTOFF,
            params: one(91.0),
        },
        C::Light {
            light: GL_LIGHT1,
            pname: GL_SPOT_CUTOFF,
            params: one(-1.0),
        },
        C::Light {
            light: GL_LIGHT1,
            pname: GL_LINEAR_ATTENUATION,
            params: one(-1.0),
        },
        C::Material {
            face: GL_BACK,
            pname: GL_SHININESS,
            params: one(128.5),
        },
        C::Fog {
            pname: GL_FOG_DENSITY,
            params: one(-1.0),
        },
        C::TexEnv {
            target: GL_TEXTURE_ENV,
            pname: GL_RGB_SCALE,
            params: one(3.0),
        },
        C::PixelStore {
            pname: GL_UNPACK_ALIGNMENT,
            param: 3.0,
        },
        C::PixelStore {
            pname: GL_PACK_ROW_LENGTH,
            param: -1.0,
        },
        C::PixelMap {
            map: GL_PIXEL_MAP_I_TO_R,
            values: vec![0.0; 3].into(),
        },
        C::PixelMap {
            map: GL_PIXEL_MAP_R_TO_R,
            values: vec![].into(),
        },
        C::PixelMap {
            map: GL_PIXEL_MAP_R_TO_R,
            values: vec![0.0; 257].into(),
        },
        C::VertexPointer {
            size: 1,
            ty: GL_FLOAT,
            stride: 0,
            offset: 0,
        },
        C::VertexPointer {
            size: 3,
            ty: GL_FLOAT,
            stride: -4,
            offset: 0,
        },
        C::ColorPointer {
            size: 2,
            ty: GL_FLOAT,
            stride: 0,
            offset: 0,
        },
        C::SecondaryColorPointer {
            size: 4,
            ty: GL_FLOAT,
            stride: 0,
            offset: 0,
        },
        C::TexCoordPointer {
            size: 5,
            ty: GL_FLOAT,
            stride: 0,
            offset: 0,
        },
        C::EdgeFlagPointer {
            stride: -1,
            offset: 0,
        },
        C::InterleavedArrays {
            format: GL_V3F,
            stride: -1,
            offset: 0,
        },
        map1_vertex3(1.0, 1.0, 1, 3),
        map1_vertex3(0.0, 1.0, 0, 0),
        map1_vertex3(0.0, 1.0, 31, 93),
        map1_vertex3(0.0, 1.0, 2, 0),
        C::Map2 {
            target: GL_MAP2_VERTEX_3,
            u1: 0.0,
            u2: 1.0,
            uorder: 2,
            v1: 2.0,
            v2: 2.0,
            vorder: 2,
            points: vec![0.0; 12].into(),
        },
        C::MapGrid1 {
            n: 0,
            u1: 0.0,
            u2: 1.0,
        },
        C::MapGrid2 {
            un: 1,
            u1: 0.0,
            u2: 1.0,
            vn: -1,
            v1: 0.0,
            v2: 1.0,
        },
    ] {
        expect_error(&mut c, cmd, V);
    }
}

#[test]
fn invalid_operations() {
    let mut c = Context::new();
    let single = FramebufferConfig::default();
    c.make_current(Some(Framebuffer::shared(single)));
    for cmd in [
        C::DrawBuffer { buf: GL_BACK },
        C::DrawBuffer {
            buf: GL_FRONT_RIGHT,
        },
        C::DrawBuffer { buf: GL_AUX0 },
        C::ReadBuffer { buf: GL_BACK_LEFT },
        C::ReadBuffer { buf: GL_AUX0 + 1 },
    ] {
        expect_error(&mut c, cmd, O);
    }
    assert_eq!(ints(&mut c, GL_DRAW_BUFFER), [GL_FRONT as i32]);
    run(
        &mut c,
        C::ActiveTexture {
            texture: GL_TEXTURE1,
        },
    );
    let map = C::Map1 {
        target: GL_MAP1_INDEX,
        u1: 0.0,
        u2: 1.0,
        order: 1,
        points: vec![2.0].into(),
    };
    expect_error(&mut c, map, O);
}

#[test]
fn stack_overflow_and_underflow() {
    let mut c = ctx();
    expect_error(&mut c, C::PopMatrix, GL_STACK_UNDERFLOW);
    for _ in 1..32 {
        run(&mut c, C::PushMatrix);
    }
    no_error(&mut c);
    assert_eq!(ints(&mut c, GL_MODELVIEW_STACK_DEPTH), [32]);
    expect_error(&mut c, C::PushMatrix, GL_STACK_OVERFLOW);
    run(&mut c, C::MatrixMode { mode: GL_TEXTURE });
    for _ in 1..10 {
        run(&mut c, C::PushMatrix);
    }
    expect_error(&mut c, C::PushMatrix, GL_STACK_OVERFLOW);
    assert_eq!(ints(&mut c, GL_TEXTURE_STACK_DEPTH), [10]);
    // The texture stack is per unit: unit 1 is still at depth 1.
    run(
        &mut c,
        C::ActiveTexture {
            texture: GL_TEXTURE1,
        },
    );
    assert_eq!(ints(&mut c, GL_TEXTURE_STACK_DEPTH), [1]);
    expect_error(&mut c, C::PopMatrix, GL_STACK_UNDERFLOW);

    expect_error(&mut c, C::PopAttrib, GL_STACK_UNDERFLOW);
    expect_error(&mut c, C::PopClientAttrib, GL_STACK_UNDERFLOW);
    for _ in 0..16 {
        run(
            &mut c,
            C::PushAttrib {
                mask: GL_ALL_ATTRIB_BITS,
            },
        );
        run(
            &mut c,
            C::PushClientAttrib {
                mask: GL_CLIENT_ALL_ATTRIB_BITS,
            },
        );
    }
    no_error(&mut c);
    expect_error(
        &mut c,
        C::PushAttrib {
            mask: GL_ALL_ATTRIB_BITS,
        },
        GL_STACK_OVERFLOW,
    );
    expect_error(&mut c, C::PushClientAttrib { mask: 1 }, GL_STACK_OVERFLOW);
    assert_eq!(ints(&mut c, GL_ATTRIB_STACK_DEPTH), [16]);
    assert_eq!(ints(&mut c, GL_CLIENT_ATTRIB_STACK_DEPTH), [16]);
}

#[test]
fn only_the_first_error_is_kept_and_failing_commands_change_nothing() {
    let mut c = ctx();
    run(&mut c, C::LineWidth { width: 2.0 });
    run(&mut c, C::LineWidth { width: -2.0 });
    run(&mut c, C::Enable { cap: 0xFFFF });
    assert_eq!(error(&mut c), V);
    assert_eq!(error(&mut c), GL_NO_ERROR);
    assert_eq!(floats(&mut c, GL_LINE_WIDTH), [2.0]);
    run(
        &mut c,
        C::TexEnv {
            target: GL_TEXTURE_ENV,
            pname: GL_ALPHA_SCALE,
            params: pf([8.0; 4]),
        },
    );
    assert_eq!(error(&mut c), V);
    let r = run(
        &mut c,
        C::GetTexEnv {
            target: GL_TEXTURE_ENV,
            pname: GL_ALPHA_SCALE,
        },
    );
    assert_eq!(r, Reply::Floats(vec![1.0]));
}

#[test]
fn state_commands_between_begin_and_end() {
    let mut c = ctx();
    run(&mut c, C::Begin { mode: GL_TRIANGLES });
    for cmd in [
        C::Enable { cap: GL_BLEND },
        C::MatrixMode {
            mode: GL_PROJECTION,
        },
        C::LoadIdentity,
        C::PushAttrib {
            mask: GL_ALL_ATTRIB_BITS,
        },
        C::LineWidth { width: 2.0 },
        C::Light {
            light: GL_LIGHT0,
            pname: GL_AMBIENT,
            params: pf([1.0; 4]),
        },
        C::Map1 {
            target: GL_MAP1_INDEX,
            u1: 0.0,
            u2: 1.0,
            order: 1,
            points: vec![0.0].into(),
        },
        C::GetIntegerv { pname: GL_BLEND },
        C::GetError,
    ] {
        run(&mut c, cmd);
    }
    // glMaterial is allowed between Begin and End.
    run(
        &mut c,
        C::Material {
            face: GL_FRONT,
            pname: GL_SHININESS,
            params: pf([5.0; 4]),
        },
    );
    run(&mut c, C::End);
    assert_eq!(error(&mut c), O);
    assert!(!enabled(&mut c, GL_BLEND));
    assert_eq!(ints(&mut c, GL_ATTRIB_STACK_DEPTH), [0]);
    let r = run(
        &mut c,
        C::GetMaterial {
            face: GL_FRONT,
            pname: GL_SHININESS,
        },
    );
    assert_eq!(r, Reply::Floats(vec![5.0]));
    no_error(&mut c);
}
