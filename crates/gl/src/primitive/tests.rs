//! Tests of assembly, clipping, facing, culling, polygon mode, offset and flat shading,
//! recording what reaches the renderer through the test probe.

use super::target::Probe;
use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;

/// A context with a 100x100 viewport, identity matrices and the probe installed.
pub(crate) fn ctx() -> Context {
    let mut c = Context::new();
    c.state.viewport.viewport = [0, 0, 100, 100];
    c.vertex.probe = Some(Probe::default());
    c
}

pub(crate) fn probe(c: &Context) -> &Probe {
    c.vertex.probe.as_ref().unwrap()
}

/// Draws `verts` (x, y in NDC, z 0) in `mode` with an optional colour per vertex.
pub(crate) fn draw(c: &mut Context, mode: u32, verts: &[[f32; 2]], colors: Option<&[[f32; 4]]>) {
    c.execute(C::Begin { mode });
    for (i, v) in verts.iter().enumerate() {
        if let Some(cs) = colors {
            c.execute(C::Color { c: cs[i] });
        }
        c.execute(C::Vertex {
            v: [v[0], v[1], 0.0, 1.0],
        });
    }
    c.execute(C::End);
    // A GL_QUADS pair stays open until the next command (vertex::quad_run): draw it.
    c.execute(C::Flush);
}

fn ring(n: usize) -> Vec<[f32; 2]> {
    (0..n)
        .map(|i| {
            let a = i as f32 / n as f32 * std::f32::consts::TAU;
            [0.5 * a.cos(), 0.5 * a.sin()]
        })
        .collect()
}

fn counts(c: &Context) -> (usize, usize, usize) {
    let p = probe(c);
    (p.points.len(), p.lines.len(), p.triangles.len())
}

fn assert_close(a: f32, b: f32) {
    assert!((a - b).abs() < 1e-4, "{a} != {b}");
}

#[test]
fn primitive_counts_for_each_mode() {
    // Vertices on a convex counter-clockwise ring, so nothing is degenerate or culled.
    let cases = [
        (GL_POINTS, 5, (5, 0, 0)),
        (GL_LINES, 5, (0, 2, 0)),
        (GL_LINE_STRIP, 4, (0, 3, 0)),
        (GL_LINE_STRIP, 1, (0, 0, 0)),
        (GL_LINE_LOOP, 4, (0, 4, 0)),
        (GL_TRIANGLES, 7, (0, 0, 2)),
        (GL_TRIANGLE_FAN, 5, (0, 0, 3)),
        (GL_QUADS, 9, (0, 0, 4)),
        (GL_POLYGON, 5, (0, 0, 3)),
        (GL_POLYGON, 2, (0, 0, 0)),
    ];
    for (mode, n, expect) in cases {
        let mut c = ctx();
        draw(&mut c, mode, &ring(n), None);
        assert_eq!(counts(&c), expect, "mode {mode:#x} with {n} vertices");
    }
}

#[test]
fn strips_are_assembled_with_consistent_winding() {
    // A zig-zag triangle strip and quad strip: every triangle is front facing, so culling
    // back faces keeps them all.
    let strip = [
        [-0.8, -0.5],
        [-0.8, 0.5],
        [-0.4, -0.5],
        [-0.4, 0.5],
        [0.0, -0.5],
        [0.0, 0.5],
    ];
    let mut c = ctx();
    c.state.polygon.cull = true;
    c.state.polygon.cull_face = GL_BACK;
    // The strip starts clockwise: (v0, v1, v2) = bottom, top, right-bottom.
    c.state.polygon.front_face = GL_CW;
    draw(&mut c, GL_TRIANGLE_STRIP, &strip, None);
    assert_eq!(counts(&c), (0, 0, 4));
    let mut c = ctx();
    c.state.polygon.cull = true;
    c.state.polygon.front_face = GL_CW;
    draw(&mut c, GL_QUAD_STRIP, &strip, None);
    assert_eq!(counts(&c), (0, 0, 4), "two quads, two triangles each");
}

