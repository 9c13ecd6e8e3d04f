#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Planner benchmarks: the paper's three scenarios and 20 satellites × 1500 orbits, with criterion
//! (`cargo bench -p flight-dynamics --bench planner`; criterion prints "time: [low median high]"),
//! each solved by the structured interior-point method (`<case>/structured`, no clarabel
//! fallback) and by clarabel (`<case>/clarabel`). `DRAGFLEET_BENCH_ONLY=<text>` keeps the
//! benchmarks whose name contains it. `DRAGFLEET_BENCH_REPORT=<n>` first solves each structured
//! case n times and prints its status, iterations, objective (all digits) and median CPU time,
//! to compare runs (`--test` then skips the timing).
//! 100 satellites take minutes per solve, too long for criterion's ten samples: `benches/fleet.rs`
//! times them.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use flight_dynamics::planner::{FormationProblem, PlanRequest, PlannerSettings, Solver};

mod common;
use common::{fleet, request, t};

fn cases() -> Vec<(&'static str, PlanRequest, usize)> {
    vec![
        (
            "paper-lp-2sat",
            request(440.0, 51.5, 10.0, 1500, vec![t(0.0, 2)]),
            20,
        ),
        (
            "iss-line-4sat",
            request(440.0, 51.5, 100.0, 1400, vec![t(0.0, 1), t(0.0, 2), t(0.0, 3)]),
            20,
        ),
        (
            "sso-square-4sat",
            request(550.0, 98.0, 100.0, 5000, vec![t(0.03, 0), t(0.0, 6), t(0.03, 6)]),
            10,
        ),
        ("fleet-20sat-1500", fleet(20), 10),
    ]
}

fn bench(c: &mut Criterion) {
    let only = std::env::var("DRAGFLEET_BENCH_ONLY").ok();
    let mut g = c.benchmark_group("plan");
    for (name, req, samples) in cases() {
        g.sample_size(samples)
            .measurement_time(Duration::from_secs(5))
            .warm_up_time(Duration::from_millis(100));
        let problem = FormationProblem::new(req).expect("valid benchmark problem");
        let structured = PlannerSettings::default();
        let clarabel = PlannerSettings {
            solver: Solver::Clarabel,
            ..PlannerSettings::default()
        };
        for (solver, run) in [("structured", true), ("clarabel", false)] {
            let id = format!("{name}/{solver}");
            if only.as_deref().is_some_and(|o| !id.contains(o)) {
                continue;
            }
            if run && let Some(rep) = std::env::var_os("DRAGFLEET_BENCH_REPORT") {
                // Repeated that many times, with the median of the thread's own CPU time per
                // solve (from /proc: on a shared machine it varies far less than wall time).
                let reps: usize = rep.to_str().and_then(|r| r.parse().ok()).unwrap_or(1).max(1);
                let mut cpu = Vec::with_capacity(reps);
                let mut plan = None;
                for _ in 0..reps {
                    let t = thread_cpu_ns();
                    plan = Some(problem.solve_structured(&structured).expect("solves"));
                    cpu.push(thread_cpu_ns().saturating_sub(t));
                }
                cpu.sort_unstable();
                let plan = plan.expect("solved once");
                eprintln!(
                    "{id}: {} after {} iterations, objective {:.17e}, CPU median {:.3} ms of {reps}",
                    plan.status,
                    plan.iterations,
                    plan.objective,
                    cpu[reps / 2] as f64 * 1e-6
                );
            }
            g.bench_function(&id, |b| {
                b.iter(|| {
                    black_box(if run {
                        problem.solve_structured(&structured).expect("solves")
                    } else {
                        problem.solve(&clarabel).expect("solves")
                    })
                })
            });
        }
    }
    g.finish();
}

/// This thread's CPU time [ns] (Linux's schedstat; 0 where it cannot be read).
fn thread_cpu_ns() -> u64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next().and_then(|v| v.parse().ok()))
        .unwrap_or(0)
}

criterion_group!(benches, bench);
criterion_main!(benches);
