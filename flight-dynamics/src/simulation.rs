//! Closed-loop simulation: the receding-horizon LP flying satellites through the high-fidelity
//! propagator (J2..J6, co-rotating drag), seeing only mean elements measured from the simulated
//! osculating states.
//!
//! Every `replan_every_orbits` the controller measures the mean elements of every satellite
//! (one-orbit averaging, optionally from noisy states), forms the relative state (unwrapped Δθ,
//! Δa), re-linearizes about the chief's current mean semi-major axis and the model density there,
//! and solves the LP again over the remaining window — a *shrinking* horizon ending at
//! `horizon_orbits` (the end of the maneuver window), never shorter than what the current Δa needs
//! to be brought back to zero. The first orbits' u are flown as duty cycles: HIGH_DRAG for the
//! fraction (u − u_min)/(u_max − u_min) of each orbit, starting at the orbit's start, LOW_DRAG the
//! rest.

use std::f64::consts::{PI, TAU};
use std::sync::Arc;
use std::time::Instant;

use serde::Serialize;
use thiserror::Error;

use crate::approach::{self, ApproachWatch, ClosestApproach};
use crate::atmosphere::{Atmosphere, AtmosphereError};
use crate::constants::{MU_EARTH_M3_S2, R_EARTH_M};
use crate::decay::{DragProfile, decay_model, effective_density_kg_m3};
use crate::elements::{CartesianState, KeplerianElements};
use crate::estimation::{DragEstimationSettings, DragEstimator, MeanAMeasurement};
use crate::forces::ZonalGravity;
use crate::integrator::IntegratorSettings;
use crate::mean_dynamics::{LinearCoefficients, OrbitError, ReferenceOrbit, j2_secular_rates};
use crate::mean_elements::{AveragingSettings, MeanElements, mean_elements};
use crate::mean_track::{Decay, DragRatio};
use crate::planner::{
    FormationProblem, PlanError, PlanOptions, PlanRequest, PlannerSettings, RelativeState, SlotOutcome,
    Target, TimeGrid, central_angle_rad, choose_slots, floor,
};
use crate::propagator::{AttitudeMode, DensityScale, DragModel, ForceModel, PropagationError, Propagator};
use crate::spacecraft::Spacecraft;

/// GPS-like measurement noise on the osculating states the controller sees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeasurementNoise {
    /// 1-σ position noise per axis [m].
    pub position_sigma_m: f64,
    /// 1-σ velocity noise per axis [m/s].
    pub velocity_sigma_m_s: f64,
    /// Random seed.
    pub seed: u64,
}

/// Uplinks lost at random. Each re-plan is uplinked to every satellite separately; one that
/// does not arrive leaves the satellite flying the plan it last received, from where that plan
/// is now (what is on board, not what the ground last computed). A satellite that has received
/// no plan holds LOW_DRAG, its attitude at deployment.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MissedUplinks {
    /// Probability that a satellite's uplink of a re-plan is lost, in [0, 1].
    pub probability: f64,
    /// Random seed.
    pub seed: u64,
}

/// The largest 1-σ of a drag estimate the closed loop plans with: the area errors it is there
/// to find are ~15%, so an estimate good to 5% already removes most of one.
pub const MAX_FACTOR_SIGMA: f64 = 0.05;

/// How often the closed loop fits the drag factors again [s].
const REESTIMATE_EVERY_S: f64 = 6.0 * 3600.0;

/// A drag factor estimated in the closed loop, and what it was.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DragFactor {
    /// Estimated factor (true decay / model decay).
    pub factor: f64,
    /// Its 1-σ.
    pub sigma: f64,
    /// The truth the simulator flew, averaged over the estimate's window: the density scale times
    /// the satellite's area scale times what the truth's decay is against the controller's model
    /// with the right density (`decay::effective_density_kg_m3` over the model's density at the
    /// chief's first mean a: co-rotation and geodetic altitude, ~0.85 at 440 km / 51.5°).
    pub truth: f64,
    /// When [s since deployment].
    pub t_s: f64,
}

/// When the formation counts as established.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SettleCriteria {
    /// |Δa| below this for every pair [m].
    pub da_tolerance_m: f64,
    /// |Δθ − Δθ*| below this for every pair [rad].
    pub dtheta_tolerance_rad: f64,
    /// Held for this many orbits.
    pub window_orbits: usize,
}

impl Default for SettleCriteria {
    fn default() -> Self {
        Self {
            da_tolerance_m: 100.0,
            dtheta_tolerance_rad: 0.05_f64.to_radians(),
            window_orbits: 30,
        }
    }
}

