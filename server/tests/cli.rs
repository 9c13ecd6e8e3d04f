#![allow(clippy::unwrap_used, clippy::expect_used)]
//! End-to-end tests of the `dragfleet` binary: `plan` and `feasibility`, `replan`'s one line,
//! its refusal to create a database, an unreachable database, the exit codes and progress.
//! Every test's stdout and stderr are pipes, as cron's are.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use common::process::ServeProcess;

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
fn plan_min_time_of_the_sso_square_arrives_at_the_discrete_minimum_and_reports_the_papers_plan() {
    let out = run(bin()
        .args(["plan", "--json", "--objective", "min_time"])
        .arg(scenario("sso-square-4sat.toml")));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v = json(&out);
    assert_eq!(v["objective_kind"], "min_time");
    // Issue 15, from an independent solver: the paper's (L1) optimum of scenario 2 settles at
    // orbit 4403, the discrete minimum is 3632.
    let mt = &v["minimum_time"];
    assert_eq!(mt["arrival_orbits"].as_f64(), Some(3632.0), "{mt}");
    assert_eq!(mt["l1_maneuver_orbits"], 4403, "{mt}");
    assert_eq!(v["maneuver_orbits"], 3632);
    // The L1 optimum is the least paper cost any plan has (1e-9: the solver's gaps).
    let (paper, l1) = (
        v["paper_cost"].as_f64().unwrap(),
        mt["l1_paper_cost"].as_f64().unwrap(),
    );
    assert!(paper >= l1 * (1.0 - 1e-9), "{paper} < {l1}");
    // The table says both.
    let out = run(bin()
        .args(["plan", "--objective", "min_time"])
        .arg(scenario("sso-square-4sat.toml")));
    let table = stdout(&out);
    assert!(table.contains("min_time: arrival at orbit 3632"), "{table}");
    assert!(
        table
            .lines()
            .any(|l| l.trim_start().starts_with("l1") && l.contains("4403")),
        "{table}"
    );
}

#[test]
fn plan_assign_slots_gives_each_drifted_satellite_of_a_staggered_release_the_slot_ahead_of_it() {
    let out = run(bin()
        .args(["plan", "--json", "--assign-slots", "--objective", "min_time"])
        .arg(scenario("staggered-release-4sat.toml")));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v = json(&out);
    let slots = &v["slots"];
    assert_eq!(slots["taken"], "chosen", "{slots}");
    // Geometry: the satellites drifted to 40°, 75° and 10°; the train's slots are 90°, 60°, 30°.
    // Each takes the slot just ahead of it (75° → 90°, 40° → 60°, 10° → 30°), so no member
    // drifts across another's path.
    let taken: Vec<(String, f64)> = slots["members"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            (
                m["satellite"].as_str().unwrap().to_owned(),
                (m["dtheta_f_deg"].as_f64().unwrap() * 1e9).round() / 1e9, // degrees through radians: to 1e-9°
            )
        })
        .collect();
    assert_eq!(
        taken,
        [
            ("sat-2".into(), 60.0),
            ("sat-3".into(), 90.0),
            ("sat-4".into(), 30.0)
        ],
        "{slots}"
    );
    // The plan flies the slots taken, and arrives sooner than the given order's.
    let targets: Vec<f64> = v["pairs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p["target_dtheta_deg"].as_f64().unwrap() * 1e9).round() / 1e9)
        .collect();
    assert_eq!(targets, [60.0, 90.0, 30.0]);
    let (chosen, given) = (
        slots["chosen_maneuver_orbits"].as_i64().unwrap(),
        slots["given_maneuver_orbits"].as_i64().unwrap(),
    );
    assert!(chosen < given, "{slots}");
    assert_eq!(v["maneuver_orbits"].as_i64(), Some(chosen));
    assert_eq!(slots["gain_orbits"].as_i64(), Some(given - chosen));
    // A discrete arrival is no sooner than the continuous pairwise bound.
    assert!(
        chosen as f64 >= slots["bottleneck_orbits"].as_f64().unwrap() - 1e-3,
        "{slots}"
    );
    let out = run(bin()
        .args(["plan", "--assign-slots"])
        .arg(scenario("staggered-release-4sat.toml")));
    let table = stdout(&out);
    assert!(
        table.contains("slots           allocated: settles at orbit"),
        "{table}"
    );
}

