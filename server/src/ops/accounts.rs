//! Accounts, bearer tokens and sessions, and who a credential stands for.
//!
//! Passwords are kept as argon2id PHC strings (RFC 9106's second recommended option, the
//! `argon2` crate's defaults: 19 MiB, 2 passes), hashed and checked off the async runtime. Token
//! and session secrets are 256 bits from the OS (getrandom) and kept only as their SHA-256:
//! unlike passwords they cannot be guessed, so a slow hash adds nothing but latency.

use std::fmt::Write as _;

use argon2::Argon2;
use argon2::password_hash::{PasswordHash, PasswordHasher, PasswordVerifier, SaltString};
use sha2::{Digest, Sha256};

use super::{Context, OpsError};
use crate::model::Epoch;
use crate::model::account::{
    Account, AccountChange, ApiToken, Credential, NewAccount, NewToken, Role, check_token_name,
};
use crate::model::actor::{Actor, OperatorName};

/// What a token's secret starts with, so a leaked one is recognisable (secret scanners, logs).
pub const TOKEN_PREFIX: &str = "dft_";

/// Shortest password accepted (NIST SP 800-63B asks at least 8; operators of spacecraft, 12).
pub const MIN_PASSWORD_CHARS: usize = 12;

/// Longest password accepted (argon2 hashes any length; this bounds the work of one request).
pub const MAX_PASSWORD_CHARS: usize = 1024;

/// How a request proved who it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Via {
    /// A bearer token (its id).
    Token(i64),
    /// The dashboard's session cookie.
    Session,
    /// The identity header of a trusted reverse proxy.
    Proxy,
}

/// The account a request acts as.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Principal {
    /// Its id.
    pub account_id: i64,
    /// Its name (what the audit log writes).
    pub name: OperatorName,
    /// What it may do.
    pub role: Role,
    /// How it signed in.
    pub via: Via,
}

impl Principal {
    /// The actor its writes are recorded as.
    #[must_use]
    pub fn actor(&self) -> Actor {
        Actor::Operator(self.name.clone())
    }

    /// This principal, or 403 when its role is below `needed`.
    pub fn require(&self, needed: Role) -> Result<&Self, OpsError> {
        if self.role.allows(needed) {
            Ok(self)
        } else {
            Err(OpsError::Forbidden(format!(
                "this needs the {needed} role; {} is {}",
                self.name.as_str(),
                self.role
            )))
        }
    }
}

/// A password as given: checked for length and printable characters, never logged.
#[derive(Clone)]
pub struct Password(String);

impl std::fmt::Debug for Password {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Password(***)")
    }
}

impl Password {
    /// Check a new password (`field` names where it came from).
    pub fn new(field: &str, raw: String) -> Result<Self, OpsError> {
        let n = raw.chars().count();
        if !(MIN_PASSWORD_CHARS..=MAX_PASSWORD_CHARS).contains(&n) {
            return Err(OpsError::invalid(
                field,
                format!("must be {MIN_PASSWORD_CHARS} to {MAX_PASSWORD_CHARS} characters"),
            ));
        }
        crate::model::check_printable(field, &raw)?;
        Ok(Self(raw))
    }

    /// A password given to sign in: only bounded (a wrong one is just wrong).
    fn attempt(raw: String) -> Self {
        Self(raw.chars().take(MAX_PASSWORD_CHARS).collect())
    }
}

/// Hash a password (argon2id, a fresh salt), off the async runtime.
async fn hash_password(p: Password) -> Result<String, OpsError> {
    tokio::task::spawn_blocking(move || {
        let mut salt = [0u8; 16];
        getrandom::getrandom(&mut salt).map_err(|e| OpsError::Internal(format!("random source: {e}")))?;
        let salt = SaltString::encode_b64(&salt).map_err(|e| OpsError::Internal(format!("salt: {e}")))?;
        Argon2::default()
            .hash_password(p.0.as_bytes(), &salt)
            .map(|h| h.to_string())
            .map_err(|e| OpsError::Internal(format!("password hash: {e}")))
    })
    .await
    .map_err(|e| OpsError::Internal(format!("password hash task: {e}")))?
}

