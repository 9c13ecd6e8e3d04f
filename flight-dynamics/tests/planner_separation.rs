#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Closest approaches (`Plan::separations`) against direct geometry: two circular orbits of equal
//! inclination placed in 3-D, their distance minimized over the argument of latitude; and against
//! the LP's own bound on Δa, which caps the radial separation at every crossing.

use flight_dynamics::LinearCoefficients;
use flight_dynamics::planner::{
    FormationProblem, PairEccentricity, Plan, PlanRequest, PlannerSettings, RelativeState, ThetaBound,
    crossing_separation_m, phase_separation_m, separations, worst_phase_separation_m,
};

#[path = "../benches/common/mod.rs"]
mod common;
use common::{request, t};

/// Position [m] on a circular orbit of radius r, node Ω, inclination i, argument of latitude u.
fn position(r: f64, raan: f64, inc: f64, u: f64) -> [f64; 3] {
    let (so, co) = raan.sin_cos();
    let (su, cu) = u.sin_cos();
    let (si, ci) = inc.sin_cos();
    [
        r * (co * cu - so * su * ci),
        r * (so * cu + co * su * ci),
        r * su * si,
    ]
}

/// The least distance between a satellite at (r, Ω = 0, u) and one at (r + Δa, ΔΩ, u + Δθ) as the
/// pair goes round (u over a revolution, 20,000 samples).
fn least_distance(r: f64, inc: f64, da: f64, dtheta: f64, draan: f64) -> f64 {
    (0..20_000)
        .map(|k| {
            let u = std::f64::consts::TAU * f64::from(k) / 20_000.0;
            let p = position(r, 0.0, inc, u);
            let q = position(r + da, draan, inc, u + dtheta);
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        })
        .fold(f64::INFINITY, f64::min)
}

/// The canonical plan of `req` with its coefficients, reference a [m] and inclination [rad].
fn canonical(req: PlanRequest) -> (LinearCoefficients, f64, f64, Plan) {
    let (c, r0, inc) = (
        req.coefficients,
        req.orbit.semi_major_axis_m(),
        req.orbit.inclination_rad(),
    );
    let plan = FormationProblem::new(req)
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    (c, r0, inc, plan)
}

#[test]
fn val_a_closest_approach_is_the_least_3d_distance_of_the_two_orbits_over_a_revolution() {
    // The paper's §V-A pair laps the chief twice (ℓ = 2): its crossings.
    let req = request(440.0, 51.5, 10.0, 1500, vec![t(0.0, 2)]);
    let (c, r0, inc, plan) = canonical(req);
    let s = plan.separations[0];
    assert_eq!((s.a, s.b), (1, 2));
    assert!(s.crossing, "{s:?}");
    // The pair's state at the crossing, from the plan's nodes either side (the step's exact
    // zero-order hold, as the LP flies it).
    let k = s.at_orbits.floor() as usize;
    let tau = (s.at_orbits - k as f64) * plan.period_s;
    let (da0, du) = (plan.da_m[0][k], plan.u[1][k] - plan.u[0][k]);
    let (k1, k2, k3) = (c.k1_rad_per_m_s, c.k2_rad_per_m_s, c.k3_m_per_s);
    let draan = plan.predicted_draan_rad(&c, &[0.0]);
    let da = da0 + k3 * du * tau;
    let dtheta = plan.dtheta_rad[0][k] + k1 * da0 * tau + 0.5 * k1 * k3 * du * tau * tau;
    let draan = draan[0][k] + k2 * da0 * tau + 0.5 * k2 * k3 * du * tau * tau;
    assert!((da - s.da_m).abs() < 1e-6, "{da} vs {}", s.da_m);
    let direct = least_distance(r0, inc, da, dtheta, draan);
    // The reported separation is a bound below the direct distance whatever u is, and at a
    // crossing it is the direct one: within 0.5% (the samples' spacing along the track and the
    // curvature over the along-track offset of the cross-track zero).
    assert!(
        s.min_separation_m <= direct * 1.000_001,
        "{} > {direct}",
        s.min_separation_m
    );
    assert!(
        (s.min_separation_m / direct - 1.0).abs() < 5e-3,
        "{} vs {direct}",
        s.min_separation_m
    );
}

