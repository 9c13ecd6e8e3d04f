#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Planning operations through the router on SQLite and PostgreSQL: the scheduler driven by a
//! manual clock (no waiting for wall-clock time), job leases and retries, the weekly command plan,
//! its lifecycle, exports and audit, the drift watch, and eclipse-only placement.

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::{Value, json};

use common::{Client, postgres_store, sqlite_store};
use dragfleet::api::AppState;
use dragfleet::schedule::{Clock, ManualClock};
use dragfleet::scheduler::{Scheduler, SchedulerSettings};
use dragfleet::storage::{JobFence, Storage};
use dragfleet::time::{iso, parse_iso_us};

const HOUR_US: i64 = 3_600_000_000;

fn cubesat(name: &str, norad: i64) -> Value {
    json!({ "name": name, "norad_id": norad, "mass_kg": 1.5, "drag_coefficient": 2.2, "area_high_m2": 0.075, "area_low_m2": 0.015 })
}

/// A GPS state on a circular 440 km / 51.5° orbit (GCRF): radius r, argument of latitude u.
fn gps(norad: i64, epoch: &str, r: f64, u_rad: f64) -> Value {
    let v = (3.986_004_418e14_f64 / r).sqrt();
    let i = 51.5_f64.to_radians();
    let (su, cu) = u_rad.sin_cos();
    // Node on +x: position (r cos u, r sin u cos i, r sin u sin i); velocity ⊥ in the plane.
    json!({"norad_id": norad, "epoch": epoch, "frame": "GCRF",
           "position_m": [r * cu, r * su * i.cos(), r * su * i.sin()],
           "velocity_m_s": [-v * su, v * cu * i.cos(), v * cu * i.sin()]})
}

const R0: f64 = 6_378_137.0 + 440e3;
const E0: &str = "2027-01-03T12:00:00Z";

struct Setup {
    c: Client,
    clock: Arc<ManualClock>,
    state: AppState,
    fid: i64,
    ids: (i64, i64),
}

