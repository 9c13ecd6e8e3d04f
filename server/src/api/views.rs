//! `GET /api/v1/fleet`, `GET /api/v1/fleet/commands` (the week view) and
//! `GET /api/v1/formations/{id}/history`.

use axum::Json;
use axum::extract::{Path, State};
use serde::Deserialize;

use super::ApiError;
use super::extract::{QueryParams, instant, parse_id};
use crate::ops::views::{FleetEntry, FleetWeek, History};
use crate::ops::{Context, views};

pub async fn fleet(State(ctx): State<Context>) -> Result<Json<Vec<FleetEntry>>, ApiError> {
    Ok(Json(views::fleet(&ctx).await?))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpanQuery {
    from: Option<String>,
    to: Option<String>,
}

pub async fn fleet_commands(
    State(ctx): State<Context>,
    QueryParams(q): QueryParams<SpanQuery>,
) -> Result<Json<FleetWeek>, ApiError> {
    let from = instant("from", q.from.as_deref())?;
    let to = instant("to", q.to.as_deref())?;
    Ok(Json(views::fleet_week(&ctx, from, to).await?))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HistoryQuery {
    from: Option<String>,
    to: Option<String>,
}

pub async fn history(
    State(ctx): State<Context>,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<HistoryQuery>,
) -> Result<Json<History>, ApiError> {
    let id = parse_id(&id, "formation")?;
    let from = instant("from", q.from.as_deref())?;
    let to = instant("to", q.to.as_deref())?;
    Ok(Json(views::history(&ctx, id, from, to).await?))
}
