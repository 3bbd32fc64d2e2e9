//! Threads with a display each, closed at the same time (`tests/x11/glx_threads.c`), run many
//! times in process: libXext frees its Generic Event bookkeeping with an unlocked check when
//! the last display it knows is closed, so two threads closing theirs at once freed it twice
//! (heap corruption, then a crash in XCloseDisplay, in about 5% of the runs; 9 of 100 under
//! AddressSanitizer). softgl keeps a display of its own registered
//! (`glx/src/present/shm.rs`, `keep_libxext_alive`). Every run must succeed with the same
//! image. Bounded: 60 runs of a program with its own timeout (without the fix, 2 of 3 runs of
//! this test with 25 runs failed).

use imagetest::harness::{Repo, Target};
use imagetest::x11;
use imagetest::xvfb::{need, XVFB};

#[test]
fn threads_closing_their_displays_at_once_never_crash() {
    if !need(&[XVFB]) {
        return;
    }
    let repo = Repo::here();
    let first = x11::render(&repo, "glx_threads", Target::Softgl).unwrap();
    let mut failures = Vec::new();
    for run in 1..60 {
        match x11::render(&repo, "glx_threads", Target::Softgl) {
            Ok(img) if img == first => {}
            Ok(_) => failures.push(format!("run {run}: another image")),
            Err(e) => failures.push(format!("run {run}: {e}")),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
