//! Cadences of the scheduled jobs: slots at anchor + k · period (UTC), and the clock the
//! scheduler reads (tests drive a manual one; nothing waits for wall-clock time).

use std::sync::atomic::{AtomicI64, Ordering};

/// µs per day.
pub const DAY_US: i64 = 86_400_000_000;

/// Minutes after midnight of an `HH:MM` (UTC) time of day.
#[must_use]
pub fn hhmm_minutes(text: &str) -> Option<i64> {
    let (h, m) = text.split_once(':')?;
    if h.len() != 2 || m.len() != 2 {
        return None;
    }
    let (h, m) = (h.parse::<i64>().ok()?, m.parse::<i64>().ok()?);
    ((0..24).contains(&h) && (0..60).contains(&m)).then_some(h * 60 + m)
}

/// Days after Monday of an English weekday name.
#[must_use]
pub fn weekday_index(text: &str) -> Option<i64> {
    const DAYS: [&str; 7] = [
        "monday",
        "tuesday",
        "wednesday",
        "thursday",
        "friday",
        "saturday",
        "sunday",
    ];
    DAYS.iter()
        .position(|d| d.eq_ignore_ascii_case(text))
        .map(|i| i as i64)
}

/// Slots anchor + k · period [µs since the Unix epoch].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Cadence {
    /// One slot [µs].
    pub anchor_us: i64,
    /// Between slots [µs].
    pub period_us: i64,
}

impl Cadence {
    /// Every `every_hours` from the time of day `at_minutes` of 1970-01-01 (nightly: 24 h).
    #[must_use]
    pub fn every(every_hours: f64, at_minutes: i64) -> Self {
        Self {
            anchor_us: at_minutes * 60_000_000,
            period_us: ((every_hours * 3.6e9).round() as i64).max(60_000_000),
        }
    }

    /// Weekly on `weekday` (0 = Monday) at `at_minutes` UTC. 1970-01-05 was a Monday.
    #[must_use]
    pub fn weekly(weekday: i64, at_minutes: i64) -> Self {
        Self {
            anchor_us: (4 + weekday) * DAY_US + at_minutes * 60_000_000,
            period_us: 7 * DAY_US,
        }
    }

    /// The latest slot at or before `now_us`.
    #[must_use]
    pub fn latest(&self, now_us: i64) -> i64 {
        self.anchor_us + (now_us - self.anchor_us).div_euclid(self.period_us) * self.period_us
    }

    /// The first slot after `now_us`.
    #[must_use]
    pub fn next(&self, now_us: i64) -> i64 {
        self.latest(now_us) + self.period_us
    }
}

/// What time it is, for the scheduler and the drift watch.
pub trait Clock: Send + Sync + std::fmt::Debug {
    /// Now [µs since the Unix epoch, UTC].
    fn now_us(&self) -> i64;
}

/// The system clock.
#[derive(Debug, Default, Clone, Copy)]
pub struct SystemClock;

impl Clock for SystemClock {
    fn now_us(&self) -> i64 {
        crate::time::now_us()
    }
}

/// The system clock shifted to start at a chosen instant (drills, end-to-end tests).
#[derive(Debug, Clone, Copy)]
pub struct OffsetClock {
    offset_us: i64,
}

impl OffsetClock {
    /// A clock that reads `start_us` now and runs at the system clock's rate.
    #[must_use]
    pub fn starting_at(start_us: i64) -> Self {
        Self {
            offset_us: start_us - crate::time::now_us(),
        }
    }
}

impl Clock for OffsetClock {
    fn now_us(&self) -> i64 {
        crate::time::now_us() + self.offset_us
    }
}

/// A clock that moves only when told (tests, drills).
#[derive(Debug, Default)]
pub struct ManualClock(AtomicI64);

impl ManualClock {
    /// Start at `now_us`.
    #[must_use]
    pub fn new(now_us: i64) -> Self {
        Self(AtomicI64::new(now_us))
    }
    /// Set the time.
    pub fn set(&self, now_us: i64) {
        self.0.store(now_us, Ordering::SeqCst);
    }
    /// Move the time forward.
    pub fn advance(&self, by_us: i64) {
        self.0.fetch_add(by_us, Ordering::SeqCst);
    }
}

impl Clock for ManualClock {
    fn now_us(&self) -> i64 {
        self.0.load(Ordering::SeqCst)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::time::parse_iso_us;

    #[test]
    fn nightly_and_weekly_slots_fall_on_the_calendar() {
        // Calendar facts: 2027-01-04 is a Monday (ISO week 1 of 2027).
        let now = parse_iso_us("2027-01-06T13:45:00Z").unwrap();
        let nightly = Cadence::every(24.0, hhmm_minutes("02:00").unwrap());
        assert_eq!(nightly.latest(now), parse_iso_us("2027-01-06T02:00:00Z").unwrap());
        assert_eq!(nightly.next(now), parse_iso_us("2027-01-07T02:00:00Z").unwrap());
        let weekly = Cadence::weekly(weekday_index("Monday").unwrap(), hhmm_minutes("00:00").unwrap());
        assert_eq!(weekly.latest(now), parse_iso_us("2027-01-04T00:00:00Z").unwrap());
        assert_eq!(weekly.next(now), parse_iso_us("2027-01-11T00:00:00Z").unwrap());
        // A slot is its own latest.
        let slot = parse_iso_us("2027-01-11T00:00:00Z").unwrap();
        assert_eq!(weekly.latest(slot), slot);
        assert_eq!(hhmm_minutes("24:00"), None);
        assert_eq!(hhmm_minutes("2:00"), None);
        assert_eq!(weekday_index("funday"), None);
    }
}
