//! Accounts, bearer tokens and sessions: their own trait (a supertrait of [`super::Storage`]),
//! written once for both backends by [`impl_account_store`], expanded in `sql.rs` beside the
//! rest. Secrets are never stored: tokens and sessions by the SHA-256 of their secret, passwords
//! as argon2id PHC strings made by `ops::accounts`.

use async_trait::async_trait;

use super::StoreError;
use crate::model::Epoch;
use crate::model::account::{
    Account, AccountChange, AccountSecret, ApiToken, Credential, NewAccount, NewToken, Role,
};

/// Accounts, tokens and sessions.
#[async_trait]
pub trait AccountStore: Send + Sync {
    /// Store an account (audited as `actor`); a name taken in any letter case is a conflict.
    async fn create_account(&self, a: &NewAccount, at: Epoch, actor: &str) -> Result<Account, StoreError>;
    /// Every account, by id.
    async fn list_accounts(&self) -> Result<Vec<Account>, StoreError>;
    /// One account.
    async fn get_account(&self, id: i64) -> Result<Option<Account>, StoreError>;
    /// An account and its password hash, by its lowercase name.
    async fn account_secret(&self, name_key: &str) -> Result<Option<AccountSecret>, StoreError>;
    /// Change an account (audited). Disabling it or changing its password ends its sessions;
    /// demoting or disabling the last enabled admin is refused.
    async fn update_account(
        &self,
        id: i64,
        c: &AccountChange,
        at: Epoch,
        actor: &str,
    ) -> Result<Account, StoreError>;
    /// How many enabled admins there are.
    async fn count_admins(&self) -> Result<i64, StoreError>;
    /// Store a token (audited on its account).
    async fn create_token(&self, t: &NewToken, at: Epoch, actor: &str) -> Result<ApiToken, StoreError>;
    /// Every token, by id.
    async fn list_tokens(&self) -> Result<Vec<ApiToken>, StoreError>;
    /// Revoke a token (audited); one already revoked is refused.
    async fn revoke_token(&self, id: i64, at: Epoch, actor: &str) -> Result<ApiToken, StoreError>;
    /// The account a token's secret hash stands for.
    async fn token_credential(&self, secret_sha256: &str) -> Result<Option<Credential>, StoreError>;
    /// Note that a token was used.
    async fn touch_token(&self, id: i64, at: Epoch) -> Result<(), StoreError>;
    /// Store a session of `account` until `expires_at` (audited as the account's; the expired
    /// ones are dropped).
    async fn create_session(
        &self,
        secret_sha256: &str,
        account: &Account,
        at: Epoch,
        expires_at: Epoch,
    ) -> Result<(), StoreError>;
    /// The account a session's secret hash stands for.
    async fn session_credential(&self, secret_sha256: &str) -> Result<Option<Credential>, StoreError>;
    /// End a session (audited as its account's); false when there was none.
    async fn delete_session(&self, secret_sha256: &str, at: Epoch) -> Result<bool, StoreError>;
}

/// The columns of an account joined as `a`.
pub(super) const ACCOUNT_COLS: &str =
    "a.id, a.name, a.role, a.password_hash, a.created_at_us, a.created_by, a.updated_at_us, a.disabled_at_us";

/// The columns of a token joined as `t` with its account as `a`.
pub(super) const TOKEN_COLS: &str = "t.id, t.account_id, a.name AS account, a.role, t.name AS token_name, t.prefix, \
     t.created_at_us, t.created_by, t.expires_at_us, t.last_used_at_us, t.revoked_at_us, t.revoked_by";

/// `accounts`.
#[derive(Debug, sqlx::FromRow)]
pub(super) struct AccountRow {
    id: i64,
    name: String,
    role: String,
    password_hash: Option<String>,
    created_at_us: i64,
    created_by: String,
    updated_at_us: i64,
    disabled_at_us: Option<i64>,
}

impl AccountRow {
    pub(super) fn into_secret(self) -> Result<AccountSecret, StoreError> {
        let role: Role = self
            .role
            .parse()
            .map_err(|e| StoreError::Corrupt(format!("account role: {e}")))?;
        Ok(AccountSecret {
            account: Account {
                id: self.id,
                name: self.name,
                role,
                has_password: self.password_hash.is_some(),
                created_at: Epoch::from_unix_us(self.created_at_us),
                created_by: self.created_by,
                updated_at: Epoch::from_unix_us(self.updated_at_us),
                disabled_at: self.disabled_at_us.map(Epoch::from_unix_us),
            },
            password_hash: self.password_hash,
        })
    }
}

