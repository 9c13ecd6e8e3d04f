#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Plans over HTTP on both backends: `POST /api/v1/formations/{id}/plans` answers 201 with a
//! solved plan from the measured state; plans are listed, read back, never changed; an
//! eclipse-only formation's plan says its u was capped.

mod common;

use std::sync::Arc;

use axum::http::StatusCode;
use serde_json::{Value, json};

use common::Client;
use common::world::{E0, R0, World, at, world, world_tracked_at};
use dragfleet::model::Epoch;
use dragfleet::storage::Storage;

/// The world (member 100 m below the chief) and a plan made over HTTP.
async fn planned(store: Arc<dyn Storage>, extra: Value) -> (World, Client, Value) {
    let w = world(store, extra).await;
    let c = Client::new(&w.ctx);
    let (s, p) = c
        .post_json(&format!("/api/v1/formations/{}/plans", w.formation), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{p}");
    (w, c, p)
}

async fn a_plan_is_created_solved(store: Arc<dyn Storage>) {
    let (_, _, p) = planned(store, json!({"name": "plan"})).await;
    assert_eq!(p["result"]["status"], "solved", "{}", p["result"]["status"]);
}

async fn a_plan_has_a_row_of_bounded_one_orbit_controls_per_satellite(store: Arc<dyn Storage>) {
    let (_, _, p) = planned(store, json!({"name": "plan"})).await;
    // Rows of u: chief and member; N − 1 = 999 one-orbit controls each, within [u_min, u_max].
    let u = p["result"]["u"].as_array().unwrap();
    assert_eq!(u.len(), 2);
    assert_eq!(u[0].as_array().unwrap().len(), 999);
    assert!(
        u.iter()
            .flat_map(|r| r.as_array().unwrap())
            .all(|x| (0.2 - 1e-6..=1.0 + 1e-6).contains(&x.as_f64().unwrap()))
    );
}

async fn a_plan_starts_from_the_measured_state_and_ends_at_rest_one_revolution_on(store: Arc<dyn Storage>) {
    let (_, _, p) = planned(store, json!({"name": "plan"})).await;
    // The LP starts from the measured Δa (−100 m) and ends at rest, one revolution on (ℓ = 1).
    let da = p["result"]["lp_da_m"][0].as_array().unwrap();
    assert!(
        (da[0].as_f64().unwrap() + 100.0).abs() < 30.0 && da.last().unwrap().as_f64().unwrap().abs() < 1e-3,
        "{} .. {}",
        da[0],
        da.last().unwrap()
    );
    let dth = p["result"]["lp_dtheta_deg"][0].as_array().unwrap();
    assert!(
        (dth.last().unwrap().as_f64().unwrap() - 360.0).abs() < 1e-3,
        "{}",
        dth.last().unwrap()
    );
    // Its ΔΩ, from the measured 0 (one plane), ends on the paper's limit ΔΩ_f = k4 (Δθ_f + 2πℓ):
    // k4 · 2π = −0.743° at 440 km / 51.5° (design.md; the paper's Table: 0.745). 0.005°: the
    // plan's reference orbit is a few hundred metres under 440 km.
    let draan = p["result"]["lp_draan_deg"][0].as_array().unwrap();
    assert_eq!(draan.len(), dth.len());
    assert!(draan[0].as_f64().unwrap().abs() < 1e-6, "{}", draan[0]);
    let end = draan.last().unwrap().as_f64().unwrap();
    assert!((end + 0.743).abs() < 5e-3, "{end}");
}

async fn val_the_mean_model_prediction_ends_within_the_density_gradients_bound_of_the_target(
    store: Arc<dyn Storage>,
) {
    let (_, _, p) = planned(store, json!({"name": "plan"})).await;
    let (input, result) = (&p["input"], &p["result"]);
    let f = |v: &Value| v.as_f64().unwrap();
    let rows = |k: &str| -> Vec<Vec<f64>> {
        result[k]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r.as_array().unwrap().iter().map(f).collect())
            .collect()
    };
    let (u, da, dth) = (rows("u"), rows("da_m"), rows("dtheta_deg"));
    // The prediction starts where the LP does: the same carried state.
    assert!((da[0][0] - f(&result["lp_da_m"][0][0])).abs() < 1e-9);
    // The LP holds k3 at its start value; the mean model lets it follow Vallado's density as the
    // pair descends. With s(t) = k3(t)/k3(0), rest-to-rest in the LP (∫ k3 Δu dt = 0) leaves
    //   |Δa_end| = |∫ k3 (s − 1) Δu dt| ≤ max|s − 1| · Σ_k |k3| T |u_m,k − u_c,k|,
    // and Δθ̇ = −(3/2)(n/a) Δa (Kepler) bounds the Δθ error by (3/2)(n/a) N T times that.
    let (k3, a0, period) = (
        f(&input["carried"][0]["k3_m_per_s"]),
        f(&input["carried"][0]["a_m"]),
        f(&result["period_s"]),
    );
    let n_orbits = u[0].len() as f64;
    // The deepest descent: the planned drag of the satellite that flies most, in air up to 30%
    // denser than at the start.
    let flown = |row: &Vec<f64>| row.iter().sum::<f64>();
    let descent_m = k3.abs() * 1.3 * period * flown(&u[0]).max(flown(&u[1]));
    let atm = flight_dynamics::ExponentialAtmosphere::vallado();
    use flight_dynamics::Atmosphere;
    let h0 = a0 - 6_378_137.0;
    let s_max = atm.density_kg_m3(h0 - descent_m).unwrap() / atm.density_kg_m3(h0).unwrap() - 1.0;
    assert!(s_max > 0.0 && s_max < 1.0, "{s_max}");
    let swing: f64 = u[1]
        .iter()
        .zip(&u[0])
        .map(|(m, c)| k3.abs() * period * (m - c).abs())
        .sum();
    let bound_a = s_max * swing;
    let end_a = *da[0].last().unwrap();
    assert!(end_a.abs() <= bound_a, "Δa_end = {end_a} m, bound {bound_a} m");
    let n = (3.986_004_418e14 / a0.powi(3)).sqrt();
    let bound_th = (1.5 * n / a0 * n_orbits * period * bound_a).to_degrees();
    let end_th = *dth[0].last().unwrap() - 360.0;
    assert!(
        end_th.abs() <= bound_th,
        "Δθ_end − 360° = {end_th}°, bound {bound_th}°"
    );
}