#[test]
fn val_a_pair_held_within_2_km_of_da_crosses_with_at_most_2_km_and_is_flagged_under_3_km() {
    // ℓ = 1 to the opposite side (Δθ* = 1.5 rev): the member crosses the chief's place once,
    // mid-maneuver, with |Δa| ≤ 2 km (the LP's bound), so the radial separation there is at most
    // 2 km and a 3 km minimum flags it. (The canonical LP keeps nobody apart: judged afterwards.)
    let req = request(440.0, 51.5, 2.0, 6000, vec![t(0.5, 1)]);
    let (c, r0, inc, plan) = canonical(req);
    let s = separations(&plan, &c, r0, inc, &[RelativeState::default()], 3000.0)[0];
    assert!(s.crossing, "{s:?}");
    assert!(s.da_m.abs() <= 2000.0 + 1e-3, "{s:?}");
    assert!((s.min_separation_m - s.da_m.abs()).abs() < 1e-6, "{s:?}");
    assert!(s.below_minimum && s.starts_together, "{s:?}");
    // Judged against 1 km the crossing is clear: the single pair's optimum is bang-bang (paper
    // §IV), drifting at the Δa bound through the crossing.
    let s = separations(&plan, &c, r0, inc, &[RelativeState::default()], 1000.0)[0];
    assert!(!s.below_minimum, "{s:?}");
}

/// The least distance [m] of a pass between a circular chief (radius r0, node 0) and a member of
/// a = r0 + Δa whose eccentricity vector a·(e cos ω, e sin ω) is `de_m`, node ΔΩ, both at
/// inclination `inc`, exact two-body geometry (Kepler's equation, positions in 3-D): as the pair
/// passes, its along-track angle sweeps through zero, so the least over the chief's argument of
/// latitude λ and over the member's mean along-track offset δ about ψ = 0 (20,000 samples of λ,
/// each minimized over |δ| ≤ 0.002 rad by golden section, the best sample refined the same way).
fn two_body_pass_m(r0: f64, inc: f64, da: f64, de_m: [f64; 2], draan: f64) -> f64 {
    two_body_pass_tilted_m(r0, inc, da, de_m, draan, 0.0)
}

/// As `two_body_pass_m`, the member's plane also `di` more inclined.
fn two_body_pass_tilted_m(r0: f64, inc: f64, da: f64, de_m: [f64; 2], draan: f64, di: f64) -> f64 {
    two_body_least_m(r0, (inc, di), da, [0.0, 0.0], de_m, draan, None)
}

/// As `two_body_pass_m`, the chief on an orbit of eccentricity vector `chief_m` (times r0, ω from
/// its node) and the member's `chief_m` + `de_m`, with the member's mean along-track offset δ
/// fixed at `along_rad` where given (the least over λ alone).
fn two_body_least_m(
    r0: f64,
    (inc, di): (f64, f64),
    da: f64,
    chief_m: [f64; 2],
    de_m: [f64; 2],
    draan: f64,
    along_rad: Option<f64>,
) -> f64 {
    // A Kepler orbit's position at mean argument of latitude λ: M = λ − ω, Kepler's equation for E.
    let kepler = |a: f64, ev: [f64; 2], raan: f64, inc: f64, lambda: f64| {
        let e = ev[0].hypot(ev[1]) / r0;
        let w = ev[1].atan2(ev[0]);
        let m = lambda - w;
        let mut ea = m;
        for _ in 0..30 {
            ea -= (ea - e * ea.sin() - m) / (1.0 - e * ea.cos());
        }
        let nu = 2.0 * ((1.0 + e).sqrt() * (0.5 * ea).sin()).atan2((1.0 - e).sqrt() * (0.5 * ea).cos());
        position(a * (1.0 - e * ea.cos()), raan, inc, nu + w)
    };
    let member_m = [chief_m[0] + de_m[0], chief_m[1] + de_m[1]];
    let golden = |lo: f64, hi: f64, f: &dyn Fn(f64) -> f64| {
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut lo, mut hi) = (lo, hi);
        for _ in 0..80 {
            let (x, y) = (hi - g * (hi - lo), lo + g * (hi - lo));
            if f(x) < f(y) {
                hi = y;
            } else {
                lo = x;
            }
        }
        f(0.5 * (lo + hi))
    };
    let at = |lambda: f64| {
        let p = kepler(r0, chief_m, 0.0, inc, lambda);
        // ψ = Δλ + ΔΩ cos i = δ.
        let d = |delta: f64| {
            let q = kepler(
                r0 + da,
                member_m,
                draan,
                inc + di,
                lambda - draan * inc.cos() + delta,
            );
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        };
        along_rad.map_or_else(|| golden(-0.002, 0.002, &d), d)
    };
    let n = 20_000;
    let step = std::f64::consts::TAU / f64::from(n);
    let best = (0..n)
        .map(|k| f64::from(k) * step)
        .min_by(|x, y| at(*x).total_cmp(&at(*y)))
        .unwrap();
    golden(best - step, best + step, &at)
}

