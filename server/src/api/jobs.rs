//! `/api/v1/jobs`: the jobs, and queueing one by hand.

use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use serde::Deserialize;

use super::ApiError;
use super::auth::Caller;
use super::extract::{JsonBody, QueryParams};
use crate::model::job::{Job, JobKind};
use crate::ops::{Context, jobs};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JobsQuery {
    formation_id: Option<i64>,
    limit: Option<i64>,
}

pub async fn list(
    State(ctx): State<Context>,
    QueryParams(q): QueryParams<JobsQuery>,
) -> Result<Json<Vec<Job>>, ApiError> {
    Ok(Json(jobs::list(&ctx, q.formation_id, q.limit).await?))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QueueInput {
    formation_id: i64,
    kind: String,
}

/// Queue a re-plan or a command plan now (reason `manual`).
pub async fn queue(
    State(ctx): State<Context>,
    caller: Caller,
    JsonBody(input): JsonBody<QueueInput>,
) -> Result<(StatusCode, Json<Job>), ApiError> {
    let actor = caller.actor();
    let kind: JobKind = input
        .kind
        .parse()
        .map_err(|_| ApiError::field("kind", "must be replan or command_plan"))?;
    let job = jobs::queue(&ctx, input.formation_id, kind, &actor).await?;
    Ok((StatusCode::ACCEPTED, Json(job)))
}
