//! Drag estimation, the one home of the operation: per satellite, the factor f = true decay /
//! model decay of mean a ([`flight_dynamics::estimation`]) fitted to its stored tracking, with
//! its 1-σ, stored with its epoch and audited; and the factors the plans use.
//!
//! - The measurements are the mean a of its tracking records in use (quarantined ones left out)
//!   within the estimator's window (3 days) before its latest record, as ingest derived them.
//! - The attitude flown is the one the snapshot carries with ([`super::snapshot::flown_attitude`]):
//!   the exported command plans of the formations it flies in, and where none covered it the
//!   formation's `default_attitude`. That default is not a guess: it is documented as what the
//!   spacecraft holds wherever no uplinked window covers the time (model::formation,
//!   `default_attitude`; the twin's sky flies exactly that). A satellite in no formation has no
//!   known attitude and is refused; so is one whose formations disagree on the default.
//! - That attitude enters as mean a feels it ([`super::snapshot::flown_drag`]): each window
//!   weighted by where on the orbit it was flown (the decay's profile from the window's first
//!   record; a record's mean a holds the drag flown up to its epoch). The command timeline sized the
//!   windows by their share of the drag, not of the time; counted by time, a quarter orbit at
//!   perigee of an e = 0.005 orbit is 22% short of its decay, at apogee 22% over
//!   (`flight-dynamics/tests/decay.rs`), and the fit took the difference for a change of f.
//! - The model decay is `snapshot::model_decay`, the snapshot's formula at the satellite's own
//!   latest record: the propagator's effective density there times its C_d A/m, following
//!   Vallado's profile with altitude.
//!
//! A plan uses a satellite's latest estimate when its epoch is within [`DRAG_FACTOR_MAX_AGE_S`]
//! of the plan's start ([`factors_at`]): the estimator takes f as constant over its window, and
//! the density follows solar activity over days, so an older factor is not known to still hold.

use flight_dynamics::estimation::{DragEstimationSettings, DragEstimator, EstimationError, MeanAMeasurement};
use flight_dynamics::propagator::AttitudeMode;

use super::snapshot::{flown_attitude, flown_drag, model_decay};
use super::{Context, OpsError, age_text, page_limit};
use crate::model::actor::Actor;
use crate::model::drag::{DragEstimateRecord, NewDragEstimate};
use crate::model::satellite::Satellite;
use crate::model::tracking::TrackingRecord;

pub use super::snapshot::drag_factors_at as factors_at;
pub use crate::model::drag::{DRAG_FACTOR_MAX_AGE_S, DRAG_FACTOR_MAX_SIGMA};

/// The estimator's settings: σ_a = 10 m per mean a, a 3-day window, at least 5 points, 10-minute
/// steps (the estimator's defaults; σ is inflated by the residuals when they are larger).
#[must_use]
pub fn settings() -> DragEstimationSettings {
    DragEstimationSettings::default()
}

/// Estimate a satellite's drag factor now from its tracking, store it (audited as `actor`'s) and
/// return it. Unprocessable (naming `tracking` or `attitude`) when the data cannot give one.
pub async fn estimate(
    ctx: &Context,
    satellite_id: i64,
    actor: &Actor,
) -> Result<DragEstimateRecord, OpsError> {
    estimate_once(ctx, satellite_id, actor).await.map(|(e, _)| e)
}

/// [`estimate`], saying whether it stored a new estimate: the same fit again (no new tracking,
/// the same attitude on board) is the latest stored estimate, not a copy of it, so a satellite's
/// history holds one point per fit and repeated requests change nothing (nothing is written or
/// audited).
pub async fn estimate_once(
    ctx: &Context,
    satellite_id: i64,
    actor: &Actor,
) -> Result<(DragEstimateRecord, bool), OpsError> {
    let sat = ctx.satellite(satellite_id).await?;
    let new = compute(ctx, &sat).await?;
    let latest = ctx.store.latest_drag_estimates(&[sat.id]).await?;
    if let Some(same) = latest.into_iter().find(|e| same_fit(e, &new)) {
        return Ok((same, false));
    }
    let stored = ctx
        .store
        .create_drag_estimate(&new, actor.as_str(), ctx.now())
        .await?;
    Ok((stored, true))
}

