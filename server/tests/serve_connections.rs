#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The server's connections, over a real socket on port 0: a client that stalls in the middle of
//! its request line, or keeps a connection idle after its answer, is disconnected (a short
//! header-read timeout here; only that the connection closed is asserted, not when); the rate
//! limit keys a client without an operator name by its address; the server stops when told.

mod common;

use std::net::SocketAddr;
use std::time::Duration;

use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};

use dragfleet::api::{AuthSettings, HttpLimits, app_with};
use dragfleet::ops::Context;

/// A server on 127.0.0.1:0 with these limits and header-read timeout; its address and the
/// sender that stops it, and the task that serves.
async fn start(
    limits: HttpLimits,
    header_read: Duration,
) -> (
    SocketAddr,
    tokio::sync::oneshot::Sender<()>,
    tokio::task::JoinHandle<()>,
    common::TestStore,
) {
    let store = common::sqlite().await;
    let router = app_with(Context::new(store.store.clone()), limits, AuthSettings::default());
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    let (tx, rx) = tokio::sync::oneshot::channel::<()>();
    let task = tokio::spawn(dragfleet::server::serve(listener, router, header_read, async {
        let _ = rx.await;
    }));
    (addr, tx, task, store)
}

/// Read until the peer closes (Ok) or a safety bound passes (Err): whatever arrives is returned.
async fn read_until_closed(stream: &mut TcpStream) -> Result<Vec<u8>, Vec<u8>> {
    let mut got = Vec::new();
    let mut buf = [0u8; 4096];
    loop {
        match tokio::time::timeout(Duration::from_secs(60), stream.read(&mut buf)).await {
            Ok(Ok(0) | Err(_)) => return Ok(got),
            Ok(Ok(n)) => got.extend_from_slice(&buf[..n]),
            Err(_) => return Err(got),
        }
    }
}

fn no_rate_limit() -> HttpLimits {
    HttpLimits {
        rate_limit_per_s: 0.0,
        ..HttpLimits::default()
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_client_that_stalls_in_its_request_line_is_disconnected() {
    let (addr, stop, task, _store) = start(no_rate_limit(), Duration::from_millis(300)).await;
    let mut stream = TcpStream::connect(addr).await.unwrap();
    stream.write_all(b"GET /heal").await.unwrap();
    let got = read_until_closed(&mut stream).await;
    assert!(got.is_ok(), "the server still holds the stalled connection");
    stop.send(()).unwrap();
    task.await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_idle_kept_alive_connection_is_closed_after_its_answer() {
    let (addr, stop, task, _store) = start(no_rate_limit(), Duration::from_millis(300)).await;
    let mut stream = TcpStream::connect(addr).await.unwrap();
    stream
        .write_all(b"GET /healthz HTTP/1.1\r\nHost: localhost\r\n\r\n")
        .await
        .unwrap();
    let got = read_until_closed(&mut stream).await;
    let text = String::from_utf8_lossy(got.as_ref().unwrap_or_else(|g| g)).into_owned();
    assert!(text.starts_with("HTTP/1.1 200"), "{text}");
    assert!(got.is_ok(), "the server still holds the idle connection: {text}");
    stop.send(()).unwrap();
    task.await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_client_without_credentials_is_refused_and_rate_limited_by_its_address() {
    let limits = HttpLimits {
        rate_limit_per_s: 0.01,
        rate_limit_burst: 1,
        ..HttpLimits::default()
    };
    let (addr, stop, task, _store) = start(limits, Duration::from_secs(10)).await;
    let mut statuses = Vec::new();
    for _ in 0..2 {
        let mut stream = TcpStream::connect(addr).await.unwrap();
        stream
            .write_all(b"GET /api/v1/satellites HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n")
            .await
            .unwrap();
        let got = read_until_closed(&mut stream).await.unwrap();
        let text = String::from_utf8_lossy(&got).into_owned();
        statuses.push(text.split(' ').nth(1).unwrap_or("").to_owned());
        if statuses.len() == 2 {
            assert!(text.to_ascii_lowercase().contains("retry-after: "), "{text}");
            assert!(text.contains("application/problem+json"), "{text}");
        }
    }
    // Refused (no credential), and the refusals count against its address.
    assert_eq!(statuses, ["401", "429"]);
    stop.send(()).unwrap();
    task.await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_server_stops_when_told_and_refuses_new_connections() {
    let (addr, stop, task, _store) = start(no_rate_limit(), Duration::from_secs(10)).await;
    stop.send(()).unwrap();
    task.await.unwrap();
    assert!(TcpStream::connect(addr).await.is_err());
}
