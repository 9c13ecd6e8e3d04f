#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The Monte Carlo campaign over the closed loop and the perturbations it draws: lost uplinks,
//! per-satellite area errors, a density that moves with solar activity. Numbers asserted come
//! from the physics of the set-up (identical satellites flying the same attitude do not drift
//! apart), from analytic forms (the solar-activity factor's closed form), or from the campaign's
//! own definition (a run is a function of the seed and its index).

use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::Arc;

use flight_dynamics::ExponentialAtmosphere;
use flight_dynamics::estimation::DragEstimationSettings;
use flight_dynamics::integrator::IntegratorSettings;
use flight_dynamics::monte_carlo::{
    MonteCarlo, MonteCarloSettings, SOLAR_CYCLE_LOG_AMPLITUDE, SOLAR_ROTATION_LOG_AMPLITUDE,
};
use flight_dynamics::planner::{RelativeState, Target, TimeGrid};
use flight_dynamics::propagator::{DensityScale, SOLAR_CYCLE_S, SOLAR_ROTATION_S};
use flight_dynamics::simulation::{
    MeasurementNoise, MissedUplinks, SettleCriteria, SimulationConfig, StopReason, deployment, simulate,
};
use flight_dynamics::spacecraft::Spacecraft;
use flight_dynamics::time::Epoch;

/// The paper's §V-A CubeSats at 440 km / 51.5°, a 20° phasing with ℓ = 0 in a 400-orbit window,
/// re-planned every 10 orbits: a closed loop of well under a second. w_θ = 10: with 1, the L1
/// cost leaves the last 0.2° uncorrected (closing it costs more drag than the shrinking window's
/// tracking term is worth).
fn short_phasing() -> SimulationConfig {
    SimulationConfig {
        initial: deployment(440e3, 0.0005, 51.5_f64.to_radians()),
        spacecraft: Spacecraft::paper_cubesat(),
        targets: vec![Target {
            dtheta_f_rad: 20_f64.to_radians(),
            l: 0,
        }],
        da_min_m: -10e3,
        da_max_m: 10e3,
        w_theta: 10.0,
        horizon_orbits: 400,
        replan_every_orbits: 10,
        time_grid: TimeGrid::Graded {
            fine_orbits: 24,
            block_steps: 8,
            max_step_orbits: 32,
        },
        warm_start: true,
        atmosphere: Arc::new(ExponentialAtmosphere::vallado()),
        epoch: Epoch::parse("2025-01-01T00:00:00Z").unwrap(),
        density_scale: DensityScale::Constant(1.0),
        noise: None,
        dispersion: None,
        offsets: Vec::new(),
        area_scales: Vec::new(),
        missed_uplinks: None,
        estimate_drag: None,
        assign_slots: false,
        altitude_floor_m: None,
        min_separation_m: 0.0,
        keep_apart: false,
        settle: SettleCriteria::default(),
        overrun_orbits: 200,
        integrator: IntegratorSettings {
            rel_tol: 1e-10,
            abs_tol_m: 1e-3,
            ..IntegratorSettings::default()
        },
    }
}

fn quiet() -> MonteCarloSettings {
    MonteCarloSettings {
        runs: 3,
        seed: 7,
        density_spread: 0.0,
        solar_activity: false,
        area_spread: 0.0,
        position_sigma_m: 0.0,
        velocity_sigma_m_s: 0.0,
        dispersion_m_s: 0.0,
        missed_uplink_probability: 0.0,
        estimate_drag: false,
        threads: 2,
    }
}

#[test]
fn val_satellites_that_receive_no_uplink_hold_low_drag_and_stay_together() {
    // Every uplink lost: each satellite keeps its deployment attitude, LOW_DRAG. Two identical
    // satellites deployed together and flying the same attitude feel the same forces, so they
    // stay together (Δθ, Δa ≈ 0 up to the integrator's tolerance) and the 20° is never made.
    let mut cfg = short_phasing();
    cfg.horizon_orbits = 60;
    cfg.overrun_orbits = 0;
    cfg.missed_uplinks = Some(MissedUplinks {
        probability: 1.0,
        seed: 1,
    });
    let r = simulate(&cfg).unwrap();
    assert_eq!(r.stop, StopReason::WindowEnded);
    assert_eq!(r.uplinks_missed, 2 * r.replans);
    for u in r.u_per_orbit.iter().flatten() {
        assert!((u - 0.2).abs() < 1e-12, "u = {u}, not u_min");
    }
    let last = r.samples.last().unwrap();
    // 1 m and 1e-6 rad: far below the ~1 km and 0.35 rad a single HIGH_DRAG orbit would make.
    assert!(last.da_m[0].abs() < 1.0, "Δa = {}", last.da_m[0]);
    assert!(last.dtheta_rad[0].abs() < 1e-6, "Δθ = {}", last.dtheta_rad[0]);
}

