//! A linear program in a solver-neutral form, its free-MPS text, and its scaled CSC form.
//!
//! minimize c·x + c0  subject to  A_eq x = b_eq,  A_le x ≤ b_le,  lower ≤ x ≤ upper.

use std::fmt::Write as _;

/// One sparse row: (column, coefficient) pairs.
pub type SparseRow = Vec<(usize, f64)>;

/// A linear program with named variables and rows, in SI units.
#[derive(Debug, Clone, Default)]
pub struct LinearProgram {
    /// Variable names (MPS columns).
    pub var_names: Vec<String>,
    /// Cost vector.
    pub cost: Vec<f64>,
    /// Constant term of the objective (not part of the MPS objective row).
    pub cost_constant: f64,
    /// Lower bounds (−∞ for none).
    pub lower: Vec<f64>,
    /// Upper bounds (+∞ for none).
    pub upper: Vec<f64>,
    /// Equality rows and their right-hand sides and names.
    pub eq_rows: Vec<SparseRow>,
    /// Right-hand sides of the equality rows.
    pub eq_rhs: Vec<f64>,
    /// Names of the equality rows.
    pub eq_names: Vec<String>,
    /// Less-or-equal rows.
    pub le_rows: Vec<SparseRow>,
    /// Right-hand sides of the less-or-equal rows.
    pub le_rhs: Vec<f64>,
    /// Names of the less-or-equal rows.
    pub le_names: Vec<String>,
}

impl LinearProgram {
    /// Add a variable; returns its index.
    pub fn add_var(&mut self, name: String, cost: f64, lower: f64, upper: f64) -> usize {
        self.var_names.push(name);
        self.cost.push(cost);
        self.lower.push(lower);
        self.upper.push(upper);
        self.cost.len() - 1
    }

    /// Add an equality row.
    pub fn add_eq(&mut self, name: String, row: SparseRow, rhs: f64) {
        self.eq_rows.push(row);
        self.eq_rhs.push(rhs);
        self.eq_names.push(name);
    }

    /// Add a ≤ row.
    pub fn add_le(&mut self, name: String, row: SparseRow, rhs: f64) {
        self.le_rows.push(row);
        self.le_rhs.push(rhs);
        self.le_names.push(name);
    }

    /// Number of variables.
    #[must_use]
    pub fn n_vars(&self) -> usize {
        self.cost.len()
    }

    /// Objective c·x + c0.
    #[must_use]
    pub fn objective(&self, x: &[f64]) -> f64 {
        self.cost.iter().zip(x).map(|(c, v)| c * v).sum::<f64>() + self.cost_constant
    }

    /// The program in free MPS. The objective constant is given in a comment, since MPS readers
    /// disagree on the sign convention of an objective RHS.
    #[must_use]
    pub fn to_free_mps(&self, name: &str) -> String {
        let mut cols: Vec<Vec<(&str, f64)>> = vec![Vec::new(); self.n_vars()];
        for (j, &c) in self.cost.iter().enumerate() {
            if c != 0.0 {
                cols[j].push(("COST", c));
            }
        }
        for (rows, names) in [(&self.eq_rows, &self.eq_names), (&self.le_rows, &self.le_names)] {
            for (row, name) in rows.iter().zip(names) {
                for &(j, v) in row {
                    cols[j].push((name.as_str(), v));
                }
            }
        }
        let mut s = String::with_capacity(64 * (self.n_vars() + self.eq_rows.len()) * 3);
        let _ = writeln!(s, "* dragfleet differential-drag LP (free MPS), SI units");
        let _ = writeln!(
            s,
            "* objective constant (add to the MPS optimum): {:e}",
            self.cost_constant
        );
        let _ = writeln!(s, "NAME {name}");
        let _ = writeln!(s, "OBJSENSE\n    MIN");
        let _ = writeln!(s, "ROWS\n N COST");
        for n in &self.eq_names {
            let _ = writeln!(s, " E {n}");
        }
        for n in &self.le_names {
            let _ = writeln!(s, " L {n}");
        }
        let _ = writeln!(s, "COLUMNS");
        for (j, col) in cols.iter().enumerate() {
            if col.is_empty() {
                let _ = writeln!(s, " {} COST 0", self.var_names[j]);
            }
            for (r, v) in col {
                let _ = writeln!(s, " {} {} {:e}", self.var_names[j], r, v);
            }
        }
        let _ = writeln!(s, "RHS");
        for (rhs, names) in [(&self.eq_rhs, &self.eq_names), (&self.le_rhs, &self.le_names)] {
            for (v, n) in rhs.iter().zip(names) {
                if *v != 0.0 {
                    let _ = writeln!(s, " RHS {n} {v:e}");
                }
            }
        }
        let _ = writeln!(s, "BOUNDS");
        for j in 0..self.n_vars() {
            let (lo, up, n) = (self.lower[j], self.upper[j], &self.var_names[j]);
            match (lo.is_finite(), up.is_finite()) {
                (true, true) if is_fixed(lo, up) => {
                    let _ = writeln!(s, " FX BND {n} {lo:e}");
                }
                (true, true) => {
                    let _ = writeln!(s, " LO BND {n} {lo:e}\n UP BND {n} {up:e}");
                }
                (true, false) => {
                    if lo != 0.0 {
                        let _ = writeln!(s, " LO BND {n} {lo:e}");
                    }
                }
                (false, true) => {
                    let _ = writeln!(s, " MI BND {n}\n UP BND {n} {up:e}");
                }
                (false, false) => {
                    let _ = writeln!(s, " FR BND {n}");
                }
            }
        }
        let _ = writeln!(s, "ENDATA");
        s
    }
}

