//! Who a request is and whether it may do what it asks: a bearer token (tooling, cron), the
//! dashboard's session cookie, or the identity header of a trusted reverse proxy; the Host check
//! (DNS rebinding), the Origin check on cookie-signed writes (CSRF), and each route's role
//! ([`Access`], declared beside the route in [`super::routes`] and in openapi.yaml).

use std::collections::HashMap;
use std::net::{IpAddr, SocketAddr};
use std::sync::Arc;
use std::time::Instant;

use axum::extract::{ConnectInfo, FromRequestParts, MatchedPath, Request, State};
use axum::http::request::Parts;
use axum::http::{HeaderMap, HeaderName, Method, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

use super::ApiError;
use super::limits::RateLimiter;
use crate::model::account::Role;
use crate::model::actor::Actor;
use crate::ops::accounts::{self, Principal, Via};
use crate::ops::{Context, OpsError};

/// The dashboard's session cookie.
pub const SESSION_COOKIE: &str = "dragfleet_session";

/// What a route asks of the caller.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// Anyone (probes, signing in, the dashboard's files).
    Public,
    /// An account with at least this role.
    Role(Role),
}

impl Access {
    /// How openapi.yaml writes it (`x-dragfleet-role`).
    #[must_use]
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Public => "public",
            Self::Role(r) => r.as_str(),
        }
    }
}

/// How the service tells who is calling.
#[derive(Debug, Clone, PartialEq)]
pub struct AuthSettings {
    /// Host names (no port, lowercase) the service answers to; `*` answers to any. A request
    /// naming another host (DNS rebinding) is refused with 421.
    pub allowed_hosts: Vec<String>,
    /// Addresses of reverse proxies whose identity header is believed.
    pub trusted_proxies: Vec<IpAddr>,
    /// The header naming the signed-in user, set by a trusted proxy (e.g. `X-Forwarded-User` of
    /// oauth2-proxy); none turns proxy sign-in off.
    pub proxy_user_header: Option<HeaderName>,
    /// How long a dashboard session lasts [s].
    pub session_ttl_s: f64,
    /// Mark the session cookie `Secure` (the service is reached over TLS by a proxy). It is also
    /// marked so when a trusted proxy says `X-Forwarded-Proto: https`.
    pub secure_cookies: bool,
}

impl Default for AuthSettings {
    fn default() -> Self {
        Self {
            allowed_hosts: vec!["localhost".into(), "127.0.0.1".into(), "::1".into()],
            trusted_proxies: Vec::new(),
            proxy_user_header: None,
            session_ttl_s: 12.0 * 3600.0,
            secure_cookies: false,
        }
    }
}

/// The state of the [`authenticate`] middleware.
#[derive(Debug, Clone)]
pub struct Auth {
    ctx: Context,
    settings: Arc<AuthSettings>,
    access: Arc<HashMap<(String, Method), Access>>,
    /// Failed sign-ins and bad credentials count against the client's address here.
    limiter: Option<Arc<RateLimiter>>,
}

impl Auth {
    /// The middleware's state over the route table's accesses.
    pub fn new(
        ctx: Context,
        settings: AuthSettings,
        access: HashMap<(String, Method), Access>,
        limiter: Option<Arc<RateLimiter>>,
    ) -> Self {
        Self {
            ctx,
            settings: Arc::new(settings),
            access: Arc::new(access),
            limiter,
        }
    }

    /// The settings.
    #[must_use]
    pub fn settings(&self) -> &AuthSettings {
        &self.settings
    }
}

/// The account a request acts as, put there by [`authenticate`]; routes that need one extract
/// it (401 without).
#[derive(Debug, Clone)]
pub struct Caller(pub Principal);

impl Caller {
    /// The actor its writes are recorded as.
    #[must_use]
    pub fn actor(&self) -> Actor {
        self.0.actor()
    }
}

impl<S: Send + Sync> FromRequestParts<S> for Caller {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _: &S) -> Result<Self, ApiError> {
        parts
            .extensions
            .get::<Principal>()
            .cloned()
            .map(Self)
            .ok_or_else(|| ApiError::Ops(OpsError::Unauthenticated(NO_CREDENTIAL.into())))
    }
}

const NO_CREDENTIAL: &str = "sign in, or send a bearer token (Authorization: Bearer …)";

/// The host a Host header names, without its port, in lowercase.
fn host_name(host: &str) -> String {
    let h = host.trim();
    let name = if let Some(rest) = h.strip_prefix('[') {
        rest.split(']').next().unwrap_or(rest)
    } else {
        h.rsplit_once(':').map_or(h, |(n, port)| {
            if port.chars().all(|c| c.is_ascii_digit()) {
                n
            } else {
                h
            }
        })
    };
    name.to_ascii_lowercase()
}

