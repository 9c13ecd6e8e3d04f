//! One error type for the API: RFC 9457 `application/problem+json` with a stable `type`, a human
//! `detail` and, for validation, the offending `field`. Internal causes are logged, never sent.

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use crate::storage::StoreError;

/// An API failure.
#[derive(Debug)]
pub enum ApiError {
    /// A field of the request is invalid.
    Validation {
        /// Offending field (JSON pointer-ish path or query parameter).
        field: String,
        /// What is wrong.
        detail: String,
    },
    /// The request as a whole cannot be read (malformed JSON, wrong content type).
    BadRequest(String),
    /// The resource does not exist.
    NotFound(String),
    /// A unique value is taken, or the resource's state does not allow the change.
    Conflict(String),
    /// The operator may not do this (approving their own plan, say).
    Forbidden(String),
    /// The route does not answer this method.
    MethodNotAllowed(String),
    /// The body's media type is not accepted here.
    UnsupportedMediaType(String),
    /// A target the physics cannot reach.
    Unprocessable {
        /// Offending field.
        field: String,
        /// Why, with the nearest feasible alternative.
        detail: String,
    },
    /// The planner is busy; retry later.
    Busy(String),
    /// Our fault; the cause is logged.
    Internal(String),
}

#[derive(Serialize)]
struct Problem<'a> {
    #[serde(rename = "type")]
    kind: String,
    title: &'a str,
    status: u16,
    detail: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    field: Option<&'a str>,
}

impl ApiError {
    /// A validation error naming the field.
    pub fn field(field: impl Into<String>, detail: impl Into<String>) -> Self {
        Self::Validation {
            field: field.into(),
            detail: detail.into(),
        }
    }

    /// The message an operator may see (job records): the detail, or for our own faults a fixed
    /// text (the cause is logged).
    #[must_use]
    pub fn public_message(&self) -> String {
        match self {
            Self::Validation { field, detail } | Self::Unprocessable { field, detail } => {
                format!("{field}: {detail}")
            }
            Self::BadRequest(d)
            | Self::NotFound(d)
            | Self::Conflict(d)
            | Self::Forbidden(d)
            | Self::MethodNotAllowed(d)
            | Self::Busy(d)
            | Self::UnsupportedMediaType(d) => d.clone(),
            Self::Internal(cause) => {
                tracing::error!(%cause, "internal error");
                "internal error; the cause is in the server's log".into()
            }
        }
    }

    fn parts(&self) -> (StatusCode, &'static str, &'static str) {
        match self {
            Self::Validation { .. } => (StatusCode::BAD_REQUEST, "validation", "Invalid request field"),
            Self::BadRequest(_) => (StatusCode::BAD_REQUEST, "bad-request", "Malformed request"),
            Self::NotFound(_) => (StatusCode::NOT_FOUND, "not-found", "Not found"),
            Self::Conflict(_) => (StatusCode::CONFLICT, "conflict", "Conflict"),
            Self::Forbidden(_) => (StatusCode::FORBIDDEN, "forbidden", "Forbidden"),
            Self::MethodNotAllowed(_) => (
                StatusCode::METHOD_NOT_ALLOWED,
                "method-not-allowed",
                "Method not allowed",
            ),
            Self::UnsupportedMediaType(_) => (
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "unsupported-media-type",
                "Unsupported media type",
            ),
            Self::Unprocessable { .. } => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "infeasible",
                "Infeasible request",
            ),
            Self::Busy(_) => (StatusCode::SERVICE_UNAVAILABLE, "busy", "Planner busy"),
            Self::Internal(_) => (StatusCode::INTERNAL_SERVER_ERROR, "internal", "Internal error"),
        }
    }
}

/// The problem `type` URI of a kind.
#[must_use]
pub fn problem_type(kind: &str) -> String {
    format!("urn:dragfleet:problem:{kind}")
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let (status, kind, title) = self.parts();
        let (detail, field) = match &self {
            Self::Validation { field, detail } | Self::Unprocessable { field, detail } => {
                (detail.as_str(), Some(field.as_str()))
            }
            Self::BadRequest(d)
            | Self::NotFound(d)
            | Self::Conflict(d)
            | Self::Forbidden(d)
            | Self::MethodNotAllowed(d)
            | Self::Busy(d)
            | Self::UnsupportedMediaType(d) => (d.as_str(), None),
            Self::Internal(cause) => {
                tracing::error!(%cause, "internal error");
                (
                    "the server failed to complete the request; the cause is in its log",
                    None,
                )
            }
        };
        let body = Problem {
            kind: problem_type(kind),
            title,
            status: status.as_u16(),
            detail,
            field,
        };
        let mut resp = (status, axum::Json(body)).into_response();
        resp.headers_mut().insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/problem+json"),
        );
        resp
    }
}

impl From<StoreError> for ApiError {
    fn from(e: StoreError) -> Self {
        match e {
            StoreError::Conflict(d) => Self::Conflict(d),
            StoreError::NotFound(d) => Self::NotFound(d),
            StoreError::Rejected(d) => Self::Conflict(d),
            other => Self::Internal(other.to_string()),
        }
    }
}

impl From<axum::extract::rejection::JsonRejection> for ApiError {
    fn from(e: axum::extract::rejection::JsonRejection) -> Self {
        use axum::extract::rejection::JsonRejection as J;
        match e {
            J::MissingJsonContentType(_) => {
                Self::UnsupportedMediaType("expected Content-Type: application/json".into())
            }
            J::JsonDataError(d) => {
                let text = d.body_text();
                // serde names the field in backquotes: "missing field `mass_kg`", "unknown field `x`".
                match text.split('`').nth(1) {
                    Some(field) if text.contains("field `") => Self::Validation {
                        field: field.to_owned(),
                        detail: text.clone(),
                    },
                    _ => Self::BadRequest(text),
                }
            }
            J::JsonSyntaxError(d) => Self::BadRequest(d.body_text()),
            other => Self::BadRequest(other.body_text()),
        }
    }
}

impl From<axum::extract::rejection::QueryRejection> for ApiError {
    fn from(e: axum::extract::rejection::QueryRejection) -> Self {
        Self::BadRequest(e.body_text())
    }
}

impl From<axum::extract::rejection::PathRejection> for ApiError {
    fn from(e: axum::extract::rejection::PathRejection) -> Self {
        Self::BadRequest(e.body_text())
    }
}
