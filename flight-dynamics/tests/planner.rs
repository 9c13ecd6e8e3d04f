#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Planner tests against the paper (§V-A), analytic results and physics.
//! Tolerances are stated at each assertion.

use std::f64::consts::TAU;

use flight_dynamics::planner::{
    FormationProblem, PlanError, PlanRequest, PlannerSettings, RelativeState, Target,
};
use flight_dynamics::{
    ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft, minimum_maneuver,
};

fn request(alt_km: f64, inc_deg: f64, da_km: f64, horizon: usize, targets: &[(f64, i64)]) -> PlanRequest {
    let orbit = ReferenceOrbit::from_altitude(alt_km * 1e3, inc_deg.to_radians()).unwrap();
    let sc = Spacecraft::paper_cubesat();
    let coefficients = LinearCoefficients::new(&orbit, &sc, &ExponentialAtmosphere::vallado()).unwrap();
    PlanRequest {
        orbit,
        coefficients,
        n_satellites: targets.len() + 1,
        u_min: sc.u_min(),
        u_max: sc.u_max(),
        da_min_m: -da_km * 1e3,
        da_max_m: da_km * 1e3,
        horizon_orbits: horizon,
        w_theta: 1.0,
        targets: targets
            .iter()
            .map(|&(deg, l)| Target {
                dtheta_f_rad: f64::to_radians(deg),
                l,
            })
            .collect(),
        initial: vec![RelativeState::default(); targets.len()],
    }
}

/// Paper §V-A: 2 satellites, 440 km / 51.5°, ±10 km, Δθ_f = 0, ℓ = 2, 1500 orbits.
fn paper_lp() -> PlanRequest {
    request(440.0, 51.5, 10.0, 1500, &[(0.0, 2)])
}

#[test]
fn val_paper_lp_reaches_720_deg_and_minus_1_486_deg_of_raan() {
    let plan = FormationProblem::new(paper_lp())
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    let p = &plan.pairs[0];
    // Paper §V-A: "the relative AoL increases by 720°". Tolerance: the settling tolerance 1e-6 rad.
    assert!(
        (p.final_dtheta_rad - 2.0 * TAU).abs() < 1e-6,
        "{}",
        p.final_dtheta_rad
    );
    // design.md: ΔΩ ≈ −1.486° (k4·4π). Tolerance 0.002°.
    assert!(
        (p.final_draan_rad.to_degrees() + 1.486).abs() < 2e-3,
        "{}",
        p.final_draan_rad.to_degrees()
    );
    // Constraint Δa_N = 0 and |Δa| ≤ 10 km (paper: "the 10 km altitude constraint was satisfied");
    // tolerance 1 mm, far below the planner's residual acceptance.
    assert!(p.final_da_m.abs() < 1e-3, "{}", p.final_da_m);
    assert!(p.max_abs_da_m <= 10e3 + 1e-3, "{}", p.max_abs_da_m);
    // Paper: "the orbital altitude of the second satellite is decreased first": the first node
    // with |Δa| > 1 m has Δa < 0.
    let first = plan.da_m[0].iter().find(|a| a.abs() > 1.0).copied().unwrap();
    assert!(first < 0.0, "satellite 2 climbs first: {first}");
    // Bang-bang (L1 cost, paper §IV-C): ≥ 95% of controls within 1e-4 of u_min or u_max.
    let (mut at_bound, mut total) = (0usize, 0usize);
    for u in plan.u.iter().flatten() {
        total += 1;
        if (u - 0.2).abs() < 1e-4 || (u - 1.0).abs() < 1e-4 {
            at_bound += 1;
        }
    }
    assert!(
        at_bound as f64 >= 0.95 * total as f64,
        "{at_bound}/{total} at bounds"
    );
    assert_eq!(plan.status, "solved");
}

#[test]
fn val_paper_lp_maneuver_time_is_at_least_and_near_the_analytic_minimum() {
    let req = paper_lp();
    let c = req.coefficients;
    let plan = FormationProblem::new(req)
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    // Analytic bang-bang minimum (design.md: ≈ 1116 orbits). The LP's nodes are whole orbits, so
    // it cannot settle before floor(minimum); "a few percent": within 3%.
    let m = minimum_maneuver(&c, 0.2, 1.0, -10e3, 10e3, 2.0 * TAU);
    let settled = plan.maneuver_orbits.unwrap() as f64;
    assert!(settled >= m.orbits.floor(), "{settled} < {}", m.orbits);
    assert!(settled <= 1.03 * m.orbits, "{settled} vs {}", m.orbits);
}

