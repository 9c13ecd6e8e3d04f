//! Reference frames for incoming tracking data. Mean elements are computed in TEME of the epoch,
//! taken as the mean equator and equinox of date (nutation, ≤ 20″, ignored), whose z axis is the
//! Earth's spin axis, as the zonal gravity field needs:
//! - GCRF / EME2000 (≈ J2000 mean equator and equinox; frame bias ignored) is precessed to the
//!   epoch with IAU-1976 precession;
//! - ITRF is rotated to TEME by GMST (IAU-1982), polar motion ignored (≤ 0.5″).
//!
//! The neglected terms move a satellite's Ω by under 0.01°, the same for every member of a
//! formation, so relative states are unaffected.

use crate::constants::OMEGA_EARTH_RAD_S;
use crate::elements::CartesianState;

type Mat = [[f64; 3]; 3];

const ARCSEC: f64 = std::f64::consts::PI / (180.0 * 3600.0);

fn r2(a: f64) -> Mat {
    let (s, c) = a.sin_cos();
    [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]]
}

fn r3(a: f64) -> Mat {
    let (s, c) = a.sin_cos();
    [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]
}

fn mul(a: &Mat, b: &Mat) -> Mat {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn apply(m: &Mat, v: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

fn transpose(m: &Mat) -> Mat {
    std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]))
}

/// Julian centuries of TT since J2000 from a Modified Julian Date.
fn centuries(mjd: f64) -> f64 {
    (mjd - 51_544.5) / 36_525.0
}

/// IAU-1976 precession J2000 → mean of date (Vallado eq. 3-88): P = R3(−z) R2(θ) R3(−ζ).
#[must_use]
pub fn precession_j2000_to_date(mjd_tt: f64) -> Mat {
    let t = centuries(mjd_tt);
    let zeta = (2306.2181 * t + 0.30188 * t * t + 0.017998 * t * t * t) * ARCSEC;
    let theta = (2004.3109 * t - 0.42665 * t * t - 0.041833 * t * t * t) * ARCSEC;
    let z = (2306.2181 * t + 1.09468 * t * t + 0.018203 * t * t * t) * ARCSEC;
    mul(&r3(-z), &mul(&r2(theta), &r3(-zeta)))
}

/// Greenwich mean sidereal time [rad] (IAU-1982, Vallado eq. 3-47), UT1 ≈ UTC.
#[must_use]
pub fn gmst_rad(mjd_ut1: f64) -> f64 {
    let t = centuries(mjd_ut1);
    let seconds =
        67_310.548_41 + (876_600.0 * 3600.0 + 8_640_184.812_866) * t + 0.093_104 * t * t - 6.2e-6 * t * t * t;
    (seconds.rem_euclid(86_400.0) / 86_400.0) * std::f64::consts::TAU
}

/// TEME state at `mjd_tt` → J2000 mean equator and equinox.
#[must_use]
pub fn teme_to_j2000(s: &CartesianState, mjd_tt: f64) -> CartesianState {
    let pt = transpose(&precession_j2000_to_date(mjd_tt));
    CartesianState {
        r_m: apply(&pt, &s.r_m),
        v_m_s: apply(&pt, &s.v_m_s),
    }
}

/// J2000 → TEME at `mjd_tt` (the inverse of [`teme_to_j2000`]).
#[must_use]
pub fn j2000_to_teme(s: &CartesianState, mjd_tt: f64) -> CartesianState {
    let p = precession_j2000_to_date(mjd_tt);
    CartesianState {
        r_m: apply(&p, &s.r_m),
        v_m_s: apply(&p, &s.v_m_s),
    }
}

/// Earth-fixed (ITRF, polar motion ignored) state → TEME: rotate by −GMST and add ω × r.
#[must_use]
pub fn itrf_to_teme(s: &CartesianState, mjd_ut1: f64) -> CartesianState {
    let m = r3(-gmst_rad(mjd_ut1));
    let r = s.r_m;
    let v_inertial_pef = [
        s.v_m_s[0] - OMEGA_EARTH_RAD_S * r[1],
        s.v_m_s[1] + OMEGA_EARTH_RAD_S * r[0],
        s.v_m_s[2],
    ];
    CartesianState {
        r_m: apply(&m, &r),
        v_m_s: apply(&m, &v_inertial_pef),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_gmst_matches_vallado_example_3_5() {
        // Vallado (4th ed.) Example 3-5: 1992-08-20 12:14:00 UT1 → GMST = 152.578 787 886°.
        let mjd = crate::sun::mjd_from_calendar(1992, 8, 20, 12.0 * 3600.0 + 14.0 * 60.0);
        let g = gmst_rad(mjd).to_degrees();
        assert!((g - 152.578_787_886).abs() < 1e-6, "{g}");
    }

    #[test]
    fn val_precession_is_identity_at_j2000_and_moves_the_pole_by_the_known_rate() {
        let p = precession_j2000_to_date(51_544.5);
        for (i, row) in p.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                assert!((v - if i == j { 1.0 } else { 0.0 }).abs() < 1e-15);
            }
        }
        // After one century the pole has moved by θ = 2004.3″ (IAU 1976): angle between the
        // J2000 pole and its image.
        let q = precession_j2000_to_date(51_544.5 + 36_525.0);
        let z = apply(&q, &[0.0, 0.0, 1.0]);
        let ang = z[2].acos() / ARCSEC;
        assert!((ang - 2004.3109 + 0.42665 + 0.041833).abs() < 0.01, "{ang}");
    }

    #[test]
    fn teme_round_trip_is_exact() {
        let s = CartesianState {
            r_m: [7.0e6, 1.0e5, -2.0e5],
            v_m_s: [10.0, 7.5e3, 1.0e2],
        };
        let b = j2000_to_teme(&teme_to_j2000(&s, 61_000.0), 61_000.0);
        for k in 0..3 {
            assert!((b.r_m[k] - s.r_m[k]).abs() < 1e-6 && (b.v_m_s[k] - s.v_m_s[k]).abs() < 1e-9);
        }
    }
}
