//! A formation's snapshot at an instant: every satellite's latest tracked mean state carried
//! forward to it with the attitude it actually flew (the exported command plans' commands; the
//! formation's default attitude where none covered it), its state relative to the chief, and the
//! linear dynamics about the chief's orbit there.
//!
//! The decay of the carry and of the linear model is the high-fidelity propagator's: the density
//! that puts k3 = −ρ (C_d A/m) √(μ a) on the decay the propagator flies (co-rotating atmosphere,
//! geodetic altitude, J2..J6; `flight_dynamics::decay`), following Vallado's profile as a falls.
//! Plans start from a snapshot; the formation's state and the drift watch read one.

use std::sync::Arc;

use flight_dynamics::atmosphere::outside_planning_range;
use flight_dynamics::constants::{MU_EARTH_M3_S2, R_EARTH_M};
use flight_dynamics::decay::{DecayModel, DragWeighted, decay_model};
use flight_dynamics::mean_elements::MeanElements;
use flight_dynamics::mean_track::{AttitudeHistory, Decay, MeanState, carry_through};
use flight_dynamics::propagator::AttitudeMode;
use flight_dynamics::relative::RelativeMeanState;
use flight_dynamics::{Atmosphere, ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft};

use super::{Context, OpsError};
use crate::model::Epoch;
use crate::model::command_plan::CommandPlan;
use crate::model::drag::{
    DRAG_FACTOR_MAX_AGE_S, DRAG_FACTOR_MAX_SIGMA, DragEstimateRecord, DragFactorUsed, FittedA, pooled_factors,
};
use crate::model::formation::{FormationSpec, MemberTarget};
use crate::model::plan::CarriedState;
use crate::model::satellite::Satellite;
use crate::model::tracking::TrackingRecord;

/// Longest step of the carry [s]: the attitude's mean over each step is exact, so the step only
/// bounds the error of the J2 rates and the density following a (centimetres over a week).
const CARRY_STEP_S: f64 = 60.0;

/// The atmosphere the service plans with (Vallado's exponential table).
fn atmosphere() -> Arc<dyn Atmosphere> {
    Arc::new(ExponentialAtmosphere::vallado())
}

/// The linear dynamics (k1..k4, Vallado's density) about a satellite's mean orbit, for drag ratios
/// in [u_min, u_max]: what views need for k4 and feasibility checks. Plans use the calibrated
/// [`Snapshot::coefficients`].
pub fn linearize(
    sat: &Satellite,
    mean: &MeanElements,
    u_min: f64,
    u_max: f64,
) -> Result<LinearCoefficients, OpsError> {
    let orbit = reference_orbit(sat, mean)?;
    LinearCoefficients::new(
        &orbit,
        &spacecraft(sat, u_min, u_max)?,
        &ExponentialAtmosphere::vallado(),
    )
    .map_err(|e| OpsError::unprocessable("tracking", format!("satellite {}'s orbit: {e}", sat.fields.name)))
}

fn reference_orbit(sat: &Satellite, mean: &MeanElements) -> Result<ReferenceOrbit, OpsError> {
    let altitude_m = mean.a_m - R_EARTH_M;
    if let Some(why) = outside_planning_range(altitude_m) {
        return Err(OpsError::unprocessable(
            "tracking",
            format!(
                "satellite {} (id {}) has a mean altitude of {why}",
                sat.fields.name, sat.id
            ),
        ));
    }
    ReferenceOrbit::from_altitude(altitude_m, mean.i_rad).map_err(|e| {
        OpsError::unprocessable("tracking", format!("satellite {}'s orbit: {e}", sat.fields.name))
    })
}

fn spacecraft(sat: &Satellite, u_min: f64, u_max: f64) -> Result<Spacecraft, OpsError> {
    Spacecraft::new(
        sat.fields.mass_kg,
        sat.fields.drag_coefficient,
        sat.fields.area_high_m2,
        u_min,
        u_max,
    )
    .map_err(|e| OpsError::invalid("u_min", e.to_string()))
}

