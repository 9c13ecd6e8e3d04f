#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The linear model's decay with the effective density against the high-fidelity propagator it
//! stands for: a day flown at full drag (J2..J6, co-rotating Vallado atmosphere at the geodetic
//! altitude), the decay of mean a measured by dragfleet's averaging, within 1% (issue 11), where
//! the paper's k3 (density at a − R_E, inertial speed) is several per cent off.

use std::sync::Arc;

use flight_dynamics::constants::{MU_EARTH_M3_S2, R_EARTH_M};
use flight_dynamics::decay::{DragWeighted, decay_model, effective_density_kg_m3};
use flight_dynamics::elements::KeplerianElements;
use flight_dynamics::forces::ZonalGravity;
use flight_dynamics::integrator::IntegratorSettings;
use flight_dynamics::mean_elements::{AveragingSettings, MeanElements, mean_elements};
use flight_dynamics::mean_track::{AttitudeHistory, Decay, MeanState, MeanTrack, carry_through};
use flight_dynamics::propagator::{AttitudeMode, DensityScale, DragModel, ForceModel, Propagator};
use flight_dynamics::time::Epoch;
use flight_dynamics::{Atmosphere, ExponentialAtmosphere, Spacecraft};

/// The paper's CubeSat in the high-fidelity model (J2..J6, co-rotating Vallado drag at the
/// geodetic altitude): the atmosphere, the spacecraft, its C_d A/m, the epoch and the propagator.
fn high_fidelity() -> (Arc<dyn Atmosphere>, Spacecraft, f64, Epoch, Propagator) {
    let atm: Arc<dyn Atmosphere> = Arc::new(ExponentialAtmosphere::vallado());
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
    let prop = Propagator::new(forces, IntegratorSettings::default(), b, b * sc.u_min()).unwrap();
    (atm, sc, b, epoch, prop)
}

fn flown_day(alt_km: f64, inc_deg: f64, e: f64, argp_deg: f64) -> (MeanElements, MeanElements, f64, f64) {
    let (atm, _, b, epoch, mut prop) = high_fidelity();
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

/// Two days flown HIGH_DRAG a quarter orbit around perigee (e = 0.005, ω = 0, so θ ∈ [−45°, 45°])
/// and LOW_DRAG elsewhere, the switches placed on the mean track; the decay of mean a measured by
/// dragfleet's averaging. Returns (measured, carried by time, carried by drag) decays [m].
fn perigee_windows(centre_deg: f64) -> (f64, f64, f64) {
    let (atm, sc, b, epoch, mut prop) = high_fidelity();
    let s0 = KeplerianElements {
        a_m: R_EARTH_M + 440e3,
        e: 0.005,
        i_rad: 51.5_f64.to_radians(),
        raan_rad: 0.3,
        argp_rad: 0.0,
        true_anomaly_rad: 0.0,
    }
    .to_cartesian();
    let avg = AveragingSettings::default();
    let m0 = mean_elements(&s0, &avg).unwrap();
    let initial = MeanState { epoch, elements: m0 };
    let model = decay_model(&m0, atm.as_ref(), &epoch).unwrap();
    let k3 = -model.effective_density_kg_m3 * b * (MU_EARTH_M3_S2 * m0.a_m).sqrt();
    let decay = Decay::following(k3, m0.a_m, atm.clone());
    let t1 = 2.0 * 86_400.0;
    let end = epoch.plus_seconds(t1);
    // The switches where the mean track crosses the window's edges.
    let low_track = MeanTrack::propagate(
        &initial,
        &decay,
        &AttitudeHistory::new(AttitudeMode::LowDrag, sc.u_min()),
        &end,
        30.0,
    );
    let (c, half) = (centre_deg.to_radians(), 45_f64.to_radians());
    let mut switches: Vec<(Epoch, AttitudeMode)> = low_track
        .crossings(&mut |_| c - half, &epoch, &end)
        .into_iter()
        .map(|t| (t, AttitudeMode::HighDrag))
        .chain(
            low_track
                .crossings(&mut |_| c + half, &epoch, &end)
                .into_iter()
                .map(|t| (t, AttitudeMode::LowDrag)),
        )
        .collect();
    switches.sort_by_key(|x| x.0);
    let mut history = AttitudeHistory::new(AttitudeMode::LowDrag, sc.u_min());
    history.add_window(epoch, end, switches.clone());
    let in_s: Vec<(f64, AttitudeMode)> = switches
        .iter()
        .map(|(t, m)| (t.seconds_since(&epoch), *m))
        .collect();
    let s1 = prop
        .propagate_schedule(&s0, 0.0, t1, history.mode_at(&epoch), &in_s)
        .unwrap();
    let measured = mean_elements(&s1, &avg).unwrap().a_m - m0.a_m;
    let by_time = carry_through(&initial, &decay, &history, &[end], 60.0)[0][0] - m0.a_m;
    let weighted = DragWeighted::new(&history, &initial, &decay, &model.profile, &end);
    let by_drag = carry_through(&initial, &decay, &weighted, &[end], 60.0)[0][0] - m0.a_m;
    (measured, by_time, by_drag)
}

#[test]
fn val_windows_at_perigee_decay_by_where_they_are_flown_not_by_their_time() {
    // The propagator is the reference. A quarter orbit at perigee of an e = 0.005 orbit meets
    // air ~1.5× the orbit's mean (a/H · e ≈ 0.58 at the peak, less over ±45°), at apogee ~0.5×:
    // counted by time, the carry misses the decay by tens of per cent either way; counted on
    // the drag profile it is within a few per cent: the effective density's own 1% (above) and
    // the profile's eccentric term, kept to first order in x = a e / H ≈ 0.58 where the density
    // exp(x cos ψ) also has a second harmonic (2 I₂(x) / I₀(x) ≈ 0.08) that both windows miss.
    for (centre, label) in [(0.0, "perigee"), (180.0, "apogee")] {
        let (measured, by_time, by_drag) = perigee_windows(centre);
        eprintln!(
            "windows at {label}: measured {measured:.1} m, carried by time {by_time:.1} m ({:+.1}%), by drag {by_drag:.1} m ({:+.1}%)",
            100.0 * (by_time / measured - 1.0),
            100.0 * (by_drag / measured - 1.0)
        );
        assert!(
            (by_time / measured - 1.0).abs() > 0.1,
            "{label}: by time {by_time} vs {measured}"
        );
        assert!(
            (by_drag / measured - 1.0).abs() < 0.03,
            "{label}: by drag {by_drag} vs {measured}"
        );
    }
}
