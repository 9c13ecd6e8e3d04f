#![allow(clippy::unwrap_used, clippy::expect_used)]
//! `/api/v1/formations` over HTTP on both backends: validation against the physics (horizon,
//! fundamental limit) and of the body (fields named by their path), create on the service clock,
//! the measured state, list, update, the schedule, and the drift flag an ingest raises.

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::{Value, json};

use common::Client;
use common::world::{E0, R0, World, at, cubesat, gps, world};
use dragfleet::ops::{Context, ManualClock};
use dragfleet::storage::Storage;

/// Two CubeSats registered and tracked through HTTP (GPS, GCRF, 440 km / 51.5°, the member 100 m
/// below the chief), the service clock held at E0; no formation yet.
struct Pair {
    c: Client,
    chief: i64,
    member: i64,
}

async fn pair(store: Arc<dyn Storage>) -> Pair {
    let c = Client::new(&Context::new(store).with_clock(Arc::new(ManualClock::new(&at(E0)))));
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
    Pair {
        c,
        chief: a["id"].as_i64().unwrap(),
        member: b["id"].as_i64().unwrap(),
    }
}

impl Pair {
    /// The formation of the pair (one relative revolution, ±10 km, 1000 orbits), `extra`'s fields
    /// replacing its own.
    fn formation(&self, extra: Value) -> Value {
        let mut f = json!({"name": "pair", "chief_id": self.chief,
                           "members": [{"satellite_id": self.member, "dtheta_f_deg": 0.0, "l": 1}],
                           "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000});
        for (k, v) in extra.as_object().unwrap() {
            f[k] = v.clone();
        }
        f
    }

    /// POST the formation with `extra`, which must be created.
    async fn create(&self, extra: Value) -> Value {
        let (s, f) = self
            .c
            .post_json("/api/v1/formations", &self.formation(extra))
            .await;
        assert_eq!(s, StatusCode::CREATED, "{f}");
        f
    }
}

async fn a_horizon_shorter_than_the_maneuver_is_unprocessable_with_the_nearest_feasible_one(
    store: Arc<dyn Storage>,
) {
    let p = pair(store).await;
    // One revolution at ±10 km needs ≈ 661 orbits (analytic bang-bang, see the planner tests).
    let (s, v) =
        p.c.post_json("/api/v1/formations", &p.formation(json!({"horizon_orbits": 300})))
            .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::UNPROCESSABLE_ENTITY, Some("horizon_orbits")),
        "{v}"
    );
    assert!(
        v["detail"].as_str().unwrap().contains("nearest feasible horizon"),
        "{v}"
    );
    assert_eq!(v["type"], "urn:dragfleet:problem:infeasible", "{v}");
}

async fn a_node_offset_off_the_fundamental_limit_is_unprocessable_with_the_nearest_feasible_target(
    store: Arc<dyn Storage>,
) {
    let p = pair(store).await;
    // ΔΩ = 1° is not on the fundamental limit for Δθ_f = 0 (k4·2π = −0.743° per revolution).
    let off_limit =
        json!({"members": [{"satellite_id": p.member, "dtheta_f_deg": 0.0, "draan_f_deg": -1.0}]});
    let (s, v) = p.c.post_json("/api/v1/formations", &p.formation(off_limit)).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert!(
        v["detail"].as_str().unwrap().contains("nearest feasible target"),
        "{v}"
    );
}

async fn the_chief_as_its_own_member_is_refused_naming_the_member_by_its_path(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    let (s, v) =
        p.c.post_json(
            "/api/v1/formations",
            &p.formation(json!({"members": [{"satellite_id": p.chief, "l": 1}]})),
        )
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("members[0].satellite_id")),
        "{v}"
    );
}

async fn a_member_without_a_satellite_is_refused_naming_it_by_its_path(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    let (s, v) =
        p.c.post_json("/api/v1/formations", &p.formation(json!({"members": [{"l": 1}]})))
            .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("members[0].satellite_id")),
        "{v}"
    );
}

async fn a_formation_missing_a_required_field_is_refused_naming_it(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    let mut body = p.formation(json!({}));
    body.as_object_mut().unwrap().remove("chief_id");
    let (s, v) = p.c.post_json("/api/v1/formations", &body).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("chief_id")),
        "{v}"
    );
}

async fn a_formation_is_created_with_its_node_offset_on_the_fundamental_limit(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    let f = p.create(json!({})).await;
    // Paper k4 per revolution: −0.743° (ℓ = 1).
    assert!(
        (f["members"][0]["target_draan_deg"].as_f64().unwrap() + 0.743).abs() < 0.005,
        "{f}"
    );
}

