//! The operations: everything dragfleet does, each in one place, as plain async functions over a
//! [`Context`] (the storage, the service clock, the planner slot and the counters). The HTTP API,
//! the scheduler and the CLI all call these; none of them holds an operation of its own.
//!
//! An operation returns a domain value (from `model`, or a view type defined next to it) or an
//! [`OpsError`], which `api` turns into an RFC 9457 problem in one place, the scheduler into a job
//! error, and the CLI into a message. CPU-heavy work (LP solves, ingest parsing, a week of mean
//! orbits) runs off the async runtime with `spawn_blocking`. Every "now" is [`Context::now`].
//!
//! A new operation goes in the module of the resource it acts on (or a new one), takes
//! `&Context`, and is tested directly against both backends in `server/tests/ops_*.rs`.

pub mod accounts;
pub mod alarms;
pub mod audit;
pub mod clock;
pub mod command_plans;
pub mod drag;
pub mod drift;
pub mod error;
pub mod feasibility;
pub mod formations;
pub mod gauges;
pub mod jobs;
pub mod plans;
pub mod satellites;
pub mod snapshot;
pub mod states_cache;
pub mod tracking;
pub mod views;

use std::sync::Arc;

pub use clock::{Clock, ManualClock, OffsetClock, SystemClock};
pub use error::OpsError;

use crate::metrics::Metrics;
use crate::model::Epoch;
use crate::model::formation::Formation;
use crate::model::satellite::Satellite;
use crate::storage::Storage;

/// What operations run against.
#[derive(Debug, Clone)]
pub struct Context {
    /// The database.
    pub store: Arc<dyn Storage>,
    /// The service clock: the one source of "now".
    pub clock: Arc<dyn Clock>,
    /// Planner slots: LP solves are CPU-bound, so at most this many run at once.
    pub planner: Arc<tokio::sync::Semaphore>,
    /// Counters behind `/metrics`.
    pub metrics: Arc<Metrics>,
    /// What the operations refuse past.
    pub limits: Limits,
    /// A demo service (`dragfleet demo`): its simulated sky's demo operator may approve command
    /// plans, each approval marked so in the audit log.
    pub demo: bool,
    /// Rendered states lists, until their satellite's tracking moves.
    pub states: Arc<states_cache::StatesCache>,
}

/// Limits of the data operations accept.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Tracking older than this (on the service clock) is refused by plans and command plans
    /// unless the request accepts it [s].
    pub max_tracking_age_s: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_tracking_age_s: 72.0 * 3600.0,
        }
    }
}

impl Context {
    /// Operations over a store, on the system clock, one planner slot.
    #[must_use]
    pub fn new(store: Arc<dyn Storage>) -> Self {
        Self {
            store,
            clock: Arc::new(SystemClock),
            planner: Arc::new(tokio::sync::Semaphore::new(1)),
            metrics: Arc::new(Metrics::default()),
            limits: Limits::default(),
            demo: false,
            states: Arc::new(states_cache::StatesCache::default()),
        }
    }

    /// The same, in demo mode.
    #[must_use]
    pub fn in_demo_mode(mut self) -> Self {
        self.demo = true;
        self
    }

    /// The same, with these limits.
    #[must_use]
    pub fn with_limits(mut self, limits: Limits) -> Self {
        self.limits = limits;
        self
    }

    /// The same, reading another clock.
    #[must_use]
    pub fn with_clock(mut self, clock: Arc<dyn Clock>) -> Self {
        self.clock = clock;
        self
    }

    /// Now, on the service clock.
    #[must_use]
    pub fn now(&self) -> Epoch {
        self.clock.now()
    }

    /// A stored formation, or `NotFound`.
    pub async fn formation(&self, id: i64) -> Result<Formation, OpsError> {
        self.store
            .get_formation(id)
            .await?
            .ok_or_else(|| OpsError::NotFound(format!("formation {id} does not exist")))
    }

    /// A satellite, or `NotFound`.
    pub async fn satellite(&self, id: i64) -> Result<Satellite, OpsError> {
        self.store
            .get_satellite(id)
            .await?
            .ok_or_else(|| OpsError::NotFound(format!("satellite {id} does not exist")))
    }
}

/// An age in words: "8 d 17 h", "5 h 20 min", "40 s".
#[must_use]
pub fn age_text(seconds: f64) -> String {
    let s = seconds.abs().round() as i64;
    let sign = if seconds < 0.0 { "-" } else { "" };
    if s >= 86_400 {
        format!("{sign}{} d {} h", s / 86_400, s % 86_400 / 3600)
    } else if s >= 3600 {
        format!("{sign}{} h {} min", s / 3600, s % 3600 / 60)
    } else if s >= 60 {
        format!("{sign}{} min", s / 60)
    } else {
        format!("{sign}{s} s")
    }
}

/// A page size: `default` when not given, otherwise 1..=`max` or an error naming `limit`.
pub fn page_limit(limit: Option<i64>, default: i64, max: i64) -> Result<i64, OpsError> {
    match limit {
        None => Ok(default),
        Some(v) if (1..=max).contains(&v) => Ok(v),
        Some(_) => Err(OpsError::invalid("limit", format!("must be in 1..{max}"))),
    }
}

/// Set when the operation that holds it is dropped (its HTTP client went away, or its request's
/// deadline passed and the handler was cut off): CPU work it started in `spawn_blocking`, which
/// nothing can abort, reads [`Self::flag`] between records and stops.
#[derive(Debug, Default)]
pub struct Abandoned(Arc<std::sync::atomic::AtomicBool>);

impl Abandoned {
    /// The flag a blocking worker reads.
    #[must_use]
    pub fn flag(&self) -> Arc<std::sync::atomic::AtomicBool> {
        self.0.clone()
    }
}

impl Drop for Abandoned {
    fn drop(&mut self) {
        self.0.store(true, std::sync::atomic::Ordering::Relaxed);
    }
}
