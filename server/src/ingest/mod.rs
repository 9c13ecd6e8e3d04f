//! Tracking ingest: parse each supported format into records (epoch, state in J2000, identity),
//! one result per record so that one bad record never sinks the batch, then mean elements.
//!
//! Frames accepted: TEME (TLE/OMM by definition, and in OEM/GPS), GCRF / EME2000 / ICRF / J2000
//! (precessed to the epoch) and ITRF (rotated by GMST, polar motion ignored). Mean elements are
//! computed in TEME of each record's epoch, whose z axis is the Earth's spin axis (where the zonal
//! field is axisymmetric); between records days apart that frame moves by ~0.05″.
//! TLE and OMM are SGP4 (Kozai/Brouwer) mean elements, never osculating: they are turned into an
//! osculating state at their epoch by SGP4 itself, and then into dragfleet's mean elements by
//! the simulator's definition (one-orbit averaging in the J2..J6 field), so every source agrees.

pub mod oem;
pub mod physics;
pub mod tle;

use serde::Serialize;
use serde_json::Value;

use flight_dynamics::Vector3;
use flight_dynamics::elements::CartesianState;
use flight_dynamics::frames::{itrf_to_teme, j2000_to_teme};
use flight_dynamics::mean_elements::{AveragingSettings, MeanElements, mean_elements};

use crate::model::Epoch;
use crate::model::satellite::catalog_number;
use crate::model::tracking::RecordFormat;

/// The formats a tracking upload comes in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyFormat {
    /// TLE / 3LE text.
    Tle,
    /// CCSDS OMM in JSON (CelesTrak's numbers or Space-Track's strings).
    OmmJson,
    /// CCSDS OMM in KVN.
    OmmKvn,
    /// CCSDS OMM in XML.
    OmmXml,
    /// CCSDS OEM 2.0 in KVN.
    Oem,
    /// dragfleet's GPS state-vector JSON.
    Gps,
}

crate::model::named_enum!(BodyFormat {
    Tle => "tle",
    OmmJson => "omm",
    OmmKvn => "omm-kvn",
    OmmXml => "omm-xml",
    Oem => "oem",
    Gps => "gps",
});

impl BodyFormat {
    /// A format by the name an upload gives it (`?format=`), aliases included.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        match name.to_ascii_lowercase().as_str() {
            "tle" | "3le" => Some(Self::Tle),
            "omm" | "omm-json" => Some(Self::OmmJson),
            "omm-kvn" => Some(Self::OmmKvn),
            "omm-xml" => Some(Self::OmmXml),
            "oem" | "oem-kvn" => Some(Self::Oem),
            "gps" | "gps-json" => Some(Self::Gps),
            _ => None,
        }
    }

    /// Every record of `text` in this format, each parsed or rejected on its own.
    #[must_use]
    pub fn parse(self, text: &str) -> Vec<Result<ParsedRecord, RecordError>> {
        match self {
            Self::Tle => tle::parse_tle_text(text),
            Self::OmmJson => parse_omm_json(text),
            Self::OmmKvn => parse_omm_kvn(text),
            Self::OmmXml => parse_omm_xml(text),
            Self::Oem => oem::parse_oem_kvn(text),
            Self::Gps => parse_gps_json(text),
        }
    }
}

/// Every record of an upload `text` in `format`, parsed and held to the physics (text without
/// control characters, an epoch the service clock at `now` can believe, a bound orbit in the drag
/// model's range) with its mean elements: the whole of what tracking ingest reads from a body
/// before storage, one result per record. The fuzz targets (`fuzz/`) drive this same function.
#[must_use]
pub fn read_checked(
    format: BodyFormat,
    text: &str,
    now: Epoch,
) -> Vec<Result<(ParsedRecord, MeanElements), RecordError>> {
    format
        .parse(text)
        .into_iter()
        .map(|r| r.and_then(|p| check_record(p, now)))
        .collect()
}

