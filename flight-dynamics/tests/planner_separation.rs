#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Closest approaches (`Plan::separations`) against direct geometry: two circular orbits of equal
//! inclination placed in 3-D, their distance minimized over the argument of latitude; and against
//! the LP's own bound on Δa, which caps the radial separation at every crossing.

use flight_dynamics::LinearCoefficients;
use flight_dynamics::planner::{
    FormationProblem, Plan, PlanRequest, PlannerSettings, RelativeState, ThetaBound, separations,
};

#[path = "../benches/common/mod.rs"]
mod common;
use common::{request, t};

/// Position [m] on a circular orbit of radius r, node Ω, inclination i, argument of latitude u.
fn position(r: f64, raan: f64, inc: f64, u: f64) -> [f64; 3] {
    let (so, co) = raan.sin_cos();
    let (su, cu) = u.sin_cos();
    let (si, ci) = inc.sin_cos();
    [
        r * (co * cu - so * su * ci),
        r * (so * cu + co * su * ci),
        r * su * si,
    ]
}

/// The least distance between a satellite at (r, Ω = 0, u) and one at (r + Δa, ΔΩ, u + Δθ) as the
/// pair goes round (u over a revolution, 20,000 samples).
fn least_distance(r: f64, inc: f64, da: f64, dtheta: f64, draan: f64) -> f64 {
    (0..20_000)
        .map(|k| {
            let u = std::f64::consts::TAU * f64::from(k) / 20_000.0;
            let p = position(r, 0.0, inc, u);
            let q = position(r + da, draan, inc, u + dtheta);
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        })
        .fold(f64::INFINITY, f64::min)
}

/// The canonical plan of `req` with its coefficients, reference a [m] and inclination [rad].
fn canonical(req: PlanRequest) -> (LinearCoefficients, f64, f64, Plan) {
    let (c, r0, inc) = (
        req.coefficients,
        req.orbit.semi_major_axis_m(),
        req.orbit.inclination_rad(),
    );
    let plan = FormationProblem::new(req)
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    (c, r0, inc, plan)
}

#[test]
fn val_a_closest_approach_is_the_least_3d_distance_of_the_two_orbits_over_a_revolution() {
    // The paper's §V-A pair laps the chief twice (ℓ = 2): its crossings.
    let req = request(440.0, 51.5, 10.0, 1500, vec![t(0.0, 2)]);
    let (c, r0, inc, plan) = canonical(req);
    let s = plan.separations[0];
    assert_eq!((s.a, s.b), (1, 2));
    assert!(s.crossing, "{s:?}");
    // The pair's state at the crossing, from the plan's nodes either side (the step's exact
    // zero-order hold, as the LP flies it).
    let k = s.at_orbits.floor() as usize;
    let tau = (s.at_orbits - k as f64) * plan.period_s;
    let (da0, du) = (plan.da_m[0][k], plan.u[1][k] - plan.u[0][k]);
    let (k1, k2, k3) = (c.k1_rad_per_m_s, c.k2_rad_per_m_s, c.k3_m_per_s);
    let draan = plan.predicted_draan_rad(&c, &[0.0]);
    let da = da0 + k3 * du * tau;
    let dtheta = plan.dtheta_rad[0][k] + k1 * da0 * tau + 0.5 * k1 * k3 * du * tau * tau;
    let draan = draan[0][k] + k2 * da0 * tau + 0.5 * k2 * k3 * du * tau * tau;
    assert!((da - s.da_m).abs() < 1e-6, "{da} vs {}", s.da_m);
    let direct = least_distance(r0, inc, da, dtheta, draan);
    // The reported separation is a bound below the direct distance whatever u is, and at a
    // crossing it is the direct one: within 0.5% (the samples' spacing along the track and the
    // curvature over the along-track offset of the cross-track zero).
    assert!(
        s.min_separation_m <= direct * 1.000_001,
        "{} > {direct}",
        s.min_separation_m
    );
    assert!(
        (s.min_separation_m / direct - 1.0).abs() < 5e-3,
        "{} vs {direct}",
        s.min_separation_m
    );
}

