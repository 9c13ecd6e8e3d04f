//! Eclipses: the Earth's cylindrical shadow, the Sun's beta angle, the closed-form eclipse of a
//! circular orbit, and the most HIGH_DRAG an orbit can hold in eclipse only.
//!
//! Shadow model: a cylinder of radius R_E behind the Earth (no penumbra). At LEO the conical
//! umbra and penumbra edges lie a few seconds either side of the cylinder's (held against Orekit's
//! EclipseDetector in the tests); command margins absorb that and the timing error of the mean
//! orbit prediction.

use std::f64::consts::{PI, TAU};

use nalgebra::Vector3;

use crate::constants::R_EARTH_M;
use crate::decay::DragProfile;
use crate::mean_dynamics::j2_secular_rates;
use crate::sun::sun_direction;
use crate::time::Epoch;

/// Is a satellite at `r_m` in the Earth's cylindrical shadow, the Sun along the unit vector
/// `sun_dir`?
#[must_use]
pub fn in_cylindrical_shadow(r_m: &Vector3<f64>, sun_dir: &Vector3<f64>) -> bool {
    let along = r_m.dot(sun_dir);
    if along >= 0.0 {
        return false;
    }
    let perp2 = r_m.norm_squared() - along * along;
    perp2 < R_EARTH_M * R_EARTH_M
}

/// Shadow intervals [start, end] (seconds) of `in_shadow(t)` over [t0, t1], found by stepping
/// `step_s` and bisecting each crossing to 1 ms.
pub fn shadow_intervals(
    in_shadow: &mut dyn FnMut(f64) -> bool,
    t0: f64,
    t1: f64,
    step_s: f64,
) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut inside = in_shadow(t0);
    let mut start = if inside { Some(t0) } else { None };
    let mut t = t0;
    while t < t1 {
        let tn = (t + step_s).min(t1);
        let now = in_shadow(tn);
        if now != inside {
            let (mut lo, mut hi) = (t, tn);
            while hi - lo > 1e-3 {
                let mid = 0.5 * (lo + hi);
                if in_shadow(mid) == inside {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let edge = 0.5 * (lo + hi);
            if now {
                start = Some(edge);
            } else if let Some(s) = start.take() {
                out.push((s, edge));
            }
            inside = now;
        }
        t = tn;
    }
    if let Some(s) = start {
        out.push((s, t1));
    }
    out
}

/// The unit normal of the orbit plane of node `raan_rad` and inclination `i_rad` (along r × v).
fn orbit_normal(raan_rad: f64, i_rad: f64) -> Vector3<f64> {
    let (si, ci) = i_rad.sin_cos();
    let (so, co) = raan_rad.sin_cos();
    Vector3::new(si * so, -si * co, ci)
}

/// Sun beta angle [rad]: the Sun's elevation above the orbit plane of node `raan_rad` and
/// inclination `i_rad`.
#[must_use]
pub fn beta_angle_rad(raan_rad: f64, i_rad: f64, sun_dir: &Vector3<f64>) -> f64 {
    orbit_normal(raan_rad, i_rad).dot(sun_dir).clamp(-1.0, 1.0).asin()
}

/// Fraction of a circular orbit of radius `r_m` spent in the cylindrical shadow at beta angle
/// `beta_rad`: the shadow spans |φ| < acos(√(r² − R²) / (r cos β)) about the anti-solar point.
#[must_use]
pub fn cylindrical_eclipse_fraction(r_m: f64, beta_rad: f64) -> f64 {
    let c = (r_m * r_m - R_EARTH_M * R_EARTH_M).sqrt() / (r_m * beta_rad.cos());
    if c >= 1.0 { 0.0 } else { c.acos() / PI }
}

/// The largest HIGH_DRAG duty an orbit of `period_s` can hold in eclipse only: the eclipse
/// (its arc swept at the mean argument-of-latitude rate `theta_dot_rad_s`) less `margin_s` at
/// each edge, over the period; zero where that is shorter than `min_dwell_s`.
#[must_use]
pub fn eclipse_duty_cap(
    r_m: f64,
    beta_rad: f64,
    theta_dot_rad_s: f64,
    period_s: f64,
    margin_s: f64,
    min_dwell_s: f64,
) -> f64 {
    let usable = cylindrical_eclipse_fraction(r_m, beta_rad) * TAU / theta_dot_rad_s - 2.0 * margin_s;
    if usable < min_dwell_s.max(1e-9) {
        0.0
    } else {
        (usable / period_s).min(1.0)
    }
}

/// The highest drag ratio an orbit can fly with HIGH_DRAG in eclipse only, at best (β = 0, the
/// longest eclipse): u_min + (u_max − u_min) × the duty cap; `None` when even that eclipse is too
/// short for a window with these margins and dwell.
#[must_use]
pub fn eclipse_only_u_max(
    a_m: f64,
    e: f64,
    i_rad: f64,
    period_s: f64,
    (margin_s, min_dwell_s): (f64, f64),
    (u_min, u_max): (f64, f64),
) -> Option<f64> {
    let (_, theta_dot) = j2_secular_rates(a_m, e, i_rad);
    let duty = eclipse_duty_cap(a_m, 0.0, theta_dot, period_s, margin_s, min_dwell_s);
    (duty > 0.0).then_some(u_min + (u_max - u_min) * duty)
}

/// The argument of latitude of the point of the orbit nearest the anti-solar direction: the
/// centre of the cylindrical shadow on a circular orbit.
#[must_use]
pub fn anti_solar_argument_of_latitude(raan_rad: f64, i_rad: f64, sun_dir: &Vector3<f64>) -> f64 {
    let (so, co) = raan_rad.sin_cos();
    let (si, ci) = i_rad.sin_cos();
    let p = Vector3::new(co, so, 0.0);
    let q = Vector3::new(-so * ci, co * ci, si);
    (-sun_dir.dot(&q)).atan2(-sun_dir.dot(&p))
}

/// A satellite's orbit as the eclipse caps need it: mean a and the node at the start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CappedOrbit {
    /// Mean semi-major axis [m].
    pub a_m: f64,
    /// Mean RAAN at the start [rad].
    pub raan_rad: f64,
}

