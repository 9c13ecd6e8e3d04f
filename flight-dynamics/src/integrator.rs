//! Adaptive embedded Runge–Kutta–Fehlberg 7(8) (Fehlberg, NASA TR R-287, 1968), 13 stages.
//!
//! The step is advanced with the 8th-order solution (local extrapolation) and its size is
//! controlled by the difference from the embedded 7th-order one. The integrator never steps past
//! the requested end time, so callers stop it exactly at attitude switches and output times.

use nalgebra::SVector;
use thiserror::Error;

/// Nodes c_i of RKF7(8).
const C: [f64; 13] = [
    0.0,
    2.0 / 27.0,
    1.0 / 9.0,
    1.0 / 6.0,
    5.0 / 12.0,
    1.0 / 2.0,
    5.0 / 6.0,
    1.0 / 6.0,
    2.0 / 3.0,
    1.0 / 3.0,
    1.0,
    0.0,
    1.0,
];

/// Coupling coefficients a_ij (row i, columns j < i).
const A: [[f64; 12]; 13] = [
    [0.0; 12],
    [2.0 / 27.0, 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.],
    [1.0 / 36.0, 1.0 / 12.0, 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.],
    [1.0 / 24.0, 0.0, 1.0 / 8.0, 0., 0., 0., 0., 0., 0., 0., 0., 0.],
    [
        5.0 / 12.0,
        0.0,
        -25.0 / 16.0,
        25.0 / 16.0,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        1.0 / 20.0,
        0.0,
        0.0,
        1.0 / 4.0,
        1.0 / 5.0,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        -25.0 / 108.0,
        0.0,
        0.0,
        125.0 / 108.0,
        -65.0 / 27.0,
        125.0 / 54.0,
        0.,
        0.,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        31.0 / 300.0,
        0.0,
        0.0,
        0.0,
        61.0 / 225.0,
        -2.0 / 9.0,
        13.0 / 900.0,
        0.,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        2.0,
        0.0,
        0.0,
        -53.0 / 6.0,
        704.0 / 45.0,
        -107.0 / 9.0,
        67.0 / 90.0,
        3.0,
        0.,
        0.,
        0.,
        0.,
    ],
    [
        -91.0 / 108.0,
        0.0,
        0.0,
        23.0 / 108.0,
        -976.0 / 135.0,
        311.0 / 54.0,
        -19.0 / 60.0,
        17.0 / 6.0,
        -1.0 / 12.0,
        0.,
        0.,
        0.,
    ],
    [
        2383.0 / 4100.0,
        0.0,
        0.0,
        -341.0 / 164.0,
        4496.0 / 1025.0,
        -301.0 / 82.0,
        2133.0 / 4100.0,
        45.0 / 82.0,
        45.0 / 164.0,
        18.0 / 41.0,
        0.,
        0.,
    ],
    [
        3.0 / 205.0,
        0.0,
        0.0,
        0.0,
        0.0,
        -6.0 / 41.0,
        -3.0 / 205.0,
        -3.0 / 41.0,
        3.0 / 41.0,
        6.0 / 41.0,
        0.0,
        0.,
    ],
    [
        -1777.0 / 4100.0,
        0.0,
        0.0,
        -341.0 / 164.0,
        4496.0 / 1025.0,
        -289.0 / 82.0,
        2193.0 / 4100.0,
        51.0 / 82.0,
        33.0 / 164.0,
        12.0 / 41.0,
        0.0,
        1.0,
    ],
];

/// 8th-order weights.
const B8: [f64; 13] = [
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    34.0 / 105.0,
    9.0 / 35.0,
    9.0 / 35.0,
    9.0 / 280.0,
    9.0 / 280.0,
    0.0,
    41.0 / 840.0,
    41.0 / 840.0,
];

/// 7th-order weights.
const B7: [f64; 13] = [
    41.0 / 840.0,
    0.0,
    0.0,
    0.0,
    0.0,
    34.0 / 105.0,
    9.0 / 35.0,
    9.0 / 35.0,
    9.0 / 280.0,
    9.0 / 280.0,
    41.0 / 840.0,
    0.0,
    0.0,
];

