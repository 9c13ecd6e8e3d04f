#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The Prometheus alert rules shipped in `deploy/prometheus/dragfleet-alerts.yml`: each rule has
//! the fields Alertmanager and the on-call need (a name, an expression, how long it must hold, a
//! severity of `page` or `warning`, a summary and a description), and every metric its
//! expression names is one `/metrics` exports (read from a scrape of the service) or `up`. The
//! README names every alert. (When each fires is `promtool test rules`' work, in CI.)

mod common;

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use std::sync::Arc;

use serde::Deserialize;

use common::Client;
use common::prom::parse;
use common::world::{E0, at};
use dragfleet::ops::{Context, ManualClock};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RuleFile {
    groups: Vec<Group>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Group {
    name: String,
    rules: Vec<Rule>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Rule {
    alert: String,
    expr: String,
    #[serde(rename = "for")]
    for_: String,
    labels: BTreeMap<String, String>,
    annotations: BTreeMap<String, String>,
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn rules() -> RuleFile {
    let text = std::fs::read_to_string(repo().join("deploy/prometheus/dragfleet-alerts.yml")).unwrap();
    serde_norway::from_str(&text).unwrap()
}

/// The identifiers of a PromQL expression outside its string literals.
fn identifiers(expr: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut word = String::new();
    let mut quote: Option<char> = None;
    for c in expr.chars().chain(std::iter::once(' ')) {
        if let Some(q) = quote {
            if c == q {
                quote = None;
            }
            continue;
        }
        if c.is_ascii_alphanumeric() || c == '_' || c == ':' {
            word.push(c);
            continue;
        }
        if !word.is_empty() {
            out.insert(std::mem::take(&mut word));
        }
        if matches!(c, '"' | '\'' | '`') {
            quote = Some(c);
        }
    }
    out
}

/// A Prometheus duration as `for` takes it: a whole number and one unit.
fn is_duration(s: &str) -> bool {
    let digits = s.trim_end_matches(['s', 'm', 'h', 'd', 'w']);
    !digits.is_empty() && digits.chars().all(|c| c.is_ascii_digit()) && s.len() == digits.len() + 1
}

#[test]
fn every_alert_rule_has_a_name_an_expression_a_hold_a_severity_a_summary_and_a_description() {
    let file = rules();
    assert!(!file.groups.is_empty());
    let mut names = BTreeSet::new();
    for g in &file.groups {
        assert!(!g.name.is_empty() && !g.rules.is_empty(), "group {g:?}");
        for r in &g.rules {
            assert!(
                r.alert.starts_with("Dragfleet") && r.alert.chars().all(|c| c.is_ascii_alphanumeric()),
                "{}: alert names are DragfleetUpperCamelCase",
                r.alert
            );
            assert!(names.insert(r.alert.clone()), "{} twice", r.alert);
            assert!(!r.expr.trim().is_empty(), "{}", r.alert);
            assert!(is_duration(&r.for_), "{}: for {:?}", r.alert, r.for_);
            let severity = r.labels.get("severity").map(String::as_str);
            assert!(
                matches!(severity, Some("page" | "warning")),
                "{}: severity {severity:?}",
                r.alert
            );
            for key in ["summary", "description"] {
                assert!(
                    r.annotations.get(key).is_some_and(|v| !v.trim().is_empty()),
                    "{}: no {key}",
                    r.alert
                );
            }
        }
    }
    // The conventional alarms of the issue (13, item 3), each by its name here.
    for want in [
        "DragfleetDown",
        "DragfleetTrackingStale",
        "DragfleetTrackingTooOldToPlan",
        "DragfleetDriftFlagRaised",
        "DragfleetJobFailed",
        "DragfleetJobsOverdue",
        "DragfleetCommandPlanRunningOut",
        "DragfleetCommandPlanEnded",
        "DragfleetUplinkOverdue",
        "DragfleetHTTP5xx",
    ] {
        assert!(names.contains(want), "no {want}");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_metric_an_alert_rule_names_is_one_the_service_exports_or_up() {
    let s = common::sqlite().await;
    let ctx = Context::new(s.store.clone()).with_clock(Arc::new(ManualClock::new(&at(E0))));
    let text = Client::new(&ctx).get_text("/metrics").await;
    let exposition = parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let mut up = false;
    for r in rules().groups.iter().flat_map(|g| &g.rules) {
        let ids = identifiers(&r.expr);
        let metrics: Vec<&String> = ids.iter().filter(|i| i.starts_with("dragfleet_")).collect();
        up |= ids.contains("up");
        assert!(
            !metrics.is_empty() || ids.contains("up"),
            "{}: names no metric",
            r.alert
        );
        for m in metrics {
            assert!(exposition.knows(m), "{}: {m} is not exported:\n{text}", r.alert);
        }
    }
    assert!(up, "no rule watches the scrape itself (up)");
}

#[test]
fn the_readme_names_every_alert() {
    let readme = std::fs::read_to_string(repo().join("README.md")).unwrap();
    for r in rules().groups.iter().flat_map(|g| &g.rules) {
        assert!(readme.contains(&r.alert), "the README does not name {}", r.alert);
    }
}

#[test]
fn the_identifier_reader_skips_label_values() {
    let ids = identifiers(r#"sum by (job) (rate(x_total{status=~"5..", route="/a_b"}[5m])) > up"#);
    assert_eq!(
        ids,
        [
            "5m", "by", "job", "rate", "status", "route", "sum", "up", "x_total"
        ]
        .into_iter()
        .map(String::from)
        .collect()
    );
}
