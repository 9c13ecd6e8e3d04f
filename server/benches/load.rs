//! A bounded load test of a real `dragfleet serve` (the release build) on 127.0.0.1, on SQLite and,
//! when `DRAGFLEET_TEST_POSTGRES_URL` is set, on PostgreSQL (a database `dragfleet_load` created
//! and dropped there).
//!
//! Setup: 100 satellites with a year of daily TLEs each (36 500 records, posted through the API one
//! satellite's year per request) and a formation of four of them. Then, per backend:
//!
//! 1. `/api/v1/fleet` alone, sequentially on one connection: p50 / p99.
//! 2. An open-loop schedule (requests are sent on time whatever the answers; latency is counted
//!    from the scheduled instant, so queueing shows) at `DRAGFLEET_LOAD_RATE` requests/s (default
//!    500) for `DRAGFLEET_LOAD_SECONDS` (default 60) over 32 keep-alive connections, of mixed reads
//!    (`/fleet`, the satellite list, one satellite's year of tracking, a formation's state,
//!    `/readyz`) and ingests (5 TLEs each): per class the count, errors (non-2xx or transport),
//!    p50 / p99, and the server's resident memory (VmRSS) before and after.
//! 3. Ingest overhead: batches of 1000 new TLEs over HTTP, time per record, against the physics
//!    the server must do for each (the record checks, SGP4 and the mean-element averaging: the
//!    same functions, timed in a loop in this process); the ratio (HTTP − physics) / physics.
//! 4. The OMM XML reader on n and 4n records (time per record; linear means equal).
//!
//! `cargo bench -p dragfleet --bench load`; `DRAGFLEET_LOAD_BACKENDS=sqlite` (or `postgres`)
//! runs one; requests carry an admin's token made with `dragfleet token create` (or
//! `DRAGFLEET_TOKEN`). The figures measured
//! are in the README (Benchmarks).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::Arc;
use std::time::{Duration, Instant};

use chrono::{Datelike, TimeZone, Utc};
use http_body_util::{BodyExt, Full};
use hyper::body::Bytes;
use hyper_util::rt::TokioIo;
use serde_json::{Value, json};
use tokio::net::TcpStream;
use tokio::sync::Mutex;

use dragfleet::ingest::tle::checksum;
use dragfleet::ingest::{BodyFormat, mean_of, physics};
use dragfleet::model::Epoch;

const SATELLITES: usize = 100;
const DAYS: usize = 365;
const CONNECTIONS: usize = 32;
const INGEST_BATCH: usize = 5;
/// Requests of each read alone, in sequence, unless `DRAGFLEET_LOAD_ALONE` (enough for the
/// server's CPU time, counted in ticks of 10 ms, to within a few per cent).
const ALONE: usize = 500;

/// The bearer token the load sends to the server started last (made by `dragfleet token create`
/// on its database unless `DRAGFLEET_TOKEN`).
static TOKEN: std::sync::Mutex<String> = std::sync::Mutex::new(String::new());

/// The `dragfleet` binary under test: this build's, or `DRAGFLEET_LOAD_BIN` (to compare two builds
/// under the same load).
fn binary() -> String {
    std::env::var("DRAGFLEET_LOAD_BIN").unwrap_or_else(|_| env!("CARGO_BIN_EXE_dragfleet").to_owned())
}

/// A `dragfleet serve` child, killed when dropped.
struct Server {
    child: Child,
    addr: String,
}

