//! Building and running the C scenes of `tests/scenes` against Mesa or softgl.
//!
//! A scene is compiled once per target with `cc`: against the system Mesa (`-lOSMesa -lGL`) or
//! against softgl's `build/lib` (`libOSMesa.so.8`, `libGL.so.1`, made by `scripts/build-lib.sh`),
//! and run with `LD_LIBRARY_PATH` pointing at the libraries it was linked with. It writes a PAM
//! file that is read back as an [`Image`].

use crate::compare::{compare, diff_image, Comparison, Tolerance};
use crate::image::Image;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Which OpenGL a scene runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The system's Mesa (OSMesa on llvmpipe): how references are made.
    Mesa,
    /// softgl's libraries in `build/lib`.
    Softgl,
}

impl Target {
    fn name(self) -> &'static str {
        match self {
            Target::Mesa => "mesa",
            Target::Softgl => "softgl",
        }
    }
}

/// How long one scene may run before it counts as hung.
const SCENE_TIMEOUT: Duration = Duration::from_secs(120);

/// Paths of the repository the harness works in.
#[derive(Clone, Debug)]
pub struct Repo {
    pub root: PathBuf,
}

impl Repo {
    /// The repository this crate is built from.
    pub fn here() -> Repo {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        Repo {
            root: root.canonicalize().unwrap_or(root),
        }
    }

    pub fn scene_source(&self, name: &str) -> PathBuf {
        self.root.join("tests/scenes").join(format!("{name}.c"))
    }

    pub fn reference(&self, name: &str) -> PathBuf {
        self.root.join("tests/refs").join(format!("{name}.png"))
    }

    /// Where failure pictures and rendered images go (`tests/out`, ignored by git).
    pub fn out_dir(&self) -> PathBuf {
        self.root.join("tests/out")
    }

    /// softgl's drop-in libraries.
    pub fn lib_dir(&self) -> PathBuf {
        self.root.join("build/lib")
    }

