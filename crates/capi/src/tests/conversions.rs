//! Every canonicalisation rule: table 2.9 normalisation, default components, parameter
//! counts by pname, vector and scalar forms, aliases.

use gl::enums::*;
use gl::{Command, GlError, Params};

use super::{take_errors, take_log, TestCtx};
use crate::*;

fn close(a: &[f32], b: &[f32]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6)
}

fn colors(log: &[Command]) -> Vec<Vec<f32>> {
    log.iter()
        .map(|c| match c {
            Command::Color { c } => c.to_vec(),
            Command::SecondaryColor { c } => c.to_vec(),
            Command::Normal { n } => n.to_vec(),
            other => panic!("not a colour: {other:?}"),
        })
        .collect()
}

#[test]
fn color_normalisation_table_2_9() {
    let _c = TestCtx::new(4, 4);
    glColor3ub(255, 0, 51);
    glColor4b(127, -128, 0, 0);
    glColor3us(65535, 0, 13107);
    glColor4s(32767, -32768, 0, 32767);
    glColor3ui(u32::MAX, 0, 0);
    glColor4i(i32::MAX, i32::MIN, 0, i32::MAX);
    glColor3f(0.25, 2.0, -1.0);
    glColor4d(0.5, 0.25, 0.125, 0.0);
    let v = [0u8, 128, 255, 64];
    // SAFETY: v has 4 values.
    unsafe { glColor4ubv(v.as_ptr()) };
    let vb = [-1i8, 1, 127];
    // SAFETY: vb has 3 values.
    unsafe { glColor3bv(vb.as_ptr()) };
    let want: [[f32; 4]; 10] = [
        [1.0, 0.0, 0.2, 1.0],
        [1.0, -1.0, 1.0 / 255.0, 1.0 / 255.0],
        [1.0, 0.0, 0.2, 1.0],
        [1.0, -1.0, 1.0 / 65535.0, 1.0],
        [1.0, 0.0, 0.0, 1.0],
        [1.0, -1.0, 1.0 / 4294967295.0, 1.0],
        [0.25, 2.0, -1.0, 1.0],
        [0.5, 0.25, 0.125, 0.0],
        [0.0, 128.0 / 255.0, 1.0, 64.0 / 255.0],
        [-1.0 / 255.0, 3.0 / 255.0, 1.0, 1.0],
    ];
    let got = colors(&take_log());
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(&want) {
        assert!(close(g, w), "{g:?} != {w:?}");
    }
}

#[test]
fn normals_and_secondary_colors_normalise() {
    let _c = TestCtx::new(4, 4);
    glNormal3b(127, -128, 0);
    glNormal3s(32767, 0, -32768);
    glNormal3d(0.5, 0.0, -2.0);
    let n = [i32::MAX, 0, i32::MIN];
    // SAFETY: 3 values.
    unsafe { glNormal3iv(n.as_ptr()) };
    glSecondaryColor3ubEXT(255, 0, 51);
    glSecondaryColor3us(0, 65535, 0);
    glSecondaryColor3f(0.5, 0.5, 0.5);
    let want: [[f32; 3]; 7] = [
        [1.0, -1.0, 1.0 / 255.0],
        [1.0, 1.0 / 65535.0, -1.0],
        [0.5, 0.0, -2.0],
        [1.0, 1.0 / 4294967295.0, -1.0],
        [1.0, 0.0, 0.2],
        [0.0, 1.0, 0.0],
        [0.5, 0.5, 0.5],
    ];
    let got = colors(&take_log());
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(&want) {
        assert!(close(g, w), "{g:?} != {w:?}");
    }
}