#[test]
fn val_a_crossing_between_planes_apart_is_as_close_as_two_body_orbits_come_where_the_planes_cross() {
    // A pass at Δa = 1.4 km, a|Δe| = 700 m, the planes 0.74° apart (one lap at 440 km / 51.5°,
    // 69 km across the track at most): the two can meet only near u = ±90°, where the planes
    // cross, so only the part of Δe radial there counts: |Δa| − a|Δe| with Δe along ω = 90°,
    // nearly |Δa| along the line of nodes. Against exact two-body geometry; the first-order model
    // leaves out terms of a·e·ΔΩ (~9 m here) and e·Δa: within 15 m.
    let (r0, inc, da, draan) = (
        6_818_137.0,
        51.5_f64.to_radians(),
        1400.0,
        -0.743_f64.to_radians(),
    );
    for w_deg in [0.0_f64, 45.0, 90.0, 135.0, 200.0] {
        let w = w_deg.to_radians();
        let de = [700.0 * w.cos(), 700.0 * w.sin()];
        let model = phase_separation_m(da, None, de, [0.0, r0 * draan * inc.sin()]);
        let reference = two_body_pass_m(r0, inc, da, de, draan);
        assert!(
            (model - reference).abs() < 15.0,
            "ω = {w_deg}°: model {model:.1} m, two-body {reference:.1} m"
        );
    }
    // The same planes, no node difference: the worst phase, |Δa| − a|Δe|, whatever ω.
    for w_deg in [0.0_f64, 90.0] {
        let w = w_deg.to_radians();
        let de = [700.0 * w.cos(), 700.0 * w.sin()];
        let model = phase_separation_m(da, None, de, [0.0, 0.0]);
        assert!((model - 700.0).abs() < 1e-6, "ω = {w_deg}°: {model}");
        let reference = two_body_pass_m(r0, inc, da, de, 0.0);
        assert!(
            (model - reference).abs() < 15.0,
            "ω = {w_deg}°: model {model:.1} m, two-body {reference:.1} m"
        );
    }
}

#[test]
fn val_a_crossing_between_planes_of_different_inclination_is_as_close_as_two_body_orbits_come() {
    // The pass of the test above with the member's plane also tilted by Δi (a deployment's
    // dispersion: 0.005° is 595 m at a, 0.02° is 2.4 km): the cross-track part is then
    // a (Δi sin u − ΔΩ sin i cos u) (D'Amico 2010, §2.2, the relative inclination vector), whose
    // zeros move off u = ±90° by atan(Δi / (ΔΩ sin i)), and the radial part of Δe that counts
    // moves with them. With ΔΩ = 0 (one node) the planes cross at the nodes instead. Against
    // exact two-body geometry: within 15 m (as above), where leaving Δi out errs by hundreds.
    let (r0, inc, da) = (6_818_137.0, 51.5_f64.to_radians(), 1400.0);
    let mut worst_plain = 0.0_f64;
    for (draan_deg, di_deg, w_deg) in [
        (-0.743_f64, 0.005_f64, 0.0_f64),
        (-0.743, 0.02, 0.0),
        (-0.743, -0.02, 135.0),
        (0.0, 0.02, 0.0),
        (0.0, 0.01, 90.0),
    ] {
        let (draan, di, w) = (draan_deg.to_radians(), di_deg.to_radians(), w_deg.to_radians());
        let de = [700.0 * w.cos(), 700.0 * w.sin()];
        let cross = [r0 * di, r0 * draan * inc.sin()];
        let model = crossing_separation_m(da, de, cross);
        let plain = crossing_separation_m(da, de, [0.0, cross[1]]);
        let reference = two_body_pass_tilted_m(r0, inc, da, de, draan, di);
        assert!(
            (model - reference).abs() < 15.0,
            "ΔΩ {draan_deg}°, Δi {di_deg}°, ω {w_deg}°: model {model:.1} m, Δi left out {plain:.1} m, two-body {reference:.1} m"
        );
        worst_plain = worst_plain.max((plain - reference).abs());
    }
    assert!(worst_plain > 100.0, "Δi matters here: {worst_plain} m");
}

