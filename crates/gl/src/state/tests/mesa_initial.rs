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

fn mesa_values() -> Vec<(&'static str, Vec<f64>)> {
    mesa_section("initial")
        .into_iter()
        .map(|l| {
            let mut it = l.split_whitespace();
            let name = it.next().unwrap_or("");
            (
                name,
                it.map(|v| v.parse::<f64>().unwrap_or(f64::NAN)).collect(),
            )
        })
        .collect()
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
    let values = mesa_values();
    assert!(values.len() > 250);
    for (name, want) in values {
        if DIFFERENT.contains(&name) {
            continue;
        }
        let pname = enum_value(name).unwrap_or_else(|| panic!("{name} not in enums.rs"));
        let got = doubles(&mut c, pname);
        let same = got.len() == want.len()
            && got
                .iter()
                .zip(&want)
                .all(|(a, b)| (a - b).abs() <= 1e-6 * b.abs().max(1.0));
        if !same {
            bad.push(format!("{name}: softgl {got:?}, Mesa {want:?}"));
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
