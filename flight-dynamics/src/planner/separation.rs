//! Predicted closest approaches between the satellites of a plan.
//!
//! A member that laps another (ℓ ≠ 0, or two members with different ℓ) passes through
//! Δθ + ΔΩ cos i ≡ 0 (mod 2π), where the two are at the same place along the track. Their
//! separation there has three parts (Hill frame, near-circular orbits of inclinations i and
//! i + Δi; the cross-track term from the relative inclination vector (Δi, ΔΩ sin i), D'Amico,
//! Autonomous Formation Flying in Low Earth Orbit, 2010, §2.2):
//! - radial: Δa;
//! - along-track: a (Δθ + ΔΩ cos i), zero at the crossing;
//! - cross-track: a (Δi sin u − ΔΩ sin i cos u), which vanishes twice an orbit (where the two
//!   planes cross: u = ±90° for Δi = 0).
//!
//! Their eccentricity vectors differ too (drag and J2 turn them apart over a maneuver; a|Δe| grew
//! to 0.4–1.5 km in the twin of scenario 1, as large as the Δa of a crossing): about the mean
//! separations above, the pair moves on an ellipse, ±a|Δe| radially and ±2a|Δe| along the track
//! over an orbit (D'Amico, Autonomous Formation Flying in Low Earth Orbit, 2010, §2.2).
//!
//! The LP carries neither u nor the eccentricities, so each term is taken at its least: the
//! separation used is √(max(|Δa| − ε, 0)² + max(c − 2ε, 0)²), c the chord 2a sin(ψ/2) of the
//! along-track angle ψ = Δθ + ΔΩ cos i and ε = a|Δe| at the plan's start, a bound below the true
//! one that holds whatever u is (`worst_phase_separation_m`; at a crossing, max(|Δa| − ε, 0): the
//! ellipse's nearest point to the other satellite). That bound is what the planner keeps.
//!
//! Beside it each approach reports the separation with the orbit's phase counted
//! (`PairSeparation::expected_separation_m`): the least over u of the first-order relative motion
//! (`phase_separation_m`), the eccentricity vectors turned by J2 from the start to then, ΔΩ there
//! and the mean inclinations' Δi (`RelativeState::di_rad`); at a crossing without the along-track
//! part, which sweeps through zero as they pass (`crossing_separation_m`), so where the planes are
//! apart only the part of Δe radial where they cross counts (between |Δa| − ε and |Δa|). The
//! satellite ahead in node is ΔΩ cos i behind in its own argument of latitude when the two are
//! abreast, so its eccentricity vector counts turned by that (`PairEccentricity::effective_m`),
//! which needs both satellites' own vectors (`RelativeState::e_m`). Both are evaluated along the
//! plan's exact zero-order hold within every step (Δa linear, Δθ and ΔΩ quadratic in time), at the
//! step's ends and wherever ψ crosses a multiple of 2π inside it.

use serde::Serialize;
use std::f64::consts::TAU;

use super::{Plan, RelativeState};
use crate::mean_dynamics::{LinearCoefficients, j2_argp_rate};
use crate::mean_elements::{frozen_e, turned_about_frozen};
use crate::relative::wrap_pi;

/// The reference orbit as the separations use it.
struct Orbit {
    semi_major_axis_m: f64,
    inclination_rad: f64,
    /// J2's ω̇ (the eccentricity vectors turn at it).
    argp_rate_rad_s: f64,
    /// a e_f (`mean_elements::frozen_e`), in the units of the eccentricity vectors.
    frozen_m: f64,
    /// Below this worst-phase separation the least over the phase is searched too.
    exact_below_m: f64,
}

/// The worst-phase separation below which `separations` searches the phase: three times the
/// minimum asked for (far apart, the bound is reported, a few kilometres low at most).
const EXACT_BELOW_MINIMUMS: f64 = 3.0;

