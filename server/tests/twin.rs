#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The digital twin (issue 13): the paper's scenario 1 flown through the service path alone —
//! GPS tracking posted over HTTP, the service's mean elements, its nightly re-plans and weekly
//! command plans from its own scheduler on the shared simulated clock, each approved by the demo
//! operator and uplinked from its exported file, and flown switch by switch by the high-fidelity
//! propagator — against the same scenario's direct closed-loop simulation (a re-plan every orbit,
//! no service in between).
//!
//! The tolerances are the simulator issue's (README, "Checked against"): every pair's ΔΩ within
//! 0.05° of the fundamental limit k4(Δθ_f + 2πℓ) (the paper's eq. for ΔΩ_f, k4 at the initial
//! orbit) and the wrapped Δθ within 0.25° of Δθ_f, held for two days (30 orbits at 440 km, the
//! simulator's settling window). SQLite: the physics does not depend on the backend.

mod common;

use std::collections::BTreeSet;

use dragfleet::cli::Scenario;
use dragfleet::model::audit::AuditEntry;
use dragfleet::twin::{Faults, TwinReport, TwinSettings};
use flight_dynamics::simulation::simulate;

use common::twin::SCENARIO_1;

/// The longest the twin may fly: the direct simulation forms scenario 1 in 73 days (README).
const MAX_DAYS: f64 = 110.0;

async fn fly(faults: Faults, density: Option<f64>) -> (TwinReport, Vec<AuditEntry>) {
    let settings = TwinSettings {
        stop_when_settled: true,
        ..TwinSettings::default()
    };
    let (db, service, mut twin) = common::twin::scenario_1(faults, density, settings).await;
    let mut show = |s: &dragfleet::twin::TwinSample, _: &TwinReport| {
        if (s.t_days.round() as i64) % 10 == 0 {
            let e: Vec<String> = s
                .pairs
                .iter()
                .map(|p| {
                    format!(
                        "{:+.2}° / {:+.3}°",
                        p.dtheta_error_deg,
                        p.draan_deg - p.draan_target_deg
                    )
                })
                .collect();
            eprintln!("day {:.0}: {}", s.t_days, e.join(", "));
        }
    };
    let report = twin.run(&service, MAX_DAYS, &mut show).await.unwrap();
    let audit = db.store.list_audit(None, None, 10_000).await.unwrap();
    service.stop().await;
    (report, audit)
}

fn settled_within_tolerances(r: &TwinReport) {
    assert!(r.settled(), "not formed in {} days: {:?}", r.days, r.last());
    let last = r.last().unwrap();
    for (k, p) in last.pairs.iter().enumerate() {
        assert!(
            p.dtheta_error_deg.abs() < 0.25,
            "pair 1–{}: Δθ off by {}°",
            k + 2,
            p.dtheta_error_deg
        );
        assert!(
            (p.draan_deg - p.draan_target_deg).abs() < 0.05,
            "pair 1–{}: ΔΩ {}° against {}°",
            k + 2,
            p.draan_deg,
            p.draan_target_deg
        );
    }
}

fn table(r: &TwinReport) -> String {
    let last = r.last().unwrap();
    let mut out = String::new();
    for (k, p) in last.pairs.iter().enumerate() {
        out += &format!(
            "| 1–{} | {:.1} | {:+.3} | {:+.4} | {:+.4} |\n",
            k + 2,
            r.t_f_days.unwrap_or(f64::NAN),
            p.dtheta_error_deg,
            p.draan_deg,
            p.draan_target_deg
        );
    }
    out
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn val_the_twin_forms_scenario_1_through_the_service_as_the_direct_closed_loop_does() {
    // The direct closed loop of the same scenario, beside the twin (CPU-bound: off the runtime).
    let (_, cfg) = Scenario::from_toml(SCENARIO_1)
        .unwrap()
        .simulation_config()
        .unwrap();
    let direct = tokio::task::spawn_blocking(move || simulate(&cfg).unwrap());
    let (twin, audit) = fly(Faults::default(), None).await;
    let direct = direct.await.unwrap();
    let w = twin.wall;
    eprintln!(
        "twin: formed on day {:?} after {} uplinks, {} tracking posts; {:.1} s wall (propagation {:.1}, scheduler {:.1}, tracking {:.1}, operations {:.1})\n| pair | t_f [d] | Δθ − Δθ_f [°] | ΔΩ [°] | k4(Δθ_f + 2πℓ) [°] |\n{}",
        twin.t_f_days,
        twin.uplinks,
        twin.tracking_posts,
        w.total_s,
        w.propagation_s,
        w.scheduler_s,
        w.tracking_s,
        w.operations_s,
        table(&twin)
    );
    let last = direct.samples.last().unwrap();
    let direct_tf_days = direct.t_f_s / 86_400.0;
    for k in 0..last.da_m.len() {
        eprintln!(
            "direct: pair 1–{}: t_f {direct_tf_days:.1} d, Δθ {:+.3}°, ΔΩ {:+.4}°",
            k + 2,
            (last.dtheta_rad[k].to_degrees() + 180.0).rem_euclid(360.0) - 180.0,
            last.draan_rad[k].to_degrees()
        );
    }
    settled_within_tolerances(&twin);
    // Weekly uplinked commands against a re-plan every orbit: the service path may take longer,
    // but not by more than the drift of a week's commands (a bound chosen here, not derived).
    let twin_tf = twin.t_f_days.unwrap();
    assert!(
        twin_tf <= 1.25 * direct_tf_days,
        "twin t_f {twin_tf} d against the direct closed loop's {direct_tf_days} d"
    );
    // Every uplinked plan was approved by the demo operator, and the audit log says so.
    let demo_approvals = audit
        .iter()
        .filter(|a| {
            a.action == "command_plan.approve" && a.actor == "demo-operator" && a.detail["demo"] == true
        })
        .count();
    assert_eq!(demo_approvals, twin.uplinks, "{:?}", twin.events);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn val_the_twin_forms_scenario_1_with_a_30_percent_denser_atmosphere_and_a_skipped_uplink() {
    let faults = Faults {
        skipped_uplinks: BTreeSet::from([3]),
        ..Faults::default()
    };
    let (twin, _) = fly(faults, Some(1.3)).await;
    eprintln!(
        "twin, density × 1.3, the 3rd command plan never uplinked: formed on day {:?} after {} uplinks\n{}",
        twin.t_f_days,
        twin.uplinks,
        table(&twin)
    );
    assert!(
        twin.events.iter().any(|e| e.contains("skipped uplink")),
        "{:?}",
        twin.events
    );
    settled_within_tolerances(&twin);
}
