//! Builds build/lib (scripts/build-lib.sh), compiles tests/c/smoke.c against Mesa's headers,
//! links it to softgl's libOSMesa.so / libGL.so and Debian's libGLU, and runs it. Also checks
//! the library's SONAME and that every GL 1.0-1.5 command is exported.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
}

/// Runs build-lib.sh once per test process (cargo only rebuilds what changed).
fn build_lib() -> PathBuf {
    static BUILT: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let root = root();
    let ok = *BUILT.get_or_init(|| {
        Command::new("sh")
            .arg(root.join("scripts/build-lib.sh"))
            .status()
            .expect("run build-lib.sh")
            .success()
    });
    assert!(ok, "build-lib.sh failed");
    root.join("build/lib")
}

fn output(cmd: &mut Command) -> String {
    let out = cmd.output().expect("run tool");
    assert!(
        out.status.success(),
        "{cmd:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn library_layout_soname_and_exports() {
    let lib = build_lib();
    for name in [
        "libGL.so.1",
        "libGL.so",
        "libOpenGL.so.0",
        "libOpenGL.so",
        "libOSMesa.so.8",
        "libOSMesa.so",
    ] {
        let link = std::fs::read_link(lib.join(name)).expect(name);
        assert_eq!(link, Path::new("libsoftgl.so"), "{name}");
    }
    let so = lib.join("libsoftgl.so");
    let dynamic = output(Command::new("readelf").arg("-d").arg(&so));
    assert!(
        dynamic.contains("Library soname: [libGL.so.1]"),
        "{dynamic}"
    );
    let syms = output(Command::new("nm").args(["-D", "--defined-only"]).arg(&so));
    let exported: std::collections::HashSet<&str> = syms
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .collect();
    let core = include_str!("../src/generated/core_names.txt");
    for name in core.lines() {
        assert!(exported.contains(name), "{name} not exported");
    }
    for name in [
        "OSMesaCreateContextAttribs",
        "glXGetProcAddressARB",
        "glBindBufferARB",
    ] {
        assert!(exported.contains(name), "{name} not exported");
    }
}

#[test]
fn c_smoke_program_runs_on_softgl() {
    let lib = build_lib();
    let out_dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let exe = out_dir.join("softgl-smoke");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c/smoke.c");
    output(
        Command::new("cc")
            .arg(&src)
            .arg("-o")
            .arg(&exe)
            .arg(format!("-L{}", lib.display()))
            .arg(format!("-Wl,-rpath-link,{}", lib.display()))
            .args(["-lOSMesa", "-lGLU", "-lGL", "-lm"]),
    );
    let ldd = output(Command::new("ldd").arg(&exe).env("LD_LIBRARY_PATH", &lib));
    let softgl_lines = ldd
        .lines()
        .filter(|l| l.contains(lib.to_str().unwrap()))
        .count();
    assert!(softgl_lines >= 1, "not linked to softgl:\n{ldd}");
    let run = Command::new(&exe)
        .env("LD_LIBRARY_PATH", &lib)
        .output()
        .expect("run smoke");
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "smoke failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(stdout.contains("smoke: ok"), "{stdout}");
}

/// The checked-in generated entry points are what tools/gen_capi.py makes from gl.xml.
#[test]
fn generated_code_is_up_to_date() {
    let root = root();
    let gl_xml = root.join("../shared/reference/gl.xml");
    assert!(
        gl_xml.exists(),
        "{} is needed to regenerate",
        gl_xml.display()
    );
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("gen_capi");
    std::fs::create_dir_all(&out).unwrap();
    output(
        Command::new("python3")
            .arg(root.join("tools/gen_capi.py"))
            .env("GEN_CAPI_OUT", &out)
            .current_dir(&root),
    );
    let checked_in = root.join("crates/capi/src/generated");
    for f in [
        "entry_points.rs",
        "aliases.rs",
        "proc_table.rs",
        "core_names.txt",
    ] {
        let want = std::fs::read_to_string(out.join(f)).unwrap();
        let have = std::fs::read_to_string(checked_in.join(f)).unwrap();
        assert!(want == have, "{f} is stale: run python3 tools/gen_capi.py");
    }
}
