//! The command line: `plan` and `feasibility`.

use clap::{Args, Parser, Subcommand};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use flight_dynamics::constants::{DAYS_PER_MONTH, SECONDS_PER_DAY};
use flight_dynamics::planner::{FormationProblem, Plan, PlanError, PlannerSettings};
use flight_dynamics::{
    ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft, minimum_maneuver,
};

use crate::scenario::{Scenario, ValidScenario};

#[derive(Debug, Parser)]
#[command(
    name = "dragfleet",
    version,
    about = "Propulsion-free formation control by differential drag"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Solve the formation LP of a scenario file.
    Plan(PlanArgs),
    /// Linear coefficients and reachable cross-track separation at an orbit.
    Feasibility(FeasibilityArgs),
    /// Fly a scenario closed-loop through the high-fidelity simulator (its `[simulation]` table).
    Simulate(crate::simulate::SimulateArgs),
    /// Run the HTTP service (creates and migrates ./dragfleet.db by default).
    Serve(ServiceArgs),
    /// Apply database migrations and exit.
    Migrate(ServiceArgs),
    /// Run the planner for a formation from its current state and store the plan (for cron).
    Replan(ReplanArgs),
}

#[derive(Debug, Args)]
pub struct ReplanArgs {
    /// Formation id.
    #[arg(long)]
    formation: i64,
    #[command(flatten)]
    service: ServiceArgs,
}

#[derive(Debug, Args)]
pub struct ServiceArgs {
    /// TOML configuration file (bind, database_url, max_body_bytes).
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Listen address (DRAGFLEET_BIND), default 127.0.0.1:8080.
    #[arg(long, value_name = "ADDR")]
    bind: Option<String>,
    /// Database URL (DRAGFLEET_DATABASE_URL): postgres://… selects PostgreSQL, otherwise SQLite;
    /// default sqlite://dragfleet.db.
    #[arg(long, value_name = "URL")]
    database_url: Option<String>,
}

#[derive(Debug, Args)]
struct PlanArgs {
    /// Scenario TOML file.
    scenario: PathBuf,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
    /// Write the planned trajectory as CSV (one row per node and satellite).
    #[arg(long, value_name = "FILE")]
    trajectory_csv: Option<PathBuf>,
    /// Write the canonical LP in free MPS.
    #[arg(long, value_name = "FILE")]
    mps: Option<PathBuf>,
    /// Print clarabel's iteration log to stderr.
    #[arg(long)]
    verbose: bool,
}

#[derive(Debug, Args)]
struct FeasibilityArgs {
    /// Altitude above the equatorial radius [km].
    #[arg(long)]
    altitude_km: f64,
    /// Inclination [deg].
    #[arg(long)]
    inclination_deg: f64,
    /// Mass [kg] (default: the paper's CubeSat).
    #[arg(long, default_value_t = 1.5)]
    mass_kg: f64,
    /// Drag coefficient.
    #[arg(long, default_value_t = 2.2)]
    drag_coefficient: f64,
    /// High-drag area [m²].
    #[arg(long, default_value_t = 0.075)]
    area_high_m2: f64,
    /// Lowest drag ratio.
    #[arg(long, default_value_t = 0.2)]
    u_min: f64,
    /// Highest drag ratio.
    #[arg(long, default_value_t = 1.0)]
    u_max: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// Run the CLI; errors are printed (as JSON with `--json`) and give a non-zero exit code.
pub fn run() -> ExitCode {
    let cli = Cli::parse();
    let (json, result) = match cli.command {
        Command::Plan(a) => (a.json, plan(&a)),
        Command::Feasibility(a) => (a.json, feasibility(&a)),
        Command::Simulate(a) => (a.json, crate::simulate::simulate(&a)),
        Command::Serve(a) => (false, service(&a, true)),
        Command::Migrate(a) => (false, service(&a, false)),
        Command::Replan(a) => (true, replan(&a)),
    };
    match result {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            if json {
                let body = serde_json::json!({ "status": e.kind, "error": e.message });
                println!("{body}");
            }
            eprintln!("error: {}", e.message);
            ExitCode::FAILURE
        }
    }
}

