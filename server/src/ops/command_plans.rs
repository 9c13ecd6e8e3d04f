//! Command plans: a stored plan's drag ratios turned into time-tagged HIGH_DRAG / LOW_DRAG
//! commands per satellite over a window that starts in the plan's first orbit, their lifecycle
//! (draft → approved by a second operator → on board once exported → replaced when another is
//! exported; outdated when the plan or the formation moved on) and their exports (JSON, CSV, an
//! Open MCT plan).
//!
//! Each pass's HIGH_DRAG duty is the plan's u on the satellite's own physical scale, LOW_DRAG
//! being u = A_low/A_high and HIGH_DRAG u = 1; the week's mean orbit is carried from the plan's
//! start state with the propagator's decay, so that the passes and eclipses are where the
//! satellite will be.

use std::sync::Arc;

use serde::Serialize;

use flight_dynamics::ExponentialAtmosphere;
use flight_dynamics::decay::decay_model;
use flight_dynamics::mean_elements::MeanElements;
use flight_dynamics::mean_track::{Decay, DragSchedule, MeanState, MeanTrack};
use flight_dynamics::propagator::AttitudeMode;
use flight_dynamics::sun::sun_direction;
use flight_dynamics::timeline::{Placement, Timeline, TimelineSettings, build_timeline};

use super::plans::{check_tracking_age, check_u_bounds, latest, plan_for_job};
use super::{Context, OpsError, page_limit};
use crate::model::Epoch;
use crate::model::actor::Actor;
pub use crate::model::command_plan::ExportFormat;
use crate::model::command_plan::{
    CommandDocument, CommandEntry, CommandPlan, Interval, NewCommandPlan, PassEntry, PlacementRecord,
    SatelliteCommands,
};
use crate::model::formation::Formation;
use crate::model::job::JobFence;
use crate::model::plan::Plan;

/// What a client asks of a new command plan; every field optional.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CommandPlanRequest {
    /// The plan to quantize (default: the formation's latest).
    pub plan_id: Option<i64>,
    /// Start of the window (default: the next whole minute at or after both now and the plan's
    /// start). It must lie in the plan's first orbit and not in the past.
    pub start: Option<Epoch>,
    /// Days covered (default: the formation's `command_plan_days`).
    pub days: Option<i64>,
    /// Make it even from tracking older than the limit.
    #[serde(default)]
    pub accept_stale_tracking: bool,
}

/// What one satellite's timeline needs, gathered before the CPU work.
struct SatelliteInput {
    satellite_id: i64,
    name: String,
    norad_id: Option<i64>,
    tracking_record_id: i64,
    tracking_epoch: Epoch,
    tracking_age_s: f64,
    low_drag_ratio: f64,
    drag_factor: Option<crate::model::drag::DragFactorUsed>,
    initial: MeanState,
    decay: Decay,
    schedule: DragSchedule,
}

/// The first whole minute at or after `t`.
pub(super) fn next_minute(t: &Epoch) -> Epoch {
    Epoch::from_unix_us((t.unix_us() + 59_999_999).div_euclid(60_000_000) * 60_000_000)
}

/// The window's start: in the plan's first orbit, not in the past.
fn window_start(ctx: &Context, plan: &Plan, asked: Option<Epoch>) -> Result<Epoch, OpsError> {
    let now = ctx.now();
    let first_orbit_end = plan.epoch.plus_seconds(plan.result.period_s);
    let start = match asked {
        Some(t) if t < now.plus_seconds(-1.0) => {
            return Err(OpsError::invalid(
                "start",
                format!("{t} is in the past (now is {now}); commands cannot be uplinked for it"),
            ));
        }
        Some(t) if t < plan.epoch => {
            return Err(OpsError::invalid(
                "start",
                format!("{t} is before plan {}'s start {}", plan.id, plan.epoch),
            ));
        }
        Some(t) => t,
        None => next_minute(&now.max(plan.epoch)),
    };
    if start >= first_orbit_end {
        return Err(OpsError::unprocessable(
            "plan_id",
            format!(
                "plan {} starts at {} and its first orbit ended at {first_orbit_end}: commands from it would assume drag that was never commanded; make a plan from now (POST /api/v1/formations/{}/plans) and command from that",
                plan.id, plan.epoch, plan.formation_id
            ),
        ));
    }
    Ok(start)
}

