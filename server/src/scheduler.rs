//! The scheduler: per formation, a re-plan at each slot of its re-plan cadence (nightly 02:00 UTC
//! by default) and a command plan for each slot of its command cadence (Monday 00:00 UTC, covering
//! the next 7 days), drafted [`SchedulerSettings::command_plan_lead_s`] before the slot so that it
//! can be approved and uplinked before its window opens. Slots become job rows whose (formation,
//! kind, slot) key is unique, so every process that sees a slot due may enqueue it and only one
//! row exists. Workers claim runnable
//! jobs under a lease (`FOR UPDATE SKIP LOCKED` on PostgreSQL); the job's result is written in the
//! same transaction that marks it succeeded, and only while the lease is still held, so a job
//! runs to a stored result exactly once. A worker that dies leaves its lease to expire, and the
//! job runs again (up to its attempts).
//!
//! Nothing here sleeps on the clock it reads: tests drive `tick` with a manual clock. Slots, job
//! rows and formations are all on the service clock, so a drill clock started in the past or the
//! future schedules on itself.
//!
//! A new kind of job is a `model::job::JobKind` variant, its cadence (if scheduled) in
//! `enqueue_due`, and its operation in `run_next`'s dispatch; the job's result is stored by the
//! operation under the job's fence.

use std::sync::Arc;
use std::time::Duration;

use crate::model::job::{Job, JobFence, JobKind, JobOutcome, JobReason, MAX_ATTEMPTS, NewJob};
use crate::ops::{Clock, Context, SystemClock, command_plans, plans};
use crate::storage::StoreError;

/// How the scheduler runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchedulerSettings {
    /// Wall-clock time between ticks of `run` [s].
    pub tick_s: f64,
    /// Lease of a running job [s]; renewed every third of it while the job runs.
    pub lease_s: f64,
    /// Wait before the first retry [s]; doubled for each later one.
    pub retry_backoff_s: f64,
    /// How long before its window a week's command plan is drafted [s]. Its commands take effect
    /// only once a second person has approved it and a ground pass has uplinked it, so a draft at
    /// the window's start would lose the commands of the hours that takes.
    pub command_plan_lead_s: f64,
}

impl Default for SchedulerSettings {
    fn default() -> Self {
        Self {
            tick_s: 15.0,
            lease_s: 300.0,
            retry_backoff_s: 300.0,
            command_plan_lead_s: COMMAND_PLAN_LEAD_S,
        }
    }
}

/// The default lead of a week's command plan [s]: half a day, so that a Monday 00:00 window is
/// drafted at Sunday noon and the approval and uplink fit in the same day's working hours and
/// passes.
pub const COMMAND_PLAN_LEAD_S: f64 = 12.0 * 3600.0;

/// What a tick did.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct TickReport {
    /// Jobs enqueued.
    pub enqueued: usize,
    /// Jobs run (to success, retry or failure).
    pub ran: Vec<i64>,
}

/// One worker.
#[derive(Debug, Clone)]
pub struct Scheduler {
    ctx: Context,
    owner: String,
    settings: SchedulerSettings,
}

impl Scheduler {
    /// A worker named `owner` (unique per process).
    #[must_use]
    pub fn new(ctx: Context, owner: impl Into<String>, settings: SchedulerSettings) -> Self {
        Self {
            ctx,
            owner: owner.into(),
            settings,
        }
    }

    /// A process-unique worker name.
    #[must_use]
    pub fn unique_owner() -> String {
        let host = std::env::var("HOSTNAME").unwrap_or_else(|_| "host".into());
        format!(
            "{host}-{}-{}",
            std::process::id(),
            SystemClock.now().unix_us() % 1_000_000
        )
    }

    /// The worker's name.
    #[must_use]
    pub fn owner(&self) -> &str {
        &self.owner
    }

    /// Enqueue every formation's latest due slot of each cadence (slots before the formation
    /// existed are not run; a service that was down runs the latest missed slot once). A command
    /// plan's slot is due its lead before the slot.
    pub async fn enqueue_due(&self) -> Result<usize, StoreError> {
        let now = self.ctx.now();
        let lead_s = self.settings.command_plan_lead_s.max(0.0);
        let mut n = 0;
        for f in self.ctx.store.list_formations().await? {
            for (kind, cadence, lead_s) in [
                (JobKind::Replan, f.spec.replan_cadence(), 0.0),
                (JobKind::CommandPlan, f.spec.command_cadence(), lead_s),
            ] {
                let slot = cadence.latest(&now.plus_seconds(lead_s));
                // Slots before the formation existed are not run.
                if slot < f.created_at {
                    continue;
                }
                let job = NewJob {
                    formation_id: f.id,
                    kind,
                    slot,
                    reason: JobReason::Schedule,
                    max_attempts: MAX_ATTEMPTS,
                };
                if self.ctx.store.enqueue_job(&job, now).await?.is_some() {
                    n += 1;
                }
            }
        }
        Ok(n)
    }

