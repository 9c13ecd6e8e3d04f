//! The drift watch: when new tracking departs from the prediction of the plan the satellites fly
//! (the command plan in force's, else the latest plan's) by more than the formation's thresholds
//! (Δθ or Δa), flag the formation with the size of the departure and queue a re-plan or, when
//! commands are on board, a corrective command plan for approval (it plans first). The next stored
//! plan clears the flag (it re-baselines the prediction), except one raised against commands on
//! board: a plan changes nothing flown, and the next export of commands clears it.
//!
//! With commands on board it also screens every pair for a pass below the formation's minimum
//! separation before the command plan ends: the prediction of the plan those commands fly,
//! offset by where tracking has the pair now ([`closest_ahead`]). A departure well within the
//! thresholds can still be one. A slot
//! ℓ revolutions round with Δθ_f = 0 lies only a(ΔΩ cos i) along the track from the chief's
//! conjunction point (the pair's along-track angle ψ = Δθ + ΔΩ cos i is zero there): 55 km for
//! ℓ = 1 at 440 km and 51.5°, less than the default Δθ threshold (0.5°, 59 km). Such a pass,
//! where the plan flown kept the pair apart, raises the flag ([`DriftFlag::conjunction`]) and
//! queues a corrective command plan, which plans from where the pair is (and, keeping pairs
//! apart, the formation's default, keeps it apart).

use std::collections::BTreeSet;

use super::command_plans::next_minute;
use super::snapshot::{Snapshotted, snapshot_if_tracked};
use super::{Context, OpsError};
use crate::model::Epoch;
use crate::model::actor::Actor;
use crate::model::audit::{AuditDetail, NewAudit, SubjectKind};
use crate::model::command_plan::{CommandPlan, CommandPlanState};
use crate::model::drift::{Conjunction, DriftFlag};
use crate::model::job::{JobKind, JobReason, MAX_ATTEMPTS, NewJob};
use crate::model::plan::PlanResult;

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

/// A pair's relative track at the plan's nodes: along-track angle ψ = Δθ + ΔΩ cos i [rad] and
/// Δa [m], b relative to a.
#[derive(Debug, Clone, PartialEq)]
struct PairPath {
    psi_rad: Vec<f64>,
    da_m: Vec<f64>,
}

/// The planner's distance of a pair (`planner::separation`): the radial max(|Δa| − ε, 0) and the
/// chord 2a|sin(ψ/2)| − 2ε, ε = a|Δe| the pair's eccentricity difference [m].
fn pair_distance_m(psi_rad: f64, da_m: f64, sma_m: f64, ecc_m: f64) -> f64 {
    (da_m.abs() - ecc_m)
        .max(0.0)
        .hypot((2.0 * sma_m * (0.5 * psi_rad).sin().abs() - 2.0 * ecc_m).max(0.0))
}

/// The closest a pair comes over orbits [`from`, `to`] of the plan's `nodes` (one orbit of
/// `period_s` apart or so): the plan's ψ and Δa offset by a departure (`offset` = (δψ, δΔa) at
/// `from`), which persists in Δa and so drifts ψ by `kp` δΔa per second (kp = k1 + k2 cos i,
/// the along-track rate per metre of Δa). Between evaluated instants ψ and Δa are linear (a
/// step's ψ is quadratic in time, its curvature below a metre over an orbit for the drag
/// differences of a formation); where ψ passes a multiple of 2π the satellites are abreast and
/// only Δa parts them. The distance is [`pair_distance_m`]. (distance [m], at [orbits], Δa
/// there [m]).
#[allow(clippy::too_many_arguments)]
fn closest_ahead(
    nodes: &[f64],
    path: &PairPath,
    (from, to): (f64, f64),
    period_s: f64,
    offset: (f64, f64),
    kp: f64,
    sma_m: f64,
    ecc_m: f64,
) -> Option<(f64, f64, f64)> {
    let at = |x: f64| -> Option<(f64, f64)> {
        let psi = interpolate(nodes, &path.psi_rad, x)? + offset.0 + kp * offset.1 * (x - from) * period_s;
        let da = interpolate(nodes, &path.da_m, x)? + offset.1;
        Some((psi, da))
    };
    let radial = |da: f64| pair_distance_m(0.0, da, sma_m, ecc_m);
    let distance = |psi: f64, da: f64| pair_distance_m(psi, da, sma_m, ecc_m);
    if to.partial_cmp(&from) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let mut times = vec![from];
    times.extend(nodes.iter().copied().filter(|&n| n > from && n < to));
    times.push(to);
    let mut best: Option<(f64, f64, f64)> = None;
    let mut keep = |d: f64, t: f64, da: f64| {
        if best.is_none_or(|(b, _, _)| d < b) {
            best = Some((d, t, da));
        }
    };
    let mut prev = at(from)?;
    keep(distance(prev.0, prev.1), from, prev.1);
    for w in times.windows(2) {
        let (t0, t1) = (w[0], w[1]);
        let next = at(t1)?;
        let (lo, hi) = (prev.0.min(next.0), prev.0.max(next.0));
        let mut m = (lo / std::f64::consts::TAU).ceil();
        while m * std::f64::consts::TAU <= hi && (next.0 - prev.0).abs() > 0.0 {
            let f = (m * std::f64::consts::TAU - prev.0) / (next.0 - prev.0);
            let da = prev.1 + f * (next.1 - prev.1);
            keep(radial(da), t0 + f * (t1 - t0), da);
            m += 1.0;
        }
        keep(distance(next.0, next.1), t1, next.1);
        prev = next;
    }
    best
}

