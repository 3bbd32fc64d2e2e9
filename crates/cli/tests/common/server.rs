//! A `softgl serve` process for the remote tests (`remote.rs`, `remote_x11.rs`,
//! `remote_latency.rs`).

// Each test crate uses a part of `common`.
#![allow(dead_code)]

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

const LIMIT: Duration = Duration::from_secs(30);

/// A `softgl serve` process, killed when dropped.
pub struct Server {
    child: Child,
    pub unix: String,
    pub tcp: String,
    _dir: tempfile::TempDir,
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

pub fn serve() -> Server {
    let dir = tempfile::tempdir().unwrap();
    let unix = format!("unix:{}", dir.path().join("s.sock").display());
    let mut child = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(["serve", "--listen", &unix, "--listen", "tcp:127.0.0.1:0"])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let (tx, rx) = mpsc::channel();
    let stderr = child.stderr.take().unwrap();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            let _ = tx.send(line);
        }
    });
    let mut listening = (false, None);
    while !(listening.0 && listening.1.is_some()) {
        let l = rx
            .recv_timeout(LIMIT)
            .expect("softgl serve logs its addresses");
        if let Some(a) = l.strip_prefix("softgl serve: listening on tcp:") {
            listening.1 = Some(format!("tcp:{a}"));
        } else if l.starts_with("softgl serve: listening on unix:") {
            listening.0 = true;
        }
    }
    // Keep draining the log so that the server never blocks on a full pipe.
    std::thread::spawn(move || while rx.recv().is_ok() {});
    Server {
        child,
        unix,
        tcp: listening.1.unwrap(),
        _dir: dir,
    }
}
