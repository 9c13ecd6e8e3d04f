#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Tracking ingest through the operations, on both backends: one report line per record (bad
//! ones located, the rest stored), duplicates recognised, the stored states and their mean
//! elements against Kepler and the element set itself.

mod common;

use std::sync::Arc;
use std::sync::atomic::Ordering;

use serde_json::json;

use common::world::{MU, R0, cubesat, gps};
use dragfleet::ingest::BodyFormat;
use dragfleet::model::satellite::SatelliteInput;
use dragfleet::model::tracking::RecordFormat;
use dragfleet::ops::tracking::RecordStatus;
use dragfleet::ops::{Context, OpsError, satellites, tracking};
use dragfleet::storage::Storage;

/// Vallado's SGP4 verification ISS element set (Vallado et al., "Revisiting Spacetrack Report #3",
/// AIAA 2006-6753, test case 25544), checksums as published.
const ISS_3LE: &str = "ISS (ZARYA)\n1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927\n2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537\n";

async fn with_satellites(store: Arc<dyn Storage>) -> (Context, i64) {
    let ctx = Context::new(store);
    let sat = |v| serde_json::from_value::<SatelliteInput>(v).unwrap();
    let iss = satellites::create(&ctx, sat(cubesat("ISS (ZARYA)", 25544)), &common::world::seeder())
        .await
        .unwrap();
    for (n, norad) in [("cube-a", 70001), ("cube-b", 70002)] {
        satellites::create(&ctx, sat(cubesat(n, norad)), &common::world::seeder())
            .await
            .unwrap();
    }
    (ctx, iss.id)
}

async fn a_batch_reports_every_record_and_stores_the_good_ones(store: Arc<dyn Storage>) {
    let (ctx, _) = with_satellites(store).await;
    let bad_checksum = ISS_3LE.replace("0  2927", "0  2928");
    let unknown = "1 99999U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2922\n2 99999  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563532\n";
    let batch = format!("{ISS_3LE}{bad_checksum}{unknown}");
    let r = tracking::ingest(&ctx, batch, BodyFormat::Tle, None, &common::world::seeder())
        .await
        .unwrap();
    assert_eq!((r.accepted, r.duplicate, r.rejected), (1, 0, 2), "{r:?}");
    let rejected: Vec<_> = r
        .records
        .iter()
        .filter(|x| x.status == RecordStatus::Rejected)
        .collect();
    let e0 = rejected[0].error.as_ref().unwrap();
    assert_eq!((e0.field.as_deref(), e0.column), (Some("checksum"), Some(69)));
    assert_eq!(e0.line, 5, "line 2 of the second set is line 5 of the body");
    assert_eq!(
        rejected[1].error.as_ref().unwrap().field.as_deref(),
        Some("satellite")
    );
    assert_eq!(ctx.metrics.ingested_records.load(Ordering::Relaxed), 1);
    assert_eq!(ctx.metrics.rejected_records.load(Ordering::Relaxed), 2);
    // Re-posting creates nothing.
    let again = tracking::ingest(
        &ctx,
        ISS_3LE.into(),
        BodyFormat::Tle,
        None,
        &common::world::seeder(),
    )
    .await
    .unwrap();
    assert_eq!((again.accepted, again.duplicate), (0, 1));
    assert_eq!(again.records[0].record_id, r.records[0].record_id);
}

