//! The stepping trait of the fixed-step integrators of `M u'' + C u' + K u = b s(t)`.
//!
//! The input `s` is known on the grid `t_k = k dt` by its left and right limits (equal except
//! at a jump, [`crate::fe::SampledInput`]) and taken linear between grid times. A step from
//! `t_k` to `t_(k+1)` consumes the left limit `s(t_(k+1)^-)` ([`FixedStepper::step_to`]);
//! the right limit `s(t_(k+1)^+)` is then set at the new time ([`FixedStepper::set_input`]),
//! which changes the acceleration but not the displacement or the velocity. The state stays
//! the stepper's own (Newmark: `u`, `u'`, `u''` of every DOF; modal: the modal coordinates
//! and the tip): the loop ([`super::drive()`]) hands the stepper to an observer.

/// A fixed-step integrator of a linear system driven by one scalar input.
pub trait FixedStepper {
    /// What a run watches for divergence after every step: a DOF index for Newmark, nothing
    /// (`()`) for the modal stepper, whose one output (the tip) is always watched.
    type Watch: Copy;

    /// The step, s.
    fn dt(&self) -> f64;

    /// Advances one step to `t + dt`, the input linear from its current value to `s_left`,
    /// its left limit at the new time. No allocation.
    fn step_to(&mut self, s_left: f64);

    /// Sets the input's value at the current time to `s_right` (its right limit): a jump if
    /// it differs from the current value; displacement and velocity are continuous. No
    /// allocation.
    fn set_input(&mut self, s_right: f64);

    /// `Err(what was seen)` if the watched value shows that the run diverged. No allocation
    /// unless it did.
    fn check_step(&self, watch: Self::Watch) -> Result<(), String>;

    /// `Err(what was seen)` if the final state is not finite (default: nothing beyond the
    /// step check).
    fn check_end(&self) -> Result<(), String> {
        Ok(())
    }
}
