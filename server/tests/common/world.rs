//! A seeded world: two CubeSats (the paper's: 1.5 kg, C_d 2.2, 0.075 / 0.015 m²) with GPS
//! states on a circular 440 km / 51.5° orbit, the member 100 m below the chief, and a formation
//! of the two (one relative revolution, ±10 km, 1000 orbits) — built through the operations on a
//! manual clock at the tracking epoch. Plus the checks the command-plan tests share.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use std::sync::Arc;

use serde_json::{Value, json};

use dragfleet::ingest::BodyFormat;
use dragfleet::model::Epoch;
use dragfleet::model::actor::{Actor, OperatorName};
use dragfleet::model::command_plan::CommandDocument;
use dragfleet::model::formation::FormationInput;
use dragfleet::model::job::{JobFence, JobOutcome};
use dragfleet::model::plan::PlanResult;
use dragfleet::model::satellite::SatelliteInput;
use dragfleet::ops::{Context, ManualClock, formations, satellites, tracking};
use dragfleet::storage::Storage;
use flight_dynamics::propagator::AttitudeMode;

/// WGS-84 μ [m³/s²] (NIMA TR8350.2), for the circular states below.
pub const MU: f64 = 3.986_004_418e14;
/// Radius of the chief's circular orbit: R_E (WGS-84) + 440 km.
pub const R0: f64 = 6_378_137.0 + 440e3;
/// The tracking epoch and the clock's start: a Sunday noon.
pub const E0: &str = "2027-01-03T12:00:00Z";

/// An operator by name.
pub fn operator(name: &str) -> Actor {
    Actor::Operator(OperatorName::parse("operator", name).unwrap())
}

/// The operator the world's writes are made by.
pub fn seeder() -> Actor {
    operator("seeder")
}

/// An instant.
pub fn at(s: &str) -> Epoch {
    Epoch::parse(s).unwrap()
}

/// The paper's CubeSat.
pub fn cubesat(name: &str, norad: i64) -> Value {
    json!({ "name": name, "norad_id": norad, "mass_kg": 1.5, "drag_coefficient": 2.2, "area_high_m2": 0.075, "area_low_m2": 0.015 })
}

/// A GPS state on a circular 51.5° orbit (GCRF, node on +x): radius r, argument of latitude u.
pub fn gps(norad: i64, epoch: &str, r: f64, u_rad: f64) -> Value {
    let v = (MU / r).sqrt();
    let i = 51.5_f64.to_radians();
    let (su, cu) = u_rad.sin_cos();
    json!({"norad_id": norad, "epoch": epoch, "frame": "GCRF",
           "position_m": [r * cu, r * su * i.cos(), r * su * i.sin()],
           "velocity_m_s": [-v * su, v * cu * i.cos(), v * cu * i.sin()]})
}

/// The world.
pub struct World {
    /// The operations, on the manual clock.
    pub ctx: Context,
    /// The clock, at E0.
    pub clock: Arc<ManualClock>,
    /// The chief (norad 70001) and the member (70002).
    pub ids: (i64, i64),
    /// The formation.
    pub formation: i64,
}

/// Ingest GPS states as JSON through the operation.
pub async fn post_gps(ctx: &Context, states: Vec<Value>) -> tracking::IngestReport {
    tracking::ingest(
        ctx,
        json!({ "states": states }).to_string(),
        BodyFormat::Gps,
        None,
        &seeder(),
    )
    .await
    .unwrap()
}

/// Seed the world; `extra` overrides the formation's fields (its `name` is appended).
pub async fn world(store: Arc<dyn Storage>, extra: Value) -> World {
    world_at(store, extra, E0).await
}

/// The same world with the service clock at `clock` (the tracking is still at E0).
pub async fn world_at(store: Arc<dyn Storage>, extra: Value, clock: &str) -> World {
    world_tracked_at(store, extra, clock, E0, (70001, 70002)).await
}

/// The same world with the tracking at `tracking`, the service clock at `clock`, and the chief
/// and member under the catalog numbers `norads` (named after them unless they are the usual).
pub async fn world_tracked_at(
    store: Arc<dyn Storage>,
    extra: Value,
    clock: &str,
    tracking: &str,
    norads: (i64, i64),
) -> World {
    let clock = Arc::new(ManualClock::new(&at(clock)));
    let ctx = Context::new(store).with_clock(clock.clone());
    let sat = |v: Value| serde_json::from_value::<SatelliteInput>(v).unwrap();
    let name = |n: i64, usual: &str| {
        if (n, usual) == (70001, "cube-a") || (n, usual) == (70002, "cube-b") {
            usual.to_owned()
        } else {
            format!("cube-{n}")
        }
    };
    let a = satellites::create(&ctx, sat(cubesat(&name(norads.0, "cube-a"), norads.0)), &seeder())
        .await
        .unwrap();
    let b = satellites::create(&ctx, sat(cubesat(&name(norads.1, "cube-b"), norads.1)), &seeder())
        .await
        .unwrap();
    // The tracking is received at its epoch (an epoch more than a day after the service clock
    // is refused), then the clock goes back to where the world runs.
    let start = ctx.now();
    clock.set(&at(tracking));
    let r = post_gps(
        &ctx,
        vec![
            gps(norads.0, tracking, R0, 0.0),
            gps(norads.1, tracking, R0 - 100.0, 0.0),
        ],
    )
    .await;
    assert_eq!(r.accepted, 2, "{r:?}");
    clock.set(&start);
    let mut f = json!({"name": format!("pair-{}", extra["name"].as_str().unwrap_or("x")), "chief_id": a.id,
                       "members": [{"satellite_id": b.id, "dtheta_f_deg": 0.0, "l": 1}],
                       "da_min_km": -10.0, "da_max_km": 10.0, "horizon_orbits": 1000});
    for (k, v) in extra.as_object().unwrap() {
        if k != "name" {
            f[k] = v.clone();
        }
    }
    let input: FormationInput = serde_json::from_value(f).unwrap();
    let fv = formations::create(&ctx, input, &seeder()).await.unwrap();
    World {
        ctx,
        clock,
        ids: (a.id, b.id),
        formation: fv.id,
    }
}