#[test]
fn val_a_pair_held_within_2_km_of_da_crosses_with_at_most_2_km_and_is_flagged_under_3_km() {
    // ℓ = 1 to the opposite side (Δθ* = 1.5 rev): the member crosses the chief's place once,
    // mid-maneuver, with |Δa| ≤ 2 km (the LP's bound), so the radial separation there is at most
    // 2 km and a 3 km minimum flags it. (The canonical LP keeps nobody apart: judged afterwards.)
    let req = request(440.0, 51.5, 2.0, 6000, vec![t(0.5, 1)]);
    let (c, r0, inc, plan) = canonical(req);
    let s = separations(&plan, &c, r0, inc, &[RelativeState::default()], 3000.0)[0];
    assert!(s.crossing, "{s:?}");
    assert!(s.da_m.abs() <= 2000.0 + 1e-3, "{s:?}");
    assert!((s.min_separation_m - s.da_m.abs()).abs() < 1e-6, "{s:?}");
    assert!(s.below_minimum && s.starts_together, "{s:?}");
    // Judged against 1 km the crossing is clear: the single pair's optimum is bang-bang (paper
    // §IV), drifting at the Δa bound through the crossing.
    let s = separations(&plan, &c, r0, inc, &[RelativeState::default()], 1000.0)[0];
    assert!(!s.below_minimum, "{s:?}");
}

/// The position [m] at time t [s] of an orbit of semi-major axis a, eccentricity e, perigee
/// ω = 0, node 0, inclination i, at perigee at t = 0 (two-body, Kepler's equation by Newton).
fn kepler_position(a: f64, e: f64, inc: f64, t: f64) -> [f64; 3] {
    let n = (flight_dynamics::constants::MU_EARTH_M3_S2 / a.powi(3)).sqrt();
    let m = n * t;
    let mut ea = m;
    for _ in 0..30 {
        ea -= (ea - e * ea.sin() - m) / (1.0 - e * ea.cos());
    }
    let nu = 2.0 * ((1.0 + e).sqrt() * (0.5 * ea).sin()).atan2((1.0 - e).sqrt() * (0.5 * ea).cos());
    position(a * (1.0 - e * ea.cos()), 0.0, inc, nu)
}

#[test]
fn val_a_crossing_is_lowered_by_the_pairs_eccentricity_difference_as_two_body_orbits_pass() {
    // As above, with the member's mean eccentricity vector 500 m / a off the chief's (drag and J2
    // turn them apart over a maneuver): about the mean separation the member moves ±ε = 500 m
    // radially over an orbit, so a crossing at Δa is as close as |Δa| − ε where its perigee falls.
    let req = request(440.0, 51.5, 2.0, 6000, vec![t(0.5, 1)]);
    let (c, r0, inc, plan) = canonical(req);
    let eps = 500.0;
    let initial = [RelativeState {
        de_m: [eps, 0.0],
        ..RelativeState::default()
    }];
    let s = separations(&plan, &c, r0, inc, &initial, 1000.0)[0];
    assert!(s.crossing, "{s:?}");
    assert!((s.eccentricity_m - eps).abs() < 1e-9, "{s:?}");
    assert!((s.min_separation_m - (s.da_m.abs() - eps)).abs() < 1e-6, "{s:?}");
    // Independent: a circular chief (radius r0) and a member of a = r0 + Δa, e = ε / r0, both on
    // one plane and at one mean argument of latitude when the member is at perigee, their 3-D
    // distance minimized over a tenth of an orbit about it (two-body positions, 1 ms samples
    // refined by golden section). Second-order terms (e Δa, e² a) are below a metre.
    let da = s.da_m.abs();
    let n0 = (flight_dynamics::constants::MU_EARTH_M3_S2 / r0.powi(3)).sqrt();
    let dist = |t: f64| {
        let p = position(r0, 0.0, inc, n0 * t);
        let q = kepler_position(r0 + da, eps / r0, inc, t);
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
    };
    let span = 0.1 * std::f64::consts::TAU / n0;
    let mut t_best = -span / 2.0;
    let mut tt = t_best;
    while tt < span / 2.0 {
        if dist(tt) < dist(t_best) {
            t_best = tt;
        }
        tt += 1e-3 * span;
    }
    let (mut lo, mut hi) = (t_best - 1e-3 * span, t_best + 1e-3 * span);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    while hi - lo > 1e-6 {
        let (x, y) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if dist(x) < dist(y) {
            hi = y;
        } else {
            lo = x;
        }
    }
    let reference = dist(0.5 * (lo + hi));
    assert!(
        (reference - s.min_separation_m).abs() < 1.0,
        "two-body least distance {reference} m against the plan's {} m",
        s.min_separation_m
    );
}

