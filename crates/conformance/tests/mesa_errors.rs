//! Every conformance program of tests/conformance, run on softgl, prints what Mesa printed
//! (tests/conformance/<name>.mesa.txt), except where the GL 1.5 spec asks for another value
//! (tests/conformance/exceptions.txt). Mismatches listed in softgl-known.txt are reported only.

use conformance::{compare_lines, program_names, run_on_softgl, Expectations, Paths};

#[test]
fn softgl_raises_the_errors_mesa_and_the_spec_raise() {
    let paths = Paths::here();
    let read = |f: &str| std::fs::read_to_string(paths.dir().join(f)).unwrap_or_default();
    let exp = Expectations::parse(&read("exceptions.txt"), &read("softgl-known.txt"));
    let names = program_names(&paths);
    assert!(names.len() >= 9, "conformance programs missing: {names:?}");
    let (mut checks, mut failures, mut known) = (0, Vec::new(), Vec::new());
    for name in &names {
        let mesa = std::fs::read_to_string(paths.mesa_output(name))
            .unwrap_or_else(|e| panic!("{name}.mesa.txt ({e}): run scripts/gen-conformance.sh"));
        let softgl = match run_on_softgl(&paths, name) {
            Ok(s) => s,
            Err(e) => {
                failures.push(format!("{name}: {e}"));
                continue;
            }
        };
        checks += mesa.lines().count();
        for m in compare_lines(&mesa, &softgl, &exp) {
            let line = format!(
                "{name}: {} expected {} got {}",
                m.check, m.expected, m.actual
            );
            if m.known {
                known.push(line);
            } else {
                failures.push(line);
            }
        }
    }
    for k in &known {
        eprintln!("known softgl mismatch: {k}");
    }
    for name in exp.known.keys() {
        if !known.iter().any(|k| k.contains(&format!(" {name} "))) {
            eprintln!("{name} now passes: remove it from tests/conformance/softgl-known.txt");
        }
    }
    eprintln!(
        "{checks} checks in {} programs, {} known mismatches",
        names.len(),
        known.len()
    );
    assert!(
        failures.is_empty(),
        "{} mismatches:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
