//! Setters read back through the queries, and the type conversions of section 6.1.2.

use super::*;
use crate::state::get_enum::enum_query_ints;
use Command as C;

fn close(a: &[f32], b: &[f32]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
}

#[test]
fn conversions_of_section_6_1_2() {
    let mut c = ctx();
    run(
        &mut c,
        C::ClearColor {
            c: [0.5, -1.0, 2.0, 1.0],
        },
    );
    assert_eq!(floats(&mut c, GL_COLOR_CLEAR_VALUE), [0.5, 0.0, 1.0, 1.0]);
    assert_eq!(
        ints(&mut c, GL_COLOR_CLEAR_VALUE),
        [1_073_741_823, 0, i32::MAX, i32::MAX]
    );
    assert_eq!(
        bools(&mut c, GL_COLOR_CLEAR_VALUE),
        [true, false, true, true]
    );
    run(&mut c, C::LineWidth { width: 2.6 });
    assert_eq!(ints(&mut c, GL_LINE_WIDTH), [3]);
    assert_eq!(doubles(&mut c, GL_LINE_WIDTH), [2.6f32 as f64]);
    run(
        &mut c,
        C::DepthRange {
            near: -1.0,
            far: 0.25,
        },
    );
    assert_eq!(doubles(&mut c, GL_DEPTH_RANGE), [0.0, 0.25]);
    assert_eq!(ints(&mut c, GL_DEPTH_RANGE), [0, 536_870_911]);
    run(
        &mut c,
        C::Normal {
            n: [0.0, -1.0, 0.0],
        },
    );
    run(&mut c, C::Enable { cap: GL_BLEND });
    assert_eq!(floats(&mut c, GL_BLEND), [1.0]);
    assert_eq!(ints(&mut c, GL_BLEND), [1]);
    assert_eq!(floats(&mut c, GL_DEPTH_FUNC), [GL_LESS as f32]);
    assert_eq!(enum_query_ints(GL_AMBIENT, &[1.0, 0.0]), [i32::MAX, 0]);
    assert_eq!(enum_query_ints(GL_SPOT_CUTOFF, &[44.6]), [45]);
}

