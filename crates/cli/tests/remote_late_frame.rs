//! Pipelined swaps and an application that stops drawing (issue #15): in remote mode a swap's
//! frame is read at the next swap, so the last frame of a program that swaps and then sleeps
//! in its event loop is still pending when it goes to sleep; softgl's own thread must show it
//! through its own X connection (`capi/src/remote/glx.rs`, `glx::present::side`).
//! `tests/remote/late_frame.c` draws red, swaps, draws green, swaps and waits in XNextEvent;
//! its window, read from another X client, must be all green, in process and over Unix and
//! TCP. Bounded in time (timeouts on every wait).

mod common;

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

use common::process::wait_exit;
use common::server::serve;
use imagetest::harness::Repo;
use imagetest::image::Image;
use imagetest::xvfb::{need, Xvfb, XVFB};

const TIMEOUT: Duration = Duration::from_secs(30);

#[test]
fn a_frame_left_pending_is_shown() {
    if !need(&[XVFB]) {
        return;
    }
    let repo = Repo::here();
    let lib = repo.ensure_softgl_lib().unwrap();
    let xgrab = imagetest::x11::build(&repo, "xgrab").unwrap();
    let dir = tempfile::tempdir().unwrap();
    let exe = dir.path().join("late_frame");
    let built = Command::new("cc")
        .arg(repo.root.join("tests/remote/late_frame.c"))
        .arg("-o")
        .arg(&exe)
        .args(["-lGL", "-lX11"])
        .status()
        .unwrap();
    assert!(built.success(), "cc tests/remote/late_frame.c failed");
    let server = serve();
    for addr in [None, Some(&server.unix), Some(&server.tcp)] {
        let x = Xvfb::start().unwrap();
        let mut cmd = Command::new(&exe);
        cmd.env("DISPLAY", x.display())
            .env("LD_LIBRARY_PATH", &lib)
            .env_remove("SOFTGL_SERVER")
            .stdin(Stdio::null())
            .stdout(Stdio::piped());
        if let Some(a) = addr {
            cmd.envs(server.env(a));
        }
        let mut child = cmd.spawn().unwrap();
        let out = child.stdout.take().unwrap();
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(out).lines().map_while(Result::ok) {
                let _ = tx.send(line);
            }
        });
        let line = rx.recv_timeout(TIMEOUT);
        if line.as_deref() != Ok("swapped") {
            let _ = child.kill();
            panic!("late_frame over {addr:?} did not swap: {line:?}");
        }
        // Well past the wait after which softgl shows a pending frame itself (10 ms).
        std::thread::sleep(Duration::from_millis(300));
        let pam = dir.path().join("late.pam");
        let _ = std::fs::remove_file(&pam);
        // xgrab reads the window, then sends it the key press that ends the program.
        let mut grab = Command::new(&xgrab)
            .arg("late_frame")
            .arg(&pam)
            .env("DISPLAY", x.display())
            .spawn()
            .unwrap();
        let grabbed = wait_exit(&mut grab, TIMEOUT, "xgrab");
        let status = wait_exit(&mut child, TIMEOUT, "late_frame");
        assert!(grabbed.success(), "xgrab over {addr:?}: {grabbed}");
        assert!(status.success(), "late_frame over {addr:?}: {status}");
        let img = Image::read_pam(&pam).unwrap();
        assert_eq!((img.width, img.height), (64, 48));
        let wrong = (0..img.height)
            .flat_map(|y| (0..img.width).map(move |x| (x, y)))
            .filter(|&(x, y)| img.pixel(x, y)[..3] != [0, 255, 0])
            .count();
        assert_eq!(
            wrong,
            0,
            "late_frame over {addr:?}: {wrong} pixels not green (first {:?})",
            img.pixel(0, 0)
        );
    }
}
