#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The drag-factor estimator (estimation.rs) against known truths: a synthetic decay with an exact
//! analytic solution and noise of a known σ, and the high-fidelity propagator flown with a wrong
//! density and a wrong area.

use std::sync::Arc;

use flight_dynamics::constants::R_EARTH_M;
use flight_dynamics::decay::effective_density_kg_m3;
use flight_dynamics::elements::KeplerianElements;
use flight_dynamics::estimation::{
    DragEstimate, DragEstimationSettings, DragEstimator, EstimationError, MeanAMeasurement, PredictedA,
};
use flight_dynamics::forces::ZonalGravity;
use flight_dynamics::integrator::IntegratorSettings;
use flight_dynamics::mean_elements::{AveragingSettings, mean_elements};
use flight_dynamics::mean_track::{AttitudeHistory, Decay};
use flight_dynamics::propagator::{AttitudeMode, DensityScale, DragModel, ForceModel, Propagator};
use flight_dynamics::simulation::Gaussian;
use flight_dynamics::time::Epoch;
use flight_dynamics::{ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft};

const HALF_DAY_S: f64 = 43_200.0;
const U_LOW: f64 = 0.2;

fn start() -> Epoch {
    Epoch::parse("2027-01-04T00:00:00Z").unwrap()
}

/// HIGH_DRAG for the first half day, LOW_DRAG the next, alternating over `days`.
fn switches_s(days: usize) -> Vec<(f64, AttitudeMode)> {
    (1..2 * days)
        .map(|k| {
            let mode = if k.is_multiple_of(2) {
                AttitudeMode::HighDrag
            } else {
                AttitudeMode::LowDrag
            };
            (k as f64 * HALF_DAY_S, mode)
        })
        .collect()
}

fn attitude(days: usize) -> AttitudeHistory {
    let mut h = AttitudeHistory::new(AttitudeMode::LowDrag, U_LOW);
    let mut sw = vec![(start(), AttitudeMode::HighDrag)];
    sw.extend(
        switches_s(days)
            .into_iter()
            .map(|(t, m)| (start().plus_seconds(t), m)),
    );
    h.add_window(start(), start().plus_seconds(days as f64 * 86_400.0), sw);
    h
}

/// ∫₀ᵗ u dt of the half-day pattern, in closed form.
fn integral_u(t_s: f64) -> f64 {
    let k = (t_s / HALF_DAY_S).floor() as usize;
    let u = |j: usize| if j.is_multiple_of(2) { 1.0 } else { U_LOW };
    (0..k).map(|j| u(j) * HALF_DAY_S).sum::<f64>() + u(k) * (t_s - k as f64 * HALF_DAY_S)
}

// --- Synthetic truth: constant k3, so a(t) = a0 + f k3 ∫u exactly. ---

const K3: f64 = -0.01; // m/s at u = 1: ~860 m/day at full drag, a 440 km CubeSat's order.
const F_TRUE: f64 = 1.3;
const SIGMA_A: f64 = 20.0;
const ORBIT_S: f64 = 5_560.0;
const A0: f64 = R_EARTH_M + 440e3;

fn synthetic(seed: u64, n: usize) -> Vec<MeanAMeasurement> {
    let mut g = Gaussian::new(seed);
    (0..n)
        .map(|i| {
            let t = i as f64 * ORBIT_S;
            MeanAMeasurement {
                epoch: start().plus_seconds(t),
                mean_a_m: A0 + F_TRUE * K3 * integral_u(t) + SIGMA_A * g.normal(),
            }
        })
        .collect()
}

fn synthetic_estimator() -> DragEstimator {
    DragEstimator::new(
        DragEstimationSettings {
            sigma_a_m: SIGMA_A,
            window_s: f64::INFINITY,
            min_points: 5,
            max_step_s: 600.0,
        },
        Decay::constant(K3),
    )
    .unwrap()
}

