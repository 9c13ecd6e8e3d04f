//! `dragfleet demo`: the service on a fresh database and a simulated sky flying a scenario's
//! fleet through it (scenario 1 of the paper by default), so that a newcomer sees the whole
//! operational path work: tracking → mean elements → plans → approval → uplinked commands →
//! flown → new tracking. The dashboard shows it live; the service keeps serving after the sky
//! stops, until Ctrl-C.

use std::collections::BTreeSet;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;

use clap::Args;

use flight_dynamics::propagator::DensityScale;

use super::scenario::{Scenario, ScenarioError};
use super::service::setup;
use super::{CliError, Exit, read_scenario};
use crate::demo::{DEMO_ADMIN, DemoService};
use crate::server::{open_failure, open_store};
use crate::twin::{Faults, Fleet, MemberTarget, Twin, TwinReport, TwinSample, TwinSettings};

/// Scenario 1 of the paper (the ISS line), built in so that the demo needs no file.
const SCENARIO_1: &str = include_str!("../../../scenarios/iss-line-4sat.toml");

#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Scenario TOML file (default: the paper's scenario 1, four CubeSats deployed from the ISS
    /// spreading into a line in RAAN).
    scenario: Option<PathBuf>,
    /// Simulated time per wall-clock time (20000: a day every 4.3 s), or `max` for as fast as the
    /// machine goes.
    #[arg(long, default_value = "20000")]
    speed: String,
    /// Simulated days to fly (the scenario-1 formation forms in about 80).
    #[arg(long, default_value_t = 90.0)]
    days: f64,
    /// Listen address.
    #[arg(long, default_value = "127.0.0.1:8080")]
    bind: SocketAddr,
    /// Database URL; it must hold no satellites yet (default: a fresh SQLite file in the
    /// system's temporary directory).
    #[arg(long, value_name = "URL")]
    database_url: Option<String>,
    /// Exit when the sky stops instead of serving on.
    #[arg(long)]
    exit: bool,
    /// Fault: true density / model density (the scenario's `density_scale` otherwise).
    #[arg(long, value_name = "FACTOR")]
    density_scale: Option<f64>,
    /// Fault: the Nth command plan (1 = the first) is never uplinked. Repeatable.
    #[arg(long, value_name = "N")]
    skip_uplink: Vec<usize>,
    /// Fault: the Nth command plan is exported but rejected on board. Repeatable.
    #[arg(long, value_name = "N")]
    reject_uplink: Vec<usize>,
    /// Fault: the Nth command plan is uplinked H hours after its window opened (N:H).
    #[arg(long, value_name = "N:H")]
    late_uplink: Option<String>,
    /// Fault: no tracking from day A to day B (A:B). Repeatable.
    #[arg(long, value_name = "A:B")]
    missed_tracking: Vec<String>,
    /// Fault: this satellite ignores every command. Repeatable.
    #[arg(long, value_name = "NAME")]
    ignore_commands: Vec<String>,
    /// GPS noise, 1-σ per axis [m] (the velocity noise is a thousandth of it per second).
    #[arg(long, default_value_t = 5.0)]
    noise_m: f64,
}

/// The twin's fleet of a scenario: its satellites (chief first), targets, orbit and its
/// simulation's atmosphere, deployment and start.
pub fn demo_fleet(scenario: &Scenario) -> Result<Fleet, ScenarioError> {
    let (valid, cfg) = scenario.simulation_config()?;
    let p = &scenario.planner;
    Ok(Fleet {
        name: valid.name.clone(),
        names: valid.names.clone(),
        spacecraft: valid.spacecraft,
        targets: cfg
            .targets
            .iter()
            .map(|t| MemberTarget {
                dtheta_f_deg: t.dtheta_f_rad.to_degrees(),
                l: t.l,
            })
            .collect(),
        initial: cfg.initial,
        dispersion: cfg.dispersion,
        epoch: cfg.epoch,
        atmosphere: cfg.atmosphere.clone(),
        density_scale: cfg.density_scale,
        area_scales: cfg.area_scales.clone(),
        da_min_km: p.da_min_km,
        da_max_km: p.da_max_km,
        horizon_orbits: cfg.horizon_orbits as i64,
        w_theta: cfg.w_theta,
        k4: valid.request.coefficients.k4,
    })
}