/// One parsed record held to the physics ([`read_checked`]), with its mean elements.
pub fn check_record(p: ParsedRecord, now: Epoch) -> Result<(ParsedRecord, MeanElements), RecordError> {
    physics::check_text(&p)?;
    physics::check_epoch(&p, now)?;
    physics::check_state(&p)?;
    let m = mean_of(&p)?;
    physics::check_mean(&p, &m)?;
    Ok((p, m))
}

/// Where and why a record was rejected.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct RecordError {
    /// 1-based line of the record's start in the posted text (for JSON: the array index + 1).
    pub line: usize,
    /// 1-based column, where it applies.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub column: Option<usize>,
    /// The offending field.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub field: Option<String>,
    /// What is wrong.
    pub message: String,
}

/// A parsed record before storage.
#[derive(Debug, Clone, PartialEq)]
pub struct ParsedRecord {
    /// What kind of record it is.
    pub format: RecordFormat,
    /// The record verbatim.
    pub raw: String,
    /// Catalog number, if the record carries one.
    pub catalog: Option<i64>,
    /// Object name, if the record carries one.
    pub name: Option<String>,
    /// Epoch.
    pub epoch: Epoch,
    /// Frame of the original data.
    pub frame: String,
    /// Osculating state at the epoch in TEME of the epoch.
    pub state: CartesianState,
    /// Line of the record in the posted text.
    pub line: usize,
}

/// A state given in `frame` at `epoch` → TEME of the epoch (≈ mean equator and equinox of date):
/// the frame whose z axis is the Earth's spin axis, in which the zonal field the mean elements are
/// averaged in is axisymmetric, and the frame of TLE/OMM.
pub fn to_teme(frame: &str, s: &CartesianState, epoch: &Epoch) -> Result<CartesianState, String> {
    match frame.to_ascii_uppercase().as_str() {
        "GCRF" | "EME2000" | "ICRF" | "J2000" => Ok(j2000_to_teme(s, epoch)),
        "TEME" => Ok(*s),
        "ITRF" | "ITRF93" | "ITRF2000" | "ITRF2008" | "ITRF2014" | "ITRF2020" => Ok(itrf_to_teme(s, epoch)),
        other => Err(format!(
            "frame {other:?} is not accepted; use TEME, GCRF, EME2000 or ITRF"
        )),
    }
}

/// The osculating state of SGP4 elements at their epoch (TEME).
pub(crate) fn sgp4_state(
    e: &sgp4::Elements,
    format: RecordFormat,
    raw: String,
    catalog: Option<i64>,
    name: Option<String>,
    line: usize,
) -> Result<ParsedRecord, RecordError> {
    let err = |m: String| RecordError {
        line,
        column: None,
        field: Some("elements".into()),
        message: m,
    };
    physics::check_sgp4_elements(e, format, line)?;
    let constants =
        // Element sets are fitted with SGP4's WGS-72 constants (and AFSPC's sidereal time): propagate
        // with them; the crate's default (WGS-84) puts the epoch state 15–40 m off.
        sgp4::Constants::from_elements_afspc_compatibility_mode(e)
            .map_err(|x| err(format!("SGP4 cannot use these elements: {x}")))?;
    let p = constants
        .propagate(sgp4::MinutesSinceEpoch(0.0))
        .map_err(|x| err(format!("SGP4 failed at the epoch: {x}")))?;
    let epoch = Epoch::from_unix_us(e.datetime.and_utc().timestamp_micros());
    let teme = CartesianState {
        r_m: Vector3::from(p.position.map(|v| v * 1e3)),
        v_m_s: Vector3::from(p.velocity.map(|v| v * 1e3)),
    };
    let state = to_teme("TEME", &teme, &epoch).map_err(err)?;
    Ok(ParsedRecord {
        format,
        raw,
        catalog,
        name,
        epoch,
        frame: "TEME".into(),
        state,
        line,
    })
}

