//! Texture objects, images, parameters and their errors (spec 3.8, 6.1.4).

use super::Kind;
use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::types::{Params, Reply};

/// glTexSubImage2D of one GL_UNSIGNED_BYTE texel of `format` at (x, y) of `level`.
pub(crate) fn texel_sub_image(
    target: u32,
    level: i32,
    (x, y): (i32, i32),
    format: u32,
    data: Option<Vec<u8>>,
) -> C {
    C::TexSubImage {
        target,
        level,
        x,
        y,
        z: 0,
        w: 1,
        h: 1,
        d: 1,
        format,
        ty: GL_UNSIGNED_BYTE,
        // One texel: the initial unpack modes lay it out as any would.
        data: data.map(|bytes| crate::types::Pixels {
            unpack: Default::default(),
            bytes: bytes.into(),
        }),
    }
}

/// glTexSubImage2D of the one RGBA8 texel `texel` at (x, y) of level 0 of GL_TEXTURE_2D.
pub(crate) fn rgba8_texel_at(x: i32, y: i32, texel: [u8; 4]) -> C {
    texel_sub_image(GL_TEXTURE_2D, 0, (x, y), GL_RGBA, Some(texel.to_vec()))
}

fn err(ctx: &mut Context) -> Option<GlError> {
    ctx.error.take()
}

#[allow(clippy::too_many_arguments)]
fn tex_image(
    ctx: &mut Context,
    target: u32,
    level: i32,
    ifmt: u32,
    w: i32,
    h: i32,
    d: i32,
    border: i32,
    format: u32,
    ty: u32,
    data: Option<Vec<u8>>,
) {
    let data = data.map(|d| ctx.client_pixels(d));
    ctx.execute(C::TexImage {
        target,
        level,
        internalformat: ifmt as i32,
        w,
        h,
        d,
        border,
        format,
        ty,
        data,
    });
}

pub(super) fn tex2d(ctx: &mut Context, ifmt: u32, w: i32, h: i32, format: u32, data: Vec<u8>) {
    tex_image(
        ctx,
        GL_TEXTURE_2D,
        0,
        ifmt,
        w,
        h,
        1,
        0,
        format,
        GL_UNSIGNED_BYTE,
        Some(data),
    );
}

/// A depth (or depth-stencil) image of level 0 from `data` in `format`/`ty`.
#[allow(clippy::too_many_arguments)]
fn tex_depth(
    ctx: &mut Context,
    target: u32,
    ifmt: u32,
    w: i32,
    h: i32,
    format: u32,
    ty: u32,
    data: Vec<u8>,
) {
    tex_image(ctx, target, 0, ifmt, w, h, 1, 0, format, ty, Some(data));
}

fn get_image(ctx: &mut Context, target: u32, level: i32, format: u32, n: usize) -> Vec<u8> {
    get_image_as(ctx, target, level, format, GL_UNSIGNED_BYTE, n)
}

/// glGetTexImage into `n` bytes (0xEE before) of `format`/`ty`.
fn get_image_as(
    ctx: &mut Context,
    target: u32,
    level: i32,
    format: u32,
    ty: u32,
    n: usize,
) -> Vec<u8> {
    let r = ctx.execute(C::GetTexImage {
        target,
        level,
        format,
        ty,
        dest: vec![0xEE; n],
    });
    let Reply::Bytes(b) = r else { panic!("{r:?}") };
    b
}

fn level_param(ctx: &mut Context, target: u32, level: i32, pname: u32) -> i32 {
    ctx.execute(C::GetTexLevelParameter {
        target,
        level,
        pname,
    })
    .as_int()
}

#[test]
fn objects_bind_delete() {
    let mut ctx = Context::new();
    let Reply::Uints(n) = ctx.execute(C::GenTextures { n: 2 }) else {
        panic!()
    };
    assert_eq!(n, vec![1, 2]);
    assert_eq!(ctx.execute(C::IsTexture { texture: 1 }), Reply::Bool(false));
    ctx.execute(C::BindTexture {
        target: GL_TEXTURE_2D,
        texture: 1,
    });
    assert_eq!(ctx.execute(C::IsTexture { texture: 1 }), Reply::Bool(true));
    assert_eq!(ctx.state.texture.unit().binding_2d, 1);
    ctx.execute(C::BindTexture {
        target: GL_TEXTURE_1D,
        texture: 1,
    });
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "target mismatch"
    );
    ctx.execute(C::BindTexture {
        target: GL_TEXTURE_2D + 100,
        texture: 1,
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    let resident = ctx.execute(C::AreTexturesResident { textures: vec![1] });
    assert_eq!(resident, Reply::Bool(true));
    ctx.execute(C::AreTexturesResident {
        textures: vec![1, 2],
    });
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidValue),
        "2 is not a texture yet"
    );
    ctx.execute(C::PrioritizeTextures {
        textures: vec![1, 9].into(),
        priorities: vec![2.0, 0.5].into(),
    });
    let p = ctx.execute(C::GetTexParameter {
        target: GL_TEXTURE_2D,
        pname: GL_TEXTURE_PRIORITY,
    });
    assert_eq!(p, Reply::Floats(vec![1.0]));
    ctx.execute(C::DeleteTextures { textures: vec![1] });
    assert_eq!(
        ctx.state.texture.unit().binding_2d,
        0,
        "deleting a bound texture binds 0"
    );
    assert_eq!(ctx.execute(C::IsTexture { texture: 1 }), Reply::Bool(false));
    assert_eq!(err(&mut ctx), None);
}

