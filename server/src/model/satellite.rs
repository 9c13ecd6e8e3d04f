//! Satellites: identity (name, catalog number, COSPAR designator) and what the drag depends on.

use serde::{Deserialize, Serialize};

use super::{Epoch, Invalid};

/// Catalog number of a TLE's columns 3–7: five digits, or Alpha-5 (a letter A–Z without I and O
/// followed by four digits: A0000 = 100000, Z9999 = 339999), the scheme catalog numbers past 99999
/// use since 2026.
pub fn parse_alpha5(field: &str) -> Result<i64, String> {
    let f = field.trim();
    let bad = || format!("catalog number {f:?} is neither 5 digits nor Alpha-5 (A0000–Z9999 without I, O)");
    if f.len() > 5 || f.is_empty() {
        return Err(bad());
    }
    let mut chars = f.chars();
    let first = chars.next().ok_or_else(bad)?;
    let rest: String = chars.collect();
    if first.is_ascii_digit() || first == ' ' {
        return f.parse::<i64>().map_err(|_| bad());
    }
    if f.len() != 5 || !rest.chars().all(|c| c.is_ascii_digit()) {
        return Err(bad());
    }
    let c = first.to_ascii_uppercase();
    if !c.is_ascii_uppercase() || c == 'I' || c == 'O' {
        return Err(bad());
    }
    // A = 10, …, H = 17, J = 18, …, N = 22, P = 23, …, Z = 33.
    let mut v = i64::from(c as u8 - b'A') + 10;
    if c > 'I' {
        v -= 1;
    }
    if c > 'O' {
        v -= 1;
    }
    Ok(v * 10_000 + rest.parse::<i64>().map_err(|_| bad())?)
}

/// A catalog number given in JSON as an integer, a digit string or a TLE Alpha-5 string, if it is
/// one (1..999999999).
#[must_use]
pub fn catalog_number(v: &serde_json::Value) -> Option<i64> {
    let n = match v {
        serde_json::Value::Number(n) => n.as_i64(),
        serde_json::Value::String(s) => {
            let t = s.trim();
            if t.chars().all(|c| c.is_ascii_digit()) {
                t.parse().ok()
            } else {
                parse_alpha5(t).ok()
            }
        }
        _ => None,
    };
    n.filter(|v| (1..=999_999_999).contains(v))
}

/// A satellite as clients write it; [`SatelliteInput::validate`] makes it [`SatelliteFields`].
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SatelliteInput {
    name: Option<String>,
    #[serde(default)]
    norad_id: Option<serde_json::Value>,
    #[serde(default)]
    cospar_id: Option<String>,
    mass_kg: Option<f64>,
    drag_coefficient: Option<f64>,
    area_high_m2: Option<f64>,
    area_low_m2: Option<f64>,
}

/// A satellite's validated fields.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SatelliteFields {
    /// Unique name, 1 to 64 characters.
    pub name: String,
    /// NORAD catalog number.
    pub norad_id: Option<i64>,
    /// COSPAR international designator (2026-001A).
    pub cospar_id: Option<String>,
    /// Mass [kg].
    pub mass_kg: f64,
    /// Drag coefficient.
    pub drag_coefficient: f64,
    /// Area in the high-drag attitude [m²].
    pub area_high_m2: f64,
    /// Area in the low-drag attitude [m²], smaller than the high one.
    pub area_low_m2: f64,
}

impl SatelliteFields {
    /// The LOW_DRAG drag ratio u = A_low / A_high (HIGH_DRAG is u = 1): the least drag the
    /// satellite can fly, and the lowest `u_min` a formation of it may plan with.
    #[must_use]
    pub fn area_ratio(&self) -> f64 {
        self.area_low_m2 / self.area_high_m2
    }

    /// C_d A_high / m [m²/kg].
    #[must_use]
    pub fn ballistic_m2_kg(&self) -> f64 {
        self.drag_coefficient * self.area_high_m2 / self.mass_kg
    }
}

impl SatelliteInput {
    /// Check every field; the first that fails is named.
    pub fn validate(self) -> Result<SatelliteFields, Invalid> {
        let required = |field: &str, v: Option<f64>| v.ok_or_else(|| Invalid::new(field, "is required"));
        let name = self
            .name
            .ok_or_else(|| Invalid::new("name", "is required"))?
            .trim()
            .to_owned();
        if name.is_empty() || name.chars().count() > 64 {
            return Err(Invalid::new("name", "must be 1 to 64 characters"));
        }
        super::check_printable("name", &name)?;
        let norad_id = self
            .norad_id
            .as_ref()
            .filter(|v| !v.is_null())
            .map(|v| {
                catalog_number(v).ok_or_else(|| {
                    Invalid::new(
                        "norad_id",
                        "must be a catalog number 1..999999999, as an integer, digits or TLE Alpha-5 (A0000 = 100000)",
                    )
                })
            })
            .transpose()?;
        let cospar_id = self
            .cospar_id
            .map(|c| c.trim().to_owned())
            .filter(|c| !c.is_empty());
        if let Some(c) = &cospar_id {
            let b = c.as_bytes();
            let ok = b.len() >= 9
                && b.len() <= 11
                && b[..4].iter().all(u8::is_ascii_digit)
                && b[4] == b'-'
                && b[5..8].iter().all(u8::is_ascii_digit)
                && b[8..].iter().all(u8::is_ascii_uppercase);
            if !ok {
                return Err(Invalid::new(
                    "cospar_id",
                    "must look like 2026-001A (year, launch number, piece)",
                ));
            }
        }
        let mass_kg = required("mass_kg", self.mass_kg)?;
        let drag_coefficient = required("drag_coefficient", self.drag_coefficient)?;
        let area_high_m2 = required("area_high_m2", self.area_high_m2)?;
        let area_low_m2 = required("area_low_m2", self.area_low_m2)?;
        for (field, v) in [
            ("mass_kg", mass_kg),
            ("drag_coefficient", drag_coefficient),
            ("area_high_m2", area_high_m2),
            ("area_low_m2", area_low_m2),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Invalid::new(field, format!("must be a positive number, got {v}")));
            }
        }
        if area_low_m2 >= area_high_m2 {
            return Err(Invalid::new(
                "area_low_m2",
                "must be smaller than area_high_m2 (the low-drag attitude)",
            ));
        }
        check_spacecraft(mass_kg, drag_coefficient, area_high_m2)?;
        Ok(SatelliteFields {
            name,
            norad_id,
            cospar_id,
            mass_kg,
            drag_coefficient,
            area_high_m2,
            area_low_m2,
        })
    }
}

