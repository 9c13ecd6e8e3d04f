#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Formations and plans through the operations, on both backends: targets checked against the
//! fundamental limit and the minimum maneuver time, the measured relative state, and plans from
//! it (stored, listed, immutable).

mod common;

use std::sync::Arc;

use serde_json::{Value, json};

use common::world::{World, world};
use dragfleet::model::actor::Actor;
use dragfleet::model::formation::FormationInput;
use dragfleet::ops::{OpsError, formations, plans, views};
use dragfleet::storage::Storage;

/// The world's formation fields with `extra` over them, as a client would send them.
fn input(w: &World, extra: Value) -> FormationInput {
    let mut f = json!({"name": "pair-2", "chief_id": w.ids.0, "members": [{"satellite_id": w.ids.1, "dtheta_f_deg": 0.0, "l": 1}],
                       "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000});
    for (k, v) in extra.as_object().unwrap() {
        f[k] = v.clone();
    }
    serde_json::from_value(f).unwrap()
}

fn field_of(e: &OpsError) -> &str {
    match e {
        OpsError::Invalid { field, .. } | OpsError::Unprocessable { field, .. } => field,
        other => panic!("{other:?} names no field"),
    }
}

async fn a_horizon_shorter_than_the_minimum_maneuver_names_the_nearest_feasible_one(store: Arc<dyn Storage>) {
    // One revolution at ±10 km needs ≈ 661 orbits (analytic bang-bang, see the planner tests).
    let w = world(store, json!({})).await;
    let e = formations::create(
        &w.ctx,
        input(&w, json!({"horizon_orbits": 300})),
        &common::world::seeder(),
    )
    .await
    .unwrap_err();
    assert!(matches!(e, OpsError::Unprocessable { .. }), "{e:?}");
    assert_eq!(field_of(&e), "horizon_orbits");
    assert!(e.to_string().contains("nearest feasible horizon"), "{e}");
}

async fn a_raan_target_off_the_fundamental_limit_names_the_nearest_feasible_one(store: Arc<dyn Storage>) {
    // ΔΩ = −1° is not on the fundamental limit for Δθ_f = 0 (k4·2π = −0.743° per revolution).
    let w = world(store, json!({})).await;
    let off = json!({"members": [{"satellite_id": w.ids.1, "dtheta_f_deg": 0.0, "draan_f_deg": -1.0}]});
    let e = formations::create(&w.ctx, input(&w, off), &common::world::seeder())
        .await
        .unwrap_err();
    assert_eq!(field_of(&e), "members[0].draan_f_deg");
    assert!(e.to_string().contains("nearest feasible target"), "{e}");
}

async fn a_raan_target_on_the_limit_chooses_its_revolutions(store: Arc<dyn Storage>) {
    // k4 · 2 · 360° = −1.486° (design.md): ℓ = 2 is chosen for ΔΩ_f = −1.486°.
    let w = world(store, json!({})).await;
    let on = json!({"members": [{"satellite_id": w.ids.1, "dtheta_f_deg": 0.0, "draan_f_deg": -1.486}],
                    "horizon_orbits": 2000});
    let f = formations::create(&w.ctx, input(&w, on), &common::world::seeder())
        .await
        .unwrap();
    assert_eq!(f.spec.members[0].l, 2);
}

async fn the_chief_cannot_be_a_member_and_members_must_exist(store: Arc<dyn Storage>) {
    let w = world(store, json!({})).await;
    let e = formations::create(
        &w.ctx,
        input(&w, json!({"members": [{"satellite_id": w.ids.0, "l": 1}]})),
        &common::world::seeder(),
    )
    .await
    .unwrap_err();
    assert_eq!(field_of(&e), "members[0].satellite_id");
    let e = formations::create(
        &w.ctx,
        input(&w, json!({"members": [{"satellite_id": 4242, "l": 1}]})),
        &common::world::seeder(),
    )
    .await
    .unwrap_err();
    assert_eq!(field_of(&e), "members[0].satellite_id");
    let e = formations::create(
        &w.ctx,
        input(&w, json!({"chief_id": 4242})),
        &common::world::seeder(),
    )
    .await
    .unwrap_err();
    assert_eq!(field_of(&e), "chief_id");
}

async fn a_formation_shows_its_targets_on_the_fundamental_limit(store: Arc<dyn Storage>) {
    // One revolution at 440 km / 51.5°: ΔΩ_f = k4 · 360° = −0.743° (the paper's 0.745).
    let w = world(store, json!({})).await;
    let f = formations::get(&w.ctx, w.formation).await.unwrap();
    let m = &f.spec.members[0];
    assert_eq!((m.l, m.target_dtheta_deg), (1, 360.0));
    assert!((m.target_draan_deg.unwrap() + 0.743).abs() < 0.005, "{m:?}");
    assert_eq!(formations::list(&w.ctx).await.unwrap().len(), 1);
}

async fn the_measured_state_has_the_member_100_m_below(store: Arc<dyn Storage>) {
    // The member was put 100 m (osculating, same phase) below the chief: mean Δa ≈ −100 m.
    let w = world(store, json!({})).await;
    let s = formations::state(&w.ctx, w.formation).await.unwrap();
    assert!((s.members[0].da_m + 100.0).abs() < 30.0, "{s:?}");
    assert!((s.chief_altitude_km - 440.0).abs() < 15.0);
    assert!(s.members[0].dtheta_wrapped_deg.abs() < 0.1);
    let e = formations::state(&w.ctx, 424_242).await.unwrap_err();
    assert!(matches!(e, OpsError::NotFound(_)));
}

async fn an_update_changes_the_fields_and_a_refused_one_changes_nothing(store: Arc<dyn Storage>) {
    let w = world(store, json!({})).await;
    let f = formations::update(
        &w.ctx,
        w.formation,
        input(&w, json!({"name": "renamed", "replan_at_utc": "03:30"})),
        &common::world::seeder(),
    )
    .await
    .unwrap();
    assert_eq!(
        (f.spec.name.as_str(), f.spec.replan_at_utc.to_string().as_str()),
        ("renamed", "03:30")
    );
    let e = formations::update(
        &w.ctx,
        w.formation,
        input(&w, json!({"w_theta": -1.0})),
        &common::world::seeder(),
    )
    .await
    .unwrap_err();
    assert_eq!(field_of(&e), "w_theta");
    assert_eq!(
        formations::get(&w.ctx, w.formation).await.unwrap().spec.name,
        "renamed"
    );
}

async fn a_plan_starts_from_the_measured_state_and_ends_at_rest_one_revolution_on(store: Arc<dyn Storage>) {
    let w = world(store, json!({})).await;
    let p = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &Actor::Cli)
        .await
        .unwrap();
    assert_eq!(p.result.status, "solved");
    // Rows of u: chief and member; N − 1 = 999 one-orbit controls each, within [u_min, u_max].
    assert_eq!(p.result.u.len(), 2);
    assert_eq!(p.result.u[0].len(), 999);
    assert!(
        p.result
            .u
            .iter()
            .flatten()
            .all(|u| (0.2 - 1e-6..=1.0 + 1e-6).contains(u))
    );
    // The LP's own trajectory: from the measured Δa to rest, one revolution on.
    let da = &p.result.lp_da_m[0];
    assert!((da[0] + 100.0).abs() < 30.0 && da.last().unwrap().abs() < 1e-3);
    assert!((p.result.lp_dtheta_deg[0].last().unwrap() - 360.0).abs() < 1e-3);
    // The mean-model prediction obeys the fundamental limit whatever its path: ΔΩ and Δθ both
    // integrate Δa, so their changes keep the ratio k4 (−0.743° of ΔΩ per revolution here, k4 of
    // the paper's §V-A orbit; 1% for the J2 rates' dependence on a beyond the linearization).
    let dr = p.result.draan_deg[0].last().unwrap() - p.result.draan_deg[0][0];
    let dt = p.result.dtheta_deg[0].last().unwrap() - p.result.dtheta_deg[0][0];
    assert!(
        (dr - (-0.743 / 360.0) * dt).abs() < 0.01 * dr.abs(),
        "ΔΩ {dr}°, Δθ {dt}°"
    );
    let done = p.result.predicted_completion.unwrap();
    let orbits = p.result.maneuver_orbits.unwrap() as f64;
    assert!((done.seconds_since(&p.epoch) - orbits * p.result.period_s).abs() < 1e-3);
    assert_eq!(plans::list(&w.ctx, w.formation, None).await.unwrap().len(), 1);
    assert_eq!(plans::get(&w.ctx, p.id).await.unwrap(), p);
    let e = plans::plan_formation(&w.ctx, 424_242, plans::MakePlan::default(), &Actor::Cli)
        .await
        .unwrap_err();
    assert!(matches!(e, OpsError::NotFound(_)), "{e:?}");
}

async fn a_plan_is_refused_while_the_planner_is_busy(store: Arc<dyn Storage>) {
    let w = world(store, json!({})).await;
    let _held = w.ctx.planner.clone().try_acquire_owned().unwrap();
    let e = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &Actor::Cli)
        .await
        .unwrap_err();
    assert!(matches!(e, OpsError::Busy(_)), "{e:?}");
}

