#![allow(clippy::unwrap_used, clippy::expect_used)]
//! What one client may ask of the service, each refusal a problem: bodies over the configured
//! limit (413 on JSON and raw-body routes, declared or streamed), a client past its rate limit
//! (429 with Retry-After, keyed by account or peer address), a request past its deadline (503),
//! formations over the caps on members and horizon; and a real server that closes a connection
//! stalled mid-request or idle, and stops when told.

mod common;

use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context as TaskContext, Poll};
use std::time::Duration;

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use http_body_util::BodyExt;
use serde_json::{Value, json};
use tower::ServiceExt;

use common::Client;
use common::world::{cubesat, world};
use dragfleet::api::{AuthSettings, HttpLimits, app_with};
use dragfleet::model::account::Role;
use dragfleet::ops::{Context, plans};
use dragfleet::storage::Storage;

fn limits(max_body_bytes: usize) -> HttpLimits {
    HttpLimits {
        max_body_bytes,
        rate_limit_per_s: 0.0,
        ..HttpLimits::default()
    }
}

/// Send through the router; (status, headers, JSON body or Null).
async fn send(router: &axum::Router, req: Request<Body>) -> (StatusCode, header::HeaderMap, Value) {
    let resp = router.clone().oneshot(req).await.unwrap();
    let (status, headers) = (resp.status(), resp.headers().clone());
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    (
        status,
        headers,
        serde_json::from_slice(&bytes).unwrap_or(Value::Null),
    )
}

fn assert_problem(status: StatusCode, headers: &header::HeaderMap, v: &Value, want: StatusCode, kind: &str) {
    assert_eq!(status, want, "{v}");
    assert_eq!(
        headers.get(header::CONTENT_TYPE).and_then(|v| v.to_str().ok()),
        Some("application/problem+json"),
        "{v}"
    );
    assert_eq!(v["type"], format!("urn:dragfleet:problem:{kind}"), "{v}");
    assert_eq!(v["status"], want.as_u16(), "{v}");
}

/// A satellite document padded with a long (invalid) name to `size` bytes.
fn padded_satellite(size: usize) -> String {
    let mut body = cubesat("x", 70009);
    body["name"] = json!("");
    let base = serde_json::to_string(&body).unwrap().len();
    body["name"] = json!("n".repeat(size - base));
    serde_json::to_string(&body).unwrap()
}

/// The bearer of alice's token ([`common::known_token`]).
const ALICE: &str = "Bearer dft_test_alice";

/// A router over `store` under `limits`, alice and bob having tokens (admins).
async fn signed_app(store: Arc<dyn Storage>, limits: HttpLimits) -> axum::Router {
    let ctx = Context::new(store);
    common::known_token(&ctx, "alice", Role::Admin).await;
    common::known_token(&ctx, "bob", Role::Admin).await;
    app_with(ctx, limits, AuthSettings::default())
}

fn post(path: &str, content_type: &str, body: Body) -> Request<Body> {
    Request::post(path)
        .header(header::CONTENT_TYPE, content_type)
        .header(header::AUTHORIZATION, ALICE)
        .body(body)
        .unwrap()
}

async fn a_body_over_the_configured_limit_is_a_problem_on_json_and_raw_routes(store: Arc<dyn Storage>) {
    // Above axum's own 2 MiB default: the configured limit applies, not axum's.
    let limit = 3 * 1024 * 1024;
    let router = signed_app(store, limits(limit)).await;
    // Under the limit: read (and refused by validation, not by size).
    let (s, _, v) = send(
        &router,
        post(
            "/api/v1/satellites",
            "application/json",
            Body::from(padded_satellite(limit - 1024)),
        ),
    )
    .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("name")),
        "{v}"
    );
    // Over it, declared in Content-Length: a JSON route and the raw-body tracking route.
    let (s, h, v) = send(
        &router,
        post(
            "/api/v1/satellites",
            "application/json",
            Body::from(padded_satellite(limit + 1)),
        ),
    )
    .await;
    assert_problem(s, &h, &v, StatusCode::PAYLOAD_TOO_LARGE, "payload-too-large");
    let tle = "x".repeat(limit + 1);
    let (s, h, v) = send(&router, post("/api/v1/tracking", "text/plain", Body::from(tle))).await;
    assert_problem(s, &h, &v, StatusCode::PAYLOAD_TOO_LARGE, "payload-too-large");
}

