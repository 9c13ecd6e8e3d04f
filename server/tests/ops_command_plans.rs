#![allow(clippy::unwrap_used, clippy::expect_used)]
//! Command plans through the operations, on both backends: a draft flies the plan pass by pass
//! from the plan's first orbit, the lifecycle (draft → approved by another operator → on board →
//! replaced; outdated when the plan or the formation moves on) with its audit trail, the exports,
//! the attitude on board, and concurrent approvals.

mod common;

use std::sync::Arc;

use serde_json::json;

use common::world::{E0, World, at, check_commands, operator as op, world};
use dragfleet::model::audit::SubjectKind;
use dragfleet::model::command_plan::{CommandPlan, CommandPlanState, PlacementRecord};
use dragfleet::model::plan::Plan;
use dragfleet::ops::command_plans::{CommandPlanRequest, ExportFormat};
use dragfleet::ops::{OpsError, audit, command_plans, plans, views};
use dragfleet::storage::Storage;

/// The world planned by alice.
async fn planned(store: Arc<dyn Storage>) -> (World, Plan) {
    let w = world(store, json!({"name": "life"})).await;
    let plan = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &op("alice"))
        .await
        .unwrap();
    (w, plan)
}

/// A draft by `who` over the week from the next whole minute (the plan's start, E0).
async fn draft(w: &World, who: &str) -> CommandPlan {
    let req = CommandPlanRequest {
        days: Some(7),
        ..CommandPlanRequest::default()
    };
    command_plans::create(&w.ctx, w.formation, req, &op(who))
        .await
        .unwrap()
}

async fn a_window_may_start_neither_in_the_past_nor_after_the_plans_first_orbit(store: Arc<dyn Storage>) {
    let (w, plan) = planned(store).await;
    let with_start = |s: &str| CommandPlanRequest {
        start: Some(at(s)),
        ..CommandPlanRequest::default()
    };
    let e = command_plans::create(
        &w.ctx,
        w.formation,
        with_start("2027-01-01T00:00:00Z"),
        &op("alice"),
    )
    .await
    .unwrap_err();
    assert!(
        matches!(&e, OpsError::Invalid { field, reason } if field == "start" && reason.contains("past")),
        "{e:?}"
    );
    // The plan starts at E0 (now); its first orbit (~93 min at 440 km) ends before E0 + 2 h.
    assert_eq!(plan.epoch, at(E0));
    let e = command_plans::create(
        &w.ctx,
        w.formation,
        with_start("2027-01-03T14:00:00Z"),
        &op("alice"),
    )
    .await
    .unwrap_err();
    assert!(
        matches!(&e, OpsError::Unprocessable { field, reason } if field == "plan_id" && reason.contains("first orbit")),
        "{e:?}"
    );
    // Later, the default window (the next minute) is past the first orbit as well.
    w.clock.set(&at("2027-01-03T14:00:00Z"));
    let e = command_plans::create(&w.ctx, w.formation, CommandPlanRequest::default(), &op("alice"))
        .await
        .unwrap_err();
    assert!(
        matches!(&e, OpsError::Unprocessable { field, .. } if field == "plan_id"),
        "{e:?}"
    );
}

async fn a_draft_flies_the_plan_pass_by_pass_centred_on_the_descending_node(store: Arc<dyn Storage>) {
    let (w, plan) = planned(store).await;
    let cp = draft(&w, "alice").await;
    assert_eq!(cp.state, CommandPlanState::Draft);
    assert_eq!(cp.plan_id, plan.id);
    // The plan's first orbit is the command plan's: both start now.
    assert_eq!(cp.start, plan.epoch);
    assert_eq!(cp.end, at("2027-01-10T12:00:00Z"));
    // Placement by default: the descending node, θ = 180°.
    assert_eq!(
        cp.document.placement,
        PlacementRecord::ArgumentOfLatitude { center_deg: 180.0 }
    );
    // Two satellites × ~110 passes a week, nearly all flown exactly as planned.
    assert!(check_commands(&cp.document, cp.end, plan.epoch, &plan.result, 120.0) > 180);
    // The first command is at the window's start: the attitude to hold from then.
    for s in &cp.document.satellites {
        assert_eq!(s.commands[0].time, cp.start);
    }
}

