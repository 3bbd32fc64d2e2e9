//! `softgl serve` as a process: it listens on a Unix socket and loopback TCP (port 0, the real
//! port read from its log), serves a client drawing a frame on each, logs connects and
//! disconnects, and on SIGTERM exits with status 0 having removed its socket file. A
//! non-loopback TCP address is refused with a message naming issue #16. Bounded in time.

use std::process::{Command, Stdio};
use std::time::Duration;

mod common;

use common::process::wait_exit;
use gl::enums::*;
use wire::{Connection, ContextConfig, FrameBuffer};

const LIMIT: Duration = Duration::from_secs(30);

#[test]
fn serve_draws_for_clients_and_stops_on_sigterm() {
    let dir = tempfile::tempdir().unwrap();
    let sock = dir.path().join("softgl.sock");
    let unix = format!("unix:{}", sock.display());
    let token = dir.path().join("token");
    std::fs::write(&token, "serve-test\n").unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(["serve", "--listen", &unix, "--listen", "tcp:127.0.0.1:0"])
        .args(["--insecure", "--token-file"])
        .arg(&token)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let rx = crate::common::process::lines(child.stderr.take().unwrap());
    let mut log = Vec::new();
    let next_line = |log: &mut Vec<String>| {
        let l = rx.recv_timeout(LIMIT).expect("a log line in time");
        log.push(l.clone());
        l
    };
    let mut tcp = None;
    while tcp.is_none() {
        let l = next_line(&mut log);
        if let Some(a) = l.strip_prefix("softgl serve: listening on tcp:") {
            tcp = Some(format!("tcp:{a}"));
        }
    }
    let tcp = tcp.unwrap();
    assert!(sock.exists());

    for addr in [unix.as_str(), tcp.as_str()] {
        let hello = wire::ClientHello::new(0).with_token(b"serve-test");
        let mut c = Connection::connect_with(addr, &hello).unwrap();
        c.set_timeout(Some(LIMIT)).unwrap();
        c.create_context(7, 16, 16, ContextConfig::default(), None)
            .unwrap();
        c.batch(
            7,
            vec![
                gl::Command::ClearColor {
                    c: [0.0, 0.0, 1.0, 1.0],
                },
                gl::Command::Clear {
                    mask: GL_COLOR_BUFFER_BIT,
                },
            ],
        )
        .unwrap();
        let f = c.read_frame(7, FrameBuffer::Front).unwrap();
        assert_eq!(f.image.pixel(8, 8), [0, 0, 255, 255]);
        c.goodbye().unwrap();
    }

    let status = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let status = wait_exit(&mut child, LIMIT, "softgl serve");
    assert!(status.success(), "{status:?}");
    assert!(!sock.exists(), "socket file removed");
    while let Ok(l) = rx.recv_timeout(Duration::from_secs(2)) {
        log.push(l);
    }
    let count = |s: &str| log.iter().filter(|l| l.contains(s)).count();
    assert_eq!(count(" connected from "), 2, "{log:#?}");
    assert_eq!(count("disconnected: goodbye"), 2, "{log:#?}");
    assert_eq!(count("stopped"), 1, "{log:#?}");
}

#[test]
fn serve_refuses_unsafe_tcp_and_bad_arguments() {
    let dir = tempfile::tempdir().unwrap();
    let token = dir.path().join("token");
    std::fs::write(&token, "t\n").unwrap();
    let token = token.to_str().unwrap();
    let empty = dir.path().join("empty");
    std::fs::write(&empty, "\n").unwrap();
    let empty = empty.to_str().unwrap();
    for (args, why) in [
        (&["--listen", "tcp:127.0.0.1:0"][..], "token"),
        (
            &["--listen", "tcp:127.0.0.1:0", "--token-file", token],
            "TLS",
        ),
        (
            &[
                "--listen",
                "tcp:0.0.0.0:0",
                "--token-file",
                token,
                "--insecure",
            ],
            "loopback",
        ),
        (&["--listen", "unix:/tmp/x", "--token-file", empty], "empty"),
        (
            &["--listen", "unix:/tmp/x", "--tls-cert", token],
            "together",
        ),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_softgl"))
            .arg("serve")
            .args(args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(why), "{args:?}: {err}");
    }
    for args in [
        &["serve"][..],
        &["serve", "--listen"],
        &["serve", "--bogus"],
        &["serve", "--listen", "unix:/tmp/x", "--allow-uid", "me"],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_softgl"))
            .args(args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
    }
}
