#![allow(clippy::unwrap_used, clippy::expect_used)]
// The gauges asserted exactly are counts, flags and values that pass through unchanged (whole
// microseconds as seconds, stored departures): any difference is a bug, not rounding.
#![allow(clippy::float_cmp)]
//! The state gauges of `/metrics` over HTTP on both backends: tracking age per satellite, the
//! drift flag and its departure, jobs by state with the overdue and unmade-good failures, the
//! command plan on board and the next uplink, the newest plan's solve time; every line of the
//! exposition read by a strict reader of the text format (`common/prom.rs`).

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::json;

use common::Client;
use common::prom::{Exposition, parse};
use common::world::{E0, at, cubesat, fail_at, seeder, world};
use dragfleet::model::Epoch;
use dragfleet::model::account::Role;
use dragfleet::model::audit::{AuditDetail, NewAudit, SubjectKind};
use dragfleet::model::drift::DriftFlag;
use dragfleet::model::job::{JobKind, JobReason, NewJob};
use dragfleet::ops::{Context, ManualClock};
use dragfleet::scheduler::{Scheduler, SchedulerSettings};
use dragfleet::storage::Storage;

/// Hours after the world's start (E0, the tracking epoch).
fn e0_plus_h(hours: f64) -> Epoch {
    at(E0).plus_seconds(hours * 3600.0)
}

/// Unix seconds of an ISO instant, by the calendar (chrono, not the service's Epoch).
fn unix_s(iso: &str) -> f64 {
    chrono::DateTime::parse_from_rfc3339(iso)
        .unwrap()
        .timestamp_micros() as f64
        / 1e6
}

/// The exposition as a viewer scrapes it.
async fn scrape(c: &Client) -> (String, Exposition) {
    let (s, ct, text) = c
        .as_role("prometheus", Role::Viewer)
        .request("GET", "/metrics", &[], None)
        .await;
    assert_eq!(s, StatusCode::OK, "{text}");
    assert!(ct.starts_with("text/plain"), "{ct}");
    let e = parse(&text).unwrap_or_else(|err| panic!("{err}\n{text}"));
    (text, e)
}

/// A job of the formation enqueued at `t` (its run_after is then `t`).
async fn enqueue(store: &Arc<dyn Storage>, formation_id: i64, kind: JobKind, t: Epoch) -> i64 {
    let job = NewJob {
        formation_id,
        kind,
        slot: t,
        reason: JobReason::Manual,
        max_attempts: 3,
    };
    store.enqueue_job(&job, t).await.unwrap().unwrap().id
}

