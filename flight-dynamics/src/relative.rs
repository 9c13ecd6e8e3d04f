//! A member's mean state relative to its chief's: Δθ (unwrapped to the relative revolution it is
//! on), ΔΩ, Δa and the spherical distance between them.

use std::f64::consts::{PI, TAU};

use serde::Serialize;

use crate::mean_elements::MeanElements;
use crate::planner::central_angle_rad;

/// Wrap an angle to (−π, π].
#[must_use]
pub fn wrap_pi(x: f64) -> f64 {
    let y = x.rem_euclid(TAU);
    if y > PI { y - TAU } else { y }
}

/// A member relative to the chief, both at one epoch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RelativeMeanState {
    /// Δθ unwrapped [rad]: the whole relative revolutions ℓ included.
    pub dtheta_rad: f64,
    /// Δθ wrapped to (−π, π] [rad].
    pub dtheta_wrapped_rad: f64,
    /// ΔΩ wrapped to (−π, π] [rad].
    pub draan_rad: f64,
    /// Δa [m].
    pub da_m: f64,
    /// Central angle between the two, times the chief's mean a [m].
    pub distance_m: f64,
    /// The relative eccentricity vector times the chief's mean a, a (e_m − e_c) with e = e (cos ω,
    /// sin ω) [m]: over an orbit the two are |Δa| ± a|Δe| apart radially and ±2a|Δe| along the
    /// track about their mean separations (the linearized relative motion of near-circular orbits,
    /// e.g. D'Amico, Autonomous Formation Flying in Low Earth Orbit, 2010, §2.2). Where either
    /// argument of perigee is unknown (tracking stored before it was recorded), the largest it
    /// can be, a (e_c + e_m), along the first axis.
    pub de_m: [f64; 2],
    /// The member's own mean eccentricity vector times the chief's mean a, a e_m (cos ω_m,
    /// sin ω_m) [m]; `None` where either argument of perigee is unknown (then `de_m` is the
    /// worst case and the phase unknown).
    pub e_m: Option<[f64; 2]>,
    /// Δi, the member's mean inclination less the chief's [rad]: with ΔΩ sin i, the relative
    /// inclination vector that sets the cross-track separation, a (Δi sin u − ΔΩ sin i cos u).
    pub di_rad: f64,
}

impl RelativeMeanState {
    /// Member `member` against chief `chief` (the same epoch), with k4 of the chief's orbit.
    ///
    /// Δθ is measured modulo 2π; the revolution count comes from the cross-track state: since
    /// deployment ΔΩ = k4 Δθ (the fundamental limit), so the revolution chosen puts Δθ nearest
    /// ΔΩ / k4. That needs |ΔΩ| known to better than |k4|·π (0.37° at 440 km / 51.5°).
    #[must_use]
    pub fn between(chief: &MeanElements, member: &MeanElements, k4: f64) -> Self {
        let draan = wrap_pi(member.raan_rad - chief.raan_rad);
        let wrapped = wrap_pi(member.theta_rad - chief.theta_rad);
        let dtheta = if k4.abs() > 1e-9 {
            wrapped + TAU * ((draan / k4 - wrapped) / TAU).round()
        } else {
            wrapped
        };
        Self {
            dtheta_rad: dtheta,
            dtheta_wrapped_rad: wrapped,
            draan_rad: draan,
            da_m: member.a_m - chief.a_m,
            distance_m: central_angle_rad(draan, wrapped, chief.i_rad) * chief.a_m,
            de_m: relative_eccentricity_m(chief, member),
            e_m: own_eccentricity_m(chief, member),
            di_rad: member.i_rad - chief.i_rad,
        }
    }
}

/// a e_m (cos ω_m, sin ω_m), the member's own eccentricity vector times the chief's a
/// (`RelativeMeanState::e_m`), where both perigees are known.
#[must_use]
pub fn own_eccentricity_m(chief: &MeanElements, member: &MeanElements) -> Option<[f64; 2]> {
    chief.argp_rad?;
    let w = member.argp_rad?;
    Some([chief.a_m * member.e * w.cos(), chief.a_m * member.e * w.sin()])
}

