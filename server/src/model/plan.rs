//! Plans: what the planner was given (the input snapshot) and what it answered, stored once and
//! never changed.

use serde::{Deserialize, Serialize};

use super::Epoch;
use super::formation::PlanObjective;

/// Whether the planner's upper bound of u was capped orbit by orbit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum UCaps {
    /// u_max throughout (and in plans stored before caps existed).
    #[default]
    Uncapped,
    /// At what each orbit's eclipse allows (HIGH_DRAG in eclipse only).
    EclipseOnly,
}

super::named_enum!(UCaps {
    Uncapped => "none",
    EclipseOnly => "eclipse_only",
});

/// A member's relative state at the plan's epoch and its target.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InitialState {
    /// The member satellite.
    pub satellite_id: i64,
    /// Δθ unwrapped [deg].
    pub dtheta_deg: f64,
    /// Δa [m].
    pub da_m: f64,
    /// ΔΩ [deg].
    pub draan_deg: f64,
    /// Δθ* = Δθ_f + 360° ℓ [deg].
    pub target_dtheta_deg: f64,
}

/// A satellite's state at the plan's start: its latest tracking carried forward with the attitude
/// it flew since.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CarriedState {
    /// The satellite.
    pub satellite_id: i64,
    /// The tracking record carried.
    pub tracking_record_id: i64,
    /// Its epoch.
    pub tracking_epoch: Epoch,
    /// Its age when the plan was made (service clock) [s].
    pub tracking_age_s: f64,
    /// Mean a at the plan's start [m].
    pub a_m: f64,
    /// Mean e.
    pub e: f64,
    /// Mean i [deg].
    pub inclination_deg: f64,
    /// Mean Ω [deg].
    pub raan_deg: f64,
    /// Mean argument of latitude [deg].
    pub arg_latitude_deg: f64,
    /// Mean argument of perigee [deg], advanced at its J2 rate (when the tracking has it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub argp_deg: Option<f64>,
    /// What it was carried with: the exported command plans whose commands covered the interval,
    /// the rest at the formation's default attitude.
    pub flown_command_plan_ids: Vec<i64>,
    /// The effective density at the start [kg/m³]: the density with which the paper's k3 is the
    /// decay the high-fidelity propagator flies.
    pub effective_density_kg_m3: f64,
    /// ȧ at u = 1 there [m/s] (negative); the command plan's week carries from it. With a
    /// `drag_factor`, the model's k3 times it (and `effective_density_kg_m3` with it).
    pub k3_m_per_s: f64,
    /// The satellite's drag factor the carry and its k3 were scaled by: its latest drag estimate,
    /// when recent at the start (absent: the model's decay, f = 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_factor: Option<crate::model::drag::DragFactorUsed>,
    /// The fitted mean a the carry started from instead of the record's own: the latest drag
    /// estimate's curve at the record's epoch (absent: the record's a).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fitted_a: Option<crate::model::drag::FittedA>,
}

/// What the plan was computed from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanInput {
    /// The plan's start: every satellite was carried to it (plans made before plans started
    /// "now" start at their latest tracking epoch).
    pub epoch: Epoch,
    /// Each satellite's tracking and its state carried to the start (empty in plans made before
    /// the carry existed).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub carried: Vec<CarriedState>,
    /// How the start was asked for: `now`, `next_command_window` or the instant given (absent
    /// in plans made before plans started now).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub requested_start: Option<String>,
    /// The plan was made although some tracking was older than the limit.
    #[serde(default)]
    pub accepted_stale_tracking: bool,
    /// What the plan minimized (plans made before there was a choice minimized the paper's cost).
    #[serde(default)]
    pub objective: PlanObjective,
    /// The closest approach it was held to [km] (absent in plans made before there was one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_separation_km: Option<f64>,
    /// Whether it was held to it (off: flagged only).
    #[serde(default)]
    pub keep_apart: bool,
    /// The chief's tracking record.
    pub chief_tracking_record_id: i64,
    /// The members' tracking records, in member order.
    pub tracking_record_ids: Vec<i64>,
    /// The chief's mean altitude the dynamics were linearized about [km].
    pub reference_altitude_km: f64,
    /// Its mean inclination [deg].
    pub reference_inclination_deg: f64,
    /// The density of the linear model there [kg/m³]: the effective density (the propagator's
    /// decay on the paper's k3) in plans that carry states, Vallado's table in older ones.
    pub density_kg_m3: f64,
    /// Each member's relative state.
    pub initial: Vec<InitialState>,
    /// Whether u was capped per orbit.
    #[serde(default)]
    pub u_caps: UCaps,
    /// The lowest cap [u] when capped.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lowest_u_cap: Option<f64>,
}

