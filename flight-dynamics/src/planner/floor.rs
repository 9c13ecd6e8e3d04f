//! The altitude floor and the orbital lifetime, from the mean decay a' = k3(a) u.
//!
//! Every satellite's mean a only falls (k3 < 0, u ≥ u_min > 0), so its lowest altitude over a plan
//! is at the plan's end, and because a' = k3(a) u separates, where it ends depends on its controls
//! only through its total drag: ∫ da / |k3(a)| = ∫ u dt. A floor under a satellite is therefore
//! exactly one linear row of the LP, Σ_k h_k u_{p,k} ≤ B_p, with B_p the drag (in orbits of the
//! reference period at u = 1) that takes it from its start down to the floor. The same integral
//! at u_min gives the time to re-entry from where the plan leaves it.
//!
//! k3(h) is each satellite's own (its C_d A/m): the caller gives it as a profile in altitude, for
//! example [`scaled_k3`], which carries a linearization to other altitudes by the atmosphere's
//! density ratio and √(a / a_ref), so the integral agrees with the LP's k3 at the reference
//! altitude whatever density it was linearized with (an effective one, say).
//!
//! These are mean altitudes (a − R_E): the perigee of an orbit with eccentricity e is a e lower
//! (35 km at e = 0.005), and J2's short-period terms move the osculating radius by kilometres.

use crate::atmosphere::{Atmosphere, AtmosphereError};
use crate::constants::R_EARTH_M;
use crate::mean_dynamics::LinearCoefficients;

/// Where a lifetime ends [m]: the bottom of the altitude range the service plans in (150 km).
/// Below it a CubeSat has days left, so a lifetime to here is short of the true one by about that.
pub const REENTRY_ALTITUDE_M: f64 = 150e3;

/// k3 [m/s] as a function of mean altitude [m] (a' = k3 u; its sign is ignored).
pub type K3Profile<'a> = dyn Fn(f64) -> Result<f64, AtmosphereError> + 'a;

/// The k3 profile of the linearization `c` (made at `reference_altitude_m`) carried to other
/// altitudes by `atmosphere`'s density ratio and √(a / a_ref), as k3 = −ρ (C_d A/m) √(μ a) is.
pub fn scaled_k3<'a>(
    c: &'a LinearCoefficients,
    atmosphere: &'a dyn Atmosphere,
    reference_altitude_m: f64,
) -> impl Fn(f64) -> Result<f64, AtmosphereError> + 'a {
    move |h: f64| {
        let rho_ref = atmosphere.density_kg_m3(reference_altitude_m)?;
        let rho = atmosphere.density_kg_m3(h)?;
        Ok(c.k3_m_per_s * (rho / rho_ref) * ((R_EARTH_M + h) / (R_EARTH_M + reference_altitude_m)).sqrt())
    }
}

/// Seconds of flight at u = 1 (full drag) that take a mean orbit from `from_altitude_m` down to
/// `to_altitude_m` (0 if it is already at or below): ∫ dh / |k3(h)|.
pub fn full_drag_seconds_between(
    k3: &K3Profile<'_>,
    from_altitude_m: f64,
    to_altitude_m: f64,
) -> Result<f64, AtmosphereError> {
    if from_altitude_m <= to_altitude_m {
        return Ok(0.0);
    }
    let inverse_rate = |h: f64| -> Result<f64, AtmosphereError> { Ok(1.0 / k3(h)?.abs()) };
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

/// The most drag Σ h u [orbits of `period_s` at u = 1] a satellite starting at
/// `start_altitude_m` may fly before its mean altitude reaches `floor_altitude_m`.
pub fn drag_budget_orbits(
    k3: &K3Profile<'_>,
    period_s: f64,
    start_altitude_m: f64,
    floor_altitude_m: f64,
) -> Result<f64, AtmosphereError> {
    Ok(full_drag_seconds_between(k3, start_altitude_m, floor_altitude_m)? / period_s)
}

/// Seconds from mean altitude `altitude_m` to re-entry ([`REENTRY_ALTITUDE_M`]) holding the drag
/// ratio `u`.
pub fn lifetime_s(k3: &K3Profile<'_>, altitude_m: f64, u: f64) -> Result<f64, AtmosphereError> {
    Ok(full_drag_seconds_between(k3, altitude_m, REENTRY_ALTITUDE_M)? / u)
}

/// Where a mean orbit starting at `start_altitude_m` ends after `drag_orbits` of drag Σ h u
/// [orbits of `period_s` at u = 1] (the inverse of [`drag_budget_orbits`], by bisection to a
/// millimetre); [`REENTRY_ALTITUDE_M`] if it would go lower.
pub fn end_altitude_m(
    k3: &K3Profile<'_>,
    period_s: f64,
    start_altitude_m: f64,
    drag_orbits: f64,
) -> Result<f64, AtmosphereError> {
    if drag_orbits <= 0.0 || start_altitude_m <= REENTRY_ALTITUDE_M {
        return Ok(start_altitude_m);
    }
    let spent = |h: f64| drag_budget_orbits(k3, period_s, start_altitude_m, h);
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
