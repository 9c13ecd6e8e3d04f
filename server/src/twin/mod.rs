//! The digital twin: a simulated sky that flies a fleet through the service exactly as the real
//! one would, over the public HTTP API and nothing else.
//!
//! On a simulated clock that it shares with the service (the service reads it as its clock; the
//! twin moves it), the sky
//! - registers the satellites and the formation, as an operator setting up a mission would;
//! - posts GPS state vectors of every satellite every few hours, as a tracking provider would
//!   (TEME, with GPS-like noise), unless a fault drops the pass;
//! - as the demo operator, approves each command plan the scheduler drafts (marked `demo` in the
//!   audit log) and exports it; the ground station then uplinks the exported file, and each
//!   satellite flies the commands it received, switch by switch ([`sky`]).
//!
//! Between its steps the service's own scheduler runs what is due (the nightly re-plans, the
//! weekly command plans), as in production. The truth (the propagated states) is measured once a
//! day against the formation's targets: that is what the twin reports, and what says whether the
//! service path reached the formation.

/// The truth's closest approaches (the library's, shared with the closed loop).
pub use flight_dynamics::approach;
pub mod client;
pub mod sky;

use std::collections::BTreeSet;
use std::sync::Arc;
use std::time::{Duration, Instant};

use serde::Serialize;
use serde_json::{Value, json};
use thiserror::Error;

use flight_dynamics::atmosphere::Atmosphere;
use flight_dynamics::elements::KeplerianElements;
use flight_dynamics::forces::ZonalGravity;
use flight_dynamics::integrator::IntegratorSettings;
use flight_dynamics::propagator::{AttitudeMode, DensityScale, DragModel, ForceModel, Propagator};
use flight_dynamics::simulation::{Gaussian, deployed};
use flight_dynamics::spacecraft::Spacecraft;
use flight_dynamics::time::Epoch;

use approach::{ApproachWatch, ClosestApproach};
pub use client::{Client, ClientError};
use sky::{GpsNoise, SkySatellite, gps_body};

/// One member's target.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MemberTarget {
    /// Final Δθ [deg].
    pub dtheta_f_deg: f64,
    /// Whole relative revolutions.
    pub l: i64,
}

/// The fleet the sky flies and the formation it asks the service for.
#[derive(Debug, Clone)]
pub struct Fleet {
    /// Formation name.
    pub name: String,
    /// Satellite names, chief first.
    pub names: Vec<String>,
    /// The spacecraft (all alike).
    pub spacecraft: Spacecraft,
    /// Targets of satellites 2..n.
    pub targets: Vec<MemberTarget>,
    /// Initial osculating orbit shared by all satellites (TEME of the epoch).
    pub initial: KeplerianElements,
    /// Deployment dispersion: 1-σ velocity per axis [m/s] of every satellite but the chief, and
    /// its seed.
    pub dispersion: Option<(f64, u64)>,
    /// Deployment epoch: the simulated clock's start.
    pub epoch: Epoch,
    /// The true atmosphere.
    pub atmosphere: Arc<dyn Atmosphere>,
    /// True density / model density.
    pub density_scale: DensityScale,
    /// Each satellite's true drag area over the one registered with the service, chief first
    /// (empty: all as registered): the area errors a drag estimate is there to find.
    pub area_scales: Vec<f64>,
    /// Formation Δa bounds [km].
    pub da_min_km: f64,
    /// Formation Δa bounds [km].
    pub da_max_km: f64,
    /// Planning horizon [orbits].
    pub horizon_orbits: i64,
    /// LP tracking weight.
    pub w_theta: f64,
    /// The planner's k4 at the initial orbit [rad/rad]: the fundamental limit ΔΩ_f = k4(Δθ_f + 2πℓ).
    pub k4: f64,
}

/// Faults the sky injects.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Faults {
    /// Tracking passes dropped: (from, to) in days since the start.
    pub tracking_gaps_days: Vec<(f64, f64)>,
    /// Command plans (1 = the first drafted) the demo operator never uplinks.
    pub skipped_uplinks: BTreeSet<usize>,
    /// Command plans exported (the service records them on board) that the satellites reject.
    pub rejected_uplinks: BTreeSet<usize>,
    /// Command plans uplinked this many hours after their window opened.
    pub late_uplink_h: Option<(usize, f64)>,
    /// Satellites (by name) that ignore every command.
    pub ignoring: BTreeSet<String>,
}