#[test]
fn image_round_trip_and_level_parameters() {
    let mut ctx = Context::new();
    ctx.execute(C::BindTexture {
        target: GL_TEXTURE_2D,
        texture: 3,
    });
    let data: Vec<u8> = (0..2 * 2 * 4).map(|i| i as u8 * 10).collect();
    tex2d(&mut ctx, GL_RGBA8, 2, 2, GL_RGBA, data.clone());
    assert_eq!(err(&mut ctx), None);
    assert_eq!(get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_RGBA, 16), data);
    // BGR packing of the same texels.
    let bgr = get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_BGR, 12);
    assert_eq!(&bgr[..6], &[20, 10, 0, 60, 50, 40]);
    let lp = |ctx: &mut Context, pname| level_param(ctx, GL_TEXTURE_2D, 0, pname);
    assert_eq!(lp(&mut ctx, GL_TEXTURE_WIDTH), 2);
    assert_eq!(lp(&mut ctx, GL_TEXTURE_HEIGHT), 2);
    assert_eq!(lp(&mut ctx, GL_TEXTURE_DEPTH), 1);
    assert_eq!(lp(&mut ctx, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA8 as i32);
    assert_eq!(lp(&mut ctx, GL_TEXTURE_RED_SIZE), 8);
    assert_eq!(lp(&mut ctx, GL_TEXTURE_LUMINANCE_SIZE), 0);
    assert_eq!(lp(&mut ctx, GL_TEXTURE_COMPRESSED), 0);
    assert_eq!(level_param(&mut ctx, GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH), 0);
    assert_eq!(
        level_param(&mut ctx, GL_TEXTURE_2D, 1, GL_TEXTURE_INTERNAL_FORMAT),
        1
    );
    ctx.execute(C::GetTexLevelParameter {
        target: GL_TEXTURE_2D,
        level: 0,
        pname: GL_TEXTURE_COMPRESSED_IMAGE_SIZE,
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation));
    ctx.execute(C::GetTexLevelParameter {
        target: GL_TEXTURE_CUBE_MAP,
        level: 0,
        pname: GL_TEXTURE_WIDTH,
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    // The sampler's view.
    let obj = ctx.bound_texture(0, Kind::T2D);
    let obj = obj.read().unwrap();
    assert_eq!(
        obj.image(0, 0).unwrap().texel_rgba8(1, 1, 0),
        [120, 130, 140, 150]
    );
}

#[test]
fn luminance_and_alpha_return_per_table_6_1() {
    let mut ctx = Context::new();
    tex2d(
        &mut ctx,
        GL_LUMINANCE,
        1,
        1,
        GL_RGBA,
        vec![100, 50, 25, 200],
    );
    assert_eq!(
        get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_RGBA, 4),
        vec![100, 0, 0, 255]
    );
    tex2d(&mut ctx, GL_ALPHA, 1, 1, GL_RGBA, vec![100, 50, 25, 200]);
    assert_eq!(
        get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_RGBA, 4),
        vec![0, 0, 0, 200]
    );
    // An RGB texture read as luminance gives L = R (not R+G+B).
    tex2d(&mut ctx, GL_RGB, 1, 1, GL_RGB, vec![10, 20, 30]);
    assert_eq!(
        get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 2),
        vec![10, 255]
    );
    tex2d(&mut ctx, 2, 1, 1, GL_LUMINANCE_ALPHA, vec![7, 9]);
    assert_eq!(
        get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_RGBA, 4),
        vec![7, 0, 0, 9]
    );
    assert_eq!(
        level_param(&mut ctx, GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT),
        2
    );
    assert_eq!(err(&mut ctx), None);
}

