//! Tests of `reuse`: immediate-mode batches drawn through their distinct vertices give
//! exactly the primitives of the batch drawn as it is.

use proptest::prelude::*;

use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;
use crate::primitive::target::Probe;
use crate::primitive::tests::{ctx, probe};
use crate::types::Params;

/// A vertex of the pool meshes are drawn from: position, normal, colour, texture
/// coordinate.
type PoolVertex = ([f32; 3], [f32; 3], [f32; 4], [f32; 2]);

fn vertex() -> impl Strategy<Value = PoolVertex> {
    let unit = -1.0f32..1.0;
    (
        [unit.clone(), unit.clone(), unit.clone()],
        [unit.clone(), unit.clone(), unit.clone()],
        [0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0],
        [0.0f32..1.0, 0.0f32..1.0],
    )
}

/// What a case varies per vertex besides the position.
#[derive(Clone, Copy, Debug)]
struct Varies {
    normal: bool,
    color: bool,
    tex: bool,
    edge: bool,
}

fn varies() -> impl Strategy<Value = Varies> {
    (any::<bool>(), any::<bool>(), any::<bool>(), any::<bool>()).prop_map(
        |(normal, color, tex, edge)| Varies {
            normal,
            color,
            tex,
            edge,
        },
    )
}

/// A context with a light and perspective, optionally lit.
fn scene(lit: bool, off: bool) -> Context {
    let mut c = ctx();
    c.vertex.reuse.off = off;
    c.execute(C::MatrixMode {
        mode: GL_PROJECTION,
    });
    c.execute(C::Frustum {
        l: -1.0,
        r: 1.0,
        b: -1.0,
        t: 1.0,
        n: 1.0,
        f: 10.0,
    });
    c.execute(C::MatrixMode { mode: GL_MODELVIEW });
    c.execute(C::Translate {
        x: 0.0,
        y: 0.0,
        z: -3.0,
    });
    if lit {
        c.execute(C::Enable { cap: GL_LIGHTING });
        c.execute(C::Enable { cap: GL_LIGHT0 });
        c.execute(C::Light {
            light: GL_LIGHT0,
            pname: GL_POSITION,
            params: Params::F([0.5, 0.7, 1.0, 0.0]),
        });
        c.execute(C::Material {
            face: GL_FRONT_AND_BACK,
            pname: GL_SPECULAR,
            params: Params::F([0.9, 0.9, 0.9, 1.0]),
        });
        c.execute(C::Material {
            face: GL_FRONT_AND_BACK,
            pname: GL_SHININESS,
            params: Params::F([32.0, 0.0, 0.0, 0.0]),
        });
    }
    c
}

/// Draws pool vertices `idx` in `mode` between one Begin/End pair, setting the attributes
/// `v` says vary before each vertex.
fn draw(c: &mut Context, mode: u32, pool: &[PoolVertex], idx: &[usize], v: Varies) {
    c.execute(C::Begin { mode });
    for &i in idx {
        let (p, n, col, t) = pool[i];
        if v.normal {
            c.execute(C::Normal { n });
        }
        if v.color {
            c.execute(C::Color { c: col });
        }
        if v.tex {
            c.execute(C::TexCoord {
                unit: 0,
                t: [t[0], t[1], 0.0, 1.0],
            });
        }
        if v.edge {
            c.execute(C::EdgeFlag { flag: i % 2 == 0 });
        }
        c.execute(C::Vertex {
            v: [p[0], p[1], p[2], 1.0],
        });
    }
    c.execute(C::End);
}

