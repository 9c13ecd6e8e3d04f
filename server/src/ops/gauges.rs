//! The gauges of `/metrics` read from the stored state at each scrape: what an operator is woken
//! for (tracking age, the drift flag, failed and overdue jobs, the command plan on board and the
//! next uplink, plan solve time), per satellite and formation. A scrape is a handful of queries
//! whatever the fleet's size: the fleet's latest tracking in one, the formations in one, the job
//! tallies in one, the command plans on board and approved (each judged per formation), and the
//! newest plans' solver times in one.
//!
//! Every instant is Unix seconds (`_timestamp_seconds`), every age on the service clock
//! ([`Context::now`]), which is Prometheus' `time()` except on a drill clock. A satellite without
//! tracking or a formation without a plan has no series of that gauge.

use super::{Context, OpsError};
use crate::metrics::Gauges;
use crate::model::Epoch;
use crate::model::command_plan::CommandPlanState;
use crate::model::job::{JobKind, JobState};

/// A queued job whose `run_after` is more than this far past is overdue [s]: three scheduler
/// leases (300 s each), so a job that waits for its formation's re-plan, or for a worker whose
/// lease is running out, is not yet overdue, while a scheduler that is off or stuck is reported
/// within a quarter of an hour.
pub const JOB_OVERDUE_GRACE_S: f64 = 900.0;

/// Every family this module writes, with its help: declared on every scrape, samples or not.
pub const FAMILIES: &[(&str, &str)] = &[
    (
        "dragfleet_state_readable",
        "1 when the stored state behind the other dragfleet_ gauges was read at this scrape, 0 when the database failed (the state gauges are then absent).",
    ),
    (
        "dragfleet_satellite_tracking_age_seconds",
        "Service clock minus the epoch of the satellite's latest tracking record in use (not quarantined); absent without tracking. Plans and command plans refuse tracking older than dragfleet_tracking_age_limit_seconds.",
    ),
    (
        "dragfleet_tracking_age_limit_seconds",
        "Tracking older than this is refused by plans and command plans unless the request accepts it (max_tracking_age_h).",
    ),
    (
        "dragfleet_formation_drift_flag",
        "1 while the drift watch's flag is raised (tracking departed from the latest plan's prediction by more than the formation's thresholds), 0 otherwise; the next plan clears it.",
    ),
    (
        "dragfleet_formation_drift_departure_ratio",
        "The raised flag's departure in units of the formation's thresholds: max(|dtheta departure| / drift_dtheta_deg, |da departure| / drift_da_m), above 1 when raised; absent when clear.",
    ),
    (
        "dragfleet_formation_drift_dtheta_departure_degrees",
        "The raised flag's measured minus predicted along-track separation dtheta of the member that departed most [deg]; absent when clear.",
    ),
    (
        "dragfleet_formation_drift_da_departure_meters",
        "The raised flag's measured minus predicted semi-major axis difference da of the member that departed most [m]; absent when clear.",
    ),
    (
        "dragfleet_jobs",
        "Jobs of the formation by kind and state (queued, running, succeeded, failed).",
    ),
    (
        "dragfleet_jobs_overdue",
        "Queued jobs of the formation and kind whose run_after is more than 900 s past: the scheduler is off, stuck or starved.",
    ),
    (
        "dragfleet_jobs_failed_since_success",
        "Failed jobs of the formation and kind that finished after its latest successful job of that kind (all failed ones when none succeeded); 0 once a later job succeeds.",
    ),
    (
        "dragfleet_formation_command_plan_end_timestamp_seconds",
        "End of the window of the command plan on board (exported) [Unix s]: the satellites hold the formation's default attitude after it; absent when none was ever exported.",
    ),
    (
        "dragfleet_formation_next_uplink_due_timestamp_seconds",
        "When the next command plan must be on board [Unix s]: the end of the plan on board, or the window start of an approved plan waiting for uplink if earlier (commands take effect only once uplinked, so those before the uplink are lost). The scheduler drafts each week's command plan at its command slot with no lead time, so no lead is subtracted. Absent with nothing on board or approved.",
    ),
    (
        "dragfleet_formation_plan_solve_seconds",
        "LP solver time of the formation's newest plan; absent without a plan.",
    ),
];

/// Unix seconds of an instant.
fn unix_s(e: &Epoch) -> f64 {
    e.unix_us() as f64 / 1e6
}

/// Every family declared, no samples.
fn declared() -> Gauges {
    let mut g = Gauges::default();
    for (name, help) in FAMILIES {
        g.declare(name, help);
    }
    g
}

/// The gauge families, with their samples from the stored state.
pub async fn gauges(ctx: &Context) -> Gauges {
    let mut g = declared();
    if let Err(e) = read(ctx, &mut g).await {
        // The counters are still worth scraping; the state gauges go absent and this says why.
        tracing::warn!(error = %e.operator_message(), "metrics: the stored state could not be read");
        g = declared();
        g.set("dragfleet_state_readable", &[], 0.0);
        return g;
    }
    g.set("dragfleet_state_readable", &[], 1.0);
    g
}

