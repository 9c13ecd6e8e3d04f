#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Real public element sets (server/tests/data/tracking/, provenance in its README) against
//! independent references made by scripts/tracking_reference.py: python-sgp4 2.25 (Vallado's
//! SGP4, WGS72) states at the TLE epochs, Basilisk 2.12.1 Brouwer–Lyddane mean elements, and an
//! OEM generated with python-sgp4 + astropy.

use serde_json::Value;

use dragfleet::ingest::{self, ParsedRecord};
use dragfleet::model::Epoch;
use flight_dynamics::Vector3;

fn data(name: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/tests/data/tracking/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

fn reference() -> Value {
    serde_json::from_str(&data("reference.json")).unwrap()
}

fn vec3(v: &Value) -> Vector3<f64> {
    Vector3::from_fn(|k, _| v[k].as_f64().unwrap())
}

fn dist(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn ok(records: Vec<Result<ParsedRecord, ingest::RecordError>>) -> Vec<ParsedRecord> {
    records
        .into_iter()
        .map(|r| r.unwrap_or_else(|e| panic!("rejected: {e:?}")))
        .collect()
}

#[test]
fn val_tle_states_at_epoch_match_python_sgp4() {
    // Two implementations of the same SGP4 (the sgp4 crate vs Vallado's C++ via python-sgp4):
    // 1 m and 1 mm/s at the epoch, epochs to 2 µs (python-sgp4's helpers truncate by 1 µs).
    let recs = ok(ingest::tle::parse_tle_text(&data("sample.tle")));
    let refs = reference()["tle"].as_array().unwrap().clone();
    assert_eq!(recs.len(), refs.len());
    for (r, x) in recs.iter().zip(&refs) {
        assert_eq!(r.catalog, x["norad_cat_id"].as_i64());
        let epoch = Epoch::parse(x["epoch_utc"].as_str().unwrap()).unwrap();

        let dr = dist(&r.state.r_m, &vec3(&x["teme_at_epoch"]["position_m"]));
        let dv = dist(&r.state.v_m_s, &vec3(&x["teme_at_epoch"]["velocity_m_s"]));
        eprintln!(
            "{}: Δr {dr:.4} m, Δv {dv:.2e} m/s, Δepoch {} µs",
            r.catalog.unwrap(),
            r.epoch.unix_us() - epoch.unix_us()
        );
        assert!(
            (r.epoch.unix_us() - epoch.unix_us()).abs() <= 2,
            "{}: epoch {} vs {}",
            r.catalog.unwrap(),
            r.epoch,
            epoch
        );
        assert!(
            dr < 1.0 && dv < 1e-3,
            "{}: Δr {dr} m, Δv {dv} m/s",
            r.catalog.unwrap()
        );
    }
}

#[test]
fn val_mean_elements_of_tles_match_basilisk_brouwer_lyddane() {
    // dragfleet's one-orbit averages vs first-order Brouwer–Lyddane of the same osculating TEME
    // state: they agree to first order in J2; the O(J2²) and J3..J6 differences are tens of metres
    // in a for near-circular orbits (the theory's own scatter over a day is 25–54 m, see
    // flight-dynamics/tests/propagator.rs), more for the eccentric Vanguard 1 (e = 0.18). Tolerances:
    // a 100 m (near-circular) / 5 km (e > 0.05), i 0.005°.
    let recs = ok(ingest::tle::parse_tle_text(&data("sample.tle")));
    for (r, x) in recs.iter().zip(reference()["tle"].as_array().unwrap()) {
        let m = ingest::mean_of(r).unwrap();
        let b = &x["brouwer_lyddane_mean_teme"];
        let (a_ref, e_ref, i_ref) = (
            b["a_m"].as_f64().unwrap(),
            b["e"].as_f64().unwrap(),
            b["i_deg"].as_f64().unwrap(),
        );
        let tol_a = if e_ref > 0.05 { 5_000.0 } else { 100.0 };
        eprintln!(
            "{}: Δa {:.1} m, Δi {:.2e}°, e {:.5} vs {:.5}",
            r.catalog.unwrap(),
            m.a_m - a_ref,
            m.i_rad.to_degrees() - i_ref,
            m.e,
            e_ref
        );
        assert!(
            (m.a_m - a_ref).abs() < tol_a,
            "{}: a {} vs {}",
            r.catalog.unwrap(),
            m.a_m,
            a_ref
        );
        assert!(
            (m.i_rad.to_degrees() - i_ref).abs() < 5e-3,
            "{}: i",
            r.catalog.unwrap()
        );
    }
}

#[test]
fn val_omm_json_in_both_styles_matches_python_sgp4() {
    let refs = reference();
    for file in ["sample_omm.json", "sample_omm_spacetrack.json"] {
        let recs = ok(ingest::parse_omm_json(&data(file)));
        let expected = refs["omm"][file]["records"].as_array().unwrap();
        assert_eq!(recs.len(), expected.len(), "{file}");
        for (r, x) in recs.iter().zip(expected) {
            assert_eq!(r.catalog, x["norad_cat_id"].as_i64(), "{file}");
            let dr = dist(&r.state.r_m, &vec3(&x["teme_at_epoch"]["position_m"]));
            assert!(dr < 1.0, "{file} {}: Δr {dr} m", r.catalog.unwrap());
        }
    }
}

#[test]
fn val_oem_states_are_read_in_si_and_rotated_to_teme_within_nutation() {
    // The OEM holds python-sgp4's ISS states converted TEME → GCRS by astropy (full IAU 2006/2000A).
    // Units: |r| is rotation-invariant, so it equals the file's km × 1000 to 1 mm. Frame: our
    // GCRF → TEME (IAU-1976 precession, nutation ignored, ≤ 20″ ≈ 0.7 km at this radius) lands
    // within 1 km of python-sgp4's TEME state at the same epoch.
    let recs = ok(ingest::oem::parse_oem_kvn(&data("sample_oem.kvn")));
    let x = &reference()["oem"];
    assert_eq!(recs.len() as u64, x["n_states"].as_u64().unwrap());
    let first = &recs[0];
    let r_file = vec3(&x["first_state"]["position_m"]);
    let norm = |v: &Vector3<f64>| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    assert!((norm(&first.state.r_m) - norm(&r_file)).abs() < 1e-3);
    assert_eq!(
        first.epoch,
        Epoch::parse(x["first_state"]["epoch_utc"].as_str().unwrap()).unwrap()
    );
    let tles = ok(ingest::tle::parse_tle_text(&data("sample.tle")));
    let iss = tles.iter().find(|t| t.catalog == Some(25544)).unwrap();
    assert!((iss.epoch.unix_us() - first.epoch.unix_us()).abs() <= 2);
    let d = dist(&first.state.r_m, &iss.state.r_m);
    assert!(d < 1_000.0, "GCRF→TEME vs SGP4's TEME: {d} m");
}
