//! Closest approaches in the truth: how near propagated satellites (the closed loop's, the twin's)
//! actually came to each other.
//!
//! The planner predicts each pair's separation from the mean dynamics (a bound below the true
//! one, `flight_dynamics::planner::separation`); this watch measures it on the propagated states
//! themselves, so a run says whether pairs were kept apart in the sky, not only in the plans.
//!
//! A pair is sampled finely only while it is near along the track: the angle of b ahead of a in
//! a's orbital plane, times a's radius, within `SCREEN_M` plus what the two can drift apart in a
//! step (from their osculating semi-major axes, 1.5 n Δa/a). Elsewhere the two are hundreds of
//! kilometres apart whatever the cross-track and radial terms do. Near, the states are taken every
//! `SAMPLE_S` and the closest approach within each interval from the relative motion, which is
//! nearly straight over it (the differential gravity of a pair d apart bends it by at most
//! 3n² d t²/2, the radial gravity gradient: 1.7e-3 of d over 30 s at 440 km, under 2 m at a
//! kilometre).

use nalgebra::Vector3;
use serde::Serialize;

use crate::constants::MU_EARTH_M3_S2;
use crate::elements::{CartesianState, KeplerianElements};

/// Along-track distance within which a pair is sampled finely [m].
pub const SCREEN_M: f64 = 150_000.0;
/// The fine sampling interval [s].
pub const SAMPLE_S: f64 = 30.0;

/// A pair's closest approach in the truth.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClosestApproach {
    /// The satellites, 1-based in the fleet's order (1 the chief), `a < b`.
    pub a: usize,
    /// The other.
    pub b: usize,
    /// When the pair was first farther apart than the formation's minimum separation [days]
    /// (0 if it started so); `None` while it has not parted.
    pub parted_days: Option<f64>,
    /// The least distance at a closest approach (a local minimum of the distance) after the pair
    /// parted, and where it was; `None` if it came back to none.
    pub least: Option<Encounter>,
}

/// One closest approach.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Encounter {
    /// Distance [m].
    pub distance_m: f64,
    /// When [days since the start].
    pub at_days: f64,
    /// b − a in a's radial, along-track and cross-track directions [m].
    pub radial_m: f64,
    /// Along-track part.
    pub along_track_m: f64,
    /// Cross-track part.
    pub cross_track_m: f64,
    /// Δa then (osculating, vis-viva; the short-periodic terms of two satellites this near are
    /// nearly the same and cancel) [m].
    pub da_m: f64,
    /// a |Δe| then, of the inertial eccentricity vectors (osculating, as Δa) [m]: radially the pair
    /// is |Δa| ± a |Δe| apart over an orbit, not |Δa|. At the same place this is the difference
    /// the radii feel; the planner's ε compares perigees from each one's own node instead
    /// (`flight_dynamics::relative::relative_eccentricity_m`).
    pub de_m: f64,
}

/// The watch over every pair.
#[derive(Debug, Clone)]
pub struct ApproachWatch {
    /// The formation's minimum separation [m]: a pair counts as parted beyond it.
    min_separation_m: f64,
    pairs: Vec<ClosestApproach>,
}

/// a's radial, along-track and cross-track unit vectors.
fn hill(s: &CartesianState) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let r = s.r_m.normalize();
    let n = s.r_m.cross(&s.v_m_s).normalize();
    (r, n.cross(&r), n)
}

/// The osculating eccentricity vector (inertial).
fn e_vector(s: &CartesianState) -> Vector3<f64> {
    let (r, v) = (&s.r_m, &s.v_m_s);
    (r * (v.norm_squared() - MU_EARTH_M3_S2 / r.norm()) - v * r.dot(v)) / MU_EARTH_M3_S2
}

impl ApproachWatch {
    /// A watch over the pairs of `n` satellites, `min_separation_m` the formation's minimum.
    #[must_use]
    pub fn new(n: usize, min_separation_m: f64) -> Self {
        let mut pairs = Vec::new();
        for a in 1..=n {
            for b in a + 1..=n {
                pairs.push(ClosestApproach {
                    a,
                    b,
                    parted_days: None,
                    least: None,
                });
            }
        }
        Self {
            min_separation_m,
            pairs,
        }
    }

    /// Every pair's closest approach so far.
    #[must_use]
    pub fn pairs(&self) -> &[ClosestApproach] {
        &self.pairs
    }

    /// The pairs (indices into `pairs`) that may come near within the next `step_s` from
    /// `states` (the fleet's, in order); the others are marked parted at `t_s`.
    pub fn screen(&mut self, t_s: f64, states: &[CartesianState], step_s: f64) -> Vec<usize> {
        let mut near = Vec::new();
        for (i, p) in self.pairs.iter_mut().enumerate() {
            let (sa, sb) = (&states[p.a - 1], &states[p.b - 1]);
            let (r, t, _) = hill(sa);
            let ahead = sb.r_m.dot(&t).atan2(sb.r_m.dot(&r));
            let radius = sa.r_m.norm();
            let (a, b) = (
                KeplerianElements::from_cartesian(sa).a_m,
                KeplerianElements::from_cartesian(sb).a_m,
            );
            let n = (MU_EARTH_M3_S2 / a.powi(3)).sqrt();
            let drift = 1.5 * n * (b - a).abs() * step_s;
            if ahead.abs() * radius < SCREEN_M + drift {
                near.push(i);
            } else if p.parted_days.is_none() {
                p.parted_days = Some(t_s / 86_400.0);
            }
        }
        near
    }

