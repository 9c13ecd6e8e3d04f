//! The normal equations A D Aᵀ y = r solved member by member, with the chief's control as the
//! only coupling: O(N m²) flops per factorization and O(N m) memory, against O(N (2m)³) and
//! O(N (2m)²) for the block-tridiagonal `BlockFactor`.
//!
//! Without the chief's u_{0,s}, A D Aᵀ is block-diagonal over members, each member's rows a chain
//! in time (2×2 blocks, block tridiagonal): M = ⊕_j M_j, each factored M_j = L_j L_jᵀ in O(N).
//! The chief's control adds one rank-one term per step, A D Aᵀ = M + U D₀ Uᵀ, where column s of
//! U holds u_{0,s}'s coefficients (the same (k1 k3 h²/2, k3 h) in every member's rows of step s).
//! By Woodbury, y = M⁻¹ (r − U z) with K z = Uᵀ M⁻¹ r, K = D₀⁻¹ + Wᵀ W, W = L⁻¹ U. K is N × N
//! and dense, but W is a state-space system: v = W z obeys v_s = F_s v_{s−1} + g_s z_s with
//! F_s = −Λ_s⁻¹ Γ_s block-diagonal over members (Λ, Γ the diagonal and sub-diagonal blocks of
//! L) and g_s = Λ_s⁻¹ a_s. So zᵀ K z = Σ_s z_s²/d₀_s + |v_s|², and K z = t is the linear–quadratic
//! problem min ½ zᵀ K z − tᵀ z, solved by a backward Riccati recursion on the 2m-dimensional
//! state v (P_s = F_sᵀ (I + P_{s+1}) F_s − k_s k_sᵀ/α_s): O(m²) per step, since F_s is
//! block-diagonal, and only the gains k_s, α_s are kept.
//!
//! The Riccati state is stored split (index e·m + j, e = 0 Δθ, 1 Δa) so that F's 2×2 blocks act
//! on contiguous columns and rows, which the compiler vectorizes; from `PARALLEL_FROM_MEMBERS`
//! members its rows, and the chains' solves, are shared between two threads by member.
//!
//! Exact in arithmetic, this is not backward stable as a Cholesky factor of A D Aᵀ is: where a
//! member's own rows are nearly free (its variables at their bounds) and only the chief's control
//! holds them, M_j is nearly singular while A D Aᵀ is not, and M⁻¹ amplifies rounding. The IPM
//! therefore refines every direction by conjugate gradients preconditioned with this factor.

// Index loops over several parallel arrays read better than zipped iterators here.
#![allow(clippy::needless_range_loop)]

use std::cell::RefCell;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};

use super::{DUAL_REGULARIZATION, DYNAMIC_PIVOT, StructuredLp};

/// The factor of A D Aᵀ by member chains and the chief's Riccati recursion.
#[derive(Debug)]
pub(super) struct ChainFactor {
    m: usize,
    steps: usize,
    /// Λ_{j,s} = [[l00, 0], [l10, l11]] and Γ_{j,s} = [[g00, g01], [0, g11]] (block (s, s−1)
    /// of L_j, zero at s = 0; its g10 is always 0), together since every sweep reads both: at
    /// s·6m + c·m + j, c = 0 1/l00, 1 l10, 2 1/l11, 3 g00, 4 g01, 5 g11. The reciprocals, as in
    /// the block factor: the sweeps multiply, and their divisions had dominated the chains'
    /// arithmetic.
    lam: Vec<f64>,
    /// F_{j,s} = −Λ⁻¹ Γ, the same layout; zero at s = 0.
    f: Vec<f64>,
    /// g_s = Λ_s⁻¹ a_s, split layout, 2m per step.
    g: Vec<f64>,
    /// Riccati gains k_s = F_sᵀ (I + P_{s+1}) g_s, split layout, 2m per step.
    k: Vec<f64>,
    /// α_s = 1/d₀_s + g_sᵀ (I + P_{s+1}) g_s (+∞ where the chief's control is fixed).
    alpha: Vec<f64>,
    /// Scratch: the Riccati matrix (2m × 2m) during factorization, work vectors during solves.
    p: Vec<f64>,
    work: RefCell<Work>,
}

#[derive(Debug)]
struct Work {
    /// Uᵀ M⁻¹ r, then the Riccati offsets c0_s.
    t: Vec<f64>,
    /// M⁻¹ r, and r − U z, in the split layout.
    w: Vec<f64>,
    y2: Vec<f64>,
    /// Riccati linear terms and forward state (2m each).
    q: Vec<f64>,
    q2: Vec<f64>,
}

