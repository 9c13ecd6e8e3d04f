//! Solving the canonical LP, with the structured interior-point method (`ipm`) or clarabel, in
//! scaled units, and checking the answer in SI.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::Vector3;
use serde::Serialize;
use std::time::Instant;

use super::{FormationProblem, MinimumTime, Objective, PlanError, PlannerSettings, Solver, ThetaCost, ipm};

/// Orbits M of the scaling unit (see `solve`).
const SCALE_ORBITS: f64 = 30.0;

/// Largest residuals of a solution, evaluated in SI against the canonical dynamics and bounds.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Residuals {
    /// max |Δθ_{k+1} − (Δθ_k + k1 T Δa_k + ½ k1 k3 T² Δu_k)| [rad], Δu_k = s_p u_p − s_1 u_1
    /// (each satellite's k3 scale).
    pub max_dynamics_residual_rad: f64,
    /// max |Δa_{k+1} − (Δa_k + k3 T Δu_k)| [m].
    pub max_dynamics_residual_m: f64,
    /// Largest bound violation (u, Δa and Δa_N = 0), relative to the bound's range.
    pub max_bound_violation: f64,
}

/// The outcome for one member (satellite 2..n) relative to the chief.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PairResult {
    /// 1-based satellite number.
    pub satellite: usize,
    /// Unwrapped target Δθ* = Δθ_f + 2πℓ [rad].
    pub target_dtheta_rad: f64,
    /// Δθ at node N, unwrapped [rad].
    pub final_dtheta_rad: f64,
    /// ΔΩ at node N, ΔΩ_1 + k4 (Δθ_N − Δθ_1) [rad].
    pub final_draan_rad: f64,
    /// Δa at node N [m].
    pub final_da_m: f64,
    /// max_k |Δa_k| [m].
    pub max_abs_da_m: f64,
    /// Central angle between chief and member when the chief crosses its ascending node, times the
    /// reference semi-major axis [m].
    pub spherical_distance_m: f64,
    /// First node (as orbits elapsed since node 1) from which |Δθ − Δθ*| stays below the settling
    /// tolerance to the end; `None` if it never settles.
    pub settled_orbit: Option<usize>,
}

/// A solved plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Plan {
    /// The solver's final status, in snake case ("solved", "almost_solved").
    pub status: String,
    /// Which solver made the plan: "structured", "clarabel", or "clarabel (fallback: …)" when the
    /// structured solver did not converge and clarabel solved the problem instead.
    pub solver: String,
    /// What the plan minimized (`Plan::objective_kind`): the paper's cost, or for a
    /// minimum-time plan the drag Σ h u at the minimum arrival.
    pub objective_kind: Objective,
    /// The value of what was minimized: for the paper's objective its cost (= `paper_cost`),
    /// for a minimum-time plan its drag (= `drag_orbits`).
    pub objective: f64,
    /// The paper's L1 cost of this plan, w_θ Σ_k h |Δθ_k − Δθ*| + Σ h u, the constant node-1
    /// term included, whatever the plan minimized.
    pub paper_cost: f64,
    /// Its drag term Σ_p Σ_k h_k u_{p,k} [orbits × drag ratio].
    pub drag_orbits: f64,
    /// For a minimum-time plan, the search and the paper's plan it is measured against.
    pub minimum_time: Option<MinimumTime>,
    /// Every pair's closest predicted approach (`separation`), counted once the pair is farther
    /// apart than `PlannerSettings::min_separation_m`.
    pub separations: Vec<super::PairSeparation>,
    /// Pairs the planner kept from passing a place along the track they had no need to pass, or
    /// held fast through one they need to pass (`keep_apart`), as (a, b), 1-based; empty when
    /// none came too close.
    pub kept_apart: Vec<(usize, usize)>,
    /// The bounds on pairs' relative Δθ the plan was made with, those carried into it
    /// (`FormationProblem::with_separation_bounds`) and those `keep_apart` added: what the next
    /// re-plan of the formation starts from.
    pub separation_bounds: Vec<super::ThetaBound>,
    /// Crossings the targets need, held fast (`keep_apart`): passed within a window of nodes at
    /// least the minimum separation of Δa apart.
    pub crossing_gates: Vec<super::CrossingGate>,
    /// Each satellite's total drag Σ_k h_k u_{p,k} [orbits at u = 1], chief first: where its
    /// mean altitude ends follows from it alone ([`super::floor`]).
    pub satellite_drag_orbits: Vec<f64>,
    /// Satellites (1-based) whose altitude floor limits the plan (their drag budget is spent).
    pub floor_limited: Vec<usize>,
    /// Interior-point iterations.
    pub iterations: u32,
    /// Solver time [s] (the solver's own measure, setup and factorizations included).
    pub solve_time_s: f64,
    /// Wall time to build, scale, solve and check [s].
    pub wall_time_s: f64,
    /// Nodes N.
    pub horizon_orbits: usize,
    /// The reference period [s] (one step of the uniform grid).
    pub period_s: f64,
    /// Elapsed time of each node [orbits of the reference period].
    pub node_orbits: Vec<f64>,
    /// u[p][k], p = 0 the chief, k = 0..N−2: the physical drag ratio, in [u_min, u_max].
    pub u: Vec<Vec<f64>>,
    /// Each satellite's k3 scale s_p the plan was made with, chief first
    /// (`FormationProblem::with_k3_scales`): member p's Δa is driven by s_p u_p − s_1 u_1. Left
    /// out of the JSON when all are 1.0 (the reference spacecraft).
    #[serde(skip_serializing_if = "all_unit")]
    pub k3_scales: Vec<f64>,
    /// Δθ[j][k] of satellite j + 2 at nodes k = 0..N−1 [rad].
    pub dtheta_rad: Vec<Vec<f64>>,
    /// Δa[j][k] [m].
    pub da_m: Vec<Vec<f64>>,
    /// Per member.
    pub pairs: Vec<PairResult>,
    /// Residual checks in SI.
    pub residuals: Residuals,
    /// Latest settled orbit over all pairs (`None` if some pair never settles).
    pub maneuver_orbits: Option<usize>,
}

