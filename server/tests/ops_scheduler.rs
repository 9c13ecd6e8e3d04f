#![allow(clippy::unwrap_used, clippy::expect_used)]
//! The scheduler over the operations, on both backends, driven by a manual clock (nothing waits
//! for wall-clock time): each due slot runs once, leases fence a dead worker's writes, failures
//! retry with backoff, and a service clock started in the past or the future schedules on itself.

mod common;

use std::sync::Arc;

use serde_json::json;

use common::world::{World, at, check_commands, cubesat, world, world_at};
use dragfleet::model::actor::{Actor, OperatorName};
use dragfleet::model::job::{Job, JobFence, JobKind, JobState};
use dragfleet::model::satellite::SatelliteInput;
use dragfleet::ops::{Context, command_plans, formations, jobs, plans, satellites, views};
use dragfleet::scheduler::{Scheduler, SchedulerSettings};
use dragfleet::storage::Storage;

fn scheduler(ctx: &Context, owner: &str) -> Scheduler {
    Scheduler::new(ctx.clone(), owner, SchedulerSettings::default())
}

fn ops_actor() -> Actor {
    Actor::Operator(OperatorName::parse("user", "ops").unwrap())
}

async fn jobs_of(w: &World) -> Vec<Job> {
    jobs::list(&w.ctx, Some(w.formation), Some(500)).await.unwrap()
}

async fn a_formation_shows_its_cadences_and_next_runs(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "sched"})).await;
    w.clock.set(&at("2027-01-04T01:59:59Z"));
    let f = formations::get(&w.ctx, w.formation).await.unwrap();
    assert_eq!(f.spec.replan_at_utc.to_string(), "02:00");
    assert_eq!(f.spec.command_plan_weekday.as_str(), "monday");
    assert_eq!(f.schedule.next_replan, at("2027-01-04T02:00:00Z"));
    assert_eq!(f.schedule.next_command_plan, at("2027-01-11T00:00:00Z"));
}

/// The world made at Sunday 01:00, before that day's 02:00 re-plan slot (slots before a
/// formation existed are not run).
async fn sunday_world(store: Arc<dyn Storage>) -> World {
    world_at(store, json!({"name": "sched"}), "2027-01-03T01:00:00Z").await
}

async fn each_due_slot_runs_once_even_with_a_second_worker(store: Arc<dyn Storage>) {
    let w = sunday_world(store).await;
    let sched = scheduler(&w.ctx, "worker-a");
    // Monday 01:59:59: due are Sunday's 02:00 re-plan and Monday's 00:00 command plan (2027-01-04
    // is a Monday).
    w.clock.set(&at("2027-01-04T01:59:59Z"));
    let r = sched.tick().await.unwrap();
    assert_eq!((r.enqueued, r.ran.len()), (2, 2), "{r:?}");
    let js = jobs_of(&w).await;
    for j in &js {
        assert_eq!((j.state, j.attempts), (JobState::Succeeded, 1), "{j:?}");
    }
    let replan = js.iter().find(|j| j.kind == JobKind::Replan).unwrap();
    assert_eq!(replan.slot, at("2027-01-03T02:00:00Z"));
    assert!(replan.plan_id.is_some());
    let cmd = js.iter().find(|j| j.kind == JobKind::CommandPlan).unwrap();
    assert_eq!(cmd.slot, at("2027-01-04T00:00:00Z"));
    // The same slots again: nothing new runs, also from a second worker.
    let r = sched.tick().await.unwrap();
    assert_eq!((r.enqueued, r.ran.len()), (0, 0));
    let r = scheduler(&w.ctx, "worker-b").tick().await.unwrap();
    assert_eq!((r.enqueued, r.ran.len()), (0, 0));
    // Two plans: the re-plan's, and the one the command plan starts from (at its window's start).
    assert_eq!(plans::list(&w.ctx, w.formation, None).await.unwrap().len(), 2);
    // 02:00 Monday: the nightly re-plan.
    w.clock.set(&at("2027-01-04T02:00:00Z"));
    let r = sched.tick().await.unwrap();
    assert_eq!((r.enqueued, r.ran.len()), (1, 1));
    assert_eq!(plans::list(&w.ctx, w.formation, None).await.unwrap().len(), 3);
}

