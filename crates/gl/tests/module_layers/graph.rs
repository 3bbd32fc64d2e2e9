//! The graph of a crate's layers: its files found by following `mod` declarations from
//! `lib.rs`, each file assigned to a node, and an edge for every path a file names that
//! resolves to a file of another node.
//!
//! A file's node is its top-level module (`raster/setup.rs` is `raster`), except that a file
//! implementing `Context` is part of the `context` node: the `impl Context` command handlers
//! are the command layer on top of the context, whichever directory holds them. Nothing else
//! is exempt: a path is resolved to the file that defines the module it names (the longest
//! prefix that is a module), so a stage module's file that reaches into a handler file, or a
//! `mod.rs` that re-exports from one, is an edge to `context` like a `use crate::context`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use super::scan::{scan, FileScan};

/// One file of the crate.
pub struct File {
    /// Its path relative to the crate's source directory.
    pub rel: PathBuf,
    /// Its module path (`["raster", "setup"]`; empty for `lib.rs`).
    pub module: Vec<String>,
    pub scan: FileScan,
}

/// Why an edge is there: a file and the path it names.
#[derive(Clone, Debug)]
pub struct Why {
    pub file: PathBuf,
    pub path: String,
}

#[derive(Default)]
pub struct Graph {
    pub nodes: BTreeSet<String>,
    /// For each edge, every file and path that make it (in file order).
    pub edges: BTreeMap<String, BTreeMap<String, Vec<Why>>>,
}

/// The node holding command handlers.
pub const CONTEXT: &str = "context";

/// Every non-test file reachable from `lib.rs`; `read` gives a file's text by its path
/// relative to the source directory (None when absent).
pub fn files(read: &dyn Fn(&Path) -> Option<String>) -> Vec<File> {
    let mut out = Vec::new();
    let mut todo = vec![(PathBuf::from("lib.rs"), Vec::<String>::new())];
    while let Some((rel, module)) = todo.pop() {
        let src = read(&rel).unwrap_or_else(|| panic!("cannot read {}", rel.display()));
        let scan = scan(&src);
        // A child of `x/mod.rs` or `lib.rs` lives in that directory, a child of `x/y.rs` in
        // `x/y/`; a `#[path]` is relative to the declaring file's directory.
        let dir = rel.parent().unwrap_or(Path::new("")).to_path_buf();
        let owns_dir = rel
            .file_name()
            .is_some_and(|f| f == "mod.rs" || f == "lib.rs");
        for m in scan.mods.iter().filter(|m| !m.test) {
            let file = match &m.path {
                Some(p) => dir.join(p),
                None => {
                    let base = if owns_dir {
                        dir.clone()
                    } else {
                        rel.with_extension("")
                    };
                    let flat = base.join(format!("{}.rs", m.name));
                    if read(&flat).is_some() {
                        flat
                    } else {
                        base.join(&m.name).join("mod.rs")
                    }
                }
            };
            let mut child = module.clone();
            child.push(m.name.clone());
            todo.push((file, child));
        }
        out.push(File { rel, module, scan });
    }
    out.sort_by(|a, b| a.rel.cmp(&b.rel));
    out
}

/// The node a file belongs to (None for `lib.rs`, which only declares and re-exports).
pub fn node_of(f: &File) -> Option<String> {
    let top = f.module.first()?;
    Some(if f.scan.implements_context {
        CONTEXT.to_string()
    } else {
        top.clone()
    })
}

/// The layer graph of `files`.
pub fn build(files: &[File]) -> Graph {
    let by_module: BTreeMap<&[String], &File> =
        files.iter().map(|f| (f.module.as_slice(), f)).collect();
    // `lib.rs` re-exports (`pub use context::Context;`): a path through the crate root to one
    // of those names means the module it comes from.
    let root_aliases: BTreeMap<String, Vec<String>> = by_module
        .get([].as_slice())
        .map(|lib| {
            lib.scan
                .paths
                .iter()
                .filter(|p| p.0.len() >= 2 && p.0[0] != "crate")
                .map(|p| (p.0.last().unwrap().clone(), p.0.clone()))
                .collect()
        })
        .unwrap_or_default();
    let mut g = Graph::default();
    for f in files {
        let Some(from) = node_of(f) else { continue };
        g.nodes.insert(from.clone());
        for written in &f.scan.paths {
            let Some(abs) = absolute(&f.module, &written.0) else {
                continue;
            };
            let abs = match abs.first().and_then(|s| root_aliases.get(s)) {
                Some(target) => target.iter().chain(&abs[1..]).cloned().collect(),
                None => abs,
            };
            // The file defining the longest prefix of the path that is a module.
            let target = (1..=abs.len()).rev().find_map(|n| by_module.get(&abs[..n]));
            let Some(to) = target.and_then(|t| node_of(t)) else {
                continue;
            };
            if to != from {
                g.edges
                    .entry(from.clone())
                    .or_default()
                    .entry(to)
                    .or_default()
                    .push(Why {
                        file: f.rel.clone(),
                        path: written.to_string(),
                    });
            }
        }
    }
    g
}

