//! Newmark average acceleration conserves the energy `v^T M v / 2 + u^T K u / 2` of an
//! undamped linear system exactly (the trapezoidal rule is symplectic and, for a quadratic
//! energy, conservative): over 100 periods of mode 1 the relative drift is rounding only.

use boomdyn::fe::{LinearDynamics, NewmarkParameters, NewmarkStepper};
use boomdyn::reference::UniformCantilever;

/// Issue 3's limit; rounding accumulates to about 1e-13 over the 1.2e5 steps.
const ENERGY_DRIFT: f64 = 1e-9;

#[test]
fn undamped_energy_drift_over_100_periods() {
    let beam = UniformCantilever::type_a();
    let mesh = beam.mesh(40);
    let assembled = mesh.assemble();
    // initial shape: static deflection under a tip load (excites every mode with tip motion)
    let mut f = vec![0.0; mesh.dofs()];
    f[mesh.tip_dof()] = 10.0;
    let u0 = assembled.static_deflection(&f).unwrap();
    let system = LinearDynamics {
        damping: assembled.mass.zeros_like(),
        mass: assembled.mass,
        stiffness: assembled.stiffness,
        load: vec![0.0; mesh.dofs()],
        dof_lengths: mesh.dof_lengths(),
    };
    let dt = 1e-3;
    let period = 2.0 * std::f64::consts::PI / beam.angular_frequency(1);
    let steps = (100.0 * period / dt).ceil() as usize;
    let mut s =
        NewmarkStepper::new(system, NewmarkParameters::average_acceleration(), dt, 0.0).unwrap();
    s.set_state(&u0, &vec![0.0; mesh.dofs()]).unwrap();
    let e0 = s.energy();
    assert!(e0 > 0.0);
    let mut worst: f64 = 0.0;
    for k in 1..=steps {
        s.step(0.0);
        if k % 97 == 0 || k == steps {
            worst = worst.max((s.energy() - e0).abs() / e0);
        }
    }
    // the motion really happened: the tip has left its initial position
    assert!((s.displacement()[mesh.tip_dof()] - u0[mesh.tip_dof()]).abs() > 1e-6);
    assert!(worst <= ENERGY_DRIFT, "relative energy drift {worst:e}");
}
