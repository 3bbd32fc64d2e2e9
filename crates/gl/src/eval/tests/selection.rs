//! Which maps are evaluated (spec 5.1): the vertex map decides whether anything happens,
//! MAP*_VERTEX_4 wins over _3, the texture map with the most coordinates wins, GL_AUTO_NORMAL
//! over the normal map; evaluated values never become current.

use super::super::evaluate::{evaluate1, evaluate2};
use super::{ctx, enable, feedback, map1, map2};
use crate::command::Command as C;
use crate::context::Context;
use crate::enums::*;

fn eval1(c: &Context, u: f64) -> Option<super::super::evaluate::Evaluated> {
    evaluate1(&c.state.eval, &c.state.eval_maps, u)
}

fn eval2(c: &Context, u: f64, v: f64) -> Option<super::super::evaluate::Evaluated> {
    evaluate2(&c.state.eval, &c.state.eval_maps, u, v)
}

#[test]
fn nothing_without_a_vertex_map() {
    let mut c = ctx();
    map1(&mut c, GL_MAP1_COLOR_4, [0.0, 1.0], &[0.0, 0.0, 0.0, 1.0]);
    enable(&mut c, GL_MAP1_COLOR_4);
    assert_eq!(eval1(&c, 0.5), None);
    let data = feedback(&mut c, |c| {
        c.execute(C::Begin { mode: GL_POINTS });
        c.execute(C::EvalCoord1 { u: 0.5 });
        c.execute(C::EvalPoint1 { i: 0 });
        c.execute(C::End);
        c.execute(C::EvalMesh1 {
            mode: GL_POINT,
            i1: 0,
            i2: 1,
        });
        c.execute(C::EvalMesh2 {
            mode: GL_FILL,
            i1: 0,
            i2: 1,
            j1: 0,
            j2: 1,
        });
    });
    assert!(data.is_empty(), "{data:?}");
    assert_eq!(c.error.take(), None);
}

#[test]
fn domain_maps_to_the_unit_interval_and_vertex_4_wins() {
    let mut c = ctx();
    // A line from (1, 2, 3) at u = 2 to (5, 6, 7) at u = 4.
    map1(
        &mut c,
        GL_MAP1_VERTEX_3,
        [2.0, 4.0],
        &[1.0, 2.0, 3.0, 5.0, 6.0, 7.0],
    );
    enable(&mut c, GL_MAP1_VERTEX_3);
    assert_eq!(eval1(&c, 3.0).unwrap().vertex, [3.0, 4.0, 5.0, 1.0]);
    assert_eq!(eval1(&c, 5.0).unwrap().vertex, [7.0, 8.0, 9.0, 1.0]);
    // Reversed domain.
    map1(
        &mut c,
        GL_MAP1_VERTEX_3,
        [4.0, 2.0],
        &[1.0, 2.0, 3.0, 5.0, 6.0, 7.0],
    );
    assert_eq!(eval1(&c, 4.0).unwrap().vertex, [1.0, 2.0, 3.0, 1.0]);
    map1(&mut c, GL_MAP1_VERTEX_4, [0.0, 1.0], &[0.0, 0.0, 0.0, 2.0]);
    enable(&mut c, GL_MAP1_VERTEX_4);
    assert_eq!(eval1(&c, 4.0).unwrap().vertex, [0.0, 0.0, 0.0, 2.0]);
    c.execute(C::Disable {
        cap: GL_MAP1_VERTEX_4,
    });
    assert_eq!(eval1(&c, 4.0).unwrap().vertex, [1.0, 2.0, 3.0, 1.0]);
}

#[test]
fn the_texture_map_with_most_coordinates_wins() {
    let mut c = ctx();
    map2(
        &mut c,
        GL_MAP2_VERTEX_3,
        [0.0, 1.0, 0.0, 1.0],
        [1, 1],
        &[0.0, 0.0, 0.0],
    );
    map2(
        &mut c,
        GL_MAP2_TEXTURE_COORD_1,
        [0.0, 1.0, 0.0, 1.0],
        [1, 1],
        &[0.5],
    );
    map2(
        &mut c,
        GL_MAP2_TEXTURE_COORD_3,
        [0.0, 1.0, 0.0, 1.0],
        [1, 1],
        &[0.1, 0.2, 0.3],
    );
    enable(&mut c, GL_MAP2_VERTEX_3);
    assert_eq!(eval2(&c, 0.0, 0.0).unwrap().tex, None);
    enable(&mut c, GL_MAP2_TEXTURE_COORD_1);
    assert_eq!(eval2(&c, 0.0, 0.0).unwrap().tex, Some([0.5, 0.0, 0.0, 1.0]));
    enable(&mut c, GL_MAP2_TEXTURE_COORD_3);
    assert_eq!(eval2(&c, 0.0, 0.0).unwrap().tex, Some([0.1, 0.2, 0.3, 1.0]));
    // The one-dimensional maps are not involved.
    enable(&mut c, GL_MAP1_TEXTURE_COORD_4);
    assert_eq!(eval2(&c, 0.0, 0.0).unwrap().tex, Some([0.1, 0.2, 0.3, 1.0]));
    // Only texture unit 0 gets evaluated coordinates, and map definitions need unit 0.
    c.execute(C::ActiveTexture {
        texture: GL_TEXTURE1,
    });
    c.execute(C::Map2 {
        target: GL_MAP2_TEXTURE_COORD_1,
        u1: 0.0,
        u2: 1.0,
        uorder: 1,
        v1: 0.0,
        v2: 1.0,
        vorder: 1,
        points: vec![0.9].into(),
    });
    assert_eq!(
        c.error.take(),
        Some(crate::error::GlError::InvalidOperation)
    );
}