/// How the twin runs.
#[derive(Debug, Clone, PartialEq)]
pub struct TwinSettings {
    /// Simulated time per step [s]: the sky propagates, posts and uplinks at step boundaries.
    pub step_s: f64,
    /// Tracking cadence [s].
    pub tracking_every_s: f64,
    /// How often the demo operator looks for drafts to approve and uplink [s].
    pub operator_every_s: f64,
    /// GPS noise.
    pub noise: GpsNoise,
    /// Seed of the noise.
    pub seed: u64,
    /// Simulated seconds per wall-clock second; `None`: as fast as the machine goes.
    pub speed: Option<f64>,
    /// Stop once every pair has held its target for `settle_days`.
    pub stop_when_settled: bool,
    /// How long the target must hold [days].
    pub settle_days: f64,
    /// Δθ tolerance, wrapped [deg].
    pub dtheta_tolerance_deg: f64,
    /// ΔΩ tolerance about k4(Δθ_f + 2πℓ) [deg].
    pub draan_tolerance_deg: f64,
    /// Faults.
    pub faults: Faults,
    /// The formation's `keep_apart`; `None`: the service's default (on).
    pub keep_apart: Option<bool>,
}

impl Default for TwinSettings {
    fn default() -> Self {
        Self {
            step_s: 3600.0,
            tracking_every_s: 6.0 * 3600.0,
            // Drafts come 12 h before their window (the scheduler's lead), so an operator who
            // looks every 3 h uplinks each in time.
            operator_every_s: 3.0 * 3600.0,
            // A CubeSat GPS receiver's navigation solution (5 m, 5 mm/s per axis, 1σ), as in the
            // closed-loop simulator's noise case.
            noise: GpsNoise {
                position_sigma_m: 5.0,
                velocity_sigma_m_s: 0.005,
            },
            seed: 1,
            speed: None,
            stop_when_settled: false,
            // The simulator issue's tolerances (README, "Checked against"): 30 orbits held is
            // two days at 440 km.
            settle_days: 2.0,
            dtheta_tolerance_deg: 0.25,
            draan_tolerance_deg: 0.05,
            faults: Faults::default(),
            keep_apart: None,
        }
    }
}

/// The service side the twin runs beside: its clock and its scheduler. The sky itself talks to
/// the service only over HTTP.
#[async_trait::async_trait]
pub trait Ground: Send + Sync {
    /// Set the shared simulated clock.
    fn set_clock(&self, now: &Epoch);
    /// Run the scheduler's due jobs to completion.
    async fn tick(&self) -> Result<(), String>;
}

/// Why the twin stopped short.
#[derive(Debug, Error)]
pub enum TwinError {
    /// The service refused or failed a call the sky needs.
    #[error(transparent)]
    Http(#[from] ClientError),
    /// The simulated truth failed (re-entry, say).
    #[error("the sky at day {t_days:.2}: {reason}")]
    Sky {
        /// When.
        t_days: f64,
        /// What.
        reason: String,
    },
    /// The service's scheduler failed.
    #[error("the scheduler: {0}")]
    Scheduler(String),
    /// The service answered with something the sky cannot read.
    #[error("unexpected answer: {0}")]
    Answer(String),
}

/// One member's truth at a sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PairTruth {
    /// Δθ − Δθ_f, wrapped to (−180°, 180°] [deg].
    pub dtheta_error_deg: f64,
    /// ΔΩ [deg].
    pub draan_deg: f64,
    /// k4(Δθ_f + 2πℓ) [deg].
    pub draan_target_deg: f64,
    /// Δa [m].
    pub da_m: f64,
}

/// The truth once a day.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TwinSample {
    /// Days since the start.
    pub t_days: f64,
    /// Per member.
    pub pairs: Vec<PairTruth>,
    /// The chief's mean altitude [km].
    pub chief_altitude_km: f64,
}

