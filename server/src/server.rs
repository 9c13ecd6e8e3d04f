//! The service assembled: open and migrate the store, serve the HTTP API and the dashboard, run
//! the scheduler, stop gracefully on SIGTERM or Ctrl-C. The one place that wires `api`,
//! `scheduler` and `ops` together (`cli` calls it for `serve`).

use std::sync::Arc;

use thiserror::Error;

use crate::api::app;
use crate::config::Config;
use crate::ops::{Context, Limits, OffsetClock};
use crate::scheduler::{Scheduler, SchedulerSettings};
use crate::storage::{Storage, StoreError};

/// Why the service could not start or stopped with an error.
#[derive(Debug, Error)]
pub enum ServeError {
    /// The database could not be opened or migrated.
    #[error("{0}")]
    Database(String),
    /// The listener failed.
    #[error("{0}")]
    Io(String),
}

/// Open and migrate the store a URL names; messages keep credentials out.
pub async fn open_store(url: &str) -> Result<Arc<dyn Storage>, ServeError> {
    let store = crate::storage::open(url)
        .await
        .map_err(|e| ServeError::Database(open_failure(url, &e)))?;
    store
        .migrate()
        .await
        .map_err(|e| ServeError::Database(format!("cannot migrate the database {}: {e}", redact(url))))?;
    Ok(store)
}

/// Serve until a shutdown signal.
pub async fn run(config: Config) -> Result<(), ServeError> {
    let _ = tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info,sqlx=warn")),
        )
        .try_init();
    let store = open_store(&config.database_url).await?;
    let listener = tokio::net::TcpListener::bind(config.bind)
        .await
        .map_err(|e| ServeError::Io(format!("cannot listen on {}: {e}", config.bind)))?;
    let addr = listener.local_addr().map_err(|e| ServeError::Io(e.to_string()))?;
    // The first line a supervisor (or a test) reads: where to connect.
    println!(
        "dragfleet listening on http://{addr} ({} database)",
        store.backend()
    );
    tracing::info!(%addr, backend = store.backend(), "serving");
    let mut ctx = Context::new(store).with_limits(limits(&config));
    if let Some(start) = config.clock_start {
        tracing::warn!(%start, "service clock offset from the system clock");
        ctx = ctx.with_clock(Arc::new(OffsetClock::starting_at(&start)));
    }
    let (stop_tx, stop_rx) = tokio::sync::watch::channel(false);
    let scheduler = config.scheduler.then(|| {
        let s = Arc::new(Scheduler::new(
            ctx.clone(),
            Scheduler::unique_owner(),
            SchedulerSettings {
                tick_s: config.scheduler_tick_ms as f64 / 1e3,
                lease_s: config.job_lease_s as f64,
                ..SchedulerSettings::default()
            },
        ));
        tracing::info!(owner = s.owner(), "scheduler running");
        tokio::spawn(s.run(stop_rx))
    });
    let router = app(ctx, config.max_body_bytes);
    axum::serve(listener, router)
        .with_graceful_shutdown(shutdown())
        .await
        .map_err(|e| ServeError::Io(e.to_string()))?;
    let _ = stop_tx.send(true);
    if let Some(task) = scheduler {
        // A job in flight finishes (or its lease expires and another worker runs it).
        let _ = tokio::time::timeout(std::time::Duration::from_secs(30), task).await;
    }
    tracing::info!("stopped");
    Ok(())
}

/// Why a database could not be opened, as a sentence an operator can act on: the URL (password
/// redacted), what happened, and what to check.
#[must_use]
pub fn open_failure(url: &str, e: &StoreError) -> String {
    let shown = redact(url);
    match e {
        // Storage gives a server that does not answer (or refuses while it starts up) 5 s.
        StoreError::Backend(sqlx::Error::PoolTimedOut) => format!(
            "cannot reach the database {shown}: it did not answer within 5 s; check that the \
             server is running and that the URL is right (--database-url or DRAGFLEET_DATABASE_URL)"
        ),
        StoreError::Backend(inner) => format!("cannot open the database {shown}: {inner}"),
        other => format!("cannot open the database {shown}: {other}"),
    }
}

/// A database URL with its password replaced by ***, for messages.
#[must_use]
pub fn redact(url: &str) -> String {
    // Keep credentials out of messages: postgres://user:secret@host → postgres://user:***@host.
    match (url.find("://"), url.find('@')) {
        (Some(s), Some(at)) if at > s => {
            let creds = &url[s + 3..at];
            match creds.split_once(':') {
                Some((user, _)) => format!("{}{user}:***{}", &url[..s + 3], &url[at..]),
                None => url.to_owned(),
            }
        }
        _ => url.to_owned(),
    }
}

async fn shutdown() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        if let Ok(mut s) = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            s.recv().await;
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        () = ctrl_c => {},
        () = term => {},
    }
    tracing::info!("shutdown signal received; finishing in-flight requests");
}

/// The operations' limits the configuration sets.
#[must_use]
pub fn limits(config: &Config) -> Limits {
    Limits {
        max_tracking_age_s: config.max_tracking_age_h * 3600.0,
    }
}

#[cfg(test)]
mod tests {
    use super::redact;

    #[test]
    fn passwords_never_reach_messages() {
        assert_eq!(
            redact("postgres://dragfleet:s3cret@db:5432/x"),
            "postgres://dragfleet:***@db:5432/x"
        );
        assert_eq!(redact("postgres://user@db/x"), "postgres://user@db/x");
        assert_eq!(redact("sqlite://dragfleet.db"), "sqlite://dragfleet.db");
    }
}
