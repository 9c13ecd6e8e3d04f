//! `/api/v1/formations`: create, list, get, update, and the relative state now.

use std::f64::consts::{PI, TAU};

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use serde::{Deserialize, Serialize};

use flight_dynamics::commands::eclipse_duty_cap;
use flight_dynamics::constants::R_EARTH_M;
use flight_dynamics::mean_dynamics::j2_secular_rates;
use flight_dynamics::planner::central_angle_rad;
use flight_dynamics::{
    ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft, minimum_maneuver, nearest_l,
};

use super::{ApiError, AppState, JsonBody, parse_id};
use crate::schedule::{Cadence, hhmm_minutes, weekday_index};
use crate::storage::{Formation, Satellite, StoredMeanElements};
use crate::time::{iso, now_us};

/// A member's target.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MemberInput {
    satellite_id: i64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    dtheta_f_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    dtheta_f_rev: Option<f64>,
    /// Whole relative revolutions ℓ; or give `draan_f_deg` and ℓ is chosen.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    l: Option<f64>,
    /// Wanted ΔΩ_f [deg]: must lie on the fundamental limit for some ℓ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    draan_f_deg: Option<f64>,
}

/// A formation as clients write it.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FormationInput {
    name: String,
    chief_id: i64,
    members: Vec<MemberInput>,
    da_min_km: f64,
    da_max_km: f64,
    #[serde(default = "u_min_default")]
    u_min: f64,
    #[serde(default = "u_max_default")]
    u_max: f64,
    horizon_orbits: i64,
    #[serde(default = "one")]
    w_theta: f64,
    /// Re-plan cadence [hours] (nightly: 24).
    #[serde(default = "day")]
    replan_every_hours: f64,
    /// Time of day of the re-plan, HH:MM UTC.
    #[serde(default = "two_am")]
    replan_at_utc: String,
    /// Lowest mean altitude the formation may end at [km].
    #[serde(default = "floor")]
    altitude_floor_km: f64,
    /// Where HIGH_DRAG windows go: `eclipse_only` or `argument_of_latitude`.
    #[serde(default = "placement_default")]
    placement: String,
    /// Centre of the windows for `argument_of_latitude` [deg] (180: the descending node).
    #[serde(default = "descending_node")]
    placement_center_deg: f64,
    /// Shortest time between attitude switches [s].
    #[serde(default = "dwell_default")]
    min_dwell_s: f64,
    /// Kept clear of each eclipse edge [s].
    #[serde(default = "margin_default")]
    eclipse_margin_s: f64,
    /// Weekday of the command plan (English name, UTC).
    #[serde(default = "monday")]
    command_plan_weekday: String,
    /// Time of day of the command plan, HH:MM UTC.
    #[serde(default = "midnight")]
    command_plan_at_utc: String,
    /// Days a command plan covers.
    #[serde(default = "week")]
    command_plan_days: i64,
    /// Departure of measured Δθ from the plan's prediction that flags drift [deg].
    #[serde(default = "drift_theta_default")]
    drift_dtheta_deg: f64,
    /// Departure of measured Δa from the plan's prediction that flags drift [m].
    #[serde(default = "drift_a_default")]
    drift_da_m: f64,
}

fn u_min_default() -> f64 {
    0.2
}
fn u_max_default() -> f64 {
    1.0
}
fn one() -> f64 {
    1.0
}
fn day() -> f64 {
    24.0
}
fn two_am() -> String {
    "02:00".into()
}
fn floor() -> f64 {
    250.0
}
fn placement_default() -> String {
    "argument_of_latitude".into()
}
fn descending_node() -> f64 {
    180.0
}
fn dwell_default() -> f64 {
    120.0
}
fn margin_default() -> f64 {
    30.0
}
fn monday() -> String {
    "monday".into()
}
fn midnight() -> String {
    "00:00".into()
}
fn week() -> i64 {
    7
}
fn drift_theta_default() -> f64 {
    0.5
}
fn drift_a_default() -> f64 {
    200.0
}

