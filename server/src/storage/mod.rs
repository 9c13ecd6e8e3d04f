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
    /// The change is not allowed in the row's current state.
    #[error("{0}")]
    Rejected(String),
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
    /// The drift flag (JSON), set by the drift watch and cleared by the next plan.
    pub drift: Option<String>,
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

/// A weekly command plan and its lifecycle: draft → approved → exported → superseded.
#[derive(Debug, Clone, PartialEq)]
pub struct StoredCommandPlan {
    /// Id.
    pub id: i64,
    /// Formation.
    pub formation_id: i64,
    /// The plan it quantizes.
    pub plan_id: i64,
    /// Lifecycle state.
    pub state: String,
    /// Start of the window [µs].
    pub start_us: i64,
    /// End of the window [µs].
    pub end_us: i64,
    /// Commands per satellite (JSON).
    pub document: String,
    /// Creation time [µs].
    pub created_at_us: i64,
    /// Who created it.
    pub created_by: String,
    /// Who approved it.
    pub approved_by: Option<String>,
    /// When [µs].
    pub approved_at_us: Option<i64>,
    /// Who first exported it.
    pub exported_by: Option<String>,
    /// When [µs].
    pub exported_at_us: Option<i64>,
    /// The approved plan that replaced it.
    pub superseded_by: Option<i64>,
    /// When [µs].
    pub superseded_at_us: Option<i64>,
}

/// A scheduled or queued job.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    /// Id.
    pub id: i64,
    /// Formation.
    pub formation_id: i64,
    /// `replan` or `command_plan`.
    pub kind: String,
    /// The instant the job stands for [µs]; (formation, kind, slot) is unique.
    pub slot_us: i64,
    /// `schedule`, `drift` or `manual`.
    pub reason: String,
    /// `queued`, `running`, `succeeded` or `failed`.
    pub state: String,
    /// Attempts started.
    pub attempts: i64,
    /// Attempts allowed.
    pub max_attempts: i64,
    /// Not before [µs].
    pub run_after_us: i64,
    /// The worker holding the lease.
    pub lease_owner: Option<String>,
    /// The lease's expiry [µs].
    pub lease_expires_us: Option<i64>,
    /// The last error.
    pub error: Option<String>,
    /// The plan it made.
    pub plan_id: Option<i64>,
    /// The command plan it made.
    pub command_plan_id: Option<i64>,
    /// Creation [µs].
    pub created_at_us: i64,
    /// Start of the last attempt [µs].
    pub started_at_us: Option<i64>,
    /// End [µs].
    pub finished_at_us: Option<i64>,
}

/// A job to enqueue.
#[derive(Debug, Clone, PartialEq)]
pub struct NewJob {
    /// Formation.
    pub formation_id: i64,
    /// Kind.
    pub kind: String,
    /// Slot [µs].
    pub slot_us: i64,
    /// Why.
    pub reason: String,
    /// Attempts allowed.
    pub max_attempts: i64,
}

/// How an attempt ended.
#[derive(Debug, Clone, PartialEq)]
pub enum JobOutcome {
    /// Failed; run again after this instant [µs].
    Retry {
        /// Why.
        error: String,
        /// Not before [µs].
        run_after_us: i64,
    },
    /// Failed for good.
    Failed {
        /// Why.
        error: String,
    },
}

/// A running job's lease: writes made on its behalf commit only while it is still held.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct JobFence {
    /// Job.
    pub job_id: i64,
    /// Lease owner.
    pub owner: String,
}

/// An audit entry to append.
#[derive(Debug, Clone, PartialEq)]
pub struct NewAudit {
    /// Who.
    pub actor: String,
    /// What (`command_plan.approve`, …).
    pub action: String,
    /// Kind of subject (`command_plan`, `plan`, `formation`).
    pub subject_kind: String,
    /// Subject id.
    pub subject_id: i64,
    /// Details (JSON).
    pub detail: String,
}

/// A stored audit entry.
#[derive(Debug, Clone, PartialEq)]
pub struct AuditEntry {
    /// Id.
    pub id: i64,
    /// When [µs].
    pub at_us: i64,
    /// Contents.
    pub entry: NewAudit,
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

