//! Plans: `POST /api/v1/formations/{id}/plans` runs the planner from the formation's current state
//! (re-linearized about the chief's mean a and the model density there) off the async runtime,
//! one solve at a time; a busy planner answers 503 with Retry-After. Stored plans are immutable.

use std::sync::atomic::Ordering;

use axum::Json;
use axum::extract::{Path, State};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};

use flight_dynamics::ReferenceOrbit;
use flight_dynamics::constants::R_EARTH_M;
use flight_dynamics::planner::{
    FormationProblem, PlanOptions, PlanRequest, PlannerSettings, RelativeState, Target, TimeGrid,
};

use flight_dynamics::commands::{beta_angle_rad, eclipse_duty_cap};
use flight_dynamics::mean_dynamics::j2_secular_rates;
use tokio::sync::OwnedSemaphorePermit;

use super::command_plans::sun_unit_at;
use super::formations::{Snapshot, snapshot};
use super::{Actor, ApiError, AppState, QueryParams, parse_id};
use crate::storage::{JobFence, StoredPlan};
use crate::time::iso;

/// What the plan was computed from.
#[derive(Debug, Serialize, Deserialize)]
pub struct PlanInput {
    epoch: String,
    chief_tracking_record_id: i64,
    tracking_record_ids: Vec<i64>,
    reference_altitude_km: f64,
    reference_inclination_deg: f64,
    density_kg_m3: f64,
    initial: Vec<InitialState>,
    /// `eclipse_only`: u capped per orbit at what eclipse allows; otherwise none.
    u_caps: String,
    /// The lowest cap [u] when capped.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    lowest_u_cap: Option<f64>,
}

#[derive(Debug, Serialize, Deserialize)]
pub struct InitialState {
    satellite_id: i64,
    dtheta_deg: f64,
    da_m: f64,
    draan_deg: f64,
    target_dtheta_deg: f64,
}

/// The solver's answer.
#[derive(Debug, Serialize, Deserialize)]
pub struct PlanResult {
    status: String,
    objective: f64,
    iterations: u32,
    solve_time_ms: f64,
    pub(crate) period_s: f64,
    maneuver_orbits: Option<usize>,
    predicted_completion: Option<String>,
    pub(crate) satellite_ids: Vec<i64>,
    /// u[satellite][orbit], the chief first.
    pub(crate) u: Vec<Vec<f64>>,
    pub(crate) node_orbits: Vec<f64>,
    /// Predicted Δθ [deg], Δa [m] and ΔΩ [deg] per member per node.
    pub(crate) dtheta_deg: Vec<Vec<f64>>,
    pub(crate) da_m: Vec<Vec<f64>>,
    #[serde(default)]
    pub(crate) draan_deg: Vec<Vec<f64>>,
    max_dynamics_residual_rad: f64,
    max_dynamics_residual_m: f64,
}

#[derive(Debug, Serialize)]
pub struct PlanView {
    id: i64,
    formation_id: i64,
    created_at: String,
    epoch: String,
    status: String,
    input: serde_json::Value,
    result: serde_json::Value,
}

/// The API view of a stored plan.
pub fn view(p: StoredPlan) -> Result<PlanView, ApiError> {
    let parse = |s: &str| {
        serde_json::from_str(s).map_err(|e| ApiError::Internal(format!("plan {} document: {e}", p.id)))
    };
    Ok(PlanView {
        id: p.id,
        formation_id: p.formation_id,
        created_at: iso(p.created_at_us),
        epoch: iso(p.epoch_us),
        status: p.status.clone(),
        input: parse(&p.input)?,
        result: parse(&p.result)?,
    })
}

fn busy() -> Response {
    let mut r =
        ApiError::Busy("the planner is busy with another formation; retry shortly".into()).into_response();
    r.headers_mut()
        .insert(header::RETRY_AFTER, HeaderValue::from_static("10"));
    r
}

/// Run the planner for a formation and store the plan (API and CLI): a busy planner is the
/// outer `Err` (503 + Retry-After).
pub async fn make_plan(
    state: &AppState,
    formation_id: i64,
    actor: &str,
) -> Result<Result<StoredPlan, ApiError>, Response> {
    let Ok(permit) = state.planner.clone().try_acquire_owned() else {
        return Err(busy());
    };
    Ok(async {
        let plan = compute_plan(state, formation_id, permit).await?;
        state
            .store
            .create_plan(&plan, actor, None)
            .await?
            .ok_or_else(|| ApiError::Internal("plan insert returned nothing".into()))
    }
    .await)
}