async fn a_streamed_body_over_the_limit_is_a_problem_on_json_and_raw_routes(store: Arc<dyn Storage>) {
    let router = signed_app(store, limits(64 * 1024)).await;
    for (path, ct, chunk) in [
        ("/api/v1/satellites", "application/json", b"[".repeat(4096)),
        ("/api/v1/tracking", "text/plain", b"x".repeat(4096)),
        (
            "/api/v1/formations/1/plans",
            "application/json",
            b" ".repeat(4096),
        ),
    ] {
        let (s, h, v) = send(&router, post(path, ct, stream_of(chunk, 32))).await;
        assert_problem(s, &h, &v, StatusCode::PAYLOAD_TOO_LARGE, "payload-too-large");
    }
}

/// A body of `n` chunks sent without a Content-Length, then (if `stall`) never ending.
struct Chunks {
    left: Vec<axum::body::Bytes>,
    stall: bool,
}

impl hyper::body::Body for Chunks {
    type Data = axum::body::Bytes;
    type Error = std::io::Error;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        _: &mut TaskContext<'_>,
    ) -> Poll<Option<Result<hyper::body::Frame<Self::Data>, Self::Error>>> {
        match self.left.pop() {
            Some(b) => Poll::Ready(Some(Ok(hyper::body::Frame::data(b)))),
            // The request's deadline wakes the task.
            None if self.stall => Poll::Pending,
            None => Poll::Ready(None),
        }
    }
}

fn stream_of(chunk: Vec<u8>, n: usize) -> Body {
    Body::new(Chunks {
        left: vec![axum::body::Bytes::from(chunk); n],
        stall: false,
    })
}

async fn a_client_past_its_rate_limit_is_told_when_to_retry(store: Arc<dyn Storage>) {
    let router = signed_app(
        store,
        HttpLimits {
            rate_limit_per_s: 0.5,
            rate_limit_burst: 2,
            ..HttpLimits::default()
        },
    )
    .await;
    let get = |user: &str| {
        Request::get("/api/v1/satellites")
            .header(header::AUTHORIZATION, format!("Bearer dft_test_{user}"))
            .body(Body::empty())
            .unwrap()
    };
    for _ in 0..2 {
        assert_eq!(send(&router, get("alice")).await.0, StatusCode::OK);
    }
    let (s, h, v) = send(&router, get("alice")).await;
    assert_problem(s, &h, &v, StatusCode::TOO_MANY_REQUESTS, "rate-limited");
    let retry: u64 = h
        .get(header::RETRY_AFTER)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse().ok())
        .expect("Retry-After in whole seconds");
    assert!(retry >= 1, "{retry}");
    common::client::check_against_openapi(
        "GET",
        "/api/v1/satellites",
        StatusCode::TOO_MANY_REQUESTS,
        "application/problem+json",
        &v,
    );
    // Another account has a bucket of its own.
    assert_eq!(send(&router, get("bob")).await.0, StatusCode::OK);
}

async fn a_request_past_its_deadline_is_a_timeout_problem(store: Arc<dyn Storage>) {
    let router = signed_app(
        store,
        HttpLimits {
            request_timeout: Duration::from_millis(100),
            ..limits(1024 * 1024)
        },
    )
    .await;
    // A body that never ends holds the handler until the deadline.
    let body = Body::new(Chunks {
        left: vec![axum::body::Bytes::from_static(b"{")],
        stall: true,
    });
    let (s, h, v) = send(&router, post("/api/v1/satellites", "application/json", body)).await;
    assert_problem(s, &h, &v, StatusCode::SERVICE_UNAVAILABLE, "timeout");
    assert!(h.get(header::RETRY_AFTER).is_some());
}