async fn a_page_of_plans_is_1_to_500(store: Arc<dyn Storage>) {
    let w = world(store, json!({})).await;
    for bad in [0, 501] {
        let e = plans::list(&w.ctx, w.formation, Some(bad)).await.unwrap_err();
        assert_eq!(field_of(&e), "limit");
    }
}

async fn the_history_has_a_point_per_member_tracking_epoch_in_the_window(store: Arc<dyn Storage>) {
    // Tracking at E0 and a day later (the member 100 m below, then 200 m): two points, the
    // chief carried from its latest earlier record; outside the window, none.
    let w = world(store, json!({})).await;
    let e1 = common::world::at(common::world::E0).plus_seconds(86_400.0);
    let e1s = e1.to_string();
    let r0 = common::world::R0;
    common::world::post_gps(
        &w.ctx,
        vec![
            common::world::gps(70001, &e1s, r0, 0.0),
            common::world::gps(70002, &e1s, r0 - 200.0, 0.0),
        ],
    )
    .await;
    w.clock.set(&e1.plus_seconds(3600.0));
    let h = views::history(&w.ctx, w.formation, None, None).await.unwrap();
    let pts = &h.members[0].points;
    assert_eq!(pts.len(), 2, "{h:?}");
    assert_eq!(pts[1].epoch, e1);
    assert!(
        (pts[0].da_m + 100.0).abs() < 30.0 && (pts[1].da_m + 200.0).abs() < 30.0,
        "{pts:?}"
    );
    assert_eq!(
        h.to,
        e1.plus_seconds(3600.0),
        "the window ends now on the service clock"
    );
    let later = views::history(&w.ctx, w.formation, Some(e1.plus_seconds(1.0)), None)
        .await
        .unwrap();
    assert!(later.members[0].points.is_empty());
    let e = views::history(&w.ctx, w.formation, Some(e1), Some(e1))
        .await
        .unwrap_err();
    assert_eq!(field_of(&e), "from");
}

on_both_backends!(
    the_history_has_a_point_per_member_tracking_epoch_in_the_window,
    a_horizon_shorter_than_the_minimum_maneuver_names_the_nearest_feasible_one,
    a_raan_target_off_the_fundamental_limit_names_the_nearest_feasible_one,
    a_raan_target_on_the_limit_chooses_its_revolutions,
    the_chief_cannot_be_a_member_and_members_must_exist,
    a_formation_shows_its_targets_on_the_fundamental_limit,
    the_measured_state_has_the_member_100_m_below,
    an_update_changes_the_fields_and_a_refused_one_changes_nothing,
    a_plan_starts_from_the_measured_state_and_ends_at_rest_one_revolution_on,
    a_plan_is_refused_while_the_planner_is_busy,
    a_page_of_plans_is_1_to_500,
);
