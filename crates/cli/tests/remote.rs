//! Remote mode end to end (issue #15): `softgl serve` listens on a Unix socket and on TCP
//! loopback; every C scene of `tests/scenes` runs on softgl's libOSMesa with `SOFTGL_SERVER`
//! set to each, and its image must equal the in-process one pixel for pixel. A server that is
//! not there makes the scene fail at once with one message on stderr. Bounded in time.

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

use imagetest::harness::{Repo, Target};

const LIMIT: Duration = Duration::from_secs(30);

/// A `softgl serve` process, killed when dropped.
struct Server {
    child: Child,
    unix: String,
    tcp: String,
    _dir: tempfile::TempDir,
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn serve() -> Server {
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

#[test]
fn every_scene_renders_remotely_as_in_process() {
    let repo = Repo::here();
    let server = serve();
    let names = repo.scene_names();
    assert!(names.len() >= 40, "only {} scenes found", names.len());
    let mut failures = Vec::new();
    for name in &names {
        let exe = repo.build_scene(name, Target::Softgl).unwrap();
        let local = match repo.run_scene(&exe, Target::Softgl) {
            Ok(img) => img,
            Err(e) => {
                failures.push(format!("{name}: in process: {e}"));
                continue;
            }
        };
        for addr in [&server.unix, &server.tcp] {
            match repo.run_scene_with(&exe, Target::Softgl, &[("SOFTGL_SERVER", addr)]) {
                Ok((img, _)) if img == local => {}
                Ok(_) => failures.push(format!("{name} over {addr}: image differs")),
                Err(e) => failures.push(format!("{name} over {addr}: {e}")),
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures of {} scenes:\n{}",
        failures.len(),
        names.len(),
        failures.join("\n")
    );
}

#[test]
fn an_absent_server_is_one_clear_message() {
    let repo = Repo::here();
    let dir = tempfile::tempdir().unwrap();
    let addr = format!("unix:{}", dir.path().join("none.sock").display());
    let exe = repo.build_scene("blend", Target::Softgl).unwrap();
    let err = repo
        .run_scene_with(&exe, Target::Softgl, &[("SOFTGL_SERVER", &addr)])
        .unwrap_err();
    let want = format!("softgl: SOFTGL_SERVER={addr}: cannot reach the render server");
    assert!(err.contains(&want), "{err}");
    assert_eq!(
        err.matches("softgl:").count(),
        1,
        "one message from softgl: {err}"
    );
}