#[test]
fn val_a_lost_uplink_leaves_the_previous_plan_flying() {
    // Half the uplinks lost: the feedback re-plans from what was actually flown, so the loop
    // still establishes the formation (the settling tolerances, 0.05° and 100 m), and flies
    // only u within the spacecraft's range.
    let mut cfg = short_phasing();
    cfg.missed_uplinks = Some(MissedUplinks {
        probability: 0.5,
        seed: 3,
    });
    let r = simulate(&cfg).unwrap();
    assert!(r.uplinks_missed > 0 && r.uplinks_missed < 2 * r.replans);
    assert_eq!(r.stop, StopReason::Converged, "{:?}", r.stop);
    let last = r.samples.last().unwrap();
    assert!((last.dtheta_rad[0] - 20_f64.to_radians()).abs() < 0.05_f64.to_radians());
    for u in r.u_per_orbit.iter().flatten() {
        assert!((0.2..=1.0).contains(u));
    }
}

#[test]
fn a_campaign_is_the_same_whatever_the_number_of_threads() {
    let mut s = MonteCarloSettings {
        density_spread: 0.3,
        solar_activity: true,
        area_spread: 0.15,
        position_sigma_m: 5.0,
        velocity_sigma_m_s: 0.005,
        dispersion_m_s: 0.05,
        missed_uplink_probability: 0.1,
        threads: 1,
        ..quiet()
    };
    let one = MonteCarlo::new(short_phasing(), s).unwrap().run(&|_, _| {});
    s.threads = 2;
    let two = MonteCarlo::new(short_phasing(), s).unwrap().run(&|_, _| {});
    assert_eq!(one.runs.len(), 3);
    for (a, b) in one.runs.iter().zip(&two.runs) {
        assert_eq!(a.draw, b.draw);
        assert_eq!(a.stop, b.stop);
        assert_eq!(a.t_f_s, b.t_f_s);
        assert_eq!(a.dtheta_error_rad, b.dtheta_error_rad);
        assert_eq!(a.uplinks_missed, b.uplinks_missed);
    }
    // The draws differ between runs and stay within their ranges.
    for r in &one.runs {
        assert!((0.7..=1.3).contains(&r.draw.density_scale));
        assert_eq!(r.draw.area_scales.len(), 2);
        assert!(r.draw.area_scales.iter().all(|a| (0.85..=1.15).contains(a)));
    }
    assert!((one.runs[0].draw.density_scale - one.runs[1].draw.density_scale).abs() > 1e-9);
}

#[test]
fn a_campaign_with_nothing_drawn_repeats_the_nominal_run() {
    // No perturbation: every run is the scenario as given, so its ΔΩ error against the nominal
    // run is zero and all runs succeed alike.
    let r = MonteCarlo::new(short_phasing(), quiet()).unwrap().run(&|_, _| {});
    assert!(r.nominal.succeeded(), "{:?}", r.nominal);
    assert_eq!(r.summary.succeeded, 3);
    for run in &r.runs {
        assert_eq!(run.t_f_s, r.nominal.t_f_s);
        assert!(run.draan_error_rad.iter().all(|e| e.abs() < 1e-15));
    }
    let q = r.summary.t_f_s.unwrap();
    assert!((q.p5 - q.max).abs() < 1e-9);
}

#[test]
fn every_setting_out_of_range_is_named() {
    let bad = [
        ("runs", MonteCarloSettings { runs: 0, ..quiet() }),
        (
            "threads",
            MonteCarloSettings {
                threads: 0,
                ..quiet()
            },
        ),
        (
            "density_spread",
            MonteCarloSettings {
                density_spread: 1.0,
                ..quiet()
            },
        ),
        (
            "area_spread",
            MonteCarloSettings {
                area_spread: -0.1,
                ..quiet()
            },
        ),
        (
            "position_sigma_m",
            MonteCarloSettings {
                position_sigma_m: f64::NAN,
                ..quiet()
            },
        ),
        (
            "missed_uplink_probability",
            MonteCarloSettings {
                missed_uplink_probability: 1.0,
                ..quiet()
            },
        ),
    ];
    for (field, s) in bad {
        let e = MonteCarlo::new(short_phasing(), s).unwrap_err();
        assert_eq!(e.field, field);
        assert!(e.to_string().starts_with(&format!("monte_carlo.{field}")), "{e}");
    }
    let mut cfg = short_phasing();
    cfg.area_scales = vec![1.0];
    let e = simulate(&cfg).unwrap_err();
    assert!(e.to_string().contains("simulation.area_scales"), "{e}");
}

