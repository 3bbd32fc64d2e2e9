//! Presenting from a thread that is not the application's: remote mode shows a frame that
//! arrives after the application stopped calling GL (it drew, swapped, and now sleeps in its
//! event loop) from a thread of softgl's (`capi` remote::glx). That thread may not touch the
//! application's `Display`: Xlib without XInitThreads has no locks, and its error handler is
//! one for the whole process. So this side path has an X connection of its own, x11rb's pure
//! Rust one, whose errors come back as values and never reach Xlib's handler.
//!
//! A put here is a core PutImage (GLX 1.4 section 2.1: the results only have to reach the
//! drawable) of the front buffer, converted by [`super::convert`] into the window's visual,
//! in strips that fit the server's largest request, then one round trip so that the server
//! has drawn it before the application's own connection puts the next frame. It is the rare
//! path (at most one frame per pause of the application), so it keeps nothing per window.

use std::sync::Mutex;

use gl::framebuffer::{ColorBuffer, Framebuffer};
use x11rb::connection::{Connection, RequestConnection};
use x11rb::protocol::xproto::{ConnectionExt as _, CreateGCAux, ImageFormat, ImageOrder};
use x11rb::rust_connection::RustConnection;

use super::layout::PixelLayout;

/// Where a side put goes: the display's name (as the application opened it), the window and
/// its visual.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SideTarget {
    pub display: String,
    pub window: u32,
    pub visual: u32,
}

/// The side connection, opened at the first side put and kept (with its display's name).
static SIDE: Mutex<Option<(String, RustConnection)>> = Mutex::new(None);

/// Puts `fb`'s front buffer into `t`'s window through the side connection, and waits for the
/// server to have done it. Err: why not (no connection, a visual softgl does not convert to,
/// an X error such as the window having gone).
pub fn put_front(t: &SideTarget, fb: &Framebuffer) -> Result<(), String> {
    let mut side = SIDE.lock().unwrap_or_else(|e| e.into_inner());
    if side.as_ref().is_none_or(|(name, _)| *name != t.display) {
        let (conn, _) = x11rb::connect(Some(&t.display)).map_err(|e| e.to_string())?;
        *side = Some((t.display.clone(), conn));
    }
    let Some((_, conn)) = side.as_ref() else {
        return Err("no side connection".into());
    };
    let r = put(conn, t, fb);
    if r.is_err() {
        // A broken connection is opened again next time.
        *side = None;
    }
    r
}

fn put(conn: &RustConnection, t: &SideTarget, fb: &Framebuffer) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| e.to_string();
    let (layout, depth, pad) = layout_of(conn, t.visual).ok_or("visual not convertible")?;
    let (w, h) = (fb.width() as usize, fb.height() as usize);
    if w == 0 || h == 0 {
        return Ok(());
    }
    let row = w * layout.bytes_per_pixel;
    let stride = row.div_ceil(pad) * pad;
    let mut image = vec![0u8; stride * h];
    super::convert(fb, ColorBuffer::Front, &layout, &mut image, stride);
    // A PutImage request is 24 bytes and its data; strips of whole rows under the limit.
    let room = conn.maximum_request_bytes().saturating_sub(64);
    let rows = (room / stride).clamp(1, h);
    let gc = conn.generate_id().map_err(|e| fail(&e))?;
    conn.create_gc(gc, t.window, &CreateGCAux::new())
        .map_err(|e| fail(&e))?
        .ignore_error();
    for y in (0..h).step_by(rows) {
        let n = rows.min(h - y);
        conn.put_image(
            ImageFormat::Z_PIXMAP,
            t.window,
            gc,
            w as u16,
            n as u16,
            0,
            y as i16,
            0,
            depth,
            &image[y * stride..(y + n) * stride],
        )
        .map_err(|e| fail(&e))?
        .ignore_error();
    }
    conn.free_gc(gc).map_err(|e| fail(&e))?.ignore_error();
    // The round trip: every request above is handled (their errors dropped) when it returns.
    conn.get_input_focus()
        .map_err(|e| fail(&e))?
        .reply()
        .map_err(|e| fail(&e))?;
    Ok(())
}

/// The layout, depth and scanline pad (bytes) of windows of visual `id` on `conn`'s server.
fn layout_of(conn: &RustConnection, id: u32) -> Option<(PixelLayout, u8, usize)> {
    let setup = conn.setup();
    let (depth, v) = setup
        .roots
        .iter()
        .flat_map(|s| &s.allowed_depths)
        .find_map(|d| {
            d.visuals
                .iter()
                .find(|v| v.visual_id == id)
                .map(|v| (d.depth, v))
        })?;
    let format = setup.pixmap_formats.iter().find(|f| f.depth == depth)?;
    let masks = [v.red_mask as u64, v.green_mask as u64, v.blue_mask as u64];
    let msb = setup.image_byte_order == ImageOrder::MSB_FIRST;
    let layout = PixelLayout::new(masks, depth as u32, format.bits_per_pixel as u32, msb)?;
    let pad = (format.scanline_pad as usize / 8).max(1);
    Some((layout, depth, pad))
}
