//! The HTTP API, and only HTTP: extractors, request parsing into the operations' inputs, routes
//! and problem+json. `app(ctx) -> Router` serves the routes of [`routes`] (held against
//! openapi.yaml by a test) and the embedded dashboard; every handler calls one operation of
//! `ops` and serializes its answer.
//!
//! A new route goes in [`routes`], in the module of its resource, and in openapi.yaml.

mod accounts;
mod alarms;
mod audit;
mod auth;
mod command_plans;
mod drag;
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

use std::collections::HashMap;
use std::time::Instant;

use axum::Router;
use axum::extract::{MatchedPath, Request, State};
use axum::http::{HeaderValue, Method};
use axum::middleware::{self, Next};
use axum::response::Response;
use axum::routing::{MethodRouter, get, post};

pub use auth::{Access, AuthSettings, SESSION_COOKIE};
pub use error::{ApiError, problem_type};
pub use limits::{HttpLimits, RateLimiter};

use crate::model::account::Role;
use crate::ops::{Context, OpsError};

const PUBLIC: Access = Access::Public;
const VIEWER: Access = Access::Role(Role::Viewer);
const OPERATOR: Access = Access::Role(Role::Operator);
const APPROVER: Access = Access::Role(Role::Approver);
const ADMIN: Access = Access::Role(Role::Admin);

/// A route: its path, each method it answers with the access that method needs, and its
/// handlers.
pub type Route = (
    &'static str,
    &'static [(&'static str, Access)],
    MethodRouter<Context>,
);

/// Every route: path, the methods it answers and who may call each, and its handlers. `app`
/// serves exactly these, the [`auth`] middleware holds callers to their access, and tests hold
/// both against openapi.yaml (`x-dragfleet-role`).
#[must_use]
pub fn routes() -> Vec<Route> {
    vec![
        ("/healthz", &[("GET", PUBLIC)], get(health::healthz)),
        ("/readyz", &[("GET", PUBLIC)], get(health::readyz)),
        ("/metrics", &[("GET", VIEWER)], get(health::metrics)),
        (
            "/api/v1/session",
            &[("GET", VIEWER), ("POST", PUBLIC), ("DELETE", VIEWER)],
            get(accounts::whoami)
                .post(accounts::sign_in)
                .delete(accounts::sign_out),
        ),
        (
            "/api/v1/session/password",
            &[("POST", VIEWER)],
            post(accounts::change_password),
        ),
        (
            "/api/v1/accounts",
            &[("GET", ADMIN), ("POST", ADMIN)],
            get(accounts::list).post(accounts::create),
        ),
        (
            "/api/v1/accounts/{id}",
            &[("GET", ADMIN), ("PATCH", ADMIN)],
            get(accounts::get_one).patch(accounts::update),
        ),
        (
            "/api/v1/tokens",
            &[("GET", ADMIN), ("POST", ADMIN)],
            get(accounts::list_tokens).post(accounts::create_token),
        ),
        (
            "/api/v1/tokens/{id}/revoke",
            &[("POST", ADMIN)],
            post(accounts::revoke_token),
        ),
        (
            "/api/v1/satellites",
            &[("GET", VIEWER), ("POST", OPERATOR)],
            get(satellites::list).post(satellites::create),
        ),
        (
            "/api/v1/satellites/{id}",
            &[("GET", VIEWER), ("PUT", OPERATOR)],
            get(satellites::get_one).put(satellites::update),
        ),
        (
            "/api/v1/satellites/{id}/states",
            &[("GET", VIEWER)],
            get(tracking::states),
        ),
        (
            "/api/v1/satellites/{id}/drag-estimates",
            &[("GET", VIEWER), ("POST", OPERATOR)],
            get(drag::list).post(drag::create),
        ),
        ("/api/v1/tracking", &[("POST", OPERATOR)], post(tracking::ingest)),
        (
            "/api/v1/tracking/{id}/quarantine",
            &[("POST", OPERATOR)],
            post(tracking::quarantine),
        ),
        (
            "/api/v1/tracking/{id}/release",
            &[("POST", OPERATOR)],
            post(tracking::release),
        ),
        (
            "/api/v1/formations",
            &[("GET", VIEWER), ("POST", OPERATOR)],
            get(formations::list).post(formations::create),
        ),
        (
            "/api/v1/formations/{id}",
            &[("GET", VIEWER), ("PUT", OPERATOR)],
            get(formations::get_one).put(formations::update),
        ),
        (
            "/api/v1/formations/{id}/state",
            &[("GET", VIEWER)],
            get(formations::state),
        ),
        (
            "/api/v1/formations/{id}/plans",
            &[("GET", VIEWER), ("POST", OPERATOR)],
            get(plans::list).post(plans::create),
        ),
        (
            "/api/v1/formations/{id}/plan-preview",
            &[("POST", OPERATOR)],
            post(plans::preview_edit),
        ),
        (
            "/api/v1/plan-preview",
            &[("POST", OPERATOR)],
            post(plans::preview_new),
        ),
        (
            "/api/v1/formations/{id}/slot-allocation",
            &[("POST", OPERATOR)],
            post(plans::slots_edit),
        ),
        (
            "/api/v1/slot-allocation",
            &[("POST", OPERATOR)],
            post(plans::slots_new),
        ),
        ("/api/v1/plans/{id}", &[("GET", VIEWER)], get(plans::get_one)),
        (
            "/api/v1/formations/{id}/command-plans",
            &[("GET", VIEWER), ("POST", OPERATOR)],
            get(command_plans::list).post(command_plans::create),
        ),
        (
            "/api/v1/formations/{id}/history",
            &[("GET", VIEWER)],
            get(views::history),
        ),
        (
            "/api/v1/command-plans/{id}",
            &[("GET", VIEWER)],
            get(command_plans::get_one),
        ),
        (
            "/api/v1/command-plans/{id}/approve",
            &[("POST", APPROVER)],
            post(command_plans::approve),
        ),
        (
            "/api/v1/command-plans/{id}/export",
            &[("GET", VIEWER), ("POST", APPROVER)],
            get(command_plans::download).post(command_plans::export),
        ),
        (
            "/api/v1/jobs",
            &[("GET", VIEWER), ("POST", OPERATOR)],
            get(jobs::list).post(jobs::queue),
        ),
        ("/api/v1/audit", &[("GET", VIEWER)], get(audit::list)),
        ("/api/v1/alarms", &[("GET", VIEWER)], get(alarms::list)),
        (
            "/api/v1/alarms/{key}/acknowledge",
            &[("POST", OPERATOR)],
            post(alarms::acknowledge),
        ),
        ("/api/v1/fleet", &[("GET", VIEWER)], get(views::fleet)),
        (
            "/api/v1/fleet/commands",
            &[("GET", VIEWER)],
            get(views::fleet_commands),
        ),
        (
            "/api/v1/feasibility",
            &[("GET", VIEWER)],
            get(feasibility::feasibility),
        ),
    ]
}

