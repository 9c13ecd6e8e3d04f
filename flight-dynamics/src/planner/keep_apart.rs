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

use super::{CrossingGate, FormationProblem, PairSeparation, Plan, PlanError, PlannerSettings, ThetaBound};

/// Rounds of bounds before giving up (each round can only add a wall a pair did not have).
const MAX_ROUNDS: usize = 4;

/// Solve `problem` with `once`, bounding pairs short of the places they pass without need until
/// no pair comes closer than the minimum. A problem that carries bounds from the plan before it
/// (`FormationProblem::with_separation_bounds`) starts from them; if no plan from where the pairs
/// are now keeps them, it is planned afresh from none (the plan's `separation_bounds` then lack
/// them, which is how a caller tells).
pub(super) fn solve(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    once: impl Fn(&FormationProblem, &PlannerSettings) -> Result<Plan, PlanError>,
) -> Result<Plan, PlanError> {
    if !settings.keep_apart || settings.min_separation_m <= 0.0 {
        return once(problem, settings);
    }
    match rounds(problem, settings, &once) {
        // Out of time: a fresh plan would be too.
        Err(e) if e.status() == Some("max_time") => Err(e),
        Err(_) if !problem.theta_bounds().is_empty() => {
            rounds(&problem.without_theta_bounds(), settings, &once)
        }
        other => other,
    }
}

/// Whether a solve failed because its constraints leave no plan (rather than for numbers).
fn leaves_no_plan(e: &PlanError) -> bool {
    match e {
        PlanError::SolverFailed { status, .. } => status.contains("infeasible"),
        PlanError::NoArrival { .. } => true,
        _ => false,
    }
}

fn rounds(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    once: &impl Fn(&FormationProblem, &PlannerSettings) -> Result<Plan, PlanError>,
) -> Result<Plan, PlanError> {
    let mut best = None;
    match rounds_from(problem, settings, once, &mut best) {
        // The last plan solved, its closer pairs flagged.
        Err(e @ PlanError::TooClose { .. }) if settings.keep_apart_best_effort => best.ok_or(e),
        other => other,
    }
}

