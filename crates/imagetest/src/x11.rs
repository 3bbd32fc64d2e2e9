//! The X11 test programs of `tests/x11` (freeglut and plain GLX programs) run under a private
//! Xvfb ([`crate::xvfb`]) on softgl or on Mesa, and their table.
//!
//! A program is built once with `cc`, linked `-lglut -lGLU -lGL -lX11` against the system's
//! libraries, and the same binary runs on both: on Mesa (llvmpipe, the system libGL; how the
//! references `tests/refs/x11/<name>.png` are made by `scripts/gen-x11-refs.sh`) and on
//! softgl, with `LD_LIBRARY_PATH=build/lib` so that softgl's `libGL.so.1` replaces glvnd's
//! wholesale (what a user of the drop-in library does). Each program writes its read-backs as
//! one PAM image and prints `renderer=<GL_RENDERER>`, which is checked to be the implementation
//! asked for.
//!
//! The table works like the scene table ([`crate::scenes`]): an [`Expect::Fail`] entry must
//! still fail, and starts failing the test when it passes.

use crate::harness::{wait_with_timeout, Repo, Target};
use crate::image::Image;
use crate::scenes::{Expect, SceneSpec};
use crate::xvfb::Xvfb;
use crate::{Comparison, Tolerance};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::sync::Mutex;
use std::time::Duration;

/// How long one program may run before it counts as hung.
const PROGRAM_TIMEOUT: Duration = Duration::from_secs(120);

/// Programs in `tests/x11` that are tools of the tests, not tests.
pub const TOOLS: &[&str] = &["xgrab"];

/// Check groups of the programs that llvmpipe's GLX (Mesa 22.3, DRI swrast) gets wrong; the
/// reference runs switch them off with `X11TEST_SKIP` (see `tests/x11/x11test.h`). Their
/// read-backs are never part of an image: the programs compare them with read-backs that are.
pub const MESA_SKIPS: &[(&str, &str)] = &[
    (
        "front_read",
        "after glXSwapBuffers llvmpipe's GL_FRONT is not what the window shows (piglit's \
         read-front fails on llvmpipe too), and drawing into GL_FRONT then shows that stale \
         front",
    ),
    (
        "pixmap_xgetimage",
        "llvmpipe never writes GL rendering into the X pixmap of a GLX pixmap: XGetImage \
         of it stays black after glXWaitGL",
    ),
];

const fn program(name: &'static str, tolerance: Tolerance, expect: Expect) -> SceneSpec {
    SceneSpec {
        name,
        tolerance,
        expect,
    }
}

/// Lit, smooth-shaded curved surfaces: colour rounding and edge pixels differ a little more.
const LIT: Tolerance = Tolerance {
    channel: 3,
    max_fraction: 0.02,
};
/// Bitmap text and 1-pixel lines: pixel-exact in principle, a few rounded edges allowed.
const EXACT: Tolerance = Tolerance::DEFAULT;

/// The X11 programs (`tests/x11/<name>.c`, reference `tests/refs/x11/<name>.png`).
pub const PROGRAMS: &[SceneSpec] = &[
    // glxgears' picture at a fixed angle: flat-shaded lit quads, one smooth cylinder per gear.
    program("gears", LIT, Expect::Pass),
    program("glut_2d", EXACT, Expect::Pass),
    program("glut_lit", LIT, Expect::Pass),
    program("glut_text", EXACT, Expect::Pass),
    program("glx_frontback", EXACT, Expect::Pass),
    program("glx_pixmap", EXACT, Expect::Pass),
    program("glx_resize", EXACT, Expect::Pass),
    program("glx_share", EXACT, Expect::Pass),
    program("glx_threads", EXACT, Expect::Pass),
];

/// What softgl's glxgears test expects (crates/imagetest/tests/x11_programs.rs).
pub const GLXGEARS: Expect = Expect::Pass;

/// The reference of program `name`, relative to `tests/refs` (for [`Repo::reference`]).
pub fn reference_name(name: &str) -> String {
    format!("x11/{name}")
}

/// The names of the test programs in `tests/x11` (every `.c` file but the [`TOOLS`]), sorted.
pub fn program_names(repo: &Repo) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(repo.root.join("tests/x11"))
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter_map(|e| {
                    let p = e.path();
                    (p.extension()? == "c").then(|| p.file_stem()?.to_str().map(String::from))?
                })
                .filter(|n| !TOOLS.contains(&n.as_str()))
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

fn build_dir(repo: &Repo) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo.root.join("target"))
        .join("imagetest/x11")
}

/// Compiles `tests/x11/<name>.c` (a test program or a tool), returning the executable.
///
/// The tests of one process run in parallel and several of them run the same programs, so
/// each program is built once per process (the others wait for it), into a temporary file
/// renamed into place: a program being run is never rewritten underneath it.
pub fn build(repo: &Repo, name: &str) -> Result<PathBuf, String> {
    static BUILT: Mutex<BTreeMap<String, Result<PathBuf, String>>> = Mutex::new(BTreeMap::new());
    let mut built = BUILT.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(r) = built.get(name) {
        return r.clone();
    }
    let r = build_uncached(repo, name);
    built.insert(name.to_string(), r.clone());
    r
}

