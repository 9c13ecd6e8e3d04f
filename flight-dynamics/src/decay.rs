//! The decay the high-fidelity model flies, for the linear model's k3.
//!
//! The paper's k3 = −ρ(a − R_E) (C_d A/m) √(μ a) takes the density at the equatorial altitude of a
//! circular orbit and the inertial speed. The propagator's drag, a_d = −½ ρ(h) (C_d A/m) |v_rel|
//! v_rel, has instead
//! - the density at the geodetic altitude h, up to 21 km higher over the poles than a − R_E;
//! - the speed relative to an atmosphere co-rotating with the Earth, v − ω_E × r: about
//!   ω_E r cos i / v ≈ 4% less at 51.5°, so ~8% less drag;
//! - the orbit's true radius, with J2's short-period terms (kilometres, correlated with latitude)
//!   and the eccentricity (±ae: ±34 km at e = 0.005, sampling the exponential profile unevenly).
//!
//! [`effective_density_kg_m3`] is the density that puts the paper's formula on the propagator's
//! decay: Gauss's equation ȧ = (2 a²/μ) v · a_d averaged along one orbit flown in the J2..J6 field
//! from a state whose mean elements (dragfleet's averaging definition) are the given ones. Mean
//! elements do not carry the argument of perigee: the average runs over four perigees a quarter
//! orbit apart. The service plans and carries mean orbits with it; `dragfleet plan` and the
//! simulator's controller keep the paper's formula.

use std::f64::consts::{PI, TAU};

use serde::Serialize;

use crate::atmosphere::Atmosphere;
use crate::constants::{MU_EARTH_M3_S2, R_EARTH_M};
use crate::elements::{CartesianState, KeplerianElements};
use crate::forces::{ZonalGravity, geodetic_altitude_m, velocity_relative_to_atmosphere};
use crate::integrator::IntegratorSettings;
use crate::mean_elements::{AveragingSettings, MeanElements, mean_elements};
use crate::mean_track::{AttitudeHistory, Decay, DragRatio, MeanState, MeanTrack};
use crate::propagator::{AttitudeMode, ForceModel, PropagationError, Propagator};
use crate::time::Epoch;

/// Samples along the orbit.
const SAMPLES: usize = 96;

/// An osculating state whose mean a (by [`mean_elements`]) is `mean.a_m`, with the mean e, i, Ω
/// and argument of latitude and the perigee at `argp_rad`.
fn state_with_mean_a(
    mean: &MeanElements,
    argp_rad: f64,
    avg: &AveragingSettings,
) -> Result<CartesianState, PropagationError> {
    let osculating = |a_m: f64| {
        KeplerianElements {
            a_m,
            e: mean.e,
            i_rad: mean.i_rad,
            raan_rad: mean.raan_rad,
            argp_rad,
            true_anomaly_rad: (mean.theta_rad - argp_rad).rem_euclid(TAU),
        }
        .to_cartesian()
    };
    // The osculating a differs from the mean one by J2's short-period terms: two corrections
    // bring the mean a to within centimetres.
    let mut a = mean.a_m;
    for _ in 0..2 {
        a += mean.a_m - mean_elements(&osculating(a), avg)?.a_m;
    }
    Ok(osculating(a))
}

/// Harmonics of the drag profile kept beyond the first (the ellipsoid's sin²φ term and its
/// square, J2's 2θ and 4θ short-period radius); the first is the eccentricity's, kept apart.
const HARMONICS: usize = 4;

/// How the decay of mean a is spread around one orbit: the rate ȧ at argument of latitude θ over
/// its orbit average. Over the equator a satellite 51.5° inclined flies ~13 km lower above the
/// ellipsoid than at its highest latitude, so a HIGH_DRAG window centred on a node takes ~15%
/// more drag than the same time spread over the orbit; an eccentricity of 0.001 moves the radius
/// by ±7 km, ±12% of the density at 440 km, peaking at perigee as it precesses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DragProfile {
    /// (cos kθ, sin kθ) coefficients, k = 1..=HARMONICS, of the part that does not depend on
    /// where the perigee is (averaged over perigees).
    harmonics: [(f64, f64); HARMONICS],
    /// The eccentricity's term, when the perigee is known.
    eccentric: Option<Eccentric>,
}