    /// Claim and run one job, if one is runnable.
    pub async fn run_next(&self) -> Result<Option<Job>, StoreError> {
        let store = &self.ctx.store;
        let now = self.ctx.now();
        let expired = store.expire_jobs(now).await?;
        if expired > 0 {
            tracing::warn!(
                expired,
                "jobs failed: their worker's lease expired with no attempts left"
            );
        }
        let Some(job) = store
            .claim_job(&self.owner, now, now.plus_seconds(self.settings.lease_s))
            .await?
        else {
            return Ok(None);
        };
        let fence = JobFence {
            job_id: job.id,
            owner: self.owner.clone(),
        };
        tracing::info!(job = job.id, kind = %job.kind, formation = job.formation_id, attempt = job.attempts, "job started");
        let heartbeat = AbortOnDrop(self.heartbeat(fence.clone()));
        let result = match job.kind {
            JobKind::Replan => plans::plan_for_job(&self.ctx, job.formation_id, now, Some(&fence))
                .await
                .map(|p| p.is_some()),
            JobKind::CommandPlan => command_plans::for_job(&self.ctx, job.formation_id, job.slot, &fence)
                .await
                .map(|p| p.is_some()),
        };
        drop(heartbeat);
        let now = self.ctx.now();
        match result {
            Ok(true) => tracing::info!(job = job.id, "job succeeded"),
            Ok(false) => tracing::warn!(
                job = job.id,
                "job lost its lease before it finished; its result was discarded"
            ),
            Err(e) => {
                let error = e.operator_message();
                let outcome = if job.attempts < job.max_attempts {
                    let backoff = self.settings.retry_backoff_s * 2f64.powi(job.attempts as i32 - 1);
                    JobOutcome::Retry {
                        error: error.clone(),
                        run_after: now.plus_seconds(backoff).round_to_us(),
                    }
                } else {
                    JobOutcome::Failed { error: error.clone() }
                };
                tracing::warn!(job = job.id, %error, ?outcome, "job attempt failed");
                store.fail_job(&fence, &outcome, now).await?;
            }
        }
        Ok(Some(job))
    }

    /// Renew the lease every third of it while a job runs.
    fn heartbeat(&self, fence: JobFence) -> tokio::task::JoinHandle<()> {
        let ctx = self.ctx.clone();
        let lease_s = self.settings.lease_s;
        tokio::spawn(async move {
            let mut every = tokio::time::interval(Duration::from_secs_f64((lease_s / 3.0).max(0.1)));
            every.tick().await;
            loop {
                every.tick().await;
                let until = ctx.now().plus_seconds(lease_s);
                match ctx.store.renew_lease(&fence, until).await {
                    Ok(true) => {}
                    Ok(false) => return,
                    Err(e) => tracing::warn!(%e, "lease renewal failed"),
                }
            }
        })
    }

    /// Enqueue what is due, then run until nothing is runnable.
    pub async fn tick(&self) -> Result<TickReport, StoreError> {
        let enqueued = self.enqueue_due().await?;
        let mut ran = Vec::new();
        while let Some(job) = self.run_next().await? {
            ran.push(job.id);
        }
        Ok(TickReport { enqueued, ran })
    }

    /// Tick every `tick_s` of wall-clock time until `shutdown` resolves.
    pub async fn run(self: Arc<Self>, shutdown: tokio::sync::watch::Receiver<bool>) {
        let mut shutdown = shutdown;
        let mut every = tokio::time::interval(Duration::from_secs_f64(self.settings.tick_s.max(0.05)));
        every.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        loop {
            tokio::select! {
                _ = every.tick() => {
                    if let Err(e) = self.tick().await {
                        tracing::error!(%e, "scheduler tick failed");
                    }
                }
                _ = shutdown.changed() => return,
            }
        }
    }
}

/// Stops the lease heartbeat however the job ends (a panic or a dropped future included), so a
/// dead job's lease expires.
struct AbortOnDrop(tokio::task::JoinHandle<()>);

impl Drop for AbortOnDrop {
    fn drop(&mut self) {
        self.0.abort();
    }
}
