//! The 1-D source: nozzle displacements from `boomdyn run`'s closed-form cascade.
//!
//! The cascade (paper eq. 1-48) has one boom; both booms are taken as that boom mirrored
//! (no roll). A nozzle at `|y| <= r` (the centre section, `r` the boom-root offset) moves with
//! the root, `y2(t)`; one at `|y| > r` at distance `s = |y| - r` from its boom's root moves by
//!
//! `d(y, t) = y2(t) + sum_i X_i(s) q_i(t)`,
//!
//! the whole deflected shape (eq. 9, mode shapes of eq. 46-48 with the slips fixed), not the
//! tip scaled. The excitation is the paper's pulse at the speed (force from the model's table,
//! duration = obstacle length / speed), solved by the exact first-order-hold recursion.

use crate::closed_form::{mode_shape, Cascade, CascadeParameters};
use crate::error::{Error, InputError};
use crate::excitation::{Excitation, RectangularPulse};
use crate::model::Model;

use super::components::MotionParts;
use super::layout::nozzle_lattice;
use super::motion::NozzleMotion;

/// Boom-root offset from the centre line, m: the centre section's half-width. Not in the
/// seed paper's 1-D model; 1.25 m makes the paper's 12.5 m spray width with two 5 m booms,
/// the drive contract's default (assumed).
pub const DEFAULT_ROOT_OFFSET_M: f64 = 1.25;

/// What the 1-D source simulates.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedFormSource {
    /// Forward speed, m/s (inside the model's pulse table).
    pub speed_m_s: f64,
    /// Cantilever modes kept.
    pub modes: usize,
    /// Output step, s.
    pub dt_s: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// Boom-root offset, m.
    pub root_offset_m: f64,
}

impl ClosedFormSource {
    /// The model's speed, modes and time grid, the default root offset.
    pub fn defaults(model: &Model) -> Self {
        Self {
            speed_m_s: model.default_speed.m_per_s(),
            modes: model.simulation.modes,
            dt_s: model.simulation.dt,
            duration_s: model.simulation.duration,
            root_offset_m: DEFAULT_ROOT_OFFSET_M,
        }
    }
}

/// The nozzle motion of the closed-form boom for nozzles every `spacing_m`.
pub fn closed_form_motion(
    model: &Model,
    source: &ClosedFormSource,
    spacing_m: f64,
) -> Result<NozzleMotion, Error> {
    Ok(closed_form_parts(model, source, spacing_m)?.full)
}

/// As [`closed_form_motion`], with the root's motion `y2` as the heave (no roll).
pub fn closed_form_parts(
    model: &Model,
    source: &ClosedFormSource,
    spacing_m: f64,
) -> Result<MotionParts, Error> {
    let cl = crate::error::REQUEST;
    crate::model::check_dt(cl, "dt_s", source.dt_s)?;
    crate::model::check_duration(cl, "duration_s", source.duration_s)?;
    crate::model::check_modes(cl, "modes", source.modes)?;
    let speed = crate::model::ForwardSpeed::from_m_per_s(cl, "speed_m_s", source.speed_m_s)?;
    if !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Err(InputError::invalid(
            super::settings::SETTINGS_SOURCE,
            "nozzle_spacing_m",
            spacing_m,
            "the nozzle spacing must be a finite number > 0 m",
        )
        .into());
    }
    let pulse = RectangularPulse {
        amplitude: model.pulse_force_at(speed)?,
        duration: model.pulse_duration_at(speed),
    };
    let steps = (source.duration_s / source.dt_s - 1e-9).ceil().max(1.0) as usize;
    let cascade = Cascade::new(CascadeParameters::from_model(model, source.modes)?);
    let response = cascade.modal_response(&Excitation::Pulse(pulse), source.dt_s, steps)?;
    let length = model.boom.length;
    let r = source.root_offset_m;
    let positions = nozzle_lattice(spacing_m, r + length);
    let modes = &cascade.parameters.modes;
    let displacement_m = positions
        .iter()
        .map(|&y| {
            let s = y.abs() - r;
            let shape: Vec<f64> = modes
                .iter()
                .map(|m| {
                    if s > 0.0 {
                        mode_shape(m.beta_l, length, s)
                    } else {
                        0.0
                    }
                })
                .collect();
            (0..response.time.len())
                .map(|k| {
                    response.y2[k]
                        + shape
                            .iter()
                            .zip(&response.modal)
                            .map(|(x, q)| x * q[k])
                            .sum::<f64>()
                })
                .collect()
        })
        .collect();
    Ok(MotionParts {
        full: NozzleMotion {
            source: format!(
                "closed form ({}), pulse at {:.3} m/s",
                model.name, source.speed_m_s
            ),
            lateral_positions_m: positions,
            time_s: response.time,
            displacement_m,
            speed_m_s: source.speed_m_s,
        },
        heave_m: Some(response.y2),
        roll_rad: None,
    })
}
