//! Instants: one type, [`Epoch`], with the time scale explicit wherever a time enters or leaves
//! (UTC on the wire, TT for the Sun and precession, GPS or TT in some tracking formats), and the
//! one ISO 8601 parser of dragfleet.
//!
//! Leap seconds come from hifitime's table (IERS Bulletin C, 37 s since 2017-01-01), so TT − UTC
//! is 65.184 s for a 2008 element set and 69.184 s today, not a constant. Inside, an epoch is held
//! in TAI: differences and offsets are SI seconds, also across a leap second. Storage keeps
//! integer microseconds of Unix time (UTC), the resolution of every instant the service emits.

use std::fmt;

use hifitime::{Duration, Unit};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use thiserror::Error;

/// The time scales dragfleet reads and writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TimeScale {
    /// Coordinated Universal Time (with leap seconds).
    Utc,
    /// Terrestrial Time: TAI + 32.184 s.
    Tt,
    /// International Atomic Time.
    Tai,
    /// GPS time: TAI − 19 s.
    Gps,
}

impl TimeScale {
    fn hifitime(self) -> hifitime::TimeScale {
        match self {
            Self::Utc => hifitime::TimeScale::UTC,
            Self::Tt => hifitime::TimeScale::TT,
            Self::Tai => hifitime::TimeScale::TAI,
            Self::Gps => hifitime::TimeScale::GPST,
        }
    }

    /// The scale a CCSDS `TIME_SYSTEM` value names (UTC, TT, TAI, GPS).
    #[must_use]
    pub fn from_ccsds(name: &str) -> Option<Self> {
        match name.trim().to_ascii_uppercase().as_str() {
            "UTC" => Some(Self::Utc),
            "TT" => Some(Self::Tt),
            "TAI" => Some(Self::Tai),
            "GPS" => Some(Self::Gps),
            _ => None,
        }
    }
}

/// Why a time could not be read or built.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum TimeError {
    /// Not an ISO 8601 instant this parser accepts.
    #[error("{text:?} is not an ISO 8601 instant (e.g. 2026-12-13T02:00:00Z): {reason}")]
    Syntax {
        /// The text as given.
        text: String,
        /// What is wrong.
        reason: &'static str,
    },
    /// A calendar date or time of day that does not exist.
    #[error("{text:?} is not a valid date and time: {reason}")]
    Calendar {
        /// The text (or the fields) given.
        text: String,
        /// What is wrong.
        reason: &'static str,
    },
}

/// An instant. Ordered, hashable, printed as ISO 8601 UTC with `Z` and microseconds.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Epoch(hifitime::Epoch);

/// Microseconds per second.
const US_PER_S: i64 = 1_000_000;

/// 1970-01-01T00:00:00 UTC (the Unix epoch) on the UTC clock face, in seconds after hifitime's
/// reference 1900-01-01T00:00:00: 70 years of 365 days and 17 leap days.
const UNIX_AFTER_J1900_S: i64 = 2_208_988_800;

/// ΔAT = TAI − UTC from a day after the last leap second hifitime's table holds (IERS Bulletin C)
/// on: constant there, so Unix time and TAI differ by a fixed offset and converting needs no
/// look-up in the table (done ~10 times per printed timestamp otherwise). Earlier instants go
/// through hifitime.
struct SettledLeapSeconds {
    /// ΔAT [s] after the last leap second.
    delta_at_s: i64,
    /// The first Unix time [µs] of the fast path.
    from_unix_us: i64,
    /// The same instant in TAI [ns after 1900-01-01T00:00:00 TAI].
    from_tai_ns: i128,
}

