//! Rows as the database holds them (integers for instants, text for enums and documents), read
//! with `sqlx::FromRow`, and their conversion to the domain types. Conversions refuse what does
//! not decode (`StoreError::Corrupt`) rather than guess.

use serde::Serialize;
use serde::de::DeserializeOwned;

use flight_dynamics::mean_elements::MeanElements;

use super::StoreError;
use crate::model::Epoch;
use crate::model::alarm::AlarmAck;
use crate::model::audit::AuditEntry;
use crate::model::command_plan::{CommandDocument, CommandPlan};
use crate::model::drag::DragEstimateRecord;
use crate::model::drift::DriftFlag;
use crate::model::formation::{Formation, FormationSpec, MemberTarget};
use crate::model::job::Job;
use crate::model::plan::{Plan, PlanInput, PlanResult};
use crate::model::satellite::{Satellite, SatelliteFields};
use crate::model::tracking::{NewTrackingRecord, Quarantine, TrackingEntry, TrackingRecord};

/// A document as stored (JSON text).
pub(super) fn to_json<T: Serialize>(what: &str, v: &T) -> Result<String, StoreError> {
    serde_json::to_string(v).map_err(|e| StoreError::Corrupt(format!("{what}: {e}")))
}

fn from_json<T: DeserializeOwned>(what: &str, text: &str) -> Result<T, StoreError> {
    serde_json::from_str(text).map_err(|e| StoreError::Corrupt(format!("{what}: {e}")))
}

fn parsed<T: std::str::FromStr>(what: &str, text: &str) -> Result<T, StoreError>
where
    T::Err: std::fmt::Display,
{
    text.parse()
        .map_err(|e| StoreError::Corrupt(format!("{what}: {e}")))
}

fn at(us: i64) -> Epoch {
    Epoch::from_unix_us(us)
}

/// `satellites`.
#[derive(Debug, sqlx::FromRow)]
pub(super) struct SatelliteRow {
    id: i64,
    name: String,
    norad_id: Option<i64>,
    cospar_id: Option<String>,
    mass_kg: f64,
    drag_coefficient: f64,
    area_high_m2: f64,
    area_low_m2: f64,
    created_at_us: i64,
    updated_at_us: i64,
}

impl From<SatelliteRow> for Satellite {
    fn from(r: SatelliteRow) -> Self {
        Self {
            id: r.id,
            fields: SatelliteFields {
                name: r.name,
                norad_id: r.norad_id,
                cospar_id: r.cospar_id,
                mass_kg: r.mass_kg,
                drag_coefficient: r.drag_coefficient,
                area_high_m2: r.area_high_m2,
                area_low_m2: r.area_low_m2,
            },
            created_at: at(r.created_at_us),
            updated_at: at(r.updated_at_us),
        }
    }
}

/// `tracking_records`: the entry and the verbatim record.
#[derive(Debug, sqlx::FromRow)]
pub(super) struct TrackingRow {
    #[sqlx(flatten)]
    entry: TrackingEntryRow,
    raw: String,
    raw_sha256: String,
}

impl TryFrom<TrackingRow> for TrackingRecord {
    type Error = StoreError;
    fn try_from(r: TrackingRow) -> Result<Self, StoreError> {
        let e = TrackingEntry::try_from(r.entry)?;
        Ok(Self {
            id: e.id,
            record: NewTrackingRecord {
                satellite_id: e.satellite_id,
                format: e.format,
                source: e.source,
                raw: r.raw,
                raw_sha256: r.raw_sha256,
                epoch: e.epoch,
                frame: e.frame,
                mean: e.mean,
            },
            received_at: e.received_at,
            quarantine: e.quarantine,
        })
    }
}

