#![allow(clippy::unwrap_used, clippy::expect_used)]
//! `/healthz`, `/readyz` and `/metrics` over HTTP on both backends: liveness, readiness of the
//! database, and the counters of ingested and rejected records, planner runs and requests.

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::json;

use common::Client;
use common::world::{E0, R0, at, cubesat, gps, world};
use dragfleet::ops::{Context, ManualClock};
use dragfleet::storage::Storage;

/// Vallado's SGP4 verification ISS element set (Vallado et al., "Revisiting Spacetrack Report #3",
/// AIAA 2006-6753, test case 25544), checksums as published.
const ISS_3LE: &str = "ISS (ZARYA)\n1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927\n2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537\n";

/// A TLE of a catalog number nobody registered.
const UNKNOWN_TLE: &str = "1 99999U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2922\n2 99999  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563532\n";

/// The router over a store, the service clock held at E0.
fn client(store: Arc<dyn Storage>) -> Client {
    Client::new(&Context::new(store).with_clock(Arc::new(ManualClock::new(&at(E0)))))
}

async fn healthz_answers_ok(store: Arc<dyn Storage>) {
    let (s, v) = client(store).get("/healthz").await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["status"], "ok");
}

async fn readyz_answers_ready_when_the_database_answers(store: Arc<dyn Storage>) {
    let (s, v) = client(store).get("/readyz").await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["status"], "ready", "{v}");
}

async fn the_metrics_count_accepted_and_rejected_records_but_not_duplicates(store: Arc<dyn Storage>) {
    let c = client(store);
    for (name, norad) in [("ISS (ZARYA)", 25544), ("cube-a", 70001), ("cube-b", 70002)] {
        let (s, v) = c.post_json("/api/v1/satellites", &cubesat(name, norad)).await;
        assert_eq!(s, StatusCode::CREATED, "{v}");
    }
    // The ISS set (accepted), the same with a bad checksum and an unknown satellite (rejected).
    let bad_checksum = ISS_3LE.replace("0  2927", "0  2928");
    let batch = format!("{ISS_3LE}{bad_checksum}{UNKNOWN_TLE}");
    c.post_text("/api/v1/tracking", "text/plain", &batch).await;
    // The ISS set again (a duplicate).
    c.post_text("/api/v1/tracking", "text/plain", ISS_3LE).await;
    // Two GPS states (accepted) and a body that is not one (rejected).
    let gps = json!({"states": [gps(70001, E0, R0, 0.0), gps(70002, E0, R0 - 100.0, 0.0)]});
    c.post_text(
        "/api/v1/tracking?format=gps",
        "application/json",
        &gps.to_string(),
    )
    .await;
    c.post_text(
        "/api/v1/tracking?format=gps",
        "application/json",
        "{\"epoch\": 3}",
    )
    .await;
    let text = c.get_text("/metrics").await;
    // Accepted: 1 + 2; rejected: 2 + 1.
    assert!(text.contains("dragfleet_ingested_records_total 3"), "{text}");
    assert!(text.contains("dragfleet_rejected_records_total 3"), "{text}");
}

async fn the_metrics_count_planner_runs(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "metrics"})).await;
    let c = Client::new(&w.ctx);
    let (s, p) = c
        .post_json(&format!("/api/v1/formations/{}/plans", w.formation), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{p}");
    let text = c.get_text("/metrics").await;
    assert!(text.contains("dragfleet_planner_runs_total 1"), "{text}");
}

async fn the_metrics_count_requests_by_method_route_and_status(store: Arc<dyn Storage>) {
    let c = client(store);
    c.post_json("/api/v1/satellites", &cubesat("cube-a", 70001)).await;
    let body = json!({"states": [gps(70001, E0, R0, 0.0)]});
    let (s, r) = c
        .post_text(
            "/api/v1/tracking?format=gps",
            "application/json",
            &body.to_string(),
        )
        .await;
    assert_eq!(s, StatusCode::OK, "{r}");
    let text = c.get_text("/metrics").await;
    assert!(
        text.contains(
            "dragfleet_http_requests_total{method=\"POST\",route=\"/api/v1/tracking\",status=\"200\"} 1\n"
        ),
        "{text}"
    );
}

async fn the_metrics_are_prometheus_text(store: Arc<dyn Storage>) {
    let (s, ct, _) = client(store).request("GET", "/metrics", &[], None).await;
    assert_eq!(s, StatusCode::OK);
    assert!(ct.starts_with("text/plain"), "{ct}");
}

on_both_backends!(
    healthz_answers_ok,
    readyz_answers_ready_when_the_database_answers,
    the_metrics_count_accepted_and_rejected_records_but_not_duplicates,
    the_metrics_count_planner_runs,
    the_metrics_count_requests_by_method_route_and_status,
    the_metrics_are_prometheus_text,
);

#[tokio::test]
async fn every_response_carries_the_service_clock_even_an_error() {
    use tower::ServiceExt;
    // A drill clock far from the system's: the dashboard's ages must be on it.
    let db = common::sqlite().await;
    let ctx =
        Context::new(db.store.clone()).with_clock(Arc::new(ManualClock::new(&at("2031-05-06T07:08:09Z"))));
    let router = dragfleet::api::app(ctx, 1 << 20);
    for path in ["/healthz", "/api/v1/no-such-route"] {
        let resp = router
            .clone()
            .oneshot(
                axum::http::Request::get(path)
                    .body(axum::body::Body::empty())
                    .unwrap(),
            )
            .await
            .unwrap();
        let t = resp
            .headers()
            .get(dragfleet::api::SERVICE_TIME_HEADER)
            .map(|v| v.to_str().unwrap().to_owned());
        assert_eq!(t.as_deref(), Some("2031-05-06T07:08:09.000000Z"), "{path}");
    }
}
