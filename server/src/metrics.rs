//! Counters for `/metrics` (Prometheus text format): HTTP requests by route and status with a
//! latency histogram, tracking records accepted and rejected, planner runs. Shared by the HTTP
//! layer (requests) and the operations (records, runs). [`Gauges`] writes the families that the
//! operations read from the stored state at scrape time (`ops::gauges`).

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
                    "dragfleet_http_requests_total{{method=\"{}\",route=\"{}\",status=\"{status}\"}} {n}",
                    escape_label(method),
                    escape_label(route)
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
                let route = escape_label(route);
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

/// A label value as the text format writes it: backslash, double quote and line feed escaped.
#[must_use]
pub fn escape_label(value: &str) -> String {
    let mut out = String::with_capacity(value.len());
    for c in value.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '"' => out.push_str("\\\""),
            '\n' => out.push_str("\\n"),
            c => out.push(c),
        }
    }
    out
}

/// A sample value as the text format writes it (Go's float syntax: `NaN`, `+Inf`, `-Inf`).
fn sample_value(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 { "+Inf".into() } else { "-Inf".into() }
    } else {
        v.to_string()
    }
}

/// One gauge family: its name, help and samples.
#[derive(Debug, Clone)]
struct Family {
    name: &'static str,
    help: &'static str,
    samples: Vec<(Vec<(&'static str, String)>, f64)>,
}

/// Gauge families in the text format, in the order declared; each has its HELP and TYPE lines
/// even without samples (a scraper then knows the name, and an alert over it is not a typo).
#[derive(Debug, Clone, Default)]
pub struct Gauges {
    families: Vec<Family>,
}

impl Gauges {
    /// Declare a family (again: the same one).
    pub fn declare(&mut self, name: &'static str, help: &'static str) {
        if !self.families.iter().any(|f| f.name == name) {
            self.families.push(Family {
                name,
                help,
                samples: Vec::new(),
            });
        }
    }

    /// A sample of a declared family (of an undeclared one, it is declared without help).
    pub fn set(&mut self, name: &'static str, labels: &[(&'static str, &str)], value: f64) {
        self.declare(name, "");
        if let Some(f) = self.families.iter_mut().find(|f| f.name == name) {
            f.samples
                .push((labels.iter().map(|(k, v)| (*k, escape_label(v))).collect(), value));
        }
    }

    /// The names declared.
    #[must_use]
    pub fn names(&self) -> Vec<&'static str> {
        self.families.iter().map(|f| f.name).collect()
    }

    /// The text exposition.
    #[must_use]
    pub fn render(&self) -> String {
        let mut s = String::new();
        for f in &self.families {
            let help = f.help.replace('\\', "\\\\").replace('\n', "\\n");
            let _ = writeln!(s, "# HELP {} {help}\n# TYPE {} gauge", f.name, f.name);
            for (labels, v) in &f.samples {
                let _ = write!(s, "{}", f.name);
                if !labels.is_empty() {
                    let inner: Vec<String> = labels.iter().map(|(k, v)| format!("{k}=\"{v}\"")).collect();
                    let _ = write!(s, "{{{}}}", inner.join(","));
                }
                let _ = writeln!(s, " {}", sample_value(*v));
            }
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::{Gauges, escape_label};

    #[test]
    fn label_values_escape_backslash_quote_and_line_feed() {
        // The text format's three escapes (Prometheus, "Exposition formats").
        assert_eq!(escape_label("a\\b\"c\nd"), "a\\\\b\\\"c\\nd");
        assert_eq!(escape_label("plain"), "plain");
    }

    #[test]
    fn a_gauge_family_has_help_and_type_lines_even_without_samples() {
        let mut g = Gauges::default();
        g.declare("x_seconds", "An age.");
        g.declare("y", "Empty.");
        g.set("x_seconds", &[("name", "q\"")], 1.5);
        g.set("x_seconds", &[], f64::INFINITY);
        assert_eq!(
            g.render(),
            "# HELP x_seconds An age.\n# TYPE x_seconds gauge\nx_seconds{name=\"q\\\"\"} 1.5\nx_seconds +Inf\n# HELP y Empty.\n# TYPE y gauge\n"
        );
    }
}