/// A pair's closest predicted approach over a plan: √(max(|Δa| − ε, 0)² + max(c − 2ε, 0)²), c the
/// chord of the along-track angle Δθ + ΔΩ cos i and ε = a|Δe| (their eccentricity vectors'
/// difference), with the cross-track term at its zero (it vanishes twice an orbit for equal
/// inclinations), counted once the pair has been farther apart than the formation's
/// `min_separation_km`; beside it, the separation with the orbit's phase counted (`expected_km`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeparationResult {
    /// One satellite.
    pub satellite_id: i64,
    /// The other.
    pub other_satellite_id: i64,
    /// Their least predicted separation [km].
    pub min_separation_km: f64,
    /// When [orbits from the start].
    pub at_orbits: f64,
    /// When.
    pub at: Epoch,
    /// Δa between them then [m].
    pub da_m: f64,
    /// The approach is a crossing (same place along the track: Δa alone separates them).
    pub crossing: bool,
    /// Closer than the formation's `min_separation_km`.
    pub below_minimum: bool,
    /// a|Δe| between them at the plan's start [m] (0 in plans made before it was counted).
    #[serde(default)]
    pub eccentricity_m: f64,
    /// The separation then with the orbit's phase counted [km] (`PairSeparation::
    /// expected_separation_m`): a prediction reported beside the bound the planner keeps, not
    /// kept itself. Absent in plans made before it was reported.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub expected_km: Option<f64>,
}

/// A bound the planner held a pair's relative Δθ within to keep it apart (`keep_apart`): the pair
/// stays short of a place along the track it has no need to pass. Δθ is unwrapped, so a bound is
/// the same place from plan to plan, and each re-plan of the formation starts from its last
/// plan's bounds (a pair held back stays held back while that plan's commands fly).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeparationBound {
    /// One satellite.
    pub satellite_id: i64,
    /// The other (after the first in the formation's order).
    pub other_satellite_id: i64,
    /// Least Δθ(other) − Δθ(satellite) [deg], unwrapped; absent for none.
    pub dtheta_min_deg: Option<f64>,
    /// Greatest [deg]; absent for none.
    pub dtheta_max_deg: Option<f64>,
    /// When it starts to hold (a pair deployed together is held out of the other's place once
    /// the plan has taken it out); absent: from the plan's first step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub holds_from: Option<Epoch>,
    /// The plan it was carried from; absent for a bound this plan added.
    pub carried_from_plan_id: Option<i64>,
    /// For a carried bound this plan could not keep: why.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dropped_because: Option<String>,
}

/// A crossing a pair's targets need, held fast (`keep_apart`): the pair passes the other's place
/// along the track within a window, at least the minimum separation of Δa apart throughout
/// (at a crossing Δa alone separates them). A pair deployed together leaves its shared place the
/// same way.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CrossingGate {
    /// One satellite.
    pub satellite_id: i64,
    /// The other.
    pub other_satellite_id: i64,
    /// The window's start.
    pub from: Epoch,
    /// Its end.
    pub to: Epoch,
    /// The least |Δa| between them over it [m].
    pub min_abs_da_m: f64,
}

/// A minimum-time plan's search, and the paper's plan of the same problem beside it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MinimumTimeResult {
    /// Orbits to the earliest node at which every member can hold its target.
    pub arrival_orbits: f64,
    /// When that is.
    pub arrival: Epoch,
    /// Arrival LPs the bisection solved.
    pub arrival_tests: usize,
    /// The paper's plan: orbits until it settles (null: not within the horizon), ...
    pub l1_maneuver_orbits: Option<usize>,
    /// ... its cost, ...
    pub l1_paper_cost: f64,
    /// ... and its drag [orbits].
    pub l1_drag_orbits: f64,
    /// Wall time of the search, both plans included [ms].
    pub search_time_ms: f64,
}