/// A closed-loop scenario.
#[derive(Debug, Clone)]
pub struct SimulationConfig {
    /// Initial osculating orbit shared by all satellites (altitude a − R_E, e, i, Ω, ω, ν).
    pub initial: KeplerianElements,
    /// Spacecraft (all alike); the low-drag area is u_min times the high-drag one.
    pub spacecraft: Spacecraft,
    /// Targets of satellites 2..n.
    pub targets: Vec<Target>,
    /// Δa bounds [m].
    pub da_min_m: f64,
    /// Δa bounds [m].
    pub da_max_m: f64,
    /// LP tracking weight.
    pub w_theta: f64,
    /// End of the maneuver window [orbits].
    pub horizon_orbits: usize,
    /// Re-plan cadence [orbits].
    pub replan_every_orbits: usize,
    /// Time grid of the re-plans (the canonical uniform one, or graded).
    pub time_grid: TimeGrid,
    /// Start each re-plan's structured solve from the previous one's point, shifted by the
    /// orbits flown since (the same optimum, fewer iterations).
    pub warm_start: bool,
    /// Atmosphere of the truth and of the controller's model.
    pub atmosphere: Arc<dyn Atmosphere>,
    /// Deployment epoch.
    pub epoch: crate::time::Epoch,
    /// True density / model density.
    pub density_scale: DensityScale,
    /// Noise on the measured states.
    pub noise: Option<MeasurementNoise>,
    /// Deployment dispersion: 1-σ velocity per axis [m/s] added to every satellite but the chief,
    /// with its seed.
    pub dispersion: Option<(f64, u64)>,
    /// Where each member starts relative to the chief (a staggered release: Δθ along the track,
    /// Δa, ΔΩ), as offsets of its osculating elements; empty: all deployed together.
    pub offsets: Vec<RelativeState>,
    /// Each satellite's true drag area over the model's (its C_d A/m error), chief first; empty:
    /// all 1. The controller plans with the model's spacecraft.
    pub area_scales: Vec<f64>,
    /// Uplinks lost at random: a satellite whose uplink is lost keeps flying the last plan it
    /// received.
    pub missed_uplinks: Option<MissedUplinks>,
    /// Estimate each satellite's drag factor (true decay / model decay) from its measured mean
    /// a and the attitude it flew, and plan with one k3 per satellite
    /// ([`crate::estimation`]); `None`: plan with the model's k3 for all.
    pub estimate_drag: Option<DragEstimationSettings>,
    /// Hold every satellite's mean altitude (a − R_E) above this [m] in each re-plan: its total
    /// drag within what takes it from its measured altitude down to the floor
    /// ([`crate::planner::floor`], each satellite's own k3 with estimation), over the re-plan's
    /// horizon or, where LOW drag alone reaches the floor sooner, as far as it can
    /// (`FormationProblem::with_drag_budgets_where_reachable`). `None`: no floor (the paper's).
    pub altitude_floor_m: Option<f64>,
    /// The least separation wanted between any two satellites [m]: the re-plans report each
    /// pair's predicted closest approach against it, and the truth's closest approaches
    /// (`SimulationResult::approaches`) count a pair once it is farther apart than it.
    pub min_separation_m: f64,
    /// Keep pairs `min_separation_m` apart in every re-plan (`PlannerSettings::keep_apart`,
    /// best effort: where no plan keeps every pair apart, the one with the bounds that fit).
    pub keep_apart: bool,
    /// Allocate the targets (slots) to the members from the first measurement
    /// ([`crate::planner::choose_slots`]) instead of flying them in the given order.
    pub assign_slots: bool,
    /// Settling criteria.
    pub settle: SettleCriteria,
    /// Extra orbits flown after the window before giving up.
    pub overrun_orbits: usize,
    /// Integrator of the truth.
    pub integrator: IntegratorSettings,
}

/// Why the simulation stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// Every pair held its target for the settling window.
    Converged,
    /// The window (plus overrun) ended first.
    WindowEnded,
}

/// One measurement of the formation, at a re-plan time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sample {
    /// Time since deployment [s].
    pub t_s: f64,
    /// Mean semi-major axis per satellite [m].
    pub mean_a_m: Vec<f64>,
    /// Unwrapped Δθ per member [rad].
    pub dtheta_rad: Vec<f64>,
    /// ΔΩ per member, wrapped to (−π, π] [rad].
    pub draan_rad: Vec<f64>,
    /// Δa per member [m].
    pub da_m: Vec<f64>,
}

/// The outcome of a closed-loop run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimulationResult {
    /// Why it stopped.
    pub stop: StopReason,
    /// Start of the settled window, or the end time if not converged [s].
    pub t_f_s: f64,
    /// LP solves.
    pub replans: usize,
    /// Measurements, one per re-plan.
    pub samples: Vec<Sample>,
    /// u flown per satellite per orbit.
    pub u_per_orbit: Vec<Vec<f64>>,
    /// Chief's mean elements at the end.
    pub final_chief: MeanElements,
    /// Total LP solve wall time [s].
    pub planner_time_s: f64,
    /// Total wall time [s].
    pub wall_time_s: f64,
    /// The targets flown, satellite 2..n (the given ones, or as the slot allocation assigned
    /// them).
    pub targets: Vec<Target>,
    /// Uplinks lost (a satellite's re-plan not received).
    pub uplinks_missed: usize,
    /// Each satellite's last drag estimate (with `estimate_drag`; empty without), chief first;
    /// `None` where there was not yet enough tracking.
    pub drag_estimates: Vec<Option<DragFactor>>,
    /// The slot allocation made from the first measurement (`assign_slots`).
    pub slots: Option<SlotOutcome>,
    /// Every pair's closest approach in the truth (the propagated states, sampled every 30 s
    /// while the pair is near along the track: `approach::ApproachWatch`), counted once the pair
    /// is farther apart than `SimulationConfig::min_separation_m`.
    pub approaches: Vec<ClosestApproach>,
}

impl SimulationResult {
    /// The lowest measured mean altitude (a − R_E) of any satellite up to `until_s` [m]
    /// (∞ with no sample there).
    #[must_use]
    pub fn lowest_altitude_m(&self, until_s: f64) -> f64 {
        self.samples
            .iter()
            .filter(|s| s.t_s <= until_s)
            .flat_map(|s| s.mean_a_m.iter().map(|a| a - R_EARTH_M))
            .fold(f64::INFINITY, f64::min)
    }
}

/// Simulation failures.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimulationError {
    /// The configuration is invalid; names the field.
    #[error("simulation.{field}: {reason}")]
    Config {
        /// Field.
        field: &'static str,
        /// Reason.
        reason: String,
    },
    /// Propagation failed (re-entry, say).
    #[error("propagation at t = {t_days:.2} days: {source}")]
    Propagation {
        /// Time [days].
        t_days: f64,
        /// Cause.
        source: PropagationError,
    },
    /// A re-plan failed.
    #[error("re-plan at t = {t_days:.2} days: {source}")]
    Plan {
        /// Time [days].
        t_days: f64,
        /// Cause.
        source: PlanError,
    },
    /// The chief's orbit left the model's range.
    #[error("reference orbit: {0}")]
    Orbit(String),
}

impl From<OrbitError> for SimulationError {
    fn from(e: OrbitError) -> Self {
        Self::Orbit(e.to_string())
    }
}

