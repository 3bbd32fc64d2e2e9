//! Remote rendering over TLS with a token, end to end (issue #16): `softgl serve` on
//! loopback TCP with a self-signed certificate (rcgen, for 127.0.0.1) and a token file; the
//! OSMesa frames of `tests/remote/frames.c` through it, with `SOFTGL_TLS_CA` and
//! `SOFTGL_TOKEN_FILE`, equal the in-process ones byte for byte. Without the CA, with a wrong
//! token, and without a token the program gets one clear message and fails to create its
//! context; the server logs each refusal and goes on.

mod common;

use std::process::{Command, Stdio};
use std::time::Duration;

use common::process::{build_osmesa_program, lines};
use imagetest::harness::Repo;

const LIMIT: Duration = Duration::from_secs(30);

#[test]
fn frames_over_tls_with_a_token_equal_in_process() {
    let repo = Repo::here();
    let lib = repo.lib_dir();
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let ck = rcgen::generate_simple_self_signed(vec!["127.0.0.1".into()]).unwrap();
    std::fs::write(d.join("cert.pem"), ck.cert.pem()).unwrap();
    std::fs::write(d.join("key.pem"), ck.key_pair.serialize_pem()).unwrap();
    std::fs::write(d.join("token"), "tls-e2e-token\n").unwrap();
    std::fs::write(d.join("wrong"), "tls-e2e-tokeN\n").unwrap();
    let exe = build_osmesa_program(&repo.root, &lib, "frames", d);

    let mut server = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(["serve", "--listen", "tcp:127.0.0.1:0", "--token-file"])
        .arg(d.join("token"))
        .arg("--tls-cert")
        .arg(d.join("cert.pem"))
        .arg("--tls-key")
        .arg(d.join("key.pem"))
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let rx = lines(server.stderr.take().unwrap());
    let addr = loop {
        let l = rx
            .recv_timeout(LIMIT)
            .expect("softgl serve logs its address");
        if let Some(a) = l.strip_prefix("softgl serve: listening on ") {
            break a.to_string();
        }
    };
    let run = |envs: &[(&str, &std::path::Path)]| {
        let mut cmd = Command::new(&exe);
        cmd.env("LD_LIBRARY_PATH", &lib)
            .env_remove("SOFTGL_TOKEN")
            .env_remove("SOFTGL_TLS_CA");
        for (k, v) in envs {
            cmd.env(k, v);
        }
        cmd.output().unwrap()
    };
    let local = run(&[]);
    assert!(local.status.success());
    let server_env = std::path::PathBuf::from(&addr);
    let good = run(&[
        ("SOFTGL_SERVER", &server_env),
        ("SOFTGL_TLS_CA", &d.join("cert.pem")),
        ("SOFTGL_TOKEN_FILE", &d.join("token")),
    ]);
    assert!(
        good.status.success(),
        "{}",
        String::from_utf8_lossy(&good.stderr)
    );
    assert!(
        good.stdout == local.stdout,
        "frames over TLS differ from in process"
    );

    for (envs, says) in [
        (
            vec![("SOFTGL_TOKEN_FILE", d.join("token"))],
            "SOFTGL_TLS_CA",
        ),
        (
            vec![
                ("SOFTGL_TLS_CA", d.join("cert.pem")),
                ("SOFTGL_TOKEN_FILE", d.join("wrong")),
            ],
            "wrong token",
        ),
        (vec![("SOFTGL_TLS_CA", d.join("cert.pem"))], "SOFTGL_TOKEN"),
    ] {
        let mut all: Vec<(&str, &std::path::Path)> = vec![("SOFTGL_SERVER", &server_env)];
        all.extend(envs.iter().map(|(k, v)| (*k, v.as_path())));
        let out = run(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{envs:?} was served");
        assert!(err.contains(says), "{envs:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{envs:?}: one message: {err}");
    }
    // Each refusal is logged (the line may follow the client's exit by a moment).
    let mut log = Vec::new();
    while log
        .iter()
        .filter(|l: &&String| l.contains("refused"))
        .count()
        < 3
    {
        match rx.recv_timeout(LIMIT) {
            Ok(l) => log.push(l),
            Err(_) => panic!("three refusals logged: {log:#?}"),
        }
    }
    let _ = server.kill();
    let _ = server.wait();
}
