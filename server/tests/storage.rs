#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The storage trait, one suite on both backends: uniqueness, documents and instants round trip
//! exactly, ranges of tracking, jobs unique per slot and fenced by their lease, the audit log,
//! alarm acknowledgements per occurrence.

mod common;

use std::sync::Arc;

use serde_json::json;

use common::world::at;
use dragfleet::model::Epoch;
use dragfleet::model::alarm::{AlarmAck, NewAlarmAck};
use dragfleet::model::audit::{AuditDetail, NewAudit, SubjectKind};
use dragfleet::model::drift::DriftFlag;
use dragfleet::model::formation::{Formation, FormationSpec, MemberTarget};
use dragfleet::model::job::{JobFence, JobKind, JobOutcome, JobReason, JobState, NewJob};
use dragfleet::model::satellite::{SatelliteFields, SatelliteInput};
use dragfleet::model::tracking::{InsertOutcome, NewTrackingRecord, RecordFormat};
use dragfleet::storage::{Storage, StoreError};
use flight_dynamics::mean_elements::MeanElements;

fn fields(name: &str, norad: i64) -> SatelliteFields {
    serde_json::from_value::<SatelliteInput>(common::world::cubesat(name, norad))
        .unwrap()
        .validate()
        .unwrap()
}

fn record(satellite_id: i64, epoch: &str, raw: &str) -> NewTrackingRecord {
    NewTrackingRecord {
        satellite_id,
        format: RecordFormat::Gps,
        source: None,
        raw: raw.into(),
        raw_sha256: format!("sha-{raw}"),
        epoch: at(epoch),
        frame: "GCRF".into(),
        mean: MeanElements {
            a_m: 6.8e6,
            e: 1e-3,
            i_rad: 0.9,
            raan_rad: 1.0,
            theta_rad: 2.0,
            argp_rad: Some(1.0),
        },
    }
}

async fn names_and_catalog_numbers_are_unique(store: Arc<dyn Storage>) {
    let t = at("2027-01-01T00:00:00Z");
    let a = store
        .create_satellite(&fields("a", 1), t, "tester")
        .await
        .unwrap();
    for dup in [fields("a", 2), fields("b", 1)] {
        let e = store.create_satellite(&dup, t, "tester").await.unwrap_err();
        assert!(matches!(e, StoreError::Conflict(_)), "{e:?}");
    }
    assert_eq!(store.get_satellite(a.id).await.unwrap().unwrap(), a);
    assert_eq!(store.satellite_by_norad(1).await.unwrap().unwrap().id, a.id);
    assert_eq!(store.satellite_by_name("a").await.unwrap().unwrap().id, a.id);
    let e = store
        .update_satellite(4242, &fields("c", 3), t, "tester")
        .await
        .unwrap_err();
    assert!(matches!(e, StoreError::NotFound(_)));
}

async fn tracking_is_deduplicated_and_read_by_epoch_range(store: Arc<dyn Storage>) {
    let t = at("2027-01-01T00:00:00Z");
    let s = store
        .create_satellite(&fields("a", 1), t, "tester")
        .await
        .unwrap();
    let recs = [
        record(s.id, "2027-01-02T00:00:00Z", "x"),
        record(s.id, "2027-01-03T00:00:00.123456Z", "y"),
        record(s.id, "2027-01-02T00:00:00Z", "x"),
    ];
    let out = store.insert_tracking(&recs, t, "tester").await.unwrap();
    let InsertOutcome::Inserted(x) = out[0] else {
        panic!("{out:?}")
    };
    assert!(matches!(out[1], InsertOutcome::Inserted(_)));
    assert_eq!(out[2], InsertOutcome::Duplicate(x));
    let all = store.tracking_between(s.id, None, None).await.unwrap();
    assert_eq!(all.len(), 2);
    assert_eq!(
        all[1].record, recs[1],
        "stored and read back exactly, epoch to the microsecond"
    );
    assert_eq!(all[1].received_at, t);
    // Both ends are inclusive.
    let one = store
        .tracking_between(
            s.id,
            Some(at("2027-01-03T00:00:00.123456Z")),
            Some(at("2027-01-03T00:00:00.123456Z")),
        )
        .await
        .unwrap();
    assert_eq!(one.len(), 1);
    assert_eq!(
        store.latest_tracking(s.id).await.unwrap().unwrap().record.raw,
        "y"
    );
    // The list of entries: the same records, in the same order, without the verbatim text.
    let entries = store.tracking_entries(s.id, None, None).await.unwrap();
    assert_eq!(entries, all.iter().cloned().map(Into::into).collect::<Vec<_>>());
}

