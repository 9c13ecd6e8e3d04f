//! `dragfleet plan SCENARIO.toml`: solve the formation LP of a scenario file and report it.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use serde::Serialize;

use flight_dynamics::ExponentialAtmosphere;
use flight_dynamics::constants::{DAYS_PER_MONTH, SECONDS_PER_DAY};
use flight_dynamics::planner::{
    FormationProblem, MinimumTime, Plan, PlanOptions, PlanRequest, PlannerSettings, SlotOutcome, Solver,
    Target, choose_slots_with, floor, minimum_time_from_s,
};

use crate::model::formation::PlanObjective;

use super::progress::{self, Progress};
use super::scenario::{Scenario, ValidScenario};
use super::{CliError, write_file};

#[derive(Debug, Args)]
pub struct PlanArgs {
    /// Scenario TOML file.
    scenario: PathBuf,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Write the planned trajectory as CSV (one row per node and satellite).
    #[arg(long, value_name = "FILE")]
    trajectory_csv: Option<PathBuf>,
    /// Write the canonical LP in free MPS.
    #[arg(long, value_name = "FILE")]
    mps: Option<PathBuf>,
    /// Print the solver's iteration log.
    #[arg(long)]
    verbose: bool,
    /// LP solver: the structured interior-point method (falls back to clarabel if it fails) or
    /// clarabel.
    #[arg(long, value_enum, default_value = "structured")]
    solver: SolverArg,
    /// What to minimize, instead of the scenario's `[planner] objective`: the paper's L1 cost, or
    /// the earliest arrival and then the least drag.
    #[arg(long, value_enum)]
    objective: Option<ObjectiveArg>,
    /// Treat the members' targets as slots to allocate: each member takes the slot that makes the
    /// maneuver end soonest (pairwise minimum times, checked by planning both orders).
    #[arg(long)]
    assign_slots: bool,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum ObjectiveArg {
    L1,
    // The name the scenario file and the API use.
    #[value(name = "min_time")]
    MinTime,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum SolverArg {
    Structured,
    Clarabel,
}

fn load_scenario(path: &Path) -> Result<ValidScenario, CliError> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        CliError::new(
            "io_error",
            format!("cannot read scenario {}: {e}", path.display()),
        )
    })?;
    Scenario::from_toml(&text)
        .and_then(|s| s.validate())
        .map_err(|e| CliError::new("invalid_input", format!("{}: {e}", path.display())))
}

/// `plan --json` output; field names are a contract for tools.
#[derive(Debug, Serialize)]
struct PlanReport {
    scenario: String,
    status: String,
    /// Which solver made the plan (`Plan::solver`).
    solver: String,
    /// What was minimized: "l1" or "min_time".
    objective_kind: &'static str,
    objective: f64,
    /// The paper's L1 cost of the plan (= objective for "l1").
    paper_cost: f64,
    /// Its drag Σ h u [orbits].
    drag_orbits: f64,
    /// A minimum-time plan's search and the paper's plan beside it.
    minimum_time: Option<MinimumTime>,
    /// The slot allocation (`--assign-slots`).
    #[serde(skip_serializing_if = "Option::is_none")]
    slots: Option<SlotReport>,
    /// The scenario's `[planner] altitude_floor_km`, if any.
    altitude_floor_km: Option<f64>,
    /// Per satellite, chief first: where its mean altitude ends and its lifetime after.
    altitudes: Vec<AltitudeReport>,
    /// The closest approach wanted [km]; `separations[].below_minimum` flags those closer.
    min_separation_km: f64,
    /// Every pair's closest predicted approach.
    separations: Vec<SeparationReport>,
    /// Pairs held short of a place along the track they had no need to pass.
    kept_apart: Vec<[String; 2]>,
    iterations: u32,
    solve_time_ms: f64,
    horizon_orbits: usize,
    n_satellites: usize,
    period_s: f64,
    maneuver_orbits: Option<usize>,
    maneuver_days: Option<f64>,
    maneuver_months: Option<f64>,
    minimum_maneuver_orbits: f64,
    pairs: Vec<PairReport>,
    max_dynamics_residual_rad: f64,
    max_dynamics_residual_m: f64,
    max_bound_violation: f64,
}