impl ServiceArgs {
    /// The layered configuration and a runtime to run it on.
    fn setup(&self) -> Result<(crate::config::Config, tokio::runtime::Runtime), CliError> {
        let env = |k: &str| std::env::var(k).ok();
        let config = crate::config::Config::load(
            self.config.as_deref(),
            &env,
            self.bind.as_deref(),
            self.database_url.as_deref(),
        )
        .map_err(|e| CliError::new("invalid_input", e))?;
        let rt = tokio::runtime::Builder::new_multi_thread()
            .enable_all()
            .build()
            .map_err(|e| CliError::new("internal", format!("cannot start the runtime: {e}")))?;
        Ok((config, rt))
    }
}

/// Open and migrate the store a URL names; messages keep credentials out.
async fn open_migrated(url: &str) -> Result<std::sync::Arc<dyn crate::storage::Storage>, CliError> {
    let store = crate::storage::open(url)
        .await
        .map_err(|e| CliError::new("database", format!("{}: {e}", crate::server::redact(url))))?;
    store
        .migrate()
        .await
        .map_err(|e| CliError::new("database", e.to_string()))?;
    Ok(store)
}

fn service(a: &ServiceArgs, serve: bool) -> Result<String, CliError> {
    let (config, rt) = a.setup()?;
    rt.block_on(async move {
        if serve {
            crate::server::run(config).await.map(|()| String::new())
        } else {
            let store = open_migrated(&config.database_url).await?;
            Ok(format!(
                "migrated {} ({})\n",
                crate::server::redact(&config.database_url),
                store.backend()
            ))
        }
    })
}

fn replan(a: &ReplanArgs) -> Result<String, CliError> {
    let (config, rt) = a.service.setup()?;
    rt.block_on(async move {
        let state = crate::api::AppState::new(open_migrated(&config.database_url).await?);
        let problem = |e: crate::api::ApiError| CliError::new("replan_failed", format!("{e:?}"));
        let plan = match crate::api::plans::make_plan(&state, a.formation, "cli").await {
            Ok(Ok(p)) => p,
            Ok(Err(e)) => return Err(problem(e)),
            Err(_) => return Err(CliError::new("busy", "the planner is busy")),
        };
        let view = crate::api::plans::view(plan).map_err(problem)?;
        let mut out =
            serde_json::to_string_pretty(&view).map_err(|e| CliError::new("internal", e.to_string()))?;
        out.push('\n');
        Ok(out)
    })
}

/// A CLI failure: a stable kind and a message naming the field or file.
#[derive(Debug)]
pub struct CliError {
    kind: &'static str,
    message: String,
}

impl CliError {
    pub fn new(kind: &'static str, message: impl Into<String>) -> Self {
        Self {
            kind,
            message: message.into(),
        }
    }
}

impl From<PlanError> for CliError {
    fn from(e: PlanError) -> Self {
        Self::new(e.kind(), e.to_string())
    }
}

pub fn read_scenario(path: &Path) -> Result<Scenario, CliError> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        CliError::new(
            "io_error",
            format!("cannot read scenario {}: {e}", path.display()),
        )
    })?;
    Scenario::from_toml(&text).map_err(|e| CliError::new("invalid_input", format!("{}: {e}", path.display())))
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

pub fn write_file(path: &Path, contents: &str) -> Result<(), CliError> {
    std::fs::write(path, contents)
        .map_err(|e| CliError::new("io_error", format!("cannot write {}: {e}", path.display())))
}

