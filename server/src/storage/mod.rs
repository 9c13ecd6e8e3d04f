//! Storage: one trait, one implementation per backend (SQLite embedded by default, PostgreSQL),
//! runtime queries so the build needs no database. Times are stored as integer microseconds since
//! the Unix epoch (UTC) on both backends.

mod sql;

use async_trait::async_trait;
use serde::{Deserialize, Serialize};
use thiserror::Error;

pub use sql::{PostgresStore, SqliteStore};

/// Storage failures. `Conflict` and `NotFound` are the client's; `Backend` is ours.
#[derive(Debug, Error)]
pub enum StoreError {
    /// A unique field is already taken.
    #[error("{0}")]
    Conflict(String),
    /// The referenced row does not exist.
    #[error("{0}")]
    NotFound(String),
    /// The database failed.
    #[error("database: {0}")]
    Backend(#[from] sqlx::Error),
    /// Migrations failed.
    #[error("migrations: {0}")]
    Migrate(#[from] sqlx::migrate::MigrateError),
    /// A stored document could not be decoded.
    #[error("stored data: {0}")]
    Corrupt(String),
}

/// A satellite's fields as written by clients.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SatelliteFields {
    /// Unique name.
    pub name: String,
    /// NORAD catalog number.
    pub norad_id: Option<i64>,
    /// COSPAR international designator.
    pub cospar_id: Option<String>,
    /// Mass [kg].
    pub mass_kg: f64,
    /// Drag coefficient.
    pub drag_coefficient: f64,
    /// High-drag area [m²].
    pub area_high_m2: f64,
    /// Low-drag area [m²].
    pub area_low_m2: f64,
}

/// A stored satellite.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Satellite {
    /// Id.
    pub id: i64,
    /// Fields.
    #[serde(flatten)]
    pub fields: SatelliteFields,
    /// Creation time [µs since the Unix epoch].
    #[serde(skip)]
    pub created_at_us: i64,
    /// Last update [µs].
    #[serde(skip)]
    pub updated_at_us: i64,
}

/// Mean elements as stored.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StoredMeanElements {
    /// Mean a [m].
    pub a_m: f64,
    /// Mean e.
    pub e: f64,
    /// Mean i [rad].
    pub i_rad: f64,
    /// Mean Ω [rad].
    pub raan_rad: f64,
    /// Mean argument of latitude [rad].
    pub theta_rad: f64,
}

/// A tracking record to insert.
#[derive(Debug, Clone, PartialEq)]
pub struct NewTrackingRecord {
    /// Satellite.
    pub satellite_id: i64,
    /// Format name (tle, omm-json, …).
    pub format: String,
    /// Optional source label.
    pub source: Option<String>,
    /// The record, verbatim.
    pub raw: String,
    /// SHA-256 of the verbatim record (the duplicate key).
    pub raw_sha256: String,
    /// Epoch [µs].
    pub epoch_us: i64,
    /// Reference frame of the original data.
    pub frame: String,
    /// Mean elements at the epoch.
    pub mean: StoredMeanElements,
}

/// A stored tracking record.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackingRecord {
    /// Id.
    pub id: i64,
    /// Contents.
    pub record: NewTrackingRecord,
    /// Reception time [µs].
    pub received_at_us: i64,
}

/// Whether an insert created a row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InsertOutcome {
    /// New row with this id.
    Inserted(i64),
    /// Already stored as this id.
    Duplicate(i64),
}

/// A stored formation (its specification is a JSON document validated by the API layer).
#[derive(Debug, Clone, PartialEq)]
pub struct Formation {
    /// Id.
    pub id: i64,
    /// Unique name.
    pub name: String,
    /// Chief satellite.
    pub chief_id: i64,
    /// Specification (JSON).
    pub spec: String,
    /// Creation time [µs].
    pub created_at_us: i64,
    /// Last update [µs].
    pub updated_at_us: i64,
}