/// A stored member with its resolved target.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct MemberSpec {
    satellite_id: i64,
    dtheta_f_deg: f64,
    l: i64,
}

/// The validated, stored specification.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FormationSpec {
    members: Vec<MemberSpec>,
    da_min_km: f64,
    da_max_km: f64,
    u_min: f64,
    u_max: f64,
    horizon_orbits: i64,
    w_theta: f64,
    replan_every_hours: f64,
    replan_at_utc: String,
    altitude_floor_km: f64,
    #[serde(default = "placement_default")]
    pub(crate) placement: String,
    #[serde(default = "descending_node")]
    pub(crate) placement_center_deg: f64,
    #[serde(default = "dwell_default")]
    pub(crate) min_dwell_s: f64,
    #[serde(default = "margin_default")]
    pub(crate) eclipse_margin_s: f64,
    #[serde(default = "monday")]
    pub(crate) command_plan_weekday: String,
    #[serde(default = "midnight")]
    pub(crate) command_plan_at_utc: String,
    #[serde(default = "week")]
    pub(crate) command_plan_days: i64,
    #[serde(default = "drift_theta_default")]
    pub(crate) drift_dtheta_deg: f64,
    #[serde(default = "drift_a_default")]
    pub(crate) drift_da_m: f64,
}

/// When the scheduled jobs run next.
#[derive(Debug, Serialize)]
pub struct ScheduleView {
    next_replan: String,
    next_command_plan: String,
}

#[derive(Debug, Serialize)]
pub struct MemberView {
    satellite_id: i64,
    dtheta_f_deg: f64,
    l: i64,
    target_dtheta_deg: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    target_draan_deg: Option<f64>,
}

#[derive(Debug, Serialize)]
pub struct FormationView {
    id: i64,
    name: String,
    chief_id: i64,
    members: Vec<MemberView>,
    da_min_km: f64,
    da_max_km: f64,
    u_min: f64,
    u_max: f64,
    horizon_orbits: i64,
    w_theta: f64,
    replan_every_hours: f64,
    replan_at_utc: String,
    altitude_floor_km: f64,
    placement: String,
    placement_center_deg: f64,
    min_dwell_s: f64,
    eclipse_margin_s: f64,
    command_plan_weekday: String,
    command_plan_at_utc: String,
    command_plan_days: i64,
    drift_dtheta_deg: f64,
    drift_da_m: f64,
    /// The drift flag, when new tracking departed from the latest plan.
    drift: Option<serde_json::Value>,
    schedule: ScheduleView,
    /// k4 of the chief's latest mean orbit, when it has tracking.
    #[serde(skip_serializing_if = "Option::is_none")]
    k4: Option<f64>,
    created_at: String,
    updated_at: String,
}

/// Linear coefficients about a satellite's mean orbit.
pub(crate) fn coefficients(
    sat: &Satellite,
    mean: &StoredMeanElements,
    u_min: f64,
    u_max: f64,
) -> Result<LinearCoefficients, ApiError> {
    let orbit = ReferenceOrbit::from_altitude(mean.a_m - R_EARTH_M, mean.i_rad).map_err(|e| {
        ApiError::Unprocessable {
            field: "chief_id".into(),
            detail: format!("the chief's orbit: {e}"),
        }
    })?;
    let sc = Spacecraft::new(
        sat.fields.mass_kg,
        sat.fields.drag_coefficient,
        sat.fields.area_high_m2,
        u_min,
        u_max,
    )
    .map_err(|e| ApiError::field("u_min", e.to_string()))?;
    LinearCoefficients::new(&orbit, &sc, &ExponentialAtmosphere::vallado()).map_err(|e| {
        ApiError::Unprocessable {
            field: "chief_id".into(),
            detail: format!("the chief's orbit: {e}"),
        }
    })
}