#[test]
fn positions_and_texcoords_fill_defaults() {
    let _c = TestCtx::new(4, 4);
    glVertex2s(1, 2);
    let v3 = [3, 4, 5];
    // SAFETY: 3 values.
    unsafe { glVertex3iv(v3.as_ptr()) };
    let v4 = [1.5f64, 2.5, 3.5, 4.5];
    // SAFETY: 4 values.
    unsafe { glVertex4dv(v4.as_ptr()) };
    glTexCoord1f(0.5);
    glTexCoord2i(1, 2);
    let t3 = [1i16, 2, 3];
    // SAFETY: 3 values.
    unsafe { glTexCoord3sv(t3.as_ptr()) };
    glMultiTexCoord2fARB(GL_TEXTURE1, 0.25, 0.75);
    glMultiTexCoord1d(GL_TEXTURE2, 2.0);
    glRasterPos2i(7, 8);
    glRasterPos3f(1.0, 2.0, 3.0);
    glWindowPos2iARB(3, 4);
    glWindowPos3d(1.0, 2.0, 0.5);
    let r1 = [1i16, 2];
    let r2 = [3i16, 4];
    // SAFETY: 2 values each.
    unsafe { glRectsv(r1.as_ptr(), r2.as_ptr()) };
    glRectf(0.5, 1.5, 2.5, 3.5);
    glIndexub(3);
    glIndexd(2.5);
    glFogCoorddEXT(0.5);
    let f = [0u8];
    // SAFETY: 1 value.
    unsafe { glEdgeFlagv(f.as_ptr()) };
    glEdgeFlag(1);
    glEvalCoord1f(0.5);
    glEvalCoord2d(0.25, 0.75);
    assert_eq!(
        take_log(),
        vec![
            Command::Vertex {
                v: [1.0, 2.0, 0.0, 1.0]
            },
            Command::Vertex {
                v: [3.0, 4.0, 5.0, 1.0]
            },
            Command::Vertex {
                v: [1.5, 2.5, 3.5, 4.5]
            },
            Command::TexCoord {
                unit: 0,
                t: [0.5, 0.0, 0.0, 1.0]
            },
            Command::TexCoord {
                unit: 0,
                t: [1.0, 2.0, 0.0, 1.0]
            },
            Command::TexCoord {
                unit: 0,
                t: [1.0, 2.0, 3.0, 1.0]
            },
            Command::MultiTexCoord {
                target: GL_TEXTURE1,
                t: [0.25, 0.75, 0.0, 1.0]
            },
            Command::MultiTexCoord {
                target: GL_TEXTURE2,
                t: [2.0, 0.0, 0.0, 1.0]
            },
            Command::RasterPos {
                v: [7.0, 8.0, 0.0, 1.0]
            },
            Command::RasterPos {
                v: [1.0, 2.0, 3.0, 1.0]
            },
            Command::WindowPos { v: [3.0, 4.0, 0.0] },
            Command::WindowPos { v: [1.0, 2.0, 0.5] },
            Command::Rect {
                r: [1.0, 2.0, 3.0, 4.0]
            },
            Command::Rect {
                r: [0.5, 1.5, 2.5, 3.5]
            },
            Command::Index { i: 3.0 },
            Command::Index { i: 2.5 },
            Command::FogCoord { f: 0.5 },
            Command::EdgeFlag { flag: false },
            Command::EdgeFlag { flag: true },
            Command::EvalCoord1 { u: 0.5 },
            Command::EvalCoord2 { u: 0.25, v: 0.75 },
        ]
    );
    assert!(take_errors().is_empty());
}

