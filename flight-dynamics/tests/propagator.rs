#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Validation of the high-fidelity propagator and of the mean elements, with stated tolerances.

use std::f64::consts::TAU;
use std::sync::Arc;

use flight_dynamics::constants::{J2, MU_EARTH_M3_S2, OMEGA_EARTH_RAD_S, R_EARTH_M};
use flight_dynamics::elements::{CartesianState, KeplerianElements};
use flight_dynamics::forces::{WGS84_FLATTENING, ZonalGravity};
use flight_dynamics::integrator::IntegratorSettings;
use flight_dynamics::mean_elements::{AveragingSettings, mean_elements};
use flight_dynamics::propagator::{AttitudeMode, DensityScale, DragModel, ForceModel, Propagator};
use flight_dynamics::{Atmosphere, ExponentialAtmosphere, Spacecraft, Vector3};

fn tight() -> IntegratorSettings {
    IntegratorSettings {
        rel_tol: 1e-13,
        abs_tol_m: 1e-6,
        min_step_s: 1e-6,
        max_step_s: 300.0,
    }
}

fn orbit(alt_km: f64, e: f64, inc_deg: f64, raan_deg: f64, argp_deg: f64, nu_deg: f64) -> CartesianState {
    KeplerianElements {
        a_m: R_EARTH_M + alt_km * 1e3,
        e,
        i_rad: inc_deg.to_radians(),
        raan_rad: raan_deg.to_radians(),
        argp_rad: argp_deg.to_radians(),
        true_anomaly_rad: nu_deg.to_radians(),
    }
    .to_cartesian()
}

fn zonal(gravity: ZonalGravity) -> Propagator {
    Propagator::new(ForceModel { gravity, drag: None }, tight(), 0.0, 0.0).unwrap()
}

#[test]
fn val_zonal_field_conserves_energy_and_polar_angular_momentum_over_ten_days() {
    // An axisymmetric conservative field: E = v²/2 − Φ and h_z are integrals of the motion.
    // Tolerance 1e-10 relative over 10 days (issue 3).
    let g = ZonalGravity::j2_to_j6();
    let mut prop = zonal(g);
    let s0 = orbit(440.0, 0.005, 51.5, 30.0, 40.0, 10.0);
    let energy = |s: &CartesianState| 0.5 * s.v_m_s.norm().powi(2) - g.potential(&s.r_m);
    let hz = |s: &CartesianState| s.r_m.x * s.v_m_s.y - s.r_m.y * s.v_m_s.x;
    let (e0, h0) = (energy(&s0), hz(&s0));
    let mut s = s0;
    let day = 86_400.0;
    for d in 0..10 {
        s = prop
            .propagate_constant(&s, d as f64 * day, (d + 1) as f64 * day, AttitudeMode::LowDrag)
            .unwrap();
        assert!(
            ((energy(&s) - e0) / e0).abs() < 1e-10,
            "day {d}: energy {:e}",
            (energy(&s) - e0) / e0
        );
        assert!(
            ((hz(&s) - h0) / h0).abs() < 1e-10,
            "day {d}: h_z {:e}",
            (hz(&s) - h0) / h0
        );
    }
}

#[test]
fn val_j2_secular_raan_rate_matches_the_first_order_theory() {
    // Ω̇ = −(3/2) n J2 (R/p)² cos i (Vallado eq. 9-41) with mean n, p; mean elements by averaging in
    // the same J2-only field, 10 days apart. Tolerance 0.1% (issue 3).
    let mut prop = zonal(ZonalGravity::j2_only());
    let avg = AveragingSettings {
        gravity: ZonalGravity::j2_only(),
        ..AveragingSettings::default()
    };
    for (alt, inc) in [(440.0, 51.5), (550.0, 98.0)] {
        let s0 = orbit(alt, 0.005, inc, 30.0, 40.0, 10.0);
        let t1 = 10.0 * 86_400.0;
        let s1 = prop
            .propagate_constant(&s0, 0.0, t1, AttitudeMode::LowDrag)
            .unwrap();
        let (m0, m1) = (
            mean_elements(&s0, &avg).unwrap(),
            mean_elements(&s1, &avg).unwrap(),
        );
        let mut d_raan = m1.raan_rad - m0.raan_rad;
        d_raan -= TAU * (d_raan / TAU).round();
        let rate = d_raan / t1;
        let n = (MU_EARTH_M3_S2 / m0.a_m.powi(3)).sqrt();
        let p = m0.a_m * (1.0 - m0.e * m0.e);
        let theory = -1.5 * n * J2 * (R_EARTH_M / p).powi(2) * m0.i_rad.cos();
        assert!(
            (rate / theory - 1.0).abs() < 1e-3,
            "{alt} km: {rate:e} vs {theory:e}"
        );
    }
}