/// The perigee's share of the profile, s (e_x(t) cos θ + e_y(t) sin θ), the eccentricity vector
/// turning as [`MeanElements::e_vector_after`] says.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
struct Eccentric {
    /// Relative ȧ per unit of e at perigee: a / H + 3.
    scale: f64,
    /// The mean elements the eccentricity vector is carried from.
    mean: MeanElements,
}

impl DragProfile {
    /// The same drag everywhere on the orbit.
    #[must_use]
    pub fn uniform() -> Self {
        Self {
            harmonics: [(0.0, 0.0); HARMONICS],
            eccentric: None,
        }
    }

    /// ȧ at argument of latitude `theta_rad`, `dt_s` after the mean state the profile was made
    /// for, over its orbit average (mean 1 over θ).
    #[must_use]
    pub fn at(&self, theta_rad: f64, dt_s: f64) -> f64 {
        let symmetric: f64 = self
            .harmonics
            .iter()
            .enumerate()
            .map(|(k, (c, s))| {
                let (sk, ck) = ((k + 1) as f64 * theta_rad).sin_cos();
                c * ck + s * sk
            })
            .sum();
        let eccentric = self.eccentric.map_or(0.0, |ecc| {
            ecc.mean.e_vector_after(dt_s).map_or(0.0, |(ex, ey)| {
                let (s, c) = theta_rad.sin_cos();
                ecc.scale * (ex * c + ey * s)
            })
        });
        1.0 + symmetric + eccentric
    }

    /// The same profile with its perigee's term carried from `mean` instead: tracking measures
    /// the eccentricity vector (drag moves it, beyond J2's turn), while the term's scale and the
    /// harmonics follow the density's scale height, which changes only over kilometres of
    /// descent. Without a perigee (in `mean` or in the profile), the profile is unchanged.
    #[must_use]
    pub fn with_eccentricity_of(&self, mean: &MeanElements) -> Self {
        match (self.eccentric, mean.argp_rad) {
            (Some(ecc), Some(_)) => Self {
                eccentric: Some(Eccentric { mean: *mean, ..ecc }),
                ..*self
            },
            _ => *self,
        }
    }

    /// ∫ profile dt over `duration_s` flown from argument of latitude `theta0_rad` at the
    /// constant rate `rate_rad_s`, starting `dt_s` after the mean state the profile was made for
    /// [s of flight at the orbit's mean drag]. The harmonics integrate exactly; the eccentricity
    /// vector is taken at the span's middle (J2 turns it by ~3° a day at 51.5°, a fraction of a
    /// degree over the orbit or less the closed loop asks for).
    #[must_use]
    pub fn integral_s(&self, theta0_rad: f64, rate_rad_s: f64, duration_s: f64, dt_s: f64) -> f64 {
        if duration_s <= 0.0 {
            return 0.0;
        }
        let sweep = rate_rad_s * duration_s;
        if sweep.abs() < 1e-9 {
            return duration_s * self.at(theta0_rad, dt_s);
        }
        // sin mθ and cos mθ, m = 1..=HARMONICS, at both ends, by the angle-addition recurrence
        // (two sin_cos instead of eight: the estimator asks for this at every step of its fits).
        let multiples = |theta: f64| {
            let (s1, c1) = theta.sin_cos();
            let mut out = [(s1, c1); HARMONICS];
            for m in 1..HARMONICS {
                let (s, c) = out[m - 1];
                out[m] = (s * c1 + c * s1, c * c1 - s * s1);
            }
            out
        };
        let (at0, at1) = (multiples(theta0_rad), multiples(theta0_rad + sweep));
        // ∫ cos(mθ) dt and ∫ sin(mθ) dt for θ = θ0 + rate t (m = k + 1).
        let trig = |k: usize| {
            let ((s0, c0), (s1, c1)) = (at0[k], at1[k]);
            let w = (k + 1) as f64 * rate_rad_s;
            ((s1 - s0) / w, (c0 - c1) / w)
        };
        let symmetric: f64 = self
            .harmonics
            .iter()
            .enumerate()
            .map(|(k, (c, s))| {
                let (ic, is) = trig(k);
                c * ic + s * is
            })
            .sum();
        let eccentric = self.eccentric.map_or(0.0, |ecc| {
            ecc.mean
                .e_vector_after(dt_s + 0.5 * duration_s)
                .map_or(0.0, |(ex, ey)| {
                    let (ic, is) = trig(0);
                    ecc.scale * (ex * ic + ey * is)
                })
        });
        duration_s + symmetric + eccentric
    }
}

