//! Capture and replay end to end (issue #15): every C scene of `tests/scenes` runs on softgl's
//! libOSMesa with `SOFTGL_TRACE` set, then `softgl replay --png` renders the trace again; the
//! replay's last frame (the scene's final glFinish) must equal the image the scene wrote, pixel
//! for pixel. A scene that writes an image it computed itself (`scene_set_output`, from
//! glReadPixels results) instead of its colour buffer has no frame to compare with: it is
//! replayed (the replay must succeed and give a frame) but not compared. A few scenes are
//! traced while they render remotely (`SOFTGL_SERVER`), with the same check. The last test
//! traces a GLX program under Xvfb.

mod common;

use imagetest::harness::{Repo, Target};
use imagetest::Image;
use std::path::Path;
use std::process::Command;

/// The PNGs `softgl replay --png DIR` wrote, in frame order.
fn frames(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .collect();
    v.sort();
    v
}

fn replay_scene(repo: &Repo, tmp: &Path, name: &str) -> Result<(), String> {
    replay_scene_with(repo, tmp, name, &[])
}

/// `replay_scene` with more environment variables for the traced run.
fn replay_scene_with(
    repo: &Repo,
    tmp: &Path,
    name: &str,
    envs: &[(&str, &str)],
) -> Result<(), String> {
    let exe = repo.build_scene(name, Target::Softgl)?;
    let trace = tmp.join(format!("{name}.trace"));
    let mut all = vec![("SOFTGL_TRACE", trace.to_str().unwrap())];
    all.extend_from_slice(envs);
    let (live, stderr) = repo.run_scene_with(&exe, Target::Softgl, &all)?;
    if !stderr.trim().is_empty() {
        return Err(format!("{name}: the traced run printed: {stderr}"));
    }
    let dir = tmp.join(name);
    std::fs::create_dir_all(&dir).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .arg("replay")
        .arg(&trace)
        .arg("--png")
        .arg(&dir)
        .output()
        .map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!(
            "{name}: softgl replay exited with {}: {}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let pngs = frames(&dir);
    let Some(last) = pngs.last() else {
        return Err(format!("{name}: the replay wrote no frame"));
    };
    let replayed = Image::read_png(last)?;
    let own_output = std::fs::read_to_string(repo.scene_source(name))
        .map_err(|e| e.to_string())?
        .contains("scene_set_output(");
    if replayed != live && !own_output {
        let bad = (0..live.height)
            .flat_map(|y| (0..live.width).map(move |x| (x, y)))
            .filter(|&(x, y)| replayed.pixel(x, y) != live.pixel(x, y))
            .count();
        return Err(format!(
            "{name}: replayed frame {} differs from the live image in {bad} pixels",
            last.display()
        ));
    }
    Ok(())
}

#[test]
fn every_scene_replays_pixel_for_pixel() {
    let repo = Repo::here();
    let tmp = tempfile::tempdir().unwrap();
    let names = repo.scene_names();
    assert!(names.len() >= 40, "only {} scenes found", names.len());
    let failures: Vec<String> = names
        .iter()
        .filter_map(|n| replay_scene(&repo, tmp.path(), n).err())
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} scenes:\n{}",
        failures.len(),
        names.len(),
        failures.join("\n")
    );
}

/// Capture in remote mode records the drawable (not the replica's 1x1 framebuffer) and the
/// same commands: the replay equals the live remote image.
#[test]
fn remote_scenes_replay_pixel_for_pixel() {
    let repo = Repo::here();
    let tmp = tempfile::tempdir().unwrap();
    let server = common::server::serve();
    let names = repo.scene_names();
    let picked: Vec<&String> = names.iter().step_by(8).collect();
    assert!(picked.len() >= 5, "only {} scenes picked", picked.len());
    let failures: Vec<String> = picked
        .iter()
        .filter_map(|n| replay_scene_with(&repo, tmp.path(), n, &server.env(&server.unix)).err())
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A GLX program under Xvfb: `tests/x11/gears.c` (glxgears' picture, display lists, freeglut,
/// double-buffered) traced through softgl's libGL. Its output is the back buffer read before
/// glutSwapBuffers, then the window: the replay's frame at that swap must equal the left half.
#[test]
fn a_glx_program_replays_its_swapped_frame() {
    use imagetest::xvfb::{need, Xvfb, XVFB};
    if !need(&[XVFB]) {
        return;
    }
    let repo = Repo::here();
    let lib = repo.ensure_softgl_lib().unwrap();
    let exe = imagetest::x11::build(&repo, "gears").unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let pam = tmp.path().join("gears.pam");
    let trace = tmp.path().join("gears.trace");
    let x = Xvfb::start().unwrap();
    let out = Command::new(&exe)
        .arg(&pam)
        .env("DISPLAY", x.display())
        .env("LD_LIBRARY_PATH", &lib)
        .env("SOFTGL_TRACE", &trace)
        .output()
        .unwrap();
    drop(x);
    assert!(
        out.status.success(),
        "gears exited with {}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let live = Image::read_pam(&pam).unwrap();
    let dir = tmp.path().join("frames");
    std::fs::create_dir_all(&dir).unwrap();
    let r = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .arg("replay")
        .arg(&trace)
        .arg("--png")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let pngs = frames(&dir);
    let frame = Image::read_png(pngs.last().expect("no frame replayed")).unwrap();
    assert_eq!(live.width, 2 * frame.width, "output = back | window");
    assert_eq!(live.height, frame.height);
    let mut bad = 0;
    for y in 0..frame.height {
        for x in 0..frame.width {
            bad += (live.pixel(x, y) != frame.pixel(x, y)) as usize;
        }
    }
    assert_eq!(
        bad, 0,
        "pixels of the replayed swap differ from the live back buffer"
    );
}
