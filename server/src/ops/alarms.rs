//! The dashboard's alarms: the conditions the Prometheus rules of
//! `deploy/prometheus/dragfleet-alerts.yml` alert on, judged from the same stored state the
//! gauges of `/metrics` are read from ([`gauges::facts`]), shown in a banner on every page and
//! acknowledged by operators (Yamcs and COSMOS show their alarms this way).
//!
//! Each rule's expression is judged as the rule file writes it; the severity is the rule's
//! (`page` is `critical` here). Its `for:` is not waited out: that clause rides out the
//! scrape-to-scrape noise of a gauge before someone is woken, while an alarm is read from the
//! stored state itself and says since when its condition holds (`since`), so an operator looking
//! at the dashboard sees it at once. The service-level rules (down, 5xx) are about the process
//! answering, not about the stored state, and have no alarm; when the state cannot be read,
//! listing the alarms fails with that error (the banner says so), as the scrape reports
//! `dragfleet_state_readable 0`.
//!
//! An alarm is not stored. An occurrence of it is its key with the instant its condition started
//! (`since`); an operator's acknowledgement is stored per occurrence (with an audit entry), so
//! when a condition clears and comes back, the new occurrence is unacknowledged.

use std::collections::HashMap;

use serde::{Deserialize, Serialize};

use super::gauges::{self, Facts, FormationFacts, SatelliteFacts};
use super::{Context, OpsError};
use crate::model::alarm::{AlarmAck, NewAlarmAck};
use crate::model::audit::{AuditDetail, NewAudit, SubjectKind};
use crate::model::{Epoch, actor::Actor, check_printable};

/// DragfleetTrackingStale warns when the tracking age passes
/// `dragfleet_tracking_age_limit_seconds - 86400`: a day before plans refuse it [s].
pub const TRACKING_STALE_LEAD_S: f64 = 86_400.0;

/// DragfleetCommandPlanRunningOut warns when the command plan on board ends within
/// `2 * 86400` s [s].
pub const COMMAND_PLAN_RUNNING_OUT_S: f64 = 2.0 * 86_400.0;

/// The longest comment an acknowledgement keeps [characters]: a sentence or two for the log.
pub const MAX_COMMENT_CHARS: usize = 500;

/// How urgent an alarm is: the rule's severity (`page` is critical). Critical sorts first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// Someone must act now (the rule pages).
    Critical,
    /// To be looked at within the working day.
    Warning,
}

/// What an alarm is about.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AlarmSubject {
    /// A satellite or a formation.
    pub kind: SubjectKind,
    /// Its id.
    pub id: i64,
    /// Its name.
    pub name: String,
}

/// An active alarm.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Alarm {
    /// Stable for the condition and its subject: `tracking_stale:satellite:12`,
    /// `drift:formation:3`, `job_failed:formation:3:replan`.
    pub key: String,
    /// The Prometheus rule of the same condition (`DragfleetTrackingStale`).
    pub rule: &'static str,
    /// The rule's severity.
    pub severity: Severity,
    /// The satellite or formation.
    pub subject: AlarmSubject,
    /// What holds, with its figures, in words an operator acts on.
    pub message: String,
    /// When the condition started: with the key, the occurrence an acknowledgement names.
    pub since: Epoch,
    /// Who acknowledged this occurrence, when, and why; none while unacknowledged.
    pub acknowledged: Option<AlarmAck>,
}

/// The active alarms.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AlarmList {
    /// When they were judged (service clock).
    pub generated_at: Epoch,
    /// Critical first, then the oldest first.
    pub alarms: Vec<Alarm>,
}

/// An acknowledgement's body.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AcknowledgeInput {
    /// Why, or what is being done about it (optional; one line of text).
    #[serde(default)]
    pub comment: Option<String>,
}

/// Hours of seconds, for messages.
fn hours(s: f64) -> f64 {
    s / 3600.0
}

/// An instant in messages: to the second, `2027-01-03T12:00:00Z`.
fn instant(e: &Epoch) -> String {
    let text = e.to_string();
    // Display writes microseconds (`…:00.000000Z`); a message reads better without them.
    match text.split_once('.') {
        Some((whole, _)) => format!("{whole}Z"),
        None => text,
    }
}

