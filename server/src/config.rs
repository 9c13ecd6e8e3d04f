//! Layered configuration: built-in defaults, then an optional TOML file, then `DRAGFLEET_*`
//! environment variables, then command-line flags.

use serde::Deserialize;
use std::net::SocketAddr;
use std::path::Path;

use crate::model::Epoch;

/// Service configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// Listen address.
    pub bind: SocketAddr,
    /// Database URL: `postgres://…` selects PostgreSQL, otherwise SQLite.
    pub database_url: String,
    /// Largest accepted request body [bytes].
    pub max_body_bytes: usize,
    /// Run the scheduler in this process.
    pub scheduler: bool,
    /// Wall-clock time between scheduler ticks [ms].
    pub scheduler_tick_ms: u64,
    /// Lease of a running job [s].
    pub job_lease_s: u64,
    /// Start the service clock at this instant and run it from there (drills and end-to-end
    /// tests); the system clock when unset.
    pub clock_start: Option<Epoch>,
    /// Plans and command plans refuse tracking older than this [h] unless the request accepts it.
    pub max_tracking_age_h: f64,
    /// A request not answered within this is cut off with 503 [s].
    pub request_timeout_s: u64,
    /// A connection that does not send a request's headers within this, or stays idle between
    /// requests longer, is closed [s].
    pub header_read_timeout_s: u64,
    /// Requests per second each client (its account, else its address) may sustain; 0 turns
    /// rate limiting off.
    pub rate_limit_per_s: f64,
    /// Requests a client may send at once before the rate applies.
    pub rate_limit_burst: u32,
    /// Host names the service answers to (DNS rebinding is refused); none given: the loopback
    /// names and the address it is bound to; `*`: any.
    pub allowed_hosts: Vec<String>,
    /// Reverse proxies whose identity header is believed (single sign-on).
    pub trusted_proxies: Vec<std::net::IpAddr>,
    /// The header such a proxy names the signed-in user in (e.g. `X-Forwarded-User`).
    pub proxy_user_header: Option<String>,
    /// How long a dashboard session lasts [h].
    pub session_ttl_h: f64,
    /// Mark the session cookie Secure (the dashboard is reached over TLS).
    pub secure_cookies: bool,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            bind: SocketAddr::from(([127, 0, 0, 1], 8080)),
            database_url: "sqlite://dragfleet.db".to_owned(),
            max_body_bytes: 8 * 1024 * 1024,
            scheduler: true,
            scheduler_tick_ms: 15_000,
            job_lease_s: 300,
            clock_start: None,
            max_tracking_age_h: 72.0,
            request_timeout_s: 120,
            header_read_timeout_s: 10,
            rate_limit_per_s: 50.0,
            rate_limit_burst: 200,
            allowed_hosts: Vec::new(),
            trusted_proxies: Vec::new(),
            proxy_user_header: None,
            session_ttl_h: 12.0,
            secure_cookies: false,
        }
    }
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileConfig {
    bind: Option<String>,
    database_url: Option<String>,
    max_body_bytes: Option<usize>,
    scheduler: Option<bool>,
    scheduler_tick_ms: Option<u64>,
    job_lease_s: Option<u64>,
    clock_start: Option<String>,
    max_tracking_age_h: Option<f64>,
    request_timeout_s: Option<u64>,
    header_read_timeout_s: Option<u64>,
    rate_limit_per_s: Option<f64>,
    rate_limit_burst: Option<u32>,
    allowed_hosts: Option<Vec<String>>,
    trusted_proxies: Option<Vec<String>>,
    proxy_user_header: Option<String>,
    session_ttl_h: Option<f64>,
    secure_cookies: Option<bool>,
}

