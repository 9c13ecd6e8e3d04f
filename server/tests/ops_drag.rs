#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Drag estimation through the operations and the API, on both backends: a pair flown by the
//! high-fidelity propagator with known wrong densities (the chief 0.7 times the model's, the
//! member 1.3 times) through the command plan exported to them, tracked every 2 hours for 3 days;
//! the estimates recover each factor within their stated 3σ, are stored, listed and audited, and
//! the next plan and command plan carry each satellite with its own factor. Too little tracking,
//! no known attitude, bad ids and roles are refused with a problem naming the reason.
//!
//! The truth is the propagator's density scale: the service's model decay is the effective
//! density of the same propagator at scale 1 (`flight_dynamics::decay`), so the decay the
//! satellites fly over the model's is the scale by construction (the extra descent into denser
//! air is in the model's altitude profile). No asserted number comes from the estimator.

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::{Value, json};

use common::Client;
use common::world::{E0, MU, R0, World, at, operator, post_gps, world};
use dragfleet::model::account::Role;
use dragfleet::model::audit::SubjectKind;
use dragfleet::model::drag::NewDragEstimate;
use dragfleet::ops::command_plans::{self, CommandPlanRequest, ExportFormat};
use dragfleet::ops::{OpsError, drag, plans};
use dragfleet::storage::{Storage, StoreError};
use dragfleet::twin::sky::SkySatellite;
use flight_dynamics::elements::CartesianState;
use flight_dynamics::forces::ZonalGravity;
use flight_dynamics::frames::j2000_to_teme;
use flight_dynamics::integrator::IntegratorSettings;
use flight_dynamics::mean_elements::{AveragingSettings, mean_elements};
use flight_dynamics::propagator::{AttitudeMode, DensityScale, DragModel, ForceModel, Propagator};
use flight_dynamics::relative;
use flight_dynamics::{ExponentialAtmosphere, Vector3};

/// The true density over the model's: the chief's and the member's.
const TRUTH: [f64; 2] = [0.7, 1.3];
/// Tracking every 2 hours for 3 days (the estimator's window).
const EVERY_S: f64 = 7200.0;
const FIXES: usize = 36;

/// The world's circular 51.5° state (as `common::world::gps` posts it) at radius r.
fn circular(r: f64) -> CartesianState {
    let v = (MU / r).sqrt();
    let i = 51.5_f64.to_radians();
    CartesianState {
        r_m: Vector3::new(r, 0.0, 0.0),
        v_m_s: Vector3::new(0.0, v * i.cos(), v * i.sin()),
    }
}

fn gps_json(norad: i64, epoch: &str, s: &CartesianState) -> Value {
    json!({"norad_id": norad, "epoch": epoch, "frame": "GCRF",
           "position_m": [s.r_m.x, s.r_m.y, s.r_m.z],
           "velocity_m_s": [s.v_m_s.x, s.v_m_s.y, s.v_m_s.z]})
}

/// The world, planned and its week's command plan exported at E0; the pair flown through it with
/// the true densities and tracked for 3 days; the clock at the last fix.
async fn flown(store: Arc<dyn Storage>) -> World {
    flown_with(store, &ZERO_NOISE).await.0
}

/// [`flown`] with GPS fixes of `noise` (one seeded draw sequence over the flight), and each
/// satellite's true mean a at the last fix (its noiseless state's mean elements).
async fn flown_with(store: Arc<dyn Storage>, noise: &dragfleet::twin::sky::GpsNoise) -> (World, Vec<f64>) {
    let (w, sky) = flown_in_sky(store, noise).await;
    let truth = sky.iter().map(|s| s.mean().unwrap().a_m).collect();
    (w, truth)
}

/// Plan now, make the command plan, approve and export it (alice, bob, carol): what is on board.
async fn planned_and_exported(w: &World) -> dragfleet::model::command_plan::CommandPlan {
    let alice = operator("alice");
    plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &alice)
        .await
        .unwrap();
    let cp = command_plans::create(&w.ctx, w.formation, CommandPlanRequest::default(), &alice)
        .await
        .unwrap();
    command_plans::approve(&w.ctx, cp.id, &operator("bob"))
        .await
        .unwrap();
    command_plans::export(&w.ctx, cp.id, &operator("carol"), ExportFormat::Json)
        .await
        .unwrap();
    command_plans::get(&w.ctx, cp.id).await.unwrap()
}

