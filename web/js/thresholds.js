// Thresholds the pages share, so that every page draws the same line.

/**
 * Tracking older than this is stale [s]: the service's default `max_tracking_age_h` (72 h), past
 * which a plan or a command plan is refused unless the operator accepts the stale tracking.
 */
export const STALE_S = 72 * 3600;

/** STALE_S in words, for hints and tooltips: "24 h". */
export const STALE_TEXT = `${STALE_S / 3600} h`;

/** Whether tracking of this age [s] is stale (no tracking at all counts as stale). */
export function isStale(ageS) {
  return ageS === null || ageS === undefined || !(ageS <= STALE_S);
}
