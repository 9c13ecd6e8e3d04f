//! `serve`, `migrate` and `replan`: the service's commands, on the layered configuration.
//! `serve` and `migrate` create a SQLite database that does not exist; `replan` never does (a
//! cron job in the wrong directory says so instead of planning on an empty file).

use std::path::PathBuf;
use std::sync::Arc;

use clap::Args;

use super::progress::{self, Progress};
use super::{CliError, Exit};
use crate::config::Config;
use crate::model::Epoch;
use crate::model::actor::Actor;
use crate::model::plan::Plan;
use crate::ops::{Context, OffsetClock, OpsError, plans};
use crate::server::{ServeError, open_failure, open_store, redact};
use crate::storage::Storage;

#[derive(Debug, Args)]
pub struct ServeArgs {
    /// TOML configuration file (bind, database_url, max_body_bytes, scheduler, …).
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Listen address (DRAGFLEET_BIND), default 127.0.0.1:8080.
    #[arg(long, value_name = "ADDR")]
    bind: Option<String>,
    /// Database URL (DRAGFLEET_DATABASE_URL): postgres://… selects PostgreSQL, otherwise SQLite
    /// (created if missing); default sqlite://dragfleet.db.
    #[arg(long, value_name = "URL")]
    database_url: Option<String>,
}

#[derive(Debug, Args)]
pub struct DatabaseArgs {
    /// TOML configuration file (database_url, clock_start, …).
    #[arg(long, value_name = "FILE")]
    pub(super) config: Option<PathBuf>,
    /// Database URL (DRAGFLEET_DATABASE_URL): postgres://… selects PostgreSQL, otherwise SQLite;
    /// default sqlite://dragfleet.db.
    #[arg(long, value_name = "URL")]
    pub(super) database_url: Option<String>,
}

#[derive(Debug, Args)]
pub struct ReplanArgs {
    /// Formation id.
    #[arg(long)]
    formation: i64,
    /// Print the stored plan as JSON (errors as {"status": "replan_failed" | "busy", "error"}).
    #[arg(long)]
    pub json: bool,
    /// Plan even from tracking older than the limit (`max_tracking_age_h`, default 72); the plan
    /// records that it did.
    #[arg(long)]
    accept_stale_tracking: bool,
    #[command(flatten)]
    database: DatabaseArgs,
}

/// The layered configuration (a bad file, variable or flag is a usage error) and a runtime.
/// Only `serve` listens, so only `serve` reads `DRAGFLEET_BIND` (`listens`).
pub(super) fn setup(
    config: Option<&std::path::Path>,
    listens: bool,
    bind: Option<&str>,
    database_url: Option<&str>,
) -> Result<(Config, tokio::runtime::Runtime), CliError> {
    let env = |k: &str| {
        if k == "DRAGFLEET_BIND" && !listens {
            None
        } else {
            std::env::var(k).ok()
        }
    };
    let config = Config::load(config, &env, bind, database_url)
        .map_err(|e| CliError::new("invalid_input", e).exit(Exit::Usage))?;
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .map_err(|e| CliError::new("internal", format!("cannot start the runtime: {e}")))?;
    Ok((config, rt))
}

impl From<ServeError> for CliError {
    fn from(e: ServeError) -> Self {
        match e {
            ServeError::Database(m) => Self::new("database", m).exit(Exit::Database),
            ServeError::Io(m) => Self::new("io_error", m),
        }
    }
}

/// `dragfleet serve`.
pub fn serve(a: &ServeArgs) -> Result<String, CliError> {
    let (config, rt) = setup(
        a.config.as_deref(),
        true,
        a.bind.as_deref(),
        a.database_url.as_deref(),
    )?;
    rt.block_on(crate::server::run(config))?;
    Ok(String::new())
}

/// `dragfleet migrate`.
pub fn migrate(a: &DatabaseArgs) -> Result<String, CliError> {
    let (config, rt) = setup(a.config.as_deref(), false, None, a.database_url.as_deref())?;
    let store = rt.block_on(open_store(&config.database_url))?;
    Ok(format!(
        "migrated {} ({})\n",
        redact(&config.database_url),
        store.backend()
    ))
}

/// The file a SQLite URL names (`sqlite://path`, `sqlite:path` or a plain path, before any
/// `?options`); `None` for PostgreSQL and in-memory databases.
fn sqlite_file(url: &str) -> Option<PathBuf> {
    if url.starts_with("postgres://") || url.starts_with("postgresql://") {
        return None;
    }
    let rest = url
        .strip_prefix("sqlite://")
        .or_else(|| url.strip_prefix("sqlite:"))
        .unwrap_or(url);
    let (path, options) = rest.split_once('?').unwrap_or((rest, ""));
    if path.is_empty() || path == ":memory:" || options.contains("mode=memory") {
        return None;
    }
    Some(PathBuf::from(path))
}

