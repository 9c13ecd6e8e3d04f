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
use dragfleet::model::drag::{DRAG_FACTOR_MAX_SIGMA, DragEstimateRecord};
use dragfleet::model::plan::Plan;
use dragfleet::twin::{Faults, TwinReport, TwinSettings};
use flight_dynamics::simulation::simulate;

use common::twin::SCENARIO_1;

/// The longest the twin may fly: the direct simulation forms scenario 1 in 73 days (README).
const MAX_DAYS: f64 = 110.0;

async fn fly(faults: Faults, density: Option<f64>, keep_apart: Option<bool>) -> (TwinReport, Flown) {
    fly_sky(faults, density, Vec::new(), keep_apart, MAX_DAYS).await
}

/// [`fly`] with each satellite's true area `area_scales` times its registered one, for at most
/// `days`.
async fn fly_sky(
    faults: Faults,
    density: Option<f64>,
    area_scales: Vec<f64>,
    keep_apart: Option<bool>,
    days: f64,
) -> (TwinReport, Flown) {
    // The service's warnings (a refused re-plan, say) when asked for.
    if std::env::var_os("RUST_LOG").is_some() {
        dragfleet::server::init_logging("warn");
    }
    // Another draw of the tracking noise and deployment, to study a run's spread
    // (`DRAGFLEET_TWIN_SEED=N`; the assertions below hold for the default).
    let seed = std::env::var("DRAGFLEET_TWIN_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(TwinSettings::default().seed);
    let settings = TwinSettings {
        stop_when_settled: true,
        keep_apart,
        seed,
        ..TwinSettings::default()
    };
    let (db, service, mut twin) =
        common::twin::scenario_1_with_areas(faults, density, area_scales, settings).await;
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
            eprintln!(
                "day {:.0}: {} chief {:.1} km da {:?}",
                s.t_days,
                e.join(", "),
                s.chief_altitude_km,
                s.pairs.iter().map(|p| p.da_m.round()).collect::<Vec<_>>()
            );
        }
    };
    let report = twin.run(&service, days, &mut show).await.unwrap();
    for a in &report.approaches {
        match (a.parted_days, a.least) {
            (Some(p), Some(e)) => eprintln!(
                "truth: pair {}–{}: parted on day {p:.2}, closest {:.3} km on day {:.2} (radial {:+.3}, along {:+.3}, cross {:+.3} km; Δa {:+.3} km, a|Δe| {:.3} km)",
                a.a,
                a.b,
                e.distance_m / 1e3,
                e.at_days,
                e.radial_m / 1e3,
                e.along_track_m / 1e3,
                e.cross_track_m / 1e3,
                e.da_m / 1e3,
                e.de_m / 1e3
            ),
            _ => eprintln!("truth: pair {}–{}: {a:?}", a.a, a.b),
        }
    }
    let audit = db.store.list_audit(None, None, 10_000).await.unwrap();
    let ids: Vec<i64> = db
        .store
        .list_satellites()
        .await
        .unwrap()
        .iter()
        .map(|s| s.id)
        .collect();
    let estimates = db.store.latest_drag_estimates(&ids).await.unwrap();
    let mut history = Vec::new();
    for &sid in &ids {
        history.extend(db.store.list_drag_estimates(sid, 1000).await.unwrap());
    }
    let formation = db.store.list_formations().await.unwrap()[0].id;
    let plans = db.store.list_plans(formation, 1000).await.unwrap();
    // Every plan and drag estimate as JSON, to study a run (`DRAGFLEET_TWIN_DUMP=FILE`; the
    // estimates go beside it as FILE.history.json). Both tests write it: run one at a time.
    if let Some(path) = std::env::var_os("DRAGFLEET_TWIN_DUMP") {
        std::fs::write(&path, serde_json::to_string(&plans).unwrap()).unwrap();
        let mut h = std::path::PathBuf::from(&path);
        h.set_extension("history.json");
        std::fs::write(h, serde_json::to_string(&history).unwrap()).unwrap();
    }
    service.stop().await;
    (
        report,
        Flown {
            audit,
            estimates,
            history,
            plans,
        },
    )
}