/// Quantize a stored plan into a command plan over [start, end) (not stored yet).
async fn compute(
    ctx: &Context,
    formation: &Formation,
    plan: &Plan,
    start: Epoch,
    end: Epoch,
    accept_stale: bool,
    created_by: &Actor,
) -> Result<NewCommandPlan, OpsError> {
    let spec = &formation.spec;
    if plan.formation_id != formation.id {
        return Err(OpsError::invalid(
            "plan_id",
            format!("plan {} belongs to formation {}", plan.id, plan.formation_id),
        ));
    }
    let input = &plan.input;
    if input.carried.is_empty() {
        return Err(OpsError::unprocessable(
            "plan_id",
            format!(
                "plan {} was made before plans carried each satellite's state to their start; make a new plan",
                plan.id
            ),
        ));
    }
    let result = &plan.result;
    let now = ctx.now();
    let mut sats = Vec::new();
    let mut inputs = Vec::new();
    for (row, &sid) in result.satellite_ids.iter().enumerate() {
        let sat = ctx.store.get_satellite(sid).await?.ok_or_else(|| {
            OpsError::unprocessable("plan_id", format!("satellite {sid} of the plan no longer exists"))
        })?;
        let carried = input
            .carried
            .iter()
            .find(|c| c.satellite_id == sid)
            .ok_or_else(|| {
                OpsError::Internal(format!("plan {}: no carried state of satellite {sid}", plan.id))
            })?;
        let initial = MeanState {
            epoch: plan.epoch,
            elements: MeanElements {
                a_m: carried.a_m,
                e: carried.e,
                i_rad: carried.inclination_deg.to_radians(),
                raan_rad: carried.raan_deg.to_radians(),
                theta_rad: carried.arg_latitude_deg.to_radians(),
                argp_rad: carried.argp_deg.map(f64::to_radians),
            },
        };
        inputs.push(SatelliteInput {
            satellite_id: sid,
            name: sat.fields.name.clone(),
            norad_id: sat.fields.norad_id,
            tracking_record_id: carried.tracking_record_id,
            tracking_epoch: carried.tracking_epoch,
            tracking_age_s: now.seconds_since(&carried.tracking_epoch),
            low_drag_ratio: sat.fields.area_ratio(),
            drag_factor: carried.drag_factor,
            initial,
            // The plan's k3 at its start: the model's times the drag factor it recorded.
            decay: Decay::following(
                carried.k3_m_per_s,
                carried.a_m,
                Arc::new(ExponentialAtmosphere::vallado()),
            ),
            schedule: DragSchedule {
                start: plan.epoch,
                period_s: result.period_s,
                u: result.u.get(row).cloned().unwrap_or_default(),
                hold_u: spec.u_min,
            },
        });
        sats.push(sat);
    }
    check_tracking_age(
        ctx,
        inputs.iter().map(|s| (s.name.clone(), s.tracking_epoch)),
        accept_stale,
    )?;
    check_u_bounds(spec.u_min, spec.u_max, &sats)?;
    let placement = spec.timeline_placement();
    let (margin_s, dwell_s) = (spec.eclipse_margin_s, spec.min_dwell_s);
    let track_end = end.plus_seconds(2.0 * result.period_s);
    // A week of mean-orbit propagation and shadow search per satellite: CPU work, off the runtime.
    let satellites = tokio::task::spawn_blocking(move || {
        inputs
            .into_iter()
            .map(|s| {
                // Where on the orbit the high-fidelity model takes its decay: a window's share
                // of a pass's drag, not of its time, is the duty.
                let profile = decay_model(
                    &s.initial.elements,
                    &ExponentialAtmosphere::vallado(),
                    &s.initial.epoch,
                )
                .map_err(|e| {
                    OpsError::unprocessable("plan_id", format!("satellite {}'s decay: {e}", s.name))
                })?
                .profile;
                // Duty on the satellite's physical scale: LOW_DRAG flies u = A_low/A_high.
                let settings = TimelineSettings {
                    placement,
                    eclipse_margin_s: margin_s,
                    min_dwell_s: dwell_s,
                    u_min: s.low_drag_ratio,
                    u_max: 1.0,
                    step_s: 30.0,
                    drag_profile: profile,
                };
                let track = MeanTrack::propagate(&s.initial, &s.decay, &s.schedule, &track_end, 30.0);
                let tl = build_timeline(&track, &s.schedule, &sun_direction, &start, &end, &settings)
                    .map_err(|e| OpsError::invalid("formation", e.to_string()))?;
                Ok(satellite_commands(&s, &tl))
            })
            .collect::<Result<Vec<_>, OpsError>>()
    })
    .await
    .map_err(|e| OpsError::Internal(format!("command worker: {e}")))??;
    Ok(NewCommandPlan {
        formation_id: formation.id,
        plan_id: plan.id,
        start,
        end,
        document: CommandDocument {
            placement: match placement {
                Placement::EclipseOnly => PlacementRecord::EclipseOnly,
                Placement::ArgumentOfLatitude { center_rad } => PlacementRecord::ArgumentOfLatitude {
                    center_deg: center_rad.to_degrees(),
                },
            },
            min_dwell_s: spec.min_dwell_s,
            eclipse_margin_s: spec.eclipse_margin_s,
            shadow_model: "cylindrical (radius R_E, no penumbra)".into(),
            sun_model: "Astronomical Almanac low-precision Sun (0.01°)".into(),
            satellites,
        },
        created_at: now,
        created_by: created_by.as_str().to_owned(),
    })
}

