#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Accounts, tokens and sessions over HTTP on both backends: signing in (the cookie's
//! attributes, wrong names and passwords told apart by nothing), cookie-signed writes only from
//! the dashboard's origin, signing out, tokens shown once and revoked, disabled accounts, the
//! last admin kept, the audit naming accounts, the Host check, and the trusted proxy.

mod common;

use std::net::SocketAddr;
use std::sync::Arc;

use axum::body::Body;
use axum::extract::ConnectInfo;
use axum::http::{Request, StatusCode, header};
use http_body_util::BodyExt;
use serde_json::{Value, json};

use common::Client;
use common::world::{E0, at, cubesat};
use dragfleet::api::{AuthSettings, HttpLimits, app_with};
use dragfleet::ops::{Context, ManualClock};
use dragfleet::storage::Storage;

const PASSWORD: &str = "correct horse battery staple";

fn ctx(store: Arc<dyn Storage>) -> Context {
    Context::new(store).with_clock(Arc::new(ManualClock::new(&at(E0))))
}

/// (status, headers, JSON or Null) of a request through `c` as it is (no credential added when
/// the request has its own Authorization or `c` is anonymous).
async fn send(c: &Client, req: Request<Body>) -> (StatusCode, header::HeaderMap, Value) {
    let resp = c.raw(req).await;
    let (status, headers) = (resp.status(), resp.headers().clone());
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    (
        status,
        headers,
        serde_json::from_slice(&bytes).unwrap_or(Value::Null),
    )
}

fn sign_in_request(name: &str, password: &str) -> Request<Body> {
    Request::post("/api/v1/session")
        .header(header::CONTENT_TYPE, "application/json")
        .header(header::HOST, "127.0.0.1:8080")
        .header(header::ORIGIN, "http://127.0.0.1:8080")
        .body(Body::from(
            json!({"name": name, "password": password}).to_string(),
        ))
        .unwrap()
}

/// An admin client and a person `name` with `role` who signs in with [`PASSWORD`].
async fn person(store: Arc<dyn Storage>, name: &str, role: &str) -> (Context, Client) {
    let ctx = ctx(store);
    let admin = Client::new(&ctx);
    let (s, v) = admin
        .post_json(
            "/api/v1/accounts",
            &json!({"name": name, "role": role, "password": PASSWORD}),
        )
        .await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    assert_eq!(
        (v["has_password"].as_bool(), v["role"].as_str()),
        (Some(true), Some(role)),
        "{v}"
    );
    (ctx, admin)
}

/// The session cookie's `name=value` from a Set-Cookie.
fn cookie_of(h: &header::HeaderMap) -> String {
    let set = h.get(header::SET_COOKIE).unwrap().to_str().unwrap();
    set.split(';').next().unwrap().to_owned()
}