impl From<AtmosphereError> for SimulationError {
    fn from(e: AtmosphereError) -> Self {
        Self::Orbit(e.to_string())
    }
}

/// A deterministic normal generator (SplitMix64 + Box–Muller), so runs are reproducible.
#[derive(Debug, Clone)]
pub struct Gaussian {
    state: u64,
}

impl Gaussian {
    /// A generator seeded with `seed`.
    #[must_use]
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }
    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// A uniform deviate in (0, 1).
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    /// A fresh 64-bit seed for another generator.
    pub fn next_seed(&mut self) -> u64 {
        self.next_u64()
    }
    /// A standard normal deviate.
    pub fn normal(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
    }
}

/// The states of `n` satellites deployed at `initial`: the chief exactly there, member j + 2 moved
/// by `offsets[j]` if given (true anomaly by Δθ, a by Δa, Ω by ΔΩ), every member with the
/// `dispersion` (1-σ velocity per axis [m/s], seed) added, reproducibly.
#[must_use]
pub fn deployed(
    initial: &KeplerianElements,
    n: usize,
    dispersion: Option<(f64, u64)>,
    offsets: &[RelativeState],
) -> Vec<CartesianState> {
    let mut states: Vec<CartesianState> = (0..n)
        .map(|p| match p.checked_sub(1).and_then(|j| offsets.get(j)) {
            Some(o) => KeplerianElements {
                a_m: initial.a_m + o.da_m,
                raan_rad: initial.raan_rad + o.draan_rad,
                true_anomaly_rad: initial.true_anomaly_rad + o.dtheta_rad,
                ..*initial
            }
            .to_cartesian(),
            None => initial.to_cartesian(),
        })
        .collect();
    disperse(&mut states, dispersion);
    states
}

/// Add the deployment `dispersion` (1-σ velocity per axis [m/s], seed) to every satellite but
/// the chief, reproducibly.
fn disperse(states: &mut [CartesianState], dispersion: Option<(f64, u64)>) {
    if let Some((sigma, seed)) = dispersion {
        let mut g = Gaussian::new(seed ^ 0xD1B5_4A32_D192_ED03);
        for s in states.iter_mut().skip(1) {
            for k in 0..3 {
                s.v_m_s[k] += sigma * g.normal();
            }
        }
    }
}

/// Move each member so that its mean state relative to the chief is `offsets[j]`. An offset of
/// the osculating elements is not one of the mean elements: J2's short-period terms make the
/// osculating a and i of a satellite depend on where it is along the orbit (a by kilometres at
/// low altitude), so the osculating a, i, true anomaly and node are corrected until the mean ones
/// match (the chief's i, the offsets' a, θ and Ω).
fn place_at_mean_offsets(
    states: &mut [CartesianState],
    offsets: &[RelativeState],
    avg: &AveragingSettings,
) -> Result<(), PropagationError> {
    let chief = mean_elements(&states[0], avg)?;
    for (s, o) in states.iter_mut().skip(1).zip(offsets) {
        // Four corrections take the mean offsets to well under a metre and a microradian.
        for _ in 0..4 {
            let m = mean_elements(s, avg)?;
            let mut k = KeplerianElements::from_cartesian(s);
            k.a_m -= m.a_m - chief.a_m - o.da_m;
            k.true_anomaly_rad -= wrap_pi(m.theta_rad - chief.theta_rad - o.dtheta_rad);
            k.raan_rad -= wrap_pi(m.raan_rad - chief.raan_rad - o.draan_rad);
            // The mean inclination too: a Δi would drift the node apart (J2's cos i).
            k.i_rad -= m.i_rad - chief.i_rad;
            *s = k.to_cartesian();
        }
    }
    Ok(())
}

fn wrap_pi(x: f64) -> f64 {
    let y = x.rem_euclid(TAU);
    if y > PI { y - TAU } else { y }
}

/// Where a closed-loop run is, reported at every measurement (once per re-plan, and once more
/// at the measurement that ends the run).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimProgress {
    /// Orbits flown so far.
    pub orbit: usize,
    /// End of the maneuver window [orbits].
    pub horizon_orbits: usize,
    /// The last orbit the run may reach: the window plus the overrun.
    pub last_orbit: usize,
    /// Time since deployment [s].
    pub t_s: f64,
    /// LP solves so far.
    pub replans: usize,
    /// Orbits every pair has held its target, if it holds it now.
    pub settled_orbits: Option<usize>,
    /// Orbits the target must be held to count as established.
    pub settle_window_orbits: usize,
}

/// Run the closed loop.
pub fn simulate(cfg: &SimulationConfig) -> Result<SimulationResult, SimulationError> {
    simulate_with_progress(cfg, &mut |_| {})
}

