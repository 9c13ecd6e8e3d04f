//! The decay the high-fidelity model flies, for the linear model's k3.
//!
//! The paper's k3 = −ρ(a − R_E) (C_d A/m) √(μ a) takes the density at the equatorial altitude of a
//! circular orbit and the inertial speed. The propagator's drag, a_d = −½ ρ(h) (C_d A/m) |v_rel|
//! v_rel, has instead
//! - the density at the geodetic altitude h, up to 21 km higher over the poles than a − R_E;
//! - the speed relative to an atmosphere co-rotating with the Earth, v − ω_E × r: about
//!   ω_E r cos i / v ≈ 4% less at 51.5°, so ~8% less drag;
//! - the orbit's true radius, with J2's short-period terms (kilometres, correlated with latitude)
//!   and the eccentricity (±ae: ±34 km at e = 0.005, sampling the exponential profile unevenly).
//!
//! [`effective_density_kg_m3`] is the density that puts the paper's formula on the propagator's
//! decay: Gauss's equation ȧ = (2 a²/μ) v · a_d averaged along one orbit flown in the J2..J6 field
//! from a state whose mean elements (dragfleet's averaging definition) are the given ones. Mean
//! elements do not carry the argument of perigee: the average runs over four perigees a quarter
//! orbit apart. The service plans and carries mean orbits with it; `dragfleet plan` and the
//! simulator's controller keep the paper's formula.

use std::f64::consts::{PI, TAU};

use crate::atmosphere::Atmosphere;
use crate::constants::MU_EARTH_M3_S2;
use crate::elements::{CartesianState, KeplerianElements};
use crate::forces::{ZonalGravity, geodetic_altitude_m, velocity_relative_to_atmosphere};
use crate::integrator::IntegratorSettings;
use crate::mean_elements::{AveragingSettings, MeanElements, mean_elements};
use crate::propagator::{AttitudeMode, ForceModel, PropagationError, Propagator};
use crate::time::Epoch;

/// Samples along the orbit.
const SAMPLES: usize = 96;

/// An osculating state whose mean a (by [`mean_elements`]) is `mean.a_m`, with the mean e, i, Ω
/// and argument of latitude and the perigee at `argp_rad`.
fn state_with_mean_a(
    mean: &MeanElements,
    argp_rad: f64,
    avg: &AveragingSettings,
) -> Result<CartesianState, PropagationError> {
    let osculating = |a_m: f64| {
        KeplerianElements {
            a_m,
            e: mean.e,
            i_rad: mean.i_rad,
            raan_rad: mean.raan_rad,
            argp_rad,
            true_anomaly_rad: (mean.theta_rad - argp_rad).rem_euclid(TAU),
        }
        .to_cartesian()
    };
    // The osculating a differs from the mean one by J2's short-period terms: two corrections
    // bring the mean a to within centimetres.
    let mut a = mean.a_m;
    for _ in 0..2 {
        a += mean.a_m - mean_elements(&osculating(a), avg)?.a_m;
    }
    Ok(osculating(a))
}

/// The density [kg/m³] with which k3 = −ρ (C_d A/m) √(μ a) is the decay rate of mean a that the
/// propagator flies (drag of a co-rotating `atmosphere` at the geodetic altitude, J2..J6) for an
/// orbit of mean elements `mean` at `at`.
pub fn effective_density_kg_m3(
    mean: &MeanElements,
    atmosphere: &dyn Atmosphere,
    at: &Epoch,
) -> Result<f64, PropagationError> {
    let avg = AveragingSettings::default();
    let forces = ForceModel {
        gravity: ZonalGravity::j2_to_j6(),
        drag: None,
    };
    let mut prop = Propagator::new(forces, IntegratorSettings::default(), 0.0, 0.0)?;
    let period = TAU * (mean.a_m.powi(3) / MU_EARTH_M3_S2).sqrt();
    let mjd_tt = at.mjd_tt();
    let mut sum = 0.0;
    let mut count = 0.0;
    for quarter in 0..4 {
        let mut s = state_with_mean_a(mean, f64::from(quarter) * PI / 2.0, &avg)?;
        let mut t = 0.0;
        for k in 0..SAMPLES {
            let tk = (k as f64 + 0.5) * period / SAMPLES as f64;
            s = prop.propagate_constant(&s, t, tk, AttitudeMode::LowDrag)?;
            t = tk;
            let rho =
                atmosphere.density_at_kg_m3(&s.r_m, geodetic_altitude_m(&s.r_m), mjd_tt + tk / 86_400.0)?;
            let vr = velocity_relative_to_atmosphere(&s.r_m, &s.v_m_s);
            // ȧ per unit C_d A/m: (2 a²/μ) v · (−½ ρ |v_rel| v_rel).
            sum += -(mean.a_m * mean.a_m / MU_EARTH_M3_S2) * rho * vr.norm() * s.v_m_s.dot(&vr);
            count += 1.0;
        }
    }
    Ok(-(sum / count) / (MU_EARTH_M3_S2 * mean.a_m).sqrt())
}
