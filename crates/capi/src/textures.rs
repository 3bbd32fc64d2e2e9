//! Texture images (spec 3.8.1-3.8.3): glTexImage*, glTexSubImage*, glCompressedTex*,
//! glGetTexImage, glGetCompressedTexImage. 1D and 2D images are 3D images of depth/height 1.
#![allow(non_snake_case, clippy::too_many_arguments)]

use std::ffi::c_void;

use gl::enums::*;
use gl::{Command, Reply};

use crate::current::{with_current, CapiContext};
use crate::image::{compressed_in, image_in, image_out, negative_size, reply_out, Layout};

/// The server tells 1D, 2D and 3D images apart by their target, so a target of another
/// dimensionality than the entry point's (glTexImage1D(GL_TEXTURE_2D, ...)) is sent as 0, which
/// the server rejects with GL_INVALID_ENUM (spec 3.8.1: each command takes only its own
/// targets). Also used by the generated glCopyTex(Sub)Image entry points.
pub(crate) fn target_of_dims(dims: u8, target: u32) -> u32 {
    let one = matches!(target, GL_TEXTURE_1D | GL_PROXY_TEXTURE_1D);
    let three = matches!(target, GL_TEXTURE_3D | GL_PROXY_TEXTURE_3D);
    let wrong = match dims {
        1 => three || is_2d_target(target),
        2 => one || three,
        _ => one || is_2d_target(target),
    };
    if wrong {
        0
    } else {
        target
    }
}

fn is_2d_target(target: u32) -> bool {
    matches!(
        target,
        GL_TEXTURE_2D | GL_PROXY_TEXTURE_2D | GL_TEXTURE_CUBE_MAP | GL_PROXY_TEXTURE_CUBE_MAP
    ) || (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target)
}

/// What a glTex(Sub)Image* command writes (spec 3.8.1, 3.8.2): a new image of a level, or a
/// region of the level's image at an offset.
enum Dest {
    /// glTexImage: the image's internal format and border.
    Level(i32, i32),
    /// glTexSubImage: the region's offset.
    Region((i32, i32, i32)),
}

/// Copies the image at `pixels` (`w` x `h` x `d` texels of `format` and `ty`, laid out by the
/// unpack state) and executes the glTexImage or glTexSubImage command `dest` asks for.
///
/// # Safety
/// `pixels` is null or holds the image as the unpack state lays it out.
unsafe fn tex_image(
    (dims, layout): (u8, Layout),
    (target, level): (u32, i32),
    dest: Dest,
    (w, h, d): (i32, i32, i32),
    (format, ty): (u32, u32),
    pixels: *const c_void,
) {
    let target = target_of_dims(dims, target);
    with_current((), |cx| {
        // SAFETY: caller's contract.
        let Ok(data) = (unsafe { image_in(cx, layout, (w, h, d), format, ty, pixels) }) else {
            return;
        };
        cx.execute(match dest {
            Dest::Level(internalformat, border) => Command::TexImage {
                target,
                level,
                internalformat,
                w,
                h,
                d,
                border,
                format,
                ty,
                data,
            },
            Dest::Region((x, y, z)) => Command::TexSubImage {
                target,
                level,
                x,
                y,
                z,
                w,
                h,
                d,
                format,
                ty,
                data,
            },
        });
    })
}

/// # Safety
/// `pixels` is null or holds the image as the unpack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glTexImage1D(
    target: u32,
    level: i32,
    internalformat: i32,
    width: i32,
    border: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    let dest = Dest::Level(internalformat, border);
    let (t, s) = ((target, level), (width, 1, 1));
    // SAFETY: caller's contract.
    unsafe { tex_image((1, Layout::Flat), t, dest, s, (format, ty), pixels) }
}

/// # Safety
/// `pixels` is null or holds the image as the unpack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glTexImage2D(
    target: u32,
    level: i32,
    internalformat: i32,
    width: i32,
    height: i32,
    border: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    let dest = Dest::Level(internalformat, border);
    let (t, s) = ((target, level), (width, height, 1));
    // SAFETY: caller's contract.
    unsafe { tex_image((2, Layout::Flat), t, dest, s, (format, ty), pixels) }
}