#[test]
fn integer_colours_are_normalised_and_positions_transformed() {
    let mut c = ctx();
    let max = i32::MAX;
    run(
        &mut c,
        C::Light {
            light: GL_LIGHT2,
            pname: GL_DIFFUSE,
            params: Params::I([max, 0, max, max]),
        },
    );
    let r = run(
        &mut c,
        C::GetLight {
            light: GL_LIGHT2,
            pname: GL_DIFFUSE,
        },
    );
    match r {
        Reply::Floats(v) => assert!(close(&v, &[1.0, 0.0, 1.0, 1.0]), "{v:?}"),
        r => panic!("{r:?}"),
    }
    run(
        &mut c,
        C::Translate {
            x: 1.0,
            y: 2.0,
            z: 3.0,
        },
    );
    run(
        &mut c,
        C::Light {
            light: GL_LIGHT2,
            pname: GL_POSITION,
            params: pf([1.0, 1.0, 1.0, 1.0]),
        },
    );
    let r = run(
        &mut c,
        C::GetLight {
            light: GL_LIGHT2,
            pname: GL_POSITION,
        },
    );
    assert_eq!(r, Reply::Floats(vec![2.0, 3.0, 4.0, 1.0]));
    // Directions ignore the translation.
    run(
        &mut c,
        C::Light {
            light: GL_LIGHT2,
            pname: GL_SPOT_DIRECTION,
            params: pf([0.0, 1.0, 0.0, 0.0]),
        },
    );
    let r = run(
        &mut c,
        C::GetLight {
            light: GL_LIGHT2,
            pname: GL_SPOT_DIRECTION,
        },
    );
    assert_eq!(r, Reply::Floats(vec![0.0, 1.0, 0.0]));
    // Clip plane y = 2 in object space: (0,1,0,-2) becomes (0,1,0,-4) in eye space.
    run(
        &mut c,
        C::ClipPlane {
            plane: GL_CLIP_PLANE3,
            eq: [0.0, 1.0, 0.0, -2.0],
        },
    );
    let r = run(
        &mut c,
        C::GetClipPlane {
            plane: GL_CLIP_PLANE3,
        },
    );
    assert_eq!(r, Reply::Doubles(vec![0.0, 1.0, 0.0, -4.0]));
    run(
        &mut c,
        C::TexGen {
            coord: GL_T,
            pname: GL_EYE_PLANE,
            params: pf([1.0, 0.0, 0.0, 0.0]),
        },
    );
    let r = run(
        &mut c,
        C::TexGen {
            coord: GL_T,
            pname: GL_OBJECT_PLANE,
            params: pf([0.0, 0.0, 1.0, 5.0]),
        },
    );
    assert_eq!(r, Reply::None);
    let eye = run(
        &mut c,
        C::GetTexGen {
            coord: GL_T,
            pname: GL_EYE_PLANE,
        },
    );
    assert_eq!(eye, Reply::Floats(vec![1.0, 0.0, 0.0, -1.0]));
    let obj = run(
        &mut c,
        C::GetTexGen {
            coord: GL_T,
            pname: GL_OBJECT_PLANE,
        },
    );
    assert_eq!(obj, Reply::Floats(vec![0.0, 0.0, 1.0, 5.0]));
    run(
        &mut c,
        C::Material {
            face: GL_FRONT_AND_BACK,
            pname: GL_AMBIENT_AND_DIFFUSE,
            params: Params::I([0, max, 0, max]),
        },
    );
    let r = run(
        &mut c,
        C::GetMaterial {
            face: GL_BACK,
            pname: GL_DIFFUSE,
        },
    );
    match r {
        Reply::Floats(v) => assert!(close(&v, &[0.0, 1.0, 0.0, 1.0])),
        r => panic!("{r:?}"),
    }
    no_error(&mut c);
}

#[test]
fn matrix_commands() {
    let mut c = ctx();
    run(
        &mut c,
        C::MatrixMode {
            mode: GL_PROJECTION,
        },
    );
    run(
        &mut c,
        C::Ortho {
            l: 0.0,
            r: 2.0,
            b: 0.0,
            t: 4.0,
            n: -1.0,
            f: 1.0,
        },
    );
    let m = floats(&mut c, GL_PROJECTION_MATRIX);
    assert!(close(
        &m,
        &[1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, -1.0, -1.0, 0.0, 1.0]
    ));
    run(&mut c, C::LoadIdentity);
    run(
        &mut c,
        C::Frustum {
            l: -1.0,
            r: 1.0,
            b: -1.0,
            t: 1.0,
            n: 1.0,
            f: 3.0,
        },
    );
    let m = floats(&mut c, GL_PROJECTION_MATRIX);
    assert!(close(
        &m,
        &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -2.0, -1.0, 0.0, 0.0, -3.0, 0.0]
    ));
    run(&mut c, C::MatrixMode { mode: GL_MODELVIEW });
    let m: [f32; 16] = std::array::from_fn(|i| i as f32);
    run(&mut c, C::LoadTransposeMatrix { m });
    let t = floats(&mut c, GL_TRANSPOSE_MODELVIEW_MATRIX);
    assert_eq!(t, m.to_vec());
    run(&mut c, C::LoadIdentity);
    run(&mut c, C::PushMatrix);
    run(
        &mut c,
        C::Rotate {
            angle: 90.0,
            x: 0.0,
            y: 0.0,
            z: 1.0,
        },
    );
    run(
        &mut c,
        C::Scale {
            x: 2.0,
            y: 2.0,
            z: 2.0,
        },
    );
    let m = floats(&mut c, GL_MODELVIEW_MATRIX);
    assert!(close(
        &m,
        &[0.0, 2.0, 0.0, 0.0, -2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    ));
    run(&mut c, C::PopMatrix);
    assert_eq!(floats(&mut c, GL_MODELVIEW_MATRIX)[0], 1.0);
    run(
        &mut c,
        C::MultTransposeMatrix {
            m: Mat4Translate::m(),
        },
    );
    assert_eq!(floats(&mut c, GL_MODELVIEW_MATRIX)[12..15], [5.0, 6.0, 7.0]);
    // Matrix elements are no colours: integer queries round them (spec 6.1.2).
    assert_eq!(ints(&mut c, GL_MODELVIEW_MATRIX)[12..16], [5, 6, 7, 1]);
    no_error(&mut c);
}