/// `tracking_records` without the verbatim record and its hash: the first columns of every query
/// that reads it, in the order of `entry_cols!` in `sql`.
#[derive(Debug)]
pub(super) struct TrackingEntryRow {
    id: i64,
    satellite_id: i64,
    format: String,
    source: Option<String>,
    epoch_us: i64,
    frame: String,
    mean_a_m: f64,
    mean_e: f64,
    mean_i_rad: f64,
    mean_raan_rad: f64,
    mean_theta_rad: f64,
    mean_argp_rad: Option<f64>,
    received_at_us: i64,
    quarantined_at_us: Option<i64>,
    quarantined_by: Option<String>,
    quarantine_reason: Option<String>,
}

/// The columns of [`TrackingEntryRow`], in the order it reads them (a test holds `entry_cols!` to it).
#[cfg(test)]
pub(super) const TRACKING_ENTRY_COLUMNS: [&str; 16] = [
    "id",
    "satellite_id",
    "format",
    "source",
    "epoch_us",
    "frame",
    "mean_a_m",
    "mean_e",
    "mean_i_rad",
    "mean_raan_rad",
    "mean_theta_rad",
    "mean_argp_rad",
    "received_at_us",
    "quarantined_at_us",
    "quarantined_by",
    "quarantine_reason",
];

// By position, not by name: a year of one satellite's states is 365 rows of 16 columns, and
// looking each column up by name was a tenth of the states list's decoding. Types are still
// checked column by column.
impl<'r, R: sqlx::Row> sqlx::FromRow<'r, R> for TrackingEntryRow
where
    usize: sqlx::ColumnIndex<R>,
    i64: sqlx::Decode<'r, R::Database> + sqlx::Type<R::Database>,
    f64: sqlx::Decode<'r, R::Database> + sqlx::Type<R::Database>,
    String: sqlx::Decode<'r, R::Database> + sqlx::Type<R::Database>,
{
    fn from_row(row: &'r R) -> Result<Self, sqlx::Error> {
        Ok(Self {
            id: row.try_get(0)?,
            satellite_id: row.try_get(1)?,
            format: row.try_get(2)?,
            source: row.try_get(3)?,
            epoch_us: row.try_get(4)?,
            frame: row.try_get(5)?,
            mean_a_m: row.try_get(6)?,
            mean_e: row.try_get(7)?,
            mean_i_rad: row.try_get(8)?,
            mean_raan_rad: row.try_get(9)?,
            mean_theta_rad: row.try_get(10)?,
            mean_argp_rad: row.try_get(11)?,
            received_at_us: row.try_get(12)?,
            quarantined_at_us: row.try_get(13)?,
            quarantined_by: row.try_get(14)?,
            quarantine_reason: row.try_get(15)?,
        })
    }
}

impl TryFrom<TrackingEntryRow> for TrackingEntry {
    type Error = StoreError;
    fn try_from(r: TrackingEntryRow) -> Result<Self, StoreError> {
        Ok(Self {
            id: r.id,
            satellite_id: r.satellite_id,
            format: parsed("tracking record format", &r.format)?,
            source: r.source,
            epoch: at(r.epoch_us),
            frame: r.frame,
            mean: MeanElements {
                a_m: r.mean_a_m,
                e: r.mean_e,
                i_rad: r.mean_i_rad,
                raan_rad: r.mean_raan_rad,
                theta_rad: r.mean_theta_rad,
                argp_rad: r.mean_argp_rad,
            },
            received_at: at(r.received_at_us),
            quarantine: r.quarantined_at_us.map(|t| Quarantine {
                by: r.quarantined_by.unwrap_or_default(),
                reason: r.quarantine_reason.unwrap_or_default(),
                at: at(t),
            }),
        })
    }
}

/// `formations`: the name and chief are columns (a unique index, a foreign key); the other fields
/// are the JSON document `spec`.
#[derive(Debug, sqlx::FromRow)]
pub(super) struct FormationRow {
    id: i64,
    name: String,
    chief_id: i64,
    spec: String,
    created_at_us: i64,
    updated_at_us: i64,
    drift: Option<String>,
}

