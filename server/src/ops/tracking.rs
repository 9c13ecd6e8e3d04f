//! Tracking ingest: parse an upload in one of the formats, derive each record's mean elements,
//! match records to satellites (catalog number, then name), store them in one transaction with
//! duplicates reported, and let the drift watch compare the new states with the plans. One bad
//! record never sinks the batch: each gets its own line in the report.

use std::collections::{BTreeSet, HashMap};
use std::sync::atomic::Ordering;

use serde::Serialize;
use sha2::{Digest, Sha256};

use flight_dynamics::constants::R_EARTH_M;
use flight_dynamics::mean_elements::MeanElements;

use super::{Abandoned, Context, OpsError, drift, satellites};
use crate::ingest::{BodyFormat, RecordError, check_record};
use crate::model::Epoch;
use crate::model::actor::Actor;
use crate::model::tracking::{
    InsertOutcome, NewTrackingRecord, Quarantine, QuarantineReason, TrackingEntry, TrackingRecord,
};

/// What became of one record.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RecordStatus {
    /// Stored.
    Accepted,
    /// Already stored (the same verbatim record).
    Duplicate,
    /// Not stored; see the error.
    Rejected,
}

/// One record's line in the report.
#[derive(Debug, Clone, Serialize)]
pub struct RecordReport {
    /// Position in the upload (0-based).
    pub index: usize,
    /// Line of its start in the upload (1-based).
    pub line: usize,
    /// What became of it.
    pub status: RecordStatus,
    /// The satellite it was matched to.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub satellite_id: Option<i64>,
    /// The stored record.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub record_id: Option<i64>,
    /// Its epoch.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub epoch: Option<Epoch>,
    /// Why it was rejected.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<RecordError>,
}

/// The report of an upload.
#[derive(Debug, Clone, Serialize)]
pub struct IngestReport {
    /// The format it was read as.
    pub format: BodyFormat,
    /// Records stored.
    pub accepted: usize,
    /// Records already stored.
    pub duplicate: usize,
    /// Records refused.
    pub rejected: usize,
    /// Every record.
    pub records: Vec<RecordReport>,
}

fn rejected(index: usize, epoch: Option<Epoch>, error: RecordError) -> RecordReport {
    RecordReport {
        index,
        line: error.line,
        status: RecordStatus::Rejected,
        satellite_id: None,
        record_id: None,
        epoch,
        error: Some(error),
    }
}

impl IngestReport {
    /// Nothing in the upload could be read or stored (every record rejected): the client's
    /// upload is unusable as a whole, and the API answers 422 with this report inside.
    #[must_use]
    pub fn nothing_read(&self) -> bool {
        self.accepted == 0 && self.duplicate == 0
    }
}