fn satellite_subject(s: &SatelliteFacts) -> AlarmSubject {
    AlarmSubject {
        kind: SubjectKind::Satellite,
        id: s.id,
        name: s.name.clone(),
    }
}

fn formation_subject(f: &FormationFacts) -> AlarmSubject {
    AlarmSubject {
        kind: SubjectKind::Formation,
        id: f.id,
        name: f.name.clone(),
    }
}

/// The alarms the facts raise, unacknowledged, critical first, then oldest first.
#[must_use]
pub fn judge(facts: &Facts) -> Vec<Alarm> {
    let now = facts.now;
    let limit_s = facts.tracking_age_limit_s;
    let mut out = Vec::new();
    let mut raise = |key: String, rule, severity, subject, message, since| {
        out.push(Alarm {
            key,
            rule,
            severity,
            subject,
            message,
            since,
            acknowledged: None,
        });
    };

    for s in &facts.satellites {
        let age_s = now.seconds_since(&s.latest_epoch);
        let named = match s.norad_id {
            Some(n) => format!("{} (NORAD {n})", s.name),
            None => s.name.clone(),
        };
        // The rule file raises both at the limit; here the critical one replaces the warning
        // (one alarm per condition of the satellite, at its worst), and is a new occurrence.
        if age_s >= limit_s {
            raise(
                format!("tracking_too_old:satellite:{}", s.id),
                "DragfleetTrackingTooOldToPlan",
                Severity::Critical,
                satellite_subject(s),
                format!(
                    "Tracking of {named} is {:.1} h old, past the {:.0} h limit: scheduled re-plans and command plans of its formation are refused until fresh tracking arrives (an operator may plan with accept_stale_tracking).",
                    hours(age_s),
                    hours(limit_s)
                ),
                s.latest_epoch.plus_seconds(limit_s),
            );
        } else if age_s > limit_s - TRACKING_STALE_LEAD_S {
            raise(
                format!("tracking_stale:satellite:{}", s.id),
                "DragfleetTrackingStale",
                Severity::Warning,
                satellite_subject(s),
                format!(
                    "Tracking of {named} is {:.1} h old: plans and command plans refuse it past {:.0} h, in {:.1} h. Check the tracking provider's feed.",
                    hours(age_s),
                    hours(limit_s),
                    hours(limit_s - age_s)
                ),
                s.latest_epoch.plus_seconds(limit_s - TRACKING_STALE_LEAD_S),
            );
        }
    }

    for f in &facts.formations {
        if let Some(d) = &f.drift {
            let replan = match d.replan_job_id {
                Some(id) => format!("the re-plan it queued (job #{id}) has not stored a plan yet"),
                None => "a re-plan was already pending when it was raised".to_owned(),
            };
            raise(
                format!("drift:formation:{}", f.id),
                "DragfleetDriftFlagRaised",
                Severity::Warning,
                formation_subject(f),
                format!(
                    "Formation {} departs from plan #{} by {:.2} times its thresholds (satellite #{}: Δθ {:+.4}° against ±{}°, Δa {:+.1} m against ±{} m); {replan}.",
                    f.name,
                    d.plan_id,
                    d.departure_ratio(),
                    d.satellite_id,
                    d.dtheta_departure_deg,
                    d.drift_dtheta_deg,
                    d.da_departure_m,
                    d.drift_da_m
                ),
                // The flag as stored is the latest raise; the first one is the audit log's.
                f.drift_raised_since.unwrap_or(d.detected_at),
            );
        }
        for j in &f.jobs {
            let kind = j.kind.as_str();
            if j.failed_since_success > 0
                && let Some(since) = j.first_failed_since_success_at
            {
                raise(
                    format!("job_failed:formation:{}:{kind}", f.id),
                    "DragfleetJobFailed",
                    Severity::Warning,
                    formation_subject(f),
                    format!(
                        "{} {kind} job(s) of formation {} failed after their attempts and no later one succeeded: the Jobs page shows the error and queues another.",
                        j.failed_since_success, f.name
                    ),
                    since,
                );
            }
            if j.overdue > 0
                && let Some(due) = j.oldest_overdue_run_after
            {
                let since = due.plus_seconds(gauges::JOB_OVERDUE_GRACE_S);
                raise(
                    format!("jobs_overdue:formation:{}:{kind}", f.id),
                    "DragfleetJobsOverdue",
                    Severity::Warning,
                    formation_subject(f),
                    format!(
                        "{} queued {kind} job(s) of formation {} are overdue, the oldest due {:.1} h ago ({} s of grace allowed): the scheduler is off (DRAGFLEET_SCHEDULER), stuck, or starved of planner slots.",
                        j.overdue,
                        f.name,
                        hours(now.seconds_since(&due)),
                        gauges::JOB_OVERDUE_GRACE_S
                    ),
                    since,
                );
            }
        }
        if let Some((plan_id, pairs, made)) = f.plan_too_close
            && pairs > 0
        {
            raise(
                format!("plan_pairs_too_close:formation:{}", f.id),
                "DragfleetPlanPairsTooClose",
                Severity::Warning,
                formation_subject(f),
                format!(
                    "Plan #{plan_id} of formation {} brings {pairs} pair(s) closer than its minimum separation: no plan from where the satellites are kept every pair apart, so the scheduled re-plan planned with the bounds that fit. Its Closest approaches name the pairs and orbits; change the targets or widen da_min_km / da_max_km before approving its commands.",
                    f.name
                ),
                made,
            );
        }
        if let Some(end) = &f.on_board_end {
            let left_s = end.seconds_since(&now);
            if left_s <= 0.0 {
                raise(
                    format!("command_plan_ended:formation:{}", f.id),
                    "DragfleetCommandPlanEnded",
                    Severity::Critical,
                    formation_subject(f),
                    format!(
                        "The command plan on board of formation {} ended {:.1} h ago ({}): its satellites hold the formation's default attitude and the formation is not steered.",
                        f.name,
                        hours(-left_s),
                        instant(end)
                    ),
                    *end,
                );
            } else if left_s < COMMAND_PLAN_RUNNING_OUT_S {
                raise(
                    format!("command_plan_running_out:formation:{}", f.id),
                    "DragfleetCommandPlanRunningOut",
                    Severity::Warning,
                    formation_subject(f),
                    format!(
                        "The command plan on board of formation {} ends in {:.1} h ({}): have the next one approved and exported before it ends.",
                        f.name,
                        hours(left_s),
                        instant(end)
                    ),
                    end.plus_seconds(-COMMAND_PLAN_RUNNING_OUT_S),
                );
            }
        }
        if let Some(due) = &f.next_uplink_due {
            let late_s = now.seconds_since(due);
            if late_s > 0.0 {
                raise(
                    format!("uplink_overdue:formation:{}", f.id),
                    "DragfleetUplinkOverdue",
                    Severity::Warning,
                    formation_subject(f),
                    format!(
                        "The next command plan of formation {} was due on board {:.1} h ago ({}): commands before its uplink are lost. Approve and export it.",
                        f.name,
                        hours(late_s),
                        instant(due)
                    ),
                    *due,
                );
            }
        }
    }
    out.sort_by(|a, b| (a.severity, a.since.unix_us(), &a.key).cmp(&(b.severity, b.since.unix_us(), &b.key)));
    out
}

