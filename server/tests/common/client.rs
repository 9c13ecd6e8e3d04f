//! A client that sends requests through the router with `oneshot` and holds every JSON
//! response against the schema openapi.yaml gives for it.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use axum::Router;
use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use http_body_util::BodyExt;
use serde_json::Value;
use tower::ServiceExt;

use dragfleet::api::app;
use dragfleet::model::account::Role;
use dragfleet::model::actor::Actor;
use dragfleet::ops::{Context, accounts};

/// Body limit used by the test router.
pub const BODY_LIMIT: usize = 256 * 1024;

fn openapi() -> &'static Value {
    static DOC: OnceLock<Value> = OnceLock::new();
    DOC.get_or_init(|| {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../openapi.yaml");
        serde_norway::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
    })
}

/// Which path template of openapi.yaml matches a concrete path.
fn template_for(path: &str) -> Option<String> {
    let path = path.split('?').next().unwrap_or(path);
    let paths = openapi()["paths"].as_object().unwrap();
    paths
        .keys()
        .find(|t| {
            let (a, b): (Vec<&str>, Vec<&str>) = (t.split('/').collect(), path.split('/').collect());
            a.len() == b.len() && a.iter().zip(&b).all(|(x, y)| x == y || x.starts_with('{'))
        })
        .cloned()
}

/// Validate a response against the schema openapi.yaml gives for it.
pub fn check_against_openapi(method: &str, path: &str, status: StatusCode, content_type: &str, body: &Value) {
    let Some(template) = template_for(path) else {
        // Unknown routes answer a problem; the schema is the shared Problem.
        check_schema(
            &serde_json::json!({"$ref": "#/components/schemas/Problem"}),
            body,
            path,
        );
        return;
    };
    let op = &openapi()["paths"][&template][method.to_ascii_lowercase()];
    if !op.is_object() && status == StatusCode::METHOD_NOT_ALLOWED {
        // An undocumented method on a documented path: the shared problem answers it.
        check_schema(
            &serde_json::json!({"$ref": "#/components/schemas/Problem"}),
            body,
            path,
        );
        return;
    }
    assert!(op.is_object(), "openapi.yaml has no {method} {template}");
    let code = status.as_u16().to_string();
    let resp = if op["responses"][&code].is_object() {
        &op["responses"][&code]
    } else {
        &op["responses"]["default"]
    };
    assert!(
        resp.is_object(),
        "openapi.yaml: {method} {template} does not document status {code}"
    );
    let resp = match resp["$ref"].as_str() {
        Some(r) => {
            let name = r.rsplit('/').next().unwrap();
            &openapi()["components"]["responses"][name]
        }
        None => resp,
    };
    let ct = content_type.split(';').next().unwrap_or("").trim();
    let schema = &resp["content"][ct]["schema"];
    assert!(
        schema.is_object(),
        "openapi.yaml: {method} {template} {code} has no {ct} schema"
    );
    check_schema(schema, body, &format!("{method} {template} {code}"));
}

fn check_schema(schema: &Value, body: &Value, what: &str) {
    let mut root = schema.clone();
    root["components"] = openapi()["components"].clone();
    let validator = jsonschema::draft202012::new(&root).unwrap_or_else(|e| panic!("schema for {what}: {e}"));
    let errors: Vec<String> = validator
        .iter_errors(body)
        .map(|e| format!("{} at {}", e, e.instance_path))
        .collect();
    assert!(
        errors.is_empty(),
        "{what}: response does not match openapi.yaml: {errors:?}\n{body}"
    );
}

/// The account a [`Client`] acts as unless told otherwise.
pub const TEST_OPERATOR: &str = "tester";

/// A client that sends requests through the router with `oneshot`, signed with the bearer token
/// of its account ([`TEST_OPERATOR`], an admin, unless told otherwise; made on first use).
#[derive(Clone)]
pub struct Client {
    router: Router,
    ctx: Context,
    user: Option<String>,
    role: Role,
    tokens: Arc<Mutex<HashMap<String, String>>>,
}

impl Client {
    /// The router over these operations.
    pub fn new(ctx: &Context) -> Self {
        Self {
            router: app(ctx.clone(), BODY_LIMIT),
            ctx: ctx.clone(),
            user: Some(TEST_OPERATOR.to_owned()),
            role: Role::Admin,
            tokens: Arc::default(),
        }
    }

    /// The same router, with no credentials at all.
    pub fn anonymous(&self) -> Self {
        Self {
            user: None,
            ..self.clone()
        }
    }

    /// The same router, as the admin account `user` (created on first use).
    pub fn as_user(&self, user: &str) -> Self {
        self.as_role(user, Role::Admin)
    }