#[test]
fn params_read_as_many_values_as_the_pname_takes() {
    let _c = TestCtx::new(4, 4);
    let amb = [1, 2, 3, 4];
    let dir = [1.0f32, 2.0, 3.0];
    let plane = [1.0f64, 2.0, 3.0, 4.0];
    let atten = [1.0f32, 0.5, 0.25];
    // SAFETY: each array holds the values its pname takes.
    unsafe {
        glLightiv(GL_LIGHT0, GL_AMBIENT, amb.as_ptr());
        glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir.as_ptr());
        glTexGendv(GL_S, GL_OBJECT_PLANE, plane.as_ptr());
        glPointParameterfvARB(GL_POINT_DISTANCE_ATTENUATION, atten.as_ptr());
        glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, amb.as_ptr());
        glMaterialfv(GL_FRONT, GL_COLOR_INDEXES, dir.as_ptr());
    }
    glMaterialf(GL_FRONT, GL_SHININESS, 5.0);
    glFogi(GL_FOG_MODE, GL_LINEAR as i32);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE as i32);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -2.0);
    glPointParameteri(GL_POINT_SIZE_MIN, 2);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as i32);
    assert_eq!(
        take_log(),
        vec![
            Command::Light {
                light: GL_LIGHT0,
                pname: GL_AMBIENT,
                params: Params::I([1, 2, 3, 4])
            },
            Command::Light {
                light: GL_LIGHT1,
                pname: GL_SPOT_DIRECTION,
                params: Params::F([1.0, 2.0, 3.0, 0.0])
            },
            Command::TexGen {
                coord: GL_S,
                pname: GL_OBJECT_PLANE,
                params: Params::D([1.0, 2.0, 3.0, 4.0])
            },
            Command::PointParameter {
                pname: GL_POINT_DISTANCE_ATTENUATION,
                params: Params::F([1.0, 0.5, 0.25, 0.0])
            },
            Command::TexParameter {
                target: GL_TEXTURE_2D,
                pname: GL_TEXTURE_BORDER_COLOR,
                params: Params::I([1, 2, 3, 4])
            },
            Command::Material {
                face: GL_FRONT,
                pname: GL_COLOR_INDEXES,
                params: Params::F([1.0, 2.0, 3.0, 0.0])
            },
            Command::Material {
                face: GL_FRONT,
                pname: GL_SHININESS,
                params: Params::F([5.0, 0.0, 0.0, 0.0])
            },
            Command::Fog {
                pname: GL_FOG_MODE,
                params: Params::I([GL_LINEAR as i32, 0, 0, 0])
            },
            Command::LightModel {
                pname: GL_LIGHT_MODEL_TWO_SIDE,
                params: Params::I([1, 0, 0, 0])
            },
            Command::TexEnv {
                target: GL_TEXTURE_ENV,
                pname: GL_TEXTURE_ENV_MODE,
                params: Params::I([GL_MODULATE as i32, 0, 0, 0])
            },
            Command::TexParameter {
                target: GL_TEXTURE_2D,
                pname: GL_TEXTURE_MIN_LOD,
                params: Params::F([-2.0, 0.0, 0.0, 0.0])
            },
            Command::PointParameter {
                pname: GL_POINT_SIZE_MIN,
                params: Params::I([2, 0, 0, 0])
            },
            Command::TexGen {
                coord: GL_T,
                pname: GL_TEXTURE_GEN_MODE,
                params: Params::I([GL_SPHERE_MAP as i32, 0, 0, 0])
            },
        ]
    );
}

#[test]
fn scalar_forms_reject_vector_pnames_and_null_vectors_are_invalid_value() {
    let _c = TestCtx::new(4, 4);
    glLightf(GL_LIGHT0, GL_AMBIENT, 1.0);
    glFogf(GL_FOG_COLOR, 1.0);
    glTexGenf(GL_S, GL_EYE_PLANE, 1.0);
    glPointParameterfEXT(GL_POINT_DISTANCE_ATTENUATION, 1.0);
    glMaterialf(GL_FRONT, GL_AMBIENT, 1.0);
    // The server raises INVALID_ENUM (after the Begin/End rule; compiled into lists).
    assert_eq!(
        take_log(),
        [false, false, false, false, true]
            .map(|material| Command::ScalarFormError { material })
            .to_vec()
    );
    // SAFETY: null is checked before any read.
    unsafe {
        glLightfv(GL_LIGHT0, GL_AMBIENT, std::ptr::null());
        glColor3fv(std::ptr::null());
        glLoadMatrixf(std::ptr::null());
    }
    assert!(take_log().is_empty());
    assert_eq!(take_errors(), vec![GlError::InvalidValue; 3]);
    // An unknown pname reads nothing (null is fine) and the server judges it.
    // SAFETY: nothing is read for an unknown pname.
    unsafe { glLightfv(GL_LIGHT0, 0x1234, std::ptr::null()) };
    assert_eq!(
        take_log(),
        vec![Command::Light {
            light: GL_LIGHT0,
            pname: 0x1234,
            params: Params::F([0.0; 4])
        }]
    );
}

