//! The adaptive reference: diffsol's ESDIRK34 (an L-stable, stiffly accurate 4-stage
//! singly-diagonally implicit Runge-Kutta pair of orders 3/4) on the first-order form with
//! the mass matrix:
//!
//! `[I 0; 0 M] [u; v]' = [v; -K u - C v + b s(t)]`.
//!
//! Optionally the cascade's axle and suspension stages (paper eq. 1 and 8) are integrated in
//! the same system, so that `s = y2'' = -(c2 z2' + k2 z2) / m2` comes from states rather
//! than from samples: `y1' = v1`, `m1 v1' = F - c1 v1 - k1 y1`, `z2' = u2`,
//! `u2' = -v1' - (c2 u2 + k2 z2) / m2`. The input (the axle force or the root acceleration)
//! is a piecewise-linear record: the solver stops at each of its samples, so that a kink or
//! a jump of the input is always at a step boundary, never inside a step.
//!
//! The steps are diffsol's own (error-controlled), not the output grid's: this integrator
//! keeps its own loop (step, stop at each record sample, interpolate onto the grid) and does
//! not implement the fixed-step trait [`super::FixedStepper`] nor run in [`super::drive()`].
//!
//! A run is stopped with the steps taken and an estimate once its work (accepted steps times
//! states) exceeds [`MAX_ADAPTIVE_WORK`]: above about 400 elements the steps shorten steeply
//! with the mesh (see there), and at 1000 elements the default run would need about 1.1e6.
//!
//! The equations are given to diffsol with their sparse operators and known sparsity
//! ([`super::first_order`], built by `OdeBuilder::build_from_eqn`): no `n x n` matrix is
//! formed, and the memory is linear in the stored entries of `K`, `C` and `M`
//! ([`sparse_reference_bytes`]). Runs above [`ADAPTIVE_MEMORY_BUDGET_BYTES`] (only a dense
//! modal damping matrix on a large mesh could get there) are refused before the solver is
//! built. (diffsol's `OdeBuilder::build` from closures would probe the sparsity with an
//! `n^2`-lane vector, about `24 n^2` bytes: 9.6 GB at 5000 elements.)

use ::diffsol::{
    FaerSparseLU, FaerSparseMat, OdeBuilder, OdeSolverMethod, OdeSolverStopReason, Vector,
};

use super::first_order::{FirstOrderEquations, InputSegment, STAGE_STATES};

use crate::closed_form::CascadeParameters;
use crate::error::NumericalError;
use crate::excitation::PiecewiseLinear;
use crate::fe::system::LinearDynamics;

/// Relative tolerance of the reference runs.
pub const REFERENCE_RTOL: f64 = 1e-9;

/// Absolute tolerance of a displacement state, m: below the rtol share of any physical motion
/// here (tips of order 0.1 m, root of order 0.01 m). Each state's own ([`state_atol`]) is
/// this displacement in its units: a rotation's over its DOF length (the element length h),
/// a velocity's per output step dt.
pub const REFERENCE_ATOL: f64 = 1e-11;

/// The absolute tolerance of every state `[stages; u; v]` of the first-order form: the
/// displacement floor [`REFERENCE_ATOL`] `A` expressed in each state's unit, `A` for a
/// stage or boom displacement (m), `A / h` for a rotation (rad, `h` its DOF length,
/// [`LinearDynamics::dof_lengths`]) and `A / dt` for a velocity (m/s, rad/s: that
/// displacement per output step).
///
/// Why not `A` on every state, in whatever unit: with 1e-11 as a velocity or a rotation the
/// floor lay below the rounding noise of the stiff rows on fine meshes (the noise of
/// `M^-1 K u` grows with the mesh as `K`'s largest eigenvalue, about `N^4`), and the error
/// test shortened the steps without bound. Measured on 0.5 s of the default pulse (release,
/// `diagnose_diffsol_cost`), steps with a uniform 1e-11 at rtol 1e-8 / with these at rtol
/// 1e-9 ([`REFERENCE_RTOL`], which keeps the tip's accuracy): 1945 / 1321 at 400 elements,
/// 34 335 / 1203 at 800, - / 15 083 at 2000.
pub fn state_atol(system: &LinearDynamics, stage_states: usize, dt: f64) -> Vec<f64> {
    let a = REFERENCE_ATOL;
    let mut atol = Vec::with_capacity(stage_states + 2 * system.dofs());
    // the stages [y1, v1, z2, u2] keep `a` (their rows are well conditioned; `a / dt` on
    // v1 and u2 doubled the tip's error against a tight run)
    atol.extend((0..stage_states).map(|_| a));
    atol.extend(system.dof_lengths.iter().map(|h| a / h));
    atol.extend(system.dof_lengths.iter().map(|h| a / (h * dt)));
    atol
}

