//! Scene pipeline tests: a frame split into many scenes drawn tile by tile by any number of
//! render threads (and the calling thread) gives the image and occlusion count of one scene
//! drawn at the flush; a panic while drawing reaches the calling thread and leaves the
//! renderer and framebuffer usable; compact triangle records keep what the state reads.

use super::tests::{fb, random_tris, read, three_states};
use super::*;

/// Draws `tris` (three states in turn, a point and a line after every fifth triangle) with
/// scenes handed off every `scene` triangles (None: the default size); returns the image
/// and the samples passed.
fn draw(tris: &[[RasterVertex; 3]], scene: Option<usize>) -> (Vec<u32>, u64) {
    draw_with(tris, scene, None)
}

/// As `draw`, with `workers` render threads (None: the default).
fn draw_with(
    tris: &[[RasterVertex; 3]],
    scene: Option<usize>,
    workers: Option<usize>,
) -> (Vec<u32>, u64) {
    let (f, states, mut r) = setup(scene, workers);
    send(&mut r, &states, tris);
    r.flush();
    (read(&f), r.samples_passed())
}

/// A 200x150 framebuffer (depth 1.0), three states for it, and a renderer handing scenes
/// off every `scene` triangles to `workers` render threads (None: the defaults).
fn setup(
    scene: Option<usize>,
    workers: Option<usize>,
) -> (SharedFramebuffer, [Arc<RenderState>; 3], Renderer) {
    let f = fb(200, 150);
    f.lock()
        .unwrap()
        .write_depth_f32(0, 0, 200, 150, &[1.0; 200 * 150]);
    let states = three_states(RenderState::for_framebuffer(&f));
    let r = match (scene, workers) {
        (Some(n), Some(w)) => Renderer::with_pipeline(n, w),
        (Some(n), None) => Renderer::with_scene_size(n),
        (None, _) => Renderer::default(),
    };
    (f, states, r)
}

/// Sends `tris` to `r` as `draw` describes.
fn send(r: &mut Renderer, states: &[Arc<RenderState>], tris: &[[RasterVertex; 3]]) {
    for (i, t) in tris.iter().enumerate() {
        let st = &states[i % 3];
        r.triangle(st, &t[0], &t[1], &t[2]);
        if i % 5 == 0 {
            let mut p = t[1];
            p.point_size = 3.0;
            r.point(st, &p);
            r.line(st, &t[0], &t[2], 0);
        }
    }
}

#[test]
fn many_scenes_draw_what_one_scene_draws() {
    let tris = random_tris(11, 400);
    let want = draw(&tris, None);
    assert!(want.0.iter().filter(|&&p| p != 0).count() > 10000);
    assert!(want.1 > 0);
    for n in [1, 7, 64] {
        assert!(draw(&tris, Some(n)) == want, "scenes of {n}");
    }
}

/// Tiles are drawn by whichever thread claims them, in any order across tiles: the image and
/// the count are those of one scene for every number of render threads (0: the calling
/// thread draws every scene as it is handed off).
#[test]
fn every_thread_count_draws_what_one_scene_draws() {
    let tris = random_tris(23, 600);
    let want = draw(&tris, None);
    for workers in [0, 1, 2, 3] {
        for n in [1, 5, 50] {
            let got = draw_with(&tris, Some(n), Some(workers));
            assert!(got == want, "{workers} workers, scenes of {n}");
        }
    }
}

/// A panic while a render thread draws a scene is resumed on the calling thread (at its next
/// wait: here the flush); the framebuffer gets its tiles back and the renderer draws on.
#[test]
fn a_panic_while_drawing_reaches_the_calling_thread() {
    let f = fb(130, 70);
    let st = Arc::new(RenderState::for_framebuffer(&f));
    let v = |x: f32, y: f32, c: [f32; 4]| RasterVertex {
        win: [x, y, 0.5, 1.0],
        color: c,
        ..Default::default()
    };
    let green = [0.0, 1.0, 0.0, 1.0];
    for workers in [0, 1, 2] {
        let mut r = Renderer::with_pipeline(2, workers);
        r.triangle(
            &st,
            &v(0.0, 0.0, green),
            &v(8.0, 0.0, green),
            &v(0.0, 8.0, green),
        );
        r.scene.poison = true;
        // Handed off (poisoned) after two triangles; the panic comes out by the flush (or at
        // once without render threads).
        let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            r.triangle(
                &st,
                &v(0.0, 0.0, green),
                &v(8.0, 0.0, green),
                &v(0.0, 8.0, green),
            );
            r.triangle(
                &st,
                &v(0.0, 0.0, green),
                &v(1.0, 0.0, green),
                &v(0.0, 1.0, green),
            );
            r.flush();
        }));
        assert!(caught.is_err(), "{workers} workers");
        let red = [1.0, 0.0, 0.0, 1.0];
        for _ in 0..5 {
            r.triangle(
                &st,
                &v(0.0, 0.0, red),
                &v(260.0, 0.0, red),
                &v(0.0, 140.0, red),
            );
        }
        r.flush();
        assert_eq!(f.lock().unwrap().tiles().len(), 3 * 2);
        assert!(
            read(&f).iter().all(|&p| p == 0xff00_00ff),
            "{workers} workers"
        );
    }
}