/// A satellite's model decay (f = 1) from its own tracking record: k3 = −ρ_eff (C_d A/m) √(μ a)
/// at the record's mean a, ρ_eff the density with which it is the propagator's decay there,
/// following the atmosphere's profile elsewhere (as the snapshot's carries, there from the
/// chief's record).
pub(crate) fn model_decay(sat: &Satellite, tracking: &TrackingRecord) -> Result<Decay, OpsError> {
    let atm = atmosphere();
    let mean = tracking.record.mean;
    let rho = effective_density_memo(&mean, atm.as_ref(), &tracking.record.epoch).map_err(|e| {
        OpsError::unprocessable("tracking", format!("satellite {}'s decay: {e}", sat.fields.name))
    })?;
    let k3_ref = -rho * sat.fields.ballistic_m2_kg() * (MU_EARTH_M3_S2 * mean.a_m).sqrt();
    Ok(Decay::following(k3_ref, mean.a_m, atm))
}

/// A satellite's latest tracking carried to the snapshot epoch.
#[derive(Debug, Clone)]
pub struct Carried {
    /// The satellite.
    pub satellite: Satellite,
    /// Its latest tracking record.
    pub tracking: TrackingRecord,
    /// Its decay (the propagator's drag, following altitude).
    pub decay: Decay,
    /// Its mean state at the snapshot epoch.
    pub state: MeanState,
    /// The exported command plans whose commands it flew on the way.
    pub flown_command_plan_ids: Vec<i64>,
    /// Its drag factor, when a recent estimate scaled `decay` ([`drag_factors_at`]).
    pub drag_factor: Option<DragFactorUsed>,
    /// The fitted mean a it was carried from instead of its latest record's ([`fitted_start`]).
    pub fitted_a: Option<FittedA>,
}

impl Carried {
    /// k3 at the carried a [m/s] (ȧ at u = 1).
    #[must_use]
    pub fn k3_m_per_s(&self) -> f64 {
        self.decay.k3_at(self.state.elements.a_m)
    }

    /// The effective density at the carried a [kg/m³].
    #[must_use]
    pub fn effective_density_kg_m3(&self) -> f64 {
        let a = self.state.elements.a_m;
        -self.k3_m_per_s() / (self.satellite.fields.ballistic_m2_kg() * (MU_EARTH_M3_S2 * a).sqrt())
    }

    /// What a plan records of it, with the age of its tracking at `now`.
    #[must_use]
    pub fn record(&self, now: &Epoch) -> CarriedState {
        let el = &self.state.elements;
        CarriedState {
            satellite_id: self.satellite.id,
            tracking_record_id: self.tracking.id,
            tracking_epoch: self.tracking.record.epoch,
            tracking_age_s: now.seconds_since(&self.tracking.record.epoch),
            a_m: el.a_m,
            e: el.e,
            inclination_deg: el.i_rad.to_degrees(),
            raan_deg: el.raan_rad.to_degrees(),
            arg_latitude_deg: el.theta_rad.to_degrees(),
            argp_deg: el.argp_rad.map(f64::to_degrees),
            flown_command_plan_ids: self.flown_command_plan_ids.clone(),
            effective_density_kg_m3: self.effective_density_kg_m3(),
            k3_m_per_s: self.k3_m_per_s(),
            drag_factor: self.drag_factor,
            fitted_a: self.fitted_a,
        }
    }
}

/// A member at the snapshot epoch.
#[derive(Debug, Clone)]
pub struct MemberSnapshot {
    /// Its target.
    pub target: MemberTarget,
    /// The tracking record used.
    pub tracking_id: i64,
    /// That record's epoch.
    pub tracking_epoch: Epoch,
    /// Its state relative to the chief at the snapshot epoch.
    pub relative: RelativeMeanState,
    /// Its carried state.
    pub carried: Carried,
}

/// A formation's satellites carried to one epoch, and the linearization about the chief there.
#[derive(Debug, Clone)]
pub struct Snapshot {
    /// The formation's fields.
    pub spec: FormationSpec<MemberTarget>,
    /// The chief's tracking record.
    pub chief_tracking_id: i64,
    /// The epoch every state was carried to.
    pub epoch: Epoch,
    /// The oldest tracking epoch used.
    pub oldest: Epoch,
    /// The chief's mean state at the epoch.
    pub chief: MeanState,
    /// The chief carried.
    pub chief_carried: Carried,
    /// The linear dynamics about it, with the calibrated density.
    pub coefficients: LinearCoefficients,
    /// The members, in order.
    pub members: Vec<MemberSnapshot>,
}