    /// The pairs `near` over [t_s, t_s + dt_s], the fleet at `states` at t_s: each pair's
    /// closest approach in the interval, from its relative motion.
    pub fn observe(&mut self, t_s: f64, dt_s: f64, states: &[CartesianState], near: &[usize]) {
        for &i in near {
            let p = &mut self.pairs[i];
            let (sa, sb) = (&states[p.a - 1], &states[p.b - 1]);
            let dr = sb.r_m - sa.r_m;
            let dv = sb.v_m_s - sa.v_m_s;
            let dist = dr.norm();
            if p.parted_days.is_none() {
                if dist > self.min_separation_m {
                    p.parted_days = Some(t_s / 86_400.0);
                }
                continue;
            }
            // The closest point of the straight relative motion; a local minimum of the distance
            // only if it falls inside the interval (at its start the pair is receding).
            let vv = dv.norm_squared();
            if vv <= 0.0 {
                continue;
            }
            let tau = -dr.dot(&dv) / vv;
            if !(tau > 0.0 && tau < dt_s) {
                continue;
            }
            let rel = dr + dv * tau;
            let d = rel.norm();
            if p.least.is_none_or(|e| d < e.distance_m) {
                let (r, t, n) = hill(sa);
                let (aa, ab) = (
                    KeplerianElements::from_cartesian(sa).a_m,
                    KeplerianElements::from_cartesian(sb).a_m,
                );
                p.least = Some(Encounter {
                    distance_m: d,
                    at_days: (t_s + tau) / 86_400.0,
                    radial_m: rel.dot(&r),
                    along_track_m: rel.dot(&t),
                    cross_track_m: rel.dot(&n),
                    da_m: ab - aa,
                    de_m: aa * (e_vector(sb) - e_vector(sa)).norm(),
                });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circular(radius_m: f64, phase_rad: f64, raan_rad: f64, inc_rad: f64) -> CartesianState {
        KeplerianElements {
            a_m: radius_m,
            e: 0.0,
            i_rad: inc_rad,
            raan_rad,
            argp_rad: 0.0,
            true_anomaly_rad: phase_rad,
        }
        .to_cartesian()
    }

    #[test]
    fn val_two_satellites_on_crossing_planes_are_found_where_they_pass() {
        // Two circular orbits of equal radius and inclination, nodes 0.5° apart, the second
        // phased so that both pass the planes' crossing (near u = 90°) about a second apart.
        let radius: f64 = 6_818_137.0;
        let inc = 51.5f64.to_radians();
        let dom = 0.5f64.to_radians();
        let n = (MU_EARTH_M3_S2 / radius.powi(3)).sqrt();
        // Along-track, b is a(Δθ + ΔΩ cos i) ahead (separation.rs): zero at Δθ = −ΔΩ cos i,
        // then `lag_s` behind that.
        let lag_s = 0.15;
        let phase_b = -dom * inc.cos() - n * lag_s;
        let at = |t: f64| {
            (
                circular(radius, n * t, -dom / 2.0, inc),
                circular(radius, n * t + phase_b, dom / 2.0, inc),
            )
        };
        let dist = |t: f64| {
            let (a, b) = at(t);
            (b.r_m - a.r_m).norm()
        };
        // Independent reference: the exact two-body distance, scanned every 0.5 s over half an
        // orbit and its least value refined by golden-section search (to 1e-6 s).
        let period = std::f64::consts::TAU / n;
        let mut t_best = 0.0;
        let mut t = 0.0;
        while t < period / 2.0 {
            if dist(t) < dist(t_best) {
                t_best = t;
            }
            t += 0.5;
        }
        let (mut lo, mut hi) = (t_best - 0.5, t_best + 0.5);
        let g = 0.5 * (5f64.sqrt() - 1.0);
        while hi - lo > 1e-6 {
            let (c, d) = (hi - g * (hi - lo), lo + g * (hi - lo));
            if dist(c) < dist(d) {
                hi = d;
            } else {
                lo = c;
            }
        }
        let (t_ref, d_ref) = (0.5 * (lo + hi), dist(0.5 * (lo + hi)));
        assert!(
            d_ref > 100.0 && d_ref < 5_000.0,
            "a near pass: {d_ref} m at {t_ref} s"
        );

        let mut watch = ApproachWatch::new(2, 1_000.0);
        let (a0, b0) = at(0.0);
        let near = watch.screen(0.0, &[a0, b0], 3_600.0);
        assert_eq!(near, vec![0]);
        let mut t = 0.0;
        while t < period / 2.0 {
            let (a, b) = at(t);
            watch.observe(t, SAMPLE_S, &[a, b], &near);
            t += SAMPLE_S;
        }
        assert!(watch.pairs()[0].parted_days == Some(0.0));
        let e = watch.pairs()[0].least.expect("an approach");
        // The straight relative motion over 30 s: within 1% and 1 s of the exact pass.
        assert!(
            (e.distance_m - d_ref).abs() < 0.01 * d_ref,
            "{} m against {d_ref} m",
            e.distance_m
        );
        assert!(
            (e.at_days * 86_400.0 - t_ref).abs() < 1.0,
            "{e:?} against {t_ref} s"
        );
    }

    #[test]
    fn pairs_far_along_the_track_are_not_sampled_and_count_as_parted() {
        let radius: f64 = 6_818_137.0;
        let a = circular(radius, 0.0, 0.0, 1.0);
        let b = circular(radius, 0.1, 0.0, 1.0);
        let mut watch = ApproachWatch::new(2, 1_000.0);
        // 0.1 rad ahead is 682 km: not near.
        assert!(watch.screen(3_600.0, &[a, b], 3_600.0).is_empty());
        assert_eq!(watch.pairs()[0].parted_days, Some(1.0 / 24.0));
        assert!(watch.pairs()[0].least.is_none());
    }
}
