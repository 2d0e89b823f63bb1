//! Newmark average acceleration and HHT-alpha for `M u'' + C u' + K u = b s(t)`.
//!
//! HHT-alpha (Hilber, Hughes, Taylor 1977), `alpha` in `[-1/3, 0]`,
//! `gamma = 1/2 - alpha`, `beta = (1 - alpha)^2 / 4`:
//!
//! `M a_{n+1} + (1 + alpha)(C v_{n+1} + K u_{n+1}) - alpha (C v_n + K u_n)
//!  = b ((1 + alpha) s_{n+1} - alpha s_n)`,
//! `u_{n+1} = u_n + dt v_n + dt^2 ((1/2 - beta) a_n + beta a_{n+1})`,
//! `v_{n+1} = v_n + dt ((1 - gamma) a_n + gamma a_{n+1})`.
//!
//! `alpha = 0` is Newmark's average acceleration (trapezoidal rule): unconditionally stable,
//! second order, no numerical damping, energy-conserving for undamped linear systems.
//! `alpha < 0` damps the modes with `w dt >> 1` and leaves those with `w dt << 1` untouched.
//!
//! Solving for `a_{n+1}` gives the effective matrix `S = M + (1 + alpha) gamma dt C +
//! (1 + alpha) beta dt^2 K`, constant for a fixed step: it is factorised once in
//! [`NewmarkStepper::new`]; [`NewmarkStepper::step`] does two matrix-vector products and one
//! factored solve, with no allocation. When the matrices are a band of half-bandwidth 3
//! without border rows (the one-way boom with Rayleigh damping, at least
//! [`crate::fe::linalg::SPLIT_MIN_ORDER`] DOFs), the step is [`super::band_step`]'s (SIMD
//! passes, `S` split into two twisted halves); with a few dense trailing rows (the coupled
//! boom) or fewer DOFs, [`crate::fe::linalg::banded`]'s contiguous kernels (`L D L^T`, fused
//! `C v + K u`); otherwise (modal damping: a dense `C`) the profile Cholesky.

use serde::Serialize;

use super::band_step::BandStep;
use super::drive::drive;
use super::stepper::FixedStepper;
use crate::error::{InputError, NumericalError};
use crate::fe::linalg::{
    BandVector, BandedBordered, BandedLdl, ProfileCholesky, SplitTwisted, SymmetricProfile,
};
use crate::fe::system::{LinearDynamics, SampledInput};

/// Newmark/HHT parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NewmarkParameters {
    /// HHT alpha, in [-1/3, 0] (0: plain Newmark).
    pub alpha: f64,
    /// Newmark beta.
    pub beta: f64,
    /// Newmark gamma.
    pub gamma: f64,
}

impl NewmarkParameters {
    /// Average acceleration: `beta = 1/4`, `gamma = 1/2`.
    pub fn average_acceleration() -> Self {
        Self::hht(0.0).expect("alpha = 0 is valid")
    }

    /// HHT-alpha with `gamma = 1/2 - alpha`, `beta = (1 - alpha)^2 / 4`.
    pub fn hht(alpha: f64) -> Result<Self, InputError> {
        if !(-1.0 / 3.0..=0.0).contains(&alpha) {
            return Err(InputError::invalid(
                crate::error::REQUEST,
                "hht_alpha",
                alpha,
                "HHT alpha must lie in [-1/3, 0]",
            ));
        }
        Ok(Self {
            alpha,
            beta: 0.25 * (1.0 - alpha) * (1.0 - alpha),
            gamma: 0.5 - alpha,
        })
    }
}

/// Default HHT alpha: damps modes with `w dt >~ 1` strongly, mode 1 at `w dt ~ 5e-3` by
/// about 1e-8 per cycle.
pub const DEFAULT_HHT_ALPHA: f64 = -0.1;

