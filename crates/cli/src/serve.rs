//! `softgl serve --listen ADDR [--listen ADDR ...] [options]`: the render server
//! (`wire::server`, `docs/SECURITY.md`). ADDR is `unix:PATH` or `tcp:HOST:PORT`. TCP needs a
//! token (`--token-file`) and is TLS (`--tls-cert`, `--tls-key`); plain TCP only with
//! `--insecure`, on loopback. Unix sockets are owner-only; `--allow-uid` lets other users'
//! processes in. SIGTERM and SIGINT stop it cleanly: the listeners close, Unix socket files
//! are removed, clients are disconnected, and it exits with status 0.
use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Command, ExitCode};
use std::time::Duration;

use wire::server::{Server, ServerConfig};

pub const USAGE: &str = "softgl serve --listen unix:PATH|tcp:HOST:PORT [--listen ...] \
     [--token-file FILE] [--tls-cert FILE --tls-key FILE | --insecure] [--allow-uid UID ...] \
     [--idle-timeout SECS] [--max-clients N] [--max-contexts N] [--max-message BYTES] \
     [--max-client-mem BYTES]";

const HELP: &str = "  --token-file FILE  clients must send this token (SOFTGL_TOKEN / SOFTGL_TOKEN_FILE); needed for TCP
  --tls-cert FILE, --tls-key FILE  PEM certificate chain and private key: TCP is TLS
  --insecure  plain TCP, accepted only on loopback addresses
  --allow-uid UID  a user besides this one whose processes may use the Unix sockets (repeatable)
  --idle-timeout SECS  disconnect clients silent this long; 0 never (default 600)
  --max-clients N  clients served at once; one more is refused (default 256)
  --max-contexts N  contexts, and surfaces, per client (default 1024)
  --max-message BYTES  largest message a client may send (default and most 64M)
  --max-client-mem BYTES  a client's framebuffers at most (default 1G)
  BYTES: a number, or one with K, M or G (1024-based)";

/// A byte count: digits, optionally followed by K, M or G (1024-based).
fn bytes(s: &str) -> Option<u64> {
    let (digits, shift) = match s.as_bytes().last()? {
        b'K' | b'k' => (&s[..s.len() - 1], 10),
        b'M' | b'm' => (&s[..s.len() - 1], 20),
        b'G' | b'g' => (&s[..s.len() - 1], 30),
        _ => (s, 0),
    };
    digits.parse::<u64>().ok()?.checked_mul(1 << shift)
}

/// The options of the binary's allocator (mimalloc, `main.rs`) for the server, which it reads
/// only at process start: a freed page goes back to the system at once, so that a client's
/// memory leaves with it (its thread's pages would otherwise stay resident until reused).
const ALLOCATOR_ENV: [(&str, &str); 2] = [
    ("MIMALLOC_PURGE_DECOMMITS", "1"),
    ("MIMALLOC_PURGE_DELAY", "0"),
];

pub fn main(args: &[String]) -> Result<ExitCode, String> {
    if std::env::var_os(ALLOCATOR_ENV[0].0).is_none() {
        if let Ok(exe) = std::env::current_exe() {
            // The same process (pid, signals, files), started again with the options set;
            // exec returns only when it failed, and the server then runs with the defaults.
            let err = Command::new(exe)
                .arg("serve")
                .args(args)
                .envs(ALLOCATOR_ENV)
                .exec();
            eprintln!("softgl serve: running with the allocator's defaults (exec: {err})");
        }
    }
    let mut listen = Vec::new();
    let mut config = ServerConfig::default();
    let (mut cert, mut key) = (None, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |flag: &str, what: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{flag} needs {what}; usage: {USAGE}"))
        };
        match a.as_str() {
            "--listen" => listen.push(value("--listen", "an address")?),
            "--idle-timeout" => {
                let secs: u64 = value("--idle-timeout", "whole seconds")?
                    .parse()
                    .map_err(|_| format!("--idle-timeout needs whole seconds; usage: {USAGE}"))?;
                config.idle_timeout = (secs > 0).then(|| Duration::from_secs(secs));
            }
            "--token-file" => {
                let f = value("--token-file", "a file")?;
                let token = wire::handshake::read_token_file(Path::new(&f))
                    .map_err(|e| format!("serve: {e}"))?;
                config.token = Some(token);
            }
            "--tls-cert" => cert = Some(value("--tls-cert", "a PEM file")?),
            "--tls-key" => key = Some(value("--tls-key", "a PEM file")?),
            "--insecure" => config.insecure = true,
            "--max-clients" => {
                config.max_clients = value("--max-clients", "a count")?
                    .parse()
                    .ok()
                    .filter(|&n| n > 0)
                    .ok_or_else(|| {
                        format!("--max-clients needs a count above 0; usage: {USAGE}")
                    })?;
            }
            "--max-contexts" => {
                config.limits.max_contexts = value("--max-contexts", "a count")?
                    .parse()
                    .ok()
                    .filter(|&n| n > 0)
                    .ok_or_else(|| {
                        format!("--max-contexts needs a count above 0; usage: {USAGE}")
                    })?;
            }
            "--max-message" => {
                config.max_message = bytes(&value("--max-message", "a size")?)
                    .filter(|&n| (1024..=u64::from(wire::MAX_MESSAGE)).contains(&n))
                    .ok_or_else(|| {
                        format!("--max-message needs a size from 1K to 64M; usage: {USAGE}")
                    })? as u32;
            }
            "--max-client-mem" => {
                config.limits.max_framebuffer_bytes = bytes(&value("--max-client-mem", "a size")?)
                    .filter(|&n| n > 0)
                    .ok_or_else(|| format!("--max-client-mem needs a size; usage: {USAGE}"))?;
            }
            "--allow-uid" => {
                let uid = value("--allow-uid", "a numeric uid")?
                    .parse()
                    .map_err(|_| format!("--allow-uid needs a numeric uid; usage: {USAGE}"))?;
                config.allow_uids.push(uid);
            }
            "-h" | "--help" => {
                println!("usage: {USAGE}\n{HELP}");
                return Ok(ExitCode::SUCCESS);
            }
            other => return Err(format!("serve: unknown argument '{other}'; usage: {USAGE}")),
        }
    }
    match (cert, key) {
        (Some(c), Some(k)) => {
            if config.insecure {
                return Err("serve: --insecure and --tls-cert exclude each other".into());
            }
            config.tls = Some(
                wire::tls::server_config(Path::new(&c), Path::new(&k))
                    .map_err(|e| format!("serve: {e}"))?,
            );
        }
        (None, None) => {}
        _ => return Err("serve: --tls-cert and --tls-key go together".into()),
    }
    if listen.is_empty() {
        return Err(format!("serve: no --listen address; usage: {USAGE}"));
    }
    let server = Server::bind(&listen, config).map_err(|e| e.to_string())?;
    for sig in [signal_hook::consts::SIGTERM, signal_hook::consts::SIGINT] {
        signal_hook::flag::register(sig, server.stop_flag())
            .map_err(|e| format!("cannot handle signal {sig}: {e}"))?;
    }
    server.run();
    Ok(ExitCode::SUCCESS)
}
