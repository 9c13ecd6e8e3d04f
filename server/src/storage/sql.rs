//! The SQLite and PostgreSQL implementations. Both run the same SQL (written with `$n`
//! placeholders, rewritten to SQLite's `?n`), so one macro expands one implementation per backend.

use std::collections::BTreeSet;
use std::str::FromStr;

use async_trait::async_trait;
use sqlx::Row;
use sqlx::postgres::{PgPool, PgPoolOptions};
use sqlx::sqlite::{
    SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions, SqliteSynchronous,
};

use super::accounts::{
    ACCOUNT_COLS, AccountRow, AccountStore, CredentialRow, TOKEN_COLS, TokenRow, account_fields,
    impl_account_store,
};
use super::rows::{
    AlarmAckRow, AuditRow, CommandPlanRow, DragEstimateRow, FormationRow, JobRow, PlanRow, SatelliteRow,
    TrackingEntryRow, TrackingRow, convert, convert_readable, formation_document, to_json,
};
use super::{Storage, StoreError};
use crate::model::Epoch;
use crate::model::account::{
    Account, AccountChange, AccountSecret, ApiToken, Credential, NewAccount, NewToken, Role,
};
use crate::model::alarm::{AlarmAck, DriftRaised, NewAlarmAck};
use crate::model::audit::{AuditAction, AuditDetail, AuditEntry, NewAudit, SubjectKind};
use crate::model::command_plan::{CommandPlan, CommandPlanState, ExportFormat, Freshness, NewCommandPlan};
use crate::model::drag::{DragEstimateRecord, NewDragEstimate};
use crate::model::drift::DriftFlag;
use crate::model::formation::{Formation, FormationSpec, MemberTarget};
use crate::model::job::{Job, JobFence, JobKind, JobOutcome, JobState, JobTally, NewJob};
use crate::model::plan::{LatestSolve, NewPlan, Plan, PlanSummary};
use crate::model::satellite::{Satellite, SatelliteFields};
use crate::model::tracking::{
    EpochMeanA, FleetTracking, InsertOutcome, NewTrackingRecord, TrackingEntry, TrackingRecord,
};

/// SQLite, the embedded default.
#[derive(Debug, Clone)]
pub struct SqliteStore {
    pool: SqlitePool,
}

/// PostgreSQL.
#[derive(Debug, Clone)]
pub struct PostgresStore {
    pool: PgPool,
}

/// How long opening a database may wait for it (a server that does not answer says so).
const CONNECT_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(5);

impl SqliteStore {
    /// Open (creating the file if missing) a SQLite database: `sqlite://path`, `sqlite::memory:`
    /// or a plain path.
    pub async fn connect(url: &str) -> Result<Self, StoreError> {
        Self::open(url, true).await
    }

    /// Open a SQLite database, creating the file only when `create` is set (`serve` and `migrate`
    /// create; commands that read and plan do not).
    pub async fn open(url: &str, create: bool) -> Result<Self, StoreError> {
        let url = if url.starts_with("sqlite:") {
            url.to_owned()
        } else {
            format!("sqlite://{url}")
        };
        let opts = SqliteConnectOptions::from_str(&url)?
            .create_if_missing(create)
            .foreign_keys(true)
            .journal_mode(SqliteJournalMode::Wal)
            // FULL: the WAL is synced at every commit, so an acknowledged write (a tracking
            // upload, an approval) survives an OS crash or power loss; NORMAL syncs only at
            // checkpoints and can drop the last commits. One fsync per request's transaction.
            .synchronous(SqliteSynchronous::Full)
            // No memory map (SQLite's default): a connection whose read follows another's write
            // unmaps all of it and faults its pages back in, which under steady ingest cost more
            // than the reads it saves (the load bench: 1.12 against 1.27 cores of server CPU).
            .busy_timeout(std::time::Duration::from_secs(5))
            // A query's rows are handed from the connection's thread without waiting for the
            // reader every 50 (sqlx's default): a year of one satellite's tracking is 365.
            .row_buffer_size(1_024);
        // An in-memory database lives per connection: keep exactly one.
        let max = if url.contains(":memory:") { 1 } else { 8 };
        let pool = SqlitePoolOptions::new()
            .max_connections(max)
            .acquire_timeout(CONNECT_TIMEOUT)
            .connect_with(opts)
            .await?;
        Ok(Self { pool })
    }
}

impl PostgresStore {
    /// Connect to PostgreSQL.
    pub async fn connect(url: &str) -> Result<Self, StoreError> {
        let pool = PgPoolOptions::new()
            .max_connections(10)
            .acquire_timeout(CONNECT_TIMEOUT)
            .connect(url)
            .await?;
        Ok(Self { pool })
    }

    /// The pool (tests use it to reset their schema).
    #[must_use]
    pub fn pool(&self) -> &PgPool {
        &self.pool
    }
}

fn sqlite_sql(sql: &str) -> String {
    sql.replace('$', "?")
}

fn pg_sql(sql: &str) -> String {
    sql.to_owned()
}

fn map_write(e: sqlx::Error, what: &str) -> StoreError {
    match &e {
        sqlx::Error::Database(d) if d.is_unique_violation() => {
            StoreError::Conflict(format!("{what} already exists"))
        }
        sqlx::Error::Database(d) if d.is_foreign_key_violation() => {
            StoreError::NotFound(format!("{what} refers to a satellite that does not exist"))
        }
        _ => StoreError::Backend(e),
    }
}

/// `$1, $2, …, $n`: an `IN` list of `n` bound values.
fn placeholders(n: usize) -> String {
    (1..=n).map(|i| format!("${i}")).collect::<Vec<_>>().join(", ")
}

fn us(e: &Epoch) -> i64 {
    e.unix_us()
}

const SAT_COLS: &str = "id, name, norad_id, cospar_id, mass_kg, drag_coefficient, area_high_m2, area_low_m2, created_at_us, updated_at_us";
/// A tracking record's columns but the verbatim record and its hash: the tracking list's.
macro_rules! entry_cols {
    () => {
        "id, satellite_id, format, source, epoch_us, frame, mean_a_m, mean_e, mean_i_rad, mean_raan_rad, mean_theta_rad, mean_argp_rad, received_at_us, quarantined_at_us, quarantined_by, quarantine_reason"
    };
}
const ENTRY_COLS: &str = entry_cols!();
const TRK_COLS: &str = concat!(entry_cols!(), ", raw, raw_sha256");
const FRM_COLS: &str = "id, name, chief_id, spec, created_at_us, updated_at_us, drift";
const CP_COLS: &str = "id, formation_id, plan_id, state, start_us, end_us, document, created_at_us, created_by, approved_by, approved_at_us, exported_by, exported_at_us, superseded_by, superseded_at_us";
const JOB_COLS: &str = "id, formation_id, kind, slot_us, reason, state, attempts, max_attempts, run_after_us, lease_owner, lease_expires_us, error, plan_id, command_plan_id, created_at_us, started_at_us, finished_at_us";
const AUDIT_COLS: &str = "id, at_us, actor, action, subject_kind, subject_id, detail";
const DRAG_COLS: &str = "id, satellite_id, epoch_us, window_start_us, factor, sigma, points_used, span_s, residual_rms_m, chi2_reduced, predicted_decay_m, fitted_a_m, fitted_a_sigma_m, fitted_record_id, created_at_us, created_by";
const PLAN_COLS: &str = "id, formation_id, created_at_us, epoch_us, status, input, result";