/// The cumulative drag of a mean track, ∫ profile(θ(t)) dt on a grid: seconds of flight at the
/// orbit's mean drag (the command timeline's measure of a window). The profile's eccentric term
/// counts from the track's epoch, so the profile is the one made for its initial mean state.
#[derive(Debug, Clone)]
pub(crate) struct DragClock {
    t0: f64,
    step: f64,
    cumulative: Vec<f64>,
}

impl DragClock {
    /// Grid step [s]: the profile's fourth harmonic has a period of a quarter orbit (~23 min).
    const STEP_S: f64 = 5.0;

    pub(crate) fn new(track: &MeanTrack, profile: &DragProfile, t0: f64, t1: f64) -> Self {
        let n = ((t1 - t0) / Self::STEP_S).ceil().max(1.0) as usize;
        let step = (t1 - t0) / n as f64;
        let w = |t: f64| profile.at(track.state_at_s(t).2, t);
        let mut cumulative = Vec::with_capacity(n + 1);
        let mut total = 0.0;
        let mut prev = w(t0);
        cumulative.push(0.0);
        for k in 1..=n {
            let next = w(t0 + k as f64 * step);
            total += 0.5 * (prev + next) * step;
            cumulative.push(total);
            prev = next;
        }
        Self { t0, step, cumulative }
    }

    fn at(&self, t: f64) -> f64 {
        let x = ((t - self.t0) / self.step).clamp(0.0, (self.cumulative.len() - 1) as f64);
        let k = (x.floor() as usize).min(self.cumulative.len().saturating_sub(2));
        let f = x - k as f64;
        self.cumulative[k]
            + f * (self.cumulative.get(k + 1).copied().unwrap_or(self.cumulative[k]) - self.cumulative[k])
    }

    /// The drag clock's seconds in [a, b] (0 when b ≤ a).
    pub(crate) fn between(&self, a: f64, b: f64) -> f64 {
        if b <= a { 0.0 } else { self.at(b) - self.at(a) }
    }
}

/// An attitude history as the decay of mean a feels it, for the drag estimate: each piece's u
/// weighted by where on the orbit it is flown ([`DragProfile`]), so a HIGH_DRAG window contributes
/// its share of the passes' drag, not of their time. The command timeline sizes its windows by the
/// same profile; counted by time, a window at perigee (e = 0.005: ~1.5× the orbit's mean drag) and
/// one at apogee (~0.5×) would be the same. dragfleet's mean a of a state is an average along a
/// drag-free propagation of that state (`mean_elements`), so it holds exactly the drag flown up to
/// its epoch, where on the orbit it was flown: the weighting is causal, instant by instant.
///
/// Measured on the command timeline's own [`DragClock`] over the span asked for (and a few steps
/// beyond); outside it, the history's own time-weighted u.
#[derive(Debug, Clone)]
pub struct DragWeighted<'a> {
    history: &'a AttitudeHistory,
    /// The clock's and the track's first instant (the initial state's epoch).
    start: Epoch,
    /// Where the clock ends [s since `start`].
    end_s: f64,
    profile: DragProfile,
    track: MeanTrack,
    clock: DragClock,
}

impl<'a> DragWeighted<'a> {
    /// Step of the mean track that says where the satellite is [s].
    const TRACK_STEP_S: f64 = 30.0;
    /// Seconds beyond `end`, so that an integration step ending on `end` (rounded to the
    /// nanosecond) stays on the clock.
    const PAD_S: f64 = 20.0;