/// The active alarms now, each with its occurrence's acknowledgement.
pub async fn list(ctx: &Context) -> Result<AlarmList, OpsError> {
    let facts = gauges::facts(ctx).await?;
    let mut alarms = judge(&facts);
    let keys: Vec<String> = alarms.iter().map(|a| a.key.clone()).collect();
    let mut acks: HashMap<(String, i64), AlarmAck> = ctx
        .store
        .alarm_acks(&keys)
        .await?
        .into_iter()
        .map(|a| ((a.key.clone(), a.since.unix_us()), a))
        .collect();
    for a in &mut alarms {
        a.acknowledged = acks.remove(&(a.key.clone(), a.since.unix_us()));
    }
    Ok(AlarmList {
        generated_at: facts.now,
        alarms,
    })
}

/// The comment as kept: trimmed, none when empty; one line of at most [`MAX_COMMENT_CHARS`].
fn comment(raw: Option<String>) -> Result<Option<String>, OpsError> {
    let Some(text) = raw.map(|c| c.trim().to_owned()).filter(|c| !c.is_empty()) else {
        return Ok(None);
    };
    check_printable("comment", &text)?;
    if text.chars().count() > MAX_COMMENT_CHARS {
        return Err(OpsError::invalid(
            "comment",
            format!("must be at most {MAX_COMMENT_CHARS} characters"),
        ));
    }
    Ok(Some(text))
}

