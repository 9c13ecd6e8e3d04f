#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Input the physics forbids is refused at the boundary with the field named, on both backends
//! alike; an upload of which nothing could be read is a 422 problem with the report inside; an
//! operator quarantines a tracking record (kept, audited, out of state and planning) and releases
//! it; the OMM XML reader does work linear in its input.

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use proptest::prelude::*;
use serde_json::{Value, json};

use common::Client;
use common::world::{E0, MU, R0, at, cubesat, gps};
use dragfleet::ingest::tle::{checksum, parse_tle_text};
use dragfleet::ingest::{ParsedRecord, parse_omm_xml_counted};
use dragfleet::model::formation::FormationInput;
use dragfleet::ops::{Context, ManualClock};
use dragfleet::storage::Storage;

/// Vallado's SGP4 verification ISS element set (Vallado et al., "Revisiting Spacetrack Report #3",
/// AIAA 2006-6753, test case 25544), checksums as published.
const ISS_L1: &str = "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927";
const ISS_L2: &str = "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537";

/// Earth's equatorial radius (WGS-84) [m].
const R_EARTH: f64 = 6_378_137.0;

/// `line` with columns `from..from+text.len()` (1-based) replaced and the checksum recomputed
/// (the TLE checksum: digits count their value, '-' counts 1, modulo 10).
fn edit(line: &str, from: usize, text: &str) -> String {
    let mut s = line[..68].to_owned();
    s.replace_range(from - 1..from - 1 + text.len(), text);
    let c = checksum(&s);
    s.push(char::from(b'0' + c as u8));
    s
}

/// The router on a store, the service clock held at E0 (2027-01-03), the ISS (25544) and a
/// CubeSat (70001) registered.
async fn client(store: Arc<dyn Storage>) -> (Client, Context) {
    let ctx = Context::new(store).with_clock(Arc::new(ManualClock::new(&at(E0))));
    let c = Client::new(&ctx);
    for (name, norad) in [("ISS (ZARYA)", 25544), ("cube-a", 70001)] {
        let (s, v) = c.post_json("/api/v1/satellites", &cubesat(name, norad)).await;
        assert_eq!(s, StatusCode::CREATED, "{v}");
    }
    (c, ctx)
}

/// POST a TLE whose only record must be refused: 422 with the report inside; the rejection.
async fn refused_tle(c: &Client, l1: &str, l2: &str) -> Value {
    let (s, p) = c
        .post_text(
            "/api/v1/tracking",
            "text/plain",
            &format!("ISS (ZARYA)\n{l1}\n{l2}\n"),
        )
        .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{p}");
    assert_eq!(p["type"], "urn:dragfleet:problem:no-records", "{p}");
    assert_eq!(p["report"]["rejected"], 1, "{p}");
    p["report"]["records"][0]["error"].clone()
}

/// POST GPS states; (status, body).
async fn post_gps(c: &Client, states: Vec<Value>) -> (StatusCode, Value) {
    c.post_text(
        "/api/v1/tracking?format=gps",
        "application/json",
        &json!({ "states": states }).to_string(),
    )
    .await
}

/// The rejection of a GPS upload whose only state must be refused.
async fn refused_gps(c: &Client, state: Value) -> Value {
    let (s, p) = post_gps(c, vec![state]).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{p}");
    p["report"]["records"][0]["error"].clone()
}

async fn a_tle_at_99_revolutions_a_day_is_refused_naming_the_mean_motion(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    // Kepler's third law: n = 99 rev/day gives a = (μ/n²)^(1/3) ≈ 1,970 km, inside the Earth.
    let e = refused_tle(&c, ISS_L1, &edit(ISS_L2, 53, "99.00000000")).await;
    assert_eq!(e["field"], "mean_motion", "{e}");
    assert!(e["message"].as_str().unwrap().contains("inside the Earth"), "{e}");
}

async fn a_tle_at_inclination_200_degrees_is_refused_naming_the_inclination(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    // An inclination is the angle between two unit normals: 0° to 180°.
    let e = refused_tle(&c, ISS_L1, &edit(ISS_L2, 9, "200.0000")).await;
    assert_eq!(e["field"], "inclination", "{e}");
}

async fn a_tle_with_e_0_9_and_its_perigee_inside_the_earth_is_refused(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    // 15.72 rev/day: a ≈ 6,725 km; e = 0.9 puts the perigee at a(1 − e) ≈ 673 km from the centre.
    let e = refused_tle(&c, ISS_L1, &edit(ISS_L2, 27, "9000000")).await;
    assert_eq!(e["field"], "eccentricity", "{e}");
    assert!(e["message"].as_str().unwrap().contains("inside the Earth"), "{e}");
}

