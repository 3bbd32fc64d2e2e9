//! Buffer object and occlusion query state and errors (spec 2.9, 4.1.7, 6.1.12-6.1.13).

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::types::Reply;

fn err(ctx: &mut Context) -> Option<GlError> {
    ctx.error.take()
}

fn bind(ctx: &mut Context, target: u32, buffer: u32) {
    ctx.execute(C::BindBuffer { target, buffer });
}

#[test]
fn buffer_lifecycle_and_data() {
    let mut ctx = Context::new();
    let Reply::Uints(names) = ctx.execute(C::GenBuffers { n: 2 }) else {
        panic!()
    };
    assert_eq!(names, vec![1, 2]);
    assert_eq!(ctx.execute(C::IsBuffer { buffer: 1 }), Reply::Bool(false));
    bind(&mut ctx, GL_ARRAY_BUFFER, 1);
    assert_eq!(ctx.execute(C::IsBuffer { buffer: 1 }), Reply::Bool(true));
    assert_eq!(ctx.state.arrays.array_buffer, 1);
    ctx.execute(C::BufferData {
        target: GL_ARRAY_BUFFER,
        size: 6,
        data: Some(vec![1, 2, 3]),
        usage: GL_DYNAMIC_DRAW,
    });
    assert_eq!(err(&mut ctx), None);
    assert_eq!(
        ctx.with_buffer_data(1, |d| d.map(<[u8]>::to_vec)),
        Some(vec![1, 2, 3, 0, 0, 0])
    );
    ctx.execute(C::BufferSubData {
        target: GL_ARRAY_BUFFER,
        offset: 4,
        data: vec![9, 8],
    });
    let r = ctx.execute(C::GetBufferSubData {
        target: GL_ARRAY_BUFFER,
        offset: 2,
        size: 4,
    });
    assert_eq!(r, Reply::Bytes(vec![3, 0, 9, 8]));
    let p = |ctx: &mut Context, pname| {
        ctx.execute(C::GetBufferParameter {
            target: GL_ARRAY_BUFFER,
            pname,
        })
    };
    assert_eq!(p(&mut ctx, GL_BUFFER_SIZE), Reply::Int(6));
    assert_eq!(
        p(&mut ctx, GL_BUFFER_USAGE),
        Reply::Int(GL_DYNAMIC_DRAW as i32)
    );
    assert_eq!(
        p(&mut ctx, GL_BUFFER_ACCESS),
        Reply::Int(GL_READ_WRITE as i32)
    );
    assert_eq!(p(&mut ctx, GL_BUFFER_MAPPED), Reply::Int(0));
    // Deleting a bound buffer unbinds it, also from the array pointers.
    ctx.state.arrays.vertex.buffer = 1;
    ctx.execute(C::DeleteBuffers {
        buffers: vec![1, 7],
    });
    assert_eq!(ctx.state.arrays.array_buffer, 0);
    assert_eq!(ctx.state.arrays.vertex.buffer, 0);
    assert_eq!(ctx.execute(C::IsBuffer { buffer: 1 }), Reply::Bool(false));
    assert_eq!(err(&mut ctx), None);
}

