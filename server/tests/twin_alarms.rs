#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Each fault the digital twin injects raises the alarm it should (`GET /api/v1/alarms`, the
//! conditions of the Prometheus rules in `deploy/prometheus/dragfleet-alerts.yml`), and the alarm
//! clears when the service recovers: the paper's scenario 1 flown through the service from
//! scratch, the alarms read every 6 simulated hours.
//!
//! The instants come from the rule file and the scenario, not from the code: tracking is stale a
//! day before the 72 h planning limit (48 h old); the mission's first command plan covers 7 days
//! from day 0, and the first weekly one (Monday 2025-01-06, day 5) is drafted 12 h ahead.

mod common;

use std::collections::{BTreeMap, BTreeSet};

use dragfleet::twin::{Faults, TwinSettings};

/// The rules active at each look: hour → rule names.
type Seen = BTreeMap<u64, BTreeSet<String>>;

/// Fly `days` from scratch, reading the alarms every `look_h` simulated hours.
async fn fly_watching(faults: Faults, density: Option<f64>, days: f64, look_h: f64) -> Seen {
    let (_db, service, mut twin) = common::twin::scenario_1(faults, density, TwinSettings::default()).await;
    let mut viewer = service.operator_client();
    let mut seen = Seen::new();
    while twin.days_flown() < days - 1e-9 {
        twin.run(&service, look_h / 24.0, &mut |_, _| {}).await.unwrap();
        let list = viewer.get("/api/v1/alarms").await.unwrap();
        let rules: BTreeSet<String> = list["alarms"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|a| a["rule"].as_str().map(str::to_owned))
            .collect();
        seen.insert((twin.days_flown() * 24.0).round() as u64, rules);
    }
    service.stop().await;
    seen
}

/// The days at which `rule` was active.
fn active(seen: &Seen, rule: &str) -> Vec<f64> {
    seen.iter()
        .filter(|(_, r)| r.contains(rule))
        .map(|(q, _)| *q as f64 / 24.0)
        .collect()
}

fn show(seen: &Seen) {
    for (q, r) in seen {
        if !r.is_empty() {
            eprintln!(
                "day {:5.2}: {}",
                *q as f64 / 24.0,
                r.iter().cloned().collect::<Vec<_>>().join(", ")
            );
        }
    }
}