/// A hash to check against when the account does not exist, so that a wrong name costs the same
/// time as a wrong password (no telling which names exist).
fn decoy_hash() -> Option<&'static str> {
    static DECOY: std::sync::OnceLock<Option<String>> = std::sync::OnceLock::new();
    DECOY
        .get_or_init(|| {
            let salt = SaltString::encode_b64(b"dragfleet-decoy!").ok()?;
            Argon2::default()
                .hash_password(b"not a password anyone has", &salt)
                .ok()
                .map(|h| h.to_string())
        })
        .as_deref()
}

/// Check a password against a PHC hash, off the async runtime.
async fn verify_password(p: Password, hash: Option<String>) -> Result<bool, OpsError> {
    tokio::task::spawn_blocking(move || {
        let (hash, real) = match (&hash, decoy_hash()) {
            (Some(h), _) => (h.as_str(), true),
            (None, Some(d)) => (d, false),
            (None, None) => return Ok(false),
        };
        let parsed =
            PasswordHash::new(hash).map_err(|e| OpsError::Internal(format!("stored password hash: {e}")))?;
        let ok = Argon2::default().verify_password(p.0.as_bytes(), &parsed).is_ok();
        Ok(ok && real)
    })
    .await
    .map_err(|e| OpsError::Internal(format!("password check task: {e}")))?
}

/// 256 random bits as lowercase hex.
fn secret() -> Result<String, OpsError> {
    let mut bytes = [0u8; 32];
    getrandom::getrandom(&mut bytes).map_err(|e| OpsError::Internal(format!("random source: {e}")))?;
    Ok(hex(&bytes))
}

fn hex(bytes: &[u8]) -> String {
    let mut s = String::with_capacity(bytes.len() * 2);
    for b in bytes {
        let _ = write!(s, "{b:02x}");
    }
    s
}

/// The SHA-256 (hex) a secret is stored and looked up by.
#[must_use]
pub fn secret_digest(secret: &str) -> String {
    hex(&Sha256::digest(secret.as_bytes()))
}

/// Create an account: a person (with a password) or a service account (tokens only).
pub async fn create_account(
    ctx: &Context,
    actor: &Actor,
    name: &str,
    role: Role,
    password: Option<Password>,
) -> Result<Account, OpsError> {
    let name = OperatorName::parse("name", name)?;
    let password_hash = match password {
        Some(p) => Some(hash_password(p).await?),
        None => None,
    };
    let new = NewAccount {
        name,
        role,
        password_hash,
    };
    Ok(ctx.store.create_account(&new, ctx.now(), actor.as_str()).await?)
}

/// Every account.
pub async fn list_accounts(ctx: &Context) -> Result<Vec<Account>, OpsError> {
    Ok(ctx.store.list_accounts().await?)
}

/// One account.
pub async fn get_account(ctx: &Context, id: i64) -> Result<Account, OpsError> {
    ctx.store
        .get_account(id)
        .await?
        .ok_or_else(|| OpsError::NotFound(format!("account {id} does not exist")))
}

/// Change an account's role, password or state.
pub async fn update_account(
    ctx: &Context,
    actor: &Actor,
    id: i64,
    role: Option<Role>,
    password: Option<Password>,
    disabled: Option<bool>,
) -> Result<Account, OpsError> {
    let password_hash = match password {
        Some(p) => Some(hash_password(p).await?),
        None => None,
    };
    let change = AccountChange {
        role,
        password_hash,
        disabled,
    };
    Ok(ctx
        .store
        .update_account(id, &change, ctx.now(), actor.as_str())
        .await?)
}

/// Change one's own password, proving the current one.
pub async fn change_own_password(
    ctx: &Context,
    who: &Principal,
    current: String,
    new: Password,
) -> Result<Account, OpsError> {
    let secret = ctx
        .store
        .account_secret(&who.name.key())
        .await?
        .ok_or_else(|| OpsError::Unauthenticated("the account no longer exists".into()))?;
    if !verify_password(Password::attempt(current), secret.password_hash).await? {
        return Err(OpsError::invalid(
            "current_password",
            "is not this account's password",
        ));
    }
    update_account(ctx, &who.actor(), who.account_id, None, Some(new), None).await
}

