//! The expected course of solar activity, for lifetimes: thermospheric density near 400–500 km
//! moves by about an order of magnitude over the ~11-year solar cycle, more than any other
//! uncertainty in how long a satellite stays up.
//!
//! The model is the cycle's mean shape, not a forecast: log density offset A cos(2π (t − t_max)/P)
//! around the static atmosphere's level, with
//! - t_max the maximum of solar cycle 25, October 2024 (the 13-month smoothed sunspot number of
//!   SILSO, Royal Observatory of Belgium, peaked then; NASA and NOAA's Solar Cycle Prediction
//!   Panel announced on 15 October 2024 that the Sun had reached its maximum period);
//! - P = 131 months, the mean length of the cycles on record (Hathaway, "The Solar Cycle",
//!   Living Rev. Solar Phys. 12 (2015) 4, §4.1: 131 months, σ 14);
//! - A = ln(10)/2, a factor of ten from minimum to maximum at 400 km (Emmert, "Thermospheric
//!   mass density: A review", Adv. Space Res. 56 (2015), §4.1), as the Monte Carlo campaigns'
//!   solar cycle (`monte_carlo::SOLAR_CYCLE_LOG_AMPLITUDE`).
//!
//! A lifetime uses the density where it is known: the one the plan was made with (the model's, or
//! a drag estimate's, which already holds today's activity) at `reference`, carried forward by the
//! cycle's expected change from there, g(t) = exp(A (cos φ(t) − cos φ(reference))). Because the
//! mean decay a' = g(t) k3(a) u separates, the static lifetime S = ∫ da / (|k3(a)| u) becomes the
//! L that solves ∫_{start}^{start+L} g(t) dt = S.

use std::f64::consts::TAU;

use crate::constants::{DAYS_PER_MONTH, SECONDS_PER_DAY};
use crate::monte_carlo::SOLAR_CYCLE_LOG_AMPLITUDE;
use crate::time::Epoch;

/// Quadrature panels of the density ratio g(t) [s]: a day is 1/4000 of a cycle, where Simpson's
/// rule errs by ~(ωh)⁴/180 relative, below 1e-14.
const PANEL_S: f64 = 86_400.0;

/// The solar cycle's mean course (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolarCycle {
    /// An instant of solar maximum.
    pub maximum: Epoch,
    /// The cycle's length [s].
    pub period_s: f64,
    /// Half the natural log of the density ratio between maximum and minimum.
    pub log_amplitude: f64,
}

impl SolarCycle {
    /// Solar cycle 25 (maximum October 2024) and the mean cycle's length and amplitude.
    #[must_use]
    pub fn expected() -> Self {
        Self {
            // 2024-10-15T00:00:00Z as Unix time.
            maximum: Epoch::from_unix_us(1_728_950_400_000_000),
            period_s: 131.0 * DAYS_PER_MONTH * SECONDS_PER_DAY,
            log_amplitude: SOLAR_CYCLE_LOG_AMPLITUDE,
        }
    }

    /// The log density offset from the cycle's mean at `t`: A cos φ(t).
    #[must_use]
    pub fn log_offset(&self, t: &Epoch) -> f64 {
        self.log_offset_at(t.seconds_since(&self.maximum))
    }

    fn log_offset_at(&self, since_max_s: f64) -> f64 {
        self.log_amplitude * (TAU * since_max_s / self.period_s).cos()
    }

    /// The expected density at `t` relative to the density at `reference` (the same altitude).
    #[must_use]
    pub fn density_ratio(&self, reference: &Epoch, t: &Epoch) -> f64 {
        (self.log_offset(t) - self.log_offset(reference)).exp()
    }

