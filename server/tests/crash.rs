#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Crash safety (issue 12): the real `dragfleet serve` killed with SIGKILL, then started again on
//! the same database.
//! - During a bulk ingest, every record whose request was acknowledged is there after the restart,
//!   and every batch is there whole or not at all (one transaction per request).
//! - During a planning job, no plan is visible after the kill, and the job runs again once its
//!   lease expires, to exactly one plan.
//!
//! On SQLite always, on PostgreSQL when DRAGFLEET_TEST_POSTGRES_URL was set at build time.

mod common;

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use common::postgres_database;
use common::process::ServeProcess;
use common::world::{R0, gps};

/// The service clock's start; the tracking epochs lie in the two days before it.
const CLOCK: &str = "2027-01-04T12:00:00Z";
/// Records per upload.
const BATCH: usize = 40;

/// The real server on `url`, its clock at CLOCK, ticking fast, with jobs leased for `lease_s`.
fn start(url: &str, lease_s: &str) -> ServeProcess {
    ServeProcess::start(
        url,
        &[
            ("DRAGFLEET_CLOCK_START", CLOCK),
            ("DRAGFLEET_SCHEDULER_TICK_MS", "100"),
            ("DRAGFLEET_JOB_LEASE_S", lease_s),
        ],
    )
}

/// The instant `s` seconds after the clock's start, ISO 8601 UTC to the second.
fn iso(s: i64) -> String {
    let t = chrono::DateTime::parse_from_rfc3339(CLOCK).unwrap() + chrono::Duration::seconds(s);
    t.with_timezone(&chrono::Utc)
        .format("%Y-%m-%dT%H:%M:%SZ")
        .to_string()
}

fn satellite(s: &ServeProcess, name: &str, norad: i64) -> i64 {
    let v = s.json(
        "POST",
        "/api/v1/satellites",
        Some("alice"),
        &json!({"name": name, "norad_id": norad, "mass_kg": 1.5, "drag_coefficient": 2.2,
                "area_high_m2": 0.075, "area_low_m2": 0.015}),
        201,
    );
    v["id"].as_i64().unwrap()
}

/// One upload over a fresh connection; None when the server went away before answering.
fn upload(addr: &str, bearer: &str, body: &str) -> Option<u16> {
    use std::io::{Read, Write};
    let mut s = std::net::TcpStream::connect(addr).ok()?;
    let head = format!(
        "POST /api/v1/tracking?format=gps HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nAuthorization: {bearer}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    );
    s.write_all(head.as_bytes()).ok()?;
    s.write_all(body.as_bytes()).ok()?;
    let mut resp = Vec::new();
    s.read_to_end(&mut resp).ok()?;
    let text = String::from_utf8_lossy(&resp);
    text.split_whitespace().nth(1)?.parse().ok()
}

fn acknowledged_uploads_survive_a_kill_whole(url: &str) {
    let server = start(url, "300");
    let sat = satellite(&server, "bulk", 71001);
    // Batch k holds the epochs k·BATCH .. (k+1)·BATCH − 1 (10 s apart, the last two days).
    let epoch = |n: usize| iso(-2 * 86_400 + 10 * n as i64);
    let acked: Arc<Mutex<Vec<usize>>> = Arc::default();
    let stop = Arc::new(AtomicBool::new(false));
    let writers: Vec<_> = (0..2)
        .map(|w| {
            let (addr, acked, stop) = (server.addr.clone(), acked.clone(), stop.clone());
            let bearer = server.bearer("alice");
            std::thread::spawn(move || {
                let mut k = w;
                while !stop.load(Ordering::Relaxed) && k < 400 {
                    let states: Vec<Value> = (k * BATCH..(k + 1) * BATCH)
                        .map(|n| gps(71001, &epoch(n), R0, n as f64 * 0.01))
                        .collect();
                    match upload(&addr, &bearer, &json!({ "states": states }).to_string()) {
                        Some(200) => acked.lock().unwrap().push(k),
                        Some(other) => panic!("upload {k}: HTTP {other}"),
                        None => break,
                    }
                    k += 2;
                }
            })
        })
        .collect();
    // Kill mid-stream, once a few uploads are in.
    let t0 = Instant::now();
    while acked.lock().unwrap().len() < 20 && t0.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(20));
    }
    let mut server = server;
    server.kill();
    stop.store(true, Ordering::Relaxed);
    for w in writers {
        w.join().unwrap();
    }
    let acked = acked.lock().unwrap().clone();
    assert!(acked.len() >= 20, "only {} uploads before the kill", acked.len());

    let server = start(url, "300");
    let states = server.get_json(&format!(
        "/api/v1/satellites/{sat}/states?from={}&to={}",
        epoch(0),
        epoch(400 * BATCH)
    ));
    let mut per_batch: BTreeMap<usize, usize> = BTreeMap::new();
    for s in states.as_array().unwrap() {
        let e = chrono::DateTime::parse_from_rfc3339(s["epoch"].as_str().unwrap()).unwrap();
        let first = chrono::DateTime::parse_from_rfc3339(&epoch(0)).unwrap();
        let n = usize::try_from((e - first).num_seconds() / 10).unwrap();
        *per_batch.entry(n / BATCH).or_default() += 1;
    }
    for k in &acked {
        assert_eq!(
            per_batch.get(k),
            Some(&BATCH),
            "acknowledged upload {k} after the restart"
        );
    }
    for (k, n) in &per_batch {
        assert_eq!(*n, BATCH, "upload {k} is there in part ({n} of {BATCH} records)");
    }
    eprintln!(
        "SIGKILL during ingest: {} uploads acknowledged, {} whole after the restart (an upload in flight may land whole), none in part",
        acked.len(),
        per_batch.len()
    );
}

