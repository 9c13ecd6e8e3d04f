#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The dashboard's ES modules (`web/js/`), read as text: the shell (`main.js`) is the only module
//! that imports pages, no module imports the shell, what pages share lives in modules of its own,
//! every import resolves to a file the binary serves, and the "older server" fallbacks stay gone
//! (the dashboard ships inside the binary that serves the API, so every route exists).

use std::path::{Component, Path, PathBuf};

const WEB: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../web");

/// One import of a module: the line it is on and its specifier, as written.
#[derive(Debug)]
struct Import {
    line: usize,
    specifier: String,
}

/// A module of `web/js/`: its path and text.
#[derive(Debug)]
struct Module {
    path: PathBuf,
    text: String,
}

impl Module {
    /// The path below `web/`, for messages.
    fn name(&self) -> String {
        self.path
            .strip_prefix(web())
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/")
    }

    fn is_page(&self) -> bool {
        self.path.starts_with(pages())
    }
}

fn web() -> PathBuf {
    normalize(Path::new(WEB))
}

fn js() -> PathBuf {
    web().join("js")
}

fn pages() -> PathBuf {
    js().join("pages")
}

fn shell() -> PathBuf {
    js().join("main.js")
}

/// `.` and `..` taken out of a path, without touching the file system.
fn normalize(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

/// Every `.js` file below `dir`, sorted.
fn modules_under(dir: &Path) -> Vec<Module> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|e| e == "js") {
                out.push(p);
            }
        }
    }
    let mut paths = Vec::new();
    walk(dir, &mut paths);
    paths.sort();
    paths
        .into_iter()
        .map(|path| Module {
            text: std::fs::read_to_string(&path).unwrap(),
            path,
        })
        .collect()
}

/// The quoted string at the start of `s` (after blanks), or None when `s` does not start with one.
fn quoted(s: &str) -> Option<String> {
    let s = s.trim_start();
    let quote = s.chars().next().filter(|c| *c == '\'' || *c == '"')?;
    let rest = &s[1..];
    rest.find(quote).map(|end| rest[..end].to_owned())
}

/// Whether a (trimmed) line starts a static import or a re-export.
fn starts_static_import(t: &str) -> bool {
    [
        "import ", "import{", "import'", "import\"", "export {", "export{", "export *",
    ]
    .iter()
    .any(|p| t.starts_with(p))
}

/// The specifier of a static statement: `import '…'`, or the string after its `from`.
fn static_specifier(statement: &str) -> Option<String> {
    if let Some(s) = statement.strip_prefix("import").and_then(quoted) {
        return Some(s);
    }
    statement.match_indices("from").find_map(|(at, _)| {
        let before = statement[..at].chars().next_back();
        before
            .is_some_and(|c| c.is_whitespace() || c == '}' || c == '*')
            .then(|| quoted(&statement[at + "from".len()..]))
            .flatten()
    })
}

/// The imports of a module: static `import … from '…'`, `import '…'` and `export … from '…'`
/// (statements start a line; braces may span lines), and dynamic `import('…')` anywhere outside
/// comment lines. A dynamic import of a computed specifier cannot be checked, so it fails here.
fn imports(m: &Module) -> Vec<Import> {
    let lines: Vec<&str> = m.text.lines().collect();
    let is_comment = |t: &str| t.starts_with("//") || t.starts_with('*') || t.starts_with("/*");
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let t = lines[i].trim();
        if !is_comment(t) && starts_static_import(t) {
            let start = i;
            let mut statement = t.to_owned();
            loop {
                if let Some(specifier) = static_specifier(&statement) {
                    out.push(Import {
                        line: start + 1,
                        specifier,
                    });
                    break;
                }
                // `export { a, b };` names no module; an import always does.
                if statement.contains(';') || i + 1 == lines.len() {
                    assert!(
                        !statement.starts_with("import"),
                        "{}:{}: cannot read the import {statement:?}",
                        m.name(),
                        start + 1
                    );
                    break;
                }
                i += 1;
                statement.push(' ');
                statement.push_str(lines[i].trim());
            }
        }
        i += 1;
    }
    for (n, line) in lines.iter().enumerate() {
        if is_comment(line.trim()) {
            continue;
        }
        let mut rest = *line;
        while let Some(at) = rest.find("import(") {
            rest = &rest[at + "import(".len()..];
            let specifier = quoted(rest).unwrap_or_else(|| {
                panic!(
                    "{}:{}: a dynamic import of a computed specifier cannot be checked: {}",
                    m.name(),
                    n + 1,
                    line.trim()
                )
            });
            out.push(Import {
                line: n + 1,
                specifier,
            });
        }
    }
    out
}

/// The file a specifier names, relative to the importing module, or why it names none. A file of
/// `web/` outside `docs/` is served: the unit test in `server/src/web.rs` holds its `ASSETS` to them.
fn resolve(m: &Module, specifier: &str) -> Result<PathBuf, String> {
    if !(specifier.starts_with("./") || specifier.starts_with("../")) {
        return Err(format!(
            "{specifier:?} is not relative (the dashboard has no build step, no import map and no CDN)"
        ));
    }
    let target = normalize(&m.path.parent().unwrap().join(specifier));
    if !target.starts_with(web()) {
        return Err(format!("{specifier:?} points outside web/"));
    }
    if target.starts_with(web().join("docs")) {
        return Err(format!(
            "{specifier:?} points into web/docs/, which is not served"
        ));
    }
    if !target.is_file() {
        return Err(format!("{specifier:?} names no file ({})", target.display()));
    }
    Ok(target)
}

