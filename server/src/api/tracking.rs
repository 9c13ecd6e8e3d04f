//! `POST /api/v1/tracking` (the format from `?format=` or the Content-Type) and
//! `GET /api/v1/satellites/{id}/states`.

use axum::Json;
use axum::body::Bytes;
use axum::extract::{Path, State};
use axum::http::{HeaderMap, header};
use serde::Deserialize;

use super::ApiError;
use super::extract::{Operator, QueryParams, instant, parse_id};
use crate::ingest::BodyFormat;
use crate::ops::tracking::{IngestReport, StateView};
use crate::ops::{Context, tracking};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IngestParams {
    /// tle, omm, omm-kvn, omm-xml, oem or gps (overrides the Content-Type).
    format: Option<String>,
    /// A label for where the data came from (stored with each record).
    source: Option<String>,
}

/// The format of an upload: `?format=` if given, else the Content-Type (for JSON, OMM when the
/// body has a MEAN_MOTION, else GPS states).
fn detect_format(params: &IngestParams, headers: &HeaderMap, body: &str) -> Result<BodyFormat, ApiError> {
    if let Some(f) = &params.format {
        return BodyFormat::from_name(f).ok_or_else(|| {
            ApiError::field(
                "format",
                format!("must be tle, omm, oem or gps, got {:?}", f.to_ascii_lowercase()),
            )
        });
    }
    let ct = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_ascii_lowercase();
    match ct.split(';').next().unwrap_or("").trim() {
        "text/plain" | "application/x-tle" | "text/x-tle" => Ok(BodyFormat::Tle),
        "application/x-ccsds-oem" | "text/x-ccsds-oem" | "application/ccsds-oem+kvn" => Ok(BodyFormat::Oem),
        "application/x-ccsds-omm" | "text/x-ccsds-omm" => Ok(BodyFormat::OmmKvn),
        "application/xml" | "text/xml" => Ok(BodyFormat::OmmXml),
        "application/json" => Ok(if body.to_ascii_uppercase().contains("MEAN_MOTION") {
            BodyFormat::OmmJson
        } else {
            BodyFormat::Gps
        }),
        "" => Err(ApiError::UnsupportedMediaType(
            "give a Content-Type (text/plain for TLE, application/json for OMM or GPS states, application/x-ccsds-oem for OEM) or ?format=".into(),
        )),
        other => Err(ApiError::UnsupportedMediaType(format!(
            "Content-Type {other:?} is not accepted; see ?format="
        ))),
    }
}

pub async fn ingest(
    State(ctx): State<Context>,
    operator: Operator,
    QueryParams(params): QueryParams<IngestParams>,
    headers: HeaderMap,
    body: Bytes,
) -> Result<Json<IngestReport>, ApiError> {
    let actor = operator.required()?;
    let text = String::from_utf8(body.to_vec())
        .map_err(|_| ApiError::BadRequest("the body must be UTF-8 text".into()))?;
    let format = detect_format(&params, &headers, &text)?;
    Ok(Json(
        tracking::ingest(&ctx, text, format, params.source, &actor).await?,
    ))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StatesParams {
    from: Option<String>,
    to: Option<String>,
}

pub async fn states(
    State(ctx): State<Context>,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<StatesParams>,
) -> Result<Json<Vec<StateView>>, ApiError> {
    let id = parse_id(&id, "satellite")?;
    let from = instant("from", q.from.as_deref())?;
    let to = instant("to", q.to.as_deref())?;
    Ok(Json(tracking::states(&ctx, id, from, to).await?))
}
