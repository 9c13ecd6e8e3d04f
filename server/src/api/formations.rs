//! `/api/v1/formations`: create, list, get, change, and the relative state now.

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;

use super::ApiError;
use super::auth::Caller;
use super::extract::{JsonBody, parse_id};
use crate::model::formation::FormationInput;
use crate::ops::formations::{FormationState, FormationView};
use crate::ops::{Context, formations};

pub async fn create(
    State(ctx): State<Context>,
    caller: Caller,
    JsonBody(input): JsonBody<FormationInput>,
) -> Result<(StatusCode, Json<FormationView>), ApiError> {
    let actor = caller.actor();
    Ok((
        StatusCode::CREATED,
        Json(formations::create(&ctx, input, &actor).await?),
    ))
}

pub async fn list(State(ctx): State<Context>) -> Result<Json<Vec<FormationView>>, ApiError> {
    Ok(Json(formations::list(&ctx).await?))
}

pub async fn get_one(
    State(ctx): State<Context>,
    Path(id): Path<String>,
) -> Result<Json<FormationView>, ApiError> {
    let id = parse_id(&id, "formation")?;
    Ok(Json(formations::get(&ctx, id).await?))
}

pub async fn update(
    State(ctx): State<Context>,
    caller: Caller,
    Path(id): Path<String>,
    JsonBody(input): JsonBody<FormationInput>,
) -> Result<Json<FormationView>, ApiError> {
    let actor = caller.actor();
    let id = parse_id(&id, "formation")?;
    Ok(Json(formations::update(&ctx, id, input, &actor).await?))
}

pub async fn state(
    State(ctx): State<Context>,
    Path(id): Path<String>,
) -> Result<Json<FormationState>, ApiError> {
    let id = parse_id(&id, "formation")?;
    Ok(Json(formations::state(&ctx, id).await?))
}
