//! Share-group tests: display lists, texture objects and buffer objects used from two
//! contexts of one group (GLX 1.4 sections 2.4, 2.5; spec 2.9, 3.8.12), query objects staying
//! per context, and two threads using one group at once.

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::framebuffer::{Framebuffer, FramebufferConfig, SharedFramebuffer};
use crate::texture::tests::rgba8_texel_at;
use crate::types::{ClientArrays, Params, Reply};

const RED: [f32; 4] = [1.0, 0.0, 0.0, 1.0];
const GREEN: [f32; 4] = [0.0, 1.0, 0.0, 1.0];

fn framebuffer(w: u32, h: u32) -> SharedFramebuffer {
    Framebuffer::shared(FramebufferConfig {
        width: w,
        height: h,
        ..Default::default()
    })
}

/// A context of `group` (None: a new group) bound to a framebuffer of its own.
fn context(group: Option<crate::ShareGroup>) -> Context {
    let mut c = match group {
        Some(g) => Context::with_share_group(g),
        None => Context::new(),
    };
    c.make_current(Some(framebuffer(8, 8)));
    c
}

/// Every pixel of the context's framebuffer, RGBA8.
fn pixels(c: &mut Context) -> Vec<[u8; 4]> {
    let r = c.execute(C::ReadPixels {
        x: 0,
        y: 0,
        w: 8,
        h: 8,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        dest: vec![0; 8 * 8 * 4],
    });
    let Reply::Bytes(b) = r else { panic!("{r:?}") };
    b.chunks_exact(4)
        .map(|p| [p[0], p[1], p[2], p[3]])
        .collect()
}

fn clear(c: &mut Context) {
    c.execute(C::ClearColor { c: [0.0; 4] });
    c.execute(C::Clear {
        mask: GL_COLOR_BUFFER_BIT,
    });
}

/// Defines `list` as: colour `color`, then the left and right halves of the window as two
/// rectangles (a partly executed list would leave the halves different).
fn define_halves(c: &mut Context, list: u32, color: [f32; 4]) {
    c.execute(C::NewList {
        list,
        mode: GL_COMPILE,
    });
    c.execute(C::Color { c: color });
    c.execute(C::Rect {
        r: [-1.0, -1.0, 0.0, 1.0],
    });
    c.execute(C::Rect {
        r: [0.0, -1.0, 1.0, 1.0],
    });
    c.execute(C::EndList);
}

fn is_list(c: &mut Context, list: u32) -> bool {
    c.execute(C::IsList { list }) == Reply::Bool(true)
}

fn int(c: &mut Context, pname: u32) -> i32 {
    match c.execute(C::GetIntegerv { pname }) {
        Reply::Ints(v) => v[0],
        r => panic!("{r:?}"),
    }
}

#[test]
fn lists_compiled_in_one_context_run_in_another() {
    let mut a = context(None);
    define_halves(&mut a, 1, RED);
    let mut b = context(Some(a.share_group()));
    assert!(a.share_group().same_as(&b.share_group()));
    assert!(is_list(&mut b, 1));
    b.execute(C::CallList { list: 1 });
    assert!(pixels(&mut b).iter().all(|p| *p == [255, 0, 0, 255]));
    assert!(
        pixels(&mut a).iter().all(|p| *p == [0, 0, 0, 0]),
        "A drew nothing"
    );
    // The allocated names are shared: B's glGenLists skips A's list 1.
    assert_eq!(b.execute(C::GenLists { range: 2 }), Reply::Uint(2));
    assert!(is_list(&mut a, 3));
    // The list base is not (GLX 1.4 section 2.4).
    a.execute(C::ListBase { base: 5 });
    assert_eq!(int(&mut b, GL_LIST_BASE), 0);
    // Deleting in B deletes for A.
    b.execute(C::DeleteLists { list: 1, range: 3 });
    assert!(!is_list(&mut a, 1) && !is_list(&mut a, 2) && !is_list(&mut a, 3));
    // A context of another group sees none of it.
    let mut c = context(None);
    define_halves(&mut a, 1, RED);
    assert!(!is_list(&mut c, 1));
    assert_eq!(a.error.take(), None);
    assert_eq!(b.error.take(), None);
}