#[test]
fn each_pairs_eccentricity_is_the_difference_of_its_members_vectors() {
    // Against the chief 300 m each; among the members 300√2, 600 and 300√2 (plane geometry).
    let mut req = scenario_1();
    req.initial[0].de_m = [300.0, 0.0];
    req.initial[1].de_m = [0.0, 300.0];
    req.initial[2].de_m = [-300.0, 0.0];
    let (c, r0, inc, plan) = canonical(req.clone());
    let expected = |a: usize, b: usize| match (a, b) {
        (1, _) => 300.0,
        (2, 4) => 600.0,
        _ => 300.0 * 2f64.sqrt(),
    };
    let all = separations(&plan, &c, r0, inc, &req.initial, 1000.0);
    assert_eq!(all.len(), 6);
    for s in &all {
        assert!((s.eccentricity_m - expected(s.a, s.b)).abs() < 1e-9, "{s:?}");
    }
}

#[test]
fn val_a_crossing_kept_apart_is_passed_at_the_minimum_plus_the_pairs_eccentricity_or_refused() {
    // The 2 km pair above must cross the chief's place. With ε = 500 m a crossing is 1 km apart
    // at the worst phase only at |Δa| ≥ 1.5 km, within the 2 km bound: kept apart, it passes
    // there (its optimum drifts through at the bound, so no gate is needed). With ε = 1200 m it
    // would need 2.2 km, more than the bound gives: refused, naming the Δa bounds (with ε = 0 the
    // same pair is kept apart at 1 km: `val_a_crossing_the_targets_require…` needs 3 km).
    let with = |eps: f64| {
        let mut req = request(440.0, 51.5, 2.0, 6000, vec![t(0.5, 1)]);
        req.initial[0].de_m = [0.0, eps];
        FormationProblem::new(req).unwrap().solve(&kept_apart_settings())
    };
    let plan = with(500.0).unwrap();
    let s = plan.separations[0];
    assert!(s.crossing && s.da_m.abs() >= 1500.0 - 1e-3, "{s:?}");
    assert!(!s.below_minimum, "{s:?}");
    let err = with(1200.0).unwrap_err();
    assert_eq!(err.kind(), "too_close");
    let text = err.to_string();
    assert!(
        text.contains("satellites 1 and 2") && text.contains("da_min_km"),
        "{text}"
    );
}

fn scenario_1() -> PlanRequest {
    request(440.0, 51.5, 100.0, 1400, vec![t(0.0, 1), t(0.0, 2), t(0.0, 3)])
}

#[test]
fn val_scenario_1_is_kept_a_kilometre_apart_at_no_less_than_the_canonical_cost() {
    let canonical = FormationProblem::new(scenario_1())
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    let settings = PlannerSettings {
        min_separation_m: 1000.0,
        keep_apart: true,
        ..PlannerSettings::default()
    };
    let plan = FormationProblem::new(scenario_1())
        .unwrap()
        .solve(&settings)
        .unwrap();
    // Every pair, once apart, stays at least the minimum apart (1 mm: the flag's tolerance).
    for s in &plan.separations {
        assert!(s.min_separation_m >= 1000.0 - 1e-3, "{s:?}");
        assert!(!s.below_minimum);
    }
    // Every pair the canonical optimum brings closer than 1 km (its report, judged at 1 km) is
    // among those held back.
    let (c, r0, inc) = {
        let r = scenario_1();
        (
            r.coefficients,
            r.orbit.semi_major_axis_m(),
            r.orbit.inclination_rad(),
        )
    };
    let flagged: Vec<(usize, usize)> =
        separations(&canonical, &c, r0, inc, &[RelativeState::default(); 3], 1000.0)
            .iter()
            .filter(|s| s.below_minimum)
            .map(|s| (s.a, s.b))
            .collect();
    assert!(!flagged.is_empty());
    for pair in &flagged {
        assert!(
            plan.kept_apart.contains(pair),
            "{pair:?} not in {:?}",
            plan.kept_apart
        );
    }
    // More constraints cannot lower an LP's optimum (1e-9: the solvers' gaps); the members still
    // reach their targets.
    assert!(plan.paper_cost >= canonical.paper_cost * (1.0 - 1e-9));
    assert!(plan.maneuver_orbits.is_some());
    for p in &plan.pairs {
        assert!((p.final_dtheta_rad - p.target_dtheta_rad).abs() < 1e-6);
    }
}

