//! Cowell propagation of one satellite: zonal gravity, drag with an attitude-dependent area
//! switched at exact times, adaptive RKF7(8).

use std::sync::Arc;

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::atmosphere::{Atmosphere, AtmosphereError};
use crate::elements::CartesianState;
use crate::forces::{ZonalGravity, drag_acceleration};
use crate::integrator::{IntegratorError, IntegratorSettings, Rkf78, State};

/// The two attitude configurations of a drag-modulating satellite.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "SCREAMING_SNAKE_CASE")]
pub enum AttitudeMode {
    /// High-drag attitude (area A_high).
    HighDrag,
    /// Low-drag attitude (area A_low = u_min A_high).
    LowDrag,
}

/// A multiplicative factor on the model density, to test robustness to a wrong atmosphere.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum DensityScale {
    /// ρ_true = s ρ_model.
    Constant(f64),
    /// s(t) = mean + amplitude · sin(2π t / period + phase), t from the propagation epoch.
    Sinusoidal {
        /// Mean factor.
        mean: f64,
        /// Amplitude.
        amplitude: f64,
        /// Period [s].
        period_s: f64,
        /// Phase [rad].
        phase_rad: f64,
    },
    /// Solar activity seen from the start of a run: the density of the solar cycle's phase at
    /// the start, times `scale`, then changing as the cycle and the Sun's rotation move on,
    /// s(t) = scale · exp(c (sin(ω_c t + φ_c) − sin φ_c) + r sin(ω_r t + φ_r)), with the periods
    /// [`SOLAR_CYCLE_S`] and [`SOLAR_ROTATION_S`]. The model is taken as right at the start but
    /// for `scale` (operators pick the table for today's activity), and wrong more and more as
    /// the cycle moves on.
    SolarActivity {
        /// Density error at the start (true / model).
        scale: f64,
        /// c: half the natural log of the solar-maximum / solar-minimum density ratio.
        cycle_log_amplitude: f64,
        /// φ_c: the cycle's phase at the start [rad].
        cycle_phase_rad: f64,
        /// r: the 27-day rotation's log amplitude.
        rotation_log_amplitude: f64,
        /// φ_r: the rotation's phase at the start [rad].
        rotation_phase_rad: f64,
    },
}

/// The mean length of the solar (Schwabe) cycle, 11 years [s] (Hathaway, "The Solar Cycle",
/// Living Rev. Sol. Phys. 12, 4 (2015): cycles average 11 years).
pub const SOLAR_CYCLE_S: f64 = 11.0 * 365.25 * 86_400.0;

/// The Sun's synodic rotation period seen from the Earth, 27 days [s], which modulates F10.7 and
/// with it the thermospheric density (Hathaway 2015, §2).
pub const SOLAR_ROTATION_S: f64 = 27.0 * 86_400.0;

impl DensityScale {
    /// The factor at `t_s`.
    #[must_use]
    pub fn at(&self, t_s: f64) -> f64 {
        match *self {
            Self::Constant(s) => s,
            Self::Sinusoidal {
                mean,
                amplitude,
                period_s,
                phase_rad,
            } => mean + amplitude * (std::f64::consts::TAU * t_s / period_s + phase_rad).sin(),
            Self::SolarActivity {
                scale,
                cycle_log_amplitude,
                cycle_phase_rad,
                rotation_log_amplitude,
                rotation_phase_rad,
            } => {
                let tau = std::f64::consts::TAU;
                let cycle = (tau * t_s / SOLAR_CYCLE_S + cycle_phase_rad).sin() - cycle_phase_rad.sin();
                let rotation = (tau * t_s / SOLAR_ROTATION_S + rotation_phase_rad).sin();
                scale * (cycle_log_amplitude * cycle + rotation_log_amplitude * rotation).exp()
            }
        }
    }
}

/// Drag configuration of the force model.
#[derive(Debug, Clone)]
pub struct DragModel {
    /// Density model.
    pub atmosphere: Arc<dyn Atmosphere>,
    /// Density scale factor (true / model).
    pub density_scale: DensityScale,
    /// The instant of t = 0 (for the Sun, in local-time models).
    pub epoch: crate::time::Epoch,
}

/// The force model: gravity and, optionally, drag.
#[derive(Debug, Clone)]
pub struct ForceModel {
    /// Gravity field.
    pub gravity: ZonalGravity,
    /// Drag; `None` for a drag-free propagation.
    pub drag: Option<DragModel>,
}