#[test]
fn val_on_eccentric_orbits_the_one_ahead_in_node_counts_its_eccentricity_turned_by_dnode_cos_i() {
    // Both on orbits of the frozen eccentricity's size (a e = 5.86 km, 0.00086 at 440 km), 700 m
    // of a|Δe| apart, the planes 2.23° apart (three laps): abreast, the member is ΔΩ cos i
    // behind in its own argument of latitude, so its eccentricity vector counts turned by that
    // (`PairEccentricity::effective_m`): a e ΔΩ cos i ≈ 140 m more or less than the plain
    // difference would say, by the perigee's place. Against exact two-body geometry, abreast and
    // 1.4 km along the track: within 25 m (measured 0.3–23 m; the model is first order, and
    // a ΔΩ², a e ΔΩ² are tens of metres here), where the plain difference is off by up to 158 m.
    let (r0, inc, da, draan) = (
        6_818_137.0,
        51.5_f64.to_radians(),
        1400.0,
        -2.229_f64.to_radians(),
    );
    let mut worst_plain = 0.0_f64;
    for (wc_deg, wd_deg) in [(90.0_f64, 45.0_f64), (0.0, 90.0), (180.0, 200.0), (300.0, 10.0)] {
        let (wc, wd) = (wc_deg.to_radians(), wd_deg.to_radians());
        let chief = [5860.0 * wc.cos(), 5860.0 * wc.sin()];
        let de = [700.0 * wd.cos(), 700.0 * wd.sin()];
        let pair = PairEccentricity {
            a_m: chief,
            b_m: [chief[0] + de[0], chief[1] + de[1]],
        };
        let cross = [0.0, r0 * draan * inc.sin()];
        for psi in [None, Some(2e-4_f64)] {
            let phase = draan * inc.cos() - psi.unwrap_or(0.0);
            let model = phase_separation_m(
                da,
                psi.map(|p| 2.0 * r0 * (0.5 * p).sin()),
                pair.effective_m(phase),
                cross,
            );
            let plain = phase_separation_m(da, psi.map(|p| 2.0 * r0 * (0.5 * p).sin()), de, cross);
            let reference = two_body_least_m(r0, (inc, 0.0), da, chief, de, draan, psi);
            assert!(
                (model - reference).abs() < 25.0,
                "ω_c {wc_deg}°, Δe at {wd_deg}°, ψ {psi:?}: model {model:.1} m, plain {plain:.1} m, two-body {reference:.1} m"
            );
            worst_plain = worst_plain.max((plain - reference).abs());
        }
    }
    assert!(worst_plain > 100.0, "the turn matters here: {worst_plain} m");
}

#[test]
fn val_a_pair_near_a_crossing_is_as_close_as_two_body_orbits_come_at_its_along_track_offset() {
    // The pair above 1.36 km ahead or behind in the mean (ψ = ±0.0002 rad) instead of abreast:
    // the along-track part of the eccentricity ellipse (±2a|Δe|, its sign by the phase) now
    // counts too (`phase_separation_m`, the signed chord as the offset). Against exact two-body
    // geometry at that offset, the least over the argument of latitude: within 15 m.
    let (r0, inc, da, draan) = (
        6_818_137.0,
        51.5_f64.to_radians(),
        1400.0,
        -0.743_f64.to_radians(),
    );
    for (w_deg, psi) in [
        (45.0_f64, 2e-4_f64),
        (45.0, -2e-4),
        (200.0, 2e-4),
        (200.0, -2e-4),
        (300.0, 5e-4),
    ] {
        let w = w_deg.to_radians();
        let de = [700.0 * w.cos(), 700.0 * w.sin()];
        let chord = 2.0 * r0 * (0.5 * psi).sin();
        let model = phase_separation_m(da, Some(chord), de, [0.0, r0 * draan * inc.sin()]);
        let reference = two_body_least_m(r0, (inc, 0.0), da, [0.0, 0.0], de, draan, Some(psi));
        assert!(
            (model - reference).abs() < 15.0,
            "ω = {w_deg}°, ψ = {psi}: model {model:.1} m, two-body {reference:.1} m"
        );
        // Never below the worst-phase bound, never below the pass itself.
        assert!(model >= worst_phase_separation_m(psi, da, r0, 700.0) - 1e-9);
        assert!(model >= phase_separation_m(da, None, de, [0.0, r0 * draan * inc.sin()]) - 1e-9);
        assert!(model >= crossing_separation_m(da, de, [0.0, r0 * draan * inc.sin()]) - 1e-9);
    }
}

