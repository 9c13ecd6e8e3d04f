#![allow(clippy::unwrap_used, clippy::expect_used)]
// The thresholds compared exactly are constants written as the rule file writes them.
#![allow(clippy::float_cmp)]
//! The alarms over HTTP on both backends: the conditions of the Prometheus rule file judged from
//! the stored state, acknowledged per occurrence by operators (never viewers), in the audit log.
//! Every response is held against openapi.yaml by the client, problems included.
//!
//! Every figure asserted here comes from the rule file (deploy/prometheus/dragfleet-alerts.yml:
//! a warning when the age passes the limit − 86400 s, a page at the limit), from the service's
//! documented default limit (max_tracking_age_h = 72 h) or from the instants the test itself
//! stored; none is read back from the code under test.

mod common;

use std::collections::BTreeMap;
use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::{Value, json};

use common::Client;
use common::world::{E0, R0, at, fail_at, gps, post_gps, world};
use dragfleet::model::Epoch;
use dragfleet::model::account::Role;
use dragfleet::model::audit::{AuditDetail, NewAudit, SubjectKind};
use dragfleet::model::drift::DriftFlag;
use dragfleet::model::job::{JobKind, JobReason, NewJob};
use dragfleet::ops::alarms::{COMMAND_PLAN_RUNNING_OUT_S, TRACKING_STALE_LEAD_S};
use dragfleet::storage::Storage;

/// The service's default tracking age limit, max_tracking_age_h (README, config): 72 h.
const LIMIT_H: f64 = 72.0;
/// The rule file's lead of DragfleetTrackingStale: `dragfleet_tracking_age_limit_seconds - 86400`.
const STALE_LEAD_H: f64 = 24.0;

/// The rule file: alert name → (expression, severity).
fn rules() -> BTreeMap<String, (String, String)> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../deploy/prometheus/dragfleet-alerts.yml"
    );
    let doc: Value = serde_norway::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut out = BTreeMap::new();
    for g in doc["groups"].as_array().unwrap() {
        for r in g["rules"].as_array().unwrap() {
            out.insert(
                r["alert"].as_str().unwrap().to_owned(),
                (
                    r["expr"].as_str().unwrap().to_owned(),
                    r["labels"]["severity"].as_str().unwrap().to_owned(),
                ),
            );
        }
    }
    out
}

/// Hours after the world's start (E0, the tracking epoch).
fn e0_plus_h(hours: f64) -> Epoch {
    at(E0).plus_seconds(hours * 3600.0)
}

/// An instant as the wire writes it (ISO 8601 UTC with Z), from the calendar: chrono, not the
/// service's Epoch.
fn iso_plus_h(hours: f64) -> String {
    let t = chrono::DateTime::parse_from_rfc3339(E0).unwrap()
        + chrono::Duration::milliseconds((hours * 3_600_000.0).round() as i64);
    t.with_timezone(&chrono::Utc)
        .format("%Y-%m-%dT%H:%M:%S%.6fZ")
        .to_string()
}

/// The active alarms, and each one's rule held against the rule file: it exists there, and its
/// severity is the rule's (`page` is critical).
async fn alarms(c: &Client) -> Vec<Value> {
    let (s, v) = c.get("/api/v1/alarms").await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let rules = rules();
    let list = v["alarms"].as_array().unwrap().clone();
    for a in &list {
        let (_, severity) = rules
            .get(a["rule"].as_str().unwrap())
            .unwrap_or_else(|| panic!("no rule {} in the rule file", a["rule"]));
        let want = if severity == "page" { "critical" } else { "warning" };
        assert_eq!(a["severity"], want, "{a}");
    }
    list
}

fn keys(list: &[Value]) -> Vec<&str> {
    list.iter().map(|a| a["key"].as_str().unwrap()).collect()
}

fn acknowledge_path(key: &str) -> String {
    format!("/api/v1/alarms/{key}/acknowledge")
}