/// Run the closed loop, telling `progress` where it is at every measurement (the caller shows
/// it; this crate does no I/O). The result is the same as [`simulate`]'s.
pub fn simulate_with_progress(
    cfg: &SimulationConfig,
    progress: &mut dyn FnMut(SimProgress),
) -> Result<SimulationResult, SimulationError> {
    let wall = Instant::now();
    let n = cfg.targets.len() + 1;
    if n < 2 {
        return Err(SimulationError::Config {
            field: "satellites",
            reason: "at least 2 satellites".into(),
        });
    }
    if cfg.replan_every_orbits == 0 {
        return Err(SimulationError::Config {
            field: "replan_every_orbits",
            reason: "must be at least 1".into(),
        });
    }
    if !cfg.area_scales.is_empty()
        && (cfg.area_scales.len() != n || cfg.area_scales.iter().any(|s| !(s.is_finite() && *s > 0.0)))
    {
        return Err(SimulationError::Config {
            field: "area_scales",
            reason: format!("one positive factor per satellite ({n}), or none"),
        });
    }
    if let Some(m) = cfg.missed_uplinks
        && !(0.0..=1.0).contains(&m.probability)
    {
        return Err(SimulationError::Config {
            field: "missed_uplinks.probability",
            reason: format!("must be within [0, 1], got {}", m.probability),
        });
    }
    let sc = cfg.spacecraft;
    let high = sc.drag_area_per_mass_m2_kg();
    let low = high * sc.u_min() / sc.u_max();
    let area_scale = |p: usize| cfg.area_scales.get(p).copied().unwrap_or(1.0);
    let forces = ForceModel {
        gravity: ZonalGravity::j2_to_j6(),
        drag: Some(DragModel {
            atmosphere: cfg.atmosphere.clone(),
            density_scale: cfg.density_scale,
            epoch: cfg.epoch,
        }),
    };
    let mut props: Vec<Propagator> = (0..n)
        .map(|p| {
            Propagator::new(
                forces.clone(),
                cfg.integrator,
                high * area_scale(p),
                low * area_scale(p),
            )
        })
        .collect::<Result<_, _>>()
        .map_err(|source| SimulationError::Propagation { t_days: 0.0, source })?;
    let avg = AveragingSettings::default();
    let mut states = deployed(&cfg.initial, n, None, &cfg.offsets);
    if cfg.offsets.iter().any(|o| *o != RelativeState::default()) {
        place_at_mean_offsets(&mut states, &cfg.offsets, &avg)
            .map_err(|source| SimulationError::Propagation { t_days: 0.0, source })?;
    }
    disperse(&mut states, cfg.dispersion);
    let mut targets = cfg.targets.clone();
    let mut slots = None;
    let mut rng = cfg.noise.map(|nz| Gaussian { state: nz.seed });
    let mut uplink_rng = cfg
        .missed_uplinks
        .map(|m| Gaussian::new(m.seed ^ 0x6A09_E667_F3BC_C908));
    let mut uplinks_missed = 0usize;
    // What each satellite flies: the plan it last received and the orbit it was planned at.
    let mut on_board: Vec<Option<(Arc<Onboard>, usize)>> = vec![None; n];
    // What the estimator sees: each satellite's measured mean a, and the duty cycles flown.
    let mut tracked: Vec<Vec<MeanAMeasurement>> = vec![Vec::new(); n];
    let mut flown = Flown {
        starts_s: Vec::new(),
        periods_s: Vec::new(),
        duty: vec![Vec::new(); n],
        u_min: sc.u_min(),
        u_max: sc.u_max(),
        epoch: cfg.epoch,
        wheres: vec![Vec::new(); n],
        profiles: vec![Vec::new(); n],
    };
    // With estimation, where each satellite is on its orbit as its tracking says: the last
    // measurement's time, mean θ and θ's rate, to place the attitude flown on the profile.
    let mut located: Vec<Option<(f64, f64, f64)>> = vec![None; n];
    let mut drag_estimates: Vec<Option<DragFactor>> = if cfg.estimate_drag.is_some() {
        vec![None; n]
    } else {
        Vec::new()
    };
    // The model's decay with altitude, about the chief's first mean a (set at the first
    // measurement).
    let mut model_decay: Option<Decay> = None;
    // The truth's decay over the model's with the right density, and the chief's mean a it was
    // computed at (again every kilometre of descent: it follows the density scale height).
    let mut model_bias: Option<(f64, f64)> = None;

    let mut t = 0.0;
    let mut orbit = 0usize;
    let mut samples = Vec::new();
    let mut u_per_orbit: Vec<Vec<f64>> = vec![Vec::new(); n];
    let mut replans = 0usize;
    let mut planner_time_s = 0.0;
    // The previous re-plan's point and the orbit it was planned at.
    let mut warm: Option<(crate::planner::WarmStart, usize)> = None;
    let mut prev_dtheta = vec![0.0; n - 1];
    let mut settled_since: Option<(usize, f64)> = None;
    let last_orbit = cfg.horizon_orbits + cfg.overrun_orbits;
    let settle = cfg.settle;
    // Re-plans are checked too, at tolerances matched to their purpose: a millimetre of Δa and a
    // microradian of Δθ per step are far below what one orbit of flying adds.
    let replan_settings = PlannerSettings {
        max_dynamics_residual_rad: 1e-6,
        max_dynamics_residual_m: 1e-2,
        max_bound_violation: 1e-6,
        min_separation_m: cfg.min_separation_m,
        keep_apart: cfg.keep_apart,
        // The fleet flies whatever the loop sends next: where no plan keeps every pair apart,
        // the one with the bounds that fit (the nightly re-plan's rule), not a stop.
        keep_apart_best_effort: true,
        ..PlannerSettings::default()
    };
    let mut watch = ApproachWatch::new(n, cfg.min_separation_m);
    let (stop, t_f_s, final_chief) = loop {
        // Measure.
        let mut means = Vec::with_capacity(n);
        for s in &states {
            let mut m = *s;
            if let (Some(g), Some(nz)) = (rng.as_mut(), cfg.noise) {
                for k in 0..3 {
                    m.r_m[k] += nz.position_sigma_m * g.normal();
                    m.v_m_s[k] += nz.velocity_sigma_m_s * g.normal();
                }
            }
            means.push(
                mean_elements(&m, &avg).map_err(|source| SimulationError::Propagation {
                    t_days: t / 86_400.0,
                    source,
                })?,
            );
        }
        let chief = means[0];
        if let Some(settings) = cfg.estimate_drag {
            let decay = match &model_decay {
                Some(d) => d.clone(),
                None => {
                    let reference = ReferenceOrbit::from_altitude(chief.a_m - R_EARTH_M, chief.i_rad)?;
                    let c = LinearCoefficients::new(&reference, &sc, cfg.atmosphere.as_ref())?;
                    let d = Decay::following(c.k3_m_per_s, chief.a_m, cfg.atmosphere.clone());
                    model_decay = Some(d.clone());
                    d
                }
            };
            // What the truth's decay is against the controller's model even with the right
            // density: the paper's k3 takes the density at a − R_E and the inertial speed, the
            // propagator flies a co-rotating atmosphere at the geodetic altitude along the
            // eccentric orbit (decay.rs, Gauss's equation along the orbit flown). Only to report
            // the truth beside the estimate; the controller does not see it.
            let bias = match model_bias {
                Some((b, at)) if (at - chief.a_m).abs() < 1e3 => b,
                _ => {
                    let effective = effective_density_kg_m3(&chief, cfg.atmosphere.as_ref(), &cfg.epoch)
                        .map_err(|source| SimulationError::Propagation {
                            t_days: t / 86_400.0,
                            source,
                        })?;
                    let b = effective / cfg.atmosphere.density_kg_m3(chief.a_m - R_EARTH_M)?;
                    model_bias = Some((b, chief.a_m));
                    b
                }
            };
            let now = cfg.epoch.plus_seconds(t);
            for (p, m) in means.iter().enumerate() {
                // The profile the attitude is weighted by: made again every 5 km of descent (its
                // shape follows the density's scale height, ~55 km here), its perigee's term
                // carried from the tracking's eccentricity vector every 6 h between.
                let last = flown.profiles[p].last().copied();
                match last {
                    Some(x) if (x.built_a_m - m.a_m).abs() <= PROFILE_REBUILD_M => {
                        // Without a perigee the profile has no term to carry (and keeps the
                        // time its term counts from).
                        if t - x.t_s >= REESTIMATE_EVERY_S && m.argp_rad.is_some() {
                            flown.profiles[p].push(ProfileAt {
                                profile: x.profile.with_eccentricity_of(m),
                                t_s: t,
                                ..x
                            });
                        }
                    }
                    _ => {
                        let model = decay_model(m, cfg.atmosphere.as_ref(), &now).map_err(|source| {
                            SimulationError::Propagation {
                                t_days: t / 86_400.0,
                                source,
                            }
                        })?;
                        flown.profiles[p].push(ProfileAt {
                            profile: model.profile,
                            t_s: t,
                            built_a_m: m.a_m,
                        });
                    }
                }
                located[p] = Some((t, m.theta_rad, j2_secular_rates(m.a_m, m.e, m.i_rad).1));
                let track = &mut tracked[p];
                track.push(MeanAMeasurement {
                    epoch: now,
                    mean_a_m: m.a_m,
                });
                // Older points than the window never enter a fit again.
                let keep_from = track.partition_point(|x| now.seconds_since(&x.epoch) > settings.window_s);
                track.drain(..keep_from);
            }
            // The factor moves with the density over days: a fit every few hours is as good as one
            // at every re-plan, at a fraction of the cost (scenario 1 re-plans every orbit).
            if drag_estimates.iter().any(Option::is_none)
                || drag_estimates
                    .iter()
                    .flatten()
                    .any(|e| t - e.t_s >= REESTIMATE_EVERY_S)
            {
                let truth_scale = |p: usize| area_scale(p) * bias;
                drag_estimates = estimate_factors(&settings, decay, &tracked, &flown, cfg, &truth_scale, t);
            }
        }
        let mut rel = Vec::with_capacity(n - 1);
        let mut sample = Sample {
            t_s: t,
            mean_a_m: means.iter().map(|m| m.a_m).collect(),
            dtheta_rad: Vec::new(),
            draan_rad: Vec::new(),
            da_m: Vec::new(),
        };
        for j in 0..n - 1 {
            let m = means[j + 1];
            let raw = m.theta_rad - chief.theta_rad;
            let dtheta = raw + TAU * ((prev_dtheta[j] - raw) / TAU).round();
            prev_dtheta[j] = dtheta;
            let draan = wrap_pi(m.raan_rad - chief.raan_rad);
            let da = m.a_m - chief.a_m;
            sample.dtheta_rad.push(dtheta);
            sample.draan_rad.push(draan);
            sample.da_m.push(da);
            rel.push(RelativeState {
                dtheta_rad: dtheta,
                da_m: da,
                draan_rad: draan,
                de_m: crate::relative::relative_eccentricity_m(&chief, &m),
                e_m: crate::relative::own_eccentricity_m(&chief, &m),
                di_rad: m.i_rad - chief.i_rad,
            });
        }
        let on_target = rel.iter().zip(&targets).all(|(r, tg)| {
            r.da_m.abs() < settle.da_tolerance_m
                && (r.dtheta_rad - tg.unwrapped_rad()).abs() < settle.dtheta_tolerance_rad
        });
        samples.push(sample);
        settled_since = if on_target {
            settled_since.or(Some((orbit, t)))
        } else {
            None
        };
        progress(SimProgress {
            orbit,
            horizon_orbits: cfg.horizon_orbits,
            last_orbit,
            t_s: t,
            replans,
            settled_orbits: settled_since.map(|(o, _)| orbit - o),
            settle_window_orbits: settle.window_orbits,
        });
        if let Some((o, ts)) = settled_since
            && orbit - o >= settle.window_orbits
        {
            break (StopReason::Converged, ts, chief);
        }
        if orbit >= last_orbit {
            break (StopReason::WindowEnded, t, chief);
        }

        // Re-plan about the chief's current mean orbit.
        let reference = ReferenceOrbit::from_altitude(chief.a_m - R_EARTH_M, chief.i_rad)?;
        let mut coefficients = LinearCoefficients::new(&reference, &sc, cfg.atmosphere.as_ref())?;
        // With estimation, every satellite's own decay: the chief's factor scales the shared k3,
        // each member's relative to it is its k3 scale. Only once every satellite has an estimate
        // good to `MAX_FACTOR_SIGMA`: one satellite left at the model's k3 among estimated ones
        // would be given a differential decay that is not there.
        let factors: Option<Vec<f64>> = cfg.estimate_drag.and_then(|_| {
            drag_estimates
                .iter()
                .map(|e| e.filter(|e| e.sigma < MAX_FACTOR_SIGMA).map(|e| e.factor))
                .collect()
        });
        if let Some(f) = &factors {
            coefficients.k3_m_per_s *= f[0];
        }
        let ramp = (coefficients.k3_m_per_s * coefficients.period_s).abs() * (sc.u_max() - sc.u_min());
        // Members above the chief need it at LOW drag, members below it at HIGH: they take turns,
        // so the time to bring every Δa to zero is the largest one above plus the largest below.
        let above = rel.iter().map(|r| r.da_m).fold(0.0, f64::max);
        let below = rel.iter().map(|r| -r.da_m).fold(0.0, f64::max);
        let need = ((above + below) / ramp).ceil() as usize;
        let remaining = cfg
            .horizon_orbits
            .saturating_sub(orbit)
            .max(need + 2 * cfg.replan_every_orbits)
            .max(10);
        let request = PlanRequest {
            orbit: reference,
            coefficients,
            n_satellites: n,
            u_min: sc.u_min(),
            u_max: sc.u_max(),
            da_min_m: cfg.da_min_m.min(rel.iter().map(|r| r.da_m).fold(0.0, f64::min)),
            da_max_m: cfg.da_max_m.max(rel.iter().map(|r| r.da_m).fold(0.0, f64::max)),
            horizon_orbits: remaining + 1,
            w_theta: cfg.w_theta,
            targets: targets.clone(),
            initial: rel,
        };
        let options = PlanOptions {
            time_grid: cfg.time_grid,
            enforce_minimum_horizon: false,
            ..PlanOptions::default()
        };
        let plan_err = |source| SimulationError::Plan {
            t_days: t / 86_400.0,
            source,
        };
        let request = if cfg.assign_slots && replans == 0 {
            let choice = choose_slots(&request, options, &replan_settings).map_err(plan_err)?;
            targets = choice.assignment.iter().map(|&s| cfg.targets[s]).collect();
            slots = Some(choice.outcome());
            request.with_assignment(&choice.assignment)
        } else {
            request
        };
        // The floor under each satellite from where it is measured now, in its own k3.
        let budgets = match cfg.altitude_floor_m {
            None => None,
            Some(floor_m) => {
                let k3 = floor::scaled_k3(&coefficients, cfg.atmosphere.as_ref(), chief.a_m - R_EARTH_M);
                let scale = |p: usize| factors.as_ref().map_or(1.0, |f| f[p] / f[0]);
                Some(
                    means
                        .iter()
                        .enumerate()
                        .map(|(p, m)| {
                            floor::drag_budget_orbits(&k3, coefficients.period_s, m.a_m - R_EARTH_M, floor_m)
                                .map(|b| b / scale(p))
                        })
                        .collect::<Result<Vec<f64>, _>>()?,
                )
            }
        };
        let t_plan = Instant::now();
        let start = warm
            .as_ref()
            .filter(|_| cfg.warm_start)
            .map(|(w, at)| (w, (orbit - at) as f64));
        let solve = |request: PlanRequest, start| {
            FormationProblem::with_options(request, options)
                .and_then(|p| match &factors {
                    Some(f) => p.with_k3_scales(f.iter().map(|x| x / f[0]).collect()),
                    None => Ok(p),
                })
                .and_then(|p| match &budgets {
                    // A satellite already at the floor: LOW drag alone takes it under within a
                    // step, so no plan holds it; the loop flies on without the rows.
                    Some(b) => match p.clone().with_drag_budgets_where_reachable(b.clone()) {
                        Err(PlanError::BelowFloor { .. }) => Ok(p),
                        held => held,
                    },
                    None => Ok(p),
                })
                .and_then(|p| p.solve_warm(&replan_settings, start))
        };
        // A window the current state cannot be brought back in (a member's own k3, a Δa bound
        // in the way, lost uplinks late in the window) is lengthened, twice at most: the loop
        // flies on, later than planned, rather than stop.
        let mut result = solve(request.clone(), start);
        let mut horizon = request.horizon_orbits;
        for _ in 0..2 {
            match &result {
                Err(PlanError::SolverFailed { status, .. }) if status.contains("infeasible") => {
                    horizon *= 2;
                    result = solve(
                        PlanRequest {
                            horizon_orbits: horizon,
                            ..request.clone()
                        },
                        None,
                    );
                }
                _ => break,
            }
        }
        let (plan, next) = result.map_err(plan_err)?;
        warm = next.map(|w| (w, orbit));
        planner_time_s += t_plan.elapsed().as_secs_f64();
        replans += 1;
        // Uplink it; a satellite whose uplink is lost keeps what it has.
        let sent = Arc::new(Onboard {
            node_orbits: plan.node_orbits.clone(),
            u: plan.u.clone(),
        });
        for slot in &mut on_board {
            let lost = match (uplink_rng.as_mut(), cfg.missed_uplinks) {
                (Some(g), Some(m)) => g.uniform() < m.probability,
                _ => false,
            };
            if lost {
                uplinks_missed += 1;
            } else {
                *slot = Some((Arc::clone(&sent), orbit));
            }
        }
        // Fly the next orbits as duty cycles.
        let period = TAU * (chief.a_m.powi(3) / MU_EARTH_M3_S2).sqrt();
        let span = plan.node_orbits.last().copied().unwrap_or(0.0);
        let fly = cfg.replan_every_orbits.min(span as usize).max(1);
        for _ in 0..fly {
            let mut schedules: Vec<(AttitudeMode, Vec<(f64, AttitudeMode)>)> =
                vec![(AttitudeMode::LowDrag, Vec::new()); n];
            flown.starts_s.push(t);
            flown.periods_s.push(period);
            for p in 0..n {
                let u = on_board[p]
                    .as_ref()
                    .map_or(sc.u_min(), |(plan, at)| plan.u_at(p, orbit - at))
                    .clamp(sc.u_min(), sc.u_max());
                u_per_orbit[p].push(u);
                flown.duty[p].push((u - sc.u_min()) / (sc.u_max() - sc.u_min()));
                if let (Some((t_m, theta_m, rate)), Some(last)) =
                    (located[p], flown.profiles[p].len().checked_sub(1))
                {
                    flown.wheres[p].push(Where {
                        theta0_rad: theta_m + rate * (t - t_m),
                        rate_rad_s: rate,
                        profile: last,
                    });
                }
                let duty = (u - sc.u_min()) / (sc.u_max() - sc.u_min());
                let t_switch = t + duty * period;
                schedules[p] = if duty <= 0.0 {
                    (AttitudeMode::LowDrag, vec![])
                } else if duty >= 1.0 {
                    (AttitudeMode::HighDrag, vec![])
                } else {
                    (AttitudeMode::HighDrag, vec![(t_switch, AttitudeMode::LowDrag)])
                };
            }
            let prop_err = |t_at: f64| {
                move |source| SimulationError::Propagation {
                    t_days: t_at / 86_400.0,
                    source,
                }
            };
            // Pairs near along the track are sampled on copies of the states, so the fleet flies
            // exactly as it does unwatched.
            let near = watch.screen(t, &states, period);
            if !near.is_empty() {
                let pairs = watch.pairs();
                let involved: Vec<bool> = (1..=n)
                    .map(|q| near.iter().any(|&i| pairs[i].a == q || pairs[i].b == q))
                    .collect();
                let mut probe = states.clone();
                let mut tk = t;
                while tk < t + period {
                    let dt = approach::SAMPLE_S.min(t + period - tk);
                    watch.observe(tk, dt, &probe, &near);
                    for p in (0..n).filter(|&p| involved[p]) {
                        let (first, switches) = &schedules[p];
                        let mode = switches
                            .iter()
                            .rfind(|(at, _)| *at <= tk)
                            .map_or(*first, |(_, m)| *m);
                        let inside: Vec<_> = switches
                            .iter()
                            .copied()
                            .filter(|(at, _)| *at > tk && *at < tk + dt)
                            .collect();
                        probe[p] = props[p]
                            .propagate_schedule(&probe[p], tk, tk + dt, mode, &inside)
                            .map_err(prop_err(tk))?;
                    }
                    tk += dt;
                }
            }
            for p in 0..n {
                let (initial, switches) = &schedules[p];
                states[p] = props[p]
                    .propagate_schedule(&states[p], t, t + period, *initial, switches)
                    .map_err(prop_err(t))?;
            }
            t += period;
            orbit += 1;
        }
    };
    Ok(SimulationResult {
        stop,
        t_f_s,
        replans,
        samples,
        u_per_orbit,
        final_chief,
        planner_time_s,
        wall_time_s: wall.elapsed().as_secs_f64(),
        targets,
        uplinks_missed,
        drag_estimates,
        slots,
        approaches: watch.pairs().to_vec(),
    })
}