/// A translation by (5, 6, 7) written row-major, as glMultTransposeMatrix takes it.
struct Mat4Translate;
impl Mat4Translate {
    fn m() -> [f32; 16] {
        [
            1.0, 0.0, 0.0, 5.0, 0.0, 1.0, 0.0, 6.0, 0.0, 0.0, 1.0, 7.0, 0.0, 0.0, 0.0, 1.0,
        ]
    }
}

#[test]
fn clamping_and_limits() {
    let mut c = ctx();
    run(
        &mut c,
        C::Viewport {
            x: -5,
            y: 3,
            w: 100_000,
            h: 7,
        },
    );
    assert_eq!(ints(&mut c, GL_VIEWPORT), [-5, 3, 16384, 7]);
    run(
        &mut c,
        C::AlphaFunc {
            func: GL_GREATER,
            reference: 1.5,
        },
    );
    assert_eq!(floats(&mut c, GL_ALPHA_TEST_REF), [1.0]);
    run(
        &mut c,
        C::StencilFunc {
            func: GL_EQUAL,
            reference: 1000,
            mask: 0xF0,
        },
    );
    assert_eq!(ints(&mut c, GL_STENCIL_REF), [255]);
    assert_eq!(ints(&mut c, GL_STENCIL_VALUE_MASK), [0xF0]);
    run(
        &mut c,
        C::LineStipple {
            factor: 1000,
            pattern: 0x00FF,
        },
    );
    assert_eq!(ints(&mut c, GL_LINE_STIPPLE_REPEAT), [256]);
    assert_eq!(ints(&mut c, GL_LINE_STIPPLE_PATTERN), [0xFF]);
    run(
        &mut c,
        C::ClearAccum {
            c: [-2.0, 0.5, 3.0, 0.0],
        },
    );
    assert_eq!(floats(&mut c, GL_ACCUM_CLEAR_VALUE), [-1.0, 0.5, 1.0, 0.0]);
    run(&mut c, C::ClearDepth { d: 7.0 });
    assert_eq!(doubles(&mut c, GL_DEPTH_CLEAR_VALUE), [1.0]);
    run(
        &mut c,
        C::SampleCoverage {
            value: -3.0,
            invert: true,
        },
    );
    assert_eq!(floats(&mut c, GL_SAMPLE_COVERAGE_VALUE), [0.0]);
    assert_eq!(bools(&mut c, GL_SAMPLE_COVERAGE_INVERT), [true]);
    run(
        &mut c,
        C::BlendColor {
            c: [2.0, 0.5, -1.0, 1.0],
        },
    );
    assert_eq!(floats(&mut c, GL_BLEND_COLOR), [1.0, 0.5, 0.0, 1.0]);
    run(
        &mut c,
        C::Fog {
            pname: GL_FOG_COLOR,
            params: pf([2.0, 0.25, -1.0, 1.0]),
        },
    );
    assert_eq!(floats(&mut c, GL_FOG_COLOR), [1.0, 0.25, 0.0, 1.0]);
    no_error(&mut c);
}