/// A spacecraft's mass, drag coefficient and high-drag area that a satellite can have: finite,
/// positive and plausible, so a units slip (cm² for m², g for kg) or an absurd number (5e-324 kg)
/// is caught here and not in orbit.
pub fn check_spacecraft(mass_kg: f64, drag_coefficient: f64, area_high_m2: f64) -> Result<(), Invalid> {
    for (field, v) in [
        ("mass_kg", mass_kg),
        ("drag_coefficient", drag_coefficient),
        ("area_high_m2", area_high_m2),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Invalid::new(field, format!("must be a positive number, got {v}")));
        }
    }
    {
        // Free-molecular C_d lies near 2–2.5 (Vallado §8.6); satellites fly A/m from ~0.001 m²/kg
        // (dense spacecraft; the ISS 0.005) to ~0.2 (a CubeSat with a drag sail).
        let (mass_range, cd_range, am_range) = ((0.1, 1e6), (1.0, 4.0), (1e-4, 0.3));
        if !(mass_range.0..=mass_range.1).contains(&mass_kg) {
            return Err(Invalid::new(
                "mass_kg",
                format!("{mass_kg} kg is not a satellite's mass (0.1 kg to 1000 t); check the units"),
            ));
        }
        if !(cd_range.0..=cd_range.1).contains(&drag_coefficient) {
            return Err(Invalid::new(
                "drag_coefficient",
                format!(
                    "{drag_coefficient} is not a drag coefficient in free-molecular flow (expected 1–4, typically 2.2)"
                ),
            ));
        }
        let am = area_high_m2 / mass_kg;
        if !(am_range.0..=am_range.1).contains(&am) {
            return Err(Invalid::new(
                "area_high_m2",
                format!(
                    "area/mass = {am:.3} m²/kg is implausible for a satellite (expected {}–{} m²/kg); check the units (m², kg)",
                    am_range.0, am_range.1
                ),
            ));
        }
    }
    Ok(())
}

/// A stored satellite.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Satellite {
    /// Id.
    pub id: i64,
    /// Its fields.
    #[serde(flatten)]
    pub fields: SatelliteFields,
    /// Created.
    pub created_at: Epoch,
    /// Last changed.
    pub updated_at: Epoch,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_alpha5_catalog_numbers_follow_the_published_scheme() {
        // 18th SDS Alpha-5 definition: A0000 = 100000, H = 17, J = 18 (I skipped), P = 23 (O
        // skipped), Z9999 = 339999.
        assert_eq!(parse_alpha5("A0000"), Ok(100_000));
        assert_eq!(parse_alpha5("H5432"), Ok(175_432));
        assert_eq!(parse_alpha5("J0001"), Ok(180_001));
        assert_eq!(parse_alpha5("P0000"), Ok(230_000));
        assert_eq!(parse_alpha5("Z9999"), Ok(339_999));
        assert_eq!(parse_alpha5("25544"), Ok(25_544));
        assert!(parse_alpha5("I0000").is_err() && parse_alpha5("O1234").is_err());
        assert_eq!(catalog_number(&serde_json::json!("A0000")), Some(100_000));
        assert_eq!(catalog_number(&serde_json::json!(0)), None);
    }

    #[test]
    fn a_missing_or_bad_field_is_named() {
        let input = |v: serde_json::Value| serde_json::from_value::<SatelliteInput>(v).unwrap().validate();
        assert_eq!(
            input(serde_json::json!({"name": "x"})).unwrap_err().field,
            "mass_kg"
        );
        let e = input(
            serde_json::json!({"name": "x", "mass_kg": 1.5, "drag_coefficient": 2.2,
                                         "area_high_m2": 0.075, "area_low_m2": 0.1}),
        )
        .unwrap_err();
        assert_eq!(e.field, "area_low_m2");
        let e = input(serde_json::json!({"name": "x", "cospar_id": "98-067A"})).unwrap_err();
        assert_eq!(e.field, "cospar_id");
    }
}