fn settled_leap_seconds() -> &'static SettledLeapSeconds {
    static SETTLED: std::sync::OnceLock<SettledLeapSeconds> = std::sync::OnceLock::new();
    SETTLED.get_or_init(|| {
        use hifitime::leap_seconds::LatestLeapSeconds;
        let last = LatestLeapSeconds::default().rev().find(|l| l.announced_by_iers);
        match last {
            // The table's instants are on the UTC clock face after 1900; ΔAT a whole number.
            Some(l) if l.delta_at.fract() == 0.0 => {
                let delta_at_s = l.delta_at as i64;
                let from_utc_s = l.timestamp_tai_s as i64 + 86_400;
                SettledLeapSeconds {
                    delta_at_s,
                    from_unix_us: (from_utc_s - UNIX_AFTER_J1900_S) * US_PER_S,
                    from_tai_ns: i128::from(from_utc_s + delta_at_s) * 1_000_000_000,
                }
            }
            // No usable table entry: every instant through hifitime.
            _ => SettledLeapSeconds {
                delta_at_s: 0,
                from_unix_us: i64::MAX,
                from_tai_ns: i128::MAX,
            },
        }
    })
}

impl Epoch {
    fn tai(e: hifitime::Epoch) -> Self {
        Self(e.to_time_scale(hifitime::TimeScale::TAI))
    }

    /// The instant on the UTC scale. hifitime 4.3 converts TAI to UTC with a ΔAT looked up at the
    /// TAI instant, one second off in the ΔAT seconds before each leap second (its UTC to TAI
    /// conversion is right): correct by the round trip's error.
    fn utc(&self) -> hifitime::Epoch {
        let u = self.0.to_time_scale(hifitime::TimeScale::UTC);
        let error = u.to_time_scale(hifitime::TimeScale::TAI) - self.0;
        u - error
    }

    /// The instant `us` microseconds of Unix time (UTC, leap seconds not counted) after
    /// 1970-01-01T00:00:00Z: the storage and wire resolution.
    #[must_use]
    pub fn from_unix_us(us: i64) -> Self {
        let settled = settled_leap_seconds();
        if us >= settled.from_unix_us {
            let tai_ns =
                i128::from(us) * 1_000 + i128::from(UNIX_AFTER_J1900_S + settled.delta_at_s) * 1_000_000_000;
            return Self(hifitime::Epoch::from_duration(
                Duration::from_total_nanoseconds(tai_ns),
                hifitime::TimeScale::TAI,
            ));
        }
        Self::from_unix_us_by_table(us)
    }

    fn from_unix_us_by_table(us: i64) -> Self {
        Self::tai(hifitime::Epoch::from_unix_duration(us * Unit::Microsecond))
    }

    /// Unix time [µs], rounded to the nearest microsecond.
    #[must_use]
    pub fn unix_us(&self) -> i64 {
        let settled = settled_leap_seconds();
        let tai_ns = self.0.duration.total_nanoseconds();
        if tai_ns >= settled.from_tai_ns {
            let ns = tai_ns - i128::from(UNIX_AFTER_J1900_S + settled.delta_at_s) * 1_000_000_000;
            return ((ns + ns.signum() * 500) / 1000) as i64;
        }
        self.unix_us_by_table()
    }

    fn unix_us_by_table(&self) -> i64 {
        let ns = self.utc().to_unix_duration().total_nanoseconds();
        ((ns + ns.signum() * 500) / 1000) as i64
    }

    /// The instant of a calendar date and time of day in `scale`.
    pub fn from_calendar(
        (year, month, day): (i32, u8, u8),
        (hour, minute, second, nanos): (u8, u8, u8, u32),
        scale: TimeScale,
    ) -> Result<Self, TimeError> {
        let bad = |reason| TimeError::Calendar {
            text: format!("{year:04}-{month:02}-{day:02}T{hour:02}:{minute:02}:{second:02}"),
            reason,
        };
        if second == 60 {
            // Unix time cannot hold 23:59:60; no tracking product we read uses it.
            return Err(bad("leap-second instants (second 60) are not accepted"));
        }
        hifitime::Epoch::maybe_from_gregorian(year, month, day, hour, minute, second, nanos, scale.hifitime())
            .map(Self::tai)
            .map_err(|_| bad("no such date or time of day"))
    }

