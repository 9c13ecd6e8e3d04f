//! The operator dashboard: static assets from `web/`, embedded into the binary (no CDN, nothing
//! fetched at run time) and served at `/` (the page) and `/ui/...` (its modules, styles and the
//! vendored chart library).
//!
//! Every response carries a strong `ETag` (SHA-256 of the bytes) and answers `If-None-Match` with
//! 304. The page and the dashboard's own modules are `no-cache` (revalidated on every load, so a new
//! binary is picked up at once); the vendored library lives under a versioned path and is
//! `immutable`. A Content-Security-Policy keeps the page to its own origin.

use std::sync::OnceLock;

use axum::Router;
use axum::extract::Path;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use sha2::{Digest, Sha256};

use super::ApiError;
use crate::ops::{Context, OpsError};

/// One embedded file of `web/`.
#[derive(Debug)]
struct Asset {
    /// Path below `web/`, as served below `/ui/`.
    path: &'static str,
    content_type: &'static str,
    bytes: &'static [u8],
}

macro_rules! asset {
    ($path:literal, $content_type:expr) => {
        Asset {
            path: $path,
            content_type: $content_type,
            bytes: include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/../web/", $path)),
        }
    };
}

const HTML: &str = "text/html; charset=utf-8";
const JS: &str = "text/javascript; charset=utf-8";
const CSS: &str = "text/css; charset=utf-8";
const SVG: &str = "image/svg+xml";
const TEXT: &str = "text/plain; charset=utf-8";

/// Versioned (hashed-name-like) paths: their bytes never change under the same name.
const IMMUTABLE_PREFIX: &str = "vendor/";

/// Everything the dashboard serves; a test holds this list against the files in `web/`.
const ASSETS: &[Asset] = &[
    asset!("index.html", HTML),
    asset!("app.css", CSS),
    asset!("favicon.svg", SVG),
    asset!("js/main.js", JS),
    asset!("js/routes.js", JS),
    asset!("js/api.js", JS),
    asset!("js/dom.js", JS),
    asset!("js/format.js", JS),
    asset!("js/thresholds.js", JS),
    asset!("js/charts.js", JS),
    asset!("js/physics.js", JS),
    asset!("js/formations.js", JS),
    asset!("js/editors.js", JS),
    asset!("js/session.js", JS),
    asset!("js/alarms.js", JS),
    asset!("js/pages/fleet.js", JS),
    asset!("js/pages/week.js", JS),
    asset!("js/pages/satellite.js", JS),
    asset!("js/pages/formation.js", JS),
    asset!("js/pages/plan.js", JS),
    asset!("js/pages/tracking.js", JS),
    asset!("js/pages/jobs.js", JS),
    asset!("js/pages/feasibility.js", JS),
    asset!("js/pages/accounts.js", JS),
    asset!("js/pages/password.js", JS),
    asset!("vendor/uplot-1.6.32/uPlot.iife.min.js", JS),
    asset!("vendor/uplot-1.6.32/uPlot.min.css", CSS),
    asset!("vendor/uplot-1.6.32/LICENSE", TEXT),
    asset!("vendor/uplot-1.6.32/README.md", TEXT),
];

/// The page's Content-Security-Policy: scripts, styles, data only from this origin.
const CSP: &str = "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; \
                   connect-src 'self'; object-src 'none'; base-uri 'none'; form-action 'self'; \
                   frame-ancestors 'none'";

/// Strong ETags, one per asset (computed once).
fn etags() -> &'static [String] {
    static ETAGS: OnceLock<Vec<String>> = OnceLock::new();
    ETAGS.get_or_init(|| {
        ASSETS
            .iter()
            .map(|a| {
                let digest = Sha256::digest(a.bytes);
                let hex: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
                format!("\"{hex}\"")
            })
            .collect()
    })
}

/// Whether `If-None-Match` names this ETag (or `*`).
fn not_modified(headers: &HeaderMap, etag: &str) -> bool {
    headers
        .get_all(header::IF_NONE_MATCH)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .map(|t| t.trim().trim_start_matches("W/"))
        .any(|t| t == etag || t == "*")
}

