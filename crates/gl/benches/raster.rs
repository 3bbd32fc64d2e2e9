//! Kernel benchmarks of the renderer (owner: raster): binning plus drawing of
//! - a full-screen Gouraud-shaded, depth-tested (GL_LESS) quad at 1024x768,
//! - the same flat-shaded,
//! - 10-pixel triangles (a 1024x768 grid of small right triangles, Gouraud + Z).
//!
//! The whole-program comparison with llvmpipe lives in `bench/` (owner: infra).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use gl::enums::GL_LESS;
use gl::framebuffer::{Framebuffer, FramebufferConfig, SharedFramebuffer};
use gl::raster::{RasterVertex, Renderer};
use gl::render_state::RenderState;
use std::sync::Arc;

const W: u32 = 1024;
const H: u32 = 768;

fn v(x: f32, y: f32, z: f32, c: [f32; 4]) -> RasterVertex {
    RasterVertex {
        win: [x, y, z, 1.0],
        color: c,
        ..Default::default()
    }
}

fn setup() -> (SharedFramebuffer, Arc<RenderState>) {
    let fb = Framebuffer::shared(FramebufferConfig {
        width: W,
        height: H,
        ..Default::default()
    });
    let mut st = RenderState::for_framebuffer(&fb);
    st.depth_func = Some(GL_LESS);
    (fb, Arc::new(st))
}

/// Resets depth to 1.0 so every frame passes the depth test.
fn clear_depth(fb: &SharedFramebuffer) {
    let mut g = fb.lock().unwrap();
    let r = [0, 0, W as i32, H as i32];
    let v = gl::framebuffer::clear::ClearValues {
        depth: Some(g.config().depth_max()),
        ..Default::default()
    };
    g.clear(r, &v);
}

fn fullscreen(c: &mut Criterion, name: &str, colors: [[f32; 4]; 4]) {
    let (fb, st) = setup();
    let mut r = Renderer::default();
    let (w, h) = (W as f32, H as f32);
    let q = [
        v(0.0, 0.0, 0.5, colors[0]),
        v(w, 0.0, 0.5, colors[1]),
        v(w, h, 0.5, colors[2]),
        v(0.0, h, 0.5, colors[3]),
    ];
    let mut g = c.benchmark_group("fill");
    g.throughput(Throughput::Elements((W * H) as u64));
    g.bench_function(name, |b| {
        b.iter(|| {
            clear_depth(&fb);
            r.triangle(&st, &q[0], &q[1], &q[2]);
            r.triangle(&st, &q[0], &q[2], &q[3]);
            r.flush();
        })
    });
    g.finish();
}

fn gouraud_z(c: &mut Criterion) {
    fullscreen(
        c,
        "gouraud_z_1024x768",
        [
            [1.0, 0.0, 0.0, 1.0],
            [0.0, 1.0, 0.0, 1.0],
            [0.0, 0.0, 1.0, 1.0],
            [1.0, 1.0, 1.0, 1.0],
        ],
    );
}

fn flat_z(c: &mut Criterion) {
    fullscreen(c, "flat_z_1024x768", [[0.2, 0.4, 0.6, 1.0]; 4]);
}

fn small_triangles(c: &mut Criterion) {
    let (fb, st) = setup();
    let mut r = Renderer::default();
    // Right triangles with legs of 4.5 pixels: about 10 pixels each.
    let mut tris = Vec::new();
    let s = 4.5f32;
    let mut y = 0.0;
    while y + s < H as f32 {
        let mut x = 0.0;
        while x + s < W as f32 {
            let c0 = [x / W as f32, y / H as f32, 0.5, 1.0];
            let c1 = [1.0 - x / W as f32, 0.3, y / H as f32, 1.0];
            tris.push([v(x, y, 0.3, c0), v(x + s, y, 0.4, c1), v(x, y + s, 0.5, c0)]);
            x += s;
        }
        y += s;
    }
    let mut g = c.benchmark_group("small");
    g.throughput(Throughput::Elements(tris.len() as u64));
    g.bench_function(format!("tri10px_x{}", tris.len()), |b| {
        b.iter(|| {
            clear_depth(&fb);
            for t in &tris {
                r.triangle(&st, &t[0], &t[1], &t[2]);
            }
            r.flush();
        })
    });
    g.finish();
}

criterion_group!(benches, gouraud_z, flat_z, small_triangles);
criterion_main!(benches);
