//! Display-list tests: compile modes, nesting, deletion, names and stored unpack state.

use crate::command::Command as C;
use crate::enums::*;
use crate::error::GlError;
use crate::primitive::tests::{ctx, probe};
use crate::types::Reply;

fn point(x: f32) -> Vec<C> {
    vec![
        C::Begin { mode: GL_POINTS },
        C::Vertex {
            v: [x, 0.0, 0.0, 1.0],
        },
        C::End,
    ]
}

fn define(c: &mut crate::Context, list: u32, mode: u32, cmds: Vec<C>) {
    c.execute(C::NewList { list, mode });
    for cmd in cmds {
        c.execute(cmd);
    }
    c.execute(C::EndList);
}

#[test]
fn compile_stores_and_compile_and_execute_runs_once() {
    let mut c = ctx();
    define(&mut c, 1, GL_COMPILE, point(0.0));
    assert_eq!(probe(&c).points.len(), 0);
    c.execute(C::CallList { list: 1 });
    assert_eq!(probe(&c).points.len(), 1);
    define(&mut c, 2, GL_COMPILE_AND_EXECUTE, point(0.5));
    assert_eq!(
        probe(&c).points.len(),
        2,
        "executed exactly once while compiling"
    );
    c.execute(C::CallList { list: 2 });
    assert_eq!(probe(&c).points.len(), 3);
    assert_eq!(probe(&c).points[2].win[0], 75.0);
    // Queries are not compiled.
    c.execute(C::NewList {
        list: 3,
        mode: GL_COMPILE,
    });
    assert_eq!(c.lists.list_index(), 3);
    assert_eq!(c.lists.list_mode(), GL_COMPILE);
    assert_eq!(c.execute(C::IsList { list: 1 }), Reply::Bool(true));
    c.execute(C::EndList);
    assert_eq!(c.execute(C::IsList { list: 3 }), Reply::Bool(true));
    assert_eq!(c.lists.list_index(), 0);
}