async fn validate(state: &AppState, input: FormationInput) -> Result<(String, i64, FormationSpec), ApiError> {
    let name = input.name.trim().to_owned();
    if name.is_empty() || name.chars().count() > 64 {
        return Err(ApiError::field("name", "must be 1 to 64 characters"));
    }
    let chief =
        state.store.get_satellite(input.chief_id).await?.ok_or_else(|| {
            ApiError::field("chief_id", format!("satellite {} does not exist", input.chief_id))
        })?;
    if input.members.is_empty() {
        return Err(ApiError::field(
            "members",
            "a formation needs at least one member besides the chief",
        ));
    }
    if !(input.u_min.is_finite() && input.u_max.is_finite() && input.u_min > 0.0 && input.u_min < input.u_max)
    {
        return Err(ApiError::field("u_min", "must satisfy 0 < u_min < u_max"));
    }
    if !(input.da_min_km.is_finite()
        && input.da_max_km.is_finite()
        && input.da_min_km <= 0.0
        && input.da_max_km >= 0.0
        && input.da_min_km < input.da_max_km)
    {
        return Err(ApiError::field(
            "da_min_km",
            "must satisfy da_min_km ≤ 0 ≤ da_max_km and da_min_km < da_max_km",
        ));
    }
    if input.horizon_orbits < 2 || input.horizon_orbits > 100_000 {
        return Err(ApiError::field(
            "horizon_orbits",
            "must be an integer in 2..100000",
        ));
    }
    if !(input.w_theta.is_finite() && input.w_theta > 0.0) {
        return Err(ApiError::field("w_theta", "must be a positive number"));
    }
    if !(input.replan_every_hours.is_finite()
        && input.replan_every_hours >= 1.0
        && input.replan_every_hours <= 24.0 * 14.0)
    {
        return Err(ApiError::field(
            "replan_every_hours",
            "must be between 1 and 336 hours",
        ));
    }
    if hhmm_minutes(&input.replan_at_utc).is_none() {
        return Err(ApiError::field("replan_at_utc", "must be HH:MM (UTC)"));
    }
    if !matches!(input.placement.as_str(), "eclipse_only" | "argument_of_latitude") {
        return Err(ApiError::field(
            "placement",
            "must be eclipse_only or argument_of_latitude",
        ));
    }
    if !(input.placement_center_deg.is_finite() && (0.0..360.0).contains(&input.placement_center_deg)) {
        return Err(ApiError::field(
            "placement_center_deg",
            "must be in [0, 360) degrees",
        ));
    }
    if !(input.min_dwell_s.is_finite() && (0.0..=3600.0).contains(&input.min_dwell_s)) {
        return Err(ApiError::field("min_dwell_s", "must be between 0 and 3600 s"));
    }
    if !(input.eclipse_margin_s.is_finite() && (0.0..=600.0).contains(&input.eclipse_margin_s)) {
        return Err(ApiError::field("eclipse_margin_s", "must be between 0 and 600 s"));
    }
    if weekday_index(&input.command_plan_weekday).is_none() {
        return Err(ApiError::field(
            "command_plan_weekday",
            "must be an English weekday name (monday … sunday)",
        ));
    }
    if hhmm_minutes(&input.command_plan_at_utc).is_none() {
        return Err(ApiError::field("command_plan_at_utc", "must be HH:MM (UTC)"));
    }
    if !(1..=14).contains(&input.command_plan_days) {
        return Err(ApiError::field(
            "command_plan_days",
            "must be an integer in 1..14",
        ));
    }
    if !(input.drift_dtheta_deg.is_finite() && input.drift_dtheta_deg > 0.0) {
        return Err(ApiError::field(
            "drift_dtheta_deg",
            "must be a positive number of degrees",
        ));
    }
    if !(input.drift_da_m.is_finite() && input.drift_da_m > 0.0) {
        return Err(ApiError::field(
            "drift_da_m",
            "must be a positive number of metres",
        ));
    }
    if !(input.altitude_floor_km.is_finite() && input.altitude_floor_km >= 0.0) {
        return Err(ApiError::field(
            "altitude_floor_km",
            "must be a non-negative number",
        ));
    }
    // The chief's latest mean orbit gives k4 and the decay, when it has tracking.
    let chief_mean = state
        .store
        .latest_tracking(chief.id)
        .await?
        .map(|t| t.record.mean);
    let coeffs = chief_mean
        .as_ref()
        .map(|m| coefficients(&chief, m, input.u_min, input.u_max))
        .transpose()?;
    let mut members = Vec::with_capacity(input.members.len());
    let mut seen = vec![chief.id];
    for (i, m) in input.members.iter().enumerate() {
        let at = |f: &str| format!("members[{i}].{f}");
        if seen.contains(&m.satellite_id) {
            return Err(ApiError::field(
                at("satellite_id"),
                "each satellite appears once (the chief is not a member)",
            ));
        }
        seen.push(m.satellite_id);
        if state.store.get_satellite(m.satellite_id).await?.is_none() {
            return Err(ApiError::field(
                at("satellite_id"),
                format!("satellite {} does not exist", m.satellite_id),
            ));
        }
        let dtheta_f_deg = match (m.dtheta_f_deg, m.dtheta_f_rev) {
            (Some(_), Some(_)) => {
                return Err(ApiError::field(
                    at("dtheta_f_deg"),
                    "give dtheta_f_deg or dtheta_f_rev, not both",
                ));
            }
            (Some(d), None) => d,
            (None, Some(r)) => r * 360.0,
            (None, None) => 0.0,
        };
        if !dtheta_f_deg.is_finite() {
            return Err(ApiError::field(at("dtheta_f_deg"), "must be a finite number"));
        }
        let l = match (m.l, m.draan_f_deg) {
            (Some(_), Some(_)) => return Err(ApiError::field(at("l"), "give l or draan_f_deg, not both")),
            (Some(l), None) => {
                if !(l.is_finite() && l.fract() == 0.0 && l.abs() <= 1000.0) {
                    return Err(ApiError::field(at("l"), format!("must be an integer, got {l}")));
                }
                l as i64
            }
            (None, Some(draan)) => {
                let c = coeffs.ok_or_else(|| ApiError::Unprocessable {
                    field: at("draan_f_deg"),
                    detail: "a ΔΩ target needs the chief's tracking (for k4); post tracking first or give l"
                        .into(),
                })?;
                let l = nearest_l(c.k4, dtheta_f_deg.to_radians(), draan.to_radians()).ok_or_else(|| {
                    ApiError::Unprocessable {
                        field: at("draan_f_deg"),
                        detail: "k4 = 0 at this inclination: no cross-track control".into(),
                    }
                })?;
                let reach = (c.k4 * (dtheta_f_deg.to_radians() + TAU * l as f64)).to_degrees();
                // The fundamental limit ΔΩ_f = k4 (Δθ_f + 2πℓ): accept within 0.01°.
                if (reach - draan).abs() > 0.01 {
                    return Err(ApiError::Unprocessable {
                        field: at("draan_f_deg"),
                        detail: format!(
                            "ΔΩ_f = {draan}° is not reachable with Δθ_f = {dtheta_f_deg}°: the fundamental limit gives ΔΩ_f = k4 (Δθ_f + 2πℓ); the nearest feasible target is ΔΩ_f = {reach:.4}° with l = {l} (or change dtheta_f_deg to {:.4}°)",
                            (draan.to_radians() / c.k4 - TAU * l as f64).to_degrees()
                        ),
                    });
                }
                l
            }
            (None, None) => 0,
        };
        members.push(MemberSpec {
            satellite_id: m.satellite_id,
            dtheta_f_deg,
            l,
        });
    }
    if let (Some(c), Some(mean)) = (coeffs, chief_mean) {
        // Horizon against the analytic minimum, and the altitude the formation ends at.
        // In eclipse only, the highest drag an orbit can fly is bounded by its eclipse: at best
        // (β = 0) the full shadow less the margins.
        let u_hi = if input.placement == "eclipse_only" {
            let (_, theta_dot) = j2_secular_rates(mean.a_m, mean.e, mean.i_rad);
            let duty = eclipse_duty_cap(
                mean.a_m,
                0.0,
                theta_dot,
                c.period_s,
                input.eclipse_margin_s,
                input.min_dwell_s,
            );
            if duty <= 0.0 {
                return Err(ApiError::Unprocessable {
                    field: "placement".into(),
                    detail:
                        "the eclipse is never long enough for a HIGH_DRAG window with these margins and dwell"
                            .into(),
                });
            }
            input.u_min + (input.u_max - input.u_min) * duty
        } else {
            input.u_max
        };
        let mut worst: f64 = 0.0;
        for m in &members {
            let target = (m.dtheta_f_deg.to_radians()) + TAU * m.l as f64;
            let mm = minimum_maneuver(
                &c,
                input.u_min,
                u_hi,
                input.da_min_km * 1e3,
                input.da_max_km * 1e3,
                target,
            );
            worst = worst.max(mm.orbits);
        }
        let need = worst.ceil() as i64 + 1;
        if input.horizon_orbits < need {
            return Err(ApiError::Unprocessable {
                field: "horizon_orbits".into(),
                detail: format!(
                    "{} orbits is shorter than the minimum maneuver time ({worst:.1} orbits); the nearest feasible horizon is {need} orbits",
                    input.horizon_orbits
                ),
            });
        }
        let decay_km = (c.k3_m_per_s * c.period_s).abs() * input.u_min * input.horizon_orbits as f64 / 1e3;
        let end_km = (mean.a_m - R_EARTH_M) / 1e3 - decay_km - input.da_min_km.abs();
        if end_km < input.altitude_floor_km {
            let max_horizon =
                (((mean.a_m - R_EARTH_M) / 1e3 - input.da_min_km.abs() - input.altitude_floor_km) * 1e3
                    / ((c.k3_m_per_s * c.period_s).abs() * input.u_min))
                    .floor();
            return Err(ApiError::Unprocessable {
                field: "horizon_orbits".into(),
                detail: format!(
                    "the formation could end as low as {end_km:.1} km, below altitude_floor_km = {} km; the nearest feasible horizon is {max_horizon:.0} orbits (or a smaller |da_min_km|)",
                    input.altitude_floor_km
                ),
            });
        }
    }
    let spec = FormationSpec {
        members,
        da_min_km: input.da_min_km,
        da_max_km: input.da_max_km,
        u_min: input.u_min,
        u_max: input.u_max,
        horizon_orbits: input.horizon_orbits,
        w_theta: input.w_theta,
        replan_every_hours: input.replan_every_hours,
        replan_at_utc: input.replan_at_utc,
        altitude_floor_km: input.altitude_floor_km,
        placement: input.placement,
        placement_center_deg: input.placement_center_deg,
        min_dwell_s: input.min_dwell_s,
        eclipse_margin_s: input.eclipse_margin_s,
        command_plan_weekday: input.command_plan_weekday.to_ascii_lowercase(),
        command_plan_at_utc: input.command_plan_at_utc,
        command_plan_days: input.command_plan_days,
        drift_dtheta_deg: input.drift_dtheta_deg,
        drift_da_m: input.drift_da_m,
    };
    Ok((name, chief.id, spec))
}