async fn setup(store: Arc<dyn Storage>, extra: Value) -> Setup {
    let clock = Arc::new(ManualClock::new(parse_iso_us(E0).unwrap()));
    let state = AppState::new(store).with_clock(clock.clone());
    let c = Client::with_state(state.clone());
    let (_, a) = c.post_json("/api/v1/satellites", &cubesat("cube-a", 70001)).await;
    let (_, b) = c.post_json("/api/v1/satellites", &cubesat("cube-b", 70002)).await;
    let body = json!({"states": [gps(70001, E0, R0, 0.0), gps(70002, E0, R0 - 100.0, 0.0)]});
    let (s, r) = c
        .post_text(
            "/api/v1/tracking?format=gps",
            "application/json",
            &body.to_string(),
        )
        .await;
    assert_eq!((s, r["accepted"].as_i64()), (StatusCode::OK, Some(2)), "{r}");
    let (chief, member) = (a["id"].as_i64().unwrap(), b["id"].as_i64().unwrap());
    let mut f = json!({"name": format!("pair-{}", extra["name"].as_str().unwrap_or("x")), "chief_id": chief,
                       "members": [{"satellite_id": member, "dtheta_f_deg": 0.0, "l": 1}],
                       "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000});
    for (k, v) in extra.as_object().unwrap() {
        if k != "name" {
            f[k] = v.clone();
        }
    }
    let (s, f) = c.post_json("/api/v1/formations", &f).await;
    assert_eq!(s, StatusCode::CREATED, "{f}");
    Setup {
        c,
        clock,
        state,
        fid: f["id"].as_i64().unwrap(),
        ids: (chief, member),
    }
}

fn scheduler(state: &AppState, owner: &str) -> Scheduler {
    Scheduler::new(state.clone(), owner, SchedulerSettings::default())
}

async fn jobs(c: &Client, fid: i64) -> Vec<Value> {
    let (s, v) = c.get(&format!("/api/v1/jobs?formation_id={fid}")).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    v.as_array().unwrap().clone()
}

/// HIGH_DRAG time of a command list within [a, b] (µs), from the commands alone.
fn high_us(cmds: &[Value], a: i64, b: i64, end: i64) -> i64 {
    let mut total = 0;
    for (k, c) in cmds.iter().enumerate() {
        let t = parse_iso_us(c["time"].as_str().unwrap()).unwrap();
        let next = cmds
            .get(k + 1)
            .map_or(end, |n| parse_iso_us(n["time"].as_str().unwrap()).unwrap());
        if c["command"] == "HIGH_DRAG" {
            total += (next.min(b) - t.max(a)).max(0);
        }
    }
    total
}

/// The plan's mean u over [a, b] (µs), computed here from the plan's u and period.
fn planned_u(plan: &Value, row: usize, a: i64, b: i64) -> f64 {
    let epoch = parse_iso_us(plan["epoch"].as_str().unwrap()).unwrap() as f64 * 1e-6;
    let period = plan["result"]["period_s"].as_f64().unwrap();
    let u: Vec<f64> = plan["result"]["u"][row]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let (a, b) = (a as f64 * 1e-6, b as f64 * 1e-6);
    let mut sum = 0.0;
    let n = 4000;
    for k in 0..n {
        let t = a + (k as f64 + 0.5) / n as f64 * (b - a);
        let i = ((t - epoch) / period).floor();
        sum += if i >= 0.0 && (i as usize) < u.len() {
            u[i as usize]
        } else {
            0.2
        };
    }
    sum / n as f64
}

/// Commands fly the plan: each pass's HIGH time reproduces the plan's mean u within 1% (the
/// issue's bound; area-weighted drag is linear in the HIGH fraction), switches respect the dwell.
fn check_commands(cp: &Value, plan: &Value, dwell_s: f64) -> usize {
    let end = parse_iso_us(cp["end"].as_str().unwrap()).unwrap();
    let mut checked = 0;
    for (row, s) in cp["satellites"].as_array().unwrap().iter().enumerate() {
        let cmds = s["commands"].as_array().unwrap();
        assert_eq!(s["commands_count"].as_u64().unwrap() as usize, cmds.len());
        for w in cmds.windows(2).skip(1) {
            let (t0, t1) = (
                parse_iso_us(w[0]["time"].as_str().unwrap()).unwrap(),
                parse_iso_us(w[1]["time"].as_str().unwrap()).unwrap(),
            );
            assert!(
                t1 - t0 >= (dwell_s * 1e6) as i64 - 1,
                "switches closer than the dwell: {w:?}"
            );
        }
        for p in s["passes"].as_array().unwrap() {
            if p["adjusted"].as_bool().unwrap() {
                continue;
            }
            let (a, b) = (
                parse_iso_us(p["start"].as_str().unwrap()).unwrap(),
                parse_iso_us(p["end"].as_str().unwrap()).unwrap(),
            );
            // Mean area / A_high = u_min + (u_max − u_min) · HIGH fraction.
            let u = 0.2 + 0.8 * high_us(cmds, a, b, end) as f64 / (b - a) as f64;
            let want = planned_u(plan, row, a, b);
            assert!(
                (u - want).abs() <= 0.01 * want,
                "pass {p}: commands {u} vs plan {want}"
            );
            checked += 1;
        }
    }
    checked
}

async fn scheduler_suite(store: Arc<dyn Storage>) {
    let t = setup(store, json!({"name": "sched"})).await;
    let (c, fid) = (&t.c, t.fid);
    let sched = scheduler(&t.state, "worker-a");
    // The formation shows its cadences and next runs.
    t.clock.set(parse_iso_us("2027-01-04T01:59:59Z").unwrap());
    let (_, f) = c.get(&format!("/api/v1/formations/{fid}")).await;
    assert_eq!(f["replan_at_utc"], "02:00");
    assert_eq!(f["command_plan_weekday"], "monday");
    assert_eq!(f["schedule"]["next_replan"], "2027-01-04T02:00:00.000000Z");
    assert_eq!(f["schedule"]["next_command_plan"], "2027-01-11T00:00:00.000000Z");

    // Monday 01:59:59: due are Sunday's 02:00 re-plan and Monday's 00:00 command plan.
    let r = sched.tick().await.unwrap();
    assert_eq!((r.enqueued, r.ran.len()), (2, 2), "{r:?}");
    let js = jobs(c, fid).await;
    for j in &js {
        assert_eq!(
            (j["state"].as_str(), j["attempts"].as_i64()),
            (Some("succeeded"), Some(1)),
            "{j}"
        );
    }
    let replan = js.iter().find(|j| j["kind"] == "replan").unwrap();
    assert_eq!(replan["slot"], "2027-01-03T02:00:00.000000Z");
    assert!(replan["plan_id"].is_i64());
    let cmd = js.iter().find(|j| j["kind"] == "command_plan").unwrap();
    assert_eq!(cmd["slot"], "2027-01-04T00:00:00.000000Z");
    // The same slots again: nothing new runs (exactly once per formation and slot), also from a
    // second worker.
    let r = sched.tick().await.unwrap();
    assert_eq!((r.enqueued, r.ran.len()), (0, 0));
    let r = scheduler(&t.state, "worker-b").tick().await.unwrap();
    assert_eq!((r.enqueued, r.ran.len()), (0, 0));
    // 02:00 Monday: the nightly re-plan.
    t.clock.set(parse_iso_us("2027-01-04T02:00:00Z").unwrap());
    let r = sched.tick().await.unwrap();
    assert_eq!((r.enqueued, r.ran.len()), (1, 1));
    let (_, plans) = c.get(&format!("/api/v1/formations/{fid}/plans")).await;
    assert_eq!(plans.as_array().unwrap().len(), 2);

    // The weekly command plan: a draft by the scheduler covering 7 days from Monday 00:00.
    let (s, cps) = c.get(&format!("/api/v1/formations/{fid}/command-plans")).await;
    assert_eq!(s, StatusCode::OK);
    let cp = &cps[0];
    assert_eq!(
        (cp["state"].as_str(), cp["created_by"].as_str()),
        (Some("draft"), Some("scheduler"))
    );
    assert_eq!(cp["start"], "2027-01-04T00:00:00.000000Z");
    assert_eq!(cp["end"], "2027-01-11T00:00:00.000000Z");
    let (_, plan) = c.get(&format!("/api/v1/plans/{}", cp["plan_id"])).await;
    let checked = check_commands(cp, &plan, 120.0);
    // ~110 passes a week per satellite, nearly all flown exactly as planned.
    assert!(checked > 180, "{checked}");

    // A process that dies mid-job: its lease expires and the job runs again; its late write is
    // refused (fenced).
    t.clock.advance(1_000_000);
    let (s, j) = c
        .post_as(
            "ops",
            "/api/v1/jobs",
            &json!({"formation_id": fid, "kind": "replan"}),
        )
        .await;
    assert_eq!(s, StatusCode::ACCEPTED, "{j}");
    let now = t.clock.now_us();
    let dead = t
        .state
        .store
        .claim_job("dead-worker", now, 300_000_000)
        .await
        .unwrap()
        .unwrap();
    assert_eq!(dead.id, j["id"].as_i64().unwrap());
    t.clock.advance(10_000_000);
    assert!(
        sched.tick().await.unwrap().ran.is_empty(),
        "a held lease is not taken"
    );
    t.clock.advance(300_000_000);
    let r = sched.tick().await.unwrap();
    assert_eq!(r.ran, vec![dead.id]);
    let js = jobs(c, fid).await;
    let again = js.iter().find(|x| x["id"] == j["id"]).unwrap();
    assert_eq!(
        (again["state"].as_str(), again["attempts"].as_i64()),
        (Some("succeeded"), Some(2))
    );
    let (_, before) = c.get(&format!("/api/v1/formations/{fid}/plans")).await;
    let stale = dragfleet::storage::StoredPlan {
        id: 0,
        formation_id: fid,
        created_at_us: now,
        epoch_us: now,
        status: "solved".into(),
        input: "{}".into(),
        result: "{}".into(),
    };
    let late = t
        .state
        .store
        .create_plan(
            &stale,
            "dead-worker",
            Some(&JobFence {
                job_id: dead.id,
                owner: "dead-worker".into(),
            }),
        )
        .await
        .unwrap();
    assert!(late.is_none(), "a lost lease commits nothing");
    let (_, after) = c.get(&format!("/api/v1/formations/{fid}/plans")).await;
    assert_eq!(before.as_array().unwrap().len(), after.as_array().unwrap().len());

    // A job that fails is retried with backoff, then fails for good with the error.
    let (_, lone) = c
        .post_json("/api/v1/satellites", &cubesat("cube-untracked", 70009))
        .await;
    let (s, f2) = c
        .post_json(
            "/api/v1/formations",
            &json!({"name": "no-tracking", "chief_id": t.ids.0, "members": [{"satellite_id": lone["id"], "l": 1}],
                    "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000}),
        )
        .await;
    assert_eq!(s, StatusCode::CREATED, "{f2}");
    let f2 = f2["id"].as_i64().unwrap();
    c.post_as(
        "ops",
        "/api/v1/jobs",
        &json!({"formation_id": f2, "kind": "replan"}),
    )
    .await;
    sched.tick().await.unwrap();
    let j = jobs(c, f2)
        .await
        .into_iter()
        .find(|j| j["reason"] == "manual")
        .unwrap();
    assert_eq!(
        (j["state"].as_str(), j["attempts"].as_i64()),
        (Some("queued"), Some(1)),
        "{j}"
    );
    assert!(j["error"].as_str().unwrap().contains("no tracking"), "{j}");
    for _ in 0..2 {
        t.clock.advance(2 * HOUR_US);
        sched.tick().await.unwrap();
    }
    let j = jobs(c, f2)
        .await
        .into_iter()
        .find(|x| x["id"] == j["id"])
        .unwrap();
    assert_eq!(
        (j["state"].as_str(), j["attempts"].as_i64()),
        (Some("failed"), Some(3)),
        "{j}"
    );
    assert!(j["finished_at"].is_string());
}

async fn lifecycle_suite(store: Arc<dyn Storage>) {
    let t = setup(store, json!({"name": "life"})).await;
    let (c, fid) = (&t.c, t.fid);
    let (s, plan) = c
        .post_as("alice", &format!("/api/v1/formations/{fid}/plans"), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{plan}");
    let path = format!("/api/v1/formations/{fid}/command-plans");
    // Who did it is required, and reserved names are refused.
    let (s, v) = c.post_json(&path, &json!({})).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("X-Dragfleet-User"))
    );
    let (s, _) = c.post_as("scheduler", &path, &json!({})).await;
    assert_eq!(s, StatusCode::BAD_REQUEST);
    let start = "2027-01-04T00:00:00Z";
    let (s, v) = c
        .post_as("alice", &path, &json!({"start": "2027-01-01T00:00:00Z"}))
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("start")),
        "before the plan: {v}"
    );
    let (s, first) = c
        .post_as("alice", &path, &json!({"start": start, "days": 7}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{first}");
    assert_eq!(first["state"], "draft");
    assert!(check_commands(&first, &plan, 120.0) > 180);
    // Centred on the descending node by default.
    assert_eq!(first["placement"]["mode"], "argument_of_latitude");
    let id1 = first["id"].as_i64().unwrap();
    let (s, v) = c
        .post_as(
            "bob",
            &format!("/api/v1/command-plans/{id1}/export?format=csv"),
            &json!({}),
        )
        .await;
    assert_eq!(s, StatusCode::CONFLICT, "only an approved plan is exported: {v}");
    let (s, v) = c
        .post_as(
            "alice",
            &format!("/api/v1/command-plans/{id1}/approve"),
            &json!({}),
        )
        .await;
    assert_eq!(s, StatusCode::FORBIDDEN, "its creator cannot approve it: {v}");
    let (s, v) = c
        .post_as("bob", &format!("/api/v1/command-plans/{id1}/approve"), &json!({}))
        .await;
    assert_eq!(
        (s, v["state"].as_str(), v["approved_by"].as_str()),
        (StatusCode::OK, Some("approved"), Some("bob"))
    );
    let (s, v) = c
        .post_as(
            "carol",
            &format!("/api/v1/command-plans/{id1}/approve"),
            &json!({}),
        )
        .await;
    assert_eq!(s, StatusCode::CONFLICT, "approved once: {v}");
    // Exports: CSV (one row per command), JSON, Open MCT.
    let (s, ct, csv) = c
        .request(
            "POST",
            &format!("/api/v1/command-plans/{id1}/export?format=csv"),
            &[("x-dragfleet-user", "carol")],
            None,
        )
        .await;
    assert_eq!(s, StatusCode::OK);
    assert!(ct.starts_with("text/csv"));
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "satellite,norad_id,time_utc,command,orbit,duty");
    let total: u64 = first["satellites"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["commands_count"].as_u64().unwrap())
        .sum();
    assert_eq!(lines.len() as u64 - 1, total);
    let row: Vec<&str> = lines[1].split(',').collect();
    assert_eq!(
        (row[0], row[1], row[2]),
        ("cube-a", "70001", "2027-01-04T00:00:00.000000Z")
    );
    let (s, v) = c.get(&format!("/api/v1/command-plans/{id1}")).await;
    assert_eq!(
        (s, v["state"].as_str(), v["exported_by"].as_str()),
        (StatusCode::OK, Some("exported"), Some("carol"))
    );
    let (s, _, text) = c
        .request(
            "GET",
            &format!("/api/v1/command-plans/{id1}/export?format=openmct"),
            &[],
            None,
        )
        .await;
    assert_eq!(s, StatusCode::OK);
    let mct: Value = serde_json::from_str(&text).unwrap();
    let group = &mct["cube-a (70001)"];
    let acts = group.as_array().unwrap();
    assert_eq!(
        acts.len() as u64,
        first["satellites"][0]["commands_count"].as_u64().unwrap()
    );
    for a in acts {
        assert!(a["end"].as_i64().unwrap() > a["start"].as_i64().unwrap());
        assert_eq!(a["type"], "cube-a (70001)");
        assert!(a["color"].is_string() && a["textColor"].is_string());
    }
    let (s, _, text) = c
        .request(
            "GET",
            &format!("/api/v1/command-plans/{id1}/export?format=json"),
            &[],
            None,
        )
        .await;
    assert_eq!(s, StatusCode::OK);
    let js: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(js["satellites"][1]["norad_id"], 70002);
    let (s, _, _) = c
        .request(
            "GET",
            &format!("/api/v1/command-plans/{id1}/export?format=pdf"),
            &[],
            None,
        )
        .await;
    assert_eq!(s, StatusCode::BAD_REQUEST);
    // The attitude on board mid-week comes from the exported plan.
    t.clock.set(parse_iso_us("2027-01-06T12:00:00Z").unwrap());
    let (_, fleet) = c.get("/api/v1/fleet").await;
    let a = fleet
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["name"] == "cube-a")
        .unwrap();
    assert_eq!(a["attitude"]["command_plan_id"], id1);
    assert!(matches!(
        a["attitude"]["mode"].as_str(),
        Some("HIGH_DRAG" | "LOW_DRAG")
    ));
    assert!((a["mean_altitude_km"].as_f64().unwrap() - 440.0).abs() < 15.0);
    // The next approved plan supersedes it.
    let (_, second) = c
        .post_as("dave", &path, &json!({"start": "2027-01-11T00:00:00Z"}))
        .await;
    let id2 = second["id"].as_i64().unwrap();
    let (s, _) = c
        .post_as(
            "erin",
            &format!("/api/v1/command-plans/{id2}/approve"),
            &json!({}),
        )
        .await;
    assert_eq!(s, StatusCode::OK);
    let (_, v) = c.get(&format!("/api/v1/command-plans/{id1}")).await;
    assert_eq!(
        (v["state"].as_str(), v["superseded_by"].as_i64()),
        (Some("superseded"), Some(id2))
    );
    // The audit trail: who did what, newest first.
    let (s, log) = c
        .get(&format!(
            "/api/v1/audit?subject_kind=command_plan&subject_id={id1}"
        ))
        .await;
    assert_eq!(s, StatusCode::OK);
    let seen: Vec<(String, String)> = log
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["action"].as_str().unwrap().to_owned(),
                e["actor"].as_str().unwrap().to_owned(),
            )
        })
        .collect();
    let want: Vec<(String, String)> = [
        ("command_plan.supersede", "erin"),
        ("command_plan.export", "carol"),
        ("command_plan.approve", "bob"),
        ("command_plan.create", "alice"),
    ]
    .iter()
    .map(|(a, b)| ((*a).to_owned(), (*b).to_owned()))
    .collect();
    assert_eq!(seen, want);
    let (s, _) = c.get("/api/v1/audit?subject_kind=planet").await;
    assert_eq!(s, StatusCode::BAD_REQUEST);
    // Two drafts approved at once by two operators: one plan ends on board, the other superseded.
    let (_, d1) = c
        .post_as("alice", &path, &json!({"start": "2027-01-18T00:00:00Z"}))
        .await;
    let (_, d2) = c
        .post_as("alice", &path, &json!({"start": "2027-01-18T00:00:00Z"}))
        .await;
    let (p1, p2) = (
        format!("/api/v1/command-plans/{}/approve", d1["id"]),
        format!("/api/v1/command-plans/{}/approve", d2["id"]),
    );
    let empty = json!({});
    let (r1, r2) = tokio::join!(c.post_as("bob", &p1, &empty), c.post_as("carol", &p2, &empty));
    assert_eq!((r1.0, r2.0), (StatusCode::OK, StatusCode::OK), "{r1:?} {r2:?}");
    let (_, all) = c.get(&path).await;
    let current: Vec<_> = all
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| matches!(p["state"].as_str(), Some("approved" | "exported")))
        .collect();
    assert_eq!(current.len(), 1, "{all}");
}

