//! `dragfleet simulate --monte-carlo N`: the closed loop flown N times with what the plan cannot
//! know drawn at random, summarized as a success rate, the t_f distribution and the final Δθ and
//! ΔΩ errors; with `--out`, every run as CSV and the distributions as SVG.

use clap::Args;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;

use flight_dynamics::constants::SECONDS_PER_DAY;
use flight_dynamics::monte_carlo::{
    MonteCarlo, MonteCarloError, MonteCarloResult, MonteCarloSettings, MonteCarloSummary, Quantiles,
};
use flight_dynamics::simulation::SimulationConfig;

use super::plots::{Series, line_chart};
use super::progress::{self, Progress};
use super::scenario::ValidScenario;
use super::{CliError, write_file};

/// What a campaign draws (with `--monte-carlo N`).
#[derive(Debug, Args)]
pub struct MonteCarloArgs {
    /// Fly the closed loop N times with random density, area errors, tracking noise, deployment
    /// dispersion and lost uplinks (plus once as given), and report the spread.
    #[arg(long, value_name = "N")]
    pub monte_carlo: Option<usize>,
    /// Seed of the campaign (run k depends only on it and k).
    #[arg(long, default_value_t = 1, requires = "monte_carlo")]
    seed: u64,
    /// Density error at the start, uniform in [1 − s, 1 + s] (0: the scenario's own).
    #[arg(long, default_value_t = 0.3, value_name = "S", requires = "monte_carlo")]
    density_spread: f64,
    /// Keep the density error constant (by default it moves with the solar cycle, random phase,
    /// and the Sun's 27-day rotation).
    #[arg(long, requires = "monte_carlo")]
    no_solar_activity: bool,
    /// Each satellite's drag-area error, uniform in [1 − s, 1 + s].
    #[arg(long, default_value_t = 0.15, value_name = "S", requires = "monte_carlo")]
    area_spread: f64,
    /// GPS tracking noise, 1-σ per axis [m].
    #[arg(long, default_value_t = 5.0, value_name = "M", requires = "monte_carlo")]
    gps_sigma_m: f64,
    /// GPS tracking noise, 1-σ per axis [m/s].
    #[arg(long, default_value_t = 0.005, value_name = "M_S", requires = "monte_carlo")]
    gps_sigma_m_s: f64,
    /// Deployment dispersion, 1-σ velocity per axis [m/s].
    #[arg(long, default_value_t = 0.05, value_name = "M_S", requires = "monte_carlo")]
    dispersion_m_s: f64,
    /// Probability that a satellite's uplink of a re-plan is lost (it keeps flying the plan it
    /// holds).
    #[arg(long, default_value_t = 0.05, value_name = "P", requires = "monte_carlo")]
    missed_uplinks: f64,
    /// Worker threads (default: every core).
    #[arg(long, requires = "monte_carlo")]
    threads: Option<usize>,
    /// Fly every draw twice, planned with the model's k3 and with each satellite's estimated drag
    /// factor, and report both.
    #[arg(long, requires = "monte_carlo")]
    pub compare_estimation: bool,
}

impl MonteCarloArgs {
    /// The campaign's settings.
    pub fn settings(&self, runs: usize, estimate_drag: bool) -> MonteCarloSettings {
        MonteCarloSettings {
            runs,
            seed: self.seed,
            density_spread: self.density_spread,
            solar_activity: !self.no_solar_activity,
            area_spread: self.area_spread,
            position_sigma_m: self.gps_sigma_m,
            velocity_sigma_m_s: self.gps_sigma_m_s,
            dispersion_m_s: self.dispersion_m_s,
            missed_uplink_probability: self.missed_uplinks,
            estimate_drag,
            threads: self
                .threads
                .unwrap_or_else(|| MonteCarloSettings::default().threads),
        }
    }
}

/// The command-line flag of a setting the campaign refused.
fn flag(e: &MonteCarloError) -> &'static str {
    match e.field {
        "runs" => "--monte-carlo",
        "threads" => "--threads",
        "density_spread" => "--density-spread",
        "area_spread" => "--area-spread",
        "position_sigma_m" => "--gps-sigma-m",
        "velocity_sigma_m_s" => "--gps-sigma-m-s",
        "dispersion_m_s" => "--dispersion-m-s",
        "missed_uplink_probability" => "--missed-uplinks",
        _ => "--monte-carlo",
    }
}

