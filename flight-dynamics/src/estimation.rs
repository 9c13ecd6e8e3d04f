//! Drag estimation from tracking: per satellite, the factor f by which the decay it actually flies
//! differs from the model's (true decay / model decay), with its 1-σ uncertainty.
//!
//! # Model
//!
//! Mean a obeys ȧ = f · k3(a) · u(t) ([`Decay`] the model's k3 with altitude, u the drag ratio
//! actually flown, from the attitude history; the service hands it the history as mean a feels
//! it, [`crate::decay::DragWeighted`]: each window weighted by where on the orbit it was
//! flown). f absorbs everything the model does not know and
//! that scales the whole decay: the density model's error (solar and geomagnetic activity) and the
//! satellite's own C_d A/m error. Both enter ȧ as one product, so tracking of a alone cannot tell
//! them apart; the planner only needs the product.
//!
//! # Why a fit of a(t) itself, not of its differences
//!
//! Each measured mean a is an independent averaged state with its own error (σ_a), so the errors
//! of the measured a_i are independent, but the differences Δa_i = a_{i+1} − a_i share their end
//! points: consecutive differences are anti-correlated (covariance −σ_a²), and an ordinary fit of
//! f to them would overstate its precision by counting each error twice, or (with the telescoping
//! sum) use only the two end points. The clean formulation with independent errors fits the
//! curve itself,
//!
//! a_i = a(t_i; a0, f),   ȧ = f k3(a) u(t),   a(t_first) = a0,
//!
//! two parameters (a0, f) by least squares over a window of measurements. With a k3 that does not
//! change with altitude this is linear, a_i = a0 + f P(t_i) with P(t) = k3 ∫ u dt the cumulative
//! predicted decay, and σ_f = σ_a / √Σ(P_i − P̄)². With the altitude profile it is solved by
//! Gauss–Newton, the sensitivities ∂a/∂a0 and ∂a/∂f carried along the same integration (their
//! difference from P is the ~1% by which a satellite's own descent densifies its air over days).
//!
//! # Why a window
//!
//! The density follows solar activity (days to the 27-day rotation) and f with it: a fit assuming
//! one f over weeks would average across changes and report a precision it does not have. Only
//! the measurements within `window_s` of the last one enter, the span over which f is taken as
//! constant. If f changes inside the window, or the measurement noise is larger than stated, the
//! residuals grow beyond σ_a: the reported σ is the formal one inflated by √(χ²/ν) when that
//! exceeds 1 (Birge ratio; ν = N − 2), never deflated below what the stated noise allows.
//!
//! The integration runs in steps of at most `max_step_s` that end on every measurement, with the
//! exact mean u of each step ([`DragRatio::mean_u`]), so ∫u is exact across attitude switches
//! whatever the step.

use thiserror::Error;

use crate::mean_track::{Decay, DragRatio, MeanState};
use crate::time::Epoch;

/// One measured mean semi-major axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeanAMeasurement {
    /// When (the centre of the averaging orbit).
    pub epoch: Epoch,
    /// Mean a [m].
    pub mean_a_m: f64,
}

impl From<&MeanState> for MeanAMeasurement {
    fn from(s: &MeanState) -> Self {
        Self {
            epoch: s.epoch,
            mean_a_m: s.elements.a_m,
        }
    }
}

/// Settings of the estimator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragEstimationSettings {
    /// 1-σ error of each measured mean a [m], independent between measurements.
    pub sigma_a_m: f64,
    /// Only measurements at most this long before the last one enter a fit [s]
    /// (`f64::INFINITY`: all). The span over which f is taken as constant.
    pub window_s: f64,
    /// Fewest measurements in a fit (at least 3: two parameters and one degree of freedom left
    /// for the residuals).
    pub min_points: usize,
    /// Longest integration step of the model decay [s].
    pub max_step_s: f64,
}

impl Default for DragEstimationSettings {
    /// σ_a = 10 m, a 3-day window, at least 5 points, 10-minute steps.
    fn default() -> Self {
        Self {
            sigma_a_m: 10.0,
            window_s: 3.0 * 86_400.0,
            min_points: 5,
            max_step_s: 600.0,
        }
    }
}

