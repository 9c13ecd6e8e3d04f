//! CCSDS Orbit Ephemeris Message (OEM 2.0), KVN: one record per ephemeris data line, with its
//! segment's metadata. Positions in km and velocities in km/s (CCSDS 502.0-B-2 §5.2.4).

use flight_dynamics::Vector3;
use flight_dynamics::elements::CartesianState;

use super::{ParsedRecord, RecordError, to_teme};
use crate::model::tracking::RecordFormat;
use flight_dynamics::time::{Epoch, TimeScale};

#[derive(Debug, Default, Clone)]
struct Meta {
    object_name: Option<String>,
    object_id: Option<String>,
    center: Option<String>,
    frame: Option<String>,
    time_system: Option<String>,
}

/// Parse OEM KVN text.
#[must_use]
pub fn parse_oem_kvn(text: &str) -> Vec<Result<ParsedRecord, RecordError>> {
    let mut out = Vec::new();
    let mut meta = Meta::default();
    let mut in_meta = false;
    let mut in_cov = false;
    let mut seen_header = false;
    for (i, raw_line) in text.lines().enumerate() {
        let n = i + 1;
        let line = raw_line.trim();
        if line.is_empty() || line.starts_with("COMMENT") {
            continue;
        }
        let err = |field: &str, message: String| RecordError {
            line: n,
            column: None,
            field: Some(field.to_owned()),
            message,
        };
        match line {
            "META_START" => {
                in_meta = true;
                meta = Meta::default();
                continue;
            }
            "META_STOP" => {
                in_meta = false;
                for (field, v) in [("REF_FRAME", &meta.frame), ("TIME_SYSTEM", &meta.time_system)] {
                    if v.is_none() {
                        out.push(Err(err(field, "is required in the segment's metadata".into())));
                    }
                }
                if let Some(c) = &meta.center
                    && !c.eq_ignore_ascii_case("EARTH")
                {
                    out.push(Err(err(
                        "CENTER_NAME",
                        format!("only EARTH-centred ephemerides are accepted, got {c:?}"),
                    )));
                }
                continue;
            }
            "COVARIANCE_START" => {
                in_cov = true;
                continue;
            }
            "COVARIANCE_STOP" => {
                in_cov = false;
                continue;
            }
            _ => {}
        }
        if in_cov {
            continue;
        }
        if let Some((k, v)) = line.split_once('=') {
            let (k, v) = (k.trim().to_ascii_uppercase(), v.trim().to_owned());
            if k == "CCSDS_OEM_VERS" {
                seen_header = true;
            }
            if in_meta {
                match k.as_str() {
                    "OBJECT_NAME" => meta.object_name = Some(v),
                    "OBJECT_ID" => meta.object_id = Some(v),
                    "CENTER_NAME" => meta.center = Some(v),
                    "REF_FRAME" => meta.frame = Some(v),
                    "TIME_SYSTEM" => meta.time_system = Some(v),
                    _ => {}
                }
            }
            continue;
        }
        if !seen_header {
            out.push(Err(err(
                "CCSDS_OEM_VERS",
                "an OEM starts with CCSDS_OEM_VERS = 2.0".into(),
            )));
            seen_header = true;
        }
        // An ephemeris data line: epoch x y z vx vy vz [ax ay az].
        let parts: Vec<&str> = line.split_whitespace().collect();
        if parts.len() != 7 && parts.len() != 10 {
            out.push(Err(err(
                "ephemeris",
                format!(
                    "expected an epoch and 6 (or 9) numbers, got {} fields",
                    parts.len()
                ),
            )));
            continue;
        }
        let Some(frame) = meta.frame.clone() else {
            out.push(Err(err(
                "REF_FRAME",
                "data line outside a segment with metadata".into(),
            )));
            continue;
        };
        // Epochs are in the segment's time system; leap seconds come from the table.
        let Some(scale) = meta.time_system.as_deref().and_then(TimeScale::from_ccsds) else {
            out.push(Err(err(
                "TIME_SYSTEM",
                format!("UTC, TT, TAI or GPS are accepted, got {:?}", meta.time_system),
            )));
            continue;
        };
        let epoch = match Epoch::parse_in(parts[0], scale) {
            Ok(e) => e,
            Err(m) => {
                out.push(Err(RecordError {
                    line: n,
                    column: Some(1),
                    field: Some("epoch".into()),
                    message: m.to_string(),
                }));
                continue;
            }
        };
        let mut v = [0.0; 6];
        let mut bad = None;
        for (k, p) in parts[1..7].iter().enumerate() {
            match p.parse::<f64>() {
                Ok(x) if x.is_finite() => v[k] = x * 1e3,
                _ => bad = Some(k),
            }
        }
        if let Some(k) = bad {
            let col = raw_line.find(parts[k + 1]).map(|c| c + 1);
            out.push(Err(RecordError {
                line: n,
                column: col,
                field: Some(["x", "y", "z", "x_dot", "y_dot", "z_dot"][k].into()),
                message: format!("{:?} is not a number", parts[k + 1]),
            }));
            continue;
        }
        let s = CartesianState {
            r_m: Vector3::new(v[0], v[1], v[2]),
            v_m_s: Vector3::new(v[3], v[4], v[5]),
        };
        let state = match to_teme(&frame, &s, &epoch) {
            Ok(s) => s,
            Err(m) => {
                out.push(Err(err("REF_FRAME", m)));
                continue;
            }
        };
        let catalog = meta
            .object_id
            .as_deref()
            .filter(|id| id.chars().all(|c| c.is_ascii_digit()))
            .and_then(|id| id.parse().ok());
        let raw = format!(
            "OBJECT_NAME = {}\nOBJECT_ID = {}\nREF_FRAME = {frame}\nTIME_SYSTEM = {}\n{line}",
            meta.object_name.as_deref().unwrap_or(""),
            meta.object_id.as_deref().unwrap_or(""),
            meta.time_system.as_deref().unwrap_or("")
        );
        out.push(Ok(ParsedRecord {
            format: RecordFormat::Oem,
            raw,
            catalog,
            name: meta.object_name.clone(),
            epoch,
            frame,
            state,
            line: n,
        }));
    }
    out
}