#[test]
fn val_a_crossing_is_lowered_by_the_pairs_eccentricity_difference_and_expected_as_two_body_orbits_pass() {
    // The 2 km pair of the test above laps the chief once (ΔΩ = k4 Δθ at the crossing, the
    // fundamental limit), its mean eccentricity vector 500 m / a off the circular chief's at the
    // start: about the mean separation the member moves ±ε = 500 m radially over an orbit, so the
    // crossing is kept as |Δa| − ε, the worst phase. Its expected separation counts the phase:
    // the vector turned by J2 at ω̇ = ¾ n J2 (R/a)² (5 cos² i − 1) until the pass (Vallado,
    // eq. 9-41), the planes ΔΩ apart there, it is the two-body pass of those orbits within 15 m.
    let req = request(440.0, 51.5, 2.0, 6000, vec![t(0.5, 1)]);
    let (c, r0, inc, plan) = canonical(req);
    let eps = 500.0;
    // A circular chief: the member's own eccentricity vector is the difference.
    let initial = [RelativeState {
        de_m: [eps, 0.0],
        e_m: Some([eps, 0.0]),
        di_rad: 0.0,
        ..RelativeState::default()
    }];
    let s = separations(&plan, &c, r0, inc, &initial, 1000.0)[0];
    assert!(s.crossing, "{s:?}");
    assert!((s.eccentricity_m - eps).abs() < 1e-9, "{s:?}");
    assert!((s.min_separation_m - (s.da_m.abs() - eps)).abs() < 1e-6, "{s:?}");
    let k4 = c.k4;
    let draan = k4 * s.along_track_rad / (1.0 + k4 * inc.cos());
    let mu = flight_dynamics::constants::MU_EARTH_M3_S2;
    let n0 = (mu / r0.powi(3)).sqrt();
    let wdot = 0.75
        * n0
        * flight_dynamics::constants::J2
        * (flight_dynamics::constants::R_EARTH_M / r0).powi(2)
        * (5.0 * inc.cos().powi(2) - 1.0);
    let turn = wdot * s.at_orbits * c.period_s;
    let de = [eps * turn.cos(), eps * turn.sin()];
    let reference = two_body_pass_m(r0, inc, s.da_m.abs(), de, draan);
    assert!(
        (reference - s.expected_separation_m).abs() < 15.0,
        "two-body pass {reference} m against the plan's expected {} m (Δa {} m, ΔΩ {}°)",
        s.expected_separation_m,
        s.da_m,
        draan.to_degrees()
    );
    // Lower than Δa alone, higher than the worst phase (Δe is not all radial where the planes cross).
    assert!(
        s.expected_separation_m < s.da_m.abs() && s.expected_separation_m > s.min_separation_m,
        "{s:?}"
    );
    // Unknown perigees: the expected separation is the bound.
    let unknown = [RelativeState {
        de_m: [eps, 0.0],
        ..RelativeState::default()
    }];
    let s = separations(&plan, &c, r0, inc, &unknown, 1000.0)[0];
    assert!(
        (s.expected_separation_m - s.min_separation_m).abs() < 1e-9,
        "{s:?}"
    );
}

#[test]
fn each_pairs_eccentricity_is_the_difference_of_its_members_vectors() {
    // Against the chief 300 m each; among the members 300√2, 600 and 300√2 (plane geometry).
    let mut req = scenario_1();
    req.initial[0].de_m = [300.0, 0.0];
    req.initial[1].de_m = [0.0, 300.0];
    req.initial[2].de_m = [-300.0, 0.0];
    let (c, r0, inc, plan) = canonical(req.clone());
    let expected = |a: usize, b: usize| match (a, b) {
        (1, _) => 300.0,
        (2, 4) => 600.0,
        _ => 300.0 * 2f64.sqrt(),
    };
    let all = separations(&plan, &c, r0, inc, &req.initial, 1000.0);
    assert_eq!(all.len(), 6);
    for s in &all {
        assert!((s.eccentricity_m - expected(s.a, s.b)).abs() < 1e-9, "{s:?}");
    }
}

#[test]
fn val_a_crossing_kept_apart_is_passed_at_the_minimum_plus_the_pairs_eccentricity_or_refused() {
    // The 2 km pair above must cross the chief's place. With ε = 500 m a crossing is 1 km apart
    // at the worst phase only at |Δa| ≥ 1.5 km, within the 2 km bound: kept apart, it passes
    // there (its optimum drifts through at the bound, so no gate is needed). With ε = 1200 m it
    // would need 2.2 km, more than the bound gives: refused, naming the Δa bounds (with ε = 0 the
    // same pair is kept apart at 1 km: `val_a_crossing_the_targets_require…` needs 3 km).
    let with = |eps: f64| {
        let mut req = request(440.0, 51.5, 2.0, 6000, vec![t(0.5, 1)]);
        req.initial[0].de_m = [0.0, eps];
        FormationProblem::new(req).unwrap().solve(&kept_apart_settings())
    };
    let plan = with(500.0).unwrap();
    let s = plan.separations[0];
    assert!(s.crossing && s.da_m.abs() >= 1500.0 - 1e-3, "{s:?}");
    assert!(!s.below_minimum, "{s:?}");
    let err = with(1200.0).unwrap_err();
    assert_eq!(err.kind(), "too_close");
    let text = err.to_string();
    assert!(
        text.contains("satellites 1 and 2") && text.contains("da_min_km"),
        "{text}"
    );
}

fn scenario_1() -> PlanRequest {
    request(440.0, 51.5, 100.0, 1400, vec![t(0.0, 1), t(0.0, 2), t(0.0, 3)])
}

