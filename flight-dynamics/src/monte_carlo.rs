//! Monte Carlo over the closed loop: how sure a plan is.
//!
//! Every run flies the same scenario ([`SimulationConfig`]) through the high-fidelity simulator
//! with its own draw of what the plan cannot know: the density error (uniform within
//! ±`density_spread`, and optionally moving with the solar cycle and the Sun's rotation), each
//! satellite's drag-area error (uniform within ±`area_spread`), GPS tracking noise, deployment
//! dispersion, and lost uplinks. Run k's draw depends only on the seed and k, so a campaign is
//! reproducible whatever the number of worker threads; runs are spread over `threads` workers,
//! each taking the next run not yet started.
//!
//! The campaign also flies the scenario as given (the *nominal* run): the final ΔΩ of each member
//! is then reported against the nominal one, because the closed loop does not target ΔΩ — it
//! follows from the Δθ flown — so what the uncertainty costs is the difference.

use std::f64::consts::TAU;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use serde::Serialize;
use thiserror::Error;

use crate::estimation::DragEstimationSettings;
use crate::propagator::DensityScale;
use crate::simulation::{
    DragFactor, Gaussian, MeasurementNoise, MissedUplinks, SimulationConfig, SimulationResult, StopReason,
    simulate,
};

/// Half the natural log of the density ratio between solar maximum and minimum near 400–500 km,
/// where it is about an order of magnitude (Emmert, "Thermospheric mass density: A review",
/// Adv. Space Res. 56 (2015), §4.1: "a factor of ~10 at 400 km over the solar cycle").
pub const SOLAR_CYCLE_LOG_AMPLITUDE: f64 = 1.151_292_546_497_022_8; // ln(10) / 2

/// The 27-day rotation's log amplitude: F10.7 swings by about ±20% over a rotation near
/// solar maximum and density near 400 km follows it with roughly half that relative amplitude
/// (Emmert 2015, §4.2), so ±10%: ln(1.1).
pub const SOLAR_ROTATION_LOG_AMPLITUDE: f64 = 0.095_310_179_804_324_87;

/// What a campaign draws.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MonteCarloSettings {
    /// Runs (beside the nominal one).
    pub runs: usize,
    /// Seed of the campaign.
    pub seed: u64,
    /// The density error at the start is uniform in [1 − s, 1 + s] (0: the scenario's own).
    pub density_spread: f64,
    /// Let the density move with the solar cycle (random phase) and the Sun's 27-day rotation
    /// (random phase), from the start's error ([`DensityScale::SolarActivity`]).
    pub solar_activity: bool,
    /// Each satellite's drag area error is uniform in [1 − s, 1 + s] (0: none).
    pub area_spread: f64,
    /// GPS tracking noise, 1-σ per axis [m] (0: the scenario's own).
    pub position_sigma_m: f64,
    /// GPS tracking noise, 1-σ per axis [m/s].
    pub velocity_sigma_m_s: f64,
    /// Deployment dispersion, 1-σ velocity per axis [m/s] (0: the scenario's own).
    pub dispersion_m_s: f64,
    /// Probability that a satellite's uplink of a re-plan is lost (0: none).
    pub missed_uplink_probability: f64,
    /// Estimate each satellite's drag factor in the loop and plan with it
    /// ([`SimulationConfig::estimate_drag`], the default estimator settings but for σ_a).
    pub estimate_drag: bool,
    /// Worker threads (at least 1).
    pub threads: usize,
}

impl Default for MonteCarloSettings {
    fn default() -> Self {
        Self {
            runs: 20,
            seed: 1,
            density_spread: 0.3,
            solar_activity: true,
            area_spread: 0.15,
            position_sigma_m: 5.0,
            velocity_sigma_m_s: 0.005,
            dispersion_m_s: 0.05,
            missed_uplink_probability: 0.05,
            estimate_drag: false,
            threads: std::thread::available_parallelism().map_or(1, usize::from),
        }
    }
}

