//! Plans: the canonical LP from a formation's state at the plan's start — each satellite's latest
//! tracking carried there with the attitude it flew — linearized about the chief's mean a with the
//! propagator's decay, solved off the async runtime one at a time, and stored once. Tracking older
//! than the limit is refused unless the request accepts it.

use std::sync::atomic::Ordering;

use serde::{Deserialize, Deserializer, Serialize};
use tokio::sync::OwnedSemaphorePermit;

use flight_dynamics::constants::{DAYS_PER_MONTH, SECONDS_PER_DAY};
use flight_dynamics::decay::decay_model;
use flight_dynamics::eclipse::{CappedOrbit, EclipseCapSettings, eclipse_u_caps};
use flight_dynamics::mean_elements::MeanElements;
use flight_dynamics::mean_track::{Decay, DragSchedule, MeanState, carry_through};
use flight_dynamics::planner::floor;
use flight_dynamics::planner::{
    FormationProblem, Plan as LpPlan, PlanOptions, PlanRequest, PlannerSettings, RelativeState, SlotOutcome,
    Target, ThetaBound, TimeGrid, choose_slots_with,
};
use flight_dynamics::solar_cycle::SolarCycle;
use flight_dynamics::{ExponentialAtmosphere, ReferenceOrbit, constants::R_EARTH_M};

use super::snapshot::{Snapshot, Snapshotted, snapshot, snapshot_of_spec};
use super::{Context, OpsError, age_text, page_limit};
use crate::model::Epoch;
use crate::model::actor::Actor;
use crate::model::formation::{FormationSpec, MemberTarget, PlacementMode, PlanObjective};
use crate::model::job::JobFence;
use crate::model::plan::{
    CrossingGate, FloorUntil, HorizonCut, InitialState, MinimumTimeResult, NewPlan, Plan, PlanInput,
    PlanResult, SeparationBound, SeparationResult, UCaps,
};
use crate::model::satellite::Satellite;

/// Where a plan starts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum PlanStart {
    /// Now, on the service clock.
    #[default]
    Now,
    /// The start of the formation's next command window (its next weekly command plan).
    NextCommandWindow,
    /// A given instant, now or later.
    At(Epoch),
}

impl<'de> Deserialize<'de> for PlanStart {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = <std::borrow::Cow<'de, str>>::deserialize(d)?;
        match text.as_ref() {
            "now" => Ok(Self::Now),
            "next_command_window" => Ok(Self::NextCommandWindow),
            other => Epoch::parse(other).map(Self::At).map_err(|e| {
                serde::de::Error::custom(format!(
                    "must be \"now\", \"next_command_window\" or an ISO 8601 UTC instant: {e}"
                ))
            }),
        }
    }
}

/// What a client asks of a new plan; every field optional.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MakePlan {
    /// Where it starts (default: now).
    #[serde(default)]
    pub start: PlanStart,
    /// Plan even from tracking older than the limit (recorded in the plan).
    #[serde(default)]
    pub accept_stale_tracking: bool,
    /// What to minimize, instead of the formation's `objective`.
    #[serde(default)]
    pub objective: Option<PlanObjective>,
}

/// The instant a plan asked to start at `start` begins, checked against now.
fn resolve_start(
    ctx: &Context,
    spec: &FormationSpec<MemberTarget>,
    start: PlanStart,
) -> Result<(Epoch, String), OpsError> {
    let now = ctx.now().round_to_us();
    match start {
        PlanStart::Now => Ok((now, "now".into())),
        PlanStart::NextCommandWindow => Ok((spec.command_cadence().next(&now), "next_command_window".into())),
        PlanStart::At(t) if t < now => Err(OpsError::invalid(
            "start",
            format!("{t} is in the past (now is {now}); a plan starts now or later"),
        )),
        PlanStart::At(t) if t > now.plus_utc_days(14) => Err(OpsError::invalid(
            "start",
            format!("{t} is more than 14 days ahead; plan nearer the time"),
        )),
        PlanStart::At(t) => Ok((t, t.to_string())),
    }
}

/// Plan a formation and store the plan, if the planner is free (`Busy` otherwise).
pub async fn plan_formation(
    ctx: &Context,
    formation_id: i64,
    request: MakePlan,
    actor: &Actor,
) -> Result<Plan, OpsError> {
    plan_formation_until(ctx, formation_id, request, actor, None).await
}

/// [`plan_formation`], the solve stopping at `deadline` (a request's: past it nobody waits for
/// the answer, and the planner is freed for the next).
pub async fn plan_formation_until(
    ctx: &Context,
    formation_id: i64,
    request: MakePlan,
    actor: &Actor,
    deadline: Option<std::time::Instant>,
) -> Result<Plan, OpsError> {
    let f = ctx.formation(formation_id).await?;
    let (start, requested) = resolve_start(ctx, &f.spec, request.start)?;
    let Ok(permit) = ctx.planner.clone().try_acquire_owned() else {
        return Err(OpsError::Busy(
            "the planner is busy with another formation; retry shortly".into(),
        ));
    };
    let snap = snapshot(ctx, formation_id, Some(start)).await?;
    let objective = request.objective.unwrap_or(f.spec.objective);
    let (plan, _) = compute(
        ctx,
        snap,
        formation_id,
        Asked {
            start: requested,
            accept_stale: request.accept_stale_tracking,
            objective,
            assign_slots: false,
            best_effort: false,
        },
        permit,
        deadline,
    )
    .await?;
    ctx.store
        .create_plan(&plan, actor.as_str(), None)
        .await?
        .ok_or_else(|| OpsError::Internal("plan insert returned nothing".into()))
}

/// What a plan of a formation as edited would do: computed from the stored tracking as a plan
/// made now would be, and not stored (an operator dragging a target sees the maneuver time move).
#[derive(Debug, Clone, Serialize)]
pub struct PlanPreview {
    /// When it was computed (the plan's start).
    pub computed_at: Epoch,
    /// The oldest tracking epoch it was computed from.
    pub oldest_tracking_epoch: Epoch,
    /// How old that tracking is [s].
    pub tracking_age_s: f64,
    /// The solver's status.
    pub status: String,
    /// What it minimized (the edited formation's `objective`).
    pub objective_kind: PlanObjective,
    /// The LP's optimum: the paper's cost, or for a minimum-time plan its drag.
    pub objective: f64,
    /// The paper's L1 cost of the plan.
    pub paper_cost: Option<f64>,
    /// For a minimum-time plan: the arrival and the paper's plan beside it.
    pub minimum_time: Option<MinimumTimeResult>,
    /// Pairs (satellite ids) the planner kept from passing a place along the track they had no
    /// need to pass, to hold the formation's `min_separation_km`.
    pub kept_apart: Vec<[i64; 2]>,
    /// Interior-point iterations.
    pub iterations: u32,
    /// Solver time [ms].
    pub solve_time_ms: f64,
    /// The horizon [orbits].
    pub horizon_orbits: i64,
    /// The reference period [s].
    pub period_s: f64,
    /// Orbits until every member holds its target (null: not within the horizon).
    pub maneuver_orbits: Option<usize>,
    /// The same in days.
    pub maneuver_days: Option<f64>,
    /// When the maneuver would end.
    pub predicted_completion: Option<Epoch>,
    /// The formation's altitude floor the plan is held above [km].
    pub altitude_floor_km: Option<f64>,
    /// The lowest mean altitude any satellite reaches (at the plan's end) [km].
    pub lowest_altitude_km: Option<f64>,
    /// Satellites (ids) whose floor limits the plan.
    pub floor_limited: Vec<i64>,
    /// The shortest lifetime after the plan, to re-entry holding LOW_DRAG at the expected solar
    /// activity [months].
    pub lifetime_months: Option<f64>,
    /// The earliest expected re-entry (the satellite of `lifetime_months`).
    pub reentry_at: Option<Epoch>,
    /// The shortest lifetime after the maneuver's end [months], when it ends within the plan.
    pub lifetime_after_maneuver_months: Option<f64>,
    /// When the atmosphere model's range cut the formation's horizon short (`horizon_orbits`
    /// is then the horizon planned).
    pub horizon_cut: Option<HorizonCut>,
    /// When the floor is held to the maneuver's end rather than the plan's.
    pub floor_until: Option<FloorUntil>,
}

