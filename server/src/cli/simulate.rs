//! `dragfleet simulate`: the closed loop of a scenario, its report, CSV series and SVG figures.

use clap::Args;
use serde::Serialize;
use std::f64::consts::TAU;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use flight_dynamics::constants::{DAYS_PER_MONTH, R_EARTH_M, SECONDS_PER_DAY};
use flight_dynamics::estimation::DragEstimationSettings;
use flight_dynamics::planner::{FormationProblem, PlannerSettings};
use flight_dynamics::simulation::{
    SimProgress, SimulationResult, StopReason, simulate_with_progress as run_closed_loop,
    spherical_distance_m,
};

use super::monte_carlo::{self, MonteCarloArgs};
use super::plan::{SlotReport, slot_report, slot_table};
use super::plots::{Series, line_chart, member_minus_chief};
use super::progress::{self, Progress};
use super::scenario::ValidScenario;
use super::{CliError, read_scenario, write_file};

#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Scenario TOML file with a `[simulation]` table.
    scenario: PathBuf,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write CSV time series and SVG figures into this directory (created if missing).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Skip the open-loop LP solved for comparison.
    #[arg(long)]
    no_open_loop: bool,
    /// Treat the members' targets as slots to allocate from the first measurement: each member
    /// takes the slot that makes the maneuver end soonest (checked by planning both orders).
    #[arg(long)]
    assign_slots: bool,
    /// Keep pairs the scenario's `[planner] min_separation_km` apart in every re-plan (its
    /// `keep_apart` is for `plan`; the closed loop keeps nobody apart unless asked, so that the
    /// paper's controller and the Monte Carlo campaigns stay as published).
    #[arg(long)]
    keep_apart: bool,
    /// Estimate each satellite's drag factor (true decay / model decay) from its measured mean
    /// semi-major axis and the attitude it flew, and plan with one k3 per satellite.
    #[arg(long)]
    estimate_drag: bool,
    #[command(flatten)]
    monte_carlo: MonteCarloArgs,
}

#[derive(Debug, Serialize)]
struct PairOut {
    satellite: String,
    target_dtheta_deg: f64,
    final_dtheta_deg: f64,
    final_draan_deg: f64,
    target_draan_deg: f64,
    final_da_m: f64,
    spherical_distance_km: f64,
}

#[derive(Debug, Serialize)]
struct DragOut {
    satellite: String,
    factor: Option<f64>,
    sigma: Option<f64>,
    truth: Option<f64>,
}

#[derive(Debug, Serialize)]
struct SimulateReport {
    scenario: String,
    stop: StopReason,
    t_f_days: f64,
    t_f_months: f64,
    open_loop_maneuver_days: Option<f64>,
    t_f_over_open_loop: Option<f64>,
    final_altitude_km: f64,
    final_eccentricity: f64,
    final_inclination_deg: f64,
    /// The scenario's `[planner] altitude_floor_km`, held in every re-plan.
    #[serde(skip_serializing_if = "Option::is_none")]
    altitude_floor_km: Option<f64>,
    /// The lowest measured mean altitude (a − R_E) of any satellite up to t_f [km].
    lowest_altitude_km: f64,
    replans: usize,
    planner_time_s: f64,
    wall_time_s: f64,
    pairs: Vec<PairOut>,
    /// Each satellite's last drag estimate (`--estimate-drag`) and the truth flown.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    drag_estimates: Vec<DragOut>,
    /// The slot allocation (`--assign-slots`), made at the first re-plan.
    #[serde(skip_serializing_if = "Option::is_none")]
    slots: Option<SlotReport>,
    /// The scenario's `[planner] min_separation_km`.
    min_separation_km: f64,
    /// Whether every re-plan kept pairs that far apart (`[planner] keep_apart`).
    keep_apart: bool,
    /// Each pair's closest approach in the truth once parted (null: it never came back).
    closest_approaches: Vec<ApproachOut>,
}

#[derive(Debug, Serialize)]
struct ApproachOut {
    satellites: [String; 2],
    /// When the pair first parted by the minimum [days]; null: never.
    parted_days: Option<f64>,
    distance_km: Option<f64>,
    at_days: Option<f64>,
    /// Osculating Δa then [m].
    da_m: Option<f64>,
}

/// Wrap to (−180°, 180°].
fn wrap_deg(x: f64) -> f64 {
    let y = x.rem_euclid(360.0);
    if y > 180.0 { y - 360.0 } else { y }
}