/// A campaign that cannot run; names the setting.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("monte_carlo.{field}: {reason}")]
pub struct MonteCarloError {
    /// The setting.
    pub field: &'static str,
    /// Why.
    pub reason: String,
}

/// One run's draw.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Draw {
    /// Run index (0-based).
    pub run: usize,
    /// The density error at the start (true / model).
    pub density_scale: f64,
    /// The solar cycle's phase at the start, if the density moves with it [rad].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub solar_cycle_phase_rad: Option<f64>,
    /// Each satellite's drag area error, chief first (empty: none).
    pub area_scales: Vec<f64>,
}

/// How one run ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunOutcome {
    /// What was drawn.
    pub draw: Draw,
    /// Why it stopped; `None` if it failed (see `error`).
    pub stop: Option<StopReason>,
    /// Why it failed (a re-plan or the propagation).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// When the formation was established (start of the settled window) [s].
    pub t_f_s: Option<f64>,
    /// Each member's final Δθ − Δθ* (unwrapped target) [rad].
    pub dtheta_error_rad: Vec<f64>,
    /// Each member's final ΔΩ [rad].
    pub draan_rad: Vec<f64>,
    /// Each member's final ΔΩ − the nominal run's [rad] (filled in by the campaign).
    pub draan_error_rad: Vec<f64>,
    /// Re-plans.
    pub replans: usize,
    /// Uplinks lost.
    pub uplinks_missed: usize,
    /// Each satellite's last drag estimate, with the truth (with `estimate_drag`).
    pub drag_estimates: Vec<Option<DragFactor>>,
    /// Wall time of the run [s].
    pub wall_time_s: f64,
}

impl RunOutcome {
    /// The run established the formation.
    #[must_use]
    pub fn succeeded(&self) -> bool {
        self.stop == Some(StopReason::Converged)
    }

    fn of(draw: Draw, result: Result<SimulationResult, String>) -> Self {
        match result {
            Ok(r) => {
                let last = r.samples.last();
                let dtheta_error_rad = last.map_or_else(Vec::new, |s| {
                    s.dtheta_rad
                        .iter()
                        .zip(&r.targets)
                        .map(|(d, t)| d - t.unwrapped_rad())
                        .collect()
                });
                Self {
                    draw,
                    stop: Some(r.stop),
                    error: None,
                    t_f_s: (r.stop == StopReason::Converged).then_some(r.t_f_s),
                    dtheta_error_rad,
                    draan_rad: last.map_or_else(Vec::new, |s| s.draan_rad.clone()),
                    draan_error_rad: Vec::new(),
                    replans: r.replans,
                    uplinks_missed: r.uplinks_missed,
                    drag_estimates: r.drag_estimates,
                    wall_time_s: r.wall_time_s,
                }
            }
            Err(e) => Self {
                draw,
                stop: None,
                error: Some(e),
                t_f_s: None,
                dtheta_error_rad: Vec::new(),
                draan_rad: Vec::new(),
                draan_error_rad: Vec::new(),
                replans: 0,
                uplinks_missed: 0,
                drag_estimates: Vec::new(),
                wall_time_s: 0.0,
            },
        }
    }
}

/// Quantiles of a sample (nearest rank); `None` where the sample is empty.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quantiles {
    /// 5th percentile.
    pub p5: f64,
    /// Median.
    pub p50: f64,
    /// 95th percentile.
    pub p95: f64,
    /// Largest.
    pub max: f64,
}

