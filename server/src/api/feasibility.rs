//! `GET /api/v1/feasibility?altitude_km=&inclination_deg=`: the linear coefficients and ΔΩ per
//! revolution of Δθ; with a target (`dtheta_f_deg`, `l`, Δa bounds), its reachable ΔΩ_f and the
//! analytic minimum maneuver time.

use axum::Json;
use axum::extract::State;
use serde::{Deserialize, Serialize};

use flight_dynamics::{
    ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft, minimum_maneuver,
};

use super::{ApiError, AppState, QueryParams};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    altitude_km: Option<f64>,
    inclination_deg: Option<f64>,
    mass_kg: Option<f64>,
    drag_coefficient: Option<f64>,
    area_high_m2: Option<f64>,
    u_min: Option<f64>,
    u_max: Option<f64>,
    dtheta_f_deg: Option<f64>,
    l: Option<i64>,
    da_min_km: Option<f64>,
    da_max_km: Option<f64>,
}

/// A target's reachable ΔΩ and the analytic (bang-bang, rest to rest) minimum maneuver time.
#[derive(Debug, Serialize)]
pub struct TargetView {
    target_dtheta_deg: f64,
    draan_f_deg: f64,
    reachable: bool,
    time_s: Option<f64>,
    orbits: Option<f64>,
    days: Option<f64>,
    peak_abs_da_km: Option<f64>,
    reaches_da_bound: bool,
}

#[derive(Debug, Serialize)]
pub struct Feasibility {
    altitude_km: f64,
    inclination_deg: f64,
    period_s: f64,
    density_kg_m3: f64,
    k1_rad_per_m_s: f64,
    k2_rad_per_m_s: f64,
    k3_m_per_s: f64,
    k4: f64,
    draan_per_revolution_deg: f64,
    decay_per_orbit_full_drag_m: f64,
    differential_decay_per_orbit_m: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    target: Option<TargetView>,
}

pub async fn feasibility(
    State(_): State<AppState>,
    QueryParams(q): QueryParams<Params>,
) -> Result<Json<Feasibility>, ApiError> {
    let alt = q
        .altitude_km
        .ok_or_else(|| ApiError::field("altitude_km", "is required"))?;
    let inc = q
        .inclination_deg
        .ok_or_else(|| ApiError::field("inclination_deg", "is required"))?;
    let orbit = ReferenceOrbit::from_altitude(alt * 1e3, inc.to_radians()).map_err(|e| {
        let field = if e.to_string().contains("altitude") {
            "altitude_km"
        } else {
            "inclination_deg"
        };
        ApiError::field(field, e.to_string())
    })?;
    let d = Spacecraft::paper_cubesat();
    let sc = Spacecraft::new(
        q.mass_kg.unwrap_or(d.mass_kg()),
        q.drag_coefficient.unwrap_or(d.drag_coefficient()),
        q.area_high_m2.unwrap_or(d.area_high_m2()),
        q.u_min.unwrap_or(d.u_min()),
        q.u_max.unwrap_or(d.u_max()),
    )
    .map_err(|e| {
        let s = e.to_string();
        let field = ["mass_kg", "drag_coefficient", "area_high_m2", "u_min"]
            .into_iter()
            .find(|f| s.contains(f))
            .unwrap_or("u_min");
        ApiError::field(field, s)
    })?;
    let c = LinearCoefficients::new(&orbit, &sc, &ExponentialAtmosphere::vallado())
        .map_err(|e| ApiError::field("altitude_km", e.to_string()))?;
    let target = if q.dtheta_f_deg.is_some() || q.l.is_some() {
        let d = q.dtheta_f_deg.unwrap_or(0.0);
        if !d.is_finite() {
            return Err(ApiError::field("dtheta_f_deg", "must be a finite number"));
        }
        let l = q.l.unwrap_or(0);
        if l.abs() > 1000 {
            return Err(ApiError::field("l", "must be an integer in -1000..1000"));
        }
        let (lo, hi) = (q.da_min_km.unwrap_or(-10.0), q.da_max_km.unwrap_or(10.0));
        if !(lo.is_finite() && hi.is_finite() && lo <= 0.0 && hi >= 0.0 && lo < hi) {
            return Err(ApiError::field(
                "da_min_km",
                "must satisfy da_min_km ≤ 0 ≤ da_max_km and da_min_km < da_max_km",
            ));
        }
        let star = d + 360.0 * l as f64;
        let m = minimum_maneuver(&c, sc.u_min(), sc.u_max(), lo * 1e3, hi * 1e3, star.to_radians());
        let ok = m.time_s.is_finite();
        Some(TargetView {
            target_dtheta_deg: star,
            draan_f_deg: (c.k4 * star.to_radians()).to_degrees(),
            reachable: ok,
            time_s: ok.then_some(m.time_s),
            orbits: ok.then_some(m.orbits),
            days: ok.then_some(m.time_s / 86_400.0),
            peak_abs_da_km: ok.then_some(m.peak_abs_da_m / 1e3),
            reaches_da_bound: m.reaches_bound,
        })
    } else {
        None
    };
    Ok(Json(Feasibility {
        altitude_km: alt,
        inclination_deg: inc,
        period_s: c.period_s,
        density_kg_m3: c.density_kg_m3,
        k1_rad_per_m_s: c.k1_rad_per_m_s,
        k2_rad_per_m_s: c.k2_rad_per_m_s,
        k3_m_per_s: c.k3_m_per_s,
        k4: c.k4,
        draan_per_revolution_deg: c.draan_per_revolution_rad().to_degrees(),
        decay_per_orbit_full_drag_m: -c.decay_per_orbit_full_drag_m() * sc.u_max(),
        differential_decay_per_orbit_m: -c.decay_per_orbit_full_drag_m() * (sc.u_max() - sc.u_min()),
        target,
    }))
}