impl Snapshot {
    /// The chief and the members, in the planner's row order.
    pub fn satellites(&self) -> impl Iterator<Item = &Carried> {
        std::iter::once(&self.chief_carried).chain(self.members.iter().map(|m| &m.carried))
    }

    /// THE PER-SATELLITE DRAG FACTORS FOR THE PLAN, in the planner's row order (the chief first):
    /// each satellite's k3 over the model's (its latest drag estimate's factor when recent, else
    /// 1). [`Self::coefficients`] keep the model's k3 (f = 1, the chief's density unscaled), so
    /// these are the absolute scales the plan's LP takes
    /// (`FormationProblem::with_k3_scales`, in `ops::plans`). The carries to the
    /// snapshot, each satellite's `decay` (the altitude floor's k3 profiles) and the command
    /// plan's week already fly them.
    #[must_use]
    pub fn k3_scales(&self) -> Vec<f64> {
        self.satellites()
            .map(|c| c.drag_factor.map_or(1.0, |f| f.factor))
            .collect()
    }
}

/// A snapshot, or why there is none yet.
#[derive(Debug, Clone)]
pub enum Snapshotted {
    /// Every satellite has tracking.
    Ready(Box<Snapshot>),
    /// This satellite (the chief or a member) has no tracking yet: nothing to compare or plan
    /// from.
    Untracked(i64),
}

/// The attitude a satellite flew, from the formation's exported command plans (by export time:
/// a later export takes over from its window's start) and the default attitude elsewhere.
pub(crate) fn flown_attitude(
    satellite_id: i64,
    flown: &[CommandPlan],
    default_mode: AttitudeMode,
    u_low: f64,
) -> (AttitudeHistory, Vec<i64>) {
    let mut history = AttitudeHistory::new(default_mode, u_low);
    let mut ids = Vec::new();
    // Commands take effect once uplinked, from the window's start.
    let opens = |cp: &CommandPlan| cp.exported_at.map(|x| x.max(cp.start));
    for cp in flown {
        let (Some(from), Some(sat)) = (
            opens(cp),
            cp.document
                .satellites
                .iter()
                .find(|s| s.satellite_id == satellite_id),
        ) else {
            continue;
        };
        // Replaced: its commands run until its successor's take over (the successor's window
        // start, once uplinked), not from the successor's uplink: on board, a window waits for
        // its start (the week's plan is uplinked half a day ahead). A successor not among
        // `flown` (the plans whose windows overlap the span asked about) starts after that span,
        // so within it this plan ran to its end.
        let successor = cp.replaced_by.and_then(|id| flown.iter().find(|c| c.id == id));
        let to = match successor.and_then(opens) {
            Some(next) => cp.end.min(next),
            None => cp.end,
        };
        if to > from {
            ids.push(cp.id);
            history.add_window(
                from,
                to,
                sat.commands.iter().map(|c| (c.time, c.command)).collect(),
            );
        }
    }
    (history, ids)
}

/// The formation's snapshot at `at` (default: the latest tracking epoch among its satellites),
/// when every satellite has tracking.
pub async fn snapshot_if_tracked(ctx: &Context, id: i64, at: Option<Epoch>) -> Result<Snapshotted, OpsError> {
    let f = ctx.formation(id).await?;
    snapshot_of_spec(ctx, Some(id), f.spec, at).await
}