    /// Parse an ISO 8601 instant; a text without a zone is read as UTC (Space-Track and
    /// CelesTrak epochs come without one).
    pub fn parse(text: &str) -> Result<Self, TimeError> {
        Self::parse_in(text, TimeScale::Utc)
    }

    /// Parse an ISO 8601 instant: `YYYY-MM-DD` or `YYYY-DDD` (day of year, as CCSDS writes it),
    /// optionally followed by `T` (or a space) and `hh:mm:ss` with up to nine decimals, then `Z`,
    /// an offset `±hh:mm`, or nothing, in which case the time is in `scale` (an OEM's
    /// `TIME_SYSTEM`, say). A zone with a scale other than UTC is refused.
    pub fn parse_in(text: &str, scale: TimeScale) -> Result<Self, TimeError> {
        let syntax = |reason| TimeError::Syntax {
            text: text.to_owned(),
            reason,
        };
        let t = text.trim();
        let b = t.as_bytes();
        let digits = |from: usize, n: usize| -> Option<u32> {
            let s = b.get(from..from + n)?;
            s.iter()
                .all(u8::is_ascii_digit)
                .then(|| s.iter().fold(0, |v, d| v * 10 + u32::from(d - b'0')))
        };
        let year = digits(0, 4).ok_or_else(|| syntax("expected a four-digit year"))? as i32;
        if b.get(4) != Some(&b'-') {
            return Err(syntax("expected '-' after the year"));
        }
        // Calendar date (MM-DD) or ordinal date (DDD).
        let (month, day, mut pos) =
            if let (Some(m), Some(b'-'), Some(d)) = (digits(5, 2), b.get(7), digits(8, 2)) {
                (m as u8, d as u8, 10)
            } else if let Some(doy) = digits(5, 3) {
                let (m, d) = month_day_of(year, doy).ok_or_else(|| syntax("day of year out of range"))?;
                (m, d, 8)
            } else {
                return Err(syntax("expected YYYY-MM-DD or YYYY-DDD"));
            };
        let (mut hour, mut minute, mut second, mut nanos) = (0, 0, 0, 0);
        if pos < b.len() && matches!(b[pos], b'T' | b't' | b' ') {
            let (h, m, s) = (digits(pos + 1, 2), digits(pos + 4, 2), digits(pos + 7, 2));
            match (h, b.get(pos + 3), m, b.get(pos + 6), s) {
                (Some(h), Some(b':'), Some(m), Some(b':'), Some(s)) => {
                    (hour, minute, second) = (h as u8, m as u8, s as u8);
                }
                _ => return Err(syntax("expected hh:mm:ss after the date")),
            }
            pos += 9;
            if b.get(pos) == Some(&b'.') {
                let start = pos + 1;
                let mut end = start;
                while end < b.len() && b[end].is_ascii_digit() {
                    end += 1;
                }
                if end == start {
                    return Err(syntax("expected digits after the decimal point"));
                }
                // Nanoseconds: the first nine digits, zero-padded (finer digits are dropped).
                nanos = (0..9).fold(0, |v, k| {
                    v * 10
                        + b.get(start + k)
                            .filter(|_| start + k < end)
                            .map_or(0, |d| u32::from(d - b'0'))
                });
                pos = end;
            }
        }
        let (zone_scale, offset_s) = match &b[pos..] {
            [] => (scale, 0),
            [b'Z' | b'z'] => (TimeScale::Utc, 0),
            [sign @ (b'+' | b'-'), ..] => {
                let h = digits(pos + 1, 2);
                let (m, len) = match b.get(pos + 3) {
                    Some(b':') => (digits(pos + 4, 2), 6),
                    _ => (digits(pos + 3, 2), 5),
                };
                match (h, m) {
                    (Some(h), Some(m)) if pos + len == b.len() && h < 24 && m < 60 => {
                        let s = i64::from(h * 3600 + m * 60);
                        (TimeScale::Utc, if *sign == b'+' { s } else { -s })
                    }
                    _ => return Err(syntax("expected a zone Z or ±hh:mm")),
                }
            }
            _ => return Err(syntax("unexpected characters after the time")),
        };
        if zone_scale != scale && pos < b.len() {
            return Err(syntax(
                "a zone (Z or an offset) is UTC, but the time system here is not",
            ));
        }
        let e = Self::from_calendar((year, month, day), (hour, minute, second, nanos), zone_scale).map_err(
            |e| match e {
                TimeError::Calendar { reason, .. } => TimeError::Calendar {
                    text: text.to_owned(),
                    reason,
                },
                other => other,
            },
        )?;
        if offset_s == 0 {
            return Ok(e);
        }
        // A zone offset is civil time: it moves the clock face, not the SI seconds (the two differ
        // when a leap second falls between local and UTC midnight).
        let ns = e.utc().to_unix_duration().total_nanoseconds() - i128::from(offset_s) * 1_000_000_000;
        Ok(Self::tai(hifitime::Epoch::from_unix_duration(
            Duration::from_total_nanoseconds(ns),
        )))
    }

