//! The drift watch: when new tracking departs from the latest plan's prediction by more than the
//! formation's thresholds (Δθ or Δa), flag the formation with the size of the departure and queue
//! a re-plan. The next stored plan clears the flag (it re-baselines the prediction).

use std::collections::BTreeSet;

use super::formations::{parse_spec, snapshot};
use super::plans::PlanResult;
use super::{ApiError, AppState};
use crate::storage::{NewAudit, NewJob};
use crate::time::iso;

/// Check every formation that any of `satellite_ids` belongs to; failures are logged, never
/// returned (they must not fail the ingest that triggered them).
pub(crate) async fn check_after_ingest(state: &AppState, satellite_ids: &BTreeSet<i64>) {
    let formations = match state.store.list_formations().await {
        Ok(f) => f,
        Err(e) => {
            tracing::warn!(%e, "drift watch: cannot list formations");
            return;
        }
    };
    for f in formations {
        let Ok(spec) = parse_spec(&f) else { continue };
        let involved = satellite_ids.contains(&f.chief_id)
            || spec.member_ids().iter().any(|m| satellite_ids.contains(m));
        if !involved {
            continue;
        }
        if let Err(e) = check(state, f.id).await {
            tracing::warn!(formation = f.id, error = %e.public_message(), "drift watch skipped");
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
pub(crate) async fn check(state: &AppState, formation_id: i64) -> Result<(), ApiError> {
    let Some(plan) = state.store.list_plans(formation_id, 1).await?.into_iter().next() else {
        return Ok(());
    };
    let snap = match snapshot(state, formation_id).await {
        Ok(s) => s,
        // A member without tracking yet: nothing to compare.
        Err(ApiError::Unprocessable { .. }) => return Ok(()),
        Err(e) => return Err(e),
    };
    if snap.epoch_us <= plan.epoch_us {
        return Ok(());
    }
    let result: PlanResult = serde_json::from_str(&plan.result)
        .map_err(|e| ApiError::Internal(format!("plan {} result: {e}", plan.id)))?;
    let orbits = (snap.epoch_us - plan.epoch_us) as f64 * 1e-6 / result.period_s;
    let mut worst: Option<(f64, serde_json::Value)> = None;
    for m in &snap.members {
        let sid = m.spec.satellite_id();
        let Some(row) = result
            .satellite_ids
            .iter()
            .position(|s| *s == sid)
            .and_then(|r| r.checked_sub(1))
        else {
            continue;
        };
        let (Some(th), Some(a)) = (
            interpolate(&result.node_orbits, &result.dtheta_deg[row], orbits),
            interpolate(&result.node_orbits, &result.da_m[row], orbits),
        ) else {
            continue;
        };
        let d_th = m.dtheta_rad.to_degrees() - th;
        let d_a = m.da_m - a;
        // The size of the departure in units of the thresholds.
        let score = (d_th.abs() / snap.spec.drift_dtheta_deg).max(d_a.abs() / snap.spec.drift_da_m);
        if score > 1.0 && worst.as_ref().is_none_or(|(s, _)| score > *s) {
            worst = Some((
                score,
                serde_json::json!({
                    "detected_at": iso(state.clock.now_us()),
                    "satellite_id": sid,
                    "tracking_epoch": iso(m.tracking_epoch_us),
                    "dtheta_departure_deg": d_th,
                    "da_departure_m": d_a,
                    "drift_dtheta_deg": snap.spec.drift_dtheta_deg,
                    "drift_da_m": snap.spec.drift_da_m,
                    "plan_id": plan.id,
                }),
            ));
        }
    }
    let Some((_, flag)) = worst else {
        return Ok(());
    };
    let now = state.clock.now_us();
    let mut job_id = None;
    if !state.store.has_pending_job(formation_id, "replan").await? {
        job_id = state
            .store
            .enqueue_job(
                &NewJob {
                    formation_id,
                    kind: "replan".into(),
                    // One drift re-plan per plan departed from: concurrent ingests, or a
                    // re-plan that keeps failing, do not queue more.
                    slot_us: plan.created_at_us,
                    reason: "drift".into(),
                    max_attempts: crate::scheduler::MAX_ATTEMPTS,
                },
                now,
            )
            .await?
            .map(|j| j.id);
    }
    let mut flag = flag;
    flag["replan_job_id"] = serde_json::json!(job_id);
    let text = flag.to_string();
    state
        .store
        .set_drift(
            formation_id,
            Some(&text),
            &NewAudit {
                actor: "drift-watch".into(),
                action: "formation.drift".into(),
                subject_kind: "formation".into(),
                subject_id: formation_id,
                detail: text.clone(),
            },
            now,
        )
        .await?;
    tracing::warn!(formation = formation_id, flag = %text, "drift: tracking departed from the plan");
    Ok(())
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