/// Cholesky of the symmetric 2×2 [[a, b], [b, c]] with the dynamic pivot of the block factor.
#[inline(always)]
fn chol2(a: f64, b: f64, c: f64) -> (f64, f64, f64) {
    let pivot = |d: f64, orig: f64| {
        if d > 1e-13 * orig.abs().max(f64::MIN_POSITIVE) {
            d.sqrt()
        } else {
            DYNAMIC_PIVOT.sqrt()
        }
    };
    let l00 = pivot(a, a);
    let l10 = b / l00;
    let l11 = pivot(c - l10 * l10, c);
    (l00, l10, l11)
}

impl ChainFactor {
    pub(super) fn new(lp: &StructuredLp) -> Self {
        let (m, steps) = (lp.n - 1, lp.steps);
        let r = 2 * m;
        ChainFactor {
            m,
            steps,
            lam: vec![0.0; steps * 6 * m],
            f: vec![0.0; steps * 4 * m],
            g: vec![0.0; steps * r],
            k: vec![0.0; steps * r],
            alpha: vec![0.0; steps],
            p: vec![0.0; r * r],
            work: RefCell::new(Work {
                t: vec![0.0; steps],
                w: vec![0.0; steps * r],
                y2: vec![0.0; steps * r],
                q: vec![0.0; r],
                q2: vec![0.0; r],
            }),
        }
    }

    /// Factor A diag(d) Aᵀ + δ I.
    pub(super) fn factor(&mut self, lp: &StructuredLp, d: &[f64]) {
        self.factor_chains(lp, d);
        self.riccati(lp, d);
    }

    /// M_j = L_j L_jᵀ for every member (M: A D Aᵀ without the chief's control, plus δ I).
    fn factor_chains(&mut self, lp: &StructuredLp, d: &[f64]) {
        let (m, ns) = (self.m, self.steps);
        for s in 0..ns {
            let (cth, c3) = (lp.cth[s], lp.c3[s]);
            let k = s + 1;
            for j in 0..m {
                // Diagonal block of member j, step s (θθ, aθ, aa), as in `BlockFactor`.
                let du = d[lp.iu(j + 1, s)];
                let mut btt = du * cth * cth + d[lp.ip(j, k)] + d[lp.iq(j, k)] + DUAL_REGULARIZATION;
                let mut bat = du * cth * c3;
                let mut baa = du * c3 * c3 + DUAL_REGULARIZATION;
                if k < ns {
                    baa += d[lp.ia(j, k)];
                }
                let (mut g00, mut g01, mut g10, mut g11) = (0.0, 0.0, 0.0, 0.0);
                if s >= 1 {
                    let c1 = lp.c1[s];
                    let da = d[lp.ia(j, s)];
                    btt += d[lp.ip(j, s)] + d[lp.iq(j, s)] + c1 * c1 * da;
                    bat += c1 * da;
                    baa += da;
                    // Eᵀ of the coupling to step s − 1 (rows θ_s, a_s; columns θ_{s−1}, a_{s−1}):
                    // [[−(d_p + d_q), −c1 d_a], [0, −d_a]] of node s; Γ = Eᵀ Λ_{s−1}⁻ᵀ.
                    let (e00, e01, e11) = (-(d[lp.ip(j, s)] + d[lp.iq(j, s)]), -c1 * da, -da);
                    let b = (s - 1) * 6 * m;
                    let (i00, l10, i11) = (self.lam[b + j], self.lam[b + m + j], self.lam[b + 2 * m + j]);
                    g00 = e00 * i00;
                    g01 = (e01 - g00 * l10) * i11;
                    g10 = 0.0;
                    g11 = e11 * i11;
                    btt -= g00 * g00 + g01 * g01;
                    bat -= g10 * g00 + g11 * g01;
                    baa -= g10 * g10 + g11 * g11;
                }
                let (l00, l10, l11) = chol2(btt, bat, baa);
                let (i00, i11) = (1.0 / l00, 1.0 / l11);
                let b = s * 6 * m;
                self.lam[b + j] = i00;
                self.lam[b + m + j] = l10;
                self.lam[b + 2 * m + j] = i11;
                self.lam[b + 3 * m + j] = g00;
                self.lam[b + 4 * m + j] = g01;
                self.lam[b + 5 * m + j] = g11;
                let b = s * 4 * m;
                // F = −Λ⁻¹ Γ, column by column.
                let f00 = -g00 * i00;
                let f01 = -g01 * i00;
                let f10 = (-g10 - l10 * f00) * i11;
                let f11 = (-g11 - l10 * f01) * i11;
                self.f[b + j] = f00;
                self.f[b + m + j] = f01;
                self.f[b + 2 * m + j] = f10;
                self.f[b + 3 * m + j] = f11;
                // g = Λ⁻¹ a, a = (cth, c3).
                let gt = cth * i00;
                let ga = (c3 - l10 * gt) * i11;
                let b = s * 2 * m;
                self.g[b + j] = gt;
                self.g[b + m + j] = ga;
            }
        }
    }