/// Every module of `web/js/` with each of its imports resolved (panics on one that does not).
fn graph() -> Vec<(Module, Vec<(Import, PathBuf)>)> {
    let modules = modules_under(&js());
    assert!(
        modules.iter().any(|m| m.path == shell()),
        "web/js/main.js (the shell) is missing"
    );
    modules
        .into_iter()
        .map(|m| {
            let resolved = imports(&m)
                .into_iter()
                .map(|i| {
                    let target =
                        resolve(&m, &i.specifier).unwrap_or_else(|e| panic!("{}:{}: {e}", m.name(), i.line));
                    (i, target)
                })
                .collect();
            (m, resolved)
        })
        .collect()
}

#[test]
fn no_page_imports_the_shell_or_another_page() {
    let mut bad = Vec::new();
    let mut page_count = 0;
    for (m, imports) in graph().iter().filter(|(m, _)| m.is_page()) {
        page_count += 1;
        for (i, target) in imports {
            if *target == shell() {
                bad.push(format!(
                    "{}:{} imports the shell ({})",
                    m.name(),
                    i.line,
                    i.specifier
                ));
            } else if target.starts_with(pages()) {
                bad.push(format!(
                    "{}:{} imports another page ({})",
                    m.name(),
                    i.line,
                    i.specifier
                ));
            }
        }
    }
    assert!(
        page_count >= 6,
        "only {page_count} pages found under web/js/pages/"
    );
    assert!(
        bad.is_empty(),
        "pages share helpers through modules of their own (routes.js, formations.js, thresholds.js, …):\n{}",
        bad.join("\n")
    );
}

#[test]
fn only_the_shell_imports_pages_and_nothing_imports_the_shell() {
    let graph = graph();
    let mut bad = Vec::new();
    for (m, imports) in &graph {
        for (i, target) in imports {
            if *target == shell() {
                bad.push(format!("{}:{} imports the shell", m.name(), i.line));
            } else if target.starts_with(pages()) && m.path != shell() {
                bad.push(format!(
                    "{}:{} imports the page {}",
                    m.name(),
                    i.line,
                    i.specifier
                ));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
    // And the shell loads every page there is.
    let (_, shell_imports) = graph.iter().find(|(m, _)| m.path == shell()).unwrap();
    for (page, _) in graph.iter().filter(|(m, _)| m.is_page()) {
        assert!(
            shell_imports.iter().any(|(_, t)| *t == page.path),
            "main.js does not load {}",
            page.name()
        );
    }
}

#[test]
fn every_relative_import_resolves_to_a_served_file_of_web() {
    // graph() panics on an import that does not resolve; here: it found the imports at all, and
    // every module of web/js/ is reached from the shell (nothing served that nothing loads).
    let graph = graph();
    let total: usize = graph.iter().map(|(_, i)| i.len()).sum();
    assert!(
        total >= 30,
        "only {total} imports found in web/js/: is the parser still right?"
    );
    let mut reached = vec![shell()];
    let mut next = 0;
    while next < reached.len() {
        let here = reached[next].clone();
        next += 1;
        if let Some((_, imports)) = graph.iter().find(|(m, _)| m.path == here) {
            for (_, t) in imports {
                if !reached.contains(t) {
                    reached.push(t.clone());
                }
            }
        }
    }
    let unreached: Vec<String> = graph
        .iter()
        .filter(|(m, _)| !reached.contains(&m.path))
        .map(|(m, _)| m.name())
        .collect();
    assert!(
        unreached.is_empty(),
        "modules nothing imports (from main.js down): {unreached:?}"
    );
    // index.html loads the shell.
    let index = std::fs::read_to_string(web().join("index.html")).unwrap();
    assert!(
        index.contains(r#"<script type="module" src="/ui/js/main.js"></script>"#),
        "index.html does not load /ui/js/main.js as a module"
    );
}

#[test]
fn the_older_server_fallbacks_are_gone() {
    let mut bad = Vec::new();
    for m in modules_under(&js()) {
        for (n, line) in m.text.lines().enumerate() {
            for needle in ["optional(", "missingApi", "missingRoute", "older server"] {
                if line.contains(needle) {
                    bad.push(format!("{}:{}: {needle}: {}", m.name(), n + 1, line.trim()));
                }
            }
        }
    }
    assert!(
        bad.is_empty(),
        "the dashboard is served by the binary that serves the API: call api() and show errors as errors\n{}",
        bad.join("\n")
    );
}

#[test]
fn the_decay_rate_shown_is_the_servers_formatted_in_one_place() {
    let mut bad = Vec::new();
    for m in modules_under(&js()) {
        let format_js = m.name() == "js/format.js";
        for (n, line) in m.text.lines().enumerate() {
            let t = line.trim_start();
            if t.starts_with("//") || t.starts_with('*') || t.starts_with("/*") {
                continue;
            }
            // No decay rate computed in the browser (it once fitted a least-squares slope).
            if line.contains("slope(") {
                bad.push(format!(
                    "{}:{}: computes a slope: {}",
                    m.name(),
                    n + 1,
                    line.trim()
                ));
            }
            // The unit of the decay rate is written by its formatter only.
            if !format_js && line.contains("m/day") {
                bad.push(format!(
                    "{}:{}: formats a decay rate itself (use decayRate from format.js): {}",
                    m.name(),
                    n + 1,
                    line.trim()
                ));
            }
            // The server's value is shown through that formatter.
            if line.contains("decay_rate_m_per_day") && !line.contains("decayRate(") {
                bad.push(format!(
                    "{}:{}: shows decay_rate_m_per_day without decayRate(): {}",
                    m.name(),
                    n + 1,
                    line.trim()
                ));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
