//! `POST /api/v1/tracking` (the format from `?format=` or the Content-Type) and
//! `GET /api/v1/satellites/{id}/states`.

use axum::Json;
use axum::body::Bytes;
use axum::extract::{Path, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Deserialize;

use super::ApiError;
use super::auth::Caller;
use super::error::problem_type;
use super::extract::{JsonBody, QueryParams, instant, parse_id};
use crate::ingest::BodyFormat;
use crate::ops::tracking::{IngestReport, QuarantineInput, StateView};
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
    caller: Caller,
    QueryParams(params): QueryParams<IngestParams>,
    headers: HeaderMap,
    body: Bytes,
) -> Result<Response, ApiError> {
    let actor = caller.actor();
    let text = String::from_utf8(body.to_vec())
        .map_err(|_| ApiError::BadRequest("the body must be UTF-8 text".into()))?;
    let format = detect_format(&params, &headers, &text)?;
    let report = tracking::ingest(&ctx, text, format, params.source, &actor).await?;
    if report.nothing_read() {
        return Ok(nothing_read(report));
    }
    Ok(Json(report).into_response())
}

/// An upload of which nothing could be read or stored: 422, an RFC 9457 problem with the
/// per-record report inside (`report`). A batch with some good records stays 200.
fn nothing_read(report: IngestReport) -> Response {
    #[derive(serde::Serialize)]
    struct NothingRead {
        #[serde(rename = "type")]
        kind: String,
        title: &'static str,
        status: u16,
        detail: String,
        field: &'static str,
        report: IngestReport,
    }
    let status = StatusCode::UNPROCESSABLE_ENTITY;
    let body = NothingRead {
        kind: problem_type("no-records"),
        title: "Nothing could be read",
        status: status.as_u16(),
        detail: format!(
            "none of the {} record(s) in the {} upload could be stored; each one's reason is in report.records",
            report.records.len(),
            report.format
        ),
        field: "body",
        report,
    };
    let mut resp = (status, Json(body)).into_response();
    resp.headers_mut().insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("application/problem+json"),
    );
    resp
}

pub async fn quarantine(
    State(ctx): State<Context>,
    caller: Caller,
    Path(id): Path<String>,
    JsonBody(input): JsonBody<QuarantineInput>,
) -> Result<Json<StateView>, ApiError> {
    let actor = caller.actor();
    let id = parse_id(&id, "tracking record")?;
    Ok(Json(tracking::quarantine(&ctx, id, input, &actor).await?))
}

pub async fn release(
    State(ctx): State<Context>,
    caller: Caller,
    Path(id): Path<String>,
) -> Result<Json<StateView>, ApiError> {
    let actor = caller.actor();
    let id = parse_id(&id, "tracking record")?;
    Ok(Json(tracking::release(&ctx, id, &actor).await?))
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
) -> Result<Response, ApiError> {
    let id = parse_id(&id, "satellite")?;
    let from = instant("from", q.from.as_deref())?;
    let to = instant("to", q.to.as_deref())?;
    let json = tracking::states_json(&ctx, id, from, to).await?;
    Ok((
        [(header::CONTENT_TYPE, HeaderValue::from_static("application/json"))],
        json,
    )
        .into_response())
}