async fn stale_tracking_raises_a_warning_a_day_before_the_limit_and_a_critical_alarm_at_it(
    store: Arc<dyn Storage>,
) {
    let w = world(store, json!({"name": "stale"})).await;
    let c = Client::new(&w.ctx);
    let (a, b) = w.ids;

    // 47 h: within the limit less a day (48 h); nothing else is wrong in the world.
    w.clock.set(&e0_plus_h(LIMIT_H - STALE_LEAD_H - 1.0));
    let (s, v) = c.get("/api/v1/alarms").await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["alarms"], json!([]), "{v}");
    assert_eq!(v["generated_at"], json!(iso_plus_h(47.0)));

    // 49 h: both satellites warn, since the tracking epoch + 48 h; the age is in the message.
    w.clock.set(&e0_plus_h(49.0));
    let list = alarms(&c).await;
    assert_eq!(
        keys(&list),
        vec![
            format!("tracking_stale:satellite:{a}"),
            format!("tracking_stale:satellite:{b}")
        ]
    );
    for (x, (name, norad)) in list.iter().zip([("cube-a", 70001), ("cube-b", 70002)]) {
        assert_eq!(x["rule"], "DragfleetTrackingStale");
        assert_eq!(x["since"], json!(iso_plus_h(48.0)), "{x}");
        assert_eq!(x["subject"]["kind"], "satellite");
        assert_eq!(x["subject"]["name"], name);
        assert_eq!(x["acknowledged"], Value::Null);
        let m = x["message"].as_str().unwrap();
        assert!(m.contains(&format!("{name} (NORAD {norad})")), "{m}");
        // 49 h old, refused past 72 h, 23 h from now.
        assert!(
            m.contains("49.0 h old") && m.contains("72 h") && m.contains("23.0 h"),
            "{m}"
        );
    }

    // 73 h: past the limit: the critical alarm, since the epoch + 72 h, replaces the warning.
    w.clock.set(&e0_plus_h(73.0));
    let list = alarms(&c).await;
    assert_eq!(
        keys(&list),
        vec![
            format!("tracking_too_old:satellite:{a}"),
            format!("tracking_too_old:satellite:{b}")
        ]
    );
    for x in &list {
        assert_eq!(x["severity"], "critical");
        assert_eq!(x["since"], json!(iso_plus_h(LIMIT_H)), "{x}");
        assert!(x["message"].as_str().unwrap().contains("73.0 h old"), "{x}");
    }
}

async fn acknowledging_records_the_actor_in_the_audit_log_and_marks_the_alarm_acknowledged(
    store: Arc<dyn Storage>,
) {
    let w = world(store, json!({"name": "ack"})).await;
    let c = Client::new(&w.ctx);
    let (a, b) = w.ids;
    w.clock.set(&e0_plus_h(49.0));
    let key = format!("tracking_stale:satellite:{a}");
    let olga = c.as_role("olga", Role::Operator);
    let (s, v) = olga
        .post_json(
            &acknowledge_path(&key),
            &json!({"comment": "  provider feed restarted  "}),
        )
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["key"], json!(key));
    assert_eq!(v["acknowledged"]["by"], "olga");
    assert_eq!(v["acknowledged"]["at"], json!(iso_plus_h(49.0)));
    assert_eq!(v["acknowledged"]["comment"], "provider feed restarted");

    // Listed acknowledged; the other satellite's is not. An empty body acknowledges it, with no
    // comment.
    let list = alarms(&c).await;
    assert_eq!(list[0]["acknowledged"]["by"], "olga", "{list:?}");
    assert_eq!(list[1]["acknowledged"], Value::Null, "{list:?}");
    let other = format!("tracking_stale:satellite:{b}");
    let (s, _, text) = olga.request("POST", &acknowledge_path(&other), &[], None).await;
    assert_eq!(s, StatusCode::OK, "{text}");
    let v: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["acknowledged"]["comment"], Value::Null);

    // In the audit log of the satellite, as olga's, with the occurrence and the comment.
    let (s, log) = c
        .get(&format!("/api/v1/audit?subject_kind=satellite&subject_id={a}"))
        .await;
    assert_eq!(s, StatusCode::OK, "{log}");
    let e = &log[0];
    assert_eq!(
        (&e["action"], &e["actor"]),
        (&json!("alarm.acknowledge"), &json!("olga")),
        "{log}"
    );
    assert_eq!(e["detail"]["key"], json!(key));
    assert_eq!(e["detail"]["since"], json!(iso_plus_h(48.0)));
    assert_eq!(e["detail"]["comment"], "provider feed restarted");

    // The same occurrence again: a conflict, naming who acknowledged it.
    let (s, v) = olga.post_json(&acknowledge_path(&key), &json!({})).await;
    assert_eq!(s, StatusCode::CONFLICT, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:conflict");
    assert!(v["detail"].as_str().unwrap().contains("olga"), "{v}");
}

