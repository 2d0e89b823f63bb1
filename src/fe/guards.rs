//! Accuracy guards for a fixed step: a mode with fewer than [`MIN_STEPS_PER_PERIOD`] steps per
//! period is poorly resolved. Newmark average acceleration keeps its amplitude but lengthens
//! its period (relative error about `(w dt)^2 / 12`); HHT-alpha damps it numerically. The
//! adaptive solver picks its own steps and the modal recursion is exact per mode: neither needs
//! the guard.

use super::request::Solver;

/// Fewest steps per period for a mode to count as resolved.
pub const MIN_STEPS_PER_PERIOD: f64 = 20.0;

/// Warnings for the modes that matter (the first `modes_that_matter` of `frequencies_hz`)
/// at step `dt` with `solver`, and a note on the modes the integrator damps.
pub fn step_warnings(
    frequencies_hz: &[f64],
    dt: f64,
    modes_that_matter: usize,
    solver: Solver,
) -> Vec<String> {
    if matches!(solver, Solver::Diffsol { .. } | Solver::Modal) {
        return Vec::new();
    }
    let mut out = Vec::new();
    for (i, &f) in frequencies_hz.iter().enumerate().take(modes_that_matter) {
        let steps = 1.0 / (f * dt);
        if steps < MIN_STEPS_PER_PERIOD {
            let w_dt = 2.0 * std::f64::consts::PI * f * dt;
            out.push(format!(
                "dt = {dt} s gives {steps:.1} steps per period of FE mode {} ({f:.3} Hz), fewer \
                 than {MIN_STEPS_PER_PERIOD}: Newmark lengthens its period by about {:.2} %{}",
                i + 1,
                100.0 * w_dt * w_dt / 12.0,
                if let Solver::Hht { .. } = solver {
                    " and HHT damps it numerically"
                } else {
                    ""
                }
            ));
        }
    }
    if let Solver::Hht { alpha } = solver {
        if let Some(k) = frequencies_hz
            .iter()
            .position(|&f| 1.0 / (f * dt) < MIN_STEPS_PER_PERIOD)
        {
            out.push(format!(
                "HHT (alpha = {alpha}) damps FE modes {} and above ({:.1} Hz and up) numerically",
                k + 1,
                frequencies_hz[k]
            ));
        }
    }
    out
}
