//! `POST /api/v1/tracking` (TLE/3LE, OMM JSON, OEM KVN, GPS JSON) and
//! `GET /api/v1/satellites/{id}/states`.

use std::collections::HashMap;
use std::sync::atomic::Ordering;

use axum::Json;
use axum::body::Bytes;
use axum::extract::{Path, State};
use axum::http::{HeaderMap, header};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use super::{ApiError, AppState, QueryParams, parse_id};
use crate::ingest::{self, ParsedRecord, RecordError};
use crate::storage::{InsertOutcome, NewTrackingRecord, StoredMeanElements};
use crate::time::{iso, now_us, parse_iso_us};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IngestParams {
    /// tle, omm, oem or gps (overrides the Content-Type).
    format: Option<String>,
    /// A label for where the data came from (stored with each record).
    source: Option<String>,
}

#[derive(Debug, Serialize)]
pub struct RecordReport {
    index: usize,
    line: usize,
    status: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    satellite_id: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    record_id: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    epoch: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<RecordError>,
}

#[derive(Debug, Serialize)]
pub struct IngestReport {
    format: &'static str,
    accepted: usize,
    duplicate: usize,
    rejected: usize,
    records: Vec<RecordReport>,
}

fn detect_format(params: &IngestParams, headers: &HeaderMap, body: &str) -> Result<&'static str, ApiError> {
    if let Some(f) = &params.format {
        return match f.to_ascii_lowercase().as_str() {
            "tle" | "3le" => Ok("tle"),
            "omm" | "omm-json" => Ok("omm"),
            "omm-kvn" => Ok("omm-kvn"),
            "omm-xml" => Ok("omm-xml"),
            "oem" | "oem-kvn" => Ok("oem"),
            "gps" | "gps-json" => Ok("gps"),
            other => Err(ApiError::field(
                "format",
                format!("must be tle, omm, oem or gps, got {other:?}"),
            )),
        };
    }
    let ct = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_ascii_lowercase();
    let base = ct.split(';').next().unwrap_or("").trim();
    match base {
        "text/plain" | "application/x-tle" | "text/x-tle" => Ok("tle"),
        "application/x-ccsds-oem" | "text/x-ccsds-oem" | "application/ccsds-oem+kvn" => Ok("oem"),
        "application/x-ccsds-omm" | "text/x-ccsds-omm" => Ok("omm-kvn"),
        "application/xml" | "text/xml" => Ok("omm-xml"),
        "application/json" => Ok(if body.to_ascii_uppercase().contains("MEAN_MOTION") { "omm" } else { "gps" }),
        "" => Err(ApiError::UnsupportedMediaType(
            "give a Content-Type (text/plain for TLE, application/json for OMM or GPS states, application/x-ccsds-oem for OEM) or ?format=".into(),
        )),
        other => Err(ApiError::UnsupportedMediaType(format!("Content-Type {other:?} is not accepted; see ?format="))),
    }
}

