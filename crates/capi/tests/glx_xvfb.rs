//! GLX under a private Xvfb: a C program that clears a window and reads it back through
//! glReadPixels and XGetImage (`tests/glx/glx_window.c`), glxinfo's strings, and glxgears
//! running for 2 seconds, all against `build/lib` (built by `scripts/build-lib.sh` when
//! missing). Needs Xvfb, cc, glxinfo and glxgears (mesa-utils); set SOFTGL_NO_X=1 to skip
//! on a machine without them.

use std::io::Read;
use std::os::fd::{AsRawFd, FromRawFd, OwnedFd};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};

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

/// A private Xvfb, killed (by its pid) when dropped.
struct Xvfb {
    child: Child,
    display: String,
}

impl Xvfb {
    fn start() -> Option<Xvfb> {
        if std::env::var_os("SOFTGL_NO_X").is_some() {
            eprintln!("SOFTGL_NO_X set: skipping the X tests");
            return None;
        }
        let mut fds = [0; 2];
        // SAFETY: pipe() writes two fds into the array.
        assert_eq!(unsafe { libc::pipe(fds.as_mut_ptr()) }, 0);
        // SAFETY: both fds are fresh and owned here.
        let (r, w) = unsafe { (OwnedFd::from_raw_fd(fds[0]), OwnedFd::from_raw_fd(fds[1])) };
        let wfd = w.as_raw_fd();
        let mut cmd = Command::new("Xvfb");
        cmd.args([
            "-displayfd",
            &wfd.to_string(),
            "-screen",
            "0",
            "640x480x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null());
        // SAFETY: the closure only clears FD_CLOEXEC on an fd (async-signal-safe).
        unsafe {
            std::os::unix::process::CommandExt::pre_exec(&mut cmd, move || {
                libc::fcntl(wfd, libc::F_SETFD, 0);
                Ok(())
            });
        }
        let child = cmd
            .spawn()
            .expect("Xvfb not found (install xvfb, or set SOFTGL_NO_X=1)");
        drop(w);
        let mut s = String::new();
        std::fs::File::from(r)
            .read_to_string(&mut s)
            .expect("read display number");
        let n = s.trim();
        assert!(!n.is_empty(), "Xvfb did not report a display");
        Some(Xvfb {
            child,
            display: format!(":{n}"),
        })
    }

    fn run(&self, program: &Path, args: &[&str]) -> Output {
        Command::new("timeout")
            .args(["-k", "5", "20"])
            .arg(program)
            .args(args)
            .env("DISPLAY", &self.display)
            .env("LD_LIBRARY_PATH", lib_dir())
            .output()
            .expect("run program")
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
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
    let Some(x) = Xvfb::start() else { return };

    let o = x.run(&compile("glx_window"), &[]);
    let t = text(&o);
    assert!(
        o.status.success() && t.contains("0 failed"),
        "glx_window:\n{t}"
    );

    let o = x.run(Path::new("glxinfo"), &[]);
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
        .env("DISPLAY", &x.display)
        .env("LD_LIBRARY_PATH", lib_dir())
        .env("vblank_mode", "0")
        .output()
        .expect("glxgears");
    let t = text(&o);
    assert_eq!(o.status.code(), Some(124), "glxgears:\n{t}");
    assert!(t.contains("GL_RENDERER   = softgl"), "glxgears:\n{t}");
    assert!(o.stderr.is_empty(), "glxgears wrote to stderr:\n{t}");
}
