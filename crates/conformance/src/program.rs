//! Building the conformance programs against softgl's `build/lib` and running them.

use imagetest::harness::Repo;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, SystemTime};

/// How long one program may run before it counts as hung.
const TIMEOUT: Duration = Duration::from_secs(120);

/// Where the programs, their Mesa outputs and the tables are.
#[derive(Clone, Debug)]
pub struct Paths {
    pub repo: Repo,
}

impl Paths {
    pub fn here() -> Paths {
        Paths { repo: Repo::here() }
    }

    pub fn dir(&self) -> PathBuf {
        self.repo.root.join("tests/conformance")
    }

    pub fn source(&self, name: &str) -> PathBuf {
        self.dir().join(format!("{name}.c"))
    }

    pub fn mesa_output(&self, name: &str) -> PathBuf {
        self.dir().join(format!("{name}.mesa.txt"))
    }

    fn exe_dir(&self) -> PathBuf {
        std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| self.repo.root.join("target"))
            .join("conformance")
    }
}

/// The programs of `tests/conformance` (every `.c` file), sorted.
pub fn program_names(paths: &Paths) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(paths.dir())
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter_map(|e| {
                    let p = e.path();
                    (p.extension()? == "c").then(|| p.file_stem()?.to_str().map(String::from))?
                })
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

fn newest_source(dir: &Path) -> Option<SystemTime> {
    let mut newest = None;
    for entry in std::fs::read_dir(dir).ok()?.flatten() {
        let p = entry.path();
        let t = if p.is_dir() {
            newest_source(&p)
        } else {
            entry.metadata().ok()?.modified().ok()
        };
        newest = newest.max(t);
    }
    newest
}

/// Makes sure `build/lib` holds a softgl built from the current sources: if
/// `libOSMesa.so.8` is missing or older than any file of crates/{gl,simd,capi}, the link is
/// removed so that [`Repo::ensure_softgl_lib`] rebuilds it.
pub fn ensure_fresh_lib(paths: &Paths) -> Result<PathBuf, String> {
    let root = &paths.repo.root;
    let lib = paths.repo.lib_dir().join("libsoftgl.so");
    let built = std::fs::metadata(&lib).and_then(|m| m.modified()).ok();
    let sources = ["crates/gl", "crates/simd", "crates/capi"]
        .iter()
        .filter_map(|c| newest_source(&root.join(c)))
        .max();
    if let (Some(built), Some(src)) = (built, sources) {
        if src > built {
            std::fs::remove_file(paths.repo.lib_dir().join("libOSMesa.so.8")).ok();
        }
    }
    paths.repo.ensure_softgl_lib()
}

/// Compiles program `name` against softgl's libraries and runs it; returns its stdout.
pub fn run_on_softgl(paths: &Paths, name: &str) -> Result<String, String> {
    let lib = ensure_fresh_lib(paths)?;
    let dir = paths.exe_dir();
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let exe = dir.join(name);
    let mut cc = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()));
    cc.args(["-std=gnu11", "-O1", "-Wall", "-o"])
        .arg(&exe)
        .arg(paths.source(name))
        .arg("-L")
        .arg(&lib)
        .arg("-l:libOSMesa.so.8");
    if lib.join("libGL.so.1").exists() {
        cc.arg("-l:libGL.so.1");
    }
    let out = cc
        .arg("-lm")
        .output()
        .map_err(|e| format!("running cc: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "cc failed for {name}:\n{}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let stdout_path = dir.join(format!("{name}.softgl.txt"));
    let stdout = std::fs::File::create(&stdout_path)
        .map_err(|e| format!("{}: {e}", stdout_path.display()))?;
    let mut child = Command::new(&exe)
        .env("LD_LIBRARY_PATH", &lib)
        .stdout(stdout)
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("{}: {e}", exe.display()))?;
    let status = imagetest::harness::wait_with_timeout(&mut child, &exe, TIMEOUT)?;
    let text = std::fs::read_to_string(&stdout_path)
        .map_err(|e| format!("{}: {e}", stdout_path.display()))?;
    if !status.success() {
        let mut stderr = String::new();
        if let Some(mut s) = child.stderr.take() {
            std::io::Read::read_to_string(&mut s, &mut stderr).ok();
        }
        // The output so far is still compared, so the crash shows where it happened.
        return Ok(format!(
            "{text}<{name} exited with {status}: {}>\n",
            stderr.trim()
        ));
    }
    Ok(text)
}
