//! `softgl demo [DIR] [--size N]`: renders the topics of the classic OpenGL course slides
//! through `gl::offscreen` (no C, no window system) and writes one PNG per scene.
use crate::png_out::write_rgba;
use gl::enums::*;
use gl::offscreen::Offscreen;
use gl::Command;
use std::path::PathBuf;
use std::process::ExitCode;

type Scene = fn(&mut Offscreen);

/// The demo scenes: file name, what it shows, how it is drawn.
pub const SCENES: &[(&str, &str, Scene)] = &[
    ("primitives", "the ten glBegin modes", primitives),
    (
        "smooth_shading",
        "a Gouraud-shaded triangle",
        smooth_shading,
    ),
    (
        "depth_buffer",
        "two interpenetrating triangles, depth-tested",
        depth_buffer,
    ),
    (
        "perspective_cube",
        "a rotated solid cube through glFrustum",
        perspective_cube,
    ),
    ("clipping", "near-plane and user-plane clipping", clipping),
    (
        "polygon_modes",
        "GL_FILL, GL_LINE and GL_POINT",
        polygon_modes,
    ),
    (
        "display_lists",
        "one display list called twelve times",
        display_lists,
    ),
];

const PALETTE: [[f32; 3]; 6] = [
    [1.0, 0.2, 0.2],
    [0.2, 1.0, 0.2],
    [0.3, 0.4, 1.0],
    [1.0, 1.0, 0.2],
    [0.2, 1.0, 1.0],
    [1.0, 0.3, 1.0],
];

fn color(off: &mut Offscreen, i: usize) {
    let [r, g, b] = PALETTE[i % PALETTE.len()];
    off.color3(r, g, b);
}

/// Starts a scene: clears to dark blue with depth, a [-1,1] orthographic view.
fn start(off: &mut Offscreen) {
    off.clear_color(0.05, 0.05, 0.15, 1.0);
    off.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    off.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
}

/// Viewport cell (cx, cy from the top) of a cols x rows grid.
fn cell(off: &mut Offscreen, cx: u32, cy: u32, cols: u32, rows: u32) {
    let (w, h) = (off.width() / cols, off.height() / rows);
    let y = off.height() - (cy + 1) * h;
    off.viewport((cx * w) as i32, y as i32, w as i32, h as i32);
}

fn primitives(off: &mut Offscreen) {
    start(off);
    off.exec(Command::PointSize { size: 4.0 });
    let modes = [
        GL_POINTS,
        GL_LINES,
        GL_LINE_STRIP,
        GL_LINE_LOOP,
        GL_TRIANGLES,
        GL_TRIANGLE_STRIP,
        GL_TRIANGLE_FAN,
        GL_QUADS,
        GL_QUAD_STRIP,
        GL_POLYGON,
    ];
    for (i, &mode) in modes.iter().enumerate() {
        cell(off, i as u32 % 4, i as u32 / 4, 4, 3);
        off.begin(mode);
        let ring = matches!(mode, GL_LINE_LOOP | GL_TRIANGLE_FAN | GL_POLYGON);
        for k in 0..6 {
            color(off, k);
            if ring {
                let a = k as f32 * std::f32::consts::TAU / 6.0 + 0.2;
                off.vertex2(0.8 * a.cos(), 0.8 * a.sin());
            } else if mode == GL_QUADS {
                let (x, y) = [(-0.9, -0.8), (-0.1, -0.8), (-0.1, 0.0), (-0.9, 0.0)][k % 4];
                off.vertex2(x + 0.9 * (k / 4) as f32, y + 0.8 * (k / 4) as f32);
            } else {
                let y = if k % 2 == 0 { -0.6 } else { 0.6 };
                off.vertex2(-0.8 + k as f32 * 0.32, y);
            }
        }
        if mode == GL_QUADS {
            for k in 6..8 {
                color(off, k);
                let (x, y) = [(-0.1, 0.0), (0.8, 0.0), (0.8, 0.8), (-0.1, 0.8)][k % 4];
                off.vertex2(x + 0.05, y + 0.05);
            }
        }
        off.end();
    }
}

fn smooth_shading(off: &mut Offscreen) {
    start(off);
    off.shade_model(GL_SMOOTH);
    off.begin(GL_TRIANGLES);
    for (i, (x, y)) in [(-0.8, -0.7), (0.8, -0.7), (0.0, 0.8)]
        .into_iter()
        .enumerate()
    {
        color(off, i);
        off.vertex2(x, y);
    }
    off.end();
}

fn depth_buffer(off: &mut Offscreen) {
    start(off);
    off.enable(GL_DEPTH_TEST);
    for (i, z) in [(0usize, 0.8f32), (1, -0.8)] {
        color(off, i);
        off.begin(GL_TRIANGLES);
        let s = if i == 0 { 1.0 } else { -1.0 };
        off.vertex3(-0.8 * s, -0.7, z);
        off.vertex3(0.8 * s, -0.2, z);
        off.vertex3(0.0, 0.8, -z);
        off.end();
    }
    off.disable(GL_DEPTH_TEST);
}

/// The six faces of the unit cube, counter-clockwise seen from outside.
const CUBE: [[[f32; 3]; 4]; 6] = [
    [[-1., -1., 1.], [1., -1., 1.], [1., 1., 1.], [-1., 1., 1.]],
    [
        [1., -1., -1.],
        [-1., -1., -1.],
        [-1., 1., -1.],
        [1., 1., -1.],
    ],
    [[1., -1., 1.], [1., -1., -1.], [1., 1., -1.], [1., 1., 1.]],
    [
        [-1., -1., -1.],
        [-1., -1., 1.],
        [-1., 1., 1.],
        [-1., 1., -1.],
    ],
    [[-1., 1., 1.], [1., 1., 1.], [1., 1., -1.], [-1., 1., -1.]],
    [
        [-1., -1., -1.],
        [1., -1., -1.],
        [1., -1., 1.],
        [-1., -1., 1.],
    ],
];

