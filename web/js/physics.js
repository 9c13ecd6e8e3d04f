// Small pieces of the physics the dashboard needs in the browser.

/**
 * The analytic bang-bang minimum maneuver time (the same formula as
 * flight_dynamics::minimum_maneuver): descend at full differential drag, hold at the Δa bound if
 * it is reached, come back. coeffs: the /api/v1/feasibility answer (k1_rad_per_m_s, k3_m_per_s,
 * period_s). Returns {time_s, orbits, peak_abs_da_m, reaches_bound}.
 */
export function minimumManeuver(coeffs, uMin, uMax, daMinM, daMaxM, dthetaTargetRad) {
  const rate = Math.abs(coeffs.k3_m_per_s) * (uMax - uMin);
  const k1 = Math.abs(coeffs.k1_rad_per_m_s);
  const target = Math.abs(dthetaTargetRad);
  const bound = dthetaTargetRad * coeffs.k1_rad_per_m_s < 0 ? Math.abs(daMinM) : Math.abs(daMaxM);
  if (target === 0) return { time_s: 0, orbits: 0, peak_abs_da_m: 0, reaches_bound: false };
  if (!(rate > 0 && k1 > 0 && bound > 0)) return { time_s: Infinity, orbits: Infinity, peak_abs_da_m: NaN, reaches_bound: true };
  const rampUnbounded = Math.sqrt(target / (k1 * rate));
  let time;
  let peak;
  let reaches;
  if (rate * rampUnbounded <= bound) {
    time = 2 * rampUnbounded;
    peak = rate * rampUnbounded;
    reaches = false;
  } else {
    const ramp = bound / rate;
    const covered = k1 * rate * ramp * ramp;
    const hold = (target - covered) / (k1 * bound);
    time = 2 * ramp + hold;
    peak = bound;
    reaches = true;
  }
  return { time_s: time, orbits: time / coeffs.period_s, peak_abs_da_m: peak, reaches_bound: reaches };
}

/** Least-squares slope of y against x (both arrays), or NaN with fewer than two distinct x. */
export function slope(xs, ys) {
  const n = xs.length;
  if (n < 2) return NaN;
  const mx = xs.reduce((a, b) => a + b, 0) / n;
  const my = ys.reduce((a, b) => a + b, 0) / n;
  let sxx = 0;
  let sxy = 0;
  for (let i = 0; i < n; i++) {
    sxx += (xs[i] - mx) ** 2;
    sxy += (xs[i] - mx) * (ys[i] - my);
  }
  return sxx > 0 ? sxy / sxx : NaN;
}

/** Wrap degrees into [-180, 180). */
export function wrapDeg(d) {
  return ((((d + 180) % 360) + 360) % 360) - 180;
}

/**
 * The achievable set ΔΩ = k4 (Δθ_f + 2πℓ) drawn for wrapped Δθ_f ∈ [−180°, 180°]: one line per ℓ
 * over the given range. k4 is dimensionless (rad/rad), so degrees in, degrees out.
 */
export function achievableLines(k4, ls) {
  return ls.map((l) => ({ l, x: [-180, 180], y: [k4 * (-180 + 360 * l), k4 * (180 + 360 * l)] }));
}
