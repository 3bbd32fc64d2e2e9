//! The exported glX* entry points (GLX 1.4 chapter 3), with the C signatures of
//! `/usr/include/GL/glx.h`. Owner: glx helper.
//!
//! Each entry point contains panics (`contain`), checks its display for NULL, and looks every
//! handle up before using it: GLXContexts are `current`'s registry ids, GLXFBConfigs are
//! FBConfig ids (see `config`), drawables are XIDs looked up in the drawable table. None of
//! them is ever dereferenced, so a bad handle cannot crash.
//!
//! Errors: a failing call returns what the spec says (NULL / False / None, or the GLX_BAD_*
//! code of glXGetConfig, glXGetFBConfigAttrib and glXQueryContext) and changes nothing, and
//! the X error the spec names is reported to the application's error handler (`error`).
//! A NULL display gives the failing return value only (there is nothing to report to).
#![allow(non_snake_case)]

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_uint, c_ulong, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;
use std::sync::{Mutex, OnceLock};

use x11_dl::xlib::{Display, XVisualInfo, XID};

use super::config::*;
use super::context::{self, CopyError, MakeCurrentError};
use super::drawable::{self, DrawableError};
use super::error::{report, request, GlxError};
use super::xfont::{self, FontError};
pub use super::xlib::xlib;
use crate::current::with_current;
use crate::generated::proc_table::Proc;

pub type Bool = c_int;
pub type GLXContext = *mut c_void;
pub type GLXFBConfig = *mut c_void;
pub type GLXDrawable = XID;

const TRUE: Bool = 1;
const FALSE: Bool = 0;
const SUCCESS: c_int = 0;
/// GLXBadFBConfig (glxproto.h), what Mesa's glXGetFBConfigAttrib returns for a bad config.
const GLX_BAD_FBCONFIG: c_int = 9;

const VISUAL_ID_MASK: i64 = 0x1;
const VISUAL_SCREEN_MASK: i64 = 0x2;

const VENDOR: &CStr = c"softgl";
const VERSION: &CStr = c"1.4";
const EXTENSIONS: &CStr = c"GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address GLX_EXT_visual_info GLX_SGI_make_current_read ";

/// Runs `f` with panics contained (a panic must not unwind into C).
fn contain<R>(default: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(default)
}

/// Writes `v` through `p` when it is not null.
///
/// # Safety
/// `p` is null or writable.
unsafe fn out<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: non-null and writable (caller).
        unsafe { p.write_unaligned(v) };
    }
}

/// A None-terminated attribute list, at most `limit` ints (a list without its None is not
/// read past that).
///
/// # Safety
/// `list` is null or None-terminated.
unsafe fn read_list(list: *const c_int) -> Vec<c_int> {
    let mut v = Vec::new();
    if list.is_null() {
        return v;
    }
    for i in 0..4096 {
        // SAFETY: None-terminated (caller); we stop at the None.
        let a = unsafe { list.add(i).read_unaligned() };
        if a == 0 {
            break;
        }
        v.push(a);
    }
    v
}

/// A (name, value) attribute list ending with None.
///
/// # Safety
/// `list` is null or a None-terminated list of pairs.
unsafe fn read_pairs(list: *const c_int) -> Vec<(c_int, c_int)> {
    let mut v = Vec::new();
    if list.is_null() {
        return v;
    }
    for i in 0..2048 {
        // SAFETY: pairs ending with None (caller).
        let a = unsafe { list.add(2 * i).read_unaligned() };
        if a == 0 {
            break;
        }
        // SAFETY: a value follows every name (caller).
        let b = unsafe { list.add(2 * i + 1).read_unaligned() };
        v.push((a, b));
    }
    v
}

fn desc(v: &XVisualInfo) -> VisualDesc {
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
fn visual_infos(dpy: *mut Display, mask: i64, template: XVisualInfo) -> (*mut XVisualInfo, usize) {
    let Some(x) = xlib() else {
        return (null_mut(), 0);
    };
    let mut template = template;
    let mut n: c_int = 0;
    // SAFETY: `dpy` is the caller's display (non-null, checked by every entry point);
    // the template and count are locals.
    let p = unsafe { (x.XGetVisualInfo)(dpy, mask, &mut template, &mut n) };
    if p.is_null() {
        (null_mut(), 0)
    } else {
        (p, n.max(0) as usize)
    }
}

fn template() -> XVisualInfo {
    // SAFETY: XVisualInfo is plain C data (a null pointer and integers).
    unsafe { std::mem::zeroed() }
}

fn xfree<T>(p: *mut T) {
    if let (Some(x), false) = (xlib(), p.is_null()) {
        // SAFETY: `p` came from Xlib (XGetVisualInfo).
        unsafe { (x.XFree)(p as *mut c_void) };
    }
}

/// The screen's visuals (copied), with their Visual pointers.
fn screen_visuals(dpy: *mut Display, screen: c_int) -> Vec<(VisualDesc, usize)> {
    let mut t = template();
    t.screen = screen;
    let (p, n) = visual_infos(dpy, VISUAL_SCREEN_MASK, t);
    if p.is_null() {
        return Vec::new();
    }
    // SAFETY: XGetVisualInfo returned `n` elements at `p`.
    let all = unsafe { std::slice::from_raw_parts(p, n) };
    let v = all.iter().map(|v| (desc(v), v.visual as usize)).collect();
    xfree(p);
    v
}

/// The visual with id `visualid` on `dpy`, with its Visual pointer.
fn find_visual(dpy: *mut Display, visualid: u64) -> Option<(VisualDesc, usize)> {
    let mut t = template();
    t.visualid = visualid as _;
    let (p, n) = visual_infos(dpy, VISUAL_ID_MASK, t);
    if p.is_null() || n == 0 {
        xfree(p);
        return None;
    }
    // SAFETY: at least one element.
    let v = unsafe { *p };
    xfree(p);
    Some((desc(&v), v.visual as usize))
}

fn screen_ok(dpy: *mut Display, screen: c_int) -> bool {
    let Some(x) = xlib() else { return false };
    // SAFETY: non-null display (caller).
    screen >= 0 && screen < unsafe { (x.XScreenCount)(dpy) }
}

/// The FBConfig a handle names on `dpy`.
fn config_of(dpy: *mut Display, handle: GLXFBConfig) -> Option<(FbConfig, usize)> {
    let id = c_int::try_from(handle as usize).ok()?;
    let (v, visual) = find_visual(dpy, FbConfig::visual_of(id))?;
    Some((FbConfig::decode(v, id)?, visual))
}

/// The config a visual stands for: the one glXChooseVisual / glXGetVisualFromFBConfig last
/// returned it for, else the visual's default (`FbConfig::default_for`).
fn associated() -> std::sync::MutexGuard<'static, HashMap<u64, c_int>> {
    static MAP: OnceLock<Mutex<HashMap<u64, c_int>>> = OnceLock::new();
    MAP.get_or_init(|| Mutex::new(HashMap::new()))
        .lock()
        .unwrap_or_else(|e| e.into_inner())
}