/// A variable whose bounds coincide is fixed; bounds are set, not computed, so exact equality is
/// the test.
#[allow(clippy::float_cmp)]
fn is_fixed(lower: f64, upper: f64) -> bool {
    lower == upper
}

/// The program in clarabel's standard form after diagonal scaling x = S x', rows scaled by R,
/// cost divided by σ: minimize (S c / σ)·x' s.t. R A S x' + s = R b, s ∈ {0}^m_eq × ℝ₊^m_le.
/// Fixed variables become equality rows and finite bounds become ≤ rows.
#[derive(Debug)]
pub struct ScaledProgram {
    /// Cost vector in scaled variables.
    pub q: Vec<f64>,
    /// Constraint matrix, column-compressed.
    pub a: clarabel::algebra::CscMatrix<f64>,
    /// Right-hand side.
    pub b: Vec<f64>,
    /// Number of equality rows (the first ones).
    pub n_eq: usize,
    /// Number of inequality rows (the rest).
    pub n_le: usize,
    /// Column scales S.
    pub col_scale: Vec<f64>,
    /// Cost scale σ.
    pub cost_scale: f64,
}

impl ScaledProgram {
    /// Scale `lp` by `col_scale` (SI value per scaled unit) and `row_scale_eq` / `row_scale_le`
    /// (multipliers), and the cost by 1/`cost_scale`.
    #[must_use]
    pub fn new(
        lp: &LinearProgram,
        col_scale: Vec<f64>,
        row_scale_eq: &[f64],
        row_scale_le: &[f64],
        cost_scale: f64,
    ) -> Self {
        let n = lp.n_vars();
        let mut triplets: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
        let mut b = Vec::new();
        let mut row = 0usize;
        let mut push_row = |entries: &[(usize, f64)], rhs: f64, r: f64, b: &mut Vec<f64>| {
            for &(j, v) in entries {
                triplets[j].push((row, r * v * col_scale[j]));
            }
            b.push(r * rhs);
            row += 1;
        };
        for ((entries, &rhs), &r) in lp.eq_rows.iter().zip(&lp.eq_rhs).zip(row_scale_eq) {
            push_row(entries, rhs, r, &mut b);
        }
        for (j, s) in col_scale.iter().enumerate() {
            if is_fixed(lp.lower[j], lp.upper[j]) {
                push_row(&[(j, 1.0)], lp.lower[j], 1.0 / s, &mut b);
            }
        }
        let n_eq = b.len();
        for ((entries, &rhs), &r) in lp.le_rows.iter().zip(&lp.le_rhs).zip(row_scale_le) {
            push_row(entries, rhs, r, &mut b);
        }
        for (j, s) in col_scale.iter().enumerate() {
            if is_fixed(lp.lower[j], lp.upper[j]) {
                continue;
            }
            if lp.upper[j].is_finite() {
                push_row(&[(j, 1.0)], lp.upper[j], 1.0 / s, &mut b);
            }
            if lp.lower[j].is_finite() {
                push_row(&[(j, -1.0)], -lp.lower[j], 1.0 / s, &mut b);
            }
        }
        let m = b.len();
        let mut colptr = Vec::with_capacity(n + 1);
        let mut rowval = Vec::new();
        let mut nzval = Vec::new();
        colptr.push(0);
        for col in &mut triplets {
            col.sort_unstable_by_key(|&(r, _)| r);
            for &(r, v) in col.iter() {
                rowval.push(r);
                nzval.push(v);
            }
            colptr.push(rowval.len());
        }
        let q = lp
            .cost
            .iter()
            .zip(&col_scale)
            .map(|(c, s)| c * s / cost_scale)
            .collect();
        Self {
            q,
            a: clarabel::algebra::CscMatrix::new(m, n, colptr, rowval, nzval),
            b,
            n_eq,
            n_le: m - n_eq,
            col_scale,
            cost_scale,
        }
    }

    /// SI values from scaled ones.
    #[must_use]
    pub fn unscale(&self, x_scaled: &[f64]) -> Vec<f64> {
        x_scaled.iter().zip(&self.col_scale).map(|(x, s)| x * s).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_mps_lists_rows_columns_rhs_and_bounds() {
        let mut lp = LinearProgram::default();
        let x = lp.add_var("x".into(), 1.0, 0.2, 1.0);
        let y = lp.add_var("y".into(), 0.0, f64::NEG_INFINITY, f64::INFINITY);
        lp.add_eq("e".into(), vec![(x, 1.0), (y, -1.0)], 0.5);
        lp.add_le("l".into(), vec![(y, 1.0)], 2.0);
        let mps = lp.to_free_mps("t");
        for needle in [
            " E e",
            " L l",
            " x COST 1e0",
            " x e 1e0",
            " y e -1e0",
            " RHS e 5e-1",
            " LO BND x 2e-1",
            " UP BND x 1e0",
            " FR BND y",
            "ENDATA",
        ] {
            assert!(mps.contains(needle), "missing {needle:?} in\n{mps}");
        }
    }
}
