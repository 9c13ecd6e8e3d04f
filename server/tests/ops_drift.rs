#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The drift watch through the operations, on both backends: tracking on the plan's prediction
//! raises nothing; 600 m off flags the formation, queues one re-plan, and the re-plan clears it;
//! with commands on board, the departure is from their plan, and one correction is drafted; a
//! pass below the minimum separation ahead of the commands on board flags it within the
//! thresholds.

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

/// The formation's latest plan drafted into commands (alice), approved and exported (bob): on board.
async fn on_board(w: &World) -> dragfleet::model::command_plan::CommandPlan {
    let (alice, bob) = (operator("alice"), operator("bob"));
    let cp = command_plans::create(&w.ctx, w.formation, CommandPlanRequest::default(), &alice)
        .await
        .unwrap();
    command_plans::approve(&w.ctx, cp.id, &bob).await.unwrap();
    command_plans::export(&w.ctx, cp.id, &bob, ExportFormat::Json)
        .await
        .unwrap();
    cp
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
    let cp = on_board(&w).await;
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

async fn a_pass_below_the_minimum_ahead_of_the_commands_on_board_flags_the_formation_within_the_thresholds(
    store: Arc<dyn Storage>,
) {
    // Thresholds too wide for this departure to be drift: only the pass ahead can raise the flag.
    let w = world(
        store,
        json!({"name": "conjunction", "drift_dtheta_deg": 10.0, "drift_da_m": 5000.0}),
    )
    .await;
    let alice = operator("alice");
    let plan = plans::plan_formation(&w.ctx, w.formation, plans::MakePlan::default(), &alice)
        .await
        .unwrap();
    let cp = on_board(&w).await;
    // A day on, tracking has the member 0.02° (2.4 km) behind the chief and 50 m below it, where
    // the plan has it 0.5° ahead and 780 m below: flying the same commands its Δa keeps that 730 m
    // offset from the plan's (which falls further), it gains on the chief at 1.5 n |Δa| / a
    // (Kepler's third law, the paper's k1), and draws level with it within hours (5 orbits at
    // a constant 50 m), where only |Δa| − a|Δe| parts them: under the 1 km minimum. The plan kept
    // them tens of kilometres apart over the week.
    let period = plan.result.period_s;
    let e1 = plan
        .epoch
        .plus_seconds((86_400.0 / period).round() * period)
        .round_to_us();
    w.clock.set(&e1.plus_seconds(120.0));
    let e1s = e1.to_string();
    post_gps(
        &w.ctx,
        vec![
            gps(70001, &e1s, R0, 0.0),
            gps(70002, &e1s, R0 - 50.0, -0.02_f64.to_radians()),
        ],
    )
    .await;
    let flag = formations::get(&w.ctx, w.formation)
        .await
        .unwrap()
        .drift
        .expect("the pass ahead flags the formation");
    eprintln!("{flag:?}");
    assert!(flag.departure_ratio() <= 1.0, "within the thresholds: {flag:?}");
    let c = flag.conjunction.expect("the pass ahead");
    assert_eq!((c.satellite_id, c.other_satellite_id), (w.ids.0, w.ids.1));
    assert!(c.predicted_km < 1.0 && c.planned_km >= 1.0, "{c:?}");
    // Abreast, the distance is the radial one: |Δa| less a|Δe|, which for two near-circular
    // states is metres.
    assert!(((c.predicted_km * 1e3) - c.da_m.abs()).abs() < 20.0, "{c:?}");
    let n = std::f64::consts::TAU / period;
    let at_50_m = 0.02_f64.to_radians() / (1.5 * n * 50.0 / R0);
    let ahead = c.at.seconds_since(&e1);
    assert!(ahead > 0.0 && ahead < at_50_m && c.at < cp.end, "{c:?}");
    assert_eq!(flag.command_plan_id, Some(cp.id));
    let queued = drift_jobs(&w).await;
    assert_eq!(queued.len(), 1, "{queued:?}");
    assert_eq!(queued[0].kind, JobKind::CommandPlan);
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
    a_pass_below_the_minimum_ahead_of_the_commands_on_board_flags_the_formation_within_the_thresholds,
    without_a_plan_there_is_nothing_to_compare,
);