    /// The seconds from `start` that drag takes to do what it would do in `static_s` at the
    /// density of `reference`: L with ∫_start^{start+L} g(t) dt = static_s,
    /// g = `density_ratio(reference, t)`. Whole cycles are taken at once (∫ over one is
    /// P I₀(A) e^{−A cos φ_ref}, the same from any start), the rest by Simpson's rule on daily
    /// panels, the last panel cut by bisection.
    #[must_use]
    pub fn seconds_to_spend(&self, reference: &Epoch, start: &Epoch, static_s: f64) -> f64 {
        if static_s.is_nan() || static_s <= 0.0 {
            return 0.0;
        }
        if !static_s.is_finite() {
            return f64::INFINITY;
        }
        let off_ref = self.log_offset(reference);
        let t0 = start.seconds_since(&self.maximum);
        let g = |t: f64| (self.log_offset_at(t) - off_ref).exp();
        let simpson = |a: f64, h: f64| h / 6.0 * (g(a) + 4.0 * g(a + 0.5 * h) + g(a + h));
        let panels = (self.period_s / PANEL_S).ceil() as usize;
        let h = self.period_s / panels as f64;
        // One whole cycle's integral, from the same quadrature (so the split is seamless).
        let cycle: f64 = (0..panels).map(|k| simpson(t0 + k as f64 * h, h)).sum();
        let whole = (static_s / cycle).floor();
        let mut left = static_s - whole * cycle;
        let mut t = t0;
        for _ in 0..=panels {
            let piece = simpson(t, h);
            if piece >= left {
                let (mut lo, mut hi) = (0.0, h);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if simpson(t, mid) < left {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                return whole * self.period_s + (t - t0) + 0.5 * (lo + hi);
            }
            left -= piece;
            t += h;
        }
        // Rounding left a sliver past the last panel of the cycle.
        (whole + 1.0) * self.period_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// I₀(x) by its power series Σ (x/2)^{2k} / (k!)² (Abramowitz & Stegun 9.6.10).
    fn bessel_i0(x: f64) -> f64 {
        let (mut sum, mut term) = (1.0, 1.0);
        for k in 1..60 {
            term *= (x / 2.0) * (x / 2.0) / (k as f64 * k as f64);
            sum += term;
        }
        sum
    }

    fn at(days_after_max: f64) -> Epoch {
        SolarCycle::expected()
            .maximum
            .plus_seconds(days_after_max * 86_400.0)
    }

    #[test]
    fn val_the_expected_maximum_is_mid_october_2024() {
        let want = Epoch::from_calendar((2024, 10, 15), (0, 0, 0, 0), crate::time::TimeScale::Utc).unwrap();
        assert_eq!(SolarCycle::expected().maximum, want);
    }

    #[test]
    fn val_half_a_cycle_from_maximum_takes_what_the_bessel_integral_says() {
        // ∫₀^π e^{A cos x} dx = π I₀(A) (A&S 9.6.19): from a maximum, half a cycle of drag at the
        // maximum's density is (P/2) I₀(A) e^{−A} of drag there, and from a minimum
        // (P/2) I₀(A) e^{A} of drag at the minimum's density. Tolerance: a second in five years.
        let c = SolarCycle::expected();
        let (p, a) = (c.period_s, c.log_amplitude);
        let max = c.maximum;
        let l = c.seconds_to_spend(&max, &max, 0.5 * p * bessel_i0(a) * (-a).exp());
        assert!((l - 0.5 * p).abs() < 1.0, "{l} vs {}", 0.5 * p);
        let min = max.plus_seconds(0.5 * p);
        let l = c.seconds_to_spend(&min, &min, 0.5 * p * bessel_i0(a) * a.exp());
        assert!((l - 0.5 * p).abs() < 1.0, "{l} vs {}", 0.5 * p);
    }

    #[test]
    fn val_whole_cycles_take_one_period_each_from_any_phase() {
        // Over a whole period ∫ e^{A cos} = P I₀(A), whatever the phase it starts at.
        let c = SolarCycle::expected();
        let (p, a) = (c.period_s, c.log_amplitude);
        for start_days in [0.0, 400.0, 1234.5, 3000.0] {
            let start = at(start_days);
            let reference = at(100.0);
            let per_cycle = p * bessel_i0(a) * (-c.log_offset(&reference)).exp();
            let l = c.seconds_to_spend(&reference, &start, per_cycle);
            assert!((l - p).abs() < 1.0, "from day {start_days}: {l} vs {p}");
            // 2 whole cycles then half of one's drag: at least 2P, and within the third.
            let l = c.seconds_to_spend(&reference, &start, 2.5 * per_cycle);
            assert!(l > 2.0 * p && l < 3.0 * p);
        }
    }

    #[test]
    fn val_without_a_cycle_the_lifetime_is_the_static_one() {
        // A = 0: g ≡ 1, so L = S exactly (to the bisection's resolution).
        let c = SolarCycle {
            log_amplitude: 0.0,
            ..SolarCycle::expected()
        };
        for s in [3600.0, 1e7, 4e8, 2e9] {
            let l = c.seconds_to_spend(&at(10.0), &at(2000.0), s);
            assert!((l - s).abs() < 1e-6 * s, "{l} vs {s}");
        }
    }

    #[test]
    fn val_a_short_lifetime_follows_the_density_of_its_moment() {
        // Over a day the ratio hardly moves: L = S / g(start) to first order. At solar minimum,
        // against a reference at maximum, g = e^{−2A} = 1/10 (the order of magnitude between them).
        let c = SolarCycle::expected();
        let min = c.maximum.plus_seconds(0.5 * c.period_s);
        let l = c.seconds_to_spend(&c.maximum, &min, 8640.0);
        assert!((l - 86_400.0).abs() < 1e-3 * 86_400.0, "{l}");
        assert!((c.density_ratio(&c.maximum, &min) - 0.1).abs() < 1e-12);
    }
}
