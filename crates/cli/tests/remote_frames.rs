//! Remote frames that change in part (issue #15): a frame brings only the tiles that changed
//! and the client writes only those into its framebuffer (`capi/src/remote`, `write_front`),
//! so the frames of `tests/remote/frames.c` (partial redraws, a buffer of another size in
//! between) must equal the in-process ones pixel for pixel, over a Unix socket (raw tiles)
//! and TCP (LZ4).

mod common;

use std::process::Command;

use common::process::build_osmesa_program;
use common::server::{serve, TOKEN};
use imagetest::harness::Repo;

#[test]
fn partly_changed_frames_equal_in_process() {
    let repo = Repo::here();
    let lib = repo.lib_dir();
    let dir = tempfile::tempdir().unwrap();
    let exe = build_osmesa_program(&repo.root, &lib, "frames", dir.path());
    let run = |envs: &[(&str, &str)]| {
        let out = Command::new(&exe)
            .env("LD_LIBRARY_PATH", &lib)
            .envs(envs.iter().copied())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "frames {envs:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        out.stdout
    };
    let local = run(&[]);
    assert_eq!(local.len(), (8 * 200 * 150 + 90 * 70) * 4);
    // The picture does change from frame to frame.
    let frame = 200 * 150 * 4;
    assert_ne!(local[..frame], local[frame..2 * frame]);
    let server = serve();
    for (addr, tiles) in [(&server.unix, "raw"), (&server.tcp, "lz4")] {
        let remote = run(&[
            ("SOFTGL_SERVER", addr),
            ("SOFTGL_TILES", tiles),
            ("SOFTGL_TOKEN", TOKEN),
        ]);
        assert_eq!(remote.len(), local.len(), "over {addr}");
        let first_bad = remote.iter().zip(&local).position(|(a, b)| a != b);
        assert_eq!(first_bad, None, "over {addr}: byte {first_bad:?} differs");
    }
}
