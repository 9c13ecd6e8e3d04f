//! The paper's linearized mean relative dynamics (Falcone, Willis & Manchester, §IV-A).
//!
//! About a reference circular orbit of semi-major axis a and inclination i:
//! - Δθ̇ = k1 Δa,  k1 = −(3/2) √(μ/a⁵)                       (mean argument of latitude)
//! - Δȧ = k3 Δu,  k3 = −2 √(a³/μ) D,  D = ½ ρ(h) (C_d A_high/m) v²,  v = √(μ/a)
//! - ΔΩ̇ = k2 Δa,  k2 = (21/4) J2 √(μ/a⁹) R_E² cos i           (nodal precession)
//! - k4 = k2 / k1, so that ΔΩ = k4 Δθ from a common start.
//!
//! The paper writes k3 with a positive sign and u = ΔD; here u is the drag ratio of the high-drag
//! configuration and k3 carries the sign of the decay (a decreases), so dΔa/dt = k3 (u_p − u_1).

use serde::Serialize;
use thiserror::Error;

use crate::atmosphere::{Atmosphere, AtmosphereError};
use crate::constants::{J2, MU_EARTH_M3_S2, R_EARTH_M};
use crate::spacecraft::Spacecraft;

/// A circular reference orbit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReferenceOrbit {
    semi_major_axis_m: f64,
    inclination_rad: f64,
}

/// Invalid reference orbit; names the field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OrbitError {
    /// Altitude not a positive finite number.
    #[error("orbit.altitude_km must be a positive finite number, got {altitude_km}")]
    Altitude {
        /// Given altitude [km].
        altitude_km: f64,
    },
    /// Inclination outside [0°, 180°].
    #[error("orbit.inclination_deg must be within [0, 180], got {inclination_deg}")]
    Inclination {
        /// Given inclination [deg].
        inclination_deg: f64,
    },
}

impl OrbitError {
    /// The offending input, as the scenario and the API name it.
    #[must_use]
    pub fn field(&self) -> &'static str {
        match self {
            Self::Altitude { .. } => "altitude_km",
            Self::Inclination { .. } => "inclination_deg",
        }
    }

    /// What is wrong with it, without the field's name.
    #[must_use]
    pub fn reason(&self) -> String {
        match self {
            Self::Altitude { altitude_km } => format!("must be a positive finite number, got {altitude_km}"),
            Self::Inclination { inclination_deg } => {
                format!("must be within [0, 180], got {inclination_deg}")
            }
        }
    }
}

impl ReferenceOrbit {
    /// A reference orbit from the altitude above the equatorial radius and the inclination.
    pub fn from_altitude(altitude_m: f64, inclination_rad: f64) -> Result<Self, OrbitError> {
        if !(altitude_m.is_finite() && altitude_m > 0.0) {
            return Err(OrbitError::Altitude {
                altitude_km: altitude_m / 1e3,
            });
        }
        if !(inclination_rad.is_finite() && (0.0..=std::f64::consts::PI).contains(&inclination_rad)) {
            return Err(OrbitError::Inclination {
                inclination_deg: inclination_rad.to_degrees(),
            });
        }
        Ok(Self {
            semi_major_axis_m: R_EARTH_M + altitude_m,
            inclination_rad,
        })
    }

    /// Semi-major axis a [m].
    #[must_use]
    pub fn semi_major_axis_m(&self) -> f64 {
        self.semi_major_axis_m
    }
    /// Altitude a − R_E [m].
    #[must_use]
    pub fn altitude_m(&self) -> f64 {
        self.semi_major_axis_m - R_EARTH_M
    }
    /// Inclination [rad].
    #[must_use]
    pub fn inclination_rad(&self) -> f64 {
        self.inclination_rad
    }
    /// Mean motion n = √(μ/a³) [rad/s].
    #[must_use]
    pub fn mean_motion_rad_s(&self) -> f64 {
        (MU_EARTH_M3_S2 / self.semi_major_axis_m.powi(3)).sqrt()
    }
    /// Keplerian period T = 2π √(a³/μ) [s]; one planner step.
    #[must_use]
    pub fn period_s(&self) -> f64 {
        std::f64::consts::TAU / self.mean_motion_rad_s()
    }
    /// Circular speed v = √(μ/a) [m/s].
    #[must_use]
    pub fn circular_speed_m_s(&self) -> f64 {
        (MU_EARTH_M3_S2 / self.semi_major_axis_m).sqrt()
    }
    /// Mean J2 nodal precession rate Ω̇ = −(3/2) J2 √μ R_E² a^(−7/2) cos i [rad/s] (paper eq. 4).
    #[must_use]
    pub fn raan_rate_rad_s(&self) -> f64 {
        -1.5 * J2
            * MU_EARTH_M3_S2.sqrt()
            * R_EARTH_M.powi(2)
            * self.semi_major_axis_m.powf(-3.5)
            * self.inclination_rad.cos()
    }
}

