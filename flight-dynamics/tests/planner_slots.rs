#![allow(clippy::unwrap_used, clippy::expect_used, clippy::float_cmp)]
//! Slot allocation (issue 15, item 3) against independent references: closed forms of the
//! time-optimal double integrator with a velocity limit (bang, coast, bang), the LP's own discrete
//! minimum arrival (the minimum-time search, a different method: bisection over LPs), and the LP
//! solved for every assignment of a small formation (exhaustive).

use flight_dynamics::planner::{
    FormationProblem, Objective, PlanOptions, PlanRequest, PlannerSettings, RelativeState, allocate,
    choose_slots, minimum_time_from_s,
};

#[path = "../benches/common/mod.rs"]
mod common;
use common::{request, t};

/// |dΔa/dt| at full relative control [m/s] and |k1| [rad/(m s)].
fn rates(req: &PlanRequest) -> (f64, f64) {
    let c = &req.coefficients;
    (
        (c.k3_m_per_s * (req.u_max - req.u_min)).abs(),
        c.k1_rad_per_m_s.abs(),
    )
}

fn at(dtheta_rad: f64, da_m: f64) -> RelativeState {
    RelativeState {
        dtheta_rad,
        da_m,
        draan_rad: 0.0,
        de_m: [0.0, 0.0],
        e_m: None,
        di_rad: 0.0,
    }
}