async fn view(state: &AppState, f: Formation) -> Result<FormationView, ApiError> {
    let spec = parse_spec(&f)?;
    let now = state.clock.now_us();
    let k4 = match (
        state.store.get_satellite(f.chief_id).await?,
        state.store.latest_tracking(f.chief_id).await?,
    ) {
        (Some(s), Some(t)) => coefficients(&s, &t.record.mean, spec.u_min, spec.u_max)
            .ok()
            .map(|c| c.k4),
        _ => None,
    };
    Ok(FormationView {
        id: f.id,
        name: f.name,
        chief_id: f.chief_id,
        members: spec
            .members
            .iter()
            .map(|m| {
                let target = m.dtheta_f_deg + 360.0 * m.l as f64;
                MemberView {
                    satellite_id: m.satellite_id,
                    dtheta_f_deg: m.dtheta_f_deg,
                    l: m.l,
                    target_dtheta_deg: target,
                    target_draan_deg: k4.map(|k| k * target),
                }
            })
            .collect(),
        da_min_km: spec.da_min_km,
        da_max_km: spec.da_max_km,
        u_min: spec.u_min,
        u_max: spec.u_max,
        horizon_orbits: spec.horizon_orbits,
        w_theta: spec.w_theta,
        replan_every_hours: spec.replan_every_hours,
        replan_at_utc: spec.replan_at_utc.clone(),
        altitude_floor_km: spec.altitude_floor_km,
        placement: spec.placement.clone(),
        placement_center_deg: spec.placement_center_deg,
        min_dwell_s: spec.min_dwell_s,
        eclipse_margin_s: spec.eclipse_margin_s,
        command_plan_weekday: spec.command_plan_weekday.clone(),
        command_plan_at_utc: spec.command_plan_at_utc.clone(),
        command_plan_days: spec.command_plan_days,
        drift_dtheta_deg: spec.drift_dtheta_deg,
        drift_da_m: spec.drift_da_m,
        drift: f.drift.as_deref().and_then(|d| serde_json::from_str(d).ok()),
        schedule: ScheduleView {
            next_replan: iso(spec.replan_cadence().next(now)),
            next_command_plan: iso(spec.command_cadence().next(now)),
        },
        k4,
        created_at: iso(f.created_at_us),
        updated_at: iso(f.updated_at_us),
    })
}

