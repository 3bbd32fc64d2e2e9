//! Tests of vertex arrays, the raster position, feedback and selection.

use crate::command::Command as C;
use crate::enums::*;
use crate::error::GlError;
use crate::primitive::tests::{ctx, draw, probe};
use crate::types::{ArrayKind, ClientArrays, Indices, Reply};

fn f32_bytes(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_ne_bytes()).collect()
}

#[test]
fn draw_arrays_decodes_types_and_normalizes_colours() {
    let mut c = ctx();
    let a = &mut c.state.arrays;
    a.vertex.enabled = true;
    a.vertex.size = 2;
    a.vertex.ty = GL_SHORT;
    a.color.enabled = true;
    a.color.size = 3;
    a.color.ty = GL_UNSIGNED_BYTE;
    a.tex_coord[1].enabled = true;
    a.tex_coord[1].size = 1;
    a.tex_coord[1].ty = GL_DOUBLE;
    // Elements 2, 3, 4 copied (first = 2): shorts (x, y).
    let verts: Vec<u8> = [0i16, 0, 1, 0, 0, 1]
        .iter()
        .flat_map(|x| x.to_ne_bytes())
        .collect();
    let colors = vec![255u8, 0, 51, 0, 255, 0, 0, 0, 255];
    let tex: Vec<u8> = [0.25f64, 0.5, 0.75]
        .iter()
        .flat_map(|x| x.to_ne_bytes())
        .collect();
    let arrays = c.client_array_data(
        2,
        3,
        vec![
            (ArrayKind::Vertex, verts),
            (ArrayKind::Color, colors),
            (ArrayKind::TexCoord(1), tex),
        ],
    );
    c.execute(C::Color {
        c: [0.5, 0.5, 0.5, 0.5],
    });
    c.execute(C::DrawArrays {
        mode: GL_POINTS,
        first: 2,
        count: 3,
        arrays,
    });
    let p = &probe(&c).points;
    assert_eq!(p.len(), 3);
    assert_eq!(p[0].win[..2], [50.0, 50.0]);
    assert_eq!(p[1].win[..2], [100.0, 50.0]);
    assert_eq!(p[2].win[..2], [50.0, 100.0]);
    assert_eq!(p[0].color, [1.0, 0.0, 0.2, 1.0]);
    assert_eq!(p[2].color, [0.0, 0.0, 1.0, 1.0]);
    assert_eq!(p[1].tex[1], [0.5, 0.0, 0.0, 1.0]);
    // Current values are left as they were (as Mesa does).
    assert_eq!(c.state.current.color, [0.5, 0.5, 0.5, 0.5]);
}

