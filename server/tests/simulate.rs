#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The paper's closed-loop scenarios (§V-B), flown by `dragfleet simulate`. Each assertion's number
//! comes from the paper or the acceptance bounds.

use std::path::Path;
use std::process::Command;

use serde_json::Value;

fn simulate(name: &str) -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(name);
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["simulate", "--json"])
        .arg(path)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

fn f(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("missing {k} in {v}"))
}

/// Checks shared by both scenarios: the fundamental limit ΔΩ_f = k4(Δθ_f + 2πℓ) within 0.05°,
/// wrapped Δθ within 0.25° of its target, and t_f within 1.15 × the open-loop LP minimum.
fn check_common(v: &Value) {
    assert_eq!(v["stop"], "converged", "{v}");
    for p in v["pairs"].as_array().unwrap() {
        let (dom, dom_t) = (f(p, "final_draan_deg"), f(p, "target_draan_deg"));
        assert!(
            (dom - dom_t).abs() < 0.05,
            "{}: ΔΩ {dom} vs {dom_t}",
            p["satellite"]
        );
        let (dth, dth_t) = (f(p, "final_dtheta_deg"), f(p, "target_dtheta_deg"));
        let mut d = (dth - dth_t).rem_euclid(360.0);
        if d > 180.0 {
            d -= 360.0;
        }
        assert!(d.abs() < 0.25, "{}: Δθ {dth} vs {dth_t}", p["satellite"]);
    }
    let ratio = f(v, "t_f_over_open_loop");
    assert!((1.0 - 0.05..=1.15).contains(&ratio), "t_f / open loop = {ratio}");
}

#[test]
fn val_scenario_1_iss_line_reaches_the_papers_line_formation() {
    let v = simulate("iss-line-4sat.toml");
    check_common(&v);
    // Paper Table I: 89.26 / 178.7 / 268.2 km; within 3% (the paper's ΔΩ are rounded to 0.75°).
    let paper = [89.26, 178.7, 268.2];
    for (p, d) in v["pairs"].as_array().unwrap().iter().zip(paper) {
        let km = f(p, "spherical_distance_km");
        assert!(
            (km / d - 1.0).abs() < 0.03,
            "{}: {km} km vs paper {d}",
            p["satellite"]
        );
    }
    // Paper: 3 months; the final orbit 385.5 km, e 0.002, i 51.49°. Our density model and
    // controller differ, so: within a month, 10 km, 0.002 and 0.05°.
    assert!((f(&v, "t_f_months") - 3.0).abs() < 1.0, "{}", f(&v, "t_f_months"));
    assert!((f(&v, "final_altitude_km") - 385.5).abs() < 10.0);
    assert!((f(&v, "final_eccentricity") - 0.002).abs() < 0.002);
    assert!((f(&v, "final_inclination_deg") - 51.49).abs() < 0.05);
}

#[test]
fn val_scenario_2_sso_square_reaches_the_papers_square() {
    let v = simulate("sso-square-4sat.toml");
    check_common(&v);
    // Paper Table II: 1300.78 / 114.12 / 1317.45 km; within 3%.
    let paper = [1300.78, 114.12, 1317.45];
    for (p, d) in v["pairs"].as_array().unwrap().iter().zip(paper) {
        let km = f(p, "spherical_distance_km");
        assert!(
            (km / d - 1.0).abs() < 0.03,
            "{}: {km} km vs paper {d}",
            p["satellite"]
        );
    }
    // Paper: 10.8 months; final 518.1 km, e 0.0022, i 98°: within 1.5 months, 15 km, 0.003, 0.05°.
    assert!(
        (f(&v, "t_f_months") - 10.8).abs() < 1.5,
        "{}",
        f(&v, "t_f_months")
    );
    assert!((f(&v, "final_altitude_km") - 518.1).abs() < 15.0);
    assert!((f(&v, "final_eccentricity") - 0.0022).abs() < 0.003);
    assert!((f(&v, "final_inclination_deg") - 98.0).abs() < 0.05);
}

#[test]
fn closed_loop_is_robust_to_gps_noise_dispersion_and_a_wrong_density() {
    // 5 m / 5 mm/s measurement noise, 5 cm/s deployment dispersion, true density 1.3 ± 0.3 × model.
    // The target is the fundamental limit for ℓ = 1 (paper eq. 9); same acceptance bounds as the
    // paper scenarios: ΔΩ within 0.05°, Δθ within 0.25°.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/scenarios/robust-2sat.toml");
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["simulate", "--json", "--no-open-loop"])
        .arg(path)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["stop"], "converged", "{v}");
    let p = &v["pairs"][0];
    assert!(
        (f(p, "final_draan_deg") - f(p, "target_draan_deg")).abs() < 0.05,
        "{p}"
    );
    assert!(f(p, "final_dtheta_deg").abs() < 0.25, "{p}");
}

#[test]
fn simulate_writes_csv_series_and_svg_figures() {
    let dir = tempfile::tempdir().unwrap();
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/scenarios/robust-2sat.toml");
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["simulate", "--no-open-loop", "--out"])
        .arg(dir.path())
        .arg(path)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for f in [
        "mean_a.csv",
        "pairs.csv",
        "controls.csv",
        "altitude.svg",
        "dtheta.svg",
        "draan.svg",
        "da.svg",
        "controls.svg",
    ] {
        let text = std::fs::read_to_string(dir.path().join(f)).unwrap();
        assert!(text.lines().count() > 10, "{f} is too short");
    }
    let pairs = std::fs::read_to_string(dir.path().join("pairs.csv")).unwrap();
    assert!(pairs.starts_with("t_days,satellite,dtheta_deg,draan_deg,da_m"));
}

#[test]
fn a_scenario_without_a_simulation_table_is_refused_by_name() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper-lp-2sat.toml");
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["simulate"])
        .arg(path)
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("[simulation]"));
}
