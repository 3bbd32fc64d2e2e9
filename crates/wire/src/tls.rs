//! TLS for TCP (issue #16, `docs/SECURITY.md`): rustls, TLS 1.2 and 1.3 with the ring
//! provider. The server's certificate chain and key come from PEM files (`softgl serve
//! --tls-cert FILE --tls-key FILE`); a client verifies the server against the certificates of
//! `SOFTGL_TLS_CA=FILE` (the server's own certificate or its CA), else the system's trusted
//! roots, for the host name or address of `SOFTGL_SERVER`.
//!
//! Which connections are TLS: on the server, every TCP listener when a certificate is given
//! (plain TCP needs `--insecure`, and only on loopback). A client speaks TLS to a TCP address
//! unless the address is on this machine (loopback) and neither `SOFTGL_TLS_CA` nor
//! `SOFTGL_TLS=1` is set: then in the clear, for a loopback server started with
//! `--insecure`. A TLS listener answers a client that spoke in the clear with a clear hello
//! of status `TLS_REQUIRED`, so the client can say what to set.

use std::io;
use std::net::{SocketAddr, TcpStream};
use std::path::Path;
use std::sync::Arc;

use rustls::pki_types::pem::PemObject;
use rustls::pki_types::{CertificateDer, PrivateKeyDer, ServerName};
use rustls::{ClientConfig, ClientConnection, RootCertStore, ServerConfig, StreamOwned};

use crate::error::{Result, WireError};

/// A client's TLS stream.
pub type ClientStream = StreamOwned<ClientConnection, TcpStream>;
/// A server's TLS stream.
pub type ServerStream = StreamOwned<rustls::ServerConnection, TcpStream>;

/// The first byte of a TLS record carrying a handshake (a ClientHello).
pub const TLS_HANDSHAKE: u8 = 0x16;

/// The cryptography: ring's (TLS 1.2 and 1.3 cipher suites, rustls' safe defaults). rustls
/// marks it deprecated for lacking post-quantum key exchange, which only its aws-lc-rs
/// provider has; that one needs cmake and a C build of AWS-LC in every build of the C
/// libraries, so ring stays until the key exchange is worth that (docs/SECURITY.md).
#[allow(deprecated)]
fn provider() -> Arc<rustls::crypto::CryptoProvider> {
    Arc::new(rustls::crypto::ring::default_provider())
}

fn bad(what: &str, path: &Path, e: impl std::fmt::Display) -> WireError {
    WireError::Protocol(format!("{what} {}: {e}", path.display()))
}

/// The server's TLS configuration from a PEM certificate chain and a PEM private key.
pub fn server_config(cert: &Path, key: &Path) -> Result<Arc<ServerConfig>> {
    let chain = CertificateDer::pem_file_iter(cert)
        .map_err(|e| bad("cannot read the certificate", cert, e))?
        .collect::<std::result::Result<Vec<_>, _>>()
        .map_err(|e| bad("cannot read the certificate", cert, e))?;
    if chain.is_empty() {
        return Err(bad("no certificate in", cert, "no PEM CERTIFICATE block"));
    }
    let key = PrivateKeyDer::from_pem_file(key).map_err(|e| bad("cannot read the key", key, e))?;
    let config = ServerConfig::builder_with_provider(provider())
        .with_safe_default_protocol_versions()
        .map_err(|e| WireError::Protocol(format!("TLS: {e}")))?
        .with_no_client_auth()
        .with_single_cert(chain, key)
        .map_err(|e| WireError::Protocol(format!("the certificate and key do not fit: {e}")))?;
    Ok(Arc::new(config))
}

/// A client configuration trusting the certificates of the PEM file `ca` (a CA, or the
/// server's own self-signed certificate).
pub fn client_config_trusting(ca: &Path) -> Result<Arc<ClientConfig>> {
    let mut roots = RootCertStore::empty();
    let certs = CertificateDer::pem_file_iter(ca).map_err(|e| bad("cannot read", ca, e))?;
    for c in certs {
        let c = c.map_err(|e| bad("cannot read", ca, e))?;
        roots.add(c).map_err(|e| bad("a certificate of", ca, e))?;
    }
    if roots.is_empty() {
        return Err(bad("no certificate in", ca, "empty"));
    }
    with_roots(roots)
}

