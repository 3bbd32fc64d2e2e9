//! Remote mode end to end (issue #15): `softgl serve` listens on a Unix socket and on TCP
//! loopback; every C scene of `tests/scenes` runs on softgl's libOSMesa with `SOFTGL_SERVER`
//! set to each (frames as raw tiles over the socket, LZ4 ones over TCP), and its image must
//! equal the in-process one pixel for pixel. A server that is
//! not there makes the scene fail at once with one message on stderr. Bounded in time.

mod common;

use common::server::{serve, TOKEN};
use imagetest::harness::{Repo, Target};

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
        // Raw tiles over the Unix socket, LZ4 ones over TCP.
        for (addr, tiles) in [(&server.unix, "raw"), (&server.tcp, "lz4")] {
            let envs = [
                ("SOFTGL_SERVER", addr.as_str()),
                ("SOFTGL_TILES", tiles),
                ("SOFTGL_TOKEN", TOKEN),
            ];
            match repo.run_scene_with(&exe, Target::Softgl, &envs) {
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
