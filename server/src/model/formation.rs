//! Formations: a chief, members with their targets (Δθ_f, ℓ), the planner's bounds, the cadences
//! of the scheduled jobs and where HIGH_DRAG windows go. [`FormationSpec`] is the one definition of
//! these fields: clients write it (with members as [`MemberInput`]), storage keeps it (members
//! resolved to [`MemberTarget`]), views show it (members with their targets spelt out).

use serde::{Deserialize, Serialize};

use flight_dynamics::propagator::AttitudeMode;
use flight_dynamics::timeline::Placement;

use super::Invalid;
use super::cadence::{Cadence, TimeOfDay, Weekday};

/// The widest Δa bound [km]: the planning altitude range, 150–1000 km, is 850 km wide.
pub const DA_LIMIT_KM: f64 = 850.0;

/// Where HIGH_DRAG windows go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlacementMode {
    /// Only in eclipse (the ORBCOMM practice, for power), centred on the shadow.
    EclipseOnly,
    /// Centred on an argument of latitude (`placement_center_deg`; 180: the descending node).
    ArgumentOfLatitude,
}

super::named_enum!(PlacementMode {
    EclipseOnly => "eclipse_only",
    ArgumentOfLatitude => "argument_of_latitude",
});

/// What the formation's plans minimize.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlanObjective {
    /// The paper's L1 cost, w_θ Σ |Δθ − Δθ*| + Σ u.
    #[default]
    L1,
    /// The earliest arrival the LP allows, then the least drag that arrives then.
    MinTime,
}

super::named_enum!(PlanObjective {
    L1 => "l1",
    MinTime => "min_time",
});

impl PlanObjective {
    /// The planner's objective.
    #[must_use]
    pub fn planner(self) -> flight_dynamics::planner::Objective {
        match self {
            Self::L1 => flight_dynamics::planner::Objective::L1,
            Self::MinTime => flight_dynamics::planner::Objective::MinTime,
        }
    }
}

/// A formation's fields, generic over how its members are given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FormationSpec<M> {
    /// Unique name, 1 to 64 characters.
    pub name: String,
    /// The chief satellite (the reference of every relative state).
    pub chief_id: i64,
    /// The members and their targets.
    pub members: Vec<M>,
    /// Lower bound of Δa during the maneuver [km] (≤ 0).
    pub da_min_km: f64,
    /// Upper bound of Δa [km] (≥ 0).
    pub da_max_km: f64,
    /// Lowest drag ratio (the low-drag attitude).
    #[serde(default = "defaults::u_min")]
    pub u_min: f64,
    /// Highest drag ratio.
    #[serde(default = "defaults::u_max")]
    pub u_max: f64,
    /// Nodes N of the planning horizon [orbits].
    pub horizon_orbits: i64,
    /// Weight of the Δθ tracking cost.
    #[serde(default = "defaults::one")]
    pub w_theta: f64,
    /// What its plans minimize (the nightly re-plan's too).
    #[serde(default)]
    pub objective: PlanObjective,
    /// Closest approach wanted between any two of its satellites [km]; plans flag the pairs
    /// that come closer once apart.
    #[serde(default = "defaults::one")]
    pub min_separation_km: f64,
    /// Hold pairs at least `min_separation_km` apart (or refuse the plan); off: flag only.
    #[serde(default = "defaults::yes")]
    pub keep_apart: bool,
    /// Re-plan cadence [hours] (nightly: 24).
    #[serde(default = "defaults::day")]
    pub replan_every_hours: f64,
    /// Time of day of the re-plan, UTC.
    #[serde(default = "defaults::two_am")]
    pub replan_at_utc: TimeOfDay,
    /// Lowest mean altitude the formation may end at [km].
    #[serde(default = "defaults::floor")]
    pub altitude_floor_km: f64,
    /// Where HIGH_DRAG windows go.
    #[serde(default = "defaults::placement")]
    pub placement: PlacementMode,
    /// Centre of the windows for `argument_of_latitude` [deg] (180: the descending node).
    #[serde(default = "defaults::descending_node")]
    pub placement_center_deg: f64,
    /// Shortest time between attitude switches [s].
    #[serde(default = "defaults::dwell")]
    pub min_dwell_s: f64,
    /// Kept clear of each eclipse edge [s].
    #[serde(default = "defaults::margin")]
    pub eclipse_margin_s: f64,
    /// Weekday of the command plan (UTC).
    #[serde(default = "defaults::monday", deserialize_with = "weekday_any_case")]
    pub command_plan_weekday: Weekday,
    /// Time of day of the command plan, UTC.
    #[serde(default = "defaults::midnight")]
    pub command_plan_at_utc: TimeOfDay,
    /// Days a command plan covers.
    #[serde(default = "defaults::week")]
    pub command_plan_days: i64,
    /// Departure of measured Δθ from the plan's prediction that flags drift [deg].
    #[serde(default = "defaults::drift_theta")]
    pub drift_dtheta_deg: f64,
    /// Departure of measured Δa from the plan's prediction that flags drift [m].
    #[serde(default = "defaults::drift_a")]
    pub drift_da_m: f64,
    /// The attitude the satellites hold where no exported command plan covers them: what a
    /// plan assumes they flew between their tracking and its start.
    #[serde(default = "defaults::low_drag")]
    pub default_attitude: AttitudeMode,
}

