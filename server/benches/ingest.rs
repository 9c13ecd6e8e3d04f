//! Tracking ingest throughput through the router: batches of 1000 distinct TLEs (one satellite,
//! epochs a minute apart) posted to `/api/v1/tracking`, SGP4 + mean elements + one transaction per
//! batch. Prints the median TLEs/s over RUNS batches (default 5) on SQLite, and on PostgreSQL when
//! `DRAGFLEET_TEST_POSTGRES_URL` is set. `cargo bench -p dragfleet --bench ingest [-- RUNS]`
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::sync::Arc;
use std::time::Instant;

use axum::body::Body;
use axum::http::Request;
use http_body_util::BodyExt;
use tower::ServiceExt;

use dragfleet::api::app;
use dragfleet::ingest::tle::checksum;
use dragfleet::ops::Context;
use dragfleet::storage::{PostgresStore, SqliteStore, Storage};

fn line_with_checksum(body: &str) -> String {
    format!("{body}{}", checksum(body))
}

fn batch(run: usize, n: usize) -> String {
    let mut s = String::with_capacity(n * 150);
    for k in 0..n {
        let day = 100.0 + (run * n + k) as f64 / 1440.0;
        let l1 = format!("1 25544U 98067A   24{day:012.8} -.00002182  00000-0 -11606-4 0  292");
        let l2 = "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.7212539156353";
        s.push_str(&line_with_checksum(&l1));
        s.push('\n');
        s.push_str(&line_with_checksum(l2));
        s.push('\n');
    }
    s
}

async fn run(name: &str, store: Arc<dyn Storage>, runs: usize) {
    store.migrate().await.unwrap();
    let router = app(Context::new(store), 64 * 1024 * 1024);
    let sat = r#"{"name":"ISS","norad_id":25544,"mass_kg":420000,"drag_coefficient":2.2,"area_high_m2":2000,"area_low_m2":1000}"#;
    let req = Request::post("/api/v1/satellites")
        .header("content-type", "application/json")
        .body(Body::from(sat))
        .unwrap();
    router.clone().oneshot(req).await.unwrap();
    let n = 1000;
    let mut rates = Vec::new();
    for r in 0..runs {
        let body = batch(r, n);
        let t0 = Instant::now();
        let req = Request::post("/api/v1/tracking")
            .header("content-type", "text/plain")
            .body(Body::from(body))
            .unwrap();
        let resp = router.clone().oneshot(req).await.unwrap();
        let bytes = resp.into_body().collect().await.unwrap().to_bytes();
        let dt = t0.elapsed().as_secs_f64();
        let v: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
        assert_eq!(
            v["accepted"].as_u64(),
            Some(n as u64),
            "{}",
            &v.to_string()[..300.min(v.to_string().len())]
        );
        rates.push(n as f64 / dt);
    }
    rates.sort_by(f64::total_cmp);
    println!(
        "ingest {name}: median {:.0} TLEs/s over {runs} batches of {n} (min {:.0}, max {:.0})",
        rates[runs / 2],
        rates[0],
        rates[runs - 1]
    );
}

fn main() {
    let runs: usize = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(5);
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .unwrap();
    rt.block_on(async {
        let dir = tempfile::tempdir().unwrap();
        let url = format!("sqlite://{}", dir.path().join("bench.db").display());
        run(
            "sqlite",
            Arc::new(SqliteStore::connect(&url).await.unwrap()),
            runs,
        )
        .await;
        if let Ok(admin) = std::env::var("DRAGFLEET_TEST_POSTGRES_URL") {
            let pool = sqlx::PgPool::connect(&admin).await.unwrap();
            let _ = sqlx::query("DROP DATABASE IF EXISTS dragfleet_bench WITH (FORCE)")
                .execute(&pool)
                .await;
            sqlx::query("CREATE DATABASE dragfleet_bench")
                .execute(&pool)
                .await
                .unwrap();
            let base = admin.rsplit_once('/').map_or(admin.as_str(), |(b, _)| b);
            run(
                "postgres",
                Arc::new(
                    PostgresStore::connect(&format!("{base}/dragfleet_bench"))
                        .await
                        .unwrap(),
                ),
                runs,
            )
            .await;
            let _ = sqlx::query("DROP DATABASE IF EXISTS dragfleet_bench WITH (FORCE)")
                .execute(&pool)
                .await;
        } else {
            println!("ingest postgres: skipped (DRAGFLEET_TEST_POSTGRES_URL unset)");
        }
    });
}
