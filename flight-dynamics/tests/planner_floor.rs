#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The altitude floor (issue 15, item 5) against independent references: the closed-form decay
//! time through an exponential atmosphere, and the mean decay a' = k3(a) u integrated in time
//! (RK4, k3 re-linearized at every altitude) flying a plan's controls.

use flight_dynamics::atmosphere::{Atmosphere, AtmosphereError};
use flight_dynamics::constants::R_EARTH_M;
use flight_dynamics::planner::floor::{
    drag_budget_orbits, end_altitude_m, full_drag_seconds_between, lifetime_s, scaled_k3,
};
use flight_dynamics::planner::{FormationProblem, PlanError, PlanRequest, PlannerSettings};
use flight_dynamics::{ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft};

#[path = "../benches/common/mod.rs"]
mod common;
use common::{request, t};

/// One exponential layer, ρ = ρ0 e^{−(h − h0)/H}, for the closed form.
#[derive(Debug)]
struct Layer;
const RHO0: f64 = 2.0e-12; // [kg/m³] at 400 km, about Vallado's table there
const H0: f64 = 400e3;
const SCALE_M: f64 = 60e3;
impl Atmosphere for Layer {
    fn density_kg_m3(&self, altitude_m: f64) -> Result<f64, AtmosphereError> {
        Ok(RHO0 * (-(altitude_m - H0) / SCALE_M).exp())
    }
}

#[test]
fn val_the_full_drag_time_between_two_altitudes_is_the_exponential_atmospheres_closed_form() {
    // k3(h) = k3(h_ref) ρ(h)/ρ(h_ref) √(a/a_ref): ∫ dh / |k3(h)| = H (e^{(h1−h_ref)/H} −
    // e^{(h2−h_ref)/H}) / |k3(h_ref)| with the slowly varying √(a/a_ref) taken out at the
    // integral's weighted centre (its change over 40 km is 0.3%; the error of doing so ~1e-4).
    let orbit = ReferenceOrbit::from_altitude(440e3, 51.5_f64.to_radians()).unwrap();
    let c = LinearCoefficients::new(&orbit, &Spacecraft::paper_cubesat(), &Layer).unwrap();
    let (h1, h2) = (440e3, 400e3);
    let k3 = scaled_k3(&c, &Layer, 440e3);
    let numeric = full_drag_seconds_between(&k3, h1, h2).unwrap();
    // The weight e^{−x/H}, x = h1 − h on [0, L], has its mean at H − L e^{−L/H} / (1 − e^{−L/H}).
    let (l, decay) = (h1 - h2, (-(h1 - h2) / SCALE_M).exp());
    let centre = h1 - (SCALE_M - l * decay / (1.0 - decay));
    let root = ((R_EARTH_M + centre) / (R_EARTH_M + 440e3)).sqrt();
    let closed = SCALE_M * (1.0 - decay) / (c.k3_m_per_s.abs() * root);
    assert!(
        (numeric / closed - 1.0).abs() < 1e-3,
        "{numeric} against {closed}"
    );
    // The inverse: the drag that takes it to 400 km ends it at 400 km (to a millimetre).
    let budget = drag_budget_orbits(&k3, c.period_s, h1, h2).unwrap();
    assert!((end_altitude_m(&k3, c.period_s, h1, budget).unwrap() - h2).abs() < 1e-2);
    // A lifetime at u is the full-drag time over u.
    let full = lifetime_s(&k3, h1, 1.0).unwrap();
    assert!((lifetime_s(&k3, h1, 0.2).unwrap() / full - 5.0).abs() < 1e-12);
}

/// The mean a of one satellite flying `u` per step of `h` orbits, from `start_m`: RK4 in time on
/// a' = k3(a) u with k3 linearized afresh at every altitude (a different computation from the
/// altitude integral the floor uses).
fn fly(req: &PlanRequest, u: &[f64], start_m: f64) -> f64 {
    let atm = ExponentialAtmosphere::vallado();
    let sc = Spacecraft::paper_cubesat();
    let inc = req.orbit.inclination_rad();
    let rate = |h: f64, u: f64| {
        let o = ReferenceOrbit::from_altitude(h, inc).unwrap();
        LinearCoefficients::new(&o, &sc, &atm).unwrap().k3_m_per_s * u
    };
    let dt = req.coefficients.period_s / 4.0;
    let mut h = start_m;
    for &uk in u {
        for _ in 0..4 {
            let k1 = rate(h, uk);
            let k2 = rate(h + 0.5 * dt * k1, uk);
            let k3 = rate(h + 0.5 * dt * k2, uk);
            let k4 = rate(h + dt * k3, uk);
            h += dt * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
        }
    }
    h
}

