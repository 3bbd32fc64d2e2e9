//! Tests of `quad_run`: which diagonal GL_QUADS are split along, and when consecutive
//! Begin/End pairs are one draw (Mesa's behaviour, see the module doc).

use crate::command::Command as C;
use crate::enums::*;
use crate::offscreen::Offscreen;

const CORNERS: [[f32; 3]; 4] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 0.0],
];

/// The quad (-0.9, -0.9)..(-0.1, -0.1), all inside, corners red, green, blue, yellow.
fn inside_quad(o: &mut Offscreen) {
    let xy = [[-0.9, -0.9], [-0.1, -0.9], [-0.1, -0.1], [-0.9, -0.1]];
    for (p, c) in xy.iter().zip(CORNERS) {
        o.color3(c[0], c[1], c[2]);
        o.vertex2(p[0], p[1]);
    }
}

/// A quad crossing the window's right edge.
fn clipped_quad(o: &mut Offscreen) {
    let xy = [[0.5, 0.5], [1.5, 0.5], [1.5, 0.9], [0.5, 0.9]];
    for (p, c) in xy.iter().zip(CORNERS) {
        o.color3(c[0], c[1], c[2]);
        o.vertex2(p[0], p[1]);
    }
}

/// The green channel at the inside quad's centre: ~0 when it was split along q0-q2 (the
/// centre mixes red and blue), ~255 along q1-q3 (green and yellow).
fn centre_green(o: &mut Offscreen) -> u8 {
    let (w, h) = (o.width() as usize, o.height() as usize);
    let px = o.read_rgba8();
    let (x, y) = (w / 4, h / 4); // window (16, 16): the quad's centre
    px[((h - 1 - y) * w + x) * 4 + 1]
}

fn fresh() -> Offscreen {
    let mut o = Offscreen::new(64, 64);
    o.clear(GL_COLOR_BUFFER_BIT);
    o
}

#[test]
fn a_draw_inside_the_clip_volume_splits_along_q0_q2() {
    let mut o = fresh();
    o.begin(GL_QUADS);
    inside_quad(&mut o);
    o.end();
    assert!(centre_green(&mut o) < 40);
}

#[test]
fn a_draw_with_a_clipped_vertex_splits_every_quad_along_q1_q3() {
    let mut o = fresh();
    o.begin(GL_QUADS);
    inside_quad(&mut o);
    clipped_quad(&mut o);
    o.end();
    assert!(centre_green(&mut o) > 215);
}

#[test]
fn consecutive_pairs_with_only_attribute_commands_between_are_one_draw() {
    let mut o = fresh();
    o.begin(GL_QUADS);
    inside_quad(&mut o);
    o.end();
    o.exec(C::Normal { n: [0.0, 0.0, 1.0] });
    o.color3(0.5, 0.5, 0.5);
    o.begin(GL_QUADS);
    clipped_quad(&mut o);
    o.end();
    assert!(centre_green(&mut o) > 215);
    assert_eq!(o.error(), GL_NO_ERROR);
}

#[test]
fn a_state_change_between_pairs_draws_the_first_one_alone() {
    let mut o = fresh();
    o.begin(GL_QUADS);
    inside_quad(&mut o);
    o.end();
    o.exec(C::Disable { cap: GL_DEPTH_TEST });
    o.begin(GL_QUADS);
    clipped_quad(&mut o);
    o.end();
    assert!(centre_green(&mut o) < 40);
}

#[test]
fn another_mode_between_pairs_draws_the_first_one_alone() {
    let mut o = fresh();
    o.begin(GL_QUADS);
    inside_quad(&mut o);
    o.end();
    o.begin(GL_POINTS);
    o.vertex2(0.9, -0.9);
    o.end();
    o.begin(GL_QUADS);
    clipped_quad(&mut o);
    o.end();
    assert!(centre_green(&mut o) < 40);
}

#[test]
fn an_open_run_is_drawn_before_anything_can_see_the_framebuffer() {
    // glEnd, then a read: the quad is there (and drawn before the clear that follows).
    let mut o = fresh();
    o.begin(GL_QUADS);
    inside_quad(&mut o);
    o.end();
    assert!(centre_green(&mut o) < 40);
    let px = o.read_rgba8();
    let (w, h) = (64usize, 64usize);
    assert_ne!(px[((h - 1 - 16) * w + 16) * 4], 0, "the quad is drawn");
    o.begin(GL_QUADS);
    inside_quad(&mut o);
    o.end();
    o.clear(GL_COLOR_BUFFER_BIT);
    assert!(
        o.read_rgba8().iter().step_by(4).all(|&r| r == 0),
        "drawn, then cleared"
    );
}

#[test]
fn leftover_vertices_end_the_run() {
    // A pair with a quad and one extra vertex is drawn at its glEnd (the extra vertex is
    // dropped, spec 2.6.1) and does not join the next pair.
    let mut o = fresh();
    o.begin(GL_QUADS);
    inside_quad(&mut o);
    o.vertex2(0.0, 0.0);
    o.end();
    o.begin(GL_QUADS);
    clipped_quad(&mut o);
    o.end();
    assert!(centre_green(&mut o) < 40);
    assert_eq!(o.error(), GL_NO_ERROR);
}

#[test]
fn end_without_begin_after_an_open_run_is_still_an_error() {
    let mut o = fresh();
    o.begin(GL_QUADS);
    inside_quad(&mut o);
    o.end();
    o.end();
    assert_eq!(o.error(), GL_INVALID_OPERATION);
    assert!(centre_green(&mut o) < 40, "the quad was drawn once");
}

#[test]
fn display_list_quads_split_along_q1_q3() {
    // Mesa draws compiled quads as indexed triangles, even when all are inside.
    let mut o = fresh();
    o.exec(C::NewList {
        list: 1,
        mode: GL_COMPILE,
    });
    o.begin(GL_QUADS);
    inside_quad(&mut o);
    o.end();
    o.exec(C::EndList);
    o.exec(C::CallList { list: 1 });
    assert!(centre_green(&mut o) > 215);
    assert_eq!(o.error(), GL_NO_ERROR);
}
