//! `softgl replay FILE [--png DIR] [--stats]`: re-renders a trace (`SOFTGL_TRACE=FILE`) with
//! `wire::replay`, the server's own context logic, so the frames are the live program's.
//! `--png DIR` writes every frame as `DIR/frame-NNNNN.png` (`DIR/frame-ctxC-NNNNN.png` when
//! the trace has more than one context; NNNNN counts that context's frames from 0), rows top
//! to bottom. `--stats` prints a line per frame and a total line (what is counted:
//! `wire::replay`'s module documentation). A bad or truncated trace is an error that says
//! where and how many frames were replayed before it; those frames are written and printed.
use std::fs::File;
use std::io::{BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use wire::replay::{context_ids, Frame, Replay, Stats};

use crate::png_out::write_rgba;

pub const USAGE: &str = "softgl replay FILE [--png DIR] [--stats]";

fn open(path: &Path) -> Result<BufReader<File>, String> {
    File::open(path)
        .map(|f| BufReader::with_capacity(1 << 20, f))
        .map_err(|e| format!("replay: cannot open {}: {e}", path.display()))
}

fn counts(s: &Stats) -> String {
    format!(
        "commands {} bytes {} draws {} clears {}",
        s.commands, s.bytes, s.draw_calls, s.clears
    )
}

fn png_name(f: &Frame, many_contexts: bool) -> String {
    if many_contexts {
        format!("frame-ctx{}-{:05}.png", f.ctx, f.number)
    } else {
        format!("frame-{:05}.png", f.number)
    }
}

pub fn main(args: &[String]) -> Result<ExitCode, String> {
    let mut file = None;
    let mut png: Option<PathBuf> = None;
    let mut stats = false;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--png" => {
                png = Some(
                    it.next()
                        .ok_or_else(|| format!("--png needs a directory; usage: {USAGE}"))?
                        .into(),
                )
            }
            "--stats" => stats = true,
            "-h" | "--help" => {
                println!("usage: {USAGE}");
                return Ok(ExitCode::SUCCESS);
            }
            s if s.starts_with('-') => {
                return Err(format!("replay: unknown option '{s}'; usage: {USAGE}"))
            }
            s if file.is_none() => file = Some(PathBuf::from(s)),
            s => return Err(format!("replay: extra argument '{s}'; usage: {USAGE}")),
        }
    }
    let file = file.ok_or_else(|| format!("replay: no trace file; usage: {USAGE}"))?;
    let bad = |e: &dyn std::fmt::Display| format!("replay: {}: {e}", file.display());

    let many_contexts = png.is_some() && context_ids(open(&file)?).map_err(|e| bad(&e))?.len() > 1;
    if let Some(dir) = &png {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("replay: cannot create {}: {e}", dir.display()))?;
    }
    let mut replay = Replay::new(open(&file)?).map_err(|e| bad(&e))?;
    let mut out = BufWriter::new(std::io::stdout().lock());
    let result = loop {
        let frame = match replay.next_frame() {
            Ok(Some(f)) => f,
            Ok(None) => break Ok(()),
            Err(e) => break Err(e),
        };
        if let Some(dir) = &png {
            let img = &frame.image;
            write_rgba(
                &dir.join(png_name(&frame, many_contexts)),
                img.width,
                img.height,
                &img.top_down(),
            )?;
        }
        if stats {
            writeln!(
                out,
                "frame {} ctx {} {}",
                frame.number,
                frame.ctx,
                counts(&frame.stats)
            )
            .map_err(|e| format!("replay: stdout: {e}"))?;
        }
    };
    if let Err(e) = result {
        let _ = out.flush();
        return Err(bad(&format!(
            "{e} (at byte {}; {} frames replayed before the error)",
            replay.offset(),
            replay.frames()
        )));
    }
    if stats {
        writeln!(
            out,
            "total frames {} {}",
            replay.frames(),
            counts(&replay.totals())
        )
        .map_err(|e| format!("replay: stdout: {e}"))?;
    }
    out.flush().map_err(|e| format!("replay: stdout: {e}"))?;
    Ok(ExitCode::SUCCESS)
}
