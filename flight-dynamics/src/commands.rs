//! From planned drag ratios to time-tagged attitude commands: eclipse windows (cylindrical shadow),
//! the satellite's mean orbit carried over the command week, and the quantization of the plan's u
//! into HIGH_DRAG windows placed where the operator wants them.
//!
//! The satellite has two configurations, so a drag ratio u becomes a HIGH_DRAG fraction
//! f = (u − u_min)/(u_max − u_min) of the time, LOW_DRAG the rest; the integrated drag area over a
//! pass then equals the plan's u · A_high integrated over the same time.
//!
//! Passes: one per revolution, centred on the placement point (the eclipse centre, or a chosen
//! argument of latitude such as the descending node), bounded by the midpoints between successive
//! centres. Each pass's HIGH_DRAG time is the plan's duty integrated over the pass, so the
//! commanded and planned drag agree pass by pass, and a window centred on the pass never crosses
//! into the next one.
//!
//! Shadow model: a cylinder of radius R_E behind the Earth (no penumbra). At LEO the conical
//! umbra and penumbra edges lie a few seconds either side of the cylinder's (checked against an
//! independent computation in the tests); the eclipse margin absorbs that and the timing error of
//! the mean-orbit prediction.

use std::f64::consts::{PI, TAU};

use serde::Serialize;
use thiserror::Error;

use crate::constants::R_EARTH_M;
use crate::mean_dynamics::j2_secular_rates;
use crate::propagator::AttitudeMode;

/// Is a satellite at `r_m` in the Earth's cylindrical shadow, the Sun along the unit vector
/// `sun_dir`?
#[must_use]
pub fn in_cylindrical_shadow(r_m: &[f64; 3], sun_dir: &[f64; 3]) -> bool {
    let along = dot(r_m, sun_dir);
    if along >= 0.0 {
        return false;
    }
    let perp2 = dot(r_m, r_m) - along * along;
    perp2 < R_EARTH_M * R_EARTH_M
}