#[test]
fn val_scenario_1_is_kept_a_kilometre_apart_at_no_less_than_the_canonical_cost() {
    let canonical = FormationProblem::new(scenario_1())
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    let settings = PlannerSettings {
        min_separation_m: 1000.0,
        keep_apart: true,
        ..PlannerSettings::default()
    };
    let plan = FormationProblem::new(scenario_1())
        .unwrap()
        .solve(&settings)
        .unwrap();
    // Every pair, once apart, stays at least the minimum apart (1 mm: the flag's tolerance).
    for s in &plan.separations {
        assert!(s.min_separation_m >= 1000.0 - 1e-3, "{s:?}");
        assert!(!s.below_minimum);
    }
    // Every pair the canonical optimum brings closer than 1 km (its report, judged at 1 km) is
    // among those held back.
    let (c, r0, inc) = {
        let r = scenario_1();
        (
            r.coefficients,
            r.orbit.semi_major_axis_m(),
            r.orbit.inclination_rad(),
        )
    };
    let flagged: Vec<(usize, usize)> =
        separations(&canonical, &c, r0, inc, &[RelativeState::default(); 3], 1000.0)
            .iter()
            .filter(|s| s.below_minimum)
            .map(|s| (s.a, s.b))
            .collect();
    assert!(!flagged.is_empty());
    for pair in &flagged {
        assert!(
            plan.kept_apart.contains(pair),
            "{pair:?} not in {:?}",
            plan.kept_apart
        );
    }
    // More constraints cannot lower an LP's optimum (1e-9: the solvers' gaps); the members still
    // reach their targets.
    assert!(plan.paper_cost >= canonical.paper_cost * (1.0 - 1e-9));
    assert!(plan.maneuver_orbits.is_some());
    for p in &plan.pairs {
        assert!((p.final_dtheta_rad - p.target_dtheta_rad).abs() < 1e-6);
    }
}

#[test]
fn val_a_crossing_the_targets_require_under_the_minimum_is_refused_naming_the_pair_and_orbit() {
    // As above: |Δa| ≤ 2 km at the crossing the target needs, against a 3 km minimum.
    let settings = PlannerSettings {
        min_separation_m: 3000.0,
        keep_apart: true,
        ..PlannerSettings::default()
    };
    let err = FormationProblem::new(request(440.0, 51.5, 2.0, 6000, vec![t(0.5, 1)]))
        .unwrap()
        .solve(&settings)
        .unwrap_err();
    assert_eq!(err.kind(), "too_close");
    let text = err.to_string();
    assert!(
        text.contains("satellites 1 and 2") && text.contains("at orbit"),
        "{text}"
    );
    assert!(text.contains("da_min_km"), "{text}");
}

#[test]
fn two_members_given_the_same_slot_are_refused() {
    let settings = PlannerSettings {
        min_separation_m: 1000.0,
        keep_apart: true,
        ..PlannerSettings::default()
    };
    let err = FormationProblem::new(request(440.0, 51.5, 10.0, 1500, vec![t(0.0, 2), t(0.0, 2)]))
        .unwrap()
        .solve(&settings)
        .unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("satellites 2 and 3") && text.contains("same place"),
        "{text}"
    );
}

#[test]
fn two_members_a_short_horizon_keeps_together_are_refused_as_never_separating() {
    // Seven members on the ISS orbit with ±20 km of Δa and 720 orbits, just over the slowest
    // member's analytic minimum (686 orbits): the L1 optimum cannot bring members 3 (90° + 2π)
    // and 8 (−45° + 2π) to their slots and flies them together from deployment to the end, so
    // no approach exists to bound. Found with `dragfleet plan` on this scenario.
    let settings = PlannerSettings {
        min_separation_m: 1000.0,
        keep_apart: true,
        ..PlannerSettings::default()
    };
    let targets = vec![
        t(45.0 / 360.0, 0),
        t(90.0 / 360.0, 1),
        t(135.0 / 360.0, -1),
        t(0.5, 0),
        t(-135.0 / 360.0, 1),
        t(-90.0 / 360.0, 0),
        t(-45.0 / 360.0, 1),
    ];
    let err = FormationProblem::new(request(440.0, 51.5, 20.0, 720, targets))
        .unwrap()
        .solve(&settings)
        .unwrap_err();
    assert_eq!(err.kind(), "too_close");
    let text = err.to_string();
    assert!(text.contains("never get farther apart"), "{text}");
}

fn kept_apart_settings() -> PlannerSettings {
    PlannerSettings {
        min_separation_m: 1000.0,
        keep_apart: true,
        ..PlannerSettings::default()
    }
}

/// Scenario 1 and its plan kept a kilometre apart, which holds some pairs back with bounds.
fn scenario_1_kept_apart() -> (PlanRequest, Plan) {
    let req = scenario_1();
    let plan = FormationProblem::new(req.clone())
        .unwrap()
        .solve(&kept_apart_settings())
        .unwrap();
    assert!(!plan.separation_bounds.is_empty());
    (req, plan)
}