/// The duty cycles flown: orbit k starts at `starts_s[k]` (seconds since `epoch`), lasts
/// `periods_s[k]`, and satellite p flies HIGH_DRAG for the fraction `duty[p][k]` of it from its
/// start, LOW_DRAG the rest (and LOW_DRAG outside the orbits recorded). With estimation, also
/// where on its orbit each satellite flew each orbit (`wheres[p][k]`, from its tracking), so the
/// estimator counts the attitude as mean a feels it: a HIGH_DRAG window about a node takes ~15%
/// more than its share of the orbit's time at 51.5° (`decay::DragProfile`). The orbits start at
/// the ascending node at first and drift off it (they last a Keplerian period, a little less than
/// θ takes to go round).
#[derive(Debug, Clone)]
struct Flown {
    starts_s: Vec<f64>,
    periods_s: Vec<f64>,
    duty: Vec<Vec<f64>>,
    u_min: f64,
    u_max: f64,
    epoch: crate::time::Epoch,
    wheres: Vec<Vec<Where>>,
    profiles: Vec<Vec<ProfileAt>>,
}

/// Descent after which a satellite's drag profile is made again [m]: its harmonics and its
/// perigee's scale a/H + 3 follow the density's scale height H (~55 km at 440 km), a few per
/// cent over 5 km, against the ~15% the profile is there to count.
const PROFILE_REBUILD_M: f64 = 5e3;