fn cube(off: &mut Offscreen) {
    off.begin(GL_QUADS);
    for (i, face) in CUBE.iter().enumerate() {
        color(off, i);
        for v in face {
            off.vertex3(v[0], v[1], v[2]);
        }
    }
    off.end();
}

fn perspective_cube(off: &mut Offscreen) {
    start(off);
    off.frustum(-1.0, 1.0, -1.0, 1.0, 1.5, 20.0);
    off.translate(0.0, 0.0, -5.0);
    off.rotate(30.0, 1.0, 0.0, 0.0);
    off.rotate(40.0, 0.0, 1.0, 0.0);
    off.enable(GL_DEPTH_TEST);
    off.enable(GL_CULL_FACE);
    cube(off);
    off.disable(GL_CULL_FACE);
    off.disable(GL_DEPTH_TEST);
}

fn clipping(off: &mut Offscreen) {
    start(off);
    off.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    off.exec(Command::ClipPlane {
        plane: GL_CLIP_PLANE0,
        eq: [1.0, -1.0, 0.0, 0.5],
    });
    off.enable(GL_CLIP_PLANE0);
    off.shade_model(GL_SMOOTH);
    off.begin(GL_TRIANGLES);
    for (i, v) in [[-2.0, -1.5, -3.0], [1.0, -1.0, 1.0], [0.5, 2.0, -3.0]]
        .into_iter()
        .enumerate()
    {
        color(off, i);
        off.vertex3(v[0], v[1], v[2]);
    }
    off.end();
    off.disable(GL_CLIP_PLANE0);
}

fn polygon_modes(off: &mut Offscreen) {
    start(off);
    off.exec(Command::PointSize { size: 5.0 });
    for (i, mode) in [GL_FILL, GL_LINE, GL_POINT].into_iter().enumerate() {
        cell(off, i as u32, 0, 3, 1);
        off.exec(Command::PolygonMode {
            face: GL_FRONT_AND_BACK,
            mode,
        });
        off.begin(GL_POLYGON);
        for k in 0..5 {
            color(off, k);
            let a = k as f32 * std::f32::consts::TAU / 5.0 + 0.3;
            off.vertex2(0.8 * a.cos(), 0.5 * a.sin());
        }
        off.end();
    }
    off.exec(Command::PolygonMode {
        face: GL_FRONT_AND_BACK,
        mode: GL_FILL,
    });
}

fn display_lists(off: &mut Offscreen) {
    start(off);
    let list = off.exec(Command::GenLists { range: 1 }).as_int().max(1) as u32;
    off.exec(Command::NewList {
        list,
        mode: GL_COMPILE,
    });
    off.begin(GL_TRIANGLES);
    off.vertex2(0.0, 0.0);
    off.vertex2(0.15, 0.0);
    off.vertex2(0.075, 0.2);
    off.end();
    off.exec(Command::EndList);
    for i in 0..12 {
        off.push_matrix();
        off.rotate(i as f32 * 30.0, 0.0, 0.0, 1.0);
        off.translate(0.6, 0.0, 0.0);
        color(off, i);
        off.exec(Command::CallList { list });
        off.pop_matrix();
    }
}

/// Renders every scene into `dir`, returning the files written.
pub fn render_all(dir: &std::path::Path, size: u32) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut written = Vec::new();
    for (name, _, draw) in SCENES {
        let mut off = Offscreen::new(size, size);
        draw(&mut off);
        let err = off.error();
        if err != 0 {
            eprintln!("softgl demo: {name} raised GL error 0x{err:04x}");
        }
        let path = dir.join(format!("{name}.png"));
        let pixels = off.read_rgba8();
        if pixels.chunks_exact(4).all(|p| p == &pixels[..4]) {
            eprintln!("softgl demo: {name} is one flat colour: nothing was drawn");
        }
        write_rgba(&path, size, size, &pixels)?;
        written.push(path);
    }
    Ok(written)
}

pub fn main(args: &[String]) -> Result<ExitCode, String> {
    let mut dir = PathBuf::from("demo-out");
    let mut size = 256;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--size" => {
                size = it
                    .next()
                    .and_then(|s| s.parse().ok())
                    .filter(|&s| (16..=4096).contains(&s))
                    .ok_or("--size needs a number from 16 to 4096")?;
            }
            _ if a.starts_with('-') => return Err(format!("unknown demo option {a}")),
            _ => dir = PathBuf::from(a),
        }
    }
    let files = render_all(&dir, size)?;
    for ((_, what, _), path) in SCENES.iter().zip(&files) {
        println!("{:<40} {what}", path.display());
    }
    let shown = dir.canonicalize().unwrap_or(dir);
    println!("{} demo images in {}", files.len(), shown.display());
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demo_writes_one_png_per_scene() {
        let dir = std::env::temp_dir().join(format!("softgl-demo-{}", std::process::id()));
        let files = render_all(&dir, 32).unwrap();
        assert_eq!(files.len(), SCENES.len());
        for f in &files {
            let decoder = png::Decoder::new(std::fs::File::open(f).unwrap());
            let info = decoder.read_info().unwrap().info().clone();
            assert_eq!((info.width, info.height), (32, 32), "{}", f.display());
        }
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn bad_options_are_refused() {
        assert!(main(&["--size".into(), "3".into()]).is_err());
        assert!(main(&["--frobnicate".into()]).is_err());
    }
}
