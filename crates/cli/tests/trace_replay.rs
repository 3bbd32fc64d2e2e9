//! Capture and replay end to end (issue #15): every C scene of `tests/scenes` runs on softgl's
//! libOSMesa with `SOFTGL_TRACE` set, then `softgl replay --png` renders the trace again; the
//! replay's last frame (the scene's final glFinish) must equal the image the scene wrote, pixel
//! for pixel. A scene that writes an image it computed itself (`scene_set_output`, from
//! glReadPixels results) instead of its colour buffer has no frame to compare with: it is
//! replayed (the replay must succeed and give a frame) but not compared.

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
    let exe = repo.build_scene(name, Target::Softgl)?;
    let trace = tmp.join(format!("{name}.trace"));
    let (live, stderr) = repo.run_scene_with(
        &exe,
        Target::Softgl,
        &[("SOFTGL_TRACE", trace.to_str().unwrap())],
    )?;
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
