//! The audit log, read back.

use super::{Context, OpsError, page_limit};
use crate::model::audit::{AuditEntry, SubjectKind};

/// Audit entries, newest first, optionally of one subject (`limit`: default 100, at most 1000).
pub async fn list(
    ctx: &Context,
    subject_kind: Option<SubjectKind>,
    subject_id: Option<i64>,
    limit: Option<i64>,
) -> Result<Vec<AuditEntry>, OpsError> {
    let n = page_limit(limit, 100, 1000)?;
    Ok(ctx.store.list_audit(subject_kind, subject_id, n).await?)
}
