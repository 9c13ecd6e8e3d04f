//! Command plans: draft, read, approve, export (JSON, CSV, Open MCT) and re-download.

use axum::Json;
use axum::body::Bytes;
use axum::extract::{Path, State};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Deserialize;

use super::ApiError;
use super::auth::Caller;
use super::extract::{QueryParams, parse_id, parse_json};
use crate::model::command_plan::CommandPlan;
use crate::ops::command_plans::{CommandPlanRequest, ExportFile, ExportFormat};
use crate::ops::{Context, command_plans};

/// `POST /api/v1/formations/{id}/command-plans`: a draft from the latest (or a named) plan; the
/// body is optional.
pub async fn create(
    State(ctx): State<Context>,
    caller: Caller,
    Path(id): Path<String>,
    body: Bytes,
) -> Result<(StatusCode, Json<CommandPlan>), ApiError> {
    let actor = caller.actor();
    let id = parse_id(&id, "formation")?;
    let request: CommandPlanRequest = if body.iter().all(u8::is_ascii_whitespace) {
        CommandPlanRequest::default()
    } else {
        parse_json(&body)?
    };
    let cp = command_plans::create(&ctx, id, request, &actor).await?;
    Ok((StatusCode::CREATED, Json(cp)))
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
) -> Result<Json<Vec<CommandPlan>>, ApiError> {
    let id = parse_id(&id, "formation")?;
    Ok(Json(command_plans::list(&ctx, id, q.limit).await?))
}

pub async fn get_one(
    State(ctx): State<Context>,
    Path(id): Path<String>,
) -> Result<Json<CommandPlan>, ApiError> {
    let id = parse_id(&id, "command plan")?;
    Ok(Json(command_plans::get(&ctx, id).await?))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ApproveQuery {
    demo: Option<String>,
}

/// By an operator other than its creator; `?demo=true` marks the demo operator's approval (demo
/// mode only).
pub async fn approve(
    State(ctx): State<Context>,
    caller: Caller,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<ApproveQuery>,
) -> Result<Json<CommandPlan>, ApiError> {
    let actor = caller.actor();
    let demo = match q.demo.as_deref() {
        None | Some("false") => false,
        Some("true") => true,
        Some(_) => return Err(ApiError::field("demo", "must be true or false")),
    };
    let id = parse_id(&id, "command plan")?;
    Ok(Json(command_plans::approve_as(&ctx, id, &actor, demo).await?))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExportQuery {
    format: Option<String>,
}

fn format_of(q: &ExportQuery) -> Result<ExportFormat, ApiError> {
    q.format.as_deref().unwrap_or("json").parse().map_err(|_| {
        ApiError::field(
            "format",
            format!(
                "{:?} is not a format: json, csv or openmct",
                q.format.as_deref().unwrap_or("")
            ),
        )
    })
}

fn file(f: ExportFile) -> Response {
    let mut resp = (StatusCode::OK, f.body).into_response();
    let h = resp.headers_mut();
    h.insert(header::CONTENT_TYPE, HeaderValue::from_static(f.content_type));
    if let Ok(v) = HeaderValue::from_str(&format!("attachment; filename=\"{}\"", f.filename)) {
        h.insert(header::CONTENT_DISPOSITION, v);
    }
    resp
}

/// `POST …/export?format=`: record the export (uplink) of an approved plan and return the file.
pub async fn export(
    State(ctx): State<Context>,
    caller: Caller,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<ExportQuery>,
) -> Result<Response, ApiError> {
    let actor = caller.actor();
    let format = format_of(&q)?;
    let id = parse_id(&id, "command plan")?;
    Ok(file(command_plans::export(&ctx, id, &actor, format).await?))
}

/// `GET …/export?format=`: the file of a plan already exported.
pub async fn download(
    State(ctx): State<Context>,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<ExportQuery>,
) -> Result<Response, ApiError> {
    let format = format_of(&q)?;
    let id = parse_id(&id, "command plan")?;
    Ok(file(command_plans::download(&ctx, id, format).await?))
}
