//! The server's listening sockets (`docs/SECURITY.md`).
//!
//! - TCP needs a token (`--token-file`), and is TLS when a certificate is given
//!   (`--tls-cert`/`--tls-key`); plain TCP needs `--insecure`, which is refused unless every
//!   address the host resolves to is a loopback address. These are start-up errors.
//! - A Unix socket file is owner-only (mode 0600) unless `--allow-uid` names other users
//!   (then 0666: the peer's uid, SO_PEERCRED, is what admits a client, `session`). It is
//!   created by binding and removed when its listener is dropped; a stale file (no server
//!   answers on it) is replaced, a live one is an error.

use std::io;
use std::net::TcpListener;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::os::unix::net::{UnixListener, UnixStream};
use std::path::PathBuf;
use std::sync::Arc;

use crate::addr::{Address, Stream};
use crate::error::{Result, WireError};

/// Send buffer asked for on Unix-socket connections: room for a whole frame (a 300x300 window
/// of changed tiles is 360 KB; the default buffer is 208 KiB).
const SEND_BUFFER: usize = 4 << 20;

pub(crate) enum Listener {
    Unix {
        l: UnixListener,
        path: PathBuf,
    },
    Tcp {
        l: TcpListener,
        /// Its clients speak TLS (None: in the clear, `--insecure`).
        tls: Option<Arc<rustls::ServerConfig>>,
    },
}

/// A connection just accepted, before its handshake.
pub(crate) struct Accepted {
    /// The socket (Unix or plain TCP: a TLS listener's handshake runs on the client's thread).
    pub stream: Stream,
    pub peer: String,
    /// The listener is TLS.
    pub tls: Option<Arc<rustls::ServerConfig>>,
    /// A Unix-socket peer's uid (SO_PEERCRED); None for TCP, or when it cannot be read.
    pub uid: Option<u32>,
}

impl Listener {
    pub(crate) fn bind(spec: &str, config: &super::ServerConfig) -> Result<Listener> {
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
                // Owner-only unless other uids are let in (the peer check admits them).
                let mode = if config.allow_uids.is_empty() {
                    0o600
                } else {
                    0o666
                };
                std::fs::set_permissions(&path, std::fs::Permissions::from_mode(mode))
                    .map_err(|e| fail(format!("cannot set the socket's mode: {e}")))?;
                Listener::Unix { l, path }
            }
            Address::Tcp(host, port) => {
                let addrs = Address::resolve(&host, port)?;
                if config.token.is_none() {
                    return Err(fail(
                        "TCP needs a token (--token-file FILE): anyone who can reach the port \
                         could drive the server otherwise"
                            .into(),
                    ));
                }
                if config.tls.is_none() {
                    if !config.insecure {
                        return Err(fail(
                            "TCP is TLS: give --tls-cert FILE and --tls-key FILE (plain TCP \
                             only with --insecure, on loopback)"
                                .into(),
                        ));
                    }
                    if let Some(a) = addrs.iter().find(|a| !a.ip().is_loopback()) {
                        return Err(fail(format!(
                            "{} is not a loopback address; --insecure (plain TCP) is accepted \
                             only on loopback (127.0.0.1, ::1, localhost): use TLS \
                             (--tls-cert, --tls-key)",
                            a.ip()
                        )));
                    }
                }
                let l = TcpListener::bind(&addrs[..]).map_err(|e| fail(e.to_string()))?;
                Listener::Tcp {
                    l,
                    tls: config.tls.clone(),
                }
            }
        };
        match &l {
            Listener::Unix { l, .. } => l.set_nonblocking(true)?,
            Listener::Tcp { l, .. } => l.set_nonblocking(true)?,
        }
        Ok(l)
    }

    /// The address clients connect to (with the real port when 0 was asked for).
    pub(crate) fn address(&self) -> String {
        match self {
            Listener::Unix { path, .. } => format!("unix:{}", path.display()),
            Listener::Tcp { l, .. } => match l.local_addr() {
                Ok(a) if a.is_ipv6() => format!("tcp:[{}]:{}", a.ip(), a.port()),
                Ok(a) => format!("tcp:{a}"),
                Err(_) => "tcp:?".into(),
            },
        }
    }

    /// A waiting connection (blocking from now on), or None.
    pub(crate) fn accept(&self) -> io::Result<Option<Accepted>> {
        let r = match self {
            Listener::Unix { l, path } => l.accept().map(|(s, _)| {
                let uid = rustix::net::sockopt::socket_peercred(&s)
                    .ok()
                    .map(|c| c.uid.as_raw());
                Accepted {
                    stream: Stream::Unix(s),
                    peer: format!("unix:{}", path.display()),
                    tls: None,
                    uid,
                }
            }),
            Listener::Tcp { l, tls } => l.accept().map(|(s, a)| {
                let _ = s.set_nodelay(true);
                Accepted {
                    stream: Stream::Tcp(s),
                    peer: format!("tcp:{a}"),
                    tls: tls.clone(),
                    uid: None,
                }
            }),
        };
        match r {
            Ok(a) => {
                match &a.stream {
                    Stream::Unix(u) => {
                        u.set_nonblocking(false)?;
                        // Best effort (the kernel caps it at net.core.wmem_max): a frame is
                        // written whole and the server goes on with the next batch, instead
                        // of waiting for the client to drain a default-sized buffer part way.
                        let _ = socket2::SockRef::from(u).set_send_buffer_size(SEND_BUFFER);
                    }
                    Stream::Tcp(t) => {
                        t.set_nonblocking(false)?;
                        let _ = socket2::SockRef::from(t).set_send_buffer_size(SEND_BUFFER);
                    }
                    _ => {}
                }
                Ok(Some(a))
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
