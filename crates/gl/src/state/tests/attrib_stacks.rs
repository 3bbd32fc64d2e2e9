//! glPushAttrib / glPopAttrib round trips per group, and the client attribute stack.

use super::*;
use Command as C;

/// Changes state of every group, for checking what a pop restores.
fn change_everything(c: &mut Context) {
    for cmd in [
        C::PointSize { size: 4.0 },
        C::LineWidth { width: 3.0 },
        C::CullFace { mode: GL_FRONT },
        C::PolygonStipple {
            pattern: c.client_pixels(vec![0x0F; 128]),
        },
        C::SampleCoverage {
            value: 0.5,
            invert: true,
        },
        C::Enable { cap: GL_BLEND },
        C::Enable { cap: GL_LIGHT3 },
        C::Enable { cap: GL_TEXTURE_1D },
        C::ShadeModel { mode: GL_FLAT },
        C::Fog {
            pname: GL_FOG_DENSITY,
            params: pf([3.0; 4]),
        },
        C::Hint {
            target: GL_FOG_HINT,
            mode: GL_FASTEST,
        },
        C::PixelZoom { x: 3.0, y: 3.0 },
        C::PixelTransfer {
            pname: GL_DEPTH_BIAS,
            param: 0.5,
        },
        C::MapGrid1 {
            n: 9,
            u1: 0.0,
            u2: 1.0,
        },
        C::LogicOp { op: GL_XOR },
        C::ClearColor { c: [1.0; 4] },
        C::DepthFunc { func: GL_GEQUAL },
        C::StencilMask { mask: 3 },
        C::ClearAccum { c: [0.5; 4] },
        C::Scissor {
            x: 1,
            y: 2,
            w: 3,
            h: 4,
        },
        C::Viewport {
            x: 5,
            y: 6,
            w: 7,
            h: 8,
        },
        C::MatrixMode {
            mode: GL_PROJECTION,
        },
        C::ActiveTexture {
            texture: GL_TEXTURE3,
        },
        C::PixelStore {
            pname: GL_UNPACK_ALIGNMENT,
            param: 1.0,
        },
        C::ColorPointer {
            size: 3,
            ty: GL_FLOAT,
            stride: 12,
            offset: 64,
        },
    ] {
        run(c, cmd);
    }
    // Current values are written by the vertex stage (glColor).
    c.state.current.color = [0.5, 0.25, 0.0, 1.0];
    no_error(c);
}

#[test]
fn push_all_restores_every_group() {
    let mut c = ctx();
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
    change_everything(&mut c);
    run(&mut c, C::PopClientAttrib);
    run(&mut c, C::PopAttrib);
    no_error(&mut c);
    let fresh = ctx();
    let (a, b) = (&c.state, &fresh.state);
    assert_eq!(a.current, b.current);
    assert_eq!(a.point, b.point);
    assert_eq!(a.line, b.line);
    assert_eq!(a.polygon, b.polygon);
    assert_eq!(a.polygon_stipple, b.polygon_stipple);
    assert_eq!(a.multisample, b.multisample);
    assert_eq!(a.lighting, b.lighting);
    assert_eq!(a.fog, b.fog);
    assert_eq!(a.hint, b.hint);
    assert_eq!(a.pixel_mode, b.pixel_mode);
    assert_eq!(a.pixel_transfer, b.pixel_transfer);
    assert_eq!(a.eval, b.eval);
    assert_eq!(a.color_ops, b.color_ops);
    assert_eq!(a.color_buffer, b.color_buffer);
    assert_eq!(a.depth, b.depth);
    assert_eq!(a.stencil, b.stencil);
    assert_eq!(a.accum, b.accum);
    assert_eq!(a.scissor, b.scissor);
    assert_eq!(a.viewport, b.viewport);
    assert_eq!(a.transform, b.transform);
    assert_eq!(a.texture, b.texture);
    assert_eq!(a.unpack, b.unpack);
    assert_eq!(a.arrays, b.arrays);
}

