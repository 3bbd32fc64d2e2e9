//! The modules of `crates/gl/src` form layers: the graph of which top-level module names which
//! (through `use` trees and inline `crate::…`, `super::…`, `self::…` paths) has no cycle.
//!
//! The layers, bottom up (each module names only modules of layers below its own; the test
//! prints them with `--nocapture`):
//! 1. leaves, which name no other module but leaves: `enums`, `error`, `types` (the values of
//!    the command API), `limits` (the implementation limits of tables 6.28-6.30), `compare`
//!    (the comparison functions), `locks` (poison-tolerant locking); and `framebuffer`;
//! 2. `command`, `objects`, `pixel`, then `state` (its groups hold pixel-store modes);
//! 3. `texture` (sampling reads the texture environment of `state`), then `render_state`, the
//!    snapshot rasterization reads, which holds the textured kernel's view of a texture;
//! 4. `fragment`, `raster`, `primitive` (with the immediate-mode `Batch`), `vertex`, `lists`,
//!    `eval`, then `share` (the namespaces of lists, textures and buffers);
//! 5. `context`: `Context` and every command handler;
//! 6. `offscreen`, which drives a context.
//!
//! The rule for command handlers: a file with a top-level `impl Context` block (every
//! `cmds.rs`, and the few other files that add methods to `Context`) is counted as part of the
//! `context` node, wherever it sits — those methods are the command layer, executed by
//! `Context::dispatch`, and they need every stage. Every other file counts for its top-level
//! module, and every path is resolved to the file that defines the module it names, so a stage
//! file that uses anything of a handler file (or a `mod.rs` that re-exports from one) is an
//! edge to `context` like `use crate::context::Context`. Test modules (`#[cfg(test)]`) are left
//! out: tests drive a whole context and sit above every layer.
//!
//! Why: a module that imports a module that imports it cannot be understood, tested or changed
//! on its own; with layers, each stage is read with only what lies below it in mind.

#[path = "module_layers/graph.rs"]
mod graph;
#[path = "module_layers/lex.rs"]
mod lex;
#[path = "module_layers/scan.rs"]
mod scan;

use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::{Path, PathBuf};

use graph::{build, files, find_cycle, layers, Graph};

fn crate_graph() -> Graph {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    build(&files(&|rel| std::fs::read_to_string(src.join(rel)).ok()))
}

/// The cycle with, for each edge, the file and path that make it.
fn explain(g: &Graph, cycle: &[String]) -> String {
    let mut s = String::from("the modules of crates/gl/src import each other in a cycle:\n");
    for w in cycle.windows(2) {
        let why = &g.edges[&w[0]][&w[1]][0];
        writeln!(
            s,
            "  {} -> {}: {} names {}",
            w[0],
            w[1],
            why.file.display(),
            why.path
        )
        .unwrap();
    }
    s.push_str("move what both sides need into a module below both (see tests/module_layers.rs)");
    s
}

#[test]
fn top_level_modules_form_layers() {
    let g = crate_graph();
    // The scan found the crate: the modules and the edges every build has.
    for n in ["context", "raster", "vertex", "state", "enums", "offscreen"] {
        assert!(g.nodes.contains(n), "no module {n} found in crates/gl/src");
    }
    assert!(
        g.edges["offscreen"].contains_key("context"),
        "offscreen -> context not found"
    );
    assert!(
        g.edges["context"].contains_key("raster"),
        "context -> raster not found"
    );
    if std::env::var_os("MODULE_LAYERS_EDGES").is_some() {
        for (a, out) in &g.edges {
            for (b, whys) in out {
                for why in whys {
                    println!("{a} -> {b}: {} names {}", why.file.display(), why.path);
                }
            }
        }
    }
    if let Some(cycle) = find_cycle(&g) {
        panic!("{}", explain(&g, &cycle));
    }
    let mut s = String::new();
    for (i, layer) in layers(&g).iter().enumerate() {
        writeln!(s, "layer {i}: {}", layer.join(" ")).unwrap();
    }
    println!("{s}");
}

/// A crate made of the given files (path relative to `src`, text).
fn synthetic(files_: &[(&str, &str)]) -> Graph {
    let map: BTreeMap<PathBuf, String> = files_
        .iter()
        .map(|(p, s)| (PathBuf::from(p), s.to_string()))
        .collect();
    build(&files(&|rel| map.get(rel).cloned()))
}

#[test]
fn detector_finds_a_cycle_and_only_a_cycle() {
    let acyclic = synthetic(&[
        ("lib.rs", "pub mod a; pub mod b; mod c;"),
        ("a.rs", "use crate::b::{X, y::Z};"),
        (
            "b/mod.rs",
            "pub mod y; pub struct X; // crate::a::not_a_path\n",
        ),
        ("b/y.rs", "pub struct Z; const S: &str = \"crate::a::A\";"),
        ("c.rs", "fn f() { crate::a::g(); super::b::X; }"),
    ]);
    assert_eq!(find_cycle(&acyclic), None);
    assert_eq!(layers(&acyclic), vec![vec!["b"], vec!["a"], vec!["c"]]);

    // b/y.rs names a, through a nested `use` tree: a -> b -> a.
    let cyclic = synthetic(&[
        ("lib.rs", "pub mod a; pub mod b;"),
        ("a.rs", "use crate::b::{X, y::Z};"),
        ("b/mod.rs", "pub mod y; pub struct X;"),
        ("b/y.rs", "use crate::{a::{self, W}};"),
    ]);
    assert_eq!(
        find_cycle(&cyclic),
        Some(vec!["a".into(), "b".into(), "a".into()])
    );
    assert!(explain(&cyclic, &find_cycle(&cyclic).unwrap()).contains("b/y.rs names crate::a"));
}

#[test]
fn handler_files_belong_to_context() {
    let files_ = |stage_uses_handler: &str| {
        synthetic(&[
            (
                "lib.rs",
                "pub mod context; pub mod stage; pub use context::Context;",
            ),
            (
                "context.rs",
                "use crate::stage::Stage; pub struct Context { s: Stage }",
            ),
            ("stage/mod.rs", "mod cmds; mod work; pub struct Stage;"),
            (
                "stage/cmds.rs",
                "use crate::Context; impl Context { pub(super) fn h() {} }",
            ),
            ("stage/work.rs", stage_uses_handler),
        ])
    };
    // stage/cmds.rs names Context but is part of the context node.
    let g = files_("fn w() {}");
    assert_eq!(find_cycle(&g), None);
    assert_eq!(layers(&g), vec![vec!["stage"], vec!["context"]]);
    // A stage file reaching into a handler file is an edge to context.
    let g = files_("fn w() { super::cmds::helper() }");
    assert!(find_cycle(&g).is_some());
    // A test module does not count.
    let g = files_("#[cfg(test)] mod tests { use crate::Context; }");
    assert_eq!(find_cycle(&g), None);
    // A stage file that names Context does.
    let g = files_("fn w(c: &crate::Context) {}");
    assert!(find_cycle(&g).is_some());
}