async fn a_formation_is_stamped_with_the_service_clock(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    let f = p.create(json!({})).await;
    assert_eq!(at(f["created_at"].as_str().unwrap()), at(E0), "{f}");
    assert_eq!(at(f["updated_at"].as_str().unwrap()), at(E0), "{f}");
}

async fn a_formation_state_shows_the_measured_semi_major_axis_difference(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    let fid = p.create(json!({})).await["id"].as_i64().unwrap();
    let (s, fs) = p.c.get(&format!("/api/v1/formations/{fid}/state")).await;
    assert_eq!(s, StatusCode::OK, "{fs}");
    // The member was put 100 m (osculating, same phase) below the chief: mean Δa ≈ −100 m.
    let da = fs["members"][0]["da_m"].as_f64().unwrap();
    assert!((da + 100.0).abs() < 30.0, "{fs}");
}

async fn the_formations_are_listed(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    p.create(json!({})).await;
    let (s, v) = p.c.get("/api/v1/formations").await;
    assert_eq!((s, v.as_array().unwrap().len()), (StatusCode::OK, 1), "{v}");
}

async fn a_formation_is_renamed_and_its_replan_time_changed(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    let fid = p.create(json!({})).await["id"].as_i64().unwrap();
    let (s, v) =
        p.c.put_json(
            &format!("/api/v1/formations/{fid}"),
            &p.formation(json!({"name": "pair-renamed", "replan_at_utc": "03:30"})),
        )
        .await;
    assert_eq!(
        (s, v["name"].as_str(), v["replan_at_utc"].as_str()),
        (StatusCode::OK, Some("pair-renamed"), Some("03:30")),
        "{v}"
    );
}

async fn a_replan_time_that_is_not_a_time_of_day_is_refused_naming_the_field(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    let fid = p.create(json!({})).await["id"].as_i64().unwrap();
    let (s, v) =
        p.c.put_json(
            &format!("/api/v1/formations/{fid}"),
            &p.formation(json!({"replan_at_utc": "25:00"})),
        )
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("replan_at_utc")),
        "{v}"
    );
}

async fn a_refused_update_changes_nothing(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    let fid = p.create(json!({})).await["id"].as_i64().unwrap();
    p.c.put_json(
        &format!("/api/v1/formations/{fid}"),
        &p.formation(json!({"name": "pair-renamed", "replan_at_utc": "25:00"})),
    )
    .await;
    let (s, v) = p.c.get(&format!("/api/v1/formations/{fid}")).await;
    assert_eq!(
        (s, v["name"].as_str(), v["replan_at_utc"].as_str()),
        (StatusCode::OK, Some("pair"), Some("02:00")),
        "a refused update changes nothing: {v}"
    );
}

async fn the_state_of_an_unknown_formation_is_not_found(store: Arc<dyn Storage>) {
    let p = pair(store).await;
    let (s, v) = p.c.get("/api/v1/formations/424242/state").await;
    assert_eq!(s, StatusCode::NOT_FOUND, "{v}");
}

async fn a_formation_shows_its_cadences_and_next_runs(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "sched"})).await;
    let c = Client::new(&w.ctx);
    // Monday 01:59:59 (2027-01-04 is a Monday): the re-plan is a second away, the command plan a
    // week.
    w.clock.set(&at("2027-01-04T01:59:59Z"));
    let (_, f) = c.get(&format!("/api/v1/formations/{}", w.formation)).await;
    assert_eq!(f["replan_at_utc"], "02:00");
    assert_eq!(f["command_plan_weekday"], "monday");
    assert_eq!(f["schedule"]["next_replan"], "2027-01-04T02:00:00.000000Z");
    assert_eq!(f["schedule"]["next_command_plan"], "2027-01-11T00:00:00.000000Z");
}

async fn an_eclipse_only_formation_refuses_a_horizon_its_capped_drag_cannot_meet(store: Arc<dyn Storage>) {
    // Eclipse only: u is capped per orbit at what eclipse allows, so the one-revolution maneuver
    // that takes ~661 orbits at full drag needs more; 700 orbits is refused with the reason.
    let w = world(
        store,
        json!({"name": "eclipse", "placement": "eclipse_only", "horizon_orbits": 2400}),
    )
    .await;
    let c = Client::new(&w.ctx);
    let path = format!("/api/v1/formations/{}", w.formation);
    let (_, f) = c.get(&path).await;
    // The formation as read, less what only a view shows, is what is written back.
    let mut short = f.clone();
    for k in ["id", "k4", "created_at", "updated_at", "drift", "schedule"] {
        short.as_object_mut().unwrap().remove(k);
    }
    short["members"] = json!([{"satellite_id": w.ids.1, "dtheta_f_deg": 0.0, "l": 1}]);
    short["horizon_orbits"] = json!(700);
    let (s, v) = c.put_json(&path, &short).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::UNPROCESSABLE_ENTITY, Some("horizon_orbits")),
        "{v}"
    );
}

