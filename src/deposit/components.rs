//! One component of the nozzle motion: which boom motion costs the most CV.
//!
//! A nozzle at lateral position `y_n` moves by (PHYSICS.md, "Spray deposit from boom motion")
//!
//! `d_n(t) = z_m(t) + y_n phi(t) + e_n(t)`,
//!
//! `z_m` the frame's heave at the mount (the seed paper's fixed-end motion `y2`, eq. 9, in the
//! 1-D model), `phi` the frame's roll (small angle; zero in the 1-D model) and `e_n` the rest:
//! the booms' elastic deflection at the nozzle, from the FE shape functions (drive) or
//! `sum_i X_i(s) q_i` (1-D, eq. 9). The drive's rigid motion is the frame's exact pose, so
//! there `e_n` also holds the rigid rotation's second-order part `y_n (R_zy - phi)`, of order
//! `|y| |phi| (phi^2 + theta^2)` (`theta` the pitch): micrometres for the terrains here. The
//! deposit from one component sprays from `h0 + heave`, `h0 + roll` or `h0 + elastic` alone;
//! `full` is their sum (the nozzle record itself).

use super::motion::NozzleMotion;

/// Which part of the nozzle motion the deposit is computed from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionComponent {
    /// The whole nozzle displacement `d_n`.
    Full,
    /// The frame's heave at the mount, `z_m`, the same at every nozzle.
    Heave,
    /// The frame's roll, `y_n phi`.
    Roll,
    /// The booms' elastic deflection, `d_n - z_m - y_n phi`.
    Elastic,
}

impl MotionComponent {
    /// Every component, `full` first.
    pub const ALL: [MotionComponent; 4] = [Self::Full, Self::Heave, Self::Roll, Self::Elastic];

    /// The name used in `summary.json` and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Full => "full",
            Self::Heave => "heave",
            Self::Roll => "roll",
            Self::Elastic => "elastic",
        }
    }
}

/// A nozzle record with the frame's rigid motion beside it.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionParts {
    /// The whole nozzle motion.
    pub full: NozzleMotion,
    /// Frame heave at the mount per time sample, m (`None`: the source has none).
    pub heave_m: Option<Vec<f64>>,
    /// Frame roll per time sample, rad (`None`: the source has none).
    pub roll_rad: Option<Vec<f64>>,
}

impl MotionParts {
    /// The heave and roll of sample `k` (zero where the source has none).
    fn rigid(&self, k: usize) -> (f64, f64) {
        (
            self.heave_m.as_ref().map_or(0.0, |h| h[k]),
            self.roll_rad.as_ref().map_or(0.0, |r| r[k]),
        )
    }

    /// The nozzle motion of `component` alone (`full`: the record itself).
    pub fn component(&self, component: MotionComponent) -> NozzleMotion {
        let full = &self.full;
        if component == MotionComponent::Full {
            return full.clone();
        }
        let displacement_m = full
            .lateral_positions_m
            .iter()
            .zip(&full.displacement_m)
            .map(|(&y, d)| {
                d.iter()
                    .enumerate()
                    .map(|(k, &d)| {
                        let (heave, roll) = self.rigid(k);
                        match component {
                            MotionComponent::Heave => heave,
                            MotionComponent::Roll => y * roll,
                            MotionComponent::Elastic => d - heave - y * roll,
                            MotionComponent::Full => d,
                        }
                    })
                    .collect()
            })
            .collect();
        NozzleMotion {
            source: format!("{} ({} component)", full.source, component.name()),
            displacement_m,
            ..full.clone()
        }
    }
}