/// Where the wall-clock time went [s].
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct WallTime {
    /// Propagating the truth.
    pub propagation_s: f64,
    /// The service's scheduler (re-plans, command plans).
    pub scheduler_s: f64,
    /// Posting tracking (the service's ingest).
    pub tracking_s: f64,
    /// The operator's and ground station's calls (approve, export, uplink).
    pub operations_s: f64,
    /// Measuring the truth.
    pub measuring_s: f64,
    /// Waiting to keep to the chosen speed.
    pub waiting_s: f64,
    /// Everything.
    pub total_s: f64,
}

/// What a run did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TwinReport {
    /// Start of the window in which every pair held its target for the settle time [days].
    pub t_f_days: Option<f64>,
    /// Simulated days flown since the start (not only in this run).
    pub days: f64,
    /// Daily truth.
    pub samples: Vec<TwinSample>,
    /// Tracking posts made.
    pub tracking_posts: usize,
    /// Command plans uplinked to the satellites.
    pub uplinks: usize,
    /// What happened, in order (uplinks, faults, refusals).
    pub events: Vec<String>,
    /// Wall time.
    pub wall: WallTime,
    /// Every pair's closest approach in the truth since the start (not only in this run).
    pub approaches: Vec<ClosestApproach>,
}

impl TwinReport {
    /// Every pair held its target for the settle time (from `t_f_days`).
    #[must_use]
    pub fn settled(&self) -> bool {
        self.t_f_days.is_some()
    }

    /// The last sample.
    #[must_use]
    pub fn last(&self) -> Option<&TwinSample> {
        self.samples.last()
    }
}

fn wrap_deg(x: f64) -> f64 {
    let y = x.rem_euclid(360.0);
    if y > 180.0 { y - 360.0 } else { y }
}

/// The twin: the fleet in its sky and the callers it uses.
#[derive(Debug)]
pub struct Twin {
    fleet: Fleet,
    settings: TwinSettings,
    sats: Vec<SkySatellite>,
    rng: Gaussian,
    /// The operator registering the mission and the tracking provider (operator role).
    operator: Client,
    /// The demo operator approving and exporting (approver role).
    approver: Client,
    formation_id: Option<i64>,
    handled: BTreeSet<i64>,
    drafts_seen: usize,
    /// Approved plans held back by the late-uplink fault: (id, draft number, uplink time [s]).
    late: Vec<(i64, usize, f64)>,
    /// Simulated time flown [s since the epoch], and the next tracking, operator visit and
    /// sample: a run continues where the last one stopped.
    t_s: f64,
    next_tracking_s: f64,
    next_operator_s: f64,
    next_sample_s: f64,
    settled_since_days: Option<f64>,
    /// The pairs' closest approaches in the truth, from the formation's registration.
    watch: Option<ApproachWatch>,
}

impl Twin {
    /// A twin of `fleet`, calling the service as `operator` and `approver`.
    pub fn new(
        fleet: Fleet,
        settings: TwinSettings,
        operator: Client,
        approver: Client,
    ) -> Result<Self, TwinError> {
        let sky = |reason: String| TwinError::Sky { t_days: 0.0, reason };
        if !(settings.step_s > 0.0
            && settings.tracking_every_s >= settings.step_s
            && settings.operator_every_s >= settings.step_s)
        {
            return Err(sky(
                "the step must be positive and no longer than the tracking and operator cadences".into(),
            ));
        }
        if !fleet.area_scales.is_empty()
            && (fleet.area_scales.len() != fleet.names.len()
                || fleet.area_scales.iter().any(|s| !(s.is_finite() && *s > 0.0)))
        {
            return Err(sky(format!(
                "area_scales: one positive factor per satellite ({} satellites), or none",
                fleet.names.len()
            )));
        }
        let sc = fleet.spacecraft;
        let high = sc.drag_area_per_mass_m2_kg();
        let low = high * sc.u_min() / sc.u_max();
        let forces = ForceModel {
            gravity: ZonalGravity::j2_to_j6(),
            drag: Some(DragModel {
                atmosphere: fleet.atmosphere.clone(),
                density_scale: fleet.density_scale,
                epoch: fleet.epoch,
            }),
        };
        // Deployed as the closed-loop simulator deploys them, so that the two runs compare.
        let states = deployed(&fleet.initial, fleet.names.len(), fleet.dispersion, &[]);
        let mut sats = Vec::with_capacity(fleet.names.len());
        for (k, (name, s)) in fleet.names.iter().zip(states).enumerate() {
            let area = fleet.area_scales.get(k).copied().unwrap_or(1.0);
            let prop = Propagator::new(
                forces.clone(),
                IntegratorSettings::default(),
                high * area,
                low * area,
            )
            .map_err(|e| sky(e.to_string()))?;
            // Catalogue numbers from the 90000s, the range analysts use for objects not (yet)
            // in the public catalogue.
            let mut sat = SkySatellite::new(name.clone(), 90_001 + k as i64, prop, s, AttitudeMode::LowDrag);
            sat.ignores_commands = settings.faults.ignoring.contains(name);
            sats.push(sat);
        }
        let first_tracking_s = settings.tracking_every_s;
        let settings_step = settings.step_s;
        Ok(Self {
            rng: Gaussian::new(settings.seed),
            fleet,
            settings,
            sats,
            operator,
            approver,
            formation_id: None,
            handled: BTreeSet::new(),
            drafts_seen: 0,
            late: Vec::new(),
            t_s: 0.0,
            next_tracking_s: first_tracking_s,
            // An hour in, then every `operator_every_s`: between the tracking passes, so that
            // what a pass raises is on the dashboard before the operator acts on it.
            next_operator_s: settings_step,
            next_sample_s: 0.0,
            settled_since_days: None,
            watch: None,
        })
    }

