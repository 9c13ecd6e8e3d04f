//! The drift watch: when new tracking departs from the prediction of the plan the satellites fly
//! (the command plan in force's, else the latest plan's) by more than the formation's thresholds
//! (Δθ or Δa), flag the formation with the size of the departure and queue a re-plan or, when
//! commands are on board, a corrective command plan for approval (it plans first). The next stored
//! plan clears the flag (it re-baselines the prediction), except one raised against commands on
//! board: a plan changes nothing flown, and the next export of commands clears it.

use std::collections::BTreeSet;

use super::command_plans::next_minute;
use super::snapshot::{Snapshotted, snapshot_if_tracked};
use super::{Context, OpsError};
use crate::model::Epoch;
use crate::model::actor::Actor;
use crate::model::audit::{AuditDetail, NewAudit, SubjectKind};
use crate::model::command_plan::{CommandPlan, CommandPlanState};
use crate::model::drift::DriftFlag;
use crate::model::job::{JobKind, JobReason, MAX_ATTEMPTS, NewJob};

/// What a check found.
#[derive(Debug, Clone, PartialEq)]
pub enum DriftCheck {
    /// No plan yet, a satellite without tracking, or no tracking newer than the plan.
    NothingToCompare,
    /// Within the thresholds.
    OnPlan,
    /// Flagged (and a re-plan queued unless one was pending).
    Drifted(DriftFlag),
}

/// Check every formation that any of `satellite_ids` belongs to. Failures are logged, never
/// returned: they must not fail the ingest that triggered them.
pub async fn check_after_ingest(ctx: &Context, satellite_ids: &BTreeSet<i64>) {
    let formations = match ctx.store.list_formations().await {
        Ok(f) => f,
        Err(e) => {
            tracing::warn!(%e, "drift watch: cannot list formations");
            return;
        }
    };
    for f in formations {
        if !satellite_ids.iter().any(|s| f.spec.involves(*s)) {
            continue;
        }
        if let Err(e) = check(ctx, f.id).await {
            tracing::warn!(formation = f.id, error = %e.operator_message(), "drift watch skipped");
        }
    }
}

/// Linear interpolation of `values` at `x` over increasing `nodes` (clamped).
fn interpolate(nodes: &[f64], values: &[f64], x: f64) -> Option<f64> {
    let (first, last) = (*nodes.first()?, *nodes.last()?);
    if x <= first {
        return values.first().copied();
    }
    if x >= last {
        return values.get(nodes.len() - 1).copied();
    }
    let k = nodes.partition_point(|n| *n <= x).saturating_sub(1);
    let (x0, x1) = (nodes[k], nodes[k + 1]);
    let (y0, y1) = (*values.get(k)?, *values.get(k + 1)?);
    Some(y0 + (y1 - y0) * (x - x0) / (x1 - x0))
}

/// The command plan in force at `epoch` (the latest exported whose window had opened by then:
/// commands take effect from the later of their window's start and their uplink), if any.
async fn in_force(ctx: &Context, formation_id: i64, epoch: Epoch) -> Result<Option<CommandPlan>, OpsError> {
    let flown = ctx.store.flown_command_plans(formation_id, epoch, epoch).await?;
    Ok(flown
        .into_iter()
        .filter(|cp| cp.exported_at.is_some_and(|x| x.max(cp.start) <= epoch) && epoch < cp.end)
        .max_by_key(|cp| cp.exported_at))
}