#[test]
fn val_iss_line_maneuver_time_is_near_the_analytic_minimum() {
    // Paper scenario 1 as an open-loop LP: ℓ = 1, 2, 3, ±100 km, 1400 orbits. The farthest member
    // sets the time; each pair's minimum bounds the LP from below; within 5% above it.
    let req = request(440.0, 51.5, 100.0, 1400, &[(0.0, 1), (0.0, 2), (0.0, 3)]);
    let c = req.coefficients;
    let plan = FormationProblem::new(req)
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    for p in &plan.pairs {
        let m = minimum_maneuver(&c, 0.2, 1.0, -100e3, 100e3, p.target_dtheta_rad);
        let s = p.settled_orbit.unwrap() as f64;
        assert!(
            s >= m.orbits.floor(),
            "satellite {}: {s} < {}",
            p.satellite,
            m.orbits
        );
    }
    let worst = minimum_maneuver(&c, 0.2, 1.0, -100e3, 100e3, 3.0 * TAU).orbits;
    let settled = plan.maneuver_orbits.unwrap() as f64;
    assert!(settled <= 1.05 * worst, "{settled} vs {worst}");
    // Fundamental limit (paper eq. 9): each ΔΩ_N = k4·Δθ_N to 1e-9 rad (it is how ΔΩ is defined in
    // the linear model), and Δθ_N on target to the settling tolerance.
    for p in &plan.pairs {
        assert!((p.final_dtheta_rad - p.target_dtheta_rad).abs() < 1e-6);
        assert!((p.final_draan_rad - c.k4 * p.final_dtheta_rad).abs() < 1e-9);
    }
}

#[test]
fn val_spherical_distance_is_the_node_separation_when_dtheta_is_zero() {
    // With Δθ = 0 both satellites cross the equator together, ΔΩ apart: distance = a·|ΔΩ|
    // (spherical geometry), to 1e-9 relative.
    let plan = FormationProblem::new(paper_lp())
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    let p = &plan.pairs[0];
    let a = paper_lp().orbit.semi_major_axis_m();
    let expected = a * p.final_draan_rad.abs();
    assert!(
        (p.spherical_distance_m / expected - 1.0).abs() < 1e-6,
        "{} vs {expected}",
        p.spherical_distance_m
    );
}

/// The paper's §V-A problem solved under `settings`, expected to fail.
fn paper_lp_refused(settings: &PlannerSettings) -> PlanError {
    FormationProblem::new(paper_lp())
        .unwrap()
        .solve(settings)
        .unwrap_err()
}

#[test]
fn regress_a_solve_out_of_time_stops_with_max_time() {
    // No time at all: clarabel stops at its first check of the clock, and the planner says so.
    let err = paper_lp_refused(&PlannerSettings {
        time_limit_s: 0.0,
        ..PlannerSettings::default()
    });
    assert!(
        matches!(&err, PlanError::SolverFailed { status, .. } if status == "max_time"),
        "{err}"
    );
}

#[test]
fn regress_a_solution_over_tolerance_is_a_failure_whatever_the_solver_says() {
    // No interior-point solution meets a 1e-30 rad residual: the planner must refuse it.
    let err = paper_lp_refused(&PlannerSettings {
        max_dynamics_residual_rad: 1e-30,
        ..PlannerSettings::default()
    });
    assert!(
        matches!(
            err,
            PlanError::ResidualTooLarge {
                what: "max_dynamics_residual_rad",
                ..
            }
        ),
        "{err}"
    );
    assert_eq!(err.kind(), "residual_too_large");
}

#[test]
fn a_horizon_shorter_than_the_minimum_names_the_minimum_horizon() {
    let mut req = paper_lp();
    req.horizon_orbits = 1000;
    let err = FormationProblem::new(req).unwrap_err();
    // Analytic minimum ≈ 1116 orbits (design.md) → at least 1118 nodes.
    match &err {
        PlanError::HorizonShorterThanMinimum {
            minimum_horizon_orbits,
            ..
        } => {
            assert!((1117..=1118).contains(minimum_horizon_orbits), "{err}");
        }
        other => panic!("unexpected {other}"),
    }
    assert!(err.to_string().contains("planner.horizon_orbits"), "{err}");
    assert!(err.to_string().contains("at least"), "{err}");
}

