//! `dragfleet feasibility`: the linear coefficients and reachable cross-track separation at an
//! orbit.

use std::fmt::Write as _;

use clap::Args;
use serde::Serialize;

use flight_dynamics::constants::SECONDS_PER_DAY;
use flight_dynamics::{
    ExponentialAtmosphere, LinearCoefficients, ReferenceOrbit, Spacecraft, minimum_maneuver,
};

use super::CliError;

#[derive(Debug, Args)]
pub struct FeasibilityArgs {
    /// Altitude above the equatorial radius [km].
    #[arg(long)]
    altitude_km: f64,
    /// Inclination [deg].
    #[arg(long)]
    inclination_deg: f64,
    /// Mass [kg] (default: the paper's CubeSat).
    #[arg(long, default_value_t = 1.5)]
    mass_kg: f64,
    /// Drag coefficient.
    #[arg(long, default_value_t = 2.2)]
    drag_coefficient: f64,
    /// High-drag area [m²].
    #[arg(long, default_value_t = 0.075)]
    area_high_m2: f64,
    /// Lowest drag ratio.
    #[arg(long, default_value_t = 0.2)]
    u_min: f64,
    /// Highest drag ratio.
    #[arg(long, default_value_t = 1.0)]
    u_max: f64,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Serialize)]
struct FeasibilityReport {
    altitude_km: f64,
    inclination_deg: f64,
    semi_major_axis_km: f64,
    period_s: f64,
    density_kg_m3: f64,
    k1_rad_per_m_s: f64,
    k2_rad_per_m_s: f64,
    k3_m_per_s: f64,
    k4: f64,
    draan_per_revolution_deg: f64,
    raan_rate_deg_per_day: f64,
    decay_per_orbit_full_drag_m: f64,
    decay_per_orbit_min_drag_m: f64,
    differential_decay_per_orbit_m: f64,
    minimum_maneuver_one_revolution_orbits_10km: f64,
}

pub fn feasibility(a: &FeasibilityArgs) -> Result<String, CliError> {
    let inv = |e: &dyn std::fmt::Display| CliError::new("invalid_input", e.to_string());
    // The flags are the fields with dashes: --altitude-km, --mass-kg, --u-min.
    let flag = |field: &str| format!("--{}", field.replace('_', "-"));
    let orbit = ReferenceOrbit::from_altitude(a.altitude_km * 1e3, a.inclination_deg.to_radians())
        .map_err(|e| inv(&format!("{} {}", flag(e.field()), e.reason())))?;
    let sc = Spacecraft::new(a.mass_kg, a.drag_coefficient, a.area_high_m2, a.u_min, a.u_max)
        .map_err(|e| inv(&format!("{} {}", flag(e.field()), e.reason())))?;
    let c = LinearCoefficients::new(&orbit, &sc, &ExponentialAtmosphere::vallado())
        .map_err(|e| inv(&format!("--altitude-km: {e}")))?;
    let full = c.decay_per_orbit_full_drag_m() * sc.u_max();
    let min = c.decay_per_orbit_full_drag_m() * sc.u_min();
    let m = minimum_maneuver(&c, sc.u_min(), sc.u_max(), -10e3, 10e3, std::f64::consts::TAU);
    let r = FeasibilityReport {
        altitude_km: a.altitude_km,
        inclination_deg: a.inclination_deg,
        semi_major_axis_km: orbit.semi_major_axis_m() / 1e3,
        period_s: c.period_s,
        density_kg_m3: c.density_kg_m3,
        k1_rad_per_m_s: c.k1_rad_per_m_s,
        k2_rad_per_m_s: c.k2_rad_per_m_s,
        k3_m_per_s: c.k3_m_per_s,
        k4: c.k4,
        draan_per_revolution_deg: c.draan_per_revolution_rad().to_degrees(),
        raan_rate_deg_per_day: orbit.raan_rate_rad_s().to_degrees() * SECONDS_PER_DAY,
        decay_per_orbit_full_drag_m: -full,
        decay_per_orbit_min_drag_m: -min,
        differential_decay_per_orbit_m: min - full,
        minimum_maneuver_one_revolution_orbits_10km: m.orbits,
    };
    if a.json {
        let mut s = serde_json::to_string_pretty(&r).map_err(|e| CliError::new("internal", e.to_string()))?;
        s.push('\n');
        return Ok(s);
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "orbit                 {:.1} km, {:.2}°  (a = {:.3} km, T = {:.1} s)",
        r.altitude_km, r.inclination_deg, r.semi_major_axis_km, r.period_s
    );
    let _ = writeln!(s, "density (Vallado)     {:.4e} kg/m³", r.density_kg_m3);
    let _ = writeln!(s, "k1                    {:.6e} rad/(m·s)", r.k1_rad_per_m_s);
    let _ = writeln!(s, "k2                    {:.6e} rad/(m·s)", r.k2_rad_per_m_s);
    let _ = writeln!(s, "k3                    {:.6e} m/s (full drag)", r.k3_m_per_s);
    let _ = writeln!(s, "k4                    {:.6e}", r.k4);
    let _ = writeln!(s, "ΔΩ per 2π of Δθ       {:.4}°", r.draan_per_revolution_deg);
    let _ = writeln!(s, "nodal rate            {:.4}°/day", r.raan_rate_deg_per_day);
    let _ = writeln!(
        s,
        "decay per orbit       {:.2} m at full drag, {:.2} m at minimum drag, {:.2} m differential",
        r.decay_per_orbit_full_drag_m, r.decay_per_orbit_min_drag_m, r.differential_decay_per_orbit_m
    );
    let _ = writeln!(
        s,
        "one revolution of Δθ  ≥ {:.1} orbits within ±10 km",
        r.minimum_maneuver_one_revolution_orbits_10km
    );
    Ok(s)
}