/// A bilinear patch over x, y in [-1, 1]; `z` per corner, `w` 1 unless given.
fn patch(c: &mut Context, z: [f64; 4], w: Option<[f64; 4]>) {
    let corners = [[-1.0, -1.0], [1.0, -1.0], [-1.0, 1.0], [1.0, 1.0]];
    let mut pts = Vec::new();
    for (k, xy) in corners.iter().enumerate() {
        match w {
            None => pts.extend([xy[0], xy[1], z[k]]),
            Some(w) => pts.extend([xy[0] * w[k], xy[1] * w[k], z[k] * w[k], w[k]]),
        }
    }
    let target = if w.is_some() {
        GL_MAP2_VERTEX_4
    } else {
        GL_MAP2_VERTEX_3
    };
    map2(c, target, [0.0, 1.0, 0.0, 1.0], [2, 2], &pts);
    enable(c, target);
}

#[test]
fn auto_normal_is_the_normalized_cross_product() {
    let mut c = ctx();
    patch(&mut c, [0.0; 4], None);
    // Without AUTO_NORMAL and without a normal map: the current normal.
    assert_eq!(eval2(&c, 0.5, 0.5).unwrap().normal, None);
    map2(
        &mut c,
        GL_MAP2_NORMAL,
        [0.0, 1.0, 0.0, 1.0],
        [1, 1],
        &[1.0, 0.0, 0.0],
    );
    enable(&mut c, GL_MAP2_NORMAL);
    assert_eq!(eval2(&c, 0.5, 0.5).unwrap().normal, Some([1.0, 0.0, 0.0]));
    // AUTO_NORMAL wins over the normal map: ∂p/∂u = (2, 0, 0), ∂p/∂v = (0, 2, 0).
    enable(&mut c, GL_AUTO_NORMAL);
    assert_eq!(eval2(&c, 0.3, 0.7).unwrap().normal, Some([0.0, 0.0, 1.0]));
    // z = x (tilted): ∂p/∂u = (2, 0, 2), ∂p/∂v = (0, 2, 0), m = (-4, 0, 4).
    patch(&mut c, [-1.0, 1.0, -1.0, 1.0], None);
    let n = eval2(&c, 0.3, 0.7).unwrap().normal.unwrap();
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!((n[0] + h).abs() < 1e-12 && n[1] == 0.0 && (n[2] - h).abs() < 1e-12);
    // No AUTO_NORMAL for one-dimensional maps.
    map1(
        &mut c,
        GL_MAP1_VERTEX_3,
        [0.0, 1.0],
        &[0.0, 0.0, 0.0, 1.0, 1.0, 0.0],
    );
    enable(&mut c, GL_MAP1_VERTEX_3);
    assert_eq!(eval1(&c, 0.5).unwrap().normal, None);
}