#[test]
fn val_drag_decay_of_mean_a_matches_the_gauss_equation() {
    // Gauss's equation for a near-circular orbit (paper eq. 2): ȧ = −2 √(a³/μ) D, D the along-track
    // drag deceleration. D is evaluated here, independently of the propagator's force code, from
    // ½ ρ B |v_rel| (v_rel·v̂) with v_rel = v − ω×r, ρ from Vallado's table at the geodetic altitude,
    // and averaged every 30 s along the flown day. (The same D for a circular orbit of radius a is
    // ~7% off at 550 km / 98°: the J2-forced eccentricity and short-period radius put the poles,
    // where the geodetic altitude is highest, kilometres higher.) Tolerance 3% (issue 3).
    let atm = Arc::new(ExponentialAtmosphere::vallado());
    let sc = Spacecraft::paper_cubesat();
    let b = sc.drag_area_per_mass_m2_kg();
    for (alt, inc) in [(440.0, 51.5), (550.0, 98.0)] {
        let forces = ForceModel {
            gravity: ZonalGravity::j2_to_j6(),
            drag: Some(DragModel {
                atmosphere: atm.clone(),
                density_scale: DensityScale::Constant(1.0),
                // MJD 60000 (TT) is 2023-02-25T00:00:00 TT.
                epoch: flight_dynamics::time::Epoch::parse_in(
                    "2023-02-25T00:00:00",
                    flight_dynamics::time::TimeScale::Tt,
                )
                .unwrap(),
            }),
        };
        let mut prop = Propagator::new(forces, IntegratorSettings::default(), b, b * sc.u_min()).unwrap();
        let s0 = orbit(alt, 0.0, inc, 0.0, 0.0, 0.0);
        let (t1, dt) = (86_400.0, 30.0);
        let mut s = s0;
        let mut d_sum = 0.0;
        let steps = (t1 / dt) as usize;
        for k in 0..steps {
            let (r, v) = (s.r_m, s.v_m_s);
            let vr = v - Vector3::new(0.0, 0.0, OMEGA_EARTH_RAD_S).cross(&r);
            let vn = v.norm();
            let lat_s2 = (r.z / r.norm()).powi(2);
            let h = r.norm() - R_EARTH_M * (1.0 - WGS84_FLATTENING * lat_s2);
            let rho = atm.density_kg_m3(h).unwrap();
            let along = vr.dot(&v) / vn;
            // Trapezoid weights on the sampled day.
            let w = if k == 0 { 0.5 } else { 1.0 };
            d_sum += w * 0.5 * rho * b * vr.norm() * along;
            s = prop
                .propagate_constant(&s, k as f64 * dt, (k + 1) as f64 * dt, AttitudeMode::HighDrag)
                .unwrap();
        }
        let avg = AveragingSettings::default();
        let (m0, m1) = (
            mean_elements(&s0, &avg).unwrap(),
            mean_elements(&s, &avg).unwrap(),
        );
        let measured = (m1.a_m - m0.a_m) / t1;
        let a = 0.5 * (m0.a_m + m1.a_m);
        let d = d_sum / (steps as f64 - 0.5);
        let theory = -2.0 * (a.powi(3) / MU_EARTH_M3_S2).sqrt() * d;
        assert!(
            (measured / theory - 1.0).abs() < 0.03,
            "{alt} km: {measured:e} vs {theory:e} m/s"
        );
        // And the circular-orbit estimate with ρ at a − R_E is within 15%: a sanity bound.
        let v = (MU_EARTH_M3_S2 / a).sqrt();
        let wind = (1.0 - OMEGA_EARTH_RAD_S * a * inc.to_radians().cos() / v).powi(2);
        let rho_circ: f64 = (0..360)
            .map(|j| {
                let u = TAU * (j as f64 + 0.5) / 360.0;
                let s2 = (inc.to_radians().sin() * u.sin()).powi(2);
                atm.density_kg_m3(a - R_EARTH_M * (1.0 - WGS84_FLATTENING * s2))
                    .unwrap()
            })
            .sum::<f64>()
            / 360.0;
        let circ = -2.0 * (a.powi(3) / MU_EARTH_M3_S2).sqrt() * 0.5 * rho_circ * b * v * v * wind;
        assert!(
            (measured / circ - 1.0).abs() < 0.15,
            "{alt} km: {measured:e} vs circular {circ:e}"
        );
    }
}

