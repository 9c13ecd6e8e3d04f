//! `/api/v1/satellites`: create, list, get, update.

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use serde::{Deserialize, Serialize};

use super::{ApiError, AppState, JsonBody, parse_id};
use crate::ingest::tle::parse_alpha5;
use crate::storage::{Satellite, SatelliteFields};
use crate::time::{iso, now_us};

/// A satellite as clients write it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SatelliteInput {
    name: String,
    #[serde(default)]
    norad_id: Option<serde_json::Value>,
    #[serde(default)]
    cospar_id: Option<String>,
    mass_kg: f64,
    drag_coefficient: f64,
    area_high_m2: f64,
    area_low_m2: f64,
}

/// A satellite as the API shows it.
#[derive(Debug, Serialize)]
pub struct SatelliteView {
    id: i64,
    #[serde(flatten)]
    fields: SatelliteFields,
    created_at: String,
    updated_at: String,
}

impl From<Satellite> for SatelliteView {
    fn from(s: Satellite) -> Self {
        Self {
            id: s.id,
            created_at: iso(s.created_at_us),
            updated_at: iso(s.updated_at_us),
            fields: s.fields,
        }
    }
}

/// Parse a catalog number given as an integer, a digit string or a TLE Alpha-5 string.
pub fn norad_from_json(v: &serde_json::Value, field: &str) -> Result<i64, ApiError> {
    let n = match v {
        serde_json::Value::Number(n) => n.as_i64(),
        serde_json::Value::String(s) => {
            let t = s.trim();
            if t.chars().all(|c| c.is_ascii_digit()) {
                t.parse().ok()
            } else {
                parse_alpha5(t).ok()
            }
        }
        _ => None,
    };
    n.filter(|v| (1..=999_999_999).contains(v)).ok_or_else(|| {
        ApiError::field(
            field,
            "must be a catalog number 1..999999999, as an integer, digits or TLE Alpha-5 (A0000 = 100000)",
        )
    })
}

fn validate(input: SatelliteInput) -> Result<SatelliteFields, ApiError> {
    let name = input.name.trim().to_owned();
    if name.is_empty() || name.chars().count() > 64 {
        return Err(ApiError::field("name", "must be 1 to 64 characters"));
    }
    let norad_id = input
        .norad_id
        .as_ref()
        .filter(|v| !v.is_null())
        .map(|v| norad_from_json(v, "norad_id"))
        .transpose()?;
    let cospar_id = input
        .cospar_id
        .map(|c| c.trim().to_owned())
        .filter(|c| !c.is_empty());
    if let Some(c) = &cospar_id {
        let b = c.as_bytes();
        let ok = b.len() >= 9
            && b.len() <= 11
            && b[..4].iter().all(u8::is_ascii_digit)
            && b[4] == b'-'
            && b[5..8].iter().all(u8::is_ascii_digit)
            && b[8..].iter().all(u8::is_ascii_uppercase);
        if !ok {
            return Err(ApiError::field(
                "cospar_id",
                "must look like 2026-001A (year, launch number, piece)",
            ));
        }
    }
    for (field, v) in [
        ("mass_kg", input.mass_kg),
        ("drag_coefficient", input.drag_coefficient),
        ("area_high_m2", input.area_high_m2),
        ("area_low_m2", input.area_low_m2),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(ApiError::field(
                field,
                format!("must be a positive number, got {v}"),
            ));
        }
    }
    if input.area_low_m2 >= input.area_high_m2 {
        return Err(ApiError::field(
            "area_low_m2",
            "must be smaller than area_high_m2 (the low-drag attitude)",
        ));
    }
    Ok(SatelliteFields {
        name,
        norad_id,
        cospar_id,
        mass_kg: input.mass_kg,
        drag_coefficient: input.drag_coefficient,
        area_high_m2: input.area_high_m2,
        area_low_m2: input.area_low_m2,
    })
}

pub async fn create(
    State(state): State<AppState>,
    JsonBody(input): JsonBody<SatelliteInput>,
) -> Result<(StatusCode, Json<SatelliteView>), ApiError> {
    let fields = validate(input)?;
    let s = state.store.create_satellite(&fields, now_us()).await?;
    Ok((StatusCode::CREATED, Json(s.into())))
}

pub async fn list(State(state): State<AppState>) -> Result<Json<Vec<SatelliteView>>, ApiError> {
    Ok(Json(
        state
            .store
            .list_satellites()
            .await?
            .into_iter()
            .map(Into::into)
            .collect(),
    ))
}

pub async fn get_one(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<SatelliteView>, ApiError> {
    let id = parse_id(&id, "satellite")?;
    let s = state
        .store
        .get_satellite(id)
        .await?
        .ok_or_else(|| ApiError::NotFound(format!("satellite {id} does not exist")))?;
    Ok(Json(s.into()))
}

pub async fn update(
    State(state): State<AppState>,
    Path(id): Path<String>,
    JsonBody(input): JsonBody<SatelliteInput>,
) -> Result<Json<SatelliteView>, ApiError> {
    let id = parse_id(&id, "satellite")?;
    let fields = validate(input)?;
    Ok(Json(
        state.store.update_satellite(id, &fields, now_us()).await?.into(),
    ))
}
