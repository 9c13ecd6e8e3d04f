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
        }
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
}
