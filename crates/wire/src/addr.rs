//! Addresses as the command line and `SOFTGL_SERVER` write them: `unix:PATH` or
//! `tcp:HOST:PORT` (HOST a name, an IPv4 address or a bracketed IPv6 address), and the stream
//! either gives.

use std::io::{self, Read, Write};
use std::net::{SocketAddr, TcpStream, ToSocketAddrs};
use std::os::unix::net::UnixStream;
use std::path::PathBuf;
use std::time::Duration;

use crate::error::{Result, WireError};

/// A parsed address.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Address {
    Unix(PathBuf),
    /// Host (without brackets) and port.
    Tcp(String, u16),
}

impl Address {
    pub fn parse(s: &str) -> Result<Address> {
        let bad = |why: &str| WireError::Protocol(format!("address '{s}': {why}"));
        if let Some(path) = s.strip_prefix("unix:") {
            if path.is_empty() {
                return Err(bad("empty socket path"));
            }
            return Ok(Address::Unix(PathBuf::from(path)));
        }
        if let Some(rest) = s.strip_prefix("tcp:") {
            let (host, port) = rest
                .rsplit_once(':')
                .ok_or_else(|| bad("expected tcp:HOST:PORT"))?;
            let port: u16 = port.parse().map_err(|_| bad("bad port"))?;
            let host = host
                .strip_prefix('[')
                .and_then(|h| h.strip_suffix(']'))
                .unwrap_or(host);
            if host.is_empty() {
                return Err(bad("empty host"));
            }
            return Ok(Address::Tcp(host.to_string(), port));
        }
        Err(bad("expected unix:PATH or tcp:HOST:PORT"))
    }

    /// The socket addresses a TCP address resolves to.
    pub fn resolve(host: &str, port: u16) -> Result<Vec<SocketAddr>> {
        let addrs: Vec<SocketAddr> = (host, port).to_socket_addrs()?.collect();
        if addrs.is_empty() {
            return Err(WireError::Protocol(format!(
                "{host} resolves to no address"
            )));
        }
        Ok(addrs)
    }
}

/// A connected stream: a Unix socket, plain TCP, or TLS over TCP (`crate::tls`).
#[derive(Debug)]
pub enum Stream {
    Unix(UnixStream),
    Tcp(TcpStream),
    TlsClient(Box<crate::tls::ClientStream>),
    TlsServer(Box<crate::tls::ServerStream>),
}

impl Stream {
    /// Connects to `addr`; TCP is TLS as `tls::client_wants_tls` decides, configured from
    /// the environment.
    pub fn connect(addr: &Address) -> Result<Stream> {
        Self::connect_tls(addr, None)
    }

    /// [`Stream::connect`]; with `tls`, a TCP address is TLS with that configuration.
    pub fn connect_tls(
        addr: &Address,
        tls: Option<std::sync::Arc<rustls::ClientConfig>>,
    ) -> Result<Stream> {
        match addr {
            Address::Unix(p) => Ok(Stream::Unix(UnixStream::connect(p)?)),
            Address::Tcp(h, port) => {
                let addrs = Address::resolve(h, *port)?;
                let s = TcpStream::connect(&addrs[..])?;
                // Batches are written whole; small requests must not wait for Nagle.
                s.set_nodelay(true)?;
                if tls.is_some() || crate::tls::client_wants_tls(&addrs) {
                    // The handshake must not wait forever for a silent server.
                    s.set_read_timeout(Some(Duration::from_secs(30)))?;
                    let t = crate::tls::connect(s, h, tls)?;
                    return Ok(Stream::TlsClient(Box::new(t)));
                }
                Ok(Stream::Tcp(s))
            }
        }
    }

    /// The TCP socket under a TCP or TLS stream.
    fn tcp(&self) -> Option<&TcpStream> {
        match self {
            Stream::Unix(_) => None,
            Stream::Tcp(s) => Some(s),
            Stream::TlsClient(s) => Some(&s.sock),
            Stream::TlsServer(s) => Some(&s.sock),
        }
    }

    /// Whether the stream is encrypted (TLS).
    pub fn is_tls(&self) -> bool {
        matches!(self, Stream::TlsClient(_) | Stream::TlsServer(_))
    }

    /// Whether the peer is on this machine: a Unix socket, or TCP to a loopback address.
    pub fn is_local(&self) -> bool {
        match self.tcp() {
            None => true,
            Some(s) => s.peer_addr().is_ok_and(|a| a.ip().is_loopback()),
        }
    }

    /// A second handle on the socket: for a TLS stream, on its TCP socket, good for
    /// `shutdown` only (reading or writing it would bypass TLS).
    pub fn try_clone(&self) -> io::Result<Stream> {
        Ok(match self {
            Stream::Unix(s) => Stream::Unix(s.try_clone()?),
            Stream::Tcp(s) => Stream::Tcp(s.try_clone()?),
            Stream::TlsClient(s) => Stream::Tcp(s.sock.try_clone()?),
            Stream::TlsServer(s) => Stream::Tcp(s.sock.try_clone()?),
        })
    }

    pub fn set_read_timeout(&self, t: Option<Duration>) -> io::Result<()> {
        match (self, self.tcp()) {
            (Stream::Unix(s), _) => s.set_read_timeout(t),
            (_, Some(s)) => s.set_read_timeout(t),
            _ => Ok(()),
        }
    }

    pub fn set_write_timeout(&self, t: Option<Duration>) -> io::Result<()> {
        match (self, self.tcp()) {
            (Stream::Unix(s), _) => s.set_write_timeout(t),
            (_, Some(s)) => s.set_write_timeout(t),
            _ => Ok(()),
        }
    }

    /// Shuts both directions down (a thread blocked reading it wakes up with end of stream).
    pub fn shutdown(&self) -> io::Result<()> {
        match (self, self.tcp()) {
            (Stream::Unix(s), _) => s.shutdown(std::net::Shutdown::Both),
            (_, Some(s)) => s.shutdown(std::net::Shutdown::Both),
            _ => Ok(()),
        }
    }
}

impl Read for Stream {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        match self {
            Stream::Unix(s) => s.read(buf),
            Stream::Tcp(s) => s.read(buf),
            Stream::TlsClient(s) => s.read(buf),
            Stream::TlsServer(s) => s.read(buf),
        }
    }
}

impl Write for Stream {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match self {
            Stream::Unix(s) => s.write(buf),
            Stream::Tcp(s) => s.write(buf),
            Stream::TlsClient(s) => s.write(buf),
            Stream::TlsServer(s) => s.write(buf),
        }
    }

    fn flush(&mut self) -> io::Result<()> {
        match self {
            Stream::Unix(s) => s.flush(),
            Stream::Tcp(s) => s.flush(),
            Stream::TlsClient(s) => s.flush(),
            Stream::TlsServer(s) => s.flush(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn addresses_parse() {
        assert_eq!(
            Address::parse("unix:/tmp/s").unwrap(),
            Address::Unix("/tmp/s".into())
        );
        assert_eq!(
            Address::parse("tcp:127.0.0.1:7000").unwrap(),
            Address::Tcp("127.0.0.1".into(), 7000)
        );
        assert_eq!(
            Address::parse("tcp:[::1]:0").unwrap(),
            Address::Tcp("::1".into(), 0)
        );
        for bad in [
            "",
            "unix:",
            "tcp:",
            "tcp:host",
            "tcp::80",
            "tcp:h:99999",
            "udp:x:1",
        ] {
            assert!(Address::parse(bad).is_err(), "{bad}");
        }
    }
}