/// Raised at some look, and clear at a later one.
fn raised_then_cleared(seen: &Seen, rule: &str) -> (f64, f64) {
    let on = active(seen, rule);
    let first = *on.first().unwrap_or_else(|| panic!("{rule} never raised"));
    let cleared = seen
        .iter()
        .map(|(q, r)| (*q as f64 / 24.0, r))
        .find(|(d, r)| *d > first && !r.contains(rule))
        .map(|(d, _)| d)
        .unwrap_or_else(|| panic!("{rule} raised on day {first} and never cleared"));
    (first, cleared)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn missed_tracking_raises_the_stale_tracking_alarm_and_fresh_tracking_clears_it() {
    // No tracking from day 1 to day 3.5: the last set is day 0.75's, 48 h old at day 2.75 and
    // 66 h at the next pass.
    let faults = Faults {
        tracking_gaps_days: vec![(1.0, 3.5)],
        ..Faults::default()
    };
    let seen = fly_watching(faults, None, 4.0, 6.0).await;
    show(&seen);
    let (raised, cleared) = raised_then_cleared(&seen, "DragfleetTrackingStale");
    // Past 48 h (the rule is strict): the look after day 2.75.
    assert!(raised > 2.75 && raised <= 3.0, "raised on day {raised}");
    // The pass at day 3.5 (the first after the gap) clears it.
    assert!((cleared - 3.5).abs() < 1e-9, "cleared on day {cleared}");
    // 72 h is never reached: the planning limit's alarm stays quiet.
    assert!(active(&seen, "DragfleetTrackingTooOldToPlan").is_empty());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_skipped_uplink_raises_the_command_plan_alarms_and_the_next_uplink_clears_them() {
    // The first weekly command plan (the 2nd drafted) never goes up: the mission's first one
    // runs out at day 7 and nothing follows until the next weekly one, drafted at day 11.5.
    let faults = Faults {
        skipped_uplinks: BTreeSet::from([2]),
        ..Faults::default()
    };
    let seen = fly_watching(faults, None, 13.0, 6.0).await;
    show(&seen);
    let (running_out, _) = raised_then_cleared(&seen, "DragfleetCommandPlanRunningOut");
    // Two days before the end of the plan on board.
    assert!(running_out >= 5.0 - 1e-9, "running out from day {running_out}");
    let (ended, ended_cleared) = raised_then_cleared(&seen, "DragfleetCommandPlanEnded");
    let (overdue, overdue_cleared) = raised_then_cleared(&seen, "DragfleetUplinkOverdue");
    assert!(ended >= 7.0 && overdue >= 7.0, "ended {ended}, overdue {overdue}");
    assert!(
        ended_cleared <= 12.0 && overdue_cleared <= 12.0,
        "cleared {ended_cleared}, {overdue_cleared}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_denser_atmosphere_raises_the_drift_alarm_and_a_corrective_uplink_clears_it() {
    // Looked at hourly: the demo operator uplinks a correction within 3 h of its draft.
    let seen = fly_watching(Faults::default(), Some(1.3), 6.0, 1.0).await;
    show(&seen);
    let (raised, cleared) = raised_then_cleared(&seen, "DragfleetDriftFlagRaised");
    eprintln!("drift raised on day {raised}, cleared on day {cleared}");
    assert!(
        cleared - raised <= 3.0 / 24.0 + 1e-9,
        "raised {raised}, cleared {cleared}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_satellite_ignoring_its_commands_raises_the_drift_alarm() {
    let faults = Faults {
        ignoring: BTreeSet::from(["sat-2".to_owned()]),
        ..Faults::default()
    };
    let seen = fly_watching(faults, None, 4.0, 1.0).await;
    show(&seen);
    assert!(
        !active(&seen, "DragfleetDriftFlagRaised").is_empty(),
        "never raised"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_rejected_uplink_raises_the_drift_alarm_and_the_uplinked_correction_clears_it() {
    // The first weekly command plan (the 2nd drafted) is exported, so the service counts it on
    // board from day 5, but the satellites keep flying the first one: tracking departs from the
    // plan on board, and the correction the drift watch drafts goes up (looked at hourly).
    let faults = Faults {
        rejected_uplinks: BTreeSet::from([2]),
        ..Faults::default()
    };
    let seen = fly_watching(faults, None, 8.0, 1.0).await;
    show(&seen);
    let (raised, cleared) = raised_then_cleared(&seen, "DragfleetDriftFlagRaised");
    assert!(
        raised >= 5.0,
        "raised on day {raised}, before the rejected plan's window"
    );
    assert!(
        cleared - raised <= 3.0 / 24.0 + 1e-9,
        "raised {raised}, cleared {cleared}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_late_uplink_raises_the_uplink_overdue_alarm_when_its_window_opens() {
    // The first weekly command plan, approved at its draft (day 4.5), is to go up 12 h after
    // its window opened (day 5): from day 5 its commands were due on board.
    let faults = Faults {
        late_uplink_h: Some((2, 12.0)),
        ..Faults::default()
    };
    let seen = fly_watching(faults, None, 5.5, 1.0).await;
    show(&seen);
    let (raised, _) = raised_then_cleared(&seen, "DragfleetUplinkOverdue");
    assert!(
        raised > 5.0 && raised <= 5.0 + 1.0 / 24.0 + 1e-9,
        "raised on day {raised}"
    );
    // Monday's 02:00 re-plan (day 5 + 2 h) outdates the plan still waiting: it can no longer go
    // up, the next uplink due is the end of the plan on board (day 7), and the alarm clears then.
    let cleared = seen
        .iter()
        .find(|(q, r)| **q as f64 / 24.0 > raised && !r.contains("DragfleetUplinkOverdue"))
        .map(|(q, _)| *q as f64 / 24.0)
        .unwrap();
    assert!(cleared <= 5.0 + 3.0 / 24.0 + 1e-9, "cleared on day {cleared}");
}
