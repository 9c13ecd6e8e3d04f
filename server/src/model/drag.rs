//! Drag estimates: per satellite, the factor f = true decay / model decay of mean a fitted to its
//! tracking (`flight_dynamics::estimation`), with its 1-σ, as stored.

use serde::Serialize;

use super::Epoch;

/// How far from a plan's start a drag estimate's epoch may be for the plan to use it [s]: the
/// estimator's window, over which f is taken as constant.
pub const DRAG_FACTOR_MAX_AGE_S: f64 = 3.0 * 86_400.0;

/// The largest 1-σ of a drag estimate a plan uses: the closed loop's, 5% of the decay. A looser
/// estimate (little tracking, or residuals that inflate its σ) is shown but not planned with.
pub const DRAG_FACTOR_MAX_SIGMA: f64 = flight_dynamics::simulation::MAX_FACTOR_SIGMA;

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
    /// The fitted mean a at `epoch` [m]: the fit's curve through the window's measurements,
    /// where the last measurement alone has the tracking's whole noise.
    pub fitted_a_m: f64,
    /// Its 1-σ [m] (inflated as `sigma`).
    pub fitted_a_sigma_m: f64,
    /// The tracking record of the last measurement (the one `fitted_a_m` is at).
    pub fitted_record_id: i64,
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
    /// The fitted mean a at `epoch` [m] (absent in estimates stored before it was kept).
    pub fitted_a_m: Option<f64>,
    /// Its 1-σ [m].
    pub fitted_a_sigma_m: Option<f64>,
    /// The tracking record of the last measurement (absent as `fitted_a_m`).
    pub fitted_record_id: Option<i64>,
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
    /// The factor the model's decay was scaled by: the estimate's, pooled with the formation's
    /// other estimates (`estimated_factor`).
    pub factor: f64,
    /// Its 1-σ.
    pub sigma: f64,
    /// Its epoch.
    pub epoch: Epoch,
    /// Its age at the plan's start [s].
    pub age_s: f64,
    /// The estimate's own factor, where `factor` pools it with the formation's other
    /// estimates ([`pooled_factors`]); absent in plans made before the pooling (then `factor`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub estimated_factor: Option<f64>,
}

/// Each satellite's factor pooled with the others' (estimates (f_p, σ_p) of one formation, in
/// order): a random-effects estimate, the satellites' factors scattered about a common one
/// (the density's error, which they share) by τ (their own areas and attitudes).
/// τ² is DerSimonian and Laird's moment estimate (Controlled Clinical Trials 7, 177–188, 1986):
/// with w_p = 1/σ_p², f̄ = Σ w f / Σ w and Q = Σ w (f − f̄)², τ² = max(0, (Q − (n − 1)) /
/// (Σ w − Σ w² / Σ w)); each factor is shrunk towards f̄ by σ_p² / (σ_p² + τ²). Factors that
/// differ by no more than their noise (Q ≤ n − 1) are all f̄: a planner given them apart would
/// steer against a differential drag that is not there. One estimate is itself.
#[must_use]
pub fn pooled_factors(estimates: &[(f64, f64)]) -> Vec<f64> {
    if estimates.len() < 2
        || estimates
            .iter()
            .any(|&(f, s)| !(f.is_finite() && s.is_finite() && s > 0.0))
    {
        return estimates.iter().map(|&(f, _)| f).collect();
    }
    let w: Vec<f64> = estimates.iter().map(|&(_, s)| 1.0 / (s * s)).collect();
    let sw: f64 = w.iter().sum();
    let mean = estimates.iter().zip(&w).map(|(&(f, _), w)| w * f).sum::<f64>() / sw;
    let q: f64 = estimates
        .iter()
        .zip(&w)
        .map(|(&(f, _), w)| w * (f - mean).powi(2))
        .sum();
    let c = sw - w.iter().map(|w| w * w).sum::<f64>() / sw;
    let tau2 = ((q - (estimates.len() - 1) as f64) / c).max(0.0);
    estimates
        .iter()
        .map(|&(f, s)| mean + tau2 / (tau2 + s * s) * (f - mean))
        .collect()
}

/// The fitted mean a a plan's carry started from instead of the tracking record's own
/// (`ops::snapshot`): the satellite's latest drag estimate's curve at that record's epoch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct FittedA {
    /// The estimate.
    pub estimate_id: i64,
    /// The record's own mean a [m].
    pub tracked_a_m: f64,
    /// The fitted mean a at the record's epoch [m], the start of the carry.
    pub fitted_a_m: f64,
    /// Its 1-σ [m].
    pub sigma_m: f64,
    /// The measurements of the fit.
    pub points_used: i64,
}