async fn a_tle_with_its_epoch_in_2056_is_refused_naming_the_epoch(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    // Two-digit TLE years 57–99 are 19xx, 00–56 are 20xx: "56264" is 2056-09-20, 29 years after
    // the service clock.
    let e = refused_tle(&c, &edit(ISS_L1, 19, "56264.51782528"), ISS_L2).await;
    assert_eq!(e["field"], "epoch", "{e}");
}

async fn vanguard_1_is_read_by_the_parser_but_refused_at_ingest_for_its_apogee(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    let (s, v) = c.post_json("/api/v1/satellites", &cubesat("VANGUARD 1", 5)).await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    // Vanguard 1 from Vallado's SGP4 verification set (AIAA 2006-6753, case 00005): n = 10.824
    // rev/day gives a = (μ/n²)^(1/3) ≈ 8,620 km and, with e = 0.186, an apogee near 3,860 km
    // altitude, far above the drag model's 1000 km.
    let (l1, l2) = (
        "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753",
        "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667",
    );
    assert!(parse_tle_text(&format!("{l1}\n{l2}\n"))[0].is_ok());
    let (s, p) = c
        .post_text("/api/v1/tracking", "text/plain", &format!("{l1}\n{l2}\n"))
        .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{p}");
    let e = &p["report"]["records"][0]["error"];
    assert!(e["message"].as_str().unwrap().contains("apogee"), "{e}");
}

async fn a_gps_state_above_escape_speed_is_refused_on_both_backends(store: Arc<dyn Storage>) {
    let (c, ctx) = client(store).await;
    // Escape speed at r: sqrt(2μ/r) (vis-viva with a → ∞); 1 % above it is a hyperbola.
    let v = 1.01 * (2.0 * MU / R0).sqrt();
    let state = json!({"norad_id": 70001, "epoch": E0, "frame": "GCRF",
                       "position_m": [R0, 0, 0], "velocity_m_s": [0, v, 0]});
    let e = refused_gps(&c, state).await;
    assert_eq!(e["field"], "velocity_m_s", "{e}");
    let sat = ctx.store.satellite_by_norad(70001).await.unwrap().unwrap();
    assert!(ctx.store.latest_tracking(sat.id).await.unwrap().is_none());
}

async fn a_gps_state_whose_perigee_is_below_100_km_is_refused(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    // At apogee r_a = R0 (440 km altitude) with v = sqrt(μ (2/r_a − 1/a)): choosing the perigee at
    // 50 km altitude gives a = (r_a + r_p)/2.
    let (ra, rp) = (R0, R_EARTH + 50e3);
    let v = (MU * (2.0 / ra - 2.0 / (ra + rp))).sqrt();
    let state = json!({"norad_id": 70001, "epoch": E0, "frame": "GCRF",
                       "position_m": [ra, 0, 0], "velocity_m_s": [0, v, 0]});
    let e = refused_gps(&c, state).await;
    assert_eq!(e["field"], "velocity_m_s", "{e}");
}

async fn gps_epochs_in_the_years_1000_and_9999_are_refused_naming_the_epoch(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    // 1000 is before Sputnik 1 (1957-10-04), 9999 far after the service clock.
    for epoch in ["1000-01-01T00:00:00Z", "9999-01-01T00:00:00Z"] {
        let mut s = gps(70001, E0, R0, 0.0);
        s["epoch"] = json!(epoch);
        let e = refused_gps(&c, s).await;
        assert_eq!(e["field"], "epoch", "{epoch}: {e}");
    }
}

async fn an_epoch_up_to_a_day_after_the_service_clock_is_accepted(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    // E0 + 23 h: inside the one-day allowance for predicted element sets.
    let (s, r) = post_gps(&c, vec![gps(70001, "2027-01-04T11:00:00Z", R0, 0.0)]).await;
    assert_eq!((s, r["accepted"].as_i64()), (StatusCode::OK, Some(1)), "{r}");
}