fn satellite_commands(s: &SatelliteInput, tl: &Timeline) -> SatelliteCommands {
    let us = |e: &Epoch| e.round_to_us();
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
        tracking_epoch: Some(s.tracking_epoch),
        tracking_age_s: Some(s.tracking_age_s),
        low_drag_ratio: Some(s.low_drag_ratio),
        drag_factor: s.drag_factor,
        commands: tl
            .commands
            .iter()
            .map(|c| CommandEntry {
                time: us(&c.at),
                command: c.mode,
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
                start: us(a),
                end: us(b),
            })
            .collect(),
        passes: tl
            .passes
            .iter()
            .map(|p| PassEntry {
                start: us(&p.start),
                end: us(&p.end),
                orbit: p.orbit,
                planned_u: p.planned_u,
                commanded_u: p.commanded_u,
                adjusted: p.adjusted,
            })
            .collect(),
    }
}

/// A draft command plan from the latest (or a named) plan of a formation.
pub async fn create(
    ctx: &Context,
    formation_id: i64,
    request: CommandPlanRequest,
    actor: &Actor,
) -> Result<CommandPlan, OpsError> {
    let f = ctx.formation(formation_id).await?;
    let days = request.days.unwrap_or(f.spec.command_plan_days);
    if !(1..=14).contains(&days) {
        return Err(OpsError::invalid("days", "must be an integer in 1..14"));
    }
    let plan = match request.plan_id {
        Some(pid) => ctx
            .store
            .get_plan(pid)
            .await?
            .ok_or_else(|| OpsError::invalid("plan_id", format!("plan {pid} does not exist")))?,
        None => latest(ctx, formation_id).await?,
    };
    let start = window_start(ctx, &plan, request.start)?;
    let end = start.plus_utc_days(days);
    let cp = compute(ctx, &f, &plan, start, end, request.accept_stale_tracking, actor).await?;
    ctx.store
        .create_command_plan(&cp, None)
        .await?
        .ok_or_else(|| OpsError::Internal("command plan insert returned nothing".into()))
}

