//! What every upload format's entry point must do with any input, asserted (a failed assertion is
//! a crash to the fuzzer, a failed test in `server/tests/fuzz_corpus.rs`, which includes this
//! file):
//!
//! - it returns, whatever the bytes (no panic, no overflow, no stack exhaustion);
//! - every record it accepts says something physically possible, checked here from the physics
//!   itself, not from the parser's output: finite numbers, a bound orbit whose osculating radius
//!   lies between the lowest perigee (100 km) and the highest osculating apogee (2000 km), mean
//!   elements with 0 ≤ e < 1, 0 ≤ i ≤ π and an orbit inside 100–1000 km, an epoch between
//!   Sputnik 1 and a day after the service clock, text without control characters;
//! - an accepted record is re-checkable: held to the same checks again, it passes again;
//! - every refusal says where and why: a non-empty message, a line inside the text (for the
//!   line-based formats), a field name that is a name;
//! - a scenario it accepts is one the planner can take: finite, positive physical parameters,
//!   Δa bounds around 0, a positive finite weight, finite targets, unique non-empty names.
//!
//! Inputs that are not UTF-8 are read lossily (the bytes a fuzzer makes are mostly not), so that
//! the parsers still see the rest of the text.

use std::f64::consts::PI;

use dragfleet::cli::{Scenario, ScenarioError, ValidScenario};
use dragfleet::ingest::{BodyFormat, ParsedRecord, RecordError, check_record, read_checked};
use dragfleet::model::Epoch;
use flight_dynamics::constants::{MU_EARTH_M3_S2, R_EARTH_M};
use flight_dynamics::mean_elements::MeanElements;
use flight_dynamics::simulation::SimulationConfig;

/// One fuzz target: an upload format, or the scenario TOML.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// TLE / 3LE text.
    Tle,
    /// OMM in JSON.
    OmmJson,
    /// OMM in KVN.
    OmmKvn,
    /// OMM in XML.
    OmmXml,
    /// OEM 2.0 in KVN.
    Oem,
    /// The GPS state-vector JSON.
    Gps,
    /// A scenario file (`scenarios/*.toml`).
    Scenario,
}

impl Target {
    /// Every target.
    pub const ALL: [Self; 7] = [
        Self::Tle,
        Self::OmmJson,
        Self::OmmKvn,
        Self::OmmXml,
        Self::Oem,
        Self::Gps,
        Self::Scenario,
    ];

    /// The target's name: its binary, and its folder under `fuzz/corpus/` and `fuzz/regressions/`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Tle => "tle",
            Self::OmmJson => "omm_json",
            Self::OmmKvn => "omm_kvn",
            Self::OmmXml => "omm_xml",
            Self::Oem => "oem",
            Self::Gps => "gps",
            Self::Scenario => "scenario",
        }
    }

    fn format(self) -> Option<BodyFormat> {
        match self {
            Self::Tle => Some(BodyFormat::Tle),
            Self::OmmJson => Some(BodyFormat::OmmJson),
            Self::OmmKvn => Some(BodyFormat::OmmKvn),
            Self::OmmXml => Some(BodyFormat::OmmXml),
            Self::Oem => Some(BodyFormat::Oem),
            Self::Gps => Some(BodyFormat::Gps),
            Self::Scenario => None,
        }
    }
}

/// The service clock the targets judge epochs by: 2030-01-01T00:00:00Z, fixed so that a run is
/// reproducible and the samples (2008–2026) are not refused as ahead of it.
#[must_use]
pub fn service_clock() -> Epoch {
    Epoch::from_unix_us(1_893_456_000_000_000)
}

/// Feed `data` to `target`'s entry point and assert the properties (module docs); the number of
/// records (or scenarios) it accepted.
pub fn check(target: Target, data: &[u8]) -> usize {
    let text = String::from_utf8_lossy(data);
    match target.format() {
        Some(format) => check_upload(format, &text),
        None => check_scenario(&text),
    }
}