fn host_allowed(s: &AuthSettings, headers: &HeaderMap) -> bool {
    if s.allowed_hosts.iter().any(|h| h == "*") {
        return true;
    }
    match headers.get(header::HOST).map(|v| v.to_str()) {
        // In-process requests carry no Host; a browser always sends one.
        None => true,
        Some(Ok(v)) => {
            let name = host_name(v);
            s.allowed_hosts.contains(&name)
        }
        Some(Err(_)) => false,
    }
}

/// The value of a cookie.
fn cookie<'a>(headers: &'a HeaderMap, name: &str) -> Option<&'a str> {
    headers
        .get_all(header::COOKIE)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(';'))
        .filter_map(|kv| kv.trim().split_once('='))
        .find(|(k, _)| *k == name)
        .map(|(_, v)| v.trim())
}

/// The session cookie's secret, if the request carries one.
pub(super) fn session_secret(headers: &HeaderMap) -> Option<&str> {
    cookie(headers, SESSION_COOKIE).filter(|s| !s.is_empty())
}

/// Whether a browser request comes from the dashboard's own origin: its Origin names the Host it
/// was sent to, or (browsers that omit Origin) Sec-Fetch-Site says same-origin.
pub(super) fn same_origin(headers: &HeaderMap) -> bool {
    let host = headers.get(header::HOST).and_then(|v| v.to_str().ok());
    match headers.get(header::ORIGIN).map(|v| v.to_str()) {
        Some(Ok(origin)) => {
            let Some(rest) = origin
                .strip_prefix("http://")
                .or_else(|| origin.strip_prefix("https://"))
            else {
                return false;
            };
            host.is_some_and(|h| h.eq_ignore_ascii_case(rest))
        }
        Some(Err(_)) => false,
        None => headers
            .get("sec-fetch-site")
            .is_some_and(|v| v.as_bytes() == b"same-origin"),
    }
}

fn is_safe(m: &Method) -> bool {
    matches!(*m, Method::GET | Method::HEAD | Method::OPTIONS)
}

fn peer(req: &Request) -> Option<IpAddr> {
    req.extensions()
        .get::<ConnectInfo<SocketAddr>>()
        .map(|ConnectInfo(a)| a.ip())
}

/// Whether the session cookie should be `Secure` for this request.
pub fn secure_cookie(a: &Auth, req_headers: &HeaderMap, via_trusted_proxy: bool) -> bool {
    a.settings.secure_cookies
        || (via_trusted_proxy
            && req_headers
                .get("x-forwarded-proto")
                .is_some_and(|v| v.as_bytes().eq_ignore_ascii_case(b"https")))
}

/// The credential a request carries, checked: `Ok(None)` when it carries none.
async fn principal_of(
    a: &Auth,
    headers: &HeaderMap,
    peer: Option<IpAddr>,
) -> Result<Option<Principal>, OpsError> {
    if let Some(v) = headers.get(header::AUTHORIZATION) {
        let text = v.to_str().unwrap_or("");
        let Some(token) = text
            .strip_prefix("Bearer ")
            .or_else(|| text.strip_prefix("bearer "))
            .map(str::trim)
            .filter(|t| !t.is_empty() && t.len() <= 256)
        else {
            return Err(OpsError::Unauthenticated(
                "the Authorization header must be `Bearer <token>`".into(),
            ));
        };
        return accounts::authenticate_token(&a.ctx, token).await.map(Some);
    }
    if let Some(h) = &a.settings.proxy_user_header
        && let Some(v) = headers.get(h)
        && peer.is_some_and(|ip| a.settings.trusted_proxies.contains(&ip))
    {
        let name = v.to_str().map_err(|_| {
            OpsError::Unauthenticated("the proxy's identity header is not printable ASCII".into())
        })?;
        return accounts::authenticate_proxy_user(&a.ctx, name).await.map(Some);
    }
    if let Some(secret) = cookie(headers, SESSION_COOKIE).filter(|s| !s.is_empty()) {
        return accounts::authenticate_session(&a.ctx, secret).await.map(Some);
    }
    Ok(None)
}