    /// `history` weighted over [`initial`'s epoch, `end`] along the mean track of `initial`
    /// carried with `decay` and the history's time-weighted u (where on the orbit it is: the
    /// weighting itself moves θ by a small fraction of a window), with `profile` made for
    /// `initial` ([`decay_model`]).
    #[must_use]
    pub fn new(
        history: &'a AttitudeHistory,
        initial: &MeanState,
        decay: &Decay,
        profile: &DragProfile,
        end: &Epoch,
    ) -> Self {
        let start = initial.epoch;
        let end_s = end.seconds_since(&start).max(0.0) + Self::PAD_S;
        let track = MeanTrack::propagate(
            initial,
            decay,
            history,
            &start.plus_seconds(end_s),
            Self::TRACK_STEP_S,
        );
        // The profile's eccentric term counts from `initial`'s epoch, the track's too.
        let clock = DragClock::new(&track, profile, 0.0, end_s);
        Self {
            history,
            start,
            end_s,
            profile: *profile,
            track,
            clock,
        }
    }

    /// Seconds since the clock's start, if `t` is on it.
    fn on_clock(&self, t: &Epoch) -> Option<f64> {
        let x = t.seconds_since(&self.start);
        (0.0..=self.end_s).contains(&x).then_some(x)
    }
}

impl DragRatio for DragWeighted<'_> {
    fn u_at(&self, t: &Epoch) -> f64 {
        let u = self.history.u_at(t);
        self.on_clock(t)
            .map_or(u, |x| u * self.profile.at(self.track.state_at_s(x).2, x))
    }

    fn mean_u(&self, a: &Epoch, b: &Epoch) -> f64 {
        let span = b.seconds_since(a);
        if span <= 0.0 {
            return self.u_at(a);
        }
        if self.on_clock(a).is_none() || self.on_clock(b).is_none() {
            return self.history.mean_u(a, b);
        }
        let s = self.start;
        self.history.integrate_u(a, b, &mut |p, q| {
            self.clock.between(p.seconds_since(&s), q.seconds_since(&s))
        }) / span
    }
}

/// What the high-fidelity model's decay is for a mean orbit: its orbit average as the density of
/// the paper's k3, and how it is spread around the orbit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DecayModel {
    /// The density with which k3 = −ρ (C_d A/m) √(μ a) is the orbit-averaged decay [kg/m³].
    pub effective_density_kg_m3: f64,
    /// The decay by argument of latitude.
    pub profile: DragProfile,
}

/// The density [kg/m³] with which k3 = −ρ (C_d A/m) √(μ a) is the decay rate of mean a that the
/// propagator flies (drag of a co-rotating `atmosphere` at the geodetic altitude, J2..J6) for an
/// orbit of mean elements `mean` at `at`.
pub fn effective_density_kg_m3(
    mean: &MeanElements,
    atmosphere: &dyn Atmosphere,
    at: &Epoch,
) -> Result<f64, PropagationError> {
    decay_model(mean, atmosphere, at).map(|d| d.effective_density_kg_m3)
}