#[test]
fn setters_round_trip() {
    let mut c = ctx();
    run(
        &mut c,
        C::PolygonMode {
            face: GL_BACK,
            mode: GL_LINE,
        },
    );
    assert_eq!(
        ints(&mut c, GL_POLYGON_MODE),
        [GL_FILL as i32, GL_LINE as i32]
    );
    run(
        &mut c,
        C::BlendFuncSeparate {
            src_rgb: GL_SRC_ALPHA,
            dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
            src_alpha: GL_SRC_ALPHA_SATURATE,
            dst_alpha: GL_CONSTANT_ALPHA,
        },
    );
    assert_eq!(ints(&mut c, GL_BLEND_SRC), [GL_SRC_ALPHA as i32]);
    assert_eq!(
        ints(&mut c, GL_BLEND_DST_RGB),
        [GL_ONE_MINUS_SRC_ALPHA as i32]
    );
    assert_eq!(
        ints(&mut c, GL_BLEND_SRC_ALPHA),
        [GL_SRC_ALPHA_SATURATE as i32]
    );
    assert_eq!(ints(&mut c, GL_BLEND_DST_ALPHA), [GL_CONSTANT_ALPHA as i32]);
    run(
        &mut c,
        C::Fog {
            pname: GL_FOG_MODE,
            params: pf([GL_LINEAR as f32, 0.0, 0.0, 0.0]),
        },
    );
    assert_eq!(ints(&mut c, GL_FOG_MODE), [GL_LINEAR as i32]);
    run(
        &mut c,
        C::Hint {
            target: GL_FOG_HINT,
            mode: GL_NICEST,
        },
    );
    assert_eq!(ints(&mut c, GL_FOG_HINT), [GL_NICEST as i32]);
    run(
        &mut c,
        C::TexEnv {
            target: GL_TEXTURE_ENV,
            pname: GL_SOURCE2_RGB,
            params: Params::I([GL_TEXTURE3 as i32, 0, 0, 0]),
        },
    );
    let r = run(
        &mut c,
        C::GetTexEnv {
            target: GL_TEXTURE_ENV,
            pname: GL_SOURCE2_RGB,
        },
    );
    assert_eq!(r, Reply::Floats(vec![GL_TEXTURE3 as f32]));
    run(
        &mut c,
        C::ActiveTexture {
            texture: GL_TEXTURE2,
        },
    );
    run(&mut c, C::Enable { cap: GL_TEXTURE_2D });
    run(
        &mut c,
        C::Enable {
            cap: GL_TEXTURE_GEN_Q,
        },
    );
    assert!(enabled(&mut c, GL_TEXTURE_2D));
    run(
        &mut c,
        C::ActiveTexture {
            texture: GL_TEXTURE0,
        },
    );
    assert!(!enabled(&mut c, GL_TEXTURE_2D));
    assert!(!enabled(&mut c, GL_TEXTURE_GEN_Q));
    run(&mut c, C::Enable { cap: GL_LIGHT5 });
    run(
        &mut c,
        C::Enable {
            cap: GL_MAP2_VERTEX_4,
        },
    );
    assert_eq!(bools(&mut c, GL_LIGHT5), [true]);
    assert!(enabled(&mut c, GL_MAP2_VERTEX_4));
    run(
        &mut c,
        C::PixelStore {
            pname: GL_UNPACK_LSB_FIRST,
            param: 1.0,
        },
    );
    assert_eq!(bools(&mut c, GL_UNPACK_LSB_FIRST), [true]);
    run(
        &mut c,
        C::PixelTransfer {
            pname: GL_RED_SCALE,
            param: 2.5,
        },
    );
    assert_eq!(floats(&mut c, GL_RED_SCALE), [2.5]);
    run(
        &mut c,
        C::PixelMap {
            map: GL_PIXEL_MAP_I_TO_G,
            values: vec![0.0, 0.5, 1.0, 0.25].into(),
        },
    );
    assert_eq!(ints(&mut c, GL_PIXEL_MAP_I_TO_G_SIZE), [4]);
    run(&mut c, C::PixelZoom { x: 2.0, y: -1.0 });
    assert_eq!(floats(&mut c, GL_ZOOM_Y), [-1.0]);
    run(
        &mut c,
        C::Map1 {
            target: GL_MAP1_VERTEX_3,
            u1: 0.0,
            u2: 2.0,
            order: 2,
            points: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0].into(),
        },
    );
    let r = get_map(&mut c, GL_MAP1_VERTEX_3, GL_COEFF);
    assert_eq!(r, Reply::Doubles(vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]));
    let r = get_map(&mut c, GL_MAP1_VERTEX_3, GL_DOMAIN);
    assert_eq!(r, Reply::Doubles(vec![0.0, 2.0]));
    run(
        &mut c,
        C::MapGrid2 {
            un: 4,
            u1: 0.0,
            u2: 1.0,
            vn: 5,
            v1: -1.0,
            v2: 1.0,
        },
    );
    assert_eq!(ints(&mut c, GL_MAP2_GRID_SEGMENTS), [4, 5]);
    run(
        &mut c,
        C::DrawBuffer {
            buf: GL_FRONT_AND_BACK,
        },
    );
    assert_eq!(ints(&mut c, GL_DRAW_BUFFER), [GL_FRONT_AND_BACK as i32]);
    no_error(&mut c);
}

