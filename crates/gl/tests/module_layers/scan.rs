//! What one source file says about modules: the child modules it declares, whether it
//! implements `Context` at its top level, and every module path it names (`use` trees and
//! inline `crate::…`, `super::…`, `self::…` and `child::…` paths). Code under `#[cfg(test)]`
//! modules is left out: tests sit above every layer.

use super::lex::{lex, Tok};

/// A `mod name;` declaration.
#[derive(Debug)]
pub struct ModDecl {
    pub name: String,
    /// The `#[path = "…"]` attribute, if any.
    pub path: Option<String>,
    /// Declared under `#[cfg(test)]`.
    pub test: bool,
}

/// A path as written: its first segment is `crate`, `super`, `self` or a child module.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Written(pub Vec<String>);

impl std::fmt::Display for Written {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0.join("::"))
    }
}

#[derive(Debug, Default)]
pub struct FileScan {
    pub mods: Vec<ModDecl>,
    /// The file has a top-level `impl … Context` block (the self type is `Context`).
    pub implements_context: bool,
    pub paths: Vec<Written>,
}

pub fn scan(src: &str) -> FileScan {
    let toks = lex(src);
    let mut out = FileScan::default();
    // Pass 1, top level only: declarations, `impl Context`, and the token ranges of
    // `#[cfg(test)]` inline modules, which pass 2 skips.
    let mut skip = Vec::new();
    let mut depth = 0usize;
    let mut attrs: Vec<Vec<Tok>> = Vec::new();
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        if depth == 0 && t.is_punct('#') && toks.get(i + 1).is_some_and(|t| t.is_punct('[')) {
            let end = matching(&toks, i + 1);
            attrs.push(toks[i + 2..end].to_vec());
            i = end + 1;
            continue;
        }
        if depth == 0 && t.is("mod") {
            if let Some(Tok::Ident(name)) = toks.get(i + 1) {
                let test = attrs.iter().any(|a| is_cfg_test(a));
                match toks.get(i + 2) {
                    Some(Tok::Punct(';')) => {
                        let path = attrs.iter().find_map(|a| match a.as_slice() {
                            [Tok::Ident(p), Tok::Punct('='), Tok::Str(s)] if p == "path" => {
                                Some(s.clone())
                            }
                            _ => None,
                        });
                        out.mods.push(ModDecl {
                            name: name.clone(),
                            path,
                            test,
                        });
                    }
                    Some(Tok::Punct('{')) if test => {
                        let end = matching(&toks, i + 2);
                        skip.push(i..end + 1);
                        attrs.clear();
                        i = end + 1;
                        continue;
                    }
                    _ => {}
                }
            }
        }
        if depth == 0 && t.is("impl") && impl_self_is_context(&toks[i + 1..]) {
            out.implements_context = true;
        }
        match t {
            Tok::Punct('{') | Tok::Punct('(') | Tok::Punct('[') => depth += 1,
            Tok::Punct('}') | Tok::Punct(')') | Tok::Punct(']') => {
                depth -= 1;
                if depth == 0 && t.is_punct('}') {
                    attrs.clear();
                }
            }
            Tok::Punct(';') if depth == 0 => attrs.clear(),
            _ => {}
        }
        i += 1;
    }
    // Pass 2: every path.
    let children: Vec<&str> = out
        .mods
        .iter()
        .filter(|m| !m.test)
        .map(|m| m.name.as_str())
        .collect();
    let mut i = 0;
    while i < toks.len() {
        if let Some(r) = skip.iter().find(|r| r.contains(&i)) {
            i = r.end;
            continue;
        }
        let starts = match &toks[i] {
            Tok::Ident(s) => {
                matches!(s.as_str(), "crate" | "super" | "self") || children.contains(&s.as_str())
            }
            _ => false,
        };
        let after_sep = i > 0 && toks[i - 1] == Tok::Sep;
        if starts && !after_sep && toks.get(i + 1) == Some(&Tok::Sep) {
            let (paths, end) = path_tree(&toks, i, Vec::new());
            out.paths.extend(paths.into_iter().map(Written));
            i = end;
        } else {
            i += 1;
        }
    }
    out
}

fn is_cfg_test(attr: &[Tok]) -> bool {
    matches!(attr, [Tok::Ident(c), Tok::Punct('('), Tok::Ident(t), Tok::Punct(')')] if c == "cfg" && t == "test")
}

/// The index of the bracket closing the one at `open`.
fn matching(toks: &[Tok], open: usize) -> usize {
    let mut depth = 0;
    for (j, t) in toks.iter().enumerate().skip(open) {
        match t {
            Tok::Punct('{') | Tok::Punct('(') | Tok::Punct('[') => depth += 1,
            Tok::Punct('}') | Tok::Punct(')') | Tok::Punct(']') => {
                depth -= 1;
                if depth == 0 {
                    return j;
                }
            }
            _ => {}
        }
    }
    toks.len() - 1
}

/// Whether the `impl` header starting at `rest` (after the keyword) names `Context` as its self
/// type: the last path segment before `{`, after `for` when there is one.
fn impl_self_is_context(rest: &[Tok]) -> bool {
    let header: Vec<&Tok> = rest.iter().take_while(|t| !t.is_punct('{')).collect();
    let self_ty = match header.iter().rposition(|t| t.is("for")) {
        Some(f) => &header[f + 1..],
        None => &header[..],
    };
    let self_ty: Vec<&&Tok> = self_ty.iter().take_while(|t| !t.is("where")).collect();
    matches!(self_ty.last(), Some(Tok::Ident(s)) if s == "Context")
}

/// The paths of the path or `use` tree starting at `toks[i]`, each with `prefix` in front, and
/// the index after the tree.
fn path_tree(toks: &[Tok], mut i: usize, mut prefix: Vec<String>) -> (Vec<Vec<String>>, usize) {
    loop {
        match toks.get(i) {
            Some(Tok::Ident(s)) => {
                if s != "self" || prefix.is_empty() {
                    prefix.push(s.clone());
                }
                i += 1;
            }
            Some(Tok::Punct('*')) => return (vec![prefix], i + 1),
            Some(Tok::Punct('{')) => {
                let end = matching(toks, i);
                let mut all = Vec::new();
                let mut j = i + 1;
                while j < end {
                    if toks[j].is_punct(',') {
                        j += 1;
                        continue;
                    }
                    let (paths, next) = path_tree(toks, j, prefix.clone());
                    all.extend(paths);
                    // Skip `as name` and anything else up to the next item.
                    j = next;
                    while j < end && !toks[j].is_punct(',') {
                        j += 1;
                    }
                }
                return (all, end + 1);
            }
            _ => return (vec![prefix], i),
        }
        if toks.get(i) == Some(&Tok::Sep) {
            i += 1;
        } else {
            return (vec![prefix], i);
        }
    }
}
