//! Jobs: queue a re-plan or a command plan by hand, and list jobs.

use super::{Context, OpsError, page_limit};
use crate::model::actor::Actor;
use crate::model::audit::{AuditDetail, NewAudit, SubjectKind};
use crate::model::job::{Job, JobKind, JobReason, MAX_ATTEMPTS, NewJob};

/// Jobs, newest first, optionally of one formation (`limit`: default 50, at most 500).
pub async fn list(
    ctx: &Context,
    formation_id: Option<i64>,
    limit: Option<i64>,
) -> Result<Vec<Job>, OpsError> {
    let n = page_limit(limit, 50, 500)?;
    Ok(ctx.store.list_jobs(formation_id, n).await?)
}

/// Queue a job now (reason `manual`), audited.
pub async fn queue(ctx: &Context, formation_id: i64, kind: JobKind, actor: &Actor) -> Result<Job, OpsError> {
    ctx.formation(formation_id).await.map_err(|e| match e {
        OpsError::NotFound(_) => {
            OpsError::invalid("formation_id", format!("formation {formation_id} does not exist"))
        }
        other => other,
    })?;
    let now = ctx.now();
    let job = ctx
        .store
        .enqueue_job(
            &NewJob {
                formation_id,
                kind,
                slot: now,
                reason: JobReason::Manual,
                max_attempts: MAX_ATTEMPTS,
            },
            now,
        )
        .await?
        .ok_or_else(|| {
            OpsError::Conflict("a job for this formation and kind was queued at this instant".into())
        })?;
    ctx.store
        .append_audit(
            &NewAudit {
                actor: actor.as_str().to_owned(),
                subject_kind: SubjectKind::Formation,
                subject_id: formation_id,
                detail: AuditDetail::JobQueued { job_id: job.id, kind },
            },
            now,
        )
        .await?;
    Ok(job)
}
