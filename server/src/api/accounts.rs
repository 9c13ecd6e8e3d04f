//! `/api/v1/session` (signing in and out of the dashboard), `/api/v1/accounts` and
//! `/api/v1/tokens` (admins).

use axum::Json;
use axum::extract::{Path, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};

use super::ApiError;
use super::auth::{AuthOf, Caller, SESSION_COOKIE, secure_cookie};
use super::extract::{JsonBody, parse_id};
use crate::model::Epoch;
use crate::model::account::{Account, ApiToken, Role};
use crate::ops::Context;
use crate::ops::accounts::{self, Password, Via};

fn role_of(field: &str, raw: &str) -> Result<Role, ApiError> {
    raw.parse()
        .map_err(|_| ApiError::field(field, "must be one of viewer, operator, approver, admin"))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SignIn {
    name: String,
    password: String,
}

#[derive(Debug, Serialize)]
pub struct SessionView {
    account: Account,
    expires_at: Epoch,
}

fn session_cookie(value: &str, max_age_s: i64, secure: bool) -> Result<HeaderValue, ApiError> {
    let secure = if secure { "; Secure" } else { "" };
    HeaderValue::from_str(&format!(
        "{SESSION_COOKIE}={value}; Path=/; HttpOnly; SameSite=Strict; Max-Age={max_age_s}{secure}"
    ))
    .map_err(|e| ApiError::Ops(crate::ops::OpsError::Internal(format!("cookie: {e}"))))
}

/// `POST /api/v1/session`: sign in with a name and password; the session cookie is set.
pub async fn sign_in(
    State(ctx): State<Context>,
    AuthOf(auth, trusted): AuthOf,
    headers: HeaderMap,
    JsonBody(body): JsonBody<SignIn>,
) -> Result<Response, ApiError> {
    // A page elsewhere must not sign a browser in as someone else (login CSRF).
    if headers.contains_key(header::ORIGIN) && !super::auth::same_origin(&headers) {
        return Err(ApiError::CrossOrigin);
    }
    let ttl_s = auth.settings().session_ttl_s;
    let s = accounts::sign_in(&ctx, &body.name, body.password, ttl_s).await?;
    let cookie = session_cookie(&s.secret, ttl_s as i64, secure_cookie(&auth, &headers, trusted))?;
    let mut resp = (
        StatusCode::CREATED,
        Json(SessionView {
            account: s.account,
            expires_at: s.expires_at,
        }),
    )
        .into_response();
    resp.headers_mut().insert(header::SET_COOKIE, cookie);
    resp.headers_mut()
        .insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    Ok(resp)
}

#[derive(Debug, Serialize)]
pub struct WhoAmI {
    id: i64,
    name: String,
    role: Role,
    via: &'static str,
}

/// `GET /api/v1/session`: who the request is signed in as.
pub async fn whoami(caller: Caller) -> Json<WhoAmI> {
    let p = caller.0;
    Json(WhoAmI {
        id: p.account_id,
        name: p.name.as_str().to_owned(),
        role: p.role,
        via: match p.via {
            Via::Token(_) => "token",
            Via::Session => "session",
            Via::Proxy => "proxy",
        },
    })
}

/// `DELETE /api/v1/session`: sign out (the session ends on the server; the cookie is cleared).
pub async fn sign_out(
    State(ctx): State<Context>,
    AuthOf(auth, trusted): AuthOf,
    _caller: Caller,
    headers: HeaderMap,
) -> Result<Response, ApiError> {
    if let Some(secret) = super::auth::session_secret(&headers) {
        accounts::sign_out(&ctx, secret).await?;
    }
    let mut resp = StatusCode::NO_CONTENT.into_response();
    resp.headers_mut().insert(
        header::SET_COOKIE,
        session_cookie("", 0, secure_cookie(&auth, &headers, trusted))?,
    );
    Ok(resp)
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PasswordChange {
    current_password: String,
    new_password: String,
}

/// `POST /api/v1/session/password`: change one's own password (other sessions end).
pub async fn change_password(
    State(ctx): State<Context>,
    caller: Caller,
    JsonBody(body): JsonBody<PasswordChange>,
) -> Result<Json<Account>, ApiError> {
    let new = Password::new("new_password", body.new_password)?;
    Ok(Json(
        accounts::change_own_password(&ctx, &caller.0, body.current_password, new).await?,
    ))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AccountInput {
    name: String,
    role: String,
    password: Option<String>,
}

/// `POST /api/v1/accounts`.
pub async fn create(
    State(ctx): State<Context>,
    caller: Caller,
    JsonBody(body): JsonBody<AccountInput>,
) -> Result<(StatusCode, Json<Account>), ApiError> {
    let role = role_of("role", &body.role)?;
    let password = body.password.map(|p| Password::new("password", p)).transpose()?;
    let a = accounts::create_account(&ctx, &caller.actor(), &body.name, role, password).await?;
    Ok((StatusCode::CREATED, Json(a)))
}

/// `GET /api/v1/accounts`.
pub async fn list(State(ctx): State<Context>) -> Result<Json<Vec<Account>>, ApiError> {
    Ok(Json(accounts::list_accounts(&ctx).await?))
}

/// `GET /api/v1/accounts/{id}`.
pub async fn get_one(State(ctx): State<Context>, Path(id): Path<String>) -> Result<Json<Account>, ApiError> {
    let id = parse_id(&id, "account")?;
    Ok(Json(accounts::get_account(&ctx, id).await?))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AccountPatch {
    role: Option<String>,
    password: Option<String>,
    disabled: Option<bool>,
}

/// `PATCH /api/v1/accounts/{id}`: role, password, disabled.
pub async fn update(
    State(ctx): State<Context>,
    caller: Caller,
    Path(id): Path<String>,
    JsonBody(body): JsonBody<AccountPatch>,
) -> Result<Json<Account>, ApiError> {
    let id = parse_id(&id, "account")?;
    let role = body.role.as_deref().map(|r| role_of("role", r)).transpose()?;
    let password = body.password.map(|p| Password::new("password", p)).transpose()?;
    Ok(Json(
        accounts::update_account(&ctx, &caller.actor(), id, role, password, body.disabled).await?,
    ))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TokenInput {
    account: String,
    role: Option<String>,
    name: Option<String>,
    expires_in_days: Option<f64>,
}

#[derive(Debug, Serialize)]
pub struct IssuedToken {
    token: ApiToken,
    secret: String,
}

/// `POST /api/v1/tokens`: a bearer token for an account (a service account is created with
/// `role` when there is none); its secret is in this answer only.
pub async fn create_token(
    State(ctx): State<Context>,
    caller: Caller,
    JsonBody(body): JsonBody<TokenInput>,
) -> Result<Response, ApiError> {
    let role = body.role.as_deref().map(|r| role_of("role", r)).transpose()?;
    let t = accounts::create_token(
        &ctx,
        &caller.actor(),
        &body.account,
        role,
        body.name.as_deref(),
        body.expires_in_days,
    )
    .await?;
    let mut resp = (
        StatusCode::CREATED,
        Json(IssuedToken {
            token: t.token,
            secret: t.secret,
        }),
    )
        .into_response();
    resp.headers_mut()
        .insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    Ok(resp)
}

/// `GET /api/v1/tokens`.
pub async fn list_tokens(State(ctx): State<Context>) -> Result<Json<Vec<ApiToken>>, ApiError> {
    Ok(Json(accounts::list_tokens(&ctx).await?))
}

/// `POST /api/v1/tokens/{id}/revoke`.
pub async fn revoke_token(
    State(ctx): State<Context>,
    caller: Caller,
    Path(id): Path<String>,
) -> Result<Json<ApiToken>, ApiError> {
    let id = parse_id(&id, "token")?;
    Ok(Json(accounts::revoke_token(&ctx, &caller.actor(), id).await?))
}
