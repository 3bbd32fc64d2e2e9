//! A whole server session on arbitrary bytes (`wire::server::session_over_bytes`): the hello,
//! then messages run on real contexts (small framebuffers, so that a unit stays quick). It
//! must end (Ok or Err), never panic, hang or run out of memory.
#![no_main]

use libfuzzer_sys::fuzz_target;
use wire::server::{session_over_bytes, ClientLimits, ServerConfig};

fuzz_target!(|data: &[u8]| {
    let config = ServerConfig {
        limits: ClientLimits {
            max_contexts: 4,
            max_framebuffer_bytes: 64 << 10,
        },
        ..ServerConfig::default()
    };
    let _ = session_over_bytes(data, &config);
});
