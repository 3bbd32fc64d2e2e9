//! The `softgl` command (owner: cli).
fn main() {}
