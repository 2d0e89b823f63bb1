//! Where the nozzles are: every `spacing` across the whole spray width.
//!
//! Nozzles sit at the integer multiples of the spacing with `|y| <= half_span` (both booms and
//! the centre section; the drive contract's layout): 25 nozzles at -6.0..+6.0 m for the
//! default 12.5 m boom and 0.5 m.

/// Nozzle lateral positions `k spacing`, `|k spacing| <= half_span_m`, increasing, m.
pub fn nozzle_lattice(spacing_m: f64, half_span_m: f64) -> Vec<f64> {
    // a half-span that is a multiple of the spacing keeps its end nozzles despite rounding
    let k_max = (half_span_m / spacing_m + 1e-9).floor() as i64;
    (-k_max..=k_max).map(|k| k as f64 * spacing_m).collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn default_boom_has_25_nozzles() {
        let y = super::nozzle_lattice(0.5, 6.25);
        assert_eq!(y.len(), 25);
        assert_eq!((y[0], y[24]), (-6.0, 6.0));
    }
}
