#![allow(clippy::unwrap_used, clippy::expect_used)]
//! An abandoned upload stops its work: a large TLE upload (SGP4 and the mean-element averaging for
//! each of its records, tens of seconds of CPU) over a real socket on port 0, whose client goes
//! away 200 ms after sending it, or whose request deadline passes. The observable is the counter of
//! uploads whose parsing stopped part-way (`dragfleet_abandoned_ingests_total`): the worker
//! increments it only when it sees the request was dropped before its last record. Nothing of the
//! upload is stored. Only that the work stops is asserted, not how fast.

mod common;

use std::net::SocketAddr;
use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::Duration;

use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};

use dragfleet::api::{AuthSettings, HttpLimits, app_with};
use dragfleet::ingest::tle::checksum;
use dragfleet::metrics::Metrics;
use dragfleet::ops::Context;

/// Records in the upload: ~2.8 MB, far more physics than the test waits for.
const RECORDS: usize = 20_000;

/// `n` distinct TLEs of catalog number 25544, epochs a minute apart from 2024 day 100.
fn tle_upload(n: usize) -> String {
    let line = |body: &str| format!("{body}{}\n", checksum(body));
    let mut s = String::with_capacity(n * 140);
    for k in 0..n {
        let day = 100.0 + k as f64 / 1440.0;
        s.push_str(&line(&format!(
            "1 25544U 98067A   24{day:012.8} -.00002182  00000-0 -11606-4 0  292"
        )));
        s.push_str(&line(
            "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.7212539156353",
        ));
    }
    s
}

/// A server on 127.0.0.1:0 with a satellite to match the upload; its address, its counters, the
/// sender that stops it, and the store.
async fn start(
    limits: HttpLimits,
) -> (
    SocketAddr,
    Arc<Metrics>,
    tokio::sync::oneshot::Sender<()>,
    common::TestStore,
) {
    let store = common::sqlite().await;
    let ctx = Context::new(store.store.clone());
    common::known_token(&ctx, "alice", dragfleet::model::account::Role::Admin).await;
    let metrics = ctx.metrics.clone();
    let router = app_with(ctx, limits, AuthSettings::default());
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    let (tx, rx) = tokio::sync::oneshot::channel::<()>();
    tokio::spawn(dragfleet::server::serve(
        listener,
        router,
        Duration::from_secs(10),
        async {
            let _ = rx.await;
        },
    ));
    let sat = r#"{"name":"ISS","norad_id":25544,"mass_kg":420000,"drag_coefficient":2.2,"area_high_m2":2000,"area_low_m2":1000}"#;
    let (status, _) = exchange(addr, "POST", "/api/v1/satellites", "application/json", sat).await;
    assert_eq!(status, 201);
    (addr, metrics, tx, store)
}

fn head(addr: SocketAddr, method: &str, path: &str, content_type: &str, len: usize) -> String {
    format!(
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: {content_type}\r\nContent-Length: {len}\r\n\
         Authorization: Bearer dft_test_alice\r\nConnection: close\r\n\r\n"
    )
}

/// One request on its own connection: status and body.
async fn exchange(
    addr: SocketAddr,
    method: &str,
    path: &str,
    content_type: &str,
    body: &str,
) -> (u16, String) {
    let mut s = TcpStream::connect(addr).await.unwrap();
    s.write_all(head(addr, method, path, content_type, body.len()).as_bytes())
        .await
        .unwrap();
    s.write_all(body.as_bytes()).await.unwrap();
    let mut resp = Vec::new();
    s.read_to_end(&mut resp).await.unwrap();
    let text = String::from_utf8_lossy(&resp).into_owned();
    let status = text.split_whitespace().nth(1).unwrap().parse().unwrap();
    let body = text.split_once("\r\n\r\n").map_or("", |(_, b)| b).to_owned();
    (status, body)
}

/// Wait (up to a minute, far beyond what stopping takes) for the first abandoned upload.
async fn abandoned_ingests(metrics: &Metrics) -> u64 {
    for _ in 0..600 {
        let n = metrics.abandoned_ingests.load(Ordering::Relaxed);
        if n > 0 {
            return n;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    metrics.abandoned_ingests.load(Ordering::Relaxed)
}

fn no_rate_limit() -> HttpLimits {
    HttpLimits {
        rate_limit_per_s: 0.0,
        ..HttpLimits::default()
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_upload_whose_client_goes_away_stops_its_physics_and_stores_nothing() {
    let (addr, metrics, stop, store) = start(no_rate_limit()).await;
    let body = tle_upload(RECORDS);
    let mut s = TcpStream::connect(addr).await.unwrap();
    s.write_all(head(addr, "POST", "/api/v1/tracking", "text/plain", body.len()).as_bytes())
        .await
        .unwrap();
    s.write_all(body.as_bytes()).await.unwrap();
    tokio::time::sleep(Duration::from_millis(200)).await;
    drop(s);
    assert_eq!(abandoned_ingests(&metrics).await, 1);
    assert_eq!(metrics.ingested_records.load(Ordering::Relaxed), 0);
    let stored = store.store.tracking_entries(1, None, None).await.unwrap();
    assert!(stored.is_empty(), "{} records stored", stored.len());
    stop.send(()).unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_upload_past_its_deadline_answers_503_and_stops_its_physics() {
    let limits = HttpLimits {
        request_timeout: Duration::from_secs(1),
        ..no_rate_limit()
    };
    let (addr, metrics, stop, store) = start(limits).await;
    let (status, body) = exchange(
        addr,
        "POST",
        "/api/v1/tracking",
        "text/plain",
        &tle_upload(RECORDS),
    )
    .await;
    assert_eq!(status, 503, "{body}");
    assert_eq!(abandoned_ingests(&metrics).await, 1);
    let stored = store.store.tracking_entries(1, None, None).await.unwrap();
    assert!(stored.is_empty(), "{} records stored", stored.len());
    stop.send(()).unwrap();
}