fn rounds_from(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    once: &impl Fn(&FormationProblem, &PlannerSettings) -> Result<Plan, PlanError>,
    best: &mut Option<Plan>,
) -> Result<Plan, PlanError> {
    let mut plan = once(problem, settings)?;
    *best = Some(plan.clone());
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
        let (mut walls, mut gates) = (Vec::new(), Vec::new());
        for s in &close {
            let (wall, gate) = match fix(&current, settings, &plan, s)? {
                Fix::Wall(w) => (Some(w), None),
                Fix::Gate(g) => (None, Some(g)),
                Fix::Depart(g, w) => (Some(w), Some(g)),
            };
            if let Some(gate) = gate {
                let same = |g: &CrossingGate| {
                    g.a == gate.a && g.b == gate.b && (g.theta_after_rad - gate.theta_after_rad).abs() < 1e-9
                };
                if current.crossing_gates().iter().any(same) || gates.iter().any(same) {
                    return Err(too_close(s, settings, "holding their passage fast did not keep them apart: widen da_min_km / da_max_km, or change the targets".into()));
                }
                gates.push(gate);
            } else if let Some(wall) = wall
                && (current.theta_bounds_imply(&wall) || walls.iter().any(|w: &ThetaBound| w.implies(&wall)))
            {
                return Err(too_close(s, settings, "the bound that should keep them apart did not: lower min_separation_km or change the targets".into()));
            }
            walls.extend(wall);
        }
        current = current.with_theta_bounds(&walls).with_crossing_gates(&gates);
        let worst = close
            .iter()
            .copied()
            .min_by(|x, y| x.min_separation_m.total_cmp(&y.min_separation_m))
            .unwrap_or(close[0]);
        // Only a plan the bounds leave no room for is theirs to refuse; a solve that failed
        // for its numbers says so itself.
        plan = once(&current, settings).map_err(|e| {
            if leaves_no_plan(&e) {
                too_close(
                    &worst,
                    settings,
                    format!(
                        "keeping them apart leaves no plan ({e}): change the targets or lengthen the horizon"
                    ),
                )
            } else {
                e
            }
        })?;
        *best = Some(plan.clone());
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

/// How a close approach is kept apart.
enum Fix {
    /// A place the pair has no need to pass: held short of it.
    Wall(ThetaBound),
    /// A crossing its targets need: passed at speed.
    Gate(CrossingGate),
    /// A pair that starts at the same place: leaves it at speed and is held out of it.
    Depart(CrossingGate, ThetaBound),
}

/// Nodes either side of a needed crossing over which it is held fast: at |Δa| = 1 km the pair
/// crosses the zone of a 1 km minimum (twice its chord, 2.9e-4 rad at 440 km) in 0.2 orbits, so
/// 2 orbits either side leave the plan room to time it.
const GATE_HALF_WIDTH_NODES: usize = 2;

/// The bound on the pair's Δθ that keeps its along-track angle short of the multiple of 2π at
/// approach `s`, the gate that holds a crossing its targets need fast, or why there is neither.
fn fix(
    problem: &FormationProblem,
    settings: &PlannerSettings,
    plan: &Plan,
    s: &PairSeparation,
) -> Result<Fix, PlanError> {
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
    // Their eccentricity vectors differ by ε = a|Δe|: about the mean separations they move ±ε
    // radially and ±2ε along the track over an orbit (`separation`). The angle along the track
    // whose chord is the minimum separation and 2ε: held that far short of a place, they stay
    // the minimum apart along the track whatever the orbit's phase.
    let ecc = s.eccentricity_m;
    let sma = r.orbit.semi_major_axis_m();
    let delta = 2.0
        * ((settings.min_separation_m + 2.0 * ecc) / (2.0 * sma))
            .min(1.0)
            .asin();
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
    // A place within the minimum of the start or the target is theirs, not one to pass.
    let needed = (psi0.min(psi_star) < multiple)
        && (multiple < psi0.max(psi_star))
        && (multiple - psi0).abs() >= delta
        && (multiple - psi_star).abs() >= delta;
    let (a, b) = (s.a, s.b);
    let up = psi_star > psi0;
    let last = problem.steps_orbits().len().saturating_sub(1);
    // The Δa that keeps them the minimum apart radially at a crossing whatever the phase.
    let d = settings.min_separation_m + ecc;
    // The sign of relative Δa that moves ψ towards the target (Δθ' = k1 Δa), and the most Δa
    // the bounds give the pair that way: a gate asks for at least the minimum of it.
    let k1_sign = r.coefficients.k1_rad_per_m_s.signum();
    let da_sign = if up { k1_sign } else { -k1_sign };
    let room = if a != 1 {
        r.da_max_m - r.da_min_m
    } else if da_sign > 0.0 {
        r.da_max_m
    } else {
        -r.da_min_m
    };
    let gate = |from_node: usize, to_node: usize, before: f64, after: f64| CrossingGate {
        a,
        b,
        from_node,
        to_node,
        rising: up,
        theta_before_rad: before,
        theta_after_rad: theta_at(after),
        da_sign,
        da_min_m: d,
    };
    let no_room = |what: &str| {
        too_close(
            s,
            settings,
            format!(
                "{what}, and the Δa bounds do not let them do it that far apart: widen da_min_km / da_max_km, or change the targets"
            ),
        )
    };
    if needed {
        // Passed within a window about where the plan passes it, at least the minimum of Δa
        // apart throughout.
        let node = s.at_orbits.floor() as usize;
        let from = node.saturating_sub(GATE_HALF_WIDTH_NODES).max(1);
        let to = (node + 1 + GATE_HALF_WIDTH_NODES).min(last);
        if from >= to {
            return Err(too_close(
                s,
                settings,
                "their targets need them to pass each other there, too soon to pass it faster: widen da_min_km / da_max_km, or change the targets".into(),
            ));
        }
        let (before, after) = if up {
            (multiple - delta, multiple + delta)
        } else {
            (multiple + delta, multiple - delta)
        };
        if room < d {
            return Err(no_room("their targets need them to pass each other there"));
        }
        return Ok(Fix::Gate(gate(from, to, theta_at(before), after)));
    }
    let bound_from = |at: f64, keep_above: bool, from_node: usize| {
        let theta = theta_at(at);
        if keep_above {
            ThetaBound {
                a,
                b,
                lower_rad: theta,
                upper_rad: f64::INFINITY,
                from_node,
            }
        } else {
            ThetaBound {
                a,
                b,
                lower_rad: f64::NEG_INFINITY,
                upper_rad: theta,
                from_node,
            }
        }
    };
    let bound = |at: f64, keep_above: bool| bound_from(at, keep_above, 1);
    // Started within the minimum of that place (deployed together, say) and came back to it
    // before leaving it along the track: it leaves at speed, as soon as it can build the Δa
    // (from where the plan first parts them), and is held out from then on.
    if (multiple - psi0).abs() < delta {
        let rel = |rows: &[Vec<f64>], k: usize| {
            let of = |p: usize| if p == 1 { 0.0 } else { rows[p - 2][k] };
            of(b) - of(a)
        };
        if room < d {
            return Err(no_room(
                "they start within the minimum of each other and must part",
            ));
        }
        let c = &r.coefficients;
        let ramp = (c.k3_m_per_s * c.period_s * (r.u_max - r.u_min)).abs();
        let build = ((d + rel(&plan.da_m, 0).abs()) / ramp).ceil() as usize + 1;
        let parted = (1..plan.node_orbits.len()).find(|&k| {
            rel(&plan.da_m, k).abs() >= d || (psi(rel(&plan.dtheta_rad, k)) - multiple).abs() >= delta
        });
        let from = parted.map(|k| k.max(build));
        let Some(from) = from.filter(|&k| k + GATE_HALF_WIDTH_NODES <= last) else {
            return Err(too_close(
                s,
                settings,
                "they start within the minimum of each other and the plan cannot take them out of it in time: lengthen the horizon or change the targets".into(),
            ));
        };
        let to = from + GATE_HALF_WIDTH_NODES;
        let edge = if up { multiple + delta } else { multiple - delta };
        let no_before = if up { f64::INFINITY } else { f64::NEG_INFINITY };
        return Ok(Fix::Depart(
            gate(from, to, no_before, edge),
            bound_from(edge, up, to),
        ));
    }
    // Behind the start: the pair went the wrong way first and came back: held short of the
    // place.
    if (multiple - psi0) * (psi_star - psi0) <= 0.0 {
        return Ok(Fix::Wall(if up {
            bound(multiple + delta, true)
        } else {
            bound(multiple - delta, false)
        }));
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
    Ok(Fix::Wall(if up {
        bound(multiple - delta, false)
    } else {
        bound(multiple + delta, true)
    }))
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