#[test]
fn val_attitude_switches_are_flown_at_their_exact_times() {
    // Stopping at a switch and restarting is the same as integrating the two pieces separately,
    // to integrator precision (1 mm over two orbits).
    let atm = Arc::new(ExponentialAtmosphere::vallado());
    let b = Spacecraft::paper_cubesat().drag_area_per_mass_m2_kg();
    let forces = ForceModel {
        gravity: ZonalGravity::j2_to_j6(),
        drag: Some(DragModel {
            atmosphere: atm,
            density_scale: DensityScale::Constant(1.0),
            // MJD 60000 (TT) is 2023-02-25T00:00:00 TT.
            epoch: flight_dynamics::time::Epoch::parse_in(
                "2023-02-25T00:00:00",
                flight_dynamics::time::TimeScale::Tt,
            )
            .unwrap(),
        }),
    };
    let mut prop = Propagator::new(forces, tight(), b, 0.2 * b).unwrap();
    let s0 = orbit(440.0, 0.005, 51.5, 0.0, 0.0, 0.0);
    let ts = 3_000.0;
    let sched = prop
        .propagate_schedule(
            &s0,
            0.0,
            11_000.0,
            AttitudeMode::HighDrag,
            &[(ts, AttitudeMode::LowDrag)],
        )
        .unwrap();
    let mid = prop
        .propagate_constant(&s0, 0.0, ts, AttitudeMode::HighDrag)
        .unwrap();
    let two = prop
        .propagate_constant(&mid, ts, 11_000.0, AttitudeMode::LowDrag)
        .unwrap();
    let all_high = prop
        .propagate_constant(&s0, 0.0, 11_000.0, AttitudeMode::HighDrag)
        .unwrap();
    let diff = |a: &CartesianState, b: &CartesianState| (a.r_m - b.r_m).norm();
    assert!(diff(&sched, &two) < 1e-3, "{}", diff(&sched, &two));
    // And the switch matters: low drag for 8000 s leaves the satellite ahead of an all-high one.
    assert!(diff(&sched, &all_high) > 1.0);
}

fn reference(name: &str) -> Vec<[f64; 7]> {
    let path = format!("{}/tests/data/propagator/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            std::array::from_fn(|k| v[k])
        })
        .collect()
}

#[test]
fn val_matches_brahe_over_one_day_with_the_same_zonal_field() {
    // brahe 1.8.0 (PyPI), RKN12(10) at 1e-12, the same μ, R and J2..J6 (scripts/propagator_reference.py;
    // its own check against scipy DOP853 agrees to 0.012 mm). Tolerance 1 m over one day (issue 3).
    for name in ["iss_j2j6_1day.csv", "sso_j2j6_1day.csv"] {
        let rows = reference(name);
        let mut prop = zonal(ZonalGravity::j2_to_j6());
        let mut s = CartesianState {
            r_m: Vector3::new(rows[0][1], rows[0][2], rows[0][3]),
            v_m_s: Vector3::new(rows[0][4], rows[0][5], rows[0][6]),
        };
        let mut t = 0.0;
        let mut worst: f64 = 0.0;
        for row in rows.iter().skip(1) {
            s = prop
                .propagate_constant(&s, t, row[0], AttitudeMode::LowDrag)
                .unwrap();
            t = row[0];
            let d = (s.r_m - Vector3::new(row[1], row[2], row[3])).norm();
            worst = worst.max(d);
        }
        assert!(worst < 1.0, "{name}: {worst} m");
        eprintln!("{name}: max position difference from brahe {worst:.2e} m");
    }
}

