#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Per-satellite k3 scales (`FormationProblem::with_k3_scales`): satellite p decays at
//! a' = k3 s_p u_p, so a member's Δa is driven by s_p u_p − s_1 u_1. Checked against
//! independent references: clarabel's optimum of the canonical LP (the structured method solves
//! a substituted LP, v_p = s_p u_p), an integration of each satellite's own decay written here,
//! and the closed-form bang–bang minimum time with the two rates of the pair. Tolerances are
//! stated at each assertion.

use flight_dynamics::planner::{
    DaRates, FormationProblem, Objective, Plan, PlanError, PlanOptions, PlanRequest, PlannerSettings,
    RelativeState, Solver, TimeGrid, allocate_with_k3_scales, minimum_time_from_s, minimum_time_with_rates_s,
};
use proptest::prelude::*;

#[path = "../benches/common/mod.rs"]
mod common;

/// A request on the paper's spacecraft (u ∈ [0.2, 1]) and density; targets as (Δθ_f [rev], ℓ).
fn request(alt_km: f64, da_km: f64, horizon: usize, targets: &[(f64, i64)]) -> PlanRequest {
    let targets = targets.iter().map(|&(rev, l)| common::t(rev, l)).collect();
    common::request(alt_km, 51.5, da_km, horizon, targets)
}

fn free_horizon() -> PlanOptions {
    PlanOptions {
        enforce_minimum_horizon: false,
        ..PlanOptions::default()
    }
}