async fn a_draft_cannot_be_exported_and_its_creator_cannot_approve_it(store: Arc<dyn Storage>) {
    let (w, _) = planned(store).await;
    let cp = draft(&w, "alice").await;
    let e = command_plans::export(&w.ctx, cp.id, &op("bob"), ExportFormat::Csv)
        .await
        .unwrap_err();
    assert!(
        matches!(e, OpsError::Conflict(_)),
        "only an approved plan is exported: {e:?}"
    );
    let e = command_plans::approve(&w.ctx, cp.id, &op("alice"))
        .await
        .unwrap_err();
    assert!(
        matches!(e, OpsError::Forbidden(_)),
        "its creator cannot approve it: {e:?}"
    );
    let approved = command_plans::approve(&w.ctx, cp.id, &op("bob")).await.unwrap();
    assert_eq!(approved.state, CommandPlanState::Approved);
    assert_eq!(approved.approved_by.as_deref(), Some("bob"));
    assert_eq!(approved.approved_at, Some(at(E0)));
    let e = command_plans::approve(&w.ctx, cp.id, &op("carol"))
        .await
        .unwrap_err();
    assert!(matches!(e, OpsError::Conflict(_)), "approved once: {e:?}");
}

async fn an_exported_plan_is_a_file_of_one_row_per_command_in_each_format(store: Arc<dyn Storage>) {
    let (w, _) = planned(store).await;
    let cp = draft(&w, "alice").await;
    command_plans::approve(&w.ctx, cp.id, &op("bob")).await.unwrap();
    let csv = command_plans::export(&w.ctx, cp.id, &op("carol"), ExportFormat::Csv)
        .await
        .unwrap();
    assert!(csv.content_type.starts_with("text/csv"));
    assert_eq!(csv.filename, format!("command-plan-{}.csv", cp.id));
    let lines: Vec<&str> = csv.body.lines().collect();
    assert_eq!(lines[0], "satellite,norad_id,time_utc,command,orbit,duty");
    let total: usize = cp.document.satellites.iter().map(|s| s.commands_count).sum();
    assert_eq!(lines.len() - 1, total);
    let row: Vec<&str> = lines[1].split(',').collect();
    assert_eq!(
        (row[0], row[1], row[2]),
        ("cube-a", "70001", "2027-01-03T12:00:00.000000Z")
    );
    let got = command_plans::get(&w.ctx, cp.id).await.unwrap();
    assert_eq!(
        (got.state, got.exported_by.as_deref()),
        (CommandPlanState::OnBoard, Some("carol"))
    );
    // Re-downloads: the Open MCT plan has one activity per command, each ending where the next
    // begins (the last at the window's end); the JSON file carries the commands per satellite.
    let mct = command_plans::download(&w.ctx, cp.id, ExportFormat::OpenMct)
        .await
        .unwrap();
    let mct: serde_json::Value = serde_json::from_str(&mct.body).unwrap();
    let acts = mct["cube-a (70001)"].as_array().unwrap();
    assert_eq!(acts.len(), cp.document.satellites[0].commands_count);
    for pair in acts.windows(2) {
        assert_eq!(pair[0]["end"], pair[1]["start"]);
    }
    assert_eq!(
        acts.last().unwrap()["end"].as_i64().unwrap(),
        cp.end.unix_us() / 1000
    );
    for a in acts {
        assert!(a["end"].as_i64().unwrap() > a["start"].as_i64().unwrap());
        assert_eq!(a["type"], "cube-a (70001)");
    }
    let js = command_plans::download(&w.ctx, cp.id, ExportFormat::Json)
        .await
        .unwrap();
    let js: serde_json::Value = serde_json::from_str(&js.body).unwrap();
    assert_eq!(js["satellites"][1]["norad_id"], 70002);
    assert_eq!(js["formation"], "pair-life");
    assert_eq!(js["state"], "on_board");
}

async fn a_plan_not_yet_exported_cannot_be_downloaded(store: Arc<dyn Storage>) {
    let (w, _) = planned(store).await;
    let cp = draft(&w, "alice").await;
    let e = command_plans::download(&w.ctx, cp.id, ExportFormat::Json)
        .await
        .unwrap_err();
    assert!(matches!(e, OpsError::Conflict(_)), "{e:?}");
}