/// The planner's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanResult {
    /// The solver's status (clarabel's, in snake case).
    pub status: String,
    /// The LP's optimum: the paper's cost, or for a minimum-time plan its drag.
    pub objective: f64,
    /// The paper's L1 cost of this plan (absent in plans made before it was reported).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper_cost: Option<f64>,
    /// Its drag Σ h u [orbits] (absent in older plans).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_orbits: Option<f64>,
    /// For a minimum-time plan: the arrival found and the paper's plan beside it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub minimum_time: Option<MinimumTimeResult>,
    /// Every pair's closest predicted approach (absent in plans made before they were reported).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub separations: Vec<SeparationResult>,
    /// Pairs (satellite ids) the planner kept from passing a place along the track they had no
    /// need to pass, to hold the formation's `min_separation_km`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub kept_apart: Vec<[i64; 2]>,
    /// The bounds on pairs' relative Δθ the plan was made with: those carried from the
    /// formation's previous plan and those this plan added (`keep_apart`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub separation_bounds: Vec<SeparationBound>,
    /// Bounds of the previous plan this plan could not carry, each with why (the pair is already
    /// past it, or no plan from where the pairs are now keeps it).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub separation_bounds_dropped: Vec<SeparationBound>,
    /// Made to keep pairs apart (`keep_apart`), the pairs it still brings closer than the
    /// minimum: a scheduled re-plan plans with the bounds that fit rather than leave the fleet
    /// uncommanded, and says so here (and in an alarm). 0 otherwise.
    #[serde(default)]
    pub pairs_too_close: usize,
    /// Crossings the targets need, held fast (`keep_apart`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub crossing_gates: Vec<CrossingGate>,
    /// Interior-point iterations.
    pub iterations: u32,
    /// Solver time [ms].
    pub solve_time_ms: f64,
    /// One orbit of the plan [s].
    pub period_s: f64,
    /// Orbits until every member settles on its target, if it does within the horizon.
    pub maneuver_orbits: Option<usize>,
    /// When that is.
    pub predicted_completion: Option<Epoch>,
    /// The satellites of the rows of `u`: the chief first, then the members in order.
    pub satellite_ids: Vec<i64>,
    /// u[satellite][orbit].
    pub u: Vec<Vec<f64>>,
    /// Node times [orbits].
    pub node_orbits: Vec<f64>,
    /// Predicted Δθ [deg] per member per node: the planned u flown by the mean-element model
    /// (J2 secular rates, the decay of the propagator's drag following altitude), which the drift
    /// watch holds tracking against.
    pub dtheta_deg: Vec<Vec<f64>>,
    /// Predicted Δa [m] per member per node.
    pub da_m: Vec<Vec<f64>>,
    /// The LP's own Δθ [deg] (its linear dynamics, constant coefficients), per member per node.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lp_dtheta_deg: Vec<Vec<f64>>,
    /// The LP's own Δa [m].
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lp_da_m: Vec<Vec<f64>>,
    /// The LP's own ΔΩ [deg] (from the measured ΔΩ by k2 and the LP's Δa, the same hold), per
    /// member per node: with `lp_dtheta_deg`, the trajectory `separations` and the crossings
    /// are found on (ψ = Δθ + ΔΩ cos i). Absent in plans made before it.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lp_draan_deg: Vec<Vec<f64>>,
    /// Predicted ΔΩ [deg] per member per node (plans stored before ΔΩ was predicted have none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub draan_deg: Vec<Vec<f64>>,
    /// The solution's largest dynamics residual, checked in SI [rad].
    pub max_dynamics_residual_rad: f64,
    /// [m].
    pub max_dynamics_residual_m: f64,
    /// The altitude floor the plan was held above [km]: the formation's, at least 151 km (1 km
    /// above where the atmosphere model ends); absent in plans made before it was enforced.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitude_floor_km: Option<f64>,
    /// Where each satellite's mean altitude ends, in `satellite_ids` order [km]: its lowest over
    /// the plan (mean a only falls), from its start and its total drag.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub final_altitude_km: Vec<f64>,
    /// Satellites (ids) whose altitude floor limits the plan.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub floor_limited: Vec<i64>,
    /// Months (30.44 days) from the plan's end to re-entry (150 km) holding LOW_DRAG (u_min), per
    /// satellite: the density the plan was made with (Vallado's exponential profile in altitude,
    /// times the satellite's drag estimate where it has one) carried from the plan's start by the
    /// solar cycle's expected course (`flight_dynamics::solar_cycle`). Plans made before the
    /// solar cycle was counted hold the static atmosphere's.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lifetime_months: Vec<f64>,
    /// When each satellite is expected to re-enter, in `satellite_ids` order (the plan's end plus
    /// `lifetime_months`); null where the lifetime is unbounded. Absent in plans made before it.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub reentry_at: Vec<Option<Epoch>>,
    /// Months (30.44 days) from the maneuver's end (`predicted_completion`) to `reentry_at`, per
    /// satellite: the plan flies LOW_DRAG in formation from there to its end, then the lifetime.
    /// Empty where the maneuver does not end within the plan (or in plans made before it).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lifetime_after_maneuver_months: Vec<Option<f64>>,
    /// When the atmosphere model's range cut the formation's horizon short.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub horizon_cut: Option<HorizonCut>,
    /// When a satellite holding u_min reaches the altitude floor within the plan: the floor is
    /// held to the maneuver's end instead of the plan's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub floor_until: Option<FloorUntil>,
}