/// Ingest an upload read as `format`, labelled with `source`, as `actor` (audited per satellite).
pub async fn ingest(
    ctx: &Context,
    text: String,
    format: BodyFormat,
    source: Option<String>,
    actor: &Actor,
) -> Result<IngestReport, OpsError> {
    let source = source.filter(|s| !s.trim().is_empty());
    if let Some(s) = &source {
        crate::model::check_printable("source", s)?;
        if s.chars().count() > 256 {
            return Err(OpsError::invalid("source", "must be at most 256 characters"));
        }
    }
    // Epochs are judged on the service clock, never the wall clock.
    let now = ctx.now();
    // Parsing, SGP4 and the mean-element averaging are CPU work: off the async runtime. What the
    // physics forbids is refused record by record before the averaging (`ingest::physics`).
    // Nothing can abort a blocking task: when this future is dropped (the client went away, the
    // deadline passed), the worker sees the flag at its next record and stops. Each record goes
    // through `ingest::check_record`, as `ingest::read_checked` (the fuzz targets') does.
    let abandoned = Abandoned::default();
    let (stop, metrics) = (abandoned.flag(), ctx.metrics.clone());
    let parsed = tokio::task::spawn_blocking(move || {
        let records = format.parse(&text);
        let mut out = Vec::with_capacity(records.len());
        for r in records {
            if stop.load(Ordering::Relaxed) {
                metrics.abandoned_ingests.fetch_add(1, Ordering::Relaxed);
                return None;
            }
            out.push(r.and_then(|p| check_record(p, now)));
        }
        Some(out)
    })
    .await
    .map_err(|e| OpsError::Internal(format!("ingest worker: {e}")))?
    .ok_or_else(|| OpsError::Internal("ingest abandoned".into()))?;
    let parsed = if parsed.is_empty() {
        // Nothing at all in the body: one rejection, so the report says why.
        vec![Err(RecordError {
            line: 1,
            column: None,
            field: Some("body".into()),
            message: format!("no {format} records found"),
        })]
    } else {
        parsed
    };

    // Match records to satellites by catalog number, then by name.
    let mut by_norad: HashMap<i64, Option<i64>> = HashMap::new();
    let mut by_name: HashMap<String, Option<i64>> = HashMap::new();
    let mut reports = Vec::with_capacity(parsed.len());
    let mut to_insert = Vec::new();
    let mut slots = Vec::new();
    for (index, r) in parsed.into_iter().enumerate() {
        let (p, mean) = match r {
            Ok(v) => v,
            Err(error) => {
                reports.push(rejected(index, None, error));
                continue;
            }
        };
        let mut sat = None;
        if let Some(c) = p.catalog {
            sat = match by_norad.get(&c) {
                Some(v) => *v,
                None => {
                    let v = ctx.store.satellite_by_norad(c).await?.map(|s| s.id);
                    by_norad.insert(c, v);
                    v
                }
            };
        }
        if sat.is_none()
            && let Some(n) = &p.name
        {
            sat = match by_name.get(n) {
                Some(v) => *v,
                None => {
                    let v = ctx.store.satellite_by_name(n).await?.map(|s| s.id);
                    by_name.insert(n.clone(), v);
                    v
                }
            };
        }
        let Some(satellite_id) = sat else {
            let what = match (p.catalog, &p.name) {
                (Some(c), Some(n)) => format!("catalog number {c} or name {n:?}"),
                (Some(c), None) => format!("catalog number {c}"),
                (None, Some(n)) => format!("name {n:?}"),
                (None, None) => "no identity".into(),
            };
            reports.push(rejected(
                index,
                Some(p.epoch),
                RecordError {
                    line: p.line,
                    column: None,
                    field: Some("satellite".into()),
                    message: format!("no satellite with {what}; create it first"),
                },
            ));
            continue;
        };
        let raw_sha256 = format!(
            "{:x}",
            Sha256::digest(format!("{}\n{}", p.format, p.raw).as_bytes())
        );
        slots.push(reports.len());
        reports.push(RecordReport {
            index,
            line: p.line,
            status: RecordStatus::Accepted,
            satellite_id: Some(satellite_id),
            record_id: None,
            epoch: Some(p.epoch),
            error: None,
        });
        to_insert.push(NewTrackingRecord {
            satellite_id,
            format: p.format,
            source: source.clone(),
            raw: p.raw,
            raw_sha256,
            epoch: p.epoch,
            frame: p.frame,
            mean,
        });
    }
    let outcomes = if to_insert.is_empty() {
        Vec::new()
    } else {
        ctx.store
            .insert_tracking(&to_insert, ctx.now(), actor.as_str())
            .await?
    };
    for (slot, outcome) in slots.into_iter().zip(outcomes) {
        let rep = &mut reports[slot];
        match outcome {
            InsertOutcome::Inserted(id) => rep.record_id = Some(id),
            InsertOutcome::Duplicate(id) => {
                rep.record_id = Some(id);
                rep.status = RecordStatus::Duplicate;
            }
        }
    }
    // New tracking may depart from a plan's prediction.
    let touched: BTreeSet<i64> = reports
        .iter()
        .filter(|r| r.status == RecordStatus::Accepted)
        .filter_map(|r| r.satellite_id)
        .collect();
    if !touched.is_empty() {
        drift::check_after_ingest(ctx, &touched).await;
    }
    let count = |s: RecordStatus| reports.iter().filter(|r| r.status == s).count();
    let (accepted, duplicate, rejected) = (
        count(RecordStatus::Accepted),
        count(RecordStatus::Duplicate),
        count(RecordStatus::Rejected),
    );
    ctx.metrics
        .ingested_records
        .fetch_add(accepted as u64, Ordering::Relaxed);
    ctx.metrics
        .rejected_records
        .fetch_add(rejected as u64, Ordering::Relaxed);
    Ok(IngestReport {
        format,
        accepted,
        duplicate,
        rejected,
        records: reports,
    })
}

/// Mean elements as shown, degrees and km at the edge.
#[derive(Debug, Clone, Serialize)]
pub struct MeanElementsView {
    /// Mean a [m].
    pub a_m: f64,
    /// a − R_E [km].
    pub altitude_km: f64,
    /// Mean e.
    pub e: f64,
    /// Mean i [deg].
    pub inclination_deg: f64,
    /// Mean Ω [deg].
    pub raan_deg: f64,
    /// Mean argument of latitude [deg].
    pub arg_latitude_deg: f64,
}

impl From<MeanElements> for MeanElementsView {
    fn from(m: MeanElements) -> Self {
        Self {
            a_m: m.a_m,
            altitude_km: (m.a_m - R_EARTH_M) / 1e3,
            e: m.e,
            inclination_deg: m.i_rad.to_degrees(),
            raan_deg: m.raan_rad.to_degrees(),
            arg_latitude_deg: m.theta_rad.to_degrees(),
        }
    }
}

