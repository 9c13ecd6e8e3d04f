//! The n-satellite differential-drag planner: the paper's linear program (§IV-C, eqs. 10–11),
//! built as a sparse LP and solved by a structured interior-point method (`ipm`) or clarabel.
//!
//! Canonical formulation (the one exported to MPS and checked against other solvers):
//! - relative state of member p = 2..n: (Δθ_p [rad], Δa_p [m]) = x_p − x_1;
//! - exact zero-order hold over one orbital period T per step:
//!   Δθ_{k+1} = Δθ_k + k1 T Δa_k + ½ k1 k3 T² (u_{p,k} − u_{1,k}),
//!   Δa_{k+1} = Δa_k + k3 T (u_{p,k} − u_{1,k});
//! - nodes k = 1..N (N = `horizon_orbits`), node 1 given (zero after a common deployment),
//!   controls u_{p,k}, k = 1..N−1, for every satellite, u_min ≤ u ≤ u_max;
//! - Δa_{p,N} = 0 and Δa_min ≤ Δa_{p,k} ≤ Δa_max;
//! - cost w_θ Σ_{k=1..N} Σ_p |Δθ_{p,k} − Δθ*_p| + Σ_{k=1..N−1} Σ_p u_{p,k}, Δθ*_p = Δθ_f + 2πℓ.
//!
//! The absolute values are epigraph variables t ≥ ±(Δθ − Δθ*); the node-1 term is a constant.
//!
//! Satellites whose ballistic coefficients differ from the reference spacecraft's decay at
//! a' = k3 s_p u_p, s_p the satellite's k3 scale (`FormationProblem::with_k3_scales`; 1.0 the
//! reference, the canonical LP). A member's relative control is then s_p u_p − s_1 u_1 in place of
//! u_p − u_1 in both rows above (and in ΔΩ's); u stays the physical drag ratio in [u_min, u_max].
//! The structured method solves the same LP in v_p = s_p u_p (`ipm`).

pub mod floor;
mod ipm;
mod keep_apart;
mod lp;
mod min_time;
mod separation;
mod slots;
mod solve;

pub use lp::{LinearProgram, ScaledProgram, SparseRow};
pub use min_time::MinimumTime;
pub use separation::{
    PairEccentricity, PairSeparation, crossing_separation_m, phase_separation_m, separations,
    worst_phase_separation_m,
};
pub use slots::{
    DaRates, SlotAllocation, SlotChoice, SlotOutcome, allocate, allocate_with_k3_scales, choose_slots,
    choose_slots_with, choose_slots_with_k3_scales, minimum_time_from_s, minimum_time_with_rates_s,
};
pub use solve::{PairResult, Plan, Residuals, WarmStart, central_angle_rad, residuals};

use serde::Serialize;
use std::f64::consts::TAU;
use thiserror::Error;

use crate::feasibility::minimum_maneuver;
use crate::mean_dynamics::{LinearCoefficients, ReferenceOrbit};

/// A member's target: Δθ_f (wrapped, the formation geometry) and ℓ whole relative revolutions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Target {
    /// Final relative argument of latitude Δθ_f [rad].
    pub dtheta_f_rad: f64,
    /// Whole relative revolutions ℓ.
    pub l: i64,
}

impl Target {
    /// The unwrapped target Δθ* = Δθ_f + 2πℓ [rad].
    #[must_use]
    pub fn unwrapped_rad(&self) -> f64 {
        self.dtheta_f_rad + TAU * self.l as f64
    }
}

/// Relative mean state of a member with respect to the chief.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct RelativeState {
    /// Unwrapped Δθ [rad].
    pub dtheta_rad: f64,
    /// Δa [m].
    pub da_m: f64,
    /// ΔΩ [rad]; it does not enter the LP, it offsets the reported final ΔΩ.
    pub draan_rad: f64,
    /// The relative eccentricity vector times a [m] (`relative::RelativeMeanState::de_m`); it does
    /// not enter the LP: it widens what keeping pairs apart asks of a crossing (the pair is only
    /// |Δa| − a|Δe| apart radially at worst) and lowers the predicted separations. Zero for orbits
    /// of one eccentricity vector (a scenario's common deployment).
    pub de_m: [f64; 2],
    /// This member's own mean eccentricity vector times the chief's a, a e (cos ω, sin ω) [m]
    /// (`relative::RelativeMeanState::e_m`); `None` where its or the chief's perigee is unknown
    /// (a scenario file's, or tracking stored before it was recorded): then its pairs' expected
    /// separations (`PairSeparation::expected_separation_m`) are the worst phase's bound. It
    /// does not enter the LP or what keeping pairs apart asks. Where the planes of a pair are
    /// apart, the one ahead in node is ΔΩ cos i behind in its own argument of latitude when the
    /// two are abreast, so its eccentricity vector counts turned by that
    /// (`separation::PairEccentricity`): a e ΔΩ cos i, 140 m for the frozen e (0.00086) and the
    /// 2.2° of three laps, as much as a Δe.
    pub e_m: Option<[f64; 2]>,
    /// Δi, the member's mean inclination less the chief's [rad]. It does not enter the LP (drag
    /// and J2 leave the mean inclination alone): with ΔΩ it sets the cross-track separation,
    /// a (Δi sin u − ΔΩ sin i cos u), which lifts a crossing's expected separation where the
    /// planes are apart (`PairSeparation::expected_separation_m`); the worst-phase bound the
    /// planner keeps leaves the cross-track part out (it vanishes twice an orbit whatever Δi).
    /// Zero for a scenario's common deployment.
    pub di_rad: f64,
}

impl RelativeState {
    /// a|Δe| between satellites a and b of `initial` (1-based, 1 the chief) [m].
    #[must_use]
    pub fn eccentricity_between_m(initial: &[Self], a: usize, b: usize) -> f64 {
        let of = |p: usize| if p == 1 { [0.0, 0.0] } else { initial[p - 2].de_m };
        let (x, y) = (of(a), of(b));
        (y[0] - x[0]).hypot(y[1] - x[1])
    }

    /// The mean eccentricity vectors of satellites a and b of `initial` (1-based, 1 the chief),
    /// each times the chief's a [m], where every one needed is known (the chief's is a member's
    /// own less its difference from the chief's).
    #[must_use]
    pub fn eccentricities_m(initial: &[Self], a: usize, b: usize) -> Option<PairEccentricity> {
        let chief = initial
            .iter()
            .find_map(|s| s.e_m.map(|e| [e[0] - s.de_m[0], e[1] - s.de_m[1]]));
        let of = |p: usize| if p == 1 { chief } else { initial[p - 2].e_m };
        Some(PairEccentricity {
            a_m: of(a)?,
            b_m: of(b)?,
        })
    }
}

/// What to plan. Satellite 1 is the chief; `targets[j]` and `initial[j]` belong to satellite j + 2.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanRequest {
    /// Reference orbit (the chief's mean orbit).
    pub orbit: ReferenceOrbit,
    /// Linear coefficients about the reference orbit.
    pub coefficients: LinearCoefficients,
    /// Number of satellites n, chief included.
    pub n_satellites: usize,
    /// Lowest drag ratio.
    pub u_min: f64,
    /// Highest drag ratio.
    pub u_max: f64,
    /// Lower Δa bound [m] (≤ 0).
    pub da_min_m: f64,
    /// Upper Δa bound [m] (≥ 0).
    pub da_max_m: f64,
    /// Number of nodes N; N − 1 one-orbit steps.
    pub horizon_orbits: usize,
    /// Weight of the Δθ tracking cost.
    pub w_theta: f64,
    /// Targets of satellites 2..n.
    pub targets: Vec<Target>,
    /// Relative state at node 1 of satellites 2..n (zero for a common deployment).
    pub initial: Vec<RelativeState>,
}

