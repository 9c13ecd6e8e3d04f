#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The service's plans and exported commands flown by the high-fidelity propagator (issue 11):
//! two CubeSats tracked by GPS states, their commands flown switch by switch in a Cowell model
//! (J2..J6, drag of Vallado's atmosphere co-rotating with the Earth at the geodetic altitude, the
//! satellites' two areas), and the result held against what the service predicted:
//! - the commands keep the pair within 0.3° and 100 m of the plan's prediction after 7 days (the
//!   drift watch's thresholds are 0.5° and 200 m), also with formation bounds inside the
//!   satellites' drag ratios (u in [0.3, 0.8] with A_low/A_high = 0.2);
//! - eclipse-only HIGH_DRAG windows of a 14-day command plan lie in the true shadow, clear of its
//!   edges by the margin;
//! - a plan made from 9-day-old tracking, carried forward with the attitude on board (none: the
//!   default LOW_DRAG), starts from the state a plan made from fresh tracking starts from.
//!
//! The truth here is the propagator's, not the service's: the tests only read what the service
//! exported or predicted and fly it. SQLite only: the physics does not depend on the backend.

mod common;

use std::sync::Arc;

use serde_json::{Value, json};

use common::world::operator;
use dragfleet::ingest::BodyFormat;
use dragfleet::model::Epoch;
use dragfleet::model::command_plan::{CommandEntry, CommandPlan};
use dragfleet::model::formation::FormationInput;
use dragfleet::model::plan::Plan;
use dragfleet::model::satellite::SatelliteInput;
use dragfleet::ops::command_plans::{CommandPlanRequest, ExportFormat};
use dragfleet::ops::{Context, ManualClock, command_plans, formations, plans, satellites, tracking};
use flight_dynamics::ExponentialAtmosphere;
use flight_dynamics::constants::R_EARTH_M;
use flight_dynamics::eclipse::in_cylindrical_shadow;
use flight_dynamics::elements::{CartesianState, KeplerianElements};
use flight_dynamics::forces::ZonalGravity;
use flight_dynamics::integrator::IntegratorSettings;
use flight_dynamics::mean_elements::{AveragingSettings, MeanElements, mean_elements};
use flight_dynamics::propagator::{AttitudeMode, DensityScale, DragModel, ForceModel, Propagator};
use flight_dynamics::sun::sun_direction;

/// The tracking epoch, and the service clock's start: a Sunday noon.
const T0: &str = "2027-01-03T12:00:00Z";

fn at(s: &str) -> Epoch {
    Epoch::parse(s).unwrap()
}

/// The paper's CubeSat (1.5 kg, C_d 2.2, 0.075 / 0.015 m²: A_low/A_high = 0.2).
const MASS_KG: f64 = 1.5;
const CD: f64 = 2.2;
const A_HIGH_M2: f64 = 0.075;
const A_LOW_M2: f64 = 0.015;

/// A near-circular 440 km / 51.5° orbit (osculating e = 0.001), `below_m` lower, in TEME of T0
/// (taken as inertial over the weeks flown: precession moves it by 0.0002° in 14 days).
fn initial(below_m: f64, arg_latitude_deg: f64) -> CartesianState {
    KeplerianElements {
        a_m: R_EARTH_M + 440e3 - below_m,
        e: 0.001,
        i_rad: 51.5_f64.to_radians(),
        raan_rad: 0.7,
        argp_rad: 0.0,
        true_anomaly_rad: arg_latitude_deg.to_radians(),
    }
    .to_cartesian()
}

/// The high-fidelity model of one CubeSat, with t = 0 at T0.
fn propagator() -> Propagator {
    let forces = ForceModel {
        gravity: ZonalGravity::j2_to_j6(),
        drag: Some(DragModel {
            atmosphere: Arc::new(ExponentialAtmosphere::vallado()),
            density_scale: DensityScale::Constant(1.0),
            epoch: at(T0),
        }),
    };
    let b = CD / MASS_KG;
    Propagator::new(forces, IntegratorSettings::default(), b * A_HIGH_M2, b * A_LOW_M2).unwrap()
}

/// One satellite flown: its propagator, state and time [s since T0].
struct Flown {
    prop: Propagator,
    state: CartesianState,
    t_s: f64,
}

impl Flown {
    fn new(state: CartesianState) -> Self {
        Self {
            prop: propagator(),
            state,
            t_s: 0.0,
        }
    }