fn spec_json(spec: &FormationSpec) -> Result<String, ApiError> {
    serde_json::to_string(spec).map_err(|e| ApiError::Internal(e.to_string()))
}

pub async fn create(
    State(state): State<AppState>,
    JsonBody(input): JsonBody<FormationInput>,
) -> Result<(StatusCode, Json<FormationView>), ApiError> {
    let (name, chief, spec) = validate(&state, input).await?;
    let f = state
        .store
        .create_formation(&name, chief, &spec_json(&spec)?, now_us())
        .await?;
    Ok((StatusCode::CREATED, Json(view(&state, f).await?)))
}

pub async fn list(State(state): State<AppState>) -> Result<Json<Vec<FormationView>>, ApiError> {
    let mut out = Vec::new();
    for f in state.store.list_formations().await? {
        out.push(view(&state, f).await?);
    }
    Ok(Json(out))
}

pub async fn get_one(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<FormationView>, ApiError> {
    let id = parse_id(&id, "formation")?;
    let f = formation_or_404(&state, id).await?;
    Ok(Json(view(&state, f).await?))
}

pub async fn update(
    State(state): State<AppState>,
    Path(id): Path<String>,
    JsonBody(input): JsonBody<FormationInput>,
) -> Result<Json<FormationView>, ApiError> {
    let id = parse_id(&id, "formation")?;
    formation_or_404(&state, id).await?;
    let (name, chief, spec) = validate(&state, input).await?;
    let f = state
        .store
        .update_formation(id, &name, chief, &spec_json(&spec)?, now_us())
        .await?;
    Ok(Json(view(&state, f).await?))
}

/// Mean elements carried from their epoch by `dt_s`: J2 secular rates of Ω, ω + M, and a decay of
/// a at the low-drag rate (the attitude flown is not known here).
pub(crate) fn carry(m: &StoredMeanElements, dt_s: f64, decay_m_s: f64) -> StoredMeanElements {
    let (raan_dot, theta_dot) = j2_secular_rates(m.a_m, m.e, m.i_rad);
    StoredMeanElements {
        a_m: m.a_m - decay_m_s * dt_s,
        e: m.e,
        i_rad: m.i_rad,
        raan_rad: (m.raan_rad + raan_dot * dt_s).rem_euclid(TAU),
        theta_rad: (m.theta_rad + theta_dot * dt_s).rem_euclid(TAU),
    }
}

#[derive(Debug, Serialize)]
pub struct MemberState {
    satellite_id: i64,
    tracking_epoch: String,
    dtheta_deg: f64,
    dtheta_wrapped_deg: f64,
    draan_deg: f64,
    da_m: f64,
    spherical_distance_km: f64,
    target_dtheta_deg: f64,
}

#[derive(Debug, Serialize)]
pub struct FormationState {
    formation_id: i64,
    epoch: String,
    oldest_tracking_age_s: f64,
    chief_altitude_km: f64,
    members: Vec<MemberState>,
}

fn wrap(x: f64) -> f64 {
    let y = x.rem_euclid(TAU);
    if y > PI { y - TAU } else { y }
}

/// A member's mean state relative to the chief's at the same epoch.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Relative {
    /// Unwrapped Δθ [rad].
    pub dtheta_rad: f64,
    pub dtheta_wrapped_rad: f64,
    pub draan_rad: f64,
    pub da_m: f64,
    /// Spherical distance [m].
    pub distance_m: f64,
}

