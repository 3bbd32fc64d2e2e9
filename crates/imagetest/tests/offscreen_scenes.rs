//! Rust scenes drawn through the safe offscreen API (`gl::offscreen`) instead of C and OSMesa:
//! each draws what the C scene of the same name draws, and is compared with that scene's Mesa
//! reference, judged by `RUST_SCENES` in crates/imagetest/src/scenes.rs.

use gl::enums::*;
use gl::offscreen::Offscreen;
use gl::Command;
use imagetest::harness::Repo;
use imagetest::scenes::{judge, RUST_SCENES};
use imagetest::Image;

/// tests/scenes/smooth_triangle.c
fn smooth_triangle(off: &mut Offscreen) {
    off.clear_color(0.1, 0.1, 0.1, 1.0);
    off.clear(GL_COLOR_BUFFER_BIT);
    off.ortho(0.0, 30.0, 0.0, 30.0, -1.0, 1.0);
    off.shade_model(GL_SMOOTH);
    off.begin(GL_TRIANGLES);
    off.color3(1.0, 0.0, 0.0);
    off.vertex2(5.0, 5.0);
    off.color3(0.0, 1.0, 0.0);
    off.vertex2(25.0, 5.0);
    off.color3(0.0, 0.0, 1.0);
    off.vertex2(5.0, 25.0);
    off.end();
}

/// tests/scenes/clear_mask_scissor.c
fn clear_mask_scissor(off: &mut Offscreen) {
    let mask = |off: &mut Offscreen, r, g, b, a| off.exec(Command::ColorMask { r, g, b, a });
    let scissor = |off: &mut Offscreen, x, y, w, h| off.exec(Command::Scissor { x, y, w, h });
    off.clear_color(0.2, 0.4, 0.6, 1.0);
    off.clear(GL_COLOR_BUFFER_BIT);
    off.enable(GL_SCISSOR_TEST);
    // (scissor box, colour mask, clear colour)
    type Clear = ([i32; 4], [bool; 4], [f32; 4]);
    let clears: [Clear; 5] = [
        ([16, 16, 100, 100], [true; 4], [1.0, 0.0, 0.0, 1.0]),
        (
            [64, 64, 128, 64],
            [false, true, true, true],
            [1.0, 1.0, 0.0, 1.0],
        ),
        ([200, 10, 40, 236], [true; 4], [0.0, 1.0, 0.0, 0.5]),
        ([-20, 220, 80, 100], [true; 4], [1.0, 1.0, 1.0, 1.0]),
        (
            [10, 140, 60, 60],
            [false, false, true, true],
            [0.9, 0.9, 0.1, 0.25],
        ),
    ];
    for ([x, y, w, h], [r, g, b, a], c) in clears {
        mask(off, r, g, b, a);
        scissor(off, x, y, w, h);
        off.clear_color(c[0], c[1], c[2], c[3]);
        off.clear(GL_COLOR_BUFFER_BIT);
    }
    mask(off, true, false, true, true);
    scissor(off, 90, 150, 100, 80);
    off.exec(Command::MatrixMode {
        mode: GL_PROJECTION,
    });
    off.exec(Command::LoadIdentity);
    off.exec(Command::Ortho {
        l: 0.0,
        r: 256.0,
        b: 0.0,
        t: 256.0,
        n: -1.0,
        f: 1.0,
    });
    off.begin(GL_TRIANGLES);
    off.exec(Command::Color {
        c: [1.0, 1.0, 1.0, 1.0],
    });
    off.vertex2(70.3, 140.6);
    off.vertex2(230.2, 170.1);
    off.vertex2(120.7, 250.4);
    off.end();
    off.disable(GL_SCISSOR_TEST);
    mask(off, true, true, true, true);
}

/// tests/scenes/cull_frontface.c
fn cull_frontface(off: &mut Offscreen) {
    off.clear_color(0.0, 0.0, 0.0, 1.0);
    off.clear(GL_COLOR_BUFFER_BIT);
    // (cull face or 0 for culling off, front face, mirrored)
    let cells = [
        (0, GL_CCW, false),
        (GL_BACK, GL_CCW, false),
        (GL_FRONT, GL_CCW, false),
        (GL_FRONT_AND_BACK, GL_CCW, false),
        (GL_BACK, GL_CW, false),
        (GL_FRONT, GL_CW, true),
    ];
    for (i, (cull, front, mirrored)) in cells.into_iter().enumerate() {
        let (cx, cy) = (i as i32 % 3, i as i32 / 3);
        off.viewport(cx * 85, 256 - (cy + 1) * 128, 85, 128);
        off.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        if cull == 0 {
            off.disable(GL_CULL_FACE);
        } else {
            off.enable(GL_CULL_FACE);
            off.exec(Command::CullFace { mode: cull });
        }
        off.exec(Command::FrontFace { mode: front });
        if mirrored {
            off.scale(-1.0, 1.0, 1.0);
        }
        off.begin(GL_TRIANGLES);
        off.color3(1.0, 0.0, 0.0);
        off.vertex2(-0.9, -0.6);
        off.vertex2(-0.1, -0.5);
        off.vertex2(-0.5, 0.7);
        off.color3(0.0, 0.3, 1.0);
        off.vertex2(0.1, -0.6);
        off.vertex2(0.5, 0.7);
        off.vertex2(0.9, -0.5);
        off.end();
        off.begin(GL_LINES);
        off.color3(1.0, 1.0, 1.0);
        off.vertex2(-0.9, 0.85);
        off.vertex2(0.9, 0.85);
        off.end();
    }
    off.exec(Command::FrontFace { mode: GL_CCW });
    off.disable(GL_CULL_FACE);
}

fn render(name: &str) -> Option<Image> {
    let draw: fn(&mut Offscreen) = match name {
        "clear_mask_scissor" => clear_mask_scissor,
        "cull_frontface" => cull_frontface,
        "smooth_triangle" => smooth_triangle,
        _ => return None,
    };
    let mut off = Offscreen::new(256, 256);
    draw(&mut off);
    Image::from_rgba(off.width(), off.height(), off.read_rgba8())
}

#[test]
fn offscreen_scenes_match_the_references() {
    let repo = Repo::here();
    let mut problems = Vec::new();
    for spec in RUST_SCENES {
        let image = render(spec.name).unwrap_or_else(|| panic!("no Rust scene {}", spec.name));
        let label = format!("rust-{}", spec.name);
        let outcome = repo.check_image(spec.name, &label, &image, spec.tolerance);
        match judge(spec, &outcome) {
            Ok(line) => println!("rust {line}"),
            Err(problem) => problems.push(problem),
        }
    }
    assert!(problems.is_empty(), "\n{}", problems.join("\n"));
}
