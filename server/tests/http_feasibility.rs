#![allow(clippy::unwrap_used, clippy::expect_used)]
//! `GET /api/v1/feasibility` over HTTP on both backends: the paper's k4 per revolution, the
//! paper's target (ΔΩ_f and the bang-bang minimum time from the answer's own k1, k3), and a
//! refused altitude.

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::Value;

use common::Client;
use dragfleet::ops::Context;
use dragfleet::storage::Storage;

async fn get(store: Arc<dyn Storage>, query: &str) -> (StatusCode, Value) {
    Client::new(&Context::new(store))
        .get(&format!("/api/v1/feasibility?{query}"))
        .await
}

/// The paper's target: Δθ* = 720° (Δθ_f = 0, ℓ = 2) within ±10 km, at 440 km / 51.5°.
async fn papers_target(store: Arc<dyn Storage>) -> Value {
    let (s, v) = get(
        store,
        "altitude_km=440&inclination_deg=51.5&dtheta_f_deg=0&l=2&da_min_km=-10&da_max_km=10",
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    v
}

async fn the_node_drift_per_revolution_is_the_papers_k4(store: Arc<dyn Storage>) {
    let (s, v) = get(store, "altitude_km=440&inclination_deg=51.5").await;
    assert_eq!(s, StatusCode::OK, "{v}");
    // Paper k4 per revolution (−0.743°).
    assert!(
        (v["draan_per_revolution_deg"].as_f64().unwrap() + 0.743).abs() < 0.005,
        "{v}"
    );
}

async fn the_papers_target_ends_two_revolutions_of_k4_apart_in_node(store: Arc<dyn Storage>) {
    let v = papers_target(store).await;
    // ΔΩ_f = 2·(−0.743)° (design.md: −1.486°).
    assert!(
        (v["target"]["draan_f_deg"].as_f64().unwrap() + 1.486).abs() < 0.01,
        "{v}"
    );
}

async fn the_papers_target_takes_the_bang_bang_minimum_time(store: Arc<dyn Storage>) {
    let v = papers_target(store).await;
    // The bang-bang minimum derived here from the answer's own k1, k3: ramp |Δa| up at the full
    // differential rate r = |k3|(u_max − u_min) to the 10 km bound (t_r = A/r, covering
    // |k1| r t_r²), hold it while Δθ grows at |k1| A, ramp back.
    let (k1, k3) = (
        v["k1_rad_per_m_s"].as_f64().unwrap().abs(),
        v["k3_m_per_s"].as_f64().unwrap().abs(),
    );
    let (rate, bound, target) = (k3 * (1.0 - 0.2), 10e3, 4.0 * std::f64::consts::PI);
    let ramp = bound / rate;
    assert!(k1 * rate * ramp * ramp < target, "the bound is reached");
    let time = 2.0 * ramp + (target - k1 * rate * ramp * ramp) / (k1 * bound);
    assert!(
        (v["target"]["time_s"].as_f64().unwrap() - time).abs() < 1e-6 * time,
        "{v} vs {time}"
    );
}

async fn the_papers_target_reaches_the_da_bound(store: Arc<dyn Storage>) {
    let v = papers_target(store).await;
    assert_eq!(v["target"]["reaches_da_bound"], true, "{v}");
}

async fn a_negative_altitude_is_refused_naming_the_field(store: Arc<dyn Storage>) {
    let (s, v) = get(store, "altitude_km=-3&inclination_deg=51.5").await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("altitude_km")),
        "{v}"
    );
}

on_both_backends!(
    the_node_drift_per_revolution_is_the_papers_k4,
    the_papers_target_ends_two_revolutions_of_k4_apart_in_node,
    the_papers_target_takes_the_bang_bang_minimum_time,
    the_papers_target_reaches_the_da_bound,
    a_negative_altitude_is_refused_naming_the_field,
);