impl Relative {
    /// Member `mm` against chief `cm` (both at one epoch), k4 of the chief's orbit.
    pub(crate) fn between(cm: &StoredMeanElements, mm: &StoredMeanElements, k4: f64) -> Self {
        let draan = wrap(mm.raan_rad - cm.raan_rad);
        let wrapped = wrap(mm.theta_rad - cm.theta_rad);
        // Δθ unwrapped: since deployment ΔΩ = k4 Δθ, so the revolution count is the one that
        // puts Δθ nearest ΔΩ / k4 (needs |ΔΩ| known to better than k4·π).
        let dtheta = if k4.abs() > 1e-9 {
            wrapped + TAU * ((draan / k4 - wrapped) / TAU).round()
        } else {
            wrapped
        };
        Self {
            dtheta_rad: dtheta,
            dtheta_wrapped_rad: wrapped,
            draan_rad: draan,
            da_m: mm.a_m - cm.a_m,
            distance_m: central_angle_rad(draan, wrapped, cm.i_rad) * cm.a_m,
        }
    }
}

/// A member's relative state at the snapshot epoch.
#[derive(Debug, Clone)]
pub(crate) struct MemberSnapshot {
    pub spec: MemberSpec,
    pub tracking_id: i64,
    pub tracking_epoch_us: i64,
    /// Unwrapped Δθ [rad].
    pub dtheta_rad: f64,
    pub dtheta_wrapped_rad: f64,
    pub draan_rad: f64,
    pub da_m: f64,
    pub distance_m: f64,
}

