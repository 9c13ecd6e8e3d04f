//! Plans: `POST /api/v1/formations/{id}/plans` plans from the formation's current state (a busy
//! planner answers 503 with Retry-After); stored plans are read, never changed. The previews plan
//! a formation as edited, or not created yet, without storing anything.

use axum::Json;
use axum::body::Bytes;
use axum::extract::{Extension, Path, State};
use axum::http::StatusCode;
use serde::Deserialize;

use super::ApiError;
use super::auth::Caller;
use super::extract::{JsonBody, QueryParams, parse_id, parse_json};
use super::limits::Deadline;
use crate::model::formation::FormationInput;
use crate::model::plan::Plan;
use crate::ops::plans::{MakePlan, PlanPreview, PlanSummary, SlotAllocationView};
use crate::ops::{Context, formations, plans};

/// The body, if any, is a JSON object: `start` ("now", "next_command_window" or an instant) and
/// `accept_stale_tracking`; an empty body plans from now.
pub async fn create(
    State(ctx): State<Context>,
    caller: Caller,
    deadline: Option<Extension<Deadline>>,
    Path(id): Path<String>,
    body: Bytes,
) -> Result<(StatusCode, Json<Plan>), ApiError> {
    let actor = caller.actor();
    let id = parse_id(&id, "formation")?;
    let request: MakePlan = if body.iter().all(u8::is_ascii_whitespace) {
        MakePlan::default()
    } else {
        parse_json(&body)?
    };
    let deadline = deadline.map(|Extension(Deadline(at))| at);
    let plan = plans::plan_formation_until(&ctx, id, request, &actor, deadline).await?;
    Ok((StatusCode::CREATED, Json(plan)))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListQuery {
    limit: Option<i64>,
}

pub async fn list(
    State(ctx): State<Context>,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<ListQuery>,
) -> Result<Json<Vec<PlanSummary>>, ApiError> {
    let id = parse_id(&id, "formation")?;
    Ok(Json(plans::list(&ctx, id, q.limit).await?))
}

pub async fn get_one(State(ctx): State<Context>, Path(id): Path<String>) -> Result<Json<Plan>, ApiError> {
    let id = parse_id(&id, "plan")?;
    Ok(Json(plans::get(&ctx, id).await?))
}

/// `POST /api/v1/formations/{id}/plan-preview`: the formation as the body edits it, planned from
/// its tracking now and not stored.
pub async fn preview_edit(
    State(ctx): State<Context>,
    deadline: Option<Extension<Deadline>>,
    Path(id): Path<String>,
    JsonBody(input): JsonBody<FormationInput>,
) -> Result<Json<PlanPreview>, ApiError> {
    let id = parse_id(&id, "formation")?;
    let deadline = deadline.map(|Extension(Deadline(at))| at);
    Ok(Json(formations::preview(&ctx, Some(id), input, deadline).await?))
}

/// `POST /api/v1/plan-preview`: a formation not created yet, planned from its satellites'
/// tracking now and not stored.
pub async fn preview_new(
    State(ctx): State<Context>,
    deadline: Option<Extension<Deadline>>,
    JsonBody(input): JsonBody<FormationInput>,
) -> Result<Json<PlanPreview>, ApiError> {
    let deadline = deadline.map(|Extension(Deadline(at))| at);
    Ok(Json(formations::preview(&ctx, None, input, deadline).await?))
}

/// `POST /api/v1/formations/{id}/slot-allocation`: which member of the formation as the body
/// edits it takes which of its targets so the maneuver ends soonest, planned from its tracking
/// now and not stored.
pub async fn slots_edit(
    State(ctx): State<Context>,
    deadline: Option<Extension<Deadline>>,
    Path(id): Path<String>,
    JsonBody(input): JsonBody<FormationInput>,
) -> Result<Json<SlotAllocationView>, ApiError> {
    let id = parse_id(&id, "formation")?;
    let deadline = deadline.map(|Extension(Deadline(at))| at);
    Ok(Json(
        formations::slot_allocation(&ctx, Some(id), input, deadline).await?,
    ))
}

/// `POST /api/v1/slot-allocation`: the same for a formation not created yet.
pub async fn slots_new(
    State(ctx): State<Context>,
    deadline: Option<Extension<Deadline>>,
    JsonBody(input): JsonBody<FormationInput>,
) -> Result<Json<SlotAllocationView>, ApiError> {
    let deadline = deadline.map(|Extension(Deadline(at))| at);
    Ok(Json(
        formations::slot_allocation(&ctx, None, input, deadline).await?,
    ))
}
