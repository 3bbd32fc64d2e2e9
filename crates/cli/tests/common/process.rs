//! Waiting for child processes with a bound, so that a stuck program fails its test instead
//! of hanging it.
#![allow(dead_code)]

use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// The lines `r` gives (a child's stdout or stderr), read on a thread of their own so that the
/// child never blocks on a full pipe.
pub fn lines(r: impl Read + Send + 'static) -> mpsc::Receiver<String> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(r).lines().map_while(Result::ok) {
            let _ = tx.send(line);
        }
    });
    rx
}

/// Compiles `tests/remote/NAME.c` of `root` into `dir` against softgl's OSMesa and GL in `lib`.
pub fn build_osmesa_program(root: &Path, lib: &Path, name: &str, dir: &Path) -> PathBuf {
    let exe = dir.join(name);
    let built = Command::new("cc")
        .arg(root.join(format!("tests/remote/{name}.c")))
        .arg("-o")
        .arg(&exe)
        .arg(format!("-L{}", lib.display()))
        .args(["-Wl,--no-as-needed", "-lOSMesa", "-lGL"])
        .status()
        .unwrap();
    assert!(built.success(), "cc tests/remote/{name}.c failed");
    exe
}

/// Waits for `child` to exit; kills it and panics (naming `what`) after `limit`.
pub fn wait_exit(child: &mut Child, limit: Duration, what: &str) -> ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return s;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("{what} did not exit within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}
