//! The audit log: who did what to which subject, when, with details.

use serde::Serialize;

use super::Epoch;
use super::command_plan::ExportFormat;
use super::drift::DriftFlag;
use super::job::JobKind;

/// What an audit entry is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SubjectKind {
    /// A command plan.
    CommandPlan,
    /// A plan.
    Plan,
    /// A formation.
    Formation,
    /// A satellite (its fields, or tracking received for it).
    Satellite,
    /// An account (its role, password, whether it is disabled, its tokens).
    Account,
}

super::named_enum!(SubjectKind {
    CommandPlan => "command_plan",
    Plan => "plan",
    Formation => "formation",
    Satellite => "satellite",
    Account => "account",
});

/// What was done.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AuditAction {
    /// A plan was stored.
    PlanCreate,
    /// A command plan draft was stored.
    CommandPlanCreate,
    /// A command plan was approved.
    CommandPlanApprove,
    /// A command plan was exported (uplinked).
    CommandPlanExport,
    /// A command plan was replaced: another was exported while it was on board, or approved
    /// while it was approved.
    CommandPlanReplace,
    /// The drift watch flagged a formation.
    FormationDrift,
    /// A job was queued by hand.
    JobQueue,
    /// A satellite was registered.
    SatelliteCreate,
    /// A satellite's fields changed.
    SatelliteUpdate,
    /// A formation was created.
    FormationCreate,
    /// A formation's fields changed.
    FormationUpdate,
    /// Tracking records were stored for a satellite.
    TrackingIngest,
    /// A tracking record was quarantined.
    TrackingQuarantine,
    /// A quarantined tracking record was released.
    TrackingRelease,
    /// An account was created.
    AccountCreate,
    /// An account's role, password or state changed.
    AccountUpdate,
    /// A bearer token was issued for an account.
    TokenCreate,
    /// A bearer token was revoked.
    TokenRevoke,
    /// A dashboard session was opened (signed in with a password).
    SessionOpen,
    /// A dashboard session was closed (signed out).
    SessionClose,
    /// An occurrence of an alarm was acknowledged by an operator.
    AlarmAcknowledge,
    /// A satellite's drag factor was estimated from its tracking and stored.
    DragEstimate,
}

super::named_enum!(AuditAction {
    PlanCreate => "plan.create",
    CommandPlanCreate => "command_plan.create",
    CommandPlanApprove => "command_plan.approve",
    CommandPlanExport => "command_plan.export",
    CommandPlanReplace => "command_plan.replace",
    FormationDrift => "formation.drift",
    JobQueue => "job.queue",
    SatelliteCreate => "satellite.create",
    SatelliteUpdate => "satellite.update",
    FormationCreate => "formation.create",
    FormationUpdate => "formation.update",
    TrackingIngest => "tracking.ingest",
    TrackingQuarantine => "tracking.quarantine",
    TrackingRelease => "tracking.release",
    AccountCreate => "account.create",
    AccountUpdate => "account.update",
    TokenCreate => "token.create",
    TokenRevoke => "token.revoke",
    SessionOpen => "session.open",
    SessionClose => "session.close",
    AlarmAcknowledge => "alarm.acknowledge",
    DragEstimate => "satellite.drag_estimate",
});