fn with_roots(roots: RootCertStore) -> Result<Arc<ClientConfig>> {
    Ok(Arc::new(
        ClientConfig::builder_with_provider(provider())
            .with_safe_default_protocol_versions()
            .map_err(|e| WireError::Protocol(format!("TLS: {e}")))?
            .with_root_certificates(roots)
            .with_no_client_auth(),
    ))
}

/// The client's TLS configuration: the roots of `SOFTGL_TLS_CA` or the system's.
pub fn client_config() -> Result<Arc<ClientConfig>> {
    let mut roots = RootCertStore::empty();
    match std::env::var_os("SOFTGL_TLS_CA").filter(|p| !p.is_empty()) {
        Some(p) => {
            return client_config_trusting(Path::new(&p))
                .map_err(|e| WireError::Protocol(format!("SOFTGL_TLS_CA: {e}")));
        }
        None => {
            let found = rustls_native_certs::load_native_certs();
            roots.add_parsable_certificates(found.certs);
            if roots.is_empty() {
                return Err(WireError::Protocol(
                    "no trusted root certificates on this system; set SOFTGL_TLS_CA=FILE".into(),
                ));
            }
        }
    }
    with_roots(roots)
}

/// Whether a client speaks TLS to `addrs` (see the module doc).
pub fn client_wants_tls(addrs: &[SocketAddr]) -> bool {
    let set = |v: &str| std::env::var_os(v).is_some_and(|x| !x.is_empty() && x != "0");
    set("SOFTGL_TLS_CA") || set("SOFTGL_TLS") || addrs.iter().any(|a| !a.ip().is_loopback())
}

/// Runs the client's TLS handshake on `tcp` for server `host` (a name or an address), with
/// `config` (None: `client_config`, from the environment).
pub fn connect(
    tcp: TcpStream,
    host: &str,
    config: Option<Arc<ClientConfig>>,
) -> Result<ClientStream> {
    let name = ServerName::try_from(host.to_string())
        .map_err(|e| WireError::Protocol(format!("'{host}' is not a TLS server name: {e}")))?;
    let config = match config {
        Some(c) => c,
        None => client_config()?,
    };
    let conn = ClientConnection::new(config, name)
        .map_err(|e| WireError::Protocol(format!("TLS: {e}")))?;
    let mut s = StreamOwned::new(conn, tcp);
    complete(&mut s.conn, &mut s.sock)?;
    Ok(s)
}

/// Runs the server's TLS handshake on `tcp`.
pub fn accept(tcp: TcpStream, config: &Arc<ServerConfig>) -> Result<ServerStream> {
    let conn = rustls::ServerConnection::new(config.clone())
        .map_err(|e| WireError::Protocol(format!("TLS: {e}")))?;
    let mut s = StreamOwned::new(conn, tcp);
    complete(&mut s.conn, &mut s.sock)?;
    Ok(s)
}

/// Drives a handshake to its end (bounded by the socket's timeouts), so that a failed one is
/// an error here, with rustls' reason, rather than at the first message.
fn complete<D>(conn: &mut rustls::ConnectionCommon<D>, sock: &mut TcpStream) -> Result<()> {
    while conn.is_handshaking() {
        match conn.complete_io(sock) {
            Ok((0, 0)) if conn.is_handshaking() => {
                return Err(WireError::Io(io::Error::new(
                    io::ErrorKind::UnexpectedEof,
                    "the peer closed the connection during the TLS handshake",
                )))
            }
            Ok(_) => {}
            Err(e) => return Err(WireError::Protocol(format!("TLS handshake: {e}"))),
        }
    }
    Ok(())
}