async fn drift_suite(store: Arc<dyn Storage>) {
    let t = setup(store, json!({"name": "drift"})).await;
    let (c, fid) = (&t.c, t.fid);
    let (s, plan) = c
        .post_as("alice", &format!("/api/v1/formations/{fid}/plans"), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED);
    // One day on: tracking where the plan predicts (within the thresholds) raises nothing...
    let period = plan["result"]["period_s"].as_f64().unwrap();
    let k = (86_400.0 / period).round() as usize;
    let e1 = parse_iso_us(E0).unwrap() + (k as f64 * period * 1e6) as i64;
    let da = plan["result"]["da_m"][0][k].as_f64().unwrap();
    let dth = plan["result"]["dtheta_deg"][0][k].as_f64().unwrap().to_radians();
    let e1s = iso(e1);
    let post = |member_r: f64| {
        let body = json!({"states": [gps(70001, &e1s, R0, 0.0), gps(70002, &e1s, member_r, dth)]});
        async move {
            let (s, r) = c
                .post_text(
                    "/api/v1/tracking?format=gps",
                    "application/json",
                    &body.to_string(),
                )
                .await;
            assert_eq!(s, StatusCode::OK, "{r}");
        }
    };
    // The chief decays too (the plan's u); the relative prediction is what counts.
    post(R0 + da).await;
    let (_, f) = c.get(&format!("/api/v1/formations/{fid}")).await;
    assert!(f["drift"].is_null(), "on the prediction: {f}");
    // ...600 m below it departs by more than drift_da_m (200 m): flagged, re-plan queued.
    let body = json!({"states": [gps(70002, &iso(e1 + 60_000_000), R0 + da - 600.0, dth + 0.0)]});
    let (s, _) = c
        .post_text(
            "/api/v1/tracking?format=gps",
            "application/json",
            &body.to_string(),
        )
        .await;
    assert_eq!(s, StatusCode::OK);
    let (_, f) = c.get(&format!("/api/v1/formations/{fid}")).await;
    let dep = f["drift"]["da_departure_m"].as_f64().unwrap();
    assert!((dep + 600.0).abs() < 100.0, "{f}");
    let queued = jobs(c, fid)
        .await
        .into_iter()
        .find(|j| j["reason"] == "drift")
        .unwrap();
    assert_eq!(queued["state"], "queued");
    assert_eq!(queued["id"], f["drift"]["replan_job_id"]);
    // The re-plan runs and clears the flag.
    scheduler(&t.state, "w").run_next().await.unwrap().unwrap();
    let (_, f) = c.get(&format!("/api/v1/formations/{fid}")).await;
    assert!(f["drift"].is_null(), "{f}");
    let (_, log) = c
        .get(&format!("/api/v1/audit?subject_kind=formation&subject_id={fid}"))
        .await;
    assert!(
        log.as_array()
            .unwrap()
            .iter()
            .any(|e| e["action"] == "formation.drift" && e["actor"] == "drift-watch")
    );
}