    /// This instant plus `seconds` SI seconds.
    #[must_use]
    pub fn plus_seconds(&self, seconds: f64) -> Self {
        Self(self.0 + seconds * Unit::Second)
    }

    /// SI seconds from `earlier` to this instant (negative if `earlier` is later).
    #[must_use]
    pub fn seconds_since(&self, earlier: &Self) -> f64 {
        (self.0 - earlier.0).to_seconds()
    }

    /// Modified Julian Date in UTC.
    #[must_use]
    pub fn mjd_utc(&self) -> f64 {
        self.utc().to_mjd_utc_days()
    }

    /// Modified Julian Date in Terrestrial Time (the Sun's and precession's argument).
    #[must_use]
    pub fn mjd_tt(&self) -> f64 {
        self.0.to_mjd_tt_days()
    }

    /// Modified Julian Date in UT1, taken as UTC (|UT1 − UTC| < 0.9 s: 0.4 mm/s of Earth
    /// rotation at LEO, far below tracking noise).
    #[must_use]
    pub fn mjd_ut1(&self) -> f64 {
        self.mjd_utc()
    }

    /// TT − UTC [s] at this instant: 32.184 s plus the leap seconds (ΔAT) in force.
    #[must_use]
    pub fn tt_minus_utc_s(&self) -> f64 {
        // Both counts run from 1900-01-01: their difference is ΔAT (from the corrected UTC).
        32.184 + (self.0.duration - self.utc().duration).to_seconds()
    }

    /// This instant `days` days later on the UTC clock face (a day of 86 400 Unix seconds: a
    /// window from Monday 00:00 UTC ends at the next Monday 00:00 UTC, leap second or not).
    #[must_use]
    pub fn plus_utc_days(&self, days: i64) -> Self {
        Self::from_unix_us(self.unix_us() + days * 86_400 * US_PER_S)
    }

    /// The same instant rounded to the microsecond (what storage keeps).
    #[must_use]
    pub fn round_to_us(&self) -> Self {
        Self::from_unix_us(self.unix_us())
    }

    /// The UTC calendar fields, rounded to the microsecond: (year, month, day, hour, minute,
    /// second, microsecond).
    #[must_use]
    pub fn utc_fields(&self) -> (i32, u8, u8, u8, u8, u8, u32) {
        // Unix time gives every UTC day 86 400 s, so the calendar is plain arithmetic on it (no
        // leap-second table; second 60 is never produced, as by the reader). Every timestamp the
        // service writes comes through here: hifitime's Gregorian conversion cost ~10 table
        // look-ups per call.
        const US_PER_DAY: i64 = 86_400 * US_PER_S;
        let us = self.unix_us();
        let (year, month, day) = civil_from_unix_days(us.div_euclid(US_PER_DAY));
        let of_day = us.rem_euclid(US_PER_DAY);
        let s = of_day / US_PER_S;
        (
            year,
            month,
            day,
            (s / 3_600) as u8,
            (s / 60 % 60) as u8,
            (s % 60) as u8,
            (of_day % US_PER_S) as u32,
        )
    }
}

