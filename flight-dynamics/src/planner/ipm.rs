//! A structured primal–dual interior-point method for the canonical LP.
//!
//! The canonical LP (see the module docs of `planner`) is rewritten, in the scaled units of
//! `solve`, as a bounded-variable LP  min c·x  s.t.  A x = b,  lo ≤ x ≤ hi  with
//! - u_{p,s} ∈ [u_min, u_upper(p,s)], cost h_s; with per-satellite k3 scales s_p the variable is
//!   v_{p,s} = s_p u_{p,s} ∈ [s_p u_min, s_p u_upper(p,s)], cost h_s / s_p, so the rows keep
//!   v_p − v_1 and nothing below depends on the scales;
//! - Δa_{j,k}, k = 1..N−2 (Δa_{j,N−1} = 0 is substituted), within the bounds of `solver_program`;
//! - Δθ_{j,k} − Δθ*_j = p_{j,k} − q_{j,k}, p, q ≥ 0, cost w_θ h_{k−1} each (the |·| split, so
//!   every variable has a finite lower bound and the normal matrix exists); p and q are bounded
//!   above by the reach of Δθ (the Δθ bounds of `solver_program`), and a side the target is out
//!   of reach of is fixed at 0;
//! - two dynamics rows per member j and step s.
//!
//! Mehrotra's predictor–corrector with two Gondzio centrality correctors solves the Newton systems
//! through the normal equations A D Aᵀ Δy = r. Ordered time-major (the 2m rows of step s
//! together), A D Aᵀ is block tridiagonal: the diagonal block of step s is block-diagonal over
//! members plus the rank-one term of the chief's u_{0,s}, and the coupling between steps s and
//! s+1 is 2×2 block-diagonal over members. A block-tridiagonal Cholesky factorization (dense
//! blocks of size 2m) solves it in O(N (2m)³) flops and O(N (2m)²) memory; the factor is
//! regularized as clarabel's KKT factor is, and iterative refinement against the exact operator
//! (A and Aᵀ applied by structure) makes each step exact to the primal tolerance.
//!
//! That costs little for a few members (2 × 1500 in ~11 iterations), but the dense blocks grow as
//! m³; from `CHAIN_FROM_MEMBERS` members the normal equations are solved instead member by member
//! with the chief's control eliminated last (`chain`: O(N m²) flops, O(N m) memory), which is
//! exact in arithmetic but amplifies rounding where a member's own rows are nearly free; the
//! refinement of each direction is therefore by conjugate gradients preconditioned with the
//! factor, not plain iterative refinement.

// Index loops over several parallel arrays read better than zipped iterators here.
#![allow(clippy::needless_range_loop)]

use std::time::Instant;

/// The LP in the structured form, scaled.
#[derive(Debug, Clone)]
pub(super) struct StructuredLp {
    /// Satellites n (chief included).
    pub n: usize,
    /// Steps S = N − 1.
    pub steps: usize,
    /// Per step: coefficient of Δa_s in the Δθ row (scaled k1 h), of Δu in the Δθ row (scaled
    /// ½ k1 k3 h²) and of Δu in the Δa row (scaled k3 h).
    pub c1: Vec<f64>,
    pub cth: Vec<f64>,
    pub c3: Vec<f64>,
    /// Cost, lower and upper bounds of every variable (upper may be +∞).
    pub cost: Vec<f64>,
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
    /// Right-hand side, rows time-major: row (j, s, e) = s·2m + 2j + e, e = 0 Δθ, 1 Δa.
    pub b: Vec<f64>,
    /// Primal starting point: u mid-range, so Δu = 0 (with k3 scales v mid-range, Δv near 0),
    /// Δa held at its initial value and p − q = Δθ_0 − Δθ* (nearly primal feasible), each p, q
    /// one unit off its bound.
    pub x0: Vec<f64>,
}

/// Where the variables and rows of a structured LP of n satellites and S steps live.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Dims {
    /// Satellites n (chief included).
    pub n: usize,
    /// Steps S.
    pub steps: usize,
}

impl Dims {
    fn m(self) -> usize {
        self.n - 1
    }
    /// Index of u_{p,s}.
    pub fn iu(self, p: usize, s: usize) -> usize {
        p * self.steps + s
    }
    /// Index of Δa_{j,k}, 1 ≤ k ≤ S − 1.
    pub fn ia(self, j: usize, k: usize) -> usize {
        self.n * self.steps + j * (self.steps - 1) + (k - 1)
    }
    /// Index of p_{j,k}, 1 ≤ k ≤ S; q_{j,k} follows all p.
    pub fn ip(self, j: usize, k: usize) -> usize {
        self.n * self.steps + self.m() * (self.steps - 1) + j * self.steps + (k - 1)
    }
    pub fn iq(self, j: usize, k: usize) -> usize {
        self.ip(j, k) + self.m() * self.steps
    }
    pub fn n_vars(self) -> usize {
        self.n * self.steps + self.m() * (self.steps - 1) + 2 * self.m() * self.steps
    }
    pub fn n_rows(self) -> usize {
        2 * self.m() * self.steps
    }
    fn row(self, j: usize, s: usize, e: usize) -> usize {
        s * 2 * self.m() + 2 * j + e
    }
}

impl StructuredLp {
    pub fn dims(&self) -> Dims {
        Dims {
            n: self.n,
            steps: self.steps,
        }
    }
    fn m(&self) -> usize {
        self.n - 1
    }
    pub fn iu(&self, p: usize, s: usize) -> usize {
        self.dims().iu(p, s)
    }
    pub fn ia(&self, j: usize, k: usize) -> usize {
        self.dims().ia(j, k)
    }
    pub fn ip(&self, j: usize, k: usize) -> usize {
        self.dims().ip(j, k)
    }
    pub fn iq(&self, j: usize, k: usize) -> usize {
        self.dims().iq(j, k)
    }
    pub fn n_vars(&self) -> usize {
        self.dims().n_vars()
    }
    pub fn n_rows(&self) -> usize {
        self.dims().n_rows()
    }
    fn row(&self, j: usize, s: usize, e: usize) -> usize {
        self.dims().row(j, s, e)
    }

    /// y = A x. Member by member over contiguous slices of x (u, Δa, p, q of a member are each
    /// contiguous in time); every row is the same expression, in the same order, as the
    /// definition of A (so A x is the same to the last bit however the loops run).
    fn apply(&self, x: &[f64], y: &mut [f64]) {
        let (m, ns) = (self.m(), self.steps);
        let d = self.dims();
        let nb = 2 * m;
        let (c1, cth, c3) = (&self.c1[..ns], &self.cth[..ns], &self.c3[..ns]);
        let u0 = &x[..ns];
        for j in 0..m {
            let uj = &x[d.iu(j + 1, 0)..][..ns];
            let pj = &x[d.ip(j, 1)..][..ns];
            let qj = &x[d.iq(j, 1)..][..ns];
            // Δa_{j,k} at index k − 1, k = 1..S − 1.
            let aj = &x[self.n * ns + j * (ns - 1)..][..ns - 1];
            for s in 0..ns {
                let du = uj[s] - u0[s];
                let mut th = pj[s] - qj[s] - cth[s] * du;
                let mut a = -c3[s] * du;
                if s >= 1 {
                    th -= pj[s - 1] - qj[s - 1] + c1[s] * aj[s - 1];
                    a -= aj[s - 1];
                }
                if s + 1 < ns {
                    a += aj[s];
                }
                let row = &mut y[s * nb + 2 * j..][..2];
                row[0] = th;
                row[1] = a;
            }
        }
    }

    /// x = Aᵀ y. Each entry of x written once, as the sum of its column's terms in the order of
    /// the rows (time), as accumulating row by row into zeros would give it.
    fn apply_t(&self, y: &[f64], x: &mut [f64]) {
        let (m, ns) = (self.m(), self.steps);
        let nb = 2 * m;
        let (c1, cth, c3) = (&self.c1[..ns], &self.cth[..ns], &self.c3[..ns]);
        let (ux, rest) = x[..self.n_vars()].split_at_mut(self.n * ns);
        let (ax, rest) = rest.split_at_mut(m * (ns - 1));
        let (px, qx) = rest.split_at_mut(m * ns);
        let y = &y[..ns * nb];
        // Controls: member j's u_{j+1,s} takes −g, the chief's the sum of every member's g.
        {
            let (u0, rest) = ux.split_at_mut(ns);
            for (s, ys) in y.chunks_exact(nb).enumerate() {
                let mut acc = 0.0;
                for j in 0..m {
                    let g = cth[s] * ys[2 * j] + c3[s] * ys[2 * j + 1];
                    rest[j * ns + s] = 0.0 - g;
                    acc += g;
                }
                u0[s] = 0.0 + acc;
            }
        }
        let last = &y[(ns - 1) * nb..];
        for j in 0..m {
            let (t, e) = (2 * j, 2 * j + 1);
            let pj = &mut px[j * ns..][..ns];
            let qj = &mut qx[j * ns..][..ns];
            let aj = &mut ax[j * (ns - 1)..][..ns - 1];
            // p_{j,k}, q_{j,k} at index k − 1: +yt, −yt from row s = k − 1 and −yt, +yt from
            // row s = k; Δa_{j,k}: +ya from row k − 1, −(c1 yt + ya) from row k.
            let rows = y.chunks_exact(nb).zip(y[nb..].chunks_exact(nb));
            for ((((r0, r1), p), q), (a, c)) in rows
                .zip(pj.iter_mut())
                .zip(qj.iter_mut())
                .zip(aj.iter_mut().zip(&c1[1..]))
            {
                *p = (0.0 + r0[t]) - r1[t];
                *q = (0.0 - r0[t]) + r1[t];
                *a = (0.0 + r0[e]) - (c * r1[t] + r1[e]);
            }
            pj[ns - 1] = 0.0 + last[t];
            qj[ns - 1] = 0.0 - last[t];
        }
    }
}