fn weekday_any_case<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Weekday, D::Error> {
    let text = <std::borrow::Cow<'de, str>>::deserialize(d)?;
    Weekday::parse_any_case("command_plan_weekday", &text).map_err(|e| serde::de::Error::custom(e.reason))
}

mod defaults {
    use super::{AttitudeMode, PlacementMode, TimeOfDay, Weekday};

    pub fn u_min() -> f64 {
        0.2
    }
    pub fn u_max() -> f64 {
        1.0
    }
    pub fn yes() -> bool {
        true
    }
    pub fn one() -> f64 {
        1.0
    }
    pub fn day() -> f64 {
        24.0
    }
    pub fn two_am() -> TimeOfDay {
        TimeOfDay::hm(2, 0).unwrap_or_else(midnight)
    }
    pub fn midnight() -> TimeOfDay {
        TimeOfDay::hm(0, 0).unwrap_or_else(|| unreachable!("00:00 is a time of day"))
    }
    pub fn floor() -> f64 {
        250.0
    }
    pub fn placement() -> PlacementMode {
        PlacementMode::ArgumentOfLatitude
    }
    pub fn descending_node() -> f64 {
        180.0
    }
    pub fn dwell() -> f64 {
        120.0
    }
    pub fn margin() -> f64 {
        30.0
    }
    pub fn monday() -> Weekday {
        Weekday::Monday
    }
    pub fn week() -> i64 {
        7
    }
    pub fn drift_theta() -> f64 {
        0.5
    }
    pub fn drift_a() -> f64 {
        200.0
    }
    pub fn low_drag() -> AttitudeMode {
        AttitudeMode::LowDrag
    }
}

/// A member as clients write it: Δθ_f in degrees or revolutions (default 0), and ℓ, or the
/// wanted ΔΩ_f from which ℓ is chosen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MemberInput {
    /// The member satellite.
    pub satellite_id: Option<i64>,
    /// Δθ_f [deg].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dtheta_f_deg: Option<f64>,
    /// Δθ_f [revolutions].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dtheta_f_rev: Option<f64>,
    /// Whole relative revolutions ℓ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub l: Option<f64>,
    /// Wanted ΔΩ_f [deg]: must lie on the fundamental limit for some ℓ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub draan_f_deg: Option<f64>,
}

/// How a member's ℓ is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Revolutions {
    /// ℓ itself.
    Given(i64),
    /// ℓ to be chosen so that ΔΩ_f = k4 (Δθ_f + 2πℓ) is this [deg].
    FromRaan(f64),
}

