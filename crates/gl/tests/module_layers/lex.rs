//! A small Rust lexer, just enough to find module paths: it drops comments (so paths in doc
//! comments are not dependencies), keeps string literals whole (so `"a::b"` is not a path) and
//! tells lifetimes from character literals.

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Tok {
    Ident(String),
    /// `::`
    Sep,
    /// A string literal's contents (escapes left as written).
    Str(String),
    Punct(char),
}

impl Tok {
    pub fn is(&self, s: &str) -> bool {
        matches!(self, Tok::Ident(i) if i == s)
    }
    pub fn is_punct(&self, c: char) -> bool {
        *self == Tok::Punct(c)
    }
}

fn ident_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The tokens of `src`.
pub fn lex(src: &str) -> Vec<Tok> {
    let s: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < s.len() {
        let c = s[i];
        let next = s.get(i + 1).copied();
        if c.is_whitespace() {
            i += 1;
        } else if c == '/' && next == Some('/') {
            while i < s.len() && s[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < s.len() {
                if s[i] == '/' && s.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if s[i] == '*' && s.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if c == '"' || (c == 'b' && next == Some('"')) {
            i += if c == 'b' { 2 } else { 1 };
            let start = i;
            while i < s.len() && s[i] != '"' {
                i += if s[i] == '\\' { 2 } else { 1 };
            }
            out.push(Tok::Str(s[start..i.min(s.len())].iter().collect()));
            i += 1;
        } else if c == 'r'
            && (next == Some('"') || next == Some('#'))
            && raw_string(&s, i).is_some()
        {
            let (start, end, after) = raw_string(&s, i).unwrap();
            out.push(Tok::Str(s[start..end].iter().collect()));
            i = after;
        } else if c == '\'' {
            // A character literal is 'x' or '\…'; anything else is a lifetime or label.
            if next == Some('\\') {
                i += 2;
                while i < s.len() && s[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if s.get(i + 2) == Some(&'\'') {
                i += 3;
            } else {
                i += 1;
                while i < s.len() && ident_char(s[i]) {
                    i += 1;
                }
            }
            out.push(Tok::Punct('\''));
        } else if ident_char(c) {
            let start = i;
            while i < s.len() && ident_char(s[i]) {
                i += 1;
            }
            out.push(Tok::Ident(s[start..i].iter().collect()));
        } else if c == ':' && next == Some(':') {
            out.push(Tok::Sep);
            i += 2;
        } else {
            out.push(Tok::Punct(c));
            i += 1;
        }
    }
    out
}

/// A raw string starting at `s[i] == 'r'`: (contents start, contents end, index after it).
fn raw_string(s: &[char], i: usize) -> Option<(usize, usize, usize)> {
    let mut j = i + 1;
    let mut hashes = 0;
    while s.get(j) == Some(&'#') {
        hashes += 1;
        j += 1;
    }
    if s.get(j) != Some(&'"') {
        return None;
    }
    let start = j + 1;
    let mut k = start;
    while k < s.len() {
        if s[k] == '"' && (0..hashes).all(|h| s.get(k + 1 + h) == Some(&'#')) {
            return Some((start, k, k + 1 + hashes));
        }
        k += 1;
    }
    None
}
