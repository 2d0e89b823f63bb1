//! The deposit's settings, checked once: nozzle spacing, rest height, fan, flow, grid.

use serde::Serialize;

use super::measured_pattern::MeasuredPattern;
use super::pattern::FanPattern;
use crate::error::InputError;

/// Name used for the settings in error messages.
pub const SETTINGS_SOURCE: &str = "deposit settings";

/// Which pattern law the nozzles spray.
#[derive(Debug, Clone, PartialEq)]
pub enum PatternChoice {
    /// Triangle, footprint half-width `h tan(theta / 2)`.
    Triangular,
    /// Half-ellipse, footprint half-width `h tan(theta / 2)`.
    Elliptic,
    /// A measured pattern (its own footprint; the fan angle is not used).
    Measured(MeasuredPattern),
}

/// Settings of one deposit computation, SI except where the name says otherwise.
#[derive(Debug, Clone, PartialEq)]
pub struct DepositSettings {
    /// Distance between neighbouring nozzles, m (default 0.5).
    pub nozzle_spacing_m: f64,
    /// Nozzle height above the ground at rest (static equilibrium), m (default 0.5).
    pub rest_height_m: f64,
    /// Fan angle, degrees, in (0, 180) (default 110).
    pub fan_angle_deg: f64,
    /// Pattern law (default triangular).
    pub pattern: PatternChoice,
    /// Flow of one nozzle, L/min (default 1.2: an ISO 110-03 nozzle near 3 bar).
    pub flow_l_per_min: f64,
    /// Requested grid cell size, m (default 0.01). Rows are this long; across the track the
    /// cell is the largest `spacing / k` (k integer) not above it, so cells tile each swath.
    pub grid_m: f64,
    /// Tilt each fan with the boom's slope at its nozzle (`super::tilt`; default off).
    pub fan_tilt: bool,
}

impl Default for DepositSettings {
    fn default() -> Self {
        Self {
            nozzle_spacing_m: 0.5,
            rest_height_m: 0.5,
            fan_angle_deg: 110.0,
            pattern: PatternChoice::Triangular,
            flow_l_per_min: 1.2,
            grid_m: 0.01,
            fan_tilt: false,
        }
    }
}

/// The settings as echoed in `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct SettingsEcho {
    /// m.
    pub nozzle_spacing_m: f64,
    /// m.
    pub rest_height_m: f64,
    /// degrees (not used by a measured pattern).
    pub fan_angle_deg: f64,
    /// `triangular`, `elliptic` or `measured`.
    pub pattern: String,
    /// The measured pattern's file.
    pub pattern_file: Option<String>,
    /// L/min per nozzle.
    pub flow_l_per_min: f64,
    /// Requested cell size, m.
    pub grid_m: f64,
    /// Each fan tilted with the boom's slope at its nozzle (`--fan-tilt`).
    pub fan_tilt: bool,
}

impl DepositSettings {
    /// Checks every rule; the error names the field, its value and the rule.
    pub fn validate(&self) -> Result<(), InputError> {
        let bad = |field: &str, value: f64, rule: &str| {
            Err(InputError::invalid(SETTINGS_SOURCE, field, value, rule))
        };
        if !(self.nozzle_spacing_m.is_finite() && self.nozzle_spacing_m > 0.0) {
            return bad(
                "nozzle_spacing_m",
                self.nozzle_spacing_m,
                "the nozzle spacing must be a finite number > 0 m",
            );
        }
        if !(self.rest_height_m.is_finite() && self.rest_height_m > 0.0) {
            return bad(
                "rest_height_m",
                self.rest_height_m,
                "the nozzles must be above the ground at rest: height > 0 m",
            );
        }
        if !(self.fan_angle_deg > 0.0 && self.fan_angle_deg < 180.0) {
            return bad(
                "fan_angle_deg",
                self.fan_angle_deg,
                "the fan angle must lie in (0, 180) degrees",
            );
        }
        if !(self.flow_l_per_min.is_finite() && self.flow_l_per_min > 0.0) {
            return bad(
                "flow_l_per_min",
                self.flow_l_per_min,
                "the flow must be a finite number > 0 L/min",
            );
        }
        if !(self.grid_m.is_finite() && self.grid_m > 0.0 && self.grid_m <= self.nozzle_spacing_m) {
            return bad(
                "grid_m",
                self.grid_m,
                "the grid cell must be > 0 m and not larger than the nozzle spacing",
            );
        }
        Ok(())
    }

    /// The pattern law `f`.
    pub fn fan_pattern(&self) -> FanPattern {
        let a = FanPattern::half_width_of_fan(self.fan_angle_deg);
        match &self.pattern {
            PatternChoice::Triangular => FanPattern::Triangular { half_width: a },
            PatternChoice::Elliptic => FanPattern::Elliptic { half_width: a },
            PatternChoice::Measured(m) => FanPattern::Measured(m.clone()),
        }
    }

    /// Flow of one nozzle, L/s.
    pub fn flow_l_per_s(&self) -> f64 {
        self.flow_l_per_min / 60.0
    }

    /// Lateral cell size: `spacing / ceil(spacing / grid)`, m.
    pub fn lateral_cell_m(&self) -> f64 {
        // a ratio within 1e-9 of an integer is that integer (0.5 / 0.01 is 49.99999...)
        let k = (self.nozzle_spacing_m / self.grid_m - 1e-9).ceil().max(1.0);
        self.nozzle_spacing_m / k
    }

    /// The settings as echoed in `summary.json`.
    pub fn echo(&self) -> SettingsEcho {
        SettingsEcho {
            nozzle_spacing_m: self.nozzle_spacing_m,
            rest_height_m: self.rest_height_m,
            fan_angle_deg: self.fan_angle_deg,
            pattern: self.fan_pattern().name().into(),
            pattern_file: match &self.pattern {
                PatternChoice::Measured(m) => Some(m.file.display().to_string()),
                _ => None,
            },
            flow_l_per_min: self.flow_l_per_min,
            grid_m: self.grid_m,
            fan_tilt: self.fan_tilt,
        }
    }
}
