//! Slot allocation: given the formation's slots (Δθ_f, ℓ) without an assignment, which member
//! takes which so the maneuver ends soonest.
//!
//! Each (member, slot) pair gets its minimum time: the continuous time-optimal maneuver of the
//! member alone relative to the chief, from its current (Δθ, Δa) to (Δθ*, 0) with the relative
//! control u_p − u_1 anywhere in ±(u_max − u_min) and Δa within its bounds (a double integrator
//! with a velocity limit: bang, coast at the limit, bang). It is a lower bound of what the LP can
//! do, because the members share the chief's control. The assignment minimizes the latest of
//! these times (a bottleneck assignment, exact: the smallest threshold with a perfect matching),
//! and among the assignments that reach it the sum of the squared times (Hungarian). Squares,
//! not the times: a member's time grows like the square root of its distance while it is short
//! of the Δa bound, so a least sum of times would cross members over (one long trip and one
//! short beats two medium ones); squared times grow about linearly or faster with distance, and
//! a least sum of those keeps the members' order along the track. The given order is
//! kept when it is as good on both counts, so an operator's order is never reshuffled for
//! nothing. The planner then checks the choice: both orders are planned and the one whose plan
//! settles sooner is taken ([`choose_slots`]).
//!
//! The chief keeps its place: slots are relative to it.

use serde::Serialize;

use super::{FormationProblem, Plan, PlanError, PlanOptions, PlanRequest, PlannerSettings, RelativeState};

/// Minimum time [s] for a member at `x0` to reach Δθ = `target_rad` with Δa = 0, alone relative
/// to the chief (continuous time, the relative control free in ±(u_max − u_min), Δa within
/// [`da_min_m`, `da_max_m`] widened to hold Δa_0). `None` when the bounds forbid it (a Δa bound
/// of zero on the side the maneuver needs).
#[must_use]
pub fn minimum_time_from_s(
    c: &super::LinearCoefficients,
    u_min: f64,
    u_max: f64,
    da_min_m: f64,
    da_max_m: f64,
    x0: &RelativeState,
    target_rad: f64,
) -> Option<f64> {
    // z = (Δθ − Δθ*) / k1 [m s]: z' = Δa, Δa' = k3 (u_p − u_1), |Δa'| ≤ r = |k3| (u_max − u_min)
    // both ways: the two-rate profiles with equal rates.
    minimum_time_with_rates_s(
        c.k1_rad_per_m_s,
        DaRates::of(c, u_min, u_max, 1.0, 1.0),
        da_min_m,
        da_max_m,
        x0,
        target_rad,
    )
}

/// How fast a member's Δa can change against the chief when the two fly their own k3 scales
/// (s_p the member's, s_1 the chief's): Δa' = k3 (s_p u_p − s_1 u_1), k3 < 0, so it falls at
/// most at `down` = |k3| (s_p u_max − s_1 u_min) (member high drag, chief low) and rises at most
/// at `up` = |k3| (s_1 u_max − s_p u_min). Equal, |k3| (u_max − u_min), for equal unit scales.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DaRates {
    /// Largest rate of fall of Δa [m/s].
    pub down_m_per_s: f64,
    /// Largest rate of rise of Δa [m/s].
    pub up_m_per_s: f64,
}

impl DaRates {
    /// The rates of a member of k3 scale `s_member` against a chief of scale `s_chief`.
    #[must_use]
    pub fn of(c: &super::LinearCoefficients, u_min: f64, u_max: f64, s_member: f64, s_chief: f64) -> Self {
        let k3 = c.k3_m_per_s.abs();
        Self {
            down_m_per_s: k3 * (s_member * u_max - s_chief * u_min),
            up_m_per_s: k3 * (s_chief * u_max - s_member * u_min),
        }
    }
}