/// The plan's state at node `k` as the start of a re-plan over the rest of its horizon.
fn from_node(req: &PlanRequest, plan: &Plan, k: usize) -> PlanRequest {
    let draan = plan.predicted_draan_rad(&req.coefficients, &vec![0.0; req.n_satellites - 1]);
    PlanRequest {
        horizon_orbits: req.horizon_orbits - k,
        initial: (0..req.n_satellites - 1)
            .map(|j| RelativeState {
                dtheta_rad: plan.dtheta_rad[j][k],
                da_m: plan.da_m[j][k],
                draan_rad: draan[j][k],
                de_m: [0.0, 0.0],
                e_m: None,
                di_rad: 0.0,
            })
            .collect(),
        ..req.clone()
    }
}

/// The paper's cost of a plan's nodes from `k` on: drag over its steps from k, and the tracking
/// term over its nodes from k (the first of them unweighted by a step, as the LP counts node 1).
fn tail_cost(req: &PlanRequest, plan: &Plan, k: usize) -> f64 {
    let drag: f64 = plan.u.iter().map(|row| row[k..].iter().sum::<f64>()).sum();
    let tracking: f64 = req
        .targets
        .iter()
        .zip(&plan.dtheta_rad)
        .map(|(t, th)| th[k..].iter().map(|v| (v - t.unwrapped_rad()).abs()).sum::<f64>())
        .sum();
    drag + req.w_theta * tracking
}

#[test]
fn val_a_replan_that_carries_the_plans_bounds_flies_the_rest_of_that_plan() {
    // Scenario 1 kept a kilometre apart, re-planned from its own state at orbit 300 with the
    // bounds it was made with. By the principle of optimality the rest of an optimal plan is
    // optimal from there under the same constraints: the re-plan's cost is the original's cost
    // from orbit 300 on (1e-6 relative: the solvers' gaps), and every bound holds it again.
    let settings = kept_apart_settings();
    let (req, plan) = scenario_1_kept_apart();
    let k = 300;
    let rest = from_node(&req, &plan, k);
    let (problem, broken) = FormationProblem::new(rest.clone())
        .unwrap()
        .with_separation_bounds(&plan.separation_bounds)
        .unwrap();
    assert!(broken.is_empty(), "{broken:?}");
    let again = problem.solve(&settings).unwrap();
    let expected = tail_cost(&req, &plan, k);
    assert!(
        (again.paper_cost / expected - 1.0).abs() < 1e-6,
        "{} vs {expected}",
        again.paper_cost
    );
    assert_eq!(again.separation_bounds, plan.separation_bounds);
    for s in &again.separations {
        assert!(!s.below_minimum, "{s:?}");
    }
}

#[test]
fn a_carried_bound_the_start_is_past_is_dropped_and_one_naming_no_pair_is_refused() {
    let req = scenario_1();
    let problem = FormationProblem::new(req).unwrap();
    // The members all start at Δθ = 0: a bound holding sat-3 at least 1 mrad ahead of sat-2 is
    // broken at the start (and the targets, 2π apart, keep it: only the start breaks it).
    let past = ThetaBound {
        a: 2,
        b: 3,
        lower_rad: 1e-3,
        upper_rad: f64::INFINITY,
        from_node: 1,
    };
    let (kept, broken) = problem.with_separation_bounds(&[past]).unwrap();
    assert_eq!(broken, vec![past]);
    assert_eq!(kept, problem);
    let none = ThetaBound {
        a: 3,
        b: 5,
        lower_rad: 0.0,
        upper_rad: 1.0,
        from_node: 1,
    };
    let err = problem.with_separation_bounds(&[none]).unwrap_err();
    assert_eq!(err.kind(), "invalid_input");
    assert!(err.to_string().contains("separation_bounds[0]"), "{err}");
}

#[test]
fn carried_bounds_that_leave_no_plan_from_the_new_start_are_dropped_for_a_fresh_plan() {
    // One member 20 km above the chief: Δθ falls at once (k1 < 0), so a bound holding Δθ at
    // least its start (1 µrad below) leaves no plan, while its target (ℓ = 1, ahead) keeps it.
    let mut req = request(440.0, 51.5, 100.0, 1500, vec![t(0.0, 1)]);
    req.initial[0].da_m = 20_000.0;
    let wall = ThetaBound {
        a: 1,
        b: 2,
        lower_rad: -1e-6,
        upper_rad: f64::INFINITY,
        from_node: 1,
    };
    let (problem, broken) = FormationProblem::new(req.clone())
        .unwrap()
        .with_separation_bounds(&[wall])
        .unwrap();
    assert!(broken.is_empty());
    let plan = problem.solve(&kept_apart_settings()).unwrap();
    assert!(
        !plan.separation_bounds.contains(&wall),
        "{:?}",
        plan.separation_bounds
    );
    let fresh = FormationProblem::new(req)
        .unwrap()
        .solve(&kept_apart_settings())
        .unwrap();
    assert!((plan.paper_cost / fresh.paper_cost - 1.0).abs() < 1e-9);
}

