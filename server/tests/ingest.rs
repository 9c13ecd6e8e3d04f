#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Tracking parsers: the same element set in every format gives the same epoch and mean elements;
//! bad records are located by line, column and field.

use dragfleet::ingest::{self, ParsedRecord, tle::parse_tle_text};

/// Vallado et al. (AIAA 2006-6753) SGP4 verification set, ISS (25544).
const ISS: &str = "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927\n2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537\n";

/// The same elements as OMM fields (CCSDS 502.0-B-3 names; values copied from the TLE columns).
const FIELDS: [(&str, &str); 15] = [
    ("OBJECT_NAME", "ISS (ZARYA)"),
    ("OBJECT_ID", "1998-067A"),
    ("EPOCH", "2008-09-20T12:25:40.104192"),
    ("MEAN_MOTION", "15.72125391"),
    ("ECCENTRICITY", "0.0006703"),
    ("INCLINATION", "51.6416"),
    ("RA_OF_ASC_NODE", "247.4627"),
    ("ARG_OF_PERICENTER", "130.5360"),
    ("MEAN_ANOMALY", "325.0288"),
    ("EPHEMERIS_TYPE", "0"),
    ("CLASSIFICATION_TYPE", "U"),
    ("NORAD_CAT_ID", "25544"),
    ("ELEMENT_SET_NO", "292"),
    ("REV_AT_EPOCH", "56353"),
    ("BSTAR", "-0.11606e-4"),
];

fn one(mut v: Vec<Result<ParsedRecord, ingest::RecordError>>) -> ParsedRecord {
    assert_eq!(v.len(), 1);
    v.remove(0).unwrap()
}

fn omm_json_numbers() -> String {
    let mut o = serde_json::Map::new();
    for (k, v) in FIELDS {
        let val = match v.parse::<f64>() {
            Ok(x) if !["OBJECT_ID", "EPOCH"].contains(&k) => serde_json::json!(x),
            _ => serde_json::json!(v),
        };
        o.insert(k.into(), val);
    }
    o.insert("MEAN_MOTION_DOT".into(), serde_json::json!(-0.00002182));
    o.insert("MEAN_MOTION_DDOT".into(), serde_json::json!(0.0));
    serde_json::Value::Array(vec![serde_json::Value::Object(o)]).to_string()
}

#[test]
fn the_same_element_set_in_every_format_gives_the_same_state() {
    let tle = one(parse_tle_text(ISS));
    let json = one(ingest::parse_omm_json(&omm_json_numbers()));
    // Space-Track style: every value a string, epoch with a trailing Z.
    let strings: serde_json::Map<String, serde_json::Value> = FIELDS
        .iter()
        .map(|(k, v)| {
            (
                (*k).to_owned(),
                serde_json::json!(if *k == "EPOCH" {
                    format!("{v}Z")
                } else {
                    (*v).to_owned()
                }),
            )
        })
        .chain([
            ("MEAN_MOTION_DOT".to_owned(), serde_json::json!("-0.00002182")),
            ("MEAN_MOTION_DDOT".to_owned(), serde_json::json!("0")),
        ])
        .collect();
    let st = one(ingest::parse_omm_json(
        &serde_json::Value::Object(strings).to_string(),
    ));
    let kvn: String =
        std::iter::once("CCSDS_OMM_VERS = 3.0\nMEAN_ELEMENT_THEORY = SGP4\nREF_FRAME = TEME\n".to_owned())
            .chain(FIELDS.iter().map(|(k, v)| format!("{k} = {v}\n")))
            .chain(["MEAN_MOTION_DOT = -0.00002182 [rev/day**2]\nMEAN_MOTION_DDOT = 0.0\n".to_owned()])
            .collect();
    let kvn = one(ingest::parse_omm_kvn(&kvn));
    let xml_fields: String = FIELDS.iter().map(|(k, v)| format!("<{k}>{v}</{k}>")).collect();
    let xml = format!(
        "<?xml version=\"1.0\"?><ndm><omm id=\"CCSDS_OMM_VERS\" version=\"3.0\"><body><segment><data><meanElements>{xml_fields}<MEAN_MOTION_DOT>-0.00002182</MEAN_MOTION_DOT><MEAN_MOTION_DDOT>0</MEAN_MOTION_DDOT></meanElements></data></segment></body></omm></ndm>"
    );
    let xml = one(ingest::parse_omm_xml(&xml));
    for (what, r) in [
        ("omm json", &json),
        ("space-track json", &st),
        ("omm kvn", &kvn),
        ("omm xml", &xml),
    ] {
        // Epoch 08264.51782528 = 2008-09-20T12:25:40.104192Z to the TLE's 1e-8 day (0.9 ms).
        assert!(
            (r.epoch.unix_us() - tle.epoch.unix_us()).abs() < 1_000,
            "{what}: epoch {} vs {}",
            r.epoch,
            tle.epoch
        );
        for k in 0..3 {
            // Same SGP4 elements → the same state to the epoch rounding (< 1 cm at 7.7 km/s × 1 ms).
            assert!((r.state.r_m[k] - tle.state.r_m[k]).abs() < 10.0, "{what}: r[{k}]");
        }
        assert_eq!(r.catalog, Some(25544), "{what}");
    }
}

