#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The server's layers, read from its source: which top-level module may name which, and no
//! cycles between sibling modules anywhere (the same graph `scripts/module_graph.py` prints).
//!
//! An edge a → b is a file of module a naming an item of module b (`crate::b::…`, `super::b`,
//! `use super::{…}`). A module naming its own ancestor or descendant is not an edge (children use
//! their parent's shared items; a parent routes to its children).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const SRC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/src");

/// What each top-level module may name (besides itself, `flight_dynamics` and crates.io).
const ALLOWED: &[(&str, &[&str])] = &[
    ("model", &[]),
    ("metrics", &[]),
    ("config", &["model"]),
    ("ingest", &["model"]),
    ("storage", &["model"]),
    ("ops", &["model", "storage", "ingest", "metrics"]),
    ("api", &["ops", "model", "ingest", "metrics"]),
    ("scheduler", &["ops", "model", "storage"]),
    (
        "server",
        &["api", "scheduler", "ops", "storage", "config", "model"],
    ),
    // The twin is a client of the HTTP API: it names no module of the service.
    ("twin", &[]),
    (
        "demo",
        &["api", "scheduler", "server", "ops", "storage", "model", "twin"],
    ),
    (
        "cli",
        &["server", "ops", "model", "config", "storage", "demo", "twin"],
    ),
];

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module a file is: `src/ops/plans.rs` → [ops, plans]; `mod.rs`, `lib.rs`, `main.rs` are
/// their directory.
fn module_of(file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(SRC).unwrap().with_extension("");
    let mut parts: Vec<String> = rel.iter().map(|p| p.to_string_lossy().into_owned()).collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib" | "main")) {
        parts.pop();
    }
    parts
}

/// The text without comments (line and block), string and char literals (raw strings too), so
/// docs and messages that mention `crate::x` do not count.
fn code_only(text: &str) -> String {
    let b = text.as_bytes();
    let ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < b.len() {
        let prev_ident = i > 0 && ident(b[i - 1]);
        if b[i..].starts_with(b"//") {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
        } else if b[i..].starts_with(b"/*") {
            i += 2;
            while i + 1 < b.len() && !b[i..].starts_with(b"*/") {
                i += 1;
            }
            i += 2;
        } else if b[i] == b'r' && !prev_ident && matches!(b.get(i + 1), Some(b'"' | b'#')) {
            // r"…", r#"…"#: ends at a quote followed by as many hashes.
            let hashes = b[i + 1..].iter().take_while(|c| **c == b'#').count();
            if b.get(i + 1 + hashes) == Some(&b'"') {
                let close: Vec<u8> = std::iter::once(b'"')
                    .chain(std::iter::repeat_n(b'#', hashes))
                    .collect();
                i += 2 + hashes;
                while i < b.len() && !b[i..].starts_with(&close) {
                    i += 1;
                }
                i += close.len();
            } else {
                out.push('r');
                i += 1;
            }
        } else if b[i] == b'"' {
            i += 1;
            while i < b.len() && b[i] != b'"' {
                if b[i] == b'\\' {
                    i += 1;
                }
                i += 1;
            }
            i += 1;
        } else if b[i] == b'\'' {
            // A char literal ('x', '\n', '\u{…}', '"') or a lifetime ('a, 'static).
            // The width of the character after the quote, from its UTF-8 lead byte.
            let width = b.get(i + 1).map_or(1, |c| match c.leading_ones() {
                2 => 2,
                3 => 3,
                4 => 4,
                _ => 1,
            });
            let end = if b.get(i + 1) == Some(&b'\\') {
                b[i + 2..].iter().position(|c| *c == b'\'').map(|p| i + 2 + p)
            } else if b.get(i + 1 + width) == Some(&b'\'') {
                Some(i + 1 + width)
            } else {
                None
            };
            match end {
                Some(e) => i = e + 1,
                None => {
                    out.push('\'');
                    i += 1;
                }
            }
        } else {
            out.push(b[i] as char);
            i += 1;
        }
    }
    out
}

/// Paths named after `crate` or `super`: (anchor, segments), groups `{a, b}` expanded one level.
fn references(code: &str) -> Vec<(&'static str, Vec<String>)> {
    let mut out = Vec::new();
    for anchor in ["crate", "super"] {
        let mut rest = code;
        while let Some(pos) = rest.find(anchor) {
            let before = rest[..pos].chars().last();
            let after = &rest[pos + anchor.len()..];
            rest = after;
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_') || !after.starts_with("::") {
                continue;
            }
            let mut segs = vec![];
            let mut tail = &after[2..];
            loop {
                let ident: String = tail
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if ident.is_empty() {
                    break;
                }
                tail = &tail[ident.len()..];
                segs.push(ident);
                if !tail.starts_with("::") {
                    break;
                }
                tail = &tail[2..];
            }
            if tail.starts_with('{') {
                let group = &tail[1..tail.find('}').unwrap_or(tail.len())];
                for name in group.split(',') {
                    let first: String = name
                        .trim()
                        .chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '_')
                        .collect();
                    if !first.is_empty() {
                        let mut s = segs.clone();
                        s.push(first);
                        out.push((anchor, s));
                    }
                }
            } else {
                out.push((anchor, segs));
            }
        }
    }
    out
}