    fn epoch_at(&self, t_s: f64) -> Epoch {
        self.fleet.epoch.plus_seconds(t_s)
    }

    /// Register the satellites, post their first tracking and create the formation.
    async fn register(&mut self) -> Result<(), TwinError> {
        let sc = self.fleet.spacecraft;
        for sat in &mut self.sats {
            let body = json!({
                "name": sat.name,
                "norad_id": sat.norad_id,
                "mass_kg": sc.mass_kg(),
                "drag_coefficient": sc.drag_coefficient(),
                "area_high_m2": sc.area_high_m2(),
                "area_low_m2": sc.area_high_m2() * sc.u_min() / sc.u_max(),
            });
            let v = self.operator.post("/api/v1/satellites", &body).await?;
            sat.id = Some(id_of(&v)?);
        }
        self.post_tracking(0.0).await?;
        let ids: Vec<i64> = self.sats.iter().filter_map(|s| s.id).collect();
        let members: Vec<Value> = ids[1..]
            .iter()
            .zip(&self.fleet.targets)
            .map(|(id, t)| json!({"satellite_id": id, "dtheta_f_deg": t.dtheta_f_deg, "l": t.l}))
            .collect();
        let mut body = json!({
            "name": self.fleet.name,
            "chief_id": ids[0],
            "members": members,
            "da_min_km": self.fleet.da_min_km,
            "da_max_km": self.fleet.da_max_km,
            "horizon_orbits": self.fleet.horizon_orbits,
            "w_theta": self.fleet.w_theta,
            "u_min": sc.u_min(),
            "u_max": sc.u_max(),
        });
        if let Some(keep) = self.settings.keep_apart {
            body["keep_apart"] = json!(keep);
        }
        let v = self.operator.post("/api/v1/formations", &body).await?;
        let fid = id_of(&v)?;
        let min_separation_km = v
            .get("min_separation_km")
            .and_then(Value::as_f64)
            .ok_or_else(|| TwinError::Answer(format!("no min_separation_km in {v}")))?;
        self.watch = Some(ApproachWatch::new(self.sats.len(), min_separation_km * 1e3));
        self.formation_id = Some(fid);
        // The mission's first commands, as its operator would draft them at once rather than
        // wait for the scheduler's first weekly slot: a plan from now and a week of commands
        // (the demo operator approves and uplinks them like the scheduler's).
        self.operator
            .post(&format!("/api/v1/formations/{fid}/plans"), &json!({}))
            .await?;
        self.operator
            .post(&format!("/api/v1/formations/{fid}/command-plans"), &json!({}))
            .await?;
        Ok(())
    }