#[test]
fn val_solar_activity_spans_an_order_of_magnitude_over_half_a_cycle() {
    // Starting at solar minimum (φ_c = −π/2), half a cycle later is solar maximum: the factor
    // grows by exp(2c) = 10, the ratio the constant is built from; a full rotation later the
    // rotation term is back where it started.
    let s = DensityScale::SolarActivity {
        scale: 0.8,
        cycle_log_amplitude: SOLAR_CYCLE_LOG_AMPLITUDE,
        cycle_phase_rad: -FRAC_PI_2,
        rotation_log_amplitude: 0.0,
        rotation_phase_rad: 0.0,
    };
    assert!((s.at(0.0) - 0.8).abs() < 1e-15);
    assert!((s.at(0.5 * SOLAR_CYCLE_S) / s.at(0.0) - 10.0).abs() < 1e-9);
    let r = DensityScale::SolarActivity {
        scale: 1.0,
        cycle_log_amplitude: 0.0,
        cycle_phase_rad: 0.0,
        rotation_log_amplitude: SOLAR_ROTATION_LOG_AMPLITUDE,
        rotation_phase_rad: PI,
    };
    assert!((r.at(SOLAR_ROTATION_S) - r.at(0.0)).abs() < 1e-12);
    // A quarter rotation from phase π: sin(3π/2) = −1, so exp(−ln 1.1) = 1/1.1.
    assert!((r.at(0.25 * SOLAR_ROTATION_S) - 1.0 / 1.1).abs() < 1e-12);
}

#[test]
fn val_the_closed_loop_recovers_a_wrong_density_and_an_area_error_within_their_sigma() {
    // The truth flies 1.3 × the model's density and the member 0.85 × its area; GPS noise of
    // 5 m / 5 mm/s. Each satellite's factor is the density scale × its area scale × the model's
    // own bias with the right density (decay.rs's effective density over the paper formula's,
    // computed by the simulator and reported as the truth); the estimate must cover the truth
    // within 3σ, and the ratio member / chief, which holds only the area error, 0.85 within
    // 3σ of the ratio (σ's in quadrature, relative).
    let mut cfg = short_phasing();
    cfg.density_scale = DensityScale::Constant(1.3);
    cfg.area_scales = vec![1.0, 0.85];
    cfg.noise = Some(MeasurementNoise {
        position_sigma_m: 5.0,
        velocity_sigma_m_s: 0.005,
        seed: 11,
    });
    cfg.estimate_drag = Some(DragEstimationSettings {
        sigma_a_m: flight_dynamics::monte_carlo::mean_a_sigma_m(5.0, 0.005),
        ..DragEstimationSettings::default()
    });
    let r = simulate(&cfg).unwrap();
    assert_eq!(r.stop, StopReason::Converged);
    let e: Vec<_> = r.drag_estimates.iter().map(|e| e.unwrap()).collect();
    for (p, x) in e.iter().enumerate() {
        assert!(
            (x.factor - x.truth).abs() < 3.0 * x.sigma,
            "satellite {p}: {:.4} ± {:.4} vs {:.4}",
            x.factor,
            x.sigma,
            x.truth
        );
        // A useful estimate: σ under a third of the 15% area error it is there to find.
        assert!(x.sigma < 0.05, "σ = {}", x.sigma);
    }
    let ratio = e[1].factor / e[0].factor;
    let sigma = ratio * ((e[0].sigma / e[0].factor).powi(2) + (e[1].sigma / e[1].factor).powi(2)).sqrt();
    assert!(
        (ratio - 0.85).abs() < 3.0 * sigma,
        "ratio {ratio:.4} ± {sigma:.4}"
    );
}