async fn the_stored_state_has_the_element_sets_epoch_and_mean_elements(store: Arc<dyn Storage>) {
    let (ctx, iss) = with_satellites(store).await;
    tracking::ingest(
        &ctx,
        ISS_3LE.into(),
        BodyFormat::Tle,
        None,
        &common::world::seeder(),
    )
    .await
    .unwrap();
    let at = |s: &str| dragfleet::model::Epoch::parse(s).unwrap();
    let st = tracking::states(
        &ctx,
        iss,
        Some(at("2008-09-01T00:00:00Z")),
        Some(at("2008-10-01T00:00:00Z")),
    )
    .await
    .unwrap();
    assert_eq!(st.len(), 1);
    // Epoch 08264.51782528 = 2008-09-20 12:25:40.104 UTC (day 264 of 2008 is 20 September).
    assert!(
        st[0].epoch.to_string().starts_with("2008-09-20T12:25:40.10"),
        "{}",
        st[0].epoch
    );
    assert_eq!(st[0].format, RecordFormat::Tle);
    // Mean motion 15.72125391 rev/day → a ≈ 6730.9 km (Kepler's third law with SGP4's Kozai
    // mean motion); dragfleet's mean a agrees within 2 km.
    let n = 15.721_253_91 * std::f64::consts::TAU / 86_400.0;
    let kepler_m = (MU / (n * n)).cbrt();
    assert!((st[0].mean_elements.a_m - kepler_m).abs() < 2e3, "{:?}", st[0]);
    // Mean i in TEME of the epoch: the TLE's 51.6416° (Kozai mean) within 0.01° (our one-orbit
    // mean differs from SGP4's by O(J2) terms far smaller than that).
    assert!((st[0].mean_elements.inclination_deg - 51.6416).abs() < 0.01);
    // Outside the window, nothing; a window ending before it starts is refused.
    let none = tracking::states(&ctx, iss, Some(at("2009-01-01T00:00:00Z")), None)
        .await
        .unwrap();
    assert!(none.is_empty());
    let e = tracking::states(
        &ctx,
        iss,
        Some(at("2009-01-01T00:00:00Z")),
        Some(at("2008-01-01T00:00:00Z")),
    )
    .await
    .unwrap_err();
    assert!(
        matches!(&e, OpsError::Invalid { field, .. } if field == "from"),
        "{e:?}"
    );
}

async fn gps_states_keep_their_source_and_frame(store: Arc<dyn Storage>) {
    let (ctx, _) = with_satellites(store).await;
    let body = json!({"states": [gps(70001, "2026-12-01T00:00:00Z", R0, 0.0), gps(70002, "2026-12-01T00:00:00Z", R0 - 100.0, 0.0)]});
    let r = tracking::ingest(
        &ctx,
        body.to_string(),
        BodyFormat::Gps,
        Some("test".into()),
        &common::world::seeder(),
    )
    .await
    .unwrap();
    assert_eq!(r.accepted, 2, "{r:?}");
    let a = satellites::list(&ctx)
        .await
        .unwrap()
        .into_iter()
        .find(|s| s.fields.name == "cube-a")
        .unwrap();
    let st = tracking::states(&ctx, a.id, None, None).await.unwrap();
    assert_eq!(
        (st[0].source.as_deref(), st[0].frame.as_str()),
        (Some("test"), "GCRF")
    );
    assert_eq!(st[0].format, RecordFormat::Gps);
}

async fn a_record_without_its_fields_is_rejected_and_an_empty_upload_is_one_rejection_naming_the_body(
    store: Arc<dyn Storage>,
) {
    let (ctx, _) = with_satellites(store).await;
    let r = tracking::ingest(
        &ctx,
        "{\"epoch\": 3}".into(),
        BodyFormat::Gps,
        None,
        &common::world::seeder(),
    )
    .await
    .unwrap();
    assert_eq!(r.rejected, 1, "{r:?}");
    // Nothing to read: a report of one rejection naming the body (the API answers it 422).
    let r = tracking::ingest(
        &ctx,
        "\n\n".into(),
        BodyFormat::Tle,
        None,
        &common::world::seeder(),
    )
    .await
    .unwrap();
    assert!(r.nothing_read(), "{r:?}");
    assert_eq!(
        r.records[0].error.as_ref().and_then(|e| e.field.as_deref()),
        Some("body"),
        "{r:?}"
    );
}

/// The states list as the API sends it, parsed.
async fn states_json(ctx: &Context, id: i64) -> serde_json::Value {
    serde_json::from_slice(&tracking::states_json(ctx, id, None, None).await.unwrap()).unwrap()
}