/// A member whose fields were checked: its satellite, Δθ_f and how ℓ is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckedMember {
    /// The member satellite.
    pub satellite_id: i64,
    /// Δθ_f [deg].
    pub dtheta_f_deg: f64,
    /// ℓ, or the ΔΩ_f it follows from.
    pub revolutions: Revolutions,
}

/// A member with its resolved target, as stored.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MemberTarget {
    /// The member satellite.
    pub satellite_id: i64,
    /// Δθ_f [deg], wrapped as the client gave it.
    pub dtheta_f_deg: f64,
    /// Whole relative revolutions ℓ.
    pub l: i64,
}

impl MemberTarget {
    /// Δθ* = Δθ_f + 360° ℓ [deg], unwrapped.
    #[must_use]
    pub fn target_dtheta_deg(&self) -> f64 {
        self.dtheta_f_deg + 360.0 * self.l as f64
    }
}

/// A formation as a client writes it.
pub type FormationInput = FormationSpec<MemberInput>;

impl FormationSpec<MemberInput> {
    /// Check every field that needs nothing but the request; the first that fails is named. The
    /// checks that need the store and the physics (the satellites exist, the targets are reachable
    /// in the horizon above the altitude floor) follow in `ops::formations`.
    pub fn check(&self) -> Result<Vec<CheckedMember>, Invalid> {
        let name = self.name.trim();
        if name.is_empty() || name.chars().count() > 64 {
            return Err(Invalid::new("name", "must be 1 to 64 characters"));
        }
        super::check_printable("name", name)?;
        if self.members.is_empty() {
            return Err(Invalid::new(
                "members",
                "a formation needs at least one member besides the chief",
            ));
        }
        // u is the drag ratio A/A_high: HIGH_DRAG (u = 1) is the most drag a satellite can fly.
        if !(self.u_max.is_finite() && self.u_max > 0.0 && self.u_max <= 1.0) {
            return Err(Invalid::new(
                "u_max",
                format!(
                    "must lie in (0, 1] (u = 1 is HIGH_DRAG, the most drag there is), got {}",
                    self.u_max
                ),
            ));
        }
        if !(self.u_min.is_finite() && self.u_min > 0.0 && self.u_min < self.u_max) {
            return Err(Invalid::new("u_min", "must satisfy 0 < u_min < u_max ≤ 1"));
        }
        if !(self.da_min_km.is_finite()
            && self.da_max_km.is_finite()
            && self.da_min_km <= 0.0
            && self.da_max_km >= 0.0
            && self.da_min_km < self.da_max_km)
        {
            return Err(Invalid::new(
                "da_min_km",
                "must satisfy da_min_km ≤ 0 ≤ da_max_km and da_min_km < da_max_km",
            ));
        }
        // The planning altitudes span 150–1000 km (the atmosphere model's range): a Δa bound wider
        // than that range is a units slip, not a plan.
        for (field, v) in [("da_min_km", self.da_min_km), ("da_max_km", self.da_max_km)] {
            if v.abs() > DA_LIMIT_KM {
                return Err(Invalid::new(
                    field,
                    format!("{v} km is wider than the planning altitude range (|Δa| ≤ {DA_LIMIT_KM} km)"),
                ));
            }
        }
        if !(2..=100_000).contains(&self.horizon_orbits) {
            return Err(Invalid::new("horizon_orbits", "must be an integer in 2..100000"));
        }
        let positive = |field: &str, v: f64, what: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Invalid::new(field, format!("must be a positive number{what}")))
            }
        };
        positive("w_theta", self.w_theta, "")?;
        if !(self.min_separation_km.is_finite() && (0.0..=1000.0).contains(&self.min_separation_km)) {
            return Err(Invalid::new("min_separation_km", "must be between 0 and 1000 km"));
        }
        if !(self.replan_every_hours.is_finite() && (1.0..=24.0 * 14.0).contains(&self.replan_every_hours)) {
            return Err(Invalid::new(
                "replan_every_hours",
                "must be between 1 and 336 hours",
            ));
        }
        if !(self.placement_center_deg.is_finite() && (0.0..360.0).contains(&self.placement_center_deg)) {
            return Err(Invalid::new(
                "placement_center_deg",
                "must be in [0, 360) degrees",
            ));
        }
        if !(self.min_dwell_s.is_finite() && (0.0..=3600.0).contains(&self.min_dwell_s)) {
            return Err(Invalid::new("min_dwell_s", "must be between 0 and 3600 s"));
        }
        if !(self.eclipse_margin_s.is_finite() && (0.0..=600.0).contains(&self.eclipse_margin_s)) {
            return Err(Invalid::new("eclipse_margin_s", "must be between 0 and 600 s"));
        }
        if !(1..=14).contains(&self.command_plan_days) {
            return Err(Invalid::new("command_plan_days", "must be an integer in 1..14"));
        }
        positive("drift_dtheta_deg", self.drift_dtheta_deg, " of degrees")?;
        positive("drift_da_m", self.drift_da_m, " of metres")?;
        if !(self.altitude_floor_km.is_finite() && (0.0..=1000.0).contains(&self.altitude_floor_km)) {
            return Err(Invalid::new(
                "altitude_floor_km",
                "must be between 0 and 1000 km (the top of the atmosphere model's range)",
            ));
        }
        if self.w_theta > 1e12 {
            return Err(Invalid::new(
                "w_theta",
                "must be at most 1e12 (a relative weight)",
            ));
        }
        if self.drift_dtheta_deg > 360.0 {
            return Err(Invalid::new("drift_dtheta_deg", "must be at most 360 degrees"));
        }
        if self.drift_da_m > DA_LIMIT_KM * 1e3 {
            return Err(Invalid::new(
                "drift_da_m",
                format!(
                    "must be at most {} m (the planning altitude range)",
                    DA_LIMIT_KM * 1e3
                ),
            ));
        }
        let mut seen = vec![self.chief_id];
        let mut out = Vec::with_capacity(self.members.len());
        for (i, m) in self.members.iter().enumerate() {
            let at = |f: &str| format!("members[{i}].{f}");
            let satellite_id = m
                .satellite_id
                .ok_or_else(|| Invalid::new(at("satellite_id"), "is required"))?;
            if seen.contains(&satellite_id) {
                return Err(Invalid::new(
                    at("satellite_id"),
                    "each satellite appears once (the chief is not a member)",
                ));
            }
            seen.push(satellite_id);
            let dtheta_f_deg = match (m.dtheta_f_deg, m.dtheta_f_rev) {
                (Some(_), Some(_)) => {
                    return Err(Invalid::new(
                        at("dtheta_f_deg"),
                        "give dtheta_f_deg or dtheta_f_rev, not both",
                    ));
                }
                (Some(d), None) => d,
                (None, Some(r)) => r * 360.0,
                (None, None) => 0.0,
            };
            // ℓ carries the whole revolutions (|ℓ| ≤ 1000): Δθ_f beyond as many turns is absurd.
            if !(dtheta_f_deg.is_finite() && dtheta_f_deg.abs() <= 360_000.0) {
                return Err(Invalid::new(
                    at("dtheta_f_deg"),
                    "must be a finite number of at most 1000 revolutions (360000°)",
                ));
            }
            let revolutions = match (m.l, m.draan_f_deg) {
                (Some(_), Some(_)) => return Err(Invalid::new(at("l"), "give l or draan_f_deg, not both")),
                (Some(l), None) => {
                    if !(l.is_finite() && l.fract() == 0.0 && l.abs() <= 1000.0) {
                        return Err(Invalid::new(at("l"), format!("must be an integer, got {l}")));
                    }
                    Revolutions::Given(l as i64)
                }
                (None, Some(draan)) if draan.is_finite() => Revolutions::FromRaan(draan),
                (None, Some(_)) => return Err(Invalid::new(at("draan_f_deg"), "must be a finite number")),
                (None, None) => Revolutions::Given(0),
            };
            out.push(CheckedMember {
                satellite_id,
                dtheta_f_deg,
                revolutions,
            });
        }
        Ok(out)
    }
}

