#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Two `dragfleet serve` processes on one PostgreSQL database, both running the scheduler with
//! their clock started just after Monday 02:00 UTC: every (formation, kind, slot) job runs exactly
//! once, to exactly one stored plan and one command plan per formation. (Ignored unless
//! DRAGFLEET_TEST_POSTGRES_URL is set.)

mod common;

use std::sync::Arc;
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use common::process::ServeProcess;
use common::{Client, postgres_database};
use dragfleet::model::Epoch;
use dragfleet::ops::{Context, ManualClock};
use dragfleet::storage::{PostgresStore, Storage};

/// A serve process whose scheduling clock starts just after Monday 02:00 UTC, ticking fast.
fn start(url: &str) -> ServeProcess {
    ServeProcess::start(
        url,
        &[
            ("DRAGFLEET_CLOCK_START", "2027-01-04T02:00:30Z"),
            ("DRAGFLEET_SCHEDULER_TICK_MS", "50"),
        ],
    )
}

fn gps(norad: i64, r: f64) -> Value {
    let v = (3.986_004_418e14_f64 / r).sqrt();
    let i = 51.5_f64.to_radians();
    json!({"norad_id": norad, "epoch": "2027-01-03T12:00:00Z", "frame": "GCRF",
           "position_m": [r, 0.0, 0.0], "velocity_m_s": [0.0, v * i.cos(), v * i.sin()]})
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[cfg_attr(
    not(dragfleet_postgres),
    ignore = "needs PostgreSQL: set DRAGFLEET_TEST_POSTGRES_URL when building the tests"
)]
async fn two_serve_processes_on_one_postgres_run_each_scheduled_job_exactly_once() {
    let (url, _guard) = postgres_database().await;
    let store = PostgresStore::connect(&url).await.unwrap();
    store.migrate().await.unwrap();
    let store: Arc<dyn Storage> = Arc::new(store);
    // Three pairs, seeded through the API before either process starts, on a clock at the
    // tracking epoch (tracking more than a day ahead of the service clock is refused), before
    // Monday's slots the processes then find due.
    let clock = ManualClock::new(&Epoch::parse("2027-01-03T12:00:00Z").unwrap());
    let c = Client::new(&Context::new(store.clone()).with_clock(Arc::new(clock)));
    let r0 = 6_378_137.0 + 440e3;
    let n_formations = 3;
    for k in 0..n_formations {
        let (a, b) = (80_000 + 2 * k, 80_001 + 2 * k);
        let mut ids = Vec::new();
        for norad in [a, b] {
            let (_, s) = c
                .post_json(
                    "/api/v1/satellites",
                    &json!({"name": format!("sat-{norad}"), "norad_id": norad, "mass_kg": 1.5, "drag_coefficient": 2.2,
                            "area_high_m2": 0.075, "area_low_m2": 0.015}),
                )
                .await;
            ids.push(s["id"].as_i64().unwrap());
        }
        let body = json!({"states": [gps(a, r0), gps(b, r0 - 100.0 * (k + 1) as f64)]});
        c.post_text(
            "/api/v1/tracking?format=gps",
            "application/json",
            &body.to_string(),
        )
        .await;
        let (s, f) = c
            .post_json(
                "/api/v1/formations",
                &json!({"name": format!("pair-{k}"), "chief_id": ids[0], "members": [{"satellite_id": ids[1], "l": 1}],
                        "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000}),
            )
            .await;
        assert_eq!(s, axum::http::StatusCode::CREATED, "{f}");
    }
    let (a, b) = (start(&url), start(&url));
    // Each formation has two due slots: Monday's 02:00 re-plan and Monday's 00:00 command plan.
    let want = 2 * n_formations as usize;
    let t0 = Instant::now();
    let jobs = loop {
        let jobs = a.get_json("/api/v1/jobs?limit=500");
        let done = jobs
            .as_array()
            .unwrap()
            .iter()
            .filter(|j| j["state"] == "succeeded")
            .count();
        if done >= want || t0.elapsed() > Duration::from_secs(120) {
            break jobs;
        }
        std::thread::sleep(Duration::from_millis(200));
    };
    // Let both keep ticking a little longer: nothing more may appear.
    std::thread::sleep(Duration::from_millis(500));
    let jobs_b = b.get_json("/api/v1/jobs?limit=500");
    assert_eq!(jobs_b.as_array().unwrap().len(), want, "{jobs_b}");
    let jobs = jobs.as_array().unwrap();
    assert_eq!(jobs.len(), want, "{jobs:?}");
    for j in jobs {
        assert_eq!(
            (j["state"].as_str(), j["attempts"].as_i64()),
            (Some("succeeded"), Some(1)),
            "{j}"
        );
    }
    for f in a.get_json("/api/v1/formations").as_array().unwrap() {
        let id = f["id"].as_i64().unwrap();
        // The re-plan's, and the one the command plan starts from.
        let plans = a.get_json(&format!("/api/v1/formations/{id}/plans"));
        assert_eq!(plans.as_array().unwrap().len(), 2, "formation {id}: two plans");
        let cps = b.get_json(&format!("/api/v1/formations/{id}/command-plans"));
        assert_eq!(
            cps.as_array().unwrap().len(),
            1,
            "formation {id}: one command plan"
        );
        assert_eq!(cps[0]["created_by"], "scheduler");
    }
}