#[test]
fn plan_holds_the_paper_pair_above_an_altitude_floor_and_refuses_one_low_drag_alone_passes() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(scenario("paper-lp-2sat.toml")).unwrap();
    let with_floor = |km: f64| {
        let path = dir.path().join(format!("floor-{km}.toml"));
        std::fs::write(
            &path,
            text.replace("[planner]", &format!("[planner]\naltitude_floor_km = {km}")),
        )
        .unwrap();
        path
    };
    // Without a floor the plan leaves its satellites near 401.7 km; 403 km binds.
    let out = run(bin().args(["plan", "--json"]).arg(with_floor(403.0)));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v = json(&out);
    assert!(
        v["solver"].as_str().unwrap().contains("altitude floor"),
        "{}",
        v["solver"]
    );
    for a in v["altitudes"].as_array().unwrap() {
        // 1 mm: the bisection that inverts the decay integral.
        assert!(a["final_altitude_km"].as_f64().unwrap() >= 403.0 - 1e-6, "{a}");
        assert!(a["lifetime_months"].as_f64().unwrap() > 0.0, "{a}");
    }
    assert!(
        v["altitudes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|a| a["floor_limited"] == true)
    );
    // Holding u_min for 1499 orbits alone decays below 420 km (≈ 0.2 × 83 m an orbit).
    let out = run(bin().arg("plan").arg(with_floor(420.0)));
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("altitude_floor_km") && err.contains("even holding u_min"),
        "{err}"
    );
}

#[test]
fn plan_keeps_the_iss_line_a_kilometre_apart_at_no_less_than_the_canonical_cost() {
    let out = run(bin().args(["plan", "--json"]).arg(scenario("iss-line-4sat.toml")));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let kept = json(&out);
    // The scenario's default minimum, 1 km, held by every pair once apart (1 mm: the flag's
    // tolerance).
    assert_eq!(kept["min_separation_km"].as_f64(), Some(1.0));
    for s in kept["separations"].as_array().unwrap() {
        assert!(s["min_separation_km"].as_f64().unwrap() >= 1.0 - 1e-6, "{s}");
    }
    // The canonical LP (keep_apart = false: flagged only) is the least cost, since constraints
    // cannot lower it, and every pair it flags is held back.
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(scenario("iss-line-4sat.toml")).unwrap();
    let path = dir.path().join("s.toml");
    std::fs::write(&path, text.replace("[planner]", "[planner]\nkeep_apart = false")).unwrap();
    let canonical = json(&run(bin().args(["plan", "--json"]).arg(&path)));
    assert_eq!(canonical["kept_apart"], serde_json::json!([]));
    let (a, b) = (
        kept["paper_cost"].as_f64().unwrap(),
        canonical["paper_cost"].as_f64().unwrap(),
    );
    assert!(a >= b * (1.0 - 1e-9), "{a} < {b}");
    let held = kept["kept_apart"].as_array().unwrap();
    let flagged: Vec<_> = canonical["separations"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["below_minimum"] == true)
        .map(|s| serde_json::json!([s["a"], s["b"]]))
        .collect();
    assert!(!flagged.is_empty(), "{canonical}");
    for pair in &flagged {
        assert!(held.contains(pair), "{pair} not in {held:?}");
    }
    // The table names the pairs held back.
    let table = stdout(&run(bin().arg("plan").arg(scenario("iss-line-4sat.toml"))));
    let first = format!(
        "{} – {}",
        held[0][0].as_str().unwrap(),
        held[0][1].as_str().unwrap()
    );
    assert!(table.contains("kept apart") && table.contains(&first), "{table}");
}

