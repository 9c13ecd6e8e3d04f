//! Weekly command plans: a plan's drag ratios turned into time-tagged HIGH_DRAG / LOW_DRAG commands
//! per satellite, with their lifecycle (draft → approved → exported → superseded) and exports
//! (JSON, CSV, Open MCT plan).

use std::f64::consts::PI;

use axum::Json;
use axum::body::Bytes;
use axum::extract::{Path, State};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};

use flight_dynamics::commands::{
    DragSchedule, MeanOrbitState, MeanTrack, Placement, Timeline, TimelineSettings, build_timeline,
};
use flight_dynamics::propagator::AttitudeMode;
use flight_dynamics::sun::{TT_MINUS_UTC_S, sun_position_m};

use super::formations::{FormationSpec, coefficients, formation_or_404, parse_spec};
use super::plans::PlanResult;
use super::{Actor, ApiError, AppState, QueryParams, parse_id};
use crate::schedule::DAY_US;
use crate::storage::{JobFence, StoredCommandPlan, StoredPlan};
use crate::time::{iso, mjd_utc, parse_iso_us};

/// Unit vector to the Sun at `t_s` seconds since the Unix epoch (UTC), mean equator and equinox
/// of date (the Astronomical Almanac's low-precision Sun).
#[must_use]
pub fn sun_unit_at(t_s: f64) -> [f64; 3] {
    let mjd_tt = mjd_utc((t_s * 1e6) as i64) + TT_MINUS_UTC_S / 86_400.0;
    let s = sun_position_m(mjd_tt);
    let n = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
    [s[0] / n, s[1] / n, s[2] / n]
}

/// One command on the wire.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CommandView {
    time: String,
    command: String,
    orbit: i64,
    duty: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Interval {
    start: String,
    end: String,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct PassView {
    start: String,
    end: String,
    orbit: i64,
    planned_u: f64,
    commanded_u: f64,
    adjusted: bool,
}

/// A satellite's part of a command plan.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SatelliteCommands {
    satellite_id: i64,
    name: String,
    norad_id: Option<i64>,
    tracking_record_id: i64,
    commands: Vec<CommandView>,
    commands_count: usize,
    high_drag_s: f64,
    planned_high_drag_s: f64,
    owed_high_drag_s: f64,
    /// Passes whose commanded u differs from the plan (the dwell rule or the eclipse moved drag).
    adjusted_passes: usize,
    /// Largest |commanded − planned| / planned u over the other passes.
    max_pass_drag_error: f64,
    eclipses: Vec<Interval>,
    passes: Vec<PassView>,
}

/// The stored document.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CommandDocument {
    placement: serde_json::Value,
    min_dwell_s: f64,
    eclipse_margin_s: f64,
    shadow_model: String,
    sun_model: String,
    satellites: Vec<SatelliteCommands>,
}

/// The API view.
#[derive(Debug, Serialize)]
pub struct CommandPlanView {
    id: i64,
    formation_id: i64,
    plan_id: i64,
    state: String,
    start: String,
    end: String,
    created_at: String,
    created_by: String,
    approved_by: Option<String>,
    approved_at: Option<String>,
    exported_by: Option<String>,
    exported_at: Option<String>,
    superseded_by: Option<i64>,
    superseded_at: Option<String>,
    #[serde(flatten)]
    document: CommandDocument,
}

fn document(cp: &StoredCommandPlan) -> Result<CommandDocument, ApiError> {
    serde_json::from_str(&cp.document)
        .map_err(|e| ApiError::Internal(format!("command plan {} document: {e}", cp.id)))
}

/// The view of a stored command plan.
pub fn view(cp: &StoredCommandPlan) -> Result<CommandPlanView, ApiError> {
    Ok(CommandPlanView {
        id: cp.id,
        formation_id: cp.formation_id,
        plan_id: cp.plan_id,
        state: cp.state.clone(),
        start: iso(cp.start_us),
        end: iso(cp.end_us),
        created_at: iso(cp.created_at_us),
        created_by: cp.created_by.clone(),
        approved_by: cp.approved_by.clone(),
        approved_at: cp.approved_at_us.map(iso),
        exported_by: cp.exported_by.clone(),
        exported_at: cp.exported_at_us.map(iso),
        superseded_by: cp.superseded_by,
        superseded_at: cp.superseded_at_us.map(iso),
        document: document(cp)?,
    })
}

