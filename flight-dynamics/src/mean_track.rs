//! A satellite's mean orbit carried in time: J2 secular node and argument-of-latitude rates, and
//! the decay of the drag actually flown (ȧ = k3 u). The decay matters: over a week at 400 km it
//! moves a satellite tens of degrees along-track, minutes in eclipse timing.
//!
//! [`MeanState::carried`] is the short carry (a constant decay rate) that brings the members of a
//! formation to one epoch; [`MeanTrack`] follows a plan's drag schedule over a command window.

use std::f64::consts::TAU;
use std::sync::Arc;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::atmosphere::Atmosphere;
use crate::constants::R_EARTH_M;
use crate::mean_dynamics::j2_secular_rates;
use crate::mean_elements::MeanElements;
use crate::propagator::AttitudeMode;
use crate::time::Epoch;

/// The drag ratio u flown at each instant (u = 1 the high-drag area, the low-drag attitude its
/// area ratio).
pub trait DragRatio {
    /// u at `t`.
    fn u_at(&self, t: &Epoch) -> f64;

    /// Mean u over [a, b] (u at the middle unless the implementation knows better; the carry
    /// integrates with it, so an exact mean makes ∫u dt exact whatever the step).
    fn mean_u(&self, a: &Epoch, b: &Epoch) -> f64 {
        self.u_at(&a.plus_seconds(0.5 * b.seconds_since(a)))
    }
}

/// The decay of mean a, ȧ = k3(a) u: k3 at a reference mean a (the effective density there, see
/// `decay::effective_density_kg_m3`), scaled with altitude by the static density profile,
/// k3(a) = k3_ref ρ(a − R_E)/ρ(a_ref − R_E) √(a/a_ref). The scaling matters: a satellite that flies
/// HIGH_DRAG for a week at 440 km descends 5 km into air ~9% denser.
#[derive(Debug, Clone)]
pub struct Decay {
    k3_ref_m_s: f64,
    a_ref_m: f64,
    profile: Option<(Arc<dyn Atmosphere>, f64)>,
}

impl Decay {
    /// A decay that does not change with altitude (k3 everywhere).
    #[must_use]
    pub fn constant(k3_m_per_s: f64) -> Self {
        Self {
            k3_ref_m_s: k3_m_per_s,
            a_ref_m: 1.0,
            profile: None,
        }
    }

    /// k3 at `a_ref_m`, following `atmosphere`'s static profile elsewhere; falls back to the
    /// constant k3 where the profile is undefined.
    #[must_use]
    pub fn following(k3_ref_m_s: f64, a_ref_m: f64, atmosphere: Arc<dyn Atmosphere>) -> Self {
        let rho_ref = atmosphere.density_kg_m3(a_ref_m - R_EARTH_M).ok();
        Self {
            k3_ref_m_s,
            a_ref_m,
            profile: rho_ref.filter(|r| *r > 0.0).map(|r| (atmosphere, r)),
        }
    }

    /// k3 at mean a [m/s] (ȧ at u = 1; negative).
    #[must_use]
    pub fn k3_at(&self, a_m: f64) -> f64 {
        match &self.profile {
            Some((atm, rho_ref)) => match atm.density_kg_m3(a_m - R_EARTH_M) {
                Ok(rho) => self.k3_ref_m_s * rho / rho_ref * (a_m / self.a_ref_m).sqrt(),
                Err(_) => self.k3_ref_m_s,
            },
            None => self.k3_ref_m_s,
        }
    }
}

/// Mean elements at an instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeanState {
    /// When.
    pub epoch: Epoch,
    /// The mean elements then.
    pub elements: MeanElements,
}

impl MeanState {
    /// Carried to `to` with the J2 secular rates of Ω and θ (at the initial elements) and a
    /// constant decay of a at `decay_rate_m_s` (positive: a falls).
    #[must_use]
    pub fn carried(&self, to: &Epoch, decay_rate_m_s: f64) -> Self {
        let m = &self.elements;
        let dt_s = to.seconds_since(&self.epoch);
        let (raan_dot, theta_dot) = j2_secular_rates(m.a_m, m.e, m.i_rad);
        let (e, argp_rad) = m.e_argp_after(dt_s);
        Self {
            epoch: *to,
            elements: MeanElements {
                a_m: m.a_m - decay_rate_m_s * dt_s,
                e,
                i_rad: m.i_rad,
                raan_rad: (m.raan_rad + raan_dot * dt_s).rem_euclid(TAU),
                theta_rad: (m.theta_rad + theta_dot * dt_s).rem_euclid(TAU),
                argp_rad,
            },
        }
    }
}