async fn the_weekly_command_plan_is_a_scheduler_draft_covering_seven_days(store: Arc<dyn Storage>) {
    let w = sunday_world(store).await;
    // On time, Monday 00:00: the window is the slot's week, from a plan made for its start.
    w.clock.set(&at("2027-01-04T00:00:00Z"));
    scheduler(&w.ctx, "worker-a").tick().await.unwrap();
    let cps = command_plans::list(&w.ctx, w.formation, None).await.unwrap();
    let cp = &cps[0];
    assert_eq!(cp.state.as_str(), "draft");
    assert_eq!(cp.created_by, "scheduler");
    assert_eq!(
        (cp.start, cp.end),
        (at("2027-01-04T00:00:00Z"), at("2027-01-11T00:00:00Z"))
    );
    let plan = plans::get(&w.ctx, cp.plan_id).await.unwrap();
    // The command plan's first orbit is its plan's.
    assert_eq!(plan.epoch, cp.start);
    // ~110 passes a week per satellite, nearly all flown exactly as planned.
    let checked = check_commands(&cp.document, cp.end, plan.epoch, &plan.result, 120.0);
    assert!(checked > 180, "{checked}");
}

async fn the_weekly_command_plan_is_drafted_twelve_hours_before_its_window(store: Arc<dyn Storage>) {
    let w = sunday_world(store).await;
    let sched = scheduler(&w.ctx, "worker-a");
    // Sunday 11:59:59: Monday 00:00's command plan is not due yet (its lead is 12 h).
    w.clock.set(&at("2027-01-03T11:59:59Z"));
    sched.tick().await.unwrap();
    assert!(
        jobs_of(&w).await.iter().all(|j| j.kind != JobKind::CommandPlan),
        "drafted before its lead"
    );
    // Sunday noon: drafted, for the window that opens at Monday 00:00, from a plan made for then.
    w.clock.set(&at("2027-01-03T12:00:00Z"));
    sched.tick().await.unwrap();
    let cp = command_plans::list(&w.ctx, w.formation, None)
        .await
        .unwrap()
        .remove(0);
    assert_eq!(cp.created_at, at("2027-01-03T12:00:00Z"));
    assert_eq!(
        (cp.start, cp.end),
        (at("2027-01-04T00:00:00Z"), at("2027-01-11T00:00:00Z"))
    );
    assert_eq!(plans::get(&w.ctx, cp.plan_id).await.unwrap().epoch, cp.start);
}

async fn a_late_weekly_command_plan_starts_at_the_next_minute_and_ends_with_its_week(
    store: Arc<dyn Storage>,
) {
    let w = sunday_world(store).await;
    // Two hours late (the service was down): never a window in the past.
    w.clock.set(&at("2027-01-04T01:59:30Z"));
    scheduler(&w.ctx, "worker-a").tick().await.unwrap();
    let cp = command_plans::list(&w.ctx, w.formation, None)
        .await
        .unwrap()
        .remove(0);
    assert_eq!(
        (cp.start, cp.end),
        (at("2027-01-04T02:00:00Z"), at("2027-01-11T00:00:00Z"))
    );
    assert_eq!(plans::get(&w.ctx, cp.plan_id).await.unwrap().epoch, cp.start);
}

