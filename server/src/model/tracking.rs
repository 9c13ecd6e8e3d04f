//! Tracking records: each element set or state vector as received, its epoch, and the mean
//! elements dragfleet derived from it.

use serde::Serialize;

use flight_dynamics::mean_elements::MeanElements;
use flight_dynamics::mean_track::MeanState;

use super::{Epoch, Invalid};

/// The kind of product a record is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RecordFormat {
    /// A two- or three-line element set.
    Tle,
    /// A CCSDS Orbit Mean-Elements Message (JSON, KVN or XML).
    Omm,
    /// A state of a CCSDS Orbit Ephemeris Message.
    Oem,
    /// A GPS state vector.
    Gps,
}

super::named_enum!(RecordFormat {
    Tle => "tle",
    Omm => "omm",
    Oem => "oem",
    Gps => "gps",
});

/// A tracking record to store.
#[derive(Debug, Clone, PartialEq)]
pub struct NewTrackingRecord {
    /// The satellite it belongs to.
    pub satellite_id: i64,
    /// What it is.
    pub format: RecordFormat,
    /// Where it came from (a label the uploader chose).
    pub source: Option<String>,
    /// The record, verbatim.
    pub raw: String,
    /// SHA-256 of the format and the verbatim record: the duplicate key.
    pub raw_sha256: String,
    /// Its epoch.
    pub epoch: Epoch,
    /// The reference frame of the original data.
    pub frame: String,
    /// dragfleet's mean elements at the epoch (in TEME of the epoch).
    pub mean: MeanElements,
}

/// A stored tracking record.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackingRecord {
    /// Id.
    pub id: i64,
    /// Its contents.
    pub record: NewTrackingRecord,
    /// When it was received.
    pub received_at: Epoch,
    /// Set while an operator holds it out of states, drift and planning.
    pub quarantine: Option<Quarantine>,
}

/// A record held out of use by an operator: kept and shown, never flown from, until released.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Quarantine {
    /// The operator who quarantined it.
    pub by: String,
    /// Why.
    pub reason: String,
    /// When.
    pub at: Epoch,
}

/// Why a record is quarantined: 1 to 500 characters of printable text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct QuarantineReason(String);

impl QuarantineReason {
    /// Validate a reason as given (surrounding spaces dropped).
    pub fn parse(raw: Option<&str>) -> Result<Self, Invalid> {
        let reason = raw.ok_or_else(|| Invalid::new("reason", "is required"))?.trim();
        if reason.is_empty() || reason.chars().count() > 500 {
            return Err(Invalid::new("reason", "must be 1 to 500 characters"));
        }
        super::check_printable("reason", reason)?;
        Ok(Self(reason.to_owned()))
    }

    /// The reason.
    #[must_use]
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl TrackingRecord {
    /// The mean state it measured.
    #[must_use]
    pub fn mean_state(&self) -> MeanState {
        MeanState {
            epoch: self.record.epoch,
            elements: self.record.mean,
        }
    }
}

/// A stored record without its verbatim text: what a satellite's tracking list shows of each.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackingEntry {
    /// Id.
    pub id: i64,
    /// The satellite it belongs to.
    pub satellite_id: i64,
    /// What it is.
    pub format: RecordFormat,
    /// Where it came from.
    pub source: Option<String>,
    /// Its epoch.
    pub epoch: Epoch,
    /// The reference frame of the original data.
    pub frame: String,
    /// dragfleet's mean elements at the epoch.
    pub mean: MeanElements,
    /// When it was received.
    pub received_at: Epoch,
    /// Set while an operator holds it out of states, drift and planning.
    pub quarantine: Option<Quarantine>,
}

impl From<TrackingRecord> for TrackingEntry {
    fn from(r: TrackingRecord) -> Self {
        Self {
            id: r.id,
            satellite_id: r.record.satellite_id,
            format: r.record.format,
            source: r.record.source,
            epoch: r.record.epoch,
            frame: r.record.frame,
            mean: r.record.mean,
            received_at: r.received_at,
            quarantine: r.quarantine,
        }
    }
}

/// Whether an insert created a row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum InsertOutcome {
    /// A new row with this id.
    Inserted(i64),
    /// Already stored as this id.
    Duplicate(i64),
}

/// A tracking record's epoch and mean semi-major axis: what the fleet view reads of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EpochMeanA {
    /// The record's epoch.
    pub epoch: Epoch,
    /// Its mean semi-major axis [m].
    pub mean_a_m: f64,
}

/// A satellite with the two records in use the fleet view needs: its latest, and the oldest one in
/// a window before it (for the decay rate).
#[derive(Debug, Clone, PartialEq)]
pub struct FleetTracking {
    /// Satellite.
    pub satellite_id: i64,
    /// Its name.
    pub name: String,
    /// Its catalog number.
    pub norad_id: Option<i64>,
    /// The record in use with the latest epoch (ties: the latest stored).
    pub latest: Option<EpochMeanA>,
    /// The oldest record in use (ties: the first stored) with epoch within the window the query
    /// names before `latest`.
    pub earlier: Option<EpochMeanA>,
}