    /// The backward Riccati recursion of K = D₀⁻¹ + Wᵀ W: the gains k_s, α_s. From
    /// `PARALLEL_FROM_MEMBERS` members the rows of P are split between two threads by member
    /// (each owns its members' Δθ and Δa rows, so Fᵀ from the left stays within a thread), which
    /// meet once a step to share k_s and the two halves of g·h.
    fn riccati(&mut self, lp: &StructuredLp, d: &[f64]) {
        let m = self.m;
        let parties = if m >= PARALLEL_FROM_MEMBERS { 2 } else { 1 };
        let ex = Exchange::new(2 * m, parties);
        let d0: Vec<f64> = (0..self.steps).map(|s| d[lp.iu(0, s)]).collect();
        let (f, g) = (&self.f[..], &self.g[..]);
        let out = (&mut self.k[..], &mut self.alpha[..]);
        let shared = Riccati {
            m,
            steps: self.steps,
            f,
            g,
            d0: &d0,
            ex: &ex,
        };
        if parties == 1 {
            shared.run(0..m, 0, Some(out), &mut self.p);
        } else {
            let half = m / 2;
            let (p0, p1) = self.p.split_at_mut(2 * half * 2 * m);
            std::thread::scope(|scope| {
                let other = scope.spawn(|| shared.run(half..m, 1, None, p1));
                shared.run(0..half, 0, Some(out), p0);
                // A panic in the other half is a bug; re-raise it here.
                if let Err(e) = other.join() {
                    std::panic::resume_unwind(e);
                }
            });
        }
    }

    /// x ← M⁻¹ x, every member's chain; x in the split layout (s·2m + e·m + j), so each step's
    /// loop over members runs on contiguous slices. From `PARALLEL_FROM_MEMBERS` members, half
    /// the members' chains on a second thread.
    fn solve_chains(&self, x: &mut [f64]) {
        let m = self.m;
        // Every step's Δθ and Δa slices, split by member between the two halves (the chains
        // are independent: each half runs its own members' recursions alone).
        let half = if m >= PARALLEL_FROM_MEMBERS { m / 2 } else { m };
        let (mut first, mut second) = (Vec::with_capacity(self.steps), Vec::with_capacity(self.steps));
        for step in x.chunks_mut(2 * m) {
            let (t, a) = step.split_at_mut(m);
            let ((t0, t1), (a0, a1)) = (t.split_at_mut(half), a.split_at_mut(half));
            first.push((t0, a0));
            second.push((t1, a1));
        }
        let chains = Chains {
            m,
            steps: self.steps,
            lam: &self.lam,
        };
        if half == m {
            chains.run(0, &mut first);
        } else {
            std::thread::scope(|scope| {
                let other = scope.spawn(|| chains.run(half, &mut second));
                chains.run(0, &mut first);
                // A panic in the other half is a bug; re-raise it here.
                if let Err(e) = other.join() {
                    std::panic::resume_unwind(e);
                }
            });
        }
    }

