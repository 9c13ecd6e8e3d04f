//! What the physics allows a tracking record to say, checked at the boundary before anything is
//! stored: a bound Earth orbit whose perigee is above the atmosphere's dense layers and whose
//! apogee is inside the range the drag model covers, with an epoch the service clock can believe.
//!
//! The limits, and where they come from:
//! - **Perigee altitude ≥ 100 km** ([`PERIGEE_MIN_ALTITUDE_M`]): the Kármán line. Below it the
//!   drag at perigee brings an orbit down within a revolution or two; no element set of a
//!   satellite dragfleet flies can be there (and one with a perigee below 0 km is inside the Earth).
//! - **Apogee altitude ≤ 1000 km** on the mean elements ([`APOGEE_MAX_ALTITUDE_M`]): the top of
//!   the atmosphere model's table (Vallado Table 8-4), above which the drag the planner flies with
//!   is not defined. The osculating state, before averaging, may reach 2000 km (the top of LEO)
//!   ([`OSCULATING_APOGEE_MAX_ALTITUDE_M`]) so that J2's short-period terms never refuse a
//!   record whose mean orbit is in range.
//! - **Bound orbits only**: specific energy v²/2 − μ/r < 0, so a > 0 and e < 1.
//! - **Inclination in [0°, 180°]**: the range of the angle between two unit normals.
//! - **Epochs**: not before Sputnik 1's launch (1957-10-04T19:28:34Z; no satellite was tracked
//!   before it) and no more than [`EPOCH_MAX_AHEAD_S`] (1 day) after the service clock: an element
//!   set is fitted to observations already made, so its epoch is at most hours ahead (predicted
//!   sets); one further ahead would stay the "latest" record for its satellite until then. There is
//!   no age limit beyond Sputnik: loading years of history is legitimate, and plans already refuse
//!   tracking that is too old for them (`max_tracking_age`).

use flight_dynamics::constants::{MU_EARTH_M3_S2, R_EARTH_M};
use flight_dynamics::mean_elements::MeanElements;

use super::{ParsedRecord, RecordError};
use crate::model::Epoch;
use crate::model::tracking::RecordFormat;

/// Lowest perigee altitude accepted [m] (the Kármán line).
pub const PERIGEE_MIN_ALTITUDE_M: f64 = 100e3;
/// Highest mean apogee altitude accepted [m] (the top of the atmosphere model's table).
pub const APOGEE_MAX_ALTITUDE_M: f64 = 1000e3;
/// Highest osculating apogee altitude accepted before averaging [m] (the top of LEO).
pub const OSCULATING_APOGEE_MAX_ALTITUDE_M: f64 = 2000e3;
/// How far after the service clock an epoch may lie [s].
pub const EPOCH_MAX_AHEAD_S: f64 = 86_400.0;

/// Sputnik 1's launch, 1957-10-04T19:28:34Z: no satellite tracking is older.
#[must_use]
pub fn first_satellite_epoch() -> Epoch {
    // 1957-10-04T19:28:34Z in Unix microseconds: −386,310,686 s.
    Epoch::from_unix_us(-386_310_686_000_000)
}

fn error(line: usize, field: &str, message: String) -> RecordError {
    RecordError {
        line,
        column: None,
        field: Some(field.to_owned()),
        message,
    }
}

/// The field names a format gives its elements (OMM keys, TLE words).
fn element_field(format: RecordFormat, which: &str) -> String {
    match format {
        RecordFormat::Omm => which.to_ascii_uppercase(),
        _ => which.to_owned(),
    }
}