/// The scheduler's weekly command plan for the slot `slot`: a plan from the window's start (the
/// slot, or the next whole minute when the job runs late), then its commands to the slot's week's
/// end, stored only while the job's lease is held (`None` when it was lost).
pub async fn for_job(
    ctx: &Context,
    formation_id: i64,
    slot: Epoch,
    fence: &JobFence,
) -> Result<Option<CommandPlan>, OpsError> {
    let f = ctx.formation(formation_id).await?;
    let end = slot.plus_utc_days(f.spec.command_plan_days);
    let start = slot.max(next_minute(&ctx.now()));
    if start >= end {
        return Err(OpsError::invalid(
            "start",
            "the command window of this slot has already ended",
        ));
    }
    let plan = plan_for_job(ctx, formation_id, start, None)
        .await?
        .ok_or_else(|| OpsError::Internal("plan insert returned nothing".into()))?;
    let cp = compute(ctx, &f, &plan, start, end, false, &Actor::Scheduler).await?;
    Ok(ctx.store.create_command_plan(&cp, Some(fence)).await?)
}

/// The command plans of a formation, newest first.
pub async fn list(
    ctx: &Context,
    formation_id: i64,
    limit: Option<i64>,
) -> Result<Vec<CommandPlan>, OpsError> {
    let limit = page_limit(limit, 50, 200)?;
    ctx.formation(formation_id).await?;
    Ok(ctx.store.list_command_plans(formation_id, limit).await?)
}

/// One command plan.
pub async fn get(ctx: &Context, id: i64) -> Result<CommandPlan, OpsError> {
    ctx.store
        .get_command_plan(id)
        .await?
        .ok_or_else(|| OpsError::NotFound(format!("command plan {id} does not exist")))
}

/// The two-person rule: the account that drafted a command plan neither approves nor exports
/// it. Account names are unique whatever their letter case, so they are compared so.
fn not_the_author(cp: &CommandPlan, actor: &Actor, doing: &str) -> Result<(), OpsError> {
    if cp.created_by.eq_ignore_ascii_case(actor.as_str()) {
        return Err(OpsError::Forbidden(format!(
            "command plan {} was drafted by {}; another account must {doing} it (two-person rule)",
            cp.id, cp.created_by
        )));
    }
    Ok(())
}

/// Approve a draft: by an account other than its author.
pub async fn approve(ctx: &Context, id: i64, actor: &Actor) -> Result<CommandPlan, OpsError> {
    approve_as(ctx, id, actor, false).await
}

/// Approve a draft, `demo` when the approver is the demo operator of a simulated sky (accepted
/// only by a service in demo mode, and written to the audit entry).
pub async fn approve_as(ctx: &Context, id: i64, actor: &Actor, demo: bool) -> Result<CommandPlan, OpsError> {
    if demo && !ctx.demo {
        return Err(OpsError::Forbidden(
            "demo approvals are accepted only by a service started with `dragfleet demo`".into(),
        ));
    }
    let cp = get(ctx, id).await?;
    not_the_author(&cp, actor, "approve")?;
    Ok(ctx
        .store
        .approve_command_plan(cp.id, actor.as_str(), ctx.now(), demo)
        .await?)
}

/// An exported file.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportFile {
    /// Its contents.
    pub body: String,
    /// Its media type.
    pub content_type: &'static str,
    /// A file name for it.
    pub filename: String,
}

/// Record the export (uplink) of an approved plan and return the file: by an account other than
/// its author.
pub async fn export(
    ctx: &Context,
    id: i64,
    actor: &Actor,
    format: ExportFormat,
) -> Result<ExportFile, OpsError> {
    let cp = get(ctx, id).await?;
    not_the_author(&cp, actor, "export")?;
    let exported = ctx
        .store
        .export_command_plan(cp.id, actor.as_str(), format, ctx.now())
        .await?;
    render(ctx, &exported, format).await
}

/// The file of a plan already exported.
pub async fn download(ctx: &Context, id: i64, format: ExportFormat) -> Result<ExportFile, OpsError> {
    let cp = get(ctx, id).await?;
    if cp.exported_at.is_none() {
        return Err(OpsError::Conflict(format!(
            "command plan {} is {} and has not been exported; an approved plan is exported with POST",
            cp.id, cp.state
        )));
    }
    render(ctx, &cp, format).await
}

/// The JSON export.
#[derive(Debug, Serialize)]
struct JsonExport<'a> {
    command_plan_id: i64,
    formation_id: i64,
    formation: &'a str,
    plan_id: i64,
    state: crate::model::command_plan::CommandPlanState,
    start: Epoch,
    end: Epoch,
    approved_by: Option<&'a str>,
    approved_at: Option<Epoch>,
    exported_at: Option<Epoch>,
    placement: PlacementRecord,
    satellites: Vec<JsonSatellite<'a>>,
}

