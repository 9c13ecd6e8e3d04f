//! The Sun's geocentric position to 0.01° (the Astronomical Almanac's low-precision formulae), in
//! the mean equator and equinox of date, the frame dragfleet's mean elements are taken in (TEME
//! of date, nutation ignored).

use std::f64::consts::TAU;

use nalgebra::Vector3;

use crate::time::Epoch;

/// Modified Julian Date of J2000.0 (2000-01-01 12:00 TT).
pub const MJD_J2000: f64 = 51_544.5;

/// Astronomical unit [m] (IAU 2012).
pub const AU_M: f64 = 149_597_870_700.0;

/// Geocentric Sun position [m] at `mjd_tt` (Terrestrial Time), in the mean equator and equinox
/// of date: the Astronomical Almanac's low-precision formulae (section C, "Sun"; 0.01° from 1950
/// to 2050, apparent place). Why not Montenbruck & Gill's eq. 3.43: it holds the perihelion
/// fixed, which by 2027 puts the Sun 0.09° late in longitude (1.4 s in eclipse timing, caught
/// against Orekit's DE440 Sun).
#[must_use]
pub fn sun_position_m(mjd_tt: f64) -> Vector3<f64> {
    let n = mjd_tt - MJD_J2000; // days from J2000.0
    let deg = std::f64::consts::PI / 180.0;
    let l = (280.460 + 0.985_647_4 * n) * deg;
    let g = ((357.528 + 0.985_600_3 * n) * deg).rem_euclid(TAU);
    let lambda = (l + 1.915 * deg * g.sin() + 0.020 * deg * (2.0 * g).sin()).rem_euclid(TAU);
    let eps = (23.439 - 0.000_000_4 * n) * deg;
    let r = (1.000_14 - 0.016_71 * g.cos() - 0.000_14 * (2.0 * g).cos()) * AU_M;
    let (sl, cl) = lambda.sin_cos();
    let (se, ce) = eps.sin_cos();
    Vector3::new(r * cl, r * sl * ce, r * sl * se)
}

/// Unit vector from the Earth to the Sun at an instant (mean equator and equinox of date).
#[must_use]
pub fn sun_direction(at: &Epoch) -> Vector3<f64> {
    sun_position_m(at.mjd_tt()).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_sun_at_the_equinox_and_solstice() {
        // March equinox 2025-03-20 09:01 UTC: declination 0, RA 0 (USNO); June solstice
        // 2025-06-21 02:42 UTC: declination +23.44°. The low-precision series (no nutation or
        // aberration) is good to a few arcminutes: 0.1° tolerance.
        let at = |s: &str| Epoch::parse(s).unwrap();
        let eq = sun_direction(&at("2025-03-20T09:01:00Z"));
        assert!(eq.z.asin().to_degrees().abs() < 0.1);
        assert!(eq.y.atan2(eq.x).to_degrees().abs() < 0.1);
        let solstice = at("2025-06-21T02:42:00Z");
        let so = sun_direction(&solstice);
        assert!((so.z.asin().to_degrees() - 23.436).abs() < 0.1);
        // Distance near aphelion ≈ 1.016 AU.
        let r = sun_position_m(solstice.mjd_tt()).norm();
        assert!((r / AU_M - 1.016).abs() < 0.002);
    }
}