/// SGP4 mean elements (TLE, OMM) that describe a possible orbit: finite, 0 ≤ e < 1,
/// 0° ≤ i ≤ 180°, and a perigee (from the mean motion by Kepler's third law) above
/// [`PERIGEE_MIN_ALTITUDE_M`]. The parsers apply it; the apogee limit is the service's (the drag
/// model's range, [`check_state`], [`check_mean`]) and is applied at ingest, so the parsers still
/// read element sets of higher orbits (Vanguard 1 in Vallado's verification set).
pub fn check_sgp4_elements(e: &sgp4::Elements, format: RecordFormat, line: usize) -> Result<(), RecordError> {
    let f = |w: &str| element_field(format, w);
    for (which, v) in [
        ("mean_motion", e.mean_motion),
        ("eccentricity", e.eccentricity),
        ("inclination", e.inclination),
        ("ra_of_asc_node", e.right_ascension),
        ("arg_of_pericenter", e.argument_of_perigee),
        ("mean_anomaly", e.mean_anomaly),
        ("bstar", e.drag_term),
        ("mean_motion_dot", e.mean_motion_dot),
        ("mean_motion_ddot", e.mean_motion_ddot),
    ] {
        if !v.is_finite() {
            return Err(error(
                line,
                &f(which),
                format!("must be a finite number, got {v}"),
            ));
        }
    }
    if !(0.0..=180.0).contains(&e.inclination) {
        return Err(error(
            line,
            &f("inclination"),
            format!("{}° is not an inclination (0° to 180°)", e.inclination),
        ));
    }
    if !(0.0..1.0).contains(&e.eccentricity) {
        return Err(error(
            line,
            &f("eccentricity"),
            format!(
                "{} is not a closed orbit's eccentricity (0 ≤ e < 1)",
                e.eccentricity
            ),
        ));
    }
    if e.mean_motion <= 0.0 {
        return Err(error(
            line,
            &f("mean_motion"),
            format!(
                "{} rev/day is not a mean motion (it must be positive)",
                e.mean_motion
            ),
        ));
    }
    // Kepler's third law: a = (μ / n²)^(1/3), n in rad/s.
    let n = e.mean_motion * std::f64::consts::TAU / 86_400.0;
    let a = (MU_EARTH_M3_S2 / (n * n)).cbrt();
    let perigee = a * (1.0 - e.eccentricity) - R_EARTH_M;
    if perigee < PERIGEE_MIN_ALTITUDE_M {
        return Err(error(
            line,
            &f(if e.eccentricity > 0.01 {
                "eccentricity"
            } else {
                "mean_motion"
            }),
            format!(
                "{} rev/day with e = {} puts the perigee at {:.0} km altitude, below {:.0} km: {}",
                e.mean_motion,
                e.eccentricity,
                perigee / 1e3,
                PERIGEE_MIN_ALTITUDE_M / 1e3,
                if perigee < 0.0 {
                    "inside the Earth"
                } else {
                    "no orbit survives there"
                }
            ),
        ));
    }
    Ok(())
}

/// An osculating state (any format) that is a bound orbit with its perigee above
/// [`PERIGEE_MIN_ALTITUDE_M`] and its apogee below [`OSCULATING_APOGEE_MAX_ALTITUDE_M`].
pub fn check_state(p: &ParsedRecord) -> Result<(), RecordError> {
    let (r, v) = (p.state.r_m, p.state.v_m_s);
    let (pos, vel) = match p.format {
        RecordFormat::Gps => ("position_m", "velocity_m_s"),
        RecordFormat::Oem => ("position", "velocity"),
        _ => ("elements", "elements"),
    };
    let rn = r.norm();
    let vn = v.norm();
    if !(rn.is_finite() && vn.is_finite()) || rn <= 0.0 {
        return Err(error(p.line, pos, "must be finite numbers".into()));
    }
    // Specific orbital energy ε = v²/2 − μ/r: a bound orbit has ε < 0 (v below the escape speed
    // sqrt(2μ/r)).
    let energy = vn * vn / 2.0 - MU_EARTH_M3_S2 / rn;
    if energy >= 0.0 {
        return Err(error(
            p.line,
            vel,
            format!(
                "{:.0} m/s at {:.0} km is at or above the escape speed {:.0} m/s: not an Earth orbit",
                vn,
                rn / 1e3,
                (2.0 * MU_EARTH_M3_S2 / rn).sqrt()
            ),
        ));
    }
    let a = -MU_EARTH_M3_S2 / (2.0 * energy);
    let h = r.cross(&v).norm();
    // e² = 1 + 2 ε h² / μ² (vis-viva and the angular momentum).
    let e = (1.0 + 2.0 * energy * h * h / (MU_EARTH_M3_S2 * MU_EARTH_M3_S2))
        .max(0.0)
        .sqrt();
    let (perigee, apogee) = (a * (1.0 - e) - R_EARTH_M, a * (1.0 + e) - R_EARTH_M);
    if perigee < PERIGEE_MIN_ALTITUDE_M {
        return Err(error(
            p.line,
            vel,
            format!(
                "this state's orbit (a = {:.0} km, e = {e:.4}) has its perigee at {:.0} km altitude, below {:.0} km{}",
                a / 1e3,
                perigee / 1e3,
                PERIGEE_MIN_ALTITUDE_M / 1e3,
                if perigee < 0.0 { ": inside the Earth" } else { "" }
            ),
        ));
    }
    if apogee > OSCULATING_APOGEE_MAX_ALTITUDE_M {
        return Err(error(
            p.line,
            vel,
            format!(
                "this state's orbit (a = {:.0} km, e = {e:.4}) has its apogee at {:.0} km altitude, above {:.0} km: outside the drag model's range",
                a / 1e3,
                apogee / 1e3,
                OSCULATING_APOGEE_MAX_ALTITUDE_M / 1e3
            ),
        ));
    }
    Ok(())
}