#[test]
fn buffer_errors() {
    let mut ctx = Context::new();
    bind(&mut ctx, GL_TEXTURE_2D, 1);
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    let data = |size, usage| C::BufferData {
        target: GL_ELEMENT_ARRAY_BUFFER,
        size,
        data: None,
        usage,
    };
    ctx.execute(data(4, GL_STATIC_DRAW));
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "no buffer bound"
    );
    bind(&mut ctx, GL_ELEMENT_ARRAY_BUFFER, 5);
    ctx.execute(data(4, GL_TEXTURE_2D));
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    ctx.execute(data(-1, GL_STATIC_DRAW));
    assert_eq!(err(&mut ctx), Some(GlError::InvalidValue));
    ctx.execute(data(i64::MAX, GL_STATIC_DRAW));
    assert_eq!(err(&mut ctx), Some(GlError::OutOfMemory));
    ctx.execute(data(4, GL_STREAM_READ));
    assert_eq!(err(&mut ctx), None);
    ctx.execute(C::BufferSubData {
        target: GL_ELEMENT_ARRAY_BUFFER,
        offset: 3,
        data: vec![1, 2],
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidValue));
    ctx.execute(C::GetBufferSubData {
        target: GL_ELEMENT_ARRAY_BUFFER,
        offset: -1,
        size: 1,
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidValue));
    ctx.execute(C::GetBufferParameter {
        target: GL_ELEMENT_ARRAY_BUFFER,
        pname: GL_TEXTURE_2D,
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    assert_eq!(ctx.execute(C::GenBuffers { n: -1 }), Reply::None);
    assert_eq!(err(&mut ctx), Some(GlError::InvalidValue));
}

#[test]
fn map_and_unmap() {
    let mut ctx = Context::new();
    bind(&mut ctx, GL_ARRAY_BUFFER, 3);
    ctx.execute(C::BufferData {
        target: GL_ARRAY_BUFFER,
        size: 3,
        data: Some(vec![1, 2, 3]),
        usage: GL_STATIC_DRAW,
    });
    let map = |ctx: &mut Context, access| {
        ctx.execute(C::MapBuffer {
            target: GL_ARRAY_BUFFER,
            access,
        })
    };
    assert_eq!(map(&mut ctx, GL_STATIC_DRAW), Reply::None);
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    assert_eq!(map(&mut ctx, GL_WRITE_ONLY), Reply::Bytes(vec![1, 2, 3]));
    assert_eq!(map(&mut ctx, GL_WRITE_ONLY), Reply::None);
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "already mapped"
    );
    let r = ctx.execute(C::GetBufferParameter {
        target: GL_ARRAY_BUFFER,
        pname: GL_BUFFER_ACCESS,
    });
    assert_eq!(r, Reply::Int(GL_WRITE_ONLY as i32));
    ctx.execute(C::BufferSubData {
        target: GL_ARRAY_BUFFER,
        offset: 0,
        data: vec![0],
    });
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "sub data while mapped"
    );
    let r = ctx.execute(C::GetBufferPointer {
        target: GL_ARRAY_BUFFER,
        pname: GL_BUFFER_MAP_POINTER,
    });
    assert_eq!(r, Reply::Pointer(0));
    ctx.execute(C::WriteMappedBuffer {
        target: GL_ARRAY_BUFFER,
        data: vec![7, 8, 9],
    });
    let unmap = |ctx: &mut Context| {
        ctx.execute(C::UnmapBuffer {
            target: GL_ARRAY_BUFFER,
        })
    };
    assert_eq!(unmap(&mut ctx), Reply::Bool(true));
    assert_eq!(
        ctx.with_buffer_data(3, |d| d.map(<[u8]>::to_vec)),
        Some(vec![7, 8, 9])
    );
    assert_eq!(err(&mut ctx), None);
    assert_eq!(unmap(&mut ctx), Reply::Bool(false));
    assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation));
    // A READ_ONLY map ignores what the C ABI writes back.
    map(&mut ctx, GL_READ_ONLY);
    ctx.execute(C::WriteMappedBuffer {
        target: GL_ARRAY_BUFFER,
        data: vec![0, 0, 0],
    });
    unmap(&mut ctx);
    assert_eq!(
        ctx.with_buffer_data(3, |d| d.map(<[u8]>::to_vec)),
        Some(vec![7, 8, 9])
    );
}

#[test]
fn occlusion_query_state() {
    let mut ctx = Context::new();
    let Reply::Uints(ids) = ctx.execute(C::GenQueries { n: 1 }) else {
        panic!()
    };
    let id = ids[0];
    assert_eq!(ctx.execute(C::IsQuery { id }), Reply::Bool(false));
    let q = |ctx: &mut Context, pname| {
        ctx.execute(C::GetQuery {
            target: GL_SAMPLES_PASSED,
            pname,
        })
    };
    assert_eq!(q(&mut ctx, GL_QUERY_COUNTER_BITS), Reply::Int(32));
    assert_eq!(q(&mut ctx, GL_CURRENT_QUERY), Reply::Int(0));
    ctx.execute(C::BeginQuery {
        target: GL_SAMPLES_PASSED,
        id: 0,
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation));
    ctx.execute(C::BeginQuery {
        target: GL_TEXTURE_2D,
        id,
    });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidEnum));
    ctx.execute(C::EndQuery {
        target: GL_SAMPLES_PASSED,
    });
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "none active"
    );

    ctx.renderer.samples_passed = 100;
    ctx.execute(C::BeginQuery {
        target: GL_SAMPLES_PASSED,
        id,
    });
    assert_eq!(err(&mut ctx), None);
    assert_eq!(ctx.execute(C::IsQuery { id }), Reply::Bool(true));
    assert_eq!(q(&mut ctx, GL_CURRENT_QUERY), Reply::Int(id as i32));
    ctx.execute(C::BeginQuery {
        target: GL_SAMPLES_PASSED,
        id: 9,
    });
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "already active"
    );
    ctx.execute(C::GetQueryObject {
        id,
        pname: GL_QUERY_RESULT,
    });
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "query active"
    );
    ctx.execute(C::GenQueries { n: 1 });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation));
    ctx.execute(C::DeleteQueries { ids: vec![id] });
    assert_eq!(err(&mut ctx), Some(GlError::InvalidOperation));
    // Samples counted while the query is active (the fragment stage adds them).
    ctx.renderer.samples_passed += 42;
    ctx.execute(C::EndQuery {
        target: GL_SAMPLES_PASSED,
    });
    let obj = |ctx: &mut Context, pname| ctx.execute(C::GetQueryObject { id, pname });
    assert_eq!(obj(&mut ctx, GL_QUERY_RESULT), Reply::Uint(42));
    assert_eq!(obj(&mut ctx, GL_QUERY_RESULT_AVAILABLE), Reply::Bool(true));
    assert_eq!(err(&mut ctx), None);
    ctx.execute(C::GetQueryObject {
        id: 77,
        pname: GL_QUERY_RESULT,
    });
    assert_eq!(
        err(&mut ctx),
        Some(GlError::InvalidOperation),
        "no such query"
    );
    ctx.execute(C::DeleteQueries { ids: vec![id] });
    assert_eq!(ctx.execute(C::IsQuery { id }), Reply::Bool(false));
}