/// The JSON document of a formation's fields: all but the name and the chief, which are columns.
pub(super) fn formation_document(spec: &FormationSpec<MemberTarget>) -> Result<String, StoreError> {
    let mut v =
        serde_json::to_value(spec).map_err(|e| StoreError::Corrupt(format!("formation spec: {e}")))?;
    if let Some(o) = v.as_object_mut() {
        o.remove("name");
        o.remove("chief_id");
    }
    Ok(v.to_string())
}

impl TryFrom<FormationRow> for Formation {
    type Error = StoreError;
    fn try_from(r: FormationRow) -> Result<Self, StoreError> {
        let what = format!("formation {} spec", r.id);
        let mut doc: serde_json::Value = from_json(&what, &r.spec)?;
        let o = doc
            .as_object_mut()
            .ok_or_else(|| StoreError::Corrupt(format!("{what}: not an object")))?;
        o.insert("name".into(), r.name.into());
        o.insert("chief_id".into(), r.chief_id.into());
        let spec = serde_json::from_value(doc).map_err(|e| StoreError::Corrupt(format!("{what}: {e}")))?;
        Ok(Self {
            id: r.id,
            spec,
            drift: r
                .drift
                .as_deref()
                .map(|d| from_json::<DriftFlag>(&format!("formation {} drift", r.id), d))
                .transpose()?,
            created_at: at(r.created_at_us),
            updated_at: at(r.updated_at_us),
        })
    }
}

/// `plans`.
#[derive(Debug, sqlx::FromRow)]
pub(super) struct PlanRow {
    id: i64,
    formation_id: i64,
    created_at_us: i64,
    epoch_us: i64,
    status: String,
    input: String,
    result: String,
}

impl TryFrom<PlanRow> for Plan {
    type Error = StoreError;
    fn try_from(r: PlanRow) -> Result<Self, StoreError> {
        Ok(Self {
            input: from_json::<PlanInput>(&format!("plan {} input", r.id), &r.input)?,
            result: from_json::<PlanResult>(&format!("plan {} result", r.id), &r.result)?,
            id: r.id,
            formation_id: r.formation_id,
            created_at: at(r.created_at_us),
            epoch: at(r.epoch_us),
            status: r.status,
        })
    }
}

/// `command_plans`.
#[derive(Debug, sqlx::FromRow)]
pub(super) struct CommandPlanRow {
    id: i64,
    formation_id: i64,
    plan_id: i64,
    state: String,
    start_us: i64,
    end_us: i64,
    document: String,
    created_at_us: i64,
    created_by: String,
    approved_by: Option<String>,
    approved_at_us: Option<i64>,
    exported_by: Option<String>,
    exported_at_us: Option<i64>,
    superseded_by: Option<i64>,
    superseded_at_us: Option<i64>,
}

impl TryFrom<CommandPlanRow> for CommandPlan {
    type Error = StoreError;
    fn try_from(r: CommandPlanRow) -> Result<Self, StoreError> {
        Ok(Self {
            document: from_json::<CommandDocument>(&format!("command plan {} document", r.id), &r.document)?,
            state: crate::model::command_plan::CommandPlanState::from_stored(&r.state)
                .ok_or_else(|| StoreError::Corrupt(format!("command plan {} state {:?}", r.id, r.state)))?,
            id: r.id,
            formation_id: r.formation_id,
            plan_id: r.plan_id,
            start: at(r.start_us),
            end: at(r.end_us),
            created_at: at(r.created_at_us),
            created_by: r.created_by,
            approved_by: r.approved_by,
            approved_at: r.approved_at_us.map(at),
            exported_by: r.exported_by,
            exported_at: r.exported_at_us.map(at),
            replaced_by: r.superseded_by,
            replaced_at: r.superseded_at_us.map(at),
            outdated_because: None,
        })
    }
}

