//! `account` and `token`: accounts and bearer tokens, from the machine that holds the database
//! (how the first admin is made, and how cron gets its token). Recorded in the audit log as
//! `cli`. A new database is created and migrated, as `serve` would.

use std::io::Read as _;

use clap::{Args, Subcommand};

use super::service::{DatabaseArgs, setup};
use super::{CliError, Exit};
use crate::model::account::Role;
use crate::model::actor::Actor;
use crate::ops::accounts::{self, Password};
use crate::ops::{Context, OpsError};
use crate::server::open_store;

#[derive(Debug, Subcommand)]
pub enum AccountCommand {
    /// Create an account: a person (--password-stdin) or a service account (tokens only).
    Create {
        /// Its name (letters, digits, '.', '_', '-', '@').
        #[arg(long)]
        name: String,
        /// viewer, operator, approver or admin.
        #[arg(long)]
        role: Role,
        /// Read the password from standard input (one line; at least 12 characters).
        #[arg(long)]
        password_stdin: bool,
        #[command(flatten)]
        database: DatabaseArgs,
    },
    /// List the accounts.
    List {
        #[command(flatten)]
        database: DatabaseArgs,
    },
    /// Change an account: its role, its password (--password-stdin), or disable / enable it.
    Set {
        /// The account's name.
        #[arg(long)]
        name: String,
        /// A new role.
        #[arg(long)]
        role: Option<Role>,
        /// Read a new password from standard input.
        #[arg(long)]
        password_stdin: bool,
        /// Disable the account (its sessions end, its tokens stop working).
        #[arg(long, conflicts_with = "enable")]
        disable: bool,
        /// Enable it again.
        #[arg(long)]
        enable: bool,
        #[command(flatten)]
        database: DatabaseArgs,
    },
}

#[derive(Debug, Subcommand)]
pub enum TokenCommand {
    /// Issue a bearer token for the account NAME (created as a service account with ROLE when
    /// there is none). Prints the secret alone on standard output: it is shown only this once.
    Create {
        /// The account the token acts as.
        #[arg(long)]
        name: String,
        /// Its role (needed when the account does not exist; must match when it does).
        #[arg(long)]
        role: Option<Role>,
        /// What the token is for (default: the account's name).
        #[arg(long)]
        label: Option<String>,
        /// Days until it stops working by itself (default: never).
        #[arg(long, value_name = "DAYS")]
        expires_in_days: Option<f64>,
        #[command(flatten)]
        database: DatabaseArgs,
    },
    /// List the tokens (never their secrets).
    List {
        #[command(flatten)]
        database: DatabaseArgs,
    },
    /// Revoke a token by its id.
    Revoke {
        /// The token's id (from `token list`).
        #[arg(long)]
        id: i64,
        #[command(flatten)]
        database: DatabaseArgs,
    },
}

#[derive(Debug, Args)]
pub struct AccountArgs {
    #[command(subcommand)]
    pub command: AccountCommand,
}

#[derive(Debug, Args)]
pub struct TokenArgs {
    #[command(subcommand)]
    pub command: TokenCommand,
}

fn failed(e: OpsError) -> CliError {
    let kind = match e {
        OpsError::Invalid { .. } => "invalid_input",
        OpsError::NotFound(_) => "not_found",
        OpsError::Conflict(_) | OpsError::Forbidden(_) => "conflict",
        _ => "failed",
    };
    CliError::new(kind, e.operator_message())
}

fn read_password() -> Result<Password, CliError> {
    let mut text = String::new();
    std::io::stdin()
        .take(4096)
        .read_to_string(&mut text)
        .map_err(|e| {
            CliError::new(
                "io_error",
                format!("cannot read the password from standard input: {e}"),
            )
        })?;
    let line = text.lines().next().unwrap_or("").to_owned();
    Password::new("--password-stdin", line).map_err(failed)
}

fn run<F, Fut>(d: &DatabaseArgs, f: F) -> Result<String, CliError>
where
    F: FnOnce(Context) -> Fut,
    Fut: Future<Output = Result<String, CliError>>,
{
    let (config, rt) = setup(d.config.as_deref(), false, None, d.database_url.as_deref())?;
    rt.block_on(async move {
        let store = open_store(&config.database_url).await?;
        f(Context::new(store)).await
    })
}