/// Preview a plan of `spec`, checked as a stored formation is (an edit of formation
/// `formation_id`, whose flown commands count, or a new formation; `formations::preview` checks
/// it), if the planner is free (`Busy` otherwise), stopping at `deadline`.
pub async fn preview(
    ctx: &Context,
    formation_id: Option<i64>,
    spec: FormationSpec<MemberTarget>,
    deadline: Option<std::time::Instant>,
) -> Result<PlanPreview, OpsError> {
    Ok(preview_assigning(ctx, formation_id, spec, deadline, false)
        .await?
        .0)
}

/// A slot allocation of a formation as edited: which member takes which of its members' targets
/// (slots) so that the maneuver ends soonest, checked by planning both orders from the stored
/// tracking as [`preview`] does, and the preview of the plan taken; nothing is stored.
#[derive(Debug, Clone, Serialize)]
pub struct SlotAllocationView {
    /// "chosen": the allocation is taken; "given": the given order is kept (it is the allocation,
    /// or its plan settles no later).
    pub taken: &'static str,
    /// Per member, in the given order: the slot it takes.
    pub members: Vec<SlotMember>,
    /// The latest pairwise minimum time of the assignment taken [orbits] (a lower bound: the
    /// members share the chief's control); null when a member cannot reach its slot.
    pub bottleneck_orbits: Option<f64>,
    /// The same for the given order [orbits].
    pub given_bottleneck_orbits: Option<f64>,
    /// Why the allocation could not be planned, when it could not (the given order is taken).
    pub unchecked: Option<String>,
    /// Where the given order's plan settles [orbits] (null: not within the horizon).
    pub given_maneuver_orbits: Option<usize>,
    /// Where the allocation's plan settles [orbits].
    pub chosen_maneuver_orbits: Option<usize>,
    /// Orbits the plan taken settles before the given order's (null: either never settles).
    pub gain_orbits: Option<i64>,
    /// The same in days.
    pub gain_days: Option<f64>,
    /// Pairwise minimum times [orbits], member × slot in the given order (null: out of reach).
    pub minimum_orbits: Vec<Vec<Option<f64>>>,
    /// The plan taken, as a preview.
    pub plan: PlanPreview,
}