#[test]
fn window_coordinates_follow_viewport_and_depth_range() {
    let mut c = ctx();
    c.state.viewport.viewport = [10, 20, 200, 100];
    c.state.viewport.depth_range = [0.25, 0.75];
    c.execute(C::Begin { mode: GL_POINTS });
    c.execute(C::Vertex {
        v: [0.5, -0.5, 0.5, 1.0],
    });
    c.execute(C::Vertex {
        v: [1.0, 1.0, -1.0, 2.0],
    });
    c.execute(C::End);
    let p = &probe(&c).points;
    assert_eq!(p.len(), 2);
    assert_eq!(p[0].win, [160.0, 45.0, 0.625, 1.0]);
    assert_eq!(p[1].win, [160.0, 95.0, 0.375, 0.5]);
}

#[test]
fn flat_shading_uses_the_provoking_vertex() {
    let red = [1.0, 0.0, 0.0, 1.0];
    let green = [0.0, 1.0, 0.0, 1.0];
    let blue = [0.0, 0.0, 1.0, 1.0];
    let tri = [[-0.5, -0.5], [0.5, -0.5], [0.0, 0.5]];
    for (mode, want) in [(GL_TRIANGLES, blue), (GL_POLYGON, red)] {
        let mut c = ctx();
        c.state.lighting.shade_model = GL_FLAT;
        draw(&mut c, mode, &tri, Some(&[red, green, blue]));
        let t = &probe(&c).triangles;
        assert_eq!(t.len(), 1);
        assert!(t[0].iter().all(|v| v.color == want), "mode {mode:#x}");
    }
    // Smooth shading keeps each vertex's colour, clamped to [0,1].
    let mut c = ctx();
    draw(
        &mut c,
        GL_TRIANGLES,
        &tri,
        Some(&[[2.0, -1.0, 0.5, 1.0], green, blue]),
    );
    assert_eq!(probe(&c).triangles[0][0].color, [1.0, 0.0, 0.5, 1.0]);
    // Lines: the second vertex of each segment.
    let mut c = ctx();
    c.state.lighting.shade_model = GL_FLAT;
    draw(&mut c, GL_LINE_STRIP, &tri, Some(&[red, green, blue]));
    let l = &probe(&c).lines;
    assert_eq!((l[0].0.color, l[0].1.color), (green, green));
    assert_eq!((l[1].0.color, l[1].1.color), (blue, blue));
}

#[test]
fn culling_and_front_face() {
    let ccw = [[-0.5, -0.5], [0.5, -0.5], [0.0, 0.5]];
    let cw = [[-0.5, -0.5], [0.0, 0.5], [0.5, -0.5]];
    let run = |tri: &[[f32; 2]], front: u32, cull: Option<u32>| {
        let mut c = ctx();
        c.state.polygon.front_face = front;
        if let Some(f) = cull {
            c.state.polygon.cull = true;
            c.state.polygon.cull_face = f;
        }
        draw(&mut c, GL_TRIANGLES, tri, None);
        probe(&c).triangles.len()
    };
    assert_eq!(run(&ccw, GL_CCW, Some(GL_BACK)), 1);
    assert_eq!(run(&cw, GL_CCW, Some(GL_BACK)), 0);
    assert_eq!(run(&ccw, GL_CCW, Some(GL_FRONT)), 0);
    assert_eq!(run(&cw, GL_CW, Some(GL_BACK)), 1);
    assert_eq!(run(&ccw, GL_CCW, Some(GL_FRONT_AND_BACK)), 0);
    assert_eq!(run(&cw, GL_CCW, None), 1);
}

