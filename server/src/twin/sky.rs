//! The simulated sky: each satellite flown by the high-fidelity propagator (J2..J6, drag of a
//! co-rotating atmosphere at the geodetic altitude, its two areas) through the attitude its
//! on-board command table sets, and measured as a GPS receiver would (TEME states with noise).
//!
//! What a satellite flies comes only from what was uplinked to it: each uplinked command plan is
//! a window of time-tagged attitude switches that takes over from the later of its start and its
//! uplink, a later uplink overriding an earlier one where they overlap; before a window's first
//! switch, and where no window covers the time, the satellite holds its default attitude. That is
//! the behaviour the service's documentation gives the spacecraft; the twin implements it on its
//! own, from the exported files, so that a service that mispredicted it would be caught.

use flight_dynamics::elements::CartesianState;
use flight_dynamics::mean_elements::{AveragingSettings, MeanElements, mean_elements};
use flight_dynamics::propagator::{AttitudeMode, PropagationError, Propagator};
use flight_dynamics::simulation::Gaussian;
use flight_dynamics::time::Epoch;

/// One uplinked command table.
#[derive(Debug, Clone, PartialEq)]
struct Window {
    from_s: f64,
    to_s: f64,
    /// (time [s since the sky's epoch], attitude from then on), sorted.
    switches: Vec<(f64, AttitudeMode)>,
}

/// What is on board one satellite.
#[derive(Debug, Clone, PartialEq)]
pub struct OnBoard {
    default: AttitudeMode,
    windows: Vec<Window>,
}

impl OnBoard {
    /// Nothing uplinked: the default attitude throughout.
    #[must_use]
    pub fn new(default: AttitudeMode) -> Self {
        Self {
            default,
            windows: Vec::new(),
        }
    }

    /// Uplink a table covering [`start_s`, `end_s`) at `uplink_s`: it takes over from the later
    /// of the two.
    pub fn uplink(
        &mut self,
        start_s: f64,
        end_s: f64,
        uplink_s: f64,
        mut switches: Vec<(f64, AttitudeMode)>,
    ) {
        switches.sort_by(|a, b| a.0.total_cmp(&b.0));
        let from_s = start_s.max(uplink_s);
        if end_s > from_s {
            self.windows.push(Window {
                from_s,
                to_s: end_s,
                switches,
            });
        }
    }

    /// The attitude at `t_s`.
    #[must_use]
    pub fn mode_at(&self, t_s: f64) -> AttitudeMode {
        for w in self.windows.iter().rev() {
            if w.from_s <= t_s && t_s < w.to_s {
                let k = w.switches.partition_point(|(at, _)| *at <= t_s);
                return k.checked_sub(1).map_or(self.default, |j| w.switches[j].1);
            }
        }
        self.default
    }

    /// The attitude at `t0_s` and every change in (t0_s, t1_s), as the propagator takes them.
    #[must_use]
    pub fn schedule(&self, t0_s: f64, t1_s: f64) -> (AttitudeMode, Vec<(f64, AttitudeMode)>) {
        let mut instants: Vec<f64> = self
            .windows
            .iter()
            .flat_map(|w| {
                [w.from_s, w.to_s]
                    .into_iter()
                    .chain(w.switches.iter().map(|(t, _)| *t))
            })
            .filter(|t| *t > t0_s && *t < t1_s)
            .collect();
        instants.sort_by(f64::total_cmp);
        instants.dedup();
        let first = self.mode_at(t0_s);
        let mut now = first;
        let mut changes = Vec::new();
        for t in instants {
            let m = self.mode_at(t);
            if m != now {
                changes.push((t, m));
                now = m;
            }
        }
        (first, changes)
    }
}

/// GPS-like noise on the measured states.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GpsNoise {
    /// 1-σ per axis [m].
    pub position_sigma_m: f64,
    /// 1-σ per axis [m/s].
    pub velocity_sigma_m_s: f64,
}

/// One simulated satellite.
#[derive(Debug, Clone)]
pub struct SkySatellite {
    /// Its name (as registered).
    pub name: String,
    /// Its NORAD catalogue number (as registered; the tracking names it by this).
    pub norad_id: i64,
    /// Its id in the service, once registered.
    pub id: Option<i64>,
    /// It ignores every uplinked command (a fault): it holds its default attitude.
    pub ignores_commands: bool,
    /// What is on board.
    pub on_board: OnBoard,
    propagator: Propagator,
    state: CartesianState,
    t_s: f64,
}

