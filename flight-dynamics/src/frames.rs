//! Reference frames for incoming tracking data. Mean elements are computed in TEME of the epoch,
//! taken as the mean equator and equinox of date (nutation, ≤ 20″, ignored), whose z axis is the
//! Earth's spin axis, as the zonal gravity field needs:
//! - GCRF / EME2000 (≈ J2000 mean equator and equinox; frame bias ignored) is precessed to the
//!   epoch with IAU-1976 precession;
//! - ITRF is rotated to TEME by GMST (IAU-1982), polar motion ignored (≤ 0.5″).
//!
//! The neglected terms move a satellite's Ω by under 0.01°, the same for every member of a
//! formation, so relative states are unaffected.

use nalgebra::{Matrix3, Rotation3, Vector3};

use crate::constants::OMEGA_EARTH_RAD_S;
use crate::elements::CartesianState;
use crate::time::Epoch;

const ARCSEC: f64 = std::f64::consts::PI / (180.0 * 3600.0);

/// Vallado's R2(a), a frame (passive) rotation: it turns the axes by a about y, so it is
/// nalgebra's active rotation by −a. Written out rather than built from an axis and angle so the
/// entries are exactly ±sin a, cos a, 0 and 1.
fn r2(a: f64) -> Rotation3<f64> {
    let (s, c) = a.sin_cos();
    Rotation3::from_matrix_unchecked(Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c))
}

/// Vallado's R3(a), the frame rotation about z: nalgebra's active rotation by −a.
fn r3(a: f64) -> Rotation3<f64> {
    let (s, c) = a.sin_cos();
    Rotation3::from_matrix_unchecked(Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0))
}

/// Julian centuries of TT since J2000 from a Modified Julian Date.
fn centuries(mjd: f64) -> f64 {
    (mjd - 51_544.5) / 36_525.0
}

/// IAU-1976 precession J2000 → mean of date (Vallado eq. 3-88): P = R3(−z) R2(θ) R3(−ζ).
#[must_use]
pub fn precession_j2000_to_date(mjd_tt: f64) -> Rotation3<f64> {
    let t = centuries(mjd_tt);
    let zeta = (2306.2181 * t + 0.30188 * t * t + 0.017998 * t * t * t) * ARCSEC;
    let theta = (2004.3109 * t - 0.42665 * t * t - 0.041833 * t * t * t) * ARCSEC;
    let z = (2306.2181 * t + 1.09468 * t * t + 0.018203 * t * t * t) * ARCSEC;
    // R2(θ) R3(−ζ) first: `*` associates to the left, and the other grouping rounds differently.
    r3(-z) * (r2(theta) * r3(-zeta))
}

/// Greenwich mean sidereal time [rad] (IAU-1982, Vallado eq. 3-47), UT1 ≈ UTC.
#[must_use]
pub fn gmst_rad(mjd_ut1: f64) -> f64 {
    let t = centuries(mjd_ut1);
    let seconds =
        67_310.548_41 + (876_600.0 * 3600.0 + 8_640_184.812_866) * t + 0.093_104 * t * t - 6.2e-6 * t * t * t;
    (seconds.rem_euclid(86_400.0) / 86_400.0) * std::f64::consts::TAU
}

/// TEME state at `at` → J2000 mean equator and equinox.
#[must_use]
pub fn teme_to_j2000(s: &CartesianState, at: &Epoch) -> CartesianState {
    let pt = precession_j2000_to_date(at.mjd_tt()).inverse();
    CartesianState {
        r_m: pt * s.r_m,
        v_m_s: pt * s.v_m_s,
    }
}

/// J2000 → TEME at `at` (the inverse of [`teme_to_j2000`]).
#[must_use]
pub fn j2000_to_teme(s: &CartesianState, at: &Epoch) -> CartesianState {
    let p = precession_j2000_to_date(at.mjd_tt());
    CartesianState {
        r_m: p * s.r_m,
        v_m_s: p * s.v_m_s,
    }
}

/// Earth-fixed (ITRF, polar motion ignored) state → TEME: rotate by −GMST and add ω × r.
#[must_use]
pub fn itrf_to_teme(s: &CartesianState, at: &Epoch) -> CartesianState {
    let m = r3(-gmst_rad(at.mjd_ut1()));
    let omega = Vector3::z() * OMEGA_EARTH_RAD_S;
    CartesianState {
        r_m: m * s.r_m,
        v_m_s: m * (s.v_m_s + omega.cross(&s.r_m)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_gmst_matches_vallado_example_3_5() {
        // Vallado (4th ed.) Example 3-5: 1992-08-20 12:14:00 UT1 → GMST = 152.578 787 886°.
        let mjd = Epoch::parse("1992-08-20T12:14:00Z").unwrap().mjd_utc();
        let g = gmst_rad(mjd).to_degrees();
        assert!((g - 152.578_787_886).abs() < 1e-6, "{g}");
    }

    #[test]
    fn val_precession_is_identity_at_j2000_and_moves_the_pole_by_the_known_rate() {
        let p = precession_j2000_to_date(51_544.5);
        for i in 0..3 {
            for j in 0..3 {
                assert!((p[(i, j)] - if i == j { 1.0 } else { 0.0 }).abs() < 1e-15);
            }
        }
        // After one century the pole has moved by θ = 2004.3″ (IAU 1976): angle between the
        // J2000 pole and its image.
        let q = precession_j2000_to_date(51_544.5 + 36_525.0);
        let z = q * Vector3::z();
        let ang = z.z.acos() / ARCSEC;
        assert!((ang - 2004.3109 + 0.42665 + 0.041833).abs() < 0.01, "{ang}");
    }

    #[test]
    fn teme_round_trip_is_exact() {
        let s = CartesianState {
            r_m: Vector3::new(7.0e6, 1.0e5, -2.0e5),
            v_m_s: Vector3::new(10.0, 7.5e3, 1.0e2),
        };
        let at = Epoch::parse("2025-11-26T00:00:00Z").unwrap();
        let b = j2000_to_teme(&teme_to_j2000(&s, &at), &at);
        for k in 0..3 {
            assert!((b.r_m[k] - s.r_m[k]).abs() < 1e-6 && (b.v_m_s[k] - s.v_m_s[k]).abs() < 1e-9);
        }
    }

    #[test]
    fn frame_rotations_are_nalgebras_active_rotations_by_minus_the_angle() {
        // The passive convention of Vallado's R2, R3: R3(a) takes the components of a fixed vector
        // into axes turned by +a, so x̂ seen from axes turned by 90° about z lies along −ŷ.
        for a in [0.3, -1.2, 2.5] {
            let d2 = r2(a).matrix() - Rotation3::from_axis_angle(&Vector3::y_axis(), -a).matrix();
            let d3 = r3(a).matrix() - Rotation3::from_axis_angle(&Vector3::z_axis(), -a).matrix();
            assert!(d2.amax() < 1e-15 && d3.amax() < 1e-15, "{a}: {d2} {d3}");
        }
        let x = r3(std::f64::consts::FRAC_PI_2) * Vector3::x();
        assert!((x - Vector3::new(0.0, -1.0, 0.0)).amax() < 1e-15, "{x}");
    }
}
