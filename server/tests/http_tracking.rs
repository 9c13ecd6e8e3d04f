#![allow(clippy::unwrap_used, clippy::expect_used)]
//! `POST /api/v1/tracking` and `GET /api/v1/satellites/{id}/states` over HTTP on both backends:
//! a TLE batch reported record by record, duplicates, the stored mean elements of Vallado's ISS
//! set, GPS states with their source and frame, and refused formats and windows.

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::{Value, json};

use common::Client;
use common::world::{E0, R0, at, cubesat, gps};
use dragfleet::ops::{Context, ManualClock};
use dragfleet::storage::Storage;

/// Vallado's SGP4 verification ISS element set (Vallado et al., "Revisiting Spacetrack Report #3",
/// AIAA 2006-6753, test case 25544), checksums as published.
const ISS_3LE: &str = "ISS (ZARYA)\n1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927\n2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537\n";

/// A TLE of a catalog number nobody registered.
const UNKNOWN_TLE: &str = "1 99999U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2922\n2 99999  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563532\n";

/// The router over a store, the service clock held at E0, and the ISS registered: its id.
async fn with_iss(store: Arc<dyn Storage>) -> (Client, i64) {
    let c = Client::new(&Context::new(store).with_clock(Arc::new(ManualClock::new(&at(E0)))));
    let (s, iss) = c
        .post_json("/api/v1/satellites", &cubesat("ISS (ZARYA)", 25544))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{iss}");
    (c, iss["id"].as_i64().unwrap())
}

/// POST a TLE body; the report.
async fn post_tle(c: &Client, body: &str) -> Value {
    let (s, r) = c.post_text("/api/v1/tracking", "text/plain", body).await;
    assert_eq!(s, StatusCode::OK, "{r}");
    r
}

/// A 3LE, the same set with a bad checksum, and an unknown satellite: one batch; its report.
async fn mixed_batch(c: &Client) -> Value {
    let bad_checksum = ISS_3LE.replace("0  2927", "0  2928");
    post_tle(c, &format!("{ISS_3LE}{bad_checksum}{UNKNOWN_TLE}")).await
}

fn rejected(report: &Value) -> Vec<Value> {
    report["records"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|x| x["status"] == "rejected")
        .cloned()
        .collect()
}

/// The ISS's states in September 2008, after ingesting its 3LE.
async fn iss_states(store: Arc<dyn Storage>) -> Vec<Value> {
    let (c, id) = with_iss(store).await;
    post_tle(&c, ISS_3LE).await;
    let (s, st) = c
        .get(&format!(
            "/api/v1/satellites/{id}/states?from=2008-09-01T00:00:00Z&to=2008-10-01T00:00:00Z"
        ))
        .await;
    assert_eq!(s, StatusCode::OK, "{st}");
    st.as_array().unwrap().clone()
}

async fn a_tle_batch_reports_each_record_accepted_or_rejected(store: Arc<dyn Storage>) {
    let (c, _) = with_iss(store).await;
    let r = mixed_batch(&c).await;
    assert_eq!(
        (
            r["accepted"].as_i64(),
            r["duplicate"].as_i64(),
            r["rejected"].as_i64()
        ),
        (Some(1), Some(0), Some(2)),
        "{r}"
    );
}

async fn a_bad_checksum_is_rejected_with_its_line_and_column(store: Arc<dyn Storage>) {
    let (c, _) = with_iss(store).await;
    let r = mixed_batch(&c).await;
    let rejected = rejected(&r);
    assert_eq!(rejected[0]["error"]["field"], "checksum", "{r}");
    assert_eq!(rejected[0]["error"]["column"], 69, "{r}");
    assert_eq!(
        rejected[0]["error"]["line"], 5,
        "line 2 of the second set is line 5 of the body"
    );
}

async fn a_tle_of_an_unknown_satellite_is_rejected_naming_the_satellite(store: Arc<dyn Storage>) {
    let (c, _) = with_iss(store).await;
    let r = mixed_batch(&c).await;
    assert_eq!(rejected(&r)[1]["error"]["field"], "satellite", "{r}");
}

async fn re_posting_a_tle_creates_nothing(store: Arc<dyn Storage>) {
    let (c, _) = with_iss(store).await;
    post_tle(&c, ISS_3LE).await;
    let r = post_tle(&c, ISS_3LE).await;
    assert_eq!(
        (r["accepted"].as_i64(), r["duplicate"].as_i64()),
        (Some(0), Some(1)),
        "re-posting creates nothing"
    );
}