/// [`snapshot_if_tracked`] of a formation as `spec` has it (an edit not saved yet, or a new
/// formation when `formation_id` is `None`): the commands flown are the stored formation's.
pub async fn snapshot_of_spec(
    ctx: &Context,
    formation_id: Option<i64>,
    spec: FormationSpec<MemberTarget>,
    at: Option<Epoch>,
) -> Result<Snapshotted, OpsError> {
    let ids: Vec<i64> = std::iter::once(spec.chief_id).chain(spec.member_ids()).collect();
    // Two queries whatever the formation's size (a read of the state is a dashboard's poll).
    let mut satellites = ctx.store.satellites_by_ids(&ids).await?;
    let mut latest = ctx.store.latest_tracking_of(&ids).await?;
    let mut tracked: Vec<(Satellite, TrackingRecord)> = Vec::with_capacity(ids.len());
    for sid in ids {
        let sat = satellites
            .iter()
            .position(|s| s.id == sid)
            .map(|k| satellites.swap_remove(k))
            .ok_or_else(|| match formation_id {
                Some(id) => OpsError::Internal(format!("formation {id}: satellite {sid} vanished")),
                None => OpsError::unprocessable("members", format!("satellite {sid} does not exist")),
            })?;
        match latest.iter().position(|t| t.record.satellite_id == sid) {
            Some(k) => tracked.push((sat, latest.swap_remove(k))),
            None => return Ok(Snapshotted::Untracked(sid)),
        }
    }
    for (sat, t) in &tracked {
        reference_orbit(sat, &t.record.mean)?;
    }
    let epochs = tracked.iter().map(|(_, t)| t.record.epoch);
    let latest = epochs
        .clone()
        .max()
        .ok_or_else(|| OpsError::Internal("empty formation".into()))?;
    let oldest = epochs.min().unwrap_or(latest);
    let epoch = at.unwrap_or(latest);
    let flown = if let (Some(id), true) = (formation_id, epoch > oldest) {
        ctx.store.flown_command_plans(id, oldest, epoch).await?
    } else {
        Vec::new()
    };
    let default_mode = spec.default_attitude;
    // Each satellite's drag factor, where a recent estimate gives one: its decay is scaled by it;
    // and the fitted a it starts from, where its latest estimate fitted its latest record.
    let sids: Vec<i64> = tracked.iter().map(|(s, _)| s.id).collect();
    let estimates = ctx.store.latest_drag_estimates(&sids).await?;
    let factors = factors_from(&estimates, &sids, &epoch);
    let fitted: Vec<Option<FittedA>> = tracked.iter().map(|(_, t)| fitted_start(&estimates, t)).collect();
    let chief_mean = tracked[0].1.record.mean;
    let chief_epoch = tracked[0].1.record.epoch;
    // The effective density (a few orbits of the J2..J6 propagator) and the carries: CPU work.
    let carried = tokio::task::spawn_blocking(move || -> Result<Vec<Carried>, OpsError> {
        let atm = atmosphere();
        let a_ref = chief_mean.a_m;
        let rho_ref = effective_density_memo(&chief_mean, atm.as_ref(), &chief_epoch)
            .map_err(|e| OpsError::unprocessable("tracking", format!("the chief's decay: {e}")))?;
        tracked
            .into_iter()
            .zip(factors)
            .zip(fitted)
            .map(|(((satellite, tracking), drag_factor), fitted_a)| {
                let f = &satellite.fields;
                let scale = drag_factor.map_or(1.0, |d| d.factor);
                let k3_ref = -rho_ref * scale * f.ballistic_m2_kg() * (MU_EARTH_M3_S2 * a_ref).sqrt();
                let decay = Decay::following(k3_ref, a_ref, atm.clone());
                let (history, ids) = flown_attitude(satellite.id, &flown, default_mode, f.area_ratio());
                let mut initial = tracking.mean_state();
                if let Some(f) = fitted_a {
                    initial.elements.a_m = f.fitted_a_m;
                }
                let state = if epoch >= initial.epoch {
                    // By the attitude's time, not yet by its drag as the drag estimate counts it
                    // (`flown_drag`): README, "Where on the orbit the drag was flown".
                    let [a_m, raan, theta] =
                        carry_through(&initial, &decay, &history, &[epoch], CARRY_STEP_S)[0];
                    let (e, argp_rad) = initial.elements.e_argp_after(epoch.seconds_since(&initial.epoch));
                    MeanState {
                        epoch,
                        elements: MeanElements {
                            a_m,
                            e,
                            raan_rad: raan.rem_euclid(std::f64::consts::TAU),
                            theta_rad: theta.rem_euclid(std::f64::consts::TAU),
                            argp_rad,
                            ..initial.elements
                        },
                    }
                } else {
                    // Tracking dated after the epoch (minutes, usually): back along the default
                    // attitude's decay.
                    let u = match default_mode {
                        AttitudeMode::HighDrag => 1.0,
                        AttitudeMode::LowDrag => f.area_ratio(),
                    };
                    initial.carried(&epoch, -decay.k3_at(initial.elements.a_m) * u)
                };
                Ok(Carried {
                    satellite,
                    tracking,
                    decay,
                    state,
                    flown_command_plan_ids: ids,
                    drag_factor,
                    fitted_a,
                })
            })
            .collect()
    })
    .await
    .map_err(|e| OpsError::Internal(format!("snapshot worker: {e}")))??;
    let mut carried = carried.into_iter();
    let chief = carried
        .next()
        .ok_or_else(|| OpsError::Internal("empty formation".into()))?;
    let orbit = reference_orbit(&chief.satellite, &chief.state.elements)?;
    // The model's density (f = 1): the drag factors reach the plan per satellite
    // ([`Snapshot::k3_scales`]), not through the chief's.
    let coefficients = LinearCoefficients::with_density(
        &orbit,
        &spacecraft(&chief.satellite, spec.u_min, spec.u_max)?,
        chief.effective_density_kg_m3() / chief.drag_factor.map_or(1.0, |d| d.factor),
    );
    let members = spec
        .members
        .iter()
        .zip(carried)
        .map(|(target, c)| MemberSnapshot {
            target: *target,
            tracking_id: c.tracking.id,
            tracking_epoch: c.tracking.record.epoch,
            relative: RelativeMeanState::between(&chief.state.elements, &c.state.elements, coefficients.k4),
            carried: c,
        })
        .collect();
    Ok(Snapshotted::Ready(Box::new(Snapshot {
        chief_tracking_id: chief.tracking.id,
        chief: chief.state,
        chief_carried: chief,
        spec,
        epoch,
        oldest,
        coefficients,
        members,
    })))
}