impl PlanRequest {
    /// Whether a separation bound carried from an earlier plan can hold in this problem: its pair
    /// is one of this problem's, its targets lie inside it, and, when it holds from the first
    /// step, so does the start (else the pair is already past it: the satellites did not fly the
    /// plan that made it exactly).
    #[must_use]
    pub fn separation_bound_can_hold(&self, b: &ThetaBound) -> bool {
        // Δθ_b − Δθ_a of a per-member quantity (the chief's is 0); none for a member it lacks.
        let rel = |x: &dyn Fn(usize) -> Option<f64>| {
            let at = |p: usize| {
                if p == 1 {
                    Some(0.0)
                } else {
                    p.checked_sub(2).and_then(x)
                }
            };
            Some(at(b.b)? - at(b.a)?)
        };
        let start = |j: usize| self.initial.get(j).map(|s| s.dtheta_rad);
        let target = |j: usize| self.targets.get(j).map(Target::unwrapped_rad);
        let (Some(rel_start), Some(rel_target)) = (rel(&start), rel(&target)) else {
            return false;
        };
        b.holds(rel_target) && (b.from_node > 1 || b.holds(rel_start))
    }
}

/// The time grid of the LP.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum TimeGrid {
    /// One orbit per step: the canonical formulation.
    Uniform,
    /// An approximation for receding-horizon re-planning: `fine_orbits` one-orbit steps, then the
    /// step doubles after every `block_steps` steps up to `max_step_orbits`; the u of a long step
    /// is held for all of it (exact zero-order hold over the step). Only the near steps are flown
    /// before the next re-plan, so the coarse tail only has to be a good enough cost-to-go.
    Graded {
        /// One-orbit steps at the start.
        fine_orbits: usize,
        /// Steps per block before the step length doubles.
        block_steps: usize,
        /// Longest step [orbits].
        max_step_orbits: usize,
    },
}

/// What a plan minimizes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// The paper's cost (canonical): w_θ Σ |Δθ − Δθ*| + Σ u. Because the members share the
    /// chief, its optimum may settle well after the fastest possible arrival.
    #[default]
    L1,
    /// Arrive at the discrete minimum time (the first node at which every member can hold its
    /// target, found by bisection on the arrival node), then the least drag Σ h u that arrives
    /// there. The paper's cost of the result is reported beside it (`Plan::paper_cost`).
    MinTime,
}

impl Objective {
    /// Its name in files and APIs ("l1", "min_time").
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::L1 => "l1",
            Self::MinTime => "min_time",
        }
    }
}

/// Options that depart from the canonical problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanOptions {
    /// Time grid (canonical: uniform).
    pub time_grid: TimeGrid,
    /// Refuse horizons shorter than the analytic minimum maneuver time (canonical: yes). A
    /// receding-horizon controller near the end of its window plans anyway.
    pub enforce_minimum_horizon: bool,
    /// What the plan minimizes (canonical: the paper's L1 cost).
    pub objective: Objective,
}

impl Default for PlanOptions {
    fn default() -> Self {
        Self {
            time_grid: TimeGrid::Uniform,
            enforce_minimum_horizon: true,
            objective: Objective::L1,
        }
    }
}

/// Which Δθ terms an LP costs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) enum ThetaCost {
    /// w_θ h |Δθ_k − Δθ*| at every node, and Σ h u: the paper's cost.
    #[default]
    EveryNode,
    /// None: Σ h u alone (the least drag, once an arrival is imposed).
    Drag,
    /// |Δθ_N − Δθ*| [rad] at the last node alone, no u cost: how close the horizon can come
    /// (the minimum-time search's arrival test).
    LastNode,
}

/// A bound on a pair's relative Δθ_b − Δθ_a [rad] at every node after the first, a and b
/// 1-based satellites (1 the chief), a < b: how `keep_apart` stops a pair passing a place along
/// the track it has no need to pass. A plan lists the bounds it was made with
/// (`Plan::separation_bounds`), and the next re-plan of the same formation starts from them
/// (`FormationProblem::with_separation_bounds`): Δθ is unwrapped, so a bound stays the same place
/// along the track from night to night, and a pair held back stays held back while the commands
/// of the plan that held it fly.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ThetaBound {
    /// The first satellite, 1-based (1 the chief).
    pub a: usize,
    /// The second, a < b.
    pub b: usize,
    /// Least Δθ_b − Δθ_a [rad] (−∞ for none).
    pub lower_rad: f64,
    /// Greatest Δθ_b − Δθ_a [rad] (+∞ for none).
    pub upper_rad: f64,
    /// First node it holds at (1: every node after the first). A pair that starts together
    /// is held out of the other's place only once the plan has taken it out.
    pub from_node: usize,
}

impl ThetaBound {
    /// Whether relative Δθ `rel_rad` keeps the bound.
    #[must_use]
    pub fn holds(&self, rel_rad: f64) -> bool {
        self.lower_rad <= rel_rad && rel_rad <= self.upper_rad
    }

    /// Whether it holds at node `k`.
    #[must_use]
    pub fn applies_at(&self, k: usize) -> bool {
        k >= self.from_node
    }

    /// Whether holding this bound holds `other` too: the same pair, from the same node or
    /// earlier, within a range inside `other`'s. A re-plan carries its predecessor's bounds and
    /// adds its own, often a tighter copy of one carried; the looser copy is then a row that
    /// cannot bind.
    #[must_use]
    pub fn implies(&self, other: &Self) -> bool {
        self.a == other.a
            && self.b == other.b
            && self.from_node <= other.from_node
            && self.lower_rad >= other.lower_rad
            && self.upper_rad <= other.upper_rad
    }
}

/// A crossing a pair's targets need, held fast (`keep_apart`): the pair passes the place along
/// the track it shares with the other within a window of nodes, its relative Δθ short of the
/// place's zone at the window's first node and past it at the last, and its relative
/// Δa_b − Δa_a at least `da_min_m` in the direction of travel at every node of the window
/// (Δa is linear over each step, so between them too). At a crossing Δa alone separates the pair.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CrossingGate {
    /// The first satellite, 1-based (1 the chief).
    pub a: usize,
    /// The second, a < b.
    pub b: usize,
    /// First node of the window (≥ 1).
    pub from_node: usize,
    /// Last node of the window (< N − 1: Δa is 0 at the last).
    pub to_node: usize,
    /// Relative Δθ rises through the crossing (else falls).
    pub rising: bool,
    /// Relative Δθ at `from_node`: at most this when rising, at least when falling [rad]; ±∞
    /// (no condition) for a pair that starts at the place and leaves it.
    pub theta_before_rad: f64,
    /// Relative Δθ at `to_node`: at least this when rising, at most when falling [rad].
    pub theta_after_rad: f64,
    /// Sign of the relative Δa that moves the pair in the direction of travel (k1 < 0: −1 when
    /// rising).
    pub da_sign: f64,
    /// Least |Δa_b − Δa_a| over the window [m].
    pub da_min_m: f64,
}

/// How an internal LP departs from the canonical one (the minimum-time search builds these).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Shape {
    /// Node from which every member holds its target: |Δθ_k − Δθ*| ≤ `arrival_tolerance_rad`
    /// and Δa_k = 0.
    pub arrival_node: Option<usize>,
    /// Half-width of the arrival band [rad].
    pub arrival_tolerance_rad: f64,
    /// The cost.
    pub theta_cost: ThetaCost,
}

impl Shape {
    /// Cost of u per orbit of step length.
    pub(crate) fn u_weight(self) -> f64 {
        if self.theta_cost == ThetaCost::LastNode {
            0.0
        } else {
            1.0
        }
    }

    /// Cost of |Δθ_k − Δθ*| at node k ≥ 1 of `nn` nodes, after a step of `h` orbits.
    pub(crate) fn theta_weight(self, w_theta: f64, h: f64, k: usize, nn: usize) -> f64 {
        match self.theta_cost {
            ThetaCost::EveryNode => w_theta * h,
            ThetaCost::Drag => 0.0,
            ThetaCost::LastNode if k + 1 == nn => 1.0,
            ThetaCost::LastNode => 0.0,
        }
    }

    /// Whether node k is held at the target.
    pub(crate) fn arrived(self, k: usize) -> bool {
        self.arrival_node.is_some_and(|a| k >= a)
    }
}

impl TimeGrid {
    /// Step lengths [orbits] covering `span_orbits`.
    #[must_use]
    pub fn steps(&self, span_orbits: usize) -> Vec<f64> {
        match *self {
            Self::Uniform => vec![1.0; span_orbits],
            Self::Graded {
                fine_orbits,
                block_steps,
                max_step_orbits,
            } => {
                let mut out = Vec::new();
                let (mut remaining, mut h, mut count) = (span_orbits, 1usize, 0usize);
                while remaining > 0 {
                    let step = h.min(remaining);
                    out.push(step as f64);
                    remaining -= step;
                    count += 1;
                    if count >= fine_orbits && (count - fine_orbits) % block_steps.max(1) == 0 {
                        h = (2 * h).min(max_step_orbits.max(1));
                    }
                }
                out
            }
        }
    }
}