async fn the_state_gauges_follow_tracking_drift_jobs_and_command_plans(store: Arc<dyn Storage>) {
    // A formation name with the three characters the text format escapes but one (a line feed
    // is refused by the name check).
    let w = world(store.clone(), json!({"name": "m \"q\" \\ x"})).await;
    let formation = "pair-m \"q\" \\ x";
    let c = Client::new(&w.ctx);
    let (s, v) = c.post_json("/api/v1/satellites", &cubesat("cube-c", 70003)).await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    let fid = w.formation;

    // E0 + 1 h: a re-plan that fails for good.
    w.clock.set(&e0_plus_h(1.0));
    let j1 = enqueue(&store, fid, JobKind::Replan, e0_plus_h(1.0)).await;
    fail_at(&store, j1, e0_plus_h(1.0)).await;

    // E0 + 2 h: a re-plan that succeeds (the scheduler runs it): the newest plan, from now.
    w.clock.set(&e0_plus_h(2.0));
    enqueue(&store, fid, JobKind::Replan, e0_plus_h(2.0)).await;
    let sched = Scheduler::new(w.ctx.clone(), "worker", SchedulerSettings::default());
    let ran = sched.run_next().await.unwrap().unwrap();
    let (s, jobs) = c.get(&format!("/api/v1/jobs?formation_id={fid}")).await;
    assert_eq!(s, StatusCode::OK, "{jobs}");
    let plan_id = jobs
        .as_array()
        .unwrap()
        .iter()
        .find(|j| j["id"] == json!(ran.id))
        .unwrap()["plan_id"]
        .as_i64()
        .expect("the re-plan stored a plan");
    // Two one-day command plans from it, in its first orbit (93 min at 440 km): the first
    // exported (on board from E0 + 2 h 10 min for a day), the second approved and waiting from
    // E0 + 2 h 20 min.
    let path = format!("/api/v1/formations/{fid}/command-plans");
    let (on_board_start, waiting_start) = ("2027-01-03T14:10:00Z", "2027-01-03T14:20:00Z");
    // The first is exported before the second is approved (an approval replaces an approved
    // plan not yet exported).
    for (k, start) in [on_board_start, waiting_start].into_iter().enumerate() {
        let (s, cp) = c
            .post_as(
                "alice",
                &path,
                &json!({"days": 1, "plan_id": plan_id, "start": start}),
            )
            .await;
        assert_eq!(s, StatusCode::CREATED, "{cp}");
        let id = cp["id"].as_i64().unwrap();
        let (s, v) = c
            .post_as("bob", &format!("/api/v1/command-plans/{id}/approve"), &json!({}))
            .await;
        assert_eq!(s, StatusCode::OK, "{v}");
        if k == 0 {
            let (s, _, body) = c
                .as_user("bob")
                .request(
                    "POST",
                    &format!("/api/v1/command-plans/{id}/export?format=json"),
                    &[],
                    None,
                )
                .await;
            assert_eq!(s, StatusCode::OK, "{body}");
        }
    }

    // E0 + 3 h: a command-plan job that fails for good (no command-plan job ever succeeded).
    w.clock.set(&e0_plus_h(3.0));
    let j3 = enqueue(&store, fid, JobKind::CommandPlan, e0_plus_h(3.0)).await;
    fail_at(&store, j3, e0_plus_h(3.0)).await;
    // Queued and not run: a re-plan due 20 min before the scrape (past the 15 min grace) and a
    // command plan due 5 min before it (within it).
    enqueue(&store, fid, JobKind::Replan, e0_plus_h(5.0).plus_seconds(-1200.0)).await;
    enqueue(
        &store,
        fid,
        JobKind::CommandPlan,
        e0_plus_h(5.0).plus_seconds(-300.0),
    )
    .await;
    // The drift watch's flag, as it stores one: Δθ 0.75° off against 0.5° (1.5 thresholds),
    // Δa −100 m against 200 m (0.5).
    let flag = DriftFlag {
        detected_at: e0_plus_h(3.0),
        satellite_id: w.ids.1,
        tracking_epoch: at(E0),
        dtheta_departure_deg: 0.75,
        da_departure_m: -100.0,
        drift_dtheta_deg: 0.5,
        drift_da_m: 200.0,
        plan_id,
        command_plan_id: None,
        replan_job_id: None,
        conjunction: None,
    };
    let audit = NewAudit {
        actor: seeder().as_str().to_owned(),
        subject_kind: SubjectKind::Formation,
        subject_id: fid,
        detail: AuditDetail::FormationDrift(flag.clone()),
    };
    store
        .set_drift(fid, Some(&flag), &audit, e0_plus_h(3.0))
        .await
        .unwrap();

    // The scrape, at E0 + 5 h.
    w.clock.set(&e0_plus_h(5.0));
    let (text, e) = scrape(&c).await;
    let fl = [("formation", formation), ("formation_id", &*fid.to_string())];
    let fl: Vec<(&str, &str)> = fl.to_vec();

    // Tracking at E0, the clock 5 h on: 18,000 s, exact (both instants whole µs; 1 µs allowed).
    for (name, norad) in [("cube-a", "70001"), ("cube-b", "70002")] {
        let age = e.value(
            "dragfleet_satellite_tracking_age_seconds",
            &[("satellite", name), ("norad_id", norad)],
        );
        assert!((age - 18_000.0).abs() <= 1e-6, "{name}: {age}");
    }
    assert!(
        e.find(
            "dragfleet_satellite_tracking_age_seconds",
            &[("satellite", "cube-c")]
        )
        .is_empty(),
        "a satellite without tracking has no age: {text}"
    );
    // The service's default limit, 72 h.
    assert_eq!(
        e.value("dragfleet_tracking_age_limit_seconds", &[]),
        72.0 * 3600.0
    );

    // The flag as set: raised, 1.5 thresholds (max(0.75/0.5, 100/200)), the departures as stored.
    assert_eq!(e.value("dragfleet_formation_drift_flag", &fl), 1.0);
    assert!((e.value("dragfleet_formation_drift_departure_ratio", &fl) - 1.5).abs() < 1e-12);
    assert_eq!(
        e.value("dragfleet_formation_drift_dtheta_departure_degrees", &fl),
        0.75
    );
    assert_eq!(
        e.value("dragfleet_formation_drift_da_departure_meters", &fl),
        -100.0
    );

    // Jobs, from the sequence above.
    let jobs = |kind: &str, state: &str| {
        let mut l = fl.clone();
        l.extend([("kind", kind), ("state", state)]);
        e.value("dragfleet_jobs", &l)
    };
    for (kind, state, n) in [
        ("replan", "queued", 1.0),
        ("replan", "running", 0.0),
        ("replan", "succeeded", 1.0),
        ("replan", "failed", 1.0),
        ("command_plan", "queued", 1.0),
        ("command_plan", "running", 0.0),
        ("command_plan", "succeeded", 0.0),
        ("command_plan", "failed", 1.0),
    ] {
        assert_eq!(jobs(kind, state), n, "{kind} {state}: {text}");
    }
    let per_kind = |name: &str, kind: &str| {
        let mut l = fl.clone();
        l.push(("kind", kind));
        e.value(name, &l)
    };
    assert_eq!(per_kind("dragfleet_jobs_overdue", "replan"), 1.0);
    assert_eq!(per_kind("dragfleet_jobs_overdue", "command_plan"), 0.0);
    // The re-plan's failure was made good an hour later; the command plan's never was.
    assert_eq!(per_kind("dragfleet_jobs_failed_since_success", "replan"), 0.0);
    assert_eq!(
        per_kind("dragfleet_jobs_failed_since_success", "command_plan"),
        1.0
    );

    // On board: from E0 + 2 h 10 min for one day (no leap second in January 2027); the waiting
    // plan starts earlier than that ends, so the uplink is due at its start.
    assert_eq!(
        e.value("dragfleet_formation_command_plan_end_timestamp_seconds", &fl),
        unix_s(on_board_start) + 86_400.0
    );
    assert_eq!(
        e.value("dragfleet_formation_next_uplink_due_timestamp_seconds", &fl),
        unix_s(waiting_start)
    );

    // The newest plan's solver time as the plan records it (ms in the document, s here).
    let (s, plan) = c.get(&format!("/api/v1/plans/{plan_id}")).await;
    assert_eq!(s, StatusCode::OK, "{plan}");
    let ms = plan["result"]["solve_time_ms"].as_f64().unwrap();
    assert!((e.value("dragfleet_formation_plan_solve_seconds", &fl) - ms / 1e3).abs() <= 1e-12 * ms.max(1.0));
    // And how many pairs it brings too close, as the plan records it.
    let close = plan["result"]["pairs_too_close"].as_f64().unwrap();
    assert_eq!(e.value("dragfleet_formation_plan_pairs_too_close", &fl), close);
    assert_eq!(e.value("dragfleet_state_readable", &[]), 1.0);
}

