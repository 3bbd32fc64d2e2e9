//! TLS and authentication of the render server (issue #16), in process, on loopback only:
//! a self-signed certificate for localhost and 127.0.0.1 (rcgen); a client trusting it with
//! the token renders; one trusting another certificate, one without the token, one speaking
//! in the clear to the TLS listener, and a TLS client of a plain listener are refused, each
//! with its reason, while the good client goes on being served.

use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use gl::enums::*;
use gl::Command;
use wire::handshake::{status, ClientHello};
use wire::server::{Server, ServerConfig};
use wire::{Connection, ContextConfig, FrameBuffer, WireError};

const TOKEN: &[u8] = b"tls-test-token";
const LIMIT: Duration = Duration::from_secs(30);

/// Writes a self-signed certificate and its key for localhost / 127.0.0.1 into `dir`.
fn certificate(dir: &Path, name: &str) -> (std::path::PathBuf, std::path::PathBuf) {
    let ck =
        rcgen::generate_simple_self_signed(vec!["localhost".into(), "127.0.0.1".into()]).unwrap();
    let cert = dir.join(format!("{name}.pem"));
    let key = dir.join(format!("{name}.key"));
    std::fs::write(&cert, ck.cert.pem()).unwrap();
    std::fs::write(&key, ck.key_pair.serialize_pem()).unwrap();
    (cert, key)
}

fn hello() -> ClientHello {
    ClientHello::new(0).with_token(TOKEN)
}

/// Draws a blue clear on context 1 and checks the frame.
fn renders(c: &mut Connection) {
    c.set_timeout(Some(LIMIT)).unwrap();
    c.create_context(1, 8, 8, ContextConfig::default(), None)
        .unwrap();
    c.batch(
        1,
        vec![
            Command::ClearColor {
                c: [0.0, 0.0, 1.0, 1.0],
            },
            Command::Clear {
                mask: GL_COLOR_BUFFER_BIT,
            },
        ],
    )
    .unwrap();
    let f = c.read_frame(1, FrameBuffer::Front).unwrap();
    assert_eq!(f.image.pixel(3, 3), [0, 0, 255, 255]);
}

fn refused(r: wire::Result<Connection>) -> WireError {
    match r {
        Ok(_) => panic!("the connection was accepted"),
        Err(e) => e,
    }
}

#[test]
fn tls_clients_are_verified_and_authenticated() {
    let dir = tempfile::tempdir().unwrap();
    let (cert, key) = certificate(dir.path(), "server");
    let (other, _) = certificate(dir.path(), "other");
    let server = Server::bind(
        &["tcp:127.0.0.1:0"],
        ServerConfig {
            token: Some(TOKEN.to_vec()),
            tls: Some(wire::tls::server_config(&cert, &key).unwrap()),
            ..ServerConfig::default()
        },
    )
    .unwrap();
    let addr = server.addresses()[0].clone();
    let host = addr.replace("tcp:127.0.0.1:", "tcp:localhost:");
    let stop = server.stop_handle();
    let thread = std::thread::spawn(move || server.run());

    let trusting = wire::tls::client_config_trusting(&cert).unwrap();
    // By address and by name: the certificate names both.
    let mut good = Connection::connect_tls(&addr, &hello(), trusting.clone()).unwrap();
    renders(&mut good);
    renders(&mut Connection::connect_tls(&host, &hello(), trusting.clone()).unwrap());

    // A client trusting another certificate fails in the TLS handshake.
    let e = refused(Connection::connect_tls(
        &addr,
        &hello(),
        wire::tls::client_config_trusting(&other).unwrap(),
    ));
    assert!(e.to_string().contains("TLS"), "{e}");
    // The right server without the token, or with another one.
    let e = refused(Connection::connect_tls(
        &addr,
        &ClientHello::new(0),
        trusting.clone(),
    ));
    assert!(
        matches!(e, WireError::Refused(status::AUTH_REFUSED, ref r) if r.contains("SOFTGL_TOKEN")),
        "{e}"
    );
    let wrong = ClientHello::new(0).with_token(b"tls-test-tokeN");
    let e = refused(Connection::connect_tls(&addr, &wrong, trusting.clone()));
    assert!(
        matches!(e, WireError::Refused(status::AUTH_REFUSED, ref r) if r == "wrong token"),
        "{e}"
    );
    // In the clear to the TLS listener: a clear refusal saying what to set.
    let e = refused(Connection::connect_with(&addr, &hello()));
    assert!(
        matches!(e, WireError::Refused(status::TLS_REQUIRED, ref r) if r.contains("SOFTGL_TLS_CA")),
        "{e}"
    );

    // The good client was not disturbed.
    good.batch(
        1,
        vec![
            Command::ClearColor {
                c: [1.0, 0.0, 0.0, 1.0],
            },
            Command::Clear {
                mask: GL_COLOR_BUFFER_BIT,
            },
        ],
    )
    .unwrap();
    assert_eq!(
        good.read_frame(1, FrameBuffer::Front)
            .unwrap()
            .image
            .pixel(0, 0),
        [255, 0, 0, 255]
    );
    good.goodbye().unwrap();
    stop.stop();
    thread.join().unwrap();
}

#[test]
fn a_tls_client_of_a_plain_listener_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (cert, _) = certificate(dir.path(), "server");
    let server = Server::bind(
        &["tcp:127.0.0.1:0"],
        ServerConfig {
            token: Some(TOKEN.to_vec()),
            insecure: true,
            ..ServerConfig::default()
        },
    )
    .unwrap();
    let addr = server.addresses()[0].clone();
    let stop = server.stop_handle();
    let thread = std::thread::spawn(move || server.run());
    let trusting: Arc<_> = wire::tls::client_config_trusting(&cert).unwrap();
    assert!(Connection::connect_tls(&addr, &hello(), trusting).is_err());
    renders(&mut Connection::connect_with(&addr, &hello()).unwrap());
    stop.stop();
    thread.join().unwrap();
}