impl Server {
    fn start(db_url: &str) -> Self {
        let mut child = Command::new(binary())
            .args(["serve", "--bind", "127.0.0.1:0", "--database-url", db_url])
            .env("RUST_LOG", "warn")
            .env("DRAGFLEET_RATE_LIMIT_PER_S", "0")
            .env("DRAGFLEET_SCHEDULER", "off")
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .unwrap();
        let mut line = String::new();
        let mut out = BufReader::new(child.stdout.take().unwrap());
        out.read_line(&mut line).unwrap();
        // The rest (the first-admin hint) is drained so the pipe stays open.
        std::thread::spawn(move || std::io::copy(&mut out, &mut std::io::sink()));
        // The load's account: an admin's token from the CLI, as an operator would make one.
        if std::env::var("DRAGFLEET_TOKEN").is_err() {
            let t = Command::new(binary())
                .args([
                    "token",
                    "create",
                    "--name",
                    "load",
                    "--role",
                    "admin",
                    "--database-url",
                    db_url,
                ])
                .output()
                .unwrap();
            assert!(t.status.success(), "{}", String::from_utf8_lossy(&t.stderr));
            *TOKEN.lock().unwrap() = String::from_utf8_lossy(&t.stdout).trim().to_owned();
        }
        let addr = line
            .split("http://")
            .nth(1)
            .and_then(|r| r.split_whitespace().next())
            .unwrap_or_else(|| panic!("{line}"))
            .to_owned();
        Self { child, addr }
    }

    /// Resident memory [MiB] (VmRSS).
    fn rss_mib(&self) -> f64 {
        let status = std::fs::read_to_string(format!("/proc/{}/status", self.child.id())).unwrap_or_default();
        status
            .lines()
            .find_map(|l| l.strip_prefix("VmRSS:"))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
            .map_or(f64::NAN, |kb| kb / 1024.0)
    }
}

impl Server {
    /// CPU time the server has used [s] (user + system, /proc/<pid>/stat).
    fn cpu_s(&self) -> f64 {
        let stat = std::fs::read_to_string(format!("/proc/{}/stat", self.child.id())).unwrap_or_default();
        let fields: Vec<&str> = stat
            .rsplit_once(')')
            .map_or("", |(_, r)| r)
            .split_whitespace()
            .collect();
        let ticks = |i: usize| {
            fields
                .get(i)
                .and_then(|v| v.parse::<f64>().ok())
                .unwrap_or(f64::NAN)
        };
        let per_s = Command::new("getconf")
            .arg("CLK_TCK")
            .output()
            .ok()
            .and_then(|o| String::from_utf8_lossy(&o.stdout).trim().parse::<f64>().ok())
            .unwrap_or(100.0);
        (ticks(11) + ticks(12)) / per_s
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// One keep-alive HTTP/1.1 connection.
struct Conn {
    send: hyper::client::conn::http1::SendRequest<Full<Bytes>>,
    addr: String,
}

impl Conn {
    async fn open(addr: &str) -> Self {
        let stream = TcpStream::connect(addr).await.unwrap();
        stream.set_nodelay(true).unwrap();
        let (send, conn) = hyper::client::conn::http1::handshake(TokioIo::new(stream))
            .await
            .unwrap();
        tokio::spawn(conn);
        Self {
            send,
            addr: addr.to_owned(),
        }
    }

    /// (status, body); status 0 on a transport error (the connection is then reopened).
    async fn call(&mut self, method: &str, path: &str, content_type: &str, body: String) -> (u16, Bytes) {
        if self.send.ready().await.is_err() {
            *self = Self::open(&self.addr).await;
        }
        let mut req = hyper::Request::builder()
            .method(method)
            .uri(path)
            .header("host", &self.addr)
            .header("content-type", content_type);
        if let Some(token) = std::env::var("DRAGFLEET_TOKEN")
            .ok()
            .or_else(|| Some(TOKEN.lock().unwrap().clone()).filter(|t| !t.is_empty()))
        {
            req = req.header("authorization", format!("Bearer {token}"));
        }
        let req = req.body(Full::new(Bytes::from(body))).unwrap();
        match self.send.send_request(req).await {
            Ok(resp) => {
                let status = resp.status().as_u16();
                match resp.into_body().collect().await {
                    Ok(b) => (status, b.to_bytes()),
                    Err(_) => (0, Bytes::new()),
                }
            }
            Err(_) => {
                *self = Self::open(&self.addr).await;
                (0, Bytes::new())
            }
        }
    }

    async fn json(&mut self, method: &str, path: &str, body: &Value) -> Value {
        let (status, bytes) = self
            .call(method, path, "application/json", body.to_string())
            .await;
        assert!(
            (200..300).contains(&status),
            "{method} {path}: {status} {}",
            String::from_utf8_lossy(&bytes)
        );
        serde_json::from_slice(&bytes).unwrap()
    }
}

/// The two lines of a TLE, checksums appended: satellite `k`'s orbit (474 km, 51.6°, its node
/// regressing 5°/day, its phase 37° from the previous satellite's) at `epoch` (Unix s).
fn tle(k: usize, epoch_s: f64) -> String {
    let line = |body: String| format!("{body}{}\n", checksum(&body));
    let t = Utc.timestamp_opt(epoch_s.floor() as i64, 0).unwrap();
    let day0 = Utc.with_ymd_and_hms(t.year(), 1, 1, 0, 0, 0).unwrap().timestamp() as f64;
    let doy = 1.0 + (epoch_s - day0) / 86_400.0;
    let days = epoch_s / 86_400.0;
    let raan = (247.4627 - 5.0 * days).rem_euclid(360.0);
    let mean_anomaly = (37.0 * k as f64 + 4_400.0 * days).rem_euclid(360.0);
    let norad = 80_000 + k;
    let l1 = format!(
        "1 {norad:05}U 24001A   {:02}{doy:012.8} -.00002182  00000-0 -11606-4 0  999",
        t.year() % 100
    );
    let l2 = format!("2 {norad:05}  51.6416 {raan:8.4} 0006703 130.5360 {mean_anomaly:8.4} 15.30000000 1000");
    line(l1) + &line(l2)
}

fn now_s() -> f64 {
    Utc::now().timestamp_micros() as f64 / 1e6
}

fn quantiles_ms(mut v: Vec<f64>) -> (f64, f64, f64) {
    if v.is_empty() {
        return (f64::NAN, f64::NAN, f64::NAN);
    }
    v.sort_by(f64::total_cmp);
    let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize] * 1e3;
    (q(0.5), q(0.99), q(1.0))
}

/// The request classes of the mix, with their weights (out of 20).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Class {
    Fleet,
    Satellites,
    Tracking,
    FormationState,
    Health,
    Ingest,
}