#[derive(Debug, Serialize)]
struct QuantilesOut {
    p5: f64,
    p50: f64,
    p95: f64,
    max: f64,
}

impl QuantilesOut {
    fn scaled(q: Option<Quantiles>, k: f64) -> Option<Self> {
        q.map(|q| Self {
            p5: q.p5 * k,
            p50: q.p50 * k,
            p95: q.p95 * k,
            max: q.max * k,
        })
    }
}

#[derive(Debug, Serialize)]
struct SummaryOut {
    runs: usize,
    succeeded: usize,
    success_rate: f64,
    window_ended: usize,
    failed: usize,
    t_f_days: Option<QuantilesOut>,
    dtheta_error_deg: Option<QuantilesOut>,
    draan_error_deg: Option<QuantilesOut>,
    drag_estimate_error: Option<QuantilesOut>,
    drag_estimate_z: Option<QuantilesOut>,
}

impl SummaryOut {
    fn of(s: &MonteCarloSummary) -> Self {
        Self {
            runs: s.runs,
            succeeded: s.succeeded,
            success_rate: s.succeeded as f64 / s.runs.max(1) as f64,
            window_ended: s.window_ended,
            failed: s.failed,
            t_f_days: QuantilesOut::scaled(s.t_f_s, 1.0 / SECONDS_PER_DAY),
            dtheta_error_deg: QuantilesOut::scaled(s.dtheta_error_rad, 1.0_f64.to_degrees()),
            draan_error_deg: QuantilesOut::scaled(s.draan_error_rad, 1.0_f64.to_degrees()),
            drag_estimate_error: QuantilesOut::scaled(s.drag_estimate_error, 1.0),
            drag_estimate_z: QuantilesOut::scaled(s.drag_estimate_z, 1.0),
        }
    }
}

#[derive(Debug, Serialize)]
struct CampaignReport<'a> {
    scenario: String,
    settings: &'a MonteCarloSettings,
    nominal_t_f_days: Option<f64>,
    nominal_stop: Option<flight_dynamics::simulation::StopReason>,
    summary: SummaryOut,
    wall_time_s: f64,
    runs: &'a [flight_dynamics::monte_carlo::RunOutcome],
}

/// Run the campaign (twice, without and with drag estimation, if `compare`) and render it
/// (table, or JSON), writing `out` if asked.
pub fn run(
    settings: MonteCarloSettings,
    compare: bool,
    valid: &ValidScenario,
    cfg: &SimulationConfig,
    json: bool,
    out: Option<&Path>,
) -> Result<String, CliError> {
    let variants = if compare {
        vec![false, true]
    } else {
        vec![settings.estimate_drag]
    };
    let show = progress::wanted(json);
    let mut results = Vec::with_capacity(variants.len());
    for estimate_drag in variants {
        let s = MonteCarloSettings {
            estimate_drag,
            ..settings
        };
        let campaign = MonteCarlo::new(cfg.clone(), s)
            .map_err(|e| CliError::new("invalid_input", format!("{}: {}", flag(&e), e.reason)))?;
        let what = if estimate_drag {
            "run (estimated drag)"
        } else {
            "run"
        };
        let bar = Progress::bar(show, s.runs as u64 + 1, what);
        let result = campaign.run(&|done, total| {
            bar.update(done as u64, total as u64, format!("{} threads", s.threads));
        });
        drop(bar);
        results.push((s, result));
    }
    if let Some(dir) = out {
        write_outputs(dir, valid, &results)?;
    }
    let reports: Vec<CampaignReport<'_>> = results
        .iter()
        .map(|(s, result)| CampaignReport {
            scenario: valid.name.clone(),
            settings: s,
            nominal_t_f_days: result.nominal.t_f_s.map(|t| t / SECONDS_PER_DAY),
            nominal_stop: result.nominal.stop,
            summary: SummaryOut::of(&result.summary),
            wall_time_s: result.wall_time_s,
            runs: &result.runs,
        })
        .collect();
    if json {
        let value = match reports.as_slice() {
            [one] => serde_json::to_value(one),
            [without, with] => serde_json::to_value(Comparison {
                scenario: valid.name.clone(),
                without_estimation: without,
                with_estimation: with,
            }),
            _ => unreachable!("one or two campaigns"),
        };
        let mut s = value
            .and_then(|v| serde_json::to_string_pretty(&v))
            .map_err(|e| CliError::new("internal", e.to_string()))?;
        s.push('\n');
        return Ok(s);
    }
    Ok(reports.iter().map(table).collect::<Vec<_>>().join("\n"))
}