#[test]
fn bad_tle_records_are_located_and_the_rest_survive() {
    let bad_cs = ISS.replace("0  2927", "0  2920");
    let short = "1 25544U 98067A   08264.51782528\n2 25544  51.6416\n";
    let text = format!("{ISS}{bad_cs}{short}{ISS}");
    let out = parse_tle_text(&text);
    assert_eq!(out.len(), 4);
    assert!(out[0].is_ok() && out[3].is_ok());
    let e = out[1].as_ref().unwrap_err();
    assert_eq!(
        (e.line, e.column, e.field.as_deref()),
        (3, Some(69), Some("checksum"))
    );
    let e = out[2].as_ref().unwrap_err();
    assert_eq!((e.line, e.field.as_deref()), (5, Some("line")));
}

#[test]
fn an_omm_missing_a_field_names_it() {
    let text = omm_json_numbers().replace("\"MEAN_MOTION\"", "\"MEAN_MOTON\"");
    let out = ingest::parse_omm_json(&text);
    let e = out[0].as_ref().unwrap_err();
    assert_eq!(e.field.as_deref(), Some("MEAN_MOTION"), "{e:?}");
}

#[test]
fn oem_lines_become_states_in_km_and_frames_are_checked() {
    let oem = "CCSDS_OEM_VERS = 2.0\nCREATION_DATE = 2026-12-01T00:00:00\nORIGINATOR = TEST\nMETA_START\nOBJECT_NAME = CUBE-A\nOBJECT_ID = 90001\nCENTER_NAME = EARTH\nREF_FRAME = EME2000\nTIME_SYSTEM = UTC\nSTART_TIME = 2026-12-01T00:00:00\nSTOP_TIME = 2026-12-01T00:01:00\nMETA_STOP\n2026-12-01T00:00:00.000 6818.137 0.0 0.0 0.0 4.7594 5.9836\n2026-12-01T00:01:00.000 6815.0 285.0 358.0 -0.31 4.75 5.98\n";
    let out = ingest::oem::parse_oem_kvn(oem);
    assert_eq!(out.len(), 2);
    let r = out[0].as_ref().unwrap();
    assert_eq!(
        (r.catalog, r.name.as_deref(), r.frame.as_str()),
        (Some(90001), Some("CUBE-A"), "EME2000")
    );
    // km → m: |r| = 6818.137 km whatever the rotation to TEME.
    let rn = (r.state.r_m[0].powi(2) + r.state.r_m[1].powi(2) + r.state.r_m[2].powi(2)).sqrt();
    assert!((rn - 6_818_137.0).abs() < 1e-3, "{rn}");
    let bad = oem.replace("REF_FRAME = EME2000", "REF_FRAME = MARS_FIXED");
    let out = ingest::oem::parse_oem_kvn(&bad);
    assert!(
        out.iter()
            .all(|r| r.as_ref().is_err_and(|e| e.field.as_deref() == Some("REF_FRAME")))
    );
}
