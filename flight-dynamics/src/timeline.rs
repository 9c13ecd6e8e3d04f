//! From planned drag ratios to time-tagged attitude commands: the quantization of a plan's u
//! into HIGH_DRAG windows placed where the operator wants them, over the satellite's mean track.
//!
//! The satellite has two configurations, so a drag ratio u becomes a HIGH_DRAG fraction
//! f = (u − u_min)/(u_max − u_min), LOW_DRAG the rest. The fraction is of the pass's drag, not
//! of its time: the decay is not spread evenly around an orbit (the satellite flies lower above
//! the ellipsoid over the equator, and J2 moves its radius), so a window takes the share of the
//! pass's decay that the high-fidelity model gives it ([`crate::decay::DragProfile`]), and the
//! pass's decay then equals the plan's u · k3 over the same time.
//!
//! Passes: one per revolution, centred on the placement point (the eclipse centre, or a chosen
//! argument of latitude such as the descending node), bounded by the midpoints between successive
//! centres. Each pass's HIGH_DRAG time is the plan's duty integrated over the pass, so the
//! commanded and planned drag agree pass by pass, and a window centred on the pass never crosses
//! into the next one.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::decay::{DragClock, DragProfile};
use crate::eclipse::{anti_solar_argument_of_latitude, in_cylindrical_shadow, shadow_intervals};
use crate::mean_track::{DragSchedule, MeanTrack};
use crate::propagator::AttitudeMode;
use crate::time::Epoch;

/// The duty fraction of u.
#[must_use]
pub fn duty_of(u: f64, u_min: f64, u_max: f64) -> f64 {
    ((u - u_min) / (u_max - u_min)).clamp(0.0, 1.0)
}

/// Where each pass's HIGH_DRAG window goes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
    /// How the decay is spread around the orbit ([`DragProfile::uniform`]: evenly).
    pub drag_profile: DragProfile,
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
    /// When it takes effect.
    pub at: Epoch,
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
    /// Start.
    pub start: Epoch,
    /// End.
    pub end: Epoch,
    /// Placement centre.
    pub center: Epoch,
    /// The plan's orbit number at the centre.
    pub orbit: i64,
    /// The plan's mean u over the pass.
    pub planned_u: f64,
    /// The commands' u over the pass, weighted by where on the orbit the drag is taken.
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
    /// HIGH_DRAG windows.
    pub windows: Vec<(Epoch, Epoch)>,
    /// Eclipses (cylindrical shadow) overlapping the window.
    pub eclipses: Vec<(Epoch, Epoch)>,
    /// Passes.
    pub passes: Vec<Pass>,
    /// HIGH_DRAG time [s].
    pub high_drag_s: f64,
    /// HIGH_DRAG the plan asked for, as seconds at the orbit's mean drag [s].
    pub planned_high_drag_s: f64,
    /// HIGH_DRAG the plan asked for that could not be flown by the end, as seconds at the orbit's
    /// mean drag [s] (negative: flown in excess).
    pub owed_high_drag_s: f64,
}

/// A pass on the track's time axis (seconds since the track's epoch).
#[derive(Debug, Clone, Copy)]
struct RawPass {
    start_s: f64,
    end_s: f64,
    center_s: f64,
    orbit: i64,
    planned_u: f64,
    commanded_u: f64,
    adjusted: bool,
}

/// A command on the track's time axis.
#[derive(Debug, Clone, Copy)]
struct RawCommand {
    t_s: f64,
    mode: AttitudeMode,
    orbit: i64,
    duty: f64,
}