/// A pair's closest approach (`PairSeparation`), by name.
#[derive(Debug, Serialize)]
struct SeparationReport {
    a: String,
    b: String,
    min_separation_km: f64,
    at_orbit: f64,
    da_m: f64,
    crossing: bool,
    starts_together: bool,
    below_minimum: bool,
}

/// A satellite's lowest mean altitude (at the plan's end) and its lifetime after.
#[derive(Debug, Serialize)]
struct AltitudeReport {
    satellite: String,
    final_altitude_km: f64,
    /// Months (30.44 days) to re-entry (150 km) holding u_min, Vallado's static atmosphere.
    lifetime_months: f64,
    /// Its altitude floor limits the plan.
    floor_limited: bool,
}

/// `--assign-slots`: which member took which slot, and what it gained.
#[derive(Debug, Serialize)]
pub(super) struct SlotReport {
    /// "chosen" (the pairwise allocation), "given" (it is the given order, or its plan settled
    /// later than the given order's).
    taken: &'static str,
    /// Per member: its slot in the given order and the one it takes (1-based slot numbers: slot
    /// k is the k-th member's target as written).
    members: Vec<SlotMember>,
    /// Latest pairwise minimum time of the assignment taken and of the given order [orbits]
    /// (null: a member cannot reach its slot).
    bottleneck_orbits: Option<f64>,
    given_bottleneck_orbits: Option<f64>,
    /// Why the allocation could not be planned, when it could not (the given order is taken).
    unchecked: Option<String>,
    /// Where each order's plan settles [orbits].
    given_maneuver_orbits: Option<usize>,
    chosen_maneuver_orbits: Option<usize>,
    /// Orbits (and days) the plan taken settles before the given order's.
    gain_orbits: Option<i64>,
    gain_days: Option<f64>,
    /// Pairwise minimum times [orbits], member × slot (null: out of reach).
    minimum_orbits: Vec<Vec<Option<f64>>>,
}

#[derive(Debug, Serialize)]
struct SlotMember {
    satellite: String,
    given_slot: usize,
    slot: usize,
    dtheta_f_deg: f64,
    l: i64,
    minimum_orbits: Option<f64>,
}

pub(super) fn slot_report(sc: &ValidScenario, given: &[Target], o: &SlotOutcome) -> SlotReport {
    let m = &o.allocation.minimum_orbits;
    let bottleneck = o
        .assignment
        .iter()
        .enumerate()
        .map(|(j, &s)| m[j][s])
        .fold(0.0, f64::max);
    SlotReport {
        taken: if o.assignment == o.allocation.assignment && !o.allocation.is_given_order() {
            "chosen"
        } else {
            "given"
        },
        members: o
            .assignment
            .iter()
            .enumerate()
            .map(|(j, &s)| SlotMember {
                satellite: sc.names[j + 1].clone(),
                given_slot: j + 1,
                slot: s + 1,
                dtheta_f_deg: given[s].dtheta_f_rad.to_degrees(),
                l: given[s].l,
                minimum_orbits: m[j][s].is_finite().then_some(m[j][s]),
            })
            .collect(),
        bottleneck_orbits: bottleneck.is_finite().then_some(bottleneck),
        given_bottleneck_orbits: Some(o.allocation.given_bottleneck_orbits).filter(|x| x.is_finite()),
        unchecked: o.unchecked.clone(),
        given_maneuver_orbits: o.given_maneuver_orbits,
        chosen_maneuver_orbits: o.chosen_maneuver_orbits,
        gain_orbits: o.gain_orbits,
        gain_days: o
            .gain_orbits
            .map(|g| g as f64 * sc.request.coefficients.period_s / SECONDS_PER_DAY),
        minimum_orbits: m
            .iter()
            .map(|row| row.iter().map(|&x| x.is_finite().then_some(x)).collect())
            .collect(),
    }
}

