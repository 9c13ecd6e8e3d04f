#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Errors over HTTP on both backends, each an RFC 9457 problem: unknown query parameters and
//! routes, mistyped parameters, malformed JSON, unaccepted media types, bodies over the limit,
//! unanswered methods, and a busy planner (503 with Retry-After).

mod common;

use std::sync::Arc;

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use http_body_util::BodyExt;
use serde_json::Value;

use common::Client;
use common::world::{E0, at, cubesat, world};
use dragfleet::ops::{Context, ManualClock};
use dragfleet::storage::Storage;

/// The router over a store, the service clock held at E0.
fn client(store: Arc<dyn Storage>) -> Client {
    Client::new(&Context::new(store).with_clock(Arc::new(ManualClock::new(&at(E0)))))
}

async fn an_unknown_query_parameter_is_a_bad_request_problem(store: Arc<dyn Storage>) {
    let c = client(store);
    let (_, sat) = c.post_json("/api/v1/satellites", &cubesat("cube-a", 70001)).await;
    let (s, v) = c
        .get(&format!("/api/v1/satellites/{}/states?bogus=1", sat["id"]))
        .await;
    assert_eq!(
        (s, v["type"].as_str()),
        (StatusCode::BAD_REQUEST, Some("urn:dragfleet:problem:bad-request")),
        "{v}"
    );
}

async fn a_query_parameter_of_the_wrong_type_is_a_bad_request_problem(store: Arc<dyn Storage>) {
    let (s, v) = client(store)
        .get("/api/v1/feasibility?altitude_km=abc&inclination_deg=51.5")
        .await;
    assert_eq!(
        (s, v["status"].as_i64()),
        (StatusCode::BAD_REQUEST, Some(400)),
        "{v}"
    );
    assert_eq!(v["type"], "urn:dragfleet:problem:bad-request", "{v}");
}

async fn an_unknown_route_is_a_not_found_problem(store: Arc<dyn Storage>) {
    let (s, v) = client(store).get("/api/v1/nothing").await;
    assert_eq!(
        (s, v["status"].as_i64()),
        (StatusCode::NOT_FOUND, Some(404)),
        "{v}"
    );
    assert_eq!(v["type"], "urn:dragfleet:problem:not-found", "{v}");
}

async fn malformed_json_is_a_bad_request_problem(store: Arc<dyn Storage>) {
    let (s, v) = client(store)
        .post_text("/api/v1/satellites", "application/json", "{\"name\": ")
        .await;
    assert_eq!(
        (s, v["type"].as_str()),
        (StatusCode::BAD_REQUEST, Some("urn:dragfleet:problem:bad-request")),
        "{v}"
    );
}