/// Largest number of adaptive steps before giving up.
pub const MAX_ADAPTIVE_STEPS: usize = 5_000_000;

/// Largest work of one adaptive run, in accepted steps times states. Measured (release
/// build, `boomdyn run --method fe --solver diffsol`, default run of 5 s, with the per-state
/// tolerances of [`state_atol`] at rtol 1e-9): 400 elements in 3.0 s wall, 1000 in 7.4-10.2 s,
/// 1500 in 24.7-25.9 s; 2000 and 5000 would spend the budget in 75 and 79 s of CPU (the
/// projection, [`PROJECTION_STOP_FACTOR`], stops them after 21.7 and 2.5 s). The
/// step count per 0.5 s of the pulse stays near 1300 up to 1000 elements and then rises
/// (4930 at 1500, 15 083 at 2000: the rounding noise of the stiff rows grows as `N^4`), so a
/// run that would take hours is stopped with the count and an estimate instead of running
/// silently. (With a uniform atol of 1e-11 and rtol 1e-8 the count rose from 400 elements
/// on: 1945 at 400, 34 335 at 800, and 1000 elements stopped after 94 s.)
pub const MAX_ADAPTIVE_WORK: u64 = 250_000_000;

/// Largest memory the adaptive reference may take, bytes (2 GiB, the command-line budget).
pub const ADAPTIVE_MEMORY_BUDGET_BYTES: u64 = 2 << 30;

/// Bytes the adaptive reference holds per stored entry of the first-order Jacobian and
/// mass matrix, counted (not fitted): the operators' matrices, the solver's copies of both,
/// the iteration matrix `B - c h J` on their union and the LU's copy of it are six copies of
/// 16 bytes (value and row index), 96 bytes; the LU factors with their fill are allowed as
/// much again.
pub const BYTES_PER_STORED_ENTRY: u64 = 192;

/// Bytes per state for the vectors: the state, the four stage increments, the error and
/// Newton work vectors, the tolerances and the input column (about 20 vectors of `f64`).
pub const BYTES_PER_STATE: u64 = 160;

/// Memory the adaptive reference needs for `nstates` states and `stored_entries` stored
/// entries of the first-order Jacobian and mass matrix together, bytes (linear in both).
pub fn sparse_reference_bytes(nstates: usize, stored_entries: usize) -> u64 {
    (stored_entries as u64)
        .saturating_mul(BYTES_PER_STORED_ENTRY)
        .saturating_add((nstates as u64).saturating_mul(BYTES_PER_STATE))
}

/// What drives the adaptive run.
#[derive(Debug, Clone, Copy)]
pub enum AdaptiveDrive<'a> {
    /// `s(t)` is the record itself.
    Input(&'a PiecewiseLinear),
    /// `s = y2''` from the axle and suspension stages, forced by the axle force record.
    CascadeStages {
        /// m1, c1, k1, m2, c2, k2 (the modes are not used).
        parameters: &'a CascadeParameters,
        /// F(t), N.
        force: &'a PiecewiseLinear,
    },
}

/// The adaptive run sampled on the grid.
#[derive(Debug, Clone)]
pub struct AdaptiveResponse {
    /// Displacement of each watched DOF at `k dt`.
    pub dofs: Vec<Vec<f64>>,
    /// y1 (cascade stages only), m.
    pub y1: Option<Vec<f64>>,
    /// y2 = y1 + z2 (cascade stages only), m.
    pub y2: Option<Vec<f64>>,
    /// Number of internal steps taken.
    pub internal_steps: usize,
    /// diffsol's counters of the run.
    pub statistics: AdaptiveStatistics,
}

/// diffsol's counters of one adaptive run (its `OdeSolverStatistics`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AdaptiveStatistics {
    /// Accepted steps.
    pub steps: usize,
    /// Steps rejected by the error test.
    pub error_test_failures: usize,
    /// Factorisations of the Newton matrix (linear-solver setups).
    pub factorisations: usize,
    /// Newton iterations over all stages and steps.
    pub newton_iterations: usize,
    /// Newton convergence failures.
    pub newton_failures: usize,
}

type SparseMatrix = FaerSparseMat<f64>;

fn diffsol_error(time: f64, step: usize, e: impl std::fmt::Display) -> NumericalError {
    NumericalError::Diverged {
        time,
        step,
        detail: format!("diffsol: {e}"),
    }
}

/// A run is checked against its projection once it has spent this share of its work budget
/// (1/50): from then on, every step.
pub const PROJECTION_CHECK_FRACTION: f64 = 0.02;