/// Which LP solver `FormationProblem::solve` uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Solver {
    /// The structured primal–dual interior-point method for this LP (normal equations solved
    /// block-tridiagonally in time for a few members, member by member with the chief's control
    /// eliminated last for more), any fleet size; if it does not converge, clarabel solves the
    /// problem instead. The plan says which solved it.
    #[default]
    Structured,
    /// clarabel, a general conic interior-point solver, on the sparse LP.
    Clarabel,
}

/// Solver and acceptance settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlannerSettings {
    /// The LP solver.
    pub solver: Solver,
    /// Largest accepted Δθ dynamics residual [rad] in SI.
    pub max_dynamics_residual_rad: f64,
    /// Largest accepted Δa dynamics residual [m].
    pub max_dynamics_residual_m: f64,
    /// Largest accepted bound violation, relative to the bound's range (u_max − u_min or
    /// Δa_max − Δa_min), Δa_N = 0 included.
    pub max_bound_violation: f64,
    /// Settling tolerance on |Δθ − Δθ*| [rad].
    pub settle_tolerance_rad: f64,
    /// Least predicted separation wanted between any two satellites [m]: every plan reports each
    /// pair's closest approach once the pair has been farther apart than this
    /// (`Plan::separations`) and flags the pairs that come closer. 0, the canonical LP's default:
    /// report only.
    pub min_separation_m: f64,
    /// Keep pairs at least `min_separation_m` apart: `solve` holds them short of places along the
    /// track they have no need to pass (`keep_apart`) or refuses (`PlanError::TooClose`).
    pub keep_apart: bool,
    /// Keeping pairs apart, where no plan keeps every pair apart, return the plan with the bounds
    /// that fit and the closer pairs flagged (`PairSeparation::below_minimum`) instead of
    /// refusing: for a scheduled re-plan whose commands the fleet flies next, where a refusal
    /// would leave it flying the last week's. A solve that fails for its numbers still fails.
    pub keep_apart_best_effort: bool,
    /// The solver's feasibility and gap tolerances (relative, in scaled units). Tighter than its
    /// default 1e-8 so that the SI residual checks pass with margin on 5000-orbit horizons.
    pub solver_tolerance: f64,
    /// Interior-point iteration limit.
    pub max_iter: u32,
    /// Wall-clock time the solver may iterate [s] (∞ for no limit); past it the solve fails with
    /// status `max_time`. A service sets it to what is left of a request's deadline, so a solve
    /// nobody waits for any more stops and frees the planner.
    pub time_limit_s: f64,
    /// Print the solver's log.
    pub verbose: bool,
}

impl Default for PlannerSettings {
    fn default() -> Self {
        Self {
            solver: Solver::default(),
            max_dynamics_residual_rad: 1e-7,
            max_dynamics_residual_m: 1e-4,
            max_bound_violation: 1e-7,
            settle_tolerance_rad: 1e-6,
            // The canonical LP keeps nobody apart (formations and scenarios default to 1 km).
            min_separation_m: 0.0,
            keep_apart: false,
            keep_apart_best_effort: false,
            solver_tolerance: 1e-10,
            max_iter: 400,
            time_limit_s: f64::INFINITY,
            verbose: false,
        }
    }
}

/// Why a plan could not be made. Input errors name the field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlanError {
    /// Fewer than two satellites.
    #[error("satellites: a formation needs at least 2 satellites (a chief and a member), got {0}")]
    TooFewSatellites(usize),
    /// u_min ≥ u_max or not positive.
    #[error("spacecraft.u_min must satisfy 0 < u_min < u_max, got u_min = {u_min}, u_max = {u_max}")]
    ControlLimits {
        /// Given u_min.
        u_min: f64,
        /// Given u_max.
        u_max: f64,
    },
    /// Δa bounds that exclude zero or are not ordered.
    #[error(
        "planner.da_min_km / planner.da_max_km must satisfy da_min ≤ 0 ≤ da_max and da_min < da_max, got [{da_min_km}, {da_max_km}] km"
    )]
    DaBounds {
        /// Given lower bound [km].
        da_min_km: f64,
        /// Given upper bound [km].
        da_max_km: f64,
    },
    /// w_θ not a positive finite number.
    #[error("planner.w_theta must be a positive finite number, got {0}")]
    WTheta(f64),
    /// Fewer than two nodes.
    #[error("planner.horizon_orbits must be at least 2, got {0}")]
    HorizonTooSmall(usize),
    /// A target or an initial state that is not finite, or lists of the wrong length.
    #[error("satellites[{index}].{field} is invalid: {reason}")]
    Satellite {
        /// 1-based satellite number.
        index: usize,
        /// Offending field.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// The linear coefficients are unusable (no drag, say).
    #[error("orbit: the linearized dynamics are degenerate ({0})")]
    Degenerate(&'static str),
    /// The horizon is shorter than the analytic minimum maneuver time of some pair.
    #[error(
        "planner.horizon_orbits = {horizon_orbits} is shorter than the minimum maneuver time of satellite {satellite}: {minimum_orbits:.1} orbits, so horizon_orbits must be at least {minimum_horizon_orbits}"
    )]
    HorizonShorterThanMinimum {
        /// Requested horizon (nodes).
        horizon_orbits: usize,
        /// 1-based satellite that needs the longest time.
        satellite: usize,
        /// Its analytic minimum maneuver time [orbits].
        minimum_orbits: f64,
        /// The smallest horizon (nodes) that fits it.
        minimum_horizon_orbits: usize,
    },
    /// Two satellites come closer than the minimum separation and the planner could not keep
    /// them apart.
    #[error(
        "satellites {a} and {b} would pass within {separation_km:.3} km of each other at orbit {orbit:.1} (Δa = {da_km:.3} km there), under the minimum separation of {minimum_km:.3} km, and {why}"
    )]
    TooClose {
        /// 1-based satellites.
        a: usize,
        /// The other.
        b: usize,
        /// When [orbits from the start].
        orbit: f64,
        /// Their predicted separation then [km].
        separation_km: f64,
        /// Δa between them then [km].
        da_km: f64,
        /// The minimum [km].
        minimum_km: f64,
        /// Why they could not be kept apart, and what to change.
        why: String,
    },
    /// A carried separation bound that is not one (`FormationProblem::with_separation_bounds`).
    #[error("separation_bounds[{index}] is invalid: {reason}")]
    SeparationBound {
        /// 0-based index in the list.
        index: usize,
        /// What is wrong.
        reason: String,
    },
    /// No assignment of members to slots lets every member reach its slot (slot allocation).
    #[error(
        "satellites: no assignment of the members to the slots lets every member reach its slot within planner.da_min_km / planner.da_max_km"
    )]
    NoSlotAssignment,
    /// A satellite decays below its altitude floor within the horizon even in low drag.
    #[error(
        "altitude_floor_km: satellite {satellite} ends below the floor within the horizon even holding u_min (it flies at least {least_drag_orbits:.1} orbits of drag, the floor allows {budget_orbits:.1} from where it starts); use a shorter horizon_orbits or a lower floor"
    )]
    BelowFloor {
        /// 1-based satellite.
        satellite: usize,
        /// Σ h u_min over the horizon [orbits].
        least_drag_orbits: f64,
        /// Its budget [orbits].
        budget_orbits: f64,
    },
    /// No node of the horizon lets every member hold its target (a minimum-time plan).
    #[error(
        "planner.horizon_orbits = {horizon_orbits} is too short: no node of the horizon lets every member hold its target; use a longer horizon_orbits"
    )]
    NoArrival {
        /// Requested horizon (nodes).
        horizon_orbits: usize,
    },
    /// The solver could not be set up.
    #[error("solver setup failed: {0}")]
    SolverSetup(String),
    /// The solver ended without an optimum.
    #[error("solver ended with status {status} after {iterations} iterations")]
    SolverFailed {
        /// The solver's status.
        status: String,
        /// Iterations run.
        iterations: u32,
    },
    /// The solution breaks the dynamics or bounds beyond tolerance, whatever the solver said.
    #[error(
        "solution rejected: {what} = {value:e} exceeds the tolerance {tolerance:e} (solver status {status})"
    )]
    ResidualTooLarge {
        /// Which residual.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The tolerance.
        tolerance: f64,
        /// The solver's own status.
        status: String,
    },
}

