//! Tests of the evaluators (spec 5.1): the Bézier arithmetic against a direct Bernstein sum,
//! map selection and GL_AUTO_NORMAL, EvalMesh/EvalPoint against the EvalCoord loops of the
//! spec (through feedback), and evaluators in display lists.

mod bernstein;
mod lists;
mod mesh;
mod selection;

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::types::Reply;

/// A context with a 100x100 viewport (the primitive tests' one).
pub(super) fn ctx() -> Context {
    crate::primitive::tests::ctx()
}

/// The feedback values (GL_4D_COLOR_TEXTURE) of what `draw` sends.
pub(super) fn feedback<R>(c: &mut Context, draw: impl FnOnce(&mut Context) -> R) -> Vec<f32> {
    c.execute(C::FeedbackBuffer {
        size: 1 << 20,
        kind: GL_4D_COLOR_TEXTURE,
    });
    c.execute(C::RenderMode { mode: GL_FEEDBACK });
    draw(c);
    let Reply::Feedback { count, data } = c.execute(C::RenderMode { mode: GL_RENDER }) else {
        panic!("feedback reply expected");
    };
    assert!(count >= 0, "feedback overflow");
    data
}

/// glBegin(mode), `body`, glEnd.
pub(super) fn prim(c: &mut Context, mode: u32, body: impl FnOnce(&mut Context)) {
    c.execute(C::Begin { mode });
    body(c);
    c.execute(C::End);
}

pub(super) fn enable(c: &mut Context, cap: u32) {
    c.execute(C::Enable { cap });
}

pub(super) fn map1(c: &mut Context, target: u32, u: [f64; 2], points: &[f64]) {
    let k = crate::state::eval::MAP_COMPONENTS[(target - GL_MAP1_COLOR_4) as usize];
    c.execute(C::Map1 {
        target,
        u1: u[0],
        u2: u[1],
        order: (points.len() / k) as i32,
        points: points.into(),
    });
    assert_eq!(c.error.take(), None);
}

/// glMap2 with points in the C ABI's packed order: R_ij at `(j * uorder + i) * k`.
pub(super) fn map2(c: &mut Context, target: u32, dom: [f64; 4], order: [i32; 2], points: &[f64]) {
    c.execute(C::Map2 {
        target,
        u1: dom[0],
        u2: dom[1],
        uorder: order[0],
        v1: dom[2],
        v2: dom[3],
        vorder: order[1],
        points: points.into(),
    });
    assert_eq!(c.error.take(), None);
}
