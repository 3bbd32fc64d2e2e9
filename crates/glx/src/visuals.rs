//! The X visuals behind FBConfigs (GLX 1.4 sections 3.3.3, 3.4): a screen's visuals as
//! `XGetVisualInfo` lists them, the visual of an FBConfig id, and the config a plain visual
//! stands for (glXGetConfig, glXCreateContext). FBConfigs are made from visuals on the client
//! side (`config`), so this is all GLX asks the server about them.

use std::collections::HashMap;
use std::os::raw::{c_int, c_void};
use std::ptr::null_mut;
use std::sync::{Mutex, MutexGuard, OnceLock};

use x11_dl::xlib::{Display, XVisualInfo};

use crate::config::{usable, FbConfig, VisualDesc};
use crate::xlib::xlib;

const VISUAL_ID_MASK: i64 = 0x1;
const VISUAL_SCREEN_MASK: i64 = 0x2;

/// The fields of an XVisualInfo a config needs.
pub fn desc(v: &XVisualInfo) -> VisualDesc {
    VisualDesc {
        visualid: v.visualid,
        screen: v.screen,
        depth: v.depth,
        class: v.class,
        red_mask: v.red_mask,
        green_mask: v.green_mask,
        blue_mask: v.blue_mask,
    }
}

/// XGetVisualInfo with a template, as an XFree-able array (null when nothing matches).
///
/// # Safety
/// `dpy` is an open display.
unsafe fn visual_infos(
    dpy: *mut Display,
    mask: i64,
    template: XVisualInfo,
) -> (*mut XVisualInfo, usize) {
    let Some(x) = xlib() else {
        return (null_mut(), 0);
    };
    let mut template = template;
    let mut n: c_int = 0;
    // SAFETY: `dpy` is open (caller); the template and count are locals.
    let p = unsafe { (x.XGetVisualInfo)(dpy, mask, &mut template, &mut n) };
    if p.is_null() {
        (null_mut(), 0)
    } else {
        (p, n.max(0) as usize)
    }
}

fn template() -> XVisualInfo {
    // SAFETY: XVisualInfo is plain C data (a null pointer and integers): all zeroes is valid.
    unsafe { std::mem::zeroed() }
}

/// Frees an array XGetVisualInfo returned.
///
/// # Safety
/// `p` is null or came from Xlib and is not used afterwards.
unsafe fn xfree<T>(p: *mut T) {
    if let (Some(x), false) = (xlib(), p.is_null()) {
        // SAFETY: `p` came from Xlib (caller).
        unsafe { (x.XFree)(p as *mut c_void) };
    }
}

/// The screen's visuals (copied), with their Visual pointers.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn screen_visuals(dpy: *mut Display, screen: c_int) -> Vec<(VisualDesc, usize)> {
    let mut t = template();
    t.screen = screen;
    // SAFETY: `dpy` is open (caller).
    let (p, n) = unsafe { visual_infos(dpy, VISUAL_SCREEN_MASK, t) };
    if p.is_null() {
        return Vec::new();
    }
    // SAFETY: XGetVisualInfo returned `n` elements at `p`.
    let all = unsafe { std::slice::from_raw_parts(p, n) };
    let v = all.iter().map(|v| (desc(v), v.visual as usize)).collect();
    // SAFETY: `p` came from XGetVisualInfo; `all` is not used after.
    unsafe { xfree(p) };
    v
}

/// The descriptions of the screen's visuals.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn screen_descs(dpy: *mut Display, screen: c_int) -> Vec<VisualDesc> {
    // SAFETY: `dpy` is open (caller).
    unsafe { screen_visuals(dpy, screen) }
        .iter()
        .map(|v| v.0)
        .collect()
}

/// The visual with id `visualid` on `dpy`, with its Visual pointer.
///
/// # Safety
/// `dpy` is an open display.
unsafe fn find_visual(dpy: *mut Display, visualid: u64) -> Option<(VisualDesc, usize)> {
    let mut t = template();
    t.visualid = visualid as _;
    // SAFETY: `dpy` is open (caller).
    let (p, n) = unsafe { visual_infos(dpy, VISUAL_ID_MASK, t) };
    if p.is_null() || n == 0 {
        // SAFETY: null or from XGetVisualInfo.
        unsafe { xfree(p) };
        return None;
    }
    // SAFETY: at least one element.
    let v = unsafe { *p };
    // SAFETY: from XGetVisualInfo; `v` is a copy.
    unsafe { xfree(p) };
    Some((desc(&v), v.visual as usize))
}

/// Whether `screen` is a screen of `dpy`.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn screen_ok(dpy: *mut Display, screen: c_int) -> bool {
    let Some(x) = xlib() else { return false };
    // SAFETY: `dpy` is open (caller).
    screen >= 0 && screen < unsafe { (x.XScreenCount)(dpy) }
}

/// The FBConfig with id `id` on `dpy`, with its visual's Visual pointer.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn config_by_id(dpy: *mut Display, id: c_int) -> Option<(FbConfig, usize)> {
    // SAFETY: `dpy` is open (caller).
    let (v, visual) = unsafe { find_visual(dpy, FbConfig::visual_of(id)) }?;
    Some((FbConfig::decode(v, id)?, visual))
}

/// The config a visual stands for: the one glXChooseVisual / glXGetVisualFromFBConfig last
/// returned it for, else the visual's default (`FbConfig::default_for`).
fn associated() -> MutexGuard<'static, HashMap<u64, c_int>> {
    static MAP: OnceLock<Mutex<HashMap<u64, c_int>>> = OnceLock::new();
    MAP.get_or_init(|| Mutex::new(HashMap::new()))
        .lock()
        .unwrap_or_else(|e| e.into_inner())
}

/// The config visual `v` stands for (None: softgl does not render to it).
pub fn visual_config(v: &VisualDesc) -> Option<FbConfig> {
    if !usable(v) {
        return None;
    }
    let id = associated().get(&v.visualid).copied();
    Some(
        id.and_then(|id| FbConfig::decode(*v, id))
            .unwrap_or_else(|| FbConfig::default_for(*v)),
    )
}

/// An XFree-able XVisualInfo for the visual of `c` (null when the display has none); the
/// visual stands for `c` from then on.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn visual_info_of(dpy: *mut Display, c: &FbConfig) -> *mut XVisualInfo {
    let mut t = template();
    t.visualid = c.visual.visualid as _;
    t.screen = c.visual.screen;
    // SAFETY: `dpy` is open (caller).
    let (p, _) = unsafe { visual_infos(dpy, VISUAL_ID_MASK | VISUAL_SCREEN_MASK, t) };
    if !p.is_null() {
        associated().insert(c.visual.visualid, c.id());
    }
    p
}