/// State dimension: Cartesian position and velocity.
pub const DIM: usize = 6;

/// The integrated state (position then velocity).
pub type State = SVector<f64, DIM>;

/// Integrator tolerances and step limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegratorSettings {
    /// Relative tolerance on each component.
    pub rel_tol: f64,
    /// Absolute tolerance on position components [m] (velocity uses it divided by 1000 s).
    pub abs_tol_m: f64,
    /// Smallest step [s] before the integration is declared failed.
    pub min_step_s: f64,
    /// Largest step [s].
    pub max_step_s: f64,
}

impl Default for IntegratorSettings {
    fn default() -> Self {
        Self {
            rel_tol: 1e-11,
            abs_tol_m: 1e-4,
            min_step_s: 1e-6,
            max_step_s: 600.0,
        }
    }
}

/// Why an integration stopped.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum IntegratorError {
    /// Settings that cannot work.
    #[error("integrator settings: {0}")]
    Settings(&'static str),
    /// The step fell below the minimum (a singularity, or tolerances that cannot be met).
    #[error("step size {step_s:e} s fell below the minimum at t = {t_s} s")]
    StepTooSmall {
        /// Time reached [s].
        t_s: f64,
        /// Step size tried [s].
        step_s: f64,
    },
    /// The right-hand side returned a non-finite value.
    #[error("non-finite derivative at t = {t_s} s")]
    NonFinite {
        /// Time [s].
        t_s: f64,
    },
}

/// An adaptive RKF7(8) integrator that remembers its last accepted step size.
#[derive(Debug, Clone)]
pub struct Rkf78 {
    settings: IntegratorSettings,
    step_s: f64,
    /// Accepted steps since construction.
    pub accepted_steps: u64,
    /// Rejected steps since construction.
    pub rejected_steps: u64,
}

impl Rkf78 {
    /// A validated integrator.
    pub fn new(settings: IntegratorSettings) -> Result<Self, IntegratorError> {
        let s = settings;
        if !(s.rel_tol > 0.0 && s.rel_tol < 1.0) {
            return Err(IntegratorError::Settings("rel_tol must be in (0, 1)"));
        }
        if !(s.abs_tol_m > 0.0 && s.abs_tol_m.is_finite()) {
            return Err(IntegratorError::Settings("abs_tol_m must be positive"));
        }
        if !(s.min_step_s > 0.0 && s.max_step_s > s.min_step_s && s.max_step_s.is_finite()) {
            return Err(IntegratorError::Settings("need 0 < min_step_s < max_step_s"));
        }
        Ok(Self {
            settings,
            step_s: 10.0_f64.min(s.max_step_s),
            accepted_steps: 0,
            rejected_steps: 0,
        })
    }