/// `plan --json` output; field names are a contract for tools.
#[derive(Debug, Serialize)]
struct PlanReport {
    scenario: String,
    status: String,
    objective: f64,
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

fn plan(args: &PlanArgs) -> Result<String, CliError> {
    let sc = load_scenario(&args.scenario)?;
    let problem = FormationProblem::new(sc.request.clone())?;
    if let Some(path) = &args.mps {
        write_file(path, &problem.to_free_mps(&mps_name(&sc.name)))?;
    }
    let settings = PlannerSettings {
        verbose: args.verbose,
        ..PlannerSettings::default()
    };
    let plan = problem.solve(&settings)?;
    if let Some(path) = &args.trajectory_csv {
        write_file(path, &trajectory_csv(&sc, &plan))?;
    }
    let report = report(&sc, &plan);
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
            let m = minimum_maneuver(c, r.u_min, r.u_max, r.da_min_m, r.da_max_m, p.target_dtheta_rad);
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
                minimum_maneuver_orbits: m.orbits,
            }
        })
        .collect();
    PlanReport {
        scenario: sc.name.clone(),
        status: plan.status.clone(),
        objective: plan.objective,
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
    let _ = writeln!(s, "objective       {:.9e}", r.objective);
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
    s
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

#[derive(Debug, Serialize)]
struct FeasibilityReport {
    altitude_km: f64,
    inclination_deg: f64,
    semi_major_axis_km: f64,
    period_s: f64,
    density_kg_m3: f64,
    k1_rad_per_m_s: f64,
    k2_rad_per_m_s: f64,
    k3_m_per_s: f64,
    k4: f64,
    draan_per_revolution_deg: f64,
    raan_rate_deg_per_day: f64,
    decay_per_orbit_full_drag_m: f64,
    decay_per_orbit_min_drag_m: f64,
    differential_decay_per_orbit_m: f64,
    minimum_maneuver_one_revolution_orbits_10km: f64,
}

fn feasibility(a: &FeasibilityArgs) -> Result<String, CliError> {
    let inv = |e: &dyn std::fmt::Display| CliError::new("invalid_input", e.to_string());
    let orbit =
        ReferenceOrbit::from_altitude(a.altitude_km * 1e3, a.inclination_deg.to_radians()).map_err(|e| {
            inv(&e
                .to_string()
                .replace("orbit.altitude_km", "--altitude-km")
                .replace("orbit.inclination_deg", "--inclination-deg"))
        })?;
    let sc = Spacecraft::new(a.mass_kg, a.drag_coefficient, a.area_high_m2, a.u_min, a.u_max)
        .map_err(|e| inv(&e.to_string().replace("spacecraft.", "--").replace('_', "-")))?;
    let c = LinearCoefficients::new(&orbit, &sc, &ExponentialAtmosphere::vallado())
        .map_err(|e| inv(&format!("--altitude-km: {e}")))?;
    let full = c.decay_per_orbit_full_drag_m() * sc.u_max();
    let min = c.decay_per_orbit_full_drag_m() * sc.u_min();
    let m = minimum_maneuver(&c, sc.u_min(), sc.u_max(), -10e3, 10e3, std::f64::consts::TAU);
    let r = FeasibilityReport {
        altitude_km: a.altitude_km,
        inclination_deg: a.inclination_deg,
        semi_major_axis_km: orbit.semi_major_axis_m() / 1e3,
        period_s: c.period_s,
        density_kg_m3: c.density_kg_m3,
        k1_rad_per_m_s: c.k1_rad_per_m_s,
        k2_rad_per_m_s: c.k2_rad_per_m_s,
        k3_m_per_s: c.k3_m_per_s,
        k4: c.k4,
        draan_per_revolution_deg: c.draan_per_revolution_rad().to_degrees(),
        raan_rate_deg_per_day: orbit.raan_rate_rad_s().to_degrees() * SECONDS_PER_DAY,
        decay_per_orbit_full_drag_m: -full,
        decay_per_orbit_min_drag_m: -min,
        differential_decay_per_orbit_m: min - full,
        minimum_maneuver_one_revolution_orbits_10km: m.orbits,
    };
    if a.json {
        let mut s = serde_json::to_string_pretty(&r).map_err(|e| CliError::new("internal", e.to_string()))?;
        s.push('\n');
        return Ok(s);
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "orbit                 {:.1} km, {:.2}°  (a = {:.3} km, T = {:.1} s)",
        r.altitude_km, r.inclination_deg, r.semi_major_axis_km, r.period_s
    );
    let _ = writeln!(s, "density (Vallado)     {:.4e} kg/m³", r.density_kg_m3);
    let _ = writeln!(s, "k1                    {:.6e} rad/(m·s)", r.k1_rad_per_m_s);
    let _ = writeln!(s, "k2                    {:.6e} rad/(m·s)", r.k2_rad_per_m_s);
    let _ = writeln!(s, "k3                    {:.6e} m/s (full drag)", r.k3_m_per_s);
    let _ = writeln!(s, "k4                    {:.6e}", r.k4);
    let _ = writeln!(s, "ΔΩ per 2π of Δθ       {:.4}°", r.draan_per_revolution_deg);
    let _ = writeln!(s, "nodal rate            {:.4}°/day", r.raan_rate_deg_per_day);
    let _ = writeln!(
        s,
        "decay per orbit       {:.2} m at full drag, {:.2} m at minimum drag, {:.2} m differential",
        r.decay_per_orbit_full_drag_m, r.decay_per_orbit_min_drag_m, r.differential_decay_per_orbit_m
    );
    let _ = writeln!(
        s,
        "one revolution of Δθ  ≥ {:.1} orbits within ±10 km",
        r.minimum_maneuver_one_revolution_orbits_10km
    );
    Ok(s)
}
