//! Plans: what the planner was given (the input snapshot) and what it answered, stored once and
//! never changed.

use serde::{Deserialize, Serialize};

use super::Epoch;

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

/// What the plan was computed from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanInput {
    /// The epoch every member was carried to (the latest tracking epoch among them).
    pub epoch: Epoch,
    /// The chief's tracking record.
    pub chief_tracking_record_id: i64,
    /// The members' tracking records, in member order.
    pub tracking_record_ids: Vec<i64>,
    /// The chief's mean altitude the dynamics were linearized about [km].
    pub reference_altitude_km: f64,
    /// Its mean inclination [deg].
    pub reference_inclination_deg: f64,
    /// The model density there [kg/m³].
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

/// The planner's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanResult {
    /// The solver's status (clarabel's, in snake case).
    pub status: String,
    /// The LP's optimum.
    pub objective: f64,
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
    /// Predicted Δθ [deg] per member per node.
    pub dtheta_deg: Vec<Vec<f64>>,
    /// Predicted Δa [m] per member per node.
    pub da_m: Vec<Vec<f64>>,
    /// Predicted ΔΩ [deg] per member per node (plans stored before ΔΩ was predicted have none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub draan_deg: Vec<Vec<f64>>,
    /// The solution's largest dynamics residual, checked in SI [rad].
    pub max_dynamics_residual_rad: f64,
    /// [m].
    pub max_dynamics_residual_m: f64,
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