/// # Safety
/// `pixels` is null or holds the image as the unpack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glTexImage3D(
    target: u32,
    level: i32,
    internalformat: i32,
    width: i32,
    height: i32,
    depth: i32,
    border: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    let dest = Dest::Level(internalformat, border);
    let (t, s) = ((target, level), (width, height, depth));
    // SAFETY: caller's contract.
    unsafe { tex_image((3, Layout::Volume), t, dest, s, (format, ty), pixels) }
}

/// # Safety
/// `pixels` holds the image as the unpack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage1D(
    target: u32,
    level: i32,
    xoffset: i32,
    width: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    let dest = Dest::Region((xoffset, 0, 0));
    let (t, s) = ((target, level), (width, 1, 1));
    // SAFETY: caller's contract.
    unsafe { tex_image((1, Layout::Flat), t, dest, s, (format, ty), pixels) }
}

/// # Safety
/// `pixels` holds the image as the unpack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage2D(
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    let dest = Dest::Region((xoffset, yoffset, 0));
    let (t, s) = ((target, level), (width, height, 1));
    // SAFETY: caller's contract.
    unsafe { tex_image((2, Layout::Flat), t, dest, s, (format, ty), pixels) }
}

/// # Safety
/// `pixels` holds the image as the unpack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage3D(
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    zoffset: i32,
    width: i32,
    height: i32,
    depth: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    let dest = Dest::Region((xoffset, yoffset, zoffset));
    let (t, s) = ((target, level), (width, height, depth));
    // SAFETY: caller's contract.
    unsafe { tex_image((3, Layout::Volume), t, dest, s, (format, ty), pixels) }
}

/// Copies the `image_size` bytes of a compressed image at `data` and executes the command
/// `command` makes of them; a negative size then records GL_INVALID_VALUE ([`compressed_in`]).
///
/// # Safety
/// `data` holds `image_size` bytes.
unsafe fn send_compressed(
    image_size: i32,
    data: *const c_void,
    command: impl FnOnce(Vec<u8>) -> Command,
) {
    with_current((), |cx| {
        // SAFETY: caller's contract.
        if let Some(data) = unsafe { compressed_in(cx, image_size, data) } {
            cx.execute(command(data));
            negative_size(cx, image_size as i64);
        }
    })
}

/// # Safety
/// `data` holds `image_size` bytes.
unsafe fn compressed_image(
    (target, level, internalformat): (u32, i32, u32),
    (w, h, d): (i32, i32, i32),
    border: i32,
    image_size: i32,
    data: *const c_void,
) {
    // SAFETY: caller's contract.
    unsafe {
        send_compressed(image_size, data, |data| Command::CompressedTexImage {
            target,
            level,
            internalformat,
            w,
            h,
            d,
            border,
            data: data.into(),
        })
    }
}

/// # Safety
/// `data` holds `image_size` bytes.
unsafe fn compressed_sub_image(
    (target, level): (u32, i32),
    (x, y, z): (i32, i32, i32),
    (w, h, d): (i32, i32, i32),
    format: u32,
    image_size: i32,
    data: *const c_void,
) {
    // SAFETY: caller's contract.
    unsafe {
        send_compressed(image_size, data, |data| Command::CompressedTexSubImage {
            target,
            level,
            x,
            y,
            z,
            w,
            h,
            d,
            format,
            data: data.into(),
        })
    }
}

/// # Safety
/// `data` holds `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexImage1D(
    target: u32,
    level: i32,
    internalformat: u32,
    width: i32,
    border: i32,
    image_size: i32,
    data: *const c_void,
) {
    let t = (target, level, internalformat);
    // SAFETY: caller's contract.
    unsafe { compressed_image(t, (width, 1, 1), border, image_size, data) }
}

/// # Safety
/// `data` holds `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexImage2D(
    target: u32,
    level: i32,
    internalformat: u32,
    width: i32,
    height: i32,
    border: i32,
    image_size: i32,
    data: *const c_void,
) {
    let t = (target, level, internalformat);
    // SAFETY: caller's contract.
    unsafe { compressed_image(t, (width, height, 1), border, image_size, data) }
}