/// A plan's drag ratios of one satellite as a function of time: u[k] over orbit k, the interval
/// [start + kT, start + (k+1)T), and `hold_u` outside the plan (before it, and after its horizon,
/// where the formation holds with every satellite at the same drag).
#[derive(Debug, Clone, PartialEq)]
pub struct DragSchedule {
    /// Start of the first orbit.
    pub start: Epoch,
    /// Orbit length [s].
    pub period_s: f64,
    /// u per orbit.
    pub u: Vec<f64>,
    /// u outside the plan.
    pub hold_u: f64,
}

impl DragRatio for DragSchedule {
    fn u_at(&self, t: &Epoch) -> f64 {
        self.local(&self.start).u_at(t.seconds_since(&self.start))
    }

    fn mean_u(&self, a: &Epoch, b: &Epoch) -> f64 {
        self.local(&self.start)
            .mean_u(a.seconds_since(&self.start), b.seconds_since(&self.start))
    }
}

impl DragSchedule {
    /// The plan's orbit number at an instant (1 = the first planned orbit; ≤ 0 before the plan).
    #[must_use]
    pub fn orbit_at(&self, t: &Epoch) -> i64 {
        self.local(&self.start).orbit_at(t.seconds_since(&self.start))
    }

    /// The schedule on a time axis of seconds since `reference` (the numerics below work on one).
    pub(crate) fn local(&self, reference: &Epoch) -> LocalSchedule<'_> {
        LocalSchedule {
            t0_s: self.start.seconds_since(reference),
            period_s: self.period_s,
            u: &self.u,
            hold_u: self.hold_u,
        }
    }
}

/// A [`DragSchedule`] on seconds since some reference instant.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LocalSchedule<'a> {
    pub t0_s: f64,
    pub period_s: f64,
    pub u: &'a [f64],
    pub hold_u: f64,
}

impl LocalSchedule<'_> {
    pub fn u_at(&self, t_s: f64) -> f64 {
        let k = ((t_s - self.t0_s) / self.period_s).floor();
        if k < 0.0 || k as usize >= self.u.len() {
            self.hold_u
        } else {
            self.u[k as usize]
        }
    }

    pub fn orbit_at(&self, t_s: f64) -> i64 {
        ((t_s - self.t0_s) / self.period_s).floor() as i64 + 1
    }

    pub fn mean_u(&self, a_s: f64, b_s: f64) -> f64 {
        if b_s <= a_s {
            return self.u_at(a_s);
        }
        let mut sum = 0.0;
        let mut t = a_s;
        while t < b_s {
            let k = ((t - self.t0_s) / self.period_s).floor();
            let edge = (self.t0_s + (k + 1.0) * self.period_s).min(b_s);
            // Guard against an edge that rounds onto t.
            let edge = if edge <= t { b_s.min(t + 1e-6) } else { edge };
            sum += self.u_at(0.5 * (t + edge)) * (edge - t);
            t = edge;
        }
        sum / (b_s - a_s)
    }
}

/// A near-circular mean orbit sampled over a span: its node and argument of latitude advance at
/// the J2 secular rates of the decaying a.
#[derive(Debug, Clone, PartialEq)]
pub struct MeanTrack {
    epoch: Epoch,
    i_rad: f64,
    step_s: f64,
    /// (t since `epoch` [s], a, Ω, θ unwrapped) samples.
    samples: Vec<[f64; 4]>,
}

/// One step of the carry: (a, Ω, θ) over h seconds from `t0` with the mean u of each half step
/// (midpoint rule in a; the J2 rates at the mid-step a).
fn carry_step(
    state: [f64; 3],
    e: f64,
    i_rad: f64,
    decay: &Decay,
    u: &dyn DragRatio,
    t0: &Epoch,
    h: f64,
) -> [f64; 3] {
    let [a, raan, theta] = state;
    let mid = t0.plus_seconds(0.5 * h);
    let a_mid = a + 0.5 * h * decay.k3_at(a) * u.mean_u(t0, &mid);
    let (raan_dot, theta_dot) = j2_secular_rates(a_mid, e, i_rad);
    [
        a + h * decay.k3_at(a_mid) * u.mean_u(t0, &t0.plus_seconds(h)),
        raan + h * raan_dot,
        theta + h * theta_dot,
    ]
}

