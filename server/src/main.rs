//! `dragfleet`: the command line (see `dragfleet --help`).

use std::process::ExitCode;

/// mimalloc for every allocation of the process, the bundled SQLite's included (the `override`
/// feature replaces `malloc` and `free`): its per-thread heaps spare the many short-lived buffers
/// of concurrent requests (each row's values, JSON bodies) the contention of glibc's arenas. The
/// load bench, alternating the two builds at 500 requests/s: 0.94 against 1.01 cores of server
/// CPU, for a resident set about twice as large after the load (tens of MiB: freed pages are
/// kept for reuse).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> ExitCode {
    dragfleet::cli::run()
}