async fn a_viewer_cannot_acknowledge_and_a_bad_comment_is_refused(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "viewer"})).await;
    let c = Client::new(&w.ctx);
    w.clock.set(&e0_plus_h(49.0));
    let key = format!("tracking_stale:satellite:{}", w.ids.0);
    let (s, v) = c
        .as_role("vera", Role::Viewer)
        .post_json(&acknowledge_path(&key), &json!({"comment": "seen"}))
        .await;
    assert_eq!(s, StatusCode::FORBIDDEN, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:forbidden");
    // A viewer still reads them.
    let (s, v) = c.as_role("vera", Role::Viewer).get("/api/v1/alarms").await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["alarms"][0]["acknowledged"], Value::Null);

    let olga = c.as_role("olga", Role::Operator);
    for (body, field) in [
        (json!({"comment": "x".repeat(501)}), "comment"),
        (json!({"comment": "a\u{7}b"}), "comment"),
        (json!({"note": "?"}), "note"),
    ] {
        let (s, v) = olga.post_json(&acknowledge_path(&key), &body).await;
        assert_eq!(s, StatusCode::BAD_REQUEST, "{v}");
        assert_eq!(v["field"], field, "{v}");
    }
    assert_eq!(alarms(&c).await[0]["acknowledged"], Value::Null);
}

async fn acknowledging_an_alarm_that_is_not_active_answers_a_problem(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "inactive"})).await;
    let c = Client::new(&w.ctx).as_role("olga", Role::Operator);
    // One hour after the tracking epoch: nothing is stale.
    w.clock.set(&e0_plus_h(1.0));
    for key in [
        format!("tracking_stale:satellite:{}", w.ids.0),
        "no-such-alarm".to_owned(),
    ] {
        let (s, v) = c.post_json(&acknowledge_path(&key), &json!({})).await;
        assert_eq!(s, StatusCode::NOT_FOUND, "{v}");
        assert_eq!(v["type"], "urn:dragfleet:problem:not-found");
        assert_eq!(v["status"], 404);
        assert!(v["detail"].as_str().unwrap().contains(&key), "{v}");
    }
    let (s, log) = c.get("/api/v1/audit?subject_kind=satellite").await;
    assert_eq!(s, StatusCode::OK);
    assert!(
        log.as_array()
            .unwrap()
            .iter()
            .all(|e| e["action"] != "alarm.acknowledge"),
        "{log}"
    );
}

/// Fresh GPS states of the world's two satellites at `hours` after E0 (the chief's circular
/// orbit and the member 100 m below it, as the world's own).
async fn fresh_tracking(w: &common::world::World, hours: f64) {
    let epoch = iso_plus_h(hours);
    let r = post_gps(
        &w.ctx,
        vec![gps(70001, &epoch, R0, 0.0), gps(70002, &epoch, R0 - 100.0, 0.0)],
    )
    .await;
    assert_eq!(r.accepted, 2, "{r:?}");
}

async fn the_alarm_clears_when_fresh_tracking_arrives(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "fresh"})).await;
    let c = Client::new(&w.ctx);
    w.clock.set(&e0_plus_h(49.0));
    assert_eq!(alarms(&c).await.len(), 2);
    fresh_tracking(&w, 49.0).await;
    assert_eq!(alarms(&c).await, Vec::<Value>::new());
}

async fn an_acknowledgement_does_not_carry_over_to_the_next_occurrence(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "again"})).await;
    let c = Client::new(&w.ctx);
    let key = format!("tracking_stale:satellite:{}", w.ids.0);
    w.clock.set(&e0_plus_h(49.0));
    let (s, v) = c
        .as_role("olga", Role::Operator)
        .post_json(&acknowledge_path(&key), &json!({"comment": "known"}))
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");

    // Fresh tracking at 49 h clears it; 49 h later that tracking is stale in its turn: a new
    // occurrence, since 49 h + 48 h, unacknowledged.
    fresh_tracking(&w, 49.0).await;
    assert!(alarms(&c).await.is_empty());
    w.clock.set(&e0_plus_h(98.0));
    let list = alarms(&c).await;
    let again = list.iter().find(|a| a["key"] == json!(key)).unwrap();
    assert_eq!(again["since"], json!(iso_plus_h(97.0)));
    assert_eq!(again["acknowledged"], Value::Null, "{again}");
}