/// A pair's closest predicted approach over a plan.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PairSeparation {
    /// The satellites, 1-based (1 is the chief), `a < b`.
    pub a: usize,
    /// The other.
    pub b: usize,
    /// Least separation of a close approach [m] (see the module docs): the smallest local
    /// minimum of the separation after the pair is first farther apart than the minimum asked for
    /// (a common deployment starts them together); if it never comes back, the separation at the
    /// end; if it never separates, the least over the plan.
    pub min_separation_m: f64,
    /// When [orbits from the start].
    pub at_orbits: f64,
    /// Δa between them then [m] (b − a).
    pub da_m: f64,
    /// Whether it is a crossing: the along-track angle through 0 mod 2π, the separation Δa alone.
    pub crossing: bool,
    /// Whether the pair starts closer than the minimum asked for.
    pub starts_together: bool,
    /// Whether the pair is ever farther apart than the minimum asked for (a plan can keep two
    /// members together throughout: the L1 optimum of a horizon too short for their targets).
    pub separates: bool,
    /// Whether the approach is closer than the minimum asked for (by more than 1 mm).
    pub below_minimum: bool,
    /// The along-track angle ψ = Δθ + ΔΩ cos i then, unwrapped [rad].
    pub along_track_rad: f64,
    /// a|Δe| between them at the start [m], taken off the radial and (twice) the along-track
    /// separation.
    pub eccentricity_m: f64,
    /// The separation at the same instant with the orbit's phase counted (`phase_separation_m`:
    /// first order in the differences, the eccentricity vectors turned by J2 to then and the one
    /// ahead in node by ΔΩ cos i, the planes ΔΩ and Δi apart) [m], where both satellites' eccentricity
    /// vectors are known and the bound is under three times the minimum; else the bound. The
    /// planner keeps `min_separation_m`, not this: the phase's prediction is reported, not relied
    /// on (planned on it, the twin's truth flew passes it put at 1.0 km at 0.89–0.92 km).
    pub expected_separation_m: f64,
}

/// Relative state of satellite b with respect to a at the nodes: Δθ, Δa, ΔΩ and the control
/// difference per step.
struct Relative {
    dtheta: Vec<f64>,
    da: Vec<f64>,
    draan: Vec<f64>,
    du: Vec<f64>,
    /// Δi (b − a), constant over the plan.
    di: f64,
}

fn relative(plan: &Plan, draan: &[Vec<f64>], di: &[f64], a: usize, b: usize) -> Relative {
    let nodes = plan.node_orbits.len();
    // Row of satellite p (1-based) in the member arrays; the chief is all zeros.
    let row = |v: &[Vec<f64>], p: usize, k: usize| if p == 1 { 0.0 } else { v[p - 2][k] };
    let diff = |v: &[Vec<f64>]| (0..nodes).map(|k| row(v, b, k) - row(v, a, k)).collect();
    Relative {
        dtheta: diff(&plan.dtheta_rad),
        da: diff(&plan.da_m),
        draan: diff(draan),
        // Each satellite's own k3: the control difference is s_b u_b − s_a u_a.
        du: (0..nodes - 1)
            .map(|k| plan.k3_scale(b - 1) * plan.u[b - 1][k] - plan.k3_scale(a - 1) * plan.u[a - 1][k])
            .collect(),
        di: (if b == 1 { 0.0 } else { di[b - 2] }) - (if a == 1 { 0.0 } else { di[a - 2] }),
    }
}

/// The mean eccentricity vectors of a pair's two satellites, each times the chief's a,
/// a e (cos ω, sin ω) with ω from each one's own node [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairEccentricity {
    /// The first satellite's.
    pub a_m: [f64; 2],
    /// The second's.
    pub b_m: [f64; 2],
}

impl PairEccentricity {
    /// Both `dt_s` later: J2 turns each at ω̇ (`argp_rate_rad_s`) about J3's frozen point
    /// (0, a e_f) (`mean_elements::turned_about_frozen`, as `MeanElements::e_vector_after`;
    /// `frozen_m` = a e_f).
    #[must_use]
    pub fn after(&self, argp_rate_rad_s: f64, frozen_m: f64, dt_s: f64) -> Self {
        let turn = |e: [f64; 2]| {
            let (x, y) = turned_about_frozen((e[0], e[1]), frozen_m, argp_rate_rad_s * dt_s);
            [x, y]
        };
        Self {
            a_m: turn(self.a_m),
            b_m: turn(self.b_m),
        }
    }