#[test]
fn a_min_time_scenario_is_refused_by_the_closed_loop_with_the_field_named() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(scenario("iss-line-4sat.toml")).unwrap();
    assert!(text.contains("[simulation]"), "the scenario simulates");
    let path = dir.path().join("s.toml");
    std::fs::write(
        &path,
        text.replace("[planner]", "[planner]\nobjective = \"min_time\""),
    )
    .unwrap();
    let out = run(bin().args(["simulate"]).arg(&path));
    assert!(!out.status.success());
    let err = stderr(&out);
    assert!(err.contains("planner.objective"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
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
            base.replace("w_theta = 1.0", "w_theta = 1.0\nobjective = \"fastest\""),
            "objective",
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

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// A SQLite database with a formation of two CubeSats tracked a minute ago (fresh, so a plan
/// from it is never refused as stale), seeded through a real `dragfleet serve`, then stopped.
fn seeded_database(dir: &Path) -> String {
    let url = format!("sqlite://{}", dir.join("fleet.db").display());
    let server = ServeProcess::start(&url, &[]);
    let mut ids = Vec::new();
    for (name, norad) in [("a", 70001), ("b", 70002)] {
        let sat = json!({"name": name, "norad_id": norad, "mass_kg": 1.5, "drag_coefficient": 2.2,
            "area_high_m2": 0.075, "area_low_m2": 0.015});
        let v = server.json("POST", "/api/v1/satellites", Some("alice"), &sat, 201);
        ids.push(v["id"].as_i64().unwrap());
    }
    // Two states 100 m apart radially at 440 km / 51.5°, a minute old.
    let epoch = (chrono::Utc::now() - chrono::Duration::seconds(60))
        .format("%Y-%m-%dT%H:%M:%SZ")
        .to_string();
    let (r, v) = (
        6_378_137.0_f64 + 440e3,
        (3.986_004_418e14_f64 / (6_378_137.0 + 440e3)).sqrt(),
    );
    let i = 51.5_f64.to_radians();
    let states: Vec<Value> = [(70001, 0.0), (70002, 100.0)]
        .iter()
        .map(|(norad, dr)| {
            json!({"norad_id": norad, "epoch": epoch, "frame": "GCRF", "position_m": [r - dr, 0, 0],
                "velocity_m_s": [0, v * i.cos(), v * i.sin()]})
        })
        .collect();
    let report = server.json(
        "POST",
        "/api/v1/tracking?format=gps",
        Some("alice"),
        &json!(states),
        200,
    );
    assert_eq!(report["accepted"], 2, "{report}");
    let f = json!({"name": "pair", "chief_id": ids[0], "members": [{"satellite_id": ids[1], "l": 1}],
        "da_min_km": -10, "da_max_km": 10, "horizon_orbits": 1000});
    server.json("POST", "/api/v1/formations", Some("alice"), &f, 201);
    assert!(server.stop().success());
    url
}

#[test]
fn replan_prints_one_line_with_the_plan_its_status_maneuver_time_and_completion() {
    let dir = tempfile::tempdir().unwrap();
    let url = seeded_database(dir.path());
    let out = run(bin().args(["replan", "--formation", "1", "--database-url", &url]));
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert_eq!(text.lines().count(), 1, "{text}");
    // plan 1 for formation 1 (pair): solved, maneuver 737 orbits (47.8 days), completes 2027-…Z
    let line = text.trim_end();
    let rest = line
        .strip_prefix("plan 1 for formation 1 (pair): solved, maneuver ")
        .unwrap_or_else(|| panic!("{line}"));
    let (orbits, rest) = rest.split_once(" orbits (").unwrap_or_else(|| panic!("{line}"));
    let (days, completes) = rest
        .split_once(" days), completes ")
        .unwrap_or_else(|| panic!("{line}"));
    let (orbits, days): (f64, f64) = (orbits.parse().unwrap(), days.parse().unwrap());
    assert!(orbits > 0.0 && orbits < 1000.0, "{line}");
    // One orbit at 440 km is 5602.9 s.
    assert!((days / (orbits * 5602.9 / 86_400.0) - 1.0).abs() < 0.01, "{line}");
    assert!(chrono::DateTime::parse_from_rfc3339(completes).is_ok(), "{line}");
    assert!(completes.ends_with('Z') && !completes.contains('.'), "{line}");
    assert_eq!(stderr(&out), "", "nothing on stderr when it is not a terminal");

    // --json: the stored plan, as before.
    let out = run(bin().args(["replan", "--formation", "1", "--json", "--database-url", &url]));
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let plan = json(&out);
    assert_eq!(
        (plan["id"].as_i64(), plan["formation_id"].as_i64()),
        (Some(2), Some(1)),
        "{plan}"
    );
    assert_eq!(plan["result"]["status"], "solved");
}

#[test]
fn replan_in_an_empty_directory_creates_no_database_and_says_what_to_do() {
    let dir = tempfile::tempdir().unwrap();
    for json_flag in [false, true] {
        let mut cmd = bin();
        cmd.args(["replan", "--formation", "1"])
            .current_dir(dir.path())
            .env_remove("DRAGFLEET_DATABASE_URL");
        if json_flag {
            cmd.arg("--json");
        }
        let out = run(&mut cmd);
        assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
        let e = stderr(&out);
        let path = dir.path().canonicalize().unwrap().join("dragfleet.db");
        assert!(
            e.starts_with(&format!("error: there is no database at {}: ", path.display())),
            "{e}"
        );
        assert!(
            e.contains("run `dragfleet migrate`") && e.contains("--database-url"),
            "{e}"
        );
        assert_eq!(e.lines().count(), 1, "{e}");
        if json_flag {
            let v = json(&out);
            assert_eq!(v["status"], "replan_failed", "{v}");
            assert!(
                v["error"]
                    .as_str()
                    .unwrap()
                    .starts_with("there is no database at "),
                "{v}"
            );
        } else {
            assert_eq!(stdout(&out), "");
        }
        let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert!(left.is_empty(), "replan created {left:?}");
    }
}

#[test]
fn an_unreachable_postgresql_url_fails_after_the_5_s_connect_timeout_with_a_sentence() {
    // Port 9 (discard) refuses; the password must never reach a message. `replan` and `migrate`
    // run at once, each on its own clock.
    let url = "postgres://nobody:s3cret@127.0.0.1:9/x";
    let runs: Vec<_> = [vec!["replan", "--formation", "1"], vec!["migrate"]]
        .into_iter()
        .map(|args| {
            std::thread::spawn(move || {
                let started = Instant::now();
                let out = run(bin().args(&args).args(["--database-url", url]));
                (args[0], started.elapsed(), out)
            })
        })
        .collect();
    for handle in runs {
        let (command, took, out) = handle.join().unwrap();
        let e = stderr(&out);
        // Storage gives the server 5 s; the process around it adds milliseconds (a second of
        // margin for a loaded machine).
        assert!(took < Duration::from_secs(6), "{command} took {took:?}: {e}");
        assert_eq!(out.status.code(), Some(3), "{command}: {e}");
        assert_eq!(
            e,
            "error: cannot reach the database postgres://nobody:***@127.0.0.1:9/x: it did not answer \
             within 5 s; check that the server is running and that the URL is right (--database-url \
             or DRAGFLEET_DATABASE_URL)\n",
            "{command}"
        );
    }
}

/// The exit codes as `dragfleet --help` lists them.
const EXIT_CODES: [(i32, &str); 5] = [
    (0, "success"),
    (1, "the work failed"),
    (2, "usage"),
    (3, "the database cannot be reached"),
    (4, "the planner is busy"),
];

#[test]
fn exit_codes_are_the_documented_ones_in_help_and_the_readme() {
    // 0: success.
    let out = run(bin().args(["feasibility", "--altitude-km", "440", "--inclination-deg", "51.5"]));
    assert_eq!(out.status.code(), Some(0));
    // 1: the work failed (an invalid scenario; a formation that does not exist).
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, paper_toml().replace("u_min = 0.2", "u_min = 1.0")).unwrap();
    let out = run(bin().arg("plan").arg(&bad));
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let url = format!("sqlite://{}", dir.path().join("empty.db").display());
    let out = run(bin().args(["migrate", "--database-url", &url]));
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let out = run(bin().args(["replan", "--formation", "7", "--json", "--database-url", &url]));
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert_eq!(
        json(&out),
        json!({"status": "replan_failed", "error": "formation 7 does not exist"})
    );
    assert_eq!(stderr(&out), "error: formation 7 does not exist\n");
    // 2: usage — clap's (an unknown flag: `replan` does not listen, so it takes no --bind) and a
    // bad configuration value.
    let out = run(bin().args(["replan", "--formation", "1", "--bind", "127.0.0.1:1"]));
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("--bind"));
    let out = run(bin().args(["serve", "--bind", "not-an-address"]));
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    // 3: the database cannot be opened (a directory where the SQLite file should be).
    let out = run(bin().args(["migrate", "--database-url"]).arg(dir.path()));
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(
        stderr(&out).starts_with("error: cannot open the database "),
        "{}",
        stderr(&out)
    );
    // 4 cannot be provoked from outside (a `replan` process has its own planner); the table
    // holds it to the documentation.
    let help = stdout(&run(bin().arg("--help")));
    let readme = std::fs::read_to_string(repo().join("README.md")).unwrap();
    for (code, meaning) in EXIT_CODES {
        assert!(
            help.contains(&format!("\n  {code}  {meaning}")),
            "--help lacks exit code {code}:\n{help}"
        );
        assert!(
            readme.contains(&format!("| {code} | {meaning}")),
            "README lacks exit code {code} ({meaning})"
        );
    }
    let replan_help = stdout(&run(bin().args(["replan", "--help"])));
    assert!(replan_help.contains("Exit codes:"), "{replan_help}");
}

