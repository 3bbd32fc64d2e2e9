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
pub use contexts::ClientLimits;
use listen::Listener;

/// Connections refused for being past `max_clients` that may be answered at once (each on a
/// thread of its own for at most the handshake's time); more are closed unanswered.
const MAX_REFUSING: usize = 8;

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
    /// Clients served at once (`--max-clients`); one more gets status UNAVAILABLE.
    pub max_clients: usize,
    /// Largest message a client may send, in bytes (`--max-message`, at most MAX_MESSAGE).
    pub max_message: u32,
    /// What each client may hold (`--max-contexts`, `--max-client-mem`).
    pub limits: ClientLimits,
}

impl Default for ServerConfig {
    fn default() -> Self {
        ServerConfig {
            idle_timeout: Some(Duration::from_secs(600)),
            token: None,
            tls: None,
            insecure: false,
            allow_uids: Vec::new(),
            max_clients: 256,
            max_message: crate::MAX_MESSAGE,
            limits: ClientLimits::default(),
        }
    }
}

/// One whole server session over `input` (a client's bytes from its hello on) and what the
/// server wrote back: for fuzzing and property tests of a session (`fuzz/`,
/// `tests/session_bytes.rs`). The client is admitted as a Unix peer of the server's uid,
/// with `config`'s token and limits. Never panics: whatever `input` holds, the session ends
/// with Ok (the client left) or Err (it was dropped).
#[doc(hidden)]
pub fn session_over_bytes(
    input: &[u8],
    config: &ServerConfig,
) -> (std::result::Result<String, String>, Vec<u8>) {
    struct Duplex<'a> {
        input: &'a [u8],
        output: Vec<u8>,
    }
    impl std::io::Read for Duplex<'_> {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            self.input.read(buf)
        }
    }
    impl std::io::Write for Duplex<'_> {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.output.write(buf)
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    let mut reader = std::io::BufReader::new(Duplex {
        input,
        output: Vec::new(),
    });
    let end = session::converse(&mut reader, config, |_| Ok(()));
    (end, reader.into_inner().output)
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
    /// Answers client `id`, past `max_clients`, with status UNAVAILABLE on a thread of its
    /// own, or closes it unanswered when `MAX_REFUSING` such answers are under way.
    fn refuse_full(
        &self,
        id: u64,
        a: listen::Accepted,
        refusing: &Arc<std::sync::atomic::AtomicUsize>,
    ) {
        let max = self.config.max_clients;
        if refusing.fetch_add(1, Ordering::SeqCst) >= MAX_REFUSING {
            refusing.fetch_sub(1, Ordering::SeqCst);
            log(&format!(
                "client {id} dropped: {max} clients are served (--max-clients)"
            ));
            return;
        }
        let config = self.config.clone();
        let refusing = refusing.clone();
        let spawned = std::thread::Builder::new()
            .name(format!("softgl-refuse-{id}"))
            .spawn(move || {
                session::refuse_full(id, a, &config);
                refusing.fetch_sub(1, Ordering::SeqCst);
            });
        if spawned.is_err() {
            log(&format!("client {id} dropped: no thread to answer it"));
        }
    }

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
        let refusing = Arc::new(std::sync::atomic::AtomicUsize::new(0));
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
                        clients.retain(|c| !c.handle.is_finished());
                        if clients.len() >= self.config.max_clients {
                            self.refuse_full(id, a, &refusing);
                            continue;
                        }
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