/// Whether every k3 scale is 1.0.
#[allow(clippy::float_cmp)]
fn all_unit(scales: &[f64]) -> bool {
    scales.iter().all(|&s| s == 1.0)
}

fn status_name(s: SolverStatus) -> String {
    let dbg = format!("{s:?}");
    let mut out = String::new();
    for (i, ch) in dbg.chars().enumerate() {
        if ch.is_uppercase() && i > 0 {
            out.push('_');
        }
        out.push(ch.to_ascii_lowercase());
    }
    out
}

/// Unit vector of a circular orbit's position at argument of latitude θ, node Ω, inclination i.
fn position_unit(raan: f64, theta: f64, inc: f64) -> Vector3<f64> {
    let (so, co) = raan.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (si, ci) = inc.sin_cos();
    Vector3::new(co * ct - so * st * ci, so * ct + co * st * ci, st * si)
}

/// Central angle [rad] between the chief at its ascending node (Ω = 0, θ = 0) and a member at
/// (ΔΩ, Δθ) on a circular orbit of the same inclination.
#[must_use]
pub fn central_angle_rad(draan_rad: f64, dtheta_rad: f64, inclination_rad: f64) -> f64 {
    let a = position_unit(0.0, 0.0, inclination_rad);
    let b = position_unit(draan_rad, dtheta_rad, inclination_rad);
    let cross = a.cross(&b);
    // hypot, not norm(): keeps, to the last bit, the angles (and distances) reported before nalgebra.
    (cross.x.hypot(cross.y).hypot(cross.z)).atan2(a.dot(&b))
}

/// The scaling units (s_a [m], s_θ [rad]) of the canonical LP.
///
/// In SI the coefficients span ~1e-6..1e5 and clarabel stalls ("almost solved") or stops with
/// dynamics broken by ~1e-6 rad. Measure Δa in units of the Δa a full differential drag builds up
/// over M orbits, s_a = |k3| T M, and Δθ in units of the Δθ that Δa drifts in M orbits,
/// s_θ = |k1| T s_a M. The dynamics rows then read
///   Δa'_{k+1} = Δa'_k ± Δu / M,   Δθ'_{k+1} = Δθ'_k ± Δa'_k / M ± Δu / (2M²),
/// with every coefficient within [1/(2M²), 1]. M = 30 balances coefficient spread against the
/// size of the scaled variables (tuned on the paper's scenarios and 20–100 satellites).
fn scale_units(problem: &FormationProblem) -> (f64, f64) {
    let m = SCALE_ORBITS;
    let c0 = &problem.request().coefficients;
    let s_a = (c0.k3_m_per_s * c0.period_s).abs() * m;
    let s_th = (c0.k1_rad_per_m_s * c0.period_s).abs() * s_a * m;
    (s_a, s_th)
}

