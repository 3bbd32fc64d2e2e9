//! `softgl run [-v] PROG [ARGS...]`: runs an unmodified program on softgl by putting softgl's
//! library directory first in `LD_LIBRARY_PATH`, so the dynamic loader finds softgl's
//! libGL.so.1 / libGLX.so.0 / libOpenGL.so.0 / libOSMesa.so.8 before the system's. On a glvnd
//! system (Debian's Mesa) the system libGL.so.1 is only a dispatcher that loads libGLX.so.0
//! and libGLdispatch.so.0; softgl's libGL.so.1 replaces it wholesale, and programs linked to
//! libGLX.so.0 + libOpenGL.so.0 directly find softgl's under those names too (all of them are
//! the same file, so the loader maps it once).
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The libraries that mark a directory as softgl's build/lib (what `scripts/build-lib.sh`
/// makes), in the order `-v` reports them.
const LIBS: [&str; 4] = [
    "libGL.so.1",
    "libGLX.so.0",
    "libOpenGL.so.0",
    "libOSMesa.so.8",
];

/// One line per library name of [`LIBS`]: where it resolves in `dir`, or that it is missing
/// (then the program gets the system's).
pub fn describe_libs(dir: &Path) -> Vec<String> {
    LIBS.iter()
        .map(|l| {
            let p = dir.join(l);
            match p.canonicalize() {
                Ok(real) => format!("{l} -> {}", real.display()),
                Err(_) => format!("{l}: not in {} (the system's is used)", dir.display()),
            }
        })
        .collect()
}

fn has_libs(dir: &Path) -> bool {
    LIBS.iter().any(|l| dir.join(l).exists())
}

/// Where softgl's libraries are: `$SOFTGL_LIB` if set, else the first `build/lib` with one of
/// them in the binary's directory or its ancestors (target/release/softgl finds <repo>/build/lib).
pub fn find_lib_dir(env: Option<PathBuf>, exe: &Path) -> Result<PathBuf, String> {
    if let Some(dir) = env {
        return if has_libs(&dir) {
            Ok(dir)
        } else {
            Err(format!("SOFTGL_LIB={} has none of {LIBS:?}", dir.display()))
        };
    }
    exe.ancestors()
        .skip(1)
        .map(|d| d.join("build/lib"))
        .find(|d| has_libs(d))
        .ok_or_else(|| {
            format!(
                "no build/lib with softgl's libraries above {}; run scripts/build-lib.sh or set SOFTGL_LIB",
                exe.display()
            )
        })
}

/// `dir` in front of an existing `LD_LIBRARY_PATH` value.
pub fn library_path(dir: &Path, old: Option<&str>) -> String {
    match old {
        Some(old) if !old.is_empty() => format!("{}:{old}", dir.display()),
        _ => dir.display().to_string(),
    }
}

pub fn main(args: &[String]) -> Result<ExitCode, String> {
    let (verbose, rest) = match args.first().map(String::as_str) {
        Some("-v") => (true, &args[1..]),
        _ => (false, args),
    };
    let (prog, prog_args) = rest
        .split_first()
        .ok_or("usage: softgl run [-v] PROG [ARGS...]")?;
    let exe = std::env::current_exe().map_err(|e| format!("locating softgl: {e}"))?;
    let lib = find_lib_dir(std::env::var_os("SOFTGL_LIB").map(PathBuf::from), &exe)?;
    let lib = lib.canonicalize().unwrap_or(lib);
    let path = library_path(&lib, std::env::var("LD_LIBRARY_PATH").ok().as_deref());
    if verbose {
        for line in describe_libs(&lib) {
            eprintln!("softgl: {line}");
        }
        eprintln!("softgl: LD_LIBRARY_PATH={path}");
        eprintln!("softgl: exec {prog} {}", prog_args.join(" "));
    }
    let err = std::process::Command::new(prog)
        .args(prog_args)
        .env("LD_LIBRARY_PATH", &path)
        .exec();
    Err(format!("cannot run {prog}: {err}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("softgl-run-{}-{name}", std::process::id()));
        std::fs::create_dir_all(d.join("build/lib")).unwrap();
        std::fs::create_dir_all(d.join("target/release")).unwrap();
        d
    }

    #[test]
    fn finds_build_lib_above_the_binary() {
        let root = temp("above");
        std::fs::write(root.join("build/lib/libGL.so.1"), b"").unwrap();
        let exe = root.join("target/release/softgl");
        assert_eq!(find_lib_dir(None, &exe).unwrap(), root.join("build/lib"));
        std::fs::remove_dir_all(&root).ok();
    }

    #[test]
    fn env_wins_and_is_checked() {
        let root = temp("env");
        let exe = root.join("target/release/softgl");
        assert!(find_lib_dir(Some(root.join("build/lib")), &exe).is_err());
        std::fs::write(root.join("build/lib/libOSMesa.so.8"), b"").unwrap();
        assert_eq!(
            find_lib_dir(Some(root.join("build/lib")), &exe).unwrap(),
            root.join("build/lib")
        );
        std::fs::remove_dir_all(&root).ok();
    }

    #[test]
    fn describes_each_library() {
        let root = temp("describe");
        std::fs::write(root.join("build/lib/libsoftgl.so"), b"").unwrap();
        std::os::unix::fs::symlink("libsoftgl.so", root.join("build/lib/libGLX.so.0")).unwrap();
        let lines = describe_libs(&root.join("build/lib"));
        assert_eq!(lines.len(), LIBS.len());
        assert!(lines[1].starts_with("libGLX.so.0 -> ") && lines[1].ends_with("libsoftgl.so"));
        assert!(lines[0].contains("libGL.so.1: not in"), "{}", lines[0]);
        std::fs::remove_dir_all(&root).ok();
    }

    #[test]
    fn library_path_prepends() {
        let d = Path::new("/x/lib");
        assert_eq!(library_path(d, None), "/x/lib");
        assert_eq!(library_path(d, Some("")), "/x/lib");
        assert_eq!(library_path(d, Some("/usr/lib")), "/x/lib:/usr/lib");
    }
}