/// A member's slot in a [`SlotAllocationView`].
#[derive(Debug, Clone, Serialize)]
pub struct SlotMember {
    /// The member satellite.
    pub satellite_id: i64,
    /// Its slot in the given order (1-based: slot k is the k-th member's target as written).
    pub given_slot: usize,
    /// The slot it takes.
    pub slot: usize,
    /// That slot's Δθ_f [deg] ...
    pub dtheta_f_deg: f64,
    /// ... and ℓ.
    pub l: i64,
    /// Its pairwise minimum time to that slot [orbits] (null: out of its reach).
    pub minimum_orbits: Option<f64>,
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// Allocate the slots of `spec` (see [`SlotAllocationView`]), checked as [`preview`] checks.
pub async fn slot_allocation(
    ctx: &Context,
    formation_id: Option<i64>,
    spec: FormationSpec<MemberTarget>,
    deadline: Option<std::time::Instant>,
) -> Result<SlotAllocationView, OpsError> {
    let given: Vec<MemberTarget> = spec.members.clone();
    let (plan, outcome) = preview_assigning(ctx, formation_id, spec, deadline, true).await?;
    let o = outcome.ok_or_else(|| OpsError::Internal("a slot allocation without its outcome".into()))?;
    let m = &o.allocation.minimum_orbits;
    let taken = o.assignment == o.allocation.assignment && !o.allocation.is_given_order();
    Ok(SlotAllocationView {
        taken: if taken { "chosen" } else { "given" },
        members: o
            .assignment
            .iter()
            .enumerate()
            .map(|(j, &s)| SlotMember {
                satellite_id: given[j].satellite_id,
                given_slot: j + 1,
                slot: s + 1,
                dtheta_f_deg: given[s].dtheta_f_deg,
                l: given[s].l,
                minimum_orbits: finite(m[j][s]),
            })
            .collect(),
        bottleneck_orbits: finite(
            o.assignment
                .iter()
                .enumerate()
                .map(|(j, &s)| m[j][s])
                .fold(0.0, f64::max),
        ),
        given_bottleneck_orbits: finite(o.allocation.given_bottleneck_orbits),
        unchecked: o.unchecked.clone(),
        given_maneuver_orbits: o.given_maneuver_orbits,
        chosen_maneuver_orbits: o.chosen_maneuver_orbits,
        gain_orbits: o.gain_orbits,
        gain_days: o.gain_orbits.map(|g| g as f64 * plan.period_s / 86_400.0),
        minimum_orbits: m
            .iter()
            .map(|row| row.iter().map(|&x| x.is_finite().then_some(x)).collect())
            .collect(),
        plan,
    })
}

async fn preview_assigning(
    ctx: &Context,
    formation_id: Option<i64>,
    spec: FormationSpec<MemberTarget>,
    deadline: Option<std::time::Instant>,
    assign_slots: bool,
) -> Result<(PlanPreview, Option<SlotOutcome>), OpsError> {
    let (start, requested) = resolve_start(ctx, &spec, PlanStart::Now)?;
    let horizon_orbits = spec.horizon_orbits;
    let objective = spec.objective;
    let Ok(permit) = ctx.planner.clone().try_acquire_owned() else {
        return Err(OpsError::Busy(
            "the planner is busy with another formation; retry shortly".into(),
        ));
    };
    let snap = match snapshot_of_spec(ctx, formation_id, spec, Some(start)).await? {
        Snapshotted::Ready(s) => *s,
        Snapshotted::Untracked(sid) => {
            return Err(OpsError::unprocessable(
                "tracking",
                format!("satellite {sid} has no tracking yet; post tracking data first"),
            ));
        }
    };
    let oldest = snap.oldest;
    let (p, slots) = compute(
        ctx,
        snap,
        formation_id.unwrap_or(0),
        Asked {
            start: requested,
            accept_stale: false,
            objective,
            assign_slots,
            best_effort: false,
        },
        permit,
        deadline,
    )
    .await?;
    let r = p.result;
    let preview = PlanPreview {
        computed_at: p.created_at,
        oldest_tracking_epoch: oldest,
        tracking_age_s: p.created_at.seconds_since(&oldest),
        status: r.status,
        objective_kind: objective,
        objective: r.objective,
        paper_cost: r.paper_cost,
        minimum_time: r.minimum_time,
        kept_apart: r.kept_apart,
        iterations: r.iterations,
        solve_time_ms: r.solve_time_ms,
        horizon_orbits: r
            .horizon_cut
            .as_ref()
            .map_or(horizon_orbits, |c| c.horizon_orbits as i64),
        period_s: r.period_s,
        maneuver_orbits: r.maneuver_orbits,
        maneuver_days: r.maneuver_orbits.map(|o| o as f64 * r.period_s / 86_400.0),
        predicted_completion: r.predicted_completion,
        altitude_floor_km: r.altitude_floor_km,
        lowest_altitude_km: r.final_altitude_km.iter().copied().reduce(f64::min),
        floor_limited: r.floor_limited,
        lifetime_months: r.lifetime_months.iter().copied().reduce(f64::min),
        reentry_at: r.reentry_at.iter().flatten().copied().min(),
        lifetime_after_maneuver_months: r
            .lifetime_after_maneuver_months
            .iter()
            .flatten()
            .copied()
            .reduce(f64::min),
        horizon_cut: r.horizon_cut,
        floor_until: r.floor_until,
    };
    Ok((preview, slots))
}

/// A plan starting at `start` for the scheduler, waiting for the planner: stored only while the
/// job's lease is held when a fence is given (`None` when it was lost), and then the job's result.
pub async fn plan_for_job(
    ctx: &Context,
    formation_id: i64,
    start: Epoch,
    fence: Option<&JobFence>,
) -> Result<Option<Plan>, OpsError> {
    // Each satellite's drag from the tracking since its latest estimate first (issue 15), so the
    // plan flies the decay measured (estimates it cannot make are logged and the model's decay
    // used); audited as the scheduler's.
    super::drag::estimate_formation(ctx, formation_id, &Actor::Scheduler).await?;
    let permit = ctx
        .planner
        .clone()
        .acquire_owned()
        .await
        .map_err(|e| OpsError::Internal(format!("planner slots closed: {e}")))?;
    let requested = if start <= ctx.now() {
        "now".to_owned()
    } else {
        start.to_string()
    };
    let snap = snapshot(ctx, formation_id, Some(start)).await?;
    let objective = snap.spec.objective;
    let asked = Asked {
        start: requested,
        accept_stale: false,
        objective,
        assign_slots: false,
        best_effort: true,
    };
    let (plan, _) = compute(ctx, snap, formation_id, asked, permit, None).await?;
    Ok(ctx
        .store
        .create_plan(&plan, Actor::Scheduler.as_str(), fence)
        .await?)
}

/// Refuse tracking older than the limit, naming each satellite and its age.
pub fn check_tracking_age(
    ctx: &Context,
    tracked: impl IntoIterator<Item = (String, Epoch)>,
    accept_stale: bool,
) -> Result<(), OpsError> {
    if accept_stale {
        return Ok(());
    }
    let now = ctx.now();
    let limit = ctx.limits.max_tracking_age_s;
    let stale: Vec<String> = tracked
        .into_iter()
        .filter(|(_, epoch)| now.seconds_since(epoch) > limit)
        .map(|(name, epoch)| {
            format!(
                "{name}'s latest tracking ({epoch}) is {} old",
                age_text(now.seconds_since(&epoch))
            )
        })
        .collect();
    if stale.is_empty() {
        return Ok(());
    }
    Err(OpsError::unprocessable(
        "tracking",
        format!(
            "{}, older than the {} limit; post newer tracking, or accept it (accept_stale_tracking in the request, --accept-stale-tracking on the command line)",
            stale.join("; "),
            if limit % 3600.0 == 0.0 {
                format!("{} h", limit / 3600.0)
            } else {
                age_text(limit)
            }
        ),
    ))
}

/// The formation's u bounds must lie inside every satellite's physical drag ratios: LOW_DRAG is
/// u = A_low/A_high, HIGH_DRAG u = 1, and nothing else can be flown.
pub fn check_u_bounds<'a>(
    u_min: f64,
    u_max: f64,
    satellites: impl IntoIterator<Item = &'a Satellite>,
) -> Result<(), OpsError> {
    if u_max > 1.0 + 1e-12 {
        return Err(OpsError::invalid(
            "u_max",
            format!(
                "{u_max} is above 1: HIGH_DRAG (u = 1, the high-drag area) is the most drag a satellite can fly"
            ),
        ));
    }
    for s in satellites {
        let r = s.fields.area_ratio();
        if u_min < r - 1e-12 {
            return Err(OpsError::invalid(
                "u_min",
                format!(
                    "{u_min} is below satellite {} (id {})'s LOW_DRAG ratio A_low/A_high = {r:.4}: it cannot fly less drag than that; use u_min ≥ {r:.4}",
                    s.fields.name, s.id
                ),
            ));
        }
    }
    Ok(())
}

/// The most members a formation has besides its chief: the planner's LP grows with members ×
/// horizon, and one plan holds a solve slot while it runs.
pub const MAX_MEMBERS: usize = 20;

/// The longest planning horizon [orbits]: the paper's examples need up to 2400 (eclipse-only)
/// and about 1100 (ℓ = 2); 10,000 is about 1.8 years at 400 km.
pub const MAX_HORIZON_ORBITS: i64 = 10_000;

/// The service's caps on a formation's size, the field named.
pub fn check_caps(members: usize, horizon_orbits: i64) -> Result<(), OpsError> {
    if members > MAX_MEMBERS {
        return Err(OpsError::invalid(
            "members",
            format!("at most {MAX_MEMBERS} members besides the chief, got {members}"),
        ));
    }
    if horizon_orbits > MAX_HORIZON_ORBITS {
        return Err(OpsError::invalid(
            "horizon_orbits",
            format!("at most {MAX_HORIZON_ORBITS} orbits, got {horizon_orbits}"),
        ));
    }
    Ok(())
}

/// What the eclipse caps need of each satellite, taken from the snapshot before the solve.
struct CapInput {
    settings: EclipseCapSettings,
    orbit: CappedOrbit,
    mean: MeanElements,
}

fn cap_inputs(snap: &Snapshot, period_s: f64) -> Vec<CapInput> {
    let cm = &snap.chief.elements;
    let spec = &snap.spec;
    snap.satellites()
        .map(|c| CapInput {
            settings: EclipseCapSettings {
                e: cm.e,
                i_rad: cm.i_rad,
                period_s,
                margin_s: spec.eclipse_margin_s,
                min_dwell_s: spec.min_dwell_s,
                u_min: c.satellite.fields.area_ratio(),
                u_max: 1.0,
            },
            orbit: CappedOrbit {
                a_m: c.state.elements.a_m,
                raan_rad: c.state.elements.raan_rad,
            },
            mean: c.state.elements,
        })
        .collect()
}

/// Per-satellite, per-orbit caps of u when HIGH_DRAG is flown in eclipse only: each satellite's
/// LOW_DRAG ratio plus (1 − it) times the share of the orbit's drag its eclipse allows (the
/// propagator's decay by argument of latitude: the command timeline weighs windows the same way),
/// within the formation's bounds. CPU work: a few orbits of the J2..J6 propagator per satellite.
fn eclipse_caps(
    inputs: &[CapInput],
    start: &Epoch,
    steps: usize,
    (u_min, u_max): (f64, f64),
) -> Result<Vec<Vec<f64>>, OpsError> {
    let atm = ExponentialAtmosphere::vallado();
    inputs
        .iter()
        .map(|c| {
            let profile = decay_model(&c.mean, &atm, start)
                .map_err(|e| OpsError::unprocessable("tracking", format!("a satellite's decay: {e}")))?
                .profile;
            Ok(eclipse_u_caps(&[(c.orbit, profile)], start, steps, &c.settings)
                .pop()
                .unwrap_or_default()
                .into_iter()
                .map(|u| u.clamp(u_min, u_max))
                .collect())
        })
        .collect()
}

