#![allow(clippy::unwrap_used)]
use flight_dynamics::planner::*;
use flight_dynamics::*;
fn main() {
    let orbit = ReferenceOrbit::from_altitude(440e3, 51.5f64.to_radians()).unwrap();
    let sc = Spacecraft::paper_cubesat();
    let c = LinearCoefficients::new(&orbit, &sc, &ExponentialAtmosphere::vallado()).unwrap();
    let targets: Vec<_> = (1..=3).map(|l| Target { dtheta_f_rad: 0.0, l }).collect();
    let req = PlanRequest { orbit, coefficients: c, n_satellites: 4, u_min: 0.2, u_max: 1.0, da_min_m: -100e3, da_max_m: 100e3, horizon_orbits: 1400, w_theta: 1.0, targets, initial: vec![Default::default(); 3] };
    for grid in [TimeGrid::Uniform, TimeGrid::Graded { fine_orbits: 24, block_steps: 8, max_step_orbits: 32 }] {
        let p = FormationProblem::with_options(req.clone(), PlanOptions { time_grid: grid, enforce_minimum_horizon: false }).unwrap();
        std::fs::write(format!("/tmp/grid_{}.mps", plan_name(&grid)), p.to_free_mps("g")).unwrap();
        let t = std::time::Instant::now();
        let plan = p.solve(&PlannerSettings { max_dynamics_residual_m: 1e-2, max_dynamics_residual_rad: 1e-6, max_bound_violation: 1e-6, ..Default::default() }).unwrap();
        println!("{grid:?}: nodes {} obj {:.6e} {:.3}s maneuver {:?}", plan.node_orbits.len(), plan.objective, t.elapsed().as_secs_f64(), plan.maneuver_orbits);
        println!("  u first 3 orbits: {:?}", (0..4).map(|p| plan.u[p][..3].to_vec()).collect::<Vec<_>>());
        if plan.node_orbits.len() < 200 { dump(&plan); }
        for j in 0..3 { println!("  pair {} max|da| {:.0} final dth {:.4}", j + 2, plan.pairs[j].max_abs_da_m, plan.pairs[j].final_dtheta_rad.to_degrees()); }
    }
}

fn plan_name(g: &TimeGrid) -> &str { match g { TimeGrid::Uniform => "uniform", _ => "graded" } }
#[allow(dead_code)]
fn dump(plan: &Plan) {
    for (k, o) in plan.node_orbits.iter().enumerate().step_by(4) {
        println!("    node {k} orbit {o}: dth4 {:.2} da4 {:.0} u1 {:.2} u4 {:.2}", plan.dtheta_rad[2][k].to_degrees(), plan.da_m[2][k], plan.u[0].get(k).copied().unwrap_or(f64::NAN), plan.u[3].get(k).copied().unwrap_or(f64::NAN));
    }
}