impl Config {
    /// Defaults ← `file` ← environment (`DRAGFLEET_BIND`, `DRAGFLEET_DATABASE_URL`,
    /// `DRAGFLEET_MAX_BODY_BYTES`, `DRAGFLEET_MAX_TRACKING_AGE_H`, …) ← the given overrides.
    pub fn load(
        file: Option<&Path>,
        env: &dyn Fn(&str) -> Option<String>,
        bind: Option<&str>,
        database_url: Option<&str>,
    ) -> Result<Self, String> {
        let mut c = Self::default();
        if let Some(path) = file {
            let text =
                std::fs::read_to_string(path).map_err(|e| format!("--config {}: {e}", path.display()))?;
            let f: FileConfig =
                toml::from_str(&text).map_err(|e| format!("--config {}: {e}", path.display()))?;
            if let Some(b) = f.bind {
                c.bind = parse_bind("bind", &b)?;
            }
            if let Some(u) = f.database_url {
                c.database_url = u;
            }
            if let Some(m) = f.max_body_bytes {
                c.max_body_bytes = m;
            }
            if let Some(v) = f.scheduler {
                c.scheduler = v;
            }
            if let Some(v) = f.scheduler_tick_ms {
                c.scheduler_tick_ms = v;
            }
            if let Some(v) = f.job_lease_s {
                c.job_lease_s = v;
            }
            if let Some(v) = f.clock_start {
                c.clock_start = Some(Epoch::parse(&v).map_err(|e| format!("clock_start: {e}"))?);
            }
            if let Some(v) = f.max_tracking_age_h {
                c.max_tracking_age_h = v;
            }
            if let Some(v) = f.request_timeout_s {
                c.request_timeout_s = v;
            }
            if let Some(v) = f.header_read_timeout_s {
                c.header_read_timeout_s = v;
            }
            if let Some(v) = f.rate_limit_per_s {
                c.rate_limit_per_s = v;
            }
            if let Some(v) = f.rate_limit_burst {
                c.rate_limit_burst = v;
            }
            if let Some(v) = f.allowed_hosts {
                c.allowed_hosts = hosts("allowed_hosts", v.iter().map(String::as_str))?;
            }
            if let Some(v) = f.trusted_proxies {
                c.trusted_proxies = proxies("trusted_proxies", v.iter().map(String::as_str))?;
            }
            if let Some(v) = f.proxy_user_header {
                c.proxy_user_header = Some(v);
            }
            if let Some(v) = f.session_ttl_h {
                c.session_ttl_h = v;
            }
            if let Some(v) = f.secure_cookies {
                c.secure_cookies = v;
            }
        }
        if let Some(b) = env("DRAGFLEET_BIND") {
            c.bind = parse_bind("DRAGFLEET_BIND", &b)?;
        }
        if let Some(u) = env("DRAGFLEET_DATABASE_URL") {
            c.database_url = u;
        }
        if let Some(m) = env("DRAGFLEET_MAX_BODY_BYTES") {
            c.max_body_bytes = m
                .parse()
                .map_err(|_| format!("DRAGFLEET_MAX_BODY_BYTES: not a byte count: {m:?}"))?;
        }
        if let Some(v) = env("DRAGFLEET_SCHEDULER") {
            c.scheduler = match v.as_str() {
                "1" | "true" | "on" => true,
                "0" | "false" | "off" => false,
                _ => return Err(format!("DRAGFLEET_SCHEDULER: on or off, got {v:?}")),
            };
        }
        if let Some(v) = env("DRAGFLEET_SCHEDULER_TICK_MS") {
            c.scheduler_tick_ms = v
                .parse()
                .map_err(|_| format!("DRAGFLEET_SCHEDULER_TICK_MS: not a number of milliseconds: {v:?}"))?;
        }
        if let Some(v) = env("DRAGFLEET_JOB_LEASE_S") {
            c.job_lease_s = v
                .parse()
                .map_err(|_| format!("DRAGFLEET_JOB_LEASE_S: not a number of seconds: {v:?}"))?;
        }
        if let Some(v) = env("DRAGFLEET_CLOCK_START") {
            c.clock_start = Some(Epoch::parse(&v).map_err(|e| format!("DRAGFLEET_CLOCK_START: {e}"))?);
        }
        if let Some(v) = env("DRAGFLEET_MAX_TRACKING_AGE_H") {
            c.max_tracking_age_h = v
                .parse()
                .map_err(|_| format!("DRAGFLEET_MAX_TRACKING_AGE_H: not a number of hours: {v:?}"))?;
        }
        if let Some(v) = env("DRAGFLEET_REQUEST_TIMEOUT_S") {
            c.request_timeout_s = v
                .parse()
                .map_err(|_| format!("DRAGFLEET_REQUEST_TIMEOUT_S: not a number of seconds: {v:?}"))?;
        }
        if let Some(v) = env("DRAGFLEET_HEADER_READ_TIMEOUT_S") {
            c.header_read_timeout_s = v
                .parse()
                .map_err(|_| format!("DRAGFLEET_HEADER_READ_TIMEOUT_S: not a number of seconds: {v:?}"))?;
        }
        if let Some(v) = env("DRAGFLEET_RATE_LIMIT_PER_S") {
            c.rate_limit_per_s = v.parse().map_err(|_| {
                format!("DRAGFLEET_RATE_LIMIT_PER_S: not a number of requests per second: {v:?}")
            })?;
        }
        if let Some(v) = env("DRAGFLEET_RATE_LIMIT_BURST") {
            c.rate_limit_burst = v
                .parse()
                .map_err(|_| format!("DRAGFLEET_RATE_LIMIT_BURST: not a number of requests: {v:?}"))?;
        }
        if let Some(v) = env("DRAGFLEET_ALLOWED_HOSTS") {
            c.allowed_hosts = hosts("DRAGFLEET_ALLOWED_HOSTS", v.split(','))?;
        }
        if let Some(v) = env("DRAGFLEET_TRUSTED_PROXIES") {
            c.trusted_proxies = proxies("DRAGFLEET_TRUSTED_PROXIES", v.split(','))?;
        }
        if let Some(v) = env("DRAGFLEET_PROXY_USER_HEADER") {
            c.proxy_user_header = Some(v).filter(|v| !v.trim().is_empty());
        }
        if let Some(v) = env("DRAGFLEET_SESSION_TTL_H") {
            c.session_ttl_h = v
                .parse()
                .map_err(|_| format!("DRAGFLEET_SESSION_TTL_H: not a number of hours: {v:?}"))?;
        }
        if let Some(v) = env("DRAGFLEET_SECURE_COOKIES") {
            c.secure_cookies = match v.as_str() {
                "1" | "true" | "on" => true,
                "0" | "false" | "off" => false,
                _ => return Err(format!("DRAGFLEET_SECURE_COOKIES: on or off, got {v:?}")),
            };
        }
        if let Some(h) = &c.proxy_user_header
            && axum::http::HeaderName::from_bytes(h.trim().as_bytes()).is_err()
        {
            return Err(format!("proxy_user_header: {h:?} is not a header name"));
        }
        if c.proxy_user_header.is_some() && c.trusted_proxies.is_empty() {
            return Err(
                "proxy_user_header needs trusted_proxies: the addresses of the proxies that set it".into(),
            );
        }
        if !(c.session_ttl_h.is_finite() && c.session_ttl_h > 0.0 && c.session_ttl_h <= 24.0 * 30.0) {
            return Err("session_ttl_h must be a positive number of hours, at most 720".into());
        }
        if c.request_timeout_s == 0 || c.header_read_timeout_s == 0 {
            return Err("request_timeout_s and header_read_timeout_s must be positive".into());
        }
        if !(c.rate_limit_per_s.is_finite() && c.rate_limit_per_s >= 0.0) {
            return Err("rate_limit_per_s must be a number of requests per second, 0 for no limit".into());
        }
        if c.rate_limit_per_s > 0.0 && c.rate_limit_burst == 0 {
            return Err("rate_limit_burst must be positive when rate_limit_per_s is".into());
        }
        if !(c.max_tracking_age_h.is_finite() && c.max_tracking_age_h > 0.0) {
            return Err("max_tracking_age_h must be a positive number of hours".into());
        }
        if c.scheduler_tick_ms == 0 || c.job_lease_s == 0 {
            return Err("scheduler_tick_ms and job_lease_s must be positive".into());
        }
        if let Some(b) = bind {
            c.bind = parse_bind("--bind", b)?;
        }
        if let Some(u) = database_url {
            c.database_url = u.to_owned();
        }
        if c.max_body_bytes == 0 {
            return Err("max_body_bytes must be positive".into());
        }
        Ok(c)
    }
}

