#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The README's tour, run as a reader would: the shell blocks marked `<!-- tour … -->` (the tour of
//! "The service" and the operations walk-through), in order, with bash, from a fresh temporary
//! directory (not the repository), against the real binary on a temporary SQLite file on port 0,
//! with `API`, `DRAGFLEET` and `DF` set as the README asks (and the database the tokens are made on). Every command must exit 0: the tour's curl
//! calls use `-fsS`, so an HTTP error fails it.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::process::ServeProcess;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .canonicalize()
        .unwrap()
}

fn readme() -> String {
    std::fs::read_to_string(repo().join("README.md")).unwrap()
}

/// The shell blocks that follow a `<!-- tour` comment, in README order.
fn tour_blocks(text: &str) -> Vec<String> {
    let lines: Vec<&str> = text.lines().collect();
    let mut blocks = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if lines[i].trim_start().starts_with("<!-- tour") {
            assert!(
                lines[i].trim_end().ends_with("-->"),
                "line {}: one-line comment",
                i + 1
            );
            let open = i + 1;
            assert_eq!(
                lines.get(open).map(|l| l.trim_end()),
                Some("```sh"),
                "line {}: a tour marker is followed by a sh block",
                i + 1
            );
            let close = (open + 1..lines.len())
                .find(|&j| lines[j].trim_end() == "```")
                .unwrap_or_else(|| panic!("the tour block at line {} is not closed", open + 1));
            blocks.push(lines[open + 1..close].join("\n"));
            i = close;
        }
        i += 1;
    }
    blocks
}

/// The block's commands: continuation lines joined, comments and blank lines left out.
fn commands(block: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut current = String::new();
    for line in block.lines() {
        let t = line.trim();
        if current.is_empty() && (t.is_empty() || t.starts_with('#')) {
            continue;
        }
        match t.strip_suffix('\\') {
            Some(head) => {
                current.push_str(head);
                current.push(' ');
            }
            None => {
                current.push_str(t);
                out.push(std::mem::take(&mut current));
            }
        }
    }
    out
}

