//! A private Xvfb for tests: started with `-displayfd` (it picks a free display itself), opened
//! with XOpenDisplay, and killed by its PID when the guard drops (also when a test panics).
//! When Xvfb or libX11 is not installed `XServer::start()` fails the test, unless
//! `SOFTGL_SKIP_X=1`: then it is None, with a note, and the test returns (`imagetest::xvfb`).

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};

use glx::xlib;
use imagetest::xvfb::{need, skip_or_fail, XVFB};
use x11_dl::xlib::{Display, Xlib};

pub struct XServer {
    child: Child,
    pub dpy: *mut Display,
    pub x: &'static Xlib,
}

impl XServer {
    /// A new Xvfb with one 640x480 screen of depth 24, and a connection to it.
    pub fn start() -> Option<XServer> {
        let Some(x) = xlib::xlib() else {
            skip_or_fail("libX11 is not installed (apt-get install libx11-6)");
            return None;
        };
        if !need(&[XVFB]) {
            return None;
        }
        let child = Command::new("Xvfb")
            .args([
                "-displayfd",
                "1",
                "-screen",
                "0",
                "640x480x24",
                "-nolisten",
                "tcp",
            ])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn();
        let mut child = child.expect("start Xvfb");
        let mut line = String::new();
        let stdout = child.stdout.take().expect("piped stdout");
        BufReader::new(stdout)
            .read_line(&mut line)
            .expect("Xvfb reports its display");
        let name = std::ffi::CString::new(format!(":{}", line.trim())).unwrap();
        // SAFETY: a NUL-terminated display name.
        let dpy = unsafe { (x.XOpenDisplay)(name.as_ptr()) };
        let server = XServer { child, dpy, x };
        assert!(!dpy.is_null(), "cannot open Xvfb display {name:?}");
        Some(server)
    }

    /// Closes the connection (before the server goes away).
    pub fn close(&mut self) {
        if !self.dpy.is_null() {
            // SAFETY: the display is open and closed once.
            unsafe { (self.x.XCloseDisplay)(self.dpy) };
            self.dpy = std::ptr::null_mut();
        }
    }
}

impl Drop for XServer {
    fn drop(&mut self) {
        self.close();
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