/// Mean elements that are finite and whose apogee lies inside the drag model's range.
pub fn check_mean(p: &ParsedRecord, m: &MeanElements) -> Result<(), RecordError> {
    let all = [m.a_m, m.e, m.i_rad, m.raan_rad, m.theta_rad];
    if !all.iter().all(|v| v.is_finite()) || m.argp_rad.is_some_and(|v| !v.is_finite()) {
        return Err(error(
            p.line,
            "state",
            "its mean elements are not finite numbers".into(),
        ));
    }
    let (perigee, apogee) = (m.a_m * (1.0 - m.e) - R_EARTH_M, m.a_m * (1.0 + m.e) - R_EARTH_M);
    if perigee < PERIGEE_MIN_ALTITUDE_M || apogee > APOGEE_MAX_ALTITUDE_M {
        return Err(error(
            p.line,
            "state",
            format!(
                "its mean orbit spans {:.0}–{:.0} km altitude; dragfleet accepts {:.0}–{:.0} km (the drag model's range)",
                perigee / 1e3,
                apogee / 1e3,
                PERIGEE_MIN_ALTITUDE_M / 1e3,
                APOGEE_MAX_ALTITUDE_M / 1e3
            ),
        ));
    }
    Ok(())
}

/// An epoch after Sputnik and at most [`EPOCH_MAX_AHEAD_S`] after `now` (the service clock).
pub fn check_epoch(p: &ParsedRecord, now: Epoch) -> Result<(), RecordError> {
    let field = if p.format == RecordFormat::Omm {
        "EPOCH"
    } else {
        "epoch"
    };
    let first = first_satellite_epoch();
    if p.epoch < first {
        return Err(error(
            p.line,
            field,
            format!("{} is before the first satellite (Sputnik 1, {first})", p.epoch),
        ));
    }
    let ahead = p.epoch.seconds_since(&now);
    if ahead > EPOCH_MAX_AHEAD_S {
        return Err(error(
            p.line,
            field,
            format!(
                "{} is {:.1} days after the service clock ({now}); at most {:.0} day ahead is accepted",
                p.epoch,
                ahead / 86_400.0,
                EPOCH_MAX_AHEAD_S / 86_400.0
            ),
        ));
    }
    Ok(())
}

/// Text a record carries (its name, its verbatim form) without control characters: NUL and the
/// other C0/C1 controls are refused (PostgreSQL cannot store NUL in text; SQLite would, so both
/// refuse it here alike). The verbatim record may hold line breaks and tabs.
pub fn check_text(p: &ParsedRecord) -> Result<(), RecordError> {
    if let Some(n) = &p.name
        && let Some(c) = n.chars().find(|c| c.is_control())
    {
        return Err(error(
            p.line,
            "name",
            format!("contains the control character U+{:04X}", u32::from(c)),
        ));
    }
    if let Some(c) = p
        .raw
        .chars()
        .find(|c| c.is_control() && !matches!(c, '\n' | '\r' | '\t'))
    {
        return Err(error(
            p.line,
            "record",
            format!("contains the control character U+{:04X}", u32::from(c)),
        ));
    }
    Ok(())
}
