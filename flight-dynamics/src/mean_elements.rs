//! Mean elements by numerical averaging over one orbit.
//!
//! Definition used throughout dragfleet: the mean elements of a state at epoch t0 are the
//! averages of the osculating a, e-vector, i, Ω and unwrapped argument of latitude θ over one
//! mean orbital period centred on t0, the state being propagated backwards and forwards in the
//! zonal (J2..J6) field without drag. Why averaging and not first-order Brouwer–Lyddane: it removes
//! the short-period terms of every zonal harmonic the simulator flies, not only J2's, it has no
//! small-eccentricity or critical-inclination singularities (our orbits have e ≈ 0.005), and the
//! same definition applies unchanged to a GPS state, an OEM record or a simulated state, so mean
//! elements from different sources agree. Linear (secular) trends average to their value at t0
//! because the samples are symmetric about t0.

use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

use crate::constants::MU_EARTH_M3_S2;
use crate::elements::{CartesianState, KeplerianElements};
use crate::forces::ZonalGravity;
use crate::integrator::IntegratorSettings;
use crate::propagator::{AttitudeMode, ForceModel, PropagationError, Propagator};

/// Mean elements at an epoch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeanElements {
    /// Mean semi-major axis [m].
    pub a_m: f64,
    /// Mean eccentricity (norm of the averaged eccentricity vector).
    pub e: f64,
    /// Mean inclination [rad].
    pub i_rad: f64,
    /// Mean RAAN [rad], in [0, 2π).
    pub raan_rad: f64,
    /// Mean argument of latitude [rad], in [0, 2π).
    pub theta_rad: f64,
    /// Mean argument of perigee [rad], in [0, 2π), the direction of the averaged eccentricity
    /// vector (`None` where it was not recorded, as in tracking stored before it was).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub argp_rad: Option<f64>,
}

/// J3's frozen eccentricity e_f = −(J3 / 2 J2)(R_E / a) sin i of a mean orbit (`MeanElements::frozen_e`).
#[must_use]
pub fn frozen_e(a_m: f64, i_rad: f64) -> f64 {
    use crate::constants::{J2, J3, R_EARTH_M};
    -(J3 / (2.0 * J2)) * (R_EARTH_M / a_m) * i_rad.sin()
}

/// An eccentricity vector (x, y) turned by `angle_rad` about the frozen point (0, `frozen`), as J2
/// turns it (at ω̇). Linear, so it holds for vectors scaled by a length too.
#[must_use]
pub fn turned_about_frozen((x, y): (f64, f64), frozen: f64, angle_rad: f64) -> (f64, f64) {
    let (s, c) = angle_rad.sin_cos();
    let y = y - frozen;
    (c * x - s * y, s * x + c * y + frozen)
}

impl MeanElements {
    /// J3's frozen eccentricity e_f = −(J3 / 2 J2)(R_E / a) sin i, at ω = 90°: the point the mean
    /// eccentricity vector turns about (Chobotov, Orbital Mechanics, 3rd ed., §14.7: frozen orbits;
    /// 0.00086 at 440 km / 51.5°, as large as a CubeSat's e).
    #[must_use]
    pub fn frozen_e(&self) -> f64 {
        frozen_e(self.a_m, self.i_rad)
    }

    /// The mean eccentricity vector (e cos ω, e sin ω) `dt_s` later: J2 turns it at ω̇ about J3's
    /// frozen point (0, e_f). `None` when the perigee was not recorded.
    #[must_use]
    pub fn e_vector_after(&self, dt_s: f64) -> Option<(f64, f64)> {
        let w = self.argp_rad?;
        let turn = crate::mean_dynamics::j2_argp_rate(self.a_m, self.e, self.i_rad) * dt_s;
        Some(turned_about_frozen(
            (self.e * w.cos(), self.e * w.sin()),
            self.frozen_e(),
            turn,
        ))
    }

    /// The mean e and argument of perigee `dt_s` later (e unchanged when the perigee is unknown).
    #[must_use]
    pub fn e_argp_after(&self, dt_s: f64) -> (f64, Option<f64>) {
        match self.e_vector_after(dt_s) {
            Some((x, y)) => (x.hypot(y), Some(y.atan2(x).rem_euclid(TAU))),
            None => (self.e, None),
        }
    }

    /// Mean altitude a − R_E [m].
    #[must_use]
    pub fn altitude_m(&self) -> f64 {
        self.a_m - crate::constants::R_EARTH_M
    }
}

/// Settings of the averaging.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AveragingSettings {
    /// Samples over the period (the rectangle rule is exact for harmonics below this count).
    pub samples: usize,
    /// Integrator settings for the averaging propagation.
    pub integrator: IntegratorSettings,
    /// Gravity field of the averaging propagation (J2..J6 by default, as the simulator flies).
    pub gravity: ZonalGravity,
}