/// The factorised effective matrix with the step's buffers, in one of two storages (one
/// per stepper: the size difference of the variants does not matter).
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
enum Kernel {
    /// Band without border rows: the split twisted four-pass step of [`BandStep`].
    Band { step: BandStep },
    /// Bordered band (contiguous, padded).
    Banded {
        damping: BandedBordered,
        stiffness: BandedBordered,
        effective: BandedLdl,
        u_predicted: BandVector,
        v_predicted: BandVector,
        rhs: BandVector,
    },
    /// Any profile.
    Profile {
        effective: ProfileCholesky,
        u_predicted: Vec<f64>,
        v_predicted: Vec<f64>,
        rhs: Vec<f64>,
    },
}

/// The stepper: system, factorised effective matrix, state and preallocated buffers.
#[derive(Debug, Clone)]
pub struct NewmarkStepper {
    system: LinearDynamics,
    parameters: NewmarkParameters,
    dt: f64,
    kernel: Kernel,
    /// `M^-1 b`: the jump of the acceleration per unit jump of the input.
    mass_inverse_load: Vec<f64>,
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    s: f64,
    step_index: usize,
}

/// `u += dt v + b1 a + b2 a_new`, `v += g1 a + g a_new`, `a = a_new`, element-wise.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn update(u: &mut [f64], v: &mut [f64], a: &mut [f64], a_new: &[f64], c: [f64; 5]) {
    let [dt, b1, b2, g1, g] = c;
    for (((u, v), a), &an) in u.iter_mut().zip(v.iter_mut()).zip(a.iter_mut()).zip(a_new) {
        *u += dt * *v + b1 * *a + b2 * an;
        *v += g1 * *a + g * an;
        *a = an;
    }
}

/// `up = u + cu1 v + cu2 a`, `vp = v + cv a`, element-wise.
#[inline(always)]
fn predict(u: &[f64], v: &[f64], a: &[f64], up: &mut [f64], vp: &mut [f64], c: [f64; 3]) {
    let [cu1, cu2, cv] = c;
    for ((((&u, &v), &a), up), vp) in u.iter().zip(v).zip(a).zip(up.iter_mut()).zip(vp.iter_mut()) {
        *up = u + cu1 * v + cu2 * a;
        *vp = v + cv * a;
    }
}

/// The band kernels for `S` when `C`, `K` and `S` are bands of half-bandwidth 3 (with at
/// most a few border rows): the split twisted band step without border rows, else the
/// bordered band's; `None` for any other shape.
fn band_kernel(
    system: &LinearDynamics,
    s: &SymmetricProfile,
    name: &str,
) -> Result<Option<Kernel>, NumericalError> {
    let (Some(damping), Some(stiffness)) = (
        BandedBordered::from_profile(&system.damping),
        BandedBordered::from_profile(&system.stiffness),
    ) else {
        return Ok(None);
    };
    if let Some(split) = SplitTwisted::new(s, name)? {
        if let Some(step) = BandStep::new(&damping, &stiffness, &system.load, split) {
            return Ok(Some(Kernel::Band { step }));
        }
    }
    let Some(effective) = BandedLdl::new(s, name)? else {
        return Ok(None);
    };
    if damping.band_rows() != effective.band_rows()
        || stiffness.band_rows() != effective.band_rows()
    {
        return Ok(None);
    }
    let (band, border) = (effective.band_rows(), s.order() - effective.band_rows());
    Ok(Some(Kernel::Banded {
        damping,
        stiffness,
        effective,
        u_predicted: BandVector::zeros(band, border),
        v_predicted: BandVector::zeros(band, border),
        rhs: BandVector::zeros(band, border),
    }))
}

impl NewmarkStepper {
    /// Builds the stepper from rest (`u = v = 0`) with input `s0` (its right limit at t = 0):
    /// factorises `S` once and `M` once (for the initial acceleration `M^-1 b s0`).
    pub fn new(
        system: LinearDynamics,
        parameters: NewmarkParameters,
        dt: f64,
        s0: f64,
    ) -> Result<Self, NumericalError> {
        Self::build(system, parameters, dt, s0, true)
    }

    /// As [`NewmarkStepper::new`] but always on the general profile kernels (the reference
    /// the banded kernels are benchmarked and tested against).
    pub fn new_profile(
        system: LinearDynamics,
        parameters: NewmarkParameters,
        dt: f64,
        s0: f64,
    ) -> Result<Self, NumericalError> {
        Self::build(system, parameters, dt, s0, false)
    }