#[test]
fn polygon_mode_draws_flagged_edges_and_vertices() {
    let tri = [[-0.5, -0.5], [0.5, -0.5], [0.0, 0.5]];
    let mut c = ctx();
    c.state.polygon.mode = [GL_LINE, GL_FILL];
    c.execute(C::Begin { mode: GL_TRIANGLES });
    for (i, v) in tri.iter().enumerate() {
        c.execute(C::EdgeFlag { flag: i != 1 });
        c.execute(C::Vertex {
            v: [v[0], v[1], 0.0, 1.0],
        });
    }
    c.execute(C::End);
    let l = &probe(&c).lines;
    assert_eq!(l.len(), 2, "edge 1->2 is not a boundary edge");
    assert_eq!(l[0].0.win[..2], [25.0, 25.0]);
    assert_eq!(l[1].0.win[..2], [50.0, 75.0]);
    assert_eq!(l[1].1.win[..2], [25.0, 25.0]);
    // The stipple counter restarts at the first edge and continues along the polygon.
    assert_eq!(l[0].2, 0);
    assert_eq!(l[1].2, 50);

    let mut c = ctx();
    c.state.polygon.mode = [GL_POINT, GL_POINT];
    draw(
        &mut c,
        GL_QUADS,
        &[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]],
        None,
    );
    assert_eq!(counts(&c), (4, 0, 0));

    // Back faces use the back mode; strips ignore edge flags.
    let mut c = ctx();
    c.state.polygon.mode = [GL_FILL, GL_LINE];
    c.execute(C::EdgeFlag { flag: false });
    draw(
        &mut c,
        GL_TRIANGLE_STRIP,
        &[[-0.5, -0.5], [0.0, 0.5], [0.5, -0.5]],
        None,
    );
    assert_eq!(counts(&c), (0, 3, 0));
}

#[test]
fn lines_reset_stipple_per_segment_and_strips_continue() {
    let mut c = ctx();
    draw(
        &mut c,
        GL_LINES,
        &[[-1.0, 0.0], [0.0, 0.0], [0.0, 0.0], [1.0, 0.0]],
        None,
    );
    let l = &probe(&c).lines;
    assert_eq!((l[0].2, l[1].2), (0, 0));
    let mut c = ctx();
    draw(
        &mut c,
        GL_LINE_STRIP,
        &[[-1.0, 0.0], [0.0, 0.0], [1.0, 0.0]],
        None,
    );
    let l = &probe(&c).lines;
    assert_eq!((l[0].2, l[1].2), (0, 50));
}

#[test]
fn line_clipping_interpolates_colour_at_each_view_volume_plane() {
    let red = [1.0, 0.0, 0.0, 1.0];
    let blue = [0.0, 0.0, 1.0, 1.0];
    // (start, end): each segment crosses one plane at its midpoint... or both x planes.
    let segs: [([f32; 4], [f32; 4]); 6] = [
        ([0.0, 0.0, 0.0, 1.0], [2.0, 0.0, 0.0, 1.0]),
        ([0.0, 0.0, 0.0, 1.0], [-2.0, 0.0, 0.0, 1.0]),
        ([0.0, 0.0, 0.0, 1.0], [0.0, 2.0, 0.0, 1.0]),
        ([0.0, 0.0, 0.0, 1.0], [0.0, -2.0, 0.0, 1.0]),
        ([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 2.0, 1.0]),
        ([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, -2.0, 1.0]),
    ];
    for (a, b) in segs {
        let mut c = ctx();
        c.execute(C::Begin { mode: GL_LINES });
        c.execute(C::Color { c: red });
        c.execute(C::Vertex { v: a });
        c.execute(C::Color { c: blue });
        c.execute(C::Vertex { v: b });
        c.execute(C::End);
        let l = &probe(&c).lines;
        assert_eq!(l.len(), 1);
        let e = &l[0].1;
        assert_close(e.color[0], 0.5);
        assert_close(e.color[2], 0.5);
        let want = [
            50.0 + 50.0 * b[0] / 2.0,
            50.0 + 50.0 * b[1] / 2.0,
            0.5 + 0.5 * b[2] / 2.0,
        ];
        for (got, want) in e.win.iter().zip(want) {
            assert_close(*got, want);
        }
    }
    // Entirely outside: nothing.
    let mut c = ctx();
    draw(&mut c, GL_LINES, &[[1.5, 0.0], [2.0, 1.0]], None);
    assert_eq!(counts(&c), (0, 0, 0));
}

