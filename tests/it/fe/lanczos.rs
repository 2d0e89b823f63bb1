//! The one modal path of every mesh (issue 14): shift-invert Lanczos with `K^-1` by statics
//! (`fe::eigen::lanczos`, `fe::linalg::cantilever_flexibility`), checked against the dense
//! eigensolver (the oracle) and against the closed form `cos bL cosh bL = -1` up to the
//! element cap; and the cap's accuracy (issue 11, item 6: the factorised `K` lost mode 1 to
//! +1.2e-4 and put mode 2 below the exact value at 10 000 elements).

use boomdyn::fe::{beam_modes, beam_modes_lowest, DampingModel, SampledInput};
use boomdyn::fe::{integrate_modal, retained_modes};
use boomdyn::fe::{DampedBoom, MAX_ELEMENTS};
use boomdyn::reference::UniformCantilever;

/// Lanczos and the dense oracle refine each frequency by the same Rayleigh quotient; the
/// oracle's shapes carry the rounding of its factorised `K` (it grows like `eps (L / h)^4`),
/// whose square enters its quotient: measured 2.5e-15 at 400 elements.
const ORACLE_FREQUENCY_TOLERANCE: f64 = 1e-12;
/// Tip shapes and participations (mass-normalised, same sign rule) of the two solvers: the
/// oracle's rounding, measured 7e-9 relative at 400 elements, far below the FE error.
const ORACLE_SHAPE_TOLERANCE: f64 = 1e-7;
/// Issue 3's limits at 40 elements for modes 1, 2, 3 (the FE discretisation error).
const LIMITS_AT_40: [f64; 3] = [5e-8, 2e-7, 2e-6];
/// Frequencies at any mesh against the closed form, beyond the FE error scaled from 40
/// elements as `h^4`: the rounding of the Rayleigh quotient (curvatures from differences
/// that lose `(L / h)^2`, 1e-8 at the cap, summed in quadrature: measured 1e-15) and of the
/// closed-form roots. The factorised `K` missed this by 1.2e-4 at the cap.
const ROUNDING_FLOOR: f64 = 1e-12;
/// Convergence from above is asymptotic: the FE error at N elements may exceed the 40-element
/// error scaled by `(40 / N)^4` by this factor (pre-asymptotic modes converge at order >= 3.5).
const SCALING_ALLOWANCE: f64 = 2.0;

fn relative_errors(elements: usize, count: usize) -> Vec<f64> {
    let c = UniformCantilever::type_a();
    let modes = beam_modes_lowest(&c.mesh(elements).assemble(), count).unwrap();
    assert_eq!(modes.modes.len(), count);
    (1..=count)
        .map(|i| {
            let exact = c.angular_frequency(i);
            (modes.modes[i - 1].angular_frequency - exact) / exact
        })
        .collect()
}

#[test]
fn lanczos_modes_match_the_dense_oracle() {
    for elements in [3, 40, 120, 400] {
        let beam = UniformCantilever::type_a().mesh(elements).assemble();
        let dense = beam_modes(&beam).unwrap();
        let count = 12.min(2 * elements);
        let low = beam_modes_lowest(&beam, count).unwrap();
        assert_eq!(low.modes.len(), count);
        let mut worst = (0.0f64, 0.0f64);
        for (a, b) in low.modes.iter().zip(&dense.modes) {
            let rel = (a.angular_frequency - b.angular_frequency).abs() / b.angular_frequency;
            let shape = (a.tip_shape - b.tip_shape).abs() / b.tip_shape.abs();
            worst = (worst.0.max(rel), worst.1.max(shape));
            assert!(
                rel < ORACLE_FREQUENCY_TOLERANCE,
                "{elements} el., mode {}: {rel:e}",
                a.index
            );
            assert!(
                shape < ORACLE_SHAPE_TOLERANCE,
                "{elements} el., mode {}: tip {} vs {}",
                a.index,
                a.tip_shape,
                b.tip_shape
            );
            let g = (a.participation - b.participation).abs() / b.participation.abs();
            assert!(
                g < ORACLE_SHAPE_TOLERANCE,
                "{elements} el., mode {}: participation",
                a.index
            );
        }
        println!(
            "{elements} elements: worst frequency {:e}, tip shape {:e}",
            worst.0, worst.1
        );
    }
}