/// Flushing in the middle of a frame and drawing on: the flush sees every earlier triangle.
#[test]
fn flush_waits_for_every_scene() {
    let f = fb(64, 64);
    let st = Arc::new(RenderState::for_framebuffer(&f));
    let mut r = Renderer::with_scene_size(2);
    let red = [1.0, 0.0, 0.0, 1.0];
    let v = |x: f32, y: f32| RasterVertex {
        win: [x, y, 0.5, 1.0],
        color: red,
        ..Default::default()
    };
    // One thin triangle per row: 64 scenes' worth of triangles, one row each.
    for y in 0..64 {
        let y = y as f32;
        r.triangle(&st, &v(0.0, y), &v(64.0, y), &v(0.0, y + 1.0));
        r.triangle(&st, &v(64.0, y), &v(64.0, y + 1.0), &v(0.0, y + 1.0));
    }
    r.flush();
    assert!(read(&f).iter().all(|&p| p == 0xff00_00ff));
    assert_eq!(r.samples_passed(), 64 * 64);
}

/// A state with colour sum reads the secondary colour: the record keeps whole vertices for it.
#[test]
fn records_keep_what_the_state_reads() {
    let f = fb(16, 16);
    let mut st = RenderState::for_framebuffer(&f);
    st.color_sum = true;
    let st = Arc::new(st);
    let v = |x: f32, y: f32| RasterVertex {
        win: [x, y, 0.5, 1.0],
        color: [0.0, 0.0, 0.0, 1.0],
        secondary: [0.0, 1.0, 0.0, 1.0],
        ..Default::default()
    };
    let mut r = Renderer::with_scene_size(1);
    r.triangle(&st, &v(0.0, 0.0), &v(40.0, 0.0), &v(0.0, 40.0));
    r.flush();
    assert!(
        read(&f).iter().all(|&p| p == 0xff00_ff00),
        "{:x}",
        read(&f)[0]
    );
}

/// `finish_visiting` visits every tile once, after everything sent is drawn into it: what
/// the visitor reads is the image and count a flush leaves, for every scene size and number
/// of render threads (with scenes in flight at the call, the fused pass is not taken), and a
/// clear-only frame (nothing binned) is visited too.
#[test]
fn finish_visiting_sees_every_tile_drawn() {
    use crate::framebuffer::Run;
    use std::sync::Mutex;
    let tris = random_tris(31, 300);
    let want = draw(&tris, None);
    for (scene, workers) in [
        (None, None),
        (Some(1), Some(1)),
        (Some(7), Some(2)),
        (Some(50), Some(0)),
    ] {
        let (f, states, mut r) = setup(scene, workers);
        for round in 0..2 {
            if round == 0 {
                send(&mut r, &states, &tris);
            }
            let tiles = f.lock().unwrap().tiles().len();
            let seen: Vec<Mutex<Vec<Vec<u32>>>> = (0..tiles).map(|_| Mutex::default()).collect();
            r.finish_visiting(&f, &|i, t| {
                let px = match t.color_view(0) {
                    Run::Data(d) => d.to_vec(),
                    Run::Fill(v, n) => vec![v; n],
                };
                seen[i].lock().unwrap().push(px);
            });
            let g = f.lock().unwrap();
            for (i, t) in g.tiles().iter().enumerate() {
                let s = seen[i].lock().unwrap();
                assert_eq!(s.len(), 1, "tile {i} visited once ({scene:?}, {workers:?})");
                let mut now = Vec::new();
                t.color_view(0).for_each(|p| now.push(p));
                assert!(
                    s[0] == now,
                    "tile {i} seen as drawn ({scene:?}, {workers:?})"
                );
            }
            drop(g);
            assert!(
                (read(&f), r.samples_passed()) == want,
                "{scene:?}, {workers:?}"
            );
        }
    }
}