impl Quantiles {
    /// Nearest-rank quantiles of `values` (NaNs dropped).
    #[must_use]
    pub fn of(values: &[f64]) -> Option<Self> {
        let mut v: Vec<f64> = values.iter().copied().filter(|x| !x.is_nan()).collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        let rank = |q: f64| v[((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1];
        Some(Self {
            p5: rank(0.05),
            p50: rank(0.5),
            p95: rank(0.95),
            max: v[v.len() - 1],
        })
    }
}

/// A campaign's summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloSummary {
    /// Runs.
    pub runs: usize,
    /// Runs that established the formation.
    pub succeeded: usize,
    /// Runs whose window ended first.
    pub window_ended: usize,
    /// Runs that failed (a re-plan or the propagation).
    pub failed: usize,
    /// t_f over the runs that succeeded [s].
    pub t_f_s: Option<Quantiles>,
    /// |Δθ − Δθ*| at the end, over every member of every run that succeeded [rad].
    pub dtheta_error_rad: Option<Quantiles>,
    /// |ΔΩ − ΔΩ_nominal| at the end, likewise [rad].
    pub draan_error_rad: Option<Quantiles>,
    /// |f̂ − f| / σ of every satellite's last drag estimate in every run (with `estimate_drag`):
    /// how well the stated uncertainty covers the truth.
    pub drag_estimate_z: Option<Quantiles>,
    /// |f̂ − f| of the same estimates.
    pub drag_estimate_error: Option<Quantiles>,
}

/// A campaign's result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloResult {
    /// The scenario flown as given.
    pub nominal: RunOutcome,
    /// The runs, in order.
    pub runs: Vec<RunOutcome>,
    /// Their summary.
    pub summary: MonteCarloSummary,
    /// Wall time of the campaign [s].
    pub wall_time_s: f64,
}

/// A validated campaign.
#[derive(Debug, Clone)]
pub struct MonteCarlo {
    base: SimulationConfig,
    settings: MonteCarloSettings,
}

