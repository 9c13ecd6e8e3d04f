//! What differential drag can reach: the fundamental limit and the minimum maneuver time.

use serde::Serialize;
use std::f64::consts::TAU;

use crate::mean_dynamics::LinearCoefficients;

/// The fundamental limit (paper eq. 9): ΔΩ_f = k4 (Δθ_f + 2πℓ) [rad], for a pair deployed together.
#[must_use]
pub fn delta_raan_limit_rad(k4: f64, dtheta_f_rad: f64, l: i64) -> f64 {
    k4 * (dtheta_f_rad + TAU * l as f64)
}

/// The integer ℓ whose achievable ΔΩ = k4 (Δθ_f + 2πℓ) is nearest to the wanted ΔΩ.
/// Returns `None` when k4 is zero (polar orbits: no cross-track control) or inputs are not finite.
#[must_use]
pub fn nearest_l(k4: f64, dtheta_f_rad: f64, draan_wanted_rad: f64) -> Option<i64> {
    if k4 == 0.0 || !(k4.is_finite() && dtheta_f_rad.is_finite() && draan_wanted_rad.is_finite()) {
        return None;
    }
    let l = ((draan_wanted_rad / k4 - dtheta_f_rad) / TAU).round();
    (l.abs() < 9.0e15).then_some(l as i64)
}

/// The lowest mean altitude a formation can end at [m]: every satellite decays at least at u_min
/// for the whole horizon (the linear model's k3 u_min per orbit), and a member may sit |Δa_min|
/// below the chief.
#[must_use]
pub fn lowest_end_altitude_m(
    c: &LinearCoefficients,
    start_altitude_m: f64,
    u_min: f64,
    horizon_orbits: f64,
    da_min_m: f64,
) -> f64 {
    start_altitude_m - c.decay_per_orbit_full_drag_m().abs() * u_min * horizon_orbits - da_min_m.abs()
}

/// The longest horizon [orbits] whose [`lowest_end_altitude_m`] stays at or above `floor_m`.
#[must_use]
pub fn longest_horizon_above(
    c: &LinearCoefficients,
    start_altitude_m: f64,
    u_min: f64,
    da_min_m: f64,
    floor_m: f64,
) -> f64 {
    ((start_altitude_m - da_min_m.abs() - floor_m) / (c.decay_per_orbit_full_drag_m().abs() * u_min)).floor()
}

/// The bang-bang minimum-time maneuver of one pair in the continuous linear dynamics: descend (or
/// climb) at the full differential drag, hold at the Δa bound if it is reached, and come back.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MinimumManeuver {
    /// Minimum maneuver time [s].
    pub time_s: f64,
    /// The same in orbital periods of the reference orbit.
    pub orbits: f64,
    /// Largest |Δa| flown [m].
    pub peak_abs_da_m: f64,
    /// Whether the Δa bound is reached (and held).
    pub reaches_bound: bool,
}

/// Minimum time for a pair to move its relative argument of latitude by `dtheta_target_rad` from
/// rest to rest (Δa = 0 at both ends), with |u_p − u_1| ≤ u_max − u_min and
/// `da_min_m` ≤ Δa ≤ `da_max_m`. Since k1 < 0, a positive Δθ needs the member below the chief
/// (Δa < 0, bounded by `da_min_m`).
#[must_use]
pub fn minimum_maneuver(
    coeffs: &LinearCoefficients,
    u_min: f64,
    u_max: f64,
    da_min_m: f64,
    da_max_m: f64,
    dtheta_target_rad: f64,
) -> MinimumManeuver {
    let rate = coeffs.k3_m_per_s.abs() * (u_max - u_min); // |dΔa/dt| [m/s]
    let k1 = coeffs.k1_rad_per_m_s.abs();
    let target = dtheta_target_rad.abs();
    // Δθ moves opposite to Δa (k1 < 0): the bound on the side the maneuver needs.
    let bound = if dtheta_target_rad * coeffs.k1_rad_per_m_s < 0.0 {
        da_min_m.abs()
    } else {
        da_max_m.abs()
    };
    if target == 0.0 {
        return MinimumManeuver {
            time_s: 0.0,
            orbits: 0.0,
            peak_abs_da_m: 0.0,
            reaches_bound: false,
        };
    }
    // Two symmetric ramps of duration t_r reach |Δa| = rate·t_r and cover k1·rate·t_r² of Δθ.
    let ramp_unbounded_s = (target / (k1 * rate)).sqrt();
    let (time_s, peak, reaches_bound) = if rate * ramp_unbounded_s <= bound {
        (2.0 * ramp_unbounded_s, rate * ramp_unbounded_s, false)
    } else {
        let ramp_s = bound / rate;
        let covered = k1 * rate * ramp_s * ramp_s;
        let hold_s = (target - covered) / (k1 * bound);
        (2.0 * ramp_s + hold_s, bound, true)
    };
    MinimumManeuver {
        time_s,
        orbits: time_s / coeffs.period_s,
        peak_abs_da_m: peak,
        reaches_bound,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ExponentialAtmosphere, ReferenceOrbit, Spacecraft};

    fn iss() -> LinearCoefficients {
        let orbit = ReferenceOrbit::from_altitude(440e3, 51.5_f64.to_radians()).unwrap();
        LinearCoefficients::new(
            &orbit,
            &Spacecraft::paper_cubesat(),
            &ExponentialAtmosphere::vallado(),
        )
        .unwrap()
    }

    #[test]
    fn val_paper_lp_case_minimum_is_about_1116_orbits() {
        // design.md: paper §V-A (±10 km, Δθ* = 4π) has an analytic minimum of ≈ 1116 orbits.
        let m = minimum_maneuver(&iss(), 0.2, 1.0, -10e3, 10e3, 2.0 * TAU);
        assert!(m.reaches_bound);
        assert!((m.orbits - 1116.0).abs() < 3.0, "{}", m.orbits);
    }

    #[test]
    fn val_paper_lp_case_draan_is_minus_1_486_deg() {
        // design.md: ΔΩ ≈ −1.486° for Δθ_f = 0, ℓ = 2 at 440 km / 51.5°. Tolerance 0.01°.
        let d = delta_raan_limit_rad(iss().k4, 0.0, 2).to_degrees();
        assert!((d + 1.486).abs() < 0.01, "{d}");
    }

    #[test]
    fn nearest_l_inverts_the_limit() {
        let k4 = iss().k4;
        for l in -5..=5 {
            let draan = delta_raan_limit_rad(k4, 0.1, l);
            // Off by 40% of one revolution's ΔΩ, the nearest ℓ is still l.
            assert_eq!(nearest_l(k4, 0.1, draan + 0.4 * k4 * TAU), Some(l));
        }
        assert_eq!(nearest_l(0.0, 0.0, 1.0), None);
    }

    #[test]
    fn unbounded_maneuver_time_is_the_triangle_profile() {
        // Analytic: with no bound, Δθ = k1·r·t_r², total time 2·t_r.
        let c = iss();
        let m = minimum_maneuver(&c, 0.2, 1.0, -1e9, 1e9, 0.5);
        let r = c.k3_m_per_s.abs() * 0.8;
        let t_r = (0.5 / (c.k1_rad_per_m_s.abs() * r)).sqrt();
        assert!(!m.reaches_bound);
        assert!((m.time_s / (2.0 * t_r) - 1.0).abs() < 1e-12);
    }
}