const MIX: [(Class, usize); 6] = [
    (Class::Fleet, 4),
    (Class::Satellites, 4),
    (Class::Tracking, 4),
    (Class::FormationState, 3),
    (Class::Health, 3),
    (Class::Ingest, 2),
];

struct World {
    satellite_ids: Vec<i64>,
    formation_id: i64,
}

async fn setup(conn: &mut Conn) -> World {
    let end = now_s() - 3_600.0;
    let mut satellite_ids = Vec::with_capacity(SATELLITES);
    let t0 = Instant::now();
    for k in 0..SATELLITES {
        let sat = json!({"name": format!("load-{k:03}"), "norad_id": 80_000 + k, "mass_kg": 1.5,
                         "drag_coefficient": 2.2, "area_high_m2": 0.075, "area_low_m2": 0.015});
        satellite_ids.push(
            conn.json("POST", "/api/v1/satellites", &sat).await["id"]
                .as_i64()
                .unwrap(),
        );
        let body: String = (0..DAYS)
            .map(|d| tle(k, end - (DAYS - 1 - d) as f64 * 86_400.0))
            .collect();
        let (status, bytes) = conn
            .call("POST", "/api/v1/tracking?source=load", "text/plain", body)
            .await;
        let v: Value = serde_json::from_slice(&bytes).unwrap_or_default();
        assert!(
            status == 200 && v["accepted"].as_u64() == Some(DAYS as u64),
            "{status}: {}",
            &String::from_utf8_lossy(&bytes)[..300.min(bytes.len())]
        );
    }
    let dt = t0.elapsed().as_secs_f64();
    println!(
        "  setup: {} satellites × {DAYS} daily TLEs = {} records in {dt:.1} s ({:.0} TLEs/s)",
        SATELLITES,
        SATELLITES * DAYS,
        (SATELLITES * DAYS) as f64 / dt
    );
    let members: Vec<Value> = satellite_ids[1..4]
        .iter()
        .enumerate()
        .map(|(i, id)| json!({"satellite_id": id, "dtheta_f_deg": 0.0, "l": i + 1}))
        .collect();
    let f = json!({"name": "load-formation", "chief_id": satellite_ids[0], "members": members,
                   "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 2000});
    let formation_id = conn.json("POST", "/api/v1/formations", &f).await["id"]
        .as_i64()
        .unwrap();
    World {
        satellite_ids,
        formation_id,
    }
}

/// `path` alone, `n` times in sequence on one connection: p50, p99, max [ms] and errors.
async fn alone(conn: &mut Conn, path: &str, n: usize) -> ((f64, f64, f64), usize) {
    let mut lat = Vec::with_capacity(n);
    let mut errors = 0;
    for _ in 0..n {
        let t = Instant::now();
        let (status, _) = conn.call("GET", path, "application/json", String::new()).await;
        lat.push(t.elapsed().as_secs_f64());
        errors += usize::from(status != 200);
    }
    (quantiles_ms(lat), errors)
}

async fn reads_alone(conn: &mut Conn, world: &World, server: &Server) {
    let (_, body) = conn
        .call("GET", "/api/v1/fleet", "application/json", String::new())
        .await;
    let v: Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(v.as_array().map(Vec::len), Some(SATELLITES));
    let paths = [
        "/api/v1/fleet".to_owned(),
        "/api/v1/satellites".to_owned(),
        format!("/api/v1/satellites/{}/states", world.satellite_ids[7]),
        format!("/api/v1/formations/{}/state", world.formation_id),
        "/readyz".to_owned(),
    ];
    let n = std::env::var("DRAGFLEET_LOAD_ALONE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(ALONE);
    for path in paths {
        let cpu0 = server.cpu_s();
        let ((p50, p99, max), errors) = alone(conn, &path, n).await;
        let cpu_us = (server.cpu_s() - cpu0) / n as f64 * 1e6;
        println!(
            "  {path} alone ({n} in sequence): p50 {p50:.2} ms, p99 {p99:.2} ms, max {max:.2} ms, errors {errors}; \
             server CPU {cpu_us:.0} µs/request"
        );
    }
}

/// A unique epoch for the `n`-th ingested TLE: minutes inside the past year, off the daily grid.
fn ingest_epoch(n: usize) -> f64 {
    let end = now_s() - 7_200.0;
    end - 300.0 * 86_400.0 + (n as f64 * 61.7) % (299.0 * 86_400.0) + 0.123
}

struct Sample {
    class: Class,
    status: u16,
    latency_s: f64,
}

async fn open_loop(addr: &str, world: &World, rate: f64, seconds: f64) -> Vec<Sample> {
    let (tx, rx) = tokio::sync::mpsc::channel::<(Class, Instant, usize)>(1_000_000);
    let rx = Arc::new(Mutex::new(rx));
    let samples = Arc::new(std::sync::Mutex::new(Vec::new()));
    let world = Arc::new((world.satellite_ids.clone(), world.formation_id));
    let mut workers = Vec::new();
    for _ in 0..CONNECTIONS {
        let (rx, samples, world) = (rx.clone(), samples.clone(), world.clone());
        let mut conn = Conn::open(addr).await;
        workers.push(tokio::spawn(async move {
            loop {
                let job = rx.lock().await.recv().await;
                // n: the request's ordinal within its class.
                let Some((class, scheduled, n)) = job else { break };
                let (ids, formation) = (&world.0, world.1);
                let (method, path, ct, body) = match class {
                    Class::Fleet => (
                        "GET",
                        "/api/v1/fleet".to_owned(),
                        "application/json",
                        String::new(),
                    ),
                    Class::Satellites => (
                        "GET",
                        "/api/v1/satellites".to_owned(),
                        "application/json",
                        String::new(),
                    ),
                    Class::Tracking => (
                        "GET",
                        format!("/api/v1/satellites/{}/states", ids[n % ids.len()]),
                        "application/json",
                        String::new(),
                    ),
                    Class::FormationState => (
                        "GET",
                        format!("/api/v1/formations/{formation}/state"),
                        "application/json",
                        String::new(),
                    ),
                    Class::Health => ("GET", "/readyz".to_owned(), "application/json", String::new()),
                    Class::Ingest => {
                        let body: String = (0..INGEST_BATCH)
                            .map(|j| {
                                let m = n * INGEST_BATCH + j;
                                tle(m % SATELLITES, ingest_epoch(m))
                            })
                            .collect();
                        (
                            "POST",
                            "/api/v1/tracking?source=load".to_owned(),
                            "text/plain",
                            body,
                        )
                    }
                };
                let (status, _) = conn.call(method, &path, ct, body).await;
                let latency_s = scheduled.elapsed().as_secs_f64();
                samples.lock().unwrap().push(Sample {
                    class,
                    status,
                    latency_s,
                });
            }
        }));
    }
    let cycle: Vec<Class> = MIX
        .iter()
        .flat_map(|(c, w)| std::iter::repeat_n(*c, *w))
        .collect();
    // The n-th request of its class picks the satellite, so tracking reads and ingests cycle
    // through all the satellites (the schedule index would keep each on the few satellites its
    // slots in the cycle map to).
    let ordinals: Vec<usize> = (0..cycle.len())
        .map(|i| cycle[..i].iter().filter(|c| **c == cycle[i]).count())
        .collect();
    let per_cycle = |c: Class| cycle.iter().filter(|x| **x == c).count();
    let total = (rate * seconds).round() as usize;
    let period = Duration::from_secs_f64(1.0 / rate);
    let start = Instant::now();
    for n in 0..total {
        let at = start + period * n as u32;
        tokio::time::sleep_until(at.into()).await;
        let class = cycle[n % cycle.len()];
        let ordinal = n / cycle.len() * per_cycle(class) + ordinals[n % cycle.len()];
        tx.send((class, at, ordinal)).await.unwrap();
    }
    drop(tx);
    for w in workers {
        w.await.unwrap();
    }
    let sent_for = start.elapsed().as_secs_f64();
    println!(
        "  open loop: {total} requests scheduled over {seconds:.0} s, all answered after {sent_for:.1} s"
    );
    Arc::try_unwrap(samples).ok().unwrap().into_inner().unwrap()
}

fn report(samples: &[Sample]) {
    println!(
        "  {:<16} {:>7} {:>7} {:>9} {:>9} {:>9}",
        "class", "count", "errors", "p50 ms", "p99 ms", "max ms"
    );
    for (class, _) in MIX {
        let of: Vec<&Sample> = samples.iter().filter(|s| s.class == class).collect();
        let errors = of.iter().filter(|s| !(200..300).contains(&s.status)).count();
        let (p50, p99, max) = quantiles_ms(of.iter().map(|s| s.latency_s).collect());
        println!(
            "  {:<16} {:>7} {:>7} {p50:>9.2} {p99:>9.2} {max:>9.2}",
            format!("{class:?}"),
            of.len(),
            errors
        );
    }
}

/// The physics of one record, as the server does it: the checks, SGP4 and the mean elements.
fn physics_of(body: &str, now: Epoch) -> usize {
    let mut ok = 0;
    for r in BodyFormat::Tle.parse(body) {
        let p = r.unwrap();
        physics::check_text(&p).unwrap();
        physics::check_epoch(&p, now).unwrap();
        physics::check_state(&p).unwrap();
        let m = mean_of(&p).unwrap();
        physics::check_mean(&p, &m).unwrap();
        ok += 1;
    }
    ok
}

async fn ingest_overhead(conn: &mut Conn, batches: usize) {
    let n = 1000;
    let (mut http, mut phys, mut parse) = (Vec::new(), Vec::new(), Vec::new());
    for b in 0..batches {
        let body: String = (0..n)
            .map(|j| {
                let m = 10_000_000 + b * n + j;
                tle(m % SATELLITES, ingest_epoch(m) + 17.0)
            })
            .collect();
        let t = Instant::now();
        assert_eq!(physics_of(&body, Epoch::from_unix_us((now_s() * 1e6) as i64)), n);
        phys.push(t.elapsed().as_secs_f64() / n as f64);
        let t = Instant::now();
        assert_eq!(BodyFormat::Tle.parse(&body).len(), n);
        parse.push(t.elapsed().as_secs_f64() / n as f64);
        let t = Instant::now();
        let (status, bytes) = conn
            .call("POST", "/api/v1/tracking?source=load", "text/plain", body)
            .await;
        http.push(t.elapsed().as_secs_f64() / n as f64);
        let v: Value = serde_json::from_slice(&bytes).unwrap_or_default();
        assert!(
            status == 200 && v["accepted"].as_u64() == Some(n as u64),
            "{status}"
        );
    }
    let med = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2] * 1e6
    };
    let (http, phys, parse) = (med(http), med(phys), med(parse));
    println!(
        "  ingest, batches of {n} TLEs (median of {batches}): {http:.0} µs/record over HTTP, physics {phys:.0} µs \
         (of which TLE parsing {parse:.1} µs); overhead (HTTP − physics) / physics = {:.2}",
        (http - phys) / phys
    );
}

fn omm_xml(n: usize) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<ndm>\n");
    for k in 0..n {
        let epoch = Utc.timestamp_opt(1_735_689_600 + k as i64 * 600, 0).unwrap();
        s.push_str(&format!(
            "<omm id=\"CCSDS_OMM_VERS\" version=\"2.0\"><header><CREATION_DATE>2025-01-01T00:00:00</CREATION_DATE>\
             <ORIGINATOR>LOAD</ORIGINATOR></header><body><segment><metadata><OBJECT_NAME>load-000</OBJECT_NAME>\
             <OBJECT_ID>2024-001A</OBJECT_ID><CENTER_NAME>EARTH</CENTER_NAME><REF_FRAME>TEME</REF_FRAME>\
             <TIME_SYSTEM>UTC</TIME_SYSTEM><MEAN_ELEMENT_THEORY>SGP4</MEAN_ELEMENT_THEORY></metadata><data>\
             <meanElements><EPOCH>{}</EPOCH><MEAN_MOTION>15.3</MEAN_MOTION><ECCENTRICITY>0.0006703</ECCENTRICITY>\
             <INCLINATION>51.6416</INCLINATION><RA_OF_ASC_NODE>247.4627</RA_OF_ASC_NODE>\
             <ARG_OF_PERICENTER>130.536</ARG_OF_PERICENTER><MEAN_ANOMALY>325.0288</MEAN_ANOMALY></meanElements>\
             <tleParameters><EPHEMERIS_TYPE>0</EPHEMERIS_TYPE><CLASSIFICATION_TYPE>U</CLASSIFICATION_TYPE>\
             <NORAD_CAT_ID>80000</NORAD_CAT_ID><ELEMENT_SET_NO>999</ELEMENT_SET_NO><REV_AT_EPOCH>1000</REV_AT_EPOCH>\
             <BSTAR>-0.000011606</BSTAR><MEAN_MOTION_DOT>-0.00002182</MEAN_MOTION_DOT><MEAN_MOTION_DDOT>0</MEAN_MOTION_DDOT>\
             </tleParameters></data></segment></body></omm>\n",
            epoch.format("%Y-%m-%dT%H:%M:%S")
        ));
    }
    s.push_str("</ndm>\n");
    s
}

