//! Alarms: `GET /api/v1/alarms` lists the active ones (the dashboard's banner polls it);
//! `POST /api/v1/alarms/{key}/acknowledge` records an operator's acknowledgement of the current
//! occurrence of one, in the audit log.

use axum::Json;
use axum::body::Bytes;
use axum::extract::{Path, State};

use super::ApiError;
use super::auth::Caller;
use super::extract::parse_json;
use crate::ops::alarms::{AcknowledgeInput, Alarm, AlarmList};
use crate::ops::{Context, alarms};

pub async fn list(State(ctx): State<Context>) -> Result<Json<AlarmList>, ApiError> {
    Ok(Json(alarms::list(&ctx).await?))
}

/// The body, if any, is a JSON object with an optional `comment`; an empty body acknowledges
/// without one.
pub async fn acknowledge(
    State(ctx): State<Context>,
    caller: Caller,
    Path(key): Path<String>,
    body: Bytes,
) -> Result<Json<Alarm>, ApiError> {
    let actor = caller.actor();
    let input: AcknowledgeInput = if body.iter().all(u8::is_ascii_whitespace) {
        AcknowledgeInput::default()
    } else {
        parse_json(&body)?
    };
    Ok(Json(alarms::acknowledge(&ctx, &key, input, &actor).await?))
}