#[test]
fn tex_image_errors() {
    let mut ctx = Context::new();
    let mut t = |target, level, ifmt, w, h, d, border, format, ty| {
        tex_image(
            &mut ctx, target, level, ifmt, w, h, d, border, format, ty, None,
        );
        ctx.error.take()
    };
    let (rgba, ub) = (GL_RGBA, GL_UNSIGNED_BYTE);
    assert_eq!(
        t(GL_TEXTURE_2D, 0, GL_RGBA, 3, 4, 1, 0, rgba, ub),
        None,
        "NPOT, as Mesa"
    );
    assert_eq!(
        t(GL_TEXTURE_2D, 0, GL_RGBA, 2, 4, 1, 1, rgba, ub),
        Some(GlError::InvalidValue),
        "nothing inside the border"
    );
    assert_eq!(
        t(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, 2, rgba, ub),
        Some(GlError::InvalidValue),
        "border"
    );
    assert_eq!(
        t(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, 1, rgba, ub),
        None,
        "4 + 2 border"
    );
    assert_eq!(
        t(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 1, 0, rgba, ub),
        Some(GlError::InvalidValue)
    );
    assert_eq!(
        t(GL_TEXTURE_2D, 12, GL_RGBA, 1, 1, 1, 0, rgba, ub),
        Some(GlError::InvalidValue)
    );
    assert_eq!(
        t(GL_TEXTURE_2D, 0, 5, 4, 4, 1, 0, rgba, ub),
        Some(GlError::InvalidValue),
        "ifmt"
    );
    assert_eq!(
        t(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 1, 0, rgba, ub),
        Some(GlError::InvalidValue)
    );
    assert_eq!(
        t(GL_TEXTURE_2D, 0, GL_RGBA, 4096, 4, 1, 0, rgba, ub),
        Some(GlError::InvalidValue)
    );
    assert_eq!(
        t(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 4, 1, 0, rgba, ub),
        Some(GlError::InvalidEnum)
    );
    assert_eq!(
        t(
            GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
            0,
            GL_RGBA,
            4,
            2,
            1,
            0,
            rgba,
            ub
        ),
        Some(GlError::InvalidValue)
    );
    assert_eq!(
        t(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, 0, GL_STENCIL_INDEX, ub),
        Some(GlError::InvalidEnum)
    );
    assert_eq!(
        t(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            4,
            4,
            1,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT
        ),
        Some(GlError::InvalidOperation)
    );
    assert_eq!(
        t(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 1, 0, rgba, ub),
        Some(GlError::InvalidOperation)
    );
    assert_eq!(
        t(
            GL_TEXTURE_3D,
            0,
            GL_DEPTH_COMPONENT,
            4,
            4,
            4,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT
        ),
        Some(GlError::InvalidOperation)
    );
    assert_eq!(
        t(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            4,
            4,
            1,
            0,
            rgba,
            GL_UNSIGNED_SHORT_5_6_5
        ),
        Some(GlError::InvalidOperation)
    );
    assert_eq!(
        t(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, 0, rgba, GL_BITMAP),
        Some(GlError::InvalidEnum)
    );
    assert_eq!(
        t(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT24,
            4,
            4,
            1,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT
        ),
        None
    );
    assert_eq!(t(GL_TEXTURE_3D, 0, GL_RGB5, 4, 2, 8, 0, GL_RGB, ub), None);
    assert_eq!(
        t(GL_TEXTURE_3D, 0, GL_RGB5, 4, 2, 512, 0, GL_RGB, ub),
        Some(GlError::InvalidValue)
    );
    assert_eq!(
        t(GL_TEXTURE_1D, 0, GL_RGB, 0, 1, 1, 0, GL_RGB, ub),
        None,
        "null texture"
    );
    assert_eq!(
        t(GL_TEXTURE_1D, 0, GL_RGB, 4, 2, 1, 0, GL_RGB, ub),
        Some(GlError::InvalidValue),
        "1D height"
    );
}

#[test]
fn proxies_check_size_without_errors() {
    let mut ctx = Context::new();
    tex_image(
        &mut ctx,
        GL_PROXY_TEXTURE_2D,
        0,
        GL_RGBA,
        64,
        32,
        1,
        0,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        None,
    );
    assert_eq!(
        level_param(&mut ctx, GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH),
        64
    );
    assert_eq!(
        level_param(&mut ctx, GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT),
        32
    );
    assert_eq!(
        level_param(&mut ctx, GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT),
        GL_RGBA as i32
    );
    tex_image(
        &mut ctx,
        GL_PROXY_TEXTURE_2D,
        0,
        GL_RGBA,
        8192,
        32,
        1,
        0,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        None,
    );
    assert_eq!(err(&mut ctx), None);
    assert_eq!(
        level_param(&mut ctx, GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH),
        0
    );
    assert_eq!(
        level_param(&mut ctx, GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE),
        0
    );
    tex_image(
        &mut ctx,
        GL_PROXY_TEXTURE_CUBE_MAP,
        0,
        GL_RGB,
        16,
        16,
        1,
        0,
        GL_RGB,
        GL_UNSIGNED_BYTE,
        None,
    );
    assert_eq!(
        level_param(&mut ctx, GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH),
        16
    );
    // The real 2D texture is untouched by proxies.
    assert_eq!(level_param(&mut ctx, GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
    ctx.execute(texel_sub_image(
        GL_PROXY_TEXTURE_2D,
        0,
        (0, 0),
        GL_RGBA,
        None,
    ));
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
}

#[test]
fn sub_image_unpack_state_and_transfer() {
    let mut ctx = Context::new();
    tex2d(&mut ctx, GL_RGB, 4, 2, GL_RGB, vec![0; 4 * 2 * 3 + 8]);
    // A 2x1 sub-image taken from a 3-pixel-wide luminance row with skip 1.
    ctx.state.unpack.row_length = 3;
    ctx.state.unpack.skip_pixels = 1;
    ctx.execute(C::PixelTransfer {
        pname: GL_RED_SCALE,
        param: 0.5,
    });
    ctx.state.pixel_transfer.scale[0] = 0.5;
    let sub = |ctx: &mut Context, x, y, w, h, data| {
        ctx.execute(C::TexSubImage {
            target: GL_TEXTURE_2D,
            level: 0,
            x,
            y,
            z: 0,
            w,
            h,
            d: 1,
            format: GL_LUMINANCE,
            ty: GL_UNSIGNED_BYTE,
            data,
        });
        ctx.error.take()
    };
    let data = Some(ctx.client_pixels(vec![9, 200, 100]));
    assert_eq!(sub(&mut ctx, 1, 1, 2, 1, data), None);
    ctx.state.unpack = Default::default();
    ctx.state.pixel_transfer = Default::default();
    let img = get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_RGB, 4 * 2 * 3);
    // Row 1 starts at byte 12 (4 RGB texels, already 4-aligned).
    assert_eq!(
        &img[12..24],
        &[0, 0, 0, 100, 200, 200, 50, 100, 100, 0, 0, 0]
    );
    assert_eq!(sub(&mut ctx, 3, 0, 2, 1, None), Some(GlError::InvalidValue));
    assert_eq!(
        sub(&mut ctx, -1, 0, 1, 1, None),
        Some(GlError::InvalidValue)
    );
    assert_eq!(
        sub(&mut ctx, 0, 0, -1, 1, None),
        Some(GlError::InvalidValue)
    );
    ctx.execute(texel_sub_image(GL_TEXTURE_2D, 3, (0, 0), GL_RGB, None));
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "no image at level 3"
    );
}