macro_rules! impl_storage {
    ($store:ty, $db:ty, $sql:ident, $backend:literal, $migrations:literal, $skip_locked:literal, $begin_write:literal) => {
        impl $store {
            /// Mark a fenced job succeeded inside `tx`; false when its lease is no longer held.
            async fn succeed_job(
                tx: &mut sqlx::Transaction<'_, $db>,
                fence: &JobFence,
                plan_id: Option<i64>,
                command_plan_id: Option<i64>,
                at: &Epoch,
            ) -> Result<bool, sqlx::Error> {
                let sql = $sql(
                    "UPDATE jobs SET state = 'succeeded', finished_at_us = $1, plan_id = COALESCE($2, plan_id), \
                     command_plan_id = COALESCE($3, command_plan_id), lease_owner = NULL, lease_expires_us = NULL, error = NULL \
                     WHERE id = $4 AND lease_owner = $5 AND state = 'running'",
                );
                let done = sqlx::query(&sql)
                    .bind(us(at))
                    .bind(plan_id)
                    .bind(command_plan_id)
                    .bind(fence.job_id)
                    .bind(&fence.owner)
                    .execute(&mut **tx)
                    .await?;
                Ok(done.rows_affected() == 1)
            }

            async fn audit_in(tx: &mut sqlx::Transaction<'_, $db>, a: &NewAudit, at: &Epoch) -> Result<(), StoreError> {
                let sql = $sql(
                    "INSERT INTO audit_log (at_us, actor, action, subject_kind, subject_id, detail) VALUES ($1, $2, $3, $4, $5, $6)",
                );
                sqlx::query(&sql)
                    .bind(us(at))
                    .bind(&a.actor)
                    .bind(a.detail.action().as_str())
                    .bind(a.subject_kind.as_str())
                    .bind(a.subject_id)
                    .bind(to_json("audit detail", &a.detail)?)
                    .execute(&mut **tx)
                    .await?;
                Ok(())
            }

            /// Move a satellite's tracking revision (see [`Storage::tracking_revision`]), in the
            /// transaction that changes its records.
            async fn raise_tracking_revision(
                tx: &mut sqlx::Transaction<'_, $db>,
                satellite_id: i64,
            ) -> Result<(), StoreError> {
                sqlx::query(&$sql("UPDATE satellites SET tracking_revision = tracking_revision + 1 WHERE id = $1"))
                    .bind(satellite_id)
                    .execute(&mut **tx)
                    .await?;
                Ok(())
            }

            /// Audit each command plan in `rows` (their `id`) as replaced by `replaced_by`.
            async fn audit_replaced_in(
                tx: &mut sqlx::Transaction<'_, $db>,
                actor: &str,
                rows: &[<$db as sqlx::Database>::Row],
                replaced_by: i64,
                before: CommandPlanState,
                at: &Epoch,
            ) -> Result<(), StoreError> {
                for r in rows {
                    let old_id: i64 = r.try_get("id")?;
                    Self::audit_in(
                        tx,
                        &NewAudit {
                            actor: actor.to_owned(),
                            subject_kind: SubjectKind::CommandPlan,
                            subject_id: old_id,
                            detail: AuditDetail::CommandPlanReplaced {
                                replaced_by,
                                before: before.as_str().to_owned(),
                            },
                        },
                        at,
                    )
                    .await?;
                }
                Ok(())
            }

            /// What decides whether the formation's command plans still fit it.
            async fn freshness_in(
                conn: &mut <$db as sqlx::Database>::Connection,
                formation_id: i64,
            ) -> Result<Freshness, StoreError> {
                let latest_plan_id: Option<i64> = sqlx::query(&$sql("SELECT MAX(id) AS v FROM plans WHERE formation_id = $1"))
                    .bind(formation_id)
                    .fetch_one(&mut *conn)
                    .await?
                    .try_get("v")?;
                let latest_drift_plan_id: Option<i64> = sqlx::query(&$sql(
                    "SELECT MAX(plan_id) AS v FROM jobs WHERE formation_id = $1 AND reason = 'drift' AND state = 'succeeded'",
                ))
                .bind(formation_id)
                .fetch_one(&mut *conn)
                .await?
                .try_get("v")?;
                let f = sqlx::query(&$sql("SELECT updated_at_us, drift FROM formations WHERE id = $1"))
                    .bind(formation_id)
                    .fetch_optional(&mut *conn)
                    .await?;
                let (formation_changed_at, drift_plan_id) = match f {
                    Some(row) => {
                        let drift: Option<String> = row.try_get("drift")?;
                        let flag = drift
                            .as_deref()
                            .and_then(|d| serde_json::from_str::<DriftFlag>(d).ok());
                        (
                            Some(Epoch::from_unix_us(row.try_get("updated_at_us")?)),
                            flag.map(|f| f.plan_id),
                        )
                    }
                    None => (None, None),
                };
                let sats = sqlx::query("SELECT id, name, updated_at_us FROM satellites")
                    .fetch_all(&mut *conn)
                    .await?;
                let mut satellites_changed_at = Vec::with_capacity(sats.len());
                for r in sats {
                    satellites_changed_at.push((
                        r.try_get("id")?,
                        r.try_get("name")?,
                        Epoch::from_unix_us(r.try_get("updated_at_us")?),
                    ));
                }
                Ok(Freshness {
                    latest_plan_id,
                    latest_drift_plan_id,
                    drift_plan_id,
                    formation_changed_at,
                    satellites_changed_at,
                })
            }

            /// Judge command plans (all of one formation) against what they were made from.
            async fn judged(&self, mut plans: Vec<CommandPlan>) -> Result<Vec<CommandPlan>, StoreError> {
                let mut conn = self.pool.acquire().await?;
                let mut cache: Option<(i64, Freshness)> = None;
                for cp in &mut plans {
                    if cache.as_ref().is_none_or(|(fid, _)| *fid != cp.formation_id) {
                        cache = Some((cp.formation_id, Self::freshness_in(&mut *conn, cp.formation_id).await?));
                    }
                    if let Some((_, f)) = &cache {
                        cp.judge(f);
                    }
                }
                Ok(plans)
            }

            /// The command plan, read and judged inside `tx`.
            async fn command_plan_in(
                tx: &mut sqlx::Transaction<'_, $db>,
                id: i64,
            ) -> Result<CommandPlan, StoreError> {
                let row: CommandPlanRow = sqlx::query_as(&$sql(&format!("SELECT {CP_COLS} FROM command_plans WHERE id = $1")))
                    .bind(id)
                    .fetch_one(&mut **tx)
                    .await?;
                let mut cp = CommandPlan::try_from(row)?;
                let f = Self::freshness_in(&mut **tx, cp.formation_id).await?;
                cp.judge(&f);
                Ok(cp)
            }

            async fn satellite_where<T>(&self, clause: &str, key: T) -> Result<Option<Satellite>, StoreError>
            where
                T: 'static + Send + for<'q> sqlx::Encode<'q, $db> + sqlx::Type<$db>,
            {
                let sql = $sql(&format!("SELECT {SAT_COLS} FROM satellites WHERE {clause}"));
                let row: Option<SatelliteRow> = sqlx::query_as(&sql).bind(key).fetch_optional(&self.pool).await?;
                Ok(row.map(Into::into))
            }
        }

        #[async_trait]
        impl Storage for $store {
            fn backend(&self) -> &'static str {
                $backend
            }

            async fn ping(&self) -> Result<(), StoreError> {
                sqlx::query("SELECT 1").execute(&self.pool).await?;
                Ok(())
            }

            async fn migrate(&self) -> Result<(), StoreError> {
                sqlx::migrate!($migrations).run(&self.pool).await?;
                Ok(())
            }

            async fn create_satellite(&self, s: &SatelliteFields, at: Epoch, actor: &str) -> Result<Satellite, StoreError> {
                let sql = $sql(&format!(
                    "INSERT INTO satellites (name, norad_id, cospar_id, mass_kg, drag_coefficient, area_high_m2, area_low_m2, created_at_us, updated_at_us) \
                     VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $8) RETURNING {SAT_COLS}"
                ));
                let mut tx = self.pool.begin().await?;
                let row: SatelliteRow = bind_satellite(sqlx::query_as(&sql), s)
                    .bind(us(&at))
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| map_write(e, "a satellite with this name or catalog number"))?;
                let sat = Satellite::from(row);
                let audit = changed(actor, SubjectKind::Satellite, sat.id, AuditAction::SatelliteCreate, None, &sat.fields)?;
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(sat)
            }

            async fn list_satellites(&self) -> Result<Vec<Satellite>, StoreError> {
                let sql = format!("SELECT {SAT_COLS} FROM satellites ORDER BY id");
                let rows: Vec<SatelliteRow> = sqlx::query_as(&sql).fetch_all(&self.pool).await?;
                Ok(rows.into_iter().map(Into::into).collect())
            }

            async fn get_satellite(&self, id: i64) -> Result<Option<Satellite>, StoreError> {
                self.satellite_where("id = $1", id).await
            }

            async fn satellites_by_ids(&self, ids: &[i64]) -> Result<Vec<Satellite>, StoreError> {
                if ids.is_empty() {
                    return Ok(Vec::new());
                }
                let sql = $sql(&format!("SELECT {SAT_COLS} FROM satellites WHERE id IN ({})", placeholders(ids.len())));
                let mut q = sqlx::query_as::<_, SatelliteRow>(&sql);
                for id in ids {
                    q = q.bind(*id);
                }
                Ok(q.fetch_all(&self.pool).await?.into_iter().map(Into::into).collect())
            }

            async fn update_satellite(
                &self,
                id: i64,
                s: &SatelliteFields,
                at: Epoch,
                actor: &str,
            ) -> Result<Satellite, StoreError> {
                let mut tx = self.pool.begin_with($begin_write).await?;
                let before: Option<SatelliteRow> = sqlx::query_as(&$sql(&format!("SELECT {SAT_COLS} FROM satellites WHERE id = $1")))
                    .bind(id)
                    .fetch_optional(&mut *tx)
                    .await?;
                let before = Satellite::from(
                    before.ok_or_else(|| StoreError::NotFound(format!("satellite {id} does not exist")))?,
                );
                if before.fields == *s {
                    // Nothing changes: nothing is written or audited, and nothing made from it
                    // goes out of date.
                    tx.rollback().await?;
                    return Ok(before);
                }
                let sql = $sql(&format!(
                    "UPDATE satellites SET name = $1, norad_id = $2, cospar_id = $3, mass_kg = $4, drag_coefficient = $5, \
                     area_high_m2 = $6, area_low_m2 = $7, updated_at_us = $8 WHERE id = $9 RETURNING {SAT_COLS}"
                ));
                let row: SatelliteRow = bind_satellite(sqlx::query_as(&sql), s)
                    .bind(us(&at))
                    .bind(id)
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| map_write(e, "a satellite with this name or catalog number"))?;
                let sat = Satellite::from(row);
                let audit = changed(actor, SubjectKind::Satellite, id, AuditAction::SatelliteUpdate, Some(&before.fields), &sat.fields)?;
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(sat)
            }

            async fn satellite_by_norad(&self, norad_id: i64) -> Result<Option<Satellite>, StoreError> {
                self.satellite_where("norad_id = $1", norad_id).await
            }

            async fn satellite_by_name(&self, name: &str) -> Result<Option<Satellite>, StoreError> {
                self.satellite_where("name = $1", name.to_owned()).await
            }

            async fn insert_tracking(
                &self,
                records: &[NewTrackingRecord],
                at: Epoch,
                actor: &str,
            ) -> Result<Vec<InsertOutcome>, StoreError> {
                let insert = $sql(
                    "INSERT INTO tracking_records (satellite_id, format, source, raw, raw_sha256, epoch_us, frame, \
                     mean_a_m, mean_e, mean_i_rad, mean_raan_rad, mean_theta_rad, mean_argp_rad, received_at_us) \
                     VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14) \
                     ON CONFLICT (raw_sha256) DO NOTHING RETURNING id",
                );
                let existing = $sql("SELECT id FROM tracking_records WHERE raw_sha256 = $1");
                let mut tx = self.pool.begin().await?;
                let mut out = Vec::with_capacity(records.len());
                for r in records {
                    let row = sqlx::query(&insert)
                        .bind(r.satellite_id)
                        .bind(r.format.as_str())
                        .bind(&r.source)
                        .bind(&r.raw)
                        .bind(&r.raw_sha256)
                        .bind(us(&r.epoch))
                        .bind(&r.frame)
                        .bind(r.mean.a_m)
                        .bind(r.mean.e)
                        .bind(r.mean.i_rad)
                        .bind(r.mean.raan_rad)
                        .bind(r.mean.theta_rad)
                        .bind(r.mean.argp_rad)
                        .bind(us(&at))
                        .fetch_optional(&mut *tx)
                        .await
                        .map_err(|e| map_write(e, "a tracking record"))?;
                    out.push(match row {
                        Some(row) => InsertOutcome::Inserted(row.try_get("id")?),
                        None => {
                            let row = sqlx::query(&existing).bind(&r.raw_sha256).fetch_one(&mut *tx).await?;
                            InsertOutcome::Duplicate(row.try_get("id")?)
                        }
                    });
                }
                let changed: BTreeSet<i64> = records
                    .iter()
                    .zip(&out)
                    .filter(|(_, o)| matches!(o, InsertOutcome::Inserted(_)))
                    .map(|(r, _)| r.satellite_id)
                    .collect();
                for satellite_id in changed {
                    Self::raise_tracking_revision(&mut tx, satellite_id).await?;
                }
                for audit in tracking_audits(records, &out, actor) {
                    Self::audit_in(&mut tx, &audit, &at).await?;
                }
                tx.commit().await?;
                Ok(out)
            }

            async fn tracking_between(
                &self,
                satellite_id: i64,
                from: Option<Epoch>,
                to: Option<Epoch>,
            ) -> Result<Vec<TrackingRecord>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {TRK_COLS} FROM tracking_records WHERE satellite_id = $1 AND epoch_us >= $2 AND epoch_us <= $3 \
                     AND quarantined_at_us IS NULL ORDER BY epoch_us, id"
                ));
                let rows: Vec<TrackingRow> = sqlx::query_as(&sql)
                    .bind(satellite_id)
                    .bind(from.as_ref().map_or(i64::MIN, us))
                    .bind(to.as_ref().map_or(i64::MAX, us))
                    .fetch_all(&self.pool)
                    .await?;
                convert(rows)
            }

            async fn latest_tracking(&self, satellite_id: i64) -> Result<Option<TrackingRecord>, StoreError> {
                // One definition of "latest in use" for one satellite and for several.
                Ok(self.latest_tracking_of(&[satellite_id]).await?.into_iter().next())
            }

            async fn latest_tracking_of(&self, satellite_ids: &[i64]) -> Result<Vec<TrackingRecord>, StoreError> {
                if satellite_ids.is_empty() {
                    return Ok(Vec::new());
                }
                // Each satellite's latest record in use by a probe of the index `tracking_in_use`,
                // then those rows.
                let sql = $sql(&format!(
                    "SELECT {TRK_COLS} FROM tracking_records WHERE id IN (\
                     SELECT (SELECT l.id FROM tracking_records AS l WHERE l.satellite_id = s.id AND l.quarantined_at_us IS NULL \
                     ORDER BY l.epoch_us DESC, l.id DESC LIMIT 1) FROM satellites AS s WHERE s.id IN ({}))",
                    placeholders(satellite_ids.len())
                ));
                let mut q = sqlx::query_as::<_, TrackingRow>(&sql);
                for id in satellite_ids {
                    q = q.bind(*id);
                }
                convert(q.fetch_all(&self.pool).await?)
            }

            async fn tracking_entries(
                &self,
                satellite_id: i64,
                from: Option<Epoch>,
                to: Option<Epoch>,
            ) -> Result<Vec<TrackingEntry>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {ENTRY_COLS} FROM tracking_records WHERE satellite_id = $1 AND epoch_us >= $2 AND epoch_us <= $3 \
                     ORDER BY epoch_us, id"
                ));
                let rows: Vec<TrackingEntryRow> = sqlx::query_as(&sql)
                    .bind(satellite_id)
                    .bind(from.as_ref().map_or(i64::MIN, us))
                    .bind(to.as_ref().map_or(i64::MAX, us))
                    .fetch_all(&self.pool)
                    .await?;
                convert(rows)
            }

            async fn tracking_revision(&self, satellite_id: i64) -> Result<Option<i64>, StoreError> {
                let sql = $sql("SELECT tracking_revision FROM satellites WHERE id = $1");
                let row = sqlx::query(&sql).bind(satellite_id).fetch_optional(&self.pool).await?;
                Ok(row.map(|r| r.try_get::<i64, _>("tracking_revision")).transpose()?)
            }

            async fn get_tracking(&self, id: i64) -> Result<Option<TrackingRecord>, StoreError> {
                let sql = $sql(&format!("SELECT {TRK_COLS} FROM tracking_records WHERE id = $1"));
                let row: Option<TrackingRow> = sqlx::query_as(&sql).bind(id).fetch_optional(&self.pool).await?;
                row.map(TryInto::try_into).transpose()
            }

            async fn quarantine_tracking(
                &self,
                id: i64,
                reason: &str,
                actor: &str,
                at: Epoch,
            ) -> Result<TrackingRecord, StoreError> {
                let sql = $sql(&format!(
                    "UPDATE tracking_records SET quarantined_at_us = $2, quarantined_by = $3, quarantine_reason = $4 \
                     WHERE id = $1 AND quarantined_at_us IS NULL RETURNING {TRK_COLS}"
                ));
                let mut tx = self.pool.begin().await?;
                let row: Option<TrackingRow> = sqlx::query_as(&sql)
                    .bind(id)
                    .bind(us(&at))
                    .bind(actor)
                    .bind(reason)
                    .fetch_optional(&mut *tx)
                    .await?;
                let Some(row) = row else {
                    let exists = $sql("SELECT id FROM tracking_records WHERE id = $1");
                    return Err(match sqlx::query(&exists).bind(id).fetch_optional(&mut *tx).await? {
                        Some(_) => StoreError::Rejected(format!("tracking record {id} is quarantined already")),
                        None => StoreError::NotFound(format!("tracking record {id} does not exist")),
                    });
                };
                let record: TrackingRecord = row.try_into()?;
                Self::raise_tracking_revision(&mut tx, record.record.satellite_id).await?;
                let audit = NewAudit {
                    actor: actor.to_owned(),
                    subject_kind: SubjectKind::Satellite,
                    subject_id: record.record.satellite_id,
                    detail: AuditDetail::TrackingQuarantined {
                        record_id: id,
                        epoch: record.record.epoch,
                        reason: reason.to_owned(),
                        released: false,
                    },
                };
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(record)
            }

            async fn release_tracking(&self, id: i64, actor: &str, at: Epoch) -> Result<TrackingRecord, StoreError> {
                let mut tx = self.pool.begin().await?;
                let before = $sql(&format!("SELECT {TRK_COLS} FROM tracking_records WHERE id = $1"));
                let row: Option<TrackingRow> = sqlx::query_as(&before).bind(id).fetch_optional(&mut *tx).await?;
                let Some(row) = row else {
                    return Err(StoreError::NotFound(format!("tracking record {id} does not exist")));
                };
                let before: TrackingRecord = row.try_into()?;
                let reason = before.quarantine.as_ref().map(|q| q.reason.clone());
                let sql = $sql(&format!(
                    "UPDATE tracking_records SET quarantined_at_us = NULL, quarantined_by = NULL, quarantine_reason = NULL \
                     WHERE id = $1 AND quarantined_at_us IS NOT NULL RETURNING {TRK_COLS}"
                ));
                let row: Option<TrackingRow> = sqlx::query_as(&sql).bind(id).fetch_optional(&mut *tx).await?;
                let (Some(row), Some(reason)) = (row, reason) else {
                    return Err(StoreError::Rejected(format!("tracking record {id} is not quarantined")));
                };
                let record: TrackingRecord = row.try_into()?;
                Self::raise_tracking_revision(&mut tx, record.record.satellite_id).await?;
                let audit = NewAudit {
                    actor: actor.to_owned(),
                    subject_kind: SubjectKind::Satellite,
                    subject_id: record.record.satellite_id,
                    detail: AuditDetail::TrackingQuarantined {
                        record_id: id,
                        epoch: record.record.epoch,
                        reason,
                        released: true,
                    },
                };
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(record)
            }

            async fn create_formation(
                &self,
                spec: &FormationSpec<MemberTarget>,
                at: Epoch,
                actor: &str,
            ) -> Result<Formation, StoreError> {
                let sql = $sql(&format!(
                    "INSERT INTO formations (name, chief_id, spec, created_at_us, updated_at_us) VALUES ($1, $2, $3, $4, $4) \
                     RETURNING {FRM_COLS}"
                ));
                let mut tx = self.pool.begin().await?;
                let row: FormationRow = sqlx::query_as(&sql)
                    .bind(&spec.name)
                    .bind(spec.chief_id)
                    .bind(formation_document(spec)?)
                    .bind(us(&at))
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| map_write(e, "a formation with this name"))?;
                let f = Formation::try_from(row)?;
                let audit = changed(actor, SubjectKind::Formation, f.id, AuditAction::FormationCreate, None, &f.spec)?;
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(f)
            }

            async fn list_formations(&self) -> Result<Vec<Formation>, StoreError> {
                let sql = format!("SELECT {FRM_COLS} FROM formations ORDER BY id");
                let rows: Vec<FormationRow> = sqlx::query_as(&sql).fetch_all(&self.pool).await?;
                Ok(convert_readable(rows, "formation"))
            }

            async fn get_formation(&self, id: i64) -> Result<Option<Formation>, StoreError> {
                let sql = $sql(&format!("SELECT {FRM_COLS} FROM formations WHERE id = $1"));
                let row: Option<FormationRow> = sqlx::query_as(&sql).bind(id).fetch_optional(&self.pool).await?;
                row.map(TryInto::try_into).transpose()
            }

            async fn update_formation(
                &self,
                id: i64,
                spec: &FormationSpec<MemberTarget>,
                at: Epoch,
                actor: &str,
            ) -> Result<Formation, StoreError> {
                let mut tx = self.pool.begin_with($begin_write).await?;
                let before: Option<FormationRow> = sqlx::query_as(&$sql(&format!("SELECT {FRM_COLS} FROM formations WHERE id = $1")))
                    .bind(id)
                    .fetch_optional(&mut *tx)
                    .await?;
                let before = Formation::try_from(
                    before.ok_or_else(|| StoreError::NotFound(format!("formation {id} does not exist")))?,
                )?;
                if before.spec == *spec {
                    tx.rollback().await?;
                    return Ok(before);
                }
                let sql = $sql(&format!(
                    "UPDATE formations SET name = $1, chief_id = $2, spec = $3, updated_at_us = $4 WHERE id = $5 RETURNING {FRM_COLS}"
                ));
                let row: FormationRow = sqlx::query_as(&sql)
                    .bind(&spec.name)
                    .bind(spec.chief_id)
                    .bind(formation_document(spec)?)
                    .bind(us(&at))
                    .bind(id)
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| map_write(e, "a formation with this name"))?;
                let f = Formation::try_from(row)?;
                let audit = changed(actor, SubjectKind::Formation, id, AuditAction::FormationUpdate, Some(&before.spec), &f.spec)?;
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(f)
            }

            async fn create_plan(
                &self,
                p: &NewPlan,
                actor: &str,
                fence: Option<&JobFence>,
            ) -> Result<Option<Plan>, StoreError> {
                let sql = $sql(&format!(
                    "INSERT INTO plans (formation_id, created_at_us, epoch_us, status, input, result) \
                     VALUES ($1, $2, $3, $4, $5, $6) RETURNING {PLAN_COLS}"
                ));
                let mut tx = self.pool.begin().await?;
                let row: PlanRow = sqlx::query_as(&sql)
                    .bind(p.formation_id)
                    .bind(us(&p.created_at))
                    .bind(us(&p.input.epoch))
                    .bind(&p.result.status)
                    .bind(to_json("plan input", &p.input)?)
                    .bind(to_json("plan result", &p.result)?)
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| map_write(e, "a plan"))?;
                let plan = Plan::try_from(row)?;
                if let Some(f) = fence
                    && !Self::succeed_job(&mut tx, f, Some(plan.id), None, &p.created_at).await?
                {
                    tx.rollback().await?;
                    return Ok(None);
                }
                // A flag raised against commands on board stays up: a plan changes nothing flown.
                sqlx::query(&$sql(
                    "UPDATE formations SET drift = NULL WHERE id = $1 AND drift NOT LIKE '%\"command_plan_id\"%'",
                ))
                .bind(p.formation_id)
                    .execute(&mut *tx)
                    .await?;
                let audit = NewAudit {
                    actor: actor.to_owned(),
                    subject_kind: SubjectKind::Plan,
                    subject_id: plan.id,
                    detail: AuditDetail::PlanCreated {
                        formation_id: p.formation_id,
                        status: p.result.status.clone(),
                        job_id: fence.map(|f| f.job_id),
                    },
                };
                Self::audit_in(&mut tx, &audit, &p.created_at).await?;
                tx.commit().await?;
                Ok(Some(plan))
            }

            async fn list_plans(&self, formation_id: i64, limit: i64) -> Result<Vec<Plan>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {PLAN_COLS} FROM plans WHERE formation_id = $1 ORDER BY id DESC LIMIT $2"
                ));
                let rows: Vec<PlanRow> = sqlx::query_as(&sql).bind(formation_id).bind(limit).fetch_all(&self.pool).await?;
                convert(rows)
            }

            async fn get_plan(&self, id: i64) -> Result<Option<Plan>, StoreError> {
                let sql = $sql(&format!("SELECT {PLAN_COLS} FROM plans WHERE id = $1"));
                let row: Option<PlanRow> = sqlx::query_as(&sql).bind(id).fetch_optional(&self.pool).await?;
                row.map(TryInto::try_into).transpose()
            }

            async fn create_command_plan(
                &self,
                cp: &NewCommandPlan,
                fence: Option<&JobFence>,
            ) -> Result<Option<CommandPlan>, StoreError> {
                let sql = $sql(&format!(
                    "INSERT INTO command_plans (formation_id, plan_id, state, start_us, end_us, document, created_at_us, created_by) \
                     VALUES ($1, $2, 'draft', $3, $4, $5, $6, $7) RETURNING {CP_COLS}"
                ));
                let mut tx = self.pool.begin().await?;
                let row: CommandPlanRow = sqlx::query_as(&sql)
                    .bind(cp.formation_id)
                    .bind(cp.plan_id)
                    .bind(us(&cp.start))
                    .bind(us(&cp.end))
                    .bind(to_json("command plan document", &cp.document)?)
                    .bind(us(&cp.created_at))
                    .bind(&cp.created_by)
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| map_write(e, "a command plan"))?;
                let stored = CommandPlan::try_from(row)?;
                if let Some(f) = fence
                    && !Self::succeed_job(&mut tx, f, None, Some(stored.id), &cp.created_at).await?
                {
                    tx.rollback().await?;
                    return Ok(None);
                }
                let audit = NewAudit {
                    actor: cp.created_by.clone(),
                    subject_kind: SubjectKind::CommandPlan,
                    subject_id: stored.id,
                    detail: AuditDetail::CommandPlanCreated {
                        formation_id: cp.formation_id,
                        plan_id: cp.plan_id,
                        job_id: fence.map(|f| f.job_id),
                    },
                };
                Self::audit_in(&mut tx, &audit, &cp.created_at).await?;
                tx.commit().await?;
                Ok(Some(stored))
            }

            async fn list_command_plans(&self, formation_id: i64, limit: i64) -> Result<Vec<CommandPlan>, StoreError> {
                let sql = $sql(&format!("SELECT {CP_COLS} FROM command_plans WHERE formation_id = $1 ORDER BY id DESC LIMIT $2"));
                let rows: Vec<CommandPlanRow> = sqlx::query_as(&sql).bind(formation_id).bind(limit).fetch_all(&self.pool).await?;
                self.judged(convert(rows)?).await
            }

            async fn get_command_plan(&self, id: i64) -> Result<Option<CommandPlan>, StoreError> {
                let sql = $sql(&format!("SELECT {CP_COLS} FROM command_plans WHERE id = $1"));
                let row: Option<CommandPlanRow> = sqlx::query_as(&sql).bind(id).fetch_optional(&self.pool).await?;
                let Some(cp) = row.map(CommandPlan::try_from).transpose()? else {
                    return Ok(None);
                };
                Ok(self.judged(vec![cp]).await?.pop())
            }

            async fn on_board_command_plans(&self) -> Result<Vec<CommandPlan>, StoreError> {
                let sql = format!("SELECT {CP_COLS} FROM command_plans WHERE state = 'exported' ORDER BY formation_id, id");
                let rows: Vec<CommandPlanRow> = sqlx::query_as(&sql).fetch_all(&self.pool).await?;
                self.judged(convert_readable(rows, "command plan")).await
            }

            async fn approved_command_plans(&self) -> Result<Vec<CommandPlan>, StoreError> {
                let sql = format!("SELECT {CP_COLS} FROM command_plans WHERE state = 'approved' ORDER BY formation_id, id");
                let rows: Vec<CommandPlanRow> = sqlx::query_as(&sql).fetch_all(&self.pool).await?;
                self.judged(convert_readable(rows, "command plan")).await
            }

            async fn flown_command_plans(
                &self,
                formation_id: i64,
                from: Epoch,
                to: Epoch,
            ) -> Result<Vec<CommandPlan>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {CP_COLS} FROM command_plans WHERE formation_id = $1 AND exported_at_us IS NOT NULL \
                     AND end_us > $2 AND start_us < $3 ORDER BY exported_at_us, id"
                ));
                let rows: Vec<CommandPlanRow> = sqlx::query_as(&sql)
                    .bind(formation_id)
                    .bind(us(&from))
                    .bind(us(&to))
                    .fetch_all(&self.pool)
                    .await?;
                convert(rows)
            }

            async fn approve_command_plan(&self, id: i64, actor: &str, at: Epoch, demo: bool) -> Result<CommandPlan, StoreError> {
                let current = self
                    .get_command_plan(id)
                    .await?
                    .ok_or_else(|| StoreError::NotFound(format!("command plan {id} does not exist")))?;
                let mut tx = self.pool.begin_with($begin_write).await?;
                // Approvals of one formation queue behind each other: SQLite takes the write lock
                // at BEGIN IMMEDIATE (a deferred transaction that read first would be refused as
                // busy, not made to wait); PostgreSQL locks the formation's row. A unique index
                // keeps one plan on board.
                sqlx::query(&$sql("UPDATE formations SET updated_at_us = updated_at_us WHERE id = $1"))
                    .bind(current.formation_id)
                    .execute(&mut *tx)
                    .await?;
                let draft = Self::command_plan_in(&mut tx, id).await?;
                if draft.state != CommandPlanState::Draft {
                    tx.rollback().await?;
                    let why = draft.outdated_because.map(|r| format!(" ({r})")).unwrap_or_default();
                    return Err(StoreError::Rejected(format!(
                        "command plan {id} is {}{why}; only a draft that fits the formation's latest plan can be approved",
                        draft.state
                    )));
                }
                if draft.created_by == actor {
                    tx.rollback().await?;
                    return Err(StoreError::Rejected(format!(
                        "command plan {id} was created by {}; another operator must approve it",
                        draft.created_by
                    )));
                }
                // An earlier approved plan, not yet uplinked, gives way; what is on board stays.
                let sup = $sql(
                    "UPDATE command_plans SET state = 'superseded', superseded_by = $1, superseded_at_us = $2 \
                     WHERE formation_id = $3 AND id <> $1 AND state = 'approved' RETURNING id",
                );
                let old = sqlx::query(&sup)
                    .bind(id)
                    .bind(us(&at))
                    .bind(current.formation_id)
                    .fetch_all(&mut *tx)
                    .await?;
                let sql = $sql(&format!(
                    "UPDATE command_plans SET state = 'approved', approved_by = $1, approved_at_us = $2 \
                     WHERE id = $3 AND state = 'draft' RETURNING {CP_COLS}"
                ));
                let row: CommandPlanRow = sqlx::query_as(&sql)
                    .bind(actor)
                    .bind(us(&at))
                    .bind(id)
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| map_write(e, "an approved command plan of this formation"))?;
                let approved = CommandPlan::try_from(row)?;
                Self::audit_in(
                    &mut tx,
                    &NewAudit {
                        actor: actor.to_owned(),
                        subject_kind: SubjectKind::CommandPlan,
                        subject_id: id,
                        detail: AuditDetail::CommandPlanApproved {
                            formation_id: approved.formation_id,
                            plan_id: approved.plan_id,
                            demo,
                        },
                    },
                    &at,
                )
                .await?;
                Self::audit_replaced_in(&mut tx, actor, &old, id, CommandPlanState::Approved, &at).await?;
                tx.commit().await?;
                Ok(approved)
            }

            async fn export_command_plan(
                &self,
                id: i64,
                actor: &str,
                format: ExportFormat,
                at: Epoch,
            ) -> Result<CommandPlan, StoreError> {
                let current = self
                    .get_command_plan(id)
                    .await?
                    .ok_or_else(|| StoreError::NotFound(format!("command plan {id} does not exist")))?;
                let mut tx = self.pool.begin_with($begin_write).await?;
                // Exports of one formation queue behind each other (as approvals do).
                sqlx::query(&$sql("UPDATE formations SET updated_at_us = updated_at_us WHERE id = $1"))
                    .bind(current.formation_id)
                    .execute(&mut *tx)
                    .await?;
                let plan = Self::command_plan_in(&mut tx, id).await?;
                let mut replaced = Vec::new();
                match plan.state {
                    CommandPlanState::Approved => {
                        // The plan on board gives way to this one.
                        let sup = $sql(
                            "UPDATE command_plans SET state = 'superseded', superseded_by = $1, superseded_at_us = $2 \
                             WHERE formation_id = $3 AND id <> $1 AND state = 'exported' RETURNING id",
                        );
                        replaced = sqlx::query(&sup)
                            .bind(id)
                            .bind(us(&at))
                            .bind(current.formation_id)
                            .fetch_all(&mut *tx)
                            .await?;
                    }
                    // Exported again: the same file, the export recorded.
                    CommandPlanState::OnBoard => {}
                    other => {
                        tx.rollback().await?;
                        let why = plan.outdated_because.map(|r| format!(" ({r})")).unwrap_or_default();
                        return Err(StoreError::Rejected(format!(
                            "command plan {id} is {other}{why}; only an approved plan can be exported"
                        )));
                    }
                }
                let sql = $sql(&format!(
                    "UPDATE command_plans SET state = 'exported', exported_by = COALESCE(exported_by, $1), \
                     exported_at_us = COALESCE(exported_at_us, $2) WHERE id = $3 RETURNING {CP_COLS}"
                ));
                let row: CommandPlanRow = sqlx::query_as(&sql)
                    .bind(actor)
                    .bind(us(&at))
                    .bind(id)
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| map_write(e, "a command plan on board of this formation"))?;
                let exported = CommandPlan::try_from(row)?;
                // New commands on board: the drift flag judged the old ones; the next tracking
                // judges these.
                sqlx::query(&$sql("UPDATE formations SET drift = NULL WHERE id = $1"))
                    .bind(exported.formation_id)
                    .execute(&mut *tx)
                    .await?;
                Self::audit_in(
                    &mut tx,
                    &NewAudit {
                        actor: actor.to_owned(),
                        subject_kind: SubjectKind::CommandPlan,
                        subject_id: id,
                        detail: AuditDetail::CommandPlanExported { format },
                    },
                    &at,
                )
                .await?;
                Self::audit_replaced_in(&mut tx, actor, &replaced, id, CommandPlanState::OnBoard, &at).await?;
                tx.commit().await?;
                Ok(exported)
            }

            async fn enqueue_job(&self, j: &NewJob, at: Epoch) -> Result<Option<Job>, StoreError> {
                let sql = $sql(&format!(
                    "INSERT INTO jobs (formation_id, kind, slot_us, reason, state, attempts, max_attempts, run_after_us, created_at_us) \
                     VALUES ($1, $2, $3, $4, 'queued', 0, $5, $6, $6) ON CONFLICT (formation_id, kind, slot_us) DO NOTHING RETURNING {JOB_COLS}"
                ));
                let row: Option<JobRow> = sqlx::query_as(&sql)
                    .bind(j.formation_id)
                    .bind(j.kind.as_str())
                    .bind(us(&j.slot))
                    .bind(j.reason.as_str())
                    .bind(j.max_attempts)
                    .bind(us(&at))
                    .fetch_optional(&self.pool)
                    .await
                    .map_err(|e| map_write(e, "a job"))?;
                row.map(TryInto::try_into).transpose()
            }

            async fn has_pending_job(&self, formation_id: i64, kind: JobKind) -> Result<bool, StoreError> {
                let sql = $sql(
                    "SELECT COUNT(*) AS n FROM jobs WHERE formation_id = $1 AND kind = $2 AND state IN ('queued', 'running')",
                );
                let row = sqlx::query(&sql).bind(formation_id).bind(kind.as_str()).fetch_one(&self.pool).await?;
                let n: i64 = row.try_get("n")?;
                Ok(n > 0)
            }

            async fn claim_job(&self, owner: &str, now: Epoch, lease_until: Epoch) -> Result<Option<Job>, StoreError> {
                // One statement: the subquery picks a runnable row and (on PostgreSQL) locks it,
                // skipping rows another worker is claiming; SQLite serializes writers. A command
                // plan waits while a re-plan of its formation is due or running (commands come from the
                // freshest plan).
                let sql = $sql(&format!(
                    "UPDATE jobs SET state = 'running', lease_owner = $1, lease_expires_us = $2, attempts = attempts + 1, \
                     started_at_us = $3, finished_at_us = NULL \
                     WHERE id = (SELECT id FROM jobs AS j WHERE ((state = 'queued' AND run_after_us <= $3) \
                     OR (state = 'running' AND lease_expires_us < $3 AND attempts < max_attempts)) \
                     AND NOT (kind = 'command_plan' AND EXISTS (SELECT 1 FROM jobs AS r WHERE r.formation_id = j.formation_id \
                     AND r.kind = 'replan' AND (r.state = 'running' OR (r.state = 'queued' AND r.run_after_us <= $3)))) \
                     ORDER BY run_after_us, id LIMIT 1 {}) RETURNING {JOB_COLS}",
                    $skip_locked
                ));
                let row: Option<JobRow> = sqlx::query_as(&sql)
                    .bind(owner)
                    .bind(us(&lease_until))
                    .bind(us(&now))
                    .fetch_optional(&self.pool)
                    .await?;
                row.map(TryInto::try_into).transpose()
            }

            async fn expire_jobs(&self, now: Epoch) -> Result<u64, StoreError> {
                let sql = $sql(
                    "UPDATE jobs SET state = 'failed', finished_at_us = $1, lease_owner = NULL, \
                     error = COALESCE(error || '; ', '') || 'the worker holding the lease stopped and no attempts are left' \
                     WHERE state = 'running' AND lease_expires_us < $1 AND attempts >= max_attempts",
                );
                Ok(sqlx::query(&sql).bind(us(&now)).execute(&self.pool).await?.rows_affected())
            }

            async fn renew_lease(&self, fence: &JobFence, until: Epoch) -> Result<bool, StoreError> {
                let sql = $sql(
                    "UPDATE jobs SET lease_expires_us = $1 WHERE id = $2 AND lease_owner = $3 AND state = 'running'",
                );
                let done = sqlx::query(&sql)
                    .bind(us(&until))
                    .bind(fence.job_id)
                    .bind(&fence.owner)
                    .execute(&self.pool)
                    .await?;
                Ok(done.rows_affected() == 1)
            }

            async fn fail_job(&self, fence: &JobFence, outcome: &JobOutcome, at: Epoch) -> Result<bool, StoreError> {
                let (state, error, run_after) = match outcome {
                    JobOutcome::Retry { error, run_after } => (JobState::Queued, error, *run_after),
                    JobOutcome::Failed { error } => (JobState::Failed, error, at),
                };
                let sql = $sql(
                    "UPDATE jobs SET state = $1, error = $2, run_after_us = $3, finished_at_us = $4, lease_owner = NULL, \
                     lease_expires_us = NULL WHERE id = $5 AND lease_owner = $6 AND state = 'running'",
                );
                let done = sqlx::query(&sql)
                    .bind(state.as_str())
                    .bind(error)
                    .bind(us(&run_after))
                    .bind(us(&at))
                    .bind(fence.job_id)
                    .bind(&fence.owner)
                    .execute(&self.pool)
                    .await?;
                Ok(done.rows_affected() == 1)
            }

            async fn list_jobs(&self, formation_id: Option<i64>, limit: i64) -> Result<Vec<Job>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {JOB_COLS} FROM jobs WHERE ($1 IS NULL OR formation_id = $1) ORDER BY id DESC LIMIT $2"
                ));
                let rows: Vec<JobRow> = sqlx::query_as(&sql).bind(formation_id).bind(limit).fetch_all(&self.pool).await?;
                convert(rows)
            }

            async fn job_tallies(&self, overdue_before: Epoch) -> Result<Vec<JobTally>, StoreError> {
                // A failure is made good by a later success of the same formation and kind; the
                // correlated probe runs for failed rows only.
                let overdue = "j.state = 'queued' AND j.run_after_us < $1";
                let unresolved = "j.state = 'failed' AND NOT EXISTS (SELECT 1 FROM jobs AS s \
                     WHERE s.formation_id = j.formation_id AND s.kind = j.kind AND s.state = 'succeeded' \
                     AND s.finished_at_us >= j.finished_at_us)";
                let sql = $sql(&format!(
                    "SELECT j.formation_id, j.kind, j.state, COUNT(*) AS n, \
                     SUM(CASE WHEN {overdue} THEN 1 ELSE 0 END) AS overdue, \
                     MIN(CASE WHEN {overdue} THEN j.run_after_us END) AS oldest_overdue_us, \
                     SUM(CASE WHEN {unresolved} THEN 1 ELSE 0 END) AS unresolved, \
                     MIN(CASE WHEN {unresolved} THEN j.finished_at_us END) AS first_unresolved_us \
                     FROM jobs AS j GROUP BY j.formation_id, j.kind, j.state ORDER BY j.formation_id, j.kind, j.state",
                ));
                let rows = sqlx::query(&sql).bind(us(&overdue_before)).fetch_all(&self.pool).await?;
                rows.iter()
                    .map(|r| {
                        let kind: String = r.try_get("kind")?;
                        let state: String = r.try_get("state")?;
                        Ok(JobTally {
                            formation_id: r.try_get("formation_id")?,
                            kind: JobKind::from_str(&kind).map_err(|e| StoreError::Corrupt(format!("job kind: {e}")))?,
                            state: JobState::from_str(&state).map_err(|e| StoreError::Corrupt(format!("job state: {e}")))?,
                            count: r.try_get("n")?,
                            overdue: r.try_get::<Option<i64>, _>("overdue")?.unwrap_or(0),
                            failed_since_success: r.try_get::<Option<i64>, _>("unresolved")?.unwrap_or(0),
                            oldest_overdue_run_after: r.try_get::<Option<i64>, _>("oldest_overdue_us")?.map(Epoch::from_unix_us),
                            first_failed_since_success_at: r
                                .try_get::<Option<i64>, _>("first_unresolved_us")?
                                .map(Epoch::from_unix_us),
                        })
                    })
                    .collect()
            }

            async fn set_drift(
                &self,
                formation_id: i64,
                drift: Option<&DriftFlag>,
                audit: &NewAudit,
                at: Epoch,
            ) -> Result<(), StoreError> {
                let text = drift.map(|d| to_json("drift flag", d)).transpose()?;
                let mut tx = self.pool.begin().await?;
                sqlx::query(&$sql("UPDATE formations SET drift = $1 WHERE id = $2"))
                    .bind(text)
                    .bind(formation_id)
                    .execute(&mut *tx)
                    .await?;
                Self::audit_in(&mut tx, audit, &at).await?;
                tx.commit().await?;
                Ok(())
            }

            async fn append_audit(&self, audit: &NewAudit, at: Epoch) -> Result<(), StoreError> {
                let mut tx = self.pool.begin().await?;
                Self::audit_in(&mut tx, audit, &at).await?;
                tx.commit().await?;
                Ok(())
            }

            async fn list_audit(
                &self,
                subject_kind: Option<SubjectKind>,
                subject_id: Option<i64>,
                limit: i64,
            ) -> Result<Vec<AuditEntry>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {AUDIT_COLS} FROM audit_log WHERE ($1 IS NULL OR subject_kind = $1) \
                     AND ($2 IS NULL OR subject_id = $2) ORDER BY id DESC LIMIT $3"
                ));
                let rows: Vec<AuditRow> = sqlx::query_as(&sql)
                    .bind(subject_kind.map(|k| k.as_str()))
                    .bind(subject_id)
                    .bind(limit)
                    .fetch_all(&self.pool)
                    .await?;
                Ok(rows.into_iter().map(Into::into).collect())
            }

            async fn fleet_tracking(
                &self,
                earliest_before_us: i64,
                latest_before_us: i64,
            ) -> Result<Vec<FleetTracking>, StoreError> {
                // Each satellite's latest record, then its earliest in the window before that: one
                // probe of the covering index `tracking_in_use` each, and nothing of the records but
                // epoch and mean a leaves the database. Scalar subqueries in a derived table are
                // flattened by both planners, which evaluated the latest record's probe again for
                // every column that used it (8 probes a satellite on PostgreSQL, 3.1 ms for 100
                // satellites by pgbench): PostgreSQL joins LATERAL (0.96 ms), SQLite, which has no
                // LATERAL, joins each record by the id its probe found (0.28 against 0.49 ms).
                let window = "w.satellite_id = s.id AND w.quarantined_at_us IS NULL \
                              AND w.epoch_us >= l.epoch_us - $1 AND w.epoch_us <= l.epoch_us - $2";
                let latest = "l.satellite_id = s.id AND l.quarantined_at_us IS NULL";
                let select = "SELECT s.id, s.name, s.norad_id, l.epoch_us AS latest_epoch_us, l.mean_a_m AS latest_a_m, \
                              e.epoch_us AS earlier_epoch_us, e.mean_a_m AS earlier_a_m FROM satellites AS s";
                let sql = $sql(&if $backend == "postgres" {
                    format!(
                        "{select} \
                         LEFT JOIN LATERAL (SELECT l.epoch_us, l.mean_a_m FROM tracking_records AS l WHERE {latest} \
                         ORDER BY l.epoch_us DESC, l.id DESC LIMIT 1) AS l ON TRUE \
                         LEFT JOIN LATERAL (SELECT w.epoch_us, w.mean_a_m FROM tracking_records AS w WHERE {window} \
                         ORDER BY w.epoch_us, w.id LIMIT 1) AS e ON TRUE ORDER BY s.id"
                    )
                } else {
                    format!(
                        "{select} \
                         LEFT JOIN tracking_records AS l ON l.id = (SELECT l.id FROM tracking_records AS l WHERE {latest} \
                         ORDER BY l.epoch_us DESC, l.id DESC LIMIT 1) \
                         LEFT JOIN tracking_records AS e ON e.id = (SELECT w.id FROM tracking_records AS w WHERE {window} \
                         ORDER BY w.epoch_us, w.id LIMIT 1) ORDER BY s.id"
                    )
                });
                let rows = sqlx::query(&sql)
                    .bind(earliest_before_us)
                    .bind(latest_before_us)
                    .fetch_all(&self.pool)
                    .await?;
                let record = |r: &<$db as sqlx::Database>::Row, epoch: &str, a: &str| -> Result<Option<EpochMeanA>, StoreError> {
                    let (epoch_us, mean_a_m): (Option<i64>, Option<f64>) = (r.try_get(epoch)?, r.try_get(a)?);
                    Ok(epoch_us.zip(mean_a_m).map(|(us, mean_a_m)| EpochMeanA {
                        epoch: Epoch::from_unix_us(us),
                        mean_a_m,
                    }))
                };
                rows.iter()
                    .map(|r| {
                        Ok(FleetTracking {
                            satellite_id: r.try_get("id")?,
                            name: r.try_get("name")?,
                            norad_id: r.try_get("norad_id")?,
                            latest: record(r, "latest_epoch_us", "latest_a_m")?,
                            earlier: record(r, "earlier_epoch_us", "earlier_a_m")?,
                        })
                    })
                    .collect()
            }

            async fn list_plan_summaries(&self, formation_id: i64, limit: i64) -> Result<Vec<PlanSummary>, StoreError> {
                let field = |doc: &str, key: &str| json_field($backend, doc, key);
                let sql = $sql(&format!(
                    "SELECT p.id, p.formation_id, p.created_at_us, p.epoch_us, p.status, {} AS requested_start, \
                     {} AS accepted_stale_tracking, {} AS maneuver_orbits, {} AS period_s, {} AS predicted_completion, \
                     (SELECT a.actor FROM audit_log AS a WHERE a.subject_kind = 'plan' AND a.subject_id = p.id \
                     ORDER BY a.id DESC LIMIT 1) AS created_by \
                     FROM plans AS p WHERE p.formation_id = $1 ORDER BY p.id DESC LIMIT $2",
                    field("input", "requested_start"),
                    field("input", "accepted_stale_tracking"),
                    field("result", "maneuver_orbits"),
                    field("result", "period_s"),
                    field("result", "predicted_completion"),
                ));
                let rows = sqlx::query(&sql).bind(formation_id).bind(limit).fetch_all(&self.pool).await?;
                rows.iter()
                    .map(|r| {
                        let id: i64 = r.try_get("id")?;
                        let value = |column: &str| -> Result<Option<serde_json::Value>, StoreError> {
                            let text: Option<String> = r.try_get(column)?;
                            text.map(|t| serde_json::from_str(&t))
                                .transpose()
                                .map_err(|e| StoreError::Corrupt(format!("plan {id} {column}: {e}")))
                        };
                        let typed = |column: &str| -> Result<Option<serde_json::Value>, StoreError> {
                            Ok(value(column)?.filter(|v| !v.is_null()))
                        };
                        let decode = |column: &str, v: serde_json::Value| {
                            StoreError::Corrupt(format!("plan {id} {column}: {v} is not what a plan stores"))
                        };
                        let period: serde_json::Value = typed("period_s")?.unwrap_or_default();
                        Ok(PlanSummary {
                            id,
                            formation_id: r.try_get("formation_id")?,
                            created_at: Epoch::from_unix_us(r.try_get("created_at_us")?),
                            epoch: Epoch::from_unix_us(r.try_get("epoch_us")?),
                            status: r.try_get("status")?,
                            created_by: r.try_get("created_by")?,
                            requested_start: match typed("requested_start")? {
                                None => None,
                                Some(serde_json::Value::String(s)) => Some(s),
                                Some(v) => return Err(decode("requested_start", v)),
                            },
                            accepted_stale_tracking: match typed("accepted_stale_tracking")? {
                                None => false,
                                Some(v) => v.as_bool().ok_or_else(|| decode("accepted_stale_tracking", v.clone()))?,
                            },
                            maneuver_orbits: match typed("maneuver_orbits")? {
                                None => None,
                                Some(v) => Some(v.as_u64().ok_or_else(|| decode("maneuver_orbits", v.clone()))? as usize),
                            },
                            period_s: period.as_f64().ok_or_else(|| decode("period_s", period.clone()))?,
                            predicted_completion: match typed("predicted_completion")? {
                                None => None,
                                Some(v) => Some(
                                    serde_json::from_value::<Epoch>(v.clone()).map_err(|_| decode("predicted_completion", v))?,
                                ),
                            },
                        })
                    })
                    .collect()
            }

            async fn latest_solve_times(&self) -> Result<Vec<LatestSolve>, StoreError> {
                let sql = format!(
                    "SELECT p.formation_id, p.id, p.created_at_us, {} AS solve_time_ms, {} AS pairs_too_close FROM plans AS p \
                     WHERE p.id = (SELECT MAX(q.id) FROM plans AS q WHERE q.formation_id = p.formation_id) \
                     ORDER BY p.formation_id",
                    json_field($backend, "result", "solve_time_ms"),
                    json_field($backend, "result", "pairs_too_close")
                );
                let rows = sqlx::query(&sql).fetch_all(&self.pool).await?;
                let mut out = Vec::with_capacity(rows.len());
                for r in &rows {
                    let id: i64 = r.try_get("id")?;
                    let text: Option<String> = r.try_get("solve_time_ms")?;
                    let ms = text
                        .as_deref()
                        .and_then(|t| serde_json::from_str::<serde_json::Value>(t).ok())
                        .and_then(|v| v.as_f64());
                    // A plan without a readable solver time has no gauge; it must not fail the scrape.
                    let Some(ms) = ms else {
                        tracing::warn!(plan = id, "plan without a readable solver time");
                        continue;
                    };
                    // Absent in plans made before it was reported: none.
                    let close: Option<String> = r.try_get("pairs_too_close")?;
                    let pairs_too_close = close
                        .as_deref()
                        .and_then(|t| serde_json::from_str::<serde_json::Value>(t).ok())
                        .and_then(|v| v.as_i64())
                        .unwrap_or(0);
                    out.push(LatestSolve {
                        formation_id: r.try_get("formation_id")?,
                        plan_id: id,
                        solve_time_s: ms / 1e3,
                        pairs_too_close,
                        created_at: Epoch::from_unix_us(r.try_get("created_at_us")?),
                    });
                }
                Ok(out)
            }

            async fn drift_raised_since(&self) -> Result<Vec<DriftRaised>, StoreError> {
                // A plan clears the flag (one raised against commands on board: an export), at
                // its created_at (exported_at): the entries from then on are the current flag's.
                let sql = "SELECT f.id AS formation_id, MIN(a.at_us) AS since_us FROM formations AS f \
                     JOIN audit_log AS a ON a.subject_kind = 'formation' AND a.subject_id = f.id \
                     AND a.action = 'formation.drift' \
                     WHERE f.drift IS NOT NULL AND a.at_us >= COALESCE(CASE WHEN f.drift LIKE '%\"command_plan_id\"%' \
                     THEN (SELECT MAX(c.exported_at_us) FROM command_plans AS c WHERE c.formation_id = f.id) \
                     ELSE (SELECT MAX(p.created_at_us) FROM plans AS p WHERE p.formation_id = f.id) END, a.at_us) \
                     GROUP BY f.id ORDER BY f.id";
                let rows = sqlx::query(sql).fetch_all(&self.pool).await?;
                rows.iter()
                    .map(|r| {
                        Ok(DriftRaised {
                            formation_id: r.try_get("formation_id")?,
                            since: Epoch::from_unix_us(r.try_get("since_us")?),
                        })
                    })
                    .collect()
            }

            async fn acknowledge_alarm(&self, ack: &NewAlarmAck, audit: &NewAudit, at: Epoch) -> Result<AlarmAck, StoreError> {
                let mut tx = self.pool.begin_with($begin_write).await?;
                let existing = $sql(
                    "SELECT alarm_key, since_us, acknowledged_by, acknowledged_at_us, comment \
                     FROM alarm_acknowledgements WHERE alarm_key = $1 AND since_us = $2",
                );
                let before: Option<AlarmAckRow> = sqlx::query_as(&existing)
                    .bind(&ack.key)
                    .bind(us(&ack.since))
                    .fetch_optional(&mut *tx)
                    .await?;
                if let Some(b) = before.map(AlarmAck::from) {
                    return Err(StoreError::Conflict(format!(
                        "alarm {} (since {}) was acknowledged by {} at {} already",
                        ack.key, ack.since, b.by, b.at
                    )));
                }
                let sql = $sql(
                    "INSERT INTO alarm_acknowledgements (alarm_key, since_us, acknowledged_by, acknowledged_at_us, comment) \
                     VALUES ($1, $2, $3, $4, $5) \
                     RETURNING alarm_key, since_us, acknowledged_by, acknowledged_at_us, comment",
                );
                let row: AlarmAckRow = sqlx::query_as(&sql)
                    .bind(&ack.key)
                    .bind(us(&ack.since))
                    .bind(&ack.by)
                    .bind(us(&at))
                    .bind(&ack.comment)
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|e| map_write(e, "an acknowledgement of this occurrence"))?;
                Self::audit_in(&mut tx, audit, &at).await?;
                tx.commit().await?;
                Ok(row.into())
            }

            async fn alarm_acks(&self, keys: &[String]) -> Result<Vec<AlarmAck>, StoreError> {
                if keys.is_empty() {
                    return Ok(Vec::new());
                }
                let sql = $sql(&format!(
                    "SELECT alarm_key, since_us, acknowledged_by, acknowledged_at_us, comment \
                     FROM alarm_acknowledgements WHERE alarm_key IN ({})",
                    placeholders(keys.len())
                ));
                let mut q = sqlx::query_as::<_, AlarmAckRow>(&sql);
                for k in keys {
                    q = q.bind(k);
                }
                Ok(q.fetch_all(&self.pool).await?.into_iter().map(Into::into).collect())
            }

            async fn create_drag_estimate(
                &self,
                e: &NewDragEstimate,
                actor: &str,
                at: Epoch,
            ) -> Result<DragEstimateRecord, StoreError> {
                let sql = $sql(&format!(
                    "INSERT INTO drag_estimates (satellite_id, epoch_us, window_start_us, factor, sigma, points_used, span_s, \
                     residual_rms_m, chi2_reduced, predicted_decay_m, fitted_a_m, fitted_a_sigma_m, fitted_record_id, \
                     created_at_us, created_by) \
                     VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15) RETURNING {DRAG_COLS}"
                ));
                let mut tx = self.pool.begin().await?;
                let row: DragEstimateRow = sqlx::query_as(&sql)
                    .bind(e.satellite_id)
                    .bind(us(&e.epoch))
                    .bind(us(&e.window_start))
                    .bind(e.factor)
                    .bind(e.sigma)
                    .bind(e.points_used)
                    .bind(e.span_s)
                    .bind(e.residual_rms_m)
                    .bind(e.chi2_reduced)
                    .bind(e.predicted_decay_m)
                    .bind(e.fitted_a_m)
                    .bind(e.fitted_a_sigma_m)
                    .bind(e.fitted_record_id)
                    .bind(us(&at))
                    .bind(actor)
                    .fetch_one(&mut *tx)
                    .await
                    .map_err(|err| map_write(err, "a drag estimate"))?;
                let stored = DragEstimateRecord::from(row);
                let audit = NewAudit {
                    actor: actor.to_owned(),
                    subject_kind: SubjectKind::Satellite,
                    subject_id: stored.satellite_id,
                    detail: AuditDetail::DragEstimated {
                        estimate_id: stored.id,
                        epoch: stored.epoch,
                        factor: stored.factor,
                        sigma: stored.sigma,
                        points_used: stored.points_used,
                    },
                };
                Self::audit_in(&mut tx, &audit, &at).await?;
                tx.commit().await?;
                Ok(stored)
            }

            async fn list_drag_estimates(&self, satellite_id: i64, limit: i64) -> Result<Vec<DragEstimateRecord>, StoreError> {
                let sql = $sql(&format!(
                    "SELECT {DRAG_COLS} FROM (SELECT {DRAG_COLS} FROM drag_estimates WHERE satellite_id = $1 \
                     ORDER BY epoch_us DESC, id DESC LIMIT $2) AS newest ORDER BY epoch_us, id"
                ));
                let rows: Vec<DragEstimateRow> = sqlx::query_as(&sql)
                    .bind(satellite_id)
                    .bind(limit)
                    .fetch_all(&self.pool)
                    .await?;
                Ok(rows.into_iter().map(Into::into).collect())
            }

            async fn latest_drag_estimates(&self, satellite_ids: &[i64]) -> Result<Vec<DragEstimateRecord>, StoreError> {
                if satellite_ids.is_empty() {
                    return Ok(Vec::new());
                }
                // Per satellite, the row no other row of it follows (by epoch, then id).
                let sql = $sql(&format!(
                    "SELECT {DRAG_COLS} FROM drag_estimates AS d WHERE d.satellite_id IN ({}) AND NOT EXISTS (\
                     SELECT 1 FROM drag_estimates AS n WHERE n.satellite_id = d.satellite_id \
                     AND (n.epoch_us > d.epoch_us OR (n.epoch_us = d.epoch_us AND n.id > d.id)))",
                    placeholders(satellite_ids.len())
                ));
                let mut q = sqlx::query_as::<_, DragEstimateRow>(&sql);
                for id in satellite_ids {
                    q = q.bind(*id);
                }
                Ok(q.fetch_all(&self.pool).await?.into_iter().map(Into::into).collect())
            }
        }
    };
}

