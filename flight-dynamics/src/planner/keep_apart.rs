//! Keeping satellites apart (`PlannerSettings::min_separation_m`).
//!
//! Two satellites come close where their along-track angle ψ = Δθ + ΔΩ cos i passes a multiple
//! of 2π (`separation`). Because ΔΩ and Δθ integrate the same Δa (ΔΩ̇ = k2 Δa, Δθ̇ = k1 Δa, and the
//! zero-order hold keeps the ratio), ΔΩ − ΔΩ₀ = k4 (Δθ − Δθ₀) exactly, so ψ is an affine function
//! of the pair's Δθ alone: a wall on ψ is a bound on Δθ, convex and exact.
//!
//! A pair has to pass the multiples of 2π between its start and its target; any other it passes
//! is an overshoot (the L1 optimum lets a member run past its slot and drift back through a
//! neighbour's place, on the paper's scenarios at |Δa| ≈ 170–800 m) or a return (two members
//! deployed together, one drifting behind the other first and then passing it). For every close
//! approach at a multiple beyond the target the plan is solved again with ψ held short of that
//! multiple by the chord of the minimum separation; at the multiple the pair started from, with
//! ψ held on the target's side of its start. A close approach at a multiple the targets require, or a
//! target itself within the minimum of that multiple, cannot be kept apart this way: refused,
//! with the pair, the orbit and what to change.

use std::f64::consts::TAU;

use super::{FormationProblem, PairSeparation, Plan, PlanError, PlannerSettings, ThetaBound};

/// Rounds of bounds before giving up (each round can only add a wall a pair did not have).
const MAX_ROUNDS: usize = 4;

/// Solve `problem` with `once`, bounding pairs short of the places they pass without need until
/// no pair comes closer than the minimum.
pub(super) fn solve(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    once: impl Fn(&FormationProblem, &PlannerSettings) -> Result<Plan, PlanError>,
) -> Result<Plan, PlanError> {
    let mut plan = once(problem, settings)?;
    if !settings.keep_apart || settings.min_separation_m <= 0.0 {
        return Ok(plan);
    }
    let mut current = problem.clone();
    for _ in 0..MAX_ROUNDS {
        let close: Vec<PairSeparation> = plan
            .separations
            .iter()
            .copied()
            .filter(|s| s.below_minimum)
            .collect();
        if close.is_empty() {
            return Ok(plan);
        }
        let mut walls = Vec::new();
        for s in &close {
            let wall = wall(&current, settings, s)?;
            if current.theta_bounds().contains(&wall) || walls.contains(&wall) {
                return Err(too_close(s, settings, "the bound that should keep them apart did not: lower min_separation_km or change the targets".into()));
            }
            walls.push(wall);
        }
        current = current.with_theta_bounds(&walls);
        let worst = close
            .iter()
            .copied()
            .min_by(|x, y| x.min_separation_m.total_cmp(&y.min_separation_m))
            .unwrap_or(close[0]);
        plan = once(&current, settings).map_err(|e| {
            too_close(
                &worst,
                settings,
                format!(
                    "keeping them apart leaves no plan ({e}): change the targets or lengthen the horizon"
                ),
            )
        })?;
    }
    match plan.separations.iter().find(|s| s.below_minimum) {
        None => Ok(plan),
        Some(s) => Err(too_close(
            s,
            settings,
            format!("{MAX_ROUNDS} rounds of bounds did not keep every pair apart: change the targets"),
        )),
    }
}

/// The bound on the pair's Δθ that keeps its along-track angle short of the multiple of 2π at
/// approach `s`, or why there is none.
fn wall(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    s: &PairSeparation,
) -> Result<ThetaBound, PlanError> {
    let r = problem.request();
    let (k4, cos_i) = (r.coefficients.k4, r.orbit.inclination_rad().cos());
    // The pair's relative start and target (the chief is all zeros).
    let of = |p: usize| {
        if p == 1 {
            (0.0, 0.0, 0.0)
        } else {
            let (x0, t) = (&r.initial[p - 2], &r.targets[p - 2]);
            (x0.dtheta_rad, x0.draan_rad, t.unwrapped_rad())
        }
    };
    let ((ta, oa, sa), (tb, ob, sb)) = (of(s.a), of(s.b));
    let (theta0, draan0, star) = (tb - ta, ob - oa, sb - sa);
    let psi = |theta: f64| theta + (draan0 + k4 * (theta - theta0)) * cos_i;
    let theta_at = |psi: f64| (psi - (draan0 - k4 * theta0) * cos_i) / (1.0 + k4 * cos_i);
    let (psi0, psi_star) = (psi(theta0), psi(star));
    let multiple = TAU * (s.along_track_rad / TAU).round();
    // The angle along the track whose chord is the minimum separation.
    let sma = r.orbit.semi_major_axis_m();
    let delta = 2.0 * (settings.min_separation_m / (2.0 * sma)).min(1.0).asin();
    #[allow(clippy::float_cmp)]
    if psi_star == psi0 {
        return Err(too_close(
            s,
            settings,
            "they start and end at the same place along the track: change the targets".into(),
        ));
    }
    // A pair the plan never separates has no approach to bound: it travels together.
    if !s.separates {
        return Err(too_close(
            s,
            settings,
            "they never get farther apart than that: the plan keeps them together throughout (their targets are out of its reach): lengthen the horizon or change the targets".into(),
        ));
    }
    let needed = (psi0.min(psi_star) < multiple) && (multiple < psi0.max(psi_star));
    if needed {
        return Err(too_close(
            s,
            settings,
            "their targets need them to pass each other there, at the Δa the drift runs at: widen da_min_km / da_max_km, or change the targets".into(),
        ));
    }
    let (a, b) = (s.a, s.b);
    let up = psi_star > psi0;
    let bound = |at: f64, keep_above: bool| {
        let theta = theta_at(at);
        if keep_above {
            ThetaBound {
                a,
                b,
                lower: theta,
                upper: f64::INFINITY,
            }
        } else {
            ThetaBound {
                a,
                b,
                lower: f64::NEG_INFINITY,
                upper: theta,
            }
        }
    };
    // Behind the start (or at it): the pair went the wrong way first and came back. Started
    // within the minimum of that place, it is held from going back behind its start at all;
    // otherwise short of the place.
    if (multiple - psi0) * (psi_star - psi0) <= 0.0 {
        return Ok(if (multiple - psi0).abs() < delta {
            bound(psi0, up)
        } else if up {
            bound(multiple + delta, true)
        } else {
            bound(multiple - delta, false)
        });
    }
    // Beyond the target: an overshoot, held short of the place.
    if (multiple - psi_star).abs() < delta {
        return Err(too_close(
            s,
            settings,
            "their target slots are within the minimum of each other along the track: change the targets"
                .into(),
        ));
    }
    Ok(if up {
        bound(multiple - delta, false)
    } else {
        bound(multiple + delta, true)
    })
}

fn too_close(s: &PairSeparation, settings: &PlannerSettings, why: String) -> PlanError {
    PlanError::TooClose {
        a: s.a,
        b: s.b,
        orbit: s.at_orbits,
        separation_km: s.min_separation_m / 1e3,
        da_km: s.da_m / 1e3,
        minimum_km: settings.min_separation_m / 1e3,
        why,
    }
}
