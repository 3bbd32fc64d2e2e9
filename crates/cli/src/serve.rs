//! `softgl serve --listen ADDR [--listen ADDR ...] [--idle-timeout SECS]`: the render server
//! (`wire::server`). ADDR is `unix:PATH` or `tcp:HOST:PORT` with a loopback HOST (no TLS or
//! authentication before issue #16). SIGTERM and SIGINT stop it cleanly: the listeners close,
//! Unix socket files are removed, clients are disconnected, and it exits with status 0.
use std::process::ExitCode;
use std::time::Duration;

use wire::server::{Server, ServerConfig};

pub const USAGE: &str =
    "softgl serve --listen unix:PATH|tcp:HOST:PORT [--listen ...] [--idle-timeout SECS]";

pub fn main(args: &[String]) -> Result<ExitCode, String> {
    let mut listen = Vec::new();
    let mut config = ServerConfig::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--listen" => listen.push(
                it.next()
                    .ok_or_else(|| format!("--listen needs an address; usage: {USAGE}"))?
                    .clone(),
            ),
            "--idle-timeout" => {
                let secs: u64 = it
                    .next()
                    .and_then(|s| s.parse().ok())
                    .ok_or_else(|| format!("--idle-timeout needs whole seconds; usage: {USAGE}"))?;
                config.idle_timeout = (secs > 0).then(|| Duration::from_secs(secs));
            }
            "-h" | "--help" => {
                println!("usage: {USAGE}\n  --idle-timeout 0 never disconnects idle clients (default 600)");
                return Ok(ExitCode::SUCCESS);
            }
            other => return Err(format!("serve: unknown argument '{other}'; usage: {USAGE}")),
        }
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
