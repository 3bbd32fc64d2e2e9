//! Unix sockets admit only the server's own uid and those of `--allow-uid` (issue #16,
//! SO_PEERCRED), and are owner-only files unless other uids are allowed. Needs root (to run
//! a client as `nobody`, with setpriv); elsewhere it says so and checks only the own uid.
//! The client is `tests/remote/hello_status.c`: it prints the status of the server's hello.

use std::os::unix::fs::PermissionsExt;
use std::path::Path;
use std::process::Command;

use wire::handshake::status;
use wire::server::{Server, ServerConfig};

const NOBODY: u32 = 65534;

fn readable(p: &Path) {
    std::fs::set_permissions(p, std::fs::Permissions::from_mode(0o755)).unwrap();
}

/// Runs the client as `nobody` against `sock`: its exit code and output.
fn as_nobody(client: &Path, sock: &Path) -> (Option<i32>, String) {
    let out = Command::new("setpriv")
        .args([
            "--reuid",
            &NOBODY.to_string(),
            "--regid",
            &NOBODY.to_string(),
        ])
        .arg("--clear-groups")
        .arg(client)
        .arg(sock)
        .output()
        .expect("setpriv runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).trim().to_string(),
    )
}

#[test]
fn unix_peers_are_admitted_by_uid() {
    let dir = tempfile::tempdir().unwrap();
    readable(dir.path());
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let client = dir.path().join("hello_status");
    let built = Command::new("cc")
        .arg(root.join("tests/remote/hello_status.c"))
        .arg("-o")
        .arg(&client)
        .status()
        .unwrap();
    assert!(built.success(), "cc tests/remote/hello_status.c");
    readable(&client);

    let run = |allow: Vec<u32>| {
        let sock = dir
            .path()
            .join(format!("s{allow:?}").replace([' ', ','], ""));
        let addr = format!("unix:{}", sock.display());
        let server = Server::bind(
            &[addr.as_str()],
            ServerConfig {
                allow_uids: allow.clone(),
                ..ServerConfig::default()
            },
        )
        .unwrap();
        let mode = std::fs::metadata(&sock).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, if allow.is_empty() { 0o600 } else { 0o666 });
        let stop = server.stop_handle();
        let thread = std::thread::spawn(move || server.run());
        // The server's own uid is always admitted.
        let own = Command::new(&client).arg(&sock).output().unwrap();
        assert_eq!(
            String::from_utf8_lossy(&own.stdout).trim(),
            status::OK.to_string()
        );
        let nobody = own_uid() == 0;
        let theirs = nobody.then(|| as_nobody(&client, &sock));
        stop.stop();
        thread.join().unwrap();
        theirs
    };

    if own_uid() != 0 {
        run(Vec::new());
        eprintln!("peer_uid: not root, the other-uid cases are not run");
        return;
    }
    // Owner-only: nobody cannot even connect.
    let (code, _) = run(Vec::new()).unwrap();
    assert_eq!(code, Some(3), "connect as nobody to a 0600 socket");
    // Another uid allowed: nobody connects and is refused by its uid.
    let (code, out) = run(vec![NOBODY - 1]).unwrap();
    assert_eq!((code, out), (Some(0), status::UNAVAILABLE.to_string()));
    // Nobody allowed.
    let (code, out) = run(vec![NOBODY]).unwrap();
    assert_eq!((code, out), (Some(0), status::OK.to_string()));
}

fn own_uid() -> u32 {
    // The test's own uid, from /proc (no unsafe, no extra dependency).
    std::fs::read_to_string("/proc/self/status")
        .unwrap()
        .lines()
        .find_map(|l| l.strip_prefix("Uid:"))
        .and_then(|l| l.split_whitespace().next())
        .and_then(|u| u.parse().ok())
        .unwrap()
}
