//! `u = K^-1 f` for the clamped uniform Hermite cantilever by statics (the flexibility form
//! of `K`), in O(n) and without the `(L / h)^4` loss of digits of a factorised `K`.
//!
//! The cantilever is statically determinate, and Hermite cubic elements loaded at their nodes
//! reproduce the Euler-Bernoulli beam exactly at the nodes (the paper's eq. 9 with `q` a sum of
//! point forces and couples: the exact deflection is cubic between nodes, so it lies in the
//! element space). With the nodal forces `F_k` (conjugate to `w_k`) and couples `C_k`
//! (conjugate to `theta_k`), k = 1..=N at `x_k = k h`, the bending moment in element `e`
//! (nodes `e`, `e + 1`) is linear,
//!
//! `M(x) = sum_(k > e) [F_k (x_k - x) + C_k]`, so from the tip:
//! `S_e = S_(e+1) + F_(e+1)` (shear), `M_b(e) = M_a(e+1) + C_(e+1)` (moment at `x_(e+1)`),
//! `M_a(e) = M_b(e) + h S_e` (moment at `x_e`),
//!
//! and `E I w'' = M` integrates from the clamp (`w_0 = theta_0 = 0`):
//!
//! `theta_(e+1) = theta_e + h (M_a + M_b) / (2 E I)`,
//! `w_(e+1) = w_e + h theta_e + h^2 (2 M_a + M_b) / (6 E I)`.
//!
//! Every step is a running sum: for a smooth load (a low mode's inertia `M phi`) the sums do
//! not cancel and `u` is accurate to a few ulps times `log N`. The factorised `K` (entries
//! `E I / h^3`, a smooth `u` seeing a condition number of order `(L / h)^4`, 1e16 at 10 000
//! elements) loses about `eps (L / h)^3` of a low mode's shape to rounding noise, which the
//! Rayleigh quotient's curvatures then amplify (issue 11, item 6).

/// The flexibility solve of a clamped uniform cantilever mesh (see the module doc).
#[derive(Debug, Clone, Copy)]
pub struct CantileverFlexibility {
    elements: usize,
    element_length: f64,
    inverse_bending_stiffness: f64,
}

impl CantileverFlexibility {
    /// For the `K` of a uniform clamped mesh of `elements` elements of length
    /// `element_length` (m) and bending stiffness `bending_stiffness` (E I, N m^2).
    pub fn new(elements: usize, element_length: f64, bending_stiffness: f64) -> Self {
        assert!(elements >= 1, "a mesh needs at least one element");
        Self {
            elements,
            element_length,
            inverse_bending_stiffness: 1.0 / bending_stiffness,
        }
    }

    /// Order of `K` (2 N).
    pub fn order(&self) -> usize {
        2 * self.elements
    }

    /// Solves `K u = f` in place (`f = [F_1, C_1, F_2, C_2, ...]` in, `u = [w_1, theta_1,
    /// ...]` out); no allocation.
    pub fn solve_in_place(&self, f: &mut [f64]) {
        assert_eq!(f.len(), self.order(), "load length");
        let h = self.element_length;
        // from the tip: f[2e], f[2e + 1] <- M_a(e), M_b(e)
        let (mut shear, mut moment_a) = (0.0, 0.0);
        for e in (0..self.elements).rev() {
            let (force, couple) = (f[2 * e], f[2 * e + 1]);
            shear += force;
            let moment_b = moment_a + couple;
            moment_a = moment_b + h * shear;
            f[2 * e] = moment_a;
            f[2 * e + 1] = moment_b;
        }
        // from the clamp: f[2e], f[2e + 1] <- w_(e+1), theta_(e+1)
        let c = self.inverse_bending_stiffness;
        let (mut w, mut theta) = (0.0, 0.0);
        for e in 0..self.elements {
            let (moment_a, moment_b) = (f[2 * e], f[2 * e + 1]);
            w += h * theta + h * h * c * (2.0 * moment_a + moment_b) / 6.0;
            theta += h * c * (moment_a + moment_b) / 2.0;
            f[2 * e] = w;
            f[2 * e + 1] = theta;
        }
    }
}