/// A short closed loop (a 20° phasing, ℓ = 0, a few hundred orbits) in `dir`.
fn short_simulation(dir: &Path) -> PathBuf {
    let path = dir.join("short.toml");
    let toml = paper_toml()
        .replace("horizon_orbits = 1500", "horizon_orbits = 400")
        .replace("l = 2", "l = 0")
        .replace("dtheta_f_deg = 0.0", "dtheta_f_deg = 20.0")
        + "\n[simulation]\nreplan_every_orbits = 10\n";
    // [simulation] must follow the top-level keys: the paper file ends with its satellites.
    std::fs::write(&path, toml).unwrap();
    path
}

#[test]
fn progress_is_absent_when_stderr_is_not_a_terminal() {
    let dir = tempfile::tempdir().unwrap();
    let short = short_simulation(dir.path());
    for args in [vec!["simulate"], vec!["simulate", "--json"]] {
        let out = run(bin().args(&args).arg(&short));
        assert!(out.status.success(), "{}", stderr(&out));
        assert_eq!(stderr(&out), "", "{args:?}");
        assert!(!stdout(&out).contains('\r') && !stdout(&out).contains('\u{1b}'));
    }
    let out = run(bin().arg("plan").arg(scenario("paper-lp-2sat.toml")));
    assert!(out.status.success());
    assert_eq!(stderr(&out), "");
}