    fn build(
        system: LinearDynamics,
        parameters: NewmarkParameters,
        dt: f64,
        s0: f64,
        allow_banded: bool,
    ) -> Result<Self, NumericalError> {
        let n = system.dofs();
        let p = parameters;
        let mut s = system.mass.clone();
        let cd = (1.0 + p.alpha) * p.gamma * dt;
        let kd = (1.0 + p.alpha) * p.beta * dt * dt;
        s = SymmetricProfile::combine(1.0, &s, cd, &system.damping);
        s = SymmetricProfile::combine(1.0, &s, kd, &system.stiffness);
        let name = "Newmark effective matrix M + g dt C + b dt^2 K";
        let banded = if allow_banded {
            band_kernel(&system, &s, name)?
        } else {
            None
        };
        let kernel = match banded {
            Some(kernel) => kernel,
            None => Kernel::Profile {
                effective: s.cholesky(name)?,
                u_predicted: vec![0.0; n],
                v_predicted: vec![0.0; n],
                rhs: vec![0.0; n],
            },
        };
        let mut mass_inverse_load = system.load.clone();
        system
            .mass
            .cholesky("mass M")?
            .solve_in_place(&mut mass_inverse_load);
        let a = mass_inverse_load.iter().map(|x| x * s0).collect();
        Ok(Self {
            system,
            parameters,
            dt,
            kernel,
            mass_inverse_load,
            u: vec![0.0; n],
            v: vec![0.0; n],
            a,
            s: s0,
            step_index: 0,
        })
    }

    /// Sets the state (displacement, velocity) and makes the acceleration consistent with
    /// the current input: `a = M^-1 (b s - C v - K u)` (allocates: setup only).
    pub fn set_state(&mut self, u: &[f64], v: &[f64]) -> Result<(), NumericalError> {
        self.u.copy_from_slice(u);
        self.v.copy_from_slice(v);
        let sys = &self.system;
        let mut r: Vec<f64> = sys.load.iter().map(|b| b * self.s).collect();
        sys.damping.mul_vec_add(-1.0, v, &mut r);
        sys.stiffness.mul_vec_add(-1.0, u, &mut r);
        sys.mass.cholesky("mass M")?.solve_in_place(&mut r);
        self.a = r;
        Ok(())
    }

    /// Advances one step to `t + dt` with input `s_next` (the left limit at the new time).
    /// No allocation.
    pub fn step(&mut self, s_next: f64) {
        let p = self.parameters;
        let dt = self.dt;
        let ap = 1.0 + p.alpha;
        let predictor = [
            ap * dt,
            ap * dt * dt * (0.5 - p.beta),
            ap * dt * (1.0 - p.gamma),
        ];
        let load = ap * s_next - p.alpha * self.s;
        let corrector = [
            dt,
            dt * dt * (0.5 - p.beta),
            dt * dt * p.beta,
            dt * (1.0 - p.gamma),
            dt * p.gamma,
        ];
        let (u, v, a) = (&mut self.u, &mut self.v, &mut self.a);
        match &mut self.kernel {
            Kernel::Band { step } => step.step(load, (u, v, a), predictor, corrector),
            Kernel::Banded {
                damping,
                stiffness,
                effective,
                u_predicted,
                v_predicted,
                rhs,
            } => {
                let band = effective.band_rows();
                let (ub, uo) = u.split_at_mut(band);
                let (vb, vo) = v.split_at_mut(band);
                let (ab, ao) = a.split_at_mut(band);
                predict(
                    ub,
                    vb,
                    ab,
                    u_predicted.band_mut(),
                    v_predicted.band_mut(),
                    predictor,
                );
                predict(
                    uo,
                    vo,
                    ao,
                    u_predicted.border_mut(),
                    v_predicted.border_mut(),
                    predictor,
                );
                BandedBordered::negated_pair_product(
                    damping,
                    v_predicted,
                    stiffness,
                    u_predicted,
                    &self.system.load,
                    load,
                    rhs,
                );
                effective.solve_in_place(rhs);
                update(ub, vb, ab, rhs.band(), corrector);
                update(uo, vo, ao, rhs.border(), corrector);
            }
            Kernel::Profile {
                effective,
                u_predicted,
                v_predicted,
                rhs,
            } => {
                predict(u, v, a, u_predicted, v_predicted, predictor);
                for (r, b) in rhs.iter_mut().zip(&self.system.load) {
                    *r = b * load;
                }
                self.system.damping.mul_vec_add(-1.0, v_predicted, rhs);
                self.system.stiffness.mul_vec_add(-1.0, u_predicted, rhs);
                effective.solve_in_place(rhs);
                update(u, v, a, rhs, corrector);
            }
        }
        self.s = s_next;
        self.step_index += 1;
    }

