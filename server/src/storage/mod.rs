//! Storage: one trait, one implementation per backend (SQLite, the embedded default, and
//! PostgreSQL) over the same runtime SQL, so the build needs no database. Rows are read with
//! `sqlx::FromRow` into `rows` and turned into the domain types of `model`; instants are stored as
//! integer microseconds of Unix time (UTC) on both backends, documents as JSON text.
//!
//! A new table gets a migration per backend in `migrations/`, its row type in `rows.rs`, and its
//! methods on [`Storage`] (written once in `sql.rs` for both backends); the generic storage test
//! suite (`server/tests/storage.rs`) runs on both.

mod accounts;
mod rows;
mod sql;

use async_trait::async_trait;
use thiserror::Error;

use crate::model::Epoch;
use crate::model::alarm::{AlarmAck, DriftRaised, NewAlarmAck};
use crate::model::audit::{AuditEntry, NewAudit, SubjectKind};
use crate::model::command_plan::{CommandPlan, ExportFormat, NewCommandPlan};
use crate::model::drag::{DragEstimateRecord, NewDragEstimate};
use crate::model::drift::DriftFlag;
use crate::model::formation::{Formation, FormationSpec, MemberTarget};
use crate::model::job::{Job, JobFence, JobKind, JobOutcome, JobTally, NewJob};
use crate::model::plan::{LatestSolve, NewPlan, Plan, PlanSummary};
use crate::model::satellite::{Satellite, SatelliteFields};
use crate::model::tracking::{
    FleetTracking, InsertOutcome, NewTrackingRecord, TrackingEntry, TrackingRecord,
};

pub use accounts::AccountStore;
pub use sql::{PostgresStore, SqliteStore};