/// Where a structured solve stood when it was still well inside its bounds, to start the next
/// re-plan of the same formation from (`FormationProblem::solve_warm`).
#[derive(Debug, Clone)]
pub struct WarmStart {
    iterate: ipm::Iterate,
    /// Node times of the plan it belongs to [orbits from that plan's start].
    node_orbits: Vec<f64>,
    /// The k3 scales of its problem: its u variables are v_p = s_p u_p.
    k3_scales: Vec<f64>,
}

/// Node times [orbits from the start] of `problem`'s grid.
pub(super) fn node_orbits(problem: &FormationProblem) -> Vec<f64> {
    std::iter::once(0.0)
        .chain(problem.steps_orbits().iter().scan(0.0, |acc, h| {
            *acc += h;
            Some(*acc)
        }))
        .collect()
}

/// Solve with the solver `settings` names; a structured solve that does not converge falls back
/// to clarabel.
pub(super) fn solve(problem: &FormationProblem, settings: &PlannerSettings) -> Result<Plan, PlanError> {
    solve_keeping(problem, settings, None, false).map(|(plan, _)| plan)
}

/// `solve`, the structured method starting from `warm` (a previous solve's point and the orbits
/// elapsed since that plan's start) when given; a warm start that fails is retried cold before
/// clarabel. Returns the point to warm-start the next re-plan from (structured solves only).
pub(super) fn solve_warm(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    warm: Option<(&WarmStart, f64)>,
) -> Result<(Plan, Option<WarmStart>), PlanError> {
    solve_keeping(problem, settings, warm, true)
}

/// `solve_warm`; the point for the next re-plan is kept only when `keep` (it costs four copies of
/// the LP's vectors, 19 MB on 100 satellites × 1500 orbits).
fn solve_keeping(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    warm: Option<(&WarmStart, f64)>,
    keep: bool,
) -> Result<(Plan, Option<WarmStart>), PlanError> {
    let cold = |r: Result<Plan, PlanError>| r.map(|p| (p, None));
    match settings.solver {
        Solver::Clarabel => cold(solve_clarabel(problem, settings, "clarabel".into())),
        Solver::Structured if problem.bounds_couple_members() => cold(solve_clarabel(
            problem,
            settings,
            "clarabel (separation bounds couple members)".into(),
        )),
        // The floor's rows are dense, which the structured method does not take. Most plans never
        // come near a floor, and an optimum of the LP without them that keeps every budget is an
        // optimum with them: solve without, and only if a budget is broken solve with clarabel.
        Solver::Structured if !problem.drag_budgets().is_empty() => {
            let relaxed = problem.without_drag_budgets();
            match solve_keeping(&relaxed, settings, warm, keep) {
                Ok((mut plan, kept)) if problem.keeps_drag_budgets(&plan.u) => {
                    plan.floor_limited = problem.spent_drag_budgets(&plan.u);
                    Ok((plan, kept))
                }
                Err(e @ PlanError::SolverFailed { .. }) if e.status() == Some("max_time") => Err(e),
                _ => cold(solve_clarabel(
                    problem,
                    settings,
                    "clarabel (the altitude floor bounds a satellite's total drag)".into(),
                )),
            }
        }
        Solver::Structured => {
            match solve_structured_from(problem, settings, warm, keep).or_else(|e| match e {
                // Out of time: a cold start would be too.
                PlanError::SolverFailed { .. } if e.status() == Some("max_time") => Err(e),
                _ if warm.is_some() => solve_structured_from(problem, settings, None, keep),
                _ => Err(e),
            }) {
                Ok(solved) => Ok(solved),
                // Out of time: clarabel would be too.
                Err(e @ PlanError::SolverFailed { .. }) if e.status() == Some("max_time") => Err(e),
                Err(e) => {
                    let why = match &e {
                        PlanError::SolverFailed { status, .. } => status.clone(),
                        PlanError::ResidualTooLarge { what, .. } => format!("{what} too large"),
                        other => other.kind().to_owned(),
                    };
                    cold(solve_clarabel(
                        problem,
                        settings,
                        format!("clarabel (fallback: structured {why})"),
                    ))
                }
            }
        }
    }
}