impl<M> FormationSpec<M> {
    /// The same fields with members of another kind.
    pub fn map_members<N>(mut self, f: impl FnMut(M) -> N) -> FormationSpec<N> {
        let members = std::mem::take(&mut self.members).into_iter().map(f).collect();
        self.with_members(members)
    }

    /// The same fields with these members (and the name trimmed).
    pub fn with_members<N>(self, members: Vec<N>) -> FormationSpec<N> {
        let FormationSpec {
            name,
            chief_id,
            members: _,
            da_min_km,
            da_max_km,
            u_min,
            u_max,
            horizon_orbits,
            w_theta,
            objective,
            min_separation_km,
            keep_apart,
            replan_every_hours,
            replan_at_utc,
            altitude_floor_km,
            placement,
            placement_center_deg,
            min_dwell_s,
            eclipse_margin_s,
            command_plan_weekday,
            command_plan_at_utc,
            command_plan_days,
            drift_dtheta_deg,
            drift_da_m,
            default_attitude,
        } = self;
        FormationSpec {
            name: name.trim().to_owned(),
            chief_id,
            members,
            da_min_km,
            da_max_km,
            u_min,
            u_max,
            horizon_orbits,
            w_theta,
            objective,
            min_separation_km,
            keep_apart,
            replan_every_hours,
            replan_at_utc,
            altitude_floor_km,
            placement,
            placement_center_deg,
            min_dwell_s,
            eclipse_margin_s,
            command_plan_weekday,
            command_plan_at_utc,
            command_plan_days,
            drift_dtheta_deg,
            drift_da_m,
            default_attitude,
        }
    }