    /// The relative eccentricity vector that parts them at the first one's argument of latitude
    /// u, the second `phase_rad` = ΔΩ cos i − ψ behind in its own (ψ the along-track angle
    /// wrapped to (−π, π]: abreast, ψ = 0, the one ΔΩ ahead in node is ΔΩ cos i behind in
    /// argument of latitude): R(φ) e_b − e_a, since e·(cos(u − φ), sin(u − φ)) = R(φ)e·(cos u,
    /// sin u). φ = 0 gives the plain difference; the turn adds a e φ, which for the absolute e of
    /// a frozen orbit (0.00086 at 440 km) and the 2.2° of three laps (φ = 1.4°) is 140 m.
    #[must_use]
    pub fn effective_m(&self, phase_rad: f64) -> [f64; 2] {
        let (s, c) = phase_rad.sin_cos();
        let [x, y] = self.b_m;
        [c * x - s * y - self.a_m[0], s * x + c * y - self.a_m[1]]
    }
}

/// Samples of the orbit's phase over which `crossing_separation_m` looks for its minima before
/// refining them (0.5°; a minimum's basin is wider than a sample whatever the cross-track
/// amplitude, since the radial term varies by at most 2a|Δe| over the orbit).
const PHASE_SAMPLES: usize = 720;

/// The least separation [m] over the orbit's phase of two near-circular orbits: Δa apart in the
/// mean, `along_track_m` apart along the track in the mean (a ψ, or its chord), eccentricity
/// vectors `de_m` = a Δe apart (components along the line of nodes and 90° on, at that time) and
/// planes apart by the relative inclination vector `cross_track_m` = a (Δi, ΔΩ sin i). With u the
/// argument of latitude, to first order in the differences (D'Amico, Autonomous Formation Flying
/// in Low Earth Orbit, 2010, §2.2): radially Δa − aΔe_x cos u − aΔe_y sin u, along the track
/// a ψ + 2aΔe_x sin u − 2aΔe_y cos u, across it a Δi sin u − a ΔΩ sin i cos u. `along_track_m` `None` leaves
/// the along-track part out: at a crossing (ψ through a multiple of 2π) the mean sweeps through
/// zero as they pass, so the least over the pass is the least of the other two. Where the planes
/// are far apart a crossing is then near |Δa| − a|Δe_y| (they can meet only where the planes
/// cross, u = ±90° for Δi = 0); where they are not, |Δa| − a|Δe|, the worst phase.
#[must_use]
pub fn phase_separation_m(
    da_m: f64,
    along_track_m: Option<f64>,
    de_m: [f64; 2],
    cross_track_m: [f64; 2],
) -> f64 {
    let [ex, ey] = de_m;
    let [zi, zo] = cross_track_m;
    let l = along_track_m.unwrap_or(0.0);
    let w = if along_track_m.is_some() { 1.0 } else { 0.0 };
    // The squared distance is a quadratic form in (cos u, sin u): k0 + k1 c + k2 s + k3 c² +
    // k4 s² + k5 c s (expanded from the three parts above).
    let k0 = da_m * da_m + l * l;
    let k1 = -2.0 * da_m * ex - 4.0 * l * ey;
    let k2 = -2.0 * da_m * ey + 4.0 * l * ex;
    let k3 = ex * ex + 4.0 * w * ey * ey + zo * zo;
    let k4 = ey * ey + 4.0 * w * ex * ex + zi * zi;
    let k5 = 2.0 * ex * ey - 8.0 * w * ex * ey - 2.0 * zi * zo;
    let f_cs = |c: f64, s: f64| k0 + k1 * c + k2 * s + k3 * c * c + k4 * s * s + k5 * c * s;
    let f = |u: f64| {
        let (s, c) = u.sin_cos();
        f_cs(c, s)
    };
    let table = phase_table();
    let vals: Vec<f64> = table.iter().map(|&(c, s)| f_cs(c, s)).collect();
    let step = TAU / PHASE_SAMPLES as f64;
    // The two lowest sampled local minima (the form has at most two), each refined by
    // golden-section search over its neighbouring samples (unimodal there).
    let mut minima: Vec<(f64, usize)> = (0..PHASE_SAMPLES)
        .filter(|&k| {
            let (prev, next) = (
                vals[(k + PHASE_SAMPLES - 1) % PHASE_SAMPLES],
                vals[(k + 1) % PHASE_SAMPLES],
            );
            vals[k] <= prev && vals[k] <= next
        })
        .map(|k| (vals[k], k))
        .collect();
    minima.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut best = f64::INFINITY;
    for &(v, k) in minima.iter().take(2) {
        let (mut lo, mut hi) = ((k as f64 - 1.0) * step, (k as f64 + 1.0) * step);
        let g = 0.5 * (5.0_f64.sqrt() - 1.0);
        let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        let (mut f1, mut f2) = (f(x1), f(x2));
        for _ in 0..40 {
            if f1 < f2 {
                hi = x2;
                (x2, f2) = (x1, f1);
                x1 = hi - g * (hi - lo);
                f1 = f(x1);
            } else {
                lo = x1;
                (x1, f1) = (x2, f2);
                x2 = lo + g * (hi - lo);
                f2 = f(x2);
            }
        }
        best = best.min(f1.min(f2)).min(v);
    }
    best.max(0.0).sqrt()
}