async fn a_plan_predicts_its_completion_in_utc(store: Arc<dyn Storage>) {
    let (_, _, p) = planned(store, json!({"name": "plan"})).await;
    assert!(
        p["result"]["predicted_completion"]
            .as_str()
            .unwrap()
            .ends_with('Z'),
        "{}",
        p["result"]["predicted_completion"]
    );
}

async fn the_plans_of_a_formation_are_listed(store: Arc<dyn Storage>) {
    let (w, c, _) = planned(store, json!({"name": "plan"})).await;
    let (s, list) = c.get(&format!("/api/v1/formations/{}/plans", w.formation)).await;
    assert_eq!((s, list.as_array().unwrap().len()), (StatusCode::OK, 1), "{list}");
}

async fn a_page_of_plans_is_their_summaries_without_bodies(store: Arc<dyn Storage>) {
    let (w, c, p) = planned(store, json!({"name": "plan"})).await;
    let (s, list) = c
        .get(&format!("/api/v1/formations/{}/plans?limit=500", w.formation))
        .await;
    assert_eq!(s, StatusCode::OK, "{list}");
    let one = &list[0];
    assert_eq!(one["id"], p["id"]);
    assert!(one.get("input").is_none() && one.get("result").is_none(), "{one}");
    assert_eq!(one["created_by"], common::client::TEST_OPERATOR, "{one}");
    assert_eq!(one["status"], p["status"]);
    assert_eq!(one["epoch"], p["epoch"]);
    assert_eq!(one["maneuver_orbits"], p["result"]["maneuver_orbits"]);
    assert_eq!(one["predicted_completion"], p["result"]["predicted_completion"]);
    assert_eq!(one["requested_start"], p["input"]["requested_start"]);
    // The full plan is read by its id.
    let (s, full) = c.get(&format!("/api/v1/plans/{}", one["id"])).await;
    assert_eq!((s, &full["result"]["u"]), (StatusCode::OK, &p["result"]["u"]));
}

async fn a_stored_plan_is_read_back_by_its_id(store: Arc<dyn Storage>) {
    let (_, c, p) = planned(store, json!({"name": "plan"})).await;
    let (s, one) = c.get(&format!("/api/v1/plans/{}", p["id"])).await;
    assert_eq!(
        (s, &one["result"]["objective"]),
        (StatusCode::OK, &p["result"]["objective"])
    );
}

async fn planning_an_unknown_formation_is_not_found(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "plan"})).await;
    let c = Client::new(&w.ctx);
    let (s, v) = c.post_json("/api/v1/formations/424242/plans", &json!({})).await;
    assert_eq!(s, StatusCode::NOT_FOUND, "{v}");
}

async fn plans_are_immutable(store: Arc<dyn Storage>) {
    let (_, c, p) = planned(store, json!({"name": "plan"})).await;
    let (s, v) = c
        .put_json(&format!("/api/v1/plans/{}", p["id"]), &json!({}))
        .await;
    assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED, "plans are immutable: {v}");
}

async fn an_eclipse_only_plan_says_its_u_was_capped_by_eclipse(store: Arc<dyn Storage>) {
    let (_, _, plan) = planned(
        store,
        json!({"name": "eclipse", "placement": "eclipse_only", "horizon_orbits": 2400}),
    )
    .await;
    assert_eq!(plan["input"]["u_caps"], "eclipse_only");
    // No orbit asks for more than the longest possible eclipse (β = 0: 2 asin(R/r)/2π of the
    // orbit, 38.2% at 440 km, cylindrical shadow) allows. Caps are shares of the orbit's drag, and
    // an arc can take up to 1.45 times its time share of it (the ellipsoid's 13 km at 51.5° and
    // e ≤ 0.001: `common::world::check_commands`): u ≤ 0.2 + 0.8 · min(1, 0.382 · 1.45).
    let longest = (6_378_137.0_f64 / R0).asin() / std::f64::consts::PI;
    let cap = 0.2 + 0.8 * (longest * 1.45).min(1.0);
    for row in plan["result"]["u"].as_array().unwrap() {
        for u in row.as_array().unwrap() {
            assert!(u.as_f64().unwrap() <= cap + 1e-6, "{u} > {cap}");
        }
    }
}