fn clarabel() -> PlannerSettings {
    PlannerSettings {
        solver: Solver::Clarabel,
        ..PlannerSettings::default()
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// A random small instance: 2–4 satellites, k3 scales in [0.7, 1.3], 30–150 orbits, targets with
/// ℓ ∈ {−1, 0, 1}, Δa bounds 2–50 km, w_θ over three decades, uniform or graded grid, members off
/// their initial Δθ = 0, and u caps ≥ 0.6 on some steps (Δa_1 = 0, and s_p u_p = 1.3 · 0.2 for
/// every p is within every cap, so Δa ≡ 0 is feasible: every instance has an optimum).
#[derive(Debug, Clone)]
struct Case {
    alt_km: f64,
    da_km: f64,
    horizon: usize,
    targets: Vec<(f64, i64)>,
    scales: Vec<f64>,
    caps: Option<Vec<Vec<f64>>>,
    graded: bool,
    w_theta: f64,
    dtheta0: Vec<f64>,
}

const GRADED: TimeGrid = TimeGrid::Graded {
    fine_orbits: 10,
    block_steps: 5,
    max_step_orbits: 4,
};

fn case() -> impl Strategy<Value = Case> {
    (
        2usize..=4,
        30usize..=150,
        380.0..560.0f64,
        2.0..50.0f64,
        any::<bool>(),
        any::<bool>(),
        any::<u64>(),
        -1.0..2.0f64,
    )
        .prop_map(|(n, horizon, alt_km, da_km, graded, capped, seed, log_w)| {
            let mut state = seed | 1;
            let mut next = move || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64
            };
            let targets = (1..n)
                .map(|_| (next() - 0.5, (next() * 3.0) as i64 - 1))
                .collect();
            let scales = (0..n).map(|_| 0.7 + 0.6 * next()).collect();
            let steps = if graded {
                GRADED.steps(horizon - 1).len()
            } else {
                horizon - 1
            };
            let caps = capped.then(|| {
                (0..n)
                    .map(|_| {
                        (0..steps)
                            .map(|_| if next() < 0.2 { 0.6 + 0.4 * next() } else { 1.0 })
                            .collect()
                    })
                    .collect()
            });
            let dtheta0 = (1..n).map(|_| 0.5 * (next() - 0.5)).collect();
            Case {
                alt_km,
                da_km,
                horizon,
                targets,
                scales,
                caps,
                graded,
                w_theta: 10f64.powf(log_w),
                dtheta0,
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn val_scaled_random_small_instances_have_clarabels_optimum(c in case()) {
        let mut req = request(c.alt_km, c.da_km, c.horizon, &c.targets);
        req.w_theta = c.w_theta;
        for (x0, th) in req.initial.iter_mut().zip(&c.dtheta0) {
            x0.dtheta_rad = *th;
        }
        let options = PlanOptions {
            time_grid: if c.graded { GRADED } else { TimeGrid::Uniform },
            ..free_horizon()
        };
        let mut problem = FormationProblem::with_options(req, options)
            .unwrap()
            .with_k3_scales(c.scales.clone())
            .unwrap();
        if let Some(caps) = c.caps.clone() {
            problem = problem.with_u_caps(caps).unwrap();
        }
        // The structured method (substituted LP) and clarabel (the canonical LP in u) both
        // succeed, SI residual checks against the scaled dynamics included, and agree to 1e-6
        // relative (both stop at 1e-10 relative gaps).
        let s = problem.solve_structured(&PlannerSettings::default());
        let k = problem.solve(&clarabel());
        prop_assert!(s.is_ok(), "structured: {:?}", s.err());
        prop_assert!(k.is_ok(), "clarabel: {:?}", k.err());
        let (s, k) = (s.unwrap(), k.unwrap());
        prop_assert_eq!(&s.solver, "structured");
        prop_assert!(
            rel(s.objective, k.objective) < 1e-6,
            "structured {} vs clarabel {}", s.objective, k.objective
        );
        // The structured plan's u is the physical drag ratio: inside [u_min, cap] (1e-9, far
        // below the 1e-7 relative bound check), not s_p u.
        for (p, up) in s.u.iter().enumerate() {
            for (k, &v) in up.iter().enumerate() {
                let cap = c.caps.as_ref().map_or(1.0, |caps| caps[p][k]);
                prop_assert!(v >= 0.2 - 1e-9 && v <= cap + 1e-9, "u[{}][{}] = {}", p, k, v);
            }
        }
    }
}

/// Δθ [rad], Δa [m] and ΔΩ [rad] of each member at each node.
type Tracks = (Vec<Vec<f64>>, Vec<Vec<f64>>, Vec<Vec<f64>>);

/// Each member's (Δθ, Δa, ΔΩ) relative to the chief at every node, from an integration of every
/// satellite's own mean elements under its u held over each step: a' = k3 s_p u, θ' = n + k1
/// (a − a_ref), Ω' = Ω̇_ref + k2 (a − a_ref), exactly (a linear in time within a step, θ and Ω
/// its integrals). The reference rates cancel in the differences and are left out.
fn integrate(plan: &Plan, req: &PlanRequest, scales: &[f64]) -> Tracks {
    let c = &req.coefficients;
    let n = req.n_satellites;
    // Absolute (a − a_ref, θ, Ω) of each satellite, the chief at zero.
    let mut state: Vec<(f64, f64, f64)> = (0..n)
        .map(|p| {
            if p == 0 {
                (0.0, 0.0, 0.0)
            } else {
                let x0 = &req.initial[p - 1];
                (x0.da_m, x0.dtheta_rad, x0.draan_rad)
            }
        })
        .collect();
    let mut out = (
        vec![Vec::new(); n - 1],
        vec![Vec::new(); n - 1],
        vec![Vec::new(); n - 1],
    );
    let record = |state: &[(f64, f64, f64)], out: &mut Tracks| {
        for j in 0..n - 1 {
            out.0[j].push(state[j + 1].1 - state[0].1);
            out.1[j].push(state[j + 1].0 - state[0].0);
            out.2[j].push(state[j + 1].2 - state[0].2);
        }
    };
    record(&state, &mut out);
    for k in 0..plan.u[0].len() {
        let h = (plan.node_orbits[k + 1] - plan.node_orbits[k]) * c.period_s;
        for (p, st) in state.iter_mut().enumerate() {
            let rate = c.k3_m_per_s * scales[p] * plan.u[p][k]; // a' [m/s]
            let (a0, th0, om0) = *st;
            // ∫₀ʰ (a0 + rate τ) dτ = a0 h + rate h² / 2.
            let area = a0 * h + 0.5 * rate * h * h;
            *st = (
                a0 + rate * h,
                th0 + c.k1_rad_per_m_s * area,
                om0 + c.k2_rad_per_m_s * area,
            );
        }
        record(&state, &mut out);
    }
    out
}

#[test]
fn val_a_scaled_plan_predicts_what_each_satellites_own_decay_integrates_to() {
    // 3 satellites at 440 km, ±10 km, 400 orbits, targets 0.3 rev and −0.2 rev; the chief's
    // ballistic coefficient 5% low, the members 15% high and 10% low.
    let mut req = request(440.0, 10.0, 400, &[(0.3, 0), (-0.2, 0)]);
    req.initial[0].draan_rad = 1e-4;
    let scales = vec![0.95, 1.15, 0.9];
    let problem = FormationProblem::with_options(req.clone(), free_horizon())
        .unwrap()
        .with_k3_scales(scales.clone())
        .unwrap();
    let initial_draan: Vec<f64> = req.initial.iter().map(|x| x.draan_rad).collect();
    for plan in [
        problem.solve_structured(&PlannerSettings::default()).unwrap(),
        problem.solve(&clarabel()).unwrap(),
    ] {
        let (th, da, om) = integrate(&plan, &req, &scales);
        let draan = plan.predicted_draan_rad(&req.coefficients, &initial_draan);
        // The plan's trajectory keeps its dynamics step by step (accepted to 1e-4 m and 1e-7 rad
        // per step; the solvers' 1e-10 tolerance puts the residuals near 1e-9 m). Summed over
        // 400 steps, and a Δa error drifting Δθ by |k1| T = 1.4e-6 rad per metre and orbit, the
        // integration agrees to 1e-4 m in Δa and 1e-6 rad in Δθ and ΔΩ (ΔΩ's k2 is smaller).
        for j in 0..2 {
            for k in 0..plan.node_orbits.len() {
                assert!(
                    (plan.da_m[j][k] - da[j][k]).abs() < 1e-4,
                    "{} Δa[{j}][{k}]",
                    plan.solver
                );
                assert!(
                    (plan.dtheta_rad[j][k] - th[j][k]).abs() < 1e-6,
                    "{} Δθ[{j}][{k}]: {} vs {}",
                    plan.solver,
                    plan.dtheta_rad[j][k],
                    th[j][k]
                );
                assert!(
                    (draan[j][k] - om[j][k]).abs() < 1e-6,
                    "{} ΔΩ[{j}][{k}]",
                    plan.solver
                );
            }
        }
        // The same u integrated with every scale 1.0 misses by far more: the test tells the
        // scaled dynamics from the reference ones (over 1 km of Δa and 0.1 rad of Δθ somewhere).
        let (th1, da1, _) = integrate(&plan, &req, &[1.0; 3]);
        let miss_a = (0..2)
            .flat_map(|j| (0..da[j].len()).map(move |k| (j, k)))
            .map(|(j, k)| (da1[j][k] - da[j][k]).abs())
            .fold(0.0, f64::max);
        let miss_th = (0..2)
            .flat_map(|j| (0..th[j].len()).map(move |k| (j, k)))
            .map(|(j, k)| (th1[j][k] - th[j][k]).abs())
            .fold(0.0, f64::max);
        assert!(
            miss_a > 1e3 && miss_th > 0.1,
            "unscaled misses by {miss_a} m, {miss_th} rad"
        );
    }
}

/// The continuous bang–bang rest-to-rest time [s] of a pair whose Δa falls at most at `down`
/// and rises at most at `up` [m/s], over a Δθ change `dtheta` > 0 (k1 < 0: the member descends
/// first) with |Δa| unbounded: Δa ramps to −v at `down` and back at `up`, covering
/// |k1| v² (1/down + 1/up) / 2 of Δθ, so T = √(2 D (1/down + 1/up)), D = Δθ / |k1|.
fn bang_bang_s(k1: f64, down: f64, up: f64, dtheta: f64) -> f64 {
    (2.0 * dtheta / k1.abs() * (1.0 / down + 1.0 / up)).sqrt()
}

#[test]
fn val_a_member_of_k3_scale_1_15_descends_at_k3_times_1_15_u_max_minus_u_min() {
    // Member s_p = 1.15, chief s_1 = 1 (u ∈ [0.2, 1]), 440 km, Δa bounds ±100 km (not reached),
    // Δθ* = 0.25 rev. The member high (u_max) and the chief low (u_min), Δa falls at
    // |k3| (1.15 − 0.2) = 0.95 |k3|; the other way round it rises at |k3| (1 − 1.15 · 0.2) =
    // 0.77 |k3| (0.8 |k3| both ways at equal scales).
    let req = request(440.0, 100.0, 2, &[(0.25, 0)]);
    let c = req.coefficients;
    let k3 = c.k3_m_per_s.abs();
    let (down, up) = (k3 * (1.15 * 1.0 - 0.2), k3 * (1.0 - 1.15 * 0.2));
    let rates = DaRates::of(&c, 0.2, 1.0, 1.15, 1.0);
    // Arithmetic of the same products: 1e-15 relative.
    assert!(rel(rates.down_m_per_s, down) < 1e-15 && rel(rates.up_m_per_s, up) < 1e-15);
    let dtheta = 0.25 * std::f64::consts::TAU;
    let t_analytic = bang_bang_s(c.k1_rad_per_m_s, down, up, dtheta);
    let t_equal = bang_bang_s(c.k1_rad_per_m_s, 0.8 * k3, 0.8 * k3, dtheta);
    // The minimum-time function with the pair's rates is the closed form (rounding, 1e-12).
    let x0 = RelativeState::default();
    let t_fn = minimum_time_with_rates_s(c.k1_rad_per_m_s, rates, -100e3, 100e3, &x0, dtheta).unwrap();
    assert!(rel(t_fn, t_analytic) < 1e-12, "{t_fn} vs {t_analytic}");
    // And at equal unit scales the original symmetric one.
    let t_sym = minimum_time_from_s(&c, 0.2, 1.0, -100e3, 100e3, &x0, dtheta).unwrap();
    assert!(rel(t_sym, t_equal) < 1e-12, "{t_sym} vs {t_equal}");
    let t_orbits = t_analytic / c.period_s;
    let t_equal_orbits = t_equal / c.period_s;
    // The scales make the pair 3% faster here: several orbits, so the plan below tells them apart.
    assert!(t_equal_orbits - t_orbits > 5.0, "{t_orbits} vs {t_equal_orbits}");

    // The minimum-time planner on the discrete problem (one-orbit zero-order hold): it arrives
    // no sooner than the continuous minimum (a lower bound) and, with a fractional u in the
    // switching steps, within 2 orbits of it (half the settling tolerance, 5e-7 rad, costs a
    // fraction of an orbit more).
    let horizon = t_equal_orbits.ceil() as usize + 3;
    let mut req = req;
    req.horizon_orbits = horizon;
    let options = PlanOptions {
        objective: Objective::MinTime,
        ..PlanOptions::default()
    };
    let problem =
        FormationProblem::with_options_and_k3_scales(req.clone(), options, vec![1.0, 1.15]).unwrap();
    let plan = problem.solve(&PlannerSettings::default()).unwrap();
    let arrival = plan.minimum_time.as_ref().unwrap().arrival_orbits;
    assert!(
        arrival >= t_orbits - 1e-9 && arrival <= t_orbits + 2.0,
        "arrival {arrival} vs analytic {t_orbits}"
    );
    // The slot allocation's pairwise time is the same closed form (1e-12 relative).
    let alloc = allocate_with_k3_scales(&req, &[1.0, 1.15]).unwrap();
    assert!(rel(alloc.minimum_orbits[0][0], t_orbits) < 1e-12);
    // Where the plan flies the member high and the chief low for a whole orbit, Δa falls by
    // k3 T (1.15 u_max − u_min); the other way round it rises by |k3| T (u_max − 1.15 u_min).
    // (|k3| T = 60 m at 440 km: steps of 57 m and 47 m.) A u within 1e-6 of its bound moves
    // the step by at most 2.3 · 60 m · 1e-6 = 1.4e-4 m, and the plan's Δa keeps its dynamics to
    // 1e-4 m per step (checked): 1e-3 m.
    let t = c.period_s;
    let (mut seen_down, mut seen_up) = (false, false);
    for k in 0..plan.u[0].len() {
        let (u_chief, u_member) = (plan.u[0][k], plan.u[1][k]);
        let step = plan.da_m[0][k + 1] - plan.da_m[0][k];
        if (u_member - 1.0).abs() < 1e-6 && (u_chief - 0.2).abs() < 1e-6 {
            assert!(
                (step + down * t).abs() < 1e-3,
                "step {k}: {step} vs {}",
                -down * t
            );
            seen_down = true;
        }
        if (u_member - 0.2).abs() < 1e-6 && (u_chief - 1.0).abs() < 1e-6 {
            assert!((step - up * t).abs() < 1e-3, "step {k}: {step} vs {}", up * t);
            seen_up = true;
        }
    }
    assert!(seen_down && seen_up, "a minimum-time plan flies bang–bang");
    // The same horizon is refused when the member is slowed instead (s_p = 0.85: down
    // 0.65 |k3|, up 0.83 |k3|, slower than the horizon allows): the check uses the scales.
    let slow = bang_bang_s(c.k1_rad_per_m_s, k3 * (0.85 - 0.2), k3 * (1.0 - 0.17), dtheta) / c.period_s;
    assert!(
        slow.ceil() as usize + 1 > horizon,
        "{slow} orbits vs horizon {horizon}"
    );
    let refused = FormationProblem::new(req)
        .unwrap()
        .with_k3_scales(vec![1.0, 0.85]);
    assert!(
        matches!(
            refused,
            Err(PlanError::HorizonShorterThanMinimum { satellite: 2, .. })
        ),
        "{refused:?}"
    );
}

#[test]
fn val_with_the_delta_a_bound_reached_the_minimum_time_coasts_at_the_bound() {
    // Rest to rest over Δθ* = 2 rev with Δa ≥ −10 km, member s_p = 1.15, chief s_1 = 0.9: the
    // ramps down (at |k3| (1.15 − 0.18)) and up (at |k3| (0.9 − 0.23)) reach −10 km, covering
    // |k1| B² (1/down + 1/up) / 2, and the rest is coasted at B: T = B (1/down + 1/up) + (D −
    // B² (1/down + 1/up) / 2) / B.
    let req = request(440.0, 10.0, 2, &[(0.0, 2)]);
    let c = req.coefficients;
    let k3 = c.k3_m_per_s.abs();
    let (down, up) = (k3 * (1.15 - 0.9 * 0.2), k3 * (0.9 - 1.15 * 0.2));
    let (b, d) = (10e3, 2.0 * std::f64::consts::TAU / c.k1_rad_per_m_s.abs());
    let inv = 1.0 / down + 1.0 / up;
    assert!(bang_bang_s(c.k1_rad_per_m_s, down, up, 2.0 * std::f64::consts::TAU) * down.min(up) > b);
    let t_analytic = b * inv + (d - 0.5 * b * b * inv) / b;
    let t = minimum_time_with_rates_s(
        c.k1_rad_per_m_s,
        DaRates::of(&c, 0.2, 1.0, 1.15, 0.9),
        -10e3,
        10e3,
        &RelativeState::default(),
        2.0 * std::f64::consts::TAU,
    )
    .unwrap();
    // Closed form against the profile search: rounding, 1e-12 relative.
    assert!(rel(t, t_analytic) < 1e-12, "{t} vs {t_analytic}");
}

#[test]
fn val_a_warm_re_plan_after_the_scales_change_reaches_clarabels_optimum() {
    // The receding-horizon loop re-estimates a member's k3: a re-plan warm-started from a plan
    // made with the old scales has the cold optimum (clarabel's, 1e-6 relative).
    let req = request(440.0, 20.0, 300, &[(0.2, 0), (-0.3, 0)]);
    let first = FormationProblem::with_options(req.clone(), free_horizon())
        .unwrap()
        .with_k3_scales(vec![1.0, 1.0, 1.0])
        .unwrap();
    let (_, warm) = first.solve_warm(&PlannerSettings::default(), None).unwrap();
    let warm = warm.expect("a structured solve keeps its point");
    let second = FormationProblem::with_options(req, free_horizon())
        .unwrap()
        .with_k3_scales(vec![0.9, 1.2, 0.8])
        .unwrap();
    let (re, _) = second
        .solve_warm(&PlannerSettings::default(), Some((&warm, 0.0)))
        .unwrap();
    let cold = second.solve(&clarabel()).unwrap();
    assert_eq!(re.solver, "structured");
    assert!(
        rel(re.objective, cold.objective) < 1e-6,
        "{} vs {}",
        re.objective,
        cold.objective
    );
}

#[test]
fn val_the_altitude_floor_holds_physical_drag_with_scales() {
    // A floor budget is on Σ h u (the physical u), whatever the scales: give the member of
    // scale 1.2 a budget below what its free plan flies, and both solvers hold it (1e-9
    // relative, the LP row's tolerance) with the same optimum (clarabel's, 1e-6 relative).
    let req = request(440.0, 10.0, 300, &[(0.3, 0)]);
    let problem = FormationProblem::with_options(req, free_horizon())
        .unwrap()
        .with_k3_scales(vec![1.0, 1.2])
        .unwrap();
    let free = problem.solve(&clarabel()).unwrap();
    let budget = 0.97 * free.satellite_drag_orbits[1];
    // At least u_min over 299 orbits (59.8) is within it: the member's free plan flies more.
    assert!(budget > 0.2 * 299.0, "{budget}");
    let floored = problem.with_drag_budgets(vec![f64::INFINITY, budget]).unwrap();
    let s = floored.solve(&PlannerSettings::default()).unwrap();
    let k = floored.solve(&clarabel()).unwrap();
    for plan in [&s, &k] {
        assert!(
            plan.satellite_drag_orbits[1] <= budget * (1.0 + 1e-9),
            "{}",
            plan.solver
        );
        assert_eq!(plan.floor_limited, vec![2]);
    }
    assert!(rel(s.objective, k.objective) < 1e-6);
}

#[test]
fn regress_unit_scales_leave_the_lp_and_the_plan_as_they_were() {
    // Scales of 1.0 multiply and divide by one: the canonical LP's MPS text, the solver's LP and
    // both solvers' plans are identical to the last bit (timings aside).
    let req = request(440.0, 10.0, 200, &[(0.3, 0), (-0.1, 1)]);
    let plain = FormationProblem::with_options(req.clone(), free_horizon()).unwrap();
    let unit = plain.clone().with_k3_scales(vec![1.0; 3]).unwrap();
    assert_eq!(plain.to_free_mps("x"), unit.to_free_mps("x"));
    assert_eq!(plain, unit);
    for settings in [PlannerSettings::default(), clarabel()] {
        let (a, b) = (plain.solve(&settings).unwrap(), unit.solve(&settings).unwrap());
        assert_eq!((a.u, a.dtheta_rad, a.da_m), (b.u, b.dtheta_rad, b.da_m));
        assert_eq!(a.objective.to_bits(), b.objective.to_bits());
    }
    // The plan's JSON carries no k3_scales at unit scales.
    let plan = plain.solve(&PlannerSettings::default()).unwrap();
    assert!(serde_json::to_value(&plan).unwrap().get("k3_scales").is_none());
}

#[test]
fn regress_the_canonical_lp_carries_each_satellites_k3_in_its_rows() {
    // 2 satellites, 3 nodes: row dda_2_1 reads Δa_2 − k3 T s_2 u_2 + k3 T s_1 u_1 = Δa_1 and
    // dth_2_1 carries ½ k1 k3 T² s_p the same way (the paper's ZOH with each own k3; 1e-15
    // relative, the same product).
    let req = request(440.0, 10.0, 3, &[(0.0, 0)]);
    let c = req.coefficients;
    let problem = FormationProblem::with_options(req, free_horizon())
        .unwrap()
        .with_k3_scales(vec![0.9, 1.15])
        .unwrap();
    let lp = problem.linear_program();
    let lay = problem.layout();
    let t = c.period_s;
    let (k3t, ct) = (c.k3_m_per_s * t, 0.5 * c.k1_rad_per_m_s * c.k3_m_per_s * t * t);
    let row = |name: &str| {
        let i = lp.eq_names.iter().position(|n| n == name).unwrap();
        lp.eq_rows[i].clone()
    };
    let coef = |r: &[(usize, f64)], col: usize| r.iter().find(|(c, _)| *c == col).unwrap().1;
    let (da, th) = (row("dda_2_1"), row("dth_2_1"));
    for (got, want) in [
        (coef(&da, lay.u(1, 0)), -k3t * 1.15),
        (coef(&da, lay.u(0, 0)), k3t * 0.9),
        (coef(&th, lay.u(1, 0)), -ct * 1.15),
        (coef(&th, lay.u(0, 0)), ct * 0.9),
    ] {
        assert!(rel(got, want) < 1e-15, "{got} vs {want}");
    }
}

#[test]
fn bad_scales_are_refused_naming_the_satellite() {
    let req = request(440.0, 10.0, 200, &[(0.3, 0), (-0.1, 0)]);
    let problem = FormationProblem::with_options(req, free_horizon()).unwrap();
    let field_of = |e: PlanError| match e {
        PlanError::Satellite { index, field, .. } => (index, field),
        other => panic!("{other:?}"),
    };
    for (scales, index) in [
        (vec![1.0, 1.0], 2),
        (vec![1.0, f64::NAN, 1.0], 2),
        (vec![1.0, 1.0, 0.0], 3),
        (vec![-1.0, 1.0, 1.0], 1),
        (vec![1.0, f64::INFINITY, 1.0], 2),
        // u_max / u_min = 5: a member 6 times the chief's k3 could only fall behind.
        (vec![0.2, 1.2, 0.2], 2),
    ] {
        let e = problem.clone().with_k3_scales(scales.clone()).unwrap_err();
        assert_eq!(field_of(e.clone()), (index, "k3_scales"), "{scales:?}: {e}");
        assert_eq!(e.kind(), "invalid_input");
    }
}

#[test]
fn val_slot_choice_plans_each_order_with_the_members_own_scales() {
    // Two members deployed together, slots given crossed (the near slot to the far member): both
    // orders are planned, each with the scales (a member keeps its own whatever slot it takes).
    let req = request(440.0, 10.0, 700, &[(0.0, 1), (0.5, 0)]);
    let scales = [1.0, 1.1, 0.9];
    let choice = flight_dynamics::planner::choose_slots_with_k3_scales(
        &req,
        &scales,
        &PlannerSettings::default(),
        |r| FormationProblem::with_options(r, free_horizon()),
    )
    .unwrap();
    let plans = std::iter::once(&choice.given).chain(choice.chosen.as_ref());
    for plan in plans {
        assert_eq!(plan.k3_scales, scales.to_vec());
    }
    // The allocation's times are each member's own (the closed form from rest, 1e-12 relative).
    let c = req.coefficients;
    let k3 = c.k3_m_per_s.abs();
    for (j, &sp) in scales[1..].iter().enumerate() {
        for (s, t) in req.targets.iter().enumerate() {
            let dtheta = t.unwrapped_rad();
            // Δθ > 0 descends first (down, then up); the bounds ±10 km are reached only if
            // the peak exceeds them, where the coast adds (D − B² inv / 2) / B.
            let (down, up) = (k3 * (sp - 0.2), k3 * (1.0 - sp * 0.2));
            let inv = 1.0 / down + 1.0 / up;
            let d = dtheta.abs() / c.k1_rad_per_m_s.abs();
            let peak = (2.0 * d / inv).sqrt();
            let want = if peak <= 10e3 {
                (2.0 * d * inv).sqrt()
            } else {
                10e3 * inv + (d - 0.5 * 10e3 * 10e3 * inv) / 10e3
            } / c.period_s;
            let got = choice.allocation.minimum_orbits[j][s];
            assert!(rel(got, want) < 1e-12, "member {j} slot {s}: {got} vs {want}");
        }
    }
}