/// What the service stored while the twin flew.
struct Flown {
    audit: Vec<AuditEntry>,
    /// Each satellite's latest drag estimate.
    estimates: Vec<DragEstimateRecord>,
    /// Every drag estimate.
    history: Vec<DragEstimateRecord>,
    /// The formation's plans, newest first.
    plans: Vec<Plan>,
}

/// The nightly re-plans estimated every satellite's drag from its tracking (issue 15): the
/// latest estimates within 4σ of the true density scale (the twin's sky flies the propagator
/// at `truth` times the model's density), and every plan after the first days planned with a
/// factor per satellite.
fn estimated(flown: &Flown, truth: f64) {
    assert_eq!(flown.estimates.len(), 4, "{:?}", flown.estimates);
    // The latest are held to 4σ, not 3: the reported σ is still somewhat short while the fleet
    // maneuvers. Over a whole run (f − truth)/σ spreads with std 1.46 (default twin) and 1.54
    // (1.3×, a skipped uplink), 5–6% of the estimates beyond 3σ, where a run with few uplinks
    // spreads as 1.05 (measured while writing this test). Before the estimator counted the
    // attitude by its drag (each window weighted by where on the eccentric orbit it was flown,
    // `decay::DragWeighted`) they were 1.75 and 2.1–3.4, 7–14% beyond 3σ (README, Drag
    // estimation).
    for e in &flown.estimates {
        eprintln!(
            "satellite {}: f = {:.4} ± {:.4} (truth {truth}), χ²/ν {:.2}, by {}",
            e.satellite_id, e.factor, e.sigma, e.chi2_reduced, e.created_by
        );
        assert!((e.factor - truth).abs() <= 4.0 * e.sigma, "{e:?} against {truth}");
        assert_eq!(e.created_by, "scheduler");
    }
    let z: Vec<f64> = flown
        .history
        .iter()
        .filter(|e| e.sigma <= DRAG_FACTOR_MAX_SIGMA)
        .map(|e| (e.factor - truth) / e.sigma)
        .collect();
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    let std = (z.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (z.len() - 1) as f64).sqrt();
    eprintln!(
        "drag estimates: {} planned with, (f − truth)/σ mean {mean:+.2} std {std:.2}, {} beyond 3σ",
        z.len(),
        z.iter().filter(|x| x.abs() > 3.0).count()
    );
    let with_factors = flown
        .plans
        .iter()
        .filter(|p| p.input.carried.iter().all(|c| c.drag_factor.is_some()))
        .count();
    let held = flown
        .plans
        .iter()
        .filter(|p| p.result.floor_until.is_some())
        .count();
    // Where a satellite holding LOW drag reaches the floor within the plan, the floor is held
    // to the maneuver's end: every satellite there above the formation's 250 km (1 m: the LP's
    // 1e-6 relative tolerance on its drag).
    for p in &flown.plans {
        if let Some(u) = &p.result.floor_until {
            let floor_km = p.result.altitude_floor_km.unwrap();
            assert!(
                u.altitude_km.iter().all(|&h| h >= floor_km - 1e-3),
                "plan {}: {u:?} under {floor_km} km",
                p.id
            );
        }
    }
    eprintln!(
        "{with_factors} of {} plans flew a drag factor per satellite; {held} held the floor to the maneuver's end",
        flown.plans.len()
    );
    // Estimates need 5 tracking epochs within 3 days (the twin posts every 6 h): from day 2 on,
    // a plan flies the model's decay for a satellite only where its latest estimate then was
    // too uncertain to plan with (σ above 0.05, `DRAG_FACTOR_MAX_SIGMA`).
    let start = flown.plans.iter().map(|p| p.epoch).min().unwrap();
    for p in flown
        .plans
        .iter()
        .filter(|p| p.epoch.seconds_since(&start) >= 2.0 * 86_400.0)
    {
        for c in p.input.carried.iter().filter(|c| c.drag_factor.is_none()) {
            let latest = flown
                .history
                .iter()
                .filter(|e| e.satellite_id == c.satellite_id && e.created_at <= p.created_at)
                .max_by_key(|e| e.id)
                .unwrap_or_else(|| {
                    panic!(
                        "plan {} on {}: satellite {} never estimated",
                        p.id, p.epoch, c.satellite_id
                    )
                });
            eprintln!(
                "plan {} on {}: satellite {} flew the model's decay, its estimate then {latest:?}",
                p.id, p.epoch, c.satellite_id
            );
            assert!(latest.sigma > DRAG_FACTOR_MAX_SIGMA, "plan {}: {latest:?}", p.id);
        }
    }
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
    // The service's default formation keeps pairs apart (keep_apart).
    let (twin, flown) = fly(Faults::default(), None, None).await;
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
    // Weekly uplinked commands against a re-plan every orbit, and pairs kept apart (each crossing
    // passed at 1 km + a|Δe| of Δa, up to 2.5 km here) against the paper's LP: the service path
    // takes longer, but not by more than half again (a bound chosen here, not derived; 1.25×
    // before crossings counted the eccentricity difference, README "Keeping them apart").
    let twin_tf = twin.t_f_days.unwrap();
    assert!(
        twin_tf <= 1.5 * direct_tf_days,
        "twin t_f {twin_tf} d against the direct closed loop's {direct_tf_days} d"
    );
    truth_watched(&twin);
    estimated(&flown, 1.0);
    kept_apart(&flown);
    apart_in_truth(&twin);
    // Every uplinked plan was approved by the demo operator, and the audit log says so.
    let demo_approvals = flown
        .audit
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
    // Kept apart (the service's default). Its re-plans were refused from day 23 on for the
    // altitude floor until the floor was held to the maneuver's end where no plan holds it to the
    // plan's end (README, "Keeping them apart"); flown with the paper's LP, see the README.
    let (twin, flown) = fly(faults, Some(1.3), None).await;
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
    estimated(&flown, 1.3);
    apart_in_truth(&twin);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn val_the_nightly_estimates_recover_a_thinner_atmosphere_and_each_satellites_area_error() {
    // The sky flies 0.7 times the model's density, sat-2 with 15% less area than registered and
    // sat-3 with 15% more (the issue's ±30% and ±15%). Each satellite's factor is then the
    // density scale times its area scale (the service's decay model is the propagator's own,
    // `decay::effective_density_kg_m3`): 0.7, 0.595, 0.805, 0.7. Over the first 20 days (the
    // fleet spreading out, maneuvering every night's plan), each latest estimate must cover its
    // truth within 4σ, as `estimated` holds the other twins' (the σ is still somewhat short
    // while the fleet maneuvers), and the ratio sat-3 / sat-2, which the atmosphere cancels
    // from, the areas' 1.15 / 0.85 within 4σ of the ratio (σ's in quadrature, relative).
    let truth = [0.7, 0.7 * 0.85, 0.7 * 1.15, 0.7];
    let (_, flown) = fly_sky(
        Faults::default(),
        Some(0.7),
        vec![1.0, 0.85, 1.15, 1.0],
        None,
        20.0,
    )
    .await;
    let ids: Vec<i64> = flown.plans[0].result.satellite_ids.clone();
    assert_eq!(flown.estimates.len(), 4, "{:?}", flown.estimates);
    let of = |k: usize| {
        flown
            .estimates
            .iter()
            .find(|e| e.satellite_id == ids[k])
            .unwrap_or_else(|| panic!("no estimate of satellite {}", ids[k]))
    };
    for (k, t) in truth.iter().enumerate() {
        let e = of(k);
        eprintln!(
            "satellite {}: f = {:.4} ± {:.4} (truth {t:.4}, {:+.2}σ), χ²/ν {:.2}",
            k + 1,
            e.factor,
            e.sigma,
            (e.factor - t) / e.sigma,
            e.chi2_reduced
        );
        assert!((e.factor - t).abs() <= 4.0 * e.sigma, "{e:?} against {t}");
        assert_eq!(e.created_by, "scheduler");
    }
    let (a, b) = (of(1), of(2));
    // Useful estimates: σ under a tenth of the 15% area errors they are there to find.
    for e in [a, b] {
        assert!(e.sigma < 0.015, "{e:?}");
    }
    let ratio = b.factor / a.factor;
    let sigma = ratio * ((a.sigma / a.factor).powi(2) + (b.sigma / b.factor).powi(2)).sqrt();
    // The areas differ, and the estimates say so beyond their noise.
    assert!((ratio - 1.0).abs() > 4.0 * sigma, "ratio {ratio:.4} ± {sigma:.4}");
    eprintln!(
        "sat-3 / sat-2: {ratio:.4} ± {sigma:.4} (areas {:.4})",
        1.15 / 0.85
    );
    assert!(
        (ratio - 1.15 / 0.85).abs() <= 4.0 * sigma,
        "ratio {ratio:.4} ± {sigma:.4}"
    );
}

/// Kept apart, every pair's closest approach in the truth once parted is at least the formation's
/// minimum separation (1 km, the scenario's default): what keeping them apart is for.
fn apart_in_truth(twin: &TwinReport) {
    for a in &twin.approaches {
        if let Some(e) = a.least {
            assert!(e.distance_m >= 1e3, "pair {}–{}: {e:?}", a.a, a.b);
        }
    }
}

/// The truth's closest approaches were watched: every pair of the four parted (they deploy within
/// metres and drift apart within days) and came back to a closest approach after.
fn truth_watched(twin: &TwinReport) {
    assert_eq!(twin.approaches.len(), 6, "{:?}", twin.approaches);
    for a in &twin.approaches {
        assert!(a.parted_days.is_some_and(|d| d < 10.0), "{a:?}");
        assert!(a.least.is_some(), "no approach after parting: {a:?}");
    }
}

/// Every plan of a formation that keeps pairs apart was made to, the re-plans started from the
/// bounds of the plan before them, and those that could not keep every pair apart (a scheduled
/// re-plan plans with the bounds that fit) say how many pairs they bring too close.
fn kept_apart(flown: &Flown) {
    let plans = &flown.plans;
    assert!(plans.iter().all(|p| p.input.keep_apart), "a plan not kept apart");
    let carried = plans
        .iter()
        .filter(|p| {
            p.result
                .separation_bounds
                .iter()
                .any(|b| b.carried_from_plan_id.is_some())
        })
        .count();
    let short: Vec<(i64, usize)> = plans
        .iter()
        .filter(|p| p.result.pairs_too_close > 0)
        .map(|p| (p.id, p.result.pairs_too_close))
        .collect();
    let gated = plans
        .iter()
        .filter(|p| !p.result.crossing_gates.is_empty())
        .count();
    eprintln!(
        "kept apart: {} plans, {carried} carried bounds from the plan before, {gated} held a crossing fast, {} brought pairs too close {short:?}",
        plans.len(),
        short.len()
    );
    assert!(carried > 0, "no plan carried its predecessor's bounds");
    // What a plan carries is the formation's plan just before it, never an older one.
    let mut by_id: Vec<&Plan> = plans.iter().collect();
    by_id.sort_by_key(|p| p.id);
    for w in by_id.windows(2) {
        let from: BTreeSet<Option<i64>> = w[1]
            .result
            .separation_bounds
            .iter()
            .chain(&w[1].result.separation_bounds_dropped)
            .map(|b| b.carried_from_plan_id)
            .filter(Option::is_some)
            .collect();
        assert!(
            from.iter().all(|&f| f == Some(w[0].id)),
            "plan {} carried from {from:?}, its predecessor is {}",
            w[1].id,
            w[0].id
        );
    }
}