#[test]
fn polygon_stipple_round_trip_honours_pixel_store() {
    let mut c = ctx();
    let pattern: Vec<u8> = (0..128u32).map(|i| (i * 37 % 251) as u8).collect();
    let stipple = c.client_pixels(pattern.clone());
    run(&mut c, C::PolygonStipple { pattern: stipple });
    let r = run(&mut c, C::GetPolygonStipple { dest: vec![0; 128] });
    assert_eq!(r, Reply::Bytes(pattern.clone()));
    // LSB_FIRST on pack reverses the bits of every byte.
    run(
        &mut c,
        C::PixelStore {
            pname: GL_PACK_LSB_FIRST,
            param: 1.0,
        },
    );
    let rev: Vec<u8> = pattern.iter().map(|b| b.reverse_bits()).collect();
    let r = run(&mut c, C::GetPolygonStipple { dest: vec![0; 128] });
    assert_eq!(r, Reply::Bytes(rev));
    // ROW_LENGTH 64 with alignment 4: rows are 8 bytes apart; skipped bytes keep their value.
    run(
        &mut c,
        C::PixelStore {
            pname: GL_PACK_LSB_FIRST,
            param: 0.0,
        },
    );
    run(
        &mut c,
        C::PixelStore {
            pname: GL_PACK_ROW_LENGTH,
            param: 64.0,
        },
    );
    let r = run(
        &mut c,
        C::GetPolygonStipple {
            dest: vec![0xAA; 256],
        },
    );
    let Reply::Bytes(out) = r else { panic!() };
    for y in 0..32 {
        assert_eq!(out[y * 8..y * 8 + 4], pattern[y * 4..y * 4 + 4]);
        assert_eq!(out[y * 8 + 4..y * 8 + 8], [0xAA; 4]);
    }
    no_error(&mut c);
}

