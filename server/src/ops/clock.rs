//! The service clock: what time it is for every operation, the scheduler and the drift watch.
//! Tests drive a manual one (nothing waits for wall-clock time); drills start an offset one in the
//! past or the future.

use std::sync::atomic::{AtomicI64, Ordering};

use crate::model::Epoch;

/// What time it is.
pub trait Clock: Send + Sync + std::fmt::Debug {
    /// Now.
    fn now(&self) -> Epoch;
}

/// The system clock, to the microsecond.
#[derive(Debug, Default, Clone, Copy)]
pub struct SystemClock;

fn system_now_us() -> i64 {
    let d = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_default();
    d.as_micros() as i64
}

impl Clock for SystemClock {
    fn now(&self) -> Epoch {
        Epoch::from_unix_us(system_now_us())
    }
}

/// The system clock shifted to start at a chosen instant (drills, end-to-end tests).
#[derive(Debug, Clone, Copy)]
pub struct OffsetClock {
    offset_us: i64,
}

impl OffsetClock {
    /// A clock that reads `start` now and runs at the system clock's rate.
    #[must_use]
    pub fn starting_at(start: &Epoch) -> Self {
        Self {
            offset_us: start.unix_us() - system_now_us(),
        }
    }
}

impl Clock for OffsetClock {
    fn now(&self) -> Epoch {
        Epoch::from_unix_us(system_now_us() + self.offset_us)
    }
}

/// A clock that moves only when told (tests, drills).
#[derive(Debug, Default)]
pub struct ManualClock(AtomicI64);

impl ManualClock {
    /// Start at `now`.
    #[must_use]
    pub fn new(now: &Epoch) -> Self {
        Self(AtomicI64::new(now.unix_us()))
    }
    /// Set the time.
    pub fn set(&self, now: &Epoch) {
        self.0.store(now.unix_us(), Ordering::SeqCst);
    }
    /// Move the time forward by `seconds`.
    pub fn advance_s(&self, seconds: f64) {
        self.0.fetch_add((seconds * 1e6).round() as i64, Ordering::SeqCst);
    }
}

impl Clock for ManualClock {
    fn now(&self) -> Epoch {
        Epoch::from_unix_us(self.0.load(Ordering::SeqCst))
    }
}
