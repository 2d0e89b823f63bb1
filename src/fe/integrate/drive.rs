//! The one stepping loop of the fixed-step integrators: over the grid `t_k = k dt`,
//! k = 0..=steps, of a [`SampledInput`], step with the left limit of the input, set its right
//! limit, check for divergence and observe.

use super::stepper::FixedStepper;
use crate::error::NumericalError;
use crate::fe::system::SampledInput;

/// Drives `stepper`, at `t = 0` with step `input.dt`, over `input`'s grid, calling
/// `observe(k, stepper)` at every grid time (k = 0..=steps, the right limit of the input set).
/// After every step the `watch`ed value is checked ([`FixedStepper::check_step`]), and the
/// whole state at the end ([`FixedStepper::check_end`]): a failure stops the run with a
/// [`NumericalError::Diverged`] naming the time and the step.
///
/// Panics if the stepper's step is not the input's (a programming error).
pub fn drive<S: FixedStepper>(
    stepper: &mut S,
    input: &SampledInput,
    watch: S::Watch,
    mut observe: impl FnMut(usize, &S),
) -> Result<(), NumericalError> {
    assert!(
        stepper.dt() == input.dt,
        "stepper step {} s differs from the input's {} s",
        stepper.dt(),
        input.dt
    );
    let diverged = |step: usize, detail: String| NumericalError::Diverged {
        time: step as f64 * input.dt,
        step,
        detail,
    };
    stepper.set_input(input.right[0]);
    observe(0, stepper);
    for k in 1..=input.steps() {
        stepper.step_to(input.left[k]);
        stepper.set_input(input.right[k]);
        stepper.check_step(watch).map_err(|d| diverged(k, d))?;
        observe(k, stepper);
    }
    stepper.check_end().map_err(|d| diverged(input.steps(), d))
}