    /// Fly to `to` through `commands` (the attitude before the first one: `before`), stopping
    /// at every switch.
    fn fly(&mut self, to: &Epoch, commands: &[CommandEntry], before: AttitudeMode) {
        let t0 = at(T0);
        let t1 = to.seconds_since(&t0);
        let switches: Vec<(f64, AttitudeMode)> = commands
            .iter()
            .map(|c| (c.time.seconds_since(&t0), c.command))
            .collect();
        let mode_now = switches
            .iter()
            .rfind(|(t, _)| *t <= self.t_s)
            .map_or(before, |(_, m)| *m);
        self.state = self
            .prop
            .propagate_schedule(&self.state, self.t_s, t1, mode_now, &switches)
            .unwrap();
        self.t_s = t1;
    }

    fn mean(&self) -> MeanElements {
        mean_elements(&self.state, &AveragingSettings::default()).unwrap()
    }
}

/// A GPS state (TEME) as the service ingests it.
fn gps(norad: i64, epoch: &Epoch, s: &CartesianState) -> Value {
    json!({"norad_id": norad, "epoch": epoch.to_string(), "frame": "TEME",
           "position_m": [s.r_m.x, s.r_m.y, s.r_m.z], "velocity_m_s": [s.v_m_s.x, s.v_m_s.y, s.v_m_s.z]})
}

