#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The structured interior-point solver against independent references: clarabel's optimum on the
//! identical problem, and HiGHS's (server/tests/data/lp/reference.json, dual simplex on the MPS
//! that `dragfleet plan --mps` writes for the same request). Tolerances are stated at each
//! assertion.

use std::path::Path;

use flight_dynamics::planner::{
    FormationProblem, Plan, PlanError, PlanOptions, PlanRequest, PlannerSettings, RelativeState, Solver,
    TimeGrid, step_coefficients,
};
use proptest::prelude::*;

#[path = "../benches/common/mod.rs"]
mod common;

/// A request on the paper's spacecraft and density; targets as (Δθ_f [rev], ℓ).
fn request(alt_km: f64, inc_deg: f64, da_km: f64, horizon: usize, targets: &[(f64, i64)]) -> PlanRequest {
    let targets = targets.iter().map(|&(rev, l)| common::t(rev, l)).collect();
    common::request(alt_km, inc_deg, da_km, horizon, targets)
}

fn structured(problem: &FormationProblem) -> Result<Plan, PlanError> {
    problem.solve_structured(&PlannerSettings::default())
}

fn clarabel(problem: &FormationProblem) -> Result<Plan, PlanError> {
    problem.solve(&PlannerSettings {
        solver: Solver::Clarabel,
        ..PlannerSettings::default()
    })
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Both solvers on `problem`; the structured optimum equals clarabel's to 1e-6 relative (the
/// issue's acceptance; both stop at 1e-10 relative gaps, so they agree far closer) and both pass
/// the SI residual checks (an `Ok` plan has passed them).
fn same_optimum(problem: &FormationProblem) -> (Plan, Plan) {
    let s = structured(problem).unwrap();
    let c = clarabel(problem).unwrap();
    assert_eq!(s.solver, "structured");
    assert_eq!(c.solver, "clarabel");
    assert_eq!(s.status, "solved");
    assert!(
        rel(s.objective, c.objective) < 1e-6,
        "structured {} vs clarabel {} (rel {:e})",
        s.objective,
        c.objective,
        rel(s.objective, c.objective)
    );
    (s, c)
}

/// HiGHS's optimum of `name` from server/tests/data/lp/reference.json.
fn highs_objective(name: &str) -> f64 {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../server/tests/data/lp/reference.json");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    v[name]["objective"].as_f64().unwrap()
}

#[test]
fn val_paper_lp_structured_optimum_equals_clarabel_and_highs() {
    // Paper §V-A, as server/tests/data/lp/paper-lp-2sat.toml: 2 satellites, 440 km / 51.5°,
    // ±10 km, Δθ_f = 0, ℓ = 2, 1500 orbits.
    let problem = FormationProblem::new(request(440.0, 51.5, 10.0, 1500, &[(0.0, 2)])).unwrap();
    let (s, _) = same_optimum(&problem);
    let highs = highs_objective("paper-lp-2sat");
    // HiGHS dual simplex is exact to its 1e-7 feasibility tolerance; 1e-6 relative as lp_reference.rs.
    assert!(
        rel(s.objective, highs) < 1e-6,
        "structured {} vs HiGHS {highs}",
        s.objective
    );
    // The default solver is the structured one, without fallback here.
    let d = problem.solve(&PlannerSettings::default()).unwrap();
    assert_eq!(d.solver, "structured");
}

#[test]
fn val_iss_line_4sat_1400_structured_optimum_equals_clarabel() {
    let problem =
        FormationProblem::new(request(440.0, 51.5, 100.0, 1400, &[(0.0, 1), (0.0, 2), (0.0, 3)])).unwrap();
    same_optimum(&problem);
}

#[test]
fn val_sso_square_4sat_5000_structured_optimum_equals_clarabel() {
    let problem = FormationProblem::new(request(
        550.0,
        98.0,
        100.0,
        5000,
        &[(0.03, 0), (0.0, 6), (0.03, 6)],
    ))
    .unwrap();
    same_optimum(&problem);
}

#[test]
fn val_a_fleet_of_12_solved_member_by_member_has_clarabels_optimum() {
    // 11 members: past the block factor, the normal equations are solved by member chains and
    // the chief's Riccati recursion. The fleet of benches/common (ℓ spread over 0..3).
    let problem = FormationProblem::new(common::fleet(12)).unwrap();
    same_optimum(&problem);
}

/// Scenario 1 planned from deployment, then re-planned one orbit later from where the first plan
/// put the members after that orbit, off by what a flown orbit gets wrong (Δa 30 m high, Δθ 1e-4
/// relative): the first plan and the re-plan's problem.
fn replanned(grid: TimeGrid) -> (FormationProblem, Plan, FormationProblem) {
    let options = PlanOptions {
        time_grid: grid,
        enforce_minimum_horizon: false,
        ..PlanOptions::default()
    };
    let first = FormationProblem::with_options(
        request(440.0, 51.5, 100.0, 1400, &[(0.0, 1), (0.0, 2), (0.0, 3)]),
        options,
    )
    .unwrap();
    let plan = structured(&first).unwrap();
    let k = plan.node_orbits.partition_point(|&x| x <= 1.0) - 1;
    let mut next = request(440.0, 51.5, 100.0, 1399, &[(0.0, 1), (0.0, 2), (0.0, 3)]);
    next.initial = (0..3)
        .map(|j| RelativeState {
            dtheta_rad: plan.dtheta_rad[j][k] * (1.0 + 1e-4),
            da_m: plan.da_m[j][k] + 30.0,
            draan_rad: 0.0,
            de_m: [0.0, 0.0],
            e_m: None,
            di_rad: 0.0,
        })
        .collect();
    (
        first,
        plan,
        FormationProblem::with_options(next, options).unwrap(),
    )
}

#[test]
fn val_a_re_plan_started_from_the_previous_plan_reaches_clarabels_optimum() {
    for grid in [
        TimeGrid::Uniform,
        TimeGrid::Graded {
            fine_orbits: 24,
            block_steps: 8,
            max_step_orbits: 32,
        },
    ] {
        let (first, _, next) = replanned(grid);
        let (_, warm) = first.solve_warm(&PlannerSettings::default(), None).unwrap();
        let warm = warm.expect("a structured solve keeps its point");
        let (plan, again) = next
            .solve_warm(
                &PlannerSettings {
                    verbose: true,
                    ..PlannerSettings::default()
                },
                Some((&warm, 1.0)),
            )
            .unwrap();
        assert_eq!(plan.solver, "structured");
        assert!(again.is_some());
        // Clarabel on the identical problem, cold: 1e-6 relative (the planner's acceptance).
        let reference = clarabel(&next).unwrap().objective;
        assert!(
            rel(plan.objective, reference) < 1e-6,
            "{grid:?}: warm {} vs clarabel {reference}",
            plan.objective
        );
    }
}

#[test]
fn regress_a_re_plan_started_from_the_previous_plan_takes_fewer_iterations_than_a_cold_one() {
    // Measured on this case: 20 iterations cold, 16 warm (canonical grid).
    let (first, _, next) = replanned(TimeGrid::Uniform);
    let (_, warm) = first.solve_warm(&PlannerSettings::default(), None).unwrap();
    let cold = structured(&next).unwrap();
    let (plan, _) = next
        .solve_warm(&PlannerSettings::default(), Some((&warm.unwrap(), 1.0)))
        .unwrap();
    assert!(
        plan.iterations < cold.iterations,
        "warm {} vs cold {} iterations",
        plan.iterations,
        cold.iterations
    );
}

#[test]
fn an_unreachable_final_da_is_a_failure_from_both_solvers_not_a_plan() {
    // A member starts 50 km high with 10 orbits to bring Δa to 0: at most |k3| T (u_max − u_min)
    // ≈ 0.1 km per orbit can be shed, so Δa_N = 0 is out of reach and the LP is infeasible.
    let mut req = request(440.0, 51.5, 100.0, 10, &[(0.0, 0)]);
    req.initial[0].da_m = 50e3;
    let options = PlanOptions {
        enforce_minimum_horizon: false,
        ..PlanOptions::default()
    };
    let problem = FormationProblem::with_options(req, options).unwrap();
    let s = structured(&problem).unwrap_err();
    assert!(matches!(s, PlanError::SolverFailed { .. }), "{s}");
    let c = clarabel(&problem).unwrap_err();
    assert!(matches!(c, PlanError::SolverFailed { .. }), "{c}");
    // The default (structured, then clarabel) fails too.
    let d = problem.solve(&PlannerSettings::default()).unwrap_err();
    assert_eq!(d.kind(), "solver_failed", "{d}");
}

#[test]
fn an_infeasible_request_the_bounds_do_not_reveal_is_a_failure_too() {
    // The member starts half an orbit's full-drag Δa change high, which the Δa bounds allow to
    // shed, but the u caps pin both satellites to u_min on every step: Δu = 0, so Δa never
    // changes and Δa_N = 0 is out of reach; only the solver can tell.
    let mut req = request(440.0, 51.5, 100.0, 4, &[(0.0, 0)]);
    let ramp = step_coefficients(&req.coefficients, 1.0).1.abs() * (req.u_max - req.u_min);
    req.initial[0].da_m = 0.5 * ramp;
    let options = PlanOptions {
        enforce_minimum_horizon: false,
        ..PlanOptions::default()
    };
    let u_min = req.u_min;
    let problem = FormationProblem::with_options(req, options)
        .unwrap()
        .with_u_caps(vec![vec![u_min; 3]; 2])
        .unwrap();
    let s = structured(&problem).unwrap_err();
    assert!(matches!(s, PlanError::SolverFailed { .. }), "{s}");
    let c = clarabel(&problem).unwrap_err();
    assert!(matches!(c, PlanError::SolverFailed { .. }), "{c}");
}

/// A random small instance: n 2–5, horizon 50–400 orbits, targets with ℓ ≠ 0, Δa bounds, u caps
/// on some steps, uniform or graded time grid, w_θ over four decades, members off their initial
/// Δθ = 0 (Δa_1 = 0 keeps every instance feasible).
#[derive(Debug, Clone)]
struct Case {
    alt_km: f64,
    da_km: f64,
    horizon: usize,
    targets: Vec<(f64, i64)>,
    caps: Option<Vec<Vec<f64>>>,
    graded: bool,
    w_theta: f64,
    dtheta0: Vec<f64>,
}

fn case() -> impl Strategy<Value = Case> {
    (
        // Up to 8 members: both factorizations of the normal equations (block below 6 members,
        // member chains from 6).
        2usize..=9,
        50usize..=400,
        350.0..600.0f64,
        2.0..100.0f64,
        any::<bool>(),
        any::<bool>(),
        any::<u64>(),
        -1.0..3.0f64,
    )
        .prop_map(|(n, horizon, alt_km, da_km, graded, capped, seed, log_w)| {
            // A small deterministic generator for the per-member and per-step values.
            let mut state = seed | 1;
            let mut next = move || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64
            };
            let targets: Vec<(f64, i64)> = (1..n)
                .map(|_| (next() - 0.5, (next() * 5.0) as i64 - 2))
                .collect();
            let steps = if graded {
                TimeGrid::Graded {
                    fine_orbits: 20,
                    block_steps: 10,
                    max_step_orbits: 8,
                }
                .steps(horizon - 1)
                .len()
            } else {
                horizon - 1
            };
            let caps = capped.then(|| {
                (0..n)
                    .map(|_| {
                        (0..steps)
                            .map(|_| if next() < 0.3 { 0.2 + 0.8 * next() } else { 1.0 })
                            .collect()
                    })
                    .collect()
            });
            let dtheta0 = (1..n).map(|_| next() - 0.5).collect();
            Case {
                alt_km,
                da_km,
                horizon,
                targets,
                caps,
                graded,
                w_theta: 10f64.powf(log_w),
                dtheta0,
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn random_small_instances_have_the_same_optimum_both_ways(c in case()) {
        let mut req = request(c.alt_km, 51.5, c.da_km, c.horizon, &c.targets);
        req.w_theta = c.w_theta;
        for (x0, th) in req.initial.iter_mut().zip(&c.dtheta0) {
            x0.dtheta_rad = *th;
        }
        let options = PlanOptions {
            time_grid: if c.graded {
                TimeGrid::Graded { fine_orbits: 20, block_steps: 10, max_step_orbits: 8 }
            } else {
                TimeGrid::Uniform
            },
            enforce_minimum_horizon: false,
            ..PlanOptions::default()
        };
        let mut problem = FormationProblem::with_options(req, options).unwrap();
        if let Some(caps) = c.caps.clone() {
            problem = problem.with_u_caps(caps).unwrap();
        }
        // Both succeed (SI residual checks included) and agree to 1e-6 relative.
        let s = structured(&problem);
        let k = clarabel(&problem);
        prop_assert!(s.is_ok(), "structured: {:?}", s.err());
        prop_assert!(k.is_ok(), "clarabel: {:?}", k.err());
        let (s, k) = (s.unwrap(), k.unwrap());
        prop_assert!(
            rel(s.objective, k.objective) < 1e-6,
            "structured {} vs clarabel {}", s.objective, k.objective
        );
    }
}