/// A stored estimate of the same measurements and attitude: the same window and points, and
/// (the fit being deterministic) the same factor and σ; one stored before estimates kept their
/// fitted a is not (the fit again stores it).
fn same_fit(e: &DragEstimateRecord, new: &NewDragEstimate) -> bool {
    e.fitted_record_id == Some(new.fitted_record_id)
        && e.satellite_id == new.satellite_id
        && e.epoch == new.epoch
        && e.window_start == new.window_start
        && e.points_used == new.points_used
        && e.factor.to_bits() == new.factor.to_bits()
        && e.sigma.to_bits() == new.sigma.to_bits()
}

/// The estimate from the stored tracking and command plans (not stored).
async fn compute(ctx: &Context, sat: &Satellite) -> Result<NewDragEstimate, OpsError> {
    let settings = settings();
    let name = &sat.fields.name;
    let latest = ctx.store.latest_tracking(sat.id).await?.ok_or_else(|| {
        OpsError::unprocessable(
            "tracking",
            format!(
                "satellite {name} (id {}) has no tracking; post tracking data first",
                sat.id
            ),
        )
    })?;
    let last = latest.record.epoch;
    let first = last.plus_seconds(-settings.window_s);
    let records = ctx
        .store
        .tracking_between(sat.id, Some(first), Some(last))
        .await?;
    // Strictly increasing epochs: of records sharing an epoch, the first; and the record of the
    // last measurement, which a plan starting from the fitted a must be carrying.
    let mut measurements: Vec<MeanAMeasurement> = Vec::with_capacity(records.len());
    let mut last_record_id = latest.id;
    for r in &records {
        if measurements.last().is_none_or(|m| m.epoch < r.record.epoch) {
            measurements.push(MeanAMeasurement {
                epoch: r.record.epoch,
                mean_a_m: r.record.mean.a_m,
            });
            last_record_id = r.id;
        }
    }
    if measurements.len() < settings.min_points {
        return Err(OpsError::unprocessable(
            "tracking",
            format!(
                "satellite {name} has {} tracking epoch(s) in the {} before its latest ({last}), at least {} needed to estimate its drag",
                measurements.len(),
                age_text(settings.window_s),
                settings.min_points
            ),
        ));
    }
    let window_start = measurements[0].epoch;
    // The attitude on board: the exported command plans of its formations, their default
    // attitude elsewhere.
    let formations: Vec<_> = ctx
        .store
        .list_formations()
        .await?
        .into_iter()
        .filter(|f| f.spec.involves(sat.id))
        .collect();
    let Some(default_mode) = formations.first().map(|f| f.spec.default_attitude) else {
        return Err(OpsError::unprocessable(
            "attitude",
            format!(
                "satellite {name} flies in no formation: no command plan and no default attitude say what it flew, so its model decay is not known"
            ),
        ));
    };
    if formations.iter().any(|f| f.spec.default_attitude != default_mode) {
        return Err(OpsError::unprocessable(
            "attitude",
            format!(
                "satellite {name}'s formations disagree on the default attitude ({}): what it flew outside command plans is not known",
                formations
                    .iter()
                    .map(|f| format!("{}: {}", f.spec.name, mode_name(f.spec.default_attitude)))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ));
    }
    let mut flown = Vec::new();
    for f in &formations {
        flown.extend(ctx.store.flown_command_plans(f.id, window_start, last).await?);
    }
    let decay = model_decay(sat, &latest)?;
    let u_low = sat.fields.area_ratio();
    let sid = sat.id;
    // Where on the orbit the attitude was flown, along the window's first record.
    let first_state = records
        .first()
        .map_or_else(|| latest.mean_state(), TrackingRecord::mean_state);
    let who = name.to_string();
    let fit = tokio::task::spawn_blocking(move || {
        let (history, _) = flown_attitude(sid, &flown, default_mode, u_low);
        let drag = flown_drag(&who, &history, &first_state, &decay, &last)?;
        Ok::<_, OpsError>(DragEstimator::new(settings, decay).and_then(|e| e.estimate(&measurements, &drag)))
    })
    .await
    .map_err(|e| OpsError::Internal(format!("drag estimation worker: {e}")))??
    .map_err(|e| match e {
        EstimationError::TooFewPoints { got, need } => OpsError::unprocessable(
            "tracking",
            format!("satellite {name} has {got} tracking epoch(s) in the estimation window, at least {need} needed"),
        ),
        EstimationError::ZeroPredictedDecay => OpsError::unprocessable(
            "attitude",
            format!("the model predicts no decay of satellite {name} over its tracking window: its drag factor is not observable"),
        ),
        other => OpsError::unprocessable(other.field(), other.to_string()),
    })?;
    if !(fit.factor.is_finite() && fit.sigma.is_finite()) {
        return Err(OpsError::unprocessable(
            "tracking",
            format!(
                "satellite {name}'s tracking gives no finite drag factor (f = {}, σ = {})",
                fit.factor, fit.sigma
            ),
        ));
    }
    Ok(NewDragEstimate {
        satellite_id: sat.id,
        epoch: fit.epoch,
        window_start: fit.window_start,
        factor: fit.factor,
        sigma: fit.sigma,
        points_used: fit.points_used as i64,
        span_s: fit.span_s,
        residual_rms_m: fit.residual_rms_m,
        chi2_reduced: fit.chi2_reduced,
        predicted_decay_m: fit.predicted_decay_m,
        fitted_a_m: fit.a_end_m,
        fitted_a_sigma_m: fit.a_end_sigma_m,
        fitted_record_id: last_record_id,
    })
}

fn mode_name(m: AttitudeMode) -> &'static str {
    match m {
        AttitudeMode::HighDrag => "HIGH_DRAG",
        AttitudeMode::LowDrag => "LOW_DRAG",
    }
}