#[derive(Debug, Serialize)]
struct PairReport {
    satellite: String,
    index: usize,
    target_dtheta_deg: f64,
    final_dtheta_deg: f64,
    final_draan_deg: f64,
    target_draan_deg: f64,
    final_da_m: f64,
    max_abs_da_m: f64,
    spherical_distance_km: f64,
    settled_orbit: Option<usize>,
    minimum_maneuver_orbits: f64,
}

pub fn plan(args: &PlanArgs) -> Result<String, CliError> {
    let sc = load_scenario(&args.scenario)?;
    let objective = match args.objective {
        None => sc.objective,
        Some(ObjectiveArg::L1) => PlanObjective::L1,
        Some(ObjectiveArg::MinTime) => PlanObjective::MinTime,
    };
    let options = PlanOptions {
        objective: objective.planner(),
        ..PlanOptions::default()
    };
    let mut sc = sc;
    let settings = PlannerSettings {
        verbose: args.verbose,
        solver: match args.solver {
            SolverArg::Structured => Solver::Structured,
            SolverArg::Clarabel => Solver::Clarabel,
        },
        min_separation_m: sc.min_separation_m,
        keep_apart: sc.keep_apart,
        ..PlannerSettings::default()
    };
    // clarabel's own log (--verbose) is the progress then.
    let spinner = Progress::spinner(
        progress::wanted(args.json) && !args.verbose,
        format!(
            "solving the LP{}: {} satellites × {} orbits",
            if objective == PlanObjective::MinTime {
                "s of the minimum-time search"
            } else {
                ""
            },
            sc.request.n_satellites,
            sc.request.horizon_orbits
        ),
    );
    // The floor under every satellite (all alike in a scenario file: one k3 profile).
    let atm = ExponentialAtmosphere::vallado();
    let h0 = sc.request.orbit.altitude_m();
    let (coefficients, period_s) = (sc.request.coefficients, sc.request.coefficients.period_s);
    let k3 = floor::scaled_k3(&coefficients, &atm, h0);
    let floor_err =
        |e: flight_dynamics::AtmosphereError| CliError::new("invalid_input", format!("altitude floor: {e}"));
    let budgets = sc
        .altitude_floor_m
        .map(|f| {
            let starts = std::iter::once(0.0).chain(sc.request.initial.iter().map(|x| x.da_m));
            starts
                .map(|da| floor::drag_budget_orbits(&k3, period_s, h0 + da, f))
                .collect::<Result<Vec<f64>, _>>()
        })
        .transpose()
        .map_err(floor_err)?;
    let build = |r: PlanRequest| {
        let problem = FormationProblem::with_options(r, options)?;
        match &budgets {
            Some(b) => problem.with_drag_budgets(b.clone()),
            None => Ok(problem),
        }
    };
    // A reference, shared by the MPS writer and the solves.
    let build = &build;
    // The LP is written before it is solved (a failing one is the one worth checking); with
    // --assign-slots, the assignment taken's once it is known.
    let write_mps = |r: &PlanRequest| -> Result<(), CliError> {
        if let Some(path) = &args.mps {
            write_file(path, &build(r.clone())?.to_free_mps(&mps_name(&sc.name)))?;
        }
        Ok(())
    };
    if !args.assign_slots {
        write_mps(&sc.request)?;
    }
    let (plan, slots) = if args.assign_slots {
        let choice = choose_slots_with(&sc.request, &settings, build)?;
        let given = sc.request.targets.clone();
        sc.request = sc.request.with_assignment(&choice.assignment);
        (
            choice.plan().clone(),
            Some(slot_report(&sc, &given, &choice.outcome())),
        )
    } else {
        (build(sc.request.clone())?.solve(&settings)?, None)
    };
    drop(spinner);
    if args.assign_slots {
        write_mps(&sc.request)?;
    }
    if let Some(path) = &args.trajectory_csv {
        write_file(path, &trajectory_csv(&sc, &plan))?;
    }
    let mut report = report(&sc, &plan);
    report.slots = slots;
    // Where each satellite ends (its lowest mean altitude) and its lifetime after, in LOW drag.
    for (p, &d) in plan.satellite_drag_orbits.iter().enumerate() {
        let start = h0
            + if p == 0 {
                0.0
            } else {
                sc.request.initial[p - 1].da_m
            };
        let end = floor::end_altitude_m(&k3, period_s, start, d).map_err(floor_err)?;
        let life = floor::lifetime_s(&k3, end, sc.request.u_min).map_err(floor_err)?;
        report.altitudes.push(AltitudeReport {
            satellite: sc.names[p].clone(),
            final_altitude_km: end / 1e3,
            lifetime_months: life / (DAYS_PER_MONTH * SECONDS_PER_DAY),
            floor_limited: plan.floor_limited.contains(&(p + 1)),
        });
    }
    report.altitude_floor_km = sc.altitude_floor_m.map(|f| f / 1e3);
    if args.json {
        let mut s =
            serde_json::to_string_pretty(&report).map_err(|e| CliError::new("internal", e.to_string()))?;
        s.push('\n');
        Ok(s)
    } else {
        Ok(plan_table(&report))
    }
}