/// The linear coefficients of the mean relative dynamics about a reference orbit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LinearCoefficients {
    /// k1 = −(3/2) √(μ/a⁵) [rad/(m·s)]: Δθ̇ per metre of Δa.
    pub k1_rad_per_m_s: f64,
    /// k2 = (21/4) J2 √(μ/a⁹) R_E² cos i [rad/(m·s)]: ΔΩ̇ per metre of Δa.
    pub k2_rad_per_m_s: f64,
    /// k3 = −2 √(a³/μ) D [m/s]: ȧ at full drag (u = 1); negative, the orbit decays.
    pub k3_m_per_s: f64,
    /// k4 = k2 / k1 (dimensionless): ΔΩ per radian of Δθ.
    pub k4: f64,
    /// Orbital period T [s], one planner step.
    pub period_s: f64,
    /// Density at the reference altitude [kg/m³].
    pub density_kg_m3: f64,
    /// Drag acceleration magnitude D at full drag [m/s²].
    pub drag_accel_m_s2: f64,
}

impl LinearCoefficients {
    /// Linearize about `orbit` for `spacecraft` flying in `atmosphere`.
    pub fn new(
        orbit: &ReferenceOrbit,
        spacecraft: &Spacecraft,
        atmosphere: &dyn Atmosphere,
    ) -> Result<Self, AtmosphereError> {
        let density_kg_m3 = atmosphere.density_kg_m3(orbit.altitude_m())?;
        Ok(Self::with_density(orbit, spacecraft, density_kg_m3))
    }

    /// Linearize with a given density ρ [kg/m³] (a measured or estimated one, say).
    #[must_use]
    pub fn with_density(orbit: &ReferenceOrbit, spacecraft: &Spacecraft, density_kg_m3: f64) -> Self {
        let a = orbit.semi_major_axis_m();
        let mu = MU_EARTH_M3_S2;
        let v2 = mu / a;
        let drag_accel_m_s2 = 0.5 * density_kg_m3 * spacecraft.drag_area_per_mass_m2_kg() * v2;
        let k1 = -1.5 * (mu / a.powi(5)).sqrt();
        let k2 =
            21.0 / 4.0 * J2 * (mu / a.powi(9)).sqrt() * R_EARTH_M.powi(2) * orbit.inclination_rad().cos();
        let k3 = -2.0 * (a.powi(3) / mu).sqrt() * drag_accel_m_s2;
        Self {
            k1_rad_per_m_s: k1,
            k2_rad_per_m_s: k2,
            k3_m_per_s: k3,
            k4: k2 / k1,
            period_s: orbit.period_s(),
            density_kg_m3,
            drag_accel_m_s2,
        }
    }

    /// Δa change per orbit at full drag, k3·T [m] (negative).
    #[must_use]
    pub fn decay_per_orbit_full_drag_m(&self) -> f64 {
        self.k3_m_per_s * self.period_s
    }

    /// ΔΩ per full revolution (2π) of Δθ [rad].
    #[must_use]
    pub fn draan_per_revolution_rad(&self) -> f64 {
        self.k4 * std::f64::consts::TAU
    }
}

/// J2 secular rate of the argument of perigee of a mean orbit (Vallado eq. 9-41):
/// ω̇ = (3/4) n J2 (R/p)² (5 cos² i − 1) [rad/s].
#[must_use]
pub fn j2_argp_rate(a_m: f64, e: f64, i_rad: f64) -> f64 {
    let n = (MU_EARTH_M3_S2 / a_m.powi(3)).sqrt();
    let p = a_m * (1.0 - e * e);
    let c = i_rad.cos();
    0.75 * n * J2 * (R_EARTH_M / p).powi(2) * (5.0 * c * c - 1.0)
}