/// The first satellite (index, orbit) that decays below the model's floor within `horizon_orbits`
/// even at the least drag a plan may give it (u_min), checked every 10 orbits.
fn decays_within(
    states: &[(MeanState, Decay)],
    u_min: f64,
    period_s: f64,
    horizon_orbits: usize,
) -> Option<(usize, usize)> {
    const FLOOR_M: f64 = R_EARTH_M + floor::REENTRY_ALTITUDE_M;
    // The earliest of them: the formation follows whichever decays fastest.
    let arrivals = states.iter().enumerate().filter_map(|(k, (s, decay))| {
        let schedule = DragSchedule {
            start: s.epoch,
            period_s,
            u: Vec::new(),
            hold_u: u_min,
        };
        let orbits: Vec<usize> = (1..=horizon_orbits.div_ceil(10))
            .map(|j| (10 * j).min(horizon_orbits))
            .collect();
        let times: Vec<Epoch> = orbits
            .iter()
            .map(|&o| s.epoch.plus_seconds(o as f64 * period_s))
            .collect();
        carry_through(s, decay, &schedule, &times, period_s / 4.0)
            .iter()
            .zip(&orbits)
            .find(|(p, _)| !(p[0].is_finite() && p[0] > FLOOR_M))
            .map(|(_, &o)| (k, o))
    });
    arrivals.min_by_key(|&(_, o)| o)
}

/// Where a satellite holding u_min (the least drag any plan gives it) reaches a floor: the
/// formation's (its drag budget spent, exactly) or the atmosphere model's 150 km (checked every
/// 10 orbits).
#[derive(Debug, Clone, Copy)]
struct FloorReach {
    /// The satellite (0-based, chief first).
    satellite: usize,
    /// Orbits from the start until it reaches it holding u_min.
    orbits: f64,
}

/// The first satellite to reach the formation's floor holding u_min, within `steps` orbits.
fn floor_reached(budgets: &[f64], u_min: f64, steps: usize) -> Option<FloorReach> {
    budgets
        .iter()
        .enumerate()
        .map(|(p, &b)| FloorReach {
            satellite: p,
            orbits: b / u_min,
        })
        .filter(|r| r.orbits < steps as f64)
        .min_by(|a, b| a.orbits.total_cmp(&b.orbits))
}

/// A satellite's drag [orbits at u = 1] over the first `k` steps of its row of u (one orbit
/// each: the service plans on the uniform grid).
fn drag_orbits_until(u: &[f64], k: usize) -> f64 {
    u.iter().take(k).sum()
}

/// How far above the atmosphere model's end (150 km) every plan's floor is at least [m].
const MODEL_FLOOR_MARGIN_M: f64 = 1e3;

/// Most times a plan is cut again where its own drag takes a satellite below 150 km.
const RECUTS: usize = 3;

/// Most plans [`hold_floor_to_maneuver_end`] solves with the floor's rows.
const FLOOR_ROUNDS: usize = 4;

/// A plan that holds the floor to the maneuver's end, where the satellites reach it later
/// holding u_min whatever they fly: with the floor's rows over the first `k` steps, `k` the
/// maneuver's end (at most `k_max`, where u_min alone spends the first budget). From the plan
/// without the rows (`free`): if its drag to its own end keeps every budget it is the plan;
/// else the plan with rows over that end, and if that plan ends later, over its end, up to
/// [`FLOOR_ROUNDS`] times. The plan and the `k` it keeps the floor to: its end, `k_max`, or
/// after the last round the end the rows were last held to.
fn hold_floor_to_maneuver_end<T>(
    free: (LpPlan, T),
    k_max: usize,
    keeps_until: &impl Fn(&LpPlan, usize) -> bool,
    held_until: &impl Fn(usize) -> Result<(LpPlan, T), OpsError>,
) -> Result<((LpPlan, T), usize), OpsError> {
    let end = |p: &LpPlan| p.maneuver_orbits.map_or(k_max, |m| m.clamp(1, k_max));
    let mut k = end(&free.0);
    let mut solved = free;
    for _ in 0..FLOOR_ROUNDS {
        if !keeps_until(&solved.0, k) {
            solved = held_until(k)?;
        }
        let done = end(&solved.0);
        if done <= k || k == k_max {
            return Ok((solved, k));
        }
        // Held to k, it ends later: hold it to where it ends.
        k = done;
    }
    if !keeps_until(&solved.0, k) {
        solved = held_until(k)?;
    }
    Ok((solved, k))
}

/// Per member and node: Δθ [rad], Δa [m], ΔΩ [rad].
type Predicted = [Vec<Vec<f64>>; 3];

/// The planned u flown by the mean-element model: (Δθ [rad], Δa [m], ΔΩ [rad]) of each member
/// per node, from the carried states with each satellite's own decay; and the first node where a
/// satellite is below the atmosphere model's range (150 km), with which (0-based, chief first).
fn predict(
    states: &[(MeanState, Decay)],
    u: &[Vec<f64>],
    hold_u: f64,
    period_s: f64,
    nodes: &[f64],
    initial: &[RelativeState],
) -> (Predicted, Option<(usize, usize)>) {
    let Some((chief0, _)) = states.first() else {
        return ([Vec::new(), Vec::new(), Vec::new()], None);
    };
    let start = chief0.epoch;
    let times: Vec<Epoch> = nodes.iter().map(|k| start.plus_seconds(k * period_s)).collect();
    let paths: Vec<Vec<[f64; 3]>> = states
        .iter()
        .zip(u)
        .map(|((s, decay), row)| {
            let schedule = DragSchedule {
                start,
                period_s,
                u: row.clone(),
                hold_u,
            };
            // Eight steps an orbit, ending on each node (the schedule's mean u is exact).
            carry_through(s, decay, &schedule, &times, period_s / 8.0)
        })
        .collect();
    // Below 150 km the model's density is its constant fallback: the path there is not physics.
    let reentry = paths
        .iter()
        .enumerate()
        .filter_map(|(p, path)| {
            path.iter()
                .position(|x| !(x[0].is_finite() && x[0] > R_EARTH_M + floor::REENTRY_ALTITUDE_M))
                .map(|k| (p, k))
        })
        .min_by_key(|&(_, k)| k);
    let chief = &paths[0];
    let (mut th, mut da, mut dr) = (Vec::new(), Vec::new(), Vec::new());
    for (m, init) in paths.iter().skip(1).zip(initial) {
        th.push(
            m.iter()
                .zip(chief)
                .map(|(p, c)| init.dtheta_rad + (p[2] - m[0][2]) - (c[2] - chief[0][2]))
                .collect(),
        );
        da.push(m.iter().zip(chief).map(|(p, c)| p[0] - c[0]).collect());
        dr.push(
            m.iter()
                .zip(chief)
                .map(|(p, c)| init.draan_rad + (p[1] - m[0][1]) - (c[1] - chief[0][1]))
                .collect(),
        );
    }
    ([th, da, dr], reentry)
}

/// What a plan was asked for.
struct Asked {
    /// How its start was asked for.
    start: String,
    /// Plan from tracking older than the limit.
    accept_stale: bool,
    /// What to minimize.
    objective: PlanObjective,
    /// Allocate the slots (the members' targets) before planning.
    assign_slots: bool,
    /// Keeping pairs apart, plan with the bounds that fit and flag the pairs they cannot keep
    /// rather than refuse (the scheduled re-plan, whose commands the fleet flies next).
    best_effort: bool,
}