#[test]
fn progress_is_drawn_on_a_terminal_and_cleared_before_the_result() {
    // `script` (util-linux) runs the command on a pseudo-terminal and copies what it draws.
    let dir = tempfile::tempdir().unwrap();
    let short = short_simulation(dir.path());
    let cmd = format!(
        "{} simulate --no-open-loop {}",
        env!("CARGO_BIN_EXE_dragfleet"),
        short.display()
    );
    let out = run(Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .env("TERM", "xterm"));
    assert!(out.status.success(), "{}", stderr(&out));
    let screen = stdout(&out);
    assert!(
        screen.contains("orbit ") && screen.contains("re-plans"),
        "{screen}"
    );
    // The table comes after the last drawing of the bar.
    let bar = screen.rfind("re-plans").unwrap();
    let table = screen
        .find("scenario      paper-lp-2sat")
        .unwrap_or_else(|| panic!("{screen}"));
    assert!(bar < table, "{screen}");
}

#[test]
fn demo_serves_a_fresh_database_prints_its_sign_in_and_flies_the_days_asked() {
    let dir = tempfile::tempdir().unwrap();
    let url = format!("sqlite://{}", dir.path().join("demo.db").display());
    let out = run(bin().args([
        "demo",
        "--days",
        "2",
        "--speed",
        "max",
        "--exit",
        "--bind",
        "127.0.0.1:0",
        "--database-url",
        &url,
    ]));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.contains("sign in as demo / "), "{text}");
    // One line per simulated day from day 0, the first command plan uplinked at once.
    for day in ["day   0.0", "day   1.0", "day   2.0"] {
        assert!(text.contains(day), "{day}: {text}");
    }
    assert!(text.contains("uplinks 1"), "{text}");
    // The same database again: it has satellites now, and the demo refuses it, naming the flag.
    let again = run(bin().args([
        "demo",
        "--days",
        "1",
        "--exit",
        "--bind",
        "127.0.0.1:0",
        "--database-url",
        &url,
    ]));
    assert_eq!(again.status.code(), Some(2));
    let err = String::from_utf8_lossy(&again.stderr);
    assert!(
        err.contains("--database-url") && err.contains("without satellites"),
        "{err}"
    );
}