impl Default for AveragingSettings {
    fn default() -> Self {
        Self {
            samples: 72,
            integrator: IntegratorSettings {
                rel_tol: 1e-12,
                abs_tol_m: 1e-5,
                ..IntegratorSettings::default()
            },
            gravity: ZonalGravity::j2_to_j6(),
        }
    }
}

/// Unwrap `x` to the branch nearest `reference`.
fn unwrap_near(x: f64, reference: f64) -> f64 {
    x + TAU * ((reference - x) / TAU).round()
}

/// Mean elements of `state` (osculating, inertial) by averaging over one mean period about it.
pub fn mean_elements(
    state: &CartesianState,
    settings: &AveragingSettings,
) -> Result<MeanElements, PropagationError> {
    let forces = ForceModel {
        gravity: settings.gravity,
        drag: None,
    };
    let mut prop = Propagator::new(forces, settings.integrator, 0.0, 0.0)?;
    let osc = KeplerianElements::from_cartesian(state);
    // The short-period terms repeat with the argument of latitude, so the window must span one
    // draconic period (θ advancing exactly 2π), which differs from the Keplerian one by O(J2):
    // averaging over the Keplerian period leaves metres of error in a. Start from the osculating
    // Keplerian period and correct it from the θ advance across the window.
    let mut period = TAU * (osc.a_m.powi(3) / MU_EARTH_M3_S2).sqrt();
    let mut out = None;
    for _ in 0..3 {
        let (m, advance) = average(&mut prop, state, period, settings.samples)?;
        period *= TAU / advance;
        out = Some(m);
    }
    out.ok_or(PropagationError::Schedule("no averaging pass"))
}

/// Averages over [−T/2, T/2] and the unwrapped θ advance across that window.
fn average(
    prop: &mut Propagator,
    state: &CartesianState,
    period: f64,
    samples: usize,
) -> Result<(MeanElements, f64), PropagationError> {
    let n = samples.max(8);
    let half = n / 2;
    // Sample times t_j = (j + 1/2 − n/2) T / n, symmetric about 0.
    let times: Vec<f64> = (0..n)
        .map(|j| (j as f64 + 0.5 - n as f64 / 2.0) * period / n as f64)
        .collect();
    let mut states = vec![*state; n];
    // Forward from 0 through the positive times, backward through the negative ones.
    let mut s = *state;
    let mut t = 0.0;
    for j in half..n {
        s = prop.propagate_constant(&s, t, times[j], AttitudeMode::LowDrag)?;
        t = times[j];
        states[j] = s;
    }
    let end_hi = prop.propagate_constant(&s, t, period / 2.0, AttitudeMode::LowDrag)?;
    let mut s = *state;
    let mut t = 0.0;
    for j in (0..half).rev() {
        s = prop.propagate_constant(&s, t, times[j], AttitudeMode::LowDrag)?;
        t = times[j];
        states[j] = s;
    }
    let end_lo = prop.propagate_constant(&s, t, -period / 2.0, AttitudeMode::LowDrag)?;
    let center = KeplerianElements::from_cartesian(state);
    let (mut a, mut i, mut raan, mut theta, mut ex, mut ey) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let mean_motion = TAU / period;
    for (st, &tj) in states.iter().zip(&times) {
        let el = KeplerianElements::from_cartesian(st);
        a += el.a_m;
        i += el.i_rad;
        raan += unwrap_near(el.raan_rad, center.raan_rad);
        // θ advances ~ n t: unwrap against the linear prediction, then average.
        let th_pred = center.argument_of_latitude_rad() + mean_motion * tj;
        theta += unwrap_near(el.argument_of_latitude_rad(), th_pred);
        ex += el.e * el.argp_rad.cos();
        ey += el.e * el.argp_rad.sin();
    }
    let nf = n as f64;
    let th0 = center.argument_of_latitude_rad();
    let th_hi = unwrap_near(
        KeplerianElements::from_cartesian(&end_hi).argument_of_latitude_rad(),
        th0 + PI,
    );
    let th_lo = unwrap_near(
        KeplerianElements::from_cartesian(&end_lo).argument_of_latitude_rad(),
        th0 - PI,
    );
    let m = MeanElements {
        a_m: a / nf,
        e: (ex / nf).hypot(ey / nf),
        i_rad: i / nf,
        raan_rad: (raan / nf).rem_euclid(TAU),
        theta_rad: (theta / nf).rem_euclid(TAU),
        argp_rad: Some(ey.atan2(ex).rem_euclid(TAU)),
    };
    Ok((m, th_hi - th_lo))
}