#[test]
fn val_members_above_and_below_the_chief_are_given_the_window_they_need_in_turn() {
    // One member 2 km above the chief, one 2 km below, a 10-orbit window. Bringing the upper one
    // down needs the chief at LOW drag, the lower one up needs it at HIGH: they take turns, so
    // bringing both back takes (2 + 2) km at the differential rate |k3| T (u_max − u_min),
    // 48.3 m per orbit at 440 km (the design notes' figure), ≈ 83 orbits, not the ≈ 42 of either
    // alone. The loop must plan that long, not fail, and end with every Δa within the settling
    // tolerance (100 m).
    let mut cfg = short_phasing();
    cfg.targets = vec![
        Target {
            dtheta_f_rad: 10_f64.to_radians(),
            l: 0,
        },
        Target {
            dtheta_f_rad: -10_f64.to_radians(),
            l: 0,
        },
    ];
    cfg.offsets = vec![
        RelativeState {
            dtheta_rad: 10_f64.to_radians(),
            da_m: 2e3,
            draan_rad: 0.0,
            de_m: [0.0, 0.0],
            e_m: None,
            di_rad: 0.0,
        },
        RelativeState {
            dtheta_rad: -10_f64.to_radians(),
            da_m: -2e3,
            draan_rad: 0.0,
            de_m: [0.0, 0.0],
            e_m: None,
            di_rad: 0.0,
        },
    ];
    cfg.horizon_orbits = 10;
    cfg.replan_every_orbits = 1;
    cfg.overrun_orbits = 300;
    let r = simulate(&cfg).unwrap();
    let last = r.samples.last().unwrap();
    for da in &last.da_m {
        assert!(da.abs() < 100.0, "Δa = {da} m");
    }
}

#[test]
fn val_the_closed_loops_floor_holds_every_satellite_above_it_over_the_window() {
    // The 20° phasing flown freely, then with a floor 1 km under where its lowest satellite was
    // when the formation was established: the free loop goes on down in LOW drag and is under
    // that floor by the window's end (400 orbits; both in formation at the LOW-drag descent
    // rate of its last samples), so the floor binds the re-plans, whose horizons run to the
    // window's end. Each re-plan holds every satellite's total drag within
    // what takes it from its measured altitude down to the floor (the LP's one row per
    // satellite, as the service's plans), so none is under it through the window; the formation
    // is still established, later (mean a only falls: less drag is a slower differential
    // drift). 30 m: the controller's model decay against the truth's (1%, the effective density)
    // over the descent left at a re-plan, and the measured mean a.
    let cfg = short_phasing();
    let free = simulate(&cfg).unwrap();
    // The window's end: 400 orbits of the deployment's measured mean a (Kepler's third law).
    let a0 = free.samples[0].mean_a_m[0];
    let window_s = cfg.horizon_orbits as f64 * std::f64::consts::TAU * (a0.powi(3) / 3.986_004_418e14).sqrt();
    assert_eq!(free.stop, StopReason::Converged, "{:?}", free.stop);
    let floor_m = free.lowest_altitude_m(free.t_f_s) - 1000.0;
    // A loop stops once established; in formation it flies LOW drag on, at the descent rate of
    // its last samples: where that takes it by the window's end.
    let at_window_end = |r: &flight_dynamics::simulation::SimulationResult| {
        let last = &r.samples[r.samples.len() - 2..];
        let (h0, h1) = (r.lowest_altitude_m(last[0].t_s), r.lowest_altitude_m(last[1].t_s));
        h1 - (h0 - h1) / (last[1].t_s - last[0].t_s) * (window_s - last[1].t_s)
    };
    let free_lowest = at_window_end(&free);
    assert!(
        free_lowest < floor_m - 300.0,
        "the floor binds: {free_lowest} m free, floor {floor_m} m"
    );
    let held = simulate(&SimulationConfig {
        altitude_floor_m: Some(floor_m),
        ..short_phasing()
    })
    .unwrap();
    assert_eq!(held.stop, StopReason::Converged, "{:?}", held.stop);
    let lowest = held.lowest_altitude_m(window_s).min(at_window_end(&held));
    eprintln!(
        "free: established on day {:.2}, {free_lowest:.0} m by the window's end (day {:.2}); floor {floor_m:.0} m: established on day {:.2}, {lowest:.0} m",
        free.t_f_s / 86_400.0,
        window_s / 86_400.0,
        held.t_f_s / 86_400.0
    );
    assert!(lowest >= floor_m - 30.0, "{lowest} m under the floor {floor_m} m");
    assert!(
        held.t_f_s > free.t_f_s,
        "{} s, not after {} s",
        held.t_f_s,
        free.t_f_s
    );
}