fn check_upload(format: BodyFormat, text: &str) -> usize {
    let now = service_clock();
    let lines = text.bytes().filter(|&b| b == b'\n').count() + 1;
    let line_based = !matches!(format, BodyFormat::OmmJson | BodyFormat::Gps);
    let mut n = 0;
    for result in read_checked(format, text, now) {
        match result {
            Ok((p, m)) => {
                accepted(&p, &m, now);
                n += 1;
            }
            Err(e) => refused(&e, line_based.then_some(lines)),
        }
    }
    n
}

fn accepted(p: &ParsedRecord, m: &MeanElements, now: Epoch) {
    let (r, v) = (p.state.r_m, p.state.v_m_s);
    assert!(
        r.iter().chain(v.iter()).all(|x| x.is_finite()),
        "accepted a state that is not finite: {p:?}"
    );
    let (rn, vn) = (r.norm(), v.norm());
    assert!(
        (R_EARTH_M + 100e3 - 1.0..=R_EARTH_M + 2000e3 + 1.0).contains(&rn),
        "accepted a state {:.0} km from the Earth's centre, outside any orbit between a 100 km perigee and a 2000 km apogee: {p:?}",
        rn / 1e3
    );
    assert!(
        vn * vn / 2.0 - MU_EARTH_M3_S2 / rn < 0.0,
        "accepted a state at or above the escape speed: {p:?}"
    );
    let all = [m.a_m, m.e, m.i_rad, m.raan_rad, m.theta_rad];
    assert!(
        all.iter().all(|x| x.is_finite()) && m.argp_rad.is_none_or(f64::is_finite),
        "accepted mean elements that are not finite: {m:?}"
    );
    assert!(
        (0.0..1.0).contains(&m.e),
        "accepted a mean eccentricity of {}",
        m.e
    );
    assert!(
        (0.0..=PI).contains(&m.i_rad),
        "accepted a mean inclination of {} rad",
        m.i_rad
    );
    let (perigee, apogee) = (m.a_m * (1.0 - m.e) - R_EARTH_M, m.a_m * (1.0 + m.e) - R_EARTH_M);
    assert!(
        perigee >= 100e3 - 1.0 && apogee <= 1000e3 + 1.0,
        "accepted a mean orbit spanning {:.0}–{:.0} km altitude",
        perigee / 1e3,
        apogee / 1e3
    );
    let sputnik = Epoch::from_unix_us(-386_310_686_000_000);
    assert!(
        p.epoch >= sputnik && p.epoch.seconds_since(&now) <= 86_400.0,
        "accepted an epoch {} before Sputnik 1 or more than a day after the clock {now}",
        p.epoch
    );
    if let Some(name) = &p.name {
        assert!(
            !name.chars().any(char::is_control),
            "accepted a name with a control character: {name:?}"
        );
    }
    assert!(
        !p.raw
            .chars()
            .any(|c| c.is_control() && !matches!(c, '\n' | '\r' | '\t')),
        "accepted a record with a control character: {:?}",
        p.raw
    );
    assert!(
        check_record(p.clone(), now).is_ok(),
        "an accepted record fails the same checks when held to them again: {p:?}"
    );
}

fn refused(e: &RecordError, lines: Option<usize>) {
    assert!(!e.message.trim().is_empty(), "a refusal without a message: {e:?}");
    assert!(e.line >= 1, "a refusal at line 0: {e:?}");
    if let Some(lines) = lines {
        assert!(
            e.line <= lines,
            "a refusal at line {} of a {lines}-line text: {e:?}",
            e.line
        );
    }
    if let Some(field) = &e.field {
        assert!(is_name(field), "a refusal naming the field {field:?}: {e:?}");
    }
}

/// A field name: non-empty, letters, digits, `_`, `.`, `[`, `]`.
fn is_name(s: &str) -> bool {
    !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '[' | ']'))
}