impl PlanError {
    /// The solver status of a `SolverFailed`.
    #[must_use]
    pub fn status(&self) -> Option<&str> {
        match self {
            Self::SolverFailed { status, .. } => Some(status),
            _ => None,
        }
    }

    /// A short stable kind, for machine-readable output.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Self::TooFewSatellites(_)
            | Self::ControlLimits { .. }
            | Self::DaBounds { .. }
            | Self::WTheta(_)
            | Self::HorizonTooSmall(_)
            | Self::Satellite { .. }
            | Self::Degenerate(_)
            | Self::SeparationBound { .. }
            | Self::NoSlotAssignment => "invalid_input",
            Self::HorizonShorterThanMinimum { .. } | Self::NoArrival { .. } | Self::BelowFloor { .. } => {
                "horizon_too_short"
            }
            Self::SolverSetup(_) | Self::SolverFailed { .. } => "solver_failed",
            Self::ResidualTooLarge { .. } => "residual_too_large",
            Self::TooClose { .. } => "too_close",
        }
    }
}

/// A validated planning problem, ready to build and solve.
#[derive(Debug, Clone, PartialEq)]
pub struct FormationProblem {
    req: PlanRequest,
    options: PlanOptions,
    /// Length of each step [orbits of the reference period].
    steps_orbits: Vec<f64>,
    /// Reachable upper bound of u per satellite per step, where it is below u_max (an attitude
    /// that may only be held in eclipse, say).
    u_caps: Option<Vec<Vec<f64>>>,
    /// Canonical unless the minimum-time search built it.
    shape: Shape,
    /// Bounds on relative Δθ that keep pairs apart (none in the canonical LP).
    theta_bounds: Vec<ThetaBound>,
    /// Crossings held fast (none in the canonical LP).
    crossing_gates: Vec<CrossingGate>,
    /// Per satellite (chief first), the most drag Σ h u it may fly above its altitude floor, where
    /// that can bind (see [`floor`]); empty: no floor.
    drag_budgets: Vec<Option<f64>>,
    /// The steps the budgets hold over, from the start ([`Self::with_drag_budgets_until`]).
    budget_steps: usize,
    /// Per satellite (chief first), its k3 scale s_p: its decay is a' = k3 s_p u_p (all 1.0: the
    /// reference spacecraft, the canonical LP).
    k3_scales: Vec<f64>,
}

impl FormationProblem {
    /// Validate a request, including that the horizon covers every pair's analytic minimum time.
    pub fn new(req: PlanRequest) -> Result<Self, PlanError> {
        Self::with_options(req, PlanOptions::default())
    }

    /// Validate a request with options that depart from the canonical problem.
    pub fn with_options(req: PlanRequest, options: PlanOptions) -> Result<Self, PlanError> {
        let problem = Self::unchecked_horizon(req, options)?;
        problem.check_minimum_horizon()?;
        Ok(problem)
    }

    /// Validate a request with options and per-satellite k3 scales (see [`Self::with_k3_scales`]);
    /// the minimum-horizon check uses the scales (a member faster than the reference may fit a
    /// horizon [`Self::with_options`] refuses).
    pub fn with_options_and_k3_scales(
        req: PlanRequest,
        options: PlanOptions,
        k3_scales: Vec<f64>,
    ) -> Result<Self, PlanError> {
        let mut problem = Self::unchecked_horizon(req, options)?;
        problem.k3_scales = problem.validated_k3_scales(k3_scales)?;
        problem.check_minimum_horizon()?;
        Ok(problem)
    }

    /// Give each satellite (chief first) its own k3 scale s_p: its mean decay is a' = k3 s_p u_p
    /// (1.0 the reference spacecraft whose k3 the request's coefficients hold; a ballistic
    /// coefficient 15% above it, 1.15), so a member's relative dynamics are driven by
    /// s_p u_p − s_1 u_1 instead of u_p − u_1. Exact in every solve path; the plan's u stays the
    /// physical drag ratio in [u_min, u_max] and its drag budgets ([`Self::with_drag_budgets`])
    /// stay budgets of Σ h u (compute them from each satellite's own k3 profile, s_p times the
    /// reference's). Every scale must be finite and positive, one per satellite, and each member's
    /// ratio s_p / s_1 must lie strictly within (u_min / u_max, u_max / u_min), or the member
    /// could move its Δa only one way against the chief. When the options enforce the minimum
    /// horizon it is checked again with the scales.
    pub fn with_k3_scales(mut self, k3_scales: Vec<f64>) -> Result<Self, PlanError> {
        self.k3_scales = self.validated_k3_scales(k3_scales)?;
        self.check_minimum_horizon()?;
        Ok(self)
    }

    /// Each satellite's k3 scale, chief first (all 1.0 unless [`Self::with_k3_scales`] set them).
    #[must_use]
    pub fn k3_scales(&self) -> &[f64] {
        &self.k3_scales
    }

    /// The k3 scale of satellite p (0 = chief).
    #[must_use]
    pub fn k3_scale(&self, p: usize) -> f64 {
        self.k3_scales[p]
    }

    /// The reachable rates of change of member j's Δa against the chief (see [`DaRates`]).
    #[must_use]
    pub fn da_rates(&self, j: usize) -> DaRates {
        let r = &self.req;
        DaRates::of(
            &r.coefficients,
            r.u_min,
            r.u_max,
            self.k3_scales[j + 1],
            self.k3_scales[0],
        )
    }

    /// The largest |s_p u_p − s_1 u_1| member j can fly against the chief: max(s_p u_max − s_1
    /// u_min, s_1 u_max − s_p u_min), u_max − u_min exactly for unit scales.
    pub(crate) fn du_span(&self, j: usize) -> f64 {
        let r = &self.req;
        let (sp, s1) = (self.k3_scales[j + 1], self.k3_scales[0]);
        (sp * r.u_max - s1 * r.u_min).max(s1 * r.u_max - sp * r.u_min)
    }

    fn validated_k3_scales(&self, k3_scales: Vec<f64>) -> Result<Vec<f64>, PlanError> {
        let n = self.req.n_satellites;
        if k3_scales.len() != n {
            return Err(PlanError::Satellite {
                index: k3_scales.len(),
                field: "k3_scales",
                reason: format!(
                    "one k3 scale per satellite, chief first: {n}, got {}",
                    k3_scales.len()
                ),
            });
        }
        for (p, &s) in k3_scales.iter().enumerate() {
            if !(s.is_finite() && s > 0.0) {
                return Err(PlanError::Satellite {
                    index: p + 1,
                    field: "k3_scales",
                    reason: format!("must be a positive finite number, got {s}"),
                });
            }
        }
        let (lo, hi) = (self.req.u_min / self.req.u_max, self.req.u_max / self.req.u_min);
        for (p, &s) in k3_scales.iter().enumerate().skip(1) {
            let ratio = s / k3_scales[0];
            if !(ratio > lo && ratio < hi) {
                return Err(PlanError::Satellite {
                    index: p + 1,
                    field: "k3_scales",
                    reason: format!(
                        "its k3 scale {s} is {ratio} times the chief's, outside (u_min/u_max, u_max/u_min) = ({lo}, {hi}): it could move its Δa only one way against the chief"
                    ),
                });
            }
        }
        Ok(k3_scales)
    }

    /// The continuous rest-to-rest minimum maneuver time of member j from its initial Δθ to its
    /// target [orbits], or `None` when it does not start at rest (Δa_1 ≠ 0). A lower bound of
    /// the discrete time; infinite where the Δa bounds forbid the maneuver.
    pub(crate) fn rest_minimum_orbits(&self, j: usize) -> Option<f64> {
        let r = &self.req;
        let (t, x0) = (&r.targets[j], &r.initial[j]);
        if x0.da_m != 0.0 {
            return None; // the rest-to-rest minimum does not apply to a moving start
        }
        let c = &r.coefficients;
        #[allow(clippy::float_cmp)]
        if self.k3_scales[j + 1] == 1.0 && self.k3_scales[0] == 1.0 {
            return Some(
                minimum_maneuver(
                    c,
                    r.u_min,
                    r.u_max,
                    r.da_min_m,
                    r.da_max_m,
                    t.unwrapped_rad() - x0.dtheta_rad,
                )
                .orbits,
            );
        }
        let s = minimum_time_with_rates_s(
            c.k1_rad_per_m_s,
            self.da_rates(j),
            r.da_min_m,
            r.da_max_m,
            x0,
            t.unwrapped_rad(),
        );
        Some(s.map_or(f64::INFINITY, |s| s / c.period_s))
    }