/// # Safety
/// `data` holds `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexImage3D(
    target: u32,
    level: i32,
    internalformat: u32,
    width: i32,
    height: i32,
    depth: i32,
    border: i32,
    image_size: i32,
    data: *const c_void,
) {
    let t = (target, level, internalformat);
    // SAFETY: caller's contract.
    unsafe { compressed_image(t, (width, height, depth), border, image_size, data) }
}

/// # Safety
/// `data` holds `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexSubImage1D(
    target: u32,
    level: i32,
    xoffset: i32,
    width: i32,
    format: u32,
    image_size: i32,
    data: *const c_void,
) {
    let (o, s) = ((xoffset, 0, 0), (width, 1, 1));
    // SAFETY: caller's contract.
    unsafe { compressed_sub_image((target, level), o, s, format, image_size, data) }
}

/// # Safety
/// `data` holds `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexSubImage2D(
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    width: i32,
    height: i32,
    format: u32,
    image_size: i32,
    data: *const c_void,
) {
    let (o, s) = ((xoffset, yoffset, 0), (width, height, 1));
    // SAFETY: caller's contract.
    unsafe { compressed_sub_image((target, level), o, s, format, image_size, data) }
}

/// # Safety
/// `data` holds `image_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glCompressedTexSubImage3D(
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    zoffset: i32,
    width: i32,
    height: i32,
    depth: i32,
    format: u32,
    image_size: i32,
    data: *const c_void,
) {
    let (o, s) = ((xoffset, yoffset, zoffset), (width, height, depth));
    // SAFETY: caller's contract.
    unsafe { compressed_sub_image((target, level), o, s, format, image_size, data) }
}

/// The size of a texture level (0 when the level has no image or the query fails).
fn level_size(cx: &mut CapiContext, target: u32, level: i32) -> (i32, i32, i32) {
    let mut q = |pname| match cx.gl.execute(Command::GetTexLevelParameter {
        target,
        level,
        pname,
    }) {
        Reply::Ints(v) => v.first().copied().unwrap_or(0),
        Reply::Floats(v) => v.first().map_or(0, |f| *f as i32),
        r => r.as_int(),
    };
    let (w, h, d) = (
        q(GL_TEXTURE_WIDTH),
        q(GL_TEXTURE_HEIGHT),
        q(GL_TEXTURE_DEPTH),
    );
    (w, h.max(1), d.max(1))
}

/// # Safety
/// `pixels` has room for the level's image as the pack state lays it out.
#[no_mangle]
pub unsafe extern "C" fn glGetTexImage(
    target: u32,
    level: i32,
    format: u32,
    ty: u32,
    pixels: *mut c_void,
) {
    with_current((), |cx| {
        let size = level_size(cx, target, level);
        let layout = if target == GL_TEXTURE_3D {
            Layout::Volume
        } else {
            Layout::Flat
        };
        // SAFETY: caller's contract.
        let Ok(dest) = (unsafe { image_out(cx, layout, size, format, ty, pixels) }) else {
            return;
        };
        let room = dest.len();
        let r = cx.execute(Command::GetTexImage {
            target,
            level,
            format,
            ty,
            dest,
        });
        // SAFETY: room bytes at pixels (caller's contract).
        unsafe { reply_out(&r, pixels, room) };
    })
}

/// # Safety
/// `img` has room for GL_TEXTURE_COMPRESSED_IMAGE_SIZE bytes.
#[no_mangle]
pub unsafe extern "C" fn glGetCompressedTexImage(target: u32, level: i32, img: *mut c_void) {
    with_current((), |cx| {
        let r = cx.execute(Command::GetCompressedTexImage { target, level });
        if let Reply::Bytes(b) = &r {
            if !b.is_empty() && img.is_null() {
                return cx.null_pointer();
            }
            // SAFETY: room for the compressed image (caller's contract).
            unsafe { reply_out(&r, img, b.len()) };
        }
    })
}
