// Small pieces of the physics the dashboard needs in the browser.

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