/// A stored state as shown.
#[derive(Debug, Clone, Serialize)]
pub struct StateView {
    /// The tracking record.
    pub record_id: i64,
    /// Its epoch.
    pub epoch: Epoch,
    /// What it is.
    pub format: crate::model::tracking::RecordFormat,
    /// The frame of the original data.
    pub frame: String,
    /// Where it came from.
    pub source: Option<String>,
    /// When it was received.
    pub received_at: Epoch,
    /// Its mean elements.
    pub mean_elements: MeanElementsView,
    /// Set while an operator holds it out of states, drift and planning (null when in use).
    pub quarantine: Option<Quarantine>,
}

impl From<TrackingEntry> for StateView {
    fn from(r: TrackingEntry) -> Self {
        Self {
            record_id: r.id,
            epoch: r.epoch,
            format: r.format,
            frame: r.frame,
            source: r.source,
            received_at: r.received_at,
            mean_elements: r.mean.into(),
            quarantine: r.quarantine,
        }
    }
}

impl From<TrackingRecord> for StateView {
    fn from(r: TrackingRecord) -> Self {
        TrackingEntry::from(r).into()
    }
}

/// A quarantine request: why.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuarantineInput {
    /// Why the record is held out of use.
    pub reason: Option<String>,
}

/// Hold a tracking record out of states, drift and planning, as `actor` with a reason (kept,
/// audited, shown in the satellite's tracking list), until [`release`].
pub async fn quarantine(
    ctx: &Context,
    record_id: i64,
    input: QuarantineInput,
    actor: &Actor,
) -> Result<StateView, OpsError> {
    let reason = QuarantineReason::parse(input.reason.as_deref())?;
    let r = ctx
        .store
        .quarantine_tracking(record_id, reason.as_str(), actor.as_str(), ctx.now())
        .await?;
    drift::check_after_ingest(ctx, &BTreeSet::from([r.record.satellite_id])).await;
    Ok(r.into())
}

/// Put a quarantined record back in use, as `actor`.
pub async fn release(ctx: &Context, record_id: i64, actor: &Actor) -> Result<StateView, OpsError> {
    let r = ctx
        .store
        .release_tracking(record_id, actor.as_str(), ctx.now())
        .await?;
    drift::check_after_ingest(ctx, &BTreeSet::from([r.record.satellite_id])).await;
    Ok(r.into())
}

/// [`states`] as its JSON array, from the rendered lists kept until the satellite's tracking
/// revision moves (see [`super::states_cache`]).
pub async fn states_json(
    ctx: &Context,
    satellite_id: i64,
    from: Option<Epoch>,
    to: Option<Epoch>,
) -> Result<bytes::Bytes, OpsError> {
    check_window(from.as_ref(), to.as_ref())?;
    // The revision before the records: what is rendered is then at least as new as the key says.
    let revision = ctx
        .store
        .tracking_revision(satellite_id)
        .await?
        .ok_or_else(|| OpsError::NotFound(format!("satellite {satellite_id} does not exist")))?;
    let key = (
        satellite_id,
        from.as_ref().map_or(i64::MIN, Epoch::unix_us),
        to.as_ref().map_or(i64::MAX, Epoch::unix_us),
    );
    if let Some(json) = ctx.states.get(key, revision) {
        return Ok(json);
    }
    let rows = ctx.store.tracking_entries(satellite_id, from, to).await?;
    let views: Vec<StateView> = rows.into_iter().map(StateView::from).collect();
    let json = bytes::Bytes::from(
        serde_json::to_vec(&views).map_err(|e| OpsError::Internal(format!("rendering states: {e}")))?,
    );
    ctx.states.put(key, revision, json.clone());
    Ok(json)
}

fn check_window(from: Option<&Epoch>, to: Option<&Epoch>) -> Result<(), OpsError> {
    match (from, to) {
        (Some(f), Some(t)) if f > t => Err(OpsError::invalid("from", "must not be after to")),
        _ => Ok(()),
    }
}

/// A satellite's tracked states with from ≤ epoch ≤ to, quarantined ones included (marked).
pub async fn states(
    ctx: &Context,
    satellite_id: i64,
    from: Option<Epoch>,
    to: Option<Epoch>,
) -> Result<Vec<StateView>, OpsError> {
    check_window(from.as_ref(), to.as_ref())?;
    let rows = ctx.store.tracking_entries(satellite_id, from, to).await?;
    // Records name their satellite (a foreign key): only an empty answer can mean there is none,
    // so the common case costs one query, not two.
    if rows.is_empty() {
        satellites::get(ctx, satellite_id).await?;
    }
    Ok(rows.into_iter().map(StateView::from).collect())
}
