//! `GET /api/v1/audit`.

use axum::Json;
use axum::extract::State;
use serde::Deserialize;

use super::ApiError;
use super::extract::QueryParams;
use crate::model::audit::{AuditEntry, SubjectKind};
use crate::ops::{Context, audit};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AuditQuery {
    subject_kind: Option<String>,
    subject_id: Option<i64>,
    limit: Option<i64>,
}

pub async fn list(
    State(ctx): State<Context>,
    QueryParams(q): QueryParams<AuditQuery>,
) -> Result<Json<Vec<AuditEntry>>, ApiError> {
    let kind = q
        .subject_kind
        .as_deref()
        .map(str::parse::<SubjectKind>)
        .transpose()
        .map_err(|_| ApiError::field("subject_kind", "must be command_plan, plan or formation"))?;
    Ok(Json(audit::list(&ctx, kind, q.subject_id, q.limit).await?))
}