#[test]
fn a_carried_bound_with_a_tighter_copy_is_held_once() {
    // A re-plan carries its predecessor's bounds and may add a tighter copy of one: the looser
    // cannot bind, so the problem holds the tighter alone, whichever order they come in, and an
    // exact repeat is held once (the feasible set is the same: a logical identity, no numbers).
    let (req, plan) = scenario_1_kept_apart();
    let looser: Vec<ThetaBound> = plan
        .separation_bounds
        .iter()
        .map(|b| ThetaBound {
            lower_rad: b.lower_rad - 1e-3,
            upper_rad: b.upper_rad + 1e-3,
            from_node: b.from_node + 1,
            ..*b
        })
        .collect();
    let rest = from_node(&req, &plan, 300);
    let base = FormationProblem::new(rest).unwrap();
    let (tight_only, _) = base.with_separation_bounds(&plan.separation_bounds).unwrap();
    for order in [
        [looser.clone(), plan.separation_bounds.clone()].concat(),
        [plan.separation_bounds.clone(), looser.clone()].concat(),
        [plan.separation_bounds.clone(), plan.separation_bounds.clone()].concat(),
    ] {
        let (held, broken) = base.with_separation_bounds(&order).unwrap();
        assert!(broken.is_empty(), "{broken:?}");
        assert_eq!(held, tight_only);
    }
    // Looser on one side and tighter on the other, or tighter but holding only later: neither
    // implies the other.
    let x = ThetaBound {
        a: 1,
        b: 2,
        lower_rad: 0.0,
        upper_rad: 1.0,
        from_node: 1,
    };
    let shifted = ThetaBound {
        lower_rad: -0.5,
        upper_rad: 0.5,
        ..x
    };
    let later = ThetaBound {
        lower_rad: 0.1,
        upper_rad: 0.9,
        from_node: 2,
        ..x
    };
    for y in [shifted, later] {
        assert!(!x.implies(&y) && !y.implies(&x), "{y:?}");
    }
    assert!(x.implies(&x));
}

#[test]
fn val_an_l1_optimum_that_crosses_the_chiefs_place_while_braking_is_held_fast_through_it() {
    // One member, ℓ = 1, Δθ_f = 0.5°, from the chief's place and orbit. ΔΩ follows Δθ by k4, so
    // ψ = Δθ (1 + k4 cos i) reaches 360° at Δθ_c = 360° / (1 + k4 cos i), 0.04° of Δθ before the
    // target: there the single pair's L1 optimum (time-optimal, bang-bang) is braking, its Δa
    // falling by r = |k3| T (u_max − u_min) a step while Δθ moves |k1| T Δa a step, so it
    // crosses with the Δa that stops it in the Δθ left (analytic: Δa² = 2 r (Δθ* − Δθ_c) /
    // (|k1| T), ≈ 0.2 km), well under the 1 km minimum. Kept apart, the crossing its target
    // needs is held fast instead (a gate, not a wall: the pair must pass), passed at least the
    // minimum apart, at no less than the L1 cost, the target still reached.
    let req = request(440.0, 51.5, 10.0, 3000, vec![t(0.5 / 360.0, 1)]);
    let c = req.coefficients;
    let (r0, inc) = (req.orbit.semi_major_axis_m(), req.orbit.inclination_rad());
    let theta_star = req.targets[0].unwrapped_rad();
    let theta_c = std::f64::consts::TAU / (1.0 + c.k4 * inc.cos());
    let rate = (c.k3_m_per_s * c.period_s * (req.u_max - req.u_min)).abs();
    let braking_da = (2.0 * rate * (theta_star - theta_c) / (c.k1_rad_per_m_s.abs() * c.period_s)).sqrt();
    assert!(braking_da < 400.0, "{braking_da}");
    let canonical = FormationProblem::new(req.clone())
        .unwrap()
        .solve(&PlannerSettings::default())
        .unwrap();
    let s = separations(&canonical, &c, r0, inc, &[RelativeState::default()], 1000.0)[0];
    // Within one step's change of Δa of the analytic braking (the zero-order hold's grid; 212 m
    // against the LP's 211.6 m when written).
    assert!(s.crossing && s.below_minimum, "{s:?}");
    assert!(
        (s.da_m.abs() - braking_da).abs() < rate,
        "{s:?} vs {braking_da} m"
    );
    let plan = FormationProblem::new(req)
        .unwrap()
        .solve(&kept_apart_settings())
        .unwrap();
    assert!(!plan.crossing_gates.is_empty(), "{:?}", plan.separation_bounds);
    for s in &plan.separations {
        assert!(s.min_separation_m >= 1000.0 - 1e-3 && !s.below_minimum, "{s:?}");
    }
    assert!(plan.paper_cost >= canonical.paper_cost * (1.0 - 1e-9));
    assert!((plan.pairs[0].final_dtheta_rad - plan.pairs[0].target_dtheta_rad).abs() < 1e-6);
}