fn find(ctx_accounts: &[crate::model::account::Account], name: &str) -> Result<i64, CliError> {
    ctx_accounts
        .iter()
        .find(|a| a.name.eq_ignore_ascii_case(name))
        .map(|a| a.id)
        .ok_or_else(|| {
            CliError::new("not_found", format!("--name: there is no account {name:?}")).exit(Exit::Failed)
        })
}

/// `dragfleet account …`.
pub fn account(a: &AccountArgs) -> Result<String, CliError> {
    match &a.command {
        AccountCommand::Create {
            name,
            role,
            password_stdin,
            database,
        } => {
            let password = password_stdin.then(read_password).transpose()?;
            run(database, |ctx| async move {
                let acc = accounts::create_account(&ctx, &Actor::Cli, name, *role, password)
                    .await
                    .map_err(failed)?;
                Ok(format!(
                    "created account {} ({}){}\n",
                    acc.name,
                    acc.role,
                    if acc.has_password {
                        ", who can sign in to the dashboard"
                    } else {
                        ": a service account, for tokens (`dragfleet token create`)"
                    }
                ))
            })
        }
        AccountCommand::List { database } => run(database, |ctx| async move {
            let list = accounts::list_accounts(&ctx).await.map_err(failed)?;
            let mut out = String::from("id  name                             role      sign-in   state\n");
            for acc in list {
                out.push_str(&format!(
                    "{:<3} {:<32} {:<9} {:<9} {}\n",
                    acc.id,
                    acc.name,
                    acc.role.as_str(),
                    if acc.has_password { "password" } else { "tokens" },
                    if acc.disabled_at.is_some() {
                        "disabled"
                    } else {
                        "enabled"
                    }
                ));
            }
            Ok(out)
        }),
        AccountCommand::Set {
            name,
            role,
            password_stdin,
            disable,
            enable,
            database,
        } => {
            let password = password_stdin.then(read_password).transpose()?;
            let disabled = if *disable {
                Some(true)
            } else if *enable {
                Some(false)
            } else {
                None
            };
            if role.is_none() && password.is_none() && disabled.is_none() {
                return Err(CliError::new(
                    "invalid_input",
                    "nothing to change: give --role, --password-stdin, --disable or --enable",
                )
                .exit(Exit::Usage));
            }
            run(database, |ctx| async move {
                let id = find(&accounts::list_accounts(&ctx).await.map_err(failed)?, name)?;
                let acc = accounts::update_account(&ctx, &Actor::Cli, id, *role, password, disabled)
                    .await
                    .map_err(failed)?;
                Ok(format!(
                    "account {} is {} and {}\n",
                    acc.name,
                    acc.role,
                    if acc.disabled_at.is_some() {
                        "disabled"
                    } else {
                        "enabled"
                    }
                ))
            })
        }
    }
}

/// `dragfleet token …`.
pub fn token(a: &TokenArgs) -> Result<String, CliError> {
    match &a.command {
        TokenCommand::Create {
            name,
            role,
            label,
            expires_in_days,
            database,
        } => run(database, |ctx| async move {
            let t =
                accounts::create_token(&ctx, &Actor::Cli, name, *role, label.as_deref(), *expires_in_days)
                    .await
                    .map_err(failed)?;
            eprintln!(
                "token {} for {} ({}): shown once, store it now; send it as `Authorization: Bearer <token>`",
                t.token.id, t.token.account, t.token.role
            );
            Ok(format!("{}\n", t.secret))
        }),
        TokenCommand::List { database } => run(database, |ctx| async move {
            let list = accounts::list_tokens(&ctx).await.map_err(failed)?;
            let mut out = String::from(
                "id  account                  role      name                     prefix        state\n",
            );
            for t in list {
                let state = match (&t.revoked_at, &t.expires_at) {
                    (Some(at), _) => format!("revoked {at}"),
                    (None, Some(exp)) if *exp <= ctx.now() => format!("expired {exp}"),
                    (None, Some(exp)) => format!("until {exp}"),
                    (None, None) => "active".to_owned(),
                };
                out.push_str(&format!(
                    "{:<3} {:<24} {:<9} {:<24} {:<13} {state}\n",
                    t.id,
                    t.account,
                    t.role.as_str(),
                    t.name,
                    t.prefix
                ));
            }
            Ok(out)
        }),
        TokenCommand::Revoke { id, database } => run(database, |ctx| async move {
            let t = accounts::revoke_token(&ctx, &Actor::Cli, *id)
                .await
                .map_err(failed)?;
            Ok(format!("revoked token {} of {}\n", t.id, t.account))
        }),
    }
}