#[test]
fn user_clip_plane_clips_in_eye_space() {
    let mut c = ctx();
    c.state.transform.clip_enabled[2] = true;
    c.state.transform.clip_planes[2] = [1.0, 0.0, 0.0, 0.0]; // keep x >= 0
    draw(&mut c, GL_LINES, &[[-1.0, 0.0], [1.0, 0.0]], None);
    let l = &probe(&c).lines;
    assert_eq!(l.len(), 1);
    assert_close(l[0].0.win[0], 50.0);
    assert_close(l[0].1.win[0], 100.0);
    // Points on the wrong side disappear.
    let mut c2 = ctx();
    c2.state.transform.clip_enabled[0] = true;
    c2.state.transform.clip_planes[0] = [0.0, -1.0, 0.0, 0.0]; // keep y <= 0
    draw(&mut c2, GL_POINTS, &[[0.0, 0.5], [0.0, -0.5]], None);
    assert_eq!(probe(&c2).points.len(), 1);
}

#[test]
fn polygon_clipping_keeps_the_inside_part_with_new_boundary_edges() {
    // A triangle sticking out of the right side: clipped to a quadrilateral (2 triangles).
    let mut c = ctx();
    draw(
        &mut c,
        GL_TRIANGLES,
        &[[0.0, -0.5], [2.0, 0.0], [0.0, 0.5]],
        None,
    );
    let t = &probe(&c).triangles;
    assert_eq!(t.len(), 2);
    for v in t.iter().flatten() {
        assert!(v.win[0] <= 100.0 + 1e-3 && v.win[0] >= 50.0 - 1e-3);
    }
    // In line mode the edge created along x = 1 is drawn, the dropped edge flag kept.
    let mut c = ctx();
    c.state.polygon.mode = [GL_LINE, GL_LINE];
    c.execute(C::Begin { mode: GL_TRIANGLES });
    c.execute(C::Vertex {
        v: [0.0, -0.5, 0.0, 1.0],
    });
    c.execute(C::EdgeFlag { flag: false });
    c.execute(C::Vertex {
        v: [2.0, 0.0, 0.0, 1.0],
    });
    c.execute(C::EdgeFlag { flag: true });
    c.execute(C::Vertex {
        v: [0.0, 0.5, 0.0, 1.0],
    });
    c.execute(C::End);
    // Edges: v0->I1 (flag of v0: true), I1->I2 (clip edge: true), I2->v2 (flag of v1: false),
    // v2->v0 (true).
    let l = &probe(&c).lines;
    assert_eq!(l.len(), 3);
    assert_close(l[1].0.win[0], 100.0);
    assert_close(l[1].1.win[0], 100.0);
    // Entirely outside: nothing.
    let mut c = ctx();
    draw(
        &mut c,
        GL_TRIANGLES,
        &[[1.5, -0.5], [3.0, 0.0], [1.5, 0.5]],
        None,
    );
    assert_eq!(counts(&c), (0, 0, 0));
}

#[test]
fn clipping_a_segment_that_crosses_w_zero() {
    // The part with w < 0 is clipped away; the new end lies on the x = w plane.
    let mut c = ctx();
    c.execute(C::Begin { mode: GL_LINES });
    c.execute(C::Vertex {
        v: [0.0, 0.0, 0.5, 1.0],
    });
    c.execute(C::Vertex {
        v: [4.0, 0.0, 0.5, -1.0],
    });
    c.execute(C::End);
    let l = &probe(&c).lines;
    assert_eq!(l.len(), 1);
    assert_close(l[0].1.win[0], 100.0);
    assert_close(l[0].1.win[3], 1.5);
}

