//! Osculating Keplerian elements and Cartesian states.

use nalgebra::{Vector3, Vector6};
use serde::Serialize;
use std::f64::consts::TAU;

use crate::constants::MU_EARTH_M3_S2;

/// An inertial Cartesian state: position [m] and velocity [m/s].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CartesianState {
    /// Position [m].
    pub r_m: Vector3<f64>,
    /// Velocity [m/s].
    pub v_m_s: Vector3<f64>,
}

impl CartesianState {
    /// As one 6-vector (r, v), the integrator's state.
    #[must_use]
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(
            self.r_m.x,
            self.r_m.y,
            self.r_m.z,
            self.v_m_s.x,
            self.v_m_s.y,
            self.v_m_s.z,
        )
    }
    /// From one 6-vector (r, v).
    #[must_use]
    pub fn from_vector(y: &Vector6<f64>) -> Self {
        Self {
            r_m: y.fixed_rows::<3>(0).into_owned(),
            v_m_s: y.fixed_rows::<3>(3).into_owned(),
        }
    }
}

/// Classical osculating elements. Angles in radians, in [0, 2π) except inclination in [0, π].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KeplerianElements {
    /// Semi-major axis a [m].
    pub a_m: f64,
    /// Eccentricity e.
    pub e: f64,
    /// Inclination i [rad].
    pub i_rad: f64,
    /// Right ascension of the ascending node Ω [rad].
    pub raan_rad: f64,
    /// Argument of perigee ω [rad].
    pub argp_rad: f64,
    /// True anomaly ν [rad].
    pub true_anomaly_rad: f64,
}

impl KeplerianElements {
    /// Argument of latitude θ = ω + ν [rad], in [0, 2π).
    #[must_use]
    pub fn argument_of_latitude_rad(&self) -> f64 {
        (self.argp_rad + self.true_anomaly_rad).rem_euclid(TAU)
    }

    /// Cartesian state for gravitational parameter μ = [`MU_EARTH_M3_S2`].
    #[must_use]
    pub fn to_cartesian(&self) -> CartesianState {
        let p = self.a_m * (1.0 - self.e * self.e);
        let (sn, cn) = self.true_anomaly_rad.sin_cos();
        let r = p / (1.0 + self.e * cn);
        let sqrt_mu_p = (MU_EARTH_M3_S2 / p).sqrt();
        let (so, co) = self.raan_rad.sin_cos();
        let (sw, cw) = self.argp_rad.sin_cos();
        let (si, ci) = self.i_rad.sin_cos();
        // Inertial directions of the perifocal x (perigee) and y axes: the first two columns of
        // R3(−Ω) R1(−i) R3(−ω); the perifocal state has no z component, so the third is not needed.
        let p_hat = Vector3::new(co * cw - so * sw * ci, so * cw + co * sw * ci, sw * si);
        let q_hat = Vector3::new(-co * sw - so * cw * ci, -so * sw + co * cw * ci, cw * si);
        CartesianState {
            r_m: p_hat * (r * cn) + q_hat * (r * sn),
            v_m_s: p_hat * (-sqrt_mu_p * sn) + q_hat * (sqrt_mu_p * (self.e + cn)),
        }
    }

    /// Osculating elements of a Cartesian state (μ = [`MU_EARTH_M3_S2`]). For circular or
    /// equatorial orbits the undefined angles are set to 0 and the argument of latitude stays
    /// meaningful (ω + ν is computed from the node line, or from the x axis if equatorial).
    #[must_use]
    pub fn from_cartesian(s: &CartesianState) -> Self {
        let mu = MU_EARTH_M3_S2;
        let (r, v) = (&s.r_m, &s.v_m_s);
        let rn = r.norm();
        let v2 = v.norm_squared();
        let h = r.cross(v);
        let hn = h.norm();
        let nvec = Vector3::new(-h.y, h.x, 0.0);
        let nn = nvec.norm();
        let rv = r.dot(v);
        let evec = (r * (v2 - mu / rn) - v * rv) / mu;
        let e = evec.norm();
        let a_m = 1.0 / (2.0 / rn - v2 / mu);
        let i_rad = (h.z / hn).clamp(-1.0, 1.0).acos();
        let raan_rad = if nn > 1e-12 * hn {
            nvec.y.atan2(nvec.x).rem_euclid(TAU)
        } else {
            0.0
        };
        // Argument of latitude from the node line (or x axis) to r, measured in the orbit plane.
        let node_dir = if nn > 1e-12 * hn { nvec / nn } else { Vector3::x() };
        let hhat = h / hn;
        let arg_of = |x: &Vector3<f64>| {
            let c = node_dir.dot(x);
            let sn = node_dir.cross(x).dot(&hhat);
            sn.atan2(c).rem_euclid(TAU)
        };
        let u = arg_of(r);
        let (argp_rad, true_anomaly_rad) = if e > 1e-11 {
            let w = arg_of(&evec);
            (w, (u - w).rem_euclid(TAU))
        } else {
            (0.0, u)
        };
        Self {
            a_m,
            e,
            i_rad,
            raan_rad,
            argp_rad,
            true_anomaly_rad,
        }
    }
}

/// Mean anomaly from true anomaly (elliptic orbits).
#[must_use]
pub fn mean_anomaly_from_true(e: f64, nu: f64) -> f64 {
    let ea = 2.0 * (((1.0 - e) / (1.0 + e)).sqrt() * (nu / 2.0).tan()).atan();
    (ea - e * ea.sin()).rem_euclid(TAU)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_circular_equatorial_state_has_the_textbook_speed() {
        // v = √(μ/a) for a circular orbit (two-body physics).
        let el = KeplerianElements {
            a_m: 7.0e6,
            e: 0.0,
            i_rad: 0.0,
            raan_rad: 0.0,
            argp_rad: 0.0,
            true_anomaly_rad: 0.0,
        };
        let s = el.to_cartesian();
        assert!((s.v_m_s.norm() - (MU_EARTH_M3_S2 / 7.0e6).sqrt()).abs() < 1e-9);
        assert!((s.r_m.x - 7.0e6).abs() < 1e-6);
    }
}
