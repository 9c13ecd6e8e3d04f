//! Forces for the high-fidelity propagator: point mass plus zonal harmonics, and atmospheric drag
//! in a co-rotating atmosphere. Inertial (Earth-centred, z along the spin axis) Cartesian frame.

use nalgebra::Vector3;

use crate::atmosphere::{Atmosphere, AtmosphereError};
use crate::constants::{MU_EARTH_M3_S2, OMEGA_EARTH_RAD_S, R_EARTH_M, ZONAL_J};

/// WGS-84 flattening f = 1/298.257223563 (NIMA TR8350.2, Table 3.1), for geodetic altitude.
pub const WGS84_FLATTENING: f64 = 1.0 / 298.257_223_563;

/// Point-mass plus zonal gravity up to `max_degree` (2..=6; 0 or 1 for point mass only).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ZonalGravity {
    /// Highest zonal degree included.
    pub max_degree: usize,
}

impl ZonalGravity {
    /// J2..J6 (EGM-96 values, see [`crate::constants`]).
    #[must_use]
    pub fn j2_to_j6() -> Self {
        Self { max_degree: 6 }
    }
    /// J2 only.
    #[must_use]
    pub fn j2_only() -> Self {
        Self { max_degree: 2 }
    }

    /// Legendre polynomials P_n(s) and derivatives P_n'(s), n = 0..=6, by recurrence.
    fn legendre(s: f64) -> ([f64; 7], [f64; 7]) {
        let mut p = [0.0; 7];
        let mut dp = [0.0; 7];
        p[0] = 1.0;
        p[1] = s;
        dp[1] = 1.0;
        for n in 2..7 {
            let nf = n as f64;
            p[n] = ((2.0 * nf - 1.0) * s * p[n - 1] - (nf - 1.0) * p[n - 2]) / nf;
            dp[n] = dp[n - 2] + (2.0 * nf - 1.0) * p[n - 1];
        }
        (p, dp)
    }

    /// Acceleration [m/s²] at position `r` [m]: the gradient of
    /// Φ = μ/r [1 − Σ_n J_n (R/r)^n P_n(z/r)].
    #[must_use]
    pub fn acceleration(&self, r: &Vector3<f64>) -> Vector3<f64> {
        let rn = r.norm();
        let mu_r3 = MU_EARTH_M3_S2 / (rn * rn * rn);
        let mut a = r * -mu_r3;
        if self.max_degree < 2 {
            return a;
        }
        let s = r.z / rn;
        let (p, dp) = Self::legendre(s);
        let q = R_EARTH_M / rn;
        let mut qn = q;
        // ∇Φ_n = μ J_n R^n r^−(n+3) [((n+1) P_n + s P_n') r − P_n' r e_z]
        let (mut radial, mut axial) = (0.0, 0.0);
        for n in 2..=self.max_degree.min(6) {
            qn *= q;
            let jn = ZONAL_J[n];
            let nf = n as f64;
            radial += jn * qn * ((nf + 1.0) * p[n] + s * dp[n]);
            axial += jn * qn * dp[n];
        }
        // Component by component: (radial·r − axial·rn·e_z)·μ/r³ as one vector expression
        // would round the products in another order and move the propagated states' last bits.
        a += Vector3::new(
            mu_r3 * radial * r.x,
            mu_r3 * radial * r.y,
            mu_r3 * (radial * r.z - axial * rn),
        );
        a
    }

    /// Potential Φ [m²/s²] (positive; specific energy is v²/2 − Φ).
    #[must_use]
    pub fn potential(&self, r: &Vector3<f64>) -> f64 {
        let rn = r.norm();
        let mut sum = 0.0;
        if self.max_degree >= 2 {
            let (p, _) = Self::legendre(r.z / rn);
            let q = R_EARTH_M / rn;
            let mut qn = q;
            for n in 2..=self.max_degree.min(6) {
                qn *= q;
                sum += ZONAL_J[n] * qn * p[n];
            }
        }
        MU_EARTH_M3_S2 / rn * (1.0 - sum)
    }
}

/// Geodetic altitude above the WGS-84 ellipsoid [m], to first order in the flattening:
/// h ≈ r − R_E (1 − f sin² φ), φ the geocentric latitude (error below ~10 m at LEO, far under the
/// density model's own uncertainty). The planner's altitude a − R_E is the equatorial one.
#[must_use]
pub fn geodetic_altitude_m(r: &Vector3<f64>) -> f64 {
    let rn = r.norm();
    let s = r.z / rn;
    rn - R_EARTH_M * (1.0 - WGS84_FLATTENING * s * s)
}