/// The proleptic Gregorian (year, month, day) of the `days`-th day after 1970-01-01: the
/// era-of-400-years algorithm of H. Hinnant, "chrono-Compatible Low-Level Date Algorithms"
/// (`civil_from_days`), exact over the whole `i64` range the callers pass (|days| < 2^40).
fn civil_from_unix_days(days: i64) -> (i32, u8, u8) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097); // [0, 146096]
    let yoe = (doe - doe / 1_460 + doe / 36_524 - doe / 146_096) / 365; // [0, 399]
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100); // [0, 365], from 1 March
    let mp = (5 * doy + 2) / 153; // [0, 11], March = 0
    let day = (doy - (153 * mp + 2) / 5 + 1) as u8;
    let month = if mp < 10 { mp + 3 } else { mp - 9 } as u8;
    let year = yoe + era * 400 + i64::from(month <= 2);
    (year as i32, month, day)
}

/// Month and day of day `doy` (1-based) of `year` (Gregorian).
fn month_day_of(year: i32, doy: u32) -> Option<(u8, u8)> {
    let leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    let lengths = [
        31,
        if leap { 29 } else { 28 },
        31,
        30,
        31,
        30,
        31,
        31,
        30,
        31,
        30,
        31,
    ];
    let mut left = doy;
    if left == 0 {
        return None;
    }
    for (m, len) in lengths.iter().enumerate() {
        if left <= *len {
            return Some((m as u8 + 1, left as u8));
        }
        left -= len;
    }
    None
}

impl Epoch {
    /// The ISO text of a year 0–9999, its digits placed directly: every timestamp the service
    /// emits comes through here, and the formatting machinery cost more than the calendar.
    fn iso_bytes(&self) -> Option<[u8; 27]> {
        let (y, mo, d, h, mi, s, us) = self.utc_fields();
        if !(0..=9_999).contains(&y) {
            return None;
        }
        let mut out = *b"0000-00-00T00:00:00.000000Z";
        let mut put = |at: usize, width: usize, mut v: u32| {
            for k in (at..at + width).rev() {
                out[k] = b'0' + (v % 10) as u8;
                v /= 10;
            }
        };
        put(0, 4, y as u32);
        put(5, 2, u32::from(mo));
        put(8, 2, u32::from(d));
        put(11, 2, u32::from(h));
        put(14, 2, u32::from(mi));
        put(17, 2, u32::from(s));
        put(20, 6, us);
        Some(out)
    }
}

impl fmt::Display for Epoch {
    /// ISO 8601 UTC with `Z` and microseconds: `2026-12-13T02:00:00.000000Z`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(out) = self.iso_bytes() {
            return f.write_str(std::str::from_utf8(&out).map_err(|_| fmt::Error)?);
        }
        let (y, mo, d, h, mi, s, us) = self.utc_fields();
        write!(f, "{y:04}-{mo:02}-{d:02}T{h:02}:{mi:02}:{s:02}.{us:06}Z")
    }
}

impl fmt::Debug for Epoch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Epoch({self})")
    }
}

impl std::str::FromStr for Epoch {
    type Err = TimeError;
    fn from_str(s: &str) -> Result<Self, TimeError> {
        Self::parse(s)
    }
}

impl Serialize for Epoch {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        // As a plain string where it can be (collect_str goes through the formatter).
        match self.iso_bytes().as_ref().map(|b| std::str::from_utf8(b)) {
            Some(Ok(text)) => s.serialize_str(text),
            _ => s.collect_str(self),
        }
    }
}

impl<'de> Deserialize<'de> for Epoch {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = <std::borrow::Cow<'de, str>>::deserialize(d)?;
        Self::parse(&text).map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Result<Epoch, TimeError> {
        Epoch::parse(s)
    }

