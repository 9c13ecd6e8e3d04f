#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Eclipse windows against an independent computation: Orekit 13.1.9's EclipseDetector with the
//! JPL DE440 Sun (scripts/eclipse_reference.py, data in tests/data/eclipse/reference.json), on
//! circular two-body orbits in TEME that both codes build from the same formula.
//!
//! Our Sun is the Astronomical Almanac low-precision series (0.01°, apparent place) and our
//! shadow the cylinder; Orekit's Sun is geometric (the two differ by the 20″ aberration). Those
//! move the shadow edges by a few tenths of a second at these β (the reference's own estimate:
//! 0.1–0.45 s per 20″; measured: within 0.2 s), so the cylinder edges are held to 0.5 s; and
//! every cylinder eclipse must fall inside Orekit's penumbra and contain its umbra.

use std::f64::consts::TAU;

use flight_dynamics::eclipse::{
    anti_solar_argument_of_latitude, beta_angle_rad, cylindrical_eclipse_fraction, in_cylindrical_shadow,
    shadow_intervals,
};
use flight_dynamics::mean_track::circular_position_m;
use flight_dynamics::sun::sun_direction;
use flight_dynamics::time::Epoch;

#[test]
fn val_cylindrical_eclipses_match_orekit_eclipse_detector() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/eclipse/reference.json"
    ))
    .unwrap();
    let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mu = doc["mu_m3_s2"].as_f64().unwrap();
    let r_e = doc["earth_radius_m"].as_f64().unwrap();
    assert!((r_e - flight_dynamics::constants::R_EARTH_M).abs() < 1e-6);
    let mut compared = 0;
    for case in doc["cases"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let epoch = Epoch::parse(case["epoch_utc"].as_str().unwrap()).unwrap();
        let a = r_e + case["altitude_m"].as_f64().unwrap();
        let i = case["inclination_deg"].as_f64().unwrap().to_radians();
        let raan = case["raan_deg"].as_f64().unwrap().to_radians();
        let u0 = case["u0_deg"].as_f64().unwrap().to_radians();
        let span = case["span_s"].as_f64().unwrap();
        let n = (mu / a.powi(3)).sqrt();
        let sun = |t: f64| sun_direction(&epoch.plus_seconds(t));
        let pos = |t: f64| circular_position_m(a, i, raan, u0 + n * t);
        let ours = shadow_intervals(&mut |t| in_cylindrical_shadow(&pos(t), &sun(t)), 0.0, span, 20.0);
        let refs = case["eclipses"].as_array().unwrap();
        // Only eclipses entirely inside the span are in the reference.
        let ours: Vec<_> = ours.into_iter().filter(|(s, e)| *s > 0.0 && *e < span).collect();
        assert_eq!(ours.len(), refs.len(), "{name}: eclipse count");
        // β from our Sun and the reference's (signed: + on the side of r × v).
        let beta = beta_angle_rad(raan, i, &sun(0.0)).to_degrees();
        assert!(
            (beta - case["beta_deg_at_epoch"].as_f64().unwrap()).abs() < 0.02,
            "{name}: β {beta}"
        );
        for ((s, e), r) in ours.iter().zip(refs) {
            let g = |k: &str| r[k].as_f64().unwrap();
            assert!(
                (s - g("cylinder_entry_s")).abs() < 0.5,
                "{name}: entry {s} vs {}",
                g("cylinder_entry_s")
            );
            assert!(
                (e - g("cylinder_exit_s")).abs() < 0.5,
                "{name}: exit {e} vs {}",
                g("cylinder_exit_s")
            );
            assert!(
                *s >= g("penumbra_entry_s") - 0.5 && *s <= g("umbra_entry_s") + 0.5,
                "{name}"
            );
            assert!(
                *e <= g("penumbra_exit_s") + 0.5 && *e >= g("umbra_exit_s") - 0.5,
                "{name}"
            );
            // The closed form at this pass's β gives the same duration, and the anti-solar
            // argument of latitude its centre.
            let mid = 0.5 * (s + e);
            let b = beta_angle_rad(raan, i, &sun(mid));
            let dur = cylindrical_eclipse_fraction(a, b) * TAU / n;
            let ref_dur = g("cylinder_exit_s") - g("cylinder_entry_s");
            assert!((dur - ref_dur).abs() < 1.0, "{name}: duration {dur} vs {ref_dur}");
            let centre_u = anti_solar_argument_of_latitude(raan, i, &sun(mid));
            let ref_mid_u = u0 + n * 0.5 * (g("cylinder_entry_s") + g("cylinder_exit_s"));
            let du = (centre_u - ref_mid_u + TAU * 0.5).rem_euclid(TAU) - TAU * 0.5;
            assert!((du / n).abs() < 0.5, "{name}: centre off by {} s", du / n);
            compared += 1;
        }
    }
    assert!(compared >= 40, "{compared}");
}