#[test]
fn each_group_restores_only_itself() {
    // (mask, pname that the group restores, pname outside the group).
    let cases = [
        (GL_POINT_BIT, GL_POINT_SIZE, GL_LINE_WIDTH),
        (GL_LINE_BIT, GL_LINE_WIDTH, GL_POINT_SIZE),
        (GL_POLYGON_BIT, GL_CULL_FACE_MODE, GL_LINE_WIDTH),
        (GL_FOG_BIT, GL_FOG_DENSITY, GL_FOG_HINT),
        (GL_HINT_BIT, GL_FOG_HINT, GL_FOG_DENSITY),
        (GL_PIXEL_MODE_BIT, GL_ZOOM_X, GL_UNPACK_ALIGNMENT),
        (GL_EVAL_BIT, GL_MAP1_GRID_SEGMENTS, GL_ZOOM_X),
        (GL_COLOR_BUFFER_BIT, GL_COLOR_CLEAR_VALUE, GL_DEPTH_FUNC),
        (GL_DEPTH_BUFFER_BIT, GL_DEPTH_FUNC, GL_STENCIL_WRITEMASK),
        (GL_STENCIL_BUFFER_BIT, GL_STENCIL_WRITEMASK, GL_DEPTH_FUNC),
        (GL_ACCUM_BUFFER_BIT, GL_ACCUM_CLEAR_VALUE, GL_SCISSOR_BOX),
        (GL_SCISSOR_BIT, GL_SCISSOR_BOX, GL_VIEWPORT),
        (GL_VIEWPORT_BIT, GL_VIEWPORT, GL_SCISSOR_BOX),
        (GL_TRANSFORM_BIT, GL_MATRIX_MODE, GL_ACTIVE_TEXTURE),
        (GL_TEXTURE_BIT, GL_ACTIVE_TEXTURE, GL_MATRIX_MODE),
        (GL_LIGHTING_BIT, GL_SHADE_MODEL, GL_BLEND),
        (GL_ENABLE_BIT, GL_BLEND, GL_SHADE_MODEL),
        (GL_CURRENT_BIT, GL_CURRENT_COLOR, GL_BLEND),
        (GL_MULTISAMPLE_BIT, GL_SAMPLE_COVERAGE_VALUE, GL_BLEND),
    ];
    for (mask, inside, outside) in cases {
        let mut c = ctx();
        let before_in = floats(&mut c, inside);
        run(&mut c, C::PushAttrib { mask });
        change_everything(&mut c);
        let after_out = floats(&mut c, outside);
        assert_ne!(floats(&mut c, inside), before_in, "mask {mask:#x}");
        run(&mut c, C::PopAttrib);
        assert_eq!(
            floats(&mut c, inside),
            before_in,
            "mask {mask:#x} pname {inside:#x}"
        );
        assert_eq!(
            floats(&mut c, outside),
            after_out,
            "mask {mask:#x} pname {outside:#x}"
        );
        no_error(&mut c);
    }
}

#[test]
fn enable_bit_covers_lights_and_every_texture_unit() {
    let mut c = ctx();
    run(
        &mut c,
        C::PushAttrib {
            mask: GL_ENABLE_BIT,
        },
    );
    change_everything(&mut c); // enables TEXTURE_1D on unit 0, then selects unit 3
    run(
        &mut c,
        C::Enable {
            cap: GL_TEXTURE_CUBE_MAP,
        },
    );
    run(&mut c, C::PopAttrib);
    assert!(!enabled(&mut c, GL_LIGHT3));
    assert!(!enabled(&mut c, GL_TEXTURE_CUBE_MAP));
    run(
        &mut c,
        C::ActiveTexture {
            texture: GL_TEXTURE0,
        },
    );
    assert!(!enabled(&mut c, GL_TEXTURE_1D));
    // The polygon stipple pattern is not an enable.
    assert_eq!(c.state.polygon_stipple.rows[0], 0x0F0F_0F0F);
}

#[test]
fn client_attrib_groups() {
    let mut c = ctx();
    run(
        &mut c,
        C::PushClientAttrib {
            mask: GL_CLIENT_PIXEL_STORE_BIT,
        },
    );
    change_everything(&mut c);
    run(&mut c, C::PopClientAttrib);
    assert_eq!(ints(&mut c, GL_UNPACK_ALIGNMENT), [4]);
    assert_eq!(ints(&mut c, GL_COLOR_ARRAY_STRIDE), [12]);
    run(
        &mut c,
        C::PushClientAttrib {
            mask: GL_CLIENT_VERTEX_ARRAY_BIT,
        },
    );
    run(
        &mut c,
        C::ColorPointer {
            size: 4,
            ty: GL_UNSIGNED_BYTE,
            stride: 0,
            offset: 8,
        },
    );
    run(
        &mut c,
        C::EnableClientState {
            array: GL_COLOR_ARRAY,
        },
    );
    run(
        &mut c,
        C::PixelStore {
            pname: GL_UNPACK_ALIGNMENT,
            param: 2.0,
        },
    );
    run(&mut c, C::PopClientAttrib);
    assert_eq!(ints(&mut c, GL_COLOR_ARRAY_STRIDE), [12]);
    assert!(!enabled(&mut c, GL_COLOR_ARRAY));
    assert_eq!(ints(&mut c, GL_UNPACK_ALIGNMENT), [2]);
    no_error(&mut c);
}

#[test]
fn list_bit_and_texture_object_parameters() {
    let mut c = ctx();
    run(&mut c, C::ListBase { base: 5 });
    run(
        &mut c,
        C::BindTexture {
            target: GL_TEXTURE_2D,
            texture: 3,
        },
    );
    let get = C::GetTexParameter {
        target: GL_TEXTURE_2D,
        pname: GL_TEXTURE_MIN_FILTER,
    };
    let before = run(&mut c, get.clone());
    run(
        &mut c,
        C::PushAttrib {
            mask: GL_LIST_BIT | GL_TEXTURE_BIT,
        },
    );
    run(&mut c, C::ListBase { base: 9 });
    let linear = Params::I([GL_LINEAR as i32, 0, 0, 0]);
    run(
        &mut c,
        C::TexParameter {
            target: GL_TEXTURE_2D,
            pname: GL_TEXTURE_MIN_FILTER,
            params: linear,
        },
    );
    run(
        &mut c,
        C::BindTexture {
            target: GL_TEXTURE_2D,
            texture: 4,
        },
    );
    assert_eq!(ints(&mut c, GL_LIST_BASE), [9]);
    run(&mut c, C::PopAttrib);
    assert_eq!(ints(&mut c, GL_LIST_BASE), [5]);
    assert_eq!(ints(&mut c, GL_TEXTURE_BINDING_2D), [3]);
    assert_eq!(run(&mut c, get), before);
    no_error(&mut c);
}
