//! Propagation speed: one satellite, J2..J6 + co-rotating drag (Vallado), RKF7(8) at the closed
//! loop's tolerances (rel 1e-10, abs 1 mm), 200 orbits at 440 km, alternating attitude every half
//! orbit. Prints the median over RUNS (default 5) of orbits propagated per second.
//! `cargo bench -p flight-dynamics --bench propagation [-- RUNS]`
#![allow(clippy::expect_used)]

use std::sync::Arc;
use std::time::Instant;

use flight_dynamics::forces::ZonalGravity;
use flight_dynamics::integrator::IntegratorSettings;
use flight_dynamics::propagator::{AttitudeMode, DensityScale, DragModel, ForceModel, Propagator};
use flight_dynamics::simulation::deployment;
use flight_dynamics::{ExponentialAtmosphere, Spacecraft};

fn main() {
    let runs: usize = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(5);
    let sc = Spacecraft::paper_cubesat();
    let b = sc.drag_area_per_mass_m2_kg();
    let forces = ForceModel {
        gravity: ZonalGravity::j2_to_j6(),
        drag: Some(DragModel {
            atmosphere: Arc::new(ExponentialAtmosphere::vallado()),
            density_scale: DensityScale::Constant(1.0),
            // MJD 60000 (TT) is 2023-02-25T00:00:00 TT.
            epoch: flight_dynamics::time::Epoch::parse_in(
                "2023-02-25T00:00:00",
                flight_dynamics::time::TimeScale::Tt,
            )
            .expect("a valid epoch"),
        }),
    };
    let settings = IntegratorSettings {
        rel_tol: 1e-10,
        abs_tol_m: 1e-3,
        ..IntegratorSettings::default()
    };
    let el = deployment(440e3, 0.005, 51.5_f64.to_radians());
    let period = std::f64::consts::TAU * (el.a_m.powi(3) / flight_dynamics::constants::MU_EARTH_M3_S2).sqrt();
    let orbits = 200;
    let mut rates = Vec::new();
    let mut steps = 0;
    for _ in 0..runs {
        let mut prop = Propagator::new(forces.clone(), settings, b, 0.2 * b).expect("propagator");
        let mut s = el.to_cartesian();
        let t0 = Instant::now();
        for k in 0..orbits {
            let t = k as f64 * period;
            s = prop
                .propagate_schedule(
                    &s,
                    t,
                    t + period,
                    AttitudeMode::HighDrag,
                    &[(t + 0.5 * period, AttitudeMode::LowDrag)],
                )
                .expect("propagates");
        }
        rates.push(f64::from(orbits) / t0.elapsed().as_secs_f64());
        steps = prop.steps().0;
    }
    rates.sort_by(f64::total_cmp);
    println!(
        "propagation J2-J6 + drag: median {:.0} orbits/s over {runs} runs ({:.0} accepted steps per orbit)",
        rates[rates.len() / 2],
        steps as f64 / f64::from(orbits)
    );
}