#[test]
fn three_d_images_use_skip_images() {
    let mut ctx = Context::new();
    ctx.state.unpack.skip_images = 1;
    ctx.state.unpack.alignment = 1;
    // 2x1x2 luminance; the first image (2 bytes) is skipped.
    tex_image(
        &mut ctx,
        GL_TEXTURE_3D,
        0,
        GL_LUMINANCE,
        2,
        1,
        2,
        0,
        GL_LUMINANCE,
        GL_UNSIGNED_BYTE,
        Some(vec![1, 2, 3, 4, 5, 6]),
    );
    assert_eq!(err(&mut ctx), None);
    ctx.state.unpack = Default::default();
    ctx.state.pack.alignment = 1;
    assert_eq!(
        get_image(&mut ctx, GL_TEXTURE_3D, 0, GL_LUMINANCE, 4),
        vec![3, 4, 5, 6]
    );
    assert_eq!(level_param(&mut ctx, GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH), 2);
}

#[test]
fn parameters_and_errors() {
    let mut ctx = Context::new();
    let set = |ctx: &mut Context, pname, p| {
        ctx.execute(C::TexParameter {
            target: GL_TEXTURE_2D,
            pname,
            params: p,
        });
        ctx.error.take()
    };
    let get = |ctx: &mut Context, pname| {
        ctx.execute(C::GetTexParameter {
            target: GL_TEXTURE_2D,
            pname,
        })
    };
    let f = |v: f32| Params::F([v, 0.0, 0.0, 0.0]);
    assert_eq!(
        get(&mut ctx, GL_TEXTURE_MIN_FILTER),
        Reply::Floats(vec![GL_NEAREST_MIPMAP_LINEAR as f32])
    );
    assert_eq!(
        get(&mut ctx, GL_TEXTURE_WRAP_R),
        Reply::Floats(vec![GL_REPEAT as f32])
    );
    assert_eq!(
        set(&mut ctx, GL_TEXTURE_WRAP_S, f(GL_CLAMP_TO_EDGE as f32)),
        None
    );
    assert_eq!(
        get(&mut ctx, GL_TEXTURE_WRAP_S),
        Reply::Floats(vec![GL_CLAMP_TO_EDGE as f32])
    );
    assert_eq!(
        set(&mut ctx, GL_TEXTURE_WRAP_S, f(GL_NEAREST as f32)),
        Some(GlError::InvalidEnum)
    );
    assert_eq!(
        set(
            &mut ctx,
            GL_TEXTURE_MAG_FILTER,
            f(GL_LINEAR_MIPMAP_LINEAR as f32)
        ),
        Some(GlError::InvalidEnum)
    );
    assert_eq!(
        set(&mut ctx, GL_TEXTURE_BASE_LEVEL, f(-1.0)),
        Some(GlError::InvalidValue)
    );
    assert_eq!(
        set(
            &mut ctx,
            GL_TEXTURE_BORDER_COLOR,
            Params::F([2.0, 0.5, -1.0, 1.0])
        ),
        None
    );
    assert_eq!(
        get(&mut ctx, GL_TEXTURE_BORDER_COLOR),
        Reply::Floats(vec![1.0, 0.5, 0.0, 1.0])
    );
    assert_eq!(
        set(
            &mut ctx,
            GL_TEXTURE_BORDER_COLOR,
            Params::I([i32::MAX, 0, 0, 0])
        ),
        None
    );
    assert_eq!(
        get(&mut ctx, GL_TEXTURE_BORDER_COLOR),
        // Table 2.9: (2c+1)/(2^32-1), so integer 0 is 1/(2^32-1).
        Reply::Floats(vec![
            1.0,
            1.0 / 4294967295.0,
            1.0 / 4294967295.0,
            1.0 / 4294967295.0
        ])
    );
    assert_eq!(
        set(&mut ctx, GL_DEPTH_TEXTURE_MODE, f(GL_INTENSITY as f32)),
        None
    );
    assert_eq!(
        set(&mut ctx, GL_TEXTURE_COMPARE_FUNC, f(GL_GREATER as f32)),
        None
    );
    assert_eq!(
        set(&mut ctx, GL_TEXTURE_COMPARE_MODE, f(GL_RGBA as f32)),
        Some(GlError::InvalidEnum)
    );
    assert_eq!(set(&mut ctx, GL_TEXTURE_MAX_LOD, f(3.5)), None);
    assert_eq!(get(&mut ctx, GL_TEXTURE_MAX_LOD), Reply::Floats(vec![3.5]));
    assert_eq!(get(&mut ctx, GL_TEXTURE_RESIDENT), Reply::Floats(vec![1.0]));
    assert_eq!(
        set(&mut ctx, GL_TEXTURE_ENV_MODE, f(1.0)),
        Some(GlError::InvalidEnum)
    );
    ctx.execute(C::TexParameter {
        target: GL_TEXTURE_CUBE_MAP_POSITIVE_X,
        pname: GL_TEXTURE_WRAP_S,
        params: f(GL_REPEAT as f32),
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    // Push/pop of bound objects' parameters (GL_TEXTURE_BIT).
    let saved = ctx.textures.save_bound_params(&ctx.state.texture);
    set(&mut ctx, GL_TEXTURE_WRAP_S, f(GL_REPEAT as f32));
    ctx.textures.restore_bound_params(&saved);
    assert_eq!(
        get(&mut ctx, GL_TEXTURE_WRAP_S),
        Reply::Floats(vec![GL_CLAMP_TO_EDGE as f32])
    );
}

#[test]
fn generate_mipmap_box_filters() {
    let mut ctx = Context::new();
    ctx.execute(C::TexParameter {
        target: GL_TEXTURE_2D,
        pname: GL_GENERATE_MIPMAP,
        params: Params::I([1, 0, 0, 0]),
    });
    let lum: Vec<u8> = vec![0, 40, 100, 100, 80, 120, 100, 100, 0, 0, 0, 0, 0, 0, 0, 0];
    tex2d(&mut ctx, GL_LUMINANCE, 4, 4, GL_LUMINANCE, lum);
    assert_eq!(level_param(&mut ctx, GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH), 2);
    assert_eq!(level_param(&mut ctx, GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH), 1);
    assert_eq!(level_param(&mut ctx, GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH), 0);
    ctx.state.pack.alignment = 1;
    assert_eq!(
        get_image(&mut ctx, GL_TEXTURE_2D, 1, GL_LUMINANCE, 4),
        vec![60, 100, 0, 0]
    );
    assert_eq!(
        get_image(&mut ctx, GL_TEXTURE_2D, 2, GL_LUMINANCE, 1),
        vec![40]
    );
    assert_eq!(err(&mut ctx), None);
}

#[test]
fn compressed_images_are_unsupported() {
    let mut ctx = Context::new();
    ctx.execute(C::CompressedTexImage {
        target: GL_TEXTURE_2D,
        level: 0,
        internalformat: GL_COMPRESSED_RGB,
        w: 4,
        h: 4,
        d: 1,
        border: 0,
        data: vec![0; 8].into(),
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    ctx.execute(C::GetCompressedTexImage {
        target: GL_TEXTURE_2D,
        level: -1,
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidValue));
    ctx.execute(C::GetCompressedTexImage {
        target: GL_TEXTURE_2D,
        level: 0,
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation));
    // Generic compressed internal formats store their base format uncompressed.
    tex2d(
        &mut ctx,
        GL_COMPRESSED_RGBA,
        1,
        1,
        GL_RGBA,
        vec![1, 2, 3, 4],
    );
    assert_eq!(err(&mut ctx), None);
    assert_eq!(
        get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_RGBA, 4),
        vec![1, 2, 3, 4]
    );
}

#[test]
fn rgba8_fast_path_matches_the_general_path() {
    let mut ctx = Context::new();
    ctx.state.unpack.row_length = 5;
    ctx.state.unpack.skip_pixels = 1;
    ctx.state.unpack.skip_rows = 1;
    let rgba: Vec<u8> = (0..5 * 4 * 4).map(|i| (i * 7 + 3) as u8).collect();
    let bgra: Vec<u8> = rgba
        .chunks(4)
        .flat_map(|p| [p[2], p[1], p[0], p[3]])
        .collect();
    tex2d(&mut ctx, GL_RGBA, 4, 2, GL_RGBA, rgba.clone());
    ctx.state.unpack = Default::default();
    let fast = get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_RGBA, 32);
    ctx.state.unpack.row_length = 5;
    ctx.state.unpack.skip_pixels = 1;
    ctx.state.unpack.skip_rows = 1;
    tex2d(&mut ctx, GL_RGBA, 4, 2, GL_BGRA, bgra.clone());
    ctx.state.unpack = Default::default();
    let general = get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_RGBA, 32);
    assert_eq!(fast, general);
    assert_eq!(
        &fast[..4],
        &rgba[24..28],
        "row 1, pixel 1 of the client image"
    );
    // Sub-images take the same path.
    ctx.execute(rgba8_texel_at(2, 1, [1, 2, 3, 4]));
    let after = get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_RGBA, 32);
    assert_eq!(&after[24..28], &[1, 2, 3, 4]);
    assert_eq!(&after[..24], &fast[..24]);
    assert_eq!(err(&mut ctx), None);
}

