//! `dragfleet`: ground software for propulsion-free formation control by differential drag.

mod cli;
mod plots;
mod scenario;
mod simulate;

use std::process::ExitCode;

fn main() -> ExitCode {
    cli::run()
}