fn build_uncached(repo: &Repo, name: &str) -> Result<PathBuf, String> {
    let dir = build_dir(repo);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let exe = dir.join(name);
    let tmp = dir.join(format!(".{name}.tmp{}", std::process::id()));
    let src = repo.root.join("tests/x11").join(format!("{name}.c"));
    let out = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-std=gnu11", "-O1", "-Wall", "-Werror", "-pthread", "-o"])
        .arg(&tmp)
        .arg(&src)
        .args(["-lglut", "-lGLU", "-lGL", "-lX11", "-lm"])
        .output()
        .map_err(|e| format!("running cc: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cc failed for {}:\n{}",
            src.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    std::fs::rename(&tmp, &exe)
        .map_err(|e| format!("{} -> {}: {e}", tmp.display(), exe.display()))?;
    Ok(exe)
}

/// Sets up `cmd` to run on `target` on the X server `x`: the library path, Mesa's driver, and
/// the check groups Mesa is known to fail.
pub fn configure(repo: &Repo, cmd: &mut Command, target: Target, x: &Xvfb) -> Result<(), String> {
    cmd.env("DISPLAY", x.display()).env("vblank_mode", "0");
    match target {
        Target::Mesa => {
            let skips: Vec<&str> = MESA_SKIPS.iter().map(|(n, _)| *n).collect();
            cmd.env_remove("LD_LIBRARY_PATH")
                .env("GALLIUM_DRIVER", "llvmpipe")
                .env("X11TEST_SKIP", skips.join(","));
        }
        Target::Softgl => {
            let lib = repo.ensure_softgl_lib()?;
            cmd.env("LD_LIBRARY_PATH", lib).env_remove("X11TEST_SKIP");
        }
    }
    Ok(())
}

/// Checks the `renderer=` line a program printed: llvmpipe exactly when it ran on Mesa.
pub fn check_renderer(stdout: &str, target: Target) -> Result<(), String> {
    let renderer = stdout
        .lines()
        .find_map(|l| l.strip_prefix("renderer="))
        .ok_or_else(|| format!("the program printed no renderer= line: {stdout:?}"))?;
    match (target, renderer.contains("llvmpipe")) {
        (Target::Mesa, true) | (Target::Softgl, false) => Ok(()),
        _ => Err(format!(
            "ran on GL_RENDERER {renderer:?}, which is not {target:?}"
        )),
    }
}

/// The outcome of one run of a program: exit status, what it printed, its image if it wrote one.
struct Run {
    status: ExitStatus,
    stdout: String,
    stderr: String,
}

fn run_with_timeout(mut cmd: Command, exe: &Path) -> Result<Run, String> {
    let mut child = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("{}: {e}", exe.display()))?;
    // The pipes are read after the exit: the programs print a few lines only.
    let status = wait_with_timeout(&mut child, exe, PROGRAM_TIMEOUT)?;
    let mut stdout = String::new();
    let mut stderr = String::new();
    if let Some(mut s) = child.stdout.take() {
        std::io::Read::read_to_string(&mut s, &mut stdout).ok();
    }
    if let Some(mut s) = child.stderr.take() {
        std::io::Read::read_to_string(&mut s, &mut stderr).ok();
    }
    Ok(Run {
        status,
        stdout,
        stderr,
    })
}

/// Builds program `name` and runs it on `target` under its own Xvfb, returning its image.
pub fn render(repo: &Repo, name: &str, target: Target) -> Result<Image, String> {
    render_with(repo, name, target, &[])
}

/// [`render`] with more environment variables (`SOFTGL_SERVER`, ...).
pub fn render_with(
    repo: &Repo,
    name: &str,
    target: Target,
    envs: &[(&str, &str)],
) -> Result<Image, String> {
    let exe = build(repo, name)?;
    let x = Xvfb::start()?;
    // Runs of one program in parallel (in process and remote) write images of their own.
    static RUN: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);
    let run = RUN.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let pam =
        exe.with_extension(format!("{target:?}.{}.{run}.pam", std::process::id()).to_lowercase());
    std::fs::remove_file(&pam).ok();
    let mut cmd = Command::new(&exe);
    cmd.arg(&pam).envs(envs.iter().copied());
    configure(repo, &mut cmd, target, &x)?;
    let run = run_with_timeout(cmd, &exe)?;
    drop(x);
    if !run.status.success() {
        return Err(format!(
            "{name} exited with {} on {target:?}: {}",
            run.status,
            run.stderr.trim()
        ));
    }
    check_renderer(&run.stdout, target)?;
    let img = Image::read_pam(&pam);
    std::fs::remove_file(&pam).ok();
    img
}

