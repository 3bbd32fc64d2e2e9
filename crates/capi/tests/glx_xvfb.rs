//! GLX under a private Xvfb (`xvfb::XServer`): a C program that clears a window and reads it
//! back through glReadPixels and XGetImage and checks make-current rules and X errors
//! (`tests/glx/glx_window.c`), glxinfo's strings, and glxgears running for 2 seconds, all
//! against `build/lib` (built by `scripts/build-lib.sh` when missing). Needs Xvfb, cc,
//! glxinfo and glxgears (mesa-utils).

/// The private Xvfb of the GLX crate's tests.
#[path = "../../glx/tests/xvfb/mod.rs"]
mod xvfb;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn lib_dir() -> PathBuf {
    let lib = root().join("build/lib");
    if !lib.join("libsoftgl.so").exists() {
        let ok = Command::new(root().join("scripts/build-lib.sh"))
            .status()
            .expect("run scripts/build-lib.sh")
            .success();
        assert!(ok, "scripts/build-lib.sh failed");
    }
    lib
}

/// The server's display name, for the programs run on it.
fn display_name(x: &xvfb::XServer) -> String {
    // SAFETY: an open display; XDisplayString returns its NUL-terminated name.
    let name = unsafe { std::ffi::CStr::from_ptr((x.x.XDisplayString)(x.dpy)) };
    name.to_string_lossy().into_owned()
}

/// Runs `program` on the server with softgl's libraries (20 s at most).
fn run(display: &str, program: &Path, args: &[&str]) -> Output {
    Command::new("timeout")
        .args(["-k", "5", "20"])
        .arg(program)
        .args(args)
        .env("DISPLAY", display)
        .env("LD_LIBRARY_PATH", lib_dir())
        .output()
        .expect("run program")
}

fn compile(name: &str) -> PathBuf {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let src = root().join(format!("tests/glx/{name}.c"));
    let lib = lib_dir();
    let st = Command::new("cc")
        .args(["-O1", "-Wall", "-Werror", "-o"])
        .arg(&out)
        .arg(&src)
        .arg(format!("-L{}", lib.display()))
        .args(["-lGL", "-lX11", "-lpthread"])
        .status()
        .expect("cc");
    assert!(st.success(), "compiling {}", src.display());
    out
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

#[test]
fn x_programs_on_softgl_glx() {
    use imagetest::xvfb::{need, GLXGEARS, GLXINFO};
    if !need(&[GLXINFO, GLXGEARS]) {
        return;
    }
    let Some(x) = xvfb::XServer::start() else {
        return;
    };
    let display = display_name(&x);

    let o = run(&display, &compile("glx_window"), &[]);
    let t = text(&o);
    assert!(
        o.status.success() && t.contains("0 failed"),
        "glx_window:\n{t}"
    );

    let o = run(&display, Path::new("glxinfo"), &[]);
    let t = text(&o);
    assert!(o.status.success(), "glxinfo:\n{t}");
    for want in [
        "direct rendering: Yes",
        "server glx vendor string: softgl",
        "client glx version string: 1.4",
        "GLX version: 1.4",
        "GLX_ARB_create_context",
        "OpenGL vendor string: softgl",
        "OpenGL version string: 1.5",
    ] {
        assert!(t.contains(want), "glxinfo lacks {want:?}:\n{t}");
    }

    // glxgears draws until killed: timeout's SIGTERM after 2 s gives exit status 124; a crash
    // or an X error exit would give another one.
    let o = Command::new("timeout")
        // stdbuf: glxgears' -info lines would stay in its stdio buffer when it is killed.
        .args(["2", "stdbuf", "-oL", "glxgears", "-info"])
        .env("DISPLAY", &display)
        .env("LD_LIBRARY_PATH", lib_dir())
        .env("vblank_mode", "0")
        .output()
        .expect("glxgears");
    let t = text(&o);
    assert_eq!(o.status.code(), Some(124), "glxgears:\n{t}");
    assert!(t.contains("GL_RENDERER   = softgl"), "glxgears:\n{t}");
    assert!(o.stderr.is_empty(), "glxgears wrote to stderr:\n{t}");
}