    /// Integrate y' = f(t, y) from `t0` to `t1` (forward or backward), in place.
    pub fn integrate<F>(&mut self, f: &mut F, t0: f64, t1: f64, y: &mut State) -> Result<(), IntegratorError>
    where
        F: FnMut(f64, &State) -> State,
    {
        let dir = if t1 >= t0 { 1.0 } else { -1.0 };
        let mut t = t0;
        let mut h = self.step_s.abs().min(self.settings.max_step_s);
        let mut k = [State::zeros(); 13];
        while (t1 - t) * dir > 0.0 {
            let remaining = (t1 - t).abs();
            let last = h >= remaining;
            let hs = if last { remaining } else { h } * dir;
            for i in 0..13 {
                let mut yi = *y;
                for (j, kj) in k.iter().enumerate().take(i) {
                    let a = A[i][j];
                    if a != 0.0 {
                        yi += kj * (hs * a);
                    }
                }
                k[i] = f(t + C[i] * hs, &yi);
            }
            let mut s8 = State::zeros();
            let mut s7 = State::zeros();
            for (ki, (b8, b7)) in k.iter().zip(B8.iter().zip(&B7)) {
                s8 += ki * *b8;
                s7 += ki * *b7;
            }
            let y8 = *y + s8 * hs;
            let mut err: f64 = 0.0;
            for d in 0..DIM {
                let scale_abs = if d < 3 {
                    self.settings.abs_tol_m
                } else {
                    self.settings.abs_tol_m * 1e-3
                };
                let sc = scale_abs + self.settings.rel_tol * y[d].abs().max(y8[d].abs());
                err = err.max((hs * (s8[d] - s7[d])).abs() / sc);
            }
            if !err.is_finite() || y8.iter().any(|v| !v.is_finite()) {
                return Err(IntegratorError::NonFinite { t_s: t });
            }
            let h_used = hs.abs();
            if err <= 1.0 {
                t = if last { t1 } else { t + hs };
                *y = y8;
                self.accepted_steps += 1;
                // Keep the step the controller proposes, not the one clipped to reach t1.
                let grow = if err == 0.0 {
                    4.0
                } else {
                    (0.9 * err.powf(-1.0 / 8.0)).clamp(0.2, 4.0)
                };
                let proposed = (h_used * grow).min(self.settings.max_step_s);
                if !last || proposed > h {
                    h = proposed;
                }
            } else {
                self.rejected_steps += 1;
                h = h_used * (0.9 * err.powf(-1.0 / 8.0)).clamp(0.1, 0.9);
                if h < self.settings.min_step_s {
                    return Err(IntegratorError::StepTooSmall { t_s: t, step_s: h });
                }
            }
        }
        self.step_s = h;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn val_rkf78_tableau_meets_the_order_conditions() {
        // Runge–Kutta consistency: Σ_j a_ij = c_i; quadrature conditions Σ b_i c_i^(q−1) = 1/q for
        // q = 1..8 (8th-order weights) and q = 1..7 (7th-order weights). Exact rationals, so 1e-14.
        for i in 0..13 {
            let row: f64 = A[i].iter().sum();
            assert!((row - C[i]).abs() < 1e-14, "row {i}: {row} vs {}", C[i]);
        }
        for (b, order) in [(&B8, 8), (&B7, 7)] {
            for q in 1..=order {
                let s: f64 = (0..13).map(|i| b[i] * C[i].powi(q - 1)).sum();
                assert!(
                    (s - 1.0 / f64::from(q)).abs() < 1e-14,
                    "order {order}, q {q}: {s}"
                );
            }
        }
    }

    #[test]
    fn val_harmonic_oscillator_matches_the_exact_solution() {
        // y'' = −y: exact solution (cos t, −sin t). Tolerance set by rel_tol 1e-12 over 10 periods.
        let mut rk = Rkf78::new(IntegratorSettings {
            rel_tol: 1e-12,
            abs_tol_m: 1e-12,
            min_step_s: 1e-9,
            max_step_s: 1.0,
        })
        .unwrap();
        let mut y = State::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let mut f = |_t: f64, y: &State| State::new(y[3], 0.0, 0.0, -y[0], 0.0, 0.0);
        let t1 = 20.0 * std::f64::consts::PI;
        rk.integrate(&mut f, 0.0, t1, &mut y).unwrap();
        assert!((y[0] - t1.cos()).abs() < 1e-9, "{}", y[0]);
        assert!((y[3] + t1.sin()).abs() < 1e-9, "{}", y[3]);
        // And back again to the start.
        rk.integrate(&mut f, t1, 0.0, &mut y).unwrap();
        assert!((y[0] - 1.0).abs() < 1e-9);
    }

    #[test]
    fn bad_settings_are_refused() {
        assert!(
            Rkf78::new(IntegratorSettings {
                rel_tol: 0.0,
                ..IntegratorSettings::default()
            })
            .is_err()
        );
        assert!(
            Rkf78::new(IntegratorSettings {
                max_step_s: 0.0,
                ..IntegratorSettings::default()
            })
            .is_err()
        );
    }
}