#[test]
fn copy_tex_image_refuses_component_counts_with_invalid_enum() {
    let mut ctx = Context::new();
    for (target, h) in [
        (GL_TEXTURE_1D, 1),
        (GL_TEXTURE_2D, 4),
        (GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 4),
    ] {
        for ifmt in 1..=4 {
            ctx.execute(C::CopyTexImage {
                target,
                level: 0,
                internalformat: ifmt,
                x: 0,
                y: 0,
                w: 4,
                h,
                border: 0,
            });
            assert_eq!(
                err(&mut ctx),
                Some(GlError::InvalidEnum),
                "{target:#x} {ifmt}"
            );
        }
    }
    // Nothing was specified.
    assert_eq!(level_param(&mut ctx, GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
}

#[test]
fn generic_compressed_formats_report_their_base_format() {
    let mut ctx = Context::new();
    let cases = [
        (GL_COMPRESSED_ALPHA, GL_ALPHA, GL_TEXTURE_ALPHA_SIZE),
        (
            GL_COMPRESSED_LUMINANCE,
            GL_LUMINANCE,
            GL_TEXTURE_LUMINANCE_SIZE,
        ),
        (
            GL_COMPRESSED_LUMINANCE_ALPHA,
            GL_LUMINANCE_ALPHA,
            GL_TEXTURE_LUMINANCE_SIZE,
        ),
        (
            GL_COMPRESSED_INTENSITY,
            GL_INTENSITY,
            GL_TEXTURE_INTENSITY_SIZE,
        ),
        (GL_COMPRESSED_RGB, GL_RGB, GL_TEXTURE_RED_SIZE),
        (GL_COMPRESSED_RGBA, GL_RGBA, GL_TEXTURE_BLUE_SIZE),
    ];
    for (generic, base, size) in cases {
        tex2d(&mut ctx, generic, 2, 2, GL_RGBA, vec![7; 16]);
        assert_eq!(err(&mut ctx), None);
        let lp = |ctx: &mut Context, p| level_param(ctx, GL_TEXTURE_2D, 0, p);
        assert_eq!(lp(&mut ctx, GL_TEXTURE_INTERNAL_FORMAT), base as i32);
        assert_eq!(lp(&mut ctx, GL_TEXTURE_COMPRESSED), 0);
        assert_eq!(lp(&mut ctx, size), 8);
    }
    // The proxy records the same.
    tex_image(
        &mut ctx,
        GL_PROXY_TEXTURE_2D,
        0,
        GL_COMPRESSED_RGB,
        4,
        4,
        1,
        0,
        GL_RGB,
        GL_UNSIGNED_BYTE,
        None,
    );
    assert_eq!(
        level_param(&mut ctx, GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT),
        GL_RGB as i32
    );
}

#[test]
fn stencil_size_query_counts_depth_stencil_images_only() {
    use crate::pixel::depth_stencil::{GL_DEPTH24_STENCIL8, GL_UNSIGNED_INT_24_8};
    let mut ctx = Context::new();
    let stencil_size = super::format::GL_TEXTURE_STENCIL_SIZE;
    tex2d(&mut ctx, GL_RGBA8, 1, 1, GL_RGBA, vec![0; 4]);
    assert_eq!(level_param(&mut ctx, GL_TEXTURE_2D, 0, stencil_size), 0);
    let depth = |ctx: &mut Context, ifmt, format, ty| {
        tex_depth(ctx, GL_TEXTURE_2D, ifmt, 1, 1, format, ty, vec![0; 4]);
        assert_eq!(err(ctx), None);
        let lp = |ctx: &mut Context, p| level_param(ctx, GL_TEXTURE_2D, 0, p);
        (
            lp(ctx, GL_TEXTURE_DEPTH_SIZE),
            lp(ctx, stencil_size),
            lp(ctx, GL_TEXTURE_INTERNAL_FORMAT) as u32,
        )
    };
    let (ds, ui248) = (GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8);
    let d24 = GL_DEPTH_COMPONENT24;
    assert_eq!(
        depth(&mut ctx, d24, GL_DEPTH_COMPONENT, GL_FLOAT),
        (24, 0, d24)
    );
    assert_eq!(depth(&mut ctx, d24, ds, ui248), (24, 0, d24));
    let d24s8 = GL_DEPTH24_STENCIL8;
    assert_eq!(depth(&mut ctx, d24s8, ds, ui248), (24, 8, d24s8));
    assert_eq!(
        depth(&mut ctx, d24s8, GL_DEPTH_COMPONENT, GL_FLOAT),
        (24, 8, d24s8)
    );
    assert_eq!(depth(&mut ctx, ds, ds, ui248), (24, 8, ds));
    assert_eq!(
        level_param(&mut ctx, GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE),
        0
    );
}

#[test]
fn depth_stencil_formats_and_their_errors() {
    use crate::pixel::depth_stencil::{GL_DEPTH24_STENCIL8, GL_UNSIGNED_INT_24_8};
    let mut ctx = Context::new();
    let mut t = |target, ifmt, format, ty| {
        let (h, d) = if target == GL_TEXTURE_3D {
            (4, 4)
        } else if target == GL_TEXTURE_1D {
            (1, 1)
        } else {
            (4, 1)
        };
        tex_image(&mut ctx, target, 0, ifmt, 4, h, d, 0, format, ty, None);
        ctx.error.take()
    };
    let (ds, ui248) = (GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8);
    let inv_op = Some(GlError::InvalidOperation);
    for target in [GL_TEXTURE_1D, GL_TEXTURE_2D] {
        // piglit teximage-errors' allowed and refused combinations, as Mesa answers them.
        for ifmt in [
            GL_DEPTH_COMPONENT16,
            GL_DEPTH_COMPONENT24,
            GL_DEPTH24_STENCIL8,
        ] {
            assert_eq!(t(target, ifmt, ds, ui248), None, "{ifmt:#x}");
            assert_eq!(t(target, ifmt, GL_DEPTH_COMPONENT, GL_FLOAT), None);
            assert_eq!(
                t(target, ifmt, GL_STENCIL_INDEX, GL_INT),
                inv_op,
                "{ifmt:#x}"
            );
            assert_eq!(t(target, ifmt, GL_RGBA, GL_FLOAT), inv_op);
            assert_eq!(
                t(target, ifmt, ds, GL_UNSIGNED_BYTE),
                Some(GlError::InvalidEnum)
            );
            assert_eq!(t(target, ifmt, GL_DEPTH_COMPONENT, ui248), inv_op);
        }
        assert_eq!(t(target, GL_RGBA8, ds, ui248), inv_op);
        assert_eq!(t(target, GL_RGBA8, GL_DEPTH_COMPONENT, GL_FLOAT), inv_op);
        assert_eq!(t(target, GL_RGBA8, GL_RGBA, ui248), inv_op);
        // Colour textures keep refusing STENCIL_INDEX data as no format (exceptions.txt).
        assert_eq!(
            t(target, GL_RGBA8, GL_STENCIL_INDEX, GL_INT),
            Some(GlError::InvalidEnum)
        );
    }
    // No 3D depth textures (spec 3.8.1); cube map faces take depth images as in Mesa.
    assert_eq!(t(GL_TEXTURE_3D, GL_DEPTH24_STENCIL8, ds, ui248), inv_op);
    let depth = GL_DEPTH_COMPONENT;
    assert_eq!(t(GL_TEXTURE_3D, depth, depth, GL_FLOAT), inv_op);
    let face = GL_TEXTURE_CUBE_MAP_POSITIVE_X;
    assert_eq!(t(face, GL_DEPTH24_STENCIL8, ds, ui248), None);
    assert_eq!(t(face + 5, GL_DEPTH_COMPONENT16, depth, GL_FLOAT), None);
}

#[test]
fn depth_stencil_texels_round_trip() {
    use crate::pixel::depth_stencil::{GL_DEPTH24_STENCIL8, GL_UNSIGNED_INT_24_8};
    let mut ctx = Context::new();
    let raw = [0x400000BBu32, 0x7F000001, 0xC0000080, 0xFFFFFFFF];
    let bytes: Vec<u8> = raw.iter().flat_map(|v| v.to_ne_bytes()).collect();
    let get = |ctx: &mut Context, format, ty| {
        get_image_as(ctx, GL_TEXTURE_2D, 0, format, ty, 16)
            .chunks_exact(4)
            .map(|c| u32::from_ne_bytes(c.try_into().unwrap()))
            .collect::<Vec<u32>>()
    };
    for ifmt in [GL_DEPTH24_STENCIL8, GL_DEPTH_COMPONENT24] {
        tex_depth(
            &mut ctx,
            GL_TEXTURE_2D,
            ifmt,
            2,
            2,
            GL_DEPTH_STENCIL,
            GL_UNSIGNED_INT_24_8,
            bytes.clone(),
        );
        assert_eq!(err(&mut ctx), None);
        // The depth is the high 24 bits over 2^24 - 1.
        let d: Vec<f32> = get(&mut ctx, GL_DEPTH_COMPONENT, GL_FLOAT)
            .into_iter()
            .map(f32::from_bits)
            .collect();
        let want = raw.map(|v| ((v >> 8) as f64 / 16_777_215.0) as f32);
        assert_eq!(d, want, "{ifmt:#x}");
        let packed = get(&mut ctx, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8);
        if ifmt == GL_DEPTH24_STENCIL8 {
            assert_eq!(err(&mut ctx), None);
            assert_eq!(packed, raw.to_vec());
        } else {
            // No stencil to return (as Mesa).
            assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation));
        }
    }
    // TexSubImage with depth-stencil data replaces both of one texel; depth data only the
    // depth.
    tex_depth(
        &mut ctx,
        GL_TEXTURE_2D,
        GL_DEPTH24_STENCIL8,
        2,
        2,
        GL_DEPTH_STENCIL,
        GL_UNSIGNED_INT_24_8,
        bytes.clone(),
    );
    let sub = |ctx: &mut Context, x, format, ty, data: Vec<u8>| {
        ctx.execute(C::TexSubImage {
            target: GL_TEXTURE_2D,
            level: 0,
            x,
            y: 1,
            z: 0,
            w: 1,
            h: 1,
            d: 1,
            format,
            ty,
            data: Some(ctx.client_pixels(data)),
        });
        assert_eq!(err(ctx), None);
    };
    sub(
        &mut ctx,
        0,
        GL_DEPTH_STENCIL,
        GL_UNSIGNED_INT_24_8,
        0x00000105u32.to_ne_bytes().to_vec(),
    );
    sub(
        &mut ctx,
        1,
        GL_DEPTH_COMPONENT,
        GL_FLOAT,
        0.0f32.to_ne_bytes().to_vec(),
    );
    assert_eq!(
        get(&mut ctx, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8),
        vec![raw[0], raw[1], 0x00000105, 0x000000FF]
    );
}