    /// Solve (A D Aᵀ + δ I) y = r in place (y in the rows' layout, s·2m + 2j + e).
    pub(super) fn solve(&self, lp: &StructuredLp, y: &mut [f64]) {
        let (m, ns) = (self.m, self.steps);
        let r = 2 * m;
        let mut work = self.work.borrow_mut();
        let Work { t, w, y2, q, q2 } = &mut *work;
        // The split layout of y, twice: w becomes M⁻¹ y, y2 stays y for the second chain solve.
        for s in 0..ns {
            let src = &y[s * r..(s + 1) * r];
            let (wt, wa) = w[s * r..(s + 1) * r].split_at_mut(m);
            for j in 0..m {
                wt[j] = src[2 * j];
                wa[j] = src[2 * j + 1];
            }
        }
        y2.copy_from_slice(w);
        self.solve_chains(w);
        // t = Uᵀ M⁻¹ y.
        for s in 0..ns {
            let (wt, wa) = w[s * r..(s + 1) * r].split_at(m);
            t[s] = lp.cth[s] * wt.iter().sum::<f64>() + lp.c3[s] * wa.iter().sum::<f64>();
        }
        // K z = t. Backward: c0_s = t_s + q_{s+1}·g_s, q_s = F_sᵀ q_{s+1} − (c0_s/α_s) k_s.
        q.iter_mut().for_each(|v| *v = 0.0);
        for s in (0..ns).rev() {
            let g = &self.g[s * r..(s + 1) * r];
            let c0 = t[s] + dotp(q, g);
            t[s] = c0;
            if s == 0 {
                break;
            }
            let coef = if self.alpha[s].is_finite() {
                c0 / self.alpha[s]
            } else {
                0.0
            };
            let k = &self.k[s * r..(s + 1) * r];
            let fb = s * 4 * m;
            let f = &self.f[fb..fb + 4 * m];
            let (f00, f01, f10, f11) = (&f[..m], &f[m..2 * m], &f[2 * m..3 * m], &f[3 * m..]);
            let (qt, qa) = q.split_at_mut(m);
            let (kt, ka) = k.split_at(m);
            for j in 0..m {
                let (a, b) = (qt[j], qa[j]);
                qt[j] = f00[j] * a + f10[j] * b - coef * kt[j];
                qa[j] = f01[j] * a + f11[j] * b - coef * ka[j];
            }
        }
        // Forward: z_s = (c0_s − k_s·v_{s−1})/α_s, v_s = F_s v_{s−1} + g_s z_s; then y2 −= U z.
        let v = q2;
        v.iter_mut().for_each(|x| *x = 0.0);
        for s in 0..ns {
            let k = &self.k[s * r..(s + 1) * r];
            let z = if self.alpha[s].is_finite() {
                (t[s] - dotp(k, v)) / self.alpha[s]
            } else {
                0.0
            };
            let fb = s * 4 * m;
            let f = &self.f[fb..fb + 4 * m];
            let (f00, f01, f10, f11) = (&f[..m], &f[m..2 * m], &f[2 * m..3 * m], &f[3 * m..]);
            let (gt, ga) = self.g[s * r..(s + 1) * r].split_at(m);
            let (vt, va) = v.split_at_mut(m);
            for j in 0..m {
                let (a, b) = (vt[j], va[j]);
                vt[j] = f00[j] * a + f01[j] * b + gt[j] * z;
                va[j] = f10[j] * a + f11[j] * b + ga[j] * z;
            }
            let (zt, za) = (lp.cth[s] * z, lp.c3[s] * z);
            let (yt, ya) = y2[s * r..(s + 1) * r].split_at_mut(m);
            yt.iter_mut().for_each(|x| *x -= zt);
            ya.iter_mut().for_each(|x| *x -= za);
        }
        self.solve_chains(y2);
        for s in 0..ns {
            let (st, sa) = y2[s * r..(s + 1) * r].split_at(m);
            let dst = &mut y[s * r..(s + 1) * r];
            for j in 0..m {
                dst[2 * j] = st[j];
                dst[2 * j + 1] = sa[j];
            }
        }
    }
}

/// The member chains' factor (Λ, Γ of `ChainFactor`), for solves on either thread.
struct Chains<'a> {
    m: usize,
    steps: usize,
    lam: &'a [f64],
}