/// HIGH_DRAG time of a command list within [a, b] (ending at `end`) [s], from the commands alone.
pub fn high_s(cmds: &[dragfleet::model::command_plan::CommandEntry], a: Epoch, b: Epoch, end: Epoch) -> f64 {
    let mut total = 0.0;
    for (k, c) in cmds.iter().enumerate() {
        let next = cmds.get(k + 1).map_or(end, |n| n.time);
        if c.command == AttitudeMode::HighDrag {
            total += next.min(b).seconds_since(&c.time.max(a)).max(0.0);
        }
    }
    total
}

/// The plan's mean u over [a, b], computed here from the plan's u and period (midpoint rule,
/// 4000 samples; u_min = 0.2 outside the plan).
pub fn planned_u(epoch: Epoch, result: &PlanResult, row: usize, a: Epoch, b: Epoch) -> f64 {
    let (a, b) = (a.seconds_since(&epoch), b.seconds_since(&epoch));
    let u = &result.u[row];
    let n = 4000;
    let mut sum = 0.0;
    for k in 0..n {
        let t = a + (k as f64 + 0.5) / n as f64 * (b - a);
        let i = (t / result.period_s).floor();
        sum += if i >= 0.0 && (i as usize) < u.len() {
            u[i as usize]
        } else {
            0.2
        };
    }
    sum / n as f64
}

/// Commands fly the plan: each unadjusted pass's commanded drag (the document's `commanded_u`,
/// which weighs HIGH time by where on the orbit the drag is taken) reproduces the plan's mean u
/// computed here within 1%; the HIGH time itself is that u within the spread of drag around the
/// orbit (physics: over the equator the 51.5° orbit is 13 km lower above the WGS-84 ellipsoid
/// than at its top, exp(13 km / H ≈ 58 km) ≈ 1.25, and a mean e ≤ 0.001 moves the radius a further
/// ±7 km: a window can take 0.7–1.45 times its time share of the drag); switches respect the
/// dwell. Whether that drag is right is flown in the propagator (tests/flown.rs). The passes
/// checked.
pub fn check_commands(
    doc: &CommandDocument,
    end: Epoch,
    plan_epoch: Epoch,
    result: &PlanResult,
    dwell_s: f64,
) -> usize {
    let mut checked = 0;
    for (row, s) in doc.satellites.iter().enumerate() {
        assert_eq!(s.commands_count, s.commands.len());
        for w in s.commands.windows(2).skip(1) {
            assert!(
                w[1].time.seconds_since(&w[0].time) >= dwell_s - 1e-6,
                "switches closer than the dwell: {w:?}"
            );
        }
        for p in s.passes.iter().filter(|p| !p.adjusted) {
            let want = planned_u(plan_epoch, result, row, p.start, p.end);
            assert!(
                (p.commanded_u - want).abs() <= 0.01 * want,
                "pass {p:?}: commanded {} vs plan {want}",
                p.commanded_u
            );
            // The HIGH share of the pass's time against the share of its drag the plan asks.
            let time_share = high_s(&s.commands, p.start, p.end, end) / p.end.seconds_since(&p.start);
            let drag_share = (want - 0.2) / 0.8;
            if drag_share > 0.01 {
                let ratio = drag_share / time_share.max(1e-9);
                assert!(
                    (0.7..=1.45).contains(&ratio),
                    "pass {p:?}: drag share {drag_share} over time share {time_share}"
                );
            }
            checked += 1;
        }
    }
    checked
}

/// Claim the only runnable job at `t` and fail it for good.
pub async fn fail_at(store: &Arc<dyn Storage>, id: i64, t: Epoch) {
    let job = store
        .claim_job("worker", t, t.plus_seconds(300.0))
        .await
        .unwrap()
        .unwrap();
    assert_eq!(job.id, id);
    let fence = JobFence {
        job_id: id,
        owner: "worker".into(),
    };
    let failed = JobOutcome::Failed {
        error: "injected".into(),
    };
    assert!(store.fail_job(&fence, &failed, t).await.unwrap());
}