/// A horizon cut short where a satellite leaves the atmosphere model (150 km): the mean-element
/// prediction ends there, so the plan does. First where the earliest satellite holding u_min (the
/// least drag any plan gives it) leaves it; then, where the plan's own drag takes one there
/// sooner (the formation follows its fastest-decaying satellite, a maneuver flies high drag),
/// where that plan does, up to three times.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HorizonCut {
    /// The formation's `horizon_orbits`.
    pub formation_horizon_orbits: usize,
    /// The horizon planned [orbits].
    pub horizon_orbits: usize,
    /// The satellite that reaches 150 km first: holding u_min, or flying the plan cut last.
    pub satellite_id: i64,
    /// The floor it reaches [km] (150).
    pub floor_km: f64,
    /// When (holding u_min checked every 10 orbits; in the plan, at its nodes).
    pub floor_reached_at: Epoch,
}

/// The altitude floor held to the maneuver's end. Mean a only falls, so a satellite holding u_min
/// reaches the floor at a time no plan can move; where that is within the plan, no plan keeps it
/// above the floor to the plan's end whatever it commands. The floor is then held to where the
/// maneuver ends (every satellite's drag to there within its budget), and the satellites reach
/// it afterwards, in formation, holding u_min: the lifetime the plan reports. So too where no plan
/// holds the floor to the plan's end though u_min alone would (levelling the formation at the end
/// over a long descent asks more drag of the highest satellite than its budget, the LP's k3 being
/// the start's): `floor_reached_at` is then after the plan's end; so it may be in a plan cut again
/// for its own drag (`HorizonCut`), where u_min reaches the floor within the horizon first cut.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FloorUntil {
    /// Orbits from the plan's start to where the floor is held: the maneuver's end, or where
    /// the first satellite reaches the floor holding u_min when it does not end before (or,
    /// when held to its end four times it ended later each time, the last end it was held to).
    pub until_orbits: usize,
    /// That instant.
    pub until: Epoch,
    /// The satellite that reaches the floor first holding u_min.
    pub satellite_id: i64,
    /// When it reaches it holding u_min from the plan's start.
    pub floor_reached_at: Epoch,
    /// Each satellite's mean altitude at `until` [km], in `satellite_ids` order.
    pub altitude_km: Vec<f64>,
}

impl PlanResult {
    /// Row of a member in the per-member arrays (`dtheta_deg`, `da_m`, `draan_deg`).
    #[must_use]
    pub fn member_row(&self, satellite_id: i64) -> Option<usize> {
        self.satellite_ids
            .iter()
            .position(|s| *s == satellite_id)
            .and_then(|r| r.checked_sub(1))
    }
}

/// A plan to store.
#[derive(Debug, Clone, PartialEq)]
pub struct NewPlan {
    /// Formation.
    pub formation_id: i64,
    /// When it was made.
    pub created_at: Epoch,
    /// What it was computed from.
    pub input: PlanInput,
    /// What the planner answered.
    pub result: PlanResult,
}

/// A stored plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Plan {
    /// Id.
    pub id: i64,
    /// Formation.
    pub formation_id: i64,
    /// When it was made.
    pub created_at: Epoch,
    /// The epoch it starts at.
    pub epoch: Epoch,
    /// The solver's status.
    pub status: String,
    /// What it was computed from.
    pub input: PlanInput,
    /// What the planner answered.
    pub result: PlanResult,
}

/// The solver's time of a formation's newest plan (read out of the stored document by the
/// database).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LatestSolve {
    /// Formation.
    pub formation_id: i64,
    /// Its newest plan.
    pub plan_id: i64,
    /// The plan's solver time [s].
    pub solve_time_s: f64,
    /// Pairs it was made to keep apart that it brings closer than the minimum (0 when none, or
    /// not asked to keep them apart).
    pub pairs_too_close: i64,
    /// When it was made.
    pub created_at: Epoch,
}

/// A plan in a list: what it is and what it predicts, without its body (the full plan is
/// `GET /api/v1/plans/{id}`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanSummary {
    /// Id.
    pub id: i64,
    /// Formation.
    pub formation_id: i64,
    /// When it was made.
    pub created_at: Epoch,
    /// The epoch it starts at.
    pub epoch: Epoch,
    /// The solver's status.
    pub status: String,
    /// Who made it (the operator, or `scheduler`), from the audit log.
    pub created_by: Option<String>,
    /// How the start was asked for (`input.requested_start`).
    pub requested_start: Option<String>,
    /// Made although some tracking was older than the limit.
    pub accepted_stale_tracking: bool,
    /// Orbits until every member settles on its target, if within the horizon.
    pub maneuver_orbits: Option<usize>,
    /// One orbit of the plan [s].
    pub period_s: f64,
    /// When the maneuver completes.
    pub predicted_completion: Option<Epoch>,
}