/// (cos u, sin u) at the `PHASE_SAMPLES` sampled phases, computed once.
fn phase_table() -> &'static [(f64, f64)] {
    static TABLE: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        (0..PHASE_SAMPLES)
            .map(|k| {
                let (s, c) = (k as f64 * TAU / PHASE_SAMPLES as f64).sin_cos();
                (c, s)
            })
            .collect()
    })
}

/// The least separation [m] over the pass of a pair at the same place along the track
/// (`phase_separation_m` without the along-track part).
#[must_use]
pub fn crossing_separation_m(da_m: f64, de_m: [f64; 2], cross_track_m: [f64; 2]) -> f64 {
    phase_separation_m(da_m, None, de_m, cross_track_m)
}

/// The chord 2a sin(ψ/2) of ψ wrapped to (−π, π], signed (the along-track part of Δe adds to it
/// or takes from it by the phase) [m].
fn signed_chord_m(psi_rad: f64, sma_m: f64) -> f64 {
    2.0 * sma_m * (0.5 * wrap_pi(psi_rad)).sin()
}

/// √(max(|Δa| − ε, 0)² + max(c − 2ε, 0)²), c = 2a|sin(ψ/2)|: the separation whatever the phase
/// (each part at its least) [m].
#[must_use]
pub fn worst_phase_separation_m(psi_rad: f64, da_m: f64, sma_m: f64, ecc_m: f64) -> f64 {
    let chord = signed_chord_m(psi_rad, sma_m).abs();
    (da_m.abs() - ecc_m)
        .max(0.0)
        .hypot((chord - 2.0 * ecc_m).max(0.0))
}

/// One evaluated instant of a pair.
#[derive(Debug, Clone, Copy)]
struct Point {
    t_orbits: f64,
    psi: f64,
    /// The worst-phase bound (`worst_phase_separation_m`; at a crossing |Δa| − ε).
    d_m: f64,
    /// With the orbit's phase counted (`phase_separation_m`) where the pair's eccentricity vectors
    /// are known and the bound is under `Orbit::exact_below_m`; else the bound.
    phase_m: f64,
    da_m: f64,
    crossing: bool,
}