#[test]
fn arrays_and_client_arrays() {
    let mut c = ctx();
    run(
        &mut c,
        C::ClientActiveTexture {
            texture: GL_TEXTURE1,
        },
    );
    run(
        &mut c,
        C::InterleavedArrays {
            format: GL_T2F_C4UB_V3F,
            stride: 0,
            offset: 0,
        },
    );
    assert!(enabled(&mut c, GL_TEXTURE_COORD_ARRAY));
    assert!(enabled(&mut c, GL_COLOR_ARRAY));
    assert!(enabled(&mut c, GL_VERTEX_ARRAY));
    assert!(!enabled(&mut c, GL_NORMAL_ARRAY));
    assert_eq!(ints(&mut c, GL_COLOR_ARRAY_TYPE), [GL_UNSIGNED_BYTE as i32]);
    assert_eq!(ints(&mut c, GL_VERTEX_ARRAY_STRIDE), [24]);
    assert_eq!(
        run(
            &mut c,
            C::GetPointerv {
                pname: GL_COLOR_ARRAY_POINTER
            }
        ),
        Reply::Pointer(8)
    );
    assert_eq!(
        run(
            &mut c,
            C::GetPointerv {
                pname: GL_VERTEX_ARRAY_POINTER
            }
        ),
        Reply::Pointer(12)
    );
    let info = c.client_arrays();
    assert_eq!(info.len(), 3);
    let tex = info
        .iter()
        .find(|a| a.kind == crate::types::ArrayKind::TexCoord(1))
        .unwrap();
    assert_eq!((tex.offset, tex.stride, tex.element_size), (0, 24, 8));
    // An array recorded while a buffer is bound is not a client array.
    c.state.arrays.array_buffer = 7;
    run(
        &mut c,
        C::NormalPointer {
            ty: GL_SHORT,
            stride: 0,
            offset: 16,
        },
    );
    run(
        &mut c,
        C::EnableClientState {
            array: GL_NORMAL_ARRAY,
        },
    );
    assert_eq!(ints(&mut c, GL_NORMAL_ARRAY_BUFFER_BINDING), [7]);
    assert_eq!(c.client_arrays().len(), 3);
    c.state.arrays.array_buffer = 0;
    run(
        &mut c,
        C::NormalPointer {
            ty: GL_SHORT,
            stride: 0,
            offset: 16,
        },
    );
    let n = c
        .client_arrays()
        .into_iter()
        .find(|a| a.kind == crate::types::ArrayKind::Normal)
        .unwrap();
    assert_eq!((n.stride, n.element_size), (6, 6));
    no_error(&mut c);
}

#[test]
fn strings_and_error_flag() {
    let mut c = ctx();
    assert_eq!(
        run(&mut c, C::GetString { name: GL_VENDOR }),
        Reply::Str("softgl".into())
    );
    assert_eq!(
        run(&mut c, C::GetString { name: GL_VERSION }),
        Reply::Str("1.5 softgl 0.1.0".into())
    );
    let Reply::Str(r) = run(&mut c, C::GetString { name: GL_RENDERER }) else {
        panic!()
    };
    assert!(r.starts_with("softgl (") && r.ends_with(" threads)"), "{r}");
    let Reply::Str(ext) = run(
        &mut c,
        C::GetString {
            name: GL_EXTENSIONS,
        },
    ) else {
        panic!()
    };
    assert!(ext.split(' ').any(|e| e == "GL_ARB_multitexture"));
    assert!(!ext.contains("GL_ARB_imaging"));
    no_error(&mut c);
}

#[test]
fn color_material_tracks_the_current_colour() {
    let mut c = ctx();
    run(
        &mut c,
        C::Color {
            c: [0.25, 0.5, 0.75, 1.0],
        },
    );
    run(
        &mut c,
        C::ColorMaterial {
            face: GL_BACK,
            mode: GL_EMISSION,
        },
    );
    let back = C::GetMaterial {
        face: GL_BACK,
        pname: GL_EMISSION,
    };
    assert_eq!(
        run(&mut c, back.clone()),
        Reply::Floats(vec![0.0, 0.0, 0.0, 1.0])
    );
    run(
        &mut c,
        C::Enable {
            cap: GL_COLOR_MATERIAL,
        },
    );
    assert_eq!(run(&mut c, back), Reply::Floats(vec![0.25, 0.5, 0.75, 1.0]));
    let front = C::GetMaterial {
        face: GL_FRONT,
        pname: GL_EMISSION,
    };
    assert_eq!(run(&mut c, front), Reply::Floats(vec![0.0, 0.0, 0.0, 1.0]));
    // A tracked parameter ignores glMaterial (as in Mesa); the others take it.
    let ones = pf([1.0; 4]);
    run(
        &mut c,
        C::Material {
            face: GL_FRONT_AND_BACK,
            pname: GL_EMISSION,
            params: ones,
        },
    );
    let back = C::GetMaterial {
        face: GL_BACK,
        pname: GL_EMISSION,
    };
    assert_eq!(run(&mut c, back), Reply::Floats(vec![0.25, 0.5, 0.75, 1.0]));
    let front = C::GetMaterial {
        face: GL_FRONT,
        pname: GL_EMISSION,
    };
    assert_eq!(run(&mut c, front), Reply::Floats(vec![1.0; 4]));
    run(
        &mut c,
        C::ColorMaterial {
            face: GL_FRONT_AND_BACK,
            mode: GL_AMBIENT_AND_DIFFUSE,
        },
    );
    let diffuse = C::GetMaterial {
        face: GL_FRONT,
        pname: GL_DIFFUSE,
    };
    assert_eq!(
        run(&mut c, diffuse),
        Reply::Floats(vec![0.25, 0.5, 0.75, 1.0])
    );
    no_error(&mut c);
}

