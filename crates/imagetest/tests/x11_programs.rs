//! The X11 tests: every program of `tests/x11` run on softgl (`LD_LIBRARY_PATH=build/lib`)
//! under its own Xvfb, compared with Mesa's reference in `tests/refs/x11`, judged by the table
//! in `crates/imagetest/src/x11.rs`; and glxgears on softgl. Set `X11=name,name` to run only
//! some programs. Without Xvfb (or glxgears) they fail unless `SOFTGL_SKIP_X=1`
//! ([`imagetest::xvfb::need`]).

use imagetest::harness::{Repo, Target};
use imagetest::scenes::{find, judge_all, Expect};
use imagetest::x11::{self, PROGRAMS};
use imagetest::xvfb::{need, GLXGEARS, XVFB};
use imagetest::{compare::reproduces, Image};

fn wanted(name: &str) -> bool {
    std::env::var("X11").map_or(true, |s| s.split(',').any(|n| n.trim() == name))
}

#[test]
fn every_program_has_a_table_entry_and_a_reference() {
    let repo = Repo::here();
    let names = x11::program_names(&repo);
    assert!(names.len() >= 8, "only {} programs found", names.len());
    for name in &names {
        assert!(
            find(PROGRAMS, name).is_some(),
            "tests/x11/{name}.c has no entry in crates/imagetest/src/x11.rs"
        );
        assert!(
            repo.reference(&x11::reference_name(name)).exists(),
            "no reference for {name}: run scripts/gen-x11-refs.sh {name}"
        );
    }
    for spec in PROGRAMS {
        assert!(
            names.iter().any(|n| n == spec.name),
            "table entry {} has no tests/x11/{}.c",
            spec.name,
            spec.name
        );
    }
}

/// The references are Mesa's output: running the programs on Mesa again must give them again
/// (this checks the harness, the X server set-up and that the programs are deterministic).
#[test]
fn mesa_reproduces_the_references() {
    if !need(&[XVFB]) {
        return;
    }
    let repo = Repo::here();
    let mut problems = Vec::new();
    for name in x11::program_names(&repo).iter().filter(|n| wanted(n)) {
        let result = x11::render(&repo, name, Target::Mesa).and_then(|img| {
            reproduces(
                &Image::read_png(&repo.reference(&x11::reference_name(name)))?,
                &img,
            )
        });
        if let Err(e) = result {
            problems.push(format!("{name}: {e}"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn softgl_matches_the_references() {
    if !need(&[XVFB]) {
        return;
    }
    let repo = Repo::here();
    let (report, problems) = judge_all(PROGRAMS.iter().filter(|s| wanted(s.name)), |spec| {
        x11::check(&repo, spec)
    });
    println!("{}", report.join("\n"));
    assert!(problems.is_empty(), "\n{}", problems.join("\n"));
}

/// glxgears (300x300) for 2 seconds: it must exit by itself with status 0 when sent Escape,
/// and its window must show all three gears (at least 1% of the pixels each mostly red, green
/// and blue). `on` is the implementation, `expect` what is expected of it.
fn glxgears_on(target: Target, expect: Expect) {
    if !wanted("glxgears") || !need(&[XVFB, GLXGEARS]) {
        return;
    }
    let repo = Repo::here();
    let outcome = x11::glxgears(&repo, target, 2, &[]).and_then(|(status, img)| {
        let counts = x11::gear_pixels(&img);
        let min = img.width as usize * img.height as usize / 100;
        if !status.success() {
            Err(format!("glxgears exited with {status}"))
        } else if counts.iter().any(|&c| c < min) {
            let out = repo.out_dir().join(format!("glxgears-{target:?}.png"));
            img.write_png(&out).ok();
            Err(format!(
                "the window does not show three gears: {counts:?} red/green/blue pixels of \
                 {}x{}, fewer than {min} (picture in {})",
                img.width,
                img.height,
                out.display()
            ))
        } else {
            Ok(counts)
        }
    });
    match (expect, outcome) {
        (Expect::Pass, Ok(counts)) => println!("glxgears on {target:?}: {counts:?}"),
        (Expect::Pass, Err(e)) => panic!("glxgears on {target:?}: {e}"),
        (Expect::Fail(why), Err(e)) => println!("xfail glxgears on {target:?} ({why}): {e}"),
        (Expect::Fail(_), Ok(_)) => panic!(
            "glxgears passes on {target:?} but is listed as an expected failure: set GLXGEARS \
             to Expect::Pass in crates/imagetest/src/x11.rs"
        ),
    }
}

#[test]
fn glxgears_runs_on_softgl() {
    glxgears_on(Target::Softgl, x11::GLXGEARS);
}

/// The same check on Mesa: shows that it can pass.
#[test]
fn glxgears_runs_on_mesa() {
    glxgears_on(Target::Mesa, Expect::Pass);
}