/// Compare the formation's state now with the prediction of the plan its satellites fly: that of
/// the command plan in force at the tracking epoch, else the formation's latest plan. (A nightly
/// re-plan changes nothing on board, so its prediction is not what the satellites follow.)
pub async fn check(ctx: &Context, formation_id: i64) -> Result<DriftCheck, OpsError> {
    let Some(latest) = ctx.store.list_plans(formation_id, 1).await?.into_iter().next() else {
        return Ok(DriftCheck::NothingToCompare);
    };
    let snap = match snapshot_if_tracked(ctx, formation_id, None).await? {
        Snapshotted::Ready(s) => s,
        Snapshotted::Untracked(_) => return Ok(DriftCheck::NothingToCompare),
    };
    let on_board = in_force(ctx, formation_id, snap.epoch).await?;
    let plan = match &on_board {
        Some(cp) if cp.plan_id != latest.id => ctx.store.get_plan(cp.plan_id).await?.unwrap_or(latest),
        _ => latest,
    };
    if snap.epoch <= plan.epoch {
        return Ok(DriftCheck::NothingToCompare);
    }
    let result = &plan.result;
    let orbits = snap.epoch.seconds_since(&plan.epoch) / result.period_s;
    let now = ctx.now();
    let mut worst: Option<(f64, DriftFlag)> = None;
    for m in &snap.members {
        let sid = m.target.satellite_id;
        let Some(row) = result.member_row(sid) else {
            continue;
        };
        let (Some(th), Some(a)) = (
            interpolate(&result.node_orbits, &result.dtheta_deg[row], orbits),
            interpolate(&result.node_orbits, &result.da_m[row], orbits),
        ) else {
            continue;
        };
        let flag = DriftFlag {
            detected_at: now,
            satellite_id: sid,
            tracking_epoch: m.tracking_epoch,
            dtheta_departure_deg: m.relative.dtheta_rad.to_degrees() - th,
            da_departure_m: m.relative.da_m - a,
            drift_dtheta_deg: snap.spec.drift_dtheta_deg,
            drift_da_m: snap.spec.drift_da_m,
            plan_id: plan.id,
            command_plan_id: on_board.as_ref().map(|cp| cp.id),
            replan_job_id: None,
        };
        let score = flag.departure_ratio();
        if score > 1.0 && worst.as_ref().is_none_or(|(s, _)| score > *s) {
            worst = Some((score, flag));
        }
    }
    let Some((_, mut flag)) = worst else {
        return Ok(DriftCheck::OnPlan);
    };
    if on_board.is_some() {
        // The commands on board are what departed: only new ones correct it (the job plans first).
        flag.replan_job_id = correct(ctx, formation_id, now).await?;
    } else if !ctx.store.has_pending_job(formation_id, JobKind::Replan).await? {
        flag.replan_job_id = ctx
            .store
            .enqueue_job(
                &NewJob {
                    formation_id,
                    kind: JobKind::Replan,
                    // One drift re-plan per plan departed from: concurrent ingests, or a re-plan
                    // that keeps failing, do not queue more.
                    slot: plan.created_at,
                    reason: JobReason::Drift,
                    max_attempts: MAX_ATTEMPTS,
                },
                now,
            )
            .await?
            .map(|j| j.id);
    }
    ctx.store
        .set_drift(
            formation_id,
            Some(&flag),
            &NewAudit {
                actor: Actor::DriftWatch.as_str().to_owned(),
                subject_kind: SubjectKind::Formation,
                subject_id: formation_id,
                detail: AuditDetail::FormationDrift(flag.clone()),
            },
            now,
        )
        .await?;
    tracing::warn!(
        formation = formation_id,
        ?flag,
        "drift: tracking departed from the plan"
    );
    Ok(DriftCheck::Drifted(flag))
}

/// Queue a corrective command plan from the next minute, unless one is queued or a command plan
/// is already waiting for approval or uplink (a draft or an approved one newer than what is on
/// board): the commands on board are what departed, and only new ones correct it.
async fn correct(ctx: &Context, formation_id: i64, now: Epoch) -> Result<Option<i64>, OpsError> {
    if ctx
        .store
        .has_pending_job(formation_id, JobKind::CommandPlan)
        .await?
    {
        return Ok(None);
    }
    let newest = ctx.store.list_command_plans(formation_id, 1).await?;
    if newest
        .first()
        .is_some_and(|cp| matches!(cp.state, CommandPlanState::Draft | CommandPlanState::Approved))
    {
        return Ok(None);
    }
    let slot = next_minute(&now);
    Ok(ctx
        .store
        .enqueue_job(
            &NewJob {
                formation_id,
                kind: JobKind::CommandPlan,
                slot,
                reason: JobReason::Drift,
                max_attempts: MAX_ATTEMPTS,
            },
            now,
        )
        .await?
        .map(|j| j.id))
}

#[cfg(test)]
mod tests {
    use super::interpolate;

    #[test]
    fn interpolation_is_linear_and_clamped() {
        let n = [0.0, 1.0, 3.0];
        let v = [0.0, 10.0, 30.0];
        assert_eq!(interpolate(&n, &v, 2.0), Some(20.0));
        assert_eq!(interpolate(&n, &v, -1.0), Some(0.0));
        assert_eq!(interpolate(&n, &v, 9.0), Some(30.0));
        assert_eq!(interpolate(&[], &[], 1.0), None);
    }
}
