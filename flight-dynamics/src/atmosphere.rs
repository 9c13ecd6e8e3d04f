//! Atmospheric density models.

use nalgebra::Vector3;
use thiserror::Error;

/// The mean altitudes dragfleet plans and carries orbits at [m]: Vallado's table ends at 1000 km;
/// below 150 km an orbit decays in about a day, so one-orbit planning steps and a week of commands
/// mean nothing there.
pub const PLANNING_ALTITUDE_RANGE_M: (f64, f64) = (150e3, 1000e3);

/// Why an altitude is outside [`PLANNING_ALTITUDE_RANGE_M`], or `None` when it is inside.
#[must_use]
pub fn outside_planning_range(altitude_m: f64) -> Option<String> {
    let (lo, hi) = PLANNING_ALTITUDE_RANGE_M;
    (!(lo..=hi).contains(&altitude_m)).then(|| {
        format!(
            "{:.1} km is outside the range dragfleet plans at, {:.0}–{:.0} km (the atmosphere model's range; below {:.0} km an orbit decays within a day)",
            altitude_m / 1e3,
            lo / 1e3,
            hi / 1e3,
            lo / 1e3
        )
    })
}

/// An atmospheric density model, as a function of altitude above the reference ellipsoid or sphere.
pub trait Atmosphere: Send + Sync + std::fmt::Debug {
    /// Mass density ρ [kg/m³] at `altitude_m` [m]: the model's static (or globally averaged)
    /// profile, which the planner linearizes about.
    fn density_kg_m3(&self, altitude_m: f64) -> Result<f64, AtmosphereError>;

    /// Mass density at an inertial position [m] with geodetic altitude `altitude_m` at `mjd_tt`
    /// (Terrestrial Time). Models without local-time structure use the static profile.
    fn density_at_kg_m3(
        &self,
        position_m: &Vector3<f64>,
        altitude_m: f64,
        mjd_tt: f64,
    ) -> Result<f64, AtmosphereError> {
        let _ = (position_m, mjd_tt);
        self.density_kg_m3(altitude_m)
    }
}

/// Errors from an atmosphere model.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum AtmosphereError {
    /// The altitude is outside the range the model's table covers.
    #[error("altitude {altitude_km:.3} km is outside the model's range {min_km}–{max_km} km")]
    OutOfRange {
        /// Requested altitude [km].
        altitude_km: f64,
        /// Lowest altitude covered [km].
        min_km: f64,
        /// Highest altitude covered [km].
        max_km: f64,
    },
}

/// One band of a piecewise-exponential atmosphere: ρ(h) = ρ0 exp(−(h − h0)/H) for h0 ≤ h < next h0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExponentialBand {
    /// Base altitude h0 [m].
    pub base_altitude_m: f64,
    /// Nominal density at the base altitude ρ0 [kg/m³].
    pub base_density_kg_m3: f64,
    /// Scale height H [m].
    pub scale_height_m: f64,
}

const fn band(h0_km: f64, rho0: f64, h_km: f64) -> ExponentialBand {
    ExponentialBand {
        base_altitude_m: h0_km * 1e3,
        base_density_kg_m3: rho0,
        scale_height_m: h_km * 1e3,
    }
}

