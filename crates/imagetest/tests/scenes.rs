//! The image tests: every C scene of `tests/scenes` rendered on softgl (its libOSMesa in
//! `build/lib`) against Mesa's reference in `tests/refs`, judged by the table in
//! `crates/imagetest/src/scenes.rs`. Set `SCENES=name,name` to run only some.

use imagetest::harness::{Repo, Target};
use imagetest::scenes::{find, judge_all, SCENES};
use imagetest::{compare::reproduces, Image, Tolerance};

fn selected() -> Option<Vec<String>> {
    std::env::var("SCENES")
        .ok()
        .map(|s| s.split(',').map(|n| n.trim().to_string()).collect())
}

fn wanted(name: &str) -> bool {
    selected().is_none_or(|names| names.iter().any(|n| n == name))
}

#[test]
fn every_scene_has_a_table_entry_and_a_reference() {
    let repo = Repo::here();
    let names = repo.scene_names();
    assert!(names.len() >= 15, "only {} scenes found", names.len());
    for name in &names {
        assert!(
            find(SCENES, name).is_some(),
            "tests/scenes/{name}.c has no entry in crates/imagetest/src/scenes.rs"
        );
        assert!(
            repo.reference(name).exists(),
            "no reference for {name}: run scripts/gen-refs.sh {name}"
        );
    }
    for spec in SCENES {
        assert!(
            names.iter().any(|n| n == spec.name),
            "table entry {} has no tests/scenes/{}.c",
            spec.name,
            spec.name
        );
    }
}

/// The references are Mesa's output: rebuilding the scenes against Mesa must give them again
/// (this checks the harness and that scenes are deterministic). Nearly bit for bit: llvmpipe's
/// generated code depends on the CPU's vector width, so a machine other than the one that made
/// the references may round a few values differently.
#[test]
fn mesa_reproduces_the_references() {
    let repo = Repo::here();
    let mut problems = Vec::new();
    for name in repo.scene_names().iter().filter(|n| wanted(n)) {
        let result = repo
            .render_scene(name, Target::Mesa)
            .and_then(|img| reproduces(&Image::read_png(&repo.reference(name))?, &img));
        if let Err(e) = result {
            problems.push(format!("{name}: {e}"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn softgl_matches_the_references() {
    let repo = Repo::here();
    let (report, problems) = judge_all(SCENES.iter().filter(|s| wanted(s.name)), |spec| {
        repo.check_scene(spec.name, spec.tolerance)
    });
    println!("{}", report.join("\n"));
    assert!(problems.is_empty(), "\n{}", problems.join("\n"));
}

/// A wrong image fails with the numbers and leaves the expected | diff | actual picture where
/// the message says; the right one passes.
#[test]
fn a_failed_comparison_writes_the_diff_picture() {
    let repo = Repo::here();
    let reference = Image::read_png(&repo.reference("smooth_triangle")).unwrap();
    let tol = Tolerance::DEFAULT;
    assert!(repo
        .check_image("smooth_triangle", "selftest-right", &reference, tol)
        .is_ok());
    let blank = Image::new(reference.width, reference.height);
    let err = repo
        .check_image("smooth_triangle", "selftest-wrong", &blank, tol)
        .unwrap_err();
    let diff = repo.out_dir().join("selftest-wrong-diff.png");
    assert!(err.contains(&diff.display().to_string()), "{err}");
    let picture = Image::read_png(&diff).unwrap();
    assert_eq!(
        (picture.width, picture.height),
        (3 * reference.width, reference.height)
    );
    assert!(err.contains("pixels differ"), "{err}");
    std::fs::remove_file(&diff).ok();
}
