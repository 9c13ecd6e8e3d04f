//! Tracking records: each element set or state vector as received, its epoch, and the mean
//! elements dragfleet derived from it.

use serde::Serialize;

use flight_dynamics::mean_elements::MeanElements;
use flight_dynamics::mean_track::MeanState;

use super::Epoch;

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

/// Whether an insert created a row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum InsertOutcome {
    /// A new row with this id.
    Inserted(i64),
    /// Already stored as this id.
    Duplicate(i64),
}