/// Storage failures. `Conflict`, `NotFound` and `Rejected` are the client's; the rest are ours.
#[derive(Debug, Error)]
pub enum StoreError {
    /// A unique field is already taken.
    #[error("{0}")]
    Conflict(String),
    /// The referenced row does not exist.
    #[error("{0}")]
    NotFound(String),
    /// The change is not allowed in the row's current state.
    #[error("{0}")]
    Rejected(String),
    /// The database failed.
    #[error("database: {0}")]
    Backend(#[from] sqlx::Error),
    /// Migrations failed.
    #[error("migrations: {0}")]
    Migrate(#[from] sqlx::migrate::MigrateError),
    /// A stored row or document could not be decoded (or a document encoded).
    #[error("stored data: {0}")]
    Corrupt(String),
}

/// The storage interface the service uses; every write is one transaction.
#[async_trait]
pub trait Storage: AccountStore + Send + Sync + std::fmt::Debug {
    /// Backend name ("sqlite" or "postgres").
    fn backend(&self) -> &'static str;
    /// Is the database reachable?
    async fn ping(&self) -> Result<(), StoreError>;
    /// Apply pending migrations.
    async fn migrate(&self) -> Result<(), StoreError>;

    /// Create a satellite, audited as `actor`'s.
    async fn create_satellite(
        &self,
        s: &SatelliteFields,
        at: Epoch,
        actor: &str,
    ) -> Result<Satellite, StoreError>;
    /// All satellites, by id.
    async fn list_satellites(&self) -> Result<Vec<Satellite>, StoreError>;
    /// One satellite.
    async fn get_satellite(&self, id: i64) -> Result<Option<Satellite>, StoreError>;
    /// The satellites of `ids` that exist, in one query, in no particular order.
    async fn satellites_by_ids(&self, ids: &[i64]) -> Result<Vec<Satellite>, StoreError>;
    /// Replace a satellite's fields, audited as `actor`'s with the fields before and after (the
    /// same fields again change nothing and are not audited).
    async fn update_satellite(
        &self,
        id: i64,
        s: &SatelliteFields,
        at: Epoch,
        actor: &str,
    ) -> Result<Satellite, StoreError>;
    /// Look up by catalog number.
    async fn satellite_by_norad(&self, norad_id: i64) -> Result<Option<Satellite>, StoreError>;
    /// Look up by name.
    async fn satellite_by_name(&self, name: &str) -> Result<Option<Satellite>, StoreError>;

    /// Insert tracking records in one transaction; duplicates (same verbatim record) are reported,
    /// not inserted. Audited per satellite as `actor`'s.
    async fn insert_tracking(
        &self,
        records: &[NewTrackingRecord],
        at: Epoch,
        actor: &str,
    ) -> Result<Vec<InsertOutcome>, StoreError>;
    /// Records of a satellite in use (not quarantined) with from ≤ epoch ≤ to (either end open), by
    /// epoch.
    async fn tracking_between(
        &self,
        satellite_id: i64,
        from: Option<Epoch>,
        to: Option<Epoch>,
    ) -> Result<Vec<TrackingRecord>, StoreError>;
    /// The record in use (not quarantined) with the latest epoch.
    async fn latest_tracking(&self, satellite_id: i64) -> Result<Option<TrackingRecord>, StoreError>;
    /// [`latest_tracking`](Self::latest_tracking) of each of `satellite_ids`, in one query: the
    /// records found, in no particular order (a satellite without tracking has none).
    async fn latest_tracking_of(&self, satellite_ids: &[i64]) -> Result<Vec<TrackingRecord>, StoreError>;
    /// Every record of a satellite with from ≤ epoch ≤ to, quarantined ones included (each says
    /// so), by epoch, without the verbatim records: what the satellite's tracking list shows.
    async fn tracking_entries(
        &self,
        satellite_id: i64,
        from: Option<Epoch>,
        to: Option<Epoch>,
    ) -> Result<Vec<TrackingEntry>, StoreError>;
    /// The satellite's tracking revision (`None` without the satellite): it moves in the same
    /// transaction as every change to the satellite's records, so what was rendered of the records
    /// read after revision r stays true until it moves.
    async fn tracking_revision(&self, satellite_id: i64) -> Result<Option<i64>, StoreError>;
    /// One record, quarantined or not.
    async fn get_tracking(&self, id: i64) -> Result<Option<TrackingRecord>, StoreError>;
    /// Hold a record in use out of states, drift and planning, audited (on its satellite) as
    /// `actor`'s with the reason, in one transaction. `NotFound` without the record, `Rejected`
    /// when it is quarantined already.
    async fn quarantine_tracking(
        &self,
        id: i64,
        reason: &str,
        actor: &str,
        at: Epoch,
    ) -> Result<TrackingRecord, StoreError>;
    /// Put a quarantined record back in use, audited as `actor`'s. `NotFound` without the record,
    /// `Rejected` when it is not quarantined.
    async fn release_tracking(&self, id: i64, actor: &str, at: Epoch) -> Result<TrackingRecord, StoreError>;

    /// Create a formation, audited as `actor`'s.
    async fn create_formation(
        &self,
        spec: &FormationSpec<MemberTarget>,
        at: Epoch,
        actor: &str,
    ) -> Result<Formation, StoreError>;
    /// All formations, by id (a row that no longer decodes is left out and logged).
    async fn list_formations(&self) -> Result<Vec<Formation>, StoreError>;
    /// One formation.
    async fn get_formation(&self, id: i64) -> Result<Option<Formation>, StoreError>;
    /// Replace a formation's fields, audited as `actor`'s with the fields before and after (the
    /// same fields again change nothing and are not audited).
    async fn update_formation(
        &self,
        id: i64,
        spec: &FormationSpec<MemberTarget>,
        at: Epoch,
        actor: &str,
    ) -> Result<Formation, StoreError>;

    /// Store a plan (plans are never updated), clear the formation's drift flag and audit it, in
    /// one transaction. With a fence, only while the job's lease is held (then the job is marked
    /// succeeded in the same transaction); `None` when the lease was lost.
    async fn create_plan(
        &self,
        plan: &NewPlan,
        actor: &str,
        fence: Option<&JobFence>,
    ) -> Result<Option<Plan>, StoreError>;
    /// The newest `limit` plans of a formation, newest first.
    async fn list_plans(&self, formation_id: i64, limit: i64) -> Result<Vec<Plan>, StoreError>;
    /// One plan.
    async fn get_plan(&self, id: i64) -> Result<Option<Plan>, StoreError>;

    /// Store a draft command plan and audit it; with a fence as `create_plan`.
    async fn create_command_plan(
        &self,
        cp: &NewCommandPlan,
        fence: Option<&JobFence>,
    ) -> Result<Option<CommandPlan>, StoreError>;
    /// Command plans of a formation, newest first.
    async fn list_command_plans(&self, formation_id: i64, limit: i64)
    -> Result<Vec<CommandPlan>, StoreError>;
    /// One command plan. Command plans are read judged against their formation: a draft or
    /// approved one that no longer fits it is `outdated`, and the one on board says why it no
    /// longer fits (`CommandPlan::judge`).
    async fn get_command_plan(&self, id: i64) -> Result<Option<CommandPlan>, StoreError>;
    /// The command plan on board of every formation; a row that no longer decodes is left out
    /// and logged.
    async fn on_board_command_plans(&self) -> Result<Vec<CommandPlan>, StoreError>;
    /// The approved command plans (waiting for uplink) of every formation; a row that no longer
    /// decodes is left out and logged.
    async fn approved_command_plans(&self) -> Result<Vec<CommandPlan>, StoreError>;
    /// The formation's command plans that were ever on board (exported) and whose windows overlap
    /// [from, to]: what its satellites flew.
    async fn flown_command_plans(
        &self,
        formation_id: i64,
        from: Epoch,
        to: Epoch,
    ) -> Result<Vec<CommandPlan>, StoreError>;
    /// Approve a draft (by someone other than its creator). What is on board does not change; an
    /// earlier approved plan of the formation, not yet exported, is replaced by it. Audited, one
    /// transaction.
    async fn approve_command_plan(
        &self,
        id: i64,
        actor: &str,
        at: Epoch,
        demo: bool,
    ) -> Result<CommandPlan, StoreError>;
    /// Export (uplink) an approved plan: it is on board, and the plan on board before it is
    /// replaced. Exporting the plan on board again only records the export. Audited with the
    /// format.
    async fn export_command_plan(
        &self,
        id: i64,
        actor: &str,
        format: ExportFormat,
        at: Epoch,
    ) -> Result<CommandPlan, StoreError>;

    /// Enqueue a job unless its (formation, kind, slot) exists; the new job, or `None`.
    async fn enqueue_job(&self, job: &NewJob, at: Epoch) -> Result<Option<Job>, StoreError>;
    /// Is a job of this kind queued or running for the formation?
    async fn has_pending_job(&self, formation_id: i64, kind: JobKind) -> Result<bool, StoreError>;
    /// Take the next runnable job (queued and due, or running with an expired lease and attempts
    /// left) under a lease until `lease_until`, skipping jobs other workers hold.
    async fn claim_job(&self, owner: &str, now: Epoch, lease_until: Epoch)
    -> Result<Option<Job>, StoreError>;
    /// Fail running jobs whose lease expired with no attempts left; how many.
    async fn expire_jobs(&self, now: Epoch) -> Result<u64, StoreError>;
    /// Extend a held lease; false when it is no longer held.
    async fn renew_lease(&self, fence: &JobFence, until: Epoch) -> Result<bool, StoreError>;
    /// End a failed attempt; false when the lease is no longer held.
    async fn fail_job(&self, fence: &JobFence, outcome: &JobOutcome, at: Epoch) -> Result<bool, StoreError>;
    /// Jobs, newest first, optionally of one formation.
    async fn list_jobs(&self, formation_id: Option<i64>, limit: i64) -> Result<Vec<Job>, StoreError>;

    /// Every (formation, kind, state) of the jobs with its count, queued jobs whose `run_after`
    /// is before `overdue_before` counted as overdue, in one query (combinations without a job
    /// are absent).
    async fn job_tallies(&self, overdue_before: Epoch) -> Result<Vec<JobTally>, StoreError>;

    /// Set (or clear) a formation's drift flag, audited.
    async fn set_drift(
        &self,
        formation_id: i64,
        drift: Option<&DriftFlag>,
        audit: &NewAudit,
        at: Epoch,
    ) -> Result<(), StoreError>;
    /// Append an audit entry.
    async fn append_audit(&self, audit: &NewAudit, at: Epoch) -> Result<(), StoreError>;
    /// Audit entries, newest first, optionally of one subject.
    async fn list_audit(
        &self,
        subject_kind: Option<SubjectKind>,
        subject_id: Option<i64>,
        limit: i64,
    ) -> Result<Vec<AuditEntry>, StoreError>;

    /// Every satellite, by id, with its latest record in use and the oldest record in use with
    /// latest − `earliest_before_us` ≤ epoch ≤ latest − `latest_before_us` (Unix time [µs]): the
    /// fleet view, in one query whatever the number of satellites.
    async fn fleet_tracking(
        &self,
        earliest_before_us: i64,
        latest_before_us: i64,
    ) -> Result<Vec<FleetTracking>, StoreError>;
    /// The newest `limit` plans of a formation, newest first, as summaries (read out of the stored
    /// documents by the database, the bodies left there) with who made each (the actor of its
    /// latest audit entry): one query.
    async fn list_plan_summaries(
        &self,
        formation_id: i64,
        limit: i64,
    ) -> Result<Vec<PlanSummary>, StoreError>;
    /// The solver time of each formation's newest plan, read out of the stored documents by the
    /// database: one query (formations without a plan are absent).
    async fn latest_solve_times(&self) -> Result<Vec<LatestSolve>, StoreError>;
    /// For each formation whose drift flag is raised, when the drift watch first raised it
    /// against the newest plan (the earliest drift entry of the audit log since that plan was
    /// stored: the watch raises the flag again at each tracking that still departs, and only a
    /// plan clears it): one query. Formations without such an entry are absent.
    async fn drift_raised_since(&self) -> Result<Vec<DriftRaised>, StoreError>;

    /// Store an acknowledgement of an alarm's occurrence with its audit entry, in one
    /// transaction. `Conflict` when that occurrence is acknowledged already.
    async fn acknowledge_alarm(
        &self,
        ack: &NewAlarmAck,
        audit: &NewAudit,
        at: Epoch,
    ) -> Result<AlarmAck, StoreError>;
    /// The acknowledgements of the alarms of `keys` (every occurrence), in one query, in no
    /// particular order.
    async fn alarm_acks(&self, keys: &[String]) -> Result<Vec<AlarmAck>, StoreError>;

    /// Store a satellite's drag estimate with its audit entry (on the satellite, as `actor`'s),
    /// in one transaction. `NotFound` without the satellite.
    async fn create_drag_estimate(
        &self,
        estimate: &NewDragEstimate,
        actor: &str,
        at: Epoch,
    ) -> Result<DragEstimateRecord, StoreError>;
    /// The newest `limit` drag estimates of a satellite, by epoch (the newest last).
    async fn list_drag_estimates(
        &self,
        satellite_id: i64,
        limit: i64,
    ) -> Result<Vec<DragEstimateRecord>, StoreError>;
    /// The latest drag estimate (by epoch, then by id) of each of `satellite_ids`, in one query,
    /// in no particular order (a satellite without estimates has none).
    async fn latest_drag_estimates(
        &self,
        satellite_ids: &[i64],
    ) -> Result<Vec<DragEstimateRecord>, StoreError>;
}

/// Open the store a URL names: `postgres://…` or `postgresql://…` selects PostgreSQL, anything
/// else (`sqlite://path`, a plain path) SQLite, created if missing. Either answers within 5 s or
/// fails.
pub async fn open(url: &str) -> Result<std::sync::Arc<dyn Storage>, StoreError> {
    open_with(url, true).await
}

/// Open an existing store: a SQLite file that does not exist is an error, not a new database.
pub async fn open_existing(url: &str) -> Result<std::sync::Arc<dyn Storage>, StoreError> {
    open_with(url, false).await
}

async fn open_with(url: &str, create: bool) -> Result<std::sync::Arc<dyn Storage>, StoreError> {
    if url.starts_with("postgres://") || url.starts_with("postgresql://") {
        Ok(std::sync::Arc::new(PostgresStore::connect(url).await?))
    } else {
        Ok(std::sync::Arc::new(SqliteStore::open(url, create).await?))
    }
}
