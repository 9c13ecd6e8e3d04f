//! The HTTP API: `app(state) -> Router`, one module per resource.

pub mod command_plans;
mod drift;
mod error;
mod feasibility;
pub(crate) mod formations;
mod health;
pub mod operations;
pub mod plans;
mod satellites;
mod tracking;

use std::sync::Arc;
use std::time::Instant;

use axum::Router;
use axum::extract::{FromRequest, MatchedPath, Request, State};
use axum::middleware::{self, Next};
use axum::response::Response;
use axum::routing::{MethodRouter, get, post};

pub use error::{ApiError, problem_type};
pub use health::Metrics;

use crate::storage::Storage;

/// Shared state of the service.
#[derive(Debug, Clone)]
pub struct AppState {
    /// The database.
    pub store: Arc<dyn Storage>,
    /// Prometheus counters.
    pub metrics: Arc<Metrics>,
    /// Planner slots: LP solves are CPU-bound, so at most this many run at once.
    pub planner: Arc<tokio::sync::Semaphore>,
    /// The scheduler's and the drift watch's clock.
    pub clock: Arc<dyn crate::schedule::Clock>,
}

impl AppState {
    /// State over a store.
    #[must_use]
    pub fn new(store: Arc<dyn Storage>) -> Self {
        Self {
            store,
            metrics: Arc::new(Metrics::default()),
            planner: Arc::new(tokio::sync::Semaphore::new(1)),
            clock: Arc::new(crate::schedule::SystemClock),
        }
    }

    /// The same state reading another clock.
    #[must_use]
    pub fn with_clock(mut self, clock: Arc<dyn crate::schedule::Clock>) -> Self {
        self.clock = clock;
        self
    }
}

/// The operator named in the `X-Dragfleet-User` header: plain user names until authentication
/// lands. Names the service uses for itself are reserved.
#[derive(Debug, Clone)]
pub struct Actor(Option<String>);

/// The header naming the operator.
pub const USER_HEADER: &str = "x-dragfleet-user";

const RESERVED_USERS: [&str; 4] = ["scheduler", "drift-watch", "anonymous", "cli"];

impl<S: Send + Sync> axum::extract::FromRequestParts<S> for Actor {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut axum::http::request::Parts, _: &S) -> Result<Self, ApiError> {
        let Some(v) = parts.headers.get(USER_HEADER) else {
            return Ok(Self(None));
        };
        let bad = |why: &str| ApiError::field("X-Dragfleet-User", why.to_owned());
        let name = v.to_str().map_err(|_| bad("must be printable ASCII"))?.trim();
        if name.is_empty()
            || name.len() > 64
            || !name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-' | '@'))
        {
            return Err(bad(
                "must be 1 to 64 characters of letters, digits, '.', '_', '-' or '@'",
            ));
        }
        if RESERVED_USERS.contains(&name.to_ascii_lowercase().as_str()) {
            return Err(bad("is reserved for the service itself"));
        }
        Ok(Self(Some(name.to_owned())))
    }
}

impl Actor {
    /// The operator, or a 400 naming the header.
    pub fn required(&self) -> Result<&str, ApiError> {
        self.0.as_deref().ok_or_else(|| {
            ApiError::field(
                "X-Dragfleet-User",
                "this action is recorded against an operator: send the X-Dragfleet-User header",
            )
        })
    }

    /// The operator, or `anonymous`.
    #[must_use]
    pub fn name_or_anonymous(&self) -> String {
        self.0.clone().unwrap_or_else(|| "anonymous".into())
    }
}

/// Query parameters whose rejections (unknown or mistyped parameters) become problem+json.
#[derive(Debug, axum::extract::FromRequestParts)]
#[from_request(via(axum::extract::Query), rejection(ApiError))]
pub struct QueryParams<T>(pub T);

/// A JSON body whose rejections become problem+json.
#[derive(Debug, FromRequest)]
#[from_request(via(axum::Json), rejection(ApiError))]
pub struct JsonBody<T>(pub T);

