//! Layered configuration: built-in defaults, then an optional TOML file, then `DRAGFLEET_*`
//! environment variables, then command-line flags.

use serde::Deserialize;
use std::net::SocketAddr;
use std::path::Path;

/// Service configuration.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Config {
    /// Listen address.
    pub bind: SocketAddr,
    /// Database URL: `postgres://…` selects PostgreSQL, otherwise SQLite.
    pub database_url: String,
    /// Largest accepted request body [bytes].
    pub max_body_bytes: usize,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            bind: SocketAddr::from(([127, 0, 0, 1], 8080)),
            database_url: "sqlite://dragfleet.db".to_owned(),
            max_body_bytes: 8 * 1024 * 1024,
        }
    }
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileConfig {
    bind: Option<String>,
    database_url: Option<String>,
    max_body_bytes: Option<usize>,
}

impl Config {
    /// Defaults ← `file` ← environment (`DRAGFLEET_BIND`, `DRAGFLEET_DATABASE_URL`,
    /// `DRAGFLEET_MAX_BODY_BYTES`) ← the given overrides.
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
}