/// `cp`'s commands for satellite `id`.
fn commands_of(
    cp: &dragfleet::model::command_plan::CommandPlan,
    id: i64,
) -> &dragfleet::model::command_plan::SatelliteCommands {
    cp.document
        .satellites
        .iter()
        .find(|c| c.satellite_id == id)
        .unwrap()
}

/// `cp`'s commands on board the sky's chief and member, from the later of the window's start
/// and the export (t from E0).
fn uplink(sky: &mut [SkySatellite], w: &World, cp: &dragfleet::model::command_plan::CommandPlan) {
    let e0 = at(E0);
    let s = |t: &dragfleet::model::Epoch| t.seconds_since(&e0);
    for (sat, id) in sky.iter_mut().zip([w.ids.0, w.ids.1]) {
        let cmds = commands_of(cp, id);
        sat.on_board.uplink(
            s(&cp.start),
            s(&cp.end),
            s(&cp.exported_at.unwrap()),
            cmds.commands.iter().map(|c| (s(&c.time), c.command)).collect(),
        );
    }
}

/// [`flown_with`], the sky itself returned (each satellite at the last fix, flying on).
async fn flown_in_sky(
    store: Arc<dyn Storage>,
    noise: &dragfleet::twin::sky::GpsNoise,
) -> (World, Vec<SkySatellite>) {
    let w = world(store, json!({"name": "drag"})).await;
    let cp = planned_and_exported(&w).await;
    let e0 = at(E0);
    // The paper's CubeSat: C_d A/m = 2.2 · 0.075 / 1.5 (HIGH), 2.2 · 0.015 / 1.5 (LOW).
    let (high, low) = (2.2 * 0.075 / 1.5, 2.2 * 0.015 / 1.5);
    let mut sky: Vec<SkySatellite> = [(70001, R0), (70002, R0 - 100.0)]
        .iter()
        .zip(TRUTH)
        .map(|(&(norad, r), scale)| {
            let forces = ForceModel {
                gravity: ZonalGravity::j2_to_j6(),
                drag: Some(DragModel {
                    atmosphere: Arc::new(ExponentialAtmosphere::vallado()),
                    density_scale: DensityScale::Constant(scale),
                    epoch: e0,
                }),
            };
            let prop = Propagator::new(forces, IntegratorSettings::default(), high, low).unwrap();
            SkySatellite::new(
                format!("{norad}"),
                norad,
                prop,
                circular(r),
                AttitudeMode::LowDrag,
            )
        })
        .collect();
    // On board: the exported commands, from the later of the window's start and the export.
    uplink(&mut sky, &w, &cp);
    let mut draws = rng();
    for k in 1..=FIXES {
        let t = k as f64 * EVERY_S;
        let epoch = e0.plus_seconds(t);
        w.clock.set(&epoch);
        let es = epoch.to_string();
        let mut states = Vec::new();
        for sat in &mut sky {
            sat.fly_to(t).unwrap();
            states.push(gps_json(sat.norad_id, &es, &sat.fix(noise, &mut draws)));
        }
        let r = post_gps(&w.ctx, states).await;
        assert_eq!(r.accepted, 2, "{r:?}");
    }
    (w, sky)
}

const ZERO_NOISE: dragfleet::twin::sky::GpsNoise = dragfleet::twin::sky::GpsNoise {
    position_sigma_m: 0.0,
    velocity_sigma_m_s: 0.0,
};

fn rng() -> flight_dynamics::simulation::Gaussian {
    flight_dynamics::simulation::Gaussian::new(1)
}

/// The newest audit entry on a satellite.
async fn last_audit(w: &World, satellite_id: i64) -> dragfleet::model::audit::AuditEntry {
    w.ctx
        .store
        .list_audit(Some(SubjectKind::Satellite), Some(satellite_id), 1)
        .await
        .unwrap()
        .remove(0)
}

