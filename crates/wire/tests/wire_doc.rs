//! docs/WIRE.md cannot drift from the code: every variant table (index, name, shape and field
//! names) and struct table (field names in order) is compared with what the serde derives
//! declare (read by `reflect`), the Command pointer with the command table, and each hex
//! example with the encoder's bytes.

mod reflect;

use std::collections::HashMap;

use gl::types::{ArrayBlock, ArrayKind, ClientArrays, Indices, Params, PixelStoreModes, Pixels};
use gl::{Command, GlError, Reply};
use reflect::Shape;
use wire::{ClientMessage, ContextConfig, FrameBuffer, ServerMessage, Tile, TileEncoding};

fn doc() -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/WIRE.md");
    std::fs::read_to_string(path).expect("docs/WIRE.md")
}

/// The rows (cells, trimmed) of the first table after the heading `### \`name\``.
fn table(doc: &str, name: &str) -> Vec<Vec<String>> {
    let heading = format!("### `{name}`");
    let mut lines = doc.lines().skip_while(|l| l.trim() != heading);
    assert!(lines.next().is_some(), "WIRE.md has no heading {heading}");
    let rows: Vec<Vec<String>> = lines
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim()
                .trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect();
    assert!(rows.len() > 2, "table of {name} is empty");
    rows[2..].to_vec()
}

fn unquote(s: &str) -> &str {
    s.trim_matches('`')
}

/// The shape a contents cell describes: `–`, `(T)`, or `{ a: T, b: U }`.
fn shape(cell: &str) -> Shape {
    let c = unquote(cell.split("` ").next().unwrap_or(cell));
    if c == "–" {
        Shape::Unit
    } else if c.starts_with('(') {
        Shape::Newtype
    } else if let Some(inner) = c.strip_prefix('{').and_then(|c| c.strip_suffix('}')) {
        Shape::Struct(
            inner
                .split(", ")
                .map(|f| f.split(':').next().unwrap().trim().to_string())
                .collect(),
        )
    } else {
        panic!("contents cell '{cell}' is none of –, (T), {{ fields }}")
    }
}

fn check_enum<T: for<'de> serde::Deserialize<'de>>(doc: &str, name: &str) {
    let code = reflect::variants::<T>();
    let rows = table(doc, name);
    let documented: Vec<(usize, String, Shape)> = rows
        .iter()
        .map(|r| {
            (
                r[0].parse()
                    .unwrap_or_else(|_| panic!("{name}: index '{}'", r[0])),
                unquote(&r[1]).to_string(),
                shape(&r[2]),
            )
        })
        .collect();
    let code: Vec<(usize, String, Shape)> = code
        .into_iter()
        .enumerate()
        .map(|(i, (n, s))| (i, n, s))
        .collect();
    assert_eq!(
        documented, code,
        "WIRE.md's table of {name} differs from the code"
    );
}

fn check_struct<T: for<'de> serde::Deserialize<'de>>(doc: &str, name: &str) {
    let documented: Vec<String> = table(doc, name)
        .iter()
        .map(|r| unquote(&r[0]).to_string())
        .collect();
    assert_eq!(
        documented,
        reflect::fields::<T>(),
        "WIRE.md's table of {name} differs from the code"
    );
}

#[test]
fn variant_tables_match_the_code() {
    let d = doc();
    check_enum::<ClientMessage>(&d, "ClientMessage");
    check_enum::<ServerMessage>(&d, "ServerMessage");
    check_enum::<Reply>(&d, "Reply");
    check_enum::<FrameBuffer>(&d, "FrameBuffer");
    check_enum::<TileEncoding>(&d, "TileEncoding");
    check_enum::<Params>(&d, "Params");
    check_enum::<ArrayKind>(&d, "ArrayKind");
    check_enum::<Indices>(&d, "Indices");
    check_enum::<GlError>(&d, "GlError");
}

#[test]
fn struct_tables_match_the_code() {
    let d = doc();
    check_struct::<ContextConfig>(&d, "ContextConfig");
    check_struct::<Tile>(&d, "Tile");
    check_struct::<Pixels>(&d, "Pixels");
    check_struct::<PixelStoreModes>(&d, "PixelStoreModes");
    check_struct::<ClientArrays>(&d, "ClientArrays");
    check_struct::<ArrayBlock>(&d, "ArrayBlock");
}

