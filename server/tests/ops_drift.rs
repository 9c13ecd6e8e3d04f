#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The drift watch through the operations, on both backends: tracking on the plan's prediction
//! raises nothing; 600 m off flags the formation, queues one re-plan, and the re-plan clears it;
//! with commands on board, the departure is from their plan, and one correction is drafted.

mod common;

use std::sync::Arc;

use serde_json::json;

use common::world::{R0, World, gps, operator, post_gps, world};
use dragfleet::model::actor::{Actor, OperatorName};
use dragfleet::model::audit::SubjectKind;
use dragfleet::model::job::{Job, JobKind, JobReason, JobState};
use dragfleet::model::plan::Plan;
use dragfleet::ops::command_plans::{self, CommandPlanRequest, ExportFormat};
use dragfleet::ops::drift::{DriftCheck, check};
use dragfleet::ops::{audit, formations, jobs, plans};
use dragfleet::scheduler::{Scheduler, SchedulerSettings};
use dragfleet::storage::Storage;

/// The world planned, and where the plan puts the member a day on: (epoch, Δa [m], Δθ [rad]).
async fn planned(store: Arc<dyn Storage>) -> (World, Plan, dragfleet::model::Epoch, f64, f64) {
    let w = world(store, json!({"name": "drift"})).await;
    let alice = Actor::Operator(OperatorName::parse("user", "alice").unwrap());
    let plan = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &alice)
        .await
        .unwrap();
    let period = plan.result.period_s;
    let k = (86_400.0 / period).round() as usize;
    let e1 = plan.epoch.plus_seconds(k as f64 * period).round_to_us();
    let da = plan.result.da_m[0][k];
    let dth = plan.result.dtheta_deg[0][k].to_radians();
    (w, plan, e1, da, dth)
}

/// The jobs the drift watch queued.
async fn drift_jobs(w: &World) -> Vec<Job> {
    jobs::list(&w.ctx, Some(w.formation), None)
        .await
        .unwrap()
        .into_iter()
        .filter(|j| j.reason == JobReason::Drift)
        .collect()
}

async fn tracking_on_the_prediction_raises_nothing(store: Arc<dyn Storage>) {
    let (w, _, e1, da, dth) = planned(store).await;
    let e1s = e1.to_string();
    // The chief decays too (the plan's u); the relative prediction is what counts.
    post_gps(
        &w.ctx,
        vec![gps(70001, &e1s, R0, 0.0), gps(70002, &e1s, R0 + da, dth)],
    )
    .await;
    assert_eq!(check(&w.ctx, w.formation).await.unwrap(), DriftCheck::OnPlan);
    assert!(
        formations::get(&w.ctx, w.formation)
            .await
            .unwrap()
            .drift
            .is_none()
    );
}

async fn a_departure_past_the_threshold_flags_drift_and_queues_one_replan(store: Arc<dyn Storage>) {
    let (w, plan, e1, da, dth) = planned(store).await;
    let e1s = e1.to_string();
    post_gps(
        &w.ctx,
        vec![gps(70001, &e1s, R0, 0.0), gps(70002, &e1s, R0 + da, dth)],
    )
    .await;
    // 600 m below the prediction departs by more than drift_da_m (200 m).
    let later = e1.plus_seconds(60.0).to_string();
    post_gps(&w.ctx, vec![gps(70002, &later, R0 + da - 600.0, dth)]).await;
    let f = formations::get(&w.ctx, w.formation).await.unwrap();
    let flag = f.drift.unwrap();
    // Osculating 600 m at one phase is mean Δa −600 m within the short-period terms.
    assert!((flag.da_departure_m + 600.0).abs() < 100.0, "{flag:?}");
    assert_eq!(flag.plan_id, plan.id);
    let queued = drift_jobs(&w).await;
    assert_eq!(queued.len(), 1);
    assert_eq!(
        (queued[0].kind, queued[0].state),
        (JobKind::Replan, JobState::Queued)
    );
    assert_eq!(flag.replan_job_id, Some(queued[0].id));
    // A second look queues no second re-plan.
    assert!(matches!(
        check(&w.ctx, w.formation).await.unwrap(),
        DriftCheck::Drifted(_)
    ));
    let n = jobs::list(&w.ctx, Some(w.formation), None).await.unwrap().len();
    assert_eq!(n, 1);
    let log = audit::list(&w.ctx, Some(SubjectKind::Formation), Some(w.formation), None)
        .await
        .unwrap();
    assert!(
        log.iter()
            .any(|e| e.action == "formation.drift" && e.actor == "drift-watch")
    );
    // The re-plan runs and clears the flag.
    Scheduler::new(w.ctx.clone(), "w", SchedulerSettings::default())
        .run_next()
        .await
        .unwrap()
        .unwrap();
    assert!(
        formations::get(&w.ctx, w.formation)
            .await
            .unwrap()
            .drift
            .is_none()
    );
}

