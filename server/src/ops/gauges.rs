//! The gauges of `/metrics` read from the stored state at each scrape: what an operator is woken
//! for (tracking age, the drift flag, failed and overdue jobs, the command plan on board and the
//! next uplink, plan solve time), per satellite and formation. The state is read once into
//! [`Facts`], which the dashboard's alarms (`ops::alarms`) judge as well, so a gauge and an alarm
//! never disagree about what is stored. A read is a handful of queries whatever the fleet's size:
//! the fleet's latest tracking in one, the formations in one, the job tallies in one, the command
//! plans on board and approved (each judged per formation), the newest plans' solver times in
//! one, and when the raised drift flags were first raised in one.
//!
//! Every instant is Unix seconds (`_timestamp_seconds`), every age on the service clock
//! ([`Context::now`]), which is Prometheus' `time()` except on a drill clock. A satellite without
//! tracking or a formation without a plan has no series of that gauge.

use super::{Context, OpsError};
use crate::metrics::Gauges;
use crate::model::Epoch;
use crate::model::command_plan::CommandPlanState;
use crate::model::drift::DriftFlag;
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
        "When the next command plan must be on board [Unix s]: the end of the plan on board, or the window start of an approved plan waiting for uplink if earlier (commands take effect only once uplinked, so those before the uplink are lost). The scheduler drafts each week's command plan 12 h before its window, so that it can be approved and uplinked by then. Absent with nothing on board or approved.",
    ),
    (
        "dragfleet_formation_plan_solve_seconds",
        "LP solver time of the formation's newest plan; absent without a plan.",
    ),
    (
        "dragfleet_formation_plan_pairs_too_close",
        "Pairs the formation's newest plan was made to keep apart (keep_apart) and still brings closer than its min_separation_km: a scheduled re-plan plans with the bounds that fit rather than leave the fleet uncommanded. Absent without a plan.",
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

/// The stored state the gauges and the alarms are computed from, read at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct Facts {
    /// When it was read (service clock).
    pub now: Epoch,
    /// Tracking older than this is refused by plans and command plans [s].
    pub tracking_age_limit_s: f64,
    /// The satellites with tracking in use, in the fleet's order (by id).
    pub satellites: Vec<SatelliteFacts>,
    /// Every formation, by id.
    pub formations: Vec<FormationFacts>,
}

/// A tracked satellite.
#[derive(Debug, Clone, PartialEq)]
pub struct SatelliteFacts {
    /// Satellite.
    pub id: i64,
    /// Its name.
    pub name: String,
    /// Its catalog number.
    pub norad_id: Option<i64>,
    /// The epoch of its latest tracking record in use.
    pub latest_epoch: Epoch,
}

/// A formation.
#[derive(Debug, Clone, PartialEq)]
pub struct FormationFacts {
    /// Formation.
    pub id: i64,
    /// Its name.
    pub name: String,
    /// The drift watch's flag, while raised.
    pub drift: Option<DriftFlag>,
    /// When the raised flag was first raised against the newest plan (the watch raises it again
    /// at each tracking that still departs), when the audit log says.
    pub drift_raised_since: Option<Epoch>,
    /// Its jobs, one entry per kind ([`JobKind::ALL`]'s order).
    pub jobs: Vec<JobFacts>,
    /// The end of the window of the command plan on board.
    pub on_board_end: Option<Epoch>,
    /// When the next command plan must be on board: the end of the plan on board, or the window
    /// start of an approved plan waiting for uplink if earlier.
    pub next_uplink_due: Option<Epoch>,
    /// The LP solver time of its newest plan [s].
    pub plan_solve_s: Option<f64>,
    /// Its newest plan: (id, pairs it was made to keep apart and brings closer than the minimum,
    /// when it was made).
    pub plan_too_close: Option<(i64, i64, Epoch)>,
}

/// A formation's jobs of one kind.
#[derive(Debug, Clone, PartialEq)]
pub struct JobFacts {
    /// The kind.
    pub kind: JobKind,
    /// How many are in each state, every state ([`JobState::ALL`]'s order), zeros included.
    pub by_state: Vec<(JobState, i64)>,
    /// Queued ones whose `run_after` is more than [`JOB_OVERDUE_GRACE_S`] past.
    pub overdue: i64,
    /// The earliest `run_after` of the overdue ones.
    pub oldest_overdue_run_after: Option<Epoch>,
    /// Failed ones that finished after the latest success of this kind (all failed ones when
    /// none succeeded).
    pub failed_since_success: i64,
    /// When the first of those finished.
    pub first_failed_since_success_at: Option<Epoch>,
}