/// dragfleet mean elements of a parsed record.
pub fn mean_of(r: &ParsedRecord) -> Result<MeanElements, RecordError> {
    mean_elements(&r.state, &AveragingSettings::default()).map_err(|e| RecordError {
        line: r.line,
        column: None,
        field: Some("state".into()),
        message: format!("no mean elements: {e} (is the orbit above the atmosphere model's floor?)"),
    })
}

fn items(v: Value, key: &str) -> Vec<Value> {
    match v {
        Value::Array(a) => a,
        Value::Object(mut o) if o.contains_key(key) => match o.remove(key) {
            Some(Value::Array(a)) => a,
            Some(other) => vec![other],
            None => vec![],
        },
        other => vec![other],
    }
}

/// The OMM fields SGP4 reads as numbers (Space-Track sends them as strings).
const OMM_NUMBER_KEYS: [&str; 13] = [
    "MEAN_MOTION",
    "ECCENTRICITY",
    "INCLINATION",
    "RA_OF_ASC_NODE",
    "ARG_OF_PERICENTER",
    "MEAN_ANOMALY",
    "EPHEMERIS_TYPE",
    "NORAD_CAT_ID",
    "ELEMENT_SET_NO",
    "REV_AT_EPOCH",
    "BSTAR",
    "MEAN_MOTION_DOT",
    "MEAN_MOTION_DDOT",
];

/// The OMM text fields SGP4 reads; every other field (COMMENT, DECAY_DATE, …) stays in the
/// verbatim record only.
const OMM_TEXT_KEYS: [&str; 4] = ["OBJECT_NAME", "OBJECT_ID", "EPOCH", "CLASSIFICATION_TYPE"];

/// A JSON document, or where its syntax breaks.
fn parse_json(text: &str) -> Result<Value, RecordError> {
    serde_json::from_str(text).map_err(|e| RecordError {
        line: e.line(),
        column: Some(e.column()),
        field: None,
        message: format!("invalid JSON: {e}"),
    })
}

/// OMM in JSON: CelesTrak's numbers or Space-Track's strings, one object or an array.
pub fn parse_omm_json(text: &str) -> Vec<Result<ParsedRecord, RecordError>> {
    let v = match parse_json(text) {
        Ok(v) => v,
        Err(e) => return vec![Err(e)],
    };
    items(v, "omm")
        .into_iter()
        .enumerate()
        .map(|(i, item)| omm_object(item, i + 1))
        .collect()
}

/// One OMM as key → value pairs (from JSON, KVN or XML), `line` for error reports.
pub fn omm_from_pairs(
    pairs: Vec<(String, String)>,
    raw: String,
    line: usize,
) -> Result<ParsedRecord, RecordError> {
    let mut o = serde_json::Map::new();
    for (k, v) in pairs {
        o.insert(k, Value::String(v));
    }
    omm_object_raw(o, raw, line)
}

fn omm_object(item: Value, line: usize) -> Result<ParsedRecord, RecordError> {
    let raw = item.to_string();
    let Value::Object(o) = item else {
        return Err(RecordError {
            line,
            column: None,
            field: None,
            message: "an OMM must be a JSON object".into(),
        });
    };
    omm_object_raw(o, raw, line)
}