/// Invalid settings or measurements; each variant names the field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum EstimationError {
    /// A setting is out of range.
    #[error("estimation.{field}: {reason}")]
    Setting {
        /// The setting.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// A measurement is NaN or infinite.
    #[error("measurements[{index}].{field} is not finite ({value})")]
    NotFinite {
        /// Which measurement.
        index: usize,
        /// Its field.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// Epochs not strictly increasing.
    #[error("measurements[{index}].epoch is not after measurements[{}].epoch", index - 1)]
    NonMonotonicEpochs {
        /// The first measurement not after its predecessor.
        index: usize,
    },
    /// Fewer measurements (in the window) than the fit needs.
    #[error("measurements: {got} in the window, at least {need} needed")]
    TooFewPoints {
        /// In the window.
        got: usize,
        /// `min_points`.
        need: usize,
    },
    /// The model predicts no change of a over the window (k3 = 0 or u = 0 throughout): f is
    /// not observable.
    #[error("attitude: the model predicts no decay over the window, f is not observable")]
    ZeroPredictedDecay,
}

impl EstimationError {
    /// The offending input.
    #[must_use]
    pub fn field(&self) -> &'static str {
        match self {
            Self::Setting { field, .. } => field,
            Self::NotFinite { field, .. } => field,
            Self::NonMonotonicEpochs { .. } => "epoch",
            Self::TooFewPoints { .. } => "measurements",
            Self::ZeroPredictedDecay => "attitude",
        }
    }
}

/// The estimate from one window of measurements.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragEstimate {
    /// The last measurement's epoch (the estimate holds up to then).
    pub epoch: Epoch,
    /// f = true decay / model decay.
    pub factor: f64,
    /// Reported 1-σ of f: the formal one, inflated by √(χ²/ν) when that exceeds 1.
    pub sigma: f64,
    /// 1-σ of f from the stated σ_a alone.
    pub sigma_formal: f64,
    /// Measurements in the fit.
    pub points_used: usize,
    /// From the first to the last measurement of the fit [s].
    pub span_s: f64,
    /// RMS of the fit's residuals [m].
    pub residual_rms_m: f64,
    /// χ²/ν of the residuals with the stated σ_a (ν = points − 2): ≈ 1 when the model and the
    /// noise are as stated.
    pub chi2_reduced: f64,
    /// The model decay over the span at f = 1 [m] (negative: a falls), how much the fit had to
    /// go on.
    pub predicted_decay_m: f64,
    /// The first measurement of the fit's epoch.
    pub window_start: Epoch,
    /// Fitted mean a at `window_start` [m].
    pub a_start_m: f64,
    /// Fitted mean a at `epoch` [m] (better than the last measurement alone).
    pub a_end_m: f64,
    /// Its 1-σ from the reported covariance [m]: for N points evenly spread along a linear
    /// decay, σ_a √((4N − 2)/(N(N + 1))), about 2σ_a/√N (the end point of a fitted line).
    pub a_end_sigma_m: f64,
    /// Reported covariance of (a_start [m], f), inflated as `sigma`.
    pub covariance: [[f64; 2]; 2],
}

/// Mean a predicted with an estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PredictedA {
    /// When.
    pub epoch: Epoch,
    /// Mean a [m].
    pub a_m: f64,
    /// Its 1-σ from the estimate's covariance [m].
    pub sigma_m: f64,
}

/// The drag-factor estimator for one satellite: its model decay and the settings.
#[derive(Debug, Clone)]
pub struct DragEstimator {
    settings: DragEstimationSettings,
    decay: Decay,
}

/// The step of the finite difference of k3 in a [m]: small against the density scale height
/// (~60 km), large against rounding.
const DK3_STEP_M: f64 = 10.0;

/// Gauss–Newton iterations at most (the problem is nearly linear: two or three suffice).
const MAX_ITERATIONS: usize = 20;

impl DragEstimator {
    /// A validated estimator for a satellite whose model decay (at f = 1) is `decay`.
    pub fn new(settings: DragEstimationSettings, decay: Decay) -> Result<Self, EstimationError> {
        let bad = |field, reason: &str| {
            Err(EstimationError::Setting {
                field,
                reason: reason.to_owned(),
            })
        };
        if !(settings.sigma_a_m.is_finite() && settings.sigma_a_m > 0.0) {
            return bad(
                "sigma_a_m",
                &format!("must be positive and finite, got {}", settings.sigma_a_m),
            );
        }
        if settings.window_s.is_nan() || settings.window_s <= 0.0 {
            return bad(
                "window_s",
                &format!("must be positive (or infinite), got {}", settings.window_s),
            );
        }
        if settings.min_points < 3 {
            return bad(
                "min_points",
                &format!(
                    "must be at least 3 (two parameters and a residual), got {}",
                    settings.min_points
                ),
            );
        }
        if !(settings.max_step_s.is_finite() && settings.max_step_s > 0.0) {
            return bad(
                "max_step_s",
                &format!("must be positive and finite, got {}", settings.max_step_s),
            );
        }
        let k3 = decay.k3_at(7.0e6);
        if !k3.is_finite() {
            return bad("decay", &format!("k3 must be finite, got {k3}"));
        }
        Ok(Self { settings, decay })
    }

