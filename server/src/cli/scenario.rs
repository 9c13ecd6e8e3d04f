//! Scenario files: the TOML an analyst writes, parsed and validated into a planning request.

use serde::Deserialize;
use std::f64::consts::TAU;
use thiserror::Error;

use std::sync::Arc;

use flight_dynamics::Atmosphere;
use flight_dynamics::atmosphere::HarrisPriester;
use flight_dynamics::integrator::IntegratorSettings;
use flight_dynamics::planner::{PlanRequest, RelativeState, Target, TimeGrid};
use flight_dynamics::propagator::DensityScale;
use flight_dynamics::simulation::{MeasurementNoise, SettleCriteria, SimulationConfig, deployment};
use flight_dynamics::time::Epoch;
use flight_dynamics::{ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft};

use crate::model::formation::PlanObjective;

/// A scenario as written in TOML (km and degrees, as analysts write them).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Scenario name.
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: Option<String>,
    /// Reference orbit.
    pub orbit: OrbitSection,
    /// Spacecraft (all satellites alike).
    pub spacecraft: SpacecraftSection,
    /// Planner settings.
    pub planner: PlannerSection,
    /// Satellites; the first is the chief.
    pub satellites: Vec<SatelliteSection>,
    /// Closed-loop simulation settings (`simulate`); `plan` ignores them so one file serves both.
    #[serde(default)]
    pub simulation: Option<SimulationSection>,
}

/// `[orbit]`
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OrbitSection {
    /// Altitude above the equatorial radius [km].
    pub altitude_km: f64,
    /// Inclination [deg].
    pub inclination_deg: f64,
}

/// `[spacecraft]`
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpacecraftSection {
    /// Mass [kg].
    pub mass_kg: f64,
    /// Drag coefficient.
    pub drag_coefficient: f64,
    /// High-drag area [m²].
    pub area_high_m2: f64,
    /// Lowest drag ratio.
    pub u_min: f64,
    /// Highest drag ratio.
    pub u_max: f64,
}

/// `[planner]`
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlannerSection {
    /// Nodes N of the horizon (N − 1 one-orbit steps).
    pub horizon_orbits: i64,
    /// Lower Δa bound [km].
    pub da_min_km: f64,
    /// Upper Δa bound [km].
    pub da_max_km: f64,
    /// Weight of the Δθ tracking cost.
    #[serde(default = "one")]
    pub w_theta: f64,
    /// What `plan` minimizes: "l1" (the paper's cost) or "min_time".
    #[serde(default)]
    pub objective: PlanObjective,
    /// Closest approach wanted between any two satellites [km]; closer ones are flagged.
    #[serde(default = "one")]
    pub min_separation_km: f64,
    /// Hold pairs at least `min_separation_km` apart (or refuse the plan).
    #[serde(default = "yes")]
    pub keep_apart: bool,
    /// Lowest mean altitude any satellite may reach during the plan [km] (none by default).
    #[serde(default)]
    pub altitude_floor_km: Option<f64>,
}

fn yes() -> bool {
    true
}

fn one() -> f64 {
    1.0
}