    #[test]
    fn val_unix_epoch_and_known_modified_julian_dates() {
        // MJD 40587 is 1970-01-01 (the Unix epoch); MJD 51544.5 is 2000-01-01 12:00 (J2000 in UTC
        // here); MJD 60000 is 2023-02-25 (USNO).
        assert!((Epoch::from_unix_us(0).mjd_utc() - 40_587.0).abs() < 1e-12);
        assert!((p("2000-01-01T12:00:00Z").unwrap().mjd_utc() - 51_544.5).abs() < 1e-10);
        assert!((p("2023-02-25").unwrap().mjd_utc() - 60_000.0).abs() < 1e-10);
    }

    #[test]
    fn val_tt_minus_utc_follows_the_leap_second_table() {
        // IERS Bulletin C: ΔAT = 33 s from 2006-01-01, 37 s from 2017-01-01; TT = TAI + 32.184 s.
        let old = p("2008-09-20T12:25:40.104Z").unwrap();
        assert!((old.tt_minus_utc_s() - 65.184).abs() < 1e-9);
        let now = p("2026-12-13T02:00:00Z").unwrap();
        assert!((now.tt_minus_utc_s() - 69.184).abs() < 1e-9);
        assert!(((now.mjd_tt() - now.mjd_utc()) * 86_400.0 - 69.184).abs() < 1e-5);
        // Across the 2016-12-31 leap second, one more SI second elapses than on the clock face.
        let before = p("2016-12-31T23:59:59Z").unwrap();
        let after = p("2017-01-01T00:00:00Z").unwrap();
        assert!((after.seconds_since(&before) - 2.0).abs() < 1e-9);
        assert_eq!(after.unix_us() - before.unix_us(), 1_000_000);
        // ΔAT holds up to the leap second itself: TT − UTC is 68.184 s a second before it.
        assert!((p("2016-12-31T23:59:59Z").unwrap().tt_minus_utc_s() - 68.184).abs() < 1e-9);
        // A zone offset is civil: 00:30 at +01:00 on New Year 2017 is 23:30 UTC, not 23:30:01.
        assert_eq!(
            p("2017-01-01T00:30:00+01:00").unwrap().to_string(),
            "2016-12-31T23:30:00.000000Z"
        );
        assert_eq!(
            p("2017-01-01T00:00:00Z").unwrap().plus_utc_days(-1),
            p("2016-12-31T00:00:00Z").unwrap()
        );
        // The seconds before the leap second print and store as they were given.
        for s in [
            "2016-12-31T23:59:00Z",
            "2016-12-31T23:59:58.5Z",
            "2016-12-31T23:59:59Z",
        ] {
            let e = p(s).unwrap();
            assert_eq!(Epoch::from_unix_us(e.unix_us()), e, "{s}");
            assert_eq!(e.to_string().replace(".000000", "").replace(".500000", ".5"), s);
        }
    }

    proptest::proptest! {
        /// The offset path equals hifitime's leap-second table, both ways, to the microsecond,
        /// from before the last leap second (the table there) to 2200.
        #[test]
        fn val_unix_time_by_offset_agrees_with_the_leap_second_table(
            us in 1_400_000_000_000_000i64..7_258_118_400_000_000i64,
        ) {
            let fast = Epoch::from_unix_us(us);
            let by_table = Epoch::from_unix_us_by_table(us);
            proptest::prop_assert_eq!(fast, by_table);
            proptest::prop_assert_eq!(fast.unix_us(), us);
            proptest::prop_assert_eq!(by_table.unix_us_by_table(), us);
        }
    }

    #[test]
    fn val_the_offset_path_starts_after_the_2017_leap_second() {
        // IERS Bulletin C: the last leap second so far ended 2016-12-31; ΔAT = 37 s since.
        let s = settled_leap_seconds();
        assert_eq!(s.delta_at_s, 37);
        assert_eq!(s.from_unix_us, 1_483_315_200 * US_PER_S, "2017-01-02T00:00:00Z");
        for us in [s.from_unix_us - 1, s.from_unix_us, s.from_unix_us + 1] {
            assert_eq!(Epoch::from_unix_us(us), Epoch::from_unix_us_by_table(us));
            assert_eq!(Epoch::from_unix_us(us).unix_us(), us);
        }
    }

