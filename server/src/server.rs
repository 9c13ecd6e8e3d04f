//! The service assembled: open and migrate the store, serve the HTTP API and the dashboard, run
//! the scheduler, stop gracefully on SIGTERM or Ctrl-C. The one place that wires `api`,
//! `scheduler` and `ops` together (`cli` calls it for `serve`).

use std::future::Future;
use std::sync::Arc;
use std::time::Duration;

use axum::Router;
use axum::extract::ConnectInfo;
use hyper_util::rt::{TokioIo, TokioTimer};
use thiserror::Error;
use tokio::net::TcpListener;
use tower::ServiceExt;

use crate::api::{AuthSettings, HttpLimits, app_with};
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

/// Log to stderr at `RUST_LOG`'s levels, or `default` without it (once per process).
pub fn init_logging(default: &str) {
    let _ = tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(default)),
        )
        .try_init();
}

/// Serve until a shutdown signal.
pub async fn run(config: Config) -> Result<(), ServeError> {
    init_logging("info,sqlx=warn");
    let store = open_store(&config.database_url).await?;
    let listener = TcpListener::bind(config.bind)
        .await
        .map_err(|e| ServeError::Io(format!("cannot listen on {}: {e}", config.bind)))?;
    let addr = listener.local_addr().map_err(|e| ServeError::Io(e.to_string()))?;
    // The first line a supervisor (or a test) reads: where to connect.
    say(&format!(
        "dragfleet listening on http://{addr} ({} database)",
        store.backend()
    ));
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
    match crate::ops::accounts::needs_first_admin(&ctx).await {
        Ok(true) => {
            // Nothing is open by default: until an admin exists, only the probes answer.
            say(&format!(
                "no admin account yet (nothing is open by default: every API request needs an account). Create the first admin with\n  dragfleet account create --name NAME --role admin --password-stdin{}",
                config_hint(&config)
            ));
            tracing::warn!("no admin account: create one with `dragfleet account create --role admin`");
        }
        Ok(false) => {}
        Err(e) => tracing::error!(error = %e.operator_message(), "cannot count admin accounts"),
    }
    let auth = auth_settings(&config);
    if config.bind.ip().is_unspecified() && config.allowed_hosts.is_empty() {
        tracing::warn!(
            "listening on all interfaces, but answering only requests for localhost and loopback addresses: set allowed_hosts (DRAGFLEET_ALLOWED_HOSTS) to the names clients use"
        );
    }
    let router = app_with(ctx, http_limits(&config), auth);
    serve(
        listener,
        router,
        Duration::from_secs(config.header_read_timeout_s),
        shutdown(),
    )
    .await;
    let _ = stop_tx.send(true);
    if let Some(task) = scheduler {
        // A job in flight finishes (or its lease expires and another worker runs it).
        let _ = tokio::time::timeout(Duration::from_secs(30), task).await;
    }
    tracing::info!("stopped");
    Ok(())
}

/// The HTTP limits the configuration sets.
#[must_use]
pub fn http_limits(config: &Config) -> HttpLimits {
    HttpLimits {
        max_body_bytes: config.max_body_bytes,
        request_timeout: Duration::from_secs(config.request_timeout_s),
        rate_limit_per_s: config.rate_limit_per_s,
        rate_limit_burst: config.rate_limit_burst,
    }
}

/// A line for whoever reads the service's standard output (a supervisor, a test), which may have
/// stopped reading: a closed pipe must not stop the service.
fn say(line: &str) {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "{line}");
    let _ = out.flush();
}

/// How the account commands reach the same database as this service.
fn config_hint(config: &Config) -> String {
    if config.database_url == Config::default().database_url {
        String::new()
    } else {
        format!(" --database-url {}", redact(&config.database_url))
    }
}

/// Who the service believes, from the configuration.
#[must_use]
pub fn auth_settings(config: &Config) -> AuthSettings {
    let mut allowed_hosts = config.allowed_hosts.clone();
    if allowed_hosts.is_empty() {
        allowed_hosts = AuthSettings::default().allowed_hosts;
        let ip = config.bind.ip();
        if !ip.is_unspecified() && !ip.is_loopback() {
            allowed_hosts.push(ip.to_string());
        }
    }
    AuthSettings {
        allowed_hosts,
        trusted_proxies: config.trusted_proxies.clone(),
        proxy_user_header: config
            .proxy_user_header
            .as_deref()
            .and_then(|h| axum::http::HeaderName::from_bytes(h.trim().as_bytes()).ok()),
        session_ttl_s: config.session_ttl_h * 3600.0,
        secure_cookies: config.secure_cookies,
    }
}

