//! The command line: `plan`, `feasibility` and `simulate` for analysts (pure computation over
//! scenario files), `serve` and `migrate` for the service, `account` and `token` for who may
//! use it, `replan` for cron. Commands that touch
//! the service's data call `ops`, like the HTTP API does.
//!
//! A new command gets its arguments and function in a module here and a line in [`Command`].

mod accounts;
mod demo;
mod feasibility;
mod monte_carlo;
mod plan;
mod plots;
mod progress;
mod scenario;
mod service;
mod simulate;

use std::path::Path;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use flight_dynamics::planner::PlanError;

pub use demo::demo_fleet;
pub use scenario::{Scenario, ScenarioError, ValidScenario};

/// The exit codes, as `--help` and the README's "Commands" give them.
const EXIT_CODES: &str = "\
Exit codes:
  0  success
  1  the work failed: invalid input, an infeasible target, the solver, a missing formation
  2  usage: unknown flags or bad values (clap's), a bad configuration file or DRAGFLEET_* variable
  3  the database cannot be reached, opened or migrated (replan: none at that path)
  4  the planner is busy with another formation; retry shortly (replan)";

#[derive(Debug, Parser)]
#[command(
    name = "dragfleet",
    version,
    about = "Propulsion-free formation control by differential drag",
    after_help = EXIT_CODES
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Solve the formation LP of a scenario file.
    #[command(after_help = EXIT_CODES)]
    Plan(plan::PlanArgs),
    /// Linear coefficients and reachable cross-track separation at an orbit.
    #[command(after_help = EXIT_CODES)]
    Feasibility(feasibility::FeasibilityArgs),
    /// Fly a scenario closed-loop through the high-fidelity simulator (its `[simulation]` table).
    #[command(after_help = EXIT_CODES)]
    Simulate(simulate::SimulateArgs),
    /// The service on a fresh database with a simulated sky flying a scenario's fleet through it
    /// (the paper's scenario 1 by default): watch it in the dashboard.
    #[command(after_help = EXIT_CODES)]
    Demo(demo::DemoArgs),
    /// Run the HTTP service (creates and migrates ./dragfleet.db by default).
    #[command(after_help = EXIT_CODES)]
    Serve(service::ServeArgs),
    /// Create the database if missing, apply its migrations and exit.
    #[command(after_help = EXIT_CODES)]
    Migrate(service::DatabaseArgs),
    /// Accounts: create the first admin, people who sign in, service accounts; change roles.
    #[command(after_help = EXIT_CODES)]
    Account(accounts::AccountArgs),
    /// Bearer tokens for tooling and cron: create (shown once), list, revoke.
    #[command(after_help = EXIT_CODES)]
    Token(accounts::TokenArgs),
    /// Plan a formation from its current state and store the plan (for cron); prints one line,
    /// or the plan as JSON with --json. Never creates a database.
    #[command(after_help = EXIT_CODES)]
    Replan(service::ReplanArgs),
}

/// How `dragfleet` exits; the numbers are a contract for cron and scripts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exit {
    /// 1: the work failed (bad input, infeasible, the solver, a missing formation).
    Failed = 1,
    /// 2: the command line or the configuration is wrong (clap exits 2 for its own errors).
    Usage = 2,
    /// 3: the database cannot be reached, opened or migrated.
    Database = 3,
    /// 4: the planner is busy; retry shortly.
    Busy = 4,
}

/// Run the CLI; errors are printed (as JSON too with `--json`) and give the exit code of their
/// [`Exit`] class.
pub fn run() -> ExitCode {
    let cli = Cli::parse();
    let (json, result) = match cli.command {
        Command::Plan(a) => (a.json, plan::plan(&a)),
        Command::Feasibility(a) => (a.json, feasibility::feasibility(&a)),
        Command::Simulate(a) => (a.json, simulate::simulate(&a)),
        Command::Demo(a) => (false, demo::demo(&a)),
        Command::Serve(a) => (false, service::serve(&a)),
        Command::Migrate(a) => (false, service::migrate(&a)),
        Command::Replan(a) => (a.json, service::replan(&a)),
        Command::Account(a) => (false, accounts::account(&a)),
        Command::Token(a) => (false, accounts::token(&a)),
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
            ExitCode::from(e.exit as u8)
        }
    }
}

/// A CLI failure: a stable kind (the `status` of `--json` errors), a sentence naming the field,
/// file or database, and the exit code's class.
#[derive(Debug)]
pub struct CliError {
    kind: &'static str,
    message: String,
    exit: Exit,
}

impl CliError {
    /// A failure of the work, of a kind, with its message (exit code 1).
    pub fn new(kind: &'static str, message: impl Into<String>) -> Self {
        Self {
            kind,
            message: message.into(),
            exit: Exit::Failed,
        }
    }

    /// The same failure in another exit class.
    #[must_use]
    pub fn exit(self, exit: Exit) -> Self {
        Self { exit, ..self }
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