/// A stored plan: immutable input snapshot and result documents (JSON).
#[derive(Debug, Clone, PartialEq)]
pub struct StoredPlan {
    /// Id.
    pub id: i64,
    /// Formation.
    pub formation_id: i64,
    /// Creation time [µs].
    pub created_at_us: i64,
    /// Epoch of the input state [µs].
    pub epoch_us: i64,
    /// Solver status.
    pub status: String,
    /// Input snapshot (JSON).
    pub input: String,
    /// Result (JSON).
    pub result: String,
}

/// The storage interface the service uses; every write is one transaction.
#[async_trait]
pub trait Storage: Send + Sync + std::fmt::Debug {
    /// Backend name ("sqlite" or "postgres").
    fn backend(&self) -> &'static str;
    /// Is the database reachable?
    async fn ping(&self) -> Result<(), StoreError>;
    /// Apply pending migrations.
    async fn migrate(&self) -> Result<(), StoreError>;

    /// Create a satellite.
    async fn create_satellite(&self, s: &SatelliteFields, now_us: i64) -> Result<Satellite, StoreError>;
    /// All satellites, by id.
    async fn list_satellites(&self) -> Result<Vec<Satellite>, StoreError>;
    /// One satellite.
    async fn get_satellite(&self, id: i64) -> Result<Option<Satellite>, StoreError>;
    /// Replace a satellite's fields.
    async fn update_satellite(
        &self,
        id: i64,
        s: &SatelliteFields,
        now_us: i64,
    ) -> Result<Satellite, StoreError>;
    /// Look up by catalog number.
    async fn satellite_by_norad(&self, norad_id: i64) -> Result<Option<Satellite>, StoreError>;
    /// Look up by name.
    async fn satellite_by_name(&self, name: &str) -> Result<Option<Satellite>, StoreError>;

    /// Insert tracking records in one transaction; duplicates (same verbatim record) are reported,
    /// not inserted.
    async fn insert_tracking(
        &self,
        records: &[NewTrackingRecord],
        now_us: i64,
    ) -> Result<Vec<InsertOutcome>, StoreError>;
    /// Records of a satellite with from_us ≤ epoch ≤ to_us, by epoch.
    async fn tracking_between(
        &self,
        satellite_id: i64,
        from_us: i64,
        to_us: i64,
    ) -> Result<Vec<TrackingRecord>, StoreError>;
    /// The record with the latest epoch.
    async fn latest_tracking(&self, satellite_id: i64) -> Result<Option<TrackingRecord>, StoreError>;

    /// Create a formation.
    async fn create_formation(
        &self,
        name: &str,
        chief_id: i64,
        spec: &str,
        now_us: i64,
    ) -> Result<Formation, StoreError>;
    /// All formations.
    async fn list_formations(&self) -> Result<Vec<Formation>, StoreError>;
    /// One formation.
    async fn get_formation(&self, id: i64) -> Result<Option<Formation>, StoreError>;
    /// Replace a formation.
    async fn update_formation(
        &self,
        id: i64,
        name: &str,
        chief_id: i64,
        spec: &str,
        now_us: i64,
    ) -> Result<Formation, StoreError>;

    /// Store a plan (plans are never updated).
    async fn create_plan(&self, plan: &StoredPlan) -> Result<StoredPlan, StoreError>;
    /// Plans of a formation, newest first.
    async fn list_plans(&self, formation_id: i64) -> Result<Vec<StoredPlan>, StoreError>;
    /// One plan.
    async fn get_plan(&self, id: i64) -> Result<Option<StoredPlan>, StoreError>;
}

/// Open the store a URL names: `postgres://…` or `postgresql://…` selects PostgreSQL, anything
/// else (`sqlite://path`, a plain path) SQLite, created if missing.
pub async fn open(url: &str) -> Result<std::sync::Arc<dyn Storage>, StoreError> {
    if url.starts_with("postgres://") || url.starts_with("postgresql://") {
        Ok(std::sync::Arc::new(PostgresStore::connect(url).await?))
    } else {
        Ok(std::sync::Arc::new(SqliteStore::connect(url).await?))
    }
}
