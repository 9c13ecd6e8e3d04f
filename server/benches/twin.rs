//! The digital twin's speed (issue 13, item 6): DAYS (default 30) of simulated operations of the
//! paper's scenario 1 through the service path — GPS tracking every 6 h over HTTP, the
//! scheduler's nightly re-plans and weekly command plans, the demo operator's approvals and
//! uplinks, the high-fidelity propagation of four satellites — on SQLite, as fast as the machine
//! goes. Prints each run's wall time and where it went, then the medians over RUNS (default 3).
//! Target: a month in ≤ 60 s on the 2-core reference machine.
//! `cargo bench -p dragfleet --bench twin [-- RUNS [DAYS]]`
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::sync::Arc;

use dragfleet::cli::{Scenario, demo_fleet};
use dragfleet::demo::DemoService;
use dragfleet::storage::{SqliteStore, Storage};
use dragfleet::twin::{Twin, TwinSettings, WallTime};

const SCENARIO_1: &str = include_str!("../../scenarios/iss-line-4sat.toml");

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

async fn once(days: f64) -> WallTime {
    let dir = tempfile::tempdir().unwrap();
    let url = format!("sqlite://{}", dir.path().join("twin.db").display());
    let store = SqliteStore::connect(&url).await.unwrap();
    store.migrate().await.unwrap();
    let store: Arc<dyn Storage> = Arc::new(store);
    let fleet = demo_fleet(&Scenario::from_toml(SCENARIO_1).unwrap()).unwrap();
    let service = DemoService::start(store, &fleet.epoch, "127.0.0.1:0".parse().unwrap())
        .await
        .unwrap();
    let mut twin = Twin::new(
        fleet,
        TwinSettings::default(),
        service.sky_client(),
        service.operator_client(),
    )
    .unwrap();
    let report = twin.run(&service, days, &mut |_, _| {}).await.unwrap();
    service.stop().await;
    report.wall
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let runs: usize = args.first().and_then(|s| s.parse().ok()).unwrap_or(3);
    let days: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(30.0);
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .unwrap();
    let mut walls = Vec::new();
    for k in 0..runs {
        let w = rt.block_on(once(days));
        println!(
            "run {}: {days} days in {:.1} s (propagation {:.1}, scheduler {:.1}, tracking ingest {:.1}, operations {:.1}, measuring {:.1})",
            k + 1,
            w.total_s,
            w.propagation_s,
            w.scheduler_s,
            w.tracking_s,
            w.operations_s,
            w.measuring_s
        );
        walls.push(w);
    }
    let m = |f: fn(&WallTime) -> f64| median(walls.iter().map(f).collect());
    println!(
        "twin, scenario 1, {days} days on SQLite: median {:.1} s wall (propagation {:.1} s, scheduler {:.1} s, tracking ingest {:.1} s, operations {:.1} s) over {runs} runs",
        m(|w| w.total_s),
        m(|w| w.propagation_s),
        m(|w| w.scheduler_s),
        m(|w| w.tracking_s),
        m(|w| w.operations_s)
    );
}