async fn a_nul_character_is_refused_in_every_text_field_on_both_backends(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    let mut sat = cubesat("bad\u{0}name", 70009);
    let (s, v) = c.post_json("/api/v1/satellites", &sat).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("name")),
        "{v}"
    );
    sat["name"] = json!("bell\u{7}");
    let (s, v) = c.post_json("/api/v1/satellites", &sat).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("name")),
        "{v}"
    );
    // A state naming its satellite with a NUL in the name.
    let mut state = gps(70001, E0, R0, 0.0);
    state.as_object_mut().unwrap().remove("norad_id");
    state["name"] = json!("cube-a\u{0}");
    let e = refused_gps(&c, state).await;
    assert_eq!(e["field"], "name", "{e}");
    // The source label of an upload.
    let (s, v) = c
        .post_text(
            "/api/v1/tracking?format=gps&source=a%00b",
            "application/json",
            &gps(70001, E0, R0, 0.0).to_string(),
        )
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("source")),
        "{v}"
    );
}

async fn a_batch_with_one_good_record_stays_200_with_the_rest_rejected(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    let mut bad = gps(70001, E0, R0, 0.1);
    bad["epoch"] = json!("9999-01-01T00:00:00Z");
    let (s, r) = post_gps(&c, vec![gps(70001, E0, R0, 0.0), bad]).await;
    assert_eq!(s, StatusCode::OK, "{r}");
    assert_eq!(
        (r["accepted"].as_i64(), r["rejected"].as_i64()),
        (Some(1), Some(1)),
        "{r}"
    );
}

async fn a_body_that_is_not_json_or_has_no_element_set_is_a_422_with_the_report(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    for (ct, body) in [
        ("application/json", "this is not JSON"),
        ("text/plain", "hello\nworld\n"),
        ("application/xml", "<ndm></ndm>"),
        ("text/plain", ""),
    ] {
        let (s, p) = c.post_text("/api/v1/tracking", ct, body).await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{body:?}: {p}");
        assert_eq!(p["report"]["accepted"], 0, "{p}");
        assert!(p["report"]["rejected"].as_u64().unwrap() >= 1, "{p}");
    }
}

/// Two states of cube-a, at E0 and an hour later; their record ids.
async fn two_states(c: &Client) -> (i64, i64) {
    let (s, r) = post_gps(
        c,
        vec![
            gps(70001, E0, R0, 0.0),
            gps(70001, "2027-01-03T13:00:00Z", R0, 1.0),
        ],
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{r}");
    let id = |i: usize| r["records"][i]["record_id"].as_i64().unwrap();
    (id(0), id(1))
}

async fn a_quarantined_record_is_kept_and_listed_but_out_of_the_latest_state(store: Arc<dyn Storage>) {
    let (c, ctx) = client(store).await;
    let (first, second) = two_states(&c).await;
    let sat = ctx.store.satellite_by_norad(70001).await.unwrap().unwrap().id;
    let (s, v) = c
        .as_user("alice")
        .post_json(
            &format!("/api/v1/tracking/{second}/quarantine"),
            &json!({"reason": "epoch off by an hour"}),
        )
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["quarantine"]["by"], "alice", "{v}");
    assert_eq!(v["quarantine"]["reason"], "epoch off by an hour", "{v}");
    // Out of what states and plans use: the latest record is the first again.
    let latest = ctx.store.latest_tracking(sat).await.unwrap().unwrap();
    assert_eq!(latest.id, first);
    assert_eq!(
        ctx.store.tracking_between(sat, None, None).await.unwrap().len(),
        1
    );
    // Kept and shown in the satellite's tracking list, marked.
    let (s, list) = c.get(&format!("/api/v1/satellites/{sat}/states")).await;
    assert_eq!(s, StatusCode::OK, "{list}");
    let list = list.as_array().unwrap();
    assert_eq!(list.len(), 2);
    assert!(
        list[0]["quarantine"].is_null() && list[1]["quarantine"]["by"] == "alice",
        "{list:?}"
    );
    // Twice is a conflict.
    let (s, v) = c
        .post_json(
            &format!("/api/v1/tracking/{second}/quarantine"),
            &json!({"reason": "again"}),
        )
        .await;
    assert_eq!(s, StatusCode::CONFLICT, "{v}");
    // Released by another operator: in use again.
    let (s, v) = c
        .as_user("bob")
        .post_json(&format!("/api/v1/tracking/{second}/release"), &json!({}))
        .await;
    assert_eq!((s, v["quarantine"].is_null()), (StatusCode::OK, true), "{v}");
    assert_eq!(ctx.store.latest_tracking(sat).await.unwrap().unwrap().id, second);
    let (s, v) = c
        .post_json(&format!("/api/v1/tracking/{second}/release"), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CONFLICT, "{v}");
    // Audited on the satellite with the operators' names and the reason.
    let audit = ctx.store.list_audit(None, None, 20).await.unwrap();
    let q = audit.iter().find(|a| a.action == "tracking.quarantine").unwrap();
    let r = audit.iter().find(|a| a.action == "tracking.release").unwrap();
    assert_eq!((q.actor.as_str(), q.subject_id), ("alice", sat));
    assert_eq!(q.detail["reason"], "epoch off by an hour");
    assert_eq!(q.detail["record_id"], second);
    assert_eq!(r.actor, "bob");
}

