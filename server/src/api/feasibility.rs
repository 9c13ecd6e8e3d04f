//! `GET /api/v1/feasibility?altitude_km=&inclination_deg=[&target…]`.

use axum::Json;

use super::ApiError;
use super::extract::QueryParams;
use crate::ops::feasibility::{Feasibility, FeasibilityRequest, feasibility as evaluate};

pub async fn feasibility(
    QueryParams(q): QueryParams<FeasibilityRequest>,
) -> Result<Json<Feasibility>, ApiError> {
    Ok(Json(evaluate(&q)?))
}
