//! A formation's snapshot: every member's latest tracked mean state carried to one epoch (the
//! latest tracking epoch among them), its state relative to the chief, and the linear dynamics
//! about the chief's orbit there. Plans start from it; the formation's state and the drift watch
//! read it.

use flight_dynamics::constants::R_EARTH_M;
use flight_dynamics::mean_elements::MeanElements;
use flight_dynamics::mean_track::MeanState;
use flight_dynamics::relative::RelativeMeanState;
use flight_dynamics::{ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft};

use super::{Context, OpsError};
use crate::model::Epoch;
use crate::model::formation::{FormationSpec, MemberTarget};
use crate::model::satellite::Satellite;
use crate::model::tracking::TrackingRecord;

/// The linear dynamics (k1..k4, the decay) about a satellite's mean orbit, with the Vallado
/// atmosphere and the satellite's drag, for drag ratios in [u_min, u_max].
pub fn linearize(
    sat: &Satellite,
    mean: &MeanElements,
    u_min: f64,
    u_max: f64,
) -> Result<LinearCoefficients, OpsError> {
    let orbit = ReferenceOrbit::from_altitude(mean.a_m - R_EARTH_M, mean.i_rad)
        .map_err(|e| OpsError::unprocessable("chief_id", format!("the chief's orbit: {e}")))?;
    let sc = Spacecraft::new(
        sat.fields.mass_kg,
        sat.fields.drag_coefficient,
        sat.fields.area_high_m2,
        u_min,
        u_max,
    )
    .map_err(|e| OpsError::invalid("u_min", e.to_string()))?;
    LinearCoefficients::new(&orbit, &sc, &ExponentialAtmosphere::vallado())
        .map_err(|e| OpsError::unprocessable("chief_id", format!("the chief's orbit: {e}")))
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
}

/// A formation's members carried to one epoch, and the linearization about the chief there.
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
    /// The linear dynamics about it.
    pub coefficients: LinearCoefficients,
    /// The members, in order.
    pub members: Vec<MemberSnapshot>,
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

/// The formation's snapshot, when every satellite has tracking.
pub async fn snapshot_if_tracked(ctx: &Context, id: i64) -> Result<Snapshotted, OpsError> {
    let f = ctx.formation(id).await?;
    let spec = f.spec;
    let chief = ctx
        .store
        .get_satellite(spec.chief_id)
        .await?
        .ok_or_else(|| OpsError::Internal(format!("formation {id}: chief {} vanished", spec.chief_id)))?;
    let Some(chief_t) = ctx.store.latest_tracking(chief.id).await? else {
        return Ok(Snapshotted::Untracked(chief.id));
    };
    let mut member_t: Vec<(MemberTarget, TrackingRecord)> = Vec::with_capacity(spec.members.len());
    for m in &spec.members {
        match ctx.store.latest_tracking(m.satellite_id).await? {
            Some(t) => member_t.push((*m, t)),
            None => return Ok(Snapshotted::Untracked(m.satellite_id)),
        }
    }
    let epochs = member_t
        .iter()
        .map(|(_, t)| t.record.epoch)
        .chain([chief_t.record.epoch]);
    let epoch = epochs.clone().max().unwrap_or(chief_t.record.epoch);
    let oldest = epochs.min().unwrap_or(chief_t.record.epoch);
    let c = linearize(&chief, &chief_t.record.mean, spec.u_min, spec.u_max)?;
    // The attitude flown since each record is not known here: carry at the low-drag decay.
    let decay = c.k3_m_per_s.abs() * spec.u_min;
    let chief_now = chief_t.mean_state().carried(&epoch, decay);
    let members = member_t
        .into_iter()
        .map(|(target, t)| MemberSnapshot {
            target,
            tracking_id: t.id,
            tracking_epoch: t.record.epoch,
            relative: RelativeMeanState::between(
                &chief_now.elements,
                &t.mean_state().carried(&epoch, decay).elements,
                c.k4,
            ),
        })
        .collect();
    Ok(Snapshotted::Ready(Box::new(Snapshot {
        spec,
        chief_tracking_id: chief_t.id,
        epoch,
        oldest,
        chief: chief_now,
        coefficients: c,
        members,
    })))
}

/// The formation's snapshot; a satellite without tracking is `Unprocessable`.
pub async fn snapshot(ctx: &Context, id: i64) -> Result<Snapshot, OpsError> {
    match snapshot_if_tracked(ctx, id).await? {
        Snapshotted::Ready(s) => Ok(*s),
        Snapshotted::Untracked(sid) => Err(OpsError::unprocessable(
            "tracking",
            format!("satellite {sid} has no tracking yet; post tracking data first"),
        )),
    }
}
