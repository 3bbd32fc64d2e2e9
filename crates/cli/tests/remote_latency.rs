//! A frame costs one round trip (issue #15), and pipelined swaps overlap two of them:
//! glxgears renders through a proxy that adds 10 ms each way (a 20 ms round trip). Each swap
//! sends its frame's request and reads the previous frame's answer, so two frames are in
//! flight: it must reach at least 1.5 / RTT = 75 frames per second (swaps that waited for
//! their own frames would stop at 1 / RTT = 50) and cannot exceed 2 / RTT = 100 (with a
//! little slack for timing), which shows the proxy's delay is really paid, once per frame.
//! Bounded in time.

mod common;

use std::process::{Command, Stdio};
use std::time::Duration;

use common::proxy;
use common::server::{serve, TOKEN};
use imagetest::harness::Repo;
use imagetest::xvfb::{need, Xvfb, GLXGEARS, XVFB};

const RTT: f64 = 0.020;

#[test]
fn glxgears_pays_one_round_trip_per_frame() {
    if !need(&[XVFB, GLXGEARS]) {
        return;
    }
    let repo = Repo::here();
    let lib = repo.ensure_softgl_lib().unwrap();
    let server = serve();
    let addr = proxy::start(&server.unix, Duration::from_secs_f64(RTT / 2.0));
    let x = Xvfb::start().unwrap();
    let mut child = Command::new("glxgears")
        .env("DISPLAY", x.display())
        .env("LD_LIBRARY_PATH", &lib)
        .env("SOFTGL_SERVER", &addr)
        .env("SOFTGL_TOKEN", TOKEN)
        .env("vblank_mode", "0")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let rx = crate::common::process::lines(child.stdout.take().unwrap());
    // glxgears prints "N frames in 5.0 seconds = F FPS" every five seconds.
    let line = rx.recv_timeout(Duration::from_secs(30));
    let _ = child.kill();
    let _ = child.wait();
    let line = line.expect("glxgears printed its frame rate");
    let fps: f64 = line
        .split("= ")
        .nth(1)
        .and_then(|f| f.split_whitespace().next())
        .and_then(|f| f.parse().ok())
        .unwrap_or_else(|| panic!("no frame rate in {line:?}"));
    println!("glxgears over a {} ms round trip: {fps} fps", RTT * 1000.0);
    assert!(
        fps >= 1.5 / RTT,
        "{fps} fps: frames do not overlap their round trips of {RTT} s (pipelined swaps)"
    );
    assert!(
        fps <= 2.1 / RTT,
        "{fps} fps: faster than two frames per round trip, the proxy's delay is not paid"
    );
}
