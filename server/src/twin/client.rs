//! The sky's HTTP client: HTTP/1.1 over one kept-alive connection to the service, JSON in and
//! out, a bearer token per caller. It speaks only the public API, as a ground station's software
//! and a tracking provider would.

use std::net::SocketAddr;

use axum::body::Body;
use hyper::client::conn::http1::SendRequest;
use hyper_util::rt::TokioIo;
use serde_json::Value;
use thiserror::Error;

/// Why a call failed.
#[derive(Debug, Error)]
pub enum ClientError {
    /// No connection, or it broke.
    #[error("cannot reach the service at {addr}: {reason}")]
    Connect {
        /// Where.
        addr: SocketAddr,
        /// What happened.
        reason: String,
    },
    /// The service answered with an error status; `detail` is its problem body's.
    #[error("{method} {path}: HTTP {status}: {detail}")]
    Status {
        /// Method.
        method: String,
        /// Path and query.
        path: String,
        /// Status code.
        status: u16,
        /// The problem's detail (or the body).
        detail: String,
    },
}

/// A caller of the API.
#[derive(Debug)]
pub struct Client {
    addr: SocketAddr,
    token: String,
    conn: Option<SendRequest<Body>>,
}

impl Client {
    /// A client of the service at `addr` presenting `token`.
    #[must_use]
    pub fn new(addr: SocketAddr, token: impl Into<String>) -> Self {
        Self {
            addr,
            token: token.into(),
            conn: None,
        }
    }

    async fn connection(&mut self) -> Result<&mut SendRequest<Body>, ClientError> {
        let usable = self.conn.as_ref().is_some_and(|c| !c.is_closed());
        if !usable {
            let addr = self.addr;
            let err = |e: &dyn std::fmt::Display| ClientError::Connect {
                addr,
                reason: e.to_string(),
            };
            let stream = tokio::net::TcpStream::connect(addr).await.map_err(|e| err(&e))?;
            let _ = stream.set_nodelay(true);
            let (send, conn) = hyper::client::conn::http1::handshake(TokioIo::new(stream))
                .await
                .map_err(|e| err(&e))?;
            tokio::spawn(async move {
                let _ = conn.await;
            });
            self.conn = Some(send);
        }
        self.conn.as_mut().ok_or_else(|| ClientError::Connect {
            addr: self.addr,
            reason: "no connection".into(),
        })
    }

    /// `method path` with `body` (JSON text, sent as `content_type`); the response's JSON (or
    /// its text as a JSON string when it is not JSON).
    pub async fn call(
        &mut self,
        method: &str,
        path: &str,
        body: Option<(String, &str)>,
    ) -> Result<Value, ClientError> {
        let addr = self.addr;
        let auth = format!("Bearer {}", self.token);
        let mut req = hyper::Request::builder()
            .method(method)
            .uri(path)
            .header("host", addr.to_string())
            .header("authorization", auth)
            .header("accept", "application/json");
        let body = match body {
            Some((text, content_type)) => {
                req = req.header("content-type", content_type);
                Body::from(text)
            }
            None => Body::empty(),
        };
        let req = req.body(body).map_err(|e| ClientError::Connect {
            addr,
            reason: e.to_string(),
        })?;
        let conn = self.connection().await?;
        let resp = match conn.ready().await {
            Ok(()) => conn.send_request(req).await,
            Err(e) => Err(e),
        }
        .map_err(|e| ClientError::Connect {
            addr,
            reason: format!("{method} {path}: {e}"),
        });
        let resp = match resp {
            Ok(r) => r,
            Err(e) => {
                self.conn = None;
                return Err(e);
            }
        };
        let status = resp.status();
        let bytes = axum::body::to_bytes(Body::new(resp.into_body()), 64 << 20)
            .await
            .map_err(|e| ClientError::Connect {
                addr,
                reason: e.to_string(),
            })?;
        let value = serde_json::from_slice::<Value>(&bytes)
            .unwrap_or_else(|_| Value::String(String::from_utf8_lossy(&bytes).into_owned()));
        if !status.is_success() {
            let detail = value
                .get("detail")
                .and_then(Value::as_str)
                .map_or_else(|| value.to_string(), str::to_owned);
            return Err(ClientError::Status {
                method: method.to_owned(),
                path: path.to_owned(),
                status: status.as_u16(),
                detail,
            });
        }
        Ok(value)
    }

    /// GET.
    pub async fn get(&mut self, path: &str) -> Result<Value, ClientError> {
        self.call("GET", path, None).await
    }

    /// POST a JSON body.
    pub async fn post(&mut self, path: &str, body: &Value) -> Result<Value, ClientError> {
        self.call("POST", path, Some((body.to_string(), "application/json")))
            .await
    }
}
