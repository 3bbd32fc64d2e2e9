//! `x11-ref NAME OUT.png`: runs the X11 test program `tests/x11/NAME.c` on Mesa (llvmpipe)
//! under a private Xvfb and writes its image as PNG: how `scripts/gen-x11-refs.sh` makes the
//! references `tests/refs/x11/NAME.png`, through the same code the tests use.
use imagetest::harness::{Repo, Target};
use std::path::Path;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [name, out] = args.as_slice() else {
        eprintln!("usage: x11-ref NAME OUT.png");
        return ExitCode::from(2);
    };
    let result = imagetest::x11::render(&Repo::here(), name, Target::Mesa)
        .and_then(|img| img.write_png(Path::new(out)));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("x11-ref: {name}: {e}");
            ExitCode::FAILURE
        }
    }
}
