//! The Hermite beam element: symmetric matrices, positive-definite mass, and exactly two
//! zero-energy modes of a free element (rigid translation and rigid rotation).

use boomdyn::fe::{element_mass, element_stiffness, ElementVector, MassKind};
use boomdyn::reference::UniformCantilever;

/// Relative rounding of the element entries (products of a few numbers).
const ROUNDING: f64 = 1e-13;

/// Eigenvalues below this fraction of the largest count as zero: far above rounding
/// (1e-16 relative), far below the smallest non-zero eigenvalue (about 1e-3 of the largest
/// for these element lengths).
const ZERO_EIGENVALUE: f64 = 1e-10;

fn lengths() -> [f64; 3] {
    [0.05, 0.125, 1.0]
}

#[test]
fn element_matrices_are_symmetric() {
    let s = UniformCantilever::type_a().section;
    for h in lengths() {
        let k = element_stiffness(&s, h);
        let scale = k.amax();
        assert!((k - k.transpose()).amax() <= ROUNDING * scale);
        for kind in [MassKind::Consistent, MassKind::Lumped] {
            let m = element_mass(&s, h, kind);
            assert!((m - m.transpose()).amax() <= ROUNDING * m.amax());
        }
    }
}

#[test]
fn element_mass_is_positive_definite() {
    let s = UniformCantilever::type_a().section;
    for h in lengths() {
        for kind in [MassKind::Consistent, MassKind::Lumped] {
            let m = element_mass(&s, h, kind);
            let eig = m.symmetric_eigenvalues();
            assert!(eig.min() > 0.0, "{kind:?}, h = {h}: {eig}");
            assert!(m.cholesky().is_some());
        }
    }
}

#[test]
fn free_element_has_exactly_two_zero_energy_modes() {
    let s = UniformCantilever::type_b().section;
    for h in lengths() {
        let k = element_stiffness(&s, h);
        let eig = k.symmetric_eigenvalues();
        let largest = eig.amax();
        let zeros = eig
            .iter()
            .filter(|l| l.abs() <= ZERO_EIGENVALUE * largest)
            .count();
        assert_eq!(zeros, 2, "h = {h}: eigenvalues {eig}");
        assert!(
            eig.min() >= -ZERO_EIGENVALUE * largest,
            "no negative energy"
        );
        // and they are the rigid motions: translation, and rotation about the first node
        let translation = ElementVector::new(1.0, 0.0, 1.0, 0.0);
        let rotation = ElementVector::new(0.0, 1.0, h, 1.0);
        for r in [translation, rotation] {
            assert!(
                (k * r).amax() <= ROUNDING * largest * r.amax(),
                "h = {h}: k r = {}",
                k * r
            );
        }
    }
}