mod chain;

/// A factor of A D Aᵀ: block-tridiagonal in time (few members), or by member chains and the
/// chief's Riccati recursion (`chain`).
#[derive(Debug)]
enum Factor {
    Block(BlockFactor),
    Chain(Box<chain::ChainFactor>),
}

/// Members from which the chain factor is used. Measured on 1500-orbit fleets (whole solves,
/// medians of 3): 2 members block 57 ms / chain 115 ms, 4: 116 / 201 ms, 6: 370 / 255 ms, 9: 537 /
/// 321 ms, 19: 5.2 / 1.7 s. The block factor's small blocks have size-specialized code up to 5.
const CHAIN_FROM_MEMBERS: usize = 6;

impl Factor {
    fn new(lp: &StructuredLp) -> Self {
        let nb = 2 * lp.m();
        if lp.m() >= CHAIN_FROM_MEMBERS {
            Factor::Chain(Box::new(chain::ChainFactor::new(lp)))
        } else {
            Factor::Block(BlockFactor {
                nb,
                l: vec![0.0; lp.steps * nb * nb],
                f: vec![0.0; lp.steps.saturating_sub(1) * nb * nb],
                dinv: vec![0.0; lp.steps * nb],
            })
        }
    }
}

/// The block-tridiagonal Cholesky factor of A D Aᵀ.
#[derive(Debug)]
struct BlockFactor {
    nb: usize,
    /// L_s, row-major lower triangles, nb² each.
    l: Vec<f64>,
    /// F_s = L_s⁻¹ E_s column-major, nb² each (S − 1 of them).
    f: Vec<f64>,
    /// 1 / the diagonal of each L_s, nb each: the solves multiply by it. Their sweeps are one
    /// chain of dependent operations from the first step to the last and back, in which a
    /// division costs several times a multiplication's latency (§V-A: ~50 solves of 2 × 1500
    /// steps per plan).
    dinv: Vec<f64>,
}

// Regularization, as clarabel's (static 1e-8, dynamic pivots below 1e-13 of their size raised
// to 2e-7). Near the optimum this LP is degenerate (Δθ = Δθ* exactly on a settled tail, p = q = 0
// with zero reduced costs) and A D Aᵀ loses rank to rounding: without it pivots cancel to noise
// and the steps stall at a gap of ~1e-9. The regularized factor is only a preconditioner:
// iterative refinement against the unregularized system (`newton`) restores the Newton step.
// Tried on the paper's §V-A case and the 4 × 1400 and 4 × 5000 cases: δ = 1e-6 slows the 5000-orbit
// case (it swamps the Δu coefficients of the Δθ rows, ~1e-7), 1e-10 and below break down.

/// Added to the diagonal of A D Aᵀ (scaled units) before it is factored.
const DUAL_REGULARIZATION: f64 = 1e-8;
/// Added to the barrier Hessian of every variable, so no D exceeds 1e8.
const PRIMAL_REGULARIZATION: f64 = 1e-8;
/// A pivot that cancels to below 1e-13 of its diagonal is replaced by this.
const DYNAMIC_PIVOT: f64 = 2e-7;
/// Most conjugate-gradient refinement steps per Newton direction.
const REFINEMENT_STEPS: usize = 10;
/// Gondzio centrality correctors per iteration (2: 146 → 86 iterations on 4 × 5000).
const CENTRALITY_CORRECTORS: usize = 2;
/// A centrality corrector is kept if it lengthens the shorter step by at least this factor.
const GONDZIO_GAIN: f64 = 1.01;
/// Below this fraction of the first μ, primal and dual take the same step (the shorter). In the
/// end game of a long horizon the dual step is cut to a few percent again and again by the
/// bound duals of a member's Δθ near where it settles (the node where its Δθ crosses the
/// target), while the primal step runs on; equal steps keep the complementarity products
/// moving together. Measured (iterations, §V-A / scenario 1 / scenario 2): separate steps
/// throughout 11 / 21 / 78; equal below 1e-2 12 / 21 / 53, 1e-3 12 / 20 / 54, 1e-4 12 / 21 /
/// 55, 1e-5 12 / 21 / 55; equal throughout 14 / 23 / 56.
const EQUAL_STEPS_BELOW_MU: f64 = 1e-3;
/// Which iterate to keep for a warm start: the first with μ below this fraction of the first μ.
const KEEP_MU_FRACTION: f64 = 1e-6;
/// A warm start's x is kept this fraction of its range inside its bounds.
const WARM_MARGIN: f64 = 1e-3;
/// An iterate within this multiple of the tolerance is kept, and returned as "almost_solved" if
/// the iterations stop short of the tolerance. Near a degenerate optimum the measured gap can stall
/// just above 1e-10: it includes the primal residual times |y|, which grows as μ → 0 (seen on a
/// 7-member fleet: gap 1.03e-10 at μ = 2e-16, then a breakdown). 1e-8 relative is still far inside
/// the planner's 1e-6 acceptance against clarabel, whose own reduced tolerance is 5e-5.
const ALMOST_FACTOR: f64 = 100.0;
/// Variables screened together for the step lengths (`solve`'s `steps`).
const STEP_BLOCK: usize = 64;
/// Iterations without halving the largest relative residual before giving up.
const STALL_ITERATIONS: u32 = 30;

/// a·b over the shorter length, in four interleaved sums (so the compiler can use SIMD lanes).
#[inline(always)]
fn dotp(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f64; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (x, y) in ra.iter().zip(rb) {
        s += x * y;
    }
    s
}

/// Dense in-place Cholesky of a row-major nb×nb symmetric matrix (lower triangle used). A pivot
/// that has lost all but 1e-13 of its size to cancellation is replaced by `DYNAMIC_PIVOT`
/// (clarabel's dynamic regularization).
#[inline(always)]
fn cholesky(a: &mut [f64], nb: usize) {
    for i in 0..nb {
        let orig = a[i * nb + i];
        let row = &a[i * nb..i * nb + i];
        let d = orig - dotp(row, row);
        let d = if d > 1e-13 * orig.abs().max(f64::MIN_POSITIVE) {
            d.sqrt()
        } else {
            DYNAMIC_PIVOT.sqrt()
        };
        a[i * nb + i] = d;
        for r in i + 1..nb {
            let mut v = a[r * nb + i];
            let (ri, ii) = (&a[r * nb..r * nb + i], &a[i * nb..i * nb + i]);
            v -= dotp(ri, ii);
            a[r * nb + i] = v / d;
        }
    }
}

/// x ← L⁻¹ x, with x nonzero from `start` on.
#[inline(always)]
fn forward(l: &[f64], nb: usize, x: &mut [f64], start: usize) {
    for i in start..nb {
        let row = &l[i * nb..i * nb + i];
        let s = dotp(&row[start..], &x[start..i]);
        x[i] = (x[i] - s) / l[i * nb + i];
    }
}

/// The largest block `solve_nb` works on in local arrays (the block factor's are at most 10).
const LOCAL_BLOCK: usize = 10;

/// Calls `$lp.$f::<NB>(args)` with NB the block size when small blocks have code specialized to
/// their size (unrolled loops, no bounds checks), NB = 0 (any size) otherwise.
macro_rules! by_block_size {
    ($nb:expr, $lp:ident . $f:ident ( $($arg:expr),* )) => {
        match $nb {
            2 => $lp.$f::<2>($($arg),*),
            4 => $lp.$f::<4>($($arg),*),
            6 => $lp.$f::<6>($($arg),*),
            8 => $lp.$f::<8>($($arg),*),
            10 => $lp.$f::<10>($($arg),*),
            _ => $lp.$f::<0>($($arg),*),
        }
    };
}

impl StructuredLp {
    /// Factor A diag(d) Aᵀ (+ δ I).
    fn factor(&self, d: &[f64], fac: &mut Factor) {
        match fac {
            Factor::Block(fac) if fac.nb == 2 => self.factor_2(d, fac),
            Factor::Block(fac) => by_block_size!(fac.nb, self.factor_nb(d, fac)),
            Factor::Chain(fac) => fac.factor(self, d),
        }
    }

