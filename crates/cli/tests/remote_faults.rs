//! Faults (issue #16): a client killed mid-frame (SIGKILL) releases everything it held, so
//! the server's memory is back at its baseline within a second; a server killed under a
//! rendering client makes that client print one clear message and exit, with no crash or
//! hang. The client is `tests/remote/hog.c` (a 1024x1024 context, four 1024x1024 textures
//! and a 64k-vertex display list, rendering frames until killed). Bounded in time.

mod common;

use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use common::process::{build_osmesa_program, lines, wait_exit};
use imagetest::harness::Repo;

const LIMIT: Duration = Duration::from_secs(30);

/// A resident set size in KiB, from /proc.
fn rss_kib(pid: u32) -> u64 {
    std::fs::read_to_string(format!("/proc/{pid}/status"))
        .unwrap()
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap()
}

struct Served {
    server: Child,
    addr: String,
    _dir: tempfile::TempDir,
}

impl Drop for Served {
    fn drop(&mut self) {
        let _ = self.server.kill();
        let _ = self.server.wait();
    }
}

fn serve() -> Served {
    let dir = tempfile::tempdir().unwrap();
    let addr = format!("unix:{}", dir.path().join("s.sock").display());
    let mut server = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(["serve", "--listen", &addr])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let log = lines(server.stderr.take().unwrap());
    loop {
        let l = log.recv_timeout(LIMIT).expect("softgl serve starts");
        if l.contains("listening on") {
            break;
        }
    }
    std::thread::spawn(move || while log.recv().is_ok() {});
    Served {
        server,
        addr,
        _dir: dir,
    }
}

/// Starts the hog against `addr` and waits until the server has rendered its first frame.
fn hog(exe: &std::path::Path, lib: &std::path::Path, addr: &str) -> Child {
    let mut c = Command::new(exe)
        .env("LD_LIBRARY_PATH", lib)
        .env("SOFTGL_SERVER", addr)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let out = lines(c.stdout.take().unwrap());
    assert_eq!(
        out.recv_timeout(LIMIT).as_deref(),
        Ok("ready"),
        "hog did not render"
    );
    c
}

#[test]
fn a_killed_client_releases_its_memory() {
    let repo = Repo::here();
    let lib = repo.lib_dir();
    let dir = tempfile::tempdir().unwrap();
    let exe = build_osmesa_program(&repo.root, &lib, "hog", dir.path());
    let s = serve();
    let pid = s.server.id();
    let settle = |what: &str, below: u64| {
        let start = Instant::now();
        loop {
            let now = rss_kib(pid);
            if now <= below {
                return now;
            }
            if start.elapsed() > Duration::from_secs(1) {
                panic!("{what}: the server holds {now} KiB a second after, more than {below}");
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    };
    // A first client, so that the baseline has what every client leaves (code, stacks).
    let mut c = hog(&exe, &lib, &s.addr);
    c.kill().unwrap();
    c.wait().unwrap();
    std::thread::sleep(Duration::from_secs(1));
    let baseline = rss_kib(pid);
    for round in 0..2 {
        let mut c = hog(&exe, &lib, &s.addr);
        let loaded = rss_kib(pid);
        assert!(
            loaded > baseline + 40 * 1024,
            "the hog holds only {} KiB",
            loaded - baseline
        );
        // SIGKILL while it streams frames.
        c.kill().unwrap();
        c.wait().unwrap();
        let after = settle(&format!("round {round}"), baseline + 8 * 1024);
        println!("round {round}: baseline {baseline} KiB, loaded {loaded}, after {after}");
    }
}

#[test]
fn a_killed_server_ends_its_clients_with_one_message() {
    let repo = Repo::here();
    let lib = repo.lib_dir();
    let dir = tempfile::tempdir().unwrap();
    let exe = build_osmesa_program(&repo.root, &lib, "hog", dir.path());
    let mut s = serve();
    let mut c = hog(&exe, &lib, &s.addr);
    let err = lines(c.stderr.take().unwrap());
    s.server.kill().unwrap();
    s.server.wait().unwrap();
    let status = wait_exit(&mut c, LIMIT, "the client of a killed server");
    assert_eq!(status.code(), Some(1), "{status:?}");
    // Every line: the pipe closes with the client.
    let said: Vec<String> = err.iter().collect();
    assert_eq!(said.len(), 1, "{said:#?}");
    assert!(said[0].contains("went away"), "{said:#?}");
}