/// Edges a → b between modules.
type Edges = BTreeSet<(String, String)>;

/// (edges between top-level modules, edges between sibling modules at every level).
fn graph() -> (Edges, Edges) {
    let mut all = Vec::new();
    files(Path::new(SRC), &mut all);
    let modules: BTreeSet<Vec<String>> = all.iter().map(|f| module_of(f)).collect();
    let (mut top, mut siblings) = (BTreeSet::new(), BTreeSet::new());
    for f in &all {
        let me = module_of(f);
        let is_mod_file = matches!(
            f.file_stem().and_then(|s| s.to_str()),
            Some("mod" | "lib" | "main")
        );
        for (anchor, segs) in references(&code_only(&std::fs::read_to_string(f).unwrap())) {
            let mut base = if anchor == "crate" {
                vec![]
            } else if is_mod_file {
                me[..me.len().saturating_sub(1)].to_vec()
            } else {
                me[..me.len() - 1].to_vec()
            };
            let mut segs = segs.as_slice();
            while segs.first().is_some_and(|s| s == "super") {
                base.pop();
                segs = &segs[1..];
            }
            let mut target = base;
            for s in segs {
                let mut next = target.clone();
                next.push(s.clone());
                if modules.contains(&next) {
                    target = next;
                } else {
                    break;
                }
            }
            if target == me {
                continue;
            }
            let k = me.iter().zip(&target).take_while(|(a, b)| a == b).count();
            if k == me.len() || k == target.len() {
                continue;
            }
            if k == 0 {
                top.insert((me[0].clone(), target[0].clone()));
            }
            siblings.insert((me[..=k].join("::"), target[..=k].join("::")));
        }
    }
    (top, siblings)
}

#[test]
fn the_reader_skips_comments_strings_and_char_literals_but_not_code() {
    let code = code_only(concat!(
        "use crate::ops; // crate::api\n",
        "let q = '\"'; let s = \"crate::cli\"; let r = r#\"crate::server\"#;\n",
        "fn f<'a>(x: &'a str) { crate::model::Epoch::parse(x); }\n",
        "let arrow = '→'; let s = \"'\"; crate::storage::open;\n",
    ));
    let named: Vec<String> = references(&code).into_iter().map(|(_, s)| s.join("::")).collect();
    assert_eq!(named, ["ops", "model::Epoch::parse", "storage::open"]);
}

#[test]
fn each_layer_names_only_the_layers_below_it() {
    let (top, _) = graph();
    let allowed: BTreeMap<&str, &[&str]> = ALLOWED.iter().copied().collect();
    let mut wrong = Vec::new();
    for (a, b) in &top {
        let ok = allowed
            .get(a.as_str())
            .unwrap_or_else(|| panic!("top-level module {a} is not in ALLOWED: give it its layer"));
        if !ok.contains(&b.as_str()) {
            wrong.push(format!("{a} -> {b}"));
        }
    }
    assert!(wrong.is_empty(), "edges across the layers: {wrong:?}");
    // The rule the issue states, spelt out: api, the scheduler and the CLI reach storage and
    // the physics through ops (the CLI's `serve` through `server`), never each other.
    for (a, b) in [
        ("scheduler", "api"),
        ("cli", "api"),
        ("ops", "api"),
        ("ops", "scheduler"),
        ("ops", "cli"),
    ] {
        assert!(!top.contains(&(a.to_owned(), b.to_owned())), "{a} -> {b}");
    }
}

#[test]
fn no_modules_import_each_other_in_a_cycle() {
    let (_, edges) = graph();
    let mut next: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for (a, b) in &edges {
        next.entry(a).or_default().push(b);
    }
    // A cycle exists iff some module reaches itself.
    let mut cycles = Vec::new();
    for start in next.keys() {
        let mut seen = BTreeSet::new();
        let mut stack: Vec<&str> = next[start].clone();
        while let Some(m) = stack.pop() {
            if m == *start {
                cycles.push(*start);
                break;
            }
            if seen.insert(m) {
                stack.extend(next.get(m).into_iter().flatten().copied());
            }
        }
    }
    assert!(
        cycles.is_empty(),
        "modules on a cycle: {cycles:?}; edges: {edges:?}"
    );
    assert!(edges.len() > 20, "the graph was read: {edges:?}");
}
