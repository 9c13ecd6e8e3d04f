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

use super::formations::snapshot;
use super::{ApiError, AppState, parse_id};
use crate::storage::StoredPlan;
use crate::time::{iso, now_us};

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
    period_s: f64,
    maneuver_orbits: Option<usize>,
    predicted_completion: Option<String>,
    satellite_ids: Vec<i64>,
    /// u[satellite][orbit], the chief first.
    u: Vec<Vec<f64>>,
    node_orbits: Vec<f64>,
    /// Predicted Δθ [deg] and Δa [m] per member per node.
    dtheta_deg: Vec<Vec<f64>>,
    da_m: Vec<Vec<f64>>,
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

/// Run the planner for a formation and store the plan.
pub async fn make_plan(
    state: &AppState,
    formation_id: i64,
) -> Result<Result<StoredPlan, ApiError>, Response> {
    let Ok(permit) = state.planner.clone().try_acquire_owned() else {
        return Err(busy());
    };
    let snap = match snapshot(state, formation_id).await {
        Ok(s) => s,
        Err(e) => return Ok(Err(e)),
    };
    let (u_min, u_max, da_min_km, da_max_km, horizon, w_theta) = snap.spec.bounds();
    let c = snap.coefficients;
    let orbit = match ReferenceOrbit::from_altitude(snap.chief_mean.a_m - R_EARTH_M, snap.chief_mean.i_rad) {
        Ok(o) => o,
        Err(e) => {
            return Ok(Err(ApiError::Unprocessable {
                field: "chief".into(),
                detail: e.to_string(),
            }));
        }
    };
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
    let request = PlanRequest {
        orbit,
        coefficients: c,
        n_satellites: snap.members.len() + 1,
        u_min,
        u_max,
        da_min_m: (da_min_km * 1e3).min(initial.iter().map(|r| r.da_m).fold(0.0, f64::min)),
        da_max_m: (da_max_km * 1e3).max(initial.iter().map(|r| r.da_m).fold(0.0, f64::max)),
        horizon_orbits: horizon.max(2) as usize,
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
        FormationProblem::with_options(request, options).and_then(|p| p.solve(&PlannerSettings::default()))
    })
    .await;
    state.metrics.planner_runs.fetch_add(1, Ordering::Relaxed);
    let plan = match solved {
        Ok(Ok(p)) => p,
        Ok(Err(e)) => {
            return Ok(Err(ApiError::Unprocessable {
                field: "formation".into(),
                detail: format!("the planner could not plan: {e}"),
            }));
        }
        Err(e) => return Ok(Err(ApiError::Internal(format!("planner worker: {e}")))),
    };
    let completion = plan
        .maneuver_orbits
        .map(|o| snap.epoch_us + (o as f64 * plan.period_s * 1e6) as i64)
        .map(iso);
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
        max_dynamics_residual_rad: plan.residuals.max_dynamics_residual_rad,
        max_dynamics_residual_m: plan.residuals.max_dynamics_residual_m,
    };
    let (input, result) = match (to_json(&input), to_json(&result)) {
        (Ok(i), Ok(r)) => (i, r),
        (Err(e), _) | (_, Err(e)) => return Ok(Err(e)),
    };
    let stored = StoredPlan {
        id: 0,
        formation_id,
        created_at_us: now_us(),
        epoch_us: snap.epoch_us,
        status: plan.status,
        input,
        result,
    };
    Ok(state.store.create_plan(&stored).await.map_err(Into::into))
}

fn to_json<T: Serialize>(v: &T) -> Result<String, ApiError> {
    serde_json::to_string(v).map_err(|e| ApiError::Internal(format!("plan document: {e}")))
}

pub async fn create(State(state): State<AppState>, Path(id): Path<String>) -> Response {
    let id = match parse_id(&id, "formation") {
        Ok(id) => id,
        Err(e) => return e.into_response(),
    };
    match make_plan(&state, id).await {
        Err(busy) => busy,
        Ok(Err(e)) => e.into_response(),
        Ok(Ok(p)) => match view(p) {
            Ok(v) => (StatusCode::CREATED, Json(v)).into_response(),
            Err(e) => e.into_response(),
        },
    }
}

pub async fn list(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<Vec<PlanView>>, ApiError> {
    let id = parse_id(&id, "formation")?;
    super::formations::formation_or_404(&state, id).await?;
    Ok(Json(
        state
            .store
            .list_plans(id)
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
