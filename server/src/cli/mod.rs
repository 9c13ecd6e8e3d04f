//! The command line: `plan`, `feasibility` and `simulate` for analysts (pure computation over
//! scenario files), `serve` and `migrate` for the service, `replan` for cron. Commands that touch
//! the service's data call `ops`, like the HTTP API does.
//!
//! A new command gets its arguments and function in a module here and a line in [`Command`].

mod feasibility;
mod plan;
mod plots;
mod scenario;
mod service;
mod simulate;

use std::path::Path;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use flight_dynamics::planner::PlanError;

pub use scenario::{Scenario, ScenarioError, ValidScenario};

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
    Plan(plan::PlanArgs),
    /// Linear coefficients and reachable cross-track separation at an orbit.
    Feasibility(feasibility::FeasibilityArgs),
    /// Fly a scenario closed-loop through the high-fidelity simulator (its `[simulation]` table).
    Simulate(simulate::SimulateArgs),
    /// Run the HTTP service (creates and migrates ./dragfleet.db by default).
    Serve(service::ServiceArgs),
    /// Apply database migrations and exit.
    Migrate(service::ServiceArgs),
    /// Run the planner for a formation from its current state and store the plan (for cron).
    Replan(service::ReplanArgs),
}

/// Run the CLI; errors are printed (as JSON with `--json`) and give a non-zero exit code.
pub fn run() -> ExitCode {
    let cli = Cli::parse();
    let (json, result) = match cli.command {
        Command::Plan(a) => (a.json, plan::plan(&a)),
        Command::Feasibility(a) => (a.json, feasibility::feasibility(&a)),
        Command::Simulate(a) => (a.json, simulate::simulate(&a)),
        Command::Serve(a) => (false, service::serve(&a)),
        Command::Migrate(a) => (false, service::migrate(&a)),
        Command::Replan(a) => (true, service::replan(&a)),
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

/// A CLI failure: a stable kind and a message naming the field or file.
#[derive(Debug)]
pub struct CliError {
    kind: &'static str,
    message: String,
}

impl CliError {
    /// A failure of a kind, with its message.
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

/// A scenario file, parsed (not yet validated).
fn read_scenario(path: &Path) -> Result<Scenario, CliError> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        CliError::new(
            "io_error",
            format!("cannot read scenario {}: {e}", path.display()),
        )
    })?;
    Scenario::from_toml(&text).map_err(|e| CliError::new("invalid_input", format!("{}: {e}", path.display())))
}

/// Write an output file, the path named on failure.
fn write_file(path: &Path, contents: &str) -> Result<(), CliError> {
    std::fs::write(path, contents)
        .map_err(|e| CliError::new("io_error", format!("cannot write {}: {e}", path.display())))
}