fn omm_xml_linearity() {
    let per_record_us = |n: usize| {
        let text = omm_xml(n);
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let t = Instant::now();
            let out = BodyFormat::OmmXml.parse(&text);
            best = best.min(t.elapsed().as_secs_f64());
            assert!(
                out.iter().all(Result::is_ok),
                "{:?}",
                out.iter().find(|r| r.is_err())
            );
        }
        (best / n as f64 * 1e6, text.len())
    };
    let (a, la) = per_record_us(2_000);
    let (b, lb) = per_record_us(8_000);
    println!(
        "OMM XML reader: {a:.1} µs/record at 2 000 records ({:.1} MB), {b:.1} µs/record at 8 000 ({:.1} MB): ratio {:.2}",
        la as f64 / 1e6,
        lb as f64 / 1e6,
        b / a
    );
}

async fn run(name: &str, db_url: &str, rate: f64, seconds: f64) {
    println!("{name}:");
    let server = Server::start(db_url);
    let mut conn = Conn::open(&server.addr).await;
    let world = setup(&mut conn).await;
    reads_alone(&mut conn, &world, &server).await;
    let (before, cpu0, t0) = (server.rss_mib(), server.cpu_s(), Instant::now());
    let samples = open_loop(&server.addr, &world, rate, seconds).await;
    let (after, cpu1, wall) = (server.rss_mib(), server.cpu_s(), t0.elapsed().as_secs_f64());
    report(&samples);
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!(
        "  server RSS: {before:.1} MiB before the open loop, {after:.1} MiB after; server CPU {:.1} s in {wall:.1} s \
         ({:.2} cores); machine load average {}",
        cpu1 - cpu0,
        (cpu1 - cpu0) / wall,
        load.split_whitespace().take(3).collect::<Vec<_>>().join(" ")
    );
    ingest_overhead(&mut conn, 5).await;
}