/// Acknowledge the current occurrence of the active alarm `key`, as `actor`, with the
/// acknowledgement and its audit entry (on the alarm's subject) in one transaction. `NotFound`
/// when no such alarm is active, `Conflict` when this occurrence is acknowledged already.
pub async fn acknowledge(
    ctx: &Context,
    key: &str,
    input: AcknowledgeInput,
    actor: &Actor,
) -> Result<Alarm, OpsError> {
    let comment = comment(input.comment)?;
    let Some(mut alarm) = list(ctx).await?.alarms.into_iter().find(|a| a.key == key) else {
        return Err(OpsError::NotFound(format!(
            "no alarm {key:?} is active: its condition has cleared, or never held (GET /api/v1/alarms lists the active ones)"
        )));
    };
    if let Some(a) = &alarm.acknowledged {
        return Err(OpsError::Conflict(format!(
            "alarm {key} (since {}) was acknowledged by {} at {} already",
            instant(&alarm.since),
            a.by,
            instant(&a.at)
        )));
    }
    let ack = NewAlarmAck {
        key: alarm.key.clone(),
        since: alarm.since,
        by: actor.as_str().to_owned(),
        comment: comment.clone(),
    };
    let audit = NewAudit {
        actor: actor.as_str().to_owned(),
        subject_kind: alarm.subject.kind,
        subject_id: alarm.subject.id,
        detail: AuditDetail::AlarmAcknowledged {
            key: alarm.key.clone(),
            since: alarm.since,
            comment,
        },
    };
    alarm.acknowledged = Some(ctx.store.acknowledge_alarm(&ack, &audit, ctx.now()).await?);
    Ok(alarm)
}

#[cfg(test)]
mod tests {
    use super::{Facts, FormationFacts, Severity, comment, judge};
    use crate::model::Epoch;

    #[test]
    fn a_newest_plan_that_brings_pairs_too_close_raises_a_warning_since_it_was_made() {
        let made = Epoch::from_unix_us(1_735_700_000_000_000);
        let facts = |pairs: i64| Facts {
            now: made.plus_seconds(3600.0),
            tracking_age_limit_s: 72.0 * 3600.0,
            satellites: Vec::new(),
            formations: vec![FormationFacts {
                id: 3,
                name: "line".into(),
                drift: None,
                drift_raised_since: None,
                jobs: Vec::new(),
                on_board_end: None,
                next_uplink_due: None,
                plan_solve_s: Some(1.0),
                plan_too_close: Some((7, pairs, made)),
            }],
        };
        assert!(judge(&facts(0)).is_empty());
        let alarms = judge(&facts(2));
        assert_eq!(alarms.len(), 1, "{alarms:?}");
        let a = &alarms[0];
        assert_eq!(
            (a.key.as_str(), a.rule, a.severity, a.since),
            (
                "plan_pairs_too_close:formation:3",
                "DragfleetPlanPairsTooClose",
                Severity::Warning,
                made
            )
        );
        assert!(
            a.message.contains("Plan #7") && a.message.contains("2 pair(s)"),
            "{}",
            a.message
        );
    }

    #[test]
    fn critical_sorts_before_warning() {
        assert!(Severity::Critical < Severity::Warning);
    }

    #[test]
    fn a_blank_comment_is_none_and_a_long_one_is_refused() {
        assert_eq!(comment(Some("  ".into())).unwrap(), None);
        assert_eq!(
            comment(Some(" feed restarted ".into())).unwrap().as_deref(),
            Some("feed restarted")
        );
        assert!(comment(Some("x".repeat(501))).is_err());
        assert!(comment(Some("a\u{0}b".into())).is_err());
    }
}