#[test]
fn interleaved_arrays_table_2_5() {
    // (format, tex size, colour (size, type, offset), normal offset, vertex (size, offset), stride)
    let ub = GL_UNSIGNED_BYTE;
    let fl = GL_FLOAT;
    type Row = (
        u32,
        Option<i32>,
        Option<(i32, u32, usize)>,
        Option<usize>,
        (i32, usize),
        i32,
    );
    let rows: [Row; 14] = [
        (GL_V2F, None, None, None, (2, 0), 8),
        (GL_V3F, None, None, None, (3, 0), 12),
        (GL_C4UB_V2F, None, Some((4, ub, 0)), None, (2, 4), 12),
        (GL_C4UB_V3F, None, Some((4, ub, 0)), None, (3, 4), 16),
        (GL_C3F_V3F, None, Some((3, fl, 0)), None, (3, 12), 24),
        (GL_N3F_V3F, None, None, Some(0), (3, 12), 24),
        (
            GL_C4F_N3F_V3F,
            None,
            Some((4, fl, 0)),
            Some(16),
            (3, 28),
            40,
        ),
        (GL_T2F_V3F, Some(2), None, None, (3, 8), 20),
        (GL_T4F_V4F, Some(4), None, None, (4, 16), 32),
        (
            GL_T2F_C4UB_V3F,
            Some(2),
            Some((4, ub, 8)),
            None,
            (3, 12),
            24,
        ),
        (GL_T2F_C3F_V3F, Some(2), Some((3, fl, 8)), None, (3, 20), 32),
        (GL_T2F_N3F_V3F, Some(2), None, Some(8), (3, 20), 32),
        (
            GL_T2F_C4F_N3F_V3F,
            Some(2),
            Some((4, fl, 8)),
            Some(24),
            (3, 36),
            48,
        ),
        (
            GL_T4F_C4F_N3F_V4F,
            Some(4),
            Some((4, fl, 16)),
            Some(32),
            (4, 44),
            60,
        ),
    ];
    // Client memory (pointers are offsets in the client block, from 0) and a bound buffer.
    for (buffer, base) in [(0, 0u64), (7, 4096u64)] {
        for (format, tex, color, normal, (vsize, voff), stride) in rows {
            for given in [0, 100] {
                let mut c = ctx();
                c.state.arrays.array_buffer = buffer;
                for array in [
                    GL_EDGE_FLAG_ARRAY,
                    GL_INDEX_ARRAY,
                    GL_FOG_COORD_ARRAY,
                    GL_SECONDARY_COLOR_ARRAY,
                    GL_NORMAL_ARRAY,
                    GL_COLOR_ARRAY,
                    GL_TEXTURE_COORD_ARRAY,
                ] {
                    run(&mut c, C::EnableClientState { array });
                }
                run(
                    &mut c,
                    C::InterleavedArrays {
                        format,
                        stride: given,
                        offset: base,
                    },
                );
                no_error(&mut c);
                let want_stride = if given == 0 { stride } else { given };
                let ptr = |c: &mut Context, pname| match run(c, C::GetPointerv { pname }) {
                    Reply::Pointer(p) => p,
                    r => panic!("{r:?}"),
                };
                for array in [
                    GL_EDGE_FLAG_ARRAY,
                    GL_INDEX_ARRAY,
                    GL_FOG_COORD_ARRAY,
                    GL_SECONDARY_COLOR_ARRAY,
                ] {
                    assert!(!enabled(&mut c, array), "{format:#x}");
                }
                assert!(enabled(&mut c, GL_VERTEX_ARRAY));
                assert_eq!(ints(&mut c, GL_VERTEX_ARRAY_SIZE), [vsize]);
                assert_eq!(ints(&mut c, GL_VERTEX_ARRAY_STRIDE), [want_stride]);
                assert_eq!(
                    ptr(&mut c, GL_VERTEX_ARRAY_POINTER),
                    base + voff as u64,
                    "{format:#x}"
                );
                assert_eq!(enabled(&mut c, GL_TEXTURE_COORD_ARRAY), tex.is_some());
                if let Some(st) = tex {
                    assert_eq!(ints(&mut c, GL_TEXTURE_COORD_ARRAY_SIZE), [st]);
                    assert_eq!(ptr(&mut c, GL_TEXTURE_COORD_ARRAY_POINTER), base);
                }
                assert_eq!(enabled(&mut c, GL_COLOR_ARRAY), color.is_some());
                if let Some((sc, ty, off)) = color {
                    assert_eq!(ints(&mut c, GL_COLOR_ARRAY_SIZE), [sc]);
                    assert_eq!(ints(&mut c, GL_COLOR_ARRAY_TYPE), [ty as i32]);
                    assert_eq!(ints(&mut c, GL_COLOR_ARRAY_STRIDE), [want_stride]);
                    assert_eq!(
                        ptr(&mut c, GL_COLOR_ARRAY_POINTER),
                        base + off as u64,
                        "{format:#x}"
                    );
                }
                assert_eq!(enabled(&mut c, GL_NORMAL_ARRAY), normal.is_some());
                if let Some(off) = normal {
                    assert_eq!(
                        ptr(&mut c, GL_NORMAL_ARRAY_POINTER),
                        base + off as u64,
                        "{format:#x}"
                    );
                }
            }
        }
    }
}

