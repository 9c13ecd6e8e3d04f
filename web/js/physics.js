// Small pieces of the physics the dashboard needs in the browser.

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