    /// Whether the step runs on the bordered-band kernels (else the profile ones).
    pub fn uses_banded_kernels(&self) -> bool {
        matches!(self.kernel, Kernel::Band { .. } | Kernel::Banded { .. })
    }

    /// Applies a jump `ds` of the input at the current time: the acceleration jumps by
    /// `M^-1 b ds`, displacement and velocity are continuous. No allocation.
    pub fn jump(&mut self, ds: f64) {
        if ds != 0.0 {
            for (a, m) in self.a.iter_mut().zip(&self.mass_inverse_load) {
                *a += m * ds;
            }
            self.s += ds;
        }
    }

    /// Displacements u.
    pub fn displacement(&self) -> &[f64] {
        &self.u
    }

    /// Velocities u'.
    pub fn velocity(&self) -> &[f64] {
        &self.v
    }

    /// Accelerations u''.
    pub fn acceleration(&self) -> &[f64] {
        &self.a
    }

    /// Time of the current state, s.
    pub fn time(&self) -> f64 {
        self.step_index as f64 * self.dt
    }

    /// Steps taken.
    pub fn step_index(&self) -> usize {
        self.step_index
    }

    /// The system being integrated.
    pub fn system(&self) -> &LinearDynamics {
        &self.system
    }

    /// Mechanical energy `v^T M v / 2 + u^T K u / 2`, J (allocates: diagnostics only).
    pub fn energy(&self) -> f64 {
        let n = self.u.len();
        let mut mv = vec![0.0; n];
        let mut ku = vec![0.0; n];
        self.system.mass.mul_vec(&self.v, &mut mv);
        self.system.stiffness.mul_vec(&self.u, &mut ku);
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        0.5 * dot(&self.v, &mv) + 0.5 * dot(&self.u, &ku)
    }
}

/// Largest |displacement| (m or rad) accepted before the solution counts as diverged.
pub const DIVERGENCE_LIMIT: f64 = 1e6;

impl FixedStepper for NewmarkStepper {
    /// The DOF whose displacement is checked against [`DIVERGENCE_LIMIT`].
    type Watch = usize;

    fn dt(&self) -> f64 {
        self.dt
    }

    fn step_to(&mut self, s_left: f64) {
        self.step(s_left);
    }

    fn set_input(&mut self, s_right: f64) {
        self.jump(s_right - self.s);
    }

    fn check_step(&self, watch: usize) -> Result<(), String> {
        let x = self.u[watch];
        if x.is_finite() && x.abs() <= DIVERGENCE_LIMIT {
            Ok(())
        } else {
            Err(format!("DOF {watch} = {x}"))
        }
    }

    fn check_end(&self) -> Result<(), String> {
        match self.u.iter().position(|x| !x.is_finite()) {
            Some(i) => Err(format!("DOF {i} is not finite")),
            None => Ok(()),
        }
    }
}

/// Integrates from rest over the sampled input in the one loop [`drive()`], calling
/// `observe(k, stepper)` at every grid time (k = 0..=steps). `watch` is a DOF checked every
/// step: a non-finite value or one beyond [`DIVERGENCE_LIMIT`] stops the run with the time
/// and the step, as does a non-finite DOF at the end.
pub fn integrate(
    system: LinearDynamics,
    parameters: NewmarkParameters,
    input: &SampledInput,
    watch: usize,
    observe: impl FnMut(usize, &NewmarkStepper),
) -> Result<(), NumericalError> {
    let mut stepper = NewmarkStepper::new(system, parameters, input.dt, input.right[0])?;
    drive(&mut stepper, input, watch, observe)
}