async fn a_formation_without_plans_or_command_plans_has_no_such_series(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "bare"})).await;
    let c = Client::new(&w.ctx);
    let (text, e) = scrape(&c).await;
    let fl = [("formation", "pair-bare")];
    assert_eq!(e.value("dragfleet_formation_drift_flag", &fl), 0.0);
    for name in [
        "dragfleet_formation_drift_departure_ratio",
        "dragfleet_formation_command_plan_end_timestamp_seconds",
        "dragfleet_formation_next_uplink_due_timestamp_seconds",
        "dragfleet_formation_plan_solve_seconds",
        "dragfleet_formation_plan_pairs_too_close",
    ] {
        assert!(e.find(name, &fl).is_empty(), "{name}: {text}");
        // Declared all the same, so that a rule over it names something real.
        assert_eq!(e.types.get(name).map(String::as_str), Some("gauge"), "{name}");
    }
    // No job yet: every kind and state reads 0, none absent.
    assert_eq!(e.find("dragfleet_jobs", &fl).len(), 2 * 4, "{text}");
    assert!(e.find("dragfleet_jobs", &fl).iter().all(|s| s.value == 0.0));
}

async fn an_empty_service_scrapes_as_valid_text(store: Arc<dyn Storage>) {
    let ctx = Context::new(store).with_clock(Arc::new(ManualClock::new(&at(E0))));
    let (text, e) = scrape(&Client::new(&ctx)).await;
    assert!(
        e.samples
            .iter()
            .all(|s| !s.name.starts_with("dragfleet_satellite")),
        "{text}"
    );
    assert_eq!(e.value("dragfleet_state_readable", &[]), 1.0);
    // Every family has its HELP.
    for name in e.types.keys() {
        assert!(
            e.helps.get(name).is_some_and(|h| !h.is_empty()),
            "{name} has no HELP"
        );
    }
}

