//! Comparing a program's softgl output with Mesa's, line by line, through the exceptions.

use std::collections::BTreeMap;

/// What softgl's output must be, besides Mesa's.
#[derive(Clone, Debug, Default)]
pub struct Expectations {
    /// Check name -> the value the GL 1.5 spec asks for where Mesa gives another.
    pub exceptions: BTreeMap<String, String>,
    /// Check names softgl is known to get wrong (reported, not failing).
    pub known: BTreeMap<String, String>,
}

/// Parses `name value... # comment` lines (blank lines and `#` comments skipped).
fn parse_table(text: &str) -> BTreeMap<String, String> {
    text.lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty())
        .map(|l| match l.split_once(char::is_whitespace) {
            Some((name, value)) => (name.to_string(), value.trim().to_string()),
            None => (l.to_string(), String::new()),
        })
        .collect()
}

impl Expectations {
    pub fn parse(exceptions: &str, known: &str) -> Expectations {
        Expectations {
            exceptions: parse_table(exceptions),
            known: parse_table(known),
        }
    }
}

/// One line where softgl differs from what is expected.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mismatch {
    pub check: String,
    pub expected: String,
    pub actual: String,
    /// Listed in softgl-known.txt.
    pub known: bool,
}

fn split(line: &str) -> (&str, &str) {
    line.split_once(' ').unwrap_or((line, ""))
}

/// Compares softgl's output with Mesa's line by line. Lines are matched by position; a check
/// name that differs means the programs diverged (a crash or a missing line), which is reported
/// once and ends the comparison.
pub fn compare_lines(mesa: &str, softgl: &str, exp: &Expectations) -> Vec<Mismatch> {
    let mut out = Vec::new();
    let mut s_lines = softgl.lines();
    for m in mesa.lines() {
        let (name, mesa_value) = split(m);
        let expected = exp
            .exceptions
            .get(name)
            .map(String::as_str)
            .unwrap_or(mesa_value);
        let known = exp.known.contains_key(name);
        let Some(s) = s_lines.next() else {
            out.push(Mismatch {
                check: name.to_string(),
                expected: expected.to_string(),
                actual: "<missing: the program stopped>".to_string(),
                known: false,
            });
            return out;
        };
        let (s_name, s_value) = split(s);
        if s_name != name {
            out.push(Mismatch {
                check: name.to_string(),
                expected: expected.to_string(),
                actual: format!("<line {s:?}: outputs diverged>"),
                known: false,
            });
            return out;
        }
        if s_value != expected {
            out.push(Mismatch {
                check: name.to_string(),
                expected: expected.to_string(),
                actual: s_value.to_string(),
                known,
            });
        }
    }
    if let Some(extra) = s_lines.next() {
        out.push(Mismatch {
            check: split(extra).0.to_string(),
            expected: "<no such line on Mesa>".to_string(),
            actual: extra.to_string(),
            known: false,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exceptions_replace_mesa_values_and_known_failures_are_marked() {
        let exp = Expectations::parse(
            "# why\na.x 0x0500   # Mesa accepts it\n",
            "b.y 0x0000 # not fixed\n",
        );
        let mesa = "a.x 0x0000\nb.y 0x0501\nc.z 4\n";
        let softgl = "a.x 0x0500\nb.y 0x0000\nc.z 5\n";
        let m = compare_lines(mesa, softgl, &exp);
        assert_eq!(m.len(), 2);
        assert_eq!((m[0].check.as_str(), m[0].known), ("b.y", true));
        assert_eq!(m[1].check, "c.z");
        assert_eq!((m[1].expected.as_str(), m[1].actual.as_str()), ("4", "5"));
        assert!(!m[1].known);
    }

    #[test]
    fn a_short_or_diverging_output_is_one_mismatch() {
        let exp = Expectations::default();
        let m = compare_lines("a 1\nb 2\nc 3\n", "a 1\n", &exp);
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].check, "b");
        let m = compare_lines("a 1\nb 2\n", "a 1\nx 2\n", &exp);
        assert_eq!(m.len(), 1);
        assert!(m[0].actual.contains("diverged"));
        let m = compare_lines("a 1\n", "a 1\nb 2\n", &exp);
        assert_eq!(m[0].check, "b");
    }
}
