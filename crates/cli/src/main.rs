//! The `softgl` command: `softgl demo` renders the classic OpenGL topics through the safe
//! offscreen API into PNG files; `softgl run PROG` runs an unmodified GL program on softgl's
//! drop-in libraries; `softgl serve` is the render server of the wire protocol; `softgl replay`
//! re-renders a trace recorded with `SOFTGL_TRACE`.
mod demo;
mod png_out;
mod replay;
mod run;
mod serve;

use std::process::ExitCode;

/// mimalloc, not the system allocator, for the render server: glibc keeps what a client's
/// thread freed in that thread's arena, so a disconnected client's framebuffers, textures and
/// lists stayed resident (about 40 MB of a 50 MB client, measured); mimalloc returns freed
/// pages within milliseconds (`cli/tests/remote_faults.rs`).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

const HELP: &str = "\
softgl: a memory-safe OpenGL 1.5 implementation

usage:
  softgl demo [DIR] [--size N]   render the demo scenes into DIR (default demo-out/) as PNG
  softgl run [-v] PROG [ARGS...] run PROG with LD_LIBRARY_PATH set to softgl's build/lib
                                 (next to the softgl binary, or $SOFTGL_LIB); -v says what
                                 it does
  softgl serve --listen ADDR ... serve GL clients on ADDR (repeatable): unix:PATH, or
                                 tcp:HOST:PORT on a loopback HOST; [--idle-timeout SECS]
                                 (default 600, 0 = never); SIGTERM/SIGINT stop it
  softgl replay FILE [--png DIR] [--stats]
                                 re-render a trace (SOFTGL_TRACE=FILE); --png writes every
                                 frame as DIR/frame-NNNNN.png, --stats prints per frame the
                                 commands, bytes and draw calls, then a total line
  softgl --help                  this text

The libraries in build/lib (libGL.so.1, libGLX.so.0, libOpenGL.so.0, libOSMesa.so.8) are made by
scripts/build-lib.sh.";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        None | Some("--help" | "-h" | "help") => {
            println!("{HELP}");
            Ok(ExitCode::SUCCESS)
        }
        Some("demo") => demo::main(&args[1..]),
        Some("run") => run::main(&args[1..]),
        Some("serve") => serve::main(&args[1..]),
        Some("replay") => replay::main(&args[1..]),
        Some(other) => Err(format!("unknown command '{other}'; try softgl --help")),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("softgl: {e}");
            ExitCode::from(2)
        }
    }
}