/// The path `written` in module `module`, from the crate root; None for a bare keyword
/// (`pub(crate)`, `pub(super)`).
fn absolute(module: &[String], written: &[String]) -> Option<Vec<String>> {
    if written.len() < 2 {
        return None;
    }
    // `crate::` starts at the root, `self::` here; `super::` and a child module's name start
    // here too, `super` then climbing.
    let (mut base, mut rest) = match written[0].as_str() {
        "crate" => (Vec::new(), &written[1..]),
        "self" => (module.to_vec(), &written[1..]),
        _ => (module.to_vec(), written),
    };
    while rest.first().is_some_and(|s| s == "super") {
        base.pop();
        rest = &rest[1..];
    }
    base.extend(rest.iter().cloned());
    Some(base)
}

/// A cycle of `g` as its nodes in order (the first is repeated at the end), or None when the
/// graph is acyclic.
pub fn find_cycle(g: &Graph) -> Option<Vec<String>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        OnPath,
        Done,
    }
    let mut mark: BTreeMap<&str, Mark> = g.nodes.iter().map(|n| (n.as_str(), Mark::New)).collect();
    for (a, out) in &g.edges {
        mark.entry(a).or_insert(Mark::New);
        for b in out.keys() {
            mark.entry(b).or_insert(Mark::New);
        }
    }
    let nodes: Vec<&str> = mark.keys().copied().collect();
    let succ = |n: &str| -> Vec<&str> {
        g.edges
            .get(n)
            .map(|o| o.keys().map(|s| s.as_str()).collect())
            .unwrap_or_default()
    };
    for &start in &nodes {
        if mark[start] != Mark::New {
            continue;
        }
        // Iterative depth-first search; `path` is the current chain of nodes.
        let mut path: Vec<(&str, Vec<&str>)> = vec![(start, succ(start))];
        mark.insert(start, Mark::OnPath);
        while let Some((node, next)) = path.last_mut() {
            let node = *node;
            match next.pop() {
                Some(n) if mark[n] == Mark::OnPath => {
                    let from = path.iter().position(|(p, _)| *p == n).unwrap();
                    let mut cycle: Vec<String> =
                        path[from..].iter().map(|(p, _)| p.to_string()).collect();
                    cycle.push(n.to_string());
                    return Some(cycle);
                }
                Some(n) if mark[n] == Mark::New => {
                    mark.insert(n, Mark::OnPath);
                    path.push((n, succ(n)));
                }
                Some(_) => {}
                None => {
                    mark.insert(node, Mark::Done);
                    path.pop();
                }
            }
        }
    }
    None
}

/// The nodes in layers: each node's layer is one more than the highest layer it depends on
/// (leaves are layer 0). Only meaningful for an acyclic graph.
pub fn layers(g: &Graph) -> Vec<Vec<String>> {
    let mut level: BTreeMap<String, usize> = BTreeMap::new();
    fn depth(g: &Graph, n: &str, level: &mut BTreeMap<String, usize>) -> usize {
        if let Some(&l) = level.get(n) {
            return l;
        }
        level.insert(n.to_string(), 0); // guards a cycle from recursing forever
        let l = g
            .edges
            .get(n)
            .map(|o| o.keys().map(|m| depth(g, m, level) + 1).max().unwrap_or(0))
            .unwrap_or(0);
        level.insert(n.to_string(), l);
        l
    }
    for n in &g.nodes {
        depth(g, n, &mut level);
    }
    let mut out: Vec<Vec<String>> = Vec::new();
    for (n, l) in level {
        if out.len() <= l {
            out.resize(l + 1, Vec::new());
        }
        out[l].push(n);
    }
    out
}