#[test]
fn simple_commands_and_matrices() {
    let _c = TestCtx::new(4, 4);
    let m: Vec<f64> = (0..16).map(|i| i as f64).collect();
    // SAFETY: 16 values.
    unsafe { glLoadMatrixd(m.as_ptr()) };
    glRotated(90.0, 0.0, 0.0, 1.0);
    glColorMask(1, 0, 1, 0);
    glClearColor(0.1, 0.2, 0.3, 0.4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 2, 3, 4, 5);
    glBlendFuncSeparateEXT(GL_ONE, GL_ZERO, GL_SRC_ALPHA, GL_DST_ALPHA);
    let eq = [1.0, 0.0, 0.0, -0.5];
    // SAFETY: 4 values.
    unsafe { glClipPlane(GL_CLIP_PLANE0, eq.as_ptr()) };
    let mf: Vec<f32> = (0..16).map(|i| i as f32).collect();
    assert_eq!(
        take_log(),
        vec![
            Command::LoadMatrix {
                m: mf.clone().try_into().unwrap()
            },
            Command::Rotate {
                angle: 90.0,
                x: 0.0,
                y: 0.0,
                z: 1.0
            },
            Command::ColorMask {
                r: true,
                g: false,
                b: true,
                a: false
            },
            Command::ClearColor {
                c: [0.1, 0.2, 0.3, 0.4]
            },
            Command::PixelStore {
                pname: GL_UNPACK_ALIGNMENT,
                param: 1.0
            },
            Command::CopyTexSubImage {
                target: GL_TEXTURE_1D,
                level: 0,
                xoff: 2,
                yoff: 0,
                zoff: 0,
                x: 3,
                y: 4,
                w: 5,
                h: 1
            },
            Command::BlendFuncSeparate {
                src_rgb: GL_ONE,
                dst_rgb: GL_ZERO,
                src_alpha: GL_SRC_ALPHA,
                dst_alpha: GL_DST_ALPHA
            },
            Command::ClipPlane {
                plane: GL_CLIP_PLANE0,
                eq
            },
        ]
    );
}

#[test]
fn call_lists_converts_all_ten_types() {
    let _c = TestCtx::new(4, 4);
    let b = [-1i8, 2];
    let ub = [200u8, 3];
    let two = [1u8, 2, 3, 4];
    let three = [1u8, 2, 3];
    let four = [1u8, 0, 0, 2];
    let f = [5.0f32, 7.9];
    let s = [-2i16];
    let us = [65535u16];
    let i = [-3i32];
    let ui = [70000u32];
    // SAFETY: each array holds n values of its type.
    unsafe {
        glCallLists(2, GL_BYTE, b.as_ptr().cast());
        glCallLists(2, GL_UNSIGNED_BYTE, ub.as_ptr().cast());
        glCallLists(2, GL_2_BYTES, two.as_ptr().cast());
        glCallLists(1, GL_3_BYTES, three.as_ptr().cast());
        glCallLists(1, GL_4_BYTES, four.as_ptr().cast());
        glCallLists(2, GL_FLOAT, f.as_ptr().cast());
        glCallLists(1, GL_SHORT, s.as_ptr().cast());
        glCallLists(1, GL_UNSIGNED_SHORT, us.as_ptr().cast());
        glCallLists(1, GL_INT, i.as_ptr().cast());
        glCallLists(1, GL_UNSIGNED_INT, ui.as_ptr().cast());
        glCallLists(1, GL_DOUBLE, ui.as_ptr().cast());
        glCallLists(-1, GL_INT, i.as_ptr().cast());
    }
    let lists = |v: Vec<u32>| Command::CallLists { lists: v.into() };
    assert_eq!(
        take_log(),
        vec![
            lists(vec![u32::MAX, 2]),
            lists(vec![200, 3]),
            lists(vec![258, 772]),
            lists(vec![0x010203]),
            lists(vec![0x01000002]),
            lists(vec![5, 7]),
            lists(vec![(-2i32) as u32]),
            lists(vec![65535]),
            lists(vec![(-3i32) as u32]),
            lists(vec![70000]),
            // Argument errors are commands, so that display lists compile them (spec 5.4).
            Command::CallListsError {
                error: GlError::InvalidEnum
            },
            Command::CallListsError {
                error: GlError::InvalidValue
            },
        ]
    );
    assert_eq!(take_errors(), vec![]);
}