/// What was done, with its details as stored (each kind its own fields).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum AuditDetail {
    /// A plan was stored (by a job, when `job_id` is set).
    PlanCreated {
        /// Formation.
        formation_id: i64,
        /// The solver's status.
        status: String,
        /// The job that made it.
        job_id: Option<i64>,
    },
    /// A command plan draft was stored.
    CommandPlanCreated {
        /// Formation.
        formation_id: i64,
        /// The plan it quantizes.
        plan_id: i64,
        /// The job that made it.
        job_id: Option<i64>,
    },
    /// A command plan was approved.
    CommandPlanApproved {
        /// Formation.
        formation_id: i64,
        /// The plan it quantizes.
        plan_id: i64,
        /// Approved by the demo operator of `dragfleet demo` (a simulated sky), not by a person;
        /// absent otherwise.
        #[serde(default, skip_serializing_if = "std::ops::Not::not")]
        demo: bool,
    },
    /// A command plan was replaced.
    CommandPlanReplaced {
        /// The plan that replaced it.
        replaced_by: i64,
        /// Its state before (on board, or approved).
        before: String,
    },
    /// A command plan was exported.
    CommandPlanExported {
        /// The file format.
        format: ExportFormat,
    },
    /// The drift watch flagged the formation.
    FormationDrift(DriftFlag),
    /// A job was queued by hand.
    JobQueued {
        /// The job.
        job_id: i64,
        /// Its kind.
        kind: JobKind,
    },
    /// A satellite or formation was created or changed: its fields before (none when created)
    /// and after.
    Changed {
        /// What it was.
        before: Option<serde_json::Value>,
        /// What it is.
        after: serde_json::Value,
        /// Create or update.
        #[serde(skip)]
        action: AuditAction,
    },
    /// Tracking records were stored for a satellite: the new records and the duplicates.
    TrackingStored {
        /// The new records.
        record_ids: Vec<i64>,
        /// Records already stored (same verbatim record).
        duplicate_ids: Vec<i64>,
        /// Their epochs' range.
        first_epoch: Epoch,
        /// ..
        last_epoch: Epoch,
        /// The upload's source label.
        source: Option<String>,
    },
    /// A tracking record of the satellite was quarantined (`released: false`) or released.
    TrackingQuarantined {
        /// The record.
        record_id: i64,
        /// Its epoch.
        epoch: Epoch,
        /// The reason given when it was quarantined.
        reason: String,
        /// Released (true) or quarantined (false).
        released: bool,
    },
    /// A token of the account was issued (`revoked: false`) or revoked.
    Token {
        /// The token.
        token_id: i64,
        /// Its label.
        name: String,
        /// Its prefix.
        prefix: String,
        /// Revoked (true) or issued (false).
        revoked: bool,
    },
    /// A session of the account was opened (`closed: false`) or closed by signing out (sessions
    /// that merely expire are not entries).
    Session {
        /// When it would end by itself.
        expires_at: Epoch,
        /// Closed (true) or opened (false).
        closed: bool,
    },
    /// An occurrence of an alarm about the subject was acknowledged.
    AlarmAcknowledged {
        /// The alarm's key.
        key: String,
        /// When the occurrence's condition started.
        since: Epoch,
        /// The operator's comment.
        comment: Option<String>,
    },
    /// The satellite's drag factor was estimated and stored.
    DragEstimated {
        /// The stored estimate.
        estimate_id: i64,
        /// Its epoch (the last measurement of the fit).
        epoch: Epoch,
        /// The factor.
        factor: f64,
        /// Its 1-σ.
        sigma: f64,
        /// Measurements in the fit.
        points_used: i64,
    },
}

impl AuditDetail {
    /// The action it records.
    #[must_use]
    pub fn action(&self) -> AuditAction {
        match self {
            Self::PlanCreated { .. } => AuditAction::PlanCreate,
            Self::CommandPlanCreated { .. } => AuditAction::CommandPlanCreate,
            Self::CommandPlanApproved { .. } => AuditAction::CommandPlanApprove,
            Self::CommandPlanReplaced { .. } => AuditAction::CommandPlanReplace,
            Self::CommandPlanExported { .. } => AuditAction::CommandPlanExport,
            Self::FormationDrift(_) => AuditAction::FormationDrift,
            Self::JobQueued { .. } => AuditAction::JobQueue,
            Self::Changed { action, .. } => *action,
            Self::TrackingStored { .. } => AuditAction::TrackingIngest,
            Self::TrackingQuarantined { released: false, .. } => AuditAction::TrackingQuarantine,
            Self::TrackingQuarantined { released: true, .. } => AuditAction::TrackingRelease,
            Self::Token { revoked: false, .. } => AuditAction::TokenCreate,
            Self::Token { revoked: true, .. } => AuditAction::TokenRevoke,
            Self::Session { closed: false, .. } => AuditAction::SessionOpen,
            Self::Session { closed: true, .. } => AuditAction::SessionClose,
            Self::AlarmAcknowledged { .. } => AuditAction::AlarmAcknowledge,
            Self::DragEstimated { .. } => AuditAction::DragEstimate,
        }
    }
}

/// An audit entry to append.
#[derive(Debug, Clone, PartialEq)]
pub struct NewAudit {
    /// Who (the name recorded for the actor).
    pub actor: String,
    /// The subject's kind.
    pub subject_kind: SubjectKind,
    /// The subject's id.
    pub subject_id: i64,
    /// What was done, with its details.
    pub detail: AuditDetail,
}

/// A stored audit entry.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AuditEntry {
    /// Id.
    pub id: i64,
    /// When.
    pub at: Epoch,
    /// Who.
    pub actor: String,
    /// What (stored text; entries written by older versions keep their words).
    pub action: String,
    /// The subject's kind.
    pub subject_kind: String,
    /// The subject's id.
    pub subject_id: i64,
    /// Details.
    pub detail: serde_json::Value,
}