/// A mean state carried forward to each of `times` (sorted, none before the state's epoch) in
/// steps of at most `max_step_s` that end on every time: a, and Ω and θ unwrapped (continuing the
/// initial angles), per time. Nothing is kept between the times, so years of orbits cost no memory.
#[must_use]
pub fn carry_through(
    initial: &MeanState,
    decay: &Decay,
    u: &dyn DragRatio,
    times: &[Epoch],
    max_step_s: f64,
) -> Vec<[f64; 3]> {
    let max_step_s = max_step_s.max(1.0);
    let el = &initial.elements;
    let mut state = [el.a_m, el.raan_rad, el.theta_rad];
    let mut at = initial.epoch;
    let mut out = Vec::with_capacity(times.len());
    for target in times {
        let span = target.seconds_since(&at);
        if span > 0.0 {
            let steps = (span / max_step_s).ceil().max(1.0);
            let h = span / steps;
            for k in 0..steps as usize {
                let t0 = at.plus_seconds(k as f64 * h);
                state = carry_step(state, el.e, el.i_rad, decay, u, &t0, h);
            }
            at = *target;
        }
        out.push(state);
    }
    out
}

impl MeanTrack {
    /// Carry `initial` to `end` in steps of `step_s` (midpoint rule), decaying at
    /// `decay.k3_at(a)` × u(t).
    #[must_use]
    pub fn propagate(
        initial: &MeanState,
        decay: &Decay,
        u: &dyn DragRatio,
        end: &Epoch,
        step_s: f64,
    ) -> Self {
        let step_s = step_s.max(1.0);
        let el = &initial.elements;
        let t_end_s = end.seconds_since(&initial.epoch);
        let mut samples = Vec::new();
        let mut t = 0.0;
        let mut state = [el.a_m, el.raan_rad, el.theta_rad];
        samples.push([t, state[0], state[1], state[2]]);
        while t < t_end_s {
            let h = step_s.min(t_end_s - t).max(1e-6);
            state = carry_step(state, el.e, el.i_rad, decay, u, &initial.epoch.plus_seconds(t), h);
            t += h;
            samples.push([t, state[0], state[1], state[2]]);
        }
        Self {
            epoch: initial.epoch,
            i_rad: el.i_rad,
            step_s,
            samples,
        }
    }

    /// The instant the samples count from (the initial state's epoch).
    #[must_use]
    pub fn epoch(&self) -> Epoch {
        self.epoch
    }

    /// (a, Ω, θ unwrapped) at an instant, linearly interpolated (clamped to the span).
    #[must_use]
    pub fn state_at(&self, t: &Epoch) -> (f64, f64, f64) {
        self.state_at_s(t.seconds_since(&self.epoch))
    }

    /// Position [m] at an instant (circular orbit of the mean elements), in the frame of the
    /// elements.
    #[must_use]
    pub fn position_m(&self, t: &Epoch) -> Vector3<f64> {
        self.position_at_s(t.seconds_since(&self.epoch))
    }

    /// Inclination [rad].
    #[must_use]
    pub fn inclination_rad(&self) -> f64 {
        self.i_rad
    }

    /// Span in seconds since [`Self::epoch`].
    pub(crate) fn span_s(&self) -> (f64, f64) {
        let first = self.samples.first().map_or(0.0, |s| s[0]);
        let last = self.samples.last().map_or(0.0, |s| s[0]);
        (first, last)
    }

    pub(crate) fn state_at_s(&self, t_s: f64) -> (f64, f64, f64) {
        let (t0, t1) = self.span_s();
        let t = t_s.clamp(t0, t1);
        let k = (((t - t0) / self.step_s).floor() as usize).min(self.samples.len().saturating_sub(2));
        let (s0, s1) = (self.samples[k], self.samples[(k + 1).min(self.samples.len() - 1)]);
        let w = if s1[0] > s0[0] {
            (t - s0[0]) / (s1[0] - s0[0])
        } else {
            0.0
        };
        let lerp = |i: usize| s0[i] + w * (s1[i] - s0[i]);
        (lerp(1), lerp(2), lerp(3))
    }