    /// `factor` for one member (blocks of 2 rows): `factor_nb::<2>` written out, each entry the
    /// same expression in the same order (so the same to the last bit; `dotp` of two terms is
    /// (0 + a₀b₀) + a₁b₁, of none 0), with the previous step's F kept in registers.
    fn factor_2(&self, d: &[f64], fac: &mut BlockFactor) {
        let ns = self.steps;
        let dm = self.dims();
        let (u0, u1) = (&d[dm.iu(0, 0)..][..ns], &d[dm.iu(1, 0)..][..ns]);
        // Δa, p, q of node k at index k − 1.
        let da = &d[dm.ia(0, 1)..][..ns - 1];
        let (dp, dq) = (&d[dm.ip(0, 1)..][..ns], &d[dm.iq(0, 1)..][..ns]);
        let (c1, cth, c3) = (&self.c1[..ns], &self.cth[..ns], &self.c3[..ns]);
        let pivot = |orig: f64, d: f64| {
            if d > 1e-13 * orig.abs().max(f64::MIN_POSITIVE) {
                d.sqrt()
            } else {
                DYNAMIC_PIVOT.sqrt()
            }
        };
        let mut fp = [0.0f64; 4];
        for (s, ls) in fac.l.chunks_exact_mut(4).enumerate().take(ns) {
            let (ct, c3s) = (cth[s], c3[s]);
            let (d0, du) = (u0[s], u1[s]);
            let mut b00 = d0 * ct * ct;
            let mut b10 = d0 * c3s * ct;
            let mut b11 = d0 * c3s * c3s;
            b00 += du * ct * ct;
            b10 += du * ct * c3s;
            b11 += du * c3s * c3s;
            b00 += dp[s] + dq[s];
            if s + 1 < ns {
                b11 += da[s];
            }
            if s >= 1 {
                let (c, das) = (c1[s], da[s - 1]);
                b00 += dp[s - 1] + dq[s - 1] + c * c * das;
                b10 += c * das;
                b11 += das;
                b00 -= (0.0 + fp[0] * fp[0]) + fp[1] * fp[1];
                b10 -= (0.0 + fp[2] * fp[0]) + fp[3] * fp[1];
                b11 -= (0.0 + fp[2] * fp[2]) + fp[3] * fp[3];
            }
            b00 += DUAL_REGULARIZATION;
            b11 += DUAL_REGULARIZATION;
            let l00 = pivot(b00, b00);
            let l10 = b10 / l00;
            let l11 = pivot(b11, b11 - (0.0 + l10 * l10));
            ls.copy_from_slice(&[l00, 0.0, l10, l11]);
            fac.dinv[2 * s..2 * s + 2].copy_from_slice(&[1.0 / l00, 1.0 / l11]);
            if s + 1 < ns {
                let (c, dak) = (c1[s + 1], da[s]);
                let (e0, e1, e2) = (-(dp[s] + dq[s]), -c * dak, -dak);
                let f0 = e0 / l00;
                fp = [f0, (e1 - (0.0 + l10 * f0)) / l11, 0.0, e2 / l11];
                fac.f[4 * s..4 * s + 4].copy_from_slice(&fp);
            }
        }
    }

    /// `factor` for blocks of NB rows (0: any, from `fac`).
    #[inline(always)]
    fn factor_nb<const NB: usize>(&self, d: &[f64], fac: &mut BlockFactor) {
        let (m, ns) = (self.m(), self.steps);
        let nb = if NB == 0 { fac.nb } else { NB };
        let sq = nb * nb;
        let mut sigma = vec![0.0; sq];
        let mut e = vec![[0.0f64; 3]; m]; // per member (θθ, aθ, aa) of E_s
        for s in 0..ns {
            // Diagonal block of step s.
            let (cth, c3) = (self.cth[s], self.c3[s]);
            let d0 = d[self.iu(0, s)];
            let blk = &mut sigma;
            // Start from the chief's rank-one term, then subtract FᵀF of the previous step.
            for r in 0..nb {
                let gr = if r % 2 == 0 { cth } else { c3 };
                for c in 0..=r {
                    let gc = if c % 2 == 0 { cth } else { c3 };
                    blk[r * nb + c] = d0 * gr * gc;
                }
            }
            for j in 0..m {
                let (t, a) = (2 * j, 2 * j + 1);
                let du = d[self.iu(j + 1, s)];
                blk[t * nb + t] += du * cth * cth;
                blk[a * nb + t] += du * cth * c3;
                blk[a * nb + a] += du * c3 * c3;
                // p, q of node s + 1 (row (j, s, θ), coefficient +1).
                let k = s + 1;
                blk[t * nb + t] += d[self.ip(j, k)] + d[self.iq(j, k)];
                // a of node s + 1 (row (j, s, a), coefficient +1).
                if k < ns {
                    blk[a * nb + a] += d[self.ia(j, k)];
                }
                if s >= 1 {
                    // p, q of node s (row (j, s, θ), −1) and a of node s (θ: −c1, a: −1).
                    let c1 = self.c1[s];
                    let da = d[self.ia(j, s)];
                    blk[t * nb + t] += d[self.ip(j, s)] + d[self.iq(j, s)] + c1 * c1 * da;
                    blk[a * nb + t] += c1 * da;
                    blk[a * nb + a] += da;
                }
            }
            if s >= 1 {
                let f = &fac.f[(s - 1) * sq..s * sq];
                for r in 0..nb {
                    let fr = &f[r * nb..(r + 1) * nb];
                    // Column r of F is nonzero from row 2⌊r/2⌋ on.
                    for c in 0..=r {
                        let fc = &f[c * nb..(c + 1) * nb];
                        let st = 2 * (r / 2);
                        let v = dotp(&fr[st..], &fc[st..]);
                        blk[r * nb + c] -= v;
                    }
                }
            }
            for i in 0..nb {
                blk[i * nb + i] += DUAL_REGULARIZATION;
            }
            cholesky(blk, nb);
            fac.l[s * sq..(s + 1) * sq].copy_from_slice(blk);
            for i in 0..nb {
                fac.dinv[s * nb + i] = 1.0 / blk[i * nb + i];
            }
            if s + 1 < ns {
                // E_s: rows step s, columns step s + 1, per member
                // θ_s·θ_{s+1}: −(d_p + d_q) of node s + 1; a_s·θ_{s+1}: −c1 d_a; a_s·a_{s+1}: −d_a.
                let k = s + 1;
                let c1 = self.c1[k];
                for (j, ej) in e.iter_mut().enumerate() {
                    let da = d[self.ia(j, k)];
                    *ej = [-(d[self.ip(j, k)] + d[self.iq(j, k)]), -c1 * da, -da];
                }
                let l = &fac.l[s * sq..(s + 1) * sq];
                let f = &mut fac.f[s * sq..(s + 1) * sq];
                for (j, ej) in e.iter().enumerate() {
                    let (t, a) = (2 * j, 2 * j + 1);
                    // Column θ_{j,s+1}: entries at rows t (θθ) and a (aθ).
                    let col = &mut f[t * nb..(t + 1) * nb];
                    col.iter_mut().for_each(|v| *v = 0.0);
                    col[t] = ej[0];
                    col[a] = ej[1];
                    forward(l, nb, col, t);
                    // Column a_{j,s+1}: entry at row a.
                    let col = &mut f[a * nb..(a + 1) * nb];
                    col.iter_mut().for_each(|v| *v = 0.0);
                    col[a] = ej[2];
                    forward(l, nb, col, a);
                }
            }
        }
    }

    /// Solve A D Aᵀ y = r with the factor, in place.
    fn solve_factored(&self, fac: &Factor, r: &mut [f64]) {
        match fac {
            Factor::Block(fac) if fac.nb == 2 => Self::solve_2(fac, &mut r[..2 * self.steps]),
            Factor::Block(fac) => by_block_size!(fac.nb, self.solve_nb(fac, r)),
            Factor::Chain(fac) => fac.solve(self, r),
        }
    }

    /// `solve_factored` for one member (blocks of 2 rows): `solve_nb::<2>` written out, with the
    /// previous step's values kept in registers.
    fn solve_2(fac: &BlockFactor, r: &mut [f64]) {
        let (l, f) = (&fac.l[..], &fac.f[..]);
        let mut prev = (0.0, 0.0);
        let lsd = l.chunks_exact(4).zip(fac.dinv.chunks_exact(2));
        for (s, (rs, (ls, di))) in r.chunks_exact_mut(2).zip(lsd).enumerate() {
            let (mut x0, mut x1) = (rs[0], rs[1]);
            if s >= 1 {
                let fs = &f[4 * (s - 1)..4 * s];
                let (z0, z1) = prev;
                x0 -= (0.0 + fs[0] * z0) + fs[1] * z1;
                x1 -= (0.0 + fs[2] * z0) + fs[3] * z1;
            }
            x0 *= di[0];
            x1 = (x1 - ls[2] * x0) * di[1];
            (rs[0], rs[1]) = (x0, x1);
            prev = (x0, x1);
        }
        let ns = r.len() / 2;
        let mut next = (0.0, 0.0);
        let lsd = l.chunks_exact(4).zip(fac.dinv.chunks_exact(2));
        for (s, (rs, (ls, di))) in r.chunks_exact_mut(2).zip(lsd).enumerate().rev() {
            let (mut x0, mut x1) = (rs[0], rs[1]);
            if s + 1 < ns {
                let fs = &f[4 * s..4 * s + 4];
                let (y0, y1) = next;
                x0 -= fs[0] * y0;
                x1 -= fs[1] * y0;
                x0 -= fs[2] * y1;
                x1 -= fs[3] * y1;
            }
            x1 *= di[1];
            x0 -= ls[2] * x1;
            x0 *= di[0];
            (rs[0], rs[1]) = (x0, x1);
            next = (x0, x1);
        }
    }

