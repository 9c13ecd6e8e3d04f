//! Which test services are configured, as cfgs for the test targets: a test that needs
//! PostgreSQL or the browser is `#[ignore]`d unless its service is configured, so a test count
//! says what ran (CI configures both).
//!
//! - `dragfleet_postgres`: `DRAGFLEET_TEST_POSTGRES_URL` is set (each test creates and drops a
//!   database there).
//! - `dragfleet_browser`: `DRAGFLEET_TEST_BROWSER=1` (Debian's chromium and `npm ci` in
//!   `tests/browser` are then required).

fn main() {
    println!("cargo::rustc-check-cfg=cfg(dragfleet_postgres)");
    println!("cargo::rustc-check-cfg=cfg(dragfleet_browser)");
    println!("cargo::rerun-if-env-changed=DRAGFLEET_TEST_POSTGRES_URL");
    println!("cargo::rerun-if-env-changed=DRAGFLEET_TEST_BROWSER");
    println!("cargo::rerun-if-changed=build.rs");
    // `sqlx::migrate!` embeds the migrations: a new one must rebuild the crate.
    println!("cargo::rerun-if-changed=../migrations");
    if std::env::var("DRAGFLEET_TEST_POSTGRES_URL").is_ok_and(|v| !v.trim().is_empty()) {
        println!("cargo::rustc-cfg=dragfleet_postgres");
    }
    if std::env::var("DRAGFLEET_TEST_BROWSER").is_ok_and(|v| v.trim() == "1") {
        println!("cargo::rustc-cfg=dragfleet_browser");
    }
}