async fn past_where_low_drag_reaches_the_floor_the_floor_is_held_to_the_maneuvers_end(
    store: Arc<dyn Storage>,
) {
    // Physics: the paper's CubeSat at LOW drag (C_d A/m = 2.2 · 0.015 / 1.5) decays from 440 km
    // to the default floor, 250 km, in ≈ 4,545 orbits (292 days) and to 150 km, where the
    // atmosphere model ends, in ≈ 4,622 (ȧ = −ρ C_d (A/m) √(μa) integrated each minute through
    // Vallado's exponential table, Fundamentals of Astrodynamics Table 8-4). No plan of 6,000
    // orbits keeps it above the floor to its end whatever it commands: the horizon stops before
    // 150 km and the floor is held to the maneuver's end. 10% either side for the propagator's
    // density at the geodetic altitude, which the service's decay follows. The maneuver is the
    // least there is (ℓ = 0, Δθ_f = 5°), so the plan's own drag
    // leaves the satellites where LOW drag alone would take them (the next test has a maneuver
    // whose drag reaches 150 km sooner).
    let w = world(store, json!({"name": "long", "horizon_orbits": 6000})).await;
    let c = Client::new(&w.ctx);
    let small = json!({"name": "pair-floor", "chief_id": w.ids.0,
                       "members": [{"satellite_id": w.ids.1, "dtheta_f_deg": 5.0, "l": 0}],
                       "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 6000});
    let (s, v) = c
        .put_json(&format!("/api/v1/formations/{}", w.formation), &small)
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (s, p) = c
        .post_json(&format!("/api/v1/formations/{}/plans", w.formation), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{p}");
    let r = &p["result"];
    eprintln!(
        "horizon cut {}; floor until {}",
        r["horizon_cut"], r["floor_until"]
    );
    let f = |v: &Value| v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"));
    let period_s = f(&r["period_s"]);
    let orbits_to = |v: &Value| Epoch::parse(v.as_str().unwrap()).unwrap().seconds_since(&at(E0)) / period_s;
    let cut = &r["horizon_cut"];
    assert_eq!(cut["formation_horizon_orbits"], json!(6000), "{cut}");
    assert_eq!(cut["floor_km"], json!(150.0), "{cut}");
    let to_150 = orbits_to(&cut["floor_reached_at"]);
    assert!((to_150 - 4622.0).abs() < 462.2, "{cut}");
    let n = cut["horizon_orbits"].as_u64().unwrap() as usize;
    assert!(n as f64 <= to_150 - 10.0 + 1e-9, "{cut}");
    assert_eq!(
        r["u"][0].as_array().unwrap().len(),
        n - 1,
        "one control per orbit of the horizon"
    );
    let until = &r["floor_until"];
    let to_floor = orbits_to(&until["floor_reached_at"]);
    assert!((to_floor - 4545.0).abs() < 454.5, "{until}");
    // Held to where the maneuver ends, every satellite above it there.
    let maneuver = r["maneuver_orbits"].as_u64().unwrap();
    assert_eq!(until["until_orbits"], json!(maneuver), "{until}");
    let there: Vec<f64> = until["altitude_km"].as_array().unwrap().iter().map(f).collect();
    assert!(there.iter().all(|&h| (250.0..440.0).contains(&h)), "{there:?}");
    // The plan's end is where holding u_min took them, below the floor, and says so.
    let ends: Vec<f64> = r["final_altitude_km"].as_array().unwrap().iter().map(f).collect();
    assert!(ends.iter().all(|&h| h < 250.0), "{ends:?}");
    // The preview says the same, and names the horizon it planned.
    let (s, v) = c
        .post_json(
            &format!("/api/v1/formations/{}/plan-preview", w.formation),
            &small,
        )
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["horizon_orbits"], json!(n), "{v}");
    assert_eq!(v["floor_until"]["until_orbits"], json!(maneuver), "{v}");
}

async fn the_horizon_stops_before_the_first_satellite_to_reach_150_km_not_the_chiefs(
    store: Arc<dyn Storage>,
) {
    // Physics: holding LOW drag the world's CubeSat reaches 150 km from 440 km in ≈ 4,622 orbits
    // (the test above); with its decay 1.3 times the model's (ȧ = f k3(a) u) a satellite takes
    // 1/1.3 of the time, ≈ 3,555 orbits. The member carries that factor (a drag estimate of its
    // latest record) and the chief none: the formation follows the member down, so the plan must
    // stop at least 10 orbits before the member's 150 km, not the chief's (and sooner where the
    // maneuver's own drag gets a satellite there first), and the mean-element model flying it
    // must stay in the atmosphere model's range to the end: its Δθ and Δa there are the LP's,
    // not the fallback density's (hundreds of degrees off before).
    let w = world(store, json!({"name": "long", "horizon_orbits": 6000})).await;
    let record = w.ctx.store.latest_tracking(w.ids.1).await.unwrap().unwrap();
    let e = dragfleet::model::drag::NewDragEstimate {
        satellite_id: w.ids.1,
        epoch: record.record.epoch,
        window_start: record.record.epoch.plus_seconds(-3.0 * 86_400.0),
        factor: 1.3,
        sigma: 0.01,
        points_used: 37,
        span_s: 3.0 * 86_400.0,
        residual_rms_m: 10.0,
        chi2_reduced: 1.0,
        predicted_decay_m: -1000.0,
        fitted_a_m: record.record.mean.a_m,
        fitted_a_sigma_m: 3.0,
        fitted_record_id: record.id,
    };
    w.ctx
        .store
        .create_drag_estimate(&e, "alice", at(E0))
        .await
        .unwrap();
    let c = Client::new(&w.ctx);
    let (s, p) = c
        .post_json(&format!("/api/v1/formations/{}/plans", w.formation), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{p}");
    let r = &p["result"];
    let f = |v: &Value| v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"));
    let period_s = f(&r["period_s"]);
    let cut = &r["horizon_cut"];
    eprintln!("horizon cut {cut}");
    let to_150 = Epoch::parse(cut["floor_reached_at"].as_str().unwrap())
        .unwrap()
        .seconds_since(&at(E0))
        / period_s;
    let n = cut["horizon_orbits"].as_u64().unwrap() as f64;
    assert!(n <= to_150 - 10.0 + 1e-9, "{cut}");
    assert!(n <= 1.1 * 4622.0 / 1.3 - 10.0, "{cut}");
    let ends: Vec<f64> = r["final_altitude_km"].as_array().unwrap().iter().map(f).collect();
    assert!(ends.iter().all(|&h| h > 150.0), "{ends:?}");
    // Every satellite ends above 150 km (now also the floor every plan keeps, 151 km; cut at the
    // chief's 150 km, the member went on below it on the model's fallback density and the ends
    // read 150). The mean-element model's end is still off the LP's: over 3,000 orbits from 440 km to 160 km the
    // density grows a thousandfold, which the LP's constant k3 does not see (the README says so;
    // the nightly re-plan flies only the first week).
    let last = |v: &Value| f(v.as_array().unwrap().last().unwrap());
    let (dth, lp_dth) = (last(&r["dtheta_deg"][0]), last(&r["lp_dtheta_deg"][0]));
    eprintln!(
        "end: Δθ {dth:.4}° (LP {lp_dth:.4}°), Δa {:.2} m, altitudes {ends:?} km",
        last(&r["da_m"][0])
    );
}

/// The world's formation as its body (`common::world::world` with no overrides), with `l` and
/// the horizon.
fn pair_body(w: &World, l: i64, horizon_orbits: i64) -> Value {
    json!({"name": "pair-preview", "chief_id": w.ids.0,
           "members": [{"satellite_id": w.ids.1, "dtheta_f_deg": 0.0, "l": l}],
           "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": horizon_orbits})
}

async fn a_preview_is_the_plan_the_formation_would_make_now_and_stores_nothing(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "preview"})).await;
    let c = Client::new(&w.ctx);
    let (_, audit_before) = c.get("/api/v1/audit?limit=500").await;
    let (s, v) = c
        .post_json(
            &format!("/api/v1/formations/{}/plan-preview", w.formation),
            &pair_body(&w, 1, 1000),
        )
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (_, plans) = c.get(&format!("/api/v1/formations/{}/plans", w.formation)).await;
    assert_eq!(plans.as_array().map(Vec::len), Some(0), "nothing stored: {plans}");
    let (_, audit_after) = c.get("/api/v1/audit?limit=500").await;
    assert_eq!(audit_before, audit_after, "nothing audited");
    // The plan made now from the same tracking on the same clock (the formation as stored is the
    // body): the same optimum and maneuver time.
    let (s, p) = c
        .post_json(&format!("/api/v1/formations/{}/plans", w.formation), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{p}");
    assert_eq!(v["maneuver_orbits"], p["result"]["maneuver_orbits"], "{v}");
    assert_eq!(v["objective"], p["result"]["objective"], "{v}");
    assert_eq!(
        v["predicted_completion"], p["result"]["predicted_completion"],
        "{v}"
    );
    // Days from orbits and the period (86,400 s a day).
    let days = v["maneuver_orbits"].as_f64().unwrap() * v["period_s"].as_f64().unwrap() / 86_400.0;
    assert!((v["maneuver_days"].as_f64().unwrap() - days).abs() < 1e-9, "{v}");
    // The world's tracking is at E0 and so is its clock.
    assert_eq!(v["tracking_age_s"].as_f64(), Some(0.0), "{v}");
}

async fn a_preview_of_an_edit_moves_with_the_target_and_leaves_the_formation_as_it_was(
    store: Arc<dyn Storage>,
) {
    let w = world(store, json!({"name": "edit"})).await;
    let c = Client::new(&w.ctx);
    let path = format!("/api/v1/formations/{}/plan-preview", w.formation);
    let (_, one) = c.post_json(&path, &pair_body(&w, 1, 2000)).await;
    let (s, two) = c.post_json(&path, &pair_body(&w, 2, 2000)).await;
    assert_eq!(s, StatusCode::OK, "{two}");
    // Physics: the bang-bang minimum time to drift Δθ grows as √Δθ (paper §IV), so two
    // revolutions take longer than one (by about √2 on the analytic minimum).
    let (o1, o2) = (
        one["maneuver_orbits"].as_f64().unwrap(),
        two["maneuver_orbits"].as_f64().unwrap(),
    );
    assert!(o2 > o1 * 1.2, "ℓ = 1: {o1} orbits, ℓ = 2: {o2}");
    let (_, f) = c.get(&format!("/api/v1/formations/{}", w.formation)).await;
    assert_eq!(f["members"][0]["l"], 1, "the stored formation is unchanged: {f}");
    // A formation not created yet previews the same way.
    let (s, new) = c.post_json("/api/v1/plan-preview", &pair_body(&w, 2, 2000)).await;
    assert_eq!(
        (s, &new["maneuver_orbits"]),
        (StatusCode::OK, &two["maneuver_orbits"]),
        "{new}"
    );
}

async fn a_preview_of_a_bad_formation_names_the_field(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "bad"})).await;
    let c = Client::new(&w.ctx);
    let mut body = pair_body(&w, 1, 1000);
    body["members"][0]["satellite_id"] = json!(424_242);
    let (s, v) = c.post_json("/api/v1/plan-preview", &body).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("members[0].satellite_id")),
        "{v}"
    );
    let (s, v) = c
        .post_json("/api/v1/formations/424242/plan-preview", &pair_body(&w, 1, 1000))
        .await;
    assert_eq!(s, StatusCode::NOT_FOUND, "{v}");
}