#[test]
fn val_a_constant_decay_gives_f_within_three_sigma_and_the_analytic_least_squares_sigma() {
    // Three days, one measurement per orbit (47 points), f = 1.3, σ_a = 20 m, seed 7.
    // Achieved: f̂ = 1.2988 ± 0.0064, χ²/ν 0.86.
    let m = synthetic(7, 47);
    let e = synthetic_estimator().estimate(&m, &attitude(3)).unwrap();
    // The linear LS σ of the slope of a = a0 + f P: σ_a / √Σ(P − P̄)², P = k3 ∫u.
    let p: Vec<f64> = m
        .iter()
        .map(|x| K3 * integral_u(x.epoch.seconds_since(&start())))
        .collect();
    let mean = p.iter().sum::<f64>() / p.len() as f64;
    let analytic = SIGMA_A / p.iter().map(|x| (x - mean).powi(2)).sum::<f64>().sqrt();
    eprintln!(
        "f = {:.4} ± {:.4} (formal {:.4}, analytic {analytic:.4}), χ²/ν {:.2}, rms {:.1} m, {} points",
        e.factor, e.sigma, e.sigma_formal, e.chi2_reduced, e.residual_rms_m, e.points_used
    );
    assert!(
        (e.factor - F_TRUE).abs() < 3.0 * e.sigma,
        "{} ± {}",
        e.factor,
        e.sigma
    );
    // With k3 constant the model is linear in (a0, f) and ∫u is integrated exactly, so the
    // formal σ is the analytic one to rounding (the brief asks 10%; 1e-6 relative holds).
    assert!(
        (e.sigma_formal / analytic - 1.0).abs() < 1e-6,
        "{} vs {analytic}",
        e.sigma_formal
    );
    // The reported σ is never below the formal one, and here within the χ² inflation's reach
    // (√(χ²/ν) < 1.5 for ν = 45 is beyond 4σ of its distribution).
    assert!(e.sigma >= e.sigma_formal && e.sigma < 1.5 * e.sigma_formal);
    assert_eq!(e.points_used, 47);
    assert!((e.span_s - 46.0 * ORBIT_S).abs() < 1e-6);
    // The fitted start a within 3 of its σ of the truth.
    assert!((e.a_start_m - A0).abs() < 3.0 * e.covariance[0][0].sqrt());
    // The fitted end a: its formal σ is the linear fit's at the last point,
    // σ_a √(1/N + (P_N − P̄)²/Σ(P − P̄)²) (the variance of a fitted line at x, any textbook on
    // least squares), and it is that much better than the last measurement's σ_a.
    let spread = p.iter().map(|x| (x - mean).powi(2)).sum::<f64>();
    let end_analytic = SIGMA_A * (1.0 / p.len() as f64 + (p[p.len() - 1] - mean).powi(2) / spread).sqrt();
    let end_formal = e.a_end_sigma_m / e.chi2_reduced.max(1.0).sqrt();
    eprintln!(
        "a_end {:+.2} m from the truth, σ {:.2} m (formal {end_formal:.2}, analytic {end_analytic:.2})",
        e.a_end_m - (A0 + F_TRUE * K3 * integral_u(46.0 * ORBIT_S)),
        e.a_end_sigma_m
    );
    assert!(
        (end_formal / end_analytic - 1.0).abs() < 1e-6,
        "{end_formal} vs {end_analytic}"
    );
    assert!(end_analytic < 0.4 * SIGMA_A);
}

