//! `dragfleet`: the command line (see `dragfleet --help`).

use std::process::ExitCode;

fn main() -> ExitCode {
    dragfleet::cli::run()
}
