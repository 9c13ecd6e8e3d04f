#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The linear model's decay with the effective density against the high-fidelity propagator it
//! stands for: a day flown at full drag (J2..J6, co-rotating Vallado atmosphere at the geodetic
//! altitude), the decay of mean a measured by dragfleet's averaging, within 1% (issue 11), where
//! the paper's k3 (density at a − R_E, inertial speed) is several per cent off.

use std::sync::Arc;

use flight_dynamics::constants::{MU_EARTH_M3_S2, R_EARTH_M};
use flight_dynamics::decay::effective_density_kg_m3;
use flight_dynamics::elements::KeplerianElements;
use flight_dynamics::forces::ZonalGravity;
use flight_dynamics::integrator::IntegratorSettings;
use flight_dynamics::mean_elements::{AveragingSettings, MeanElements, mean_elements};
use flight_dynamics::propagator::{AttitudeMode, DensityScale, DragModel, ForceModel, Propagator};
use flight_dynamics::time::Epoch;
use flight_dynamics::{Atmosphere, ExponentialAtmosphere, Spacecraft};

fn flown_day(alt_km: f64, inc_deg: f64, e: f64, argp_deg: f64) -> (MeanElements, MeanElements, f64, f64) {
    let atm = Arc::new(ExponentialAtmosphere::vallado());
    let sc = Spacecraft::paper_cubesat();
    let b = sc.drag_area_per_mass_m2_kg();
    let epoch = Epoch::parse("2027-01-04T00:00:00Z").unwrap();
    let forces = ForceModel {
        gravity: ZonalGravity::j2_to_j6(),
        drag: Some(DragModel {
            atmosphere: atm.clone(),
            density_scale: DensityScale::Constant(1.0),
            epoch,
        }),
    };
    let mut prop = Propagator::new(forces, IntegratorSettings::default(), b, b * sc.u_min()).unwrap();
    let s0 = KeplerianElements {
        a_m: R_EARTH_M + alt_km * 1e3,
        e,
        i_rad: inc_deg.to_radians(),
        raan_rad: 0.3,
        argp_rad: argp_deg.to_radians(),
        true_anomaly_rad: 0.0,
    }
    .to_cartesian();
    let t1 = 86_400.0;
    let s1 = prop
        .propagate_constant(&s0, 0.0, t1, AttitudeMode::HighDrag)
        .unwrap();
    let avg = AveragingSettings::default();
    let (m0, m1) = (
        mean_elements(&s0, &avg).unwrap(),
        mean_elements(&s1, &avg).unwrap(),
    );
    let measured = (m1.a_m - m0.a_m) / t1;
    // k3 = −ρ_eff (C_d A/m) √(μ a) at both ends of the day (the density rises as the orbit decays).
    let k3 = |m: &MeanElements, at: &Epoch| {
        -effective_density_kg_m3(m, atm.as_ref(), at).unwrap() * b * (MU_EARTH_M3_S2 * m.a_m).sqrt()
    };
    let model = 0.5 * (k3(&m0, &epoch) + k3(&m1, &epoch.plus_seconds(t1)));
    // The paper's k3 at the day's mean a: ρ(a − R_E), inertial speed.
    let a = 0.5 * (m0.a_m + m1.a_m);
    let paper = -atm.density_kg_m3(a - R_EARTH_M).unwrap() * b * (MU_EARTH_M3_S2 * a).sqrt();
    (m0, m1, measured / model, measured / paper)
}

#[test]
fn val_the_effective_density_puts_the_linear_decay_on_the_propagator_within_one_percent() {
    for (alt, inc, e, argp) in [
        (440.0, 51.5, 0.0005, 0.0),
        (550.0, 98.0, 0.0005, 90.0),
        (440.0, 51.5, 0.005, 45.0),
        (550.0, 98.0, 0.005, 200.0),
    ] {
        let (m0, m1, calibrated, paper) = flown_day(alt, inc, e, argp);
        eprintln!(
            "{alt} km / {inc}° / e {e}: decay {:.1} m/day, measured / model {calibrated:.4}, measured / paper {paper:.4}",
            m1.a_m - m0.a_m
        );
        assert!(
            (calibrated - 1.0).abs() < 0.01,
            "{alt} km / {inc}°, e {e}: {calibrated}"
        );
        // What the paper's formula leaves out is worth several per cent here.
        assert!((paper - 1.0).abs() > 0.02, "{alt} km / {inc}°, e {e}: {paper}");
    }
}