#[derive(Debug, Serialize)]
struct JsonSatellite<'a> {
    satellite_id: i64,
    name: &'a str,
    norad_id: Option<i64>,
    commands: &'a [CommandEntry],
}

/// One Open MCT activity.
#[derive(Debug, Serialize)]
struct OpenMctActivity<'a> {
    name: AttitudeMode,
    /// [ms since the Unix epoch].
    start: i64,
    end: i64,
    #[serde(rename = "type")]
    group: &'a str,
    color: &'static str,
    #[serde(rename = "textColor")]
    text_color: &'static str,
}

async fn render(ctx: &Context, cp: &CommandPlan, format: ExportFormat) -> Result<ExportFile, OpsError> {
    let doc = &cp.document;
    let internal = |e: serde_json::Error| OpsError::Internal(format!("command plan {} export: {e}", cp.id));
    let (body, content_type, ext) = match format {
        ExportFormat::Json => {
            let formation = ctx.formation(cp.formation_id).await?;
            let v = JsonExport {
                command_plan_id: cp.id,
                formation_id: cp.formation_id,
                formation: &formation.spec.name,
                plan_id: cp.plan_id,
                state: cp.state,
                start: cp.start,
                end: cp.end,
                approved_by: cp.approved_by.as_deref(),
                approved_at: cp.approved_at,
                exported_at: cp.exported_at,
                placement: doc.placement,
                satellites: doc
                    .satellites
                    .iter()
                    .map(|s| JsonSatellite {
                        satellite_id: s.satellite_id,
                        name: &s.name,
                        norad_id: s.norad_id,
                        commands: &s.commands,
                    })
                    .collect(),
            };
            (
                serde_json::to_string_pretty(&v).map_err(internal)?,
                "application/json",
                "json",
            )
        }
        ExportFormat::Csv => {
            let mut out = String::from("satellite,norad_id,time_utc,command,orbit,duty\n");
            for s in &doc.satellites {
                for c in &s.commands {
                    out.push_str(&format!(
                        "{},{},{},{},{},{:.6}\n",
                        csv_field(&s.name),
                        s.norad_id.map(|n| n.to_string()).unwrap_or_default(),
                        c.time,
                        mode_name(c.command),
                        c.orbit,
                        c.duty
                    ));
                }
            }
            (out, "text/csv; charset=utf-8", "csv")
        }
        ExportFormat::OpenMct => {
            // Open MCT's plan format: one group per satellite, each attitude interval an
            // activity with start and end in ms since the Unix epoch.
            let ms = |e: &Epoch| e.unix_us().div_euclid(1000);
            let mut groups = serde_json::Map::new();
            for s in &doc.satellites {
                let group = match s.norad_id {
                    Some(n) => format!("{} ({n})", s.name),
                    None => s.name.clone(),
                };
                let acts: Vec<OpenMctActivity<'_>> = s
                    .commands
                    .iter()
                    .enumerate()
                    .map(|(k, c)| {
                        let high = c.command == AttitudeMode::HighDrag;
                        OpenMctActivity {
                            name: c.command,
                            start: ms(&c.time),
                            end: ms(&s.commands.get(k + 1).map_or(cp.end, |n| n.time)),
                            group: &group,
                            color: if high { "#c0392b" } else { "#2e86c1" },
                            text_color: "#ffffff",
                        }
                    })
                    .collect();
                groups.insert(group.clone(), serde_json::to_value(acts).map_err(internal)?);
            }
            (
                serde_json::to_string_pretty(&serde_json::Value::Object(groups)).map_err(internal)?,
                "application/json",
                "openmct.json",
            )
        }
    };
    Ok(ExportFile {
        body,
        content_type,
        filename: format!("command-plan-{}.{ext}", cp.id),
    })
}

fn mode_name(m: AttitudeMode) -> &'static str {
    match m {
        AttitudeMode::HighDrag => "HIGH_DRAG",
        AttitudeMode::LowDrag => "LOW_DRAG",
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}