#[test]
fn val_a_crossing_the_targets_require_under_the_minimum_is_refused_naming_the_pair_and_orbit() {
    // As above: |Δa| ≤ 2 km at the crossing the target needs, against a 3 km minimum.
    let settings = PlannerSettings {
        min_separation_m: 3000.0,
        keep_apart: true,
        ..PlannerSettings::default()
    };
    let err = FormationProblem::new(request(440.0, 51.5, 2.0, 6000, vec![t(0.5, 1)]))
        .unwrap()
        .solve(&settings)
        .unwrap_err();
    assert_eq!(err.kind(), "too_close");
    let text = err.to_string();
    assert!(
        text.contains("satellites 1 and 2") && text.contains("at orbit"),
        "{text}"
    );
    assert!(text.contains("da_min_km"), "{text}");
}

#[test]
fn two_members_given_the_same_slot_are_refused() {
    let settings = PlannerSettings {
        min_separation_m: 1000.0,
        keep_apart: true,
        ..PlannerSettings::default()
    };
    let err = FormationProblem::new(request(440.0, 51.5, 10.0, 1500, vec![t(0.0, 2), t(0.0, 2)]))
        .unwrap()
        .solve(&settings)
        .unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("satellites 2 and 3") && text.contains("same place"),
        "{text}"
    );
}

#[test]
fn two_members_a_short_horizon_keeps_together_are_refused_as_never_separating() {
    // Seven members on the ISS orbit with ±20 km of Δa and 720 orbits, just over the slowest
    // member's analytic minimum (686 orbits): the L1 optimum cannot bring members 3 (90° + 2π)
    // and 8 (−45° + 2π) to their slots and flies them together from deployment to the end, so
    // no approach exists to bound. Found with `dragfleet plan` on this scenario.
    let settings = PlannerSettings {
        min_separation_m: 1000.0,
        keep_apart: true,
        ..PlannerSettings::default()
    };
    let targets = vec![
        t(45.0 / 360.0, 0),
        t(90.0 / 360.0, 1),
        t(135.0 / 360.0, -1),
        t(0.5, 0),
        t(-135.0 / 360.0, 1),
        t(-90.0 / 360.0, 0),
        t(-45.0 / 360.0, 1),
    ];
    let err = FormationProblem::new(request(440.0, 51.5, 20.0, 720, targets))
        .unwrap()
        .solve(&settings)
        .unwrap_err();
    assert_eq!(err.kind(), "too_close");
    let text = err.to_string();
    assert!(text.contains("never get farther apart"), "{text}");
}

fn kept_apart_settings() -> PlannerSettings {
    PlannerSettings {
        min_separation_m: 1000.0,
        keep_apart: true,
        ..PlannerSettings::default()
    }
}

/// The plan's state at node `k` as the start of a re-plan over the rest of its horizon.
fn from_node(req: &PlanRequest, plan: &Plan, k: usize) -> PlanRequest {
    let draan = plan.predicted_draan_rad(&req.coefficients, &vec![0.0; req.n_satellites - 1]);
    PlanRequest {
        horizon_orbits: req.horizon_orbits - k,
        initial: (0..req.n_satellites - 1)
            .map(|j| RelativeState {
                dtheta_rad: plan.dtheta_rad[j][k],
                da_m: plan.da_m[j][k],
                draan_rad: draan[j][k],
                de_m: [0.0, 0.0],
            })
            .collect(),
        ..req.clone()
    }
}