/// [`minimum_time_from_s`] with a member and chief of different k3 scales: the relative control
/// moves Δa down at most at `rates.down_m_per_s` and up at most at `rates.up_m_per_s` (see
/// [`DaRates`]); `k1` [rad/(m s)] is the along-track coefficient. The same bang–coast–bang
/// profiles, each ramp at the rate of its direction; equal rates give `minimum_time_from_s`'s
/// numbers. `None` when the bounds forbid it or a rate is not positive.
#[must_use]
pub fn minimum_time_with_rates_s(
    k1: f64,
    rates: DaRates,
    da_min_m: f64,
    da_max_m: f64,
    x0: &RelativeState,
    target_rad: f64,
) -> Option<f64> {
    let (r_down, r_up) = (rates.down_m_per_s, rates.up_m_per_s);
    let ok = |r: f64| r.is_finite() && r > 0.0;
    if k1 == 0.0 || !ok(r_down) || !ok(r_up) {
        return None;
    }
    let v0 = x0.da_m;
    let d = -(x0.dtheta_rad - target_rad) / k1; // the z distance to cover
    let (lo, hi) = (da_min_m.min(v0), da_max_m.max(v0));
    #[allow(clippy::float_cmp)]
    let symmetric = r_down == r_up;
    // A ramp of Δa from `from` to `to`, at the rate of its direction.
    let ramp_s = |from: f64, to: f64| (to - from).abs() / if to > from { r_up } else { r_down };
    let scale = d.abs() + v0 * v0 / r_down.min(r_up) + 1.0;
    let profile = |vp: f64| -> Option<f64> {
        let t1 = ramp_s(v0, vp);
        let d1 = 0.5 * (v0 + vp) * t1;
        let t3 = ramp_s(vp, 0.0);
        let d3 = 0.5 * vp * t3;
        let rest = d - d1 - d3;
        if rest.abs() <= 1e-12 * scale {
            return Some(t1 + t3);
        }
        if vp == 0.0 {
            return None;
        }
        let t2 = rest / vp;
        (t2 >= 0.0).then_some(t1 + t2 + t3)
    };
    let mut candidates = vec![lo, hi, v0, 0.0];
    // No coast, peak vp ≥ max(v0, 0): up at r_up from v0, down at r_down to 0, covering
    // d = (vp² − v0²)/(2 r_up) + vp²/(2 r_down).
    let up = if symmetric {
        0.5 * (2.0 * r_up * d + v0 * v0)
    } else {
        (2.0 * r_up * r_down * d + r_down * v0 * v0) / (r_up + r_down)
    };
    if up >= 0.0 {
        candidates.push(up.sqrt());
    }
    // No coast, trough vp ≤ min(v0, 0): d = (v0² − vp²)/(2 r_down) − vp²/(2 r_up).
    let down = if symmetric {
        0.5 * (v0 * v0 - 2.0 * r_down * d)
    } else {
        (r_up * v0 * v0 - 2.0 * r_up * r_down * d) / (r_up + r_down)
    };
    if down >= 0.0 {
        candidates.push(-down.sqrt());
    }
    candidates
        .into_iter()
        .filter(|vp| (lo..=hi).contains(vp))
        .filter_map(profile)
        .min_by(f64::total_cmp)
}

/// Which member takes which slot, and what the pairwise minimum times say of it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SlotAllocation {
    /// `assignment[j]`: the slot (an index into the request's targets) satellite j + 2 takes.
    pub assignment: Vec<usize>,
    /// Minimum time of satellite j + 2 to slot s, `minimum_orbits[j][s]` [orbits of the reference
    /// period]; infinite where the Δa bounds forbid it.
    pub minimum_orbits: Vec<Vec<f64>>,
    /// The latest minimum time of the assignment [orbits].
    pub bottleneck_orbits: f64,
    /// The same for the given order (satellite j + 2 in slot j) [orbits].
    pub given_bottleneck_orbits: f64,
}

impl SlotAllocation {
    /// Whether the assignment is the given order.
    #[must_use]
    pub fn is_given_order(&self) -> bool {
        self.assignment.iter().enumerate().all(|(j, &s)| j == s)
    }
}

/// Allocate the request's slots (its targets, in the given order) to its members by their
/// pairwise minimum times.
pub fn allocate(req: &PlanRequest) -> Result<SlotAllocation, PlanError> {
    allocate_with_k3_scales(req, &[])
}

