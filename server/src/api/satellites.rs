//! `/api/v1/satellites`.

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;

use super::ApiError;
use super::auth::Caller;
use super::extract::{JsonBody, parse_id};
use crate::model::satellite::{Satellite, SatelliteInput};
use crate::ops::{Context, satellites};

pub async fn create(
    State(ctx): State<Context>,
    caller: Caller,
    JsonBody(input): JsonBody<SatelliteInput>,
) -> Result<(StatusCode, Json<Satellite>), ApiError> {
    let actor = caller.actor();
    Ok((
        StatusCode::CREATED,
        Json(satellites::create(&ctx, input, &actor).await?),
    ))
}

pub async fn list(State(ctx): State<Context>) -> Result<Json<Vec<Satellite>>, ApiError> {
    Ok(Json(satellites::list(&ctx).await?))
}

pub async fn get_one(
    State(ctx): State<Context>,
    Path(id): Path<String>,
) -> Result<Json<Satellite>, ApiError> {
    let id = parse_id(&id, "satellite")?;
    Ok(Json(satellites::get(&ctx, id).await?))
}

pub async fn update(
    State(ctx): State<Context>,
    caller: Caller,
    Path(id): Path<String>,
    JsonBody(input): JsonBody<SatelliteInput>,
) -> Result<Json<Satellite>, ApiError> {
    let actor = caller.actor();
    let id = parse_id(&id, "satellite")?;
    Ok(Json(satellites::update(&ctx, id, input, &actor).await?))
}
