//! Plans: the canonical LP from a formation's measured state, re-linearized about the chief's mean
//! a and the model density there, solved off the async runtime one at a time, and stored once.

use std::sync::atomic::Ordering;

use tokio::sync::OwnedSemaphorePermit;

use flight_dynamics::eclipse::{CappedOrbit, EclipseCapSettings, eclipse_u_caps};
use flight_dynamics::planner::{
    FormationProblem, PlanOptions, PlanRequest, PlannerSettings, RelativeState, Target, TimeGrid,
};
use flight_dynamics::{ReferenceOrbit, constants::R_EARTH_M};

use super::snapshot::{Snapshot, snapshot};
use super::{Context, OpsError, page_limit};
use crate::model::actor::Actor;
use crate::model::formation::PlacementMode;
use crate::model::job::JobFence;
use crate::model::plan::{InitialState, NewPlan, Plan, PlanInput, PlanResult, UCaps};

/// Plan a formation now and store the plan, if the planner is free (`Busy` otherwise).
pub async fn plan_formation(ctx: &Context, formation_id: i64, actor: &Actor) -> Result<Plan, OpsError> {
    let Ok(permit) = ctx.planner.clone().try_acquire_owned() else {
        return Err(OpsError::Busy(
            "the planner is busy with another formation; retry shortly".into(),
        ));
    };
    let plan = compute(ctx, formation_id, permit).await?;
    ctx.store
        .create_plan(&plan, actor.as_str(), None)
        .await?
        .ok_or_else(|| OpsError::Internal("plan insert returned nothing".into()))
}

/// The scheduler's re-plan: wait for the planner, and store the plan only while the job's lease
/// is held (`None` when it was lost).
pub async fn plan_for_job(
    ctx: &Context,
    formation_id: i64,
    fence: &JobFence,
) -> Result<Option<Plan>, OpsError> {
    let permit = ctx
        .planner
        .clone()
        .acquire_owned()
        .await
        .map_err(|e| OpsError::Internal(format!("planner slots closed: {e}")))?;
    let plan = compute(ctx, formation_id, permit).await?;
    Ok(ctx
        .store
        .create_plan(&plan, Actor::Scheduler.as_str(), Some(fence))
        .await?)
}

/// Per-satellite, per-orbit caps of u when HIGH_DRAG is flown in eclipse only.
fn eclipse_caps(snap: &Snapshot, period_s: f64, steps: usize) -> Vec<Vec<f64>> {
    let cm = &snap.chief.elements;
    let orbits: Vec<CappedOrbit> = std::iter::once(CappedOrbit {
        a_m: cm.a_m,
        raan_rad: cm.raan_rad,
    })
    .chain(snap.members.iter().map(|m| CappedOrbit {
        a_m: cm.a_m + m.relative.da_m,
        raan_rad: cm.raan_rad + m.relative.draan_rad,
    }))
    .collect();
    let settings = EclipseCapSettings {
        e: cm.e,
        i_rad: cm.i_rad,
        period_s,
        margin_s: snap.spec.eclipse_margin_s,
        min_dwell_s: snap.spec.min_dwell_s,
        u_min: snap.spec.u_min,
        u_max: snap.spec.u_max,
    };
    eclipse_u_caps(&orbits, &snap.epoch, steps, &settings)
}

