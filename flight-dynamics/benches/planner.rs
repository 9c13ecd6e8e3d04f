#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Planner benchmarks: the paper's three scenarios and 20 satellites × 1500 orbits, with criterion
//! (`cargo bench -p flight-dynamics --bench planner`; criterion prints "time: [low median high]"),
//! each solved by the structured interior-point method (`<case>/structured`, no clarabel
//! fallback) and by clarabel (`<case>/clarabel`). `DRAGFLEET_BENCH_ONLY=<text>` keeps the
//! benchmarks whose name contains it.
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

criterion_group!(benches, bench);
criterion_main!(benches);
