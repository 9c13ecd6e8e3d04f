//! Formations: create and change them (validated against the store and the physics), read them
//! with their schedule and k4, and their measured relative state now.

use std::f64::consts::TAU;

use serde::Serialize;

use flight_dynamics::constants::R_EARTH_M;
use flight_dynamics::eclipse::eclipse_only_u_max;
use flight_dynamics::feasibility::{longest_horizon_above, lowest_end_altitude_m};
use flight_dynamics::{minimum_maneuver, nearest_l};

use super::plans::{check_caps, check_u_bounds};
use super::snapshot::{linearize, snapshot};
use super::{Context, OpsError};
use crate::model::Epoch;
use crate::model::actor::Actor;
use crate::model::drift::DriftFlag;
use crate::model::formation::{
    CheckedMember, Formation, FormationInput, FormationSpec, MemberTarget, PlacementMode, Revolutions,
};

/// A member as views show it: its target spelt out.
#[derive(Debug, Clone, Serialize)]
pub struct MemberView {
    /// The member satellite.
    pub satellite_id: i64,
    /// Δθ_f [deg].
    pub dtheta_f_deg: f64,
    /// ℓ.
    pub l: i64,
    /// Δθ* = Δθ_f + 360° ℓ [deg].
    pub target_dtheta_deg: f64,
    /// The fundamental limit k4 Δθ* [deg], when the chief has tracking (for k4).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target_draan_deg: Option<f64>,
}

/// When the scheduled jobs run next.
#[derive(Debug, Clone, Serialize)]
pub struct ScheduleView {
    /// The next re-plan.
    pub next_replan: Epoch,
    /// The next command plan.
    pub next_command_plan: Epoch,
}

/// A formation as shown.
#[derive(Debug, Clone, Serialize)]
pub struct FormationView {
    /// Id.
    pub id: i64,
    /// Its fields.
    #[serde(flatten)]
    pub spec: FormationSpec<MemberView>,
    /// The drift flag, when new tracking departed from the latest plan.
    pub drift: Option<DriftFlag>,
    /// The next scheduled runs.
    pub schedule: ScheduleView,
    /// k4 of the chief's latest mean orbit, when it has tracking.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k4: Option<f64>,
    /// Created.
    pub created_at: Epoch,
    /// Last changed.
    pub updated_at: Epoch,
}