/// Check the Host, find who is calling and hold them to the route's [`Access`]: 401 without a
/// valid credential, 403 below the route's role or for a cookie-signed write from another
/// origin. The principal goes on the request for [`Caller`] and the rate limit.
pub async fn authenticate(State(a): State<Auth>, mut req: Request, next: Next) -> Response {
    if !host_allowed(&a.settings, req.headers()) {
        return ApiError::MisdirectedHost.into_response();
    }
    let access = req
        .extensions()
        .get::<MatchedPath>()
        .and_then(|m| a.access.get(&(m.as_str().to_owned(), req.method().clone())))
        .copied()
        .unwrap_or(Access::Public);
    let found = match principal_of(&a, req.headers(), peer(&req)).await {
        Ok(p) => p,
        // A stale cookie does not stop the dashboard's own files or signing in again.
        Err(OpsError::Unauthenticated(_)) if access == Access::Public => None,
        Err(e) => {
            if let Some(limited) = count_failure(&a, &req) {
                return limited;
            }
            return ApiError::Ops(e).into_response();
        }
    };
    if let Some(p) = &found
        && matches!(p.via, Via::Session | Via::Proxy)
        && !is_safe(req.method())
        && !same_origin(req.headers())
    {
        return ApiError::CrossOrigin.into_response();
    }
    if let Access::Role(needed) = access {
        let Some(p) = &found else {
            if let Some(limited) = count_failure(&a, &req) {
                return limited;
            }
            return ApiError::Ops(OpsError::Unauthenticated(NO_CREDENTIAL.into())).into_response();
        };
        if let Err(e) = p.require(needed) {
            return ApiError::Ops(e).into_response();
        }
    }
    if let Some(p) = found {
        req.extensions_mut().insert(p);
    }
    req.extensions_mut().insert(a.clone());
    next.run(req).await
}

/// A refused credential counts against the client's address: a guesser is rate limited before
/// it reaches the database again.
fn count_failure(a: &Auth, req: &Request) -> Option<Response> {
    let limiter = a.limiter.as_ref()?;
    let key = match peer(req) {
        Some(ip) => format!("ip:{ip}"),
        None => "local".to_owned(),
    };
    limiter
        .check(&key, Instant::now())
        .err()
        .map(|retry_after_s| ApiError::TooManyRequests { retry_after_s }.into_response())
}

/// The request's [`Auth`] (the session routes set cookies with its settings).
#[derive(Debug, Clone)]
pub struct AuthOf(pub Auth, pub bool);

impl<S: Send + Sync> FromRequestParts<S> for AuthOf {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _: &S) -> Result<Self, ApiError> {
        let a = parts
            .extensions
            .get::<Auth>()
            .cloned()
            .ok_or_else(|| ApiError::Ops(OpsError::Internal("no auth state on the request".into())))?;
        let trusted = parts
            .extensions
            .get::<ConnectInfo<SocketAddr>>()
            .is_some_and(|ConnectInfo(p)| a.settings.trusted_proxies.contains(&p.ip()));
        Ok(Self(a, trusted))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use axum::http::HeaderValue;

    #[test]
    fn host_names_drop_the_port_and_the_brackets_of_ipv6() {
        assert_eq!(host_name("LocalHost:8080"), "localhost");
        assert_eq!(host_name("127.0.0.1"), "127.0.0.1");
        assert_eq!(host_name("[::1]:8080"), "::1");
        assert_eq!(host_name("ops.example.org"), "ops.example.org");
    }

    #[test]
    fn an_origin_is_the_same_only_when_it_names_the_host_the_request_was_sent_to() {
        let mut h = HeaderMap::new();
        h.insert(header::HOST, HeaderValue::from_static("127.0.0.1:8080"));
        assert!(!same_origin(&h), "no Origin and no Sec-Fetch-Site");
        h.insert(header::ORIGIN, HeaderValue::from_static("http://127.0.0.1:8080"));
        assert!(same_origin(&h));
        h.insert(header::ORIGIN, HeaderValue::from_static("http://evil.example"));
        assert!(!same_origin(&h));
        h.insert(header::ORIGIN, HeaderValue::from_static("null"));
        assert!(!same_origin(&h));
        h.remove(header::ORIGIN);
        h.insert("sec-fetch-site", HeaderValue::from_static("same-origin"));
        assert!(same_origin(&h));
    }

    #[test]
    fn cookies_are_found_by_name_among_others() {
        let mut h = HeaderMap::new();
        h.insert(
            header::COOKIE,
            HeaderValue::from_static("a=1; dragfleet_session=abc ; b=2"),
        );
        assert_eq!(cookie(&h, SESSION_COOKIE), Some("abc"));
        assert_eq!(cookie(&h, "c"), None);
    }
}