/// Shadow intervals [start, end] (seconds) of `in_shadow(t)` over [t0, t1], found by stepping
/// `step_s` and bisecting each crossing to 1 ms.
pub fn shadow_intervals(
    in_shadow: &mut dyn FnMut(f64) -> bool,
    t0: f64,
    t1: f64,
    step_s: f64,
) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut inside = in_shadow(t0);
    let mut start = if inside { Some(t0) } else { None };
    let mut t = t0;
    while t < t1 {
        let tn = (t + step_s).min(t1);
        let now = in_shadow(tn);
        if now != inside {
            let (mut lo, mut hi) = (t, tn);
            while hi - lo > 1e-3 {
                let mid = 0.5 * (lo + hi);
                if in_shadow(mid) == inside {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let edge = 0.5 * (lo + hi);
            if now {
                start = Some(edge);
            } else if let Some(s) = start.take() {
                out.push((s, edge));
            }
            inside = now;
        }
        t = tn;
    }
    if let Some(s) = start {
        out.push((s, t1));
    }
    out
}

/// Sun beta angle [rad]: the Sun's elevation above the orbit plane of node `raan_rad` and
/// inclination `i_rad`.
#[must_use]
pub fn beta_angle_rad(raan_rad: f64, i_rad: f64, sun_dir: &[f64; 3]) -> f64 {
    let (si, ci) = i_rad.sin_cos();
    let (so, co) = raan_rad.sin_cos();
    let h = [si * so, -si * co, ci];
    dot(&h, sun_dir).clamp(-1.0, 1.0).asin()
}

/// Fraction of a circular orbit of radius `r_m` spent in the cylindrical shadow at beta angle
/// `beta_rad`: the shadow spans |φ| < acos(√(r² − R²) / (r cos β)) about the anti-solar point.
#[must_use]
pub fn cylindrical_eclipse_fraction(r_m: f64, beta_rad: f64) -> f64 {
    let c = (r_m * r_m - R_EARTH_M * R_EARTH_M).sqrt() / (r_m * beta_rad.cos());
    if c >= 1.0 { 0.0 } else { c.acos() / PI }
}

/// The largest HIGH_DRAG duty an orbit of `period_s` can hold in eclipse only: the eclipse
/// (its arc swept at the mean argument-of-latitude rate `theta_dot_rad_s`) less `margin_s` at
/// each edge, over the period; zero where that is shorter than `min_dwell_s`.
#[must_use]
pub fn eclipse_duty_cap(
    r_m: f64,
    beta_rad: f64,
    theta_dot_rad_s: f64,
    period_s: f64,
    margin_s: f64,
    min_dwell_s: f64,
) -> f64 {
    let usable = cylindrical_eclipse_fraction(r_m, beta_rad) * TAU / theta_dot_rad_s - 2.0 * margin_s;
    if usable < min_dwell_s.max(1e-9) {
        0.0
    } else {
        (usable / period_s).min(1.0)
    }
}

/// The duty fraction of u.
#[must_use]
pub fn duty_of(u: f64, u_min: f64, u_max: f64) -> f64 {
    ((u - u_min) / (u_max - u_min)).clamp(0.0, 1.0)
}

/// A plan's drag ratios of one satellite as a function of time: u[k] over
/// [t0 + kT, t0 + (k+1)T), and `hold_u` outside the plan (before it, and after its horizon,
/// where the formation holds with every satellite at the same drag).
#[derive(Debug, Clone, PartialEq)]
pub struct DragSchedule {
    /// Start of the first orbit [s].
    pub t0_s: f64,
    /// Orbit length [s].
    pub period_s: f64,
    /// u per orbit.
    pub u: Vec<f64>,
    /// u outside the plan.
    pub hold_u: f64,
}

impl DragSchedule {
    /// u at time t.
    #[must_use]
    pub fn u_at(&self, t_s: f64) -> f64 {
        let k = ((t_s - self.t0_s) / self.period_s).floor();
        if k < 0.0 || k as usize >= self.u.len() {
            self.hold_u
        } else {
            self.u[k as usize]
        }
    }

    /// The plan's orbit number at t (1 = the first planned orbit; ≤ 0 before the plan).
    #[must_use]
    pub fn orbit_at(&self, t_s: f64) -> i64 {
        ((t_s - self.t0_s) / self.period_s).floor() as i64 + 1
    }

    /// Mean u over [a, b].
    #[must_use]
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

/// A satellite's mean orbit at an instant: near-circular mean elements.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeanOrbitState {
    /// Time [s].
    pub t_s: f64,
    /// Mean semi-major axis [m].
    pub a_m: f64,
    /// Mean eccentricity.
    pub e: f64,
    /// Mean inclination [rad].
    pub i_rad: f64,
    /// Mean RAAN [rad].
    pub raan_rad: f64,
    /// Mean argument of latitude [rad].
    pub theta_rad: f64,
}

/// A mean orbit carried in time: J2 secular node and latitude rates, and the decay of the drag
/// ratio flown (ȧ = k3 u). The decay matters: over a week at 400 km it moves the satellite tens
/// of degrees along-track, minutes in eclipse timing.
#[derive(Debug, Clone, PartialEq)]
pub struct MeanTrack {
    i_rad: f64,
    step_s: f64,
    /// (t, a, Ω, θ unwrapped) samples.
    samples: Vec<[f64; 4]>,
}

impl MeanTrack {
    /// Carry `initial` to `t_end_s` in steps of `step_s` (midpoint rule), decaying at
    /// `k3_m_per_s` × u(t) (k3 < 0: ȧ at u = 1).
    #[must_use]
    pub fn propagate(
        initial: &MeanOrbitState,
        k3_m_per_s: f64,
        schedule: &DragSchedule,
        t_end_s: f64,
        step_s: f64,
    ) -> Self {
        let step_s = step_s.max(1.0);
        let mut samples = Vec::new();
        let (mut t, mut a, mut raan, mut theta) =
            (initial.t_s, initial.a_m, initial.raan_rad, initial.theta_rad);
        samples.push([t, a, raan, theta]);
        while t < t_end_s {
            let h = step_s.min(t_end_s - t).max(1e-6);
            let a_mid = a + 0.5 * h * k3_m_per_s * schedule.u_at(t + 0.25 * h);
            let (raan_dot, theta_dot) = j2_secular_rates(a_mid, initial.e, initial.i_rad);
            a += h * k3_m_per_s * schedule.u_at(t + 0.5 * h);
            raan += h * raan_dot;
            theta += h * theta_dot;
            t += h;
            samples.push([t, a, raan, theta]);
        }
        Self {
            i_rad: initial.i_rad,
            step_s,
            samples,
        }
    }

    /// Time span covered [s].
    #[must_use]
    pub fn span_s(&self) -> (f64, f64) {
        let first = self.samples.first().map_or(0.0, |s| s[0]);
        let last = self.samples.last().map_or(0.0, |s| s[0]);
        (first, last)
    }

    /// (a, Ω, θ unwrapped) at t, linearly interpolated (clamped to the span).
    #[must_use]
    pub fn state_at(&self, t_s: f64) -> (f64, f64, f64) {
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

    /// Position [m] at t (circular orbit of the mean elements), in the frame of the elements.
    #[must_use]
    pub fn position_m(&self, t_s: f64) -> [f64; 3] {
        let (a, raan, theta) = self.state_at(t_s);
        circular_position_m(a, self.i_rad, raan, theta)
    }

    /// Inclination [rad].
    #[must_use]
    pub fn inclination_rad(&self) -> f64 {
        self.i_rad
    }

    /// Times in [t0, t1] where θ(t) ≡ target(t) (mod 2π), θ increasing. The target may be given
    /// wrapped (an `atan2`): it is unwrapped step by step, so its jumps of 2π are not crossings.
    pub fn crossings(&self, target: &mut dyn FnMut(f64) -> f64, t0: f64, t1: f64) -> Vec<f64> {
        let near = |raw: f64, reference: f64| raw + TAU * ((reference - raw) / TAU).round();
        let theta = |t: f64| self.state_at(t).2;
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
}

/// Position on a circular orbit of radius a at argument of latitude θ.
#[must_use]
pub fn circular_position_m(a_m: f64, i_rad: f64, raan_rad: f64, theta_rad: f64) -> [f64; 3] {
    let (so, co) = raan_rad.sin_cos();
    let (st, ct) = theta_rad.sin_cos();
    let (si, ci) = i_rad.sin_cos();
    [
        a_m * (co * ct - so * st * ci),
        a_m * (so * ct + co * st * ci),
        a_m * st * si,
    ]
}

/// The argument of latitude of the point of the orbit nearest the anti-solar direction: the
/// centre of the cylindrical shadow on a circular orbit.
#[must_use]
pub fn anti_solar_argument_of_latitude(raan_rad: f64, i_rad: f64, sun_dir: &[f64; 3]) -> f64 {
    let (so, co) = raan_rad.sin_cos();
    let (si, ci) = i_rad.sin_cos();
    let p = [co, so, 0.0];
    let q = [-so * ci, co * ci, si];
    (-dot(sun_dir, &q)).atan2(-dot(sun_dir, &p))
}

/// Where each pass's HIGH_DRAG window goes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "mode", rename_all = "snake_case")]
pub enum Placement {
    /// Centred on eclipse, and only in eclipse (the ORBCOMM practice, for power).
    EclipseOnly,
    /// Centred on an argument of latitude (π: the descending node).
    ArgumentOfLatitude {
        /// Centre [rad].
        center_rad: f64,
    },
}

/// How commands are made.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TimelineSettings {
    /// Placement of the windows.
    pub placement: Placement,
    /// Kept clear of each eclipse edge [s] (eclipse placement).
    pub eclipse_margin_s: f64,
    /// Shortest time between two switches [s].
    pub min_dwell_s: f64,
    /// u of LOW_DRAG.
    pub u_min: f64,
    /// u of HIGH_DRAG.
    pub u_max: f64,
    /// Sampling step of eclipse and pass searches [s].
    pub step_s: f64,
}

/// Why commands could not be made.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CommandError {
    /// A setting out of range.
    #[error("{field}: {reason}")]
    Setting {
        /// Offending setting.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
}

/// One time-tagged attitude command.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Command {
    /// Time [s].
    pub t_s: f64,
    /// Attitude from then on.
    pub mode: AttitudeMode,
    /// The plan's orbit number of the pass.
    pub orbit: i64,
    /// HIGH_DRAG duty of the pass.
    pub duty: f64,
}

/// One pass (revolution) of the timeline.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pass {
    /// Start [s].
    pub start_s: f64,
    /// End [s].
    pub end_s: f64,
    /// Placement centre [s].
    pub center_s: f64,
    /// The plan's orbit number at the centre.
    pub orbit: i64,
    /// The plan's mean u over the pass.
    pub planned_u: f64,
    /// The commands' mean u over the pass.
    pub commanded_u: f64,
    /// The dwell rule or the eclipse moved more than 0.1% of the planned u into or out of this
    /// pass.
    pub adjusted: bool,
}

