//! Evaluators in display lists (spec 5.4): glMap* is compiled with the control points of the
//! time of compilation, and EvalCoord/EvalPoint/EvalMesh/MapGrid are compiled as commands
//! that evaluate with the maps and grid current when the list is called.

use super::{ctx, enable, feedback, map1};
use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;

fn line(c: &mut Context, from: [f64; 3], to: [f64; 3]) {
    let mut pts = from.to_vec();
    pts.extend(to);
    map1(c, GL_MAP1_VERTEX_3, [0.0, 1.0], &pts);
}

fn mesh(c: &mut Context) {
    c.execute(C::EvalMesh1 {
        mode: GL_POINT,
        i1: 0,
        i2: 2,
    });
}

#[test]
fn lists_keep_compile_time_control_points_and_evaluate_at_call_time() {
    let mut c = ctx();
    enable(&mut c, GL_MAP1_VERTEX_3);
    line(&mut c, [-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
    c.execute(C::NewList {
        list: 1,
        mode: GL_COMPILE,
    });
    line(&mut c, [0.0, -1.0, 0.0], [0.0, 1.0, 0.0]);
    c.execute(C::MapGrid1 {
        n: 2,
        u1: 0.0,
        u2: 1.0,
    });
    mesh(&mut c);
    c.execute(C::EndList);
    // GL_COMPILE executed nothing: the horizontal map and the initial grid (1 segment) stay.
    assert_eq!(c.state.eval.grid1_segments, 1);
    let horizontal = feedback(&mut c, |c| {
        c.execute(C::Begin { mode: GL_POINTS });
        c.execute(C::EvalCoord1 { u: 0.25 });
        c.execute(C::End);
    });
    assert_eq!(&horizontal[1..3], &[25.0, 50.0]);

    // A map defined after compilation does not change what the list's glMap1 defines...
    line(&mut c, [1.0, 1.0, 0.0], [-1.0, -1.0, 0.0]);
    let called = feedback(&mut c, |c| c.execute(C::CallList { list: 1 }));
    let want = feedback(&mut c, |c| {
        line(c, [0.0, -1.0, 0.0], [0.0, 1.0, 0.0]);
        mesh(c);
    });
    assert_eq!(called, want);
    let xy: Vec<[f32; 2]> = called.chunks(13).map(|p| [p[1], p[2]]).collect();
    assert_eq!(xy, [[50.0, 0.0], [50.0, 50.0], [50.0, 100.0]]);

    // ...while a list holding only EvalMesh uses the map and grid of the call.
    c.execute(C::NewList {
        list: 2,
        mode: GL_COMPILE,
    });
    mesh(&mut c);
    c.execute(C::Begin { mode: GL_POINTS });
    c.execute(C::EvalPoint1 { i: 1 });
    c.execute(C::EvalCoord1 { u: 1.0 });
    c.execute(C::End);
    c.execute(C::EndList);
    line(&mut c, [-1.0, 1.0, 0.0], [1.0, -1.0, 0.0]);
    c.execute(C::MapGrid1 {
        n: 4,
        u1: 0.0,
        u2: 1.0,
    });
    let called = feedback(&mut c, |c| c.execute(C::CallList { list: 2 }));
    let xy: Vec<[f32; 2]> = called.chunks(13).map(|p| [p[1], p[2]]).collect();
    assert_eq!(
        xy,
        [
            [0.0, 100.0],
            [25.0, 75.0],
            [50.0, 50.0],
            [25.0, 75.0],
            [100.0, 0.0]
        ]
    );
    assert_eq!(c.error.take(), None);
}

#[test]
fn compile_and_execute_evaluates_once() {
    let mut c = ctx();
    enable(&mut c, GL_MAP1_VERTEX_3);
    line(&mut c, [-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
    let data = feedback(&mut c, |c| {
        c.execute(C::NewList {
            list: 3,
            mode: GL_COMPILE_AND_EXECUTE,
        });
        mesh(c);
        c.execute(C::EndList);
    });
    // Grid of one segment: u = 0 and 1, then position 2 extrapolates to u = 2.
    let xy: Vec<[f32; 2]> = data.chunks(13).map(|p| [p[1], p[2]]).collect();
    assert_eq!(xy, [[0.0, 50.0], [100.0, 50.0]]);
}