/// The world planned over HTTP, then tracked a day on where the plan predicts, and a minute later
/// the member 600 m below that: the formation as GET shows it.
async fn drifted(store: Arc<dyn Storage>) -> (World, Client, Value) {
    let w = world(store, json!({"name": "drift"})).await;
    let c = Client::new(&w.ctx);
    let fid = w.formation;
    let (s, plan) = c
        .post_as("alice", &format!("/api/v1/formations/{fid}/plans"), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{plan}");
    let post = |states: Vec<Value>| {
        let c = c.clone();
        async move {
            let body = json!({ "states": states });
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
    // One day on: tracking where the plan predicts (within the thresholds); the chief decays
    // too (the plan's u), the relative prediction is what counts...
    let period = plan["result"]["period_s"].as_f64().unwrap();
    let k = (86_400.0 / period).round() as usize;
    let e1 = at(E0).plus_seconds(k as f64 * period);
    let da = plan["result"]["da_m"][0][k].as_f64().unwrap();
    let dth = plan["result"]["dtheta_deg"][0][k].as_f64().unwrap().to_radians();
    let e1s = e1.to_string();
    post(vec![gps(70001, &e1s, R0, 0.0), gps(70002, &e1s, R0 + da, dth)]).await;
    // ...then 600 m below it, more than drift_da_m (200 m).
    let e2 = e1.plus_seconds(60.0).to_string();
    post(vec![gps(70002, &e2, R0 + da - 600.0, dth)]).await;
    let (s, f) = c.get(&format!("/api/v1/formations/{fid}")).await;
    assert_eq!(s, StatusCode::OK, "{f}");
    (w, c, f)
}

async fn tracking_off_the_plan_shows_a_drift_flag_on_the_formation(store: Arc<dyn Storage>) {
    let (w, c, f) = drifted(store).await;
    let dep = f["drift"]["da_departure_m"].as_f64().unwrap();
    assert!((dep + 600.0).abs() < 100.0, "{f}");
    assert_eq!(f["drift"]["satellite_id"], w.ids.1, "{f}");
    // The re-plan it queued is among the jobs, queued.
    let (_, jobs) = c.get(&format!("/api/v1/jobs?formation_id={}", w.formation)).await;
    let queued = jobs
        .as_array()
        .unwrap()
        .iter()
        .find(|j| j["reason"] == "drift")
        .unwrap_or_else(|| panic!("no drift job: {jobs}"));
    assert_eq!(queued["state"], "queued");
    assert_eq!(queued["id"], f["drift"]["replan_job_id"]);
}

async fn a_drift_is_in_the_formations_audit_trail_by_the_drift_watch(store: Arc<dyn Storage>) {
    let (w, c, _) = drifted(store).await;
    let (s, log) = c
        .get(&format!(
            "/api/v1/audit?subject_kind=formation&subject_id={}",
            w.formation
        ))
        .await;
    assert_eq!(s, StatusCode::OK, "{log}");
    assert!(
        log.as_array()
            .unwrap()
            .iter()
            .any(|e| e["action"] == "formation.drift" && e["actor"] == "drift-watch"),
        "{log}"
    );
}

on_both_backends!(
    a_horizon_shorter_than_the_maneuver_is_unprocessable_with_the_nearest_feasible_one,
    a_node_offset_off_the_fundamental_limit_is_unprocessable_with_the_nearest_feasible_target,
    the_chief_as_its_own_member_is_refused_naming_the_member_by_its_path,
    a_member_without_a_satellite_is_refused_naming_it_by_its_path,
    a_formation_missing_a_required_field_is_refused_naming_it,
    a_formation_is_created_with_its_node_offset_on_the_fundamental_limit,
    a_formation_is_stamped_with_the_service_clock,
    a_formation_state_shows_the_measured_semi_major_axis_difference,
    the_formations_are_listed,
    a_formation_is_renamed_and_its_replan_time_changed,
    a_replan_time_that_is_not_a_time_of_day_is_refused_naming_the_field,
    a_refused_update_changes_nothing,
    the_state_of_an_unknown_formation_is_not_found,
    a_formation_shows_its_cadences_and_next_runs,
    an_eclipse_only_formation_refuses_a_horizon_its_capped_drag_cannot_meet,
    tracking_off_the_plan_shows_a_drift_flag_on_the_formation,
    a_drift_is_in_the_formations_audit_trail_by_the_drift_watch,
);