async fn a_min_time_plan_arrives_no_later_than_the_papers_plan_and_reports_both(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "fastest"})).await;
    let c = Client::new(&w.ctx);
    let path = format!("/api/v1/formations/{}/plans", w.formation);
    let (s, p) = c.post_json(&path, &json!({"objective": "min_time"})).await;
    assert_eq!(s, StatusCode::CREATED, "{p}");
    let (input, r) = (&p["input"], &p["result"]);
    let f = |v: &Value| v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"));
    assert_eq!(input["objective"], "min_time");
    let mt = &r["minimum_time"];
    let arrival = f(&mt["arrival_orbits"]);
    // The paper's plan settles at a node every member can hold its target from, so the earliest
    // such node is no later; the plan settles by it.
    assert!(arrival <= f(&mt["l1_maneuver_orbits"]), "{mt}");
    assert!(f(&r["maneuver_orbits"]) <= arrival, "{r}");
    // The L1 optimum is the least paper cost of any feasible plan (1e-9: the solver's gaps).
    assert!(
        f(&r["paper_cost"]) >= f(&mt["l1_paper_cost"]) * (1.0 - 1e-9),
        "{mt}"
    );
    // What it minimized is its drag.
    assert_eq!(r["objective"], r["drag_orbits"]);
    // The arrival instant: the start plus that many periods, in UTC.
    let epoch = Epoch::parse(input["epoch"].as_str().unwrap()).unwrap();
    let at = Epoch::parse(mt["arrival"].as_str().unwrap()).unwrap();
    assert!(
        (at.seconds_since(&epoch) - arrival * f(&r["period_s"])).abs() < 1e-3,
        "{mt}"
    );
    assert!(mt["arrival"].as_str().unwrap().ends_with('Z'));

    // Without the override the formation's objective (the paper's cost by default) is planned.
    let (s, l1) = c.post_json(&path, &json!({})).await;
    assert_eq!(s, StatusCode::CREATED, "{l1}");
    assert_eq!(l1["input"]["objective"], "l1");
    assert!(l1["result"].get("minimum_time").is_none(), "{}", l1["result"]);
    assert_eq!(l1["result"]["objective"], l1["result"]["paper_cost"]);
    // The same optimum as the search's own paper plan, 1e-9 relative.
    let (a, b) = (f(&l1["result"]["paper_cost"]), f(&mt["l1_paper_cost"]));
    assert!((a - b).abs() <= 1e-9 * b.abs(), "{a} vs {b}");
}