    /// `solve_factored` for blocks of NB rows (0: any). Each step's block is worked on in a local
    /// array and its neighbour's kept in another (as `solve_2` keeps them in registers): the
    /// sweeps are one chain of dependent operations, and a store to `r` read back by the next
    /// operation had put a store-to-load round trip on it at every entry.
    #[inline(always)]
    fn solve_nb<const NB: usize>(&self, fac: &BlockFactor, r: &mut [f64]) {
        let ns = self.steps;
        let nb = if NB == 0 { fac.nb } else { NB };
        if nb > LOCAL_BLOCK {
            return self.solve_nb_in_place::<NB>(fac, r);
        }
        let sq = nb * nb;
        let mut near = [0.0f64; LOCAL_BLOCK];
        for s in 0..ns {
            let mut x = [0.0f64; LOCAL_BLOCK];
            x[..nb].copy_from_slice(&r[s * nb..(s + 1) * nb]);
            if s >= 1 {
                let f = &fac.f[(s - 1) * sq..s * sq];
                for c in 0..nb {
                    let fc = &f[c * nb..(c + 1) * nb];
                    let st = 2 * (c / 2);
                    x[c] -= dotp(&fc[st..], &near[st..nb]);
                }
            }
            let (l, di) = (&fac.l[s * sq..(s + 1) * sq], &fac.dinv[s * nb..(s + 1) * nb]);
            for i in 0..nb {
                let t = dotp(&l[i * nb..i * nb + i], &x[..i]);
                x[i] = (x[i] - t) * di[i];
            }
            r[s * nb..(s + 1) * nb].copy_from_slice(&x[..nb]);
            near = x;
        }
        for s in (0..ns).rev() {
            let mut x = [0.0f64; LOCAL_BLOCK];
            x[..nb].copy_from_slice(&r[s * nb..(s + 1) * nb]);
            if s + 1 < ns {
                let f = &fac.f[s * sq..(s + 1) * sq];
                for c in 0..nb {
                    let yc = near[c];
                    let fc = &f[c * nb..(c + 1) * nb];
                    let st = 2 * (c / 2);
                    for (zr, fr) in x[st..nb].iter_mut().zip(&fc[st..]) {
                        *zr -= fr * yc;
                    }
                }
            }
            let (l, di) = (&fac.l[s * sq..(s + 1) * sq], &fac.dinv[s * nb..(s + 1) * nb]);
            for i in (0..nb).rev() {
                let xi = x[i] * di[i];
                x[i] = xi;
                for k in 0..i {
                    x[k] -= l[i * nb + k] * xi;
                }
            }
            r[s * nb..(s + 1) * nb].copy_from_slice(&x[..nb]);
            near = x;
        }
    }

    /// `solve_nb` in place in `r`, for blocks larger than `LOCAL_BLOCK`.
    fn solve_nb_in_place<const NB: usize>(&self, fac: &BlockFactor, r: &mut [f64]) {
        let ns = self.steps;
        let nb = if NB == 0 { fac.nb } else { NB };
        let sq = nb * nb;
        for s in 0..ns {
            if s >= 1 {
                let (prev, cur) = r.split_at_mut(s * nb);
                let z = &prev[(s - 1) * nb..];
                let f = &fac.f[(s - 1) * sq..s * sq];
                for (c, rc) in cur[..nb].iter_mut().enumerate() {
                    let fc = &f[c * nb..(c + 1) * nb];
                    let st = 2 * (c / 2);
                    *rc -= dotp(&fc[st..], &z[st..]);
                }
            }
            let (l, di) = (&fac.l[s * sq..(s + 1) * sq], &fac.dinv[s * nb..(s + 1) * nb]);
            let x = &mut r[s * nb..(s + 1) * nb];
            for i in 0..nb {
                let t = dotp(&l[i * nb..i * nb + i], &x[..i]);
                x[i] = (x[i] - t) * di[i];
            }
        }
        for s in (0..ns).rev() {
            if s + 1 < ns {
                let (cur, next) = r.split_at_mut((s + 1) * nb);
                let y = &next[..nb];
                let f = &fac.f[s * sq..(s + 1) * sq];
                let zc = &mut cur[s * nb..];
                for (c, yc) in y.iter().enumerate() {
                    let fc = &f[c * nb..(c + 1) * nb];
                    let st = 2 * (c / 2);
                    for (zr, fr) in zc[st..].iter_mut().zip(&fc[st..]) {
                        *zr -= fr * yc;
                    }
                }
            }
            let (l, di) = (&fac.l[s * sq..(s + 1) * sq], &fac.dinv[s * nb..(s + 1) * nb]);
            let x = &mut r[s * nb..(s + 1) * nb];
            for i in (0..nb).rev() {
                let xi = x[i] * di[i];
                x[i] = xi;
                for k in 0..i {
                    x[k] -= l[i * nb + k] * xi;
                }
            }
        }
    }
}

/// A primal–dual point of a structured LP (scaled units, cost normalised as `solve` does).
#[derive(Debug, Clone)]
pub(super) struct Iterate {
    pub dims: Dims,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
    pub w: Vec<f64>,
    /// Its average complementarity.
    pub mu: f64,
}

impl Iterate {
    /// This point moved onto `lp`, whose step s starts where this point's step `step_of(s)`
    /// runs and whose node k stands where this point's node `node_of(k)` does (the caller maps
    /// by time: the previous plan shifted by the elapsed orbits). `None` if the satellites differ
    /// or either LP is too short to map.
    pub fn mapped(
        &self,
        lp: &StructuredLp,
        step_of: impl Fn(usize) -> usize,
        node_of: impl Fn(usize) -> usize,
    ) -> Option<Self> {
        let (old, new) = (self.dims, lp.dims());
        if old.n != new.n || old.steps < 2 || new.steps < 2 {
            return None;
        }
        let (nv, nr) = (new.n_vars(), new.n_rows());
        let mut out = Self {
            dims: new,
            x: vec![0.0; nv],
            y: vec![0.0; nr],
            z: vec![0.0; nv],
            w: vec![0.0; nv],
            mu: self.mu,
        };
        let mut copy = |to: usize, from: usize| {
            out.x[to] = self.x[from];
            out.z[to] = self.z[from];
            out.w[to] = self.w[from];
        };
        for s in 0..new.steps {
            let so = step_of(s).min(old.steps - 1);
            for p in 0..new.n {
                copy(new.iu(p, s), old.iu(p, so));
            }
            for j in 0..new.m() {
                for e in 0..2 {
                    out.y[new.row(j, s, e)] = self.y[old.row(j, so, e)];
                }
            }
        }
        for j in 0..new.m() {
            for k in 1..=new.steps {
                let ko = node_of(k).clamp(1, old.steps);
                copy(new.ip(j, k), old.ip(j, ko));
                copy(new.iq(j, k), old.iq(j, ko));
                if k < new.steps {
                    copy(new.ia(j, k), old.ia(j, ko.min(old.steps - 1)));
                }
            }
        }
        Some(out)
    }
}

/// Result of the interior-point method.
#[derive(Debug)]
pub(super) struct IpmResult {
    /// "solved"; "almost_solved" when it stopped short of `tol` (for a reason below) after an
    /// iterate within `ALMOST_FACTOR`·tol, which it returns; or why it stopped
    /// ("max_iterations", "max_time", "insufficient_progress", "numerical_error").
    pub status: &'static str,
    pub iterations: u32,
    /// Primal solution in scaled units.
    pub x: Vec<f64>,
    pub solve_time_s: f64,
    /// The iterate at which μ first fell to `KEEP_MU_FRACTION` of its start (else the last): the
    /// warm start of the next re-plan. A nearly optimal point sits on its bounds and makes a
    /// poor start for a changed problem; one this far from them is still central.
    /// `None` unless asked for.
    pub kept: Option<Iterate>,
}

fn inf_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Shadows each named slice (`mut` ones mutably) by its first `n` entries, so that the loops
/// over `0..n` that follow index them without bounds checks.
macro_rules! fit {
    ($n:expr; $($a:ident),* $(; $(mut $b:ident),+)?) => {
        $(let $a = &$a[..$n];)*
        $($(let $b = &mut $b[..$n];)+)?
    };
}