async fn the_attitude_on_board_mid_week_comes_from_the_exported_plan(store: Arc<dyn Storage>) {
    let (w, _) = planned(store).await;
    let cp = draft(&w, "alice").await;
    command_plans::approve(&w.ctx, cp.id, &op("bob")).await.unwrap();
    command_plans::export(&w.ctx, cp.id, &op("carol"), ExportFormat::Csv)
        .await
        .unwrap();
    w.clock.set(&at("2027-01-06T12:00:00Z"));
    let fleet = views::fleet(&w.ctx).await.unwrap();
    let a = fleet.iter().find(|s| s.name == "cube-a").unwrap();
    let att = a.attitude.as_ref().unwrap();
    assert_eq!(att.command_plan_id, cp.id);
    // The last command at or before now, read here from the plan itself.
    let cmds = &cp.document.satellites[0].commands;
    let last = cmds
        .iter()
        .rfind(|c| c.time <= at("2027-01-06T12:00:00Z"))
        .unwrap();
    assert_eq!((att.mode, att.since), (last.command, last.time));
    // Tracking says 440 km (R0 − R_E), the mean a within the short-period terms' few km.
    assert!((a.mean_altitude_km.unwrap() - 440.0).abs() < 15.0);
}

async fn approving_leaves_the_plan_on_board_and_exporting_replaces_it(store: Arc<dyn Storage>) {
    let (w, _) = planned(store).await;
    let first = draft(&w, "alice").await;
    command_plans::approve(&w.ctx, first.id, &op("bob"))
        .await
        .unwrap();
    command_plans::export(&w.ctx, first.id, &op("carol"), ExportFormat::Csv)
        .await
        .unwrap();
    // An hour later: a new plan from now, and its commands approved.
    w.clock.set(&at("2027-01-03T13:00:00Z"));
    plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &op("dave"))
        .await
        .unwrap();
    let second = draft(&w, "dave").await;
    assert_eq!(second.start, at("2027-01-03T13:00:00Z"));
    command_plans::approve(&w.ctx, second.id, &op("erin"))
        .await
        .unwrap();
    // Approving does not change what is on board.
    let on_board = command_plans::get(&w.ctx, first.id).await.unwrap();
    assert_eq!(
        (on_board.state, on_board.replaced_by),
        (CommandPlanState::OnBoard, None)
    );
    let fleet = views::fleet(&w.ctx).await.unwrap();
    assert!(
        fleet
            .iter()
            .all(|s| s.attitude.as_ref().unwrap().command_plan_id == first.id)
    );
    // Exporting does.
    command_plans::export(&w.ctx, second.id, &op("carol"), ExportFormat::Json)
        .await
        .unwrap();
    let old = command_plans::get(&w.ctx, first.id).await.unwrap();
    assert_eq!(
        (old.state, old.replaced_by, old.replaced_at),
        (
            CommandPlanState::Replaced,
            Some(second.id),
            Some(at("2027-01-03T13:00:00Z"))
        )
    );
    assert_eq!(
        command_plans::get(&w.ctx, second.id).await.unwrap().state,
        CommandPlanState::OnBoard
    );
    let log = audit::list(&w.ctx, Some(SubjectKind::CommandPlan), Some(first.id), None)
        .await
        .unwrap();
    let seen: Vec<(&str, &str)> = log
        .iter()
        .map(|e| (e.action.as_str(), e.actor.as_str()))
        .collect();
    assert_eq!(
        seen,
        [
            ("command_plan.replace", "carol"),
            ("command_plan.export", "carol"),
            ("command_plan.approve", "bob"),
            ("command_plan.create", "alice"),
        ]
    );
}

