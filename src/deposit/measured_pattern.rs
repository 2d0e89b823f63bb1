//! A measured lateral pattern (patternator data): CSV `u_over_h,weight`, normalised on load.
//!
//! `u_over_h` is the lateral offset from the nozzle axis over the nozzle's height (strictly
//! increasing), `weight` the collected volume in any unit (>= 0). Between samples `f` is
//! linear and zero outside; it is scaled to unit area (trapezoid rule, exact for the linear
//! interpolant), so the law `p(u; h) = f(u / h) / h` conserves the flow. The measured pattern
//! sets its own footprint: the fan angle is not used with it.

use std::path::{Path, PathBuf};

use crate::error::InputError;

/// A piecewise-linear density in `s = u / h`, unit area.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredPattern {
    /// Where it was read from.
    pub file: PathBuf,
    s: Vec<f64>,
    f: Vec<f64>,
    /// Cumulative at each sample.
    cum: Vec<f64>,
}

impl MeasuredPattern {
    /// Reads and normalises a pattern CSV.
    pub fn read_csv(path: &Path) -> Result<Self, InputError> {
        let text = std::fs::read_to_string(path).map_err(|source| InputError::Read {
            file: path.to_path_buf(),
            source,
        })?;
        Self::parse_csv(&text, path)
    }

    /// Parses and normalises a pattern CSV's text (`path` names it in errors).
    pub fn parse_csv(text: &str, path: &Path) -> Result<Self, InputError> {
        let err = |line: usize, message: String| InputError::Record {
            file: path.to_path_buf(),
            line,
            message,
        };
        let mut lines = text.lines().enumerate();
        let header = lines
            .next()
            .map(|(_, l)| l.trim().to_string())
            .unwrap_or_default();
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        if names != ["u_over_h", "weight"] {
            return Err(err(
                1,
                format!("header must be `u_over_h,weight`, found `{header}`"),
            ));
        }
        let (mut s, mut f) = (Vec::new(), Vec::new());
        for (i, line) in lines {
            let line_no = i + 1;
            if line.trim().is_empty() {
                continue;
            }
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if fields.len() != 2 {
                return Err(err(
                    line_no,
                    format!("expected 2 fields, found {}", fields.len()),
                ));
            }
            let parse = |name: &str, v: &str| -> Result<f64, InputError> {
                match v.parse::<f64>() {
                    Ok(x) if x.is_finite() => Ok(x),
                    _ => Err(err(
                        line_no,
                        format!("`{name}` = `{v}` is not a finite number"),
                    )),
                }
            };
            let (u, w) = (parse("u_over_h", fields[0])?, parse("weight", fields[1])?);
            if w < 0.0 {
                return Err(err(line_no, format!("`weight` = {w} must be >= 0")));
            }
            if let Some(&last) = s.last() {
                if u <= last {
                    return Err(err(
                        line_no,
                        format!("`u_over_h` = {u} must be greater than the previous {last}"),
                    ));
                }
            }
            s.push(u);
            f.push(w);
        }
        if s.len() < 2 {
            return Err(err(
                1,
                format!("needs at least 2 samples, found {}", s.len()),
            ));
        }
        let area: f64 = (1..s.len())
            .map(|k| 0.5 * (f[k] + f[k - 1]) * (s[k] - s[k - 1]))
            .sum();
        if area.is_nan() || area <= 0.0 {
            return Err(err(1, "the weights enclose no area".into()));
        }
        for w in &mut f {
            *w /= area;
        }
        let mut cum = vec![0.0; s.len()];
        for k in 1..s.len() {
            cum[k] = cum[k - 1] + 0.5 * (f[k] + f[k - 1]) * (s[k] - s[k - 1]);
        }
        Ok(Self {
            file: path.to_path_buf(),
            s,
            f,
            cum,
        })
    }

    /// Support `[first, last]` sample of `u / h`.
    pub fn support(&self) -> (f64, f64) {
        (self.s[0], self.s[self.s.len() - 1])
    }

    /// Index `k` with `s[k] <= x < s[k + 1]` (x inside the support).
    fn interval(&self, x: f64) -> usize {
        (self.s.partition_point(|&v| v <= x) - 1).min(self.s.len() - 2)
    }

    /// Density `f(x)`, linear between samples, 0 outside.
    pub fn density(&self, x: f64) -> f64 {
        let (lo, hi) = self.support();
        if !(x >= lo && x <= hi) {
            return 0.0;
        }
        let k = self.interval(x);
        let t = (x - self.s[k]) / (self.s[k + 1] - self.s[k]);
        self.f[k] + t * (self.f[k + 1] - self.f[k])
    }

    /// Cumulative `F(x)`: exact integral of the linear interpolant (quadratic per interval).
    pub fn cumulative(&self, x: f64) -> f64 {
        let (lo, hi) = self.support();
        if x <= lo {
            return 0.0;
        }
        if x >= hi {
            return 1.0;
        }
        let k = self.interval(x);
        let d = x - self.s[k];
        let slope = (self.f[k + 1] - self.f[k]) / (self.s[k + 1] - self.s[k]);
        self.cum[k] + self.f[k] * d + 0.5 * slope * d * d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalised_and_exact_cumulative() {
        let text = "u_over_h,weight\n-1.0,0\n-0.5,2\n0,4\n0.5,2\n1.0,0\n";
        let m = MeasuredPattern::parse_csv(text, Path::new("p.csv")).unwrap();
        // the triangle of half-width 1 with its peak at 1: f(0) = 1
        assert!((m.density(0.0) - 1.0).abs() < 1e-15);
        assert!((m.cumulative(0.0) - 0.5).abs() < 1e-15);
        assert!((m.cumulative(-0.5) - 0.125).abs() < 1e-15);
        assert_eq!(m.cumulative(1.0), 1.0);
    }

    #[test]
    fn malformed_rejected() {
        for bad in [
            "u,w\n0,1\n1,1\n",
            "u_over_h,weight\n0,1\n",
            "u_over_h,weight\n0,1\n0,1\n",
            "u_over_h,weight\n0,1\n1,-1\n",
            "u_over_h,weight\n0,1\n1,x\n",
            "u_over_h,weight\n0,0\n1,0\n",
            "u_over_h,weight\n0,1,2\n1,0\n",
        ] {
            assert!(
                MeasuredPattern::parse_csv(bad, Path::new("p.csv")).is_err(),
                "{bad}"
            );
        }
    }
}

#[cfg(test)]
mod against_triangle {
    use super::*;
    use crate::deposit::FanPattern;

    /// A measured triangle is the triangular law: same cumulative to rounding.
    #[test]
    fn measured_triangle_is_the_triangular_law() {
        let a = FanPattern::half_width_of_fan(110.0);
        let text = format!("u_over_h,weight\n{},0\n0,7\n{a},0\n", -a);
        let m =
            FanPattern::Measured(MeasuredPattern::parse_csv(&text, Path::new("t.csv")).unwrap());
        let t = FanPattern::Triangular { half_width: a };
        for k in -20..=20 {
            let s = k as f64 * 0.04;
            assert!((m.cumulative(s) - t.cumulative(s)).abs() < 1e-15, "{s}");
            assert!((m.density(s) - t.density(s)).abs() < 1e-14, "{s}");
        }
    }
}