impl Chains<'_> {
    /// The chains of the members from `j0` on whose slices of each step `parts` holds (Δθ, Δa).
    fn run(&self, j0: usize, parts: &mut [(&mut [f64], &mut [f64])]) {
        let (m, ns) = (self.m, self.steps);
        let Some(len) = parts.first().map(|p| p.0.len()) else {
            return;
        };
        // Component c of this half's members in step s's Λ, Γ.
        let at = |s: usize, c: usize| s * 6 * m + c * m + j0..s * 6 * m + c * m + j0 + len;
        let lam3 = |s: usize| (&self.lam[at(s, 0)], &self.lam[at(s, 1)], &self.lam[at(s, 2)]);
        let gam3 = |s: usize| (&self.lam[at(s, 3)], &self.lam[at(s, 4)], &self.lam[at(s, 5)]);
        // Forward: Λ_s w_s = x_s − Γ_s w_{s−1}.
        for s in 0..ns {
            let (i00, l10, i11) = lam3(s);
            let (prev, cur) = parts.split_at_mut(s);
            let (ct, ca) = (&mut *cur[0].0, &mut *cur[0].1);
            if let Some((pt, pa)) = prev.last() {
                let (g00, g01, g11) = gam3(s);
                for j in 0..len {
                    ct[j] -= g00[j] * pt[j] + g01[j] * pa[j];
                    ca[j] -= g11[j] * pa[j];
                }
            }
            for j in 0..len {
                let wt = ct[j] * i00[j];
                ct[j] = wt;
                ca[j] = (ca[j] - l10[j] * wt) * i11[j];
            }
        }
        // Backward: Λ_sᵀ y_s = w_s − Γ_{s+1}ᵀ y_{s+1}.
        for s in (0..ns).rev() {
            let (i00, l10, i11) = lam3(s);
            let (cur, next) = parts.split_at_mut(s + 1);
            let (ct, ca) = (&mut *cur[s].0, &mut *cur[s].1);
            if let Some((nt, na)) = next.first() {
                let (g00, g01, g11) = gam3(s + 1);
                for j in 0..len {
                    ct[j] -= g00[j] * nt[j];
                    ca[j] -= g01[j] * nt[j] + g11[j] * na[j];
                }
            }
            for j in 0..len {
                let ya = ca[j] * i11[j];
                ca[j] = ya;
                ct[j] = (ct[j] - l10[j] * ya) * i00[j];
            }
        }
    }
}

/// Members from which the Riccati recursion and the chains' solves run on two threads (below, a
/// step's work is too small for the threads' meeting, a solve's for a thread's start, to pay).
pub(super) const PARALLEL_FROM_MEMBERS: usize = 24;

/// What both halves of the Riccati recursion read.
struct Riccati<'a> {
    m: usize,
    steps: usize,
    f: &'a [f64],
    g: &'a [f64],
    d0: &'a [f64],
    ex: &'a Exchange,
}

impl Riccati<'_> {
    /// The recursion on the rows of `members` (P's rows θ_j then a_j of those members, in
    /// `p`); thread 0 writes k and α to `out`.
    fn run(
        &self,
        members: std::ops::Range<usize>,
        tid: usize,
        mut out: Option<(&mut [f64], &mut [f64])>,
        p: &mut [f64],
    ) {
        let (m, r) = (self.m, 2 * self.m);
        let (j0, nl) = (members.start, members.len());
        let rows = 2 * nl;
        // Local row lr is global row `glob(lr)`: θ_{j0+lr}, then a_{j0+lr−nl}.
        let glob = |lr: usize| if lr < nl { j0 + lr } else { m + j0 + lr - nl };
        let p = &mut p[..rows * r];
        p.iter_mut().for_each(|v| *v = 0.0);
        let mut h = vec![0.0; rows];
        let mut k = vec![0.0; r];
        for s in (0..self.steps).rev() {
            let par = s % 2;
            let g = &self.g[s * r..(s + 1) * r];
            let fb = s * 4 * m;
            let f = &self.f[fb..fb + 4 * m];
            let (f00, f01, f10, f11) = (&f[..m], &f[m..2 * m], &f[2 * m..3 * m], &f[3 * m..]);
            // Q = I + P_{s+1}; h = Q g on this half's rows, and its part of g·h.
            let mut gh = 0.0;
            for lr in 0..rows {
                let gi = g[glob(lr)];
                h[lr] = gi + dotp(&p[lr * r..(lr + 1) * r], g);
                gh += gi * h[lr];
            }
            // k = Fᵀ h per member: (F00 hθ + F10 ha, F01 hθ + F11 ha).
            for jj in 0..nl {
                let j = j0 + jj;
                let (ht, ha) = (h[jj], h[nl + jj]);
                self.ex.put(par, j, f00[j] * ht + f10[j] * ha);
                self.ex.put(par, m + j, f01[j] * ht + f11[j] * ha);
            }
            self.ex.put_partial(par, tid, gh);
            self.ex.barrier.wait();
            let d0 = self.d0[s];
            let alpha = if d0 > 0.0 {
                1.0 / d0 + self.ex.partials(par)
            } else {
                f64::INFINITY
            };
            for (i, v) in k.iter_mut().enumerate() {
                *v = self.ex.get(par, i);
            }
            if let Some((ko, ao)) = out.as_mut() {
                ao[s] = alpha;
                ko[s * r..(s + 1) * r].copy_from_slice(&k);
            }
            if s == 0 {
                break;
            }
            // P_s = Fᵀ (I + P) F − k kᵀ/α, in place: I, then Fᵀ from the left (row pairs θ_j,
            // a_j), then F from the right and the rank-one term (row by row).
            for jj in 0..nl {
                let j = j0 + jj;
                p[jj * r + j] += 1.0;
                p[(nl + jj) * r + m + j] += 1.0;
                let (top, bottom) = p.split_at_mut((nl + jj) * r);
                let rt = &mut top[jj * r..(jj + 1) * r];
                let ra = &mut bottom[..r];
                let (a, b, c, e) = (f00[j], f10[j], f01[j], f11[j]);
                for (x, y) in rt.iter_mut().zip(ra.iter_mut()) {
                    let (xt, xa) = (*x, *y);
                    *x = a * xt + b * xa;
                    *y = c * xt + e * xa;
                }
            }
            let inv = if alpha.is_finite() { 1.0 / alpha } else { 0.0 };
            let (kt, ka) = k.split_at(m);
            for lr in 0..rows {
                let ki = k[glob(lr)] * inv;
                let (rt, ra) = p[lr * r..(lr + 1) * r].split_at_mut(m);
                for j in 0..m {
                    let (xt, xa) = (rt[j], ra[j]);
                    rt[j] = xt * f00[j] + xa * f10[j] - ki * kt[j];
                    ra[j] = xt * f01[j] + xa * f11[j] - ki * ka[j];
                }
            }
        }
    }
}

