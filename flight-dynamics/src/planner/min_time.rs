//! Minimum-time plans (`Objective::MinTime`).
//!
//! The paper's L1 cost trades time for drag, and because every member's relative control is
//! u_p − u_1, the chief's drag is shared: the L1 optimum can settle well after the fastest
//! possible arrival. Here the arrival comes first:
//! 1. the discrete minimum time is the first node k* at which every member can hold its target
//!    (|Δθ − Δθ*| within half the settling tolerance, Δa = 0). Reachability is monotone in k
//!    (a member that has arrived stays with zero relative control), so a bisection on k finds it;
//!    each test is an LP over the first k steps that minimizes Σ_j |Δθ_{j,k} − Δθ*_j|, always
//!    feasible, arrived when its optimum is within the band;
//! 2. the plan is then the least drag Σ h u over the whole horizon with every member held at
//!    its target from k* on.
//!
//! The paper's plan is solved first: its settling node is where the search looks first, and its
//! cost and settling time are reported beside the minimum-time plan's.

use serde::Serialize;

use super::solve::node_orbits;
use super::{FormationProblem, Plan, PlanError, PlannerSettings, Shape, ThetaCost};

/// The share of the settling tolerance an arrival must reach: the final LP holds Δθ inside this
/// band, so every member reads as settled (strictly inside the tolerance) from the arrival on.
const ARRIVAL_SHARE: f64 = 0.5;

/// What the minimum-time search found, and the paper's plan it is measured against.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MinimumTime {
    /// The discrete minimum time: orbits from the start to the first node at which every member
    /// can hold its target.
    pub arrival_orbits: f64,
    /// Arrival LPs solved by the bisection.
    pub arrival_tests: usize,
    /// The paper's (L1) plan of the same problem: its settling orbit (`None` if it never
    /// settles within the horizon), ...
    pub l1_maneuver_orbits: Option<usize>,
    /// ... its cost (the L1 optimum), ...
    pub l1_paper_cost: f64,
    /// ... and its drag Σ h u [orbits].
    pub l1_drag_orbits: f64,
    /// Wall time of the whole search, the paper's plan and the final plan included [s].
    pub search_time_s: f64,
}

/// Solve `problem` for its minimum-time plan.
pub(super) fn solve(problem: &FormationProblem, settings: &PlannerSettings) -> Result<Plan, PlanError> {
    let wall = std::time::Instant::now();
    // Every LP of the search shares the caller's time limit.
    let left = || -> Result<PlannerSettings, PlanError> {
        let time_limit_s = settings.time_limit_s - wall.elapsed().as_secs_f64();
        if time_limit_s <= 0.0 {
            return Err(PlanError::SolverFailed {
                status: "max_time".into(),
                iterations: 0,
            });
        }
        Ok(PlannerSettings {
            time_limit_s,
            ..*settings
        })
    };
    let l1 = super::solve::solve(
        &problem.cut(problem.steps_orbits().len(), Shape::default()),
        &left()?,
    )?;
    let nodes = node_orbits(problem);
    let last = nodes.len() - 1;
    let band = ARRIVAL_SHARE * settings.settle_tolerance_rad;
    let mut tests = 0usize;
    let mut arrives = |k: usize| -> Result<bool, PlanError> {
        tests += 1;
        let probe = problem.cut(
            k,
            Shape {
                arrival_node: None,
                arrival_tolerance_rad: 0.0,
                theta_cost: ThetaCost::LastNode,
            },
        );
        match super::solve::solve(&probe, &left()?) {
            // Σ_j |Δθ_{j,k} − Δθ*_j| ≤ band: every member within the band.
            Ok(plan) => Ok(plan.objective <= band),
            // Δa_k = 0 out of reach within k steps.
            Err(PlanError::SolverFailed { status, .. }) if status.contains("infeasible") => Ok(false),
            Err(e) => Err(e),
        }
    };

    // Nodes before `below` cannot arrive: a member starting at rest needs at least its analytic
    // bang-bang time (a lower bound of the discrete one).
    let r = problem.request();
    let rest_minimum = (0..r.n_satellites - 1)
        .filter_map(|j| problem.rest_minimum_orbits(j))
        .fold(0.0, f64::max);
    let below = nodes.partition_point(|&t| t < rest_minimum - 1e-9).max(1);
    // (no, yes): the latest node known not to arrive and the earliest known to.
    let (mut no, mut yes) = (below - 1, None);
    if let Some(k) = l1
        .maneuver_orbits
        .and_then(|o| nodes.iter().position(|&t| t >= o as f64 - 1e-9))
        .filter(|&k| k >= below)
    {
        if arrives(k)? {
            yes = Some(k);
        } else {
            no = k;
        }
    }
    let mut yes = match yes {
        Some(k) => k,
        None if no < last && arrives(last)? => last,
        None => {
            return Err(PlanError::NoArrival {
                horizon_orbits: r.horizon_orbits,
            });
        }
    };
    while yes - no > 1 {
        let mid = no + (yes - no) / 2;
        if arrives(mid)? {
            yes = mid;
        } else {
            no = mid;
        }
    }

    let held = problem.cut(
        problem.steps_orbits().len(),
        Shape {
            arrival_node: Some(yes),
            arrival_tolerance_rad: band,
            theta_cost: ThetaCost::Drag,
        },
    );
    let mut plan = super::solve::solve(&held, &left()?)?;
    let arrival_orbits = nodes[yes];
    // The LP holds the band; the plan's own settling test must agree.
    if plan
        .maneuver_orbits
        .is_none_or(|m| m as f64 > arrival_orbits.round())
    {
        return Err(PlanError::ResidualTooLarge {
            what: "arrival",
            value: plan.maneuver_orbits.map_or(f64::INFINITY, |m| m as f64),
            tolerance: arrival_orbits,
            status: plan.status,
        });
    }
    plan.objective_kind = super::Objective::MinTime;
    plan.minimum_time = Some(MinimumTime {
        arrival_orbits,
        arrival_tests: tests,
        l1_maneuver_orbits: l1.maneuver_orbits,
        l1_paper_cost: l1.paper_cost,
        l1_drag_orbits: l1.drag_orbits,
        search_time_s: wall.elapsed().as_secs_f64(),
    });
    plan.wall_time_s = wall.elapsed().as_secs_f64();
    Ok(plan)
}