impl TryFrom<AccountRow> for Account {
    type Error = StoreError;
    fn try_from(r: AccountRow) -> Result<Self, StoreError> {
        Ok(r.into_secret()?.account)
    }
}

/// `api_tokens` joined with its account.
#[derive(Debug, sqlx::FromRow)]
pub(super) struct TokenRow {
    id: i64,
    account_id: i64,
    account: String,
    role: String,
    token_name: String,
    prefix: String,
    created_at_us: i64,
    created_by: String,
    expires_at_us: Option<i64>,
    last_used_at_us: Option<i64>,
    revoked_at_us: Option<i64>,
    revoked_by: Option<String>,
}

impl TryFrom<TokenRow> for ApiToken {
    type Error = StoreError;
    fn try_from(r: TokenRow) -> Result<Self, StoreError> {
        Ok(Self {
            id: r.id,
            account_id: r.account_id,
            account: r.account,
            role: r
                .role
                .parse()
                .map_err(|e| StoreError::Corrupt(format!("account role: {e}")))?,
            name: r.token_name,
            prefix: r.prefix,
            created_at: Epoch::from_unix_us(r.created_at_us),
            created_by: r.created_by,
            expires_at: r.expires_at_us.map(Epoch::from_unix_us),
            last_used_at: r.last_used_at_us.map(Epoch::from_unix_us),
            revoked_at: r.revoked_at_us.map(Epoch::from_unix_us),
            revoked_by: r.revoked_by,
        })
    }
}

/// An account with a credential's own columns (`cred_id`, `cred_expires_us`, `cred_revoked_us`,
/// `cred_used_us`).
#[derive(Debug, sqlx::FromRow)]
pub(super) struct CredentialRow {
    #[sqlx(flatten)]
    account: AccountRow,
    cred_id: Option<i64>,
    cred_expires_us: Option<i64>,
    cred_revoked_us: Option<i64>,
    cred_used_us: Option<i64>,
}

impl TryFrom<CredentialRow> for Credential {
    type Error = StoreError;
    fn try_from(r: CredentialRow) -> Result<Self, StoreError> {
        Ok(Self {
            account: r.account.try_into()?,
            token_id: r.cred_id,
            expires_at: r.cred_expires_us.map(Epoch::from_unix_us),
            revoked_at: r.cred_revoked_us.map(Epoch::from_unix_us),
            last_used_at: r.cred_used_us.map(Epoch::from_unix_us),
        })
    }
}

/// What the audit log keeps of an account: never its password hash.
pub(super) fn account_fields(a: &Account, password_changed: bool) -> serde_json::Value {
    let mut v = serde_json::json!({
        "name": a.name,
        "role": a.role,
        "has_password": a.has_password,
        "disabled": a.disabled_at.is_some(),
    });
    if password_changed {
        v["password_changed"] = serde_json::Value::Bool(true);
    }
    v
}