async fn eclipse_suite(store: Arc<dyn Storage>) {
    // Eclipse only: u is capped per orbit at what eclipse allows, so the one-revolution maneuver
    // that takes ~661 orbits at full drag needs more; 700 orbits is refused with the reason.
    let t = setup(
        store,
        json!({"name": "eclipse", "placement": "eclipse_only", "horizon_orbits": 2400}),
    )
    .await;
    let (c, fid) = (&t.c, t.fid);
    let (_, f) = c.get(&format!("/api/v1/formations/{fid}")).await;
    let mut short = f.clone();
    for k in ["id", "k4", "created_at", "updated_at", "drift", "schedule"] {
        short.as_object_mut().unwrap().remove(k);
    }
    short["members"] = json!([{"satellite_id": t.ids.1, "dtheta_f_deg": 0.0, "l": 1}]);
    short["horizon_orbits"] = json!(700);
    let (s, v) = c.put_json(&format!("/api/v1/formations/{fid}"), &short).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::UNPROCESSABLE_ENTITY, Some("horizon_orbits")),
        "{v}"
    );
    let (s, plan) = c
        .post_as("alice", &format!("/api/v1/formations/{fid}/plans"), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{plan}");
    assert_eq!(plan["input"]["u_caps"], "eclipse_only");
    // No orbit asks for more than the longest possible eclipse (β = 0: 2 asin(R/r)/2π of the
    // orbit, 38.2% at 440 km, cylindrical shadow) allows: u ≤ 0.2 + 0.8 · 0.382.
    let cap = 0.2 + 0.8 * (6_378_137.0_f64 / R0).asin() / std::f64::consts::PI;
    for row in plan["result"]["u"].as_array().unwrap() {
        for u in row.as_array().unwrap() {
            assert!(u.as_f64().unwrap() <= cap + 1e-6, "{u} > {cap}");
        }
    }
    let (s, cp) = c
        .post_as(
            "alice",
            &format!("/api/v1/formations/{fid}/command-plans"),
            &json!({"start": "2027-01-04T00:00:00Z"}),
        )
        .await;
    assert_eq!(s, StatusCode::CREATED, "{cp}");
    assert_eq!(cp["placement"]["mode"], "eclipse_only");
    assert!(check_commands(&cp, &plan, 120.0) > 150);
    // Every HIGH_DRAG interval lies in an eclipse, the margin (30 s) clear of its edges.
    let end = parse_iso_us(cp["end"].as_str().unwrap()).unwrap();
    let mut highs = 0;
    for s in cp["satellites"].as_array().unwrap() {
        let ecl: Vec<(i64, i64)> = s["eclipses"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| {
                (
                    parse_iso_us(e["start"].as_str().unwrap()).unwrap(),
                    parse_iso_us(e["end"].as_str().unwrap()).unwrap(),
                )
            })
            .collect();
        let cmds = s["commands"].as_array().unwrap();
        for (k, cmd) in cmds.iter().enumerate() {
            if cmd["command"] != "HIGH_DRAG" {
                continue;
            }
            let on = parse_iso_us(cmd["time"].as_str().unwrap()).unwrap();
            let off = cmds
                .get(k + 1)
                .map_or(end, |n| parse_iso_us(n["time"].as_str().unwrap()).unwrap());
            assert!(
                ecl.iter()
                    .any(|(a, b)| on >= a + 29_000_000 && off <= b - 29_000_000),
                "HIGH_DRAG {} .. {} is not inside an eclipse",
                iso(on),
                iso(off)
            );
            highs += 1;
        }
        // A week at 440 km: ~107 eclipses.
        assert!(ecl.len() > 100, "{}", ecl.len());
    }
    // The member flies HIGH_DRAG in nearly every eclipse of the week (the chief stays low).
    assert!(highs > 90, "{highs}");
}