#[test]
fn polygon_offset_adds_slope_and_units() {
    let mut c = ctx();
    c.state.polygon.offset_fill = true;
    c.state.polygon.offset_units = 2.0;
    c.state.polygon.offset_factor = 1.0;
    // z goes from -1 to 1 across x in window [25, 75]: dz/dx = 1/50 in window depth.
    c.execute(C::Begin { mode: GL_TRIANGLES });
    c.execute(C::Vertex {
        v: [-0.5, -0.5, -1.0, 1.0],
    });
    c.execute(C::Vertex {
        v: [0.5, -0.5, 1.0, 1.0],
    });
    c.execute(C::Vertex {
        v: [-0.5, 0.5, -1.0, 1.0],
    });
    c.execute(C::End);
    let t = &probe(&c).triangles[0];
    let dz = 1.0 / 50.0 + 2.0 * 3.0 / 16_777_216.0;
    assert_close(t[0].win[2], 0.0 + dz);
    assert_close(t[1].win[2], 1.0); // clamped
                                    // Offset applies to lines only with GL_POLYGON_OFFSET_LINE.
    let mut c = ctx();
    c.state.polygon.offset_fill = true;
    c.state.polygon.offset_units = 1000.0;
    c.state.polygon.mode = [GL_LINE, GL_LINE];
    draw(
        &mut c,
        GL_TRIANGLES,
        &[[-0.5, -0.5], [0.5, -0.5], [0.0, 0.5]],
        None,
    );
    assert!(probe(&c).lines.iter().all(|l| l.0.win[2] == 0.5));
}

#[test]
fn long_strips_fans_loops_and_polygons_survive_batch_flushes() {
    let n = 1001;
    let pts: Vec<[f32; 2]> = (0..n)
        .map(|i| {
            [
                i as f32 / n as f32 - 0.5,
                if i % 2 == 0 { -0.5 } else { 0.5 },
            ]
        })
        .collect();
    let mut c = ctx();
    c.state.polygon.cull = true;
    c.state.polygon.front_face = GL_CW;
    draw(&mut c, GL_TRIANGLE_STRIP, &pts, None);
    assert_eq!(
        probe(&c).triangles.len(),
        n - 2,
        "winding kept across flushes"
    );
    let mut c = ctx();
    draw(&mut c, GL_LINE_LOOP, &pts, None);
    let l = &probe(&c).lines;
    assert_eq!(l.len(), n);
    assert_eq!(
        l[n - 1].1.win,
        l[0].0.win,
        "the loop closes on its first vertex"
    );
    assert_eq!(
        l.iter().filter(|l| l.2 == 0).count(),
        1,
        "one stipple reset"
    );
    let big = ring(n);
    for (mode, want) in [(GL_TRIANGLE_FAN, n - 2), (GL_POLYGON, n - 2)] {
        let mut c = ctx();
        c.state.polygon.cull = true;
        draw(&mut c, mode, &big, None);
        assert_eq!(probe(&c).triangles.len(), want, "mode {mode:#x}");
    }
    let mut c = ctx();
    draw(&mut c, GL_LINE_STRIP, &pts, None);
    assert_eq!(probe(&c).lines.len(), n - 1);
    let mut c = ctx();
    draw(&mut c, GL_QUAD_STRIP, &pts, None);
    assert_eq!(probe(&c).triangles.len(), (n - 2) / 2 * 2);
}

