#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The README as a Markdown renderer reads it (pulldown-cmark, CommonMark): every fenced block
//! closed, every `#` line outside a fence a heading, and no Markdown file of the repository
//! linking (or pointing with a `../` path) outside it; relative links name files that exist.

use std::ops::Range;
use std::path::{Component, Path, PathBuf};

use pulldown_cmark::{CodeBlockKind, Event, Options, Parser, Tag, TagEnd};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .canonicalize()
        .unwrap()
}

fn options() -> Options {
    Options::ENABLE_TABLES | Options::ENABLE_STRIKETHROUGH | Options::ENABLE_FOOTNOTES
}

/// The fenced code blocks of a text as the parser sees them: their source ranges and fences.
fn fenced_blocks(text: &str) -> Vec<(Range<usize>, String)> {
    Parser::new_ext(text, options())
        .into_offset_iter()
        .filter_map(|(e, r)| match e {
            Event::Start(Tag::CodeBlock(CodeBlockKind::Fenced(_))) => {
                let line = text[r.start..].lines().next().unwrap_or_default().trim_start();
                let c = line.chars().next().unwrap_or('`');
                let fence: String = line.chars().take_while(|x| *x == c).collect();
                Some((r, fence))
            }
            _ => None,
        })
        .collect()
}

/// 1-based line of a byte offset.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset].matches('\n').count() + 1
}

/// Fenced blocks that run to the end of the file: their last line is not a closing fence.
fn unclosed_fences(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (r, fence) in fenced_blocks(text) {
        let body = text[r.clone()].trim_end_matches(['\n', '\r']);
        let lines: Vec<&str> = body.lines().collect();
        let last = lines.last().map_or("", |l| l.trim());
        let closed =
            lines.len() >= 2 && last.starts_with(&fence) && last.chars().all(|c| fence.starts_with(c));
        if !closed {
            out.push(format!(
                "the fence opened at line {} ({}) is never closed: the rest of the file renders as code",
                line_of(text, r.start),
                text[r.start..].lines().next().unwrap_or_default()
            ));
        }
    }
    out
}

/// Lines that begin with `#` outside any fence as the author sees them (a line beginning with
/// ``` or ~~~ opens a fence, the next one beginning with the same fence closes it, whatever follows
/// on the line) that the parser does not make headings: a fence the renderer did not close.
fn lost_headings(text: &str) -> Vec<String> {
    let mut heading_lines = std::collections::BTreeSet::new();
    for (e, r) in Parser::new_ext(text, options()).into_offset_iter() {
        if let Event::Start(Tag::Heading { .. }) = e {
            heading_lines.insert(line_of(text, r.start));
        }
    }
    let mut out = Vec::new();
    let mut open: Option<String> = None;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim_start();
        let fence: String = t.chars().take_while(|c| *c == '`' || *c == '~').collect();
        match &open {
            Some(f) => {
                if t.starts_with(f.as_str()) {
                    open = None;
                }
            }
            None if fence.len() >= 3 => open = Some(fence),
            None => {
                if line.starts_with('#') && !heading_lines.contains(&(i + 1)) {
                    out.push(format!("line {}: {line:?} is not rendered as a heading", i + 1));
                }
            }
        }
    }
    out
}

/// Where a link of `file` points, if it is a local file: `Err` when it leaves the repository.
fn local_target(repo: &Path, file: &Path, dest: &str) -> Option<Result<PathBuf, String>> {
    let lower = dest.to_ascii_lowercase();
    if lower.starts_with("file:") {
        return Some(Err(format!("{dest} is a file: URL")));
    }
    // A scheme (https:, mailto:) is a web link; `#…` is an anchor in the page.
    let scheme = dest.split_once(':').is_some_and(|(s, _)| {
        !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c))
    });
    if scheme || dest.starts_with('#') || dest.is_empty() {
        return None;
    }
    let path = dest.split(['#', '?']).next().unwrap_or_default();
    // `/x` is the repository's root on a forge; anything else is relative to the file.
    let joined = match path.strip_prefix('/') {
        Some(rooted) => repo.join(rooted),
        None => file.parent().unwrap().join(path),
    };
    let mut normal = PathBuf::new();
    for c in joined.components() {
        match c {
            Component::ParentDir => {
                normal.pop();
            }
            Component::CurDir => {}
            other => normal.push(other),
        }
    }
    if !normal.starts_with(repo) {
        return Some(Err(format!("{dest} leaves the repository")));
    }
    Some(Ok(normal))
}