    /// Store a plan (plans are never updated), clear the formation's drift flag and audit it, in
    /// one transaction. With a fence, only while the job's lease is held (then the job is marked
    /// succeeded in the same transaction); `None` when the lease was lost.
    async fn create_plan(
        &self,
        plan: &StoredPlan,
        actor: &str,
        fence: Option<&JobFence>,
    ) -> Result<Option<StoredPlan>, StoreError>;
    /// The newest `limit` plans of a formation, newest first.
    async fn list_plans(&self, formation_id: i64, limit: i64) -> Result<Vec<StoredPlan>, StoreError>;
    /// One plan.
    async fn get_plan(&self, id: i64) -> Result<Option<StoredPlan>, StoreError>;

    /// Store a draft command plan and audit it; with a fence as `create_plan`.
    async fn create_command_plan(
        &self,
        cp: &StoredCommandPlan,
        fence: Option<&JobFence>,
    ) -> Result<Option<StoredCommandPlan>, StoreError>;
    /// Command plans of a formation, newest first.
    async fn list_command_plans(&self, formation_id: i64) -> Result<Vec<StoredCommandPlan>, StoreError>;
    /// One command plan.
    async fn get_command_plan(&self, id: i64) -> Result<Option<StoredCommandPlan>, StoreError>;
    /// The latest command plan of every formation that was exported (what is on board).
    async fn latest_exported_command_plans(&self) -> Result<Vec<StoredCommandPlan>, StoreError>;
    /// Approve a draft (by someone other than its creator); the formation's approved and
    /// exported plans become superseded by it. Audited, one transaction.
    async fn approve_command_plan(
        &self,
        id: i64,
        actor: &str,
        now_us: i64,
    ) -> Result<StoredCommandPlan, StoreError>;
    /// Mark an approved (or already exported) plan exported, audited with the format.
    async fn export_command_plan(
        &self,
        id: i64,
        actor: &str,
        format: &str,
        now_us: i64,
    ) -> Result<StoredCommandPlan, StoreError>;

    /// Enqueue a job unless its (formation, kind, slot) exists; the new job, or `None`.
    async fn enqueue_job(&self, job: &NewJob, now_us: i64) -> Result<Option<Job>, StoreError>;
    /// Is a job of this kind queued or running for the formation?
    async fn has_pending_job(&self, formation_id: i64, kind: &str) -> Result<bool, StoreError>;
    /// Take the next runnable job (queued and due, or running with an expired lease and attempts
    /// left) under a lease, skipping jobs other workers hold.
    async fn claim_job(&self, owner: &str, now_us: i64, lease_us: i64) -> Result<Option<Job>, StoreError>;
    /// Fail running jobs whose lease expired with no attempts left; how many.
    async fn expire_jobs(&self, now_us: i64) -> Result<u64, StoreError>;
    /// Extend a held lease; false when it is no longer held.
    async fn renew_lease(&self, fence: &JobFence, until_us: i64) -> Result<bool, StoreError>;
    /// End a failed attempt; false when the lease is no longer held.
    async fn fail_job(&self, fence: &JobFence, outcome: &JobOutcome, now_us: i64)
    -> Result<bool, StoreError>;
    /// Jobs, newest first, optionally of one formation.
    async fn list_jobs(&self, formation_id: Option<i64>, limit: i64) -> Result<Vec<Job>, StoreError>;

    /// Set (or clear) a formation's drift flag, audited.
    async fn set_drift(
        &self,
        formation_id: i64,
        drift: Option<&str>,
        audit: &NewAudit,
        now_us: i64,
    ) -> Result<(), StoreError>;
    /// Append an audit entry.
    async fn append_audit(&self, audit: &NewAudit, now_us: i64) -> Result<(), StoreError>;
    /// Audit entries, newest first, optionally of one subject.
    async fn list_audit(
        &self,
        subject_kind: Option<&str>,
        subject_id: Option<i64>,
        limit: i64,
    ) -> Result<Vec<AuditEntry>, StoreError>;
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