fn omm_object_raw(
    o: serde_json::Map<String, Value>,
    raw: String,
    line: usize,
) -> Result<ParsedRecord, RecordError> {
    let err = |field: &str, message: String| RecordError {
        line,
        column: None,
        field: Some(field.to_owned()),
        message,
    };
    let mut norm = serde_json::Map::new();
    for (k, v) in o {
        let key = k.to_ascii_uppercase();
        if key == "REF_FRAME" {
            if let Some(frame) = v.as_str()
                && !frame.eq_ignore_ascii_case("TEME")
            {
                return Err(err(
                    "REF_FRAME",
                    format!("SGP4 mean elements are in TEME, got {frame:?}"),
                ));
            }
            continue;
        }
        if !OMM_NUMBER_KEYS.contains(&key.as_str()) && !OMM_TEXT_KEYS.contains(&key.as_str()) {
            continue;
        }
        let v = match v {
            Value::String(s) if OMM_NUMBER_KEYS.contains(&key.as_str()) => {
                let t = s.trim();
                if let Ok(i) = t.parse::<i64>() {
                    Value::from(i)
                } else if let Ok(f) = t.parse::<f64>() {
                    Value::from(f)
                } else {
                    return Err(err(&key, format!("{t:?} is not a number")));
                }
            }
            Value::String(s) if key == "EPOCH" => Value::String(s.trim().trim_end_matches('Z').to_owned()),
            // Counters SGP4 reads as integers may come as 25544.0.
            Value::Number(n)
                if ["NORAD_CAT_ID", "ELEMENT_SET_NO", "REV_AT_EPOCH", "EPHEMERIS_TYPE"]
                    .contains(&key.as_str())
                    && n.as_i64().is_none() =>
            {
                match n.as_f64().filter(|f| f.fract() == 0.0 && *f >= 0.0) {
                    Some(f) => Value::from(f as i64),
                    None => return Err(err(&key, format!("{n} is not a whole number"))),
                }
            }
            other => other,
        };
        norm.insert(key, v);
    }
    if let Some(frame) = norm.get("REF_FRAME").and_then(Value::as_str)
        && !frame.eq_ignore_ascii_case("TEME")
    {
        return Err(err(
            "REF_FRAME",
            format!("SGP4 mean elements are in TEME, got {frame:?}"),
        ));
    }
    for key in [
        "EPOCH",
        "MEAN_MOTION",
        "ECCENTRICITY",
        "INCLINATION",
        "RA_OF_ASC_NODE",
        "ARG_OF_PERICENTER",
        "MEAN_ANOMALY",
    ] {
        if !norm.contains_key(key) {
            return Err(err(key, "is required".into()));
        }
    }
    let catalog = norm.get("NORAD_CAT_ID").and_then(Value::as_i64);
    let name = norm.get("OBJECT_NAME").and_then(Value::as_str).map(str::to_owned);
    if let Some(epoch) = norm.get("EPOCH").and_then(Value::as_str)
        && let Err(e) = Epoch::parse(epoch)
    {
        return Err(err("EPOCH", e.to_string()));
    }
    // Fill the optional SGP4 fields OMMs may leave out.
    for (k, d) in [
        ("NORAD_CAT_ID", Value::from(0)),
        ("ELEMENT_SET_NO", Value::from(999)),
        ("REV_AT_EPOCH", Value::from(0)),
        ("BSTAR", Value::from(0.0)),
        ("MEAN_MOTION_DOT", Value::from(0.0)),
        ("MEAN_MOTION_DDOT", Value::from(0.0)),
        ("EPHEMERIS_TYPE", Value::from(0)),
        ("CLASSIFICATION_TYPE", Value::from("U")),
    ] {
        norm.entry(k).or_insert(d);
    }
    let elements: sgp4::Elements = serde_json::from_value(Value::Object(norm))
        .map_err(|e| err("elements", format!("not a usable OMM: {e}")))?;
    sgp4_state(&elements, RecordFormat::Omm, raw, catalog, name, line)
}

/// dragfleet's GPS state-vector JSON: one object, an array, or `{"states": [...]}`, each
/// `{"norad_id" | "name", "epoch": ISO 8601 UTC, "frame": "GCRF"|"EME2000"|"TEME"|"ITRF",
/// "position_m": [x, y, z], "velocity_m_s": [vx, vy, vz]}`.
pub fn parse_gps_json(text: &str) -> Vec<Result<ParsedRecord, RecordError>> {
    let v = match parse_json(text) {
        Ok(v) => v,
        Err(e) => return vec![Err(e)],
    };
    items(v, "states")
        .into_iter()
        .enumerate()
        .map(|(i, item)| gps_object(&item, i + 1))
        .collect()
}

