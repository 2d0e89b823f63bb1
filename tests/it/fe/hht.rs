//! HHT-alpha with alpha < 0 damps the modes with `w dt >> 1` and leaves mode 1 (`w dt ~ 5e-3`)
//! alone; Newmark average acceleration (alpha = 0) damps neither. Measured on the undamped
//! beam started in a mix of mode 1 and the highest mode, by each mode's energy
//! `(q'^2 + w^2 q^2) / 2`, `q = phi^T M u`.

use boomdyn::fe::{beam_modes, LinearDynamics, NewmarkParameters, NewmarkStepper};
use boomdyn::reference::UniformCantilever;

/// HHT alpha under test (the middle of [-1/3, 0]).
const ALPHA: f64 = -0.15;

/// The highest mode must lose at least this fraction of its energy under HHT: at `w dt` in
/// the hundreds HHT's spectral radius is about (1 + alpha)/(1 - alpha) = 0.74 per step.
const HIGH_MODE_MIN_LOSS: f64 = 0.999;

/// Mode 1 may lose at most this much energy over 10 periods under HHT (its numerical
/// damping is of order alpha (w dt)^2 per cycle, about 1e-5).
const MODE_1_MAX_LOSS: f64 = 1e-3;

/// Under Newmark both energies are kept to rounding over the run (modes are uncoupled).
const NEWMARK_KEEPS: f64 = 1e-8;

fn modal_energies(parameters: NewmarkParameters) -> (f64, f64) {
    let beam = UniformCantilever::type_a();
    let mesh = beam.mesh(40);
    let a = mesh.assemble();
    let modes = beam_modes(&a).unwrap();
    let n = mesh.dofs();
    let high = n - 1;
    let (phi1, phih) = (&modes.basis.shapes[0], &modes.basis.shapes[high]);
    let (w1, wh) = (
        modes.basis.angular_frequency[0],
        modes.basis.angular_frequency[high],
    );
    // same initial energy in both modes: amplitude 1/w
    let u0: Vec<f64> = (0..n).map(|i| phi1[i] / w1 + phih[i] / wh).collect();
    let mass = a.mass.clone();
    let system = LinearDynamics {
        dof_lengths: a.mesh.dof_lengths(),
        damping: a.mass.zeros_like(),
        mass: a.mass,
        stiffness: a.stiffness,
        load: vec![0.0; n],
    };
    let dt = 1e-3;
    let steps = (10.0 * 2.0 * std::f64::consts::PI / w1 / dt).ceil() as usize;
    let mut s = NewmarkStepper::new(system, parameters, dt, 0.0).unwrap();
    s.set_state(&u0, &vec![0.0; n]).unwrap();
    let energy = |s: &NewmarkStepper, phi: &[f64], w: f64| {
        let mut mu = vec![0.0; n];
        let mut mv = vec![0.0; n];
        mass.mul_vec(s.displacement(), &mut mu);
        mass.mul_vec(s.velocity(), &mut mv);
        let q: f64 = phi.iter().zip(&mu).map(|(a, b)| a * b).sum();
        let qd: f64 = phi.iter().zip(&mv).map(|(a, b)| a * b).sum();
        0.5 * (qd * qd + w * w * q * q)
    };
    let (e1, eh) = (energy(&s, phi1, w1), energy(&s, phih, wh));
    for _ in 0..steps {
        s.step(0.0);
    }
    (energy(&s, phi1, w1) / e1, energy(&s, phih, wh) / eh)
}

#[test]
fn hht_damps_the_highest_mode_but_not_mode_1() {
    let (r1, rh) = modal_energies(NewmarkParameters::hht(ALPHA).unwrap());
    assert!(
        1.0 - rh >= HIGH_MODE_MIN_LOSS,
        "highest mode kept {rh:e} of its energy"
    );
    assert!(1.0 - r1 <= MODE_1_MAX_LOSS, "mode 1 lost {:e}", 1.0 - r1);
    assert!(r1 <= 1.0 + NEWMARK_KEEPS, "HHT never adds energy: {r1}");
}

#[test]
fn newmark_damps_neither() {
    let (r1, rh) = modal_energies(NewmarkParameters::average_acceleration());
    assert!(
        (r1 - 1.0).abs() <= NEWMARK_KEEPS,
        "mode 1 energy ratio {r1}"
    );
    assert!(
        (rh - 1.0).abs() <= NEWMARK_KEEPS,
        "highest mode energy ratio {rh}"
    );
}
