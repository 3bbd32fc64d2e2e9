//! softgl's error conformance (spec 2.5 and the Errors section of every GL 1.0-1.5 man page).
//!
//! Each program `tests/conformance/<name>.c` sets up one error condition after another, calls
//! the command and prints `<check-name> <glGetError() as hex>` (plus readbacks of the state the
//! failing command must not have changed). Its output on Mesa is stored as
//! `tests/conformance/<name>.mesa.txt` by `scripts/gen-conformance.sh`; on softgl it must be the
//! same, line by line, except for:
//! - [`Expectations::exceptions`] (`tests/conformance/exceptions.txt`): where Mesa contradicts
//!   the GL 1.5 spec, the spec's value;
//! - [`Expectations::known`] (`tests/conformance/softgl-known.txt`): softgl mismatches not fixed
//!   yet, reported but not failing.
//!
//! The programs are built with `cc` against softgl's `build/lib` (made by
//! `scripts/build-lib.sh` through [`imagetest::harness::Repo::ensure_softgl_lib`], rebuilt when
//! older than the sources) and run with `LD_LIBRARY_PATH=build/lib`.

mod compare;
mod program;

pub use compare::{compare_lines, Expectations, Mismatch};
pub use program::{ensure_fresh_lib, program_names, run_on_softgl, Paths};