/// The JSON text of a document column's top-level field (NULL when absent), on `backend`:
/// SQLite's `->` and PostgreSQL's `json ->` both give the field's text as it was stored.
fn json_field(backend: &str, doc: &str, key: &str) -> String {
    if backend == "sqlite" {
        format!("({doc} -> '{key}')")
    } else {
        format!("(({doc})::json -> '{key}')::text")
    }
}

/// The audit entry of a create (no `before`) or an update: the fields before and after.
fn changed<T: serde::Serialize>(
    actor: &str,
    subject_kind: SubjectKind,
    subject_id: i64,
    action: AuditAction,
    before: Option<&T>,
    after: &T,
) -> Result<NewAudit, StoreError> {
    let value =
        |v: &T| serde_json::to_value(v).map_err(|e| StoreError::Corrupt(format!("audit detail: {e}")));
    Ok(NewAudit {
        actor: actor.to_owned(),
        subject_kind,
        subject_id,
        detail: AuditDetail::Changed {
            before: before.map(value).transpose()?,
            after: value(after)?,
            action,
        },
    })
}

/// One audit entry per satellite an upload stored records for (new and duplicate record ids).
fn tracking_audits(records: &[NewTrackingRecord], outcomes: &[InsertOutcome], actor: &str) -> Vec<NewAudit> {
    let mut by_sat: std::collections::BTreeMap<i64, AuditDetail> = std::collections::BTreeMap::new();
    for (r, o) in records.iter().zip(outcomes) {
        let entry = by_sat
            .entry(r.satellite_id)
            .or_insert_with(|| AuditDetail::TrackingStored {
                record_ids: Vec::new(),
                duplicate_ids: Vec::new(),
                first_epoch: r.epoch,
                last_epoch: r.epoch,
                source: r.source.clone(),
            });
        if let AuditDetail::TrackingStored {
            record_ids,
            duplicate_ids,
            first_epoch,
            last_epoch,
            ..
        } = entry
        {
            match o {
                InsertOutcome::Inserted(id) => record_ids.push(*id),
                InsertOutcome::Duplicate(id) => duplicate_ids.push(*id),
            }
            *first_epoch = (*first_epoch).min(r.epoch);
            *last_epoch = (*last_epoch).max(r.epoch);
        }
    }
    by_sat
        .into_iter()
        .map(|(subject_id, detail)| NewAudit {
            actor: actor.to_owned(),
            subject_kind: SubjectKind::Satellite,
            subject_id,
            detail,
        })
        .collect()
}

