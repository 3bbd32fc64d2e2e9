//! A state replica (`Context::set_replica`, the C libraries' remote mode) answers every query
//! as a full context fed the same commands does, and draws no primitive in GL_RENDER mode;
//! feedback still works (it is an answer, not pixels).

use crate::command::Command as C;
use crate::enums::*;
use crate::offscreen::Offscreen;
use crate::types::Reply;

fn tri(c: [f32; 4]) -> Vec<C> {
    vec![
        C::Begin { mode: GL_TRIANGLES },
        C::Color { c },
        C::Vertex {
            v: [-1.0, -1.0, 0.0, 1.0],
        },
        C::Vertex {
            v: [1.0, -1.0, 0.0, 1.0],
        },
        C::Color {
            c: [0.0, 0.0, 1.0, 1.0],
        },
        C::Vertex {
            v: [0.0, 1.0, 0.0, 1.0],
        },
        C::End,
    ]
}

/// Commands that draw, fail and change state, with queries between them.
fn script() -> Vec<C> {
    let mut s = tri([1.0, 0.0, 0.0, 1.0]);
    s.extend([
        C::GetFloatv {
            pname: GL_CURRENT_COLOR,
        },
        C::End, // INVALID_OPERATION outside Begin/End
        C::GetError,
        C::GetError,
        C::FeedbackBuffer {
            size: 64,
            kind: GL_2D,
        },
        C::RenderMode { mode: GL_FEEDBACK },
    ]);
    s.extend(tri([0.0, 1.0, 0.0, 1.0]));
    s.extend([
        C::RenderMode { mode: GL_RENDER },
        C::Enable { cap: GL_DEPTH_TEST },
        C::IsEnabled { cap: GL_DEPTH_TEST },
        C::GenLists { range: 3 },
        C::DrawArrays {
            mode: GL_TRIANGLES,
            first: 0,
            count: 3,
            arrays: Default::default(),
        },
        C::GetIntegerv { pname: GL_VIEWPORT },
        C::GetError,
    ]);
    s
}

fn run(replica: bool) -> (Vec<Reply>, Vec<u8>) {
    let mut o = Offscreen::new(8, 8);
    o.context().set_replica(replica);
    let replies = script().into_iter().map(|c| o.exec(c)).collect();
    (replies, o.read_rgba8())
}

#[test]
fn a_replica_answers_as_a_full_context_and_draws_nothing() {
    let (full, full_px) = run(false);
    let (rep, rep_px) = run(true);
    assert_eq!(rep, full);
    assert!(
        full_px.iter().any(|&b| b != 0),
        "the full context drew the triangle"
    );
    assert!(rep_px.iter().all(|&b| b == 0), "the replica drew nothing");
    // Feedback is among the answers: RenderMode(GL_RENDER)'s reply holds the triangle.
    assert!(
        full.iter()
            .any(|r| matches!(r, Reply::Feedback { count, .. } if *count > 0)),
        "{full:?}"
    );
}