/// Read the stored state at the service clock's now.
pub async fn facts(ctx: &Context) -> Result<Facts, OpsError> {
    let now = ctx.now();
    // Windows of zero: the "earlier" record is the latest itself; only the latest is read here.
    let satellites = ctx
        .store
        .fleet_tracking(0, 0)
        .await?
        .into_iter()
        .filter_map(|sat| {
            let latest = sat.latest?;
            Some(SatelliteFacts {
                id: sat.satellite_id,
                name: sat.name,
                norad_id: sat.norad_id,
                latest_epoch: latest.epoch,
            })
        })
        .collect();

    let formations = ctx.store.list_formations().await?;
    let tallies = ctx
        .store
        .job_tallies(now.plus_seconds(-JOB_OVERDUE_GRACE_S))
        .await?;
    let on_board = ctx.store.on_board_command_plans().await?;
    let approved = ctx.store.approved_command_plans().await?;
    let solves = ctx.store.latest_solve_times().await?;
    let raised = ctx.store.drift_raised_since().await?;
    let formations = formations
        .into_iter()
        .map(|f| {
            let jobs = JobKind::ALL
                .iter()
                .map(|kind| {
                    let mine: Vec<_> = tallies
                        .iter()
                        .filter(|t| t.formation_id == f.id && t.kind == *kind)
                        .collect();
                    JobFacts {
                        kind: *kind,
                        by_state: JobState::ALL
                            .iter()
                            .map(|state| {
                                let n = mine.iter().filter(|t| t.state == *state).map(|t| t.count).sum();
                                (*state, n)
                            })
                            .collect(),
                        overdue: mine.iter().map(|t| t.overdue).sum(),
                        oldest_overdue_run_after: mine
                            .iter()
                            .filter_map(|t| t.oldest_overdue_run_after)
                            .min(),
                        failed_since_success: mine.iter().map(|t| t.failed_since_success).sum(),
                        first_failed_since_success_at: mine
                            .iter()
                            .filter_map(|t| t.first_failed_since_success_at)
                            .min(),
                    }
                })
                .collect();
            let on_board_end = on_board
                .iter()
                .filter(|cp| cp.formation_id == f.id)
                .map(|cp| cp.end)
                .max();
            // An approved plan judged outdated can no longer be exported: it is not waiting.
            let waiting_start = approved
                .iter()
                .filter(|cp| cp.formation_id == f.id && cp.state == CommandPlanState::Approved)
                .map(|cp| cp.start)
                .min();
            let next_uplink_due = match (on_board_end, waiting_start) {
                (Some(a), Some(b)) => Some(a.min(b)),
                (a, b) => a.or(b),
            };
            FormationFacts {
                id: f.id,
                drift_raised_since: f
                    .drift
                    .as_ref()
                    .and(raised.iter().find(|r| r.formation_id == f.id))
                    .map(|r| r.since),
                name: f.spec.name,
                drift: f.drift,
                jobs,
                on_board_end,
                next_uplink_due,
                plan_solve_s: solves
                    .iter()
                    .find(|s| s.formation_id == f.id)
                    .map(|s| s.solve_time_s),
                plan_too_close: solves
                    .iter()
                    .find(|s| s.formation_id == f.id)
                    .map(|s| (s.plan_id, s.pairs_too_close, s.created_at)),
            }
        })
        .collect();
    Ok(Facts {
        now,
        tracking_age_limit_s: ctx.limits.max_tracking_age_s,
        satellites,
        formations,
    })
}

/// The gauge families, with their samples from the stored state.
pub async fn gauges(ctx: &Context) -> Gauges {
    match facts(ctx).await {
        Ok(f) => {
            let mut g = render(&f);
            g.set("dragfleet_state_readable", &[], 1.0);
            g
        }
        Err(e) => {
            // The counters are still worth scraping; the state gauges go absent and this says why.
            tracing::warn!(error = %e.operator_message(), "metrics: the stored state could not be read");
            let mut g = declared();
            g.set("dragfleet_state_readable", &[], 0.0);
            g
        }
    }
}

/// The gauges of the facts (every family declared, `dragfleet_state_readable` not set).
#[must_use]
pub fn render(facts: &Facts) -> Gauges {
    let mut g = declared();
    g.set(
        "dragfleet_tracking_age_limit_seconds",
        &[],
        facts.tracking_age_limit_s,
    );
    for sat in &facts.satellites {
        let norad = sat.norad_id.map(|n| n.to_string());
        let mut labels = vec![("satellite", sat.name.as_str())];
        if let Some(n) = norad.as_deref() {
            labels.push(("norad_id", n));
        }
        g.set(
            "dragfleet_satellite_tracking_age_seconds",
            &labels,
            facts.now.seconds_since(&sat.latest_epoch),
        );
    }

    for f in &facts.formations {
        let id = f.id.to_string();
        let fl = [("formation", f.name.as_str()), ("formation_id", id.as_str())];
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
        for jobs in &f.jobs {
            let kl = [fl[0], fl[1], ("kind", jobs.kind.as_str())];
            for (state, n) in &jobs.by_state {
                let sl = [kl[0], kl[1], kl[2], ("state", state.as_str())];
                g.set("dragfleet_jobs", &sl, *n as f64);
            }
            g.set("dragfleet_jobs_overdue", &kl, jobs.overdue as f64);
            g.set(
                "dragfleet_jobs_failed_since_success",
                &kl,
                jobs.failed_since_success as f64,
            );
        }

        if let Some(end) = &f.on_board_end {
            g.set(
                "dragfleet_formation_command_plan_end_timestamp_seconds",
                &fl,
                unix_s(end),
            );
        }
        if let Some(due) = &f.next_uplink_due {
            g.set(
                "dragfleet_formation_next_uplink_due_timestamp_seconds",
                &fl,
                unix_s(due),
            );
        }
        if let Some(s) = f.plan_solve_s {
            g.set("dragfleet_formation_plan_solve_seconds", &fl, s);
        }
        if let Some((_, pairs, _)) = f.plan_too_close {
            g.set("dragfleet_formation_plan_pairs_too_close", &fl, pairs as f64);
        }
    }
    g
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
