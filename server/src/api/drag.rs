//! `/api/v1/satellites/{id}/drag-estimates`: a satellite's drag-factor estimates (GET, by epoch,
//! the newest last) and a new one from its tracking now (POST).

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use serde::Deserialize;

use super::ApiError;
use super::auth::Caller;
use super::extract::{QueryParams, parse_id};
use crate::model::drag::DragEstimateRecord;
use crate::ops::{Context, drag};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListParams {
    limit: Option<i64>,
}

pub async fn list(
    State(ctx): State<Context>,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<ListParams>,
) -> Result<Json<Vec<DragEstimateRecord>>, ApiError> {
    let id = parse_id(&id, "satellite")?;
    Ok(Json(drag::list(&ctx, id, q.limit).await?))
}

pub async fn create(
    State(ctx): State<Context>,
    caller: Caller,
    Path(id): Path<String>,
) -> Result<(StatusCode, Json<DragEstimateRecord>), ApiError> {
    let actor = caller.actor();
    let id = parse_id(&id, "satellite")?;
    let (estimate, stored) = drag::estimate_once(&ctx, id, &actor).await?;
    let status = if stored {
        StatusCode::CREATED
    } else {
        StatusCode::OK
    };
    Ok((status, Json(estimate)))
}