fn placement_of(spec: &FormationSpec) -> Placement {
    if spec.placement == "eclipse_only" {
        Placement::EclipseOnly
    } else {
        Placement::ArgumentOfLatitude {
            center_rad: spec.placement_center_deg.to_radians(),
        }
    }
}

fn iso_s(t_s: f64) -> String {
    iso((t_s * 1e6).round() as i64)
}

/// What one satellite's timeline needs, gathered before the CPU work.
struct SatelliteInput {
    satellite_id: i64,
    name: String,
    norad_id: Option<i64>,
    tracking_record_id: i64,
    initial: MeanOrbitState,
    k3_m_per_s: f64,
    schedule: DragSchedule,
}

/// Quantize a stored plan into a command plan over [start, end) (not stored yet).
pub(crate) async fn compute(
    state: &AppState,
    formation_id: i64,
    plan: &StoredPlan,
    start_us: i64,
    end_us: i64,
    created_by: &str,
) -> Result<StoredCommandPlan, ApiError> {
    let formation = formation_or_404(state, formation_id).await?;
    let spec = parse_spec(&formation)?;
    if plan.formation_id != formation_id {
        return Err(ApiError::field(
            "plan_id",
            format!("plan {} belongs to formation {}", plan.id, plan.formation_id),
        ));
    }
    if start_us < plan.epoch_us {
        return Err(ApiError::field(
            "start",
            format!(
                "the window starts before the plan's epoch {}; plan again or start later",
                iso(plan.epoch_us)
            ),
        ));
    }
    let result: PlanResult = serde_json::from_str(&plan.result)
        .map_err(|e| ApiError::Internal(format!("plan {} result: {e}", plan.id)))?;
    let (u_min, u_max, ..) = spec.bounds();
    let mut inputs = Vec::new();
    for (row, &sid) in result.satellite_ids.iter().enumerate() {
        let sat = state
            .store
            .get_satellite(sid)
            .await?
            .ok_or_else(|| ApiError::Unprocessable {
                field: "plan_id".into(),
                detail: format!("satellite {sid} of the plan no longer exists"),
            })?;
        // The latest tracking at or before the start: the track runs forward from it.
        let t = state
            .store
            .tracking_between(sid, start_us - 30 * DAY_US, start_us)
            .await?
            .pop()
            .ok_or_else(|| ApiError::Unprocessable {
                field: "start".into(),
                detail: format!("satellite {sid} has no tracking in the 30 days before the window's start"),
            })?;
        let mean = t.record.mean;
        let c = coefficients(&sat, &mean, u_min, u_max)?;
        inputs.push(SatelliteInput {
            satellite_id: sid,
            name: sat.fields.name.clone(),
            norad_id: sat.fields.norad_id,
            tracking_record_id: t.id,
            initial: MeanOrbitState {
                t_s: t.record.epoch_us as f64 * 1e-6,
                a_m: mean.a_m,
                e: mean.e,
                i_rad: mean.i_rad,
                raan_rad: mean.raan_rad,
                theta_rad: mean.theta_rad,
            },
            k3_m_per_s: c.k3_m_per_s,
            schedule: DragSchedule {
                t0_s: plan.epoch_us as f64 * 1e-6,
                period_s: result.period_s,
                u: result.u.get(row).cloned().unwrap_or_default(),
                hold_u: u_min,
            },
        });
    }
    let settings = TimelineSettings {
        placement: placement_of(&spec),
        eclipse_margin_s: spec.eclipse_margin_s,
        min_dwell_s: spec.min_dwell_s,
        u_min,
        u_max,
        step_s: 30.0,
    };
    let (start_s, end_s) = (start_us as f64 * 1e-6, end_us as f64 * 1e-6);
    let period_s = result.period_s;
    // A week of mean-orbit propagation and shadow search per satellite: CPU work, off the runtime.
    let satellites = tokio::task::spawn_blocking(move || {
        inputs
            .into_iter()
            .map(|s| {
                let track = MeanTrack::propagate(
                    &s.initial,
                    s.k3_m_per_s,
                    &s.schedule,
                    end_s + 2.0 * period_s,
                    30.0,
                );
                let tl = build_timeline(&track, &s.schedule, &sun_unit_at, start_s, end_s, &settings)
                    .map_err(|e| ApiError::field("formation", e.to_string()))?;
                Ok(satellite_commands(&s, &tl))
            })
            .collect::<Result<Vec<_>, ApiError>>()
    })
    .await
    .map_err(|e| ApiError::Internal(format!("command worker: {e}")))??;
    let placement = match settings.placement {
        Placement::EclipseOnly => serde_json::json!({"mode": "eclipse_only"}),
        Placement::ArgumentOfLatitude { center_rad } => serde_json::json!({
            "mode": "argument_of_latitude",
            "center_deg": (center_rad * 180.0 / PI),
        }),
    };
    let doc = CommandDocument {
        placement,
        min_dwell_s: spec.min_dwell_s,
        eclipse_margin_s: spec.eclipse_margin_s,
        shadow_model: "cylindrical (radius R_E, no penumbra)".into(),
        sun_model: "Astronomical Almanac low-precision Sun (0.01°)".into(),
        satellites,
    };
    Ok(StoredCommandPlan {
        id: 0,
        formation_id,
        plan_id: plan.id,
        state: "draft".into(),
        start_us,
        end_us,
        document: serde_json::to_string(&doc).map_err(|e| ApiError::Internal(e.to_string()))?,
        created_at_us: state.clock.now_us(),
        created_by: created_by.to_owned(),
        approved_by: None,
        approved_at_us: None,
        exported_by: None,
        exported_at_us: None,
        superseded_by: None,
        superseded_at_us: None,
    })
}