fn invalid(field: &str, reason: impl std::fmt::Display) -> CliError {
    CliError::new("invalid_input", format!("{field}: {reason}")).exit(Exit::Usage)
}

/// `X:Y`, each side parsed.
fn pair<X: std::str::FromStr, Y: std::str::FromStr>(text: &str) -> Option<(X, Y)> {
    let (x, y) = text.split_once(':')?;
    Some((x.trim().parse().ok()?, y.trim().parse().ok()?))
}

fn settings(a: &DemoArgs) -> Result<TwinSettings, CliError> {
    let speed = match a.speed.as_str() {
        "max" => None,
        s => match s.parse::<f64>() {
            Ok(v) if v.is_finite() && v > 0.0 => Some(v),
            _ => {
                return Err(invalid(
                    "--speed",
                    format!("must be a positive number or max, got {s:?}"),
                ));
            }
        },
    };
    if !(a.days.is_finite() && a.days > 0.0 && a.days <= 3650.0) {
        return Err(invalid(
            "--days",
            format!("must be within (0, 3650], got {}", a.days),
        ));
    }
    if !(a.noise_m.is_finite() && (0.0..=1000.0).contains(&a.noise_m)) {
        return Err(invalid(
            "--noise-m",
            format!("must be within [0, 1000], got {}", a.noise_m),
        ));
    }
    let mut gaps = Vec::new();
    for g in &a.missed_tracking {
        match pair::<f64, f64>(g) {
            Some((x, y)) if x.is_finite() && y.is_finite() && x < y => gaps.push((x, y)),
            _ => {
                return Err(invalid(
                    "--missed-tracking",
                    format!("must be FROM:TO days with FROM < TO, got {g:?}"),
                ));
            }
        }
    }
    let late_uplink_h = match a.late_uplink.as_deref().map(|t| (t, pair::<usize, f64>(t))) {
        None => None,
        Some((_, Some((n, h)))) if n >= 1 && h.is_finite() && h > 0.0 => Some((n, h)),
        Some((text, _)) => {
            return Err(invalid(
                "--late-uplink",
                format!("must be N:HOURS with N ≥ 1 and HOURS > 0, got {text:?}"),
            ));
        }
    };
    let mut s = TwinSettings {
        speed,
        faults: Faults {
            tracking_gaps_days: gaps,
            skipped_uplinks: a.skip_uplink.iter().copied().collect(),
            rejected_uplinks: a.reject_uplink.iter().copied().collect(),
            late_uplink_h,
            ignoring: a.ignore_commands.iter().cloned().collect::<BTreeSet<_>>(),
        },
        ..TwinSettings::default()
    };
    s.noise.position_sigma_m = a.noise_m;
    s.noise.velocity_sigma_m_s = a.noise_m / 1000.0;
    Ok(s)
}

fn day_line(s: &TwinSample, r: &TwinReport) -> String {
    let pairs: Vec<String> = s
        .pairs
        .iter()
        .map(|p| {
            format!(
                "Δθ err {:+7.2}° ΔΩ {:+.3}° (→ {:+.3}°)",
                p.dtheta_error_deg, p.draan_deg, p.draan_target_deg
            )
        })
        .collect();
    let held = if r.settled() { "  formation reached" } else { "" };
    format!(
        "day {:5.1}  {:.1} km  {}  uplinks {}{held}",
        s.t_days,
        s.chief_altitude_km,
        pairs.join(" | "),
        r.uplinks
    )
}