/// `--compare-estimation`: the same draws planned both ways.
#[derive(Debug, Serialize)]
struct Comparison<'a> {
    scenario: String,
    without_estimation: &'a CampaignReport<'a>,
    with_estimation: &'a CampaignReport<'a>,
}

fn table(r: &CampaignReport<'_>) -> String {
    let s0 = r.settings;
    let mut s = String::new();
    let _ = writeln!(s, "scenario      {}  (Monte Carlo, seed {})", r.scenario, s0.seed);
    let _ = writeln!(
        s,
        "drawn         density ×[{:.2}, {:.2}]{}, area ×[{:.2}, {:.2}], GPS {} m / {} m/s,\n              dispersion {} m/s, uplinks lost {:.0}%\nplanned with  {}",
        1.0 - s0.density_spread,
        1.0 + s0.density_spread,
        if s0.solar_activity {
            " moving with the solar cycle and rotation"
        } else {
            ""
        },
        1.0 - s0.area_spread,
        1.0 + s0.area_spread,
        s0.position_sigma_m,
        s0.velocity_sigma_m_s,
        s0.dispersion_m_s,
        100.0 * s0.missed_uplink_probability,
        if s0.estimate_drag {
            "each satellite's drag factor estimated from its tracking"
        } else {
            "the model's k3 for every satellite"
        }
    );
    let _ = writeln!(
        s,
        "nominal       {}",
        r.nominal_t_f_days
            .map_or_else(|| format!("{:?}", r.nominal_stop), |d| format!("t_f {d:.1} days"))
    );
    let m = &r.summary;
    let _ = writeln!(
        s,
        "runs          {}: {} established ({:.0}%), {} window ended, {} failed  ({:.1} s on {} threads)",
        m.runs,
        m.succeeded,
        100.0 * m.success_rate,
        m.window_ended,
        m.failed,
        r.wall_time_s,
        s0.threads
    );
    // Why runs failed, most common first (the same failure at different instants counts once
    // per cause: the text after the time).
    let mut causes: Vec<(String, usize)> = Vec::new();
    for run in r.runs {
        if let Some(e) = &run.error {
            let cause = e.split_once(": ").map_or(e.as_str(), |(_, c)| c).to_owned();
            match causes.iter_mut().find(|(c, _)| *c == cause) {
                Some((_, k)) => *k += 1,
                None => causes.push((cause, 1)),
            }
        }
    }
    causes.sort_by_key(|c| std::cmp::Reverse(c.1));
    for (cause, k) in &causes {
        let _ = writeln!(s, "failed ×{k:<5}  {cause}");
    }
    let _ = writeln!(
        s,
        "\n{:<22} {:>10} {:>10} {:>10} {:>10}",
        "", "p5", "median", "p95", "max"
    );
    let row = |s: &mut String, name: &str, q: &Option<QuantilesOut>, digits: usize| {
        if let Some(q) = q {
            let _ = writeln!(
                s,
                "{name:<22} {:>10.digits$} {:>10.digits$} {:>10.digits$} {:>10.digits$}",
                q.p5, q.p50, q.p95, q.max
            );
        } else {
            let _ = writeln!(s, "{name:<22} {:>10}", "—");
        }
    };
    row(&mut s, "t_f [days]", &m.t_f_days, 1);
    row(&mut s, "|Δθ − Δθ*| [deg]", &m.dtheta_error_deg, 4);
    row(&mut s, "|ΔΩ − nominal| [deg]", &m.draan_error_deg, 4);
    if s0.estimate_drag {
        row(&mut s, "|f̂ − f| (drag factor)", &m.drag_estimate_error, 4);
        row(&mut s, "|f̂ − f| / σ", &m.drag_estimate_z, 2);
    }
    s
}