/// The two CubeSats and a formation of them (extra fields override), on a manual clock at `now`,
/// tracked at `epoch` with these states.
async fn seeded(now: &str, epoch: &Epoch, states: [&CartesianState; 2], extra: Value) -> Seeded {
    let db = common::sqlite().await;
    let clock = Arc::new(ManualClock::new(&at(now)));
    let ctx = Context::new(db.store.clone()).with_clock(clock.clone());
    let who = operator("seeder");
    let mut ids = Vec::new();
    for (name, norad) in [("cube-a", 70001), ("cube-b", 70002)] {
        let input: SatelliteInput =
            serde_json::from_value(json!({"name": name, "norad_id": norad, "mass_kg": MASS_KG,
            "drag_coefficient": CD, "area_high_m2": A_HIGH_M2, "area_low_m2": A_LOW_M2}))
            .unwrap();
        ids.push(satellites::create(&ctx, input, &who).await.unwrap().id);
    }
    post(&ctx, epoch, states).await;
    let mut f = json!({"name": "pair", "chief_id": ids[0], "members": [{"satellite_id": ids[1], "dtheta_f_deg": 0.0, "l": 1}],
                       "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000});
    for (k, v) in extra.as_object().unwrap() {
        f[k] = v.clone();
    }
    let input: FormationInput = serde_json::from_value(f).unwrap();
    let fid = formations::create(&ctx, input, &who).await.unwrap().id;
    Seeded { _db: db, ctx, fid }
}

/// A seeded store, the operations over it, and the formation.
struct Seeded {
    _db: common::TestStore,
    ctx: Context,
    fid: i64,
}

async fn post(ctx: &Context, epoch: &Epoch, states: [&CartesianState; 2]) {
    let body = json!({"states": [gps(70001, epoch, states[0]), gps(70002, epoch, states[1])]});
    let r = tracking::ingest(ctx, body.to_string(), BodyFormat::Gps, None, &operator("seeder"))
        .await
        .unwrap();
    assert_eq!(r.accepted, 2, "{r:?}");
}

/// Plan now, make the command plan, approve and export it: what is on board.
async fn uplinked(ctx: &Context, fid: i64, days: i64) -> (Plan, CommandPlan) {
    let plan = plans::plan_formation(ctx, fid, plans::MakePlan::default(), &operator("alice"))
        .await
        .unwrap();
    let req = CommandPlanRequest {
        days: Some(days),
        ..CommandPlanRequest::default()
    };
    let cp = command_plans::create(ctx, fid, req, &operator("alice"))
        .await
        .unwrap();
    command_plans::approve(ctx, cp.id, &operator("bob"))
        .await
        .unwrap();
    command_plans::export(ctx, cp.id, &operator("bob"), ExportFormat::Json)
        .await
        .unwrap();
    (plan, command_plans::get(ctx, cp.id).await.unwrap())
}

/// The plan's predicted (Δθ [deg], Δa [m]) of its member at `t`, interpolated between nodes.
fn predicted(plan: &Plan, t: &Epoch) -> (f64, f64) {
    let r = &plan.result;
    let x = t.seconds_since(&plan.epoch) / r.period_s;
    let k = r.node_orbits.partition_point(|n| *n <= x).saturating_sub(1);
    let w = (x - r.node_orbits[k]) / (r.node_orbits[k + 1] - r.node_orbits[k]);
    let lerp = |v: &[f64]| v[k] + w * (v[k + 1] - v[k]);
    (lerp(&r.dtheta_deg[0]), lerp(&r.da_m[0]))
}

/// Wrapped to (−180°, 180°].
fn wrap_deg(x: f64) -> f64 {
    let y = x.rem_euclid(360.0);
    if y > 180.0 { y - 360.0 } else { y }
}

/// Fly a week of exported commands and compare with the plan: (Δθ error [deg], Δa error [m]).
async fn week_flown(extra: Value) -> (f64, f64) {
    let (s_chief, s_member) = (initial(0.0, 0.0), initial(100.0, 0.0));
    let w = seeded(T0, &at(T0), [&s_chief, &s_member], extra).await;
    let (plan, cp) = uplinked(&w.ctx, w.fid, 7).await;
    assert_eq!(
        (plan.epoch, cp.start),
        (at(T0), at(T0)),
        "the plan and its commands start now"
    );
    let end = cp.start.plus_utc_days(7);
    let mut sats = [Flown::new(s_chief), Flown::new(s_member)];
    for (s, cmds) in sats.iter_mut().zip(&cp.document.satellites) {
        s.fly(&end, &cmds.commands, AttitudeMode::LowDrag);
    }
    let (c, m) = (sats[0].mean(), sats[1].mean());
    let (th, da) = predicted(&plan, &end);
    let measured_th = (m.theta_rad - c.theta_rad).to_degrees();
    (wrap_deg(measured_th - th), m.a_m - c.a_m - da)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn val_a_week_of_exported_commands_flown_stays_within_0_3_deg_and_100_m_of_the_plan() {
    let (th, da) = week_flown(json!({})).await;
    eprintln!("week flown: Δθ − plan {th:.4}°, Δa − plan {da:.1} m");
    assert!(
        th.abs() < 0.3 && da.abs() < 100.0,
        "Δθ off by {th}°, Δa by {da} m"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn val_bounds_inside_the_drag_ratios_are_flown_as_duty_on_the_physical_scale() {
    // u in [0.3, 0.8] with A_low/A_high = 0.2: LOW_DRAG is u = 0.2 and HIGH_DRAG u = 1, so the
    // commands must mix them; plain HIGH_DRAG for u = 0.8 would fly 25% more drag.
    let (th, da) = week_flown(json!({"u_min": 0.3, "u_max": 0.8, "horizon_orbits": 1400})).await;
    eprintln!("week flown (u in [0.3, 0.8]): Δθ − plan {th:.4}°, Δa − plan {da:.1} m");
    assert!(
        th.abs() < 0.3 && da.abs() < 100.0,
        "Δθ off by {th}°, Δa by {da} m"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn val_eclipse_only_high_drag_windows_lie_in_the_true_shadow_for_14_days() {
    let (s_chief, s_member) = (initial(0.0, 0.0), initial(100.0, 0.0));
    let w = seeded(
        T0,
        &at(T0),
        [&s_chief, &s_member],
        json!({"placement": "eclipse_only", "horizon_orbits": 2400}),
    )
    .await;
    let (_, cp) = uplinked(&w.ctx, w.fid, 14).await;
    for s in &cp.document.satellites {
        eprintln!(
            "{}: HIGH_DRAG {:.0} s, drag owed {:.1} s, adjusted passes {}",
            s.name, s.high_drag_s, s.owed_high_drag_s, s.adjusted_passes
        );
    }
    let margin_s = cp.document.eclipse_margin_s;
    // The commands place windows on the mean orbit (a circle at the mean a, θ at the J2 secular
    // rate); the true orbit departs from it by J2's short-period terms (~10 km radially, ~0.05°
    // along-track at 440 km): about 3 s at the shadow's edge. The windows must keep the margin
    // less 5 s.
    let allowance_s = 5.0;
    let mut checked = 0;
    let mut least_clearance_s = f64::INFINITY;
    for (k, sat) in cp.document.satellites.iter().enumerate() {
        let mut f = Flown::new(if k == 0 { s_chief } else { s_member });
        // Windows in time order; each edge checked, then the clearance measured by stepping.
        let windows: Vec<(Epoch, Epoch)> = sat
            .commands
            .iter()
            .enumerate()
            .filter(|(_, c)| c.command == AttitudeMode::HighDrag)
            .map(|(i, c)| (c.time, sat.commands.get(i + 1).map_or(cp.end, |n| n.time)))
            .collect();
        for (on, off) in windows {
            let from = on.plus_seconds(-(margin_s - allowance_s));
            let to = off.plus_seconds(margin_s - allowance_s);
            // In shadow from `from`; find how much earlier it still is (1 s steps, 60 s at most).
            let mut t = from.plus_seconds(-60.0);
            f.fly(&t, &sat.commands, AttitudeMode::LowDrag);
            let mut entered: Option<Epoch> = None;
            while t <= to {
                let shadow = {
                    let r = f.state.r_m;
                    in_cylindrical_shadow(&r, &sun_direction(&t))
                };
                if shadow && entered.is_none() {
                    entered = Some(t);
                }
                if t >= from {
                    assert!(shadow, "HIGH_DRAG {on} .. {off}: in sunlight at {t}");
                }
                t = t.plus_seconds(1.0);
                f.fly(&t, &sat.commands, AttitudeMode::LowDrag);
            }
            if let Some(e) = entered {
                least_clearance_s = least_clearance_s.min(on.seconds_since(&e));
            }
            checked += 1;
        }
    }
    eprintln!(
        "eclipse-only: {checked} HIGH_DRAG windows in the true shadow; least clearance at entry {least_clearance_s:.1} s (margin {margin_s} s)"
    );
    // Two weeks of eclipses, the member flying HIGH_DRAG in nearly each.
    assert!(checked > 180, "{checked}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn val_a_plan_from_9_day_old_tracking_starts_where_a_plan_from_fresh_tracking_does() {
    let t1 = at(T0).plus_utc_days(9);
    let (s_chief, s_member) = (initial(0.0, 0.0), initial(100.0, 0.0));
    // The truth: nine days at LOW_DRAG (nothing on board, the formation's default attitude).
    let mut sats = [Flown::new(s_chief), Flown::new(s_member)];
    for s in &mut sats {
        s.fly(&t1, &[], AttitudeMode::LowDrag);
    }
    let now = t1.to_string();
    let old = seeded(&now, &at(T0), [&s_chief, &s_member], json!({})).await;
    let fresh = seeded(&now, &t1, [&sats[0].state, &sats[1].state], json!({})).await;
    // Nine days old: refused, naming the satellites and their age...
    let e = plans::plan_formation(&old.ctx, old.fid, plans::MakePlan::default(), &operator("alice"))
        .await
        .unwrap_err();
    assert!(e.to_string().contains("9 d 0 h old"), "{e}");
    // ...unless accepted, which the plan records.
    let stale = plans::MakePlan {
        accept_stale_tracking: true,
        ..plans::MakePlan::default()
    };
    let p_old = plans::plan_formation(&old.ctx, old.fid, stale, &operator("alice"))
        .await
        .unwrap();
    let p_new = plans::plan_formation(
        &fresh.ctx,
        fresh.fid,
        plans::MakePlan::default(),
        &operator("alice"),
    )
    .await
    .unwrap();
    assert!(p_old.input.accepted_stale_tracking && !p_new.input.accepted_stale_tracking);
    assert_eq!((p_old.epoch, p_new.epoch), (t1, t1));
    assert!((p_old.input.carried[0].tracking_age_s - 9.0 * 86_400.0).abs() < 1e-6);
    let (a, b) = (&p_old.input.initial[0], &p_new.input.initial[0]);
    let (dth, dda, draan) = (
        a.dtheta_deg - b.dtheta_deg,
        a.da_m - b.da_m,
        a.draan_deg - b.draan_deg,
    );
    // Carried nine days with the propagator's decay (k3 within 1% of its decay at this orbit,
    // flight-dynamics/tests/decay.rs), the pair's common decay error cancels in the relative
    // state; what remains is the differential one: Δa within 10 m, Δθ within 0.02°.
    let (ca, cb) = (&p_old.input.carried[0], &p_new.input.carried[0]);
    eprintln!(
        "9-day carry vs fresh: Δθ {dth:.4}°, Δa {dda:.2} m, ΔΩ {draan:.5}°; chief a {:.1} m, θ {:.4}°",
        ca.a_m - cb.a_m,
        wrap_deg(ca.arg_latitude_deg - cb.arg_latitude_deg)
    );
    assert!(
        dth.abs() < 0.02 && dda.abs() < 10.0 && draan.abs() < 0.005,
        "Δθ {dth}°, Δa {dda} m, ΔΩ {draan}°"
    );
    // The chief's own state: 1% of nine days' LOW_DRAG decay (~1.5 km) in a, and the along-track
    // drift that error integrates to.
    assert!((ca.a_m - cb.a_m).abs() < 30.0, "{} m", ca.a_m - cb.a_m);
    assert!(wrap_deg(ca.arg_latitude_deg - cb.arg_latitude_deg).abs() < 0.2);
    // And the same plan follows: the same maneuver within an orbit.
    let (mo, mn) = (
        p_old.result.maneuver_orbits.unwrap(),
        p_new.result.maneuver_orbits.unwrap(),
    );
    assert!(mo.abs_diff(mn) <= 2, "{mo} vs {mn} orbits");
}