/// Every route: path, the methods it answers, and its handlers. `app` serves exactly these, and
/// a test holds them against openapi.yaml.
#[must_use]
pub fn routes() -> Vec<(&'static str, &'static [&'static str], MethodRouter<AppState>)> {
    vec![
        ("/healthz", &["GET"], get(health::healthz)),
        ("/readyz", &["GET"], get(health::readyz)),
        ("/metrics", &["GET"], get(health::metrics)),
        (
            "/api/v1/satellites",
            &["GET", "POST"],
            get(satellites::list).post(satellites::create),
        ),
        (
            "/api/v1/satellites/{id}",
            &["GET", "PUT"],
            get(satellites::get_one).put(satellites::update),
        ),
        ("/api/v1/satellites/{id}/states", &["GET"], get(tracking::states)),
        ("/api/v1/tracking", &["POST"], post(tracking::ingest)),
        (
            "/api/v1/formations",
            &["GET", "POST"],
            get(formations::list).post(formations::create),
        ),
        (
            "/api/v1/formations/{id}",
            &["GET", "PUT"],
            get(formations::get_one).put(formations::update),
        ),
        ("/api/v1/formations/{id}/state", &["GET"], get(formations::state)),
        (
            "/api/v1/formations/{id}/plans",
            &["GET", "POST"],
            get(plans::list).post(plans::create),
        ),
        ("/api/v1/plans/{id}", &["GET"], get(plans::get_one)),
        (
            "/api/v1/formations/{id}/command-plans",
            &["GET", "POST"],
            get(command_plans::list).post(command_plans::create),
        ),
        (
            "/api/v1/formations/{id}/history",
            &["GET"],
            get(operations::history),
        ),
        (
            "/api/v1/command-plans/{id}",
            &["GET"],
            get(command_plans::get_one),
        ),
        (
            "/api/v1/command-plans/{id}/approve",
            &["POST"],
            post(command_plans::approve),
        ),
        (
            "/api/v1/command-plans/{id}/export",
            &["GET", "POST"],
            get(command_plans::download).post(command_plans::export),
        ),
        (
            "/api/v1/jobs",
            &["GET", "POST"],
            get(operations::jobs).post(operations::queue_job),
        ),
        ("/api/v1/audit", &["GET"], get(operations::audit)),
        ("/api/v1/fleet", &["GET"], get(operations::fleet)),
        ("/api/v1/feasibility", &["GET"], get(feasibility::feasibility)),
    ]
}

/// The service's router; `max_body_bytes` limits request bodies.
pub fn app(state: AppState, max_body_bytes: usize) -> Router {
    let mut router = Router::new();
    for (path, _, handler) in routes() {
        router = router.route(path, handler);
    }
    router
        .merge(crate::web::routes())
        .fallback(|| async { ApiError::NotFound("no such route".into()) })
        .method_not_allowed_fallback(|| async {
            ApiError::MethodNotAllowed("this route does not answer that method".into())
        })
        .layer(middleware::from_fn_with_state(state.clone(), track))
        .layer(tower_http::limit::RequestBodyLimitLayer::new(max_body_bytes))
        .with_state(state)
}

/// Count requests and latencies per route for `/metrics`.
async fn track(State(state): State<AppState>, req: Request, next: Next) -> Response {
    let route = req
        .extensions()
        .get::<MatchedPath>()
        .map_or_else(|| "unmatched".to_owned(), |m| m.as_str().to_owned());
    let method = req.method().to_string();
    let start = Instant::now();
    let mut resp = next.run(req).await;
    // The body limit answers 413 in plain text; make it a problem like every other error.
    if resp.status() == axum::http::StatusCode::PAYLOAD_TOO_LARGE
        && resp
            .headers()
            .get(axum::http::header::CONTENT_TYPE)
            .is_none_or(|v| v != "application/problem+json")
    {
        resp = payload_too_large();
    }
    state.metrics.observe(
        &method,
        &route,
        resp.status().as_u16(),
        start.elapsed().as_secs_f64(),
    );
    resp
}

fn payload_too_large() -> Response {
    use axum::response::IntoResponse;
    let body = serde_json::json!({
        "type": problem_type("payload-too-large"),
        "title": "Payload too large",
        "status": 413,
        "detail": "the request body exceeds the server's limit (max_body_bytes)",
    });
    let mut r = (axum::http::StatusCode::PAYLOAD_TOO_LARGE, axum::Json(body)).into_response();
    r.headers_mut().insert(
        axum::http::header::CONTENT_TYPE,
        axum::http::HeaderValue::from_static("application/problem+json"),
    );
    r
}

/// A catalog number from JSON (integer, digits or Alpha-5), if it is one.
#[must_use]
pub fn norad_value(v: &serde_json::Value) -> Option<i64> {
    satellites::norad_from_json(v, "norad_id").ok()
}

/// Parse a path id.
pub(crate) fn parse_id(raw: &str, what: &str) -> Result<i64, ApiError> {
    raw.parse::<i64>()
        .ok()
        .filter(|v| *v > 0)
        .ok_or_else(|| ApiError::NotFound(format!("{what} {raw:?} does not exist")))
}