/// The formation's snapshot at `at` (default: its latest tracking epoch); a satellite without
/// tracking is `Unprocessable`.
pub async fn snapshot(ctx: &Context, id: i64, at: Option<Epoch>) -> Result<Snapshot, OpsError> {
    match snapshot_if_tracked(ctx, id, at).await? {
        Snapshotted::Ready(s) => Ok(*s),
        Snapshotted::Untracked(sid) => Err(OpsError::unprocessable(
            "tracking",
            format!("satellite {sid} has no tracking yet; post tracking data first"),
        )),
    }
}

/// The drag factor each of `satellite_ids` (in order, one formation's) flies at `at`: its latest
/// estimate when that estimate's epoch is within [`DRAG_FACTOR_MAX_AGE_S`] of `at` and its σ at
/// most [`DRAG_FACTOR_MAX_SIGMA`], pooled with the others' so used ([`pooled_factors`]), else
/// none (the model's decay). One query. `ops::drag` makes the estimates; this is the one read of
/// them plans use.
pub async fn drag_factors_at(
    ctx: &Context,
    satellite_ids: &[i64],
    at: &Epoch,
) -> Result<Vec<Option<DragFactorUsed>>, OpsError> {
    let latest = ctx.store.latest_drag_estimates(satellite_ids).await?;
    Ok(factors_from(&latest, satellite_ids, at))
}

/// [`drag_factors_at`] from the satellites' latest estimates.
fn factors_from(
    latest: &[DragEstimateRecord],
    satellite_ids: &[i64],
    at: &Epoch,
) -> Vec<Option<DragFactorUsed>> {
    let mut used: Vec<Option<DragFactorUsed>> = satellite_ids
        .iter()
        .map(|sid| {
            latest
                .iter()
                .find(|e| e.satellite_id == *sid)
                .map(|e| DragFactorUsed {
                    estimate_id: e.id,
                    factor: e.factor,
                    sigma: e.sigma,
                    epoch: e.epoch,
                    age_s: at.seconds_since(&e.epoch),
                    estimated_factor: Some(e.factor),
                })
                .filter(|d| d.age_s.abs() <= DRAG_FACTOR_MAX_AGE_S && d.sigma <= DRAG_FACTOR_MAX_SIGMA)
        })
        .collect();
    let pooled = pooled_factors(
        &used
            .iter()
            .flatten()
            .map(|d| (d.factor, d.sigma))
            .collect::<Vec<_>>(),
    );
    for (d, f) in used.iter_mut().flatten().zip(pooled) {
        d.factor = f;
    }
    used
}