#[test]
fn each_bad_input_gets_its_error_naming_the_field() {
    type Mutation = Box<dyn Fn(&mut PlanRequest)>;
    let cases: Vec<(&str, Mutation)> = vec![
        ("spacecraft.u_min", Box::new(|r| r.u_min = 1.0)),
        ("spacecraft.u_min", Box::new(|r| r.u_min = 1.5)),
        ("planner.da_min_km", Box::new(|r| r.da_min_m = 1e3)),
        ("planner.da_min_km", Box::new(|r| r.da_max_m = -1e3)),
        ("planner.da_min_km", Box::new(|r| r.da_max_m = f64::NAN)),
        ("planner.w_theta", Box::new(|r| r.w_theta = 0.0)),
        ("planner.w_theta", Box::new(|r| r.w_theta = f64::INFINITY)),
        ("planner.horizon_orbits", Box::new(|r| r.horizon_orbits = 1)),
        (
            "satellites[2].dtheta_f",
            Box::new(|r| r.targets[0].dtheta_f_rad = f64::NAN),
        ),
        (
            "satellites",
            Box::new(|r| {
                r.n_satellites = 1;
                r.targets.clear();
                r.initial.clear();
            }),
        ),
        ("satellites[2].initial", Box::new(|r| r.initial[0].da_m = 20e3)),
    ];
    for (field, mutate) in cases {
        let mut req = paper_lp();
        mutate(&mut req);
        let err = FormationProblem::new(req).unwrap_err();
        assert!(err.to_string().contains(field), "expected {field} in: {err}");
        assert_eq!(err.kind(), "invalid_input", "{err}");
    }
}

#[test]
fn val_a_pair_with_nothing_to_do_stays_put_at_minimum_drag() {
    // Target Δθ* = 0 from rest: the optimum is to do nothing, all u = u_min (the L1 cost on u).
    let req = request(440.0, 51.5, 10.0, 50, &[(0.0, 0)]);
    let plan = FormationProblem::new(req)
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    for u in plan.u.iter().flatten() {
        assert!((u - 0.2).abs() < 1e-6, "{u}");
    }
    // Objective = Σ u = 2 satellites × 49 steps × 0.2 (analytic).
    assert!(
        (plan.objective - 2.0 * 49.0 * 0.2).abs() < 1e-6,
        "{}",
        plan.objective
    );
    assert_eq!(plan.maneuver_orbits, Some(0));
}

#[test]
fn val_a_member_that_must_climb_makes_the_chief_descend() {
    // Δθ* < 0 needs the member above the chief; only the chief can create that, by high drag.
    let req = request(440.0, 51.5, 10.0, 400, &[(-60.0, 0)]);
    let plan = FormationProblem::new(req)
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    let first = plan.da_m[0].iter().find(|a| a.abs() > 1.0).copied().unwrap();
    assert!(first > 0.0, "{first}");
    assert!(
        plan.u[0][0] > 0.99 && plan.u[1][0] < 0.21,
        "chief {} member {}",
        plan.u[0][0],
        plan.u[1][0]
    );
    assert!((plan.pairs[0].final_dtheta_rad - f64::to_radians(-60.0)).abs() < 1e-6);
}

#[test]
fn val_capped_drag_slows_the_maneuver_to_the_analytic_minimum_of_the_cap() {
    // An attitude held only in eclipse caps u below u_max. With every step capped at 0.6, the
    // problem is the paper LP with u_max = 0.6, whose bang-bang minimum is analytic; the LP must
    // respect every cap and settle within 2% of that minimum (the paper LP itself lands on its
    // minimum to the orbit).
    let c = paper_lp().coefficients;
    let m = minimum_maneuver(&c, 0.2, 0.6, -10e3, 10e3, 2.0 * TAU);
    let horizon = (1.3 * m.orbits) as usize;
    let problem = FormationProblem::new(request(440.0, 51.5, 10.0, horizon, &[(0.0, 2)])).unwrap();
    let steps = problem.steps_orbits().len();
    let capped = problem.with_u_caps(vec![vec![0.6; steps]; 2]).unwrap();
    let plan = capped.solve(&PlannerSettings::default()).unwrap();
    assert!(plan.u.iter().flatten().all(|&u| u <= 0.6 + 1e-7));
    let settled = plan.maneuver_orbits.unwrap() as f64;
    assert!(
        settled >= m.orbits - 1.0 && settled <= 1.02 * m.orbits,
        "{settled} vs {}",
        m.orbits
    );
    // A cap outside [u_min, u_max] or of the wrong shape is refused, naming the field.
    let e = FormationProblem::new(paper_lp())
        .unwrap()
        .with_u_caps(vec![vec![0.1; steps]; 2])
        .unwrap_err();
    assert!(e.to_string().contains("u_caps"), "{e}");
    assert!(
        FormationProblem::new(paper_lp())
            .unwrap()
            .with_u_caps(vec![vec![0.5; 3]; 2])
            .is_err()
    );
}
