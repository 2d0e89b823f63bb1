//! What the deposit needs from a simulation: nozzle positions, a time grid, each nozzle's
//! vertical displacement from static equilibrium over that grid, and the forward speed.

use crate::error::InputError;

/// Nozzle positions and height histories (the library entry point's input).
#[derive(Debug, Clone, PartialEq)]
pub struct NozzleMotion {
    /// Where the motion came from (names it in errors).
    pub source: String,
    /// Lateral positions `y_n`, strictly increasing, m.
    pub lateral_positions_m: Vec<f64>,
    /// Sample times, strictly increasing, s.
    pub time_s: Vec<f64>,
    /// `displacement_m[n][k]`: nozzle n's vertical displacement from static equilibrium at
    /// `time_s[k]`, m, up positive.
    pub displacement_m: Vec<Vec<f64>>,
    /// Forward speed, m/s.
    pub speed_m_s: f64,
}

/// Relative tolerance on the uniformity of the nozzle spacing (the header's 3 decimals).
pub const SPACING_TOLERANCE_M: f64 = 1e-3;

impl NozzleMotion {
    /// Checks shapes, ordering, finiteness, speed, and that the spacing is `spacing_m`.
    pub fn validate(&self, spacing_m: f64) -> Result<(), InputError> {
        let bad = |field: &str, value: String, rule: String| {
            Err(InputError::invalid(&self.source, field, value, rule))
        };
        let y = &self.lateral_positions_m;
        if y.is_empty() {
            return bad(
                "nozzles",
                "0".into(),
                "at least one nozzle is needed".into(),
            );
        }
        if self.displacement_m.len() != y.len() {
            return bad(
                "nozzles",
                self.displacement_m.len().to_string(),
                format!("one displacement history per nozzle ({})", y.len()),
            );
        }
        if !(self.speed_m_s.is_finite() && self.speed_m_s > 0.0) {
            return bad(
                "speed_m_s",
                self.speed_m_s.to_string(),
                "the speed must be a finite number > 0 m/s".into(),
            );
        }
        let t = &self.time_s;
        if t.len() < 2 {
            return bad(
                "t",
                t.len().to_string(),
                "at least 2 samples are needed".into(),
            );
        }
        for k in 1..t.len() {
            if !t[0].is_finite() || !t[k].is_finite() || t[k] <= t[k - 1] {
                return bad(
                    "t",
                    format!("{} after {}", t[k], t[k - 1]),
                    "times must be finite and strictly increasing".into(),
                );
            }
        }
        for (n, d) in self.displacement_m.iter().enumerate() {
            if d.len() != t.len() {
                return bad(
                    &format!("y={:.3}", y[n]),
                    d.len().to_string(),
                    format!("one displacement per time sample ({})", t.len()),
                );
            }
            if let Some(k) = d.iter().position(|v| !v.is_finite()) {
                return bad(
                    &format!("y={:.3}", y[n]),
                    d[k].to_string(),
                    format!("displacement at t = {} s must be finite", t[k]),
                );
            }
        }
        for n in 1..y.len() {
            let gap = y[n] - y[n - 1];
            if !y[n].is_finite() || (gap - spacing_m).abs() > SPACING_TOLERANCE_M {
                return bad(
                    "nozzle positions",
                    format!("{} after {}", y[n], y[n - 1]),
                    format!("nozzles must be increasing and {spacing_m} m apart"),
                );
            }
        }
        Ok(())
    }

    /// Last time minus first, s.
    pub fn duration_s(&self) -> f64 {
        self.time_s[self.time_s.len() - 1] - self.time_s[0]
    }
}