impl MonteCarlo {
    /// A campaign over `base`, checked.
    ///
    /// # Errors
    /// A setting out of range, named.
    pub fn new(base: SimulationConfig, settings: MonteCarloSettings) -> Result<Self, MonteCarloError> {
        let err = |field, reason: String| Err(MonteCarloError { field, reason });
        if settings.runs == 0 {
            return err("runs", "must be at least 1".into());
        }
        if settings.threads == 0 {
            return err("threads", "must be at least 1".into());
        }
        for (field, v) in [
            ("density_spread", settings.density_spread),
            ("area_spread", settings.area_spread),
        ] {
            if !(v.is_finite() && (0.0..1.0).contains(&v)) {
                return err(field, format!("must be within [0, 1), got {v}"));
            }
        }
        for (field, v) in [
            ("position_sigma_m", settings.position_sigma_m),
            ("velocity_sigma_m_s", settings.velocity_sigma_m_s),
            ("dispersion_m_s", settings.dispersion_m_s),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return err(field, format!("must be ≥ 0, got {v}"));
            }
        }
        let p = settings.missed_uplink_probability;
        if !(p.is_finite() && (0.0..1.0).contains(&p)) {
            return err(
                "missed_uplink_probability",
                format!("must be within [0, 1), got {p}"),
            );
        }
        let mut base = base;
        // The nominal run is planned as the draws are: with estimation if they are.
        if settings.estimate_drag && base.estimate_drag.is_none() {
            base.estimate_drag = Some(DragEstimationSettings {
                sigma_a_m: base.noise.map_or(mean_a_sigma_m(0.0, 0.0), |nz| {
                    mean_a_sigma_m(nz.position_sigma_m, nz.velocity_sigma_m_s)
                }),
                ..DragEstimationSettings::default()
            });
        }
        Ok(Self { base, settings })
    }

    /// The settings.
    #[must_use]
    pub fn settings(&self) -> &MonteCarloSettings {
        &self.settings
    }

    /// Run k's configuration and draw: a function of the seed and k only.
    #[must_use]
    pub fn draw(&self, run: usize) -> (SimulationConfig, Draw) {
        let s = &self.settings;
        // SplitMix64 of the seed and the run: independent-looking seeds from consecutive runs.
        let mix = |x: u64| Gaussian::new(x).next_seed();
        let seed = mix(s.seed ^ mix(run as u64 + 1));
        let mut g = Gaussian::new(seed);
        let mut cfg = self.base.clone();
        let n = cfg.targets.len() + 1;
        // Draws are taken in a fixed order whatever is switched on, so switching one perturbation
        // off leaves the others' draws unchanged.
        let density_u = g.uniform();
        let cycle_phase = TAU * g.uniform();
        let rotation_phase = TAU * g.uniform();
        let areas: Vec<f64> = (0..n).map(|_| g.uniform()).collect();
        let (noise_seed, dispersion_seed, uplink_seed) = (g.next_seed(), g.next_seed(), g.next_seed());

        let base_scale = cfg.density_scale.at(0.0);
        let scale = if s.density_spread > 0.0 {
            1.0 + s.density_spread * (2.0 * density_u - 1.0)
        } else {
            base_scale
        };
        cfg.density_scale = if s.solar_activity {
            DensityScale::SolarActivity {
                scale,
                cycle_log_amplitude: SOLAR_CYCLE_LOG_AMPLITUDE,
                cycle_phase_rad: cycle_phase,
                rotation_log_amplitude: SOLAR_ROTATION_LOG_AMPLITUDE,
                rotation_phase_rad: rotation_phase,
            }
        } else if s.density_spread > 0.0 {
            DensityScale::Constant(scale)
        } else {
            cfg.density_scale
        };
        if s.area_spread > 0.0 {
            cfg.area_scales = areas
                .iter()
                .map(|u| 1.0 + s.area_spread * (2.0 * u - 1.0))
                .collect();
        }
        if s.position_sigma_m > 0.0 || s.velocity_sigma_m_s > 0.0 {
            cfg.noise = Some(MeasurementNoise {
                position_sigma_m: s.position_sigma_m,
                velocity_sigma_m_s: s.velocity_sigma_m_s,
                seed: noise_seed,
            });
        } else if let Some(nz) = cfg.noise.as_mut() {
            nz.seed = noise_seed;
        }
        if s.dispersion_m_s > 0.0 {
            cfg.dispersion = Some((s.dispersion_m_s, dispersion_seed));
        } else if let Some(d) = cfg.dispersion.as_mut() {
            d.1 = dispersion_seed;
        }
        if let (Some(est), Some(nz)) = (cfg.estimate_drag.as_mut(), cfg.noise) {
            est.sigma_a_m = mean_a_sigma_m(nz.position_sigma_m, nz.velocity_sigma_m_s);
        }
        if s.missed_uplink_probability > 0.0 {
            cfg.missed_uplinks = Some(MissedUplinks {
                probability: s.missed_uplink_probability,
                seed: uplink_seed,
            });
        }
        let draw = Draw {
            run,
            density_scale: scale,
            solar_cycle_phase_rad: s.solar_activity.then_some(cycle_phase),
            area_scales: cfg.area_scales.clone(),
        };
        (cfg, draw)
    }

    /// Fly the nominal run and every drawn one, `settings.threads` at a time, telling `progress`
    /// (runs finished, runs in all, the nominal one included) after each.
    #[must_use]
    pub fn run(&self, progress: &(dyn Fn(usize, usize) + Sync)) -> MonteCarloResult {
        let wall = std::time::Instant::now();
        let total = self.settings.runs + 1;
        let next = AtomicUsize::new(0);
        let done = AtomicUsize::new(0);
        let outcomes: Mutex<Vec<Option<RunOutcome>>> = Mutex::new(vec![None; total]);
        let workers = self.settings.threads.min(total);
        std::thread::scope(|scope| {
            for _ in 0..workers {
                scope.spawn(|| {
                    loop {
                        let k = next.fetch_add(1, Ordering::Relaxed);
                        if k >= total {
                            break;
                        }
                        // Index 0 is the nominal run, the scenario as given.
                        let (cfg, draw) = if k == 0 {
                            let d = Draw {
                                run: 0,
                                density_scale: self.base.density_scale.at(0.0),
                                solar_cycle_phase_rad: None,
                                area_scales: self.base.area_scales.clone(),
                            };
                            (self.base.clone(), d)
                        } else {
                            self.draw(k - 1)
                        };
                        let outcome = RunOutcome::of(draw, simulate(&cfg).map_err(|e| e.to_string()));
                        if let Ok(mut all) = outcomes.lock() {
                            all[k] = Some(outcome);
                        }
                        progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
                    }
                });
            }
        });
        let mut all: Vec<RunOutcome> = outcomes
            .into_inner()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .into_iter()
            .flatten()
            .collect();
        let nominal = all.remove(0);
        for r in &mut all {
            if !r.draan_rad.is_empty() && r.draan_rad.len() == nominal.draan_rad.len() {
                r.draan_error_rad = r
                    .draan_rad
                    .iter()
                    .zip(&nominal.draan_rad)
                    .map(|(a, b)| a - b)
                    .collect();
            }
        }
        let summary = summarize(&all);
        MonteCarloResult {
            nominal,
            runs: all,
            summary,
            wall_time_s: wall.elapsed().as_secs_f64(),
        }
    }
}

