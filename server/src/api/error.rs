//! The API's one error: RFC 9457 `application/problem+json` with a stable `type`, a human
//! `detail` and, for validation, the offending `field`. Operation errors map here and nowhere
//! else; internal causes are logged, never sent.

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use crate::model::Invalid;
use crate::ops::OpsError;

/// Seconds a client waits before retrying a busy planner.
const RETRY_AFTER_S: &str = "10";

/// An API failure.
#[derive(Debug)]
pub enum ApiError {
    /// An operation refused or failed.
    Ops(OpsError),
    /// The request as a whole cannot be read (malformed JSON, a bad path or query).
    BadRequest(String),
    /// The route does not answer this method.
    MethodNotAllowed(String),
    /// The body's media type is not accepted here.
    UnsupportedMediaType(String),
    /// The body is larger than the server accepts.
    PayloadTooLarge,
    /// The client sent more requests than its rate limit allows; retry after this many seconds.
    TooManyRequests {
        /// Seconds until the client's next request is accepted.
        retry_after_s: u64,
    },
    /// The request was not answered within the server's deadline (`request_timeout_s`).
    Timeout,
    /// The Host header names a host this server does not serve (`allowed_hosts`): a DNS
    /// rebinding attempt, or a missing entry in the configuration.
    MisdirectedHost,
    /// A browser request carrying the session cookie came from another origin (CSRF).
    CrossOrigin,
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

/// The problem `type` URI of a kind.
#[must_use]
pub fn problem_type(kind: &str) -> String {
    format!("urn:dragfleet:problem:{kind}")
}

impl ApiError {
    /// A validation error naming the field.
    pub fn field(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self::Ops(OpsError::invalid(field, reason))
    }

    /// (status, problem kind, title, detail, field).
    fn parts(&self) -> (StatusCode, &'static str, &'static str, &str, Option<&str>) {
        match self {
            Self::Ops(e) => match e {
                OpsError::Invalid { field, reason } => (
                    StatusCode::BAD_REQUEST,
                    "validation",
                    "Invalid request field",
                    reason,
                    Some(field),
                ),
                OpsError::Unprocessable { field, reason } => (
                    StatusCode::UNPROCESSABLE_ENTITY,
                    "infeasible",
                    "Infeasible request",
                    reason,
                    Some(field),
                ),
                OpsError::NotFound(d) => (StatusCode::NOT_FOUND, "not-found", "Not found", d, None),
                OpsError::Conflict(d) => (StatusCode::CONFLICT, "conflict", "Conflict", d, None),
                OpsError::Forbidden(d) => (StatusCode::FORBIDDEN, "forbidden", "Forbidden", d, None),
                OpsError::Unauthenticated(d) => (
                    StatusCode::UNAUTHORIZED,
                    "unauthenticated",
                    "Unauthenticated",
                    d,
                    None,
                ),
                OpsError::Busy(d) => (StatusCode::SERVICE_UNAVAILABLE, "busy", "Planner busy", d, None),
                OpsError::OutOfTime(d) => (
                    StatusCode::SERVICE_UNAVAILABLE,
                    "timeout",
                    "Request timed out",
                    d,
                    None,
                ),
                OpsError::Internal(_) => (
                    StatusCode::INTERNAL_SERVER_ERROR,
                    "internal",
                    "Internal error",
                    "the server failed to complete the request; the cause is in its log",
                    None,
                ),
            },
            Self::BadRequest(d) => (
                StatusCode::BAD_REQUEST,
                "bad-request",
                "Malformed request",
                d,
                None,
            ),
            Self::MethodNotAllowed(d) => (
                StatusCode::METHOD_NOT_ALLOWED,
                "method-not-allowed",
                "Method not allowed",
                d,
                None,
            ),
            Self::UnsupportedMediaType(d) => (
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "unsupported-media-type",
                "Unsupported media type",
                d,
                None,
            ),
            Self::PayloadTooLarge => (
                StatusCode::PAYLOAD_TOO_LARGE,
                "payload-too-large",
                "Payload too large",
                "the request body exceeds the server's limit (max_body_bytes)",
                None,
            ),
            Self::TooManyRequests { .. } => (
                StatusCode::TOO_MANY_REQUESTS,
                "rate-limited",
                "Too many requests",
                "this client sent more requests than the server's rate limit allows (rate_limit_per_s, rate_limit_burst); retry after the seconds in Retry-After",
                None,
            ),
            Self::Timeout => (
                StatusCode::SERVICE_UNAVAILABLE,
                "timeout",
                "Request timed out",
                "the request was not answered within the server's deadline (request_timeout_s); retry later",
                None,
            ),
            Self::MisdirectedHost => (
                StatusCode::MISDIRECTED_REQUEST,
                "misdirected-host",
                "Host not served",
                "the Host header names a host this server does not serve (allowed_hosts)",
                Some("Host"),
            ),
            Self::CrossOrigin => (
                StatusCode::FORBIDDEN,
                "cross-origin",
                "Cross-origin request refused",
                "a request signed in with the session cookie must come from the dashboard's own origin (Origin header)",
                Some("Origin"),
            ),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        if let Self::Ops(OpsError::Internal(cause)) = &self {
            tracing::error!(%cause, "internal error");
        }
        let retry_after = match &self {
            Self::TooManyRequests { retry_after_s } => Some(retry_after_s.to_string()),
            _ => None,
        };
        let (status, kind, title, detail, field) = self.parts();
        let body = Problem {
            kind: problem_type(kind),
            title,
            status: status.as_u16(),
            detail,
            field,
        };
        let mut resp = (status, axum::Json(body)).into_response();
        let h = resp.headers_mut();
        h.insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/problem+json"),
        );
        if status == StatusCode::UNAUTHORIZED {
            h.insert(
                header::WWW_AUTHENTICATE,
                HeaderValue::from_static("Bearer realm=\"dragfleet\""),
            );
        }
        if status == StatusCode::SERVICE_UNAVAILABLE {
            h.insert(header::RETRY_AFTER, HeaderValue::from_static(RETRY_AFTER_S));
        }
        if let Some(v) = retry_after.and_then(|v| HeaderValue::from_str(&v).ok()) {
            h.insert(header::RETRY_AFTER, v);
        }
        resp
    }
}

impl From<OpsError> for ApiError {
    fn from(e: OpsError) -> Self {
        match e {
            // The same answer as the deadline's own, whichever notices first.
            OpsError::OutOfTime(_) => Self::Timeout,
            e => Self::Ops(e),
        }
    }
}

impl From<Invalid> for ApiError {
    fn from(e: Invalid) -> Self {
        Self::Ops(e.into())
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

impl From<axum::extract::rejection::BytesRejection> for ApiError {
    fn from(e: axum::extract::rejection::BytesRejection) -> Self {
        if e.status() == StatusCode::PAYLOAD_TOO_LARGE {
            Self::PayloadTooLarge
        } else {
            Self::BadRequest(e.body_text())
        }
    }
}