/// `jobs`.
#[derive(Debug, sqlx::FromRow)]
pub(super) struct JobRow {
    id: i64,
    formation_id: i64,
    kind: String,
    slot_us: i64,
    reason: String,
    state: String,
    attempts: i64,
    max_attempts: i64,
    run_after_us: i64,
    lease_owner: Option<String>,
    lease_expires_us: Option<i64>,
    error: Option<String>,
    plan_id: Option<i64>,
    command_plan_id: Option<i64>,
    created_at_us: i64,
    started_at_us: Option<i64>,
    finished_at_us: Option<i64>,
}

impl TryFrom<JobRow> for Job {
    type Error = StoreError;
    fn try_from(r: JobRow) -> Result<Self, StoreError> {
        Ok(Self {
            id: r.id,
            formation_id: r.formation_id,
            kind: parsed("job kind", &r.kind)?,
            slot: at(r.slot_us),
            reason: parsed("job reason", &r.reason)?,
            state: parsed("job state", &r.state)?,
            attempts: r.attempts,
            max_attempts: r.max_attempts,
            run_after: at(r.run_after_us),
            error: r.error,
            plan_id: r.plan_id,
            command_plan_id: r.command_plan_id,
            created_at: at(r.created_at_us),
            started_at: r.started_at_us.map(at),
            finished_at: r.finished_at_us.map(at),
            lease_owner: r.lease_owner,
            lease_expires_at: r.lease_expires_us.map(at),
        })
    }
}

/// `audit_log`.
#[derive(Debug, sqlx::FromRow)]
pub(super) struct AuditRow {
    id: i64,
    at_us: i64,
    actor: String,
    action: String,
    subject_kind: String,
    subject_id: i64,
    detail: String,
}

impl From<AuditRow> for AuditEntry {
    fn from(r: AuditRow) -> Self {
        Self {
            id: r.id,
            at: at(r.at_us),
            actor: r.actor,
            action: r.action,
            subject_kind: r.subject_kind,
            subject_id: r.subject_id,
            // Details are informative: an entry whose detail no longer parses is still shown.
            detail: serde_json::from_str(&r.detail).unwrap_or(serde_json::Value::Null),
        }
    }
}

#[derive(sqlx::FromRow)]
pub(super) struct AlarmAckRow {
    alarm_key: String,
    since_us: i64,
    acknowledged_by: String,
    acknowledged_at_us: i64,
    comment: Option<String>,
}

impl From<AlarmAckRow> for AlarmAck {
    fn from(r: AlarmAckRow) -> Self {
        Self {
            key: r.alarm_key,
            since: at(r.since_us),
            by: r.acknowledged_by,
            at: at(r.acknowledged_at_us),
            comment: r.comment,
        }
    }
}

#[derive(sqlx::FromRow)]
pub(super) struct DragEstimateRow {
    id: i64,
    satellite_id: i64,
    epoch_us: i64,
    window_start_us: i64,
    factor: f64,
    sigma: f64,
    points_used: i64,
    span_s: f64,
    residual_rms_m: f64,
    chi2_reduced: f64,
    predicted_decay_m: f64,
    fitted_a_m: Option<f64>,
    fitted_a_sigma_m: Option<f64>,
    fitted_record_id: Option<i64>,
    created_at_us: i64,
    created_by: String,
}

impl From<DragEstimateRow> for DragEstimateRecord {
    fn from(r: DragEstimateRow) -> Self {
        Self {
            id: r.id,
            satellite_id: r.satellite_id,
            epoch: at(r.epoch_us),
            window_start: at(r.window_start_us),
            factor: r.factor,
            sigma: r.sigma,
            points_used: r.points_used,
            span_s: r.span_s,
            residual_rms_m: r.residual_rms_m,
            chi2_reduced: r.chi2_reduced,
            predicted_decay_m: r.predicted_decay_m,
            fitted_a_m: r.fitted_a_m,
            fitted_a_sigma_m: r.fitted_a_sigma_m,
            fitted_record_id: r.fitted_record_id,
            created_at: at(r.created_at_us),
            created_by: r.created_by,
        }
    }
}