/// The scheduler's re-plan: wait for a planner slot, and store the plan only while the job's
/// lease is held (`None` when it was lost).
pub(crate) async fn plan_for_job(
    state: &AppState,
    formation_id: i64,
    fence: &JobFence,
) -> Result<Option<StoredPlan>, ApiError> {
    let permit = state
        .planner
        .clone()
        .acquire_owned()
        .await
        .map_err(|e| ApiError::Internal(format!("planner slots closed: {e}")))?;
    let plan = compute_plan(state, formation_id, permit).await?;
    Ok(state.store.create_plan(&plan, "scheduler", Some(fence)).await?)
}

/// Per-satellite per-orbit caps of u when HIGH_DRAG is flown in eclipse only: the eclipse (closed
/// form, cylindrical shadow, at each orbit's β) less the margins, over the period.
fn eclipse_caps(snap: &Snapshot, u_min: f64, u_max: f64, period_s: f64, steps: usize) -> Vec<Vec<f64>> {
    let cm = &snap.chief_mean;
    let sats = std::iter::once((cm.a_m, cm.raan_rad)).chain(
        snap.members
            .iter()
            .map(|m| (cm.a_m + m.da_m, cm.raan_rad + m.draan_rad)),
    );
    let t0 = snap.epoch_us as f64 * 1e-6;
    sats.map(|(a, raan0)| {
        let (raan_dot, theta_dot) = j2_secular_rates(a, cm.e, cm.i_rad);
        (0..steps)
            .map(|k| {
                let dt = (k as f64 + 0.5) * period_s;
                let beta = beta_angle_rad(raan0 + raan_dot * dt, cm.i_rad, &sun_unit_at(t0 + dt));
                let duty = eclipse_duty_cap(
                    a,
                    beta,
                    theta_dot,
                    period_s,
                    snap.spec.eclipse_margin_s,
                    snap.spec.min_dwell_s,
                );
                u_min + (u_max - u_min) * duty
            })
            .collect()
    })
    .collect()
}

/// Plan a formation from its current state (not stored yet), holding a planner slot.
async fn compute_plan(
    state: &AppState,
    formation_id: i64,
    permit: OwnedSemaphorePermit,
) -> Result<StoredPlan, ApiError> {
    let snap = snapshot(state, formation_id).await?;
    let (u_min, u_max, da_min_km, da_max_km, horizon, w_theta) = snap.spec.bounds();
    let c = snap.coefficients;
    let orbit = ReferenceOrbit::from_altitude(snap.chief_mean.a_m - R_EARTH_M, snap.chief_mean.i_rad)
        .map_err(|e| ApiError::Unprocessable {
            field: "chief".into(),
            detail: e.to_string(),
        })?;
    let targets: Vec<Target> = snap
        .members
        .iter()
        .map(|m| {
            let (d, l) = m.spec.target();
            Target {
                dtheta_f_rad: d.to_radians(),
                l,
            }
        })
        .collect();
    let initial: Vec<RelativeState> = snap
        .members
        .iter()
        .map(|m| RelativeState {
            dtheta_rad: m.dtheta_rad,
            da_m: m.da_m,
            draan_rad: m.draan_rad,
        })
        .collect();
    let horizon_orbits = horizon.max(2) as usize;
    let caps = (snap.spec.placement == "eclipse_only")
        .then(|| eclipse_caps(&snap, u_min, u_max, c.period_s, horizon_orbits - 1));
    let request = PlanRequest {
        orbit,
        coefficients: c,
        n_satellites: snap.members.len() + 1,
        u_min,
        u_max,
        da_min_m: (da_min_km * 1e3).min(initial.iter().map(|r| r.da_m).fold(0.0, f64::min)),
        da_max_m: (da_max_km * 1e3).max(initial.iter().map(|r| r.da_m).fold(0.0, f64::max)),
        horizon_orbits,
        w_theta,
        targets,
        initial,
    };
    let input = PlanInput {
        epoch: iso(snap.epoch_us),
        chief_tracking_record_id: snap.chief_tracking_id,
        tracking_record_ids: snap.members.iter().map(|m| m.tracking_id).collect(),
        reference_altitude_km: orbit.altitude_m() / 1e3,
        reference_inclination_deg: orbit.inclination_rad().to_degrees(),
        density_kg_m3: c.density_kg_m3,
        initial: snap
            .members
            .iter()
            .map(|m| {
                let (d, l) = m.spec.target();
                InitialState {
                    satellite_id: m.spec.satellite_id(),
                    dtheta_deg: m.dtheta_rad.to_degrees(),
                    da_m: m.da_m,
                    draan_deg: m.draan_rad.to_degrees(),
                    target_dtheta_deg: d + 360.0 * l as f64,
                }
            })
            .collect(),
        u_caps: if caps.is_some() { "eclipse_only" } else { "none" }.into(),
        lowest_u_cap: caps
            .as_ref()
            .map(|c| c.iter().flatten().copied().fold(f64::INFINITY, f64::min)),
    };
    // The chief first, then the members in order: the rows of `u`.
    let ids: Vec<i64> = std::iter::once(snap.chief_id)
        .chain(snap.members.iter().map(|m| m.spec.satellite_id()))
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
    state.metrics.planner_runs.fetch_add(1, Ordering::Relaxed);
    let plan = match solved {
        Ok(Ok(p)) => p,
        Ok(Err(e)) => {
            return Err(ApiError::Unprocessable {
                field: "formation".into(),
                detail: format!("the planner could not plan: {e}"),
            });
        }
        Err(e) => return Err(ApiError::Internal(format!("planner worker: {e}"))),
    };
    let completion = plan
        .maneuver_orbits
        .map(|o| snap.epoch_us + (o as f64 * plan.period_s * 1e6) as i64)
        .map(iso);
    // ΔΩ follows from Δa: ΔΩ_{k+1} = ΔΩ_k + k2 T Δa_k + ½ k2 k3 T² Δu_k (the LP's hold).
    let t = plan.period_s;
    let draan_deg = snap
        .members
        .iter()
        .enumerate()
        .map(|(j, m)| {
            let mut om = m.draan_rad;
            let mut out = vec![om.to_degrees()];
            for k in 0..plan.da_m[j].len().saturating_sub(1) {
                let du = plan.u[j + 1][k] - plan.u[0][k];
                om += c.k2_rad_per_m_s * t * plan.da_m[j][k]
                    + 0.5 * c.k2_rad_per_m_s * c.k3_m_per_s * t * t * du;
                out.push(om.to_degrees());
            }
            out
        })
        .collect();
    let result = PlanResult {
        status: plan.status.clone(),
        objective: plan.objective,
        iterations: plan.iterations,
        solve_time_ms: plan.solve_time_s * 1e3,
        period_s: plan.period_s,
        maneuver_orbits: plan.maneuver_orbits,
        predicted_completion: completion,
        satellite_ids: ids,
        u: plan.u.clone(),
        node_orbits: plan.node_orbits.clone(),
        dtheta_deg: plan
            .dtheta_rad
            .iter()
            .map(|v| v.iter().map(|x| x.to_degrees()).collect())
            .collect(),
        da_m: plan.da_m.clone(),
        draan_deg,
        max_dynamics_residual_rad: plan.residuals.max_dynamics_residual_rad,
        max_dynamics_residual_m: plan.residuals.max_dynamics_residual_m,
    };
    Ok(StoredPlan {
        id: 0,
        formation_id,
        created_at_us: state.clock.now_us(),
        epoch_us: snap.epoch_us,
        status: plan.status,
        input: to_json(&input)?,
        result: to_json(&result)?,
    })
}