fn gps_object(item: &Value, line: usize) -> Result<ParsedRecord, RecordError> {
    let err = |field: &str, message: &str| RecordError {
        line,
        column: None,
        field: Some(field.to_owned()),
        message: message.to_owned(),
    };
    let vec3 = |key: &str| -> Result<[f64; 3], RecordError> {
        let a = item
            .get(key)
            .and_then(Value::as_array)
            .ok_or_else(|| err(key, "must be an array of 3 numbers"))?;
        if a.len() != 3 {
            return Err(err(key, "must be an array of 3 numbers"));
        }
        let mut out = [0.0; 3];
        for (o, x) in out.iter_mut().zip(a) {
            *o = x
                .as_f64()
                .filter(|v| v.is_finite())
                .ok_or_else(|| err(key, "must be an array of 3 numbers"))?;
        }
        Ok(out)
    };
    let epoch = item
        .get("epoch")
        .and_then(Value::as_str)
        .ok_or_else(|| err("epoch", "is required (ISO 8601 UTC)"))?;
    let epoch = Epoch::parse(epoch).map_err(|m| err("epoch", &m.to_string()))?;
    let frame = item
        .get("frame")
        .and_then(Value::as_str)
        .unwrap_or("GCRF")
        .to_owned();
    let s = CartesianState {
        r_m: Vector3::from(vec3("position_m")?),
        v_m_s: Vector3::from(vec3("velocity_m_s")?),
    };
    let r = s.r_m.norm();
    if !(6.4e6..5e7).contains(&r) {
        return Err(err(
            "position_m",
            "is not an Earth orbit (|r| must be 6400–50000 km, in metres)",
        ));
    }
    let state = to_teme(&frame, &s, &epoch).map_err(|m| err("frame", &m))?;
    let catalog = item
        .get("norad_id")
        .map(|v| catalog_number(v).ok_or_else(|| err("norad_id", "must be a catalog number")))
        .transpose()?;
    let name = item.get("name").and_then(Value::as_str).map(str::to_owned);
    if catalog.is_none() && name.is_none() {
        return Err(err(
            "norad_id",
            "a state needs norad_id or name to find its satellite",
        ));
    }
    Ok(ParsedRecord {
        format: RecordFormat::Gps,
        raw: item.to_string(),
        catalog,
        name,
        epoch,
        frame,
        state,
        line,
    })
}

/// OMM in KVN (CCSDS 502.0-B-3 §4): `KEY = value` lines; each `CCSDS_OMM_VERS` starts a message.
pub fn parse_omm_kvn(text: &str) -> Vec<Result<ParsedRecord, RecordError>> {
    let mut out = Vec::new();
    let mut pairs: Vec<(String, String)> = Vec::new();
    let mut raw = String::new();
    let mut start = 0usize;
    let flush = |pairs: &mut Vec<(String, String)>, raw: &mut String, start: usize, out: &mut Vec<_>| {
        if !pairs.is_empty() {
            out.push(omm_from_pairs(std::mem::take(pairs), std::mem::take(raw), start));
        }
    };
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.is_empty() || t.starts_with("COMMENT") || t == "META_START" || t == "META_STOP" {
            if !t.is_empty() && !pairs.is_empty() {
                raw.push_str(line);
                raw.push('\n');
            }
            continue;
        }
        let Some((k, v)) = t.split_once('=') else {
            out.push(Err(RecordError {
                line: i + 1,
                column: Some(1),
                field: None,
                message: "expected KEY = value".into(),
            }));
            continue;
        };
        let (k, v) = (k.trim().to_ascii_uppercase(), v.trim());
        // Values may carry units in brackets: "15.5 [rev/day]".
        let v = v.split(" [").next().unwrap_or(v).trim().to_owned();
        if k == "CCSDS_OMM_VERS" {
            flush(&mut pairs, &mut raw, start, &mut out);
            start = i + 1;
        } else if pairs.is_empty() && raw.is_empty() {
            start = i + 1;
        }
        raw.push_str(line);
        raw.push('\n');
        pairs.push((k, v));
    }
    flush(&mut pairs, &mut raw, start, &mut out);
    if out.is_empty() {
        out.push(Err(RecordError {
            line: 1,
            column: None,
            field: None,
            message: "no OMM found (expected CCSDS_OMM_VERS = 3.0 …)".into(),
        }));
    }
    out
}