/// The summary of a campaign's runs.
#[must_use]
pub fn summarize(runs: &[RunOutcome]) -> MonteCarloSummary {
    let ok: Vec<&RunOutcome> = runs.iter().filter(|r| r.succeeded()).collect();
    let t_f: Vec<f64> = ok.iter().filter_map(|r| r.t_f_s).collect();
    let dtheta: Vec<f64> = ok
        .iter()
        .flat_map(|r| r.dtheta_error_rad.iter().map(|x| x.abs()))
        .collect();
    let draan: Vec<f64> = ok
        .iter()
        .flat_map(|r| r.draan_error_rad.iter().map(|x| x.abs()))
        .collect();
    let estimates = || runs.iter().flat_map(|r| r.drag_estimates.iter().flatten());
    let z: Vec<f64> = estimates()
        .map(|e| (e.factor - e.truth).abs() / e.sigma)
        .collect();
    let est: Vec<f64> = estimates().map(|e| (e.factor - e.truth).abs()).collect();
    MonteCarloSummary {
        runs: runs.len(),
        succeeded: ok.len(),
        window_ended: runs
            .iter()
            .filter(|r| r.stop == Some(StopReason::WindowEnded))
            .count(),
        failed: runs.iter().filter(|r| r.stop.is_none()).count(),
        t_f_s: Quantiles::of(&t_f),
        dtheta_error_rad: Quantiles::of(&dtheta),
        draan_error_rad: Quantiles::of(&draan),
        drag_estimate_z: Quantiles::of(&z),
        drag_estimate_error: Quantiles::of(&est),
    }
}

/// The 1-σ error of a mean a measured from one GPS state with `position_sigma_m` /
/// `velocity_sigma_m_s` per axis, for the estimator: the vis-viva sensitivity of a,
/// δa = 2a² (v δv/μ + δr/r²), at 400 km is ≈ 2.3 δr + 1780 s · δv (so 5 m / 5 mm/s gives ~15 m);
/// taken as 2.5 δr + 1800 s δv in quadrature, with a 2 m floor for the averaging itself.
#[must_use]
pub fn mean_a_sigma_m(position_sigma_m: f64, velocity_sigma_m_s: f64) -> f64 {
    (2.5 * position_sigma_m)
        .hypot(1800.0 * velocity_sigma_m_s)
        .max(2.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank_quantiles_of_one_to_a_hundred() {
        // Nearest rank: p5 is the 5th value, the median the 50th, p95 the 95th.
        let v: Vec<f64> = (1..=100).map(f64::from).collect();
        let q = Quantiles::of(&v).unwrap();
        assert!((q.p5 - 5.0).abs() < 1e-12 && (q.p50 - 50.0).abs() < 1e-12);
        assert!((q.p95 - 95.0).abs() < 1e-12 && (q.max - 100.0).abs() < 1e-12);
        assert!(Quantiles::of(&[]).is_none());
    }
}