/// `[simulation]`
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSection {
    /// Re-plan cadence [orbits].
    pub replan_every_orbits: i64,
    /// Initial osculating eccentricity shared by all satellites.
    #[serde(default)]
    pub eccentricity: f64,
    /// Re-plan time grid: "graded" (default) or "uniform" (the canonical LP at every re-plan).
    #[serde(default)]
    pub grid: Option<String>,
    /// Start each re-plan from the previous one's solver point (default true).
    #[serde(default)]
    pub warm_start: Option<bool>,
    /// True density / model density (constant, or the mean of a sinusoid).
    #[serde(default)]
    pub density_scale: Option<f64>,
    /// Amplitude of a sinusoidal density scale (true / model), 0 for constant.
    #[serde(default)]
    pub density_scale_amplitude: Option<f64>,
    /// Period of the sinusoidal density scale [days].
    #[serde(default)]
    pub density_scale_period_days: Option<f64>,
    /// Atmosphere of the truth and the controller: "vallado" (default) or "harris-priester".
    #[serde(default)]
    pub atmosphere: Option<String>,
    /// Deployment epoch, ISO 8601 UTC (for the Sun in Harris–Priester). Default 2025-01-01T00:00:00Z.
    #[serde(default)]
    pub start_utc: Option<String>,
    /// 1-σ GPS-like position noise per axis [m].
    #[serde(default)]
    pub position_noise_m: Option<f64>,
    /// 1-σ velocity noise per axis [m/s].
    #[serde(default)]
    pub velocity_noise_m_s: Option<f64>,
    /// Noise seed.
    #[serde(default)]
    pub seed: Option<u64>,
    /// Deployment dispersion: 1-σ velocity per axis [m/s] for every satellite but the chief.
    #[serde(default)]
    pub dispersion_m_s: Option<f64>,
    /// Settling: |Δa| tolerance [m].
    #[serde(default)]
    pub settle_da_m: Option<f64>,
    /// Settling: |Δθ − Δθ*| tolerance [deg].
    #[serde(default)]
    pub settle_dtheta_deg: Option<f64>,
    /// Settling window [orbits].
    #[serde(default)]
    pub settle_window_orbits: Option<i64>,
    /// Orbits flown past the window before giving up.
    #[serde(default)]
    pub overrun_orbits: Option<i64>,
}

/// `[[satellites]]`
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SatelliteSection {
    /// Name.
    pub name: String,
    /// Final relative argument of latitude [deg].
    #[serde(default)]
    pub dtheta_f_deg: Option<f64>,
    /// Final relative argument of latitude [revolutions].
    #[serde(default)]
    pub dtheta_f_rev: Option<f64>,
    /// Whole relative revolutions ℓ (an integer; read as a number so that 2.5 gets a clear error).
    #[serde(default)]
    pub l: Option<f64>,
    /// Where a member starts relative to the chief, for a staggered release (default 0): Δθ
    /// along the track [deg], ...
    #[serde(default)]
    pub initial_dtheta_deg: Option<f64>,
    /// ... Δa [km], ...
    #[serde(default)]
    pub initial_da_km: Option<f64>,
    /// ... and ΔΩ [deg].
    #[serde(default)]
    pub initial_draan_deg: Option<f64>,
}

/// A scenario that cannot be used; the message names the field.
#[derive(Debug, Error)]
pub enum ScenarioError {
    /// TOML syntax or a missing / mistyped key.
    #[error("{0}")]
    Toml(#[from] toml::de::Error),
    /// A field with an invalid value.
    #[error("{field}: {reason}")]
    Field {
        /// Dotted path of the field.
        field: String,
        /// What is wrong.
        reason: String,
    },
}

fn positive_or(name: &'static str, v: Option<f64>, default: f64) -> Result<f64, ScenarioError> {
    let v = v.unwrap_or(default);
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(field(name, format!("must be a positive number, got {v}")))
    }
}

fn field(field: impl Into<String>, reason: impl Into<String>) -> ScenarioError {
    ScenarioError::Field {
        field: field.into(),
        reason: reason.into(),
    }
}

/// A scenario turned into the library's types.
#[derive(Debug, Clone)]
pub struct ValidScenario {
    /// Satellite names, chief first.
    pub names: Vec<String>,
    /// Scenario name.
    pub name: String,
    /// The planning request.
    pub request: PlanRequest,
    /// The spacecraft.
    pub spacecraft: Spacecraft,
    /// What `plan` minimizes.
    pub objective: PlanObjective,
    /// Closest approach wanted between any two satellites [m].
    pub min_separation_m: f64,
    /// Hold pairs that far apart.
    pub keep_apart: bool,
    /// Lowest mean altitude any satellite may reach [m].
    pub altitude_floor_m: Option<f64>,
}

/// The longest horizon a scenario may ask for: 100,000 orbits is 17 years at 90 minutes an orbit,
/// twenty times the paper's longest maneuver (5,000 orbits) and past a drag-controlled mission's
/// life, while the LP's memory grows with it (100 satellites × 1500 orbits take 1.5 GB): a typo
/// is refused here rather than found by the allocator.
const MAX_HORIZON_ORBITS: i64 = 100_000;