#[test]
fn evaluator_maps_gather_strided_points() {
    let _c = TestCtx::new(4, 4);
    // 2 points of MAP1_VERTEX_3 with stride 4 (one padding value each).
    let pts = [1.0f32, 2.0, 3.0, 99.0, 4.0, 5.0, 6.0, 99.0];
    // SAFETY: the array covers both strided points.
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 4, 2, pts.as_ptr()) };
    // 2x2 grid of MAP2_TEXTURE_COORD_1: ustride 1, vstride 3.
    let grid = [1.0f64, 2.0, 99.0, 3.0, 4.0];
    // SAFETY: the array covers the grid.
    unsafe {
        glMap2d(
            GL_MAP2_TEXTURE_COORD_1,
            0.0,
            1.0,
            1,
            2,
            0.0,
            1.0,
            3,
            2,
            grid.as_ptr(),
        )
    };
    // stride < k is GL_INVALID_VALUE.
    // SAFETY: rejected before reading.
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 2, 2, pts.as_ptr()) };
    assert_eq!(
        take_log(),
        vec![
            Command::Map1 {
                target: GL_MAP1_VERTEX_3,
                u1: 0.0,
                u2: 1.0,
                order: 2,
                points: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0].into()
            },
            Command::Map2 {
                target: GL_MAP2_TEXTURE_COORD_1,
                u1: 0.0,
                u2: 1.0,
                uorder: 2,
                v1: 0.0,
                v2: 1.0,
                vorder: 2,
                points: vec![1.0, 2.0, 3.0, 4.0].into()
            },
        ]
    );
    assert_eq!(take_errors(), vec![GlError::InvalidValue]);
    // Map2's vstride below k is an error even with vorder 1, and so is a negative one.
    for (vstride, vorder) in [(0, 1), (-3, 2)] {
        // SAFETY: rejected before reading.
        unsafe {
            glMap2f(
                GL_MAP2_VERTEX_3,
                0.0,
                1.0,
                3,
                2,
                0.0,
                1.0,
                vstride,
                vorder,
                pts.as_ptr(),
            )
        };
        assert_eq!(take_log(), vec![]);
        assert_eq!(take_errors(), vec![GlError::InvalidValue]);
    }
}

#[test]
fn polygon_offset_ext_bias_is_in_depth_range_units() {
    let _c = TestCtx::new(2, 2);
    glPolygonOffsetEXT(2.0, 0.5);
    // 24-bit depth buffer: r = 1 / (2^24 - 1).
    let units = (0.5f64 * 16777215.0) as f32;
    assert_eq!(
        take_log(),
        vec![Command::PolygonOffset { factor: 2.0, units }]
    );
}

#[test]
fn integer_colour_queries_map_as_mesa() {
    use crate::convert::float_to_int_color;
    assert_eq!(float_to_int_color(1.0), i32::MAX);
    assert_eq!(float_to_int_color(0.0), 0);
    assert_eq!(float_to_int_color(-0.5), -1073741823);
    assert_eq!(float_to_int_color(-1.0), -i32::MAX);
    let _c = TestCtx::new(2, 2);
    let amb = [0.25f32, -0.5, 1.0, 0.75];
    let mut out = [0i32; 4];
    let mut cut = [0i32; 1];
    // SAFETY: 4 values in, room for 4 and 1 out.
    unsafe {
        glLightfv(GL_LIGHT1, GL_AMBIENT, amb.as_ptr());
        glGetLightiv(GL_LIGHT1, GL_AMBIENT, out.as_mut_ptr());
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.7);
        glGetLightiv(GL_LIGHT1, GL_SPOT_CUTOFF, cut.as_mut_ptr());
    }
    assert_eq!(out, [536870911, -1073741823, 2147483647, 1610612735]);
    assert_eq!(cut, [45]);
}

#[test]
fn ext_vertex_array_pointers_drop_the_count() {
    let _c = TestCtx::new(2, 2);
    let data = [0f32; 8];
    let p = data.as_ptr().cast();
    glVertexPointerEXT(2, GL_FLOAT, 8, 4, p);
    glColorPointerEXT(4, GL_FLOAT, 0, -1, p);
    glEdgeFlagPointerEXT(1, 4, data.as_ptr().cast());
    // Client memory: the commands carry offset 0, the addresses stay in the C ABI.
    assert_eq!(
        take_log(),
        vec![
            Command::VertexPointer {
                size: 2,
                ty: GL_FLOAT,
                stride: 8,
                offset: 0
            },
            Command::EdgeFlagPointer {
                stride: 1,
                offset: 0
            },
        ]
    );
    assert_eq!(take_errors(), vec![GlError::InvalidValue]);
}
