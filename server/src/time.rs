//! UTC instants at the edges: integer microseconds since the Unix epoch inside, ISO 8601 with `Z`
//! on the wire.

use chrono::{DateTime, SecondsFormat, Utc};

/// Now [µs since 1970-01-01T00:00:00Z].
#[must_use]
pub fn now_us() -> i64 {
    Utc::now().timestamp_micros()
}

/// ISO 8601 UTC with `Z`, microsecond precision.
#[must_use]
pub fn iso(us: i64) -> String {
    DateTime::<Utc>::from_timestamp_micros(us).map_or_else(
        || "invalid".to_owned(),
        |d| d.to_rfc3339_opts(SecondsFormat::Micros, true),
    )
}

/// Parse an ISO 8601 / RFC 3339 instant (with `Z` or an offset; a missing zone is read as UTC,
/// as Space-Track and CelesTrak epochs come without one).
pub fn parse_iso_us(text: &str) -> Result<i64, String> {
    let t = text.trim();
    if let Ok(d) = DateTime::parse_from_rfc3339(t) {
        return Ok(d.with_timezone(&Utc).timestamp_micros());
    }
    for fmt in [
        "%Y-%m-%dT%H:%M:%S%.f",
        "%Y-%m-%dT%H:%M:%S",
        "%Y-%m-%d %H:%M:%S%.f",
        "%Y-%m-%d",
    ] {
        if let Ok(n) = chrono::NaiveDateTime::parse_from_str(t, fmt) {
            return Ok(n.and_utc().timestamp_micros());
        }
        if fmt == "%Y-%m-%d"
            && let Ok(d) = chrono::NaiveDate::parse_from_str(t, fmt)
            && let Some(n) = d.and_hms_opt(0, 0, 0)
        {
            return Ok(n.and_utc().timestamp_micros());
        }
    }
    Err(format!(
        "{text:?} is not an ISO 8601 UTC instant (e.g. 2026-12-13T02:00:00Z)"
    ))
}

/// MJD (UTC) of an instant [µs].
#[must_use]
pub fn mjd_utc(us: i64) -> f64 {
    40_587.0 + us as f64 / 86_400e6
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn instants_round_trip_with_z() {
        let us = parse_iso_us("2026-12-13T02:00:00.123456Z").unwrap();
        assert_eq!(iso(us), "2026-12-13T02:00:00.123456Z");
        assert_eq!(parse_iso_us("2026-12-13T02:00:00.123456").unwrap(), us);
        assert!(parse_iso_us("13/12/2026").is_err());
        // MJD 40587 is 1970-01-01 (the Unix epoch).
        assert!((mjd_utc(0) - 40_587.0).abs() < 1e-12);
    }
}