/// The high-fidelity decay of a mean orbit: sampled along one orbit flown in the J2..J6 field
/// from each of four perigees a quarter orbit apart, averaged (the effective density) and resolved
/// by argument of latitude (the profile).
pub fn decay_model(
    mean: &MeanElements,
    atmosphere: &dyn Atmosphere,
    at: &Epoch,
) -> Result<DecayModel, PropagationError> {
    let avg = AveragingSettings::default();
    let forces = ForceModel {
        gravity: ZonalGravity::j2_to_j6(),
        drag: None,
    };
    let mut prop = Propagator::new(forces, IntegratorSettings::default(), 0.0, 0.0)?;
    let period = TAU * (mean.a_m.powi(3) / MU_EARTH_M3_S2).sqrt();
    let mjd_tt = at.mjd_tt();
    let mut samples: Vec<(f64, f64)> = Vec::with_capacity(4 * SAMPLES);
    for quarter in 0..4 {
        let mut s = state_with_mean_a(mean, f64::from(quarter) * PI / 2.0, &avg)?;
        let mut t = 0.0;
        for k in 0..SAMPLES {
            let tk = (k as f64 + 0.5) * period / SAMPLES as f64;
            s = prop.propagate_constant(&s, t, tk, AttitudeMode::LowDrag)?;
            t = tk;
            let rho =
                atmosphere.density_at_kg_m3(&s.r_m, geodetic_altitude_m(&s.r_m), mjd_tt + tk / 86_400.0)?;
            let vr = velocity_relative_to_atmosphere(&s.r_m, &s.v_m_s);
            // ȧ per unit C_d A/m: (2 a²/μ) v · (−½ ρ |v_rel| v_rel).
            let rate = -(mean.a_m * mean.a_m / MU_EARTH_M3_S2) * rho * vr.norm() * s.v_m_s.dot(&vr);
            samples.push((
                KeplerianElements::from_cartesian(&s).argument_of_latitude_rad(),
                rate,
            ));
        }
    }
    let n = samples.len() as f64;
    let mean_rate = samples.iter().map(|(_, r)| r).sum::<f64>() / n;
    // Samples are near-uniform in θ (e ≈ 0.005 at most), so the Fourier sums are the coefficients.
    let mut harmonics = [(0.0, 0.0); HARMONICS];
    for (k, h) in harmonics.iter_mut().enumerate() {
        let m = (k + 1) as f64;
        let (c, s) = samples.iter().fold((0.0, 0.0), |(c, s), (th, r)| {
            let (sk, ck) = (m * th).sin_cos();
            (c + r * ck, s + r * sk)
        });
        *h = (2.0 * c / n / mean_rate, 2.0 * s / n / mean_rate);
    }
    // The first harmonic is the eccentricity's alone (the ellipsoid and J2's short-period radius
    // are even in θ): the four perigees leave in it only the mean eccentricity their starting
    // states share (J2's short-period part of e), which the eccentric term below stands for.
    harmonics[0] = (0.0, 0.0);
    // The perigee's term, to first order in e: r = a (1 − e cos(θ − ω)) puts the density up by
    // (a e / H) cos(θ − ω) (H the density scale height there), and ȧ ∝ ρ v³ with
    // v ≈ n a (1 + e cos(θ − ω)) adds 3 e cos(θ − ω).
    let h = mean.a_m - R_EARTH_M;
    let eccentric = match (
        mean.argp_rad,
        atmosphere.density_kg_m3(h - 1e3),
        atmosphere.density_kg_m3(h + 1e3),
    ) {
        (Some(_), Ok(lo), Ok(hi)) if hi > 0.0 && lo > hi => Some(Eccentric {
            scale: mean.a_m / (2e3 / (lo / hi).ln()) + 3.0,
            mean: *mean,
        }),
        _ => None,
    };
    Ok(DecayModel {
        effective_density_kg_m3: -mean_rate / (MU_EARTH_M3_S2 * mean.a_m).sqrt(),
        profile: DragProfile { harmonics, eccentric },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::R_EARTH_M;

    #[test]
    fn val_the_profiles_integral_is_its_quadrature() {
        // Analytic identity: the closed form of ∫ profile dt equals the profile integrated by
        // the composite Simpson rule (2000 cells: error ~1e-12 of the span) over 0.3 and 0.95
        // orbits (the closed loop integrates one orbit's window at most), from θ0 = 1.1 rad, with
        // every harmonic and a perigee at e = 0.005. The closed form takes the eccentricity
        // vector at the span's middle; J2 turns it about the frozen point at ω̇, so it moves by at
        // most (e + e_frozen) |ω̇| |t − mid| and the difference is bounded by the term's scale
        // times (e + e_frozen) |ω̇| D² / 4.
        let mean = MeanElements {
            a_m: R_EARTH_M + 440e3,
            e: 0.005,
            i_rad: 51.5_f64.to_radians(),
            raan_rad: 0.3,
            theta_rad: 0.0,
            argp_rad: Some(0.7),
        };
        let profile = DragProfile {
            harmonics: [(0.0, 0.0), (-0.12, 0.03), (0.02, -0.01), (0.005, 0.004)],
            eccentric: Some(Eccentric { scale: 116.0, mean }),
        };
        let period = TAU * (mean.a_m.powi(3) / MU_EARTH_M3_S2).sqrt();
        let rate = TAU / period;
        let turn = crate::mean_dynamics::j2_argp_rate(mean.a_m, mean.e, mean.i_rad).abs();
        let reach = 116.0 * (mean.e + mean.frozen_e()) * turn;
        for (orbits, dt0) in [(0.3, 0.0), (0.95, 86_400.0)] {
            let d = orbits * period;
            let closed = profile.integral_s(1.1, rate, d, dt0);
            let cells = 2000;
            let h = d / f64::from(cells);
            let f = |x: f64| profile.at(1.1 + rate * x, dt0 + x);
            let simpson: f64 = (0..cells)
                .map(|k| {
                    let x = f64::from(k) * h;
                    h / 6.0 * (f(x) + 4.0 * f(x + 0.5 * h) + f(x + h))
                })
                .sum();
            let tolerance = reach * d * d / 4.0 + 1e-9 * d;
            assert!(
                (closed - simpson).abs() < tolerance,
                "{orbits}: {closed} vs {simpson} (tolerance {tolerance})"
            );
            // Not trivially the span: the profile is far from flat over 0.3 orbits.
            if orbits < 0.5 {
                assert!((closed / d - 1.0).abs() > 0.05, "{}", closed / d);
            }
        }
        assert!(profile.integral_s(1.1, rate, 0.0, 0.0).abs() < f64::MIN_POSITIVE);
        // At the critical inclination (5 cos² i = 1) J2 does not turn the perigee: the closed
        // form is then exact, and only the quadrature's own error (~1e-12 of the span) is left.
        let critical = MeanElements {
            i_rad: (1.0 / 5f64.sqrt()).acos(),
            ..mean
        };
        let still = DragProfile {
            eccentric: Some(Eccentric {
                scale: 116.0,
                mean: critical,
            }),
            ..profile
        };
        let d = 0.95 * period;
        let h = d / 2000.0;
        let f = |x: f64| still.at(1.1 + rate * x, 86_400.0 + x);
        let simpson: f64 = (0..2000)
            .map(|k| {
                let x = f64::from(k) * h;
                h / 6.0 * (f(x) + 4.0 * f(x + 0.5 * h) + f(x + h))
            })
            .sum();
        let closed = still.integral_s(1.1, rate, d, 86_400.0);
        assert!((closed - simpson).abs() < 1e-9 * d, "{closed} vs {simpson}");
    }

    #[test]
    fn val_the_weighting_is_the_histories_own_where_the_drag_is_the_same_all_round() {
        // Analytic: with the same drag everywhere on the orbit (a uniform profile), counting by
        // drag is counting by time: ∫u over any span, switches inside it or not, is the history's
        // own (to the grid's linear interpolation inside a 5 s cell holding a switch, exact here
        // because the span's ends fall on no switch cell).
        let t0 = Epoch::parse("2027-01-04T00:00:00Z").unwrap();
        let u_low = 0.2;
        let initial = MeanState {
            epoch: t0,
            elements: MeanElements {
                a_m: R_EARTH_M + 440e3,
                e: 0.0,
                i_rad: 51.5_f64.to_radians(),
                raan_rad: 0.3,
                theta_rad: 0.0,
                argp_rad: None,
            },
        };
        let period = TAU * (initial.elements.a_m.powi(3) / MU_EARTH_M3_S2).sqrt();
        let ts = t0.plus_seconds(3.3 * period);
        let end = t0.plus_seconds(8.0 * period);
        let mut h = AttitudeHistory::new(AttitudeMode::LowDrag, u_low);
        h.add_window(t0, end, vec![(ts, AttitudeMode::HighDrag)]);
        let w = DragWeighted::new(
            &h,
            &initial,
            &Decay::constant(-1e-2),
            &DragProfile::uniform(),
            &end,
        );
        let (a, b) = (ts.plus_seconds(-1.5 * period), ts.plus_seconds(2.0 * period));
        let exact = (u_low * 1.5 + 2.0) / 3.5;
        assert!(
            (w.mean_u(&a, &b) - exact).abs() < 1e-9,
            "{} vs {exact}",
            w.mean_u(&a, &b)
        );
        assert!((h.mean_u(&a, &b) - exact).abs() < 1e-12);
        // Causal: the span before the switch is all LOW_DRAG, the one after all HIGH_DRAG.
        assert!((w.mean_u(&a, &ts.plus_seconds(-10.0)) - u_low).abs() < 1e-9);
        assert!((w.mean_u(&ts.plus_seconds(10.0), &b) - 1.0).abs() < 1e-9);
        // The end asked for, and an integration step's end rounded a nanosecond past it, are on
        // the grid (not the time-weighted fallback).
        assert!(w.on_clock(&end).is_some() && w.on_clock(&end.plus_seconds(1e-6)).is_some());
    }
}