async fn a_dead_workers_job_runs_again_after_its_lease_and_its_late_write_is_refused(
    store: Arc<dyn Storage>,
) {
    let w = world(store, json!({"name": "lease"})).await;
    let sched = scheduler(&w.ctx, "worker-a");
    let queued = jobs::queue(&w.ctx, w.formation, JobKind::Replan, &ops_actor())
        .await
        .unwrap();
    let now = w.ctx.now();
    let dead = w
        .ctx
        .store
        .claim_job("dead-worker", now, now.plus_seconds(300.0))
        .await
        .unwrap()
        .unwrap();
    assert_eq!(dead.id, queued.id);
    w.clock.advance_s(10.0);
    assert!(
        sched.run_next().await.unwrap().is_none(),
        "a held lease is not taken"
    );
    w.clock.advance_s(300.0);
    assert_eq!(sched.run_next().await.unwrap().map(|j| j.id), Some(dead.id));
    let again = jobs_of(&w).await.into_iter().find(|j| j.id == queued.id).unwrap();
    assert_eq!((again.state, again.attempts), (JobState::Succeeded, 2));
    // The dead worker wakes up and writes its plan: refused, nothing stored.
    let before = plans::list(&w.ctx, w.formation, None).await.unwrap().len();
    let newest = plans::list(&w.ctx, w.formation, Some(1)).await.unwrap()[0].id;
    let snapshot_plan = plans::get(&w.ctx, newest).await.unwrap();
    let stale = dragfleet::model::plan::NewPlan {
        formation_id: w.formation,
        created_at: w.ctx.now(),
        input: snapshot_plan.input,
        result: snapshot_plan.result,
    };
    let fence = JobFence {
        job_id: dead.id,
        owner: "dead-worker".into(),
    };
    let late = w
        .ctx
        .store
        .create_plan(&stale, "dead-worker", Some(&fence))
        .await
        .unwrap();
    assert!(late.is_none(), "a lost lease commits nothing");
    assert_eq!(
        plans::list(&w.ctx, w.formation, None).await.unwrap().len(),
        before
    );
}