    /// Refuse a horizon shorter than some member's analytic minimum maneuver time (when the
    /// options ask for it).
    fn check_minimum_horizon(&self) -> Result<(), PlanError> {
        if !self.options.enforce_minimum_horizon {
            return Ok(());
        }
        // Lower bound on the horizon: each pair, from rest, needs at least its bang-bang time.
        let mut worst: Option<(usize, f64)> = None;
        for j in 0..self.req.n_satellites - 1 {
            let Some(m) = self.rest_minimum_orbits(j) else {
                continue;
            };
            if worst.is_none_or(|(_, o)| m > o) {
                worst = Some((j + 2, m));
            }
        }
        if let Some((satellite, minimum_orbits)) = worst {
            // N nodes span N − 1 orbits.
            let minimum_horizon_orbits = minimum_orbits.ceil() as usize + 1;
            if self.req.horizon_orbits < minimum_horizon_orbits {
                return Err(PlanError::HorizonShorterThanMinimum {
                    horizon_orbits: self.req.horizon_orbits,
                    satellite,
                    minimum_orbits,
                    minimum_horizon_orbits,
                });
            }
        }
        Ok(())
    }

    /// Validate a request with options, all but the minimum-horizon check.
    fn unchecked_horizon(req: PlanRequest, options: PlanOptions) -> Result<Self, PlanError> {
        let n = req.n_satellites;
        if n < 2 {
            return Err(PlanError::TooFewSatellites(n));
        }
        if !(req.u_min.is_finite() && req.u_max.is_finite() && req.u_min > 0.0 && req.u_min < req.u_max) {
            return Err(PlanError::ControlLimits {
                u_min: req.u_min,
                u_max: req.u_max,
            });
        }
        if !(req.da_min_m.is_finite()
            && req.da_max_m.is_finite()
            && req.da_min_m <= 0.0
            && req.da_max_m >= 0.0
            && req.da_min_m < req.da_max_m)
        {
            return Err(PlanError::DaBounds {
                da_min_km: req.da_min_m / 1e3,
                da_max_km: req.da_max_m / 1e3,
            });
        }
        if !(req.w_theta.is_finite() && req.w_theta > 0.0) {
            return Err(PlanError::WTheta(req.w_theta));
        }
        if req.horizon_orbits < 2 {
            return Err(PlanError::HorizonTooSmall(req.horizon_orbits));
        }
        let c = &req.coefficients;
        if !(c.k1_rad_per_m_s < 0.0
            && c.k3_m_per_s < 0.0
            && c.k1_rad_per_m_s.is_finite()
            && c.k3_m_per_s.is_finite())
        {
            return Err(PlanError::Degenerate("k1 and k3 must be negative and finite"));
        }
        for (what, len) in [("targets", req.targets.len()), ("initial", req.initial.len())] {
            if len != n - 1 {
                return Err(PlanError::Satellite {
                    index: n,
                    field: if what == "targets" { "dtheta_f" } else { "initial" },
                    reason: format!("{what} lists {len} members for {} members", n - 1),
                });
            }
        }
        for (j, (t, x0)) in req.targets.iter().zip(&req.initial).enumerate() {
            if !t.dtheta_f_rad.is_finite() {
                return Err(PlanError::Satellite {
                    index: j + 2,
                    field: "dtheta_f",
                    reason: "not a finite number".into(),
                });
            }
            if !(x0.dtheta_rad.is_finite() && x0.da_m.is_finite()) {
                return Err(PlanError::Satellite {
                    index: j + 2,
                    field: "initial",
                    reason: "not a finite relative state".into(),
                });
            }
            if x0.da_m < req.da_min_m || x0.da_m > req.da_max_m {
                return Err(PlanError::Satellite {
                    index: j + 2,
                    field: "initial",
                    reason: format!("Δa = {:.3} km is outside the Δa bounds", x0.da_m / 1e3),
                });
            }
        }
        let steps_orbits = options.time_grid.steps(req.horizon_orbits - 1);
        Ok(Self {
            req,
            options,
            steps_orbits,
            u_caps: None,
            shape: Shape::default(),
            theta_bounds: Vec::new(),
            crossing_gates: Vec::new(),
            drag_budgets: Vec::new(),
            budget_steps: usize::MAX,
            k3_scales: vec![1.0; n],
        })
    }

    /// This problem cut after its first `steps` steps (nodes 0..=steps), with `shape`. The
    /// request's horizon follows; the minimum-horizon check does not apply (the search asks
    /// exactly whether the cut horizon is long enough).
    pub(crate) fn cut(&self, steps: usize, shape: Shape) -> Self {
        let steps = steps.clamp(1, self.steps_orbits.len());
        let mut req = self.req.clone();
        req.horizon_orbits = steps + 1;
        Self {
            req,
            options: PlanOptions {
                enforce_minimum_horizon: false,
                objective: Objective::L1,
                ..self.options
            },
            steps_orbits: self.steps_orbits[..steps].to_vec(),
            u_caps: self
                .u_caps
                .as_ref()
                .map(|c| c.iter().map(|row| row[..steps].to_vec()).collect()),
            shape,
            theta_bounds: self.theta_bounds.clone(),
            // A gate whose window the cut ends within cannot close: only whole windows stay.
            crossing_gates: self
                .crossing_gates
                .iter()
                .copied()
                .filter(|g| g.to_node < steps)
                .collect(),
            // The steps cut off within the budgets' span still fly at least u_min: what is left of
            // each budget for the first `steps` (negative: the cut LP is infeasible, as the whole
            // one would be).
            drag_budgets: {
                let span = self.budget_steps();
                let tail: f64 = self.steps_orbits[steps.min(span)..span].iter().sum::<f64>() * self.req.u_min;
                self.drag_budgets.iter().map(|b| b.map(|b| b - tail)).collect()
            },
            budget_steps: self.budget_steps.min(steps),
            k3_scales: self.k3_scales.clone(),
        }
    }

    /// The bounds on relative Δθ.
    pub(crate) fn theta_bounds(&self) -> &[ThetaBound] {
        &self.theta_bounds
    }

    /// Whether some bound couples two members or holds a crossing fast (rows the structured
    /// method does not take).
    pub(crate) fn bounds_couple_members(&self) -> bool {
        self.theta_bounds.iter().any(|b| b.a != 1) || !self.crossing_gates.is_empty()
    }

    /// The crossings held fast.
    pub(crate) fn crossing_gates(&self) -> &[CrossingGate] {
        &self.crossing_gates
    }

    /// This problem with more crossings held fast.
    pub(crate) fn with_crossing_gates(&self, more: &[CrossingGate]) -> Self {
        let mut p = self.clone();
        p.crossing_gates.extend_from_slice(more);
        p
    }

    /// This problem with `more` bounds, each left out where one it has already implies it, and
    /// replacing those it implies: the feasible set is the same, without rows that cannot bind.
    pub(crate) fn with_theta_bounds(&self, more: &[ThetaBound]) -> Self {
        let mut p = self.clone();
        for b in more {
            if p.theta_bounds.iter().any(|kept| kept.implies(b)) {
                continue;
            }
            p.theta_bounds.retain(|kept| !b.implies(kept));
            p.theta_bounds.push(*b);
        }
        p
    }

    /// Whether the bounds already held imply `bound`.
    pub(crate) fn theta_bounds_imply(&self, bound: &ThetaBound) -> bool {
        self.theta_bounds.iter().any(|kept| kept.implies(bound))
    }

    /// This problem without bounds on relative Δθ or crossings held fast.
    pub(crate) fn without_theta_bounds(&self) -> Self {
        let mut p = self.clone();
        p.theta_bounds.clear();
        p.crossing_gates.clear();
        p
    }

