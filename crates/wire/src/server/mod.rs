//! The render server behind `softgl serve`: listens on Unix sockets and loopback TCP, one
//! thread per client (`session.rs`), each client with its own contexts (`contexts.rs`), so
//! clients are isolated from each other. The accept loop polls its non-blocking listeners and
//! a stop flag (set by a signal handler or [`StopHandle::stop`]); stopping closes the
//! listeners (removing Unix socket files), shuts the clients' sockets down and joins their
//! threads. Connects, disconnects and errors are logged on stderr, one line each.

mod batch_stream;
pub(crate) mod contexts;
pub(crate) mod frames;
mod listen;
mod session;
mod surfaces;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::Duration;

use crate::addr::Stream;
use crate::error::Result;
use listen::Listener;

/// How long the accept loop sleeps when no client is waiting.
const POLL: Duration = Duration::from_millis(20);

pub(crate) fn log(line: &str) {
    eprintln!("softgl serve: {line}");
}

#[derive(Clone, Debug)]
pub struct ServerConfig {
    /// A client silent this long (or not reading for this long) is disconnected; None: never.
    pub idle_timeout: Option<Duration>,
    /// The token every client must send in its hello (`--token-file`); None: none asked
    /// (Unix sockets only: TCP listeners need one).
    pub token: Option<Vec<u8>>,
    /// TCP listeners are TLS with this configuration (`--tls-cert`, `--tls-key`).
    pub tls: Option<Arc<rustls::ServerConfig>>,
    /// Plain TCP is allowed, on loopback addresses only (`--insecure`).
    pub insecure: bool,
    /// Users besides the server's own whose processes may connect to its Unix sockets
    /// (`--allow-uid`).
    pub allow_uids: Vec<u32>,
}

impl Default for ServerConfig {
    fn default() -> Self {
        ServerConfig {
            idle_timeout: Some(Duration::from_secs(600)),
            token: None,
            tls: None,
            insecure: false,
            allow_uids: Vec::new(),
        }
    }
}

/// Stops a running [`Server`] from another thread.
#[derive(Clone, Debug)]
pub struct StopHandle(Arc<AtomicBool>);

impl StopHandle {
    pub fn stop(&self) {
        self.0.store(true, Ordering::SeqCst);
    }
}

pub struct Server {
    listeners: Vec<Listener>,
    stop: Arc<AtomicBool>,
    config: ServerConfig,
}

struct Client {
    handle: JoinHandle<()>,
    stream: Stream,
}

impl Server {
    /// Binds every address ("unix:PATH", "tcp:HOST:PORT"); TCP needs `config.token`, and
    /// `config.tls` or `config.insecure` with a loopback HOST (`listen`).
    pub fn bind(addrs: &[impl AsRef<str>], config: ServerConfig) -> Result<Server> {
        let listeners = addrs
            .iter()
            .map(|a| Listener::bind(a.as_ref(), &config))
            .collect::<Result<Vec<_>>>()?;
        Ok(Server {
            listeners,
            stop: Arc::new(AtomicBool::new(false)),
            config,
        })
    }

    /// The addresses clients can connect to, in the order they were given (TCP with the real
    /// port when port 0 was asked for).
    pub fn addresses(&self) -> Vec<String> {
        self.listeners.iter().map(Listener::address).collect()
    }

    pub fn stop_handle(&self) -> StopHandle {
        StopHandle(self.stop.clone())
    }

    /// The flag that stops the server when set (for signal handlers, e.g.
    /// `signal_hook::flag::register`).
    pub fn stop_flag(&self) -> Arc<AtomicBool> {
        self.stop.clone()
    }

    /// Accepts and serves clients until stopped, then closes everything and returns.
    pub fn run(self) {
        for a in self.addresses() {
            log(&format!("listening on {a}"));
        }
        let mut clients: Vec<Client> = Vec::new();
        let mut next_id = 0u64;
        while !self.stop.load(Ordering::SeqCst) {
            let mut accepted = false;
            for l in &self.listeners {
                match l.accept() {
                    Ok(Some(a)) => {
                        accepted = true;
                        next_id += 1;
                        let id = next_id;
                        log(&format!("client {id} connected from {}", a.peer));
                        let Ok(clone) = a.stream.try_clone() else {
                            log(&format!("client {id} dropped: cannot clone its socket"));
                            continue;
                        };
                        let config = self.config.clone();
                        let spawned = std::thread::Builder::new()
                            .name(format!("softgl-client-{id}"))
                            .spawn(move || session::serve(id, a, &config));
                        match spawned {
                            Ok(handle) => clients.push(Client {
                                handle,
                                stream: clone,
                            }),
                            Err(e) => log(&format!("client {id} dropped: no thread: {e}")),
                        }
                    }
                    Ok(None) => {}
                    Err(e) => log(&format!("accept on {}: {e}", l.address())),
                }
            }
            clients.retain(|c| !c.handle.is_finished());
            if !accepted {
                std::thread::sleep(POLL);
            }
        }
        log("stopping");
        drop(self.listeners);
        for c in &clients {
            let _ = c.stream.shutdown();
        }
        for c in clients {
            let _ = c.handle.join();
        }
        log("stopped");
    }
}