#[test]
fn signed_colour_normalization_and_errors() {
    let mut c = ctx();
    let a = &mut c.state.arrays;
    a.vertex.enabled = true;
    a.vertex.size = 3;
    a.color.enabled = true;
    a.color.size = 4;
    a.color.ty = GL_BYTE;
    let arrays = c.client_array_data(
        0,
        1,
        vec![
            (ArrayKind::Vertex, f32_bytes(&[0.0, 0.0, 0.0])),
            (ArrayKind::Color, vec![127u8, 0x80, 0, 127]),
        ],
    );
    c.execute(C::DrawElements {
        mode: GL_POINTS,
        count: 1,
        indices: Indices::Client(vec![0].into()),
        arrays: arrays.clone(),
    });
    let col = probe(&c).points[0].color;
    assert_eq!(col[0], 1.0);
    assert_eq!(col[1], 0.0); // -1 clamped
    assert!((col[2] - 1.0 / 255.0).abs() < 1e-6);
    c.execute(C::DrawArrays {
        mode: GL_POINTS,
        first: 0,
        count: -1,
        arrays: arrays.clone(),
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidValue));
    c.execute(C::DrawArrays {
        mode: 0x77,
        first: 0,
        count: 1,
        arrays: arrays.clone(),
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
    c.execute(C::Begin { mode: GL_POINTS });
    c.execute(C::DrawArrays {
        mode: GL_POINTS,
        first: 0,
        count: 1,
        arrays,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
}

#[test]
fn array_element_sets_current_values_and_appends_vertices() {
    let mut c = ctx();
    let a = &mut c.state.arrays;
    a.vertex.enabled = true;
    a.vertex.size = 2;
    a.normal.enabled = true;
    a.normal.ty = GL_SHORT;
    a.edge_flag.enabled = true;
    let arrays = |c: &crate::Context, i: i32| {
        c.client_array_data(
            i,
            1,
            vec![
                (ArrayKind::Vertex, f32_bytes(&[i as f32 * 0.1, 0.0])),
                (
                    ArrayKind::Normal,
                    [0i16, 32767, 0]
                        .iter()
                        .flat_map(|x| x.to_ne_bytes())
                        .collect(),
                ),
                (ArrayKind::EdgeFlag, vec![0]),
            ],
        )
    };
    c.execute(C::Begin { mode: GL_POINTS });
    for i in 0..3 {
        let arrays = arrays(&c, i);
        c.execute(C::ArrayElement { i, arrays });
    }
    c.execute(C::End);
    let p = &probe(&c).points;
    assert_eq!(p.len(), 3);
    assert!((p[2].win[0] - 60.0).abs() < 1e-4);
    // Table 2.9: a signed short c maps to (2c + 1) / (2^16 - 1).
    let e = 1.0 / 65535.0;
    assert_eq!(c.state.current.normal, [e, 1.0, e]);
    assert!(!c.state.current.edge_flag);
}

#[test]
fn raster_pos_transforms_clips_and_records_current_values() {
    let mut c = ctx();
    c.execute(C::Color {
        c: [0.2, 0.4, 0.6, 2.0],
    });
    c.execute(C::TexCoord {
        unit: 0,
        t: [0.5, 0.25, 0.0, 1.0],
    });
    c.execute(C::RasterPos {
        v: [0.5, 0.0, 0.0, 1.0],
    });
    let cur = &c.state.current;
    assert!(cur.raster_valid);
    assert_eq!(cur.raster_pos, [75.0, 50.0, 0.5, 1.0]);
    assert_eq!(cur.raster_color, [0.2, 0.4, 0.6, 1.0]);
    assert_eq!(cur.raster_tex_coords[0], [0.5, 0.25, 0.0, 1.0]);
    assert_eq!(cur.raster_distance, 0.5);
    c.execute(C::RasterPos {
        v: [1.5, 0.0, 0.0, 1.0],
    });
    assert!(!c.state.current.raster_valid);
    c.execute(C::WindowPos { v: [3.0, 4.0, 0.5] });
    let cur = &c.state.current;
    assert!(cur.raster_valid);
    assert_eq!(cur.raster_pos, [3.0, 4.0, 0.5, 1.0]);
}

#[test]
fn feedback_writes_tokens_and_vertices() {
    let mut c = ctx();
    c.execute(C::RenderMode { mode: GL_FEEDBACK });
    assert_eq!(
        c.error.take(),
        Some(GlError::InvalidOperation),
        "no buffer yet"
    );
    c.execute(C::FeedbackBuffer {
        size: 100,
        kind: GL_3D_COLOR,
    });
    assert_eq!(
        c.execute(C::RenderMode { mode: GL_FEEDBACK }),
        Reply::Int(0)
    );
    c.execute(C::Color {
        c: [1.0, 0.0, 0.0, 1.0],
    });
    draw(
        &mut c,
        GL_TRIANGLES,
        &[[-0.5, -0.5], [0.5, -0.5], [0.0, 0.5]],
        None,
    );
    c.execute(C::PassThrough { token: 7.0 });
    draw(
        &mut c,
        GL_LINE_STRIP,
        &[[-1.0, 0.0], [0.0, 0.0], [1.0, 0.0]],
        None,
    );
    let Reply::Feedback { count, data } = c.execute(C::RenderMode { mode: GL_RENDER }) else {
        panic!("feedback reply expected");
    };
    let red = [1.0, 0.0, 0.0, 1.0];
    let v = |x: f32, y: f32| [x, y, 0.5, red[0], red[1], red[2], red[3]];
    let mut want = vec![GL_POLYGON_TOKEN as f32, 3.0];
    want.extend(v(25.0, 25.0));
    want.extend(v(75.0, 25.0));
    want.extend(v(50.0, 75.0));
    want.extend([GL_PASS_THROUGH_TOKEN as f32, 7.0]);
    want.push(GL_LINE_RESET_TOKEN as f32);
    want.extend(v(0.0, 50.0));
    want.extend(v(50.0, 50.0));
    want.push(GL_LINE_TOKEN as f32);
    want.extend(v(50.0, 50.0));
    want.extend(v(100.0, 50.0));
    assert_eq!(data, want);
    assert_eq!(count as usize, want.len());
    assert!(probe(&c).triangles.is_empty(), "nothing rendered");

    // Overflow: RenderMode returns -1, the buffer holds what fit.
    c.execute(C::FeedbackBuffer {
        size: 4,
        kind: GL_4D_COLOR_TEXTURE,
    });
    c.execute(C::RenderMode { mode: GL_FEEDBACK });
    c.execute(C::FeedbackBuffer {
        size: 4,
        kind: GL_2D,
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    draw(&mut c, GL_POINTS, &[[0.0, 0.0]], None);
    let r = c.execute(C::RenderMode { mode: GL_RENDER });
    assert_eq!(
        r,
        Reply::Feedback {
            count: -1,
            data: vec![GL_POINT_TOKEN as f32, 50.0, 50.0, 0.5]
        }
    );
    c.execute(C::FeedbackBuffer { size: 4, kind: 0 });
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
}

#[test]
fn selection_records_hits_with_depth_range_and_names() {
    let mut c = ctx();
    c.execute(C::SelectBuffer { size: 64 });
    c.execute(C::RenderMode { mode: GL_SELECT });
    c.execute(C::InitNames);
    c.execute(C::PushName { name: 1 });
    // A hit: a line from z=-1 to z=0 (window depth 0 to 0.5).
    c.execute(C::Begin { mode: GL_LINES });
    c.execute(C::Vertex {
        v: [0.0, 0.0, -1.0, 1.0],
    });
    c.execute(C::Vertex {
        v: [0.5, 0.0, 0.0, 1.0],
    });
    c.execute(C::End);
    c.execute(C::LoadName { name: 2 });
    // No hit: outside.
    draw(&mut c, GL_POINTS, &[[3.0, 0.0]], None);
    c.execute(C::PushName { name: 5 });
    // A culled polygon gives no hit; an unculled one does (whatever the polygon mode).
    c.state.polygon.cull = true;
    c.state.polygon.mode = [GL_POINT, GL_POINT];
    c.vertex.setup_dirty = true;
    draw(
        &mut c,
        GL_TRIANGLES,
        &[[-0.5, -0.5], [0.0, 0.5], [0.5, -0.5]],
        None,
    );
    c.execute(C::PopName);
    draw(
        &mut c,
        GL_TRIANGLES,
        &[[-0.5, -0.5], [0.5, -0.5], [0.0, 0.5]],
        None,
    );
    c.execute(C::PopName);
    c.execute(C::PopName);
    assert_eq!(c.error.take(), Some(GlError::StackUnderflow));
    c.execute(C::LoadName { name: 9 });
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    let r = c.execute(C::RenderMode { mode: GL_RENDER });
    let half = (0.5f64 * 4_294_967_295.0).round() as u32;
    assert_eq!(
        r,
        Reply::Select {
            count: 2,
            data: vec![1, 0, half, 1, 1, half, half, 2]
        }
    );
    // Overflow.
    c.execute(C::SelectBuffer { size: 2 });
    c.execute(C::RenderMode { mode: GL_SELECT });
    c.execute(C::SelectBuffer { size: 2 });
    assert_eq!(c.error.take(), Some(GlError::InvalidOperation));
    c.execute(C::PushName { name: 3 });
    draw(&mut c, GL_POINTS, &[[0.0, 0.0]], None);
    let r = c.execute(C::RenderMode { mode: GL_RENDER });
    assert_eq!(
        r,
        Reply::Select {
            count: -1,
            data: vec![1, half]
        }
    );
    // Name stack commands outside selection mode have no effect and no error.
    c.execute(C::PopName);
    assert_eq!(c.error.take(), None);
}

#[test]
fn name_stack_overflow() {
    let mut c = ctx();
    c.execute(C::SelectBuffer { size: 8 });
    c.execute(C::RenderMode { mode: GL_SELECT });
    for i in 0..64 {
        c.execute(C::PushName { name: i });
    }
    assert_eq!(c.error.take(), None);
    c.execute(C::PushName { name: 64 });
    assert_eq!(c.error.take(), Some(GlError::StackOverflow));
    assert_eq!(c.vertex.name_stack_depth(), 64);
}

#[test]
fn arrays_and_indices_from_buffer_objects() {
    let mut c = ctx();
    c.execute(C::BindBuffer {
        target: GL_ARRAY_BUFFER,
        buffer: 7,
    });
    let mut data = vec![0u8; 8]; // 8 bytes of padding before the array
    data.extend(f32_bytes(&[0.0, 0.0, 0.5, 0.0, 0.0, 0.5]));
    c.execute(C::BufferData {
        target: GL_ARRAY_BUFFER,
        size: data.len() as i64,
        data: Some(data),
        usage: GL_STATIC_DRAW,
    });
    c.execute(C::BindBuffer {
        target: GL_ELEMENT_ARRAY_BUFFER,
        buffer: 8,
    });
    c.execute(C::BufferData {
        target: GL_ELEMENT_ARRAY_BUFFER,
        size: 6,
        data: Some([2u16, 1, 0].iter().flat_map(|x| x.to_ne_bytes()).collect()),
        usage: GL_STATIC_DRAW,
    });
    assert_eq!(c.error.take(), None);
    let a = &mut c.state.arrays;
    a.vertex.enabled = true;
    a.vertex.size = 2;
    a.vertex.buffer = 7;
    a.vertex.offset = 8;
    a.element_array_buffer = 8;
    c.execute(C::DrawElements {
        mode: GL_POINTS,
        count: 3,
        indices: Indices::Buffer {
            ty: GL_UNSIGNED_SHORT,
            offset: 0,
        },
        arrays: ClientArrays::default(),
    });
    let p = &probe(&c).points;
    let xs: Vec<[f32; 2]> = p.iter().map(|v| [v.win[0], v.win[1]]).collect();
    assert_eq!(xs, vec![[50.0, 75.0], [75.0, 50.0], [50.0, 50.0]]);
    c.execute(C::DrawElements {
        mode: GL_POINTS,
        count: 1,
        indices: Indices::Buffer {
            ty: GL_FLOAT,
            offset: 0,
        },
        arrays: ClientArrays::default(),
    });
    assert_eq!(c.error.take(), Some(GlError::InvalidEnum));
}

/// A context drawing from a float vertex array of `pts` (x, y) and an RGBA float colour array.
fn grid_ctx(pts: &[[f32; 2]]) -> (crate::Context, ClientArrays) {
    let mut c = ctx();
    let a = &mut c.state.arrays;
    a.vertex.enabled = true;
    a.vertex.size = 2;
    a.color.enabled = true;
    let xy: Vec<f32> = pts.iter().flatten().copied().collect();
    let rgba: Vec<f32> = (0..pts.len())
        .flat_map(|i| [i as f32 / 10.0, 0.0, 0.0, 1.0])
        .collect();
    let arrays = c.client_array_data(
        0,
        pts.len() as i32,
        vec![
            (ArrayKind::Vertex, f32_bytes(&xy)),
            (ArrayKind::Color, f32_bytes(&rgba)),
        ],
    );
    (c, arrays)
}

#[test]
fn draw_elements_matches_the_same_vertices_drawn_in_order() {
    // A 3x3 grid of shared vertices; every mode drawn indexed must produce exactly what
    // drawing the dereferenced vertices with DrawArrays produces.
    let pts: Vec<[f32; 2]> = (0..9)
        .map(|i| [(i % 3) as f32 * 0.5 - 0.5, (i / 3) as f32 * 0.5 - 0.5])
        .collect();
    let idx: Vec<u32> = vec![4, 0, 1, 4, 1, 2, 4, 2, 5, 4, 5, 8, 4, 8, 7, 4];
    for mode in GL_POINTS..=GL_POLYGON {
        for flat in [false, true] {
            let (mut c, arrays) = grid_ctx(&pts);
            if flat {
                c.state.lighting.shade_model = GL_FLAT;
            }
            c.execute(C::DrawElements {
                mode,
                count: idx.len() as i32,
                indices: Indices::Client(idx.clone().into()),
                arrays: arrays.clone(),
            });
            let got = probe(&c).clone();
            let deref: Vec<[f32; 2]> = idx.iter().map(|&i| pts[i as usize]).collect();
            let (mut d, arrays) = grid_ctx(&deref);
            if flat {
                d.state.lighting.shade_model = GL_FLAT;
            }
            d.execute(C::DrawArrays {
                mode,
                first: 0,
                count: deref.len() as i32,
                arrays,
            });
            let want = probe(&d);
            assert_eq!(got.points.len(), want.points.len(), "mode {mode:#x}");
            assert_eq!(got.lines.len(), want.lines.len(), "mode {mode:#x}");
            assert_eq!(got.triangles.len(), want.triangles.len(), "mode {mode:#x}");
            assert!(got.points.len() + got.lines.len() + got.triangles.len() > 0);
            for (i, (g, w)) in got.triangles.iter().zip(&want.triangles).enumerate() {
                // Indexed quads split along q1-q3 (q0 q1 q3, q1 q2 q3) as Mesa does.
                let w = if mode == GL_QUADS {
                    let quad = &want.triangles[i / 2 * 2..];
                    let (a, b) = (quad[0], quad[1]);
                    if i % 2 == 0 {
                        [a[0], a[1], b[2]]
                    } else {
                        [a[1], a[2], b[2]]
                    }
                } else {
                    *w
                };
                for k in 0..3 {
                    assert_eq!(g[k].win, w[k].win, "mode {mode:#x}");
                }
            }
            if flat {
                // Colours differ (indexed colour i/10 vs position in the stream) but each
                // primitive is uniformly coloured by its provoking vertex.
                for t in &got.triangles {
                    assert!(t.iter().all(|v| v.color == t[0].color));
                }
            }
        }
    }
}

#[test]
fn draw_elements_with_sparse_indices() {
    let mut pts = vec![[0.0, 0.0]; 5000];
    pts[0] = [-0.5, -0.5];
    pts[4000] = [0.5, -0.5];
    pts[4999] = [0.0, 0.5];
    let (mut c, arrays) = grid_ctx(&pts);
    c.execute(C::DrawElements {
        mode: GL_TRIANGLES,
        count: 3,
        indices: Indices::Client(vec![0, 4000, 4999].into()),
        arrays,
    });
    let t = &probe(&c).triangles;
    assert_eq!(t.len(), 1);
    assert_eq!(t[0][1].win[..2], [75.0, 25.0]);
    assert_eq!(t[0][2].color[0], 1.0);
}

#[test]
fn draw_arrays_across_batch_flushes() {
    let n = 1000;
    let pts: Vec<[f32; 2]> = (0..n)
        .map(|i| {
            [
                i as f32 / n as f32 - 0.5,
                if i % 2 == 0 { -0.5 } else { 0.5 },
            ]
        })
        .collect();
    for (mode, lines, tris) in [
        (GL_TRIANGLE_STRIP, 0, n - 2),
        (GL_TRIANGLES, 0, n / 3),
        (GL_LINE_LOOP, n, 0),
        (GL_LINE_STRIP, n - 1, 0),
    ] {
        let (mut c, arrays) = grid_ctx(&pts);
        c.execute(C::DrawArrays {
            mode,
            first: 0,
            count: n as i32,
            arrays,
        });
        let p = probe(&c);
        assert_eq!(
            (p.lines.len(), p.triangles.len()),
            (lines, tris),
            "mode {mode:#x}"
        );
    }
}

#[test]
fn draw_arrays_stops_at_the_end_of_the_data() {
    let pts = [[0.0, 0.0], [0.5, 0.0], [0.0, 0.5]];
    let (mut c, arrays) = grid_ctx(&pts);
    c.execute(C::DrawArrays {
        mode: GL_POINTS,
        first: 1,
        count: i32::MAX,
        arrays,
    });
    assert_eq!(probe(&c).points.len(), 2);
}

/// DrawArrays decodes whole arrays a batch at a time; the triangles must be exactly those of
/// the same elements given one by one with ArrayElement, across batch flushes, for every
/// fill mode (a polygon longer than a batch included).
#[test]
fn draw_arrays_matches_array_element() {
    let n = 1000;
    let pts: Vec<[f32; 2]> = (0..n)
        .map(|i| {
            let a = i as f32 / n as f32 * std::f32::consts::TAU;
            [
                a.cos() * 0.9,
                a.sin() * 0.9 * if i % 2 == 0 { 1.0 } else { 0.5 },
            ]
        })
        .collect();
    for mode in [
        GL_TRIANGLES,
        GL_TRIANGLE_STRIP,
        GL_TRIANGLE_FAN,
        GL_QUAD_STRIP,
        GL_POLYGON,
    ] {
        let (mut a, arrays) = grid_ctx(&pts);
        a.state.arrays.normal.enabled = true;
        a.state.arrays.normal.ty = GL_BYTE;
        let normals: Vec<u8> = (0..n).flat_map(|i| [i as u8, 0, 127]).collect();
        let mut arrays = arrays;
        let normal = a.client_array_data(0, n as i32, vec![(ArrayKind::Normal, normals)]);
        arrays.blocks = arrays
            .blocks
            .iter()
            .chain(normal.blocks.iter())
            .cloned()
            .collect();
        let (mut b, _) = grid_ctx(&pts);
        b.state.arrays = a.state.arrays.clone();
        a.execute(C::DrawArrays {
            mode,
            first: 0,
            count: n as i32,
            arrays: arrays.clone(),
        });
        b.execute(C::Begin { mode });
        for i in 0..n as i32 {
            b.execute(C::ArrayElement {
                i,
                arrays: arrays.clone(),
            });
        }
        b.execute(C::End);
        let (ta, tb) = (&probe(&a).triangles, &probe(&b).triangles);
        assert!(
            ta.len() >= n / 3 - 1,
            "mode {mode:#x}: {} triangles",
            ta.len()
        );
        assert_eq!(ta, tb, "mode {mode:#x}");
    }
}

/// A polygon longer than a batch drawn from sparse indices (decoded element by element) is
/// drawn whole.
#[test]
fn sparse_draw_elements_polygon_longer_than_a_batch() {
    let n = 600;
    let pts: Vec<[f32; 2]> = (0..10 * n)
        .map(|i| {
            let a = (i / 10) as f32 / n as f32 * std::f32::consts::TAU;
            [a.cos() * 0.9, a.sin() * 0.9]
        })
        .collect();
    let (mut c, arrays) = grid_ctx(&pts);
    c.execute(C::DrawElements {
        mode: GL_POLYGON,
        count: n as i32,
        indices: Indices::Client((0..n as u32).map(|i| 10 * i).collect()),
        arrays,
    });
    assert_eq!(probe(&c).triangles.len(), n - 2);
}

#[test]
fn long_draw_elements_in_pieces_draw_what_the_vertices_in_order_draw() {
    // A 41x41 grid of shared vertices, two triangles per cell: 9600 indices, more than one
    // piece (`ELEMENT_PIECE`). Each mode of independent primitives must give exactly the
    // primitives (positions and colours) of the dereferenced vertices drawn in order.
    let n = 41;
    let pts: Vec<[f32; 2]> = (0..n * n)
        .map(|i| [(i % n) as f32 / 20.0 - 1.0, (i / n) as f32 / 20.0 - 1.0])
        .collect();
    let mut idx: Vec<u32> = Vec::new();
    for j in 0..n - 1 {
        for i in 0..n - 1 {
            let a = (j * n + i) as u32;
            let (b, c, d) = (a + 1, a + n as u32 + 1, a + n as u32);
            idx.extend([a, d, c, a, c, b]);
        }
    }
    assert!(idx.len() > 6144);
    let color = |i: u32| [(i % 7) as f32 / 7.0, (i % 11) as f32 / 11.0, 0.5, 1.0];
    let arrays_of = |ctx: &crate::Context, p: &[[f32; 2]], c: &[[f32; 4]]| {
        ctx.client_array_data(
            0,
            p.len() as i32,
            vec![
                (
                    ArrayKind::Vertex,
                    f32_bytes(&p.iter().flatten().copied().collect::<Vec<_>>()),
                ),
                (
                    ArrayKind::Color,
                    f32_bytes(&c.iter().flatten().copied().collect::<Vec<_>>()),
                ),
            ],
        )
    };
    let setup = || {
        let mut c = ctx();
        let a = &mut c.state.arrays;
        a.vertex.enabled = true;
        a.vertex.size = 2;
        a.color.enabled = true;
        c
    };
    let cols: Vec<[f32; 4]> = (0..pts.len() as u32).map(color).collect();
    for mode in [GL_POINTS, GL_LINES, GL_TRIANGLES] {
        let mut c = setup();
        let arrays = arrays_of(&c, &pts, &cols);
        c.execute(C::DrawElements {
            mode,
            count: idx.len() as i32,
            indices: Indices::Client(idx.clone().into()),
            arrays,
        });
        let dp: Vec<[f32; 2]> = idx.iter().map(|&i| pts[i as usize]).collect();
        let dc: Vec<[f32; 4]> = idx.iter().map(|&i| color(i)).collect();
        let mut d = setup();
        let arrays = arrays_of(&d, &dp, &dc);
        d.execute(C::DrawArrays {
            mode,
            first: 0,
            count: dp.len() as i32,
            arrays,
        });
        let (got, want) = (probe(&c), probe(&d));
        assert_eq!(got.points, want.points, "mode {mode:#x}");
        assert_eq!(got.lines, want.lines, "mode {mode:#x}");
        assert_eq!(got.triangles, want.triangles, "mode {mode:#x}");
        assert!(got.points.len() + got.lines.len() + got.triangles.len() >= 3200);
    }
}