#[test]
fn get_tex_image_returns_depth_components() {
    let mut ctx = Context::new();
    let values: Vec<f32> = (0..8).map(|i| i as f32 / 7.0).collect();
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_ne_bytes()).collect();
    for (target, w, h) in [(GL_TEXTURE_1D, 8, 1), (GL_TEXTURE_2D, 4, 2)] {
        tex_depth(
            &mut ctx,
            target,
            GL_DEPTH_COMPONENT16,
            w,
            h,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            bytes.clone(),
        );
        assert_eq!(err(&mut ctx), None);
        let b = get_image_as(&mut ctx, target, 0, GL_DEPTH_COMPONENT, GL_FLOAT, 32);
        assert_eq!(err(&mut ctx), None);
        let got: Vec<f32> = b
            .chunks_exact(4)
            .map(|c| f32::from_ne_bytes(c.try_into().unwrap()))
            .collect();
        assert_eq!(got, values, "{target:#x}");
        // Unsigned short packing scales to 0..65535.
        let b = get_image_as(
            &mut ctx,
            target,
            0,
            GL_DEPTH_COMPONENT,
            GL_UNSIGNED_SHORT,
            16,
        );
        assert_eq!(u16::from_ne_bytes([b[14], b[15]]), 65535);
        assert_eq!(u16::from_ne_bytes([b[0], b[1]]), 0);
        // A colour format for a depth image, or depth for a colour image: INVALID_OPERATION.
        get_image(&mut ctx, target, 0, GL_RGBA, 128);
        assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation));
    }
    tex2d(&mut ctx, GL_RGBA8, 1, 1, GL_RGBA, vec![0; 4]);
    get_image_as(&mut ctx, GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, 4);
    assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation));
    get_image(&mut ctx, GL_TEXTURE_2D, 0, GL_STENCIL_INDEX, 4);
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
}