    fn target_dir(&self) -> PathBuf {
        std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| self.root.join("target"))
    }

    /// The names of all scenes in `tests/scenes` (every `.c` file), sorted.
    pub fn scene_names(&self) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(self.root.join("tests/scenes"))
            .map(|rd| {
                rd.filter_map(|e| e.ok())
                    .filter_map(|e| {
                        let p = e.path();
                        (p.extension()? == "c")
                            .then(|| p.file_stem()?.to_str().map(String::from))?
                    })
                    .collect()
            })
            .unwrap_or_default();
        names.sort();
        names
    }

    /// Makes sure softgl's libOSMesa.so.8 exists, building it with `scripts/build-lib.sh` (in a
    /// separate target directory, so that a running `cargo test` does not block it) if not.
    pub fn ensure_softgl_lib(&self) -> Result<PathBuf, String> {
        let lib = self.lib_dir().join("libOSMesa.so.8");
        if lib.exists() {
            if let Some(src) = self.newer_source_than(&lib) {
                eprintln!(
                    "imagetest: warning: {} is newer than {}: the image tests run an old build; \
                     run scripts/build-lib.sh (scripts/test.sh does)",
                    src.display(),
                    lib.display()
                );
            }
            return Ok(self.lib_dir());
        }
        let script = self.root.join("scripts/build-lib.sh");
        if !script.exists() {
            return Err(format!(
                "{} is missing and so is {}",
                lib.display(),
                script.display()
            ));
        }
        let status = Command::new("bash")
            .arg(&script)
            .current_dir(&self.root)
            .env("CARGO_TARGET_DIR", self.target_dir().join("imagetest-lib"))
            .status()
            .map_err(|e| format!("running {}: {e}", script.display()))?;
        if !status.success() || !lib.exists() {
            return Err(format!(
                "{} failed ({status}) or did not make {}",
                script.display(),
                lib.display()
            ));
        }
        Ok(self.lib_dir())
    }

    /// A Rust source of the GL server or the C ABI modified after `lib` was built, if any.
    fn newer_source_than(&self, lib: &Path) -> Option<PathBuf> {
        let built = std::fs::metadata(lib).and_then(|m| m.modified()).ok()?;
        let mut dirs = vec![
            self.root.join("crates/gl/src"),
            self.root.join("crates/capi/src"),
        ];
        while let Some(dir) = dirs.pop() {
            for entry in std::fs::read_dir(&dir).ok()?.filter_map(|e| e.ok()) {
                let path = entry.path();
                let meta = entry.metadata().ok()?;
                if meta.is_dir() {
                    dirs.push(path);
                } else if meta.modified().ok()? > built {
                    return Some(path);
                }
            }
        }
        None
    }

    /// Compiles scene `name` for `target`, returning the executable.
    pub fn build_scene(&self, name: &str, target: Target) -> Result<PathBuf, String> {
        let dir = self.target_dir().join("imagetest").join(target.name());
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let exe = dir.join(name);
        let mut cc = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()));
        cc.args(["-std=gnu11", "-O1", "-Wall", "-o"])
            .arg(&exe)
            .arg(self.scene_source(name));
        match target {
            Target::Mesa => cc.args(["-lOSMesa", "-lGL"]),
            Target::Softgl => {
                let lib = self.ensure_softgl_lib()?;
                cc.arg("-L").arg(&lib).arg("-l:libOSMesa.so.8");
                // GL entry points may live in libGL.so.1 rather than libOSMesa.so.8.
                if lib.join("libGL.so.1").exists() {
                    cc.arg("-l:libGL.so.1");
                }
                &mut cc
            }
        };
        cc.arg("-lm");
        let out = cc.output().map_err(|e| format!("running cc: {e}"))?;
        if !out.status.success() {
            return Err(format!(
                "cc failed for {name} ({}):\n{}",
                target.name(),
                String::from_utf8_lossy(&out.stderr)
            ));
        }
        Ok(exe)
    }

    /// Runs a built scene and reads the image it wrote.
    pub fn run_scene(&self, exe: &Path, target: Target) -> Result<Image, String> {
        self.run_scene_with(exe, target, &[]).map(|(img, _)| img)
    }

    /// Runs a built scene with the extra environment `env` and reads the image it wrote;
    /// also returns what it wrote to stderr.
    pub fn run_scene_with(
        &self,
        exe: &Path,
        target: Target,
        env: &[(&str, &str)],
    ) -> Result<(Image, String), String> {
        let pam = exe.with_extension("pam");
        std::fs::remove_file(&pam).ok();
        let mut cmd = Command::new(exe);
        cmd.arg(&pam).stdout(Stdio::null()).stderr(Stdio::piped());
        match target {
            Target::Mesa => cmd.env_remove("LD_LIBRARY_PATH"),
            Target::Softgl => cmd.env("LD_LIBRARY_PATH", self.lib_dir()),
        };
        cmd.envs(env.iter().copied());
        let mut child = cmd.spawn().map_err(|e| format!("{}: {e}", exe.display()))?;
        let status = wait_with_timeout(&mut child, exe, SCENE_TIMEOUT)?;
        let mut stderr = String::new();
        if let Some(mut s) = child.stderr.take() {
            std::io::Read::read_to_string(&mut s, &mut stderr).ok();
        }
        if !status.success() {
            return Err(format!(
                "{} exited with {status}: {}",
                exe.display(),
                stderr.trim()
            ));
        }
        Ok((Image::read_pam(&pam)?, stderr))
    }

    /// Builds and runs scene `name` on `target`.
    pub fn render_scene(&self, name: &str, target: Target) -> Result<Image, String> {
        let exe = self.build_scene(name, target)?;
        self.run_scene(&exe, target)
    }

    /// Compares `actual` with the reference of scene `reference`. On failure, writes
    /// `tests/out/<label>-diff.png` (expected | diff | actual) and says where it is.
    pub fn check_image(
        &self,
        reference: &str,
        label: &str,
        actual: &Image,
        tol: Tolerance,
    ) -> Result<Comparison, String> {
        let expected = Image::read_png(&self.reference(reference))?;
        let c = compare(&expected, actual, tol.channel);
        if c.passes(tol) {
            return Ok(c);
        }
        let diff = self.out_dir().join(format!("{label}-diff.png"));
        let written = diff_image(&expected, actual, tol.channel).write_png(&diff);
        Err(format!(
            "{} (allowed: {} levels, {:.2}% of pixels); {}",
            c.summary(&expected, actual),
            tol.channel,
            tol.max_fraction * 100.0,
            match written {
                Ok(()) => format!("expected | diff | actual in {}", diff.display()),
                Err(e) => format!("could not write the diff picture: {e}"),
            }
        ))
    }

    /// Renders scene `name` on softgl and compares it with its reference.
    pub fn check_scene(&self, name: &str, tol: Tolerance) -> Result<Comparison, String> {
        let actual = self.render_scene(name, Target::Softgl)?;
        self.check_image(name, name, &actual, tol)
    }
}

/// Waits for `child` (the program `exe`) for at most `timeout`; kills it when it takes longer.
pub fn wait_with_timeout(
    child: &mut std::process::Child,
    exe: &Path,
    timeout: Duration,
) -> Result<std::process::ExitStatus, String> {
    let start = Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(status)) => return Ok(status),
            Ok(None) if start.elapsed() > timeout => {
                child.kill().ok();
                child.wait().ok();
                return Err(format!("{} timed out", exe.display()));
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => return Err(format!("{}: {e}", exe.display())),
        }
    }
}
