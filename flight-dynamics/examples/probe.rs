use flight_dynamics::planner::*;
use flight_dynamics::*;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).map_or(2, |s| s.parse().unwrap());
    let horizon: usize = args.get(2).map_or(1500, |s| s.parse().unwrap());
    let w: f64 = args.get(3).map_or(1.0, |s| s.parse().unwrap());
    let da: f64 = args.get(4).map_or(10e3, |s| s.parse().unwrap());
    let orbit = ReferenceOrbit::from_altitude(440e3, 51.5f64.to_radians()).unwrap();
    let sc = Spacecraft::paper_cubesat();
    let c = LinearCoefficients::new(&orbit, &sc, &ExponentialAtmosphere::vallado()).unwrap();
    let targets: Vec<_> = (0..n - 1).map(|j| planner::Target { dtheta_f_rad: if n == 2 {0.0} else {(j as f64 * 0.37) % 1.0}, l: if n == 2 { 2 } else { (j % 4) as i64 } }).collect();
    let req = PlanRequest { orbit, coefficients: c, n_satellites: n, u_min: 0.2, u_max: 1.0, da_min_m: -da, da_max_m: da, horizon_orbits: horizon, w_theta: w, targets, initial: vec![Default::default(); n - 1] };
    let p = FormationProblem::new(req).unwrap();
    let s = PlannerSettings { verbose: std::env::var("V").is_ok(), max_dynamics_residual_rad: 1.0, max_dynamics_residual_m: 1e9, max_bound_violation: 1.0, max_iter: 300, ..Default::default() };
    let t = std::time::Instant::now();
    match p.solve(&s) {
        Ok(plan) => {
            println!("status {} obj {:.9e} it {} solve {:.2}s wall {:.2}s res {:?} maneuver {:?}", plan.status, plan.objective, plan.iterations, plan.solve_time_s, t.elapsed().as_secs_f64(), plan.residuals, plan.maneuver_orbits);
            for pr in plan.pairs.iter().take(4) { println!("{:?}", pr); }
            let mut at = 0; let mut tot = 0;
            for up in &plan.u { for &v in up { tot += 1; if (v-0.2).abs() < 1e-4 || (v-1.0).abs()<1e-4 { at += 1; } } }
            println!("bang-bang fraction {}", at as f64 / tot as f64);
        }
        Err(e) => println!("error {e}"),
    }
}