fn mps_name(name: &str) -> String {
    let n: String = name.chars().filter(|c| c.is_ascii_graphic()).collect();
    if n.is_empty() { "dragfleet".to_owned() } else { n }
}

fn report(sc: &ValidScenario, plan: &Plan) -> PlanReport {
    let r = &sc.request;
    let c = &r.coefficients;
    let days = |orbits: usize| orbits as f64 * plan.period_s / SECONDS_PER_DAY;
    let pairs: Vec<PairReport> = plan
        .pairs
        .iter()
        .map(|p| {
            // From where the member starts (at rest at the chief: the paper's bang-bang time).
            let minimum_orbits = minimum_time_from_s(
                c,
                r.u_min,
                r.u_max,
                r.da_min_m,
                r.da_max_m,
                &r.initial[p.satellite - 2],
                p.target_dtheta_rad,
            )
            .map_or(f64::INFINITY, |t| t / c.period_s);
            PairReport {
                satellite: sc.names[p.satellite - 1].clone(),
                index: p.satellite,
                target_dtheta_deg: p.target_dtheta_rad.to_degrees(),
                final_dtheta_deg: p.final_dtheta_rad.to_degrees(),
                final_draan_deg: p.final_draan_rad.to_degrees(),
                target_draan_deg: (c.k4 * p.target_dtheta_rad).to_degrees(),
                final_da_m: p.final_da_m,
                max_abs_da_m: p.max_abs_da_m,
                spherical_distance_km: p.spherical_distance_m / 1e3,
                settled_orbit: p.settled_orbit,
                minimum_maneuver_orbits: minimum_orbits,
            }
        })
        .collect();
    PlanReport {
        scenario: sc.name.clone(),
        status: plan.status.clone(),
        solver: plan.solver.clone(),
        objective_kind: plan.objective_kind.as_str(),
        objective: plan.objective,
        paper_cost: plan.paper_cost,
        drag_orbits: plan.drag_orbits,
        minimum_time: plan.minimum_time.clone(),
        slots: None,
        altitude_floor_km: None,
        altitudes: Vec::new(),
        min_separation_km: sc.min_separation_m / 1e3,
        separations: plan
            .separations
            .iter()
            .map(|s| SeparationReport {
                a: sc.names[s.a - 1].clone(),
                b: sc.names[s.b - 1].clone(),
                min_separation_km: s.min_separation_m / 1e3,
                at_orbit: s.at_orbits,
                da_m: s.da_m,
                crossing: s.crossing,
                starts_together: s.starts_together,
                below_minimum: s.below_minimum,
            })
            .collect(),
        kept_apart: plan
            .kept_apart
            .iter()
            .map(|&(a, b)| [sc.names[a - 1].clone(), sc.names[b - 1].clone()])
            .collect(),
        iterations: plan.iterations,
        solve_time_ms: plan.solve_time_s * 1e3,
        horizon_orbits: plan.horizon_orbits,
        n_satellites: r.n_satellites,
        period_s: plan.period_s,
        maneuver_orbits: plan.maneuver_orbits,
        maneuver_days: plan.maneuver_orbits.map(days),
        maneuver_months: plan.maneuver_orbits.map(|o| days(o) / DAYS_PER_MONTH),
        minimum_maneuver_orbits: pairs
            .iter()
            .map(|p| p.minimum_maneuver_orbits)
            .fold(0.0, f64::max),
        pairs,
        max_dynamics_residual_rad: plan.residuals.max_dynamics_residual_rad,
        max_dynamics_residual_m: plan.residuals.max_dynamics_residual_m,
        max_bound_violation: plan.residuals.max_bound_violation,
    }
}