async fn a_tle_state_is_stored_at_its_epoch(store: Arc<dyn Storage>) {
    let st = iss_states(store).await;
    assert_eq!(st.len(), 1);
    // Epoch 08264.51782528 = 2008-09-20 12:25:40.104 UTC (day 264 of 2008 is 20 September).
    assert!(
        st[0]["epoch"]
            .as_str()
            .unwrap()
            .starts_with("2008-09-20T12:25:40.10"),
        "{}",
        st[0]["epoch"]
    );
}

async fn a_tle_state_has_the_semi_major_axis_of_keplers_third_law(store: Arc<dyn Storage>) {
    let st = iss_states(store).await;
    // Mean motion 15.72125391 rev/day → a ≈ 6730.9 km (Kepler's third law with SGP4's Kozai
    // mean motion); dragfleet's mean a agrees within 2 km.
    let a_km = st[0]["mean_elements"]["a_m"].as_f64().unwrap() / 1e3;
    let n = 15.721_253_91 * std::f64::consts::TAU / 86_400.0;
    let kepler_km = (3.986_004_418e14 / (n * n)).cbrt() / 1e3;
    assert!((a_km - kepler_km).abs() < 2.0, "{a_km} vs {kepler_km}");
}

async fn a_tle_state_keeps_the_tles_inclination(store: Arc<dyn Storage>) {
    let st = iss_states(store).await;
    // Mean i in TEME of the epoch: the TLE's 51.6416° (Kozai mean) within 0.01° (our one-orbit mean
    // differs from SGP4's by O(J2) terms far smaller than that).
    assert!(
        (st[0]["mean_elements"]["inclination_deg"].as_f64().unwrap() - 51.6416).abs() < 0.01,
        "{}",
        st[0]
    );
}

async fn a_states_window_that_is_not_an_instant_is_refused_naming_the_parameter(store: Arc<dyn Storage>) {
    let (c, id) = with_iss(store).await;
    let (s, v) = c
        .get(&format!("/api/v1/satellites/{id}/states?from=yesterday"))
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("from")),
        "{v}"
    );
}

async fn gps_states_are_stored_with_their_source_and_frame(store: Arc<dyn Storage>) {
    let (c, _) = with_iss(store).await;
    let (_, sat_a) = c.post_json("/api/v1/satellites", &cubesat("cube-a", 70001)).await;
    c.post_json("/api/v1/satellites", &cubesat("cube-b", 70002)).await;
    // GPS states for two CubeSats at 440 km, the second 100 m lower (GCRF).
    let gps = json!({"states": [gps(70001, E0, R0, 0.0), gps(70002, E0, R0 - 100.0, 0.0)]});
    let (s, r) = c
        .post_text(
            "/api/v1/tracking?format=gps&source=test",
            "application/json",
            &gps.to_string(),
        )
        .await;
    assert_eq!((s, r["accepted"].as_i64()), (StatusCode::OK, Some(2)), "{r}");
    let (_, st) = c.get(&format!("/api/v1/satellites/{}/states", sat_a["id"])).await;
    assert_eq!(
        (st[0]["source"].as_str(), st[0]["frame"].as_str()),
        (Some("test"), Some("GCRF")),
        "{st}"
    );
}

async fn an_unknown_format_is_refused_naming_the_parameter(store: Arc<dyn Storage>) {
    let (c, _) = with_iss(store).await;
    let (s, v) = c
        .post_text("/api/v1/tracking?format=fax", "text/plain", "x")
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("format")),
        "{v}"
    );
}

async fn a_gps_body_that_is_not_a_state_is_a_422_with_the_report_inside(store: Arc<dyn Storage>) {
    let (c, _) = with_iss(store).await;
    let (s, r) = c
        .post_text(
            "/api/v1/tracking?format=gps",
            "application/json",
            "{\"epoch\": 3}",
        )
        .await;
    // Nothing in the upload could be read: a problem carrying the per-record report.
    assert_eq!(
        (s, r["report"]["rejected"].as_i64()),
        (StatusCode::UNPROCESSABLE_ENTITY, Some(1)),
        "{r}"
    );
}

on_both_backends!(
    a_tle_batch_reports_each_record_accepted_or_rejected,
    a_bad_checksum_is_rejected_with_its_line_and_column,
    a_tle_of_an_unknown_satellite_is_rejected_naming_the_satellite,
    re_posting_a_tle_creates_nothing,
    a_tle_state_is_stored_at_its_epoch,
    a_tle_state_has_the_semi_major_axis_of_keplers_third_law,
    a_tle_state_keeps_the_tles_inclination,
    a_states_window_that_is_not_an_instant_is_refused_naming_the_parameter,
    gps_states_are_stored_with_their_source_and_frame,
    an_unknown_format_is_refused_naming_the_parameter,
    a_gps_body_that_is_not_a_state_is_a_422_with_the_report_inside,
);
