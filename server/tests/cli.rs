#![allow(clippy::unwrap_used, clippy::expect_used)]
//! End-to-end tests of the `dragfleet` binary's `plan` and `feasibility` commands.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_dragfleet"))
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn scenario(name: &str) -> PathBuf {
    repo().join("scenarios").join(name)
}

fn run(cmd: &mut Command) -> Output {
    cmd.output().expect("run dragfleet")
}

fn json(out: &Output) -> Value {
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("bad JSON ({e}): {}", String::from_utf8_lossy(&out.stdout)))
}

#[test]
fn plan_json_of_the_paper_lp_carries_the_contract_fields_and_the_paper_numbers() {
    let out = run(bin().args(["plan", "--json"]).arg(scenario("paper-lp-2sat.toml")));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v = json(&out);
    for key in [
        "status",
        "objective",
        "iterations",
        "solve_time_ms",
        "horizon_orbits",
        "n_satellites",
        "maneuver_orbits",
        "maneuver_days",
        "pairs",
        "max_dynamics_residual_rad",
        "max_dynamics_residual_m",
        "max_bound_violation",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["status"], "solved");
    assert_eq!(v["n_satellites"], 2);
    assert_eq!(v["horizon_orbits"], 1500);
    let p = &v["pairs"][0];
    for key in [
        "satellite",
        "target_dtheta_deg",
        "final_dtheta_deg",
        "final_draan_deg",
        "final_da_m",
        "max_abs_da_m",
        "spherical_distance_km",
        "settled_orbit",
    ] {
        assert!(p.get(key).is_some(), "missing pairs[0].{key}");
    }
    assert_eq!(p["satellite"], "sat-2");
    // Paper §V-A: Δθ = 720°; design.md: ΔΩ ≈ −1.486°; |Δa| ≤ 10 km.
    assert!((p["final_dtheta_deg"].as_f64().unwrap() - 720.0).abs() < 1e-4);
    assert!((p["final_draan_deg"].as_f64().unwrap() + 1.486).abs() < 2e-3);
    assert!(p["max_abs_da_m"].as_f64().unwrap() <= 10_000.001);
    // design.md: analytic minimum ≈ 1116 orbits; the LP reaches it within 3%.
    let m = v["maneuver_orbits"].as_f64().unwrap();
    assert!((1110.0..=1150.0).contains(&m), "{m}");
    // 1116 orbits × 5602.9 s ≈ 72.4 days (T = 2π√(a³/μ) at 440 km); 1% tolerance.
    let days = v["maneuver_days"].as_f64().unwrap();
    assert!((days / (m * 5602.9 / 86400.0) - 1.0).abs() < 1e-3, "{days}");
}

#[test]
fn plan_writes_the_trajectory_csv_and_the_mps_file() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("traj.csv");
    let mps = dir.path().join("lp.mps");
    let out = run(bin()
        .arg("plan")
        .arg(scenario("paper-lp-2sat.toml"))
        .arg("--trajectory-csv")
        .arg(&csv)
        .arg("--mps")
        .arg(&mps));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("orbit,time_s,satellite,u,dtheta_rad,da_m,draan_rad")
    );
    // 1500 nodes × 2 satellites.
    assert_eq!(lines.count(), 3000);
    let mps = std::fs::read_to_string(&mps).unwrap();
    assert!(mps.starts_with("* dragfleet"));
    assert!(mps.contains("NAME paper-lp-2sat"));
    assert!(mps.trim_end().ends_with("ENDATA"));
    // 2 satellites × 1499 controls + 1 member × 1499 nodes × (Δθ, Δa, t).
    let columns: std::collections::BTreeSet<&str> = mps
        .lines()
        .skip_while(|l| *l != "COLUMNS")
        .skip(1)
        .take_while(|l| *l != "RHS")
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert_eq!(columns.len(), 2 * 1499 + 3 * 1499);
}