#[test]
fn auto_normal_of_a_rational_patch_uses_the_projected_surface() {
    // The same projected surface z = x·y as a non-rational patch and as a rational one with
    // uneven weights: q = (x/w, y/w, z/w) is identical, so the normals are too; the
    // unprojected derivatives of (x, y, z) alone would differ.
    let mut c = ctx();
    enable(&mut c, GL_AUTO_NORMAL);
    patch(&mut c, [1.0, -1.0, -1.0, 1.0], None);
    let flat = eval2(&c, 0.25, 0.6).unwrap();
    let mut r = ctx();
    enable(&mut r, GL_AUTO_NORMAL);
    // Equal weights along u keep the projected patch bilinear: w = 1 at v = 0, 3 at v = 1.
    patch(&mut r, [1.0, -1.0, -1.0, 1.0], Some([1.0, 1.0, 3.0, 3.0]));
    let rational = eval2(&r, 0.25, 0.6).unwrap();
    // The projected points differ (the rational one is reparametrized along v), so compare
    // the normal with the analytic one of z = x·y at the rational patch's point.
    let v = rational.vertex;
    let (x, y) = (v[0] / v[3], v[1] / v[3]);
    assert!((v[2] / v[3] - x * y).abs() < 1e-12, "on the surface z = xy");
    let m = [-y, -x, 1.0];
    let len = (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt();
    let want = m.map(|a| a / len);
    let got = rational.normal.unwrap();
    for k in 0..3 {
        assert!((got[k] - want[k]).abs() < 1e-12, "{got:?} vs {want:?}");
    }
    let (x, y) = (flat.vertex[0], flat.vertex[1]);
    let m = [-y, -x, 1.0];
    let len = (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt();
    let got = flat.normal.unwrap();
    for k in 0..3 {
        assert!((got[k] - m[k] / len).abs() < 1e-12, "{got:?}");
    }
}

/// Light 0 (directional along +z, white diffuse) with the default material: a vertex with
/// normal +z is lit 0.84, one with normal -z gets 0.04 (spec 2.14.1 with table 6.x defaults).
fn lit(c: &mut Context) {
    enable(c, GL_LIGHTING);
    enable(c, GL_LIGHT0);
}

#[test]
fn evaluated_values_are_used_but_never_current() {
    let mut c = ctx();
    lit(&mut c);
    patch(&mut c, [0.0; 4], None);
    map2(
        &mut c,
        GL_MAP2_TEXTURE_COORD_2,
        [0.0, 1.0, 0.0, 1.0],
        [2, 2],
        &[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0],
    );
    enable(&mut c, GL_MAP2_TEXTURE_COORD_2);
    enable(&mut c, GL_AUTO_NORMAL);
    c.execute(C::Normal {
        n: [0.0, 0.0, -1.0],
    });
    c.execute(C::TexCoord {
        unit: 0,
        t: [0.5, 0.5, 0.5, 0.5],
    });
    let data = feedback(&mut c, |c| {
        c.execute(C::Begin { mode: GL_POINTS });
        c.execute(C::EvalCoord2 { u: 0.25, v: 0.75 });
        c.execute(C::Vertex {
            v: [0.0, 0.0, 0.0, 1.0],
        });
        c.execute(C::End);
    });
    let token = GL_POINT_TOKEN as f32;
    // x, y, z, w, r, g, b, a, s, t, r, q per vertex.
    let lit_up = [0.84f32, 0.84, 0.84, 1.0];
    let dark = [0.04f32, 0.04, 0.04, 1.0];
    assert_eq!(data.len(), 26, "{data:?}");
    assert_eq!((data[0], data[13]), (token, token));
    assert_eq!(&data[1..3], &[25.0, 75.0]);
    for k in 0..4 {
        assert!((data[5 + k] - lit_up[k]).abs() < 1e-6, "{data:?}");
        assert!((data[18 + k] - dark[k]).abs() < 1e-6, "{data:?}");
    }
    assert_eq!(&data[9..13], &[0.25, 0.75, 0.0, 1.0]);
    assert_eq!(&data[22..26], &[0.5, 0.5, 0.5, 0.5]);
    let cur = &c.state.current;
    assert_eq!(cur.normal, [0.0, 0.0, -1.0]);
    assert_eq!(cur.tex_coords[0], [0.5, 0.5, 0.5, 0.5]);
}

#[test]
fn evaluated_colour_feeds_colour_material_without_changing_it() {
    let mut c = ctx();
    lit(&mut c);
    enable(&mut c, GL_COLOR_MATERIAL);
    c.execute(C::Color {
        c: [0.0, 0.0, 1.0, 1.0],
    });
    let diffuse = c.state.lighting.materials[0].diffuse;
    map1(&mut c, GL_MAP1_VERTEX_3, [0.0, 1.0], &[0.0, 0.0, 0.0]);
    map1(&mut c, GL_MAP1_COLOR_4, [0.0, 1.0], &[1.0, 0.0, 0.0, 1.0]);
    enable(&mut c, GL_MAP1_VERTEX_3);
    enable(&mut c, GL_MAP1_COLOR_4);
    let data = feedback(&mut c, |c| {
        c.execute(C::Begin { mode: GL_POINTS });
        c.execute(C::EvalCoord1 { u: 0.5 });
        c.execute(C::End);
    });
    // Ambient and diffuse follow the evaluated red: 0.2 * 1 + 1 * 1 = 1.2, clamped to 1.
    assert_eq!(&data[5..9], &[1.0, 0.0, 0.0, 1.0]);
    assert_eq!(c.state.current.color, [0.0, 0.0, 1.0, 1.0]);
    assert_eq!(c.state.lighting.materials[0].diffuse, diffuse);
}