/// Command's variant index is its table row: serde's variant list is COMMAND_NAMES, and the
/// rows WIRE.md quotes are where it says.
#[test]
fn command_indices_are_table_rows() {
    let code: Vec<String> = reflect::variants::<Command>()
        .into_iter()
        .map(|(n, _)| n)
        .collect();
    assert_eq!(code, gl::command::COMMAND_NAMES);
    assert_eq!(code[0], "Begin");
    let d = doc();
    for (name, row) in [("ClearColor", 97), ("Clear", 140), ("GetIntegerv", 127)] {
        assert_eq!(code[row], name);
        assert!(d.contains(&format!("{name} (row {row})")), "{name}");
    }
}

fn examples(doc: &str) -> HashMap<String, Vec<u8>> {
    let mut out = HashMap::new();
    let mut lines = doc.lines();
    while let Some(l) = lines.next() {
        if let Some(name) = l.strip_prefix("#### Example: ") {
            let hex: String = lines
                .by_ref()
                .skip_while(|l| *l != "```hex")
                .skip(1)
                .take_while(|l| *l != "```")
                .collect::<Vec<_>>()
                .join(" ");
            let bytes = hex
                .split_whitespace()
                .map(|b| u8::from_str_radix(b, 16).expect("hex byte"))
                .collect();
            out.insert(name.trim().to_string(), bytes);
        }
    }
    out
}

#[test]
fn examples_are_what_the_encoder_writes() {
    let ex = examples(&doc());
    let cases: Vec<(&str, Vec<u8>)> = vec![
        (
            "batch",
            wire::framing::encode(&ClientMessage::Batch {
                ctx: 1,
                commands: vec![
                    Command::ClearColor {
                        c: [1.0, 0.0, 0.0, 1.0],
                    },
                    Command::Clear { mask: 0x4000 },
                ],
            })
            .unwrap(),
        ),
        (
            "request",
            wire::framing::encode(&ClientMessage::Request {
                ctx: 1,
                seq: 300,
                command: Command::GetIntegerv { pname: 0x0BA2 },
            })
            .unwrap(),
        ),
        (
            "reply",
            wire::framing::encode(&ServerMessage::Reply {
                seq: 300,
                reply: Reply::Ints(vec![0, 0, 100, -1]),
            })
            .unwrap(),
        ),
        (
            "create",
            wire::framing::encode(&ClientMessage::CreateContext {
                id: 1,
                width: 640,
                height: 480,
                config: ContextConfig::default(),
                share: None,
            })
            .unwrap(),
        ),
        ("trace", {
            let mut w = wire::TraceWriter::new(Vec::new()).unwrap();
            w.write(&ClientMessage::Goodbye).unwrap();
            w.into_inner()
        }),
    ];
    assert_eq!(ex.len(), cases.len(), "every example is checked");
    for (name, bytes) in cases {
        assert_eq!(ex.get(name), Some(&bytes), "example {name}");
    }
}

/// The handshake tables' constants are the code's.
#[test]
fn handshake_constants_match() {
    let d = doc();
    assert!(d.contains("`53 4F 46 54 47 4C 57 00`"));
    assert_eq!(&wire::MAGIC, b"SOFTGLW\0");
    assert!(d.contains("`53 4F 46 54 47 4C 54 00`"));
    assert_eq!(&wire::TRACE_MAGIC, b"SOFTGLT\0");
    assert!(d.contains(&format!("`MAX_MESSAGE` = {}", wire::MAX_MESSAGE)));
    assert!(d.contains(&format!(
        "a batch at most {} commands",
        wire::MAX_BATCH_COMMANDS
    )));
    use wire::error_code::*;
    for (code, name) in [
        (MALFORMED, "MALFORMED"),
        (UNKNOWN_CONTEXT, "UNKNOWN_CONTEXT"),
        (CONTEXT_EXISTS, "CONTEXT_EXISTS"),
        (BAD_ARGUMENT, "BAD_ARGUMENT"),
        (TIMEOUT, "TIMEOUT"),
        (SERVER, "SERVER"),
        (UNKNOWN_SURFACE, "UNKNOWN_SURFACE"),
        (SURFACE_EXISTS, "SURFACE_EXISTS"),
        (LIMIT, "LIMIT"),
    ] {
        assert!(d.contains(&format!("| {code} | `{name}` |")), "{name}");
    }
}
