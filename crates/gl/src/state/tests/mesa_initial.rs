//! Every initial value softgl's glGet answers, compared with what Mesa (OSMesa, llvmpipe)
//! reports for the same drawable (section "== initial" of `mesa_state.txt`, written by
//! `mesa_state.c`).
//! Implementation-dependent values where softgl chose differently are listed in `DIFFERENT`.

use super::*;

/// pnames whose values are implementation-dependent (tables 6.28-6.31) and differ by choice.
pub(super) const DIFFERENT: &[&str] = &[
    "GL_MAX_TEXTURE_SIZE",
    "GL_MAX_3D_TEXTURE_SIZE",
    "GL_MAX_CUBE_MAP_TEXTURE_SIZE",
    "GL_MAX_TEXTURE_UNITS",
    "GL_MAX_CLIP_PLANES",
    "GL_NUM_COMPRESSED_TEXTURE_FORMATS",
    "GL_COMPRESSED_TEXTURE_FORMATS",
];

/// The lines of section `name` of `mesa_state.txt`.
pub(super) fn mesa_section(name: &str) -> Vec<&'static str> {
    let text = include_str!("mesa_state.txt");
    let head = format!("== {name}\n");
    let start = text.find(&head).map_or(text.len(), |i| i + head.len());
    let rest = &text[start..];
    let end = rest.find("\n== ").map_or(rest.len(), |i| i + 1);
    rest[..end].lines().collect()
}

/// softgl's answer to the query a Mesa dump line records, in the same format: `GL_X v..`
/// (glGetDoublev), `int GL_X v..` (glGetIntegerv) or `bool GL_X v..` (glGetBooleanv).
pub(super) fn query_line(c: &mut Context, mesa_line: &str) -> String {
    let mut words = mesa_line.split_whitespace();
    let first = words.next().unwrap_or("");
    let (kind, name) = match first {
        "int" | "bool" => (first, words.next().unwrap_or("")),
        _ => ("", first),
    };
    let pname = enum_value(name).unwrap_or_else(|| panic!("{name} not in enums.rs"));
    let mut out = match kind {
        "" => name.to_string(),
        k => format!("{k} {name}"),
    };
    let values: Vec<f64> = match kind {
        "int" => ints(c, pname).into_iter().map(f64::from).collect(),
        "bool" => bools(c, pname)
            .into_iter()
            .map(|b| b as i32 as f64)
            .collect(),
        _ => doubles(c, pname),
    };
    for v in values {
        out.push_str(&format!(" {v}"));
    }
    out
}

/// Mesa's glGetIntegerv scales matrix elements like colours (and overflows beyond 1); spec
/// 6.1.2 rounds them, as softgl does. Such lines are not compared.
pub(super) fn int_matrix_line(line: &str) -> bool {
    line.starts_with("int ") && line_pname(line).ends_with("_MATRIX")
}

/// The pname a dump line is about (`GL_X` of `GL_X ..` and of `int GL_X ..`).
pub(super) fn line_pname(line: &str) -> &str {
    let mut words = line.split_whitespace();
    match words.next() {
        Some("int" | "bool") => words.next().unwrap_or(""),
        w => w.unwrap_or(""),
    }
}

pub(super) fn enum_value(name: &str) -> Option<u32> {
    let src = include_str!("../../enums.rs");
    let key = format!("pub const {name}: u32 = ");
    let start = src.find(&key)? + key.len();
    let rest = &src[start..];
    let lit = &rest[..rest.find(';')?];
    match lit.strip_prefix("0x") {
        Some(h) => u32::from_str_radix(h, 16).ok(),
        None => lit.parse().ok(),
    }
}

#[test]
fn initial_values_match_mesa() {
    let mut c = single_buffered_ctx();
    let mut bad = Vec::new();
    let lines = mesa_section("initial");
    assert!(lines.len() > 900);
    for line in lines {
        if DIFFERENT.contains(&line_pname(line)) || int_matrix_line(line) {
            continue;
        }
        let ours = query_line(&mut c, line);
        if !same_values(&ours, line) {
            bad.push(format!("softgl: {ours}\n  Mesa: {line}"));
        }
    }
    no_error(&mut c);
    assert!(
        bad.is_empty(),
        "{} differences:\n{}",
        bad.len(),
        bad.join("\n")
    );
}