#[test]
fn a_list_redefining_itself_and_nested_calls_do_not_deadlock() {
    let mut a = context(None);
    let mut b = context(Some(a.share_group()));
    define_halves(&mut a, 1, RED);
    // List 2 calls list 1 (nested glCallList takes the lock again, after releasing it).
    a.execute(C::NewList {
        list: 2,
        mode: GL_COMPILE,
    });
    a.execute(C::CallList { list: 1 });
    a.execute(C::EndList);
    b.execute(C::CallList { list: 2 });
    assert!(pixels(&mut b).iter().all(|p| *p == [255, 0, 0, 255]));
    // Redefining list 1 in COMPILE_AND_EXECUTE mode with a call of list 1 runs the old list
    // 1 (GLX 1.4 section 2.4: a list is superseded at glEndList).
    clear(&mut b);
    b.execute(C::NewList {
        list: 1,
        mode: GL_COMPILE_AND_EXECUTE,
    });
    b.execute(C::CallList { list: 1 });
    b.execute(C::EndList);
    assert!(pixels(&mut b).iter().all(|p| *p == [255, 0, 0, 255]));
    // Now list 1 only calls itself: the nesting limit stops it, nothing is drawn.
    clear(&mut a);
    a.execute(C::CallList { list: 2 });
    assert!(pixels(&mut a).iter().all(|p| *p == [0, 0, 0, 0]));
    // A list that was looked up keeps its contents after being deleted.
    define_halves(&mut a, 3, GREEN);
    let held = a.lists.get(3).expect("defined");
    b.execute(C::DeleteLists { list: 3, range: 1 });
    assert!(a.lists.get(3).is_none());
    assert_eq!(held.len(), 3, "Color and two Rects");
    assert_eq!(a.error.take(), None);
    assert_eq!(b.error.take(), None);
}

fn tex_image(c: &mut Context, size: i32, texels: Vec<u8>) {
    c.execute(C::TexImage {
        target: GL_TEXTURE_2D,
        level: 0,
        internalformat: GL_RGBA as i32,
        w: size,
        h: size,
        d: 1,
        border: 0,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        data: Some(c.client_pixels(texels)),
    });
}

fn tex_width(c: &mut Context) -> i32 {
    c.execute(C::GetTexLevelParameter {
        target: GL_TEXTURE_2D,
        level: 0,
        pname: GL_TEXTURE_WIDTH,
    })
    .as_int()
}

fn tex_texels(c: &mut Context, n: usize) -> Vec<u8> {
    let r = c.execute(C::GetTexImage {
        target: GL_TEXTURE_2D,
        level: 0,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        dest: vec![0; n],
    });
    let Reply::Bytes(b) = r else { panic!("{r:?}") };
    b
}

fn bind_tex(c: &mut Context, texture: u32) {
    c.execute(C::BindTexture {
        target: GL_TEXTURE_2D,
        texture,
    });
}

#[test]
fn texture_objects_are_shared_except_the_defaults() {
    let mut a = context(None);
    let mut b = context(Some(a.share_group()));
    assert_eq!(a.execute(C::GenTextures { n: 1 }), Reply::Uints(vec![1]));
    assert_eq!(b.execute(C::GenTextures { n: 1 }), Reply::Uints(vec![2]));
    bind_tex(&mut a, 5);
    let texels: Vec<u8> = (0..16).collect();
    tex_image(&mut a, 2, texels.clone());
    assert_eq!(b.execute(C::IsTexture { texture: 5 }), Reply::Bool(true));
    assert_eq!(
        tex_width(&mut b),
        0,
        "B's binding is still its default texture"
    );
    bind_tex(&mut b, 5);
    assert_eq!(tex_width(&mut b), 2);
    assert_eq!(tex_texels(&mut b, 16), texels);
    // Changes through B are seen by A: parameters and texels.
    b.execute(C::TexParameter {
        target: GL_TEXTURE_2D,
        pname: GL_TEXTURE_MIN_FILTER,
        params: Params::I([GL_NEAREST as i32, 0, 0, 0]),
    });
    b.execute(rgba8_texel_at(0, 0, [9, 9, 9, 9]));
    let mut changed = texels.clone();
    changed[..4].copy_from_slice(&[9, 9, 9, 9]);
    assert_eq!(tex_texels(&mut a, 16), changed);
    let min = a.execute(C::GetTexParameter {
        target: GL_TEXTURE_2D,
        pname: GL_TEXTURE_MIN_FILTER,
    });
    assert_eq!(min, Reply::Floats(vec![GL_NEAREST as f32]));
    // The default textures (name 0) are not shared.
    bind_tex(&mut a, 0);
    tex_image(&mut a, 4, vec![0; 64]);
    bind_tex(&mut b, 0);
    assert_eq!(tex_width(&mut b), 0);
    assert_eq!(a.error.take(), None);
    assert_eq!(b.error.take(), None);
}

