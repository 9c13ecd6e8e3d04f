//! Read-only views across resources: the fleet at a glance, and a formation's measured history.

use serde::Serialize;

use flight_dynamics::constants::R_EARTH_M;
use flight_dynamics::propagator::AttitudeMode;
use flight_dynamics::relative::RelativeMeanState;

use super::snapshot::linearize;
use super::{Context, OpsError};
use crate::model::Epoch;
use crate::model::command_plan::CommandPlanState;

/// The attitude commanded now.
#[derive(Debug, Clone, Serialize)]
pub struct Attitude {
    /// HIGH_DRAG or LOW_DRAG.
    pub mode: AttitudeMode,
    /// Since the command's time.
    pub since: Epoch,
    /// The command plan on board it comes from.
    pub command_plan_id: i64,
}

/// A satellite at a glance.
#[derive(Debug, Clone, Serialize)]
pub struct FleetEntry {
    /// Satellite.
    pub satellite_id: i64,
    /// Name.
    pub name: String,
    /// Catalog number.
    pub norad_id: Option<i64>,
    /// Its latest tracking epoch.
    pub latest_tracking_epoch: Option<Epoch>,
    /// Age of that tracking on the service clock [s].
    pub tracking_age_s: Option<f64>,
    /// Mean altitude a − R_E [km].
    pub mean_altitude_km: Option<f64>,
    /// d(mean a)/dt over the last three days of tracking [m/day] (negative: decaying).
    pub decay_rate_m_per_day: Option<f64>,
    /// The attitude commanded now by the command plan on board (none outside its window).
    pub attitude: Option<Attitude>,
}

/// The window before a satellite's latest tracking whose oldest record the decay rate is taken
/// from: three days (of the UTC clock face) back, at most six hours (SI) back.
const DECAY_WINDOW_DAYS: i64 = 3;
const DECAY_MIN_SPAN_S: f64 = 21_600.0;

/// Every satellite with its latest tracking, decay and current attitude: one query for the
/// satellites and their two records, whatever their number, and the command plans on board.
pub async fn fleet(ctx: &Context) -> Result<Vec<FleetEntry>, OpsError> {
    let now = ctx.now();
    let exported = ctx.store.on_board_command_plans().await?;
    let (window_us, span_us) = (
        DECAY_WINDOW_DAYS * 86_400_000_000,
        (DECAY_MIN_SPAN_S * 1e6) as i64,
    );
    let mut out = Vec::new();
    for sat in ctx.store.fleet_tracking(window_us, span_us).await? {
        let latest = sat.latest;
        let decay = match &latest {
            Some(t) => {
                // The oldest record of the three days before, at least six hours back.
                let e = t.epoch;
                let (from, to) = (
                    e.plus_utc_days(-DECAY_WINDOW_DAYS),
                    e.plus_seconds(-DECAY_MIN_SPAN_S),
                );
                let older =
                    if from.unix_us() == e.unix_us() - window_us && to.unix_us() == e.unix_us() - span_us {
                        sat.earlier
                    } else {
                        // A leap second within the six hours: the query's Unix-time window is a
                        // second off, so read this satellite's window as before.
                        let t = ctx
                            .store
                            .tracking_between(sat.satellite_id, Some(from), Some(to))
                            .await?;
                        t.first().map(|o| crate::model::tracking::EpochMeanA {
                            epoch: o.record.epoch,
                            mean_a_m: o.record.mean.a_m,
                        })
                    };
                older.map(|o| (t.mean_a_m - o.mean_a_m) / (t.epoch.seconds_since(&o.epoch) / 86_400.0))
            }
            None => None,
        };
        let attitude = exported
            .iter()
            .filter(|cp| cp.start <= now && now < cp.end)
            .find_map(|cp| {
                cp.attitude_at(sat.satellite_id, &now).map(|c| Attitude {
                    mode: c.command,
                    since: c.time,
                    command_plan_id: cp.id,
                })
            });
        out.push(FleetEntry {
            satellite_id: sat.satellite_id,
            name: sat.name,
            norad_id: sat.norad_id,
            latest_tracking_epoch: latest.as_ref().map(|t| t.epoch),
            tracking_age_s: latest.as_ref().map(|t| now.seconds_since(&t.epoch)),
            mean_altitude_km: latest.as_ref().map(|t| (t.mean_a_m - R_EARTH_M) / 1e3),
            decay_rate_m_per_day: decay,
            attitude,
        });
    }
    Ok(out)
}

/// A span of one attitude in the week view.
#[derive(Debug, Clone, Serialize)]
pub struct AttitudeSpan {
    /// Start (clipped to the view).
    pub start: Epoch,
    /// End (clipped to the view).
    pub end: Epoch,
    /// HIGH_DRAG or LOW_DRAG.
    pub mode: AttitudeMode,
    /// The command plan it comes from.
    pub command_plan_id: i64,
}