#[test]
fn val_the_fitted_end_a_is_off_the_truth_by_its_stated_sigma_over_two_hundred_seeds() {
    // (â_end − a_end)/σ over 200 noise draws: std 1 for an honest σ (band 0.8–1.25, ±4σ of the
    // sample std, as above), mean within ±0.25; and the RMS error of the fitted end a is below
    // half the single measurement's σ_a (the analytic end-point σ is 0.27 σ_a for these 47 points; achieved: rms 5.2 m, normalized std 0.95).
    let est = synthetic_estimator();
    let att = attitude(3);
    let truth = A0 + F_TRUE * K3 * integral_u(46.0 * ORBIT_S);
    let (mut z, mut sq) = (Vec::new(), 0.0);
    for seed in 0..200 {
        let e = est.estimate(&synthetic(5000 + seed, 47), &att).unwrap();
        z.push((e.a_end_m - truth) / e.a_end_sigma_m);
        sq += (e.a_end_m - truth).powi(2) / 200.0;
    }
    let m = z.iter().sum::<f64>() / z.len() as f64;
    let s = (z.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (z.len() - 1) as f64).sqrt();
    eprintln!(
        "end a: normalized mean {m:.3} std {s:.3}, rms {:.2} m against σ_a {SIGMA_A} m",
        sq.sqrt()
    );
    assert!((0.8..1.25).contains(&s), "{s}");
    assert!(m.abs() < 0.25, "{m}");
    assert!(sq.sqrt() < 0.5 * SIGMA_A, "{}", sq.sqrt());
}

#[test]
fn val_over_two_hundred_seeds_the_normalized_errors_have_unit_spread() {
    // (f̂ − f)/σ over 200 independent noise draws: std 1 for an honest σ. Tolerance 0.8–1.25
    // (the sample std of 200 normals has σ ≈ 0.05; the band is ±4σ). Their mean within
    // ±0.25 (3/√200 = 0.21), and χ²/ν averages 1 within 0.05 (its std over 200 draws of ν = 45 is
    // √(2/45)/√200 = 0.015). Achieved: std 0.89 (formal σ) and 0.86 (reported, inflated by
    // √(χ²/ν) when above 1), mean 0.05, χ²/ν 1.01; over 2000 seeds the formal std is 0.985.
    let est = synthetic_estimator();
    let att = attitude(3);
    let (mut z, mut zr, mut chi) = (Vec::new(), Vec::new(), 0.0);
    for seed in 0..200 {
        let e = est.estimate(&synthetic(1000 + seed, 47), &att).unwrap();
        z.push((e.factor - F_TRUE) / e.sigma_formal);
        zr.push((e.factor - F_TRUE) / e.sigma);
        chi += e.chi2_reduced / 200.0;
    }
    let stats = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        let s = (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt();
        (m, s)
    };
    let ((m, s), (mr, sr)) = (stats(&z), stats(&zr));
    eprintln!("formal: mean {m:.3} std {s:.3}; reported: mean {mr:.3} std {sr:.3}; χ²/ν {chi:.3}");
    assert!((0.8..1.25).contains(&s), "{s}");
    assert!((0.8..1.25).contains(&sr), "{sr}");
    assert!(m.abs() < 0.25 && mr.abs() < 0.25, "{m} {mr}");
    assert!((chi - 1.0).abs() < 0.05, "{chi}");
}

#[test]
fn val_the_series_has_one_estimate_per_measurement_and_narrows_with_data() {
    // From the 5th measurement on, one estimate each; σ falls as the span grows (the lever arm
    // of P grows ~ span^1.5 with the point count): the last is below a tenth of the first.
    let m = synthetic(11, 47);
    let series = synthetic_estimator().estimate_series(&m, &attitude(3)).unwrap();
    assert_eq!(series.len(), 47 - 4);
    for (e, x) in series.iter().zip(&m[4..]) {
        assert_eq!(e.epoch, x.epoch);
    }
    let (first, last) = (series[0], series[series.len() - 1]);
    eprintln!(
        "first f = {:.3} ± {:.3}, last {:.4} ± {:.4}",
        first.factor, first.sigma, last.factor, last.sigma
    );
    assert!(last.sigma < 0.1 * first.sigma);
    // A one-day window keeps the estimates to the last day's points (15 or 16 orbits).
    let windowed = DragEstimator::new(
        DragEstimationSettings {
            sigma_a_m: SIGMA_A,
            window_s: 86_400.0,
            min_points: 5,
            max_step_s: 600.0,
        },
        Decay::constant(K3),
    )
    .unwrap()
    .estimate(&m, &attitude(3))
    .unwrap();
    assert_eq!(
        windowed.points_used, 16,
        "86 400 / 5 560 = 15.5: the last and 15 before"
    );
    assert!((windowed.factor - F_TRUE).abs() < 3.0 * windowed.sigma);
}