async fn quarantine_needs_an_operator_a_reason_and_an_existing_record(store: Arc<dyn Storage>) {
    let (c, _) = client(store).await;
    let (_, second) = two_states(&c).await;
    let path = format!("/api/v1/tracking/{second}/quarantine");
    let (s, v) = c.anonymous().post_json(&path, &json!({"reason": "x"})).await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
    let (s, v) = c
        .as_role("vera", dragfleet::model::account::Role::Viewer)
        .post_json(&path, &json!({"reason": "x"}))
        .await;
    assert_eq!(s, StatusCode::FORBIDDEN, "a viewer cannot quarantine: {v}");
    let (s, v) = c.post_json(&path, &json!({})).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("reason")),
        "{v}"
    );
    let (s, v) = c.post_json(&path, &json!({"reason": "nul\u{0}"})).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("reason")),
        "{v}"
    );
    let (s, v) = c
        .post_json("/api/v1/tracking/999999/quarantine", &json!({"reason": "x"}))
        .await;
    assert_eq!(s, StatusCode::NOT_FOUND, "{v}");
    let (s, v) = c
        .anonymous()
        .post_json(&format!("/api/v1/tracking/{second}/release"), &json!({}))
        .await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
}

async fn a_far_future_record_once_quarantined_no_longer_blocks_the_satellite(store: Arc<dyn Storage>) {
    // A record stored before the epoch limit existed (written straight to the store, as an older
    // version would have) stays "latest" until quarantined.
    let (c, ctx) = client(store.clone()).await;
    let (first, _) = two_states(&c).await;
    let sat = ctx.store.satellite_by_norad(70001).await.unwrap().unwrap().id;
    let mut r = ctx.store.tracking_between(sat, None, None).await.unwrap()[0]
        .record
        .clone();
    r.epoch = at("2056-01-01T00:00:00Z");
    r.raw_sha256 = "f".repeat(64);
    let far = match store.insert_tracking(&[r], at(E0), "seeder").await.unwrap()[0] {
        dragfleet::model::tracking::InsertOutcome::Inserted(id) => id,
        other => panic!("{other:?}"),
    };
    assert_eq!(ctx.store.latest_tracking(sat).await.unwrap().unwrap().id, far);
    let (s, v) = c
        .post_json(
            &format!("/api/v1/tracking/{far}/quarantine"),
            &json!({"reason": "epoch in 2056"}),
        )
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_ne!(ctx.store.latest_tracking(sat).await.unwrap().unwrap().id, far);
    assert_ne!(first, far);
}

on_both_backends!(
    a_tle_at_99_revolutions_a_day_is_refused_naming_the_mean_motion,
    a_tle_at_inclination_200_degrees_is_refused_naming_the_inclination,
    a_tle_with_e_0_9_and_its_perigee_inside_the_earth_is_refused,
    a_tle_with_its_epoch_in_2056_is_refused_naming_the_epoch,
    a_gps_state_above_escape_speed_is_refused_on_both_backends,
    vanguard_1_is_read_by_the_parser_but_refused_at_ingest_for_its_apogee,
    a_gps_state_whose_perigee_is_below_100_km_is_refused,
    gps_epochs_in_the_years_1000_and_9999_are_refused_naming_the_epoch,
    an_epoch_up_to_a_day_after_the_service_clock_is_accepted,
    a_nul_character_is_refused_in_every_text_field_on_both_backends,
    a_batch_with_one_good_record_stays_200_with_the_rest_rejected,
    a_body_that_is_not_json_or_has_no_element_set_is_a_422_with_the_report,
    a_quarantined_record_is_kept_and_listed_but_out_of_the_latest_state,
    quarantine_needs_an_operator_a_reason_and_an_existing_record,
    a_far_future_record_once_quarantined_no_longer_blocks_the_satellite,
);