/// A command plan's window in the week view.
#[derive(Debug, Clone, Serialize)]
pub struct CommandWindow {
    /// The command plan.
    pub command_plan_id: i64,
    /// `on_board` or `approved` (waiting for uplink; `outdated` when it no longer fits).
    pub state: CommandPlanState,
    /// Its window.
    pub start: Epoch,
    /// End.
    pub end: Epoch,
    /// Why it no longer fits its formation, when it does not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub outdated_because: Option<String>,
    /// Its attitude spans for this satellite, clipped to the view.
    pub spans: Vec<AttitudeSpan>,
}

/// The next attitude switch.
#[derive(Debug, Clone, Serialize)]
pub struct NextSwitch {
    /// When.
    pub time: Epoch,
    /// To what.
    pub mode: AttitudeMode,
    /// The command plan it comes from.
    pub command_plan_id: i64,
}

/// A satellite's commands in the week view.
#[derive(Debug, Clone, Serialize)]
pub struct SatelliteWeek {
    /// Satellite.
    pub satellite_id: i64,
    /// Name.
    pub name: String,
    /// Catalog number.
    pub norad_id: Option<i64>,
    /// The formation it flies in, if any.
    pub formation_id: Option<i64>,
    /// Its name.
    pub formation: Option<String>,
    /// What it holds where no command plan on board covers it.
    pub default_attitude: Option<AttitudeMode>,
    /// The on-board command plan's window, then the approved one's (waiting for uplink).
    pub windows: Vec<CommandWindow>,
    /// The attitude commanded now by the plan on board.
    pub attitude_now: Option<Attitude>,
    /// The next switch the plan on board commands.
    pub next_switch: Option<NextSwitch>,
    /// When the commands on board run out (the end of the on-board window), if within the view.
    pub on_board_until: Option<Epoch>,
}

/// Every satellite's commanded attitude over a span.
#[derive(Debug, Clone, Serialize)]
pub struct FleetWeek {
    /// Now, on the service clock.
    pub now: Epoch,
    /// From.
    pub from: Epoch,
    /// To.
    pub to: Epoch,
    /// Each satellite, by id.
    pub satellites: Vec<SatelliteWeek>,
}

/// Every satellite's commanded attitude over [from, to] (default: now to 14 days on, the current
/// and the next command window): the command plan on board and the approved one waiting for
/// uplink, with the attitude now and the next switch.
pub async fn fleet_week(
    ctx: &Context,
    from: Option<Epoch>,
    to: Option<Epoch>,
) -> Result<FleetWeek, OpsError> {
    let now = ctx.now();
    let from = from.unwrap_or(now);
    let to = to.unwrap_or_else(|| from.plus_utc_days(14));
    if from >= to {
        return Err(OpsError::invalid("from", "must be before to"));
    }
    if to.seconds_since(&from) > 31.0 * 86_400.0 {
        return Err(OpsError::invalid("to", "the span may be at most 31 days"));
    }
    let formations = ctx.store.list_formations().await?;
    let on_board = ctx.store.on_board_command_plans().await?;
    let approved = ctx.store.approved_command_plans().await?;
    let mut out = Vec::new();
    for sat in ctx.store.list_satellites().await? {
        let formation = formations.iter().find(|f| f.spec.involves(sat.id));
        let mut windows = Vec::new();
        let (mut attitude_now, mut next_switch, mut on_board_until) = (None, None, None);
        let plans = on_board.iter().chain(approved.iter());
        for cp in plans.filter(|cp| formation.is_some_and(|f| f.id == cp.formation_id)) {
            let Some(cmds) = cp.document.satellites.iter().find(|s| s.satellite_id == sat.id) else {
                continue;
            };
            if cp.end <= from || cp.start >= to {
                continue;
            }
            let spans = cmds
                .commands
                .iter()
                .enumerate()
                .filter_map(|(k, c)| {
                    let end = cmds.commands.get(k + 1).map_or(cp.end, |n| n.time);
                    let (s, e) = (c.time.max(from), end.min(to));
                    (s < e).then_some(AttitudeSpan {
                        start: s,
                        end: e,
                        mode: c.command,
                        command_plan_id: cp.id,
                    })
                })
                .collect();
            if cp.state == CommandPlanState::OnBoard {
                if cp.start <= now && now < cp.end {
                    attitude_now = cp.attitude_at(sat.id, &now).map(|c| Attitude {
                        mode: c.command,
                        since: c.time,
                        command_plan_id: cp.id,
                    });
                }
                next_switch = cmds.commands.iter().find(|c| c.time > now).map(|c| NextSwitch {
                    time: c.time,
                    mode: c.command,
                    command_plan_id: cp.id,
                });
                on_board_until = (cp.end <= to).then_some(cp.end);
            }
            windows.push(CommandWindow {
                command_plan_id: cp.id,
                state: cp.state,
                start: cp.start,
                end: cp.end,
                outdated_because: cp.outdated_because.clone(),
                spans,
            });
        }
        out.push(SatelliteWeek {
            satellite_id: sat.id,
            name: sat.fields.name.clone(),
            norad_id: sat.fields.norad_id,
            formation_id: formation.map(|f| f.id),
            formation: formation.map(|f| f.spec.name.clone()),
            default_attitude: formation.map(|f| f.spec.default_attitude),
            windows,
            attitude_now,
            next_switch,
            on_board_until,
        });
    }
    Ok(FleetWeek {
        now,
        from,
        to,
        satellites: out,
    })
}