fn assert_same(got: &Probe, want: &Probe) {
    assert_eq!(got.points, want.points);
    assert_eq!(got.lines, want.lines);
    assert_eq!(got.triangles, want.triangles);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Meshes that name a few vertices many times, over several batches (partial flushes),
    /// lit or not, with any attributes varying: the primitives that reach the renderer
    /// are those of the batch drawn as it is, bit for bit.
    #[test]
    fn shared_batches_draw_the_same_primitives(
        pool in proptest::collection::vec(vertex(), 4..40),
        picks in proptest::collection::vec(any::<prop::sample::Index>(), 30..1500),
        mode in prop::sample::select(vec![GL_POINTS, GL_LINES, GL_TRIANGLES]),
        lit in any::<bool>(),
        flat_two_sided in any::<bool>(),
        v in varies(),
    ) {
        // Positions repeat among the pool's vertices (as at a cube's corners), so that
        // vertices are told apart by their other attributes too.
        let mut pool = pool;
        let corners = pool.len().div_ceil(2);
        for k in corners..pool.len() {
            pool[k].0 = pool[k - corners].0;
        }
        let idx: Vec<usize> = picks.iter().map(|p| p.index(pool.len())).collect();
        let [mut on, mut off] = [false, true].map(|off| {
            let mut c = scene(lit, off);
            if flat_two_sided {
                // The provoking vertex's colour, and back faces lit with the back material.
                c.execute(C::ShadeModel { mode: GL_FLAT });
                c.execute(C::LightModel {
                    pname: GL_LIGHT_MODEL_TWO_SIDE,
                    params: Params::F([1.0, 0.0, 0.0, 0.0]),
                });
            }
            c
        });
        draw(&mut on, mode, &pool, &idx, v);
        draw(&mut off, mode, &pool, &idx, v);
        assert_same(probe(&on), probe(&off));
        let drawn = probe(&off);
        prop_assert!(drawn.points.len() + drawn.lines.len() + drawn.triangles.len() > 0);
    }
}

/// The sphere pattern of a triangle mesh (each grid cell's two triangles, neighbours
/// sharing vertices): batches are shared, with a third of the vertices distinct, and draw
/// what the unshared batches draw.
#[test]
fn a_triangle_grid_is_drawn_through_its_distinct_vertices() {
    let (cols, rows) = (40, 12);
    let pool: Vec<PoolVertex> = (0..=rows)
        .flat_map(|j| {
            (0..=cols).map(move |i| {
                let (x, y) = (i as f32 / cols as f32 - 0.5, j as f32 / rows as f32 - 0.5);
                (
                    [x, y, 0.1 * x * y],
                    [x, y, 1.0],
                    [x + 0.5, y + 0.5, 0.5, 1.0],
                    [x, y],
                )
            })
        })
        .collect();
    let mut idx = Vec::new();
    for j in 0..rows {
        for i in 0..cols {
            let a = j * (cols + 1) + i;
            let (b, c, d) = (a + 1, a + cols + 2, a + cols + 1);
            idx.extend([a, d, c, a, c, b]);
        }
    }
    let v = Varies {
        normal: true,
        color: false,
        tex: false,
        edge: false,
    };
    let mut on = scene(true, false);
    draw(&mut on, GL_TRIANGLES, &pool, &idx, v);
    let shared = on.vertex.reuse.batch.len();
    assert!(
        shared > 0 && shared * 2 < crate::vertex::BATCH_CAP,
        "{shared}"
    );
    let mut off = scene(true, true);
    draw(&mut off, GL_TRIANGLES, &pool, &idx, v);
    assert_eq!(probe(&on).triangles.len(), 2 * rows * cols);
    assert_same(probe(&on), probe(&off));
}

