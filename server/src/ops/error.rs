//! The one error of the operations: what went wrong in words an operator can act on, with the
//! offending field where there is one. `Internal` carries a cause for the log, never for a client.

use thiserror::Error;

use crate::model::{Invalid, UnknownName};
use crate::storage::StoreError;

/// Why an operation did not happen.
#[derive(Debug, Error)]
pub enum OpsError {
    /// A field of the request is invalid.
    #[error("{field}: {reason}")]
    Invalid {
        /// The field.
        field: String,
        /// Why, and what would be right.
        reason: String,
    },
    /// The request is well formed but the physics (or the data at hand) cannot do it: a target off
    /// the fundamental limit, a horizon too short, a satellite without tracking.
    #[error("{field}: {reason}")]
    Unprocessable {
        /// The field (or `tracking`, `formation`).
        field: String,
        /// Why, with the nearest feasible alternative where there is one.
        reason: String,
    },
    /// The thing does not exist.
    #[error("{0}")]
    NotFound(String),
    /// A unique value is taken, or the thing's state does not allow the change.
    #[error("{0}")]
    Conflict(String),
    /// The request carries no valid credential (no token, an expired session, a wrong password).
    #[error("{0}")]
    Unauthenticated(String),
    /// This actor may not do this (approving their own plan, say, or a role below the route's).
    #[error("{0}")]
    Forbidden(String),
    /// The planner is busy; retry shortly.
    #[error("{0}")]
    Busy(String),
    /// The work ran past the request's deadline and was stopped (nobody waits for it).
    #[error("{0}")]
    OutOfTime(String),
    /// Our fault; the cause is for the log.
    #[error("internal error: {0}")]
    Internal(String),
}

impl OpsError {
    /// An invalid field.
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self::Invalid {
            field: field.into(),
            reason: reason.into(),
        }
    }

    /// A request the physics or the data cannot serve.
    pub fn unprocessable(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self::Unprocessable {
            field: field.into(),
            reason: reason.into(),
        }
    }

    /// The message an operator may read (job records, CLI output): the reason, or for our own
    /// faults a fixed text, the cause going to the log.
    #[must_use]
    pub fn operator_message(&self) -> String {
        match self {
            Self::Internal(cause) => {
                tracing::error!(%cause, "internal error");
                "internal error; the cause is in the server's log".into()
            }
            other => other.to_string(),
        }
    }
}

impl From<Invalid> for OpsError {
    fn from(e: Invalid) -> Self {
        Self::Invalid {
            field: e.field,
            reason: e.reason,
        }
    }
}

impl From<StoreError> for OpsError {
    fn from(e: StoreError) -> Self {
        match e {
            StoreError::Conflict(d) | StoreError::Rejected(d) => Self::Conflict(d),
            StoreError::NotFound(d) => Self::NotFound(d),
            other => Self::Internal(other.to_string()),
        }
    }
}

impl From<UnknownName> for OpsError {
    fn from(e: UnknownName) -> Self {
        Self::Internal(e.to_string())
    }
}
