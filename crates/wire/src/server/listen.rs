//! The server's listening sockets. TCP is refused unless every address the host resolves to is
//! a loopback address: there is no TLS or authentication yet (issue #16), so anyone who can
//! reach the port could drive the server. A Unix socket file is created by binding and
//! removed when its listener is dropped; a stale file (no server answers on it) is replaced,
//! a live one is an error.

use std::io;
use std::net::TcpListener;
use std::os::unix::fs::FileTypeExt;
use std::os::unix::net::{UnixListener, UnixStream};
use std::path::PathBuf;

use crate::addr::{Address, Stream};
use crate::error::{Result, WireError};

/// Send buffer asked for on Unix-socket connections: room for a whole frame (a 300x300 window
/// of changed tiles is 360 KB; the default buffer is 208 KiB).
const SEND_BUFFER: usize = 4 << 20;

pub(crate) enum Listener {
    Unix { l: UnixListener, path: PathBuf },
    Tcp(TcpListener),
}

impl Listener {
    pub(crate) fn bind(spec: &str) -> Result<Listener> {
        let fail = |why: String| WireError::Protocol(format!("cannot listen on '{spec}': {why}"));
        let l = match Address::parse(spec)? {
            Address::Unix(path) => {
                if let Ok(meta) = std::fs::symlink_metadata(&path) {
                    if !meta.file_type().is_socket() {
                        return Err(fail("the path exists and is not a socket".into()));
                    }
                    if UnixStream::connect(&path).is_ok() {
                        return Err(fail("a server is already listening there".into()));
                    }
                    std::fs::remove_file(&path).map_err(|e| fail(e.to_string()))?;
                }
                let l = UnixListener::bind(&path).map_err(|e| fail(e.to_string()))?;
                Listener::Unix { l, path }
            }
            Address::Tcp(host, port) => {
                let addrs = Address::resolve(&host, port)?;
                if let Some(a) = addrs.iter().find(|a| !a.ip().is_loopback()) {
                    return Err(fail(format!(
                        "{} is not a loopback address; until TLS and authentication arrive \
                         (issue #16) softgl serve listens on TCP only on loopback \
                         (127.0.0.1, ::1, localhost); use a unix: socket otherwise",
                        a.ip()
                    )));
                }
                Listener::Tcp(TcpListener::bind(&addrs[..]).map_err(|e| fail(e.to_string()))?)
            }
        };
        match &l {
            Listener::Unix { l, .. } => l.set_nonblocking(true)?,
            Listener::Tcp(l) => l.set_nonblocking(true)?,
        }
        Ok(l)
    }

    /// The address clients connect to (with the real port when 0 was asked for).
    pub(crate) fn address(&self) -> String {
        match self {
            Listener::Unix { path, .. } => format!("unix:{}", path.display()),
            Listener::Tcp(l) => match l.local_addr() {
                Ok(a) if a.is_ipv6() => format!("tcp:[{}]:{}", a.ip(), a.port()),
                Ok(a) => format!("tcp:{a}"),
                Err(_) => "tcp:?".into(),
            },
        }
    }

    /// A waiting connection (blocking from now on) and its peer's name, or None.
    pub(crate) fn accept(&self) -> io::Result<Option<(Stream, String)>> {
        let r = match self {
            Listener::Unix { l, path } => l
                .accept()
                .map(|(s, _)| (Stream::Unix(s), format!("unix:{}", path.display()))),
            Listener::Tcp(l) => l.accept().map(|(s, a)| {
                let _ = s.set_nodelay(true);
                (Stream::Tcp(s), format!("tcp:{a}"))
            }),
        };
        match r {
            Ok((s, peer)) => {
                match &s {
                    Stream::Unix(u) => u.set_nonblocking(false)?,
                    Stream::Tcp(t) => t.set_nonblocking(false)?,
                }
                // Best effort (the kernel caps it at net.core.wmem_max): a frame is written
                // whole and the server goes on with the next batch, instead of waiting for
                // the client to drain a default-sized buffer part way.
                let _ = match &s {
                    Stream::Unix(u) => socket2::SockRef::from(u).set_send_buffer_size(SEND_BUFFER),
                    Stream::Tcp(t) => socket2::SockRef::from(t).set_send_buffer_size(SEND_BUFFER),
                };
                Ok(Some((s, peer)))
            }
            Err(e) if e.kind() == io::ErrorKind::WouldBlock => Ok(None),
            Err(e) => Err(e),
        }
    }
}

impl Drop for Listener {
    fn drop(&mut self) {
        if let Listener::Unix { path, .. } = self {
            let _ = std::fs::remove_file(path);
        }
    }
}