#[test]
fn a_deleted_texture_lives_on_where_another_context_binds_it() {
    let mut a = context(None);
    let mut b = context(Some(a.share_group()));
    bind_tex(&mut a, 5);
    tex_image(&mut a, 2, vec![7; 16]);
    bind_tex(&mut b, 5);
    a.execute(C::DeleteTextures { textures: vec![5] });
    // A's binding reverts to 0; the name is free for the whole group.
    assert_eq!(int(&mut a, GL_TEXTURE_BINDING_2D), 0);
    assert_eq!(b.execute(C::IsTexture { texture: 5 }), Reply::Bool(false));
    // GLX 1.4 section 2.5: the object lives while B has it bound.
    assert_eq!(int(&mut b, GL_TEXTURE_BINDING_2D), 5);
    assert_eq!(tex_width(&mut b), 2);
    assert_eq!(tex_texels(&mut b, 16), vec![7; 16]);
    // The name is reused for a new object; B keeps the old one until it binds again.
    assert_eq!(a.execute(C::GenTextures { n: 1 }), Reply::Uints(vec![1]));
    bind_tex(&mut a, 5);
    tex_image(&mut a, 4, vec![1; 64]);
    assert_eq!(tex_width(&mut b), 2);
    bind_tex(&mut b, 5);
    assert_eq!(tex_width(&mut b), 4);
    assert_eq!(a.error.take(), None);
    assert_eq!(b.error.take(), None);
}

fn f32_bytes(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_ne_bytes()).collect()
}

#[test]
fn buffer_objects_are_shared_and_query_objects_are_not() {
    let mut a = context(None);
    let mut b = context(Some(a.share_group()));
    assert_eq!(a.execute(C::GenBuffers { n: 1 }), Reply::Uints(vec![1]));
    a.execute(C::BindBuffer {
        target: GL_ARRAY_BUFFER,
        buffer: 1,
    });
    // A full-window quad.
    let quad = f32_bytes(&[-1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0]);
    a.execute(C::BufferData {
        target: GL_ARRAY_BUFFER,
        size: quad.len() as i64,
        data: Some(quad.clone()),
        usage: GL_STATIC_DRAW,
    });
    assert_eq!(b.execute(C::IsBuffer { buffer: 1 }), Reply::Bool(true));
    assert_eq!(b.execute(C::GenBuffers { n: 1 }), Reply::Uints(vec![2]));
    b.execute(C::BindBuffer {
        target: GL_ARRAY_BUFFER,
        buffer: 1,
    });
    let got = b.execute(C::GetBufferSubData {
        target: GL_ARRAY_BUFFER,
        offset: 0,
        size: quad.len() as i64,
    });
    assert_eq!(got, Reply::Bytes(quad));
    // B draws from A's buffer.
    b.execute(C::VertexPointer {
        size: 2,
        ty: GL_FLOAT,
        stride: 0,
        offset: 0,
    });
    b.execute(C::EnableClientState {
        array: GL_VERTEX_ARRAY,
    });
    b.execute(C::Color { c: GREEN });
    b.execute(C::DrawArrays {
        mode: GL_QUADS,
        first: 0,
        count: 4,
        arrays: ClientArrays::default(),
    });
    assert!(pixels(&mut b).iter().all(|p| *p == [0, 255, 0, 255]));
    // Deleting in B resets B's bindings only (spec 2.9); A's use of the deleted buffer is an
    // error, not a crash.
    b.execute(C::DeleteBuffers { buffers: vec![1] });
    assert_eq!(int(&mut b, GL_ARRAY_BUFFER_BINDING), 0);
    assert_eq!(int(&mut a, GL_ARRAY_BUFFER_BINDING), 1);
    assert_eq!(a.execute(C::IsBuffer { buffer: 1 }), Reply::Bool(false));
    a.execute(C::GetBufferParameter {
        target: GL_ARRAY_BUFFER,
        pname: GL_BUFFER_SIZE,
    });
    assert_eq!(a.error.take(), Some(crate::GlError::InvalidOperation));
    // Query objects are per context.
    a.execute(C::BeginQuery {
        target: GL_SAMPLES_PASSED,
        id: 1,
    });
    a.execute(C::EndQuery {
        target: GL_SAMPLES_PASSED,
    });
    assert_eq!(a.execute(C::IsQuery { id: 1 }), Reply::Bool(true));
    assert_eq!(b.execute(C::IsQuery { id: 1 }), Reply::Bool(false));
    assert_eq!(a.error.take(), None);
    assert_eq!(b.error.take(), None);
}

