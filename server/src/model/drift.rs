//! The drift flag: new tracking departed from the latest plan's prediction by more than the
//! formation's thresholds.

use serde::{Deserialize, Serialize};

use super::Epoch;

/// The worst departure seen, and the re-plan it queued.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DriftFlag {
    /// When the drift watch saw it (service clock).
    pub detected_at: Epoch,
    /// The member that departed most (in units of the thresholds).
    pub satellite_id: i64,
    /// Its tracking epoch.
    pub tracking_epoch: Epoch,
    /// Measured − predicted Δθ [deg].
    pub dtheta_departure_deg: f64,
    /// Measured − predicted Δa [m].
    pub da_departure_m: f64,
    /// The formation's Δθ threshold [deg].
    pub drift_dtheta_deg: f64,
    /// The formation's Δa threshold [m].
    pub drift_da_m: f64,
    /// The plan departed from.
    pub plan_id: i64,
    /// The command plan in force whose commands departed from `plan_id`'s prediction, when
    /// commands were on board: a new plan then changes nothing flown and leaves the flag up; the
    /// export of a new command plan clears it (the next tracking judges the new commands).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub command_plan_id: Option<i64>,
    /// The job queued: a re-plan, or with commands on board a corrective command plan (which
    /// plans first); none when one was already pending, or a command plan awaits approval.
    #[serde(default)]
    pub replan_job_id: Option<i64>,
    /// A pair the commands on board bring closer than the formation's minimum separation from
    /// where tracking has them now, though the plan they fly kept it apart: raised whatever the
    /// departures' size (`ops::drift`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub conjunction: Option<Conjunction>,
}

/// A pass below the formation's minimum separation ahead, predicted from tracking flying the
/// commands on board.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Conjunction {
    /// One satellite of the pair (the lower-numbered row: the chief first).
    pub satellite_id: i64,
    /// The other.
    pub other_satellite_id: i64,
    /// The predicted closest approach [km].
    pub predicted_km: f64,
    /// When.
    pub at: Epoch,
    /// Their Δa there [m] (other − one).
    pub da_m: f64,
    /// The formation's minimum separation [km].
    pub min_separation_km: f64,
    /// The closest the plan flown predicted for the pair over the same span [km].
    pub planned_km: f64,
}

impl DriftFlag {
    /// The departure in units of the thresholds, max(|Δθ| / Δθ threshold, |Δa| / Δa threshold):
    /// above 1 is drift (the watch flags the member with the largest).
    #[must_use]
    pub fn departure_ratio(&self) -> f64 {
        (self.dtheta_departure_deg.abs() / self.drift_dtheta_deg)
            .max(self.da_departure_m.abs() / self.drift_da_m)
    }
}