/// `AccountStore` for a backend: the store type, its database, its SQL rewriter and how it
/// begins a write transaction. Expanded in `sql.rs`, where `audit_in` and `us` live.
macro_rules! impl_account_store {
    ($store:ty, $db:ty, $sql:ident, $begin_write:literal) => {
        impl $store {
            async fn account_in(
                tx: &mut sqlx::Transaction<'_, $db>,
                id: i64,
            ) -> Result<Option<Account>, StoreError> {
                let sql = $sql(&format!("SELECT {ACCOUNT_COLS} FROM accounts a WHERE a.id = $1"));
                let row: Option<AccountRow> = sqlx::query_as(&sql).bind(id).fetch_optional(&mut **tx).await?;
                row.map(Account::try_from).transpose()
            }

            async fn token_in(tx: &mut sqlx::Transaction<'_, $db>, id: i64) -> Result<Option<ApiToken>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {TOKEN_COLS} FROM api_tokens t JOIN accounts a ON a.id = t.account_id WHERE t.id = $1"
                ));
                let row: Option<TokenRow> = sqlx::query_as(&sql).bind(id).fetch_optional(&mut **tx).await?;
                row.map(ApiToken::try_from).transpose()
            }
        }

        #[async_trait]
        impl AccountStore for $store {
            async fn create_account(&self, a: &NewAccount, at: Epoch, actor: &str) -> Result<Account, StoreError> {
                let mut tx = self.pool.begin_with($begin_write).await?;
                let sql = $sql(
                    "INSERT INTO accounts (name, name_key, role, password_hash, created_at_us, created_by, updated_at_us) \
                     VALUES ($1, $2, $3, $4, $5, $6, $5) RETURNING id",
                );
                let id: i64 = sqlx::query_scalar(&sql)
                    .bind(a.name.as_str())
                    .bind(a.name.key())
                    .bind(a.role.as_str())
                    .bind(a.password_hash.as_deref())
                    .bind(us(&at))
                    .bind(actor)
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| map_write(e, &format!("an account named {:?}", a.name.as_str())))?;
                let account = Self::account_in(&mut tx, id)
                    .await?
                    .ok_or_else(|| StoreError::Corrupt("account vanished in its own transaction".into()))?;
                let audit = changed(
                    actor,
                    SubjectKind::Account,
                    id,
                    AuditAction::AccountCreate,
                    None,
                    &account_fields(&account, false),
                )?;
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(account)
            }

            async fn list_accounts(&self) -> Result<Vec<Account>, StoreError> {
                let sql = format!("SELECT {ACCOUNT_COLS} FROM accounts a ORDER BY a.id");
                let rows: Vec<AccountRow> = sqlx::query_as(&sql).fetch_all(&self.pool).await?;
                convert(rows)
            }

            async fn get_account(&self, id: i64) -> Result<Option<Account>, StoreError> {
                let sql = $sql(&format!("SELECT {ACCOUNT_COLS} FROM accounts a WHERE a.id = $1"));
                let row: Option<AccountRow> = sqlx::query_as(&sql).bind(id).fetch_optional(&self.pool).await?;
                row.map(Account::try_from).transpose()
            }

            async fn account_secret(&self, name_key: &str) -> Result<Option<AccountSecret>, StoreError> {
                let sql = $sql(&format!("SELECT {ACCOUNT_COLS} FROM accounts a WHERE a.name_key = $1"));
                let row: Option<AccountRow> =
                    sqlx::query_as(&sql).bind(name_key).fetch_optional(&self.pool).await?;
                row.map(AccountRow::into_secret).transpose()
            }

            async fn update_account(&self, id: i64, c: &AccountChange, at: Epoch, actor: &str) -> Result<Account, StoreError> {
                let mut tx = self.pool.begin_with($begin_write).await?;
                let before = Self::account_in(&mut tx, id)
                    .await?
                    .ok_or_else(|| StoreError::NotFound(format!("account {id} does not exist")))?;
                let role = c.role.unwrap_or(before.role);
                let disabled = c.disabled.unwrap_or(before.disabled_at.is_some());
                let was_admin = before.role == Role::Admin && before.disabled_at.is_none();
                if was_admin && (role != Role::Admin || disabled) {
                    let others: i64 = sqlx::query_scalar(&$sql(
                        "SELECT COUNT(*) FROM accounts WHERE role = 'admin' AND disabled_at_us IS NULL AND id <> $1",
                    ))
                    .bind(id)
                    .fetch_one(&mut *tx)
                    .await?;
                    if others == 0 {
                        return Err(StoreError::Rejected(
                            "this is the last enabled admin: make another admin first".into(),
                        ));
                    }
                }
                let disabled_at_us = match (disabled, before.disabled_at) {
                    (false, _) => None,
                    (true, Some(t)) => Some(us(&t)),
                    (true, None) => Some(us(&at)),
                };
                let sql = $sql(
                    "UPDATE accounts SET role = $1, password_hash = COALESCE($2, password_hash), \
                     disabled_at_us = $3, updated_at_us = $4 WHERE id = $5",
                );
                sqlx::query(&sql)
                    .bind(role.as_str())
                    .bind(c.password_hash.as_deref())
                    .bind(disabled_at_us)
                    .bind(us(&at))
                    .bind(id)
                    .execute(&mut *tx)
                    .await?;
                if disabled || c.password_hash.is_some() {
                    sqlx::query(&$sql("DELETE FROM sessions WHERE account_id = $1"))
                        .bind(id)
                        .execute(&mut *tx)
                        .await?;
                }
                let after = Self::account_in(&mut tx, id)
                    .await?
                    .ok_or_else(|| StoreError::Corrupt("account vanished in its own transaction".into()))?;
                let audit = changed(
                    actor,
                    SubjectKind::Account,
                    id,
                    AuditAction::AccountUpdate,
                    Some(&account_fields(&before, false)),
                    &account_fields(&after, c.password_hash.is_some()),
                )?;
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(after)
            }

            async fn count_admins(&self) -> Result<i64, StoreError> {
                let n: i64 = sqlx::query_scalar(
                    "SELECT COUNT(*) FROM accounts WHERE role = 'admin' AND disabled_at_us IS NULL",
                )
                .fetch_one(&self.pool)
                .await?;
                Ok(n)
            }

            async fn create_token(&self, t: &NewToken, at: Epoch, actor: &str) -> Result<ApiToken, StoreError> {
                let mut tx = self.pool.begin_with($begin_write).await?;
                let sql = $sql(
                    "INSERT INTO api_tokens (account_id, name, secret_sha256, prefix, created_at_us, created_by, expires_at_us) \
                     VALUES ($1, $2, $3, $4, $5, $6, $7) RETURNING id",
                );
                let id: i64 = sqlx::query_scalar(&sql)
                    .bind(t.account_id)
                    .bind(&t.name)
                    .bind(&t.secret_sha256)
                    .bind(&t.prefix)
                    .bind(us(&at))
                    .bind(actor)
                    .bind(t.expires_at.as_ref().map(us))
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| match &e {
                        sqlx::Error::Database(d) if d.is_foreign_key_violation() => {
                            StoreError::NotFound(format!("account {} does not exist", t.account_id))
                        }
                        _ => map_write(e, "this token"),
                    })?;
                let token = Self::token_in(&mut tx, id)
                    .await?
                    .ok_or_else(|| StoreError::Corrupt("token vanished in its own transaction".into()))?;
                let audit = NewAudit {
                    actor: actor.to_owned(),
                    subject_kind: SubjectKind::Account,
                    subject_id: t.account_id,
                    detail: AuditDetail::Token {
                        token_id: id,
                        name: token.name.clone(),
                        prefix: token.prefix.clone(),
                        revoked: false,
                    },
                };
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(token)
            }

            async fn list_tokens(&self) -> Result<Vec<ApiToken>, StoreError> {
                let sql = format!("SELECT {TOKEN_COLS} FROM api_tokens t JOIN accounts a ON a.id = t.account_id ORDER BY t.id");
                let rows: Vec<TokenRow> = sqlx::query_as(&sql).fetch_all(&self.pool).await?;
                convert(rows)
            }

            async fn revoke_token(&self, id: i64, at: Epoch, actor: &str) -> Result<ApiToken, StoreError> {
                let mut tx = self.pool.begin_with($begin_write).await?;
                let before = Self::token_in(&mut tx, id)
                    .await?
                    .ok_or_else(|| StoreError::NotFound(format!("token {id} does not exist")))?;
                if before.revoked_at.is_some() {
                    return Err(StoreError::Rejected(format!("token {id} is already revoked")));
                }
                sqlx::query(&$sql("UPDATE api_tokens SET revoked_at_us = $1, revoked_by = $2 WHERE id = $3"))
                    .bind(us(&at))
                    .bind(actor)
                    .bind(id)
                    .execute(&mut *tx)
                    .await?;
                let audit = NewAudit {
                    actor: actor.to_owned(),
                    subject_kind: SubjectKind::Account,
                    subject_id: before.account_id,
                    detail: AuditDetail::Token {
                        token_id: id,
                        name: before.name.clone(),
                        prefix: before.prefix.clone(),
                        revoked: true,
                    },
                };
                Self::audit_in(&mut tx, &audit, &at).await?;
                let after = Self::token_in(&mut tx, id)
                    .await?
                    .ok_or_else(|| StoreError::Corrupt("token vanished in its own transaction".into()))?;
                tx.commit().await?;
                Ok(after)
            }

            async fn token_credential(&self, secret_sha256: &str) -> Result<Option<Credential>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {ACCOUNT_COLS}, t.id AS cred_id, t.expires_at_us AS cred_expires_us, \
                     t.revoked_at_us AS cred_revoked_us, t.last_used_at_us AS cred_used_us \
                     FROM api_tokens t JOIN accounts a ON a.id = t.account_id WHERE t.secret_sha256 = $1"
                ));
                let row: Option<CredentialRow> =
                    sqlx::query_as(&sql).bind(secret_sha256).fetch_optional(&self.pool).await?;
                row.map(Credential::try_from).transpose()
            }

            async fn touch_token(&self, id: i64, at: Epoch) -> Result<(), StoreError> {
                sqlx::query(&$sql("UPDATE api_tokens SET last_used_at_us = $1 WHERE id = $2"))
                    .bind(us(&at))
                    .bind(id)
                    .execute(&self.pool)
                    .await?;
                Ok(())
            }

            async fn create_session(
                &self,
                secret_sha256: &str,
                account: &Account,
                at: Epoch,
                expires_at: Epoch,
            ) -> Result<(), StoreError> {
                let mut tx = self.pool.begin_with($begin_write).await?;
                sqlx::query(&$sql("DELETE FROM sessions WHERE expires_at_us < $1"))
                    .bind(us(&at))
                    .execute(&mut *tx)
                    .await?;
                sqlx::query(&$sql(
                    "INSERT INTO sessions (secret_sha256, account_id, created_at_us, expires_at_us) VALUES ($1, $2, $3, $4)",
                ))
                .bind(secret_sha256)
                .bind(account.id)
                .bind(us(&at))
                .bind(us(&expires_at))
                .execute(&mut *tx)
                .await
                .map_err(|e| match &e {
                    sqlx::Error::Database(d) if d.is_foreign_key_violation() => {
                        StoreError::NotFound(format!("account {} does not exist", account.id))
                    }
                    _ => map_write(e, "this session"),
                })?;
                let audit = NewAudit {
                    actor: account.name.clone(),
                    subject_kind: SubjectKind::Account,
                    subject_id: account.id,
                    detail: AuditDetail::Session { expires_at, closed: false },
                };
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(())
            }

            async fn session_credential(&self, secret_sha256: &str) -> Result<Option<Credential>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {ACCOUNT_COLS}, CAST(NULL AS BIGINT) AS cred_id, s.expires_at_us AS cred_expires_us, \
                     CAST(NULL AS BIGINT) AS cred_revoked_us, CAST(NULL AS BIGINT) AS cred_used_us \
                     FROM sessions s JOIN accounts a ON a.id = s.account_id WHERE s.secret_sha256 = $1"
                ));
                let row: Option<CredentialRow> =
                    sqlx::query_as(&sql).bind(secret_sha256).fetch_optional(&self.pool).await?;
                row.map(Credential::try_from).transpose()
            }

            async fn delete_session(&self, secret_sha256: &str, at: Epoch) -> Result<bool, StoreError> {
                let mut tx = self.pool.begin_with($begin_write).await?;
                let sql = $sql(
                    "SELECT s.account_id, s.expires_at_us, a.name FROM sessions s JOIN accounts a ON a.id = s.account_id \
                     WHERE s.secret_sha256 = $1",
                );
                let row: Option<(i64, i64, String)> =
                    sqlx::query_as(&sql).bind(secret_sha256).fetch_optional(&mut *tx).await?;
                let Some((account_id, expires_at_us, name)) = row else {
                    return Ok(false);
                };
                sqlx::query(&$sql("DELETE FROM sessions WHERE secret_sha256 = $1"))
                    .bind(secret_sha256)
                    .execute(&mut *tx)
                    .await?;
                let audit = NewAudit {
                    actor: name,
                    subject_kind: SubjectKind::Account,
                    subject_id: account_id,
                    detail: AuditDetail::Session { expires_at: Epoch::from_unix_us(expires_at_us), closed: true },
                };
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(true)
            }
        }
    };
}

pub(super) use impl_account_store;