/// The pair the commands on board bring below the formation's minimum separation before they
/// end (the prediction of the plan they fly, offset by the pair's departure now), where that
/// plan kept it apart and the pair has parted: the closest such pass.
fn conjunction_ahead(
    snap: &super::snapshot::Snapshot,
    plan: &crate::model::plan::Plan,
    until: Epoch,
) -> Option<Conjunction> {
    let result: &PlanResult = &plan.result;
    let period_s = result.period_s;
    let from = snap.epoch.seconds_since(&plan.epoch) / period_s;
    let to = (until.seconds_since(&plan.epoch) / period_s).min(*result.node_orbits.last()?);
    let c = &snap.coefficients;
    let cos_i = snap.chief.elements.i_rad.cos();
    let kp = c.k1_rad_per_m_s + c.k2_rad_per_m_s * cos_i;
    let sma_m = snap.chief.elements.a_m;
    let min_m = snap.spec.min_separation_km * 1e3;
    // Row 0 the chief (all zeros), then the members in the plan's order; a plan of another chief
    // is in another frame.
    if result.satellite_ids.first() != Some(&snap.chief_carried.satellite.id) {
        return None;
    }
    let n = result.satellite_ids.len();
    let nodes = &result.node_orbits;
    let plan_row = |p: usize| -> Option<(Vec<f64>, Vec<f64>, Vec<f64>)> {
        if p == 0 {
            let z = vec![0.0; nodes.len()];
            return Some((z.clone(), z.clone(), z));
        }
        let r = p - 1;
        Some((
            result.dtheta_deg.get(r)?.iter().map(|d| d.to_radians()).collect(),
            result.da_m.get(r)?.clone(),
            result.draan_deg.get(r)?.iter().map(|d| d.to_radians()).collect(),
        ))
    };
    // Each satellite now: (Δθ, Δa, ΔΩ, a Δe) relative to the chief, in the plan's row order.
    let now = |p: usize| -> Option<(f64, f64, f64, [f64; 2])> {
        if p == 0 {
            return Some((0.0, 0.0, 0.0, [0.0, 0.0]));
        }
        let sid = result.satellite_ids[p];
        let m = snap.members.iter().find(|m| m.target.satellite_id == sid)?;
        let r = &m.relative;
        Some((r.dtheta_rad, r.da_m, r.draan_rad, r.de_m))
    };
    let mut worst: Option<Conjunction> = None;
    for a in 0..n {
        for b in a + 1..n {
            let (Some((tha, daa, dra)), Some((thb, dab, drb)), Some(na), Some(nb)) =
                (plan_row(a), plan_row(b), now(a), now(b))
            else {
                continue;
            };
            let at = |v: &[f64], k: usize| v.get(k).copied().unwrap_or(f64::NAN);
            let path = PairPath {
                psi_rad: (0..nodes.len())
                    .map(|k| (at(&thb, k) - at(&tha, k)) + (at(&drb, k) - at(&dra, k)) * cos_i)
                    .collect(),
                da_m: (0..nodes.len()).map(|k| at(&dab, k) - at(&daa, k)).collect(),
            };
            if path.psi_rad.iter().chain(&path.da_m).any(|x| !x.is_finite()) {
                continue;
            }
            let (Some(psi_plan), Some(da_plan)) = (
                interpolate(nodes, &path.psi_rad, from),
                interpolate(nodes, &path.da_m, from),
            ) else {
                continue;
            };
            let psi_now = (nb.0 - na.0) + (nb.2 - na.2) * cos_i;
            let tau = std::f64::consts::TAU;
            let dpsi = (psi_now - psi_plan + std::f64::consts::PI).rem_euclid(tau) - std::f64::consts::PI;
            let offset = (dpsi, (nb.1 - na.1) - da_plan);
            let ecc_m = (nb.3[0] - na.3[0]).hypot(nb.3[1] - na.3[1]);
            // A pair closer than the minimum now that the plan had closer than it at its start
            // has not parted yet (released together, say): what is ahead of it is its parting,
            // not a pass.
            let distance = |psi: f64, da: f64| pair_distance_m(psi, da, sma_m, ecc_m);
            if distance(psi_now, nb.1 - na.1) < min_m && distance(path.psi_rad[0], path.da_m[0]) < min_m {
                continue;
            }
            let ahead = closest_ahead(nodes, &path, (from, to), period_s, offset, kp, sma_m, ecc_m);
            let planned = closest_ahead(nodes, &path, (from, to), period_s, (0.0, 0.0), kp, sma_m, ecc_m);
            let (Some((d, at_orbits, da)), Some((p, _, _))) = (ahead, planned) else {
                continue;
            };
            // Whether the plan kept the pair apart is its own verdict (its separations, with the
            // eccentricity difference it planned with) where it gave one: recomputing it from the
            // prediction would put a crossing held at its gate a few metres either side of the
            // minimum.
            let (ida, idb) = (result.satellite_ids[a], result.satellite_ids[b]);
            let kept_apart = result
                .separations
                .iter()
                .find(|s| {
                    (s.satellite_id, s.other_satellite_id) == (ida, idb)
                        || (s.satellite_id, s.other_satellite_id) == (idb, ida)
                })
                .map_or(p >= min_m, |s| !s.below_minimum);
            if d < min_m && kept_apart && worst.is_none_or(|w| d < w.predicted_km * 1e3) {
                worst = Some(Conjunction {
                    satellite_id: result.satellite_ids[a],
                    other_satellite_id: result.satellite_ids[b],
                    predicted_km: d / 1e3,
                    at: plan.epoch.plus_seconds(at_orbits * period_s).round_to_us(),
                    da_m: da,
                    min_separation_km: snap.spec.min_separation_km,
                    planned_km: p / 1e3,
                });
            }
        }
    }
    worst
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
            conjunction: None,
        };
        let score = flag.departure_ratio();
        if worst.as_ref().is_none_or(|(s, _)| score > *s) {
            worst = Some((score, flag));
        }
    }
    // A pass below the minimum ahead flags the formation whatever the departures' size (named
    // with the member that departed most).
    let conjunction = on_board
        .as_ref()
        .and_then(|cp| conjunction_ahead(&snap, &plan, cp.end));
    let Some((score, mut flag)) = worst else {
        return Ok(DriftCheck::OnPlan);
    };
    if score <= 1.0 && conjunction.is_none() {
        return Ok(DriftCheck::OnPlan);
    }
    flag.conjunction = conjunction;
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
    use super::{PairPath, closest_ahead, interpolate};

    #[test]
    fn interpolation_is_linear_and_clamped() {
        let n = [0.0, 1.0, 3.0];
        let v = [0.0, 10.0, 30.0];
        assert_eq!(interpolate(&n, &v, 2.0), Some(20.0));
        assert_eq!(interpolate(&n, &v, -1.0), Some(0.0));
        assert_eq!(interpolate(&n, &v, 9.0), Some(30.0));
        assert_eq!(interpolate(&[], &[], 1.0), None);
    }

    /// A pair the plan holds 0.5° apart along the track at Δa = 0, found 0.1° apart with 100 m of
    /// Δa: ψ = 0.1° + kp · 100 m · t reaches 0 at t* = 0.1° / (|kp| · 100 m) (analytic), where
    /// only Δa parts them: 100 m − ε. The plan alone keeps the chord 2a sin(0.25°) − 2ε.
    #[test]
    fn val_a_pair_drifting_through_its_conjunction_is_found_abreast_at_its_radial_separation() {
        let (sma, period, ecc) = (6_818_137.0, 5_560.0, 30.0);
        // k1 + k2 cos i ≈ −3n/(2a) (the paper's k1 dominates; its value is not the point here).
        let kp = -1.5 * (std::f64::consts::TAU / period) / sma;
        let nodes: Vec<f64> = (0..=100).map(f64::from).collect();
        let path = PairPath {
            psi_rad: vec![0.5_f64.to_radians(); nodes.len()],
            da_m: vec![0.0; nodes.len()],
        };
        let offset = ((0.1_f64 - 0.5).to_radians(), 100.0);
        let (d, at, da) = closest_ahead(&nodes, &path, (3.5, 80.0), period, offset, kp, sma, ecc).unwrap();
        let t_star = 3.5 + 0.1_f64.to_radians() / (-kp * 100.0) / period;
        assert!((d - 70.0).abs() < 1e-9, "{d}");
        assert!((at - t_star).abs() < 1e-9, "{at} vs {t_star}");
        assert!((da - 100.0).abs() < 1e-9);
        let (p, _, _) = closest_ahead(&nodes, &path, (3.5, 80.0), period, (0.0, 0.0), kp, sma, ecc).unwrap();
        let chord = 2.0 * sma * 0.25_f64.to_radians().sin() - 2.0 * ecc;
        assert!((p - chord).abs() < 1e-6, "{p} vs {chord}");
        // Over a span that ends before t*, no crossing: the closest is at its end.
        let (d, at, _) = closest_ahead(&nodes, &path, (3.5, 10.0), period, offset, kp, sma, ecc).unwrap();
        assert!(d > 1e3 && (at - 10.0).abs() < 1e-12, "{d} at {at}");
    }
}
