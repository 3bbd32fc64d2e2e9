//! Every decoder of the wire protocol on arbitrary bytes: the hellos, a framed client and
//! server message, a payload as a ClientMessage, and a frame applied to an image. Each must
//! return (Ok or Err), never panic, hang or allocate beyond its input's bounds.
#![no_main]

use std::io::Cursor;

use libfuzzer_sys::fuzz_target;
use wire::framing::{decode, read_client_message, read_server_message};
use wire::handshake::{read_client_hello, read_server_hello};
use wire::{ClientMessage, Image, ServerMessage};

fuzz_target!(|data: &[u8]| {
    let _ = read_client_hello(&mut Cursor::new(data));
    let _ = read_server_hello(&mut Cursor::new(data));
    let _ = read_client_message(&mut Cursor::new(data));
    let _ = read_server_message(&mut Cursor::new(data));
    let _ = decode::<ClientMessage>(data);
    let _ = decode::<ServerMessage>(data);
    let mut img = Image::default();
    let mut changed = Vec::new();
    let _ = wire::frame_codec::apply_frame(data, &mut img, &mut changed);
});
