#![allow(clippy::unwrap_used, clippy::expect_used)]
//! One real server on port 0: `dragfleet serve` started as a process, spoken to over TCP, stopped
//! with SIGTERM (graceful shutdown: exit status 0).

mod common;

use std::process::Command;

use common::process::ServeProcess;

/// `dragfleet serve` on `db_url`; requests with a Content-Type.
struct Server(ServeProcess);

impl Server {
    fn start(db_url: &str) -> Self {
        Self(ServeProcess::start(db_url, &[]))
    }

    fn request(&self, method: &str, path: &str, content_type: &str, body: &str) -> (u16, String) {
        // Every request is signed (as the process's admin, `tester`).
        self.0
            .request(method, path, &[("Content-Type", content_type)], body)
    }

    fn stop(self) -> std::process::ExitStatus {
        self.0.stop()
    }
}

#[test]
fn a_real_server_on_port_0_serves_ingests_and_stops_gracefully_on_sigterm() {
    let dir = tempfile::tempdir().unwrap();
    let url = format!("sqlite://{}", dir.path().join("dragfleet.db").display());
    let server = Server::start(&url);
    let (s, body) = server.request("GET", "/readyz", "text/plain", "");
    assert_eq!(s, 200, "{body}");
    assert!(body.contains("sqlite"));
    let sat = r#"{"name":"ISS (ZARYA)","norad_id":25544,"mass_kg":420000,"drag_coefficient":2.2,"area_high_m2":2000,"area_low_m2":1000}"#;
    let (s, body) = server.request("POST", "/api/v1/satellites", "application/json", sat);
    assert_eq!(s, 201, "{body}");
    let tle =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/data/iss.tle")).unwrap();
    let (s, body) = server.request("POST", "/api/v1/tracking", "text/plain", &tle);
    assert_eq!(s, 200, "{body}");
    assert!(body.contains("\"accepted\":1"), "{body}");
    // A formation of the tour's two CubeSats, for the cron-style `replan` below.
    for (name, norad) in [("CUBE-A", 90001), ("CUBE-B", 90002)] {
        let body = format!(
            r#"{{"name":"{name}","norad_id":{norad},"mass_kg":1.5,"drag_coefficient":2.2,"area_high_m2":0.075,"area_low_m2":0.015}}"#
        );
        assert_eq!(
            server
                .request("POST", "/api/v1/satellites", "application/json", &body)
                .0,
            201
        );
    }
    let cubes = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/data/cubes.tle"
    ))
    .unwrap();
    assert_eq!(
        server.request("POST", "/api/v1/tracking", "text/plain", &cubes).0,
        200
    );
    let f = r#"{"name":"pair","chief_id":2,"members":[{"satellite_id":3,"dtheta_f_deg":0,"l":1}],"da_min_km":-10,"da_max_km":10,"horizon_orbits":1000}"#;
    let (s, body) = server.request("POST", "/api/v1/formations", "application/json", f);
    assert_eq!(s, 201, "{body}");
    let status = server.stop();
    assert!(status.success(), "graceful shutdown exits 0, got {status:?}");
    // The tour's element sets are days old: refused, naming both satellites and their age...
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["replan", "--formation", "1", "--json", "--database-url", &url])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let e: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let why = e["error"].as_str().unwrap();
    assert!(
        why.contains("CUBE-A") && why.contains("CUBE-B") && why.contains("72 h"),
        "{e}"
    );
    // ...unless that is meant.
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args([
            "replan",
            "--formation",
            "1",
            "--json",
            "--accept-stale-tracking",
            "--database-url",
            &url,
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let plan: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        (plan["formation_id"].as_i64(), plan["result"]["status"].as_str()),
        (Some(1), Some("solved")),
        "{plan}"
    );

    // A formation that does not exist: a sentence, the kind cron matches on, a non-zero exit.
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["replan", "--formation", "99", "--json", "--database-url", &url])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let e: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(e["status"], "replan_failed", "{e}");
    assert_eq!(e["error"], "formation 99 does not exist", "{e}");

    // The data survived the restart, and `migrate` on a migrated database is a no-op.
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["migrate", "--database-url", &url])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let server = Server::start(&url);
    let (s, body) = server.request("GET", "/api/v1/satellites/1/states", "text/plain", "");
    assert_eq!(s, 200);
    assert!(body.contains("\"format\":\"tle\""), "{body}");
    server.stop();
}

#[test]
fn a_bad_bind_address_is_named() {
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["serve", "--bind", "not-an-address"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--bind"));
    let out = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["serve"])
        .env("DRAGFLEET_BIND", "nope")
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&out.stderr).contains("DRAGFLEET_BIND"));
}