impl Scenario {
    /// Parse TOML text.
    pub fn from_toml(text: &str) -> Result<Self, ScenarioError> {
        Ok(toml::from_str(text)?)
    }

    /// Validate into a planning request (linearized about the reference orbit with the Vallado
    /// exponential atmosphere).
    pub fn validate(&self) -> Result<ValidScenario, ScenarioError> {
        let o = &self.orbit;
        if let Some(why) = flight_dynamics::atmosphere::outside_planning_range(o.altitude_km * 1e3) {
            return Err(field("orbit.altitude_km", why));
        }
        let orbit = ReferenceOrbit::from_altitude(o.altitude_km * 1e3, o.inclination_deg.to_radians())
            .map_err(|e| field("orbit", e.to_string()))?;
        let s = &self.spacecraft;
        let spacecraft = Spacecraft::new(s.mass_kg, s.drag_coefficient, s.area_high_m2, s.u_min, s.u_max)
            .map_err(|e| field("spacecraft", e.to_string()))?;
        let coefficients = LinearCoefficients::new(&orbit, &spacecraft, &ExponentialAtmosphere::vallado())
            .map_err(|e| field("orbit.altitude_km", e.to_string()))?;
        let p = &self.planner;
        if !(2..=MAX_HORIZON_ORBITS).contains(&p.horizon_orbits) {
            return Err(field(
                "planner.horizon_orbits",
                format!(
                    "must be an integer in 2..={MAX_HORIZON_ORBITS}, got {}",
                    p.horizon_orbits
                ),
            ));
        }
        // The planner's bounds (Δa around the chief, a positive weight), refused here with the
        // field named rather than after the scenario was accepted.
        if !((p.da_min_km * 1e3).is_finite() && p.da_min_km <= 0.0) {
            return Err(field(
                "planner.da_min_km",
                format!("must be a finite number ≤ 0, got {}", p.da_min_km),
            ));
        }
        if !((p.da_max_km * 1e3).is_finite() && p.da_max_km >= 0.0) {
            return Err(field(
                "planner.da_max_km",
                format!("must be a finite number ≥ 0, got {}", p.da_max_km),
            ));
        }
        if p.da_min_km >= p.da_max_km {
            return Err(field(
                "planner.da_max_km",
                format!("must be above da_min_km ({}), got {}", p.da_min_km, p.da_max_km),
            ));
        }
        if !(p.min_separation_km.is_finite() && (0.0..=1000.0).contains(&p.min_separation_km)) {
            return Err(field(
                "planner.min_separation_km",
                format!("must be between 0 and 1000 km, got {}", p.min_separation_km),
            ));
        }
        if !(p.w_theta.is_finite() && p.w_theta > 0.0) {
            return Err(field(
                "planner.w_theta",
                format!("must be a positive finite number, got {}", p.w_theta),
            ));
        }
        if self.satellites.len() < 2 {
            return Err(field(
                "satellites",
                format!(
                    "a formation needs at least 2 satellites (a chief and a member), got {}",
                    self.satellites.len()
                ),
            ));
        }
        let mut names = Vec::with_capacity(self.satellites.len());
        let mut targets = Vec::new();
        let mut initial = Vec::new();
        for (i, sat) in self.satellites.iter().enumerate() {
            let at = format!("satellites[{}]", i + 1);
            if sat.name.trim().is_empty() {
                return Err(field(format!("{at}.name"), "must not be empty"));
            }
            if names.contains(&sat.name) {
                return Err(field(
                    format!("{at}.name"),
                    format!("duplicate satellite name {:?}", sat.name),
                ));
            }
            names.push(sat.name.clone());
            if i == 0 {
                if sat.dtheta_f_deg.is_some() || sat.dtheta_f_rev.is_some() || sat.l.is_some() {
                    return Err(field(
                        at,
                        "the first satellite is the chief and takes no target (dtheta_f_*, l)",
                    ));
                }
                if sat.initial_dtheta_deg.is_some()
                    || sat.initial_da_km.is_some()
                    || sat.initial_draan_deg.is_some()
                {
                    return Err(field(
                        at,
                        "the first satellite is the chief, the reference of every initial_* offset, and takes none",
                    ));
                }
                continue;
            }
            let offset = |name: &str, v: Option<f64>, lo: f64, hi: f64| match v {
                Some(x) if !(x.is_finite() && (lo..=hi).contains(&x)) => Err(field(
                    format!("{at}.{name}"),
                    format!("must be a finite number within [{lo}, {hi}], got {x}"),
                )),
                v => Ok(v.unwrap_or(0.0)),
            };
            initial.push(RelativeState {
                dtheta_rad: offset("initial_dtheta_deg", sat.initial_dtheta_deg, -180.0, 180.0)?.to_radians(),
                // Within the planner's Δa bounds, which hold at every node.
                da_m: offset("initial_da_km", sat.initial_da_km, p.da_min_km, p.da_max_km)? * 1e3,
                draan_rad: offset("initial_draan_deg", sat.initial_draan_deg, -180.0, 180.0)?.to_radians(),
                // A scenario deploys every satellite on one eccentricity vector.
                de_m: [0.0, 0.0],
                e_m: None,
                // And in one plane: the inclination is the scenario's.
                di_rad: 0.0,
            });
            let dtheta_f_rad = match (sat.dtheta_f_deg, sat.dtheta_f_rev) {
                (Some(_), Some(_)) => {
                    return Err(field(
                        format!("{at}.dtheta_f_deg"),
                        "give dtheta_f_deg or dtheta_f_rev, not both",
                    ));
                }
                (Some(d), None) => d.to_radians(),
                (None, Some(r)) => r * TAU,
                (None, None) => 0.0,
            };
            if !dtheta_f_rad.is_finite() {
                return Err(field(format!("{at}.dtheta_f_deg"), "must be a finite number"));
            }
            let l = sat.l.unwrap_or(0.0);
            if !(l.is_finite() && l.fract() == 0.0 && l.abs() <= 1e6) {
                return Err(field(
                    format!("{at}.l"),
                    format!("must be an integer (whole relative revolutions), got {l}"),
                ));
            }
            targets.push(Target {
                dtheta_f_rad,
                l: l as i64,
            });
        }
        let n = names.len();
        let request = PlanRequest {
            orbit,
            coefficients,
            n_satellites: n,
            u_min: s.u_min,
            u_max: s.u_max,
            da_min_m: p.da_min_km * 1e3,
            da_max_m: p.da_max_km * 1e3,
            horizon_orbits: p.horizon_orbits as usize,
            w_theta: p.w_theta,
            targets,
            initial,
        };
        Ok(ValidScenario {
            name: self.name.clone(),
            names,
            request,
            spacecraft,
            objective: p.objective,
            min_separation_m: p.min_separation_km * 1e3,
            keep_apart: p.keep_apart,
            altitude_floor_m: match p.altitude_floor_km {
                Some(f) if !(f.is_finite() && (150.0..o.altitude_km).contains(&f)) => {
                    return Err(field(
                        "planner.altitude_floor_km",
                        format!(
                            "must lie between 150 km and the orbit's altitude ({} km), got {f}",
                            o.altitude_km
                        ),
                    ));
                }
                f => f.map(|f| f * 1e3),
            },
        })
    }