/// Plan a formation from its state at `start` (not stored yet), holding a planner slot.
async fn compute(
    ctx: &Context,
    snap: Snapshot,
    formation_id: i64,
    asked: Asked,
    permit: OwnedSemaphorePermit,
    deadline: Option<std::time::Instant>,
) -> Result<(NewPlan, Option<SlotOutcome>), OpsError> {
    let Asked {
        start: requested_start,
        accept_stale,
        objective,
        assign_slots,
        best_effort,
    } = asked;
    check_tracking_age(
        ctx,
        snap.satellites()
            .map(|c| (c.satellite.fields.name.clone(), c.tracking.record.epoch)),
        accept_stale,
    )?;
    let spec = &snap.spec;
    // A formation stored before the caps plans only once it is edited within them.
    check_caps(snap.members.len(), spec.horizon_orbits).map_err(|e| match e {
        OpsError::Invalid { field, reason } => OpsError::unprocessable(
            field,
            format!("the formation is over the service's caps ({reason}); edit the formation"),
        ),
        other => other,
    })?;
    check_u_bounds(spec.u_min, spec.u_max, snap.satellites().map(|c| &c.satellite))?;
    let c = snap.coefficients;
    let orbit = ReferenceOrbit::from_altitude(snap.chief.elements.a_m - R_EARTH_M, snap.chief.elements.i_rad)
        .map_err(|e| OpsError::unprocessable("tracking", format!("the chief's orbit: {e}")))?;
    let targets: Vec<Target> = snap
        .members
        .iter()
        .map(|m| Target {
            dtheta_f_rad: m.target.dtheta_f_deg.to_radians(),
            l: m.target.l,
        })
        .collect();
    let initial: Vec<RelativeState> = snap
        .members
        .iter()
        .map(|m| RelativeState {
            dtheta_rad: m.relative.dtheta_rad,
            da_m: m.relative.da_m,
            draan_rad: m.relative.draan_rad,
            de_m: m.relative.de_m,
            e_m: m.relative.e_m,
            di_rad: m.relative.di_rad,
        })
        .collect();
    let horizon_orbits = spec.horizon_orbits.max(2) as usize;
    let cap_inputs = (spec.placement == PlacementMode::EclipseOnly).then(|| cap_inputs(&snap, c.period_s));
    let request = PlanRequest {
        orbit,
        coefficients: c,
        n_satellites: snap.members.len() + 1,
        u_min: spec.u_min,
        u_max: spec.u_max,
        da_min_m: (spec.da_min_km * 1e3).min(initial.iter().map(|r| r.da_m).fold(0.0, f64::min)),
        da_max_m: (spec.da_max_km * 1e3).max(initial.iter().map(|r| r.da_m).fold(0.0, f64::max)),
        horizon_orbits,
        w_theta: spec.w_theta,
        targets,
        initial: initial.clone(),
    };
    let now = ctx.now();
    let mut input = PlanInput {
        epoch: snap.epoch,
        carried: snap.satellites().map(|s| s.record(&now)).collect(),
        requested_start: Some(requested_start),
        accepted_stale_tracking: accept_stale,
        objective,
        min_separation_km: Some(spec.min_separation_km),
        keep_apart: spec.keep_apart,
        chief_tracking_record_id: snap.chief_tracking_id,
        tracking_record_ids: snap.members.iter().map(|m| m.tracking_id).collect(),
        reference_altitude_km: orbit.altitude_m() / 1e3,
        reference_inclination_deg: orbit.inclination_rad().to_degrees(),
        density_kg_m3: c.density_kg_m3,
        initial: snap
            .members
            .iter()
            .map(|m| InitialState {
                satellite_id: m.target.satellite_id,
                dtheta_deg: m.relative.dtheta_rad.to_degrees(),
                da_m: m.relative.da_m,
                draan_deg: m.relative.draan_rad.to_degrees(),
                target_dtheta_deg: m.target.target_dtheta_deg(),
            })
            .collect(),
        u_caps: if cap_inputs.is_some() {
            UCaps::EclipseOnly
        } else {
            UCaps::Uncapped
        },
        lowest_u_cap: None,
    };
    // The chief first, then the members in order: the rows of `u`.
    let satellite_ids: Vec<i64> = snap.satellites().map(|c| c.satellite.id).collect();
    // One k3 per satellite (issue 15): each satellite's drag factor, its latest estimate when
    // recent (1 without), against `coefficients`' model k3, so the absolute scales; the carries and
    // the floor's profiles below fly the same factors. All 1 leaves the LP the model's.
    let k3_scales = snap.k3_scales();
    let scaled = k3_scales.iter().any(|s| (s - 1.0).abs() > 0.0);
    let states: Vec<(MeanState, Decay)> = snap.satellites().map(|c| (c.state, c.decay.clone())).collect();
    let hold_u = spec.u_min;
    let (min_separation_km, keep_apart) = (spec.min_separation_km, spec.keep_apart);
    // Keeping pairs apart, the plan starts from its predecessor's bounds; those the start or the
    // targets already break cannot hold, and are dropped here with why.
    let carried = if keep_apart && !assign_slots {
        carried_bounds(ctx, formation_id, &snap).await?
    } else {
        None
    };
    let (carried_from, (carried, broken)): (_, (Vec<ThetaBound>, Vec<ThetaBound>)) = match carried {
        Some((id, bounds)) => (
            Some(id),
            bounds
                .into_iter()
                .partition(|b| request.separation_bound_can_hold(b)),
        ),
        None => (None, (Vec::new(), Vec::new())),
    };
    // CPU work off the async runtime; the permit is held until the solve ends.
    let (epoch, bounds) = (snap.epoch, (spec.u_min, spec.u_max));
    let names: Vec<String> = snap
        .satellites()
        .map(|c| c.satellite.fields.name.clone())
        .collect();
    let period_s = c.period_s;
    let start_altitudes_m: Vec<f64> = snap
        .satellites()
        .map(|c| c.state.elements.a_m - R_EARTH_M)
        .collect();
    // Below 150 km the atmosphere model ends and the mean-element prediction with it: whatever the
    // formation's floor, no plan takes a satellite there (1 km above, so a plan held to it is
    // checked inside the model).
    let floor_m = (spec.altitude_floor_km * 1e3).max(floor::REENTRY_ALTITUDE_M + MODEL_FLOOR_MARGIN_M);
    let carried_in = carried.clone();
    let solved = tokio::task::spawn_blocking(move || {
        let carried = carried_in;
        let _permit = permit;
        // The floor under every satellite: the drag that takes it from its start down to it,
        // with its own decay (its C_d A/m, k3 following the atmosphere's profile).
        let profiles: Vec<_> = states
            .iter()
            .map(|(_, decay)| move |h: f64| Ok(decay.k3_at(R_EARTH_M + h)))
            .collect();
        let floor_err = |e: flight_dynamics::AtmosphereError| {
            OpsError::unprocessable("altitude_floor_km", format!("the altitude floor's decay: {e}"))
        };
        let budgets = start_altitudes_m
            .iter()
            .zip(&profiles)
            .map(|(&h, k3)| floor::drag_budget_orbits(k3, period_s, h, floor_m).map_err(floor_err))
            .collect::<Result<Vec<f64>, OpsError>>()?;
        // Past 150 km the atmosphere model ends: a plan reaching there holding u_min stops
        // where it last checked above it (`HorizonCut`).
        let first_cut = decays_within(&states, hold_u, period_s, horizon_orbits).map(|(p, orbit)| FloorReach {
            satellite: p,
            orbits: orbit as f64,
        });
        let mut model_cut = first_cut;
        let mut longest = first_cut.map_or(horizon_orbits, |r| (r.orbits as usize).saturating_sub(10));
        // Holding u_min bounds only the first satellite's own descent: a plan's drag (all of the
        // formation following its fastest-decaying satellite, a maneuver's high drag) can take one
        // below the model's range sooner. The plan flown by the mean-element model says where; it is
        // cut again 10 orbits before, at most `RECUTS` times.
        let mut recuts = 0;
        let first_longest = longest;
        loop {
            if longest < 2 {
                let who = model_cut.map_or(0, |r| r.satellite);
                return Err(OpsError::unprocessable(
                    "horizon_orbits",
                    format!(
                        "{} decays below 150 km (the atmosphere model's floor) within 10 orbits even at u_min = {hold_u}: no plan can be made",
                        names.get(who).map_or("a satellite", String::as_str)
                    ),
                ));
            }
            // Where holding u_min takes a satellite to the formation's floor within the plan,
            // no plan keeps it above the floor to the plan's end: the floor is held to the
            // maneuver's end instead (`FloorUntil`).
            // Over the horizon first cut (the formation's, or where holding u_min leaves the
            // model): a plan cut again for its own drag is the same plan made shorter, and where
            // holding u_min reaches the floor within the horizon first asked for, the floor is
            // still held to the maneuver's end, not to the shorter end (`floor_reached_at` may
            // then fall after the plan's end).
            let reach = floor_reached(&budgets, hold_u, first_longest - 1);
            let caps = cap_inputs
                .as_ref().map(|c| eclipse_caps(c, &epoch, longest - 1, bounds))
                .transpose()?;
            let lowest_cap = caps
                .as_ref()
                .map(|c| c.iter().flatten().copied().fold(f64::INFINITY, f64::min));
            let options = PlanOptions {
                time_grid: TimeGrid::Uniform,
                enforce_minimum_horizon: false,
                objective: objective.planner(),
            };
            let could_not = |e: flight_dynamics::planner::PlanError| {
                if let flight_dynamics::planner::PlanError::BelowFloor { .. } = e {
                    return OpsError::unprocessable("altitude_floor_km", e.to_string());
                }
                if e.status() == Some("max_time") {
                    // Not the formation's fault: the request's deadline stopped the solve.
                    return OpsError::OutOfTime(format!("the planner was stopped at the request's deadline: {e}"));
                }
                OpsError::unprocessable("formation", format!("the planner could not plan: {e}"))
            };
            let settings = PlannerSettings {
                time_limit_s: deadline.map_or(f64::INFINITY, |d| {
                    d.saturating_duration_since(std::time::Instant::now())
                        .as_secs_f64()
                }),
                min_separation_m: min_separation_km * 1e3,
                keep_apart,
                keep_apart_best_effort: best_effort,
                ..PlannerSettings::default()
            };
            // The plan over `longest` orbits, with the floor's rows over its first steps (all:
            // `usize::MAX`) or without (`None`). What does not depend on the targets (the eclipse
            // caps) is the same for every order.
            let request = PlanRequest {
                horizon_orbits: longest,
                ..request.clone()
            };
            let plan_over_raw = |floor_rows: Option<usize>| -> Result<
                (LpPlan, Option<SlotOutcome>),
                flight_dynamics::planner::PlanError,
            > {
                let build = |r: PlanRequest| -> Result<FormationProblem, flight_dynamics::planner::PlanError> {
                    let problem = FormationProblem::with_options(r, options)?;
                    let problem = if scaled {
                        problem.with_k3_scales(k3_scales.clone())?
                    } else {
                        problem
                    };
                    let problem = match &caps {
                        Some(caps) => problem.with_u_caps(caps.clone())?,
                        None => problem,
                    };
                    let (problem, _) = problem.with_separation_bounds(&carried)?;
                    match floor_rows {
                        Some(k) => problem.with_drag_budgets_until(budgets.clone(), k),
                        None => Ok(problem),
                    }
                };
                if assign_slots {
                    let choice = choose_slots_with(&request, &settings, build)?;
                    Ok((choice.plan().clone(), Some(choice.outcome())))
                } else {
                    Ok((build(request.clone()).and_then(|p| p.solve(&settings))?, None))
                }
            };
            let plan_over = |floor_rows: Option<usize>| plan_over_raw(floor_rows).map_err(could_not);
            // Above the floor at node k: every satellite's drag over the first k steps (of one orbit
            // each: the uniform grid) within its budget (the LP's own tolerance, 1e-6 relative).
            let keeps_until = |p: &LpPlan, k: usize| {
                p.u.iter()
                    .zip(&budgets)
                    .all(|(row, &b)| drag_orbits_until(row, k) <= b * (1.0 + 1e-6))
            };
            let ((plan, slots), until) = match reach {
                None => match plan_over_raw(Some(usize::MAX)) {
                    Ok(solved) => (solved, None),
                    // No plan keeps every satellite above the floor to the plan's end though none
                    // reaches it holding u_min within the plan: levelling the formation at the
                    // end takes one below it (the LP's k3 is the start's, where the air is
                    // thinnest: over a long descent it asks more drag of the highest satellite
                    // than the floor's budget, which follows the density down). As where one
                    // reaches the floor holding u_min, the floor is held to the maneuver's end;
                    // `floor_until` names the satellite that reaches it first holding u_min.
                    Err(e) if e.status().is_some_and(|s| s.contains("infeasible")) => {
                        let Some(first) = floor_reached(&budgets, hold_u, usize::MAX) else {
                            return Err(could_not(e));
                        };
                        // Held to every step (the maneuver not ending before), it is the plan that
                        // just failed: the floor is what refuses it.
                        let floor_refuses = |e: OpsError| match e {
                            OpsError::Invalid { .. } | OpsError::Unprocessable { .. } => OpsError::unprocessable(
                                "altitude_floor_km",
                                format!(
                                    "no plan keeps every satellite above the {:.0} km floor to the maneuver's end: {}",
                                    floor_m / 1e3,
                                    e.operator_message()
                                ),
                            ),
                            other => other,
                        };
                        let (solved, k) = hold_floor_to_maneuver_end(
                            plan_over(None)?,
                            longest - 1,
                            &keeps_until,
                            &|k| plan_over(Some(k)),
                        )
                        .map_err(floor_refuses)?;
                        (solved, Some((first, k)))
                    }
                    Err(e) => return Err(could_not(e)),
                },
                Some(r) => {
                    let k_max = ((r.orbits * (1.0 + 1e-12)).floor() as usize).clamp(1, longest - 1);
                    let (solved, k) =
                        hold_floor_to_maneuver_end(plan_over(None)?, k_max, &keeps_until, &|k| plan_over(Some(k)))?;
                    (solved, Some((r, k)))
                }
            };
            // Where the floor is held to the maneuver's end: each satellite's altitude there.
            let until = until
                .map(|(r, k)| {
                    let at_k = start_altitudes_m
                        .iter()
                        .zip(&plan.u)
                        .zip(&profiles)
                        .map(|((&h, row), k3)| {
                            floor::end_altitude_m(k3, period_s, h, drag_orbits_until(row, k)).map_err(floor_err)
                        })
                        .collect::<Result<Vec<f64>, OpsError>>()?;
                    Ok::<_, OpsError>((r, k, at_k))
                })
                .transpose()?;
            let ends = start_altitudes_m
                .iter()
                .zip(&plan.satellite_drag_orbits)
                .zip(&profiles)
                .map(|((&h, &d), k3)| floor::end_altitude_m(k3, period_s, h, d).map_err(floor_err))
                .collect::<Result<Vec<f64>, OpsError>>()?;
            // In the static atmosphere [s]; the solar cycle is applied once the plan is final.
            let lifetimes = ends
                .iter()
                .zip(&profiles)
                .map(|(&h, k3)| floor::lifetime_s(k3, h, hold_u).map_err(floor_err))
                .collect::<Result<Vec<f64>, OpsError>>()?;
            let (predicted, reentry) = predict(
                &states,
                &plan.u,
                hold_u,
                plan.period_s,
                &plan.node_orbits,
                &initial,
            );
            if let Some((who, node)) = reentry {
                let orbit = plan.node_orbits.get(node).copied().unwrap_or(longest as f64);
                let shorter = (orbit as usize).saturating_sub(10);
                if recuts < RECUTS && shorter >= 2 && shorter < longest {
                    recuts += 1;
                    model_cut = Some(FloorReach { satellite: who, orbits: orbit });
                    longest = shorter;
                    continue;
                }
                return Err(OpsError::unprocessable(
                    "horizon_orbits",
                    format!(
                        "{} decays below 150 km (the atmosphere model's floor) by orbit {orbit:.0} of the {longest} planned: use a shorter horizon_orbits",
                        names.get(who).map_or("a satellite", String::as_str)
                    ),
                ));
            }
            break Ok::<_, OpsError>((plan, predicted, lowest_cap, slots, (ends, lifetimes), (model_cut, longest, until)));
        }
    })
    .await;
    ctx.metrics.planner_runs.fetch_add(1, Ordering::Relaxed);
    let (plan, [p_theta, p_da, p_raan], lowest_cap, slots, (ends, lifetimes), (model_cut, longest, until)) =
        solved.map_err(|e| OpsError::Internal(format!("planner worker: {e}")))??;
    let at_orbits = |o: f64| snap.epoch.plus_seconds(o * period_s).round_to_us();
    let horizon_cut = model_cut.map(|r| HorizonCut {
        formation_horizon_orbits: horizon_orbits,
        horizon_orbits: longest,
        satellite_id: satellite_ids[r.satellite],
        floor_km: floor::REENTRY_ALTITUDE_M / 1e3,
        floor_reached_at: at_orbits(r.orbits),
    });
    let floor_until = until.map(|(r, k, at_k)| FloorUntil {
        until_orbits: k,
        until: at_orbits(k as f64),
        satellite_id: satellite_ids[r.satellite],
        floor_reached_at: at_orbits(r.orbits),
        altitude_km: at_k.iter().map(|h| h / 1e3).collect(),
    });
    let horizon_orbits = longest;
    input.lowest_u_cap = lowest_cap;
    if let Some(o) = &slots {
        for (state, &s) in input.initial.iter_mut().zip(&o.assignment) {
            state.target_dtheta_deg = snap.members[s].target.target_dtheta_deg();
        }
    }
    // A horizon longer than an orbit lasts: the mean-element prediction leaves the atmosphere
    // model (the satellite decays below its range) and turns non-finite. Never stored (JSON has
    // no NaN): the operator is told which satellite and from which orbit.
    let first_bad = p_theta
        .iter()
        .zip(&p_da)
        .zip(&p_raan)
        .filter_map(|((th, da), dr)| {
            (0..th.len()).find(|&k| !(th[k].is_finite() && da[k].is_finite() && dr[k].is_finite()))
        })
        .min();
    if let Some(k) = first_bad {
        let orbit = plan.node_orbits.get(k).copied().unwrap_or(0.0);
        return Err(OpsError::unprocessable(
            "horizon_orbits",
            format!(
                "the formation decays out of the atmosphere model's range (a satellite below 150 km) by orbit {orbit:.0} of the {horizon_orbits} planned: use a shorter horizon_orbits"
            ),
        ));
    }
    let predicted_completion = plan
        .maneuver_orbits
        .map(|o| snap.epoch.plus_seconds(o as f64 * plan.period_s).round_to_us());
    let to_deg = |rows: Vec<Vec<f64>>| -> Vec<Vec<f64>> {
        rows.into_iter()
            .map(|v| v.into_iter().map(f64::to_degrees).collect())
            .collect()
    };
    let minimum_time = plan.minimum_time.as_ref().map(|m| MinimumTimeResult {
        arrival_orbits: m.arrival_orbits,
        arrival: snap
            .epoch
            .plus_seconds(m.arrival_orbits * plan.period_s)
            .round_to_us(),
        arrival_tests: m.arrival_tests,
        l1_maneuver_orbits: m.l1_maneuver_orbits,
        l1_paper_cost: m.l1_paper_cost,
        l1_drag_orbits: m.l1_drag_orbits,
        search_time_ms: m.search_time_s * 1e3,
    });
    let separations = plan
        .separations
        .iter()
        .map(|s| SeparationResult {
            satellite_id: satellite_ids[s.a - 1],
            other_satellite_id: satellite_ids[s.b - 1],
            min_separation_km: s.min_separation_m / 1e3,
            at_orbits: s.at_orbits,
            at: snap.epoch.plus_seconds(s.at_orbits * plan.period_s).round_to_us(),
            da_m: s.da_m,
            crossing: s.crossing,
            below_minimum: s.below_minimum,
            eccentricity_m: s.eccentricity_m,
            expected_km: Some(s.expected_separation_m / 1e3),
        })
        .collect();
    let floor_limited = plan.floor_limited.iter().map(|&p| satellite_ids[p - 1]).collect();
    let pairs_too_close = if keep_apart {
        plan.separations.iter().filter(|s| s.below_minimum).count()
    } else {
        0
    };
    // From the plan's end, at the density the plan was made with carried by the solar cycle's
    // expected course from the plan's start [s].
    let plan_end = snap
        .epoch
        .plus_seconds(plan.node_orbits.last().copied().unwrap_or(0.0) * plan.period_s);
    let cycle = SolarCycle::expected();
    let lifetimes: Vec<f64> = lifetimes
        .iter()
        .map(|&s| cycle.seconds_to_spend(&snap.epoch, &plan_end, s))
        .collect();
    let reentry_at: Vec<Option<Epoch>> = lifetimes
        .iter()
        .map(|&s| s.is_finite().then(|| plan_end.plus_seconds(s).round_to_us()))
        .collect();
    let lifetime_after_maneuver_months = predicted_completion
        .map(|done| {
            reentry_at
                .iter()
                .map(|t| t.map(|t| t.seconds_since(&done) / (DAYS_PER_MONTH * SECONDS_PER_DAY)))
                .collect()
        })
        .unwrap_or_default();
    let result = PlanResult {
        draan_deg: to_deg(p_raan),
        dtheta_deg: to_deg(p_theta),
        da_m: p_da,
        lp_dtheta_deg: to_deg(plan.dtheta_rad.clone()),
        lp_da_m: plan.da_m.clone(),
        lp_draan_deg: to_deg(
            plan.predicted_draan_rad(
                &snap.coefficients,
                &snap
                    .members
                    .iter()
                    .map(|m| m.relative.draan_rad)
                    .collect::<Vec<_>>(),
            ),
        ),
        status: plan.status,
        objective: plan.objective,
        paper_cost: Some(plan.paper_cost),
        drag_orbits: Some(plan.drag_orbits),
        minimum_time,
        separations,
        kept_apart: plan
            .kept_apart
            .iter()
            .map(|&(a, b)| [satellite_ids[a - 1], satellite_ids[b - 1]])
            .collect(),
        separation_bounds: plan
            .separation_bounds
            .iter()
            .map(|b| {
                let from = carried.contains(b).then_some(carried_from).flatten();
                bound_record(b, &satellite_ids, (snap.epoch, plan.period_s), from, None)
            })
            .collect(),
        pairs_too_close,
        crossing_gates: plan
            .crossing_gates
            .iter()
            .map(|g| CrossingGate {
                satellite_id: satellite_ids[g.a - 1],
                other_satellite_id: satellite_ids[g.b - 1],
                from: snap
                    .epoch
                    .plus_seconds(g.from_node as f64 * plan.period_s)
                    .round_to_us(),
                to: snap
                    .epoch
                    .plus_seconds(g.to_node as f64 * plan.period_s)
                    .round_to_us(),
                min_abs_da_m: g.da_min_m,
            })
            .collect(),
        separation_bounds_dropped: broken
            .iter()
            .map(|b| (b, "the pair is already past it, or its targets changed"))
            .chain(
                carried
                    .iter()
                    // A carried bound the plan holds a tighter copy of is not dropped: the
                    // tighter one holds it (and is listed as this plan's own).
                    .filter(|b| !plan.separation_bounds.iter().any(|held| held.implies(b)))
                    .map(|b| (b, "no plan from where the pairs are now keeps it: planned afresh")),
            )
            .map(|(b, why)| {
                bound_record(
                    b,
                    &satellite_ids,
                    (snap.epoch, plan.period_s),
                    carried_from,
                    Some(why.to_owned()),
                )
            })
            .collect(),
        iterations: plan.iterations,
        solve_time_ms: plan.solve_time_s * 1e3,
        period_s: plan.period_s,
        maneuver_orbits: plan.maneuver_orbits,
        predicted_completion,
        satellite_ids,
        u: plan.u,
        node_orbits: plan.node_orbits,
        max_dynamics_residual_rad: plan.residuals.max_dynamics_residual_rad,
        max_dynamics_residual_m: plan.residuals.max_dynamics_residual_m,
        altitude_floor_km: Some(floor_m / 1e3),
        final_altitude_km: ends.iter().map(|h| h / 1e3).collect(),
        floor_limited,
        lifetime_months: lifetimes
            .iter()
            .map(|s| s / (DAYS_PER_MONTH * SECONDS_PER_DAY))
            .collect(),
        reentry_at,
        lifetime_after_maneuver_months,
        horizon_cut,
        floor_until,
    };
    Ok((
        NewPlan {
            formation_id,
            created_at: now,
            input,
            result,
        },
        slots,
    ))
}