/// Links, images and raw-HTML `href`/`src` of a Markdown file that leave the repository or name a
/// file that does not exist, and `../` paths in its text or code spans.
fn bad_links(repo: &Path, file: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(file).unwrap();
    let rel = file.strip_prefix(repo).unwrap().display().to_string();
    let mut dests: Vec<(String, usize)> = Vec::new();
    let mut out = Vec::new();
    let mut in_code_block = false;
    for (e, r) in Parser::new_ext(&text, options()).into_offset_iter() {
        let line = line_of(&text, r.start);
        match e {
            Event::Start(Tag::Link { dest_url, .. } | Tag::Image { dest_url, .. }) => {
                dests.push((dest_url.to_string(), line));
            }
            Event::Start(Tag::CodeBlock(_)) => in_code_block = true,
            Event::End(TagEnd::CodeBlock) => in_code_block = false,
            Event::Html(h) | Event::InlineHtml(h) => {
                for attr in ["href=\"", "src=\""] {
                    for part in h.split(attr).skip(1) {
                        dests.push((part.split('"').next().unwrap_or_default().to_owned(), line));
                    }
                }
            }
            Event::Text(t) | Event::Code(t) if !in_code_block && t.contains("../") => {
                out.push(format!("{rel}:{line}: {t:?} points outside the repository"));
            }
            _ => {}
        }
    }
    for (dest, line) in dests {
        match local_target(repo, file, &dest) {
            None => {}
            Some(Err(why)) => out.push(format!("{rel}:{line}: {why}")),
            Some(Ok(path)) if !path.exists() => {
                out.push(format!(
                    "{rel}:{line}: {dest} does not exist ({})",
                    path.display()
                ));
            }
            Some(Ok(_)) => {}
        }
    }
    out
}

/// Every Markdown file of the repository (not under target/, node_modules/ or hidden
/// directories).
fn markdown_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_dir() {
            if !(name.starts_with('.') || name == "target" || name == "node_modules") {
                markdown_files(&p, out);
            }
        } else if name.ends_with(".md") {
            out.push(p);
        }
    }
}

fn readme() -> String {
    std::fs::read_to_string(repo().join("README.md")).unwrap()
}

#[test]
fn every_fenced_block_of_the_readme_is_closed() {
    let text = readme();
    assert!(
        fenced_blocks(&text).len() >= 5,
        "the README's code blocks were not found"
    );
    let problems = unclosed_fences(&text);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn every_line_of_the_readme_beginning_with_a_hash_outside_a_fence_is_a_heading() {
    let problems = lost_headings(&readme());
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn no_markdown_file_links_outside_the_repository_or_to_a_missing_file() {
    let repo = repo();
    let mut files = Vec::new();
    markdown_files(&repo, &mut files);
    assert!(
        files
            .iter()
            .any(|f| f.ends_with("web/vendor/uplot-1.6.32/README.md")),
        "{files:?}"
    );
    let problems: Vec<String> = files.iter().flat_map(|f| bad_links(&repo, f)).collect();
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_checks_catch_what_they_are_for() {
    // The README's old defect: a closing fence with text after it does not close.
    let broken = "# a\n\n```toml\nx = 1\n``` Unknown keys are refused.\n\n## b\n";
    assert_eq!(unclosed_fences(broken).len(), 1);
    assert_eq!(lost_headings(broken).len(), 1, "{:?}", lost_headings(broken));
    let fixed = "# a\n\n```toml\nx = 1\n```\nUnknown keys are refused.\n\n## b\n";
    assert!(unclosed_fences(fixed).is_empty() && lost_headings(fixed).is_empty());
    // Links: outside, file:, rooted outside, missing, and the fine ones.
    let repo = repo();
    let file = repo.join("README.md");
    let dir = tempfile::tempdir_in(repo.join("target")).unwrap();
    let md = dir.path().join("t.md");
    std::fs::write(
        &md,
        "[a](../../../etc/passwd) [b](file:///etc/passwd) ![c](/no/such.png) [d](missing.md)\n\
         [e](https://example.org/x) [f](#heading) <a href=\"../../../x\">g</a>\n\
         Read `../shared/notes.md`.\n",
    )
    .unwrap();
    let found = bad_links(&repo, &md);
    assert_eq!(found.len(), 6, "{found:#?}");
    assert!(
        bad_links(&repo, &file)
            .iter()
            .all(|p| !p.contains("web/docs/formation.png"))
    );
}
