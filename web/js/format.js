// Formatting: every time in UTC, every number with its unit.

/** ISO 8601 → seconds since the Unix epoch (NaN if unparsable). */
export function toSeconds(iso) {
  if (iso === null || iso === undefined) return NaN;
  return Date.parse(iso) / 1000;
}

/** "2026-12-13 02:00:00 UTC" from ISO text or seconds. */
export function utc(value, { seconds = true } = {}) {
  if (value === null || value === undefined || value === '') return '—';
  const s = typeof value === 'number' ? value : toSeconds(value);
  if (!Number.isFinite(s)) return String(value);
  const iso = new Date(s * 1000).toISOString();
  return `${iso.slice(0, 10)} ${iso.slice(11, seconds ? 19 : 16)} UTC`;
}

/** Just the date, "2026-12-13". */
export function utcDate(value) {
  const s = typeof value === 'number' ? value : toSeconds(value);
  if (!Number.isFinite(s)) return '—';
  return new Date(s * 1000).toISOString().slice(0, 10);
}

/** A number with fixed decimals and its unit: num(12.345, 2, 'km') → "12.35 km". */
export function num(v, digits = 2, unit = '') {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  const text = v.toLocaleString('en-US', {
    minimumFractionDigits: digits,
    maximumFractionDigits: digits,
  });
  return unit ? `${text} ${unit}` : text;
}

/** Scientific notation for very small or large numbers. */
export function sci(v, digits = 4, unit = '') {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  const text = v.toExponential(digits);
  return unit ? `${text} ${unit}` : text;
}

/** A signed number: "+1.20 deg". */
export function signed(v, digits = 2, unit = '') {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  const t = num(v, digits, unit);
  return v > 0 ? `+${t}` : t;
}

/**
 * The decay rate of mean altitude: the server's `decay_rate_m_per_day` (GET /api/v1/fleet), the
 * only definition the dashboard shows. Every page labels, explains and formats it with these.
 */
export const DECAY_RATE = {
  label: 'Decay rate',
  definition: 'the change of mean altitude per day over the last three days of tracking (negative: decaying)',
};

/** A decay rate [m/day] as shown everywhere: "-190.4 m/day". */
export function decayRate(mPerDay) {
  return signed(mPerDay, 1, 'm/day');
}

/** A duration in words: "3 d 4 h", "45 min", "12 s". */
export function duration(seconds) {
  if (seconds === null || seconds === undefined || !Number.isFinite(seconds)) return '—';
  const neg = seconds < 0;
  let s = Math.abs(seconds);
  let text;
  if (s < 60) text = `${Math.round(s)} s`;
  else if (s < 3600) text = `${Math.round(s / 60)} min`;
  else if (s < 86400) {
    const hh = Math.floor(s / 3600);
    const mm = Math.round((s - hh * 3600) / 60);
    text = mm ? `${hh} h ${mm} min` : `${hh} h`;
  } else {
    const d = Math.floor(s / 86400);
    const hh = Math.round((s - d * 86400) / 3600);
    text = hh ? `${d} d ${hh} h` : `${d} d`;
  }
  return neg ? `in ${text}` : text;
}

/** "in 5 h" / "5 h ago" relative to now, for an ISO instant. */
export function relative(iso) {
  const s = toSeconds(iso);
  if (!Number.isFinite(s)) return '—';
  const d = s - Date.now() / 1000;
  return d >= 0 ? `in ${duration(d)}` : `${duration(-d)} ago`;
}

/** Attitude mode in words. */
export function mode(m) {
  return { HIGH_DRAG: 'HIGH drag', LOW_DRAG: 'LOW drag' }[m] || m || '—';
}
