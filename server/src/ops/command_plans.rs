//! Command plans: a stored plan's drag ratios turned into time-tagged HIGH_DRAG / LOW_DRAG
//! commands per satellite over a window, their lifecycle (draft → approved by a second operator →
//! exported → superseded) and their exports (JSON, CSV, an Open MCT plan).

use serde::Serialize;

use flight_dynamics::mean_track::{DragSchedule, MeanState, MeanTrack};
use flight_dynamics::propagator::AttitudeMode;
use flight_dynamics::sun::sun_direction;
use flight_dynamics::timeline::{Placement, Timeline, TimelineSettings, build_timeline};

use super::plans::latest;
use super::snapshot::linearize;
use super::{Context, OpsError};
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
    /// Start of the window (default: the next whole minute).
    pub start: Option<Epoch>,
    /// Days covered (default: the formation's `command_plan_days`).
    pub days: Option<i64>,
}

/// What one satellite's timeline needs, gathered before the CPU work.
struct SatelliteInput {
    satellite_id: i64,
    name: String,
    norad_id: Option<i64>,
    tracking_record_id: i64,
    initial: MeanState,
    k3_m_per_s: f64,
    schedule: DragSchedule,
}

/// Quantize a stored plan into a command plan over [start, end) (not stored yet).
async fn compute(
    ctx: &Context,
    formation: &Formation,
    plan: &Plan,
    start: Epoch,
    end: Epoch,
    created_by: &Actor,
) -> Result<NewCommandPlan, OpsError> {
    let spec = &formation.spec;
    if plan.formation_id != formation.id {
        return Err(OpsError::invalid(
            "plan_id",
            format!("plan {} belongs to formation {}", plan.id, plan.formation_id),
        ));
    }
    if start < plan.epoch {
        return Err(OpsError::invalid(
            "start",
            format!(
                "the window starts before the plan's epoch {}; plan again or start later",
                plan.epoch
            ),
        ));
    }
    let result = &plan.result;
    let mut inputs = Vec::new();
    for (row, &sid) in result.satellite_ids.iter().enumerate() {
        let sat = ctx.store.get_satellite(sid).await?.ok_or_else(|| {
            OpsError::unprocessable("plan_id", format!("satellite {sid} of the plan no longer exists"))
        })?;
        // The latest tracking at or before the start: the track runs forward from it.
        let t = ctx
            .store
            .tracking_between(sid, Some(start.plus_utc_days(-30)), Some(start))
            .await?
            .pop()
            .ok_or_else(|| {
                OpsError::unprocessable(
                    "start",
                    format!("satellite {sid} has no tracking in the 30 days before the window's start"),
                )
            })?;
        let c = linearize(&sat, &t.record.mean, spec.u_min, spec.u_max)?;
        inputs.push(SatelliteInput {
            satellite_id: sid,
            name: sat.fields.name.clone(),
            norad_id: sat.fields.norad_id,
            tracking_record_id: t.id,
            initial: t.mean_state(),
            k3_m_per_s: c.k3_m_per_s,
            schedule: DragSchedule {
                start: plan.epoch,
                period_s: result.period_s,
                u: result.u.get(row).cloned().unwrap_or_default(),
                hold_u: spec.u_min,
            },
        });
    }
    let placement = spec.timeline_placement();
    let settings = TimelineSettings {
        placement,
        eclipse_margin_s: spec.eclipse_margin_s,
        min_dwell_s: spec.min_dwell_s,
        u_min: spec.u_min,
        u_max: spec.u_max,
        step_s: 30.0,
    };
    let track_end = end.plus_seconds(2.0 * result.period_s);
    // A week of mean-orbit propagation and shadow search per satellite: CPU work, off the runtime.
    let satellites = tokio::task::spawn_blocking(move || {
        inputs
            .into_iter()
            .map(|s| {
                let track = MeanTrack::propagate(&s.initial, s.k3_m_per_s, &s.schedule, &track_end, 30.0);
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
        created_at: ctx.now(),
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
    let plan = match request.plan_id {
        Some(pid) => ctx
            .store
            .get_plan(pid)
            .await?
            .ok_or_else(|| OpsError::invalid("plan_id", format!("plan {pid} does not exist")))?,
        None => latest(ctx, formation_id).await?,
    };
    // Default: the next whole minute.
    let start = request
        .start
        .unwrap_or_else(|| Epoch::from_unix_us((ctx.now().unix_us() / 60_000_000 + 1) * 60_000_000));
    let days = request.days.unwrap_or(f.spec.command_plan_days);
    if !(1..=14).contains(&days) {
        return Err(OpsError::invalid("days", "must be an integer in 1..14"));
    }
    let end = start.plus_utc_days(days);
    let cp = compute(ctx, &f, &plan, start, end, actor).await?;
    ctx.store
        .create_command_plan(&cp, None)
        .await?
        .ok_or_else(|| OpsError::Internal("command plan insert returned nothing".into()))
}

/// The scheduler's weekly command plan for the slot `slot`: from the formation's latest plan,
/// stored only while the job's lease is held (`None` when it was lost).
pub async fn for_job(
    ctx: &Context,
    formation_id: i64,
    slot: Epoch,
    fence: &JobFence,
) -> Result<Option<CommandPlan>, OpsError> {
    let f = ctx.formation(formation_id).await?;
    let plan = latest(ctx, formation_id).await?;
    // The week is the slot's; a plan made from tracking newer than the slot (after downtime, or
    // a drift re-plan just after it) starts the commands at its epoch, on the next whole minute.
    let end = slot.plus_utc_days(f.spec.command_plan_days);
    let plan_minute = Epoch::from_unix_us((plan.epoch.unix_us() + 59_999_999) / 60_000_000 * 60_000_000);
    let start = slot.max(plan_minute);
    if start >= end {
        return Err(OpsError::invalid(
            "start",
            "the latest plan's epoch is after the window's end",
        ));
    }
    let cp = compute(ctx, &f, &plan, start, end, &Actor::Scheduler).await?;
    Ok(ctx.store.create_command_plan(&cp, Some(fence)).await?)
}

/// The command plans of a formation, newest first.
pub async fn list(ctx: &Context, formation_id: i64) -> Result<Vec<CommandPlan>, OpsError> {
    ctx.formation(formation_id).await?;
    Ok(ctx.store.list_command_plans(formation_id).await?)
}

/// One command plan.
pub async fn get(ctx: &Context, id: i64) -> Result<CommandPlan, OpsError> {
    ctx.store
        .get_command_plan(id)
        .await?
        .ok_or_else(|| OpsError::NotFound(format!("command plan {id} does not exist")))
}

/// Approve a draft: by an operator other than its creator.
pub async fn approve(ctx: &Context, id: i64, actor: &Actor) -> Result<CommandPlan, OpsError> {
    let cp = get(ctx, id).await?;
    if cp.created_by == actor.as_str() {
        return Err(OpsError::Forbidden(format!(
            "command plan {} was created by {actor}; another operator must approve it",
            cp.id
        )));
    }
    Ok(ctx
        .store
        .approve_command_plan(cp.id, actor.as_str(), ctx.now())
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

/// Record the export (uplink) of an approved plan and return the file.
pub async fn export(
    ctx: &Context,
    id: i64,
    actor: &Actor,
    format: ExportFormat,
) -> Result<ExportFile, OpsError> {
    let cp = get(ctx, id).await?;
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