#[test]
fn frequencies_at_40_elements_match_the_closed_form() {
    let e = relative_errors(40, 3);
    for (i, (&err, &limit)) in e.iter().zip(&LIMITS_AT_40).enumerate() {
        assert!(
            err >= 0.0,
            "mode {}: consistent mass converges from above",
            i + 1
        );
        assert!(
            err <= limit,
            "mode {}: rel. error {err:e} > {limit:e}",
            i + 1
        );
    }
}

#[test]
fn errors_scale_as_h4_up_to_the_element_cap() {
    let count = 10;
    let at_40 = relative_errors(40, count);
    for elements in [400, 4000, MAX_ELEMENTS] {
        let e = relative_errors(elements, count);
        let scale = (40.0 / elements as f64).powi(4);
        for (i, (&err, &coarse)) in e.iter().zip(&at_40).enumerate() {
            let bound = SCALING_ALLOWANCE * coarse * scale + ROUNDING_FLOOR;
            println!(
                "{elements} el. mode {}: {err:+.3e} (bound {bound:.3e})",
                i + 1
            );
            assert!(
                err.abs() <= bound,
                "{elements} elements, mode {}: rel. error {err:e} > {bound:e}",
                i + 1
            );
        }
    }
}

#[test]
fn the_static_tip_under_uniform_load_is_exact_at_the_cap() {
    let c = UniformCantilever::type_a();
    let mesh = c.mesh(MAX_ELEMENTS);
    let beam = mesh.assemble();
    let q = -100.0;
    let u = beam.static_deflection(&mesh.uniform_load(q)).unwrap();
    let want = c.tip_deflection_under_uniform_load(q);
    let rel = (u[mesh.tip_dof()] - want).abs() / want.abs();
    assert!(
        rel <= ROUNDING_FLOOR,
        "tip {} vs {want}: {rel:e}",
        u[mesh.tip_dof()]
    );
}

/// The modal path's tip at the cap against a 400-element mesh (their modes differ by the FE
/// error, 3e-13 relative at 400 elements, and the static correction by as little): the
/// wrong modes and static share of the factorised `K` showed here at percent level.
const MESH_AGREEMENT: f64 = 1e-8;

#[test]
fn the_modal_transient_at_the_cap_agrees_with_a_coarser_mesh() {
    let dt = 1e-3;
    let steps = 3000;
    let input: Vec<f64> = (0..=steps)
        .map(|k| if (1..90).contains(&k) { 10.0 } else { 0.0 })
        .collect();
    let sampled = SampledInput::continuous(dt, input);
    let tip = |elements: usize| {
        let boom = DampedBoom::new(
            UniformCantilever::type_a().mesh(elements),
            DampingModel::default(),
            0.12,
        )
        .unwrap();
        let modes = retained_modes(&boom, dt);
        (modes, integrate_modal(&boom, modes, &sampled).unwrap())
    };
    let (m_coarse, coarse) = tip(400);
    let (m_fine, fine) = tip(MAX_ELEMENTS);
    assert_eq!(m_coarse, m_fine, "the same retained modes");
    let peak = coarse.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let worst = coarse
        .iter()
        .zip(&fine)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    println!("{m_fine} modes: worst {:e} of peak", worst / peak);
    assert!(peak > 0.01, "peak tip {peak}");
    assert!(
        worst <= MESH_AGREEMENT * peak,
        "worst {worst} vs peak {peak}"
    );
}