/// a (e_m − e_c), the relative eccentricity vector times the chief's a (`RelativeMeanState::de_m`).
#[must_use]
pub fn relative_eccentricity_m(chief: &MeanElements, member: &MeanElements) -> [f64; 2] {
    match (chief.argp_rad, member.argp_rad) {
        (Some(wc), Some(wm)) => [
            chief.a_m * (member.e * wm.cos() - chief.e * wc.cos()),
            chief.a_m * (member.e * wm.sin() - chief.e * wc.sin()),
        ],
        _ => [chief.a_m * (chief.e + member.e), 0.0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn elements(a_m: f64, raan_deg: f64, theta_deg: f64) -> MeanElements {
        MeanElements {
            a_m,
            e: 0.001,
            i_rad: 51.5_f64.to_radians(),
            raan_rad: raan_deg.to_radians().rem_euclid(TAU),
            theta_rad: theta_deg.to_radians().rem_euclid(TAU),
            argp_rad: None,
        }
    }

    #[test]
    fn val_a_member_one_revolution_on_is_found_from_its_node() {
        // k4 · 2π = −0.743° at 440 km / 51.5° (the paper): a member 5° ahead in θ whose node is
        // (1 + 5/360) · (−0.743°) off has flown one relative revolution plus 5°.
        let k4 = (-0.743_f64 / 360.0).to_radians() / 1.0_f64.to_radians();
        let chief = elements(6_818_137.0, 10.0, 350.0);
        let member = elements(6_818_037.0, 10.0 - 0.743 * (1.0 + 5.0 / 360.0), 355.0);
        let r = RelativeMeanState::between(&chief, &member, k4);
        assert!((r.dtheta_rad.to_degrees() - 365.0).abs() < 1e-9, "{r:?}");
        assert!((r.dtheta_wrapped_rad.to_degrees() - 5.0).abs() < 1e-9);
        assert!((r.da_m + 100.0).abs() < 1e-9);
        // The distance is a times the angle between the unit vectors of the chief at its node and
        // the member (x = cos Ω cos θ − sin Ω sin θ cos i, …, spherical geometry): with the node
        // 0.753° west the member is 4.569° away, not 5°.
        let (i, om, th) = (chief.i_rad, r.draan_rad, r.dtheta_wrapped_rad);
        let m = [
            om.cos() * th.cos() - om.sin() * th.sin() * i.cos(),
            om.sin() * th.cos() + om.cos() * th.sin() * i.cos(),
            th.sin() * i.sin(),
        ];
        let angle = m[0].clamp(-1.0, 1.0).acos();
        assert!((r.distance_m - chief.a_m * angle).abs() < 1e-6, "{r:?}");
        assert!((angle.to_degrees() - 4.569).abs() < 0.001);
        assert!((wrap_pi(3.0 * PI) - PI).abs() < 1e-12 && (wrap_pi(-PI) - PI).abs() < 1e-12);
    }

    #[test]
    fn the_relative_eccentricity_is_the_difference_of_the_vectors_or_at_most_their_sum() {
        // e (cos ω, sin ω): the chief's (0, 0.001), the member's (0.002, 0): a (0.002, −0.001).
        let mut chief = elements(6_818_137.0, 10.0, 0.0);
        let mut member = elements(6_818_137.0, 10.0, 0.0);
        (chief.e, chief.argp_rad) = (0.001, Some(PI / 2.0));
        (member.e, member.argp_rad) = (0.002, Some(0.0));
        let [x, y] = relative_eccentricity_m(&chief, &member);
        assert!((x - 0.002 * chief.a_m).abs() < 1e-6 && (y + 0.001 * chief.a_m).abs() < 1e-6);
        // A perigee not recorded: the largest the difference can be, a (e_c + e_m).
        member.argp_rad = None;
        let d = relative_eccentricity_m(&chief, &member);
        assert!((d[0].hypot(d[1]) - 0.003 * chief.a_m).abs() < 1e-6);
    }
}
