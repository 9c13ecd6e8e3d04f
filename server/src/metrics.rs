//! Counters for `/metrics` (Prometheus text format): HTTP requests by route and status with a
//! latency histogram, tracking records accepted and rejected, planner runs. Shared by the HTTP
//! layer (requests) and the operations (records, runs).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

/// Latency histogram bucket bounds [s].
const BUCKETS_S: [f64; 10] = [0.001, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 5.0];

#[derive(Debug, Default, Clone)]
struct RouteStats {
    count: u64,
    sum_s: f64,
    buckets: [u64; 10],
}

/// Counters behind `/metrics`.
#[derive(Debug, Default)]
pub struct Metrics {
    requests: Mutex<BTreeMap<(String, String, u16), u64>>,
    latency: Mutex<BTreeMap<String, RouteStats>>,
    /// Tracking records accepted.
    pub ingested_records: AtomicU64,
    /// Tracking records rejected.
    pub rejected_records: AtomicU64,
    /// Planner runs.
    pub planner_runs: AtomicU64,
    /// Tracking uploads whose parsing and physics stopped part-way because the request was
    /// abandoned (the client went away, or the deadline passed).
    pub abandoned_ingests: AtomicU64,
}

impl Metrics {
    /// Record one request.
    pub fn observe(&self, method: &str, route: &str, status: u16, seconds: f64) {
        if let Ok(mut m) = self.requests.lock() {
            *m.entry((method.to_owned(), route.to_owned(), status))
                .or_default() += 1;
        }
        if let Ok(mut l) = self.latency.lock() {
            let s = l.entry(route.to_owned()).or_default();
            s.count += 1;
            s.sum_s += seconds;
            for (i, b) in BUCKETS_S.iter().enumerate() {
                if seconds <= *b {
                    s.buckets[i] += 1;
                }
            }
        }
    }

    /// The Prometheus text exposition of every counter.
    #[must_use]
    pub fn render(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# HELP dragfleet_http_requests_total HTTP requests by method, route and status."
        );
        let _ = writeln!(s, "# TYPE dragfleet_http_requests_total counter");
        if let Ok(m) = self.requests.lock() {
            for ((method, route, status), n) in m.iter() {
                let _ = writeln!(
                    s,
                    "dragfleet_http_requests_total{{method=\"{method}\",route=\"{route}\",status=\"{status}\"}} {n}"
                );
            }
        }
        let _ = writeln!(
            s,
            "# HELP dragfleet_http_request_duration_seconds Request latency by route."
        );
        let _ = writeln!(s, "# TYPE dragfleet_http_request_duration_seconds histogram");
        if let Ok(l) = self.latency.lock() {
            for (route, st) in l.iter() {
                for (b, n) in BUCKETS_S.iter().zip(st.buckets) {
                    let _ = writeln!(
                        s,
                        "dragfleet_http_request_duration_seconds_bucket{{route=\"{route}\",le=\"{b}\"}} {n}"
                    );
                }
                let _ = writeln!(
                    s,
                    "dragfleet_http_request_duration_seconds_bucket{{route=\"{route}\",le=\"+Inf\"}} {}",
                    st.count
                );
                let _ = writeln!(
                    s,
                    "dragfleet_http_request_duration_seconds_sum{{route=\"{route}\"}} {}",
                    st.sum_s
                );
                let _ = writeln!(
                    s,
                    "dragfleet_http_request_duration_seconds_count{{route=\"{route}\"}} {}",
                    st.count
                );
            }
        }
        for (name, help, v) in [
            (
                "dragfleet_ingested_records_total",
                "Tracking records accepted.",
                &self.ingested_records,
            ),
            (
                "dragfleet_rejected_records_total",
                "Tracking records rejected.",
                &self.rejected_records,
            ),
            (
                "dragfleet_planner_runs_total",
                "Planner runs.",
                &self.planner_runs,
            ),
            (
                "dragfleet_abandoned_ingests_total",
                "Tracking uploads whose parsing stopped part-way: the client went away or the deadline passed.",
                &self.abandoned_ingests,
            ),
        ] {
            let _ = writeln!(
                s,
                "# HELP {name} {help}\n# TYPE {name} counter\n{name} {}",
                v.load(Ordering::Relaxed)
            );
        }
        s
    }
}