pub fn simulate(args: &SimulateArgs) -> Result<String, CliError> {
    let scenario = read_scenario(&args.scenario)?;
    let (valid, mut cfg) = scenario
        .simulation_config()
        .map_err(|e| CliError::new("invalid_input", format!("{}: {e}", args.scenario.display())))?;
    cfg.assign_slots = args.assign_slots;
    cfg.keep_apart = args.keep_apart;
    if args.estimate_drag {
        cfg.estimate_drag = Some(DragEstimationSettings {
            sigma_a_m: mean_a_sigma_m(&cfg),
            ..DragEstimationSettings::default()
        });
    }
    if let Some(runs) = args.monte_carlo.monte_carlo {
        let settings = args.monte_carlo.settings(runs, args.estimate_drag);
        return monte_carlo::run(
            settings,
            args.monte_carlo.compare_estimation,
            &valid,
            &cfg,
            args.json,
            args.out.as_deref(),
        );
    }
    let show = progress::wanted(args.json);
    let bar = Progress::bar(show, cfg.horizon_orbits as u64, "orbit");
    let result = run_closed_loop(&cfg, &mut |p| show_progress(&bar, &p))
        .map_err(|e| CliError::new("simulation_failed", format!("the closed loop failed: {e}")))?;
    drop(bar);
    // The open loop flies the targets the closed loop flew (as allocated, with --assign-slots).
    let given = valid.request.targets.clone();
    let mut valid = valid;
    valid.request.targets.clone_from(&result.targets);
    let open_loop = if args.no_open_loop {
        None
    } else {
        let _spinner = Progress::spinner(show, "solving the open-loop LP for comparison");
        let plan = FormationProblem::new(valid.request.clone())
            .and_then(|p| p.solve(&PlannerSettings::default()))
            .map_err(|e| CliError::new(e.kind(), format!("open-loop plan: {e}")))?;
        plan.maneuver_orbits
            .map(|o| o as f64 * plan.period_s / SECONDS_PER_DAY)
    };
    let mut report = report(&valid, &result, open_loop, args.keep_apart);
    report.slots = result.slots.as_ref().map(|o| slot_report(&valid, &given, o));
    if let Some(dir) = &args.out {
        write_outputs(dir, &valid, &result)?;
    }
    if args.json {
        let mut s =
            serde_json::to_string_pretty(&report).map_err(|e| CliError::new("internal", e.to_string()))?;
        s.push('\n');
        return Ok(s);
    }
    Ok(table(&report))
}

/// The closed loop's position: orbits of the window (of the overrun once past it), the day, the
/// re-plans, and how long the target has been held.
fn show_progress(bar: &Progress, p: &SimProgress) {
    let len = if p.orbit > p.horizon_orbits {
        p.last_orbit
    } else {
        p.horizon_orbits
    };
    let held = p.settled_orbits.map_or_else(String::new, |o| {
        format!(", on target {o}/{} orbits", p.settle_window_orbits)
    });
    bar.update(
        p.orbit as u64,
        len as u64,
        format!("day {:.1}, {} re-plans{held}", p.t_s / SECONDS_PER_DAY, p.replans),
    );
}

fn report(
    valid: &ValidScenario,
    r: &SimulationResult,
    open_loop_days: Option<f64>,
    keep_apart: bool,
) -> SimulateReport {
    let k4 = valid.request.coefficients.k4;
    let last = r.samples.last();
    // Where the target takes ΔΩ: from the first measurement, by k4 per radian of Δθ flown.
    let start = |j: usize| {
        r.samples
            .first()
            .map_or((0.0, 0.0), |s| (s.dtheta_rad[j], s.draan_rad[j]))
    };
    let pairs = valid
        .request
        .targets
        .iter()
        .enumerate()
        .map(|(j, t)| {
            let (dth, dom, da) =
                last.map_or((0.0, 0.0, 0.0), |s| (s.dtheta_rad[j], s.draan_rad[j], s.da_m[j]));
            PairOut {
                satellite: valid.names[j + 1].clone(),
                target_dtheta_deg: wrap_deg(t.dtheta_f_rad.to_degrees()),
                final_dtheta_deg: wrap_deg(dth.to_degrees()),
                final_draan_deg: dom.to_degrees(),
                target_draan_deg: (start(j).1 + k4 * (t.unwrapped_rad() - start(j).0)).to_degrees(),
                final_da_m: da,
                spherical_distance_km: spherical_distance_m(&r.final_chief, dom, dth.rem_euclid(TAU)) / 1e3,
            }
        })
        .collect();
    let days = r.t_f_s / SECONDS_PER_DAY;
    SimulateReport {
        scenario: valid.name.clone(),
        stop: r.stop,
        t_f_days: days,
        t_f_months: days / DAYS_PER_MONTH,
        open_loop_maneuver_days: open_loop_days,
        t_f_over_open_loop: open_loop_days.map(|o| days / o),
        final_altitude_km: r.final_chief.altitude_m() / 1e3,
        final_eccentricity: r.final_chief.e,
        final_inclination_deg: r.final_chief.i_rad.to_degrees(),
        altitude_floor_km: valid.altitude_floor_m.map(|f| f / 1e3),
        lowest_altitude_km: r.lowest_altitude_m(r.t_f_s) / 1e3,
        replans: r.replans,
        planner_time_s: r.planner_time_s,
        wall_time_s: r.wall_time_s,
        pairs,
        drag_estimates: r
            .drag_estimates
            .iter()
            .zip(&valid.names)
            .map(|(e, name)| DragOut {
                satellite: name.clone(),
                factor: e.map(|e| e.factor),
                sigma: e.map(|e| e.sigma),
                truth: e.map(|e| e.truth),
            })
            .collect(),
        slots: None,
        min_separation_km: valid.min_separation_m / 1e3,
        keep_apart,
        closest_approaches: r
            .approaches
            .iter()
            .map(|c| ApproachOut {
                satellites: [valid.names[c.a - 1].clone(), valid.names[c.b - 1].clone()],
                parted_days: c.parted_days,
                distance_km: c.least.map(|e| e.distance_m / 1e3),
                at_days: c.least.map(|e| e.at_days),
                da_m: c.least.map(|e| e.da_m),
            })
            .collect(),
    }
}

