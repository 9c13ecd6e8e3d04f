//! Acknowledgements of alarms. The alarms themselves are not stored: `ops::alarms` computes them
//! from the stored state at each read. What is stored is who acknowledged which occurrence of an
//! alarm: its key and the instant its condition started.

use serde::Serialize;

use super::Epoch;

/// An acknowledgement to store.
#[derive(Debug, Clone, PartialEq)]
pub struct NewAlarmAck {
    /// The alarm's key (`tracking_stale:satellite:12`).
    pub key: String,
    /// When the acknowledged occurrence's condition started: with the key, the occurrence.
    pub since: Epoch,
    /// Who acknowledged it (the name recorded for the actor).
    pub by: String,
    /// Why, or what is being done about it.
    pub comment: Option<String>,
}

/// A stored acknowledgement.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AlarmAck {
    /// The alarm's key.
    #[serde(skip)]
    pub key: String,
    /// The occurrence's start.
    #[serde(skip)]
    pub since: Epoch,
    /// Who.
    pub by: String,
    /// When.
    pub at: Epoch,
    /// Their comment.
    pub comment: Option<String>,
}

/// When a formation's raised drift flag was first raised against its newest plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriftRaised {
    /// Formation.
    pub formation_id: i64,
    /// The earliest drift entry of the audit log since the newest plan was stored.
    pub since: Epoch,
}