pub async fn ingest(
    State(state): State<AppState>,
    QueryParams(params): QueryParams<IngestParams>,
    headers: HeaderMap,
    body: Bytes,
) -> Result<Json<IngestReport>, ApiError> {
    let text = String::from_utf8(body.to_vec())
        .map_err(|_| ApiError::BadRequest("the body must be UTF-8 text".into()))?;
    let format = detect_format(&params, &headers, &text)?;
    let source = params.source.clone().filter(|s| !s.trim().is_empty());
    // Parsing, SGP4 and the mean-element averaging are CPU work: off the async runtime.
    let parsed = tokio::task::spawn_blocking(move || {
        let recs = match format {
            "tle" => ingest::tle::parse_tle_text(&text),
            "omm" => ingest::parse_omm_json(&text),
            "omm-kvn" => ingest::parse_omm_kvn(&text),
            "omm-xml" => ingest::parse_omm_xml(&text),
            "oem" => ingest::oem::parse_oem_kvn(&text),
            _ => ingest::parse_gps_json(&text),
        };
        recs.into_iter()
            .map(|r| r.and_then(|p| ingest::mean_of(&p).map(|m| (p, m))))
            .collect::<Vec<Result<(ParsedRecord, StoredMeanElements), RecordError>>>()
    })
    .await
    .map_err(|e| ApiError::Internal(format!("ingest worker: {e}")))?;
    if parsed.is_empty() {
        return Err(ApiError::field("body", format!("no {format} records found")));
    }

    // Match records to satellites by catalog number, then by name.
    let mut by_norad: HashMap<i64, Option<i64>> = HashMap::new();
    let mut by_name: HashMap<String, Option<i64>> = HashMap::new();
    let mut reports = Vec::with_capacity(parsed.len());
    let mut to_insert = Vec::new();
    let mut slots = Vec::new();
    for (index, r) in parsed.into_iter().enumerate() {
        let (p, mean) = match r {
            Ok(v) => v,
            Err(error) => {
                reports.push(RecordReport {
                    index,
                    line: error.line,
                    status: "rejected",
                    satellite_id: None,
                    record_id: None,
                    epoch: None,
                    error: Some(error),
                });
                continue;
            }
        };
        let mut sat = None;
        if let Some(c) = p.catalog {
            sat = match by_norad.get(&c) {
                Some(v) => *v,
                None => {
                    let v = state.store.satellite_by_norad(c).await?.map(|s| s.id);
                    by_norad.insert(c, v);
                    v
                }
            };
        }
        if sat.is_none()
            && let Some(n) = &p.name
        {
            sat = match by_name.get(n) {
                Some(v) => *v,
                None => {
                    let v = state.store.satellite_by_name(n).await?.map(|s| s.id);
                    by_name.insert(n.clone(), v);
                    v
                }
            };
        }
        let Some(satellite_id) = sat else {
            let what = match (p.catalog, &p.name) {
                (Some(c), Some(n)) => format!("catalog number {c} or name {n:?}"),
                (Some(c), None) => format!("catalog number {c}"),
                (None, Some(n)) => format!("name {n:?}"),
                (None, None) => "no identity".into(),
            };
            reports.push(RecordReport {
                index,
                line: p.line,
                status: "rejected",
                satellite_id: None,
                record_id: None,
                epoch: Some(iso(p.epoch_us)),
                error: Some(RecordError {
                    line: p.line,
                    column: None,
                    field: Some("satellite".into()),
                    message: format!("no satellite with {what}; create it first"),
                }),
            });
            continue;
        };
        let raw_sha256 = format!(
            "{:x}",
            Sha256::digest(format!("{}\n{}", p.format, p.raw).as_bytes())
        );
        slots.push(reports.len());
        reports.push(RecordReport {
            index,
            line: p.line,
            status: "accepted",
            satellite_id: Some(satellite_id),
            record_id: None,
            epoch: Some(iso(p.epoch_us)),
            error: None,
        });
        to_insert.push(NewTrackingRecord {
            satellite_id,
            format: p.format.to_owned(),
            source: source.clone(),
            raw: p.raw,
            raw_sha256,
            epoch_us: p.epoch_us,
            frame: p.frame,
            mean,
        });
    }
    let outcomes = if to_insert.is_empty() {
        Vec::new()
    } else {
        state.store.insert_tracking(&to_insert, now_us()).await?
    };
    for (slot, outcome) in slots.into_iter().zip(outcomes) {
        let rep = &mut reports[slot];
        match outcome {
            InsertOutcome::Inserted(id) => rep.record_id = Some(id),
            InsertOutcome::Duplicate(id) => {
                rep.record_id = Some(id);
                rep.status = "duplicate";
            }
        }
    }
    // New tracking may depart from a plan's prediction.
    let touched: std::collections::BTreeSet<i64> = reports
        .iter()
        .filter(|r| r.status == "accepted")
        .filter_map(|r| r.satellite_id)
        .collect();
    if !touched.is_empty() {
        super::drift::check_after_ingest(&state, &touched).await;
    }
    let count = |s: &str| reports.iter().filter(|r| r.status == s).count();
    let (accepted, duplicate, rejected) = (count("accepted"), count("duplicate"), count("rejected"));
    state
        .metrics
        .ingested_records
        .fetch_add(accepted as u64, Ordering::Relaxed);
    state
        .metrics
        .rejected_records
        .fetch_add(rejected as u64, Ordering::Relaxed);
    Ok(Json(IngestReport {
        format,
        accepted,
        duplicate,
        rejected,
        records: reports,
    }))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StatesParams {
    from: Option<String>,
    to: Option<String>,
}

#[derive(Debug, Serialize)]
pub struct MeanElementsView {
    pub a_m: f64,
    pub altitude_km: f64,
    pub e: f64,
    pub inclination_deg: f64,
    pub raan_deg: f64,
    pub arg_latitude_deg: f64,
}

impl From<StoredMeanElements> for MeanElementsView {
    fn from(m: StoredMeanElements) -> Self {
        Self {
            a_m: m.a_m,
            altitude_km: (m.a_m - flight_dynamics::constants::R_EARTH_M) / 1e3,
            e: m.e,
            inclination_deg: m.i_rad.to_degrees(),
            raan_deg: m.raan_rad.to_degrees(),
            arg_latitude_deg: m.theta_rad.to_degrees(),
        }
    }
}

#[derive(Debug, Serialize)]
pub struct StateView {
    record_id: i64,
    epoch: String,
    format: String,
    frame: String,
    source: Option<String>,
    received_at: String,
    mean_elements: MeanElementsView,
}

pub async fn states(
    State(state): State<AppState>,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<StatesParams>,
) -> Result<Json<Vec<StateView>>, ApiError> {
    let id = parse_id(&id, "satellite")?;
    state
        .store
        .get_satellite(id)
        .await?
        .ok_or_else(|| ApiError::NotFound(format!("satellite {id} does not exist")))?;
    let from = q
        .from
        .as_deref()
        .map(parse_iso_us)
        .transpose()
        .map_err(|e| ApiError::field("from", e))?
        .unwrap_or(i64::MIN);
    let to =
        q.to.as_deref()
            .map(parse_iso_us)
            .transpose()
            .map_err(|e| ApiError::field("to", e))?
            .unwrap_or(i64::MAX);
    if from > to {
        return Err(ApiError::field("from", "must not be after to"));
    }
    let rows = state.store.tracking_between(id, from, to).await?;
    Ok(Json(
        rows.into_iter()
            .map(|r| StateView {
                record_id: r.id,
                epoch: iso(r.record.epoch_us),
                format: r.record.format,
                frame: r.record.frame,
                source: r.record.source,
                received_at: iso(r.received_at_us),
                mean_elements: r.record.mean.into(),
            })
            .collect(),
    ))
}
