//! A strict reader of the Prometheus text exposition format 0.0.4 (prometheus.io, "Exposition
//! formats"), written from the format's description and not from our writer: every line is a
//! `# HELP`, a `# TYPE`, another comment, blank, or a sample `name{label="value",…} value`;
//! names match `[a-zA-Z_:][a-zA-Z0-9_:]*`, label names `[a-zA-Z_][a-zA-Z0-9_]*`, label values
//! escape only `\\`, `\"` and `\n`; values are Go floats (`+Inf`, `-Inf`, `NaN`); a family's TYPE
//! comes before its samples and at most once; no series repeats.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use std::collections::{BTreeMap, BTreeSet};

/// One sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Its name (a histogram's with its `_bucket`, `_sum` or `_count`).
    pub name: String,
    /// Its labels.
    pub labels: BTreeMap<String, String>,
    /// Its value.
    pub value: f64,
}

/// An exposition read.
#[derive(Debug, Clone, Default)]
pub struct Exposition {
    /// Family name → its TYPE.
    pub types: BTreeMap<String, String>,
    /// Family name → its HELP.
    pub helps: BTreeMap<String, String>,
    /// The samples, in order.
    pub samples: Vec<Sample>,
}

impl Exposition {
    /// The samples of `name` whose labels include every pair of `labels`.
    pub fn find(&self, name: &str, labels: &[(&str, &str)]) -> Vec<&Sample> {
        self.samples
            .iter()
            .filter(|s| {
                s.name == name
                    && labels
                        .iter()
                        .all(|(k, v)| s.labels.get(*k).map(String::as_str) == Some(*v))
            })
            .collect()
    }

    /// The one sample of `name` with `labels`; panics unless exactly one.
    pub fn value(&self, name: &str, labels: &[(&str, &str)]) -> f64 {
        let found = self.find(name, labels);
        assert_eq!(found.len(), 1, "{name} {labels:?}: {found:?}");
        found[0].value
    }

    /// Is `name` a family or a sample name of one (a histogram's or a summary's parts)?
    pub fn knows(&self, name: &str) -> bool {
        self.types.contains_key(name)
            || ["_bucket", "_sum", "_count"].iter().any(|suffix| {
                name.strip_suffix(suffix).is_some_and(|base| {
                    matches!(
                        self.types.get(base).map(String::as_str),
                        Some("histogram" | "summary")
                    )
                })
            })
    }
}

fn is_name(s: &str) -> bool {
    let mut c = s.chars();
    c.next()
        .is_some_and(|f| f.is_ascii_alphabetic() || f == '_' || f == ':')
        && c.all(|x| x.is_ascii_alphanumeric() || x == '_' || x == ':')
}

fn is_label_name(s: &str) -> bool {
    let mut c = s.chars();
    c.next().is_some_and(|f| f.is_ascii_alphabetic() || f == '_')
        && c.all(|x| x.is_ascii_alphanumeric() || x == '_')
}

fn float(s: &str) -> Result<f64, String> {
    match s {
        "+Inf" | "Inf" => Ok(f64::INFINITY),
        "-Inf" => Ok(f64::NEG_INFINITY),
        "NaN" => Ok(f64::NAN),
        _ => s
            .parse::<f64>()
            .map_err(|e| format!("value {s:?}: {e}"))
            .and_then(|v| {
                // Rust also reads "inf" and "infinity", which Go's ParseFloat spells differently.
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(format!("value {s:?} is not Go's float syntax"))
                }
            }),
    }
}

/// The family a sample name belongs to, given the TYPEs seen.
fn family_of<'a>(name: &'a str, types: &BTreeMap<String, String>) -> Option<&'a str> {
    if types.contains_key(name) {
        return Some(name);
    }
    ["_bucket", "_sum", "_count"]
        .iter()
        .filter_map(|s| name.strip_suffix(s))
        .find(|b| matches!(types.get(*b).map(String::as_str), Some("histogram" | "summary")))
}