fn fe_warnings(elements: usize, solver: &str) -> Vec<String> {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args([
            "run",
            "--method",
            "fe",
            "--format",
            "json",
            "--duration",
            "0.05",
        ])
        .args(["--dt", "0.001", "--solver", solver, "--elements"])
        .arg(elements.to_string())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    v["fe"]["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap().to_string())
        .collect()
}

#[test]
fn a_full_fe_run_above_the_accurate_mesh_warns_and_the_modal_path_does_not() {
    use boomdyn::fe::FULL_FE_ACCURATE_ELEMENTS;
    let rounding = |w: &Vec<String>| w.iter().any(|s| s.contains("rounding"));
    assert!(!rounding(&fe_warnings(
        FULL_FE_ACCURATE_ELEMENTS,
        "newmark"
    )));
    assert!(rounding(&fe_warnings(
        FULL_FE_ACCURATE_ELEMENTS + 1,
        "newmark"
    )));
    assert!(!rounding(&fe_warnings(
        2 * FULL_FE_ACCURATE_ELEMENTS,
        "modal"
    )));
}

/// The diagnosis of issue 11 item 6, printed (run with `--ignored --nocapture`): Lanczos
/// with `K^-1` from the factorised `K` against `K^-1` by statics, relative errors of modes
/// 1-3 before (Ritz value) and after the Rayleigh quotient, and the two solves' static
/// deflections under a smooth load (`M` times a parabola).
#[test]
#[ignore = "diagnostic table, asserts nothing"]
fn diagnose_the_factorised_stiffness_against_statics() {
    use boomdyn::fe::eigen::lowest_modes;
    use boomdyn::fe::linalg::CantileverFlexibility;
    let c = UniformCantilever::type_a();
    let exact: Vec<f64> = (1..=3).map(|i| c.angular_frequency(i)).collect();
    for elements in [40usize, 400, 1000, 4000, 10_000, 20_000] {
        let beam = c.mesh(elements).assemble();
        let n = beam.mass.order();
        let chol = beam.stiffness.cholesky("K").unwrap();
        let flex = CantileverFlexibility::new(
            beam.mesh.elements,
            beam.mesh.element_length(),
            beam.mesh.section.bending_stiffness(),
        );
        type Solve<'a> = &'a dyn Fn(&mut [f64]);
        let solves: [(&str, Solve); 2] = [
            ("factorised K", &|b: &mut [f64]| chol.solve_in_place(b)),
            ("statics", &|b: &mut [f64]| flex.solve_in_place(b)),
        ];
        for (name, solve) in solves {
            let basis = lowest_modes(solve, &beam.mass, 10).unwrap();
            let mut m_phi = vec![0.0; n];
            let line: Vec<String> = (0..3)
                .map(|i| {
                    let phi = &basis.shapes[i];
                    beam.mass.mul_vec(phi, &mut m_phi);
                    let mm: f64 = phi.iter().zip(&m_phi).map(|(a, b)| a * b).sum();
                    let rq = (2.0 * beam.mesh.strain_energy(phi) / mm).sqrt();
                    let raw = basis.angular_frequency[i];
                    format!(
                        "mode {}: {:+.2e} -> {:+.2e}",
                        i + 1,
                        (raw - exact[i]) / exact[i],
                        (rq - exact[i]) / exact[i]
                    )
                })
                .collect();
            println!("{elements:6} el., {name:12}: {}", line.join(", "));
        }
        let x: Vec<f64> = (0..n)
            .map(|i| {
                if i % 2 == 0 {
                    ((i / 2 + 1) as f64 / elements as f64).powi(2)
                } else {
                    0.0
                }
            })
            .collect();
        let mut u_chol = vec![0.0; n];
        beam.mass.mul_vec(&x, &mut u_chol);
        let mut u_flex = u_chol.clone();
        chol.solve_in_place(&mut u_chol);
        flex.solve_in_place(&mut u_flex);
        let tip = u_flex[beam.mesh.tip_dof()].abs();
        let worst = u_chol
            .iter()
            .zip(&u_flex)
            .step_by(2)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        println!(
            "{elements:6} el., static deflection: max |w_K - w_statics| = {:.2e} of the tip",
            worst / tip
        );
    }
}