/// Host names, lowercase, without ports.
fn hosts<'a>(field: &str, items: impl Iterator<Item = &'a str>) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    for h in items.map(str::trim).filter(|h| !h.is_empty()) {
        if h.contains(['/', ' '])
            || (h.contains(':') && !h.contains("::") && h.parse::<std::net::IpAddr>().is_err())
        {
            return Err(format!("{field}: {h:?} is not a host name (no scheme or port)"));
        }
        out.push(h.trim_matches(['[', ']']).to_ascii_lowercase());
    }
    Ok(out)
}

/// Proxy addresses.
fn proxies<'a>(field: &str, items: impl Iterator<Item = &'a str>) -> Result<Vec<std::net::IpAddr>, String> {
    items
        .map(str::trim)
        .filter(|h| !h.is_empty())
        .map(|h| {
            h.parse()
                .map_err(|_| format!("{field}: {h:?} is not an IP address"))
        })
        .collect()
}

fn parse_bind(field: &str, v: &str) -> Result<SocketAddr, String> {
    v.parse()
        .map_err(|_| format!("{field}: not an address like 127.0.0.1:8080: {v:?}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layers_apply_in_order() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("c.toml");
        std::fs::write(
            &f,
            "bind = \"127.0.0.1:9000\"\ndatabase_url = \"sqlite://file.db\"\n",
        )
        .unwrap();
        let env = |k: &str| (k == "DRAGFLEET_DATABASE_URL").then(|| "postgres://x/y".to_owned());
        let c = Config::load(Some(&f), &env, None, None).unwrap();
        assert_eq!(c.bind.port(), 9000);
        assert_eq!(c.database_url, "postgres://x/y");
        let c = Config::load(Some(&f), &env, Some("127.0.0.1:0"), Some("sqlite::memory:")).unwrap();
        assert_eq!(c.bind.port(), 0);
        assert_eq!(c.database_url, "sqlite::memory:");
        let none = |_: &str| None;
        assert_eq!(Config::load(None, &none, None, None).unwrap(), Config::default());
        assert!(
            Config::load(None, &none, Some("nope"), None)
                .unwrap_err()
                .contains("--bind")
        );
    }

    #[test]
    fn limits_come_from_the_file_and_the_environment() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("c.toml");
        std::fs::write(
            &f,
            "request_timeout_s = 30\nheader_read_timeout_s = 5\nrate_limit_per_s = 5.0\nrate_limit_burst = 9\n",
        )
        .unwrap();
        let none = |_: &str| None;
        let c = Config::load(Some(&f), &none, None, None).unwrap();
        assert_eq!(
            (
                c.request_timeout_s,
                c.header_read_timeout_s,
                c.rate_limit_per_s,
                c.rate_limit_burst
            ),
            (30, 5, 5.0, 9)
        );
        let env = |k: &str| match k {
            "DRAGFLEET_RATE_LIMIT_PER_S" => Some("0".to_owned()),
            "DRAGFLEET_HEADER_READ_TIMEOUT_S" => Some("2".to_owned()),
            _ => None,
        };
        let c = Config::load(Some(&f), &env, None, None).unwrap();
        assert_eq!((c.rate_limit_per_s, c.header_read_timeout_s), (0.0, 2));
        let bad = |k: &str| (k == "DRAGFLEET_REQUEST_TIMEOUT_S").then(|| "0".to_owned());
        assert!(
            Config::load(None, &bad, None, None)
                .unwrap_err()
                .contains("request_timeout_s")
        );
    }
}
