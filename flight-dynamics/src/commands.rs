//! From planned drag ratios to attitude commands: eclipse windows (cylindrical shadow) and the
//! quantization of each orbit's u into a HIGH_DRAG duty placed where the operator wants it.
//!
//! The satellite has two configurations, so an orbit's u becomes a HIGH_DRAG fraction
//! f = (u − u_min)/(u_max − u_min) of the orbit, LOW_DRAG the rest; the integrated drag area over the
//! orbit then equals u · A_high (A_low = u_min A_high, u_max = 1).

use serde::Serialize;

use crate::constants::R_EARTH_M;
use crate::propagator::AttitudeMode;

/// Is a satellite at `r_m` in the Earth's cylindrical shadow, the Sun along the unit vector
/// `sun_dir`? (Cylindrical model: the shadow is the half-cylinder of radius R_E behind the Earth;
/// the conical umbra/penumbra differ by under 10 s per pass at LEO.)
#[must_use]
pub fn in_cylindrical_shadow(r_m: &[f64; 3], sun_dir: &[f64; 3]) -> bool {
    let along = r_m[0] * sun_dir[0] + r_m[1] * sun_dir[1] + r_m[2] * sun_dir[2];
    if along >= 0.0 {
        return false;
    }
    let perp2 = r_m[0].powi(2) + r_m[1].powi(2) + r_m[2].powi(2) - along * along;
    perp2 < R_EARTH_M * R_EARTH_M
}

/// Shadow intervals [start, end] (seconds) of a trajectory sampled by `position_at(t)` over
/// [t0, t1], found by stepping `step_s` and bisecting each crossing to 1 ms.
pub fn shadow_intervals(
    position_at: &mut dyn FnMut(f64) -> [f64; 3],
    sun_dir: &[f64; 3],
    t0: f64,
    t1: f64,
    step_s: f64,
) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut inside = in_cylindrical_shadow(&position_at(t0), sun_dir);
    let mut start = if inside { Some(t0) } else { None };
    let mut t = t0;
    while t < t1 {
        let tn = (t + step_s).min(t1);
        let now = in_cylindrical_shadow(&position_at(tn), sun_dir);
        if now != inside {
            let (mut lo, mut hi) = (t, tn);
            while hi - lo > 1e-3 {
                let mid = 0.5 * (lo + hi);
                if in_cylindrical_shadow(&position_at(mid), sun_dir) == inside {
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

/// One time-tagged attitude command.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Command {
    /// Time [s] (the caller's time origin).
    pub t_s: f64,
    /// Attitude from then on.
    pub mode: AttitudeMode,
}

/// Place a HIGH_DRAG window of `duty` × `period_s` centred on `center_s` inside the orbit
/// [`start_s`, `start_s` + `period_s`) (clipped to it, shifted to fit), returning its (on, off)
/// times, or `None` for a zero duty. A duty of 1 is the whole orbit.
#[must_use]
pub fn high_drag_window(start_s: f64, period_s: f64, duty: f64, center_s: f64) -> Option<(f64, f64)> {
    let d = duty.clamp(0.0, 1.0) * period_s;
    if d <= 0.0 {
        return None;
    }
    let end = start_s + period_s;
    let mut on = center_s - 0.5 * d;
    on = on.clamp(start_s, end - d);
    Some((on, on + d))
}

/// The duty fraction of u.
#[must_use]
pub fn duty_of(u: f64, u_min: f64, u_max: f64) -> f64 {
    ((u - u_min) / (u_max - u_min)).clamp(0.0, 1.0)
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
        let period = std::f64::consts::TAU / n;
        let mut pos = |t: f64| [r * (n * t).cos(), r * (n * t).sin(), 0.0];
        let sun = [1.0, 0.0, 0.0];
        let iv = shadow_intervals(&mut pos, &sun, 0.0, period, 30.0);
        assert_eq!(iv.len(), 1);
        let dur = iv[0].1 - iv[0].0;
        let expected = 2.0 * (R_EARTH_M / r).asin() / n;
        assert!((dur - expected).abs() < 0.01, "{dur} vs {expected}");
        // Centred on the anti-solar point (φ = π, t = T/2).
        assert!((0.5 * (iv[0].0 + iv[0].1) - period / 2.0).abs() < 0.01);
    }

    #[test]
    fn a_high_sun_orbit_has_no_eclipse() {
        // β = 90°: the orbit plane faces the Sun; r ⊥ sun everywhere, never behind the Earth.
        let r = R_EARTH_M + 600e3;
        let mut pos = |t: f64| [r * (t * 1e-3).cos(), r * (t * 1e-3).sin(), 0.0];
        assert!(shadow_intervals(&mut pos, &[0.0, 0.0, 1.0], 0.0, 7000.0, 30.0).is_empty());
    }

    #[test]
    fn the_window_integrates_to_the_planned_drag() {
        // Duty f of the orbit in HIGH_DRAG (area 1) and the rest in LOW_DRAG (area u_min): mean area u.
        for u in [0.2, 0.35, 0.6, 1.0] {
            let f = duty_of(u, 0.2, 1.0);
            let w = high_drag_window(1000.0, 5600.0, f, 1000.0 + 4000.0);
            let high = w.map_or(0.0, |(a, b)| b - a);
            let mean = (high * 1.0 + (5600.0 - high) * 0.2) / 5600.0;
            assert!((mean - u).abs() < 1e-12, "{u}: {mean}");
            if let Some((a, b)) = w {
                assert!(a >= 1000.0 && b <= 6600.0 + 1e-9);
            }
        }
        assert_eq!(high_drag_window(0.0, 100.0, 0.0, 50.0), None);
    }
}