fn write_outputs(
    dir: &Path,
    v: &ValidScenario,
    campaigns: &[(MonteCarloSettings, MonteCarloResult)],
) -> Result<(), CliError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::new("io_error", format!("cannot create {}: {e}", dir.display())))?;
    let mut csv = String::from(
        "estimate_drag,run,density_scale,solar_cycle_phase_deg,stop,t_f_days,replans,uplinks_missed",
    );
    for name in &v.names {
        let _ = write!(csv, ",{name}_area_scale");
    }
    for name in &v.names[1..] {
        let _ = write!(csv, ",{name}_dtheta_error_deg,{name}_draan_error_deg");
    }
    for name in &v.names {
        let _ = write!(csv, ",{name}_drag_factor,{name}_drag_sigma,{name}_drag_truth");
    }
    csv.push('\n');
    for (settings, r) in campaigns {
        for run in &r.runs {
            let d = &run.draw;
            let stop = run
                .stop
                .map_or_else(|| "failed".to_owned(), |s| format!("{s:?}").to_lowercase());
            let _ = write!(
                csv,
                "{},{},{:.6},{},{stop},{},{},{}",
                settings.estimate_drag,
                d.run,
                d.density_scale,
                d.solar_cycle_phase_rad
                    .map_or_else(String::new, |p| format!("{:.3}", p.to_degrees())),
                run.t_f_s
                    .map_or_else(String::new, |t| format!("{:.4}", t / SECONDS_PER_DAY)),
                run.replans,
                run.uplinks_missed
            );
            for p in 0..v.names.len() {
                let _ = write!(
                    csv,
                    ",{}",
                    d.area_scales
                        .get(p)
                        .map_or_else(|| "1".to_owned(), |a| format!("{a:.6}"))
                );
            }
            let cell = |x: Option<f64>| x.map_or_else(String::new, |e| format!("{e:.6}"));
            for j in 0..v.names.len() - 1 {
                let _ = write!(
                    csv,
                    ",{},{}",
                    cell(run.dtheta_error_rad.get(j).map(|e| e.to_degrees())),
                    cell(run.draan_error_rad.get(j).map(|e| e.to_degrees()))
                );
            }
            for p in 0..v.names.len() {
                let e = run.drag_estimates.get(p).copied().flatten();
                let _ = write!(
                    csv,
                    ",{},{},{}",
                    cell(e.map(|e| e.factor)),
                    cell(e.map(|e| e.sigma)),
                    cell(e.map(|e| e.truth))
                );
            }
            csv.push('\n');
        }
    }
    write_file(&dir.join("runs.csv"), &csv)?;
    // Empirical CDFs over `of` values: the fraction of `of` at or below each (so runs that never
    // got there keep a curve below 1).
    let cdf = |values: Vec<f64>, of: usize, label: String| -> Series {
        let mut v = values;
        v.sort_by(f64::total_cmp);
        let n = of.max(1) as f64;
        Series {
            label,
            points: v
                .iter()
                .enumerate()
                .flat_map(|(k, x)| [(*x, k as f64 / n), (*x, (k + 1) as f64 / n)])
                .collect(),
        }
    };
    let label = |s: &MonteCarloSettings, what: &str| {
        if campaigns.len() == 1 {
            what.to_owned()
        } else if s.estimate_drag {
            format!("{what}, est. drag")
        } else {
            format!("{what}, model k3")
        }
    };
    let mut t_f_series = Vec::new();
    let mut error_series = Vec::new();
    let runs = campaigns.first().map_or(0, |(_, r)| r.runs.len());
    for (s, r) in campaigns {
        let ok: Vec<_> = r.runs.iter().filter(|x| x.succeeded()).collect();
        let t_f: Vec<f64> = ok
            .iter()
            .filter_map(|x| x.t_f_s)
            .map(|t| t / SECONDS_PER_DAY)
            .collect();
        t_f_series.push(cdf(t_f, r.runs.len(), label(s, "established")));
        let dth: Vec<f64> = ok
            .iter()
            .flat_map(|x| x.dtheta_error_rad.iter().map(|e| e.abs().to_degrees()))
            .collect();
        let dom: Vec<f64> = ok
            .iter()
            .flat_map(|x| x.draan_error_rad.iter().map(|e| e.abs().to_degrees()))
            .collect();
        let (nth, nom) = (dth.len(), dom.len());
        error_series.push(cdf(dth, nth, label(s, "|Δθ − Δθ*|")));
        error_series.push(cdf(dom, nom, label(s, "|ΔΩ − nom.|")));
    }
    let figs = [
        (
            "t_f_cdf.svg",
            line_chart(
                &format!("{}: fraction of {runs} runs established by t_f", v.name),
                "t_f [days]",
                "fraction of runs",
                &t_f_series,
            ),
        ),
        (
            "errors_cdf.svg",
            line_chart(
                &format!("{}: final errors of every member of the runs established", v.name),
                "error [deg]",
                "fraction",
                &error_series,
            ),
        ),
    ];
    for (name, svg) in figs {
        write_file(&dir.join(name), &svg)?;
    }
    Ok(())
}