async fn the_latest_records_of_several_satellites_are_read_in_one_call(store: Arc<dyn Storage>) {
    let t = at("2027-01-01T00:00:00Z");
    let mut sats = Vec::new();
    for (name, norad) in [("a", 1), ("b", 2), ("c", 3)] {
        sats.push(
            store
                .create_satellite(&fields(name, norad), t, "tester")
                .await
                .unwrap(),
        );
    }
    let (a, b, c) = (sats[0].id, sats[1].id, sats[2].id);
    let recs = [
        record(a, "2027-01-02T00:00:00Z", "a1"),
        record(a, "2027-01-04T00:00:00Z", "a2"),
        record(b, "2027-01-03T00:00:00Z", "b1"),
    ];
    let out = store.insert_tracking(&recs, t, "tester").await.unwrap();
    let InsertOutcome::Inserted(a2) = out[1] else {
        panic!("{out:?}")
    };
    let raws = |mut v: Vec<dragfleet::model::tracking::TrackingRecord>| {
        v.sort_by_key(|r| r.record.satellite_id);
        v.into_iter().map(|r| r.record.raw).collect::<Vec<_>>()
    };
    // c has none; an id that is no satellite is no error.
    let latest = store.latest_tracking_of(&[c, b, a, 4242]).await.unwrap();
    assert_eq!(raws(latest), ["a2", "b1"]);
    assert!(store.latest_tracking_of(&[]).await.unwrap().is_empty());
    // A quarantined record is not in use: the one before it is the latest.
    store
        .quarantine_tracking(a2, "bad fit", "tester", t)
        .await
        .unwrap();
    assert_eq!(
        raws(store.latest_tracking_of(&[a, b]).await.unwrap()),
        ["a1", "b1"]
    );
    let mut found: Vec<i64> = store
        .satellites_by_ids(&[c, a, 4242])
        .await
        .unwrap()
        .into_iter()
        .map(|s| s.id)
        .collect();
    found.sort_unstable();
    assert_eq!(found, [a, c]);
    assert_eq!(store.satellites_by_ids(&[a]).await.unwrap(), [sats[0].clone()]);
}

async fn a_formation_round_trips_with_its_name_and_chief_as_columns(store: Arc<dyn Storage>) {
    let t = at("2027-01-01T00:00:00Z");
    let a = store
        .create_satellite(&fields("a", 1), t, "tester")
        .await
        .unwrap();
    let b = store
        .create_satellite(&fields("b", 2), t, "tester")
        .await
        .unwrap();
    let spec: FormationSpec<MemberTarget> = serde_json::from_value(json!({
        "name": "pair", "chief_id": a.id, "members": [{"satellite_id": b.id, "dtheta_f_deg": 10.5, "l": 2}],
        "da_min_km": -5.0, "da_max_km": 5.0, "horizon_orbits": 1200, "placement": "eclipse_only",
        "command_plan_weekday": "friday", "replan_at_utc": "03:15"
    }))
    .unwrap();
    let f = store.create_formation(&spec, t, "tester").await.unwrap();
    assert_eq!(f.spec, spec);
    assert_eq!(store.get_formation(f.id).await.unwrap().unwrap(), f);
    let e = store.create_formation(&spec, t, "tester").await.unwrap_err();
    assert!(matches!(e, StoreError::Conflict(_)), "the name is unique: {e:?}");
    let mut renamed = spec.clone();
    renamed.name = "renamed".into();
    let later = at("2027-01-02T00:00:00Z");
    let g = store
        .update_formation(f.id, &renamed, later, "tester")
        .await
        .unwrap();
    assert_eq!(
        (g.spec.name.as_str(), g.created_at, g.updated_at),
        ("renamed", t, later)
    );
}

/// Satellites a and b and the formation "pair" of them, stored at `t`.
async fn pair(store: &Arc<dyn Storage>, t: Epoch) -> Formation {
    let a = store
        .create_satellite(&fields("a", 1), t, "tester")
        .await
        .unwrap();
    let b = store
        .create_satellite(&fields("b", 2), t, "tester")
        .await
        .unwrap();
    let spec: FormationSpec<MemberTarget> = serde_json::from_value(json!({
        "name": "pair", "chief_id": a.id, "members": [{"satellite_id": b.id, "dtheta_f_deg": 0.0, "l": 1}],
        "da_min_km": -5.0, "da_max_km": 5.0, "horizon_orbits": 1200}))
    .unwrap();
    store.create_formation(&spec, t, "tester").await.unwrap()
}

