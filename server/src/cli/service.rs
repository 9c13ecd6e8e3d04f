//! `serve`, `migrate` and `replan`: the service's commands, on the layered configuration.

use std::path::PathBuf;
use std::sync::Arc;

use clap::Args;

use super::CliError;
use crate::config::Config;
use crate::model::actor::Actor;
use crate::ops::{Context, OffsetClock, OpsError, plans};
use crate::server::{ServeError, open_store, redact};

#[derive(Debug, Args)]
pub struct ServiceArgs {
    /// TOML configuration file (bind, database_url, max_body_bytes, scheduler, …).
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Listen address (DRAGFLEET_BIND), default 127.0.0.1:8080.
    #[arg(long, value_name = "ADDR")]
    bind: Option<String>,
    /// Database URL (DRAGFLEET_DATABASE_URL): postgres://… selects PostgreSQL, otherwise SQLite;
    /// default sqlite://dragfleet.db.
    #[arg(long, value_name = "URL")]
    database_url: Option<String>,
}

#[derive(Debug, Args)]
pub struct ReplanArgs {
    /// Formation id.
    #[arg(long)]
    formation: i64,
    #[command(flatten)]
    service: ServiceArgs,
}

impl ServiceArgs {
    /// The layered configuration and a runtime to run it on.
    fn setup(&self) -> Result<(Config, tokio::runtime::Runtime), CliError> {
        let env = |k: &str| std::env::var(k).ok();
        let config = Config::load(
            self.config.as_deref(),
            &env,
            self.bind.as_deref(),
            self.database_url.as_deref(),
        )
        .map_err(|e| CliError::new("invalid_input", e))?;
        let rt = tokio::runtime::Builder::new_multi_thread()
            .enable_all()
            .build()
            .map_err(|e| CliError::new("internal", format!("cannot start the runtime: {e}")))?;
        Ok((config, rt))
    }
}

impl From<ServeError> for CliError {
    fn from(e: ServeError) -> Self {
        match e {
            ServeError::Database(m) => Self::new("database", m),
            ServeError::Io(m) => Self::new("io_error", m),
        }
    }
}

/// `dragfleet serve`.
pub fn serve(a: &ServiceArgs) -> Result<String, CliError> {
    let (config, rt) = a.setup()?;
    rt.block_on(crate::server::run(config))?;
    Ok(String::new())
}

/// `dragfleet migrate`.
pub fn migrate(a: &ServiceArgs) -> Result<String, CliError> {
    let (config, rt) = a.setup()?;
    let store = rt.block_on(open_store(&config.database_url))?;
    Ok(format!(
        "migrated {} ({})\n",
        redact(&config.database_url),
        store.backend()
    ))
}

/// `dragfleet replan --formation ID`: plan from the current state and store it, as `cli`, on
/// the service clock (`clock_start` shifts it as it does the service's).
pub fn replan(a: &ReplanArgs) -> Result<String, CliError> {
    let (config, rt) = a.service.setup()?;
    rt.block_on(async move {
        let mut ctx = Context::new(open_store(&config.database_url).await?).with_limits(config.limits());
        if let Some(start) = config.clock_start {
            ctx = ctx.with_clock(Arc::new(OffsetClock::starting_at(&start)));
        }
        // Cron matches on the kind: a busy planner is worth a retry, anything else is not.
        let plan = plans::plan_formation(&ctx, a.formation, plans::MakePlan::default(), &Actor::Cli)
            .await
            .map_err(|e| {
                let kind = if matches!(e, OpsError::Busy(_)) {
                    "busy"
                } else {
                    "replan_failed"
                };
                CliError::new(kind, e.operator_message())
            })?;
        let mut out =
            serde_json::to_string_pretty(&plan).map_err(|e| CliError::new("internal", e.to_string()))?;
        out.push('\n');
        Ok(out)
    })
}
