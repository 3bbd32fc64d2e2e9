//! `softgl run -v` with a real GL program under X: the freeglut program `tests/x11/glut_2d.c`
//! (built against the system's libraries) runs under a private Xvfb through the `softgl`
//! binary, with no `LD_LIBRARY_PATH` of its own. `-v` must name softgl's libGL.so.1 and
//! libGLX.so.0, the program must report a renderer that is not llvmpipe, and its image must
//! match Mesa's reference as the X11 image test requires (judged by the same table entry, so
//! while that entry is an expected failure this must fail too).

use imagetest::harness::{Repo, Target};
use imagetest::scenes::{find, judge};
use imagetest::x11::{self, PROGRAMS};
use imagetest::xvfb::{need, Xvfb, XVFB};
use imagetest::Image;
use std::process::Command;

#[test]
fn softgl_run_runs_a_glut_program_on_softgl() {
    if !need(&[XVFB]) {
        return;
    }
    let repo = Repo::here();
    let lib = repo.ensure_softgl_lib().unwrap();
    let lib = lib.canonicalize().unwrap();
    let spec = find(PROGRAMS, "glut_2d").unwrap();
    let exe = x11::build(&repo, "glut_2d").unwrap();
    let pam = exe.with_extension("softgl-run.pam");
    std::fs::remove_file(&pam).ok();
    let x = Xvfb::start().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(["run", "-v"])
        .arg(&exe)
        .arg(&pam)
        .env("DISPLAY", x.display())
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("SOFTGL_LIB")
        .output()
        .unwrap();
    drop(x);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let softgl = lib.join("libsoftgl.so");
    for name in ["libGL.so.1", "libGLX.so.0"] {
        let line = format!("softgl: {name} -> {}", softgl.display());
        assert!(stderr.contains(&line), "no {line:?} in:\n{stderr}");
    }
    let path = format!("softgl: LD_LIBRARY_PATH={}\n", lib.display());
    assert!(stderr.contains(&path), "no {path:?} in:\n{stderr}");

    let outcome = if out.status.success() {
        x11::check_renderer(&stdout, Target::Softgl)
            .and_then(|()| Image::read_pam(&pam))
            .and_then(|img| {
                repo.check_image(
                    &x11::reference_name("glut_2d"),
                    "softgl-run-glut_2d",
                    &img,
                    spec.tolerance,
                )
            })
    } else {
        Err(format!("exited with {}: {stderr}", out.status))
    };
    match judge(&spec, &outcome) {
        Ok(line) => println!("{line}"),
        Err(problem) => panic!("softgl run: {problem}"),
    }
}