#[test]
fn demo_names_the_flag_of_a_bad_fault_option() {
    for (args, field) in [
        (vec!["--speed", "fast"], "--speed"),
        (vec!["--missed-tracking", "3"], "--missed-tracking"),
        (vec!["--late-uplink", "2"], "--late-uplink"),
        (vec!["--ignore-commands", "sat-9"], "--ignore-commands"),
        (vec!["--density-scale", "0"], "--density-scale"),
    ] {
        let out = run(bin()
            .arg("demo")
            .args(&args)
            .args(["--exit", "--bind", "127.0.0.1:0"]));
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(field), "{args:?}: {err}");
    }
}

#[test]
fn simulate_monte_carlo_reports_every_run_and_the_spread_the_same_on_one_thread_or_two() {
    let dir = tempfile::tempdir().unwrap();
    // w_θ = 10: with 1, the L1 cost leaves the last 0.2° of a short phasing uncorrected.
    let short = short_simulation(dir.path());
    let toml = std::fs::read_to_string(&short)
        .unwrap()
        .replace("w_theta = 1.0", "w_theta = 10.0");
    std::fs::write(&short, toml).unwrap();
    let out_dir = dir.path().join("mc");
    let campaign = |threads: &str, out: Option<&Path>| {
        let mut cmd = bin();
        cmd.args([
            "simulate",
            "--json",
            "--monte-carlo",
            "3",
            "--estimate-drag",
            "--threads",
            threads,
        ])
        .arg(&short);
        if let Some(o) = out {
            cmd.arg("--out").arg(o);
        }
        json(&run(&mut cmd))
    };
    let one = campaign("1", Some(&out_dir));
    let two = campaign("2", None);
    assert_eq!(one["summary"]["runs"], 3);
    let runs = one["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 3);
    for (a, b) in runs.iter().zip(two["runs"].as_array().unwrap()) {
        assert_eq!(a["draw"], b["draw"]);
        assert_eq!(a["t_f_s"], b["t_f_s"]);
        assert_eq!(a["dtheta_error_rad"], b["dtheta_error_rad"]);
    }
    // The settings drawn are the documented defaults: density ±30 %, area ±15 %.
    assert_eq!(one["settings"]["density_spread"], 0.3);
    assert_eq!(one["settings"]["area_spread"], 0.15);
    let rate = one["summary"]["success_rate"].as_f64().unwrap();
    assert!((0.0..=1.0).contains(&rate));
    let csv = std::fs::read_to_string(out_dir.join("runs.csv")).unwrap();
    assert_eq!(csv.lines().count(), 4, "{csv}");
    assert!(csv.starts_with("estimate_drag,run,density_scale,"), "{csv}");
    for svg in ["t_f_cdf.svg", "errors_cdf.svg"] {
        assert!(
            std::fs::read_to_string(out_dir.join(svg))
                .unwrap()
                .starts_with("<svg")
        );
    }
}

#[test]
fn a_monte_carlo_setting_out_of_range_names_its_flag_and_its_flags_need_the_campaign() {
    let dir = tempfile::tempdir().unwrap();
    let short = short_simulation(dir.path());
    let out = run(bin()
        .args(["simulate", "--monte-carlo", "2", "--density-spread", "1.5"])
        .arg(&short));
    assert!(!out.status.success());
    assert!(stderr(&out).contains("--density-spread"), "{}", stderr(&out));
    let out = run(bin().args(["simulate", "--missed-uplinks", "0.1"]).arg(&short));
    assert!(!out.status.success());
    assert!(stderr(&out).contains("--monte-carlo"), "{}", stderr(&out));
}

#[test]
fn simulate_with_assigned_slots_is_established_sooner_than_in_the_manifests_order() {
    // The staggered release: the manifest's order sends each satellite across another's path.
    // Allocated by the pairwise minimum times (closed-form bang–coast–bang, a lower bound on any
    // plan since members share the chief), the closed loop (J2..J6, drag, e = 0.005, re-planning
    // every five orbits) must be established sooner than in the given order, and no sooner than
    // the allocation's own bound: its latest pairwise minimum time.
    let fly = |assign: bool| {
        let mut cmd = bin();
        cmd.args(["simulate", "--json", "--no-open-loop"]);
        if assign {
            cmd.arg("--assign-slots");
        }
        let out = run(cmd.arg(scenario("staggered-release-4sat.toml")));
        assert!(out.status.success(), "{}", stderr(&out));
        json(&out)
    };
    let (given, assigned) = (fly(false), fly(true));
    for r in [&given, &assigned] {
        assert_eq!(r["stop"], "converged", "{r}");
    }
    let slots = &assigned["slots"];
    assert_eq!(slots["taken"], "chosen", "{slots}");
    let moved = slots["members"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["given_slot"] != m["slot"])
        .count();
    assert!(moved >= 2, "{slots}");
    let (t_given, t_assigned) = (
        given["t_f_days"].as_f64().unwrap(),
        assigned["t_f_days"].as_f64().unwrap(),
    );
    assert!(t_assigned < t_given, "{t_assigned} vs {t_given} days");
    // The reference orbit's period converts the bound to days: 2π √(a³/μ) at 440 km above the
    // WGS-84 equatorial radius, 5,603 s.
    let a_m: f64 = 6_378_137.0 + 440e3;
    let period_s = std::f64::consts::TAU * (a_m.powi(3) / 3.986_004_418e14).sqrt();
    let bound_days = slots["bottleneck_orbits"]
        .as_f64()
        .unwrap_or_else(|| panic!("a member cannot reach its slot: {slots}"))
        * period_s
        / 86_400.0;
    assert!(
        t_assigned >= bound_days,
        "{t_assigned} vs the bound {bound_days} days"
    );
    eprintln!(
        "established in {t_assigned:.1} days allocated, {t_given:.1} in the manifest's order (bound {bound_days:.1})"
    );
}

#[test]
fn simulate_reports_each_pairs_closest_approach_in_the_truth_and_keeps_pairs_apart_when_asked() {
    // Scenario 1 flown by the closed loop, then again with every re-plan keeping pairs 1 km
    // apart (`--keep-apart`): each of the six pairs parts and comes back to a closest approach
    // the truth's propagated states measure (sampled every 30 s while near), reported once it
    // has parted, no later than the run; kept apart, the least of them is no closer.
    let fly = |keep: bool| {
        let mut cmd = bin();
        cmd.args(["simulate", "--json", "--no-open-loop"]);
        if keep {
            cmd.arg("--keep-apart");
        }
        let out = run(cmd.arg(scenario("iss-line-4sat.toml")));
        assert!(out.status.success(), "{}", stderr(&out));
        json(&out)
    };
    let least = |r: &Value| {
        let pairs = r["closest_approaches"].as_array().unwrap();
        assert_eq!(pairs.len(), 6, "{r}");
        let end = r["t_f_days"].as_f64().unwrap() + 1.0;
        pairs
            .iter()
            .map(|c| {
                assert!(c["parted_days"].as_f64().is_some(), "{c}");
                let d = c["distance_km"].as_f64().unwrap_or_else(|| panic!("{c}"));
                let at = c["at_days"].as_f64().unwrap();
                assert!(d > 0.0 && (0.0..end).contains(&at), "{c}");
                d
            })
            .fold(f64::INFINITY, f64::min)
    };
    let (free, kept) = (fly(false), fly(true));
    for (r, keep) in [(&free, false), (&kept, true)] {
        assert_eq!(r["stop"], "converged", "{r}");
        assert_eq!(r["keep_apart"], keep, "{r}");
        assert_eq!(r["min_separation_km"], 1.0, "{r}");
    }
    let (f, k) = (least(&free), least(&kept));
    eprintln!("closest in the truth: {f:.3} km free, {k:.3} km kept apart");
    assert!(k >= f, "kept apart {k} km, free {f} km");
}
