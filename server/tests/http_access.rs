#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Every route held to the access the route table declares (and openapi.yaml repeats, see
//! openapi.rs): 401 without a credential, 403 for the role just below the one it needs, neither
//! for that role; on both backends.

mod common;

use std::sync::Arc;

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use http_body_util::BodyExt;
use serde_json::Value;

use common::Client;
use common::world::world;
use dragfleet::api::{Access, routes};
use dragfleet::model::account::Role;
use dragfleet::storage::Storage;

/// The role just below `r`, if there is one.
fn below(r: Role) -> Option<Role> {
    match r {
        Role::Viewer => None,
        Role::Operator => Some(Role::Viewer),
        Role::Approver => Some(Role::Operator),
        Role::Admin => Some(Role::Approver),
    }
}

/// Send `method path` as `c` with a JSON body of `{}`; (status, problem type).
async fn call(c: &Client, method: &str, path: &str) -> (StatusCode, String) {
    let req = Request::builder()
        .method(method)
        .uri(path)
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from("{}"))
        .unwrap();
    let resp = c.raw(req).await;
    let status = resp.status();
    if status == StatusCode::UNAUTHORIZED {
        assert!(
            resp.headers().contains_key(header::WWW_AUTHENTICATE),
            "{method} {path}: 401 says how to authenticate"
        );
    }
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    let kind = serde_json::from_slice::<Value>(&bytes)
        .ok()
        .and_then(|v| v["type"].as_str().map(str::to_owned))
        .unwrap_or_default();
    (status, kind)
}

async fn every_route_answers_401_without_credentials_and_403_below_its_role(store: Arc<dyn Storage>) {
    let w = world(store, serde_json::json!({"name": "access"})).await;
    let c = Client::new(&w.ctx);
    let mut checked = 0;
    for (template, methods, _) in routes() {
        // An id nothing has: the call with the right role reaches its handler (404, 400…) and
        // changes nothing (revoking token 1 would end the tokens of this very test).
        let path = template.replace("{id}", "999999");
        for (method, access) in methods {
            let Access::Role(needed) = access else {
                // Public: answered without credentials (whatever the answer, not 401/403).
                let (s, _) = call(&c.anonymous(), method, &path).await;
                assert!(
                    s != StatusCode::UNAUTHORIZED && s != StatusCode::FORBIDDEN,
                    "{method} {path} is public but answered {s}"
                );
                continue;
            };
            let (s, kind) = call(&c.anonymous(), method, &path).await;
            assert_eq!(
                (s, kind.as_str()),
                (StatusCode::UNAUTHORIZED, "urn:dragfleet:problem:unauthenticated"),
                "{method} {path} without credentials"
            );
            if let Some(lower) = below(*needed) {
                let who = format!("as-{}", lower.as_str());
                let (s, kind) = call(&c.as_role(&who, lower), method, &path).await;
                assert_eq!(
                    (s, kind.as_str()),
                    (StatusCode::FORBIDDEN, "urn:dragfleet:problem:forbidden"),
                    "{method} {path} as a {lower} (needs {needed})"
                );
            }
            let who = format!("as-{}", needed.as_str());
            let (s, _) = call(&c.as_role(&who, *needed), method, &path).await;
            assert!(
                s != StatusCode::UNAUTHORIZED && s != StatusCode::FORBIDDEN,
                "{method} {path} as a {needed} answered {s}"
            );
            checked += 1;
        }
    }
    // Every route but the probes and signing in needs an account.
    assert!(checked >= 40, "{checked} route methods checked");
}

async fn a_form_post_from_another_site_stores_nothing(store: Arc<dyn Storage>) {
    // A page elsewhere can send a "simple" form POST; without a credential it is refused before
    // any parsing, and the browser never attaches the SameSite=Strict cookie cross-site.
    let w = world(store, serde_json::json!({"name": "csrf"})).await;
    let c = Client::new(&w.ctx).anonymous();
    let req = Request::post("/api/v1/tracking?format=tle")
        .header(header::CONTENT_TYPE, "application/x-www-form-urlencoded")
        .header(header::ORIGIN, "https://evil.example")
        .body(Body::from("1 25544U ..."))
        .unwrap();
    let before = w.ctx.store.list_audit(None, None, 1000).await.unwrap().len();
    assert_eq!(c.raw(req).await.status(), StatusCode::UNAUTHORIZED);
    assert_eq!(
        w.ctx.store.list_audit(None, None, 1000).await.unwrap().len(),
        before
    );
}

on_both_backends!(
    every_route_answers_401_without_credentials_and_403_below_its_role,
    a_form_post_from_another_site_stores_nothing,
);