/// A member's measured state at one of its tracking epochs.
#[derive(Debug, Clone, Serialize)]
pub struct HistoryPoint {
    /// The epoch.
    pub epoch: Epoch,
    /// Δθ unwrapped [deg].
    pub dtheta_deg: f64,
    /// ΔΩ [deg].
    pub draan_deg: f64,
    /// Δa [m].
    pub da_m: f64,
    /// Spherical distance [km].
    pub distance_km: f64,
}

/// A member's history.
#[derive(Debug, Clone, Serialize)]
pub struct MemberHistory {
    /// The member satellite.
    pub satellite_id: i64,
    /// Its points, by epoch.
    pub points: Vec<HistoryPoint>,
}

/// A formation's measured history.
#[derive(Debug, Clone, Serialize)]
pub struct History {
    /// Formation.
    pub formation_id: i64,
    /// From.
    pub from: Epoch,
    /// To.
    pub to: Epoch,
    /// Each member.
    pub members: Vec<MemberHistory>,
}

/// Points per member at most; more are thinned evenly.
const MAX_POINTS: usize = 2000;

/// Each member's measured relative state at each of its tracking epochs in [from, to] (default:
/// the 30 days to now), against the chief's latest earlier tracking carried to that epoch.
pub async fn history(
    ctx: &Context,
    formation_id: i64,
    from: Option<Epoch>,
    to: Option<Epoch>,
) -> Result<History, OpsError> {
    let f = ctx.formation(formation_id).await?;
    let to = to.unwrap_or_else(|| ctx.now());
    let from = from.unwrap_or_else(|| to.plus_utc_days(-30));
    if from >= to {
        return Err(OpsError::invalid("from", "must be before to"));
    }
    let spec = &f.spec;
    let chief = ctx
        .store
        .get_satellite(spec.chief_id)
        .await?
        .ok_or_else(|| OpsError::Internal(format!("formation {formation_id}: chief vanished")))?;
    let chief_t = ctx
        .store
        .tracking_between(chief.id, Some(from.plus_utc_days(-2)), Some(to))
        .await?;
    let coeffs = match chief_t.last() {
        Some(c) => Some(linearize(&chief, &c.record.mean, spec.u_min, spec.u_max)?),
        None => None,
    };
    let mut members = Vec::new();
    for sid in spec.member_ids() {
        let mut points = Vec::new();
        if let Some(c) = coeffs {
            let decay = c.k3_m_per_s.abs() * spec.u_min;
            for t in ctx.store.tracking_between(sid, Some(from), Some(to)).await? {
                let e = t.record.epoch;
                let Some(ref_c) = chief_t
                    .iter()
                    .rev()
                    .find(|c| c.record.epoch <= e)
                    .or_else(|| chief_t.first())
                else {
                    continue;
                };
                let cm = ref_c.mean_state().carried(&e, decay);
                let r = RelativeMeanState::between(&cm.elements, &t.record.mean, c.k4);
                points.push(HistoryPoint {
                    epoch: e,
                    dtheta_deg: r.dtheta_rad.to_degrees(),
                    draan_deg: r.draan_rad.to_degrees(),
                    da_m: r.da_m,
                    distance_km: r.distance_m / 1e3,
                });
            }
        }
        if points.len() > MAX_POINTS {
            let step = points.len() as f64 / MAX_POINTS as f64;
            points = (0..MAX_POINTS)
                .filter_map(|k| points.get((k as f64 * step) as usize).cloned())
                .collect();
        }
        members.push(MemberHistory {
            satellite_id: sid,
            points,
        });
    }
    Ok(History {
        formation_id,
        from,
        to,
        members,
    })
}