/// The instants of a pair to evaluate, in time order: the nodes, and inside each step wherever
/// the along-track angle ψ = p0 + p1 τ + p2 τ² crosses a multiple of 2π.
fn points(
    r: &Relative,
    plan: &Plan,
    c: &LinearCoefficients,
    orbit: &Orbit,
    ecc_m: f64,
    ecc: Option<PairEccentricity>,
) -> Vec<Point> {
    let (k1, k2, k3) = (c.k1_rad_per_m_s, c.k2_rad_per_m_s, c.k3_m_per_s);
    let (sma, cos_i, sin_i) = (
        orbit.semi_major_axis_m,
        orbit.inclination_rad.cos(),
        orbit.inclination_rad.sin(),
    );
    let kp = k1 + k2 * cos_i;
    // The eccentricity vectors turn (`PairEccentricity::after`), the planes part with ΔΩ, and the
    // one ahead in node is behind in argument of latitude (`PairEccentricity::effective_m`).
    let de_at = |t_orbits: f64, phase: f64| {
        ecc.map(|e| {
            e.after(
                orbit.argp_rate_rad_s,
                orbit.frozen_m,
                (t_orbits - plan.node_orbits[0]) * plan.period_s,
            )
            .effective_m(phase)
        })
    };
    let crossing = |da: f64, draan: f64, t_orbits: f64| {
        let bound = (da.abs() - ecc_m).max(0.0);
        let phase = match de_at(t_orbits, draan * cos_i) {
            Some(de) if bound < orbit.exact_below_m => {
                crossing_separation_m(da, de, [sma * r.di, sma * draan * sin_i])
            }
            _ => bound,
        };
        (bound, phase)
    };
    let distance = |psi: f64, da: f64, draan: f64, t_orbits: f64| {
        let bound = worst_phase_separation_m(psi, da, sma, ecc_m);
        let along = signed_chord_m(psi, sma);
        let phase = match de_at(t_orbits, draan * cos_i - wrap_pi(psi)) {
            Some(de) if bound < orbit.exact_below_m => {
                phase_separation_m(da, Some(along), de, [sma * r.di, sma * draan * sin_i])
            }
            _ => bound,
        };
        (bound, phase)
    };
    let mut out = Vec::with_capacity(plan.node_orbits.len());
    let psi0 = r.dtheta[0] + r.draan[0] * cos_i;
    let (d_m, phase_m) = distance(psi0, r.da[0], r.draan[0], plan.node_orbits[0]);
    out.push(Point {
        t_orbits: plan.node_orbits[0],
        psi: psi0,
        d_m,
        phase_m,
        da_m: r.da[0],
        crossing: false,
    });
    for k in 0..plan.node_orbits.len() - 1 {
        let (t0, t1) = (plan.node_orbits[k], plan.node_orbits[k + 1]);
        let h = (t1 - t0) * plan.period_s;
        let (da0, du) = (r.da[k], r.du[k]);
        let p0 = r.dtheta[k] + r.draan[k] * cos_i;
        let (p1, p2) = (kp * da0, 0.5 * kp * k3 * du);
        let psi = |tau: f64| p0 + p1 * tau + p2 * tau * tau;
        let da = |tau: f64| da0 + k3 * du * tau;
        // The range ψ sweeps over the step (a quadratic's extremum can lie inside it).
        let (mut lo, mut hi) = (p0.min(psi(h)), p0.max(psi(h)));
        if p2 != 0.0 {
            let tv = -p1 / (2.0 * p2);
            if tv > 0.0 && tv < h {
                lo = lo.min(psi(tv));
                hi = hi.max(psi(tv));
            }
        }
        let mut roots = Vec::new();
        let mut m = (lo / TAU).ceil();
        while m * TAU <= hi {
            let c0 = p0 - m * TAU;
            if p2 == 0.0 {
                if p1 != 0.0 {
                    roots.push(-c0 / p1);
                }
            } else {
                let disc = p1 * p1 - 4.0 * p2 * c0;
                if disc >= 0.0 {
                    // The numerically stable pair of roots.
                    let q = -0.5 * (p1 + p1.signum() * disc.sqrt());
                    if q == 0.0 {
                        roots.push(-p1 / (2.0 * p2));
                    } else {
                        roots.push(q / p2);
                        roots.push(c0 / q);
                    }
                }
            }
            m += 1.0;
        }
        roots.retain(|t| (0.0..=h).contains(t));
        roots.sort_by(f64::total_cmp);
        for tau in roots {
            let t = t0 + tau / plan.period_s;
            let draan = r.draan[k] + (r.draan[k + 1] - r.draan[k]) * tau / h;
            let (d_m, phase_m) = crossing(da(tau), draan, t);
            out.push(Point {
                t_orbits: t,
                psi: psi(tau),
                d_m,
                phase_m,
                da_m: da(tau),
                crossing: true,
            });
        }
        let (d_m, phase_m) = distance(psi(h), da(h), r.draan[k + 1], t1);
        out.push(Point {
            t_orbits: t1,
            psi: psi(h),
            d_m,
            phase_m,
            da_m: da(h),
            crossing: false,
        });
    }
    out
}

