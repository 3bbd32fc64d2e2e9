//! Helpers shared by the integration tests.

pub mod proxy;
pub mod server;