#[test]
fn the_tour_blocks_work_from_any_directory_and_sign_every_request() {
    let text = readme();
    let blocks = tour_blocks(&text);
    assert_eq!(blocks.len(), 2, "the tour and the walk-through are marked");
    // The variables are set once, before the tour, in a block of their own.
    let first = text.find("<!-- tour").unwrap();
    let before = &text[..first];
    for var in ["DRAGFLEET=", "API=", "DF="] {
        assert_eq!(
            before.lines().filter(|l| l.starts_with(var)).count(),
            1,
            "{var} is set once before the tour"
        );
    }
    for block in &blocks {
        for cmd in commands(block) {
            if let Some((var, rest)) = cmd.split_once("=$(") {
                // A token for the tour, from the binary on the server's database.
                assert!(var.chars().all(|c| c.is_ascii_uppercase()), "{cmd}");
                assert!(
                    rest.starts_with(r#"cd "$DRAGFLEET" && "$DF" token create --name "#),
                    "tokens come from `dragfleet token create` in the checkout: {cmd}"
                );
                continue;
            }
            assert!(cmd.starts_with("curl -fsS "), "fail visibly: {cmd}");
            assert!(
                cmd.contains(r#"-H "authorization: Bearer $"#),
                "every request carries a token: {cmd}"
            );
            assert!(
                !cmd.contains("localhost") && !cmd.contains("127.0.0.1"),
                "use $API: {cmd}"
            );
            assert!(cmd.contains("\"$API/api/v1/"), "the URL is \"$API/…\": {cmd}");
            for (i, _) in cmd.match_indices('@') {
                assert!(
                    cmd[i..].starts_with("@\"$DRAGFLEET/"),
                    "files come from the checkout: {cmd}"
                );
            }
            let vars: Vec<&str> = cmd
                .split('$')
                .skip(1)
                .map(|v| {
                    v.split(|c: char| !c.is_ascii_alphanumeric() && c != '_')
                        .next()
                        .unwrap()
                })
                .collect();
            assert!(
                vars.iter()
                    .all(|v| ["API", "DRAGFLEET", "ALICE", "BOB"].contains(v)),
                "only $API, $DRAGFLEET and the tour's tokens: {cmd}"
            );
            if (cmd.contains("/plans\"") || cmd.contains("/command-plans\"")) && cmd.contains("-XPOST") {
                // The tour's element sets are older than the 72 h a plan accepts by default.
                assert!(
                    cmd.contains(r#""accept_stale_tracking": true}'"#)
                        && cmd.contains("content-type: application/json"),
                    "{cmd}"
                );
            }
        }
    }
}

/// bash running a README block: `-e` stops at the first failing command, `-x` shows which. curl's
/// `-fsS` becomes `-sS --fail-with-body` (the same exit code 22 on an HTTP error) so a failure
/// shows the problem the server answered.
fn run_block(block: &str, dir: &Path, api: &str, db_url: &str) -> std::process::Output {
    let script = format!(
        "curl() {{ local a=(); for x in \"$@\"; do [[ $x == -fsS ]] && x=-sS; a+=(\"$x\"); done; \
         command curl --fail-with-body \"${{a[@]}}\"; }}\n{block}\n"
    );
    Command::new("bash")
        .args(["-euo", "pipefail", "-x", "-c", &script])
        .current_dir(dir)
        .env("API", api)
        .env("DRAGFLEET", repo())
        .env("DF", env!("CARGO_BIN_EXE_dragfleet"))
        // The reader's server uses ./dragfleet.db of the checkout; this one a temporary file.
        .env("DRAGFLEET_DATABASE_URL", db_url)
        .output()
        .expect("run bash")
}

#[test]
fn the_readme_tour_runs_from_a_fresh_directory_against_the_real_binary() {
    let db = tempfile::tempdir().unwrap();
    let url = format!("sqlite://{}", db.path().join("tour.db").display());
    // No scheduled jobs: the tour's ids (formation 1, command plan 1) are the tour's own.
    let server = ServeProcess::start(&url, &[("DRAGFLEET_SCHEDULER", "off")]);
    let work = tempfile::tempdir().unwrap();
    assert!(
        !work.path().starts_with(repo()),
        "the tour runs outside the repository"
    );
    let blocks = tour_blocks(&readme());
    assert_eq!(blocks.len(), 2);
    // A reader runs the blocks in one shell: the tokens of the first are set in the second.
    let mut assignments = String::new();
    for (n, block) in blocks.iter().enumerate() {
        let out = run_block(
            &format!("{assignments}{block}"),
            work.path(),
            &server.base_url(),
            &url,
        );
        for cmd in commands(block).into_iter().filter(|c| c.contains("=$(")) {
            assignments.push_str(&cmd);
            assignments.push('\n');
        }
        let trace = String::from_utf8_lossy(&out.stderr);
        let failed = trace
            .lines()
            .rev()
            .find(|l| l.starts_with("+ command curl"))
            .unwrap_or("");
        assert!(
            out.status.success(),
            "tour block {} failed ({}) at\n{failed}\n--- stdout\n{}\n--- stderr\n{trace}",
            n + 1,
            out.status,
            String::from_utf8_lossy(&out.stdout)
        );
    }
    // The walk-through ran to its end: bob approved and exported alice's command plan.
    let audit = server.get_json("/api/v1/audit?subject_kind=command_plan&subject_id=1");
    let actors: Vec<&str> = audit
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|e| e["actor"].as_str())
        .collect();
    assert!(actors.contains(&"alice") && actors.contains(&"bob"), "{audit}");
    let left: Vec<_> = std::fs::read_dir(work.path()).unwrap().collect();
    assert!(left.is_empty(), "the tour wrote {left:?} in its directory");
}