async fn jobs_are_unique_per_slot_and_fenced_by_their_lease(store: Arc<dyn Storage>) {
    let t = at("2027-01-01T00:00:00Z");
    let f = pair(&store, t).await;
    let job = NewJob {
        formation_id: f.id,
        kind: JobKind::Replan,
        slot: at("2027-01-01T02:00:00Z"),
        reason: JobReason::Schedule,
        max_attempts: 2,
    };
    let j = store.enqueue_job(&job, t).await.unwrap().unwrap();
    assert!(
        store.enqueue_job(&job, t).await.unwrap().is_none(),
        "one row per slot"
    );
    assert!(store.has_pending_job(f.id, JobKind::Replan).await.unwrap());
    assert!(!store.has_pending_job(f.id, JobKind::CommandPlan).await.unwrap());
    let now = at("2027-01-01T02:00:01Z");
    let claimed = store
        .claim_job("w1", now, now.plus_seconds(60.0))
        .await
        .unwrap()
        .unwrap();
    assert_eq!(
        (claimed.id, claimed.state, claimed.attempts),
        (j.id, JobState::Running, 1)
    );
    assert_eq!(claimed.lease_expires_at, Some(now.plus_seconds(60.0)));
    assert!(
        store
            .claim_job("w2", now, now.plus_seconds(60.0))
            .await
            .unwrap()
            .is_none()
    );
    let wrong = JobFence {
        job_id: j.id,
        owner: "w2".into(),
    };
    let outcome = JobOutcome::Failed { error: "x".into() };
    assert!(
        !store.fail_job(&wrong, &outcome, now).await.unwrap(),
        "not w2's lease"
    );
    assert!(!store.renew_lease(&wrong, now).await.unwrap());
    // After the lease, another worker takes it (attempts left), then it expires for good.
    let late = now.plus_seconds(61.0);
    let again = store
        .claim_job("w2", late, late.plus_seconds(60.0))
        .await
        .unwrap()
        .unwrap();
    assert_eq!((again.id, again.attempts), (j.id, 2));
    let end = late.plus_seconds(120.0);
    assert_eq!(store.expire_jobs(end).await.unwrap(), 1);
    let listed = store.list_jobs(Some(f.id), 10).await.unwrap();
    assert_eq!(listed[0].state, JobState::Failed);
    assert!(listed[0].error.as_deref().unwrap().contains("lease"));
}

async fn the_audit_log_lists_a_subject_newest_first(store: Arc<dyn Storage>) {
    for (k, id) in [(1, 7), (2, 8), (3, 7)] {
        let a = NewAudit {
            actor: format!("op{k}"),
            subject_kind: SubjectKind::Formation,
            subject_id: id,
            detail: AuditDetail::JobQueued {
                job_id: k,
                kind: JobKind::Replan,
            },
        };
        store
            .append_audit(&a, at("2027-01-01T00:00:00Z").plus_seconds(k as f64))
            .await
            .unwrap();
    }
    let seven = store
        .list_audit(Some(SubjectKind::Formation), Some(7), 10)
        .await
        .unwrap();
    let actors: Vec<_> = seven.iter().map(|e| e.actor.as_str()).collect();
    assert_eq!(actors, ["op3", "op1"]);
    assert_eq!(seven[0].detail, json!({"job_id": 3, "kind": "replan"}));
    assert_eq!(seven[0].action, "job.queue");
    assert!(
        store
            .list_audit(Some(SubjectKind::Plan), None, 10)
            .await
            .unwrap()
            .is_empty()
    );
    assert_eq!(store.list_audit(None, None, 2).await.unwrap().len(), 2);
}

