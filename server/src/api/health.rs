//! `/healthz`, `/readyz` (the database answers) and Prometheus `/metrics`.

use axum::extract::State;
use axum::http::{StatusCode, header};
use axum::response::IntoResponse;
use serde_json::json;

use crate::ops::{Context, gauges};

pub async fn healthz() -> impl IntoResponse {
    axum::Json(json!({ "status": "ok" }))
}

pub async fn readyz(State(ctx): State<Context>) -> impl IntoResponse {
    match ctx.store.ping().await {
        Ok(()) => (
            StatusCode::OK,
            axum::Json(json!({ "status": "ready", "database": ctx.store.backend() })),
        ),
        Err(e) => {
            tracing::warn!(error = %e, "readiness check failed");
            (
                StatusCode::SERVICE_UNAVAILABLE,
                axum::Json(json!({ "status": "unavailable", "database": ctx.store.backend() })),
            )
        }
    }
}

/// The counters, then the gauges read from the stored state at this scrape.
pub async fn metrics(State(ctx): State<Context>) -> impl IntoResponse {
    let mut body = ctx.metrics.render();
    body.push_str(&gauges::gauges(&ctx).await.render());
    ([(header::CONTENT_TYPE, "text/plain; version=0.0.4")], body)
}