async fn a_failing_job_is_retried_with_backoff_then_fails_with_its_error(store: Arc<dyn Storage>) {
    let w = world(store, json!({"name": "retry"})).await;
    let sched = scheduler(&w.ctx, "worker-a");
    let sat = |v| serde_json::from_value::<SatelliteInput>(v).unwrap();
    let lone = satellites::create(
        &w.ctx,
        sat(cubesat("cube-untracked", 70009)),
        &common::world::seeder(),
    )
    .await
    .unwrap();
    let input = serde_json::from_value(json!({"name": "no-tracking", "chief_id": w.ids.0,
        "members": [{"satellite_id": lone.id, "l": 1}], "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000}))
    .unwrap();
    let f2 = formations::create(&w.ctx, input, &common::world::seeder())
        .await
        .unwrap()
        .id;
    let job = jobs::queue(&w.ctx, f2, JobKind::Replan, &ops_actor())
        .await
        .unwrap();
    let find = || async {
        jobs::list(&w.ctx, Some(f2), None)
            .await
            .unwrap()
            .into_iter()
            .find(|j| j.id == job.id)
            .unwrap()
    };
    sched.run_next().await.unwrap();
    let j = find().await;
    assert_eq!((j.state, j.attempts), (JobState::Queued, 1), "{j:?}");
    assert!(j.error.as_deref().unwrap().contains("no tracking"), "{j:?}");
    // The first retry waits the backoff (300 s), the second twice that.
    assert_eq!(j.run_after, w.ctx.now().plus_seconds(300.0));
    w.clock.advance_s(299.0);
    assert!(sched.run_next().await.unwrap().is_none());
    for _ in 0..2 {
        w.clock.advance_s(2.0 * 3600.0);
        sched.run_next().await.unwrap();
    }
    let j = find().await;
    assert_eq!((j.state, j.attempts), (JobState::Failed, 3), "{j:?}");
    assert!(j.finished_at.is_some());
}

/// A drill clock far from the wall clock: the formation is created on it, and its slots follow
/// it. `start` is a Monday 03:00 UTC.
async fn slots_follow_a_clock_started_at(store: Arc<dyn Storage>, start: &str) {
    let name = start;
    {
        let w = world_at(store, json!({"name": "drill"}), start).await;
        let f = formations::get(&w.ctx, w.formation).await.unwrap();
        assert_eq!(f.created_at, at(start), "created on the service clock");
        let sched = scheduler(&w.ctx, name);
        // 03:00 Monday: that day's 02:00 re-plan and 00:00 command plan predate the formation.
        assert_eq!(sched.enqueue_due().await.unwrap(), 0, "{name}");
        // A day later the 02:00 re-plan is due; a week later Monday's command plan too.
        w.clock.advance_s(86_400.0);
        assert_eq!(sched.enqueue_due().await.unwrap(), 1, "{name}");
        w.clock.advance_s(6.0 * 86_400.0);
        assert_eq!(sched.enqueue_due().await.unwrap(), 2, "{name}");
        let mut js = jobs::list(&w.ctx, Some(w.formation), None).await.unwrap();
        js.sort_by_key(|j| j.slot);
        let day = |d: f64, h: f64| at(start).plus_seconds(d * 86_400.0 + (h - 3.0) * 3600.0);
        let got: Vec<_> = js.iter().map(|j| (j.kind, j.slot)).collect();
        assert_eq!(
            got,
            vec![
                (JobKind::Replan, day(1.0, 2.0)),
                (JobKind::CommandPlan, day(7.0, 0.0)),
                (JobKind::Replan, day(7.0, 2.0)),
            ],
            "{name}"
        );
        assert!(
            js.iter().all(|j| j.created_at > at(start)),
            "{name}: rows stamped on the same clock"
        );
    }
}

async fn a_service_clock_started_in_the_past_schedules_on_itself(store: Arc<dyn Storage>) {
    // 2020-06-01 was a Monday.
    slots_follow_a_clock_started_at(store, "2020-06-01T03:00:00Z").await;
}

async fn a_service_clock_started_in_the_future_schedules_on_itself(store: Arc<dyn Storage>) {
    // 2030-06-03 is a Monday.
    slots_follow_a_clock_started_at(store, "2030-06-03T03:00:00Z").await;
}

/// The formation's state and the fleet report one age, through the operations and through HTTP.
async fn ages_on_a_clock_at(store: Arc<dyn Storage>, start: &str, age_s: f64) {
    {
        let w = world_at(store, json!({"name": "ages"}), start).await;
        let state = formations::state(&w.ctx, w.formation).await.unwrap();
        // Whole seconds apart: equal to the microsecond.
        let same = |a: Option<f64>| a.is_some_and(|a| (a - age_s).abs() < 1e-6);
        assert!(same(Some(state.oldest_tracking_age_s)), "{start}: {state:?}");
        for e in views::fleet(&w.ctx).await.unwrap() {
            assert!(same(e.tracking_age_s), "{start}: {e:?}");
        }
        let c = common::Client::new(&w.ctx);
        let (_, s) = c.get(&format!("/api/v1/formations/{}/state", w.formation)).await;
        assert!(same(s["oldest_tracking_age_s"].as_f64()), "{s}");
        let (_, fleet) = c.get("/api/v1/fleet").await;
        for e in fleet.as_array().unwrap() {
            assert!(same(e["tracking_age_s"].as_f64()), "{e}");
        }
    }
}

async fn tracking_ages_on_a_later_service_clock_agree_everywhere(store: Arc<dyn Storage>) {
    // Tracking at 2027-01-03T12:00Z seen at 2027-01-05T12:00Z: 172 800 s old.
    ages_on_a_clock_at(store, "2027-01-05T12:00:00Z", 172_800.0).await;
}

async fn tracking_ages_on_an_earlier_service_clock_agree_everywhere(store: Arc<dyn Storage>) {
    // Seen from 2026-12-30T12:00Z (a drill clock started before the data): −345 600 s.
    ages_on_a_clock_at(store, "2026-12-30T12:00:00Z", -345_600.0).await;
}

on_both_backends!(
    a_formation_shows_its_cadences_and_next_runs,
    each_due_slot_runs_once_even_with_a_second_worker,
    the_weekly_command_plan_is_a_scheduler_draft_covering_seven_days,
    the_weekly_command_plan_is_drafted_twelve_hours_before_its_window,
    a_late_weekly_command_plan_starts_at_the_next_minute_and_ends_with_its_week,
    a_dead_workers_job_runs_again_after_its_lease_and_its_late_write_is_refused,
    a_failing_job_is_retried_with_backoff_then_fails_with_its_error,
    a_service_clock_started_in_the_past_schedules_on_itself,
    a_service_clock_started_in_the_future_schedules_on_itself,
    tracking_ages_on_a_later_service_clock_agree_everywhere,
    tracking_ages_on_an_earlier_service_clock_agree_everywhere,
);