/// Vallado, *Fundamentals of Astrodynamics and Applications* (4th ed., 2013), Table 8-4
/// "Exponential Atmospheric Model": base altitude [km], nominal density [kg/m³], scale height [km].
/// Vallado builds it from the U.S. Standard Atmosphere 1976 at 0 km, CIRA-72 from 25 to 500 km and
/// CIRA-72 with an exospheric temperature of 1000 K from 500 to 1000 km: a static, moderate-solar-
/// activity model with no diurnal or solar-cycle variation, which is an assumption to state.
pub const VALLADO_TABLE_8_4: [ExponentialBand; 28] = [
    band(0.0, 1.225, 7.249),
    band(25.0, 3.899e-2, 6.349),
    band(30.0, 1.774e-2, 6.682),
    band(40.0, 3.972e-3, 7.554),
    band(50.0, 1.057e-3, 8.382),
    band(60.0, 3.206e-4, 7.714),
    band(70.0, 8.770e-5, 6.549),
    band(80.0, 1.905e-5, 5.799),
    band(90.0, 3.396e-6, 5.382),
    band(100.0, 5.297e-7, 5.877),
    band(110.0, 9.661e-8, 7.263),
    band(120.0, 2.438e-8, 9.473),
    band(130.0, 8.484e-9, 12.636),
    band(140.0, 3.845e-9, 16.149),
    band(150.0, 2.070e-9, 22.523),
    band(180.0, 5.464e-10, 29.740),
    band(200.0, 2.789e-10, 37.105),
    band(250.0, 7.248e-11, 45.546),
    band(300.0, 2.418e-11, 53.628),
    band(350.0, 9.518e-12, 53.298),
    band(400.0, 3.725e-12, 58.515),
    band(450.0, 1.585e-12, 60.828),
    band(500.0, 6.967e-13, 63.822),
    band(600.0, 1.454e-13, 71.835),
    band(700.0, 3.614e-14, 88.667),
    band(800.0, 1.170e-14, 124.64),
    band(900.0, 5.245e-15, 181.05),
    band(1000.0, 3.019e-15, 268.00),
];

/// Top of the Vallado table's validity [m]. The last band (base 1000 km) is used up to here only.
const VALLADO_MAX_ALTITUDE_M: f64 = 1_000e3;

/// Piecewise-exponential atmosphere; [`ExponentialAtmosphere::vallado`] is dragfleet's default.
#[derive(Debug, Clone, PartialEq)]
pub struct ExponentialAtmosphere {
    bands: Vec<ExponentialBand>,
    max_altitude_m: f64,
}

impl ExponentialAtmosphere {
    /// The exponential model of Vallado Table 8-4, valid from 0 to 1000 km.
    #[must_use]
    pub fn vallado() -> Self {
        Self {
            bands: VALLADO_TABLE_8_4.to_vec(),
            max_altitude_m: VALLADO_MAX_ALTITUDE_M,
        }
    }
}

impl Default for ExponentialAtmosphere {
    fn default() -> Self {
        Self::vallado()
    }
}

impl Atmosphere for ExponentialAtmosphere {
    fn density_kg_m3(&self, altitude_m: f64) -> Result<f64, AtmosphereError> {
        let min_m = self.bands.first().map_or(0.0, |b| b.base_altitude_m);
        if !(altitude_m >= min_m && altitude_m <= self.max_altitude_m) {
            return Err(AtmosphereError::OutOfRange {
                altitude_km: altitude_m / 1e3,
                min_km: min_m / 1e3,
                max_km: self.max_altitude_m / 1e3,
            });
        }
        // The band whose base is the highest one not above the altitude.
        let idx = self
            .bands
            .partition_point(|b| b.base_altitude_m <= altitude_m)
            .saturating_sub(1);
        let b = self.bands[idx];
        Ok(b.base_density_kg_m3 * (-(altitude_m - b.base_altitude_m) / b.scale_height_m).exp())
    }
}