/// A formation's members carried to one epoch, and the linearization about the chief there.
#[derive(Debug, Clone)]
pub(crate) struct Snapshot {
    pub chief_id: i64,
    pub spec: FormationSpec,
    pub chief_tracking_id: i64,
    pub epoch_us: i64,
    pub oldest_us: i64,
    pub chief_mean: StoredMeanElements,
    pub coefficients: LinearCoefficients,
    pub members: Vec<MemberSnapshot>,
}

impl MemberSpec {
    /// Satellite id.
    pub(crate) fn satellite_id(&self) -> i64 {
        self.satellite_id
    }
    /// Δθ_f [deg] and ℓ.
    pub(crate) fn target(&self) -> (f64, i64) {
        (self.dtheta_f_deg, self.l)
    }
}

impl FormationSpec {
    /// The re-plan cadence.
    pub(crate) fn replan_cadence(&self) -> Cadence {
        Cadence::every(
            self.replan_every_hours,
            hhmm_minutes(&self.replan_at_utc).unwrap_or(120),
        )
    }

    /// The command-plan cadence.
    pub(crate) fn command_cadence(&self) -> Cadence {
        Cadence::weekly(
            weekday_index(&self.command_plan_weekday).unwrap_or(0),
            hhmm_minutes(&self.command_plan_at_utc).unwrap_or(0),
        )
    }

    /// Members' satellite ids, in order.
    pub(crate) fn member_ids(&self) -> Vec<i64> {
        self.members.iter().map(|m| m.satellite_id).collect()
    }

    /// Planner bounds: (u_min, u_max, da_min_km, da_max_km, horizon_orbits, w_theta).
    pub(crate) fn bounds(&self) -> (f64, f64, f64, f64, i64, f64) {
        (
            self.u_min,
            self.u_max,
            self.da_min_km,
            self.da_max_km,
            self.horizon_orbits,
            self.w_theta,
        )
    }
}