/// The 1-σ of a measured mean a for the estimator, from the scenario's GPS noise (see
/// `monte_carlo::mean_a_sigma_m`).
fn mean_a_sigma_m(cfg: &flight_dynamics::simulation::SimulationConfig) -> f64 {
    cfg.noise.map_or(2.0, |nz| {
        flight_dynamics::monte_carlo::mean_a_sigma_m(nz.position_sigma_m, nz.velocity_sigma_m_s)
    })
}

fn table(r: &SimulateReport) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "scenario      {}", r.scenario);
    let _ = writeln!(s, "stop          {:?}", r.stop);
    let _ = writeln!(
        s,
        "t_f           {:.1} days = {:.2} months (open-loop LP: {})",
        r.t_f_days,
        r.t_f_months,
        r.open_loop_maneuver_days
            .map_or_else(|| "—".to_owned(), |d| format!("{d:.1} days"))
    );
    let _ = writeln!(
        s,
        "final orbit   {:.1} km, e = {:.4}, i = {:.3}°",
        r.final_altitude_km, r.final_eccentricity, r.final_inclination_deg
    );
    let _ = writeln!(
        s,
        "lowest        {:.2} km mean altitude up to t_f{}",
        r.lowest_altitude_km,
        r.altitude_floor_km
            .map_or_else(String::new, |f| format!(" (floor {f} km, held in every re-plan)"))
    );
    let _ = writeln!(
        s,
        "replans       {}  (planner {:.1} s, total {:.1} s)",
        r.replans, r.planner_time_s, r.wall_time_s
    );
    if let Some(slots) = &r.slots {
        slot_table(&mut s, slots);
    }
    let closest = r
        .closest_approaches
        .iter()
        .filter(|c| c.distance_km.is_some())
        .min_by(|x, y| {
            x.distance_km
                .unwrap_or(f64::INFINITY)
                .total_cmp(&y.distance_km.unwrap_or(f64::INFINITY))
        });
    let _ = writeln!(
        s,
        "closest       {} (truth, once parted by {} km; {})",
        closest.map_or_else(
            || "— (no pair came back)".to_owned(),
            |c| format!(
                "{:.3} km: {} – {} on day {:.2}, Δa {:.0} m",
                c.distance_km.unwrap_or(f64::NAN),
                c.satellites[0],
                c.satellites[1],
                c.at_days.unwrap_or(f64::NAN),
                c.da_m.unwrap_or(f64::NAN)
            )
        ),
        r.min_separation_km,
        if r.keep_apart {
            "kept apart in every re-plan"
        } else {
            "nobody kept apart"
        }
    );
    if !r.drag_estimates.is_empty() {
        let _ = writeln!(
            s,
            "\n{:<12} {:>16} {:>10}",
            "satellite", "drag factor ±1σ", "flown"
        );
        for d in &r.drag_estimates {
            match (d.factor, d.sigma, d.truth) {
                (Some(f), Some(sg), Some(t)) => {
                    let _ = writeln!(s, "{:<12} {:>9.4} ±{:.4} {:>10.4}", d.satellite, f, sg, t);
                }
                _ => {
                    let _ = writeln!(s, "{:<12} {:>16}", d.satellite, "— (too little tracking)");
                }
            }
        }
    }
    let _ = writeln!(
        s,
        "\n{:<12} {:>10} {:>10} {:>11} {:>11} {:>10} {:>9}",
        "satellite", "Δθ_f° tgt", "Δθ_f°", "ΔΩ_f° tgt", "ΔΩ_f°", "Δa [m]", "dist km"
    );
    for p in &r.pairs {
        let _ = writeln!(
            s,
            "{:<12} {:>10.3} {:>10.3} {:>11.4} {:>11.4} {:>10.1} {:>9.1}",
            p.satellite,
            p.target_dtheta_deg,
            p.final_dtheta_deg,
            p.target_draan_deg,
            p.final_draan_deg,
            p.final_da_m,
            p.spherical_distance_km
        );
    }
    s
}