/// Harris–Priester heights [km] and minimum / maximum (antapex / apex of the diurnal bulge)
/// densities [g/km³] for mean solar activity: Montenbruck & Gill, *Satellite Orbits* (2000),
/// Table 3.8.
const HARRIS_PRIESTER: [(f64, f64, f64); 50] = [
    (100.0, 4.974e5, 4.974e5),
    (120.0, 2.490e4, 2.490e4),
    (130.0, 8.377e3, 8.710e3),
    (140.0, 3.899e3, 4.059e3),
    (150.0, 2.122e3, 2.215e3),
    (160.0, 1.263e3, 1.344e3),
    (170.0, 8.008e2, 8.758e2),
    (180.0, 5.283e2, 6.010e2),
    (190.0, 3.617e2, 4.297e2),
    (200.0, 2.557e2, 3.162e2),
    (210.0, 1.839e2, 2.396e2),
    (220.0, 1.341e2, 1.853e2),
    (230.0, 9.949e1, 1.455e2),
    (240.0, 7.488e1, 1.157e2),
    (250.0, 5.709e1, 9.308e1),
    (260.0, 4.403e1, 7.555e1),
    (270.0, 3.430e1, 6.182e1),
    (280.0, 2.697e1, 5.095e1),
    (290.0, 2.139e1, 4.226e1),
    (300.0, 1.708e1, 3.526e1),
    (320.0, 1.099e1, 2.511e1),
    (340.0, 7.214e0, 1.819e1),
    (360.0, 4.824e0, 1.337e1),
    (380.0, 3.274e0, 9.955e0),
    (400.0, 2.249e0, 7.492e0),
    (420.0, 1.558e0, 5.684e0),
    (440.0, 1.091e0, 4.355e0),
    (460.0, 7.701e-1, 3.362e0),
    (480.0, 5.474e-1, 2.612e0),
    (500.0, 3.916e-1, 2.042e0),
    (520.0, 2.819e-1, 1.605e0),
    (540.0, 2.042e-1, 1.267e0),
    (560.0, 1.488e-1, 1.005e0),
    (580.0, 1.092e-1, 7.997e-1),
    (600.0, 8.070e-2, 6.390e-1),
    (620.0, 6.012e-2, 5.123e-1),
    (640.0, 4.519e-2, 4.121e-1),
    (660.0, 3.430e-2, 3.325e-1),
    (680.0, 2.632e-2, 2.691e-1),
    (700.0, 2.043e-2, 2.185e-1),
    (720.0, 1.607e-2, 1.779e-1),
    (740.0, 1.281e-2, 1.452e-1),
    (760.0, 1.036e-2, 1.190e-1),
    (780.0, 8.496e-3, 9.776e-2),
    (800.0, 7.069e-3, 8.059e-2),
    (840.0, 4.680e-3, 5.741e-2),
    (880.0, 3.200e-3, 4.210e-2),
    (920.0, 2.210e-3, 3.130e-2),
    (960.0, 1.560e-3, 2.360e-2),
    (1000.0, 1.150e-3, 1.810e-2),
];

/// The modified Harris–Priester model (Montenbruck & Gill §3.5.2): exponential interpolation
/// between a night-side minimum and a day-side maximum profile, weighted by cos^n(ψ/2), ψ the angle
/// between the satellite and the apex of the diurnal bulge, which lags the Sun by 30° in right
/// ascension. n = 2 suits low inclinations, 6 polar orbits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarrisPriester {
    /// Exponent n of cos^n(ψ/2).
    pub exponent: f64,
}

impl HarrisPriester {
    /// Right-ascension lag of the bulge apex behind the Sun [rad] (30°).
    pub const LAG_RAD: f64 = std::f64::consts::PI / 6.0;

    /// The exponent Montenbruck & Gill suggest for an inclination: 2 (low) to 6 (polar), linear in
    /// between.
    #[must_use]
    pub fn for_inclination(inclination_rad: f64) -> Self {
        let s = inclination_rad.sin().abs();
        Self {
            exponent: 2.0 + 4.0 * s * s,
        }
    }

    fn profiles(altitude_m: f64) -> Result<(f64, f64), AtmosphereError> {
        let h = altitude_m / 1e3;
        let (lo, hi) = (HARRIS_PRIESTER[0].0, HARRIS_PRIESTER[49].0);
        if !(h >= lo && h <= hi) {
            return Err(AtmosphereError::OutOfRange {
                altitude_km: h,
                min_km: lo,
                max_km: hi,
            });
        }
        let i = HARRIS_PRIESTER.partition_point(|row| row.0 <= h).clamp(1, 49) - 1;
        let (h0, mn0, mx0) = HARRIS_PRIESTER[i];
        let (h1, mn1, mx1) = HARRIS_PRIESTER[i + 1];
        let f = (h - h0) / (h1 - h0);
        // Exponential interpolation; g/km³ = 1e-12 kg/m³.
        let interp = |a: f64, b: f64| a * (b / a).powf(f) * 1e-12;
        Ok((interp(mn0, mn1), interp(mx0, mx1)))
    }
}