fn opt<T: std::fmt::Display>(v: Option<T>) -> String {
    v.map_or_else(|| "never".to_owned(), |v| v.to_string())
}

fn plan_table(r: &PlanReport) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "scenario        {}", r.scenario);
    let _ = writeln!(
        s,
        "status          {} ({} iterations, {:.1} ms)",
        r.status, r.iterations, r.solve_time_ms
    );
    match &r.minimum_time {
        None => {
            let _ = writeln!(s, "objective       {:.9e} (the paper's L1 cost)", r.objective);
        }
        Some(m) => {
            let _ = writeln!(
                s,
                "objective       min_time: arrival at orbit {:.0} ({} arrival LPs, {:.1} s in all)",
                m.arrival_orbits, m.arrival_tests, m.search_time_s
            );
            let _ = writeln!(
                s,
                "                {:<10} {:>14} {:>14} {:>10}",
                "", "paper cost", "drag [orbits]", "settles"
            );
            let _ = writeln!(
                s,
                "                {:<10} {:>14.6e} {:>14.3} {:>10}",
                "min_time",
                r.paper_cost,
                r.drag_orbits,
                opt(r.maneuver_orbits)
            );
            let _ = writeln!(
                s,
                "                {:<10} {:>14.6e} {:>14.3} {:>10}",
                "l1",
                m.l1_paper_cost,
                m.l1_drag_orbits,
                opt(m.l1_maneuver_orbits)
            );
        }
    }
    if let Some(slots) = &r.slots {
        slot_table(&mut s, slots);
    }
    let _ = writeln!(
        s,
        "satellites      {}   horizon {} orbits   period {:.1} s",
        r.n_satellites, r.horizon_orbits, r.period_s
    );
    let _ = writeln!(
        s,
        "maneuver        {} orbits = {} days (analytic minimum {:.1} orbits)",
        opt(r.maneuver_orbits),
        r.maneuver_days
            .map_or_else(|| "—".to_owned(), |d| format!("{d:.1}")),
        r.minimum_maneuver_orbits
    );
    let _ = writeln!(
        s,
        "residuals       {:.2e} rad  {:.2e} m  bound {:.2e}",
        r.max_dynamics_residual_rad, r.max_dynamics_residual_m, r.max_bound_violation
    );
    let _ = writeln!(
        s,
        "\n{:<14} {:>12} {:>12} {:>11} {:>10} {:>11} {:>9} {:>8}",
        "satellite", "Δθ* [deg]", "Δθ_N [deg]", "ΔΩ_N [deg]", "Δa_N [m]", "max|Δa| km", "dist km", "settled"
    );
    for p in &r.pairs {
        let _ = writeln!(
            s,
            "{:<14} {:>12.4} {:>12.4} {:>11.4} {:>10.2e} {:>11.3} {:>9.1} {:>8}",
            p.satellite,
            p.target_dtheta_deg,
            p.final_dtheta_deg,
            p.final_draan_deg,
            p.final_da_m,
            p.max_abs_da_m / 1e3,
            p.spherical_distance_km,
            opt(p.settled_orbit)
        );
    }
    if let Some(low) = r
        .altitudes
        .iter()
        .min_by(|a, b| a.final_altitude_km.total_cmp(&b.final_altitude_km))
    {
        let limited: Vec<&str> = r
            .altitudes
            .iter()
            .filter(|a| a.floor_limited)
            .map(|a| a.satellite.as_str())
            .collect();
        let _ = writeln!(
            s,
            "\nlowest altitude {:.2} km ({}{}); lifetime after it {:.1} months in LOW drag (static atmosphere: a scenario has no date for the solar cycle)",
            low.final_altitude_km,
            low.satellite,
            match (r.altitude_floor_km, limited.is_empty()) {
                (Some(f), true) => format!(", floor {f} km"),
                (Some(f), false) => format!(", floor {f} km, which limits {}", limited.join(", ")),
                (None, _) => String::new(),
            },
            low.lifetime_months
        );
    }
    let closest = r
        .separations
        .iter()
        .min_by(|x, y| x.min_separation_km.total_cmp(&y.min_separation_km));
    if let Some(x) = closest {
        let _ = writeln!(
            s,
            "\nclosest approach {:.3} km: {} – {} at orbit {:.1}{} (minimum {:.3} km once apart)",
            x.min_separation_km,
            x.a,
            x.b,
            x.at_orbit,
            if x.crossing { ", crossing" } else { "" },
            r.min_separation_km
        );
    }
    if !r.kept_apart.is_empty() {
        let pairs: Vec<String> = r.kept_apart.iter().map(|[a, b]| format!("{a} – {b}")).collect();
        let _ = writeln!(
            s,
            "kept apart       {} (held short of a place along the track they had no need to pass)",
            pairs.join(", ")
        );
    }
    s
}