/// Propagation failures.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PropagationError {
    /// The integrator failed.
    #[error(transparent)]
    Integrator(#[from] IntegratorError),
    /// The satellite left the atmosphere model's range (re-entry, typically).
    #[error("atmosphere: {0}")]
    Atmosphere(#[from] AtmosphereError),
    /// Switch times not sorted or outside the span.
    #[error("attitude schedule: {0}")]
    Schedule(&'static str),
}

/// A propagator for one satellite with drag-area-per-mass values for each attitude.
#[derive(Debug, Clone)]
pub struct Propagator {
    forces: ForceModel,
    integrator: Rkf78,
    /// C_d A / m [m²/kg] in each mode (high, low).
    area_per_mass_m2_kg: (f64, f64),
}

impl Propagator {
    /// A propagator. `high_m2_kg` / `low_m2_kg` are C_d A / m in the two attitudes.
    pub fn new(
        forces: ForceModel,
        settings: IntegratorSettings,
        high_m2_kg: f64,
        low_m2_kg: f64,
    ) -> Result<Self, PropagationError> {
        Ok(Self {
            forces,
            integrator: Rkf78::new(settings)?,
            area_per_mass_m2_kg: (high_m2_kg, low_m2_kg),
        })
    }

    /// Accepted and rejected integrator steps so far.
    #[must_use]
    pub fn steps(&self) -> (u64, u64) {
        (self.integrator.accepted_steps, self.integrator.rejected_steps)
    }

    /// The force model.
    #[must_use]
    pub fn forces(&self) -> &ForceModel {
        &self.forces
    }

    /// Propagate from `t0_s` to `t1_s` in one attitude mode (no switch inside).
    pub fn propagate_constant(
        &mut self,
        state: &CartesianState,
        t0_s: f64,
        t1_s: f64,
        mode: AttitudeMode,
    ) -> Result<CartesianState, PropagationError> {
        let bc = match mode {
            AttitudeMode::HighDrag => self.area_per_mass_m2_kg.0,
            AttitudeMode::LowDrag => self.area_per_mass_m2_kg.1,
        };
        let mut y = state.to_vector();
        let forces = &self.forces;
        let mut failure: Option<AtmosphereError> = None;
        // The Sun's argument (local-time density models): TT of t = 0, once.
        let epoch_mjd_tt = forces.drag.as_ref().map_or(0.0, |d| d.epoch.mjd_tt());
        let mut rhs = |t: f64, y: &State| {
            let CartesianState { r_m: r, v_m_s: v } = CartesianState::from_vector(y);
            let mut a = forces.gravity.acceleration(&r);
            if let Some(d) = &forces.drag {
                match drag_acceleration(
                    d.atmosphere.as_ref(),
                    d.density_scale.at(t),
                    bc,
                    &r,
                    &v,
                    epoch_mjd_tt + t / 86_400.0,
                ) {
                    Ok(ad) => a += ad,
                    Err(e) => {
                        failure.get_or_insert(e);
                        return State::repeat(f64::NAN);
                    }
                }
            }
            State::new(v.x, v.y, v.z, a.x, a.y, a.z)
        };
        let res = self.integrator.integrate(&mut rhs, t0_s, t1_s, &mut y);
        if let Some(e) = failure {
            return Err(e.into());
        }
        res?;
        Ok(CartesianState::from_vector(&y))
    }

    /// Propagate from `t0_s` to `t1_s` through a piecewise-constant attitude: `switches` are
    /// (time, mode from then on), sorted, and `initial` is the mode at `t0_s`. The integrator is
    /// stopped at every switch, never stepping across one.
    pub fn propagate_schedule(
        &mut self,
        state: &CartesianState,
        t0_s: f64,
        t1_s: f64,
        initial: AttitudeMode,
        switches: &[(f64, AttitudeMode)],
    ) -> Result<CartesianState, PropagationError> {
        if switches.windows(2).any(|w| w[1].0 < w[0].0) {
            return Err(PropagationError::Schedule("switch times must be sorted"));
        }
        let mut s = *state;
        let mut t = t0_s;
        let mut mode = initial;
        for &(ts, m) in switches {
            if ts <= t {
                mode = m;
                continue;
            }
            if ts >= t1_s {
                break;
            }
            s = self.propagate_constant(&s, t, ts, mode)?;
            t = ts;
            mode = m;
        }
        self.propagate_constant(&s, t, t1_s, mode)
    }
}
