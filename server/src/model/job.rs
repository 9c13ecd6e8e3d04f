//! Scheduled and queued jobs: a re-plan or a command plan of one formation for one slot, run
//! under a lease.

use serde::Serialize;

use super::Epoch;

/// Attempts a job gets.
pub const MAX_ATTEMPTS: i64 = 3;

/// What a job does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JobKind {
    /// Plan the formation from its current state.
    Replan,
    /// Turn the latest plan into the week's command plan.
    CommandPlan,
}

super::named_enum!(JobKind {
    Replan => "replan",
    CommandPlan => "command_plan",
});

/// Why a job exists.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JobReason {
    /// A slot of the formation's cadence.
    Schedule,
    /// The drift watch.
    Drift,
    /// Queued by an operator.
    Manual,
}

super::named_enum!(JobReason {
    Schedule => "schedule",
    Drift => "drift",
    Manual => "manual",
});

/// Where a job is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JobState {
    /// Waiting to run (again).
    Queued,
    /// A worker holds its lease.
    Running,
    /// Its result is stored.
    Succeeded,
    /// Out of attempts.
    Failed,
}

super::named_enum!(JobState {
    Queued => "queued",
    Running => "running",
    Succeeded => "succeeded",
    Failed => "failed",
});

/// A job.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Job {
    /// Id.
    pub id: i64,
    /// Formation.
    pub formation_id: i64,
    /// What it does.
    pub kind: JobKind,
    /// The instant it stands for; (formation, kind, slot) is unique.
    pub slot: Epoch,
    /// Why it exists.
    pub reason: JobReason,
    /// Where it is.
    pub state: JobState,
    /// Attempts started.
    pub attempts: i64,
    /// Attempts allowed.
    pub max_attempts: i64,
    /// Not before.
    pub run_after: Epoch,
    /// The last error, as an operator may read it.
    pub error: Option<String>,
    /// The plan it made.
    pub plan_id: Option<i64>,
    /// The command plan it made.
    pub command_plan_id: Option<i64>,
    /// Created.
    pub created_at: Epoch,
    /// Start of the last attempt.
    pub started_at: Option<Epoch>,
    /// End.
    pub finished_at: Option<Epoch>,
    /// The worker holding the lease.
    pub lease_owner: Option<String>,
    /// The lease's expiry.
    pub lease_expires_at: Option<Epoch>,
}

/// The job rows of one formation, kind and state, counted by the database (what `/metrics`
/// reports).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JobTally {
    /// Formation.
    pub formation_id: i64,
    /// What they do.
    pub kind: JobKind,
    /// Where they are.
    pub state: JobState,
    /// How many.
    pub count: i64,
    /// Of them, queued with `run_after` before the instant asked about: overdue.
    pub overdue: i64,
    /// Of them, failed after the latest success of the formation's jobs of this kind (all failed
    /// ones when none succeeded): failures nothing has made good yet.
    pub failed_since_success: i64,
    /// The earliest `run_after` of the overdue ones: when the oldest became due.
    pub oldest_overdue_run_after: Option<Epoch>,
    /// When the first of the failures not made good finished.
    pub first_failed_since_success_at: Option<Epoch>,
}

/// A job to enqueue.
#[derive(Debug, Clone, PartialEq)]
pub struct NewJob {
    /// Formation.
    pub formation_id: i64,
    /// What it does.
    pub kind: JobKind,
    /// The slot.
    pub slot: Epoch,
    /// Why.
    pub reason: JobReason,
    /// Attempts allowed.
    pub max_attempts: i64,
}

/// How a failed attempt ended.
#[derive(Debug, Clone, PartialEq)]
pub enum JobOutcome {
    /// Run again after an instant.
    Retry {
        /// Why it failed.
        error: String,
        /// Not before.
        run_after: Epoch,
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