#[test]
fn regress_bad_input_is_refused_naming_the_field() {
    let att = attitude(3);
    let ok = DragEstimationSettings {
        sigma_a_m: SIGMA_A,
        window_s: f64::INFINITY,
        min_points: 5,
        max_step_s: 600.0,
    };
    for (settings, field) in [
        (DragEstimationSettings { sigma_a_m: 0.0, ..ok }, "sigma_a_m"),
        (
            DragEstimationSettings {
                sigma_a_m: f64::NAN,
                ..ok
            },
            "sigma_a_m",
        ),
        (DragEstimationSettings { window_s: -1.0, ..ok }, "window_s"),
        (
            DragEstimationSettings {
                window_s: f64::NAN,
                ..ok
            },
            "window_s",
        ),
        (DragEstimationSettings { min_points: 2, ..ok }, "min_points"),
        (
            DragEstimationSettings {
                max_step_s: 0.0,
                ..ok
            },
            "max_step_s",
        ),
    ] {
        let e = DragEstimator::new(settings, Decay::constant(K3)).unwrap_err();
        assert_eq!(e.field(), field);
        assert!(e.to_string().contains(field), "{e}");
    }
    let e = DragEstimator::new(ok, Decay::constant(f64::NAN)).unwrap_err();
    assert_eq!(e.field(), "decay");

    let est = DragEstimator::new(ok, Decay::constant(K3)).unwrap();
    let m = synthetic(3, 10);
    // Too few points.
    assert!(matches!(
        est.estimate(&m[..4], &att),
        Err(EstimationError::TooFewPoints { got: 4, need: 5 })
    ));
    assert!(matches!(
        est.estimate(&[], &att),
        Err(EstimationError::TooFewPoints { got: 0, .. })
    ));
    // Epochs not increasing (a repeat, then a step back).
    let mut bad = m.clone();
    bad[6].epoch = bad[5].epoch;
    let e = est.estimate(&bad, &att).unwrap_err();
    assert_eq!(e, EstimationError::NonMonotonicEpochs { index: 6 });
    assert!(e.to_string().contains("measurements[6].epoch"), "{e}");
    bad[6].epoch = bad[2].epoch;
    assert!(matches!(
        est.estimate_series(&bad, &att),
        Err(EstimationError::NonMonotonicEpochs { index: 6 })
    ));
    // NaN.
    let mut bad = m.clone();
    bad[3].mean_a_m = f64::NAN;
    let e = est.estimate(&bad, &att).unwrap_err();
    assert!(matches!(e, EstimationError::NotFinite { index: 3, .. }));
    assert!(e.to_string().contains("measurements[3].mean_a_m"), "{e}");
    // No predicted decay: k3 = 0, so f is not observable.
    let flat = DragEstimator::new(ok, Decay::constant(0.0)).unwrap();
    assert_eq!(
        flat.estimate(&m, &att).unwrap_err(),
        EstimationError::ZeroPredictedDecay
    );
    // The series skips what cannot be estimated yet rather than failing.
    assert!(flat.estimate_series(&m, &att).unwrap().is_empty());
}

// --- The high-fidelity propagator: J2..J6, co-rotating Vallado drag, a wrong density or area. ---

struct Flown {
    measurements: Vec<MeanAMeasurement>,
    decay: Decay,
}

