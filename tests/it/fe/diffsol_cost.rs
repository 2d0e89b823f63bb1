//! Cost of the adaptive (diffsol) reference: its work budget (issue 11, item 2: 400 elements
//! took 4 s, 800 took 130 s, 1000 did not finish in 9 min, because with a uniform atol the
//! number of steps rose steeply above about 400 elements; with the per-state atol it stays
//! flat to 1000), and a diagnostic that prints diffsol's counters.

use boomdyn::closed_form::CascadeParameters;
use boomdyn::error::NumericalError;
use boomdyn::excitation::PiecewiseLinear;
use boomdyn::excitation::RectangularPulse;
use boomdyn::fe::integrate::{
    integrate_adaptive, integrate_adaptive_within, AdaptiveDrive, AdaptiveStatistics,
    MAX_ADAPTIVE_WORK, REFERENCE_RTOL,
};
use boomdyn::fe::one_way_system;
use boomdyn::fe::LinearDynamics;
use boomdyn::fe::{DampedBoom, DampingModel};
use boomdyn::model::{load_model, KMH_TO_M_PER_S};
use boomdyn::reference::UniformCantilever;

/// Simulated time, s: the pulse (0.09 s) and the first peaks.
const DURATION_S: f64 = 0.5;

/// Output step, s (the model's).
const DT_S: f64 = 1e-3;

/// Elements of the mesh the budget is tried on (the default mesh).
const SMALL_ELEMENTS: usize = 40;

type Problem = (LinearDynamics, CascadeParameters, PiecewiseLinear, usize);

fn problem(elements: usize, duration_s: f64) -> Problem {
    let model = load_model(None).unwrap();
    let parameters = CascadeParameters::from_model(&model, 1).unwrap();
    let steps = (duration_s / DT_S).round() as usize;
    let speed = crate::support::mps(4.0 * KMH_TO_M_PER_S);
    let force = RectangularPulse {
        amplitude: model.pulse_force_at(speed).unwrap(),
        duration: model.pulse_duration_at(speed),
    }
    .to_record(duration_s);
    let boom = DampedBoom::new(
        UniformCantilever::type_a().mesh(elements),
        DampingModel::default(),
        0.12,
    )
    .unwrap();
    (one_way_system(&boom), parameters, force, steps)
}

fn statistics(elements: usize, duration_s: f64) -> AdaptiveStatistics {
    let (system, parameters, force, steps) = problem(elements, duration_s);
    integrate_adaptive(
        &system,
        AdaptiveDrive::CascadeStages {
            parameters: &parameters,
            force: &force,
        },
        DT_S,
        steps,
        REFERENCE_RTOL,
        &[system.dofs() - 2],
    )
    .unwrap()
    .statistics
}

#[test]
fn diffsol_work_budget_stops_a_long_run_with_the_count_and_an_estimate() {
    let (system, parameters, force, steps) = problem(SMALL_ELEMENTS, DURATION_S);
    let drive = AdaptiveDrive::CascadeStages {
        parameters: &parameters,
        force: &force,
    };
    let watch = [system.dofs() - 2];
    let nstates = 2 * system.dofs() + 4;
    let full = integrate_adaptive(&system, drive, DT_S, steps, REFERENCE_RTOL, &watch).unwrap();
    let used = (full.internal_steps * nstates) as u64;
    // the default mesh is far inside the default budget
    assert!(
        used * 100 < MAX_ADAPTIVE_WORK,
        "{used} of {MAX_ADAPTIVE_WORK}"
    );
    // half the work that run needed stops it, with what it did and what it would need
    let err = integrate_adaptive_within(
        &system,
        drive,
        DT_S,
        steps,
        REFERENCE_RTOL,
        &watch,
        used / 2,
    )
    .unwrap_err();
    let message = err.to_string();
    assert!(
        matches!(err, NumericalError::OverWorkBudget { .. }),
        "{message}"
    );
    for needle in [
        "stopped at its work budget: after",
        "steps x states",
        "would need about",
        "fewer elements",
    ] {
        assert!(message.contains(needle), "{needle:?} not in {message}");
    }
    // within budget the run is the same run: the budget only counts
    let within =
        integrate_adaptive_within(&system, drive, DT_S, steps, REFERENCE_RTOL, &watch, used)
            .unwrap();
    assert_eq!(within.dofs, full.dofs);
    assert_eq!(within.statistics, full.statistics);
}

/// The per-state absolute tolerance keeps the step count flat with the mesh: with one atol of
/// 1e-11 on every state the 0.5 s pulse took 1666 steps at 100 elements and 7683 at 600
/// (4.6x, rounding noise of the stiff rows meeting the floor); with `state_atol` 1365 and
/// 1216 (release). Bound: 1.5x, far below the old 4.6x and above the count's variation
/// between meshes where the noise is below the floor (1203-1439 steps from 100 to 1000
/// elements, release).
#[test]
fn adaptive_steps_stay_flat_up_to_600_elements() {
    let coarse = statistics(100, DURATION_S);
    let fine = statistics(600, DURATION_S);
    assert!(
        (fine.steps as f64) < 1.5 * coarse.steps as f64,
        "600 elements: {fine:?}; 100 elements: {coarse:?}"
    );
    assert_eq!(fine.newton_failures, 0, "{fine:?}");
}

#[test]
#[ignore = "diagnostic: prints diffsol's counters per mesh size (DIAG_SIZES, DIAG_DURATION)"]
fn diagnose_diffsol_cost() {
    let duration: f64 = std::env::var("DIAG_DURATION").map_or(DURATION_S, |v| v.parse().unwrap());
    let sizes: Vec<usize> = std::env::var("DIAG_SIZES").map_or(vec![100, 200, 400], |v| {
        v.split(',').map(|s| s.parse().unwrap()).collect()
    });
    for elements in sizes {
        let s = statistics(elements, duration);
        println!("{elements} elements: {s:?}");
    }
}