/// Solve with the structured interior-point method only (no fallback).
pub(super) fn solve_structured(
    problem: &FormationProblem,
    settings: &PlannerSettings,
) -> Result<Plan, PlanError> {
    solve_structured_from(problem, settings, None, false).map(|(plan, _)| plan)
}

/// `solve_structured` from a warm start when given.
fn solve_structured_from(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    warm: Option<(&WarmStart, f64)>,
    keep: bool,
) -> Result<(Plan, Option<WarmStart>), PlanError> {
    if !problem.drag_budgets().is_empty() {
        return Err(PlanError::SolverSetup(
            "the structured solver does not take the altitude floor's rows; use clarabel".into(),
        ));
    }
    let wall = Instant::now();
    let (s_a, s_th) = scale_units(problem);
    let Some(lp) = ipm::build(problem, s_a, s_th) else {
        return Err(PlanError::SolverFailed {
            status: "primal_infeasible".into(),
            iterations: 0,
        });
    };
    let nodes = node_orbits(problem);
    // The previous point shifted by the elapsed orbits: this LP's step s takes the previous step
    // running at its start, node k the previous node nearest in time.
    let start = warm.and_then(|(w, elapsed)| {
        let old = &w.node_orbits;
        let at = |t: f64| old.partition_point(|&x| x <= t + 1e-9);
        let step_of = |s: usize| at(elapsed + nodes[s]).saturating_sub(1);
        let node_of = |k: usize| {
            let t = elapsed + nodes[k];
            let i = at(t).min(old.len() - 1);
            if i > 0 && (t - old[i - 1]).abs() <= (old[i] - t).abs() {
                i - 1
            } else {
                i
            }
        };
        let mut it = w.iterate.mapped(&lp, step_of, node_of)?;
        // The structured LP's u variables are v_p = s_p u_p: a point of a problem with other
        // scales moves to the same physical u (and its bound duals to the same complementarity).
        if w.k3_scales.len() != problem.k3_scales().len() {
            return None;
        }
        for (p, (&old_s, &new_s)) in w.k3_scales.iter().zip(problem.k3_scales()).enumerate() {
            #[allow(clippy::float_cmp)]
            if old_s == new_s {
                continue;
            }
            let ratio = new_s / old_s;
            for s in 0..it.dims.steps {
                let i = it.dims.iu(p, s);
                it.x[i] *= ratio;
                it.z[i] /= ratio;
                it.w[i] /= ratio;
            }
        }
        Some(it)
    });
    let res = ipm::solve(
        &lp,
        settings.solver_tolerance,
        settings.max_iter,
        settings.time_limit_s,
        settings.verbose,
        start.as_ref(),
        keep,
    );
    if res.status != "solved" && res.status != "almost_solved" {
        return Err(PlanError::SolverFailed {
            status: res.status.into(),
            iterations: res.iterations,
        });
    }
    let traj = ipm::trajectories(problem, &lp, &res.x, s_a, s_th);
    let next = res.kept.map(|iterate| WarmStart {
        iterate,
        node_orbits: nodes,
        k3_scales: problem.k3_scales().to_vec(),
    });
    finish(
        problem,
        settings,
        traj,
        Outcome {
            status: res.status.into(),
            solver: "structured".into(),
            iterations: res.iterations,
            solve_time_s: res.solve_time_s,
        },
        wall,
    )
    .map(|plan| (plan, next))
}

/// Solve with clarabel, recorded in the plan as `solver`.
pub(super) fn solve_clarabel(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    solver_name: String,
) -> Result<Plan, PlanError> {
    match solve_clarabel_at(problem, settings, solver_name.clone(), settings.solver_tolerance) {
        // clarabel's feasibility tolerance is relative to the problem's norms (hundreds of km of
        // Δa bounds, thousands of rows): its "solved" can still miss a step's dynamics by half a
        // millimetre where bounds hold a pair tight from the first node (keep_apart). Once more,
        // 100 times tighter, before the solution is refused.
        Err(PlanError::ResidualTooLarge { .. }) => solve_clarabel_at(
            problem,
            settings,
            format!("{solver_name}, feasibility tolerance tightened"),
            settings.solver_tolerance * 1e-2,
        ),
        other => other,
    }
}