async fn the_fleet_reads_each_satellites_latest_record_and_the_oldest_of_its_decay_window(
    store: Arc<dyn Storage>,
) {
    let t = at("2027-01-06T00:00:00Z");
    let a = store
        .create_satellite(&fields("a", 1), t, "tester")
        .await
        .unwrap();
    let b = store
        .create_satellite(&fields("b", 2), t, "tester")
        .await
        .unwrap();
    // (epoch, mean a): the window is [latest − 3 days, latest − 6 h], both ends included.
    let records = [
        ("2027-01-01T23:59:59Z", 6_800_400.0), // just before the window
        ("2027-01-02T00:00:00Z", 6_800_300.0), // its first instant
        ("2027-01-02T12:00:00Z", 6_800_250.0),
        ("2027-01-04T18:00:01Z", 6_800_100.0), // just after it
        ("2027-01-05T00:00:00Z", 6_800_000.0), // the latest in use
        ("2027-01-05T06:00:00Z", 6_700_000.0), // later, but quarantined below
    ];
    let new: Vec<NewTrackingRecord> = records
        .iter()
        .enumerate()
        .map(|(k, (epoch, a_m))| {
            let mut r = record(a.id, epoch, &format!("r{k}"));
            r.mean.a_m = *a_m;
            r
        })
        .collect();
    let ids: Vec<i64> = store
        .insert_tracking(&new, t, "tester")
        .await
        .unwrap()
        .into_iter()
        .map(|o| match o {
            InsertOutcome::Inserted(id) | InsertOutcome::Duplicate(id) => id,
        })
        .collect();
    store
        .quarantine_tracking(ids[5], "bad fit", "tester", t)
        .await
        .unwrap();
    let (window_us, span_us) = (3 * 86_400_000_000, 21_600_000_000);
    let fleet = store.fleet_tracking(window_us, span_us).await.unwrap();
    assert_eq!(fleet.len(), 2);
    let (fa, fb) = (&fleet[0], &fleet[1]);
    assert_eq!(
        (fa.satellite_id, fa.name.as_str(), fa.norad_id),
        (a.id, "a", Some(1))
    );
    let latest = fa.latest.unwrap();
    assert_eq!(
        (latest.epoch, latest.mean_a_m),
        (at("2027-01-05T00:00:00Z"), 6_800_000.0)
    );
    let earlier = fa.earlier.unwrap();
    assert_eq!(
        (earlier.epoch, earlier.mean_a_m),
        (at("2027-01-02T00:00:00Z"), 6_800_300.0)
    );
    assert_eq!((fb.satellite_id, fb.latest, fb.earlier), (b.id, None, None));
    // A quarantined record leaves the window too: the next one in it is the oldest.
    store
        .quarantine_tracking(ids[1], "bad fit", "tester", t)
        .await
        .unwrap();
    let fleet = store.fleet_tracking(window_us, span_us).await.unwrap();
    let earlier = fleet[0].earlier.unwrap();
    assert_eq!(
        (earlier.epoch, earlier.mean_a_m),
        (at("2027-01-02T12:00:00Z"), 6_800_250.0)
    );
}

async fn job_tallies_count_each_kind_and_state_with_the_overdue_and_the_failures_not_made_good(
    store: Arc<dyn Storage>,
) {
    let t = at("2027-01-01T00:00:00Z");
    let f = pair(&store, t).await;
    let job = |kind, slot_s: f64| NewJob {
        formation_id: f.id,
        kind,
        slot: t.plus_seconds(slot_s),
        reason: JobReason::Manual,
        max_attempts: 1,
    };
    // A re-plan whose only attempt's worker dies: failed when its lease expires.
    store
        .enqueue_job(&job(JobKind::Replan, 0.0), t)
        .await
        .unwrap()
        .unwrap();
    store
        .claim_job("w", t, t.plus_seconds(60.0))
        .await
        .unwrap()
        .unwrap();
    assert_eq!(store.expire_jobs(t.plus_seconds(120.0)).await.unwrap(), 1);
    // Two command plans queued, due at t + 10 s and t + 20 s.
    for s in [10.0, 20.0] {
        store
            .enqueue_job(&job(JobKind::CommandPlan, s), t.plus_seconds(s))
            .await
            .unwrap()
            .unwrap();
    }
    let mut tallies = store.job_tallies(t.plus_seconds(20.0)).await.unwrap();
    tallies.sort_by_key(|x| (x.kind.as_str(), x.state.as_str()));
    let got: Vec<_> = tallies
        .iter()
        .map(|x| {
            (
                x.formation_id,
                x.kind,
                x.state,
                x.count,
                x.overdue,
                x.failed_since_success,
            )
        })
        .collect();
    // Overdue is strictly before the instant asked about: the job due at t + 20 s is not.
    assert_eq!(
        got,
        vec![
            (f.id, JobKind::CommandPlan, JobState::Queued, 2, 1, 0),
            (f.id, JobKind::Replan, JobState::Failed, 1, 0, 1),
        ]
    );
}