/// [`allocate`] for satellites of their own k3 scales (chief first, as
/// `FormationProblem::with_k3_scales`; empty: all 1.0): each member's minimum times use its own
/// rates against the chief ([`DaRates`], [`minimum_time_with_rates_s`]).
pub fn allocate_with_k3_scales(req: &PlanRequest, k3_scales: &[f64]) -> Result<SlotAllocation, PlanError> {
    let m = req.targets.len();
    if req.initial.len() != m {
        return Err(PlanError::Satellite {
            index: 2 + m.min(req.initial.len()),
            field: "initial",
            reason: format!("{} initial states for {m} members", req.initial.len()),
        });
    }
    if !k3_scales.is_empty() && k3_scales.len() != m + 1 {
        return Err(PlanError::Satellite {
            index: k3_scales.len(),
            field: "k3_scales",
            reason: format!("one k3 scale per satellite, chief first: {}", m + 1),
        });
    }
    let scale = |p: usize| k3_scales.get(p).copied().unwrap_or(1.0);
    let period = req.coefficients.period_s;
    let minimum_orbits: Vec<Vec<f64>> = req
        .initial
        .iter()
        .enumerate()
        .map(|(j, x0)| {
            let (sp, s1) = (scale(j + 1), scale(0));
            req.targets
                .iter()
                .map(|t| {
                    #[allow(clippy::float_cmp)]
                    let time = if sp == 1.0 && s1 == 1.0 {
                        minimum_time_from_s(
                            &req.coefficients,
                            req.u_min,
                            req.u_max,
                            req.da_min_m,
                            req.da_max_m,
                            x0,
                            t.unwrapped_rad(),
                        )
                    } else {
                        minimum_time_with_rates_s(
                            req.coefficients.k1_rad_per_m_s,
                            DaRates::of(&req.coefficients, req.u_min, req.u_max, sp, s1),
                            req.da_min_m,
                            req.da_max_m,
                            x0,
                            t.unwrapped_rad(),
                        )
                    };
                    time.map_or(f64::INFINITY, |s| s / period)
                })
                .collect()
        })
        .collect();
    let given: Vec<usize> = (0..m).collect();
    let latest = |a: &[usize]| {
        a.iter()
            .enumerate()
            .map(|(j, &s)| minimum_orbits[j][s])
            .fold(0.0, f64::max)
    };
    let total = |a: &[usize]| {
        a.iter()
            .enumerate()
            .map(|(j, &s)| minimum_orbits[j][s].powi(2))
            .sum::<f64>()
    };
    let threshold = bottleneck(&minimum_orbits).ok_or(PlanError::NoSlotAssignment)?;
    let squares: Vec<Vec<f64>> = minimum_orbits
        .iter()
        .map(|row| row.iter().map(|t| t * t).collect())
        .collect();
    let mut assignment = min_sum_within(&squares, threshold * threshold);
    // Keep the operator's order unless the choice is strictly better (rounding aside).
    // (Two infinities are not close: an order that cannot reach its slots is never as good.)
    let close = |a: f64, b: f64| {
        a.is_finite() && b.is_finite() && (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
    };
    if close(latest(&given), latest(&assignment)) && close(total(&given), total(&assignment)) {
        assignment = given.clone();
    }
    Ok(SlotAllocation {
        bottleneck_orbits: latest(&assignment),
        given_bottleneck_orbits: latest(&given),
        assignment,
        minimum_orbits,
    })
}

/// The smallest t such that a perfect matching uses only entries ≤ t (`None` if none is finite).
fn bottleneck(cost: &[Vec<f64>]) -> Option<f64> {
    let mut values: Vec<f64> = cost.iter().flatten().copied().filter(|c| c.is_finite()).collect();
    values.sort_by(f64::total_cmp);
    values.dedup();
    if cost.is_empty() {
        return Some(0.0);
    }
    // Perfect matchings only appear as the threshold rises: bisect on the sorted values.
    let (mut lo, mut hi) = (0usize, values.len());
    while lo < hi {
        let mid = (lo + hi) / 2;
        if perfect_matching(cost, values[mid]) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    values.get(lo).copied()
}

/// Whether rows and columns can be matched using only entries ≤ `t` (Kuhn's augmenting paths).
fn perfect_matching(cost: &[Vec<f64>], t: f64) -> bool {
    let n = cost.len();
    let mut owner: Vec<Option<usize>> = vec![None; n];
    fn augment(
        row: usize,
        cost: &[Vec<f64>],
        t: f64,
        seen: &mut [bool],
        owner: &mut [Option<usize>],
    ) -> bool {
        for col in 0..cost.len() {
            if cost[row][col] <= t && !seen[col] {
                seen[col] = true;
                if owner[col].is_none_or(|other| augment(other, cost, t, seen, owner)) {
                    owner[col] = Some(row);
                    return true;
                }
            }
        }
        false
    }
    (0..n).all(|row| augment(row, cost, t, &mut vec![false; n], &mut owner))
}

/// The assignment of least total cost among those using only entries ≤ `t` (Hungarian method
/// with potentials, O(n³)); entries above `t` cost more than any assignment within it.
fn min_sum_within(cost: &[Vec<f64>], t: f64) -> Vec<usize> {
    let n = cost.len();
    let finite_max = cost
        .iter()
        .flatten()
        .copied()
        .filter(|c| *c <= t)
        .fold(0.0, f64::max);
    let forbidden = (n as f64 + 1.0) * (finite_max + 1.0);
    let a = |i: usize, j: usize| if cost[i][j] <= t { cost[i][j] } else { forbidden };
    // 1-based rows and columns, column 0 a sentinel (the classic formulation).
    let (mut u, mut v) = (vec![0.0; n + 1], vec![0.0; n + 1]);
    let mut row_of = vec![0usize; n + 1];
    let mut way = vec![0usize; n + 1];
    for i in 1..=n {
        row_of[0] = i;
        let mut j0 = 0usize;
        let mut min_v = vec![f64::INFINITY; n + 1];
        let mut used = vec![false; n + 1];
        loop {
            used[j0] = true;
            let i0 = row_of[j0];
            let mut delta = f64::INFINITY;
            let mut j1 = 0usize;
            for j in 1..=n {
                if !used[j] {
                    let reduced = a(i0 - 1, j - 1) - u[i0] - v[j];
                    if reduced < min_v[j] {
                        min_v[j] = reduced;
                        way[j] = j0;
                    }
                    if min_v[j] < delta {
                        delta = min_v[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=n {
                if used[j] {
                    u[row_of[j]] += delta;
                    v[j] -= delta;
                } else {
                    min_v[j] -= delta;
                }
            }
            j0 = j1;
            if row_of[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            row_of[j0] = row_of[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut assignment = vec![0usize; n];
    for j in 1..=n {
        assignment[row_of[j] - 1] = j - 1;
    }
    assignment
}

impl PlanRequest {
    /// The request with satellite j + 2 given slot `assignment[j]` of this request's targets.
    #[must_use]
    pub fn with_assignment(&self, assignment: &[usize]) -> PlanRequest {
        PlanRequest {
            targets: assignment.iter().map(|&s| self.targets[s]).collect(),
            ..self.clone()
        }
    }
}

/// The allocation, checked by the planner: the given order's plan, and the chosen one's when it
/// differs.
#[derive(Debug, Clone, PartialEq)]
pub struct SlotChoice {
    /// What the pairwise minimum times chose.
    pub allocation: SlotAllocation,
    /// The plan of the given order.
    pub given: Plan,
    /// The plan of the chosen assignment (`None` when it is the given order, or could not be
    /// planned: see `unchecked`).
    pub chosen: Option<Plan>,
    /// Why the chosen assignment could not be planned, when it could not (then the given order
    /// is taken).
    pub unchecked: Option<String>,
    /// The assignment taken: the chosen one if its plan settles strictly sooner than the given
    /// order's, else the given order.
    pub assignment: Vec<usize>,
}

impl SlotChoice {
    /// The plan of the assignment taken.
    #[must_use]
    pub fn plan(&self) -> &Plan {
        match &self.chosen {
            Some(p) if self.assignment == self.allocation.assignment => p,
            _ => &self.given,
        }
    }

    /// Orbits the assignment taken settles before the given order (`None` when either never
    /// settles within the horizon).
    #[must_use]
    pub fn gain_orbits(&self) -> Option<i64> {
        let given = self.given.maneuver_orbits? as i64;
        Some(given - self.plan().maneuver_orbits? as i64)
    }

    /// What was chosen and why, without the plans.
    #[must_use]
    pub fn outcome(&self) -> SlotOutcome {
        SlotOutcome {
            allocation: self.allocation.clone(),
            assignment: self.assignment.clone(),
            given_maneuver_orbits: self.given.maneuver_orbits,
            chosen_maneuver_orbits: self
                .chosen
                .as_ref()
                .map_or(self.given.maneuver_orbits, |p| p.maneuver_orbits),
            gain_orbits: self.gain_orbits(),
            unchecked: self.unchecked.clone(),
        }
    }
}

/// A slot allocation's outcome: the pairwise choice, the planner's check and the assignment taken.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SlotOutcome {
    /// What the pairwise minimum times chose.
    pub allocation: SlotAllocation,
    /// The assignment taken (`assignment[j]`: the slot of satellite j + 2).
    pub assignment: Vec<usize>,
    /// Where the given order's plan settles [orbits] (`None`: not within the horizon).
    pub given_maneuver_orbits: Option<usize>,
    /// Where the chosen assignment's plan settles [orbits].
    pub chosen_maneuver_orbits: Option<usize>,
    /// Orbits the assignment taken settles before the given order.
    pub gain_orbits: Option<i64>,
    /// Why the allocation could not be planned, when it could not (the given order is taken).
    pub unchecked: Option<String>,
}

/// Allocate the slots and plan both the given order and the choice (with `options`), taking the
/// choice only where its plan settles no later. Both plans share `settings.time_limit_s`.
pub fn choose_slots(
    req: &PlanRequest,
    options: PlanOptions,
    settings: &PlannerSettings,
) -> Result<SlotChoice, PlanError> {
    choose_slots_with(req, settings, |r| FormationProblem::with_options(r, options))
}

/// [`choose_slots`], each order's problem built by `problem` (which may add u caps, say: what
/// does not depend on the targets must be the same for both).
pub fn choose_slots_with(
    req: &PlanRequest,
    settings: &PlannerSettings,
    problem: impl Fn(PlanRequest) -> Result<FormationProblem, PlanError>,
) -> Result<SlotChoice, PlanError> {
    choose_slots_with_k3_scales(req, &[], settings, problem)
}

/// [`choose_slots_with`] for satellites of their own k3 scales (chief first; empty: all 1.0): the
/// allocation uses each member's own rates ([`allocate_with_k3_scales`]) and each order's
/// problem is planned with the scales (given to it here unless `problem` already did: build it
/// with `FormationProblem::with_options_and_k3_scales` where the scales shorten the minimum
/// horizon). A member keeps its scale whatever slot it takes.
pub fn choose_slots_with_k3_scales(
    req: &PlanRequest,
    k3_scales: &[f64],
    settings: &PlannerSettings,
    problem: impl Fn(PlanRequest) -> Result<FormationProblem, PlanError>,
) -> Result<SlotChoice, PlanError> {
    let wall = std::time::Instant::now();
    let allocation = allocate_with_k3_scales(req, k3_scales)?;
    let problem = |r: PlanRequest| -> Result<FormationProblem, PlanError> {
        let p = problem(r)?;
        if k3_scales.is_empty() || p.k3_scales() == k3_scales {
            Ok(p)
        } else {
            p.with_k3_scales(k3_scales.to_vec())
        }
    };
    let given = problem(req.clone())?.solve(settings)?;
    let given_order: Vec<usize> = (0..req.targets.len()).collect();
    if allocation.is_given_order() {
        return Ok(SlotChoice {
            assignment: given_order,
            allocation,
            given,
            chosen: None,
            unchecked: None,
        });
    }
    let left = PlannerSettings {
        time_limit_s: settings.time_limit_s - wall.elapsed().as_secs_f64(),
        ..*settings
    };
    // The given order's plan stands whatever becomes of the choice's: a choice that cannot be
    // planned (out of time, refused) is reported, not an error.
    let chosen = if left.time_limit_s > 0.0 {
        problem(req.with_assignment(&allocation.assignment)).and_then(|p| p.solve(&left))
    } else {
        Err(PlanError::SolverFailed {
            status: "max_time".into(),
            iterations: 0,
        })
    };
    let chosen = match chosen {
        Ok(plan) => plan,
        Err(e) => {
            return Ok(SlotChoice {
                assignment: given_order,
                allocation,
                given,
                chosen: None,
                unchecked: Some(e.to_string()),
            });
        }
    };
    // Strictly sooner: an operator's order is not reshuffled for nothing.
    let sooner = match (chosen.maneuver_orbits, given.maneuver_orbits) {
        (Some(c), Some(g)) => c < g,
        (Some(_), None) => true,
        (None, _) => false,
    };
    Ok(SlotChoice {
        assignment: if sooner {
            allocation.assignment.clone()
        } else {
            given_order
        },
        allocation,
        given,
        chosen: Some(chosen),
        unchecked: None,
    })
}

// Exact float comparisons: the costs are small integers, whose sums are exact in f64.
#[cfg(test)]
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    fn permutations(n: usize) -> Vec<Vec<usize>> {
        if n == 0 {
            return vec![vec![]];
        }
        let mut out = Vec::new();
        for p in permutations(n - 1) {
            for at in 0..=p.len() {
                let mut q = p.clone();
                q.insert(at, n - 1);
                out.push(q);
            }
        }
        out
    }

    fn brute(cost: &[Vec<f64>]) -> (f64, f64) {
        // The exhaustive optimum: least bottleneck, then least sum (an independent reference).
        permutations(cost.len())
            .iter()
            .map(|p| {
                let worst = p.iter().enumerate().map(|(i, &j)| cost[i][j]).fold(0.0, f64::max);
                let sum: f64 = p.iter().enumerate().map(|(i, &j)| cost[i][j]).sum();
                (worst, sum)
            })
            .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)))
            .unwrap()
    }

    proptest::proptest! {
        #[test]
        fn val_the_assignment_is_the_exhaustive_optimum(
            n in 1usize..7,
            seed in proptest::collection::vec(0u32..40, 49),
        ) {
            // Small integer costs make ties common, which is where the tie-break must hold.
            let cost: Vec<Vec<f64>> = (0..n).map(|i| (0..n).map(|j| f64::from(seed[i * 7 + j])).collect()).collect();
            let t = bottleneck(&cost).unwrap();
            let a = min_sum_within(&cost, t);
            let mut seen = a.clone();
            seen.sort_unstable();
            proptest::prop_assert_eq!(seen, (0..n).collect::<Vec<_>>());
            let worst = a.iter().enumerate().map(|(i, &j)| cost[i][j]).fold(0.0, f64::max);
            let sum: f64 = a.iter().enumerate().map(|(i, &j)| cost[i][j]).sum();
            let (bw, bs) = brute(&cost);
            proptest::prop_assert_eq!(worst, bw);
            proptest::prop_assert_eq!(sum, bs);
        }
    }

    #[test]
    fn forbidden_pairs_are_avoided_and_no_finite_assignment_is_none() {
        let inf = f64::INFINITY;
        let cost = vec![vec![1.0, inf], vec![inf, 5.0]];
        assert_eq!(bottleneck(&cost), Some(5.0));
        assert_eq!(min_sum_within(&cost, 5.0), vec![0, 1]);
        assert_eq!(bottleneck(&[vec![inf, inf], vec![1.0, 1.0]]), None);
    }
}