/// A run whose projected work (its steps so far scaled to the whole duration, times the
/// states) exceeds this multiple of the budget is stopped at once, not when the budget is
/// spent. 4: the steps are shortest in the pulse and the first peaks, so a projection from
/// the early part overestimates; 1500 elements, which finish within the budget, project to
/// at most 1.32 budgets (measured, 5 s default run; 1000 elements 0.25), and 2000 and 5000
/// elements, which cannot finish, to more than 4 within 22 s and 2.5 s (release).
pub const PROJECTION_STOP_FACTOR: f64 = 4.0;

/// Why a run is stopped before its end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum BudgetStop {
    /// It spent its work budget.
    Spent,
    /// Its projection exceeds [`PROJECTION_STOP_FACTOR`] budgets.
    Projected,
}

/// Whether a run that has done `work` (steps x states) by `t_now` of `t_end` must stop.
fn budget_stop(work: u64, t_now: f64, t_end: f64, max_work: u64) -> Option<BudgetStop> {
    if work > max_work {
        return Some(BudgetStop::Spent);
    }
    let (work, budget) = (work as f64, max_work as f64);
    if work > PROJECTION_CHECK_FRACTION * budget
        && t_now > 0.0
        && work * t_end / t_now > PROJECTION_STOP_FACTOR * budget
    {
        Some(BudgetStop::Projected)
    } else {
        None
    }
}

/// The error of a run stopped at `t_now` of `t_end` after `steps` steps, for `stop`.
fn over_work(
    steps: usize,
    nstates: usize,
    t_now: f64,
    t_end: f64,
    max_work: u64,
    stop: BudgetStop,
) -> NumericalError {
    let estimate = if t_now > 0.0 {
        format!(
            "about {:.0} steps if the rest took steps as short as so far",
            steps as f64 * t_end / t_now
        )
    } else {
        "an unknown number of steps".into()
    };
    let why = if stop == BudgetStop::Projected {
        format!(
            "the whole run would need {estimate}, more than {PROJECTION_STOP_FACTOR} times the \
             budget of {max_work} steps x states (75-80 s of CPU at 2000-5000 elements)"
        )
    } else {
        format!(
            "the budget of {max_work} steps x states (75-80 s of CPU at 2000-5000 elements) is spent, and the \
             whole run would need {estimate}"
        )
    };
    NumericalError::OverWorkBudget {
        what: format!("the adaptive (diffsol) reference with {nstates} states"),
        detail: format!(
            "after {steps} steps at t = {t_now:.4} s of {t_end} s {why}; the adaptive steps \
             shorten with the mesh: use fewer elements (up to about 1500 for 5 s) or the \
             Newmark, HHT or modal solver"
        ),
    }
}

/// Integrates from rest to `steps dt`, sampling the watched DOFs at every `k dt`, within
/// [`MAX_ADAPTIVE_WORK`].
pub fn integrate_adaptive(
    system: &LinearDynamics,
    drive: AdaptiveDrive<'_>,
    dt: f64,
    steps: usize,
    rtol: f64,
    watch: &[usize],
) -> Result<AdaptiveResponse, NumericalError> {
    integrate_adaptive_within(system, drive, dt, steps, rtol, watch, MAX_ADAPTIVE_WORK)
}