/// A satellite's estimates, by epoch, the newest last (`limit` newest: default 200, at most 1000).
pub async fn list(
    ctx: &Context,
    satellite_id: i64,
    limit: Option<i64>,
) -> Result<Vec<DragEstimateRecord>, OpsError> {
    let n = page_limit(limit, 200, 1000)?;
    ctx.satellite(satellite_id).await?;
    Ok(ctx.store.list_drag_estimates(satellite_id, n).await?)
}

/// What the scheduled re-plan estimates first ([`super::plans::plan_for_job`]): each satellite
/// of the formation whose tracking moved on since its latest estimate. A satellite that cannot be
/// estimated (too little tracking) is logged and skipped: the plan then uses the model's decay
/// for it. The estimates stored.
pub async fn estimate_formation(
    ctx: &Context,
    formation_id: i64,
    actor: &Actor,
) -> Result<Vec<DragEstimateRecord>, OpsError> {
    let f = ctx.formation(formation_id).await?;
    let ids: Vec<i64> = std::iter::once(f.spec.chief_id)
        .chain(f.spec.member_ids())
        .collect();
    let latest_tracking = ctx.store.latest_tracking_of(&ids).await?;
    let latest_estimates = ctx.store.latest_drag_estimates(&ids).await?;
    let mut out = Vec::new();
    for sid in ids {
        let Some(tracked) = latest_tracking.iter().find(|t| t.record.satellite_id == sid) else {
            continue;
        };
        if latest_estimates
            .iter()
            .any(|e| e.satellite_id == sid && e.epoch >= tracked.record.epoch)
        {
            continue;
        }
        match estimate(ctx, sid, actor).await {
            Ok(e) => out.push(e),
            Err(e @ (OpsError::Unprocessable { .. } | OpsError::Invalid { .. })) => {
                tracing::info!(satellite = sid, formation = formation_id, reason = %e, "no drag estimate");
            }
            Err(e) => return Err(e),
        }
    }
    Ok(out)
}
