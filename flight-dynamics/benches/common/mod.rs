//! Benchmark problems shared by the benches.
#![allow(dead_code, clippy::expect_used)]

use flight_dynamics::planner::{PlanRequest, RelativeState, Target};
use flight_dynamics::{ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft};

pub fn request(alt_km: f64, inc_deg: f64, da_km: f64, horizon: usize, targets: Vec<Target>) -> PlanRequest {
    let orbit = ReferenceOrbit::from_altitude(alt_km * 1e3, inc_deg.to_radians()).expect("orbit");
    let sc = Spacecraft::paper_cubesat();
    let coefficients =
        LinearCoefficients::new(&orbit, &sc, &ExponentialAtmosphere::vallado()).expect("density");
    let n = targets.len() + 1;
    PlanRequest {
        orbit,
        coefficients,
        n_satellites: n,
        u_min: sc.u_min(),
        u_max: sc.u_max(),
        da_min_m: -da_km * 1e3,
        da_max_m: da_km * 1e3,
        horizon_orbits: horizon,
        w_theta: 1.0,
        targets,
        initial: vec![RelativeState::default(); n - 1],
    }
}

pub fn t(rev: f64, l: i64) -> Target {
    Target {
        dtheta_f_rad: rev * std::f64::consts::TAU,
        l,
    }
}

/// A fleet of `n` satellites at the ISS orbit, ±100 km, targets ℓ = 0..3 spread over the members
/// and Δθ_f spread over a revolution, as the issue asks.
pub fn fleet(n: usize) -> PlanRequest {
    let targets = (0..n - 1)
        .map(|j| t((j as f64 * 0.37) % 1.0 - 0.5, (j % 4) as i64))
        .collect();
    request(440.0, 51.5, 100.0, 1500, targets)
}