/// Open a database that exists (applying pending migrations, as `serve` does); a SQLite file
/// that does not exist is named with what to do, never created.
async fn open_existing_store(url: &str) -> Result<Arc<dyn Storage>, CliError> {
    let database = |m: String| CliError::new("database", m).exit(Exit::Database);
    if let Some(path) = sqlite_file(url)
        && !path.exists()
    {
        let shown = std::path::absolute(&path).unwrap_or(path);
        return Err(database(format!(
            "there is no database at {}: run `dragfleet migrate` to create it, or give \
             --database-url (or set DRAGFLEET_DATABASE_URL) to use the service's database",
            shown.display()
        )));
    }
    let store = crate::storage::open_existing(url)
        .await
        .map_err(|e| database(open_failure(url, &e)))?;
    store
        .migrate()
        .await
        .map_err(|e| database(format!("cannot migrate the database {}: {e}", redact(url))))?;
    Ok(store)
}

/// An instant to the second, ISO 8601 UTC: `2027-03-17T04:12:00Z`.
fn to_the_second(e: &Epoch) -> String {
    let (y, mo, d, h, mi, s, _) = e.plus_seconds(0.5).utc_fields();
    format!("{y:04}-{mo:02}-{d:02}T{h:02}:{mi:02}:{s:02}Z")
}

/// The one line `replan` prints: plan id, formation, status, maneuver time and completion.
fn summary(plan: &Plan, formation_name: Option<&str>) -> String {
    let r = &plan.result;
    let name = formation_name.map_or_else(String::new, |n| format!(" ({n})"));
    let outcome = match (r.maneuver_orbits, r.predicted_completion) {
        (Some(orbits), completion) => {
            let days = orbits as f64 * r.period_s / 86_400.0;
            let done = completion.map_or_else(String::new, |c| format!(", completes {}", to_the_second(&c)));
            format!("maneuver {orbits} orbits ({days:.1} days){done}")
        }
        (None, _) => "does not settle within the horizon".to_owned(),
    };
    format!(
        "plan {} for formation {}{name}: {}, {outcome}\n",
        plan.id, plan.formation_id, plan.status
    )
}

/// `dragfleet replan --formation ID`: plan from the current state and store it, as `cli`, on
/// the service clock (`clock_start` shifts it as it does the service's). Prints one line, or the
/// plan with `--json`; errors with `--json` carry the kind cron matches on: `busy` (worth a
/// retry, exit 4) or `replan_failed` (anything else).
pub fn replan(a: &ReplanArgs) -> Result<String, CliError> {
    let d = &a.database;
    let (config, rt) = setup(d.config.as_deref(), false, None, d.database_url.as_deref())?;
    let result = rt.block_on(async move {
        let mut ctx = Context::new(open_existing_store(&config.database_url).await?)
            .with_limits(crate::server::limits(&config));
        if let Some(start) = config.clock_start {
            ctx = ctx.with_clock(Arc::new(OffsetClock::starting_at(&start)));
        }
        let _spinner = Progress::spinner(
            progress::wanted(a.json),
            format!("planning formation {}", a.formation),
        );
        let request = plans::MakePlan {
            accept_stale_tracking: a.accept_stale_tracking,
            ..plans::MakePlan::default()
        };
        let plan = plans::plan_formation(&ctx, a.formation, request, &Actor::Cli)
            .await
            .map_err(|e| {
                let exit = if matches!(e, OpsError::Busy(_)) {
                    Exit::Busy
                } else {
                    Exit::Failed
                };
                CliError::new("replan_failed", e.operator_message()).exit(exit)
            })?;
        if a.json {
            let mut out = serde_json::to_string_pretty(&plan)
                .map_err(|e| CliError::new("internal", format!("cannot write the plan as JSON: {e}")))?;
            out.push('\n');
            return Ok(out);
        }
        // The name is for the reader; a formation that cannot be read now only loses it.
        let name = ctx.formation(a.formation).await.ok().map(|f| f.spec.name);
        Ok(summary(&plan, name.as_deref()))
    });
    // Cron matches on the kind: a busy planner is worth a retry, anything else is not.
    result.map_err(|e: CliError| {
        let kind = if e.exit == Exit::Busy {
            "busy"
        } else {
            "replan_failed"
        };
        CliError { kind, ..e }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sqlite_urls_name_their_file_and_others_none() {
        assert_eq!(sqlite_file("sqlite://dragfleet.db"), Some("dragfleet.db".into()));
        assert_eq!(
            sqlite_file("sqlite:///var/lib/d.db?mode=rw"),
            Some("/var/lib/d.db".into())
        );
        assert_eq!(sqlite_file("sqlite:x.db"), Some("x.db".into()));
        assert_eq!(sqlite_file("data/x.db"), Some("data/x.db".into()));
        assert_eq!(sqlite_file("sqlite::memory:"), None);
        assert_eq!(sqlite_file("sqlite://file?mode=memory"), None);
        assert_eq!(sqlite_file("postgres://u@h/db"), None);
        assert_eq!(sqlite_file("postgresql://u@h/db"), None);
    }

    #[test]
    fn instants_are_rounded_to_the_second() {
        let e = Epoch::parse("2027-03-17T04:11:59.6Z").unwrap();
        assert_eq!(to_the_second(&e), "2027-03-17T04:12:00Z");
    }
}