/// `{a="x",b="y"}` (the braces stripped) into labels.
fn labels(text: &str, line: &str) -> Result<BTreeMap<String, String>, String> {
    let mut out = BTreeMap::new();
    let mut chars = text.chars().peekable();
    loop {
        while chars.peek() == Some(&' ') {
            chars.next();
        }
        if chars.peek().is_none() {
            return Ok(out);
        }
        let key: String = std::iter::from_fn(|| chars.next_if(|c| *c != '=')).collect();
        let key = key.trim().to_owned();
        if !is_label_name(&key) {
            return Err(format!("label name {key:?} in {line:?}"));
        }
        if chars.next() != Some('=') || chars.next() != Some('"') {
            return Err(format!("label {key} is not =\"…\" in {line:?}"));
        }
        let mut value = String::new();
        loop {
            match chars.next() {
                None => return Err(format!("unterminated value of {key} in {line:?}")),
                Some('"') => break,
                Some('\\') => match chars.next() {
                    Some('\\') => value.push('\\'),
                    Some('"') => value.push('"'),
                    Some('n') => value.push('\n'),
                    other => return Err(format!("escape \\{other:?} in {line:?}")),
                },
                Some('\n') => return Err(format!("raw line feed in {line:?}")),
                Some(c) => value.push(c),
            }
        }
        if out.insert(key.clone(), value).is_some() {
            return Err(format!("label {key} twice in {line:?}"));
        }
        match chars.next() {
            None => return Ok(out),
            Some(',') => {}
            Some(c) => return Err(format!("{c:?} after label {key} in {line:?}")),
        }
    }
}

/// Read an exposition, or say which line breaks the format.
pub fn parse(text: &str) -> Result<Exposition, String> {
    let mut e = Exposition::default();
    let mut seen = BTreeSet::new();
    let mut with_samples = BTreeSet::new();
    for line in text.lines() {
        if line.trim().is_empty() {
            continue;
        }
        if let Some(rest) = line.strip_prefix('#') {
            let rest = rest.trim_start();
            let mut parts = rest.splitn(3, ' ');
            match (parts.next(), parts.next(), parts.next()) {
                (Some("TYPE"), Some(name), Some(kind)) => {
                    if !is_name(name) {
                        return Err(format!("TYPE of a bad name: {line:?}"));
                    }
                    if !["counter", "gauge", "histogram", "summary", "untyped"].contains(&kind) {
                        return Err(format!("unknown type: {line:?}"));
                    }
                    if with_samples.contains(name) {
                        return Err(format!("TYPE after its samples: {line:?}"));
                    }
                    if e.types.insert(name.to_owned(), kind.to_owned()).is_some() {
                        return Err(format!("TYPE twice: {line:?}"));
                    }
                }
                (Some("HELP"), Some(name), help) => {
                    if !is_name(name) {
                        return Err(format!("HELP of a bad name: {line:?}"));
                    }
                    if e.helps
                        .insert(name.to_owned(), help.unwrap_or_default().to_owned())
                        .is_some()
                    {
                        return Err(format!("HELP twice: {line:?}"));
                    }
                }
                (Some("TYPE" | "HELP"), _, _) => return Err(format!("malformed: {line:?}")),
                _ => {}
            }
            continue;
        }
        let (series, value) = line
            .rsplit_once(' ')
            .ok_or_else(|| format!("no value: {line:?}"))?;
        let (name, labels) = match series.split_once('{') {
            Some((n, rest)) => {
                let inner = rest
                    .strip_suffix('}')
                    .ok_or_else(|| format!("unclosed labels: {line:?}"))?;
                (n, labels(inner, line)?)
            }
            None => (series, BTreeMap::new()),
        };
        if !is_name(name) {
            return Err(format!("sample name {name:?}"));
        }
        let family = family_of(name, &e.types).ok_or_else(|| format!("sample before its TYPE: {line:?}"))?;
        with_samples.insert(family.to_owned());
        let value = float(value)?;
        if !seen.insert((name.to_owned(), labels.clone())) {
            return Err(format!("series twice: {line:?}"));
        }
        e.samples.push(Sample {
            name: name.to_owned(),
            labels,
            value,
        });
    }
    Ok(e)
}