/// The paper's cost of a plan's nodes from `k` on: drag over its steps from k, and the tracking
/// term over its nodes from k (the first of them unweighted by a step, as the LP counts node 1).
fn tail_cost(req: &PlanRequest, plan: &Plan, k: usize) -> f64 {
    let drag: f64 = plan.u.iter().map(|row| row[k..].iter().sum::<f64>()).sum();
    let tracking: f64 = req
        .targets
        .iter()
        .zip(&plan.dtheta_rad)
        .map(|(t, th)| th[k..].iter().map(|v| (v - t.unwrapped_rad()).abs()).sum::<f64>())
        .sum();
    drag + req.w_theta * tracking
}

#[test]
fn val_a_replan_that_carries_the_plans_bounds_flies_the_rest_of_that_plan() {
    // Scenario 1 kept a kilometre apart, re-planned from its own state at orbit 300 with the
    // bounds it was made with. By the principle of optimality the rest of an optimal plan is
    // optimal from there under the same constraints: the re-plan's cost is the original's cost
    // from orbit 300 on (1e-6 relative: the solvers' gaps), and every bound holds it again.
    let settings = kept_apart_settings();
    let req = scenario_1();
    let plan = FormationProblem::new(req.clone())
        .unwrap()
        .solve(&settings)
        .unwrap();
    assert!(!plan.separation_bounds.is_empty());
    let k = 300;
    let rest = from_node(&req, &plan, k);
    let (problem, broken) = FormationProblem::new(rest.clone())
        .unwrap()
        .with_separation_bounds(&plan.separation_bounds)
        .unwrap();
    assert!(broken.is_empty(), "{broken:?}");
    let again = problem.solve(&settings).unwrap();
    let expected = tail_cost(&req, &plan, k);
    assert!(
        (again.paper_cost / expected - 1.0).abs() < 1e-6,
        "{} vs {expected}",
        again.paper_cost
    );
    assert_eq!(again.separation_bounds, plan.separation_bounds);
    for s in &again.separations {
        assert!(!s.below_minimum, "{s:?}");
    }
}

#[test]
fn a_carried_bound_the_start_is_past_is_dropped_and_one_naming_no_pair_is_refused() {
    let req = scenario_1();
    let problem = FormationProblem::new(req).unwrap();
    // The members all start at Δθ = 0: a bound holding sat-3 at least 1 mrad ahead of sat-2 is
    // broken at the start (and the targets, 2π apart, keep it: only the start breaks it).
    let past = ThetaBound {
        a: 2,
        b: 3,
        lower_rad: 1e-3,
        upper_rad: f64::INFINITY,
        from_node: 1,
    };
    let (kept, broken) = problem.with_separation_bounds(&[past]).unwrap();
    assert_eq!(broken, vec![past]);
    assert_eq!(kept, problem);
    let none = ThetaBound {
        a: 3,
        b: 5,
        lower_rad: 0.0,
        upper_rad: 1.0,
        from_node: 1,
    };
    let err = problem.with_separation_bounds(&[none]).unwrap_err();
    assert_eq!(err.kind(), "invalid_input");
    assert!(err.to_string().contains("separation_bounds[0]"), "{err}");
}

#[test]
fn carried_bounds_that_leave_no_plan_from_the_new_start_are_dropped_for_a_fresh_plan() {
    // One member 20 km above the chief: Δθ falls at once (k1 < 0), so a bound holding Δθ at
    // least its start (1 µrad below) leaves no plan, while its target (ℓ = 1, ahead) keeps it.
    let mut req = request(440.0, 51.5, 100.0, 1500, vec![t(0.0, 1)]);
    req.initial[0].da_m = 20_000.0;
    let wall = ThetaBound {
        a: 1,
        b: 2,
        lower_rad: -1e-6,
        upper_rad: f64::INFINITY,
        from_node: 1,
    };
    let (problem, broken) = FormationProblem::new(req.clone())
        .unwrap()
        .with_separation_bounds(&[wall])
        .unwrap();
    assert!(broken.is_empty());
    let plan = problem.solve(&kept_apart_settings()).unwrap();
    assert!(
        !plan.separation_bounds.contains(&wall),
        "{:?}",
        plan.separation_bounds
    );
    let fresh = FormationProblem::new(req)
        .unwrap()
        .solve(&kept_apart_settings())
        .unwrap();
    assert!((plan.paper_cost / fresh.paper_cost - 1.0).abs() < 1e-9);
}
