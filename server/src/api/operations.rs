//! Operations views: jobs, the audit log, the fleet at a glance, and a formation's measured
//! history.

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use serde::{Deserialize, Serialize};

use flight_dynamics::constants::R_EARTH_M;

use super::formations::{Relative, carry, coefficients, formation_or_404, parse_spec};
use super::{Actor, ApiError, AppState, JsonBody, QueryParams, parse_id};
use crate::schedule::DAY_US;
use crate::storage::{Job, NewJob};
use crate::time::{iso, parse_iso_us};

/// A job on the wire.
#[derive(Debug, Serialize)]
pub struct JobView {
    id: i64,
    formation_id: i64,
    kind: String,
    slot: String,
    reason: String,
    state: String,
    attempts: i64,
    max_attempts: i64,
    run_after: String,
    error: Option<String>,
    plan_id: Option<i64>,
    command_plan_id: Option<i64>,
    created_at: String,
    started_at: Option<String>,
    finished_at: Option<String>,
    lease_owner: Option<String>,
    lease_expires_at: Option<String>,
}

/// The view of a job.
#[must_use]
pub fn job_view(j: &Job) -> JobView {
    JobView {
        id: j.id,
        formation_id: j.formation_id,
        kind: j.kind.clone(),
        slot: iso(j.slot_us),
        reason: j.reason.clone(),
        state: j.state.clone(),
        attempts: j.attempts,
        max_attempts: j.max_attempts,
        run_after: iso(j.run_after_us),
        error: j.error.clone(),
        plan_id: j.plan_id,
        command_plan_id: j.command_plan_id,
        created_at: iso(j.created_at_us),
        started_at: j.started_at_us.map(iso),
        finished_at: j.finished_at_us.map(iso),
        lease_owner: j.lease_owner.clone(),
        lease_expires_at: j.lease_expires_us.map(iso),
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JobsQuery {
    formation_id: Option<i64>,
    limit: Option<i64>,
}

fn limit(l: Option<i64>, default: i64, max: i64) -> Result<i64, ApiError> {
    match l {
        None => Ok(default),
        Some(v) if (1..=max).contains(&v) => Ok(v),
        Some(_) => Err(ApiError::field("limit", format!("must be in 1..{max}"))),
    }
}

/// `GET /api/v1/jobs`.
pub async fn jobs(
    State(state): State<AppState>,
    QueryParams(q): QueryParams<JobsQuery>,
) -> Result<Json<Vec<JobView>>, ApiError> {
    let n = limit(q.limit, 50, 500)?;
    Ok(Json(
        state
            .store
            .list_jobs(q.formation_id, n)
            .await?
            .iter()
            .map(job_view)
            .collect(),
    ))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QueueInput {
    formation_id: i64,
    kind: String,
}

/// `POST /api/v1/jobs`: queue a re-plan or a command plan now (reason `manual`).
pub async fn queue_job(
    State(state): State<AppState>,
    actor: Actor,
    JsonBody(input): JsonBody<QueueInput>,
) -> Result<(StatusCode, Json<JobView>), ApiError> {
    let who = actor.required()?;
    if !matches!(input.kind.as_str(), "replan" | "command_plan") {
        return Err(ApiError::field("kind", "must be replan or command_plan"));
    }
    formation_or_404(&state, input.formation_id).await.map_err(|_| {
        ApiError::field(
            "formation_id",
            format!("formation {} does not exist", input.formation_id),
        )
    })?;
    let now = state.clock.now_us();
    let job = state
        .store
        .enqueue_job(
            &NewJob {
                formation_id: input.formation_id,
                kind: input.kind.clone(),
                slot_us: now,
                reason: "manual".into(),
                max_attempts: crate::scheduler::MAX_ATTEMPTS,
            },
            now,
        )
        .await?
        .ok_or_else(|| {
            ApiError::Conflict("a job for this formation and kind was queued at this instant".into())
        })?;
    state
        .store
        .append_audit(
            &crate::storage::NewAudit {
                actor: who.to_owned(),
                action: "job.queue".into(),
                subject_kind: "formation".into(),
                subject_id: input.formation_id,
                detail: serde_json::json!({"job_id": job.id, "kind": input.kind}).to_string(),
            },
            now,
        )
        .await?;
    Ok((StatusCode::ACCEPTED, Json(job_view(&job))))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AuditQuery {
    subject_kind: Option<String>,
    subject_id: Option<i64>,
    limit: Option<i64>,
}

/// An audit entry on the wire.
#[derive(Debug, Serialize)]
pub struct AuditView {
    id: i64,
    at: String,
    actor: String,
    action: String,
    subject_kind: String,
    subject_id: i64,
    detail: serde_json::Value,
}

/// `GET /api/v1/audit`.
pub async fn audit(
    State(state): State<AppState>,
    QueryParams(q): QueryParams<AuditQuery>,
) -> Result<Json<Vec<AuditView>>, ApiError> {
    let n = limit(q.limit, 100, 1000)?;
    if let Some(k) = &q.subject_kind
        && !matches!(k.as_str(), "command_plan" | "plan" | "formation")
    {
        return Err(ApiError::field(
            "subject_kind",
            "must be command_plan, plan or formation",
        ));
    }
    let rows = state
        .store
        .list_audit(q.subject_kind.as_deref(), q.subject_id, n)
        .await?;
    Ok(Json(
        rows.into_iter()
            .map(|a| AuditView {
                id: a.id,
                at: iso(a.at_us),
                actor: a.entry.actor,
                action: a.entry.action,
                subject_kind: a.entry.subject_kind,
                subject_id: a.entry.subject_id,
                detail: serde_json::from_str(&a.entry.detail).unwrap_or(serde_json::Value::Null),
            })
            .collect(),
    ))
}

#[derive(Debug, Serialize)]
pub struct Attitude {
    mode: String,
    since: String,
    command_plan_id: i64,
}

#[derive(Debug, Serialize)]
pub struct FleetEntry {
    satellite_id: i64,
    name: String,
    norad_id: Option<i64>,
    latest_tracking_epoch: Option<String>,
    tracking_age_s: Option<f64>,
    mean_altitude_km: Option<f64>,
    /// d(mean a)/dt from the tracking of the last three days [m/day] (negative: decaying).
    decay_rate_m_per_day: Option<f64>,
    attitude: Option<Attitude>,
}

/// `GET /api/v1/fleet`: every satellite with its latest tracking, decay and current attitude
/// (from the latest exported command plan).
pub async fn fleet(State(state): State<AppState>) -> Result<Json<Vec<FleetEntry>>, ApiError> {
    let now = state.clock.now_us();
    let exported = state.store.latest_exported_command_plans().await?;
    let docs: Vec<(i64, serde_json::Value)> = exported
        .iter()
        .filter_map(|cp| serde_json::from_str(&cp.document).ok().map(|d| (cp.id, d)))
        .collect();
    let mut out = Vec::new();
    for sat in state.store.list_satellites().await? {
        let latest = state.store.latest_tracking(sat.id).await?;
        let decay = match &latest {
            Some(t) => {
                let e = t.record.epoch_us;
                let older = state
                    .store
                    .tracking_between(sat.id, e - 3 * DAY_US, e - DAY_US / 4)
                    .await?;
                older.first().map(|o| {
                    (t.record.mean.a_m - o.record.mean.a_m) / ((e - o.record.epoch_us) as f64 / DAY_US as f64)
                })
            }
            None => None,
        };
        let mut attitude = None;
        for (cp_id, doc) in docs.iter().rev() {
            let Some(sats) = doc["satellites"].as_array() else {
                continue;
            };
            let Some(s) = sats.iter().find(|s| s["satellite_id"].as_i64() == Some(sat.id)) else {
                continue;
            };
            let current = s["commands"].as_array().and_then(|cmds| {
                cmds.iter().rfind(|c| {
                    c["time"]
                        .as_str()
                        .and_then(|t| parse_iso_us(t).ok())
                        .is_some_and(|t| t <= now)
                })
            });
            if let Some(c) = current {
                attitude = Some(Attitude {
                    mode: c["command"].as_str().unwrap_or("LOW_DRAG").to_owned(),
                    since: c["time"].as_str().unwrap_or_default().to_owned(),
                    command_plan_id: *cp_id,
                });
                break;
            }
        }
        out.push(FleetEntry {
            satellite_id: sat.id,
            name: sat.fields.name.clone(),
            norad_id: sat.fields.norad_id,
            latest_tracking_epoch: latest.as_ref().map(|t| iso(t.record.epoch_us)),
            tracking_age_s: latest.as_ref().map(|t| (now - t.record.epoch_us) as f64 * 1e-6),
            mean_altitude_km: latest.as_ref().map(|t| (t.record.mean.a_m - R_EARTH_M) / 1e3),
            decay_rate_m_per_day: decay,
            attitude,
        });
    }
    Ok(Json(out))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HistoryQuery {
    from: Option<String>,
    to: Option<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct HistoryPoint {
    epoch: String,
    dtheta_deg: f64,
    draan_deg: f64,
    da_m: f64,
    distance_km: f64,
}

#[derive(Debug, Serialize)]
pub struct MemberHistory {
    satellite_id: i64,
    points: Vec<HistoryPoint>,
}

#[derive(Debug, Serialize)]
pub struct History {
    formation_id: i64,
    from: String,
    to: String,
    members: Vec<MemberHistory>,
}

/// `GET /api/v1/formations/{id}/history`: each member's measured relative state at each of its
/// tracking epochs, against the chief's latest earlier tracking carried to that epoch (default:
/// the last 30 days; at most 2000 points per member, evenly thinned).
pub async fn history(
    State(state): State<AppState>,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<HistoryQuery>,
) -> Result<Json<History>, ApiError> {
    let id = parse_id(&id, "formation")?;
    let f = formation_or_404(&state, id).await?;
    let spec = parse_spec(&f)?;
    let to = match &q.to {
        Some(t) => parse_iso_us(t).map_err(|e| ApiError::field("to", e))?,
        None => state.clock.now_us(),
    };
    let from = match &q.from {
        Some(t) => parse_iso_us(t).map_err(|e| ApiError::field("from", e))?,
        None => to - 30 * DAY_US,
    };
    if from >= to {
        return Err(ApiError::field("from", "must be before to"));
    }
    let chief = state
        .store
        .get_satellite(f.chief_id)
        .await?
        .ok_or_else(|| ApiError::Internal("chief vanished".into()))?;
    let chief_t = state
        .store
        .tracking_between(chief.id, from - 2 * DAY_US, to)
        .await?;
    let (u_min, u_max, ..) = spec.bounds();
    let mut members = Vec::new();
    let coeffs = match chief_t.last() {
        Some(c) => Some(coefficients(&chief, &c.record.mean, u_min, u_max)?),
        None => None,
    };
    for sid in spec.member_ids() {
        let mut points = Vec::new();
        if let Some(c) = coeffs {
            let decay = c.k3_m_per_s.abs() * u_min;
            for t in state.store.tracking_between(sid, from, to).await? {
                let e = t.record.epoch_us;
                let Some(ref_c) = chief_t
                    .iter()
                    .rev()
                    .find(|c| c.record.epoch_us <= e)
                    .or_else(|| chief_t.first())
                else {
                    continue;
                };
                let cm = carry(
                    &ref_c.record.mean,
                    (e - ref_c.record.epoch_us) as f64 * 1e-6,
                    decay,
                );
                let r = Relative::between(&cm, &t.record.mean, c.k4);
                points.push(HistoryPoint {
                    epoch: iso(e),
                    dtheta_deg: r.dtheta_rad.to_degrees(),
                    draan_deg: r.draan_rad.to_degrees(),
                    da_m: r.da_m,
                    distance_km: r.distance_m / 1e3,
                });
            }
        }
        if points.len() > 2000 {
            let step = points.len() as f64 / 2000.0;
            points = (0..2000)
                .filter_map(|k| points.get((k as f64 * step) as usize).cloned())
                .collect();
        }
        members.push(MemberHistory {
            satellite_id: sid,
            points,
        });
    }
    Ok(Json(History {
        formation_id: id,
        from: iso(from),
        to: iso(to),
        members,
    }))
}