fn satellite_commands(s: &SatelliteInput, tl: &Timeline) -> SatelliteCommands {
    let mode = |m: AttitudeMode| match m {
        AttitudeMode::HighDrag => "HIGH_DRAG",
        AttitudeMode::LowDrag => "LOW_DRAG",
    };
    let max_err = tl
        .passes
        .iter()
        .filter(|p| !p.adjusted)
        .map(|p| (p.commanded_u - p.planned_u).abs() / p.planned_u)
        .fold(0.0, f64::max);
    SatelliteCommands {
        satellite_id: s.satellite_id,
        name: s.name.clone(),
        norad_id: s.norad_id,
        tracking_record_id: s.tracking_record_id,
        commands: tl
            .commands
            .iter()
            .map(|c| CommandView {
                time: iso_s(c.t_s),
                command: mode(c.mode).into(),
                orbit: c.orbit,
                duty: c.duty,
            })
            .collect(),
        commands_count: tl.commands.len(),
        high_drag_s: tl.high_drag_s,
        planned_high_drag_s: tl.planned_high_drag_s,
        owed_high_drag_s: tl.owed_high_drag_s,
        adjusted_passes: tl.passes.iter().filter(|p| p.adjusted).count(),
        max_pass_drag_error: max_err,
        eclipses: tl
            .eclipses
            .iter()
            .map(|(a, b)| Interval {
                start: iso_s(*a),
                end: iso_s(*b),
            })
            .collect(),
        passes: tl
            .passes
            .iter()
            .map(|p| PassView {
                start: iso_s(p.start_s),
                end: iso_s(p.end_s),
                orbit: p.orbit,
                planned_u: p.planned_u,
                commanded_u: p.commanded_u,
                adjusted: p.adjusted,
            })
            .collect(),
    }
}

/// The scheduler's weekly command plan: from the formation's latest plan, stored only while the
/// job's lease is held.
pub(crate) async fn command_plan_for_job(
    state: &AppState,
    formation_id: i64,
    start_us: i64,
    fence: &JobFence,
) -> Result<Option<StoredCommandPlan>, ApiError> {
    let formation = formation_or_404(state, formation_id).await?;
    let spec = parse_spec(&formation)?;
    let plan = latest_plan(state, formation_id).await?;
    // The week is the slot's; a plan made from tracking newer than the slot (after downtime, or
    // a drift re-plan just after it) starts the commands at its epoch, on the next whole minute.
    let end_us = start_us + spec.command_plan_days * DAY_US;
    let start_us = start_us.max((plan.epoch_us + 59_999_999) / 60_000_000 * 60_000_000);
    if start_us >= end_us {
        return Err(ApiError::field(
            "start",
            "the latest plan's epoch is after the window's end",
        ));
    }
    let cp = compute(state, formation_id, &plan, start_us, end_us, "scheduler").await?;
    Ok(state.store.create_command_plan(&cp, Some(fence)).await?)
}

