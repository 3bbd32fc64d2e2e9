//! A `softgl serve` process for the remote tests (`remote.rs`, `remote_x11.rs`,
//! `remote_latency.rs`).

// Each test crate uses a part of `common`.
#![allow(dead_code)]

use std::process::{Child, Command, Stdio};
use std::time::Duration;

const LIMIT: Duration = Duration::from_secs(30);

/// The token of the test servers (clients send it as `SOFTGL_TOKEN`).
pub const TOKEN: &str = "softgl-test-token";

/// A `softgl serve` process, killed when dropped: a Unix socket and plain loopback TCP
/// (`--insecure`), both asking for [`TOKEN`].
pub struct Server {
    child: Child,
    pub unix: String,
    pub tcp: String,
    _dir: tempfile::TempDir,
}

impl Server {
    /// The environment of a client of `addr`: SOFTGL_SERVER and the token.
    pub fn env<'a>(&self, addr: &'a str) -> [(&'static str, &'a str); 2] {
        [("SOFTGL_SERVER", addr), ("SOFTGL_TOKEN", TOKEN)]
    }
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
    let token = dir.path().join("token");
    std::fs::write(&token, format!("{TOKEN}\n")).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(["serve", "--listen", &unix, "--listen", "tcp:127.0.0.1:0"])
        .args(["--insecure", "--token-file"])
        .arg(&token)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let rx = super::process::lines(child.stderr.take().unwrap());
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