/// Velocity relative to an atmosphere co-rotating with the Earth: v − ω_E × r.
#[must_use]
pub fn velocity_relative_to_atmosphere(r: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    // ω_E × r written out for ω_E along z: this runs at every integrator stage, and the general
    // cross product would spend six products on the zero components.
    Vector3::new(v.x + OMEGA_EARTH_RAD_S * r.y, v.y - OMEGA_EARTH_RAD_S * r.x, v.z)
}

/// Drag acceleration a = −½ ρ(h) s (C_d A / m) |v_rel| v_rel [m/s²], s the density scale factor.
pub fn drag_acceleration(
    atmosphere: &dyn Atmosphere,
    density_scale: f64,
    drag_area_per_mass_m2_kg: f64,
    r: &Vector3<f64>,
    v: &Vector3<f64>,
    mjd_tt: f64,
) -> Result<Vector3<f64>, AtmosphereError> {
    let rho = atmosphere.density_at_kg_m3(r, geodetic_altitude_m(r), mjd_tt)? * density_scale;
    let vr = velocity_relative_to_atmosphere(r, v);
    let k = -0.5 * rho * drag_area_per_mass_m2_kg * vr.norm();
    Ok(vr * k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::J2;

    #[test]
    fn val_zonal_acceleration_is_the_gradient_of_the_potential() {
        // Central differences (step 10 m) of the perturbing potential Φ − μ/r against the analytic
        // perturbing acceleration; 1e-7 relative (differencing the perturbation alone avoids the
        // round-off of the 1e3 times larger point-mass term).
        let g = ZonalGravity::j2_to_j6();
        let pert_pot = |r: &Vector3<f64>| g.potential(r) - MU_EARTH_M3_S2 / r.norm();
        let r = Vector3::new(4.1e6, -3.3e6, 4.2e6);
        let a = g.acceleration(&r);
        let pm = ZonalGravity { max_degree: 0 }.acceleration(&r);
        for d in 0..3 {
            let (mut rp, mut rm) = (r, r);
            rp[d] += 10.0;
            rm[d] -= 10.0;
            let num = (pert_pot(&rp) - pert_pot(&rm)) / 20.0;
            let pert = a[d] - pm[d];
            assert!(
                (num - pert).abs() < 1e-7 * pert.abs(),
                "axis {d}: {num} vs {pert}"
            );
        }
    }

    #[test]
    fn val_j2_acceleration_matches_the_textbook_formula() {
        // Vallado eq. 8-30 (J2 part): a_x = −(3 J2 μ R²/(2 r⁵)) x (1 − 5 z²/r²),
        // a_z = −(3 J2 μ R²/(2 r⁵)) z (3 − 5 z²/r²). Tolerance 1e-12 relative.
        let r = Vector3::new(5.0e6, 2.0e6, 4.0e6);
        let rn = r.norm();
        let a = ZonalGravity::j2_only().acceleration(&r);
        let pm = ZonalGravity { max_degree: 0 }.acceleration(&r);
        let k = -1.5 * J2 * MU_EARTH_M3_S2 * R_EARTH_M.powi(2) / rn.powi(5);
        let z2 = (r[2] / rn).powi(2);
        let ex = k * r[0] * (1.0 - 5.0 * z2);
        let ez = k * r[2] * (3.0 - 5.0 * z2);
        assert!(((a[0] - pm[0]) / ex - 1.0).abs() < 1e-12);
        assert!(((a[2] - pm[2]) / ez - 1.0).abs() < 1e-12);
    }

    #[test]
    fn geodetic_altitude_at_the_pole_is_the_polar_radius_height() {
        // WGS-84 polar radius b = a (1 − f) = 6 356 752.314 m (NIMA TR8350.2): at r = b + 500 km
        // over the pole the geodetic altitude is 500 km (first-order formula exact on the axes).
        let b = R_EARTH_M * (1.0 - WGS84_FLATTENING);
        let h = geodetic_altitude_m(&Vector3::new(0.0, 0.0, b + 500e3));
        assert!((h - 500e3).abs() < 1e-6, "{h}");
        assert!((geodetic_altitude_m(&Vector3::new(R_EARTH_M + 400e3, 0.0, 0.0)) - 400e3).abs() < 1e-6);
    }
}