/// A batch of distinct vertices is drawn as it is, and so are the next ones for a while
/// (no hashing where it does not pay); a material change inside Begin/End (colours lit at
/// glVertex) is never shared.
#[test]
fn batches_without_repeats_or_with_lit_vertices_are_drawn_as_they_are() {
    let mut r = super::reuse::Reuse::default();
    let mut b = super::Batch::default();
    let a = crate::primitive::VertexAttribs::default();
    for i in 0..60 {
        assert!(b.push([i as f32, 0.0, 0.0, 1.0], &a));
    }
    assert!(!r.share(&b), "distinct vertices");
    let mut rep = super::Batch::default();
    for i in 0..60 {
        assert!(rep.push([(i % 3) as f32, 0.0, 0.0, 1.0], &a));
    }
    for _ in 0..15 {
        assert!(!r.share(&rep), "skipped after a batch without repeats");
    }
    assert!(r.share(&rep), "tried again");
    assert_eq!(r.batch.len(), 3);
    assert_eq!(r.idx.len(), 60);
    assert!(r.idx.iter().enumerate().all(|(i, &k)| k as usize == i % 3));
    rep.lit.push(Default::default());
    assert!(!r.share(&rep), "lit at glVertex");

    // Drawn end to end: a material change between the vertices of a repeating mesh.
    let pool = [
        ([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0; 4], [0.0; 2]),
        ([0.5, 0.0, 0.0], [0.0, 1.0, 1.0], [1.0; 4], [0.0; 2]),
        ([0.0, 0.5, 0.0], [1.0, 0.0, 1.0], [1.0; 4], [0.0; 2]),
    ];
    let mut probes = Vec::new();
    for off in [false, true] {
        let mut c = scene(true, off);
        c.execute(C::Begin { mode: GL_TRIANGLES });
        for k in 0..60 {
            if k == 30 {
                c.execute(C::Material {
                    face: GL_FRONT,
                    pname: GL_DIFFUSE,
                    params: Params::F([0.2, 0.9, 0.1, 1.0]),
                });
            }
            let (p, n, _, _) = pool[k % 3];
            c.execute(C::Normal { n });
            c.execute(C::Vertex {
                v: [p[0], p[1], p[2], 1.0],
            });
        }
        c.execute(C::End);
        probes.push(probe(&c).clone());
    }
    assert_same(&probes[0], &probes[1]);
    let t = &probes[0].triangles;
    assert_eq!(t.len(), 20);
    assert_ne!(t[0][0].color, t[19][0].color, "the material change shows");
}

/// `Distinct` (shared by immediate mode and `lists::dedup`) numbers a batch's vertices by
/// the first vertex with the same bits in the position and every column, in the order of
/// first use: -0.0 and 0.0, and NaNs with different payloads, are different vertices; two
/// vertices at one position with different attributes are too. Batches where more than
/// three vertices in four are distinct are refused.
#[test]
fn distinct_vertices_are_bitwise_equal_ones_in_first_use_order() {
    let values = [0.0, -0.0, 1.0, f32::NAN, f32::from_bits(0x7fc0_0001)];
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = |n: usize| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed % n as u64) as usize
    };
    let mut d = super::Distinct::default();
    let mut idx = Vec::new();
    for case in 0..200 {
        let n = 12 + next(300);
        let mut b = super::Batch::default();
        let mut vs = Vec::new();
        for _ in 0..n {
            let mut a = crate::primitive::VertexAttribs::default();
            // Few distinct values, so that most vertices repeat one before them.
            let obj = [values[next(2)], values[next(5)], 0.0, 1.0];
            if case % 2 == 0 {
                a.normal = [values[next(5)], 0.0, 1.0];
            }
            if case % 3 == 0 {
                a.color[0] = values[next(3)];
                a.tex[1][2] = values[next(2)];
                a.edge = next(2) == 0;
            }
            assert!(b.push(obj, &a));
            vs.push((obj, a));
        }
        let bits = |(o, a): &([f32; 4], crate::primitive::VertexAttribs)| {
            let mut w: Vec<u32> = o.iter().map(|x| x.to_bits()).collect();
            w.extend(a.color.iter().chain(&a.normal).map(|x| x.to_bits()));
            w.extend(a.tex.iter().flatten().map(|x| x.to_bits()));
            w.push(a.edge as u32);
            w
        };
        let mut first: Vec<usize> = Vec::new();
        let want: Vec<u32> = vs
            .iter()
            .enumerate()
            .map(
                |(i, v)| match first.iter().position(|&f| bits(&vs[f]) == bits(v)) {
                    Some(k) => k as u32,
                    None => {
                        first.push(i);
                        first.len() as u32 - 1
                    }
                },
            )
            .collect();
        let found = d.find(&b, &mut idx);
        assert_eq!(found, first.len() * 4 <= n * 3, "case {case}");
        if found {
            assert_eq!(idx, want, "case {case}");
            let f: Vec<usize> = d.first.iter().map(|&f| f as usize).collect();
            assert_eq!(f, first, "case {case}");
        }
    }
}
