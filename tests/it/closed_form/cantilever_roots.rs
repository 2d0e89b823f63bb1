//! Roots of the cantilever frequency equation `cos(bL) cosh(bL) = -1` (PHYSICS.md; the paper
//! prints `= 1`, eq. 24-26): the first five against tabulated values, the first thirty against
//! the equation itself and its asymptote `(i - 1/2) pi`.

use boomdyn::closed_form::cantilever_root;

/// Tabulated roots carry 8 decimals: agreement to 1e-8 is all they can show.
const TABLE_TOLERANCE: f64 = 1e-8;
/// `cos x + 1/cosh x` at a root: a few ulps of the O(1) terms.
const EQUATION_TOLERANCE: f64 = 1e-14;

#[test]
fn first_five_roots_match_the_table() {
    let table = [
        1.875_104_07,
        4.694_091_13,
        7.854_757_44,
        10.995_540_73,
        14.137_168_39,
    ];
    for (i, want) in table.iter().enumerate() {
        let got = cantilever_root(i + 1).unwrap();
        assert!(
            (got - want).abs() < TABLE_TOLERANCE,
            "root {}: {got} vs {want}",
            i + 1
        );
    }
}

#[test]
fn roots_up_to_thirty_solve_the_equation_and_approach_the_asymptote() {
    let pi = std::f64::consts::PI;
    let mut previous_gap = f64::INFINITY;
    for i in 1..=30 {
        let x = cantilever_root(i).unwrap();
        // the stable form of cos x cosh x + 1 = 0
        let residual = x.cos() + 1.0 / x.cosh();
        assert!(
            residual.abs() < EQUATION_TOLERANCE,
            "root {i}: residual {residual}"
        );
        let asymptote = (i as f64 - 0.5) * pi;
        let gap = (x - asymptote).abs();
        // from cos x = -1/cosh x ~ -2 e^-x: gap ~ 2 e^-x / |sin x|, within 10 % of 2 e^-(i-1/2)pi
        assert!(
            gap <= 2.2 * (-asymptote).exp() + 1e-13,
            "root {i}: gap {gap}"
        );
        // monotone approach, until the gap falls below the rounding of x itself
        assert!(gap <= previous_gap.max(1e-13), "root {i}: gap grew");
        previous_gap = gap;
        assert!(
            x > (i as f64 - 1.0) * pi && x < i as f64 * pi,
            "root {i} outside its bracket"
        );
    }
}