/// A stored formation, or 404.
pub(crate) async fn formation_or_404(state: &AppState, id: i64) -> Result<Formation, ApiError> {
    state
        .store
        .get_formation(id)
        .await?
        .ok_or_else(|| ApiError::NotFound(format!("formation {id} does not exist")))
}

/// A stored formation's specification.
pub(crate) fn parse_spec(f: &Formation) -> Result<FormationSpec, ApiError> {
    serde_json::from_str(&f.spec).map_err(|e| ApiError::Internal(format!("formation {} spec: {e}", f.id)))
}

/// The formation's relative state from each member's latest tracking.
pub(crate) async fn snapshot(state: &AppState, id: i64) -> Result<Snapshot, ApiError> {
    let f = formation_or_404(state, id).await?;
    let spec = parse_spec(&f)?;
    let chief = state
        .store
        .get_satellite(f.chief_id)
        .await?
        .ok_or_else(|| ApiError::Internal("chief vanished".into()))?;
    let latest = |sid: i64| {
        let store = state.store.clone();
        async move {
            store
                .latest_tracking(sid)
                .await?
                .ok_or_else(|| ApiError::Unprocessable {
                    field: "tracking".into(),
                    detail: format!("satellite {sid} has no tracking yet; post tracking data first"),
                })
        }
    };
    let chief_t = latest(chief.id).await?;
    let mut member_t = Vec::new();
    for m in &spec.members {
        member_t.push((m.clone(), latest(m.satellite_id).await?));
    }
    let epochs = member_t
        .iter()
        .map(|(_, t)| t.record.epoch_us)
        .chain([chief_t.record.epoch_us]);
    let epoch_us = epochs.clone().max().unwrap_or(0);
    let oldest_us = epochs.min().unwrap_or(0);
    let c = coefficients(&chief, &chief_t.record.mean, spec.u_min, spec.u_max)?;
    let decay = c.k3_m_per_s.abs() * spec.u_min;
    let at = |t: &crate::storage::TrackingRecord| {
        carry(
            &t.record.mean,
            (epoch_us - t.record.epoch_us) as f64 * 1e-6,
            decay,
        )
    };
    let cm = at(&chief_t);
    let members = member_t
        .into_iter()
        .map(|(m, t)| {
            let r = Relative::between(&cm, &at(&t), c.k4);
            MemberSnapshot {
                spec: m,
                tracking_id: t.id,
                tracking_epoch_us: t.record.epoch_us,
                dtheta_rad: r.dtheta_rad,
                dtheta_wrapped_rad: r.dtheta_wrapped_rad,
                draan_rad: r.draan_rad,
                da_m: r.da_m,
                distance_m: r.distance_m,
            }
        })
        .collect();
    Ok(Snapshot {
        chief_id: chief.id,
        spec,
        chief_tracking_id: chief_t.id,
        epoch_us,
        oldest_us,
        chief_mean: cm,
        coefficients: c,
        members,
    })
}

pub async fn state(
    State(state): State<AppState>,
    Path(id): Path<String>,
) -> Result<Json<FormationState>, ApiError> {
    let id = parse_id(&id, "formation")?;
    let snap = snapshot(&state, id).await?;
    Ok(Json(FormationState {
        formation_id: id,
        epoch: iso(snap.epoch_us),
        oldest_tracking_age_s: (now_us() - snap.oldest_us) as f64 * 1e-6,
        chief_altitude_km: (snap.chief_mean.a_m - R_EARTH_M) / 1e3,
        members: snap
            .members
            .iter()
            .map(|m| MemberState {
                satellite_id: m.spec.satellite_id,
                tracking_epoch: iso(m.tracking_epoch_us),
                dtheta_deg: m.dtheta_rad.to_degrees(),
                dtheta_wrapped_deg: m.dtheta_wrapped_rad.to_degrees(),
                draan_deg: m.draan_rad.to_degrees(),
                da_m: m.da_m,
                spherical_distance_km: m.distance_m / 1e3,
                target_dtheta_deg: m.spec.dtheta_f_deg + 360.0 * m.spec.l as f64,
            })
            .collect(),
    }))
}