/// The mean a a satellite starts from when its latest drag estimate fitted its latest tracking
/// record: the fit's curve at that record's epoch, through the window's measurements (issue 15).
/// One record's mean a carries the tracking's whole noise (GPS fixes of 5 m and 5 mm/s put
/// about 10 m on it), which a weekly command plan would fly for a week; the fit's end point has
/// about 2/√N of it. Only an estimate whose last measurement was this very record and that a
/// plan would fly the factor of (σ_f within
/// [`DRAG_FACTOR_MAX_SIGMA`]: a fit whose model does not describe the tracking, an attitude on
/// board other than the service's, inflates σ_f past it); otherwise the record's own a.
fn fitted_start(latest: &[DragEstimateRecord], tracking: &TrackingRecord) -> Option<FittedA> {
    latest
        .iter()
        .find(|e| e.satellite_id == tracking.record.satellite_id)
        .filter(|e| e.fitted_record_id == Some(tracking.id) && e.sigma <= DRAG_FACTOR_MAX_SIGMA)
        .and_then(|e| match (e.fitted_a_m, e.fitted_a_sigma_m) {
            (Some(a), Some(s)) if a.is_finite() && s.is_finite() => Some(FittedA {
                estimate_id: e.id,
                tracked_a_m: tracking.record.mean.a_m,
                fitted_a_m: a,
                sigma_m: s,
                points_used: e.points_used,
            }),
            _ => None,
        })
}

/// Decay models computed, by the mean elements and epoch (bit for bit).
type DensityKey = ([u64; 6], Option<u64>, i64);

/// [`flight_dynamics::decay::effective_density_kg_m3`] in the service's atmosphere, remembered
/// ([`decay_model_memo`]).
fn effective_density_memo(
    mean: &MeanElements,
    atmosphere: &dyn Atmosphere,
    at: &Epoch,
) -> Result<f64, flight_dynamics::propagator::PropagationError> {
    decay_model_memo(mean, atmosphere, at).map(|d| d.effective_density_kg_m3)
}

/// [`decay_model`] in the service's atmosphere, remembered: a pure function of a satellite's
/// tracking record (four orbits of the J2..J6 propagator, milliseconds), which every read of the
/// formation's state, every drift check, every drag estimate and every plan until the next
/// tracking would otherwise compute again. At most [`DENSITY_MEMO_ENTRIES`] are kept.
fn decay_model_memo(
    mean: &MeanElements,
    atmosphere: &dyn Atmosphere,
    at: &Epoch,
) -> Result<DecayModel, flight_dynamics::propagator::PropagationError> {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock, PoisonError};
    static MEMO: OnceLock<Mutex<HashMap<DensityKey, DecayModel>>> = OnceLock::new();
    let key: DensityKey = (
        [
            mean.a_m,
            mean.e,
            mean.i_rad,
            mean.raan_rad,
            mean.theta_rad,
            at.mjd_tt(),
        ]
        .map(f64::to_bits),
        mean.argp_rad.map(f64::to_bits),
        at.unix_us(),
    );
    let memo = MEMO.get_or_init(Mutex::default);
    if let Some(model) = memo.lock().unwrap_or_else(PoisonError::into_inner).get(&key) {
        return Ok(*model);
    }
    let model = decay_model(mean, atmosphere, at)?;
    let mut m = memo.lock().unwrap_or_else(PoisonError::into_inner);
    if m.len() >= DENSITY_MEMO_ENTRIES {
        m.clear();
    }
    m.insert(key, model);
    Ok(model)
}

/// The attitude `history` as the decay of mean a feels it from `initial` to `end`: weighted by
/// where on the orbit each window was flown, with the profile the service's atmosphere gives
/// `initial` ([`DragWeighted`]). The command timeline sized the windows on the same profile, so
/// an estimate that counted their time would be tens of per cent off at e = 0.005 (the carry to a
/// plan's start still counts by time: see `snapshot_of_spec`).
pub(crate) fn flown_drag<'a>(
    satellite: &str,
    history: &'a AttitudeHistory,
    initial: &MeanState,
    decay: &Decay,
    end: &Epoch,
) -> Result<DragWeighted<'a>, OpsError> {
    let model = decay_model_memo(&initial.elements, atmosphere().as_ref(), &initial.epoch).map_err(|e| {
        OpsError::unprocessable("tracking", format!("satellite {satellite}'s decay profile: {e}"))
    })?;
    Ok(DragWeighted::new(history, initial, decay, &model.profile, end))
}

/// Decay models remembered at once (about 1 MB at most).
const DENSITY_MEMO_ENTRIES: usize = 4096;