#[test]
fn a_service_clock_started_in_the_past_stamps_and_ages_everything_on_itself() {
    // DRAGFLEET_CLOCK_START=2020-01-01T00:00:00Z and GPS tracking of 2019-12-31T00:00:00Z: rows
    // are created in 2020 and every view says the tracking is a day old (plus the test's seconds).
    let server = ServeProcess::start_sqlite(&[("DRAGFLEET_CLOCK_START", "2020-01-01T00:00:00Z")]);
    let json = |s: &str| -> serde_json::Value { serde_json::from_str(s).unwrap() };
    let (r, v) = (
        6_378_137.0_f64 + 440e3,
        (3.986_004_418e14_f64 / (6_378_137.0 + 440e3)).sqrt(),
    );
    let mut ids = Vec::new();
    for (name, norad) in [("a", 70001), ("b", 70002)] {
        let body = format!(
            r#"{{"name":"{name}","norad_id":{norad},"mass_kg":1.5,"drag_coefficient":2.2,"area_high_m2":0.075,"area_low_m2":0.015}}"#
        );
        let (s, text) = server.request(
            "POST",
            "/api/v1/satellites",
            &[("Content-Type", "application/json")],
            &body,
        );
        assert_eq!(s, 201, "{text}");
        let sat = json(&text);
        assert!(
            sat["created_at"].as_str().unwrap().starts_with("2020-01-01T00:0"),
            "{sat}"
        );
        ids.push(sat["id"].as_i64().unwrap());
    }
    let i = 51.5_f64.to_radians();
    let state = |norad: i64, dr: f64| {
        format!(
            r#"{{"norad_id":{norad},"epoch":"2019-12-31T00:00:00Z","frame":"GCRF","position_m":[{},0,0],"velocity_m_s":[0,{},{}]}}"#,
            r - dr,
            v * i.cos(),
            v * i.sin()
        )
    };
    let body = format!("[{},{}]", state(70001, 0.0), state(70002, 100.0));
    let (s, text) = server.request(
        "POST",
        "/api/v1/tracking?format=gps",
        &[("Content-Type", "application/json")],
        &body,
    );
    assert_eq!(s, 200, "{text}");
    let f = format!(
        r#"{{"name":"pair","chief_id":{},"members":[{{"satellite_id":{},"l":1}}],"da_min_km":-10,"da_max_km":10,"horizon_orbits":1000}}"#,
        ids[0], ids[1]
    );
    let (s, text) = server.request(
        "POST",
        "/api/v1/formations",
        &[("Content-Type", "application/json")],
        &f,
    );
    assert_eq!(s, 201, "{text}");
    let fid = json(&text)["id"].as_i64().unwrap();
    let day_old = |age: f64| (86_400.0..86_400.0 + 120.0).contains(&age);
    let st = server.get_json(&format!("/api/v1/formations/{fid}/state"));
    assert!(day_old(st["oldest_tracking_age_s"].as_f64().unwrap()), "{st}");
    for e in server.get_json("/api/v1/fleet").as_array().unwrap() {
        assert!(day_old(e["tracking_age_s"].as_f64().unwrap()), "{e}");
    }
    let f = server.get_json(&format!("/api/v1/formations/{fid}"));
    assert!(
        f["created_at"].as_str().unwrap().starts_with("2020-01-01T00:0"),
        "{f}"
    );
    // The next nightly re-plan is the service clock's: 2020-01-01T02:00Z.
    assert_eq!(f["schedule"]["next_replan"], "2020-01-01T02:00:00.000000Z", "{f}");
}

#[test]
fn a_fresh_database_says_how_to_make_the_first_admin_and_refuses_everyone_until_then() {
    use std::io::{BufRead, BufReader};
    use std::process::{Command, Stdio};
    let dir = tempfile::tempdir().unwrap();
    let url = format!("sqlite://{}", dir.path().join("fresh.db").display());
    let mut child = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args(["serve", "--bind", "127.0.0.1:0", "--database-url", &url])
        .env("RUST_LOG", "warn")
        .env("DRAGFLEET_SCHEDULER", "off")
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut out = BufReader::new(child.stdout.take().unwrap());
    let mut lines = Vec::new();
    for _ in 0..3 {
        let mut line = String::new();
        out.read_line(&mut line).unwrap();
        lines.push(line);
    }
    let text = lines.concat();
    assert!(text.contains("no admin account yet"), "{text}");
    assert!(
        text.contains("dragfleet account create --name NAME --role admin --password-stdin"),
        "{text}"
    );
    assert!(
        text.contains(&format!("--database-url {url}")),
        "the command names this database: {text}"
    );
    let addr = lines[0]
        .split("http://")
        .nth(1)
        .and_then(|r| r.split_whitespace().next())
        .unwrap()
        .to_owned();
    // Nothing is open: without a credential every API route is refused (no account exists to
    // hold one), the probes answer.
    let raw = |path: &str| {
        use std::io::{Read, Write};
        let mut s = std::net::TcpStream::connect(&addr).unwrap();
        write!(
            s,
            "GET {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n"
        )
        .unwrap();
        let mut resp = String::new();
        s.read_to_string(&mut resp).unwrap();
        resp.split_whitespace().nth(1).unwrap().to_owned()
    };
    assert_eq!(raw("/api/v1/satellites"), "401");
    assert_eq!(raw("/api/v1/accounts"), "401");
    assert_eq!(raw("/healthz"), "200");
    // The first admin, as the message says; then a token of that admin is accepted.
    let mut create = Command::new(env!("CARGO_BIN_EXE_dragfleet"))
        .args([
            "account",
            "create",
            "--name",
            "root",
            "--role",
            "admin",
            "--password-stdin",
            "--database-url",
            &url,
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    {
        use std::io::Write;
        writeln!(create.stdin.take().unwrap(), "a long enough password").unwrap();
    }
    let done = create.wait_with_output().unwrap();
    assert!(done.status.success(), "{done:?}");
    assert!(String::from_utf8_lossy(&done.stdout).contains("created account root (admin)"));
    let token = common::process::cli_token(&url, "root");
    let mut s = std::net::TcpStream::connect(&addr).unwrap();
    {
        use std::io::{Read, Write};
        write!(
            s,
            "GET /api/v1/accounts HTTP/1.1\r\nHost: {addr}\r\nAuthorization: Bearer {token}\r\nConnection: close\r\n\r\n"
        )
        .unwrap();
        let mut resp = String::new();
        s.read_to_string(&mut resp).unwrap();
        assert!(resp.starts_with("HTTP/1.1 200"), "{resp}");
        assert!(resp.contains("\"name\":\"root\""), "{resp}");
    }
    let _ = child.kill();
    let _ = child.wait();
}