/// Renders program `name` on softgl and compares it with its reference.
pub fn check(repo: &Repo, spec: &SceneSpec) -> Result<Comparison, String> {
    let actual = render(repo, spec.name, Target::Softgl)?;
    repo.check_image(
        &reference_name(spec.name),
        &format!("x11-{}", spec.name),
        &actual,
        spec.tolerance,
    )
}

/// Runs `glxgears [args]` on `target` under its own Xvfb for `seconds`, then reads its window
/// with the `xgrab` tool, which also sends it Escape so that it exits by itself. Returns how
/// it exited and what its window showed.
pub fn glxgears(
    repo: &Repo,
    target: Target,
    seconds: u64,
    args: &[&str],
) -> Result<(ExitStatus, Image), String> {
    glxgears_with(repo, target, seconds, args, &[])
}

/// [`glxgears`] with more environment variables (`SOFTGL_SERVER`, ...).
pub fn glxgears_with(
    repo: &Repo,
    target: Target,
    seconds: u64,
    args: &[&str],
    envs: &[(&str, &str)],
) -> Result<(ExitStatus, Image), String> {
    let xgrab = build(repo, "xgrab")?;
    let x = Xvfb::start()?;
    let gears = Path::new("glxgears");
    let mut cmd = Command::new(gears);
    cmd.envs(envs.iter().copied());
    cmd.args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    configure(repo, &mut cmd, target, &x)?;
    let mut child = cmd
        .spawn()
        .map_err(|e| format!("cannot run glxgears (apt-get install mesa-utils): {e}"))?;
    std::thread::sleep(Duration::from_secs(seconds));
    if let Ok(Some(status)) = child.try_wait() {
        let mut stderr = String::new();
        if let Some(mut s) = child.stderr.take() {
            std::io::Read::read_to_string(&mut s, &mut stderr).ok();
        }
        return Err(format!(
            "glxgears exited with {status} within {seconds} s: {}",
            stderr.trim()
        ));
    }
    let pam = build_dir(repo).join(
        format!(
            "glxgears-{target:?}-{}-{}.pam",
            std::process::id(),
            x.display()
        )
        .to_lowercase()
        .replace(':', ""),
    );
    std::fs::remove_file(&pam).ok();
    let mut grab = Command::new(&xgrab);
    grab.arg("glxgears").arg(&pam).env("DISPLAY", x.display());
    let grabbed = run_with_timeout(grab, &xgrab);
    let status = wait_with_timeout(&mut child, gears, PROGRAM_TIMEOUT)?;
    let mut stderr = String::new();
    if let Some(mut s) = child.stderr.take() {
        std::io::Read::read_to_string(&mut s, &mut stderr).ok();
    }
    let grabbed = grabbed?;
    if !grabbed.status.success() {
        return Err(format!(
            "xgrab failed ({}): {}; glxgears exited with {status}: {}",
            grabbed.status,
            grabbed.stderr.trim(),
            stderr.trim()
        ));
    }
    Ok((status, Image::read_pam(&pam)?))
}

/// How many pixels of `img` are mostly red, green and blue (one channel above 60 and more than
/// twice each of the others): glxgears' three gears.
pub fn gear_pixels(img: &Image) -> [usize; 3] {
    let mut counts = [0; 3];
    for p in img.rgba.chunks_exact(4) {
        for (c, count) in counts.iter_mut().enumerate() {
            let v = u32::from(p[c]);
            let others = (0..3).filter(|&o| o != c).map(|o| u32::from(p[o]));
            if v > 60 && others.clone().all(|o| v > 2 * o) {
                *count += 1;
            }
        }
    }
    counts
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_sorted_and_skips_have_reasons() {
        for w in PROGRAMS.windows(2) {
            assert!(w[0].name < w[1].name, "{} / {}", w[0].name, w[1].name);
        }
        for (name, why) in MESA_SKIPS {
            assert!(!name.contains(',') && why.len() > 20, "{name}");
        }
    }

    #[test]
    fn renderer_must_match_the_target() {
        let mesa = "renderer=llvmpipe (LLVM 15.0.6, 256 bits)\n";
        let softgl = "x\nrenderer=softgl\n";
        assert!(check_renderer(mesa, Target::Mesa).is_ok());
        assert!(check_renderer(mesa, Target::Softgl).is_err());
        assert!(check_renderer(softgl, Target::Softgl).is_ok());
        assert!(check_renderer(softgl, Target::Mesa).is_err());
        assert!(check_renderer("nothing", Target::Softgl).is_err());
    }

    #[test]
    fn gear_pixels_counts_dominant_channels() {
        let mut img = Image::new(4, 1);
        img.set_pixel(0, 0, [200, 10, 10, 255]);
        img.set_pixel(1, 0, [10, 150, 30, 255]);
        img.set_pixel(2, 0, [20, 20, 100, 255]);
        img.set_pixel(3, 0, [200, 200, 200, 255]);
        assert_eq!(gear_pixels(&img), [1, 1, 1]);
        assert_eq!(gear_pixels(&Image::new(8, 8)), [0, 0, 0]);
    }
}
