//! `dragfleet demo`'s service side: the real service (routes, storage, scheduler) on a simulated
//! clock that the twin moves, with the accounts the sky and the demo operator call it as, and the
//! one a person signs into the dashboard with.
//!
//! The clock is the service's only clock in demo mode: ages, slots, audit entries and sessions
//! are all on it, which is why sessions last as long as the demo can run.

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use tokio::net::TcpListener;

use crate::api::{AuthSettings, HttpLimits, app_with};
use crate::model::Epoch;
use crate::model::account::Role;
use crate::model::actor::Actor;
use crate::ops::accounts::{self, Password};
use crate::ops::{Context, ManualClock};
use crate::scheduler::{Scheduler, SchedulerSettings};
use crate::storage::Storage;
use crate::twin::{Client, Ground};

/// The account a person signs into the demo's dashboard with.
pub const DEMO_ADMIN: &str = "demo";
/// The sky's account: it registers the mission and posts tracking (operator role).
pub const SKY_ACCOUNT: &str = "demo-sky";
/// The demo operator: the second person who approves and exports what the scheduler drafts.
pub const DEMO_OPERATOR: &str = "demo-operator";

/// A demo service, serving.
#[derive(Debug)]
pub struct DemoService {
    /// Where it listens.
    pub addr: SocketAddr,
    /// The shared simulated clock.
    pub clock: Arc<ManualClock>,
    /// Its operations.
    pub ctx: Context,
    /// The dashboard account's password.
    pub admin_password: String,
    sky_token: String,
    operator_token: String,
    scheduler: Scheduler,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    task: Option<tokio::task::JoinHandle<()>>,
}

/// Why the demo service did not start.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct DemoError(pub String);

fn random_secret(len: usize) -> Result<String, DemoError> {
    // Letters and digits without the ones people misread (0/O, 1/l/I).
    const ALPHABET: &[u8] = b"abcdefghijkmnopqrstuvwxyzABCDEFGHJKLMNPQRSTUVWXYZ23456789";
    let mut bytes = vec![0u8; len];
    getrandom::getrandom(&mut bytes)
        .map_err(|e| DemoError(format!("no randomness for the demo password: {e}")))?;
    Ok(bytes
        .iter()
        .map(|b| ALPHABET[*b as usize % ALPHABET.len()] as char)
        .collect())
}

impl DemoService {
    /// Serve `store` on `bind` with the clock at `start`, after creating the demo accounts.
    pub async fn start(store: Arc<dyn Storage>, start: &Epoch, bind: SocketAddr) -> Result<Self, DemoError> {
        let clock = Arc::new(ManualClock::new(start));
        let ctx = Context::new(store).with_clock(clock.clone()).in_demo_mode();
        let failed =
            |what: &str, e: crate::ops::OpsError| DemoError(format!("{what}: {}", e.operator_message()));
        let admin_password = random_secret(16)?;
        let password =
            Password::new("password", admin_password.clone()).map_err(|e| failed("demo password", e))?;
        accounts::create_account(&ctx, &Actor::Cli, DEMO_ADMIN, Role::Admin, Some(password))
            .await
            .map_err(|e| failed("the demo account", e))?;
        let sky = accounts::create_token(&ctx, &Actor::Cli, SKY_ACCOUNT, Some(Role::Operator), None, None)
            .await
            .map_err(|e| failed("the sky's token", e))?;
        let operator =
            accounts::create_token(&ctx, &Actor::Cli, DEMO_OPERATOR, Some(Role::Approver), None, None)
                .await
                .map_err(|e| failed("the demo operator's token", e))?;
        let listener = TcpListener::bind(bind)
            .await
            .map_err(|e| DemoError(format!("cannot listen on {bind}: {e}")))?;
        let addr = listener.local_addr().map_err(|e| DemoError(e.to_string()))?;
        let limits = HttpLimits {
            // The sky calls many times per simulated hour; a person's browser shares no bucket
            // with it that matters on a demo.
            rate_limit_per_s: 1e6,
            rate_limit_burst: 1_000_000,
            ..HttpLimits::default()
        };
        let auth = AuthSettings {
            // Sessions are on the simulated clock, which runs days per second.
            session_ttl_s: 100.0 * 365.25 * 86_400.0,
            ..AuthSettings::default()
        };
        let router = app_with(ctx.clone(), limits, auth);
        let (stop_tx, stop_rx) = tokio::sync::oneshot::channel::<()>();
        let task = tokio::spawn(async move {
            crate::server::serve(listener, router, Duration::from_secs(30), async {
                let _ = stop_rx.await;
            })
            .await;
        });
        let scheduler = Scheduler::new(ctx.clone(), "demo-scheduler", SchedulerSettings::default());
        Ok(Self {
            addr,
            clock,
            ctx,
            admin_password,
            sky_token: sky.secret,
            operator_token: operator.secret,
            scheduler,
            stop: Some(stop_tx),
            task: Some(task),
        })
    }

    /// A client calling as the sky (operator role).
    #[must_use]
    pub fn sky_client(&self) -> Client {
        Client::new(self.addr, self.sky_token.clone())
    }

    /// A client calling as the demo operator (approver role).
    #[must_use]
    pub fn operator_client(&self) -> Client {
        Client::new(self.addr, self.operator_token.clone())
    }

    /// Stop serving (requests in flight finish).
    pub async fn stop(mut self) {
        if let Some(s) = self.stop.take() {
            let _ = s.send(());
        }
        if let Some(t) = self.task.take() {
            let _ = t.await;
        }
    }
}

#[async_trait::async_trait]
impl Ground for DemoService {
    fn set_clock(&self, now: &Epoch) {
        self.clock.set(now);
    }

    async fn tick(&self) -> Result<(), String> {
        self.scheduler.tick().await.map(|_| ()).map_err(|e| e.to_string())
    }
}