fn write_outputs(dir: &Path, v: &ValidScenario, r: &SimulationResult) -> Result<(), CliError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::new("io_error", format!("cannot create {}: {e}", dir.display())))?;
    let days = |t: f64| t / SECONDS_PER_DAY;
    let mut a = String::from("t_days");
    for name in &v.names {
        let _ = write!(a, ",{name}_mean_a_km");
    }
    a.push('\n');
    let mut pairs = String::from("t_days,satellite,dtheta_deg,draan_deg,da_m\n");
    for s in &r.samples {
        let _ = write!(a, "{:.6}", days(s.t_s));
        for m in &s.mean_a_m {
            let _ = write!(a, ",{:.6}", m / 1e3);
        }
        a.push('\n');
        for j in 0..s.dtheta_rad.len() {
            let _ = writeln!(
                pairs,
                "{:.6},{},{:.9},{:.9},{:.3}",
                days(s.t_s),
                v.names[j + 1],
                s.dtheta_rad[j].to_degrees(),
                s.draan_rad[j].to_degrees(),
                s.da_m[j]
            );
        }
    }
    let mut u = String::from("orbit,satellite,u\n");
    for (p, us) in r.u_per_orbit.iter().enumerate() {
        for (k, val) in us.iter().enumerate() {
            let _ = writeln!(u, "{k},{},{val:.6}", v.names[p]);
        }
    }
    write_file(&dir.join("mean_a.csv"), &a)?;
    write_file(&dir.join("pairs.csv"), &pairs)?;
    write_file(&dir.join("controls.csv"), &u)?;

    let series_of =
        |f: &dyn Fn(&flight_dynamics::simulation::Sample, usize) -> f64, count: usize, names: &[String]| {
            (0..count)
                .map(|j| Series {
                    label: names[j].clone(),
                    points: r.samples.iter().map(|s| (days(s.t_s), f(s, j))).collect(),
                })
                .collect::<Vec<_>>()
        };
    let members: Vec<String> = v.names[1..]
        .iter()
        .map(|n| member_minus_chief(n, &v.names[0]))
        .collect();
    let n_pairs = members.len();
    let alt = series_of(&|s, p| (s.mean_a_m[p] - R_EARTH_M) / 1e3, v.names.len(), &v.names);
    let dth = series_of(&|s, j| s.dtheta_rad[j].to_degrees(), n_pairs, &members);
    let dom = series_of(&|s, j| s.draan_rad[j].to_degrees(), n_pairs, &members);
    let da = series_of(&|s, j| s.da_m[j] / 1e3, n_pairs, &members);
    let controls: Vec<Series> = r
        .u_per_orbit
        .iter()
        .zip(&v.names)
        .map(|(us, name)| Series {
            label: name.clone(),
            points: us.iter().enumerate().map(|(k, u)| (k as f64, *u)).collect(),
        })
        .collect();
    let figs = [
        (
            "altitude.svg",
            line_chart(
                &format!("{}: mean altitude", v.name),
                "time [days]",
                "mean altitude a − R_E [km]",
                &alt,
            ),
        ),
        (
            "dtheta.svg",
            line_chart(
                &format!("{}: Δθ (unwrapped)", v.name),
                "time [days]",
                "Δθ [deg]",
                &dth,
            ),
        ),
        (
            "draan.svg",
            line_chart(&format!("{}: ΔΩ", v.name), "time [days]", "ΔΩ [deg]", &dom),
        ),
        (
            "da.svg",
            line_chart(&format!("{}: Δa", v.name), "time [days]", "Δa [km]", &da),
        ),
        (
            "controls.svg",
            line_chart(&format!("{}: drag ratio flown", v.name), "orbit", "u", &controls),
        ),
    ];
    for (name, svg) in figs {
        write_file(&dir.join(name), &svg)?;
    }
    Ok(())
}
