//! Our Newmark stepper on the peers' problem (`boomdyn::reference::PeerProblem`, the problem
//! of benches/peers/common.py) reproduces the NumPy peer's tip history.
//!
//! Reference values (tip at steps 100, 500, 1000, 5000 and the peak tip, m):
//! - `python3 benches/peers/numpy_banded_newmark.py tips-acceleration-form 40 400`: the
//!   same scheme solved for the acceleration, as we do (banded products);
//! - `python3 benches/peers/numpy_banded_newmark.py tips 40 400`: the timed peer, solved for
//!   the displacement, which recovers the acceleration as `4 (x_(n+1) - x_n) / dt^2 - ...`.
//!
//! The OpenSees peer (`opensees_newmark.py tips`) is checked against both and against us by
//! benches/peers/check_agreement.py (and tests/it/fe/peers.rs when openseespy is installed).

use boomdyn::reference::PeerProblem;

/// Rounding in these runs is set by the products `K u` (entries up to `E I 12 / h^3`
/// against a result of order `rho A h s`): it grows with the condition of `K`, as `N^4`.
/// Measured: same form 6.9e-13 m at 40 elements and 1.4e-9 m at 400 (4.7e-13 and 3.4e-9
/// against NumPy's earlier dense products); displacement form 2.6e-10 m and 4.9e-6 m (its
/// cancellation `4 (x_(n+1) - x_n) / dt^2` adds a factor). The bounds below are those
/// scalings with a factor 1.4-7 (same form) and 2-4 (displacement form) of margin; all stay
/// far below any modelling difference (the load definition alone moves the tip by O(1/N),
/// percent level).
fn conditioning(elements: usize) -> f64 {
    (elements as f64 / 40.0).powi(4)
}

/// Same scheme, same matrices, same unknown: only the order of rounding differs.
const SAME_FORM_TOLERANCE_AT_40: f64 = 1e-12;

/// Against the displacement form.
const DISPLACEMENT_FORM_TOLERANCE_AT_40: f64 = 1e-9;

type Tips = [(usize, [f64; 5]); 2];

const NUMPY_ACCELERATION_FORM: Tips = [
    (
        40,
        [
            -0.059343705148029405,
            -0.13414052003026497,
            0.13799046452367328,
            -0.008397122741617115,
            -0.21960051518847415,
        ],
    ),
    (
        400,
        [
            -0.05934345586455936,
            -0.13414103080682283,
            0.13799106700666366,
            -0.008397148828706761,
            -0.219601592217689,
        ],
    ),
];

const NUMPY_DISPLACEMENT_FORM: Tips = [
    (
        40,
        [
            -0.05934370514894482,
            -0.13414052028820664,
            0.13799046473201415,
            -0.008397122629735373,
            -0.21960051530621705,
        ],
    ),
    (
        400,
        [
            -0.05934342570003067,
            -0.1341361316437264,
            0.137987552904259,
            -0.008399112276442914,
            -0.21959934268865233,
        ],
    ),
];

fn our_tips(elements: usize) -> [f64; 5] {
    let problem = PeerProblem { elements };
    let mut stepper = problem.stepper().unwrap();
    assert!(stepper.uses_banded_kernels());
    let tip = problem.run(&mut stepper);
    let peak = tip
        .iter()
        .copied()
        .fold(0.0f64, |m, x| if x.abs() > m.abs() { x } else { m });
    [tip[100], tip[500], tip[1000], tip[5000], peak]
}

#[test]
fn newmark_tip_matches_the_numpy_peer() {
    for ((elements, same), (_, displacement)) in
        NUMPY_ACCELERATION_FORM.iter().zip(&NUMPY_DISPLACEMENT_FORM)
    {
        let got = our_tips(*elements);
        for ((g, a), d) in got.iter().zip(same).zip(displacement) {
            assert!(
                (g - a).abs() < SAME_FORM_TOLERANCE_AT_40 * conditioning(*elements),
                "{elements} elements: {g} vs NumPy (acceleration form) {a}"
            );
            assert!(
                (g - d).abs() < DISPLACEMENT_FORM_TOLERANCE_AT_40 * conditioning(*elements),
                "{elements} elements: {g} vs NumPy (displacement form) {d}"
            );
        }
    }
}