/// Serve `router` on `listener` over HTTP/1.1 until `stop` completes, then let the requests in
/// flight finish (30 s at most). A connection that does not send a request's headers within
/// `header_read_timeout`, or stays idle that long between requests, is closed: a slow client
/// cannot hold one. Each request carries its peer address (`ConnectInfo<SocketAddr>`).
pub async fn serve(
    listener: TcpListener,
    router: Router,
    header_read_timeout: Duration,
    stop: impl Future<Output = ()>,
) {
    let graceful = hyper_util::server::graceful::GracefulShutdown::new();
    let mut builder = hyper::server::conn::http1::Builder::new();
    builder
        .timer(TokioTimer::new())
        .header_read_timeout(header_read_timeout)
        .keep_alive(true);
    tokio::pin!(stop);
    loop {
        let (stream, peer) = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok(v) => v,
                Err(e) => {
                    // Out of file descriptors and the like: wait rather than spin.
                    tracing::warn!(error = %e, "cannot accept a connection");
                    tokio::time::sleep(Duration::from_millis(100)).await;
                    continue;
                }
            },
            () = &mut stop => break,
        };
        let _ = stream.set_nodelay(true);
        let router = router.clone();
        let service = hyper::service::service_fn(move |mut req: hyper::Request<hyper::body::Incoming>| {
            req.extensions_mut().insert(ConnectInfo(peer));
            router.clone().oneshot(req.map(axum::body::Body::new))
        });
        let conn = graceful.watch(builder.serve_connection(TokioIo::new(stream), service));
        tokio::spawn(async move {
            if let Err(e) = conn.await {
                tracing::debug!(%peer, error = %e, "connection closed");
            }
        });
    }
    drop(listener);
    if tokio::time::timeout(Duration::from_secs(30), graceful.shutdown())
        .await
        .is_err()
    {
        tracing::warn!("requests still in flight after 30 s; stopping anyway");
    }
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

/// A database URL with its password replaced by ***, for messages: the password of the
/// authority (which may itself contain `@`, `:` or `/`) and any `password`-like query
/// parameter. Text with credentials that is not a URL is shown only up to
/// its first `:`.
#[must_use]
pub fn redact(url: &str) -> String {
    // SQLite paths and `sqlite::memory:` hold no credentials.
    if !url.contains('@') && !url.contains('?') && !url.contains("://") {
        return url.to_owned();
    }
    // Not a URL: show at most what comes before the first `:`.
    let Some(scheme_end) = url.find("://") else {
        return match url.split_once(':') {
            Some((scheme, _)) if !scheme.contains('@') => format!("{scheme}:***"),
            _ => "***".to_owned(),
        };
    };
    let rest = &url[scheme_end + 3..];
    let (authority_and_path, query) = match rest.split_once('?') {
        Some((a, q)) => (a, Some(q)),
        None => (rest, None),
    };
    let (userinfo, host_and_path) = match authority_and_path.rfind('@') {
        Some(at) => (Some(&authority_and_path[..at]), &authority_and_path[at + 1..]),
        None => (None, authority_and_path),
    };
    let mut shown = url[..scheme_end + 3].to_owned();
    if let Some(userinfo) = userinfo {
        match userinfo.split_once(':') {
            Some((user, _)) => {
                shown.push_str(user);
                shown.push_str(":***@");
            }
            None => {
                shown.push_str(userinfo);
                shown.push('@');
            }
        }
    }
    shown.push_str(host_and_path);
    if let Some(query) = query {
        let pairs: Vec<String> = url::form_urlencoded::parse(query.as_bytes())
            .map(|(k, v)| {
                let secret = [
                    "password",
                    "passwd",
                    "pwd",
                    "pass",
                    "secret",
                    "token",
                    "sslpassword",
                    "key",
                ]
                .iter()
                .any(|s| k.to_ascii_lowercase().contains(s));
                if secret {
                    format!("{k}=***")
                } else {
                    format!("{k}={v}")
                }
            })
            .collect();
        shown.push('?');
        shown.push_str(&pairs.join("&"));
    }
    shown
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
        assert_eq!(redact("sqlite::memory:"), "sqlite::memory:");
    }

    #[test]
    fn a_password_containing_at_signs_and_slashes_is_hidden_whole() {
        let shown = redact("postgres://dragfleet:p@ssw0rd@LEAK/x@db:5432/fleet");
        assert!(!shown.contains("ssw0rd") && !shown.contains("LEAK"), "{shown}");
        assert_eq!(shown, "postgres://dragfleet:***@db:5432/fleet");
        let escaped = redact("postgres://dragfleet:p%40ss%3Aw@db/fleet");
        assert_eq!(escaped, "postgres://dragfleet:***@db/fleet");
    }

    #[test]
    fn a_password_in_the_query_string_is_hidden() {
        let shown = redact("postgres://db:5432/fleet?user=dragfleet&password=hunter2&sslmode=require");
        assert!(!shown.contains("hunter2"), "{shown}");
        assert_eq!(
            shown,
            "postgres://db:5432/fleet?user=dragfleet&password=***&sslmode=require"
        );
        let both = redact("postgresql://u:a@b@db/fleet?PassWord=x%40y&sslpassword=z");
        assert!(
            !both.contains("a@b") && !both.contains("x@y") && !both.contains('z'),
            "{both}"
        );
    }

    #[test]
    fn text_that_is_not_a_url_shows_no_credentials() {
        assert_eq!(redact("postgres:user:secret@db"), "postgres:***");
        assert_eq!(redact("user:secret@db"), "user:***");
        assert_eq!(redact("pw@db"), "***");
        assert_eq!(redact("/var/lib/dragfleet.db"), "/var/lib/dragfleet.db");
    }
}