    async fn post_tracking(&mut self, t_s: f64) -> Result<(), TwinError> {
        let epoch = self.epoch_at(t_s);
        let noise = self.settings.noise;
        let fixes: Vec<_> = self
            .sats
            .iter()
            .map(|s| (s.norad_id, s.fix(&noise, &mut self.rng)))
            .collect();
        let body = gps_body(&epoch, &fixes);
        let v = self.operator.post("/api/v1/tracking?format=gps", &body).await?;
        let accepted = v.get("accepted").and_then(Value::as_u64).unwrap_or(0);
        if accepted as usize != self.sats.len() {
            return Err(TwinError::Answer(format!("tracking at {epoch}: {v}")));
        }
        Ok(())
    }

    /// The demo operator: approve and export each new draft (the scheduler's weekly and
    /// corrective ones, the mission's first); the ground station uplinks the exported file (or a
    /// fault loses it).
    async fn operate(&mut self, t_s: f64, events: &mut Vec<String>) -> Result<usize, TwinError> {
        let Some(fid) = self.formation_id else {
            return Ok(0);
        };
        let mut uplinks = 0;
        let list = self
            .approver
            .get(&format!("/api/v1/formations/{fid}/command-plans?limit=5"))
            .await?;
        let mut drafts: Vec<i64> = list
            .as_array()
            .into_iter()
            .flatten()
            .filter(|cp| cp.get("state").and_then(Value::as_str) == Some("draft"))
            .filter_map(|cp| cp.get("id").and_then(Value::as_i64))
            .filter(|id| !self.handled.contains(id))
            .collect();
        drafts.sort_unstable();
        let now = self.epoch_at(t_s);
        for id in drafts {
            self.handled.insert(id);
            self.drafts_seen += 1;
            let k = self.drafts_seen;
            if self.settings.faults.skipped_uplinks.contains(&k) {
                events.push(format!(
                    "{now}: command plan {id} (draft number {k}) not uplinked (fault: skipped uplink)"
                ));
                continue;
            }
            if let Err(e) = self
                .approver
                .call(
                    "POST",
                    &format!("/api/v1/command-plans/{id}/approve?demo=true"),
                    None,
                )
                .await
            {
                events.push(format!("{now}: command plan {id} not approved: {e}"));
                continue;
            }
            match self.settings.faults.late_uplink_h {
                Some((late_k, hours)) if late_k == k => {
                    let cp = self.approver.get(&format!("/api/v1/command-plans/{id}")).await?;
                    let start = epoch_field(&cp, "start")?;
                    let due = start.seconds_since(&self.fleet.epoch) + hours * 3600.0;
                    events.push(format!(
                        "{now}: command plan {id} approved; uplink delayed {hours} h past its start (fault)"
                    ));
                    self.late.push((id, k, due));
                }
                _ => uplinks += self.uplink(id, t_s, k, events).await?,
            }
        }
        let (due, later): (Vec<_>, Vec<_>) = self.late.drain(..).partition(|(_, _, at)| *at <= t_s);
        self.late = later;
        for (id, k, _) in due {
            uplinks += self.uplink(id, t_s, k, events).await?;
        }
        Ok(uplinks)
    }

    async fn uplink(
        &mut self,
        id: i64,
        t_s: f64,
        k: usize,
        events: &mut Vec<String>,
    ) -> Result<usize, TwinError> {
        let now = self.epoch_at(t_s);
        let file = match self
            .approver
            .call(
                "POST",
                &format!("/api/v1/command-plans/{id}/export?format=json"),
                None,
            )
            .await
        {
            Ok(f) => f,
            Err(e) => {
                events.push(format!("{now}: command plan {id} not exported: {e}"));
                return Ok(0);
            }
        };
        if self.settings.faults.rejected_uplinks.contains(&k) {
            events.push(format!(
                "{now}: command plan {id} exported, rejected on board (fault)"
            ));
            return Ok(0);
        }
        let start = epoch_field(&file, "start")?.seconds_since(&self.fleet.epoch);
        let end = epoch_field(&file, "end")?.seconds_since(&self.fleet.epoch);
        let sats = file
            .get("satellites")
            .and_then(Value::as_array)
            .ok_or_else(|| TwinError::Answer(format!("command plan {id}: no satellites")))?;
        for s in sats {
            let sid = s.get("satellite_id").and_then(Value::as_i64);
            let Some(sat) = self.sats.iter_mut().find(|x| x.id.is_some() && x.id == sid) else {
                continue;
            };
            if sat.ignores_commands {
                continue;
            }
            let mut switches = Vec::new();
            for c in s.get("commands").and_then(Value::as_array).into_iter().flatten() {
                let t = epoch_field(c, "time")?.seconds_since(&self.fleet.epoch);
                let mode: AttitudeMode = c
                    .get("command")
                    .cloned()
                    .and_then(|m| serde_json::from_value(m).ok())
                    .ok_or_else(|| {
                        TwinError::Answer(format!("command plan {id}: a command without an attitude"))
                    })?;
                switches.push((t, mode));
            }
            sat.on_board.uplink(start, end, t_s, switches);
        }
        events.push(format!("{now}: command plan {id} uplinked"));
        Ok(1)
    }

