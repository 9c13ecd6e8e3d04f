#![allow(clippy::unwrap_used, clippy::expect_used)]
//! `/api/v1/satellites` over HTTP on both backends: create (stamped on the service clock), name
//! conflicts, Alpha-5 catalog numbers, field validation, read, list, update, and not found.

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::{Value, json};

use common::Client;
use common::world::{E0, at, cubesat};
use dragfleet::ops::{Context, ManualClock};
use dragfleet::storage::Storage;

/// The router over a store, the service clock held at E0.
fn client(store: Arc<dyn Storage>) -> Client {
    Client::new(&Context::new(store).with_clock(Arc::new(ManualClock::new(&at(E0)))))
}

/// POST a satellite, which must be created.
async fn create(c: &Client, body: &Value) -> Value {
    let (s, v) = c.post_json("/api/v1/satellites", body).await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    v
}

/// The ISS as a CubeSat: its name and catalog number are what the tests look for.
fn iss() -> Value {
    cubesat("ISS (ZARYA)", 25544)
}

async fn a_satellite_is_created_stamped_in_utc_on_the_service_clock(store: Arc<dyn Storage>) {
    let c = client(store);
    let v = create(&c, &iss()).await;
    let created = v["created_at"].as_str().unwrap();
    assert!(created.ends_with('Z'), "{v}");
    assert_eq!(at(created), at(E0), "{v}");
}

async fn a_satellite_with_a_taken_name_is_a_conflict(store: Arc<dyn Storage>) {
    let c = client(store);
    create(&c, &iss()).await;
    let (s, v) = c
        .post_json("/api/v1/satellites", &cubesat("ISS (ZARYA)", 25545))
        .await;
    assert_eq!(s, StatusCode::CONFLICT, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:conflict");
}

async fn an_alpha_5_catalog_number_is_stored_as_its_integer(store: Arc<dyn Storage>) {
    let c = client(store);
    let mut body = cubesat("alpha-five", 0);
    body["norad_id"] = json!("A0000");
    let a5 = create(&c, &body).await;
    assert_eq!(a5["norad_id"], 100_000, "Alpha-5 A0000 = 100000");
}

async fn a_low_drag_area_above_the_high_one_is_refused_naming_the_field(store: Arc<dyn Storage>) {
    let c = client(store);
    let mut bad = cubesat("bad", 1);
    bad["area_low_m2"] = json!(1.0);
    let (s, v) = c.post_json("/api/v1/satellites", &bad).await;
    assert_eq!(s, StatusCode::BAD_REQUEST, "{v}");
    assert_eq!(v["field"], "area_low_m2");
}

async fn a_satellite_missing_a_required_field_is_refused_naming_it(store: Arc<dyn Storage>) {
    let c = client(store);
    let (s, v) = c.post_json("/api/v1/satellites", &json!({"name": "x"})).await;
    assert_eq!(s, StatusCode::BAD_REQUEST, "{v}");
    assert_eq!(v["field"], "mass_kg", "{v}");
}

async fn a_satellite_is_read_back_by_its_id(store: Arc<dyn Storage>) {
    let c = client(store);
    let id = create(&c, &iss()).await["id"].as_i64().unwrap();
    let (s, v) = c.get(&format!("/api/v1/satellites/{id}")).await;
    assert_eq!(
        (s, v["name"].as_str()),
        (StatusCode::OK, Some("ISS (ZARYA)")),
        "{v}"
    );
}

async fn the_satellites_are_listed(store: Arc<dyn Storage>) {
    let c = client(store);
    create(&c, &iss()).await;
    create(&c, &cubesat("alpha-five", 100_000)).await;
    let (s, v) = c.get("/api/v1/satellites").await;
    assert_eq!((s, v.as_array().unwrap().len()), (StatusCode::OK, 2), "{v}");
}

async fn a_satellite_is_updated_in_place(store: Arc<dyn Storage>) {
    let c = client(store);
    let id = create(&c, &iss()).await["id"].as_i64().unwrap();
    let mut upd = iss();
    upd["cospar_id"] = json!("1998-067A");
    let (s, v) = c.put_json(&format!("/api/v1/satellites/{id}"), &upd).await;
    assert_eq!(
        (s, v["cospar_id"].as_str()),
        (StatusCode::OK, Some("1998-067A")),
        "{v}"
    );
    let (_, v) = c.get(&format!("/api/v1/satellites/{id}")).await;
    assert_eq!(v["cospar_id"], "1998-067A", "{v}");
}

async fn an_unknown_satellite_is_not_found(store: Arc<dyn Storage>) {
    let c = client(store);
    let (s, v) = c.get("/api/v1/satellites/999999").await;
    assert_eq!(s, StatusCode::NOT_FOUND, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:not-found");
}

async fn a_satellite_id_that_is_not_a_number_is_not_found(store: Arc<dyn Storage>) {
    let c = client(store);
    let (s, v) = c.get("/api/v1/satellites/iss").await;
    assert_eq!(s, StatusCode::NOT_FOUND, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:not-found");
}

on_both_backends!(
    a_satellite_is_created_stamped_in_utc_on_the_service_clock,
    a_satellite_with_a_taken_name_is_a_conflict,
    an_alpha_5_catalog_number_is_stored_as_its_integer,
    a_low_drag_area_above_the_high_one_is_refused_naming_the_field,
    a_satellite_missing_a_required_field_is_refused_naming_it,
    a_satellite_is_read_back_by_its_id,
    the_satellites_are_listed,
    a_satellite_is_updated_in_place,
    an_unknown_satellite_is_not_found,
    a_satellite_id_that_is_not_a_number_is_not_found,
);
