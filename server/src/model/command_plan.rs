//! Command plans: a plan's drag ratios as time-tagged HIGH_DRAG / LOW_DRAG commands per
//! satellite over a window, and their lifecycle draft → approved → on_board (exported, that is
//! uplinked) → replaced (when another is exported). What is on board changes only by an export;
//! a draft or an approved plan whose plan is no longer the formation's latest, or whose formation
//! changed after it was made, is outdated and can be neither approved nor exported.

use serde::{Deserialize, Serialize};

use flight_dynamics::propagator::AttitudeMode;

use super::Epoch;

/// Where a command plan is in its lifecycle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CommandPlanState {
    /// Made, not yet approved.
    Draft,
    /// Approved by a second operator, not yet uplinked.
    Approved,
    /// Exported (uplinked): what the satellites fly.
    OnBoard,
    /// Was on board (or approved) until another was exported (or approved).
    Replaced,
    /// A draft or approved plan made from a plan that is no longer the formation's latest, or
    /// before the formation last changed (never stored: read off the plan and the formation).
    Outdated,
}

super::named_enum!(CommandPlanState {
    Draft => "draft",
    Approved => "approved",
    OnBoard => "on_board",
    Replaced => "replaced",
    Outdated => "outdated",
});

impl CommandPlanState {
    /// The word storage keeps (the first release wrote "exported" and "superseded").
    #[must_use]
    pub fn stored(&self) -> &'static str {
        match self {
            Self::Draft | Self::Outdated => "draft",
            Self::Approved => "approved",
            Self::OnBoard => "exported",
            Self::Replaced => "superseded",
        }
    }

    /// The state of a stored word.
    #[must_use]
    pub fn from_stored(word: &str) -> Option<Self> {
        match word {
            "draft" => Some(Self::Draft),
            "approved" => Some(Self::Approved),
            "exported" => Some(Self::OnBoard),
            "superseded" => Some(Self::Replaced),
            _ => None,
        }
    }
}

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
    /// That record's epoch (absent in command plans made before it was recorded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracking_epoch: Option<Epoch>,
    /// Its age when the command plan was made [s].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracking_age_s: Option<f64>,
    /// The LOW_DRAG drag ratio A_low/A_high the duty was computed with (HIGH_DRAG: 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub low_drag_ratio: Option<f64>,
    /// The drag factor the week's mean orbit was carried with (the plan's: the satellite's latest
    /// drag estimate when it was recent at the plan's start; absent: the model's decay).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_factor: Option<crate::model::drag::DragFactorUsed>,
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
    /// The plan that replaced it (exported after it was on board, or approved after it was).
    pub replaced_by: Option<i64>,
    /// When.
    pub replaced_at: Option<Epoch>,
    /// Why it is outdated, when it is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub outdated_because: Option<String>,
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

/// What decides whether a command plan still fits its formation, read from the store.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Freshness {
    /// The formation's newest plan.
    pub latest_plan_id: Option<i64>,
    /// The newest plan a drift re-plan made (tracking had departed from the plan before it).
    pub latest_drift_plan_id: Option<i64>,
    /// The plan the formation's raised drift flag departs from, if one is raised.
    pub drift_plan_id: Option<i64>,
    /// When the formation's fields last changed.
    pub formation_changed_at: Option<Epoch>,
    /// (id, name, last change) of every satellite.
    pub satellites_changed_at: Vec<(i64, String, Epoch)>,
}

impl CommandPlan {
    /// Why the plan no longer fits what it was made from, or `None`.
    #[must_use]
    pub fn outdated_reason(&self, f: &Freshness) -> Option<String> {
        if let Some(at) = f.formation_changed_at.filter(|at| *at > self.created_at) {
            return Some(format!(
                "formation {} changed at {at}, after this command plan was made",
                self.formation_id
            ));
        }
        let mine = |id: &i64| self.document.satellites.iter().any(|s| s.satellite_id == *id);
        if let Some((id, name, at)) = f
            .satellites_changed_at
            .iter()
            .find(|(id, _, at)| mine(id) && *at > self.created_at)
        {
            return Some(format!(
                "satellite {name} (id {id}) changed at {at}, after this command plan was made"
            ));
        }
        match self.state {
            CommandPlanState::Draft | CommandPlanState::Approved => f
                .latest_plan_id
                .filter(|latest| *latest != self.plan_id)
                .map(|latest| {
                    format!(
                        "plan {} is no longer the formation's latest (plan {latest} is); make a command plan from it",
                        self.plan_id
                    )
                }),
            CommandPlanState::OnBoard => {
                if f.drift_plan_id == Some(self.plan_id) {
                    Some(format!(
                        "tracking departs from plan {}, which these commands fly; a re-plan is due",
                        self.plan_id
                    ))
                } else {
                    f.latest_drift_plan_id.filter(|p| *p > self.plan_id).map(|p| {
                        format!(
                            "tracking departed from plan {} and drift re-plan {p} replaced it; make and uplink a command plan from the latest plan",
                            self.plan_id
                        )
                    })
                }
            }
            CommandPlanState::Replaced | CommandPlanState::Outdated => None,
        }
    }

    /// Mark the plan against `f`: a draft or approved plan that no longer fits is `outdated`
    /// (and says why); the plan on board stays on board and says why it no longer fits.
    pub fn judge(&mut self, f: &Freshness) {
        if !matches!(
            self.state,
            CommandPlanState::Draft | CommandPlanState::Approved | CommandPlanState::OnBoard
        ) {
            return;
        }
        self.outdated_because = self.outdated_reason(f);
        if self.outdated_because.is_some() && self.state != CommandPlanState::OnBoard {
            self.state = CommandPlanState::Outdated;
        }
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