fn budgets(req: &PlanRequest, floor_m: f64) -> Vec<f64> {
    let atm = ExponentialAtmosphere::vallado();
    let h0 = req.orbit.altitude_m();
    let k3 = scaled_k3(&req.coefficients, &atm, h0);
    let b = drag_budget_orbits(&k3, req.coefficients.period_s, h0, floor_m).unwrap();
    vec![b; req.n_satellites]
}

/// The §V-A pair (440 km, ℓ = 2, ±10 km, 1500 orbits), its plan without a floor, and the mean
/// altitude at which that plan leaves the satellite flying the most drag (its lowest).
fn free_pair() -> (PlanRequest, flight_dynamics::planner::Plan, f64) {
    let req = request(440.0, 51.5, 10.0, 1500, vec![t(0.0, 2)]);
    let free = FormationProblem::new(req.clone())
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    let h0 = req.orbit.altitude_m();
    let atm = ExponentialAtmosphere::vallado();
    let most = free.satellite_drag_orbits.iter().copied().fold(0.0, f64::max);
    let lowest = {
        let k3 = scaled_k3(&req.coefficients, &atm, h0);
        end_altitude_m(&k3, req.coefficients.period_s, h0, most).unwrap()
    };
    (req, free, lowest)
}

#[test]
fn val_a_plan_under_a_binding_floor_ends_on_it_in_an_independent_decay_integration() {
    let (req, free, lowest) = free_pair();
    let settings = PlannerSettings::default();
    let h0 = req.orbit.altitude_m();
    // A floor 2 km above where the free plan leaves its lowest satellite.
    let floor_m = lowest + 2e3;
    let problem = FormationProblem::new(req.clone())
        .unwrap()
        .with_drag_budgets(budgets(&req, floor_m))
        .unwrap();
    let plan = problem.solve(&settings).unwrap();
    assert!(
        plan.solver.starts_with("clarabel (the altitude floor"),
        "{}",
        plan.solver
    );
    assert!(!plan.floor_limited.is_empty());
    // Still the maneuver, at a higher cost (the floor is a constraint the free optimum breaks).
    assert!(plan.maneuver_orbits.is_some());
    assert!(plan.paper_cost > free.paper_cost);
    for (p, row) in plan.u.iter().enumerate() {
        let end = fly(&req, row, h0);
        // On the floor where it binds, above it elsewhere; 5 m: the RK4 steps and the LP's 1e-6
        // relative tolerance on the row (1e-6 of ~20 km of decay is 2 cm).
        assert!(
            end >= floor_m - 5.0,
            "satellite {} ends at {end} below {floor_m}",
            p + 1
        );
        if plan.floor_limited.contains(&(p + 1)) {
            assert!(
                (end - floor_m).abs() < 5.0,
                "satellite {} ends at {end}, floor {floor_m}",
                p + 1
            );
        }
    }
    // Without the floor the same integration goes 2 km lower: the test bites.
    let worst = free
        .u
        .iter()
        .map(|row| fly(&req, row, h0))
        .fold(f64::INFINITY, f64::min);
    assert!(worst < floor_m - 1.9e3, "{worst}");
}

#[test]
fn a_floor_out_of_reach_adds_nothing_and_one_below_the_low_drag_decay_is_refused() {
    let req = request(440.0, 51.5, 10.0, 1500, vec![t(0.0, 2)]);
    // A budget above 1499 orbits at u_max = 1 (the 1499 steps of the horizon) cannot bind.
    let problem = FormationProblem::new(req.clone())
        .unwrap()
        .with_drag_budgets(vec![1499.5; 2])
        .unwrap();
    assert!(problem.drag_budgets().is_empty());
    assert_eq!(
        problem.solve(&PlannerSettings::default()).unwrap().solver,
        "structured"
    );
    // 1 km under the start: even u_min for 1500 orbits decays further.
    let e = FormationProblem::new(req.clone())
        .unwrap()
        .with_drag_budgets(budgets(&req, req.orbit.altitude_m() - 1e3))
        .unwrap_err();
    assert!(matches!(e, PlanError::BelowFloor { satellite: 1, .. }), "{e}");
    assert!(e.to_string().starts_with("altitude_floor_km"), "{e}");
}

#[test]
fn a_floor_the_free_optimum_keeps_leaves_the_plan_to_the_structured_solver_unchanged() {
    // A floor 1 km under where the free plan leaves its lowest satellite: its row can bind (the
    // satellites could fly more drag), but the free optimum keeps it, so it is the optimum with it.
    let (req, free, lowest) = free_pair();
    let settings = PlannerSettings::default();
    let problem = FormationProblem::new(req.clone())
        .unwrap()
        .with_drag_budgets(budgets(&req, lowest - 1e3))
        .unwrap();
    assert!(!problem.drag_budgets().is_empty(), "the rows are there");
    let plan = problem.solve(&settings).unwrap();
    assert_eq!(plan.solver, "structured");
    assert!(plan.floor_limited.is_empty());
    assert!((plan.paper_cost / free.paper_cost - 1.0).abs() < 1e-12);
}