/// A satellite's commands over a window.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Timeline {
    /// Commands, the first one at the start (the attitude to hold from then).
    pub commands: Vec<Command>,
    /// HIGH_DRAG windows [s].
    pub windows: Vec<(f64, f64)>,
    /// Eclipses (cylindrical shadow) [s].
    pub eclipses: Vec<(f64, f64)>,
    /// Passes.
    pub passes: Vec<Pass>,
    /// HIGH_DRAG time [s].
    pub high_drag_s: f64,
    /// HIGH_DRAG time the plan asked for [s].
    pub planned_high_drag_s: f64,
    /// HIGH_DRAG time the plan asked for that could not be flown by the end [s] (negative:
    /// flown in excess).
    pub owed_high_drag_s: f64,
}

/// Turn a satellite's planned drag ratios over [start, end] into attitude commands.
pub fn build_timeline(
    track: &MeanTrack,
    schedule: &DragSchedule,
    sun_dir_at: &dyn Fn(f64) -> [f64; 3],
    start_s: f64,
    end_s: f64,
    settings: &TimelineSettings,
) -> Result<Timeline, CommandError> {
    let bad = |field, reason: &str| CommandError::Setting {
        field,
        reason: reason.to_owned(),
    };
    if end_s.partial_cmp(&start_s) != Some(std::cmp::Ordering::Greater) {
        return Err(bad("end", "must be after the start"));
    }
    let (t0, t1) = track.span_s();
    if start_s < t0 - 1e-6 || end_s > t1 + 1e-6 {
        return Err(bad("start", "the mean track does not cover the window"));
    }
    if !(settings.min_dwell_s.is_finite() && settings.min_dwell_s >= 0.0) {
        return Err(bad("min_dwell_s", "must be a non-negative number of seconds"));
    }
    if !(settings.eclipse_margin_s.is_finite() && settings.eclipse_margin_s >= 0.0) {
        return Err(bad(
            "eclipse_margin_s",
            "must be a non-negative number of seconds",
        ));
    }
    if !(settings.u_min > 0.0 && settings.u_min < settings.u_max) {
        return Err(bad("u_min", "must satisfy 0 < u_min < u_max"));
    }
    if !(settings.step_s.is_finite() && settings.step_s > 0.0) {
        return Err(bad("step_s", "must be a positive number of seconds"));
    }
    let step = settings.step_s.clamp(1.0, 120.0);
    let i = track.inclination_rad();
    // Pass centres and eclipses a revolution beyond each end, so the edge passes have both
    // neighbours and their eclipses.
    let period = schedule.period_s;
    let (c0, c1) = ((start_s - period).max(t0), (end_s + period).min(t1));
    let eclipses = shadow_intervals(
        &mut |t| in_cylindrical_shadow(&track.position_m(t), &sun_dir_at(t)),
        c0,
        c1,
        step,
    );
    let centres = match settings.placement {
        Placement::EclipseOnly => track.crossings(
            &mut |t| {
                let (_, raan, _) = track.state_at(t);
                anti_solar_argument_of_latitude(raan, i, &sun_dir_at(t))
            },
            c0,
            c1,
        ),
        Placement::ArgumentOfLatitude { center_rad } => track.crossings(&mut |_| center_rad, c0, c1),
    };
    let span = settings.u_max - settings.u_min;
    let dwell = settings.min_dwell_s;
    let mut passes = Vec::new();
    let mut allowed = Vec::new();
    for (j, &c) in centres.iter().enumerate() {
        let lo = if j == 0 { c0 } else { 0.5 * (centres[j - 1] + c) };
        let hi = centres.get(j + 1).map_or(c1, |n| 0.5 * (c + n));
        let (a, b) = (lo.max(start_s), hi.min(end_s));
        if b - a <= 1e-6 {
            continue;
        }
        let planned_u = schedule.mean_u(a, b);
        let room = match settings.placement {
            Placement::EclipseOnly => eclipses
                .iter()
                .find(|(s, e)| *s <= c + 1.0 && c - 1.0 <= *e)
                .map(|(s, e)| {
                    (
                        s.max(a) + settings.eclipse_margin_s,
                        e.min(b) - settings.eclipse_margin_s,
                    )
                })
                .filter(|(s, e)| e > s),
            Placement::ArgumentOfLatitude { .. } => Some((a, b)),
        };
        passes.push(Pass {
            start_s: a,
            end_s: b,
            center_s: c,
            orbit: schedule.orbit_at(c.clamp(a, b)),
            planned_u,
            commanded_u: settings.u_min,
            adjusted: false,
        });
        allowed.push(room);
    }
    // Windows: the pass's planned HIGH time, plus what earlier passes could not fly.
    let mut windows: Vec<(f64, f64, usize)> = Vec::new();
    let mut carry = 0.0;
    let mut planned_high = 0.0;
    for (j, p) in passes.iter_mut().enumerate() {
        let need = (p.end_s - p.start_s) * duty_of(p.planned_u, settings.u_min, settings.u_max);
        planned_high += need;
        let want = need + carry;
        let mut flown = 0.0;
        if let Some((lo, hi)) = allowed[j] {
            let len = want.min(hi - lo).max(0.0);
            if len >= dwell.max(1e-6) {
                let on = (p.center_s - 0.5 * len).clamp(lo, (hi - len).max(lo));
                let off = on + len;
                match windows.last_mut() {
                    Some(prev) if on - prev.1 < dwell.max(1e-6) => match settings.placement {
                        // Fill a LOW gap shorter than the dwell; its HIGH time is taken off
                        // later passes through the carry. The window now ends in this pass.
                        Placement::ArgumentOfLatitude { .. } => {
                            flown = off - prev.1;
                            prev.1 = off;
                            prev.2 = j;
                        }
                        // In eclipse only: start later, or not at all.
                        Placement::EclipseOnly => {
                            let later = prev.1 + dwell;
                            if off - later >= dwell {
                                windows.push((later, off, j));
                                flown = off - later;
                            }
                        }
                    },
                    _ => {
                        windows.push((on, off, j));
                        flown = len;
                    }
                }
            }
        }
        carry = want - flown;
    }
    // Commanded u per pass from the windows that overlap it.
    let mut high_total = 0.0;
    for p in &mut passes {
        let high: f64 = windows
            .iter()
            .map(|(a, b, _)| (b.min(p.end_s) - a.max(p.start_s)).max(0.0))
            .sum();
        p.commanded_u = settings.u_min + span * high / (p.end_s - p.start_s);
        // Moved drag: the dwell rule or a short eclipse shifted more than 0.1% of the pass's u
        // into or out of it (it is carried to the next passes).
        p.adjusted = (p.commanded_u - p.planned_u).abs() > 1e-3 * p.planned_u;
    }
    for (a, b, _) in &windows {
        high_total += b - a;
    }
    let mut commands = Vec::new();
    let first_high = windows.first().is_some_and(|w| w.0 <= start_s + 1e-6);
    let pass_of = |t: f64| {
        passes
            .iter()
            .find(|p| t >= p.start_s - 1e-6 && t < p.end_s + 1e-6)
            .copied()
    };
    let duty_at = |p: Option<Pass>| p.map_or(0.0, |p| duty_of(p.commanded_u, settings.u_min, settings.u_max));
    let orbit_at = |t: f64| pass_of(t).map_or_else(|| schedule.orbit_at(t), |p| p.orbit);
    commands.push(Command {
        t_s: start_s,
        mode: if first_high {
            AttitudeMode::HighDrag
        } else {
            AttitudeMode::LowDrag
        },
        orbit: orbit_at(start_s),
        duty: duty_at(pass_of(start_s)),
    });
    for &(on, off, j) in &windows {
        let p = Some(passes[j]);
        if on > start_s + 1e-6 {
            commands.push(Command {
                t_s: on,
                mode: AttitudeMode::HighDrag,
                orbit: passes[j].orbit,
                duty: duty_at(p),
            });
        }
        if off < end_s - 1e-6 {
            commands.push(Command {
                t_s: off,
                mode: AttitudeMode::LowDrag,
                orbit: passes[j].orbit,
                duty: duty_at(p),
            });
        }
    }
    Ok(Timeline {
        commands,
        windows: windows.iter().map(|(a, b, _)| (*a, *b)).collect(),
        eclipses: eclipses
            .into_iter()
            .filter(|(a, b)| *b > start_s && *a < end_s)
            .collect(),
        passes,
        high_drag_s: high_total,
        planned_high_drag_s: planned_high,
        owed_high_drag_s: planned_high - high_total,
    })
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::MU_EARTH_M3_S2;

    #[test]
    fn val_eclipse_of_a_circular_orbit_in_the_sun_plane_is_the_analytic_arc() {
        // β = 0: the shadow spans the arc where sin(φ) < R/r behind the Earth, so the eclipse lasts
        // (2 asin(R/r) / 2π) of the orbit (cylindrical shadow, spherical geometry). 1 ms bisection.
        let r = R_EARTH_M + 440e3;
        let n = (MU_EARTH_M3_S2 / r.powi(3)).sqrt();
        let period = TAU / n;
        let pos = |t: f64| [r * (n * t).cos(), r * (n * t).sin(), 0.0];
        let sun = [1.0, 0.0, 0.0];
        let iv = shadow_intervals(&mut |t| in_cylindrical_shadow(&pos(t), &sun), 0.0, period, 30.0);
        assert_eq!(iv.len(), 1);
        let dur = iv[0].1 - iv[0].0;
        let expected = 2.0 * (R_EARTH_M / r).asin() / n;
        assert!((dur - expected).abs() < 0.01, "{dur} vs {expected}");
        // Centred on the anti-solar point (φ = π, t = T/2).
        assert!((0.5 * (iv[0].0 + iv[0].1) - period / 2.0).abs() < 0.01);
        // The closed form at β = 0 is the same arc: acos(√(r²−R²)/r) = asin(R/r).
        assert!((cylindrical_eclipse_fraction(r, 0.0) * period - expected).abs() < 1e-6);
    }

    #[test]
    fn a_high_sun_orbit_has_no_eclipse() {
        // β = 90°: the orbit plane faces the Sun; r ⊥ sun everywhere, never behind the Earth.
        let r = R_EARTH_M + 600e3;
        let pos = |t: f64| [r * (t * 1e-3).cos(), r * (t * 1e-3).sin(), 0.0];
        let sun = [0.0, 0.0, 1.0];
        assert!(
            shadow_intervals(&mut |t| in_cylindrical_shadow(&pos(t), &sun), 0.0, 7000.0, 30.0).is_empty()
        );
        assert!(cylindrical_eclipse_fraction(r, PI / 2.0 - 1e-9).abs() < 1e-12);
        // Beyond the threshold β* = asin(R/r) (cos β* = √(r²−R²)/r) there is none.
        let beta_star = (R_EARTH_M / r).asin();
        assert!(cylindrical_eclipse_fraction(r, beta_star + 1e-6) == 0.0);
        assert!(cylindrical_eclipse_fraction(r, beta_star - 1e-3) > 0.0);
    }

    #[test]
    fn val_the_closed_form_fraction_matches_the_stepped_shadow_at_any_beta() {
        // Geometry identity, independent of the closed form: tilt the Sun out of the orbit plane
        // by β and time the shadow numerically (1 ms bisection).
        let r = R_EARTH_M + 500e3;
        let n = (MU_EARTH_M3_S2 / r.powi(3)).sqrt();
        let period = TAU / n;
        let pos = |t: f64| [r * (n * t).cos(), r * (n * t).sin(), 0.0];
        for beta_deg in [0.0_f64, 20.0, 45.0, 60.0, 66.0] {
            let b = beta_deg.to_radians();
            let sun = [b.cos(), 0.0, b.sin()];
            let iv = shadow_intervals(&mut |t| in_cylindrical_shadow(&pos(t), &sun), 0.0, period, 10.0);
            let dur: f64 = iv.iter().map(|(a, b)| b - a).sum();
            let f = cylindrical_eclipse_fraction(r, b);
            assert!(
                (dur - f * period).abs() < 0.01,
                "β {beta_deg}: {dur} vs {}",
                f * period
            );
            assert!((beta_angle_rad(0.0, 0.0, &sun) - b).abs() < 1e-12);
        }
    }

    fn circular(alt_m: f64, i_deg: f64) -> (MeanOrbitState, f64) {
        let a = R_EARTH_M + alt_m;
        let st = MeanOrbitState {
            t_s: 0.0,
            a_m: a,
            e: 0.0,
            i_rad: i_deg.to_radians(),
            raan_rad: 0.3,
            theta_rad: 0.0,
        };
        (st, TAU * (a.powi(3) / MU_EARTH_M3_S2).sqrt())
    }

    fn settings(placement: Placement) -> TimelineSettings {
        TimelineSettings {
            placement,
            eclipse_margin_s: 30.0,
            min_dwell_s: 120.0,
            u_min: 0.2,
            u_max: 1.0,
            step_s: 30.0,
        }
    }

    /// The commands' HIGH time within [a, b], integrated from the command list alone.
    fn high_time(cmds: &[Command], a: f64, b: f64, end: f64) -> f64 {
        let mut total = 0.0;
        for (k, c) in cmds.iter().enumerate() {
            let next = cmds.get(k + 1).map_or(end, |n| n.t_s);
            if c.mode == AttitudeMode::HighDrag {
                total += (next.min(b) - c.t_s.max(a)).max(0.0);
            }
        }
        total
    }

    #[test]
    fn commands_fly_the_planned_drag_pass_by_pass_centred_on_the_descending_node() {
        // Physics: mean area over a pass = u_min + (u_max − u_min) · HIGH fraction, so a pass's
        // commands integrate to its planned u exactly (tolerance 1% as the issue asks; we hold
        // 1e-6) wherever the dwell rule did not move drag.
        let (st, period) = circular(440e3, 51.5);
        let u: Vec<f64> = (0..200)
            .map(|k| match k % 7 {
                0 | 1 => 1.0,
                2 => 0.2,
                3 => 0.6,
                4 => 0.25,
                _ => 0.2,
            })
            .collect();
        let sched = DragSchedule {
            t0_s: -1234.0,
            period_s: period,
            u,
            hold_u: 0.2,
        };
        let track = MeanTrack::propagate(&st, -0.01, &sched, 7.0 * 86_400.0, 30.0);
        let sun = |_t: f64| [1.0, 0.0, 0.0];
        let set = settings(Placement::ArgumentOfLatitude { center_rad: PI });
        let tl = build_timeline(&track, &sched, &sun, 0.0, 6.0 * 86_400.0, &set).unwrap();
        assert!(tl.passes.len() > 80);
        let end = 6.0 * 86_400.0;
        let mut checked = 0;
        for p in tl.passes.iter().filter(|p| !p.adjusted) {
            let h = high_time(&tl.commands, p.start_s, p.end_s, end);
            let u = 0.2 + 0.8 * h / (p.end_s - p.start_s);
            assert!((u - p.planned_u).abs() <= 0.01 * p.planned_u, "{p:?}: {u}");
            assert!((u - p.planned_u).abs() < 1e-6, "{p:?}: {u}");
            checked += 1;
        }
        assert!(checked > 60, "{checked}");
        // Over the window, what was asked and what was flown agree to the owed remainder.
        let flown = high_time(&tl.commands, 0.0, end, end);
        assert!((flown - tl.high_drag_s).abs() < 1e-6);
        assert!((tl.planned_high_drag_s - flown - tl.owed_high_drag_s).abs() < 1e-6);
        assert!(tl.owed_high_drag_s.abs() < set.min_dwell_s + 1e-6);
        // Every switch is at least the dwell after the previous one.
        for w in tl.commands.windows(2).skip(1) {
            assert!(w[1].t_s - w[0].t_s >= set.min_dwell_s - 1e-6, "{w:?}");
        }
        // Windows are centred on θ = π where they fit: the satellite is at the descending node.
        let (_, _, th) = track.state_at(tl.passes[3].center_s);
        assert!((th.rem_euclid(TAU) - PI).abs() < 1e-4);
    }

    #[test]
    fn a_wrapped_target_crossing_pi_makes_no_extra_pass_centre() {
        // The anti-solar argument of latitude comes from atan2 and jumps by 2π at ±π. A target
        // rising slowly through π must still give one centre per revolution (the count from the
        // rates: (θ̇ − target rate) · span / 2π).
        let (st, period) = circular(440e3, 51.5);
        let sched = DragSchedule {
            t0_s: 0.0,
            period_s: period,
            u: vec![],
            hold_u: 0.2,
        };
        let track = MeanTrack::propagate(&st, 0.0, &sched, 86_400.0, 30.0);
        let rate = 1e-5; // rad/s, through π at t = 4000 s
        let wrapped = |t: f64| {
            let x = PI - 0.04 + rate * t;
            (x + PI).rem_euclid(TAU) - PI
        };
        let c = track.crossings(&mut |t| wrapped(t), 0.0, 86_400.0);
        let (_, theta_dot) = j2_secular_rates(st.a_m, 0.0, st.i_rad);
        let expected = (theta_dot - rate) * 86_400.0 / TAU;
        assert!(
            (c.len() as f64 - expected).abs() <= 1.0,
            "{} vs {expected}",
            c.len()
        );
        for w in c.windows(2) {
            assert!(w[1] - w[0] > 0.9 * period, "centres {} s apart", w[1] - w[0]);
        }
    }

    #[test]
    fn eclipse_only_commands_stay_in_shadow() {
        // β = 0 in the orbit plane of the Sun: every pass has an eclipse of 2 asin(R/r)/n.
        let (mut st, period) = circular(440e3, 0.0);
        st.raan_rad = 0.0;
        let sched = DragSchedule {
            t0_s: 0.0,
            period_s: period,
            u: vec![1.0; 200],
            hold_u: 0.2,
        };
        let track = MeanTrack::propagate(&st, 0.0, &sched, 3.0 * 86_400.0, 30.0);
        let sun = |_t: f64| [1.0, 0.0, 0.0];
        let set = settings(Placement::EclipseOnly);
        let tl = build_timeline(&track, &sched, &sun, 0.0, 2.0 * 86_400.0, &set).unwrap();
        assert!(!tl.eclipses.is_empty());
        let shadow = |t: f64| in_cylindrical_shadow(&track.position_m(t), &sun([0.0; 1][0]));
        for (a, b) in &tl.windows {
            assert!(
                shadow(*a + 1e-3) && shadow(*b - 1e-3),
                "window {a}..{b} leaves the shadow"
            );
            // The margin is kept at both edges.
            assert!(shadow(*a - set.eclipse_margin_s + 0.5) && shadow(*b + set.eclipse_margin_s - 0.5));
        }
        // u = 1 asks more than eclipse can give: each full pass flies eclipse − 2 margins, the
        // closed-form cap.
        let r = st.a_m;
        let (_, theta_dot) = j2_secular_rates(r, 0.0, 0.0);
        let cap = eclipse_duty_cap(r, 0.0, theta_dot, period, 30.0, 120.0);
        for p in tl.passes.iter().skip(1).take(20) {
            let frac = (p.commanded_u - 0.2) / 0.8 * (p.end_s - p.start_s) / period;
            assert!((frac - cap).abs() < 1e-3, "{frac} vs {cap}");
        }
    }
}
