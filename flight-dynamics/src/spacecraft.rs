//! The spacecraft's drag description.

use thiserror::Error;

/// A satellite's mass and drag properties. The control u ∈ [u_min, u_max] scales the drag of the
/// high-drag configuration: u = 1 is full high drag, u_min = A_low / A_high is the low-drag attitude.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Spacecraft {
    mass_kg: f64,
    drag_coefficient: f64,
    area_high_m2: f64,
    u_min: f64,
    u_max: f64,
}

/// Invalid spacecraft description; each variant names the field.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpacecraftError {
    /// A field that must be a positive finite number is not.
    #[error("spacecraft.{field} must be a positive finite number, got {value}")]
    NotPositive {
        /// Offending field.
        field: &'static str,
        /// Value given.
        value: f64,
    },
    /// The drag-ratio limits are not 0 < u_min < u_max.
    #[error("spacecraft.u_min must satisfy 0 < u_min < u_max, got u_min = {u_min}, u_max = {u_max}")]
    ControlLimits {
        /// Given u_min.
        u_min: f64,
        /// Given u_max.
        u_max: f64,
    },
}

impl SpacecraftError {
    /// The offending input (`mass_kg`, `drag_coefficient`, `area_high_m2`, `u_min`).
    #[must_use]
    pub fn field(&self) -> &'static str {
        match self {
            Self::NotPositive { field, .. } => field,
            Self::ControlLimits { .. } => "u_min",
        }
    }

    /// What is wrong with it, without the field's name.
    #[must_use]
    pub fn reason(&self) -> String {
        match self {
            Self::NotPositive { value, .. } => format!("must be a positive finite number, got {value}"),
            Self::ControlLimits { u_min, u_max } => {
                format!("must satisfy 0 < u_min < u_max, got u_min = {u_min}, u_max = {u_max}")
            }
        }
    }
}

fn positive(field: &'static str, value: f64) -> Result<f64, SpacecraftError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(SpacecraftError::NotPositive { field, value })
    }
}

impl Spacecraft {
    /// A validated spacecraft.
    pub fn new(
        mass_kg: f64,
        drag_coefficient: f64,
        area_high_m2: f64,
        u_min: f64,
        u_max: f64,
    ) -> Result<Self, SpacecraftError> {
        let mass_kg = positive("mass_kg", mass_kg)?;
        let drag_coefficient = positive("drag_coefficient", drag_coefficient)?;
        let area_high_m2 = positive("area_high_m2", area_high_m2)?;
        if !(u_min.is_finite() && u_max.is_finite() && u_min > 0.0 && u_min < u_max) {
            return Err(SpacecraftError::ControlLimits { u_min, u_max });
        }
        Ok(Self {
            mass_kg,
            drag_coefficient,
            area_high_m2,
            u_min,
            u_max,
        })
    }

    /// The paper's 3U-like CubeSat (§V): 1.5 kg, 15×10×10 cm chassis and two 20×15 cm panels, so a
    /// high-drag area of 0.15·0.10 + 2·0.20·0.15 = 0.075 m², C_d = 2.2, and a conservative 5:1 drag
    /// ratio (the design's is 7.5:1), hence u ∈ [0.2, 1].
    #[must_use]
    pub fn paper_cubesat() -> Self {
        Self {
            mass_kg: 1.5,
            drag_coefficient: 2.2,
            area_high_m2: 0.15 * 0.10 + 2.0 * 0.20 * 0.15,
            u_min: 0.2,
            u_max: 1.0,
        }
    }

    /// Mass [kg].
    #[must_use]
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }
    /// Drag coefficient C_d.
    #[must_use]
    pub fn drag_coefficient(&self) -> f64 {
        self.drag_coefficient
    }
    /// Area in the high-drag configuration [m²].
    #[must_use]
    pub fn area_high_m2(&self) -> f64 {
        self.area_high_m2
    }
    /// Lowest drag ratio (low-drag configuration).
    #[must_use]
    pub fn u_min(&self) -> f64 {
        self.u_min
    }
    /// Highest drag ratio (high-drag configuration).
    #[must_use]
    pub fn u_max(&self) -> f64 {
        self.u_max
    }
    /// C_d A_high / m [m²/kg], the inverse ballistic coefficient at full drag.
    #[must_use]
    pub fn drag_area_per_mass_m2_kg(&self) -> f64 {
        self.drag_coefficient * self.area_high_m2 / self.mass_kg
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_cubesat_high_drag_area_is_0_075_m2() {
        // Paper §V: chassis face 15×10 cm plus two 20×15 cm panels.
        assert!((Spacecraft::paper_cubesat().area_high_m2() - 0.075).abs() < 1e-15);
    }

    #[test]
    fn bad_fields_are_named() {
        let e = Spacecraft::new(0.0, 2.2, 0.075, 0.2, 1.0).unwrap_err();
        assert!(e.to_string().contains("mass_kg"));
        let e = Spacecraft::new(1.5, 2.2, 0.075, 1.0, 1.0).unwrap_err();
        assert!(e.to_string().contains("u_min"));
        let e = Spacecraft::new(1.5, f64::NAN, 0.075, 0.2, 1.0).unwrap_err();
        assert!(e.to_string().contains("drag_coefficient"));
    }
}
