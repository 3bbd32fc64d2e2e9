//! Output of `tools/gen_capi.py` (from gl.xml), checked in so that building needs no Python.

pub mod aliases;
pub mod entry_points;
#[cfg(test)]
pub mod fuzz_calls;
pub mod proc_table;
mod signatures;