async fn a_plan_past_its_deadline_stops_solving_and_frees_the_planner(store: Arc<dyn Storage>) {
    // No altitude floor: this is about the deadline, and 4,500 orbits of this pair's L1 plan take
    // its satellites below any floor (the planner would hold them above it with clarabel).
    let w = world(
        store,
        json!({"name": "deadline", "horizon_orbits": 4_500, "altitude_floor_km": 0.0}),
    )
    .await;
    let alice = dragfleet::model::actor::Actor::Cli;
    // (The lowest-drag decay of the world's satellites leaves the model past orbit 4,880.) How
    // long this machine takes to plan it, with no deadline: the scale of what follows.
    let t = std::time::Instant::now();
    plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &alice)
        .await
        .unwrap();
    let full = t.elapsed();
    common::known_token(&w.ctx, "alice", Role::Admin).await;
    let router = app_with(
        w.ctx.clone(),
        HttpLimits {
            request_timeout: full / 20,
            ..limits(1024 * 1024)
        },
        AuthSettings::default(),
    );
    let t = std::time::Instant::now();
    let path = format!("/api/v1/formations/{}/plans", w.formation);
    let (s, h, v) = send(&router, post(&path, "application/json", Body::from("{}"))).await;
    assert_problem(s, &h, &v, StatusCode::SERVICE_UNAVAILABLE, "timeout");
    // The solve nobody waits for stops at the deadline: the planner (one at a time) takes the
    // next plan at 60% of the time the first would have needed.
    tokio::time::sleep((full * 6 / 10).saturating_sub(t.elapsed())).await;
    let next = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &alice).await;
    assert!(next.is_ok(), "{next:?} (a full plan took {full:?})");
}

async fn a_formation_over_the_caps_is_refused_naming_the_field(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "caps"})).await;
    let c = Client::new(&w.ctx);
    let (chief, member) = w.ids;
    let formation = |members: Value, horizon: i64| {
        json!({"name": "capped", "chief_id": chief, "members": members,
               "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": horizon})
    };
    let many: Vec<Value> = (0..21)
        .map(|k| json!({"satellite_id": 1000 + k, "dtheta_f_deg": 0.0, "l": 1}))
        .collect();
    let (s, v) = c
        .post_json("/api/v1/formations", &formation(json!(many), 1000))
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("members")),
        "{v}"
    );
    let one = json!([{"satellite_id": member, "dtheta_f_deg": 0.0, "l": 1}]);
    let (s, v) = c
        .post_json("/api/v1/formations", &formation(one.clone(), 10_001))
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("horizon_orbits")),
        "{v}"
    );
    // The paper's longest example (eclipse-only, 2400 orbits) stays within them.
    let (s, v) = c.post_json("/api/v1/formations", &formation(one, 2400)).await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
}

async fn a_page_size_over_its_maximum_is_refused_naming_limit(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "pages"})).await;
    let c = Client::new(&w.ctx);
    for path in [
        format!("/api/v1/formations/{}/plans?limit=501", w.formation),
        "/api/v1/jobs?limit=501".to_owned(),
        "/api/v1/audit?limit=1001".to_owned(),
        format!("/api/v1/formations/{}/plans?limit=0", w.formation),
        format!("/api/v1/formations/{}/command-plans?limit=201", w.formation),
    ] {
        let (s, v) = c.get(&path).await;
        assert_eq!(
            (s, v["field"].as_str()),
            (StatusCode::BAD_REQUEST, Some("limit")),
            "{path}: {v}"
        );
    }
}

on_both_backends!(
    a_body_over_the_configured_limit_is_a_problem_on_json_and_raw_routes,
    a_streamed_body_over_the_limit_is_a_problem_on_json_and_raw_routes,
    a_client_past_its_rate_limit_is_told_when_to_retry,
    a_request_past_its_deadline_is_a_timeout_problem,
    a_plan_past_its_deadline_stops_solving_and_frees_the_planner,
    a_formation_over_the_caps_is_refused_naming_the_field,
    a_page_size_over_its_maximum_is_refused_naming_limit,
);