#[test]
fn map2_points_are_stored_u_major_like_mesa() {
    let mut c = ctx();
    // uorder 2, vorder 3, one value per point: R_ij = 10 i + j, packed j-major by the C ABI.
    let mut points = vec![0.0; 6];
    for i in 0..2 {
        for j in 0..3 {
            points[j * 2 + i] = (10 * i + j) as f64;
        }
    }
    run(
        &mut c,
        C::Map2 {
            target: GL_MAP2_INDEX,
            u1: 0.0,
            u2: 1.0,
            uorder: 2,
            v1: 0.0,
            v2: 1.0,
            vorder: 3,
            points: points.into(),
        },
    );
    let r = get_map(&mut c, GL_MAP2_INDEX, GL_COEFF);
    // What Mesa's glGetMapfv returns for the same glMap2f call.
    assert_eq!(r, Reply::Doubles(vec![0.0, 1.0, 2.0, 10.0, 11.0, 12.0]));
    let r = get_map(&mut c, GL_MAP2_INDEX, GL_ORDER);
    assert_eq!(r, Reply::Doubles(vec![2.0, 3.0]));
    no_error(&mut c);
}

#[test]
fn enable_accepts_client_arrays_as_mesa_does() {
    // glEnable(GL_VERTEX_ARRAY) is glEnableClientState(GL_VERTEX_ARRAY) (Mesa's behaviour;
    // piglit's line-flat-clip-color relies on it); other unknown caps stay INVALID_ENUM.
    let mut c = ctx();
    for array in [GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY] {
        run(&mut c, C::Enable { cap: array });
        no_error(&mut c);
        assert!(enabled(&mut c, array), "{array:#x}");
        run(&mut c, C::Disable { cap: array });
        no_error(&mut c);
        assert!(!enabled(&mut c, array), "{array:#x}");
    }
    run(
        &mut c,
        C::Enable {
            cap: GL_VERTEX_ARRAY_POINTER,
        },
    );
    assert_eq!(error(&mut c), GL_INVALID_ENUM);
}