async fn a_wrong_density_is_recovered_within_3_sigma_stored_audited_and_planned_with(
    store: Arc<dyn Storage>,
) {
    let w = flown(store).await;
    let alice = operator("alice");
    let client = Client::new(&w.ctx);
    let mut ids = Vec::new();
    for (sid, truth) in [w.ids.0, w.ids.1].into_iter().zip(TRUTH) {
        let (status, e) = client
            .as_role("olga", Role::Operator)
            .post_json(&format!("/api/v1/satellites/{sid}/drag-estimates"), &json!({}))
            .await;
        assert_eq!(status, StatusCode::CREATED, "{e}");
        let (f, sigma) = (e["factor"].as_f64().unwrap(), e["sigma"].as_f64().unwrap());
        eprintln!(
            "satellite {sid}: f = {f:.5} ± {sigma:.5} (truth {truth}), {} points over {} s, rms {:.2} m, χ²/ν {:.2}",
            e["points_used"],
            e["span_s"],
            e["residual_rms_m"].as_f64().unwrap(),
            e["chi2_reduced"].as_f64().unwrap()
        );
        assert!(
            (f - truth).abs() <= 3.0 * sigma,
            "f = {f} ± {sigma} against the true {truth}"
        );
        // Informative: 3 days of decay at 440 km is kilometres in HIGH_DRAG and hundreds of
        // metres in LOW_DRAG (k3 ≈ −ρ C_d A/m √(μa) ≈ −3e−12 · 0.11 · 5.2e10 m/s ≈ −1.5 km/day)
        // against σ_a = 10 m per point: f to within a few percent at most.
        assert!(sigma > 0.0 && sigma < 0.05, "σ = {sigma}");
        // Every fix of the window, the record at E0 included (36 fixes + 1).
        assert_eq!(e["points_used"], FIXES + 1);
        assert!((e["span_s"].as_f64().unwrap() - FIXES as f64 * EVERY_S).abs() < 1e-6);
        let last = at(E0).plus_seconds(FIXES as f64 * EVERY_S);
        assert_eq!(e["epoch"], json!(last.to_string()));
        assert!(e["epoch"].as_str().unwrap().ends_with('Z'));
        assert_eq!(e["created_by"], "olga");
        ids.push(e["id"].as_i64().unwrap());
        // Audited on the satellite, as the caller's, in the same transaction.
        let audit = last_audit(&w, sid).await;
        assert_eq!(audit.action, "satellite.drag_estimate");
        assert_eq!(audit.actor, "olga");
        assert_eq!(audit.detail["estimate_id"], e["id"]);
    }
    // A second request on the same tracking and attitude is the same fit: the stored estimate
    // again (200, not 201), nothing stored or audited twice, the history one point per fit.
    let (status, repeat) = client
        .as_role("olga", Role::Operator)
        .post_json(
            &format!("/api/v1/satellites/{}/drag-estimates", w.ids.1),
            &json!({}),
        )
        .await;
    assert_eq!(status, StatusCode::OK, "{repeat}");
    assert_eq!(repeat["id"], json!(ids[1]));
    let again = drag::estimate(&w.ctx, w.ids.1, &alice).await.unwrap();
    assert_eq!(again.id, ids[1]);
    let audit = w
        .ctx
        .store
        .list_audit(Some(SubjectKind::Satellite), Some(w.ids.1), 10)
        .await
        .unwrap();
    assert_eq!(
        audit
            .iter()
            .filter(|a| a.action == "satellite.drag_estimate")
            .count(),
        1
    );
    let (status, list) = client
        .as_role("vic", Role::Viewer)
        .get(&format!("/api/v1/satellites/{}/drag-estimates", w.ids.1))
        .await;
    assert_eq!(status, StatusCode::OK);
    let listed: Vec<i64> = list
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["id"].as_i64().unwrap())
        .collect();
    assert_eq!(listed, vec![ids[1]]);
    // The next plan carries each satellite with its own factor, and its command plan's week too.
    let plan = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &alice)
        .await
        .unwrap();
    let factors: Vec<_> = plan
        .input
        .carried
        .iter()
        .map(|c| c.drag_factor.unwrap().estimate_id)
        .collect();
    assert_eq!(factors, vec![ids[0], again.id]);
    // The LP plans with the same factors, one k3 per satellite: flown by the mean-element model
    // with each satellite's own decay (0.7 and 1.3 times the model's), the member ends level with
    // the chief, within 3% of the largest |Δa| on the way (the LP's k3 is constant at the start
    // altitude, the model's follows the density down: ~1% of the differential decay). Planned
    // with the model's k3 for both (measured while writing this test: −18.1 km at the end), the
    // chief's 0.7 against the member's 1.3 leaves them kilometres apart.
    let r = &plan.result;
    let end_da = *r.da_m[0].last().unwrap();
    let span = r.da_m[0].iter().fold(0.0_f64, |m, d| m.max(d.abs()));
    assert!(end_da.abs() < 0.03 * span, "end Δa {end_da} m of {span} m");
    let cp = command_plans::create(&w.ctx, w.formation, CommandPlanRequest::default(), &alice)
        .await
        .unwrap();
    for (s, c) in cp.document.satellites.iter().zip(&plan.input.carried) {
        assert_eq!(s.drag_factor, c.drag_factor);
    }
    // The snapshot at the last fix flies both factors; 3.5 days later (past the 3-day age) it
    // goes back to the model's decay.
    let last = at(E0).plus_seconds(FIXES as f64 * EVERY_S);
    let snap = dragfleet::ops::snapshot::snapshot(&w.ctx, w.formation, Some(last))
        .await
        .unwrap();
    let stored: Vec<f64> = plan
        .input
        .carried
        .iter()
        .map(|c| c.drag_factor.unwrap().factor)
        .collect();
    assert_eq!(snap.k3_scales(), stored);
    let later = last.plus_seconds(3.5 * 86_400.0);
    w.clock.set(&later);
    let snap = dragfleet::ops::snapshot::snapshot(&w.ctx, w.formation, Some(later))
        .await
        .unwrap();
    assert_eq!(snap.k3_scales(), vec![1.0, 1.0]);
}

