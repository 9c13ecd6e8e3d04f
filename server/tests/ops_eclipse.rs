#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Eclipse-only placement through the operations, on both backends: the planner is told what
//! each orbit's eclipse allows, a horizon too short for that is refused, and every HIGH_DRAG
//! window lies in shadow clear of its edges.

mod common;

use std::sync::Arc;

use serde_json::json;

use common::world::{R0, check_commands, world};
use dragfleet::model::actor::{Actor, OperatorName};
use dragfleet::model::command_plan::PlacementRecord;
use dragfleet::model::formation::FormationInput;
use dragfleet::model::plan::UCaps;
use dragfleet::ops::command_plans::CommandPlanRequest;
use dragfleet::ops::{OpsError, command_plans, formations, plans};
use dragfleet::storage::Storage;
use flight_dynamics::propagator::AttitudeMode;

fn alice() -> Actor {
    Actor::Operator(OperatorName::parse("user", "alice").unwrap())
}

/// R_E (WGS-84), for the β = 0 eclipse of the cylindrical shadow.
const R_E: f64 = 6_378_137.0;

async fn a_horizon_too_short_for_eclipse_only_drag_is_refused(store: Arc<dyn Storage>) {
    // The one-revolution maneuver takes ~661 orbits at full drag; capped at the eclipse it needs
    // more, so 700 orbits is refused with the reason.
    let w = world(
        store,
        json!({"name": "eclipse", "placement": "eclipse_only", "horizon_orbits": 2400}),
    )
    .await;
    let f = formations::get(&w.ctx, w.formation).await.unwrap();
    let mut short = serde_json::to_value(&f.spec).unwrap();
    short["members"] = json!([{"satellite_id": w.ids.1, "dtheta_f_deg": 0.0, "l": 1}]);
    short["horizon_orbits"] = json!(700);
    let input: FormationInput = serde_json::from_value(short).unwrap();
    let e = formations::update(&w.ctx, w.formation, input, &common::world::seeder())
        .await
        .unwrap_err();
    assert!(
        matches!(&e, OpsError::Unprocessable { field, .. } if field == "horizon_orbits"),
        "{e:?}"
    );
}

async fn an_eclipse_only_plan_never_asks_more_than_the_longest_eclipse(store: Arc<dyn Storage>) {
    let w = world(
        store,
        json!({"name": "eclipse", "placement": "eclipse_only", "horizon_orbits": 2400}),
    )
    .await;
    let plan = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &alice())
        .await
        .unwrap();
    assert_eq!(plan.input.u_caps, UCaps::EclipseOnly);
    // No orbit asks for more than the longest possible eclipse (β = 0: 2 asin(R/r)/2π of the
    // orbit, 38.2% at 440 km, cylindrical shadow) allows. Caps are shares of the orbit's drag, and
    // an arc can take up to 1.45 times its time share of it (the ellipsoid's 13 km at 51.5° and
    // e ≤ 0.001: `common::world::check_commands`): u ≤ 0.2 + 0.8 · min(1, 0.382 · 1.45).
    let longest = (R_E / R0).asin() / std::f64::consts::PI;
    let cap = 0.2 + 0.8 * (longest * 1.45).min(1.0);
    for row in &plan.result.u {
        for u in row {
            assert!(*u <= cap + 1e-6, "{u} > {cap}");
        }
    }
    assert!(plan.input.lowest_u_cap.unwrap() <= cap);
}

async fn eclipse_only_commands_stay_in_shadow_clear_of_its_edges(store: Arc<dyn Storage>) {
    let w = world(
        store,
        json!({"name": "eclipse", "placement": "eclipse_only", "horizon_orbits": 2400}),
    )
    .await;
    let plan = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &alice())
        .await
        .unwrap();
    let cp = command_plans::create(&w.ctx, w.formation, CommandPlanRequest::default(), &alice())
        .await
        .unwrap();
    assert_eq!(cp.document.placement, PlacementRecord::EclipseOnly);
    assert!(check_commands(&cp.document, cp.end, plan.epoch, &plan.result, 120.0) > 150);
    let mut highs = 0;
    for s in &cp.document.satellites {
        for (k, cmd) in s.commands.iter().enumerate() {
            if cmd.command != AttitudeMode::HighDrag {
                continue;
            }
            let on = cmd.time;
            let off = s.commands.get(k + 1).map_or(cp.end, |n| n.time);
            // The margin (30 s) clear of both edges, to the microsecond the times are kept to.
            assert!(
                s.eclipses
                    .iter()
                    .any(|e| on.seconds_since(&e.start) >= 29.0 && e.end.seconds_since(&off) >= 29.0),
                "HIGH_DRAG {on} .. {off} is not inside an eclipse"
            );
            highs += 1;
        }
        // A week at 440 km: ~107 eclipses.
        assert!(s.eclipses.len() > 100, "{}", s.eclipses.len());
    }
    // The member flies HIGH_DRAG in nearly every eclipse of the week (the chief stays low).
    assert!(highs > 90, "{highs}");
}

on_both_backends!(
    a_horizon_too_short_for_eclipse_only_drag_is_refused,
    an_eclipse_only_plan_never_asks_more_than_the_longest_eclipse,
    eclipse_only_commands_stay_in_shadow_clear_of_its_edges,
);
