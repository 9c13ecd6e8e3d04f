#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Command plans over HTTP on both backends: signed-in accounts and reserved names, drafting
//! from a plan, approval by another account (403 for the creator, 409 twice), exports in CSV,
//! JSON and Open MCT and their re-download, replacement on export, and two approvals at once.

mod common;

use std::sync::Arc;

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use serde_json::{Value, json};

use common::Client;
use common::world::{World, at, check_commands, world};
use dragfleet::model::command_plan::CommandDocument;
use dragfleet::model::plan::PlanResult;
use dragfleet::storage::Storage;

/// The plan's start (now on the world's clock, its tracking epoch): the command window's.
const START: &str = "2027-01-03T12:00:00.000000Z";

/// The world and a plan made over HTTP by alice.
struct Planned {
    w: World,
    c: Client,
    plan: Value,
}

async fn planned(store: Arc<dyn Storage>) -> Planned {
    let w = world(store, json!({"name": "life"})).await;
    let c = Client::new(&w.ctx);
    let (s, plan) = c
        .post_as(
            "alice",
            &format!("/api/v1/formations/{}/plans", w.formation),
            &json!({}),
        )
        .await;
    assert_eq!(s, StatusCode::CREATED, "{plan}");
    Planned { w, c, plan }
}

impl Planned {
    /// `/api/v1/formations/{id}/command-plans`.
    fn path(&self) -> String {
        format!("/api/v1/formations/{}/command-plans", self.w.formation)
    }

    /// A draft by `user`, which must be created.
    async fn draft(&self, user: &str, body: Value) -> Value {
        let (s, cp) = self.c.post_as(user, &self.path(), &body).await;
        assert_eq!(s, StatusCode::CREATED, "{cp}");
        cp
    }

    async fn approve(&self, user: &str, id: i64) -> (StatusCode, Value) {
        self.c
            .post_as(user, &format!("/api/v1/command-plans/{id}/approve"), &json!({}))
            .await
    }

    /// POST …/export?format= as `user`: (status, content type, body).
    async fn export(&self, user: &str, id: i64, format: &str) -> (StatusCode, String, String) {
        self.c
            .as_user(user)
            .request(
                "POST",
                &format!("/api/v1/command-plans/{id}/export?format={format}"),
                &[],
                None,
            )
            .await
    }

    /// GET …/export?format=: (status, content type, body).
    async fn download(&self, id: i64, format: &str) -> (StatusCode, String, String) {
        self.c
            .request(
                "GET",
                &format!("/api/v1/command-plans/{id}/export?format={format}"),
                &[],
                None,
            )
            .await
    }
}

/// The week's draft by alice, approved by bob.
async fn approved(store: Arc<dyn Storage>) -> (Planned, Value) {
    let p = planned(store).await;
    let cp = p.draft("alice", json!({"days": 7})).await;
    let (s, v) = p.approve("bob", cp["id"].as_i64().unwrap()).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    (p, cp)
}

/// The same, exported by carol as CSV.
async fn exported(store: Arc<dyn Storage>) -> (Planned, Value) {
    let (p, cp) = approved(store).await;
    let (s, _, csv) = p.export("carol", cp["id"].as_i64().unwrap(), "csv").await;
    assert_eq!(s, StatusCode::OK, "{csv}");
    (p, cp)
}

/// Passes of a command plan (as served) checked against its plan (as served): see
/// `common::world::check_commands`.
fn passes_flying_the_plan(cp: &Value, plan: &Value) -> usize {
    let doc: CommandDocument = serde_json::from_value(cp.clone()).unwrap();
    let result: PlanResult = serde_json::from_value(plan["result"].clone()).unwrap();
    let (end, epoch) = (
        at(cp["end"].as_str().unwrap()),
        at(plan["epoch"].as_str().unwrap()),
    );
    check_commands(&doc, end, epoch, &result, 120.0)
}

async fn a_command_plan_needs_a_signed_in_account(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let (s, v) = p.c.anonymous().post_json(&p.path(), &json!({})).await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
}

async fn no_account_may_take_a_name_the_service_writes_as_itself(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    // The service's own names and their lookalikes would read as the service in the audit log.
    for name in ["scheduler", "Scheduler.", "cli@", "anonymous_", "drift_watch"] {
        let body = json!({"name": name, "role": "operator", "password": "a long enough password"});
        let (s, v) = p.c.post_json("/api/v1/accounts", &body).await;
        assert_eq!(
            (s, v["field"].as_str()),
            (StatusCode::BAD_REQUEST, Some("name")),
            "{name}: {v}"
        );
    }
}

