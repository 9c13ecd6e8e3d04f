//! When scheduled jobs run: a time of day and a weekday (UTC), and cadences of slots
//! anchor + k · period on the UTC clock face (a nightly 02:00 stays at 02:00 across leap seconds).

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::{Epoch, Invalid};

/// µs per day.
pub const DAY_US: i64 = 86_400_000_000;

/// A time of day, `HH:MM` UTC.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TimeOfDay {
    minutes: u16,
}

impl TimeOfDay {
    /// `HH:MM` with two-digit hours 00–23 and minutes 00–59.
    pub fn parse(text: &str) -> Option<Self> {
        let (h, m) = text.split_once(':')?;
        if h.len() != 2 || m.len() != 2 {
            return None;
        }
        let (h, m) = (h.parse::<u16>().ok()?, m.parse::<u16>().ok()?);
        (h < 24 && m < 60).then_some(Self { minutes: h * 60 + m })
    }

    /// The time `hours:minutes`, if it is one.
    #[must_use]
    pub fn hm(hours: u16, minutes: u16) -> Option<Self> {
        (hours < 24 && minutes < 60).then_some(Self {
            minutes: hours * 60 + minutes,
        })
    }

    /// Minutes after midnight.
    #[must_use]
    pub fn minutes(&self) -> i64 {
        i64::from(self.minutes)
    }
}

impl std::fmt::Display for TimeOfDay {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:02}:{:02}", self.minutes / 60, self.minutes % 60)
    }
}

impl Serialize for TimeOfDay {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for TimeOfDay {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = <std::borrow::Cow<'de, str>>::deserialize(d)?;
        Self::parse(&text)
            .ok_or_else(|| serde::de::Error::custom(format!("{text:?} must be HH:MM (UTC), 00:00 to 23:59")))
    }
}

/// A day of the week, written in lower case; read in any case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weekday {
    /// Monday.
    Monday,
    /// Tuesday.
    Tuesday,
    /// Wednesday.
    Wednesday,
    /// Thursday.
    Thursday,
    /// Friday.
    Friday,
    /// Saturday.
    Saturday,
    /// Sunday.
    Sunday,
}

super::named_enum!(Weekday {
    Monday => "monday",
    Tuesday => "tuesday",
    Wednesday => "wednesday",
    Thursday => "thursday",
    Friday => "friday",
    Saturday => "saturday",
    Sunday => "sunday",
});

impl Weekday {
    /// Days after Monday.
    #[must_use]
    pub fn index(&self) -> i64 {
        Self::ALL.iter().position(|d| d == self).unwrap_or(0) as i64
    }

    /// An English weekday name in any letter case.
    pub fn parse_any_case(field: &str, text: &str) -> Result<Self, Invalid> {
        text.to_ascii_lowercase()
            .parse()
            .map_err(|_| Invalid::new(field, "must be an English weekday name (monday … sunday)"))
    }
}

/// Slots anchor + k · period on the UTC clock face (Unix time, which does not count leap seconds).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Cadence {
    anchor_us: i64,
    period_us: i64,
}

impl Cadence {
    /// Every `every_hours` (at least a minute) from the time of day `at` of 1970-01-01 (nightly:
    /// 24 h).
    #[must_use]
    pub fn every(every_hours: f64, at: TimeOfDay) -> Self {
        Self {
            anchor_us: at.minutes() * 60_000_000,
            period_us: ((every_hours * 3.6e9).round() as i64).max(60_000_000),
        }
    }

    /// Weekly on `weekday` at `at` UTC. 1970-01-05 was a Monday.
    #[must_use]
    pub fn weekly(weekday: Weekday, at: TimeOfDay) -> Self {
        Self {
            anchor_us: (4 + weekday.index()) * DAY_US + at.minutes() * 60_000_000,
            period_us: 7 * DAY_US,
        }
    }

    /// The latest slot at or before `now`.
    #[must_use]
    pub fn latest(&self, now: &Epoch) -> Epoch {
        let n = now.unix_us();
        Epoch::from_unix_us(self.anchor_us + (n - self.anchor_us).div_euclid(self.period_us) * self.period_us)
    }

    /// The first slot after `now`.
    #[must_use]
    pub fn next(&self, now: &Epoch) -> Epoch {
        Epoch::from_unix_us(self.latest(now).unix_us() + self.period_us)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(s: &str) -> Epoch {
        Epoch::parse(s).unwrap()
    }

    #[test]
    fn nightly_and_weekly_slots_fall_on_the_calendar() {
        // Calendar facts: 2027-01-04 is a Monday (ISO week 1 of 2027).
        let now = at("2027-01-06T13:45:00Z");
        let nightly = Cadence::every(24.0, TimeOfDay::parse("02:00").unwrap());
        assert_eq!(nightly.latest(&now), at("2027-01-06T02:00:00Z"));
        assert_eq!(nightly.next(&now), at("2027-01-07T02:00:00Z"));
        let weekly = Cadence::weekly(Weekday::Monday, TimeOfDay::parse("00:00").unwrap());
        assert_eq!(weekly.latest(&now), at("2027-01-04T00:00:00Z"));
        assert_eq!(weekly.next(&now), at("2027-01-11T00:00:00Z"));
        // A slot is its own latest.
        let slot = at("2027-01-11T00:00:00Z");
        assert_eq!(weekly.latest(&slot), slot);
        assert_eq!(TimeOfDay::parse("24:00"), None);
        assert_eq!(TimeOfDay::parse("2:00"), None);
        assert_eq!(TimeOfDay::parse("23:59").unwrap().to_string(), "23:59");
        assert!(Weekday::parse_any_case("d", "funday").is_err());
        assert_eq!(Weekday::parse_any_case("d", "Sunday").unwrap().index(), 6);
    }
}