    #[test]
    fn instants_print_as_iso_utc_with_z_and_microseconds_and_parse_back() {
        let e = p("2026-12-13T02:00:00.123456Z").unwrap();
        assert_eq!(e.to_string(), "2026-12-13T02:00:00.123456Z");
        assert_eq!(p(&e.to_string()).unwrap(), e);
        assert_eq!(p("2026-12-13T02:00:00.123456").unwrap(), e, "no zone: UTC");
        assert_eq!(p("2026-12-13 02:00:00.123456").unwrap(), e);
        assert_eq!(p("2026-12-13T04:00:00.123456+02:00").unwrap(), e);
        assert_eq!(p("2026-12-12T21:30:00.123456-0430").unwrap(), e);
        assert_eq!(
            p("2026-347T02:00:00.123456Z").unwrap(),
            e,
            "day 347 of 2026 is 13 December"
        );
        assert_eq!(
            p("2026-12-13").unwrap().to_string(),
            "2026-12-13T00:00:00.000000Z"
        );
        // Nanoseconds are kept inside and rounded to the microsecond on the wire.
        assert_eq!(
            p("2026-12-13T02:00:00.1234567Z").unwrap().to_string(),
            "2026-12-13T02:00:00.123457Z"
        );
        assert_eq!(
            p("2026-12-31T23:59:59.9999996Z").unwrap().to_string(),
            "2027-01-01T00:00:00.000000Z"
        );
        let before_1970 = p("1969-12-31T23:59:59.5Z").unwrap();
        assert_eq!(before_1970.unix_us(), -500_000);
        assert_eq!(before_1970.to_string(), "1969-12-31T23:59:59.500000Z");
    }

    #[test]
    fn a_time_in_another_scale_is_that_many_seconds_off_utc() {
        // GPS = TAI − 19 s and TAI = UTC + 37 s since 2017: GPS − UTC = 18 s (IERS, US Naval Obs.).
        let gps = Epoch::parse_in("2026-12-13T02:00:18", TimeScale::Gps).unwrap();
        assert_eq!(gps, p("2026-12-13T02:00:00Z").unwrap());
        let tt = Epoch::parse_in("2026-12-13T02:01:09.184", TimeScale::Tt).unwrap();
        assert_eq!(tt, p("2026-12-13T02:00:00Z").unwrap());
        assert!(Epoch::parse_in("2026-12-13T02:00:00Z", TimeScale::Tt).is_err());
    }

    #[test]
    fn malformed_or_impossible_instants_are_refused() {
        for bad in [
            "13/12/2026",
            "yesterday",
            "2026-1-3T02:00:00Z",
            "2026-12-13T02:00Z",
            "2026-12-13T02:00:00ZZ",
            "2026-12-13T02:00:00.Z",
            "2026-12-13T02:00:00 UTC",
            "2026-12-13T25:00:00Z",
            "2026-02-29T00:00:00Z",
            "2026-366T00:00:00Z",
            "2016-12-31T23:59:60Z",
            "",
        ] {
            assert!(p(bad).is_err(), "{bad:?} was accepted");
        }
        assert!(
            p("2024-02-29T00:00:00Z").is_ok() && p("2024-366").is_ok(),
            "leap year"
        );
    }

    #[test]
    fn offsets_are_si_seconds_and_round_trip_through_microseconds() {
        let e = Epoch::from_unix_us(1_797_127_200_123_456);
        assert_eq!(e.plus_seconds(1.5).unix_us(), 1_797_127_201_623_456);
        assert!((e.plus_seconds(86_400.25).seconds_since(&e) - 86_400.25).abs() < 1e-9);
        assert_eq!(e.round_to_us(), e);
        let json = serde_json::to_string(&e).unwrap();
        assert_eq!(json, "\"2026-12-13T02:00:00.123456Z\"");
        assert_eq!(serde_json::from_str::<Epoch>(&json).unwrap(), e);
    }
}
