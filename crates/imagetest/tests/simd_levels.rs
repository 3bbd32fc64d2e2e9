//! The scene image tests at every SIMD level this CPU has ([`imagetest::levels`]): each scene of
//! `tests/scenes` is rendered on softgl once per level (`SOFTGL_SIMD=scalar`, `sse2`, `avx2`,
//! `avx512` as far as the CPU goes), every run must report its level in GL_RENDERER, every
//! level's image must equal the scalar one byte for byte, and the scalar image is judged
//! against Mesa's reference by the scene table (the default run of tests/scenes.rs judges the
//! best level). Ignored by a plain `cargo test` (it renders every scene several times); its
//! own step of scripts/test.sh runs it:
//! `cargo test -p softgl-imagetest --test simd_levels -- --ignored --nocapture`.
//! Set `SCENES=name,name` to run only some.

use imagetest::harness::Repo;
use imagetest::levels::{self, check_all_identical, render_at_every_level};
use imagetest::scenes::{judge, SCENES};

fn wanted(name: &str) -> bool {
    std::env::var("SCENES").map_or(true, |s| s.split(',').any(|n| n.trim() == name))
}

#[test]
#[ignore = "renders every scene once per SIMD level: run by scripts/test.sh with --ignored"]
fn every_simd_level_renders_every_scene_identically() {
    let repo = Repo::here();
    let levels = levels::levels();
    let names: Vec<&str> = levels.iter().map(|l| l.name()).collect();
    println!("SIMD levels of this CPU: {}", names.join(" "));
    assert!(
        levels.len() >= 2 || cfg!(not(target_arch = "x86_64")),
        "x86_64 has at least scalar and sse2, found {names:?}"
    );
    let mut problems = Vec::new();
    for spec in SCENES.iter().filter(|s| wanted(s.name)) {
        let rendered = render_at_every_level(&repo, spec.name, &levels);
        // Different images at different levels are a failure whatever the table expects.
        if let Ok(images) = &rendered {
            if let Err(e) = check_all_identical(&repo, spec.name, &levels, images) {
                println!("FAILED {e}");
                problems.push(e);
                continue;
            }
        }
        let label = format!("scalar-{}", spec.name);
        let outcome = rendered
            .and_then(|images| repo.check_image(spec.name, &label, &images[0], spec.tolerance));
        match judge(spec, &outcome) {
            Ok(line) => println!("{line} at {}", names.join(", ")),
            Err(problem) => {
                println!("{problem}");
                problems.push(problem);
            }
        }
    }
    assert!(problems.is_empty(), "\n{}", problems.join("\n"));
}