/// A token just issued: its listing and, this once, its secret.
#[derive(Debug, Clone)]
pub struct IssuedToken {
    /// The token as listed.
    pub token: ApiToken,
    /// The secret, shown once.
    pub secret: String,
}

/// Issue a bearer token for the account `account` (created as a service account with `role`
/// when there is none), labelled `label` (default: the account's name), expiring after
/// `expires_in_days` if given.
pub async fn create_token(
    ctx: &Context,
    actor: &Actor,
    account: &str,
    role: Option<Role>,
    label: Option<&str>,
    expires_in_days: Option<f64>,
) -> Result<IssuedToken, OpsError> {
    let name = OperatorName::parse("account", account)?;
    let label = check_token_name("name", label.unwrap_or(name.as_str()))?;
    let expires_at = match expires_in_days {
        None => None,
        Some(d) if d.is_finite() && d > 0.0 && d <= 3650.0 => Some(ctx.now().plus_seconds(d * 86_400.0)),
        Some(_) => {
            return Err(OpsError::invalid(
                "expires_in_days",
                "must be more than 0 and at most 3650",
            ));
        }
    };
    let existing = ctx.store.account_secret(&name.key()).await?.map(|s| s.account);
    let account = match (existing, role) {
        (Some(a), Some(r)) if a.role != r => {
            return Err(OpsError::Conflict(format!(
                "account {} exists with the role {}, not {r}: change its role, or leave the role out",
                a.name, a.role
            )));
        }
        (Some(a), _) if a.disabled_at.is_some() => {
            return Err(OpsError::Conflict(format!("account {} is disabled", a.name)));
        }
        (Some(a), _) => a,
        (None, Some(r)) => create_account(ctx, actor, name.as_str(), r, None).await?,
        (None, None) => {
            return Err(OpsError::invalid(
                "role",
                format!(
                    "there is no account {}: give the role of the service account to create",
                    name.as_str()
                ),
            ));
        }
    };
    let secret = format!("{TOKEN_PREFIX}{}", secret()?);
    let token = NewToken {
        account_id: account.id,
        name: label,
        secret_sha256: secret_digest(&secret),
        prefix: secret.chars().take(TOKEN_PREFIX.len() + 8).collect(),
        expires_at,
    };
    let token = ctx.store.create_token(&token, ctx.now(), actor.as_str()).await?;
    Ok(IssuedToken { token, secret })
}

/// Every token (never their secrets).
pub async fn list_tokens(ctx: &Context) -> Result<Vec<ApiToken>, OpsError> {
    Ok(ctx.store.list_tokens().await?)
}

/// Revoke a token.
pub async fn revoke_token(ctx: &Context, actor: &Actor, id: i64) -> Result<ApiToken, OpsError> {
    Ok(ctx.store.revoke_token(id, ctx.now(), actor.as_str()).await?)
}

/// Why a credential was not accepted (the same words for every cause a guesser could learn
/// from).
const BAD_CREDENTIAL: &str =
    "the credential is not valid (unknown, revoked, expired, or its account is disabled)";

fn principal(c: Credential, via: Via, now: Epoch) -> Result<Principal, OpsError> {
    let usable =
        c.account.disabled_at.is_none() && c.revoked_at.is_none() && c.expires_at.is_none_or(|t| t > now);
    if !usable {
        return Err(OpsError::Unauthenticated(BAD_CREDENTIAL.into()));
    }
    let name = OperatorName::parse("account", &c.account.name)
        .map_err(|e| OpsError::Internal(format!("stored account name: {e}")))?;
    Ok(Principal {
        account_id: c.account.id,
        name,
        role: c.account.role,
        via,
    })
}