/// The bounds of the formation's latest plan, as bounds of this snapshot's problem, when that
/// plan was of the same satellites in the same order with the same targets (the bounds were made
/// for those targets).
async fn carried_bounds(
    ctx: &Context,
    formation_id: i64,
    snap: &Snapshot,
) -> Result<Option<(i64, Vec<ThetaBound>)>, OpsError> {
    let Some(last) = ctx.store.list_plans(formation_id, 1).await?.into_iter().next() else {
        return Ok(None);
    };
    let ids: Vec<i64> = snap.satellites().map(|c| c.satellite.id).collect();
    let same_targets = last.input.initial.len() == snap.members.len()
        && last.input.initial.iter().zip(&snap.members).all(|(was, m)| {
            was.satellite_id == m.target.satellite_id
                && (was.target_dtheta_deg - m.target.target_dtheta_deg()).abs() < 1e-9
        });
    if last.result.satellite_ids != ids || !same_targets {
        return Ok(None);
    }
    let position = |id: i64| ids.iter().position(|&x| x == id).map(|p| p + 1);
    let bounds = last
        .result
        .separation_bounds
        .iter()
        .filter_map(|b| {
            let (a, c) = (position(b.satellite_id)?, position(b.other_satellite_id)?);
            let lower = b.dtheta_min_deg.map_or(f64::NEG_INFINITY, f64::to_radians);
            let upper = b.dtheta_max_deg.map_or(f64::INFINITY, f64::to_radians);
            // The node of this plan's grid it starts to hold at (one orbit a step).
            let from_node = b.holds_from.map_or(1, |t| {
                (t.seconds_since(&snap.epoch) / snap.coefficients.period_s)
                    .ceil()
                    .max(1.0) as usize
            });
            // Stored the other way round: the same bound on the negated difference.
            Some(if a < c {
                ThetaBound {
                    a,
                    b: c,
                    lower_rad: lower,
                    upper_rad: upper,
                    from_node,
                }
            } else {
                ThetaBound {
                    a: c,
                    b: a,
                    lower_rad: -upper,
                    upper_rad: -lower,
                    from_node,
                }
            })
        })
        .collect();
    Ok(Some((last.id, bounds)))
}