fn solve_clarabel_at(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    solver_name: String,
    tol_feas: f64,
) -> Result<Plan, PlanError> {
    let wall = Instant::now();
    let lay = problem.layout();
    let (n, nn) = (lay.n_satellites, lay.n_nodes);
    let lp = problem.linear_program();
    let (s_a, s_th) = scale_units(problem);
    let mut col_scale = vec![1.0; lp.n_vars()];
    for j in 0..n - 1 {
        for k in 1..nn {
            col_scale[lay.theta(j, k)] = s_th;
            col_scale[lay.da(j, k)] = s_a;
            col_scale[lay.slack(j, k)] = s_th;
        }
    }
    // Equality rows alternate Δθ, Δa per pair and step (see `linear_program`).
    let row_eq: Vec<f64> = (0..lp.eq_rows.len())
        .map(|i| if i % 2 == 0 { 1.0 / s_th } else { 1.0 / s_a })
        .collect();
    let lp_s = problem.solver_program();
    let row_le = vec![1.0 / s_th; lp_s.le_rows.len()];
    let scaled = super::ScaledProgram::new(&lp_s, col_scale, &row_eq, &row_le, 1.0);

    let p_zero = CscMatrix::<f64>::zeros((lp.n_vars(), lp.n_vars()));
    let cones = [
        SupportedConeT::ZeroConeT(scaled.n_eq),
        SupportedConeT::NonnegativeConeT(scaled.n_le),
    ];
    let clarabel_settings = DefaultSettingsBuilder::default()
        .verbose(settings.verbose)
        .max_iter(settings.max_iter)
        .time_limit(settings.time_limit_s)
        .tol_feas(tol_feas)
        .tol_gap_abs(settings.solver_tolerance)
        .tol_gap_rel(settings.solver_tolerance)
        .build()
        .map_err(|e| PlanError::SolverSetup(format!("{e:?}")))?;
    let mut solver = DefaultSolver::new(
        &p_zero,
        &scaled.q,
        &scaled.a,
        &scaled.b,
        &cones,
        clarabel_settings,
    )
    .map_err(|e| PlanError::SolverSetup(format!("{e:?}")))?;
    solver.solve();
    let sol = &solver.solution;
    let status = status_name(sol.status);
    if !matches!(sol.status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
        return Err(PlanError::SolverFailed {
            status,
            iterations: sol.iterations,
        });
    }
    let x = scaled.unscale(&sol.x);

    // Trajectories in SI, node 1 included.
    let r = problem.request();
    let steps = nn - 1;
    let u: Vec<Vec<f64>> = (0..n)
        .map(|p| (0..steps).map(|k| x[lay.u(p, k)]).collect())
        .collect();
    let mut dtheta = Vec::with_capacity(n - 1);
    let mut da = Vec::with_capacity(n - 1);
    for (j, x0) in r.initial.iter().enumerate() {
        let mut th = vec![x0.dtheta_rad];
        let mut a = vec![x0.da_m];
        for k in 1..nn {
            th.push(x[lay.theta(j, k)]);
            a.push(x[lay.da(j, k)]);
        }
        dtheta.push(th);
        da.push(a);
    }
    finish(
        problem,
        settings,
        Trajectories { u, dtheta, da },
        Outcome {
            status,
            solver: solver_name,
            iterations: sol.iterations,
            solve_time_s: sol.solve_time,
        },
        wall,
    )
}

/// A solution's trajectories in SI: u[p][k] (p = 0 the chief), Δθ[j][k] and Δa[j][k] of member
/// j at nodes k = 0..N−1.
#[derive(Debug)]
pub(super) struct Trajectories {
    pub u: Vec<Vec<f64>>,
    pub dtheta: Vec<Vec<f64>>,
    pub da: Vec<Vec<f64>>,
}

/// What the solver reports.
#[derive(Debug)]
struct Outcome {
    status: String,
    solver: String,
    iterations: u32,
    solve_time_s: f64,
}