#[test]
fn contexts_and_groups_move_between_threads() {
    fn send<T: Send>() {}
    fn send_sync<T: Send + Sync>() {}
    send::<Context>();
    send_sync::<crate::ShareGroup>();
}

/// Two threads, each with a context of one group: one calls lists while the other redefines
/// and deletes one of them and calls another. Every call runs one whole definition, so every
/// image is uniform: black (deleted), red or green; and the lists each thread only reads give
/// the right image.
#[test]
fn two_threads_call_shared_lists_at_once() {
    let mut a = context(None);
    define_halves(&mut a, 1, RED);
    define_halves(&mut a, 2, GREEN);
    let mut b = context(Some(a.share_group()));
    std::thread::scope(|s| {
        let caller = s.spawn(move || {
            let mut seen = [0usize; 3];
            for _ in 0..200 {
                clear(&mut a);
                a.execute(C::CallList { list: 1 });
                let px = pixels(&mut a);
                assert!(px.iter().all(|p| *p == px[0]), "a torn list: {px:?}");
                match px[0] {
                    [0, 0, 0, 0] => seen[0] += 1,
                    [255, 0, 0, 255] => seen[1] += 1,
                    [0, 255, 0, 255] => seen[2] += 1,
                    p => panic!("unexpected colour {p:?}"),
                }
                clear(&mut a);
                a.execute(C::CallList { list: 2 });
                assert!(pixels(&mut a).iter().all(|p| *p == [0, 255, 0, 255]));
            }
            assert_eq!(a.error.take(), None);
            seen.iter().sum::<usize>()
        });
        let redefiner = s.spawn(move || {
            for i in 0..200 {
                match i % 3 {
                    0 => define_halves(&mut b, 1, GREEN),
                    1 => {
                        b.execute(C::DeleteLists { list: 1, range: 1 });
                    }
                    _ => define_halves(&mut b, 1, RED),
                }
                // Name allocation under contention (list 1 may be free and come back).
                let name = b.execute(C::GenLists { range: 1 }).as_int() as u32;
                assert!(name != 0 && name != 2);
                if name != 1 {
                    b.execute(C::DeleteLists {
                        list: name,
                        range: 1,
                    });
                }
                clear(&mut b);
                b.execute(C::CallList { list: 2 });
                assert!(pixels(&mut b).iter().all(|p| *p == [0, 255, 0, 255]));
            }
            assert_eq!(b.error.take(), None);
        });
        assert_eq!(caller.join().expect("no panic"), 200);
        redefiner.join().expect("no panic");
    });
}
