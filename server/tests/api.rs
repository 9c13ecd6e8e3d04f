#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The HTTP API through the router (`oneshot`), one generic suite run on SQLite and on PostgreSQL
//! (`DRAGFLEET_TEST_POSTGRES_URL`; skipped with a printed reason where it is unset).

mod common;

use axum::http::StatusCode;
use serde_json::{Value, json};

use common::{Client, postgres_store, sqlite_store};

/// Vallado's SGP4 verification ISS element set (Vallado et al., "Revisiting Spacetrack Report #3",
/// AIAA 2006-6753, test case 25544), checksums as published.
const ISS_3LE: &str = "ISS (ZARYA)\n1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927\n2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537\n";

fn cubesat(name: &str, norad: Value) -> Value {
    json!({ "name": name, "norad_id": norad, "mass_kg": 1.5, "drag_coefficient": 2.2, "area_high_m2": 0.075, "area_low_m2": 0.015 })
}

async fn suite(c: Client) {
    // Health.
    let (s, v) = c.get("/healthz").await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(v["status"], "ok");
    let (s, v) = c.get("/readyz").await;
    assert_eq!(s, StatusCode::OK, "{v}");

    // Satellites: create, conflict, Alpha-5, validation, get, list, update, 404.
    let (s, iss) = c
        .post_json("/api/v1/satellites", &cubesat("ISS (ZARYA)", json!(25544)))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{iss}");
    assert!(iss["created_at"].as_str().unwrap().ends_with('Z'));
    let (s, v) = c
        .post_json("/api/v1/satellites", &cubesat("ISS (ZARYA)", json!(25545)))
        .await;
    assert_eq!(s, StatusCode::CONFLICT, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:conflict");
    let (s, a5) = c
        .post_json("/api/v1/satellites", &cubesat("alpha-five", json!("A0000")))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{a5}");
    assert_eq!(a5["norad_id"], 100_000, "Alpha-5 A0000 = 100000");
    let mut bad = cubesat("bad", json!(1));
    bad["area_low_m2"] = json!(1.0);
    let (s, v) = c.post_json("/api/v1/satellites", &bad).await;
    assert_eq!(s, StatusCode::BAD_REQUEST);
    assert_eq!(v["field"], "area_low_m2");
    let (s, v) = c.post_json("/api/v1/satellites", &json!({"name": "x"})).await;
    assert_eq!(s, StatusCode::BAD_REQUEST);
    assert_eq!(v["field"], "mass_kg", "{v}");
    let id = iss["id"].as_i64().unwrap();
    let (s, v) = c.get(&format!("/api/v1/satellites/{id}")).await;
    assert_eq!((s, v["name"].as_str()), (StatusCode::OK, Some("ISS (ZARYA)")));
    let (s, v) = c.get("/api/v1/satellites").await;
    assert_eq!((s, v.as_array().unwrap().len()), (StatusCode::OK, 2));
    let mut upd = cubesat("ISS (ZARYA)", json!(25544));
    upd["cospar_id"] = json!("1998-067A");
    let (s, v) = c.put_json(&format!("/api/v1/satellites/{id}"), &upd).await;
    assert_eq!(
        (s, v["cospar_id"].as_str()),
        (StatusCode::OK, Some("1998-067A")),
        "{v}"
    );
    let (s, v) = c.get("/api/v1/satellites/999999").await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    assert_eq!(v["type"], "urn:dragfleet:problem:not-found");

    // Tracking: a 3LE, its duplicate, a bad checksum, an unknown satellite — one batch.
    let bad_checksum = ISS_3LE.replace("0  2927", "0  2928");
    let unknown = "1 99999U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2922\n2 99999  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563532\n";
    let batch = format!("{ISS_3LE}{bad_checksum}{unknown}");
    let (s, r) = c.post_text("/api/v1/tracking", "text/plain", &batch).await;
    assert_eq!(s, StatusCode::OK, "{r}");
    assert_eq!(
        (
            r["accepted"].as_i64(),
            r["duplicate"].as_i64(),
            r["rejected"].as_i64()
        ),
        (Some(1), Some(0), Some(2)),
        "{r}"
    );
    let rejected: Vec<&Value> = r["records"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|x| x["status"] == "rejected")
        .collect();
    assert_eq!(rejected[0]["error"]["field"], "checksum");
    assert_eq!(rejected[0]["error"]["column"], 69);
    assert_eq!(
        rejected[0]["error"]["line"], 5,
        "line 2 of the second set is line 5 of the body"
    );
    assert_eq!(rejected[1]["error"]["field"], "satellite");
    let (_, r) = c.post_text("/api/v1/tracking", "text/plain", ISS_3LE).await;
    assert_eq!(
        (r["accepted"].as_i64(), r["duplicate"].as_i64()),
        (Some(0), Some(1)),
        "re-posting creates nothing"
    );
    // Epoch 08264.51782528 = 2008-09-20 12:25:40.104 UTC (day 264 of 2008 is 20 September).
    let (s, st) = c
        .get(&format!(
            "/api/v1/satellites/{id}/states?from=2008-09-01T00:00:00Z&to=2008-10-01T00:00:00Z"
        ))
        .await;
    assert_eq!(s, StatusCode::OK, "{st}");
    let st = st.as_array().unwrap();
    assert_eq!(st.len(), 1);
    assert!(
        st[0]["epoch"]
            .as_str()
            .unwrap()
            .starts_with("2008-09-20T12:25:40.10"),
        "{}",
        st[0]["epoch"]
    );
    // Mean motion 15.72125391 rev/day → a ≈ 6730.9 km (Kepler's third law with SGP4's Kozai
    // mean motion); dragfleet's mean a agrees within 2 km.
    let a_km = st[0]["mean_elements"]["a_m"].as_f64().unwrap() / 1e3;
    let n = 15.721_253_91 * std::f64::consts::TAU / 86_400.0;
    let kepler_km = (3.986_004_418e14 / (n * n)).cbrt() / 1e3;
    assert!((a_km - kepler_km).abs() < 2.0, "{a_km} vs {kepler_km}");
    // Mean i in TEME of the epoch: the TLE's 51.6416° (Kozai mean) within 0.01° (our one-orbit mean
    // differs from SGP4's by O(J2) terms far smaller than that).
    assert!(
        (st[0]["mean_elements"]["inclination_deg"].as_f64().unwrap() - 51.6416).abs() < 0.01,
        "{}",
        st[0]
    );
    let (s, v) = c
        .get(&format!("/api/v1/satellites/{id}/states?from=yesterday"))
        .await;
    assert_eq!((s, v["field"].as_str()), (StatusCode::BAD_REQUEST, Some("from")));

    // GPS states for two CubeSats at 440 km, the second 100 m lower (GCRF).
    let (_, sat_a) = c
        .post_json("/api/v1/satellites", &cubesat("cube-a", json!(70001)))
        .await;
    let (_, sat_b) = c
        .post_json("/api/v1/satellites", &cubesat("cube-b", json!(70002)))
        .await;
    let r0 = 6_378_137.0 + 440e3;
    let i = 51.5_f64.to_radians();
    let state = |norad: i64, r: f64| {
        let v = (3.986_004_418e14_f64 / r).sqrt();
        json!({"norad_id": norad, "epoch": "2026-12-01T00:00:00Z", "frame": "GCRF",
               "position_m": [r, 0.0, 0.0], "velocity_m_s": [0.0, v * i.cos(), v * i.sin()]})
    };
    let gps = json!({"states": [state(70001, r0), state(70002, r0 - 100.0)]});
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
    let (s, v) = c
        .post_text("/api/v1/tracking?format=fax", "text/plain", "x")
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("format"))
    );
    let (s, r) = c
        .post_text(
            "/api/v1/tracking?format=gps",
            "application/json",
            "{\"epoch\": 3}",
        )
        .await;
    assert_eq!((s, r["rejected"].as_i64()), (StatusCode::OK, Some(1)), "{r}");

    // Formations: validation against physics, then create and read the state.
    let chief = sat_a["id"].as_i64().unwrap();
    let member = sat_b["id"].as_i64().unwrap();
    let formation = |extra: Value| {
        let mut f = json!({"name": "pair", "chief_id": chief, "members": [{"satellite_id": member, "dtheta_f_deg": 0.0, "l": 1}],
                           "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000});
        for (k, v) in extra.as_object().unwrap() {
            f[k] = v.clone();
        }
        f
    };
    // One revolution at ±10 km needs ≈ 661 orbits (analytic bang-bang, see the planner tests).
    let (s, v) = c
        .post_json("/api/v1/formations", &formation(json!({"horizon_orbits": 300})))
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::UNPROCESSABLE_ENTITY, Some("horizon_orbits")),
        "{v}"
    );
    assert!(
        v["detail"].as_str().unwrap().contains("nearest feasible horizon"),
        "{v}"
    );
    // ΔΩ = 1° is not on the fundamental limit for Δθ_f = 0 (k4·2π = −0.743° per revolution).
    let off_limit = json!({"members": [{"satellite_id": member, "dtheta_f_deg": 0.0, "draan_f_deg": -1.0}]});
    let (s, v) = c.post_json("/api/v1/formations", &formation(off_limit)).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert!(
        v["detail"].as_str().unwrap().contains("nearest feasible target"),
        "{v}"
    );
    let (s, v) = c
        .post_json(
            "/api/v1/formations",
            &formation(json!({"members": [{"satellite_id": chief, "l": 1}]})),
        )
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("members[0].satellite_id")),
        "{v}"
    );
    let (s, f) = c.post_json("/api/v1/formations", &formation(json!({}))).await;
    assert_eq!(s, StatusCode::CREATED, "{f}");
    assert!(
        (f["members"][0]["target_draan_deg"].as_f64().unwrap() + 0.743).abs() < 0.005,
        "{f}"
    );
    let fid = f["id"].as_i64().unwrap();
    let (s, fs) = c.get(&format!("/api/v1/formations/{fid}/state")).await;
    assert_eq!(s, StatusCode::OK, "{fs}");
    // The member was put 100 m (osculating, same phase) below the chief: mean Δa ≈ −100 m.
    let da = fs["members"][0]["da_m"].as_f64().unwrap();
    assert!((da + 100.0).abs() < 30.0, "{fs}");
    let (s, v) = c.get("/api/v1/formations").await;
    assert_eq!((s, v.as_array().unwrap().len()), (StatusCode::OK, 1));
    let (s, v) = c
        .put_json(
            &format!("/api/v1/formations/{fid}"),
            &formation(json!({"name": "pair-renamed", "replan_at_utc": "03:30"})),
        )
        .await;
    assert_eq!(
        (s, v["name"].as_str(), v["replan_at_utc"].as_str()),
        (StatusCode::OK, Some("pair-renamed"), Some("03:30")),
        "{v}"
    );
    let (s, v) = c
        .put_json(
            &format!("/api/v1/formations/{fid}"),
            &formation(json!({"replan_at_utc": "25:00"})),
        )
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("replan_at_utc")),
        "{v}"
    );
    let (s, v) = c.get(&format!("/api/v1/formations/{fid}")).await;
    assert_eq!(
        (s, v["name"].as_str()),
        (StatusCode::OK, Some("pair-renamed")),
        "a refused update changes nothing"
    );
    let (s, _) = c.get("/api/v1/formations/424242/state").await;
    assert_eq!(s, StatusCode::NOT_FOUND);

    // Plans: from the measured state (member 1 km... here 100 m below), stored, listed, immutable.
    let (s, p) = c
        .post_json(&format!("/api/v1/formations/{fid}/plans"), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{p}");
    assert_eq!(p["result"]["status"], "solved");
    // Rows of u: chief and member; N − 1 = 999 one-orbit controls each, within [u_min, u_max].
    let u = p["result"]["u"].as_array().unwrap();
    assert_eq!(u.len(), 2);
    assert_eq!(u[0].as_array().unwrap().len(), 999);
    assert!(
        u.iter()
            .flat_map(|r| r.as_array().unwrap())
            .all(|x| (0.2 - 1e-6..=1.0 + 1e-6).contains(&x.as_f64().unwrap()))
    );
    // The plan starts from the measured Δa (−100 m) and ends at rest, one revolution on (ℓ = 1).
    let da = p["result"]["da_m"][0].as_array().unwrap();
    assert!(
        (da[0].as_f64().unwrap() + 100.0).abs() < 30.0 && da.last().unwrap().as_f64().unwrap().abs() < 1e-3
    );
    let dth = p["result"]["dtheta_deg"][0].as_array().unwrap();
    assert!(
        (dth.last().unwrap().as_f64().unwrap() - 360.0).abs() < 1e-3,
        "{}",
        dth.last().unwrap()
    );
    assert!(
        p["result"]["predicted_completion"]
            .as_str()
            .unwrap()
            .ends_with('Z')
    );
    let pid = p["id"].as_i64().unwrap();
    let (s, list) = c.get(&format!("/api/v1/formations/{fid}/plans")).await;
    assert_eq!((s, list.as_array().unwrap().len()), (StatusCode::OK, 1));
    let (s, one) = c.get(&format!("/api/v1/plans/{pid}")).await;
    assert_eq!(
        (s, &one["result"]["objective"]),
        (StatusCode::OK, &p["result"]["objective"])
    );
    let (s, _) = c.post_json("/api/v1/formations/424242/plans", &json!({})).await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    let (s, _) = c.put_json(&format!("/api/v1/plans/{pid}"), &json!({})).await;
    assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED, "plans are immutable");

    // Feasibility: paper k4 per revolution (−0.743°).
    let (s, v) = c
        .get("/api/v1/feasibility?altitude_km=440&inclination_deg=51.5")
        .await;
    assert_eq!(s, StatusCode::OK);
    assert!((v["draan_per_revolution_deg"].as_f64().unwrap() + 0.743).abs() < 0.005);
    // With the paper's target (Δθ* = 720°, ±10 km): ΔΩ_f = 2·(−0.743)° (design.md: −1.486°), and
    // the bang-bang minimum derived here from the answer's own k1, k3: ramp |Δa| up at the full
    // differential rate r = |k3|(u_max − u_min) to the 10 km bound (t_r = A/r, covering
    // |k1| r t_r²), hold it while Δθ grows at |k1| A, ramp back.
    let (s, v) = c
        .get("/api/v1/feasibility?altitude_km=440&inclination_deg=51.5&dtheta_f_deg=0&l=2&da_min_km=-10&da_max_km=10")
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert!(
        (v["target"]["draan_f_deg"].as_f64().unwrap() + 1.486).abs() < 0.01,
        "{v}"
    );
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
    assert_eq!(v["target"]["reaches_da_bound"], true);
    let (s, v) = c
        .get("/api/v1/feasibility?altitude_km=-3&inclination_deg=51.5")
        .await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("altitude_km"))
    );

    // Metrics count what happened.
    let text = c.get_text("/metrics").await;
    assert!(text.contains("dragfleet_ingested_records_total 3"), "{text}");
    assert!(text.contains("dragfleet_planner_runs_total 1"), "{text}");
    assert!(text.contains(
        "dragfleet_http_requests_total{method=\"POST\",route=\"/api/v1/tracking\",status=\"200\"}"
    ));

    // Errors: unknown route, wrong media type, body too large — all problem+json.
    let (s, v) = c.get(&format!("/api/v1/satellites/{id}/states?bogus=1")).await;
    assert_eq!(
        (s, v["type"].as_str()),
        (StatusCode::BAD_REQUEST, Some("urn:dragfleet:problem:bad-request")),
        "{v}"
    );
    let (s, v) = c
        .get("/api/v1/feasibility?altitude_km=abc&inclination_deg=51.5")
        .await;
    assert_eq!(
        (s, v["status"].as_i64()),
        (StatusCode::BAD_REQUEST, Some(400)),
        "{v}"
    );
    let (s, v) = c.get("/api/v1/nothing").await;
    assert_eq!((s, v["status"].as_i64()), (StatusCode::NOT_FOUND, Some(404)));
    let (s, v) = c.post_text("/api/v1/tracking", "image/png", "x").await;
    assert_eq!(s, StatusCode::UNSUPPORTED_MEDIA_TYPE, "{v}");
    let huge = "x".repeat(common::BODY_LIMIT + 1);
    let (s, v) = c.post_text("/api/v1/tracking", "text/plain", &huge).await;
    assert_eq!(s, StatusCode::PAYLOAD_TOO_LARGE, "{v}");
    assert_eq!(v["type"], "urn:dragfleet:problem:payload-too-large");
}