#[test]
fn val_mean_elements_are_invariant_along_a_zonal_orbit() {
    // Under zonal gravity alone the mean a, e, i have no secular change (Brouwer theory, first
    // order): the averaged values one day apart agree to 2 m in a and 1e-5 rad in i.
    let avg = AveragingSettings::default();
    let mut prop = zonal(ZonalGravity::j2_to_j6());
    let s0 = orbit(440.0, 0.005, 51.5, 30.0, 40.0, 10.0);
    let s1 = prop
        .propagate_constant(&s0, 0.0, 86_400.0, AttitudeMode::LowDrag)
        .unwrap();
    let (m0, m1) = (
        mean_elements(&s0, &avg).unwrap(),
        mean_elements(&s1, &avg).unwrap(),
    );
    assert!((m0.a_m - m1.a_m).abs() < 2.0, "{} vs {}", m0.a_m, m1.a_m);
    assert!((m0.i_rad - m1.i_rad).abs() < 1e-5);
    // The osculating a swings by kilometres over an orbit (paper/issue): ~ (3/2) J2 R²/a sin² i.
    let osc = KeplerianElements::from_cartesian(&s0).a_m;
    assert!((osc - m0.a_m).abs() < 10e3);
}

#[test]
fn val_mean_elements_agree_with_basilisk_brouwer_lyddane() {
    // Reference: Basilisk 2.12.1 clMeanOscMap (first-order Brouwer–Lyddane J2, Schaub & Junkins
    // App. F), our R and J2 (scripts/mean_elements_reference.py, cross-checked with brahe). The two
    // definitions agree to first order in J2 and differ at O(J2²) and by J3..J6 short-period terms,
    // which the first-order theory itself scatters by 25–54 m in a over a day. Tolerances: 80 m in
    // a, 2e-4 in e, 2e-3° in i, 5e-3° in Ω, 0.02° in θ (θ = ω̄ + M̄ there; the time average of the
    // osculating ω + ν equals it, since ν − M averages to zero over the orbit).
    let path = format!(
        "{}/tests/data/propagator/mean_elements_reference.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let avg = AveragingSettings::default();
    let wrap = |d: f64| (d + 180.0).rem_euclid(360.0) - 180.0;
    for (case, c) in v["cases"].as_object().unwrap() {
        for ep in c["epochs"].as_array().unwrap() {
            let s: Vec<f64> = ep["state_osc"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            let state = CartesianState {
                r_m: Vector3::new(s[0], s[1], s[2]),
                v_m_s: Vector3::new(s[3], s[4], s[5]),
            };
            let m = mean_elements(&state, &avg).unwrap();
            let g = |k: &str| ep[k].as_f64().unwrap();
            let t = g("t_s");
            eprintln!(
                "{case} t={t}: Δa {:.2} m, Δe {:.2e}, Δi {:.2e}°, ΔΩ {:.2e}°, Δθ {:.2e}°",
                m.a_m - g("a_m"),
                m.e - g("e"),
                m.i_rad.to_degrees() - g("i_deg"),
                wrap(m.raan_rad.to_degrees() - g("raan_deg")),
                wrap(m.theta_rad.to_degrees() - g("arglat_deg"))
            );
            assert!(
                (m.a_m - g("a_m")).abs() < 80.0,
                "{case} t={t}: a {} vs {}",
                m.a_m,
                g("a_m")
            );
            assert!(
                (m.e - g("e")).abs() < 2e-4,
                "{case} t={t}: e {} vs {}",
                m.e,
                g("e")
            );
            assert!(
                (m.i_rad.to_degrees() - g("i_deg")).abs() < 2e-3,
                "{case} t={t}: i"
            );
            assert!(
                wrap(m.raan_rad.to_degrees() - g("raan_deg")).abs() < 5e-3,
                "{case} t={t}: raan"
            );
            assert!(
                wrap(m.theta_rad.to_degrees() - g("arglat_deg")).abs() < 0.02,
                "{case} t={t}: arglat"
            );
        }
    }
}
