//! EvalMesh1/2 and EvalPoint1/2 against the EvalCoord loops spec 5.1 defines them by, compared
//! through feedback (window coordinates, colour and texture coordinates of every vertex), the
//! exact grid end points, and the errors.

use super::super::mesh::grid_value;
use super::{ctx, enable, feedback, map1, map2, prim};
use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;

/// A cubic curve with a colour map and a 1-D texture map, grid of 7 segments over [-0.2, 1.1].
fn curve_scene(c: &mut Context) {
    map1(
        c,
        GL_MAP1_VERTEX_4,
        [-0.5, 1.5],
        &[
            -0.9, -0.8, 0.1, 1.0, -0.6, 1.8, 0.0, 2.0, 0.4, -0.9, -0.3, 1.0, 0.9, 0.7, 0.5, 1.0,
        ],
    );
    map1(
        c,
        GL_MAP1_COLOR_4,
        [0.0, 1.0],
        &[1.0, 0.0, 0.0, 1.0, 0.0, 0.5, 1.0, 0.5],
    );
    map1(c, GL_MAP1_TEXTURE_COORD_1, [0.0, 2.0], &[0.0, 4.0, 1.0]);
    for cap in [GL_MAP1_VERTEX_4, GL_MAP1_COLOR_4, GL_MAP1_TEXTURE_COORD_1] {
        enable(c, cap);
    }
    c.execute(C::MapGrid1 {
        n: 7,
        u1: -0.2,
        u2: 1.1,
    });
}

fn grid(i: i32, n: i32, a: f64, b: f64) -> f64 {
    grid_value(i, n, a, b)
}

#[test]
fn grid_ends_are_exact() {
    // 3 * ((0.3 - 0.1) / 3) + 0.1 is not 0.3 in f64: the end point must be anyway.
    assert_ne!(3.0 * ((0.3 - 0.1) / 3.0) + 0.1, 0.3);
    assert_eq!(grid_value(3, 3, 0.1, 0.3), 0.3);
    assert_eq!(grid_value(0, 3, 0.1, 0.3), 0.1);
    assert_eq!(grid_value(1, 4, 0.0, 1.0), 0.25);
    // Positions outside [0, n] extrapolate.
    assert_eq!(grid_value(-1, 4, 0.0, 1.0), -0.25);
    assert_eq!(grid_value(6, 4, 0.0, 1.0), 1.5);
}

#[test]
fn eval_mesh1_is_the_eval_coord_loop() {
    for (mode, prim) in [(GL_LINE, GL_LINE_STRIP), (GL_POINT, GL_POINTS)] {
        let mut c = ctx();
        curve_scene(&mut c);
        let mesh = feedback(&mut c, |c| {
            c.execute(C::EvalMesh1 {
                mode,
                i1: -1,
                i2: 8,
            })
        });
        let coords = feedback(&mut c, |c| {
            c.execute(C::Begin { mode: prim });
            for i in -1..=8 {
                c.execute(C::EvalCoord1 {
                    u: grid(i, 7, -0.2, 1.1),
                });
            }
            c.execute(C::End);
        });
        let points = feedback(&mut c, |c| {
            c.execute(C::Begin { mode: prim });
            for i in -1..=8 {
                c.execute(C::EvalPoint1 { i });
            }
            c.execute(C::End);
        });
        assert!(mesh.len() > 10 * 12, "{}", mesh.len());
        assert_eq!(mesh, coords);
        assert_eq!(mesh, points);
        assert_eq!(c.error.take(), None);
    }
}

/// A bicubic-by-quadratic patch with colour and 2-D texture maps on a 5 x 3 grid.
fn surface_scene(c: &mut Context) {
    let mut pts = Vec::new();
    for j in 0..3 {
        for i in 0..4 {
            let (x, y) = (i as f64 / 3.0 * 1.6 - 0.8, j as f64 / 2.0 * 1.6 - 0.8);
            pts.extend([x, y, ((i * 3 + j) % 5) as f64 * 0.2 - 0.4]);
        }
    }
    map2(c, GL_MAP2_VERTEX_3, [0.0, 1.0, -1.0, 1.0], [4, 3], &pts);
    map2(
        c,
        GL_MAP2_COLOR_4,
        [0.0, 1.0, 0.0, 1.0],
        [2, 2],
        &[
            1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.5,
        ],
    );
    map2(
        c,
        GL_MAP2_TEXTURE_COORD_2,
        [0.0, 1.0, 0.0, 1.0],
        [2, 2],
        &[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0],
    );
    for cap in [GL_MAP2_VERTEX_3, GL_MAP2_COLOR_4, GL_MAP2_TEXTURE_COORD_2] {
        enable(c, cap);
    }
    c.execute(C::MapGrid2 {
        un: 5,
        u1: 0.1,
        u2: 0.9,
        vn: 3,
        v1: -0.7,
        v2: 0.6,
    });
}

fn coord2(c: &mut Context, i: i32, j: i32) {
    c.execute(C::EvalCoord2 {
        u: grid(i, 5, 0.1, 0.9),
        v: grid(j, 3, -0.7, 0.6),
    });
}