async fn drift_and_jobs_raise_formation_alarms_since_their_first_instant(store: Arc<dyn Storage>) {
    let w = world(store.clone(), json!({"name": "jobs"})).await;
    let c = Client::new(&w.ctx);
    let fid = w.formation;
    let job = |kind, hours: f64| NewJob {
        formation_id: fid,
        kind,
        slot: e0_plus_h(hours),
        reason: JobReason::Manual,
        max_attempts: 1,
    };
    // E0 + 1 h: a re-plan fails for good. E0 + 2 h: a command plan is queued, due then.
    let j1 = store
        .enqueue_job(&job(JobKind::Replan, 1.0), e0_plus_h(1.0))
        .await
        .unwrap()
        .unwrap();
    fail_at(&store, j1.id, e0_plus_h(1.0)).await;
    store
        .enqueue_job(&job(JobKind::CommandPlan, 2.0), e0_plus_h(2.0))
        .await
        .unwrap()
        .unwrap();
    // E0 + 3 h: the drift watch raises the flag; at E0 + 4 h again, with a larger departure.
    for (hours, dtheta) in [(3.0, 0.02), (4.0, 0.03)] {
        let flag = DriftFlag {
            detected_at: e0_plus_h(hours),
            satellite_id: w.ids.1,
            tracking_epoch: at(E0),
            dtheta_departure_deg: dtheta,
            da_departure_m: 5.0,
            drift_dtheta_deg: 0.01,
            drift_da_m: 100.0,
            plan_id: 1,
            command_plan_id: None,
            replan_job_id: None,
            conjunction: None,
        };
        let audit = NewAudit {
            actor: "drift-watch".into(),
            subject_kind: SubjectKind::Formation,
            subject_id: fid,
            detail: AuditDetail::FormationDrift(flag.clone()),
        };
        store
            .set_drift(fid, Some(&flag), &audit, e0_plus_h(hours))
            .await
            .unwrap();
    }

    // E0 + 5 h: the failure since its end, the command plan job since its run_after + the
    // 900 s grace of the gauge's help, the drift since its first raise; oldest first.
    w.clock.set(&e0_plus_h(5.0));
    let list = alarms(&c).await;
    assert_eq!(
        keys(&list),
        vec![
            format!("job_failed:formation:{fid}:replan"),
            format!("jobs_overdue:formation:{fid}:command_plan"),
            format!("drift:formation:{fid}"),
        ]
    );
    let since: Vec<&Value> = list.iter().map(|a| &a["since"]).collect();
    assert_eq!(
        since,
        vec![
            &json!(iso_plus_h(1.0)),
            &json!(iso_plus_h(2.25)),
            &json!(iso_plus_h(3.0))
        ]
    );
    for a in &list {
        assert_eq!(a["subject"]["kind"], "formation");
        assert_eq!(a["subject"]["id"], fid);
        assert_eq!(a["subject"]["name"], "pair-jobs");
    }
    // 0.03° against 0.01°: three times the threshold (Δa 5 m of 100 m is less).
    assert!(
        list[2]["message"].as_str().unwrap().contains("3.00 times"),
        "{}",
        list[2]["message"]
    );
    // The command plan job was due at E0 + 2 h: 3.0 h ago.
    assert!(
        list[1]["message"].as_str().unwrap().contains("3.0 h ago"),
        "{}",
        list[1]["message"]
    );
}

on_both_backends!(
    stale_tracking_raises_a_warning_a_day_before_the_limit_and_a_critical_alarm_at_it,
    acknowledging_records_the_actor_in_the_audit_log_and_marks_the_alarm_acknowledged,
    a_viewer_cannot_acknowledge_and_a_bad_comment_is_refused,
    acknowledging_an_alarm_that_is_not_active_answers_a_problem,
    the_alarm_clears_when_fresh_tracking_arrives,
    an_acknowledgement_does_not_carry_over_to_the_next_occurrence,
    drift_and_jobs_raise_formation_alarms_since_their_first_instant,
);

#[test]
fn the_alarm_thresholds_are_the_rule_files() {
    let rules = rules();
    let (stale, _) = &rules["DragfleetTrackingStale"];
    assert!(
        stale.contains("dragfleet_tracking_age_limit_seconds - 86400"),
        "{stale}"
    );
    assert_eq!(TRACKING_STALE_LEAD_S, 86_400.0);
    assert_eq!(TRACKING_STALE_LEAD_S, STALE_LEAD_H * 3600.0);
    let (too_old, _) = &rules["DragfleetTrackingTooOldToPlan"];
    assert!(
        too_old.contains(">= on (job, instance) group_left () dragfleet_tracking_age_limit_seconds"),
        "{too_old}"
    );
    let (running_out, _) = &rules["DragfleetCommandPlanRunningOut"];
    assert!(running_out.contains("< 2 * 86400"), "{running_out}");
    assert_eq!(COMMAND_PLAN_RUNNING_OUT_S, 2.0 * 86_400.0);
}