/// Turn a satellite's planned drag ratios over [start, end] into attitude commands. The numerics
/// run on seconds since the track's epoch (SI seconds: a leap second inside the window is one
/// more second of flight).
pub fn build_timeline(
    track: &MeanTrack,
    schedule: &DragSchedule,
    sun_dir_at: &dyn Fn(&Epoch) -> Vector3<f64>,
    start: &Epoch,
    end: &Epoch,
    settings: &TimelineSettings,
) -> Result<Timeline, CommandError> {
    let bad = |field, reason: &str| CommandError::Setting {
        field,
        reason: reason.to_owned(),
    };
    let r = track.epoch();
    let (start_s, end_s) = (start.seconds_since(&r), end.seconds_since(&r));
    let sched = schedule.local(&r);
    let sun_at = |t: f64| sun_dir_at(&r.plus_seconds(t));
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
        &mut |t| in_cylindrical_shadow(&track.position_at_s(t), &sun_at(t)),
        c0,
        c1,
        step,
    );
    let centres = match settings.placement {
        Placement::EclipseOnly => track.crossings_s(
            &mut |t| {
                let (_, raan, _) = track.state_at_s(t);
                anti_solar_argument_of_latitude(raan, i, &sun_at(t))
            },
            c0,
            c1,
        ),
        Placement::ArgumentOfLatitude { center_rad } => track.crossings_s(&mut |_| center_rad, c0, c1),
    };
    let span = settings.u_max - settings.u_min;
    let dwell = settings.min_dwell_s;
    // The drag clock: ∫ profile(θ(t)) dt, the seconds of flight at the orbit's mean drag.
    let clock = DragClock::new(track, &settings.drag_profile, c0, c1);
    let drag = |a: f64, b: f64| clock.between(a, b);
    let mut passes = Vec::new();
    let mut allowed = Vec::new();
    for (j, &c) in centres.iter().enumerate() {
        let lo = if j == 0 { c0 } else { 0.5 * (centres[j - 1] + c) };
        let hi = centres.get(j + 1).map_or(c1, |n| 0.5 * (c + n));
        let (a, b) = (lo.max(start_s), hi.min(end_s));
        if b - a <= 1e-6 {
            continue;
        }
        let planned_u = sched.mean_u(a, b);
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
        passes.push(RawPass {
            start_s: a,
            end_s: b,
            center_s: c,
            orbit: sched.orbit_at(c.clamp(a, b)),
            planned_u,
            commanded_u: settings.u_min,
            adjusted: false,
        });
        allowed.push(room);
    }
    // Windows: the pass's planned HIGH drag, plus what earlier passes could not fly, in seconds of
    // the drag clock.
    let mut windows: Vec<(f64, f64, usize)> = Vec::new();
    let mut carry = 0.0;
    let mut planned_high = 0.0;
    for (j, p) in passes.iter_mut().enumerate() {
        let need = drag(p.start_s, p.end_s) * duty_of(p.planned_u, settings.u_min, settings.u_max);
        planned_high += need;
        let want = need + carry;
        let mut flown = 0.0;
        if let Some((lo, hi)) = allowed[j] {
            // Centred on the pass, inside the room, taking `want` of the drag clock.
            let place = |len: f64| {
                let on = (p.center_s - 0.5 * len).clamp(lo, (hi - len).max(lo));
                (on, on + len)
            };
            let len = if want <= 0.0 {
                0.0
            } else if drag(lo, hi) <= want {
                hi - lo
            } else {
                let (mut short, mut long) = (0.0, hi - lo);
                for _ in 0..50 {
                    let mid = 0.5 * (short + long);
                    let (on, off) = place(mid);
                    if drag(on, off) < want {
                        short = mid;
                    } else {
                        long = mid;
                    }
                }
                long
            };
            if len >= dwell.max(1e-6) {
                let (on, off) = place(len);
                // The window's start is a switch too (its first command sets the attitude): a
                // first window within the dwell of it starts with it, or later.
                let near_start = windows.is_empty() && on > start_s + 1e-6 && on - start_s < dwell;
                match windows.last_mut() {
                    _ if near_start => match settings.placement {
                        Placement::ArgumentOfLatitude { .. } => {
                            windows.push((start_s, off, j));
                            flown = drag(start_s, off);
                        }
                        Placement::EclipseOnly if lo <= start_s + 1e-6 => {
                            windows.push((start_s, off, j));
                            flown = drag(start_s, off);
                        }
                        Placement::EclipseOnly => {
                            let later = start_s + dwell;
                            if off - later >= dwell {
                                windows.push((later, off, j));
                                flown = drag(later, off);
                            }
                        }
                    },
                    Some(prev) if on - prev.1 < dwell.max(1e-6) => match settings.placement {
                        // Fill a LOW gap shorter than the dwell; its HIGH drag is taken off
                        // later passes through the carry. The window now ends in this pass.
                        Placement::ArgumentOfLatitude { .. } => {
                            flown = drag(prev.1, off);
                            prev.1 = off;
                            prev.2 = j;
                        }
                        // In eclipse only: start later, or not at all.
                        Placement::EclipseOnly => {
                            let later = prev.1 + dwell;
                            if off - later >= dwell {
                                windows.push((later, off, j));
                                flown = drag(later, off);
                            }
                        }
                    },
                    _ => {
                        windows.push((on, off, j));
                        flown = drag(on, off);
                    }
                }
            }
        }
        carry = want - flown;
    }
    // Commanded u per pass from the windows that overlap it, on the drag clock.
    let mut high_total = 0.0;
    let mut flown_total = 0.0;
    for p in &mut passes {
        let high: f64 = windows
            .iter()
            .map(|(a, b, _)| drag(a.max(p.start_s), b.min(p.end_s)).max(0.0))
            .sum();
        flown_total += high;
        p.commanded_u = settings.u_min + span * high / drag(p.start_s, p.end_s);
        // Moved drag: the dwell rule or a short eclipse shifted more than 0.1% of the pass's u
        // into or out of it (it is carried to the next passes).
        p.adjusted = (p.commanded_u - p.planned_u).abs() > 1e-3 * p.planned_u;
    }
    for (a, b, _) in &windows {
        high_total += b - a;
    }
    let mut commands = Vec::new();
    let first_high = windows.first().is_some_and(|w| w.0 <= start_s + 1e-6);
    // Passes are half-open, [start, end): a command on a boundary is issued in the pass it
    // starts. The window's own ends are matched within a microsecond.
    let pass_of = |t: f64| {
        passes
            .iter()
            .find(|p| t >= p.start_s && t < p.end_s)
            .or_else(|| {
                passes
                    .iter()
                    .find(|p| t >= p.start_s - 1e-6 && t < p.end_s + 1e-6)
            })
            .copied()
    };
    let duty_at =
        |p: Option<RawPass>| p.map_or(0.0, |p| duty_of(p.commanded_u, settings.u_min, settings.u_max));
    let orbit_at = |t: f64| pass_of(t).map_or_else(|| sched.orbit_at(t), |p| p.orbit);
    commands.push(RawCommand {
        t_s: start_s,
        mode: if first_high {
            AttitudeMode::HighDrag
        } else {
            AttitudeMode::LowDrag
        },
        orbit: orbit_at(start_s),
        duty: duty_at(pass_of(start_s)),
    });
    // Each command is labelled with the pass it is issued in (a window merged across passes
    // switches on in one and off in another).
    for &(on, off, _) in &windows {
        if on > start_s + 1e-6 {
            commands.push(RawCommand {
                t_s: on,
                mode: AttitudeMode::HighDrag,
                orbit: orbit_at(on),
                duty: duty_at(pass_of(on)),
            });
        }
        if off < end_s - 1e-6 {
            commands.push(RawCommand {
                t_s: off,
                mode: AttitudeMode::LowDrag,
                orbit: orbit_at(off),
                duty: duty_at(pass_of(off)),
            });
        }
    }
    let at = |t: f64| r.plus_seconds(t);
    Ok(Timeline {
        commands: commands
            .iter()
            .map(|c| Command {
                at: at(c.t_s),
                mode: c.mode,
                orbit: c.orbit,
                duty: c.duty,
            })
            .collect(),
        windows: windows.iter().map(|(a, b, _)| (at(*a), at(*b))).collect(),
        eclipses: eclipses
            .into_iter()
            .filter(|(a, b)| *b > start_s && *a < end_s)
            .map(|(a, b)| (at(a), at(b)))
            .collect(),
        passes: passes
            .iter()
            .map(|p| Pass {
                start: at(p.start_s),
                end: at(p.end_s),
                center: at(p.center_s),
                orbit: p.orbit,
                planned_u: p.planned_u,
                commanded_u: p.commanded_u,
                adjusted: p.adjusted,
            })
            .collect(),
        high_drag_s: high_total,
        planned_high_drag_s: planned_high,
        owed_high_drag_s: planned_high - flown_total,
    })
}