async fn latest_plan(state: &AppState, formation_id: i64) -> Result<StoredPlan, ApiError> {
    state
        .store
        .list_plans(formation_id, 1)
        .await?
        .into_iter()
        .next()
        .ok_or_else(|| ApiError::Unprocessable {
            field: "plan_id".into(),
            detail: format!(
                "formation {formation_id} has no plan yet; POST /api/v1/formations/{formation_id}/plans first"
            ),
        })
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct CreateInput {
    plan_id: Option<i64>,
    start: Option<String>,
    days: Option<i64>,
}

/// `POST /api/v1/formations/{id}/command-plans`: a draft from the latest (or a named) plan.
pub async fn create(
    State(state): State<AppState>,
    actor: Actor,
    Path(id): Path<String>,
    body: Bytes,
) -> Result<(StatusCode, Json<CommandPlanView>), ApiError> {
    let who = actor.required()?;
    let id = parse_id(&id, "formation")?;
    let f = formation_or_404(&state, id).await?;
    let spec = parse_spec(&f)?;
    let input: CreateInput = if body.iter().all(u8::is_ascii_whitespace) {
        CreateInput::default()
    } else {
        serde_json::from_slice(&body).map_err(|e| {
            let text = e.to_string();
            match text.split('`').nth(1) {
                Some(field) if text.contains("field `") => ApiError::field(field, text.clone()),
                _ => ApiError::BadRequest(format!("the body must be a JSON object: {text}")),
            }
        })?
    };
    let plan = match input.plan_id {
        Some(pid) => state
            .store
            .get_plan(pid)
            .await?
            .ok_or_else(|| ApiError::field("plan_id", format!("plan {pid} does not exist")))?,
        None => latest_plan(&state, id).await?,
    };
    let start_us = match &input.start {
        Some(s) => parse_iso_us(s).map_err(|e| ApiError::field("start", e))?,
        // Default: the next whole minute.
        None => (state.clock.now_us() / 60_000_000 + 1) * 60_000_000,
    };
    let days = input.days.unwrap_or(spec.command_plan_days);
    if !(1..=14).contains(&days) {
        return Err(ApiError::field("days", "must be an integer in 1..14"));
    }
    let cp = compute(&state, id, &plan, start_us, start_us + days * DAY_US, who).await?;
    let stored = state
        .store
        .create_command_plan(&cp, None)
        .await?
        .ok_or_else(|| ApiError::Internal("command plan insert returned nothing".into()))?;
    Ok((StatusCode::CREATED, Json(view(&stored)?)))
}

/// `GET /api/v1/formations/{id}/command-plans`.
pub async fn list(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<Vec<CommandPlanView>>, ApiError> {
    let id = parse_id(&id, "formation")?;
    formation_or_404(&state, id).await?;
    Ok(Json(
        state
            .store
            .list_command_plans(id)
            .await?
            .iter()
            .map(view)
            .collect::<Result<_, _>>()?,
    ))
}

async fn one(state: &AppState, raw: &str) -> Result<StoredCommandPlan, ApiError> {
    let id = parse_id(raw, "command plan")?;
    state
        .store
        .get_command_plan(id)
        .await?
        .ok_or_else(|| ApiError::NotFound(format!("command plan {id} does not exist")))
}

/// `GET /api/v1/command-plans/{id}`.
pub async fn get_one(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<CommandPlanView>, ApiError> {
    Ok(Json(view(&one(&state, &id).await?)?))
}

/// `POST /api/v1/command-plans/{id}/approve`: by someone other than its creator.
pub async fn approve(
    State(state): State<AppState>,
    actor: Actor,
    Path(id): Path<String>,
) -> Result<Json<CommandPlanView>, ApiError> {
    let who = actor.required()?;
    let cp = one(&state, &id).await?;
    if cp.created_by == who {
        return Err(ApiError::Forbidden(format!(
            "command plan {} was created by {who}; another operator must approve it",
            cp.id
        )));
    }
    let approved = state
        .store
        .approve_command_plan(cp.id, who, state.clock.now_us())
        .await?;
    Ok(Json(view(&approved)?))
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExportQuery {
    format: Option<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Format {
    Json,
    Csv,
    OpenMct,
}

fn format_of(q: &ExportQuery) -> Result<Format, ApiError> {
    match q.format.as_deref().unwrap_or("json") {
        "json" => Ok(Format::Json),
        "csv" => Ok(Format::Csv),
        "openmct" => Ok(Format::OpenMct),
        other => Err(ApiError::field(
            "format",
            format!("{other:?} is not a format: json, csv or openmct"),
        )),
    }
}

/// `POST /api/v1/command-plans/{id}/export?format=…`: record the export (uplink) of an approved
/// plan and return the file.
pub async fn export(
    State(state): State<AppState>,
    actor: Actor,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<ExportQuery>,
) -> Result<Response, ApiError> {
    let who = actor.required()?;
    let format = format_of(&q)?;
    let cp = one(&state, &id).await?;
    let name = match format {
        Format::Json => "json",
        Format::Csv => "csv",
        Format::OpenMct => "openmct",
    };
    let exported = state
        .store
        .export_command_plan(cp.id, who, name, state.clock.now_us())
        .await?;
    render(&state, &exported, format).await
}

/// `GET /api/v1/command-plans/{id}/export?format=…`: the file of a plan already exported.
pub async fn download(
    State(state): State<AppState>,
    Path(id): Path<String>,
    QueryParams(q): QueryParams<ExportQuery>,
) -> Result<Response, ApiError> {
    let format = format_of(&q)?;
    let cp = one(&state, &id).await?;
    if cp.exported_at_us.is_none() {
        return Err(ApiError::Conflict(format!(
            "command plan {} is {} and has not been exported; an approved plan is exported with POST",
            cp.id, cp.state
        )));
    }
    render(&state, &cp, format).await
}

async fn render(state: &AppState, cp: &StoredCommandPlan, format: Format) -> Result<Response, ApiError> {
    let doc = document(cp)?;
    let formation = formation_or_404(state, cp.formation_id).await?;
    let (body, content_type, ext) = match format {
        Format::Json => {
            let v = serde_json::json!({
                "command_plan_id": cp.id,
                "formation_id": cp.formation_id,
                "formation": formation.name,
                "plan_id": cp.plan_id,
                "state": cp.state,
                "start": iso(cp.start_us),
                "end": iso(cp.end_us),
                "approved_by": cp.approved_by,
                "approved_at": cp.approved_at_us.map(iso),
                "exported_at": cp.exported_at_us.map(iso),
                "placement": doc.placement,
                "satellites": doc.satellites.iter().map(|s| serde_json::json!({
                    "satellite_id": s.satellite_id,
                    "name": s.name,
                    "norad_id": s.norad_id,
                    "commands": s.commands,
                })).collect::<Vec<_>>(),
            });
            let text = serde_json::to_string_pretty(&v).map_err(|e| ApiError::Internal(e.to_string()))?;
            (text, "application/json", "json")
        }
        Format::Csv => {
            let mut out = String::from("satellite,norad_id,time_utc,command,orbit,duty\n");
            for s in &doc.satellites {
                for c in &s.commands {
                    out.push_str(&format!(
                        "{},{},{},{},{},{:.6}\n",
                        csv_field(&s.name),
                        s.norad_id.map(|n| n.to_string()).unwrap_or_default(),
                        c.time,
                        c.command,
                        c.orbit,
                        c.duty
                    ));
                }
            }
            (out, "text/csv; charset=utf-8", "csv")
        }
        Format::OpenMct => {
            // Open MCT's plan format: one group per satellite, each attitude interval an
            // activity with start and end in ms since the Unix epoch.
            let mut groups = serde_json::Map::new();
            for s in &doc.satellites {
                let group = match s.norad_id {
                    Some(n) => format!("{} ({n})", s.name),
                    None => s.name.clone(),
                };
                let mut acts = Vec::new();
                for (k, c) in s.commands.iter().enumerate() {
                    let start = parse_iso_us(&c.time).unwrap_or(cp.start_us) / 1000;
                    let end = s
                        .commands
                        .get(k + 1)
                        .map_or(cp.end_us, |n| parse_iso_us(&n.time).unwrap_or(cp.end_us))
                        / 1000;
                    let high = c.command == "HIGH_DRAG";
                    acts.push(serde_json::json!({
                        "name": c.command,
                        "start": start,
                        "end": end,
                        "type": group,
                        "color": if high { "#c0392b" } else { "#2e86c1" },
                        "textColor": "#ffffff",
                    }));
                }
                groups.insert(group, serde_json::Value::Array(acts));
            }
            let text = serde_json::to_string_pretty(&serde_json::Value::Object(groups))
                .map_err(|e| ApiError::Internal(e.to_string()))?;
            (text, "application/json", "openmct.json")
        }
    };
    let mut resp = (StatusCode::OK, body).into_response();
    let h = resp.headers_mut();
    h.insert(header::CONTENT_TYPE, HeaderValue::from_static(content_type));
    if let Ok(v) = HeaderValue::from_str(&format!("attachment; filename=\"command-plan-{}.{ext}\"", cp.id)) {
        h.insert(header::CONTENT_DISPOSITION, v);
    }
    Ok(resp)
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}