    /// Validate the scenario and its `[simulation]` table into a closed-loop configuration.
    pub fn simulation_config(&self) -> Result<(ValidScenario, SimulationConfig), ScenarioError> {
        let valid = self.validate()?;
        let sim = self
            .simulation
            .as_ref()
            .ok_or_else(|| field("simulation", "the scenario has no [simulation] table"))?;
        if valid.objective != PlanObjective::L1 {
            return Err(field(
                "planner.objective",
                format!(
                    "the closed loop re-plans with the paper's cost only: use \"l1\", got \"{}\"",
                    valid.objective
                ),
            ));
        }
        if sim.replan_every_orbits < 1 {
            return Err(field(
                "simulation.replan_every_orbits",
                format!("must be an integer ≥ 1, got {}", sim.replan_every_orbits),
            ));
        }
        if !(sim.eccentricity.is_finite() && (0.0..0.1).contains(&sim.eccentricity)) {
            return Err(field(
                "simulation.eccentricity",
                format!("must be within [0, 0.1), got {}", sim.eccentricity),
            ));
        }
        let time_grid = match sim.grid.as_deref().unwrap_or("graded") {
            "graded" => TimeGrid::Graded {
                fine_orbits: 24,
                block_steps: 8,
                max_step_orbits: 32,
            },
            "uniform" => TimeGrid::Uniform,
            other => {
                return Err(field(
                    "simulation.grid",
                    format!("must be \"graded\" or \"uniform\", got {other:?}"),
                ));
            }
        };
        let scale = sim.density_scale.unwrap_or(1.0);
        if !(scale.is_finite() && scale > 0.0) {
            return Err(field(
                "simulation.density_scale",
                format!("must be a positive number, got {scale}"),
            ));
        }
        let amplitude = sim.density_scale_amplitude.unwrap_or(0.0);
        if !(amplitude.is_finite() && amplitude >= 0.0 && amplitude < scale) {
            return Err(field(
                "simulation.density_scale_amplitude",
                format!("must be within [0, density_scale), got {amplitude}"),
            ));
        }
        let density_scale = if amplitude > 0.0 {
            let period_days = sim.density_scale_period_days.unwrap_or(27.0);
            if !(period_days.is_finite() && period_days > 0.0) {
                return Err(field(
                    "simulation.density_scale_period_days",
                    format!("must be positive, got {period_days}"),
                ));
            }
            DensityScale::Sinusoidal {
                mean: scale,
                amplitude,
                period_s: period_days * 86_400.0,
                phase_rad: 0.0,
            }
        } else {
            DensityScale::Constant(scale)
        };
        let atmosphere: Arc<dyn Atmosphere> = match sim.atmosphere.as_deref().unwrap_or("vallado") {
            "vallado" => Arc::new(ExponentialAtmosphere::vallado()),
            "harris-priester" => Arc::new(HarrisPriester::for_inclination(
                valid.request.orbit.inclination_rad(),
            )),
            other => {
                return Err(field(
                    "simulation.atmosphere",
                    format!("must be \"vallado\" or \"harris-priester\", got {other:?}"),
                ));
            }
        };
        let epoch = Epoch::parse(sim.start_utc.as_deref().unwrap_or("2025-01-01T00:00:00Z"))
            .map_err(|e| field("simulation.start_utc", e.to_string()))?;
        let nonneg = |name: &'static str, v: Option<f64>| -> Result<f64, ScenarioError> {
            let v = v.unwrap_or(0.0);
            if v.is_finite() && v >= 0.0 {
                Ok(v)
            } else {
                Err(field(name, format!("must be ≥ 0, got {v}")))
            }
        };
        let pos = nonneg("simulation.position_noise_m", sim.position_noise_m)?;
        let vel = nonneg("simulation.velocity_noise_m_s", sim.velocity_noise_m_s)?;
        let dispersion = nonneg("simulation.dispersion_m_s", sim.dispersion_m_s)?;
        let noise = (pos > 0.0 || vel > 0.0).then_some(MeasurementNoise {
            position_sigma_m: pos,
            velocity_sigma_m_s: vel,
            seed: sim.seed.unwrap_or(1),
        });
        let defaults = SettleCriteria::default();
        let window = sim.settle_window_orbits.unwrap_or(defaults.window_orbits as i64);
        if window < 1 {
            return Err(field(
                "simulation.settle_window_orbits",
                format!("must be ≥ 1, got {window}"),
            ));
        }
        let settle = SettleCriteria {
            da_tolerance_m: positive_or("simulation.settle_da_m", sim.settle_da_m, defaults.da_tolerance_m)?,
            dtheta_tolerance_rad: positive_or(
                "simulation.settle_dtheta_deg",
                sim.settle_dtheta_deg,
                defaults.dtheta_tolerance_rad.to_degrees(),
            )?
            .to_radians(),
            window_orbits: window as usize,
        };
        let overrun = sim
            .overrun_orbits
            .unwrap_or(valid.request.horizon_orbits as i64 / 2);
        if overrun < 0 {
            return Err(field(
                "simulation.overrun_orbits",
                format!("must be ≥ 0, got {overrun}"),
            ));
        }
        let r = &valid.request;
        let cfg = SimulationConfig {
            initial: deployment(r.orbit.altitude_m(), sim.eccentricity, r.orbit.inclination_rad()),
            spacecraft: valid.spacecraft,
            targets: r.targets.clone(),
            da_min_m: r.da_min_m,
            da_max_m: r.da_max_m,
            w_theta: r.w_theta,
            horizon_orbits: r.horizon_orbits,
            replan_every_orbits: sim.replan_every_orbits as usize,
            time_grid,
            warm_start: sim.warm_start.unwrap_or(true),
            atmosphere,
            epoch,
            density_scale,
            noise,
            dispersion: (dispersion > 0.0).then_some((dispersion, sim.seed.unwrap_or(1))),
            offsets: r.initial.clone(),
            area_scales: Vec::new(),
            missed_uplinks: None,
            estimate_drag: None,
            assign_slots: false,
            altitude_floor_m: valid.altitude_floor_m,
            min_separation_m: valid.min_separation_m,
            // The closed loop keeps nobody apart unless asked (`simulate --keep-apart`).
            keep_apart: false,
            settle,
            overrun_orbits: overrun as usize,
            integrator: IntegratorSettings {
                rel_tol: 1e-10,
                abs_tol_m: 1e-3,
                ..IntegratorSettings::default()
            },
        };
        Ok((valid, cfg))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = r#"
name = "t"
[orbit]
altitude_km = 440.0
inclination_deg = 51.5
[spacecraft]
mass_kg = 1.5
drag_coefficient = 2.2
area_high_m2 = 0.075
u_min = 0.2
u_max = 1.0
[planner]
horizon_orbits = 1500
da_min_km = -10.0
da_max_km = 10.0
[[satellites]]
name = "sat-1"
[[satellites]]
name = "sat-2"
dtheta_f_deg = 0.0
l = 2
"#;

