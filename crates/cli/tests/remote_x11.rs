//! Remote mode of GLX end to end (issue #15): every X11 test program of `tests/x11` (freeglut
//! and plain GLX programs: double- and single-buffered windows, pixmaps, resizes, shared
//! contexts, threads) runs on softgl's libGL under Xvfb with `SOFTGL_SERVER` set to a
//! `softgl serve` on a Unix socket and on TCP loopback, and its image (what it read back and
//! what its window showed) must equal the in-process one pixel for pixel. Mesa's glxgears
//! runs remotely and its window must show its three gears. Bounded in time (the programs'
//! own timeouts).

mod common;

use common::server::{serve, TOKEN};
use imagetest::harness::{Repo, Target};
use imagetest::x11;
use imagetest::xvfb::{need, GLXGEARS, XVFB};

#[test]
fn every_x11_program_renders_remotely_as_in_process() {
    if !need(&[XVFB]) {
        return;
    }
    let repo = Repo::here();
    let server = serve();
    let names = x11::program_names(&repo);
    assert!(names.len() >= 8, "only {} X11 programs found", names.len());
    let mut failures = Vec::new();
    for name in &names {
        let local = match x11::render(&repo, name, Target::Softgl) {
            Ok(img) => img,
            Err(e) => {
                failures.push(format!("{name}: in process: {e}"));
                continue;
            }
        };
        for (addr, tiles) in [(&server.unix, "raw"), (&server.tcp, "lz4")] {
            let envs = [
                ("SOFTGL_SERVER", addr.as_str()),
                ("SOFTGL_TILES", tiles),
                ("SOFTGL_TOKEN", TOKEN),
            ];
            match x11::render_with(&repo, name, Target::Softgl, &envs) {
                Ok(img) if img == local => {}
                Ok(img) => {
                    let out = repo.out_dir().join(format!("remote-{name}.png"));
                    img.write_png(&out).ok();
                    failures.push(format!(
                        "{name} over {addr}: image differs (in {})",
                        out.display()
                    ))
                }
                Err(e) => failures.push(format!("{name} over {addr}: {e}")),
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures of {} programs:\n{}",
        failures.len(),
        names.len(),
        failures.join("\n")
    );
}

#[test]
fn glxgears_runs_remotely() {
    if !need(&[XVFB, GLXGEARS]) {
        return;
    }
    let repo = Repo::here();
    let server = serve();
    for addr in [&server.unix, &server.tcp] {
        let envs = server.env(addr);
        let (status, img) = x11::glxgears_with(&repo, Target::Softgl, 2, &[], &envs)
            .unwrap_or_else(|e| panic!("glxgears over {addr}: {e}"));
        assert!(
            status.success(),
            "glxgears over {addr} exited with {status}"
        );
        let counts = x11::gear_pixels(&img);
        let min = img.width as usize * img.height as usize / 100;
        assert!(
            counts.iter().all(|&c| c >= min),
            "glxgears over {addr}: {counts:?} red/green/blue pixels, fewer than {min}"
        );
    }
}