#[test]
fn eval_mesh2_is_the_eval_coord_loops() {
    let (p1, p2, q1, q2) = (0, 5, 1, 3);
    let mut c = ctx();
    surface_scene(&mut c);
    let run = |c: &mut Context, mode| {
        feedback(c, |c| {
            c.execute(C::EvalMesh2 {
                mode,
                i1: p1,
                i2: p2,
                j1: q1,
                j2: q2,
            })
        })
    };
    // FILL: one QUAD_STRIP per row.
    let fill = run(&mut c, GL_FILL);
    let want = feedback(&mut c, |c| {
        for i in q1..q2 {
            prim(c, GL_QUAD_STRIP, |c| {
                for j in p1..=p2 {
                    coord2(c, j, i);
                    coord2(c, j, i + 1);
                }
            });
        }
    });
    assert_eq!(fill, want);
    let polygons = fill
        .iter()
        .filter(|&&x| x == GL_POLYGON_TOKEN as f32)
        .count();
    assert!(polygons >= 2 * 5, "{polygons} polygons");
    // LINE: strips along u for every v, then along v for every u.
    let line = run(&mut c, GL_LINE);
    let want = feedback(&mut c, |c| {
        for i in q1..=q2 {
            prim(c, GL_LINE_STRIP, |c| {
                (p1..=p2).for_each(|j| coord2(c, j, i))
            });
        }
        for i in p1..=p2 {
            prim(c, GL_LINE_STRIP, |c| {
                (q1..=q2).for_each(|j| coord2(c, i, j))
            });
        }
    });
    assert_eq!(line, want);
    // POINT: one POINTS primitive, and EvalPoint2 is EvalCoord2 of the grid value.
    let point = run(&mut c, GL_POINT);
    let want = feedback(&mut c, |c| {
        c.execute(C::Begin { mode: GL_POINTS });
        for i in q1..=q2 {
            for j in p1..=p2 {
                coord2(c, j, i);
            }
        }
        c.execute(C::End);
    });
    let by_point = feedback(&mut c, |c| {
        c.execute(C::Begin { mode: GL_POINTS });
        for i in q1..=q2 {
            for j in p1..=p2 {
                c.execute(C::EvalPoint2 { i: j, j: i });
            }
        }
        c.execute(C::End);
    });
    assert_eq!(point, want);
    assert_eq!(point, by_point);
    assert_eq!(point.len(), 6 * 3 * 13);
    assert_eq!(c.error.take(), None);
}

#[test]
fn mesh_vertices_are_the_evaluated_ones() {
    // A flat patch x = 2u - 1, y = 2v - 1 on a 4 x 2 grid over the whole domain: the POINT
    // mesh's window coordinates are the grid's image in the 100 x 100 viewport.
    let mut c = ctx();
    map2(
        &mut c,
        GL_MAP2_VERTEX_3,
        [0.0, 1.0, 0.0, 1.0],
        [2, 2],
        &[
            -1.0, -1.0, 0.0, 1.0, -1.0, 0.0, -1.0, 1.0, 0.0, 1.0, 1.0, 0.0,
        ],
    );
    enable(&mut c, GL_MAP2_VERTEX_3);
    c.execute(C::MapGrid2 {
        un: 4,
        u1: 0.0,
        u2: 1.0,
        vn: 2,
        v1: 0.0,
        v2: 1.0,
    });
    let data = feedback(&mut c, |c| {
        c.execute(C::EvalMesh2 {
            mode: GL_POINT,
            i1: 0,
            i2: 4,
            j1: 0,
            j2: 2,
        })
    });
    let xy: Vec<[f32; 2]> = data.chunks(13).map(|p| [p[1], p[2]]).collect();
    let want: Vec<[f32; 2]> = (0..=2)
        .flat_map(|j| (0..=4).map(move |i| [i as f32 * 25.0, j as f32 * 50.0]))
        .collect();
    assert_eq!(xy, want);
}

#[test]
fn mesh_errors() {
    let mut c = ctx();
    curve_scene(&mut c);
    surface_scene(&mut c);
    c.execute(C::EvalMesh1 {
        mode: GL_FILL,
        i1: 0,
        i2: 1,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
    c.execute(C::EvalMesh2 {
        mode: GL_LINE_STRIP,
        i1: 0,
        i2: 1,
        j1: 0,
        j2: 1,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
    // The mode is checked even when no vertex map is enabled.
    c.execute(C::Disable {
        cap: GL_MAP1_VERTEX_4,
    });
    c.execute(C::EvalMesh1 {
        mode: GL_POLYGON,
        i1: 0,
        i2: 1,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
    // Inside Begin/End EvalMesh is an error; EvalCoord and EvalPoint are not.
    let data = feedback(&mut c, |c| {
        c.execute(C::Begin { mode: GL_POINTS });
        c.execute(C::EvalMesh2 {
            mode: GL_FILL,
            i1: 0,
            i2: 1,
            j1: 0,
            j2: 1,
        });
        assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
        c.execute(C::EvalPoint2 { i: 1, j: 1 });
        c.execute(C::EvalCoord2 { u: 0.5, v: 0.0 });
        c.execute(C::End);
    });
    assert_eq!(data.len(), 2 * 13);
    assert_eq!(c.error.take(), None);
    // MapGrid's counts must be positive.
    c.execute(C::MapGrid2 {
        un: 0,
        u1: 0.0,
        u2: 1.0,
        vn: 1,
        v1: 0.0,
        v2: 1.0,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidValue));
    assert_eq!(c.state.eval.grid2_segments, [5, 3]);
    // Empty ranges draw nothing.
    let data = feedback(&mut c, |c| {
        c.execute(C::EvalMesh2 {
            mode: GL_FILL,
            i1: 0,
            i2: 5,
            j1: 2,
            j2: 2,
        });
        c.execute(C::EvalMesh2 {
            mode: GL_LINE,
            i1: 3,
            i2: 2,
            j1: 2,
            j2: 1,
        });
    });
    assert!(data.is_empty(), "{data:?}");
}
