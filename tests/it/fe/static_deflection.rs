//! Static deflections of the FE cantilever: Hermite elements are nodally exact for a tip load
//! (`P L^3 / (3 E I)`) and, with the consistent load vector, for a uniform load such as the
//! self-weight (`q L^4 / (8 E I)`), at any number of elements.

use boomdyn::model::GRAVITY;
use boomdyn::reference::UniformCantilever;

/// Rounding of a banded Cholesky solve with condition number up to ~1e8 (40 elements).
const NODAL_EXACTNESS: f64 = 1e-9;

#[test]
fn tip_load_gives_p_l3_over_3ei() {
    for beam in [UniformCantilever::type_a(), UniformCantilever::type_b()] {
        for n in [1, 3, 10, 40] {
            let mesh = beam.mesh(n);
            let assembled = mesh.assemble();
            let p = -250.0;
            let mut f = vec![0.0; mesh.dofs()];
            f[mesh.tip_dof()] = p;
            let u = assembled.static_deflection(&f).unwrap();
            let want = beam.tip_deflection_under_tip_load(p);
            let got = u[mesh.tip_dof()];
            assert!(
                ((got - want) / want).abs() <= NODAL_EXACTNESS,
                "{n} elements: {got} vs {want}"
            );
        }
    }
}

#[test]
fn self_weight_gives_q_l4_over_8ei() {
    for beam in [UniformCantilever::type_a(), UniformCantilever::type_b()] {
        for n in [1, 4, 40] {
            let mesh = beam.mesh(n);
            let q = -beam.section.mass_per_length() * GRAVITY;
            let u = mesh
                .assemble()
                .static_deflection(&mesh.uniform_load(q))
                .unwrap();
            let want = beam.tip_deflection_under_uniform_load(q);
            let got = u[mesh.tip_dof()];
            assert!(
                ((got - want) / want).abs() <= NODAL_EXACTNESS,
                "{n} elements: {got} vs {want}"
            );
        }
    }
    // the paper's figure: 0.544 m (type A), 0.266 m (type B), PHYSICS.md
    let sag = UniformCantilever::type_a().tip_deflection_under_uniform_load(
        UniformCantilever::type_a().section.mass_per_length() * GRAVITY,
    );
    assert!((sag - 0.544).abs() < 5e-4, "{sag}");
}