async fn its_author_in_other_letters_cannot_approve_or_export_a_command_plan(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let cp = p.draft("alice", json!({})).await;
    let id = cp["id"].as_i64().unwrap();
    // Account names are one account whatever their case: ALICE is alice.
    let (s, v) = p.approve("ALICE", id).await;
    assert_eq!(s, StatusCode::FORBIDDEN, "{v}");
    let (s, v) = p.approve("bob", id).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (s, _, text) = p.export("Alice", id, "json").await;
    assert_eq!(
        s,
        StatusCode::FORBIDDEN,
        "the author cannot export either: {text}"
    );
    let (s, _, text) = p.export("carol", id, "json").await;
    assert_eq!(s, StatusCode::OK, "{text}");
}

async fn a_command_plan_starting_in_the_past_is_refused_naming_start(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let (s, v) =
        p.c.post_as("alice", &p.path(), &json!({"start": "2027-01-01T00:00:00Z"}))
            .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("start")),
        "in the past: {v}"
    );
}

async fn a_command_plan_after_its_plans_first_orbit_is_refused_naming_the_plan(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    // Three hours after the plan's start (its first orbit is ~93 min at 440 km).
    let (s, v) =
        p.c.post_as("alice", &p.path(), &json!({"start": "2027-01-03T15:00:00Z"}))
            .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::UNPROCESSABLE_ENTITY, Some("plan_id")),
        "{v}"
    );
    assert!(v["detail"].as_str().unwrap().contains("first orbit"), "{v}");
}

async fn a_command_plan_is_drafted_flying_its_plan(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let cp = p.draft("alice", json!({"days": 7})).await;
    assert_eq!(cp["state"], "draft");
    assert_eq!(
        (cp["start"].as_str(), cp["end"].as_str()),
        (Some(START), Some("2027-01-10T12:00:00.000000Z"))
    );
    // ~110 passes a week per satellite, nearly all flown exactly as planned.
    let checked = passes_flying_the_plan(&cp, &p.plan);
    assert!(checked > 180, "{checked}");
}

async fn a_command_plan_is_centred_on_the_descending_node_by_default(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let cp = p.draft("alice", json!({})).await;
    assert_eq!(
        cp["placement"]["mode"], "argument_of_latitude",
        "{}",
        cp["placement"]
    );
    // 180°: the descending node.
    assert_eq!(cp["placement"]["center_deg"], 180.0, "{}", cp["placement"]);
}

async fn only_an_approved_command_plan_is_exported(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let cp = p.draft("alice", json!({})).await;
    let (s, _, v) = p.export("bob", cp["id"].as_i64().unwrap(), "csv").await;
    assert_eq!(s, StatusCode::CONFLICT, "only an approved plan is exported: {v}");
}

async fn its_creator_cannot_approve_a_command_plan(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let cp = p.draft("alice", json!({})).await;
    let (s, v) = p.approve("alice", cp["id"].as_i64().unwrap()).await;
    assert_eq!(s, StatusCode::FORBIDDEN, "its creator cannot approve it: {v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:forbidden", "{v}");
}

async fn approving_a_command_plan_needs_a_signed_in_account(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let cp = p.draft("alice", json!({})).await;
    let (s, v) =
        p.c.anonymous()
            .post_json(&format!("/api/v1/command-plans/{}/approve", cp["id"]), &json!({}))
            .await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
}

async fn another_operator_approves_a_command_plan(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let cp = p.draft("alice", json!({})).await;
    let (s, v) = p.approve("bob", cp["id"].as_i64().unwrap()).await;
    assert_eq!(
        (s, v["state"].as_str(), v["approved_by"].as_str()),
        (StatusCode::OK, Some("approved"), Some("bob")),
        "{v}"
    );
}

async fn a_demo_approval_is_refused_outside_demo_mode_and_a_bad_flag_is_named(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let cp = p.draft("alice", json!({})).await;
    let id = cp["id"].as_i64().unwrap();
    let (s, v) =
        p.c.post_as(
            "bob",
            &format!("/api/v1/command-plans/{id}/approve?demo=true"),
            &json!({}),
        )
        .await;
    assert_eq!(
        s,
        StatusCode::FORBIDDEN,
        "only `dragfleet demo` takes demo approvals: {v}"
    );
    assert!(v["detail"].as_str().unwrap().contains("dragfleet demo"), "{v}");
    let (s, v) =
        p.c.post_as(
            "bob",
            &format!("/api/v1/command-plans/{id}/approve?demo=yes"),
            &json!({}),
        )
        .await;
    assert!(s.is_client_error(), "{s}: {v}");
    assert_eq!(v["field"], "demo", "{v}");
    // Nothing was approved by either.
    let (s, v) =
        p.c.post_as(
            "bob",
            &format!("/api/v1/command-plans/{id}/approve?demo=false"),
            &json!({}),
        )
        .await;
    assert_eq!(
        (s, v["state"].as_str()),
        (StatusCode::OK, Some("approved")),
        "{v}"
    );
}

