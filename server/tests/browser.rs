#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The dashboard in a real browser: `dragfleet serve` on a temporary SQLite file, seeded through
//! the HTTP API (satellites, a week of element sets, a formation, a plan, a draft command plan),
//! then `node tests/browser/dashboard.mjs BASE_URL ARTIFACT_DIR SCENARIO` drives Debian's chromium
//! with playwright-core. Screenshots land in `target/browser-artifacts/`.
//!
//! The scenarios need `/usr/bin/chromium` (or `DRAGFLEET_CHROMIUM`), `node`, and `npm ci` in
//! `tests/browser`: they are ignored unless `DRAGFLEET_TEST_BROWSER=1` was set when the tests were
//! built (CI sets it), and then a missing browser fails them.

mod common;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use chrono::{DateTime, Datelike, Timelike, Utc};
use serde_json::{Value, json};

use common::process::ServeProcess;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

/// What the browser test needs, or why it cannot run.
struct Browser {
    node: PathBuf,
    script: PathBuf,
    chromium: PathBuf,
}

fn browser() -> Browser {
    let chromium =
        PathBuf::from(std::env::var("DRAGFLEET_CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into()));
    let node = std::env::var("DRAGFLEET_NODE")
        .map(PathBuf::from)
        .ok()
        .or_else(|| {
            std::env::var_os("PATH").and_then(|paths| {
                std::env::split_paths(&paths)
                    .map(|p| p.join("node"))
                    .find(|p| p.is_file())
            })
        });
    let dir = Path::new(ROOT).join("tests/browser");
    assert!(
        chromium.is_file(),
        "{} not found (apt-get install -y chromium)",
        chromium.display()
    );
    let node = node.expect("node not found on PATH");
    assert!(
        dir.join("node_modules/playwright-core/package.json").is_file(),
        "{}/node_modules has no playwright-core (run npm ci there)",
        dir.display()
    );
    Browser {
        node,
        script: dir.join("dashboard.mjs"),
        chromium,
    }
}

/// The real binary on a temporary SQLite file; queued jobs run within a second.
fn start_server() -> ServeProcess {
    ServeProcess::start_sqlite(&[("DRAGFLEET_SCHEDULER_TICK_MS", "300")])
}

/// TLE checksum: digits summed, '-' counts 1, modulo 10.
fn checksum(line: &str) -> u32 {
    line.chars()
        .take(68)
        .map(|c| match c {
            '0'..='9' => c.to_digit(10).unwrap_or(0),
            '-' => 1,
            _ => 0,
        })
        .sum::<u32>()
        % 10
}

/// A 3LE with the given mean elements at `epoch` (the tour's CubeSat element set as template).
#[allow(clippy::too_many_arguments)]
fn tle(name: &str, norad: u32, epoch: DateTime<Utc>, raan: f64, argp: f64, m: f64, n: f64) -> String {
    let day = f64::from(epoch.ordinal())
        + (f64::from(epoch.num_seconds_from_midnight()) + f64::from(epoch.nanosecond()) * 1e-9) / 86_400.0;
    let epoch_field = format!("{:02}{:012.8}", epoch.year() % 100, day);
    let l1 = format!("1 {norad:05}U 26001A   {epoch_field}  .00010000  00000-0  50000-3 0  999");
    let l2 = format!(
        "2 {norad:05}  51.5000 {:8.4} 0005000 {:8.4} {:8.4} {n:11.8}{:5}",
        raan.rem_euclid(360.0),
        argp.rem_euclid(360.0),
        m.rem_euclid(360.0),
        7
    );
    assert_eq!((l1.len(), l2.len()), (68, 68), "{l1}\n{l2}");
    format!("0 {name}\n{l1}{}\n{l2}{}\n", checksum(&l1), checksum(&l2))
}

/// The seeded formation's CubeSats.
const CUBES: [(&str, u32); 3] = [("CUBE-A", 90_001), ("CUBE-B", 90_002), ("CUBE-C", 90_003)];

/// Two CubeSats the `forms` scenario creates in the browser; their tracking is five days old.
const STALE_CUBES: [(&str, u32); 2] = [("CUBE-D", 90_004), ("CUBE-E", 90_005)];

/// A week of daily element sets for three CubeSats at 440 km, the last one three hours old:
/// CUBE-B 1 km and CUBE-C 2 km below CUBE-A (so they drift ahead in θ), all decaying ~190 m/day,
/// ΔΩ following Δθ by k4 as the linear model has it.
fn week_of_tracking(now: DateTime<Utc>) -> String {
    week_of_tracking_of(now, &CUBES)
}

/// [`week_of_tracking`] for the given satellites, the last element set three hours before `now`.
fn week_of_tracking_of(now: DateTime<Utc>, sats: &[(&str, u32)]) -> String {
    let n_a = 15.420_703_14;
    let dn = 0.003_393_20; // rev/day per km lower
    let ndot = 6.4e-4; // rev/day² from ~190 m/day decay
    let k4 = -2.065e-3;
    let mut out = String::new();
    for k in 0..8 {
        let days_back = 7.0 - f64::from(k) + 0.125;
        let epoch = now - chrono::Duration::seconds((days_back * 86_400.0) as i64);
        let t = 7.0 - days_back + 0.125; // days since the first epoch
        let argp = 90.0 + 3.69 * t;
        let raan_a = 120.0 - 4.91 * t;
        for (i, &(name, norad)) in sats.iter().enumerate() {
            let n0 = n_a + dn * i as f64;
            let m0 = 10.0 + 0.05 * i as f64;
            let m = m0 + 360.0 * (n0 * t + 0.5 * ndot * t * t);
            let dtheta = m - (10.0 + 360.0 * (n_a * t + 0.5 * ndot * t * t));
            out.push_str(&tle(
                name,
                norad,
                epoch,
                raan_a + k4 * dtheta,
                argp,
                m,
                n0 + ndot * t,
            ));
        }
    }
    out
}

/// The service account the seeding writes as (every write names one).
const SEEDER: &str = "seeder";

/// The people who sign in through the dashboard's form (name, role), all with [`PASSWORD`]:
/// alice drafts command plans, bob approves and exports them, dana only looks, ada administers.
const PEOPLE: [(&str, &str); 4] = [
    ("alice", "operator"),
    ("bob", "approver"),
    ("dana", "viewer"),
    ("ada", "admin"),
];

/// Every person's password in the browser test.
const PASSWORD: &str = "correct horse battery staple";

/// Create [`PEOPLE`] with `dragfleet account create --password-stdin`, as an administrator
/// would, before anything else names them (a bearer token for an unknown name makes an admin).
fn create_people(server: &ServeProcess) {
    for (name, role) in PEOPLE {
        let mut child = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
            .args([
                "account",
                "create",
                "--name",
                name,
                "--role",
                role,
                "--password-stdin",
                "--database-url",
                &server.db_url,
            ])
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        child
            .stdin
            .take()
            .unwrap()
            .write_all(format!("{PASSWORD}\n").as_bytes())
            .unwrap();
        let out = child.wait_with_output().unwrap();
        assert!(
            out.status.success(),
            "account create {name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// Seed the server: satellites, tracking, a formation; plan #1 from now with command plan #1
/// (drafted by alice, approved and exported by bob: on board); plan #2 from the next command
/// window with command plan #2 (approved by bob, waiting for uplink) and command plan #3, a draft
/// by alice. alice and bob act with tokens of their own accounts ([`create_people`] first).
fn seed(server: &ServeProcess) {
    let cubesat = |name: &str, norad: u32| json!({"name": name, "norad_id": norad, "mass_kg": 1.5, "drag_coefficient": 2.2, "area_high_m2": 0.075, "area_low_m2": 0.015});
    let mut ids = Vec::new();
    for (name, norad) in CUBES {
        let s = server.json(
            "POST",
            "/api/v1/satellites",
            Some(SEEDER),
            &cubesat(name, norad),
            201,
        );
        ids.push(s["id"].as_i64().unwrap());
    }
    // The ISS has no tracking yet: the upload test sends its element set through the form.
    let iss = json!({"name": "ISS (ZARYA)", "norad_id": 25544, "mass_kg": 420000, "drag_coefficient": 2.2, "area_high_m2": 2000, "area_low_m2": 1000});
    server.json("POST", "/api/v1/satellites", Some(SEEDER), &iss, 201);
    let (s, body) = server.request(
        "POST",
        "/api/v1/tracking?source=browser-test",
        &[
            ("Content-Type", "text/plain"),
            ("Authorization", &server.bearer(SEEDER)),
        ],
        &week_of_tracking(Utc::now()),
    );
    assert_eq!(s, 200, "{body}");
    let report: Value = serde_json::from_str(&body).unwrap();
    assert_eq!(report["accepted"], 24, "{report}");
    // The scheduler runs in the server: its slots are put half a day (re-plan) and days (command
    // plan) away, so only the jobs a scenario queues run during the test.
    let now = Utc::now();
    let replan_at = (now + chrono::Duration::hours(12)).format("%H:00").to_string();
    let weekday = (now + chrono::Duration::days(3))
        .format("%A")
        .to_string()
        .to_lowercase();
    let formation = json!({
        "name": "iss-line", "chief_id": ids[0],
        "members": [{"satellite_id": ids[1], "dtheta_f_deg": 0.0, "l": 1}, {"satellite_id": ids[2], "dtheta_f_deg": 0.0, "l": 2}],
        "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1500,
        "replan_at_utc": replan_at, "command_plan_weekday": weekday, "command_plan_at_utc": "12:00"
    });
    let f = server.json("POST", "/api/v1/formations", Some(SEEDER), &formation, 201);
    let fid = f["id"].as_i64().unwrap();
    let plan = |start: &str| {
        let p = server.json(
            "POST",
            &format!("/api/v1/formations/{fid}/plans"),
            Some(SEEDER),
            &json!({"start": start}),
            201,
        );
        assert_eq!(p["result"]["status"], "solved", "{p}");
        p["id"].as_i64().unwrap()
    };
    let command_plan = |plan_id: i64, days: u32| {
        let cp = server.json(
            "POST",
            &format!("/api/v1/formations/{fid}/command-plans"),
            Some("alice"),
            &json!({"plan_id": plan_id, "days": days}),
            201,
        );
        assert_eq!(cp["state"], "draft", "{cp}");
        cp["id"].as_i64().unwrap()
    };
    let act = |path: String| {
        let (s, body) = server.request("POST", &path, &[("Authorization", &server.bearer("bob"))], "");
        assert_eq!(s, 200, "POST {path}: {body}");
    };
    // On board: command plan #1, from now, two weeks (the plan's first switches, about ten days
    // in, are on it).
    let p1 = plan("now");
    let on_board = command_plan(p1, 14);
    act(format!("/api/v1/command-plans/{on_board}/approve"));
    act(format!("/api/v1/command-plans/{on_board}/export?format=json"));
    // Waiting for uplink: command plan #2, from the next command window; #3 a draft by alice.
    let p2 = plan("next_command_window");
    let waiting = command_plan(p2, 7);
    act(format!("/api/v1/command-plans/{waiting}/approve"));
    command_plan(p2, 7);
}

/// Element sets of the satellites the `forms` scenario creates, five days old (stale: the
/// service's limit is 72 h), written for the browser to upload.
fn stale_tracking_file(artifacts: &Path) -> PathBuf {
    let path = artifacts.join("stale-cubes.tle");
    let text = week_of_tracking_of(Utc::now() - chrono::Duration::days(5), &STALE_CUBES);
    std::fs::write(&path, text).unwrap();
    path
}

/// [`STALE_CUBES`] on the seeded server, with tracking past the rule file's limits: CUBE-D's
/// latest element set five days old (past the 72 h limit: DragfleetTrackingTooOldToPlan, a page),
/// CUBE-E's 60 h old (past the limit less a day, 48 h: DragfleetTrackingStale, a warning).
fn seed_stale_satellites(server: &ServeProcess) {
    let now = Utc::now();
    // The last element set of week_of_tracking_of is three hours before the instant given.
    for ((name, norad), last_age_h) in STALE_CUBES.into_iter().zip([5 * 24 + 3, 60]) {
        let s = json!({"name": name, "norad_id": norad, "mass_kg": 1.5, "drag_coefficient": 2.2, "area_high_m2": 0.075, "area_low_m2": 0.015});
        server.json("POST", "/api/v1/satellites", Some(SEEDER), &s, 201);
        let text = week_of_tracking_of(now - chrono::Duration::hours(last_age_h - 3), &[(name, norad)]);
        let (status, body) = server.request(
            "POST",
            "/api/v1/tracking?source=browser-test",
            &[
                ("Content-Type", "text/plain"),
                ("Authorization", &server.bearer(SEEDER)),
            ],
            &text,
        );
        assert_eq!(status, 200, "{body}");
    }
}

/// Start a seeded server and run one scenario of the browser script against it.
fn run(scenario: &str) {
    run_on(scenario, true);
}

/// Run one scenario against a fresh server, seeded or empty.
fn run_on(scenario: &str, seeded: bool) {
    run_with(scenario, seeded, |_| {});
}

/// Run one scenario against a fresh server, seeded or empty, then given `more`.
fn run_with(scenario: &str, seeded: bool, more: impl FnOnce(&ServeProcess)) {
    let b = browser();
    let started = Instant::now();
    let server = start_server();
    create_people(&server);
    if seeded {
        seed(&server);
    }
    more(&server);
    let artifacts = Path::new(ROOT).join("target/browser-artifacts");
    std::fs::create_dir_all(&artifacts).unwrap();
    let mut child = Command::new(&b.node)
        .arg(&b.script)
        .arg(server.base_url())
        .arg(&artifacts)
        .arg(scenario)
        .env("DRAGFLEET_CHROMIUM", &b.chromium)
        .env("DRAGFLEET_STALE_TLE", stale_tracking_file(&artifacts))
        .env("DRAGFLEET_TEST_PASSWORD", PASSWORD)
        .env("DRAGFLEET_TEST_SEEDER_AUTH", server.bearer(SEEDER))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Read both pipes while waiting, so a chatty script never blocks on a full pipe.
    let drain = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut s = String::new();
            let _ = r.read_to_string(&mut s);
            s
        })
    };
    let out = drain(Box::new(child.stdout.take().unwrap()));
    let err = drain(Box::new(child.stderr.take().unwrap()));
    let deadline = Instant::now() + Duration::from_secs(240);
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let (out, err) = (out.join().unwrap(), err.join().unwrap());
    println!("{out}");
    eprintln!("{err}");
    let status =
        status.unwrap_or_else(|| panic!("the browser scenario {scenario} took over 240 s\n{out}\n{err}"));
    assert!(
        status.success(),
        "browser scenario {scenario} failed ({status}):\n{out}\n{err}"
    );
    println!(
        "browser scenario {scenario}: {:.1} s with seeding",
        started.elapsed().as_secs_f64()
    );
    drop(server);
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn every_page_loads_without_console_errors_and_is_saved_as_a_screenshot() {
    run("pages");
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn a_tle_uploaded_through_the_form_is_counted_in_the_report() {
    run("upload");
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn a_command_plan_drafted_by_an_operator_is_approved_and_exported_by_an_approver_after_signing_in_through_the_form()
 {
    run("approve");
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn a_re_plan_queued_on_the_jobs_page_runs_and_its_outcome_is_listed() {
    run("jobs");
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn api_errors_reach_the_operator_in_words() {
    run("errors");
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn on_an_empty_fleet_satellites_and_a_formation_are_created_and_edited_in_the_browser_with_the_servers_field_errors_and_live_feasibility()
 {
    run_on("forms", false);
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn the_formation_editor_re_plans_the_whole_formation_as_a_target_changes_and_saves_nothing() {
    run("livePlan");
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn the_formation_editor_gives_crossed_slots_back_to_the_members_that_reach_them_soonest() {
    run("slots");
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn a_plan_from_stale_tracking_is_refused_until_the_operator_accepts_it_and_no_green_badge_sits_beside_the_staleness()
 {
    run_on("stale", false);
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn the_week_view_shows_every_satellites_commanded_attitude_the_plan_on_board_the_one_waiting_and_the_next_switch()
 {
    run("week");
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn chart_axes_stay_readable_at_every_zoom_and_the_hover_legend_shows_only_real_samples() {
    run("charts");
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn an_admin_manages_accounts_and_tokens_on_the_accounts_page() {
    run_on("accounts", false);
}

#[test]
#[cfg_attr(
    not(dragfleet_browser),
    ignore = "needs chromium and tests/browser/node_modules: set DRAGFLEET_TEST_BROWSER=1 when building the tests"
)]
fn stale_tracking_raises_the_alarm_banner_on_every_page_and_an_operators_acknowledgement_with_a_comment_is_shown_and_audited()
 {
    run_with("alarms", true, seed_stale_satellites);
}

/// A response's header value (case-insensitive name), from the raw head.
fn header(raw_head: &str, name: &str) -> Option<String> {
    raw_head.lines().find_map(|l| {
        let (k, v) = l.split_once(':')?;
        k.trim().eq_ignore_ascii_case(name).then(|| v.trim().to_owned())
    })
}

#[test]
fn the_dashboard_is_served_from_the_binary_with_content_types_etags_and_a_content_security_policy() {
    let server = start_server();
    let head = |path: &str, extra: &[(&str, &str)]| server.exchange("GET", path, extra, "").1;
    let index = head("/", &[]);
    assert!(index.starts_with("HTTP/1.1 200"), "{index}");
    assert_eq!(
        header(&index, "content-type").as_deref(),
        Some("text/html; charset=utf-8")
    );
    assert!(header(&index, "content-security-policy").is_some_and(|v| v.contains("default-src 'self'")));
    let etag = header(&index, "etag").unwrap();
    let again = head("/", &[("If-None-Match", &etag)]);
    assert!(again.starts_with("HTTP/1.1 304"), "{again}");
    let js = head("/ui/js/main.js", &[]);
    assert_eq!(
        header(&js, "content-type").as_deref(),
        Some("text/javascript; charset=utf-8")
    );
    assert_eq!(header(&js, "cache-control").as_deref(), Some("no-cache"));
    let lib = head("/ui/vendor/uplot-1.6.32/uPlot.iife.min.js", &[]);
    assert_eq!(
        header(&lib, "cache-control").as_deref(),
        Some("public, max-age=31536000, immutable")
    );
    let (s, body) = server.request("GET", "/ui/../Cargo.toml", &[], "");
    assert_eq!(s, 404, "{body}");
    let (s, body) = server.request("GET", "/ui/nothing.js", &[], "");
    assert!(
        s == 404 && body.contains("urn:dragfleet:problem:not-found"),
        "{body}"
    );
}

#[test]
fn generated_element_sets_have_valid_checksums() {
    let text = week_of_tracking(Utc::now());
    for line in text.lines().filter(|l| l.starts_with('1') || l.starts_with('2')) {
        assert_eq!(line.len(), 69, "{line}");
        assert_eq!(line[68..].parse::<u32>().unwrap(), checksum(line), "{line}");
    }
    // The tour's file, for the checksum itself.
    let cubes = std::fs::read_to_string(Path::new(ROOT).join("scenarios/data/cubes.tle")).unwrap();
    for line in cubes.lines().filter(|l| l.starts_with('1') || l.starts_with('2')) {
        assert_eq!(line[68..].parse::<u32>().unwrap(), checksum(line), "{line}");
    }
}