/// Mehrotra predictor–corrector on `lp`.
pub(super) fn solve(
    lp: &StructuredLp,
    tol: f64,
    max_iter: u32,
    time_limit_s: f64,
    verbose: bool,
    warm: Option<&Iterate>,
    keep: bool,
) -> IpmResult {
    let t0 = Instant::now();
    let nv = lp.n_vars();
    let nr = lp.n_rows();
    let mut fac = Factor::new(lp);
    // Cost normalised to max |c| = 1 (the solution does not change).
    let cs = inf_norm(&lp.cost).max(1e-300);
    let c: Vec<f64> = lp.cost.iter().map(|v| v / cs).collect();
    let c = &c[..];
    // A variable whose bounds coincide (a u cap at u_min) stays at its bound: no barrier, no
    // step, its reduced cost enters the dual objective.
    #[allow(clippy::float_cmp)]
    let fixed: Vec<bool> = lp.lo.iter().zip(&lp.hi).map(|(l, h)| l == h).collect();
    let has_hi: Vec<bool> = (0..nv).map(|i| lp.hi[i].is_finite() && !fixed[i]).collect();
    let n_compl = (nv - fixed.iter().filter(|f| **f).count() + has_hi.iter().filter(|h| **h).count()).max(1);

    // Starting point: the structured primal start; y = 0 and bound duals that satisfy the dual
    // equations exactly, z − w = c, each at least zeta.
    let mut x = lp.x0.clone();
    let zeta = 0.1;
    let eta = 0.995;
    let mut y = vec![0.0; nr];
    let mut z = vec![0.0; nv];
    let mut w = vec![0.0; nv];
    for i in 0..nv {
        if fixed[i] {
            continue;
        }
        if has_hi[i] {
            let far = (lp.hi[i] - x[i]).max(1.0);
            w[i] = (-c[i]).max(0.0) + zeta / far;
            z[i] = c[i] + w[i];
            if z[i] < zeta {
                z[i] = zeta;
            }
        } else {
            z[i] = c[i].max(zeta);
        }
    }

    // A warm start: the kept point of the previous solve, mapped onto this LP by the caller, moved
    // strictly inside this LP's bounds and given complementarity products of at least its μ.
    if let Some(warm) = warm.filter(|w| w.dims == lp.dims()) {
        x.copy_from_slice(&warm.x);
        y.copy_from_slice(&warm.y);
        let floor = warm.mu.max(1e-12);
        for i in 0..nv {
            if fixed[i] {
                // Never moved from its bound by the iterations.
                (x[i], z[i], w[i]) = (lp.lo[i], 0.0, 0.0);
                continue;
            }
            let (lo, hi) = (lp.lo[i], lp.hi[i]);
            let margin = if has_hi[i] {
                WARM_MARGIN * (hi - lo)
            } else {
                WARM_MARGIN * (1.0 + (x[i] - lo).abs())
            };
            x[i] = x[i].max(lo + margin);
            if has_hi[i] {
                x[i] = x[i].min(hi - margin);
                w[i] = warm.w[i].max(floor / (hi - x[i]));
            }
            z[i] = warm.z[i].max(floor / (x[i] - lo));
        }
    }

    let bn = inf_norm(&lp.b);
    let cn = inf_norm(c);
    // Masks as numbers, so the per-variable loops below run without branches: `free` 0 for a
    // fixed variable (it keeps x = lo, z = w = 0, dx = dz = dw = 0), `him` 1 where an upper bound
    // is in play (elsewhere w = 0, 1/xu is taken as 0), `hif` that bound (0 elsewhere).
    let free: Vec<f64> = fixed.iter().map(|&f| if f { 0.0 } else { 1.0 }).collect();
    // Every free variable of the canonical LP has an upper bound: then one vector serves both.
    let him_own: Option<Vec<f64>> = (0..nv)
        .any(|i| has_hi[i] == fixed[i])
        .then(|| has_hi.iter().map(|&h| if h { 1.0 } else { 0.0 }).collect());
    let him = him_own.as_deref().unwrap_or(&free);
    let hif: Vec<f64> = (0..nv).map(|i| if has_hi[i] { lp.hi[i] } else { 0.0 }).collect();
    let lo = &lp.lo[..];
    let mut rp = vec![0.0; nr];
    let mut rd = vec![0.0; nv];
    let mut tmp = vec![0.0; nv];
    let mut dinv = vec![0.0; nv];
    let mut rhat = vec![0.0; nv];
    let mut xl = vec![0.0; nv];
    let mut xu = vec![0.0; nv];
    let (mut ixl, mut ixu) = (vec![0.0; nv], vec![0.0; nv]);
    let (mut dx, mut dy, mut dz, mut dw) = (vec![0.0; nv], vec![0.0; nr], vec![0.0; nv], vec![0.0; nv]);
    let (mut rzl, mut rwu) = (vec![0.0; nv], vec![0.0; nv]);
    let mut ey = vec![0.0; nr];
    let (mut pz, mut pdir, mut qv, mut sy, mut best_sy) = (
        vec![0.0; nr],
        vec![0.0; nr],
        vec![0.0; nr],
        vec![0.0; nr],
        vec![0.0; nr],
    );
    let (mut cx, mut cy, mut cz, mut cw) = (vec![0.0; nv], vec![0.0; nr], vec![0.0; nv], vec![0.0; nv]);
    let mut status = "max_iterations";
    let mut iterations = 0;
    let mut best = f64::INFINITY;
    let mut best_iter = 0u32;
    let mut mu0 = f64::NAN;
    let mut kept: Option<Iterate> = None;
    // The best iterate within `ALMOST_FACTOR`·tol, and its largest relative residual or gap.
    let mut almost: Option<(Vec<f64>, f64)> = None;

    // Largest steps (primal, dual) ≤ 1 keeping xl, xu, z, w ≥ 0 along (dx, dz, dw). Every ratio
    // is computed and the wrong ones discarded by selects, not branches (the signs of a
    // direction are unpredictable), and the minima by comparisons (a minimum does not depend on
    // how it is taken; `f64::min`'s NaN handling costs more). The divisions only where they can
    // matter: a block of `STEP_BLOCK` variables is first screened with multiplications (does any
    // of them leave its bounds within the current steps, stretched by 1e-9, far more than the
    // rounding of either test?), and only a block that may shorten a step takes its ratios. Every
    // ratio below the current step is in a screened block, so the minima are those of all ratios.
    let steps = |xl: &[f64], xu: &[f64], z: &[f64], w: &[f64], dx: &[f64], dz: &[f64], dw: &[f64]| {
        fit!(nv; xl, xu, z, w, dx, dz, dw, him);
        let inf = f64::INFINITY;
        let ratio = |i: usize| {
            let (d, e, f) = (dx[i], dz[i], dw[i]);
            // Toward the lower bound if d < 0, else the upper one: one division, not two.
            let num = if d < 0.0 { -xl[i] } else { xu[i] };
            let r = num / d;
            let p = if d < 0.0 || (d > 0.0 && him[i] > 0.0) {
                r
            } else {
                inf
            };
            let to_z = if e < 0.0 { -z[i] / e } else { inf };
            let to_w = if f < 0.0 { -w[i] / f } else { inf };
            let q = if to_w < to_z { to_w } else { to_z };
            (p, q)
        };
        let (mut ap, mut ad) = (1.0f64, 1.0f64);
        let mut i0 = 0;
        while i0 < nv {
            let i1 = (i0 + STEP_BLOCK).min(nv);
            let (sp, sd) = (ap * (1.0 + 1e-9), ad * (1.0 + 1e-9));
            let mut hit = false;
            for i in i0..i1 {
                let (d, e, f) = (dx[i], dz[i], dw[i]);
                let lo_out = xl[i] + sp * d < 0.0;
                let hi_out = him[i] > 0.0 && xu[i] - sp * d < 0.0;
                let z_out = z[i] + sd * e < 0.0;
                let w_out = w[i] + sd * f < 0.0;
                hit |= lo_out | hi_out | z_out | w_out;
            }
            if hit {
                for i in i0..i1 {
                    let (p, q) = ratio(i);
                    if p < ap {
                        ap = p;
                    }
                    if q < ad {
                        ad = q;
                    }
                }
            }
            i0 = i1;
        }
        (ap, ad)
    };

    // One Newton solve for the given complementarity right-hand sides, with the residuals r_p,
    // r_d (`residuals`: predictor, corrector) or with zeros in their place (a centrality
    // corrector).
    #[allow(clippy::too_many_arguments)]
    let newton = |fac: &Factor,
                  residuals: Option<(&[f64], &[f64])>,
                  rzl: &[f64],
                  rwu: &[f64],
                  ixl: &[f64],
                  ixu: &[f64],
                  z: &[f64],
                  w: &[f64],
                  dinv: &[f64],
                  rhat: &mut [f64],
                  tmp: &mut [f64],
                  dx: &mut [f64],
                  dy: &mut [f64],
                  dz: &mut [f64],
                  dw: &mut [f64]| {
        fit!(nv; rzl, rwu, ixl, ixu, z, w, dinv; mut rhat, mut tmp);
        match residuals {
            Some((_, rd)) => {
                fit!(nv; rd);
                for i in 0..nv {
                    rhat[i] = rd[i] - rzl[i] * ixl[i] + rwu[i] * ixu[i];
                    tmp[i] = dinv[i] * rhat[i];
                }
            }
            None => {
                for i in 0..nv {
                    rhat[i] = rwu[i] * ixu[i] - rzl[i] * ixl[i];
                    tmp[i] = dinv[i] * rhat[i];
                }
            }
        }
        lp.apply(tmp, dy);
        if let Some((rp, _)) = residuals {
            for (a, b) in dy.iter_mut().zip(rp) {
                *a += b;
            }
        }
        lp.solve_factored(fac, dy);
        lp.apply_t(dy, dx);
        fit!(nv; ; mut dx, mut dz, mut dw);
        for i in 0..nv {
            let d = dinv[i] * (dx[i] - rhat[i]);
            dx[i] = d;
            dz[i] = (rzl[i] - z[i] * d) * ixl[i];
            dw[i] = (rwu[i] + w[i] * d) * ixu[i];
        }
    };

    while iterations < max_iter {
        // Residuals, complementarity, objectives and norms in one pass.
        lp.apply(&x, &mut rp);
        for (r, b) in rp.iter_mut().zip(&lp.b) {
            *r = b - *r;
        }
        lp.apply_t(&y, &mut rd);
        let mut dobj = dot(&lp.b, &y);
        let (mut compl, mut pobj) = (0.0, 0.0);
        let (mut xn, mut rdn, mut zwn) = (0.0f64, 0.0f64, 0.0f64);
        {
            fit!(nv; free, c, z, w, lo, hif, him, x; mut rd, mut xl, mut xu);
            fit!(nv; ; mut ixl, mut ixu, mut dinv, mut rzl, mut rwu);
            for i in 0..nv {
                let f = free[i];
                let r = c[i] - rd[i] - z[i] + w[i];
                // A fixed variable's reduced cost c − Aᵀy enters the dual objective at its bound.
                dobj += (1.0 - f) * lo[i] * r + lo[i] * z[i] - hif[i] * w[i];
                let rdi = f * r;
                rd[i] = rdi;
                let l = f * (x[i] - lo[i]) + (1.0 - f);
                let u = him[i] * (hif[i] - x[i]) + (1.0 - him[i]);
                xl[i] = l;
                xu[i] = u;
                // The barrier Hessian and the predictor's (affine scaling) right-hand sides, in
                // the same pass (computed once more than used, on the iteration that stops).
                let il = 1.0 / l;
                let iu = him[i] / u;
                ixl[i] = il;
                ixu[i] = iu;
                dinv[i] = f / (z[i] * il + w[i] * iu + PRIMAL_REGULARIZATION);
                rzl[i] = -l * z[i];
                rwu[i] = -u * w[i];
                compl += l * z[i] + u * w[i];
                pobj += c[i] * x[i];
                // Maxima by comparisons (as `f64::max` would, NaN never taken, in fewer
                // instructions).
                let (xa, ra, za, wa) = (x[i].abs(), rdi.abs(), z[i].abs(), w[i].abs());
                if xa > xn {
                    xn = xa;
                }
                if ra > rdn {
                    rdn = ra;
                }
                if za > zwn {
                    zwn = za;
                }
                if wa > zwn {
                    zwn = wa;
                }
            }
        }
        let mu = compl / n_compl as f64;
        if mu0.is_nan() {
            // A warm start keeps its successor's start at the level it was itself kept at.
            mu0 = warm.map_or(mu, |w| w.mu / KEEP_MU_FRACTION);
        }
        if keep && kept.is_none() && mu <= KEEP_MU_FRACTION * mu0 {
            kept = Some(Iterate {
                dims: lp.dims(),
                x: x.clone(),
                y: y.clone(),
                z: z.clone(),
                w: w.clone(),
                mu,
            });
        }
        // As clarabel measures them: residuals relative to max(1, ‖b‖ + ‖x‖) and
        // max(1, ‖c‖ + ‖y‖ + ‖z‖), the gap relative to max(1, min(|pobj|, |dobj|)).
        let pres = inf_norm(&rp) / (bn + xn).max(1.0);
        let dres = rdn / (cn + inf_norm(&y) + zwn).max(1.0);
        let gap = (pobj - dobj).abs() / pobj.abs().min(dobj.abs()).max(1.0);
        if !(pres.is_finite() && dres.is_finite() && gap.is_finite()) {
            status = "numerical_error";
            break;
        }
        if verbose {
            eprintln!(
                "ipm {iterations:3} pobj {:.10e} dobj {:.10e} pres {pres:.2e} dres {dres:.2e} gap {gap:.2e} mu {mu:.2e}",
                pobj * cs,
                dobj * cs
            );
        }
        if pres <= tol && dres <= tol && gap <= tol {
            status = "solved";
            break;
        }
        let merit = pres.max(dres).max(gap);
        if merit <= ALMOST_FACTOR * tol && almost.as_ref().is_none_or(|(_, m)| merit < *m) {
            almost = Some((x.clone(), merit));
        }
        if t0.elapsed().as_secs_f64() > time_limit_s {
            status = "max_time";
            break;
        }
        if merit < 0.5 * best {
            best = merit;
            best_iter = iterations;
        } else if iterations > best_iter + STALL_ITERATIONS {
            status = "insufficient_progress";
            break;
        }
        iterations += 1;
        // Refine Newton steps until A dx = r_p holds to 1% of the primal tolerance (the absolute
        // residual the stopping test allows), so the step never breaks primal feasibility more.
        let refine_to = 0.01 * tol * (bn + xn).max(1.0);

        lp.factor(&dinv, &mut fac);
        // `newton` with this iteration's scaling and right-hand sides, into the given direction.
        macro_rules! newton {
            ($res:expr, $dx:ident, $dy:ident, $dz:ident, $dw:ident) => {
                newton(
                    &fac, $res, &rzl, &rwu, &ixl, &ixu, &z, &w, &dinv, &mut rhat, &mut tmp, &mut $dx,
                    &mut $dy, &mut $dz, &mut $dw,
                )
            };
        }

        newton!(Some((&rp, &rd)), dx, dy, dz, dw);
        let (ap, ad) = steps(&xl, &xu, &z, &w, &dx, &dz, &dw);
        let mut c_aff = 0.0;
        {
            fit!(nv; xl, xu, z, w, dx, dz, dw);
            for i in 0..nv {
                c_aff +=
                    (xl[i] + ap * dx[i]) * (z[i] + ad * dz[i]) + (xu[i] - ap * dx[i]) * (w[i] + ad * dw[i]);
            }
        }
        let mu_aff = c_aff / n_compl as f64;
        let sigma = (mu_aff / mu).powi(3).min(1.0);

        // Corrector (a fixed variable's products are 0 − 0 = 0, one without an upper bound's w
        // side too, since w = dw = 0 there).
        let smu = sigma * mu;
        {
            fit!(nv; free, him, xl, xu, z, w, dx, dz, dw; mut rzl, mut rwu);
            for i in 0..nv {
                rzl[i] = free[i] * (smu - xl[i] * z[i] - dx[i] * dz[i]);
                rwu[i] = him[i] * (smu - xu[i] * w[i] + dx[i] * dw[i]);
            }
        }
        newton!(Some((&rp, &rd)), dx, dy, dz, dw);
        let (mut ap, mut ad) = steps(&xl, &xu, &z, &w, &dx, &dz, &dw);
        // Gondzio's centrality correctors: aim at a slightly longer step and pull the
        // complementarity products there back into [0.1, 10]·σμ; keep the correction if it
        // lengthens the step enough.
        for _ in 0..CENTRALITY_CORRECTORS {
            // A corrector is kept only if it lengthens the shorter step by `GONDZIO_GAIN`, and no
            // step exceeds 1: from 1 / `GONDZIO_GAIN` on none can be kept (on §V-A the last
            // iterations take full steps, and their correctors were computed and dropped).
            if GONDZIO_GAIN * ap.min(ad) > 1.0 {
                break;
            }
            let (tp, td) = ((1.5 * ap + 0.1).min(1.0), (1.5 * ad + 0.1).min(1.0));
            // v.clamp(0.1 σμ, 10 σμ) − v, at least −10 σμ, by comparisons.
            let (lo_c, hi_c) = (0.1 * smu, 10.0 * smu);
            let floor = -10.0 * smu;
            let clip = |v: f64| {
                let c = if v < lo_c {
                    lo_c
                } else if v > hi_c {
                    hi_c
                } else {
                    v
                };
                let t = c - v;
                if t > floor { t } else { floor }
            };
            {
                fit!(nv; free, him, xl, xu, z, w, dx, dz, dw; mut rzl, mut rwu);
                for i in 0..nv {
                    rzl[i] = free[i] * clip((xl[i] + tp * dx[i]) * (z[i] + td * dz[i]));
                    rwu[i] = him[i] * clip((xu[i] - tp * dx[i]) * (w[i] + td * dw[i]));
                }
            }
            newton!(None, cx, cy, cz, cw);
            {
                fit!(nv; dx, dz, dw; mut cx, mut cz, mut cw);
                for i in 0..nv {
                    cx[i] += dx[i];
                    cz[i] += dz[i];
                    cw[i] += dw[i];
                }
            }
            for (a, b) in cy.iter_mut().zip(&dy) {
                *a += b;
            }
            let (np, nd) = steps(&xl, &xu, &z, &w, &cx, &cz, &cw);
            if np.min(nd) >= GONDZIO_GAIN * ap.min(ad) {
                std::mem::swap(&mut dx, &mut cx);
                std::mem::swap(&mut dy, &mut cy);
                std::mem::swap(&mut dz, &mut cz);
                std::mem::swap(&mut dw, &mut cw);
                (ap, ad) = (np, nd);
            } else {
                break;
            }
        }
        // Refinement of the final direction against the exact operator (the factor is of the
        // regularized matrix, which leaves A dx − r_p = δ·dy, and the normal equations lose
        // accuracy as D spreads): e = r_p − A dx is the residual of A D Aᵀ dy = rhs, and a
        // correction δy from conjugate gradients on A D Aᵀ δy = e, preconditioned by the factor,
        // gives dy += δy, dx += D Aᵀ δy (dz, dw follow dx linearly). Stops at `refine_to`, or
        // when the residual stops shrinking, keeping the best correction.
        lp.apply(&dx, &mut ey);
        for (e, r) in ey.iter_mut().zip(&rp) {
            *e = r - *e;
        }
        let mut en = inf_norm(&ey);
        let mut refined = false;
        if en > refine_to {
            let (mut best_en, mut best_step) = (en, 0usize);
            sy.iter_mut().for_each(|v| *v = 0.0);
            best_sy.iter_mut().for_each(|v| *v = 0.0);
            pz.copy_from_slice(&ey);
            lp.solve_factored(&fac, &mut pz);
            pdir.copy_from_slice(&pz);
            let mut rz = dot(&ey, &pz);
            for step in 1..=REFINEMENT_STEPS {
                lp.apply_t(&pdir, &mut tmp);
                for (t, di) in tmp.iter_mut().zip(&dinv) {
                    *t *= di;
                }
                lp.apply(&tmp, &mut qv);
                let pq = dot(&pdir, &qv);
                if !(pq > 0.0 && rz.is_finite()) {
                    break;
                }
                let a = rz / pq;
                {
                    fit!(nr; pdir, qv; mut sy, mut ey);
                    for i in 0..nr {
                        sy[i] += a * pdir[i];
                        ey[i] -= a * qv[i];
                    }
                }
                en = inf_norm(&ey);
                if verbose {
                    eprintln!("    refine {step} {en:.2e} (to {refine_to:.1e})");
                }
                if en < best_en {
                    (best_en, best_step) = (en, step);
                    best_sy.copy_from_slice(&sy);
                }
                if en <= refine_to || step > best_step + 2 {
                    break;
                }
                pz.copy_from_slice(&ey);
                lp.solve_factored(&fac, &mut pz);
                let rz_new = dot(&ey, &pz);
                let beta = rz_new / rz;
                rz = rz_new;
                fit!(nr; pz; mut pdir);
                for i in 0..nr {
                    pdir[i] = pz[i] + beta * pdir[i];
                }
            }
            if best_step > 0 {
                for (a, b) in dy.iter_mut().zip(best_sy.iter()) {
                    *a += b;
                }
                lp.apply_t(&best_sy, &mut tmp);
                fit!(nv; dinv, tmp, z, w, ixl, ixu; mut dx, mut dz, mut dw);
                for i in 0..nv {
                    let ddx = dinv[i] * tmp[i];
                    dx[i] += ddx;
                    dz[i] -= z[i] * ddx * ixl[i];
                    dw[i] += w[i] * ddx * ixu[i];
                }
                refined = true;
            }
        }
        if refined {
            (ap, ad) = steps(&xl, &xu, &z, &w, &dx, &dz, &dw);
        }
        let (ap, ad) = ((eta * ap).min(1.0), (eta * ad).min(1.0));
        let (ap, ad) = if mu < EQUAL_STEPS_BELOW_MU * mu0 {
            (ap.min(ad), ap.min(ad))
        } else {
            (ap, ad)
        };
        if verbose {
            eprintln!("    step primal {ap:.3e} dual {ad:.3e} sigma {sigma:.2e}");
        }
        if !(ap.is_finite() && ad.is_finite() && dy.iter().all(|v| v.is_finite())) {
            status = "numerical_error";
            break;
        }
        {
            fit!(nv; dx, dz, dw; mut x, mut z, mut w);
            for i in 0..nv {
                x[i] += ap * dx[i];
                z[i] += ad * dz[i];
                w[i] += ad * dw[i];
            }
        }
        for (a, b) in y.iter_mut().zip(&dy) {
            *a += ad * b;
        }
    }
    if status != "solved"
        && status != "max_time"
        && let Some((xa, _)) = almost
    {
        status = "almost_solved";
        x = xa;
    }
    let kept = keep.then(|| {
        kept.unwrap_or_else(|| Iterate {
            dims: lp.dims(),
            x: x.clone(),
            y,
            z,
            w,
            mu: mu0 * KEEP_MU_FRACTION,
        })
    });
    IpmResult {
        status,
        iterations,
        x,
        solve_time_s: t0.elapsed().as_secs_f64(),
        kept,
    }
}