/// A paper CubeSat at 440 km / 51.5° / e = 0.0005 flown for `days` with the half-day pattern,
/// the truth's density scaled by `density_scale` and its area by `area_factor`; mean a measured
/// every orbit (dragfleet's averaging, noise-free). The model
/// decay: k3 of the nominal spacecraft with the effective density at the first measurement,
/// following the static profile with altitude.
fn fly(density_scale: f64, area_factor: f64, days: usize) -> Flown {
    let atm = Arc::new(ExponentialAtmosphere::vallado());
    let sc = Spacecraft::paper_cubesat();
    let b = sc.drag_area_per_mass_m2_kg();
    let forces = ForceModel {
        gravity: ZonalGravity::j2_to_j6(),
        drag: Some(DragModel {
            atmosphere: atm.clone(),
            density_scale: DensityScale::Constant(density_scale),
            epoch: start(),
        }),
    };
    let high = b * area_factor;
    let mut prop = Propagator::new(forces, IntegratorSettings::default(), high, high * U_LOW).unwrap();
    let s0 = KeplerianElements {
        a_m: R_EARTH_M + 440e3,
        e: 0.0005,
        i_rad: 51.5_f64.to_radians(),
        raan_rad: 0.3,
        argp_rad: 0.0,
        true_anomaly_rad: 0.0,
    }
    .to_cartesian();
    let avg = AveragingSettings::default();
    let m0 = mean_elements(&s0, &avg).unwrap();
    let reference = ReferenceOrbit::from_altitude(m0.a_m - R_EARTH_M, m0.i_rad).unwrap();
    let rho = effective_density_kg_m3(&m0, atm.as_ref(), &start()).unwrap();
    let k3 = LinearCoefficients::with_density(&reference, &sc, rho).k3_m_per_s;
    let decay = Decay::following(k3, m0.a_m, atm);
    let period = reference.period_s();
    let switches = switches_s(days);
    let mut measurements = vec![MeanAMeasurement {
        epoch: start(),
        mean_a_m: m0.a_m,
    }];
    let (mut s, mut t) = (s0, 0.0);
    while t + period <= days as f64 * 86_400.0 {
        s = prop
            .propagate_schedule(&s, t, t + period, AttitudeMode::HighDrag, &switches)
            .unwrap();
        t += period;
        measurements.push(MeanAMeasurement {
            epoch: start().plus_seconds(t),
            mean_a_m: mean_elements(&s, &avg).unwrap().a_m,
        });
    }
    Flown { measurements, decay }
}