    /// This problem holding pairs' relative Δθ within `bounds` from its first step: a previous
    /// plan's `Plan::separation_bounds`, carried into the re-plan so that a pair the planner held
    /// back stays held back (`PlannerSettings::keep_apart` then adds what the new start needs).
    /// A bound the start already breaks (the pair is past it: the satellites did not fly the plan
    /// that made it exactly), or that the pair's targets lie outside (they changed), cannot hold
    /// and is left out; those are returned beside the problem.
    ///
    /// # Errors
    /// `PlanError::SeparationBound` for a bound naming no pair of this problem (1 ≤ a < b ≤ n)
    /// or with an empty or NaN range.
    pub fn with_separation_bounds(
        &self,
        bounds: &[ThetaBound],
    ) -> Result<(Self, Vec<ThetaBound>), PlanError> {
        let n = self.req.n_satellites;
        let mut kept = Vec::new();
        let mut broken = Vec::new();
        for (index, b) in bounds.iter().enumerate() {
            let bad = |reason: String| PlanError::SeparationBound { index, reason };
            if !(1 <= b.a && b.a < b.b && b.b <= n) {
                return Err(bad(format!(
                    "satellites {} and {} are not a pair of this formation's {n} (1 ≤ a < b ≤ {n})",
                    b.a, b.b
                )));
            }
            if b.lower_rad.is_nan() || b.upper_rad.is_nan() || b.lower_rad >= b.upper_rad {
                return Err(bad(format!(
                    "the range [{}, {}] rad is empty",
                    b.lower_rad, b.upper_rad
                )));
            }
            if !self.req.separation_bound_can_hold(b) {
                broken.push(*b);
            } else {
                kept.push(*b);
            }
        }
        Ok((self.with_theta_bounds(&kept), broken))
    }

    /// How this LP departs from the canonical one.
    pub(crate) fn shape(&self) -> Shape {
        self.shape
    }

    /// Cap u per satellite (chief first) per step at what the satellite can fly: the LP's upper
    /// bound of u_{p,k} becomes min(u_max, caps[p][k]). Every cap must lie in [u_min, u_max].
    pub fn with_u_caps(mut self, caps: Vec<Vec<f64>>) -> Result<Self, PlanError> {
        let (n, steps) = (self.req.n_satellites, self.steps_orbits.len());
        if caps.len() != n || caps.iter().any(|c| c.len() != steps) {
            return Err(PlanError::Satellite {
                index: caps.len(),
                field: "u_caps",
                reason: format!("caps must be {n} satellites × {steps} steps"),
            });
        }
        for (p, row) in caps.iter().enumerate() {
            if let Some(k) = row
                .iter()
                .position(|&c| !(c.is_finite() && c >= self.req.u_min && c <= self.req.u_max))
            {
                return Err(PlanError::Satellite {
                    index: p + 1,
                    field: "u_caps",
                    reason: format!("step {}: cap {} is outside [u_min, u_max]", k + 1, row[k]),
                });
            }
        }
        self.u_caps = Some(caps);
        Ok(self)
    }

    /// Hold each satellite (chief first) above its altitude floor: `budgets[p]` is the most drag
    /// Σ_k h_k u_{p,k} [orbits at u = 1] it may fly ([`floor::drag_budget_orbits`]; infinite:
    /// no floor). A budget the satellite cannot exceed even at its upper bounds adds nothing; one
    /// it exceeds even at u_min is refused.
    pub fn with_drag_budgets(self, budgets: Vec<f64>) -> Result<Self, PlanError> {
        let steps = self.steps_orbits.len();
        self.with_drag_budgets_until(budgets, steps)
    }

    /// [`Self::with_drag_budgets`] over the first `steps` steps only: Σ_{k < steps} h_k u_{p,k} ≤
    /// B_p, the floor held until the end of step `steps` (where a maneuver ends, when the
    /// satellites reach the floor later whatever they fly: mean a only falls, so a satellite
    /// above the floor there was above it before).
    pub fn with_drag_budgets_until(mut self, budgets: Vec<f64>, steps: usize) -> Result<Self, PlanError> {
        let n = self.req.n_satellites;
        let steps = steps.clamp(1, self.steps_orbits.len());
        if budgets.len() != n {
            return Err(PlanError::Satellite {
                index: budgets.len(),
                field: "drag_budgets",
                reason: format!("one budget per satellite: {n}"),
            });
        }
        let h = &self.steps_orbits[..steps];
        let mut rows = Vec::with_capacity(n);
        for (p, &b) in budgets.iter().enumerate() {
            if b.is_nan() || b < 0.0 {
                return Err(PlanError::Satellite {
                    index: p + 1,
                    field: "drag_budgets",
                    reason: format!("must be ≥ 0, got {b}"),
                });
            }
            let least: f64 = h.iter().map(|hk| hk * self.req.u_min).sum();
            if least > b {
                return Err(PlanError::BelowFloor {
                    satellite: p + 1,
                    least_drag_orbits: least,
                    budget_orbits: b,
                });
            }
            let most: f64 = h.iter().enumerate().map(|(k, hk)| hk * self.u_upper(p, k)).sum();
            rows.push((most > b).then_some(b));
        }
        self.drag_budgets = if rows.iter().any(Option::is_some) {
            rows
        } else {
            Vec::new()
        };
        self.budget_steps = steps;
        Ok(self)
    }

    /// [`Self::with_drag_budgets`] where u_min alone stays within every budget over the whole
    /// horizon; else [`Self::with_drag_budgets_until`] the last step where it still does (the
    /// floor held as long as any plan can hold it: past there LOW drag alone takes a satellite
    /// below it, whatever is commanded), at least one step. A re-planning loop's floor.
    pub fn with_drag_budgets_where_reachable(self, budgets: Vec<f64>) -> Result<Self, PlanError> {
        let least = budgets.iter().copied().fold(f64::INFINITY, f64::min);
        let mut spent = 0.0;
        let mut steps = 0;
        for hk in &self.steps_orbits {
            spent += hk * self.req.u_min;
            if spent > least {
                break;
            }
            steps += 1;
        }
        let all = self.steps_orbits.len();
        self.with_drag_budgets_until(budgets, steps.clamp(1, all))
    }

    /// The drag budgets that can bind (see [`Self::with_drag_budgets`]), per satellite.
    #[must_use]
    pub fn drag_budgets(&self) -> &[Option<f64>] {
        &self.drag_budgets
    }

    /// This problem without its altitude floor.
    pub(crate) fn without_drag_budgets(&self) -> Self {
        Self {
            drag_budgets: Vec::new(),
            ..self.clone()
        }
    }

    /// The steps the budgets hold over, from the start (all of them unless
    /// [`Self::with_drag_budgets_until`] said fewer).
    #[must_use]
    pub fn budget_steps(&self) -> usize {
        self.budget_steps.min(self.steps_orbits.len())
    }

    /// Each satellite's drag Σ h u [orbits] over the steps its budget holds over, from `u`
    /// (chief first, one row per satellite).
    #[must_use]
    pub fn budgeted_drag_orbits(&self, u: &[Vec<f64>]) -> Vec<f64> {
        let span = self.budget_steps();
        u.iter()
            .map(|row| {
                row.iter()
                    .zip(&self.steps_orbits[..span])
                    .map(|(u, h)| u * h)
                    .sum()
            })
            .collect()
    }

    /// Whether each satellite's drag over the budgets' steps (chief first) is within its
    /// budget, to the LP's relative tolerance of a row (1e-9 of the budget: far inside the
    /// plan's 1e-6 bound check).
    pub(crate) fn keeps_drag_budgets(&self, u: &[Vec<f64>]) -> bool {
        self.drag_budgets
            .iter()
            .zip(self.budgeted_drag_orbits(u))
            .all(|(b, d)| b.is_none_or(|b| d <= b * (1.0 + 1e-9)))
    }

    /// The satellites (1-based) whose drag over the budgets' steps reaches their budget (to
    /// 1e-6 of it).
    pub(crate) fn spent_drag_budgets(&self, u: &[Vec<f64>]) -> Vec<usize> {
        let drag_orbits = self.budgeted_drag_orbits(u);
        self.drag_budgets
            .iter()
            .zip(&drag_orbits)
            .enumerate()
            .filter(|(_, (b, d))| b.is_some_and(|b| **d >= b * (1.0 - 1e-6)))
            .map(|(p, _)| p + 1)
            .collect()
    }

