//! Osculating Keplerian elements and Cartesian states.

use serde::Serialize;
use std::f64::consts::TAU;

use crate::constants::MU_EARTH_M3_S2;
use crate::forces::norm;

/// An inertial Cartesian state: position [m] and velocity [m/s].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CartesianState {
    /// Position [m].
    pub r_m: [f64; 3],
    /// Velocity [m/s].
    pub v_m_s: [f64; 3],
}

impl CartesianState {
    /// As one 6-vector.
    #[must_use]
    pub fn to_array(&self) -> [f64; 6] {
        [
            self.r_m[0],
            self.r_m[1],
            self.r_m[2],
            self.v_m_s[0],
            self.v_m_s[1],
            self.v_m_s[2],
        ]
    }
    /// From one 6-vector.
    #[must_use]
    pub fn from_array(y: &[f64; 6]) -> Self {
        Self {
            r_m: [y[0], y[1], y[2]],
            v_m_s: [y[3], y[4], y[5]],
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
        // Perifocal frame.
        let rp = [r * cn, r * sn, 0.0];
        let vp = [-sqrt_mu_p * sn, sqrt_mu_p * (self.e + cn), 0.0];
        let (so, co) = self.raan_rad.sin_cos();
        let (sw, cw) = self.argp_rad.sin_cos();
        let (si, ci) = self.i_rad.sin_cos();
        let m = [
            [co * cw - so * sw * ci, -co * sw - so * cw * ci],
            [so * cw + co * sw * ci, -so * sw + co * cw * ci],
            [sw * si, cw * si],
        ];
        let rot = |x: [f64; 3]| {
            [
                m[0][0] * x[0] + m[0][1] * x[1],
                m[1][0] * x[0] + m[1][1] * x[1],
                m[2][0] * x[0] + m[2][1] * x[1],
            ]
        };
        CartesianState {
            r_m: rot(rp),
            v_m_s: rot(vp),
        }
    }

    /// Osculating elements of a Cartesian state (μ = [`MU_EARTH_M3_S2`]). For circular or
    /// equatorial orbits the undefined angles are set to 0 and the argument of latitude stays
    /// meaningful (ω + ν is computed from the node line, or from the x axis if equatorial).
    #[must_use]
    pub fn from_cartesian(s: &CartesianState) -> Self {
        let mu = MU_EARTH_M3_S2;
        let (r, v) = (s.r_m, s.v_m_s);
        let rn = norm(&r);
        let v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        let h = cross(&r, &v);
        let hn = norm(&h);
        let nvec = [-h[1], h[0], 0.0];
        let nn = norm(&nvec);
        let rv = dot(&r, &v);
        let evec: [f64; 3] = std::array::from_fn(|k| ((v2 - mu / rn) * r[k] - rv * v[k]) / mu);
        let e = norm(&evec);
        let a_m = 1.0 / (2.0 / rn - v2 / mu);
        let i_rad = (h[2] / hn).clamp(-1.0, 1.0).acos();
        let raan_rad = if nn > 1e-12 * hn {
            nvec[1].atan2(nvec[0]).rem_euclid(TAU)
        } else {
            0.0
        };
        // Argument of latitude from the node line (or x axis) to r, measured in the orbit plane.
        let node_dir = if nn > 1e-12 * hn {
            [nvec[0] / nn, nvec[1] / nn, 0.0]
        } else {
            [1.0, 0.0, 0.0]
        };
        let hhat = [h[0] / hn, h[1] / hn, h[2] / hn];
        let arg_of = |x: &[f64; 3]| {
            let c = dot(&node_dir, x);
            let sn = dot(&cross(&node_dir, x), &hhat);
            sn.atan2(c).rem_euclid(TAU)
        };
        let u = arg_of(&r);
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

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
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
        assert!((norm(&s.v_m_s) - (MU_EARTH_M3_S2 / 7.0e6).sqrt()).abs() < 1e-9);
        assert!((s.r_m[0] - 7.0e6).abs() < 1e-6);
    }
}
