//! Feasibility: the linear coefficients and the cross-track reach at an orbit, and for a target
//! (Δθ_f, ℓ) its ΔΩ_f on the fundamental limit and the analytic minimum maneuver time. Pure
//! physics, no storage.

use serde::{Deserialize, Serialize};

use flight_dynamics::{
    ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft, minimum_maneuver,
};

use super::OpsError;

/// An orbit, optionally a spacecraft (default: the paper's CubeSat) and optionally a target.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FeasibilityRequest {
    /// Altitude above the equatorial radius [km] (required).
    pub altitude_km: Option<f64>,
    /// Inclination [deg] (required).
    pub inclination_deg: Option<f64>,
    /// Mass [kg].
    pub mass_kg: Option<f64>,
    /// Drag coefficient.
    pub drag_coefficient: Option<f64>,
    /// High-drag area [m²].
    pub area_high_m2: Option<f64>,
    /// Lowest drag ratio.
    pub u_min: Option<f64>,
    /// Highest drag ratio.
    pub u_max: Option<f64>,
    /// Target Δθ_f [deg].
    pub dtheta_f_deg: Option<f64>,
    /// Target ℓ.
    pub l: Option<i64>,
    /// Lower Δa bound [km] (default −10).
    pub da_min_km: Option<f64>,
    /// Upper Δa bound [km] (default 10).
    pub da_max_km: Option<f64>,
}

/// A target's reachable ΔΩ and the analytic (bang-bang, rest to rest) minimum maneuver time.
#[derive(Debug, Clone, Serialize)]
pub struct TargetView {
    /// Δθ* = Δθ_f + 360° ℓ [deg].
    pub target_dtheta_deg: f64,
    /// ΔΩ_f = k4 Δθ* [deg].
    pub draan_f_deg: f64,
    /// Whether the target can be reached at all.
    pub reachable: bool,
    /// The minimum maneuver time [s].
    pub time_s: Option<f64>,
    /// [orbits].
    pub orbits: Option<f64>,
    /// [days].
    pub days: Option<f64>,
    /// Largest |Δa| flown [km].
    pub peak_abs_da_km: Option<f64>,
    /// Whether |Δa| reaches its bound.
    pub reaches_da_bound: bool,
}

/// The coefficients and reach at an orbit.
#[derive(Debug, Clone, Serialize)]
pub struct Feasibility {
    /// [km].
    pub altitude_km: f64,
    /// [deg].
    pub inclination_deg: f64,
    /// [s].
    pub period_s: f64,
    /// Vallado's model density there [kg/m³].
    pub density_kg_m3: f64,
    /// k1 [rad/(m·s)].
    pub k1_rad_per_m_s: f64,
    /// k2 [rad/(m·s)].
    pub k2_rad_per_m_s: f64,
    /// k3 [m/s] (full drag).
    pub k3_m_per_s: f64,
    /// k4 = k2/k1.
    pub k4: f64,
    /// ΔΩ per revolution of Δθ [deg].
    pub draan_per_revolution_deg: f64,
    /// Decay of mean a per orbit at u_max [m].
    pub decay_per_orbit_full_drag_m: f64,
    /// Differential decay per orbit between u_max and u_min [m].
    pub differential_decay_per_orbit_m: f64,
    /// The target's reach, when one was given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target: Option<TargetView>,
}

/// Evaluate a feasibility request.
pub fn feasibility(q: &FeasibilityRequest) -> Result<Feasibility, OpsError> {
    let alt = q
        .altitude_km
        .ok_or_else(|| OpsError::invalid("altitude_km", "is required"))?;
    let inc = q
        .inclination_deg
        .ok_or_else(|| OpsError::invalid("inclination_deg", "is required"))?;
    let orbit = ReferenceOrbit::from_altitude(alt * 1e3, inc.to_radians())
        .map_err(|e| OpsError::invalid(e.field(), e.reason()))?;
    let d = Spacecraft::paper_cubesat();
    crate::model::satellite::check_spacecraft(
        q.mass_kg.unwrap_or(d.mass_kg()),
        q.drag_coefficient.unwrap_or(d.drag_coefficient()),
        q.area_high_m2.unwrap_or(d.area_high_m2()),
    )?;
    for (field, u) in [("u_min", q.u_min), ("u_max", q.u_max)] {
        if let Some(u) = u
            && !(u.is_finite() && u > 0.0 && u <= 1.0)
        {
            return Err(OpsError::invalid(
                field,
                format!("must lie in (0, 1] (u = 1 is HIGH_DRAG, the most drag there is), got {u}"),
            ));
        }
    }
    let sc = Spacecraft::new(
        q.mass_kg.unwrap_or(d.mass_kg()),
        q.drag_coefficient.unwrap_or(d.drag_coefficient()),
        q.area_high_m2.unwrap_or(d.area_high_m2()),
        q.u_min.unwrap_or(d.u_min()),
        q.u_max.unwrap_or(d.u_max()),
    )
    .map_err(|e| OpsError::invalid(e.field(), e.reason()))?;
    let c = LinearCoefficients::new(&orbit, &sc, &ExponentialAtmosphere::vallado())
        .map_err(|e| OpsError::invalid("altitude_km", e.to_string()))?;
    let target = if q.dtheta_f_deg.is_some() || q.l.is_some() {
        let d = q.dtheta_f_deg.unwrap_or(0.0);
        if !d.is_finite() {
            return Err(OpsError::invalid("dtheta_f_deg", "must be a finite number"));
        }
        let l = q.l.unwrap_or(0);
        if l.abs() > 1000 {
            return Err(OpsError::invalid("l", "must be an integer in -1000..1000"));
        }
        let (lo, hi) = (q.da_min_km.unwrap_or(-10.0), q.da_max_km.unwrap_or(10.0));
        if !(lo.is_finite() && hi.is_finite() && lo <= 0.0 && hi >= 0.0 && lo < hi) {
            return Err(OpsError::invalid(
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
    Ok(Feasibility {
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
    })
}