/// A formation body with one field overridden.
fn formation(key: &str, value: Value) -> FormationInput {
    let mut f = json!({"name": "pair", "chief_id": 1, "members": [{"satellite_id": 2, "l": 1}],
                       "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000});
    f[key] = value;
    serde_json::from_value(f).unwrap()
}

#[test]
fn a_formation_with_u_max_above_1_or_absurd_bounds_is_refused_naming_the_field() {
    // u = A/A_high: HIGH_DRAG (u = 1) is the most drag a satellite can fly.
    for (key, value, field) in [
        ("u_max", json!(1e300), "u_max"),
        ("u_max", json!(1.5), "u_max"),
        ("u_min", json!(0.0), "u_min"),
        ("da_max_km", json!(1e300), "da_max_km"),
        ("altitude_floor_km", json!(5000.0), "altitude_floor_km"),
        ("name", json!("pair\u{0}"), "name"),
    ] {
        let e = formation(key, value.clone()).check().unwrap_err();
        assert_eq!(e.field, field, "{key} = {value}: {e}");
    }
    assert!(formation("u_max", json!(1.0)).check().is_ok());
}

#[tokio::test]
async fn a_feasibility_query_with_a_mass_of_5e_324_kg_is_refused_naming_the_mass() {
    let s = common::sqlite().await;
    let c = Client::new(&Context::new(s.store.clone()));
    let (st, v) = c
        .get("/api/v1/feasibility?altitude_km=440&inclination_deg=51.5&mass_kg=5e-324")
        .await;
    assert_eq!(
        (st, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("mass_kg")),
        "{v}"
    );
    let (st, v) = c
        .get("/api/v1/feasibility?altitude_km=440&inclination_deg=51.5&u_max=1e300")
        .await;
    assert_eq!(
        (st, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("u_max")),
        "{v}"
    );
}

/// The scanner's work on `text`.
fn xml_work(text: &str) -> usize {
    let mut w = 0;
    let _ = parse_omm_xml_counted(text, &mut w);
    w
}

#[test]
fn the_omm_xml_reader_does_work_linear_in_its_input() {
    // The probe's body: `<omm></omm>` repeated. Four times the input is four times the work (a
    // quadratic reader would do sixteen times).
    for unit in [
        "<omm></omm>",
        "<omm>\n<a><b><c>1</c></b></a>\n</omm>\n",
        "<omm><x>",
    ] {
        let (w10, w40) = (xml_work(&unit.repeat(10_000)), xml_work(&unit.repeat(40_000)));
        let ratio = w40 as f64 / w10 as f64;
        assert!(
            (3.9..4.1).contains(&ratio),
            "{unit:?}: {w10} → {w40} (×{ratio:.2})"
        );
        assert!(
            w40 <= 8 * unit.len() * 40_000,
            "{unit:?}: {w40} steps for {} bytes",
            unit.len() * 40_000
        );
    }
}

/// Radius of perigee and apogee of an osculating state by vis-viva and the angular momentum.
fn apsides(p: &ParsedRecord) -> (f64, f64) {
    let (r, v) = (p.state.r_m.norm(), p.state.v_m_s.norm());
    let energy = v * v / 2.0 - MU / r;
    let a = -MU / (2.0 * energy);
    let h = p.state.r_m.cross(&p.state.v_m_s).norm();
    let e = (1.0 + 2.0 * energy * h * h / (MU * MU)).max(0.0).sqrt();
    (a * (1.0 - e), a * (1.0 + e))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Whatever mean motion, eccentricity and inclination a TLE states, a set the parser accepts
    /// is a bound orbit with its perigee at least 100 km up and an inclination in 0–180°.
    #[test]
    fn an_accepted_tle_is_a_bound_orbit_above_100_km(
        n in 0.5f64..99.0, e in 0u32..9_999_999, i in 0.0f64..999.0
    ) {
        let l2 = edit(ISS_L2, 53, &format!("{n:11.8}"));
        let l2 = edit(&l2, 27, &format!("{e:07}"));
        let l2 = edit(&l2, 9, &format!("{i:8.4}"));
        for r in parse_tle_text(&format!("{ISS_L1}\n{l2}\n")).into_iter().flatten() {
            let (rp, _) = apsides(&r);
            // SGP4's epoch state sits within tens of km of the mean orbit: a margin of 50 km.
            prop_assert!(rp - R_EARTH > 50e3, "n = {n}, e = {e}, i = {i}: perigee {} km", (rp - R_EARTH) / 1e3);
            prop_assert!(i <= 180.0);
        }
    }

    /// The XML reader never panics and stays linear on any text.
    #[test]
    fn the_omm_xml_reader_survives_any_text(s in "(<omm>|</omm>|<[a-z]{0,3}>|</[a-z]{0,3}>|[a-z0-9 .\n]{0,5}){0,60}") {
        let mut w = 0;
        let _ = parse_omm_xml_counted(&s, &mut w);
        prop_assert!(w <= 8 * s.len() + 8);
    }
}