/// The service's router in process (tests, benches): `max_body_bytes` limits request bodies,
/// the deadline is [`HttpLimits`]'s default, there is no rate limit (no peer to key by), and
/// callers are authenticated as [`AuthSettings`]' defaults say.
pub fn app(ctx: Context, max_body_bytes: usize) -> Router {
    app_with(
        ctx,
        HttpLimits {
            max_body_bytes,
            rate_limit_per_s: 0.0,
            ..HttpLimits::default()
        },
        AuthSettings::default(),
    )
}

/// The service's router under these limits: bodies over `max_body_bytes` (declared or read)
/// answer 413, a client past its rate limit 429 with Retry-After, a request past its deadline
/// 503, a caller without the route's access 401 or 403, each a problem.
pub fn app_with(ctx: Context, limits: HttpLimits, auth_settings: AuthSettings) -> Router {
    let body_limit = limits.max_body_bytes;
    let guard = limits::Guard::new(limits);
    let mut access = HashMap::new();
    let mut router = Router::new();
    for (path, methods, handler) in routes() {
        for (method, a) in methods {
            if let Ok(m) = Method::from_bytes(method.as_bytes()) {
                access.insert((path.to_owned(), m), *a);
            }
        }
        router = router.route(path, handler);
    }
    let auth = auth::Auth::new(ctx.clone(), auth_settings, access, guard.limiter.clone());
    router
        .merge(web::routes())
        .fallback(|| async { ApiError::Ops(OpsError::NotFound("no such route".into())) })
        .method_not_allowed_fallback(|| async {
            ApiError::MethodNotAllowed("this route does not answer that method".into())
        })
        // Extractors read at most the configured limit (axum's own default is 2 MiB).
        .layer(axum::extract::DefaultBodyLimit::max(body_limit))
        // Outermost first: count, authenticate (the rate limit then keys on the account), limit.
        .layer(middleware::from_fn_with_state(guard, limits::guard))
        .layer(middleware::from_fn_with_state(auth, auth::authenticate))
        .layer(middleware::from_fn_with_state(ctx.clone(), track))
        .with_state(ctx)
}

/// The response header carrying the service clock's now (ISO 8601 UTC with Z).
pub const SERVICE_TIME_HEADER: &str = "dragfleet-service-time";

/// Count requests and latencies per route for `/metrics`, and stamp the service clock.
async fn track(State(ctx): State<Context>, req: Request, next: Next) -> Response {
    let route = req
        .extensions()
        .get::<MatchedPath>()
        .map_or_else(|| "unmatched".to_owned(), |m| m.as_str().to_owned());
    let method = req.method().to_string();
    let start = Instant::now();
    let mut resp = next.run(req).await;
    // The service clock, so that the dashboard says "3 h ago" on it (a drill or demo clock
    // is not the browser's).
    if let Ok(v) = HeaderValue::from_str(&ctx.now().to_string()) {
        resp.headers_mut().insert(SERVICE_TIME_HEADER, v);
    }
    ctx.metrics.observe(
        &method,
        &route,
        resp.status().as_u16(),
        start.elapsed().as_secs_f64(),
    );
    resp
}