    /// The same router, as the account `user` with `role` (created on first use).
    pub fn as_role(&self, user: &str, role: Role) -> Self {
        Self {
            user: Some(user.to_owned()),
            role,
            ..self.clone()
        }
    }

    /// `Bearer <token>` of `user` (an account of this client's role, made on first use).
    pub async fn bearer(&self, user: &str) -> String {
        if let Some(t) = self.tokens.lock().unwrap().get(user) {
            return format!("Bearer {t}");
        }
        let exists = self
            .ctx
            .store
            .account_secret(&user.to_ascii_lowercase())
            .await
            .unwrap()
            .is_some();
        let role = (!exists).then_some(self.role);
        let t = accounts::create_token(&self.ctx, &Actor::Cli, user, role, None, None)
            .await
            .unwrap_or_else(|e| panic!("token for {user}: {e}"));
        self.tokens
            .lock()
            .unwrap()
            .insert(user.to_owned(), t.secret.clone());
        format!("Bearer {}", t.secret)
    }

    /// Send with headers; (status, content type, body text).
    pub async fn request(
        &self,
        method: &str,
        path: &str,
        headers: &[(&str, &str)],
        body: Option<&Value>,
    ) -> (StatusCode, String, String) {
        let mut b = Request::builder().method(method).uri(path);
        for (k, v) in headers {
            b = b.header(*k, *v);
        }
        let req = match body {
            Some(v) => b
                .header(header::CONTENT_TYPE, "application/json")
                .body(Body::from(v.to_string()))
                .unwrap(),
            None => b.body(Body::empty()).unwrap(),
        };
        self.send(req).await
    }

    /// POST as the admin account `user`; (status, JSON).
    pub async fn post_as(&self, user: &str, path: &str, body: &Value) -> (StatusCode, Value) {
        let (s, _, t) = self.as_user(user).request("POST", path, &[], Some(body)).await;
        (s, serde_json::from_str(&t).unwrap_or(Value::Null))
    }

    async fn send(&self, mut req: Request<Body>) -> (StatusCode, String, String) {
        if let Some(u) = &self.user
            && !req.headers().contains_key(header::AUTHORIZATION)
        {
            let v = self.bearer(u).await;
            req.headers_mut()
                .insert(header::AUTHORIZATION, v.parse().unwrap());
        }
        let (method, path) = (req.method().to_string(), req.uri().to_string());
        let resp = self.router.clone().oneshot(req).await.unwrap();
        let status = resp.status();
        let ct = resp
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_owned();
        let bytes = resp.into_body().collect().await.unwrap().to_bytes();
        let text = String::from_utf8(bytes.to_vec()).unwrap();
        if ct.contains("json") {
            let v: Value = serde_json::from_str(&text).unwrap();
            check_against_openapi(&method, &path, status, &ct, &v);
        }
        assert!(
            status != StatusCode::INTERNAL_SERVER_ERROR,
            "{method} {path} answered 500: {text}"
        );
        (status, ct, text)
    }

    pub async fn get(&self, path: &str) -> (StatusCode, Value) {
        let (s, _, t) = self.send(Request::get(path).body(Body::empty()).unwrap()).await;
        (s, serde_json::from_str(&t).unwrap_or(Value::Null))
    }

    pub async fn get_text(&self, path: &str) -> String {
        self.send(Request::get(path).body(Body::empty()).unwrap()).await.2
    }

    pub async fn post_json(&self, path: &str, body: &Value) -> (StatusCode, Value) {
        self.post_text(path, "application/json", &body.to_string()).await
    }

    pub async fn put_json(&self, path: &str, body: &Value) -> (StatusCode, Value) {
        let req = Request::put(path)
            .header(header::CONTENT_TYPE, "application/json")
            .body(Body::from(body.to_string()))
            .unwrap();
        let (s, _, t) = self.send(req).await;
        (s, serde_json::from_str(&t).unwrap_or(Value::Null))
    }

    /// A raw request through the router (headers and all), for tests of the response itself.
    pub async fn raw(&self, mut req: Request<Body>) -> axum::response::Response {
        if let Some(u) = &self.user
            && !req.headers().contains_key(header::AUTHORIZATION)
        {
            let v = self.bearer(u).await;
            req.headers_mut()
                .insert(header::AUTHORIZATION, v.parse().unwrap());
        }
        self.router.clone().oneshot(req).await.unwrap()
    }

    pub async fn post_text(&self, path: &str, content_type: &str, body: &str) -> (StatusCode, Value) {
        let req = Request::post(path)
            .header(header::CONTENT_TYPE, content_type)
            .body(Body::from(body.to_owned()))
            .unwrap();
        let (s, _, t) = self.send(req).await;
        (s, serde_json::from_str(&t).unwrap_or(Value::Null))
    }
}
