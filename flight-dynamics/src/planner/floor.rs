//! The altitude floor and the orbital lifetime, from the mean decay a' = k3(a) u.
//!
//! Every satellite's mean a only falls (k3 < 0, u ≥ u_min > 0), so its lowest altitude over a plan
//! is at the plan's end, and because a' = k3(a) u separates, where it ends depends on its controls
//! only through its total drag: ∫ da / |k3(a)| = ∫ u dt. A floor under a satellite is therefore
//! exactly one linear row of the LP, Σ_k h_k u_{p,k} ≤ B_p, with B_p the drag (in orbits of the
//! reference period at u = 1) that takes it from its start down to the floor. The same integral
//! at u_min gives the time to re-entry from where the plan leaves it.
//!
//! k3(a) = −ρ(h) (C_d A/m) √(μ a) is scaled from the plan's own linearization by the
//! atmosphere's density ratio and √(a / a_ref), so the integral agrees with the LP's k3 at the
//! reference altitude whatever density the caller linearized with (an effective one, say).

use crate::atmosphere::{Atmosphere, AtmosphereError};
use crate::constants::R_EARTH_M;
use crate::mean_dynamics::LinearCoefficients;

/// Where a lifetime ends: the lowest altitude the atmosphere models cover [m]. Below it a
/// CubeSat has days left, so a lifetime to here is short of the true one by about that.
pub const REENTRY_ALTITUDE_M: f64 = 150e3;

/// Seconds of flight at u = 1 (full drag) that take a mean orbit from `from_altitude_m` down to
/// `to_altitude_m` (0 if it is already at or below), with k3 scaled from `c` (linearized at
/// `reference_altitude_m`) by `atmosphere`'s density profile.
pub fn full_drag_seconds_between(
    c: &LinearCoefficients,
    atmosphere: &dyn Atmosphere,
    reference_altitude_m: f64,
    from_altitude_m: f64,
    to_altitude_m: f64,
) -> Result<f64, AtmosphereError> {
    if from_altitude_m <= to_altitude_m {
        return Ok(0.0);
    }
    let rho_ref = atmosphere.density_kg_m3(reference_altitude_m)?;
    let k3_ref = c.k3_m_per_s.abs();
    let inverse_rate = |h: f64| -> Result<f64, AtmosphereError> {
        let rho = atmosphere.density_kg_m3(h)?;
        let scale = (rho / rho_ref) * ((R_EARTH_M + h) / (R_EARTH_M + reference_altitude_m)).sqrt();
        Ok(1.0 / (k3_ref * scale))
    };
    // Simpson's rule in altitude, 1 km or finer: the density's scale height is tens of km, so
    // the integrand (∝ e^{h/H}) changes by a few percent per step.
    let span = from_altitude_m - to_altitude_m;
    let steps = 2 * ((span / 2e3).ceil() as usize).max(8);
    let dh = span / steps as f64;
    let mut sum = inverse_rate(to_altitude_m)? + inverse_rate(from_altitude_m)?;
    for k in 1..steps {
        let w = if k % 2 == 1 { 4.0 } else { 2.0 };
        sum += w * inverse_rate(to_altitude_m + k as f64 * dh)?;
    }
    Ok(sum * dh / 3.0)
}

/// The most drag Σ h u [orbits of the reference period at u = 1] a satellite starting at
/// `start_altitude_m` may fly before its mean altitude reaches `floor_altitude_m`.
pub fn drag_budget_orbits(
    c: &LinearCoefficients,
    atmosphere: &dyn Atmosphere,
    reference_altitude_m: f64,
    start_altitude_m: f64,
    floor_altitude_m: f64,
) -> Result<f64, AtmosphereError> {
    Ok(full_drag_seconds_between(
        c,
        atmosphere,
        reference_altitude_m,
        start_altitude_m,
        floor_altitude_m,
    )? / c.period_s)
}

/// Seconds from `altitude_m` to re-entry ([`REENTRY_ALTITUDE_M`]) holding the drag ratio `u`.
pub fn lifetime_s(
    c: &LinearCoefficients,
    atmosphere: &dyn Atmosphere,
    reference_altitude_m: f64,
    altitude_m: f64,
    u: f64,
) -> Result<f64, AtmosphereError> {
    Ok(full_drag_seconds_between(
        c,
        atmosphere,
        reference_altitude_m,
        altitude_m,
        REENTRY_ALTITUDE_M,
    )? / u)
}

/// Where a mean orbit starting at `start_altitude_m` ends after `drag_orbits` of drag Σ h u
/// [orbits of the reference period at u = 1] (the inverse of [`drag_budget_orbits`], by
/// bisection to a millimetre); [`REENTRY_ALTITUDE_M`] if it would go lower.
pub fn end_altitude_m(
    c: &LinearCoefficients,
    atmosphere: &dyn Atmosphere,
    reference_altitude_m: f64,
    start_altitude_m: f64,
    drag_orbits: f64,
) -> Result<f64, AtmosphereError> {
    let spent = |h: f64| drag_budget_orbits(c, atmosphere, reference_altitude_m, start_altitude_m, h);
    if drag_orbits <= 0.0 {
        return Ok(start_altitude_m);
    }
    if spent(REENTRY_ALTITUDE_M)? <= drag_orbits {
        return Ok(REENTRY_ALTITUDE_M);
    }
    // spent(h) falls from its re-entry value to 0 as h rises to the start.
    let (mut lo, mut hi) = (REENTRY_ALTITUDE_M, start_altitude_m);
    while hi - lo > 1e-3 {
        let mid = 0.5 * (lo + hi);
        if spent(mid)? > drag_orbits {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}
