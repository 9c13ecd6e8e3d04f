// Exact float comparisons: node times on the uniform grid are whole orbits (exact in f64), and a
// minimum-time plan's objective is its drag, the same number.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::float_cmp)]
//! Minimum-time plans (`Objective::MinTime`) against independent references: the discrete minimum
//! of the paper's scenario 2 found with another solver (issue 15: bisection on the horizon with a
//! terminal constraint, 3632 orbits against the L1 optimum's 4403), the analytic bang-bang time of
//! a single pair (a lower bound of any discrete arrival), the L1 optimum (a lower bound of any
//! plan's paper cost) and clarabel on the identical LPs.

use flight_dynamics::minimum_maneuver;
use flight_dynamics::planner::{
    FormationProblem, Objective, Plan, PlanError, PlanOptions, PlanRequest, PlannerSettings, Solver,
};

#[path = "../benches/common/mod.rs"]
mod common;
use common::{request, t};

fn min_time(req: PlanRequest, solver: Solver) -> Result<Plan, PlanError> {
    let options = PlanOptions {
        objective: Objective::MinTime,
        ..PlanOptions::default()
    };
    FormationProblem::with_options(req, options)?.solve(&PlannerSettings {
        solver,
        ..PlannerSettings::default()
    })
}

/// The paper's §V-B scenario 2: a square across the SSO plane, 4 satellites, ±100 km, 5000 orbits.
fn scenario_2(horizon: usize) -> PlanRequest {
    request(
        550.0,
        98.0,
        100.0,
        horizon,
        vec![t(0.03, 0), t(0.0, 6), t(0.03, 6)],
    )
}