/// A satellite's drag profile as of `t_s` (seconds since the epoch), made at mean a
/// `built_a_m`.
#[derive(Debug, Clone, Copy)]
struct ProfileAt {
    profile: DragProfile,
    t_s: f64,
    built_a_m: f64,
}

/// Where a satellite began an orbit flown: its mean argument of latitude and rate, as its last
/// measurement carried there, and the index of the profile current then.
#[derive(Debug, Clone, Copy)]
struct Where {
    theta0_rad: f64,
    rate_rad_s: f64,
    profile: usize,
}

/// One satellite's attitude flown, as the estimator reads it.
struct FlownBy<'a> {
    flown: &'a Flown,
    p: usize,
}

impl FlownBy<'_> {
    /// (∫ w dt, ∫ w dt over HIGH_DRAG) in [a, b] (seconds since the epoch), w the drag profile
    /// along the orbit where it was flown (1 on orbits not located, and outside those recorded).
    fn weighted_seconds(&self, a: f64, b: f64) -> (f64, f64) {
        let f = self.flown;
        let (Some(duty), Some(wheres), Some(profiles)) =
            (f.duty.get(self.p), f.wheres.get(self.p), f.profiles.get(self.p))
        else {
            return (b - a, 0.0);
        };
        if wheres.len() != f.starts_s.len() {
            return (b - a, self.high_seconds(a, b));
        }
        let first = f.starts_s.partition_point(|&s| s <= a).saturating_sub(1);
        let (mut total, mut high, mut covered) = (0.0, 0.0, 0.0);
        for k in first..f.starts_s.len() {
            let s = f.starts_s[k];
            if s >= b {
                break;
            }
            let (w, at) = (wheres[k], profiles[wheres[k].profile]);
            let piece = |x: f64, y: f64| {
                if y <= x {
                    return 0.0;
                }
                let theta = w.theta0_rad + w.rate_rad_s * (x - s);
                at.profile.integral_s(theta, w.rate_rad_s, y - x, x - at.t_s)
            };
            let (x, y) = (s.max(a), (s + f.periods_s[k]).min(b));
            if y <= x {
                continue;
            }
            total += piece(x, y);
            covered += y - x;
            let e = s + duty.get(k).copied().unwrap_or(0.0) * f.periods_s[k];
            high += piece(x, e.min(y));
        }
        // Outside the orbits recorded: the same drag all round, LOW_DRAG.
        (total + (b - a - covered).max(0.0), high)
    }

    /// The drag profile where the satellite was at `x` (seconds since the epoch), 1 where not
    /// located.
    fn weight_at(&self, x: f64) -> f64 {
        let f = self.flown;
        let (Some(wheres), Some(profiles)) = (f.wheres.get(self.p), f.profiles.get(self.p)) else {
            return 1.0;
        };
        let Some(k) = f.starts_s.partition_point(|&s| s <= x).checked_sub(1) else {
            return 1.0;
        };
        match wheres.get(k) {
            Some(w) if wheres.len() == f.starts_s.len() && x < f.starts_s[k] + f.periods_s[k] => {
                let at = profiles[w.profile];
                at.profile
                    .at(w.theta0_rad + w.rate_rad_s * (x - f.starts_s[k]), x - at.t_s)
            }
            _ => 1.0,
        }
    }

    /// Seconds of HIGH_DRAG in [a, b] (seconds since the epoch), exactly.
    fn high_seconds(&self, a: f64, b: f64) -> f64 {
        let f = self.flown;
        let Some(duty) = f.duty.get(self.p) else {
            return 0.0;
        };
        let first = f.starts_s.partition_point(|&s| s <= a).saturating_sub(1);
        let mut high = 0.0;
        for k in first..f.starts_s.len() {
            let s = f.starts_s[k];
            if s >= b {
                break;
            }
            let e = s + duty.get(k).copied().unwrap_or(0.0) * f.periods_s[k];
            high += (e.min(b) - s.max(a)).max(0.0);
        }
        high
    }

    /// HIGH_DRAG at `x` (seconds since the epoch).
    fn high_at(&self, x: f64) -> bool {
        let f = self.flown;
        let Some(duty) = f.duty.get(self.p) else {
            return false;
        };
        let pp = f.starts_s.partition_point(|&s| s <= x);
        pp.checked_sub(1).is_some_and(|k| {
            let s = f.starts_s[k];
            x < s + f.periods_s[k] && x < s + duty.get(k).copied().unwrap_or(0.0) * f.periods_s[k]
        })
    }
}

