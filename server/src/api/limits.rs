//! What one client may ask of the service: the request body size (`max_body_bytes`), a
//! per-client token bucket (429 with Retry-After), and a deadline on each request (503). The
//! connection-level timeouts (reading headers, idle keep-alive) are the server's
//! (`crate::server`).

use std::collections::HashMap;
use std::net::SocketAddr;
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

use axum::extract::{ConnectInfo, Request, State};
use axum::http::{StatusCode, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

use super::ApiError;
use crate::ops::accounts::Principal;

/// The HTTP limits of a router.
#[derive(Debug, Clone, PartialEq)]
pub struct HttpLimits {
    /// Largest accepted request body [bytes].
    pub max_body_bytes: usize,
    /// A request not answered within this is cut off with 503.
    pub request_timeout: Duration,
    /// Requests per second each client's bucket refills with; 0 turns rate limiting off.
    pub rate_limit_per_s: f64,
    /// The bucket's size: the burst a client may send at once.
    pub rate_limit_burst: u32,
}

impl Default for HttpLimits {
    fn default() -> Self {
        Self {
            max_body_bytes: 8 * 1024 * 1024,
            request_timeout: Duration::from_secs(120),
            rate_limit_per_s: 50.0,
            rate_limit_burst: 200,
        }
    }
}

/// Clients' buckets beyond which full (idle) ones are forgotten.
const MAX_TRACKED_CLIENTS: usize = 10_000;

/// Per-client token buckets. The lock is held only to update one bucket, never across an await.
#[derive(Debug)]
pub struct RateLimiter {
    per_s: f64,
    burst: f64,
    buckets: Mutex<HashMap<String, Bucket>>,
}

#[derive(Debug, Clone, Copy)]
struct Bucket {
    tokens: f64,
    at: Instant,
}

impl RateLimiter {
    /// Buckets of `burst` tokens refilled at `per_s` a second.
    #[must_use]
    pub fn new(per_s: f64, burst: u32) -> Self {
        Self {
            per_s,
            burst: f64::from(burst.max(1)),
            buckets: Mutex::new(HashMap::new()),
        }
    }

    /// Take a token for `client` at `now`: `Ok` or the whole seconds until one is there.
    pub fn check(&self, client: &str, now: Instant) -> Result<(), u64> {
        let mut buckets = self.buckets.lock().unwrap_or_else(PoisonError::into_inner);
        if buckets.len() >= MAX_TRACKED_CLIENTS && !buckets.contains_key(client) {
            let (per_s, burst) = (self.per_s, self.burst);
            buckets.retain(|_, b| b.level(now, per_s, burst) < burst);
        }
        let bucket = buckets.entry(client.to_owned()).or_insert(Bucket {
            tokens: self.burst,
            at: now,
        });
        let tokens = bucket.level(now, self.per_s, self.burst);
        bucket.at = now;
        if tokens >= 1.0 {
            bucket.tokens = tokens - 1.0;
            Ok(())
        } else {
            bucket.tokens = tokens;
            Err((((1.0 - tokens) / self.per_s).ceil() as u64).max(1))
        }
    }
}

impl Bucket {
    fn level(&self, now: Instant, per_s: f64, burst: f64) -> f64 {
        let elapsed = now.saturating_duration_since(self.at).as_secs_f64();
        (self.tokens + elapsed * per_s).min(burst)
    }
}

/// Who a request counts against: its account (authenticated before this runs), else the peer
/// address, else (in-process routers without a peer) one shared bucket.
fn client_key(req: &Request) -> String {
    if let Some(p) = req.extensions().get::<Principal>() {
        return format!("account:{}", p.account_id);
    }
    match req.extensions().get::<ConnectInfo<SocketAddr>>() {
        Some(ConnectInfo(addr)) => format!("ip:{}", addr.ip()),
        None => "local".to_owned(),
    }
}

/// The state of the [`guard`] middleware.
#[derive(Debug, Clone)]
pub struct Guard {
    pub(super) limits: HttpLimits,
    pub(super) limiter: Option<Arc<RateLimiter>>,
}

impl Guard {
    /// The guard of these limits.
    #[must_use]
    pub fn new(limits: HttpLimits) -> Self {
        let limiter = (limits.rate_limit_per_s > 0.0)
            .then(|| Arc::new(RateLimiter::new(limits.rate_limit_per_s, limits.rate_limit_burst)));
        Self { limits, limiter }
    }
}

/// Rate limit, refuse a declared body over the limit before reading it, and cut off a request
/// past its deadline (its handler is dropped). A 413 from reading a body (axum's limit) becomes
/// When a request's deadline passes (work a handler hands on, such as a solve, stops there).
#[derive(Debug, Clone, Copy)]
pub struct Deadline(pub Instant);

/// a problem like every other error.
pub async fn guard(State(g): State<Guard>, mut req: Request, next: Next) -> Response {
    if let Some(limiter) = &g.limiter
        && let Err(retry_after_s) = limiter.check(&client_key(&req), Instant::now())
    {
        return ApiError::TooManyRequests { retry_after_s }.into_response();
    }
    let declared = req
        .headers()
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    if declared.is_some_and(|n| n > g.limits.max_body_bytes as u64) {
        return ApiError::PayloadTooLarge.into_response();
    }
    req.extensions_mut()
        .insert(Deadline(Instant::now() + g.limits.request_timeout));
    let resp = match tokio::time::timeout(g.limits.request_timeout, next.run(req)).await {
        Ok(resp) => resp,
        Err(_) => return ApiError::Timeout.into_response(),
    };
    if resp.status() == StatusCode::PAYLOAD_TOO_LARGE
        && resp
            .headers()
            .get(header::CONTENT_TYPE)
            .is_none_or(|v| v != "application/problem+json")
    {
        return ApiError::PayloadTooLarge.into_response();
    }
    resp
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bucket_refuses_past_its_burst_and_refills_at_its_rate() {
        let limiter = RateLimiter::new(2.0, 3);
        let t0 = Instant::now();
        for _ in 0..3 {
            assert_eq!(limiter.check("a", t0), Ok(()));
        }
        assert_eq!(limiter.check("a", t0), Err(1));
        // Another client has its own bucket.
        assert_eq!(limiter.check("b", t0), Ok(()));
        // Half a second refills one token at 2/s.
        assert_eq!(limiter.check("a", t0 + Duration::from_millis(500)), Ok(()));
        assert_eq!(limiter.check("a", t0 + Duration::from_millis(500)), Err(1));
    }

    #[test]
    fn a_slow_bucket_asks_for_the_whole_seconds_until_its_next_token() {
        let limiter = RateLimiter::new(0.25, 1);
        let t0 = Instant::now();
        assert_eq!(limiter.check("a", t0), Ok(()));
        assert_eq!(limiter.check("a", t0), Err(4));
    }

    #[test]
    fn idle_clients_are_forgotten_when_many_are_tracked() {
        let limiter = RateLimiter::new(1000.0, 1);
        let t0 = Instant::now();
        for i in 0..MAX_TRACKED_CLIENTS {
            assert_eq!(limiter.check(&format!("c{i}"), t0), Ok(()));
        }
        let later = t0 + Duration::from_secs(1);
        assert_eq!(limiter.check("new", later), Ok(()));
        let n = limiter
            .buckets
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .len();
        assert_eq!(n, 1);
    }
}