fn a_planning_job_killed_mid_solve_leaves_no_plan_and_runs_again(url: &str) {
    let server = start(url, "4");
    let ids: Vec<i64> = (0..3)
        .map(|k| satellite(&server, &format!("sat-{k}"), 72001 + k))
        .collect();
    let states: Vec<Value> = (0..3)
        .map(|k| gps(72001 + k, &iso(-600), R0 - 100.0 * k as f64, 0.0))
        .collect();
    let (s, body) = server.request(
        "POST",
        "/api/v1/tracking?format=gps",
        &[
            ("Content-Type", "application/json"),
            ("Authorization", &server.bearer("alice")),
        ],
        &json!({ "states": states }).to_string(),
    );
    assert_eq!(s, 200, "{body}");
    // A long horizon, so the solve takes long enough to be killed in.
    let f = server.json(
        "POST",
        "/api/v1/formations",
        Some("alice"),
        &json!({"name": "long", "chief_id": ids[0],
                "members": [{"satellite_id": ids[1], "l": 1}, {"satellite_id": ids[2], "l": 2}],
                "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 2000}),
        201,
    );
    let fid = f["id"].as_i64().unwrap();
    let job = server.json(
        "POST",
        "/api/v1/jobs",
        Some("alice"),
        &json!({"formation_id": fid, "kind": "replan"}),
        202,
    );
    let jid = job["id"].as_i64().unwrap();
    let job_of = |s: &ServeProcess| {
        s.get_json(&format!("/api/v1/jobs?formation_id={fid}"))
            .as_array()
            .unwrap()
            .iter()
            .find(|j| j["id"].as_i64() == Some(jid))
            .cloned()
            .unwrap()
    };
    let state = |s: &ServeProcess| job_of(s)["state"].as_str().unwrap().to_owned();
    let t0 = Instant::now();
    while state(&server) != "running" {
        assert!(t0.elapsed() < Duration::from_secs(60), "the job never ran");
        std::thread::sleep(Duration::from_millis(20));
    }
    let mut server = server;
    server.kill();
    // Started again with the scheduler off: nothing can run, so what is seen is what the kill left.
    let pairs = [("DRAGFLEET_CLOCK_START", CLOCK), ("DRAGFLEET_SCHEDULER", "off")];
    let frozen = ServeProcess::start(url, &pairs);
    let plans = frozen.get_json(&format!("/api/v1/formations/{fid}/plans"));
    assert_eq!(
        plans.as_array().unwrap().len(),
        0,
        "a plan after the kill: {plans}"
    );
    drop(frozen);
    // With the scheduler on, the job's lease (4 s) runs out and it runs again.
    let server = start(url, "4");
    let t0 = Instant::now();
    while state(&server) != "succeeded" {
        assert!(
            t0.elapsed() < Duration::from_secs(180),
            "the job did not run again: {}",
            job_of(&server)
        );
        std::thread::sleep(Duration::from_millis(200));
    }
    let job = job_of(&server);
    assert_eq!(job["attempts"].as_i64(), Some(2), "{job}");
    let plans = server.get_json(&format!("/api/v1/formations/{fid}/plans"));
    assert_eq!(plans.as_array().unwrap().len(), 1, "{plans}");
}

fn sqlite_url(dir: &tempfile::TempDir) -> String {
    format!("sqlite://{}", dir.path().join("dragfleet.db").display())
}

#[test]
fn on_sqlite_acknowledged_uploads_survive_a_sigkill_whole() {
    let dir = tempfile::tempdir().unwrap();
    acknowledged_uploads_survive_a_kill_whole(&sqlite_url(&dir));
}

#[test]
fn on_sqlite_a_planning_job_killed_mid_solve_leaves_no_plan_and_runs_again() {
    let dir = tempfile::tempdir().unwrap();
    a_planning_job_killed_mid_solve_leaves_no_plan_and_runs_again(&sqlite_url(&dir));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[cfg_attr(
    not(dragfleet_postgres),
    ignore = "needs DRAGFLEET_TEST_POSTGRES_URL at build time"
)]
async fn on_postgres_acknowledged_uploads_survive_a_sigkill_whole() {
    let (url, _guard) = postgres_database().await;
    tokio::task::spawn_blocking(move || acknowledged_uploads_survive_a_kill_whole(&url))
        .await
        .unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[cfg_attr(
    not(dragfleet_postgres),
    ignore = "needs DRAGFLEET_TEST_POSTGRES_URL at build time"
)]
async fn on_postgres_a_planning_job_killed_mid_solve_leaves_no_plan_and_runs_again() {
    let (url, _guard) = postgres_database().await;
    tokio::task::spawn_blocking(move || a_planning_job_killed_mid_solve_leaves_no_plan_and_runs_again(&url))
        .await
        .unwrap();
}