    /// The settings.
    #[must_use]
    pub fn settings(&self) -> &DragEstimationSettings {
        &self.settings
    }

    /// The estimate from the measurements (sorted by epoch) within the window before the last
    /// one, `attitude` the drag ratio flown.
    pub fn estimate(
        &self,
        measurements: &[MeanAMeasurement],
        attitude: &dyn DragRatio,
    ) -> Result<DragEstimate, EstimationError> {
        validate(measurements)?;
        self.fit(measurements, attitude)
    }

    /// The estimate after each measurement once the window holds `min_points` (one per
    /// measurement from then on, each from the window ending there), for a chart of f over time.
    pub fn estimate_series(
        &self,
        measurements: &[MeanAMeasurement],
        attitude: &dyn DragRatio,
    ) -> Result<Vec<DragEstimate>, EstimationError> {
        validate(measurements)?;
        let mut out = Vec::new();
        for end in 1..=measurements.len() {
            match self.fit(&measurements[..end], attitude) {
                Ok(e) => out.push(e),
                // Not enough data yet (or no decay yet): no estimate at this point.
                Err(EstimationError::TooFewPoints { .. } | EstimationError::ZeroPredictedDecay) => {}
                Err(e) => return Err(e),
            }
        }
        Ok(out)
    }

    /// Mean a at each of `times` (sorted, none before the estimate's window start) carried with
    /// the estimated f from the fitted a at the window start, with its 1-σ from the estimate's
    /// covariance. `attitude` must cover the window and the times.
    #[must_use]
    pub fn predict(
        &self,
        estimate: &DragEstimate,
        attitude: &dyn DragRatio,
        times: &[Epoch],
    ) -> Vec<PredictedA> {
        let track = self.integrate(
            estimate.window_start,
            estimate.a_start_m,
            estimate.factor,
            attitude,
            times,
        );
        let c = estimate.covariance;
        times
            .iter()
            .zip(track)
            .map(|(t, [a, s0, sf])| {
                let var = s0 * s0 * c[0][0] + 2.0 * s0 * sf * c[0][1] + sf * sf * c[1][1];
                PredictedA {
                    epoch: *t,
                    a_m: a,
                    sigma_m: var.max(0.0).sqrt(),
                }
            })
            .collect()
    }

    /// Gauss–Newton on (a0, f) over the window ending at the last measurement.
    fn fit(
        &self,
        measurements: &[MeanAMeasurement],
        attitude: &dyn DragRatio,
    ) -> Result<DragEstimate, EstimationError> {
        let need = self.settings.min_points;
        let Some(last) = measurements.last() else {
            return Err(EstimationError::TooFewPoints { got: 0, need });
        };
        let first =
            measurements.partition_point(|m| last.epoch.seconds_since(&m.epoch) > self.settings.window_s);
        let window = &measurements[first..];
        if window.len() < need {
            return Err(EstimationError::TooFewPoints {
                got: window.len(),
                need,
            });
        }
        let start = window[0].epoch;
        let times: Vec<Epoch> = window.iter().map(|m| m.epoch).collect();
        let sigma2 = self.settings.sigma_a_m.powi(2);
        let (mut a0, mut f) = (window[0].mean_a_m, 1.0);
        // The information the fit had: the spread of ∂a/∂f at f = 1 (≈ P − P̄). Zero means the
        // model predicts no change of a, whatever f.
        let mut checked = false;
        let mut predicted_decay_m = 0.0;
        let mut normal = [[0.0; 2]; 2];
        let mut residuals = vec![0.0; window.len()];
        for _ in 0..MAX_ITERATIONS {
            let track = self.integrate(start, a0, f, attitude, &times);
            if !checked {
                checked = true;
                predicted_decay_m = track.last().map_or(0.0, |s| s[2]);
                let mean = track.iter().map(|s| s[2]).sum::<f64>() / track.len() as f64;
                let spread = track.iter().map(|s| (s[2] - mean).powi(2)).sum::<f64>();
                if !(spread.is_finite() && spread > 0.0) {
                    return Err(EstimationError::ZeroPredictedDecay);
                }
            }
            // Normal equations JᵀJ Δ = Jᵀr (equal weights 1/σ_a², which cancel in Δ).
            let (mut n00, mut n01, mut n11, mut b0, mut b1) = (0.0, 0.0, 0.0, 0.0, 0.0);
            for ((m, [a, s0, sf]), r) in window.iter().zip(&track).zip(residuals.iter_mut()) {
                *r = m.mean_a_m - a;
                n00 += s0 * s0;
                n01 += s0 * sf;
                n11 += sf * sf;
                b0 += s0 * *r;
                b1 += sf * *r;
            }
            let det = n00 * n11 - n01 * n01;
            if !(det.is_finite() && det > 0.0) {
                return Err(EstimationError::ZeroPredictedDecay);
            }
            normal = [[n00, n01], [n01, n11]];
            let (da0, df) = ((n11 * b0 - n01 * b1) / det, (n00 * b1 - n01 * b0) / det);
            a0 += da0;
            f += df;
            if df.abs() < 1e-12 * f.abs().max(1.0) && da0.abs() < 1e-6 {
                break;
            }
        }
        // Residuals and the end state at the solution.
        let track = self.integrate(start, a0, f, attitude, &times);
        for ((m, s), r) in window.iter().zip(&track).zip(residuals.iter_mut()) {
            *r = m.mean_a_m - s[0];
        }
        let n = window.len();
        let ss: f64 = residuals.iter().map(|r| r * r).sum();
        let chi2_reduced = ss / sigma2 / (n - 2) as f64;
        let inflation = chi2_reduced.max(1.0);
        let det = normal[0][0] * normal[1][1] - normal[0][1] * normal[0][1];
        // (JᵀWJ)⁻¹ with W = 1/σ_a².
        let formal = [
            [sigma2 * normal[1][1] / det, -sigma2 * normal[0][1] / det],
            [-sigma2 * normal[0][1] / det, sigma2 * normal[0][0] / det],
        ];
        let covariance = formal.map(|row| row.map(|c| c * inflation));
        let [a_end_m, s0, sf] = track.last().copied().unwrap_or([a0, 1.0, 0.0]);
        let a_end_var =
            s0 * s0 * covariance[0][0] + 2.0 * s0 * sf * covariance[0][1] + sf * sf * covariance[1][1];
        Ok(DragEstimate {
            epoch: last.epoch,
            factor: f,
            sigma: covariance[1][1].sqrt(),
            sigma_formal: formal[1][1].sqrt(),
            points_used: n,
            span_s: last.epoch.seconds_since(&start),
            residual_rms_m: (ss / n as f64).sqrt(),
            chi2_reduced,
            predicted_decay_m,
            window_start: start,
            a_start_m: a0,
            a_end_m,
            a_end_sigma_m: a_end_var.max(0.0).sqrt(),
            covariance,
        })
    }

