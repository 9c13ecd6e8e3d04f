//! The drift watch: when new tracking departs from the latest plan's prediction by more than the
//! formation's thresholds (Δθ or Δa), flag the formation with the size of the departure and queue
//! a re-plan. The next stored plan clears the flag (it re-baselines the prediction).

use std::collections::BTreeSet;

use super::snapshot::{Snapshotted, snapshot_if_tracked};
use super::{Context, OpsError};
use crate::model::actor::Actor;
use crate::model::audit::{AuditDetail, NewAudit, SubjectKind};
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

/// Compare the formation's state now with its latest plan's prediction.
pub async fn check(ctx: &Context, formation_id: i64) -> Result<DriftCheck, OpsError> {
    let Some(plan) = ctx.store.list_plans(formation_id, 1).await?.into_iter().next() else {
        return Ok(DriftCheck::NothingToCompare);
    };
    let snap = match snapshot_if_tracked(ctx, formation_id, None).await? {
        Snapshotted::Ready(s) => s,
        Snapshotted::Untracked(_) => return Ok(DriftCheck::NothingToCompare),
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
    if !ctx.store.has_pending_job(formation_id, JobKind::Replan).await? {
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