fn visual_config(v: &VisualDesc) -> Option<FbConfig> {
    if !usable(v) {
        return None;
    }
    let id = associated().get(&v.visualid).copied();
    Some(
        id.and_then(|id| FbConfig::decode(*v, id))
            .unwrap_or_else(|| FbConfig::default_for(*v)),
    )
}

/// An XFree-able XVisualInfo for one visual.
fn visual_info_of(dpy: *mut Display, c: &FbConfig) -> *mut XVisualInfo {
    let mut t = template();
    t.visualid = c.visual.visualid as _;
    t.screen = c.visual.screen;
    let (p, _) = visual_infos(dpy, VISUAL_ID_MASK | VISUAL_SCREEN_MASK, t);
    if !p.is_null() {
        associated().insert(c.visual.visualid, c.id());
    }
    p
}

/// An XFree-able array of config handles.
fn config_array(configs: &[FbConfig], n: *mut c_int) -> *mut GLXFBConfig {
    if configs.is_empty() {
        // SAFETY: `n` is null or writable (caller's contract).
        unsafe { out(n, 0) };
        return null_mut();
    }
    // SAFETY: plain allocation; XFree frees with free().
    let p = unsafe { libc::malloc(configs.len() * std::mem::size_of::<GLXFBConfig>()) }
        as *mut GLXFBConfig;
    if p.is_null() {
        return null_mut();
    }
    for (i, c) in configs.iter().enumerate() {
        // SAFETY: `p` holds configs.len() pointers.
        unsafe { p.add(i).write(c.id() as usize as GLXFBConfig) };
    }
    // SAFETY: as above.
    unsafe { out(n, configs.len() as c_int) };
    p
}

fn ctx_id(ctx: GLXContext) -> usize {
    ctx as usize
}

// ---- Versions and strings (sections 3.3.1, 3.3.2) ----