/// Bind a satellite's fields as $1..$7 (name, norad_id, cospar_id, mass, C_d, areas).
fn bind_satellite<'q, DB: sqlx::Database, O>(
    q: sqlx::query::QueryAs<'q, DB, O, <DB as sqlx::Database>::Arguments<'q>>,
    s: &'q SatelliteFields,
) -> sqlx::query::QueryAs<'q, DB, O, <DB as sqlx::Database>::Arguments<'q>>
where
    String: sqlx::Encode<'q, DB> + sqlx::Type<DB>,
    Option<String>: sqlx::Encode<'q, DB> + sqlx::Type<DB>,
    Option<i64>: sqlx::Encode<'q, DB> + sqlx::Type<DB>,
    f64: sqlx::Encode<'q, DB> + sqlx::Type<DB>,
{
    q.bind(&s.name)
        .bind(s.norad_id)
        .bind(&s.cospar_id)
        .bind(s.mass_kg)
        .bind(s.drag_coefficient)
        .bind(s.area_high_m2)
        .bind(s.area_low_m2)
}

impl_storage!(
    SqliteStore,
    sqlx::Sqlite,
    sqlite_sql,
    "sqlite",
    "../migrations/sqlite",
    "",
    "BEGIN IMMEDIATE"
);
impl_storage!(
    PostgresStore,
    sqlx::Postgres,
    pg_sql,
    "postgres",
    "../migrations/postgres",
    "FOR UPDATE SKIP LOCKED",
    "BEGIN"
);
impl_account_store!(SqliteStore, sqlx::Sqlite, sqlite_sql, "BEGIN IMMEDIATE");
impl_account_store!(PostgresStore, sqlx::Postgres, pg_sql, "BEGIN");

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::SqliteStore;

    #[test]
    fn the_entry_columns_are_selected_in_the_order_the_entry_row_reads_them() {
        let selected: Vec<&str> = super::ENTRY_COLS.split(", ").collect();
        assert_eq!(selected, super::super::rows::TRACKING_ENTRY_COLUMNS);
        assert!(super::TRK_COLS.starts_with(super::ENTRY_COLS));
    }

    #[tokio::test]
    async fn every_sqlite_connection_syncs_the_wal_at_each_commit() {
        // SQLite's documented values: PRAGMA synchronous 0 OFF, 1 NORMAL, 2 FULL, 3 EXTRA; in WAL
        // mode FULL is what makes a committed transaction durable across power loss.
        let dir = tempfile::tempdir().unwrap();
        let store = SqliteStore::connect(dir.path().join("d.db").to_str().unwrap())
            .await
            .unwrap();
        for _ in 0..3 {
            let mut conn = store.pool.acquire().await.unwrap();
            let (level,): (i64,) = sqlx::query_as("PRAGMA synchronous")
                .fetch_one(&mut *conn)
                .await
                .unwrap();
            let (mode,): (String,) = sqlx::query_as("PRAGMA journal_mode")
                .fetch_one(&mut *conn)
                .await
                .unwrap();
            assert_eq!((level, mode.as_str()), (2, "wal"));
        }
    }
}