/// J2 secular rates of a mean orbit (Vallado eq. 9-41): (Ω̇, θ̇ = Ṁ + ω̇ + n) [rad/s].
#[must_use]
pub fn j2_secular_rates(a_m: f64, e: f64, i_rad: f64) -> (f64, f64) {
    let n = (MU_EARTH_M3_S2 / a_m.powi(3)).sqrt();
    let p = a_m * (1.0 - e * e);
    let k = 1.5 * n * J2 * (R_EARTH_M / p).powi(2);
    let (c, eta) = (i_rad.cos(), (1.0 - e * e).sqrt());
    // θ̇ = n + ω̇ + Ṁ_J2: (3/4) n J2 (R/p)² [(5c² − 1) + η (3c² − 1)] beyond n.
    (
        -k * c,
        n + 0.5 * k * ((5.0 * c * c - 1.0) + eta * (3.0 * c * c - 1.0)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atmosphere::ExponentialAtmosphere;

    fn coeffs(alt_km: f64, inc_deg: f64) -> LinearCoefficients {
        let orbit = ReferenceOrbit::from_altitude(alt_km * 1e3, inc_deg.to_radians()).unwrap();
        LinearCoefficients::new(
            &orbit,
            &Spacecraft::paper_cubesat(),
            &ExponentialAtmosphere::vallado(),
        )
        .unwrap()
    }

    #[test]
    fn val_k4_per_revolution_iss_matches_paper() {
        // Paper §V-B: 0.745° of ΔΩ per 2π of Δθ at 440 km / 51.5° (design.md: −0.743° with these
        // constants; the sign is negative because k1 < 0 and cos i > 0). Tolerance 0.005°.
        let d = coeffs(440.0, 51.5).draan_per_revolution_rad().to_degrees();
        assert!((d - (-0.743)).abs() < 0.005, "{d}");
    }

    #[test]
    fn val_k4_per_revolution_sso_matches_paper() {
        // Paper §V-B: 0.16° per 2π at 550 km / 98° (design.md: +0.161°). Tolerance 0.005°.
        let d = coeffs(550.0, 98.0).draan_per_revolution_rad().to_degrees();
        assert!((d - 0.161).abs() < 0.005, "{d}");
    }

    #[test]
    fn val_differential_decay_per_orbit_matches_hand_computation() {
        // design.md: about 48 m per orbit at 440 km and 8.4 m at 550 km for the full differential
        // drag (u_max − u_min = 0.8) with the Vallado model. Tolerance 2%.
        let d440 = -coeffs(440.0, 51.5).decay_per_orbit_full_drag_m() * 0.8;
        assert!((d440 / 48.3 - 1.0).abs() < 0.02, "{d440}");
        let d550 = -coeffs(550.0, 98.0).decay_per_orbit_full_drag_m() * 0.8;
        assert!((d550 / 8.45 - 1.0).abs() < 0.02, "{d550}");
    }

    #[test]
    fn val_sun_synchronous_inclinations_give_the_solar_rate() {
        // Sun-synchronous inclinations tabulated by Wertz & Larson, SMAD (3rd ed.), sun-synchronous
        // orbit table: 97.40° at 500 km, 97.79° at 600 km, 98.60° at 800 km. At them the J2 node rate
        // must equal the Sun's mean rate, 360°/365.2422 d = 0.98565°/day. Tolerance 0.1%
        // (the table gives inclinations to 0.01°).
        for (h_km, inc_deg) in [(500.0, 97.40), (600.0, 97.79), (800.0, 98.60)] {
            let orbit = ReferenceOrbit::from_altitude(h_km * 1e3, f64::to_radians(inc_deg)).unwrap();
            let deg_per_day = orbit.raan_rate_rad_s().to_degrees() * 86_400.0;
            assert!(
                (deg_per_day / (360.0 / 365.2422) - 1.0).abs() < 1e-3,
                "{h_km}: {deg_per_day}"
            );
        }
    }

    #[test]
    fn val_k2_is_the_derivative_of_the_raan_rate() {
        // k2 = dΩ̇/da analytically; check against a central difference of Ω̇(a). Tolerance 1e-6.
        let i = 51.5_f64.to_radians();
        let h = 1.0;
        let lo = ReferenceOrbit::from_altitude(440e3 - h, i)
            .unwrap()
            .raan_rate_rad_s();
        let hi = ReferenceOrbit::from_altitude(440e3 + h, i)
            .unwrap()
            .raan_rate_rad_s();
        let numeric = (hi - lo) / (2.0 * h);
        let k2 = coeffs(440.0, 51.5).k2_rad_per_m_s;
        assert!((numeric / k2 - 1.0).abs() < 1e-6, "{numeric} vs {k2}");
    }

    #[test]
    fn bad_orbit_fields_are_named() {
        assert!(
            ReferenceOrbit::from_altitude(-1.0, 0.5)
                .unwrap_err()
                .to_string()
                .contains("altitude_km")
        );
        assert!(
            ReferenceOrbit::from_altitude(4e5, 4.0)
                .unwrap_err()
                .to_string()
                .contains("inclination_deg")
        );
    }
}