/// Where the two halves of the Riccati recursion meet: k_s and the parts of g·h, double
/// buffered by the step's parity (a thread may start step s − 1 while the other still reads step
/// s), and a spinning barrier.
struct Exchange {
    k: [Vec<AtomicU64>; 2],
    partial: [[AtomicU64; 2]; 2],
    barrier: SpinBarrier,
}

impl Exchange {
    fn new(r: usize, parties: usize) -> Self {
        let buf = || (0..r).map(|_| AtomicU64::new(0)).collect();
        Exchange {
            k: [buf(), buf()],
            partial: Default::default(),
            barrier: SpinBarrier::new(parties),
        }
    }
    fn put(&self, par: usize, i: usize, v: f64) {
        self.k[par][i].store(v.to_bits(), Ordering::Relaxed);
    }
    fn get(&self, par: usize, i: usize) -> f64 {
        f64::from_bits(self.k[par][i].load(Ordering::Relaxed))
    }
    fn put_partial(&self, par: usize, tid: usize, v: f64) {
        self.partial[par][tid].store(v.to_bits(), Ordering::Relaxed);
    }
    /// The sum of both parts (the part of a thread that is not there is 0).
    fn partials(&self, par: usize) -> f64 {
        let get = |t: usize| f64::from_bits(self.partial[par][t].load(Ordering::Relaxed));
        get(0) + get(1)
    }
}

/// A barrier for two threads that spins (a step of the recursion takes microseconds, a parked
/// thread's wake-up about as long), yielding after a while in case the machine is oversubscribed.
/// With one party it is a no-op. Its acquire/release pair orders the exchange's relaxed stores.
struct SpinBarrier {
    parties: usize,
    arrived: AtomicUsize,
    generation: AtomicUsize,
}

impl SpinBarrier {
    fn new(parties: usize) -> Self {
        SpinBarrier {
            parties,
            arrived: AtomicUsize::new(0),
            generation: AtomicUsize::new(0),
        }
    }
    fn wait(&self) {
        if self.parties == 1 {
            return;
        }
        let generation = self.generation.load(Ordering::Acquire);
        if self.arrived.fetch_add(1, Ordering::AcqRel) + 1 == self.parties {
            self.arrived.store(0, Ordering::Relaxed);
            self.generation.fetch_add(1, Ordering::Release);
        } else {
            let mut spins = 0u32;
            while self.generation.load(Ordering::Acquire) == generation {
                spins += 1;
                if spins < 4096 {
                    std::hint::spin_loop();
                } else {
                    std::thread::yield_now();
                }
            }
        }
    }
}

/// a·b in four interleaved sums (so the compiler can use SIMD lanes).
#[inline(always)]
fn dotp(a: &[f64], b: &[f64]) -> f64 {
    super::dotp(a, b)
}