async fn a_draft_whose_plan_or_formation_moved_on_is_outdated_and_cannot_be_approved(
    store: Arc<dyn Storage>,
) {
    let (w, _) = planned(store).await;
    let on_board = draft(&w, "alice").await;
    command_plans::approve(&w.ctx, on_board.id, &op("bob"))
        .await
        .unwrap();
    command_plans::export(&w.ctx, on_board.id, &op("bob"), ExportFormat::Csv)
        .await
        .unwrap();
    let stale = draft(&w, "alice").await;
    // A newer plan: the draft from the older one is outdated, and says why.
    plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &op("alice"))
        .await
        .unwrap();
    let got = command_plans::get(&w.ctx, stale.id).await.unwrap();
    assert_eq!(got.state, CommandPlanState::Outdated);
    assert!(
        got.outdated_because
            .as_deref()
            .unwrap()
            .contains("no longer the formation's latest"),
        "{got:?}"
    );
    let e = command_plans::approve(&w.ctx, stale.id, &op("bob"))
        .await
        .unwrap_err();
    assert!(
        matches!(&e, OpsError::Conflict(m) if m.contains("outdated")),
        "{e:?}"
    );
    // A draft from the latest plan, approved; then the formation changes (Δθ_f 0° → 10°).
    let fresh = draft(&w, "alice").await;
    command_plans::approve(&w.ctx, fresh.id, &op("bob"))
        .await
        .unwrap();
    w.clock.set(&at("2027-01-03T12:10:00Z"));
    let f = dragfleet::ops::formations::get(&w.ctx, w.formation)
        .await
        .unwrap();
    let mut input = serde_json::to_value(&f.spec).unwrap();
    input["members"] = json!([{"satellite_id": w.ids.1, "dtheta_f_deg": 10.0, "l": 1}]);
    for k in ["schedule", "k4"] {
        input.as_object_mut().unwrap().remove(k);
    }
    let input = serde_json::from_value(input).unwrap();
    dragfleet::ops::formations::update(&w.ctx, w.formation, input, &op("carol"))
        .await
        .unwrap();
    let got = command_plans::get(&w.ctx, fresh.id).await.unwrap();
    assert_eq!(got.state, CommandPlanState::Outdated, "{got:?}");
    assert!(
        got.outdated_because.as_deref().unwrap().contains("changed"),
        "{got:?}"
    );
    let e = command_plans::export(&w.ctx, fresh.id, &op("bob"), ExportFormat::Csv)
        .await
        .unwrap_err();
    assert!(
        matches!(&e, OpsError::Conflict(m) if m.contains("outdated")),
        "{e:?}"
    );
    // What is on board stays on board, marked.
    let got = command_plans::get(&w.ctx, on_board.id).await.unwrap();
    assert_eq!(got.state, CommandPlanState::OnBoard);
    assert!(
        got.outdated_because.as_deref().unwrap().contains("changed"),
        "{got:?}"
    );
}

async fn of_two_drafts_approved_at_once_one_ends_approved(store: Arc<dyn Storage>) {
    let (w, _) = planned(store).await;
    let d1 = draft(&w, "alice").await;
    let d2 = draft(&w, "alice").await;
    let (bob, carol) = (op("bob"), op("carol"));
    let (r1, r2) = tokio::join!(
        command_plans::approve(&w.ctx, d1.id, &bob),
        command_plans::approve(&w.ctx, d2.id, &carol)
    );
    assert!(r1.is_ok() && r2.is_ok(), "{r1:?} {r2:?}");
    let all = command_plans::list(&w.ctx, w.formation, None).await.unwrap();
    let current = all
        .iter()
        .filter(|p| p.state == CommandPlanState::Approved)
        .count();
    assert_eq!(current, 1, "{all:?}");
}

async fn a_page_of_command_plans_is_the_newest_first(store: Arc<dyn Storage>) {
    let (w, _) = planned(store).await;
    let d1 = draft(&w, "alice").await;
    let d2 = draft(&w, "alice").await;
    let page = command_plans::list(&w.ctx, w.formation, Some(1)).await.unwrap();
    assert_eq!(page.iter().map(|p| p.id).collect::<Vec<_>>(), vec![d2.id]);
    let all = command_plans::list(&w.ctx, w.formation, None).await.unwrap();
    assert_eq!(all.iter().map(|p| p.id).collect::<Vec<_>>(), vec![d2.id, d1.id]);
}

on_both_backends!(
    a_page_of_command_plans_is_the_newest_first,
    a_window_may_start_neither_in_the_past_nor_after_the_plans_first_orbit,
    a_draft_flies_the_plan_pass_by_pass_centred_on_the_descending_node,
    a_draft_cannot_be_exported_and_its_creator_cannot_approve_it,
    an_exported_plan_is_a_file_of_one_row_per_command_in_each_format,
    a_plan_not_yet_exported_cannot_be_downloaded,
    the_attitude_on_board_mid_week_comes_from_the_exported_plan,
    approving_leaves_the_plan_on_board_and_exporting_replaces_it,
    a_draft_whose_plan_or_formation_moved_on_is_outdated_and_cannot_be_approved,
    of_two_drafts_approved_at_once_one_ends_approved,
);