async fn the_scheduled_replan_estimates_each_satellites_drag_first_and_plans_with_it(
    store: Arc<dyn Storage>,
) {
    let w = flown(store).await;
    let now = w.ctx.now();
    let plan = plans::plan_for_job(&w.ctx, w.formation, now, None)
        .await
        .unwrap()
        .unwrap();
    let (a, b) = w.ids;
    let estimates = w.ctx.store.latest_drag_estimates(&[a, b]).await.unwrap();
    assert_eq!(estimates.len(), 2, "{estimates:?}");
    for (sid, truth) in [a, b].into_iter().zip(TRUTH) {
        let e = estimates.iter().find(|e| e.satellite_id == sid).unwrap();
        // The same truth as the operator's estimate (the propagator's density scale), by the
        // scheduler, and audited as its.
        assert!((e.factor - truth).abs() <= 3.0 * e.sigma, "{e:?} against {truth}");
        assert_eq!(e.created_by, "scheduler");
        let audit = last_audit(&w, sid).await;
        assert_eq!(
            (audit.action.as_str(), audit.actor.as_str()),
            ("satellite.drag_estimate", "scheduler")
        );
    }
    // The plan flies them.
    let used: Vec<i64> = plan
        .input
        .carried
        .iter()
        .map(|c| c.drag_factor.unwrap().estimate_id)
        .collect();
    let want: Vec<i64> = [a, b]
        .iter()
        .map(|sid| estimates.iter().find(|e| e.satellite_id == *sid).unwrap().id)
        .collect();
    assert_eq!(used, want);
    // The next night without new tracking estimates nothing again.
    plans::plan_for_job(&w.ctx, w.formation, now, None)
        .await
        .unwrap()
        .unwrap();
    for sid in [a, b] {
        let all = w.ctx.store.list_drag_estimates(sid, 10).await.unwrap();
        assert_eq!(all.len(), 1, "{all:?}");
    }
}