impl Atmosphere for HarrisPriester {
    /// The profile averaged over directions: ⟨cos^n(ψ/2)⟩ over the sphere is 1/(n/2 + 1).
    fn density_kg_m3(&self, altitude_m: f64) -> Result<f64, AtmosphereError> {
        let (mn, mx) = Self::profiles(altitude_m)?;
        Ok(mn + (mx - mn) / (self.exponent / 2.0 + 1.0))
    }

    fn density_at_kg_m3(
        &self,
        position_m: &Vector3<f64>,
        altitude_m: f64,
        mjd_tt: f64,
    ) -> Result<f64, AtmosphereError> {
        let (mn, mx) = Self::profiles(altitude_m)?;
        let sun = crate::sun::sun_position_m(mjd_tt);
        let ra = sun.y.atan2(sun.x) + Self::LAG_RAD;
        let dec = (sun.z / sun.norm()).asin();
        let apex = Vector3::new(dec.cos() * ra.cos(), dec.cos() * ra.sin(), dec.sin());
        let cos_psi = position_m.dot(&apex) / position_m.norm();
        let c2 = (0.5 + 0.5 * cos_psi).max(0.0); // cos²(ψ/2)
        Ok(mn + (mx - mn) * c2.powf(self.exponent / 2.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_density_at_band_bases_equals_the_table() {
        // Vallado Table 8-4 row values, read directly.
        let atm = ExponentialAtmosphere::vallado();
        let rho = atm.density_kg_m3(400e3).unwrap();
        assert!((rho - 3.725e-12).abs() < 1e-18);
        let rho = atm.density_kg_m3(500e3).unwrap();
        assert!((rho - 6.967e-13).abs() < 1e-19);
    }

    #[test]
    fn val_density_at_440_km_by_hand() {
        // Hand evaluation of Vallado's formula: 3.725e-12 · exp(−40/58.515) = 1.8804e-12 kg/m³.
        let rho = ExponentialAtmosphere::vallado().density_kg_m3(440e3).unwrap();
        assert!((rho / 1.8804e-12 - 1.0).abs() < 1e-4, "{rho}");
    }

    #[test]
    fn val_harris_priester_at_table_heights_spans_its_min_and_max() {
        // Montenbruck & Gill Table 3.8 at 400 km: 2.249 / 7.492 g/km³. At the bulge apex the
        // density is the maximum, at the antapex the minimum (cos(ψ/2) = 1, 0).
        let hp = HarrisPriester { exponent: 2.0 };
        let mjd = crate::time::Epoch::parse("2025-03-20T09:01:00Z")
            .unwrap()
            .mjd_utc();
        let sun = crate::sun::sun_position_m(mjd);
        let ra = sun[1].atan2(sun[0]) + HarrisPriester::LAG_RAD;
        let r = crate::constants::R_EARTH_M + 400e3;
        let apex = Vector3::new(r * ra.cos(), r * ra.sin(), 0.0);
        let anti = -apex;
        let max = hp.density_at_kg_m3(&apex, 400e3, mjd).unwrap();
        let min = hp.density_at_kg_m3(&anti, 400e3, mjd).unwrap();
        assert!((max / 7.492e-12 - 1.0).abs() < 1e-3, "{max}");
        assert!((min / 2.249e-12 - 1.0).abs() < 1e-3, "{min}");
        // Exponential interpolation halfway: the geometric mean of the bracketing rows.
        let mid = HarrisPriester::profiles(410e3).unwrap().0;
        assert!((mid / (2.249e-12_f64 * 1.558e-12).sqrt() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn altitude_outside_the_table_is_an_error() {
        let atm = ExponentialAtmosphere::vallado();
        assert!(atm.density_kg_m3(-1.0).is_err());
        assert!(atm.density_kg_m3(1_000_001.0).is_err());
        assert!(atm.density_kg_m3(f64::NAN).is_err());
    }
}
