//! One flat fan's lateral pattern: `p(u; h) = f(u / h) / h` (PHYSICS.md, "Spray deposit").
//!
//! `f` is a probability density in `s = u / h` (unit area), so the pattern keeps its shape and
//! spreads with height: at `1.1 h` it is 1.1 times wider and its peak 1/1.1 lower. For a fan
//! of angle `theta` the static footprint is `|u| <= h tan(theta / 2)`, i.e. `|s| <= a` with
//! `a = tan(theta / 2)`:
//!
//! - triangular: `f(s) = (1 - |s| / a) / a`,
//!   `F(s) = (1 + s/a)^2 / 2` for `s <= 0`, `1 - (1 - s/a)^2 / 2` for `s > 0`;
//! - elliptic: `f(s) = 2 sqrt(1 - (s/a)^2) / (pi a)`,
//!   `F(s) = 1/2 + (asin r + r sqrt(1 - r^2)) / pi`, `r = s / a`;
//! - measured: a piecewise-linear `f` read from a CSV ([`MeasuredPattern`]).
//!
//! The deposit grid uses the cumulative `F` (cell averages are differences of `F`), so each
//! nozzle's spray is conserved exactly whatever the cell size.

use super::measured_pattern::MeasuredPattern;

/// The law `f(s)`, `s = u / h`, of one nozzle's lateral pattern.
#[derive(Debug, Clone, PartialEq)]
pub enum FanPattern {
    /// Triangle of half-width `half_width` (in `u / h`, i.e. `tan(theta / 2)`).
    Triangular {
        /// `a = tan(theta / 2)`, dimensionless.
        half_width: f64,
    },
    /// Half-ellipse of half-width `half_width` (in `u / h`).
    Elliptic {
        /// `a = tan(theta / 2)`, dimensionless.
        half_width: f64,
    },
    /// A measured pattern, normalised to unit area.
    Measured(MeasuredPattern),
}

impl FanPattern {
    /// Half-width `tan(theta / 2)` of a fan of angle `fan_angle_deg` (degrees, in (0, 180)).
    pub fn half_width_of_fan(fan_angle_deg: f64) -> f64 {
        (0.5 * fan_angle_deg.to_radians()).tan()
    }

    /// The density `f(s)` (per unit `s = u / h`).
    pub fn density(&self, s: f64) -> f64 {
        match self {
            FanPattern::Triangular { half_width: a } => {
                let r = s.abs() / a;
                if r < 1.0 {
                    (1.0 - r) / a
                } else {
                    0.0
                }
            }
            FanPattern::Elliptic { half_width: a } => {
                let r = s / a;
                if r.abs() < 1.0 {
                    2.0 * (1.0 - r * r).sqrt() / (std::f64::consts::PI * a)
                } else {
                    0.0
                }
            }
            FanPattern::Measured(m) => m.density(s),
        }
    }

    /// The cumulative `F(s) = int_-inf^s f`, from 0 to 1.
    #[inline]
    pub fn cumulative(&self, s: f64) -> f64 {
        match self {
            FanPattern::Triangular { half_width: a } => {
                let r = s / a;
                if r <= -1.0 {
                    0.0
                } else if r <= 0.0 {
                    0.5 * (1.0 + r) * (1.0 + r)
                } else if r < 1.0 {
                    1.0 - 0.5 * (1.0 - r) * (1.0 - r)
                } else {
                    1.0
                }
            }
            FanPattern::Elliptic { half_width: a } => {
                let r = s / a;
                if r <= -1.0 {
                    0.0
                } else if r >= 1.0 {
                    1.0
                } else {
                    0.5 + (r.asin() + r * (1.0 - r * r).sqrt()) / std::f64::consts::PI
                }
            }
            FanPattern::Measured(m) => m.cumulative(s),
        }
    }

    /// The pattern at height `h` (m): `p(u; h) = f(u / h) / h`, 1/m.
    pub fn pattern_at_height(&self, u_m: f64, height_m: f64) -> f64 {
        self.density(u_m / height_m) / height_m
    }

    /// Support `[lo, hi]` of `f` in `s = u / h` (the footprint at unit height).
    pub fn support(&self) -> (f64, f64) {
        match self {
            FanPattern::Triangular { half_width: a } | FanPattern::Elliptic { half_width: a } => {
                (-a, *a)
            }
            FanPattern::Measured(m) => m.support(),
        }
    }

    /// Name for reports: `triangular`, `elliptic` or `measured`.
    pub fn name(&self) -> &'static str {
        match self {
            FanPattern::Triangular { .. } => "triangular",
            FanPattern::Elliptic { .. } => "elliptic",
            FanPattern::Measured(_) => "measured",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Midpoint-rule integral over the support with this many panels.
    const PANELS: usize = 200_000;
    /// Midpoint rule on a density with a kink / square-root edge: error below 1e-8 here.
    const QUADRATURE_TOLERANCE: f64 = 1e-8;

    fn shapes() -> [FanPattern; 2] {
        let a = FanPattern::half_width_of_fan(110.0);
        [
            FanPattern::Triangular { half_width: a },
            FanPattern::Elliptic { half_width: a },
        ]
    }

    #[test]
    fn unit_area_and_cumulative_matches_density() {
        for p in shapes() {
            let (lo, hi) = p.support();
            let ds = (hi - lo) / PANELS as f64;
            let mut area = 0.0;
            for k in 0..PANELS {
                area += p.density(lo + (k as f64 + 0.5) * ds) * ds;
                if k % 10_000 == 0 {
                    let s = lo + k as f64 * ds;
                    assert!((p.cumulative(s) - area + p.density(s + 0.5 * ds) * ds).abs() < 1e-6);
                }
            }
            assert!(
                (area - 1.0).abs() < QUADRATURE_TOLERANCE,
                "{}: {area}",
                p.name()
            );
            assert_eq!(p.cumulative(lo), 0.0);
            assert_eq!(p.cumulative(hi), 1.0);
        }
    }

    #[test]
    fn height_law_spreads_and_lowers() {
        for p in shapes() {
            let h = 0.5;
            for u in [0.0, 0.1, -0.3] {
                let ratio = p.pattern_at_height(1.1 * u, 1.1 * h) / p.pattern_at_height(u, h);
                assert!((ratio - 1.0 / 1.1).abs() < 1e-15, "{ratio}");
            }
        }
    }
}