impl DragRatio for FlownBy<'_> {
    fn u_at(&self, t: &crate::time::Epoch) -> f64 {
        let x = t.seconds_since(&self.flown.epoch);
        let u = if self.high_at(x) {
            self.flown.u_max
        } else {
            self.flown.u_min
        };
        u * self.weight_at(x)
    }

    fn mean_u(&self, a: &crate::time::Epoch, b: &crate::time::Epoch) -> f64 {
        let (x, y) = (
            a.seconds_since(&self.flown.epoch),
            b.seconds_since(&self.flown.epoch),
        );
        if y <= x {
            return self.u_at(a);
        }
        let (total, high) = self.weighted_seconds(x, y);
        (self.flown.u_min * total + (self.flown.u_max - self.flown.u_min) * high) / (y - x)
    }
}

/// Each satellite's drag factor from its tracked mean a, where the window holds enough.
fn estimate_factors(
    settings: &DragEstimationSettings,
    decay: Decay,
    tracked: &[Vec<MeanAMeasurement>],
    flown: &Flown,
    cfg: &SimulationConfig,
    truth_scale: &dyn Fn(usize) -> f64,
    t_s: f64,
) -> Vec<Option<DragFactor>> {
    let Ok(estimator) = DragEstimator::new(*settings, decay) else {
        return vec![None; tracked.len()];
    };
    tracked
        .iter()
        .enumerate()
        .map(|(p, track)| {
            let e = estimator.estimate(track, &FlownBy { flown, p }).ok()?;
            // The truth, averaged over the window's measurements.
            let truth = track
                .iter()
                .map(|m| cfg.density_scale.at(m.epoch.seconds_since(&cfg.epoch)))
                .sum::<f64>()
                / track.len() as f64
                * truth_scale(p);
            Some(DragFactor {
                factor: e.factor,
                sigma: e.sigma,
                truth,
                t_s,
            })
        })
        .collect()
}