async fn too_little_tracking_or_no_known_attitude_is_refused_naming_it(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "few"})).await;
    let client = Client::new(&w.ctx);
    let op = client.as_role("olga", Role::Operator);
    // One record each: nothing to fit.
    let (status, ct, body) = op
        .request(
            "POST",
            &format!("/api/v1/satellites/{}/drag-estimates", w.ids.1),
            &[],
            None,
        )
        .await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{body}");
    assert!(ct.starts_with("application/problem+json"), "{ct}");
    let p: Value = serde_json::from_str(&body).unwrap();
    assert_eq!(p["field"], "tracking", "{p}");
    assert!(p["detail"].as_str().unwrap().contains("at least 5"), "{p}");
    match drag::estimate(&w.ctx, w.ids.0, &operator("alice")).await {
        Err(OpsError::Unprocessable { field, .. }) => assert_eq!(field, "tracking"),
        other => panic!("{other:?}"),
    }
    // A satellite in no formation: its attitude is not known, however much tracking it has.
    let (status, _) = op
        .post_json(
            "/api/v1/satellites",
            &json!({ "name": "loner", "norad_id": 70003, "mass_kg": 1.5, "drag_coefficient": 2.2, "area_high_m2": 0.075, "area_low_m2": 0.015 }),
        )
        .await;
    assert_eq!(status, StatusCode::CREATED);
    let loner = w.ctx.store.satellite_by_norad(70003).await.unwrap().unwrap().id;
    let states: Vec<Value> = (0..6)
        .map(|k| {
            gps_json(
                70003,
                &at(E0).plus_seconds(-3600.0 * k as f64).to_string(),
                &circular(R0),
            )
        })
        .collect();
    post_gps(&w.ctx, states).await;
    let (status, p) = op
        .post_json(&format!("/api/v1/satellites/{loner}/drag-estimates"), &json!({}))
        .await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{p}");
    assert_eq!(p["field"], "attitude", "{p}");
    // Nothing was stored or audited by the refusals.
    for sid in [w.ids.0, w.ids.1, loner] {
        assert!(w.ctx.store.list_drag_estimates(sid, 10).await.unwrap().is_empty());
    }
    let audit = w.ctx.store.list_audit(None, None, 1000).await.unwrap();
    assert!(audit.iter().all(|a| a.action != "satellite.drag_estimate"));
    // No such satellite, a bad limit, a viewer's POST.
    let (status, _) = op
        .post_json("/api/v1/satellites/999/drag-estimates", &json!({}))
        .await;
    assert_eq!(status, StatusCode::NOT_FOUND);
    let (status, _) = op.get("/api/v1/satellites/999/drag-estimates").await;
    assert_eq!(status, StatusCode::NOT_FOUND);
    // An id that is not one names no satellite (the service's rule for every path id).
    let (status, _) = op.get("/api/v1/satellites/abc/drag-estimates").await;
    assert_eq!(status, StatusCode::NOT_FOUND);
    let (status, _) = op
        .get(&format!("/api/v1/satellites/{}/drag-estimates?limit=0", w.ids.0))
        .await;
    assert_eq!(status, StatusCode::BAD_REQUEST);
    let (status, _) = client
        .as_role("vic", Role::Viewer)
        .post_json(
            &format!("/api/v1/satellites/{}/drag-estimates", w.ids.0),
            &json!({}),
        )
        .await;
    assert_eq!(status, StatusCode::FORBIDDEN);
}

fn estimate(satellite_id: i64, epoch_s: f64, factor: f64) -> NewDragEstimate {
    let e0 = at(E0);
    NewDragEstimate {
        satellite_id,
        epoch: e0.plus_seconds(epoch_s),
        window_start: e0,
        factor,
        sigma: 0.01,
        points_used: 10,
        span_s: epoch_s,
        residual_rms_m: 3.0,
        chi2_reduced: 1.1,
        predicted_decay_m: -1000.0,
        fitted_a_m: 6.8e6,
        fitted_a_sigma_m: 3.0,
        fitted_record_id: 1,
    }
}

