//! Accuracy guards for a fixed step: a mode with fewer than [`MIN_STEPS_PER_PERIOD`] steps per
//! period is poorly resolved. Newmark average acceleration keeps its amplitude but lengthens
//! its period (relative error about `(w dt)^2 / 12`); HHT-alpha damps it numerically. The
//! adaptive solver picks its own steps and the modal recursion is exact per mode: neither needs
//! the guard. A second guard warns when a solver that steps all DOFs runs on a mesh so fine
//! that rounding in its stiffness products shows in the tip ([`rounding_warning`]).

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

/// Largest mesh on which the solvers that step all DOFs (Newmark, HHT, diffsol) keep the
/// tip's rounding error below 1e-6 of its peak. They apply the assembled `K`, whose product
/// with a smooth displacement cancels by about `(L / h)^4`: measured on the peers' pulse
/// (Newmark, dt = 1 ms, 5 s, tip against a 400-element run), 3.9e-7 of the peak at 1000
/// elements, 4.6e-5 at 2000, 9.3e-4 at 4000, 8.1e-2 at 10 000. The modal path, which
/// never applies `K` (its modes come from statics, see `fe::linalg`), agrees between 400 and
/// 10 000 elements to 3e-12.
pub const FULL_FE_ACCURATE_ELEMENTS: usize = 1000;

/// A warning when `solver` steps all DOFs of a mesh finer than [`FULL_FE_ACCURATE_ELEMENTS`].
pub fn rounding_warning(elements: usize, solver: Solver) -> Option<String> {
    (elements > FULL_FE_ACCURATE_ELEMENTS && !matches!(solver, Solver::Modal)).then(|| {
        format!(
            "{elements} elements: rounding in the stiffness products grows like (L/h)^4 and \
             the transient may be wrong above {FULL_FE_ACCURATE_ELEMENTS} elements (8 % of \
             the peak tip at 10000 elements with Newmark); use parameter `solver` modal, which is \
             accurate at any mesh, or fewer elements"
        )
    })
}
