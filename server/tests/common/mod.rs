//! Test fixtures: a store on each backend, a macro running one test on both, a seeded world
//! (two CubeSats tracked at 440 km / 51.5° and a formation) on a manual clock, the `oneshot`
//! client, and `dragfleet serve` as a real process.
//!
//! PostgreSQL tests are `#[ignore]`d unless `DRAGFLEET_TEST_POSTGRES_URL` is set at build time
//! (see server/build.rs); each creates and drops its own database there.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

pub mod client;
pub mod process;
pub mod prom;
pub mod twin;
pub mod world;

use std::sync::Arc;

use dragfleet::storage::{PostgresStore, SqliteStore, Storage};

#[allow(unused_imports)]
pub use client::{BODY_LIMIT, Client};

/// `Bearer <secret>` of a token for the account `name` with `role` (made if missing), its
/// secret known in advance (`dft_test_<name>`) so synchronous request builders can carry it.
pub async fn known_token(
    ctx: &dragfleet::ops::Context,
    name: &str,
    role: dragfleet::model::account::Role,
) -> String {
    use dragfleet::model::account::{NewAccount, NewToken};
    use dragfleet::model::actor::OperatorName;
    let key = name.to_ascii_lowercase();
    let now = ctx.now();
    let account = match ctx.store.account_secret(&key).await.unwrap() {
        Some(s) => s.account,
        None => {
            let new = NewAccount {
                name: OperatorName::parse("name", name).unwrap(),
                role,
                password_hash: None,
            };
            ctx.store.create_account(&new, now, "cli").await.unwrap()
        }
    };
    let secret = format!("dft_test_{key}");
    let token = NewToken {
        account_id: account.id,
        name: "test".into(),
        secret_sha256: dragfleet::ops::accounts::secret_digest(&secret),
        prefix: secret.chars().take(12).collect(),
        expires_at: None,
    };
    // A second call for the same name finds the token already there.
    let _ = ctx.store.create_token(&token, now, "cli").await;
    format!("Bearer {secret}")
}

/// A store and what keeps it alive (its directory, or its PostgreSQL database).
pub struct TestStore {
    /// The store.
    pub store: Arc<dyn Storage>,
    _dir: Option<tempfile::TempDir>,
    _pg: Option<PgGuard>,
}

/// A migrated SQLite store in a temporary directory.
pub async fn sqlite() -> TestStore {
    let dir = tempfile::tempdir().unwrap();
    let url = format!("sqlite://{}", dir.path().join("t.db").display());
    let s = SqliteStore::connect(&url).await.unwrap();
    s.migrate().await.unwrap();
    TestStore {
        store: Arc::new(s),
        _dir: Some(dir),
        _pg: None,
    }
}

/// A migrated PostgreSQL store in a fresh database of `DRAGFLEET_TEST_POSTGRES_URL`.
pub async fn postgres() -> TestStore {
    let (url, guard) = postgres_database().await;
    let s = PostgresStore::connect(&url).await.unwrap();
    s.migrate().await.unwrap();
    TestStore {
        store: Arc::new(s),
        _dir: None,
        _pg: Some(guard),
    }
}

/// Drops the per-test database when the test ends.
pub struct PgGuard {
    admin_url: String,
    name: String,
}

impl Drop for PgGuard {
    fn drop(&mut self) {
        let (url, name) = (self.admin_url.clone(), self.name.clone());
        let _ = std::thread::spawn(move || {
            let rt = tokio::runtime::Builder::new_current_thread()
                .enable_all()
                .build()
                .unwrap();
            rt.block_on(async {
                if let Ok(pool) = sqlx::PgPool::connect(&url).await {
                    let _ = sqlx::query(&format!("DROP DATABASE IF EXISTS {name} WITH (FORCE)"))
                        .execute(&pool)
                        .await;
                }
            });
        })
        .join();
    }
}

/// A fresh, empty PostgreSQL database: its URL, dropped with the guard. The test was asked for
/// (it is ignored unless configured), so an unset or unreachable server fails it.
pub async fn postgres_database() -> (String, PgGuard) {
    let admin_url = std::env::var("DRAGFLEET_TEST_POSTGRES_URL").expect(
        "this test needs PostgreSQL: set DRAGFLEET_TEST_POSTGRES_URL (e.g. postgres://postgres@127.0.0.1:5432/test)",
    );
    static NEXT: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);
    let name = format!(
        "dragfleet_test_{}_{}_{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap()
            .as_nanos()
            % 1_000_000_000,
        NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
    );
    let admin = sqlx::PgPool::connect(&admin_url)
        .await
        .expect("connect to DRAGFLEET_TEST_POSTGRES_URL");
    sqlx::query(&format!("CREATE DATABASE {name}"))
        .execute(&admin)
        .await
        .unwrap();
    admin.close().await;
    let base = admin_url.rsplit_once('/').map_or(admin_url.as_str(), |(b, _)| b);
    let url = format!("{base}/{name}");
    (url, PgGuard { admin_url, name })
}

/// Run `async fn NAME(store: Arc<dyn Storage>)` as two tests, `NAME::on_sqlite` and
/// `NAME::on_postgres` (ignored unless PostgreSQL is configured).
#[macro_export]
macro_rules! on_both_backends {
    ($($name:ident),+ $(,)?) => {
        $(
            mod $name {
                #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
                async fn on_sqlite() {
                    let s = $crate::common::sqlite().await;
                    super::$name(s.store.clone()).await;
                }

                #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
                #[cfg_attr(
                    not(dragfleet_postgres),
                    ignore = "needs PostgreSQL: set DRAGFLEET_TEST_POSTGRES_URL when building the tests"
                )]
                async fn on_postgres() {
                    let s = $crate::common::postgres().await;
                    super::$name(s.store.clone()).await;
                }
            }
        )+
    };
}
