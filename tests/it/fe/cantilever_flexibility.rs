//! The clamped cantilever's `K^-1` by statics (`fe::linalg::cantilever_flexibility`): it
//! inverts the assembled Hermite stiffness and gives `P L^3 / (3 E I)` for a tip force.

use boomdyn::fe::linalg::CantileverFlexibility;
use boomdyn::fe::{BeamMesh, MassKind};
use boomdyn::model::BeamSection;

/// Rounding of a product and a solve of order ~50 with entries of mixed scale.
const RESIDUAL_TOLERANCE: f64 = 1e-11;
/// Ten running sums of positive terms: a few ulps.
const STATICS_TOLERANCE: f64 = 1e-14;

fn mesh(elements: usize) -> BeamMesh {
    BeamMesh {
        length: 5.0,
        elements,
        section: BeamSection {
            youngs_modulus: 6.9e10,
            density: 2700.0,
            area: 1.61e-3,
            second_moment_of_area: 0.887e-7,
        },
        mass_kind: MassKind::Consistent,
    }
}

#[test]
fn the_solve_inverts_the_assembled_stiffness() {
    for elements in [1, 2, 7, 25] {
        let mesh = mesh(elements);
        let beam = mesh.assemble();
        let flex = CantileverFlexibility::new(
            mesh.elements,
            mesh.element_length(),
            mesh.section.bending_stiffness(),
        );
        let n = mesh.dofs();
        // an arbitrary load (forces and couples of mixed sign)
        let f: Vec<f64> = (0..n)
            .map(|i| (0.9 * i as f64).sin() + if i % 2 == 1 { 0.3 } else { -0.1 })
            .collect();
        let mut u = f.clone();
        flex.solve_in_place(&mut u);
        let mut ku = vec![0.0; n];
        beam.stiffness.mul_vec(&u, &mut ku);
        let scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (a, b) in ku.iter().zip(&f) {
            assert!(
                (a - b).abs() <= RESIDUAL_TOLERANCE * scale,
                "{elements} elements: K u = {a} vs f = {b}"
            );
        }
    }
}

#[test]
fn a_tip_force_gives_p_l_cubed_over_3_e_i() {
    let mesh = mesh(10);
    let mut f = vec![0.0; mesh.dofs()];
    f[mesh.tip_dof()] = 100.0;
    CantileverFlexibility::new(
        mesh.elements,
        mesh.element_length(),
        mesh.section.bending_stiffness(),
    )
    .solve_in_place(&mut f);
    let want = 100.0 * 5.0f64.powi(3) / (3.0 * mesh.section.bending_stiffness());
    assert!((f[mesh.tip_dof()] - want).abs() <= STATICS_TOLERANCE * want);
}