#[cfg(test)]
mod tests {
    use std::f64::consts::{PI, TAU};

    use super::*;
    use crate::constants::{MU_EARTH_M3_S2, R_EARTH_M};
    use crate::eclipse::eclipse_duty_cap;
    use crate::mean_dynamics::j2_secular_rates;
    use crate::mean_elements::MeanElements;
    use crate::mean_track::{Decay, MeanState};

    /// t = 0 of these tests.
    fn t0() -> Epoch {
        Epoch::parse("2027-01-04T00:00:00Z").unwrap()
    }

    fn at(t_s: f64) -> Epoch {
        t0().plus_seconds(t_s)
    }

    fn circular(alt_m: f64, i_deg: f64) -> (MeanState, f64) {
        let a = R_EARTH_M + alt_m;
        let st = MeanState {
            epoch: t0(),
            elements: MeanElements {
                a_m: a,
                e: 0.0,
                i_rad: i_deg.to_radians(),
                raan_rad: 0.3,
                theta_rad: 0.0,
                argp_rad: None,
            },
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
            drag_profile: DragProfile::uniform(),
        }
    }

    /// The commands' HIGH time within [a, b] (seconds from t0), from the command list alone.
    fn high_time(cmds: &[Command], a: f64, b: f64, end: f64) -> f64 {
        let s = |e: &Epoch| e.seconds_since(&t0());
        let mut total = 0.0;
        for (k, c) in cmds.iter().enumerate() {
            let next = cmds.get(k + 1).map_or(end, |n| s(&n.at));
            if c.mode == AttitudeMode::HighDrag {
                total += (next.min(b) - s(&c.at).max(a)).max(0.0);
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
            start: at(-1234.0),
            period_s: period,
            u,
            hold_u: 0.2,
        };
        let track = MeanTrack::propagate(&st, &Decay::constant(-0.01), &sched, &at(7.0 * 86_400.0), 30.0);
        let sun = |_: &Epoch| Vector3::x();
        let set = settings(Placement::ArgumentOfLatitude { center_rad: PI });
        let end = 6.0 * 86_400.0;
        let tl = build_timeline(&track, &sched, &sun, &t0(), &at(end), &set).unwrap();
        assert!(tl.passes.len() > 80);
        let s = |e: &Epoch| e.seconds_since(&t0());
        let mut checked = 0;
        for p in tl.passes.iter().filter(|p| !p.adjusted) {
            let (a, b) = (s(&p.start), s(&p.end));
            let h = high_time(&tl.commands, a, b, end);
            let u = 0.2 + 0.8 * h / (b - a);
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
        // Every switch is at least the dwell after the previous one, the window's start included.
        for w in tl.commands.windows(2) {
            assert!(w[1].at.seconds_since(&w[0].at) >= set.min_dwell_s - 1e-6, "{w:?}");
        }
        // Each command is labelled with the pass it is issued in.
        for c in &tl.commands {
            let p = tl
                .passes
                .iter()
                .find(|p| p.start <= c.at && c.at < p.end)
                .or(tl.passes.last())
                .unwrap();
            assert_eq!(c.orbit, p.orbit, "{c:?}");
        }
        // Windows are centred on θ = π where they fit: the satellite is at the descending node.
        let (_, _, th) = track.state_at(&tl.passes[3].center);
        assert!((th.rem_euclid(TAU) - PI).abs() < 1e-4);
    }

    #[test]
    fn a_window_starting_inside_an_eclipse_holds_the_dwell_from_its_start() {
        // β = 0, Sun along +x: the circular equatorial orbit starting at θ = 0 is in shadow around
        // t = T/2 for 2 asin(R/r)/n ≈ 36 min. A window starting 200 s into that shadow would put
        // the first HIGH_DRAG 30 s (the margin) after the start; the dwell (120 s) holds it off.
        let (mut st, period) = circular(440e3, 0.0);
        st.elements.raan_rad = 0.0;
        let sched = DragSchedule {
            start: t0(),
            period_s: period,
            u: vec![1.0; 200],
            hold_u: 0.2,
        };
        let track = MeanTrack::propagate(&st, &Decay::constant(0.0), &sched, &at(2.0 * 86_400.0), 30.0);
        let sun = |_: &Epoch| Vector3::x();
        let set = settings(Placement::EclipseOnly);
        let half = (R_EARTH_M / st.elements.a_m).asin() / TAU * period;
        let start = at(period / 2.0 - half + 200.0);
        let tl = build_timeline(&track, &sched, &sun, &start, &at(86_400.0), &set).unwrap();
        assert_eq!(tl.commands[0].mode, AttitudeMode::LowDrag);
        assert_eq!(tl.commands[1].mode, AttitudeMode::HighDrag);
        let first = tl.commands[1].at.seconds_since(&start);
        assert!(
            (first - set.min_dwell_s).abs() < 1e-6,
            "first switch {first} s after the start"
        );
        for w in tl.commands.windows(2) {
            assert!(w[1].at.seconds_since(&w[0].at) >= set.min_dwell_s - 1e-6, "{w:?}");
        }
    }

    #[test]
    fn eclipse_only_commands_stay_in_shadow() {
        // β = 0 in the orbit plane of the Sun: every pass has an eclipse of 2 asin(R/r)/n.
        let (mut st, period) = circular(440e3, 0.0);
        st.elements.raan_rad = 0.0;
        let sched = DragSchedule {
            start: t0(),
            period_s: period,
            u: vec![1.0; 200],
            hold_u: 0.2,
        };
        let track = MeanTrack::propagate(&st, &Decay::constant(0.0), &sched, &at(3.0 * 86_400.0), 30.0);
        let sun = |_: &Epoch| Vector3::x();
        let set = settings(Placement::EclipseOnly);
        let tl = build_timeline(&track, &sched, &sun, &t0(), &at(2.0 * 86_400.0), &set).unwrap();
        assert!(!tl.eclipses.is_empty());
        let shadow = |t: Epoch| in_cylindrical_shadow(&track.position_m(&t), &Vector3::x());
        for (a, b) in &tl.windows {
            assert!(
                shadow(a.plus_seconds(1e-3)) && shadow(b.plus_seconds(-1e-3)),
                "window {a}..{b} leaves the shadow"
            );
            // The margin is kept at both edges.
            assert!(
                shadow(a.plus_seconds(-set.eclipse_margin_s + 0.5))
                    && shadow(b.plus_seconds(set.eclipse_margin_s - 0.5))
            );
        }
        // u = 1 asks more than eclipse can give: each full pass flies eclipse − 2 margins, the
        // closed-form cap.
        let r = st.elements.a_m;
        let (_, theta_dot) = j2_secular_rates(r, 0.0, 0.0);
        let cap = eclipse_duty_cap(r, 0.0, theta_dot, period, 30.0, 120.0);
        for p in tl.passes.iter().skip(1).take(20) {
            let frac = (p.commanded_u - 0.2) / 0.8 * p.end.seconds_since(&p.start) / period;
            assert!((frac - cap).abs() < 1e-3, "{frac} vs {cap}");
        }
    }
}