    /// The upper bound of u of satellite p (0 = chief) at step k.
    #[must_use]
    pub fn u_upper(&self, p: usize, k: usize) -> f64 {
        self.u_caps.as_ref().map_or(self.req.u_max, |c| c[p][k])
    }

    /// The options.
    #[must_use]
    pub fn options(&self) -> &PlanOptions {
        &self.options
    }

    /// Step lengths [orbits].
    #[must_use]
    pub fn steps_orbits(&self) -> &[f64] {
        &self.steps_orbits
    }

    /// The validated request.
    #[must_use]
    pub fn request(&self) -> &PlanRequest {
        &self.req
    }

    /// Index layout of the canonical LP.
    #[must_use]
    pub fn layout(&self) -> Layout {
        Layout {
            n_satellites: self.req.n_satellites,
            n_nodes: self.steps_orbits.len() + 1,
        }
    }

    /// The canonical LP in SI units.
    #[must_use]
    pub fn linear_program(&self) -> LinearProgram {
        let r = &self.req;
        let lay = self.layout();
        let (n, nn) = (lay.n_satellites, lay.n_nodes);
        let steps = nn - 1;
        let c = &r.coefficients;
        let zoh = |s: usize| step_coefficients(c, self.steps_orbits[s]);
        let mut lp = LinearProgram::default();
        for p in 0..n {
            for k in 0..steps {
                let idx = lp.add_var(
                    format!("u_{}_{}", p + 1, k + 1),
                    self.shape.u_weight() * self.steps_orbits[k],
                    r.u_min,
                    self.u_upper(p, k),
                );
                debug_assert_eq!(idx, lay.u(p, k));
            }
        }
        for j in 0..n - 1 {
            let star = r.targets[j].unwrapped_rad();
            for k in 1..nn {
                let last = k == nn - 1;
                let arrived = self.shape.arrived(k);
                let (alo, ahi) = if last || arrived {
                    (0.0, 0.0)
                } else {
                    (r.da_min_m, r.da_max_m)
                };
                let band = self.shape.arrival_tolerance_rad;
                let (tlo, thi) = if arrived {
                    (star - band, star + band)
                } else {
                    (f64::NEG_INFINITY, f64::INFINITY)
                };
                let i_th = lp.add_var(format!("th_{}_{}", j + 2, k + 1), 0.0, tlo, thi);
                let i_da = lp.add_var(format!("da_{}_{}", j + 2, k + 1), 0.0, alo, ahi);
                // Each node stands for the step that reaches it (1 orbit on the canonical grid).
                let i_t = lp.add_var(
                    format!("t_{}_{}", j + 2, k + 1),
                    self.shape
                        .theta_weight(r.w_theta, self.steps_orbits[k - 1], k, nn),
                    f64::NEG_INFINITY,
                    f64::INFINITY,
                );
                debug_assert_eq!(
                    (i_th, i_da, i_t),
                    (lay.theta(j, k), lay.da(j, k), lay.slack(j, k))
                );
            }
        }
        for (j, (target, x0)) in r.targets.iter().zip(&r.initial).enumerate() {
            let star = target.unwrapped_rad();
            if self.shape.theta_cost == ThetaCost::EveryNode {
                lp.cost_constant += r.w_theta * (x0.dtheta_rad - star).abs();
            }
            // Each satellite's own k3: the relative control is s_p u_p − s_1 u_1.
            let (sp, s1) = (self.k3_scales[j + 1], self.k3_scales[0]);
            for s in 0..steps {
                let (k1t, k3t, ct) = zoh(s);
                let (up, u1) = (lay.u(j + 1, s), lay.u(0, s));
                // Δθ_{s+1} − Δθ_s − k1T Δa_s − cθ (s_p u_p − s_1 u_1) = 0, node 1 moved to the RHS.
                let mut row_th = vec![(lay.theta(j, s + 1), 1.0), (up, -ct * sp), (u1, ct * s1)];
                let mut row_da = vec![(lay.da(j, s + 1), 1.0), (up, -k3t * sp), (u1, k3t * s1)];
                let (rhs_th, rhs_da) = if s == 0 {
                    (x0.dtheta_rad + k1t * x0.da_m, x0.da_m)
                } else {
                    row_th.extend([(lay.theta(j, s), -1.0), (lay.da(j, s), -k1t)]);
                    row_da.push((lay.da(j, s), -1.0));
                    (0.0, 0.0)
                };
                lp.add_eq(format!("dth_{}_{}", j + 2, s + 1), row_th, rhs_th);
                lp.add_eq(format!("dda_{}_{}", j + 2, s + 1), row_da, rhs_da);
            }
            for k in 1..nn {
                let (th, sl) = (lay.theta(j, k), lay.slack(j, k));
                lp.add_le(
                    format!("absp_{}_{}", j + 2, k + 1),
                    vec![(th, 1.0), (sl, -1.0)],
                    star,
                );
                lp.add_le(
                    format!("absm_{}_{}", j + 2, k + 1),
                    vec![(th, -1.0), (sl, -1.0)],
                    -star,
                );
            }
        }
        // The altitude floor: one row of each satellite's drag over the budgets' steps.
        for (p, b) in self.drag_budgets.iter().enumerate() {
            if let Some(b) = *b {
                let row = (0..self.budget_steps())
                    .map(|k| (lay.u(p, k), self.steps_orbits[k]))
                    .collect();
                lp.add_le(format!("floor_{}", p + 1), row, b);
            }
        }
        // Crossings held fast: rows on relative Δθ at the window's ends, on relative Δa over it.
        for (i, g) in self.crossing_gates.iter().enumerate() {
            let pair = |k: usize, of: &dyn Fn(usize, usize) -> usize| {
                let mut row = vec![(of(g.b - 2, k), 1.0)];
                if g.a != 1 {
                    row.push((of(g.a - 2, k), -1.0));
                }
                row
            };
            let neg = |row: Vec<(usize, f64)>| row.into_iter().map(|(v, c)| (v, -c)).collect::<Vec<_>>();
            let theta = |j: usize, k: usize| lay.theta(j, k);
            let da = |j: usize, k: usize| lay.da(j, k);
            let (before, after) = (pair(g.from_node, &theta), pair(g.to_node, &theta));
            // (A departure has no before: its bound is infinite.)
            let has_before = g.theta_before_rad.is_finite();
            if g.rising {
                if has_before {
                    lp.add_le(format!("gate_in_{i}"), before, g.theta_before_rad);
                }
                lp.add_le(format!("gate_out_{i}"), neg(after), -g.theta_after_rad);
            } else {
                if has_before {
                    lp.add_le(format!("gate_in_{i}"), neg(before), -g.theta_before_rad);
                }
                lp.add_le(format!("gate_out_{i}"), after, g.theta_after_rad);
            }
            // da_sign (Δa_b − Δa_a) ≥ da_min.
            for k in g.from_node..=g.to_node {
                let row = pair(k, &da)
                    .into_iter()
                    .map(|(v, c)| (v, -g.da_sign * c))
                    .collect();
                lp.add_le(format!("gate_da_{i}_{k}"), row, -g.da_min_m);
            }
        }
        // Bounds on relative Δθ: on the variable against the chief, two rows between members.
        for tb in &self.theta_bounds {
            for k in tb.from_node.max(1)..nn {
                let ib = lay.theta(tb.b - 2, k);
                if tb.a == 1 {
                    lp.lower[ib] = lp.lower[ib].max(tb.lower_rad);
                    lp.upper[ib] = lp.upper[ib].min(tb.upper_rad);
                    continue;
                }
                let ia = lay.theta(tb.a - 2, k);
                if tb.upper_rad.is_finite() {
                    lp.add_le(
                        format!("apart_hi_{}_{}_{}", tb.a, tb.b, k + 1),
                        vec![(ib, 1.0), (ia, -1.0)],
                        tb.upper_rad,
                    );
                }
                if tb.lower_rad.is_finite() {
                    lp.add_le(
                        format!("apart_lo_{}_{}_{}", tb.a, tb.b, k + 1),
                        vec![(ib, -1.0), (ia, 1.0)],
                        -tb.lower_rad,
                    );
                }
            }
        }
        lp
    }