/// What bounds HIGH_DRAG in eclipse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EclipseCapSettings {
    /// Mean eccentricity and inclination shared by the formation.
    pub e: f64,
    /// Inclination [rad].
    pub i_rad: f64,
    /// Orbit length of the plan [s].
    pub period_s: f64,
    /// Kept clear of each eclipse edge [s].
    pub margin_s: f64,
    /// Shortest window [s].
    pub min_dwell_s: f64,
    /// u of LOW_DRAG.
    pub u_min: f64,
    /// u of HIGH_DRAG.
    pub u_max: f64,
}

/// Per-satellite, per-orbit upper bounds of u when HIGH_DRAG is flown in eclipse only: each
/// orbit's eclipse (closed form, cylindrical shadow, at the β of the orbit's middle with the node
/// carried at its J2 rate) less the margins, as a share of the orbit's decay (`profiles`, one per
/// orbit: where on the orbit the drag is taken, the eclipse centred on the anti-solar point), for
/// `steps` orbits from `start`.
#[must_use]
pub fn eclipse_u_caps(
    orbits: &[(CappedOrbit, DragProfile)],
    start: &Epoch,
    steps: usize,
    s: &EclipseCapSettings,
) -> Vec<Vec<f64>> {
    const POINTS: usize = 32;
    orbits
        .iter()
        .map(|(o, profile)| {
            let (raan_dot, theta_dot) = j2_secular_rates(o.a_m, s.e, s.i_rad);
            (0..steps)
                .map(|k| {
                    let dt = (k as f64 + 0.5) * s.period_s;
                    let sun = sun_direction(&start.plus_seconds(dt));
                    let raan = o.raan_rad + raan_dot * dt;
                    let beta = beta_angle_rad(raan, s.i_rad, &sun);
                    let duty =
                        eclipse_duty_cap(o.a_m, beta, theta_dot, s.period_s, s.margin_s, s.min_dwell_s);
                    // The usable arc about the shadow's centre, weighted by the decay there
                    // (midpoint rule; the profile's harmonics are of degree 4 at most).
                    let centre = anti_solar_argument_of_latitude(raan, s.i_rad, &sun);
                    let half = PI * duty;
                    let weighted = (0..POINTS)
                        .map(|j| {
                            let th = centre - half + (j as f64 + 0.5) / POINTS as f64 * 2.0 * half;
                            profile.at(th, dt)
                        })
                        .sum::<f64>()
                        / POINTS as f64
                        * duty;
                    s.u_min + (s.u_max - s.u_min) * weighted.min(1.0)
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::MU_EARTH_M3_S2;

    #[test]
    fn val_eclipse_of_a_circular_orbit_in_the_sun_plane_is_the_analytic_arc() {
        // β = 0: the shadow spans the arc where sin(φ) < R/r behind the Earth, so the eclipse lasts
        // (2 asin(R/r) / 2π) of the orbit (cylindrical shadow, spherical geometry). 1 ms bisection.
        let r = R_EARTH_M + 440e3;
        let n = (MU_EARTH_M3_S2 / r.powi(3)).sqrt();
        let period = TAU / n;
        let pos = |t: f64| Vector3::new(r * (n * t).cos(), r * (n * t).sin(), 0.0);
        let sun = Vector3::x();
        let iv = shadow_intervals(&mut |t| in_cylindrical_shadow(&pos(t), &sun), 0.0, period, 30.0);
        assert_eq!(iv.len(), 1);
        let dur = iv[0].1 - iv[0].0;
        let expected = 2.0 * (R_EARTH_M / r).asin() / n;
        assert!((dur - expected).abs() < 0.01, "{dur} vs {expected}");
        // Centred on the anti-solar point (φ = π, t = T/2).
        assert!((0.5 * (iv[0].0 + iv[0].1) - period / 2.0).abs() < 0.01);
        // The closed form at β = 0 is the same arc: acos(√(r²−R²)/r) = asin(R/r).
        assert!((cylindrical_eclipse_fraction(r, 0.0) * period - expected).abs() < 1e-6);
    }

    #[test]
    fn a_high_sun_orbit_has_no_eclipse() {
        // β = 90°: the orbit plane faces the Sun; r ⊥ sun everywhere, never behind the Earth.
        let r = R_EARTH_M + 600e3;
        let pos = |t: f64| Vector3::new(r * (t * 1e-3).cos(), r * (t * 1e-3).sin(), 0.0);
        let sun = Vector3::z();
        assert!(
            shadow_intervals(&mut |t| in_cylindrical_shadow(&pos(t), &sun), 0.0, 7000.0, 30.0).is_empty()
        );
        assert!(cylindrical_eclipse_fraction(r, PI / 2.0 - 1e-9).abs() < 1e-12);
        // Beyond the threshold β* = asin(R/r) (cos β* = √(r²−R²)/r) there is none.
        let beta_star = (R_EARTH_M / r).asin();
        assert!(cylindrical_eclipse_fraction(r, beta_star + 1e-6) == 0.0);
        assert!(cylindrical_eclipse_fraction(r, beta_star - 1e-3) > 0.0);
    }

    #[test]
    fn val_the_closed_form_fraction_matches_the_stepped_shadow_at_any_beta() {
        // Geometry identity, independent of the closed form: tilt the Sun out of the orbit plane
        // by β and time the shadow numerically (1 ms bisection).
        let r = R_EARTH_M + 500e3;
        let n = (MU_EARTH_M3_S2 / r.powi(3)).sqrt();
        let period = TAU / n;
        let pos = |t: f64| Vector3::new(r * (n * t).cos(), r * (n * t).sin(), 0.0);
        for beta_deg in [0.0_f64, 20.0, 45.0, 60.0, 66.0] {
            let b = beta_deg.to_radians();
            let sun = Vector3::new(b.cos(), 0.0, b.sin());
            let iv = shadow_intervals(&mut |t| in_cylindrical_shadow(&pos(t), &sun), 0.0, period, 10.0);
            let dur: f64 = iv.iter().map(|(a, b)| b - a).sum();
            let f = cylindrical_eclipse_fraction(r, b);
            assert!(
                (dur - f * period).abs() < 0.01,
                "β {beta_deg}: {dur} vs {}",
                f * period
            );
            assert!((beta_angle_rad(0.0, 0.0, &sun) - b).abs() < 1e-12);
        }
    }

    #[test]
    fn no_eclipse_cap_exceeds_the_longest_possible_eclipse() {
        // At β = 0 the eclipse is its longest, 2 asin(R/r)/2π of the orbit (cylindrical shadow), so
        // no orbit's cap can exceed u_min + (u_max − u_min) · that fraction, whatever the season.
        let a = R_EARTH_M + 440e3;
        let period = TAU * (a.powi(3) / MU_EARTH_M3_S2).sqrt();
        let s = EclipseCapSettings {
            e: 0.0,
            i_rad: 51.5_f64.to_radians(),
            period_s: period,
            margin_s: 30.0,
            min_dwell_s: 120.0,
            u_min: 0.2,
            u_max: 1.0,
        };
        let start = Epoch::parse("2027-01-04T00:00:00Z").unwrap();
        let caps = eclipse_u_caps(
            &[(
                CappedOrbit {
                    a_m: a,
                    raan_rad: 0.0,
                },
                DragProfile::uniform(),
            )],
            &start,
            2000,
            &s,
        );
        let ceiling = 0.2 + 0.8 * (R_EARTH_M / a).asin() / PI;
        assert_eq!(caps[0].len(), 2000);
        assert!(caps[0].iter().all(|u| *u <= ceiling && *u >= 0.2));
        // Over four months the node sweeps the Sun through β = ±60°: some orbits are capped near
        // the ceiling, and at high β some lose their eclipse (cap u_min) or nearly so.
        assert!(caps[0].iter().any(|u| *u > ceiling - 0.02));
        assert!(caps[0].iter().any(|u| *u < 0.3));
    }
}