#[test]
fn non_power_of_two_images_and_their_mipmaps() {
    let mut ctx = Context::new();
    // piglit cubemap-mismatch: faces of different sizes, one of them 21x21.
    for (face, size) in [(0, 64), (1, 32), (2, 21)] {
        tex_image(
            &mut ctx,
            GL_TEXTURE_CUBE_MAP_POSITIVE_X + face,
            0,
            GL_RGBA,
            size,
            size,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            None,
        );
        assert_eq!(err(&mut ctx), None);
        let target = GL_TEXTURE_CUBE_MAP_POSITIVE_X + face;
        assert_eq!(level_param(&mut ctx, target, 0, GL_TEXTURE_WIDTH), size);
        assert_eq!(level_param(&mut ctx, target, 0, GL_TEXTURE_HEIGHT), size);
    }
    // A 5x3 image generates 2x1 and 1x1 levels: each level is floor(size / 2), the 2x2 box
    // of the level above at (2i, 2j) (the last odd column/row is left out).
    ctx.execute(C::TexParameter {
        target: GL_TEXTURE_2D,
        pname: GL_GENERATE_MIPMAP,
        params: Params::I([1, 0, 0, 0]),
    });
    ctx.state.unpack.alignment = 1;
    ctx.state.pack.alignment = 1;
    #[rustfmt::skip]
    let lum: Vec<u8> = vec![
        10, 30, 50, 70, 90,
        20, 40, 60, 80, 100,
        0, 0, 0, 0, 200,
    ];
    tex2d(&mut ctx, GL_LUMINANCE, 5, 3, GL_LUMINANCE, lum);
    assert_eq!(err(&mut ctx), None);
    let size = |ctx: &mut Context, l| {
        (
            level_param(ctx, GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH),
            level_param(ctx, GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT),
        )
    };
    assert_eq!(size(&mut ctx, 1), (2, 1));
    assert_eq!(size(&mut ctx, 2), (1, 1));
    assert_eq!(size(&mut ctx, 3), (0, 0));
    assert_eq!(
        get_image(&mut ctx, GL_TEXTURE_2D, 1, GL_LUMINANCE, 2),
        vec![25, 65]
    );
    assert_eq!(
        get_image(&mut ctx, GL_TEXTURE_2D, 2, GL_LUMINANCE, 1),
        vec![45]
    );
}