    /// The LP handed to clarabel: the canonical LP plus bounds that the canonical constraints
    /// already imply, which leave its optimum unchanged but give the interior-point method no
    /// free or loosely bounded variables (it converged in ~40% fewer iterations on 20 satellites):
    /// - |Δa_k − Δa_1| ≤ r (k − 1) and |Δa_k| ≤ r (N − k), with r = |k3| T Δu_max the largest
    ///   change per orbit, since Δa_N = 0 (Δu_max = u_max − u_min, or with k3 scales the larger
    ///   of s_p u_max − s_1 u_min and s_1 u_max − s_p u_min);
    /// - |Δθ_k − Δθ_1| ≤ (|k1| T A + ½ |k1 k3| T² Δu_max) (k − 1), A the larger Δa bound;
    /// - 0 ≤ t_k ≤ |Δθ_1 − Δθ*| + that bound, which no optimal t exceeds.
    #[must_use]
    pub fn solver_program(&self) -> LinearProgram {
        let mut lp = self.linear_program();
        let r = &self.req;
        let lay = self.layout();
        let nn = lay.n_nodes;
        let c = &r.coefficients;
        let amax = r.da_max_m.abs().max(r.da_min_m.abs());
        for (j, (target, x0)) in r.targets.iter().zip(&r.initial).enumerate() {
            let span = self.du_span(j);
            // Largest |ΔΔa| and |ΔΔθ| over each step.
            let ramp: Vec<f64> = (0..nn - 1)
                .map(|s| step_coefficients(c, self.steps_orbits[s]).1.abs() * span)
                .collect();
            let dth: Vec<f64> = (0..nn - 1)
                .map(|s| {
                    let (k1t, _, ct) = step_coefficients(c, self.steps_orbits[s]);
                    k1t.abs() * amax + ct.abs() * span
                })
                .collect();
            let mut to_end = vec![0.0; nn];
            for k in (0..nn - 1).rev() {
                to_end[k] = to_end[k + 1] + ramp[k];
            }
            let (mut from_start, mut b) = (0.0, 0.0);
            for k in 1..nn {
                from_start += ramp[k - 1];
                b += dth[k - 1];
                if k < nn - 1 {
                    let i = lay.da(j, k);
                    lp.lower[i] = lp.lower[i].max(-to_end[k]).max(x0.da_m - from_start);
                    lp.upper[i] = lp.upper[i].min(to_end[k]).min(x0.da_m + from_start);
                }
                let th = lay.theta(j, k);
                lp.lower[th] = lp.lower[th].max(x0.dtheta_rad - b);
                lp.upper[th] = lp.upper[th].min(x0.dtheta_rad + b);
                lp.lower[lay.slack(j, k)] = 0.0;
                lp.upper[lay.slack(j, k)] = (x0.dtheta_rad - target.unwrapped_rad()).abs() + b;
            }
        }
        lp
    }

    /// The canonical LP as free-MPS text.
    #[must_use]
    pub fn to_free_mps(&self, name: &str) -> String {
        self.linear_program().to_free_mps(name)
    }

    /// Solve with the solver `settings` names and check the solution in SI. A minimum-time
    /// objective (`PlanOptions::objective`) solves a sequence of LPs (`min_time`).
    pub fn solve(&self, settings: &PlannerSettings) -> Result<Plan, PlanError> {
        keep_apart::solve(self, settings, |p, s| match p.options.objective {
            Objective::L1 => solve::solve(p, s),
            Objective::MinTime => min_time::solve(p, s),
        })
    }

    /// `solve`, starting the structured method from `warm`: a previous solve's point of the same
    /// formation and the orbits elapsed since that plan's start (the receding-horizon loop). The
    /// optimum is the cold solve's; a warm start that fails is retried cold. Also returns the point
    /// to start the next re-plan from (`None` when clarabel answered). Keeping pairs apart
    /// (`PlannerSettings::keep_apart`) solves LPs of other shapes: `solve`, with nothing kept.
    pub fn solve_warm(
        &self,
        settings: &PlannerSettings,
        warm: Option<(&WarmStart, f64)>,
    ) -> Result<(Plan, Option<WarmStart>), PlanError> {
        if settings.keep_apart && settings.min_separation_m > 0.0 {
            return self.solve(settings).map(|plan| (plan, None));
        }
        match self.options.objective {
            Objective::L1 => solve::solve_warm(self, settings, warm),
            // The search solves LPs of other shapes: nothing to start from or keep.
            Objective::MinTime => min_time::solve(self, settings).map(|plan| (plan, None)),
        }
    }

    /// Solve with the structured interior-point method only, without the clarabel fallback (for
    /// tests and benchmarks that must know which solver answered).
    pub fn solve_structured(&self, settings: &PlannerSettings) -> Result<Plan, PlanError> {
        solve::solve_structured(self, settings)
    }
}

/// Exact zero-order-hold coefficients of a step of `orbits` reference periods: (k1 h, k3 h, ½ k1 k3 h²).
#[must_use]
pub fn step_coefficients(c: &LinearCoefficients, orbits: f64) -> (f64, f64, f64) {
    let h = orbits * c.period_s;
    (
        c.k1_rad_per_m_s * h,
        c.k3_m_per_s * h,
        0.5 * c.k1_rad_per_m_s * c.k3_m_per_s * h * h,
    )
}

impl Plan {
    /// The k3 scale of satellite p (0 = chief) the plan was made with (1.0 unless set).
    #[must_use]
    pub fn k3_scale(&self, p: usize) -> f64 {
        self.k3_scales.get(p).copied().unwrap_or(1.0)
    }

    /// The relative control s_p u_p − s_1 u_1 of member j at step k (u_p − u_1 for unit scales).
    #[must_use]
    pub fn relative_control(&self, j: usize, k: usize) -> f64 {
        self.k3_scale(j + 1) * self.u[j + 1][k] - self.k3_scale(0) * self.u[0][k]
    }

    /// ΔΩ of each member at each node [rad], from its initial ΔΩ. ΔΩ follows from Δa through k2
    /// with the same zero-order hold the LP uses for Δθ: over a step of h seconds,
    /// ΔΩ_{k+1} = ΔΩ_k + k2 h Δa_k + ½ k2 k3 h² (s_p u_p − s_1 u_1)_k.
    #[must_use]
    pub fn predicted_draan_rad(&self, c: &LinearCoefficients, initial_draan_rad: &[f64]) -> Vec<Vec<f64>> {
        let (k2, k3) = (c.k2_rad_per_m_s, c.k3_m_per_s);
        self.da_m
            .iter()
            .zip(initial_draan_rad)
            .enumerate()
            .map(|(j, (da, &om0))| {
                let mut om = om0;
                let mut out = Vec::with_capacity(da.len());
                out.push(om);
                for (k, da_k) in da.iter().take(da.len().saturating_sub(1)).enumerate() {
                    let h = (self.node_orbits[k + 1] - self.node_orbits[k]) * self.period_s;
                    let du = self.relative_control(j, k);
                    om += k2 * h * da_k + 0.5 * k2 * k3 * h * h * du;
                    out.push(om);
                }
                out
            })
            .collect()
    }
}

/// Where each variable of the canonical LP lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// Satellites n.
    pub n_satellites: usize,
    /// Nodes N.
    pub n_nodes: usize,
}

impl Layout {
    /// u of satellite p (0-based, 0 = chief) at step k (0-based).
    #[must_use]
    pub fn u(&self, p: usize, k: usize) -> usize {
        p * (self.n_nodes - 1) + k
    }
    fn pair_base(&self, j: usize, k: usize) -> usize {
        debug_assert!(k >= 1);
        self.n_satellites * (self.n_nodes - 1) + 3 * (j * (self.n_nodes - 1) + (k - 1))
    }
    /// Δθ of pair j (0-based, satellite j + 2) at node k (0-based, k ≥ 1).
    #[must_use]
    pub fn theta(&self, j: usize, k: usize) -> usize {
        self.pair_base(j, k)
    }
    /// Δa of pair j at node k ≥ 1.
    #[must_use]
    pub fn da(&self, j: usize, k: usize) -> usize {
        self.pair_base(j, k) + 1
    }
    /// Epigraph variable of |Δθ − Δθ*| of pair j at node k ≥ 1.
    #[must_use]
    pub fn slack(&self, j: usize, k: usize) -> usize {
        self.pair_base(j, k) + 2
    }
}