/// Check a formation against the store (the satellites exist) and the physics of the chief's
/// latest orbit (ΔΩ targets on the fundamental limit, the horizon at least the analytic minimum
/// maneuver time, the end altitude above the floor), and resolve the members' ℓ.
pub(super) async fn validate(
    ctx: &Context,
    input: FormationInput,
) -> Result<FormationSpec<MemberTarget>, OpsError> {
    check_caps(input.members.len(), input.horizon_orbits)?;
    let members = input.check()?;
    let chief = ctx.store.get_satellite(input.chief_id).await?.ok_or_else(|| {
        OpsError::invalid("chief_id", format!("satellite {} does not exist", input.chief_id))
    })?;
    // The drag ratios the satellites can fly bound the planner's.
    check_u_bounds(input.u_min, input.u_max, std::iter::once(&chief))?;
    // The chief's latest mean orbit gives k4 and the decay, when it has tracking.
    let chief_mean = ctx.store.latest_tracking(chief.id).await?.map(|t| t.record.mean);
    let coeffs = chief_mean
        .as_ref()
        .map(|m| linearize(&chief, m, input.u_min, input.u_max))
        .transpose()?;
    let mut satellites = vec![chief.clone()];
    let mut targets = Vec::with_capacity(members.len());
    for (i, m) in members.iter().enumerate() {
        let at = |f: &str| format!("members[{i}].{f}");
        let Some(sat) = ctx.store.get_satellite(m.satellite_id).await? else {
            return Err(OpsError::invalid(
                at("satellite_id"),
                format!("satellite {} does not exist", m.satellite_id),
            ));
        };
        satellites.push(sat);
        let CheckedMember {
            satellite_id,
            dtheta_f_deg,
            revolutions,
        } = *m;
        let l = match revolutions {
            Revolutions::Given(l) => l,
            Revolutions::FromRaan(draan) => {
                let c = coeffs.ok_or_else(|| {
                    OpsError::unprocessable(
                        at("draan_f_deg"),
                        "a ΔΩ target needs the chief's tracking (for k4); post tracking first or give l",
                    )
                })?;
                let l = nearest_l(c.k4, dtheta_f_deg.to_radians(), draan.to_radians()).ok_or_else(|| {
                    OpsError::unprocessable(
                        at("draan_f_deg"),
                        "k4 = 0 at this inclination: no cross-track control",
                    )
                })?;
                let reach = (c.k4 * (dtheta_f_deg.to_radians() + TAU * l as f64)).to_degrees();
                // The fundamental limit ΔΩ_f = k4 (Δθ_f + 2πℓ): accept within 0.01°.
                if (reach - draan).abs() > 0.01 {
                    return Err(OpsError::unprocessable(
                        at("draan_f_deg"),
                        format!(
                            "ΔΩ_f = {draan}° is not reachable with Δθ_f = {dtheta_f_deg}°: the fundamental limit gives ΔΩ_f = k4 (Δθ_f + 2πℓ); the nearest feasible target is ΔΩ_f = {reach:.4}° with l = {l} (or change dtheta_f_deg to {:.4}°)",
                            (draan.to_radians() / c.k4 - TAU * l as f64).to_degrees()
                        ),
                    ));
                }
                l
            }
        };
        targets.push(MemberTarget {
            satellite_id,
            dtheta_f_deg,
            l,
        });
    }
    check_u_bounds(input.u_min, input.u_max, &satellites)?;
    if let (Some(c), Some(mean)) = (coeffs, chief_mean) {
        // Horizon against the analytic minimum, and the altitude the formation ends at. In
        // eclipse only, the highest drag an orbit can fly is bounded by its eclipse.
        let u_hi = if input.placement == PlacementMode::EclipseOnly {
            eclipse_only_u_max(
                mean.a_m,
                mean.e,
                mean.i_rad,
                c.period_s,
                (input.eclipse_margin_s, input.min_dwell_s),
                (input.u_min, input.u_max),
            )
            .ok_or_else(|| {
                OpsError::unprocessable(
                    "placement",
                    "the eclipse is never long enough for a HIGH_DRAG window with these margins and dwell",
                )
            })?
        } else {
            input.u_max
        };
        let worst = targets
            .iter()
            .map(|m| {
                minimum_maneuver(
                    &c,
                    input.u_min,
                    u_hi,
                    input.da_min_km * 1e3,
                    input.da_max_km * 1e3,
                    m.target_dtheta_deg().to_radians(),
                )
                .orbits
            })
            .fold(0.0, f64::max);
        let need = worst.ceil() as i64 + 1;
        if input.horizon_orbits < need {
            return Err(OpsError::unprocessable(
                "horizon_orbits",
                format!(
                    "{} orbits is shorter than the minimum maneuver time ({worst:.1} orbits); the nearest feasible horizon is {need} orbits",
                    input.horizon_orbits
                ),
            ));
        }
        let start_m = mean.a_m - R_EARTH_M;
        // What no plan can avoid: decay at u_min for the whole horizon (the plans hold every
        // satellite above the floor exactly; a member ends at Δa = 0, level with the chief).
        let floor_m = input.altitude_floor_km * 1e3;
        let end_m = lowest_end_altitude_m(&c, start_m, input.u_min, input.horizon_orbits as f64, 0.0);
        if end_m < floor_m {
            let max_horizon = longest_horizon_above(&c, start_m, input.u_min, 0.0, floor_m);
            return Err(OpsError::unprocessable(
                "horizon_orbits",
                format!(
                    "even holding u_min the formation would end as low as {:.1} km, below altitude_floor_km = {} km; the nearest feasible horizon is {max_horizon:.0} orbits",
                    end_m / 1e3,
                    input.altitude_floor_km
                ),
            ));
        }
    }
    Ok(input.with_members(targets))
}

/// The view of a stored formation: its schedule from now, and k4 from the chief's latest orbit.
pub async fn view(ctx: &Context, f: Formation) -> Result<FormationView, OpsError> {
    let now = ctx.now();
    let spec = f.spec;
    let k4 = match (
        ctx.store.get_satellite(spec.chief_id).await?,
        ctx.store.latest_tracking(spec.chief_id).await?,
    ) {
        (Some(s), Some(t)) => linearize(&s, &t.record.mean, spec.u_min, spec.u_max)
            .ok()
            .map(|c| c.k4),
        _ => None,
    };
    let schedule = ScheduleView {
        next_replan: spec.replan_cadence().next(&now),
        next_command_plan: spec.command_cadence().next(&now),
    };
    Ok(FormationView {
        id: f.id,
        spec: spec.map_members(|m| MemberView {
            satellite_id: m.satellite_id,
            dtheta_f_deg: m.dtheta_f_deg,
            l: m.l,
            target_dtheta_deg: m.target_dtheta_deg(),
            target_draan_deg: k4.map(|k| k * m.target_dtheta_deg()),
        }),
        drift: f.drift,
        schedule,
        k4,
        created_at: f.created_at,
        updated_at: f.updated_at,
    })
}