async fn a_command_plan_is_approved_once(store: Arc<dyn Storage>) {
    let (p, cp) = approved(store).await;
    let (s, v) = p.approve("carol", cp["id"].as_i64().unwrap()).await;
    assert_eq!(s, StatusCode::CONFLICT, "approved once: {v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:conflict", "{v}");
}

async fn a_command_plan_not_yet_exported_cannot_be_downloaded(store: Arc<dyn Storage>) {
    let (p, cp) = approved(store).await;
    let (s, _, v) = p.download(cp["id"].as_i64().unwrap(), "csv").await;
    assert_eq!(s, StatusCode::CONFLICT, "{v}");
}

async fn a_csv_export_has_one_row_per_command(store: Arc<dyn Storage>) {
    let (p, cp) = approved(store).await;
    let (s, ct, csv) = p.export("carol", cp["id"].as_i64().unwrap(), "csv").await;
    assert_eq!(s, StatusCode::OK, "{csv}");
    assert!(ct.starts_with("text/csv"), "{ct}");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "satellite,norad_id,time_utc,command,orbit,duty");
    let total: u64 = cp["satellites"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["commands_count"].as_u64().unwrap())
        .sum();
    assert_eq!(lines.len() as u64 - 1, total);
    // The chief's first command, at the window's start.
    let row: Vec<&str> = lines[1].split(',').collect();
    assert_eq!((row[0], row[1], row[2]), ("cube-a", "70001", START));
}

async fn an_export_records_who_exported_it(store: Arc<dyn Storage>) {
    let (p, cp) = exported(store).await;
    let (s, v) = p.c.get(&format!("/api/v1/command-plans/{}", cp["id"])).await;
    assert_eq!(
        (s, v["state"].as_str(), v["exported_by"].as_str()),
        (StatusCode::OK, Some("on_board"), Some("carol")),
        "{v}"
    );
}

async fn an_export_is_served_as_an_attachment(store: Arc<dyn Storage>) {
    let (p, cp) = approved(store).await;
    let req = Request::post(format!("/api/v1/command-plans/{}/export?format=csv", cp["id"]))
        .body(Body::empty())
        .unwrap();
    let resp = p.c.as_user("carol").raw(req).await;
    assert_eq!(resp.status(), StatusCode::OK);
    let disposition = resp
        .headers()
        .get(header::CONTENT_DISPOSITION)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("");
    assert!(
        disposition.starts_with("attachment; filename=\""),
        "{disposition:?}"
    );
}

async fn an_exported_command_plan_downloads_again_as_open_mct(store: Arc<dyn Storage>) {
    let (p, cp) = exported(store).await;
    let (s, _, text) = p.download(cp["id"].as_i64().unwrap(), "openmct").await;
    assert_eq!(s, StatusCode::OK, "{text}");
    let mct: Value = serde_json::from_str(&text).unwrap();
    // One group per satellite, one activity per command.
    let acts = mct["cube-a (70001)"].as_array().unwrap();
    assert_eq!(
        acts.len() as u64,
        cp["satellites"][0]["commands_count"].as_u64().unwrap()
    );
    for a in acts {
        assert!(a["end"].as_i64().unwrap() > a["start"].as_i64().unwrap(), "{a}");
        assert_eq!(a["type"], "cube-a (70001)");
        assert!(a["color"].is_string() && a["textColor"].is_string(), "{a}");
    }
}

async fn an_exported_command_plan_downloads_again_as_json(store: Arc<dyn Storage>) {
    let (p, cp) = exported(store).await;
    let (s, _, text) = p.download(cp["id"].as_i64().unwrap(), "json").await;
    assert_eq!(s, StatusCode::OK, "{text}");
    let js: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(js["satellites"][1]["norad_id"], 70002);
}

async fn an_unknown_export_format_is_refused_naming_it(store: Arc<dyn Storage>) {
    let (p, cp) = exported(store).await;
    let (s, _, text) = p.download(cp["id"].as_i64().unwrap(), "pdf").await;
    let v: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("format")),
        "{v}"
    );
}

