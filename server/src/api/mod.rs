//! The HTTP API, and only HTTP: extractors, request parsing into the operations' inputs, routes
//! and problem+json. `app(ctx) -> Router` serves the routes of [`routes`] (held against
//! openapi.yaml by a test) and the embedded dashboard; every handler calls one operation of
//! `ops` and serializes its answer.
//!
//! A new route goes in [`routes`], in the module of its resource, and in openapi.yaml.

mod audit;
mod command_plans;
mod error;
mod extract;
mod feasibility;
mod formations;
mod health;
mod jobs;
mod limits;
mod plans;
mod satellites;
mod tracking;
mod views;
mod web;

use std::time::Instant;

use axum::Router;
use axum::extract::{MatchedPath, Request, State};
use axum::middleware::{self, Next};
use axum::response::Response;
use axum::routing::{MethodRouter, get, post};

pub use error::{ApiError, problem_type};
pub use limits::{HttpLimits, RateLimiter};

use crate::ops::{Context, OpsError};

/// Every route: path, the methods it answers, and its handlers. `app` serves exactly these, and
/// a test holds them against openapi.yaml.
#[must_use]
pub fn routes() -> Vec<(&'static str, &'static [&'static str], MethodRouter<Context>)> {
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
            "/api/v1/tracking/{id}/quarantine",
            &["POST"],
            post(tracking::quarantine),
        ),
        (
            "/api/v1/tracking/{id}/release",
            &["POST"],
            post(tracking::release),
        ),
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
        ("/api/v1/formations/{id}/history", &["GET"], get(views::history)),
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
            get(jobs::list).post(jobs::queue),
        ),
        ("/api/v1/audit", &["GET"], get(audit::list)),
        ("/api/v1/fleet", &["GET"], get(views::fleet)),
        ("/api/v1/fleet/commands", &["GET"], get(views::fleet_commands)),
        ("/api/v1/feasibility", &["GET"], get(feasibility::feasibility)),
    ]
}

/// The service's router in process (tests, benches): `max_body_bytes` limits request bodies,
/// the deadline is [`HttpLimits`]'s default, and there is no rate limit (no peer to key by).
pub fn app(ctx: Context, max_body_bytes: usize) -> Router {
    app_with(
        ctx,
        HttpLimits {
            max_body_bytes,
            rate_limit_per_s: 0.0,
            ..HttpLimits::default()
        },
    )
}

/// The service's router under these limits: bodies over `max_body_bytes` (declared or read)
/// answer 413, a client past its rate limit 429 with Retry-After, a request past its deadline
/// 503, each a problem.
pub fn app_with(ctx: Context, limits: HttpLimits) -> Router {
    let body_limit = limits.max_body_bytes;
    let mut router = Router::new();
    for (path, _, handler) in routes() {
        router = router.route(path, handler);
    }
    router
        .merge(web::routes())
        .fallback(|| async { ApiError::Ops(OpsError::NotFound("no such route".into())) })
        .method_not_allowed_fallback(|| async {
            ApiError::MethodNotAllowed("this route does not answer that method".into())
        })
        // Extractors read at most the configured limit (axum's own default is 2 MiB).
        .layer(axum::extract::DefaultBodyLimit::max(body_limit))
        .layer(middleware::from_fn_with_state(
            limits::Guard::new(limits),
            limits::guard,
        ))
        .layer(middleware::from_fn_with_state(ctx.clone(), track))
        .with_state(ctx)
}

/// Count requests and latencies per route for `/metrics`.
async fn track(State(ctx): State<Context>, req: Request, next: Next) -> Response {
    let route = req
        .extensions()
        .get::<MatchedPath>()
        .map_or_else(|| "unmatched".to_owned(), |m| m.as_str().to_owned());
    let method = req.method().to_string();
    let start = Instant::now();
    let resp = next.run(req).await;
    ctx.metrics.observe(
        &method,
        &route,
        resp.status().as_u16(),
        start.elapsed().as_secs_f64(),
    );
    resp
}