#[test]
fn list_errors() {
    let mut c = ctx();
    c.execute(C::NewList {
        list: 0,
        mode: GL_COMPILE,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidValue));
    c.execute(C::NewList {
        list: 1,
        mode: GL_RENDER,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
    c.execute(C::EndList);
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    c.execute(C::NewList {
        list: 1,
        mode: GL_COMPILE,
    });
    c.execute(C::NewList {
        list: 2,
        mode: GL_COMPILE,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    c.execute(C::EndList);
    c.execute(C::GenLists { range: -1 });
    assert_eq!(c.error.take(), Some(GlError::InvalidValue));
    assert_eq!(c.execute(C::GenLists { range: i32::MAX }), Reply::Uint(0));
    assert_eq!(c.error.take(), Some(GlError::OutOfMemory));
    c.execute(C::DeleteLists { list: 1, range: -1 });
    assert_eq!(c.error.take(), Some(GlError::InvalidValue));
    // Errors of stored commands happen when the list executes.
    define(&mut c, 5, GL_COMPILE, vec![C::End]);
    assert_eq!(c.error.take(), None);
    c.execute(C::CallList { list: 5 });
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
}

#[test]
fn scalar_form_errors_follow_the_begin_end_rule_and_are_compiled() {
    // glLightModelf(GL_LIGHT_MODEL_AMBIENT, x) as the C ABI sends it (spec 2.14.2).
    let bad = C::ScalarFormError { material: false };
    let bad_material = C::ScalarFormError { material: true };
    let mut c = ctx();
    c.execute(bad.clone());
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
    // Between Begin and End the Begin/End rule wins, except for Material (allowed there).
    for (cmd, want) in [
        (bad.clone(), GlError::InvalidOperation),
        (bad_material.clone(), GlError::InvalidEnum),
    ] {
        c.execute(C::Begin { mode: GL_POINTS });
        c.execute(cmd);
        c.execute(C::End);
        assert_eq!(c.error.take(), Some(want));
    }
    // Compiled without an error; raised each time the list runs.
    define(&mut c, 7, GL_COMPILE, vec![bad.clone()]);
    assert_eq!(c.error.take(), None);
    c.execute(C::CallList { list: 7 });
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
    c.execute(C::Begin { mode: GL_POINTS });
    c.execute(C::CallList { list: 7 });
    c.execute(C::End);
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    define(&mut c, 8, GL_COMPILE_AND_EXECUTE, vec![bad]);
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
}

#[test]
fn nesting_is_limited_and_self_calls_terminate() {
    let mut c = ctx();
    // List 1 draws a point and calls itself: 64 levels deep, then the call is ignored.
    let mut cmds = point(0.0);
    cmds.push(C::CallList { list: 1 });
    define(&mut c, 1, GL_COMPILE, cmds);
    c.execute(C::CallList { list: 1 });
    assert_eq!(probe(&c).points.len(), 64);
    // CallLists with a base, skipping undefined names.
    define(&mut c, 11, GL_COMPILE, point(0.1));
    define(&mut c, 13, GL_COMPILE, point(0.3));
    c.execute(C::ListBase { base: 10 });
    c.execute(C::CallLists {
        lists: vec![1, 3, 2].into(),
    });
    let p = &probe(&c).points;
    assert_eq!(p.len(), 66);
    assert!((p[64].win[0] - 55.0).abs() < 1e-4);
    assert!((p[65].win[0] - 65.0).abs() < 1e-4);
}

#[test]
fn gen_and_delete_lists() {
    let mut c = ctx();
    assert_eq!(c.execute(C::GenLists { range: 3 }), Reply::Uint(1));
    assert_eq!(c.execute(C::GenLists { range: 0 }), Reply::Uint(0));
    assert_eq!(c.execute(C::IsList { list: 3 }), Reply::Bool(true));
    define(&mut c, 5, GL_COMPILE, point(0.0));
    // 4 is free but 2 names are needed: the range starts after 5.
    assert_eq!(c.execute(C::GenLists { range: 2 }), Reply::Uint(6));
    assert_eq!(c.execute(C::GenLists { range: 1 }), Reply::Uint(4));
    c.execute(C::DeleteLists { list: 2, range: 4 });
    for (l, want) in [(1, true), (2, false), (5, false), (6, true)] {
        assert_eq!(
            c.execute(C::IsList { list: l }),
            Reply::Bool(want),
            "list {l}"
        );
    }
    c.execute(C::CallList { list: 5 });
    assert_eq!(probe(&c).points.len(), 0, "a deleted list does nothing");
    // A list that deletes itself while running finishes its commands.
    let mut cmds = vec![C::CallList { list: 9 }];
    cmds.extend(point(0.0));
    define(&mut c, 8, GL_COMPILE, cmds);
    define(&mut c, 9, GL_COMPILE, vec![]);
    c.execute(C::CallList { list: 8 });
    assert_eq!(probe(&c).points.len(), 1);
}

#[test]
fn pixel_commands_keep_the_unpack_state_of_compile_time() {
    let mut c = ctx();
    c.state.unpack.alignment = 1;
    let pattern = c.client_pixels(vec![0; 128]);
    define(&mut c, 1, GL_COMPILE, vec![C::PolygonStipple { pattern }]);
    c.state.unpack.alignment = 8;
    let items = c.lists.get(1).unwrap().clone();
    match &items[0] {
        super::Item::Cmd(C::PolygonStipple { pattern }) => assert_eq!(pattern.unpack.alignment, 1),
        other => panic!("unexpected {other:?}"),
    }
    c.execute(C::CallList { list: 1 });
    assert_eq!(c.state.unpack.alignment, 8, "restored after the command");
}

#[test]
fn prebatched_runs_use_current_values_at_replay_and_leave_theirs_current() {
    let red = [1.0, 0.0, 0.0, 1.0];
    let green = [0.0, 1.0, 0.0, 1.0];
    let mut c = ctx();
    define(
        &mut c,
        1,
        GL_COMPILE,
        vec![
            C::Begin { mode: GL_POINTS },
            C::Vertex {
                v: [0.0, 0.0, 0.0, 1.0],
            },
            C::Color { c: red },
            C::Vertex {
                v: [0.5, 0.0, 0.0, 1.0],
            },
            C::Normal { n: [1.0, 0.0, 0.0] },
            C::MultiTexCoord {
                target: GL_TEXTURE1,
                t: [0.5, 0.5, 0.0, 1.0],
            },
            C::Vertex {
                v: [-0.5, 0.0, 0.0, 1.0],
            },
            C::End,
        ],
    );
    assert!(matches!(c.lists.get(1).unwrap()[0], super::Item::Prim(_)));
    c.execute(C::Color { c: green });
    c.execute(C::TexCoord {
        unit: 0,
        t: [0.25, 0.0, 0.0, 1.0],
    });
    c.execute(C::CallList { list: 1 });
    let p = &probe(&c).points;
    assert_eq!(p.len(), 3);
    assert_eq!(p[0].color, green);
    assert_eq!(p[1].color, red);
    assert_eq!(p[2].color, red);
    assert_eq!(p[2].win[0], 25.0);
    assert_eq!(p[1].tex[1], [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(p[2].tex[1], [0.5, 0.5, 0.0, 1.0]);
    assert!(p.iter().all(|v| v.tex[0] == [0.25, 0.0, 0.0, 1.0]));
    let cur = &c.state.current;
    assert_eq!(cur.color, red);
    assert_eq!(cur.normal, [1.0, 0.0, 0.0]);
    assert_eq!(cur.tex_coords[0], [0.25, 0.0, 0.0, 1.0]);
    assert_eq!(cur.tex_coords[1], [0.5, 0.5, 0.0, 1.0]);
    // Called inside Begin/End the run's Begin is an error, its vertices join the outer pair.
    c.execute(C::Begin { mode: GL_POINTS });
    c.execute(C::CallList { list: 1 });
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    assert_eq!(c.error.take(), None);
}

#[test]
fn array_draws_keep_the_array_layout_of_compile_time() {
    use crate::types::ArrayKind;
    let mut c = ctx();
    c.state.arrays.vertex.enabled = true;
    c.state.arrays.vertex.size = 2;
    let bytes: Vec<u8> = [0.5f32, 0.5].iter().flat_map(|x| x.to_ne_bytes()).collect();
    let arrays = c.client_array_data(0, 1, vec![(ArrayKind::Vertex, bytes)]);
    define(
        &mut c,
        1,
        GL_COMPILE,
        vec![C::DrawArrays {
            mode: GL_POINTS,
            first: 0,
            count: 1,
            arrays,
        }],
    );
    c.state.arrays.vertex.size = 4;
    c.state.arrays.vertex.ty = GL_SHORT;
    c.execute(C::CallList { list: 1 });
    let p = &probe(&c).points;
    assert_eq!(p.len(), 1);
    assert_eq!(p[0].win[..2], [75.0, 75.0]);
    assert_eq!(c.state.arrays.vertex.ty, GL_SHORT, "restored");
}

/// Whether `d` and `l` hold the same quads: display lists split GL_QUADS along q1-q3 (as
/// Mesa's compiled quads are drawn), direct execution of an unclipped quad along q0-q2, so
/// each pair of triangles is compared as the set of its four corners.
fn same_quads<T: PartialEq + Copy>(d: &[[T; 3]], l: &[[T; 3]]) -> bool {
    let corners = |pair: &[[T; 3]]| {
        let mut c: Vec<T> = Vec::new();
        for v in pair.iter().flatten() {
            if !c.contains(v) {
                c.push(*v);
            }
        }
        c
    };
    d.len() == l.len()
        && d.len().is_multiple_of(2)
        && d.chunks(2).zip(l.chunks(2)).all(|(a, b)| {
            let (a, b) = (corners(a), corners(b));
            a.len() == b.len() && a.iter().all(|v| b.contains(v))
        })
}

/// The same multiset of line segments, whatever their order and stipple counters (the two
/// quad splits give a quad's outline edges in different orders).
fn same_segments<T: PartialEq + Copy>(d: &[(T, T, u32)], l: &[(T, T, u32)]) -> bool {
    let mut rest: Vec<(T, T)> = l.iter().map(|s| (s.0, s.1)).collect();
    d.len() == l.len()
        && d.iter()
            .all(|s| match rest.iter().position(|r| *r == (s.0, s.1)) {
                Some(k) => {
                    rest.swap_remove(k);
                    true
                }
                None => false,
            })
}

/// Runs longer than a batch are replayed a batch at a time: every mode gives the same
/// primitives (positions, colours, edge flags, strip parity) as the commands executed
/// directly, with the colour first set in the middle of the run and an edge flag later.
#[test]
fn long_prebatched_runs_equal_direct_execution() {
    // The ten modes are the enums 0 (GL_POINTS) to 9 (GL_POLYGON).
    for mode in GL_POINTS..=GL_POLYGON {
        let n = 1203;
        let mut cmds = vec![C::Begin { mode }];
        for i in 0..n {
            if i >= 700 {
                cmds.push(C::Color {
                    c: [(i % 7) as f32 / 7.0, 0.5, (i % 3) as f32 / 3.0, 1.0],
                });
            }
            if i == 901 {
                cmds.push(C::EdgeFlag { flag: false });
            }
            let a = i as f32 * 0.37;
            let r = 0.2 + (i % 5) as f32 * 0.15;
            cmds.push(C::Vertex {
                v: [r * a.cos(), r * a.sin(), 0.0, 1.0],
            });
        }
        cmds.push(C::End);
        let start = [0.25, 0.75, 0.5, 1.0];
        let mut direct = ctx();
        direct.execute(C::Color { c: start });
        for cmd in cmds.iter().cloned() {
            direct.execute(cmd);
        }
        let mut listed = ctx();
        define(&mut listed, 1, GL_COMPILE, cmds);
        assert!(matches!(
            listed.lists.get(1).unwrap()[0],
            super::Item::Prim(_)
        ));
        listed.execute(C::Color { c: start });
        listed.execute(C::CallList { list: 1 });
        let (d, l) = (probe(&direct), probe(&listed));
        assert!(
            d.points.len() + d.lines.len() + d.triangles.len() > 0,
            "mode {mode:#x}"
        );
        assert_eq!(d.points, l.points, "mode {mode:#x}");
        assert_eq!(d.lines, l.lines, "mode {mode:#x}");
        if mode == GL_QUADS {
            assert!(same_quads(&d.triangles, &l.triangles), "mode {mode:#x}");
        } else {
            assert_eq!(d.triangles, l.triangles, "mode {mode:#x}");
        }
        assert_eq!(direct.state.current.color, listed.state.current.color);
    }
}

/// A mesh compiled as points, lines or triangles that names each vertex several times is
/// replayed through its distinct vertices (`lists::dedup`), and gives the same primitives as
/// the commands executed directly: lit and unlit, with per-vertex colours, normals and edge
/// flags, a texture coordinate the run never sets (current at replay), in GL_FILL and
/// GL_LINE polygon mode, and in feedback mode. Runs that set a value after their first
/// vertex, and GL_QUADS, keep the plain replay.
#[test]
fn meshes_replay_through_their_distinct_vertices() {
    let grid = |i: u32| {
        let (x, y) = ((i % 9) as f32, (i / 9) as f32);
        [x * 0.2 - 0.8, y * 0.2 - 0.8, 0.1 * (x - y), 1.0]
    };
    let mut idx = Vec::new();
    for y in 0..8 {
        for x in 0..8 {
            let a = y * 9 + x;
            idx.extend([a, a + 1, a + 10, a, a + 10, a + 9]);
        }
    }
    let mesh = |mode: u32, late: bool| {
        let mut cmds = vec![C::Begin { mode }];
        for (k, &i) in idx.iter().enumerate() {
            if !late || k > 0 {
                cmds.push(C::Color {
                    c: [(i % 5) as f32 / 4.0, (i % 3) as f32 / 2.0, 0.5, 1.0],
                });
            }
            cmds.push(C::Normal {
                n: [(i % 4) as f32 * 0.3, 0.6, 0.7],
            });
            cmds.push(C::EdgeFlag { flag: i % 7 != 0 });
            cmds.push(C::Vertex { v: grid(i) });
        }
        cmds.push(C::End);
        cmds
    };
    let states: [&[C]; 4] = [
        &[],
        &[C::Enable { cap: GL_LIGHTING }, C::Enable { cap: GL_LIGHT0 }],
        &[C::PolygonMode {
            face: GL_FRONT_AND_BACK,
            mode: GL_LINE,
        }],
        &[
            C::FeedbackBuffer {
                size: 1 << 16,
                kind: GL_3D_COLOR,
            },
            C::RenderMode { mode: GL_FEEDBACK },
        ],
    ];
    for mode in [GL_POINTS, GL_LINES, GL_TRIANGLES, GL_QUADS] {
        for late in [false, true] {
            for state in states {
                let setup = |c: &mut crate::Context| {
                    for cmd in state {
                        c.execute(cmd.clone());
                    }
                    c.execute(C::TexCoord {
                        unit: 0,
                        t: [0.25, 0.5, 0.0, 1.0],
                    });
                };
                let mut direct = ctx();
                setup(&mut direct);
                for cmd in mesh(mode, late) {
                    direct.execute(cmd);
                }
                let mut listed = ctx();
                define(&mut listed, 1, GL_COMPILE, mesh(mode, late));
                let items = listed.lists.get(1).unwrap();
                let super::Item::Prim(run) = &items[0] else {
                    panic!("not pre-batched");
                };
                let shared = run.is_shared();
                assert_eq!(
                    shared,
                    mode != GL_QUADS && !late,
                    "mode {mode:#x} late {late}"
                );
                setup(&mut listed);
                listed.execute(C::CallList { list: 1 });
                // Open GL_QUADS pairs (vertex::quad_run) are drawn at the next command.
                direct.execute(C::Flush);
                listed.execute(C::Flush);
                let (d, l) = (probe(&direct), probe(&listed));
                let what = format!("mode {mode:#x} late {late} state {state:?}");
                assert_eq!(d.points, l.points, "{what}");
                if mode == GL_QUADS {
                    assert!(same_segments(&d.lines, &l.lines), "{what}");
                    assert!(same_quads(&d.triangles, &l.triangles), "{what}");
                } else {
                    assert_eq!(d.lines, l.lines, "{what}");
                    assert_eq!(d.triangles, l.triangles, "{what}");
                }
                let count = d.points.len() + d.lines.len() + d.triangles.len();
                if direct.vertex.render_mode == GL_FEEDBACK {
                    let end = |c: &mut crate::Context| c.execute(C::RenderMode { mode: GL_RENDER });
                    let (fd, fl) = (end(&mut direct), end(&mut listed));
                    // Feedback gets each quad as one polygon either way.
                    assert_eq!(fd, fl, "{what}");
                    assert!(!matches!(fd, Reply::Feedback { count: 0, .. }), "{what}");
                } else {
                    assert!(count > 0, "{what}");
                }
                assert_eq!(direct.state.current.color, listed.state.current.color);
                assert_eq!(direct.state.current.normal, listed.state.current.normal);
            }
        }
    }
}