/// The account a bearer token stands for.
pub async fn authenticate_token(ctx: &Context, secret: &str) -> Result<Principal, OpsError> {
    let now = ctx.now();
    let cred = ctx
        .store
        .token_credential(&secret_digest(secret))
        .await?
        .ok_or_else(|| OpsError::Unauthenticated(BAD_CREDENTIAL.into()))?;
    let id = cred.token_id;
    // Last use is kept to the minute: one write a minute per token, not one per request.
    let stale = cred.last_used_at.is_none_or(|t| now.seconds_since(&t) >= 60.0);
    let p = principal(cred, Via::Token(id.unwrap_or_default()), now)?;
    if let (Some(id), true) = (id, stale) {
        ctx.store.touch_token(id, now).await?;
    }
    Ok(p)
}

/// The account a session cookie stands for.
pub async fn authenticate_session(ctx: &Context, secret: &str) -> Result<Principal, OpsError> {
    let cred = ctx
        .store
        .session_credential(&secret_digest(secret))
        .await?
        .ok_or_else(|| OpsError::Unauthenticated("the session has ended: sign in again".into()))?;
    principal(cred, Via::Session, ctx.now())
        .map_err(|_| OpsError::Unauthenticated("the session has ended: sign in again".into()))
}

/// The account a trusted proxy names (it must exist and be enabled: the proxy says who, the
/// account says what they may do).
pub async fn authenticate_proxy_user(ctx: &Context, name: &str) -> Result<Principal, OpsError> {
    let key = OperatorName::parse("identity header", name)
        .map_err(|_| OpsError::Unauthenticated(BAD_CREDENTIAL.into()))?
        .key();
    let account = ctx
        .store
        .account_secret(&key)
        .await?
        .ok_or_else(|| OpsError::Unauthenticated(format!("the proxy's user {name:?} has no account here")))?
        .account;
    let cred = Credential {
        account,
        token_id: None,
        expires_at: None,
        revoked_at: None,
        last_used_at: None,
    };
    principal(cred, Via::Proxy, ctx.now())
}

/// A session just opened: the account and the cookie's secret.
#[derive(Debug, Clone)]
pub struct Session {
    /// The account signed in.
    pub account: Account,
    /// The cookie's value.
    pub secret: String,
    /// When it ends.
    pub expires_at: Epoch,
}

/// Sign in with a name and password: a session lasting `ttl_s`.
pub async fn sign_in(ctx: &Context, name: &str, password: String, ttl_s: f64) -> Result<Session, OpsError> {
    let wrong = || OpsError::Unauthenticated("the name or the password is wrong".into());
    let secret = match OperatorName::parse("name", name) {
        Ok(n) => ctx.store.account_secret(&n.key()).await?,
        Err(_) => None,
    };
    let (account, hash) = match secret {
        Some(s) => (Some(s.account), s.password_hash),
        None => (None, None),
    };
    let ok = verify_password(Password::attempt(password), hash).await?;
    let account = account
        .filter(|a| ok && a.disabled_at.is_none())
        .ok_or_else(wrong)?;
    let now = ctx.now();
    let secret = self::secret()?;
    let expires_at = now.plus_seconds(ttl_s);
    ctx.store
        .create_session(&secret_digest(&secret), &account, now, expires_at)
        .await?;
    tracing::info!(account = %account.name, "signed in");
    Ok(Session {
        account,
        secret,
        expires_at,
    })
}

/// End a session (a cookie that names none, already ended or never valid, changes nothing).
pub async fn sign_out(ctx: &Context, secret: &str) -> Result<(), OpsError> {
    let ended = ctx
        .store
        .delete_session(&secret_digest(secret), ctx.now())
        .await?;
    if ended {
        tracing::info!("signed out");
    }
    Ok(())
}

/// Whether the database has no enabled admin yet (the service then says how to make one).
pub async fn needs_first_admin(ctx: &Context) -> Result<bool, OpsError> {
    Ok(ctx.store.count_admins().await? == 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn secrets_are_stored_by_their_sha256() {
        // FIPS 180-4 example: SHA-256("abc").
        assert_eq!(
            secret_digest("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }

    #[test]
    fn passwords_are_bounded_and_printable() {
        assert!(Password::new("password", "short".into()).is_err());
        assert!(Password::new("password", "a\u{0}bcdefghijklmn".into()).is_err());
        assert!(Password::new("password", "correct horse battery".into()).is_ok());
        assert_eq!(format!("{:?}", Password("secret".into())), "Password(***)");
    }
}