    pub(crate) fn position_at_s(&self, t_s: f64) -> Vector3<f64> {
        let (a, raan, theta) = self.state_at_s(t_s);
        circular_position_m(a, self.i_rad, raan, theta)
    }

    /// Times (seconds since [`Self::epoch`]) in [t0, t1] where θ(t) ≡ target(t) (mod 2π), θ
    /// increasing. The target may be given wrapped (an `atan2`): it is unwrapped step by step, so
    /// its jumps of 2π are not crossings.
    pub(crate) fn crossings_s(&self, target: &mut dyn FnMut(f64) -> f64, t0: f64, t1: f64) -> Vec<f64> {
        let near = |raw: f64, reference: f64| raw + TAU * ((reference - raw) / TAU).round();
        let theta = |t: f64| self.state_at_s(t).2;
        let mut out = Vec::new();
        let step = self.step_s;
        let mut t = t0;
        let mut tgt = target(t0);
        let mut f = theta(t) - tgt;
        while t < t1 {
            let tn = (t + step).min(t1);
            let tgt_n = near(target(tn), tgt);
            let fnext = theta(tn) - tgt_n;
            // A crossing of a multiple of 2π between samples (the phase rises ~n·step per step).
            let m = (fnext / TAU).floor();
            if (f / TAU).floor() < m {
                let goal = m * TAU;
                let (mut lo, mut hi) = (t, tn);
                while hi - lo > 1e-3 {
                    let mid = 0.5 * (lo + hi);
                    if theta(mid) - near(target(mid), tgt) < goal {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                out.push(0.5 * (lo + hi));
            }
            t = tn;
            tgt = tgt_n;
            f = fnext;
        }
        out
    }

    /// Instants in [a, b] where θ(t) ≡ target(t) (mod 2π), θ increasing (see [`Self::crossings_s`]).
    pub fn crossings(&self, target: &mut dyn FnMut(&Epoch) -> f64, a: &Epoch, b: &Epoch) -> Vec<Epoch> {
        let e = self.epoch;
        self.crossings_s(
            &mut |t| target(&e.plus_seconds(t)),
            a.seconds_since(&e),
            b.seconds_since(&e),
        )
        .into_iter()
        .map(|t| e.plus_seconds(t))
        .collect()
    }
}

/// Time-tagged attitude switches, by time.
pub type Switches = Vec<(Epoch, AttitudeMode)>;

/// The attitude a satellite flew (or will fly): windows of time-tagged switches, and a default
/// attitude outside them. u is 1 in HIGH_DRAG and the satellite's area ratio in LOW_DRAG.
#[derive(Debug, Clone, PartialEq)]
pub struct AttitudeHistory {
    windows: Vec<(Epoch, Epoch, Switches)>,
    default_mode: AttitudeMode,
    u_low: f64,
}

impl AttitudeHistory {
    /// Nothing commanded: `default_mode` throughout; `u_low` the LOW_DRAG area ratio.
    #[must_use]
    pub fn new(default_mode: AttitudeMode, u_low: f64) -> Self {
        Self {
            windows: Vec::new(),
            default_mode,
            u_low,
        }
    }

    /// Over [from, to), the attitude set by these switches (sorted; before the first one, the
    /// default). A later window overrides an earlier one where they overlap.
    pub fn add_window(&mut self, from: Epoch, to: Epoch, switches: Switches) {
        if to > from {
            self.windows.push((from, to, switches));
        }
    }

    /// The attitude at `t`.
    #[must_use]
    pub fn mode_at(&self, t: &Epoch) -> AttitudeMode {
        self.piece_at(t).0
    }

    /// The attitude at `t` and the instant it next may change (`None`: never).
    fn piece_at(&self, t: &Epoch) -> (AttitudeMode, Option<Epoch>) {
        // Where no window covers t, the default holds until the next window opens (or one that
        // overrides this one does).
        let mut until: Option<Epoch> = None;
        let mut tighten = |e: Epoch| {
            if e > *t && until.is_none_or(|u| e < u) {
                until = Some(e);
            }
        };
        for (from, to, switches) in self.windows.iter().rev() {
            if from <= t && t < to {
                let k = switches.partition_point(|(at, _)| at <= t);
                let mode = k.checked_sub(1).map_or(self.default_mode, |j| switches[j].1);
                tighten(*to);
                if let Some((next, _)) = switches.get(k) {
                    tighten(*next);
                }
                return (mode, until);
            }
            // A later window (overriding this one) or any window starting after t bounds the piece.
            tighten(*from);
        }
        (self.default_mode, until)
    }

    /// Σ u · `measure`(piece) over the pieces of constant attitude in [a, b] (`measure` the
    /// piece's seconds: ∫ u dt; its drag clock's: ∫ u × profile dt).
    pub(crate) fn integrate_u(
        &self,
        a: &Epoch,
        b: &Epoch,
        measure: &mut dyn FnMut(&Epoch, &Epoch) -> f64,
    ) -> f64 {
        let (mut t, mut sum) = (*a, 0.0);
        while t < *b {
            let (mode, until) = self.piece_at(&t);
            let end = until.map_or(*b, |u| u.min(*b));
            sum += self.u_of(mode) * measure(&t, &end);
            t = end;
        }
        sum
    }

    fn u_of(&self, mode: AttitudeMode) -> f64 {
        match mode {
            AttitudeMode::HighDrag => 1.0,
            AttitudeMode::LowDrag => self.u_low,
        }
    }
}

impl DragRatio for AttitudeHistory {
    fn u_at(&self, t: &Epoch) -> f64 {
        self.u_of(self.mode_at(t))
    }

    fn mean_u(&self, a: &Epoch, b: &Epoch) -> f64 {
        let span = b.seconds_since(a);
        if span <= 0.0 {
            return self.u_at(a);
        }
        self.integrate_u(a, b, &mut |p, q| q.seconds_since(p)) / span
    }
}

/// Position on a circular orbit of radius a at argument of latitude θ.
#[must_use]
pub fn circular_position_m(a_m: f64, i_rad: f64, raan_rad: f64, theta_rad: f64) -> Vector3<f64> {
    let (so, co) = raan_rad.sin_cos();
    let (st, ct) = theta_rad.sin_cos();
    let (si, ci) = i_rad.sin_cos();
    a_m * Vector3::new(co * ct - so * st * ci, so * ct + co * st * ci, st * si)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::{MU_EARTH_M3_S2, R_EARTH_M};
    use std::f64::consts::PI;

    fn start() -> Epoch {
        Epoch::parse("2027-01-04T00:00:00Z").unwrap()
    }

    #[test]
    fn a_wrapped_target_crossing_pi_makes_no_extra_pass_centre() {
        // The anti-solar argument of latitude comes from atan2 and jumps by 2π at ±π. A target
        // rising slowly through π must still give one centre per revolution (the count from the
        // rates: (θ̇ − target rate) · span / 2π).
        let a = R_EARTH_M + 440e3;
        let initial = MeanState {
            epoch: start(),
            elements: MeanElements {
                a_m: a,
                e: 0.0,
                i_rad: 51.5_f64.to_radians(),
                raan_rad: 0.3,
                theta_rad: 0.0,
                argp_rad: None,
            },
        };
        let period = TAU * (a.powi(3) / MU_EARTH_M3_S2).sqrt();
        let sched = DragSchedule {
            start: start(),
            period_s: period,
            u: vec![],
            hold_u: 0.2,
        };
        let end = start().plus_seconds(86_400.0);
        let track = MeanTrack::propagate(&initial, &Decay::constant(0.0), &sched, &end, 30.0);
        let rate = 1e-5; // rad/s, through π at t = 4000 s
        let wrapped = |t: &Epoch| {
            let x = PI - 0.04 + rate * t.seconds_since(&start());
            (x + PI).rem_euclid(TAU) - PI
        };
        let c = track.crossings(&mut |t| wrapped(t), &start(), &end);
        let (_, theta_dot) = j2_secular_rates(a, 0.0, initial.elements.i_rad);
        let expected = (theta_dot - rate) * 86_400.0 / TAU;
        assert!(
            (c.len() as f64 - expected).abs() <= 1.0,
            "{} vs {expected}",
            c.len()
        );
        for w in c.windows(2) {
            let gap = w[1].seconds_since(&w[0]);
            assert!(gap > 0.9 * period, "centres {gap} s apart");
        }
    }

    #[test]
    fn the_decay_follows_the_density_profile_and_the_attitude_history_its_windows() {
        // Vallado's table: ρ(440 km)/ρ(435 km) = exp(−5 km/H) with H the band's scale height;
        // k3 scales with it and √a (k3 = −ρ B √(μ a)).
        let atm: Arc<dyn Atmosphere> = Arc::new(crate::ExponentialAtmosphere::vallado());
        let a0 = R_EARTH_M + 440e3;
        let d = Decay::following(-1e-2, a0, atm.clone());
        let ratio = atm.density_kg_m3(435e3).unwrap() / atm.density_kg_m3(440e3).unwrap();
        assert!((d.k3_at(a0 - 5e3) / -1e-2 - ratio * ((a0 - 5e3) / a0).sqrt()).abs() < 1e-12);
        assert!(ratio > 1.05 && ratio < 1.15, "{ratio}");
        assert!((Decay::constant(-1e-2).k3_at(a0 - 5e3) + 1e-2).abs() < 1e-15);
        let t = |s: f64| start().plus_seconds(s);
        let mut h = AttitudeHistory::new(AttitudeMode::LowDrag, 0.2);
        h.add_window(
            t(100.0),
            t(200.0),
            vec![
                (t(100.0), AttitudeMode::HighDrag),
                (t(150.0), AttitudeMode::LowDrag),
            ],
        );
        h.add_window(t(180.0), t(300.0), vec![(t(180.0), AttitudeMode::HighDrag)]);
        use AttitudeMode::{HighDrag as H, LowDrag as L};
        let modes: Vec<_> = [50.0, 120.0, 160.0, 190.0, 299.0, 300.0]
            .map(|s| h.mode_at(&t(s)))
            .to_vec();
        assert_eq!(modes, [L, H, L, H, H, L]);
        assert!((h.u_at(&t(50.0)) - 0.2).abs() < 1e-15 && (h.u_at(&t(120.0)) - 1.0).abs() < 1e-15);
        // [100, 150) HIGH, [150, 180) LOW, [180, 200) HIGH (the later window): (50 + 6 + 20) / 100.
        assert!((h.mean_u(&t(100.0), &t(200.0)) - 0.76).abs() < 1e-12);
        // [0, 100) LOW by default, [100, 150) HIGH: (20 + 50) / 150.
        assert!((h.mean_u(&t(0.0), &t(150.0)) - 70.0 / 150.0).abs() < 1e-12);
    }

    #[test]
    fn val_a_carried_state_advances_at_the_j2_secular_rates() {
        // Ω̇ = −(3/2) n J2 (R/p)² cos i (Vallado eq. 9-41): over a day at 440 km / 51.5°, about
        // −4.9°/day; the carry must reproduce the closed form exactly and decay linearly.
        let s = MeanState {
            epoch: start(),
            elements: MeanElements {
                a_m: R_EARTH_M + 440e3,
                e: 0.001,
                i_rad: 51.5_f64.to_radians(),
                raan_rad: 1.0,
                theta_rad: 2.0,
                argp_rad: None,
            },
        };
        let day = start().plus_seconds(86_400.0);
        let c = s.carried(&day, 1e-3);
        let n = (MU_EARTH_M3_S2 / s.elements.a_m.powi(3)).sqrt();
        let p = s.elements.a_m * (1.0 - 1e-6);
        let raan_dot = -1.5 * n * crate::constants::J2 * (R_EARTH_M / p).powi(2) * s.elements.i_rad.cos();
        let expected = (1.0 + raan_dot * 86_400.0).rem_euclid(TAU);
        assert!((c.elements.raan_rad - expected).abs() < 1e-12);
        assert!((raan_dot.to_degrees() * 86_400.0 + 4.9).abs() < 0.2);
        assert!((s.elements.a_m - c.elements.a_m - 86.4).abs() < 1e-6);
        assert_eq!(c.epoch, day);
    }
}