async fn the_store_keeps_estimates_by_epoch_and_the_latest_per_satellite(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "store"})).await;
    let s = &w.ctx.store;
    let (a, b) = w.ids;
    let t = w.ctx.now();
    // Stored out of epoch order: listed by epoch, the newest last; the latest is by epoch.
    let late = s
        .create_drag_estimate(&estimate(a, 7200.0, 1.2), "alice", t)
        .await
        .unwrap();
    let early = s
        .create_drag_estimate(&estimate(a, 3600.0, 1.1), "alice", t)
        .await
        .unwrap();
    let other = s
        .create_drag_estimate(&estimate(b, 3600.0, 0.9), "bob", t)
        .await
        .unwrap();
    // A double survives the round trip bit for bit on both backends.
    assert_eq!(late.factor.to_bits(), 1.2_f64.to_bits());
    assert_eq!(late.created_by, "alice");
    let listed: Vec<i64> = s
        .list_drag_estimates(a, 10)
        .await
        .unwrap()
        .iter()
        .map(|e| e.id)
        .collect();
    assert_eq!(listed, vec![early.id, late.id]);
    let newest: Vec<i64> = s
        .list_drag_estimates(a, 1)
        .await
        .unwrap()
        .iter()
        .map(|e| e.id)
        .collect();
    assert_eq!(newest, vec![late.id]);
    let mut latest: Vec<i64> = s
        .latest_drag_estimates(&[a, b, 999])
        .await
        .unwrap()
        .iter()
        .map(|e| e.id)
        .collect();
    latest.sort_unstable();
    assert_eq!(latest, vec![late.id, other.id]);
    assert!(s.latest_drag_estimates(&[]).await.unwrap().is_empty());
    // Each audited on its satellite.
    let audit = s
        .list_audit(Some(SubjectKind::Satellite), Some(a), 2)
        .await
        .unwrap();
    assert!(
        audit
            .iter()
            .all(|e| e.action == "satellite.drag_estimate" && e.actor == "alice")
    );
    // An estimate of no satellite is refused, and nothing is audited for it.
    match s
        .create_drag_estimate(&estimate(999, 60.0, 1.0), "alice", t)
        .await
    {
        Err(StoreError::NotFound(_)) => {}
        other => panic!("{other:?}"),
    }
    assert!(
        s.list_audit(Some(SubjectKind::Satellite), Some(999), 5)
            .await
            .unwrap()
            .is_empty()
    );
    // The factors a plan at t uses: within 3 days of the estimate's epoch.
    let f = drag::factors_at(&w.ctx, &[a, b], &at(E0).plus_seconds(7200.0 + 86_400.0))
        .await
        .unwrap();
    assert_eq!(f[0].map(|d| d.estimate_id), Some(late.id));
    assert_eq!(f[1].map(|d| d.estimate_id), Some(other.id));
    let f = drag::factors_at(&w.ctx, &[a, b], &at(E0).plus_seconds(7200.0 + 3.5 * 86_400.0))
        .await
        .unwrap();
    assert_eq!(f, vec![None, None]);
}

/// GPS fixes as the twin's sky draws them: 5 m and 5 mm/s per axis.
const GPS_NOISE: dragfleet::twin::sky::GpsNoise = dragfleet::twin::sky::GpsNoise {
    position_sigma_m: 5.0,
    velocity_sigma_m_s: 5e-3,
};