#[no_mangle]
pub unsafe extern "C" fn glXQueryExtension(
    dpy: *mut Display,
    error_base: *mut c_int,
    event_base: *mut c_int,
) -> Bool {
    contain(FALSE, || {
        let Some(x) = xlib() else { return FALSE };
        if dpy.is_null() {
            return FALSE;
        }
        let (mut op, mut ev, mut err) = (0, 0, 0);
        // SAFETY: open display, NUL-terminated name, local out-parameters.
        unsafe { (x.XQueryExtension)(dpy, c"GLX".as_ptr(), &mut op, &mut ev, &mut err) };
        // SAFETY: null or writable (caller).
        unsafe {
            out(error_base, err);
            out(event_base, ev);
        }
        TRUE
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryVersion(
    dpy: *mut Display,
    major: *mut c_int,
    minor: *mut c_int,
) -> Bool {
    if dpy.is_null() {
        return FALSE;
    }
    // SAFETY: null or writable (caller).
    unsafe {
        out(major, 1);
        out(minor, 4);
    }
    TRUE
}

#[no_mangle]
pub extern "C" fn glXQueryExtensionsString(dpy: *mut Display, screen: c_int) -> *const c_char {
    contain(std::ptr::null(), || {
        if dpy.is_null() || !screen_ok(dpy, screen) {
            return std::ptr::null();
        }
        EXTENSIONS.as_ptr()
    })
}

fn string(name: c_int) -> *const c_char {
    match name {
        GLX_VENDOR => VENDOR.as_ptr(),
        GLX_VERSION => VERSION.as_ptr(),
        GLX_EXTENSIONS => EXTENSIONS.as_ptr(),
        _ => std::ptr::null(),
    }
}

#[no_mangle]
pub extern "C" fn glXQueryServerString(
    dpy: *mut Display,
    screen: c_int,
    name: c_int,
) -> *const c_char {
    contain(std::ptr::null(), || {
        if dpy.is_null() || !screen_ok(dpy, screen) {
            return std::ptr::null();
        }
        string(name)
    })
}

#[no_mangle]
pub extern "C" fn glXGetClientString(dpy: *mut Display, name: c_int) -> *const c_char {
    if dpy.is_null() {
        return std::ptr::null();
    }
    string(name)
}

// ---- FBConfigs and visuals (sections 3.3.3, 3.4) ----

#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigs(
    dpy: *mut Display,
    screen: c_int,
    n: *mut c_int,
) -> *mut GLXFBConfig {
    contain(null_mut(), || {
        if dpy.is_null() || !screen_ok(dpy, screen) {
            // SAFETY: null or writable (caller).
            unsafe { out(n, 0) };
            return null_mut();
        }
        let visuals: Vec<VisualDesc> = screen_visuals(dpy, screen).iter().map(|v| v.0).collect();
        config_array(&all_configs(&visuals), n)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXChooseFBConfig(
    dpy: *mut Display,
    screen: c_int,
    attribs: *const c_int,
    n: *mut c_int,
) -> *mut GLXFBConfig {
    contain(null_mut(), || {
        // SAFETY: None-terminated pairs (caller).
        let pairs = unsafe { read_pairs(attribs) };
        let request = Request::from_pairs(&pairs);
        if dpy.is_null() || !screen_ok(dpy, screen) || request.is_none() {
            // SAFETY: null or writable (caller).
            unsafe { out(n, 0) };
            return null_mut();
        }
        let visuals: Vec<VisualDesc> = screen_visuals(dpy, screen).iter().map(|v| v.0).collect();
        let chosen = request.expect("checked").choose(&all_configs(&visuals));
        config_array(&chosen, n)
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetFBConfigAttrib(
    dpy: *mut Display,
    config: GLXFBConfig,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    contain(GLX_BAD_FBCONFIG, || {
        if dpy.is_null() {
            return GLX_NO_EXTENSION;
        }
        let Some((c, _)) = config_of(dpy, config) else {
            return GLX_BAD_FBCONFIG;
        };
        match c.attrib(attribute).filter(|_| attribute != GLX_SCREEN) {
            Some(v) => {
                // SAFETY: null or writable (caller).
                unsafe { out(value, v) };
                SUCCESS
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    })
}

#[no_mangle]
pub extern "C" fn glXGetVisualFromFBConfig(
    dpy: *mut Display,
    config: GLXFBConfig,
) -> *mut XVisualInfo {
    contain(null_mut(), || {
        if dpy.is_null() {
            return null_mut();
        }
        match config_of(dpy, config) {
            Some((c, _)) => visual_info_of(dpy, &c),
            None => null_mut(),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXChooseVisual(
    dpy: *mut Display,
    screen: c_int,
    attribs: *mut c_int,
) -> *mut XVisualInfo {
    contain(null_mut(), || {
        if dpy.is_null() || !screen_ok(dpy, screen) {
            return null_mut();
        }
        // SAFETY: None-terminated (caller).
        let list = unsafe { read_list(attribs) };
        let Some(request) = Request::from_visual_list(&list) else {
            return null_mut();
        };
        let visuals: Vec<VisualDesc> = screen_visuals(dpy, screen).iter().map(|v| v.0).collect();
        match request.choose(&all_configs(&visuals)).first() {
            Some(c) => visual_info_of(dpy, c),
            None => null_mut(),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetConfig(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    contain(GLX_BAD_VISUAL, || {
        if dpy.is_null() {
            return GLX_NO_EXTENSION;
        }
        if vis.is_null() {
            return GLX_BAD_VISUAL;
        }
        // SAFETY: a valid XVisualInfo (caller's contract).
        let v = desc(unsafe { &*vis });
        let Some(c) = visual_config(&v) else {
            if attribute == GLX_USE_GL {
                // SAFETY: null or writable (caller).
                unsafe { out(value, 0) };
                return SUCCESS;
            }
            return GLX_BAD_VISUAL;
        };
        match c.visual_attrib(attribute) {
            Some(x) => {
                // SAFETY: null or writable (caller).
                unsafe { out(value, x) };
                SUCCESS
            }
            None => GLX_BAD_ATTRIBUTE,
        }
    })
}

// ---- Contexts (sections 3.3.7, 3.4) ----

/// Creates a context for `c` (None: a bad config, reported as `bad_config`) for request
/// `minor`.
fn create_context(
    dpy: *mut Display,
    c: Option<(FbConfig, usize)>,
    bad_config: GlxError,
    render_type: c_int,
    share: GLXContext,
    minor: u8,
) -> GLXContext {
    if dpy.is_null() {
        return null_mut();
    }
    let Some((config, visual)) = c else {
        report(dpy, bad_config, 0, minor);
        return null_mut();
    };
    if render_type != GLX_RGBA_TYPE {
        // Colour-index contexts do not exist in softgl (no config has GLX_COLOR_INDEX_BIT).
        let e = if render_type == GLX_COLOR_INDEX_TYPE {
            GlxError::BadMatch
        } else {
            GlxError::BadValue
        };
        report(dpy, e, render_type as XID, minor);
        return null_mut();
    }
    match context::create(dpy as usize, config, visual, render_type, ctx_id(share)) {
        Some(id) => id as GLXContext,
        None => {
            report(dpy, GlxError::GlxBadContext, share as XID, minor);
            null_mut()
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateContext(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    share: GLXContext,
    _direct: Bool,
) -> GLXContext {
    contain(null_mut(), || {
        if dpy.is_null() || vis.is_null() {
            return null_mut();
        }
        // SAFETY: a valid XVisualInfo (caller's contract).
        let info = unsafe { *vis };
        let c = visual_config(&desc(&info)).map(|c| (c, info.visual as usize));
        create_context(
            dpy,
            c,
            GlxError::BadValue,
            GLX_RGBA_TYPE,
            share,
            request::CREATE_CONTEXT,
        )
    })
}

#[no_mangle]
pub extern "C" fn glXCreateNewContext(
    dpy: *mut Display,
    config: GLXFBConfig,
    render_type: c_int,
    share: GLXContext,
    _direct: Bool,
) -> GLXContext {
    contain(null_mut(), || {
        if dpy.is_null() {
            return null_mut();
        }
        create_context(
            dpy,
            config_of(dpy, config),
            GlxError::GlxBadFbConfig,
            render_type,
            share,
            request::CREATE_NEW_CONTEXT,
        )
    })
}

/// GLX_ARB_create_context(_profile) attributes.
const GLX_CONTEXT_MAJOR_VERSION_ARB: c_int = 0x2091;
const GLX_CONTEXT_MINOR_VERSION_ARB: c_int = 0x2092;
const GLX_CONTEXT_FLAGS_ARB: c_int = 0x2094;
const GLX_CONTEXT_PROFILE_MASK_ARB: c_int = 0x9126;
const GLX_CONTEXT_DEBUG_BIT_ARB: c_int = 1;
const GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB: c_int = 2;
const GLX_CONTEXT_CORE_PROFILE_BIT_ARB: c_int = 1;
const GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB: c_int = 2;

/// Why GLX_ARB_create_context refuses an attribute list (the errors its spec names).
#[derive(Debug, PartialEq, Eq)]
pub enum AttribsError {
    BadValue,
    BadMatch,
    BadProfile,
}

/// Checks a glXCreateContextAttribsARB list; Ok(render type). softgl creates OpenGL 1.0 to
/// 1.5 contexts: later versions are BadMatch ("the requested version cannot be supported"),
/// forward-compatible contexts below 3.0 BadMatch, a profile mask other than one of the two
/// profile bits GLXBadProfileARB (the mask is otherwise ignored below 3.2), unknown
/// attributes or flag bits BadValue.
pub fn check_attribs(pairs: &[(c_int, c_int)]) -> Result<c_int, AttribsError> {
    let (mut major, mut minor, mut flags, mut profile) =
        (1, 0, 0, GLX_CONTEXT_CORE_PROFILE_BIT_ARB);
    let mut render_type = GLX_RGBA_TYPE;
    for &(a, v) in pairs {
        match a {
            GLX_CONTEXT_MAJOR_VERSION_ARB => major = v,
            GLX_CONTEXT_MINOR_VERSION_ARB => minor = v,
            GLX_CONTEXT_FLAGS_ARB => flags = v,
            GLX_CONTEXT_PROFILE_MASK_ARB => profile = v,
            GLX_RENDER_TYPE => render_type = v,
            _ => return Err(AttribsError::BadValue),
        }
    }
    let valid_flags = GLX_CONTEXT_DEBUG_BIT_ARB | GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB;
    if flags & !valid_flags != 0 || render_type != GLX_RGBA_TYPE {
        return Err(AttribsError::BadValue);
    }
    if profile != GLX_CONTEXT_CORE_PROFILE_BIT_ARB
        && profile != GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB
    {
        return Err(AttribsError::BadProfile);
    }
    if major < 1
        || minor < 0
        || (major, minor) > (1, 5)
        || flags & GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB != 0
    {
        return Err(AttribsError::BadMatch);
    }
    Ok(render_type)
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateContextAttribsARB(
    dpy: *mut Display,
    config: GLXFBConfig,
    share: GLXContext,
    _direct: Bool,
    attribs: *const c_int,
) -> GLXContext {
    contain(null_mut(), || {
        if dpy.is_null() {
            return null_mut();
        }
        // SAFETY: None-terminated pairs (caller).
        let pairs = unsafe { read_pairs(attribs) };
        let minor = request::CREATE_CONTEXT_ATTRIBS_ARB;
        match check_attribs(&pairs) {
            Ok(rt) => create_context(
                dpy,
                config_of(dpy, config),
                GlxError::GlxBadFbConfig,
                rt,
                share,
                minor,
            ),
            Err(e) => {
                let e = match e {
                    AttribsError::BadValue => GlxError::BadValue,
                    AttribsError::BadMatch => GlxError::BadMatch,
                    AttribsError::BadProfile => GlxError::GlxBadProfileArb,
                };
                report(dpy, e, 0, minor);
                null_mut()
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glXDestroyContext(dpy: *mut Display, ctx: GLXContext) {
    contain((), || {
        if !dpy.is_null() && !context::destroy(ctx_id(ctx)) {
            report(
                dpy,
                GlxError::GlxBadContext,
                ctx as XID,
                request::DESTROY_CONTEXT,
            );
        }
    })
}

fn make_current(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
    minor: u8,
) -> Bool {
    contain(FALSE, || {
        if dpy.is_null() {
            return FALSE;
        }
        match context::make_current(dpy as usize, draw, read, ctx_id(ctx)) {
            Ok(()) => TRUE,
            Err(e) => {
                let (e, resource) = match e {
                    MakeCurrentError::BadContext => (GlxError::GlxBadContext, ctx as XID),
                    MakeCurrentError::BadDrawable(d) => (GlxError::GlxBadDrawable, d),
                    MakeCurrentError::BadMatch => (GlxError::BadMatch, draw),
                    MakeCurrentError::BadAccess => (GlxError::BadAccess, ctx as XID),
                    MakeCurrentError::ThreadEnding => return FALSE,
                };
                report(dpy, e, resource, minor);
                FALSE
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glXMakeCurrent(
    dpy: *mut Display,
    drawable: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    make_current(dpy, drawable, drawable, ctx, request::MAKE_CURRENT)
}

#[no_mangle]
pub extern "C" fn glXMakeContextCurrent(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    make_current(dpy, draw, read, ctx, request::MAKE_CONTEXT_CURRENT)
}

/// GLX_SGI_make_current_read.
#[no_mangle]
pub extern "C" fn glXMakeCurrentReadSGI(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
) -> Bool {
    make_current(dpy, draw, read, ctx, request::MAKE_CONTEXT_CURRENT)
}

#[no_mangle]
pub extern "C" fn glXGetCurrentContext() -> GLXContext {
    contain(null_mut(), || {
        context::current_glx().map_or(null_mut(), |id| id as GLXContext)
    })
}

/// A field of the current context's binding (0 without a current GLX context).
fn binding_field(f: fn(&context::GlxBinding) -> usize) -> usize {
    if context::current_glx().is_none() {
        return 0;
    }
    contain(0, || with_current(0, |c| c.glx.as_ref().map_or(0, f)))
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDrawable() -> GLXDrawable {
    binding_field(|b| b.draw_id as usize) as GLXDrawable
}

#[no_mangle]
pub extern "C" fn glXGetCurrentReadDrawable() -> GLXDrawable {
    binding_field(|b| b.read_id as usize) as GLXDrawable
}

/// GLX_SGI_make_current_read.
#[no_mangle]
pub extern "C" fn glXGetCurrentReadDrawableSGI() -> GLXDrawable {
    glXGetCurrentReadDrawable()
}

#[no_mangle]
pub extern "C" fn glXGetCurrentDisplay() -> *mut Display {
    binding_field(|b| b.dpy) as *mut Display
}

#[no_mangle]
pub extern "C" fn glXIsDirect(dpy: *mut Display, ctx: GLXContext) -> Bool {
    contain(FALSE, || {
        if dpy.is_null() {
            return FALSE;
        }
        if context::info(ctx_id(ctx)).is_none() {
            report(dpy, GlxError::GlxBadContext, ctx as XID, request::IS_DIRECT);
            return FALSE;
        }
        TRUE
    })
}

/// glXCopyContext (section 3.3.7), see `context::copy`.
#[no_mangle]
pub extern "C" fn glXCopyContext(
    dpy: *mut Display,
    src: GLXContext,
    dst: GLXContext,
    mask: c_ulong,
) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        let minor = request::COPY_CONTEXT;
        match context::copy(ctx_id(src), ctx_id(dst), mask as u32) {
            Ok(()) => {}
            Err(CopyError::BadContext(id)) => {
                report(dpy, GlxError::GlxBadContext, id as XID, minor)
            }
            Err(CopyError::BadAccess) => report(dpy, GlxError::BadAccess, dst as XID, minor),
            Err(CopyError::BadMatch) => report(dpy, GlxError::BadMatch, dst as XID, minor),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryContext(
    dpy: *mut Display,
    ctx: GLXContext,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    contain(GLX_BAD_CONTEXT, || {
        if dpy.is_null() {
            return GLX_NO_EXTENSION;
        }
        let Some(i) = context::info(ctx_id(ctx)) else {
            return GLX_BAD_CONTEXT;
        };
        let v = match attribute {
            GLX_FBCONFIG_ID => i.config.id(),
            GLX_RENDER_TYPE => i.render_type,
            GLX_SCREEN => i.config.visual.screen,
            _ => return GLX_BAD_ATTRIBUTE,
        };
        // SAFETY: null or writable (caller).
        unsafe { out(value, v) };
        SUCCESS
    })
}

// ---- Drawables (sections 3.3.4-3.3.6, 3.3.10) ----

/// The drawable format of a config handle, reporting GLXBadFBConfig for a bad one.
fn format_of(dpy: *mut Display, config: GLXFBConfig, minor: u8) -> Option<drawable::SurfaceFormat> {
    match config_of(dpy, config) {
        Some((c, visual)) => Some(context::surface_format(&c, visual)),
        None => {
            report(dpy, GlxError::GlxBadFbConfig, config as XID, minor);
            None
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn glXCreateWindow(
    dpy: *mut Display,
    config: GLXFBConfig,
    win: c_ulong,
    _attribs: *const c_int,
) -> GLXDrawable {
    contain(0, || {
        if dpy.is_null() {
            return 0;
        }
        let minor = request::CREATE_WINDOW;
        let Some(format) = format_of(dpy, config, minor) else {
            return 0;
        };
        // SAFETY: the application's open display.
        match unsafe { drawable::create_window(dpy, win, format) } {
            Ok(id) => id,
            Err(e) => {
                drawable_error(dpy, e, win, minor);
                0
            }
        }
    })
}

/// glXDestroyWindow, glXDestroyPixmap, glXDestroyGLXPixmap, glXDestroyPbuffer.
fn destroy_drawable(dpy: *mut Display, d: GLXDrawable, error: GlxError, minor: u8) {
    contain((), || {
        // SAFETY: the application's open display.
        if !dpy.is_null() && !unsafe { drawable::destroy(dpy, d) } {
            report(dpy, error, d, minor);
        }
    })
}

/// glXDestroyWindow (section 3.3.4). A GLXWindow whose X window was destroyed first is gone
/// as well (a server-side GLX frees it with the window): it is forgotten, and the call is
/// GLXBadWindow, as for any id that is not a GLXWindow (piglit glx-window-life).
///
/// # Safety
/// `dpy` is null or an open display.
#[no_mangle]
pub unsafe extern "C" fn glXDestroyWindow(dpy: *mut Display, win: GLXDrawable) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        // SAFETY: the application's open display.
        let (gone, destroyed) = unsafe {
            (
                drawable::x_window_gone(dpy, win),
                drawable::destroy(dpy, win),
            )
        };
        if gone || !destroyed {
            report(dpy, GlxError::GlxBadWindow, win, request::DESTROY_WINDOW);
        }
    })
}

/// glXSwapBuffers (section 3.3.10): on the current context's draw drawable an implicit
/// glFlush first; any other drawable of the display is swapped as it is.
#[no_mangle]
pub extern "C" fn glXSwapBuffers(dpy: *mut Display, d: GLXDrawable) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        let current = binding_field(|b| b.draw_id as usize) as GLXDrawable;
        if current == d && d != 0 {
            with_current((), |c| c.glx_swap());
        } else if let Some(s) = drawable::lookup(dpy, d) {
            let _ = s.swap_buffers();
        } else {
            report(dpy, GlxError::GlxBadDrawable, d, request::SWAP_BUFFERS);
        }
    })
}

/// glXWaitGL: GL rendering completes (and front-buffer rendering is shown) before later X
/// rendering.
#[no_mangle]
pub extern "C" fn glXWaitGL() {
    contain((), || {
        with_current((), |c| {
            c.gl.finish();
            c.glx_flush();
        })
    })
}

/// glXWaitX: X rendering requested so far completes before later GL rendering.
#[no_mangle]
pub extern "C" fn glXWaitX() {
    contain((), || {
        let dpy = binding_field(|b| b.dpy) as *mut Display;
        if let (Some(x), false) = (xlib(), dpy.is_null()) {
            // SAFETY: the display the current context was made current on.
            unsafe { (x.XSync)(dpy, 0) };
        }
    })
}

/// The X error of a failed drawable creation.
fn drawable_error(dpy: *mut Display, e: DrawableError, resource: XID, minor: u8) {
    let e = match e {
        DrawableError::NoDisplay => return,
        DrawableError::BadWindow => GlxError::BadWindow,
        DrawableError::BadPixmap => GlxError::BadPixmap,
        DrawableError::BadMatch => GlxError::BadMatch,
        DrawableError::BadAlloc => GlxError::BadAlloc,
    };
    report(dpy, e, resource, minor);
}

fn create_pixmap(
    dpy: *mut Display,
    format: drawable::SurfaceFormat,
    pixmap: XID,
    minor: u8,
) -> GLXDrawable {
    // SAFETY: the application's open display.
    match unsafe { drawable::create_pixmap(dpy, pixmap, format) } {
        Ok(id) => id,
        Err(e) => {
            drawable_error(dpy, e, pixmap, minor);
            0
        }
    }
}

/// glXCreatePixmap (section 3.3.5). No attributes are defined, so `attribs` is not read.
#[no_mangle]
pub unsafe extern "C" fn glXCreatePixmap(
    dpy: *mut Display,
    config: GLXFBConfig,
    pixmap: c_ulong,
    _attribs: *const c_int,
) -> GLXDrawable {
    contain(0, || {
        if dpy.is_null() {
            return 0;
        }
        let minor = request::CREATE_PIXMAP;
        match format_of(dpy, config, minor) {
            Some(format) => create_pixmap(dpy, format, pixmap, minor),
            None => 0,
        }
    })
}

/// glXCreateGLXPixmap (section 3.4.2): glXCreatePixmap with the visual's config.
#[no_mangle]
pub unsafe extern "C" fn glXCreateGLXPixmap(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    pixmap: c_ulong,
) -> GLXDrawable {
    contain(0, || {
        if dpy.is_null() {
            return 0;
        }
        let minor = request::CREATE_GLX_PIXMAP;
        // SAFETY: null or a valid XVisualInfo (caller's contract).
        let Some(info) = (unsafe { vis.as_ref() }) else {
            report(dpy, GlxError::BadValue, 0, minor);
            return 0;
        };
        let Some(c) = visual_config(&desc(info)) else {
            report(dpy, GlxError::BadValue, info.visualid, minor);
            return 0;
        };
        let format = context::surface_format(&c, info.visual as usize);
        create_pixmap(dpy, format, pixmap, minor)
    })
}

#[no_mangle]
pub extern "C" fn glXDestroyPixmap(dpy: *mut Display, pixmap: GLXDrawable) {
    destroy_drawable(dpy, pixmap, GlxError::GlxBadPixmap, request::DESTROY_PIXMAP);
}

#[no_mangle]
pub extern "C" fn glXDestroyGLXPixmap(dpy: *mut Display, pixmap: GLXDrawable) {
    destroy_drawable(
        dpy,
        pixmap,
        GlxError::GlxBadPixmap,
        request::DESTROY_GLX_PIXMAP,
    );
}

/// glXCreatePbuffer (section 3.3.5): GLX_PBUFFER_WIDTH / HEIGHT (default 0),
/// GLX_PRESERVED_CONTENTS (default True), GLX_LARGEST_PBUFFER (default False); any other
/// attribute is BadValue.
#[no_mangle]
pub unsafe extern "C" fn glXCreatePbuffer(
    dpy: *mut Display,
    config: GLXFBConfig,
    attribs: *const c_int,
) -> GLXDrawable {
    contain(0, || {
        if dpy.is_null() {
            return 0;
        }
        let minor = request::CREATE_PBUFFER;
        let Some(format) = format_of(dpy, config, minor) else {
            return 0;
        };
        let (mut w, mut h, mut preserved, mut largest) = (0, 0, true, false);
        // SAFETY: None-terminated pairs (caller).
        for (a, v) in unsafe { read_pairs(attribs) } {
            match a {
                GLX_PBUFFER_WIDTH => w = v.max(0) as u32,
                GLX_PBUFFER_HEIGHT => h = v.max(0) as u32,
                GLX_PRESERVED_CONTENTS => preserved = v != 0,
                GLX_LARGEST_PBUFFER => largest = v != 0,
                _ => {
                    report(dpy, GlxError::BadValue, a as XID, minor);
                    return 0;
                }
            }
        }
        // SAFETY: the application's open display.
        match unsafe { drawable::create_pbuffer(dpy, format, w, h, preserved, largest) } {
            Ok(id) => id,
            Err(e) => {
                drawable_error(dpy, e, 0, minor);
                0
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glXDestroyPbuffer(dpy: *mut Display, pbuf: GLXDrawable) {
    destroy_drawable(dpy, pbuf, GlxError::GlxBadPbuffer, request::DESTROY_PBUFFER);
}

/// glXQueryDrawable (section 3.3.6): an attribute of table 3.5 of any GLX drawable (or of a
/// window made current with glXMakeCurrent). `value` is left alone for other attributes.
#[no_mangle]
pub unsafe extern "C" fn glXQueryDrawable(
    dpy: *mut Display,
    d: GLXDrawable,
    attribute: c_int,
    value: *mut c_uint,
) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        let Some(s) = drawable::lookup(dpy, d) else {
            report(
                dpy,
                GlxError::GlxBadDrawable,
                d,
                request::GET_DRAWABLE_ATTRIBUTES,
            );
            return;
        };
        if let Some(v) = s.query(attribute as u32) {
            // SAFETY: null or writable (caller).
            unsafe { out(value, v) };
        }
    })
}

/// glXSelectEvent (section 3.3.8): only GLX_PBUFFER_CLOBBER_MASK exists; softgl's pbuffers
/// are never clobbered, so no event is ever sent, but the mask is kept for
/// glXGetSelectedEvent.
#[no_mangle]
pub extern "C" fn glXSelectEvent(dpy: *mut Display, d: GLXDrawable, mask: c_ulong) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        match drawable::lookup(dpy, d) {
            Some(s) => s.select_event(mask as u32),
            None => report(
                dpy,
                GlxError::GlxBadDrawable,
                d,
                request::CHANGE_DRAWABLE_ATTRIBUTES,
            ),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXGetSelectedEvent(
    dpy: *mut Display,
    d: GLXDrawable,
    mask: *mut c_ulong,
) {
    contain((), || {
        if dpy.is_null() {
            return;
        }
        match drawable::lookup(dpy, d) {
            // SAFETY: null or writable (caller).
            Some(s) => unsafe { out(mask, s.selected_event() as c_ulong) },
            None => report(
                dpy,
                GlxError::GlxBadDrawable,
                d,
                request::GET_DRAWABLE_ATTRIBUTES,
            ),
        }
    })
}

/// glXUseXFont (section 3.3.11) on the current context, with the font of its display.
#[no_mangle]
pub extern "C" fn glXUseXFont(font: c_ulong, first: c_int, count: c_int, list_base: c_int) {
    contain((), || {
        let dpy = binding_field(|b| b.dpy) as *mut Display;
        if dpy.is_null() {
            return; // no current GLX context: nothing to make lists in
        }
        // SAFETY: the display the current context was made current on.
        let r = with_current(Ok(()), |c| unsafe {
            xfont::use_x_font(c, dpy, font, first, count, list_base)
        });
        match r {
            Ok(()) => {}
            Err(FontError::BadFont) => report(dpy, GlxError::BadFont, font, request::USE_X_FONT),
            Err(FontError::BadContextState) => {
                report(dpy, GlxError::GlxBadContextState, 0, request::USE_X_FONT)
            }
        }
    })
}

/// Every glX function but glXGetProcAddress[ARB] (which `procaddr` lists), for
/// glXGetProcAddress.
pub static GLX_PROCS: &[(&str, Proc)] = &[
    ("glXChooseFBConfig", Proc(glXChooseFBConfig as *const ())),
    ("glXChooseVisual", Proc(glXChooseVisual as *const ())),
    ("glXCopyContext", Proc(glXCopyContext as *const ())),
    ("glXCreateContext", Proc(glXCreateContext as *const ())),
    (
        "glXCreateContextAttribsARB",
        Proc(glXCreateContextAttribsARB as *const ()),
    ),
    ("glXCreateGLXPixmap", Proc(glXCreateGLXPixmap as *const ())),
    (
        "glXCreateNewContext",
        Proc(glXCreateNewContext as *const ()),
    ),
    ("glXCreatePixmap", Proc(glXCreatePixmap as *const ())),
    ("glXCreateWindow", Proc(glXCreateWindow as *const ())),
    ("glXDestroyContext", Proc(glXDestroyContext as *const ())),
    (
        "glXDestroyGLXPixmap",
        Proc(glXDestroyGLXPixmap as *const ()),
    ),
    ("glXDestroyPixmap", Proc(glXDestroyPixmap as *const ())),
    ("glXDestroyWindow", Proc(glXDestroyWindow as *const ())),
    ("glXGetClientString", Proc(glXGetClientString as *const ())),
    ("glXGetConfig", Proc(glXGetConfig as *const ())),
    (
        "glXGetCurrentContext",
        Proc(glXGetCurrentContext as *const ()),
    ),
    (
        "glXGetCurrentDisplay",
        Proc(glXGetCurrentDisplay as *const ()),
    ),
    (
        "glXGetCurrentDrawable",
        Proc(glXGetCurrentDrawable as *const ()),
    ),
    (
        "glXGetCurrentReadDrawable",
        Proc(glXGetCurrentReadDrawable as *const ()),
    ),
    (
        "glXGetCurrentReadDrawableSGI",
        Proc(glXGetCurrentReadDrawableSGI as *const ()),
    ),
    (
        "glXGetFBConfigAttrib",
        Proc(glXGetFBConfigAttrib as *const ()),
    ),
    ("glXGetFBConfigs", Proc(glXGetFBConfigs as *const ())),
    (
        "glXGetVisualFromFBConfig",
        Proc(glXGetVisualFromFBConfig as *const ()),
    ),
    ("glXIsDirect", Proc(glXIsDirect as *const ())),
    (
        "glXMakeContextCurrent",
        Proc(glXMakeContextCurrent as *const ()),
    ),
    ("glXMakeCurrent", Proc(glXMakeCurrent as *const ())),
    (
        "glXMakeCurrentReadSGI",
        Proc(glXMakeCurrentReadSGI as *const ()),
    ),
    ("glXQueryContext", Proc(glXQueryContext as *const ())),
    ("glXQueryDrawable", Proc(glXQueryDrawable as *const ())),
    ("glXQueryExtension", Proc(glXQueryExtension as *const ())),
    (
        "glXQueryExtensionsString",
        Proc(glXQueryExtensionsString as *const ()),
    ),
    (
        "glXQueryServerString",
        Proc(glXQueryServerString as *const ()),
    ),
    ("glXQueryVersion", Proc(glXQueryVersion as *const ())),
    ("glXSwapBuffers", Proc(glXSwapBuffers as *const ())),
    ("glXWaitGL", Proc(glXWaitGL as *const ())),
    ("glXUseXFont", Proc(glXUseXFont as *const ())),
    ("glXCreatePbuffer", Proc(glXCreatePbuffer as *const ())),
    ("glXDestroyPbuffer", Proc(glXDestroyPbuffer as *const ())),
    ("glXSelectEvent", Proc(glXSelectEvent as *const ())),
    (
        "glXGetSelectedEvent",
        Proc(glXGetSelectedEvent as *const ()),
    ),
    ("glXWaitX", Proc(glXWaitX as *const ())),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn create_context_attribs_accepts_only_compatible_1x() {
        let ok = |p: &[(c_int, c_int)]| check_attribs(p);
        assert_eq!(ok(&[]), Ok(GLX_RGBA_TYPE));
        assert_eq!(
            ok(&[
                (GLX_CONTEXT_MAJOR_VERSION_ARB, 1),
                (GLX_CONTEXT_MINOR_VERSION_ARB, 5),
                (
                    GLX_CONTEXT_PROFILE_MASK_ARB,
                    GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB
                ),
                (GLX_CONTEXT_FLAGS_ARB, GLX_CONTEXT_DEBUG_BIT_ARB),
            ]),
            Ok(GLX_RGBA_TYPE)
        );
        // Below 3.2 the profile mask is ignored, so a core bit with 1.x is fine.
        assert!(ok(&[(
            GLX_CONTEXT_PROFILE_MASK_ARB,
            GLX_CONTEXT_CORE_PROFILE_BIT_ARB
        )])
        .is_ok());
        let e = |p: &[(c_int, c_int)]| check_attribs(p).unwrap_err();
        assert_eq!(
            e(&[(GLX_CONTEXT_MAJOR_VERSION_ARB, 2)]),
            AttribsError::BadMatch
        );
        assert_eq!(
            e(&[(GLX_CONTEXT_MINOR_VERSION_ARB, 6)]),
            AttribsError::BadMatch
        );
        assert_eq!(
            e(&[(GLX_CONTEXT_MAJOR_VERSION_ARB, 0)]),
            AttribsError::BadMatch
        );
        assert_eq!(
            e(&[(
                GLX_CONTEXT_FLAGS_ARB,
                GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB
            )]),
            AttribsError::BadMatch
        );
        assert_eq!(
            e(&[(GLX_CONTEXT_PROFILE_MASK_ARB, 0)]),
            AttribsError::BadProfile
        );
        assert_eq!(
            e(&[(GLX_CONTEXT_PROFILE_MASK_ARB, 3)]),
            AttribsError::BadProfile
        );
        assert_eq!(e(&[(GLX_CONTEXT_FLAGS_ARB, 8)]), AttribsError::BadValue);
        assert_eq!(e(&[(0x7777, 1)]), AttribsError::BadValue);
        assert_eq!(
            e(&[(GLX_RENDER_TYPE, GLX_COLOR_INDEX_TYPE)]),
            AttribsError::BadValue
        );
    }

    #[test]
    fn null_display_and_bad_handles_fail_without_crashing() {
        let d = null_mut();
        let mut n = 7;
        let mut v = 7;
        // SAFETY: every pointer is null or a local.
        unsafe {
            assert_eq!(glXQueryExtension(d, null_mut(), null_mut()), FALSE);
            assert_eq!(glXQueryVersion(d, &mut v, &mut v), FALSE);
            assert!(glXGetFBConfigs(d, 0, &mut n).is_null());
            assert_eq!(n, 0);
            assert!(glXChooseFBConfig(d, 0, std::ptr::null(), &mut n).is_null());
            assert!(glXChooseVisual(d, 0, null_mut()).is_null());
            assert_eq!(
                glXGetConfig(d, null_mut(), GLX_RGBA, &mut v),
                GLX_NO_EXTENSION
            );
            assert_eq!(
                glXGetFBConfigAttrib(d, 1 as GLXFBConfig, 1, &mut v),
                GLX_NO_EXTENSION
            );
            assert!(glXCreateContext(d, null_mut(), null_mut(), TRUE).is_null());
            assert!(
                glXCreateNewContext(d, 1 as GLXFBConfig, GLX_RGBA_TYPE, null_mut(), 1).is_null()
            );
            assert!(
                glXCreateContextAttribsARB(d, null_mut(), null_mut(), 1, std::ptr::null())
                    .is_null()
            );
            assert_eq!(glXMakeCurrent(d, 5, 9 as GLXContext), FALSE);
            assert_eq!(glXIsDirect(d, 9 as GLXContext), FALSE);
            assert_eq!(
                glXQueryContext(d, 9 as GLXContext, GLX_SCREEN, &mut v),
                GLX_NO_EXTENSION
            );
            assert!(glXQueryExtensionsString(d, 0).is_null());
            assert!(glXGetClientString(d, GLX_VENDOR).is_null());
            glXDestroyContext(d, 12345 as GLXContext);
            glXSwapBuffers(d, 5);
            assert!(glXGetCurrentContext().is_null());
            assert_eq!(glXGetCurrentDrawable(), 0);
            assert!(glXGetCurrentDisplay().is_null());
        }
        assert_eq!(v, 7);
    }

    #[test]
    fn every_glx_function_is_found_by_name() {
        for (name, p) in GLX_PROCS {
            let c = std::ffi::CString::new(*name).unwrap();
            // SAFETY: a NUL-terminated name.
            let f = unsafe { crate::procaddr::glXGetProcAddressARB(c.as_ptr() as *const u8) };
            assert_eq!(f.map(|f| f as *const ()), Some(p.0), "{name}");
        }
        assert!(GLX_PROCS.len() >= 40);
    }
}