fn main() {
    let env_f64 = |k: &str, d: f64| std::env::var(k).ok().and_then(|v| v.parse().ok()).unwrap_or(d);
    let rate = env_f64("DRAGFLEET_LOAD_RATE", 500.0);
    let seconds = env_f64("DRAGFLEET_LOAD_SECONDS", 60.0);
    let backends = std::env::var("DRAGFLEET_LOAD_BACKENDS").unwrap_or_else(|_| "sqlite,postgres".into());
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    println!("load: {rate} requests/s for {seconds} s over {CONNECTIONS} connections");
    omm_xml_linearity();
    if backends.contains("sqlite") {
        let dir = tempfile::tempdir().unwrap();
        let url = format!("sqlite://{}", dir.path().join("load.db").display());
        rt.block_on(run("sqlite", &url, rate, seconds));
    }
    if backends.contains("postgres") {
        match std::env::var("DRAGFLEET_TEST_POSTGRES_URL")
            .ok()
            .filter(|u| !u.trim().is_empty())
        {
            None => println!("postgres: skipped (DRAGFLEET_TEST_POSTGRES_URL is not set)"),
            Some(base) => rt.block_on(async {
                let admin = sqlx::PgPool::connect(&base).await.unwrap();
                sqlx::query("DROP DATABASE IF EXISTS dragfleet_load WITH (FORCE)")
                    .execute(&admin)
                    .await
                    .unwrap();
                sqlx::query("CREATE DATABASE dragfleet_load")
                    .execute(&admin)
                    .await
                    .unwrap();
                let mut url = url::Url::parse(&base).unwrap();
                url.set_path("/dragfleet_load");
                run("postgres", url.as_str(), rate, seconds).await;
                sqlx::query("DROP DATABASE IF EXISTS dragfleet_load WITH (FORCE)")
                    .execute(&admin)
                    .await
                    .unwrap();
            }),
        }
    }
}
