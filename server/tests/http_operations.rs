#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Operations views over HTTP on both backends: jobs queued by hand (202) and run by the
//! scheduler, the audit trail of a command plan, the fleet at a glance (altitude, the attitude the
//! exported plan commands), and a formation's measured history.

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::{Value, json};

use common::Client;
use common::world::{World, at, operator, world, world_at};
use dragfleet::ops::command_plans::{CommandPlanRequest, ExportFormat};
use dragfleet::ops::{command_plans, plans};
use dragfleet::scheduler::{Scheduler, SchedulerSettings};
use dragfleet::storage::Storage;

/// The world and the router over it.
async fn served(store: Arc<dyn Storage>, name: &str) -> (World, Client) {
    let w = world(store, json!({ "name": name })).await;
    let c = Client::new(&w.ctx);
    (w, c)
}

async fn jobs(c: &Client, formation: i64) -> Vec<Value> {
    let (s, v) = c.get(&format!("/api/v1/jobs?formation_id={formation}")).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    v.as_array().unwrap().clone()
}

async fn a_job_queued_over_http_is_accepted_for_later(store: Arc<dyn Storage>) {
    let (w, c) = served(store, "jobs").await;
    let (s, j) = c
        .post_as(
            "ops",
            "/api/v1/jobs",
            &json!({"formation_id": w.formation, "kind": "replan"}),
        )
        .await;
    assert_eq!(s, StatusCode::ACCEPTED, "{j}");
    assert_eq!(
        (j["state"].as_str(), j["kind"].as_str(), j["reason"].as_str()),
        (Some("queued"), Some("replan"), Some("manual")),
        "{j}"
    );
    let listed = jobs(&c, w.formation).await;
    assert!(listed.iter().any(|x| x["id"] == j["id"]), "{listed:?}");
}

async fn queueing_a_job_needs_a_signed_in_account(store: Arc<dyn Storage>) {
    let (w, c) = served(store, "jobs").await;
    let (s, v) = c
        .anonymous()
        .post_json(
            "/api/v1/jobs",
            &json!({"formation_id": w.formation, "kind": "replan"}),
        )
        .await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
}

async fn a_job_of_an_unknown_kind_is_refused_naming_the_field(store: Arc<dyn Storage>) {
    let (w, c) = served(store, "jobs").await;
    let (s, v) = c
        .post_as(
            "ops",
            "/api/v1/jobs",
            &json!({"formation_id": w.formation, "kind": "launch"}),
        )
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("kind")),
        "{v}"
    );
}

async fn the_jobs_show_the_slots_the_scheduler_ran(store: Arc<dyn Storage>) {
    // Made Sunday 01:00, before that day's 02:00 re-plan slot.
    let w = world_at(store, json!({"name": "sched"}), "2027-01-03T01:00:00Z").await;
    let c = Client::new(&w.ctx);
    // Monday 01:59:59: due are Sunday's 02:00 re-plan and Monday's 00:00 command plan.
    w.clock.set(&at("2027-01-04T01:59:59Z"));
    let sched = Scheduler::new(w.ctx.clone(), "worker-a", SchedulerSettings::default());
    sched.tick().await.unwrap();
    let js = jobs(&c, w.formation).await;
    for j in &js {
        assert_eq!(
            (j["state"].as_str(), j["attempts"].as_i64()),
            (Some("succeeded"), Some(1)),
            "{j}"
        );
    }
    let replan = js.iter().find(|j| j["kind"] == "replan").unwrap();
    assert_eq!(replan["slot"], "2027-01-03T02:00:00.000000Z");
    assert!(replan["plan_id"].is_i64(), "{replan}");
    let cmd = js.iter().find(|j| j["kind"] == "command_plan").unwrap();
    assert_eq!(cmd["slot"], "2027-01-04T00:00:00.000000Z");
}

async fn the_audit_trail_tells_who_did_what_to_a_command_plan_newest_first(store: Arc<dyn Storage>) {
    let (w, c) = served(store, "audit").await;
    let fid = w.formation;
    let (s, _) = c
        .post_as("alice", &format!("/api/v1/formations/{fid}/plans"), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED);
    let path = format!("/api/v1/formations/{fid}/command-plans");
    let (s, first) = c.post_as("alice", &path, &json!({})).await;
    assert_eq!(s, StatusCode::CREATED, "{first}");
    let id1 = first["id"].as_i64().unwrap();
    let empty = json!({});
    let (s, _) = c
        .post_as("bob", &format!("/api/v1/command-plans/{id1}/approve"), &empty)
        .await;
    assert_eq!(s, StatusCode::OK);
    let (s, _) = c
        .post_as(
            "carol",
            &format!("/api/v1/command-plans/{id1}/export?format=csv"),
            &empty,
        )
        .await;
    assert_eq!(s, StatusCode::OK);
    // Half an hour on, dave plans again and drafts; erin approves, carol uplinks it.
    w.clock.set(&at("2027-01-03T12:30:00Z"));
    let (s, _) = c
        .post_as("dave", &format!("/api/v1/formations/{fid}/plans"), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED);
    let (_, second) = c.post_as("dave", &path, &json!({})).await;
    let (s, _) = c
        .post_as(
            "erin",
            &format!("/api/v1/command-plans/{}/approve", second["id"]),
            &empty,
        )
        .await;
    assert_eq!(s, StatusCode::OK);
    let (s, _) = c
        .post_as(
            "carol",
            &format!("/api/v1/command-plans/{}/export?format=json", second["id"]),
            &empty,
        )
        .await;
    assert_eq!(s, StatusCode::OK);
    let (s, log) = c
        .get(&format!(
            "/api/v1/audit?subject_kind=command_plan&subject_id={id1}"
        ))
        .await;
    assert_eq!(s, StatusCode::OK, "{log}");
    let seen: Vec<(&str, &str)> = log
        .as_array()
        .unwrap()
        .iter()
        .map(|e| (e["action"].as_str().unwrap(), e["actor"].as_str().unwrap()))
        .collect();
    assert_eq!(
        seen,
        [
            ("command_plan.replace", "carol"),
            ("command_plan.export", "carol"),
            ("command_plan.approve", "bob"),
            ("command_plan.create", "alice"),
        ]
    );
}