/// SQLite only: a table renamed behind the store's back is a database failure that needs no
/// server to stop (the PostgreSQL path is the same code).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_database_that_fails_the_scrape_leaves_the_counters_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let url = format!("sqlite://{}", dir.path().join("t.db").display());
    let store = dragfleet::storage::SqliteStore::connect(&url).await.unwrap();
    store.migrate().await.unwrap();
    let store: Arc<dyn Storage> = Arc::new(store);
    let w = world(store, json!({"name": "broken"})).await;
    let c = Client::new(&w.ctx);
    // The viewer's token first: signing in reads the accounts, which stay.
    let viewer = c.as_role("prometheus", Role::Viewer);
    viewer.bearer("prometheus").await;
    let pool = sqlx::SqlitePool::connect(&url).await.unwrap();
    sqlx::query("ALTER TABLE jobs RENAME TO jobs_gone")
        .execute(&pool)
        .await
        .unwrap();
    let (s, _, text) = viewer.request("GET", "/metrics", &[], None).await;
    assert_eq!(s, StatusCode::OK, "{text}");
    let e = parse(&text).unwrap_or_else(|err| panic!("{err}\n{text}"));
    assert_eq!(e.value("dragfleet_state_readable", &[]), 0.0);
    assert_eq!(
        e.value("dragfleet_ingested_records_total", &[]),
        2.0,
        "the world's two states"
    );
    assert!(
        e.samples
            .iter()
            .all(|x| !x.name.starts_with("dragfleet_formation")
                && !x.name.starts_with("dragfleet_satellite")
                && !x.name.starts_with("dragfleet_jobs")),
        "no partial state: {text}"
    );
}

on_both_backends!(
    the_state_gauges_follow_tracking_drift_jobs_and_command_plans,
    a_formation_without_plans_or_command_plans_has_no_such_series,
    an_empty_service_scrapes_as_valid_text,
);

#[test]
fn the_reader_refuses_what_the_format_forbids() {
    assert!(parse("# TYPE a gauge\na{x=\"1\"} 2\n").is_ok());
    assert!(parse("a 1\n").is_err(), "no TYPE");
    assert!(parse("# TYPE a gauge\na{x=\"\\t\"} 1\n").is_err(), "bad escape");
    assert!(parse("# TYPE a gauge\na 1\na 2\n").is_err(), "repeated series");
    assert!(parse("# TYPE a gauge\na inf\n").is_err(), "Rust's infinity");
    assert!(parse("# TYPE a gauge\na{1x=\"a\"} 1\n").is_err(), "label name");
    assert_eq!(
        parse("# TYPE a gauge\na{x=\"q\\\"\\\\\\n\"} +Inf\n")
            .unwrap()
            .samples[0]
            .labels["x"],
        "q\"\\\n"
    );
}
