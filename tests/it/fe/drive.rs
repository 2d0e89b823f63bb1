//! The one stepping loop of the fixed-step integrators ([`boomdyn::fe::integrate::drive`]):
//! its input protocol (left limit into the step, right limit after it) against an exact
//! integral, its divergence stop against a hand-written loop, and the coupling/integrator
//! combinations that the types of `fe::simulate` refuse.

use boomdyn::closed_form::{Cascade, CascadeParameters, PulseEvaluation};
use boomdyn::error::{Error, InputError, NumericalError};
use boomdyn::excitation::{Excitation, PiecewiseLinear, RectangularPulse};
use boomdyn::fe::integrate::{drive, FixedStepper};
use boomdyn::fe::linalg::SymmetricProfile;
use boomdyn::fe::simulate;
use boomdyn::fe::{Coupling, FeRequest, LinearDynamics, NewmarkParameters, NewmarkStepper};
use boomdyn::fe::{SampledInput, Solver};
use boomdyn::model::load_model;

/// Rounding of a sum of a few hundred trapezoids of values of order 1.
const INTEGRAL_TOLERANCE: f64 = 1e-12;

/// `x(t) = integral of s from 0 to t`, advanced exactly for an input linear over each step
/// (the trapezoid): the simplest stepper that shows whether the loop feeds left and right
/// limits where the trait says.
struct RunningIntegral {
    dt: f64,
    s: f64,
    x: f64,
}

impl FixedStepper for RunningIntegral {
    type Watch = ();
    fn dt(&self) -> f64 {
        self.dt
    }
    fn step_to(&mut self, s_left: f64) {
        self.x += 0.5 * self.dt * (self.s + s_left);
        self.s = s_left;
    }
    fn set_input(&mut self, s_right: f64) {
        self.s = s_right;
    }
    fn check_step(&self, (): ()) -> Result<(), String> {
        Ok(())
    }
}

#[test]
fn drive_feeds_left_limits_into_steps_and_right_limits_after_them() {
    // s = 1 + t on [0, 0.3), then a jump to 0 held to 0.6, then a jump to 2 (grid dt = 0.01)
    let record = PiecewiseLinear::new(
        vec![0.0, 0.3, 0.3, 0.6, 0.6, 1.0],
        vec![1.0, 1.3, 0.0, 0.0, 2.0, 2.0],
    )
    .unwrap();
    let (dt, steps) = (0.01, 100);
    let input = SampledInput::from_record(&record, dt, steps);
    let exact = |t: f64| {
        if t <= 0.3 {
            t + 0.5 * t * t
        } else if t <= 0.6 {
            0.3 + 0.045
        } else {
            0.345 + 2.0 * (t - 0.6)
        }
    };
    let mut stepper = RunningIntegral { dt, s: 0.0, x: 0.0 };
    let mut seen = Vec::new();
    drive(&mut stepper, &input, (), |k, s| seen.push((k, s.x, s.s))).unwrap();
    assert_eq!(seen.len(), steps + 1);
    for (k, x, s) in seen {
        let t = k as f64 * dt;
        assert!((x - exact(t)).abs() <= INTEGRAL_TOLERANCE, "t = {t}: {x}");
        // the observer sees the right limit
        assert_eq!(s, input.right[k], "k = {k}");
    }
}

/// One DOF with a negative stiffness: `u'' - 100 u = s`, `s = 1` from t = 0. The effective
/// matrix `1 - 100 dt^2 / 4` stays positive at dt = 0.01, the solution grows like
/// `exp(10 t)` and passes the divergence limit after about 1.9 s.
fn unstable_oscillator() -> LinearDynamics {
    let one = |v: f64| {
        let mut m = SymmetricProfile::banded(1, 0);
        m.add(0, 0, v);
        m
    };
    LinearDynamics {
        mass: one(1.0),
        damping: one(0.0),
        stiffness: one(-100.0),
        load: vec![1.0],
        dof_lengths: vec![1.0],
    }
}

#[test]
fn drive_stops_a_diverging_run_at_the_first_step_past_the_limit() {
    let (dt, steps) = (0.01, 400);
    let input = SampledInput::continuous(dt, vec![1.0; steps + 1]);
    let p = NewmarkParameters::average_acceleration();
    // the hand-written loop: the first step whose |u| passes the limit
    let mut by_hand = NewmarkStepper::new(unstable_oscillator(), p, dt, 1.0).unwrap();
    let first = (1..=steps)
        .find(|_| {
            by_hand.step(1.0);
            by_hand.displacement()[0].abs() > boomdyn::fe::integrate::DIVERGENCE_LIMIT
        })
        .expect("grows past the limit within 4 s");
    let mut stepper = NewmarkStepper::new(unstable_oscillator(), p, dt, 1.0).unwrap();
    let mut observed = 0;
    let e = drive(&mut stepper, &input, 0, |_, _| observed += 1).unwrap_err();
    match e {
        NumericalError::Diverged { time, step, detail } => {
            assert_eq!(step, first);
            assert_eq!(time, first as f64 * dt);
            assert!(detail.starts_with("DOF 0 = "), "{detail}");
        }
        other => panic!("{other:?}"),
    }
    // observed at k = 0..first-1, not at the diverged step
    assert_eq!(observed, first);
    assert!((150..=250).contains(&first), "diverged at step {first}");
}

fn invalid_field(e: Error) -> String {
    match e {
        Error::Input(InputError::Invalid { field, .. }) => field,
        other => panic!("{other:?}"),
    }
}

#[test]
fn coupled_runs_refuse_modal_superposition_and_base_motion() {
    let model = load_model(None).unwrap();
    let (dt, steps) = (1e-3, 200);
    let pulse = Excitation::Pulse(RectangularPulse {
        amplitude: 4800.0,
        duration: model.pulse_duration_at(model.default_speed),
    });
    let record = PiecewiseLinear::new(vec![0.0, 0.2], vec![1.0, 1.0]).unwrap();
    let base = Excitation::BaseAcceleration(record);
    let params = CascadeParameters::from_model(&model, 2).unwrap();
    let run = |excitation: &Excitation, solver| {
        let driver = Cascade::new(params.clone())
            .respond(excitation, dt, steps, PulseEvaluation::Recursion)
            .unwrap();
        let request = FeRequest {
            elements: 8,
            solver,
            coupling: Coupling::Coupled,
            ..FeRequest::default()
        };
        simulate(&model, &request, excitation, &driver, dt, steps, 2)
    };
    assert_eq!(
        invalid_field(run(&pulse, Solver::Modal).unwrap_err()),
        "solver"
    );
    assert_eq!(
        invalid_field(run(&base, Solver::Newmark).unwrap_err()),
        "coupling"
    );
    // both wrong: the integrator is checked first
    assert_eq!(
        invalid_field(run(&base, Solver::Modal).unwrap_err()),
        "solver"
    );
    // and the allowed combination runs
    assert_eq!(
        run(&pulse, Solver::Newmark).unwrap().tip_rel.len(),
        steps + 1
    );
}