    /// (a, ∂a/∂a0, ∂a/∂f) at each of `times` for ȧ = f k3(a) u(t) from a(start) = a0, by the
    /// midpoint rule in steps of at most `max_step_s` ending on every time, u the exact mean of
    /// each (half) step. The sensitivities obey ṡ0 = f k3'(a) u s0 and ṡf = (k3(a) + f k3'(a) sf) u.
    fn integrate(
        &self,
        start: Epoch,
        a0: f64,
        f: f64,
        attitude: &dyn DragRatio,
        times: &[Epoch],
    ) -> Vec<[f64; 3]> {
        let k3 = |a: f64| self.decay.k3_at(a);
        let dk3 = |a: f64| (k3(a + DK3_STEP_M) - k3(a - DK3_STEP_M)) / (2.0 * DK3_STEP_M);
        let rate = |y: [f64; 3], u: f64| {
            let (k, dk) = (k3(y[0]), dk3(y[0]));
            [f * k * u, f * dk * u * y[1], (k + f * dk * y[2]) * u]
        };
        let mut y = [a0, 1.0, 0.0];
        let mut at = start;
        let mut out = Vec::with_capacity(times.len());
        for target in times {
            let span = target.seconds_since(&at);
            if span > 0.0 {
                let steps = (span / self.settings.max_step_s).ceil().max(1.0);
                let h = span / steps;
                for k in 0..steps as usize {
                    let t0 = at.plus_seconds(k as f64 * h);
                    let (mid, t1) = (t0.plus_seconds(0.5 * h), t0.plus_seconds(h));
                    let r0 = rate(y, attitude.mean_u(&t0, &mid));
                    let ym = [0, 1, 2].map(|i| y[i] + 0.5 * h * r0[i]);
                    let rm = rate(ym, attitude.mean_u(&t0, &t1));
                    y = [0, 1, 2].map(|i| y[i] + h * rm[i]);
                }
                at = *target;
            }
            out.push(y);
        }
        out
    }
}

/// Finite values and strictly increasing epochs.
fn validate(measurements: &[MeanAMeasurement]) -> Result<(), EstimationError> {
    for (index, m) in measurements.iter().enumerate() {
        if !m.mean_a_m.is_finite() {
            return Err(EstimationError::NotFinite {
                index,
                field: "mean_a_m",
                value: m.mean_a_m,
            });
        }
        if index > 0 && m.epoch <= measurements[index - 1].epoch {
            return Err(EstimationError::NonMonotonicEpochs { index });
        }
    }
    Ok(())
}