    /// The truth now.
    fn measure(&self, t_s: f64) -> Result<TwinSample, TwinError> {
        let t_days = t_s / 86_400.0;
        let err = |reason: String| TwinError::Sky { t_days, reason };
        let means: Vec<_> = self
            .sats
            .iter()
            .map(SkySatellite::mean)
            .collect::<Result<_, _>>()
            .map_err(err)?;
        let c = &means[0];
        let pairs = means[1..]
            .iter()
            .zip(&self.fleet.targets)
            .map(|(m, t)| {
                let dtheta = (m.theta_rad - c.theta_rad).to_degrees();
                PairTruth {
                    dtheta_error_deg: wrap_deg(dtheta - t.dtheta_f_deg),
                    draan_deg: wrap_deg((m.raan_rad - c.raan_rad).to_degrees()),
                    draan_target_deg: (self.fleet.k4
                        * (t.dtheta_f_deg.to_radians() + std::f64::consts::TAU * t.l as f64))
                        .to_degrees(),
                    da_m: m.a_m - c.a_m,
                }
            })
            .collect();
        Ok(TwinSample {
            t_days,
            pairs,
            chief_altitude_km: (c.a_m - flight_dynamics::constants::R_EARTH_M) / 1e3,
        })
    }

    fn on_target(&self, s: &TwinSample) -> bool {
        s.pairs.iter().all(|p| {
            p.dtheta_error_deg.abs() < self.settings.dtheta_tolerance_deg
                && (p.draan_deg - p.draan_target_deg).abs() < self.settings.draan_tolerance_deg
        })
    }

    /// The simulated time flown [days].
    #[must_use]
    pub fn days_flown(&self) -> f64 {
        self.t_s / 86_400.0
    }

