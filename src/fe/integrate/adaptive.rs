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
//! Memory: diffsol 0.19's builder finds the sparsity of the Jacobian and of the mass matrix
//! by probing every column at once with a vector of `n^2` lanes (`n` states), held twice on
//! the device side and once copied to the host, so building the problem takes about
//! `24 n^2` bytes even though the matrices and their LU are sparse (5000 elements: n = 20004,
//! 9.6 GB). [`probe_bytes`] states that cost and runs above [`ADAPTIVE_MEMORY_BUDGET_BYTES`]
//! are refused before anything is allocated. Removing the probe needs the equations given to
//! diffsol with their sparsity (`OdeBuilder::build_from_eqn` with operators that assemble
//! K, C and M directly).

use std::cell::Cell;

use ::diffsol::{
    FaerSparseLU, FaerSparseMat, OdeBuilder, OdeSolverMethod, OdeSolverStopReason, Vector,
};

use crate::closed_form::CascadeParameters;
use crate::error::NumericalError;
use crate::excitation::PiecewiseLinear;
use crate::fe::system::LinearDynamics;

/// Relative tolerance of the reference runs.
pub const REFERENCE_RTOL: f64 = 1e-8;

/// Absolute tolerance on every state (m, rad, m/s, rad/s): below the rtol share of any
/// physical motion here (tips of order 0.1 m, root of order 0.01 m).
pub const REFERENCE_ATOL: f64 = 1e-11;

/// Largest number of adaptive steps before giving up.
pub const MAX_ADAPTIVE_STEPS: usize = 5_000_000;

/// Largest memory the adaptive reference may take, bytes (2 GiB, the command-line budget).
pub const ADAPTIVE_MEMORY_BUDGET_BYTES: u64 = 2 << 30;

/// Bytes diffsol's sparsity probe allocates for `nstates` states: `3 * 8 * nstates^2`
/// (two device vectors of `nstates^2` lanes and one host copy; see the module doc).
pub fn probe_bytes(nstates: usize) -> u64 {
    let n = nstates as u64;
    n.saturating_mul(n).saturating_mul(24)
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
}

type SparseMatrix = FaerSparseMat<f64>;

fn diffsol_error(time: f64, step: usize, e: impl std::fmt::Display) -> NumericalError {
    NumericalError::Diverged {
        time,
        step,
        detail: format!("diffsol: {e}"),
    }
}

/// Integrates from rest to `steps dt`, sampling the watched DOFs at every `k dt`.
pub fn integrate_adaptive(
    system: &LinearDynamics,
    drive: AdaptiveDrive<'_>,
    dt: f64,
    steps: usize,
    rtol: f64,
    watch: &[usize],
) -> Result<AdaptiveResponse, NumericalError> {
    let n = system.dofs();
    let (record, stages) = match drive {
        AdaptiveDrive::Input(r) => (r, None),
        AdaptiveDrive::CascadeStages { parameters, force } => (force, Some(parameters.clone())),
    };
    let ns = if stages.is_some() { 4 } else { 0 };
    let nstates = ns + 2 * n;
    let needed_bytes = probe_bytes(nstates);
    if needed_bytes > ADAPTIVE_MEMORY_BUDGET_BYTES {
        return Err(NumericalError::OverBudget {
            what: format!("the adaptive (diffsol) reference with {nstates} states"),
            needed_bytes,
            limit_bytes: ADAPTIVE_MEMORY_BUDGET_BYTES,
            hint: "use fewer elements, or the Newmark or HHT solver".into(),
        });
    }
    // the input on the current segment: (t_a, s_a, t_b, s_b), linear in between
    let segment = Cell::new((0.0f64, 0.0f64, 1.0f64, 0.0f64));
    let input = |t: f64| {
        let (ta, sa, tb, sb) = segment.get();
        if tb > ta {
            sa + (sb - sa) * (t - ta) / (tb - ta)
        } else {
            sa
        }
    };
    // x' = A x + e F: `rhs_core(x, force, y)` writes the right-hand side (without the mass)
    let rhs_core = |x: &[f64], force: f64, y: &mut [f64]| {
        let s = if let Some(p) = &stages {
            let (y1, v1, z2, u2) = (x[0], x[1], x[2], x[3]);
            let a1 = (force - p.axle_damping * v1 - p.axle_stiffness * y1) / p.axle_mass;
            let a2 = -(p.suspension_damping * u2 + p.suspension_stiffness * z2) / p.root_mass;
            y[0] = v1;
            y[1] = a1;
            y[2] = u2;
            y[3] = -a1 + a2;
            a2
        } else {
            force
        };
        let (u, v) = x[ns..].split_at(n);
        let (yu, yv) = y[ns..].split_at_mut(n);
        yu.copy_from_slice(v);
        for (yi, b) in yv.iter_mut().zip(&system.load) {
            *yi = b * s;
        }
        system.stiffness.mul_vec_add(-1.0, u, yv);
        system.damping.mul_vec_add(-1.0, v, yv);
    };
    let problem = OdeBuilder::<SparseMatrix>::new()
        .rtol(rtol)
        .atol([REFERENCE_ATOL])
        .h0(dt)
        .rhs_implicit(
            |x: &[f64], _p: &[f64], t: f64, y: &mut [f64]| rhs_core(x, input(t), y),
            |_x: &[f64], _p: &[f64], _t: f64, v: &[f64], y: &mut [f64]| rhs_core(v, 0.0, y),
        )
        .mass(|v: &[f64], _p: &[f64], _t: f64, beta: f64, y: &mut [f64]| {
            for i in 0..ns + n {
                y[i] = v[i] + beta * y[i];
            }
            let yv = &mut y[ns + n..];
            yv.iter_mut().for_each(|x| *x *= beta);
            system.mass.mul_vec_add(1.0, &v[ns + n..], yv);
        })
        .init(|_p: &[f64], _t: f64, y: &mut [f64]| y.fill(0.0), nstates)
        .build();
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
    segment.set((
        0.0,
        record.value_right(0.0),
        breaks[0],
        record.value_left(breaks[0]),
    ));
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
        let sa = record.value_right(start);
        let sb = record.value_left(b);
        segment.set((start, sa, b, sb));
        solver
            .set_stop_time(b)
            .map_err(|e| diffsol_error(start, next_k, e))?;
        loop {
            let reason = solver
                .step()
                .map_err(|e| diffsol_error(solver.state().t, next_k, e))?;
            internal_steps += 1;
            let t_now = solver.state().t;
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
    Ok(AdaptiveResponse {
        dofs,
        y1,
        y2,
        internal_steps,
    })
}