/// Check a solution's residuals in SI and build its `Plan`.
fn finish(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    traj: Trajectories,
    out: Outcome,
    wall: Instant,
) -> Result<Plan, PlanError> {
    let r = problem.request();
    let c = &r.coefficients;
    let n = r.n_satellites;
    let nn = problem.steps_orbits().len() + 1;
    let Trajectories { u, dtheta, da } = traj;
    let status = out.status;
    let residuals = residuals(problem, &u, &dtheta, &da);
    for (what, value, tolerance) in [
        (
            "max_dynamics_residual_rad",
            residuals.max_dynamics_residual_rad,
            settings.max_dynamics_residual_rad,
        ),
        (
            "max_dynamics_residual_m",
            residuals.max_dynamics_residual_m,
            settings.max_dynamics_residual_m,
        ),
        (
            "max_bound_violation",
            residuals.max_bound_violation,
            settings.max_bound_violation,
        ),
    ] {
        if value.is_nan() || value > tolerance {
            return Err(PlanError::ResidualTooLarge {
                what,
                value,
                tolerance,
                status,
            });
        }
    }

    let inc = r.orbit.inclination_rad();
    let node_orbits = node_orbits(problem);
    let pairs: Vec<PairResult> = (0..n - 1)
        .map(|j| {
            let star = r.targets[j].unwrapped_rad();
            let th = &dtheta[j];
            let final_dtheta_rad = th[nn - 1];
            let final_draan_rad = r.initial[j].draan_rad + c.k4 * (final_dtheta_rad - th[0]);
            let settled_orbit = th
                .iter()
                .rposition(|v| (v - star).abs() >= settings.settle_tolerance_rad)
                .map_or(Some(0), |last_bad| (last_bad + 1 < nn).then_some(last_bad + 1))
                .map(|node| node_orbits[node].round() as usize);
            PairResult {
                satellite: j + 2,
                target_dtheta_rad: star,
                final_dtheta_rad,
                final_draan_rad,
                final_da_m: da[j][nn - 1],
                max_abs_da_m: da[j].iter().fold(0.0, |m, v| m.max(v.abs())),
                spherical_distance_m: central_angle_rad(final_draan_rad, final_dtheta_rad, inc)
                    * r.orbit.semi_major_axis_m(),
                settled_orbit,
            }
        })
        .collect();
    let maneuver_orbits = pairs
        .iter()
        .try_fold(0usize, |m, p| p.settled_orbit.map(|s| m.max(s)));
    let costs = Costs::of(problem, &u, &dtheta);
    let objective = match problem.shape().theta_cost {
        ThetaCost::EveryNode => costs.paper(),
        ThetaCost::Drag => costs.drag_orbits,
        ThetaCost::LastNode => costs.terminal_rad,
    };

    // Each satellite's total drag; over the budgets' steps it is held to its floor's budget like
    // any other row.
    let satellite_drag_orbits: Vec<f64> = u
        .iter()
        .map(|row| row.iter().zip(problem.steps_orbits()).map(|(u, h)| u * h).sum())
        .collect();
    let budgeted = problem.budgeted_drag_orbits(&u);
    let mut floor_limited = Vec::new();
    for (p, b) in problem.drag_budgets().iter().enumerate() {
        if let Some(b) = *b {
            let over = (budgeted[p] - b) / b.max(1.0);
            if over > settings.max_bound_violation {
                return Err(PlanError::ResidualTooLarge {
                    what: "altitude floor (drag over budget / budget)",
                    value: over,
                    tolerance: settings.max_bound_violation,
                    status,
                });
            }
            if over > -1e-6 {
                floor_limited.push(p + 1);
            }
        }
    }
    let mut plan = Plan {
        status,
        solver: out.solver,
        objective_kind: Objective::L1,
        objective,
        paper_cost: costs.paper(),
        drag_orbits: costs.drag_orbits,
        minimum_time: None,
        separations: Vec::new(),
        kept_apart: problem
            .theta_bounds()
            .iter()
            .map(|b| (b.a, b.b))
            .chain(problem.crossing_gates().iter().map(|g| (g.a, g.b)))
            .collect(),
        separation_bounds: problem.theta_bounds().to_vec(),
        crossing_gates: problem.crossing_gates().to_vec(),
        satellite_drag_orbits,
        floor_limited,
        iterations: out.iterations,
        solve_time_s: out.solve_time_s,
        wall_time_s: wall.elapsed().as_secs_f64(),
        horizon_orbits: r.horizon_orbits,
        period_s: c.period_s,
        node_orbits,
        u,
        k3_scales: problem.k3_scales().to_vec(),
        dtheta_rad: dtheta,
        da_m: da,
        pairs,
        residuals,
        maneuver_orbits,
    };
    plan.separations = super::separations(
        &plan,
        c,
        r.orbit.semi_major_axis_m(),
        inc,
        &r.initial,
        settings.min_separation_m,
    );
    Ok(plan)
}