/// [`integrate_adaptive`] with a work budget of `max_work` accepted steps times states: a
/// run that spends it, or whose projection passes [`PROJECTION_STOP_FACTOR`] budgets, stops
/// with [`NumericalError::OverWorkBudget`], naming the steps taken, the time reached and an
/// estimate of the steps the whole run would take.
pub fn integrate_adaptive_within(
    system: &LinearDynamics,
    drive: AdaptiveDrive<'_>,
    dt: f64,
    steps: usize,
    rtol: f64,
    watch: &[usize],
    max_work: u64,
) -> Result<AdaptiveResponse, NumericalError> {
    let n = system.dofs();
    let (record, stages) = match drive {
        AdaptiveDrive::Input(r) => (r, None),
        AdaptiveDrive::CascadeStages { parameters, force } => (force, Some(parameters.clone())),
    };
    let ns = if stages.is_some() { STAGE_STATES } else { 0 };
    let nstates = ns + 2 * n;
    // known from the profiles before anything is assembled
    let stored_entries = FirstOrderEquations::stored_entries_bound(system, stages.is_some());
    let needed_bytes = sparse_reference_bytes(nstates, stored_entries);
    if needed_bytes > ADAPTIVE_MEMORY_BUDGET_BYTES {
        return Err(NumericalError::OverBudget {
            what: format!(
                "the adaptive (diffsol) reference with {nstates} states and {stored_entries} \
                 stored matrix entries"
            ),
            needed_bytes,
            limit_bytes: ADAPTIVE_MEMORY_BUDGET_BYTES,
            hint: "use fewer elements, Rayleigh damping, or the Newmark or HHT solver".into(),
        });
    }
    let equations = FirstOrderEquations::new(system, stages.as_ref())?;
    let problem = OdeBuilder::<SparseMatrix>::new()
        .rtol(rtol)
        .atol(state_atol(system, ns, dt))
        .h0(dt)
        .build_from_eqn(equations);
    let mut problem = problem.map_err(|e| diffsol_error(0.0, 0, e))?;
    problem.ode_options.max_number_timesteps = MAX_ADAPTIVE_STEPS;
    let t_end = steps as f64 * dt;
    // segment ends: record samples inside (0, t_end), then t_end
    let mut breaks: Vec<f64> = record
        .times()
        .iter()
        .copied()
        .filter(|&t| t > 0.0 && t < t_end)
        .collect();
    breaks.dedup();
    breaks.push(t_end);
    let segment = |start_s: f64, end_s: f64| InputSegment {
        start_s,
        start_value: record.value_right(start_s),
        end_s,
        end_value: record.value_left(end_s),
    };
    problem.eqn.set_segment(segment(0.0, breaks[0]));
    let mut solver = problem
        .esdirk34::<FaerSparseLU<f64>>()
        .map_err(|e| diffsol_error(0.0, 0, e))?;
    let mut dofs = vec![Vec::with_capacity(steps + 1); watch.len()];
    let mut y1 = stages.as_ref().map(|_| Vec::with_capacity(steps + 1));
    let mut y2 = stages.as_ref().map(|_| Vec::with_capacity(steps + 1));
    let mut record_state = |x: &dyn Fn(usize) -> f64| {
        for (d, &i) in dofs.iter_mut().zip(watch) {
            d.push(x(ns + i));
        }
        if let (Some(a), Some(b)) = (y1.as_mut(), y2.as_mut()) {
            a.push(x(0));
            b.push(x(0) + x(2));
        }
    };
    record_state(&|_| 0.0);
    let mut next_k = 1;
    let mut internal_steps = 0;
    let mut start = 0.0;
    for &b in &breaks {
        problem.eqn.set_segment(segment(start, b));
        solver
            .set_stop_time(b)
            .map_err(|e| diffsol_error(start, next_k, e))?;
        loop {
            let reason = solver
                .step()
                .map_err(|e| diffsol_error(solver.state().t, next_k, e))?;
            internal_steps += 1;
            let t_now = solver.state().t;
            let work = (internal_steps as u64).saturating_mul(nstates as u64);
            if let Some(stop) = budget_stop(work, t_now, t_end, max_work) {
                return Err(over_work(
                    internal_steps,
                    nstates,
                    t_now,
                    t_end,
                    max_work,
                    stop,
                ));
            }
            while next_k <= steps && (next_k as f64 * dt) <= t_now * (1.0 + 1e-14) {
                let tk = (next_k as f64 * dt).min(t_now);
                let x = solver
                    .interpolate(tk)
                    .map_err(|e| diffsol_error(tk, next_k, e))?;
                let xs = x.clone_as_vec();
                let value = |i: usize| xs[i];
                if !(0..nstates).all(|i| value(i).is_finite()) {
                    return Err(NumericalError::Diverged {
                        time: tk,
                        step: next_k,
                        detail: "diffsol: non-finite state".into(),
                    });
                }
                record_state(&value);
                next_k += 1;
            }
            if matches!(reason, OdeSolverStopReason::TstopReached) {
                break;
            }
        }
        start = b;
    }
    while next_k <= steps {
        // rounding left the last grid time a hair beyond t_end: take the final state
        let x = solver
            .interpolate(solver.state().t)
            .map_err(|e| diffsol_error(t_end, next_k, e))?;
        let xs = x.clone_as_vec();
        record_state(&|i| xs[i]);
        next_k += 1;
    }
    let stats = solver.get_statistics();
    let statistics = AdaptiveStatistics {
        steps: stats.number_of_steps,
        error_test_failures: stats.number_of_error_test_failures,
        factorisations: stats.number_of_linear_solver_setups,
        newton_iterations: stats.number_of_nonlinear_solver_iterations,
        newton_failures: stats.number_of_nonlinear_solver_fails,
    };
    Ok(AdaptiveResponse {
        dofs,
        y1,
        y2,
        internal_steps,
        statistics,
    })
}