fn check_scenario(text: &str) -> usize {
    let scenario = match Scenario::from_toml(text) {
        Ok(s) => s,
        Err(e) => {
            scenario_refused(&e);
            return 0;
        }
    };
    let mut n = 0;
    match scenario.validate() {
        Ok(v) => {
            plannable(&v);
            n += 1;
        }
        Err(e) => scenario_refused(&e),
    }
    match scenario.simulation_config() {
        Ok((v, cfg)) => {
            plannable(&v);
            simulable(&cfg);
        }
        Err(e) => scenario_refused(&e),
    }
    n
}

fn scenario_refused(e: &ScenarioError) {
    assert!(
        !e.to_string().trim().is_empty(),
        "a scenario refused without a message: {e:?}"
    );
    if let ScenarioError::Field { field, reason } = e {
        assert!(is_name(field), "a scenario refusal naming the field {field:?}");
        assert!(
            !reason.trim().is_empty(),
            "a scenario refusal without a reason: {e:?}"
        );
    }
}

fn positive(x: f64) -> bool {
    x.is_finite() && x > 0.0
}

fn plannable(v: &ValidScenario) {
    let r = &v.request;
    let s = &v.spacecraft;
    assert!(
        [
            s.mass_kg(),
            s.drag_coefficient(),
            s.area_high_m2(),
            s.u_min(),
            s.u_max()
        ]
        .into_iter()
        .all(positive)
            && s.u_min() < s.u_max(),
        "accepted a spacecraft that is not physical: {s:?}"
    );
    assert!(
        positive(r.u_min) && positive(r.u_max) && r.u_min < r.u_max,
        "accepted drag ratios {}..{}",
        r.u_min,
        r.u_max
    );
    let alt = r.orbit.altitude_m();
    assert!(
        alt.is_finite() && (100e3..=1000e3).contains(&alt),
        "accepted an orbit at {alt} m altitude, outside the drag model's range"
    );
    assert!(
        r.orbit.inclination_rad().is_finite(),
        "accepted an inclination that is not finite"
    );
    assert!(
        r.da_min_m.is_finite()
            && r.da_max_m.is_finite()
            && r.da_min_m <= 0.0
            && r.da_max_m >= 0.0
            && r.da_min_m < r.da_max_m,
        "accepted Δa bounds {}..{} m that do not surround 0",
        r.da_min_m,
        r.da_max_m
    );
    assert!(positive(r.w_theta), "accepted a Δθ weight of {}", r.w_theta);
    assert!(
        r.horizon_orbits >= 2,
        "accepted a horizon of {} nodes",
        r.horizon_orbits
    );
    assert!(
        r.n_satellites >= 2 && r.n_satellites == v.names.len() && r.targets.len() == r.n_satellites - 1,
        "accepted a formation of {} satellites with {} names and {} targets",
        r.n_satellites,
        v.names.len(),
        r.targets.len()
    );
    assert!(
        r.targets.iter().all(|t| t.dtheta_f_rad.is_finite()),
        "accepted a target that is not finite: {:?}",
        r.targets
    );
    for (i, n) in v.names.iter().enumerate() {
        assert!(!n.trim().is_empty(), "accepted an empty satellite name");
        assert!(
            !v.names[..i].contains(n),
            "accepted the satellite name {n:?} twice"
        );
    }
}

fn simulable(cfg: &SimulationConfig) {
    let k = &cfg.initial;
    assert!(
        [k.a_m, k.e, k.i_rad, k.raan_rad, k.argp_rad, k.true_anomaly_rad]
            .iter()
            .all(|x| x.is_finite())
            && (0.0..1.0).contains(&k.e),
        "accepted an initial orbit that is not finite: {k:?}"
    );
    assert!(
        cfg.replan_every_orbits >= 1,
        "accepted a re-plan cadence of 0 orbits"
    );
    assert!(
        positive(cfg.settle.da_tolerance_m)
            && positive(cfg.settle.dtheta_tolerance_rad)
            && cfg.settle.window_orbits >= 1,
        "accepted settling criteria that are not positive: {:?}",
        cfg.settle
    );
}