async fn read(ctx: &Context, g: &mut Gauges) -> Result<(), OpsError> {
    let now = ctx.now();
    g.set(
        "dragfleet_tracking_age_limit_seconds",
        &[],
        ctx.limits.max_tracking_age_s,
    );
    // Windows of zero: the "earlier" record is the latest itself; only the latest is read here.
    for sat in ctx.store.fleet_tracking(0, 0).await? {
        let Some(latest) = sat.latest else { continue };
        let norad = sat.norad_id.map(|n| n.to_string());
        let mut labels = vec![("satellite", sat.name.as_str())];
        if let Some(n) = norad.as_deref() {
            labels.push(("norad_id", n));
        }
        g.set(
            "dragfleet_satellite_tracking_age_seconds",
            &labels,
            now.seconds_since(&latest.epoch),
        );
    }

    let formations = ctx.store.list_formations().await?;
    let tallies = ctx
        .store
        .job_tallies(now.plus_seconds(-JOB_OVERDUE_GRACE_S))
        .await?;
    let on_board = ctx.store.on_board_command_plans().await?;
    let approved = ctx.store.approved_command_plans().await?;
    let solves = ctx.store.latest_solve_times().await?;
    for f in &formations {
        let id = f.id.to_string();
        let fl = [("formation", f.spec.name.as_str()), ("formation_id", id.as_str())];
        g.set(
            "dragfleet_formation_drift_flag",
            &fl,
            f64::from(u8::from(f.drift.is_some())),
        );
        if let Some(d) = &f.drift {
            let ratio = d.departure_ratio();
            // Thresholds are validated positive; a flag stored with a zero one has no ratio.
            if ratio.is_finite() {
                g.set("dragfleet_formation_drift_departure_ratio", &fl, ratio);
            }
            g.set(
                "dragfleet_formation_drift_dtheta_departure_degrees",
                &fl,
                d.dtheta_departure_deg,
            );
            g.set(
                "dragfleet_formation_drift_da_departure_meters",
                &fl,
                d.da_departure_m,
            );
        }

        // Every kind and state, zeros included: a series that vanishes reads as "no data", not 0.
        for kind in JobKind::ALL {
            let mine = |t: &&crate::model::job::JobTally| t.formation_id == f.id && t.kind == *kind;
            let kl = [fl[0], fl[1], ("kind", kind.as_str())];
            for state in JobState::ALL {
                let n = tallies
                    .iter()
                    .filter(mine)
                    .filter(|t| t.state == *state)
                    .map(|t| t.count)
                    .sum::<i64>();
                let sl = [kl[0], kl[1], kl[2], ("state", state.as_str())];
                g.set("dragfleet_jobs", &sl, n as f64);
            }
            let overdue: i64 = tallies.iter().filter(mine).map(|t| t.overdue).sum();
            let failed: i64 = tallies.iter().filter(mine).map(|t| t.failed_since_success).sum();
            g.set("dragfleet_jobs_overdue", &kl, overdue as f64);
            g.set("dragfleet_jobs_failed_since_success", &kl, failed as f64);
        }

        let on_board_end = on_board
            .iter()
            .filter(|cp| cp.formation_id == f.id)
            .map(|cp| cp.end)
            .max();
        if let Some(end) = on_board_end {
            g.set(
                "dragfleet_formation_command_plan_end_timestamp_seconds",
                &fl,
                unix_s(&end),
            );
        }
        // An approved plan judged outdated can no longer be exported: it is not waiting.
        let waiting_start = approved
            .iter()
            .filter(|cp| cp.formation_id == f.id && cp.state == CommandPlanState::Approved)
            .map(|cp| cp.start)
            .min();
        let due = match (on_board_end, waiting_start) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        if let Some(due) = due {
            g.set(
                "dragfleet_formation_next_uplink_due_timestamp_seconds",
                &fl,
                unix_s(&due),
            );
        }

        if let Some(s) = solves.iter().find(|s| s.formation_id == f.id) {
            g.set("dragfleet_formation_plan_solve_seconds", &fl, s.solve_time_s);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{FAMILIES, JOB_OVERDUE_GRACE_S};

    #[test]
    fn every_family_is_named_once_and_the_overdue_help_states_the_grace() {
        let mut names: Vec<&str> = FAMILIES.iter().map(|(n, _)| *n).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), FAMILIES.len());
        let (_, help) = FAMILIES
            .iter()
            .find(|(n, _)| *n == "dragfleet_jobs_overdue")
            .unwrap();
        assert!(
            help.contains(&format!("{} s", JOB_OVERDUE_GRACE_S as i64)),
            "{help}"
        );
    }
}