async fn an_alarm_occurrence_is_acknowledged_once_with_its_audit_entry(store: Arc<dyn Storage>) {
    let t = at("2027-01-04T00:00:00Z");
    let key = "tracking_stale:satellite:7";
    let occurrence = |since: &str, by: &str, comment: Option<&str>| NewAlarmAck {
        key: key.into(),
        since: at(since),
        by: by.into(),
        comment: comment.map(Into::into),
    };
    let audit = |ack: &NewAlarmAck| NewAudit {
        actor: ack.by.clone(),
        subject_kind: SubjectKind::Satellite,
        subject_id: 7,
        detail: AuditDetail::AlarmAcknowledged {
            key: ack.key.clone(),
            since: ack.since,
            comment: ack.comment.clone(),
        },
    };
    let first = occurrence("2027-01-03T00:00:00.000001Z", "olga", Some("feed restarted"));
    let stored = store.acknowledge_alarm(&first, &audit(&first), t).await.unwrap();
    assert_eq!(
        stored,
        AlarmAck {
            key: key.into(),
            since: at("2027-01-03T00:00:00.000001Z"),
            by: "olga".into(),
            at: t,
            comment: Some("feed restarted".into()),
        }
    );
    // The same occurrence again, by anyone: refused, and nothing more is audited.
    let again = occurrence("2027-01-03T00:00:00.000001Z", "oscar", None);
    let e = store
        .acknowledge_alarm(&again, &audit(&again), t.plus_seconds(1.0))
        .await
        .unwrap_err();
    assert!(matches!(e, StoreError::Conflict(_)), "{e:?}");
    // Another occurrence of the same alarm (a microsecond apart is another instant).
    let next = occurrence("2027-01-03T00:00:00.000002Z", "oscar", None);
    store
        .acknowledge_alarm(&next, &audit(&next), t.plus_seconds(2.0))
        .await
        .unwrap();

    let mut acks = store
        .alarm_acks(&[key.to_owned(), "drift:formation:1".to_owned()])
        .await
        .unwrap();
    acks.sort_by_key(|a| a.since.unix_us());
    let got: Vec<_> = acks
        .iter()
        .map(|a| (a.by.as_str(), a.comment.as_deref()))
        .collect();
    assert_eq!(got, [("olga", Some("feed restarted")), ("oscar", None)]);
    assert!(store.alarm_acks(&[]).await.unwrap().is_empty());
    let log = store
        .list_audit(Some(SubjectKind::Satellite), Some(7), 10)
        .await
        .unwrap();
    let entries: Vec<_> = log
        .iter()
        .map(|e| (e.actor.as_str(), e.action.as_str()))
        .collect();
    assert_eq!(
        entries,
        [("oscar", "alarm.acknowledge"), ("olga", "alarm.acknowledge")]
    );
    assert_eq!(
        log[1].detail,
        json!({"key": key, "since": "2027-01-03T00:00:00.000001Z", "comment": "feed restarted"})
    );
}

async fn a_raised_drift_flag_is_dated_by_its_first_raise_since_the_newest_plan(store: Arc<dyn Storage>) {
    let t = at("2027-01-01T00:00:00Z");
    let f = pair(&store, t).await;
    assert!(store.drift_raised_since().await.unwrap().is_empty());
    for hours in [3.0, 4.0] {
        let flag = DriftFlag {
            detected_at: t.plus_seconds(hours * 3600.0),
            satellite_id: f.spec.members[0].satellite_id,
            tracking_epoch: t,
            dtheta_departure_deg: 0.02,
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
            subject_id: f.id,
            detail: AuditDetail::FormationDrift(flag.clone()),
        };
        store
            .set_drift(f.id, Some(&flag), &audit, flag.detected_at)
            .await
            .unwrap();
    }
    let raised = store.drift_raised_since().await.unwrap();
    assert_eq!(raised.len(), 1);
    assert_eq!(
        (raised[0].formation_id, raised[0].since),
        (f.id, t.plus_seconds(3.0 * 3600.0))
    );
}

on_both_backends!(
    the_fleet_reads_each_satellites_latest_record_and_the_oldest_of_its_decay_window,
    names_and_catalog_numbers_are_unique,
    tracking_is_deduplicated_and_read_by_epoch_range,
    the_latest_records_of_several_satellites_are_read_in_one_call,
    a_formation_round_trips_with_its_name_and_chief_as_columns,
    jobs_are_unique_per_slot_and_fenced_by_their_lease,
    the_audit_log_lists_a_subject_newest_first,
    job_tallies_count_each_kind_and_state_with_the_overdue_and_the_failures_not_made_good,
    an_alarm_occurrence_is_acknowledged_once_with_its_audit_entry,
    a_raised_drift_flag_is_dated_by_its_first_raise_since_the_newest_plan,
);