/// Every pair's closest approach over `plan` (see `PairSeparation`), with `min_separation_m` the
/// separation wanted. `initial`: each member's state at the start (its ΔΩ and Δe are used).
#[must_use]
pub fn separations(
    plan: &Plan,
    c: &LinearCoefficients,
    semi_major_axis_m: f64,
    inclination_rad: f64,
    initial: &[RelativeState],
    min_separation_m: f64,
) -> Vec<PairSeparation> {
    let n = plan.u.len();
    let initial_draan_rad: Vec<f64> = initial.iter().map(|x| x.draan_rad).collect();
    let draan = plan.predicted_draan_rad(c, &initial_draan_rad);
    let di: Vec<f64> = initial.iter().map(|x| x.di_rad).collect();
    let orbit = Orbit {
        semi_major_axis_m,
        inclination_rad,
        argp_rate_rad_s: j2_argp_rate(semi_major_axis_m, 0.0, inclination_rad),
        frozen_m: semi_major_axis_m * frozen_e(semi_major_axis_m, inclination_rad),
        exact_below_m: EXACT_BELOW_MINIMUMS * min_separation_m,
    };
    let mut out = Vec::with_capacity(n * (n - 1) / 2);
    for a in 1..=n {
        for b in a + 1..=n {
            let ecc_m = RelativeState::eccentricity_between_m(initial, a, b);
            let ecc = RelativeState::eccentricities_m(initial, a, b);
            let pts = points(&relative(plan, &draan, &di, a, b), plan, c, &orbit, ecc_m, ecc);
            let starts_together = pts[0].d_m <= min_separation_m;
            let apart = pts.iter().position(|p| p.d_m > min_separation_m);
            let closest = match apart {
                // Never apart: the least over the plan.
                None => pts.iter().copied().min_by(|x, y| x.d_m.total_cmp(&y.d_m)),
                Some(first) => {
                    let after = &pts[first..];
                    // Close approaches: crossings and local minima of the separation.
                    let approaches = (1..after.len().saturating_sub(1))
                        .filter(|&i| {
                            after[i].crossing
                                || (after[i].d_m <= after[i - 1].d_m && after[i].d_m <= after[i + 1].d_m)
                        })
                        .map(|i| after[i]);
                    approaches
                        .min_by(|x, y| x.d_m.total_cmp(&y.d_m))
                        .or_else(|| after.last().copied())
                }
            };
            let Some(p) = closest else { continue };
            out.push(PairSeparation {
                a,
                b,
                min_separation_m: p.d_m,
                at_orbits: p.t_orbits,
                da_m: p.da_m,
                crossing: p.crossing,
                starts_together,
                separates: apart.is_some(),
                below_minimum: p.d_m < min_separation_m - 1e-3,
                along_track_rad: p.psi,
                eccentricity_m: ecc_m,
                expected_separation_m: p.phase_m,
            });
        }
    }
    out
}