#[test]
fn feasibility_json_gives_the_papers_raan_per_revolution() {
    let out = run(bin().args([
        "feasibility",
        "--altitude-km",
        "440",
        "--inclination-deg",
        "51.5",
        "--json",
    ]));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v = json(&out);
    // Paper §V-B / design.md: −0.743° per 2π of Δθ at 440 km / 51.5°.
    assert!((v["draan_per_revolution_deg"].as_f64().unwrap() + 0.743).abs() < 0.005);
    // design.md: ≈ 48 m per orbit of differential decay (u 1 vs 0.2); 2%.
    assert!((v["differential_decay_per_orbit_m"].as_f64().unwrap() / 48.3 - 1.0).abs() < 0.02);
    for key in [
        "k1_rad_per_m_s",
        "k2_rad_per_m_s",
        "k3_m_per_s",
        "k4",
        "decay_per_orbit_full_drag_m",
        "decay_per_orbit_min_drag_m",
    ] {
        assert!(v[key].is_number(), "missing {key}");
    }
    let out = run(bin().args(["feasibility", "--altitude-km", "550", "--inclination-deg", "98"]));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("ΔΩ per 2π of Δθ"), "{text}");
}

fn plan_error(toml: &str) -> (String, Value) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.toml");
    std::fs::write(&path, toml).unwrap();
    let out = run(bin().args(["plan", "--json"]).arg(&path));
    assert!(!out.status.success(), "expected failure for\n{toml}");
    (String::from_utf8_lossy(&out.stderr).into_owned(), json(&out))
}

fn paper_toml() -> String {
    std::fs::read_to_string(scenario("paper-lp-2sat.toml")).unwrap()
}

#[test]
fn each_bad_scenario_exits_non_zero_with_a_message_naming_the_field() {
    let base = paper_toml();
    let cases = [
        (
            base.replace("l = 2", "l = 2.5"),
            "satellites[2].l",
            "invalid_input",
        ),
        (
            base.replace("u_min = 0.2", "u_min = 1.0"),
            "u_min",
            "invalid_input",
        ),
        (
            base.replace("da_min_km = -10.0", "da_min_km = 1.0"),
            "da_min_km",
            "invalid_input",
        ),
        (
            base.replace("w_theta = 1.0", "w_theta = -1.0"),
            "w_theta",
            "invalid_input",
        ),
        (
            base.replace("horizon_orbits = 1500", "horizon_orbits = 900"),
            "horizon_orbits",
            "horizon_too_short",
        ),
        (
            base.replace("mass_kg = 1.5", "mass_kg = 0.0"),
            "mass_kg",
            "invalid_input",
        ),
        (
            base.replace("altitude_km = 440.0", "altitude_km = 1440.0"),
            "altitude_km",
            "invalid_input",
        ),
        (
            base.replace("inclination_deg = 51.5", "inclination_deg = 200.0"),
            "inclination_deg",
            "invalid_input",
        ),
        (
            base.replace("l = 2", "l = 2\nphase = 3"),
            "phase",
            "invalid_input",
        ),
        (
            base.replace("dtheta_f_deg = 0.0", "dtheta_f_deg = 0.0\ndtheta_f_rev = 0.5"),
            "dtheta_f",
            "invalid_input",
        ),
        (
            base.split("[[satellites]]\nname = \"sat-2\"")
                .next()
                .unwrap()
                .to_owned(),
            "satellites",
            "invalid_input",
        ),
    ];
    for (toml, field, kind) in cases {
        let (stderr, v) = plan_error(&toml);
        assert!(stderr.contains(field), "expected {field} in {stderr}");
        assert_eq!(v["status"], kind, "{stderr}");
        assert!(v["error"].as_str().unwrap().contains(field));
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
}

#[test]
fn a_too_short_horizon_names_the_minimum_horizon() {
    let (stderr, _) = plan_error(&paper_toml().replace("horizon_orbits = 1500", "horizon_orbits = 900"));
    // design.md: analytic minimum ≈ 1116 orbits, so at least 1117–1118 nodes.
    assert!(
        stderr.contains("at least 1117") || stderr.contains("at least 1118"),
        "{stderr}"
    );
}

#[test]
fn a_missing_scenario_file_is_named() {
    let out = run(bin().args(["plan", "no/such/file.toml"]));
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such/file.toml"));
}