async fn the_rendered_states_list_follows_every_change_to_the_records_from_any_process(
    store: Arc<dyn Storage>,
) {
    let (ctx, iss) = with_satellites(store.clone()).await;
    // A second service on the same database (another process, as behind a load balancer):
    // its writes must reach the first one's rendered lists.
    let other = Context::new(store);
    let r = tracking::ingest(
        &ctx,
        ISS_3LE.into(),
        BodyFormat::Tle,
        None,
        &common::world::seeder(),
    )
    .await
    .unwrap();
    let id = r.records[0].record_id.unwrap();
    let fresh = |ctx: &Context| {
        let ctx = ctx.clone();
        async move { serde_json::to_value(tracking::states(&ctx, iss, None, None).await.unwrap()).unwrap() }
    };
    assert_eq!(states_json(&ctx, iss).await, fresh(&ctx).await);
    // Asked again with nothing changed: the same rendering, not a new one.
    let (a, b) = (
        tracking::states_json(&ctx, iss, None, None).await.unwrap(),
        tracking::states_json(&ctx, iss, None, None).await.unwrap(),
    );
    assert_eq!(a.as_ptr(), b.as_ptr(), "kept, not rendered twice");
    // Quarantined and released by the other service, then a second record from it.
    let reason = tracking::QuarantineInput {
        reason: Some("ranging says otherwise".into()),
    };
    tracking::quarantine(&other, id, reason, &common::world::seeder())
        .await
        .unwrap();
    let shown = states_json(&ctx, iss).await;
    assert_eq!(shown[0]["quarantine"]["reason"], "ranging says otherwise");
    assert_eq!(shown, fresh(&ctx).await);
    tracking::release(&other, id, &common::world::seeder())
        .await
        .unwrap();
    assert!(states_json(&ctx, iss).await[0]["quarantine"].is_null());
    let later = ISS_3LE
        .replace("08264.51782528", "08265.51782528")
        .replace("0  2927", "0  2928");
    let r2 = tracking::ingest(&other, later, BodyFormat::Tle, None, &common::world::seeder())
        .await
        .unwrap();
    assert_eq!(r2.accepted, 1, "{r2:?}");
    assert_eq!(states_json(&ctx, iss).await.as_array().unwrap().len(), 2);
    assert_eq!(states_json(&ctx, iss).await, fresh(&ctx).await);
    // A duplicate changes nothing and moves nothing.
    let before = tracking::states_json(&ctx, iss, None, None).await.unwrap();
    tracking::ingest(
        &other,
        ISS_3LE.into(),
        BodyFormat::Tle,
        None,
        &common::world::seeder(),
    )
    .await
    .unwrap();
    let after = tracking::states_json(&ctx, iss, None, None).await.unwrap();
    assert_eq!(before.as_ptr(), after.as_ptr(), "a duplicate is not a change");
    // A window is its own list; a satellite that does not exist is not an empty one.
    let at = |s: &str| dragfleet::model::Epoch::parse(s).unwrap();
    let window = tracking::states_json(&ctx, iss, Some(at("2008-09-21T00:00:00Z")), None)
        .await
        .unwrap();
    assert_eq!(
        serde_json::from_slice::<serde_json::Value>(&window)
            .unwrap()
            .as_array()
            .unwrap()
            .len(),
        1
    );
    let e = tracking::states_json(&ctx, 999_999, None, None)
        .await
        .unwrap_err();
    assert!(matches!(e, OpsError::NotFound(_)), "{e:?}");
}

on_both_backends!(
    a_batch_reports_every_record_and_stores_the_good_ones,
    the_stored_state_has_the_element_sets_epoch_and_mean_elements,
    gps_states_keep_their_source_and_frame,
    a_record_without_its_fields_is_rejected_and_an_empty_upload_is_one_rejection_naming_the_body,
    the_rendered_states_list_follows_every_change_to_the_records_from_any_process,
);
