#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Property tests: round trips and invariants that follow from the physics.

use std::f64::consts::PI;

use flight_dynamics::planner::{
    FormationProblem, PlanRequest, PlannerSettings, RelativeState, Target, central_angle_rad,
};
use flight_dynamics::{
    Atmosphere, ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft, delta_raan_limit_rad,
    minimum_maneuver, nearest_l,
};
use proptest::prelude::*;

fn coefficients(alt_km: f64, inc_deg: f64) -> (ReferenceOrbit, LinearCoefficients) {
    let orbit = ReferenceOrbit::from_altitude(alt_km * 1e3, inc_deg.to_radians()).unwrap();
    let c = LinearCoefficients::new(
        &orbit,
        &Spacecraft::paper_cubesat(),
        &ExponentialAtmosphere::vallado(),
    )
    .unwrap();
    (orbit, c)
}

proptest! {
    #[test]
    fn nearest_l_recovers_l_from_the_fundamental_limit(
        k4 in prop_oneof![-1e-2..-1e-5f64, 1e-5..1e-2f64],
        dtheta in -PI..PI,
        l in -20i64..20,
    ) {
        let draan = delta_raan_limit_rad(k4, dtheta, l);
        prop_assert_eq!(nearest_l(k4, dtheta, draan), Some(l));
    }

    #[test]
    fn bang_bang_minimum_covers_exactly_the_target(
        alt in 300.0..700.0f64,
        inc in 0.0..180.0f64,
        bound_km in 0.5..100.0f64,
        target in prop_oneof![-40.0..-0.01f64, 0.01..40.0f64],
    ) {
        // Integrate Δθ̇ = k1 Δa over the bang-bang Δa profile with the trapezoid rule (exact for
        // piecewise-linear Δa) and compare with the target: an independent check of the closed form.
        let (_, c) = coefficients(alt, inc);
        let m = minimum_maneuver(&c, 0.2, 1.0, -bound_km * 1e3, bound_km * 1e3, target);
        prop_assert!(m.peak_abs_da_m <= bound_km * 1e3 * (1.0 + 1e-12));
        let rate = c.k3_m_per_s.abs() * 0.8;
        let ramp = m.peak_abs_da_m / rate;
        let hold = m.time_s - 2.0 * ramp;
        prop_assert!(hold >= -1e-6 * m.time_s);
        let area = m.peak_abs_da_m * (ramp + hold.max(0.0)); // ∫|Δa| dt of the trapezoid
        let covered = c.k1_rad_per_m_s.abs() * area;
        prop_assert!((covered / target.abs() - 1.0).abs() < 1e-9, "{} vs {}", covered, target);
    }

    #[test]
    fn central_angle_is_the_plane_separation_on_the_node_and_the_phase_in_plane(
        draan in -0.5..0.5f64,
        dtheta in -3.0..3.0f64,
        inc in 0.01..3.13f64,
    ) {
        // Spherical geometry: at the node the two positions are ΔΩ apart on the equator; in one
        // plane they are Δθ apart; in general the angle is at most |ΔΩ| + |Δθ| (triangle inequality).
        prop_assert!((central_angle_rad(draan, 0.0, inc) - draan.abs()).abs() < 1e-12);
        prop_assert!((central_angle_rad(0.0, dtheta, inc) - dtheta.abs()).abs() < 1e-12);
        prop_assert!(central_angle_rad(draan, dtheta, inc) <= draan.abs() + dtheta.abs() + 1e-12);
    }

    #[test]
    fn density_decreases_with_altitude(h1 in 0.0..1000e3f64, dh in 1.0..100e3f64) {
        // The atmosphere thins with height (hydrostatic equilibrium); the table must never invert.
        let atm = ExponentialAtmosphere::vallado();
        let h2 = (h1 + dh).min(1000e3);
        prop_assume!(h2 > h1);
        prop_assert!(atm.density_kg_m3(h2).unwrap() < atm.density_kg_m3(h1).unwrap());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    #[test]
    fn small_random_formations_solve_within_tolerance_and_end_at_rest(
        alt in 350.0..600.0f64,
        inc in 30.0..100.0f64,
        n in 2usize..4,
        targets in proptest::collection::vec(-60.0..60.0f64, 3),
        start_da in -500.0..500.0f64,
    ) {
        let (orbit, coefficients) = coefficients(alt, inc);
        let mut req = PlanRequest {
            orbit,
            coefficients,
            n_satellites: n,
            u_min: 0.2,
            u_max: 1.0,
            da_min_m: -5e3,
            da_max_m: 5e3,
            horizon_orbits: 2,
            w_theta: 1.0,
            targets: targets[..n - 1].iter().map(|d| Target { dtheta_f_rad: d.to_radians(), l: 0 }).collect(),
            initial: (0..n - 1).map(|j| RelativeState { dtheta_rad: 0.0, da_m: if j == 0 { start_da } else { 0.0 }, draan_rad: 0.0, de_m: [0.0, 0.0], e_m: None, di_rad: 0.0 }).collect(),
        };
        // Horizon: twice the longest analytic minimum (plus room to shed the initial Δa).
        let worst = req.targets.iter().map(|t| minimum_maneuver(&coefficients, 0.2, 1.0, -5e3, 5e3, t.unwrapped_rad()).orbits).fold(0.0, f64::max);
        let shed = start_da.abs() / (coefficients.k3_m_per_s.abs() * coefficients.period_s * 0.8);
        req.horizon_orbits = (2.0 * worst + 2.0 * shed) as usize + 20;
        let plan = FormationProblem::new(req).unwrap().solve(&PlannerSettings::default()).unwrap();
        // Δa_N = 0 is a constraint (planner tolerance 1e-4 m), controls within [0.2, 1].
        for p in &plan.pairs {
            prop_assert!(p.final_da_m.abs() < 1e-4);
            prop_assert!(p.max_abs_da_m <= 5e3 + 1e-3);
        }
        for u in plan.u.iter().flatten() {
            prop_assert!((0.2 - 1e-7..=1.0 + 1e-7).contains(u));
        }
    }
}

proptest! {
    /// The calendar of an instant, by the Unix-day arithmetic the printer uses, against chrono's
    /// (an independent implementation) for the same Unix time, from 1900 to 2200, leap years and
    /// century rules included; to the microsecond, and printed alike.
    #[test]
    fn val_utc_calendar_fields_agree_with_chrono(
        unix_s in -2_208_988_800i64..7_258_118_400i64,
        micros in 0u32..1_000_000,
    ) {
        use chrono::{Datelike, Timelike};
        let us = unix_s * 1_000_000 + i64::from(micros);
        let fields = flight_dynamics::time::Epoch::from_unix_us(us).utc_fields();
        let r = chrono::DateTime::from_timestamp(unix_s, micros * 1_000).unwrap();
        prop_assert_eq!(
            fields,
            (r.year(), r.month() as u8, r.day() as u8, r.hour() as u8, r.minute() as u8, r.second() as u8, micros)
        );
        let text = r.format("%Y-%m-%dT%H:%M:%S%.6fZ").to_string();
        prop_assert_eq!(flight_dynamics::time::Epoch::from_unix_us(us).to_string(), text.clone());
        // JSON writes the same text (its own path, not through the formatter).
        prop_assert_eq!(
            serde_json::to_string(&flight_dynamics::time::Epoch::from_unix_us(us)).unwrap(),
            format!("\"{text}\"")
        );
    }
}