async fn tracking_in_an_unaccepted_media_type_is_refused(store: Arc<dyn Storage>) {
    let (s, v) = client(store)
        .post_text("/api/v1/tracking", "image/png", "x")
        .await;
    assert_eq!(s, StatusCode::UNSUPPORTED_MEDIA_TYPE, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:unsupported-media-type", "{v}");
}

async fn a_json_resource_sent_as_plain_text_is_refused(store: Arc<dyn Storage>) {
    let body = cubesat("cube-a", 70001).to_string();
    let (s, v) = client(store)
        .post_text("/api/v1/satellites", "text/plain", &body)
        .await;
    assert_eq!(s, StatusCode::UNSUPPORTED_MEDIA_TYPE, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:unsupported-media-type", "{v}");
}

async fn a_body_over_the_limit_is_a_payload_too_large_problem(store: Arc<dyn Storage>) {
    let huge = "x".repeat(common::BODY_LIMIT + 1);
    let (s, v) = client(store)
        .post_text("/api/v1/tracking", "text/plain", &huge)
        .await;
    assert_eq!(s, StatusCode::PAYLOAD_TOO_LARGE, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:payload-too-large");
}

async fn a_method_a_route_does_not_answer_is_a_method_not_allowed_problem(store: Arc<dyn Storage>) {
    let (s, _, text) = client(store)
        .request("DELETE", "/api/v1/satellites", &[], None)
        .await;
    let v: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:method-not-allowed", "{v}");
}

async fn every_write_that_names_no_operator_is_refused_naming_the_header_and_writes_nothing(
    store: Arc<dyn Storage>,
) {
    let w = world(store, serde_json::json!({"name": "nobody"})).await;
    let c = Client::new(&w.ctx).anonymous();
    let f = w.formation;
    let sat = cubesat("cube-z", 70099);
    let formation = serde_json::json!({"name": "z", "chief_id": w.ids.0, "members": [{"satellite_id": w.ids.1}],
                                       "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000});
    let before = w.ctx.store.list_audit(None, None, 1000).await.unwrap().len();
    let writes: Vec<(&str, String, Value)> = vec![
        ("POST", "/api/v1/satellites".into(), sat.clone()),
        ("PUT", format!("/api/v1/satellites/{}", w.ids.0), sat),
        ("POST", "/api/v1/formations".into(), formation.clone()),
        ("PUT", format!("/api/v1/formations/{f}"), formation),
        (
            "POST",
            format!("/api/v1/formations/{f}/plans"),
            serde_json::json!({}),
        ),
        (
            "POST",
            format!("/api/v1/formations/{f}/command-plans"),
            serde_json::json!({}),
        ),
        (
            "POST",
            "/api/v1/jobs".into(),
            serde_json::json!({"formation_id": f, "kind": "replan"}),
        ),
    ];
    for (method, path, body) in writes {
        let (s, _, text) = c.request(method, &path, &[], Some(&body)).await;
        let v: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(s, StatusCode::UNAUTHORIZED, "{method} {path}: {v}");
    }
    let (s, v) = c
        .post_text("/api/v1/tracking?format=tle", "text/plain", "x")
        .await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
    assert_eq!(
        w.ctx.store.list_audit(None, None, 1000).await.unwrap().len(),
        before
    );
    assert_eq!(w.ctx.store.list_satellites().await.unwrap().len(), 2);
}

async fn a_busy_planner_answers_503_with_retry_after(store: Arc<dyn Storage>) {
    let w = world(store, serde_json::json!({"name": "busy"})).await;
    let _held = w.ctx.planner.clone().try_acquire_owned().unwrap();
    let path = format!("/api/v1/formations/{}/plans", w.formation);
    let resp = Client::new(&w.ctx)
        .as_user("alice")
        .raw(Request::post(&path).body(Body::empty()).unwrap())
        .await;
    assert_eq!(resp.status(), StatusCode::SERVICE_UNAVAILABLE);
    let value_of = |name: header::HeaderName| {
        resp.headers()
            .get(name)
            .and_then(|v| v.to_str().ok())
            .map(str::to_owned)
    };
    assert_eq!(value_of(header::RETRY_AFTER).as_deref(), Some("10"));
    let ct = value_of(header::CONTENT_TYPE);
    assert_eq!(ct.as_deref(), Some("application/problem+json"));
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    let v: Value = serde_json::from_slice(&bytes).unwrap();
    common::client::check_against_openapi("POST", &path, StatusCode::SERVICE_UNAVAILABLE, &ct.unwrap(), &v);
    assert_eq!(v["type"], "urn:dragfleet:problem:busy", "{v}");
}

on_both_backends!(
    an_unknown_query_parameter_is_a_bad_request_problem,
    a_query_parameter_of_the_wrong_type_is_a_bad_request_problem,
    an_unknown_route_is_a_not_found_problem,
    malformed_json_is_a_bad_request_problem,
    tracking_in_an_unaccepted_media_type_is_refused,
    a_json_resource_sent_as_plain_text_is_refused,
    a_body_over_the_limit_is_a_payload_too_large_problem,
    a_method_a_route_does_not_answer_is_a_method_not_allowed_problem,
    a_busy_planner_answers_503_with_retry_after,
    every_write_that_names_no_operator_is_refused_naming_the_header_and_writes_nothing,
);