    #[test]
    fn a_valid_scenario_becomes_a_request() {
        let v = Scenario::from_toml(BASE).unwrap().validate().unwrap();
        assert_eq!(v.names, ["sat-1", "sat-2"]);
        assert_eq!(v.request.targets[0].l, 2);
        assert!((v.request.w_theta - 1.0).abs() < f64::EPSILON);
    }

    #[test]
    fn a_horizon_past_any_mission_names_the_field() {
        let e = Scenario::from_toml(&BASE.replace("horizon_orbits = 1500", "horizon_orbits = 1000000000"))
            .unwrap()
            .validate()
            .unwrap_err();
        assert!(e.to_string().contains("planner.horizon_orbits"), "{e}");
    }

    #[test]
    fn a_non_integer_l_names_the_field() {
        let e = Scenario::from_toml(&BASE.replace("l = 2", "l = 2.5"))
            .unwrap()
            .validate()
            .unwrap_err();
        assert!(e.to_string().contains("satellites[2].l"), "{e}");
    }

    #[test]
    fn an_unknown_key_is_refused_with_its_name() {
        let e = Scenario::from_toml(
            &BASE
                .replace("w_theta", "x")
                .replace("da_max_km = 10.0", "da_max_km = 10.0\nhorizon = 3"),
        )
        .unwrap_err();
        assert!(e.to_string().contains("horizon"), "{e}");
    }

    #[test]
    fn a_missing_key_is_named() {
        let e = Scenario::from_toml(&BASE.replace("mass_kg = 1.5\n", "")).unwrap_err();
        assert!(e.to_string().contains("mass_kg"), "{e}");
    }
}
