//! The scenes at every SIMD level: softgl's kernels are compiled once per instruction-set level
//! and the level is picked at run time (crates/simd), so the image tests, which run at the best
//! level the CPU has, would not see a level that renders differently. Here a scene runs once
//! per level this CPU supports, forced with `SOFTGL_SIMD=<level>`; every run must report that
//! level in GL_RENDERER (`softgl (<level>, N threads)`, so a level that silently falls back to
//! another is caught), and all levels must give byte-identical images (crates/simd: results
//! never depend on the level). crates/imagetest/tests/simd_levels.rs runs it over every scene;
//! scripts/test.sh runs that test as its own step.

use crate::compare::{compare, diff_image};
use crate::harness::{Repo, Target};
use crate::image::Image;
use simd::Level;
use std::path::Path;

/// The levels this CPU can run, lowest first (`scalar`, `sse2`, `avx2`, `avx512`).
pub fn levels() -> Vec<Level> {
    Level::available()
}

/// Checks what a scene run with `SCENE_PRINT_RENDERER=1` wrote to stderr: its GL_RENDERER must
/// name `level`.
pub fn check_level(stderr: &str, level: Level) -> Result<(), String> {
    let renderer = stderr
        .lines()
        .find_map(|l| l.strip_prefix("GL_RENDERER: "))
        .ok_or_else(|| format!("the scene printed no GL_RENDERER line: {stderr:?}"))?;
    let want = format!("softgl ({}, ", level.name());
    if renderer.starts_with(&want) {
        Ok(())
    } else {
        Err(format!(
            "SOFTGL_SIMD={} ran as GL_RENDERER {renderer:?}",
            level.name()
        ))
    }
}

/// Runs the built scene `exe` on softgl at `level`, checking that the level was applied.
pub fn render_at(repo: &Repo, exe: &Path, level: Level) -> Result<Image, String> {
    let env = [("SOFTGL_SIMD", level.name()), ("SCENE_PRINT_RENDERER", "1")];
    let (img, stderr) = repo.run_scene_with(exe, Target::Softgl, &env)?;
    check_level(&stderr, level)?;
    Ok(img)
}

/// Byte-for-byte equality of the image of `level` with the one of `base`; on a difference
/// writes `tests/out/simd-<label>-<level>-diff.png` (base | diff | level) and says where.
pub fn check_identical(
    repo: &Repo,
    label: &str,
    (base, base_img): (Level, &Image),
    (level, img): (Level, &Image),
) -> Result<(), String> {
    if base_img == img {
        return Ok(());
    }
    let c = compare(base_img, img, 0);
    let diff = repo
        .out_dir()
        .join(format!("simd-{label}-{}-diff.png", level.name()));
    let written = diff_image(base_img, img, 0).write_png(&diff);
    Err(format!(
        "{label}: {} differs from {}: {}; {}",
        level.name(),
        base.name(),
        c.summary(base_img, img),
        match written {
            Ok(()) => format!(
                "{} | diff | {} in {}",
                base.name(),
                level.name(),
                diff.display()
            ),
            Err(e) => format!("could not write the diff picture: {e}"),
        }
    ))
}

/// Builds scene `name` once and renders it at every level in `levels`: the images, in the
/// order of `levels`.
pub fn render_at_every_level(
    repo: &Repo,
    name: &str,
    levels: &[Level],
) -> Result<Vec<Image>, String> {
    let exe = repo.build_scene(name, Target::Softgl)?;
    levels
        .iter()
        .map(|&l| render_at(repo, &exe, l).map_err(|e| format!("at {}: {e}", l.name())))
        .collect()
}

/// Checks that every image of `images` (one per level of `levels`) equals the first.
pub fn check_all_identical(
    repo: &Repo,
    label: &str,
    levels: &[Level],
    images: &[Image],
) -> Result<(), String> {
    let (Some(&base), Some(first)) = (levels.first(), images.first()) else {
        return Ok(());
    };
    for (&level, img) in levels.iter().zip(images).skip(1) {
        check_identical(repo, label, (base, first), (level, img))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_renderer_must_name_the_level() {
        let out = "x\nGL_RENDERER: softgl (sse2, 2 threads)\n";
        assert!(check_level(out, Level::Sse2).is_ok());
        assert!(check_level(out, Level::Avx2).is_err());
        assert!(check_level(out, Level::Scalar).is_err());
        assert!(check_level("nothing", Level::Sse2).is_err());
    }

    #[test]
    fn levels_start_with_scalar() {
        let l = levels();
        assert_eq!(l.first(), Some(&Level::Scalar));
        assert!(l.windows(2).all(|w| w[0] < w[1]));
    }

    #[test]
    fn a_different_image_is_reported_with_its_diff_picture() {
        let repo = Repo::here();
        let a = Image::new(4, 4);
        let mut b = a.clone();
        assert!(check_identical(&repo, "selftest", (Level::Scalar, &a), (Level::Sse2, &b)).is_ok());
        b.set_pixel(1, 2, [1, 0, 0, 255]);
        let err =
            check_identical(&repo, "selftest", (Level::Scalar, &a), (Level::Sse2, &b)).unwrap_err();
        let diff = repo.out_dir().join("simd-selftest-sse2-diff.png");
        assert!(err.contains(&diff.display().to_string()), "{err}");
        assert!(diff.exists());
        std::fs::remove_file(&diff).ok();
    }
}