async fn the_next_command_plan_replaces_the_one_on_board_when_it_is_exported(store: Arc<dyn Storage>) {
    let (p, first) = exported(store).await;
    // From a newer plan, half an hour on.
    p.w.clock.set(&at("2027-01-03T12:30:00Z"));
    let (s, v) =
        p.c.post_as(
            "dave",
            &format!("/api/v1/formations/{}/plans", p.w.formation),
            &json!({}),
        )
        .await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    let second = p.draft("dave", json!({})).await;
    let id2 = second["id"].as_i64().unwrap();
    let (s, v) = p.approve("erin", id2).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (_, v) = p.c.get(&format!("/api/v1/command-plans/{}", first["id"])).await;
    assert_eq!(
        (v["state"].as_str(), v["replaced_by"].as_i64()),
        (Some("on_board"), None),
        "approving does not displace what is on board: {v}"
    );
    let (s, _, text) = p.export("carol", id2, "json").await;
    assert_eq!(s, StatusCode::OK, "{text}");
    let (_, v) = p.c.get(&format!("/api/v1/command-plans/{}", first["id"])).await;
    assert_eq!(
        (v["state"].as_str(), v["replaced_by"].as_i64()),
        (Some("replaced"), Some(id2)),
        "{v}"
    );
}

async fn a_draft_from_a_plan_that_is_no_longer_the_latest_is_outdated_and_refused(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    let cp = p.draft("alice", json!({})).await;
    let (s, v) =
        p.c.post_as(
            "dave",
            &format!("/api/v1/formations/{}/plans", p.w.formation),
            &json!({}),
        )
        .await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    let (_, v) = p.c.get(&format!("/api/v1/command-plans/{}", cp["id"])).await;
    assert_eq!(v["state"], "outdated", "{v}");
    assert!(v["outdated_because"].as_str().unwrap().contains("latest"), "{v}");
    let (s, v) = p.approve("bob", cp["id"].as_i64().unwrap()).await;
    assert_eq!(s, StatusCode::CONFLICT, "{v}");
    assert!(v["detail"].as_str().unwrap().contains("outdated"), "{v}");
}

async fn two_drafts_approved_at_once_leave_one_plan_current(store: Arc<dyn Storage>) {
    let p = planned(store).await;
    // Two drafts approved at once by two operators: one ends approved, the other replaced.
    let d1 = p.draft("alice", json!({})).await;
    let d2 = p.draft("alice", json!({})).await;
    let (id1, id2) = (d1["id"].as_i64().unwrap(), d2["id"].as_i64().unwrap());
    let (r1, r2) = tokio::join!(p.approve("bob", id1), p.approve("carol", id2));
    assert_eq!((r1.0, r2.0), (StatusCode::OK, StatusCode::OK), "{r1:?} {r2:?}");
    let (_, all) = p.c.get(&p.path()).await;
    let current: Vec<_> = all
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["state"] == "approved")
        .collect();
    assert_eq!(current.len(), 1, "{all}");
}

on_both_backends!(
    a_command_plan_needs_a_signed_in_account,
    a_demo_approval_is_refused_outside_demo_mode_and_a_bad_flag_is_named,
    no_account_may_take_a_name_the_service_writes_as_itself,
    its_author_in_other_letters_cannot_approve_or_export_a_command_plan,
    a_command_plan_starting_in_the_past_is_refused_naming_start,
    a_command_plan_after_its_plans_first_orbit_is_refused_naming_the_plan,
    a_command_plan_is_drafted_flying_its_plan,
    a_command_plan_is_centred_on_the_descending_node_by_default,
    only_an_approved_command_plan_is_exported,
    its_creator_cannot_approve_a_command_plan,
    approving_a_command_plan_needs_a_signed_in_account,
    another_operator_approves_a_command_plan,
    a_command_plan_is_approved_once,
    a_command_plan_not_yet_exported_cannot_be_downloaded,
    a_csv_export_has_one_row_per_command,
    an_export_records_who_exported_it,
    an_export_is_served_as_an_attachment,
    an_exported_command_plan_downloads_again_as_open_mct,
    an_exported_command_plan_downloads_again_as_json,
    an_unknown_export_format_is_refused_naming_it,
    the_next_command_plan_replaces_the_one_on_board_when_it_is_exported,
    a_draft_from_a_plan_that_is_no_longer_the_latest_is_outdated_and_refused,
    two_drafts_approved_at_once_leave_one_plan_current,
);