/// The cost terms of a trajectory, at t = |Δθ − Δθ*| (what the epigraph rows reach at an optimum).
#[derive(Debug, Clone, Copy)]
struct Costs {
    /// Σ_p Σ_k h_k u_{p,k} [orbits].
    drag_orbits: f64,
    /// w_θ Σ_j (|Δθ_{j,1} − Δθ*| + Σ_k h |Δθ_{j,k} − Δθ*|), the node-1 constant included.
    tracking: f64,
    /// Σ_j |Δθ_{j,N} − Δθ*| [rad].
    terminal_rad: f64,
}

impl Costs {
    fn of(problem: &FormationProblem, u: &[Vec<f64>], dtheta: &[Vec<f64>]) -> Self {
        let r = problem.request();
        let h = problem.steps_orbits();
        let drag_orbits = u
            .iter()
            .map(|up| up.iter().zip(h).map(|(u, h)| u * h).sum::<f64>())
            .sum();
        let (mut tracking, mut terminal_rad) = (0.0, 0.0);
        for (t, th) in r.targets.iter().zip(dtheta) {
            let star = t.unwrapped_rad();
            tracking += r.w_theta * (th[0] - star).abs();
            tracking += r.w_theta
                * (1..th.len())
                    .map(|k| h[k - 1] * (th[k] - star).abs())
                    .sum::<f64>();
            terminal_rad += th.last().map_or(0.0, |v| (v - star).abs());
        }
        Self {
            drag_orbits,
            tracking,
            terminal_rad,
        }
    }

    /// The paper's cost.
    fn paper(self) -> f64 {
        self.drag_orbits + self.tracking
    }
}

/// Residuals of a trajectory against the canonical dynamics and bounds, in SI.
#[must_use]
pub fn residuals(
    problem: &FormationProblem,
    u: &[Vec<f64>],
    dtheta: &[Vec<f64>],
    da: &[Vec<f64>],
) -> Residuals {
    let r = problem.request();
    let c = &r.coefficients;
    let mut out = Residuals::default();
    let u_range = r.u_max - r.u_min;
    let a_range = r.da_max_m - r.da_min_m;
    for (p, up) in u.iter().enumerate() {
        for (k, &v) in up.iter().enumerate() {
            let viol = (r.u_min - v).max(v - problem.u_upper(p, k)).max(0.0) / u_range;
            out.max_bound_violation = out.max_bound_violation.max(viol);
        }
    }
    for (j, (th, a)) in dtheta.iter().zip(da).enumerate() {
        for k in 0..th.len() - 1 {
            let (k1t, k3t, ct) = super::step_coefficients(c, problem.steps_orbits()[k]);
            let du = problem.k3_scale(j + 1) * u[j + 1][k] - problem.k3_scale(0) * u[0][k];
            let rth = th[k + 1] - (th[k] + k1t * a[k] + ct * du);
            let ra = a[k + 1] - (a[k] + k3t * du);
            out.max_dynamics_residual_rad = out.max_dynamics_residual_rad.max(rth.abs());
            out.max_dynamics_residual_m = out.max_dynamics_residual_m.max(ra.abs());
        }
        for (k, &v) in a.iter().enumerate().skip(1) {
            let mut viol = (r.da_min_m - v).max(v - r.da_max_m).max(0.0) / a_range;
            if problem.shape().arrived(k) {
                // Held at Δa = 0 once arrived.
                viol = viol.max(v.abs() / a_range);
            }
            out.max_bound_violation = out.max_bound_violation.max(viol);
        }
        if let Some(last) = a.last() {
            out.max_bound_violation = out.max_bound_violation.max(last.abs() / a_range);
        }
    }
    out
}