pub(super) fn slot_table(s: &mut String, r: &SlotReport) {
    let _ = writeln!(
        s,
        "slots           {}: settles at orbit {} against {} in the given order (gain {} orbits{})",
        if r.taken == "chosen" {
            "allocated"
        } else {
            "the given order kept"
        },
        opt(r
            .chosen_maneuver_orbits
            .filter(|_| r.taken == "chosen")
            .or(r.given_maneuver_orbits)),
        opt(r.given_maneuver_orbits),
        opt(r.gain_orbits),
        r.gain_days
            .map_or_else(String::new, |d| format!(" = {d:.1} days"))
    );
    let orbits = |x: Option<f64>| x.map_or_else(|| "out of reach".to_owned(), |x| format!("{x:.1} orbits"));
    let _ = writeln!(
        s,
        "                pairwise minimum: latest {} against {} in the given order",
        orbits(r.bottleneck_orbits),
        orbits(r.given_bottleneck_orbits)
    );
    if let Some(why) = &r.unchecked {
        let _ = writeln!(
            s,
            "                the allocation could not be planned ({why}): the given order is kept"
        );
    }
    for m in &r.members {
        let _ = writeln!(
            s,
            "                {:<14} slot {} (Δθ_f {:.4}°, ℓ {}){}  minimum {}",
            m.satellite,
            m.slot,
            m.dtheta_f_deg,
            m.l,
            if m.slot == m.given_slot {
                String::new()
            } else {
                format!(", given slot {}", m.given_slot)
            },
            orbits(m.minimum_orbits)
        );
    }
}

fn trajectory_csv(sc: &ValidScenario, plan: &Plan) -> String {
    let k4 = sc.request.coefficients.k4;
    let mut s = String::from("orbit,time_s,satellite,u,dtheta_rad,da_m,draan_rad\n");
    for k in 0..plan.node_orbits.len() {
        let t = plan.node_orbits[k] * plan.period_s;
        for (p, name) in sc.names.iter().enumerate() {
            let u = plan.u[p].get(k).map_or_else(String::new, |v| format!("{v:.9}"));
            let (th, a, om) = if p == 0 {
                (0.0, 0.0, 0.0)
            } else {
                let j = p - 1;
                let th = plan.dtheta_rad[j][k];
                let om = sc.request.initial[j].draan_rad + k4 * (th - plan.dtheta_rad[j][0]);
                (th, plan.da_m[j][k], om)
            };
            let orbit = plan.node_orbits[k];
            let _ = writeln!(s, "{orbit},{t:.3},{name},{u},{th:.12e},{a:.6},{om:.12e}");
        }
    }
    s
}
