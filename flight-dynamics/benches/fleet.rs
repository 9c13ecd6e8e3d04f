//! Large-fleet planner timing: median wall time of repeated solves of 20 and 100 satellites ×
//! 1500 orbits (criterion's ten samples would take most of an hour at 100 satellites).
//! `cargo bench -p flight-dynamics --bench fleet [-- RUNS]`, RUNS = 3 by default;
//! `DRAGFLEET_BENCH_SATELLITES=20,100` picks the fleet sizes, `DRAGFLEET_BENCH_SOLVERS=structured,clarabel`
//! the solvers (default both; structured: `solve_structured`, no clarabel fallback). Each line
//! gives the last run's status, iterations, objective (all digits, to compare builds) and residuals.
#![allow(clippy::expect_used)]

mod common;

use std::time::Instant;

use flight_dynamics::planner::{FormationProblem, PlannerSettings, Solver};

fn main() {
    let runs: usize = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(3);
    let sizes: Vec<usize> = std::env::var("DRAGFLEET_BENCH_SATELLITES")
        .unwrap_or_else(|_| "20,100".into())
        .split(',')
        .filter_map(|s| s.trim().parse().ok())
        .collect();
    let solvers: Vec<String> = std::env::var("DRAGFLEET_BENCH_SOLVERS")
        .unwrap_or_else(|_| "structured,clarabel".into())
        .split(',')
        .map(|s| s.trim().to_owned())
        .collect();
    for (n, solver) in sizes
        .iter()
        .flat_map(|&n| solvers.iter().map(move |s| (n, s.as_str())))
    {
        let problem = FormationProblem::new(common::fleet(n)).expect("valid fleet");
        let mut walls = Vec::with_capacity(runs);
        let mut last = None;
        for _ in 0..runs {
            let t0 = Instant::now();
            let plan = if solver == "structured" {
                problem.solve_structured(&PlannerSettings::default())
            } else {
                problem.solve(&PlannerSettings {
                    solver: Solver::Clarabel,
                    ..PlannerSettings::default()
                })
            }
            .expect("solves");
            walls.push(t0.elapsed().as_secs_f64());
            last = Some(plan);
        }
        walls.sort_by(f64::total_cmp);
        let plan = last.expect("at least one run");
        println!(
            "fleet-{n}sat-1500/{solver}: median {:.2} s over {runs} runs (min {:.2}, max {:.2}); status {}, {} iterations, objective {:.17e}, residuals {:.1e} rad {:.1e} m {:.1e}",
            walls[walls.len() / 2],
            walls[0],
            walls[walls.len() - 1],
            plan.status,
            plan.iterations,
            plan.objective,
            plan.residuals.max_dynamics_residual_rad,
            plan.residuals.max_dynamics_residual_m,
            plan.residuals.max_bound_violation
        );
    }
}