/// OMM in XML (CCSDS NDM/XML): every `<omm>` element (alone or inside `<ndm>`), its leaf
/// elements read as key/value pairs. A small scanner: OMM leaves carry no attributes that matter
/// here (units are implied by the standard).
///
/// One pass over the text: every byte is looked at a bounded number of times (the lowered copy,
/// the search for each `<omm`/`</omm>`, one walk of each block's tags, and a running line count),
/// so the work is linear in the input — `<omm></omm>` repeated n times costs O(n), not O(n²).
pub fn parse_omm_xml(text: &str) -> Vec<Result<ParsedRecord, RecordError>> {
    parse_omm_xml_counted(text, &mut 0)
}

/// [`parse_omm_xml`], adding to `work` the bytes the scanner stepped over (a count that shows the
/// reader linear in its input without timing it).
pub fn parse_omm_xml_counted(text: &str, work: &mut usize) -> Vec<Result<ParsedRecord, RecordError>> {
    let mut out = Vec::new();
    let lower = text.to_ascii_lowercase();
    *work += text.len();
    let mut pos = 0;
    // Lines counted up to `counted` so far: each record's line is found from the previous one's.
    let (mut counted, mut line_no) = (0usize, 1usize);
    while let Some(s) = lower[pos..].find("<omm").map(|p| p + pos) {
        *work += s - pos;
        let newlines = text.as_bytes()[counted..s]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        *work += s - counted;
        line_no += newlines;
        counted = s;
        let line = line_no;
        let Some(e) = lower[s..].find("</omm>").map(|p| p + s) else {
            out.push(Err(RecordError {
                line,
                column: None,
                field: None,
                message: "<omm> is not closed".into(),
            }));
            break;
        };
        *work += e + 6 - s;
        let block = &text[s..e + 6];
        out.push(omm_from_pairs(xml_leaves(block, work), block.to_owned(), line));
        pos = e + 6;
    }
    if out.is_empty() {
        out.push(Err(RecordError {
            line: 1,
            column: None,
            field: None,
            message: "no <omm> element found".into(),
        }));
    }
    out
}

/// The leaf elements `<NAME …>value</NAME>` of one block, in one forward walk: an element whose
/// content holds another tag is a container and is entered, not searched past.
fn xml_leaves(block: &str, work: &mut usize) -> Vec<(String, String)> {
    let mut pairs = Vec::new();
    let mut q = 0;
    while let Some(open) = block[q..].find('<').map(|p| p + q) {
        let Some(close) = block[open..].find('>').map(|p| p + open) else {
            *work += block.len() - q;
            break;
        };
        *work += close + 1 - q;
        let tag = &block[open + 1..close];
        q = close + 1;
        if tag.starts_with('/') || tag.starts_with('?') || tag.starts_with('!') || tag.ends_with('/') {
            continue;
        }
        let name = tag.split_whitespace().next().unwrap_or("");
        // The content runs to the next '<': a leaf when that is its own end tag.
        let next = block[q..].find('<').map_or(block.len(), |p| p + q);
        *work += next - q;
        let rest = &block[next..];
        if rest.len() > name.len() + 2
            && rest.as_bytes()[1] == b'/'
            && rest[2..].starts_with(name)
            && rest[2 + name.len()..].starts_with('>')
        {
            let value = &block[q..next];
            pairs.push((name.to_ascii_uppercase(), value.trim().to_owned()));
            q = next + name.len() + 3;
        }
    }
    pairs
}