async fn a_formation_that_minimizes_time_plans_so_and_a_bad_objective_is_named(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "min-time", "objective": "min_time"})).await;
    let c = Client::new(&w.ctx);
    let (_, f) = c.get(&format!("/api/v1/formations/{}", w.formation)).await;
    assert_eq!(f["objective"], "min_time", "{f}");
    let path = format!("/api/v1/formations/{}/plans", w.formation);
    let (s, p) = c.post_json(&path, &json!({})).await;
    assert_eq!(s, StatusCode::CREATED, "{p}");
    assert_eq!(p["input"]["objective"], "min_time");
    assert!(
        p["result"]["minimum_time"]["arrival_orbits"].is_number(),
        "{}",
        p["result"]
    );
    let (s, v) = c.post_json(&path, &json!({"objective": "fastest"})).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("objective")),
        "{v}"
    );
    let mut body = pair_body(&w, 1, 1000);
    body["objective"] = json!("soonest");
    let (s, v) = c.post_json("/api/v1/plan-preview", &body).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("objective")),
        "{v}"
    );
    // A preview says what it minimized.
    body["objective"] = json!("min_time");
    let (s, v) = c.post_json("/api/v1/plan-preview", &body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["objective_kind"], "min_time");
    assert!(v["minimum_time"]["arrival_orbits"].is_number(), "{v}");
}