async fn signing_in_sets_an_http_only_strict_session_cookie_and_signing_out_ends_it_both_audited(
    store: Arc<dyn Storage>,
) {
    let (ctx, admin) = person(store, "alice", "operator").await;
    let anon = admin.anonymous();
    let (s, h, v) = send(&anon, sign_in_request("alice", PASSWORD)).await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    let set = h.get(header::SET_COOKIE).unwrap().to_str().unwrap().to_owned();
    for attr in ["HttpOnly", "SameSite=Strict", "Path=/", "Max-Age=43200"] {
        assert!(set.contains(attr), "{attr} in {set}");
    }
    assert!(
        !set.contains("Secure"),
        "no Secure over plain HTTP without secure_cookies: {set}"
    );
    assert_eq!(v["account"]["name"], "alice", "{v}");
    let cookie = cookie_of(&h);
    let whoami = |cookie: String| {
        Request::get("/api/v1/session")
            .header(header::COOKIE, cookie)
            .body(Body::empty())
            .unwrap()
    };
    let (s, _, v) = send(&anon, whoami(cookie.clone())).await;
    assert_eq!(
        (s, v["name"].as_str(), v["via"].as_str()),
        (StatusCode::OK, Some("alice"), Some("session")),
        "{v}"
    );
    let out = Request::delete("/api/v1/session")
        .header(header::COOKIE, cookie.clone())
        .header(header::HOST, "127.0.0.1:8080")
        .header(header::ORIGIN, "http://127.0.0.1:8080")
        .body(Body::empty())
        .unwrap();
    let (s, h, _) = send(&anon, out).await;
    assert_eq!(s, StatusCode::NO_CONTENT);
    assert!(
        h.get(header::SET_COOKIE)
            .unwrap()
            .to_str()
            .unwrap()
            .contains("Max-Age=0")
    );
    // The session ended on the server: the old cookie is worth nothing.
    let (s, _, v) = send(&anon, whoami(cookie.clone())).await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
    // Opening and closing a session are writes, each the account's own, on the account; signing
    // out again with the dead cookie writes nothing.
    let again = Request::delete("/api/v1/session")
        .header(header::COOKIE, cookie)
        .header(header::HOST, "127.0.0.1:8080")
        .header(header::ORIGIN, "http://127.0.0.1:8080")
        .body(Body::empty())
        .unwrap();
    assert_eq!(send(&anon, again).await.0, StatusCode::UNAUTHORIZED);
    let audit = ctx.store.list_audit(None, None, 10).await.unwrap();
    let sessions: Vec<(&str, &str, &str)> = audit
        .iter()
        .filter(|a| a.action.starts_with("session."))
        .map(|a| (a.actor.as_str(), a.action.as_str(), a.subject_kind.as_str()))
        .collect();
    assert_eq!(
        sessions,
        [
            ("alice", "session.close", "account"),
            ("alice", "session.open", "account")
        ],
        "newest first"
    );
    // 43,200 s: the session lifetime the cookie's Max-Age announced above.
    let opened = audit.iter().find(|a| a.action == "session.open").unwrap();
    let expires = opened.detail["expires_at"].as_str().unwrap();
    let expires = flight_dynamics::time::Epoch::parse(expires).unwrap();
    assert!(
        (expires.seconds_since(&opened.at) - 43_200.0).abs() < 1.0,
        "{opened:?}"
    );
}

async fn a_wrong_password_and_an_unknown_name_are_told_apart_by_nothing(store: Arc<dyn Storage>) {
    let (_, admin) = person(store, "alice", "operator").await;
    let anon = admin.anonymous();
    let (s1, _, v1) = send(&anon, sign_in_request("alice", "not the password at all")).await;
    let (s2, _, v2) = send(&anon, sign_in_request("mallory", PASSWORD)).await;
    assert_eq!((s1, s2), (StatusCode::UNAUTHORIZED, StatusCode::UNAUTHORIZED));
    assert_eq!(v1, v2, "the same problem for both");
}

async fn a_cookie_signed_write_from_another_origin_is_refused(store: Arc<dyn Storage>) {
    let (ctx, admin) = person(store, "alice", "operator").await;
    let anon = admin.anonymous();
    let (_, h, _) = send(&anon, sign_in_request("alice", PASSWORD)).await;
    let cookie = cookie_of(&h);
    let write = |origin: Option<&str>| {
        let mut b = Request::post("/api/v1/satellites")
            .header(header::CONTENT_TYPE, "application/json")
            .header(header::HOST, "127.0.0.1:8080")
            .header(header::COOKIE, cookie.clone());
        if let Some(o) = origin {
            b = b.header(header::ORIGIN, o);
        }
        b.body(Body::from(cubesat("cube-o", 70050).to_string())).unwrap()
    };
    for origin in [None, Some("https://evil.example"), Some("null")] {
        let (s, _, v) = send(&anon, write(origin)).await;
        assert_eq!(
            (s, v["type"].as_str()),
            (StatusCode::FORBIDDEN, Some("urn:dragfleet:problem:cross-origin")),
            "{origin:?}: {v}"
        );
    }
    assert!(
        ctx.store.list_satellites().await.unwrap().is_empty(),
        "nothing stored"
    );
    let (s, _, v) = send(&anon, write(Some("http://127.0.0.1:8080"))).await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    // The audit log names the account that signed in.
    let audit = ctx.store.list_audit(None, None, 10).await.unwrap();
    assert_eq!(audit[0].actor, "alice", "{:?}", audit[0]);
}