macro_rules! on_both_backends {
    ($suite:ident, $sqlite:ident, $postgres:ident) => {
        #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
        async fn $sqlite() {
            let (store, _dir) = sqlite_store().await;
            $suite(store).await;
        }

        #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
        async fn $postgres() {
            let Some((store, _guard)) = postgres_store().await else {
                return;
            };
            $suite(store).await;
        }
    };
}

on_both_backends!(
    scheduler_suite,
    the_scheduler_runs_each_slot_once_with_leases_and_retries_on_sqlite,
    the_scheduler_runs_each_slot_once_with_leases_and_retries_on_postgres
);
on_both_backends!(
    lifecycle_suite,
    a_command_plan_is_approved_by_another_operator_exported_and_superseded_on_sqlite,
    a_command_plan_is_approved_by_another_operator_exported_and_superseded_on_postgres
);
on_both_backends!(
    drift_suite,
    tracking_that_departs_from_the_plan_flags_drift_and_queues_a_replan_on_sqlite,
    tracking_that_departs_from_the_plan_flags_drift_and_queues_a_replan_on_postgres
);
on_both_backends!(
    eclipse_suite,
    eclipse_only_commands_stay_in_shadow_and_the_plan_never_asks_more_on_sqlite,
    eclipse_only_commands_stay_in_shadow_and_the_plan_never_asks_more_on_postgres
);