/// A plan as a satellite holds it: its nodes and every satellite's u per step.
#[derive(Debug)]
struct Onboard {
    node_orbits: Vec<f64>,
    u: Vec<Vec<f64>>,
}

impl Onboard {
    /// Satellite p's u in the orbit `o` orbits after the plan's start: the step whose start node
    /// is the last one at or before it (steps may span several orbits on a graded grid); past
    /// the plan's end, its last step's u, held as the last command on board.
    fn u_at(&self, p: usize, o: usize) -> f64 {
        let step = self
            .node_orbits
            .partition_point(|&x| x <= o as f64)
            .saturating_sub(1);
        let u = &self.u[p];
        u[step.min(u.len() - 1)]
    }
}

/// Spherical distance [m] between the chief and a member at their final mean relative state,
/// at the chief's mean semi-major axis (see [`central_angle_rad`]).
#[must_use]
pub fn spherical_distance_m(chief: &MeanElements, draan_rad: f64, dtheta_rad: f64) -> f64 {
    central_angle_rad(draan_rad, dtheta_rad, chief.i_rad) * chief.a_m
}

/// Convenience: the initial elements of a deployment at `altitude_m` with eccentricity `e` and
/// inclination `i_rad` (Ω = ω = ν = 0).
#[must_use]
pub fn deployment(altitude_m: f64, e: f64, i_rad: f64) -> KeplerianElements {
    KeplerianElements {
        a_m: R_EARTH_M + altitude_m,
        e,
        i_rad,
        raan_rad: 0.0,
        argp_rad: 0.0,
        true_anomaly_rad: 0.0,
    }
}