#[cfg(test)]
mod tests {
    use super::super::band_step::SimdLevel;
    use super::*;

    use crate::fe::linalg::test_band as band;

    /// A band whose rows repeat with period 2 (a uniform mesh's, but for its last rows).
    fn periodic_band(n: usize, seed: f64) -> SymmetricProfile {
        let mut a = SymmetricProfile::zeros((0..n).map(|i| i.saturating_sub(3)).collect());
        for i in 0..n {
            let tip = if i + 2 >= n { 0.5 } else { 0.0 };
            a.add(i, i, 6.0 + ((i % 2) as f64 * seed).cos() + tip);
            for k in 1..=3 {
                if i >= k {
                    a.add(
                        i,
                        i - k,
                        0.4 * ((i % 2) as f64 * 0.37 * seed + k as f64).sin(),
                    );
                }
            }
        }
        a
    }

    /// The band step, at every instruction set this processor runs, is the
    /// unfused sequence (predict, pair product, split twisted solve, update): the same
    /// floating-point operations, so the same bits, with the coefficients from memory or,
    /// for the periodic blocks, from registers.
    #[test]
    fn the_band_step_is_the_unfused_sequence_bit_for_bit() {
        type Build = fn(usize, f64) -> SymmetricProfile;
        for level in SimdLevel::available() {
            for (build, periodic) in [(band as Build, false), (periodic_band as Build, true)] {
                for n in [27usize, 28, 29, 30, 31, 40, 61, 200, 801] {
                    let (c, k, s) = (build(n, 0.7), build(n, 1.3), build(n, 2.1));
                    let (cb, kb) = (
                        BandedBordered::from_profile(&c).unwrap(),
                        BandedBordered::from_profile(&k).unwrap(),
                    );
                    let split = SplitTwisted::new(&s, "S").unwrap().unwrap();
                    let load: Vec<f64> = (0..n).map(|i| (i as f64 * 0.9).sin() - 0.3).collect();
                    let mut five = BandStep::new(&cb, &kb, &load, split.clone())
                        .unwrap()
                        .with_level(level);
                    // block 1 is the pattern; a periodic band repeats it in every block but
                    // those holding the first rows and the last three
                    let blocks = n.div_ceil(8);
                    if periodic && n >= 40 {
                        assert!(five.regular_blocks() + 3 >= blocks, "n = {n}");
                    } else if !periodic {
                        assert_eq!(five.regular_blocks(), usize::from(blocks > 2), "n = {n}");
                    }
                    let init = |p: f64| (0..n).map(|i| (i as f64 * p).sin()).collect::<Vec<f64>>();
                    let (mut u1, mut v1, mut a1) = (init(0.3), init(0.5), init(0.8));
                    let (mut u2, mut v2, mut a2) = (u1.clone(), v1.clone(), a1.clone());
                    let predictor = [1e-3, 2.5e-7, 5e-4];
                    let corrector = [1e-3, 2.5e-7, 2.5e-7, 5e-4, 5e-4];
                    let (mut up, mut vp, mut rhs) = (
                        BandVector::zeros(n, 0),
                        BandVector::zeros(n, 0),
                        BandVector::zeros(n, 0),
                    );
                    for step in 0..5 {
                        let scale = 1.0 + step as f64;
                        five.step(scale, (&mut u1, &mut v1, &mut a1), predictor, corrector);
                        predict(&u2, &v2, &a2, up.band_mut(), vp.band_mut(), predictor);
                        BandedBordered::negated_pair_product(
                            &cb, &vp, &kb, &up, &load, scale, &mut rhs,
                        );
                        split.solve_in_place(rhs.band_mut());
                        update(&mut u2, &mut v2, &mut a2, rhs.band(), corrector);
                        for (x, y) in [(&u1, &u2), (&v1, &v2), (&a1, &a2)] {
                            let bits =
                                |z: &Vec<f64>| z.iter().map(|w| w.to_bits()).collect::<Vec<_>>();
                            assert_eq!(bits(x), bits(y), "{level:?}, n = {n}, step {step}");
                        }
                    }
                }
            }
        }
    }
}
