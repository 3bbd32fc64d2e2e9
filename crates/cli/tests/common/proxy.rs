//! A TCP proxy on loopback that adds latency: every chunk of bytes is delivered `delay` after
//! it arrived, in each direction (so a round trip costs `2 * delay` more), without limiting
//! throughput. For `remote_latency.rs`: it shows what a frame costs in round trips.

// Each test crate uses a part of `common`.
#![allow(dead_code)]

use std::io::{Read, Write};
use std::net::TcpListener;
use std::os::unix::net::UnixStream;
use std::sync::mpsc;
use std::thread;
use std::time::{Duration, Instant};

/// Listens on 127.0.0.1 and forwards each connection to the Unix socket `target`. Returns
/// the proxy's address (`tcp:127.0.0.1:PORT`). The threads end with their connections.
pub fn start(target: &str, delay: Duration) -> String {
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = format!("tcp:{}", listener.local_addr().unwrap());
    let path = target.strip_prefix("unix:").unwrap().to_string();
    thread::spawn(move || {
        for client in listener.incoming() {
            let Ok(client) = client else { return };
            client.set_nodelay(true).ok();
            let Ok(server) = UnixStream::connect(&path) else {
                return;
            };
            let (c2, s2) = (client.try_clone().unwrap(), server.try_clone().unwrap());
            pipe(Box::new(client), Box::new(server), delay);
            pipe(Box::new(s2), Box::new(c2), delay);
        }
    });
    addr
}

type Reader = Box<dyn Read + Send>;
type Writer = Box<dyn Write + Send>;

/// Bytes from `from` reach `to` `delay` after they were read.
fn pipe(mut from: Reader, mut to: Writer, delay: Duration) {
    let (tx, rx) = mpsc::channel::<(Instant, Vec<u8>)>();
    thread::spawn(move || {
        let mut buf = vec![0u8; 1 << 16];
        loop {
            match from.read(&mut buf) {
                Ok(0) | Err(_) => return,
                Ok(n) => {
                    if tx
                        .send((Instant::now() + delay, buf[..n].to_vec()))
                        .is_err()
                    {
                        return;
                    }
                }
            }
        }
    });
    thread::spawn(move || {
        for (due, bytes) in rx {
            let now = Instant::now();
            if due > now {
                thread::sleep(due - now);
            }
            if to.write_all(&bytes).is_err() {
                return;
            }
        }
    });
}
