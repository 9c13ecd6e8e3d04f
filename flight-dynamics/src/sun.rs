//! Low-precision Sun position and the time scales it needs.
//!
//! The Sun's geocentric position to 0.01° (the Astronomical Almanac's low-precision formulae), in
//! the mean equator and equinox of date, which dragfleet's inertial frame approximates (precession over a mission changes the Sun's
//! direction by well under the diurnal bulge's own width).

use std::f64::consts::TAU;

/// TT − UTC [s] since 2017-01-01: 32.184 s + 37 leap seconds (IERS Bulletin C). No leap second has
/// been announced since; a mission reaching a new one needs this updated.
pub const TT_MINUS_UTC_S: f64 = 69.184;

/// Modified Julian Date of J2000.0 (2000-01-01 12:00 TT).
pub const MJD_J2000: f64 = 51_544.5;

/// Astronomical unit [m] (IAU 2012).
pub const AU_M: f64 = 149_597_870_700.0;

/// Modified Julian Date (UTC) of a Gregorian calendar date and time of day (UTC).
#[must_use]
pub fn mjd_from_calendar(year: i32, month: u32, day: u32, seconds_of_day: f64) -> f64 {
    // Fliegel & Van Flandern (1968) day number, valid for the Gregorian calendar.
    let (y, m, d) = (i64::from(year), i64::from(month), i64::from(day));
    let a = (14 - m) / 12;
    let yy = y + 4800 - a;
    let mm = m + 12 * a - 3;
    let jdn = d + (153 * mm + 2) / 5 + 365 * yy + yy / 4 - yy / 100 + yy / 400 - 32_045;
    (jdn as f64 - 2_400_001.0) + seconds_of_day / 86_400.0
}

/// Parse an ISO 8601 UTC instant `YYYY-MM-DDTHH:MM:SS[.fff]Z` into MJD (UTC).
pub fn parse_utc_mjd(text: &str) -> Result<f64, String> {
    let bad = || format!("expected an ISO 8601 UTC instant like 2025-03-20T00:00:00Z, got {text:?}");
    let t = text.strip_suffix('Z').ok_or_else(bad)?;
    let (date, time) = t.split_once('T').ok_or_else(bad)?;
    let d: Vec<&str> = date.split('-').collect();
    let h: Vec<&str> = time.split(':').collect();
    if d.len() != 3 || h.len() != 3 {
        return Err(bad());
    }
    let year: i32 = d[0].parse().map_err(|_| bad())?;
    let month: u32 = d[1].parse().map_err(|_| bad())?;
    let day: u32 = d[2].parse().map_err(|_| bad())?;
    let hour: u32 = h[0].parse().map_err(|_| bad())?;
    let minute: u32 = h[1].parse().map_err(|_| bad())?;
    let second: f64 = h[2].parse().map_err(|_| bad())?;
    let days_in_month = match month {
        1 | 3 | 5 | 7 | 8 | 10 | 12 => 31,
        4 | 6 | 9 | 11 => 30,
        2 if (year % 4 == 0 && year % 100 != 0) || year % 400 == 0 => 29,
        2 => 28,
        _ => return Err(bad()),
    };
    if !(1..=days_in_month).contains(&day) || hour > 23 || minute > 59 || !(0.0..61.0).contains(&second) {
        return Err(bad());
    }
    Ok(mjd_from_calendar(
        year,
        month,
        day,
        f64::from(hour * 3600 + minute * 60) + second,
    ))
}

/// Geocentric Sun position [m] at `mjd_tt` (Terrestrial Time), in the mean equator and equinox
/// of date: the Astronomical Almanac's low-precision formulae (section C, "Sun"; 0.01° from 1950
/// to 2050, apparent place). Why not Montenbruck & Gill's eq. 3.43: it holds the perihelion
/// fixed, which by 2027 puts the Sun 0.09° late in longitude (1.4 s in eclipse timing, caught
/// against Orekit's DE440 Sun).
#[must_use]
pub fn sun_position_m(mjd_tt: f64) -> [f64; 3] {
    let n = mjd_tt - MJD_J2000; // days from J2000.0
    let deg = std::f64::consts::PI / 180.0;
    let l = (280.460 + 0.985_647_4 * n) * deg;
    let g = ((357.528 + 0.985_600_3 * n) * deg).rem_euclid(TAU);
    let lambda = (l + 1.915 * deg * g.sin() + 0.020 * deg * (2.0 * g).sin()).rem_euclid(TAU);
    let eps = (23.439 - 0.000_000_4 * n) * deg;
    let r = (1.000_14 - 0.016_71 * g.cos() - 0.000_14 * (2.0 * g).cos()) * AU_M;
    let (sl, cl) = lambda.sin_cos();
    let (se, ce) = eps.sin_cos();
    [r * cl, r * sl * ce, r * sl * se]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_mjd_of_j2000_and_a_known_date() {
        // MJD 51544.0 is 2000-01-01 00:00; MJD 60000 is 2023-02-25 (USNO tables).
        assert!((mjd_from_calendar(2000, 1, 1, 0.0) - 51_544.0).abs() < 1e-9);
        assert!((mjd_from_calendar(2023, 2, 25, 0.0) - 60_000.0).abs() < 1e-9);
        assert!((parse_utc_mjd("2000-01-01T12:00:00Z").unwrap() - 51_544.5).abs() < 1e-12);
        assert!(parse_utc_mjd("2000-02-30T00:00:00Z").is_err());
        assert!(parse_utc_mjd("2000-01-01T00:00:00").is_err());
    }

    #[test]
    fn val_sun_at_the_equinox_and_solstice() {
        // March equinox 2025-03-20 09:01 UTC: declination 0, RA 0 (USNO); June solstice
        // 2025-06-21 02:42 UTC: declination +23.44°. The low-precision series (no nutation or
        // aberration) is good to a few arcminutes: 0.1° tolerance.
        let eq = sun_position_m(parse_utc_mjd("2025-03-20T09:01:00Z").unwrap() + TT_MINUS_UTC_S / 86_400.0);
        let r = (eq[0] * eq[0] + eq[1] * eq[1] + eq[2] * eq[2]).sqrt();
        assert!((eq[2] / r).asin().to_degrees().abs() < 0.1);
        assert!(eq[1].atan2(eq[0]).to_degrees().abs() < 0.1);
        let so = sun_position_m(parse_utc_mjd("2025-06-21T02:42:00Z").unwrap() + TT_MINUS_UTC_S / 86_400.0);
        let r = (so[0] * so[0] + so[1] * so[1] + so[2] * so[2]).sqrt();
        assert!(((so[2] / r).asin().to_degrees() - 23.436).abs() < 0.1);
        // Distance near aphelion ≈ 1.016 AU.
        assert!((r / AU_M - 1.016).abs() < 0.002);
    }
}