/// A list of rows converted, the first failure reported.
pub(super) fn convert<R, T: TryFrom<R, Error = StoreError>>(rows: Vec<R>) -> Result<Vec<T>, StoreError> {
    rows.into_iter().map(T::try_from).collect()
}

/// A list of rows converted, those that do not decode left out and logged: for the lists the
/// scheduler, the drift watch and the fleet walk, where one unreadable row must not stop the rest.
pub(super) fn convert_readable<R, T: TryFrom<R, Error = StoreError>>(rows: Vec<R>, what: &str) -> Vec<T> {
    rows.into_iter()
        .filter_map(|r| {
            T::try_from(r)
                .map_err(|e| tracing::error!(error = %e, "unreadable {what} left out"))
                .ok()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_formation_stored_by_the_first_release_still_reads() {
        // The spec document as b2d41ad wrote it: ten fields, no placement, cadence or drift ones.
        let row = FormationRow {
            id: 1,
            name: "pair".into(),
            chief_id: 1,
            spec: r#"{"members":[{"satellite_id":2,"dtheta_f_deg":0.0,"l":1}],"da_min_km":-10.0,"da_max_km":10.0,"u_min":0.2,"u_max":1.0,"horizon_orbits":1000,"w_theta":1.0,"replan_every_hours":24.0,"replan_at_utc":"02:00","altitude_floor_km":250.0}"#.into(),
            created_at_us: 0,
            updated_at_us: 0,
            drift: None,
        };
        let f = Formation::try_from(row).unwrap();
        assert_eq!(
            (f.spec.name.as_str(), f.spec.chief_id, f.spec.members[0].l),
            ("pair", 1, 1)
        );
        assert_eq!(f.spec.command_plan_weekday.as_str(), "monday");
        assert!((f.spec.placement_center_deg - 180.0).abs() < 1e-12);
        // Written back, the columns stay out of the document.
        let doc: serde_json::Value = serde_json::from_str(&formation_document(&f.spec).unwrap()).unwrap();
        assert!(doc.get("name").is_none() && doc.get("chief_id").is_none());
    }

    #[test]
    fn a_plan_stored_before_eclipse_caps_and_raan_predictions_still_reads() {
        // The documents as 0a0d483 wrote them: no u_caps, no draan_deg.
        let row = PlanRow {
            id: 7,
            formation_id: 1,
            created_at_us: 1_790_000_000_000_000,
            epoch_us: 1_789_000_000_000_000,
            status: "solved".into(),
            input: r#"{"epoch":"2026-09-09T00:26:40.000000Z","chief_tracking_record_id":1,"tracking_record_ids":[2],"reference_altitude_km":440.0,"reference_inclination_deg":51.5,"density_kg_m3":2.5e-12,"initial":[{"satellite_id":2,"dtheta_deg":0.0,"da_m":-100.0,"draan_deg":0.0,"target_dtheta_deg":360.0}]}"#.into(),
            result: r#"{"status":"solved","objective":1.0,"iterations":10,"solve_time_ms":5.0,"period_s":5600.0,"maneuver_orbits":700,"predicted_completion":"2026-10-24T00:00:00.000000Z","satellite_ids":[1,2],"u":[[0.2],[1.0]],"node_orbits":[0.0,1.0],"dtheta_deg":[[0.0,0.1]],"da_m":[[-100.0,-90.0]],"max_dynamics_residual_rad":1e-12,"max_dynamics_residual_m":1e-9}"#.into(),
        };
        let p = Plan::try_from(row).unwrap();
        assert_eq!(p.input.u_caps, crate::model::plan::UCaps::Uncapped);
        assert!(p.result.draan_deg.is_empty());
        // Shown as it was: no draan_deg key.
        let shown = serde_json::to_value(&p).unwrap();
        assert!(shown["result"].get("draan_deg").is_none());
        assert_eq!(shown["input"]["u_caps"], "none");
    }
}
