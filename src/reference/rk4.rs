//! Classical fourth-order Runge-Kutta for `x' = f(t, x)`, a deliberately plain, independent
//! check of the exact solvers (global error O(h^4)).

/// Integrates `x' = f(t, x)` from `t0` over `steps` steps of `h`, calling `record(t, x)` at
/// the start and after each step.
pub fn integrate<F, R>(mut f: F, t0: f64, x0: &[f64], h: f64, steps: usize, mut record: R)
where
    F: FnMut(f64, &[f64], &mut [f64]),
    R: FnMut(f64, &[f64]),
{
    let n = x0.len();
    let mut x = x0.to_vec();
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) = (
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
    );
    record(t0, &x);
    for s in 0..steps {
        let t = t0 + s as f64 * h;
        f(t, &x, &mut k1);
        for i in 0..n {
            tmp[i] = x[i] + 0.5 * h * k1[i];
        }
        f(t + 0.5 * h, &tmp, &mut k2);
        for i in 0..n {
            tmp[i] = x[i] + 0.5 * h * k2[i];
        }
        f(t + 0.5 * h, &tmp, &mut k3);
        for i in 0..n {
            tmp[i] = x[i] + h * k3[i];
        }
        f(t + h, &tmp, &mut k4);
        for i in 0..n {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        record(t + h, &x);
    }
}
