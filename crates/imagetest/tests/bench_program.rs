//! bench/glbench.c keeps building and running: every workload, briefly, on Mesa, prints the
//! line bench/run.sh parses (`fps=` a positive number, `renderer=` llvmpipe).

use imagetest::harness::Repo;
use std::process::Command;

#[test]
fn glbench_runs_every_workload_on_mesa() {
    let repo = Repo::here();
    let exe = std::env::temp_dir().join(format!("glbench-{}", std::process::id()));
    let cc = Command::new("cc")
        .args(["-O1", "-Wall", "-Werror", "-o"])
        .arg(&exe)
        .arg(repo.root.join("bench/glbench.c"))
        .args(["-Wl,--no-as-needed", "-lOSMesa", "-lGL", "-lm"])
        .output()
        .expect("running cc");
    assert!(
        cc.status.success(),
        "{}",
        String::from_utf8_lossy(&cc.stderr)
    );
    for w in [
        "immediate",
        "drawarrays",
        "drawelements",
        "fill_flat_z",
        "fill_smooth_z",
        "tri10",
        "lit_immediate",
        "lit_drawelements",
        "lit_dlist",
    ] {
        let out = Command::new(&exe)
            .args([w, "0.01"])
            .env_remove("LD_LIBRARY_PATH")
            .output()
            .unwrap();
        let line = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{w}: {line}");
        let fps: f64 = line
            .split_whitespace()
            .find_map(|f| f.strip_prefix("fps="))
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("{w}: no fps in {line}"));
        assert!(fps > 0.0, "{line}");
        assert!(
            line.starts_with(w) && line.contains("renderer=llvmpipe"),
            "{line}"
        );
    }
    let bad = Command::new(&exe).arg("nope").output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
    std::fs::remove_file(&exe).ok();
}
