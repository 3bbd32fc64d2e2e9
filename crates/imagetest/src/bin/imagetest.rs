//! `imagetest`: small image tools used by the scripts.
//!
//! - `imagetest topng IN.pam OUT.png`: converts a scene's output (scripts/gen-refs.sh).
//! - `imagetest compare EXPECTED ACTUAL [CHANNEL [FRACTION]] [--diff OUT.png]`: compares two
//!   images (.pam or .png) with a tolerance (default 2 levels, 0.005), exit status 1 if they
//!   differ by more, and optionally writes the expected | diff | actual picture.
use imagetest::compare::{compare, diff_image};
use imagetest::{Image, Tolerance};
use std::path::Path;
use std::process::ExitCode;

const USAGE: &str = "usage: imagetest topng IN.pam OUT.png\n       imagetest compare EXPECTED ACTUAL [CHANNEL [FRACTION]] [--diff OUT.png]";

fn run(args: &[String]) -> Result<bool, String> {
    match args {
        [cmd, input, output] if cmd == "topng" => {
            Image::read(Path::new(input))?.write_png(Path::new(output))?;
            Ok(true)
        }
        [cmd, rest @ ..] if cmd == "compare" => {
            let mut positional = Vec::new();
            let mut diff = None;
            let mut it = rest.iter();
            while let Some(a) = it.next() {
                if a == "--diff" {
                    diff = Some(it.next().ok_or("--diff needs a file")?);
                } else {
                    positional.push(a);
                }
            }
            let (exp, act) = match positional.as_slice() {
                [e, a, ..] => (Image::read(Path::new(e))?, Image::read(Path::new(a))?),
                _ => return Err(USAGE.into()),
            };
            let mut tol = Tolerance::DEFAULT;
            if let Some(c) = positional.get(2) {
                tol.channel = c.parse().map_err(|_| format!("bad CHANNEL {c}"))?;
            }
            if let Some(f) = positional.get(3) {
                tol.max_fraction = f.parse().map_err(|_| format!("bad FRACTION {f}"))?;
            }
            let c = compare(&exp, &act, tol.channel);
            println!("{}", c.summary(&exp, &act));
            if let Some(path) = diff {
                diff_image(&exp, &act, tol.channel).write_png(Path::new(path))?;
            }
            Ok(c.passes(tol))
        }
        _ => Err(USAGE.into()),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("imagetest: {e}");
            ExitCode::from(2)
        }
    }
}