async fn an_unknown_audit_subject_kind_is_refused_naming_the_parameter(store: Arc<dyn Storage>) {
    let (_, c) = served(store, "audit").await;
    let (s, v) = c.get("/api/v1/audit?subject_kind=planet").await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("subject_kind")),
        "{v}"
    );
}

async fn the_fleet_shows_each_satellites_mean_altitude(store: Arc<dyn Storage>) {
    let (_, c) = served(store, "fleet").await;
    let (s, fleet) = c.get("/api/v1/fleet").await;
    assert_eq!(s, StatusCode::OK, "{fleet}");
    let fleet = fleet.as_array().unwrap();
    assert_eq!(fleet.len(), 2);
    // Both on the circular 440 km orbit (the member 100 m lower).
    for e in fleet {
        assert!(
            (e["mean_altitude_km"].as_f64().unwrap() - 440.0).abs() < 15.0,
            "{e}"
        );
    }
}

async fn the_fleet_shows_the_attitude_the_exported_command_plan_commands(store: Arc<dyn Storage>) {
    let (w, c) = served(store, "fleet").await;
    let ctx = &w.ctx;
    plans::plan_formation(ctx, w.formation, plans::MakePlan::default(), &operator("alice"))
        .await
        .unwrap();
    let cp = command_plans::create(
        ctx,
        w.formation,
        CommandPlanRequest::default(),
        &operator("alice"),
    )
    .await
    .unwrap();
    command_plans::approve(ctx, cp.id, &operator("bob"))
        .await
        .unwrap();
    command_plans::export(ctx, cp.id, &operator("carol"), ExportFormat::Csv)
        .await
        .unwrap();
    // The attitude on board mid-week comes from the exported plan.
    w.clock.set(&at("2027-01-06T12:00:00Z"));
    let (s, fleet) = c.get("/api/v1/fleet").await;
    assert_eq!(s, StatusCode::OK, "{fleet}");
    let a = fleet
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["name"] == "cube-a")
        .unwrap();
    assert_eq!(a["attitude"]["command_plan_id"], cp.id, "{a}");
    assert!(
        matches!(a["attitude"]["mode"].as_str(), Some("HIGH_DRAG" | "LOW_DRAG")),
        "{a}"
    );
}

async fn the_history_of_a_formation_shows_each_members_measured_states(store: Arc<dyn Storage>) {
    let (w, c) = served(store, "history").await;
    let (s, h) = c
        .get(&format!("/api/v1/formations/{}/history", w.formation))
        .await;
    assert_eq!(s, StatusCode::OK, "{h}");
    assert_eq!(h["formation_id"], w.formation);
    let member = &h["members"][0];
    assert_eq!(member["satellite_id"], w.ids.1, "{h}");
    let points = member["points"].as_array().unwrap();
    assert_eq!(points.len(), 1, "one tracking epoch: {h}");
    // The member was put 100 m (osculating, same phase) below the chief: mean Δa ≈ −100 m.
    assert!((points[0]["da_m"].as_f64().unwrap() + 100.0).abs() < 30.0, "{h}");
}

async fn a_history_window_that_is_not_an_instant_is_refused_naming_the_parameter(store: Arc<dyn Storage>) {
    let (w, c) = served(store, "history").await;
    let (s, v) = c
        .get(&format!("/api/v1/formations/{}/history?to=tomorrow", w.formation))
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("to")),
        "{v}"
    );
}

async fn a_history_window_ending_before_it_starts_is_refused_naming_from(store: Arc<dyn Storage>) {
    let (w, c) = served(store, "history").await;
    let (s, v) = c
        .get(&format!(
            "/api/v1/formations/{}/history?from=2027-01-03T00:00:00Z&to=2027-01-02T00:00:00Z",
            w.formation
        ))
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("from")),
        "{v}"
    );
}

on_both_backends!(
    a_job_queued_over_http_is_accepted_for_later,
    queueing_a_job_needs_a_signed_in_account,
    a_job_of_an_unknown_kind_is_refused_naming_the_field,
    the_jobs_show_the_slots_the_scheduler_ran,
    the_audit_trail_tells_who_did_what_to_a_command_plan_newest_first,
    an_unknown_audit_subject_kind_is_refused_naming_the_parameter,
    the_fleet_shows_each_satellites_mean_altitude,
    the_fleet_shows_the_attitude_the_exported_command_plan_commands,
    the_history_of_a_formation_shows_each_members_measured_states,
    a_history_window_that_is_not_an_instant_is_refused_naming_the_parameter,
    a_history_window_ending_before_it_starts_is_refused_naming_from,
);