#[test]
fn begin_end_errors() {
    let mut c = ctx();
    c.execute(C::Begin {
        mode: GL_POLYGON + 1,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
    c.execute(C::End);
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    c.execute(C::Begin { mode: GL_POINTS });
    c.execute(C::Begin { mode: GL_POINTS });
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    c.execute(C::Viewport {
        x: 0,
        y: 0,
        w: 1,
        h: 1,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    c.execute(C::End);
    assert_eq!(c.error.take(), None);
}

#[test]
fn rect_is_a_polygon() {
    let mut c = ctx();
    c.execute(C::Color {
        c: [0.0, 1.0, 0.0, 1.0],
    });
    c.execute(C::Rect {
        r: [-0.5, -0.5, 0.5, 0.5],
    });
    let t = &probe(&c).triangles;
    assert_eq!(t.len(), 2);
    assert_eq!(t[0][0].win[..2], [25.0, 25.0]);
    assert_eq!(t[0][1].win[..2], [75.0, 25.0]);
    assert_eq!(t[0][2].win[..2], [75.0, 75.0]);
    assert_eq!(t[1][2].win[..2], [25.0, 75.0]);
    assert_eq!(t[0][0].color, [0.0, 1.0, 0.0, 1.0]);
}

fn lit_point(c: &mut Context, n: [f32; 3], pos: [f32; 4]) -> ([f32; 4], [f32; 4]) {
    c.execute(C::Normal { n });
    c.execute(C::Begin { mode: GL_POINTS });
    c.execute(C::Vertex { v: pos });
    c.execute(C::End);
    let v = *probe(c).points.last().unwrap();
    (v.color, v.secondary)
}

fn assert_rgb(c: [f32; 4], want: [f32; 3]) {
    for k in 0..3 {
        assert_close(c[k], want[k]);
    }
}

#[test]
fn lighting_diffuse_ambient_specular_and_attenuation() {
    let mut c = ctx();
    c.state.lighting.enabled = true;
    c.state.lighting.lights[0].enabled = true;
    let origin = [0.0, 0.0, 0.0, 1.0];
    // Model ambient 0.2 * material ambient 0.2 + diffuse 0.8 * (n . l).
    let (col, sec) = lit_point(&mut c, [0.0, 0.0, 1.0], origin);
    assert_rgb(col, [0.84, 0.84, 0.84]);
    assert_eq!(col[3], 1.0);
    assert_eq!(sec, [0.0, 0.0, 0.0, 1.0]);
    let s = 3.0f32.sqrt() / 2.0;
    let (col, _) = lit_point(&mut c, [s, 0.0, 0.5], origin);
    assert_rgb(col, [0.44, 0.44, 0.44]);
    // Facing away: ambient only.
    let (col, _) = lit_point(&mut c, [0.0, 0.0, -1.0], origin);
    assert_rgb(col, [0.04, 0.04, 0.04]);
    // Separate specular with shininess 0: the specular term is 1 where n . l > 0.
    c.state.lighting.color_control = GL_SEPARATE_SPECULAR_COLOR;
    c.state.lighting.materials[0].specular = [1.0, 0.5, 0.25, 1.0];
    c.vertex.setup_dirty = true;
    let (col, sec) = lit_point(&mut c, [0.0, 0.0, 1.0], origin);
    assert_rgb(col, [0.84, 0.84, 0.84]);
    assert_rgb(sec, [1.0, 0.5, 0.25]);
    // Single colour: specular added to the primary colour, clamped.
    c.state.lighting.color_control = GL_SINGLE_COLOR;
    c.vertex.setup_dirty = true;
    let (col, sec) = lit_point(&mut c, [0.0, 0.0, 1.0], origin);
    assert_rgb(col, [1.0, 1.0, 1.0]);
    assert_rgb(sec, [0.0, 0.0, 0.0]);
    c.state.lighting.materials[0].specular = [0.0, 0.0, 0.0, 1.0];
    // A positional light at distance 2 with linear attenuation 1: diffuse halved.
    let l = &mut c.state.lighting.lights[0];
    l.position = [0.0, 0.0, 2.0, 1.0];
    l.constant_attenuation = 0.0;
    l.linear_attenuation = 1.0;
    c.vertex.setup_dirty = true;
    let (col, _) = lit_point(&mut c, [0.0, 0.0, 1.0], origin);
    assert_rgb(col, [0.44, 0.44, 0.44]);
    // A spot light pointing away: only the global ambient term.
    let l = &mut c.state.lighting.lights[0];
    l.spot_cutoff = 30.0;
    l.spot_direction = [0.0, 0.0, 1.0];
    c.vertex.setup_dirty = true;
    let (col, _) = lit_point(&mut c, [0.0, 0.0, 1.0], origin);
    assert_rgb(col, [0.04, 0.04, 0.04]);
}

#[test]
fn color_material_and_two_sided_lighting() {
    let mut c = ctx();
    c.state.lighting.enabled = true;
    c.state.lighting.lights[0].enabled = true;
    c.state.lighting.color_material = true;
    c.execute(C::Color {
        c: [0.5, 0.0, 0.25, 0.5],
    });
    // Ambient and diffuse follow the colour: 0.2 * 0.5 + 0.5 = 0.6 for red; alpha 0.5.
    let (col, _) = lit_point(&mut c, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]);
    assert_rgb(col, [0.6, 0.0, 0.3]);
    assert_close(col[3], 0.5);
    assert_eq!(c.state.lighting.materials[0].diffuse, [0.5, 0.0, 0.25, 0.5]);

    let mut c = ctx();
    c.state.lighting.enabled = true;
    c.state.lighting.lights[0].enabled = true;
    c.state.lighting.two_side = true;
    c.state.lighting.materials[1].emission = [0.0, 0.0, 0.5, 1.0];
    c.execute(C::Normal { n: [0.0, 0.0, 1.0] });
    // A clockwise (back-facing) triangle: the back colour uses the reversed normal and the
    // back material; a front-facing one the front colour.
    for (tri, want) in [
        ([[-0.5, -0.5], [0.0, 0.5], [0.5, -0.5]], [0.04, 0.04, 0.54]),
        ([[-0.5, -0.5], [0.5, -0.5], [0.0, 0.5]], [0.84, 0.84, 0.84]),
    ] {
        for flat in [false, true] {
            c.state.lighting.shade_model = if flat { GL_FLAT } else { GL_SMOOTH };
            c.vertex.setup_dirty = true;
            c.vertex.probe = Some(Probe::default());
            draw(&mut c, GL_TRIANGLES, &tri, None);
            let t = &probe(&c).triangles;
            assert_eq!(t.len(), 1);
            for v in &t[0] {
                assert_rgb(v.color, want);
            }
        }
    }
    // Clipped back faces too.
    c.vertex.probe = Some(Probe::default());
    draw(
        &mut c,
        GL_TRIANGLES,
        &[[-0.5, -0.5], [0.0, 0.5], [2.0, -0.5]],
        None,
    );
    let t = &probe(&c).triangles;
    assert!(!t.is_empty());
    for v in t.iter().flatten() {
        assert_rgb(v.color, [0.04, 0.04, 0.54]);
    }
}

#[test]
fn normals_are_transformed_by_the_inverse_transpose() {
    let mut c = ctx();
    c.state.lighting.enabled = true;
    c.state.lighting.lights[0].enabled = true;
    // Scale x by 2: the normal (1, 0, 1)/sqrt2 becomes (0.5, 0, 1) unnormalized...
    c.state.matrices.modelview.top_mut().0[0] = 2.0;
    c.state.transform.normalize = true;
    c.vertex.setup_dirty = true;
    let (col, _) = lit_point(&mut c, [1.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]);
    // ... normalized: n . l = 1 / sqrt(1.25).
    let d = 0.8 / 1.25f32.sqrt() + 0.04;
    assert_rgb(col, [d, d, d]);
}

#[test]
fn texture_coordinate_generation() {
    let mut c = ctx();
    let u = &mut c.state.texture.units[1];
    u.gen[0].enabled = true;
    u.gen[0].mode = GL_OBJECT_LINEAR;
    u.gen[0].object_plane = [1.0, 2.0, 3.0, 4.0];
    u.gen[1].enabled = true;
    u.gen[1].mode = GL_EYE_LINEAR;
    u.gen[1].eye_plane = [0.0, 0.0, -1.0, 0.0];
    u.gen[2].enabled = true;
    u.gen[2].mode = GL_NORMAL_MAP;
    c.state.matrices.modelview.top_mut().0[14] = -0.25; // translate z
    c.execute(C::Normal { n: [0.0, 0.0, 1.0] });
    c.execute(C::MultiTexCoord {
        target: GL_TEXTURE1,
        t: [9.0, 9.0, 9.0, 7.0],
    });
    c.execute(C::Begin { mode: GL_POINTS });
    c.execute(C::Vertex {
        v: [0.2, 0.1, -0.5, 1.0],
    });
    c.execute(C::End);
    let t = probe(&c).points[0].tex[1];
    assert_close(t[0], 2.9);
    assert_close(t[1], 0.75); // eye z = -0.75
    assert_close(t[2], 1.0);
    assert_eq!(t[3], 7.0, "q is not generated");
    // Sphere map: looking down -z at a normal facing the viewer reflects to (0, 0, 1).
    let mut c = ctx();
    for k in 0..2 {
        let g = &mut c.state.texture.units[0].gen[k];
        g.enabled = true;
        g.mode = GL_SPHERE_MAP;
    }
    c.execute(C::Begin { mode: GL_POINTS });
    c.execute(C::Vertex {
        v: [0.0, 0.0, -0.5, 1.0],
    });
    c.execute(C::End);
    let t = probe(&c).points[0].tex[0];
    assert_close(t[0], 0.5);
    assert_close(t[1], 0.5);
}

#[test]
fn point_size_is_clamped_to_min_and_max_without_attenuation() {
    // Spec 3.3: the derived size is clamped to [POINT_SIZE_MIN, POINT_SIZE_MAX] whatever the
    // attenuation coefficients, also the default (1, 0, 0) (piglit point-attenuation).
    for (size, min, max, want) in [
        (9.0, 1.0, 1.0, 1.0),
        (2.0, 5.0, 8.0, 5.0),
        (3.0, 1.0, 8.0, 3.0),
    ] {
        let mut c = ctx();
        c.execute(C::PointSize { size });
        c.execute(C::PointParameter {
            pname: GL_POINT_SIZE_MIN,
            params: crate::types::Params::F([min, 0.0, 0.0, 0.0]),
        });
        c.execute(C::PointParameter {
            pname: GL_POINT_SIZE_MAX,
            params: crate::types::Params::F([max, 0.0, 0.0, 0.0]),
        });
        draw(&mut c, GL_POINTS, &[[0.0, 0.0]], None);
        assert_eq!(probe(&c).points.len(), 1);
        assert_close(probe(&c).points[0].point_size, want);
    }
}

#[test]
fn point_attenuation_uses_the_eye_z_distance() {
    // As Mesa and piglit's point-attenuation: d = |z_e|, so a vertex off the eye's axis gets
    // the size of one on the axis at the same depth. Size 9 with attenuation (1, 0, 1) at
    // z_e = -2: 9 / sqrt(1 + 4); the Euclidean distance sqrt(8) would give 9 / sqrt(9) = 3.
    let mut c = ctx();
    c.execute(C::MatrixMode {
        mode: GL_PROJECTION,
    });
    c.execute(C::Ortho {
        l: -10.0,
        r: 10.0,
        b: -10.0,
        t: 10.0,
        n: -10.0,
        f: 10.0,
    });
    c.execute(C::PointSize { size: 9.0 });
    c.execute(C::PointParameter {
        pname: GL_POINT_DISTANCE_ATTENUATION,
        params: crate::types::Params::F([1.0, 0.0, 1.0, 0.0]),
    });
    c.execute(C::Begin { mode: GL_POINTS });
    for y in [0.0, -2.0] {
        c.execute(C::Vertex {
            v: [0.0, y, -2.0, 1.0],
        });
    }
    c.execute(C::End);
    let p = probe(&c);
    assert_eq!(p.points.len(), 2);
    for pt in &p.points {
        assert_close(pt.point_size, 9.0 / 5.0f32.sqrt());
    }
}
