//! Predicted closest approaches between the satellites of a plan.
//!
//! A member that laps another (ℓ ≠ 0, or two members with different ℓ) passes through
//! Δθ + ΔΩ cos i ≡ 0 (mod 2π), where the two are at the same place along the track. Their
//! separation there has three parts (Hill frame, circular orbits of equal inclination i; the
//! cross-track term from ΔΩ, e.g. Vallado, Fundamentals of Astrodynamics, §6.8):
//! - radial: Δa;
//! - along-track: a (Δθ + ΔΩ cos i), zero at the crossing;
//! - cross-track: −a ΔΩ sin i cos u, which vanishes twice an orbit (u = ±90°, where the two
//!   planes cross).
//!
//! Their eccentricity vectors differ too (drag and J2 turn them apart over a maneuver; a|Δe| grew
//! to 0.4–1.5 km in the twin of scenario 1, as large as the Δa of a crossing): about the mean
//! separations above, the pair moves on an ellipse, ±a|Δe| radially and ±2a|Δe| along the track
//! over an orbit (D'Amico, Autonomous Formation Flying in Low Earth Orbit, 2010, §2.2).
//!
//! The LP carries neither u nor the eccentricities, so each term is taken at its least: the
//! separation used is √(max(|Δa| − ε, 0)² + max(c − 2ε, 0)²), c the chord 2a sin(ψ/2) of the
//! along-track angle ψ = Δθ + ΔΩ cos i and ε = a|Δe| at the plan's start, a bound below the true
//! one that holds whatever u is (at a crossing, max(|Δa| − ε, 0): the ellipse's nearest point to
//! the other satellite). It is evaluated along the plan's exact zero-order hold within every step
//! (Δa linear, Δθ and ΔΩ quadratic in time), at the step's ends and wherever ψ crosses a multiple
//! of 2π inside it.

use serde::Serialize;
use std::f64::consts::TAU;

use super::{Plan, RelativeState};
use crate::mean_dynamics::LinearCoefficients;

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
}

/// Relative state of satellite b with respect to a at the nodes: Δθ, Δa, ΔΩ and the control
/// difference per step.
struct Relative {
    dtheta: Vec<f64>,
    da: Vec<f64>,
    draan: Vec<f64>,
    du: Vec<f64>,
}

fn relative(plan: &Plan, draan: &[Vec<f64>], a: usize, b: usize) -> Relative {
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
    }
}

/// One evaluated instant of a pair.
#[derive(Debug, Clone, Copy)]
struct Point {
    t_orbits: f64,
    psi: f64,
    d_m: f64,
    da_m: f64,
    crossing: bool,
}

/// The instants of a pair to evaluate, in time order: the nodes, and inside each step wherever
/// the along-track angle ψ = p0 + p1 τ + p2 τ² crosses a multiple of 2π.
fn points(r: &Relative, plan: &Plan, c: &LinearCoefficients, sma: f64, cos_i: f64, ecc_m: f64) -> Vec<Point> {
    let (k1, k2, k3) = (c.k1_rad_per_m_s, c.k2_rad_per_m_s, c.k3_m_per_s);
    let kp = k1 + k2 * cos_i;
    let radial = |da: f64| (da.abs() - ecc_m).max(0.0);
    let distance =
        |psi: f64, da: f64| radial(da).hypot((2.0 * sma * (0.5 * psi).sin().abs() - 2.0 * ecc_m).max(0.0));
    let mut out = Vec::with_capacity(plan.node_orbits.len());
    let psi0 = r.dtheta[0] + r.draan[0] * cos_i;
    out.push(Point {
        t_orbits: plan.node_orbits[0],
        psi: psi0,
        d_m: distance(psi0, r.da[0]),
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
            out.push(Point {
                t_orbits: t0 + tau / plan.period_s,
                psi: psi(tau),
                d_m: radial(da(tau)),
                da_m: da(tau),
                crossing: true,
            });
        }
        out.push(Point {
            t_orbits: t1,
            psi: psi(h),
            d_m: distance(psi(h), da(h)),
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
    let cos_i = inclination_rad.cos();
    let mut out = Vec::with_capacity(n * (n - 1) / 2);
    for a in 1..=n {
        for b in a + 1..=n {
            let ecc_m = RelativeState::eccentricity_between_m(initial, a, b);
            let pts = points(
                &relative(plan, &draan, a, b),
                plan,
                c,
                semi_major_axis_m,
                cos_i,
                ecc_m,
            );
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
            });
        }
    }
    out
}