fn time_s(req: &PlanRequest, x0: RelativeState, target_rad: f64) -> f64 {
    minimum_time_from_s(
        &req.coefficients,
        req.u_min,
        req.u_max,
        req.da_min_m,
        req.da_max_m,
        &x0,
        target_rad,
    )
    .unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn val_minimum_times_match_the_closed_forms_of_the_bang_coast_bang_maneuver() {
    // §V-A's pair: 440 km, ±10 km. Δθ' = k1 Δa, |Δa'| ≤ r; z = Δθ / |k1| is a double integrator.
    let req = request(440.0, 51.5, 10.0, 1500, vec![t(0.0, 2)]);
    let (r, k1) = rates(&req);
    // Δθ moves opposite to Δa (k1 < 0): a positive target needs Δa < 0, bounded by 10 km.
    let b = 10e3;
    // From rest, short of the bound: two ramps, T = 2 √(D / r).
    let small = 0.2 * b * b / r * k1; // a Δθ whose peak |Δa| is √0.2 b < b
    let d = small / k1;
    assert!(rel(time_s(&req, at(0.0, 0.0), small), 2.0 * (d / r).sqrt()) < 1e-12);
    // From rest, at the bound: ramp b / r, coast, ramp: T = D / b + b / r.
    let far = TAU_2;
    let d = far / k1;
    assert!(rel(time_s(&req, at(0.0, 0.0), far), d / b + b / r) < 1e-12);
    // Moving towards the target exactly fast enough to stop on it: T = |Δa_0| / r, D = Δa_0² / 2r.
    let v0 = -4e3;
    let stop = v0 * v0 / (2.0 * r) * k1;
    assert!(rel(time_s(&req, at(0.0, v0), stop), v0.abs() / r) < 1e-9);
    // On the target but moving: brake (|Δa_0| / r, overshooting Δa_0² / 2r), then come back from
    // rest in two ramps (√2 |Δa_0| / r): T = (1 + √2) |Δa_0| / r.
    assert!(rel(time_s(&req, at(0.5, v0), 0.5), (1.0 + 2f64.sqrt()) * v0.abs() / r) < 1e-9);
    // Already there: no time at all.
    assert_eq!(time_s(&req, at(0.5, 0.0), 0.5), 0.0);
    // A Δa bound of zero on the side the maneuver needs forbids it.
    let c = &req.coefficients;
    assert_eq!(
        minimum_time_from_s(c, req.u_min, req.u_max, 0.0, 10e3, &at(0.0, 0.0), 1.0),
        None
    );
}

const TAU_2: f64 = 2.0 * std::f64::consts::TAU;

#[test]
fn val_a_moving_members_lp_arrival_is_its_minimum_time_rounded_to_the_orbit_grid() {
    // One member 0.3 rad ahead and 3 km high (drifting back), sent two revolutions on.
    let mut req = request(440.0, 51.5, 10.0, 1500, vec![t(0.0, 2)]);
    req.initial = vec![at(0.3, 3e3)];
    let continuous = time_s(&req, req.initial[0], req.targets[0].unwrapped_rad()) / req.coefficients.period_s;
    let options = PlanOptions {
        objective: Objective::MinTime,
        ..PlanOptions::default()
    };
    let plan = FormationProblem::with_options(req, options)
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    let arrival = plan.minimum_time.unwrap().arrival_orbits;
    // A piecewise-constant control per orbit is one of the continuous controls, so the discrete
    // arrival is no sooner (less a hair: the arrival band is 5e-7 rad wide); rounding each of the
    // maneuver's two switches to a node costs at most an orbit.
    assert!(arrival >= continuous - 1e-3, "{arrival} < {continuous}");
    assert!(arrival <= continuous.ceil() + 2.0, "{arrival} ≫ {continuous}");
}

/// A staggered release: the members drift apart from a string of pearls, and the operator lists
/// the slots in an order that crosses them.
fn staggered() -> PlanRequest {
    let mut req = request(440.0, 51.5, 20.0, 1200, vec![t(0.02, 1), t(0.06, 0), t(0.01, 0)]);
    let rev = std::f64::consts::TAU;
    req.initial = vec![at(0.005 * rev, 0.0), at(0.012 * rev, -500.0), at(0.02 * rev, 0.0)];
    req
}

#[test]
fn val_uncrossing_a_formation_finds_the_members_already_in_place() {
    // Each member starts exactly in a slot at rest: the best assignment takes no time at all.
    let mut req = request(440.0, 51.5, 20.0, 600, vec![t(0.03, 0), t(0.01, 0), t(0.02, 0)]);
    let rev = std::f64::consts::TAU;
    req.initial = vec![at(0.01 * rev, 0.0), at(0.02 * rev, 0.0), at(0.03 * rev, 0.0)];
    let a = allocate(&req).unwrap();
    assert_eq!(a.assignment, vec![1, 2, 0]);
    assert_eq!(a.bottleneck_orbits, 0.0);
    assert!(a.given_bottleneck_orbits > 0.0);
    let choice = choose_slots(&req, PlanOptions::default(), &PlannerSettings::default()).unwrap();
    assert_eq!(choice.assignment, vec![1, 2, 0]);
    // Held where they are from the start: the L1 plan settles at once.
    assert_eq!(choice.plan().maneuver_orbits, Some(0));
    assert_eq!(
        choice.gain_orbits(),
        choice.given.maneuver_orbits.map(|o| o as i64)
    );
}

#[test]
fn val_the_chosen_assignment_arrives_no_later_than_any_other_in_the_lp() {
    // Every one of the 3! assignments planned for its discrete minimum time: the choice from the
    // pairwise times must be among the earliest.
    let req = staggered();
    let options = PlanOptions {
        objective: Objective::MinTime,
        ..PlanOptions::default()
    };
    let settings = PlannerSettings::default();
    let arrival = |a: &[usize]| {
        let plan = FormationProblem::with_options(req.with_assignment(a), options)
            .unwrap()
            .solve(&settings)
            .unwrap();
        plan.minimum_time.unwrap().arrival_orbits
    };
    let all = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];
    let best = all.iter().map(|a| arrival(a)).fold(f64::INFINITY, f64::min);
    let choice = choose_slots(&req, options, &settings).unwrap();
    assert!(!choice.allocation.is_given_order());
    let chosen = choice.plan().minimum_time.as_ref().unwrap().arrival_orbits;
    assert_eq!(chosen, best);
    assert!(choice.gain_orbits().unwrap() > 0);
    // The pairwise times are lower bounds of the LP's (the members share the chief's control).
    assert!(choice.allocation.bottleneck_orbits <= chosen + 1e-3);
}

#[test]
fn an_order_that_leaves_a_member_short_of_its_slot_is_replaced_by_one_that_reaches_every_slot() {
    // Δa ≥ 0 only (da_min = 0): Δθ can only fall (k1 < 0), so the member at −60° cannot reach
    // −40°; the given order asks it to, the swap does not.
    let mut req = request(
        440.0,
        51.5,
        20.0,
        1500,
        vec![t(-70.0 / 360.0, 0), t(-40.0 / 360.0, 0)],
    );
    req.da_min_m = 0.0;
    req.initial = vec![
        at((-30.0_f64).to_radians(), 0.0),
        at((-60.0_f64).to_radians(), 0.0),
    ];
    let a = allocate(&req).unwrap();
    assert!(a.minimum_orbits[1][1].is_infinite());
    assert!(a.given_bottleneck_orbits.is_infinite());
    assert_eq!(a.assignment, vec![1, 0]);
    assert!(a.bottleneck_orbits.is_finite());
}