/// The response for an embedded file, or a problem+json 404.
fn serve(path: &str, headers: &HeaderMap) -> Response {
    let Some((index, asset)) = ASSETS.iter().enumerate().find(|(_, a)| a.path == path) else {
        return ApiError::Ops(OpsError::NotFound(format!("the dashboard has no file {path:?}")))
            .into_response();
    };
    let etag = &etags()[index];
    let cache = if asset.path.starts_with(IMMUTABLE_PREFIX) {
        "public, max-age=31536000, immutable"
    } else {
        "no-cache"
    };
    let mut resp = if not_modified(headers, etag) {
        StatusCode::NOT_MODIFIED.into_response()
    } else {
        let mut r = asset.bytes.into_response();
        r.headers_mut()
            .insert(header::CONTENT_TYPE, HeaderValue::from_static(asset.content_type));
        r
    };
    let h = resp.headers_mut();
    if let Ok(v) = HeaderValue::from_str(etag) {
        h.insert(header::ETAG, v);
    }
    h.insert(header::CACHE_CONTROL, HeaderValue::from_static(cache));
    h.insert(
        header::X_CONTENT_TYPE_OPTIONS,
        HeaderValue::from_static("nosniff"),
    );
    h.insert(header::REFERRER_POLICY, HeaderValue::from_static("no-referrer"));
    if asset.content_type == HTML {
        h.insert(header::CONTENT_SECURITY_POLICY, HeaderValue::from_static(CSP));
    }
    resp
}

async fn index(headers: HeaderMap) -> Response {
    serve("index.html", &headers)
}

async fn file(Path(path): Path<String>, headers: HeaderMap) -> Response {
    serve(&path, &headers)
}

/// Routes of the dashboard (outside `/api`).
pub fn routes() -> Router<Context> {
    Router::new()
        .route("/", get(index))
        .route("/ui/{*path}", get(file))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn files_under(dir: &std::path::Path, base: &std::path::Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                files_under(&p, base, out);
            } else {
                out.push(p.strip_prefix(base).unwrap().to_string_lossy().replace('\\', "/"));
            }
        }
    }

    #[test]
    fn every_file_of_web_is_embedded_and_nothing_else() {
        let base = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../web"));
        let mut on_disk = Vec::new();
        files_under(base, base, &mut on_disk);
        // Documentation about the dashboard is not served.
        on_disk.retain(|p| !p.starts_with("docs/") && p != "README-section.md");
        on_disk.sort();
        let mut embedded: Vec<String> = ASSETS.iter().map(|a| a.path.to_owned()).collect();
        embedded.sort();
        assert_eq!(
            on_disk, embedded,
            "web/ and ASSETS in server/src/web.rs must list the same files"
        );
    }

    #[test]
    fn assets_have_content_types_etags_and_revalidate_with_304() {
        let empty = HeaderMap::new();
        let r = serve("js/main.js", &empty);
        assert_eq!(r.status(), StatusCode::OK);
        assert_eq!(r.headers()[header::CONTENT_TYPE], JS);
        assert_eq!(r.headers()[header::CACHE_CONTROL], "no-cache");
        let etag = r.headers()[header::ETAG].clone();
        let mut again = HeaderMap::new();
        again.insert(header::IF_NONE_MATCH, etag.clone());
        let r = serve("js/main.js", &again);
        assert_eq!(r.status(), StatusCode::NOT_MODIFIED);
        assert_eq!(r.headers()[header::ETAG], etag);
        let r = serve("vendor/uplot-1.6.32/uPlot.iife.min.js", &empty);
        assert_eq!(
            r.headers()[header::CACHE_CONTROL],
            "public, max-age=31536000, immutable"
        );
        let r = serve("index.html", &empty);
        assert_eq!(r.headers()[header::CONTENT_TYPE], HTML);
        assert!(r.headers().contains_key(header::CONTENT_SECURITY_POLICY));
        let r = serve("nothing.js", &empty);
        assert_eq!(r.status(), StatusCode::NOT_FOUND);
        assert_eq!(r.headers()[header::CONTENT_TYPE], "application/problem+json");
        assert_ne!(etags()[0], etags()[1], "one ETag per content");
    }
}
