//! Drag estimates: per satellite, the factor f = true decay / model decay of mean a fitted to its
//! tracking (`flight_dynamics::estimation`), with its 1-σ, as stored.

use serde::Serialize;

use super::Epoch;

/// How far from a plan's start a drag estimate's epoch may be for the plan to use it [s]: the
/// estimator's window, over which f is taken as constant.
pub const DRAG_FACTOR_MAX_AGE_S: f64 = 3.0 * 86_400.0;

/// A drag estimate to store.
#[derive(Debug, Clone, PartialEq)]
pub struct NewDragEstimate {
    /// The satellite.
    pub satellite_id: i64,
    /// The last measurement of the fit: the estimate holds up to then.
    pub epoch: Epoch,
    /// The first measurement of the fit.
    pub window_start: Epoch,
    /// f = true decay / model decay.
    pub factor: f64,
    /// Its 1-σ (the formal one, inflated by √(χ²/ν) when that exceeds 1).
    pub sigma: f64,
    /// Measurements in the fit.
    pub points_used: i64,
    /// From the first to the last measurement [s].
    pub span_s: f64,
    /// RMS of the fit's residuals [m].
    pub residual_rms_m: f64,
    /// χ²/ν of the residuals with the stated measurement error.
    pub chi2_reduced: f64,
    /// The model's decay of mean a over the span at f = 1 [m] (negative).
    pub predicted_decay_m: f64,
}

/// A stored drag estimate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DragEstimateRecord {
    /// Id.
    pub id: i64,
    /// The satellite.
    pub satellite_id: i64,
    /// The last measurement of the fit (ISO 8601 UTC).
    pub epoch: Epoch,
    /// The first measurement of the fit.
    pub window_start: Epoch,
    /// f = true decay / model decay.
    pub factor: f64,
    /// Its 1-σ.
    pub sigma: f64,
    /// Measurements in the fit.
    pub points_used: i64,
    /// From the first to the last measurement [s].
    pub span_s: f64,
    /// RMS of the fit's residuals [m].
    pub residual_rms_m: f64,
    /// χ²/ν of the residuals with the stated measurement error.
    pub chi2_reduced: f64,
    /// The model's decay over the span at f = 1 [m] (negative).
    pub predicted_decay_m: f64,
    /// When it was stored.
    pub created_at: Epoch,
    /// Who asked for it.
    pub created_by: String,
}

/// A satellite's drag factor as a plan or a command plan used it: its latest estimate, recent
/// enough at the plan's start.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct DragFactorUsed {
    /// The estimate.
    pub estimate_id: i64,
    /// Its factor (the model's decay was scaled by it).
    pub factor: f64,
    /// Its 1-σ.
    pub sigma: f64,
    /// Its epoch.
    pub epoch: Epoch,
    /// Its age at the plan's start [s].
    pub age_s: f64,
}