async fn with_commands_on_board_the_watch_compares_with_their_plan_and_drafts_one_correction(
    store: Arc<dyn Storage>,
) {
    let (w, p1, e1, da, dth) = planned(store).await;
    let (alice, bob) = (operator("alice"), operator("bob"));
    // P1's commands go up; a later plan (a nightly re-plan) changes nothing on board.
    let cp = command_plans::create(&w.ctx, w.formation, CommandPlanRequest::default(), &alice)
        .await
        .unwrap();
    command_plans::approve(&w.ctx, cp.id, &bob).await.unwrap();
    command_plans::export(&w.ctx, cp.id, &bob, ExportFormat::Json)
        .await
        .unwrap();
    let p2 = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &alice)
        .await
        .unwrap();
    assert!(p2.id > p1.id);
    // A day on, 600 m below P1's prediction (drift_da_m is 200 m).
    w.clock.set(&e1.plus_seconds(120.0));
    let e1s = e1.to_string();
    post_gps(
        &w.ctx,
        vec![gps(70001, &e1s, R0, 0.0), gps(70002, &e1s, R0 + da - 600.0, dth)],
    )
    .await;
    let flag = formations::get(&w.ctx, w.formation).await.unwrap().drift.unwrap();
    assert_eq!(
        flag.plan_id, p1.id,
        "compared with the plan on board, not the latest"
    );
    let queued = drift_jobs(&w).await;
    assert_eq!(queued.len(), 1, "{queued:?}");
    assert_eq!(
        queued[0].kind,
        JobKind::CommandPlan,
        "only new commands correct it"
    );
    assert_eq!(flag.replan_job_id, Some(queued[0].id));
    // The correction is drafted from now; while it waits for approval, nothing more is queued.
    Scheduler::new(w.ctx.clone(), "w", SchedulerSettings::default())
        .run_next()
        .await
        .unwrap()
        .unwrap();
    let draft = command_plans::list(&w.ctx, w.formation, Some(1))
        .await
        .unwrap()
        .remove(0);
    assert_eq!(
        (draft.state.as_str(), draft.created_by.as_str()),
        ("draft", "scheduler")
    );
    assert!(
        draft.start >= e1 && draft.start <= e1.plus_seconds(180.0),
        "{}",
        draft.start
    );
    // Its plan changes nothing flown: the flag stays up until its commands go up.
    let flag = formations::get(&w.ctx, w.formation).await.unwrap().drift.unwrap();
    assert_eq!(flag.command_plan_id, Some(cp.id));
    let later = e1.plus_seconds(600.0).to_string();
    w.clock.set(&e1.plus_seconds(660.0));
    post_gps(&w.ctx, vec![gps(70002, &later, R0 + da - 600.0, dth)]).await;
    assert_eq!(drift_jobs(&w).await.len(), 1);
    // Uplinked, the correction clears the flag; the next tracking judges its commands.
    command_plans::approve(&w.ctx, draft.id, &bob).await.unwrap();
    command_plans::export(&w.ctx, draft.id, &bob, ExportFormat::Json)
        .await
        .unwrap();
    assert!(
        formations::get(&w.ctx, w.formation)
            .await
            .unwrap()
            .drift
            .is_none()
    );
}

async fn without_a_plan_there_is_nothing_to_compare(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "drift"})).await;
    assert_eq!(
        check(&w.ctx, w.formation).await.unwrap(),
        DriftCheck::NothingToCompare
    );
}

on_both_backends!(
    tracking_on_the_prediction_raises_nothing,
    a_departure_past_the_threshold_flags_drift_and_queues_one_replan,
    with_commands_on_board_the_watch_compares_with_their_plan_and_drafts_one_correction,
    without_a_plan_there_is_nothing_to_compare,
);