fn recovers(density_scale: f64, area_factor: f64, truth: f64) {
    // Achieved: 0.6978 ± 0.0063 for 0.7 (−0.35σ), 1.2965 ± 0.0062 for 1.3 (−0.56σ), 0.8475 ±
    // 0.0063 for 0.85 (−0.40σ), 1.1468 ± 0.0062 for 1.15 (−0.51σ).
    // Ten days flown; the first three fitted with σ_a = 20 m of tracking noise added to each
    // mean a (seeded), the next week predicted from the fit (what a command plan's mean-orbit
    // carry does) and compared with the noise-free truth.
    let days = 10;
    let flown = fly(density_scale, area_factor, days);
    let att = attitude(days);
    let fit_end = 3.0 * 86_400.0;
    let n_fit = flown
        .measurements
        .partition_point(|m| m.epoch.seconds_since(&start()) <= fit_end);
    let (truth_fit, later) = flown.measurements.split_at(n_fit);
    let mut g = Gaussian::new(42);
    let fit: Vec<MeanAMeasurement> = truth_fit
        .iter()
        .map(|m| MeanAMeasurement {
            mean_a_m: m.mean_a_m + SIGMA_A * g.normal(),
            ..*m
        })
        .collect();
    let est = DragEstimator::new(
        DragEstimationSettings {
            sigma_a_m: SIGMA_A,
            window_s: fit_end,
            min_points: 5,
            max_step_s: 600.0,
        },
        flown.decay.clone(),
    )
    .unwrap();
    let e = est.estimate(&fit, &att).unwrap();
    eprintln!(
        "truth {truth}: f = {:.4} ± {:.4} (error {:+.4}, {:+.2}σ), χ²/ν {:.2}, rms {:.1} m, {} points, model decay {:.0} m",
        e.factor,
        e.sigma,
        e.factor - truth,
        (e.factor - truth) / e.sigma,
        e.chi2_reduced,
        e.residual_rms_m,
        e.points_used,
        e.predicted_decay_m
    );
    assert!(
        (e.factor - truth).abs() < 3.0 * e.sigma,
        "{} ± {}",
        e.factor,
        e.sigma
    );
    // The same fit without the noise: what is left is the model's own error, the effective
    // density's 0.3% at 440 km / e = 0.0005 (tests/decay.rs: measured / model 0.9969 over a day
    // at full drag). Achieved: f̂ / truth = 0.9978 in all four cases, residual RMS 0.08–0.15 m. Tolerance
    // 0.5% (the effective density's stated accuracy is 1%).
    let clean = est.estimate(truth_fit, &att).unwrap();
    eprintln!(
        "noise-free: f = {:.5}, / truth {:.5}, rms {:.2} m",
        clean.factor,
        clean.factor / truth,
        clean.residual_rms_m
    );
    assert!((clean.factor / truth - 1.0).abs() < 5e-3, "{}", clean.factor);
    // The week after the fit predicted: with f̂ from the fit's start, and with the model as it
    // stands (f = 1) from the fitted a at the fit's last epoch.
    let times: Vec<Epoch> = later.iter().map(|m| m.epoch).collect();
    let with_f = est.predict(&e, &att, &times);
    let unit = DragEstimate {
        factor: 1.0,
        window_start: e.epoch,
        a_start_m: e.a_end_m,
        ..e
    };
    let unit = est.predict(&unit, &att, &times);
    let worst = |p: &[PredictedA]| {
        p.iter()
            .zip(later)
            .map(|(p, m)| (p.a_m - m.mean_a_m).abs())
            .fold(0.0, f64::max)
    };
    let (err_f, err_1) = (worst(&with_f), worst(&unit));
    let sigma_end = with_f.iter().map(|p| p.sigma_m).fold(0.0, f64::max);
    eprintln!(
        "the week's worst error: {err_f:.1} m with f̂ (predicted 1-σ up to {sigma_end:.1} m), {err_1:.1} m with f = 1"
    );
    // Achieved: 2.1 / 3.9 / 2.7 / 3.6 m (f = 0.7 / 1.3 / 0.85 / 1.15) with f̂, predicted 1-σ up
    // to 29–31 m; with f = 1, 1185 / 1201 / 605 / 588 m.
    // With f̂ the error stays within 3 predicted σ plus 3 m of the model's own error (0.3% of
    // the week's decay, which the fit takes mostly into f̂); with f = 1 it is |1 − f| / f of the
    // week's decay (~0.43 × 2.8 km at f = 0.7).
    assert!(err_f < 3.0 * sigma_end + 3.0, "{err_f}");
    assert!(err_f < 0.25 * err_1, "{err_f} vs {err_1}");
}

#[test]
fn val_the_propagator_flown_in_air_thirty_percent_thinner_gives_f_0_7() {
    recovers(0.7, 1.0, 0.7);
}

#[test]
fn val_the_propagator_flown_with_fifteen_percent_less_area_gives_f_0_85() {
    recovers(1.0, 0.85, 0.85);
}

#[test]
fn val_the_propagator_flown_in_air_thirty_percent_denser_gives_f_1_3() {
    recovers(1.3, 1.0, 1.3);
}

#[test]
fn val_the_propagator_flown_with_fifteen_percent_more_area_gives_f_1_15() {
    recovers(1.0, 1.15, 1.15);
}