impl SkySatellite {
    /// A satellite at `state` at t = 0 (the sky's epoch), flown by `propagator`.
    #[must_use]
    pub fn new(
        name: String,
        norad_id: i64,
        propagator: Propagator,
        state: CartesianState,
        default: AttitudeMode,
    ) -> Self {
        Self {
            name,
            norad_id,
            id: None,
            ignores_commands: false,
            on_board: OnBoard::new(default),
            propagator,
            state,
            t_s: 0.0,
        }
    }

    /// Fly to `t_s` through what is on board.
    pub fn fly_to(&mut self, t_s: f64) -> Result<(), PropagationError> {
        if t_s <= self.t_s {
            return Ok(());
        }
        let (first, changes) = self.on_board.schedule(self.t_s, t_s);
        self.state = self
            .propagator
            .propagate_schedule(&self.state, self.t_s, t_s, first, &changes)?;
        self.t_s = t_s;
        Ok(())
    }

    /// Where its clock is: seconds since the sky's epoch.
    #[must_use]
    pub fn t_s(&self) -> f64 {
        self.t_s
    }

    /// The true state now.
    #[must_use]
    pub fn state(&self) -> &CartesianState {
        &self.state
    }

    /// The true mean elements now (one-orbit averaging in the zonal field).
    pub fn mean(&self) -> Result<MeanElements, String> {
        mean_elements(&self.state, &AveragingSettings::default()).map_err(|e| e.to_string())
    }

    /// A GPS fix now: the state with noise drawn from `rng`.
    pub fn fix(&self, noise: &GpsNoise, rng: &mut Gaussian) -> CartesianState {
        let mut s = self.state;
        for k in 0..3 {
            s.r_m[k] += noise.position_sigma_m * rng.normal();
            s.v_m_s[k] += noise.velocity_sigma_m_s * rng.normal();
        }
        s
    }
}

/// The GPS body (`POST /api/v1/tracking`, `format=gps`) of fixes at `epoch`.
#[must_use]
pub fn gps_body(epoch: &Epoch, fixes: &[(i64, CartesianState)]) -> serde_json::Value {
    let states: Vec<serde_json::Value> = fixes
        .iter()
        .map(|(norad, s)| {
            serde_json::json!({
                "norad_id": norad,
                "epoch": epoch.to_string(),
                "frame": "TEME",
                "position_m": [s.r_m.x, s.r_m.y, s.r_m.z],
                "velocity_m_s": [s.v_m_s.x, s.v_m_s.y, s.v_m_s.z],
            })
        })
        .collect();
    serde_json::json!({ "states": states })
}

#[cfg(test)]
mod tests {
    use super::*;
    use AttitudeMode::{HighDrag, LowDrag};

    #[test]
    fn an_uplinked_table_takes_over_from_its_uplink_and_the_default_holds_after_it() {
        let mut ob = OnBoard::new(LowDrag);
        // Window [100, 1000) uplinked late, at 200: the switch at 150 is lost, 300 is flown.
        ob.uplink(
            100.0,
            1000.0,
            200.0,
            vec![(150.0, HighDrag), (300.0, LowDrag), (500.0, HighDrag)],
        );
        assert_eq!(ob.mode_at(199.0), LowDrag);
        // From 200, the table: its last switch before 200 (HIGH_DRAG at 150).
        assert_eq!(ob.mode_at(250.0), HighDrag);
        assert_eq!(ob.mode_at(400.0), LowDrag);
        assert_eq!(ob.mode_at(999.0), HighDrag);
        assert_eq!(ob.mode_at(1000.0), LowDrag);
        let (first, changes) = ob.schedule(0.0, 2000.0);
        assert_eq!(first, LowDrag);
        assert_eq!(
            changes,
            vec![
                (200.0, HighDrag),
                (300.0, LowDrag),
                (500.0, HighDrag),
                (1000.0, LowDrag)
            ]
        );
    }

    #[test]
    fn a_later_uplink_overrides_an_earlier_table_from_its_start() {
        let mut ob = OnBoard::new(LowDrag);
        ob.uplink(0.0, 1000.0, 0.0, vec![(0.0, HighDrag)]);
        ob.uplink(600.0, 2000.0, 100.0, vec![(600.0, LowDrag), (800.0, HighDrag)]);
        assert_eq!(ob.mode_at(599.0), HighDrag);
        assert_eq!(ob.mode_at(700.0), LowDrag);
        assert_eq!(ob.mode_at(1500.0), HighDrag);
        assert_eq!(ob.mode_at(2000.0), LowDrag);
    }
}