async fn a_token_is_shown_once_works_until_revoked_and_is_listed_without_its_secret(store: Arc<dyn Storage>) {
    let ctx = ctx(store);
    let admin = Client::new(&ctx).as_user("root");
    let (s, t) = admin
        .post_json(
            "/api/v1/tokens",
            &json!({"account": "nightly", "role": "operator", "name": "cron on ops-1"}),
        )
        .await;
    assert_eq!(s, StatusCode::CREATED, "{t}");
    let secret = t["secret"].as_str().unwrap().to_owned();
    assert!(secret.starts_with("dft_") && secret.len() == 4 + 64, "{secret}");
    assert_eq!(
        (t["token"]["account"].as_str(), t["token"]["role"].as_str()),
        (Some("nightly"), Some("operator")),
        "{t}"
    );
    let (_, list) = admin.get("/api/v1/tokens").await;
    assert!(
        !list.to_string().contains(&secret),
        "the list never shows a secret"
    );
    let with = |secret: &str| {
        Request::post("/api/v1/satellites")
            .header(header::CONTENT_TYPE, "application/json")
            .header(header::AUTHORIZATION, format!("Bearer {secret}"))
            .body(Body::from(cubesat("cube-t", 70051).to_string()))
            .unwrap()
    };
    let anon = admin.anonymous();
    let (s, _, v) = send(&anon, with(&secret)).await;
    assert_eq!(s, StatusCode::CREATED, "{v}");
    let audit = ctx.store.list_audit(None, None, 10).await.unwrap();
    assert_eq!(audit[0].actor, "nightly", "writes are the token's account's");
    let id = t["token"]["id"].as_i64().unwrap();
    let (s, v) = admin
        .post_json(&format!("/api/v1/tokens/{id}/revoke"), &json!({}))
        .await;
    assert_eq!(
        (s, v["revoked_by"].as_str()),
        (StatusCode::OK, Some("root")),
        "{v}"
    );
    let (s, _, v) = send(&anon, with(&secret)).await;
    assert_eq!(s, StatusCode::UNAUTHORIZED, "{v}");
    let (s, _) = admin
        .post_json(&format!("/api/v1/tokens/{id}/revoke"), &json!({}))
        .await;
    assert_eq!(s, StatusCode::CONFLICT, "revoked once");
    let audit = ctx.store.list_audit(None, None, 10).await.unwrap();
    let actions: Vec<(&str, &str)> = audit
        .iter()
        .map(|a| (a.actor.as_str(), a.action.as_str()))
        .collect();
    for want in [
        ("root", "token.revoke"),
        ("root", "token.create"),
        ("root", "account.create"),
    ] {
        assert!(actions.contains(&want), "{want:?} in {actions:?}");
    }
}

async fn a_disabled_account_cannot_use_its_tokens_and_the_last_admin_stays(store: Arc<dyn Storage>) {
    let ctx = ctx(store);
    let admin = Client::new(&ctx).as_user("root");
    let bob = admin.as_role("bob", dragfleet::model::account::Role::Operator);
    assert_eq!(bob.get("/api/v1/satellites").await.0, StatusCode::OK);
    let (_, accounts) = admin.get("/api/v1/accounts").await;
    let id_of = |name: &str| {
        accounts
            .as_array()
            .unwrap()
            .iter()
            .find(|a| a["name"] == name)
            .unwrap()["id"]
            .as_i64()
            .unwrap()
    };
    let patch = |id: i64, body: Value| {
        Request::patch(format!("/api/v1/accounts/{id}"))
            .header(header::CONTENT_TYPE, "application/json")
            .body(Body::from(body.to_string()))
            .unwrap()
    };
    let (s, _, v) = send(&admin, patch(id_of("bob"), json!({"disabled": true}))).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert!(v["disabled_at"].is_string(), "{v}");
    assert_eq!(bob.get("/api/v1/satellites").await.0, StatusCode::UNAUTHORIZED);
    // root is the only admin (the test client's own account `tester` was never used here).
    let (s, _, v) = send(&admin, patch(id_of("root"), json!({"role": "operator"}))).await;
    assert_eq!(s, StatusCode::CONFLICT, "{v}");
    let (s, _, v) = send(&admin, patch(id_of("root"), json!({"disabled": true}))).await;
    assert_eq!(s, StatusCode::CONFLICT, "{v}");
}

