//! Accounts, their roles, bearer tokens and dashboard sessions.

use serde::Serialize;

use super::actor::OperatorName;
use super::{Epoch, Invalid};

/// What an account may do. Each role may do everything the roles before it may: a viewer reads;
/// an operator also writes satellites, formations and tracking, plans and drafts command plans;
/// an approver also approves and exports command plans (never its own: the two-person rule); an
/// admin also manages accounts and tokens.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Role {
    /// Reads.
    Viewer,
    /// Reads and writes; plans; drafts command plans.
    Operator,
    /// Also approves and exports command plans.
    Approver,
    /// Also manages accounts and tokens.
    Admin,
}

super::named_enum!(Role {
    Viewer => "viewer",
    Operator => "operator",
    Approver => "approver",
    Admin => "admin",
});

impl Role {
    /// Whether this role may do what `needed` may.
    #[must_use]
    pub fn allows(self, needed: Role) -> bool {
        self >= needed
    }
}

/// An account, as shown (never its password hash).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Account {
    /// Id.
    pub id: i64,
    /// Its name, as the audit log writes it.
    pub name: String,
    /// What it may do.
    pub role: Role,
    /// Whether it can sign in with a password (people) or only use tokens (services).
    pub has_password: bool,
    /// When it was created.
    pub created_at: Epoch,
    /// Who created it.
    pub created_by: String,
    /// When it last changed.
    pub updated_at: Epoch,
    /// When it was disabled (its tokens and sessions stop working), if it was.
    pub disabled_at: Option<Epoch>,
}

/// An account to create: a valid name, a role and, for a person, a password hash.
#[derive(Debug, Clone)]
pub struct NewAccount {
    /// The name.
    pub name: OperatorName,
    /// The role.
    pub role: Role,
    /// A PHC-format password hash (argon2id), or none for a service account.
    pub password_hash: Option<String>,
}

/// A change to an account: any of its role, its password hash, whether it is disabled.
#[derive(Debug, Clone, Default)]
pub struct AccountChange {
    /// A new role.
    pub role: Option<Role>,
    /// A new password hash.
    pub password_hash: Option<String>,
    /// Disable (true) or enable (false).
    pub disabled: Option<bool>,
}

/// A bearer token, as listed (never its secret).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ApiToken {
    /// Id.
    pub id: i64,
    /// The account it acts as.
    pub account_id: i64,
    /// That account's name.
    pub account: String,
    /// That account's role (the token's).
    pub role: Role,
    /// What the token is for.
    pub name: String,
    /// The first characters of the secret, to recognise it.
    pub prefix: String,
    /// When it was created.
    pub created_at: Epoch,
    /// Who created it.
    pub created_by: String,
    /// When it stops working by itself, if ever.
    pub expires_at: Option<Epoch>,
    /// When it was last used (to the minute).
    pub last_used_at: Option<Epoch>,
    /// When it was revoked, if it was.
    pub revoked_at: Option<Epoch>,
    /// Who revoked it.
    pub revoked_by: Option<String>,
}

/// A token to store: the account, a label, the secret's SHA-256 (hex) and its prefix.
#[derive(Debug, Clone)]
pub struct NewToken {
    /// The account it acts as.
    pub account_id: i64,
    /// What it is for.
    pub name: String,
    /// SHA-256 of the secret, lowercase hex.
    pub secret_sha256: String,
    /// The first characters of the secret.
    pub prefix: String,
    /// When it expires, if ever.
    pub expires_at: Option<Epoch>,
}

/// The account behind a credential, with what decides whether it still works.
#[derive(Debug, Clone, PartialEq)]
pub struct Credential {
    /// The account.
    pub account: Account,
    /// The token's id (tokens) or none (sessions).
    pub token_id: Option<i64>,
    /// When the credential stops working, if ever.
    pub expires_at: Option<Epoch>,
    /// When the token was revoked.
    pub revoked_at: Option<Epoch>,
    /// When the token was last used.
    pub last_used_at: Option<Epoch>,
}

/// An account with its password hash (for signing in).
#[derive(Debug, Clone)]
pub struct AccountSecret {
    /// The account.
    pub account: Account,
    /// Its PHC password hash, if it has one.
    pub password_hash: Option<String>,
}

/// A token label: 1 to 64 printable characters.
pub fn check_token_name(field: &str, raw: &str) -> Result<String, Invalid> {
    let name = raw.trim();
    if name.is_empty() || name.chars().count() > 64 {
        return Err(Invalid::new(field, "must be 1 to 64 characters"));
    }
    super::check_printable(field, name)?;
    Ok(name.to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_role_allows_what_the_roles_before_it_allow() {
        assert!(Role::Admin.allows(Role::Approver));
        assert!(Role::Approver.allows(Role::Operator));
        assert!(Role::Operator.allows(Role::Viewer));
        assert!(!Role::Operator.allows(Role::Approver));
        assert!(!Role::Viewer.allows(Role::Operator));
        assert_eq!("approver".parse::<Role>().ok(), Some(Role::Approver));
        assert!("root".parse::<Role>().is_err());
    }
}