    /// Fly `days` more of operations (registering the fleet first if it is not yet), telling
    /// `progress` each day's truth; the report covers this run.
    pub async fn run(
        &mut self,
        ground: &dyn Ground,
        days: f64,
        progress: &mut (dyn FnMut(&TwinSample, &TwinReport) + Send),
    ) -> Result<TwinReport, TwinError> {
        let wall = Instant::now();
        let mut report = TwinReport {
            t_f_days: None,
            days: 0.0,
            samples: Vec::new(),
            tracking_posts: 0,
            uplinks: 0,
            events: Vec::new(),
            wall: WallTime::default(),
            approaches: Vec::new(),
        };
        ground.set_clock(&self.epoch_at(self.t_s));
        if self.formation_id.is_none() {
            self.register().await?;
            report.tracking_posts += 1;
        }
        let end_s = self.t_s + days * 86_400.0;
        let step = self.settings.step_s;
        let mut t = self.t_s;
        let start_s = t;
        while t < end_s - 1e-6 {
            let t_next = (t + step).min(end_s);
            // Fly.
            let clock = Instant::now();
            let mut sats = std::mem::take(&mut self.sats);
            let mut watch = self.watch.take();
            let near = watch.as_mut().map_or_else(Vec::new, |w| {
                let states: Vec<_> = sats.iter().map(|s| *s.state()).collect();
                w.screen(t, &states, t_next - t)
            });
            // Pairs near each other are sampled finely on a copy of the fleet, so that the truth
            // flies exactly as it does unwatched.
            let probe = (!near.is_empty()).then(|| sats.clone());
            let flown = tokio::task::spawn_blocking(move || {
                let r: Result<(), String> = sats
                    .iter_mut()
                    .try_for_each(|s| s.fly_to(t_next).map_err(|e| e.to_string()));
                let r = r.and_then(|()| match (probe, watch.as_mut()) {
                    (Some(mut probe), Some(w)) => {
                        let mut tk = t;
                        while tk < t_next - 1e-9 {
                            let dt = approach::SAMPLE_S.min(t_next - tk);
                            let states: Vec<_> = probe.iter().map(|s| *s.state()).collect();
                            w.observe(tk, dt, &states, &near);
                            tk += dt;
                            probe
                                .iter_mut()
                                .try_for_each(|s| s.fly_to(tk).map_err(|e| e.to_string()))?;
                        }
                        Ok(())
                    }
                    _ => Ok(()),
                });
                (sats, watch, r)
            })
            .await
            .map_err(|e| TwinError::Sky {
                t_days: t / 86_400.0,
                reason: e.to_string(),
            })?;
            self.sats = flown.0;
            self.watch = flown.1;
            flown.2.map_err(|reason| TwinError::Sky {
                t_days: t_next / 86_400.0,
                reason,
            })?;
            report.wall.propagation_s += clock.elapsed().as_secs_f64();
            t = t_next;
            self.t_s = t;
            ground.set_clock(&self.epoch_at(t));
            // Tracking.
            if t + 1e-6 >= self.next_tracking_s {
                self.next_tracking_s += self.settings.tracking_every_s;
                let d = t / 86_400.0;
                let dropped = self
                    .settings
                    .faults
                    .tracking_gaps_days
                    .iter()
                    .any(|(a, b)| *a <= d && d < *b);
                if dropped {
                    report
                        .events
                        .push(format!("{}: tracking pass missed (fault)", self.epoch_at(t)));
                } else {
                    let clock = Instant::now();
                    self.post_tracking(t).await?;
                    report.tracking_posts += 1;
                    report.wall.tracking_s += clock.elapsed().as_secs_f64();
                }
            }
            // The service's scheduler.
            let clock = Instant::now();
            ground.tick().await.map_err(TwinError::Scheduler)?;
            report.wall.scheduler_s += clock.elapsed().as_secs_f64();
            // The operator and the ground station.
            if t + 1e-6 >= self.next_operator_s {
                self.next_operator_s += self.settings.operator_every_s;
                let clock = Instant::now();
                report.uplinks += self.operate(t, &mut report.events).await?;
                report.wall.operations_s += clock.elapsed().as_secs_f64();
            }
            // The truth, once a day.
            if t + 1e-6 >= self.next_sample_s {
                self.next_sample_s += 86_400.0;
                let clock = Instant::now();
                let sample = self.measure(t)?;
                report.wall.measuring_s += clock.elapsed().as_secs_f64();
                if self.on_target(&sample) {
                    let since = *self.settled_since_days.get_or_insert(sample.t_days);
                    if sample.t_days - since >= self.settings.settle_days - 1e-9 {
                        report.t_f_days = Some(since);
                    }
                } else {
                    self.settled_since_days = None;
                    report.t_f_days = None;
                }
                report.days = t / 86_400.0;
                report.samples.push(sample);
                if let Some(last) = report.samples.last() {
                    progress(last, &report);
                }
                if report.settled() && self.settings.stop_when_settled {
                    break;
                }
            }
            // Keep to the chosen speed.
            if let Some(speed) = self.settings.speed {
                let due = Duration::from_secs_f64((t - start_s) / speed.max(1e-9));
                let elapsed = wall.elapsed();
                if due > elapsed {
                    let clock = Instant::now();
                    tokio::time::sleep(due - elapsed).await;
                    report.wall.waiting_s += clock.elapsed().as_secs_f64();
                }
            }
        }
        report.days = t / 86_400.0;
        report.approaches = self.watch.as_ref().map_or_else(Vec::new, |w| w.pairs().to_vec());
        report.wall.total_s = wall.elapsed().as_secs_f64();
        Ok(report)
    }
}

fn id_of(v: &Value) -> Result<i64, TwinError> {
    v.get("id")
        .and_then(Value::as_i64)
        .ok_or_else(|| TwinError::Answer(format!("no id in {v}")))
}

fn epoch_field(v: &Value, name: &str) -> Result<Epoch, TwinError> {
    v.get(name)
        .and_then(Value::as_str)
        .and_then(|s| Epoch::parse(s).ok())
        .ok_or_else(|| TwinError::Answer(format!("no {name} instant in the answer")))
}