async fn a_host_the_service_does_not_serve_is_refused(store: Arc<dyn Storage>) {
    let c = Client::new(&ctx(store));
    let get = |host: &str| {
        Request::get("/api/v1/satellites")
            .header(header::HOST, host)
            .body(Body::empty())
            .unwrap()
    };
    for host in ["evil.example", "evil.example:8080", "127.0.0.1.evil.example"] {
        let (s, _, v) = send(&c, get(host)).await;
        assert_eq!(
            (s, v["type"].as_str()),
            (
                StatusCode::MISDIRECTED_REQUEST,
                Some("urn:dragfleet:problem:misdirected-host")
            ),
            "{host}: {v}"
        );
    }
    for host in ["localhost:8080", "127.0.0.1", "[::1]:8080"] {
        assert_eq!(send(&c, get(host)).await.0, StatusCode::OK, "{host}");
    }
}

async fn a_trusted_proxy_names_the_user_and_no_one_else_can(store: Arc<dyn Storage>) {
    let ctx = ctx(store);
    let admin = Client::new(&ctx);
    let (s, _) = admin
        .post_json(
            "/api/v1/accounts",
            &json!({"name": "sso-alice", "role": "viewer"}),
        )
        .await;
    assert_eq!(s, StatusCode::CREATED);
    let router = app_with(
        ctx.clone(),
        HttpLimits::default(),
        AuthSettings {
            trusted_proxies: vec!["10.0.0.5".parse().unwrap()],
            proxy_user_header: Some(header::HeaderName::from_static("x-forwarded-user")),
            ..AuthSettings::default()
        },
    );
    let via = |peer: &str, user: &str| {
        let mut req = Request::get("/api/v1/session")
            .header("x-forwarded-user", user)
            .body(Body::empty())
            .unwrap();
        req.extensions_mut()
            .insert(ConnectInfo(peer.parse::<SocketAddr>().unwrap()));
        req
    };
    use tower::ServiceExt;
    let resp = router
        .clone()
        .oneshot(via("10.0.0.5:40000", "sso-alice"))
        .await
        .unwrap();
    assert_eq!(resp.status(), StatusCode::OK);
    let v: Value = serde_json::from_slice(&resp.into_body().collect().await.unwrap().to_bytes()).unwrap();
    assert_eq!(
        (v["name"].as_str(), v["via"].as_str()),
        (Some("sso-alice"), Some("proxy")),
        "{v}"
    );
    // From anywhere else the header is not believed.
    let resp = router
        .clone()
        .oneshot(via("10.0.0.6:40000", "sso-alice"))
        .await
        .unwrap();
    assert_eq!(resp.status(), StatusCode::UNAUTHORIZED);
    // A name the proxy vouches for but without an account here gets nothing.
    let resp = router.oneshot(via("10.0.0.5:40000", "mallory")).await.unwrap();
    assert_eq!(resp.status(), StatusCode::UNAUTHORIZED);
}

on_both_backends!(
    signing_in_sets_an_http_only_strict_session_cookie_and_signing_out_ends_it_both_audited,
    a_wrong_password_and_an_unknown_name_are_told_apart_by_nothing,
    a_cookie_signed_write_from_another_origin_is_refused,
    a_token_is_shown_once_works_until_revoked_and_is_listed_without_its_secret,
    a_disabled_account_cannot_use_its_tokens_and_the_last_admin_stays,
    a_host_the_service_does_not_serve_is_refused,
    a_trusted_proxy_names_the_user_and_no_one_else_can,
);