    /// The re-plan cadence.
    #[must_use]
    pub fn replan_cadence(&self) -> Cadence {
        Cadence::every(self.replan_every_hours, self.replan_at_utc)
    }

    /// The command-plan cadence.
    #[must_use]
    pub fn command_cadence(&self) -> Cadence {
        Cadence::weekly(self.command_plan_weekday, self.command_plan_at_utc)
    }

    /// Where the command timeline puts HIGH_DRAG windows.
    #[must_use]
    pub fn timeline_placement(&self) -> Placement {
        match self.placement {
            PlacementMode::EclipseOnly => Placement::EclipseOnly,
            PlacementMode::ArgumentOfLatitude => Placement::ArgumentOfLatitude {
                center_rad: self.placement_center_deg.to_radians(),
            },
        }
    }
}

/// A stored formation.
#[derive(Debug, Clone, PartialEq)]
pub struct Formation {
    /// Id.
    pub id: i64,
    /// Its fields, members resolved.
    pub spec: FormationSpec<MemberTarget>,
    /// Set by the drift watch when tracking departed from the latest plan; cleared by the next
    /// plan.
    pub drift: Option<super::drift::DriftFlag>,
    /// Created.
    pub created_at: super::Epoch,
    /// Last changed.
    pub updated_at: super::Epoch,
}

impl FormationSpec<MemberTarget> {
    /// The members' satellite ids, in order.
    #[must_use]
    pub fn member_ids(&self) -> Vec<i64> {
        self.members.iter().map(|m| m.satellite_id).collect()
    }

    /// Does the formation involve this satellite (as chief or member)?
    #[must_use]
    pub fn involves(&self, satellite_id: i64) -> bool {
        self.chief_id == satellite_id || self.members.iter().any(|m| m.satellite_id == satellite_id)
    }
}
