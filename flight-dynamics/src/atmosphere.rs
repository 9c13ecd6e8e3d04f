//! Atmospheric density models.

use thiserror::Error;

/// An atmospheric density model, as a function of altitude above the reference ellipsoid or sphere.
pub trait Atmosphere: Send + Sync + std::fmt::Debug {
    /// Mass density ρ [kg/m³] at `altitude_m` [m].
    fn density_kg_m3(&self, altitude_m: f64) -> Result<f64, AtmosphereError>;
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
    fn altitude_outside_the_table_is_an_error() {
        let atm = ExponentialAtmosphere::vallado();
        assert!(atm.density_kg_m3(-1.0).is_err());
        assert!(atm.density_kg_m3(1_000_001.0).is_err());
        assert!(atm.density_kg_m3(f64::NAN).is_err());
    }
}