fn to_json<T: Serialize>(v: &T) -> Result<String, ApiError> {
    serde_json::to_string(v).map_err(|e| ApiError::Internal(format!("plan document: {e}")))
}

/// `POST /api/v1/formations/{id}/plans`. The body, if any, is read (and ignored) before the
/// answer, so a client that sends one is not reset mid-send.
pub async fn create(
    State(state): State<AppState>,
    actor: Actor,
    Path(id): Path<String>,
    _body: axum::body::Bytes,
) -> Response {
    let id = match parse_id(&id, "formation") {
        Ok(id) => id,
        Err(e) => return e.into_response(),
    };
    match make_plan(&state, id, &actor.name_or_anonymous()).await {
        Err(busy) => busy,
        Ok(Err(e)) => e.into_response(),
        Ok(Ok(p)) => match view(p) {
            Ok(v) => (StatusCode::CREATED, Json(v)).into_response(),
            Err(e) => e.into_response(),
        },
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListQuery {
    limit: Option<i64>,
}

/// `GET /api/v1/formations/{id}/plans?limit=`: newest first (default 20, at most 500).
pub async fn list(
    State(state): State<AppState>,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<ListQuery>,
) -> Result<Json<Vec<PlanView>>, ApiError> {
    let id = parse_id(&id, "formation")?;
    let limit = match q.limit {
        None => 20,
        Some(n) if (1..=500).contains(&n) => n,
        Some(_) => return Err(ApiError::field("limit", "must be in 1..500")),
    };
    super::formations::formation_or_404(&state, id).await?;
    Ok(Json(
        state
            .store
            .list_plans(id, limit)
            .await?
            .into_iter()
            .map(view)
            .collect::<Result<_, _>>()?,
    ))
}

pub async fn get_one(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<PlanView>, ApiError> {
    let id = parse_id(&id, "plan")?;
    let p = state
        .store
        .get_plan(id)
        .await?
        .ok_or_else(|| ApiError::NotFound(format!("plan {id} does not exist")))?;
    Ok(Json(view(p)?))
}
