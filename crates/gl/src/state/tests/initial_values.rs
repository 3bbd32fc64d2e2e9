//! Every table 6.x initial value, read back through the glGet* of its type.

use super::*;

const IDENTITY: [f32; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

#[test]
fn current_values_table_6_5() {
    let mut c = ctx();
    assert_eq!(floats(&mut c, GL_CURRENT_COLOR), [1.0; 4]);
    assert_eq!(
        floats(&mut c, GL_CURRENT_SECONDARY_COLOR),
        [0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(floats(&mut c, GL_CURRENT_INDEX), [1.0]);
    assert_eq!(
        floats(&mut c, GL_CURRENT_TEXTURE_COORDS),
        [0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(floats(&mut c, GL_CURRENT_NORMAL), [0.0, 0.0, 1.0]);
    assert_eq!(floats(&mut c, GL_CURRENT_FOG_COORD), [0.0]);
    assert_eq!(
        floats(&mut c, GL_CURRENT_RASTER_POSITION),
        [0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(floats(&mut c, GL_CURRENT_RASTER_DISTANCE), [0.0]);
    assert_eq!(floats(&mut c, GL_CURRENT_RASTER_COLOR), [1.0; 4]);
    assert_eq!(floats(&mut c, GL_CURRENT_RASTER_INDEX), [1.0]);
    assert_eq!(
        floats(&mut c, GL_CURRENT_RASTER_TEXTURE_COORDS),
        [0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(bools(&mut c, GL_CURRENT_RASTER_POSITION_VALID), [true]);
    assert_eq!(bools(&mut c, GL_EDGE_FLAG), [true]);
    assert_eq!(ints(&mut c, GL_CURRENT_COLOR), [i32::MAX; 4]);
    no_error(&mut c);
}

#[test]
fn vertex_arrays_tables_6_6_to_6_8() {
    let mut c = ctx();
    assert_eq!(ints(&mut c, GL_CLIENT_ACTIVE_TEXTURE), [GL_TEXTURE0 as i32]);
    for cap in [
        GL_VERTEX_ARRAY,
        GL_NORMAL_ARRAY,
        GL_FOG_COORD_ARRAY,
        GL_COLOR_ARRAY,
        GL_SECONDARY_COLOR_ARRAY,
        GL_INDEX_ARRAY,
        GL_TEXTURE_COORD_ARRAY,
        GL_EDGE_FLAG_ARRAY,
    ] {
        assert!(!enabled(&mut c, cap));
        assert_eq!(bools(&mut c, cap), [false]);
    }
    let f = GL_FLOAT as i32;
    for (pname, v) in [
        (GL_VERTEX_ARRAY_SIZE, 4),
        (GL_VERTEX_ARRAY_TYPE, f),
        (GL_VERTEX_ARRAY_STRIDE, 0),
        (GL_NORMAL_ARRAY_TYPE, f),
        (GL_NORMAL_ARRAY_STRIDE, 0),
        (GL_FOG_COORD_ARRAY_TYPE, f),
        (GL_FOG_COORD_ARRAY_STRIDE, 0),
        (GL_COLOR_ARRAY_SIZE, 4),
        (GL_COLOR_ARRAY_TYPE, f),
        (GL_COLOR_ARRAY_STRIDE, 0),
        (GL_SECONDARY_COLOR_ARRAY_SIZE, 3),
        (GL_SECONDARY_COLOR_ARRAY_TYPE, f),
        (GL_SECONDARY_COLOR_ARRAY_STRIDE, 0),
        (GL_INDEX_ARRAY_TYPE, f),
        (GL_INDEX_ARRAY_STRIDE, 0),
        (GL_TEXTURE_COORD_ARRAY_SIZE, 4),
        (GL_TEXTURE_COORD_ARRAY_TYPE, f),
        (GL_TEXTURE_COORD_ARRAY_STRIDE, 0),
        (GL_EDGE_FLAG_ARRAY_STRIDE, 0),
        (GL_ARRAY_BUFFER_BINDING, 0),
        (GL_ELEMENT_ARRAY_BUFFER_BINDING, 0),
        (GL_VERTEX_ARRAY_BUFFER_BINDING, 0),
        (GL_NORMAL_ARRAY_BUFFER_BINDING, 0),
        (GL_COLOR_ARRAY_BUFFER_BINDING, 0),
        (GL_INDEX_ARRAY_BUFFER_BINDING, 0),
        (GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 0),
        (GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, 0),
        (GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, 0),
        (GL_FOG_COORD_ARRAY_BUFFER_BINDING, 0),
    ] {
        assert_eq!(ints(&mut c, pname), [v], "pname {pname:#x}");
    }
    for pname in [
        GL_VERTEX_ARRAY_POINTER,
        GL_NORMAL_ARRAY_POINTER,
        GL_COLOR_ARRAY_POINTER,
        GL_SECONDARY_COLOR_ARRAY_POINTER,
        GL_INDEX_ARRAY_POINTER,
        GL_TEXTURE_COORD_ARRAY_POINTER,
        GL_FOG_COORD_ARRAY_POINTER,
        GL_EDGE_FLAG_ARRAY_POINTER,
    ] {
        assert_eq!(
            run(&mut c, Command::GetPointerv { pname }),
            Reply::Pointer(0)
        );
    }
    no_error(&mut c);
}

#[test]
fn transformation_table_6_9() {
    let mut c = ctx();
    for pname in [
        GL_MODELVIEW_MATRIX,
        GL_PROJECTION_MATRIX,
        GL_TEXTURE_MATRIX,
        GL_TRANSPOSE_MODELVIEW_MATRIX,
        GL_TRANSPOSE_PROJECTION_MATRIX,
        GL_TRANSPOSE_TEXTURE_MATRIX,
    ] {
        assert_eq!(floats(&mut c, pname), IDENTITY);
    }
    assert_eq!(ints(&mut c, GL_VIEWPORT), [0, 0, 64, 32]);
    assert_eq!(doubles(&mut c, GL_DEPTH_RANGE), [0.0, 1.0]);
    assert_eq!(ints(&mut c, GL_MODELVIEW_STACK_DEPTH), [1]);
    assert_eq!(ints(&mut c, GL_PROJECTION_STACK_DEPTH), [1]);
    assert_eq!(ints(&mut c, GL_TEXTURE_STACK_DEPTH), [1]);
    assert_eq!(ints(&mut c, GL_MATRIX_MODE), [GL_MODELVIEW as i32]);
    assert!(!enabled(&mut c, GL_NORMALIZE));
    assert!(!enabled(&mut c, GL_RESCALE_NORMAL));
    for p in 0..6 {
        assert!(!enabled(&mut c, GL_CLIP_PLANE0 + p));
        let r = run(
            &mut c,
            Command::GetClipPlane {
                plane: GL_CLIP_PLANE0 + p,
            },
        );
        assert_eq!(r, Reply::Doubles(vec![0.0; 4]));
    }
    no_error(&mut c);
}

#[test]
fn coloring_and_lighting_tables_6_10_to_6_12() {
    let mut c = ctx();
    assert_eq!(floats(&mut c, GL_FOG_COLOR), [0.0; 4]);
    assert_eq!(floats(&mut c, GL_FOG_INDEX), [0.0]);
    assert_eq!(floats(&mut c, GL_FOG_DENSITY), [1.0]);
    assert_eq!(floats(&mut c, GL_FOG_START), [0.0]);
    assert_eq!(floats(&mut c, GL_FOG_END), [1.0]);
    assert_eq!(ints(&mut c, GL_FOG_MODE), [GL_EXP as i32]);
    assert!(!enabled(&mut c, GL_FOG));
    assert_eq!(ints(&mut c, GL_FOG_COORD_SRC), [GL_FRAGMENT_DEPTH as i32]);
    assert!(!enabled(&mut c, GL_COLOR_SUM));
    assert_eq!(ints(&mut c, GL_SHADE_MODEL), [GL_SMOOTH as i32]);
    assert!(!enabled(&mut c, GL_LIGHTING));
    assert!(!enabled(&mut c, GL_COLOR_MATERIAL));
    assert_eq!(
        ints(&mut c, GL_COLOR_MATERIAL_PARAMETER),
        [GL_AMBIENT_AND_DIFFUSE as i32]
    );
    assert_eq!(
        ints(&mut c, GL_COLOR_MATERIAL_FACE),
        [GL_FRONT_AND_BACK as i32]
    );
    assert_eq!(floats(&mut c, GL_LIGHT_MODEL_AMBIENT), [0.2, 0.2, 0.2, 1.0]);
    assert_eq!(bools(&mut c, GL_LIGHT_MODEL_LOCAL_VIEWER), [false]);
    assert_eq!(bools(&mut c, GL_LIGHT_MODEL_TWO_SIDE), [false]);
    assert_eq!(
        ints(&mut c, GL_LIGHT_MODEL_COLOR_CONTROL),
        [GL_SINGLE_COLOR as i32]
    );
    for face in [GL_FRONT, GL_BACK] {
        let m = |c: &mut Context, pname| run(c, Command::GetMaterial { face, pname });
        assert_eq!(
            m(&mut c, GL_AMBIENT),
            Reply::Floats(vec![0.2, 0.2, 0.2, 1.0])
        );
        assert_eq!(
            m(&mut c, GL_DIFFUSE),
            Reply::Floats(vec![0.8, 0.8, 0.8, 1.0])
        );
        assert_eq!(
            m(&mut c, GL_SPECULAR),
            Reply::Floats(vec![0.0, 0.0, 0.0, 1.0])
        );
        assert_eq!(
            m(&mut c, GL_EMISSION),
            Reply::Floats(vec![0.0, 0.0, 0.0, 1.0])
        );
        assert_eq!(m(&mut c, GL_SHININESS), Reply::Floats(vec![0.0]));
        assert_eq!(
            m(&mut c, GL_COLOR_INDEXES),
            Reply::Floats(vec![0.0, 1.0, 1.0])
        );
    }
    for i in 0..8 {
        let light = GL_LIGHT0 + i;
        let l = |c: &mut Context, pname| run(c, Command::GetLight { light, pname });
        let on = if i == 0 {
            vec![1.0; 4]
        } else {
            vec![0.0, 0.0, 0.0, 1.0]
        };
        assert!(!enabled(&mut c, light));
        assert_eq!(
            l(&mut c, GL_AMBIENT),
            Reply::Floats(vec![0.0, 0.0, 0.0, 1.0])
        );
        assert_eq!(l(&mut c, GL_DIFFUSE), Reply::Floats(on.clone()));
        assert_eq!(l(&mut c, GL_SPECULAR), Reply::Floats(on));
        assert_eq!(
            l(&mut c, GL_POSITION),
            Reply::Floats(vec![0.0, 0.0, 1.0, 0.0])
        );
        assert_eq!(
            l(&mut c, GL_SPOT_DIRECTION),
            Reply::Floats(vec![0.0, 0.0, -1.0])
        );
        assert_eq!(l(&mut c, GL_SPOT_EXPONENT), Reply::Floats(vec![0.0]));
        assert_eq!(l(&mut c, GL_SPOT_CUTOFF), Reply::Floats(vec![180.0]));
        assert_eq!(l(&mut c, GL_CONSTANT_ATTENUATION), Reply::Floats(vec![1.0]));
        assert_eq!(l(&mut c, GL_LINEAR_ATTENUATION), Reply::Floats(vec![0.0]));
        assert_eq!(
            l(&mut c, GL_QUADRATIC_ATTENUATION),
            Reply::Floats(vec![0.0])
        );
    }
    no_error(&mut c);
}

#[test]
fn rasterization_tables_6_13_and_6_14() {
    let mut c = ctx();
    assert_eq!(floats(&mut c, GL_POINT_SIZE), [1.0]);
    assert!(!enabled(&mut c, GL_POINT_SMOOTH));
    assert_eq!(floats(&mut c, GL_POINT_SIZE_MIN), [0.0]);
    assert_eq!(floats(&mut c, GL_POINT_SIZE_MAX), [255.0]);
    assert_eq!(floats(&mut c, GL_POINT_FADE_THRESHOLD_SIZE), [1.0]);
    assert_eq!(
        floats(&mut c, GL_POINT_DISTANCE_ATTENUATION),
        [1.0, 0.0, 0.0]
    );
    assert_eq!(floats(&mut c, GL_LINE_WIDTH), [1.0]);
    assert!(!enabled(&mut c, GL_LINE_SMOOTH));
    assert_eq!(ints(&mut c, GL_LINE_STIPPLE_PATTERN), [0xFFFF]);
    assert_eq!(ints(&mut c, GL_LINE_STIPPLE_REPEAT), [1]);
    assert!(!enabled(&mut c, GL_LINE_STIPPLE));
    assert!(!enabled(&mut c, GL_CULL_FACE));
    assert_eq!(ints(&mut c, GL_CULL_FACE_MODE), [GL_BACK as i32]);
    assert_eq!(ints(&mut c, GL_FRONT_FACE), [GL_CCW as i32]);
    assert!(!enabled(&mut c, GL_POLYGON_SMOOTH));
    assert_eq!(ints(&mut c, GL_POLYGON_MODE), [GL_FILL as i32; 2]);
    assert_eq!(floats(&mut c, GL_POLYGON_OFFSET_FACTOR), [0.0]);
    assert_eq!(floats(&mut c, GL_POLYGON_OFFSET_UNITS), [0.0]);
    assert!(!enabled(&mut c, GL_POLYGON_OFFSET_POINT));
    assert!(!enabled(&mut c, GL_POLYGON_OFFSET_LINE));
    assert!(!enabled(&mut c, GL_POLYGON_OFFSET_FILL));
    assert!(!enabled(&mut c, GL_POLYGON_STIPPLE));
    let stipple = run(&mut c, Command::GetPolygonStipple { dest: vec![0; 128] });
    assert_eq!(stipple, Reply::Bytes(vec![0xFF; 128]));
    assert!(enabled(&mut c, GL_MULTISAMPLE));
    assert!(!enabled(&mut c, GL_SAMPLE_ALPHA_TO_COVERAGE));
    assert!(!enabled(&mut c, GL_SAMPLE_ALPHA_TO_ONE));
    assert!(!enabled(&mut c, GL_SAMPLE_COVERAGE));
    assert_eq!(floats(&mut c, GL_SAMPLE_COVERAGE_VALUE), [1.0]);
    assert_eq!(bools(&mut c, GL_SAMPLE_COVERAGE_INVERT), [false]);
    no_error(&mut c);
}

#[test]
fn texture_units_tables_6_15_and_6_18() {
    let mut c = ctx();
    for u in 0..4 {
        run(
            &mut c,
            Command::ActiveTexture {
                texture: GL_TEXTURE0 + u,
            },
        );
        assert_eq!(ints(&mut c, GL_ACTIVE_TEXTURE), [(GL_TEXTURE0 + u) as i32]);
        for cap in [
            GL_TEXTURE_1D,
            GL_TEXTURE_2D,
            GL_TEXTURE_3D,
            GL_TEXTURE_CUBE_MAP,
            GL_TEXTURE_GEN_S,
            GL_TEXTURE_GEN_T,
            GL_TEXTURE_GEN_R,
            GL_TEXTURE_GEN_Q,
        ] {
            assert!(!enabled(&mut c, cap));
        }
        for pname in [
            GL_TEXTURE_BINDING_1D,
            GL_TEXTURE_BINDING_2D,
            GL_TEXTURE_BINDING_3D,
            GL_TEXTURE_BINDING_CUBE_MAP,
        ] {
            assert_eq!(ints(&mut c, pname), [0]);
        }
        let env = |c: &mut Context, pname| {
            let r = run(
                c,
                Command::GetTexEnv {
                    target: GL_TEXTURE_ENV,
                    pname,
                },
            );
            match r {
                Reply::Floats(v) => v,
                r => panic!("{r:?}"),
            }
        };
        let e = |x: u32| vec![x as f32];
        assert_eq!(env(&mut c, GL_TEXTURE_ENV_MODE), e(GL_MODULATE));
        assert_eq!(env(&mut c, GL_TEXTURE_ENV_COLOR), vec![0.0; 4]);
        assert_eq!(env(&mut c, GL_COMBINE_RGB), e(GL_MODULATE));
        assert_eq!(env(&mut c, GL_COMBINE_ALPHA), e(GL_MODULATE));
        assert_eq!(env(&mut c, GL_SOURCE0_RGB), e(GL_TEXTURE));
        assert_eq!(env(&mut c, GL_SOURCE1_RGB), e(GL_PREVIOUS));
        assert_eq!(env(&mut c, GL_SOURCE2_RGB), e(GL_CONSTANT));
        assert_eq!(env(&mut c, GL_SOURCE0_ALPHA), e(GL_TEXTURE));
        assert_eq!(env(&mut c, GL_SOURCE1_ALPHA), e(GL_PREVIOUS));
        assert_eq!(env(&mut c, GL_SOURCE2_ALPHA), e(GL_CONSTANT));
        assert_eq!(env(&mut c, GL_OPERAND0_RGB), e(GL_SRC_COLOR));
        assert_eq!(env(&mut c, GL_OPERAND1_RGB), e(GL_SRC_COLOR));
        assert_eq!(env(&mut c, GL_OPERAND2_RGB), e(GL_SRC_ALPHA));
        assert_eq!(env(&mut c, GL_OPERAND0_ALPHA), e(GL_SRC_ALPHA));
        assert_eq!(env(&mut c, GL_OPERAND1_ALPHA), e(GL_SRC_ALPHA));
        assert_eq!(env(&mut c, GL_OPERAND2_ALPHA), e(GL_SRC_ALPHA));
        assert_eq!(env(&mut c, GL_RGB_SCALE), vec![1.0]);
        assert_eq!(env(&mut c, GL_ALPHA_SCALE), vec![1.0]);
        let bias = Command::GetTexEnv {
            target: GL_TEXTURE_FILTER_CONTROL,
            pname: GL_TEXTURE_LOD_BIAS,
        };
        assert_eq!(run(&mut c, bias), Reply::Floats(vec![0.0]));
        for (coord, plane) in [
            (GL_S, [1.0, 0.0, 0.0, 0.0]),
            (GL_T, [0.0, 1.0, 0.0, 0.0]),
            (GL_R, [0.0; 4]),
            (GL_Q, [0.0; 4]),
        ] {
            let g = |c: &mut Context, pname| run(c, Command::GetTexGen { coord, pname });
            assert_eq!(
                g(&mut c, GL_TEXTURE_GEN_MODE),
                Reply::Floats(e(GL_EYE_LINEAR))
            );
            assert_eq!(g(&mut c, GL_OBJECT_PLANE), Reply::Floats(plane.to_vec()));
            assert_eq!(g(&mut c, GL_EYE_PLANE), Reply::Floats(plane.to_vec()));
        }
    }
    no_error(&mut c);
}

#[test]
fn pixel_operations_and_framebuffer_control_tables_6_19_and_6_20() {
    let mut c = ctx();
    assert!(!enabled(&mut c, GL_SCISSOR_TEST));
    assert_eq!(ints(&mut c, GL_SCISSOR_BOX), [0, 0, 64, 32]);
    assert!(!enabled(&mut c, GL_ALPHA_TEST));
    assert_eq!(ints(&mut c, GL_ALPHA_TEST_FUNC), [GL_ALWAYS as i32]);
    assert_eq!(floats(&mut c, GL_ALPHA_TEST_REF), [0.0]);
    assert!(!enabled(&mut c, GL_STENCIL_TEST));
    assert_eq!(ints(&mut c, GL_STENCIL_FUNC), [GL_ALWAYS as i32]);
    assert_eq!(ints(&mut c, GL_STENCIL_VALUE_MASK), [0xFF]);
    assert_eq!(ints(&mut c, GL_STENCIL_REF), [0]);
    assert_eq!(ints(&mut c, GL_STENCIL_FAIL), [GL_KEEP as i32]);
    assert_eq!(ints(&mut c, GL_STENCIL_PASS_DEPTH_FAIL), [GL_KEEP as i32]);
    assert_eq!(ints(&mut c, GL_STENCIL_PASS_DEPTH_PASS), [GL_KEEP as i32]);
    assert!(!enabled(&mut c, GL_DEPTH_TEST));
    assert_eq!(ints(&mut c, GL_DEPTH_FUNC), [GL_LESS as i32]);
    assert!(!enabled(&mut c, GL_BLEND));
    assert_eq!(ints(&mut c, GL_BLEND_SRC_RGB), [GL_ONE as i32]);
    assert_eq!(ints(&mut c, GL_BLEND_SRC), [GL_ONE as i32]);
    assert_eq!(ints(&mut c, GL_BLEND_SRC_ALPHA), [GL_ONE as i32]);
    assert_eq!(ints(&mut c, GL_BLEND_DST_RGB), [GL_ZERO as i32]);
    assert_eq!(ints(&mut c, GL_BLEND_DST), [GL_ZERO as i32]);
    assert_eq!(ints(&mut c, GL_BLEND_DST_ALPHA), [GL_ZERO as i32]);
    assert_eq!(ints(&mut c, GL_BLEND_EQUATION), [GL_FUNC_ADD as i32]);
    assert_eq!(floats(&mut c, GL_BLEND_COLOR), [0.0; 4]);
    assert!(enabled(&mut c, GL_DITHER));
    assert!(!enabled(&mut c, GL_INDEX_LOGIC_OP));
    assert!(!enabled(&mut c, GL_COLOR_LOGIC_OP));
    assert_eq!(ints(&mut c, GL_LOGIC_OP_MODE), [GL_COPY as i32]);
    // Double-buffered drawable: back buffer for drawing and reading.
    assert_eq!(ints(&mut c, GL_DRAW_BUFFER), [GL_BACK as i32]);
    assert_eq!(ints(&mut c, GL_READ_BUFFER), [GL_BACK as i32]);
    assert_eq!(ints(&mut c, GL_INDEX_WRITEMASK), [-1]);
    assert_eq!(bools(&mut c, GL_COLOR_WRITEMASK), [true; 4]);
    assert_eq!(bools(&mut c, GL_DEPTH_WRITEMASK), [true]);
    assert_eq!(ints(&mut c, GL_STENCIL_WRITEMASK), [0xFF]);
    assert_eq!(floats(&mut c, GL_COLOR_CLEAR_VALUE), [0.0; 4]);
    assert_eq!(floats(&mut c, GL_INDEX_CLEAR_VALUE), [0.0]);
    assert_eq!(doubles(&mut c, GL_DEPTH_CLEAR_VALUE), [1.0]);
    assert_eq!(ints(&mut c, GL_STENCIL_CLEAR_VALUE), [0]);
    assert_eq!(floats(&mut c, GL_ACCUM_CLEAR_VALUE), [0.0; 4]);
    no_error(&mut c);
}

/// The single values of tables 6.21-6.23 (pixels) and 6.28-6.32 (implementation dependent),
/// each through the glGet of its type.
#[test]
fn single_values_tables_6_21_to_6_23_and_6_28_to_6_32() {
    enum Want {
        I(i32),
        F(f32),
    }
    use Want::{F, I};
    let mut c = ctx();
    for (pname, want) in [
        // Tables 6.21-6.23.
        (GL_UNPACK_SWAP_BYTES, I(0)),
        (GL_UNPACK_LSB_FIRST, I(0)),
        (GL_UNPACK_IMAGE_HEIGHT, I(0)),
        (GL_UNPACK_SKIP_IMAGES, I(0)),
        (GL_UNPACK_ROW_LENGTH, I(0)),
        (GL_UNPACK_SKIP_ROWS, I(0)),
        (GL_UNPACK_SKIP_PIXELS, I(0)),
        (GL_UNPACK_ALIGNMENT, I(4)),
        (GL_PACK_SWAP_BYTES, I(0)),
        (GL_PACK_LSB_FIRST, I(0)),
        (GL_PACK_IMAGE_HEIGHT, I(0)),
        (GL_PACK_SKIP_IMAGES, I(0)),
        (GL_PACK_ROW_LENGTH, I(0)),
        (GL_PACK_SKIP_ROWS, I(0)),
        (GL_PACK_SKIP_PIXELS, I(0)),
        (GL_PACK_ALIGNMENT, I(4)),
        (GL_MAP_COLOR, I(0)),
        (GL_MAP_STENCIL, I(0)),
        (GL_INDEX_SHIFT, I(0)),
        (GL_INDEX_OFFSET, I(0)),
        (GL_RED_SCALE, F(1.0)),
        (GL_GREEN_SCALE, F(1.0)),
        (GL_BLUE_SCALE, F(1.0)),
        (GL_ALPHA_SCALE, F(1.0)),
        (GL_DEPTH_SCALE, F(1.0)),
        (GL_RED_BIAS, F(0.0)),
        (GL_GREEN_BIAS, F(0.0)),
        (GL_BLUE_BIAS, F(0.0)),
        (GL_ALPHA_BIAS, F(0.0)),
        (GL_DEPTH_BIAS, F(0.0)),
        (GL_ZOOM_X, F(1.0)),
        (GL_ZOOM_Y, F(1.0)),
        // Tables 6.28-6.32.
        (GL_MAX_LIGHTS, I(8)),
        (GL_MAX_CLIP_PLANES, I(6)),
        (GL_MAX_MODELVIEW_STACK_DEPTH, I(32)),
        (GL_MAX_PROJECTION_STACK_DEPTH, I(32)),
        (GL_MAX_TEXTURE_STACK_DEPTH, I(10)),
        (GL_SUBPIXEL_BITS, I(8)),
        (GL_MAX_3D_TEXTURE_SIZE, I(256)),
        (GL_MAX_TEXTURE_SIZE, I(2048)),
        (GL_MAX_CUBE_MAP_TEXTURE_SIZE, I(2048)),
        (GL_MAX_PIXEL_MAP_TABLE, I(256)),
        (GL_MAX_NAME_STACK_DEPTH, I(64)),
        (GL_MAX_LIST_NESTING, I(64)),
        (GL_MAX_EVAL_ORDER, I(30)),
        (GL_MAX_ATTRIB_STACK_DEPTH, I(16)),
        (GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, I(16)),
        (GL_AUX_BUFFERS, I(0)),
        (GL_RGBA_MODE, I(1)),
        (GL_INDEX_MODE, I(0)),
        (GL_DOUBLEBUFFER, I(1)),
        (GL_STEREO, I(0)),
        (GL_MAX_TEXTURE_UNITS, I(4)),
        (GL_SAMPLE_BUFFERS, I(0)),
        (GL_SAMPLES, I(0)),
        (GL_NUM_COMPRESSED_TEXTURE_FORMATS, I(0)),
        (GL_RED_BITS, I(8)),
        (GL_GREEN_BITS, I(8)),
        (GL_BLUE_BITS, I(8)),
        (GL_ALPHA_BITS, I(8)),
        (GL_INDEX_BITS, I(0)),
        (GL_DEPTH_BITS, I(24)),
        (GL_STENCIL_BITS, I(8)),
        (GL_ACCUM_RED_BITS, I(16)),
        (GL_ACCUM_GREEN_BITS, I(16)),
        (GL_ACCUM_BLUE_BITS, I(16)),
        (GL_ACCUM_ALPHA_BITS, I(16)),
        (GL_ATTRIB_STACK_DEPTH, I(0)),
        (GL_CLIENT_ATTRIB_STACK_DEPTH, I(0)),
        (GL_LIST_BASE, I(0)),
        (GL_LIST_INDEX, I(0)),
        (GL_LIST_MODE, I(0)),
        (GL_NAME_STACK_DEPTH, I(0)),
        (GL_RENDER_MODE, I(GL_RENDER as i32)),
        (GL_SELECTION_BUFFER_SIZE, I(0)),
        (GL_FEEDBACK_BUFFER_SIZE, I(0)),
        (GL_FEEDBACK_BUFFER_TYPE, I(GL_2D as i32)),
        (GL_MAX_ELEMENTS_INDICES, I(3000)),
        (GL_MAX_ELEMENTS_VERTICES, I(3000)),
    ] {
        match want {
            I(v) => assert_eq!(ints(&mut c, pname), [v], "pname {pname:#x}"),
            F(v) => assert_eq!(floats(&mut c, pname), [v], "pname {pname:#x}"),
        }
    }
    no_error(&mut c);
}

#[test]
fn pixels_tables_6_21_to_6_23() {
    let mut c = ctx();
    for k in 0..10 {
        assert_eq!(ints(&mut c, GL_PIXEL_MAP_I_TO_I_SIZE + k), [1]);
        let r = run(
            &mut c,
            Command::GetPixelMap {
                map: GL_PIXEL_MAP_I_TO_I + k,
            },
        );
        assert_eq!(r, Reply::Floats(vec![0.0]));
    }
    no_error(&mut c);
}

#[test]
fn evaluators_and_hints_tables_6_26_and_6_27() {
    let mut c = ctx();
    for k in 0..9 {
        assert!(!enabled(&mut c, GL_MAP1_COLOR_4 + k));
        assert!(!enabled(&mut c, GL_MAP2_COLOR_4 + k));
        let order = Command::GetMap {
            target: GL_MAP2_COLOR_4 + k,
            query: GL_ORDER,
        };
        assert_eq!(run(&mut c, order), Reply::Doubles(vec![1.0, 1.0]));
        let dom = Command::GetMap {
            target: GL_MAP1_COLOR_4 + k,
            query: GL_DOMAIN,
        };
        assert_eq!(run(&mut c, dom), Reply::Doubles(vec![0.0, 1.0]));
    }
    let coeff = Command::GetMap {
        target: GL_MAP1_COLOR_4,
        query: GL_COEFF,
    };
    assert_eq!(run(&mut c, coeff), Reply::Doubles(vec![1.0; 4]));
    let coeff = Command::GetMap {
        target: GL_MAP2_NORMAL,
        query: GL_COEFF,
    };
    assert_eq!(run(&mut c, coeff), Reply::Doubles(vec![0.0, 0.0, 1.0]));
    assert_eq!(doubles(&mut c, GL_MAP1_GRID_DOMAIN), [0.0, 1.0]);
    assert_eq!(doubles(&mut c, GL_MAP2_GRID_DOMAIN), [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(ints(&mut c, GL_MAP1_GRID_SEGMENTS), [1]);
    assert_eq!(ints(&mut c, GL_MAP2_GRID_SEGMENTS), [1, 1]);
    assert!(!enabled(&mut c, GL_AUTO_NORMAL));
    for pname in [
        GL_PERSPECTIVE_CORRECTION_HINT,
        GL_POINT_SMOOTH_HINT,
        GL_LINE_SMOOTH_HINT,
        GL_POLYGON_SMOOTH_HINT,
        GL_FOG_HINT,
        GL_GENERATE_MIPMAP_HINT,
        GL_TEXTURE_COMPRESSION_HINT,
    ] {
        assert_eq!(ints(&mut c, pname), [GL_DONT_CARE as i32]);
    }
    no_error(&mut c);
}

#[test]
fn implementation_dependent_tables_6_28_to_6_32() {
    let mut c = ctx();
    assert_eq!(ints(&mut c, GL_MAX_VIEWPORT_DIMS), [16384, 16384]);
    assert_eq!(
        ints(&mut c, GL_COMPRESSED_TEXTURE_FORMATS),
        Vec::<i32>::new()
    );
    assert_eq!(floats(&mut c, GL_ALIASED_POINT_SIZE_RANGE), [1.0, 255.0]);
    assert_eq!(floats(&mut c, GL_SMOOTH_POINT_SIZE_RANGE), [1.0, 255.0]);
    assert_eq!(floats(&mut c, GL_ALIASED_LINE_WIDTH_RANGE), [1.0, 255.0]);
    assert_eq!(floats(&mut c, GL_SMOOTH_LINE_WIDTH_RANGE), [1.0, 255.0]);
    assert_eq!(floats(&mut c, GL_MAX_TEXTURE_LOD_BIAS), [16.0]);
    no_error(&mut c);
}
