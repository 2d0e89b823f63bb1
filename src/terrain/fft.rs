//! Radix-2 complex FFT, iterative (bit reversal, then butterflies), single-threaded: the same
//! input gives the same output bit for bit.
//!
//! Forward: `X_k = sum_j x_j e^(-2 pi i j k / N)`; inverse (`inverse = true`): the same sum
//! with `+i`, unnormalised.

/// In-place FFT of `re + i im`, both of length a power of two.
///
/// # Panics
/// If the lengths differ or are not a power of two (a programming error, not user input).
pub fn fft_in_place(re: &mut [f64], im: &mut [f64], inverse: bool) {
    let n = re.len();
    assert_eq!(
        n,
        im.len(),
        "fft: real and imaginary parts differ in length"
    );
    assert!(n.is_power_of_two(), "fft: length {n} is not a power of two");
    if n < 2 {
        return;
    }
    let bits = n.trailing_zeros();
    for j in 0..n {
        let r = j.reverse_bits() >> (usize::BITS - bits);
        if r > j {
            re.swap(j, r);
            im.swap(j, r);
        }
    }
    let sign = if inverse { 1.0 } else { -1.0 };
    let mut len = 2;
    while len <= n {
        let half = len / 2;
        let step = sign * 2.0 * std::f64::consts::PI / len as f64;
        for k in 0..half {
            // twiddle computed directly (not by recurrence): no accumulated rounding
            let (s, c) = (step * k as f64).sin_cos();
            let mut start = 0;
            while start < n {
                let (a, b) = (start + k, start + k + half);
                let tr = re[b] * c - im[b] * s;
                let ti = re[b] * s + im[b] * c;
                re[b] = re[a] - tr;
                im[b] = im[a] - ti;
                re[a] += tr;
                im[a] += ti;
                start += len;
            }
        }
        len *= 2;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FFT against the direct sum at N = 64: rounding of O(N log N) operations.
    const TOL: f64 = 1e-12;

    #[test]
    fn matches_the_direct_dft_and_inverts() {
        let n = 64;
        let x: Vec<f64> = (0..n).map(|j| ((j * j) as f64 * 0.37).sin()).collect();
        let (mut re, mut im) = (x.clone(), vec![0.0; n]);
        fft_in_place(&mut re, &mut im, false);
        for k in 0..n {
            let (mut sr, mut si) = (0.0, 0.0);
            for (j, &xj) in x.iter().enumerate() {
                let a = -2.0 * std::f64::consts::PI * (j * k) as f64 / n as f64;
                sr += xj * a.cos();
                si += xj * a.sin();
            }
            assert!(
                (re[k] - sr).abs() < TOL && (im[k] - si).abs() < TOL,
                "bin {k}"
            );
        }
        fft_in_place(&mut re, &mut im, true);
        for j in 0..n {
            assert!((re[j] / n as f64 - x[j]).abs() < TOL);
        }
    }
}