/// Create a formation, as `actor`.
pub async fn create(ctx: &Context, input: FormationInput, actor: &Actor) -> Result<FormationView, OpsError> {
    let spec = validate(ctx, input).await?;
    let f = ctx
        .store
        .create_formation(&spec, ctx.now(), actor.as_str())
        .await?;
    view(ctx, f).await
}

/// Replace a formation's fields, as `actor`. Command plans made before are outdated from then on
/// (a draft or approved one can no longer be approved or exported).
pub async fn update(
    ctx: &Context,
    id: i64,
    input: FormationInput,
    actor: &Actor,
) -> Result<FormationView, OpsError> {
    ctx.formation(id).await?;
    let spec = validate(ctx, input).await?;
    let f = ctx
        .store
        .update_formation(id, &spec, ctx.now(), actor.as_str())
        .await?;
    view(ctx, f).await
}

/// What a plan of the formation as `input` has it would do now (an edit of formation
/// `formation_id`, or a formation not created yet), checked as a save would check it; nothing is
/// stored.
pub async fn preview(
    ctx: &Context,
    formation_id: Option<i64>,
    input: FormationInput,
    deadline: Option<std::time::Instant>,
) -> Result<super::plans::PlanPreview, OpsError> {
    if let Some(id) = formation_id {
        ctx.formation(id).await?;
    }
    let spec = validate(ctx, input).await?;
    super::plans::preview(ctx, formation_id, spec, deadline).await
}

/// Which member of `input` takes which of its targets so the maneuver ends soonest (an edit of
/// formation `formation_id`, or a formation not created yet), checked as a save would check it;
/// nothing is stored.
pub async fn slot_allocation(
    ctx: &Context,
    formation_id: Option<i64>,
    input: FormationInput,
    deadline: Option<std::time::Instant>,
) -> Result<super::plans::SlotAllocationView, OpsError> {
    if let Some(id) = formation_id {
        ctx.formation(id).await?;
    }
    let spec = validate(ctx, input).await?;
    super::plans::slot_allocation(ctx, formation_id, spec, deadline).await
}

/// One formation.
pub async fn get(ctx: &Context, id: i64) -> Result<FormationView, OpsError> {
    let f = ctx.formation(id).await?;
    view(ctx, f).await
}

/// Every formation, by id.
pub async fn list(ctx: &Context) -> Result<Vec<FormationView>, OpsError> {
    let mut out = Vec::new();
    for f in ctx.store.list_formations().await? {
        out.push(view(ctx, f).await?);
    }
    Ok(out)
}

/// A member's measured state relative to the chief.
#[derive(Debug, Clone, Serialize)]
pub struct MemberState {
    /// The member satellite.
    pub satellite_id: i64,
    /// Its tracking epoch.
    pub tracking_epoch: Epoch,
    /// Δθ unwrapped [deg].
    pub dtheta_deg: f64,
    /// Δθ wrapped [deg].
    pub dtheta_wrapped_deg: f64,
    /// ΔΩ [deg].
    pub draan_deg: f64,
    /// Δa [m].
    pub da_m: f64,
    /// Spherical distance [km].
    pub spherical_distance_km: f64,
    /// Δθ* [deg].
    pub target_dtheta_deg: f64,
}

/// A formation's measured state now.
#[derive(Debug, Clone, Serialize)]
pub struct FormationState {
    /// Formation.
    pub formation_id: i64,
    /// The epoch every member was carried to (the latest tracking epoch among them).
    pub epoch: Epoch,
    /// Age of the oldest tracking used, on the service clock [s].
    pub oldest_tracking_age_s: f64,
    /// The chief's mean altitude [km].
    pub chief_altitude_km: f64,
    /// Each member.
    pub members: Vec<MemberState>,
}

/// The formation's relative state from each member's latest tracking.
pub async fn state(ctx: &Context, id: i64) -> Result<FormationState, OpsError> {
    let snap = snapshot(ctx, id, None).await?;
    Ok(FormationState {
        formation_id: id,
        epoch: snap.epoch,
        oldest_tracking_age_s: ctx.now().seconds_since(&snap.oldest),
        chief_altitude_km: (snap.chief.elements.a_m - R_EARTH_M) / 1e3,
        members: snap
            .members
            .iter()
            .map(|m| MemberState {
                satellite_id: m.target.satellite_id,
                tracking_epoch: m.tracking_epoch,
                dtheta_deg: m.relative.dtheta_rad.to_degrees(),
                dtheta_wrapped_deg: m.relative.dtheta_wrapped_rad.to_degrees(),
                draan_deg: m.relative.draan_rad.to_degrees(),
                da_m: m.relative.da_m,
                spherical_distance_km: m.relative.distance_m / 1e3,
                target_dtheta_deg: m.target.target_dtheta_deg(),
            })
            .collect(),
    })
}