/// Plan a formation from its current state (not stored yet), holding a planner slot.
async fn compute(
    ctx: &Context,
    formation_id: i64,
    permit: OwnedSemaphorePermit,
) -> Result<NewPlan, OpsError> {
    let snap = snapshot(ctx, formation_id).await?;
    let spec = &snap.spec;
    let c = snap.coefficients;
    let orbit = ReferenceOrbit::from_altitude(snap.chief.elements.a_m - R_EARTH_M, snap.chief.elements.i_rad)
        .map_err(|e| OpsError::unprocessable("chief", e.to_string()))?;
    let targets: Vec<Target> = snap
        .members
        .iter()
        .map(|m| Target {
            dtheta_f_rad: m.target.dtheta_f_deg.to_radians(),
            l: m.target.l,
        })
        .collect();
    let initial: Vec<RelativeState> = snap
        .members
        .iter()
        .map(|m| RelativeState {
            dtheta_rad: m.relative.dtheta_rad,
            da_m: m.relative.da_m,
            draan_rad: m.relative.draan_rad,
        })
        .collect();
    let horizon_orbits = spec.horizon_orbits.max(2) as usize;
    let caps = (spec.placement == PlacementMode::EclipseOnly)
        .then(|| eclipse_caps(&snap, c.period_s, horizon_orbits - 1));
    let request = PlanRequest {
        orbit,
        coefficients: c,
        n_satellites: snap.members.len() + 1,
        u_min: spec.u_min,
        u_max: spec.u_max,
        da_min_m: (spec.da_min_km * 1e3).min(initial.iter().map(|r| r.da_m).fold(0.0, f64::min)),
        da_max_m: (spec.da_max_km * 1e3).max(initial.iter().map(|r| r.da_m).fold(0.0, f64::max)),
        horizon_orbits,
        w_theta: spec.w_theta,
        targets,
        initial: initial.clone(),
    };
    let input = PlanInput {
        epoch: snap.epoch,
        chief_tracking_record_id: snap.chief_tracking_id,
        tracking_record_ids: snap.members.iter().map(|m| m.tracking_id).collect(),
        reference_altitude_km: orbit.altitude_m() / 1e3,
        reference_inclination_deg: orbit.inclination_rad().to_degrees(),
        density_kg_m3: c.density_kg_m3,
        initial: snap
            .members
            .iter()
            .map(|m| InitialState {
                satellite_id: m.target.satellite_id,
                dtheta_deg: m.relative.dtheta_rad.to_degrees(),
                da_m: m.relative.da_m,
                draan_deg: m.relative.draan_rad.to_degrees(),
                target_dtheta_deg: m.target.target_dtheta_deg(),
            })
            .collect(),
        u_caps: if caps.is_some() {
            UCaps::EclipseOnly
        } else {
            UCaps::Uncapped
        },
        lowest_u_cap: caps
            .as_ref()
            .map(|c| c.iter().flatten().copied().fold(f64::INFINITY, f64::min)),
    };
    // The chief first, then the members in order: the rows of `u`.
    let satellite_ids: Vec<i64> = std::iter::once(spec.chief_id)
        .chain(snap.members.iter().map(|m| m.target.satellite_id))
        .collect();
    // CPU work off the async runtime; the permit is held until the solve ends.
    let solved = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        let options = PlanOptions {
            time_grid: TimeGrid::Uniform,
            enforce_minimum_horizon: false,
        };
        let problem = FormationProblem::with_options(request, options)?;
        let problem = match caps {
            Some(caps) => problem.with_u_caps(caps)?,
            None => problem,
        };
        problem.solve(&PlannerSettings::default())
    })
    .await;
    ctx.metrics.planner_runs.fetch_add(1, Ordering::Relaxed);
    let plan = match solved {
        Ok(Ok(p)) => p,
        Ok(Err(e)) => {
            return Err(OpsError::unprocessable(
                "formation",
                format!("the planner could not plan: {e}"),
            ));
        }
        Err(e) => return Err(OpsError::Internal(format!("planner worker: {e}"))),
    };
    let predicted_completion = plan
        .maneuver_orbits
        .map(|o| snap.epoch.plus_seconds(o as f64 * plan.period_s).round_to_us());
    let initial_draan: Vec<f64> = initial.iter().map(|r| r.draan_rad).collect();
    let to_deg = |rows: Vec<Vec<f64>>| -> Vec<Vec<f64>> {
        rows.into_iter()
            .map(|v| v.into_iter().map(f64::to_degrees).collect())
            .collect()
    };
    let result = PlanResult {
        draan_deg: to_deg(plan.predicted_draan_rad(&c, &initial_draan)),
        dtheta_deg: to_deg(plan.dtheta_rad.clone()),
        status: plan.status,
        objective: plan.objective,
        iterations: plan.iterations,
        solve_time_ms: plan.solve_time_s * 1e3,
        period_s: plan.period_s,
        maneuver_orbits: plan.maneuver_orbits,
        predicted_completion,
        satellite_ids,
        u: plan.u,
        node_orbits: plan.node_orbits,
        da_m: plan.da_m,
        max_dynamics_residual_rad: plan.residuals.max_dynamics_residual_rad,
        max_dynamics_residual_m: plan.residuals.max_dynamics_residual_m,
    };
    Ok(NewPlan {
        formation_id,
        created_at: ctx.now(),
        input,
        result,
    })
}

/// The newest plans of a formation, newest first (`limit`: default 20, at most 500).
pub async fn list(ctx: &Context, formation_id: i64, limit: Option<i64>) -> Result<Vec<Plan>, OpsError> {
    let limit = page_limit(limit, 20, 500)?;
    ctx.formation(formation_id).await?;
    Ok(ctx.store.list_plans(formation_id, limit).await?)
}

/// One plan.
pub async fn get(ctx: &Context, id: i64) -> Result<Plan, OpsError> {
    ctx.store
        .get_plan(id)
        .await?
        .ok_or_else(|| OpsError::NotFound(format!("plan {id} does not exist")))
}

/// The formation's latest plan, or why there is none.
pub async fn latest(ctx: &Context, formation_id: i64) -> Result<Plan, OpsError> {
    ctx.store
        .list_plans(formation_id, 1)
        .await?
        .into_iter()
        .next()
        .ok_or_else(|| {
            OpsError::unprocessable(
                "plan_id",
                format!(
                    "formation {formation_id} has no plan yet; POST /api/v1/formations/{formation_id}/plans first"
                ),
            )
        })
}
