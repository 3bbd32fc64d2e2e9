//! A private X server for the X11 tests: `Xvfb -displayfd` picks a free display number itself
//! and writes it, once it accepts connections, to the file descriptor it is given. Here that
//! descriptor is Xvfb's stdout (a pipe), so no descriptor passing is needed. The server is
//! stopped by its PID (SIGTERM, then SIGKILL if it does not go) when the [`Xvfb`] is dropped, so
//! no other X server on the machine is touched.
//!
//! Every test program gets its own server: windows of programs that run at the same time then
//! cannot overlap, which matters because the programs read their windows back with XGetImage
//! (an obscured window's pixels are undefined, Xlib's XGetImage).
//!
//! A test that needs X checks first that the programs it runs are installed ([`need`]): when one
//! is missing the test fails, saying what to install, so that a machine without Xvfb cannot
//! pass the X tests by skipping them. Only `SOFTGL_SKIP_X=1`, set on purpose, turns that into
//! a skip with a printed note.

use std::io::{BufRead, BufReader};
use std::process::{Child, ChildStdout, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// How long Xvfb may take to report its display before it counts as failed to start.
const START_TIMEOUT: Duration = Duration::from_secs(60);
/// How long Xvfb may take to exit after SIGTERM before it is killed.
const STOP_TIMEOUT: Duration = Duration::from_secs(10);

/// The default screen: large enough for every test window and glxgears at 1024x768.
pub const SCREEN: &str = "1280x1024x24";

/// A program an X test runs, and the Debian package that has it.
pub type Program = (&'static str, &'static str);
pub const XVFB: Program = ("Xvfb", "xvfb");
pub const GLXGEARS: Program = ("glxgears", "mesa-utils");
pub const GLXINFO: Program = ("glxinfo", "mesa-utils");

/// The variable that lets X tests skip when what they need is missing: `SOFTGL_SKIP_X=1`.
pub const SKIP_X: &str = "SOFTGL_SKIP_X";

/// Whether every program of `programs` is on PATH. When one is missing: the calling test fails
/// (this panics, naming the package to install), unless `SOFTGL_SKIP_X=1`; then this prints a
/// note and returns false, and the test returns at once (skips).
pub fn need(programs: &[Program]) -> bool {
    let missing: Vec<String> = programs
        .iter()
        .filter(|(program, _)| !on_path(program))
        .map(|(program, package)| format!("{program} (apt-get install {package})"))
        .collect();
    if !missing.is_empty() {
        skip_or_fail(&format!("not installed: {}", missing.join(", ")));
    }
    missing.is_empty()
}

/// For a test that cannot run because `why`: a note when `SOFTGL_SKIP_X=1` (the caller then
/// returns, skipping the test), otherwise a panic that fails the test.
pub fn skip_or_fail(why: &str) {
    let thread = std::thread::current();
    let test = thread.name().unwrap_or("an X test");
    if std::env::var(SKIP_X).is_ok_and(|v| v == "1") {
        eprintln!("SKIP {test}: {why} ({SKIP_X}=1)");
        return;
    }
    panic!(
        "{test} needs X: {why}; install it (.ci/run does) or set {SKIP_X}=1 to skip the X tests \
         on purpose"
    );
}

/// Whether `program` is an executable file in a directory of PATH.
fn on_path(program: &str) -> bool {
    use std::os::unix::fs::PermissionsExt;
    let path = std::env::var_os("PATH").unwrap_or_default();
    std::env::split_paths(&path).any(|dir| {
        std::fs::metadata(dir.join(program))
            .is_ok_and(|m| m.is_file() && m.permissions().mode() & 0o111 != 0)
    })
}

/// A running Xvfb, stopped on drop.
#[derive(Debug)]
pub struct Xvfb {
    child: Child,
    /// Kept open: Xvfb owns the write end of this pipe until it exits.
    _stdout: ChildStdout,
    display: String,
}

impl Xvfb {
    /// Starts an Xvfb with the [`SCREEN`] geometry and waits until it accepts connections.
    pub fn start() -> Result<Xvfb, String> {
        Self::start_with(SCREEN)
    }

    /// Starts an Xvfb whose screen 0 is `screen` (`WxHxDEPTH`).
    pub fn start_with(screen: &str) -> Result<Xvfb, String> {
        let mut child = Command::new("Xvfb")
            .args([
                "-displayfd",
                "1",
                "-screen",
                "0",
                screen,
                "-nolisten",
                "tcp",
            ])
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| format!("cannot start Xvfb (apt-get install xvfb): {e}"))?;
        let Some(stdout) = child.stdout.take() else {
            stop(&mut child);
            return Err("Xvfb: no stdout pipe".into());
        };
        // Read the display number on a thread, so a server that never answers times out.
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            let mut reader = BufReader::new(stdout);
            let mut line = String::new();
            let got = reader.read_line(&mut line).map(|n| n > 0);
            tx.send((got, line, reader.into_inner())).ok();
        });
        let (got, line, stdout) = match rx.recv_timeout(START_TIMEOUT) {
            Ok(answer) => answer,
            Err(_) => {
                stop(&mut child);
                return Err(format!("Xvfb gave no display within {START_TIMEOUT:?}"));
            }
        };
        let number = line.trim();
        if !matches!(got, Ok(true))
            || number.is_empty()
            || !number.bytes().all(|b| b.is_ascii_digit())
        {
            let status = child.try_wait().ok().flatten();
            stop(&mut child);
            return Err(format!(
                "Xvfb did not report a display (read {line:?}, {got:?}, exit status {status:?})"
            ));
        }
        Ok(Xvfb {
            child,
            _stdout: stdout,
            display: format!(":{number}"),
        })
    }

    /// The value for `DISPLAY`, e.g. `:3`.
    pub fn display(&self) -> &str {
        &self.display
    }

    /// The server's process id.
    pub fn pid(&self) -> u32 {
        self.child.id()
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        stop(&mut self.child);
    }
}

/// Stops `child` by its PID: SIGTERM (Xvfb then removes its lock file and socket), and SIGKILL
/// if it is still there after [`STOP_TIMEOUT`].
fn stop(child: &mut Child) {
    if matches!(child.try_wait(), Ok(Some(_))) {
        return;
    }
    let termed = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if termed {
        let start = Instant::now();
        while start.elapsed() < STOP_TIMEOUT {
            if matches!(child.try_wait(), Ok(Some(_))) {
                return;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }
    child.kill().ok();
    child.wait().ok();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn programs_are_found_on_path() {
        assert!(on_path("sh"));
        assert!(!on_path("softgl-no-such-program"));
        assert!(need(&[("sh", "dash")]));
    }

    fn process_exists(pid: u32) -> bool {
        std::path::Path::new(&format!("/proc/{pid}")).exists()
    }

    /// Two servers get different displays, each has its socket while it runs, and dropping one
    /// ends that process (and only that one).
    #[test]
    fn servers_are_private_and_stopped_on_drop() {
        if !need(&[XVFB]) {
            return;
        }
        let a = Xvfb::start().expect("Xvfb");
        let b = Xvfb::start().expect("Xvfb");
        assert_ne!(a.display(), b.display());
        for x in [&a, &b] {
            let n = &x.display()[1..];
            let socket = format!("/tmp/.X11-unix/X{n}");
            assert!(std::path::Path::new(&socket).exists(), "{socket}");
        }
        let (pa, pb) = (a.pid(), b.pid());
        drop(a);
        assert!(!process_exists(pa), "Xvfb {pa} still runs after drop");
        assert!(process_exists(pb), "dropping one Xvfb stopped the other");
        drop(b);
        assert!(!process_exists(pb));
    }
}