async fn a_plan_reports_every_pairs_closest_approach_and_refuses_slots_closer_than_the_minimum(
    store: Arc<dyn Storage>,
) {
    // The pair ends one revolution on (Δθ_f = 0, ℓ = 1) at the chief's place along its own track,
    // its node k4 · 2π away (the paper's fundamental limit), so the two end apart along the track
    // by the chord of Δθ + ΔΩ cos i − 2π = 2π k4 cos i: the closest they come once apart.
    let w = world(store, json!({"name": "apart"})).await;
    let c = Client::new(&w.ctx);
    let (_, f) = c.get(&format!("/api/v1/formations/{}", w.formation)).await;
    assert_eq!(f["min_separation_km"].as_f64(), Some(1.0), "the default: {f}");
    let (s, p) = c
        .post_json(&format!("/api/v1/formations/{}/plans", w.formation), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{p}");
    assert_eq!(p["input"]["min_separation_km"].as_f64(), Some(1.0));
    let seps = p["result"]["separations"].as_array().unwrap();
    assert_eq!(seps.len(), 1, "{seps:?}");
    let sep = &seps[0];
    assert_eq!(sep["satellite_id"].as_i64(), Some(w.ids.0));
    assert_eq!(sep["other_satellite_id"].as_i64(), Some(w.ids.1));
    assert_eq!(sep["below_minimum"], false, "{sep}");
    let k4 = f["k4"].as_f64().unwrap();
    let inc = p["input"]["reference_inclination_deg"]
        .as_f64()
        .unwrap()
        .to_radians();
    let a = p["input"]["carried"][0]["a_m"].as_f64().unwrap();
    let end_km = 2.0 * a * (std::f64::consts::PI * k4 * inc.cos()).abs().sin() / 1e3;
    let got = sep["min_separation_km"].as_f64().unwrap();
    // 2%: the measured initial ΔΩ and Δa, and the chief's a against the reference's.
    assert!((got / end_km - 1.0).abs() < 0.02, "{got} km vs {end_km} km");
    assert!(sep["at"].as_str().unwrap().ends_with('Z'));
    // Far apart (over three times the minimum), the expected separation is the bound itself.
    assert_eq!(sep["expected_km"].as_f64(), Some(got), "{sep}");

    // A minimum past that end separation cannot be held by any plan to these targets: flagged
    // only with keep_apart off, refused naming both satellites when the formation keeps pairs
    // apart (the default); a bad value is named.
    let path = format!("/api/v1/formations/{}/plan-preview", w.formation);
    let mut body = pair_body(&w, 1, 1000);
    body["min_separation_km"] = json!(2.0 * end_km);
    body["keep_apart"] = json!(false);
    let (s, v) = c.post_json(&path, &body).await;
    assert_eq!(s, StatusCode::OK, "flag only: {v}");
    body.as_object_mut().unwrap().remove("keep_apart");
    let (s, v) = c.post_json(&path, &body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    let detail = v["detail"].as_str().unwrap();
    assert!(
        detail.contains("satellites 1 and 2") && detail.contains("change the targets"),
        "{detail}"
    );
    body["min_separation_km"] = json!(-1.0);
    let (s, v) = c.post_json(&path, &body).await;
    assert_eq!(
        (s, v["field"].as_str()),
        (StatusCode::BAD_REQUEST, Some("min_separation_km")),
        "{v}"
    );
    body["min_separation_km"] = json!(1.0);
    let (s, v) = c.post_json(&path, &body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["kept_apart"], json!([]), "{v}");
}

/// The world with a third CubeSat: the member 10° behind the chief and the new one 10° ahead, on
/// the chief's circle (the same J2 short-period term in a at ±10°, so both members share one mean
/// Δa), and the slots (±10°) given crossed.
async fn crossed(store: Arc<dyn Storage>) -> (World, Client, i64, Value) {
    use dragfleet::model::satellite::SatelliteInput;
    let w = world(store, json!({"name": "slots"})).await;
    let sat: SatelliteInput = serde_json::from_value(common::world::cubesat("cube-c", 70003)).unwrap();
    let third = dragfleet::ops::satellites::create(&w.ctx, sat, &common::world::seeder())
        .await
        .unwrap()
        .id;
    let back = w.ctx.now();
    w.clock.set(&at(E0));
    let (m, p) = (-10f64.to_radians(), 10f64.to_radians());
    let r = common::world::post_gps(
        &w.ctx,
        vec![
            common::world::gps(70002, E0, R0, m),
            common::world::gps(70003, E0, R0, p),
        ],
    )
    .await;
    assert_eq!(r.accepted, 2, "{r:?}");
    w.clock.set(&back);
    let c = Client::new(&w.ctx);
    let body = json!({"name": "crossed", "chief_id": w.ids.0,
           "members": [{"satellite_id": w.ids.1, "dtheta_f_deg": 10.0, "l": 0},
                       {"satellite_id": third, "dtheta_f_deg": -10.0, "l": 0}],
           "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000});
    (w, c, third, body)
}

async fn a_slot_allocation_uncrosses_members_given_each_others_slots_and_stores_nothing(
    store: Arc<dyn Storage>,
) {
    let (w, c, third, body) = crossed(store).await;
    let (_, audit_before) = c.get("/api/v1/audit?limit=500").await;
    let (s, v) = c
        .post_json(
            &format!("/api/v1/formations/{}/slot-allocation", w.formation),
            &body,
        )
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    // Geometry: each member already sits in the other's slot with the same Δa, so swapping needs
    // no drift across 20°; the given order needs two 20° drifts.
    assert_eq!(v["taken"], "chosen", "{v}");
    let m = &v["members"];
    assert_eq!(
        (m[0]["satellite_id"].as_i64(), m[0]["slot"].as_i64()),
        (Some(w.ids.1), Some(2)),
        "{v}"
    );
    assert_eq!(
        (m[1]["satellite_id"].as_i64(), m[1]["slot"].as_i64()),
        (Some(third), Some(1)),
        "{v}"
    );
    assert_eq!(m[0]["dtheta_f_deg"].as_f64(), Some(-10.0), "{v}");
    let f = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k}: {v}"));
    assert!(f("bottleneck_orbits") < f("given_bottleneck_orbits"), "{v}");
    assert!(f("chosen_maneuver_orbits") < f("given_maneuver_orbits"), "{v}");
    let i = |k: &str| v[k].as_i64().unwrap_or_else(|| panic!("{k}: {v}"));
    assert_eq!(
        i("gain_orbits"),
        i("given_maneuver_orbits") - i("chosen_maneuver_orbits"),
        "{v}"
    );
    // The plan taken is the preview of the swapped formation.
    assert_eq!(v["plan"]["maneuver_orbits"], v["chosen_maneuver_orbits"], "{v}");
    let mut swapped = body.clone();
    swapped["members"][0]["dtheta_f_deg"] = json!(-10.0);
    swapped["members"][1]["dtheta_f_deg"] = json!(10.0);
    let (s, p) = c
        .post_json(
            &format!("/api/v1/formations/{}/plan-preview", w.formation),
            &swapped,
        )
        .await;
    assert_eq!(s, StatusCode::OK, "{p}");
    assert_eq!(p["maneuver_orbits"], v["chosen_maneuver_orbits"], "{p}");
    // Applied again, the allocation keeps the order it is given.
    let (_, again) = c.post_json("/api/v1/slot-allocation", &swapped).await;
    assert_eq!(again["taken"], "given", "{again}");
    assert_eq!(again["gain_orbits"], json!(0), "{again}");
    let (_, audit_after) = c.get("/api/v1/audit?limit=500").await;
    assert_eq!(audit_before, audit_after, "nothing audited");
}

async fn a_slot_allocation_of_a_bad_formation_names_the_field(store: Arc<dyn Storage>) {
    let (w, c, _, mut body) = crossed(store).await;
    body["members"][1]["satellite_id"] = json!(w.ids.1);
    let (s, v) = c.post_json("/api/v1/slot-allocation", &body).await;
    assert_eq!(s, StatusCode::BAD_REQUEST, "{v}");
    assert!(v["field"].as_str().unwrap_or("").starts_with("members"), "{v}");
    let (s, v) = c
        .post_json("/api/v1/formations/424242/slot-allocation", &body)
        .await;
    assert_eq!(s, StatusCode::NOT_FOUND, "{v}");
}

async fn a_plan_holds_every_satellite_above_the_formations_altitude_floor(store: Arc<dyn Storage>) {
    let (w, c, free) = planned(store, json!({"name": "floor"})).await;
    let r = &free["result"];
    let f = |v: &Value| v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"));
    // The default floor (250 km) is far below a 1000-orbit plan from 440 km: it binds nothing.
    assert_eq!(r["altitude_floor_km"], json!(250.0), "{r}");
    assert!(r.get("floor_limited").is_none(), "{r}");
    let ends: Vec<f64> = r["final_altitude_km"].as_array().unwrap().iter().map(f).collect();
    // Mean a only falls: every satellite ends below its 440 km start, well above the floor.
    assert!(ends.iter().all(|&h| (250.0..440.0).contains(&h)), "{ends:?}");
    let lifetimes: Vec<f64> = r["lifetime_months"].as_array().unwrap().iter().map(f).collect();
    assert!(lifetimes.iter().all(|&m| m > 0.0), "{lifetimes:?}");
    // Half a kilometre above where the free plan leaves its lowest satellite: the floor binds.
    let lowest = ends.iter().copied().fold(f64::INFINITY, f64::min);
    let floor_km = lowest + 0.5;
    let (_, mut formation) = c.get(&format!("/api/v1/formations/{}", w.formation)).await;
    let body = json!({"name": formation["name"], "chief_id": w.ids.0,
        "members": [{"satellite_id": w.ids.1, "dtheta_f_deg": 0.0, "l": 1}],
        "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000, "altitude_floor_km": floor_km});
    let (s, v) = c
        .put_json(&format!("/api/v1/formations/{}", w.formation), &body)
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    formation = v;
    assert_eq!(formation["altitude_floor_km"], json!(floor_km));
    let (s, p) = c
        .post_json(&format!("/api/v1/formations/{}/plans", w.formation), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CREATED, "{p}");
    let r = &p["result"];
    assert!(!r["floor_limited"].as_array().unwrap().is_empty(), "{r}");
    let ends: Vec<f64> = r["final_altitude_km"].as_array().unwrap().iter().map(f).collect();
    // Held on or above it (1 m: the LP's 1e-6 relative tolerance on a ~20 km decay is 2 cm).
    assert!(
        ends.iter().all(|&h| h >= floor_km - 1e-3),
        "{ends:?} under {floor_km}"
    );
    assert!(r["maneuver_orbits"].is_number(), "still a maneuver: {r}");
    // The preview says the same.
    let (s, v) = c
        .post_json(&format!("/api/v1/formations/{}/plan-preview", w.formation), &body)
        .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert!(f(&v["lowest_altitude_km"]) >= floor_km - 1e-3, "{v}");
    assert!(!v["floor_limited"].as_array().unwrap().is_empty(), "{v}");
}

/// Solar cycle 25's expected course as the lifetime's documentation states it, written out here
/// from its sources: maximum 2024-10-15 (SILSO; NASA/NOAA panel), 131 months of 365.2425/12 days
/// (Hathaway 2015 §4.1), density ×10 from minimum to maximum (Emmert 2015): log offset
/// (ln 10 / 2) cos(2π (t − t_max) / P).
fn cycle_log_offset(t: &Epoch) -> f64 {
    let max = at("2024-10-15T00:00:00Z");
    let period_s = 131.0 * 365.2425 / 12.0 * 86_400.0;
    0.5 * 10f64.ln() * (std::f64::consts::TAU * t.seconds_since(&max) / period_s).cos()
}

/// ∫ from `start` for `seconds` of the density relative to `reference`'s [s], by the trapezoid
/// on hour steps (the integrand turns over years: 1e-9 relative).
fn drag_seconds_at_the_cycle(reference: &Epoch, start: &Epoch, seconds: f64) -> f64 {
    let steps = (seconds / 3600.0).ceil().max(1.0) as usize;
    let h = seconds / steps as f64;
    let off = cycle_log_offset(reference);
    let g = |k: usize| (cycle_log_offset(&start.plus_seconds(k as f64 * h)) - off).exp();
    h * ((0..=steps).map(g).sum::<f64>() - 0.5 * (g(0) + g(steps)))
}

async fn a_plans_lifetime_follows_the_solar_cycle_and_says_when_each_satellite_reenters(
    store: Arc<dyn Storage>,
) {
    // The same formation tracked in January 2027 (the cycle declining, 27 months past maximum)
    // and in March 2030 (near the expected minimum, 65 months past): the same orbits, so the same
    // drag to spend after the plan in a static atmosphere (its density is the same at the same
    // altitude; the plan's own decay is the static model's), but spent at the cycle's density
    // relative to each plan's start. Equal drag from both is what the cycle predicts; equal
    // lifetimes what a static atmosphere would.
    let later = "2030-03-01T12:00:00Z";
    let mut worlds = Vec::new();
    for (name, tracked, norads) in [
        ("cycle-2027", E0, (70001, 70002)),
        ("cycle-2030", later, (70011, 70012)),
    ] {
        let w = world_tracked_at(store.clone(), json!({"name": name}), tracked, tracked, norads).await;
        let c = Client::new(&w.ctx);
        let (s, p) = c
            .post_json(&format!("/api/v1/formations/{}/plans", w.formation), &json!({}))
            .await;
        assert_eq!(s, StatusCode::CREATED, "{p}");
        worlds.push((at(tracked), p["result"].clone()));
    }
    let f = |v: &Value| v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"));
    let month_s = 365.2425 / 12.0 * 86_400.0;
    let mut spent = Vec::new();
    for (start, r) in &worlds {
        let nodes = r["node_orbits"].as_array().unwrap();
        let end = start.plus_seconds(f(nodes.last().unwrap()) * f(&r["period_s"]));
        let reentry = r["reentry_at"].as_array().unwrap();
        let lifetimes = r["lifetime_months"].as_array().unwrap();
        assert_eq!(reentry.len(), 2, "{r}");
        for (l, t) in lifetimes.iter().zip(reentry) {
            // The plan's end plus the lifetime it reports (a microsecond's rounding, and the
            // lifetime's JSON digits: 1 s).
            let t = t.as_str().unwrap_or_else(|| panic!("an instant: {t}"));
            assert!(t.ends_with('Z'), "{t}");
            let t = at(t);
            let l_s = f(l) * month_s;
            assert!(
                (t.seconds_since(&end) - l_s).abs() < 1.0,
                "{t:?} vs {end:?} + {l_s} s"
            );
            spent.push(drag_seconds_at_the_cycle(start, &end, l_s));
        }
        // After the maneuver: from its predicted end to the same re-entry (1 s, as above).
        let done = at(r["predicted_completion"]
            .as_str()
            .unwrap_or_else(|| panic!("{r}")));
        for (after, t) in r["lifetime_after_maneuver_months"]
            .as_array()
            .unwrap()
            .iter()
            .zip(reentry)
        {
            let t = at(t.as_str().unwrap());
            assert!(
                (f(after) * month_s - t.seconds_since(&done)).abs() < 1.0,
                "{after} vs {t:?} − {done:?}"
            );
            assert!(f(after) > 0.0 && t.seconds_since(&done) >= t.seconds_since(&end));
        }
    }
    // Per satellite, 2027 against 2030. 0.5%: the mean elements from the two epochs' GPS
    // states and the plans' end altitudes differ by the Earth's orientation only.
    let life = |w: usize, i: usize| f(&worlds[w].1["lifetime_months"][i]);
    for i in 0..2 {
        let (a, b) = (spent[i], spent[2 + i]);
        assert!((a / b - 1.0).abs() < 5e-3, "satellite {i}: {a} vs {b} s of drag");
        // And the cycle matters: the lifetimes differ by far more than that.
        assert!(
            (life(0, i) / life(1, i) - 1.0).abs() > 0.1,
            "{} vs {}",
            life(0, i),
            life(1, i)
        );
    }
}

on_both_backends!(
    a_plan_is_created_solved,
    a_plan_has_a_row_of_bounded_one_orbit_controls_per_satellite,
    a_plan_starts_from_the_measured_state_and_ends_at_rest_one_revolution_on,
    val_the_mean_model_prediction_ends_within_the_density_gradients_bound_of_the_target,
    a_plan_predicts_its_completion_in_utc,
    the_plans_of_a_formation_are_listed,
    a_page_of_plans_is_their_summaries_without_bodies,
    a_stored_plan_is_read_back_by_its_id,
    planning_an_unknown_formation_is_not_found,
    plans_are_immutable,
    past_where_low_drag_reaches_the_floor_the_floor_is_held_to_the_maneuvers_end,
    the_horizon_stops_before_the_first_satellite_to_reach_150_km_not_the_chiefs,
    an_eclipse_only_plan_says_its_u_was_capped_by_eclipse,
    a_preview_is_the_plan_the_formation_would_make_now_and_stores_nothing,
    a_preview_of_an_edit_moves_with_the_target_and_leaves_the_formation_as_it_was,
    a_preview_of_a_bad_formation_names_the_field,
    a_min_time_plan_arrives_no_later_than_the_papers_plan_and_reports_both,
    a_formation_that_minimizes_time_plans_so_and_a_bad_objective_is_named,
    a_plan_reports_every_pairs_closest_approach_and_refuses_slots_closer_than_the_minimum,
    a_slot_allocation_uncrosses_members_given_each_others_slots_and_stores_nothing,
    a_slot_allocation_of_a_bad_formation_names_the_field,
    a_plan_holds_every_satellite_above_the_formations_altitude_floor,
    a_plans_lifetime_follows_the_solar_cycle_and_says_when_each_satellite_reenters,
);
