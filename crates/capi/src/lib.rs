//! The C ABI of softgl (owner: capi).