async fn a_plan_starts_from_the_fitted_mean_a_where_the_estimate_fitted_the_latest_record(
    store: Arc<dyn Storage>,
) {
    let (w, truth) = flown_with(store, &GPS_NOISE).await;
    let alice = operator("alice");
    let mut estimates = Vec::new();
    for sid in [w.ids.0, w.ids.1] {
        estimates.push(drag::estimate(&w.ctx, sid, &alice).await.unwrap());
    }
    let plan = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &alice)
        .await
        .unwrap();
    let last = at(E0).plus_seconds(FIXES as f64 * EVERY_S);
    assert_eq!(plan.input.epoch, last);
    for ((c, e), truth) in plan.input.carried.iter().zip(&estimates).zip(&truth) {
        let record = w
            .ctx
            .store
            .latest_tracking(c.satellite_id)
            .await
            .unwrap()
            .unwrap();
        let fitted = c.fitted_a.expect("the estimate fitted the latest record");
        assert_eq!(fitted.estimate_id, e.id);
        // Copies, bit for bit.
        assert_eq!(Some(fitted.fitted_a_m.to_bits()), e.fitted_a_m.map(f64::to_bits));
        assert_eq!(
            Some(fitted.sigma_m.to_bits()),
            e.fitted_a_sigma_m.map(f64::to_bits)
        );
        assert_eq!(fitted.points_used, e.points_used);
        assert_eq!(fitted.tracked_a_m.to_bits(), record.record.mean.a_m.to_bits());
        // The plan starts at the last fix: no carry, its a is the fitted one.
        assert!(
            (c.a_m - fitted.fitted_a_m).abs() < 1e-6,
            "{} vs {}",
            c.a_m,
            fitted.fitted_a_m
        );
        let (raw_err, fit_err) = (fitted.tracked_a_m - truth, fitted.fitted_a_m - truth);
        eprintln!(
            "satellite {}: the last record's mean a {raw_err:+.1} m from the truth, the fit's {fit_err:+.1} m (σ {:.1} m, {} points, χ²/ν {:.2})",
            c.satellite_id, fitted.sigma_m, fitted.points_used, e.chi2_reduced
        );
        // The truth is the noiseless state's mean a (the same one-orbit averaging ingest
        // applies, without the GPS noise): within 3 of the fit's σ. (This world's residuals are
        // about 30 m, χ²/ν ≈ 10 at the stated 10 m, noiseless too: its commands switch attitude
        // part-way round the orbit, where the orbit-averaged k3 is not the decay of that arc; the
        // σ is inflated by √(χ²/ν), and the end point's σ against the least-squares formula is
        // flight-dynamics/tests/estimation.rs's.)
        assert!(
            fit_err.abs() <= 3.0 * fitted.sigma_m,
            "{fit_err} m against σ {}",
            fitted.sigma_m
        );
    }
    // A record after the estimate: the fit no longer ends at the latest record, so the next
    // snapshot (what a plan starts from) carries the record's own a, and the chief still its fit.
    let later = last.plus_seconds(EVERY_S);
    w.clock.set(&later);
    let s = circular(R0 - 2000.0);
    let r = post_gps(&w.ctx, vec![gps_json(70002, &later.to_string(), &s)]).await;
    assert_eq!(r.accepted, 1, "{r:?}");
    let snap = dragfleet::ops::snapshot::snapshot(&w.ctx, w.formation, Some(later))
        .await
        .unwrap();
    assert_eq!(
        snap.chief_carried.fitted_a.map(|f| f.estimate_id),
        Some(estimates[0].id)
    );
    let member = &snap.members[0].carried;
    assert!(member.fitted_a.is_none());
    assert_eq!(member.tracking.record.epoch, later);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn val_a_command_plan_carried_with_the_estimates_puts_its_passes_where_the_truth_flies_them() {
    // The week's mean-orbit carry against the truth (issue 15): after the 3 days of tracking
    // above (the chief in 0.7 times the model's density, the member in 1.3 times), both drag
    // factors estimated, the next plan's command plan is made, exported and flown by the same
    // sky for its 7 days. Each pass of the command plan runs between the carried mean orbit's
    // crossings of argument of latitude 0 (a pass is centred on the descending node, the
    // formation's default placement, and ends midway to the next centre), so at each pass's
    // start the truth's mean argument of latitude says how far along the track the carry is off.
    //
    // Carried with f = 1 instead, the model's decay is the truth's over f, so the carried a is
    // (1 − 1/f) |a(t) − a(0)| above the truth and the truth runs ahead by (3/2)(n/a) ∫ δa dt
    // (Kepler's third law, dn/da = −(3/2) n/a; J2 changes that by 0.3%): that is what the
    // estimates have to remove, computed here from the truth's own descent, trapezoid on the
    // sampled passes. The carry with the estimates is held to 5% of it at the week's end, and to
    // a second of flight (7.6 km along the track) throughout: the commands' timing. Measured:
    // 1.7 and 0.5 km at the end (3.0 and 3.1 km at most, on day 4, the same curve for both
    // satellites whatever their drag, so not the estimates; its cause is not pinned down), against
    // 168 and 964 km with f = 1.
    let db = common::sqlite().await;
    let (w, mut sky) = flown_in_sky(db.store.clone(), &ZERO_NOISE).await;
    let alice = operator("alice");
    for sid in [w.ids.0, w.ids.1] {
        drag::estimate(&w.ctx, sid, &alice).await.unwrap();
    }
    let cp = planned_and_exported(&w).await;
    let dragfleet::model::command_plan::PlacementRecord::ArgumentOfLatitude { center_deg } =
        cp.document.placement
    else {
        panic!(
            "the default placement is by argument of latitude: {:?}",
            cp.document.placement
        );
    };
    let boundary_rad = (center_deg + 180.0).to_radians();
    let e0 = at(E0);
    let s = |t: &dragfleet::model::Epoch| t.seconds_since(&e0);
    uplink(&mut sky, &w, &cp);
    for ((sat, id), truth) in sky.iter_mut().zip([w.ids.0, w.ids.1]).zip(TRUTH) {
        let cmds = commands_of(&cp, id);
        let factor = cmds.drag_factor.expect("carried with its estimate").factor;
        // The service's mean elements are TEME's (ingest turns GCRF into TEME at the epoch): the
        // truth's likewise, or the 0.19° of precession since J2000 reads as an along-track error.
        let mean_teme = |sat: &SkySatellite| {
            let teme = j2000_to_teme(sat.state(), &e0.plus_seconds(sat.t_s()));
            mean_elements(&teme, &AveragingSettings::default()).unwrap()
        };
        let m0 = mean_teme(sat);
        let (a0, t0) = (m0.a_m, sat.t_s());
        // About one pass a day (every 15th), the first after the window's start on.
        let mut samples = vec![(t0, 0.0_f64, 0.0_f64)];
        for p in cmds.passes.iter().skip(1).step_by(15) {
            sat.fly_to(s(&p.start)).unwrap();
            let m = mean_teme(sat);
            let off_m = relative::wrap_pi(m.theta_rad - boundary_rad) * m.a_m;
            samples.push((sat.t_s(), off_m, a0 - m.a_m));
        }
        // (3/2)(n/a) ∫ (1 − 1/f) descent dt, f the truth.
        let n = (MU / (a0 * a0 * a0)).sqrt();
        let mut integral = 0.0;
        let mut worst_m = 0.0_f64;
        let (mut last_off, mut last_f1) = (0.0, 0.0);
        for pair in samples.windows(2) {
            let ((ta, _, da), (tb, off, db_)) = (pair[0], pair[1]);
            integral += 0.5 * (da + db_) * (tb - ta);
            let f1_m = 1.5 * n / a0 * (1.0 - 1.0 / truth) * integral * a0;
            worst_m = worst_m.max(off.abs());
            (last_off, last_f1) = (off, f1_m);
        }
        let days = (samples.last().unwrap().0 - t0) / 86_400.0;
        eprintln!(
            "satellite {id} (density {truth}, carried with f = {factor:.4}): after {days:.1} days the carry is {last_off:.0} m along the track off the truth; with f = 1 it would be {last_f1:.0} m; at most {worst_m:.0} m over the week"
        );
        assert!(days > 6.0, "{days}");
        assert!(
            last_f1.abs() > 20e3,
            "a 30% density error is tens of kilometres in a week: {last_f1}"
        );
        assert!(
            last_off.abs() < 0.05 * last_f1.abs() && worst_m < 7.6e3,
            "{last_off} m against {last_f1} m (at most {worst_m} m)"
        );
    }
}