/// The structured LP of `problem` in the scaled units s_a [m], s_θ [rad] of `solve`; `None` if
/// the bounds the canonical constraints imply on Δa are empty (Δa_N = 0 is out of reach).
pub(super) fn build(problem: &super::FormationProblem, s_a: f64, s_th: f64) -> Option<StructuredLp> {
    let r = problem.request();
    let c = &r.coefficients;
    let n = r.n_satellites;
    let h = problem.steps_orbits();
    let ns = h.len();
    let zoh: Vec<(f64, f64, f64)> = h.iter().map(|&o| super::step_coefficients(c, o)).collect();
    let mut lp = StructuredLp {
        n,
        steps: ns,
        c1: zoh.iter().map(|z| z.0 * s_a / s_th).collect(),
        cth: zoh.iter().map(|z| z.2 / s_th).collect(),
        c3: zoh.iter().map(|z| z.1 / s_a).collect(),
        cost: Vec::new(),
        lo: Vec::new(),
        hi: Vec::new(),
        b: Vec::new(),
        x0: Vec::new(),
    };
    let nv = lp.n_vars();
    let shape = problem.shape();
    lp.cost = vec![0.0; nv];
    lp.lo = vec![0.0; nv];
    lp.hi = vec![f64::INFINITY; nv];
    // Satellite p's variables are v_{p,s} = s_p u_{p,s} (its k3 scale): the dynamics keep their
    // v_p − v_1 structure, the bounds and cost follow (s_p u ∈ [s_p u_min, s_p u_upper], cost
    // h / s_p per unit of v). Unit scales leave every number as it was.
    for p in 0..n {
        let sp = problem.k3_scale(p);
        for s in 0..ns {
            let i = lp.iu(p, s);
            lp.cost[i] = shape.u_weight() * h[s] / sp;
            lp.lo[i] = sp * r.u_min;
            lp.hi[i] = sp * problem.u_upper(p, s);
        }
    }
    // The Δa bounds `solver_program` adds: |Δa_k − Δa_1| ≤ ramp up to k, |Δa_k| ≤ ramp to the end.
    let amax = r.da_max_m.abs().max(r.da_min_m.abs());
    let mut ramps = Vec::with_capacity(n - 1);
    for (j, x0) in r.initial.iter().enumerate() {
        let span = problem.du_span(j);
        let ramp: Vec<f64> = zoh.iter().map(|z| z.1.abs() * span).collect();
        let mut to_end = vec![0.0; ns + 1];
        for k in (0..ns).rev() {
            to_end[k] = to_end[k + 1] + ramp[k];
        }
        let mut from_start = 0.0;
        for k in 1..ns {
            from_start += ramp[k - 1];
            let lo = r.da_min_m.max(-to_end[k]).max(x0.da_m - from_start);
            let hi = r.da_max_m.min(to_end[k]).min(x0.da_m + from_start);
            if lo > hi {
                return None;
            }
            let i = lp.ia(j, k);
            (lp.lo[i], lp.hi[i]) = if shape.arrived(k) {
                (0.0, 0.0)
            } else {
                (lo / s_a, hi / s_a)
            };
        }
        // Δθ_k stays within Δθ_0 ± reach_k (the bound `solver_program` gives Δθ), so
        // p = (Δθ − Δθ*)⁺ ≤ Δθ_0 + reach − Δθ* and q = (Δθ − Δθ*)⁻ ≤ Δθ* − Δθ_0 + reach; a
        // side the target is out of reach of is fixed at 0.
        let star = r.targets[j].unwrapped_rad();
        let mut reach = 0.0;
        let band = shape.arrival_tolerance_rad / s_th;
        for k in 1..=ns {
            let w = shape.theta_weight(r.w_theta, h[k - 1], k, ns + 1) * s_th;
            let (ip, iq) = (lp.ip(j, k), lp.iq(j, k));
            lp.cost[ip] = w;
            lp.cost[iq] = w;
            let (k1t, _, ct) = zoh[k - 1];
            reach += k1t.abs() * amax + ct.abs() * span;
            let p_hi = (x0.dtheta_rad + reach - star) / s_th;
            let q_hi = (star - x0.dtheta_rad + reach) / s_th;
            lp.hi[ip] = if p_hi > 1e-9 { p_hi } else { 0.0 };
            lp.hi[iq] = if q_hi > 1e-9 { q_hi } else { 0.0 };
            // Bounds on Δθ against the chief (`keep_apart`): p = (Δθ − Δθ*)⁺ ≤ U − Δθ* and
            // q ≤ Δθ* − L, which imply L ≤ Δθ ≤ U (the target lies inside them).
            for tb in problem
                .theta_bounds()
                .iter()
                .filter(|tb| tb.a == 1 && tb.b == j + 2 && tb.applies_at(k))
            {
                lp.hi[ip] = lp.hi[ip].min(((tb.upper_rad - star) / s_th).max(0.0));
                lp.hi[iq] = lp.hi[iq].min(((star - tb.lower_rad) / s_th).max(0.0));
            }
            if shape.arrived(k) {
                // Held inside the arrival band: a thin box, but never a fixed Δθ, which the
                // discrete dynamics may miss by a hair.
                lp.hi[ip] = p_hi.clamp(0.0, band);
                lp.hi[iq] = q_hi.clamp(0.0, band);
            }
        }
        ramps.push(ramp[0]);
    }
    // The last step reaches Δa_N = 0 from Δa_{N−1}: unreachable if it needs more than one ramp.
    if ns == 1
        && r.initial
            .iter()
            .zip(&ramps)
            .any(|(x0, ramp)| x0.da_m.abs() > *ramp)
    {
        return None;
    }
    lp.b = vec![0.0; lp.n_rows()];
    for (j, (t, x0)) in r.targets.iter().zip(&r.initial).enumerate() {
        let (k1t, _, _) = zoh[0];
        let (rt, ra) = (lp.row(j, 0, 0), lp.row(j, 0, 1));
        lp.b[rt] = (x0.dtheta_rad + k1t * x0.da_m - t.unwrapped_rad()) / s_th;
        lp.b[ra] = x0.da_m / s_a;
    }
    let mut start: Vec<f64> = (0..nv)
        .map(|i| {
            if lp.hi[i].is_finite() {
                0.5 * (lp.lo[i] + lp.hi[i])
            } else {
                lp.lo[i] + 1.0
            }
        })
        .collect();
    for j in 0..n - 1 {
        let a0 = r.initial[j].da_m / s_a;
        for k in 1..ns {
            let i = lp.ia(j, k);
            let (lo, hi) = (lp.lo[i], lp.hi[i]);
            start[i] = a0.clamp(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
        }
        let d = lp.b[lp.row(j, 0, 0)];
        for k in 1..=ns {
            for (i, v) in [
                (lp.ip(j, k), d.max(0.0) + 1.0),
                (lp.iq(j, k), (-d).max(0.0) + 1.0),
            ] {
                let hi = lp.hi[i];
                start[i] = if hi.is_finite() {
                    v.clamp(0.1 * hi, 0.9 * hi)
                } else {
                    v
                };
            }
        }
    }
    lp.x0 = start;
    Some(lp)
}

/// Trajectories in SI from the structured solution: u[p][s], Δθ[j][k], Δa[j][k] (node 0 included).
pub(super) fn trajectories(
    problem: &super::FormationProblem,
    lp: &StructuredLp,
    x: &[f64],
    s_a: f64,
    s_th: f64,
) -> super::solve::Trajectories {
    let r = problem.request();
    let ns = lp.steps;
    // The physical u: v_p / s_p.
    let u = (0..lp.n)
        .map(|p| {
            let sp = problem.k3_scale(p);
            (0..ns).map(|s| x[lp.iu(p, s)] / sp).collect()
        })
        .collect();
    let mut dtheta = Vec::with_capacity(lp.m());
    let mut da = Vec::with_capacity(lp.m());
    for (j, (t, x0)) in r.targets.iter().zip(&r.initial).enumerate() {
        let star = t.unwrapped_rad();
        let mut th = vec![x0.dtheta_rad];
        let mut a = vec![x0.da_m];
        for k in 1..=ns {
            th.push(star + s_th * (x[lp.ip(j, k)] - x[lp.iq(j, k)]));
            a.push(if k < ns { s_a * x[lp.ia(j, k)] } else { 0.0 });
        }
        dtheta.push(th);
        da.push(a);
    }
    super::solve::Trajectories { u, dtheta, da }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small structured LP with arbitrary coefficients (3 satellites, 5 steps).
    fn small() -> StructuredLp {
        sized(3, 5)
    }

    /// A structured LP of n satellites and `steps` steps with arbitrary coefficients.
    fn sized(n: usize, steps: usize) -> StructuredLp {
        let mut lp = StructuredLp {
            n,
            steps,
            c1: (0..steps).map(|s| 0.3 + 0.1 * s as f64).collect(),
            cth: (0..steps).map(|s| 0.05 + 0.01 * s as f64).collect(),
            c3: (0..steps).map(|s| -0.2 - 0.03 * s as f64).collect(),
            cost: Vec::new(),
            lo: Vec::new(),
            hi: Vec::new(),
            b: Vec::new(),
            x0: Vec::new(),
        };
        let nv = lp.n_vars();
        lp.cost = vec![1.0; nv];
        lp.lo = vec![0.0; nv];
        lp.hi = vec![1.0; nv];
        lp.b = vec![0.0; lp.n_rows()];
        lp
    }

    fn unit(len: usize, i: usize) -> Vec<f64> {
        let mut v = vec![0.0; len];
        v[i] = 1.0;
        v
    }

    #[test]
    fn apply_t_is_the_transpose_of_apply() {
        let lp = small();
        let (nv, nr) = (lp.n_vars(), lp.n_rows());
        let mut ax = vec![0.0; nr];
        let mut aty = vec![0.0; nv];
        for i in 0..nv {
            lp.apply(&unit(nv, i), &mut ax);
            for r in 0..nr {
                lp.apply_t(&unit(nr, r), &mut aty);
                // Exact: both are sums of the same products.
                assert!(
                    (ax[r] - aty[i]).abs() < 1e-15,
                    "A[{r}][{i}] {} vs {}",
                    ax[r],
                    aty[i]
                );
            }
        }
    }

    /// (A D Aᵀ + δ I) y through apply / apply_t.
    fn normal_times(lp: &StructuredLp, d: &[f64], y: &[f64]) -> Vec<f64> {
        let mut aty = vec![0.0; lp.n_vars()];
        lp.apply_t(y, &mut aty);
        for (v, di) in aty.iter_mut().zip(d) {
            *v *= di;
        }
        let mut m_y = vec![0.0; lp.n_rows()];
        lp.apply(&aty, &mut m_y);
        for (v, yi) in m_y.iter_mut().zip(y) {
            *v += DUAL_REGULARIZATION * yi;
        }
        m_y
    }

    /// Factors A D Aᵀ of `lp` (an arbitrary positive D) with `fac`, solves a right-hand side and
    /// asserts every row of the product back within `tol`.
    fn assert_solves(lp: &StructuredLp, mut fac: Factor, tol: f64) {
        let d: Vec<f64> = (0..lp.n_vars()).map(|i| 0.5 + ((i * 37) % 11) as f64).collect();
        lp.factor(&d, &mut fac);
        let rhs: Vec<f64> = (0..lp.n_rows()).map(|r| (r as f64 * 0.7).sin()).collect();
        let mut y = rhs.clone();
        lp.solve_factored(&fac, &mut y);
        let m_y = normal_times(lp, &d, &y);
        for (r, (got, want)) in m_y.iter().zip(&rhs).enumerate() {
            assert!((got - want).abs() < tol, "{fac:?} row {r}: {got} vs {want}");
        }
    }

    #[test]
    fn the_chain_factor_solves_the_normal_equations_on_two_threads_too() {
        // 29 members: the Riccati recursion splits between two threads. Rounding of a
        // well-conditioned system (diagonally dominant by the member rows).
        const { assert!(29 >= chain::PARALLEL_FROM_MEMBERS) };
        let lp = sized(30, 40);
        assert_solves(&lp, Factor::Chain(Box::new(chain::ChainFactor::new(&lp))), 1e-10);
    }

    #[test]
    fn both_factors_solve_the_normal_equations() {
        // Rounding of a well-conditioned 20×20 system.
        let lp = small();
        let nb = 2 * (lp.n - 1);
        let block = Factor::Block(BlockFactor {
            nb,
            l: vec![0.0; lp.steps * nb * nb],
            f: vec![0.0; (lp.steps - 1) * nb * nb],
            dinv: vec![0.0; lp.steps * nb],
        });
        assert_solves(&lp, block, 1e-12);
        assert_solves(&lp, Factor::Chain(Box::new(chain::ChainFactor::new(&lp))), 1e-12);
    }
}
