//! What an FE run is asked to do: elements, mass, damping, integrator and coupling
//! ([`FeRequest`]), with its defaults.

use serde::Serialize;

use super::adaptive::REFERENCE_RTOL;
use super::damping::DampingModel;
use super::element::MassKind;
use super::newmark::DEFAULT_HHT_ALPHA;

/// Default number of elements.
pub const DEFAULT_ELEMENTS: usize = 40;

/// Time integrator.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Solver {
    /// Newmark average acceleration, fixed step = output step.
    Newmark,
    /// HHT-alpha, fixed step = output step.
    Hht {
        /// alpha in [-1/3, 0].
        alpha: f64,
    },
    /// diffsol ESDIRK34, adaptive.
    Diffsol {
        /// Relative tolerance.
        rtol: f64,
    },
    /// Modal superposition, exact per mode, modes by [`super::modal_stepper::retained_modes`]
    /// (one-way only: the fast path).
    Modal,
}

impl Solver {
    /// HHT with the default alpha.
    pub fn hht() -> Self {
        Solver::Hht {
            alpha: DEFAULT_HHT_ALPHA,
        }
    }

    /// diffsol at the reference tolerance.
    pub fn diffsol() -> Self {
        Solver::Diffsol {
            rtol: REFERENCE_RTOL,
        }
    }
}

/// How the boom is coupled to the sprayer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Coupling {
    /// The paper's cascade: prescribed root motion.
    OneWay,
    /// One system: axle, suspension and both booms.
    Coupled,
}

/// What an FE run is asked to do.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FeRequest {
    /// Number of elements per boom.
    pub elements: usize,
    /// Consistent or lumped mass.
    pub mass_kind: MassKind,
    /// Damping model.
    pub damping: DampingModel,
    /// Integrator.
    pub solver: Solver,
    /// Coupling.
    pub coupling: Coupling,
}

impl Default for FeRequest {
    fn default() -> Self {
        Self {
            elements: DEFAULT_ELEMENTS,
            mass_kind: MassKind::Consistent,
            damping: DampingModel::default(),
            solver: Solver::Newmark,
            coupling: Coupling::OneWay,
        }
    }
}