/// `dragfleet demo`.
pub fn demo(a: &DemoArgs) -> Result<String, CliError> {
    let scenario = match &a.scenario {
        Some(p) => read_scenario(p)?,
        None => Scenario::from_toml(SCENARIO_1).map_err(|e| CliError::new("internal", e.to_string()))?,
    };
    let mut fleet = demo_fleet(&scenario).map_err(|e| CliError::new("invalid_input", e.to_string()))?;
    if let Some(f) = a.density_scale {
        if !(f.is_finite() && f > 0.0) {
            return Err(invalid(
                "--density-scale",
                format!("must be a positive number, got {f}"),
            ));
        }
        fleet.density_scale = DensityScale::Constant(f);
    }
    for name in &a.ignore_commands {
        if !fleet.names.contains(name) {
            return Err(invalid(
                "--ignore-commands",
                format!(
                    "no satellite {name:?} in the scenario ({})",
                    fleet.names.join(", ")
                ),
            ));
        }
    }
    let settings = settings(a)?;
    let (_, rt) = setup(None, false, None, None)?;
    let url = match &a.database_url {
        Some(u) => u.clone(),
        None => {
            let stamp = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_secs())
                .unwrap_or_default();
            let path = std::env::temp_dir().join(format!("dragfleet-demo-{}-{stamp}.db", std::process::id()));
            format!("sqlite://{}", path.display())
        }
    };
    let days = a.days;
    let serve_on = !a.exit;
    rt.block_on(async move {
        // The day lines are the demo's output; the service's routine logs would drown them.
        crate::server::init_logging("warn,sqlx=warn");
        let store = open_store(&url)
            .await
            .map_err(|e| CliError::new("database", e.to_string()).exit(Exit::Database))?;
        let existing = store
            .list_satellites()
            .await
            .map_err(|e| CliError::new("database", open_failure(&url, &e)).exit(Exit::Database))?;
        if !existing.is_empty() {
            return Err(invalid(
                "--database-url",
                format!("the demo needs a database without satellites; this one has {}", existing.len()),
            ));
        }
        let service = DemoService::start(Arc::clone(&store), &fleet.epoch, a.bind)
            .await
            .map_err(|e| CliError::new("io_error", e.to_string()))?;
        println!(
            "dragfleet demo: {} ({} satellites) on http://{}/ — sign in as {DEMO_ADMIN} / {}\n  database {}; the sky posts GPS tracking every 6 h, the demo operator approves and uplinks each command plan (marked demo in the audit log); tick Live in the dashboard's header to follow it",
            fleet.name,
            fleet.names.len(),
            service.addr,
            service.admin_password,
            crate::server::redact(&url)
        );
        let mut twin = Twin::new(fleet, settings, service.sky_client(), service.operator_client())
            .map_err(|e| CliError::new("invalid_input", e.to_string()))?;
        let mut show = |s: &TwinSample, r: &TwinReport| println!("{}", day_line(s, r));
        let report = twin
            .run(&service, days, &mut show)
            .await
            .map_err(|e| CliError::new("demo_failed", e.to_string()))?;
        let w = report.wall;
        println!(
            "the sky stopped after {:.1} simulated days in {:.1} s wall (propagation {:.1} s, scheduler {:.1} s, tracking ingest {:.1} s, operations {:.1} s, measuring {:.1} s, waiting {:.1} s); {}",
            report.days,
            w.total_s,
            w.propagation_s,
            w.scheduler_s,
            w.tracking_s,
            w.operations_s,
            w.measuring_s,
            w.waiting_s,
            match report.t_f_days {
                Some(t) => format!("formation reached on day {t:.1}"),
                None => "formation not reached".into(),
            }
        );
        for e in &report.events {
            if e.contains("fault") || e.contains("not ") {
                println!("  {e}");
            }
        }
        if serve_on {
            println!("still serving on http://{}/ (Ctrl-C to stop)", service.addr);
            let _ = tokio::signal::ctrl_c().await;
        }
        service.stop().await;
        Ok(String::new())
    })
}