/// A bound as the service reports it, of a plan starting at `epoch` with steps of `period_s`.
fn bound_record(
    b: &ThetaBound,
    ids: &[i64],
    (epoch, period_s): (Epoch, f64),
    carried_from: Option<i64>,
    dropped: Option<String>,
) -> SeparationBound {
    let deg = |x: f64| x.is_finite().then(|| x.to_degrees());
    SeparationBound {
        satellite_id: ids[b.a - 1],
        other_satellite_id: ids[b.b - 1],
        dtheta_min_deg: deg(b.lower_rad),
        dtheta_max_deg: deg(b.upper_rad),
        holds_from: (b.from_node > 1)
            .then(|| epoch.plus_seconds(b.from_node as f64 * period_s).round_to_us()),
        carried_from_plan_id: carried_from,
        dropped_because: dropped,
    }
}

pub use crate::model::plan::PlanSummary;

/// The largest page of plans.
pub const MAX_PLANS_PAGE: i64 = 500;

/// The newest plans of a formation, newest first, without their bodies (`limit`: default 20,
/// at most [`MAX_PLANS_PAGE`]).
pub async fn list(
    ctx: &Context,
    formation_id: i64,
    limit: Option<i64>,
) -> Result<Vec<PlanSummary>, OpsError> {
    let limit = page_limit(limit, 20, MAX_PLANS_PAGE)?;
    ctx.formation(formation_id).await?;
    // One query: the summary fields read out of the stored documents, and who made each plan
    // from the audit log.
    Ok(ctx.store.list_plan_summaries(formation_id, limit).await?)
}

/// One plan.
pub async fn get(ctx: &Context, id: i64) -> Result<Plan, OpsError> {
    ctx.store
        .get_plan(id)
        .await?
        .ok_or_else(|| OpsError::NotFound(format!("plan {id} does not exist")))
}

/// The formation's latest plan, or why there is none.
pub async fn latest(ctx: &Context, formation_id: i64) -> Result<Plan, OpsError> {
    ctx.store
        .list_plans(formation_id, 1)
        .await?
        .into_iter()
        .next()
        .ok_or_else(|| {
            OpsError::unprocessable(
                "plan_id",
                format!(
                    "formation {formation_id} has no plan yet; POST /api/v1/formations/{formation_id}/plans first"
                ),
            )
        })
}