/// Scenario 1: a line of 4 satellites along the ISS orbit.
fn scenario_1() -> PlanRequest {
    request(440.0, 51.5, 100.0, 1400, vec![t(0.0, 1), t(0.0, 2), t(0.0, 3)])
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn val_scenario_2_min_time_plan_arrives_at_the_discrete_minimum_of_3632_orbits() {
    let plan = min_time(scenario_2(5000), Solver::Structured).unwrap();
    let mt = plan.minimum_time.as_ref().unwrap();
    assert_eq!(plan.objective_kind, Objective::MinTime);
    // Issue 15's figures, from an independent solver: the L1 optimum settles at orbit 4403, the
    // discrete minimum is 3632.
    assert_eq!(mt.l1_maneuver_orbits, Some(4403));
    assert_eq!(mt.arrival_orbits, 3632.0);
    assert_eq!(plan.maneuver_orbits, Some(3632));
    // The L1 optimum is the least paper cost of any feasible plan (1e-9: both solves stop at
    // 1e-10 relative gaps).
    assert!(plan.paper_cost >= mt.l1_paper_cost * (1.0 - 1e-9));
    // What was minimized is the drag.
    assert_eq!(plan.objective, plan.drag_orbits);
}

#[test]
fn val_a_single_pair_arrives_no_sooner_than_its_analytic_bang_bang_time() {
    // The paper's §V-A pair: 2 satellites, ℓ = 2, ±10 km.
    let req = request(440.0, 51.5, 10.0, 1500, vec![t(0.0, 2)]);
    let analytic = minimum_maneuver(
        &req.coefficients,
        req.u_min,
        req.u_max,
        req.da_min_m,
        req.da_max_m,
        req.targets[0].unwrapped_rad(),
    );
    let plan = min_time(req, Solver::Structured).unwrap();
    let mt = plan.minimum_time.as_ref().unwrap();
    // Piecewise-constant controls on one-orbit steps are a subset of the continuous ones: the
    // discrete arrival is at or after the analytic minimum, and at or before the L1 plan's.
    assert!(
        mt.arrival_orbits >= analytic.orbits,
        "{} < {}",
        mt.arrival_orbits,
        analytic.orbits
    );
    assert!(mt.arrival_orbits <= mt.l1_maneuver_orbits.unwrap() as f64);
    // One orbit of slack at most over the continuous bang-bang optimum (its last switch falls
    // inside a step).
    assert!(mt.arrival_orbits <= analytic.orbits.ceil() + 1.0);
}

#[test]
fn val_both_solvers_find_the_same_minimum_arrival_and_the_same_least_drag() {
    let s = min_time(scenario_1(), Solver::Structured).unwrap();
    let c = min_time(scenario_1(), Solver::Clarabel).unwrap();
    assert_eq!(s.solver, "structured");
    assert_eq!(c.solver, "clarabel");
    let (ms, mc) = (s.minimum_time.unwrap(), c.minimum_time.unwrap());
    assert_eq!(ms.arrival_orbits, mc.arrival_orbits);
    // 1e-6 relative, the planner's acceptance between solvers.
    assert!(
        rel(s.drag_orbits, c.drag_orbits) < 1e-6,
        "{} vs {}",
        s.drag_orbits,
        c.drag_orbits
    );
    // The arrival comes no later than the paper's plan settles (it is feasible for the search).
    assert!(ms.arrival_orbits <= ms.l1_maneuver_orbits.unwrap() as f64);
}

#[test]
fn the_min_time_plan_holds_every_member_at_its_target_from_the_arrival_on() {
    let plan = min_time(scenario_1(), Solver::Structured).unwrap();
    let arrival = plan.minimum_time.as_ref().unwrap().arrival_orbits as usize;
    let settle = PlannerSettings::default().settle_tolerance_rad;
    for (j, pair) in plan.pairs.iter().enumerate() {
        for k in arrival..plan.node_orbits.len() {
            assert!((plan.dtheta_rad[j][k] - pair.target_dtheta_rad).abs() < settle);
            // Δa = 0 from the arrival: the planner's dynamics tolerance, 1e-4 m.
            assert!(
                plan.da_m[j][k].abs() <= 1e-4,
                "Δa {} at node {k}",
                plan.da_m[j][k]
            );
        }
        assert!(pair.settled_orbit.unwrap() <= arrival);
    }
    // Past the arrival nobody needs drag: every satellite flies u_min there (the least drag).
    let u_min = scenario_1().u_min;
    for row in &plan.u {
        for &u in &row[arrival..] {
            assert!((u - u_min).abs() < 1e-6, "u {u} after the arrival");
        }
    }
}

#[test]
fn a_horizon_that_ends_before_the_minimum_arrival_is_refused_as_too_short() {
    // 3632 orbits is the minimum (issue 15): 3633 nodes span it, 3632 nodes do not.
    let plan = min_time(scenario_2(3633), Solver::Structured).unwrap();
    assert_eq!(plan.minimum_time.unwrap().arrival_orbits, 3632.0);
    // Satellite 4's analytic time (3631.6 orbits) refuses 3632 nodes up front; without that
    // check the search finds no node to arrive at.
    let err = min_time(scenario_2(3632), Solver::Structured).unwrap_err();
    assert!(
        matches!(err, PlanError::HorizonShorterThanMinimum { satellite: 4, .. }),
        "{err}"
    );
    let options = PlanOptions {
        objective: Objective::MinTime,
        enforce_minimum_horizon: false,
        ..PlanOptions::default()
    };
    let err = FormationProblem::with_options(scenario_2(3632), options)
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap_err();
    assert!(
        matches!(err, PlanError::NoArrival { horizon_orbits: 3632 }),
        "{err}"
    );
    assert_eq!(err.kind(), "horizon_too_short");
    assert!(err.to_string().contains("planner.horizon_orbits"));
}

#[test]
fn the_whole_search_stops_at_the_callers_time_limit() {
    // 50 ms: less than the search of scenario 2 takes (its L1 solve alone takes longer on this
    // machine's cores), so some LP of it runs out of time, and the search stops there.
    let options = PlanOptions {
        objective: Objective::MinTime,
        ..PlanOptions::default()
    };
    let err = FormationProblem::with_options(scenario_2(5000), options)
        .unwrap()
        .solve(&PlannerSettings {
            time_limit_s: 0.05,
            ..PlannerSettings::default()
        })
        .unwrap_err();
    assert_eq!(err.status(), Some("max_time"), "{err}");
}
