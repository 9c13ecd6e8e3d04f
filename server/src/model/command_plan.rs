//! Command plans: a plan's drag ratios as time-tagged HIGH_DRAG / LOW_DRAG commands per
//! satellite over a window, and their lifecycle draft → approved → exported → superseded.

use serde::{Deserialize, Serialize};

use flight_dynamics::propagator::AttitudeMode;

use super::Epoch;

/// Where a command plan is in its lifecycle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CommandPlanState {
    /// Made, not yet approved.
    Draft,
    /// Approved by a second operator.
    Approved,
    /// Exported (uplinked).
    Exported,
    /// Replaced by a later approved plan.
    Superseded,
}

super::named_enum!(CommandPlanState {
    Draft => "draft",
    Approved => "approved",
    Exported => "exported",
    Superseded => "superseded",
});

/// The file formats a command plan is exported in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExportFormat {
    /// The commands per satellite, JSON.
    Json,
    /// One row per command: `satellite,norad_id,time_utc,command,orbit,duty`.
    Csv,
    /// An Open MCT plan: an activity per attitude interval, grouped per satellite.
    OpenMct,
}

super::named_enum!(ExportFormat {
    Json => "json",
    Csv => "csv",
    OpenMct => "openmct",
});

/// One time-tagged attitude command.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CommandEntry {
    /// When it takes effect.
    pub time: Epoch,
    /// The attitude from then on.
    pub command: AttitudeMode,
    /// The plan's orbit number of its pass.
    pub orbit: i64,
    /// HIGH_DRAG duty of the pass.
    pub duty: f64,
}

/// An interval of time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Interval {
    /// Start.
    pub start: Epoch,
    /// End.
    pub end: Epoch,
}

/// A pass (revolution) and the drag planned and commanded in it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PassEntry {
    /// Start.
    pub start: Epoch,
    /// End.
    pub end: Epoch,
    /// The plan's orbit number.
    pub orbit: i64,
    /// The plan's mean u over the pass.
    pub planned_u: f64,
    /// The commands' mean u over the pass.
    pub commanded_u: f64,
    /// The dwell rule or the eclipse moved drag into or out of it.
    pub adjusted: bool,
}

/// One satellite's commands.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SatelliteCommands {
    /// The satellite.
    pub satellite_id: i64,
    /// Its name.
    pub name: String,
    /// Its catalog number.
    pub norad_id: Option<i64>,
    /// The tracking record its mean track starts from.
    pub tracking_record_id: i64,
    /// The commands, the first at the window's start.
    pub commands: Vec<CommandEntry>,
    /// How many.
    pub commands_count: usize,
    /// HIGH_DRAG time commanded [s].
    pub high_drag_s: f64,
    /// HIGH_DRAG time the plan asked for [s].
    pub planned_high_drag_s: f64,
    /// Asked for and not flown by the end [s].
    pub owed_high_drag_s: f64,
    /// Passes whose commanded u differs from the plan (the dwell rule or the eclipse moved drag).
    pub adjusted_passes: usize,
    /// Largest |commanded − planned| / planned u over the other passes.
    pub max_pass_drag_error: f64,
    /// Eclipses (cylindrical shadow) in the window.
    pub eclipses: Vec<Interval>,
    /// Passes.
    pub passes: Vec<PassEntry>,
}

/// Where HIGH_DRAG windows went.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "mode", rename_all = "snake_case")]
pub enum PlacementRecord {
    /// Only in eclipse.
    EclipseOnly,
    /// Centred on an argument of latitude.
    ArgumentOfLatitude {
        /// Centre [deg].
        center_deg: f64,
    },
}

/// The commands and how they were made.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CommandDocument {
    /// Where HIGH_DRAG windows went.
    pub placement: PlacementRecord,
    /// Shortest time between switches [s].
    pub min_dwell_s: f64,
    /// Kept clear of each eclipse edge [s].
    pub eclipse_margin_s: f64,
    /// The shadow model.
    pub shadow_model: String,
    /// The Sun model.
    pub sun_model: String,
    /// Per satellite.
    pub satellites: Vec<SatelliteCommands>,
}

/// A command plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CommandPlan {
    /// Id (0 before it is stored).
    pub id: i64,
    /// Formation.
    pub formation_id: i64,
    /// The plan it quantizes.
    pub plan_id: i64,
    /// Lifecycle state.
    pub state: CommandPlanState,
    /// Start of the window.
    pub start: Epoch,
    /// End of the window.
    pub end: Epoch,
    /// Made.
    pub created_at: Epoch,
    /// By.
    pub created_by: String,
    /// Approved by.
    pub approved_by: Option<String>,
    /// When.
    pub approved_at: Option<Epoch>,
    /// First exported by.
    pub exported_by: Option<String>,
    /// When.
    pub exported_at: Option<Epoch>,
    /// The approved plan that replaced it.
    pub superseded_by: Option<i64>,
    /// When.
    pub superseded_at: Option<Epoch>,
    /// The commands.
    #[serde(flatten)]
    pub document: CommandDocument,
}

impl CommandPlan {
    /// The attitude commanded at `t` for a satellite: its last command at or before `t`.
    #[must_use]
    pub fn attitude_at(&self, satellite_id: i64, t: &Epoch) -> Option<CommandEntry> {
        self.document
            .satellites
            .iter()
            .find(|s| s.satellite_id == satellite_id)?
            .commands
            .iter()
            .rfind(|c| c.time <= *t)
            .copied()
    }
}

/// A command plan to store as a draft.
#[derive(Debug, Clone, PartialEq)]
pub struct NewCommandPlan {
    /// Formation.
    pub formation_id: i64,
    /// The plan it quantizes.
    pub plan_id: i64,
    /// Start of the window.
    pub start: Epoch,
    /// End of the window.
    pub end: Epoch,
    /// The commands.
    pub document: CommandDocument,
    /// Made.
    pub created_at: Epoch,
    /// By.
    pub created_by: String,
}