on_both_backends!(
    a_plan_starts_from_the_fitted_mean_a_where_the_estimate_fitted_the_latest_record,
    a_wrong_density_is_recovered_within_3_sigma_stored_audited_and_planned_with,
    the_scheduled_replan_estimates_each_satellites_drag_first_and_plans_with_it,
    too_little_tracking_or_no_known_attitude_is_refused_naming_it,
    the_store_keeps_estimates_by_epoch_and_the_latest_per_satellite,
);

#[test]
fn val_factors_that_differ_by_no_more_than_their_noise_pool_to_their_weighted_mean() {
    use dragfleet::model::drag::pooled_factors;
    // DerSimonian–Laird (1986): Q = Σ w (f − f̄)² ≤ n − 1 gives τ² = 0, every factor f̄. Here
    // w = (1e4, 2.5e3, 1e4), f̄ = (1e4·1.00 + 2.5e3·1.02 + 1e4·0.99) / 2.25e4 = 0.99778, and
    // Q = 1e4·(0.00222)² + 2.5e3·(0.02222)² + 1e4·(0.00778)² = 1.889 ≤ 2.
    let pooled = pooled_factors(&[(1.00, 0.01), (1.02, 0.02), (0.99, 0.01)]);
    let mean = (1e4 * 1.00 + 2.5e3 * 1.02 + 1e4 * 0.99) / 2.25e4;
    assert!(
        pooled.iter().all(|f| (f - mean).abs() < 1e-12),
        "{pooled:?} against {mean}"
    );
    // Factors far apart against their σ (0.7 ± 0.03 and 1.3 ± 0.006: Q ≈ 385) keep their own to
    // within a tenth of their σ: τ² ≈ 0.09 ≫ σ².
    let pooled = pooled_factors(&[(0.7, 0.03), (1.3, 0.006)]);
    assert!(
        (pooled[0] - 0.7).abs() < 0.003 && (pooled[1] - 1.3).abs() < 0.0006,
        "{pooled:?}"
    );
    // One estimate is itself.
    assert_eq!(pooled_factors(&[(0.85, 0.01)]), vec![0.85]);
}