#[tokio::test]
async fn the_api_suite_passes_on_sqlite() {
    let (store, _dir) = sqlite_store().await;
    suite(Client::new(store)).await;
}

#[tokio::test]
async fn the_api_suite_passes_on_postgres() {
    let Some((store, _guard)) = postgres_store().await else {
        return;
    };
    suite(Client::new(store)).await;
}

#[tokio::test]
async fn a_busy_planner_answers_503_with_retry_after() {
    use axum::body::Body;
    use axum::http::Request;
    use tower::ServiceExt;
    let (store, _dir) = sqlite_store().await;
    let state = dragfleet::api::AppState::new(store);
    let _held = state.planner.clone().try_acquire_owned().unwrap();
    let router = dragfleet::api::app(state, common::BODY_LIMIT);
    let resp = router
        .oneshot(
            Request::post("/api/v1/formations/1/plans")
                .body(Body::empty())
                .unwrap(),
        )
        .await
        .unwrap();
    assert_eq!(resp.status(), StatusCode::SERVICE_UNAVAILABLE);
    assert_eq!(
        resp.headers().get("retry-after").and_then(|v| v.to_str().ok()),
        Some("10")
    );
    assert_eq!(
        resp.headers().get("content-type").and_then(|v| v.to_str().ok()),
        Some("application/problem+json")
    );
}
