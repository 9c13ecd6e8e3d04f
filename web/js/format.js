// Formatting: every time in UTC, every number with its unit.

/** ISO 8601 → seconds since the Unix epoch (NaN if unparsable). */
export function toSeconds(iso) {
  if (iso === null || iso === undefined) return NaN;
  return Date.parse(iso) / 1000;
}

/** ISO 8601 UTC with Z, "2026-12-13T02:00:00Z", from ISO text or seconds (minutes only: "2026-12-13T02:00Z"). */
export function utc(value, { seconds = true } = {}) {
  if (value === null || value === undefined || value === '') return '—';
  const s = typeof value === 'number' ? value : toSeconds(value);
  if (!Number.isFinite(s)) return String(value);
  const iso = new Date(Math.round(s) * 1000).toISOString();
  return `${iso.slice(0, seconds ? 19 : 16)}Z`;
}

/** Just the date, "2026-12-13". */
export function utcDate(value) {
  const s = typeof value === 'number' ? value : toSeconds(value);
  if (!Number.isFinite(s)) return '—';
  return new Date(s * 1000).toISOString().slice(0, 10);
}

/** A number with fixed decimals and its unit: num(12.345, 2, 'km') → "12.35 km"; never "-0.0". */
export function num(v, digits = 2, unit = '') {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  let text = v.toLocaleString('en-US', {
    minimumFractionDigits: digits,
    maximumFractionDigits: digits,
  });
  // A value that rounds to zero has no sign.
  if (/^-0(\.0*)?$/.test(text)) text = text.slice(1);
  return unit ? `${text} ${unit}` : text;
}

/** "1 command", "3 commands", "0 satellites" (plural given for irregular words). */
export function plural(n, word, many = `${word}s`) {
  return `${n} ${n === 1 ? word : many}`;
}

/** Scientific notation for very small or large numbers. */
export function sci(v, digits = 4, unit = '') {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  const text = v.toExponential(digits);
  return unit ? `${text} ${unit}` : text;
}

/** A signed number: "+1.20 deg" (zero after rounding: no sign). */
export function signed(v, digits = 2, unit = '') {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  const t = num(v, digits, unit);
  return v > 0 && !/^0(\.0*)?( |$)/.test(t) ? `+${t}` : t;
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

/** A duration in words: "3 d 4 h", "3 h 12 min", "45 min", "12 s" (rounded to the shown unit). */
export function duration(seconds) {
  if (seconds === null || seconds === undefined || !Number.isFinite(seconds)) return '—';
  const s = Math.abs(seconds);
  if (Math.round(s) < 60) return `${Math.round(s)} s`;
  const minutes = Math.round(s / 60);
  if (minutes < 60) return `${minutes} min`;
  if (minutes < 24 * 60) {
    const hh = Math.floor(minutes / 60);
    const mm = minutes - hh * 60;
    return mm ? `${hh} h ${mm} min` : `${hh} h`;
  }
  const hours = Math.round(s / 3600);
  const d = Math.floor(hours / 24);
  const hh = hours - d * 24;
  return hh ? `${d} d ${hh} h` : `${d} d`;
}

// The service clock less this browser's [s], from the latest response's Dragfleet-Service-Time:
// a drill or a demo runs the service on a clock of its own, and ages are on it.
let serviceOffsetS = 0;

/** Note the service's now, as a response gave it. */
export function noteServiceTime(iso) {
  const s = toSeconds(iso);
  if (Number.isFinite(s)) serviceOffsetS = s - Date.now() / 1000;
}

/** Now on the service clock [s since the Unix epoch]. */
export function serviceNow() {
  return Date.now() / 1000 + serviceOffsetS;
}

/** "in 3 h 12 min" / "5 h ago" relative to the service's now (or to `nowS` [s since the Unix epoch]). */
export function relative(iso, nowS = serviceNow()) {
  const s = typeof iso === 'number' ? iso : toSeconds(iso);
  if (!Number.isFinite(s)) return '—';
  const d = s - nowS;
  return d >= 0 ? `in ${duration(d)}` : `${duration(-d)} ago`;
}

/** Attitude mode in words. */
export function mode(m) {
  return { HIGH_DRAG: 'HIGH drag', LOW_DRAG: 'LOW drag' }[m] || m || '—';
}
